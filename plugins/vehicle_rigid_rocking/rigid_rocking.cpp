#include "rigid_rocking.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace runsafe {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("rigid-rocking: " + what);
}

struct State {
  double phi = 0.0;  // rocking angle [rad], sign = pivot side (O: +, O′: −)
  double w = 0.0;    // angular velocity [rad/s]
};

// Right-hand side of Eq. 2.1 divided by I: φ̈ = −(MR*/I)[ü cos(sα−φ) + g sin(sα−φ)], s = ±1 the
// pivot. MR*/I = p²/g. Linearised: cos → 1, sin x → x (Eq. 2.2).
struct Rhs {
  double k;      // p²/g
  double alpha;  // α*
  double g;
  bool linear;
  double operator()(double s, double phi, double u) const {
    const double x = s * alpha - phi;
    if (linear) return -k * (u + g * x);
    return -k * (u * std::cos(x) + g * std::sin(x));
  }
};

// One classical RK4 step of length h from (y, u0) with the rail acceleration linear in time,
// u(τ) = u0 + slope·τ (exact for the piecewise-linear input between samples).
State rk4(const Rhs& f, double s, State y, double u0, double slope, double h) {
  const double um = u0 + slope * 0.5 * h, u1 = u0 + slope * h;
  const double k1p = y.w, k1w = f(s, y.phi, u0);
  const double k2p = y.w + 0.5 * h * k1w, k2w = f(s, y.phi + 0.5 * h * k1p, um);
  const double k3p = y.w + 0.5 * h * k2w, k3w = f(s, y.phi + 0.5 * h * k2p, um);
  const double k4p = y.w + h * k3w, k4w = f(s, y.phi + h * k3p, u1);
  return {y.phi + h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p),
          y.w + h / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w)};
}

// Largest |φ| on a step from the cubic Hermite interpolant (catches a turning point between
// step ends, so the peak converges with the step's order, not first order).
double hermite_peak(const State& a, const State& b, double h) {
  double best = std::max(std::abs(a.phi), std::abs(b.phi));
  if (a.w * b.w >= 0.0) return best;
  // p(θ) = h00 φa + h10 h wa + h01 φb + h11 h wb, θ ∈ [0,1]; p'(θ) = 0 is a quadratic.
  const double pa = a.phi, pb = b.phi, ma = h * a.w, mb = h * b.w;
  const double c2 = 3.0 * (2 * pa + ma - 2 * pb + mb);  // coefficients of p'(θ)/… : c2 θ² + c1 θ + c0
  const double c1 = 2.0 * (-3 * pa - 2 * ma + 3 * pb - mb);
  const double c0 = ma;
  auto eval = [&](double t) {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * pa + (t3 - 2 * t2 + t) * ma + (-2 * t3 + 3 * t2) * pb +
           (t3 - t2) * mb;
  };
  auto consider = [&](double t) {
    if (t > 0.0 && t < 1.0) best = std::max(best, std::abs(eval(t)));
  };
  if (std::abs(c2) < 1e-300) {
    if (std::abs(c1) > 1e-300) consider(-c0 / c1);
  } else {
    const double d = c1 * c1 - 4 * c2 * c0;
    if (d >= 0.0) {
      const double sq = std::sqrt(d);
      consider((-c1 + sq) / (2 * c2));
      consider((-c1 - sq) / (2 * c2));
    }
  }
  return best;
}

double get_number(const nlohmann::json& j, const std::string& key) {
  require(j.is_number(), fmt::format("parameter '{}' must be a number", key));
  return j.get<double>();
}

}  // namespace

RigidRockingParameters parse_rigid_rocking_config(const std::string& config_json) {
  RigidRockingParameters p;
  if (config_json.empty()) return p;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(config_json);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(fmt::format("rigid-rocking: configuration is not JSON: {}", e.what()));
  }
  require(j.is_object() || j.is_null(), "configuration must be a JSON object");
  if (j.is_null()) return p;
  for (const auto& [key, v] : j.items()) {
    if (key == "h_g") p.hg_m = get_number(v, key);
    else if (key == "hg_factor") p.hg_factor = get_number(v, key);
    else if (key == "b") p.b_m = get_number(v, key);
    else if (key == "body_width") p.body_width_m = get_number(v, key);
    else if (key == "body_height") p.body_height_m = get_number(v, key);
    else if (key == "inertia_about") {
      require(v.is_string() && (v == "pivot" || v == "centre"),
              "parameter 'inertia_about' must be \"pivot\" or \"centre\"");
      p.inertia_about_pivot = v == "pivot";
    } else if (key == "p") p.p_rad_s = get_number(v, key);
    else if (key == "restitution") p.restitution = get_number(v, key);
    else if (key == "lift_limit") p.lift_limit_m = get_number(v, key);
    else if (key == "linearised") {
      require(v.is_boolean(), "parameter 'linearised' must be true or false");
      p.linearised = v.get<bool>();
    } else if (key == "alpha") p.alpha_rad = get_number(v, key);
    else if (key == "max_step") p.max_step_s = get_number(v, key);
    else if (key == "rest_velocity") p.rest_velocity = get_number(v, key);
    else
      throw std::invalid_argument(fmt::format(
          "rigid-rocking: unknown parameter '{}' (expected h_g, hg_factor, b, body_width, "
          "body_height, inertia_about, p, restitution, lift_limit, linearised, alpha, max_step, "
          "rest_velocity)", key));
  }
  return p;
}

RigidRockingModel::RigidRockingModel(RigidRockingParameters params) : in_(params) {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  require(pos(in_.hg_m), fmt::format("h_g must be > 0 m, got {}", in_.hg_m));
  require(pos(in_.hg_factor) && in_.hg_factor >= 1.0,
          fmt::format("hg_factor must be >= 1, got {}", in_.hg_factor));
  require(pos(in_.b_m), fmt::format("b must be > 0 m, got {}", in_.b_m));
  require(pos(in_.body_width_m) && pos(in_.body_height_m), "body_width and body_height must be > 0");
  require(std::isfinite(in_.p_rad_s) && in_.p_rad_s >= 0.0, "p must be >= 0 (0: from the box)");
  require(std::isfinite(in_.restitution) && in_.restitution <= 1.0,
          fmt::format("restitution must be in [0, 1] (or < 0 for the derived value), got {}",
                      in_.restitution));
  require(pos(in_.lift_limit_m) && in_.lift_limit_m < 2.0 * in_.b_m,
          fmt::format("lift_limit must be in (0, 2b), got {}", in_.lift_limit_m));
  require(std::isfinite(in_.alpha_rad) && in_.alpha_rad >= 0.0 && in_.alpha_rad < 1.5,
          "alpha must be in [0, 1.5) rad (0: atan(b/h_g*))");
  require(pos(in_.max_step_s) && in_.max_step_s <= 0.01, "max_step must be in (0, 0.01] s");
  require(std::isfinite(in_.rest_velocity) && in_.rest_velocity >= 0.0, "rest_velocity must be >= 0");
  require(pos(in_.gravity), "gravity must be > 0");

  hstar_ = in_.hg_factor * in_.hg_m;
  alpha_ = in_.alpha_rad > 0.0 ? in_.alpha_rad : std::atan(in_.b_m / hstar_);
  radius_ = std::hypot(hstar_, in_.b_m);
  rg2_c_ = (in_.body_width_m * in_.body_width_m + in_.body_height_m * in_.body_height_m) / 12.0;
  inertia_ = rg2_c_ + (in_.inertia_about_pivot ? radius_ * radius_ : 0.0);
  p_ = in_.p_rad_s > 0.0 ? in_.p_rad_s : std::sqrt(in_.gravity * radius_ / inertia_);
  // Angular momentum about the new pivot is conserved through the impact (Housner 1963):
  // φ̇⁺/φ̇⁻ = 1 − 2·M·(R* sin α*)²/I_O with I_O the inertia about the pivot.
  const double io = rg2_c_ + radius_ * radius_;
  const double rs = radius_ * std::sin(alpha_);
  e_ = in_.restitution >= 0.0 ? in_.restitution : 1.0 - 2.0 * rs * rs / io;
  require(e_ >= 0.0, "derived restitution is negative (box too slender); give 'restitution'");
  onset_ = in_.gravity * (in_.linearised ? alpha_ : std::tan(alpha_));
  phi_lift_ = std::asin(in_.lift_limit_m / (2.0 * in_.b_m));
  require(phi_lift_ < alpha_, "the lift limit is beyond overturning (2b·sin α* < lift_limit)");
}

std::string RigidRockingModel::describe() const {
  return fmt::format(
      "rigid-rocking ({}): h_g*={:.4g} m, b={:.4g} m, alpha*={:.4g} rad, R*={:.4g} m, p={:.4g} rad/s, "
      "restitution={:.4g}, onset {:.4g} m/s2, lift limit {:.4g} m",
      in_.linearised ? "linearised" : "nonlinear Eq. 2.1", hstar_, in_.b_m, alpha_, radius_, p_, e_,
      onset_, in_.lift_limit_m);
}

std::vector<VehicleParameter> RigidRockingModel::parameters() const {
  std::vector<VehicleParameter> v;
  v.push_back({"h_g", "m", in_.hg_m, "assumption",
               "CG height of the car above rail level: no public RTRI value found (docs/sources.md "
               "§3); 1.5 m chosen as a round representative value",
               {"1.3", "1.7", "1.8"}});
  v.push_back({"hg_factor", "-", in_.hg_factor, "sourced",
               "Luo 2008 §2.1: the suspension raises the effective CG height by 20-25 %",
               {"1.20"}});
  v.push_back({"b", "m", in_.b_m, "sourced",
               "half span of the wheel-rail contact points, standard gauge: 0.75 m (docs/sources.md "
               "§3, low-confidence public source)",
               {"0.7175 (half the 1435 mm gauge)", "0.56 (1067 mm gauge)"}});
  v.push_back({"body_width", "m", in_.body_width_m, "assumption",
               "uniform-box stand-in for the car body's roll inertia (I_C = M(w²+H²)/12); the "
               "roll inertia and mass of RTRI's vehicles are not public",
               {"3.0", "3.38", "give p directly"}});
  v.push_back({"body_height", "m", in_.body_height_m, "assumption",
               "height of that uniform box (centred on the CG)", {"2.5", "3.6"}});
  v.push_back({"inertia_about_pivot", "bool", in_.inertia_about_pivot ? 1.0 : 0.0, "assumption",
               "1: I in Eq. 2.1 about the pivot O (I_C + M R*², rigid-body mechanics); 0: about "
               "the CG C as the paper's text says",
               {"0"}});
  v.push_back({"h_g_star", "m", hstar_, "derived", "hg_factor · h_g", {}});
  v.push_back({"alpha_star", "rad", alpha_, "derived",
               in_.alpha_rad > 0 ? "given" : "atan(b / h_g*)", {"b / h_g* (paper's small-angle form)"}});
  v.push_back({"R_star", "m", radius_, "derived", "sqrt(h_g*² + b²)", {}});
  v.push_back({"p", "rad/s", p_, in_.p_rad_s > 0 ? "assumption" : "derived",
               in_.p_rad_s > 0 ? "given" : "sqrt(g R* / (I/M)) with I/M from the box", {}});
  v.push_back({"restitution", "-", e_, in_.restitution >= 0 ? "assumption" : "derived",
               in_.restitution >= 0 ? "given"
                                    : "1 - 2 M (R* sin α*)² / I_O (angular momentum about the new "
                                      "pivot conserved, Housner 1963)",
               {"0.9", "0.7", "1.0 (no loss)"}});
  v.push_back({"lift_limit", "m", in_.lift_limit_m, "sourced",
               "Luo 2008 §3.3: 25 mm wheel-rail vertical displacement for the SI_L/PV_L study", {}});
  v.push_back({"onset_acceleration", "m/s2", onset_, "derived", "g tan α* (Eq. 2.1 at φ = 0)", {}});
  v.push_back({"max_step", "s", in_.max_step_s, "numerical", "RK4 step bound (convergence test)", {}});
  v.push_back({"rest_velocity", "rad/s", in_.rest_velocity, "numerical",
               "landing with |φ̇⁺| below this ends the rocking (avoids Zeno chatter)", {}});
  return v;
}

VehicleResult RigidRockingModel::simulate(const RailMotion& rail,
                                          const VehicleRunOptions& options) const {
  const auto& a = rail.acceleration;
  if (a.size() < 2) throw std::invalid_argument("rigid-rocking: need at least 2 acceleration samples");
  if (!(std::isfinite(rail.dt) && rail.dt > 0.0))
    throw std::invalid_argument(fmt::format("rigid-rocking: dt must be > 0, got {}", rail.dt));
  const double dt = rail.dt;
  const std::size_t n = a.size();
  const std::size_t nsub =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(dt / in_.max_step_s - 1e-9)));
  const double h = dt / static_cast<double>(nsub);
  const Rhs f{p_ * p_ / in_.gravity, alpha_, in_.gravity, in_.linearised};
  const double thr = onset_;
  const double stop_phi = options.stop_at_ratio > 0.0
                              ? std::asin(std::min(1.0, options.stop_at_ratio * in_.lift_limit_m /
                                                            (2.0 * in_.b_m)))
                              : std::numeric_limits<double>::infinity();

  VehicleResult r;
  std::vector<double> hist_phi;
  if (options.keep_histories) hist_phi.assign(n, 0.0);
  bool rocking = false, done = false;
  double s = 1.0;
  State y;
  double peak = 0.0, t_peak = 0.0;

  auto note_peak = [&](double v, double t) {
    if (v > peak) {
      peak = v;
      t_peak = t;
    }
  };

  for (std::size_t i = 0; i + 1 < n && !done; ++i) {
    const double u_i = a[i], slope = (a[i + 1] - a[i]) / dt;
    const double t_i = dt * static_cast<double>(i);
    double tau = 0.0;  // time within the sample interval
    std::size_t guard = 0;
    while (tau < dt && !done) {
      if (++guard > 100000 + 10 * nsub)
        throw std::runtime_error("rigid-rocking: event loop did not advance (internal error)");
      if (!rocking) {
        // Onset (event located exactly: the input is linear within the interval).
        const double u0 = u_i + slope * tau, u1 = a[i + 1];
        double tc = -1.0;
        if (u0 < -thr || u0 > thr) {
          tc = tau;
          s = u0 < 0 ? 1.0 : -1.0;
        } else if (u1 < -thr) {
          tc = tau + (-thr - u0) / (u1 - u0) * (dt - tau);
          s = 1.0;
        } else if (u1 > thr) {
          tc = tau + (thr - u0) / (u1 - u0) * (dt - tau);
          s = -1.0;
        }
        if (tc < 0.0) break;  // at rest through the interval
        rocking = true;
        y = {};
        ++r.onsets;
        tau = std::min(tc, dt);
        if (tau >= dt) break;
      }
      // Next step end: the substep grid of the interval (steps never straddle a sample).
      double next = std::min(dt, (std::floor(tau / h + 1e-9) + 1.0) * h);
      if (next - tau < 1e-12 * dt) next = std::min(dt, next + h);
      const double step = next - tau;
      const double u0 = u_i + slope * tau;
      const State y1 = rk4(f, s, y, u0, slope, step);
      ++r.steps;

      const bool overturn = s * y1.phi >= alpha_;
      const bool land = s * y1.phi <= 0.0;
      if (!overturn && !land) {
        note_peak(hermite_peak(y, y1, step), t_i + next);
        y = y1;
        tau = next;
        if (std::abs(y.phi) >= stop_phi) {
          r.stopped_early = true;
          done = true;
        }
        continue;
      }
      // Locate the event: g(θ) = sφ(θ) − α* (overturn) or sφ(θ) (landing), Illinois method.
      auto gfun = [&](const State& z) { return overturn ? s * z.phi - alpha_ : s * z.phi; };
      double lo = 0.0, hi = step;
      State ylo = y, yhi = y1;
      double glo = gfun(y), ghi = gfun(y1);
      if (land && glo <= 0.0) {
        // Just lifted off (φ = 0, φ̇ ≈ 0) and falls back within the step: find a positive point.
        const State ym = rk4(f, s, y, u0, slope, 0.5 * step);
        if (gfun(ym) <= 0.0) {  // excursion shorter than half a step: negligible, back to rest
          rocking = false;
          y = {};
          tau = next;
          continue;
        }
        lo = 0.5 * step;
        ylo = ym;
        glo = gfun(ym);
      }
      int side = 0;
      for (int it = 0; it < 60; ++it) {
        double th = (lo * ghi - hi * glo) / (ghi - glo);
        if (!(th > lo && th < hi)) th = 0.5 * (lo + hi);
        const State ym = rk4(f, s, y, u0, slope, th);
        const double gm = gfun(ym);
        if ((gm > 0.0) == (glo > 0.0)) {
          lo = th, ylo = ym, glo = gm;
          if (side == -1) ghi *= 0.5;
          side = -1;
        } else {
          hi = th, yhi = ym, ghi = gm;
          if (side == 1) glo *= 0.5;
          side = 1;
        }
        if (std::abs(gm) < 1e-15) {
          hi = th, yhi = ym;
          break;
        }
        if (hi - lo < 1e-13 * dt) break;
      }
      const State ye = yhi;  // state at the event (g ≥ 0 side for overturn, ≤ 0 for landing)
      note_peak(hermite_peak(y, ye, hi), t_i + tau + hi);
      if (overturn) {
        r.overturned = true;
        r.overturn_time = t_i + tau + hi;
        peak = alpha_;
        t_peak = r.overturn_time;
        y = {s * alpha_, ye.w};
        done = true;
        break;
      }
      ++r.impacts;
      const double wplus = e_ * ye.w;
      tau += hi;
      if (std::abs(wplus) < in_.rest_velocity) {
        rocking = false;
        y = {};
      } else {
        s = -s;  // the body now rotates about the other contact point
        y = {0.0, wplus};
      }
    }
    if (options.keep_histories) hist_phi[i + 1] = y.phi;
  }
  if (options.keep_histories && done) {
    const std::size_t last = static_cast<std::size_t>(std::floor(t_peak / dt));
    for (std::size_t k = std::min(last + 1, n); k < n; ++k) hist_phi[k] = y.phi;
  }

  VehicleCriterion lift{"wheel_lift", "m", 2.0 * in_.b_m * std::sin(std::min(peak, 1.5)),
                        in_.lift_limit_m, 0.0, t_peak, {}};
  lift.ratio = lift.peak / lift.limit;
  VehicleCriterion angle{"rocking_angle", "rad", peak, alpha_, peak / alpha_, t_peak, {}};
  if (options.keep_histories) {
    lift.history.resize(n);
    angle.history = hist_phi;
    for (std::size_t k = 0; k < n; ++k) lift.history[k] = 2.0 * in_.b_m * std::sin(std::abs(hist_phi[k]));
  }
  r.max_ratio = std::max(lift.ratio, angle.ratio);
  r.governing = lift.ratio >= angle.ratio ? lift.name : angle.name;
  r.criteria = {std::move(lift), std::move(angle)};
  r.not_modelled = {"lateral_wheel_rail_displacement"};
  return r;
}

}  // namespace runsafe

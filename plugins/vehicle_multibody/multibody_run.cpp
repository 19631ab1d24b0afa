// Planar multibody car: the RK4 run loop (peaks, contact events, stop conditions, histories).
// docs/vehicle-models.md §5.3.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "multibody.hpp"
#include "multibody_geometry.hpp"

namespace runsafe {
using namespace multibody_detail;

MultibodyRun MultibodyModel::run(const RailMotion& rail, const MultibodyRunOptions& o) const {
  const auto& a = rail.acceleration;
  require(a.size() >= 2, "need at least 2 acceleration samples");
  require(std::isfinite(rail.dt) && rail.dt > 0.0, fmt::format("dt must be > 0, got {}", rail.dt));
  const std::vector<double>* az = o.vertical_acceleration;
  require(!az || az->size() == a.size(),
          "vertical acceleration must have as many samples as lateral");
  for (double x : a) require(std::isfinite(x), "non-finite rail acceleration");
  const double dt = rail.dt;
  const std::size_t n = a.size();
  const double h = step_for(dt);
  const auto nsub = static_cast<std::size_t>(std::llround(dt / h));

  MultibodyRun R;
  MbVector q = o.initial_q ? *o.initial_q : q0_;
  MbVector v = o.initial_v ? *o.initial_v : MbVector{};
  if (o.keep_histories) {
    for (auto* hv : {&R.lift_left, &R.lift_right, &R.lateral_left, &R.lateral_right, &R.car_roll,
                     &R.bogie_roll, &R.wheelset_roll, &R.car_lateral, &R.Q_left, &R.Q_right,
                     &R.P_left, &R.P_right})
      hv->assign(n, 0.0);
  }
  if (o.record_energy) R.energy.assign(n, 0.0);
  const double llim = p_.lift_limit, ylim = p_.lateral_limit;
  const double qlim = p_.derailment_quotient_limit, ulim = p_.unloading_limit;
  const double P0 = static_wheel_load();
  R.static_wheel_load = P0;
  R.min_P[0] = R.min_P[1] = std::numeric_limits<double>::infinity();
  double peak_lift = 0.0, peak_lat = 0.0, t_lift = 0.0, t_lat = 0.0;
  double peak_qp = 0.0, peak_unl = 0.0, t_qp = 0.0, t_unl = 0.0;
  bool contact[2] = {true, true};
  bool done = false;
  auto energy = [&](const MbVector& qq, const MbVector& vv) {
    double T = 0.0;
    for (int i = 0; i < kMbDof; ++i) T += 0.5 * m_[i] * vv[i] * vv[i];
    return T + potential_energy(qq);
  };
  // cos and sin of q's roll angles, evaluated once per state: for the observation, the histories
  // and the next step's first stage (each evaluated them anew before: 15 sincos a step, now 12).
  RollTrig cs = roll_trig(q);
  auto record = [&](std::size_t i) {
    if (o.keep_histories) {
      const MbWheel L = wheel(q, cs, v, -1), Rw = wheel(q, cs, v, 1);
      R.lift_left[i] = L.lift;
      R.lift_right[i] = Rw.lift;
      R.lateral_left[i] = L.lateral;
      R.lateral_right[i] = Rw.lateral;
      R.car_roll[i] = q[2];
      R.bogie_roll[i] = q[5];
      R.wheelset_roll[i] = q[8];
      R.car_lateral[i] = q[0] + (rail.displacement.size() == n ? rail.displacement[i] : 0.0);
      R.Q_left[i] = L.Q;
      R.Q_right[i] = Rw.Q;
      R.P_left[i] = L.P;
      R.P_right[i] = Rw.P;
    }
    if (o.record_energy) R.energy[i] = energy(q, v);
  };
  // per step: peaks, contact events, stop conditions
  auto observe = [&](double t) {
    const Pose pw = pose(q, cs, kWheelset);
    const WheelGeo w[2] = {wheel_geometry<-1>(p_, geo_, pw), wheel_geometry<1>(p_, geo_, pw)};
    for (int k = 0; k < 2; ++k) {
      const double lift = std::max(0.0, w[k].lift), lat = std::abs(w[k].lateral);
      R.peak_lift[k] = std::max(R.peak_lift[k], lift);
      R.peak_lateral[k] = std::max(R.peak_lateral[k], lat);
      if (lift > peak_lift) {
        peak_lift = lift;
        t_lift = t;
        R.q_at_peak_lift = q;
      }
      if (lat > peak_lat) peak_lat = lat, t_lat = t;
      // wheel/rail forces (the contact laws of forces(), resolved per wheel)
      const MbWheel f = wheel(q, cs, v, 2 * k - 1);
      R.peak_Q[k] = std::max(R.peak_Q[k], f.Q);
      R.min_P[k] = std::min(R.min_P[k], std::max(0.0, f.P));
      const double qp = f.P > 0.0 ? f.Q / f.P : 0.0;
      const double unl = (P0 - std::max(0.0, f.P)) / P0;
      R.peak_quotient[k] = std::max(R.peak_quotient[k], qp);
      R.peak_unloading[k] = std::max(R.peak_unloading[k], unl);
      if (qp > peak_qp) peak_qp = qp, t_qp = t;
      if (unl > peak_unl) peak_unl = unl, t_unl = t;
      // in contact: tread or flange penetrated (the damper may momentarily cancel the spring)
      const bool c = (w[k].gap < 0.0 && w[k].eta <= p_.tread_outer_width) ||
                     (w[k].gapf < 0.0 && w[k].depth < geo_.flen);
      if (contact[k] && !c) ++R.contact_losses;
      if (!contact[k] && c) ++R.landings;
      contact[k] = c;
      // left the rail: beyond the tread and the flange, or fallen below the crown
      if (w[k].lateral > 0.3 || w[k].lateral < -0.3 || w[k].lift < -0.1) R.derailed = true;
    }
    R.peak_roll = std::max(R.peak_roll, std::abs(q[2]));
    // overturning: the total CG has passed over a contact point (no static restoring moment left)
    const double ycg = (m_[0] * q[0] + m_[3] * q[3] + m_[6] * q[6]) / total_mass();
    if (std::abs(ycg) >= p_.contact_half_span && !R.result.overturned) {
      R.result.overturned = true;
      R.result.overturn_time = t;
    }
    // the optional force criteria count only when they have a limit (edition/derivation data)
    const double rq = qlim > 0.0 ? peak_qp / qlim : 0.0, ru = ulim > 0.0 ? peak_unl / ulim : 0.0;
    const double ratio = o.stop_criterion == 0   ? peak_lift / llim
                         : o.stop_criterion == 1 ? peak_lat / ylim
                         : o.stop_criterion == 2 ? rq
                         : o.stop_criterion == 3
                             ? ru
                             : std::max(std::max(peak_lift / llim, peak_lat / ylim), std::max(rq, ru));
    if (R.result.overturned || R.derailed) done = true;
    if (o.stop_at_ratio > 0.0 && ratio >= o.stop_at_ratio) {
      R.result.stopped_early = true;
      done = true;
    }
  };

  record(0);
  MbVector k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v, qt, vt;
  auto acc = [&](const MbVector& qq, const MbVector& vv, double u, double w, MbVector& out) {
    out = forces(qq, vv, u, w);
    for (int i = 0; i < kMbDof; ++i) out[i] /= m_[i];
  };
  std::size_t steps = 0;
  for (std::size_t i = 0; i + 1 < n && !done; ++i) {
    const double u0 = a[i], du = (a[i + 1] - a[i]) / dt;
    const double w0 = az ? (*az)[i] : 0.0, dw = az ? ((*az)[i + 1] - (*az)[i]) / dt : 0.0;
    for (std::size_t k = 0; k < nsub && !done; ++k) {
      const double tau = h * static_cast<double>(k);
      const double ua = u0 + du * tau, um = ua + du * 0.5 * h, ub = ua + du * h;
      const double wa = w0 + dw * tau, wm = wa + dw * 0.5 * h, wb = wa + dw * h;
      k1q = v;
      k1v = forces(q, cs, v, ua, wa);
      for (int j = 0; j < kMbDof; ++j) k1v[j] /= m_[j];
      for (int j = 0; j < kMbDof; ++j)
        qt[j] = q[j] + 0.5 * h * k1q[j], vt[j] = v[j] + 0.5 * h * k1v[j];
      k2q = vt;
      acc(qt, vt, um, wm, k2v);
      for (int j = 0; j < kMbDof; ++j)
        qt[j] = q[j] + 0.5 * h * k2q[j], vt[j] = v[j] + 0.5 * h * k2v[j];
      k3q = vt;
      acc(qt, vt, um, wm, k3v);
      for (int j = 0; j < kMbDof; ++j) qt[j] = q[j] + h * k3q[j], vt[j] = v[j] + h * k3v[j];
      k4q = vt;
      acc(qt, vt, ub, wb, k4v);
      for (int j = 0; j < kMbDof; ++j) {
        q[j] += h / 6.0 * (k1q[j] + 2 * k2q[j] + 2 * k3q[j] + k4q[j]);
        v[j] += h / 6.0 * (k1v[j] + 2 * k2v[j] + 2 * k3v[j] + k4v[j]);
      }
      ++steps;
      for (int j = 0; j < kMbDof; ++j)
        if (!std::isfinite(q[j]) || !std::isfinite(v[j]))
          throw std::runtime_error("multibody: the integration diverged (non-finite state)");
      cs = roll_trig(q);
      observe(dt * static_cast<double>(i) + tau + h);
    }
    record(i + 1);
  }
  R.time_peak_lift = t_lift;
  auto& res = R.result;
  res.steps = steps;
  res.onsets = R.contact_losses;
  res.impacts = R.landings;
  res.criteria.push_back({"wheel_lift", "m", peak_lift, llim, peak_lift / llim, t_lift, {}});
  res.criteria.push_back(
      {"lateral_wheel_rail_displacement", "m", peak_lat, ylim, peak_lat / ylim, t_lat, {}});
  if (qlim > 0.0)
    res.criteria.push_back({"derailment_quotient", "-", peak_qp, qlim, peak_qp / qlim, t_qp, {}});
  if (ulim > 0.0)
    res.criteria.push_back({"wheel_unloading", "-", peak_unl, ulim, peak_unl / ulim, t_unl, {}});
  if (R.min_P[0] == std::numeric_limits<double>::infinity()) R.min_P[0] = R.min_P[1] = P0;
  if (o.keep_histories) {
    auto& h0 = res.criteria[0].history;
    auto& h1 = res.criteria[1].history;
    h0.resize(n);
    h1.resize(n);
    for (std::size_t k = 2; k < res.criteria.size(); ++k) res.criteria[k].history.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 2; k < res.criteria.size(); ++k) {
        double x[2];
        for (int sd = 0; sd < 2; ++sd) {
          const double Q = sd ? R.Q_right[i] : R.Q_left[i], P = sd ? R.P_right[i] : R.P_left[i];
          x[sd] = res.criteria[k].name == "derailment_quotient" ? (P > 0.0 ? Q / P : 0.0)
                                                                 : (P0 - std::max(0.0, P)) / P0;
        }
        res.criteria[k].history[i] = std::max(x[0], x[1]);
      }
      h0[i] = std::max(R.lift_left[i], R.lift_right[i]);
      h1[i] = std::abs(R.lateral_left[i]) > std::abs(R.lateral_right[i]) ? R.lateral_left[i]
                                                                         : R.lateral_right[i];
    }
  }
  for (const auto& c : res.criteria)
    if (c.ratio > res.max_ratio || res.governing.empty())
      res.max_ratio = c.ratio, res.governing = c.name;
  return R;
}

VehicleResult MultibodyModel::simulate(const RailMotion& rail,
                                       const VehicleRunOptions& options) const {
  MultibodyRunOptions o;
  o.keep_histories = options.keep_histories;
  o.stop_at_ratio = options.stop_at_ratio;
  return run(rail, o).result;
}

}  // namespace runsafe

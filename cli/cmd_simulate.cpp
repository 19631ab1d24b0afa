// runsafe simulate: one vehicle simulation on the crest of one structure, written as histories
// (CSV), a time-history figure (SVG) and, for the multibody model, a cross-section sketch at the
// moment of peak wheel lift (SVG).
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "engine_options.hpp"
#include "figure_output.hpp"
#include "motion_args.hpp"
#include "multibody.hpp"
#include "named_car.hpp"
#include "runsafe/crest.hpp"
#include "runsafe/error.hpp"
#include "runsafe/figure.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/records.hpp"
#include "runsafe/signal.hpp"
#include "runsafe/vehicle_api.hpp"

namespace runsafe::cli {
namespace {

struct SimulateArgs {
  std::string lang = "en";  // --lang: the language of its messages
  std::string vehicle = "multibody";
  std::string vehicle_config = "{}";
  std::string ground, level = "L1", motion, teq;
  std::string motion_format = "auto", motion_units, column, time_column, decimal;
  double motion_dt = std::numeric_limits<double>::quiet_NaN();  // NaN: not given (0 and -1 reach the range check)
  std::size_t index = 0;
  double scale = 1.0;
  std::string out;
  std::string figure_format = "svg";  ///< svg, png or pdf (a report's figure)
  EngineArgs engine;
};

struct Series {
  std::string label;
  figure::Style style;
  std::vector<double> y;
};
struct Panel {
  std::string title, axis, unit;  // axis: the quantity on the y axis ("lift")
  std::vector<Series> series;
  std::vector<double> limits;  // horizontal limit lines
};

std::string unit_text(const std::string& u) { return u == "m/s2" ? "m/s²" : u; }

// A stacked time-history figure through the figure layer; each series is decimated to at most
// ~3000 points (the min and max of each stride kept, so peaks survive).
std::string history_svg(const std::string& title, const std::vector<double>& t,
                        const std::vector<Panel>& panels) {
  figure::Figure f;
  f.title = title;
  f.width = 900;
  f.panel_height = 170;
  for (const Panel& p : panels) {
    figure::Panel& fp = f.panels.emplace_back();
    fp.title = p.title;
    fp.x.label = "time [s]";
    fp.y.label = p.unit.empty() ? p.axis : fmt::format("{} [{}]", p.axis, unit_text(p.unit));
    fp.y.minor_grid = false;
    for (const auto& se : p.series) {
      const std::size_t n = std::min(se.y.size(), t.size());
      const std::size_t stride = std::max<std::size_t>(1, n / 1500);
      figure::Series s;
      s.label = se.label;
      s.style = se.style;
      for (std::size_t i = 0; i < n; i += stride) {
        const std::size_t e = std::min(n, i + stride);
        std::size_t imin = i, imax = i;
        for (std::size_t j = i; j < e; ++j) {
          if (se.y[j] < se.y[imin]) imin = j;
          if (se.y[j] > se.y[imax]) imax = j;
        }
        for (std::size_t j : {std::min(imin, imax), std::max(imin, imax)}) {
          s.x.push_back(t[j]);
          s.y.push_back(se.y[j]);
        }
      }
      fp.series.push_back(std::move(s));
    }
    for (double l : p.limits) {
      figure::Rule r;
      r.value = l;
      std::string v = fmt::format("{:g}", l);
      if (v.front() == '-') v = "−" + v.substr(1);  // a true minus sign, as on the axis
      r.label = p.unit.empty() ? fmt::format("limit {}", v) : fmt::format("limit {} {}", v, unit_text(p.unit));
      r.style = figure::Style{"#000000", 1.3, "3 3", ""};
      fp.rules.push_back(std::move(r));
    }
  }
  return figure::render(f).svg;
}

// Cross-section sketch of the multibody car at state q (rail frame, true scale; schematic body
// outlines: only the points the model uses are exact — CGs, spring ends, contact points).
std::string section_svg(const MultibodyModel& m, const MbVector& q, double t, double lift) {
  const auto& p = m.input();
  const double S = 160;  // px per m
  // The canvas holds the rolled car body: the rail level sits below its highest corner.
  const double roof = p.secondary_top_height - p.car_body_cg_height + 2.6;
  double zmax = 0.0;
  for (double ax : {-1.4, 1.4})
    for (double az : {roof, p.secondary_top_height - p.car_body_cg_height})
      zmax = std::max(zmax, q[1] + std::sin(q[2]) * ax + std::cos(q[2]) * az);
  const double W = 700, ox = W / 2, oz = std::max(420.0, 80 + S * zmax), H = oz + 70;
  auto X = [&](double y) { return ox + S * y; };
  auto Z = [&](double z) { return oz - S * z; };
  auto poly = [&](int b, const std::vector<std::pair<double, double>>& pts, const char* style) {
    const double c = std::cos(q[3 * b + 2]), sn = std::sin(q[3 * b + 2]);
    std::string s = "<polygon points=\"";
    for (auto [ax, az] : pts)
      s += fmt::format("{:.1f},{:.1f} ", X(q[3 * b] + c * ax - sn * az),
                       Z(q[3 * b + 1] + sn * ax + c * az));
    return s + "\" " + style + "/>\n";
  };
  auto box = [](double hw, double zlo, double zhi) {
    return std::vector<std::pair<double, double>>{{-hw, zlo}, {hw, zlo}, {hw, zhi}, {-hw, zhi}};
  };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" "
      "font-family=\"DejaVu Sans, Noto Sans CJK JP, sans-serif\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      W, H);
  const std::string title = fmt::format("Cross-section at peak wheel lift: t = {:.2f} s, lift {:.1f} mm, car-body "
                                        "roll {:.2f} deg (true scale; outlines schematic)",
                                        t, lift * 1e3, q[2] * 180 / std::numbers::pi);
  double ty = 4;
  for (const auto& l : figure::wrap_text(title, W - 20, 14)) {
    ty += 19;
    s += fmt::format("<text x=\"10\" y=\"{}\" font-size=\"14\" text-anchor=\"start\">{}</text>\n", ty,
                     figure::xml_escape(l));
  }
  // rails (crowns at ±b, rail frame)
  for (int sd : {-1, 1})
    s += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#777\"/>\n",
        X(sd * p.contact_half_span) - 0.035 * S, Z(0), 0.07 * S, 0.17 * S);
  const double hc = p.car_body_cg_height, hb = p.bogie_cg_height, r0 = p.wheel_radius;
  // car body (outline from the floor at the secondary top to a nominal roof)
  s += poly(kCarBody, box(1.4, p.secondary_top_height - hc, p.secondary_top_height - hc + 2.6),
            "fill=\"#cde\" stroke=\"#246\" fill-opacity=\"0.7\"");
  s += poly(kBogie,
            box(p.primary_semi_span + 0.15, p.secondary_bottom_height - hb - 0.1,
                p.primary_top_height - hb + 0.05),
            "fill=\"#dca\" stroke=\"#642\" fill-opacity=\"0.8\"");
  // wheelset: axle and two wheels (tread discs seen from the rear as rectangles)
  s += poly(kWheelset, box(p.contact_half_span + 0.05, -0.05, 0.05), "fill=\"#555\"");
  for (int sd : {-1, 1}) {
    std::vector<std::pair<double, double>> wheel = {
        {sd * (p.contact_half_span - p.flange_clearance), -r0 - p.flange_height},
        {sd * (p.contact_half_span - p.flange_clearance), -r0},
        {sd * (p.contact_half_span + p.tread_outer_width),
         -r0 + p.tread_conicity * p.tread_outer_width},
        {sd * (p.contact_half_span + p.tread_outer_width), r0 * 0.6},
        {sd * (p.contact_half_span - p.flange_clearance - 0.03), r0 * 0.6}};
    s += poly(kWheelset, wheel, "fill=\"#999\" stroke=\"#222\" fill-opacity=\"0.8\"");
  }
  // springs as lines between their ends
  for (int sd : {-1, 1}) {
    auto pt = [&](int b, double ax, double az) {
      const double c = std::cos(q[3 * b + 2]), sn = std::sin(q[3 * b + 2]);
      return std::pair{X(q[3 * b] + c * ax - sn * az), Z(q[3 * b + 1] + sn * ax + c * az)};
    };
    auto [x1, z1] = pt(kCarBody, sd * p.secondary_semi_span, p.secondary_top_height - hc);
    auto [x2, z2] = pt(kBogie, sd * p.secondary_semi_span, p.secondary_bottom_height - hb);
    s += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"green\" "
        "stroke-width=\"3\"/>\n",
        x1, z1, x2, z2);
    auto [x3, z3] = pt(kBogie, sd * p.primary_semi_span, p.primary_top_height - hb);
    auto [x4, z4] = pt(kWheelset, sd * p.primary_semi_span, p.primary_bottom_height - r0);
    s += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"green\" "
        "stroke-width=\"3\"/>\n",
        x3, z3, x4, z4);
  }
  for (int b = 0; b < 3; ++b)
    s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"red\"/>\n", X(q[3 * b]),
                     Z(q[3 * b + 1]));
  s += fmt::format("<line x1=\"0\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#aaa\"/>\n", W,
                   Z(0), Z(0));
  s += fmt::format(
      "<text x=\"10\" y=\"{}\" font-size=\"12\" text-anchor=\"start\">rail level; red dots: body CGs; "
      "green: suspension</text>\n",
      H - 15);
  return s + "</svg>\n";
}

// Whether `file` is one of the project's own design-motion files (ground_classes/motions/*.csv,
// "# format: runsafe-motion-csv/1" among its leading comment lines), which read_record's formats
// do not cover; read_motion_csv reads it strictly (errors name the file and line).
bool is_design_motion_csv(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  for (int i = 0; i < 20 && std::getline(in, line); ++i) {
    if (line.empty() || line.front() != '#') return false;
    if (line.find("format:") != std::string::npos &&
        line.find("runsafe-motion-csv/") != std::string::npos)
      return true;
  }
  return false;
}

int run(const SimulateArgs& a) {
  require_strict_vehicle_config(a.vehicle_config);
  if (a.ground.empty() == a.motion.empty())
    throw Error("simulate: give exactly one of --ground or --motion");
  if (!(std::isfinite(a.scale) && a.scale > 0))
    throw Error(fmt::format("--scale must be > 0, got {}", a.scale));
  const double teq = parse_period_option("--teq", a.teq);
  if (a.out.empty()) throw Error("simulate: --out PREFIX is required");

  std::string motion_label;  // the design motion's label (G3-L1-1), as `check` names it
  Motion ground = [&] {
    if (!a.motion.empty()) {
      if (is_design_motion_csv(a.motion)) return read_motion_csv(a.motion);
      RecordOptions o;
      o.format = a.motion_format;
      if (!a.motion_units.empty()) o.unit = parse_accel_unit(a.motion_units);
      if (!std::isnan(a.motion_dt)) o.dt = a.motion_dt;
      apply_plain_options(o, a.column, a.time_column, a.decimal);
      return read_record(a.motion, o);
    }
    const auto dir = a.engine.ground_dir.empty() ? GroundCatalog::default_directory()
                                                 : std::filesystem::path(a.engine.ground_dir);
    const GroundCatalog cat = GroundCatalog::load(dir);
    const GroundLevel& lvl = cat.at(a.ground).level(a.level);
    const auto motions = lvl.load_motions();
    if (a.index < lvl.motions.size()) motion_label = lvl.motions[a.index].label;
    if (a.index >= motions.size())
      throw Error(fmt::format("--index {}: ground {} {} has {} design motions", a.index, a.ground,
                              a.level, motions.size()));
    return motions[a.index];
  }();
  ground = scale(remove_mean(ground), a.scale);
  const CrestResponse crest = crest_response(ground, {teq, 0.05});
  const Motion input = highpass_butterworth(crest.absolute_acceleration, 0.1, 4);
  RailMotion rail;
  rail.dt = input.dt();
  rail.acceleration.assign(input.samples().begin(), input.samples().end());
  rail.velocity = integrate_trapezoid(rail.acceleration, rail.dt);
  rail.displacement = integrate_trapezoid(rail.velocity, rail.dt);
  const std::size_t n = rail.acceleration.size();
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = rail.dt * static_cast<double>(i);
  const std::string what = a.motion.empty()
                               ? fmt::format("ground {} {} motion {}", a.ground, a.level,
                                             motion_label.empty() ? std::to_string(a.index) : motion_label)
                               : std::filesystem::path(a.motion).filename().string();
  const std::string title =
      fmt::format("{} vehicle, {} x {:g}, T_eq = {:g} s (crest, 0.1 Hz high-pass)", a.vehicle, what,
                  a.scale, teq);
  std::vector<double> acc = rail.acceleration, dispmm(n);
  for (std::size_t i = 0; i < n; ++i) dispmm[i] = 1e3 * rail.displacement[i];

  std::string csv, summary;
  std::vector<Panel> panels;
  const figure::Style kFirst{"#0072B2", 1.2, "", ""}, kSecond{"#D55E00", 1.2, "6 3", ""};
  panels.push_back(
      {"crest lateral acceleration (vehicle input)", "acceleration", "m/s2",
       {{"", figure::Style{"#000000", 1.0, "", ""}, acc}}, {}});
  std::string section;
  if (a.vehicle == "multibody") {
    const auto model = call_plugin("vehicle 'multibody' (--vehicle-config)",
                                   [&] {
                                     return make_multibody_model(
                                         a.vehicle_config,
                                         resolve_data_directory(DataKind::vehicles).path.string());
                                   });
    MultibodyRunOptions o;
    o.keep_histories = true;
    const MultibodyRun r = call_plugin("vehicle 'multibody'", [&] { return model->run(rail, o); });
    // a run that stops (overturning, derailment) leaves the rest of the histories at zero: cut
    // there
    std::size_t m = n;
    if (r.result.overturned || r.derailed) {
      const double tend = r.result.overturned ? r.result.overturn_time : t.back();
      m = std::min(n, static_cast<std::size_t>(std::ceil(tend / rail.dt)) + 1);
    }
    auto cut = [&](std::vector<double> v, double f) {
      v.resize(m);
      for (double& x : v) x *= f;
      return v;
    };
    csv =
        "time_s,rail_acceleration_mps2,rail_displacement_m,car_body_roll_rad,bogie_roll_rad,"
        "wheelset_roll_rad,car_body_lateral_abs_m,lift_left_m,lift_right_m,lateral_left_m,lateral_"
        "right_m,Q_left_N,Q_right_N,P_left_N,P_right_N\n";
    for (std::size_t i = 0; i < m; ++i)
      csv += fmt::format(
          "{:.4f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},"
          "{:.6g},{:.6g}\n",
          t[i], acc[i], rail.displacement[i], r.car_roll[i], r.bogie_roll[i], r.wheelset_roll[i],
          r.car_lateral[i], r.lift_left[i], r.lift_right[i], r.lateral_left[i], r.lateral_right[i],
          r.Q_left[i], r.Q_right[i], r.P_left[i], r.P_right[i]);
    const double deg = 180 / std::numbers::pi;
    panels.push_back(
        {"car-body and bogie roll",
         "roll",
         "deg",
         {{"car body", kFirst, cut(r.car_roll, deg)}, {"bogie", kSecond, cut(r.bogie_roll, deg)}},
         {}});
    panels.push_back({"wheel lift (vertical gap at the rail crown)",
                      "lift",
                      "mm",
                      {{"left wheel", kFirst, cut(r.lift_left, 1e3)},
                       {"right wheel", kSecond, cut(r.lift_right, 1e3)}},
                      {model->input().lift_limit * 1e3}});
    panels.push_back({"lateral wheel/rail displacement",
                      "lateral",
                      "mm",
                      {{"left wheel", kFirst, cut(r.lateral_left, 1e3)},
                       {"right wheel", kSecond, cut(r.lateral_right, 1e3)}},
                      {model->input().lateral_limit * 1e3, -model->input().lateral_limit * 1e3}});
    {
      std::vector<double> qp[2];
      for (int sd = 0; sd < 2; ++sd) {
        const auto& Q = sd ? r.Q_right : r.Q_left;
        const auto& P = sd ? r.P_right : r.P_left;
        qp[sd].resize(m);
        for (std::size_t i = 0; i < m; ++i) qp[sd][i] = P[i] > 0.0 ? Q[i] / P[i] : 0.0;
      }
      std::vector<double> lim;
      if (model->input().derailment_quotient_limit > 0) lim.push_back(model->input().derailment_quotient_limit);
      // Q/P is a ratio: the figure layer labels its axis without a unit
      panels.push_back({"derailment quotient Q/P (lateral / vertical wheel force; 0 while lifted)",
                        "Q/P",
                        "",
                        {{"left wheel", kFirst, qp[0]}, {"right wheel", kSecond, qp[1]}},
                        lim});
    }
    if (m < n) t.resize(m), panels[0].series[0].y.resize(m);
    section = section_svg(*model, r.q_at_peak_lift, r.time_peak_lift, r.result.criteria[0].peak);
    summary = fmt::format(
        "peak wheel lift {:.2f} mm (left {:.2f}, right {:.2f}; limit {:.0f}) at {:.2f} s, peak "
        "lateral {:.2f} mm "
        "(limit {:.0f}), car-body roll {:.3f} deg, contact losses {}, landings {}{}{}; governing "
        "{} (ratio "
        "{:.3f})\n",
        r.result.criteria[0].peak * 1e3, r.peak_lift[0] * 1e3, r.peak_lift[1] * 1e3,
        model->input().lift_limit * 1e3, r.time_peak_lift, r.result.criteria[1].peak * 1e3,
        model->input().lateral_limit * 1e3, r.peak_roll * deg, r.contact_losses, r.landings,
        r.result.overturned ? fmt::format(", OVERTURNED at {:.2f} s", r.result.overturn_time) : "",
        r.derailed ? ", left the rail" : "", r.result.governing, r.result.max_ratio);
    summary += fmt::format(
        "per wheel (left / right; static load P0 {:.0f} N): peak Q {:.0f} / {:.0f} N, min P {:.0f} / "
        "{:.0f} N, peak Q/P {:.3f} / {:.3f}, peak dP/P {:.3f} / {:.3f}\n",
        r.static_wheel_load, r.peak_Q[0], r.peak_Q[1], r.min_P[0], r.min_P[1], r.peak_quotient[0],
        r.peak_quotient[1], r.peak_unloading[0], r.peak_unloading[1]);
  } else {
    const EngineOptions eo = a.engine.options();
    PluginRegistry registry;
    if (eo.plugin_sources != PluginSources::builtin_only)
      for (const auto& d : PluginRegistry::search_path(eo.plugin_dirs)) registry.load_directory(d);
    if (eo.plugin_sources != PluginSources::dynamic_only) registry.add_builtins();
    const Plugin* plugin = registry.find(a.vehicle, "vehicle");
    if (!plugin) throw Error(fmt::format("--vehicle: no vehicle plugin named '{}'", a.vehicle));
    std::shared_ptr<const VehicleModel> model = call_plugin(
        fmt::format("vehicle '{}'", a.vehicle), [&] { return plugin->create_vehicle(a.vehicle_config); });
    VehicleRunOptions o;
    o.keep_histories = true;
    const VehicleResult r =
        call_plugin("vehicle '" + a.vehicle + "'", [&] { return model->simulate(rail, o); });
    csv = "time_s,rail_acceleration_mps2,rail_displacement_m";
    for (const auto& c : r.criteria) csv += fmt::format(",{}_{}", c.name, c.unit);
    csv += "\n";
    for (std::size_t i = 0; i < n; ++i) {
      csv += fmt::format("{:.4f},{:.6g},{:.6g}", t[i], acc[i], rail.displacement[i]);
      for (const auto& c : r.criteria)
        csv += fmt::format(",{:.6g}", i < c.history.size() ? c.history[i] : 0.0);
      csv += "\n";
    }
    for (const auto& c : r.criteria) {
      std::vector<double> h = c.history;
      h.resize(n, 0.0);
      panels.push_back({c.name, c.name, c.unit, {{"", kFirst, h}}, {c.limit}});
      summary += fmt::format("{}: peak {:.4g} {} (limit {:.4g}) at {:.2f} s\n", c.name, c.peak,
                             c.unit, c.limit, c.time_of_peak);
    }
    summary += fmt::format("governing {} (ratio {:.3f}){}\n", r.governing, r.max_ratio,
                           r.overturned ? ", OVERTURNED" : "");
  }
  const std::string svg = history_svg(title, t, panels);
  const std::string ext = "." + a.figure_format;  // .png / .pdf: converted by rsvg-convert
  write_text_file(a.out + ".csv", csv);
  write_figure(a.out + ext, svg);
  if (!section.empty()) write_figure(a.out + "-section" + ext, section);
  std::cout << title << "\n"
            << summary << "wrote " << a.out << ".csv, " << a.out << ext
            << (section.empty() ? "" : ", " + a.out + "-section" + ext) << "\n";
  return 0;
}

const Registrar reg_simulate("simulate", 45, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SimulateArgs>();
  auto* c =
      app.add_subcommand("simulate", "Run one vehicle simulation on a structure crest and plot it");
  c->add_option("--vehicle", args->vehicle, "vehicle-model plugin")->capture_default_str();
  c->add_option("--vehicle-config", args->vehicle_config,
                "vehicle parameters as JSON (multibody: {\"vehicle_file\": PATH} and/or parameter "
                "overrides)")
      ->capture_default_str();
  c->add_option("--ground", args->ground, "ground class of the design motion (G0 ... G5)");
  c->add_option("--level", args->level, "seismic level of the design motion")
      ->capture_default_str();
  c->add_option("--index", args->index, "which design motion of the level (0-based)")
      ->capture_default_str();
  c->add_option("--motion", args->motion, "a ground-motion record file (any read_record format) or a runsafe design-motion CSV (ground_classes/motions/*.csv) instead of --ground");
  c->add_option("--motion-format", args->motion_format, "record format of --motion (default auto)");
  c->add_option("--motion-units", args->motion_units, "units of a plain-text --motion: gal, g or m/s2");
  c->add_option("--motion-dt", args->motion_dt, "time step of a one-column plain-text --motion [s]");
  add_plain_options(c, args->column, args->time_column, args->decimal);
  c->add_option("--teq", args->teq, "equivalent natural period of the structure [s]")->required();
  c->add_option("--scale", args->scale, "factor on the ground motion")->capture_default_str();
  c->add_option("--out", args->out, "output prefix: PREFIX.csv, PREFIX.svg, PREFIX-section.svg")
      ->required();
  c->add_option("--figure-format", args->figure_format,
                "svg (default), png or pdf: the figures' format (png/pdf converted by rsvg-convert)")
      ->check(CLI::IsMember({"svg", "png", "pdf"}));
  args->engine.add(c);
  c->footer(
      "Example:\n  runsafe simulate --vehicle multibody --ground G3 --teq 0.8 --scale 2 --out sim");
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli

// runsafe vehicle-curve: the sinusoidal derailment-limit curve of the multibody car (limit rail
// acceleration amplitude for the wheel-lift and the lateral criterion against frequency), written
// as CSV and SVG (docs/vehicle-models.md §5.7).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "engine_options.hpp"
#include "figure_output.hpp"
#include "multibody.hpp"
#include "named_car.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/figure.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/spectrum.hpp"
#include "runsafe/strict_json.hpp"
#include "runsafe/version.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/plugin.hpp"
#include "progress.hpp"
#include "sinusoid_curve.hpp"

namespace runsafe::cli {
namespace {

struct CurveArgs {
  std::string lang = "en";  // --lang: the language of its messages
  std::string vehicle_config = "{}";
  double f_min = 0.2, f_max = 5.0;
  int points = 25;
  double duration = 20.0, ramp = 2.0, rel_tol = 0.01;
  unsigned threads = 2;
  std::string out;
  std::string figure_format = "svg";  ///< svg, png or pdf (a report's figure)
  // the 1999-type edition (the old sinusoidal-wave method with this car and criterion)
  std::string edition_out, like, edition_id, title;
  double teq_min = 0.1, teq_max = 2.5, teq_step = 0.05;
};

// The limit amplitude against frequency (log-log) through the figure layer: one line per
// criterion, the damped lateral/roll modes as vertical rules, the minimum ringed.
std::string sinusoid_curve_svg(const SinusoidCurve& c, const std::string& title) {
  figure::Figure f;
  f.title = title;
  f.width = 900;
  f.panel_height = 430;
  figure::Panel& p = f.panels.emplace_back();
  p.x.label = "frequency of the rail acceleration [Hz]";
  p.y.label = "limit amplitude of the rail acceleration [m/s²]";
  p.x.log = p.y.log = true;
  if (!c.options.frequencies.empty()) {
    p.x.min = c.options.frequencies.front();
    p.x.max = c.options.frequencies.back();
  }
  figure::Series lift, lat;
  lift.label = fmt::format("wheel lift {:g} mm", c.lift_limit * 1e3);
  lift.style = figure::Style{"#0072B2", 2.0, "", "circle"};
  lat.label = fmt::format("lateral wheel/rail displacement {:g} mm", c.lateral_limit * 1e3);
  lat.style = figure::Style{"#D55E00", 2.0, "9 4", "square"};
  for (const auto& q : c.points) {
    if (q.lift_amplitude > 0) lift.x.push_back(q.frequency), lift.y.push_back(q.lift_amplitude);
    if (q.lateral_amplitude > 0) lat.x.push_back(q.frequency), lat.y.push_back(q.lateral_amplitude);
  }
  p.series = {lift, lat};
  const double f0 = p.x.min.value_or(0), f1 = p.x.max.value_or(1e300);
  bool first = true;
  for (double m : c.modes)
    if (m >= f0 && m <= f1) {
      figure::Rule r;
      r.value = m;
      r.vertical = true;
      r.label = fmt::format("{:.2f} Hz", m);
      r.style = figure::Style{"#777777", 1.0, "4 4", ""};
      if (first) {  // one legend entry says what the dashed verticals are
        figure::Series key;
        key.label = "damped lateral/roll modes (labelled in Hz)";
        key.style = r.style;
        p.series.push_back(key);
        first = false;
      }
      p.rules.push_back(std::move(r));
    }
  if (!c.points.empty()) {
    const auto& m = c.points[c.minimum()];
    if (m.governing_amplitude() > 0)
      p.marks.push_back(figure::Mark{m.frequency, m.governing_amplitude(),
                                     fmt::format("minimum {:.3g} m/s² at {:.2f} Hz", m.governing_amplitude(), m.frequency),
                                     "#000000", true, true});
  }
  return figure::render(f).svg;
}

// YAML double-quoted scalar (JSON escaping is a subset of YAML's).
std::string yq(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

// SI of the steady-state response to the crest acceleration A·sin(2πt/T) under `def` (closed
// form, the old method's "infinitely many cycles"): per oscillator period Tn the displacement
// amplitude A/√((ωn² − ω²)² + (2hωnω)²), times ωn (PSV) or ω (SV), integrated by the trapezoid
// rule over def's period grid and scaled by def.factor(). In m/s (per_range) or m.
double steady_sinusoid_si(double A, double T, const SiDefinition& def) {
  const double w = 2 * std::numbers::pi / T;
  const std::vector<double> tn = period_grid(def.t1, def.t2, def.step);
  double s = 0.0;
  for (std::size_t i = 0; i < tn.size(); ++i) {
    const double wn = 2 * std::numbers::pi / tn[i], h = def.damping;
    const double sd = A / std::sqrt((wn * wn - w * w) * (wn * wn - w * w) + (2 * h * wn * w) * (2 * h * wn * w));
    const double v = (def.spectrum == SpectrumKind::SV ? w : wn) * sd;
    s += (i == 0 || i + 1 == tn.size() ? 0.5 : 1.0) * v;
  }
  return s * def.step * def.factor();
}

std::string command_line(const CurveArgs& a) {
  std::string c = "runsafe vehicle-curve";
  if (a.vehicle_config != "{}") c += " --vehicle-config '" + a.vehicle_config + "'";
  c += fmt::format(" --duration {:g} --ramp {:g} --rel-tol {:g}", a.duration, a.ramp, a.rel_tol);
  // quoted as runsafe derive quotes its --title (derive_command_line)
  auto quote = [](const std::string& v) {
    return v.find_first_of(" {\"'") == std::string::npos ? v : "\"" + v + "\"";
  };
  if (!a.edition_out.empty())
    c += fmt::format(" --edition-out {} --like {}{}{} --teq-min {:g} --teq-max {:g} --teq-step {:g}", a.edition_out,
                     a.like, a.edition_id.empty() ? "" : " --edition-id " + a.edition_id,
                     a.title.empty() ? "" : " --title " + quote(a.title), a.teq_min, a.teq_max, a.teq_step);
  else
    c += fmt::format(" --f-min {:g} --f-max {:g} --points {}", a.f_min, a.f_max, a.points);
  return c + " --out " + a.out;
}

// The old (1999) method with this car and criterion: at each T_eq, the limit amplitude of a
// crest sinusoid of period T_eq from the model, then the SI of that sinusoid (steady state).
int write_edition(const CurveArgs& a, const MultibodyModel& model) {
  if (a.like.empty()) throw Error("--edition-out needs --like EDITION.yaml (the edition whose document, SI definition and clauses it shares)");
  const NamedCar car = named_car(a.vehicle_config);
  // " (id)" after "the multibody car's": which car, where the file names no other
  const std::string car_tag = car.id.empty() ? "" : " (" + car.id + ")";
  // basis.vehicle_file: the file and its hash, found before the curve is computed
  const EditionVehicleFile car_file = car_in_edition(car, a.edition_out);
  const Edition like = load_edition(a.like);
  if (like.response.index != IndexKind::SI) throw Error(fmt::format("--like {}: not an SI edition", a.like));
  const SiDefinition& si = like.response.si;
  std::vector<double> teq = period_grid(a.teq_min, a.teq_max, a.teq_step);
  SinusoidCurveOptions o;
  for (auto it = teq.rbegin(); it != teq.rend(); ++it) o.frequencies.push_back(1.0 / *it);  // ascending
  o.duration = a.duration;
  o.ramp = a.ramp;
  o.rel_tol = a.rel_tol;
  o.threads = a.threads;
  Progress progress(fmt::format("vehicle-curve: limit sinusoids at {} periods", o.frequencies.size()));
  const SinusoidCurve c = call_plugin("vehicle 'multibody'", [&] { return sinusoid_curve(model, o); });
  progress.stop();
  std::vector<double> amp(teq.size()), values(teq.size());
  std::vector<std::string> gov(teq.size());
  for (std::size_t j = 0; j < teq.size(); ++j) {
    const auto& p = c.points[teq.size() - 1 - j];
    if (p.governing() == "none")
      throw Error(fmt::format("vehicle-curve: no limit amplitude at T_eq = {:g} s (f = {:g} Hz)", teq[j], p.frequency));
    amp[j] = p.governing_amplitude();
    gov[j] = p.governing();
    values[j] = 100.0 * steady_sinusoid_si(amp[j], teq[j], si);
  }
  const std::string id = !a.edition_id.empty() ? a.edition_id : std::filesystem::path(a.edition_out).stem().string();
  auto join = [](const std::vector<double>& v, const char* f) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt::format(fmt::runtime(f), v[i]);
    return s;
  };
  std::string y = fmt::format(
      "# Sinusoidal-wave SI limit of the {} standard reconstructed with the MULTIBODY car (runsafe\n"
      "# vehicle-curve): at each T_eq the limit amplitude of a crest sinusoid of period T_eq from the\n"
      "# model (25 mm wheel lift / 70 mm lateral), then the SI of that sinusoid, as the old method did.\n"
      "{}# NOT the printed curve. Regenerate with:\n#   {}\n",
      like.year, car.file.empty() ? "" : fmt::format("# The car: {} (\"{}\").\n", car.file, car.title),
      command_line(a));
  y += "schema: runsafe-edition/1\n";
  y += fmt::format("id: {}\n", id);
  y += fmt::format("title: {}\n", yq(!a.title.empty() ? a.title
                                                      : "Sinusoidal-wave SI limit reconstructed with the multibody vehicle: "
                                                        "limit sinusoid from the model, not the printed curve"));
  y += fmt::format("document: {}\npublisher: {}\nyear: {}\nstatus: reconstructed\n", yq(like.document), yq(like.publisher), like.year);
  y += "scope:\n  levels: [";
  for (std::size_t i = 0; i < like.levels.size(); ++i) y += (i ? ", " : "") + like.levels[i];
  y += fmt::format("]\n  source: {}\n", yq(like.levels_source));
  y += fmt::format("basis:\n  kind: standard\n  vehicle: {}\n{}  criterion: {}\n", yq("multibody 1.1.0" + car_tag),
                   edition_vehicle_file_yaml(car_file),
                   yq(fmt::format("{:g} mm wheel lift or {:g} mm lateral wheel/rail displacement, whichever a crest sinusoid "
                                  "reaches at the lower amplitude",
                                  model.input().lift_limit * 1e3, model.input().lateral_limit * 1e3)));
  y += "plugin: {name: si-envelope, min_version: \"1.0.0\"}\nindex: SI\n";
  y += fmt::format(
      "si_definition: {{spectrum: {}, damping: {}, t1_s: {}, t2_s: {}, step_s: {},\n"
      "                normalisation: {}, rule: {}}}\n",
      spectrum_kind_name(si.spectrum), si.damping, si.t1, si.t2, si.step,
      si.normalisation == SiNormalisation::per_range ? "per_range" : "none", si.rule);
  y += fmt::format("structure: {{damping: {}}}\nresponse: {{input_filter: none, unit: {}}}\ncombination: max\n",
                   like.response.structure_damping, si.display_unit());
  y += fmt::format("teq_range_s: [{:g}, {:g}]\n", teq.front(), teq.back());
  y += "clauses:\n";
  for (const char* k : {"response", "limit", "verdict"}) {
    std::string text = like.clause(k);
    if (std::string(k) == "limit") text += "; here with the multibody car's" + car_tag + " limit sinusoid instead of Eq. 2.4";
    y += fmt::format("  {}: {}\n", k, yq(text));
  }
  y += fmt::format("limit:\n  teq_s: [{}]\n  values: [{}]\n  unit: {}\n  interpolation: linear\n", join(teq, "{:.4g}"),
                   join(values, "{:.6g}"), si.display_unit());
  y += fmt::format(
      "  source: {}\n",
      yq(fmt::format("reconstructed by runsafe vehicle-curve (engine {}): SI_L(T_eq) = SI of the steady sinusoid "
                     "A(1/T_eq) sin(2 pi t/T_eq), A the multibody car's{} limit amplitude of a {:g} s crest sinusoid "
                     "(raised-cosine ramp {:g} s) at frequency 1/T_eq; not the printed 1999 curve",
                     kEngineVersion, car_tag, a.duration, a.ramp)));
  y += "assumptions:\n";
  auto assumption = [&](const std::string& aid, const std::string& text, const std::vector<std::string>& alts) {
    y += fmt::format("  - id: {}\n    text: {}\n    alternatives: [", aid, yq(text));
    for (std::size_t i = 0; i < alts.size(); ++i) y += (i ? ", " : "") + yq(alts[i]);
    y += "]\n";
  };
  assumption("method-reconstruction",
             "SI_L is the SI of the limit sinusoid of period T_eq at the crest (the old method as Luo 2008 describes "
             "it), the limit amplitude from the multibody car" + car_tag +
                 " instead of Eq. 2.4; the printed 1999 curve was not available",
             {"digitise the 1999 standard's limit line", "the Eq. 2.4 reconstruction (edition " + like.id + ")"});
  assumption("sinusoid-duration",
             fmt::format("the vehicle limit is found on a {:g} s sinusoid with a {:g} s raised-cosine ramp, from rest; the "
                         "cycle count RTRI used was not found",
                         a.duration, a.ramp),
             {"10 s", "a fixed number of cycles", "steady state"});
  assumption("sinusoid-steady-state", "the SI of the limit sinusoid uses the steady-state oscillator amplitudes",
             {"the SI of the finite sinusoid the vehicle saw"});
  assumption("vehicle-criterion",
             fmt::format("the limit amplitude is the lower of the {:g} mm lift and the {:g} mm lateral limits; a run in which "
                         "the car overturns or leaves the rail first counts as reaching it ({})",
                         model.input().lift_limit * 1e3, model.input().lateral_limit * 1e3, model.describe()),
             {"the lift criterion alone", "a wheel-load or derailment-quotient criterion (not modelled)"});
  assumption("combination", "several design motions of a ground class combine by their maximum (conservative)",
             {"mean of the design motions"});
  y += "provenance:\n";
  auto prov = [&](const std::string& k, const std::string& v) { y += fmt::format("  {}: {}\n", k, yq(v)); };
  prov("command", command_line(a));
  prov("engine_version", kEngineVersion);
  prov("like_edition", fmt::format("{} ({}, sha256 {})", like.id, std::filesystem::path(a.like).filename().string(), like.file_sha256));
  prov("vehicle_description", model.describe());
  for (const auto& p : model.parameters())
    prov("vehicle_param_" + p.name, fmt::format("{:.6g} {} ({}: {})", p.value, p.unit, p.status, p.source));
  prov("limit_amplitude_mps2", join(amp, "{:.5g}"));
  std::string g;
  for (std::size_t j = 0; j < teq.size(); ++j) g += fmt::format("{}{:g}:{}", j ? ", " : "", teq[j], gov[j]);
  prov("governing_criterion", g);
  prov("vehicle_simulations", fmt::format("{}", c.runs));
  write_text_file(a.edition_out, y);
  write_text_file(a.out + ".csv", sinusoid_curve_csv(c, model.describe()));
  write_text_file(a.out + ".svg", sinusoid_curve_svg(c, "Limit sinusoid per T_eq (1999-type edition), multibody car" + car_tag));
  std::cout << fmt::format("{}: SI_L {:.1f}-{:.1f} cm/s over T_eq {:g}-{:g} s ({} simulations); wrote {}, {}.csv, {}.svg\n", id,
                           *std::min_element(values.begin(), values.end()), *std::max_element(values.begin(), values.end()),
                           teq.front(), teq.back(), c.runs, a.edition_out, a.out, a.out);
  return 0;
}

int run(const CurveArgs& a) {
  require_strict_vehicle_config(a.vehicle_config);
  if (!(std::isfinite(a.f_min) && std::isfinite(a.f_max) && a.f_min > 0 && a.f_max > a.f_min))
    throw Error(fmt::format("--f-min/--f-max: need 0 < f-min < f-max, got {} and {}", a.f_min, a.f_max));
  if (a.points < 2 || a.points > 400)
    throw Error(fmt::format("--points must be in [2, 400], got {}", a.points));
  if (a.out.empty()) throw Error("vehicle-curve: --out PREFIX is required");
  if (!a.title.empty() && a.edition_out.empty()) throw Error("vehicle-curve: --title is the edition's title: give it with --edition-out");
  const auto model = call_plugin("vehicle 'multibody' (--vehicle-config)", [&] {
    return make_multibody_model(a.vehicle_config,
                                resolve_data_directory(DataKind::vehicles).path.string());
  });
  if (!a.edition_out.empty()) return write_edition(a, *model);
  SinusoidCurveOptions o;
  for (int i = 0; i < a.points; ++i)
    o.frequencies.push_back(a.f_min * std::pow(a.f_max / a.f_min, i / double(a.points - 1)));
  o.duration = a.duration;
  o.ramp = a.ramp;
  o.rel_tol = a.rel_tol;
  o.threads = a.threads;
  Progress progress(fmt::format("vehicle-curve: {} frequencies", o.frequencies.size()));
  const SinusoidCurve c = call_plugin("vehicle 'multibody'", [&] { return sinusoid_curve(*model, o); });
  progress.stop();
  write_text_file(a.out + ".csv", sinusoid_curve_csv(c, model->describe()));
  const std::string ext = "." + a.figure_format;  // .png / .pdf: converted by rsvg-convert
  write_figure(a.out + ext, sinusoid_curve_svg(c, fmt::format("Sinusoidal derailment limit, multibody car ({} s "
                                                              "sinusoid from rest)",
                                                              a.duration)));
  const auto& m = c.points[c.minimum()];
  const auto& last = c.points.back();
  std::cout << fmt::format(
      "sinusoidal limit curve, {} frequencies {:g}-{:g} Hz, {} simulations\n"
      "minimum {:.3g} m/s2 at {:.2f} Hz ({}); at {:.2f} Hz {:.3g} m/s2 ({}), {:.1f} x the minimum\n"
      "damped lateral/roll modes below 5 Hz (with creep):",
      c.points.size(), a.f_min, a.f_max, c.runs, m.governing_amplitude(), m.frequency, m.governing(),
      last.frequency, last.governing_amplitude(), last.governing(),
      m.governing_amplitude() > 0 ? last.governing_amplitude() / m.governing_amplitude() : 0.0);
  for (double f : c.modes) std::cout << fmt::format(" {:.3g}", f);
  std::cout << fmt::format(" Hz\nwrote {}.csv, {}{}\n", a.out, a.out, ext);
  return 0;
}

const Registrar reg_vehicle_curve("vehicle-curve", 46, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CurveArgs>();
  auto* c = app.add_subcommand(
      "vehicle-curve",
      "Sinusoidal derailment-limit curve of the multibody car (limit amplitude vs frequency)");
  c->add_option("--vehicle-config", args->vehicle_config,
                "multibody parameters as JSON ({\"vehicle_file\": PATH} and/or overrides)")
      ->capture_default_str();
  c->add_option("--f-min", args->f_min, "lowest frequency [Hz]")->capture_default_str();
  c->add_option("--f-max", args->f_max, "highest frequency [Hz]")->capture_default_str();
  c->add_option("--points", args->points, "frequencies, log-spaced")->capture_default_str();
  c->add_option("--duration", args->duration, "sinusoid length [s]")->capture_default_str();
  c->add_option("--ramp", args->ramp, "raised-cosine ramp at the start [s]")->capture_default_str();
  c->add_option("--rel-tol", args->rel_tol, "relative bisection tolerance of each limit")
      ->capture_default_str();
  c->add_option("--threads", args->threads, "1 or 2 (one criterion per thread; same result)")
      ->capture_default_str();
  c->add_option("--out", args->out, "output prefix: PREFIX.csv, PREFIX.svg")->required();
  c->add_option("--figure-format", args->figure_format,
                "svg (default), png or pdf: the curve figure's format (png/pdf converted by rsvg-convert)")
      ->check(CLI::IsMember({"svg", "png", "pdf"}));
  c->add_option("--edition-out", args->edition_out,
                "also write a 1999-type sinusoidal-wave edition: SI of the limit sinusoid of period T_eq "
                "(frequencies 1/T_eq instead of --f-min/--f-max/--points)");
  c->add_option("--like", args->like, "with --edition-out: the SI edition whose document, SI definition and clauses it shares");
  c->add_option("--edition-id", args->edition_id, "with --edition-out: the edition id (default: the file name)");
  c->add_option("--title", args->title,
                "with --edition-out: the edition title (default: a generic multibody title; name the car and "
                "what it misses, as runsafe derive --title does)");
  c->add_option("--teq-min", args->teq_min, "with --edition-out: first T_eq [s]")->capture_default_str();
  c->add_option("--teq-max", args->teq_max, "with --edition-out: last T_eq [s]")->capture_default_str();
  c->add_option("--teq-step", args->teq_step, "with --edition-out: T_eq step [s]")->capture_default_str();
  c->footer("Example:\n  runsafe vehicle-curve --out docs/derived/multibody-sinusoid-curve");
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace

// The car a --vehicle-config names by its "vehicle_file" (empty: the default coach, which the
// texts call "the multibody car", as they did before a second car existed).
void require_strict_vehicle_config(const std::string& vehicle_config) {
  (void)parse_json_strict(vehicle_config, "--vehicle-config");
}

NamedCar named_car(const std::string& vehicle_config) {
  require_strict_vehicle_config(vehicle_config);
  NamedCar car;
  const auto j = nlohmann::json::parse(vehicle_config, nullptr, false);  // the model parsed it already
  if (j.is_object() && j.contains("vehicle_file") && j["vehicle_file"].is_string()) {
    car.file = j["vehicle_file"].get<std::string>();
    const VehicleFile vf = call_plugin("vehicle 'multibody' (--vehicle-config)", [&] { return load_vehicle_file(car.file); });
    car.id = vf.id;
    car.title = vf.title;
  } else if (j.is_object() && !j.contains("vehicle_yaml")) {
    car.default_file = (resolve_data_directory(DataKind::vehicles).path / kDefaultVehicleFile).string();
  }
  return car;
}

EditionVehicleFile car_in_edition(const NamedCar& car, const std::filesystem::path& edition_out) {
  if (!car.file.empty()) return edition_vehicle_file(edition_out, car.file);
  if (car.default_file.empty()) return {};
  try {
    return edition_vehicle_file(edition_out, car.default_file);
  } catch (const Error&) {
    return {};  // outside the root, or unreadable (the model itself then says so)
  }
}

}  // namespace runsafe::cli

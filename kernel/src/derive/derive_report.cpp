// Outputs of a derivation: edition YAML, per-motion CSV, Markdown stability report, SVG plot.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "runsafe/derive.hpp"
#include "runsafe/figure.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"

namespace runsafe {
namespace {

// A YAML double-quoted scalar: JSON string escaping is a subset of YAML's.
std::string q(const std::string& s) { return nlohmann::json(s).dump(); }

std::string join_numbers(const std::vector<double>& v, const char* fmtspec) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += fmt::format(fmt::runtime(fmtspec), v[i]);
  }
  return s;
}

// Round-trip numbers: the loader must read back exactly the definition the limit was derived with.
std::string si_text(const SiDefinition& si) {
  return fmt::format(
      "{{spectrum: {}, damping: {}, t1_s: {}, t2_s: {}, step_s: {},\n"
      "                normalisation: {}, rule: {}}}",
      spectrum_kind_name(si.spectrum), si.damping, si.t1, si.t2, si.step,
      si.normalisation == SiNormalisation::per_range ? "per_range" : "none", si.rule);
}

// Whether the derivation names the governing criterion of its points (DeriveOptions::governing).
bool has_governing(const Derivation& d) {
  return std::any_of(d.points.begin(), d.points.end(), [](const DerivePoint& p) { return !p.governing.empty(); });
}

std::string search_text(const LimitSearchOptions& o) {
  std::string s = fmt::format("scan x{:g} from the quiet acceleration {:g} m/s2", o.scan_factor, o.quiet_acceleration);
  if (search_is_guided(o))
    s = fmt::format("ratio-guided scan from the quiet acceleration {:g} m/s2 (next factor 0.98/ratio, clamped to "
                    "[1.02, {:g}]; x{:g} when the ratio is 0)",
                    o.quiet_acceleration, o.max_jump, o.scan_factor);
  return s + fmt::format(", bisection rel. tol {:g}, probes above {}", o.rel_tol, join_numbers(o.probe_above, "{:g}"));
}

}  // namespace

std::string derivation_edition_yaml(const Derivation& d, const DeriveOutputInfo& info) {
  const bool pv = info.index == "PV";
  if (!pv && info.index != "SI") throw Error("derive: index must be SI or PV, got " + info.index);
  std::vector<double> values;
  for (const auto& r : d.envelope) {
    if (r.n == 0)
      throw Error(fmt::format("derive: no motion gives a limit at T_eq = {:g} s; cannot write an "
                              "edition (shrink the T_eq grid or check the vehicle)", r.teq));
    values.push_back((pv ? r.pv_min : r.si_min) * 100.0);  // m/s → cm/s (or m → cm)
  }
  const std::vector<double> envelope_values = values;
  const bool design = info.curve == "design";
  if (!design && info.curve != "envelope")
    throw Error("derive: --curve must be envelope or design, got " + info.curve);
  DesignCurve dc;
  if (design) {
    dc = design_curve(envelope_values);
    values = dc.values;
  }
  const ResponseDefinition def = d.options.response(pv ? IndexKind::PV : IndexKind::SI);
  const std::string unit = def.unit();
  const std::string quantity = pv ? "PV_L" : "SI_L";
  // Everything that names a standard or a paper comes from the edition template (data).
  const EditionTemplate& tp = info.edition_template;
  // The car of a vehicle file, named beside the model (issue 21); without one the texts are what
  // they were (the coach's editions stay byte-identical).
  const std::string car =
      info.car_id.empty() ? std::string() : fmt::format(" (car {}, {})", info.car_id, info.car_file);
  const std::string source = fmt::format(
      "derived by runsafe derive (engine {}) with the {} vehicle model{} and motion set '{}': lower "
      "envelope over {} motions of {} = k x {}(crest), k the limit magnification of the vehicle "
      "simulation ({}){}; NOT read from {}",
      info.engine_version, info.vehicle_name, car, info.motion_set_id, d.labels.size(), quantity,
      pv ? "PV" : "SI", tp.method,
      design ? fmt::format("; the values are the smooth design curve under that envelope ({} clip-and-smooth "
                           "passes in log space, then x{:.4f} so that no value lies above the envelope)",
                           dc.passes, dc.shift)
             : "",
      tp.not_from);
  std::string y;
  y += fmt::format(
      "# {} derived by `runsafe derive` — a curve computed by this engine with the {} vehicle\n"
      "# model and the motion set {}, NOT the curve printed in the standard (whose numbers were\n"
      "# not available). {}.{}Regenerate with:\n#   {}\n",
      quantity, info.vehicle_name, info.motion_set_id,
      design ? "A smooth design curve under the envelope (minimum over the motions) at each T_eq"
             : "Lower envelope over the motions at each T_eq",
      // the car of a vehicle file on a line of its own (editions without one keep their text)
      info.car_file.empty() ? std::string(" ") : fmt::format("\n# The car: {} (\"{}\").\n# ", info.car_file, info.car_title),
      info.command_line);
  y += "schema: runsafe-edition/1\n";
  y += fmt::format("id: {}\n", info.edition_id);
  y += fmt::format("title: {}\n", q(info.title));
  y += fmt::format("document: {}\n", q(tp.document));
  y += fmt::format("publisher: {}\n", q(tp.publisher));
  y += fmt::format("year: {}\n", tp.year);
  // A curve computed here is `derived` (docs/authoring-editions.md, "Data status"): every verdict
  // on it is indicative. The level scope is the check's, not the derivation's (which scales every
  // motion to 100 gal): the running-safety SI check is an L1 check.
  y += "status: derived\n";
  y += "scope:\n  levels: [L1]\n";
  y += "  source: \"Luo 2008 §4: the nomogram's response-SI curves are computed with the L1 "
       "design motions of each ground class; JSCE Proc. Earthquake Eng. vol. 28 p. 131: railway structures "
       "are checked for running safety during L1 earthquakes (L1地震時); no source found extends the check to "
       "L2\"\n";
  y += fmt::format("basis:\n  kind: {}\n  vehicle: {}\n{}  criterion: {}\n", pv ? "index-study" : "standard",
                   q(fmt::format("{} {}{}", info.vehicle_name, info.vehicle_version,
                                 info.car_id.empty() ? "" : " (" + info.car_id + ")")),
                   edition_vehicle_file_yaml({info.vehicle_file_path, info.vehicle_file_sha256}),
                   q("the vehicle model's governing criterion (see the assumption vehicle-criterion)"));
  y += fmt::format("plugin: {{name: {}, min_version: \"{}\"}}\n", info.plugin_name, info.plugin_min_version);
  y += fmt::format("index: {}\n", info.index);
  y += fmt::format("si_definition: {}\n", si_text(d.options.si));
  y += fmt::format("structure: {{damping: {}}}\n", def.structure_damping);
  y += fmt::format("response: {{input_filter: {}{}, unit: {}}}\n",
                   def.input_filter.enabled()
                       ? fmt::format("{{highpass_hz: {}, order: {}}}", def.input_filter.highpass_hz, def.input_filter.order)
                       : std::string("none"),
                   pv ? fmt::format(", pv_baseline: {}{}", baseline_name(def.pv_baseline),
                                    def.pv_velocity == PvVelocity::relative ? ", pv_velocity: relative" : "")
                      : std::string(),
                   unit);
  y += "combination: max\n";
  y += fmt::format("teq_range_s: [{:g}, {:g}]\n", d.teq.front(), d.teq.back());
  y += "clauses:\n";
  const EditionTarget& target = tp.target(pv ? "pv" : "si");
  y += fmt::format("  response: {}\n", q(target.clause_response));
  y += fmt::format("  limit: {}\n", q(target.clause_limit));
  y += fmt::format("  verdict: {}\n", q(target.clause_verdict));
  y += "limit:\n";
  y += fmt::format("  teq_s: [{}]\n", join_numbers(d.teq, "{:.4g}"));
  y += fmt::format("  values: [{}]\n", join_numbers(values, "{:.6g}"));
  y += fmt::format("  unit: {}\n", unit);
  y += "  interpolation: linear\n";
  y += fmt::format("  source: {}\n", q(source));
  y += "assumptions:\n";
  auto assumption = [&](const std::string& id, const std::string& text, std::vector<std::string> alts) {
    y += fmt::format("  - id: {}\n    text: {}\n    alternatives: [", id, q(text));
    for (std::size_t i = 0; i < alts.size(); ++i) y += (i ? ", " : "") + q(alts[i]);
    y += "]\n";
  };
  assumption(
      "derived-curve",
      fmt::format("{} is derived by this engine with the {} vehicle model{} and the motion set "
                  "'{}', not read from {}",
                  quantity, info.vehicle_name, car, info.motion_set_id, tp.not_from),
      tp.derived_curve_alternatives);
  if (design)
    assumption("design-curve",
               fmt::format("the limit is a smooth design curve under the lower envelope (minimum over the "
                           "motions at each T_eq): {} passes of clip-to-envelope and 3-point binomial "
                           "smoothing of log {}, then scaled by {:.4f}; never above the envelope (largest "
                           "shortfall {:.1f} %, mean {:.1f} %); the envelope itself is in provenance.envelope_values",
                           dc.passes, quantity, dc.shift, 100 * dc.max_shortfall, 100 * dc.mean_shortfall),
               {"the lower envelope itself", "a fitted curve shifted down", "mean minus one standard deviation"});
  else
    assumption("envelope", "the limit is the lower envelope (minimum) over the motions at each T_eq",
               {"mean over the motions", "mean minus one standard deviation"});
  assumption(
      "vehicle-criterion",
      fmt::format("the limit magnification is where the vehicle's governing criterion ratio "
                  "first reaches 1 ({}); {}",
                  info.vehicle_description,
                  // the fixed scan keeps its text (editions derived with it stay byte-identical)
                  search_is_guided(d.options.search)
                      ? search_text(d.options.search)
                      : fmt::format("scan factor {:g}, bisection to {:g}", d.options.search.scan_factor,
                                    d.options.search.rel_tol)),
      tp.vehicle_criterion_alternatives);
  assumption("vehicle-input",
             fmt::format("vehicle input: crest absolute acceleration high-passed at {:g} Hz "
                         "(zero-phase Butterworth order {}); {} computed from the {} crest acceleration",
                         d.options.highpass_hz, d.options.highpass_order, info.index,
                         d.options.si_from_filtered ? "high-passed" : "unfiltered"),
             {"causal filter", d.options.si_from_filtered ? "index from the unfiltered crest" : "index from the high-passed crest"});
  assumption("normalisation",
             tp.normalisation_source.empty()
                 ? info.normalisation
                 : fmt::format("{} ({})", info.normalisation, tp.normalisation_source),
             {"no baseline correction", "linear detrending"});
  if (!pv)
    assumption("si-normalisation",
               fmt::format("SI as {} (per_range: divided by T2-T1 so that SI is in cm/s)", d.options.si.describe()),
               {"no normalisation (SI in cm)", "relative-velocity spectrum SV"});
  else if (d.options.pv_velocity == PvVelocity::relative)
    assumption("pv-definition",
               "PV = peak relative velocity of the structure (crest SDOF velocity relative to the ground), "
               "reading Luo 2008 §3.3 \"structure velocity response waves calculated by inputting the "
               "normalized seismic motions\" as the SDOF's relative velocity response",
               {"peak absolute crest velocity (Luo 2008 §2.2: \"the intensity (peak velocity) acting on the vehicle\")"});
  else
    assumption("pv-definition",
               fmt::format("PV = peak absolute crest velocity, trapezoid integral, baseline {}, reading Luo "
                           "2008 §2.2 (PV is \"the intensity (peak velocity) acting on the vehicle\")",
                           baseline_name(d.options.pv_baseline)),
               {"baseline-corrected integration",
                "peak relative velocity of the structure (Luo 2008 §3.3 \"structure velocity response waves\"; "
                "derive --pv-velocity relative)"});
  y += "provenance:\n";
  auto prov = [&](const std::string& k, const std::string& v) { y += fmt::format("  {}: {}\n", k, q(v)); };
  prov("command", info.command_line);
  prov("response_definition", def.canonical());  // checked against the declared one at load
  prov("engine_version", info.engine_version);
  prov("edition_template",
       fmt::format("{} (sha256 {})", tp.file.filename().string(), tp.file_sha256));
  prov("vehicle", fmt::format("{} {}", info.vehicle_name, info.vehicle_version));
  prov("vehicle_description", info.vehicle_description);
  for (const auto& [k, v] : info.vehicle_parameters) prov("vehicle_param_" + k, v);
  prov("motion_set", fmt::format("{} ({}, sha256 {})", info.motion_set_id, info.motion_set_file, info.motion_set_sha256));
  for (std::size_t i = 0; i < info.motions.size(); ++i)
    prov(fmt::format("motion_{:02d}", i + 1),
         fmt::format("{}: {} sha256 {} (stands in for {})", info.motions[i].label, info.motions[i].source,
                     info.motions[i].sha256, info.motions[i].stands_in_for));
  for (std::size_t i = 0; i < info.skipped.size(); ++i) prov(fmt::format("skipped_{:02d}", i + 1), info.skipped[i]);
  prov("teq_grid", fmt::format("{:g} to {:g} s, {} values", d.teq.front(), d.teq.back(), d.teq.size()));
  prov("structure", fmt::format("linear SDOF, h = {:g}, exact piecewise-linear recurrence", d.options.structure_damping));
  prov("search", search_text(d.options.search));
  prov("mean_cov_si_l", fmt::format("{:.4f}", d.mean_si_cov));
  prov("mean_cov_pv_l", fmt::format("{:.4f}", d.mean_pv_cov));
  prov("non_monotonic_points", fmt::format("{} of {}", d.non_monotonic, d.points.size()));
  prov("vehicle_simulations", fmt::format("{}", d.vehicle_runs));
  std::string gov;
  for (const auto& r : d.envelope) {
    if (!gov.empty()) gov += ", ";
    gov += fmt::format("{:g}:{}", r.teq, d.labels[pv ? r.pv_governing : r.si_governing]);
  }
  prov("governing_motion", gov);
  if (design) prov("envelope_values", join_numbers(envelope_values, "{:.6g}"));
  if (has_governing(d)) {
    std::string crit;
    for (std::size_t j = 0; j < d.envelope.size(); ++j) {
      const auto& r = d.envelope[j];
      if (r.n == 0) continue;
      if (!crit.empty()) crit += ", ";
      crit += fmt::format("{:g}:{}", r.teq, d.at(pv ? r.pv_governing : r.si_governing, j).governing);
    }
    prov("governing_criterion", crit);
  }
  return y;
}

std::string derivation_csv(const Derivation& d) {
  const bool gov = has_governing(d);
  std::string s = "motion,teq_s,k,si_crest,pv_crest_cm_s,si_limit,pv_limit_cm_s,si_unit,crest_peak_gal,status,vehicle_runs,note";
  s += gov ? ",governing\n" : "\n";
  const std::string unit = d.options.si.display_unit();
  for (const auto& p : d.points) {
    s += fmt::format("{},{:.4g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.5g},{},{},{}", d.labels[p.motion],
                     p.teq, p.k, p.si_crest * 100, p.pv_crest * 100, p.si_limit * 100, p.pv_limit * 100,
                     unit, p.crest_peak * 100, p.status, p.vehicle_runs, q(p.note));
    s += gov ? "," + p.governing + "\n" : "\n";
  }
  return s;
}

std::string derivation_svg(const Derivation& d, const std::string& design) {
  figure::Figure f;
  f.width = 1100;
  f.columns = 2;
  f.panel_height = 360;
  f.shared_legend = true;
  f.title = "Limits per motion, their lower envelope and the spread (CoV) over T_eq";
  for (int panel = 0; panel < 2; ++panel) {
    const bool pv = panel == 1;
    const ResponseDefinition def = d.options.response(pv ? IndexKind::PV : IndexKind::SI);
    const std::string sym = pv ? "PV_L" : "SI_L";
    figure::Panel& p = f.panels.emplace_back();
    p.title = fmt::format("({}) {} per motion and envelope; mean CoV {:.3f}", pv ? "b" : "a", sym,
                          pv ? d.mean_pv_cov : d.mean_si_cov);
    p.x.label = "Equivalent natural period T_eq [s]";
    p.y.label = fmt::format("{} [{}]", sym, def.unit());
    p.y2 = figure::Axis{"CoV of the motions' limits [–]", 0.0, 1.0};
    for (std::size_t m = 0; m < d.labels.size(); ++m) {
      figure::Series s;
      s.label = d.labels[m];
      s.style = figure::series_style(m, 1.3);
      for (std::size_t j = 0; j < d.teq.size(); ++j) {
        const auto& q = d.at(m, j);
        if (q.status == "no-limit") continue;
        s.x.push_back(q.teq);
        s.y.push_back(100 * (pv ? q.pv_limit : q.si_limit));
      }
      p.series.push_back(std::move(s));
    }
    figure::Series env, cov;
    env.label = "lower envelope (the limit)";
    env.style = figure::Style{"#000000", 3.0, "", ""};
    cov.label = "CoV over the motions (right axis)";
    cov.style = figure::Style{"#555555", 2.0, "10 3 2 3", ""};
    cov.right_axis = true;
    for (const auto& r : d.envelope) {
      if (r.n == 0) continue;
      env.x.push_back(r.teq);
      env.y.push_back(100 * (pv ? r.pv_min : r.si_min));
      cov.x.push_back(r.teq);
      cov.y.push_back(std::min(1.0, pv ? r.pv_cov : r.si_cov));
    }
    p.series.push_back(std::move(env));
    if (design == (pv ? "PV" : "SI")) {
      std::vector<double> e;
      for (const auto& r : d.envelope)
        if (r.n > 0) e.push_back(pv ? r.pv_min : r.si_min);
      if (e.size() == d.envelope.size() && e.size() >= 3) {
        const DesignCurve dc = design_curve(e);
        figure::Series s;
        s.label = "design curve (smoothed under the envelope)";
        s.style = figure::Style{"#000000", 2.5, "9 4", ""};
        for (std::size_t j = 0; j < e.size(); ++j) {
          s.x.push_back(d.envelope[j].teq);
          s.y.push_back(100 * dc.values[j]);
        }
        p.series.push_back(std::move(s));
      }
    }
    p.series.push_back(std::move(cov));
  }
  return figure::render(f).svg;
}

std::string derivation_report_markdown(const Derivation& d, const DeriveOutputInfo& info,
                                       const std::string& svg_name) {
  const std::string unit = d.options.si.display_unit();
  std::string s = fmt::format("# Stability of SI_L and PV_L — motion set `{}`, vehicle `{}`\n\n",
                              info.motion_set_id, info.vehicle_name);
  s += fmt::format(
      "Derived by `runsafe derive` ({}); these are this engine's numbers with the named vehicle "
      "model, not read from {}.\n\n",
      info.edition_template.method, info.edition_template.not_from);
  s += fmt::format("Command: `{}`\n\n", info.command_line);
  s += fmt::format("- Vehicle: {}\n", info.vehicle_description);
  s += fmt::format("- SI definition: {}\n", d.options.si.describe());
  s += fmt::format("- Structure: SDOF h = {:g}; vehicle input high-passed at {:g} Hz (order {})\n",
                   d.options.structure_damping, d.options.highpass_hz, d.options.highpass_order);
  if (d.options.pv_velocity == PvVelocity::relative)  // the default adds no line (reports unchanged)
    s += "- PV definition: peak **relative** velocity of the structure (crest SDOF u̇), not the absolute "
         "crest velocity (`--pv-velocity relative`)\n";
  s += fmt::format("- T_eq grid: {:g}–{:g} s ({} values); {} motions; {} vehicle simulations\n",
                   d.teq.front(), d.teq.back(), d.teq.size(), d.labels.size(), d.vehicle_runs);
  s += fmt::format("- **Mean coefficient of variation: SI_L {:.3f}, PV_L {:.3f}**{}\n",
                   d.mean_si_cov, d.mean_pv_cov,
                   info.edition_template.reference_cov.empty()
                       ? ""
                       : fmt::format(" ({}). The model was not tuned to match.",
                                     info.edition_template.reference_cov));
  s += fmt::format("- Non-monotonic limit searches: {} of {}; no limit found: {}\n", d.non_monotonic,
                   d.points.size(), d.no_limit);
  // No timings here: the report is a shipped, regenerated file and must not change between runs
  // (the command prints them; bench/bench_derive.cpp measures them).
  s += "\n";
  s += fmt::format("![SI_L and PV_L per motion with CoV]({})\n\n", svg_name);
  s += "## Motions\n\n| # | label | source | stands in for |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < info.motions.size(); ++i)
    s += fmt::format("| {} | {} | `{}` | {} |\n", i + 1, info.motions[i].label, info.motions[i].source,
                     info.motions[i].stands_in_for);
  if (!info.skipped.empty()) {
    s += "\nSkipped optional entries:\n\n";
    for (const auto& k : info.skipped) s += "- " + k + "\n";
  }
  s += fmt::format("\n## Envelope and statistics per T_eq\n\n| T_eq (s) | n | SI_L min ({0}) | SI_L mean | CoV SI_L | governs SI_L | PV_L min (cm/s) | PV_L mean | CoV PV_L | governs PV_L |\n|---|---|---|---|---|---|---|---|---|---|\n", unit);
  for (const auto& r : d.envelope)
    s += fmt::format("| {:.2f} | {} | {:.2f} | {:.2f} | {:.3f} | {} | {:.2f} | {:.2f} | {:.3f} | {} |\n", r.teq, r.n,
                     100 * r.si_min, 100 * r.si_mean, r.si_cov, r.n ? d.labels[r.si_governing] : "-",
                     100 * r.pv_min, 100 * r.pv_mean, r.pv_cov, r.n ? d.labels[r.pv_governing] : "-");
  if (has_governing(d)) {
    // which criterion governs: at every point, and at the envelope
    std::map<std::string, std::size_t> all, env;
    for (const auto& p : d.points)
      if (p.status != "no-limit") ++all[p.governing.empty() ? "-" : p.governing];
    s += "\n## Governing criterion\n\n";
    s += "The criterion whose ratio reaches 1 first at each point's limit magnification.\n\n";
    s += "| T_eq (s) | criterion at the SI_L envelope | criterion at the PV_L envelope | points governed by each criterion |\n|---|---|---|---|\n";
    for (std::size_t j = 0; j < d.envelope.size(); ++j) {
      const auto& r = d.envelope[j];
      if (r.n == 0) continue;
      std::map<std::string, std::size_t> here;
      for (std::size_t m = 0; m < d.labels.size(); ++m)
        if (d.at(m, j).status != "no-limit") ++here[d.at(m, j).governing];
      std::string counts;
      for (const auto& [k, n] : here) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", k, n);
      ++env[d.at(r.si_governing, j).governing];
      s += fmt::format("| {:.2f} | {} ({}) | {} ({}) | {} |\n", r.teq, d.at(r.si_governing, j).governing,
                       d.labels[r.si_governing], d.at(r.pv_governing, j).governing, d.labels[r.pv_governing], counts);
    }
    s += "\nOver all points: ";
    for (const auto& [k, n] : all) s += fmt::format("{} {}; ", k, n);
    s += "at the SI_L envelope: ";
    for (const auto& [k, n] : env) s += fmt::format("{} {}; ", k, n);
    s += "\n";
  }
  if (info.curve == "design") {
    const bool pv = info.index == "PV";
    std::vector<double> e;
    for (const auto& r : d.envelope) e.push_back(pv ? r.pv_min : r.si_min);
    const DesignCurve dc = design_curve(e);
    s += fmt::format(
        "\n## Design curve (the edition's limit)\n\n{} passes of clip-to-envelope and 3-point binomial smoothing "
        "of log {}, then x{:.4f}: never above the envelope; largest shortfall {:.1f} %, mean {:.1f} %.\n\n"
        "| T_eq (s) | envelope | design | design / envelope |\n|---|---|---|---|\n",
        dc.passes, pv ? "PV_L" : "SI_L", dc.shift, 100 * dc.max_shortfall, 100 * dc.mean_shortfall);
    for (std::size_t j = 0; j < e.size(); ++j)
      s += fmt::format("| {:.2f} | {:.2f} | {:.2f} | {:.3f} |\n", d.envelope[j].teq, 100 * e[j], 100 * dc.values[j],
                       dc.values[j] / e[j]);
  }
  if (!info.sensitivity.file.empty())
    s += sensitivity_report_section(info.sensitivity, d.teq.size() > 1 ? d.teq[1] - d.teq[0] : 0.0, info.index);
  s += "\n## Non-monotonic and failed searches\n\n";
  bool any = false;
  for (const auto& p : d.points)
    if (p.status != "ok") {
      any = true;
      s += fmt::format("- {} at T_eq = {:.2f} s: {} — {} (k = {:.5g})\n", d.labels[p.motion], p.teq,
                       p.status, p.note, p.k);
    }
  if (!any) s += "None.\n";
  return s;
}

void write_text_atomic(const std::filesystem::path& file, const std::string& text) {
  write_output_file(file, text);  // the shared writer: unique temp, lock, no clobbering
}

EditionVehicleFile edition_vehicle_file(const std::filesystem::path& edition_out,
                                        const std::filesystem::path& vehicle_file) {
  namespace fs = std::filesystem;
  const fs::path out = edition_out.empty() || edition_out == "-" ? fs::path("provisions/-") : edition_out;
  const fs::path root = fs::absolute(out).lexically_normal().parent_path().parent_path();
  const fs::path file = fs::absolute(vehicle_file).lexically_normal();
  const std::string rel = file.lexically_relative(root).generic_string();
  if (!is_confined_relative_path(rel))
    throw Error(fmt::format("the vehicle file {} does not lie below the data root {} of the edition {} (the folder "
                            "that holds the edition's folder): the edition names its vehicle file by a path below "
                            "that root (basis.vehicle_file), so that a bundle can carry it; put the vehicle file "
                            "into {}/vehicles/",
                            vehicle_file.string(), root.string(), out.string(), root.string()));
  return {rel, sha256_file(file)};
}

std::string edition_vehicle_file_yaml(const EditionVehicleFile& f) {
  if (f.path.empty()) return {};
  return fmt::format("  vehicle_file: {{path: {}, sha256: {}}}\n", q(f.path), f.sha256);
}

}  // namespace runsafe

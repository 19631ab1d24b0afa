// Derivation of SI_L / PV_L (Fig. 6): limit search, linearity, thread independence, manifest
// errors, the sinusoid cross-check against the si-sinusoid edition, and `runsafe derive` end to
// end. The shipped editions' re-derivation by their recorded commands: derive/shipped_editions.cpp.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>
#include <sstream>

#include "rigid_rocking.hpp"
#include "runsafe/crest.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/provision_api.hpp"
#include "runsafe/signal.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

using namespace runsafe;
using std::numbers::pi;

namespace {

// This file's short names for the shared file helpers (support/test_files.hpp).
std::filesystem::path temp_dir(const std::string& name) { return test::scratch_dir("derive_tmp", name); }
void write(const std::filesystem::path& p, const std::string& text) { test::write_file(p, text); }

VehicleRatioFn rocking_ratio(const RigidRockingModel& m) {
  return [&m](std::span<const double> a, double dt, double stop) {
    RailMotion r;
    r.acceleration.assign(a.begin(), a.end());
    r.dt = dt;
    return m.simulate(r, {false, stop}).max_ratio;
  };
}

// A deterministic "earthquake-like" motion: a sum of decaying tones.
Motion synthetic(double f1, double f2, double dt, double duration) {
  std::vector<double> a;
  for (double t = 0; t < duration; t += dt)
    a.push_back(std::exp(-0.15 * t) * std::sin(pi * t / duration) *
                (std::sin(2 * pi * f1 * t) + 0.6 * std::sin(2 * pi * f2 * t + 0.7)));
  return scale_to_pga(Motion(a, dt), 1.0);
}

}  // namespace

TEST_CASE("limit search finds k of a monotone criterion to the tolerance") {
  std::vector<double> x = {0.0, 0.3, -0.8, 0.5, 0.1};
  const double a0 = 2.7;  // criterion: ratio = peak / a0
  const VehicleRatioFn f = [&](std::span<const double> a, double, double) {
    double p = 0;
    for (double v : a) p = std::max(p, std::abs(v));
    return p / a0;
  };
  LimitSearchOptions o;
  const auto r = find_limit_magnification(x, 0.01, f, o);
  CHECK(r.status == "ok");
  CHECK(r.k == Approx(a0 / 0.8).epsilon(1.1e-4));
  CHECK(r.k >= a0 / 0.8);  // the reported k reaches the limit
  CHECK(r.vehicle_runs > 5);
  o.quiet_acceleration = 2.0;  // start the scan where the peak reaches 2.0
  const auto r2 = find_limit_magnification(x, 0.01, f, o);
  CHECK(r2.k == Approx(a0 / 0.8).epsilon(1.1e-4));
}

TEST_CASE("guided limit search: the same k in fewer runs on a smooth criterion") {
  // a multibody-like criterion: a small linear part (lateral) until a threshold, then a steep
  // superlinear rise (wheel lift), so the ratio below the limit says little about where it is
  std::vector<double> x = {0.0, 0.3, -0.8, 0.5, 0.1};
  const VehicleRatioFn f = [](std::span<const double> a, double, double) {
    double p = 0;
    for (double v : a) p = std::max(p, std::abs(v));
    return std::max(0.01 * p, p > 4.0 ? std::pow((p - 4.0) / 1.3, 1.7) : 0.0);
  };
  const double exact = (4.0 + 1.3) / 0.8;  // peak 0.8 k reaches 5.3
  LimitSearchOptions fixed;
  fixed.rel_tol = 1e-3;
  LimitSearchOptions guided = fixed;
  guided.max_jump = 3.0;
  const auto a = find_limit_magnification(x, 0.01, f, fixed);
  const auto b = find_limit_magnification(x, 0.01, f, guided);
  CHECK(a.k == Approx(exact).epsilon(1.1e-3));
  CHECK(b.k == Approx(exact).epsilon(1.1e-3));
  CHECK(b.k >= exact);  // the reported k reaches the limit
  CHECK(b.status == "ok");
  WARN("fixed scan " << a.vehicle_runs << " runs, guided " << b.vehicle_runs << " runs");
  CHECK(b.vehicle_runs < a.vehicle_runs);
  guided.max_jump = 0.5;
  CHECK_THROWS_AS(find_limit_magnification(x, 0.01, f, guided), Error);
}

TEST_CASE("design curve: smooth, never above the envelope, equal to a smooth envelope") {
  // a jagged envelope (the rigid-rocking shape: a deep notch at one T_eq)
  std::vector<double> env;
  for (int i = 0; i < 49; ++i) {
    const double t = 0.1 + 0.05 * i;
    env.push_back(40.0 + 60.0 * t + (i % 3 == 0 ? -8.0 : 0.0) + (i == 5 ? -20.0 : 0.0));
  }
  const DesignCurve d = design_curve(env);
  REQUIRE(d.values.size() == env.size());
  double rough_env = 0, rough_design = 0;
  for (std::size_t i = 0; i < env.size(); ++i) {
    CHECK(d.values[i] <= env[i]);  // the conservatism check
    CHECK(d.values[i] > 0.0);
    if (i >= 1 && i + 1 < env.size()) {
      rough_env += std::abs(std::log(env[i - 1]) - 2 * std::log(env[i]) + std::log(env[i + 1]));
      rough_design += std::abs(std::log(d.values[i - 1]) - 2 * std::log(d.values[i]) + std::log(d.values[i + 1]));
    }
  }
  WARN("roughness (sum |second difference of log|): envelope " << rough_env << ", design " << rough_design
                                                               << "; max shortfall " << d.max_shortfall
                                                               << ", mean " << d.mean_shortfall);
  CHECK(rough_design < 0.2 * rough_env);
  CHECK(d.max_shortfall < 0.5);
  CHECK(d.mean_shortfall > 0.0);
  // a straight line in log space is already smooth: the design curve keeps it to rounding
  std::vector<double> line;
  for (int i = 0; i < 20; ++i) line.push_back(30.0 * std::exp(0.05 * i));
  const DesignCurve dl = design_curve(line);
  for (std::size_t i = 0; i < line.size(); ++i) CHECK(dl.values[i] == Approx(line[i]).epsilon(1e-12));
  for (std::size_t i = 0; i < line.size(); ++i) CHECK(dl.values[i] <= line[i]);
  CHECK_THROWS_AS(design_curve({1.0, 2.0}), Error);
  CHECK_THROWS_AS(design_curve({1.0, -2.0, 3.0}), Error);
}

TEST_CASE("limit search reports non-monotonic criteria and missing limits") {
  std::vector<double> x = {0.0, 1.0, -0.5};
  // ratio(k): rises to 0.9 at k = 2, falls to 0.5 at k = 3, reaches 1 at k = 5, dips after 5.5
  const VehicleRatioFn dip = [](std::span<const double> a, double, double) {
    const double k = a[1];
    if (k < 2) return 0.45 * k;
    if (k < 3) return 0.9 - 0.4 * (k - 2);
    if (k < 5.5) return 0.5 + 0.25 * (k - 3);
    return 0.8;
  };
  LimitSearchOptions o;
  const auto r = find_limit_magnification(x, 0.01, dip, o);
  CHECK(r.status == "non-monotonic");
  CHECK_THAT(r.note, Catch::Contains("ratio fell"));
  CHECK_THAT(r.note, Catch::Contains("back below 1"));
  CHECK(r.k == Approx(5.0).epsilon(2e-4));
  const VehicleRatioFn never = [](std::span<const double>, double, double) { return 0.0; };
  o.k_max = 50;
  const auto n = find_limit_magnification(x, 0.01, never, o);
  CHECK(n.status == "no-limit");
  CHECK(n.k == 0.0);
}

TEST_CASE("SI_L and PV_L are k times the crest indices, results independent of thread count") {
  const RigidRockingModel model;
  const std::vector<Motion> motions = {synthetic(0.9, 3.0, 0.01, 30.0), synthetic(0.4, 1.7, 0.005, 25.0)};
  const std::vector<std::string> labels = {"a", "b"};
  DeriveOptions o;
  o.teq = {0.3, 0.8, 1.5};
  o.si.normalisation = SiNormalisation::per_range;
  o.search.quiet_acceleration = model.onset_acceleration();
  o.threads = 1;
  const auto d1 = derive_limits(motions, labels, rocking_ratio(model), o);
  o.threads = 2;
  const auto d2 = derive_limits(motions, labels, rocking_ratio(model), o);
  REQUIRE(d1.points.size() == 6);
  for (std::size_t i = 0; i < d1.points.size(); ++i) {
    CHECK(d1.points[i].k == d2.points[i].k);  // bit-identical
    CHECK(d1.points[i].si_limit == d2.points[i].si_limit);
    CHECK(d1.points[i].pv_limit == d2.points[i].pv_limit);
  }
  // Independent recomputation of one point: crest → k·crest → SI and PV.
  const auto& p = d1.at(1, 1);
  REQUIRE(p.status != "no-limit");
  const auto crest = crest_response(motions[1], {0.8, 0.05});
  const Motion limit_wave = scale(crest.absolute_acceleration, p.k);
  CHECK(p.si_limit == Approx(spectral_intensity(limit_wave, o.si).value_si).epsilon(1e-9));
  CHECK(p.pv_limit == Approx(peak_velocity(limit_wave).value_mps).epsilon(1e-9));
  // The vehicle reaches its limit at k (input: high-passed crest) and not at 0.999·k unless flagged.
  const Motion hp = highpass_butterworth(crest.absolute_acceleration, 0.1, 4);
  RailMotion r;
  r.dt = hp.dt();
  for (double v : hp.samples()) r.acceleration.push_back(p.k * v);
  CHECK(model.simulate(r, {}).max_ratio >= 1.0);
  // Envelope = minimum over motions; CoV with n − 1.
  const auto& e = d1.envelope[1];
  const double s0 = d1.at(0, 1).si_limit, s1 = d1.at(1, 1).si_limit;
  CHECK(e.si_min == std::min(s0, s1));
  const double mean = 0.5 * (s0 + s1);
  CHECK(e.si_cov == Approx(std::abs(s0 - s1) / std::sqrt(2.0) / mean).epsilon(1e-12));
}

TEST_CASE("motion-set manifests: strict parsing with file and line") {
  const auto dir = temp_dir("manifest");
  write(dir / "a.txt", "0 0\n0.01 10\n0.02 -20\n0.03 5\n0.04 0\n");
  const std::string sha = "0000000000000000000000000000000000000000000000000000000000000000";
  write(dir / "bad_key.yaml",
        "schema: runsafe-motion-set/1\nid: t\ntitle: t\nmotions:\n  - label: a\n    kind: record\n"
        "    file: a.txt\n    sha256: " + sha + "\n    stands_in_for: x\n    why: y\n    colour: red\n");
  try {
    load_motion_set(dir / "bad_key.yaml");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 11);
    CHECK_THAT(std::string(e.what()), Catch::Contains("motions[0].colour") && Catch::Contains("unknown key"));
  }
  write(dir / "ok.yaml",
        "schema: runsafe-motion-set/1\nid: t\ntitle: t\nmotions:\n  - label: a\n    kind: record\n"
        "    file: a.txt\n    units: gal\n    sha256: " + sha + "\n    stands_in_for: x\n    why: y\n"
        "  - label: d\n    kind: design\n    ground_class: G9\n    level: L1\n    optional: true\n"
        "    stands_in_for: x\n    why: y\n");
  const auto set = load_motion_set(dir / "ok.yaml");
  REQUIRE(set.entries.size() == 2);
  // wrong hash on a required record: error naming the entry and both hashes
  CHECK_THROWS_WITH(prepare_motion_set(set, dir, dir / "no-ground"),
                    Catch::Contains("motion 'a'") && Catch::Contains("differs"));
  // correct hash: the record loads and is normalised to 100 gal; the optional design entry is skipped
  std::string text = test::read_file(dir / "ok.yaml");
  const std::string real = sha256_file(dir / "a.txt");
  text.replace(text.find(sha), sha.size(), real);
  write(dir / "ok2.yaml", text);
  const auto prepared = prepare_motion_set(load_motion_set(dir / "ok2.yaml"), dir, dir / "no-ground");
  REQUIRE(prepared.motions.size() == 1);
  CHECK(prepared.motions[0].motion.pga() == Approx(1.0).epsilon(1e-12));
  REQUIRE(prepared.skipped.size() == 1);
  CHECK_THAT(prepared.skipped[0], Catch::StartsWith("d:"));
}

TEST_CASE("the shipped paper11 manifest is well-formed and its records match their hashes") {
  const auto set = load_motion_set(test::source_path("motion_sets/paper11.yaml"));
  CHECK(set.entries.size() == 11);
  for (const auto& e : set.entries) {
    CHECK_FALSE(e.stands_in_for.empty());
    CHECK_FALSE(e.why.empty());
    CHECK(e.normalise_pga_gal == 100.0);
  }
  // Records are found relative to the manifest (data/records/) and all of them are shipped.
  const auto prepared = prepare_motion_set(set, {}, test::source_path("ground_classes"));
  CHECK(prepared.skipped.empty());
  CHECK(prepared.motions.size() == set.entries.size());
  for (const auto& e : set.entries)
    if (e.kind == "record") CHECK_FALSE(std::filesystem::path(e.file).is_absolute());
  for (const auto& m : prepared.motions) CHECK(m.motion.pga() == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("derivation on sinusoids reproduces the si-sinusoid edition for the same vehicle") {
  // The old limit (provisions/rtri-1999-si-sinusoid.yaml, plugin si-sinusoid): SI of the steady
  // crest sinusoid of period T_eq at the Eq. 2.4 amplitude. The same vehicle here, with its
  // parameters read from that edition (gravity, b, h_g*, I/M or p, alpha rule): linearised rigid
  // rocking, criterion overturning, no rebound (e = 0, so every cycle is a "first excursion").
  // Expected: within 1 % where ω/p ≥ 10 and within 10 % below (the documented first-excursion
  // difference, docs/vehicle-models.md), never above the Eq. 2.4 curve.
  const auto ed = load_edition(test::source_path("provisions/rtri-1999-si-sinusoid.yaml"));
  PluginRegistry reg;
  reg.add_builtins();
  const Plugin* plugin = reg.find("si-sinusoid", "provision");
  REQUIRE(plugin);
  auto prov = plugin->create_provision();
  ProvisionConfig cfg;
  cfg.edition_id = ed.id;
  cfg.index = "SI";
  cfg.unit = ed.response.unit();
  const SiDefinition& si = ed.response.si;
  cfg.si = {spectrum_kind_name(si.spectrum), si.damping, si.t1, si.t2, si.step,
            si.normalisation == SiNormalisation::per_range ? "per_range" : "none", si.rule};
  cfg.structure_damping = ed.response.structure_damping;
  cfg.limit_json = ed.limit_json;
  prov->configure(cfg);

  const auto lj = nlohmann::json::parse(ed.limit_json);
  const double g = lj["gravity"]["value"].get<double>();
  const double hs = lj["hg_star"]["value"].get<double>(), b = lj["b"]["value"].get<double>();
  const double rstar = std::hypot(hs, b);
  RigidRockingParameters q;
  q.gravity = g;
  q.hg_m = hs;
  q.hg_factor = 1.0;
  q.b_m = b;
  const bool ratio_rule = lj.value("alpha_rule", std::string("ratio")) == "ratio";
  q.alpha_rad = ratio_rule ? b / hs : std::atan(b / hs);
  q.p_rad_s = lj.contains("p") ? lj["p"]["value"].get<double>()
                               : std::sqrt(g * rstar / lj["i0_over_m"]["value"].get<double>());
  q.linearised = true;
  q.restitution = 0.0;
  const RigidRockingModel model(q);
  const VehicleRatioFn overturn = [&](std::span<const double> a, double dt, double) {
    RailMotion r;
    r.acceleration.assign(a.begin(), a.end());
    r.dt = dt;
    const auto res = model.simulate(r, {});
    return res.overturned ? 1.0 : res.criteria[1].ratio;
  };
  LimitSearchOptions so;
  so.quiet_acceleration = model.onset_acceleration();
  so.probe_above = {};
  for (double teq : {0.1, 0.2, 0.25, 0.4, 0.8, 1.2, 1.6, 2.0, 2.5}) {
    // crest sinusoid: a cosine ramp of ≥ 10 cycles and ≥ 10 s, then ≥ 40 cycles and ≥ 60 s steady,
    // so that every SI oscillator (up to 2.5 s, h = 0.05) has settled to its steady state
    const double w = 2 * pi / teq, dt = std::min(0.005, teq / 100.0);
    const double tr = std::max(10 * teq, 10.0), ts = tr + std::max(40 * teq, 60.0);
    std::vector<double> a;
    for (std::size_t i = 0; dt * static_cast<double>(i) < ts; ++i) {
      const double t = dt * static_cast<double>(i);
      const double ramp = t < tr ? 0.5 * (1 - std::cos(pi * t / tr)) : 1.0;
      a.push_back(ramp * std::sin(w * t));
    }
    const Motion crest(a, dt);
    const auto lim = find_limit_magnification(crest.samples(), dt, overturn, so);
    REQUIRE(lim.status == "ok");
    const double si_l = lim.k * spectral_intensity(crest, ed.response.si).display_value();
    const double old = prov->limit(teq).value;
    const double dev = (si_l - old) / old;
    const double ratio = w / q.p_rad_s;
    const double eq24 = model.onset_acceleration() * std::sqrt(1 + ratio * ratio);
    WARN("T_eq=" << teq << " omega/p=" << ratio << " derived SI_L=" << si_l << " si-sinusoid=" << old
                 << " rel.dev=" << dev << " (k/Eq.2.4 amplitude " << lim.k / eq24 << ")");
    CHECK(std::abs(dev) < (ratio >= 10 ? 0.01 : 0.10));
    CHECK(dev < 0.002);
  }
}

namespace {
/// A two-motion set in `dir` whose record paths are relative to the shipped data/records/.
std::filesystem::path two_motion_set(const std::filesystem::path& dir) {
  const auto set = dir / "two.yaml";
  write(set,
        "schema: runsafe-motion-set/1\nid: two\ntitle: two\nmotions:\n"
        "  - label: kobe\n    kind: record\n    file: kobe1995_jma_kobe_ns/kob.ns\n    units: gal\n"
        "    sha256: 23301e9ec6111d21a61017b97bbdccf942237a2e85895651e3ab749db13d2b3e\n"
        "    stands_in_for: x\n    why: y\n"
        "  - label: hachinohe\n    kind: record\n    file: tokachioki1968_hachinohe_ns/HACHNS.dat\n"
        "    units: gal\n    sha256: 68af422dae52e668471313025dfbbbcebe782b8147afcf9770b0af531314a860\n"
        "    stands_in_for: x\n    why: y\n");
  return set;
}
std::string two_motion_command(const std::filesystem::path& set, const std::filesystem::path& out) {
  return std::string(RUNSAFE_CLI) + " derive --motions " + set.string() +
         " --vehicle rigid-rocking --builtin-plugins --records " +
         test::source_path("data/records").string() + " --template " +
         test::source_path("motion_sets/rtri-2006.template.yaml").string() + " --out " +
         out.string() + " --teq-min 0.5 --teq-max 1.0 --teq-step 0.25 --quiet";
}
}  // namespace

TEST_CASE("runsafe derive writes a loadable edition, CSV, report and SVG") {
  const auto dir = temp_dir("cli");
  const auto set = two_motion_set(dir);
  const auto out = dir / "ed.yaml";
  const std::string cmd = two_motion_command(set, out);
  REQUIRE(std::system(cmd.c_str()) == 0);
  const auto ed = load_edition(out);
  CHECK(ed.plugin_name == "si-envelope");
  const auto lim = nlohmann::json::parse(ed.limit_json);
  CHECK(lim["teq_s"].size() == 3);
  CHECK_THAT(lim["source"].get<std::string>(),
             Catch::Contains("NOT read from the printed 2006 standard"));
  // identity, clauses and plugin come from the template, not from code
  CHECK(ed.document ==
        "Design Standards for Railway Structures and Commentary (Displacement Limits)");
  CHECK(ed.year == 2006);
  CHECK(std::filesystem::exists(dir / "ed.csv"));
  CHECK(std::filesystem::exists(dir / "ed-report.md"));
  CHECK(std::filesystem::exists(dir / "ed-report.svg"));
  bool has_hash = false;
  for (const auto& [k, v] : ed.provenance)
    if (v.find("23301e9ec6111d21") != std::string::npos) has_hash = true;
  CHECK(has_hash);
  // bad input: exit code 3, nothing written
  const auto out2 = dir / "never.yaml";
  const std::string bad = std::string(RUNSAFE_CLI) + " derive --motions " + (dir / "nope.yaml").string() +
                          " --vehicle rigid-rocking --out " + out2.string() + " --quiet 2>/dev/null";
  const int rc = std::system(bad.c_str());
  CHECK(WEXITSTATUS(rc) == 3);
  CHECK_FALSE(std::filesystem::exists(out2));
  // no edition template (the set names none, no --template): refused, nothing written
  std::string no_template = two_motion_command(set, out2);
  const auto t = no_template.find(" --template ");
  no_template.erase(t, no_template.find(" --out ") - t);
  const int rc2 = std::system((no_template + " 2>/dev/null").c_str());
  CHECK(WEXITSTATUS(rc2) == 3);
  CHECK_FALSE(std::filesystem::exists(out2));
}

TEST_CASE("runsafe derive through the plugin module gives the built-in registry's numbers") {
  // dlopen of the vehicle module, only std:: types across the boundary
  const auto module = std::filesystem::path(RUNSAFE_BINARY_DIR) /
                      "lib/runsafe/plugins/runsafe_vehicle_rigid_rocking.so";
  RUNSAFE_SKIP_UNLESS(std::filesystem::exists(module),
                      "plugin module not built (" << module.string() << "): nothing to compare");
  const auto dir = temp_dir("cli-module");
  const auto set = two_motion_set(dir);
  const auto out = dir / "builtin.yaml", out3 = dir / "dyn.yaml";
  REQUIRE(std::system(two_motion_command(set, out).c_str()) == 0);
  std::string dyn = two_motion_command(set, out3);
  dyn.replace(dyn.find("--builtin-plugins"), 17,
              "--no-builtin-plugins --plugin-dir " + module.parent_path().string());
  REQUIRE(std::system(dyn.c_str()) == 0);
  CHECK(nlohmann::json::parse(load_edition(out3).limit_json)["values"] ==
        nlohmann::json::parse(load_edition(out).limit_json)["values"]);
}

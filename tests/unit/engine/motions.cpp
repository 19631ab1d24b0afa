// The engine: verdicts against independent computations, ground-class motions, combination,
// not-applicable and error verdicts, deterministic trace JSON and its replay.
// This file: a sinusoidal design motion against the closed form, the traced motions, and user
// motions (an implausible PGA, their ground class and level, a set of them).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "runsafe/crest.hpp"
#include "runsafe/demo.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/si.hpp"
#include "runsafe/signal.hpp"
#include "test_files.hpp"  // read_file, write_file
#include "test_support.hpp"
#include "engine_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

// A ground class "GS" whose one design motion is a sinusoid A·sin(Ωt) (a cosine ramp of 60 s, then
// 80 s steady), so that the crest response and its SI have a closed form.
constexpr double kSineA = 40.0;                              // gal
constexpr double kSineOmega = 2.0 * 3.14159265358979323846;  // rad/s (ground period 1 s)

fs::path sine_ground_dir() {
  static const test::ProcessTempDir temp("runsafe_test_engine_sine");
  const fs::path& dir = temp.path;
  if (fs::exists(dir / "GS.yaml")) return dir;
  const double dt = 0.01, ramp = 60.0, total = 140.0;
  std::vector<double> a;
  for (std::size_t i = 0; dt * static_cast<double>(i) < total; ++i) {
    const double t = dt * static_cast<double>(i);
    // a slow cosine ramp: near resonance (T = 0.9-1.1 s, h = 0.05) a 10 s ramp leaves beating
    // transients of up to 10 % in the oscillator peaks; after 60 s they are below 0.2 %
    const double w = t < ramp ? 0.5 * (1.0 - std::cos(3.14159265358979323846 * t / ramp)) : 1.0;
    a.push_back(kSineA * w * std::sin(kSineOmega * t));
  }
  test::write_ground_class(dir, {"GS", "TEST FIXTURE sinusoid", "fixture", "test fixture", "fixture level", "fixture",
                                 {{"S1", Motion(a, dt, AccelUnit::gal)}}, "TEST FIXTURE: sinusoid 40 gal, 1 s"});
  return dir;
}

/// Closed form, independent of the kernel: steady-state crest absolute acceleration amplitude of
/// the structure SDOF (T_eq, h) under A·sin(Ωt) (|1 + ω²·H(Ω)| with the relative receptance H),
/// then the SI of the edition (PSV, h = 0.05, 0.1-2.5 s, step 0.01, trapezoid, ÷ 2.4) of a sinusoid
/// of that amplitude: PSV(T) = ω_n·B/√((ω_n² − Ω²)² + (2 h ω_n Ω)²). In cm/s for A in gal.
double sine_si_closed_form(double teq) {
  const double h = 0.05, w = 2.0 * 3.14159265358979323846 / teq, W = kSineOmega;
  const double crest =
      kSineA * std::sqrt((std::pow(w, 4) + std::pow(2 * h * w * W, 2)) /
                         (std::pow(w * w - W * W, 2) + std::pow(2 * h * w * W, 2)));
  double sum = 0.0, prev = 0.0;
  for (int i = 0; i <= 240; ++i) {
    const double wn = 2.0 * 3.14159265358979323846 / (0.1 + 0.01 * i);
    const double psv =
        wn * crest / std::sqrt(std::pow(wn * wn - W * W, 2) + std::pow(2 * h * wn * W, 2));
    if (i > 0) sum += 0.5 * (prev + psv) * 0.01;
    prev = psv;
  }
  return sum / 2.4;
}

}  // namespace

TEST_CASE(
    "end to end: a sinusoidal ground motion passes at 0.5 s and fails at 1.0 s, as the closed form "
    "says") {
  // The closed form (also evaluated by a separate script when the test was written: 13.4986 and
  // 101.843 cm/s) against the fixture table SI_L = 60 cm/s at 0.5 s and 80 cm/s at 1.0 s.
  CHECK(sine_si_closed_form(0.5) == Approx(13.4986).epsilon(1e-5));
  CHECK(sine_si_closed_form(1.0) == Approx(101.843).epsilon(1e-5));
  EngineOptions o = options();
  o.ground_dir = sine_ground_dir();
  Engine engine(o);
  AssessmentRequest r = class_request("fixture-si-envelope", 0.5);
  r.ground_class = "GS";
  const Verdict pass = engine.assess(r);
  INFO(pass.message);
  CHECK(pass.status == VerdictStatus::pass);
  CHECK(pass.response == Approx(sine_si_closed_form(0.5)).epsilon(3e-3));
  CHECK(pass.limit == Approx(60.0).epsilon(1e-14));
  r.teq_s = 1.0;
  const Verdict fail = engine.assess(r);
  INFO(fail.message);
  CHECK(fail.status == VerdictStatus::fail);
  CHECK(fail.response == Approx(sine_si_closed_form(1.0)).epsilon(3e-3));
  CHECK(fail.limit == Approx(80.0).epsilon(1e-14));
  CHECK(fail.margin == Approx(80.0 - sine_si_closed_form(1.0)).epsilon(1e-2));
  // The same through the command line: exit 0 for the pass, 1 for the fail.
  const std::string base = std::string("'") + RUNSAFE_CLI +
                           "' check --builtin-plugins --provisions '" + kFixtures.string() +
                           "' --ground-dir '" + sine_ground_dir().string() +
                           "' --edition fixture-si-envelope --ground GS --level L1 -q --teq ";
  CHECK(WEXITSTATUS(std::system((base + "0.5 > /dev/null").c_str())) == 0);
  CHECK(WEXITSTATUS(std::system((base + "1.0 > /dev/null").c_str())) == 1);
}

TEST_CASE(
    "the README's default job on the shipped data: PASS, SI 113.06 <= SI_L 176.66 cm/s, exit 0") {
  // `runsafe check --ground G3 --level L1 --teq 0.8` (README "main job"): the shipped G3 L1 design
  // motions and the shipped default edition (rtri-2006-si-design-multibody, chosen by the rule of
  // docs/editions.md; SI_L at 0.8 s = 176.662 cm/s, a table value of
  // provisions/rtri-2006-si-design-multibody.yaml). Pinned: a change of the data, the response, the
  // default or the verdict rule shows here.
  const fs::path trace =
      fs::temp_directory_path() / ("runsafe_readme_job_" + std::to_string(::getpid()) + ".json");
  const std::string cmd = std::string("'") + RUNSAFE_CLI +
                          "' check --ground G3 --level L1 --teq 0.8 --json '" + trace.string() +
                          "' > /dev/null";
  const int rc = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(rc) == 0);  // PASS
  std::ifstream in(trace);
  REQUIRE(in);
  const auto j = nlohmann::json::parse(in);
  fs::remove(trace);
  CHECK(j.at("edition").at("id") == "rtri-2006-si-design-multibody");
  CHECK(j.at("verdict").at("status") == "pass");
  CHECK(j.at("verdict").at("response").get<double>() == Approx(113.05894277009945).epsilon(1e-9));
  CHECK(j.at("verdict").at("limit").get<double>() == Approx(176.662).epsilon(1e-12));
  CHECK(j.at("motions").size() == 3);
}

TEST_CASE("every motion a verdict used is traced with PGA, dt, duration, samples and unit origin") {
  Engine engine(options());
  const Verdict v = engine.assess(class_request("fixture-si-envelope", 0.8));
  INFO(v.message);
  REQUIRE(v.trace.motions.size() == 2);
  const auto motions = engine.ground()->at("GT").level("L1").load_motions();
  for (std::size_t i = 0; i < 2; ++i) {
    const TraceMotion& m = v.trace.motions[i];
    double pga = 0.0;
    for (double x : motions[i].samples()) pga = std::max(pga, std::abs(x));
    CHECK(m.pga_gal == pga * 100.0);
    CHECK(m.dt_s == motions[i].dt());
    CHECK(m.samples == motions[i].size());
    CHECK(m.duration_s == motions[i].dt() * static_cast<double>(motions[i].size() - 1));
    CHECK(m.input_unit == "gal");       // the design-motion CSV's column header
    CHECK(m.unit_origin == "header");
  }
  CHECK(v.trace.motions[1].pga_gal == Approx(1.6 * v.trace.motions[0].pga_gal).epsilon(1e-12));
  // The description survives the JSON round trip; a trace written before it still reads.
  const std::string j = to_json(v.trace);
  CHECK(trace_from_json(j).motions == v.trace.motions);
  auto old = nlohmann::json::parse(j);
  for (auto& m : old["motions"])
    for (const char* k : {"pga_gal", "dt_s", "duration_s", "samples", "input_unit", "unit_origin"}) m.erase(k);
  const Trace back = trace_from_json(old.dump());
  CHECK(back.motions.at(0).samples == 0);
  CHECK(back.motions.at(0).response == v.trace.motions[0].response);
  // Half a description is a damaged trace, not an old one.
  auto half = nlohmann::json::parse(j);
  half["motions"][0].erase("pga_gal");
  CHECK_THROWS_WITH(trace_from_json(half.dump()), Catch::Contains("motions.pga_gal"));
}

TEST_CASE("a user motion whose PGA is implausible for a design check is flagged, the verdict kept") {
  Engine engine(options());
  AssessmentRequest r;
  r.edition = "fixture-si-envelope";
  r.teq_s = 0.8;
  // The demo motion's m/s2 values read as if they were gal: 100 times too weak.
  const Motion demo = demo_motion();
  std::vector<double> s(demo.samples().begin(), demo.samples().end());
  Provenance p;
  p.source = "slip.txt";
  p.unit_origin = "option";
  r.motion = Motion(s, demo.dt(), AccelUnit::gal, 0.0, p);
  const Verdict weak = engine.assess(r);
  INFO(weak.message);
  REQUIRE((weak.status == VerdictStatus::pass || weak.status == VerdictStatus::fail));
  const auto& rs = weak.trace.steps.at(3);
  REQUIRE(rs.id == "response");
  REQUIRE(rs.warnings.size() >= 1);
  CHECK_THAT(rs.warnings.back(), Catch::Contains("outside the plausible range") && Catch::Contains("gal") &&
                                     Catch::Contains("given by the caller"));
  CHECK(weak.trace.motions.at(0).input_unit == "gal");
  CHECK(weak.trace.motions.at(0).unit_origin == "option");
  // The same samples in their own unit are plausible: no PGA warning.
  r.motion = demo_motion();
  const Verdict ok = engine.assess(r);
  for (const auto& w : ok.trace.steps.at(3).warnings) CHECK_THAT(w, !Catch::Contains("plausible range"));
}

TEST_CASE("a user motion keeps the ground class and level given with it, the level decides the scope") {
  Engine engine(options());
  AssessmentRequest r;
  r.edition = "fixture-si-envelope";
  r.teq_s = 0.8;
  r.motion = demo_motion();
  // No level given: decided, with a warning that the level is not known.
  const Verdict unknown = engine.assess(r);
  REQUIRE((unknown.status == VerdictStatus::pass || unknown.status == VerdictStatus::fail));
  CHECK_THAT(unknown.trace.steps.at(1).warnings.at(0), Catch::Contains("not known to runsafe"));
  CHECK(unknown.trace.request.level.empty());
  // Level and site class given: kept in the trace, no warning, the same numbers.
  r.level = "L1";
  r.ground_class = "G3";
  const Verdict given = engine.assess(r);
  REQUIRE(given.status == unknown.status);
  CHECK(given.response == unknown.response);
  CHECK(given.trace.request.level == "L1");
  CHECK(given.trace.request.ground_class == "G3");
  CHECK(given.trace.steps.at(1).warnings.empty());
  CHECK_THAT(given.trace.steps.at(0).description, Catch::Contains("site ground class G3 (recorded"));
  // They replay from the trace.
  const AssessmentRequest back = request_from_trace(trace_from_json(to_json(given.trace)), demo_motion());
  CHECK(back.level == "L1");
  CHECK(back.ground_class == "G3");
  CHECK(to_json(engine.assess(back).trace) == to_json(given.trace));
  // A level outside the edition's scope is not applicable, as for design motions.
  r.level = "L2-II";
  const Verdict l2 = engine.assess(r);
  CHECK(l2.status == VerdictStatus::not_applicable);
  CHECK_THAT(l2.message, Catch::Contains("level L2-II is outside the scope"));
}

TEST_CASE("a set of user motions: every motion assessed and traced, combined by the chosen rule, replayed") {
  Engine engine(options());
  const Motion a = demo_motion();
  std::vector<double> s(a.samples().begin(), a.samples().end());
  for (auto& x : s) x *= 0.7;
  Provenance p = a.provenance();
  p.source = "weaker.csv";
  const Motion b(s, a.dt(), AccelUnit::mps2, 0.0, p);
  AssessmentRequest one;
  one.edition = "fixture-si-envelope";
  one.teq_s = 0.8;
  one.level = "L1";
  one.motion = b;
  const double rb = engine.assess(one).response;
  one.motion = a;
  const Verdict va = engine.assess(one);
  const double ra = va.response;
  REQUIRE(ra != rb);
  AssessmentRequest set = one;
  set.more_motions = {b};
  const Verdict vmax = engine.assess(set);
  REQUIRE((vmax.status == VerdictStatus::pass || vmax.status == VerdictStatus::fail));
  const double both[] = {ra, rb};
  CHECK(vmax.response == combine(both, Combination::max));
  CHECK(vmax.trace.motions.size() == 2);
  CHECK(vmax.trace.motions.at(1).label == "weaker.csv");
  CHECK(vmax.trace.motions.at(1).samples == b.size());
  CHECK(vmax.trace.motions.at(1).pga_gal == b.pga() * 100.0);
  CHECK(vmax.trace.request.more_motions.size() == 1);
  CHECK(vmax.trace.request.combination.empty());  // the edition's rule: not written
  set.combination = Combination::mean;
  const Verdict vmean = engine.assess(set);
  CHECK(vmean.response == combine(both, Combination::mean));
  CHECK(vmean.trace.combination == "mean");
  CHECK(vmean.trace.request.combination == "mean");
  // The JSON round-trips and replays with the motions in any order; a missing one is named.
  const Trace back = trace_from_json(to_json(vmean.trace));
  CHECK(to_json(back) == to_json(vmean.trace));
  CHECK(to_json(engine.assess(request_from_trace(back, std::vector<Motion>{b, a})).trace) == to_json(vmean.trace));
  CHECK_THROWS_WITH(request_from_trace(back, std::vector<Motion>{a}), Catch::Contains("weaker.csv"));
  CHECK_THROWS_WITH(request_from_trace(back, a), Catch::Contains("pass every one"));
  // A damaged set is refused on reading, naming the field.
  std::string bad = to_json(vmean.trace);
  const auto at = bad.find("\"more_motions\": [");
  REQUIRE(at != std::string::npos);
  bad.replace(at, std::string("\"more_motions\": [").size(), "\"more_motions\": [], \"x\": [");
  CHECK_THROWS_WITH(trace_from_json(bad), Catch::Contains("request.more_motions"));
  // A one-motion trace is unchanged by sets: no new fields.
  CHECK(to_json(va.trace).find("more_motions") == std::string::npos);
  CHECK(to_json(va.trace).find("\"combination\": \"max\"") != std::string::npos);  // edition block only
  // A rule is only chosen for user motions.
  AssessmentRequest cls;
  cls.edition = "fixture-si-envelope";
  cls.ground_class = "GT";
  cls.level = "L1";
  cls.teq_s = 0.8;
  cls.combination = Combination::mean;
  const Verdict e = engine.assess(cls);
  CHECK(e.status == VerdictStatus::error);
  CHECK_THAT(e.message, Catch::Contains("only chosen for a set of user motions"));
}


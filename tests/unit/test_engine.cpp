// The engine: verdicts against independent computations, ground-class motions, combination,
// not-applicable and error verdicts, deterministic trace JSON and its replay.
// This file: verdicts, trace JSON and replay, scope and data status; binding editions, modules and
// lazy catalogs are in engine/loading.cpp, the sinusoid ground motion and user motions in
// engine/motions.cpp; their shared fixture in engine/engine_helpers.hpp.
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
#include "engine/engine_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

// Independent response: the kernel's numerics called directly.
double si_of(const Motion& ground, double teq) {
  const CrestResponse cr = crest_response(ground, {teq, 0.05});
  SiDefinition def;
  def.normalisation = SiNormalisation::per_range;
  return spectral_intensity(cr.absolute_acceleration, def).display_value();
}


}  // namespace

TEST_CASE("ground-class assessment: per-motion responses, max combination, verdict arithmetic") {
  Engine engine(options());
  REQUIRE(engine.ground() != nullptr);
  const Verdict v = engine.assess(class_request("fixture-si-envelope", 0.8));
  INFO(v.message);
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  const auto motions = engine.ground()->at("GT").level("L1").load_motions();
  REQUIRE(v.trace.motions.size() == 2);
  const double r1 = si_of(motions[0], 0.8), r2 = si_of(motions[1], 0.8);
  CHECK(v.trace.motions[0].response == Approx(r1).epsilon(1e-12));
  CHECK(v.trace.motions[1].response == Approx(r2).epsilon(1e-12));
  CHECK(v.response == std::max(v.trace.motions[0].response, v.trace.motions[1].response));
  CHECK(v.limit == Approx(60.0 + (0.8 - 0.5) / 0.5 * 20.0).epsilon(1e-14));  // fixture table
  CHECK(v.utilisation == v.response / v.limit);
  CHECK(v.margin == v.limit - v.response);
  CHECK(v.status == (v.response <= v.limit ? VerdictStatus::pass : VerdictStatus::fail));
  CHECK(v.unit == "cm/s");
  // The trace names every data file and the plugin.
  CHECK(v.trace.plugin.name == "si-envelope");
  CHECK(v.trace.plugin.builtin);
  CHECK(v.trace.data_files.size() == 4);  // edition, class, 2 motions
  std::vector<std::string> ids;
  for (const auto& s : v.trace.steps) ids.push_back(s.id);
  CHECK(ids == std::vector<std::string>{"request", "validity", "limit", "response", "combination",
                                        "verdict"});
}

TEST_CASE("PV edition: peak absolute crest velocity, mean combination") {
  Engine engine(options());
  const Verdict v = engine.assess(class_request("fixture-pv-table", 0.6));
  INFO(v.message);
  REQUIRE(v.trace.motions.size() == 2);
  const auto motions = engine.ground()->at("GT").level("L1").load_motions();
  for (std::size_t i = 0; i < 2; ++i) {
    const CrestResponse cr = crest_response(motions[i], {0.6, 0.05});
    CHECK(v.trace.motions[i].response ==
          Approx(peak_velocity(cr.absolute_acceleration).value_mps * 100.0).epsilon(1e-12));
  }
  CHECK(v.response == Approx(0.5 * (v.trace.motions[0].response + v.trace.motions[1].response)));
  CHECK(v.index == IndexKind::PV);
}

TEST_CASE("user motion replaces the class motions") {
  Engine engine(options());
  AssessmentRequest r;
  r.teq_s = 1.2;
  r.motion = demo_motion();
  const Verdict v = engine.assess(r);  // default edition of the fixture directory
  INFO(v.message);
  CHECK(v.trace.request.edition == "fixture-si-envelope");
  CHECK(v.trace.request.user_motion);
  CHECK(v.response == Approx(si_of(demo_motion(), 1.2)).epsilon(1e-12));
  CHECK(v.trace.request.motion_samples_sha256 == motion_samples_sha256(demo_motion()));
}

TEST_CASE("outside the validity range: not applicable, never extrapolated") {
  Engine engine(options());
  const Verdict v = engine.assess(class_request("fixture-si-envelope", 2.4));
  CHECK(v.status == VerdictStatus::not_applicable);
  CHECK(exit_code(v.status) == 2);
  CHECK_THAT(v.message, Catch::Contains("never extrapolated"));
}

TEST_CASE("errors become error verdicts with the reason") {
  Engine engine(options());
  Verdict v = engine.assess(class_request("no-such-edition", 0.8));
  CHECK(v.status == VerdictStatus::error);
  CHECK(exit_code(v.status) == 3);
  CHECK_THAT(v.message, Catch::Contains("unknown edition"));
  v = engine.assess(class_request("fixture-si-envelope", 0.8));
  AssessmentRequest bad = class_request("fixture-si-envelope", 0.8);
  bad.ground_class = "G9";
  CHECK(engine.assess(bad).status == VerdictStatus::error);
}

TEST_CASE("a plugin that rejects the edition's limit data gives an error naming the file") {
  const fs::path dir = fs::temp_directory_path() / "runsafe_test_engine_badlimit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = test::read_file(kFixtures / "fixture-si-envelope.yaml");
  text.replace(text.find("values: [40.0"), 13, "values: [-40.0");
  test::write_file(dir / "bad.yaml", text);
  EngineOptions o = options();
  o.provisions_dir = dir;
  Engine engine(o);
  const Verdict v = engine.assess(class_request("fixture-si-envelope", 0.8));
  CHECK(v.status == VerdictStatus::error);
  CHECK_THAT(v.message, Catch::Contains("bad.yaml") && Catch::Contains("limit.values[0]"));
  fs::remove_all(dir);
}

TEST_CASE("trace JSON: byte-identical across engines, parses back, replays") {
  const auto r = class_request("fixture-si-envelope", 0.85);
  const std::string j1 = to_json(Engine(options()).assess(r).trace);
  const std::string j2 = to_json(Engine(options()).assess(r).trace);
  CHECK(j1 == j2);
  CHECK(j1.find("time") == std::string::npos);  // no timestamps
  const Trace t = trace_from_json(j1);
  CHECK(to_json(t) == j1);  // doubles survive the round trip exactly
  const AssessmentRequest back = request_from_trace(t);
  CHECK(back.edition == r.edition);
  CHECK(back.ground_class == r.ground_class);
  CHECK(back.level == r.level);
  CHECK(back.teq_s == r.teq_s);
  Engine replay(options());
  CHECK(to_json(replay.assess(back).trace) == j1);
  CHECK_THROWS_WITH(trace_from_json("{\"schema\": \"runsafe-trace/9\"}"), Catch::Contains("not supported"));
}

TEST_CASE("a user-motion trace replays only with the same motion") {
  Engine engine(options());
  AssessmentRequest r;
  r.edition = "fixture-si-envelope";
  r.teq_s = 0.5;
  r.motion = demo_motion();
  const Trace t = trace_from_json(to_json(engine.assess(r).trace));
  CHECK_THROWS_WITH(request_from_trace(t), Catch::Contains("user motion"));
  const Motion demo = demo_motion();
  std::vector<double> s(demo.samples().begin(), demo.samples().end());
  s[10] += 1e-9;
  CHECK_THROWS_WITH(request_from_trace(t, Motion(s, 0.01)), Catch::Contains("mismatch"));
  const auto back = request_from_trace(t, demo_motion());
  CHECK(to_json(engine.assess(back).trace) == to_json(t));
}

TEST_CASE("the shipped default edition assesses a user motion") {
  EngineOptions o = options();
  o.provisions_dir = kProvisions;
  Engine engine(o);
  AssessmentRequest r;
  r.teq_s = 0.8;
  r.motion = demo_motion();
  const Verdict v = engine.assess(r);
  INFO(v.message);
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  CHECK(v.trace.request.edition == engine.editions().default_edition());
  CHECK(v.trace.plugin.name == engine.editions().at(v.trace.request.edition).plugin_name);
}

TEST_CASE("the shipped sinusoid reconstruction flags its assumed vehicle parameters") {
  EngineOptions o = options();
  o.provisions_dir = kProvisions;
  Engine engine(o);
  AssessmentRequest r;
  r.edition = "rtri-1999-si-sinusoid";
  r.teq_s = 0.8;
  r.motion = demo_motion();
  const Verdict v = engine.assess(r);
  INFO(v.message);
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  CHECK(v.trace.plugin.name == engine.editions().at(v.trace.request.edition).plugin_name);
  CHECK(v.limit > 0.0);
  bool warned = false;
  for (const auto& s : v.trace.steps)
    for (const auto& w : s.warnings) warned = warned || w.find("assumption") != std::string::npos;
  CHECK(warned);  // the vehicle parameters are assumptions and the trace says so
}

TEST_CASE("scope: a level the edition does not apply to is not applicable, with the reason") {
  Engine engine(options());
  AssessmentRequest r = class_request("fixture-si-envelope", 0.8);
  r.level = "L2-II";
  const Verdict v = engine.assess(r);
  CHECK(v.status == VerdictStatus::not_applicable);
  CHECK_THAT(v.message, Catch::Contains("level L2-II is outside the scope of fixture-si-envelope") &&
                            Catch::Contains("applies to L1 only"));
  CHECK(v.trace.edition_levels == std::vector<std::string>{"L1"});
  // The shipped editions are L1-only, with the source of that choice in the file.
  const EditionCatalog shipped = EditionCatalog::load(kProvisions);
  for (const auto& e : shipped.editions()) {
    INFO(e.id);
    CHECK(e.levels == std::vector<std::string>{"L1"});
    CHECK_THAT(e.levels_source, Catch::Contains("L1"));
  }
}

TEST_CASE("data status: a verdict on anything but printed or digitised data is indicative, in words") {
  Engine engine(options());
  const Verdict v = engine.assess(class_request("fixture-si-envelope", 0.8));
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  CHECK(v.indicative);
  CHECK(v.trace.indicative);
  CHECK(v.trace.edition_status == "fixture");
  CHECK(v.trace.ground_status == "fixture");
  REQUIRE(v.indicative_reasons.size() == 2);
  CHECK(v.indicative_reasons[0] == "limit is test data, not design data");
  CHECK_THAT(v.indicative_reasons[1], Catch::Contains("GT L1 design spectrum is test data"));
  const Trace back = trace_from_json(to_json(v.trace));
  CHECK(back == v.trace);

  // Every shipped edition is derived or reconstructed: indicative whatever the ground data.
  EngineOptions o = options();
  o.provisions_dir = kProvisions;
  Engine shipped(o);
  for (const auto& id : shipped.editions().ids()) {
    INFO(id);
    const Verdict s = shipped.assess(class_request(id, 0.8));
    REQUIRE((s.status == VerdictStatus::pass || s.status == VerdictStatus::fail));
    CHECK(s.indicative);
    CHECK_THAT(s.indicative_reasons.at(0), Catch::Contains("limit derived by runsafe, not the printed standard") ||
                                               Catch::Contains("limit reconstructed by runsafe"));
  }
}

TEST_CASE("data status: a printed limit on printed spectra gives a decided (not indicative) verdict") {
  const fs::path dir = fs::temp_directory_path() / ("runsafe_test_engine_printed_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "ed");
  fs::create_directories(dir / "gr");
  std::string text = test::read_file(kFixtures / "fixture-si-envelope.yaml");
  text.replace(text.find("status: fixture"), 15, "status: printed");
  test::write_file(dir / "ed" / "e.yaml", text);
  for (const auto& f : fs::directory_iterator(fixture_ground_dir())) fs::copy(f.path(), dir / "gr" / f.path().filename(), fs::copy_options::recursive);
  std::string g = test::read_file(dir / "gr" / "GT.yaml");
  g.replace(g.find("status: 'fixture'"), 17, "status: 'printed'");
  test::write_file(dir / "gr" / "GT.yaml", g);
  EngineOptions o = options();
  o.provisions_dir = dir / "ed";
  o.ground_dir = dir / "gr";
  Engine engine(o);
  const Verdict v = engine.assess(class_request("fixture-si-envelope", 0.8));
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  CHECK_FALSE(v.indicative);
  CHECK(v.indicative_reasons.empty());
  CHECK(v.trace.ground_status == "printed");
  fs::remove_all(dir);
}


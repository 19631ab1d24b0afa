// The engine: verdicts against independent computations, ground-class motions, combination,
// not-applicable and error verdicts, deterministic trace JSON and its replay.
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

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = fs::path(RUNSAFE_SOURCE_DIR) / "tests/data/editions";
const fs::path kProvisions = fs::path(RUNSAFE_SOURCE_DIR) / "provisions";

// A fixture ground-class directory "GT" with two synthetic design motions (scaled demo motion),
// written with the kernel's own CSV writer and pinned by SHA-256 like the shipped data.
fs::path fixture_ground_dir() {
  // One directory per process (ctest may run cases in parallel), removed at exit.
  struct TempDir {
    fs::path path = fs::temp_directory_path() /
                    ("runsafe_test_engine_ground_" + std::to_string(::getpid()));
    TempDir() { fs::remove_all(path); }
    ~TempDir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const TempDir temp;
  const fs::path& dir = temp.path;
  if (fs::exists(dir / "GT.yaml")) return dir;
  fs::create_directories(dir / "motions");
  std::string motions;
  for (int k = 1; k <= 2; ++k) {
    const Motion d = demo_motion();
    std::vector<double> s(d.samples().begin(), d.samples().end());
    for (auto& x : s) x *= (k == 1 ? 1.0 : 1.6);
    const Motion m(s, d.dt());
    const fs::path f = dir / "motions" / ("GT_L1_" + std::to_string(k) + ".csv");
    write_motion_csv(f, m, {{"note", "TEST FIXTURE: scaled demo motion"}});
    motions += "      - {label: M" + std::to_string(k) + ", file: motions/" + f.filename().string() +
               ", sha256: " + sha256_file(f) + "}\n";
  }
  std::ofstream(dir / "GT.yaml")
      << "schema: runsafe-ground-class/1\nid: GT\nname: 'TEST FIXTURE'\ndescription: 'fixture'\n"
         "standard: 'none'\nsource: 'test fixture'\nstatus: 'fixture'\nlevels:\n"
         "  - id: L1\n    description: 'fixture level'\n    source: 'fixture'\n"
         "    spectrum: {damping: 0.05, unit: gal, plateau: 350, tc: 1.4,\n"
         "               falling: {coefficient: 490, exponent: -1},\n"
         "               sources: {plateau: x, tc: x, falling: x}}\n"
         "    motions:\n"
      << motions;
  return dir;
}

EngineOptions options(PluginSources src = PluginSources::builtin_only) {
  EngineOptions o;
  o.provisions_dir = kFixtures;
  o.ground_dir = fixture_ground_dir();
  o.plugin_sources = src;
  o.plugin_dirs = {RUNSAFE_BUILD_PLUGIN_DIR};
  return o;
}

// Independent response: the kernel's numerics called directly.
double si_of(const Motion& ground, double teq) {
  const CrestResponse cr = crest_response(ground, {teq, 0.05});
  SiDefinition def;
  def.normalisation = SiNormalisation::per_range;
  return spectral_intensity(cr.absolute_acceleration, def).display_value();
}

AssessmentRequest class_request(const std::string& edition, double teq) {
  AssessmentRequest r;
  r.edition = edition;
  r.ground_class = "GT";
  r.level = "L1";
  r.teq_s = teq;
  return r;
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

namespace {

// A copy of the SI fixture edition with `from` replaced by `to`, alone in a fresh directory.
fs::path edited_fixture(const std::string& dir_name, const std::string& from, const std::string& to) {
  const fs::path dir = fs::temp_directory_path() / (dir_name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = test::read_file(kFixtures / "fixture-si-envelope.yaml");
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  test::write_file(dir / "edited.yaml", text);
  return dir;
}

// `text` without its // comments (the rule is about code, not about examples in comments).
std::string code_only(const std::string& text) {
  std::string out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string line = text.substr(pos, eol - pos);
    const auto c = line.find("//");
    if (c != std::string::npos) line.erase(c);
    out += line + "\n";
    pos = eol + 1;
  }
  return out;
}

}  // namespace

TEST_CASE("the kernel never branches on an edition: no edition id or plugin name appears in its code") {
  // Every id the project ships or tests with, and every plugin name it builds.
  std::vector<std::string> names;
  for (const fs::path& dir : {kProvisions, kFixtures}) {
    const EditionCatalog catalog = EditionCatalog::load(dir);
    for (const auto& e : catalog.editions()) {
      names.push_back(e.id);
      names.push_back(e.plugin_name);
    }
  }
  PluginRegistry reg;
  reg.add_builtins();
  for (const auto& p : reg.plugins()) names.push_back(p.info().name);
  REQUIRE(std::find(names.begin(), names.end(), "rtri-2006-si-envelope") != names.end());
  REQUIRE(std::find(names.begin(), names.end(), "rigid-rocking") != names.end());

  std::size_t files = 0;
  for (const auto& f : fs::recursive_directory_iterator(fs::path(RUNSAFE_SOURCE_DIR) / "kernel")) {
    if (!f.is_regular_file()) continue;
    const std::string ext = f.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".in" && ext != ".txt") continue;
    ++files;
    const std::string code = code_only(test::read_file(f.path()));
    for (const auto& n : names) {
      INFO(f.path().string() << " names '" << n << "' outside a comment");
      CHECK(code.find(n) == std::string::npos);
    }
  }
  CHECK(files > 30);  // the scan saw the kernel
}

TEST_CASE("an edition is checked with the response definition it declares (input filter)") {
  const fs::path dir = edited_fixture("runsafe_test_engine_filtered", "structure: {damping: 0.05}",
                                      "structure: {damping: 0.05}\n"
                                      "response: {input_filter: {highpass_hz: 0.1, order: 4}, unit: cm/s}");
  EngineOptions o = options();
  o.provisions_dir = dir;
  Engine filtered(o), plain(options());
  const Verdict f = filtered.assess(class_request("fixture-si-envelope", 0.8));
  const Verdict p = plain.assess(class_request("fixture-si-envelope", 0.8));
  INFO(f.message);
  REQUIRE(f.trace.motions.size() == 2);
  const auto motions = filtered.ground()->at("GT").level("L1").load_motions();
  ResponseDefinition def = filtered.editions().at("fixture-si-envelope").response;
  REQUIRE(def.input_filter.enabled());
  for (std::size_t i = 0; i < 2; ++i) {
    const CrestResponse cr = crest_response(motions[i], {0.8, 0.05});
    const Motion hp = highpass_butterworth(cr.absolute_acceleration, 0.1, 4);
    CHECK(f.trace.motions[i].response == SiEvaluator(def.si, hp.dt())(hp.samples()).display_value());
    CHECK(f.trace.motions[i].response != p.trace.motions[i].response);
  }
  // The trace says how the response was computed.
  const TraceStep& rs = f.trace.steps.at(3);
  REQUIRE(rs.id == "response");
  CHECK_THAT(rs.description, Catch::Contains("high-pass 0.1 Hz"));
  CHECK(std::any_of(rs.inputs.begin(), rs.inputs.end(),
                    [](const TraceQuantity& q) { return q.name == "input_highpass_hz" && q.value == 0.1; }));
  fs::remove_all(dir);
}

TEST_CASE("an edition whose validity range exceeds its limit data is refused at bind time") {
  // The fixture's table covers 0.2–2.0 s; a validity range up to 2.5 s would promise limits
  // the data does not have.
  const fs::path dir =
      edited_fixture("runsafe_test_engine_range", "teq_range_s: [0.2, 2.0]", "teq_range_s: [0.2, 2.5]");
  EngineOptions o = options();
  o.provisions_dir = dir;
  Engine engine(o);
  CHECK_THROWS_WITH(engine.provision("fixture-si-envelope"),
                    Catch::Contains("edited.yaml:") && Catch::Contains("teq_range_s: [0.2, 2.5] s exceeds") &&
                        Catch::Contains("[0.2, 2] s") && Catch::Contains("si-envelope"));
  const Verdict v = engine.assess(class_request("fixture-si-envelope", 0.8));
  CHECK(v.status == VerdictStatus::error);
  CHECK_THAT(v.message, Catch::Contains("never extrapolated"));
  fs::remove_all(dir);
  // A range inside the data binds (and the shipped editions all bind).
  Engine shipped([] {
    EngineOptions s = options();
    s.provisions_dir = kProvisions;
    return s;
  }());
  for (const auto& id : shipped.editions().ids()) CHECK_NOTHROW(shipped.provision(id));
}

TEST_CASE("clauses per trace step: given ones are used, the others keep their old clause") {
  const fs::path dir = edited_fixture(
      "runsafe_test_engine_clauses",
      "clauses: {response: \"fixture clause R\", limit: \"fixture clause L\", verdict: \"fixture clause V\"}",
      "clauses: {response: \"fixture clause R\", limit: \"fixture clause L\", verdict: \"fixture clause V\",\n"
      "          request: \"fixture clause Q\", combination: \"fixture clause C\"}");
  EngineOptions o = options();
  o.provisions_dir = dir;
  Engine edited(o), plain(options());
  const Verdict e = edited.assess(class_request("fixture-si-envelope", 0.8));
  const Verdict p = plain.assess(class_request("fixture-si-envelope", 0.8));
  std::vector<std::string> ce, cp;
  for (const auto& s : e.trace.steps) ce.push_back(s.clause);
  for (const auto& s : p.trace.steps) cp.push_back(s.clause);
  const std::string id = "fixture-si-envelope: fixture clause ";
  CHECK(ce == std::vector<std::string>{id + "Q", id + "L", id + "L", id + "R", id + "C", id + "V"});
  CHECK(cp == std::vector<std::string>{id + "V", id + "L", id + "L", id + "R", id + "R", id + "V"});
  fs::remove_all(dir);
}

TEST_CASE("cached, uncached, built-in and module engines agree to the last bit") {
  EngineOptions nocache = options();
  nocache.cache_responses = false;
  Engine e1(options()), e2(nocache), e3(options(PluginSources::dynamic_only));
  REQUIRE(e3.plugins().find("si-envelope") != nullptr);
  REQUIRE_FALSE(e3.plugins().find("si-envelope")->builtin());
  const auto r = class_request("fixture-si-envelope", 0.7);
  const Verdict a = e1.assess(r), a2 = e1.assess(r), b = e2.assess(r), c = e3.assess(r);
  CHECK(a.response == a2.response);
  CHECK(a.response == b.response);
  CHECK(a.response == c.response);
  CHECK(a.limit == c.limit);
  CHECK(to_json(a.trace) == to_json(a2.trace));
  CHECK(to_json(a.trace) == to_json(b.trace));
  CHECK_FALSE(c.trace.plugin.builtin);
  CHECK(c.trace.plugin.sha256.size() == 64);
}

// A check loads only the module it needs, the one named after the plugin first (engine.cpp,
// load_plugins_until); which module serves it is what loading every module in order would give,
// except between two modules of one plugin in one directory, where the one so named is used.
TEST_CASE("modules: the one named after the plugin is loaded first in its directory and after earlier directories") {
  const fs::path dir = fs::temp_directory_path() / "runsafe_test_named_module_first";
  fs::remove_all(dir);
  const fs::path first = dir / "first", second = dir / "second";
  fs::create_directories(first);
  fs::create_directories(second);
  const fs::path mod = fs::path(RUNSAFE_BUILD_PLUGIN_DIR) / "runsafe_provision_si_envelope.so";
  fs::copy_file(mod, second / "aaa_copy.so");  // sorted before the named module, same plugin
  fs::copy_file(mod, second / "runsafe_provision_si_envelope.so");
  const auto r = class_request("fixture-si-envelope", 0.7);
  EngineOptions o = options(PluginSources::dynamic_only);
  o.plugin_dirs = {second};
  const Verdict a = Engine(o).assess(r);
  CHECK(fs::path(a.trace.plugin.file).filename() == "runsafe_provision_si_envelope.so");
  // A module of the plugin in an earlier directory is used, whatever its file name.
  fs::copy_file(mod, first / "zzz_copy.so");
  o.plugin_dirs = {first, second};
  Engine e(o);
  const Verdict b = e.assess(r);
  CHECK(fs::path(b.trace.plugin.file).filename() == "zzz_copy.so");
  CHECK(a.response == b.response);
  // Listing afterwards still reports every module (the two copies as duplicates).
  std::size_t duplicates = 0;
  for (const auto& rep : e.plugins().reports()) duplicates += rep.status == PluginLoadStatus::duplicate;
  CHECK(duplicates >= 2);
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

namespace {

// A ground class "GS" whose one design motion is a sinusoid A·sin(Ωt) (a cosine ramp of 60 s, then
// 80 s steady), so that the crest response and its SI have a closed form.
constexpr double kSineA = 40.0;                              // gal
constexpr double kSineOmega = 2.0 * 3.14159265358979323846;  // rad/s (ground period 1 s)

fs::path sine_ground_dir() {
  struct TempDir {
    fs::path path =
        fs::temp_directory_path() / ("runsafe_test_engine_sine_" + std::to_string(::getpid()));
    TempDir() { fs::remove_all(path); }
    ~TempDir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const TempDir temp;
  const fs::path& dir = temp.path;
  if (fs::exists(dir / "GS.yaml")) return dir;
  fs::create_directories(dir / "motions");
  const double dt = 0.01, ramp = 60.0, total = 140.0;
  std::vector<double> a;
  for (std::size_t i = 0; dt * static_cast<double>(i) < total; ++i) {
    const double t = dt * static_cast<double>(i);
    // a slow cosine ramp: near resonance (T = 0.9-1.1 s, h = 0.05) a 10 s ramp leaves beating
    // transients of up to 10 % in the oscillator peaks; after 60 s they are below 0.2 %
    const double w = t < ramp ? 0.5 * (1.0 - std::cos(3.14159265358979323846 * t / ramp)) : 1.0;
    a.push_back(kSineA * w * std::sin(kSineOmega * t));
  }
  const fs::path f = dir / "motions" / "GS_L1_1.csv";
  write_motion_csv(f, Motion(a, dt, AccelUnit::gal),
                   {{"note", "TEST FIXTURE: sinusoid 40 gal, 1 s"}});
  std::ofstream(dir / "GS.yaml")
      << "schema: runsafe-ground-class/1\nid: GS\nname: 'TEST FIXTURE sinusoid'\ndescription: "
         "'fixture'\n"
         "standard: 'none'\nsource: 'test fixture'\nstatus: 'fixture'\nlevels:\n"
         "  - id: L1\n    description: 'fixture level'\n    source: 'fixture'\n"
         "    spectrum: {damping: 0.05, unit: gal, plateau: 350, tc: 1.4,\n"
         "               falling: {coefficient: 490, exponent: -1},\n"
         "               sources: {plateau: x, tc: x, falling: x}}\n"
         "    motions:\n      - {label: S1, file: motions/GS_L1_1.csv, sha256: "
      << sha256_file(f) << "}\n";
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

TEST_CASE("lazy catalogs: a request reads only its own edition and class, the trace is the eager one's") {
  const fs::path dir = fs::temp_directory_path() / ("runsafe_test_engine_lazy_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "ed");
  fs::create_directories(dir / "gr");
  for (const auto& f : fs::directory_iterator(kFixtures)) fs::copy(f.path(), dir / "ed" / f.path().filename());
  for (const auto& f : fs::directory_iterator(fixture_ground_dir()))
    fs::copy(f.path(), dir / "gr" / f.path().filename(), fs::copy_options::recursive);
  // A malformed edition and a malformed class that the request does not use.
  std::ofstream(dir / "ed" / "zz-broken.yaml") << "schema: runsafe-edition/1\nid: [not, an, id\n";
  std::ofstream(dir / "gr" / "GB.yaml") << "schema: runsafe-ground-class/1\nid: GB\nname: x\nname: y\n";
  EngineOptions o = options();
  o.provisions_dir = dir / "ed";
  o.ground_dir = dir / "gr";
  Engine lazy(o);  // an eager load would refuse the directory for zz-broken.yaml
  const auto r = class_request("fixture-si-envelope", 0.8);
  const Verdict v = lazy.assess(r);
  INFO(v.message);
  REQUIRE(v.status != VerdictStatus::error);
  // The same trace, hashes included, as an engine on the clean directories.
  CHECK(to_json(v.trace) == to_json(Engine(options()).assess(r).trace));
  CHECK(v.trace.edition_sha256 == sha256_file(dir / "ed" / "fixture-si-envelope.yaml"));
  // The default edition (defaults.yaml) is found the same way.
  AssessmentRequest d = r;
  d.edition.clear();
  CHECK(lazy.assess(d).status != VerdictStatus::error);
  // What is not used is still checked when it is asked for, with located errors.
  const Verdict bad_class = lazy.assess([&] {
    AssessmentRequest b = r;
    b.ground_class = "GB";
    return b;
  }());
  CHECK(bad_class.status == VerdictStatus::error);
  CHECK_THAT(bad_class.message, Catch::Contains("GB.yaml:4:") && Catch::Contains("duplicate key"));
  CHECK_THROWS_WITH(lazy.ground()->classes(), Catch::Contains("GB.yaml:4:"));
  const Verdict unknown = lazy.assess(class_request("no-such-edition", 0.8));
  CHECK(unknown.status == VerdictStatus::error);
  CHECK_THAT(unknown.message, Catch::Contains("zz-broken.yaml:"));
  CHECK_THROWS_WITH(lazy.editions().editions(), Catch::Contains("zz-broken.yaml:"));
  CHECK_THROWS_WITH(EditionCatalog::load(dir / "ed"), Catch::Contains("zz-broken.yaml:"));
  // The one that was read stays usable (references stay valid while more is read).
  CHECK(lazy.assess(r).status == v.status);
  fs::remove_all(dir);
}

TEST_CASE("lazy catalogs: an edition in a file not named by its id, and unknown ids, as an eager load") {
  const fs::path dir = fs::temp_directory_path() / ("runsafe_test_engine_lazy2_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(kFixtures / "fixture-si-envelope.yaml", dir / "renamed.yaml");
  fs::copy(kFixtures / "fixture-pv-table.yaml", dir / "fixture-pv-table.yaml");
  const EditionCatalog eager = EditionCatalog::load(dir), lazy = EditionCatalog::open(dir);
  CHECK(lazy.at("fixture-si-envelope").file_sha256 == eager.at("fixture-si-envelope").file_sha256);
  CHECK(lazy.at("fixture-pv-table").file_sha256 == eager.at("fixture-pv-table").file_sha256);
  CHECK(lazy.ids() == eager.ids());
  std::string e1, e2;
  try {
    (void)eager.at("nope");
  } catch (const std::exception& e) {
    e1 = e.what();
  }
  try {
    (void)EditionCatalog::open(dir).at("nope");
  } catch (const std::exception& e) {
    e2 = e.what();
  }
  CHECK_FALSE(e1.empty());
  CHECK(e1 == e2);
  const GroundCatalog g_eager = GroundCatalog::load(fixture_ground_dir()), g_lazy = GroundCatalog::open(fixture_ground_dir());
  CHECK(g_lazy.at("GT").file_sha256 == g_eager.at("GT").file_sha256);
  std::string g1, g2;
  try {
    (void)g_eager.at("G9");
  } catch (const std::exception& e) {
    g1 = e.what();
  }
  try {
    (void)g_lazy.at("G9");
  } catch (const std::exception& e) {
    g2 = e.what();
  }
  CHECK_FALSE(g1.empty());
  CHECK(g1 == g2);
  fs::remove_all(dir);
}

// The engine: verdicts against independent computations, ground-class motions, combination,
// not-applicable and error verdicts, deterministic trace JSON and its replay.
// This file: an edition bound to its response definition and validity, clauses per trace step,
// engines that agree to the bit, which module is loaded, and the lazy catalogs.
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

// Edition files: the shipped editions, the fixtures, and strict validation messages.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

const fs::path kProvisions = fs::path(RUNSAFE_SOURCE_DIR) / "provisions";
const fs::path kFixtures = fs::path(RUNSAFE_SOURCE_DIR) / "tests/data/editions";

// This file's short name for the shared helper (support/test_files.hpp); a function, not a
// reference: the cases call it unqualified beside POSIX ::read (unistd.h), and only a function overloads.
std::string read(const fs::path& p) { return test::read_file(p); }

// Writes `text` into a fresh directory and returns the file path.
fs::path write_edition(const std::string& name, const std::string& text) {
  // One directory per process: ctest runs cases (and other checkouts their suites) in parallel.
  const fs::path dir = fs::temp_directory_path() / ("runsafe_test_edition_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / name;
  test::write_file(f, text);
  return f;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  REQUIRE(pos != std::string::npos);
  return s.replace(pos, from.size(), to);
}

// The error message of loading `text` as an edition.
std::string error_of(const std::string& text) {
  const fs::path f = write_edition("e.yaml", text);
  try {
    load_edition(f);
  } catch (const InputError& e) {
    CHECK(e.file() == f.string());
    return e.what();
  }
  FAIL("no error for an invalid edition");
  return {};
}

}  // namespace

TEST_CASE("the shipped editions load, with a default that exists") {
  const EditionCatalog c = EditionCatalog::load(kProvisions);
  REQUIRE(!c.editions().empty());
  REQUIRE(!c.default_edition().empty());
  CHECK_NOTHROW(c.at(c.default_edition()));
  CHECK(c.default_level() == "L1");
  for (const auto& e : c.editions()) {
    INFO(e.id);
    CHECK(e.file_sha256.size() == 64);
    for (const auto& a : e.assumptions) CHECK(!a.alternatives.empty());
    CHECK_NOTHROW(nlohmann::json::parse(e.limit_json));
  }
  const Edition& old = c.at("rtri-1999-si-sinusoid");
  CHECK(old.plugin_name == "si-sinusoid");
  CHECK(old.response.si.damping == 0.05);
  CHECK(old.response.si.spectrum == SpectrumKind::PSV);
  CHECK(old.response.si.normalisation == SiNormalisation::per_range);
  CHECK(old.response.si.t1 == 0.1);
  CHECK(old.response.si.t2 == 2.5);
  CHECK(std::string(old.response.si.display_unit()) == "cm/s");
  // Each default SI choice is recorded as an assumption.
  for (const char* id : {"si-damping", "si-spectrum", "si-range", "si-normalisation"}) {
    INFO(id);
    CHECK(std::any_of(old.assumptions.begin(), old.assumptions.end(),
                      [&](const EditionAssumption& a) { return a.id == id; }));
  }
}

TEST_CASE("no invented curve is shipped: table editions in provisions/ say where the numbers come from") {
  const EditionCatalog c = EditionCatalog::load(kProvisions);
  for (const auto& e : c.editions()) {
    const auto j = nlohmann::json::parse(e.limit_json);
    if (!j.contains("values")) continue;
    INFO(e.id);
    const std::string src = j.at("source").get<std::string>();
    CHECK(src.find("FIXTURE") == std::string::npos);
    // written by a command that computes them: `runsafe derive`, or `runsafe vehicle-curve
    // --edition-out` (the 1999-type sinusoid edition of the multibody car)
    CHECK((src.find("runsafe derive") != std::string::npos ||
           src.find("runsafe vehicle-curve") != std::string::npos));
  }
}

TEST_CASE("fixture editions load and are labelled as fixtures") {
  const EditionCatalog c = EditionCatalog::load(kFixtures);
  CHECK(c.ids() == std::vector<std::string>{"fixture-pv-table", "fixture-si-envelope"});
  CHECK(c.default_edition() == "fixture-si-envelope");
  for (const auto& e : c.editions()) CHECK_THAT(e.title, Catch::Contains("TEST FIXTURE"));
  CHECK(c.at("fixture-pv-table").response.index == IndexKind::PV);
  CHECK(c.at("fixture-pv-table").combination == Combination::mean);
  CHECK_THROWS_WITH(c.at("nope"), Catch::Contains("fixture-pv-table"));
}

TEST_CASE("validation names file, line and field") {
  const std::string good = read(kFixtures / "fixture-si-envelope.yaml");
  REQUIRE_NOTHROW(load_edition(write_edition("good.yaml", good)));

  SECTION("unknown top-level key, with its line") {
    const std::string msg = error_of(good + "colour: red\n");
    const auto lines = std::count(good.begin(), good.end(), '\n');
    std::string expected = ":";  // appended piecewise: GCC 12 -Wrestrict false positive on "x" + s
    expected.append(std::to_string(lines + 1)).append(": colour: unknown key");
    CHECK_THAT(msg, Catch::Contains(expected));
  }
  SECTION("unknown nested key") {
    CHECK_THAT(error_of(replace(good, "structure: {damping: 0.05}", "structure: {damping: 0.05, mass: 1}")),
               Catch::Contains("structure.mass: unknown key"));
  }
  SECTION("missing field") {
    CHECK_THAT(error_of(replace(good, "combination: max\n", "")), Catch::Contains("combination: missing"));
  }
  SECTION("wrong type") {
    CHECK_THAT(error_of(replace(good, "damping: 0.05, t1_s", "damping: high, t1_s")),
               Catch::Contains("si_definition.damping: must be a finite number"));
  }
  SECTION("bad enumerations") {
    CHECK_THAT(error_of(replace(good, "normalisation: per_range", "normalisation: by_2.4")),
               Catch::Contains("si_definition.normalisation: must be none or per_range"));
    CHECK_THAT(error_of(replace(good, "combination: max", "combination: median")),
               Catch::Contains("combination: must be mean or max"));
    CHECK_THAT(error_of(replace(good, "index: SI", "index: PGA")), Catch::Contains("index: must be SI or PV"));
  }
  SECTION("inconsistent SI definition") {
    CHECK_THAT(error_of(replace(good, "step_s: 0.01", "step_s: 0.7")), Catch::Contains("si_definition"));
  }
  SECTION("response block: every field checked, with its line") {
    const std::string st = "structure: {damping: 0.05}";
    CHECK_NOTHROW(load_edition(write_edition(
        "r.yaml", replace(good, st, st + "\nresponse: {input_filter: none, unit: cm/s}"))));
    CHECK_THAT(error_of(replace(good, st, st + "\nresponse: {unit: cm}")),
               Catch::Contains(":18: response.unit: is 'cm' but this definition gives SI in 'cm/s'"));
    CHECK_THAT(error_of(replace(good, st, st + "\nresponse: {pv_baseline: mean}")),
               Catch::Contains("response.pv_baseline: applies to PV only"));
    CHECK_THAT(error_of(replace(good, st, st + "\nresponse: {input_filter: {highpass_hz: 0.1, order: 2.5}}")),
               Catch::Contains("response.input_filter.order: must be a whole number"));
    CHECK_THAT(error_of(replace(good, st, st + "\nresponse: {input_filter: {highpass_hz: 0.1}}")),
               Catch::Contains("response.input_filter.order: missing"));
    CHECK_THAT(error_of(replace(good, st, st + "\nresponse: {input_filter: lowpass}")),
               Catch::Contains("response.input_filter: must be none or {highpass_hz, order}"));
    CHECK_THAT(error_of(replace(good, st, st + "\nresponse: {filter: none}")),
               Catch::Contains("response.filter: unknown key"));
    const Edition e = load_edition(write_edition(
        "r2.yaml", replace(good, st, st + "\nresponse: {input_filter: {highpass_hz: 0.2, order: 2}}")));
    CHECK(e.response.input_filter == InputFilter{0.2, 2});
  }
  SECTION("bad range and version") {
    CHECK_THAT(error_of(replace(good, "teq_range_s: [0.2, 2.0]", "teq_range_s: [2.0, 0.2]")),
               Catch::Contains("teq_range_s: needs 0 < min < max"));
    CHECK_THAT(error_of(replace(good, "min_version: \"1.0.0\"", "min_version: \"one\"")),
               Catch::Contains("plugin.min_version"));
  }
  SECTION("assumptions need alternatives") {
    CHECK_THAT(error_of(replace(good, "alternatives: [\"none\"]", "alternatives: []")),
               Catch::Contains("assumptions[0].alternatives"));
  }
  SECTION("data status: required, from the closed list") {
    CHECK_THAT(error_of(replace(good, "status: fixture\n", "")), Catch::Contains("status: missing"));
    CHECK_THAT(error_of(replace(good, "status: fixture", "status: official")),
               Catch::Contains("status: must be one of printed, digitised, transcribed-unverified, "
                               "reconstructed, derived, fixture, got 'official'"));
  }
  SECTION("scope: levels and their source are required") {
    CHECK_THAT(error_of(replace(good, "levels: [L1]", "levels: []")), Catch::Contains("scope.levels: must be a non-empty list"));
    CHECK_THAT(error_of(replace(good, "levels: [L1]", "levels: [L2]")), Catch::Contains("'L2' is ambiguous"));
    CHECK_THAT(error_of(replace(good, "  source: \"test fixture\"\n", "")), Catch::Contains("scope.source: missing"));
  }
  SECTION("basis.vehicle_file: a confined relative path and a SHA-256, each refused with its line") {
    const std::string sc = "  source: \"test fixture\"\n";
    const std::string hash = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";
    auto with = [&](const std::string& path, const std::string& sum) {
      return replace(good, sc, sc + "basis:\n  kind: standard\n  vehicle_file: {path: " + path + ", sha256: " + sum + "}\n");
    };
    const Edition e = load_edition(write_edition("vf.yaml", with("vehicles/car.yaml", hash)));
    CHECK(e.basis_vehicle_file == "vehicles/car.yaml");
    CHECK(e.basis_vehicle_file_sha256 == hash);
    for (const std::string bad : {"/etc/passwd", "../vehicles/car.yaml", "vehicles/../../car.yaml", "vehicles//car.yaml",
                                  "./car.yaml", "'vehicles\\car.yaml'", "vehicles/"}) {
      INFO(bad);
      CHECK_THAT(error_of(with(bad, hash)),
                 Catch::Contains(":15: basis.vehicle_file.path: must be a path relative to the data root"));
    }
    CHECK_THAT(error_of(with("vehicles/car.yaml", hash.substr(1))),
               Catch::Contains(":15: basis.vehicle_file.sha256: must be 64 lower-case hex digits"));
    std::string upper = hash;
    upper[10] = 'A';
    CHECK_THAT(error_of(with("vehicles/car.yaml", upper)), Catch::Contains("basis.vehicle_file.sha256: must be 64"));
    CHECK_THAT(error_of(replace(good, sc, sc + "basis:\n  kind: standard\n  vehicle_file: {path: vehicles/car.yaml}\n")),
               Catch::Contains("basis.vehicle_file.sha256: missing"));
    CHECK_THAT(error_of(replace(good, sc, sc + "basis:\n  kind: standard\n  vehicle_file: vehicles/car.yaml\n")),
               Catch::Contains("basis.vehicle_file"));
    // no vehicle file: nothing recorded
    CHECK(load_edition(kProvisions / "rtri-2006-si-envelope.yaml").basis_vehicle_file.empty());
  }
  SECTION("wrong schema") {
    CHECK_THAT(error_of(replace(good, "runsafe-edition/1", "runsafe-edition/2")),
               Catch::Contains("schema: must be 'runsafe-edition/1'"));
  }
}

TEST_CASE("catalog: duplicate ids and a default that does not exist are errors") {
  const fs::path dir = fs::temp_directory_path() / "runsafe_test_catalog";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string good = read(kFixtures / "fixture-si-envelope.yaml");
  std::ofstream(dir / "a.yaml") << good;
  std::ofstream(dir / "b.yaml") << good;
  CHECK_THROWS_WITH(EditionCatalog::load(dir), Catch::Contains("already defined"));
  fs::remove(dir / "b.yaml");
  std::ofstream(dir / "defaults.yaml") << "schema: runsafe-defaults/1\ndefault_edition: ghost\n";
  CHECK_THROWS_WITH(EditionCatalog::load(dir), Catch::Contains("defaults.yaml:2: default_edition"));
  fs::remove_all(dir);
}

TEST_CASE("limit blocks become typed JSON") {
  const auto j = nlohmann::json::parse(yaml_text_to_json(
      "a: 1\nb: 0.75\nc: \"0.5\"\nd: [1, 2.5]\ne: true\nf: ~\ng: text\nh: 1.0.0\n"));
  CHECK(j["a"] == 1);
  CHECK(j["b"] == 0.75);
  CHECK(j["c"] == "0.5");
  CHECK(j["d"][1] == 2.5);
  CHECK(j["e"] == true);
  CHECK(j["f"].is_null());
  CHECK(j["g"] == "text");
  CHECK(j["h"] == "1.0.0");
}

TEST_CASE("semantic versions compare numerically") {
  CHECK(compare_versions("1.10.0", "1.9.9") > 0);
  CHECK(compare_versions("1.0.0", "1.0.0") == 0);
  CHECK(compare_versions("0.9.0", "1.0.0") < 0);
  CHECK_THROWS_AS(compare_versions("1.0", "1.0.0"), Error);
}

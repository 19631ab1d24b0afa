// Issue 23 item 5: every numeric field of a vehicle file has a documented plausible range; every
// shipped file stays inside; each bound refuses a value beyond it with file, line, field and range.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "multibody.hpp"
#include "parameter_ranges.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

using runsafe::make_multibody_model;
using runsafe::multibody_parameter_names;
using runsafe::multibody_parameter_range;
using runsafe::parse_vehicle_file;

namespace {

// This file's short name for the shared helper (support/test_files.hpp).
const auto& slurp = runsafe::test::read_file;

// `text` with parameter `key`'s value replaced by `value` (inline `{value: …,` or block `value: …`).
std::string with_value(std::string text, const std::string& key, const std::string& value) {
  const auto k = text.find("\n  " + key + ":");
  REQUIRE(k != std::string::npos);
  const auto v = text.find("value: ", k);
  REQUIRE(v != std::string::npos);
  const auto start = v + 7;
  const auto end = text.find_first_of(",}\n", start);
  text.replace(start, end - start, value);
  return text;
}

std::string number(double x) { return fmt::format("{:.17g}", x); }

}  // namespace

TEST_CASE("vehicle files: every parameter has a plausible range, every shipped file is inside") {
  for (const auto& [name, unit] : multibody_parameter_names()) {
    INFO(name);
    const auto* r = multibody_parameter_range(name);
    REQUIRE(r);
    CHECK(r->min <= r->max);
    CHECK(std::string(r->why).size() > 10);
  }
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(runsafe::test::source_path("vehicles"))) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    INFO(e.path().filename().string());
    const runsafe::VehicleFile vf = parse_vehicle_file(slurp(e.path()), e.path().filename().string());
    for (const auto& p : vf.provenance) {
      INFO(p.name << " = " << p.value);
      const auto* r = multibody_parameter_range(p.name);
      REQUIRE(r);
      CHECK(p.value >= r->min);
      CHECK(p.value <= r->max);
    }
  }
  CHECK(files >= 2);
}

TEST_CASE("vehicle files: each bound refuses the value beyond it, naming file, line, field and range") {
  const std::string coach = slurp(runsafe::test::source_path("vehicles/manchester-coach.yaml"));
  REQUIRE_NOTHROW(parse_vehicle_file(coach, "x.yaml"));
  int checked = 0;
  for (const auto& [name, unit] : multibody_parameter_names()) {
    if (coach.find("\n  " + name + ":") == std::string::npos) continue;  // optional, not in the file
    const auto* r = multibody_parameter_range(name);
    REQUIRE(r);
    // Just beyond each bound (a zero lower bound: a negative value).
    const double below = r->min == 0 ? -1e-3 : r->min * (1 - 1e-3);
    const double above = r->max * (1 + 1e-3);
    for (double bad : {below, above}) {
      INFO(name << " = " << number(bad));
      CHECK_THROWS_WITH(parse_vehicle_file(with_value(coach, name, number(bad)), "x.yaml"),
                        Catch::StartsWith("x.yaml:") &&
                            Catch::Contains(fmt::format("parameter '{}' = {} is outside the plausible range [{}, {}] {}",
                                                        name, number(bad), r->min, r->max, unit)));
    }
    // The bounds themselves are inside.
    CHECK_NOTHROW(parse_vehicle_file(with_value(coach, name, number(r->min)), "x.yaml"));
    CHECK_NOTHROW(parse_vehicle_file(with_value(coach, name, number(r->max)), "x.yaml"));
    ++checked;
  }
  CHECK(checked >= 45);
}

TEST_CASE("vehicle-config overrides (--vehicle-config): each bound refuses the value beyond it, naming the source, field and range") {
  const std::string dir = runsafe::test::source_path("vehicles").string();
  int checked = 0;
  for (const auto& [name, unit] : multibody_parameter_names()) {
    const auto* r = multibody_parameter_range(name);
    REQUIRE(r);
    const double below = r->min == 0 ? -1e-3 : r->min * (1 - 1e-3);
    const double above = r->max * (1 + 1e-3);
    for (double bad : {below, above}) {
      const std::string config = fmt::format(R"({{"{}": {}}})", name, number(bad));
      INFO(config);
      CHECK_THROWS_WITH(
          make_multibody_model(config, dir),
          Catch::Contains("override in the configuration JSON (--vehicle-config, not vehicle file") &&
              Catch::Contains(fmt::format("parameter '{}' = {} is outside the plausible range [{}, {}] {}",
                                          name, nlohmann::json::parse(number(bad)).dump(), r->min, r->max, unit)));
    }
    // At a bound the range lets it through; the model's own consistency checks may still refuse
    // a combination (a spring top below its bottom), but never with the range message.
    for (double ok : {r->min, r->max}) {
      const std::string config = fmt::format(R"({{"{}": {}}})", name, number(ok));
      INFO(config);
      try {
        make_multibody_model(config, dir);
      } catch (const std::exception& e) {
        CHECK_THAT(e.what(), !Catch::Contains("plausible range"));
      }
    }
    ++checked;
  }
  CHECK(checked >= 49);
  // A file's value inside its range and an override inside it: accepted, recorded as an assumption.
  const auto m = make_multibody_model(R"({"car_body_mass": 40000})", dir);
  REQUIRE(m);
}

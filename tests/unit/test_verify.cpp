// verify: a replay with the same data is "reproduced"; a changed edition file, a changed value (one
// ulp), an edited request are each reported; the CLI exit codes 0 / 1 / 3.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "report_fixture.hpp"
#include "runsafe/error.hpp"
#include "runsafe/report.hpp"

using namespace runsafe;
using runsafe::test::Fixture;
using runsafe::test::decided;

namespace {

bool has_kind(const std::vector<TraceDifference>& d, const std::string& kind) {
  return std::any_of(d.begin(), d.end(), [&](const TraceDifference& x) { return x.kind == kind; });
}

// Copies the provisions directory; returns the copy and the default edition's file in it.
std::filesystem::path copy_provisions(const Fixture& fx, Engine& engine, std::filesystem::path& edition_file) {
  const auto dir = fx.root / "provisions";
  std::filesystem::copy(fx.provisions, dir, std::filesystem::copy_options::recursive);
  const Edition& e = engine.editions().at(engine.editions().default_edition());
  edition_file = dir / e.file.filename();
  return dir;
}

}  // namespace

TEST_CASE("a replay with the same data is reproduced", "[verify]") {
  Fixture fx;
  Engine engine(fx.options());
  const Verdict v = decided(engine);
  const Trace t = trace_from_json(to_json(v.trace));  // through JSON, as from a file
  Engine fresh(fx.options());
  const VerifyResult r = verify_trace(fresh, t);
  for (const auto& d : r.differences) UNSCOPED_INFO(d.describe());
  CHECK(r.reproduced);
  CHECK(r.differences.empty());
  CHECK(r.replay == v.trace);
}

TEST_CASE("compare_traces finds a one-ulp value change and an edited request", "[verify]") {
  Fixture fx;
  Engine engine(fx.options());
  const Verdict v = decided(engine);
  Trace t = v.trace;
  t.response = std::nextafter(t.response, 1e300);
  auto d = compare_traces(t, v.trace);
  REQUIRE(d.size() == 1);
  CHECK(d[0].kind == "value");
  CHECK(d[0].field == "response");
  CHECK(d[0].numeric);
  CHECK(d[0].describe().find("ulp") == std::string::npos);         // plain words by default
  CHECK(d[0].describe().find("units in the last place") == std::string::npos);
  CHECK(d[0].describe(true).find("; 1 units in the last place apart") != std::string::npos);

  Trace edited = v.trace;
  edited.request.teq_s = edited.request.teq_s + 0.01;  // request changed, hash not updated
  d = compare_traces(edited, v.trace);
  CHECK(has_kind(d, "trace"));
  CHECK(has_kind(d, "request"));

  Trace other_plugin = v.trace;
  other_plugin.plugin.version = "0.9.0";
  d = compare_traces(other_plugin, v.trace);
  REQUIRE(d.size() == 1);
  CHECK(d[0].kind == "plugin");
  CHECK(d[0].recorded == "0.9.0");
}

TEST_CASE("a tampered edition file is reported as a changed data file and changed values", "[verify]") {
  Fixture fx;
  Engine engine(fx.options());
  const Verdict v = decided(engine);
  std::filesystem::path file;
  const auto dir = copy_provisions(fx, engine, file);
  std::string text = test::read_file(file);
  SECTION("a comment only: the hash differs, the values do not") {
    test::write_file(file, text + "# tampered\n");
    EngineOptions o = fx.options();
    o.provisions_dir = dir;
    Engine now(o);
    const VerifyResult r = verify_trace(now, v.trace);
    CHECK_FALSE(r.reproduced);
    CHECK(has_kind(r.differences, "edition"));
    CHECK(has_kind(r.differences, "data-file"));
    CHECK_FALSE(has_kind(r.differences, "value"));
  }
  SECTION("a changed number: the values differ too") {
    // Every edition states the structure damping; 0.05 -> 0.06 changes the response.
    const std::string from = "structure: {damping: 0.05}";
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), "structure: {damping: 0.06}");
    // a derived edition also records the definition it was derived with (checked at load):
    // change it consistently, so the edition loads and only the numbers differ
    if (const auto rd = text.find("structure.damping=0.05;"); rd != std::string::npos)
      text.replace(rd, 23, "structure.damping=0.06;");
    test::write_file(file, text);
    EngineOptions o = fx.options();
    o.provisions_dir = dir;
    Engine now(o);
    const VerifyResult r = verify_trace(now, v.trace);
    for (const auto& d : r.differences) UNSCOPED_INFO(d.describe());
    CHECK_FALSE(r.reproduced);
    CHECK(has_kind(r.differences, "edition"));
    CHECK(has_kind(r.differences, "value"));
    CHECK(std::any_of(r.differences.begin(), r.differences.end(),
                      [](const TraceDifference& d) { return d.field == "response"; }));
  }
}

TEST_CASE("runsafe verify exit codes: 0 reproduced, 1 not reproduced, 3 error", "[verify][cli]") {
  Fixture fx;
  const auto trace = fx.root / "t.json";
  auto r = test::run(fmt::format("{} check {} --ground G3 --level L1 --teq 0.8 --json '{}' -q", test::cli(),
                                 fx.cli_data(), trace.string()));
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  r = test::run(fmt::format("{} verify '{}' {}", test::cli(), trace.string(), fx.cli_data()));
  CHECK(r.code == 0);
  CHECK(r.out.rfind("reproduced", 0) == 0);

  // A tampered copy of the provisions: not reproduced, the edition file is named.
  Engine engine(fx.options());
  std::filesystem::path file;
  const auto dir = copy_provisions(fx, engine, file);
  test::write_file(file, test::read_file(file) + "# tampered\n");
  r = test::run(fmt::format("{} verify '{}' --builtin-plugins --provisions '{}' --ground-dir '{}'", test::cli(),
                            trace.string(), dir.string(), fx.ground.string()));
  CHECK(r.code == 1);
  CHECK(r.out.find("NOT reproduced") != std::string::npos);
  CHECK(r.out.find(file.filename().string()) != std::string::npos);
  CHECK(r.out.rfind("reproduced", 0) != 0);

  r = test::run(fmt::format("{} verify '{}' {}", test::cli(), (fx.root / "missing.json").string(), fx.cli_data()));
  CHECK(r.code == 3);
  test::write_file(fx.root / "bad.json", "{\"schema\": 1");
  r = test::run(fmt::format("{} verify '{}' {}", test::cli(), (fx.root / "bad.json").string(), fx.cli_data()));
  CHECK(r.code == 3);
  r = test::run(fmt::format("{} verify", test::cli()));
  CHECK(r.code == 64);
}

TEST_CASE("verify root cause: an edited edition entry is named with its T_eq and both values", "[verify]") {
  Fixture fx;
  Engine engine(fx.options());
  // 0.8 s is a table point of the shipped default edition: the entry at 0.8 s is edited.
  const Verdict v = engine.assess(test::request("", "G3", "L1", 0.8));
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  std::filesystem::path file;
  const auto dir = copy_provisions(fx, engine, file);
  std::string text = test::read_file(file);
  const TraceStep* limit = nullptr;
  for (const auto& s : v.trace.steps)
    if (s.id == "limit") limit = &s;
  REQUIRE(limit != nullptr);
  REQUIRE(limit->inputs.size() == 2);  // a table point: T_eq[k], SI_L[k]
  const std::string old_value = fmt::format("{}", limit->inputs[1].value);
  const auto at = text.find(", " + old_value + ",");
  REQUIRE(at != std::string::npos);
  text.replace(at + 2, old_value.size(), "97.0742");
  test::write_file(file, text);
  EngineOptions o = fx.options();
  o.provisions_dir = dir;
  Engine now(o);
  const VerifyResult r = verify_trace(now, v.trace);
  CHECK_FALSE(r.reproduced);
  CHECK(r.root_cause == fmt::format("edition file {} changed: SI_L at T_eq 0.8 s is 97.0742, the trace recorded {}",
                                    file.filename().string(), old_value));
  // Steps are numbered from 1, as in the report.
  CHECK(std::any_of(r.differences.begin(), r.differences.end(),
                    [](const TraceDifference& d) { return d.field.rfind("step 3 (limit)", 0) == 0; }));
}

TEST_CASE("verify root cause: an edited trace says so in words", "[verify]") {
  Fixture fx;
  Engine engine(fx.options());
  const Verdict v = decided(engine);
  Trace edited = v.trace;
  edited.request.teq_s += 0.05;
  VerifyResult r = verify_trace(engine, edited);
  CHECK(r.root_cause == "the trace itself was edited: its request hash does not match its request");

  Trace forged = v.trace;  // verdict summary changed by hand, steps left alone
  forged.status = forged.status == "pass" ? "fail" : "pass";
  forged.limit = 120.0;
  CHECK_THAT(trace_self_check(forged), Catch::StartsWith("the trace itself was edited: its verdict summary "
                                                          "does not match its own steps") &&
                                          Catch::Contains("limit 120"));
  r = verify_trace(engine, forged);
  CHECK_THAT(r.root_cause, Catch::StartsWith("the trace itself was edited"));
  CHECK(trace_self_check(v.trace).empty());
}

// Issue 21: the car behind the limit is named wherever a verdict is shown. The trace carries the
// edition's basis.vehicle as edition.vehicle (written only when the edition names one); a trace
// written before the field existed still replays, since the field restates the hashed edition.
TEST_CASE("the trace names the vehicle behind the limit, an older trace without it still replays", "[verify][vehicle]") {
  Fixture fx;
  Engine engine(fx.options());
  const std::string id = "rtri-2006-si-design-japanese-type";
  const Verdict v = engine.assess(test::request(id, "G3", "L1", 0.8));
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  CHECK(v.trace.edition_vehicle == "multibody 1.1.0 (shinkansen-200-type)");
  CHECK(v.trace.edition_vehicle == engine.editions().at(id).basis_vehicle);
  // The rigid-rocking editions name theirs too.
  CHECK(engine.assess(test::request("rtri-2006-si-envelope", "G3", "L1", 0.8)).trace.edition_vehicle ==
        "rigid-rocking 1.0.0");

  const std::string json = to_json(v.trace);
  nlohmann::json j = nlohmann::json::parse(json);
  CHECK(j["edition"]["vehicle"] == "multibody 1.1.0 (shinkansen-200-type)");
  CHECK(to_json(trace_from_json(json)) == json);
  CHECK(trace_from_json(json).edition_vehicle == v.trace.edition_vehicle);

  SECTION("an edition that names no vehicle: no edition.vehicle key, as before") {
    Trace t = v.trace;
    t.edition_vehicle.clear();
    CHECK_FALSE(nlohmann::json::parse(to_json(t))["edition"].contains("vehicle"));
  }
  SECTION("a trace written before edition.vehicle existed is reproduced") {
    j["edition"].erase("vehicle");
    const Trace old = trace_from_json(j.dump(2) + "\n");
    CHECK(old.edition_vehicle.empty());
    Engine fresh(fx.options());
    const VerifyResult r = verify_trace(fresh, old);
    for (const auto& d : r.differences) UNSCOPED_INFO(d.describe());
    CHECK(r.reproduced);
    CHECK(r.replay.edition_vehicle == "multibody 1.1.0 (shinkansen-200-type)");
  }
  SECTION("a trace naming another vehicle is not reproduced") {
    j["edition"]["vehicle"] = "multibody 1.1.0 (manchester-coach)";
    const VerifyResult r = verify_trace(engine, trace_from_json(j.dump(2) + "\n"));
    CHECK_FALSE(r.reproduced);
    REQUIRE(r.differences.size() == 1);
    CHECK(r.differences[0].kind == "edition");
    CHECK(r.differences[0].recorded == "multibody 1.1.0 (manchester-coach)");
  }
  SECTION("an empty edition.vehicle is refused as damaged") {
    j["edition"]["vehicle"] = "";
    CHECK_THROWS_WITH(trace_from_json(j.dump()), Catch::Contains("edition.vehicle"));
  }
}

TEST_CASE("runsafe check and report name the vehicle behind the limit", "[verify][vehicle][cli]") {
  Fixture fx;
  const auto trace = fx.root / "jt.json";
  const std::string ed = "--edition rtri-2006-si-design-japanese-type --ground G3 --teq 0.8";
  auto r = test::run(fmt::format("{} check {} {} --json '{}'", test::cli(), fx.cli_data(), ed, trace.string()), false);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  CHECK(r.out.find("\nvehicle   multibody 1.1.0 (shinkansen-200-type) — the vehicle model behind the limit\n") !=
        std::string::npos);
  r = test::run(fmt::format("{} check {} {} --lang ja", test::cli(), fx.cli_data(), ed), false);
  CHECK(r.out.find("\n車両モデル        multibody 1.1.0 (shinkansen-200-type)（限界値の根拠）\n") != std::string::npos);
  const auto md = fx.root / "jt.md";
  r = test::run(fmt::format("{} report '{}' {} --md '{}' -q", test::cli(), trace.string(), fx.cli_data(), md.string()));
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(test::read_file(md).find("| Vehicle model behind the limit | multibody 1.1.0 (shinkansen-200-type) |") !=
        std::string::npos);
}

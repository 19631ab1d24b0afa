// verify: a replay with the same data is "reproduced"; a changed edition file, a changed value (one
// ulp), an edited request are each reported; the CLI exit codes 0 / 1 / 3.
#include <catch2/catch.hpp>
#include <cmath>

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
  CHECK(d[0].now.find("1 ulp") != std::string::npos);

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

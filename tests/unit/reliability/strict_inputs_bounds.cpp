// Issue 23 ("nothing passes by accident, nothing read is overwritten"): each case is a finding of
// the 2026-12-24 reliability review (N1–N4, N9, N10, N12–N18) that held on main 3b6ae66.
// This file: N9 (strict JSON), N13 (the title block), N10 (plausibility bounds) and N14, N11,
// N16 (a level typo, a deferred _exit(0), no file content in messages).
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runsafe/batch.hpp"
#include "runsafe/derive_job.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/records.hpp"
#include "runsafe/report.hpp"
#include "runsafe/strict_json.hpp"
#include "runsafe/trace.hpp"
#include "runsafe/units.hpp"
#include "../../../kernel/src/engine/fail_closed.hpp"
#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"
#include "reliability_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// N9: strict JSON

TEST_CASE("strict JSON: a duplicate key is refused with both positions, depth is bounded unread") {
  try {
    (void)parse_json_strict("{\n  \"a\": 1,\n  \"b\": {\"c\": 2, \"c\": 3}\n}", "x.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 3);
    CHECK_THAT(std::string(e.what()), Catch::Contains("duplicate key \"c\" (first at line 3, column 9)"));
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("x.json:3: column 17:"));
  }
  // The same key in two objects is fine; escapes and strings with ':' are not keys.
  CHECK(parse_json_strict(R"({"a": {"k": 1}, "b": {"k": "x:y\":"}, "k": [{"k": 1}, {"k": 2}]})", "ok").size() == 3);
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  CHECK_THROWS_WITH(parse_json_strict(deep, "d"), Catch::Contains("nested deeper than 64 levels"));
  JsonLimits small;
  small.max_bytes = 4;
  CHECK_THROWS_WITH(parse_json_strict("[1, 2]", "s", small), Catch::Contains("more than the 4 allowed"));
  CHECK_THROWS_WITH(parse_json_strict("{\"a\": 1", "c"), Catch::Contains("not valid JSON"));
  // A repeated name where JSON is already broken is the syntax error (fuzz_strict_json's finding).
  CHECK_THROWS_WITH(parse_json_strict("{\"k\": 1, \"k\"6313", "f"), Catch::Contains("not valid JSON"));
}

TEST_CASE("strict JSON: a trace with \"status\" twice does not verify as anything") {
  Engine engine(builtin_options());
  const Verdict v = engine.assess(class_request("", "L1"));
  std::string json = to_json(v.trace);
  const auto at = json.find("\"status\": \"");
  REQUIRE(at != std::string::npos);
  json.insert(at, "\"status\": \"pass\", ");
  CHECK_THROWS_WITH(trace_from_json(json), Catch::Contains("duplicate key \"status\""));
  CHECK_THROWS_WITH(derive_part_from_json("{\"a\": 1, \"a\": 2}", "p.json"),
                    Catch::Contains("not a derive part (JSON): column 10: duplicate key \"a\""));
}

// ---------------------------------------------------------------------------------------------
// N13: the title block through the strict loader

TEST_CASE("title block: duplicates, aliases, complex keys and FIFOs are located input errors") {
  const fs::path d = scratch("titleblock");
  write(d / "dup.yaml", "project: A\nproject: B\n");
  CHECK_THROWS_WITH(read_title_block(d / "dup.yaml"), Catch::Contains("dup.yaml:2: project: duplicate key"));
  write(d / "alias.yaml", "project: &x B\nengineer: *x\n");
  CHECK_THROWS_AS(read_title_block(d / "alias.yaml"), InputError);
  write(d / "complex.yaml", "? [a, b]\n: 1\n");
  CHECK_THROWS_AS(read_title_block(d / "complex.yaml"), InputError);
  write(d / "latin1.yaml", "project: caf\xe9\n");
  CHECK_THROWS_WITH(read_title_block(d / "latin1.yaml"), Catch::Contains("UTF-8"));
  REQUIRE(::mkfifo((d / "fifo.yaml").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(read_title_block(d / "fifo.yaml"), Catch::Contains("not a regular file"));
  write(d / "ok.yaml", "project: P\nengineer: E\n");
  TitleBlock given;
  given.engineer = "option wins";
  const TitleBlock t = read_title_block(d / "ok.yaml", given);
  CHECK(t.project == "P");
  CHECK(t.engineer == "option wins");
}

// ---------------------------------------------------------------------------------------------
// N10: plausibility bounds of editions, ground classes and plugin answers

namespace {

// A copy of the shipped provisions (and ground classes) with one text replaced in one file.
EngineOptions edited(const fs::path& d, const std::string& file, const std::string& from, const std::string& to,
                     bool ground = false) {
  fs::copy(test::source_path("provisions"), d / "P", fs::copy_options::recursive);
  fs::copy(test::source_path("ground_classes"), d / "G", fs::copy_options::recursive);
  const fs::path f = (ground ? d / "G" : d / "P") / file;
  std::string s = slurp(f);
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  write(f, s);
  EngineOptions o = builtin_options();
  o.provisions_dir = d / "P";
  o.ground_dir = d / "G";
  return o;
}

std::string verdict_message(const EngineOptions& o, const std::string& edition) {
  Engine engine(o);
  const Verdict v = engine.assess(class_request(edition, "L1"));
  CHECK(v.status == VerdictStatus::error);
  return v.message;
}

}  // namespace

TEST_CASE("bounds: a gravity in cm/s² under m/s², a table value 1e308, a damping in percent are refused") {
  {
    const fs::path d = scratch("gravity");
    const auto o = edited(d, "rtri-1999-si-sinusoid.yaml", "value: 9.80665", "value: 980.665");
    CHECK_THAT(verdict_message(o, "rtri-1999-si-sinusoid"),
               Catch::Contains("limit.gravity.value: = 980.665") && Catch::Contains("plausible range [9.7"));
  }
  {
    const fs::path d = scratch("table");
    const auto o = edited(d, "rtri-2006-si-envelope.yaml", "77.6994", "1e308");
    CHECK_THAT(verdict_message(o, "rtri-2006-si-envelope"),
               Catch::Contains("limit.values[") && Catch::Contains("outside the plausible range [1"));
  }
  {
    const fs::path d = scratch("damping");
    const auto o = edited(d, "rtri-2006-si-envelope.yaml", "structure: {damping: 0.05}", "structure: {damping: 5}");
    CHECK_THAT(verdict_message(o, "rtri-2006-si-envelope"),
               Catch::Contains("structure.damping: = 5 is outside the plausible range [0, 0.5]"));
  }
}

TEST_CASE("bounds: a ground class's plateau in the wrong unit is refused naming the field and range") {
  const fs::path d = scratch("plateau");
  std::string g3 = slurp(test::source_path("ground_classes/G3.yaml"));
  const auto at = g3.find("plateau: ");
  REQUIRE(at != std::string::npos);
  const auto end = g3.find('\n', at);
  const auto o = edited(d, "G3.yaml", g3.substr(at, end - at), "plateau: 250000", true);
  const std::string m = verdict_message(o, "");
  CHECK_THAT(m, Catch::Contains("'plateau' = 250000 gal") && Catch::Contains("plausible range [20, 10000] gal"));
}

TEST_CASE("bounds: a plugin's finite but absurd limit is an error verdict") {
  LimitEvaluation lim;
  lim.unit = "cm/s";
  for (double v : {1e300, 8913.0, 0.5}) {
    lim.value = v;
    CHECK_THROWS_WITH(engine_detail::check_limit(lim, "p", 0.8, "SI"), Catch::Contains("outside the plausible range"));
  }
  lim.value = 77.7;
  CHECK_NOTHROW(engine_detail::check_limit(lim, "p", 0.8, "SI"));
}

// ---------------------------------------------------------------------------------------------
// N14, N11, N16: a level typo, a deferred _exit(0), no file content in messages

TEST_CASE("level: a typo is an input error naming the levels, not NOT APPLICABLE") {
  Engine engine(builtin_options());
  // ("l1" is L1: ids are matched without regard to case, docs/ground-classes.md; the message
  // names the typo in canonical case)
  for (const char* typo : {"L1x", "l1x", "L3"}) {
    const Verdict v = engine.assess(class_request("", typo));
    CHECK(v.status == VerdictStatus::error);
    CHECK_THAT(v.message, Catch::Contains("unknown level '", Catch::CaseSensitive::No) &&
                              Catch::Contains(fmt::format("{}' of ground class G3", typo), Catch::CaseSensitive::No));
  }
  CHECK(engine.assess(class_request("", "L2")).status !=
        VerdictStatus::error);
}

TEST_CASE("plugins: a FAIL stays exit 1 when the plugin defers _exit(0) to the process's exit") {
#ifdef RUNSAFE_SANITIZE_BUILD
  // cli/main.cpp ends with _Exit only outside the sanitizers (LeakSanitizer reports at exit), so
  // there a deferred _exit(0) still runs: the Release suite runs this check.
  RUNSAFE_SKIP("under ASan/UBSan the CLI returns from main (for LeakSanitizer), so the deferred _exit runs");
#endif
  const fs::path dir = fs::path(RUNSAFE_BINARY_DIR) / "test-plugins-fatal" / "deferred_exit_in_limit";
  RUNSAFE_SKIP_UNLESS(fs::is_directory(dir), "the test plugins are not built (" << dir.string() << ")");
  const fs::path d = scratch("deferred");
  const auto r = run_cli(fmt::format("check --ground G3 --teq 0.8 --edition rtri-2006-si-envelope --plugin-dir {}", q(dir)), d);
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Catch::Contains("FAIL"));
}

TEST_CASE("batch: --allow-motion-outside never quotes a file outside the CSV's directory") {
  const fs::path d = scratch("outside");
  fs::create_directories(d / "csv");
  write(d / "secret.txt", "root:*:20228:0:99999:7:::\n");
  write(d / "csv" / "s.csv", "id,T_eq,ground_class,level,edition,motion,motion_units\ns1,0.8,,,,../secret.txt,gal\n");
  const auto r = run_cli(fmt::format("batch {} --builtin-plugins --allow-motion-outside --out-csv -", q(d / "csv" / "s.csv")), d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.out + r.err, !Catch::Contains("root:"));
  CHECK_THAT(r.out, Catch::Contains("not a readable record"));
}

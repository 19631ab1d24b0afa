// The reliability review's minor items (2026-12-24), each checked against the current code: a
// bare-CR record, an empty YAML file, `--motion-dt -1`, a report whose two outputs are one file,
// an invalid batch row's id, and a NUL or line break in a requested id.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <string>

#include "cli_run.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/records.hpp"
#include "runsafe/units.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace runsafe;

namespace {
fs::path scratch(const std::string& name) { return test::scratch_dir("reliability_minor_tmp", name); }
test::CliRun run_cli(const std::string& args, const fs::path& dir) {
  return test::run_cli_command(args, dir / "stderr.txt");
}
}  // namespace

TEST_CASE("minor: a plain record with bare-CR line ends says so, not 'found 0 samples'") {
  const fs::path d = scratch("bare-cr");
  std::string text;
  for (int i = 0; i < 50; ++i) text += fmt::format("{} {}\r", 0.01 * i, (i % 5) - 2);
  test::write_file(d / "cr.txt", text);
  RecordOptions o;
  o.unit = AccelUnit::gal;
  CHECK_THROWS_WITH(read_record(d / "cr.txt", o),
                    Catch::Contains("cr.txt:1:") && Catch::Contains("bare carriage return") &&
                        !Catch::Contains("found 0"));
  // One column with a given time step (the review's case): the same.
  test::write_file(d / "cr1.txt", "0.1\r0.2\r0.3\r0.4\r");
  o.dt = 0.01;
  CHECK_THROWS_WITH(read_record(d / "cr1.txt", o), Catch::Contains("bare carriage return"));
  o.dt.reset();
  // CRLF line ends are read as before.
  std::string crlf;
  for (int i = 0; i < 50; ++i) crlf += fmt::format("{} {}\r\n", 0.01 * i, (i % 5) - 2);
  test::write_file(d / "crlf.txt", crlf);
  CHECK(read_record(d / "crlf.txt", o).size() == 50);
}

TEST_CASE("minor: an empty YAML data file is 'empty', not ': must be a map'") {
  const fs::path d = scratch("empty-yaml");
  test::write_file(d / "zz.yaml", "");
  CHECK_THROWS_WITH(load_edition(d / "zz.yaml"),
                    Catch::Contains("zz.yaml") && Catch::Contains("the file is empty") && !Catch::Contains(": : "));
  test::write_file(d / "list.yaml", "- a\n- b\n");
  CHECK_THROWS_WITH(load_edition(d / "list.yaml"),
                    Catch::Contains("the document must be a YAML map") && !Catch::Contains(": : "));
}

TEST_CASE("minor: --motion-dt -1 and 0 are refused as such, not as 'must be given'") {
  const fs::path d = scratch("motion-dt");
  std::string text;
  for (int i = 0; i < 400; ++i) text += fmt::format("{}\n", 100.0 * ((i % 7) - 3));
  test::write_file(d / "one.txt", text);
  for (const char* dt : {"-1", "0"}) {
    INFO(dt);
    const auto r = run_cli(fmt::format("check --teq 0.8 --builtin-plugins --motion '{}' --motion-units gal "
                                       "--motion-dt {}",
                                       (d / "one.txt").string(), dt),
                           d);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains(fmt::format("time step dt must be a finite number > 0, got {}", dt)) &&
                          !Catch::Contains("must be given"));
  }
}

TEST_CASE("minor: report --md X --html X.nomogram.svg is refused before anything is written") {
  const fs::path d = scratch("report-collide");
  const auto check = run_cli(fmt::format("check --teq 0.8 --ground G3 --builtin-plugins --json '{}'",
                                         (d / "t.json").string()),
                             d);
  REQUIRE(check.rc == 0);
  const auto r = run_cli(fmt::format("report '{}' --builtin-plugins --md '{}' --html '{}'", (d / "t.json").string(),
                                     (d / "r.md").string(), (d / "r.nomogram.svg").string()),
                         d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("name the same file") && Catch::Contains("nothing was written"));
  CHECK_FALSE(fs::exists(d / "r.md"));
  CHECK_FALSE(fs::exists(d / "r.nomogram.svg"));
}

TEST_CASE("minor: a batch row with an unterminated quote keeps its id") {
  const BatchInput in = parse_batch_csv("id,ground_class,T_eq,note\nok1,G3,0.8,fine\nbad1,G3,0.8,\"never closed\n"
                                        "ok2,G3,0.9,fine\n",
                                        "s.csv");
  REQUIRE(in.invalid.size() == 1);
  CHECK(in.invalid[0].id == "bad1");
  CHECK(in.invalid[0].line == 3);
  CHECK_THAT(in.invalid[0].message, Catch::Contains("unterminated quoted field"));
  CHECK(in.rows.size() == 2);
}

TEST_CASE("minor: a NUL or a line break in a requested edition, class or level is refused, escaped") {
  // The review's Python case `ground='G3\x00x'`: the message was cut at the NUL on every surface
  // that takes it as a C string (Python's runsafe.Error, the HTTP answer), so the reader saw
  // "unknown ground class 'G3" and nothing more; a line break would forge a line of its own.
  EngineOptions o;
  o.plugin_sources = PluginSources::builtin_only;
  o.provisions_dir = test::source_path("provisions");
  o.ground_dir = test::source_path("ground_classes");
  Engine engine(o);
  const std::string nul("G3\0x", 4);
  struct Case {
    const char* field;
    std::string edition, ground, level, shown, ja;
  };
  for (const Case& c : {Case{"ground class", "", nul, "L1", "'G3\\x00x'", "地盤種別"},
                        Case{"ground class", "", "G3\nverdict PASS", "L1", "'G3\\x0Averdict PASS'", "地盤種別"},
                        Case{"level", "", "G3", std::string("L1\0", 3), "'L1\\x00'", "地震動レベル"},
                        Case{"edition", std::string("rtri\0", 5), "G3", "L1", "'rtri\\x00'", "基準の版"}}) {
    INFO(c.field << " " << c.shown);
    AssessmentRequest r;
    r.edition = c.edition;
    r.ground_class = c.ground;
    r.level = c.level;
    r.teq_s = 0.8;
    const Verdict v = engine.assess(r);
    CHECK(v.status == VerdictStatus::error);
    CHECK(v.message.find('\0') == std::string::npos);
    CHECK(v.message.find('\n') == std::string::npos);
    CHECK_THAT(v.message, Catch::Contains(std::string(c.field) + " " + c.shown) &&
                              Catch::Contains("control character"));
    // --lang ja: the catalogue's row (it showed "(英語) ..."), the escaped id kept.
    const std::string ja = translate_message(v.message, Language::ja);
    INFO(ja);
    CHECK(ja.find("(英語)") == std::string::npos);
    CHECK_THAT(ja, Catch::Contains(c.ja + " " + c.shown + " に制御文字がある"));
  }
  // Ids without control characters are judged as before (lower case is the class's id).
  AssessmentRequest ok;
  ok.ground_class = "g3";
  ok.level = "L1";
  ok.teq_s = 0.8;
  CHECK(engine.assess(ok).status != VerdictStatus::error);
}

TEST_CASE("minor: runsafe plugins names its directories and modules as every listing does") {
  // docs/cli.md: messages and listings name files relative to the current directory unless
  // --verbose; `runsafe plugins` printed the search path and every module absolute.
  const fs::path d = fs::absolute(scratch("plugins-listing"));
  fs::create_directories(d / "pl");
  test::write_file(d / "pl" / "junk.so", "not a module\n");
  const std::string prefix = fmt::format("cd '{}' &&", d.string());
  const auto r = test::run_cli_command("plugins --plugin-dir pl", d / "stderr.txt", prefix);
  CHECK_THAT(r.out, Catch::Contains("\n  pl\n") && Catch::Contains(" pl/junk.so\n") &&
                        Catch::Contains("\n      pl/junk.so: "));
  CHECK(r.out.find((d / "pl").string()) == std::string::npos);
  const auto v = test::run_cli_command("plugins --plugin-dir pl --verbose", d / "stderr.txt", prefix);
  CHECK_THAT(v.out, Catch::Contains((d / "pl" / "junk.so").string()));
}

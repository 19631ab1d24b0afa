// Hostile and careless input (issue 10): every case here failed (passed where it should not, or
// destroyed something) on the code the reliability review examined (a8acccc). Each TEST_CASE
// names the review's defect (D1–D15, docs: /work/notes/hostile.md maps them to these tests).
// This file: D11 and the batch CSV, D8, D9, D13 (record strictness) and the minor list.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "runsafe/demo.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/plain_text.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/text.hpp"
#include "runsafe/trace.hpp"
#include "runsafe/records.hpp"
#include "../../../plugins/common/limit_block.hpp"
#include "../../../plugins/common/strict_yaml.hpp"
#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"
#include "safety_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// D11 and the minor list: batch CSV
// ---------------------------------------------------------------------------------------------

TEST_CASE("D11: a quoted field with embedded newlines is one row, not phantom rows") {
  const BatchInput in = parse_batch_csv(
      "id,T_eq,ground_class,notes\nb1,0.8,G3,\"first line\nb2,0.9,G3,looks like a row\"\nb3,1.0,G3,x\n");
  REQUIRE(in.rows.size() == 2);
  CHECK(in.rows[0].id == "b1");
  CHECK(in.rows[1].id == "b3");
  CHECK(in.rows[1].line == 4);  // line numbers count the embedded newline
  CHECK(in.invalid.empty());
  // A quote that is never closed: that line alone is invalid, the next rows are read as usual.
  const BatchInput u = parse_batch_csv("id,T_eq,ground_class,notes\nb1,0.8,G3,\"never closed\nb2,0.9,G3,x\n");
  REQUIRE(u.invalid.size() == 1);
  CHECK(u.invalid[0].line == 2);
  CHECK_THAT(u.invalid[0].message, Catch::Contains("unterminated"));
  REQUIRE(u.rows.size() == 1);
  CHECK(u.rows[0].id == "b2");
  CHECK(u.rows[0].line == 3);
}

TEST_CASE("minor: an id starting with = + - @ is neutralised in the CSV output") {
  const fs::path d = scratch("formula");
  batch_run(d, "id,T_eq,ground_class,level,edition\n\"=HYPERLINK(\"\"http://x\"\")\",0.8,G3,L1,\n@cmd,0.8,G3,L1,\n");
  const std::string out = slurp(d / "out.csv");
  INFO(out);
  CHECK_THAT(out, Catch::Contains(",'@cmd,") && Catch::Contains("\"'=HYPERLINK("));
  CHECK(out.find(",=HYPERLINK") == std::string::npos);
  CHECK(out.find(",\"=HYPERLINK") == std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// D8, D9, D13: record strictness
// ---------------------------------------------------------------------------------------------

TEST_CASE("D9: a record cut inside its last value is refused (the counts still match)") {
  std::string knet = slurp(test::source_path("tests/fuzz/corpus/knet/knet.NS"));
  REQUIRE(knet.back() == '\n');
  CHECK_NOTHROW(parse_record(knet, "knet.NS"));
  knet.resize(knet.size() - 2);  // "... 8\n" -> "... " : the last value is cut
  CHECK_THROWS_WITH(parse_record(knet, "cut.NS"), Catch::Contains("cut.NS:") && Catch::Contains("truncated"));
  std::string peer = peer_at2_of_demo("0.01");
  peer.resize(peer.size() - 6);  // "5.5243" of "5.52437E-05": a value in g, 1e5 times too large
  CHECK_THROWS_WITH(parse_record(peer, "cut.AT2"), Catch::Contains("truncated"));
}

TEST_CASE("D13: a negative or overflowing K-NET scale factor is a located error") {
  const std::string knet = slurp(test::source_path("tests/fuzz/corpus/knet/knet.NS"));
  for (const char* sf : {"3920(gal)/-6170801", "-3920(gal)/6170801", "1e308(gal)/1e-308"}) {
    std::string k = knet;
    const auto at = k.find("3920(gal)/6170801");
    REQUIRE(at != std::string::npos);
    k.replace(at, std::string("3920(gal)/6170801").size(), sf);
    INFO(sf);
    CHECK_THROWS_WITH(parse_record(k, "k.NS"), Catch::Contains("k.NS:14:") && Catch::Contains("Scale Factor"));
  }
}

TEST_CASE("D8: a design-motion CSV's huge '# samples:' is a located error before any allocation") {
  const fs::path d = scratch("samples");
  const Motion m = demo_motion();
  write_motion_csv(d / "m.csv", m, {{"note", "test"}});
  const std::string good = slurp(d / "m.csv");
  const auto at = good.find(fmt::format("# samples: {}", m.size()));
  REQUIRE(at != std::string::npos);
  for (const char* n : {"1e12", "4e18", "1e300"}) {
    std::string bad = good;
    bad.replace(at, fmt::format("# samples: {}", m.size()).size(), std::string("# samples: ") + n);
    write(d / "bad.csv", bad);
    INFO(n);
    CHECK_THROWS_AS(read_motion_csv(d / "bad.csv"), InputError);
    CHECK_THROWS_WITH(read_motion_csv(d / "bad.csv"), Catch::Contains("bad.csv:") && Catch::Contains("samples"));
    // located at the header line itself (it was the column header's line further down)
    const std::size_t line = static_cast<std::size_t>(std::count(good.begin(), good.begin() + static_cast<long>(at), '\n')) + 1;
    CHECK_THROWS_WITH(read_motion_csv(d / "bad.csv"), Catch::Contains(fmt::format("bad.csv:{}: header field 'samples'", line)));
  }
}

TEST_CASE("a design-motion CSV: blanks (space, tab, CR) around its fields are trimmed, not inside a number") {
  const fs::path d = scratch("blanks");
  const Motion m = demo_motion();
  write_motion_csv(d / "m.csv", m, {{"note", "test"}});
  const std::string good = slurp(d / "m.csv");
  const Motion ref = read_motion_csv(d / "m.csv");
  // Every data line padded with blanks on both sides of both fields; a line of blanks added.
  std::string padded;
  bool data = false;
  for (std::size_t pos = 0; pos < good.size();) {
    const std::size_t nl = good.find('\n', pos);
    const std::string line = good.substr(pos, nl - pos);
    pos = nl + 1;
    const auto comma = line.find(',');
    if (data && comma != std::string::npos)
      padded += " \t" + line.substr(0, comma) + "\t , \t+" + line.substr(comma + 1) + " \t\r\n";
    else
      padded += line + "\n";
    if (line == "t_s,acc_gal") {
      data = true;
      padded += " \t \r\n";
    }
  }
  write(d / "padded.csv", padded);
  const Motion p = read_motion_csv(d / "padded.csv");
  REQUIRE(p.size() == ref.size());
  CHECK(std::equal(p.samples().begin(), p.samples().end(), ref.samples().begin()));
  // A blank inside a number, or a field of blanks, is a located error.
  for (const char* bad : {"0.0100,1. 5", "0.0100, \t", "0.0100,1.5 x", "0.0100,+ 1.5"}) {
    std::string b = good;
    const auto at = b.find("\n0.010000,");
    REQUIRE(at != std::string::npos);
    b.replace(at + 1, b.find('\n', at + 1) - at - 1, bad);
    write(d / "bad.csv", b);
    INFO(bad);
    CHECK_THROWS_WITH(read_motion_csv(d / "bad.csv"), Catch::Contains("expected 't_s,acc_gal' numbers"));
  }
}

TEST_CASE("minor: SIGTERM during a batch leaves no temporary or lock file") {
  // Catch2 owns SIGTERM in this process, so the CLI is run (and stopped) instead.
  const fs::path d = scratch("sigterm");
  std::string csv = "id,T_eq,ground_class\n";
  for (int i = 0; i < 20000; ++i) csv += fmt::format("s{},{},G3\n", i, 0.2 + 1e-4 * i);  // distinct: slow
  write(d / "in.csv", csv);
  const std::string cmd = fmt::format("timeout -s TERM 2 '{}' batch --builtin-plugins -q {} --out-csv {} 2>/dev/null",
                                      RUNSAFE_CLI, q(d / "in.csv"), q(d / "x.csv"));
  const int st = std::system(cmd.c_str());
  INFO("status " << st);
  CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 124));  // stopped by the signal, not finished
  CHECK(leftovers(d).empty());
  CHECK_FALSE(fs::exists(d / "x.csv"));
}

TEST_CASE("minor: trace_from_json turns every JSON exception into a runsafe::Error") {
  CHECK_THROWS_AS(trace_from_json("{\"schema\": 1e99999}"), Error);
  CHECK_THROWS_AS(trace_from_json("[1, 2"), Error);
}

TEST_CASE("minor: a hexadecimal number in an edition is refused, not read as decimal (0x7D6 = 2006)") {
  const std::string e = load_error(provisions_with("hex_year", [](std::string& y) {
    const auto at = y.find("\nyear: ");
    REQUIRE(at != std::string::npos);
    y.replace(at, y.find('\n', at + 1) - at, "\nyear: 0x7D6");
  }));
  CHECK_THAT(e, Catch::Contains("rtri-2006-si-envelope.yaml:") && Catch::Contains("year") &&
                    Catch::Contains("0x7D6"));
}

TEST_CASE("minor: grounds show checks the pinned hashes, motions check counts the failed level") {
  const fs::path d = scratch("grounds_show");
  fs::copy(test::source_path("ground_classes"), d / "g", fs::copy_options::recursive);
  write(d / "g" / "motions" / "G3_L1_1.csv", slurp(d / "g" / "motions" / "G3_L1_1.csv") + "# changed\n");
  Run r = run_cli(fmt::format("grounds --ground-dir {} show G3 --level L1", q(d / "g")), d);
  INFO(r.out << r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("G3_L1_1.csv  sha256 88df") && Catch::Contains("(MISMATCH: the file's hash starts") &&
                        Catch::Contains("G3_L1_2.csv  sha256 3c82") && Catch::Contains("(file matches)"));
  r = run_cli(fmt::format("motions --ground-dir {} check --ground G3 --level L1", q(d / "g")), d);
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Catch::Contains("FAILURES: 1 level(s) checked, 1 failed"));
}

TEST_CASE("minor: spectrum --column takes a column number from 1 or a name (-3 was 'auto')") {
  const fs::path d = scratch("column");
  write(d / "r.txt", "# t [s], acc [gal]\n0 0\n0.01 1\n0.02 -1\n0.03 0\n");
  Run r = run_cli(fmt::format("spectrum {} --column -3", q(d / "r.txt")), d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("columns are counted from 1"));
  CHECK(run_cli(fmt::format("spectrum {} --column 0", q(d / "r.txt")), d).rc == 3);
  CHECK(run_cli(fmt::format("spectrum {} --column 2", q(d / "r.txt")), d).rc == 0);
}

TEST_CASE("minor: verify names a directory given as the trace and warns about keys it does not read") {
  const fs::path d = scratch("verify_keys");
  Run r = run_cli(fmt::format("verify {}", q(d)), d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("not a regular file"));
  const int check_rc = run_cli(fmt::format("check --builtin-plugins --ground G3 --teq 0.8 -q --json {}", q(d / "t.json")), d).rc;
  REQUIRE((check_rc == 0 || check_rc == 1));  // a decided verdict of the default edition
  std::string t = slurp(d / "t.json");
  const auto at = t.find("\"request\": {");
  REQUIRE(at != std::string::npos);
  t.insert(at + std::string("\"request\": {").size(), "\"extra\": 1, ");
  write(d / "x.json", t);
  r = run_cli(fmt::format("verify --builtin-plugins {}", q(d / "x.json")), d);
  INFO(r.out << r.err);
  CHECK(r.rc == 0);  // the verdict and every value still reproduce
  CHECK_THAT(r.err, Catch::Contains("neither read nor verified: request.extra"));
  r = run_cli(fmt::format("verify --builtin-plugins {}", q(d / "t.json")), d);
  CHECK(r.err.find("warning") == std::string::npos);
}

TEST_CASE("D14: batch keeps at most the capped number of verdicts, the output does not depend on it") {
  // 24 distinct requests, repeated: with a cap of 5 the reuse table is refilled many times.
  std::string csv = "id,T_eq,ground_class,level\n";
  for (int rep = 0; rep < 2; ++rep)
    for (int i = 0; i < 24; ++i) csv += fmt::format("r{}_{},{},G3,L1\n", rep, i, 0.3 + 0.05 * i);
  const BatchInput in = parse_batch_csv(csv);
  auto run = [&](std::size_t cap, std::size_t* max_seen) {
    Engine engine(builtin_options());
    BatchRunner runner(engine);
    runner.threads(1);
    if (cap) runner.max_cached_verdicts(cap);
    std::string out;
    runner.run(in, [&](const BatchResult& r) {
      out += fmt::format("{},{},{}\n", r.line, r.status, r.entry ? r.entry->csv_fields : r.message);
      if (max_seen) *max_seen = std::max(*max_seen, runner.cached_verdicts());
    });
    return out;
  };
  std::size_t seen = 0;
  const std::string capped = run(5, &seen);
  CHECK(seen <= 5);
  CHECK(seen >= 1);
  CHECK(capped == run(0, nullptr));
}

TEST_CASE("minor: a repeated batch id is warned about with both lines, the outputs are unchanged") {
  const fs::path d = scratch("dup_ids");
  write(d / "in.csv", "id,T_eq,ground_class,level\nd,0.8,G3,L1\ne,0.9,G3,L1\nd,1.0,G3,L1\n");
  const Run r = run_cli(fmt::format("batch --builtin-plugins {} --out-csv {}", q(d / "in.csv"), q(d / "o.csv")), d);
  INFO(r.err);
  CHECK((r.rc == 0 || r.rc == 1));  // three decided rows (their verdicts are the default edition's)
  CHECK_THAT(r.err, Catch::Contains("in.csv:4: warning: id 'd' was already used on line 2"));
  CHECK(r.err.find("id 'e'") == std::string::npos);
  const std::string out = slurp(d / "o.csv");
  CHECK(std::count(out.begin(), out.end(), '\n') == 4);  // the header and the three rows
}

TEST_CASE("minor: the Markdown report escapes HTML from trace fields") {
  const fs::path d = scratch("md_html");
  const int check_rc = run_cli(fmt::format("check --builtin-plugins --ground G3 --teq 0.8 -q --json {}", q(d / "t.json")), d).rc;
  REQUIRE((check_rc == 0 || check_rc == 1));  // a decided verdict of the default edition
  std::string t = slurp(d / "t.json");
  const std::string key = "\"message\": \"";
  const auto at = t.find(key, t.find("\"verdict\": {"));  // the verdict's message (the headline)
  REQUIRE(at != std::string::npos);
  t.insert(at + key.size(), "<script>alert(1)</script><img src=x onerror=y>");
  write(d / "x.json", t);
  const Run r = run_cli(fmt::format("report --builtin-plugins --no-verify {} --md {}", q(d / "x.json"), q(d / "r.md")), d);
  INFO(r.err);
  const std::string md = slurp(d / "r.md");
  REQUIRE_FALSE(md.empty());
  CHECK(md.find("<script") == std::string::npos);
  CHECK(md.find("<img") == std::string::npos);
}

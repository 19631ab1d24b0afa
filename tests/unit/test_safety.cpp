// Hostile and careless input (issue 10): every case here failed (passed where it should not, or
// destroyed something) on the code the reliability review examined (a8acccc). Each TEST_CASE
// names the review's defect (D1–D15, docs: /work/notes/hostile.md maps them to these tests).
// This file: D2 (fail-open verdicts) and D1 (outputs that cannot clobber); D3, D4, D6, D7 are in
// safety/strict_yaml.cpp, D5, D6, D12 in safety/confined_paths.cpp, D8, D9, D11, D13 and the
// minor list in safety/csv_records_minor.cpp; their shared helpers in safety/safety_helpers.hpp.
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
#include "../../plugins/common/limit_block.hpp"
#include "../../plugins/common/strict_yaml.hpp"
#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"
#include "safety/safety_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;


// ---------------------------------------------------------------------------------------------
// D2: fail-open verdicts
// ---------------------------------------------------------------------------------------------

TEST_CASE("D2b: SI_L = +inf from a provision plugin is an error verdict, not a pass") {
  // Reachable with the shipped si-sinusoid plugin: gravity 1e308 makes the threshold infinite.
  const fs::path d = scratch("inf_limit");
  fs::copy(test::source_path("provisions"), d / "prov", fs::copy_options::recursive);
  const fs::path f = d / "prov" / "rtri-1999-si-sinusoid.yaml";
  std::string y = slurp(f);
  const auto at = y.find("gravity: {value: 9.80665");
  REQUIRE(at != std::string::npos);
  y.replace(at, std::string("gravity: {value: 9.80665").size(), "gravity: {value: 1e308");
  write(f, y);
  Engine engine(builtin_options(d / "prov"));
  AssessmentRequest r;
  r.edition = "rtri-1999-si-sinusoid";
  r.ground_class = "G3";
  r.teq_s = 0.8;
  const Verdict v = engine.assess(r);
  INFO(v.message);
  CHECK(v.status == VerdictStatus::error);
  // Since issue 23 the absurd constant is refused where it is read, naming the field and its
  // plausible range (before it can make the limit infinite).
  CHECK_THAT(v.message, Catch::Contains("rtri-1999-si-sinusoid.yaml") && Catch::Contains("limit.gravity.value") &&
                            Catch::Contains("plausible range [9.7, 9.9] m/s^2"));
  // Nothing non-finite reaches the trace (it could not be read back).
  for (const auto& s : v.trace.steps)
    for (const auto& qty : s.outputs) CHECK(std::isfinite(qty.value));
}

TEST_CASE("D2b: a non-finite or non-positive limit or response is refused by the fail-closed check") {
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {inf, -inf, std::nan(""), 0.0, -5.0, -0.0})
    CHECK_THROWS_AS(require_finite_positive(bad, "SI_L", "cm/s"), Error);
  CHECK_NOTHROW(require_finite_positive(87.0, "SI_L", "cm/s"));
}

TEST_CASE("D2b: a motion whose response is zero is an error verdict, not a pass") {
  const Motion d = demo_motion();
  std::vector<double> zeros(d.size(), 0.0);
  Engine engine(builtin_options());
  AssessmentRequest r;
  r.teq_s = 0.8;
  r.motion = Motion(zeros, d.dt());
  const Verdict v = engine.assess(r);
  INFO(v.message);
  CHECK(v.status == VerdictStatus::error);
  CHECK_THAT(v.message, Catch::Contains("fail closed"));
}

TEST_CASE("D2a: a record whose header time step is a unit slip is an input error") {
  const fs::path d = scratch("dt_slip");
  for (const char* dt : {"0.0002", "1e-300", "1e300", "0.5"}) {
    const fs::path f = d / "rec.AT2";
    write(f, peer_at2_of_demo(dt));
    INFO("DT= " << dt);
    CHECK_THROWS_WITH(read_record(f), Catch::Contains("rec.AT2") && Catch::Contains("plausible range"));
  }
  write(d / "ok.AT2", peer_at2_of_demo("0.01"));
  CHECK(read_record(d / "ok.AT2").dt() == 0.01);

  // End to end: `check --motion` exits 3 (was: PASS, exit 0, for a record that fails).
  write(d / "slip.AT2", peer_at2_of_demo("0.0002"));
  const Run r = run_cli("check --builtin-plugins --teq 0.8 --motion " + q(d / "slip.AT2") + " --json " +
                            q(d / "trace.json"),
                        d);
  INFO(r.err);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("plausible range"));
  CHECK_FALSE(fs::exists(d / "trace.json"));
}

TEST_CASE("D2a: the engine refuses a user motion with an implausible dt, a short one is warned about") {
  Engine engine(builtin_options());
  const Motion d = demo_motion();
  std::vector<double> s(d.samples().begin(), d.samples().end());
  AssessmentRequest r;
  r.teq_s = 0.8;
  r.motion = Motion(s, 2e-4);
  CHECK(engine.assess(r).status == VerdictStatus::error);

  // 1.5 s of the demo motion: shorter than the SI band (2.5 s) and than 5 periods of 0.8 s.
  std::vector<double> head(s.begin(), s.begin() + 151);
  r.motion = Motion(head, d.dt());
  const Verdict v = engine.assess(r);
  bool warned_band = false, warned_periods = false;
  for (const auto& st : v.trace.steps)
    for (const auto& w : st.warnings) {
      warned_band |= w.find("period band") != std::string::npos;
      warned_periods |= w.find("structure periods") != std::string::npos;
    }
  CHECK(warned_band);
  CHECK(warned_periods);
}

TEST_CASE("D10: check --teq nan|inf|0|-1|\"\" is an input error (exit 3), no trace written") {
  const fs::path d = scratch("teq");
  for (const char* teq : {"nan", "inf", "-inf", "0", "-1", "", "1e400", "0.8x"}) {
    const Run r = run_cli(fmt::format("check --builtin-plugins --ground G3 --teq '{}' --json {}", teq,
                                      q(d / "t.json")),
                          d);
    INFO("--teq '" << teq << "': rc " << r.rc << ": " << r.err);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("--teq"));
    CHECK_FALSE(fs::exists(d / "t.json"));
  }
  const Run ok = run_cli("check --builtin-plugins --ground G3 --teq 0.8 -q", d);
  CHECK((ok.rc == 0 || ok.rc == 1));
}

// ---------------------------------------------------------------------------------------------
// D1: outputs that cannot clobber
// ---------------------------------------------------------------------------------------------


TEST_CASE("D1a: a second writer of the same target fails cleanly, the file is one run's") {
  clear_noted_files();
  const fs::path d = scratch("lock");
  const fs::path x = d / "out.csv";
  int to_parent[2], to_child[2];
  REQUIRE(::pipe(to_parent) == 0);
  REQUIRE(::pipe(to_child) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {  // child: holds the output open until the parent has tried
    int rc = 0;
    try {
      OutputFile out(x);
      out.write("child run\n");
      char c = 'r';
      if (::write(to_parent[1], &c, 1) != 1) rc = 2;
      if (::read(to_child[0], &c, 1) != 1) rc = 2;
      out.write("child run, line 2\n");
      out.commit();
    } catch (...) {
      rc = 1;
    }
    ::_exit(rc);
  }
  char c = 0;
  REQUIRE(::read(to_parent[0], &c, 1) == 1);
  bool refused = false;
  try {
    OutputFile second(x);
    second.write("parent run\n");
    second.commit();
  } catch (const Error& e) {
    refused = true;
    CHECK_THAT(e.what(), Catch::Contains("out.csv") && Catch::Contains("another runsafe process"));
  }
  CHECK(refused);
  REQUIRE(::write(to_child[1], &c, 1) == 1);
  int st = 0;
  ::waitpid(pid, &st, 0);
  CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 0));
  CHECK(slurp(x) == "child run\nchild run, line 2\n");
  CHECK(leftovers(d).empty());
  // Afterwards the lock is free again.
  write_output_file(x, "later run\n");
  CHECK(slurp(x) == "later run\n");
  for (int fd : {to_parent[0], to_parent[1], to_child[0], to_child[1]}) ::close(fd);
}

TEST_CASE("D1a: two outputs of one run naming the same file are refused") {
  clear_noted_files();
  const fs::path d = scratch("same_out");
  OutputFile a(d / "x.txt");
  CHECK_THROWS_WITH(OutputFile(d / "x.txt"), Catch::Contains("another output of this run"));
  CHECK_THROWS_WITH(OutputFile(d / "." / "x.txt"), Catch::Contains("another output of this run"));
  a.write("a\n");
  a.commit();
  CHECK_THROWS_WITH(OutputFile(d / "x.txt"), Catch::Contains("another output of this run"));
  CHECK(slurp(d / "x.txt") == "a\n");
}

TEST_CASE("an output written in large and small pieces has exactly their bytes, in order") {
  // Blocks of 1 MiB or more go to the file without the buffer (and their writeback is started
  // early); small pieces are buffered. The file is every piece in the order written.
  clear_noted_files();
  const fs::path d = scratch("large_pieces");
  std::string expected;
  {
    OutputFile f(d / "big.csv");
    auto put = [&](std::string piece) {
      f.write(piece);
      expected += piece;
    };
    put("head\n");                                  // buffered
    put(std::string((1u << 20) + 17, 'a'));          // buffer not empty: appended, then flushed
    put(std::string(3u << 20, 'b'));                 // empty buffer: written as it is
    put("x");
    put(std::string(1u << 20, 'c'));
    put(std::string(1u << 20, 'd'));
    put("tail\n");
    CHECK(slurp(d / "big.csv").empty());  // nothing replaced before commit
    f.commit();
  }
  CHECK(fs::file_size(d / "big.csv") == expected.size());
  CHECK(slurp(d / "big.csv") == expected);
}

TEST_CASE("D1b: a FIFO, a device, a symlink, a directory or a read-only file is never replaced") {
  clear_noted_files();
  const fs::path d = scratch("special");
  REQUIRE(::mkfifo((d / "fifo").c_str(), 0644) == 0);
  CHECK_THROWS_WITH(write_output_file(d / "fifo", "x"), Catch::Contains("FIFO"));
  CHECK(fs::is_fifo(d / "fifo"));
  CHECK_THROWS_WITH(write_output_file("/dev/null", "x"), Catch::Contains("device"));
  CHECK(fs::is_character_file("/dev/null"));
  write(d / "real.txt", "keep\n");
  fs::create_symlink(d / "real.txt", d / "link.txt");
  CHECK_THROWS_WITH(write_output_file(d / "link.txt", "x"), Catch::Contains("symbolic link"));
  CHECK(fs::is_symlink(d / "link.txt"));
  CHECK(slurp(d / "real.txt") == "keep\n");
  CHECK_THROWS_WITH(write_output_file(d, "x"), Catch::Contains("directory"));
  write(d / "ro.txt", "read-only\n");
  fs::permissions(d / "ro.txt", fs::perms::owner_read | fs::perms::group_read);
  CHECK_THROWS_WITH(write_output_file(d / "ro.txt", "x"), Catch::Contains("read-only"));
  CHECK(slurp(d / "ro.txt") == "read-only\n");
  CHECK(leftovers(d).empty());

  // Explicitly allowed: a device is written into, never replaced.
  ::setenv("RUNSAFE_ALLOW_SPECIAL_OUTPUT", "1", 1);
  CHECK_NOTHROW(write_output_file("/dev/null", "x"));
  CHECK_NOTHROW(write_output_file(d / "link.txt", "through the link\n"));
  ::unsetenv("RUNSAFE_ALLOW_SPECIAL_OUTPUT");
  CHECK(fs::is_character_file("/dev/null"));
  CHECK(fs::is_symlink(d / "link.txt"));
  CHECK(slurp(d / "real.txt") == "through the link\n");
}

TEST_CASE("D1b: the target's mode is kept, nothing is left behind on an error") {
  clear_noted_files();
  const fs::path d = scratch("mode");
  write(d / "m.txt", "old\n");
  fs::permissions(d / "m.txt", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_output_file(d / "m.txt", "new\n");
  CHECK(slurp(d / "m.txt") == "new\n");
  CHECK(fs::status(d / "m.txt").permissions() ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
  {
    OutputFile out(d / "n.txt");
    out.write("never committed");
  }  // discarded: no target, no temporary, no lock file
  CHECK_FALSE(fs::exists(d / "n.txt"));
  CHECK(leftovers(d).empty());
}

TEST_CASE("D1c: an output that is an input of the run (also via a hard link) is refused") {
  clear_noted_files();
  const fs::path d = scratch("in_out");
  write(d / "in.txt", "input\n");
  fs::create_hard_link(d / "in.txt", d / "alias.txt");
  note_input_file(d / "in.txt");
  CHECK_THROWS_WITH(write_output_file(d / "in.txt", "x"), Catch::Contains("input"));
  CHECK_THROWS_WITH(write_output_file(d / "alias.txt", "x"), Catch::Contains("input"));
  // An input read after the output was opened is caught at commit.
  write(d / "late.txt", "late input\n");
  {
    clear_noted_files();
    OutputFile out(d / "late.txt");
    out.write("x");
    note_input_file(d / "late.txt");
    CHECK_THROWS_WITH(out.commit(), Catch::Contains("input"));
  }
  CHECK(slurp(d / "in.txt") == "input\n");
  CHECK(slurp(d / "late.txt") == "late input\n");
  CHECK(leftovers(d).empty());
}

TEST_CASE("D1c: the CLI refuses an output equal to its input (batch, check --motion, report)") {
  const fs::path d = scratch("cli_in_out");
  const std::string csv = "id,T_eq,ground_class,level,edition\nb1,0.8,G3,L1,\n";
  write(d / "in.csv", csv);
  Run r = run_cli("batch --builtin-plugins -q " + q(d / "in.csv") + " --out-csv " + q(d / "in.csv"), d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("input"));
  CHECK(slurp(d / "in.csv") == csv);

  r = run_cli("batch --builtin-plugins -q " + q(d / "in.csv") + " --out-csv " + q(d / "o") + " --out-jsonl " +
                  q(d / "o"),
              d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("another output"));

  write(d / "rec.AT2", peer_at2_of_demo("0.01"));
  const std::string rec = slurp(d / "rec.AT2");
  r = run_cli("check --builtin-plugins --teq 0.8 -q --motion " + q(d / "rec.AT2") + " --json " + q(d / "rec.AT2"),
              d);
  CHECK(r.rc == 3);
  CHECK(slurp(d / "rec.AT2") == rec);

  r = run_cli("check --builtin-plugins --ground G3 --teq 0.8 -q --json " + q(d / "t.json"), d);
  REQUIRE(fs::exists(d / "t.json"));
  const std::string trace = slurp(d / "t.json");
  r = run_cli("report " + q(d / "t.json") + " --md " + q(d / "t.json"), d);
  CHECK(r.rc == 3);
  CHECK(slurp(d / "t.json") == trace);
  CHECK(leftovers(d).empty());
}


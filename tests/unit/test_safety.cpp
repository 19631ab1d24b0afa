// Hostile and careless input (issue 10): every case here failed (passed where it should not, or
// destroyed something) on the code the reliability review examined (a8acccc). Each TEST_CASE
// names the review's defect (D1–D15, docs: /work/notes/hostile.md maps them to these tests).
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

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

using Run = test::CliRun;

// This file's short names for the shared file helpers (support/test_files.hpp).
const auto& slurp = test::read_file;
// a function, not a reference: the cases call it unqualified beside POSIX ::write (unistd.h), and only a function overloads
void write(const fs::path& p, const std::string& text) { test::write_file(p, text); }
const auto& q = test::shell_quote;
fs::path scratch(const std::string& name) { return test::scratch_dir("safety_tmp", name); }

// Runs `runsafe <args>` (args already shell-quoted); stdout and stderr separately.
Run run_cli(const std::string& args, const fs::path& dir) { return test::run_cli_command(args, dir / "stderr.txt"); }

EngineOptions builtin_options(const fs::path& provisions = {}) {
  EngineOptions o;
  o.plugin_sources = PluginSources::builtin_only;
  o.provisions_dir = provisions.empty() ? test::source_path("provisions") : provisions;
  o.ground_dir = test::source_path("ground_classes");
  return o;
}

// A PEER AT2 file of the demo motion (in g) with the header's DT replaced by `dt_text`.
std::string peer_at2_of_demo(const std::string& dt_text) {
  const Motion d = demo_motion();
  std::string s = fmt::format(
      "PEER NGA STRONG MOTION DATABASE RECORD\nSynthetic, 1/1/2000, Test Station, 360\n"
      "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS= {}, DT= {} SEC\n",
      d.size(), dt_text);
  for (std::size_t i = 0; i < d.size(); ++i)
    s += fmt::format("{:.7E}{}", d.samples()[i] / 9.80665, (i % 5 == 4 || i + 1 == d.size()) ? "\n" : " ");
  return s;
}

}  // namespace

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

namespace {
// Names in `d` other than the test's own files: temporary or lock files left behind.
std::vector<std::string> leftovers(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp") != std::string::npos || n.find(".lock") != std::string::npos) v.push_back(n);
  }
  return v;
}
}  // namespace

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

// ---------------------------------------------------------------------------------------------
// D3, D4, D6, D7: strict YAML everywhere
// ---------------------------------------------------------------------------------------------

namespace {
// A copy of the shipped provisions with `edit` applied to the si-envelope edition.
fs::path provisions_with(const std::string& name, const std::function<void(std::string&)>& edit) {
  const fs::path d = scratch(name);
  fs::copy(test::source_path("provisions"), d / "prov", fs::copy_options::recursive);
  const fs::path f = d / "prov" / "rtri-2006-si-envelope.yaml";
  std::string y = slurp(f);
  edit(y);
  write(f, y);
  return d / "prov";
}
// The error of loading the whole directory (EditionCatalog::load); the engine, which reads an
// edition when a request uses it, must give the same located error as the request's verdict.
std::string load_error(const fs::path& provisions) {
  std::string whole = "loaded without error";
  try {
    (void)EditionCatalog::load(provisions);
  } catch (const InputError& x) {
    whole = x.what();
  } catch (const std::exception& x) {
    whole = std::string("NOT an InputError: ") + x.what();
  }
  Engine e(builtin_options(provisions));
  AssessmentRequest r;
  r.edition = "rtri-2006-si-envelope";
  r.ground_class = "G3";
  r.level = "L1";
  r.teq_s = 0.8;
  const Verdict v = e.assess(r);
  if (v.status != VerdictStatus::error) return "the engine assessed it: " + v.message + " (load: " + whole + ")";
  if (v.message != whole) return "the engine's error differs: " + v.message + " (load: " + whole + ")";
  return whole;
}
}  // namespace

TEST_CASE("D3: a duplicate key is an error naming both lines (a second values: list cannot win)") {
  const fs::path p = provisions_with("dup_values", [](std::string& y) {
    const auto at = y.find("  unit: cm/s\n");
    REQUIRE(at != std::string::npos);
    std::string values = "  values: [";
    for (int i = 0; i < 49; ++i) values += i ? ", 1000" : "1000";
    y.insert(at, values + "]\n");
  });
  const std::string e = load_error(p);
  INFO(e);
  // the line numbers of the shipped edition: `values:` is on line 33
  CHECK_THAT(e, Catch::Contains("rtri-2006-si-envelope.yaml:34: values: duplicate key (first at line 33)"));

  const std::string top = load_error(provisions_with("dup_top", [](std::string& y) { y += "combination: max\n"; }));
  CHECK_THAT(top, Catch::Contains("combination: duplicate key (first at line"));
}

TEST_CASE("D3: duplicate keys in a ground class and a motion set are refused too") {
  const fs::path d = scratch("dup_ground");
  std::string g = slurp(test::source_path("ground_classes/G3.yaml"));
  g.insert(g.find("status:"), "name: 'second name'\n");
  write(d / "G3.yaml", g);
  CHECK_THROWS_WITH(GroundCatalog::load_file(d / "G3.yaml"),
                    Catch::Contains("G3.yaml:") && Catch::Contains("name: duplicate key (first at line 6)"));
  std::string m = slurp(test::source_path("motion_sets/paper11.yaml"));
  m += "title: again\n";
  write(d / "set.yaml", m);
  CHECK_THROWS_WITH(load_motion_set(d / "set.yaml"), Catch::Contains("title: duplicate key"));
}

namespace {
// The same tree, node for node: type, scalar, tag, style, mark; map entries in file order.
void require_same_tree(const YAML::Node& a, const YAML::Node& b, const std::string& where) {
  INFO(where << " at line " << a.Mark().line + 1 << " column " << a.Mark().column + 1);
  REQUIRE(a.Type() == b.Type());
  REQUIRE(a.Tag() == b.Tag());
  REQUIRE(a.Style() == b.Style());
  REQUIRE(a.Mark().pos == b.Mark().pos);
  REQUIRE(a.Mark().line == b.Mark().line);
  REQUIRE(a.Mark().column == b.Mark().column);
  if (a.IsScalar()) REQUIRE(a.Scalar() == b.Scalar());
  if (!a.IsMap() && !a.IsSequence()) return;
  REQUIRE(a.size() == b.size());
  auto ib = b.begin();
  for (auto ia = a.begin(); ia != a.end(); ++ia, ++ib) {
    if (a.IsMap()) {
      require_same_tree(ia->first, ib->first, where);
      require_same_tree(ia->second, ib->second, where);
    } else {
      require_same_tree(*ia, *ib, where);
    }
  }
}
}  // namespace

TEST_CASE("D3: the strict loader scans a file once and builds the tree YAML::Load builds") {
  std::vector<fs::path> files;
  for (const char* dir : {"provisions", "ground_classes", "motion_sets", "vehicles"})
    for (const auto& e : fs::directory_iterator(test::source_path(dir)))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
  REQUIRE(files.size() >= 15);
  for (const auto& f : files) {
    const std::string text = slurp(f);
    require_same_tree(runsafe::plugin_common::parse_strict_yaml(text, f.string()), YAML::Load(text), f.string());
  }
  // flow styles, an explicit null key, tags, an empty document and a lone scalar
  for (const std::string text : {"a: {b: [1, 2, {c: d}], ~: x}\nq: \"1.0\"\nt: !foo bar\nn:\n", "", "---\n", "7\n",
                                 "- [a, b]\n- {k: v}\n- - nested\n  - list\n"}) {
    require_same_tree(runsafe::plugin_common::parse_strict_yaml(text, "inline"), YAML::Load(text), text);
  }
  // a second document is still refused, after the first one was built
  CHECK_THROWS_WITH(runsafe::plugin_common::parse_strict_yaml("a: 1\n---\nb: 2\n", "two"),
                    Catch::Contains("two:2: only one YAML document"));
}

TEST_CASE("D4: an alias bomb is refused at its first anchor, in bounded memory") {
  const fs::path p = provisions_with("bomb", [](std::string& y) {
    const auto at = y.find("\nprovenance:");
    if (at != std::string::npos) y.replace(at, 12, "\nprovenance_orig:");
    y += "provenance:\n  a: &a [\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\"]\n";
    std::string prev = "a";
    for (char k = 'b'; k <= 'i'; ++k) {
      y += fmt::format("  {}: &{} [", k, k);
      for (int i = 0; i < 9; ++i) y += (i ? ",*" : "*") + prev;
      y += "]\n";
      prev = std::string(1, k);
    }
  });
  const std::string e = load_error(p);
  INFO(e);
  CHECK_THAT(e, Catch::Contains("anchors (&a) are not allowed"));
  // 9^9 expanded strings would take tens of GB; a refusal before expansion stays small.
  CHECK_THAT(e, Catch::Contains("rtri-2006-si-envelope.yaml:"));
}

TEST_CASE("D7: a complex key and an out-of-range version are located input errors") {
  const std::string ck = load_error(provisions_with("complex_key", [](std::string& y) { y += "? [a, b]\n: 1\n"; }));
  CHECK_THAT(ck, Catch::Contains("rtri-2006-si-envelope.yaml:") && Catch::Contains("complex keys"));
  const std::string mv = load_error(provisions_with("long_version", [](std::string& y) {
    const auto at = y.find("min_version: \"");
    REQUIRE(at != std::string::npos);
    y.replace(at, std::string("min_version: \"1.0.0").size(), "min_version: \"99999999999999999999.0.0");
  }));
  CHECK_THAT(mv, Catch::Contains("rtri-2006-si-envelope.yaml:19: plugin.min_version: malformed version"));
}

TEST_CASE("D6: text that is not UTF-8 in an edition is a located input error") {
  const std::string e = load_error(provisions_with("latin1", [](std::string& y) {
    const auto at = y.find("\ntitle: \"");
    REQUIRE(at != std::string::npos);
    y.insert(at + 9, "caf\xE9 ");  // Latin-1 é
  }));
  CHECK_THAT(e, Catch::Contains("rtri-2006-si-envelope.yaml:") && Catch::Contains("not valid UTF-8") &&
                    Catch::Contains("0xE9"));
}

TEST_CASE("D3: the plugins' limit-block reader refuses a duplicate key in JSON passed directly") {
  CHECK_THROWS_WITH(plugin_common::parse_block(R"({"values": [1, 2], "unit": "cm/s", "values": [9, 9]})"),
                    Catch::Contains("limit.values: duplicate key"));
  CHECK_THROWS_WITH(plugin_common::parse_block(R"({"a": {"x": 1, "x": 2}})"), Catch::Contains("limit.x: duplicate"));
  CHECK_NOTHROW(plugin_common::parse_block(R"({"a": {"x": 1}, "b": {"x": 2}})"));
}

// ---------------------------------------------------------------------------------------------
// D5, D6, D12: confined paths, printable excerpts, UTF-8 and BOM
// ---------------------------------------------------------------------------------------------

namespace {
// Runs a batch of `csv` (written to dir/sub/in.csv) and returns the run with the CSV output.
Run batch_run(const fs::path& dir, const std::string& csv, const std::string& extra = "") {
  fs::create_directories(dir / "sub");
  write(dir / "sub" / "in.csv", csv);
  return run_cli(fmt::format("batch --builtin-plugins -q {} --out-csv {} --out-jsonl {} {}",
                             q(dir / "sub" / "in.csv"), q(dir / "out.csv"), q(dir / "out.jsonl"), extra),
                 dir);
}
}  // namespace

TEST_CASE("D5: a batch motion outside the CSV's directory is refused without reading or echoing it") {
  const fs::path d = scratch("confine_batch");
  write(d / "secret.txt", "TOPSECRET root:x:0:0:root:/root:/bin/bash\n");
  fs::create_directories(d / "sub");
  fs::create_symlink(d / "secret.txt", d / "sub" / "link.txt");
  const std::string csv = fmt::format(
      "id,T_eq,ground_class,level,edition,motion\nup,0.8,,,,../secret.txt\nabs,0.8,,,,{}\n"
      "link,0.8,,,,link.txt\nzero,0.8,,,,/dev/zero\nok,0.8,G3,L1,rtri-2006-si-envelope,\n",
      (d / "secret.txt").string());
  const Run r = batch_run(d, csv);
  const std::string out = slurp(d / "out.csv") + slurp(d / "out.jsonl");
  INFO(out);
  CHECK(r.rc == 1);  // the G3 row fails on the rigid-rocking envelope (a failure outranks the error rows)
  CHECK(out.find("TOPSECRET") == std::string::npos);
  CHECK(out.find("root:x") == std::string::npos);
  CHECK_THAT(out, Catch::Contains("leaves the directory") && Catch::Contains("absolute path is not allowed"));
  CHECK(out.find(",ok,") != std::string::npos);

  // Explicitly allowed: the file is read (it is not a record, so an error, still no verbatim line).
  const Run a = batch_run(d, "id,T_eq,ground_class,level,edition,motion\nup,0.8,,,,../secret.txt\n",
                          "--allow-motion-outside");
  const std::string out2 = slurp(d / "out.csv");
  CHECK_THAT(out2, !Catch::Contains("leaves the directory"));
  CHECK(out2.find("root:x:0:0:root:/root:/bin/bash") == std::string::npos);
}

TEST_CASE("D5: the second motion file of a class, a symbolic link out of its directory, is refused (roots resolved once)") {
  const fs::path d = scratch("confine_ground_link");
  fs::copy(test::source_path("ground_classes"), d / "g", fs::copy_options::recursive);
  // The same bytes outside the class directory, linked from inside: the hash would match.
  fs::copy_file(d / "g" / "motions" / "G3_L1_2.csv", d / "outside.csv");
  fs::remove(d / "g" / "motions" / "G3_L1_2.csv");
  fs::create_symlink(d / "outside.csv", d / "g" / "motions" / "G3_L1_2.csv");
  CHECK_THROWS_WITH(GroundCatalog::load_file(d / "g" / "G3.yaml"),
                    Catch::Contains("G3.yaml:") && Catch::Contains("G3_L1_2.csv") && Catch::Contains("leaves the directory"));
  // A link that stays inside is followed.
  fs::remove(d / "g" / "motions" / "G3_L1_2.csv");
  fs::rename(d / "outside.csv", d / "g" / "motions" / "real_G3_L1_2.csv");
  fs::create_symlink("real_G3_L1_2.csv", d / "g" / "motions" / "G3_L1_2.csv");
  CHECK(GroundCatalog::load_file(d / "g" / "G3.yaml").level("L1").load_motions().size() == 3);
}

TEST_CASE("D5: a ground class's file: may not leave its directory, a hash mismatch shows no full hash") {
  const fs::path d = scratch("confine_ground");
  fs::copy(test::source_path("ground_classes"), d / "g", fs::copy_options::recursive);
  std::string g = slurp(d / "g" / "G3.yaml");
  const auto at = g.find("file: motions/");
  REQUIRE(at != std::string::npos);
  std::string escaped = g;
  escaped.replace(at, std::string("file: motions/").size(), "file: ../../g/motions/");
  write(d / "g" / "G3.yaml", escaped);
  CHECK_THROWS_WITH(GroundCatalog::load_file(d / "g" / "G3.yaml"),
                    Catch::Contains("G3.yaml:") && Catch::Contains("leaves the directory"));

  // A motion file whose content changed: the message gives the expected hash, not the file's.
  write(d / "g" / "G3.yaml", g);
  const GroundClass gc = GroundCatalog::load_file(d / "g" / "G3.yaml");
  const auto& ref = gc.level("L1").motions.at(0);
  std::string csv = slurp(ref.file);
  csv += "# appended\n";
  write(ref.file, csv);
  const std::string actual = sha256_file(ref.file);
  try {
    (void)gc.level("L1").load_motions();
    FAIL("no mismatch reported");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("SHA-256 mismatch") && Catch::Contains(ref.sha256));
    CHECK(std::string(e.what()).find(actual) == std::string::npos);
  }
}

namespace {
// A motion set in `dir` with one record entry `file` (plain text in gal) pinned to `sha`.
std::string motion_set_yaml(const std::string& file, const std::string& sha, bool optional = false,
                            const std::string& edition_template = "") {
  return fmt::format(
      "schema: runsafe-motion-set/1\nid: t\ntitle: t\n{}motions:\n  - label: rec\n    kind: record\n"
      "    file: {}\n    format: plain\n    units: gal\n    sha256: {}\n    stands_in_for: x\n    why: y\n{}",
      edition_template.empty() ? "" : "edition_template: " + edition_template + "\n", file, sha,
      optional ? "    optional: true\n" : "");
}
const char* const kPlainRecord = "0 0\n0.01 10\n0.02 -20\n0.03 5\n0.04 0\n0.05 3\n";

// The InputError of preparing the set `set_file`, or "" when it loads.
std::string prepare_error(const fs::path& set_file, const fs::path& records = {}, bool allow = false,
                          std::size_t* line = nullptr) {
  try {
    (void)prepare_motion_set(load_motion_set(set_file), records, set_file.parent_path() / "no-ground", allow);
  } catch (const InputError& e) {
    if (line) *line = e.line();
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("D5: a motion set's record may not leave its data directory (../, symlink), even optional") {
  const fs::path d = scratch("confine_set");
  write(d / "secret.txt", kPlainRecord);  // a valid record outside, with its true hash: still refused
  const std::string sha = sha256_file(d / "secret.txt");
  fs::create_directories(d / "set");
  write(d / "set" / "up.yaml", motion_set_yaml("../secret.txt", sha));
  std::size_t line = 0;
  std::string e = prepare_error(d / "set" / "up.yaml", {}, false, &line);
  INFO(e);
  CHECK(line == 7);  // the line of `file:`
  CHECK_THAT(e, Catch::Contains("up.yaml:7: motions[0].file (motion 'rec')") && Catch::Contains("leaves") &&
                    Catch::Contains("expected a record file below the motion set's data directory"));
  CHECK(e.find(sha.substr(0, 8)) == std::string::npos);  // not hashed, so no hash to reveal

  // optional does not turn a refused path into a skip
  write(d / "set" / "opt.yaml", motion_set_yaml("../secret.txt", sha, true));
  CHECK_THAT(prepare_error(d / "set" / "opt.yaml"), Catch::Contains("leaves"));

  // a symbolic link inside the folder that points outside
  fs::create_symlink(d / "secret.txt", d / "set" / "link.txt");
  write(d / "set" / "link.yaml", motion_set_yaml("link.txt", sha));
  CHECK_THAT(prepare_error(d / "set" / "link.yaml"), Catch::Contains("link.txt' leaves"));

  // absolute paths were refused when the manifest is read
  write(d / "set" / "abs.yaml", motion_set_yaml((d / "secret.txt").string(), sha));
  CHECK_THROWS_WITH(load_motion_set(d / "set" / "abs.yaml"), Catch::Contains("abs.yaml:7: motions[0].file"));

  // not a regular file below the folder: a directory
  fs::create_directories(d / "set" / "dir.txt");
  write(d / "set" / "dir.yaml", motion_set_yaml("dir.txt", sha));
  CHECK_THAT(prepare_error(d / "set" / "dir.yaml"), Catch::Contains("not a regular file"));

  // the explicit opt-in (derive --allow-motion-outside) reads the file; so does --records DIR
  CHECK(prepare_error(d / "set" / "up.yaml", {}, true).empty());
  CHECK(prepare_error(d / "set" / "link.yaml", {}, true).empty());
  write(d / "set" / "rel.yaml", motion_set_yaml("secret.txt", sha));
  CHECK(prepare_error(d / "set" / "rel.yaml", d).empty());
  // --records DIR confines to DIR
  CHECK_THAT(prepare_error(d / "set" / "up.yaml", d / "set"), Catch::Contains("leaves"));
}

TEST_CASE("D5: a set in a motion_sets/ folder reaches its sibling data/, nothing above it") {
  const fs::path d = scratch("confine_set_root");
  fs::create_directories(d / "root" / "motion_sets");
  fs::create_directories(d / "root" / "data" / "records");
  write(d / "root" / "data" / "records" / "r.txt", kPlainRecord);
  write(d / "outside.txt", kPlainRecord);
  const std::string sha = sha256_file(d / "outside.txt");
  write(d / "root" / "motion_sets" / "in.yaml", motion_set_yaml("../data/records/r.txt", sha));
  CHECK(prepare_error(d / "root" / "motion_sets" / "in.yaml").empty());
  write(d / "root" / "motion_sets" / "out.yaml", motion_set_yaml("../../outside.txt", sha));
  CHECK_THAT(prepare_error(d / "root" / "motion_sets" / "out.yaml"), Catch::Contains("leaves"));
  CHECK(motion_set_data_root(d / "root" / "motion_sets" / "in.yaml") == fs::absolute(d / "root"));
  CHECK(motion_set_data_root(d / "set.yaml") == fs::absolute(d));

  // the edition template is confined the same way, when the manifest is read
  write(d / "root" / "motion_sets" / "tpl.yaml",
        motion_set_yaml("../data/records/r.txt", sha, false, "../../outside.txt"));
  CHECK_THROWS_WITH(load_motion_set(d / "root" / "motion_sets" / "tpl.yaml"),
                    Catch::Contains("tpl.yaml:4: edition_template") && Catch::Contains("leaves"));
}

TEST_CASE("D5: runsafe derive refuses a record outside the set's data directory with exit 3 and a hint") {
  const fs::path d = scratch("confine_derive");
  write(d / "secret.txt", kPlainRecord);
  fs::create_directories(d / "set");
  fs::copy_file(test::source_path("motion_sets/rtri-2006.template.yaml"), d / "set" / "tpl.yaml");
  write(d / "set" / "set.yaml",
        motion_set_yaml("../secret.txt", sha256_file(d / "secret.txt"), false, "tpl.yaml"));
  const Run r = run_cli(fmt::format("derive --builtin-plugins --quiet --motions {} --out {}", q(d / "set" / "set.yaml"),
                                    q(d / "o.yaml")),
                        d);
  INFO(r.err);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("set.yaml:8: motions[0].file") && Catch::Contains("--allow-motion-outside"));
  CHECK_FALSE(fs::exists(d / "o.yaml"));
}

TEST_CASE("D5: a record that is not a regular file (/dev/zero, a directory) is refused at once") {
  CHECK_THROWS_WITH(read_record("/dev/zero"), Catch::Contains("not a regular file"));
  CHECK_THROWS_WITH(read_record(test::source_path("tests")), Catch::Contains("not a regular file"));
}

TEST_CASE("D5: an error excerpt of a file is short and printable") {
  PlainTextOptions o;
  o.dt = 0.01;
  try {
    (void)parse_plain_text("\x1b[31mroot:x:0:0:root:/root:/bin/bash\n1\n2\n", "x.txt", o);
    FAIL("accepted");
  } catch (const Error& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find('\x1b') == std::string::npos);
    CHECK(m.find("/root:/bin/bash") == std::string::npos);
    CHECK_THAT(m, Catch::Contains("\\x1B"));
  }
}

TEST_CASE("D6: a Shift-JIS record file name in one batch row fails alone, outputs stay UTF-8") {
  const fs::path d = scratch("sjis");
  fs::create_directories(d / "sub");
  const std::string sjis = "\x93\x8c\x8b\x9e.AT2";  // 東京 in Shift-JIS
  write(d / "sub" / sjis, peer_at2_of_demo("0.01"));
  const Run r = batch_run(d, "id,T_eq,ground_class,level,edition,motion\ntokyo,0.8,,,," + sjis +
                                 "\nlatin\xE9,0.8,G3,L1,,\n");
  INFO(r.err);
  CHECK((r.rc == 0 || r.rc == 1));  // both rows decided: nothing aborted
  const std::string jl = slurp(d / "out.jsonl");
  std::istringstream lines(jl);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    CHECK(first_invalid_utf8(line) == std::string_view::npos);
    ++n;
  }
  CHECK(n == 2);
  CHECK_THAT(jl, Catch::Contains("\\\\x93\\\\x8C") && Catch::Contains("latin\\\\xE9"));
}

TEST_CASE("D12: a leading UTF-8 byte-order mark is skipped by the record, batch and YAML readers") {
  const std::string bom = "\xEF\xBB\xBF";
  const std::string knet = slurp(test::source_path("tests/fuzz/corpus/knet/knet.NS"));
  const Motion a = parse_record(knet, "knet.NS"), b = parse_record(bom + knet, "bom.NS");
  CHECK(b.provenance().format == a.provenance().format);
  CHECK(b.size() == a.size());
  const BatchInput in = parse_batch_csv(bom + "id,T_eq,ground_class\nb1,0.8,G3\n");
  CHECK(in.rows.size() == 1);
  const fs::path d = scratch("bom_yaml");
  write(d / "set.yaml", bom + slurp(test::source_path("motion_sets/paper11.yaml")));
  CHECK_NOTHROW(load_motion_set(d / "set.yaml"));
}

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

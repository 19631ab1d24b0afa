// Hostile and careless input (issue 10): every case here failed (passed where it should not, or
// destroyed something) on the code the reliability review examined (a8acccc). Each TEST_CASE
// names the review's defect (D1–D15, docs: /work/notes/hostile.md maps them to these tests).
// This file: D5, D6, D12 (confined paths, printable excerpts, UTF-8 and BOM).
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
// D5, D6, D12: confined paths, printable excerpts, UTF-8 and BOM
// ---------------------------------------------------------------------------------------------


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


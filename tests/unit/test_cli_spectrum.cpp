// `runsafe spectrum` end to end (RUNSAFE_CLI): demo motion, --json, --csv, and bad input
// (missing file, NaN in the file, dt <= 0) giving exit code 3, a clear message and no output file.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/records.hpp"
#include "runsafe/response.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace {
using Run = runsafe::test::CliRun;

// Runs `runsafe spectrum <args>` (args already shell-quoted where needed); stdout and stderr separately.
Run run_cli(const std::string& args) {
  const fs::path dir = fs::path(RUNSAFE_BINARY_DIR) / "tests" / "cli_spectrum_tmp";
  fs::create_directories(dir);
  return runsafe::test::run_cli_command("spectrum " + args, dir / "stderr.txt");
}

// This file's short names for the shared file helpers (support/test_files.hpp).
fs::path tmp_dir(const std::string& name) { return runsafe::test::scratch_dir("cli_spectrum_tmp", name); }
const auto& q = runsafe::test::shell_quote;
void write(const fs::path& p, const std::string& text) { runsafe::test::write_file(p, text); }
}  // namespace

TEST_CASE("runsafe spectrum without a file uses the demo motion") {
  const Run r = run_cli("");
  INFO(r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("demo") && Catch::Contains("PGA") && Catch::Contains("jp-si") &&
                        Catch::Contains("housner"));
  // the first SI line is the check's, labelled as such
  CHECK_THAT(r.out, Catch::Contains("PGV") && Catch::Contains("\nSI edition ") &&
                        Catch::Contains("the check applies it to the crest response"));
  CHECK(r.out.find("SI edition") < r.out.find("SI housner"));
}

TEST_CASE("JSON output (--json) parses and carries units and the SI definitions") {
  const Run r = run_cli("--json");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(r.out);  // throws (fails the test) if not JSON
  CHECK(j.at("pga").at("unit") == "cm/s2");
  CHECK(std::abs(j.at("pga").at("value").get<double>() - 100.0) < 1e-9);  // demo is scaled to 100 gal
  CHECK(j.at("pgv").at("unit") == "cm/s");
  CHECK(j.at("pgv").at("baseline") == "none");
  CHECK(j.at("motion").at("dt_s").get<double>() == 0.01);
  REQUIRE(j.at("si").size() == 4);
  for (const auto& s : j.at("si")) {
    CHECK(s.at("value").get<double>() > 0.0);
    const auto& d = s.at("definition");
    for (const char* k : {"spectrum", "damping", "t1_s", "t2_s", "step_s", "rule", "normalisation", "text"})
      CHECK(d.contains(k));
  }
  const auto& jp = j.at("si")[2];
  CHECK(jp.at("name") == "jp-si");
  CHECK(jp.at("unit") == "cm/s");
  CHECK(jp.at("definition").at("spectrum") == "SV");
  CHECK(jp.at("definition").at("damping").get<double>() == 0.2);
  CHECK(jp.at("definition").at("normalisation") == "1/(T2-T1)");
  CHECK(j.at("si")[0].at("name") == "edition");
  CHECK(j.at("si")[0].at("unit") == "cm/s");
  CHECK(j.at("si")[1].at("name") == "housner");
  CHECK(j.at("si")[1].at("unit") == "cm");
}

TEST_CASE("the headline SI of spectrum --json is the check's SI of the record, bit for bit") {
  // The kernel's own path: the default edition's response definition, evaluated by the response
  // evaluator the assessment uses on the crest (here given the record itself as the acceleration).
  const auto catalog = runsafe::EditionCatalog::open(fs::path(RUNSAFE_SOURCE_DIR) / "provisions");
  const auto& ed = catalog.at(catalog.default_edition());
  REQUIRE(ed.response.index == runsafe::IndexKind::SI);
  const fs::path rec = fs::path(RUNSAFE_SOURCE_DIR) / "data/records/kobe1995_jma_kobe_ns/kob.ns";
  runsafe::RecordOptions o;
  o.unit = runsafe::AccelUnit::gal;
  const runsafe::Motion m = runsafe::read_record(rec, o);
  const double kernel = runsafe::ResponseEvaluator(ed.response, m.dt()).index_of_crest(m) * 100.0;

  const Run r = run_cli(q(rec) + " --motion-units gal --json --provisions " +
                        q(fs::path(RUNSAFE_SOURCE_DIR) / "provisions"));
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const auto head = nlohmann::json::parse(r.out).at("si").at(0);
  CHECK(head.at("edition") == catalog.default_edition());
  CHECK(head.at("definition").at("text") == ed.response.si.describe());
  CHECK(head.at("value").get<double>() == kernel);  // JSON numbers round-trip: exact equality
  CHECK(kernel > 100.0);                            // a real record, not an empty value
}

TEST_CASE("CSV output (--csv) has 241 valid rows, written atomically") {
  const fs::path d = tmp_dir("csv_ok");
  const fs::path out = d / "spec.csv";
  const Run r = run_cli("--csv " + q(out));
  INFO(r.err);
  REQUIRE(r.rc == 0);
  REQUIRE(fs::exists(out));
  CHECK_FALSE(fs::exists(out.string() + ".tmp"));
  std::ifstream in(out);
  std::string line;
  std::vector<std::vector<double>> rows;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      CHECK(line == "T_s,SD_m,SV_mps,PSV_mps,PSA_mps2,SA_mps2");
      header = true;
      continue;
    }
    std::vector<double> v;
    std::stringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) {
      std::size_t pos = 0;
      v.push_back(std::stod(f, &pos));
      CHECK(pos == f.size());
    }
    CHECK(v.size() == 6);
    rows.push_back(v);
  }
  REQUIRE(rows.size() == 241);
  CHECK(rows.front()[0] == 0.1);
  CHECK(rows.back()[0] == 2.5);
  for (const auto& v : rows) {
    CHECK(std::isfinite(v[1]));
    CHECK(v[3] == Approx(2 * M_PI / v[0] * v[1]).epsilon(1e-8));  // PSV = ω·SD
  }
}

TEST_CASE("bad input: exit code 3, a clear message, nothing written") {
  const fs::path d = tmp_dir("bad");
  const fs::path out = d / "spec.csv";
  SECTION("missing file") {
    const fs::path missing = d / "no_such_record.txt";
    const Run r = run_cli(q(missing) + " --csv " + q(out));
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("no_such_record.txt") && Catch::Contains("cannot open"));
  }
  SECTION("NaN in the file") {
    const fs::path f = d / "nan.txt";
    write(f, "0.00 1.0\n0.01 2.0\n0.02 nan\n0.03 1.0\n");
    const Run r = run_cli(q(f) + " --csv " + q(out));
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("nan.txt") && Catch::Contains("3") && Catch::Contains("nan"));
  }
  SECTION("dt <= 0 given for a one-column file") {
    const fs::path f = d / "one.txt";
    write(f, "1.0\n2.0\n-1.0\n0.5\n");
    for (const char* dt : {"0", "-0.01"}) {
      const Run r = run_cli(q(f) + " --dt " + dt + " --csv " + q(out));
      INFO("--dt " << dt << ": " << r.err);
      CHECK(r.rc == 3);
      CHECK_THAT(r.err, Catch::Contains("one.txt") && Catch::Contains("dt") && Catch::Contains(dt));
    }
  }
  SECTION("time column that does not increase (dt <= 0 in the file)") {
    const fs::path f = d / "back.txt";
    write(f, "0.03 1.0\n0.02 2.0\n0.01 -1.0\n0.00 0.5\n");
    const Run r = run_cli(q(f) + " --csv " + q(out));
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("back.txt") && Catch::Contains("increase"));
  }
  SECTION("CSV into a directory that does not exist") {
    const Run r = run_cli("--csv " + q(d / "no_dir" / "spec.csv"));
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("no_dir") && Catch::Contains("cannot write"));
    CHECK_FALSE(fs::exists(d / "no_dir"));
  }
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(out.string() + ".tmp"));
}

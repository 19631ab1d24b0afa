// The command line as a newcomer meets it (issue 22 item 6, review 2026-12-24 §6, §9): "did you
// mean" for unknown commands and options, `runsafe editions` / `grounds` alone list, one rule for
// the case of ground-class and level ids, columns aligned whatever the id length, the SI_L table
// as a table, no absolute data paths unless --verbose, no project-internal words in output.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include "cli_run.hpp"
#include "../report_fixture.hpp"
#include "runsafe/display.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/nomogram.hpp"

using namespace runsafe;
using runsafe::test::Fixture;

namespace {
// The CLI with stdout and stderr apart (stderr into `dir`), run from `cwd` when given.
test::CliRun cli_in(const std::string& args, const std::filesystem::path& dir, const std::filesystem::path& cwd = {}) {
  return test::run_cli_command(args, dir / "stderr.txt", cwd.empty() ? std::string() : fmt::format("cd '{}' &&", cwd.string()));
}
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

TEST_CASE("unknown commands and options: the nearest registered name is suggested", "[cli]") {
  Fixture fx;
  auto r = cli_in("chek --ground G3 --teq 0.8", fx.root);
  CHECK(r.rc == 64);
  CHECK_THAT(r.err, Catch::StartsWith("runsafe: unknown command 'chek' (did you mean check?)\n"));
  CHECK_THAT(r.err, Catch::Contains("commands: spectrum, check, compare"));
  r = cli_in("check --ground G3 --teq 0.8 --levl L1", fx.root);
  CHECK(r.rc == 64);
  CHECK_THAT(r.err, Catch::StartsWith("runsafe check: unknown option '--levl' (did you mean --level?)\n"));
  r = cli_in("editions lst", fx.root);
  CHECK(r.rc == 64);
  CHECK_THAT(r.err, Catch::StartsWith("runsafe editions: unknown command 'lst' (did you mean list?)"));
  r = cli_in("check --ground G3 --teq 0.8 --edtion x", fx.root);  // a transposition-like slip
  CHECK_THAT(r.err, Catch::Contains("(did you mean --edition?)"));
  // An edition id gets the same rule (the engine's message: HTTP and Python say the same).
  r = cli_in(fmt::format("check {} --ground G3 --teq 0.8 --edition rtri-2006-si-desgin-multibody", fx.cli_data()), fx.root);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("unknown edition 'rtri-2006-si-desgin-multibody' (did you mean "
                                    "rtri-2006-si-design-multibody? known: "));
  // Nothing near: the unknown word is named, no guess.
  r = cli_in("check --ground G3 --teq 0.8 --xyzzy", fx.root);
  CHECK(r.rc == 64);
  CHECK_THAT(r.err, Catch::Contains("unknown option '--xyzzy'"));
  CHECK(r.err.find("did you mean") == std::string::npos);
  // Known options of the parent (--verbose) and values that look like options (-0.5) are not unknown.
  r = cli_in("check --ground G3 --teq -0.5 --verbose --builtin-plugins", fx.root);
  CHECK(r.rc == 3);  // the period is refused by its own check, not as an unknown option
  CHECK_THAT(r.err, Catch::Contains("--teq: expected a period"));
}

TEST_CASE("runsafe, runsafe editions and runsafe grounds alone list instead of failing", "[cli]") {
  Fixture fx;
  auto r = cli_in("", fx.root);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("Usage: runsafe") && Catch::Contains("check"));
  r = cli_in(fmt::format("editions --provisions '{}'", fx.provisions.string()), fx.root);
  CHECK(r.rc == 0);
  const auto listed = cli_in(fmt::format("editions list --provisions '{}'", fx.provisions.string()), fx.root);
  CHECK(r.out == listed.out);
  CHECK_THAT(r.out, Catch::Contains("rtri-2006-si-envelope"));
  r = cli_in(fmt::format("grounds --ground-dir '{}'", fx.ground.string()), fx.root);
  CHECK(r.rc == 0);
  CHECK(r.out == cli_in(fmt::format("grounds list --ground-dir '{}'", fx.ground.string()), fx.root).out);
  CHECK_THAT(r.out, Catch::Contains("G3"));
}

TEST_CASE("ground-class and level ids match without regard to case, outputs carry the canonical id", "[cli]") {
  Fixture fx;
  const auto lower_case = cli_in(fmt::format("check {} --ground g3 --level l1 --teq 0.8 --json -", fx.cli_data()), fx.root);
  const auto canonical = cli_in(fmt::format("check {} --ground G3 --level L1 --teq 0.8 --json -", fx.cli_data()), fx.root);
  INFO(lower_case.err);
  REQUIRE((canonical.rc == 0 || canonical.rc == 1));
  CHECK(lower_case.rc == canonical.rc);
  const auto t = nlohmann::json::parse(lower_case.out);
  CHECK(t["request"]["ground_class"] == "G3");
  CHECK(t["request"]["level"] == "L1");
  CHECK(lower_case.out == canonical.out);  // the same trace, bit for bit (request hash included)
  // The same rule in the kernel, which the HTTP API, Python and C go through.
  const GroundCatalog cat = GroundCatalog::open(fx.ground);
  CHECK(cat.canonical_id("g3") == "G3");
  CHECK(cat.canonical_id("G3") == "G3");
  CHECK(cat.canonical_id("g9") == "g9");  // unknown: unchanged, so the error names what was given
  CHECK(cat.at("g1").id == "G1");
  CHECK(canonical_level_id("l2") == "L2-II");
  CHECK(canonical_level_id("l2-ii") == "L2-II");
  Engine engine(fx.options());
  const Verdict v = engine.assess(test::request("", "g3", "l1", 0.8));
  CHECK(v.trace.request.ground_class == "G3");
  CHECK(v.trace.request.level == "L1");
  CHECK(v.trace.request_sha256 == engine.assess(test::request("", "G3", "L1", 0.8)).trace.request_sha256);
  // The nomogram (CLI, HTTP, report) draws "g3" as G3: its legend, style and CSV, not a new class.
  NomogramOptions no;
  no.teq_step = 0.1;
  no.ground_classes = {"g3"};
  const Nomogram lower_nomogram = build_nomogram(engine, no);
  no.ground_classes = {"G3"};
  const Nomogram upper_nomogram = build_nomogram(engine, no);
  REQUIRE(lower_nomogram.responses.size() == 1);
  CHECK(lower_nomogram.responses[0].ground_class == "G3");
  CHECK(lower_nomogram.responses[0].style_rank == upper_nomogram.responses[0].style_rank);
  CHECK(nomogram_svg(lower_nomogram) == nomogram_svg(upper_nomogram));
  // compare's header names the class and level as its verdicts do.
  const auto cmp = cli_in(fmt::format("compare {} --ground g3 --level l1 --teq 0.8", fx.cli_data()), fx.root);
  INFO(cmp.err);
  CHECK_THAT(cmp.out, Catch::StartsWith("T_eq = 0.8 s, ground class G3, level L1\n"));
}

TEST_CASE("editions list and compare keep their columns aligned for ids of any length", "[cli]") {
  Fixture fx;
  const auto dir = fx.root / "long-ids";
  std::filesystem::create_directories(dir);
  const std::string long_id = "rtri-2006-si-envelope-with-a-forty-six-char-id";
  for (const auto& e : std::filesystem::directory_iterator(fx.provisions))
    if (e.path().extension() == ".yaml") std::filesystem::copy_file(e.path(), dir / e.path().filename());
  std::string y = test::read_file(fx.provisions / "rtri-2006-si-envelope.yaml");
  y.replace(y.find("id: rtri-2006-si-envelope"), 25, "id: " + long_id);
  test::write_file(dir / (long_id + ".yaml"), y);
  const std::string data = fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'", dir.string(), fx.ground.string());
  // editions list: the year column starts at one offset on every row.
  auto r = cli_in(fmt::format("editions list {}", data), fx.root);
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  std::set<std::size_t> year_at;
  for (const auto& l : lines_of(r.out)) {
    const std::smatch m = [&] {
      std::smatch x;
      std::regex_search(l, x, std::regex(" (1999|2006) "));
      return x;
    }();
    if (!m.empty()) year_at.insert(static_cast<std::size_t>(m.position(0)));
  }
  CHECK(year_at.size() == 1);
  CHECK(std::regex_search(r.out, std::regex(long_id + " +2006 ")));
  // compare: the index column (SI/PV) starts at one offset on every row.
  r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8", data), fx.root);
  REQUIRE(r.rc == 0);
  std::set<std::size_t> index_at;
  for (const auto& l : lines_of(r.out))
    if (l.rfind("rtri-", 0) == 0) index_at.insert(l.find_first_not_of(' ', l.find(' ')));
  CHECK(index_at.size() == 1);
}

TEST_CASE("editions show prints the limit table as aligned columns, not one number a line", "[cli]") {
  Fixture fx;
  const auto r = cli_in(fmt::format("editions show rtri-2006-si-envelope --provisions '{}'", fx.provisions.string()), fx.root);
  REQUIRE(r.rc == 0);
  const auto lines = lines_of(r.out);
  std::size_t number_lines = 0;  // lines of numbers only: the table's rows (was 98: one number a line)
  for (const auto& l : lines) number_lines += std::regex_match(l, std::regex(R"([\s0-9.]+)"));
  CHECK(number_lines == 13);  // 49 (T_eq, SI_L) pairs, four a line
  CHECK_THAT(r.out, Catch::Contains("T_eq [s]  SI_L [cm/s]"));
  // The T_eq 0.8 s row carries the value the check uses there (77.6994 cm/s, test_engine pins it).
  bool found = false;
  for (const auto& l : lines) found = found || std::regex_search(l, std::regex(R"(\s0\.8\s+77\.6994(\s|$))"));
  CHECK(found);
  CHECK(r.out.find("\"teq_s\"") == std::string::npos);  // no JSON
}

TEST_CASE("messages and listings name data files without absolute paths unless --verbose", "[cli]") {
  Fixture fx;
  const std::string source = RUNSAFE_SOURCE_DIR;
  // From a directory outside the data: the data directory is "<data>".
  auto r = cli_in("check --builtin-plugins --ground G9 --teq 0.8 --json t.json", fx.root, fx.root);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("unknown ground class 'G9' in <data>/ground_classes"));
  CHECK(r.err.find(source) == std::string::npos);
  CHECK(r.out.find(source) == std::string::npos);
  const std::string trace = test::read_file(fx.root / "t.json");
  CHECK_THAT(trace, Catch::Contains("<data>/ground_classes"));  // nor in the trace's message
  CHECK(trace.find(source + "/ground_classes") == std::string::npos);
  r = cli_in("--verbose check --builtin-plugins --ground G9 --teq 0.8", fx.root, fx.root);
  CHECK_THAT(r.err, Catch::Contains(source + "/ground_classes"));
  r = cli_in("check --builtin-plugins --ground G9 --teq 0.8 --verbose", fx.root, fx.root);  // after the command too
  CHECK_THAT(r.err, Catch::Contains(source + "/ground_classes"));
  // From the source tree: relative to the current directory.
  r = cli_in("editions list", fx.root, source);
  CHECK_THAT(r.out, Catch::StartsWith("editions in provisions\n"));
  r = cli_in("editions show rtri-2006-si-envelope", fx.root, fx.root);
  CHECK_THAT(r.out, Catch::Contains("file         <data>/provisions/rtri-2006-si-envelope.yaml"));
  // The rule itself: whole path components only, longest directory first, "/.." left as written.
  CHECK(relative_paths("in /a/b/c.yaml and /a/bc and /a/b", {{"/a/b", "<x>"}}, false) ==
        "in <x>/c.yaml and /a/bc and <x>");
  CHECK(relative_paths("/a/b/c/d.yaml, /a/b/e", {{"/a/b", ""}, {"/a/b/c", "<c>"}}, false) == "<c>/d.yaml, e");
  CHECK(relative_paths("/a/b/../x", {{"/a/b", "<x>"}}, false) == "/a/b/../x");
  CHECK(relative_paths("'/a/b'", {{"/a/b", ""}}, false) == "'.'");
}

TEST_CASE("no project-internal words in what the CLI prints", "[cli]") {
  Fixture fx;
  std::string all;
  Engine engine(fx.options());
  for (const auto& id : engine.editions().ids())
    all += cli_in(fmt::format("editions show {} --provisions '{}'", id, fx.provisions.string()), fx.root).out;
  all += cli_in(fmt::format("check {} --ground G3 --level L2 --teq 0.8", fx.cli_data()), fx.root).out;
  all += cli_in("grounds show G3", fx.root).out;
  all += cli_in(fmt::format("compare {} --ground G3 --teq 0.8", fx.cli_data()), fx.root).out;
  REQUIRE(all.size() > 10000);
  CHECK(lower(all).find("seed paper") == std::string::npos);
  CHECK(lower(all).find("seed-paper") == std::string::npos);
  // The scope message is one line, without the quoted source.
  const auto l2 = cli_in(fmt::format("check {} --ground G3 --level L2 --teq 0.8", fx.cli_data()), fx.root);
  CHECK(l2.rc == 2);
  CHECK_THAT(l2.out, Catch::Contains("which applies to L1 only (the source of that scope is the edition's scope.source)"));
}

TEST_CASE("one column rule: every column option counts from 1 and refuses 0 saying so", "[cli]") {
  Fixture fx;
  const auto dir = fx.root / "columns";
  std::filesystem::create_directories(dir);
  // Time, then two accelerations of different peaks (2 and 3 gal).
  test::write_file(dir / "r.txt", "# t [s], acc [gal]\n0 0 0\n0.01 2 3\n0.02 -1 -1\n0.03 0 0\n");
  const std::string rec = "'" + (dir / "r.txt").string() + "'";
  // spectrum: column 2 is the first acceleration, 3 the second.
  auto r = cli_in("spectrum " + rec + " --column 2", dir);
  INFO(r.out << r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("2.000 gal"));
  r = cli_in("spectrum " + rec + " --column 3 --time-column 1", dir);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("3.000 gal"));
  // 0 is refused everywhere with the same words: spectrum, check, batch's columns.
  for (const std::string& args : {"spectrum " + rec + " --column 0", "spectrum " + rec + " --time-column 0",
                                  "check " + fx.cli_data() + " --teq 0.8 --motion " + rec + " --column 0",
                                  "check " + fx.cli_data() + " --teq 0.8 --motion " + rec + " --time-column 0"}) {
    r = cli_in(args, dir);
    INFO(args << "\n" << r.err);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("columns are counted from 1, got \"0\""));
  }
  test::write_file(dir / "rows.csv", "id,T_eq,motion,motion_column,motion_time_column\nA,0.8,r.txt,0,1\nB,0.8,r.txt,2,0\n"
                                     "C,0.8,r.txt,3,1\n");
  r = cli_in(fmt::format("batch '{}' {} --out-csv '{}'", (dir / "rows.csv").string(), fx.cli_data(),
                         (dir / "out.csv").string()),
             dir);
  INFO(r.err);
  const std::string out = test::read_file(dir / "out.csv");
  INFO(out);
  CHECK_THAT(out, Catch::Contains("2,A,error,") &&
                      Catch::Contains("column motion_column: columns are counted from 1, got \"\"0\"\""));
  CHECK_THAT(out, Catch::Contains("3,B,error,") && Catch::Contains("column motion_time_column: columns are counted from 1"));
  // Column 3 of row C is read (its four samples are then refused as a record, for their time scale).
  const auto c = out.find("\n4,C,");
  REQUIRE(c != std::string::npos);
  CHECK(out.find("counted from 1", c) == std::string::npos);
  CHECK(out.find("mean period", c) != std::string::npos);
}

TEST_CASE("compare: each indicative reason once under the table, --editions chooses the rows", "[cli]") {
  Fixture fx;
  auto r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8", fx.cli_data()), fx.root);
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  // The reason appears once (as a footnote), the rows only point at it.
  const std::string reason = "limit derived by runsafe, not the printed standard";
  const auto first = r.out.find(reason);
  REQUIRE(first != std::string::npos);
  CHECK(r.out.find(reason, first + 1) == std::string::npos);
  CHECK(std::regex_search(r.out, std::regex("\n\\[1\\] indicative: ")));
  CHECK(std::regex_search(r.out, std::regex("\nrtri-2006-si-envelope +SI .*(PASS|FAIL) \\(indicative \\[[0-9]\\]\\)\n")));
  // --editions: only those rows, in the order given.
  r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8 --editions rtri-2006-si-envelope,rtri-1999-si-sinusoid",
                         fx.cli_data()),
             fx.root);
  REQUIRE(r.rc == 0);
  std::vector<std::string> rows;
  for (const auto& l : lines_of(r.out))
    if (l.rfind("rtri-", 0) == 0) rows.push_back(l.substr(0, l.find(' ')));
  CHECK(rows == std::vector<std::string>{"rtri-2006-si-envelope", "rtri-1999-si-sinusoid"});
  r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8 --editions no-such-edition", fx.cli_data()), fx.root);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("unknown edition 'no-such-edition' (known: "));
  CHECK(r.out.empty());
}

TEST_CASE("compare shows the standards' editions by default, the index studies with --all", "[cli]") {
  Fixture fx;
  const auto rows_of = [](const std::string& out) {
    std::vector<std::string> rows;
    for (const auto& l : lines_of(out))
      if (l.rfind("rtri-", 0) == 0) rows.push_back(l.substr(0, l.find(' ')));
    return rows;
  };
  // Which editions are studies is the data's word (basis.kind), not a list in the test.
  Engine engine(fx.options());
  std::vector<std::string> standards, studies;
  for (const auto& id : engine.editions().ids())
    (engine.editions().at(id).basis_kind == "index-study" ? studies : standards).push_back(id);
  REQUIRE(!studies.empty());
  REQUIRE(!standards.empty());
  auto r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8", fx.cli_data()), fx.root);
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  CHECK(rows_of(r.out) == standards);
  CHECK(r.out.find("index study") == std::string::npos);
  CHECK(r.out.find(fmt::format("\nnot shown: {} index studies (not part of any standard: {}); --all shows every "
                               "edition\n",
                               studies.size(), fmt::join(studies, ", "))) != std::string::npos);
  // --json holds the rows shown.
  r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8 --json -", fx.cli_data()), fx.root);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') > 0);
  CHECK(nlohmann::json::parse(r.out).size() == standards.size());
  // --all: every edition, in id order, no "not shown".
  r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8 --all", fx.cli_data()), fx.root);
  REQUIRE(r.rc == 0);
  CHECK(rows_of(r.out) == engine.editions().ids());
  CHECK(r.out.find("not shown") == std::string::npos);
  // A study named in --editions is shown; --all and --editions exclude each other.
  r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8 --editions {}", fx.cli_data(), studies.front()), fx.root);
  CHECK(rows_of(r.out) == std::vector<std::string>{studies.front()});
  r = cli_in(fmt::format("compare {} --ground G3 --teq 0.8 --all --editions {}", fx.cli_data(), studies.front()),
             fx.root);
  CHECK(r.rc == 64);
}

TEST_CASE("derive refuses a missing output folder before computing, without a lock-file word", "[cli]") {
  Fixture fx;
  const auto dir = fx.root / "derive-out";
  std::filesystem::create_directories(dir);
  for (const char* opt : {"--out nodir/si.yaml", "--out si.yaml --csv nodir/t.csv",
                          "--out si.yaml --report nodir/r.md"}) {
    const auto r = cli_in(fmt::format("derive --motions '{}' {} --teq-min 0.5 --teq-max 1.0 --teq-step 0.25",
                                      test::source_path("motion_sets/paper11.yaml").string(), opt),
                          dir, dir);
    INFO(opt << "\n" << r.err);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("the folder 'nodir' of 'nodir/") && Catch::Contains("does not exist") &&
                          Catch::Contains("nothing was computed"));
    CHECK(r.err.find("lock") == std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "si.yaml"));
  }
}

TEST_CASE("check of a record without its level says to add --level L1", "[cli]") {
  Fixture fx;
  const auto dir = fx.root / "level-hint";
  std::filesystem::create_directories(dir);
  std::string rec = "# t [s], acc [gal]\n";
  for (int i = 0; i < 4000; ++i)
    rec += fmt::format("{:.2f} {:.6f}\n", 0.01 * i, 150.0 * std::sin(2.0 * 3.141592653589793 * 0.01 * i));
  test::write_file(dir / "site.txt", rec);
  const std::string base = fmt::format("check {} --teq 0.8 --motion '{}'", fx.cli_data(), (dir / "site.txt").string());
  auto r = cli_in(base, dir);
  INFO(r.out << r.err);
  CHECK(r.rc <= 1);
  CHECK_THAT(r.out, Catch::Contains("the seismic level of a user motion is not known"));
  CHECK_THAT(r.err, Catch::Contains("runsafe: hint: add --level L1 if the record is an L1 motion"));
  r = cli_in(base + " --level L1", dir);
  CHECK(r.err.find("hint") == std::string::npos);
  CHECK(r.out.find("the seismic level of a user motion is not known") == std::string::npos);
  r = cli_in(base + " --lang ja", dir);
  CHECK_THAT(r.err, Catch::Contains("--level L1 を付けること"));
}

TEST_CASE("the nomogram of a site record says its level is not given, never a bare 'level'", "[cli]") {
  Fixture fx;
  const auto dir = fx.root / "site-nomogram";
  std::filesystem::create_directories(dir);
  const std::string base =
      fmt::format("nomogram {} --motion '{}' --motion-units gal --teq-step 0.1 --svg '{}'", fx.cli_data(),
                  test::source_path("data/records/kobe1995_jma_kobe_ns/kob.ns").string(), (dir / "n.svg").string());
  auto r = cli_in(base, dir);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK_THAT(r.err, Catch::Contains("s), level not given\n"));
  r = cli_in(base + " --level L1", dir);
  CHECK_THAT(r.err, Catch::Contains("s), level L1\n"));
}

// basis.vehicle_file names the car by a path below the edition's data root; a car outside it is
// refused before anything is computed (derive and vehicle-curve), and nothing is written.
TEST_CASE("derive and vehicle-curve refuse a vehicle file outside the edition's data root before computing", "[cli]") {
  Fixture fx;
  const auto dir = fx.root / "car-outside";
  std::filesystem::create_directories(dir / "provisions");
  const std::string car = test::source_path("vehicles/shinkansen-200-type.yaml").string();
  const std::string config = fmt::format("--vehicle multibody --vehicle-config '{{\"vehicle_file\": \"{}\"}}'", car);
  for (const std::string& cmd :
       {fmt::format("derive --motions '{}' {} --out provisions/x.yaml --teq-min 0.5 --teq-max 1.0 --teq-step 0.25",
                    test::source_path("motion_sets/paper11.yaml").string(), config),
        fmt::format("vehicle-curve --vehicle-config '{{\"vehicle_file\": \"{}\"}}' --edition-out provisions/x.yaml "
                    "--like '{}' --out x-curve --teq-min 0.5 --teq-max 1.0 --teq-step 0.25",
                    car, test::source_path("provisions/rtri-1999-si-sinusoid.yaml").string())}) {
    const auto r = cli_in(cmd, dir, dir);
    INFO(cmd << "\n" << r.err);
    CHECK(r.rc == 3);
    // (paths as the CLI shows them: the shipped data as <data>, the working folder as .)
    CHECK_THAT(r.err, Catch::Contains("the vehicle file <data>/vehicles/shinkansen-200-type.yaml does not lie below the "
                                      "data root . of the edition provisions/x.yaml") &&
                          Catch::Contains("(basis.vehicle_file)"));
    CHECK_FALSE(std::filesystem::exists(dir / "provisions/x.yaml"));
    CHECK_FALSE(std::filesystem::exists(dir / "x-curve.csv"));
  }
}

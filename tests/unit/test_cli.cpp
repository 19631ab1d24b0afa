// The runsafe command line as an engineer reads it: verdict lines that say "indicative", plain
// text (yes/no, no unit "1", plurals, display precision), scope, compare like with like.
#include <catch2/catch.hpp>

#include <algorithm>

#include "cli_run.hpp"
#include "report_fixture.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/summary.hpp"

using namespace runsafe;
using runsafe::test::Fixture;

namespace {
std::string line_starting(const std::string& text, const std::string& prefix) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto e = text.find('\n', pos);
    const std::string line = text.substr(pos, e == std::string::npos ? std::string::npos : e - pos);
    if (line.rfind(prefix, 0) == 0) return line;
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  return {};
}
}  // namespace

TEST_CASE("display numbers: significant digits, no exponent, no trailing zeros", "[cli]") {
  CHECK(display_number(113.05894277009945) == "113.1");
  CHECK(display_number(87.0742) == "87.07");
  CHECK(display_number(1.2984206891375338) == "1.298");
  CHECK(display_number(-25.9847) == "-25.98");
  CHECK(display_number(0.8) == "0.8");
  CHECK(display_number(1234.56) == "1235");
  CHECK(display_number(99.996) == "100");
  CHECK(display_number(0.0) == "0");
  CHECK(display_number(113.05894277009945, 6) == "113.059");
  CHECK(plural(1, "motion") == "1 motion");
  CHECK(plural(3, "motion") == "3 motions");
  CHECK(display_quantity({"pass", 0.0, "1"}) == "no");
  CHECK(display_quantity({"applicable", 1.0, "1"}) == "yes");
  CHECK(display_quantity({"utilisation", 1.29842, "1"}) == "1.298");
  CHECK(display_quantity({"SI_L", 87.0742, "cm/s"}) == "87.07 cm/s");
}

TEST_CASE("check: the verdict line says indicative in words, plain text throughout", "[cli]") {
  Fixture fx;
  const auto r = test::run(fmt::format("{} check {} --ground G3 --level L1 --teq 0.8", test::cli(), fx.cli_data()), false);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  const std::string verdict = line_starting(r.out, "verdict");
  CHECK_THAT(verdict, Catch::StartsWith(r.code == 0 ? "verdict   PASS — indicative: " : "verdict   FAIL — indicative: "));
  CHECK_THAT(verdict, Catch::Contains("limit derived by runsafe, not the printed standard"));
  CHECK_THAT(verdict, Catch::Contains("G3 L1 design spectrum is test data"));
  // No programmer-speak: booleans, unit "1", plurals, 17-digit numbers.
  CHECK(r.out.find(" 1 1\n") == std::string::npos);
  CHECK(r.out.find("applicable                   yes") != std::string::npos);
  CHECK(r.out.find(r.code == 0 ? "pass                         yes" : "pass                         no") != std::string::npos);
  CHECK(r.out.find("of 3 motions") != std::string::npos);
  CHECK(r.out.find("clause TBD") == std::string::npos);
  CHECK(r.out.find("clauses   not known") != std::string::npos);
  const std::string comparison = line_starting(r.out, "          SI = ");
  REQUIRE(!comparison.empty());
  CHECK(comparison.size() < 60);  // "SI = 113.1 cm/s > SI_L = 87.07 cm/s", not 17 digits
  // --precision changes the display, not the trace.
  const auto r6 = test::run(fmt::format("{} check {} --ground G3 --teq 0.8 --precision 6", test::cli(), fx.cli_data()), false);
  CHECK(line_starting(r6.out, "limit").size() > line_starting(r.out, "limit").size());
}

TEST_CASE("check at a level outside the edition's scope is not applicable, with the reason", "[cli]") {
  Fixture fx;
  const auto r = test::run(fmt::format("{} check {} --ground G3 --level L2-II --teq 0.8", test::cli(), fx.cli_data()));
  INFO(r.out);
  CHECK(r.code == 2);
  CHECK(r.out.find("NOT APPLICABLE") != std::string::npos);
  CHECK(r.out.find("level L2-II is outside the scope of rtri-2006-si-design-multibody, which applies to L1 only") !=
        std::string::npos);
}

TEST_CASE("compare: each row states its basis and data status, unlike rows get a note", "[cli]") {
  Fixture fx;
  const auto r = test::run(fmt::format("{} compare {} --ground G3 --teq 0.8 --all", test::cli(), fx.cli_data()), false);
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK(r.out.find("index study of 2006") != std::string::npos);
  CHECK(r.out.find("data: derived") != std::string::npos);
  CHECK(r.out.find("data: reconstructed") != std::string::npos);
  CHECK(r.out.find("criterion: the vehicle model's governing criterion") != std::string::npos);
  CHECK(r.out.find("note: the rows differ in index, vehicle model, vehicle criterion") != std::string::npos);
  CHECK(r.out.find("indicative") != std::string::npos);
}

TEST_CASE("verify: the first line states the root cause in words", "[cli]") {
  Fixture fx;
  const auto trace = fx.root / "t.json";
  auto r = test::run(fmt::format("{} check {} --ground G3 --teq 0.8 --json '{}' -q", test::cli(), fx.cli_data(),
                                 trace.string()));
  REQUIRE((r.code == 0 || r.code == 1));
  std::string text = test::read_file(trace);
  const auto at = text.find("\"teq_s\": 0.8");
  REQUIRE(at != std::string::npos);
  text.replace(at, 12, "\"teq_s\": 0.85");
  test::write_file(fx.root / "edited.json", text);
  r = test::run(fmt::format("{} verify '{}' {}", test::cli(), (fx.root / "edited.json").string(), fx.cli_data()), false);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::StartsWith("NOT reproduced: the trace itself was edited: its request hash does not "
                                      "match its request\n"));
  CHECK(r.out.find("ulp") == std::string::npos);
  CHECK(r.out.find("steps[") == std::string::npos);
  r = test::run(fmt::format("{} verify '{}' {} --detail", test::cli(), (fx.root / "edited.json").string(), fx.cli_data()),
                false);
  CHECK(r.out.find("units in the last place") != std::string::npos);
}

TEST_CASE("editions import: a digitised curve becomes an edition with status digitised", "[cli]") {
  Fixture fx;
  const auto dir = fx.root / "imported";
  std::filesystem::create_directories(dir);
  test::write_file(fx.root / "curve.csv", "T_eq_s,SI_L_cm_s\n0.1,40\n0.5,60\n1.0,90\n2.5,200\n");
  const std::string common = fmt::format(
      "--id my-si --title 'Digitised SI_L (test)' --document 'Displacement Limits (2006)' --year 2006 "
      "--figure 'Fig. X (test)' --method 'manual points on a 300 dpi scan (test)' --error '2 cm/s (test)' "
      "--levels-source 'test' --builtin-plugins");
  auto r = test::run(fmt::format("{} editions import '{}' --out '{}' {}", test::cli(), (fx.root / "curve.csv").string(),
                                 (dir / "my-si.yaml").string(), common));
  INFO(r.out);
  REQUIRE(r.code == 0);
  const Edition e = load_edition(dir / "my-si.yaml");
  CHECK(e.status == DataStatus::digitised);
  CHECK(e.levels == std::vector<std::string>{"L1"});
  CHECK(std::any_of(e.provenance.begin(), e.provenance.end(),
                    [](const auto& kv) { return kv.first == "figure" && kv.second == "Fig. X (test)"; }));
  // Validated like any other edition: a decreasing T_eq is refused with file and line, nothing written.
  test::write_file(fx.root / "bad.csv", "0.1,40\n0.5,60\n0.4,90\n");
  r = test::run(fmt::format("{} editions import '{}' --out '{}' {}", test::cli(), (fx.root / "bad.csv").string(),
                            (dir / "bad.yaml").string(), common));
  CHECK(r.code == 3);
  CHECK(r.out.find("bad.csv:3: T_eq must increase strictly") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "bad.yaml"));
  // A check on it: the limit is no longer a reason to be indicative (the fixture's spectra still are).
  r = test::run(fmt::format("{} check --builtin-plugins --provisions '{}' --ground-dir '{}' --edition my-si --ground G3 "
                            "--teq 0.8",
                            test::cli(), dir.string(), fx.ground.string()),
                false);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  CHECK(r.out.find("data      limit: digitised") != std::string::npos);
  CHECK(r.out.find("limit derived") == std::string::npos);
  CHECK(r.out.find("indicative: G3 L1 design spectrum is test data") != std::string::npos);
}

TEST_CASE("a record without a unit is refused, naming the choices, the CLI adds its option", "[cli]") {
  Fixture fx;
  test::write_file(fx.root / "mps2.txt", "0 0.1\n0.01 3.1\n0.02 -2.0\n0.03 0.5\n");
  const auto r = test::run(fmt::format("{} check {} --teq 0.8 --motion '{}'", test::cli(), fx.cli_data(),
                                       (fx.root / "mps2.txt").string()));
  INFO(r.out);
  CHECK(r.code == 3);
  CHECK(r.out.find("the file states no unit of its values") != std::string::npos);
  CHECK(r.out.find("gal, m/s2 or g") != std::string::npos);
  CHECK(r.out.find("hint: give the record's unit with --motion-units") != std::string::npos);
  CHECK(r.out.find("verdict") == std::string::npos);  // no verdict at all
}

TEST_CASE("one spelling: --ground-dir for grounds and motions too, kernel messages name no option", "[cli]") {
  Fixture fx;
  auto r = test::run(fmt::format("{} grounds list --ground-dir '{}'", test::cli(), fx.ground.string()));
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK(r.out.find("G3") != std::string::npos);
  r = test::run(fmt::format("{} grounds --ground-dir '{}' show G1", test::cli(), fx.ground.string()));
  CHECK(r.code == 0);
  r = test::run(fmt::format("{} grounds --grounds '{}' list", test::cli(), fx.ground.string()));
  CHECK(r.code == 64);
  r = test::run(fmt::format("{} check {} --ground G9 --teq 0.8", test::cli(), fx.cli_data()));
  CHECK(r.code == 3);
  CHECK(r.out.find("--grounds") == std::string::npos);
}

TEST_CASE("an error verdict is said once, on stderr, and stdout keeps the trace summary", "[cli]") {
  Fixture fx;
  const auto dir = std::filesystem::path(RUNSAFE_BINARY_DIR) / "tests" / "cli_error_once";
  std::filesystem::create_directories(dir);
  const auto r = runsafe::test::run_cli_command(fmt::format("check {} --ground G9 --teq 0.8", fx.cli_data()),
                                                dir / "stderr.txt");
  INFO(r.out << "\n---\n" << r.err);
  CHECK(r.rc == 3);
  const std::string msg = "unknown ground class 'G9'";
  CHECK(r.err.find(msg) != std::string::npos);
  CHECK(r.err.find(msg, r.err.find(msg) + 1) == std::string::npos);  // once
  CHECK(r.out.find(msg) == std::string::npos);
  CHECK(r.out.find("verdict   ERROR") != std::string::npos);
  CHECK(r.out.find("the error is on stderr") != std::string::npos);
  // An unknown class is the request's error: no limit looked up, no step of a check that could
  // not be made (review 2026-12-24 R-m9); the edition's title stays on its line.
  CHECK(r.out.find("      SI_L ") == std::string::npos);
  CHECK(r.out.find("3. limit") == std::string::npos);
  CHECK(r.out.find("trace     0 steps") != std::string::npos);
  CHECK(r.out.find("ground class G9, level L1") != std::string::npos);
}

TEST_CASE("an error verdict's summary names only what the request resolved", "[cli]") {
  Fixture fx;
  // An unknown edition has no title: its id alone, not "nosuch — ".
  auto r = test::run(fmt::format("{} check {} --ground G3 --teq 0.8 --edition nosuch", test::cli(), fx.cli_data()),
                     false);
  INFO(r.out);
  CHECK(r.code == 3);
  CHECK(r.out.find("edition   nosuch\n") == 0);
  // A request refused before it was read (a control character in an id): no empty edition,
  // class or level, and the T_eq given.
  r = test::run(fmt::format("{} check {} --ground \"$(printf 'G3\\001')\" --teq 0.8", test::cli(), fx.cli_data()), false);
  INFO(r.out);
  CHECK(r.code == 3);
  CHECK(r.out.find("edition") == std::string::npos);
  CHECK(r.out.find("structure T_eq = 0.8 s\n") != std::string::npos);
  CHECK(r.out.find("ground class ,") == std::string::npos);
}

TEST_CASE("check shows every motion it used: PGA, dt, duration, samples, unit and its origin", "[cli]") {
  Fixture fx;
  const auto g = test::run(fmt::format("{} check {} --ground G3 --teq 0.8", test::cli(), fx.cli_data()), false);
  INFO(g.out);
  const std::string first = line_starting(g.out, "motion    ");
  CHECK_THAT(first, Catch::Contains("PGA ") && Catch::Contains(" gal, dt ") && Catch::Contains("samples)") &&
                        Catch::Contains("read in gal (stated in the file)"));
  // A record in m/s2 declared as gal: 100 times too weak, and the output says so next to the verdict.
  std::string rec;
  for (int i = 0; i < 2000; ++i) rec += fmt::format("{} {}\n", i * 0.01, 3.0 * std::sin(0.05 * i));
  test::write_file(fx.root / "mps2.txt", rec);
  const auto r = test::run(fmt::format("{} check {} --teq 0.8 --motion '{}' --motion-units gal", test::cli(),
                                       fx.cli_data(), (fx.root / "mps2.txt").string()), false);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  CHECK_THAT(line_starting(r.out, "motion    "), Catch::Contains("PGA 3 gal") && Catch::Contains("2000 samples") &&
                                                     Catch::Contains("read in gal (given by the user)"));
  CHECK(r.out.find("warning: PGA 3 gal of mps2.txt is outside the plausible range") != std::string::npos);
}

namespace {
// The number after `"key": ` at the first occurrence of `key` in `json` (round-trip precision).
double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::stod(json.substr(at + key.size() + 4));
}
// A two-column plain-text record (time s, acceleration gal) of a synthetic motion; read with
// --motion-units gal.
std::string fixture_record(const Fixture& fx, int k) {
  const Motion m = test::synthetic_motion(120.0 + 40.0 * k, 0.7 + 0.3 * k);
  std::string text;
  const auto s = m.samples();
  for (std::size_t i = 0; i < s.size(); ++i) text += fmt::format("{} {}\n", static_cast<double>(i) * m.dt(), s[i] * 100.0);
  const auto file = fx.root / fmt::format("G3-L1-{}.csv", k);
  test::write_file(file, text);
  return file.string();
}
// The options of one record: the file and its unit.
std::string mo(const std::string& file) { return fmt::format("--motion '{}' --motion-units gal", file); }
}  // namespace

TEST_CASE("check --motion is repeatable: a set of site records combined by max or --combine mean, traced and replayed",
          "[cli][motions]") {
  Fixture fx;
  const std::string a = fixture_record(fx, 1), b = fixture_record(fx, 2);
  auto check = [&](const std::string& motions, const std::string& json, bool merge = false) {
    return test::run(fmt::format("{} check {} --teq 0.8 --level L1 --ground G3 {} --json '{}'", test::cli(),
                                 fx.cli_data(), motions, (fx.root / json).string()),
                     merge);
  };
  const auto ra = check(mo(a), "a.json");
  const auto rb = check(mo(b), "b.json");
  REQUIRE((ra.code == 0 || ra.code == 1));
  REQUIRE((rb.code == 0 || rb.code == 1));
  const double sa = json_number(test::read_file(fx.root / "a.json"), "response");
  const double sb = json_number(test::read_file(fx.root / "b.json"), "response");
  // A one-motion trace is what it was before sets existed (no new request fields).
  CHECK(test::read_file(fx.root / "a.json").find("more_motions") == std::string::npos);

  const auto rmax = check(mo(a) + " " + mo(b), "max.json");
  INFO(rmax.out);
  REQUIRE((rmax.code == 0 || rmax.code == 1));
  const std::string tmax = test::read_file(fx.root / "max.json");
  const double both[] = {sa, sb};
  CHECK(json_number(tmax, "response") == combine(both, Combination::max));
  CHECK(rmax.out.find("(max of 2 motions)") != std::string::npos);
  CHECK(rmax.out.find("user motions G3-L1-1.csv, G3-L1-2.csv, level L1, site ground class G3") != std::string::npos);
  // Every motion of the set is shown and traced with what it was.
  CHECK(rmax.out.find("motion    G3-L1-1.csv: PGA ") != std::string::npos);
  CHECK(rmax.out.find("motion    G3-L1-2.csv: PGA ") != std::string::npos);
  CHECK(tmax.find("\"more_motions\"") != std::string::npos);
  CHECK(tmax.find("\"ground_class\": \"G3\"") != std::string::npos);
  CHECK(tmax.find("\"level\": \"L1\"") != std::string::npos);

  const auto rmean = check(mo(a) + " " + mo(b) + " --combine mean", "mean.json");
  REQUIRE((rmean.code == 0 || rmean.code == 1));
  const std::string tmean = test::read_file(fx.root / "mean.json");
  CHECK(json_number(tmean, "response") == combine(both, Combination::mean));
  CHECK(tmean.find("\"combination\": \"mean\"") != std::string::npos);
  CHECK(rmean.out.find("(mean of 2 motions)") != std::string::npos);

  // verify and report replay the set, whatever order the records are given in.
  auto r = test::run(fmt::format("{} verify '{}' {} {} {}", test::cli(),
                                 (fx.root / "mean.json").string(), fx.cli_data(), mo(b), mo(a)));
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("reproduced: "));
  r = test::run(fmt::format("{} verify '{}' {} {}", test::cli(), (fx.root / "mean.json").string(),
                            fx.cli_data(), mo(a)));
  CHECK(r.code == 3);
  CHECK(r.out.find("no given motion has the samples of G3-L1-2.csv") != std::string::npos);
  r = test::run(fmt::format("{} report '{}' {} {} {} --html '{}' --no-figure", test::cli(),
                            (fx.root / "mean.json").string(), fx.cli_data(), mo(a), mo(b), (fx.root / "mean.html").string()));
  CHECK(r.code == 0);
  CHECK(r.out.find("replay reproduced") != std::string::npos);
  // --combine is for a set of site records only.
  r = test::run(fmt::format("{} check {} --teq 0.8 --ground G3 --combine mean", test::cli(), fx.cli_data()));
  CHECK(r.code == 3);
  CHECK(r.out.find("the design motions of a ground class are combined by the edition's rule") != std::string::npos);
}

TEST_CASE("compare and nomogram take --motion: the site records' own response, not the classes'", "[cli][motions]") {
  Fixture fx;
  const std::string a = fixture_record(fx, 1), b = fixture_record(fx, 3);
  auto r = test::run(fmt::format("{} compare {} --teq 0.8 {} {}", test::cli(), fx.cli_data(), mo(a), mo(b)),
                     false);
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("T_eq = 0.8 s, site records G3-L1-1.csv, G3-L1-3.csv (combined by each "
                                      "edition's rule), level not given"));
  CHECK(r.out.find("rtri-2006-si-envelope") != std::string::npos);
  // The nomogram's site curve at T_eq 0.8 is the check's response there, to the last bit.
  const auto one = test::run(fmt::format("{} check {} --teq 0.8 {} --json '{}'", test::cli(), fx.cli_data(),
                                         mo(a), (fx.root / "one.json").string()));
  REQUIRE((one.code == 0 || one.code == 1));
  const double si = json_number(test::read_file(fx.root / "one.json"), "response");
  r = test::run(fmt::format("{} nomogram {} --editions rtri-2006-si-envelope {} --teq-min 0.5 --teq-max 1.0 "
                            "--teq-step 0.1 --csv '{}' --svg '{}' -q",
                            test::cli(), fx.cli_data(), mo(a), (fx.root / "n.csv").string(), (fx.root / "n.svg").string()));
  INFO(r.out);
  REQUIRE(r.code == 0);
  const std::string csv = test::read_file(fx.root / "n.csv");
  CHECK(csv.find(fmt::format("SI,rtri-2006-si-envelope,site,,max,0.8,{},cm/s\n", si)) != std::string::npos);
  CHECK(csv.find(",G1,") == std::string::npos);  // no class curve drawn as if it were the user's
  CHECK(csv.find(",G3,") == std::string::npos);
  const std::string svg = test::read_file(fx.root / "n.svg");
  CHECK(svg.find("site record G3-L1-1.csv") != std::string::npos);
  CHECK(svg.find("response to the ground class") == std::string::npos);  // the design-motion subtitle
  CHECK(svg.find("Crest SDOF response to the site record given, not a ground class") != std::string::npos);
}

TEST_CASE("the report of a site record draws the record's own curve over T_eq and names it a site record",
          "[cli][motions]") {
  Fixture fx;
  const std::string a = fixture_record(fx, 2);
  auto r = test::run(fmt::format("{} check {} --teq 0.8 --level L1 {} --json '{}'", test::cli(),
                                 fx.cli_data(), mo(a), (fx.root / "t.json").string()));
  REQUIRE((r.code == 0 || r.code == 1));
  r = test::run(fmt::format("{} report '{}' {} {} --html '{}' --threads 1", test::cli(),
                            (fx.root / "t.json").string(), fx.cli_data(), mo(a), (fx.root / "r.html").string()));
  INFO(r.out);
  REQUIRE(r.code == 0);
  const std::string html = test::read_file(fx.root / "r.html");
  CHECK(html.find("site record G3-L1-2.csv") != std::string::npos);      // the record's own curve
  CHECK(html.find("this check (site record)") != std::string::npos);
  CHECK(html.find("G1 L1: max of") == std::string::npos);                // no class curve
  CHECK(html.find("G3 L1: max of") == std::string::npos);
  CHECK(html.find("Site records") != std::string::npos);
  CHECK(html.find("Design motions") == std::string::npos);
  CHECK(html.find("Combination of design motions") == std::string::npos);
}

TEST_CASE("lang ja: the indicative reasons and the verdict summary in the standard's terms", "[cli][ja]") {
  Fixture fx;
  auto r = test::run(fmt::format("{} check {} --ground G3 --level L1 --teq 0.8 --lang ja", test::cli(), fx.cli_data()),
                     false);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  const std::string verdict = line_starting(r.out, "照査結果");
  CHECK_THAT(verdict, Catch::Contains("参考値"));
  CHECK_THAT(verdict, Catch::Contains("限界SIは runsafe が導出した値で、設計標準の原典値ではない"));
  CHECK_THAT(verdict, Catch::Contains("地盤種別 G3 の L1 設計スペクトルは試験用データ"));
  CHECK(verdict.find("derived") == std::string::npos);
  CHECK(verdict.find("test data") == std::string::npos);
  CHECK(r.out.find("等価固有周期") != std::string::npos);
  CHECK(r.out.find("応答SI") != std::string::npos);
  CHECK(r.out.find("限界SI") != std::string::npos);
  CHECK(r.out.find("走行安全性の照査") != std::string::npos);
  CHECK(r.out.find("データの状態      限界SI: runsafe による導出") != std::string::npos);
  // Not applicable: the reason in Japanese too.
  r = test::run(fmt::format("{} check {} --ground G3 --level L2-II --teq 0.8 --lang ja", test::cli(), fx.cli_data()),
                false);
  CHECK(r.code == 2);
  CHECK(r.out.find("地震動レベル L2-II は rtri-2006-si-design-multibody の適用範囲外") != std::string::npos);
  CHECK(r.out.find("outside the scope") == std::string::npos);
  // Warnings too: a short record's duration warning, and the level that was not given.
  std::string rec;
  for (int i = 0; i < 300; ++i) rec += fmt::format("{} {}\n", i * 0.01, 150.0 * std::sin(0.1 * i));
  test::write_file(fx.root / "short.txt", rec);
  r = test::run(fmt::format("{} check {} --teq 0.8 {} --lang ja", test::cli(), fx.cli_data(),
                            mo((fx.root / "short.txt").string())),
                false);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  CHECK(r.out.find("記録の継続時間 2.99 s は構造物の周期の 5 倍（T_eq = 0.8 s で 4 s）より短い") != std::string::npos);
  CHECK(r.out.find("観測記録の地震動レベルが与えられていない") != std::string::npos);
  CHECK(r.out.find("(英語)") == std::string::npos);
  // The report in Japanese carries the same words on its badge.
  r = test::run(fmt::format("{} check {} --ground G3 --level L1 --teq 0.8 --json '{}' -q", test::cli(), fx.cli_data(),
                            (fx.root / "t.json").string()));
  r = test::run(fmt::format("{} report '{}' {} --lang ja --no-figure --html '{}'", test::cli(),
                            (fx.root / "t.json").string(), fx.cli_data(), (fx.root / "r.html").string()));
  REQUIRE(r.code == 0);
  const std::string html = test::read_file(fx.root / "r.html");
  CHECK(html.find("限界SIは runsafe が導出した値") != std::string::npos);
  CHECK(html.find("limit derived by runsafe") == std::string::npos);
}

TEST_CASE("an implausible PGA is flagged in the output, the trace and the report", "[cli][motions]") {
  Fixture fx;
  std::string rec;
  for (int i = 0; i < 2000; ++i) rec += fmt::format("{} {}\n", i * 0.01, 3.0 * std::sin(0.05 * i));
  test::write_file(fx.root / "mps2.txt", rec);
  const std::string m = mo((fx.root / "mps2.txt").string());
  auto r = test::run(fmt::format("{} check {} --teq 0.8 --level L1 {} --json '{}'", test::cli(), fx.cli_data(), m,
                                 (fx.root / "t.json").string()));
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 1));
  CHECK(r.out.find("warning: PGA 3 gal of mps2.txt is outside the plausible range") != std::string::npos);
  CHECK(test::read_file(fx.root / "t.json").find("PGA 3 gal of mps2.txt is outside the plausible range") !=
        std::string::npos);
  r = test::run(fmt::format("{} report '{}' {} {} --html '{}' --no-figure", test::cli(), (fx.root / "t.json").string(),
                            fx.cli_data(), m, (fx.root / "r.html").string()));
  REQUIRE(r.code == 0);
  CHECK(test::read_file(fx.root / "r.html").find("warning: PGA 3 gal of mps2.txt is outside the plausible range") !=
        std::string::npos);
}

TEST_CASE("check dlopens only the plugin module its edition needs, `plugins` still lists every one", "[cli]") {
  Fixture fx;
  // glibc's loader names every library it maps (LD_DEBUG=files, on stderr).
  const std::string data = fmt::format("--provisions '{}' --ground-dir '{}'", fx.provisions.string(), fx.ground.string());
  const auto r = test::run(fmt::format("LD_DEBUG=files {} check {} --edition rtri-2006-si-envelope --ground G3 "
                                       "--level L1 --teq 0.8 -q",
                                       test::cli(), data));
  INFO(r.out.substr(0, 4000));
  REQUIRE((r.code == 0 || r.code == 1));
  REQUIRE(r.out.find("file=") != std::string::npos);  // the loader reported its files
  CHECK(r.out.find("runsafe_provision_si_envelope.so") != std::string::npos);
  CHECK(r.out.find("runsafe_vehicle_") == std::string::npos);     // not needed for a check
  CHECK(r.out.find("runsafe_provision_sinusoid.so") == std::string::npos);  // after si_envelope in the search order
  const auto p = test::run(fmt::format("{} plugins {}", test::cli(), data));
  CHECK(p.out.find("rigid-rocking") != std::string::npos);
  CHECK(p.out.find("sinusoid") != std::string::npos);
}

// The message catalogue and the Japanese edition titles (runsafe/messages.hpp, issue 22): every
// English template is the text the engine really writes (made here by the engine's own functions,
// recognised, and rebuilt from its arguments to the byte), each has its Japanese text, a text the
// catalogue does not know stays English and says so; the shipped editions have Japanese titles in
// the translations file, a missing one falls back visibly, and a malformed file is refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "../report_fixture.hpp"
#include "runsafe/data_status.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/motion.hpp"
#include "runsafe/plain_text.hpp"
#include "runsafe/plausibility.hpp"

using namespace runsafe;
using runsafe::test::Fixture;

namespace {

// Recognises `text` as message `id` and rebuilds it from the arguments read back.
void check_message(const std::string& text, const std::string& id, std::set<std::string>& seen) {
  INFO(text);
  const auto m = recognise_message(text);
  REQUIRE(m);
  CHECK(m->id == id);
  CHECK(message_text(m->id, m->args, Language::en, {{"index", "SI"}}) == text);
  const std::string ja = translate_message(text, Language::ja, {{"index", "SI"}});
  INFO(ja);
  CHECK(ja.rfind("(英語)", 0) == std::string::npos);
  CHECK(ja != text);
  seen.insert(m->id);
}

}  // namespace

TEST_CASE("message catalogue: every English template is the engine's own text, with a Japanese text",
          "[report][messages]") {
  std::set<std::string> seen;
  // The PGA plausibility warning (a motion of 5000 gal, unit stated by the caller).
  Motion big(std::vector<double>(200, 0.0), 0.01, AccelUnit::gal);
  {
    std::vector<double> a(200, 0.0);
    a[50] = 5000.0;
    big = Motion(a, 0.01, AccelUnit::gal);
  }
  const std::string pga = pga_plausibility_warning(big, "site.csv");
  REQUIRE_FALSE(pga.empty());
  check_message(pga, "warning.pga_range", seen);
  CHECK_THAT(translate_message(pga, Language::ja), Catch::Contains("site.csv の最大加速度"));
  // The time-scale and duration warnings.
  check_message(record_time_scale_warnings(0.5 * (kMinMeanPeriodErrorS + kMinMeanPeriodWarnS), 0.01, "r").at(0),
                "warning.mean_period_short", seen);
  check_message(record_time_scale_warnings(kMaxMeanPeriodWarnS + 1.0, 0.02, "r").at(0), "warning.mean_period_long",
                seen);
  check_message(record_time_scale_warnings(RecordTimeScale{0.3, 2.0}, 0.01, "r").at(0), "warning.time_scale_product",
                seen);
  const auto dur = record_duration_warnings(1.5, 1.0, 2.5);
  REQUIRE(dur.size() == 2);
  check_message(dur[0], "warning.duration_band", seen);
  check_message(dur[1], "warning.duration_periods", seen);
  // A motion's warning within a set keeps its label.
  CHECK(translate_message("G3-L1-2: " + dur[0], Language::ja).rfind("G3-L1-2：記録の継続時間 1.5 s", 0) == 0);
  // The indicative reasons of every data status that is not the printed standard's.
  for (const DataStatus s : {DataStatus::transcribed_unverified, DataStatus::reconstructed, DataStatus::derived,
                             DataStatus::fixture}) {
    check_message(limit_status_reason(s), "reason.limit." + std::string(to_string(s)), seen);
    check_message(spectrum_status_reason(s, "G3", "L2-I"), "reason.spectrum." + std::string(to_string(s)), seen);
  }
  CHECK(translate_message(limit_status_reason(DataStatus::derived), Language::ja, {{"index", "PV"}}) ==
        "限界PVは runsafe が導出した値で、設計標準の原典値ではない");
  // The engine's not-applicable messages and the unknown-level warning, from real assessments.
  Fixture fx;
  Engine engine(fx.options());
  check_message(engine.assess(test::request("", "G3", "L1", 5.0)).message, "na.teq_range", seen);
  // The shipped classes have L2 motions; the default edition applies to L1 only.
  EngineOptions shipped = fx.options();
  shipped.ground_dir = test::source_path("ground_classes");
  Engine engine2(shipped);
  const Verdict l2 = engine2.assess(test::request("", "G3", "L2-II", 0.8));
  REQUIRE(l2.status == VerdictStatus::not_applicable);
  check_message(l2.message, "na.level_scope", seen);
  AssessmentRequest user;
  user.teq_s = 0.8;
  user.motion = Motion(std::vector<double>(4000, 0.0), 0.01, AccelUnit::gal);
  {
    std::vector<double> a(4000);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = 150.0 * std::sin(0.05 * static_cast<double>(i));
    user.motion = Motion(a, 0.01, AccelUnit::gal);
  }
  const Verdict uv = engine.assess(user);
  bool level_warning = false;
  for (const auto& s : uv.trace.steps)
    for (const auto& w : s.warnings)
      if (w.rfind("the seismic level", 0) == 0) {
        check_message(w, "warning.level_unknown", seen);
        level_warning = true;
      }
  CHECK(level_warning);
  // Every message of the catalogue that the engine writes into traces was made here.
  for (const auto& id : message_ids()) {
    // The summary's words (verdict_word, verdict_headline); errors, strict and plugin texts: the
    // test case below; the CLI's hints: test_cli.
    if (id.rfind("warning.", 0) != 0 && id.rfind("reason.", 0) != 0 && id.rfind("na.", 0) != 0) continue;
    INFO(id);
    CHECK(seen.count(id) == 1);
  }
}

TEST_CASE("message catalogue: the verdict words and an unknown text", "[report][messages]") {
  CHECK(verdict_word("fail", Language::ja) == "不合格");
  CHECK(verdict_word("pass", Language::en) == "PASS");
  CHECK(message_text("verdict.indicative", {{"verdict", "FAIL"}, {"reasons", "x"}}) == "FAIL — indicative: x");
  CHECK(translate_message("a sentence of a newer engine", Language::ja) == "(英語) a sentence of a newer engine");
  CHECK(translate_message("a sentence of a newer engine", Language::en) == "a sentence of a newer engine");
  CHECK_THROWS_AS(message_text("no.such.id", {}), Error);
  CHECK_THROWS_AS(message_text("warning.duration_band", {{"duration", "1"}}), Error);  // "band" not given
}

TEST_CASE("message catalogue: user data in an argument is shown as written, not translated", "[report][messages]") {
  // A motion labelled "record" or "device", an edition or file named like a catalogue word or text:
  // their names are data and stay as the user wrote them under ja.
  std::vector<double> a(200, 0.0);
  a[50] = 5000.0;
  const Motion big(a, 0.01, AccelUnit::gal);
  for (const std::string label : {"record", "device", "PASS", "time"}) {
    INFO(label);
    const std::string ja = translate_message(pga_plausibility_warning(big, label), Language::ja);
    CHECK_THAT(ja, Catch::StartsWith(label + " の最大加速度"));
    CHECK(message_text("check.motion.record", {{"label", label}, {"description", "x"}}, Language::ja) ==
          "観測記録  " + label + ": x");
    CHECK(message_text("check.edition", {{"edition", label}}, Language::ja) == "走行安全性の照査  " + label);
  }
  // A file named like a whole catalogue text is a name too.
  CHECK(message_text("check.motion.record_file", {{"label", "a"}, {"file", "FAIL"}, {"description", "x"}},
                     Language::ja) == "観測記録  a（FAIL）: x");
  // runsafe's own words and messages in an argument are still translated: the motion without a
  // label ("the motion"), a verdict, a quoted warning.
  CHECK_THAT(translate_message(pga_plausibility_warning(big), Language::ja), Catch::StartsWith("地震動 の最大加速度"));
  const std::string strict = message_text(
      "strict.one", {{"verdict", "pass"}, {"message", "m"}, {"warning", pga_plausibility_warning(big, "record")}},
      Language::ja);
  CHECK_THAT(strict, Catch::StartsWith("strict：合格（m）"));
  CHECK_THAT(strict, Catch::Contains("record の最大加速度"));
}

TEST_CASE("edition titles in Japanese: every shipped edition has one, a missing one falls back visibly",
          "[report][messages]") {
  const auto provisions = test::source_path("provisions");
  const EditionCatalog cat = EditionCatalog::load(provisions);
  for (const auto& e : cat.editions()) {
    INFO(e.id);
    const std::string ja = edition_title(e.id, e.title, Language::ja, provisions);
    CHECK(ja != e.title);
    CHECK(ja.find("（和訳なし）") == std::string::npos);
    CHECK(ja.find("（runsafe による訳）") != std::string::npos);  // no published title as the source
    CHECK(edition_title(e.id, e.title, Language::en, provisions) == e.title);
  }
  const auto dir = test::temp_dir("titles");
  std::filesystem::create_directories(dir / "translations");
  test::write_file(dir / "translations" / "ja.yaml",
                   "schema: runsafe-translations/1\nlanguage: ja\neditions:\n  a:\n    title: \"限界SI A\"\n"
                   "    source: \"RTRI (2006), printed title\"\n");
  CHECK(edition_title("a", "A", Language::ja, dir) == "限界SI A");                 // a sourced title: no label
  CHECK(edition_title("b", "Limit B", Language::ja, dir) == "Limit B（和訳なし）");  // no entry
  const auto bad = test::temp_dir("titles-bad");
  std::filesystem::create_directories(bad / "translations");
  test::write_file(bad / "translations" / "ja.yaml",
                   "schema: runsafe-translations/1\nlanguage: ja\neditions:\n  a:\n    title: \"x\"\n");
  try {
    (void)edition_title("a", "A", Language::ja, bad);
    FAIL("a translations entry without its source was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("ja.yaml") && Catch::Contains("editions.a.source"));
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(bad);
}

TEST_CASE("the Japanese report and summary show the Japanese title and no English engine sentence",
          "[report][messages]") {
  Fixture fx;
  const auto trace = fx.root / "t.json", html = fx.root / "r.html";
  auto r = test::run(fmt::format("{} check {} --ground G3 --teq 0.8 --lang ja --json '{}'", test::cli(), fx.cli_data(),
                                 trace.string()),
                     false);
  INFO(r.out);
  REQUIRE(r.code <= 1);
  CHECK(r.out.find("（runsafe による訳）") != std::string::npos);
  CHECK(r.out.find("(英語)") == std::string::npos);
  const auto md = fx.root / "r.md";
  r = test::run(fmt::format("{} report '{}' --lang ja --no-figure --html '{}' --md '{}' -q {}", test::cli(), trace.string(),
                            html.string(), md.string(), fx.cli_data()));
  INFO(r.out);
  REQUIRE(r.code == 0);
  const std::string page = test::read_file(html);
  CHECK(page.find("（runsafe による訳）") != std::string::npos);
  CHECK(page.find("(英語)") == std::string::npos);
  // The data files' roles in Japanese too (the trace keeps "design-motion"; usability review
  // 2026-12-24 §4.2: the Japanese report was half translated).
  for (const char* role : {"版", "地盤種別", "設計地震動"})
    CHECK(page.find(fmt::format("<tr><td>{}</td>", role)) != std::string::npos);
  CHECK(page.find("<td>design-motion</td>") == std::string::npos);
  const std::string markdown = test::read_file(md);
  CHECK(markdown.find("| 設計地震動 | ") != std::string::npos);
  for (const char* role : {"| edition |", "| ground-class |", "| design-motion |"})
    CHECK(markdown.find(role) == std::string::npos);
  // The plugin row too (its name, version and file stay as the trace has them).
  CHECK(page.find("（種類 provision、指標 SI、ABI ") != std::string::npos);
  CHECK(markdown.find("（種類 provision、指標 SI、ABI ") != std::string::npos);
  CHECK(page.find("(kind ") == std::string::npos);
  CHECK(markdown.find("(kind ") == std::string::npos);
  CHECK(markdown.find("(built-in: no module file)") == std::string::npos);
  // The nomogram's notes name the edition by its Japanese title too.
  const auto svg = fx.root / "n.svg";
  r = test::run(fmt::format("{} nomogram {} --lang ja --ground G3 --teq-min 0.5 --teq-max 0.7 --teq-step 0.1 --svg '{}' -q",
                            test::cli(), fx.cli_data(), svg.string()));
  REQUIRE(r.code == 0);
  CHECK(test::read_file(svg).find("（runsafe による訳）") != std::string::npos);
  // The trace keeps the English reference texts.
  const std::string t = test::read_file(trace);
  CHECK(t.find("limit derived by runsafe, not the printed standard") != std::string::npos);
  CHECK(t.find("runsafe による訳") == std::string::npos);
}

namespace {

// `text` (an error with a location "file:line: " or an option "--x: " before it, or none) in
// Japanese through the catalogue: message `id`, rebuilt to the byte, and no "(英語)" fallback.
void check_error(const std::string& text, const std::string& id, std::set<std::string>& seen) {
  INFO(text);
  std::optional<RecognisedMessage> m = recognise_message(text);
  for (auto colon = text.find(": "); !m && colon != std::string::npos; colon = text.find(": ", colon + 2))
    m = recognise_message(text.substr(colon + 2));
  REQUIRE(m);
  CHECK(m->id == id);
  const std::string ja = translate_message(text, Language::ja, {{"index", "SI"}});
  INFO(ja);
  CHECK(ja.find("(英語) " + text) == std::string::npos);
  CHECK(ja.rfind("(英語)", 0) == std::string::npos);
  CHECK(ja != text);
  seen.insert(m->id);
}

// The message of the Error `f` throws.
template <class F>
std::string error_of(F&& f) {
  return test::thrown_message<Error>(f);
}

}  // namespace

TEST_CASE("message catalogue: the common input errors, strict verdicts and plugin texts have Japanese texts",
          "[report][messages]") {
  std::set<std::string> seen;
  Fixture fx;
  EngineOptions shipped = fx.options();
  shipped.ground_dir = test::source_path("ground_classes");
  Engine engine(shipped);
  // Unknown ground class, a class defined but not shipped, unknown level, unknown edition: the
  // engine's own error verdicts.
  check_error(engine.assess(test::request("", "G9", "L1", 0.8)).message, "error.unknown_ground_class", seen);
  check_error(engine.assess(test::request("", "G6", "L1", 0.8)).message, "error.ground_class_not_shipped", seen);
  check_error(engine.assess(test::request("", "G3", "L7", 0.8)).message, "error.unknown_level", seen);
  check_error(engine.assess(test::request("no-such-edition", "G3", "L1", 0.8)).message, "error.unknown_edition",
              seen);
  // A typo of an id: the nearest id (the CLI's rule for commands and options), in Japanese too.
  const std::string typo = engine.assess(test::request("rtri-2006-si-desgin-multibody", "G3", "L1", 0.8)).message;
  CHECK_THAT(typo, Catch::Contains("unknown edition 'rtri-2006-si-desgin-multibody' (did you mean "
                                   "rtri-2006-si-design-multibody? known: rtri-"));
  check_error(typo, "error.unknown_edition_near", seen);
  CHECK_THAT(translate_message(typo, Language::ja),
             Catch::Contains("基準の版 'rtri-2006-si-desgin-multibody' はない（rtri-2006-si-design-multibody の誤りではないか。"
                             "あるもの：rtri-"));
  // Several equally near ids: the English "a, b or c" of or_list is joined the Japanese way.
  CHECK_THAT(message_text("error.unknown_edition_near",
                          {{"id", "x"}, {"near", "a-1, a-2 or a-3"}, {"known", "a-1, a-2, a-3"}, {"dir", "provisions"}},
                          Language::ja),
             Catch::StartsWith("基準の版 'x' はない（a-1、a-2 または a-3 の誤りではないか。あるもの：a-1, a-2, a-3；"));
  // Records: no unit, format errors, a missing file (the kernel's readers).
  PlainTextOptions unit_needed;
  unit_needed.detect_unit = unit_needed.unit_required = true;
  check_error(error_of([&] { (void)parse_plain_text("0 1\n0.01 2\n", "r.txt", unit_needed); }), "error.no_unit", seen);
  check_error(error_of([&] { (void)parse_plain_text("time_s,acc\n0,1\n0.01,2\n", "r.csv", unit_needed); }),
              "error.no_unit_column", seen);
  PlainTextOptions gal;
  check_error(error_of([&] { (void)parse_plain_text("1\n2\n", "r.txt", gal); }), "error.dt_required", seen);
  check_error(error_of([&] { (void)parse_plain_text("0 1\n0.01 x\n", "r.txt", gal); }), "error.not_a_number", seen);
  check_error(error_of([&] { (void)parse_plain_text("0;1,5;2\n", "r.csv", gal); }), "error.decimal_commas", seen);
  check_error(error_of([&] { (void)parse_plain_text("0 1 2 3\n", "r.txt", gal); }), "error.columns_found", seen);
  check_error(error_of([&] { (void)parse_plain_text("t,a,b\n0,1,2\n", "r.csv", gal); }), "error.header_with_time",
              seen);
  check_error(error_of([&] { (void)parse_plain_text("0 1\n0.01 1 2\n", "r.txt", gal); }), "error.fields", seen);
  check_error(error_of([&] { (void)parse_plain_text("0 1\n0.01 1\n0.5 1\n", "r.txt", gal); }), "error.dt_not_uniform",
              seen);
  PlainTextOptions col5 = gal;
  col5.column = 4;
  check_error(error_of([&] { (void)parse_plain_text("0 1\n0.01 1\n", "r.txt", col5); }), "error.column_out_of_range",
              seen);
  check_error(error_of([&] { (void)read_plain_text(fx.root / "no-such-record.txt", gal); }),
              "error.cannot_open_record", seen);
  // strict: a pass that rests on a plausibility warning (a 10 gal record) is an error.
  AssessmentRequest weak;
  weak.teq_s = 0.8;
  weak.level = "L1";
  weak.strict = true;
  {
    std::vector<double> a(4000);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = 10.0 * std::sin(0.05 * static_cast<double>(i));
    weak.motion = Motion(a, 0.01, AccelUnit::gal);
  }
  const Verdict sv = engine.assess(weak);
  REQUIRE(sv.status == VerdictStatus::error);
  check_error(sv.message, "strict.one", seen);
  // The quoted warning is translated too.
  CHECK_THAT(translate_message(sv.message, Language::ja), Catch::Contains("最大加速度") && Catch::Contains("合格"));
  // A plugin's texts: the sinusoid reconstruction's vehicle assumptions (data text stays English, marked).
  const Verdict pv = engine.assess(test::request("rtri-1999-si-sinusoid", "G3", "L1", 0.8));
  bool plugin_warning = false;
  for (const auto& s : pv.trace.steps)
    for (const auto& w : s.warnings) {
      check_error(w, "plugin.vehicle_assumption", seen);
      CHECK_THAT(translate_message(w, Language::ja), Catch::StartsWith("車両パラメータ") && Catch::Contains("(英語) "));
      plugin_warning = true;
    }
  CHECK(plugin_warning);
  for (const auto& id : {"error.unknown_ground_class", "error.unknown_level", "error.unknown_edition", "error.no_unit",
                         "strict.one", "plugin.vehicle_assumption"})
    CHECK(seen.count(id) == 1);
}

TEST_CASE("check --lang ja: its errors and hints are Japanese on stderr, never the English fallback",
          "[report][messages]") {
  Fixture fx;
  const auto dir = test::temp_dir("ja-errors");
  test::write_file(dir / "nounit.txt", "0 1\n0.01 2\n0.02 1\n");
  const std::string cases[] = {
      "--ground G9 --teq 0.8",                                       // unknown class (+ hint)
      "--ground G3 --teq 0,8",                                       // malformed T_eq
      "--ground G3 --teq 0.8 --level L7",                            // unknown level
      "--edition no-such --ground G3 --teq 0.8",                     // unknown edition
      "--teq 0.8 --motion '" + (dir / "nounit.txt").string() + "'",  // record without unit (+ hint)
      "--teq 0.8 --motion '" + (dir / "missing.txt").string() + "'"  // missing file
  };
  for (const auto& c : cases) {
    const auto r = test::run(fmt::format("{} check {} {} --lang ja -q 2>&1 >/dev/null", test::cli(), fx.cli_data(), c),
                             false);
    INFO(c << "\n" << r.out);
    CHECK(r.code == 3);
    CHECK(r.out.find("runsafe: エラー: ") != std::string::npos);
    CHECK(r.out.find("(英語)") == std::string::npos);
    CHECK(r.out.find("error:") == std::string::npos);
  }
  // English stays English.
  const auto en = test::run(fmt::format("{} check {} --ground G9 --teq 0.8 -q 2>&1 >/dev/null", test::cli(), fx.cli_data()),
                            false);
  CHECK(en.out.find("runsafe: error: unknown ground class 'G9'") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("edition titles with --provisions DIR come from DIR's translations, never the shipped ones",
          "[report][messages]") {
  Fixture fx;
  const auto dir = test::temp_dir("user-provisions");
  const auto shipped = test::source_path("provisions");
  for (const auto& f : {"defaults.yaml", "rtri-2006-si-envelope.yaml", "rtri-2006-si-design-multibody.yaml"})
    std::filesystem::copy_file(shipped / f, dir / f);
  const auto check = [&](const std::string& extra) {
    return test::run(fmt::format("{} check --builtin-plugins --provisions '{}' --ground-dir '{}' --ground G3 --teq 0.8 "
                                 "--lang ja {}",
                                 test::cli(), dir.string(), fx.ground.string(), extra));
  };
  // No translations folder: the English title, marked; never the shipped translation.
  auto r = check("");
  INFO(r.out);
  CHECK(r.code <= 1);
  CHECK(r.out.find("（和訳なし）") != std::string::npos);
  CHECK(r.out.find("（runsafe による訳）") == std::string::npos);
  // DIR's own translations: its title for its edition, the mark for one it does not list.
  std::filesystem::create_directories(dir / "translations");
  test::write_file(dir / "translations" / "ja.yaml",
                   "schema: runsafe-translations/1\nlanguage: ja\neditions:\n  rtri-2006-si-envelope:\n"
                   "    title: \"事務所の訳題\"\n    source: \"our office\"\n");
  r = check("--edition rtri-2006-si-envelope");
  INFO(r.out);
  CHECK(r.out.find("rtri-2006-si-envelope — 事務所の訳題\n") != std::string::npos);
  r = check("--edition rtri-2006-si-design-multibody --json '" + (dir / "t.json").string() + "'");
  CHECK(r.out.find("（和訳なし）") != std::string::npos);
  // The report and the nomogram read the same folder.
  const auto html = dir / "r.html";
  r = test::run(fmt::format("{} report '{}' --lang ja --no-figure --html '{}' -q --builtin-plugins --provisions '{}' "
                            "--ground-dir '{}'",
                            test::cli(), (dir / "t.json").string(), html.string(), dir.string(), fx.ground.string()));
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(test::read_file(html).find("（和訳なし）") != std::string::npos);
  CHECK(test::read_file(html).find("（runsafe による訳）") == std::string::npos);
  // A malformed translations file is a located error; a link out of DIR is refused.
  test::write_file(dir / "translations" / "ja.yaml",
                   "schema: runsafe-translations/1\nlanguage: ja\neditions:\n  x:\n    title: \"a\"\n");
  r = check("");
  CHECK(r.code == 3);
  CHECK_THAT(r.out, Catch::Contains("ja.yaml:") && Catch::Contains("editions.x.source"));
  std::filesystem::remove(dir / "translations" / "ja.yaml");
  std::filesystem::create_symlink(shipped / "translations" / "ja.yaml", dir / "translations" / "ja.yaml");
  r = check("");
  CHECK(r.code == 3);
  CHECK(r.out.find("（runsafe による訳）") == std::string::npos);
  CHECK_THAT(r.out, Catch::Contains("'translations/ja.yaml' はディレクトリ ") && Catch::Contains("の外にある"));
  std::filesystem::remove_all(dir);
}

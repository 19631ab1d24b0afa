// The catalogue's data-file messages (kernel/src/report/messages_data.cpp, issue 22): the schema
// errors of the strict YAML loader and of the edition and ground-class readers, the path refusals
// of the confinement and the plugin binding failures are made here by the real loaders; each is
// recognised, rebuilt from its arguments to the byte (so the English text is the engine's own) and
// has a Japanese text that keeps the location and the field and never falls back to "(英語)".
#include <catch2/catch.hpp>

#include <set>

#include "../report_fixture.hpp"
#include "catalogue_row.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/response.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

// `text` is message `id` (after its location/field prefix, if any), its English template rebuilds
// that part to the byte, and its Japanese text is the catalogue's; returns the Japanese text.
std::string japanese_of(const std::string& text, const std::string& id, std::set<std::string>& seen) {
  INFO(text);
  const std::string part = test::rebuilt_row(text, id);
  const std::string ja = translate_message(text, Language::ja);
  INFO(ja);
  CHECK(ja.find("(英語) " + part) == std::string::npos);
  CHECK(ja.rfind("(英語)", 0) == std::string::npos);
  CHECK(ja != text);
  seen.insert(id);  // rebuilt_row checked that the text is row `id`
  return ja;
}

template <class F>
std::string error_of(F&& f) {
  return test::thrown_message<Error>(f);
}

// A copy of shipped file `rel` with `from` replaced by `to` (once), written to `dir/name`.
fs::path edited(const fs::path& dir, const std::string& rel, const std::string& name, const std::string& from,
                const std::string& to) {
  std::string t = test::read_file(test::source_path(rel));
  const auto at = t.find(from);
  REQUIRE(at != std::string::npos);
  t.replace(at, from.size(), to);
  test::write_file(dir / name, t);
  return dir / name;
}

}  // namespace

TEST_CASE("data-file messages: an edition's schema errors are Japanese, the English unchanged",
          "[report][messages]") {
  std::set<std::string> seen;
  const fs::path dir = test::temp_dir("schema-ja");
  const std::string ed = "provisions/rtri-2006-si-envelope.yaml";
  const auto load = [&](const std::string& from, const std::string& to) {
    const fs::path f = edited(dir, ed, "e.yaml", from, to);
    return error_of([&] { (void)load_edition(f); });
  };
  const std::string e = (dir / "e.yaml").string();
  // Unknown key: the English text as the loader writes it, the Japanese with file, line, field kept.
  const std::string unknown = load("year: 2006", "year: 2006\nyeer: 1");
  CHECK_THAT(unknown, Catch::StartsWith(e + ":11: yeer: unknown key (expected one of: assumptions, basis,"));
  CHECK_THAT(japanese_of(unknown, "schema.unknown_key", seen),
             Catch::StartsWith(e + ":11: yeer：不明なキー（使えるキー：assumptions, basis,"));
  CHECK(japanese_of(load("year: 2006", "year: [2006]"), "schema.number", seen) ==
        e + ":10: year：数値でなければならない");
  CHECK(japanese_of(load("year: 2006", "year: 2006\nyear: 2007"), "schema.duplicate_key", seen) ==
        e + ":11: year：キーの重複（最初は 10 行目）。各キーは 1 回だけ書ける");
  // Out of the plausible range: the reason given with the range is translated too.
  const std::string range = load("damping: 0.05, t1_s", "damping: 5, t1_s");
  CHECK_THAT(range, Catch::EndsWith("si_definition.damping: = 5 is outside the plausible range [0, 0.5] (ratio) (SI "
                                    "oscillators are damped 5 % or 20 %; 5 for 0.05 is a percent slip)"));
  CHECK_THAT(japanese_of(range, "schema.range", seen),
             Catch::EndsWith("si_definition.damping：= 5 は妥当な範囲 [0, 0.5] （比） の外（SI の振動子の減衰は 5 % "
                             "か 20 %。0.05 のところに 5 と書くのは百分率の書き誤り）"));
  CHECK_THAT(japanese_of(load("damping: 0.05, t1_s", "damping: abc, t1_s"), "schema.finite_decimal", seen),
             Catch::EndsWith("si_definition.damping：有限の数値（10 進表記）でなければならない（与えられた値 'abc'）"));
  (void)japanese_of(load("runsafe-edition/1", "runsafe-edition/2"), "schema.exact", seen);
  (void)japanese_of(load("status: derived", "status: bogus"), "schema.one_of", seen);
  (void)japanese_of(load("combination: max", "combination: sum"), "schema.two_words", seen);
  (void)japanese_of(load("year: 2006", "year: 20061"), "edition.four_digit_year", seen);
  (void)japanese_of(load("levels: [L1]", "levels: [L2]"), "edition.l2_ambiguous", seen);
  (void)japanese_of(load("year: 2006\n", ""), "error.field_missing", seen);
  // basis.vehicle_file: the path's spelling and the hash's form.
  const std::string vf = "  kind: standard\n";
  const std::string hash(64, 'a');
  CHECK_THAT(japanese_of(load(vf, vf + "  vehicle_file: {path: ../vehicles/x.yaml, sha256: " + hash + "}\n"),
                         "edition.vehicle_file_path", seen),
             Catch::EndsWith("basis.vehicle_file.path：データルートからの相対パス（例 vehicles/NAME.yaml）でなければ"
                             "ならない（絶対パス、'.'、'..' や空の要素、バックスラッシュは使えない。与えられた値 "
                             "'../vehicles/x.yaml'）"));
  CHECK_THAT(japanese_of(load(vf, vf + "  vehicle_file: {path: vehicles/x.yaml, sha256: ABC}\n"), "schema.hex64",
                         seen),
             Catch::EndsWith("basis.vehicle_file.sha256：小文字の 16 進数 64 桁でなければならない"));
  // The strict YAML loader: an anchor, invalid YAML (libyaml's own words: messages_system.cpp).
  CHECK(japanese_of(load("year: 2006", "year: &a 2006"), "yaml.anchor", seen) ==
        e + ":10：アンカー（&a）は runsafe のデータファイルでは使えない：値をそのまま書くこと");
  CHECK_THAT(japanese_of(load("year: 2006", "year: [2006"), "yaml.invalid_context", seen),
             Catch::Contains("：YAML として正しくない：あるべき ',' または ']' がない（10 行目に始まる"));
  CHECK(japanese_of(error_of([&] { (void)load_edition(dir / "none.yaml"); }), "error.cannot_read_missing", seen)
            .find("ファイルを読めない") != std::string::npos);
  // English stays English.
  CHECK(translate_message(unknown, Language::en) == unknown);
  fs::remove_all(dir);
}

TEST_CASE("data-file messages: a ground class's schema errors and its motion files' path refusals are Japanese",
          "[report][messages]") {
  std::set<std::string> seen;
  const fs::path dir = test::temp_dir("ground-ja");
  fs::copy(test::source_path("ground_classes"), dir / "gc", fs::copy_options::recursive);
  const std::string g3 = test::read_file(dir / "gc/G3.yaml");
  const auto load = [&](const std::string& from, const std::string& to) {
    std::string t = g3;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    test::write_file(dir / "gc/G3.yaml", t);
    return error_of([&] { (void)GroundCatalog::load_file(dir / "gc/G3.yaml"); });
  };
  CHECK_THAT(japanese_of(load("  - id: L1\n", "  - id: L1\n    foo: 1\n"), "schema.unknown_key_named", seen),
             Catch::EndsWith("level L1：不明なキー 'foo'（使えるキー：description, generated_by, id, motions, seed, "
                             "source, spectrum, status）"));
  CHECK_THAT(japanese_of(load("      tb: 0.18\n", ""), "schema.missing_required", seen),
             Catch::EndsWith("level L1：必須の項目 'tb' がない"));
  CHECK_THAT(japanese_of(load("      tb: 0.18\n", "      tb: x\n"), "ground.must_be", seen),
             Catch::EndsWith("'tb' は 正の周期（秒；rising から plateau への角） でなければならない（与えられた値 \"x\"）"));
  (void)japanese_of(load("      unit: gal\n", "      unit: kine\n"), "ground.unit", seen);
  (void)japanese_of(load("      tc: 1.4\n", "      tc: 0.1\n"), "ground.tc_tb", seen);
  // Path refusals: a motion file named outside the folder, by an absolute path, a directory.
  const std::string out = load("file: motions/G3_L1_1.csv", "file: ../../x.csv");
  CHECK_THAT(out, Catch::Contains("motion G3-L1-1: motion file '../../x.csv' leaves the directory"));
  CHECK_THAT(japanese_of(out, "path.motion_leaves_data", seen),
             Catch::Contains("motion G3-L1-1：地震動ファイル '../../x.csv' はディレクトリ ") &&
                 Catch::Contains("の外にある（'..' またはシンボリックリンクによる）"));
  (void)japanese_of(load("file: motions/G3_L1_1.csv", "file: /etc/hostname"), "path.motion_absolute", seen);
  (void)japanese_of(load("file: motions/G3_L1_1.csv", "file: motions"), "path.motion_not_regular", seen);
  (void)japanese_of(load("file: motions/G3_L1_1.csv", "file: motions/none.csv"), "path.motion_no_such_file", seen);
  fs::remove_all(dir);
}

TEST_CASE("data-file messages: path refusals and plugin failures are Japanese", "[report][messages]") {
  std::set<std::string> seen;
  const fs::path dir = test::temp_dir("confine-ja");
  fs::create_directories(dir / "in/sub");
  test::write_file(dir / "in/a.yaml", "x: 1\n");
  fs::create_symlink("../a.yaml", dir / "in/sub/up.yaml");
  fs::create_symlink(dir / "outside.yaml", dir / "in/out.yaml");
  test::write_file(dir / "outside.yaml", "x: 1\n");
  CHECK_THAT(japanese_of(error_of([&] { (void)resolve_confined(dir / "in", "../outside.yaml"); }),
                         "path.leaves_data", seen),
             Catch::StartsWith("'../outside.yaml' はディレクトリ ") && Catch::Contains("の外にある（'..' または") &&
                 Catch::EndsWith("データファイルが指せるのは自分のディレクトリの下のファイルだけ"));
  (void)japanese_of(error_of([&] { (void)resolve_confined(dir / "in", "out.yaml"); }), "path.leaves_data", seen);
  CHECK_THAT(japanese_of(error_of([&] { (void)resolve_confined(dir / "in/sub", "../../outside.yaml", false, {dir / "in"}); }),
                         "path.leaves_one", seen),
             Catch::EndsWith("ここで指せるのはそのディレクトリの下のファイルだけ"));
  (void)japanese_of(error_of([&] { (void)resolve_confined(dir / "in", "sub"); }), "path.not_regular", seen);
  (void)japanese_of(error_of([&] { (void)resolve_confined(dir / "in", (dir / "outside.yaml").string()); }),
                    "path.absolute", seen);
  // A plugin the edition names is not loaded; a plugin version too old.
  test::Fixture fx;
  const fs::path eds = dir / "eds";
  fs::create_directories(eds);
  fs::copy_file(test::source_path("provisions/defaults.yaml"), eds / "defaults.yaml");
  fs::copy_file(test::source_path("provisions/rtri-2006-si-design-multibody.yaml"),
                eds / "rtri-2006-si-design-multibody.yaml");
  const std::string ed = "provisions/rtri-2006-si-envelope.yaml";
  EngineOptions o = fx.options();
  o.provisions_dir = eds;
  const auto verdict_of = [&](const std::string& from, const std::string& to) {
    (void)edited(eds, ed, "rtri-2006-si-envelope.yaml", from, to);
    Engine engine(o);
    const Verdict v = engine.assess(test::request("rtri-2006-si-envelope", "G3", "L1", 0.8));
    REQUIRE(v.status == VerdictStatus::error);
    return v.message;
  };
  const std::string missing = verdict_of("name: si-envelope", "name: no-such-plugin");
  CHECK_THAT(missing, Catch::Contains("edition 'rtri-2006-si-envelope' needs the provision plugin 'no-such-plugin', "
                                      "which is not loaded (see `runsafe plugins`)"));
  CHECK_THAT(japanese_of(missing, "plugin.not_loaded", seen),
             Catch::Contains("基準の版 'rtri-2006-si-envelope' には照査プラグイン 'no-such-plugin' が必要だが、読み込まれていない"));
  CHECK_THAT(japanese_of(verdict_of("min_version: \"1.0.0\"", "min_version: \"9.0.0\""), "plugin.too_old", seen),
             Catch::Contains("プラグイン 'si-envelope' のバージョン 9.0.0 以上が必要"));
  // The plugin's own check of its limit table (limit_block.hpp), at the line of the edition's limit.
  CHECK_THAT(japanese_of(verdict_of("interpolation: linear", "interpolation: cubic"), "schema.two_words_quoted", seen),
             Catch::EndsWith("limit.interpolation：'linear' または 'log-log' でなければならない（与えられた値 'cubic'）"));
  fs::remove_all(dir);
}

TEST_CASE("check --lang ja: a broken edition file and a refused path give Japanese errors", "[report][messages]") {
  test::Fixture fx;
  const fs::path dir = test::temp_dir("ja-data-errors");
  fs::copy(test::source_path("provisions"), dir / "eds", fs::copy_options::recursive);
  (void)edited(dir / "eds", "provisions/rtri-2006-si-envelope.yaml", "rtri-2006-si-envelope.yaml", "year: 2006",
               "year: 2006\nyeer: 1");
  const auto run = [&](const std::string& lang) {
    return test::run(fmt::format("{} check --builtin-plugins --provisions '{}' --ground-dir '{}' --edition "
                                 "rtri-2006-si-envelope --ground G3 --teq 0.8 {} -q 2>&1 >/dev/null",
                                 test::cli(), (dir / "eds").string(), fx.ground.string(), lang),
                     false);
  };
  const auto ja = run("--lang ja");
  INFO(ja.out);
  CHECK(ja.code == 3);
  CHECK(ja.out.find("rtri-2006-si-envelope.yaml:11: yeer：不明なキー（使えるキー：") != std::string::npos);
  CHECK(ja.out.find("(英語)") == std::string::npos);
  const auto en = run("");
  CHECK(en.out.find("rtri-2006-si-envelope.yaml:11: yeer: unknown key (expected one of: ") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the response definition's words in Japanese: formula and numbers kept, no English word left",
          "[report][messages]") {
  ResponseDefinition si;  // the shipped editions' SI, with an input filter
  si.input_filter.highpass_hz = 0.1;
  const std::string si_ja = response_definition_text(si.describe(), Language::ja);
  CHECK(si_ja == "SI = ∫_0.1^2.5 PSV(T; h=0.05) dT、台形則、ΔT=0.01 s [cm]；構造物天端の1自由度系 h = "
                 "0.05；天端加速度にハイパス 0.1 Hz（ゼロ位相 Butterworth、次数 4）");
  ResponseDefinition pv;
  pv.index = IndexKind::PV;
  pv.pv_baseline = Baseline::linear;
  CHECK(response_definition_text(pv.describe(), Language::ja) ==
        "PV = 構造物天端の最大絶対速度（linear による基線補正）；構造物天端の1自由度系 h = 0.05");
  pv.pv_baseline = Baseline::none;
  CHECK(response_definition_text(pv.describe(), Language::ja) ==
        "PV = 構造物天端の最大絶対速度（基線補正なし）；構造物天端の1自由度系 h = 0.05");
  pv.pv_velocity = PvVelocity::relative;
  CHECK(response_definition_text(pv.describe(), Language::ja) ==
        "PV = 構造物の最大相対速度（天端の1自由度系の u̇、地盤に対する）；構造物天端の1自由度系 h = 0.05");
  CHECK(response_definition_text(si.describe(), Language::en) == si.describe());
}

TEST_CASE("nomogram and check --lang ja: usage errors, notes and the status line are Japanese", "[report][messages]") {
  test::Fixture fx;
  const fs::path dir = test::temp_dir("ja-nomogram");
  const auto run = [&](const std::string& args) {
    return test::run(fmt::format("{} {} 2>&1 >/dev/null", test::cli(), args), false);
  };
  const std::string nomo = fmt::format("nomogram {} --editions rtri-2006-si-envelope,rtri-2006-pv-alternative --svg '{}'",
                                       fx.cli_data(), (dir / "n.svg").string());
  const auto ja = run(nomo + " --lang ja");
  CAPTURE(ja.out);
  CHECK(ja.code == 0);
  CHECK(ja.out.find("nomogram: 限界線 1 本、応答曲線 2 本") != std::string::npos);
  CHECK(ja.out.find("  注: 版 rtri-2006-pv-alternative の指標は PV で SI ではない：描かない") != std::string::npos);
  const std::string svg = test::read_file(dir / "n.svg");
  CHECK(svg.find("注：版 rtri-2006-pv-alternative の指標は PV で SI ではない：描かない") != std::string::npos);
  CHECK(svg.find("構造物天端の1自由度系 h = 0.05") != std::string::npos);
  CHECK(svg.find("crest SDOF") == std::string::npos);
  const auto en = run(nomo);
  CHECK(en.out.find("nomogram: 1 limit line(s), 2 response curve(s)") != std::string::npos);
  CHECK(en.out.find("  note: edition rtri-2006-pv-alternative compares PV, not SI: not drawn") != std::string::npos);
  CHECK(test::read_file(dir / "n.svg").find("crest SDOF h = 0.05") != std::string::npos);
  // The report's plugin row, figure caption, footer and status line.
  const std::string trace = (dir / "t.json").string();
  REQUIRE(run(fmt::format("check {} --ground G3 --teq 0.8 --json '{}' -q", fx.cli_data(), trace)).code == 0);
  const auto rep = run(fmt::format("report '{}' {} --md '{}' --lang ja", trace, fx.cli_data(), (dir / "r.md").string()));
  CAPTURE(rep.out);
  CHECK(rep.code == 0);
  CHECK(rep.out.find("report: 照査結果 合格") != std::string::npos);
  const std::string md = test::read_file(dir / "r.md");
  CHECK(md.find("![照査点を示したノモグラム](") != std::string::npos);
  CHECK(md.find("si-envelope 1.0.0（種類 provision、指標 SI、ABI ") != std::string::npos);
  CHECK(md.find("_runsafe report がトレース `") != std::string::npos);
  CHECK(md.find("Generated by") == std::string::npos);
  // Usage errors.
  const auto usage = run(fmt::format("check {} --teq 0.8 --lang ja", fx.cli_data()));
  CHECK(usage.out.find("runsafe: エラー: check：--ground CLASS（例 G3）または --motion FILE を与えること") !=
        std::string::npos);
  CHECK(run(fmt::format("check {} --teq 0.8", fx.cli_data())).out.find("check: give --ground CLASS (e.g. G3) or --motion FILE") !=
        std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("report --lang ja of a trace that does not reproduce: the root cause and the figure note in Japanese",
          "[report][messages]") {
  test::Fixture fx;
  const fs::path dir = test::temp_dir("ja-replay");
  fs::copy(test::source_path("provisions"), dir / "eds", fs::copy_options::recursive);
  const std::string data = fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'", (dir / "eds").string(),
                                       fx.ground.string());
  const std::string trace = (dir / "t.json").string();
  const auto run = [&](const std::string& args) {
    return test::run(fmt::format("{} {} 2>&1 >/dev/null", test::cli(), args), false);
  };
  // (A fail: the fixture's G3 is strong; any decided verdict will do.)
  REQUIRE(run(fmt::format("check {} --edition rtri-2006-si-envelope --ground G3 --teq 0.8 --json '{}' -q", data, trace))
              .code <= 1);
  // The limit at T_eq 0.8 s changed after the check.
  (void)edited(dir / "eds", "provisions/rtri-2006-si-envelope.yaml", "rtri-2006-si-envelope.yaml", ", 77.6994,",
               ", 70.0,");
  const auto ja = run(fmt::format("report '{}' {} --md '{}' --lang ja", trace, data, (dir / "r.md").string()));
  CAPTURE(ja.out);
  CHECK(ja.code == 1);
  const std::string cause = "基準の版のファイル rtri-2006-si-envelope.yaml が変わった：T_eq 0.8 s での SI_L は 70（トレースの記録は "
                            "77.6994）";
  CHECK(ja.out.find("report: 再現されない：" + cause) != std::string::npos);
  CHECK(ja.out.find("  注: 照査点なし：記録された照査結果が再計算で再現されなかった（再計算の結果が異なる）。") !=
        std::string::npos);
  const std::string md = test::read_file(dir / "r.md");
  CHECK(md.find(cause) != std::string::npos);
  CHECK(md.find("(英語)") == std::string::npos);
  const auto en = run(fmt::format("report '{}' {} --md '{}'", trace, data, (dir / "r.md").string()));
  CHECK(en.out.find("report: NOT REPRODUCED: edition file rtri-2006-si-envelope.yaml changed: SI_L at T_eq 0.8 s is 70, "
                    "the trace recorded 77.6994; the report shows no verdict") != std::string::npos);
  CHECK(en.out.find("  note: No check point: the recorded verdict was not reproduced by a replay (the replay "
                    "differs).") != std::string::npos);
  fs::remove_all(dir);
}

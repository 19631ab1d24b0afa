// The ordinary output of compare (its table frame), grounds, paths, spectrum and batch (its lines
// on stderr) in Japanese under `--lang ja`, by the message catalogue's rows (messages_output.cpp):
// the Japanese lines are there, the English frame is not, and `--lang en` is the output without the
// flag. batch's CSV is the same in both languages; an unknown language is refused.
#include <catch2/catch.hpp>
#include <filesystem>

#include "../report_fixture.hpp"
#include "cli_run.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/summary.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

std::string en(const std::string& id, const MessageArgs& args = {}) {
  return message_text(id, args, Language::en);
}
std::string ja(const std::string& id, const MessageArgs& args = {}) {
  return message_text(id, args, Language::ja);
}

struct Outputs {
  test::CliRun none, english, japanese;
};

// `args` without --lang, with --lang en and with --lang ja; the first two must be the same.
Outputs run_three(const std::string& args, const fs::path& dir) {
  Outputs o;
  o.none = test::run_cli_command(args, dir / "none.txt");
  o.english = test::run_cli_command(args + " --lang en", dir / "en.txt");
  o.japanese = test::run_cli_command(args + " --lang ja", dir / "ja.txt");
  INFO(args << "\n" << o.none.err << o.japanese.err);
  CHECK(o.none.rc == o.japanese.rc);
  CHECK(o.english.out == o.none.out);
  CHECK(o.japanese.out != o.none.out);
  return o;
}

}  // namespace

TEST_CASE("compare --lang ja: the table's frame in Japanese", "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-compare");
  const auto o = run_three("compare --ground G3 --teq 0.8", dir);
  REQUIRE(o.none.rc == 0);
  // The header line and the column names.
  CHECK_THAT(o.none.out,
             Catch::StartsWith(
                 en("compare.head.design", {{"teq", "0.8"}, {"ground", "G3"}, {"level", "L1"}})));
  CHECK_THAT(
      o.japanese.out,
      Catch::StartsWith(
          ja("compare.head.design", {{"teq", "0.8"}, {"ground", "G3"}, {"level", "L1"}}) + "\n"));
  for (const char* col : {"compare.col.edition", "compare.col.response", "compare.col.limit",
                          "compare.col.verdict"}) {
    INFO(col);
    CHECK(ja(col) != en(col));
    CHECK_THAT(o.japanese.out, Catch::Contains(ja(col)));
  }
  CHECK_THAT(o.none.out, Catch::Contains("\nedition "));
  CHECK_THAT(o.japanese.out, !Catch::Contains("\nedition ") && !Catch::Contains("; data: ") &&
                                 !Catch::Contains("note: the rows differ") &&
                                 !Catch::Contains("not shown: "));
  // Each row's basis line and the notes under the table.
  CHECK_THAT(o.japanese.out, Catch::Contains("年の基準（") &&
                                 Catch::Contains("；データ：runsafe による導出；車両："));
  CHECK_THAT(o.japanese.out,
             Catch::Contains("\n注：各行は") && Catch::Contains("\n表示しない：指標の研究 "));
  // Site records: the header names them, the motion lines are the catalogue's.
  const std::string m1 = test::source_path("ground_classes/motions/G3_L1_1.csv").string();
  const std::string m2 = test::source_path("ground_classes/motions/G3_L1_2.csv").string();
  const auto r = run_three(
      fmt::format("compare --motion '{}' --motion '{}' --teq 0.8 --editions rtri-2006-si-envelope",
                  m1, m2),
      dir);
  REQUIRE(r.none.rc == 0);
  CHECK_THAT(
      r.none.out,
      Catch::StartsWith("T_eq = 0.8 s, site records G3_L1_1.csv, G3_L1_2.csv (combined by each "
                        "edition's rule), level not given\nmotion    G3_L1_1.csv: "));
  CHECK_THAT(r.japanese.out,
             Catch::StartsWith(
                 "T_eq = 0.8 s、サイト観測記録 G3_L1_1.csv、G3_L1_2.csv（各版の規則で合成）、"
                 "地震動レベルの指定なし\n観測記録  G3_L1_1.csv："));
  // A record's plausibility warning (values in gal read as m/s2): the catalogue's line in either language.
  const auto w = run_three(
      fmt::format("compare --motion '{}' --motion-units m/s2 --teq 0.8 --editions rtri-2006-si-envelope", m1), dir);
  REQUIRE(w.none.rc == 0);
  const std::string warning =
      "PGA 2.271e+04 gal of G3_L1_1.csv is outside the plausible range of a design check (50-3000 gal): check its "
      "unit (values read as m/s2, given by the caller)";
  CHECK_THAT(w.none.out, Catch::Contains("\n" + en("compare.warning", {{"warning", warning}}) + "\n"));
  CHECK_THAT(w.none.out, Catch::Contains("\nwarning   PGA 2.271e+04 gal"));  // the bytes of before the row
  const std::string warning_ja = translate_message(warning, Language::ja);
  CHECK(warning_ja.find("(英語)") == std::string::npos);
  CHECK_THAT(w.japanese.out, Catch::Contains("\n" + ja("compare.warning", {{"warning", warning_ja}}) + "\n") &&
                                 Catch::Contains("\n注意（判定）      G3_L1_1.csv の最大加速度"));
  fs::remove_all(dir);
}

TEST_CASE("grounds, paths and spectrum --lang ja: their labels and sentences in Japanese",
          "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-output");
  const std::string grounds =
      fmt::format("--ground-dir '{}'", test::source_path("ground_classes").string());
  {
    const auto o = run_three("grounds " + grounds, dir);
    REQUIRE(o.none.rc == 0);
    CHECK_THAT(o.none.out, Catch::Contains("L1 (3 motions)") && Catch::Contains("\nnot shipped: "));
    CHECK_THAT(o.japanese.out,
               Catch::StartsWith("地盤種別（") &&
                   Catch::Contains(ja("grounds.level_motions", {{"level", "L1"}, {"n", "3"}})) &&
                   Catch::Contains("\n同梱していない：") && !Catch::Contains("motions)"));
  }
  {
    const auto o = run_three("grounds show G3 --level L1 " + grounds, dir);
    REQUIRE(o.none.rc == 0);
    for (const char* id : {"grounds.file_ok"}) CHECK_THAT(o.japanese.out, Catch::Contains(ja(id)));
    CHECK_THAT(o.japanese.out, Catch::Contains("\n状態：    第三者による転記（未照合）\n") &&
                                   Catch::Contains("\n地震動レベル L1：") &&
                                   Catch::Contains("\n  設計地震動（3 波）：\n") &&
                                   Catch::Contains("\n  目標スペクトル（減衰定数 5 %）：Sa = "));
    CHECK_THAT(o.japanese.out, !Catch::Contains("design motions") && !Catch::Contains("\nstatus:"));
    // The numbers and ids as they are: the spectrum table's lines are the same in both.
    CHECK_THAT(o.japanese.out, Catch::Contains("\n   0.80      350.0\n"));
    CHECK_THAT(o.none.out, Catch::Contains("\n   0.80      350.0\n"));
  }
  {
    const auto o = run_three("paths", dir);
    REQUIRE(o.none.rc == 0);
    CHECK_THAT(o.none.out, Catch::StartsWith("binary    ") && Catch::Contains("rule: "));
    CHECK_THAT(o.japanese.out, Catch::StartsWith("実行ファイル ") && Catch::Contains("\n版   ") &&
                                   Catch::Contains("規則：") && !Catch::Contains("rule: "));
    // A variable's name stays as it is; the kind and rule are translated.
    const auto env =
        test::run_cli_command("paths --lang ja", dir / "env.txt",
                              fmt::format("env RUNSAFE_GROUND_DIR='{}'", dir.string()));
    CHECK_THAT(env.out, Catch::Contains("規則：環境変数（$RUNSAFE_GROUND_DIR）"));
  }
  {
    const auto o = run_three("spectrum", dir);
    REQUIRE(o.none.rc == 0);
    CHECK_THAT(o.none.out, Catch::Contains("\nPGV      ") && Catch::Contains(", trapezoid, "));
    CHECK_THAT(o.japanese.out, Catch::Contains(" サンプル、dt = 0.01 s、継続時間 40.00 s\n") &&
                                   Catch::Contains("\n最大加速度    100.000 gal\n") &&
                                   Catch::Contains("、台形則、") &&
                                   Catch::Contains("照査の SI（版 ") &&
                                   !Catch::Contains("trapezoid"));
  }
  fs::remove_all(dir);
}

TEST_CASE("batch --lang ja: its lines on stderr in Japanese, the CSV unchanged",
          "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-batch");
  test::write_file(dir / "b.csv",
                   "id,T_eq,ground_class,level,edition\n"
                   "a,0.8,G3,L1,rtri-2006-si-envelope\n"
                   "b,-1,G3,L1,rtri-2006-si-envelope\n"
                   "a,0.8,G9,L1,rtri-2006-si-envelope\n");
  const std::string args = fmt::format("batch '{}'", (dir / "b.csv").string());
  const auto none = test::run_cli_command(args, dir / "e0.txt");
  const auto english = test::run_cli_command(args + " --lang en", dir / "e1.txt");
  const auto japanese = test::run_cli_command(args + " --lang ja", dir / "e2.txt");
  INFO(none.err << japanese.err);
  REQUIRE(none.rc == 1);  // a row fails
  CHECK(japanese.rc == 1);
  CHECK(english.out == none.out);
  CHECK(japanese.out == none.out);  // the CSV is data: the same bytes in every language
  CHECK_THAT(none.err,
             Catch::Contains(":3: invalid row 'b': column T_eq: ") &&
                 Catch::Contains(":4: warning: id 'a' was already used on line 2\n") &&
                 Catch::Contains(
                     "\nbatch: 3 rows: 0 pass, 1 fail, 0 not applicable, 1 error, 1 invalid ("));
  CHECK_THAT(japanese.err,
             Catch::Contains(":3：無効な行 'b'：column T_eq：") &&
                 Catch::Contains(":4：注意：id 'a' は 2 行目で既に使われている\n") &&
                 Catch::Contains(":4：エラーの行 'a'：地盤種別 'G9' は ") &&
                 Catch::Contains(
                     "\nbatch：3 行：合格 0、不合格 1、適用外 0、エラー 1、無効 1（異なる照査 "));
  CHECK_THAT(japanese.err, !Catch::Contains("invalid row") && !Catch::Contains(" rows: "));
  // An unknown language is refused before any row is read, as for every other command.
  CHECK(test::run_cli_command(args + " --lang fr", dir / "fr.txt").rc == 64);
  CHECK(test::run_cli_command("serve --lang fr --port 0", dir / "serve-fr.txt").rc == 64);
  fs::remove_all(dir);
}

TEST_CASE("verify of a bundle --lang ja: what was checked, in Japanese", "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-bundle");
  const std::string trace = (dir / "t.json").string(), bundle = (dir / "t.rsb").string();
  REQUIRE(
      test::run_cli_command(
          fmt::format("check --edition rtri-2006-si-envelope --ground G3 --teq 0.8 --json '{}' -q",
                      trace),
          dir / "check.txt")
          .rc <= 1);
  REQUIRE(test::run_cli_command(fmt::format("bundle '{}' --out '{}'", trace, bundle),
                                dir / "bundle.txt")
              .rc == 0);
  const auto o = run_three(fmt::format("verify '{}'", bundle), dir);
  REQUIRE(o.none.rc == 0);
  CHECK_THAT(
      o.none.out,
      Catch::StartsWith("bundle    ") &&
          Catch::Contains("\nreplay    reproduced from the bundle's own data: FAIL — ") &&
          Catch::EndsWith("\nverified: the bundle reproduces from its own data, which matches this "
                          "installation's\n"));
  CHECK_THAT(
      o.japanese.out,
      Catch::StartsWith("バンドル  ") && Catch::Contains("\n署名      なし：") &&
          Catch::Contains("\n再計算    バンドル自身のデータから再現された：不合格 — 参考値") &&
          Catch::Contains("、6 手順、すべての値とハッシュが一致\n") &&
          Catch::EndsWith("\n" + ja("bundle.v.verified") + "\n"));
  CHECK_THAT(o.japanese.out, !Catch::Contains("replay ") && !Catch::Contains("installed "));
  fs::remove_all(dir);
}

// verify, editions, grounds, paths, spectrum and figure take --lang en|ja as check does: under
// `--lang ja` their errors are the message catalogue's Japanese on stderr ("runsafe: エラー: …", no
// "(英語)" fallback), and the English is as before (`--lang en` is the default).
#include <catch2/catch.hpp>

#include <filesystem>

#include "cli_run.hpp"
#include "../report_fixture.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/summary.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

TEST_CASE("verify, editions, grounds, paths, spectrum and figure --lang ja: their errors in Japanese", "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-commands");
  test::write_file(dir / "schema.json", R"({"schema": "x"})");
  test::write_file(dir / "panels.json", R"({"schema": "runsafe-figure/1", "panels": []})");
  test::write_file(dir / "key.json", R"({"schema": "runsafe-figure/1", "panels": [{"zzz": 1}]})");
  test::write_file(dir / "xy.json", R"({"schema": "runsafe-figure/1", "panels": [{"series": [{"x": [1], "y": [1, 2]}]}]})");
  int n = 0;
  // The first line of stderr after the prefix, the command run in `dir`.
  const auto error_of = [&](const std::string& args, const std::string& lang, const std::string& prefix) {
    const auto r = test::run_cli_command(fmt::format("{} {}", args, lang), dir / fmt::format("err{}.txt", n++),
                                         fmt::format("cd '{}' &&", dir.string()));
    INFO(args << " " << lang << "\n" << r.err);
    CHECK(r.rc == 3);
    REQUIRE(r.err.rfind(prefix, 0) == 0);
    return r.err.substr(prefix.size(), r.err.find('\n') - prefix.size());
  };
  for (const std::string args : {
           "verify none.json",
           "verify none.json --trusted-keys keys",
           "editions show no-such-edition",
           "editions import none.csv --out x.yaml --id a --title t --document d --year 1 --figure f --method m "
           "--error e --levels-source l",
           "grounds --ground-dir no-such-dir",
           "grounds show G9",
           "paths --plugin-timeout abc",
           "spectrum none.txt",
           "spectrum --si-norm x",
           "figure --spec schema.json --out x.svg",
           "figure --spec panels.json --out x.svg",
           "figure --spec key.json --out x.svg",
           "figure --spec xy.json --out x.svg",
       }) {
    INFO(args);
    const std::string en = error_of(args, "", "runsafe: error: ");
    CHECK(error_of(args, "--lang en", "runsafe: error: ") == en);  // English as before
    const std::string ja = error_of(args, "--lang ja", "runsafe: エラー: ");
    // The catalogue's Japanese of the English message, with no English fallback.
    CHECK(ja == translate_message(en, Language::ja));
    CHECK(ja != en);
    CHECK(ja.find("(英語)") == std::string::npos);
  }
  // An unknown language is refused as check refuses it.
  const auto bad = test::run_cli_command("paths --lang fr", dir / "fr.txt");
  CHECK(bad.rc == 64);
  fs::remove_all(dir);
}

TEST_CASE("editions --lang ja: list and show give the titles of the translations file", "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-editions");
  const fs::path provisions = test::source_path("provisions");
  const std::string data = fmt::format("--provisions '{}'", provisions.string());
  const auto en = test::run_cli_command("editions list " + data, dir / "en.txt");
  const auto en2 = test::run_cli_command("editions list --lang en " + data, dir / "en2.txt");
  const auto ja = test::run_cli_command("editions list --lang ja " + data, dir / "ja.txt");
  REQUIRE(ja.rc == 0);
  CHECK(en2.out == en.out);
  const EditionCatalog c = EditionCatalog::load(provisions);
  for (const auto& e : c.editions()) {
    INFO(e.id);
    const std::string title = edition_title(e.id, e.title, Language::ja, provisions);
    CHECK(title != e.title);
    CHECK_THAT(ja.out, Catch::Contains(" " + title + "\n"));
    CHECK_THAT(en.out, Catch::Contains(" " + e.title + "\n"));
  }
  const std::string jp = "rtri-2006-si-envelope-japanese-type";
  const auto show = test::run_cli_command(fmt::format("editions show {} --lang ja {}", jp, data), dir / "show.txt");
  REQUIRE(show.rc == 0);
  const std::string title = edition_title(jp, c.at(jp).title, Language::ja, provisions);
  CHECK_THAT(title, Catch::Contains("公表された挙動に合わせて較正した値で、メーカーのデータではない"));
  CHECK_THAT(show.out, Catch::Contains("\ntitle        " + title + "\n"));
  fs::remove_all(dir);
}

TEST_CASE("verify --lang ja: reproduced or not in Japanese, the root cause by the catalogue", "[cli][messages]") {
  test::Fixture fx;
  const fs::path dir = test::temp_dir("lang-verify");
  fs::copy(fx.provisions, dir / "eds", fs::copy_options::recursive);
  const std::string data = fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'", (dir / "eds").string(),
                                       fx.ground.string());
  const std::string trace = (dir / "t.json").string();
  REQUIRE(test::run_cli_command(
              fmt::format("check {} --edition rtri-2006-si-envelope --ground G3 --teq 0.8 --json '{}' -q", data, trace),
              dir / "check.txt")
              .rc <= 1);
  const auto verify = [&](const std::string& lang) {
    return test::run_cli_command(fmt::format("verify '{}' {} {}", trace, data, lang), dir / "verify.txt");
  };
  auto en = verify(""), ja = verify("--lang ja");
  REQUIRE(en.rc == 0);
  REQUIRE(ja.rc == 0);
  CHECK(verify("--lang en").out == en.out);
  CHECK(en.out.rfind("reproduced: FAIL — indicative: ", 0) == 0);
  CHECK(ja.out.rfind("再現された：不合格 — 参考値", 0) == 0);
  CHECK_THAT(ja.out, Catch::EndsWith("、すべての値とハッシュが一致\n"));
  // The edition's limit edited: not reproduced, the root cause in Japanese.
  std::string y = test::read_file(dir / "eds/rtri-2006-si-envelope.yaml");
  REQUIRE(y.find(", 77.6994,") != std::string::npos);
  y.replace(y.find(", 77.6994,"), 10, ", 70.0,");
  test::write_file(dir / "eds/rtri-2006-si-envelope.yaml", y);
  en = verify("");
  ja = verify("--lang ja");
  CHECK(en.rc == 1);
  CHECK(ja.rc == 1);
  CHECK(verify("--lang en").out == en.out);
  const std::string prefix = "NOT reproduced: ";
  REQUIRE(en.out.rfind(prefix, 0) == 0);
  const std::string root = en.out.substr(prefix.size(), en.out.find('\n') - prefix.size());
  const std::string first = ja.out.substr(0, ja.out.find('\n'));
  CHECK(first == "再現されない：" + translate_message(root, Language::ja));
  CHECK(first.find("(英語)") == std::string::npos);
  CHECK_THAT(ja.out, Catch::Contains("\n  記録された照査結果 不合格、現在の再計算 不合格；違い "));
  fs::remove_all(dir);
}

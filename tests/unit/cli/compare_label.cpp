// `runsafe compare` says under each row what its limit rests on, in the words `check` shows beside
// the verdict (the edition's title, verdict_edition_title()): derived or reconstructed, not the
// printed curve, and for the Japanese-type car its calibration label. A row is never to be read as
// the printed standard's (the brief), whatever car its edition names.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "../report_fixture.hpp"
#include "runsafe/data_status.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/summary.hpp"

using namespace runsafe;
using runsafe::test::Fixture;

namespace {
// The car's label as its file and the editions' titles word it (vehicles/shinkansen-200-type.yaml).
constexpr const char* kLabel = "calibrated to published behaviour, not a manufacturer's data";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
}  // namespace

TEST_CASE("compare: each row carries its edition's title, the calibrated car's label included", "[cli][compare]") {
  Fixture fx;
  Engine engine(fx.options());
  const auto r = test::run_cli_command(fmt::format("compare {} --ground G3 --teq 0.8 --all", fx.cli_data()),
                                       fx.root / "compare-label.txt");
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  const auto lines = lines_of(r.out);
  std::size_t rows = 0, labelled = 0;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    if (lines[i].rfind("rtri-", 0) != 0) continue;
    const std::string id = lines[i].substr(0, lines[i].find(' '));
    const Edition& e = engine.editions().at(id);
    INFO(id);
    ++rows;
    // The line under the row: the title, as check's "edition" line has it.
    CHECK(lines[i + 1] == "    title: " + e.title);
    // Every edition of the calibrated car says so on its row (the data decides which: its basis).
    if (e.basis_vehicle.find("shinkansen-200-type") != std::string::npos) {
      ++labelled;
      CHECK(lines[i + 1].find(kLabel) != std::string::npos);
    }
  }
  CHECK(rows == engine.editions().ids().size());
  CHECK(labelled >= 5);  // the five Japanese-type editions (docs/editions.md)

  // check prints the same title beside its verdict: one wording.
  const std::string jp = "rtri-2006-si-envelope-japanese-type";
  const auto c = test::run_cli_command(fmt::format("check {} --edition {} --ground G3 --teq 0.8", fx.cli_data(), jp),
                                       fx.root / "check-label.txt");
  CHECK(c.out.find("edition   " + jp + " — " + engine.editions().at(jp).title + "\n") != std::string::npos);
  CHECK(r.out.find("    title: " + engine.editions().at(jp).title + "\n") != std::string::npos);

  // --json: each trace names the title too.
  const auto j = test::run_cli_command(fmt::format("compare {} --ground G3 --teq 0.8 --editions {} --json -",
                                                   fx.cli_data(), jp),
                                       fx.root / "compare-json.txt");
  REQUIRE(j.rc == 0);
  const auto traces = nlohmann::json::parse(j.out);
  REQUIRE(traces.size() == 1);
  CHECK_THAT(traces[0]["edition"]["title"].get<std::string>(), Catch::Contains(kLabel));
}

TEST_CASE("compare --lang ja: verdict words, titles with the car's label, reasons and errors in Japanese", "[cli][compare]") {
  Fixture fx;
  const std::string jp = "rtri-2006-si-envelope-japanese-type";
  const std::string args = fmt::format("compare {} --ground G3 --teq 0.8 --editions {},rtri-2006-si-envelope", fx.cli_data(), jp);
  const auto en = test::run_cli_command(args, fx.root / "cmp-en.txt");
  const auto en2 = test::run_cli_command(args + " --lang en", fx.root / "cmp-en2.txt");
  const auto ja = test::run_cli_command(args + " --lang ja", fx.root / "cmp-ja.txt");
  INFO(ja.out << ja.err);
  REQUIRE(ja.rc == 0);
  CHECK(en2.out == en.out);  // --lang en is the default
  Engine engine(fx.options());
  const Edition& e = engine.editions().at(jp);
  // The title in the check summary's Japanese (the translations file), the label with it.
  const std::string title = edition_title(jp, e.title, Language::ja, fx.provisions);
  CHECK_THAT(title, Catch::Contains("公表された挙動に合わせて較正した値で、メーカーのデータではない"));
  CHECK_THAT(ja.out, Catch::Contains("\n    表題：" + title + "\n"));
  CHECK_THAT(ja.out, Catch::Contains(" 不合格（参考値 [1]）\n"));
  CHECK_THAT(ja.out, Catch::Contains("\n[1] 参考値：" +
                                     indicative_reason(Trace{}, limit_status_reason(e.status), Language::ja)));
  CHECK(ja.out.find("(英語)") == std::string::npos);
  CHECK(ja.out.find("indicative") == std::string::npos);
  // An error through the catalogue.
  const auto err = test::run_cli_command(fmt::format("compare {} --teq 0.8 --lang ja", fx.cli_data()),
                                         fx.root / "cmp-err.txt");
  CHECK(err.rc == 3);
  CHECK(err.err == "runsafe: エラー: " + message_text("compare.no_ground", {}, Language::ja) + "\n");
  const auto err_en = test::run_cli_command(fmt::format("compare {} --teq 0.8", fx.cli_data()), fx.root / "cmp-err-en.txt");
  CHECK(err_en.err == "runsafe: error: " + message_text("compare.no_ground", {}) + "\n");
}

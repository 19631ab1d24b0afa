// `runsafe compare` says under each row what its limit rests on, in the words `check` shows beside
// the verdict (the edition's title, verdict_edition_title()): derived or reconstructed, not the
// printed curve, and for the Japanese-type car its calibration label. A row is never to be read as
// the printed standard's (the brief), whatever car its edition names.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "../report_fixture.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/messages.hpp"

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

// A batch shows what its verdicts' limits rest on (the brief: a verdict resting on derived data
// says so where it is shown): each JSON line carries its edition's title, the words `check` prints
// beside its verdict, the Japanese-type car's calibration label included; `runsafe batch` names
// each edition's title once on stderr beside the counts; the CSV keeps its documented columns.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../report_fixture.hpp"
#include "cli_run.hpp"
#include "runsafe/batch.hpp"

using namespace runsafe;
using runsafe::test::Fixture;

namespace {
// The car's label as its file and the editions' titles word it (vehicles/shinkansen-200-type.yaml).
constexpr const char* kLabel = "calibrated to published behaviour, not a manufacturer's data";
constexpr const char* kJapanese = "rtri-2006-si-design-japanese-type";
constexpr const char* kOld = "rtri-1999-si-sinusoid";

// Rows of three editions (the default one by an empty field), an unknown edition and a bad row.
std::string rows_text() {
  std::string t = "id,T_eq,ground_class,level,edition\n";
  for (int i = 0; i < 12; ++i)
    t += fmt::format("S{},{},G3,L1,{}\n", i, 0.4 + 0.1 * (i % 4),
                     i % 3 == 0   ? ""
                     : i % 3 == 1 ? kJapanese
                                  : kOld);
  t += "U,0.8,G3,L1,no-such-edition\nbad,zero,G3,L1,\n";
  return t;
}
}  // namespace

TEST_CASE(
    "batch: each JSON line carries its edition's title, and the runner lists each edition once",
    "[batch]") {
  Fixture fx;
  Engine engine(fx.options());
  const std::string def = engine.editions().default_edition();
  const BatchInput in = parse_batch_csv(rows_text(), fx.root / "s.csv");
  for (unsigned threads : {1u, 2u}) {
    INFO("threads " << threads);
    BatchRunner runner(engine);
    runner.threads(threads);
    runner.keep_traces(false);  // the title survives the trace being dropped
    std::size_t decided = 0, labelled = 0;
    runner.run(in, [&](const BatchResult& r) {
      const auto j = nlohmann::json::parse(batch_json_line(r));
      if (r.status == "invalid") {
        CHECK_FALSE(j.contains("edition_title"));
        return;
      }
      const std::string id = j.at("request").at("edition");
      INFO(id);
      if (id == "no-such-edition") {
        CHECK(j.at("edition_title").is_null());
        return;
      }
      REQUIRE(j.at("edition_title").is_string());
      CHECK(j.at("edition_title") == engine.editions().at(id).title);
      ++decided;
      if (id == kJapanese)
        labelled += j.at("edition_title").get<std::string>().find(kLabel) != std::string::npos;
      // The CSV keeps its documented columns: no title column, the same header.
      CHECK(batch_csv_line(r).find(engine.editions().at(id).title) == std::string::npos);
    });
    CHECK(decided == 12);
    CHECK(labelled == 4);
    // In file order, each once; the unknown edition (no title) is not listed.
    using P = std::pair<std::string, std::string>;
    CHECK(runner.edition_titles() ==
          std::vector<P>{{def, engine.editions().at(def).title},
                         {kJapanese, engine.editions().at(kJapanese).title},
                         {kOld, engine.editions().at(kOld).title}});
  }
  CHECK(batch_csv_header().find("title") == std::string::npos);
}

TEST_CASE("runsafe batch: each edition's title once on stderr beside the counts, none with -q",
          "[batch][cli]") {
  Fixture fx;
  Engine engine(fx.options());
  const auto csv = fx.root / "rows.csv";
  test::write_file(csv, rows_text());
  const auto err = fx.root / "batch-stderr.txt";
  const auto r = test::run_cli_command(fmt::format("batch '{}' {} --out-csv '{}'", csv.string(),
                                                   fx.cli_data(), (fx.root / "out.csv").string()),
                                       err);
  INFO(r.err);
  CHECK(
      (r.rc == 1 || r.rc == 3));  // an unknown edition's error row and a bad row; 1 if a row fails
  const std::string summary = "\nbatch: 14 rows:";
  const auto at_summary = r.err.find(summary);
  REQUIRE(at_summary != std::string::npos);
  std::size_t last = 0;
  for (const std::string& id :
       {engine.editions().default_edition(), std::string(kJapanese), std::string(kOld)}) {
    INFO(id);
    const std::string line =
        fmt::format("\nbatch: edition {} — {}\n", id, engine.editions().at(id).title);
    const auto at = r.err.find(line);
    REQUIRE(at != std::string::npos);
    CHECK(r.err.find(line, at + 1) == std::string::npos);  // once, not per row
    CHECK(at > last);                                      // in file order
    CHECK(at < at_summary);                                // beside the counts, before them
    last = at;
  }
  CHECK(r.err.find(kLabel) != std::string::npos);
  CHECK(r.err.find("batch: edition no-such-edition") == std::string::npos);

  const auto q = test::run_cli_command(fmt::format("batch '{}' {} -q --out-csv '{}'", csv.string(),
                                                   fx.cli_data(), (fx.root / "q.csv").string()),
                                       err);
  CHECK(q.err.empty());
}

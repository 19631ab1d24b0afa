// A batch input's carried columns (docs/cli.md, batch): a column named as one of runsafe's own
// CSV columns (`note`, `Status`) is written as `input_NAME`, so the output header never names a
// column twice (an input `note` gave `…,note,warnings,note`); its JSON key stays its own name. A
// carried name given twice (one value would be lost from the JSON line's `columns`) or two names
// that would meet in the CSV header are refused at the header's line.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <set>

#include "../report_fixture.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/error.hpp"
#include "runsafe/messages.hpp"
#include "test_support.hpp"

using namespace runsafe;
using runsafe::test::Fixture;

namespace {
std::vector<std::string> names_of(const std::string& header) {
  std::vector<std::string> v;
  std::string line = header.substr(0, header.find('\n'));
  for (std::size_t at = 0;;) {
    const auto comma = line.find(',', at);
    v.push_back(line.substr(at, comma - at));
    if (comma == std::string::npos) return v;
    at = comma + 1;
  }
}
}  // namespace

TEST_CASE("batch: a carried column named as one of runsafe's is written input_NAME, every header name unique",
          "[batch]") {
  const std::string own = batch_csv_header();
  CHECK_THAT(own, Catch::EndsWith(",note,warnings\n"));  // runsafe's columns as documented
  // Names runsafe's CSV does not have are carried as they are.
  CHECK(batch_csv_header({"name", "remark"}) == own.substr(0, own.size() - 1) + ",name,remark\n");
  const std::string h = batch_csv_header({"note", "Status", "name", "LIMIT", "input_unit"});
  CHECK_THAT(h, Catch::EndsWith(",note,warnings,input_note,input_Status,name,input_LIMIT,input_unit\n"));
  const auto names = names_of(h);
  CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
  // Every one of runsafe's own names gets the prefix when an input carries it.
  const auto mine = names_of(own);
  const auto carried = names_of(batch_csv_header(mine));
  REQUIRE(carried.size() == 2 * mine.size());
  for (std::size_t i = 0; i < mine.size(); ++i) CHECK(carried[mine.size() + i] == "input_" + mine[i]);
}

TEST_CASE("runsafe batch: an input note column is carried as input_note in the CSV, note in the JSON",
          "[batch][cli]") {
  Fixture fx;
  test::write_file(fx.root / "n.csv", "id,T_eq,ground_class,level,note\nA,0.8,g3,L1,pier P4 retrofitted\n");
  const auto csv = fx.root / "out.csv", jsonl = fx.root / "out.jsonl";
  const auto r = test::run(fmt::format("{} batch '{}' {} -q --out-csv '{}' --out-jsonl '{}'", test::cli(),
                                       (fx.root / "n.csv").string(), fx.cli_data(), csv.string(), jsonl.string()));
  INFO(r.out);
  REQUIRE(r.code == 0);
  const std::string out = test::read_file(csv);
  INFO(out);
  const std::string header = out.substr(0, out.find('\n') + 1);
  CHECK(header == batch_csv_header({"note"}));
  const auto names = names_of(header);
  CHECK(std::count(names.begin(), names.end(), "note") == 1);
  // runsafe's note (the lower-case class) and the input's, each in its own column.
  CHECK_THAT(out, Catch::EndsWith(",ground class 'g3' read as G3,,pier P4 retrofitted\n"));
  const std::string jl = test::read_file(jsonl);
  const auto j = nlohmann::json::parse(jl.substr(0, jl.find('\n')));
  CHECK(j.at("columns") == nlohmann::json{{"note", "pier P4 retrofitted"}});
  CHECK(j.at("note") == "ground class 'g3' read as G3");
}

TEST_CASE("batch: a carried name given twice, or two that would meet in the CSV header, is refused at the header",
          "[batch]") {
  const std::filesystem::path f = "s.csv";
  // Two values of one name: the JSON line's `columns` would keep one.
  const std::string twice = test::thrown_message<InputError>(
      [&] { parse_batch_csv("# a comment\nid,T_eq,ground_class,name,name\nA,0.8,G3,n1,n2\n", f); });
  CHECK(twice == "s.csv:2: header: column 'name' appears twice");
  // `note` is written input_note, which the input also has.
  const std::string clash = test::thrown_message<InputError>(
      [&] { parse_batch_csv("id,T_eq,ground_class,note,input_note\nA,0.8,G3,a,b\n", f); });
  CHECK(clash == "s.csv:1: header: columns 'note' and 'input_note' would both be 'input_note' in the output CSV (an "
                 "input column named as one of runsafe's gets the prefix input_); rename one of them");
  for (const auto& m : {twice, clash}) {
    const std::string ja = translate_message(m, Language::ja);
    INFO(ja);
    CHECK_THAT(ja, Catch::StartsWith("s.csv:") && Catch::Contains("見出し行：") && !Catch::Contains("(英語)"));
  }
  // Names that differ (in case too) are carried, each under its own name.
  const BatchInput ok = parse_batch_csv("id,T_eq,ground_class,name,Name,note\nA,0.8,G3,a,b,c\n", f);
  CHECK(ok.extra_columns == std::vector<std::string>{"name", "Name", "note"});
  CHECK(ok.rows.size() == 1);
}

// batch: strict parsing with line numbers, verdicts equal to single checks, equal requests assessed
// once, the exit-code rule, CSV and JSON-lines output with trace references, the CLI.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "report_fixture.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/error.hpp"

using namespace runsafe;
using runsafe::test::Fixture;

namespace {
const std::filesystem::path kData = std::filesystem::path(RUNSAFE_SOURCE_DIR) / "tests/data/batch";
}

TEST_CASE("batch CSV: valid rows, invalid rows with their line numbers", "[batch]") {
  const BatchInput in = read_batch_csv(kData / "structures.csv");
  REQUIRE(in.rows.size() == 8);
  CHECK(in.rows[0].line == 5);
  CHECK(in.rows[0].id == "V-001");
  CHECK(in.rows[0].teq_s == 0.8);
  CHECK(in.rows[3].id == "V-004, ramp");  // RFC 4180 quoting
  CHECK(in.rows[5].level.empty());        // default level
  CHECK(in.rows.back().line == 18);       // after a blank line
  REQUIRE(in.invalid.size() == 5);
  CHECK(in.invalid[0].line == 11);
  CHECK(in.invalid[0].message.find("column T_eq") != std::string::npos);
  CHECK(in.invalid[0].message.find("\"abc\"") != std::string::npos);
  CHECK(in.invalid[1].line == 12);
  CHECK(in.invalid[2].line == 13);
  CHECK(in.invalid[2].message.find("column id") != std::string::npos);
  CHECK(in.invalid[3].line == 14);
  CHECK(in.invalid[3].message.find("expected 6 fields") != std::string::npos);
  CHECK(in.invalid[4].line == 15);
  CHECK(in.invalid[4].message.find("ground_class") != std::string::npos);

  CHECK_THROWS_WITH(read_batch_csv(kData / "missing_column.csv"), Catch::Contains("missing column(s) T_eq") &&
                                                                   Catch::Contains(":1:"));
  CHECK_THROWS_AS(parse_batch_csv("# only a comment\n"), InputError);
  const BatchInput q = parse_batch_csv("id,T_eq,ground\n\"a\"b,1,G3\nx,\"1.0,G3\n");
  REQUIRE(q.invalid.size() == 2);
  CHECK(q.invalid[1].message.find("unterminated") != std::string::npos);
}

TEST_CASE("batch verdicts equal single checks, equal requests are assessed once", "[batch]") {
  Fixture fx;
  Engine engine(fx.options());
  const BatchInput in = read_batch_csv(kData / "structures.csv");
  std::vector<BatchResult> results;
  BatchRunner runner(engine);
  std::size_t progress_calls = 0;
  const BatchSummary s = runner.run(in, [&](const BatchResult& r) { results.push_back(r); },
                                    [&](std::size_t done, std::size_t total) {
                                      ++progress_calls;
                                      CHECK(done <= total);
                                    });
  REQUIRE(results.size() == 13);
  CHECK(progress_calls >= 1);
  for (std::size_t i = 1; i < results.size(); ++i) CHECK(results[i].line > results[i - 1].line);
  CHECK(s.invalid == 5);
  CHECK(s.total() == 13);
  CHECK(s.assessed == 7);  // V-001 and V-002 are the same request
  CHECK(results[0].entry == results[1].entry);
  Engine single(fx.options());
  for (const auto& r : results) {
    if (r.status == "invalid") continue;
    const auto& row = *std::find_if(in.rows.begin(), in.rows.end(), [&](const BatchRow& x) { return x.line == r.line; });
    const Verdict v = single.assess(test::request(row.edition, row.ground_class, row.level, row.teq_s));
    INFO("line " << r.line << ": " << v.message);
    CHECK(r.status == to_string(v.status));
    CHECK(r.entry->verdict.trace == v.trace);
  }
  const auto at = [&](std::size_t line) {
    return *std::find_if(results.begin(), results.end(), [&](const BatchResult& r) { return r.line == line; });
  };
  CHECK(at(9).status == "not_applicable");  // T_eq 0.05 s is outside the 1999 edition's range
  CHECK(at(16).status == "error");          // unknown ground class G9
  CHECK(at(16).entry->verdict.message.find("G9") != std::string::npos);
  CHECK(s.exit_code() == (s.fail ? 1 : 3));
}

TEST_CASE("batch exit-code rule", "[batch]") {
  BatchSummary s;
  CHECK(s.exit_code() == 3);  // no rows at all
  s.pass = 3;
  CHECK(s.exit_code() == 0);
  s.not_applicable = 1;
  CHECK(s.exit_code() == 2);
  s.invalid = 1;
  CHECK(s.exit_code() == 3);
  s.invalid = 0;
  s.error = 1;
  CHECK(s.exit_code() == 3);
  s.fail = 1;
  CHECK(s.exit_code() == 1);  // a failure outranks everything
}

TEST_CASE("batch output lines: CSV and JSON with trace references", "[batch]") {
  Fixture fx;
  Engine engine(fx.options());
  const BatchInput in = read_batch_csv(kData / "structures.csv");
  BatchRunner runner(engine);
  std::vector<std::string> csv, json;
  std::vector<BatchResult> results;
  runner.run(in, [&](const BatchResult& r) {
    csv.push_back(batch_csv_line(r));
    json.push_back(batch_json_line(r));
    results.push_back(r);
  });
  const std::string header = batch_csv_header();
  const auto columns = std::count(header.begin(), header.end(), ',');
  for (std::size_t i = 0; i < results.size(); ++i) {
    INFO(csv[i]);
    const auto j = nlohmann::json::parse(json[i]);
    CHECK(j.at("line") == results[i].line);
    CHECK(j.at("status") == results[i].status);
    if (results[i].entry) {
      const Trace& t = results[i].entry->verdict.trace;
      CHECK(j.at("trace").at("request_sha256") == t.request_sha256);
      CHECK(j.at("trace").at("edition_sha256") == t.edition_sha256);
      CHECK(j.at("trace").at("data_files").size() == t.data_files.size());
      CHECK(j.at("trace").at("replay").get<std::string>().rfind("runsafe check --", 0) == 0);
      if (results[i].status == "pass" || results[i].status == "fail")
        CHECK(j.at("response").get<double>() == results[i].entry->verdict.response);  // round-trip
      CHECK(csv[i].find(t.request_sha256) != std::string::npos);
    } else {
      CHECK(j.at("message").get<std::string>().rfind(fmt::format("line {}:", results[i].line), 0) == 0);
    }
    // Field count (quoted commas aside): the V-004 id is quoted.
    if (results[i].id.find(',') == std::string::npos && csv[i].find('"') == std::string::npos)
      CHECK(std::count(csv[i].begin(), csv[i].end(), ',') == columns);
  }
}

TEST_CASE("batch rows with a motion file", "[batch]") {
  Fixture fx;
  std::string rec;
  const Motion m = test::synthetic_motion(120, 1.2);
  const auto gal = m.samples_in(AccelUnit::gal);
  for (std::size_t i = 0; i < gal.size(); ++i) rec += fmt::format("{:.4f} {:.6f}\n", 0.01 * static_cast<double>(i), gal[i]);
  test::write_file(fx.root / "site.txt", rec);
  test::write_file(fx.root / "s.csv",
                   "id,T_eq,ground_class,level,edition,motion,motion_units\nA,0.8,,,,site.txt,gal\nB,0.9,,,,nope.txt,gal\n"
                   "C,0.8,,,,site.txt,\n");
  Engine engine(fx.options());
  BatchRunner runner(engine);
  std::vector<BatchResult> rs;
  runner.run(read_batch_csv(fx.root / "s.csv"), [&](const BatchResult& r) { rs.push_back(r); });
  REQUIRE(rs.size() == 3);
  INFO(rs[0].entry->verdict.message);
  CHECK((rs[0].status == "pass" || rs[0].status == "fail"));
  CHECK(rs[0].entry->verdict.trace.request.user_motion);
  CHECK(rs[1].status == "error");
  CHECK(rs[1].entry->verdict.message.find("nope.txt") != std::string::npos);
  // No silent unit: the same file without motion_units is an error row naming the choices.
  CHECK(rs[2].status == "error");
  CHECK(rs[2].entry->verdict.message.find("states no unit") != std::string::npos);
}

TEST_CASE("runsafe batch: outputs, messages with line numbers, exit code", "[batch][cli]") {
  Fixture fx;
  const auto csv = fx.root / "out.csv", jsonl = fx.root / "out.jsonl", traces = fx.root / "traces";
  auto r = test::run(fmt::format("{} batch '{}' {} --out-csv '{}' --out-jsonl '{}' --trace-dir '{}'", test::cli(),
                                 (kData / "structures.csv").string(), fx.cli_data(), csv.string(), jsonl.string(),
                                 traces.string()));
  INFO(r.out);
  const std::string out = test::read_file(csv);
  const bool any_fail = out.find(",fail,") != std::string::npos;
  CHECK(r.code == (any_fail ? 1 : 3));
  CHECK(r.out.find("structures.csv:11: invalid row 'V-007': column T_eq") != std::string::npos);
  CHECK(r.out.find("[") == std::string::npos);  // no progress bar when stderr is not a terminal
  CHECK(std::count(out.begin(), out.end(), '\n') == 14);  // header + 13 rows
  const std::string jl = test::read_file(jsonl);
  CHECK(std::count(jl.begin(), jl.end(), '\n') == 13);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(traces)) ++files;
  CHECK(files == 7);  // one per distinct request
  // A traced row replays with verify.
  const auto first = nlohmann::json::parse(jl.substr(0, jl.find('\n')));
  const auto trace = traces / (first.at("trace").at("request_sha256").get<std::string>() + ".json");
  r = test::run(fmt::format("{} verify '{}' {}", test::cli(), trace.string(), fx.cli_data()));
  CHECK(r.code == 0);

  r = test::run(fmt::format("{} batch '{}' {}", test::cli(), (kData / "missing_column.csv").string(), fx.cli_data()));
  CHECK(r.code == 3);
  CHECK(r.out.find("missing_column.csv:1:") != std::string::npos);
  test::write_file(fx.root / "ok.csv", "id,T_eq,ground_class,level,edition\nA,0.05,G3,L1,rtri-1999-si-sinusoid\n");
  r = test::run(fmt::format("{} batch '{}' {} -q", test::cli(), (fx.root / "ok.csv").string(), fx.cli_data()));
  CHECK(r.code == 2);  // only a not-applicable row
}

TEST_CASE("batch: extra columns carried, ids matched case-insensitively with a note, error rows echoed",
          "[batch][cli]") {
  Fixture fx;
  test::write_file(fx.root / "v.csv",
                   "id,name,T_eq,ground_class,level,edition,remark\n"
                   "VD-101,\"Sakura, P1-P4\",0.8,G3,L1,,first\n"
                   "VD-109,Nara Girder 2,1.1,g3,l1,,lower case\n"
                   "VD-111,Osaka Viaduct,0.9,G6,L1,,unknown class\n"
                   "VD-120,Short row,0.8\n");
  const auto csv = fx.root / "out.csv", jsonl = fx.root / "out.jsonl";
  const auto r = test::run(fmt::format("{} batch '{}' {} --out-csv '{}' --out-jsonl '{}'", test::cli(),
                                       (fx.root / "v.csv").string(), fx.cli_data(), csv.string(), jsonl.string()));
  INFO(r.out);
  // Error rows are echoed on stderr like invalid rows.
  CHECK(r.out.find("v.csv:4: error row 'VD-111': ") != std::string::npos);
  CHECK(r.out.find("v.csv:5: invalid row 'VD-120'") != std::string::npos);
  const std::string out = test::read_file(csv);
  INFO(out);
  CHECK(out.substr(0, out.find('\n')).find(",note,name,remark") != std::string::npos);
  CHECK(out.find(",\"Sakura, P1-P4\",first\n") != std::string::npos);
  CHECK(out.find("ground class 'g3' read as G3; level 'l1' read as L1,Nara Girder 2,lower case") != std::string::npos);
  CHECK(out.find(",Short row,\n") == std::string::npos);  // a short row cannot be split into columns
  // Messages name data files relative to the data directory, never the absolute install path.
  CHECK(out.find(fx.ground.string()) == std::string::npos);
  CHECK(out.find("the ground-class directory") != std::string::npos);
  const std::string jl = test::read_file(jsonl);
  const auto first = nlohmann::json::parse(jl.substr(0, jl.find('\n')));
  CHECK(first.at("columns").at("name") == "Sakura, P1-P4");
  CHECK(first.at("indicative") == true);
  const auto second = nlohmann::json::parse(jl.substr(jl.find('\n') + 1, jl.find('\n', jl.find('\n') + 1) - jl.find('\n') - 1));
  CHECK((second.at("status") == "pass" || second.at("status") == "fail"));
  CHECK(second.at("note") == "ground class 'g3' read as G3; level 'l1' read as L1");
}

// batch: strict parsing with line numbers, verdicts equal to single checks, equal requests assessed
// once, the exit-code rule, CSV and JSON-lines output with trace references, the CLI.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <regex>
#include <nlohmann/json.hpp>

#include "report_fixture.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/error.hpp"
#include "runsafe/summary.hpp"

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

TEST_CASE("batch JSON line: every id is valid JSON text and a plain one is written as it is", "[batch]") {
  // The plain-ASCII fast path of append_batch_json_line and json_escape must give the same text.
  const std::vector<std::pair<std::string, std::string>> ids = {
      {"S-1", "S-1"},         {"a\"b", "a\"b"},   {"back\\slash", "back\\slash"}, {"tab\there", "tab\there"},
      {"c\x01x", "c\x01x"},   {"DEL\x7f", "DEL\x7f"}, {"\xe6\x97\xa5", "\xe6\x97\xa5"}, {"L\xe9", "L\\xE9"},
      {"", ""}};
  for (const auto& [id, expected] : ids) {
    BatchResult r;
    r.line = 7;
    r.id = id;
    r.status = "invalid";
    r.message = "m";
    const std::string line = batch_json_line(r);
    INFO(line);
    const auto j = nlohmann::json::parse(line);
    CHECK(j.at("line") == 7);
    CHECK(j.at("id").get<std::string>() == expected);
  }
  BatchResult plain;
  plain.line = 12;
  plain.id = "S 0.5/x";
  plain.message = "m";
  CHECK(batch_json_line(plain).rfind("{\"line\":12,\"id\":\"S 0.5/x\",", 0) == 0);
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
  CHECK(out.substr(0, out.find('\n')).find(",note,warnings,name,remark") != std::string::npos);
  CHECK(out.find(",\"Sakura, P1-P4\",first\n") != std::string::npos);
  CHECK(out.find("ground class 'g3' read as G3; level 'l1' read as L1,,Nara Girder 2,lower case") != std::string::npos);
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

namespace {
// Everything a parsed row carries, as one text per row (valid and invalid, in file order).
std::vector<std::string> fingerprint(const BatchInput& in) {
  std::vector<std::string> out;
  for (const auto& r : in.rows)
    out.push_back(fmt::format("{}|{}|{}|{}|{}|{}|{}|{}|{}|{}", r.line, r.id, r.teq_s, r.ground_class, r.level,
                              r.edition, r.motion, r.motion_units, fmt::join(r.extra, "/"), r.note));
  for (const auto& r : in.invalid)
    out.push_back(fmt::format("{}|{}|{}|{}", r.line, r.id, r.message, fmt::join(r.extra, "/")));
  std::sort(out.begin(), out.end());
  return out;
}
std::vector<std::string> streamed(const std::filesystem::path& file, std::size_t block_rows) {
  BatchCsvReader reader(file);
  std::vector<std::string> all;
  BatchInput block;
  while (reader.next(block, block_rows)) {
    CHECK(block.extra_columns == reader.extra_columns());
    CHECK(batch_row_count(block) <= block_rows);
    for (auto& f : fingerprint(block)) all.push_back(std::move(f));
  }
  CHECK(reader.bytes_read() >= reader.file_size() - 1);
  std::sort(all.begin(), all.end());
  return all;
}
// The CSV and JSON lines of a whole batch run on `threads` threads, in output order.
std::string csv_and_json(const Fixture& fx, const BatchInput& in, unsigned threads, BatchSummary& s) {
  Engine engine(fx.options());
  BatchRunner runner(engine);
  runner.threads(threads);
  std::string out;
  s = runner.run(in, [&](const BatchResult& r) {
    append_batch_csv_line(out, r);
    append_batch_json_line(out, r);
  });
  return out;
}
}  // namespace

TEST_CASE("batch CSV streamed block by block: the same rows as the whole file", "[batch]") {
  Fixture fx;
  // Quotes spanning lines, an unterminated quote, comments, blank lines, a BOM, invalid rows, and
  // (below) a file longer than the reader's 1 MiB chunk, so records cross chunk boundaries.
  const std::string tricky = "\xEF\xBB\xBF# c\n\nid,T_eq,ground_class,notes\nA,0.8,G3,\"two\nlines\"\n"
                             "B,abc,G3,x\nC,0.9,G3,\"never closed\nD,1.0,g3,y\n,1.1,G3,z\nE,1.2,G3\n";
  test::write_file(fx.root / "t.csv", tricky);
  const auto whole = fingerprint(read_batch_csv(fx.root / "t.csv"));
  REQUIRE(whole.size() == 6);
  for (std::size_t b : {1u, 2u, 4096u}) CHECK(streamed(fx.root / "t.csv", b) == whole);
  std::string big = "id,T_eq,ground_class,level,edition,note\n";
  for (int i = 0; big.size() < (3u << 20) / 2; ++i)
    big += i % 97 == 0 ? fmt::format("Q{},0.{},G3,L1,,\"a\nb, \"\"c\"\"\"\n", i, 1 + i % 9)
                       : fmt::format("R{},{},G3,L1,,n{}\n", i, i % 13 == 0 ? "x" : "0.8", i);
  test::write_file(fx.root / "big.csv", big);
  const auto whole_big = fingerprint(read_batch_csv(fx.root / "big.csv"));
  CHECK(streamed(fx.root / "big.csv", 1000) == whole_big);
  test::write_file(fx.root / "nohead.csv", "# only a comment\n\n");
  CHECK_THROWS_AS(BatchCsvReader(fx.root / "nohead.csv"), InputError);
  CHECK_THROWS_WITH(BatchCsvReader(kData / "missing_column.csv"), Catch::Contains("missing column(s) T_eq"));
}

TEST_CASE("batch output is the same bytes for any thread count", "[batch]") {
  Fixture fx;
  // Distinct and repeated T_eq, invalid rows, not-applicable and error rows, two editions.
  std::string text = "id,T_eq,ground_class,level,edition\n";
  for (int i = 0; i < 60; ++i)
    text += fmt::format("S{},{},{},L1,{}\n", i, i % 7 == 3 ? "0.05" : fmt::format("{}", 0.3 + 0.05 * (i * 7 % 23)),
                        i % 11 == 5 ? "G9" : "G3", i % 2 ? "" : "rtri-1999-si-sinusoid");
  text += "bad,zero,G3,L1,\n";
  const BatchInput in = parse_batch_csv(text, fx.root / "s.csv");
  auto output = [&](unsigned threads, BatchSummary& s) { return csv_and_json(fx, in, threads, s); };
  BatchSummary one, many;
  const std::string ref = output(1, one);
  CHECK(one.assessed > 20);
  CHECK(one.fail + one.pass > 0);
  CHECK(one.not_applicable > 0);
  CHECK(one.error > 0);
  for (unsigned t : {2u, 4u}) {
    CHECK(output(t, many) == ref);
    CHECK(many.total() == one.total());
    CHECK(many.assessed == one.assessed);
  }
}

TEST_CASE("batch with many new requests: the same bytes for any thread count", "[batch]") {
  // More distinct T_eq than the look-ahead queues at once, so the batch thread takes queued jobs
  // from the far end while the workers run theirs; verdicts, order and counts stay the same.
  Fixture fx;
  std::string text = "id,T_eq,ground_class,level,edition\n";
  for (int i = 0; i < 600; ++i) text += fmt::format("S{},{},G3,L1,\n", i, 0.2 + 0.004 * ((i * 37) % 300));
  const BatchInput in = parse_batch_csv(text, fx.root / "m.csv");
  auto output = [&](unsigned threads, BatchSummary& s) { return csv_and_json(fx, in, threads, s); };
  BatchSummary one, many;
  const std::string ref = output(1, one);
  CHECK(one.assessed == 300);
  for (unsigned t : {2u, 3u}) {
    CHECK(output(t, many) == ref);
    CHECK(many.assessed == one.assessed);
    CHECK(many.pass == one.pass);
    CHECK(many.fail == one.fail);
  }
}

TEST_CASE("batch output is the same bytes with the response cache on and off", "[batch][cache]") {
  // The persistent cache (runsafe/response_cache.hpp) in a temporary directory: a cold run stores
  // the responses, a second run takes them from the files; the lines never change.
  Fixture fx;
  std::string text = "id,T_eq,ground_class,level,edition\n";
  for (int i = 0; i < 120; ++i)
    text += fmt::format("S{},{},{},L1,{}\n", i, 0.2 + 0.01 * (i % 60), i % 3 ? "G3" : "G1",
                        i % 2 ? "" : "rtri-1999-si-sinusoid");
  const BatchInput in = parse_batch_csv(text, fx.root / "c.csv");
  BatchSummary s;
  const std::string ref = csv_and_json(fx, in, 2, s);
  test::ScopedResponseCache cache;
  CHECK(csv_and_json(fx, in, 2, s) == ref);  // cold: computed and stored
  CHECK_FALSE(cache.files().empty());
  CHECK(csv_and_json(fx, in, 1, s) == ref);  // warm: from the files
  CHECK(csv_and_json(fx, in, 3, s) == ref);
  CHECK(cache.notes.empty());
}

TEST_CASE("batch without kept traces: the same lines, no trace held", "[batch]") {
  // The CLI drops each verdict's trace once its lines are rendered (unless --trace-dir): the lines
  // carry the trace references already, so they must not change.
  Fixture fx;
  const BatchInput in = read_batch_csv(kData / "structures.csv");
  auto output = [&](bool keep, unsigned threads, std::size_t* with_trace) {
    Engine engine(fx.options());
    BatchRunner runner(engine);
    runner.keep_traces(keep);
    runner.threads(threads);
    std::string out;
    runner.run(in, [&](const BatchResult& r) {
      append_batch_csv_line(out, r);
      append_batch_json_line(out, r);
      if (r.entry && !r.entry->verdict.trace.request_sha256.empty()) ++*with_trace;
    });
    return out;
  };
  std::size_t kept = 0, dropped = 0;
  const std::string ref = output(true, 1, &kept);
  CHECK(kept > 0);
  CHECK(ref.find("\"request_sha256\":\"") != std::string::npos);
  CHECK(output(false, 1, &dropped) == ref);
  CHECK(output(false, 2, &dropped) == ref);
  CHECK(dropped == 0);
}

TEST_CASE("runsafe batch over many row blocks: CSV and JSONL the same for any thread count", "[batch][cli]") {
  // Longer than the CLI's 8,192-row blocks, with invalid rows, a carried column and rows on both
  // sides of the block boundaries: each block's lines are rendered on another thread while the
  // next is assessed, and must land in order.
  Fixture fx;
  std::string text = "id,T_eq,ground_class,level,edition,note\n";
  for (int i = 0; i < 20000; ++i)
    text += i % 1999 == 7 ? fmt::format("B{},x,G3,L1,,bad {}\n", i, i)
                          : fmt::format("S{},{},{},L1,,n{}\n", i, 0.3 + 0.05 * (i % 17), i % 5 ? "G3" : "g3", i % 3);
  test::write_file(fx.root / "s.csv", text);
  auto run = [&](const std::string& extra) {
    const auto csv = fx.root / "o.csv", jsonl = fx.root / "o.jsonl";
    const auto r = test::run(fmt::format("{} batch '{}' {} -q --out-csv '{}' --out-jsonl '{}' {}", test::cli(),
                                         (fx.root / "s.csv").string(), fx.cli_data(), csv.string(),
                                         jsonl.string(), extra));
    return std::to_string(r.code) + "\n" + test::read_file(csv) + "\n--\n" + test::read_file(jsonl);
  };
  const std::string one = run("--threads 1");
  CHECK((one.rfind("1\n", 0) == 0 || one.rfind("3\n", 0) == 0));  // rows fail or are invalid
  CHECK(one.find("\n2008,B2006,invalid,") != std::string::npos);
  CHECK(std::count(one.begin(), one.end(), '\n') == 2 * 20000 + 1 + 2 + 1);
  CHECK(one.find("\n8193,S8191,") != std::string::npos);
  CHECK(run("--threads 2") == one);
  CHECK(run("") == one);
  // A row range that starts inside one block and ends inside another.
  const std::string part = run("--threads 2 --rows 8000:16500");
  const std::string part1 = run("--threads 1 --rows 8000:16500");
  CHECK(part == part1);
  CHECK(part.find("\n8002,S8000,") != std::string::npos);
  CHECK(part.find("S16500,") == std::string::npos);
  // A write error on the writer thread (here: a full device, 10 MB of lines) ends the run with
  // its message, whatever the thread count.
  for (const char* threads : {"--threads 1", "--threads 2"}) {
    const auto r = test::run(fmt::format("RUNSAFE_ALLOW_SPECIAL_OUTPUT=1 {} batch '{}' {} -q --out-csv /dev/full {}",
                                         test::cli(), (fx.root / "s.csv").string(), fx.cli_data(), threads));
    CHECK(r.code == 3);
    CHECK_THAT(r.out, Catch::Contains("cannot write '/dev/full'"));  // (stderr merged)
  }
}

TEST_CASE("runsafe batch --threads and --rows: the same lines as one thread", "[batch][cli]") {
  Fixture fx;
  std::string text = "id,T_eq,ground_class,level,edition\n";
  for (int i = 0; i < 30; ++i) text += fmt::format("S{},{},G3,L1,\n", i, 0.4 + 0.1 * (i % 9));
  text += "bad,x,G3,L1,\n";
  test::write_file(fx.root / "s.csv", text);
  auto run = [&](const std::string& extra) {
    const auto out = fx.root / "o.csv";
    const auto r = test::run(fmt::format("{} batch '{}' {} -q --out-csv '{}' {}", test::cli(),
                                         (fx.root / "s.csv").string(), fx.cli_data(), out.string(), extra));
    return std::to_string(r.code) + "\n" + test::read_file(out);
  };
  const std::string one = run("--threads 1");
  CHECK(run("--threads 3") == one);
  CHECK(run("") == one);
  // Row blocks concatenated in order are the whole output.
  const std::string a = run("--rows 0:10"), b = run("--rows 10:");
  CHECK(a.substr(a.find('\n') + 1) + b.substr(b.find('\n') + 1) == one.substr(one.find('\n') + 1));
}

TEST_CASE("batch: --precision rounds the CSV's numbers, and a motion row keeps its ground class and level",
          "[batch][cli]") {
  runsafe::test::Fixture fx;
  const auto dir = fx.root / "batch-precision";
  std::filesystem::create_directories(dir);
  // A 40 s sine record of 150 gal (period 1 s), stating its unit.
  std::string rec = "# t [s], acc [gal]\n";
  for (int i = 0; i < 4000; ++i)
    rec += fmt::format("{:.2f} {:.6f}\n", 0.01 * i, 150.0 * std::sin(2.0 * 3.141592653589793 * 0.01 * i));
  runsafe::test::write_file(dir / "site.txt", rec);
  runsafe::test::write_file(dir / "rows.csv", "id,T_eq,ground_class,level,motion\nA,0.8,G3,L1,\nB,0.8,G3,L1,site.txt\n"
                                              "C,0.8,,,site.txt\n");
  const auto run = [&](const std::string& extra, const std::string& out) {
    return runsafe::test::run(fmt::format("{} batch '{}' {} --out-csv '{}' --out-jsonl '{}' {}", runsafe::test::cli(),
                                          (dir / "rows.csv").string(), fx.cli_data(), (dir / out).string(),
                                          (dir / (out + ".jsonl")).string(), extra));
  };
  auto r = run("", "full.csv");
  INFO(r.out);
  REQUIRE(r.code <= 1);
  r = run("--precision 3", "p3.csv");
  REQUIRE(r.code <= 1);
  const std::string full = runsafe::test::read_file(dir / "full.csv"), p3 = runsafe::test::read_file(dir / "p3.csv");
  INFO(full << p3);
  // Row A: response 138.2… at full precision, 138 at 3 digits; the JSON lines are the same.
  const std::regex row_a("\n2,A,(pass|fail),[^,]*,G3,L1,0.8,SI,([^,]*),([^,]*),cm/s,([^,]*),([^,]*),");
  std::smatch mf, m3;
  REQUIRE(std::regex_search(full, mf, row_a));
  REQUIRE(std::regex_search(p3, m3, row_a));
  CHECK(mf[2].str().size() > 6);
  CHECK(m3[2].str() == runsafe::display_number(std::stod(mf[2].str()), 3));
  CHECK(m3[4].str() == runsafe::display_number(std::stod(mf[4].str()), 3));
  CHECK(runsafe::test::read_file(dir / "full.csv.jsonl") == runsafe::test::read_file(dir / "p3.csv.jsonl"));
  // Row B (a motion row with a class and level): both kept in the CSV and the JSON request.
  CHECK(std::regex_search(full, std::regex("\n3,B,(pass|fail),[^,]*,G3,L1,0.8,SI,")));
  const std::string jl = runsafe::test::read_file(dir / "full.csv.jsonl");
  CHECK(jl.find("\"ground_class\":\"G3\",\"level\":\"L1\",\"teq_s\":0.8,\"motion\":\"site.txt\"") != std::string::npos);
  CHECK(jl.find("--motion site.txt --ground G3 --level L1") != std::string::npos);
  // Row C leaves them empty: empty (the level is not known, as check says).
  CHECK(std::regex_search(full, std::regex("\n4,C,(pass|fail),[^,]*,,,0.8,SI,")));
  // --precision out of range is a usage error.
  CHECK(run("--precision 0", "bad.csv").code == 64);
}

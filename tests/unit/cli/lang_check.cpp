// The verdict summary of `check` and what `verify` says of a trace, in English and Japanese, from
// the message catalogue's check.*, verify.* and data_status.* rows (messages_output.cpp): each
// line of the output is its row filled in, in the output's language, so one row holds each text in
// both languages; every such row has its two texts and every argument either needs.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "../report_fixture.hpp"
#include "cli_run.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/trace.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

std::string row(const std::string& id, Language lang, const MessageArgs& args = {}) {
  return message_text(id, args, lang);
}

// The lines of `text`.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < text.size();) {
    const auto nl = text.find('\n', i);
    v.push_back(text.substr(i, nl - i));
    i = nl == std::string::npos ? text.size() : nl + 1;
  }
  return v;
}

bool has_line(const std::string& text, const std::string& line) {
  const auto v = lines(text);
  return std::find(v.begin(), v.end(), line) != v.end();
}

bool has_line_starting(const std::string& text, const std::string& head) {
  for (const auto& l : lines(text))
    if (l.rfind(head, 0) == 0) return true;
  return false;
}

}  // namespace

TEST_CASE("message catalogue: the rows of check's summary and verify's lines have both languages",
          "[cli][messages]") {
  // Every argument any of these rows names (message_text refuses a row that needs another).
  MessageArgs args;
  for (const char* k : {"edition", "title", "status", "index", "ground", "level", "spectra", "vehicle", "teq",
                        "names", "warning", "label", "file", "description", "response", "unit", "rule", "motions",
                        "n", "limit", "utilisation", "margin", "headline", "text", "steps", "files", "n_files",
                        "sha256", "comparison", "cause", "recorded", "replayed", "differences"})
    args.emplace_back(k, std::string("<") + k + ">");
  int rows = 0;
  for (const auto& id : message_ids()) {
    if (id.rfind("check.", 0) != 0 && id.rfind("verify.", 0) != 0 && id.rfind("data_status.", 0) != 0) continue;
    INFO(id);
    const std::string en = row(id, Language::en, args), ja = row(id, Language::ja, args);
    CHECK_FALSE(en.empty());
    CHECK_FALSE(ja.empty());
    CHECK(ja != en);
    CHECK(ja.find("(英語)") == std::string::npos);
    ++rows;
  }
  CHECK(rows >= 39);  // the rows of this commit
  // The data statuses: the English is the status id itself.
  for (const char* s : {"printed", "digitised", "transcribed-unverified", "reconstructed", "derived", "fixture"})
    CHECK(row(std::string("data_status.") + s, Language::en) == s);
}

TEST_CASE("check --lang ja: each line of the summary is the catalogue row of the English line",
          "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-check");
  for (const Language lang : {Language::en, Language::ja}) {
    const std::string flag = lang == Language::ja ? " --lang ja" : "";
    INFO(flag);
    // Design motions: the data status of limit and spectra, the structure, a motion with its file,
    // response, limit, utilisation, verdict and trace lines.
    const auto d = test::run_cli_command("check --ground G3 --teq 0.8" + flag, dir / "d.txt");
    INFO(d.out << d.err);
    REQUIRE(d.rc == 0);
    CHECK(has_line(d.out, row("check.data_spectra", lang,
                              {{"status", row("data_status.derived", lang)},
                               {"index", "SI"},
                               {"ground", "G3"},
                               {"level", "L1"},
                               {"spectra", row("data_status.transcribed-unverified", lang)}})));
    CHECK(has_line(d.out, row("check.vehicle", lang, {{"vehicle", "multibody 1.1.0"}})));
    CHECK(has_line(d.out, row("check.structure.design", lang, {{"teq", "0.8"}}) +
                              row("check.structure.ground", lang, {{"ground", "G3"}}) +
                              row("check.structure.level", lang, {{"level", "L1"}})));
    CHECK(has_line_starting(d.out, row("check.motion.design_file", lang,
                                       {{"label", "G3-L1-1"}, {"file", "G3_L1_1.csv"}, {"description", ""}})));
    CHECK(has_line(d.out, row("check.response", lang,
                              {{"index", "SI"},
                               {"response", "113.1"},
                               {"unit", "cm/s"},
                               {"rule", row("compare.rule.max", lang)},
                               {"motions", "3 motions"},
                               {"n", "3"}})));
    CHECK(has_line(d.out, row("check.limit", lang, {{"index", "SI"}, {"limit", "176.7"}, {"unit", "cm/s"}})));
    CHECK(has_line(d.out, row("check.utilisation", lang, {{"utilisation", "0.64"}, {"margin", "63.6"}, {"unit", "cm/s"}})));
    CHECK(has_line(d.out, row("check.continued", lang, {{"text", "SI = 113.1 cm/s <= SI_L = 176.7 cm/s"}})));
    CHECK(has_line_starting(d.out, row("check.trace", lang,
                                       {{"steps", "6 steps"}, {"files", "6 data files"}, {"n", "6"}, {"n_files", "6"},
                                        {"sha256", ""}})));
    // Two site records, one read in g (a plausibility warning: on the verdict and on stderr),
    // without --level (the steps' warning and the hint on stderr).
    const std::string m = test::source_path("ground_classes/motions/G3_L1_1.csv").string();
    const std::string m2 = test::source_path("ground_classes/motions/G3_L1_2.csv").string();
    const auto u = test::run_cli_command("check --teq 0.8 --ground G3 --motion '" + m + "' --motion '" + m2 +
                                             "' --motion-units g --motion-units gal" + flag,
                                         dir / "u.txt");
    INFO(u.out << u.err);
    CHECK(u.rc == 1);
    CHECK(has_line(u.out, row("check.data", lang, {{"status", row("data_status.derived", lang)}, {"index", "SI"}})));
    CHECK(has_line(u.out, row("check.structure.records", lang,
                              {{"teq", "0.8"},
                               {"names", "G3_L1_1.csv" + row("check.list_separator", lang) + "G3_L1_2.csv"}}) +
                              row("check.structure.site_class", lang, {{"ground", "G3"}})));
    CHECK(has_line_starting(u.out, row("check.motion.record", lang, {{"label", "G3_L1_2.csv"}, {"description", ""}})));
    CHECK(has_line_starting(u.out, row("check.step_warning", lang, {{"warning", ""}})));
    CHECK(has_line_starting(u.out, row("check.verdict_warning", lang, {{"warning", ""}})));
    CHECK(has_line_starting(u.out, row("check.continued", lang,
                                       {{"text", row("verdict.rests_on_warnings", lang,
                                                     {{"verdict", verdict_word("fail", lang)},
                                                      {"warnings", "1 plausibility warning"},
                                                      {"count", "1"}})}})));
    CHECK(has_line_starting(u.err, row("check.warning", lang, {{"warning", ""}})));
    CHECK(has_line(u.err, row("check.hint_level", lang, {{"level", "L1"}})));
    // An error: stdout points to stderr.
    const auto e = test::run_cli_command("check --teq 0.8 --ground G3 --edition nosuch" + flag, dir / "e.txt");
    CHECK(e.rc == 3);
    CHECK(has_line(e.out, row("check.edition", lang, {{"edition", "nosuch"}})));
    CHECK(has_line(e.out, row("check.error_on_stderr", lang)));
  }
}

TEST_CASE("verify --lang ja: what it says of a trace is the catalogue's verify.* rows", "[cli][messages]") {
  const fs::path dir = test::temp_dir("lang-verify-trace");
  const fs::path trace = dir / "t.json", edited = dir / "edited.json";
  REQUIRE(test::run_cli_command("check --ground G3 --teq 0.8 -q --json '" + trace.string() + "'", dir / "c.txt").rc == 0);
  const Trace t = trace_from_json(test::read_file(trace));
  nlohmann::json j = nlohmann::json::parse(test::read_file(trace));
  // Keys the reader does not know: said on stderr (seven: five listed, "and 2 more").
  const fs::path extra = dir / "extra.json";
  nlohmann::json x = j;
  for (const char* k : {"time", "u1", "u2", "u3", "u4", "u5", "u6"}) x[k] = 1;
  test::write_file(extra, x.dump(1));
  j["verdict"]["status"] = "fail";
  test::write_file(edited, j.dump(1));
  for (const Language lang : {Language::en, Language::ja}) {
    const std::string flag = lang == Language::ja ? " --lang ja" : "";
    const auto ok = test::run_cli_command("verify '" + trace.string() + "'" + flag, dir / "v.txt");
    INFO(ok.out << ok.err);
    CHECK(ok.rc == 0);
    CHECK(ok.out == row("verify.reproduced", lang,
                        {{"headline", verdict_headline(t, lang)},
                         {"comparison", verdict_comparison(t, {4, lang, {}})},
                         {"steps", "6 steps"},
                         {"files", "6 data files"},
                         {"n", "6"},
                         {"n_files", "6"}}) +
                        "\n");
    const auto unread = test::run_cli_command("verify '" + extra.string() + "'" + flag, dir / "x.txt");
    INFO(unread.err);
    CHECK(unread.rc == 0);
    // In the key order of the JSON object (sorted); a key stays as written ("time", not 時刻).
    const std::string keys = "time, u1, u2, u3, u4" + row("verify.more_keys", lang, {{"n", "2"}});
    CHECK(unread.err == row("check.warning", lang,
                            {{"warning", row("verify.unread_keys", lang, {{"file", extra.string()}}) + keys}}) +
                            "\n");
    if (lang == Language::en)
      CHECK(unread.err == "runsafe: warning: " + extra.string() +
                              ": not part of the trace schema, neither read nor verified: time, u1, u2, u3, u4 and 2 "
                              "more\n");
    const auto bad = test::run_cli_command("verify '" + edited.string() + "'" + flag, dir / "b.txt");
    INFO(bad.out << bad.err);
    CHECK(bad.rc == 1);
    const auto l = lines(bad.out);
    REQUIRE(l.size() >= 3);
    CHECK(l[0].rfind(row("verify.not_reproduced", lang, {{"cause", ""}}), 0) == 0);
    CHECK(l[1] == row("verify.differences", lang,
                      {{"recorded", lang == Language::ja ? verdict_word("fail", lang) : "fail"},
                       {"replayed", lang == Language::ja ? verdict_word("pass", lang) : "pass"},
                       {"differences", "1 difference"},
                       {"n", "1"}}));
  }
}

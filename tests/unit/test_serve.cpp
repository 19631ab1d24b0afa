// runsafe serve (serve/, docs/http-api.md): a server started by the test on a free loopback port.
// Every endpoint; every answer of the assessment endpoints equals, bit for bit, what the CLI writes
// for the same request; bad requests get a clear JSON error and the server goes on answering; the
// limits (body, record, grid, queue, time) hold.
// This file: every endpoint against the CLI, bad requests, the audit bundle; the queue, time
// limit, loopback, SIGTERM and bounded-load cases are in serve/limits_and_lifecycle.cpp, the page
// in headless Chromium in serve/page_verdict.cpp; their shared helpers in serve/serve_cli.hpp.
#include <catch2/catch.hpp>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <iostream>
#include <mutex>
#include <thread>

#include "report_fixture.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/serve/server.hpp"
#include "serve/chromium_driver.hpp"
#include "serve/serve_test_support.hpp"
#include "serve/serve_cli.hpp"

using nlohmann::json;
using runsafe::serve::ServerOptions;
using runsafe::test::ServeFixture;

namespace {

// The CLI's output with the data directories named as the server names them in its answers (by
// their last component: no absolute path of the server's machine goes out).
std::string relative_dirs(std::string out) {
  for (const char* d : {"ground_classes", "provisions"}) {
    const std::string abs = runsafe::test::source_path(d).string();
    for (auto p = out.find(abs); p != std::string::npos; p = out.find(abs, p)) out.replace(p, abs.size(), d);
  }
  return out;
}

// The status the API gives for a CLI exit code of `check`.
int status_for_exit(int code) { return code <= 1 ? 200 : code == 2 ? 422 : 400; }


}  // namespace

TEST_CASE("GET endpoints: health, editions, grounds and the page", "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  auto r = c.Get("/api/health");
  REQUIRE(r);
  CHECK(r->status == 200);
  const json h = json::parse(r->body);
  CHECK(h["status"] == "ok");
  CHECK(h["workers"].get<int>() >= 1);
  CHECK(h["limits"]["max_body_bytes"].get<std::size_t>() == fx.options.max_body_bytes);

  r = c.Get("/api/editions");
  REQUIRE(r);
  CHECK(r->status == 200);
  const json e = json::parse(r->body);
  runsafe::Engine engine(fx.options.engine);
  CHECK(e["default_edition"] == engine.editions().default_edition());
  REQUIRE(e["editions"].size() == engine.editions().ids().size());
  for (std::size_t i = 0; i < e["editions"].size(); ++i) {
    CHECK(e["editions"][i]["id"] == engine.editions().ids()[i]);
    CHECK(e["editions"][i].contains("status"));
    CHECK(e["editions"][i]["basis_vehicle"] == engine.editions().at(engine.editions().ids()[i]).basis_vehicle);
  }

  r = c.Get("/api/grounds");
  REQUIRE(r);
  CHECK(r->status == 200);
  const json g = json::parse(r->body);
  bool g3 = false;
  for (const auto& k : g["classes"])
    if (k["id"] == "G3") {
      g3 = true;
      CHECK(k["levels"][0]["id"] == "L1");
      CHECK(k["levels"][0]["motions"].size() == 3);
      CHECK(k["levels"][0]["status"] == "transcribed-unverified");
    }
  CHECK(g3);

  r = c.Get("/");
  REQUIRE(r);
  CHECK(r->status == 200);
  CHECK(r->get_header_value("Content-Type").find("text/html") == 0);
  CHECK(r->get_header_value("Content-Security-Policy").find("default-src 'none'") != std::string::npos);
  // Self-contained: nothing is loaded from another origin.
  for (const char* ext : {"src=\"http", "href=\"http", "src='http", "url(http", "//cdn", "import("})
    CHECK(r->body.find(ext) == std::string::npos);
}

TEST_CASE("POST /api/check gives the trace of runsafe check --json, bit for bit, with the CLI's status class",
          "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  struct Case {
    json body;
    std::string args;
  };
  const std::vector<Case> cases = {
      {{{"ground_class", "G3"}, {"level", "L1"}, {"teq_s", 0.8}}, "--ground G3 --level L1 --teq 0.8"},
      {{{"ground", "G1"}, {"teq", "1.2"}}, "--ground G1 --teq 1.2"},
      {{{"edition", "rtri-1999-si-sinusoid"}, {"ground_class", "G5"}, {"teq_s", 0.35}},
       "--edition rtri-1999-si-sinusoid --ground G5 --teq 0.35"},
      {{{"ground_class", "G3"}, {"teq_s", 9.5}}, "--ground G3 --teq 9.5"},             // outside T_eq range
      {{{"ground_class", "G3"}, {"level", "L2"}, {"teq_s", 0.8}}, "--ground G3 --level L2 --teq 0.8"},
      {{{"ground_class", "G9"}, {"teq_s", 0.8}}, "--ground G9 --teq 0.8"},             // error verdict
  };
  std::set<int> statuses;
  for (const auto& k : cases) {
    INFO(k.args);
    const auto expected = cli("check " + k.args + " --json -");
    const auto r = c.Post("/api/check", k.body.dump(), "application/json");
    REQUIRE(r);
    INFO(r->body.substr(0, 600));
    CHECK(r->status == status_for_exit(expected.code));
    statuses.insert(r->status);
    CHECK(r->get_header_value("X-Runsafe-Exit-Code") == std::to_string(expected.code));
    if (r->status == 200) {
      CHECK(r->body == expected.out);  // bit for bit
    } else {
      const json j = json::parse(r->body);
      CHECK(j["error"]["class"] == (r->status == 422 ? "not_applicable" : "input"));
      CHECK(j["error"]["cli_exit_code"] == expected.code);
      CHECK(j["trace"] == json::parse(relative_dirs(expected.out)));
      CHECK(j["error"]["message"] == j["trace"]["verdict"]["message"]);
      // The server's layout is not shown: no absolute data path (here "<data>/ground_classes").
      CHECK(j["error"]["message"].get<std::string>().find(RUNSAFE_SOURCE_DIR) == std::string::npos);
    }
  }
  CHECK(statuses.count(200));
  CHECK(statuses.count(422));
  CHECK(statuses.count(400));
}

TEST_CASE("POST /api/check?view=summary adds the CLI's verdict text, headline and governing motion", "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  const auto r = c.Post("/api/check?view=summary", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json");
  REQUIRE(r);
  REQUIRE(r->status == 200);
  const json j = json::parse(r->body);
  // The CLI's summary, word for word (its stdout without --json).
  const auto text = cli("check --ground G3 --teq 0.8");
  CHECK(j["summary"] == text.out);
  CHECK(j["headline"].get<std::string>().find("indicative") != std::string::npos);
  CHECK(text.out.find("verdict   " + j["headline"].get<std::string>()) != std::string::npos);
  CHECK(j["trace"] == json::parse(cli("check --ground G3 --teq 0.8 --json -").out));
  // The car behind the limit (issue 21): the default edition names one, as its trace does.
  CHECK_FALSE(j["vehicle"].get<std::string>().empty());
  CHECK(j["vehicle"] == j["trace"]["edition"]["vehicle"]);
  CHECK(text.out.find("vehicle   " + j["vehicle"].get<std::string>() + " — ") != std::string::npos);
  // Governing motion: the largest of the trace's motion responses, which is the verdict's (max).
  double largest = 0.0;
  for (const auto& m : j["trace"]["motions"]) largest = std::max(largest, m["response"].get<double>());
  CHECK(j["governing_motion"]["response"].get<double>() == largest);
  CHECK(j["trace"]["verdict"]["response"].get<double>() == largest);
}

TEST_CASE("an uploaded record is read from memory as runsafe check --motion reads the file", "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  const auto file = runsafe::test::record("kobe1995_jma_kobe_ns/kob.ns");
  const std::string text = runsafe::test::read_file(file);
  const auto dir = runsafe::test::temp_dir("serve-rec");
  const auto copy = dir / "kob.ns";  // same name as the upload: the trace records the name
  runsafe::test::write_file(copy, text);
  const auto expected = cli(fmt::format("check --teq 0.8 --motion '{}' --motion-units gal --json -", copy.string()));
  json body = {{"teq_s", 0.8}, {"motion", text}, {"motion_name", "kob.ns"}, {"motion_units", "gal"}};
  const auto r = c.Post("/api/check", body.dump(), "application/json");
  REQUIRE(r);
  INFO(r->body.substr(0, 400));
  CHECK(r->status == status_for_exit(expected.code));
  if (r->status == 200) CHECK(r->body == expected.out);
  else CHECK(json::parse(r->body)["trace"] == json::parse(expected.out));
  CHECK(json::parse(expected.out)["request"]["user_motion"] == true);
  std::filesystem::remove_all(dir);
}

TEST_CASE("POST /api/compare is runsafe compare --json, bit for bit", "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  const auto expected = cli("compare --ground G3 --teq 0.8 --all --json -");  // the API: every edition
  REQUIRE(expected.code == 0);
  const auto r = c.Post("/api/compare", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json");
  REQUIRE(r);
  CHECK(r->status == 200);
  CHECK(r->body == expected.out);
  const auto bad = c.Post("/api/compare", R"({"ground": "G9", "teq": 0.8})", "application/json");
  const json e = error_of(bad);
  CHECK(bad->status == 400);
  CHECK(e["cli_exit_code"] == 3);
  CHECK(json::parse(bad->body)["traces"] == json::parse(relative_dirs(cli("compare --ground G9 --teq 0.8 --all --json -").out)));
  // The page's Japanese view of an error (issue 22): message_ja from the message catalogue.
  CHECK(e["message_ja"].get<std::string>().find("地盤種別 'G9' は") != std::string::npos);
  CHECK(e["message_ja"].get<std::string>().find("(英語)") == std::string::npos);
  const json teq = error_of(c.Post("/api/check", R"({"ground_class": "G3", "teq_s": "0,8"})", "application/json"));
  INFO(teq.dump());
  CHECK(teq["message_ja"].get<std::string>().find("(英語)") == std::string::npos);
}

TEST_CASE("POST /api/nomogram: SVG and CSV are runsafe nomogram's, JSON holds the same curves", "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  const std::string grid = "--teq-min 0.2 --teq-max 1.6 --teq-step 0.05";
  const json req = {{"ground", "G3"}, {"teq_min", 0.2}, {"teq_max", 1.6}, {"teq_step", 0.05}, {"mark", "0.8,113"}};
  for (const char* fmt_name : {"svg", "csv"}) {
    INFO(fmt_name);
    json b = req;
    b["format"] = fmt_name;
    const auto expected = cli(fmt::format("nomogram --ground G3 {} --mark 0.8,113 --{} - -q", grid, fmt_name));
    REQUIRE(expected.code == 0);
    const auto r = c.Post("/api/nomogram", b.dump(), "application/json");
    REQUIRE(r);
    CHECK(r->status == 200);
    CHECK(r->body == expected.out);
  }
  // JSON: a second request hits the cache (same curves, a new mark); the curve at 0.8 s is the
  // response /api/check reports at 0.8 s, to the last bit.
  json b = req;
  b["mark"] = json::array({0.8, 50.0});
  const auto r = c.Post("/api/nomogram", b.dump(), "application/json");
  REQUIRE(r);
  REQUIRE(r->status == 200);
  const json n = json::parse(r->body);
  CHECK(n["mark"]["value"] == 50.0);
  REQUIRE(n["responses"].size() == 1);
  const auto& curve = n["responses"][0];
  CHECK(curve["ground_class"] == "G3");
  const auto t = json::parse(c.Post("/api/check", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json")->body);
  bool found = false;
  for (std::size_t i = 0; i < curve["teq"].size(); ++i)
    if (curve["teq"][i].get<double>() == 0.8) {
      found = true;
      CHECK(curve["combined"][i].get<double>() == t["verdict"]["response"].get<double>());
    }
  CHECK(found);
  CHECK(!n["limits"].empty());
}

TEST_CASE("POST /api/report is runsafe report of the check's trace, bit for bit", "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  const auto dir = runsafe::test::temp_dir("serve-report");
  const auto trace = dir / "t.json";
  REQUIRE(cli(fmt::format("check --ground G3 --teq 0.8 --json '{}' -q", trace.string())).code <= 1);
  const auto expected = cli(fmt::format("report '{}' --ground G3 --project P1 --html - -q", trace.string()));
  REQUIRE(expected.code == 0);
  const auto r = c.Post("/api/report",
                        R"({"ground_class": "G3", "teq_s": 0.8, "figure_ground_classes": ["G3"], "title": {"project": "P1"}})",
                        "application/json");
  REQUIRE(r);
  CHECK(r->status == 200);
  CHECK(r->get_header_value("Content-Type").find("text/html") == 0);
  CHECK(r->body == expected.out);
  std::filesystem::remove_all(dir);
}

TEST_CASE("bad requests get a clear JSON error and the server goes on answering", "[serve]") {
  ServeFixture fx;
  auto c = fx.client();
  struct Bad {
    std::string path, body;
    int status;
    std::string cls, says;
  };
  const std::vector<Bad> cases = {
      {"/api/check", "{\"ground_class\": \"G3\", \"teq_s\": 0.8", 400, "usage", "not valid JSON"},
      {"/api/check", "[1, 2]", 400, "usage", "expected a JSON object"},
      {"/api/check", R"({"ground_class": "G3", "teq_s": NaN})", 400, "usage", "not valid JSON"},
      {"/api/check", R"({"ground_class": "G3", "teq_s": 0.8, "teqq": 1})", 400, "usage", "unknown field \"teqq\""},
      {"/api/check", R"({"ground_class": "G3"})", 400, "usage", "\"teq_s\" (T_eq [s]) is required"},
      {"/api/check", R"({"ground_class": "G3", "teq_s": -0.5})", 400, "input", "teq_s: expected a period in s > 0, got \"-0.5\""},
      {"/api/check", R"({"ground_class": "G3", "teq_s": 0})", 400, "input", "expected a period in s > 0"},
      {"/api/check", R"({"ground_class": "G3", "teq": "NaN"})", 400, "input", "teq: expected a period in s > 0, got \"NaN\""},
      {"/api/check", R"({"ground_class": "G3", "teq_s": true})", 400, "usage", "must be a number"},
      {"/api/check", R"({"ground_class": "G3", "teq_s": 1e999})", 400, "usage", "not valid JSON"},
      {"/api/check", R"({"ground_class": "G3", "ground": "G1", "teq_s": 0.8})", 400, "usage", "not both"},
      {"/api/check", R"({"teq_s": 0.8})", 400, "usage", "give \"ground_class\""},
      {"/api/check", R"({"ground_class": "G3", "teq_s": 0.8, "motion_dt": 0.01})", 400, "usage", "only for an uploaded record"},
      {"/api/check", R"({"teq_s": 0.8, "motion": "1\n2\nnot a number\n", "motion_name": "bad.txt", "motion_units": "gal", "motion_dt": 0.01})",
       400, "input", "bad.txt:3"},
      {"/api/check", R"({"teq_s": 0.8, "motion": "x", "motion_name": "../../etc/passwd"})", 400, "usage", "without directories"},
      // Review 2026-12-24 §9: a NUL was accepted into the trace's motion_source.
      {"/api/check", R"({"teq_s": 0.8, "motion": "x", "motion_name": "a\u0000b.txt"})", 400, "usage", "control characters"},
      {"/api/check", R"({"teq_s": 0.8, "motion": "x", "motion_name": "a\nverdict PASS"})", 400, "usage", "control characters"},
      {"/api/check", R"({"teq_s": 0.8, "motion": "0.1\n0.2\n", "motion_units": "furlongs"})", 400, "input", "furlongs"},
      {"/api/check?verbose=1", R"({"ground_class": "G3", "teq_s": 0.8})", 400, "usage", "unknown query parameter"},
      {"/api/nomogram", R"({"teq_step": 0.00001})", 400, "input", "max_grid_points"},
      {"/api/nomogram", R"({"teq_min": 2, "teq_max": 1})", 400, "input", ""},
      {"/api/nomogram", R"({"mark": "0.8"})", 400, "input", "mark: expected TEQ,VALUE"},
      {"/api/nomogram", R"({"editions": ["no-such-edition"]})", 400, "input", "no-such-edition"},
      {"/api/nomogram", R"({"editions": ["rtri-2006-si-desgin-multibody"]})", 400, "input",
       "unknown edition 'rtri-2006-si-desgin-multibody' (did you mean rtri-2006-si-design-multibody? known: "},
      {"/api/nomogram", R"({"format": "png"})", 400, "usage", "json, svg or csv"},
      {"/api/compare", R"({"teq_s": 0.8})", 400, "usage", "ground_class"},
      {"/api/report", R"({"ground_class": "G3", "teq_s": 0.8, "title": {"author": "x"}})", 400, "usage", "unknown key \"author\""},
      {"/api/nowhere", "{}", 404, "not_found", "no endpoint POST /api/nowhere"},
  };
  for (const auto& k : cases) {
    INFO(k.path << " " << k.body);
    const auto r = c.Post(k.path, k.body, "application/json");
    const json e = error_of(r);
    CHECK(r->status == k.status);
    if (!k.cls.empty()) CHECK(e["class"] == k.cls);
    CHECK(e["message"].get<std::string>().find(k.says) != std::string::npos);
    CHECK(fx.healthy());
  }
  // The page's Japanese view of the motion_name refusals: the catalogue's rows, not "(英語) ...".
  for (const auto& [name, ja] : {std::pair{R"("a\u0000b.txt")", "項目 \"motion_name\" に制御文字"},
                                 std::pair{R"("../x.txt")", "項目 \"motion_name\" はディレクトリを含まない"}}) {
    const json e = error_of(c.Post(
        "/api/check", std::string(R"({"teq_s": 0.8, "motion": "x", "motion_name": )") + name + "}", "application/json"));
    INFO(e.dump());
    CHECK(e["message_ja"].get<std::string>().find("(英語)") == std::string::npos);
    CHECK(e["message_ja"].get<std::string>().find(ja) != std::string::npos);
  }
  // Wrong method, and an oversize body (rejected before it is read).
  auto r = c.Get("/api/check");
  CHECK(error_of(r)["class"] == "method");
  CHECK(r->status == 405);
  r = c.Post("/api/check", std::string(fx.options.max_body_bytes + 1, ' '), "application/json");
  CHECK(error_of(r)["class"] == "too_large");
  CHECK(r->status == 413);
  CHECK(fx.healthy());
  // An uploaded record over its own limit (the body is within its limit).
  json big = {{"teq_s", 0.8}, {"motion", std::string(fx.options.max_record_bytes + 1, '1')}};
  r = c.Post("/api/check", big.dump(), "application/json");
  CHECK(error_of(r)["message"].get<std::string>().find("max_record_bytes") != std::string::npos);
  CHECK(r->status == 413);
  CHECK(fx.healthy());
}

TEST_CASE("POST /api/bundle answers with the check's audit bundle, which verify accepts", "[serve][bundle]") {
  ServeFixture fx;
  auto c = fx.client();
  const auto r = c.Post("/api/bundle", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json");
  REQUIRE(r);
  INFO(r->body.substr(0, 300));
  REQUIRE(r->status == 200);
  CHECK(r->get_header_value("Content-Type") == "application/x-tar");
  CHECK(r->get_header_value("Content-Disposition").find("check.rsb") != std::string::npos);
  CHECK(r->body.rfind("RUNSAFE-BUNDLE", 0) == 0);
  const auto dir = runsafe::test::temp_dir("serve-bundle");
  runsafe::test::write_file(dir / "check.rsb", r->body);
  const auto v = cli(fmt::format("verify '{}'", (dir / "check.rsb").string()));
  INFO(v.out);
  CHECK(v.code == 0);
  // An uploaded record has no file to bundle: a clear 400.
  const auto up = c.Post("/api/bundle", R"({"teq_s": 0.8, "motion": "0.0\n1.0\n", "motion_units": "gal", "motion_dt": 0.01})",
                         "application/json");
  const json e = error_of(up);
  CHECK(e["status"] == 400);
  CHECK(e["message"].get<std::string>().find("design motions") != std::string::npos);
  std::filesystem::remove_all(dir);
}

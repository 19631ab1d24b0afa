// runsafe serve (serve/, docs/http-api.md): a server started by the test on a free loopback port.
// Every endpoint; every answer of the assessment endpoints equals, bit for bit, what the CLI writes
// for the same request; bad requests get a clear JSON error and the server goes on answering; the
// limits (body, record, grid, queue, time) hold.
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

using nlohmann::json;
using runsafe::serve::ServerOptions;
using runsafe::test::ServeFixture;

namespace {

// The CLI on the same data as the fixture's server (built-in plugins: the trace names them).
std::string cli_data() {
  return fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'",
                     runsafe::test::source_path("provisions").string(),
                     runsafe::test::source_path("ground_classes").string());
}

runsafe::test::Run cli(const std::string& args) {
  return runsafe::test::run(fmt::format("{} {} {}", runsafe::test::cli(), args, cli_data()), false);
}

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

json error_of(const httplib::Result& r) {
  REQUIRE(r);
  INFO(r->body);
  const json j = json::parse(r->body);
  REQUIRE(j.contains("error"));
  CHECK(j["error"]["status"] == r->status);
  CHECK(!j["error"]["message"].get<std::string>().empty());
  return j["error"];
}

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

TEST_CASE("a full worker queue answers 503 with Retry-After and the server recovers", "[serve]") {
  std::mutex m;
  std::condition_variable cv;
  bool hold = true, entered = false;
  ServerOptions o = ServeFixture::default_options();
  o.workers = 1;
  o.max_queued = 0;
  o.time_limit_s = 20;
  o.before_job = [&] {
    std::unique_lock lock(m);
    entered = true;
    cv.notify_all();
    cv.wait(lock, [&] { return !hold; });
  };
  ServeFixture fx(o);
  auto first = std::async(std::launch::async, [&] {
    auto c = fx.client();
    auto r = c.Post("/api/check", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json");
    return r ? r->status : -1;
  });
  {
    std::unique_lock lock(m);
    REQUIRE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return entered; }));
  }
  auto c = fx.client();
  auto r = c.Post("/api/check", R"({"ground_class": "G3", "teq_s": 0.9})", "application/json");
  const json e = error_of(r);
  CHECK(r->status == 503);
  CHECK(e["class"] == "busy");
  CHECK(r->get_header_value("Retry-After") == "1");
  CHECK(fx.healthy());  // health needs no worker
  {
    std::lock_guard lock(m);
    hold = false;
  }
  cv.notify_all();
  CHECK(first.get() == 200);
  r = c.Post("/api/check", R"({"ground_class": "G3", "teq_s": 0.9})", "application/json");
  REQUIRE(r);
  CHECK(r->status == 200);
}

TEST_CASE("the time limit counts the wait for a worker: 503 when it passes before the job starts", "[serve]") {
  ServerOptions o = ServeFixture::default_options();
  o.workers = 1;
  o.time_limit_s = 0.2;
  o.before_job = [] { std::this_thread::sleep_for(std::chrono::milliseconds(600)); };
  ServeFixture fx(o);
  auto c = fx.client();
  const auto r = c.Post("/api/check", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json");
  const json e = error_of(r);
  CHECK(r->status == 503);
  CHECK(e["class"] == "time_limit");
  CHECK(e["message"].get<std::string>().find("0.2 s") != std::string::npos);
  CHECK(fx.healthy());
}

TEST_CASE("loopback addresses are recognised (the server binds to loopback by default)", "[serve]") {
  using runsafe::serve::is_loopback;
  CHECK(is_loopback("127.0.0.1"));
  CHECK(is_loopback("127.1.2.3"));
  CHECK(is_loopback("::1"));
  CHECK(is_loopback("localhost"));
  CHECK(!is_loopback("0.0.0.0"));
  CHECK(!is_loopback("192.168.1.10"));
  CHECK(!is_loopback("::"));
}

TEST_CASE("runsafe serve prints its URL, says it is bound to loopback, and stops on SIGTERM", "[serve][cli]") {
  const auto dir = runsafe::test::temp_dir("serve-cli");
  const auto out = dir / "out.txt";
  // --port 0: a free port; the URL line names it.
  const std::string cmd = fmt::format("{} serve --port 0 --workers 1 {} > '{}' 2>&1 & echo $!", runsafe::test::cli(),
                                      cli_data(), out.string());
  const auto started = runsafe::test::run(cmd, false);
  const int pid = std::stoi(started.out);
  std::string text;
  for (int i = 0; i < 600 && text.find("Ctrl-C") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    text = runsafe::test::read_file(out);
  }
  INFO(text);
  REQUIRE(text.find("runsafe serve: http://127.0.0.1:") == 0);
  CHECK(text.find("(loopback): reachable from this machine only") != std::string::npos);
  const int port = std::stoi(text.substr(std::string("runsafe serve: http://127.0.0.1:").size()));
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(60, 0);
  auto r = c.Get("/api/health");
  REQUIRE(r);
  CHECK(r->status == 200);
  ::kill(pid, SIGTERM);
  for (int i = 0; i < 300 && text.find("stopped") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    text = runsafe::test::read_file(out);
  }
  CHECK(text.find("runsafe serve: stopped; every request in progress finished within the stop grace of 5 s\n") !=
        std::string::npos);
  std::filesystem::remove_all(dir);
}

namespace {

// The drawn check point of the page's figure: the SVG circle of radius 7 (figure.cpp), its
// centre in CSS pixels of the viewport.
const char* kMarkCentre = R"(( () => {
  const c = document.querySelector('#figure svg circle[r="7"]');
  if (!c) return null;
  const b = c.getBoundingClientRect();
  return [b.left + b.width / 2, b.top + b.height / 2];
})())";

bool red_near(const runsafe::test::Image& img, double x, double y) {
  // the mark's fill #D55E00 (Okabe-Ito vermillion)
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const auto p = img.at(static_cast<int>(x) + dx, static_cast<int>(y) + dy);
      if (std::abs(p[0] - 213) < 30 && std::abs(p[1] - 94) < 30 && std::abs(p[2] - 0) < 30) return true;
    }
  return false;
}

}  // namespace

TEST_CASE("the page in headless Chromium: change T_eq and ground class, read the verdict, the drawn point moves",
          "[serve][chromium]") {
  const char* chromium = "/usr/bin/chromium";
  RUNSAFE_SKIP_UNLESS(std::filesystem::exists(chromium),
                      "/usr/bin/chromium is absent (scripts/test.sh installs it): the page is not checked");
  ServeFixture fx;
  auto api = fx.client();
  const auto dir = runsafe::test::temp_dir("serve-page");
  const runsafe::test::RemoveWhenDone cleanup{dir};
  runsafe::test::Chromium browser(chromium, dir / "profile", 1280, 1500);
  const std::string s = browser.open(fmt::format("http://127.0.0.1:{}/?teq=0.5&ground=G3", fx.port));
  const char* ready = "!!document.body && document.body.dataset.state === 'ready'";
  // Ready, and showing the result of this request (not the previous one).
  auto shown = [&](const std::string& ground, const std::string& teq) {
    return fmt::format("!!document.body && document.body.dataset.state === 'ready' && "
                       "document.getElementById('status').textContent"
                       ".startsWith('T_eq {} s, {} ')", teq, ground);
  };
  REQUIRE(browser.wait_for(s, ready, 180));

  // What the page says is what the API says for the same request (the CLI's words).
  auto expect = [&](const std::string& ground, double teq) {
    const json req = {{"ground_class", ground}, {"teq_s", teq}};
    const auto r = api.Post("/api/check?view=summary", req.dump(), "application/json");
    REQUIRE(r);
    const json j = json::parse(r->body);
    INFO(ground << " " << teq);
    // The CLI's verdict line is the headline's title; its text is the word (and "indicative"),
    // the reasons stand once, in the box below.
    CHECK(browser.eval(s, "document.getElementById('headline').title") == j["headline"].get<std::string>());
    const std::string word = runsafe::verdict_word(j["trace"]["verdict"]["status"].get<std::string>());
    CHECK(browser.eval(s, "document.getElementById('headline').textContent") ==
          "verdict: " + word + (j["trace"]["verdict"]["indicative"].get<bool>() ? " (indicative)" : ""));
    CHECK(browser.eval(s, "document.getElementById('verdict-word').textContent") == word);
    CHECK(browser.eval(s, "document.getElementById('teq').value").get<std::string>() == fmt::format("{}", teq));
    if (j["trace"]["verdict"]["indicative"].get<bool>())
      for (const auto& reason : j["indicative_reasons"]) {
        const std::string box = browser.eval(s, "document.getElementById('indicative').textContent");
        CHECK(box.find("Indicative") == 0);
        CHECK(box.find(reason.get<std::string>()) != std::string::npos);
      }
    CHECK(browser.eval(s, "document.getElementById('governing').textContent").get<std::string>().find(
              j["governing_motion"]["label"].get<std::string>()) != std::string::npos);
  };
  expect("G3", 0.5);
  const json p1 = browser.eval(s, kMarkCentre);
  REQUIRE(p1.is_array());
  const auto shot1 = runsafe::test::decode_png(browser.screenshot(s));
  CHECK(red_near(shot1, p1[0], p1[1]));  // the point is drawn where the DOM says

  // Type a new T_eq (the input's change event, as after typing and Enter).
  browser.eval(s, "(() => { const e = document.getElementById('teq'); e.value = '1.6'; "
                  "e.dispatchEvent(new Event('change')); return true; })()");
  REQUIRE(browser.wait_for(s, shown("G3", "1.6"), 180));
  expect("G3", 1.6);
  const json p2 = browser.eval(s, kMarkCentre);
  REQUIRE(p2.is_array());
  CHECK(p2[0].get<double>() > p1[0].get<double>() + 100);  // 0.5 s → 1.6 s: to the right
  const auto shot2 = runsafe::test::decode_png(browser.screenshot(s));
  CHECK(red_near(shot2, p2[0], p2[1]));
  CHECK(!red_near(shot2, p1[0], p1[1]));  // and no longer where it was

  // Another ground class: a new curve, the point at another height.
  browser.eval(s, "(() => { const e = document.getElementById('ground'); e.value = 'G1'; "
                  "e.dispatchEvent(new Event('change')); return true; })()");
  REQUIRE(browser.wait_for(s, shown("G1", "1.6"), 180));
  expect("G1", 1.6);
  const json p3 = browser.eval(s, kMarkCentre);
  REQUIRE(p3.is_array());
  CHECK(p3[1].get<double>() != p2[1].get<double>());
  const auto shot3 = runsafe::test::decode_png(browser.screenshot(s));
  CHECK(red_near(shot3, p3[0], p3[1]));

  // Drag: the slider's input events (one request after the pause).
  browser.eval(s, "(() => { const e = document.getElementById('teq-range'); for (const v of ['1.0', '0.9', '0.8']) "
                  "{ e.value = v; e.dispatchEvent(new Event('input')); } return true; })()");
  REQUIRE(browser.wait_for(s, shown("G1", "0.8"), 180));
  expect("G1", 0.8);
  // The downloads: what the buttons hand to the browser is the CLI's trace and the CLI's report.
  auto download = [&](const std::string& button) {
    return browser.eval(s, fmt::format(R"((async () => {{
      window.__dl = null;
      let blob = null;
      const click = HTMLAnchorElement.prototype.click, url = URL.createObjectURL;
      URL.createObjectURL = (b) => {{ blob = b; return url(b); }};
      HTMLAnchorElement.prototype.click = function () {{ window.__dl = {{name: this.download}}; }};
      document.getElementById('{}').click();
      for (let i = 0; i < 3000 && !window.__dl; ++i) await new Promise((r) => setTimeout(r, 50));
      HTMLAnchorElement.prototype.click = click;
      URL.createObjectURL = url;
      if (!window.__dl || !blob) return null;
      return {{name: window.__dl.name, text: await blob.text()}};
    }})())", button), 240);
  };
  const auto trace_file = dir / "t.json";
  REQUIRE(cli(fmt::format("check --ground G1 --teq 0.8 --json '{}' -q", trace_file.string())).code <= 2);
  const json t = download("dl-trace");
  REQUIRE(t.is_object());
  CHECK(t["name"] == "runsafe-trace.json");
  CHECK(t["text"] == runsafe::test::read_file(trace_file));
  const json h = download("dl-report");
  REQUIRE(h.is_object());
  CHECK(h["name"] == "runsafe-report.html");
  CHECK(h["text"] == cli(fmt::format("report '{}' --ground G1 --html - -q", trace_file.string())).out);
}

TEST_CASE("bounded load on loopback: 2,000 requests from 16 clients, every answer the CLI's", "[serve][load]") {
  ServerOptions o = ServeFixture::default_options();
  o.workers = 0;  // the cores
  ServeFixture fx(o);
  // 20 distinct requests (two classes, ten periods); each answer is checked against the CLI's.
  std::vector<std::string> bodies, expected;
  for (const char* g : {"G1", "G3"})
    for (int k = 1; k <= 10; ++k) {
      const std::string teq = fmt::format("{}", 0.25 * k);
      bodies.push_back(json{{"ground_class", g}, {"teq_s", std::stod(teq)}}.dump());
      const auto r = cli(fmt::format("check --ground {} --teq {} --json -", g, teq));
      REQUIRE(r.code <= 2);
      expected.push_back(r.out);
    }
  constexpr int kClients = 16, kPerClient = 125;  // 2,000 requests
  std::vector<std::vector<double>> latency(kClients);
  std::atomic<int> wrong{0}, failed{0};
  std::mutex errors_mutex;
  std::vector<std::string> errors;  // what the client library said for a request without an answer
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      auto client = fx.client();  // one keep-alive connection per client
      client.set_keep_alive(true);
      client.set_tcp_nodelay(true);
      for (int i = 0; i < kPerClient; ++i) {
        const std::size_t k = static_cast<std::size_t>(c * 7 + i * 3) % bodies.size();
        const auto a = std::chrono::steady_clock::now();
        const auto r = client.Post("/api/check", bodies[k], "application/json");
        latency[static_cast<std::size_t>(c)].push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
        if (!r) {
          ++failed;
          std::lock_guard lock(errors_mutex);
          errors.push_back(fmt::format("client {} request {}: {}", c, i, httplib::to_string(r.error())));
        } else if (r->status == 200 ? r->body != expected[k] : json::parse(r->body)["trace"] != json::parse(expected[k]))
          ++wrong;
      }
    });
  for (auto& t : clients) t.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> all;
  for (const auto& l : latency) all.insert(all.end(), l.begin(), l.end());
  std::sort(all.begin(), all.end());
  REQUIRE(all.size() == static_cast<std::size_t>(kClients * kPerClient));
  INFO(fmt::format("{}", fmt::join(errors, "\n")));
  CHECK(failed == 0);
  CHECK(wrong == 0);
  CHECK(fx.healthy());
  const double p50 = all[all.size() / 2], p99 = all[all.size() * 99 / 100];
  std::cout << fmt::format("load: {} requests from {} clients in {:.2f} s: {:.0f} requests/s, p50 {:.2f} ms, "
                           "p99 {:.2f} ms ({} workers)\n",
                           all.size(), kClients, wall, static_cast<double>(all.size()) / wall, p50, p99,
                           fx.server->options().workers);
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

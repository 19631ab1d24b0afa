// runsafe serve under abuse (issue 23 item 6): bodies bounded in every transfer encoding, deadlines
// for a request's head and body (slowloris), JSON nesting bounded before parsing, Host / Origin /
// Content-Type checks, a worker freed at the time limit, a crashing or hanging plugin that ends
// its request and not the server, no absolute path in an answer. Every server listens on a free
// loopback port; every loop is bounded in count and time.
#include <catch2/catch.hpp>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include "raw_socket.hpp"
#include "report_fixture.hpp"
#include "serve/serve_test_support.hpp"

using nlohmann::json;
using runsafe::serve::ServerOptions;
using runsafe::test::RawSocket;
using runsafe::test::ServeFixture;
using Clock = std::chrono::steady_clock;

namespace {

const char* kCheck = R"({"ground_class": "G3", "teq_s": 0.8})";

// Short deadlines so that the slow-client cases take a second or two.
ServerOptions quick_options() {
  ServerOptions o = ServeFixture::default_options();
  o.header_timeout_s = 1.0;
  o.body_timeout_s = 1.0;
  return o;
}

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int status_of(const std::string& response) {
  if (response.rfind("HTTP/1.1 ", 0) != 0) return -1;
  return std::stoi(response.substr(9, 3));
}

}  // namespace

TEST_CASE("a chunked body past the limit is refused with 413 once the limit is reached, and the connection closes",
          "[serve][abuse]") {
  ServeFixture fx(quick_options());
  RawSocket s(fx.port);
  REQUIRE(s.ok());
  REQUIRE(s.send("POST /api/check HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                 "Transfer-Encoding: chunked\r\n\r\n"));
  // Up to 1.2 GB announced in 64 KiB chunks; the server must stop reading at 256 KiB (its limit
  // here). What we manage to send past it sits in the sockets' buffers.
  const std::string chunk = "4000\r\n" + std::string(0x4000, '[') + "\r\n";
  std::size_t sent = 0;
  const auto t0 = Clock::now();
  while (sent < 1200000000u && since(t0) < 20 && s.send(chunk)) {
    sent += 0x4000;
    if (s.readable(0)) break;  // the answer (or the close) is there
  }
  const std::string answer = s.read(2000);
  INFO("sent " << sent << " bytes; answer: " << answer.substr(0, 300));
  CHECK(status_of(answer) == 413);
  CHECK(answer.find("max_body_bytes") != std::string::npos);
  CHECK(answer.find("Connection: close") != std::string::npos);
  CHECK(sent < (64u << 20));  // refused long before the end (not read to the end, not held)
  CHECK(fx.healthy());
}

TEST_CASE("a Content-Length past the limit is refused before the body is read", "[serve][abuse]") {
  ServeFixture fx(quick_options());
  RawSocket s(fx.port);
  REQUIRE(s.send("POST /api/check HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                 "Content-Length: 99999999999\r\n\r\n{"));
  const std::string answer = s.read(2000);
  CHECK(status_of(answer) == 413);
  // The rest of the stream is not parsed as another request: the connection is closed.
  CHECK(s.closed());
  CHECK(fx.healthy());
}

TEST_CASE("40 slowloris connections do not make the server unreachable, and each is closed at its deadline",
          "[serve][abuse]") {
  ServeFixture fx(quick_options());
  std::vector<std::unique_ptr<RawSocket>> slow;
  for (int i = 0; i < 40; ++i) {
    slow.push_back(std::make_unique<RawSocket>(fx.port));
    REQUIRE(slow.back()->ok());
    REQUIRE(slow.back()->send("POST /api/check HTTP/1.1\r\nHost: 127.0.0.1\r\n"));
  }
  int answered = 0, closed = 0;
  // A header line every 200 ms from each, and a health check between the rounds.
  for (int round = 0; round < 10; ++round) {
    for (auto& s : slow)
      if (s->ok() && !s->send(fmt::format("X-Slow-{}: {}\r\n", round, round))) s->close();
    if (fx.healthy()) ++answered;  // answered at all: the client's own read timeout is the bound
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  CHECK(answered == 10);
  // Every slow connection is closed by the server by now (header deadline 1 s; 2 s have passed).
  for (auto& s : slow) {
    if (s->ok()) (void)s->read(1500);
    if (!s->ok() || s->closed()) ++closed;
  }
  CHECK(closed == 40);
}

TEST_CASE("a slow body is cut at the body deadline", "[serve][abuse]") {
  ServeFixture fx(quick_options());
  RawSocket s(fx.port);
  REQUIRE(s.send("POST /api/check HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                 "Content-Length: 1000\r\n\r\n{"));
  bool cut = false;
  for (int i = 0; i < 40 && !cut; ++i) {  // one byte every 100 ms: 1000 bytes would take 100 s
    if (!s.send(" ")) cut = true;
    if (s.readable(100)) {
      (void)s.read(100);
      cut = s.closed();
    }
  }
  CHECK(cut);  // within the 40 bytes sent (4 s of a 100 s body): the server cut it, not the loop's end
  CHECK(fx.healthy());
}

TEST_CASE("deep JSON nesting is refused before it is parsed", "[serve][abuse]") {
  ServeFixture fx(quick_options());
  auto c = fx.client();
  for (const std::string& body : {std::string(200000, '['), "{\"teq_s\": " + std::string(100000, '[') + "}"}) {
    const auto r = c.Post("/api/check", body, "application/json");
    REQUIRE(r);
    CHECK(r->status == 400);
    CHECK(r->body.find("nests deeper than 32 levels") != std::string::npos);
  }
  // Many small values, not nested: bounded too.
  std::string many = "{\"teq_s\": [";
  for (int i = 0; i < 120000; ++i) many += "1,";
  many += "1]}";
  const auto r = c.Post("/api/check", many, "application/json");
  REQUIRE(r);
  CHECK(r->status == 400);
  CHECK(r->body.find("more than 100000 values") != std::string::npos);
  CHECK(fx.healthy());
}

TEST_CASE("a request naming a field twice is refused, not answered for the last value", "[serve][abuse]") {
  ServeFixture fx(quick_options());
  auto c = fx.client();
  const auto r = c.Post("/api/check", R"({"ground_class": "G3", "teq_s": 0.8, "ground_class": "G2"})", "application/json");
  REQUIRE(r);
  CHECK(r->status == 400);
  CHECK(r->body.find("ground_class") != std::string::npos);
  CHECK(r->body.find("duplicate") != std::string::npos);
  const auto ok = c.Post("/api/check", kCheck, "application/json");
  REQUIRE(ok);
  CHECK(ok->status == 200);
}

TEST_CASE("a loopback server answers only its own Host and Origin, and JSON bodies only", "[serve][abuse]") {
  ServeFixture fx(quick_options());
  auto c = fx.client();
  // DNS rebinding: the attacker's name, resolved to 127.0.0.1, arrives as the Host.
  auto r = c.Get("/api/health", {{"Host", "evil.example"}});
  REQUIRE(r);
  CHECK(r->status == 403);
  CHECK(json::parse(r->body)["error"]["class"] == "forbidden");
  r = c.Get("/api/health", {{"Host", fmt::format("localhost:{}", fx.port)}});
  REQUIRE(r);
  CHECK(r->status == 200);
  // Another site's page: its Origin.
  r = c.Post("/api/check", {{"Origin", "http://evil.example"}}, kCheck, "application/json");
  REQUIRE(r);
  CHECK(r->status == 403);
  r = c.Post("/api/check", {{"Origin", fmt::format("http://127.0.0.1:{}", fx.port)}}, kCheck, "application/json");
  REQUIRE(r);
  CHECK(r->status == 200);
  // A cross-origin "simple" POST (no preflight) can only be text/plain, a form or multipart.
  for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x"}) {
    r = c.Post("/api/check", kCheck, type);
    REQUIRE(r);
    CHECK(r->status == 415);
  }
  r = c.Post("/api/check", kCheck, "Application/JSON; charset=utf-8");
  REQUIRE(r);
  CHECK(r->status == 200);
  // Unknown query parameters are refused on every GET endpoint (the docs say so).
  r = c.Get("/api/health?x=1");
  REQUIRE(r);
  CHECK(r->status == 400);
}

TEST_CASE("no absolute path of the server's machine appears in an answer", "[serve][abuse]") {
  ServeFixture fx(quick_options());
  auto c = fx.client();
  const std::string root = runsafe::test::source_path("").string();
  for (const char* body : {R"({"ground_class": "G9", "teq_s": 0.8})", R"({"edition": "nope", "ground_class": "G3", "teq_s": 0.8})"}) {
    const auto r = c.Post("/api/check", body, "application/json");
    REQUIRE(r);
    INFO(r->body.substr(0, 400));
    CHECK(r->status == 400);
    CHECK(r->body.find(root) == std::string::npos);
    CHECK(r->body.find("\"/ground_classes") == std::string::npos);  // no directory of the machine (the answer may say <data>/ground_classes)
  }
  for (const char* path : {"/api/editions", "/api/grounds"}) {
    const auto r = c.Get(path);
    REQUIRE(r);
    CHECK(r->body.find(root) == std::string::npos);
  }
}

TEST_CASE("the time limit ends the computation and frees its worker for the next request", "[serve][abuse]") {
  ServerOptions o = quick_options();
  o.workers = 1;
  o.time_limit_s = 0.5;
  // In the worker process: a request for T_eq 0.777 s computes "forever" (a hung plugin, a huge nomogram).
  o.in_worker = [](const std::string& body) {
    if (body.find("0.777") != std::string::npos) std::this_thread::sleep_for(std::chrono::seconds(600));
  };
  ServeFixture fx(o);
  auto c = fx.client();
  auto r = c.Post("/api/check", R"({"ground_class": "G3", "teq_s": 0.777})", "application/json");
  REQUIRE(r);
  CHECK(r->status == 503);
  CHECK(json::parse(r->body)["error"]["class"] == "time_limit");  // the server's own bound, as it reports it
  // The one worker answers the next request at once: it was killed and replaced, not left busy.
  r = c.Post("/api/check", kCheck, "application/json");
  REQUIRE(r);
  CHECK(r->status == 200);
  const json h = json::parse(c.Get("/api/health")->body);
  CHECK(h["busy"] == 0);
  CHECK(h["workers_started"] == 2);
}

TEST_CASE("a worker that dies ends its request with 500, not the server", "[serve][abuse]") {
  ServerOptions o = quick_options();
  o.workers = 1;
  o.in_worker = [](const std::string& body) {
    if (body.find("0.666") != std::string::npos) ::kill(::getpid(), SIGKILL);  // as a crash: no unwinding
    if (body.find("0.555") != std::string::npos) ::_exit(0);                    // as a plugin's _exit(0)
  };
  ServeFixture fx(o);
  auto c = fx.client();
  for (const char* teq : {"0.666", "0.555"}) {
    auto r = c.Post("/api/check", fmt::format(R"({{"ground_class": "G3", "teq_s": {}}})", teq), "application/json");
    REQUIRE(r);
    CHECK(r->status == 500);
    CHECK(r->body.find("worker process computing this request ended") != std::string::npos);
    r = c.Post("/api/check", kCheck, "application/json");
    REQUIRE(r);
    CHECK(r->status == 200);
  }
}

#ifdef RUNSAFE_TEST_PLUGIN_DIR
namespace {
// Editions whose plugins crash (SIGSEGV) or hang in limit(): plugins/test_broken/.
std::filesystem::path broken_editions() {
  const auto dir = runsafe::test::temp_dir("serve-broken");
  const std::string fixture =
      runsafe::test::read_file(runsafe::test::source_path("tests/data/editions/fixture-si-envelope.yaml"));
  for (const char* what : {"crash", "hang"}) {
    std::string y = fixture;
    const std::string id = "id: fixture-si-envelope", plugin = "plugin: {name: si-envelope, min_version: \"1.0.0\"}";
    y.replace(y.find(id), id.size(), fmt::format("id: guard-{}", what));
    y.replace(y.find(plugin), plugin.size(), fmt::format("plugin: {{name: test-{}-in-limit, min_version: \"0.0.1\"}}", what));
    runsafe::test::write_file(dir / fmt::format("guard-{}.yaml", what), y);
  }
  runsafe::test::write_file(dir / "defaults.yaml",
                            "schema: runsafe-defaults/1\ndefault_edition: guard-crash\ndefault_level: L1\n");
  return dir;
}
}  // namespace

TEST_CASE("a plugin that crashes or hangs ends its request (500 / 503), the server goes on", "[serve][abuse]") {
  ServerOptions o = quick_options();
  o.engine.plugin_sources = runsafe::PluginSources::dynamic_then_builtin;
  o.engine.plugin_dirs = {RUNSAFE_TEST_PLUGIN_DIR};
  o.engine.provisions_dir = broken_editions();
  o.workers = 1;
  o.time_limit_s = 1.0;
  // The workers are forked from this test process and inherit its signal handlers: Catch2's would
  // report the crash as a failed test from inside the worker (and ASan's would symbolise it past
  // the time limit). In `runsafe serve` the plugin guards' handler names the plugin and ends the
  // worker; here the default action ends it.
  o.in_worker = [](const std::string&) { std::signal(SIGSEGV, SIG_DFL); };
  ServeFixture fx(o);
  auto c = fx.client();
  auto r = c.Post("/api/check", R"({"edition": "guard-crash", "ground_class": "G3", "teq_s": 0.8})", "application/json");
  REQUIRE(r);
  INFO(r->body);
  CHECK(r->status == 500);
  r = c.Post("/api/check", R"({"edition": "guard-hang", "ground_class": "G3", "teq_s": 0.8})", "application/json");
  REQUIRE(r);
  CHECK(r->status == 503);
  CHECK(json::parse(r->body)["error"]["class"] == "time_limit");  // ended at the server's time limit
  CHECK(fx.healthy());
  CHECK(json::parse(c.Get("/api/health")->body)["busy"] == 0);
  std::filesystem::remove_all(o.engine.provisions_dir);
}
#endif

#ifdef RUNSAFE_TEST_PLUGIN_DIR
namespace {
// The process has ended: gone, or a zombie nobody has reaped yet (its shell parent exited).
bool ended(int pid) {
  if (::kill(pid, 0) != 0) return true;
  const std::string stat = runsafe::test::read_file(fmt::format("/proc/{}/stat", pid));
  const auto close = stat.rfind(')');
  return close == std::string::npos || (close + 2 < stat.size() && stat[close + 2] == 'Z');
}
}  // namespace

TEST_CASE("runsafe serve stops on SIGTERM within a bound while a plugin hangs in its worker", "[serve][abuse][cli]") {
  // The bound is the server's own (its stop grace timer): the test reads what the server reports
  // (its exit status, its last log line, the 503 answer), not a duration it measures; the waits
  // below are only hang guards (a failure limit far above any load), never asserted as timing.
  const auto editions = broken_editions();
  const auto dir = runsafe::test::temp_dir("serve-term");
  const auto out = dir / "out.txt", pid_file = dir / "pid", rc_file = dir / "rc";
  // A subshell keeps the server as its child, so its exit status is recorded.
  const std::string cmd = fmt::format(
      "( {} serve --port 0 --workers 1 --time-limit 600 --stop-grace 0.5 --plugin-dir '{}' --provisions '{}' "
      "--ground-dir '{}' > '{}' 2>&1 & echo $! > '{}.tmp'; mv '{}.tmp' '{}'; wait $!; echo $? > '{}.tmp'; "
      "mv '{}.tmp' '{}' ) > /dev/null 2>&1 &",
      runsafe::test::cli(), RUNSAFE_TEST_PLUGIN_DIR, editions.string(),
      runsafe::test::source_path("ground_classes").string(), out.string(), pid_file.string(), pid_file.string(),
      pid_file.string(), rc_file.string(), rc_file.string(), rc_file.string());
  REQUIRE(std::system(cmd.c_str()) == 0);
  constexpr int kGuardTicks = 600;  // 60 s of 100 ms: a hang guard only
  for (int i = 0; i < kGuardTicks && !std::filesystem::exists(pid_file); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  REQUIRE(std::filesystem::exists(pid_file));
  const int pid = std::stoi(runsafe::test::read_file(pid_file));
  std::string text;
  for (int i = 0; i < kGuardTicks && text.find("Ctrl-C") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    text = runsafe::test::read_file(out);
  }
  REQUIRE(text.find("runsafe serve: http://127.0.0.1:") == 0);
  const int port = std::stoi(text.substr(std::string("runsafe serve: http://127.0.0.1:").size()));
  // A request whose plugin hangs: its worker is busy for good (the time limit is 600 s). At the
  // end of the stop grace it is answered 503, not dropped.
  int hung_status = 0;
  std::string hung_body;
  std::thread hung([port, &hung_status, &hung_body] {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(60, 0);
    const auto r = c.Post("/api/check", R"({"edition": "guard-hang", "ground_class": "G3", "teq_s": 0.8})",
                          "application/json");
    hung_status = r ? r->status : -1;
    if (r) hung_body = r->body;
  });
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(60, 0);
  bool busy = false;
  for (int i = 0; i < kGuardTicks && !busy; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto h = c.Get("/api/health");
    busy = h && json::parse(h->body)["busy"] == 1;
  }
  CHECK(busy);
  ::kill(pid, SIGTERM);
  for (int i = 0; i < kGuardTicks && !std::filesystem::exists(rc_file); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  hung.join();
  text = runsafe::test::read_file(out);
  INFO(text);
  REQUIRE(std::filesystem::exists(rc_file));  // else it hung: 60 s after SIGTERM
  CHECK(ended(pid));
  CHECK(std::stoi(runsafe::test::read_file(rc_file)) == 0);
  // What the server says it did: the hung request ended at its grace deadline, answered 503.
  CHECK(hung_status == 503);
  CHECK_THAT(hung_body, Catch::Contains("did not finish within its stop grace of 0.5 s"));
  CHECK_THAT(text, Catch::Contains("runsafe serve: stopped at the stop grace deadline (0.5 s): 1 request(s) "
                                   "still in progress ended and answered 503\n"));
  CHECK_THAT(text, !Catch::Contains("dropped"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(editions);
}
#endif

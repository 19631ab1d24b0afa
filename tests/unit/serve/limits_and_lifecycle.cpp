// runsafe serve (serve/, docs/http-api.md): a server started by the test on a free loopback port.
// This file: a full worker queue, the time limit, loopback addresses, the URL and SIGTERM, and
// the bounded load on loopback.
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
#include "serve_cli.hpp"

using nlohmann::json;
using runsafe::serve::ServerOptions;
using runsafe::test::ServeFixture;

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
  CliServer server("");  // --port 0: a free port; the URL line names it.
  std::string text = server.wait_for("Ctrl-C", 600);
  INFO(text);
  const int port = CliServer::port_of(text);
  CHECK(text.find("(loopback): reachable from this machine only") != std::string::npos);
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(60, 0);
  auto r = c.Get("/api/health");
  REQUIRE(r);
  CHECK(r->status == 200);
  server.stop();
  text = server.wait_for("stopped", 300);
  CHECK(text.find("runsafe serve: stopped; every request in progress finished within the stop grace of 5 s\n") !=
        std::string::npos);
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


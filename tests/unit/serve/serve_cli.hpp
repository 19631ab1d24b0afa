#pragma once
// What the serve cases (test_serve.cpp and the serve/ files split from it) share: the CLI on the
// data of the fixture's server, and the check of a JSON error answer.
#include <catch2/catch.hpp>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "report_fixture.hpp"

using nlohmann::json;

// The CLI on the same data as the fixture's server (built-in plugins: the trace names them).
inline std::string cli_data() {
  return fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'",
                     runsafe::test::source_path("provisions").string(),
                     runsafe::test::source_path("ground_classes").string());
}

inline runsafe::test::Run cli(const std::string& args) {
  return runsafe::test::run(fmt::format("{} {} {}", runsafe::test::cli(), args, cli_data()), false);
}

inline json error_of(const httplib::Result& r) {
  REQUIRE(r);
  INFO(r->body);
  const json j = json::parse(r->body);
  REQUIRE(j.contains("error"));
  CHECK(j["error"]["status"] == r->status);
  CHECK(!j["error"]["message"].get<std::string>().empty());
  return j["error"];
}

// `runsafe serve --port 0 --workers 1 ARGS` on the fixture's data, its log in a file; stopped by
// SIGTERM however the case ends (a failed REQUIRE must not leave a server running).
struct CliServer {
  std::filesystem::path dir, log;
  int pid = 0;
  bool stopped = false;
  explicit CliServer(const std::string& args)
      : dir(runsafe::test::temp_dir("serve-cli")), log(dir / "out.txt") {
    pid = std::stoi(runsafe::test::run(fmt::format("{} serve {} --port 0 --workers 1 {} > '{}' 2>&1 & echo $!",
                                                   runsafe::test::cli(), args, cli_data(), log.string()),
                                       false)
                        .out);
  }
  CliServer(const CliServer&) = delete;
  CliServer& operator=(const CliServer&) = delete;
  ~CliServer() {
    stop();
    std::filesystem::remove_all(dir);
  }
  void stop() {
    if (!stopped) ::kill(pid, SIGTERM);
    stopped = true;
  }
  // The log once it holds `needle`, or after `tenths` tenths of a second (bounded under load).
  std::string wait_for(const std::string& needle, int tenths) const {
    std::string text;
    for (int i = 0; i < tenths && text.find(needle) == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      text = runsafe::test::read_file(log);
    }
    return text;
  }
  // The port of the URL line, which the log's first line must be.
  static int port_of(const std::string& text) {
    const std::string head = "runsafe serve: http://127.0.0.1:";
    REQUIRE(text.find(head) == 0);
    return std::stoi(text.substr(head.size()));
  }
};

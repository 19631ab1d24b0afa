#pragma once
// What the serve cases (test_serve.cpp and the serve/ files split from it) share: the CLI on the
// data of the fixture's server, and the check of a JSON error answer.
#include <catch2/catch.hpp>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <string>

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

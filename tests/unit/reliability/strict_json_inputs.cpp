// Issue 23 item 4, "every JSON the engine reads": the JSON texts given on the command line and
// in figure specs go through the strict reader too (traces, derive parts and HTTP bodies already
// did). nlohmann keeps a repeated key's last value, so `{"k": 1e99, "k": 0}` would be read as
// 0 by the model while a first-wins reader (or a person) sees 1e99.
#include <catch2/catch.hpp>
#include <filesystem>
#include <iterator>
#include <fmt/format.h>
#include <string>

#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace runsafe;

namespace {
fs::path scratch(const std::string& name) { return test::scratch_dir("reliability_json_tmp", name); }
test::CliRun run_cli(const std::string& args, const fs::path& dir) {
  return test::run_cli_command(args, dir / "stderr.txt");
}
// The first value is out of its range (refused by the model), the second in it: read last-wins,
// the configuration passes.
const std::string kDuplicate = R"('{"bump_stop_stiffness": 1e99, "bump_stop_stiffness": 0}')";
}  // namespace

TEST_CASE("strict JSON: --vehicle-config with a repeated key is refused with both positions") {
  const fs::path d = scratch("vehicle-config");
  const auto& q = test::shell_quote;
  const std::string out = q(d / "x.yaml");
  for (const std::string& cmd :
       {fmt::format("vehicle-modes --vehicle-config {}", kDuplicate),
        fmt::format("vehicle-curve --vehicle-config {} --points 2 --out {}", kDuplicate, q(d / "x")),
        fmt::format("simulate --vehicle multibody --vehicle-config {} --ground G3 --teq 0.8 --out {}", kDuplicate,
                    q(d / "x")),
        fmt::format("derive --motions {} --vehicle rigid-rocking --vehicle-config {} --index si --out {} --builtin-plugins",
                    q(test::source_path("motion_sets") / "paper11.yaml"),
                    R"('{"h_g": 1.7, "h_g": 1.0}')", out)}) {
    INFO(cmd);
    const auto r = run_cli(cmd, d);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("--vehicle-config:1: column") && Catch::Contains("duplicate key") &&
                          Catch::Contains("(first at line 1, column 2)"));
    CHECK(std::distance(fs::directory_iterator(d), fs::directory_iterator{}) == 1);  // stderr.txt: nothing written
  }
  // Each key once: read as before (the in-range value).
  CHECK(run_cli(R"(vehicle-modes --vehicle-config '{"bump_stop_stiffness": 0}')", d).rc == 0);
}

TEST_CASE("strict JSON: a figure spec with a repeated key is refused") {
  const fs::path d = scratch("figure");
  test::write_file(d / "dup.json", R"({"schema": "runsafe-figure/1", "title": "a", "title": "b", "panels": []})");
  const auto r = run_cli(fmt::format("figure --spec {} --out {}", test::shell_quote(d / "dup.json"),
                                     test::shell_quote(d / "f.svg")),
                         d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("dup.json:1: column") && Catch::Contains("duplicate key \"title\""));
  CHECK_FALSE(fs::exists(d / "f.svg"));
}

// The one data-location policy (runsafe/paths.hpp): option → environment → relative to the binary
// → build tree (only for a binary in the build tree) → install prefix; and `runsafe paths`.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "runsafe/edition.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/plugin.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {
// Unsets every RUNSAFE_* directory variable for the scope of a test case.
struct CleanEnv {
  CleanEnv() {
    for (auto k : {DataKind::editions, DataKind::ground_classes, DataKind::vehicles, DataKind::plugins})
      ::unsetenv(environment_variable(k));
  }
  ~CleanEnv() {
    for (auto k : {DataKind::editions, DataKind::ground_classes, DataKind::vehicles, DataKind::plugins})
      ::unsetenv(environment_variable(k));
  }
};
const fs::path kSource = fs::canonical(RUNSAFE_SOURCE_DIR);
}  // namespace

TEST_CASE("a binary in the build tree finds the source tree's data, and says why") {
  CleanEnv env;
  const struct {
    DataKind kind;
    const char* folder;
  } cases[] = {{DataKind::editions, "provisions"}, {DataKind::ground_classes, "ground_classes"},
               {DataKind::vehicles, "vehicles"}};
  for (const auto& c : cases) {
    const ResolvedPath r = resolve_data_directory(c.kind);
    INFO(to_string(c.kind));
    CHECK(r.rule == PathRule::build_tree);
    CHECK(r.path == kSource / c.folder);
    CHECK(r.exists);
    CHECK(r.why.find("build tree") != std::string::npos);
  }
  CHECK(EditionCatalog::default_directory() == kSource / "provisions");
  CHECK(GroundCatalog::default_directory() == kSource / "ground_classes");
  const auto plugins = resolve_plugin_directories();
  REQUIRE(plugins.size() == 1);
  CHECK(plugins[0].exists);
  CHECK(plugins[0].path == fs::canonical(RUNSAFE_BINARY_DIR) / "lib" / "runsafe" / "plugins");
}

TEST_CASE("the option wins over the environment, the environment over the default") {
  CleanEnv env;
  const fs::path a = kSource / "tests" / "data" / "ground_ok";
  const fs::path b = kSource / "tests" / "data" / "editions";
  ::setenv("RUNSAFE_GROUND_DIR", a.c_str(), 1);
  ResolvedPath r = resolve_data_directory(DataKind::ground_classes);
  CHECK(r.rule == PathRule::environment);
  CHECK(r.path == a);
  CHECK(r.why == "$RUNSAFE_GROUND_DIR");
  r = resolve_data_directory(DataKind::ground_classes, b);
  CHECK(r.rule == PathRule::option);
  CHECK(r.path == b);
  ::setenv("RUNSAFE_GROUND_DIR", "", 1);  // empty counts as unset, for every kind alike
  CHECK(resolve_data_directory(DataKind::ground_classes).rule == PathRule::build_tree);
  ::setenv("RUNSAFE_PROVISIONS_DIR", "", 1);
  CHECK(resolve_data_directory(DataKind::editions).rule == PathRule::build_tree);
  // A missing explicit directory is still the answer (the loader then names it), marked missing.
  r = resolve_data_directory(DataKind::vehicles, "/nonexistent/vehicles");
  CHECK(r.rule == PathRule::option);
  CHECK_FALSE(r.exists);
}

TEST_CASE("plugin directories: explicit, then $RUNSAFE_PLUGIN_PATH, then one default, no duplicates") {
  CleanEnv env;
  const fs::path x = kSource / "plugins";
  const fs::path y = kSource / "kernel";
  ::setenv("RUNSAFE_PLUGIN_PATH", fmt::format("{}::{}:/nonexistent", y.string(), x.string()).c_str(), 1);
  const auto dirs = resolve_plugin_directories({x, x});
  REQUIRE(dirs.size() == 4);
  CHECK(dirs[0].path == x);
  CHECK(dirs[0].rule == PathRule::option);
  CHECK(dirs[1].path == y);
  CHECK(dirs[1].rule == PathRule::environment);
  CHECK(dirs[2].path == "/nonexistent");
  CHECK_FALSE(dirs[2].exists);
  CHECK(dirs[3].rule == PathRule::build_tree);
  // The registry's search path keeps the existing ones only.
  const auto sp = PluginRegistry::search_path({x});
  CHECK(sp.size() == 3);
}

TEST_CASE("`runsafe paths --json` reports every kind with its rule") {
  const std::string cmd = fmt::format(
      "env -u RUNSAFE_PROVISIONS_DIR -u RUNSAFE_GROUND_DIR -u RUNSAFE_VEHICLES_DIR -u "
      "RUNSAFE_PLUGIN_PATH '{}' paths --json --ground-dir '{}'",
      RUNSAFE_CLI, (kSource / "tests" / "data" / "ground_ok").string());
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  REQUIRE(WIFEXITED(st));
  CHECK(WEXITSTATUS(st) == 0);
  const auto j = nlohmann::json::parse(out);
  REQUIRE(j.size() == 4);
  CHECK(j[0]["kind"] == "editions");
  CHECK(j[0]["rule"] == "build tree");
  CHECK(j[0]["path"] == (kSource / "provisions").string());
  CHECK(j[1]["kind"] == "ground classes");
  CHECK(j[1]["rule"] == "option");
  CHECK(j[2]["kind"] == "vehicles");
  CHECK(j[3]["kind"] == "plugins");
  for (const auto& e : j) CHECK(e["exists"] == true);
}

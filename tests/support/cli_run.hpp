#pragma once
// Runs the runsafe CLI of the build (RUNSAFE_CLI, set per test executable in tests/CMakeLists.txt)
// from a unit test: stdout is read through popen, stderr goes to a file and is read back. The one
// copy of this helper (test_safety, test_cli_spectrum, test_plugin_guard use it).
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>

namespace runsafe::test {

/// The outcome of one CLI run.
struct CliRun {
  int rc = -1;      ///< exit status; 128 + N when the process was killed by signal N (as a shell says)
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

/// Runs `<prefix> '<RUNSAFE_CLI>' <args> 2>'<stderr_file>'` through /bin/sh. `args` are already
/// shell-quoted where needed; `prefix` is put before the command (e.g. "env X=1 timeout 60"; empty:
/// nothing). CTest runs cases in parallel processes, so each caller names its own `stderr_file`.
inline CliRun run_cli_command(const std::string& args, const std::filesystem::path& stderr_file,
                              const std::string& prefix = {}) {
  const std::string cmd = fmt::format("{}{}'{}' {} 2>'{}'", prefix, prefix.empty() ? "" : " ", RUNSAFE_CLI, args,
                                      stderr_file.string());
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1;
  std::ifstream e(stderr_file, std::ios::binary);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  return r;
}

}  // namespace runsafe::test

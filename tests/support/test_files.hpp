#pragma once
// File helpers shared by the unit tests: read and write a whole file, quote a path for the shell,
// and a scratch folder per test case and process. The one copy: a test reads or writes a whole
// file, or makes a scratch folder, through these (report_fixture.hpp's temp_dir included).
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace runsafe::test {

/// The whole content of file `p`, byte for byte (empty when it cannot be read).
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes `text` to file `p`, replacing what it held.
inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// `p` in single quotes, for a command line run through /bin/sh (the test paths hold no quote).
// fmt rather than "'" + s + "'": GCC 12 flags the chained operator+ with a false -Wrestrict.
inline std::string shell_quote(const std::filesystem::path& p) { return fmt::format("'{}'", p.string()); }

/// A fresh, empty folder <build>/tests/<area>/<name>_<pid> (ctest runs cases in parallel
/// processes), removed with its contents when the process that made it ends; its permissions are
/// restored first, so a case may make it unwritable.
inline std::filesystem::path scratch_dir(const std::string& area, const std::string& name) {
  namespace fs = std::filesystem;
  struct Cleanup {
    std::vector<fs::path> dirs;
    pid_t owner = ::getpid();
    ~Cleanup() {
      if (::getpid() != owner) return;  // a forked child leaves the parent's files alone
      std::error_code ec;
      for (const auto& d : dirs) {
        fs::permissions(d, fs::perms::all, ec);
        fs::remove_all(d, ec);
      }
    }
  };
  static Cleanup cleanup;
  const fs::path d = fs::path(RUNSAFE_BINARY_DIR) / "tests" / area / fmt::format("{}_{}", name, ::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  cleanup.dirs.push_back(d);
  return d;
}

}  // namespace runsafe::test

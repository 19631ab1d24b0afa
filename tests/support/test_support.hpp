#pragma once
// Helpers shared by the unit tests: locating ../shared reference data and skipping without it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

namespace runsafe::test {

/// Path to a file under ../shared/records (compiled-in location of the shared folder).
inline std::filesystem::path shared_record(const std::string& rel) {
  return std::filesystem::path(RUNSAFE_SHARED_DIR) / "records" / rel;
}

/// True when the shared reference folder is present.
inline bool have_shared() { return std::filesystem::exists(std::filesystem::path(RUNSAFE_SHARED_DIR) / "records"); }

/// Path to a file in the source tree.
inline std::filesystem::path source_path(const std::string& rel) {
  return std::filesystem::path(RUNSAFE_SOURCE_DIR) / rel;
}

}  // namespace runsafe::test

/// Skips the current test case (with a clear message) when ../shared is absent.
#define RUNSAFE_REQUIRE_SHARED()                                                                \
  do {                                                                                          \
    if (!::runsafe::test::have_shared()) {                                                      \
      WARN("SKIPPED: ../shared/records not found at " RUNSAFE_SHARED_DIR                        \
           " — reference-data test not run");                                                   \
      return;                                                                                   \
    }                                                                                           \
  } while (0)

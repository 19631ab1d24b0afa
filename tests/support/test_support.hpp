#pragma once
// Helpers shared by the unit tests: the shipped third-party records (data/records/), the
// non-redistributable reference data in ../shared, and real CTest skips.
//
// A test that cannot run calls RUNSAFE_SKIP(...) (or RUNSAFE_REQUIRE_SHARED()) before any
// assertion: it is counted, and the test main (test_main.cpp) then exits with kSkipReturnCode,
// which tests/CMakeLists.txt registers as SKIP_RETURN_CODE. CTest runs one test case per process,
// so the case shows as "Skipped" — never as passed.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace runsafe::test {

/// Exit code of a test process whose test cases were skipped (CTest SKIP_RETURN_CODE).
inline constexpr int kSkipReturnCode = 77;

/// Number of test cases skipped in this process.
inline int& skipped_cases() {
  static int n = 0;
  return n;
}

/// The message of the exception of type `E` that `f()` throws; fails the test when it throws none.
template <class E, class F>
std::string thrown_message(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  FAIL("no exception was thrown");
  return {};
}

/// Path to a file in the source tree.
inline std::filesystem::path source_path(const std::string& rel) {
  return std::filesystem::path(RUNSAFE_SOURCE_DIR) / rel;
}

/// A third-party record shipped with the project (data/records/<rel>, see its MANIFEST.yaml).
inline std::filesystem::path record(const std::string& rel) {
  return source_path("data/records/" + rel);
}

/// The folder of reference data that may not be redistributed: $RUNSAFE_SHARED_DIR when set,
/// else the configured RUNSAFE_SHARED_DIR (default <source>/../shared).
inline std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("RUNSAFE_SHARED_DIR"); env && *env) return env;
  return RUNSAFE_SHARED_DIR;
}

/// Path to a file under <shared>/records (data that is not shipped: data/records/README.md).
inline std::filesystem::path shared_record(const std::string& rel) {
  return shared_dir() / "records" / rel;
}

/// True when the shared reference folder is present.
inline bool have_shared() {
  return std::filesystem::is_directory(shared_dir() / "records");
}

}  // namespace runsafe::test

/// Skips the current test case: a message, then a real CTest skip (see above). Use it before
/// the first assertion of the case.
#define RUNSAFE_SKIP(why)               \
  do {                                  \
    ++::runsafe::test::skipped_cases(); \
    WARN("SKIPPED: " << why);           \
    return;                             \
  } while (0)

/// Skips the current test case unless `cond` holds.
#define RUNSAFE_SKIP_UNLESS(cond, why) \
  do {                                 \
    if (!(cond)) RUNSAFE_SKIP(why);    \
  } while (0)

/// Skips the current test case when the non-redistributable reference data is absent.
#define RUNSAFE_REQUIRE_SHARED()                                                        \
  RUNSAFE_SKIP_UNLESS(::runsafe::test::have_shared(),                                   \
                      "reference data that may not be redistributed is not present at " \
                          << ::runsafe::test::shared_dir().string()                     \
                          << "/records (set RUNSAFE_SHARED_DIR; see data/records/README.md)")

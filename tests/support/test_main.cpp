// Catch2 main of every unit-test executable: maps skipped test cases to CTest's skip code.
#define CATCH_CONFIG_RUNNER
#include "runsafe/builtin_plugins.hpp"
#include "test_support.hpp"

int main(int argc, char* argv[]) {
  runsafe::initialize_builtin_plugins();  // the kernel links no plugin; the test programs do
  const int rc = Catch::Session().run(argc, argv);
  // Catch returns the number of failed assertions; never let a failure look like a skip.
  if (rc != 0) return rc == runsafe::test::kSkipReturnCode ? rc + 1 : rc;
  return runsafe::test::skipped_cases() > 0 ? runsafe::test::kSkipReturnCode : 0;
}

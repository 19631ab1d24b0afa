# The worked examples of docs/cli.md and README.md are the tool's real output: this test reruns
# every command shown between <!-- example --> markers and fails when an output differs
# (regenerate with scripts/docs-examples.sh).
add_test(NAME "docs: examples match the tool"
         COMMAND "${PROJECT_SOURCE_DIR}/scripts/docs-examples.sh" --check)
set_tests_properties("docs: examples match the tool" PROPERTIES
  ENVIRONMENT "RUNSAFE=$<TARGET_FILE:runsafe>" TIMEOUT 120)

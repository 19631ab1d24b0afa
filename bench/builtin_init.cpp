// Registers the built-in plugins before any benchmark runs (the kernel links no plugin; every
// bench program links runsafe::builtin_plugins, see bench/CMakeLists.txt).
#include "runsafe/builtin_plugins.hpp"

namespace {
const bool registered = [] {
  runsafe::initialize_builtin_plugins();
  return true;
}();
}  // namespace

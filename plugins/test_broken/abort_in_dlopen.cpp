// Aborts while it is being loaded: a static constructor runs inside dlopen, before any handshake
// (review 6.7). The CLI's guard must name the file and exit 4. Only the module build aborts (the
// built-in variant is never linked into a program).
#include <cstdlib>

#include "broken_common.hpp"

namespace {
#if defined(RUNSAFE_PLUGIN_MODULE)
struct AbortWhenLoaded {
  AbortWhenLoaded() { std::abort(); }
};
const AbortWhenLoaded abort_when_loaded;
#endif
std::unique_ptr<runsafe::Provision> create() { return std::make_unique<broken::Fine>(); }
}  // namespace

RUNSAFE_PROVISION_PLUGIN("test-abort-in-dlopen", "0.0.1", "aborts in a static constructor", "SI", create)

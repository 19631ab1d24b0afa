// The descriptor entry throws a C++ exception that is no std::exception (review 6.11: a
// handshake that throws `int`). The host catches it at the call and reports the module as not
// loadable, instead of std::terminate.
#include "broken_common.hpp"

namespace {
[[noreturn]] const runsafe::PluginDescriptor* throwing_descriptor() { throw 42; }
}  // namespace

RUNSAFE_EXPORT_PLUGIN_DESCRIPTOR(throwing_descriptor)

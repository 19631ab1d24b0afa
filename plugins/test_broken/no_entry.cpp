// Not a runsafe plugin: the module exports no descriptor entry (the built-in variant's entry
// returns no descriptor).
#include "broken_common.hpp"

#if defined(RUNSAFE_PLUGIN_MODULE)
extern "C" __attribute__((visibility("default"))) int runsafe_test_not_a_plugin() { return 0; }
#else
namespace runsafe_builtin {
const runsafe::PluginDescriptor* RUNSAFE_PLUGIN_BUILTIN_ID() { return nullptr; }
}  // namespace runsafe_builtin
#endif

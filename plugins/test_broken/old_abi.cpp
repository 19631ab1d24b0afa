// A plugin of the ABI 1–3 handshake: it exports `runsafe_abi_version` (returning 3) and no
// descriptor. The host must report an ABI mismatch naming the old version, not "not a plugin".
// (The built-in variant has no old form: its entry returns no descriptor.)
#include "broken_common.hpp"

#if defined(RUNSAFE_PLUGIN_MODULE)
#include <boost/dll/alias.hpp>
namespace {
unsigned old_version() noexcept { return 3u; }
}  // namespace
BOOST_DLL_ALIAS(old_version, runsafe_abi_version)
#else
namespace runsafe_builtin {
const runsafe::PluginDescriptor* RUNSAFE_PLUGIN_BUILTIN_ID() { return nullptr; }
}  // namespace runsafe_builtin
#endif

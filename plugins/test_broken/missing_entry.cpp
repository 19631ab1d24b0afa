// Has the ABI handshake and metadata but no create_provision factory.
#include "broken_common.hpp"

namespace {
runsafe::PluginInfo info() {
  return {"provision", "test-missing-entry", "0.0.1", "no factory", "SI"};
}
}  // namespace

#if defined(RUNSAFE_PLUGIN_MODULE)
#include <boost/dll/alias.hpp>
BOOST_DLL_ALIAS(::runsafe::plugin_abi_version, runsafe_abi_version)
BOOST_DLL_ALIAS(::runsafe::plugin_abi_tag, runsafe_abi_tag)
BOOST_DLL_ALIAS(info, runsafe_plugin_info)
#else
namespace runsafe_builtin {
const runsafe::BuiltinPlugin& RUNSAFE_PLUGIN_BUILTIN_ID() {
  static const runsafe::BuiltinAlias a[] = {
      {"runsafe_abi_version", BROKEN_ADDR(runsafe::plugin_abi_version)},
      {"runsafe_abi_tag", BROKEN_ADDR(runsafe::plugin_abi_tag)},
      {"runsafe_plugin_info", BROKEN_ADDR(info)}};
  static const runsafe::BuiltinPlugin p{"test_missing_entry", a, 3};
  return p;
}
}  // namespace runsafe_builtin
#endif

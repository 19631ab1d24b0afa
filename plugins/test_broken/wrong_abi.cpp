// Reports an ABI version the host does not speak (Falco's incompat_api test plugin idea).
#include "broken_common.hpp"

namespace {
unsigned wrong_version() noexcept { return 9999u; }
runsafe::PluginInfo info() { return {"provision", "test-wrong-abi", "0.0.1", "wrong ABI", "SI"}; }
std::unique_ptr<runsafe::Provision> create() { return std::make_unique<broken::Fine>(); }
}  // namespace

#if defined(RUNSAFE_PLUGIN_MODULE)
#include <boost/dll/alias.hpp>
BOOST_DLL_ALIAS(wrong_version, runsafe_abi_version)
BOOST_DLL_ALIAS(::runsafe::plugin_abi_tag, runsafe_abi_tag)
BOOST_DLL_ALIAS(info, runsafe_plugin_info)
BOOST_DLL_ALIAS(create, create_provision)
#else
namespace runsafe_builtin {
const runsafe::BuiltinPlugin& RUNSAFE_PLUGIN_BUILTIN_ID() {
  static const runsafe::BuiltinAlias a[] = {{"runsafe_abi_version", BROKEN_ADDR(wrong_version)},
                                            {"runsafe_abi_tag", BROKEN_ADDR(runsafe::plugin_abi_tag)},
                                            {"runsafe_plugin_info", BROKEN_ADDR(info)},
                                            {"create_provision", BROKEN_ADDR(create)}};
  static const runsafe::BuiltinPlugin p{"test_wrong_abi", a, 4};
  return p;
}
}  // namespace runsafe_builtin
#endif

#pragma once
/// \file plugin_abi.hpp  What every runsafe plugin (provision or vehicle model) shares with the host.
///
/// A plugin library exports, by Boost.DLL alias (hidden visibility: plain symbols are not exported),
///   - `runsafe_abi_version`  : `unsigned ()`          — must equal kPluginAbiVersion;
///   - `runsafe_abi_tag`      : `const char* ()`       — compiler / standard-library ABI, must equal
///                                                      kPluginAbiTag (Boost.DLL gives no ABI guarantee);
///   - `runsafe_plugin_info`  : `runsafe::PluginInfo ()` — kind, name, version, description, index;
///   - one kind-specific factory: `create_provision` (kind "provision", see provision_api.hpp) or
///     `create_vehicle` (kind "vehicle", see vehicle_api.hpp).
/// The first two return C types only, so the host can read them before trusting the ABI.
///
/// The same plugin source is compiled twice (LLVM's LINK_INTO_TOOLS pattern):
///   - as a MODULE with RUNSAFE_PLUGIN_MODULE defined → RUNSAFE_DEFINE_PLUGIN emits the aliases;
///   - into the built-in registry with RUNSAFE_PLUGIN_BUILTIN_ID=<id> defined → the macro emits a
///     function `runsafe_builtin::<id>()` returning a table of the same aliases, no dlopen needed.
/// CMake does both through `runsafe_add_plugin()` (plugins/CMakeLists.txt).
#include <cstddef>
#include <string>

#if defined(RUNSAFE_PLUGIN_MODULE)
#include <boost/dll/alias.hpp>
#endif

namespace runsafe {

/// Version of the host↔plugin contract. Bump on any change of an exported signature, of
/// PluginInfo, or of an interface/struct in provision_api.hpp / vehicle_api.hpp.
// 2: ProvisionConfig carries the response definition's unit, input filter, PV baseline
// 3: create_vehicle receives the host's vehicles directory
inline constexpr unsigned kPluginAbiVersion = 3;

#define RUNSAFE_ABI_STR2(x) #x
#define RUNSAFE_ABI_STR(x) RUNSAFE_ABI_STR2(x)
#if defined(__clang__)
#define RUNSAFE_ABI_COMPILER "clang-" RUNSAFE_ABI_STR(__clang_major__)
#elif defined(__GNUC__)
#define RUNSAFE_ABI_COMPILER "gcc-" RUNSAFE_ABI_STR(__GNUC__)
#else
#define RUNSAFE_ABI_COMPILER "unknown-compiler"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define RUNSAFE_ABI_STDLIB "libstdc++-cxx11abi" RUNSAFE_ABI_STR(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define RUNSAFE_ABI_STDLIB "libc++-" RUNSAFE_ABI_STR(_LIBCPP_ABI_VERSION)
#else
#define RUNSAFE_ABI_STDLIB "unknown-stdlib"
#endif

/// Toolchain ABI tag, e.g. "gcc-12;libstdc++-cxx11abi1". Host and plugin must agree exactly.
inline constexpr const char* kPluginAbiTag = RUNSAFE_ABI_COMPILER ";" RUNSAFE_ABI_STDLIB;

/// Alias names (the only symbol names the host looks up).
inline constexpr const char* kAliasAbiVersion = "runsafe_abi_version";
inline constexpr const char* kAliasAbiTag = "runsafe_abi_tag";
inline constexpr const char* kAliasPluginInfo = "runsafe_plugin_info";

/// Metadata every plugin reports.
struct PluginInfo {
  std::string kind;         ///< "provision" or "vehicle"; selects the factory alias create_<kind>
  std::string name;         ///< unique plugin name, e.g. "si-envelope" (editions refer to it)
  std::string version;      ///< semantic version "MAJOR.MINOR.PATCH" of the plugin's method
  std::string description;  ///< one line
  std::string index;        ///< provisions: "SI" or "PV" (the index compared); empty otherwise
};

/// The exported functions shared by every plugin (inline: identical in every plugin and the host).
inline unsigned plugin_abi_version() noexcept { return kPluginAbiVersion; }
inline const char* plugin_abi_tag() noexcept { return kPluginAbiTag; }

/// One exported alias of a built-in plugin: the name and the address Boost.DLL would export.
struct BuiltinAlias {
  const char* name;
  const void* address;
};
/// A built-in plugin: its id and its alias table (static storage).
struct BuiltinPlugin {
  const char* id;
  const BuiltinAlias* aliases;
  std::size_t alias_count;
};

}  // namespace runsafe

#define RUNSAFE_ABI_ADDR(fn) reinterpret_cast<const void*>(&(fn))

/// Defines the plugin's exports. INFO_FN: `runsafe::PluginInfo ()`; FACTORY_ALIAS: the kind's
/// factory alias name (create_provision / create_vehicle); FACTORY_FN: the factory function.
/// Both functions must be namespace-scope names (they may live in an anonymous namespace).
#if defined(RUNSAFE_PLUGIN_MODULE)
#define RUNSAFE_DEFINE_PLUGIN(INFO_FN, FACTORY_ALIAS, FACTORY_FN)        \
  BOOST_DLL_ALIAS(::runsafe::plugin_abi_version, runsafe_abi_version) \
  BOOST_DLL_ALIAS(::runsafe::plugin_abi_tag, runsafe_abi_tag)         \
  BOOST_DLL_ALIAS(INFO_FN, runsafe_plugin_info)                       \
  BOOST_DLL_ALIAS(FACTORY_FN, FACTORY_ALIAS)
#elif defined(RUNSAFE_PLUGIN_BUILTIN_ID)
#define RUNSAFE_DEFINE_PLUGIN(INFO_FN, FACTORY_ALIAS, FACTORY_FN)                                  \
  namespace runsafe_builtin {                                                                   \
  const ::runsafe::BuiltinPlugin& RUNSAFE_PLUGIN_BUILTIN_ID() {                                 \
    static const ::runsafe::BuiltinAlias aliases[] = {                                          \
        {::runsafe::kAliasAbiVersion, RUNSAFE_ABI_ADDR(::runsafe::plugin_abi_version)},         \
        {::runsafe::kAliasAbiTag, RUNSAFE_ABI_ADDR(::runsafe::plugin_abi_tag)},                 \
        {::runsafe::kAliasPluginInfo, RUNSAFE_ABI_ADDR(INFO_FN)},                               \
        {#FACTORY_ALIAS, RUNSAFE_ABI_ADDR(FACTORY_FN)}};                                        \
    static const ::runsafe::BuiltinPlugin plugin{RUNSAFE_ABI_STR(RUNSAFE_PLUGIN_BUILTIN_ID),    \
                                                 aliases, 4};                                   \
    return plugin;                                                                              \
  }                                                                                             \
  }
#else  // the host includes this header too; only plugin sources may expand the macro
#define RUNSAFE_DEFINE_PLUGIN(INFO_FN, FACTORY_ALIAS, FACTORY_FN) \
  static_assert(false, "build plugins with runsafe_add_plugin() (plugins/CMakeLists.txt)");
#endif

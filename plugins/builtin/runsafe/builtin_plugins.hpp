#pragma once
/// \file builtin_plugins.hpp  The built-in plugins: every shipped plugin compiled, from the same
/// sources as its module, into the library runsafe::builtin_plugins. The kernel does not link
/// them (LLVM's LINK_INTO_TOOLS: plugins go into the tools, not the core library); a program that
/// wants them links runsafe::builtin_plugins and calls initialize_builtin_plugins() once, the way
/// an LLVM tool calls InitializeAllTargets():
///
///   #include "runsafe/builtin_plugins.hpp"
///   int main() {
///     runsafe::initialize_builtin_plugins();  // PluginRegistry::add_builtins() now finds them
///     runsafe::Engine engine;                  // PluginSources::dynamic_then_builtin
///   }
#include <vector>

#include "runsafe/plugin_abi.hpp"

namespace runsafe {

/// Every plugin compiled into runsafe::builtin_plugins, sorted by id (generated table).
const std::vector<const BuiltinPlugin*>& builtin_plugins();

/// Registers builtin_plugins() with the kernel (register_builtin_plugins in runsafe/plugin.hpp),
/// so every PluginRegistry::add_builtins() and Engine uses them. Idempotent, thread-safe.
void initialize_builtin_plugins();

}  // namespace runsafe

// Plugin search path: the existing directories of the data-location policy (runsafe/paths.hpp).
#include "runsafe/paths.hpp"
#include "runsafe/plugin.hpp"

namespace runsafe {

std::vector<std::filesystem::path> PluginRegistry::search_path(
    const std::vector<std::filesystem::path>& explicit_dirs) {
  std::vector<std::filesystem::path> out;
  for (const auto& r : resolve_plugin_directories(explicit_dirs))
    if (r.exists) out.push_back(r.path);
  return out;
}

}  // namespace runsafe

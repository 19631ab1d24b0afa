// Plugin search path. The build-tree and install locations are compiled into this file only
// (plugins/CMakeLists.txt sets its compile definitions).
#include <algorithm>
#include <cstdlib>
#include <unistd.h>

#include "runsafe/plugin.hpp"

#ifndef RUNSAFE_BUILD_PLUGIN_DIR
#define RUNSAFE_BUILD_PLUGIN_DIR ""
#endif
#ifndef RUNSAFE_INSTALL_PLUGIN_DIR
#define RUNSAFE_INSTALL_PLUGIN_DIR "lib/runsafe/plugins"
#endif
#ifndef RUNSAFE_INSTALL_PREFIX
#define RUNSAFE_INSTALL_PREFIX "/usr/local"
#endif

namespace runsafe {

std::filesystem::path executable_directory() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path();
}

std::filesystem::path PluginRegistry::build_directory() { return RUNSAFE_BUILD_PLUGIN_DIR; }

std::filesystem::path PluginRegistry::install_directory() {
  return std::filesystem::path(RUNSAFE_INSTALL_PREFIX) / RUNSAFE_INSTALL_PLUGIN_DIR;
}

std::vector<std::filesystem::path> PluginRegistry::search_path(
    const std::vector<std::filesystem::path>& explicit_dirs) {
  std::vector<std::filesystem::path> candidates(explicit_dirs.begin(), explicit_dirs.end());
  if (const char* env = std::getenv("RUNSAFE_PLUGIN_PATH")) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = s.find(':', start);
      const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!part.empty()) candidates.emplace_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  const auto exe = executable_directory();
  if (!exe.empty()) candidates.push_back(exe.parent_path() / RUNSAFE_INSTALL_PLUGIN_DIR);
  candidates.push_back(install_directory());
  if (!build_directory().empty()) candidates.push_back(build_directory());

  std::vector<std::filesystem::path> out;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (!std::filesystem::is_directory(c, ec)) continue;
    auto canon = std::filesystem::weakly_canonical(c, ec);
    if (ec) canon = c;
    if (std::find(out.begin(), out.end(), canon) == out.end()) out.push_back(canon);
  }
  return out;
}

}  // namespace runsafe

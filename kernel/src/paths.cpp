// The one data-location policy (paths.hpp). The install layout is compiled into this file only
// (kernel/CMakeLists.txt); the build tree is found at run time by its marker file, so an installed
// library carries no build or source path.
#include "runsafe/paths.hpp"

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <string_view>

#include "read_file.hpp"

#ifndef RUNSAFE_INSTALL_PREFIX
#define RUNSAFE_INSTALL_PREFIX "/usr/local"
#endif
#ifndef RUNSAFE_INSTALL_BINDIR
#define RUNSAFE_INSTALL_BINDIR "bin"
#endif
#ifndef RUNSAFE_INSTALL_LIBDIR
#define RUNSAFE_INSTALL_LIBDIR "lib"
#endif
#ifndef RUNSAFE_INSTALL_DATADIR
#define RUNSAFE_INSTALL_DATADIR "share"
#endif

namespace runsafe {

namespace fs = std::filesystem;

const char* to_string(DataKind kind) noexcept {
  switch (kind) {
    case DataKind::editions: return "editions";
    case DataKind::ground_classes: return "ground classes";
    case DataKind::vehicles: return "vehicles";
    case DataKind::plugins: return "plugins";
  }
  return "?";
}

const char* environment_variable(DataKind kind) noexcept {
  switch (kind) {
    case DataKind::editions: return "RUNSAFE_PROVISIONS_DIR";
    case DataKind::ground_classes: return "RUNSAFE_GROUND_DIR";
    case DataKind::vehicles: return "RUNSAFE_VEHICLES_DIR";
    case DataKind::plugins: return "RUNSAFE_PLUGIN_PATH";
  }
  return "";
}

const char* to_string(PathRule rule) noexcept {
  switch (rule) {
    case PathRule::option: return "option";
    case PathRule::environment: return "environment";
    case PathRule::build_tree: return "build tree";
    case PathRule::relative_to_binary: return "relative to binary";
    case PathRule::install_prefix: return "install prefix";
  }
  return "?";
}

namespace {

// Folder of `kind` inside the source tree (build-tree binaries) and under <prefix>/share/runsafe.
const char* data_folder(DataKind kind) {
  switch (kind) {
    case DataKind::editions: return "provisions";
    case DataKind::ground_classes: return "ground_classes";
    case DataKind::vehicles: return "vehicles";
    case DataKind::plugins: return "plugins";
  }
  return "";
}

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

// weakly_canonical(p), else p lexically normal. For a path that exists, weakly_canonical is
// canonical after a stat of its own: canonical is tried first (the data directories of every
// command exist), and anything it cannot resolve takes weakly_canonical's own way.
fs::path normal(const fs::path& p) {
  std::error_code ec;
  if (auto c = fs::canonical(p, ec); !ec) return c;
  auto c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

std::size_t components(const fs::path& rel) {
  return static_cast<std::size_t>(std::distance(rel.begin(), rel.end()));
}

// True when the kernel code sits in the main executable (a static kernel), false for a library.
bool kernel_in_executable(fs::path* library) {
  Dl_info info{};
  link_map* map = nullptr;
  static const int anchor = 0;  // any object of this translation unit
  if (::dladdr1(&anchor, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0 || !map)
    return true;
  // The main program's link map has an empty name; a shared library's is its loaded path.
  if (map->l_name == nullptr || map->l_name[0] == '\0') return true;
  if (library) *library = map->l_name;
  return false;
}

// <prefix> for a binary installed as <prefix>/bin/<exe> or <prefix>/lib/<library>.
fs::path prefix_of_binary() {
  const fs::path bin = kernel_binary();
  if (bin.empty()) return {};
  fs::path dir = bin.parent_path();
  const std::size_t up =
      components(kernel_in_executable(nullptr) ? RUNSAFE_INSTALL_BINDIR : RUNSAFE_INSTALL_LIBDIR);
  for (std::size_t i = 0; i < up && !dir.empty(); ++i) dir = dir.parent_path();
  return dir;
}

// The build tree holding the binary: its directory, or one of the two above it, holds the marker
// file CMake writes there (build/cli/runsafe, build/tests/test_x, build/tests/fuzz/x,
// build/bench/bench_x, build/python/…). Only so close: a prefix installed *inside* a build tree
// (build/tests/package/prefix/bin/runsafe) is an install, not the build tree.
struct BuildTree {
  fs::path dir, source, plugins;
};
BuildTree read_build_tree() {
  const fs::path bin = kernel_binary();
  if (bin.empty()) return {};
  fs::path dir = bin.parent_path();
  for (int i = 0; i < 3 && !dir.empty(); ++i, dir = dir.parent_path()) {
    std::string text;
    if (detail::read_file(dir / "runsafe-build-tree.txt", text) != detail::ReadStatus::ok) {
      if (dir == dir.root_path()) break;
      continue;
    }
    BuildTree t;
    t.dir = dir;
    for (std::size_t pos = 0; pos < text.size();) {
      std::size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) nl = text.size();
      const std::string_view line(text.data() + pos, nl - pos);
      pos = nl + 1;
      if (line.rfind("source=", 0) == 0) t.source = std::string(line.substr(7));
      if (line.rfind("plugins=", 0) == 0) t.plugins = std::string(line.substr(8));
    }
    if (is_dir(t.source)) return t;
    return {};
  }
  return {};
}
// Once per process ("one read per file", issue 13): the binary does not move while it runs,
// and every default location asks.
const BuildTree& find_build_tree() {
  static const BuildTree tree = read_build_tree();
  return tree;
}

std::vector<fs::path> split_path_list(const std::string& s) {
  std::vector<fs::path> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = s.find(':', start);
    const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!part.empty()) out.emplace_back(part);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// `known_dir`: the caller has just found p to be a directory (one stat less).
ResolvedPath make(fs::path p, PathRule rule, std::string why, bool known_dir = false) {
  ResolvedPath r;
  r.exists = known_dir || is_dir(p);
  r.path = r.exists ? normal(p) : p.lexically_normal();
  r.rule = rule;
  r.why = std::move(why);
  return r;
}

// Steps 3–5: the one default location of `kind`.
ResolvedPath default_location(DataKind kind) {
  const bool plugins = kind == DataKind::plugins;
  const fs::path rel = plugins ? fs::path(RUNSAFE_INSTALL_LIBDIR) / "runsafe" / "plugins"
                               : fs::path(RUNSAFE_INSTALL_DATADIR) / "runsafe" / data_folder(kind);
  const fs::path bin = kernel_binary();
  if (const BuildTree& t = find_build_tree(); !t.dir.empty()) {
    const fs::path p = plugins ? t.plugins : t.source / data_folder(kind);
    if (is_dir(p))
      return make(p, PathRule::build_tree,
                  "the binary " + bin.string() + " is in the build tree " + t.dir.string(), true);
  }
  if (const fs::path prefix = prefix_of_binary(); !prefix.empty() && is_dir(prefix / rel))
    return make(prefix / rel, PathRule::relative_to_binary,
                "<prefix>/" + rel.string() + " of the binary " + bin.string(), true);
  const fs::path installed = fs::path(RUNSAFE_INSTALL_PREFIX) / rel;
  return make(installed, PathRule::install_prefix,
              "configured install prefix " + std::string(RUNSAFE_INSTALL_PREFIX));
}

}  // namespace

ResolvedPath resolve_data_root() {
  const fs::path rel = fs::path(RUNSAFE_INSTALL_DATADIR) / "runsafe";
  const fs::path bin = kernel_binary();
  if (const BuildTree& t = find_build_tree(); !t.dir.empty())
    return make(t.source, PathRule::build_tree,
                "the binary " + bin.string() + " is in the build tree " + t.dir.string());
  if (const fs::path prefix = prefix_of_binary(); !prefix.empty() && is_dir(prefix / rel))
    return make(prefix / rel, PathRule::relative_to_binary,
                "<prefix>/" + rel.string() + " of the binary " + bin.string());
  return make(fs::path(RUNSAFE_INSTALL_PREFIX) / rel, PathRule::install_prefix,
              "configured install prefix " + std::string(RUNSAFE_INSTALL_PREFIX));
}

fs::path kernel_binary() {
  // Once per process: the binary does not move while it runs (and each lookup was a dladdr and
  // a readlink or a canonicalisation).
  static const fs::path bin = [] {
    fs::path lib;
    if (!kernel_in_executable(&lib)) return normal(lib);
    std::error_code ec;
    auto exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return fs::path();
    return exe;
  }();
  return bin;
}

fs::path executable_directory() {
  std::error_code ec;
  auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path();
}

ResolvedPath resolve_data_directory(DataKind kind, const fs::path& explicit_dir) {
  if (!explicit_dir.empty()) return make(explicit_dir, PathRule::option, "given explicitly");
  const char* var = environment_variable(kind);
  if (const char* env = std::getenv(var); env && *env)
    return make(env, PathRule::environment, std::string("$") + var);
  return default_location(kind);
}

std::vector<ResolvedPath> resolve_plugin_directories(const std::vector<fs::path>& explicit_dirs) {
  std::vector<ResolvedPath> candidates;
  for (const auto& d : explicit_dirs) candidates.push_back(make(d, PathRule::option, "given explicitly"));
  if (const char* env = std::getenv(environment_variable(DataKind::plugins)); env && *env)
    for (const auto& d : split_path_list(env))
      candidates.push_back(make(d, PathRule::environment, "$RUNSAFE_PLUGIN_PATH"));
  candidates.push_back(default_location(DataKind::plugins));
  std::vector<ResolvedPath> out;
  for (auto& c : candidates)
    if (std::none_of(out.begin(), out.end(), [&](const ResolvedPath& o) { return o.path == c.path; }))
      out.push_back(std::move(c));
  return out;
}

}  // namespace runsafe

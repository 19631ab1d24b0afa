#pragma once
/// \file paths.hpp  The one data-location policy: where editions, ground classes, vehicle files
/// and plugin modules are looked up. Every default directory in runsafe comes from here.
///
/// Order, for every kind:
///   1. the explicit option (a `--provisions`/`--ground-dir`/`--plugin-dir` value, or the
///      EngineOptions field);
///   2. the environment variable of the kind (RUNSAFE_PROVISIONS_DIR, RUNSAFE_GROUND_DIR,
///      RUNSAFE_VEHICLES_DIR, RUNSAFE_PLUGIN_PATH — ':'-separated; an empty value counts as unset);
///   3. the build tree, only when the binary that holds the kernel code (executable or shared
///      library) lies in a runsafe build tree: the marker file `runsafe-build-tree.txt` that CMake
///      writes into the build directory is in the binary's directory or one of the two above it
///      (nothing about the build tree is compiled in); data then come from the source tree;
///   4. relative to that binary: <binary>/../share/runsafe/<kind> (plugins:
///      <binary>/../lib/runsafe/plugins), i.e. a relocated install prefix;
///   5. the configure-time install prefix (CMAKE_INSTALL_PREFIX).
/// Steps 3–5 give one default location: the first that exists (else step 5's path, so that a
/// message names where the data was expected). For plugins, steps 1–2 add to the default.
#include <filesystem>
#include <string>
#include <vector>

namespace runsafe {

/// What is being located.
enum class DataKind { editions, ground_classes, vehicles, plugins };
/// "editions", "ground classes", "vehicles", "plugins".
const char* to_string(DataKind kind) noexcept;
/// The environment variable of `kind` ("RUNSAFE_PROVISIONS_DIR", ...).
const char* environment_variable(DataKind kind) noexcept;

/// Which rule of the policy produced a directory.
enum class PathRule { option, environment, build_tree, relative_to_binary, install_prefix };
/// "option", "environment", "build tree", "relative to binary", "install prefix".
const char* to_string(PathRule rule) noexcept;

/// One resolved directory and why it was chosen.
struct ResolvedPath {
  std::filesystem::path path;
  PathRule rule = PathRule::install_prefix;
  std::string why;      ///< e.g. "$RUNSAFE_GROUND_DIR", "binary /opt/x/bin/runsafe is in the build tree /b"
  bool exists = false;  ///< whether `path` is a directory
};

/// The directory of `kind` (editions, ground classes or vehicles): the first applicable rule.
/// `explicit_dir` empty: no option given.
ResolvedPath resolve_data_directory(DataKind kind, const std::filesystem::path& explicit_dir = {});

/// The plugin directories, in search order, without duplicates: every explicit directory and
/// every $RUNSAFE_PLUGIN_PATH entry (existing or not: `exists` says), then the one default
/// location (build tree, relative to the binary, or install prefix).
std::vector<ResolvedPath> resolve_plugin_directories(
    const std::vector<std::filesystem::path>& explicit_dirs = {});

/// The binary that holds the kernel code: the executable, or the shared library the kernel is
/// linked into (empty if unknown).
std::filesystem::path kernel_binary();
/// runsafe's own data directory, the folder that holds provisions/, ground_classes/, vehicles/,
/// motion_sets/ and data/: steps 3–5 above without the kind's folder (the source tree of a
/// build-tree binary, <binary>/../share/runsafe, or <CMAKE_INSTALL_PREFIX>/share/runsafe).
/// Not affected by options or environment variables; `exists` says whether it is a directory.
ResolvedPath resolve_data_root();

/// Directory of the running executable (empty if unknown).
std::filesystem::path executable_directory();

}  // namespace runsafe

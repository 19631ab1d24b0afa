#pragma once
// Options shared by the assessment commands (check, compare, editions, plugins): where the engine
// finds its plugins and data, plus small output helpers.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"

namespace runsafe::cli {

struct EngineArgs {
  std::vector<std::string> plugin_dirs;
  std::string provisions;
  std::string ground_dir;
  bool builtin_only = false;
  bool no_builtin = false;

  void add(CLI::App* c) {
    c->add_option("--plugin-dir", plugin_dirs, "Extra plugin directory (searched first; repeatable)");
    c->add_option("--provisions", provisions, "Edition directory (default: $RUNSAFE_PROVISIONS_DIR, "
                                              "else the shipped provisions/)");
    c->add_option("--ground-dir", ground_dir, "Ground-class directory (default: $RUNSAFE_GROUND_DIR, "
                                              "else the shipped ground_classes/)");
    c->add_flag("--builtin-plugins", builtin_only, "Use only the built-in plugins (no dlopen)");
    c->add_flag("--no-builtin-plugins", no_builtin, "Use only plugin modules (no built-in fallback)");
  }
  EngineOptions options() const {
    EngineOptions o;
    for (const auto& d : plugin_dirs) o.plugin_dirs.emplace_back(d);
    o.provisions_dir = provisions;
    o.ground_dir = ground_dir;
    if (builtin_only && no_builtin) throw Error("--builtin-plugins and --no-builtin-plugins exclude each other");
    o.plugin_sources = builtin_only ? PluginSources::builtin_only
                       : no_builtin ? PluginSources::dynamic_only
                                    : PluginSources::dynamic_then_builtin;
    return o;
  }
};

/// Parses the value of a period option such as `--teq` the way `batch` parses its T_eq column: a
/// finite number > 0, else an Error (exit 3) naming the option. Never "not applicable": an
/// impossible period is an input error, and it must not reach a trace (NaN cannot be stored).
inline double parse_period_option(const std::string& option, const std::string& text) {
  double v = 0.0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v) ||
      !(v > 0.0))
    throw Error(option + ": expected a period in s > 0, got \"" + text + "\"");
  return v;
}

/// Writes `text` to `file` through the shared output writer (runsafe/output_file.hpp: unique
/// temporary file, lock, never replaces an input, a device or a symlink); "-" = stdout.
inline void write_text_file(const std::string& file, const std::string& text, OutputOptions o = {}) {
  write_output_file(file, text, o);
}

}  // namespace runsafe::cli

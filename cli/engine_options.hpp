#pragma once
// Options shared by the assessment commands (check, compare, editions, plugins): where the engine
// finds its plugins and data, plus small output helpers.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"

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

/// Writes `text` to `file` via a temporary file and a rename (nothing half-written); "-" = stdout.
inline void write_text_file(const std::string& file, const std::string& text) {
  if (file == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return;
  }
  const std::filesystem::path target(file);
  const std::filesystem::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write '" + tmp.string() + "'");
    out << text;
    if (!out.flush()) throw Error("cannot write '" + tmp.string() + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error("cannot write '" + target.string() + "'");
  }
}

}  // namespace runsafe::cli

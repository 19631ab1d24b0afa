#pragma once
// Options shared by the assessment commands (check, compare, editions, plugins): where the engine
// finds its plugins and data, plus small output helpers.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "runsafe/display.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/plugin_guard.hpp"
#include "runsafe/response_cache.hpp"

namespace runsafe::cli {

/// `runsafe --verbose`: messages and listings show absolute paths (set once by main.cpp).
inline bool& verbose_paths() {
  static bool verbose = false;
  return verbose;
}

/// Text for the user: data paths relative to the current directory or as "<data>/…" (runsafe/
/// display.hpp), unless --verbose.
inline std::string shown(const std::string& text) { return verbose_paths() ? text : relative_paths(text); }

struct EngineArgs {
  std::vector<std::string> plugin_dirs;
  std::string provisions;
  std::string ground_dir;
  bool builtin_only = false;
  bool no_builtin = false;
  std::string plugin_timeout;
  bool no_cache = false;

  void add(CLI::App* c) {
    c->add_flag("--no-cache", no_cache,
                "Do not read or write the response cache ($RUNSAFE_CACHE_DIR, else "
                "$XDG_CACHE_HOME/runsafe or ~/.cache/runsafe; also RUNSAFE_NO_CACHE=1)");
    c->add_option("--plugin-dir", plugin_dirs, "Extra plugin directory (searched first; repeatable)");
    c->add_option("--provisions", provisions, "Edition directory (default: $RUNSAFE_PROVISIONS_DIR, "
                                              "else the shipped provisions/)");
    c->add_option("--ground-dir", ground_dir, "Ground-class directory (default: $RUNSAFE_GROUND_DIR, "
                                              "else the shipped ground_classes/)");
    c->add_flag("--builtin-plugins", builtin_only, "Use only the built-in plugins (no dlopen)");
    c->add_flag("--no-builtin-plugins", no_builtin, "Use only plugin modules (no built-in fallback)");
    c->add_option("--plugin-timeout", plugin_timeout,
                  "Seconds one plugin call may take; a longer one ends the command with exit 4 "
                  "naming the plugin (default 0: no limit; docs/plugins.md)");
  }
  EngineOptions options() const {
    if (no_cache) set_response_cache_enabled(false);
    EngineOptions o;
    for (const auto& d : plugin_dirs) o.plugin_dirs.emplace_back(d);
    o.provisions_dir = provisions;
    o.ground_dir = ground_dir;
    o.absolute_paths = verbose_paths();
    if (builtin_only && no_builtin) throw Error("--builtin-plugins and --no-builtin-plugins exclude each other");
    o.plugin_sources = builtin_only ? PluginSources::builtin_only
                       : no_builtin ? PluginSources::dynamic_only
                                    : PluginSources::dynamic_then_builtin;
    if (!plugin_timeout.empty()) {
      double s = -1.0;
      const auto res = std::from_chars(plugin_timeout.data(), plugin_timeout.data() + plugin_timeout.size(), s);
      if (res.ec != std::errc() || res.ptr != plugin_timeout.data() + plugin_timeout.size() ||
          !std::isfinite(s) || s < 0.0)
        throw Error("--plugin-timeout: expected a number of seconds >= 0, got \"" + plugin_timeout + "\"");
      set_plugin_call_timeout(s);  // the watchdog of the process guards (main.cpp)
    }
    return o;
  }
};

/// The CLI's own hint for a kernel message (kernel messages never name command-line options):
/// e.g. a record without a unit → "give --motion-units gal, g or m/s2". Empty when none applies.
inline std::string cli_hint(const std::string& message) {
  if (message.find("states no unit") != std::string::npos)
    return "give the record's unit with --motion-units gal, --motion-units g or --motion-units m/s2";
  // Plain-text records (kernel/src/plain_text.cpp): the column and decimal choices.
  static const std::string by_name = "choose the acceleration column by its name, e.g. ";
  if (const auto p = message.find(by_name); p != std::string::npos) {
    std::string name = message.substr(p + by_name.size());
    name = name.substr(0, std::min(name.find(" (the time is read"), name.find(", and give the time step")));
    const bool quote = name.find_first_of(" ()[];,'\"") != std::string::npos;
    return fmt::format("read it with --column {}{}{}", quote ? "'" : "", name, quote ? "'" : "");
  }
  if (message.find("choose the acceleration column by its number") != std::string::npos ||
      message.find("choose the column by its number") != std::string::npos)
    return "give the acceleration column with --column N (N from 1)";
  if (message.find("is both the time and the acceleration column") != std::string::npos)
    return "choose the columns with --column and --time-column (or give --motion-dt without a time column)";
  if (message.find("read the file with the decimal comma declared") != std::string::npos)
    return "give --decimal comma";
  if (message.find("time step must be given") != std::string::npos)
    return "give the time step with --motion-dt SECONDS";
  if (message.find("ground-class directory") != std::string::npos) return "give the directory with --ground-dir DIR";
  if (message.find("rise, strong-motion and decay") != std::string::npos) return "give --rise, --strong and --decay";
  if (message.find("expected a record file below the motion set's data directory") != std::string::npos)
    return "to read records elsewhere on purpose, give derive --allow-motion-outside (or --records DIR)";
  if (message.find("expected a template below the motion set's data directory") != std::string::npos)
    return "give the template with derive --template FILE";
  if (message.find("a motion is only given for traces of a user motion") != std::string::npos)
    return "leave out --motion";
  if (message.find("pass that motion to replay it") != std::string::npos) return "give the record with --motion FILE";
  if (message.find("pass every one to replay it") != std::string::npos ||
      message.find("are not the trace's set of") != std::string::npos)
    return "give every record of the set, each with --motion FILE (in any order)";
  return {};
}

/// The language of the messages on stderr: a command's `--lang` sets it (set_message_language)
/// before it runs, so its errors are shown in that language (main.cpp prints them).
inline Language& message_language() {
  static Language lang = Language::en;
  return lang;
}

/// Sets the language of a command's messages: its errors on stderr (error_line) and the plugin
/// guards' reports of a plugin that crashes, exits or hangs (runsafe/plugin_guard.hpp).
inline void set_message_language(Language lang) {
  message_language() = lang;
  set_plugin_guard_language(lang);
}

/// `--lang en|ja`, the same option on every command that has one (`what`: its help text).
inline CLI::Option* add_lang_option(CLI::App* c, std::string& lang, const std::string& what) {
  return c->add_option("--lang", lang, what)->check(CLI::IsMember({"en", "ja"}));
}

/// "runsafe: error: <message>" plus the CLI's hint, as printed on stderr; in Japanese under
/// `--lang ja` (the message catalogue, runsafe/messages.hpp: an unknown text marked "(英語)").
inline std::string error_line(const std::string& raw) {
  const std::string message = shown(raw);
  const std::string hint = cli_hint(message);
  if (message_language() == Language::ja)
    return hint.empty() ? fmt::format("runsafe: エラー: {}\n", translate_message(message, Language::ja))
                        : fmt::format("runsafe: エラー: {}\n  ヒント: {}\n", translate_message(message, Language::ja),
                                      translate_message(hint, Language::ja));
  return hint.empty() ? fmt::format("runsafe: error: {}\n", message)
                      : fmt::format("runsafe: error: {}\n  hint: {}\n", message, hint);
}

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

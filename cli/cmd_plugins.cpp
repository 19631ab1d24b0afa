// runsafe plugins: the plugin load report (every attempt, with its reason).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"

namespace runsafe::cli {
namespace {

struct PluginsArgs {
  EngineArgs engine;
  bool json = false;
  std::string lang = "en";
};

int run(const PluginsArgs& a) {
  const EngineOptions o = a.engine.options();
  PluginRegistry reg;
  std::vector<std::filesystem::path> dirs;
  if (o.plugin_sources != PluginSources::builtin_only) {
    for (const auto& d : o.plugin_dirs) {
      std::error_code ec;
      if (!std::filesystem::is_directory(d, ec)) reg.load_directory(d);
    }
    dirs = PluginRegistry::search_path(o.plugin_dirs);
    for (const auto& d : dirs) reg.load_directory(d);
  }
  if (o.plugin_sources != PluginSources::dynamic_only) reg.add_builtins();
  bool bad = false;
  if (a.json) {
    nlohmann::ordered_json j;
    j["abi_version"] = kPluginAbiVersion;
    j["abi_tag"] = kPluginAbiTag;
    j["search_path"] = nlohmann::ordered_json::array();
    for (const auto& d : dirs) j["search_path"].push_back(d.string());
    j["reports"] = nlohmann::ordered_json::array();
    for (const auto& r : reg.reports())
      j["reports"].push_back({{"source", r.source}, {"status", to_string(r.status)},
                              {"message", r.message}, {"kind", r.info.kind}, {"name", r.info.name},
                              {"version", r.info.version}, {"index", r.info.index}});
    fmt::print("{}\n", j.dump(2));
  } else {
    // The listing in the command's language (the JSON keeps the English reference texts).
    const Language lang = message_language();
    const auto words = [&](const std::string& english) { return translate_message(english, lang); };
    fmt::print("{}\n{}\n",
               message_text("plugins.host", {{"version", std::to_string(kPluginAbiVersion)}, {"tag", kPluginAbiTag}}, lang),
               message_text("plugins.search_path", {}, lang));
    // Paths as every listing names them: relative, or <data>/…, unless --verbose (docs/cli.md).
    for (const auto& d : dirs) fmt::print("  {}\n", shown(d.string()));
    fmt::print("{}\n", message_text("plugins.load_report", {}, lang));
    for (const auto& r : reg.reports()) {
      fmt::print("  {:<20} {:<10} {:<16} {:<7} {}\n", words(to_string(r.status)), r.info.kind,
                 r.info.name.empty() ? "-" : r.info.name, r.info.version, shown(r.source));
      if (!r.message.empty()) fmt::print("      {}\n", shown(words(r.message)));
    }
  }
  for (const auto& r : reg.reports())
    bad = bad || (r.status != PluginLoadStatus::loaded && r.status != PluginLoadStatus::duplicate);
  (void)bad;  // a bad plugin is reported, not fatal: the others still load
  return 0;
}

const Registrar reg_plugins("plugins", 23, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PluginsArgs>();
  auto* c = app.add_subcommand("plugins", "Plugin search path and load report");
  c->add_flag("--json", args->json, "Report as JSON");
  add_lang_option(c, args->lang, "Language of the load report and the messages: en (default) or ja (the JSON "
                                 "stays English)");
  args->engine.add(c);
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli

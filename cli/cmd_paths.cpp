// runsafe paths: where each kind of data is looked up, and which rule of the one data-location
// policy (runsafe/paths.hpp) chose it.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/paths.hpp"

namespace runsafe::cli {
namespace {

struct PathsArgs {
  EngineArgs engine;
  std::string vehicles_dir;
  std::string lang = "en";  // --lang: the language of its messages
  bool json = false;
};

int run(const PathsArgs& a) {
  const EngineOptions o = a.engine.options();
  struct Row {
    DataKind kind;
    ResolvedPath where;
  };
  std::vector<Row> rows{{DataKind::editions, resolve_data_directory(DataKind::editions, o.provisions_dir)},
                        {DataKind::ground_classes, resolve_data_directory(DataKind::ground_classes, o.ground_dir)},
                        {DataKind::vehicles, resolve_data_directory(DataKind::vehicles, a.vehicles_dir)}};
  for (auto& r : resolve_plugin_directories(o.plugin_dirs)) rows.push_back({DataKind::plugins, std::move(r)});
  if (a.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& r : rows)
      j.push_back({{"kind", to_string(r.kind)},
                   {"path", r.where.path.string()},
                   {"rule", to_string(r.where.rule)},
                   {"why", r.where.why},
                   {"exists", r.where.exists}});
    fmt::print("{}\n", j.dump(2));
    return 0;
  }
  // --lang ja: the labels, kinds, rules and reasons by the catalogue; paths and variables as they are.
  const Language lang = message_language();
  const auto say = [&](const std::string& id, const MessageArgs& args = {}) { return message_text(id, args, lang); };
  // A reason the catalogue knows (paths.why.*) in `lang`; "$RUNSAFE_…" (a variable's name) as it is.
  const auto why = [&](const std::string& english) {
    const auto m = recognise_message(english);
    return m && m->id.rfind("paths.why.", 0) == 0 ? message_text(m->id, m->args, lang) : english;
  };
  fmt::print("{}\n", say("paths.binary", {{"path", kernel_binary().string()}}));
  for (const auto& r : rows) {
    const std::string kind = say(std::string("paths.kind.") + (r.kind == DataKind::editions         ? "editions"
                                                               : r.kind == DataKind::ground_classes ? "ground_classes"
                                                               : r.kind == DataKind::vehicles       ? "vehicles"
                                                                                                    : "plugins"));
    fmt::print("{:<15} {}{}\n", kind, r.where.path.string(), r.where.exists ? "" : say("paths.missing"));
    const auto rule = [&] {
      switch (r.where.rule) {
        case PathRule::option: return "option";
        case PathRule::environment: return "environment";
        case PathRule::build_tree: return "build_tree";
        case PathRule::relative_to_binary: return "relative_to_binary";
        case PathRule::install_prefix: return "install_prefix";
      }
      return "option";
    }();
    fmt::print("{:<15} {}\n", "", say("paths.rule", {{"rule", say(std::string("paths.rule.") + rule)},
                                                      {"why", why(r.where.why)}}));
  }
  return 0;
}

const Registrar reg_paths("paths", 24, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PathsArgs>();
  auto* c = app.add_subcommand(
      "paths", "Where editions, ground classes, vehicles and plugins are looked up, and why");
  c->add_flag("--json", args->json, "Report as JSON (a list of {kind, path, rule, why, exists})");
  c->add_option("--vehicles-dir", args->vehicles_dir,
                "Vehicle-data directory (default: $RUNSAFE_VEHICLES_DIR, else the shipped vehicles/)");
  add_lang_option(c, args->lang,
                  "Language of the output and the messages (the JSON stays English): en (default) or ja");
  args->engine.add(c);
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli

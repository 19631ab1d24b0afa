// runsafe editions list|show ID: the editions in the provisions directory.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"

namespace runsafe::cli {
namespace {

struct EditionsArgs {
  EngineArgs engine;
  std::string id;
};

EditionCatalog catalog(const EngineArgs& a) {
  return EditionCatalog::load(a.provisions.empty() ? EditionCatalog::default_directory()
                                                   : std::filesystem::path(a.provisions));
}

int list(const EditionsArgs& a) {
  const EditionCatalog c = catalog(a.engine);
  fmt::print("editions in {}\n", c.directory().string());
  for (const auto& e : c.editions())
    fmt::print("{} {:<28} {:>5} {:>3} {:<14} {}\n", e.id == c.default_edition() ? "*" : " ", e.id,
               e.year, e.response.symbol(), e.plugin_name, e.title);
  if (!c.default_edition().empty()) fmt::print("(* default edition, from {})\n", c.defaults_file().filename().string());
  return 0;
}

int show(const EditionsArgs& a) {
  const EditionCatalog c = catalog(a.engine);
  const Edition& e = c.at(a.id);
  fmt::print("id           {}\ntitle        {}\ndocument     {}\npublisher    {}\nyear         {}\n", e.id,
             e.title, e.document, e.publisher, e.year);
  fmt::print("file         {}\nsha256       {}\n", e.file.string(), e.file_sha256);
  fmt::print("plugin       {} (>= {})\nindex        {}\n", e.plugin_name, e.plugin_min_version,
             e.response.symbol());
  fmt::print("response     {}\n", e.response.describe());
  fmt::print("combination  {}\nT_eq range   [{}, {}] s\n", to_string(e.combination), e.teq_min, e.teq_max);
  fmt::print("clauses      response: {}\n             limit: {}\n             verdict: {}\n",
             e.clause("response"), e.clause("limit"), e.clause("verdict"));
  fmt::print("limit        {}\n", nlohmann::json::parse(e.limit_json).dump(2));
  fmt::print("assumptions\n");
  for (const auto& x : e.assumptions) {
    fmt::print("  - {}: {}\n", x.id, x.text);
    for (const auto& alt : x.alternatives) fmt::print("      alternative: {}\n", alt);
  }
  if (!e.provenance.empty()) fmt::print("provenance\n");
  for (const auto& [k, v] : e.provenance) fmt::print("  {}: {}\n", k, v);
  return 0;
}

const Registrar reg("editions", 22, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EditionsArgs>();
  auto* c = app.add_subcommand("editions", "List the editions or show one");
  c->require_subcommand(1);
  auto* l = c->add_subcommand("list", "List the editions (the default is starred)");
  auto* s = c->add_subcommand("show", "Show one edition: definition, limit data, assumptions");
  s->add_option("id", args->id, "Edition id")->required();
  args->engine.add(l);
  args->engine.add(s);
  l->callback([args, &exit_code] { exit_code = list(*args); });
  s->callback([args, &exit_code] { exit_code = show(*args); });
});

}  // namespace
}  // namespace runsafe::cli

// runsafe grounds list | show: the ground classes, their target spectra, motions and provenance.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command_core.hpp"
#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/messages.hpp"

namespace runsafe::cli {
namespace {

struct GroundsArgs {
  std::string dir;
  std::string lang = "en";  // --lang: the language of its messages
  std::string ground;
  std::string level;
  bool json = false;
};

std::filesystem::path directory(const GroundsArgs& a) {
  return a.dir.empty() ? GroundCatalog::default_directory() : std::filesystem::path(a.dir);
}

// Periods of the printed spectrum table [s].
const std::vector<double> kTablePeriods = {0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8,
                                           1.0,  1.2, 1.4,  1.6, 2.0, 2.5, 3.0, 4.0, 5.0};

// Whether a design motion's file still has the hash its YAML pins ("ok", "mismatch", "missing"),
// so that `grounds show` never lists a pinned hash as if it had been checked (review, minor list).
std::string file_check(const DesignMotionRef& m, std::string* actual_prefix = nullptr) {
  try {
    require_regular_file(m.file, kMaxTraceBytes, "design-motion");
    const std::string h = sha256_file(m.file);
    if (h == m.sha256) return "ok";
    if (actual_prefix) *actual_prefix = h.substr(0, 8);
    return "mismatch";
  } catch (const std::exception&) {
    return "missing";
  }
}

nlohmann::json level_json(const GroundLevel& l) {
  nlohmann::json j;
  j["id"] = l.id;
  j["description"] = l.description;
  j["source"] = l.source;
  j["status"] = to_string(l.status);
  j["formula"] = l.target.formula();
  j["damping"] = l.target.damping;
  j["max_corner_jump"] = l.target.max_corner_jump();
  j["sources"] = nlohmann::json::object();
  for (const auto& [k, v] : l.coefficient_sources) j["sources"][k] = v;
  j["table"] = nlohmann::json::array();
  for (double t : kTablePeriods)
    j["table"].push_back({{"T_s", t}, {"sa_gal", l.target.sa(t) * 100.0}});
  j["motions"] = nlohmann::json::array();
  for (const auto& m : l.motions)
    j["motions"].push_back(
        {{"label", m.label}, {"file", m.file.string()}, {"sha256", m.sha256}, {"file_check", file_check(m)}});
  j["generated_by"] = l.generated_by;
  return j;
}

// The words of the listing in the command's --lang (the catalogue's grounds.* rows); ids, numbers,
// file names and the data files' own texts (names, descriptions, sources) as they are.
std::string grounds_says(const std::string& id, const MessageArgs& args = {}) {
  return message_text(id, args, message_language());
}

void print_level(const GroundLevel& l) {
  std::cout << "\n" << grounds_says("grounds.level_head", {{"level", l.id}, {"description", l.description}}) << "\n";
  std::cout << grounds_says("grounds.target", {{"formula", l.target.formula()}}) << "\n";
  std::cout << grounds_says("grounds.corner_jump", {{"jump", fmt::format("{:.3f}", 100.0 * l.target.max_corner_jump())}})
            << "\n";
  if (!l.target.discontinuity_reason.empty())
    std::cout << grounds_says("grounds.discontinuity", {{"reason", l.target.discontinuity_reason}}) << "\n";
  std::cout << grounds_says("grounds.level_source", {{"source", l.source}}) << "\n";
  for (const auto& [k, v] : l.coefficient_sources) std::cout << fmt::format("    {:<8} {}\n", k, v);
  std::cout << "  T [s]    Sa [gal]\n";
  for (double t : kTablePeriods)
    std::cout << fmt::format("  {:5.2f}  {:9.1f}\n", t, l.target.sa(t) * 100.0);
  std::cout << grounds_says("grounds.motions", {{"n", std::to_string(l.motions.size())}}) << "\n";
  for (const auto& m : l.motions) {
    std::string prefix;
    const std::string c = file_check(m, &prefix);
    std::cout << fmt::format("    {:<12} {}  sha256 {}  {}\n", m.label, m.file.filename().string(), m.sha256,
                             c == "ok"         ? grounds_says("grounds.file_ok")
                             : c == "mismatch" ? grounds_says("grounds.file_mismatch", {{"prefix", prefix}})
                                               : grounds_says("grounds.file_missing"));
  }
  if (!l.generated_by.empty()) std::cout << grounds_says("grounds.generated_by", {{"how", l.generated_by}}) << "\n";
}

int list(const GroundsArgs& a) {
  const auto cat = GroundCatalog::load(directory(a));
  if (a.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& g : cat.classes())
      j.push_back({{"id", g.id},
                   {"name", g.name},
                   {"levels", g.level_ids()},
                   {"file", g.file.string()},
                   {"sha256", g.file_sha256},
                   {"status", to_string(g.status)}});
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const bool ja = message_language() == Language::ja;
  std::cout << shown(grounds_says("grounds.list_head", {{"dir", cat.directory().string()}}) + "\n");
  for (const auto& g : cat.classes()) {
    std::string lv;
    for (const auto& l : g.levels)
      lv += (lv.empty() ? "" : ja ? "、" : ", ") +
            grounds_says("grounds.level_motions", {{"level", l.id}, {"n", std::to_string(l.motions.size())}});
    std::cout << fmt::format("  {:<4} {:<40} {}\n", g.id, g.name, lv);
  }
  // what the standard has but the data does not: from the directory's index.yaml
  std::string missing;
  const std::string sep = ja ? "、" : ", ";
  for (const auto& n : cat.classes_not_shipped()) missing += (missing.empty() ? "" : sep) + n.id;
  for (const auto& n : cat.levels_not_shipped())
    missing += (missing.empty() ? "" : sep) + grounds_says("grounds.level_word", {{"level", n.id}});
  if (!missing.empty())
    std::cout << shown(grounds_says("grounds.not_shipped", {{"missing", missing}, {"dir", cat.directory().string()}}) + "\n");
  return 0;
}

int show(const GroundsArgs& a) {
  const auto cat = GroundCatalog::load(directory(a));
  const GroundClass& g = cat.at(a.ground);
  std::vector<const GroundLevel*> lv;
  if (a.level.empty())
    for (const auto& l : g.levels) lv.push_back(&l);
  else
    lv.push_back(&g.level(a.level));
  if (a.json) {
    nlohmann::json j = {{"id", g.id},
                        {"name", g.name},
                        {"description", g.description},
                        {"standard", g.standard},
                        {"source", g.source},
                        {"status", to_string(g.status)},
                        {"file", g.file.string()},
                        {"sha256", g.file_sha256}};
    j["levels"] = nlohmann::json::array();
    for (const auto* l : lv) j["levels"].push_back(level_json(*l));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{} — {}\n{}\n", g.id, g.name, g.description);
  const std::string status = message_language() == Language::ja ? data_status_ja(to_string(g.status))
                                                                 : std::string(to_string(g.status));
  std::cout << grounds_says("grounds.show_standard", {{"standard", g.standard}}) << "\n"
            << grounds_says("grounds.show_source", {{"source", g.source}}) << "\n"
            << grounds_says("grounds.show_status", {{"status", status}}) << "\n"
            << grounds_says("grounds.show_file", {{"file", shown(g.file.string())}, {"sha256", g.file_sha256}}) << "\n";
  for (const auto* l : lv) print_level(*l);
  return 0;
}

const Registrar reg_grounds("grounds", 40, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GroundsArgs>();
  auto* c =
      app.add_subcommand("grounds", "Ground classes: target spectra, design motions, provenance");
  c->require_subcommand(0, 1);  // `runsafe grounds` alone lists
  // One spelling across commands: --ground-dir, as in check, compare, nomogram, report, batch.
  // It may stand before or after the subcommand (fallthrough).
  c->add_option(
      "--ground-dir", args->dir,
      "directory of ground-class YAML files (default: $RUNSAFE_GROUND_DIR, else the shipped set)");
  add_lang_option(c, args->lang,
                  "Language of the output and the messages (the JSON stays English): en (default) or ja");
  c->fallthrough();
  auto* l = c->add_subcommand("list", "list the ground classes and their levels");
  l->add_flag("--json", args->json, "print JSON");
  l->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = list(*args);
  });
  c->callback([c, args, &exit_code] {
    set_message_language(parse_language(args->lang));
    if (c->get_subcommands().empty()) exit_code = list(*args);
  });
  auto* s = c->add_subcommand("show", "spectrum table, motions and provenance of one class");
  s->add_option("ground", args->ground, "ground class id (G0 … G5)")->required();
  s->add_option("--level", args->level, "only this level (L1, L2-II; L2 = L2-II)");
  s->add_flag("--json", args->json, "print JSON");
  s->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = show(*args);
  });
  c->footer(
      "Examples:\n  runsafe grounds list\n  runsafe grounds show G3 --level L1\n"
      "  runsafe grounds show S1 --ground-dir my_site/");
});

}  // namespace
}  // namespace runsafe::cli

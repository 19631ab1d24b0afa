// runsafe compare: one structure through every edition, side by side.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>
#include <nlohmann/json.hpp>

#include "command_core.hpp"
#include "commands.hpp"
#include "engine_options.hpp"
#include "motion_args.hpp"
#include "runsafe/summary.hpp"

namespace runsafe::cli {
namespace {

struct CompareArgs {
  EngineArgs engine;
  MotionArgs motions;
  std::string ground, level, json, teq;
  std::vector<std::string> editions;
  std::string lang = "en";  // --lang: the verdict words, titles, reasons and messages
  int precision = 4;
  bool all = false;
};

// The editions compared by default: those of the standards. The index studies (basis kind
// "index-study", e.g. the PV alternative: not part of any standard) only with --all or by name in
// --editions; a user comparing editions compares what the standards require (usability #44).
// `left_out` gets the ids not shown. All of them when every edition is a study.
std::vector<std::string> default_editions(const Engine& engine, std::vector<std::string>& left_out) {
  std::vector<std::string> shown_ids;
  for (const auto& id : engine.editions().ids())
    (engine.editions().at(id).basis_kind == "index-study" ? left_out : shown_ids).push_back(id);
  if (shown_ids.empty()) left_out.clear();  // nothing but studies: compare them all
  return shown_ids.empty() ? engine.editions().ids() : shown_ids;
}

int run(const CompareArgs& a) {
  const double teq = parse_period_option("--teq", a.teq);
  const auto rule = a.motions.combination();
  if (!a.motions.given() && a.ground.empty()) throw Error("compare: give --ground CLASS (e.g. G3) or --motion FILE");
  const std::vector<Motion> motions = a.motions.read();
  Engine engine(a.engine.options());
  std::vector<std::string> left_out;
  const std::vector<std::string> only =
      a.all || !a.editions.empty() ? a.editions : default_editions(engine, left_out);
  const std::vector<Verdict> verdicts = compare_editions(engine, a.ground, a.level, teq, motions, rule, only);
  if (!a.json.empty()) write_text_file(a.json, traces_json_array(verdicts));
  if (a.json != "-") {
    // --lang ja: the frame, verdict words, indicative reasons and the rows' messages by the
    // catalogue, the titles by the translations file; ids, numbers and the data's words as they are.
    const DisplayOptions d{a.precision, message_language(), engine.editions().directory()};
    const bool ja = d.lang == Language::ja;
    const auto say = [&](const std::string& id, const MessageArgs& args = {}) {
      return message_text(id, args, d.lang);
    };
    const std::string sep = ja ? "、" : ", ";
    if (motions.empty()) {
      // The canonical ids the verdicts carry ("g3" → G3), as check prints them.
      const auto& req = verdicts.front().trace.request;
      const std::string level = !req.level.empty() ? req.level
                                : a.level.empty()  ? engine.editions().default_level()
                                                   : a.level;
      fmt::print("{}\n", say("compare.head.design", {{"teq", fmt::format("{}", teq)},
                                                     {"ground", req.ground_class.empty() ? a.ground : req.ground_class},
                                                     {"level", level}}));
    } else {
      std::vector<std::string> names;
      for (const auto& v : verdicts.front().trace.motions) names.push_back(v.label);
      if (names.empty())
        for (const auto& f : a.motions.files) names.push_back(std::filesystem::path(f).filename().string());
      fmt::print("{}{}{}{}\n",
                 say(motions.size() == 1 ? "compare.head.record" : "compare.head.records",
                     {{"teq", fmt::format("{}", teq)}, {"names", fmt::format("{}", fmt::join(names, sep))}}),
                 motions.size() > 1
                     ? say("compare.head.combined",
                           {{"rule", rule ? say(fmt::format("compare.rule.{}", to_string(*rule))) : say("compare.head.each_rule")}})
                     : std::string(),
                 a.level.empty() ? say("compare.head.no_level") : say("compare.head.level", {{"level", a.level}}),
                 a.ground.empty() ? "" : say("compare.head.site_class", {{"ground", a.ground}}));
      for (const auto& m : verdicts.front().trace.motions)
        if (const std::string desc = motion_description(m, d); !desc.empty())
          fmt::print("{}\n", say("compare.motion", {{"label", m.label}, {"description", desc}}));
      // The records' plausibility warnings (unit, time step, duration), as check prints them
      // beside its verdict: the rows below rest on them (the review's N1, on this command).
      std::vector<std::string> warned;
      for (const auto& v : verdicts)
        for (const auto& w : v.warnings)
          if (std::find(warned.begin(), warned.end(), w) == warned.end()) warned.push_back(w);
      for (const auto& w : warned)
        fmt::print("{}\n", say("compare.warning", {{"warning", translate_message(w, d.lang)}}));
    }
    std::size_t wid = 7;  // the id column as wide as the longest id
    for (const auto& v : verdicts) wid = std::max(wid, v.trace.request.edition.size());
    fmt::print("{:<{}} {:>5} {:>10} {:>10} {:>5} {:>7}  {}\n", say("compare.col.edition"), wid,
               say("compare.col.index"), say("compare.col.response"), say("compare.col.limit"),
               say("compare.col.unit"), say("compare.col.utilisation"), say("compare.col.verdict"));
    std::set<std::string> vehicles, criteria, indices, kinds;
    // The indicative reasons once each, under the table: a row names its set by number ("[1]").
    std::vector<std::string> reason_sets;
    const auto reasons_of = [&](const Trace& t) -> std::string {
      if (!t.indicative || t.indicative_reasons.empty()) return {};
      std::string text;
      for (const auto& r : t.indicative_reasons)
        text += (text.empty() ? "" : d.lang == Language::ja ? "。" : "; ") + indicative_reason(t, r, d.lang);
      auto it = std::find(reason_sets.begin(), reason_sets.end(), text);
      if (it == reason_sets.end()) it = reason_sets.insert(reason_sets.end(), text);
      return (d.lang == Language::ja ? "" : " ") +
             message_text("compare.indicative_mark", {{"n", std::to_string(it - reason_sets.begin() + 1)}}, d.lang);
    };
    for (const auto& v : verdicts) {
      const auto& t = v.trace;
      const Edition& e = engine.editions().at(t.request.edition);
      const bool valued = v.status == VerdictStatus::pass || v.status == VerdictStatus::fail;
      fmt::print("{:<{}} {:>5} {:>10} {:>10} {:>5} {:>7}  {}{}\n", t.request.edition, wid, e.response.symbol(),
                 valued ? display_number(v.response, d.precision) : "-",
                 valued ? display_number(v.limit, d.precision) : "-", valued ? v.unit : "",
                 valued ? display_number(v.utilisation, d.precision) : "-",
                 verdict_word(t.status, d.lang) + reasons_of(t),
                 valued ? std::string()
                        : fmt::format("{}{}", d.lang == Language::ja ? "：" : ": ",
                                      translate_message(shown(v.message), d.lang)));
      // What the limit rests on, in check's words (derived, reconstructed, the car's calibration
      // label): a row is never read as the printed standard's.
      fmt::print("    {}\n", message_text("compare.title", {{"title", verdict_edition_title(t, d)}}, d.lang));
      const MessageArgs source{{"year", fmt::format("{}", e.year)}, {"document", e.document}};
      const std::string what = say(e.basis_kind == "index-study" ? "compare.kind.study" : "compare.kind.standard", source);
      const std::string status(to_string(e.status));
      fmt::print("    {}\n", say("compare.basis", {{"what", what},
                                                   {"status", ja ? data_status_ja(status) : status},
                                                   {"vehicle", e.basis_vehicle.empty() ? say("compare.not_stated")
                                                                                       : e.basis_vehicle},
                                                   {"criterion", e.basis_criterion.empty() ? say("compare.not_stated")
                                                                                           : e.basis_criterion}}));
      vehicles.insert(e.basis_vehicle);
      criteria.insert(e.basis_criterion);
      indices.insert(e.response.symbol());
      kinds.insert(e.basis_kind);
    }
    for (std::size_t i = 0; i < reason_sets.size(); ++i)
      fmt::print("{}\n", message_text("compare.indicative_reasons",
                                      {{"n", std::to_string(i + 1)}, {"reasons", reason_sets[i]}}, d.lang));
    std::vector<std::string> differ;
    if (indices.size() > 1) differ.push_back(say("compare.differ.index"));
    if (vehicles.size() > 1) differ.push_back(say("compare.differ.vehicle"));
    if (criteria.size() > 1) differ.push_back(say("compare.differ.criterion"));
    if (kinds.size() > 1) differ.push_back(say("compare.differ.kind"));
    if (!differ.empty()) fmt::print("{}\n", say("compare.differ", {{"what", fmt::format("{}", fmt::join(differ, sep))}}));
    if (!left_out.empty())
      fmt::print("{}\n", say(left_out.size() == 1 ? "compare.not_shown_one" : "compare.not_shown_many",
                             {{"n", std::to_string(left_out.size())}, {"ids", fmt::format("{}", fmt::join(left_out, sep))}}));
  }
  for (const auto& v : verdicts)
    if (v.status == VerdictStatus::error) return 3;
  return 0;
}

const Registrar reg_compare("compare", 21, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  auto* c = app.add_subcommand("compare", "Run one structure through every edition side by side "
                                          "(exit 0, or 3 if any edition errs)");
  c->add_option("--ground", args->ground, "Ground class (G0 ... G5); with --motion, the site's class (recorded)");
  c->add_option("--level", args->level, "Seismic level: L1 (default), L2-II");
  c->add_option("--teq", args->teq, "Equivalent natural period T_eq [s]")->required();
  c->add_option("--json", args->json, "Write a JSON list of the traces to FILE ('-' = stdout)");
  auto* only = c->add_option("--editions", args->editions,
                             "Only these editions, in this order (comma-separated ids; default: the editions of "
                             "the standards, without the index studies)")
                   ->delimiter(',');
  c->add_flag("--all", args->all, "Every edition, the index studies (e.g. the PV alternative) included")
      ->excludes(only);
  c->add_option("--precision", args->precision, "Significant digits of displayed numbers (default 4)")
      ->check(CLI::Range(1, 17));
  add_lang_option(c, args->lang,
                  "Language of the verdict words, titles, indicative reasons and messages: en (default) or ja");
  args->motions.add(c, true);
  args->engine.add(c);
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));  // its errors too
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli

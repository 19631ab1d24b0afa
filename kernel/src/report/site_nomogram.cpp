// The response curve of site records (user motions) on a nomogram: the record's own response
// over T_eq against the limit lines, through the nomogram's public computation
// (compute_motion_responses + combine_responses), so a point equals `check --motion` there.
#include <fmt/format.h>

#include <algorithm>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/nomogram.hpp"
#include "runsafe/plausibility.hpp"

namespace runsafe {

void add_site_curves(Nomogram& n, Engine& engine, const NomogramOptions& o, std::span<const Motion> motions,
                     const std::vector<std::string>& labels, std::optional<Combination> rule) {
  if (motions.empty()) throw Error("site-record curve: no motion given");
  const std::vector<double> grid = teq_grid(o.teq_first, o.teq_last, o.teq_step);
  // One curve per distinct (response definition, rule) of the drawn editions, as for a class.
  struct Group {
    ResponseDefinition def;
    Combination rule;
    std::vector<std::string> editions;
  };
  std::vector<Group> groups;
  for (const auto& L : n.limits) {
    const Edition& e = engine.editions().at(L.edition);
    const Combination r = rule.value_or(e.combination);
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const Group& x) { return x.def == e.response && x.rule == r; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{e.response, r, {}});
    g->editions.push_back(e.id);
  }
  std::vector<std::string> names = labels;
  names.resize(motions.size());
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].empty()) names[i] = fmt::format("record {}", i + 1);
  // The record checks of `check --motion` (docs/security.md, "Plausibility"): a time step the
  // samples refuse is refused here too, and a unit or time-step warning becomes a note under the
  // figure, so that a curve of a slipped record is never drawn without a word.
  for (std::size_t i = 0; i < motions.size(); ++i) {
    for (auto& w : record_time_scale_warnings(motions[i], names[i])) n.notes.push_back(std::move(w));
    if (std::string w = pga_plausibility_warning(motions[i], names[i]); !w.empty()) n.notes.push_back(std::move(w));
  }
  for (const auto& g : groups) {
    const MotionResponses mr = compute_motion_responses(motions, g.def, grid, o.threads);
    NomogramResponse R;
    R.site_records = true;
    R.level = n.level;
    R.combination = g.rule;
    R.definition = g.def.describe();
    R.editions = g.editions;
    R.motion_labels = names;
    R.teq = grid;
    R.combined = combine_responses(mr.values, g.rule);
    R.per_motion = mr.values;
    n.responses.push_back(std::move(R));
  }
}

}  // namespace runsafe

// The nomogram: limit lines through the editions' provisions, response curves through the same
// crest-response + SI numerics as the engine, multithreaded over (motion, T_eq) cells.
#include "runsafe/nomogram.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <thread>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/response.hpp"
#include "runsafe/figure.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/response_cache.hpp"

namespace runsafe {

std::vector<double> teq_grid(double first, double last, double step) {
  if (!(first > 0.0) || !(last >= first) || !(step > 0.0) || !std::isfinite(last))
    throw Error(fmt::format("T_eq grid: need 0 < first <= last and step > 0 (got first {}, last {}, "
                            "step {})",
                            first, last, step));
  const double inv = 1.0 / step;
  const double n_per_s = std::round(inv);
  std::vector<double> g;
  if (n_per_s >= 1.0 && std::fabs(inv - n_per_s) < 1e-9 * n_per_s) {
    // k / n: the grid values equal the decimal literals a user would type (0.8, 1.25, ...).
    const auto k0 = static_cast<long long>(std::llround(first * n_per_s));
    const auto k1 = static_cast<long long>(std::floor(last * n_per_s + 1e-6));
    for (long long k = k0; k <= k1; ++k) g.push_back(static_cast<double>(k) / n_per_s);
  } else {
    const auto n = static_cast<long long>(std::floor((last - first) / step + 1e-9));
    for (long long i = 0; i <= n; ++i) g.push_back(first + static_cast<double>(i) * step);
  }
  if (g.size() > 1000000) throw Error("T_eq grid: more than 1,000,000 points");
  return g;
}

MotionResponses compute_motion_responses(std::span<const Motion> motions,
                                         const ResponseDefinition& def,
                                         std::span<const double> teq, unsigned threads) {
  MotionResponses out;
  out.teq.assign(teq.begin(), teq.end());
  out.unit = def.unit();
  out.values.assign(motions.size(), std::vector<double>(teq.size(), 0.0));
  if (motions.empty() || teq.empty()) return out;
  for (double t : teq)
    if (!(t > 0.0) || !std::isfinite(t)) throw Error(fmt::format("T_eq must be > 0, got {}", t));

  // The persistent cache (runsafe/response_cache.hpp; off unless enabled): the points it holds
  // are taken from it, bit for bit what the computation below returned when it stored them.
  ResponseCurveCache stored(motions, def);
  std::vector<std::size_t> todo;  // grid indices still to compute
  for (std::size_t i = 0; i < teq.size(); ++i) {
    if (const double* v = stored.find(teq[i])) {
      for (std::size_t m = 0; m < motions.size(); ++m) out.values[m][i] = v[m];
    } else {
      todo.push_back(i);
    }
  }
  if (todo.empty()) return out;

  // One evaluator per distinct dt, shared read-only by all workers (const-callable).
  ResponseEvaluatorCache evaluators;
  std::vector<const ResponseEvaluator*> ev(motions.size(), nullptr);
  for (std::size_t m = 0; m < motions.size(); ++m) ev[m] = &evaluators.get(def, motions[m].dt());
  const std::size_t cells = motions.size() * todo.size();
  unsigned n = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  n = static_cast<unsigned>(std::min<std::size_t>(n, cells));
  std::atomic<std::size_t> next{0};
  std::vector<std::string> errors(n);
  auto work = [&](unsigned w) {
    try {
      for (std::size_t c = next++; c < cells; c = next++) {
        const std::size_t m = c / todo.size(), i = todo[c % todo.size()];
        out.values[m][i] = (*ev[m])(motions[m], teq[i]);  // the engine's computation
      }
    } catch (const std::exception& e) {
      errors[w] = e.what();
      next = cells;  // stop the others early
    }
  };
  if (n <= 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < n; ++w) pool.emplace_back(work, w);
    for (auto& t : pool) t.join();
  }
  for (const auto& e : errors)
    if (!e.empty()) throw Error("response curve: " + e);
  if (stored.enabled()) {
    std::vector<double> col(motions.size());
    for (std::size_t i : todo) {
      for (std::size_t m = 0; m < motions.size(); ++m) col[m] = out.values[m][i];
      stored.add(teq[i], col);
    }
    stored.save();
  }
  return out;
}

std::vector<double> combine_responses(const std::vector<std::vector<double>>& values, Combination rule) {
  if (values.empty()) return {};
  const std::size_t n = values.front().size();
  std::vector<double> out(n);
  std::vector<double> col(values.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t m = 0; m < values.size(); ++m) col[m] = values[m].at(i);
    out[i] = combine(col, rule);
  }
  return out;
}

Nomogram build_nomogram(Engine& engine, const NomogramOptions& o) {
  Nomogram n;
  n.index = o.index;
  n.per_motion_curves = o.per_motion_curves;
  const EditionCatalog& cat = engine.editions();
  n.level = canonical_level_id(o.level.empty() ? cat.default_level() : o.level);
  if (o.mark_teq.has_value() != o.mark_value.has_value())
    throw Error("nomogram mark: give both T_eq and the index value");
  n.mark_teq = o.mark_teq;
  n.mark_value = o.mark_value;
  n.mark_label = o.mark_label.empty() ? (o.lang == "ja" ? "照査点" : "check point") : o.mark_label;
  n.lang = o.lang;
  n.editions_dir = engine.editions().directory();
  if (!(o.figure_width >= 360.0 && o.figure_width <= 1600.0))
    throw Error(fmt::format("nomogram: figure width {} outside 360 … 1600", o.figure_width));
  n.figure_width = o.figure_width;
  const std::vector<double> grid = teq_grid(o.teq_first, o.teq_last, o.teq_step);

  // Editions: explicit ones must exist; those of another index or unit are left out with a note.
  std::vector<const Edition*> eds;
  std::vector<std::string> ids = o.editions;
  if (ids.empty()) {
    const Edition* d = cat.default_edition().empty() ? nullptr : cat.find(cat.default_edition());
    if (d && d->response.index == o.index) ids = {d->id};
    else ids = cat.ids();
  }
  for (const auto& id : ids) {
    const Edition& e = cat.at(id);  // throws listing the known ids
    if (e.response.index != o.index) {
      n.notes.push_back(fmt::format("edition {} compares {}, not {}: not drawn", e.id, e.response.symbol(),
                                    to_string(o.index)));
      continue;
    }
    const std::string u = e.response.unit();
    if (n.unit.empty()) n.unit = u;
    if (u != n.unit) {
      n.notes.push_back(fmt::format("edition {} gives {} in {}, the axis is in {}: not drawn", e.id,
                                    e.response.symbol(), u, n.unit));
      continue;
    }
    eds.push_back(&e);
  }
  if (eds.empty())
    throw Error(fmt::format("nomogram: no {} edition to draw (editions: {})", to_string(o.index),
                            fmt::join(cat.ids(), ", ")));

  // Limit lines: the bound provision at each grid T_eq inside the validity range only.
  for (const Edition* e : eds) {
    const Provision& prov = engine.provision(e->id);
    NomogramLimit L;
    L.edition = e->id;
    L.title = e->title;
    L.unit = n.unit;
    L.clause = e->clause("limit");
    const Plugin* p = engine.plugins().find(e->plugin_name, "provision");
    if (p) L.plugin = p->info().name + " " + p->info().version;
    L.teq_min = e->teq_min;
    L.teq_max = e->teq_max;
    if (e->id != cat.default_edition()) {
      L.style_rank = 1;
      for (const auto& other : cat.ids())
        if (other != cat.default_edition() && other < e->id) ++L.style_rank;
    }
    std::size_t skipped = 0;
    for (double t : grid) {
      if (t < e->teq_min || t > e->teq_max) continue;  // the engine's validity test
      const LimitEvaluation lim = call_plugin("plugin '" + e->plugin_name + "': limit",
                                              [&] { return prov.limit(t); });
      if (!lim.applicable) {
        ++skipped;
        continue;
      }
      if (lim.unit != n.unit)
        throw Error(fmt::format("plugin '{}' returned a limit in '{}', expected '{}'", e->plugin_name,
                                lim.unit, n.unit));
      L.teq.push_back(t);
      L.value.push_back(lim.value);
    }
    if (skipped)
      n.notes.push_back(fmt::format("{}: the provision gives no limit at {} grid point(s) inside "
                                    "[{}, {}] s (not extrapolated)",
                                    e->id, skipped, e->teq_min, e->teq_max));
    if (L.teq.empty())
      n.notes.push_back(fmt::format("{}: no limit on the grid {}–{} s", e->id, o.teq_first, o.teq_last));
    n.limits.push_back(std::move(L));
  }

  // Response curves: per ground class × distinct response definition, combined per rule.
  const GroundCatalog* ground = engine.ground();
  if (!o.class_curves) {
    // a nomogram of site records: the caller adds their curves (add_site_curves)
  } else if (!ground) {
    n.notes.push_back("no ground classes: " + engine.ground_error());
  } else {
    const std::vector<std::string> classes = o.ground_classes.empty() ? ground->ids() : o.ground_classes;
    struct DefGroup {
      ResponseDefinition def;
      std::vector<std::pair<Combination, std::vector<std::string>>> rules;  // rule → editions
    };
    std::vector<DefGroup> groups;
    for (const Edition* e : eds) {
      const ResponseDefinition& d = e->response;
      auto g = std::find_if(groups.begin(), groups.end(), [&](const DefGroup& x) { return x.def == d; });
      if (g == groups.end()) g = groups.insert(groups.end(), DefGroup{d, {}});
      auto r = std::find_if(g->rules.begin(), g->rules.end(),
                            [&](const auto& x) { return x.first == e->combination; });
      if (r == g->rules.end()) r = g->rules.insert(g->rules.end(), {e->combination, {}});
      r->second.push_back(e->id);
    }
    for (const auto& requested : classes) {
      const GroundClass& gc = ground->at(requested);
      const std::string& cid = gc.id;  // the canonical id ("g3" → G3): label and style as for G3
      const GroundLevel* lvl = nullptr;
      try {
        lvl = &gc.level(n.level);
      } catch (const Error& x) {
        n.notes.push_back(fmt::format("{}: {}", cid, x.what()));
        continue;
      }
      if (lvl->motions.empty()) {
        n.notes.push_back(fmt::format("{} {}: no design motions in {} (generate them with: {})", cid,
                                      n.level, gc.file.filename().string(),
                                      lvl->generated_by.empty() ? "runsafe motions generate" : lvl->generated_by));
        continue;
      }
      const std::vector<Motion> motions = lvl->load_motions();
      std::vector<std::string> labels;
      for (const auto& m : lvl->motions) labels.push_back(m.label);
      for (const auto& g : groups) {
        const MotionResponses mr = compute_motion_responses(motions, g.def, grid, o.threads);
        for (const auto& [rule, editions] : g.rules) {
          NomogramResponse R;
          R.ground_class = cid;
          {
            const auto all = ground->ids();
            R.style_rank = static_cast<std::size_t>(std::find(all.begin(), all.end(), cid) - all.begin());
          }
          R.level = n.level;
          R.combination = rule;
          R.definition = g.def.describe();
          R.editions = editions;
          R.motion_labels = labels;
          R.teq = grid;
          R.combined = combine_responses(mr.values, rule);
          R.per_motion = mr.values;
          n.responses.push_back(std::move(R));
        }
      }
    }
  }
  if (n.responses.empty() && std::all_of(n.limits.begin(), n.limits.end(),
                                         [](const NomogramLimit& l) { return l.teq.empty(); }))
    throw Error("nomogram: nothing to draw (no limit on the grid and no ground class with design "
                "motions at level " + n.level + ")");
  return n;
}

namespace {

std::string W(const std::string& lang, const char* en, const char* ja) { return lang == "ja" ? ja : en; }

}  // namespace

std::string nomogram_svg(const Nomogram& n) {
  const std::string& l = n.lang;
  figure::Figure f;
  f.lang = l == "ja" ? "ja" : "";
  f.width = std::clamp(n.figure_width, 360.0, 1600.0);
  f.panel_height = std::clamp(f.width * 0.48, 260.0, 480.0);
  figure::Panel& p = f.panels.emplace_back();
  const std::string sym = to_string(n.index);
  const bool any_site = std::any_of(n.responses.begin(), n.responses.end(),
                                    [](const NomogramResponse& r) { return r.site_records; });
  const bool any_class = std::any_of(n.responses.begin(), n.responses.end(),
                                     [](const NomogramResponse& r) { return !r.site_records; });
  const bool site_set = std::any_of(n.responses.begin(), n.responses.end(), [](const NomogramResponse& r) {
    return r.site_records && r.per_motion.size() > 1;
  });
  if (n.responses.empty()) {
    // Limit lines only (a check of a site record without its curve): no response curve is claimed.
    f.title = l == "ja" ? fmt::format("限界{0}_L と照査点（等価固有周期との関係）", sym)
                        : fmt::format("Limit {0}_L vs equivalent natural period, with the check point", sym);
    f.subtitle = W(l, "No response curve drawn; the point is the check's response at its T_eq",
                   "応答曲線は描かない；点は T_eq における照査の応答");
  } else if (!any_site) {
    f.title = l == "ja" ? fmt::format("ノモグラム：応答{0}と限界{0}_L（等価固有周期との関係，{1}）", sym, n.level)
                        : fmt::format("Nomogram: response {0} and limit {0}_L vs equivalent natural period (level {1})",
                                      sym, n.level);
    f.subtitle = W(l, "Structure crest SDOF response to the ground class's design motions; check: response ≤ limit at T_eq",
                   "構造物天端（1自由度系）の地盤種別設計地震動に対する応答；照査：T_eq で応答 ≤ 限界");
  } else {
    // A site record is not a design motion: its curve is named as what it is, and the level is
    // only shown when the user stated it.
    f.title = l == "ja" ? fmt::format("ノモグラム：観測記録の応答{0}と限界{0}_L{1}", sym,
                                      n.level.empty() ? std::string() : fmt::format("（{}）", n.level))
                        : fmt::format("Nomogram: response {0} of the site record{1} and limit {0}_L vs T_eq{2}", sym,
                                      site_set ? "s" : "",
                                      n.level.empty() ? std::string() : fmt::format(" (level {})", n.level));
    if (l == "ja")
      f.subtitle = any_class ? "観測記録と（比較のため）地盤種別設計地震動に対する天端応答；照査：応答 ≤ 限界"
                             : "与えられた観測記録に対する天端応答（地盤種別の設計地震動ではない）；照査：応答 ≤ 限界";
    else {
      const char* what = site_set ? "site records" : "site record";
      f.subtitle = any_class ? fmt::format("Crest SDOF response to the {} and, for comparison, the classes' design "
                                           "motions; check: response ≤ limit",
                                           what)
                             : fmt::format("Crest SDOF response to the {} given, not a ground class's design motions; "
                                           "check: response ≤ limit at T_eq",
                                           what);
    }
  }
  p.x.label = W(l, "Equivalent natural period T_eq [s]", "等価固有周期 T_eq [s]");
  p.y.label = n.unit == "cm/s" ? fmt::format("{} [kine = cm/s]", sym) : fmt::format("{} [{}]", sym, n.unit);
  // Limits: black; the default edition solid and heavy, the others dashed by their fixed rank.
  for (const auto& L : n.limits) {
    figure::Series s;
    s.label = fmt::format("{}_L {} (T_eq {}–{} s)", sym, L.edition, L.teq_min, L.teq_max);
    s.x = L.teq;
    s.y = L.value;
    if (L.style_rank == 0) {
      s.style = figure::Style{"#000000", 3.0, "", ""};
    } else {
      const std::size_t k = (L.style_rank - 1) % (std::size(figure::kDashes) - 1) + 1;
      const bool grey = (L.style_rank - 1) / (std::size(figure::kDashes) - 1) % 2 == 1;
      s.style = figure::Style{grey ? "#666666" : "#000000", 2.5, figure::kDashes[k], ""};
    }
    p.series.push_back(std::move(s));
  }
  const bool several_defs = [&] {
    std::vector<std::string> keys;
    for (const auto& r : n.responses) keys.push_back(r.definition + to_string(r.combination));
    std::sort(keys.begin(), keys.end());
    return std::unique(keys.begin(), keys.end()) - keys.begin() > 1;
  }();
  std::map<std::string, std::size_t> variant_of;
  std::size_t site_variant = 0;
  // The response curves are drawn over the drawn editions' validity range only (a check outside
  // it is not applicable); the CSV keeps the whole grid.
  double lo = 1e300, hi = -1e300;
  for (const auto& L : n.limits)
    if (!L.teq.empty()) lo = std::min(lo, L.teq_min), hi = std::max(hi, L.teq_max);
  const bool clip = lo <= hi;
  bool clipped = false;
  const auto add_series = [&](std::string label, const std::vector<double>& x, const std::vector<double>& y,
                              figure::Style style) {
    figure::Series s;
    s.label = std::move(label);
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
      if (clip && (x[i] < lo || x[i] > hi)) {
        clipped = true;
        continue;
      }
      s.x.push_back(x[i]);
      s.y.push_back(y[i]);
    }
    s.style = std::move(style);
    p.series.push_back(std::move(s));
  };
  const std::string motions_word = W(l, "motions", "波");
  for (const auto& r : n.responses) {
    const std::string eds = several_defs ? fmt::format(" ({})", fmt::join(r.editions, ", ")) : "";
    if (r.site_records) {
      const std::string colour = "#6A3D9A";  // not a class colour, not the mark's vermillion
      const std::size_t v = site_variant++;
      if (r.per_motion.size() > 1)
        for (std::size_t m = 0; m < r.per_motion.size(); ++m)
          add_series(fmt::format("{} {}", W(l, "site record", "観測記録"), r.motion_labels.at(m)), r.teq,
                     r.per_motion[m], figure::Style{colour, 0.9, "2 3", ""});
      add_series(r.per_motion.size() == 1
                     ? fmt::format("{} {}{}", W(l, "site record", "観測記録"), r.motion_labels.at(0), eds)
                     : fmt::format("{}: {} of {}{}", W(l, "site records", "観測記録"), to_string(r.combination),
                                   r.per_motion.size(), eds),
                 r.teq, r.combined, figure::Style{colour, 2.5, figure::kDashes[v % std::size(figure::kDashes)], ""});
      continue;
    }
    // Colour and dash fixed per class; a second definition of the same class: a thinner line.
    const std::size_t v = variant_of[r.ground_class]++;
    // Okabe–Ito without the vermillion, which is the check point's.
    static const char* kClassColours[] = {"#E69F00", "#56B4E9", "#009E73", "#0072B2", "#CC79A7", "#666666"};
    // A dash per class too, six of them: G5 must not be drawn solid like G0 (greyscale print).
    static const char* kClassDashes[] = {"", "9 4", "2 3", "10 3 2 3", "5 2 5 6", "12 3 2 3 2 3"};
    figure::Style st = figure::series_style(r.style_rank, v == 0 ? 2.0 : 1.4);
    st.colour = kClassColours[r.style_rank % std::size(kClassColours)];
    st.dash = kClassDashes[r.style_rank % std::size(kClassDashes)];
    if (n.per_motion_curves)
      for (std::size_t m = 0; m < r.per_motion.size(); ++m)
        add_series(fmt::format("{} {} {}", r.ground_class, W(l, "motion", "波形"), r.motion_labels.at(m)), r.teq,
                   r.per_motion[m], figure::Style{st.colour, 0.8, "2 3", ""});
    add_series(l == "ja" ? fmt::format("{} {}：{}{}波の{}{}", r.ground_class, r.level, any_site ? "設計" : "",
                                       r.per_motion.size(), r.combination == Combination::max ? "最大" : "平均", eds)
                         : fmt::format("{} {}: {} of {} {}{}{}", r.ground_class, r.level, to_string(r.combination),
                                       r.per_motion.size(), any_site ? "design " : "", motions_word, eds),
               r.teq, r.combined, st);
  }
  if (n.mark_teq)
    p.marks.push_back(figure::Mark{*n.mark_teq, *n.mark_value,
                                   fmt::format("{} (T_eq {} s, {} {} {})", n.mark_label, *n.mark_teq, sym,
                                               fmt::format("{:.4g}", *n.mark_value), n.unit),
                                   "#D55E00", true, false});
  std::vector<std::string> defs;
  for (const auto& r : n.responses)
    if (std::find(defs.begin(), defs.end(), r.definition) == defs.end()) defs.push_back(r.definition);
  for (const auto& d : defs)
    f.notes.push_back(W(l, "Response: ", "応答：") + response_definition_text(d, l == "ja" ? Language::ja : Language::en));
  for (const auto& L : n.limits)
    f.notes.push_back(fmt::format("{} {}: {} — {} {}; {}", W(l, "Limit", "限界"), L.edition,
                                  edition_title(L.edition, L.title, l == "ja" ? Language::ja : Language::en, n.editions_dir),
                                  W(l, "provision", "プラグイン"), L.plugin, L.clause));
  if (clipped)
    f.notes.push_back(l == "ja" ? fmt::format("応答曲線は版の適用範囲 {}–{} s に描く（CSV には全格子点）", lo, hi)
                                : fmt::format("Response curves drawn over the editions' validity range {}–{} s (the CSV "
                                              "holds the whole grid)",
                                              lo, hi));
  for (const auto& note : n.notes)
    f.notes.push_back(W(l, "Note: ", "注：") + translate_message(note, l == "ja" ? Language::ja : Language::en));
  return figure::render(f).svg;
}

std::string nomogram_csv(const Nomogram& n) {
  std::string o = "series,edition,ground_class,level,combination,T_eq_s,value,unit\n";
  auto field = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
  };
  const std::string sym = to_string(n.index);
  for (const auto& L : n.limits)
    for (std::size_t i = 0; i < L.teq.size(); ++i)
      o += fmt::format("{}_L,{},,,,{},{},{}\n", sym, field(L.edition), L.teq[i], L.value[i], L.unit);
  for (const auto& r : n.responses) {
    const std::string eds = field(fmt::format("{}", fmt::join(r.editions, " ")));
    // Site records: ground_class "site" (they are no class's design motions).
    const std::string gc = r.site_records ? std::string("site") : r.ground_class;
    for (std::size_t i = 0; i < r.teq.size(); ++i)
      o += fmt::format("{},{},{},{},{},{},{},{}\n", sym, eds, gc, r.level,
                       to_string(r.combination), r.teq[i], r.combined[i], n.unit);
    for (std::size_t m = 0; m < r.per_motion.size(); ++m)
      for (std::size_t i = 0; i < r.teq.size(); ++i)
        o += fmt::format("{},{},{},{},motion,{},{},{}\n", field(fmt::format("{}[{}]", sym, r.motion_labels.at(m))), eds,
                         gc, r.level, r.teq[i], r.per_motion[m][i], n.unit);
  }
  if (n.mark_teq)
    o += fmt::format("mark,,,{},,{},{},{}\n", n.level, *n.mark_teq, *n.mark_value, n.unit);
  return o;
}

}  // namespace runsafe

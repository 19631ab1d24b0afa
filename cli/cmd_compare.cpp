// runsafe compare: one structure through every edition, side by side.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"

namespace runsafe::cli {
namespace {

struct CompareArgs {
  EngineArgs engine;
  std::string ground, level, json, teq;
};

int run(const CompareArgs& a) {
  const double teq = parse_period_option("--teq", a.teq);
  Engine engine(a.engine.options());
  std::vector<Verdict> verdicts;
  for (const auto& id : engine.editions().ids()) {
    AssessmentRequest r;
    r.edition = id;
    r.ground_class = a.ground;
    r.level = a.level;
    r.teq_s = teq;
    verdicts.push_back(engine.assess(r));
  }
  if (!a.json.empty()) {
    std::string out = "[\n";
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      std::string t = to_json(verdicts[i].trace);
      while (!t.empty() && t.back() == '\n') t.pop_back();
      out += t + (i + 1 < verdicts.size() ? ",\n" : "\n");
    }
    out += "]\n";
    write_text_file(a.json, out);
  }
  if (a.json != "-") {
    fmt::print("T_eq = {} s, ground class {}, level {}\n", teq, a.ground,
               a.level.empty() ? engine.editions().default_level() : a.level);
    fmt::print("{:<28} {:>5} {:>4} {:>12} {:>12} {:>6} {:>8}  {}\n", "edition", "year", "idx",
               "response", "limit", "unit", "util.", "verdict");
    for (const auto& v : verdicts) {
      const auto& t = v.trace;
      const bool valued = v.status == VerdictStatus::pass || v.status == VerdictStatus::fail;
      const std::string year = t.edition_title.empty() ? "" :
          std::to_string(engine.editions().at(t.request.edition).year);
      fmt::print("{:<28} {:>5} {:>4} {:>12} {:>12} {:>6} {:>8}  {}{}\n", t.request.edition, year,
                 t.index, valued ? fmt::format("{:.4g}", v.response) : "-",
                 valued ? fmt::format("{:.4g}", v.limit) : "-", v.unit,
                 valued ? fmt::format("{:.3f}", v.utilisation) : "-", to_string(v.status),
                 valued ? "" : ": " + v.message);
    }
  }
  for (const auto& v : verdicts)
    if (v.status == VerdictStatus::error) return 3;
  return 0;
}

const Registrar reg("compare", 21, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  auto* c = app.add_subcommand("compare", "Run one structure through every edition side by side "
                                          "(exit 0, or 3 if any edition errs)");
  c->add_option("--ground", args->ground, "Ground class (G0 ... G5)")->required();
  c->add_option("--level", args->level, "Seismic level: L1 (default), L2-II");
  c->add_option("--teq", args->teq, "Equivalent natural period T_eq [s]")->required();
  c->add_option("--json", args->json, "Write a JSON list of the traces to FILE ('-' = stdout)");
  args->engine.add(c);
  c->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace runsafe::cli

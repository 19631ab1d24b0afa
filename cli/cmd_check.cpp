// runsafe check: one structure (T_eq, ground class, level) against one edition; traced verdict.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "command_core.hpp"
#include "commands.hpp"
#include "engine_options.hpp"
#include "motion_args.hpp"
#include "runsafe/records.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/units.hpp"

namespace runsafe::cli {
namespace {

struct CheckArgs {
  EngineArgs engine;
  MotionArgs motions;
  std::string edition, ground, level, json, teq, lang = "en";
  int precision = 4;
  bool quiet = false, strict = false;
};

int run(const CheckArgs& a) {
  set_message_language(parse_language(a.lang));  // its errors (and the plugin guards') in its language
  const double teq = parse_period_option("--teq", a.teq);
  Engine engine(a.engine.options());
  AssessmentRequest r;
  r.edition = a.edition;
  r.ground_class = a.ground;
  r.level = a.level;
  r.teq_s = teq;
  r.strict = a.strict;
  const auto rule = a.motions.combination();
  if (a.motions.given()) {
    MotionArgs::apply(r, a.motions.read(), rule);
  } else if (a.ground.empty()) {
    throw Error("check: give --ground CLASS (e.g. G3) or --motion FILE");
  }
  const Verdict v = engine.assess(r);
  if (!a.json.empty()) write_text_file(a.json, to_json(v.trace));
  const DisplayOptions d{a.precision, parse_language(a.lang), engine.editions().directory()};
  if (!a.quiet && a.json != "-") {
    fmt::print("{}", shown(verdict_summary(v, d)));
  }
  if (v.status == VerdictStatus::error && a.json != "-")
    std::cerr << error_line(v.message);
  else
    for (const auto& w : v.warnings)
      std::cerr << message_text("check.warning",
                                {{"warning", d.lang == Language::ja ? translate_message(shown(w), Language::ja) : shown(w)}},
                                d.lang)
                << "\n";
  // A user record without its level: the warning says the level is unknown; the CLI says how to
  // give it (kernel messages name no option).
  if (!a.quiet && a.level.empty())
    for (const auto& s : v.trace.steps)
      for (const auto& w : s.warnings)
        if (const auto m = recognise_message(w); m && m->id == "warning.level_unknown") {
          std::string levels;
          for (const auto& [k, x] : m->args)
            if (k == "levels") levels = x;
          const std::string first = levels.substr(0, levels.find_first_of(", "));
          std::cerr << message_text("check.hint_level", {{"level", first}}, d.lang) << "\n";
        }
  return exit_code(v.status);
}

const Registrar reg_check("check", 20, [](CLI::App& app, int&) {
  auto args = std::make_shared<CheckArgs>();
  auto* c = app.add_subcommand(
      "check", "Assess one structure against an edition: verdict and trace (exit 0 pass, 1 fail, "
               "2 not applicable, 3 error)");
  c->add_option("--edition", args->edition, "Edition id (default: provisions/defaults.yaml)");
  c->add_option("--ground", args->ground, "Ground class (G0 ... G5)");
  c->add_option("--level", args->level, "Seismic level: L1 (default), L2-II");
  c->add_option("--teq", args->teq, "Equivalent natural period T_eq [s]")->required();
  c->add_option("--json", args->json, "Write the trace JSON to FILE ('-' = stdout)");
  args->motions.add(c, true);
  c->add_option("--precision", args->precision, "Significant digits of displayed numbers (default 4; the "
                                               "JSON trace keeps full precision)")
      ->check(CLI::Range(1, 17));
  c->add_option("--lang", args->lang, "Language of the verdict summary: en (default) or ja")
      ->check(CLI::IsMember({"en", "ja"}));
  c->add_flag("-q,--quiet", args->quiet, "No summary on stdout");
  c->add_flag("--strict", args->strict,
              "A verdict that rests on a plausibility warning (unit, time step, duration of the record) "
              "is an error (exit 3), not a pass or fail");
  args->engine.add(c);
  // Run after the option tree is freed (commands.hpp, deferred_command): the check uses only args.
  c->callback([args] { deferred_command() = [args] { return run(*args); }; });
});

}  // namespace
}  // namespace runsafe::cli

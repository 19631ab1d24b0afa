// runsafe check: one structure (T_eq, ground class, level) against one edition; traced verdict.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/records.hpp"
#include "runsafe/units.hpp"

namespace runsafe::cli {
namespace {

struct CheckArgs {
  EngineArgs engine;
  std::string edition, ground, level, json, motion, motion_units, motion_format = "auto", teq;
  double motion_dt = 0.0;
  bool quiet = false;
};

void print_verdict(const Verdict& v) {
  const Trace& t = v.trace;
  fmt::print("edition   {} — {}\n", t.request.edition, t.edition_title);
  if (t.request.user_motion)
    fmt::print("structure T_eq = {} s, user motion {}\n", t.request.teq_s, t.request.motion_source);
  else
    fmt::print("structure T_eq = {} s, ground class {}, level {}\n", t.request.teq_s,
               t.request.ground_class, t.request.level);
  if (!t.plugin.name.empty())
    fmt::print("plugin    {} {} ({}, ABI {})\n", t.plugin.name, t.plugin.version,
               t.plugin.builtin ? "built-in" : t.plugin.file, t.plugin.abi_version);
  for (const auto& s : t.steps) {
    fmt::print("  [{}] {}\n", s.id, s.clause);
    for (const auto& q : s.outputs) fmt::print("      {:<28} {:>12.6g} {}\n", q.name, q.value, q.unit);
    for (const auto& w : s.warnings) fmt::print("      warning: {}\n", w);
  }
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    const char* sym = t.index.c_str();
    fmt::print("response  {} = {:.4g} {} ({} of {} motions)\n", sym, v.response, v.unit, t.combination,
               t.motions.size());
    fmt::print("limit     {}_L = {:.4g} {}\n", sym, v.limit, v.unit);
    fmt::print("utilisation {:.3f}, margin {:.4g} {}\n", v.utilisation, v.margin, v.unit);
  }
  std::string verdict = to_string(v.status);
  for (auto& c : verdict) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  fmt::print("verdict   {}{}{}\n", verdict, v.message.empty() ? "" : ": ", v.message);
  fmt::print("trace     {} steps, {} data files, request sha256 {}\n", t.steps.size(),
             t.data_files.size(), t.request_sha256.substr(0, 16));
}

int run(const CheckArgs& a) {
  const double teq = parse_period_option("--teq", a.teq);
  Engine engine(a.engine.options());
  AssessmentRequest r;
  r.edition = a.edition;
  r.ground_class = a.ground;
  r.level = a.level;
  r.teq_s = teq;
  if (!a.motion.empty()) {
    RecordOptions o;
    o.format = a.motion_format;
    if (!a.motion_units.empty()) o.unit = parse_accel_unit(a.motion_units);
    if (a.motion_dt > 0.0) o.dt = a.motion_dt;
    r.motion = read_record(a.motion, o);
  } else if (a.ground.empty()) {
    throw Error("check: give --ground CLASS (e.g. G3) or --motion FILE");
  }
  const Verdict v = engine.assess(r);
  if (!a.json.empty()) write_text_file(a.json, to_json(v.trace));
  if (!a.quiet && a.json != "-") print_verdict(v);
  if (v.status == VerdictStatus::error && a.json != "-")
    std::cerr << "runsafe: error: " << v.message << "\n";
  return exit_code(v.status);
}

const Registrar reg("check", 20, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CheckArgs>();
  auto* c = app.add_subcommand(
      "check", "Assess one structure against an edition: verdict and trace (exit 0 pass, 1 fail, "
               "2 not applicable, 3 error)");
  c->add_option("--edition", args->edition, "Edition id (default: provisions/defaults.yaml)");
  c->add_option("--ground", args->ground, "Ground class (G0 ... G5)");
  c->add_option("--level", args->level, "Seismic level: L1 (default), L2-II");
  c->add_option("--teq", args->teq, "Equivalent natural period T_eq [s]")->required();
  c->add_option("--json", args->json, "Write the trace JSON to FILE ('-' = stdout)");
  c->add_option("--motion", args->motion, "A ground-motion record instead of the class's design motions");
  c->add_option("--motion-format", args->motion_format, "Record format of --motion (default auto)");
  c->add_option("--motion-units", args->motion_units, "Units of a plain-text --motion (gal, g, m/s2)");
  c->add_option("--motion-dt", args->motion_dt, "Time step of a one-column plain-text --motion [s]");
  c->add_flag("-q,--quiet", args->quiet, "No summary on stdout");
  args->engine.add(c);
  c->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace runsafe::cli

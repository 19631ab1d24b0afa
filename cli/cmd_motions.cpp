// runsafe motions generate | check: spectrum-compatible design motions and their re-verification.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/error.hpp"
#include "runsafe/generator.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"

namespace runsafe::cli {
namespace {

struct MotionsArgs {
  std::string lang = "en";  // --lang: the language of its messages
  std::string dir;
  // generate
  std::string ground, level;
  int count = 3;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out = ".";
  double dt = 0.01;
  double rise = 0.0, strong = 0.0, decay = 0.0;
  bool force = false;
  // check
  bool json = false;
};

std::filesystem::path directory(const MotionsArgs& a) {
  return a.dir.empty() ? GroundCatalog::default_directory() : std::filesystem::path(a.dir);
}

std::string acceptance_text(const Acceptance& a) {
  return fmt::format(
      "SA/target min {:.3f} at {:.2f} s, max {:.3f} at {:.2f} s, worst {:.3f} at {:.2f} s",
      a.min_ratio, a.min_period, a.max_ratio, a.max_period, a.worst_ratio, a.worst_period);
}

std::string file_stem(const std::string& g, const std::string& l, std::size_t i) {
  return fmt::format("{}_{}_{}", g, l, i);
}

int generate(const MotionsArgs& a) {
  if (a.count < 1) throw Error(fmt::format("--count must be >= 1, got {}", a.count));
  const auto cat = GroundCatalog::load(directory(a));
  const GroundClass& g = cat.at(a.ground);
  const GroundLevel& lvl = g.level(a.level);
  GeneratorSettings s;
  s.dt = a.dt;
  const bool env_given = a.rise > 0.0 || a.strong > 0.0 || a.decay > 0.0;
  if (env_given) {
    if (!(a.rise > 0.0 && a.strong > 0.0 && a.decay > 0.0))
      throw Error("give all three of --rise, --strong and --decay (seconds, > 0), or none");
    s.envelope = {a.rise, a.strong, a.decay};
  } else {
    s.envelope = default_envelope(lvl.id);
  }
  // The command as recorded in the files: everything that determines their content, no --out.
  std::string cmd =
      fmt::format("runsafe motions generate --ground {} --level {} --count {} --seed {}", g.id,
                  lvl.id, a.count, a.seed);
  if (a.dt != 0.01) cmd += fmt::format(" --dt {}", a.dt);
  if (env_given) cmd += fmt::format(" --rise {} --strong {} --decay {}", a.rise, a.strong, a.decay);

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<GeneratedMotion> gen;
  std::vector<Motion> ms;
  for (int i = 0; i < a.count; ++i) {
    gen.push_back(generate_motion(lvl.target, s, a.seed, static_cast<std::size_t>(i)));
    ms.push_back(gen.back().motion);
  }
  const SetAcceptance set = check_set(ms, lvl.target, s.criteria);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::cout << fmt::format(
      "{} {}: {} motion(s), seed {}, {} s at dt = {} s, envelope rise {} / strong {} "
      "/ decay {} s\n",
      g.id, lvl.id, a.count, a.seed, s.envelope.total(), s.dt, s.envelope.rise, s.envelope.strong,
      s.envelope.decay);
  for (const auto& m : gen)
    std::cout << fmt::format("  motion {}: {} iterations, PGA {:.1f} gal, {}; {}\n", m.index + 1,
                             m.iterations, m.motion.pga() * 100.0, acceptance_text(m.acceptance),
                             m.acceptance.pass ? "pass" : "FAIL");
  std::cout << fmt::format("  set mean SA/target: {:.3f} … {:.3f}, worst {:.3f} at {:.2f} s; {}\n",
                           set.mean_min, set.mean_max, set.worst_mean, set.worst_period,
                           set.pass ? "pass" : "FAIL");
  std::cout << fmt::format("  generated in {:.2f} s\n", secs);
  if (!set.pass && !a.force) {
    std::cout << "acceptance failed: no files written (use --force to write them anyway)\n";
    return 1;
  }

  std::filesystem::create_directories(a.out);
  std::cout << "motions:   # paste into the level's YAML (paths relative to the class file)\n";
  for (const auto& m : gen) {
    const std::string label = fmt::format("{}-{}-{}", g.id, lvl.id, m.index + 1);
    const auto file =
        std::filesystem::path(a.out) / (file_stem(g.id, lvl.id, m.index + 1) + ".csv");
    const Acceptance& ac = m.acceptance;
    write_motion_csv(
        file, m.motion,
        {{"label", label},
         {"generator", fmt::format("{} (docs/ground-classes.md)", kGeneratorVersion)},
         {"seed", fmt::format("{}", a.seed)},
         {"motion",
          fmt::format("{} of the set (xoshiro256** state = SplitMix64(seed) outputs {}..{})",
                      m.index + 1, 4 * m.index, 4 * m.index + 3)},
         {"target", fmt::format("{} {} Sa = {}", g.id, lvl.id, lvl.target.formula())},
         {"envelope", fmt::format("rise {} s, strong {} s, decay {} s", s.envelope.rise,
                                  s.envelope.strong, s.envelope.decay)},
         {"baseline", "(c0 + c1*t/T)*envelope subtracted so final velocity and displacement are 0"},
         {"iterations", fmt::format("{}", m.iterations)},
         {"acceptance",
          fmt::format("{} (criterion -10 %/+30 % over 0.1-3.0 s)", acceptance_text(ac))},
         {"command", cmd}});
    std::cout << fmt::format("  - {{label: {}, file: motions/{}, sha256: {}}}\n", label,
                             file.filename().string(), sha256_file(file));
  }
  return set.pass ? 0 : 1;
}

int check(const MotionsArgs& a) {
  const auto cat = GroundCatalog::load(directory(a));
  std::vector<const GroundClass*> classes;
  if (a.ground.empty())
    for (const auto& g : cat.classes()) classes.push_back(&g);
  else
    classes.push_back(&cat.at(a.ground));
  bool ok = true;
  int checked = 0, failed = 0;
  nlohmann::json j = nlohmann::json::array();
  for (const auto* g : classes) {
    std::vector<const GroundLevel*> lv;
    if (a.level.empty())
      for (const auto& l : g->levels) lv.push_back(&l);
    else
      lv.push_back(&g->level(a.level));
    for (const auto* l : lv) {
      nlohmann::json e = {{"ground", g->id}, {"level", l->id}};
      if (l->motions.empty()) {
        if (!a.json)
          std::cout << fmt::format("{} {}: no design motions listed (skipped)\n", g->id, l->id);
        e["status"] = "no motions";
        j.push_back(e);
        continue;
      }
      std::vector<Motion> ms;
      try {
        ms = l->load_motions();
      } catch (const Error& err) {
        ok = false;
        if (!a.json) std::cout << fmt::format("{} {}: FAIL {}\n", g->id, l->id, err.what());
        e["status"] = "error";
        e["error"] = err.what();
        j.push_back(e);
        ++checked;  // checked, and failed: the summary counts it ("FAILURES: 0 level(s)" misled)
        ++failed;
        continue;
      }
      const SetAcceptance set = check_set(ms, l->target);
      ok = ok && set.pass;
      ++checked;
      if (!set.pass) ++failed;
      e["status"] = set.pass ? "pass" : "fail";
      e["set"] = {{"mean_min", set.mean_min},
                  {"mean_max", set.mean_max},
                  {"worst_period_s", set.worst_period},
                  {"worst_mean", set.worst_mean}};
      e["motions"] = nlohmann::json::array();
      if (!a.json)
        std::cout << fmt::format(
            "{} {}: {} motions, hashes ok; set mean {:.3f} … {:.3f} (worst {:.3f} at "
            "{:.2f} s); {}\n",
            g->id, l->id, ms.size(), set.mean_min, set.mean_max, set.worst_mean, set.worst_period,
            set.pass ? "pass" : "FAIL");
      for (std::size_t i = 0; i < ms.size(); ++i) {
        const Acceptance& ac = set.motions[i];
        e["motions"].push_back({{"label", l->motions[i].label},
                                {"pass", ac.pass},
                                {"min_ratio", ac.min_ratio},
                                {"min_period_s", ac.min_period},
                                {"max_ratio", ac.max_ratio},
                                {"max_period_s", ac.max_period},
                                {"worst_period_s", ac.worst_period},
                                {"worst_ratio", ac.worst_ratio},
                                {"final_velocity_mps", ac.final_velocity},
                                {"final_displacement_m", ac.final_displacement},
                                {"pga_gal", ac.pga * 100.0}});
        if (!a.json)
          std::cout << fmt::format("  {:<12} {}; end v {:.1e} m/s, d {:.1e} m; {}\n",
                                   l->motions[i].label, acceptance_text(ac), ac.final_velocity,
                                   ac.final_displacement, ac.pass ? "pass" : "FAIL");
      }
      j.push_back(e);
    }
  }
  if (a.json)
    std::cout << j.dump(2) << "\n";
  else
    std::cout << shown(fmt::format("{}: {} level(s) checked, {} failed, in {}\n", ok ? "all pass" : "FAILURES",
                                   checked, failed, cat.directory().string()));
  return ok ? 0 : 1;
}

const Registrar reg_motions("motions", 41, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<MotionsArgs>();
  auto* c = app.add_subcommand("motions", "Generate and check spectrum-compatible design motions");
  c->require_subcommand(1);
  // One spelling across commands: --ground-dir, as in check, compare, nomogram, report, batch.
  // It may stand before or after the subcommand (fallthrough).
  c->add_option(
      "--ground-dir", args->dir,
      "directory of ground-class YAML files (default: $RUNSAFE_GROUND_DIR, else the shipped set)");
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  c->fallthrough();
  auto* g =
      c->add_subcommand("generate", "generate motions compatible with a class's target spectrum");
  g->add_option("--ground", args->ground, "ground class id")->required();
  g->add_option("--level", args->level, "level id (L1, L2-II; L2 = L2-II)")->required();
  g->add_option("--count", args->count, "number of motions")->capture_default_str();
  g->add_option("--seed", args->seed, "seed of the generator (unsigned 64-bit)")->required();
  g->add_option("--out", args->out, "output directory")->capture_default_str();
  g->add_option("--dt", args->dt, "time step [s]")->capture_default_str();
  g->add_option("--rise", args->rise, "envelope rise [s] (default: per level, see docs)");
  g->add_option("--strong", args->strong, "envelope strong part [s]");
  g->add_option("--decay", args->decay, "envelope decay [s]");
  g->add_flag("--force", args->force, "write the files even if the acceptance check fails");
  g->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = generate(*args);
  });
  auto* k = c->add_subcommand("check", "re-verify every design motion's hash and spectrum");
  k->add_option("--ground", args->ground, "only this class");
  k->add_option("--level", args->level, "only this level");
  k->add_flag("--json", args->json, "print JSON");
  k->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = check(*args);
  });
  c->footer(
      "Examples:\n  runsafe motions generate --ground G3 --level L1 --count 3 --seed 301 "
      "--out ground_classes/motions\n  runsafe motions check");
});

}  // namespace
}  // namespace runsafe::cli

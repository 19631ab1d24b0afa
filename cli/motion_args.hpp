#pragma once
// The user-motion options of check, compare, nomogram, report and verify: `--motion` (repeatable:
// a set of site records), their format, units and time step (once for every motion, or once per
// motion in the order of the `--motion`s), and `--combine max|mean` for a set.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <optional>
#include <string>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/records.hpp"
#include "runsafe/units.hpp"

namespace runsafe::cli {

struct MotionArgs {
  std::vector<std::string> files, formats, units;
  std::vector<double> dts;
  std::string combine;

  /// Adds the options; `combine` also adds `--combine` (not for replays: the trace records it).
  void add(CLI::App* c, bool with_combine, const std::string& what = "instead of the class's design motions") {
    c->add_option("--motion", files,
                  "A ground-motion record " + what +
                      (with_combine ? " (repeatable: a set of site records, combined by --combine or the edition's rule)"
                                    : " (repeatable: every record of the trace's set, in any order)"));
    c->add_option("--motion-format", formats, "Record format of --motion (default auto; once, or once per --motion)");
    c->add_option("--motion-units", units,
                  "Units of a plain-text --motion: gal, g or m/s2 (once, or once per --motion)");
    c->add_option("--motion-dt", dts, "Time step of a one-column plain-text --motion [s] (once, or once per --motion)");
    if (with_combine)
      c->add_option("--combine", combine,
                    "How several --motion records are combined: max or mean (default: the edition's rule, "
                    "max for the shipped editions)")
          ->check(CLI::IsMember({"max", "mean"}));
  }

  bool given() const { return !files.empty(); }

  /// The combination rule asked for (only with --motion; the design motions of a ground class are
  /// always combined by the edition's rule).
  std::optional<Combination> combination() const {
    if (combine.empty()) return std::nullopt;
    if (files.empty())
      throw Error("--combine " + combine +
                  ": only a set of --motion records is combined by a chosen rule; the design motions of a "
                  "ground class are combined by the edition's rule");
    return combine == "mean" ? Combination::mean : Combination::max;
  }

  /// Reads every --motion record (errors name the file).
  std::vector<Motion> read() const {
    const std::size_t n = files.size();
    auto per = [&](const char* option, std::size_t count) {
      if (count > 1 && count != n)
        throw Error(fmt::format("{} is given {} times for {}: give it once (for every motion) or once per "
                                "--motion, in the same order",
                                option, count, n == 1 ? std::string("1 --motion") : fmt::format("{} --motion records", n)));
      if (count && !n) throw Error(fmt::format("{} is only given with --motion FILE", option));
    };
    per("--motion-format", formats.size());
    per("--motion-units", units.size());
    per("--motion-dt", dts.size());
    std::vector<Motion> out;
    for (std::size_t i = 0; i < n; ++i) {
      auto pick = [&](const auto& v) { return v.size() == 1 ? v.front() : v.at(i); };
      RecordOptions o;
      o.format = formats.empty() ? std::string("auto") : pick(formats);
      if (!units.empty()) o.unit = parse_accel_unit(pick(units));
      if (!dts.empty() && pick(dts) > 0.0) o.dt = pick(dts);
      out.push_back(read_record(files[i], o));
    }
    return out;
  }

  /// Puts the motions into a request: the first as `motion`, the others as `more_motions`.
  static void apply(AssessmentRequest& r, std::vector<Motion> motions, std::optional<Combination> rule) {
    if (!motions.empty()) {
      r.motion = std::move(motions.front());
      for (std::size_t i = 1; i < motions.size(); ++i) r.more_motions.push_back(std::move(motions[i]));
    }
    r.combination = rule;
  }
};

}  // namespace runsafe::cli

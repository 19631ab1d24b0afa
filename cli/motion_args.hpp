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

/// The plain-text options of one record: column, time column (a header-row name or a number
/// from 1), decimal mark (comma or point).
inline void apply_plain_options(RecordOptions& o, const std::string& column, const std::string& time_column,
                                const std::string& decimal) {
  if (!column.empty()) choose_record_column(o, column, false, "--column");
  if (!time_column.empty()) choose_record_column(o, time_column, true, "--time-column");
  if (!decimal.empty()) o.decimal = parse_decimal_mark(decimal, "--decimal");
}

/// Adds --column, --time-column and --decimal (one value each) to a command that reads one record.
inline void add_plain_options(CLI::App* c, std::string& column, std::string& time_column, std::string& decimal) {
  c->add_option("--column,--motion-column", column,
                "Acceleration column of a plain-text/CSV record: its header-row name or its number (from 1)");
  c->add_option("--time-column,--motion-time-column", time_column,
                "Time column of a plain-text/CSV record: name or number (default: the first of two or more)");
  c->add_option("--decimal,--motion-decimal", decimal,
                "Decimal mark of a plain-text/CSV record: point (default) or comma (fields then separated by "
                "';', tabs or blanks)");
}

struct MotionArgs {
  std::vector<std::string> files, formats, units, columns, time_columns, decimals;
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
    c->add_option("--column,--motion-column", columns,
                  "Acceleration column of a plain-text/CSV --motion: its header-row name or its number, from 1 "
                  "(once, or once per --motion)");
    c->add_option("--time-column,--motion-time-column", time_columns,
                  "Time column of a plain-text/CSV --motion: name or number (default: the first of two or more)");
    c->add_option("--decimal,--motion-decimal", decimals,
                  "Decimal mark of a plain-text/CSV --motion: point (default) or comma (fields then separated by "
                  "';', tabs or blanks)");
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
    per("--column", columns.size());
    per("--time-column", time_columns.size());
    per("--decimal", decimals.size());
    std::vector<Motion> out;
    for (std::size_t i = 0; i < n; ++i) {
      auto pick = [&](const auto& v) { return v.size() == 1 ? v.front() : v.at(i); };
      RecordOptions o;
      o.format = formats.empty() ? std::string("auto") : pick(formats);
      if (!units.empty()) o.unit = parse_accel_unit(pick(units));
      if (!dts.empty()) o.dt = pick(dts);  // 0 or -1 reach the reader's range check (named), not "not given"
      apply_plain_options(o, columns.empty() ? std::string() : pick(columns),
                          time_columns.empty() ? std::string() : pick(time_columns),
                          decimals.empty() ? std::string() : pick(decimals));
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

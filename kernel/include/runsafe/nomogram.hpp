#pragma once
/// \file nomogram.hpp  The nomogram of Luo 2008's Fig. 9: the limit line SI_L(T_eq) of each
/// edition and the response-SI curve of each ground class over T_eq, plus its SVG and CSV forms.
///
///   Engine engine;
///   Nomogram n = build_nomogram(engine, {.editions = {}, .level = "L1"});
///   write(nomogram_svg(n)); write(nomogram_csv(n));
///
/// Every value comes from the same code as Engine::assess: the limit from the edition's bound
/// provision (only inside the edition's validity range, never extrapolated), the response from
/// ResponseEvaluator under the edition's response definition, combined by runsafe::combine().
/// A curve point therefore equals, bit for bit, the response `runsafe check` reports at that T_eq.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "runsafe/edition.hpp"
#include "runsafe/motion.hpp"
#include "runsafe/response.hpp"

namespace runsafe {

class Engine;

/// A T_eq grid first, first+step, ..., last [s]. Points are k/n with n = 1/step when 1/step is a
/// whole number (so 0.8 on the grid equals the parsed literal 0.8), else first + i·step. Throws
/// Error unless 0 < first ≤ last and step > 0.
std::vector<double> teq_grid(double first, double last, double step);

/// Responses of several motions over a T_eq grid: values[m][i] for motion m at teq[i], in unit.
struct MotionResponses {
  std::vector<double> teq;
  std::vector<std::vector<double>> values;
  std::string unit;
};

/// Computes the response of each motion at each T_eq under `def` (ResponseEvaluator, the
/// engine's computation). One evaluator per distinct dt is shared by all threads; `threads` = 0 uses std::thread::hardware_concurrency(). The
/// result does not depend on the thread count (each value is computed by the same code alone).
MotionResponses compute_motion_responses(std::span<const Motion> motions,
                                         const ResponseDefinition& def,
                                         std::span<const double> teq, unsigned threads = 0);

/// Combines per-motion values (values[m][i]) by `rule` into one value per T_eq through
/// runsafe::combine(), the engine's rule.
std::vector<double> combine_responses(const std::vector<std::vector<double>>& values,
                                      Combination rule);

/// The limit line of one edition.
struct NomogramLimit {
  std::string edition, title;
  std::string unit;
  std::string clause;                  ///< the edition's limit clause
  std::string plugin;                  ///< "name version"
  double teq_min = 0.0, teq_max = 0.0;  ///< the edition's validity range [s]
  std::vector<double> teq, value;      ///< applicable grid points only
  /// Its line style, fixed per edition whatever else is drawn: 0 = the catalog's default edition
  /// (solid, heavy); k > 0 = the k-th of the other editions in id order.
  std::size_t style_rank = 0;
};

/// The response curve of one ground class under one response definition.
struct NomogramResponse {
  std::string ground_class, level;
  Combination combination = Combination::max;
  std::string definition;                ///< ResponseDefinition::describe()
  std::vector<std::string> editions;     ///< editions whose definition and rule this curve is
  std::vector<std::string> motion_labels;
  std::vector<double> teq;
  std::vector<double> combined;          ///< combined[i] at teq[i]
  std::vector<std::vector<double>> per_motion;
  /// True for the curve of site records (user motions, add_site_curves()): drawn and named as
  /// "site record", never as a ground class's design motions; ground_class is then empty.
  bool site_records = false;
  /// Its colour and dash, fixed per ground class: the class's position in the catalog.
  std::size_t style_rank = 0;
};

/// Options of build_nomogram().
struct NomogramOptions {
  /// Empty: the catalog's default edition (the paper's Fig. 9: one limit line and the classes'
  /// curves); every edition of the index when the default edition has another index.
  std::vector<std::string> editions;
  IndexKind index = IndexKind::SI;    ///< which index the nomogram shows
  std::string level;                  ///< empty: the catalog's default level
  std::vector<std::string> ground_classes;  ///< empty: every shipped class
  double teq_first = 0.05, teq_last = 3.0, teq_step = 0.01;
  unsigned threads = 0;               ///< 0: hardware concurrency
  std::optional<double> mark_teq, mark_value;  ///< a marked check point (both or none)
  std::string mark_label;             ///< legend text of the mark (default "check point")
  bool per_motion_curves = false;     ///< also draw each design motion's curve (thin)
  /// False: no ground class's curve at all (a nomogram of site records only, add_site_curves()).
  bool class_curves = true;
  std::string lang;  ///< "ja": the figure's words in Japanese; otherwise English
  double figure_width = 1000.0;  ///< width of the SVG in user units (360 … 1600)
};

/// A complete nomogram.
struct Nomogram {
  IndexKind index = IndexKind::SI;
  std::string level;
  std::string unit;  ///< of the y axis
  std::vector<NomogramLimit> limits;
  std::vector<NomogramResponse> responses;
  std::optional<double> mark_teq, mark_value;
  std::string mark_label;
  bool per_motion_curves = false;
  std::vector<std::string> notes;  ///< what was left out and why (shown under the figure)
  std::string lang;                ///< as NomogramOptions::lang
  double figure_width = 1000.0;    ///< as NomogramOptions::figure_width
  /// The engine's edition directory: the Japanese titles are those of its translations/ja.yaml.
  std::filesystem::path editions_dir;
};

/// Builds the nomogram. Editions of another index or another unit than the first chosen one are
/// left out with a note; a ground class without design motions at `level` is left out with a
/// note. Throws Error if an explicitly named edition is unknown, if no edition of the index
/// remains, or if no ground class has motions and no limit line exists.
Nomogram build_nomogram(Engine& engine, const NomogramOptions& options);

/// Adds the response curve of a set of site records (user motions) over the nomogram's T_eq grid:
/// for each drawn edition's response definition, every motion's response (compute_motion_responses,
/// the engine's computation) combined by `rule` (empty: the edition's rule) through
/// combine_responses(). A point at T_eq therefore equals the response `runsafe check --motion ...`
/// reports there. `labels` name the motions (file names). Throws Error on an empty set.
void add_site_curves(Nomogram& n, Engine& engine, const NomogramOptions& options, std::span<const Motion> motions,
                     const std::vector<std::string>& labels, std::optional<Combination> rule = {});

/// The nomogram as a self-contained SVG document (no scripts, no external references), sized
/// for A4 (width figure_width, 1000 user units by default; fonts ≥ 12 px) through the figure
/// layer (runsafe/figure.hpp).
std::string nomogram_svg(const Nomogram& n);
/// The same data in long CSV form: series,edition,ground_class,level,combination,T_eq_s,value,
/// unit (round-trip precision, one row per point; the mark as series "mark").
std::string nomogram_csv(const Nomogram& n);

}  // namespace runsafe

#pragma once
/// \file edition.hpp  Edition files (provisions/*.yaml, schema "runsafe-edition/1"): what a
/// provision is checked against, as data. Parsed strictly: unknown keys, wrong types and missing
/// fields are InputErrors naming file, line and field. Schema: docs/authoring-editions.md.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/data_status.hpp"
#include "runsafe/response.hpp"

namespace runsafe {

/// One recorded assumption and its alternatives.
struct EditionAssumption {
  std::string id;
  std::string text;
  std::vector<std::string> alternatives;
};

/// One edition, as read from its file.
struct Edition {
  std::string id;         ///< unique id, [a-z0-9.-]+
  std::string title;
  std::string document;
  std::string publisher;
  int year = 0;
  DataStatus status = DataStatus::derived;  ///< how far the limit data can be trusted (`status:`)
  std::vector<std::string> levels;  ///< seismic levels the edition applies to (`scope.levels`)
  std::string levels_source;        ///< why those levels (`scope.source`)
  /// What the limit stands on (`basis:`, optional): "standard" or "index-study" (a study of an
  /// alternative index, not part of any standard), the vehicle model and the vehicle criterion.
  std::string basis_kind = "standard";
  std::string basis_vehicle, basis_criterion;  ///< empty: not stated
  /// `basis.vehicle_file` (optional, written by `runsafe derive` and `vehicle-curve`): the vehicle
  /// file the limit was derived from, its path relative to the edition's data root (the folder
  /// that holds the edition's folder, e.g. "vehicles/shinkansen-200-type.yaml") and its SHA-256
  /// (64 lower-case hex digits). A check never reads it; `runsafe bundle` carries it. Empty: none.
  std::string basis_vehicle_file, basis_vehicle_file_sha256;
  std::string plugin_name;         ///< provision plugin that evaluates it
  std::string plugin_min_version;  ///< minimum plugin version "MAJOR.MINOR.PATCH"
  /// How the response index is computed: `index`, `si_definition`, `structure.damping` and the
  /// `response:` block (input filter, PV baseline) of the file. Its `si.name` is the edition id.
  ResponseDefinition response;
  Combination combination = Combination::max;
  double teq_min = 0.0, teq_max = 0.0;  ///< validity range [s]; outside → not applicable
  std::size_t teq_range_line = 0;       ///< line of `teq_range_s` (for messages)
  /// Clause reference per trace step (request, validity, limit, response, combination, verdict).
  /// The file gives `clauses: {response, limit, verdict}` and may give the other steps too; a step
  /// it leaves out takes the clause it has always shown: request → verdict, validity → limit,
  /// combination → response.
  std::map<std::string, std::string> clauses;
  std::string limit_json;          ///< the plugin-specific `limit:` block as JSON text
  std::size_t limit_line = 0;      ///< line of the `limit:` block (for plugin messages)
  std::vector<EditionAssumption> assumptions;
  std::vector<std::pair<std::string, std::string>> provenance;  ///< key → value (non-scalars as JSON)
  std::filesystem::path file;      ///< the file it was read from
  std::string file_sha256;         ///< SHA-256 of that file

  /// The clause of trace step `step` (one of kClauseSteps); throws Error for another step.
  const std::string& clause(const std::string& step) const;
};

/// The trace steps that carry a clause, in trace order.
inline constexpr const char* kClauseSteps[] = {"request", "validity", "limit", "response", "combination", "verdict"};

/// Reads and validates one edition file. Throws InputError(file, line, "field: what").
Edition load_edition(const std::filesystem::path& file);

/// The SI definition the check applies under `edition` (its `si_definition:`), named "edition":
/// what `runsafe spectrum` and Python `si()` report first. The check applies it to the crest's
/// absolute acceleration, not to the ground record. Throws Error when the edition's index is not SI.
SiDefinition check_si_definition(const Edition& edition);

/// Parses a YAML node of a `limit:`-like block into JSON text (numbers, booleans, strings, null,
/// lists, maps), as handed to the plugin. Exposed for tests.
std::string yaml_text_to_json(const std::string& yaml_text);

/// True when `path` is a relative '/'-separated path that stays below the folder it is relative to
/// by its spelling: not empty, not absolute, no empty, "." or ".." part, no backslash or NUL (how
/// an edition's `basis.vehicle_file.path` must be written; a reader still resolves it confined).
bool is_confined_relative_path(const std::string& path);

/// Compares "MAJOR.MINOR.PATCH" versions numerically: <0, 0, >0. Throws Error if malformed.
int compare_versions(const std::string& a, const std::string& b);

/// All editions of a directory, plus its defaults.yaml (schema "runsafe-defaults/1").
class EditionCatalog {
 public:
  /// Loads every *.yaml of `dir` (sorted). defaults.yaml names the default edition and level.
  /// Throws InputError on the first malformed file and Error on a duplicate id.
  static EditionCatalog load(const std::filesystem::path& dir);
  /// Opens `dir` lazily (what the engine uses, so a request parses and hashes only its own
  /// edition): checks the directory and reads defaults.yaml only. at(id) then reads `<id>.yaml`
  /// when that file holds edition `id`, else (another file name, an unknown id) every file as
  /// load() does, with load()'s errors; editions() and ids() read every file. An edition that
  /// repeats the id of `<id>.yaml` in another file is found by load() only. Thread-safe.
  static EditionCatalog open(const std::filesystem::path& dir);
  /// The edition directory of the data-location policy (runsafe/paths.hpp,
  /// resolve_data_directory(DataKind::editions)).
  static std::filesystem::path default_directory();

  /// Ids, sorted.
  std::vector<std::string> ids() const;
  /// The edition `id`; throws Error listing the known ids.
  const Edition& at(const std::string& id) const;
  /// The edition `id`, or nullptr when no file holds it. Throws InputError when a file that must
  /// be read for it is malformed.
  const Edition* find(const std::string& id) const;
  /// All editions, sorted by id (an open() catalog reads them all here, once).
  const std::vector<Edition>& editions() const;
  /// Default edition id from defaults.yaml (empty if there is none).
  const std::string& default_edition() const noexcept { return default_edition_; }
  /// Default level from defaults.yaml ("L1" if not given).
  const std::string& default_level() const noexcept { return default_level_; }
  /// The defaults.yaml file and its SHA-256 (empty if none).
  const std::filesystem::path& defaults_file() const noexcept { return defaults_file_; }
  const std::string& defaults_sha256() const noexcept { return defaults_sha256_; }
  const std::filesystem::path& directory() const noexcept { return dir_; }

 private:
  struct Lazy;  // what an open() catalog has read so far (edition.cpp)
  const std::vector<Edition>& all() const;
  std::filesystem::path dir_;
  std::vector<Edition> editions_;
  std::string default_edition_;
  std::string default_level_ = "L1";
  std::filesystem::path defaults_file_;
  std::string defaults_sha256_;
  std::shared_ptr<Lazy> lazy_;  // null for load()
};

}  // namespace runsafe

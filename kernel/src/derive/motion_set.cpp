// Motion-set manifests (schema runsafe-motion-set/1): strict YAML with file/line/field messages.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fmt/format.h>
#include <set>

#include "runsafe/confine.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/error.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/text.hpp"
#include "../strict_yaml.hpp"
#include "../yaml_reader.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/records.hpp"

namespace runsafe {
namespace {

using Reader = detail::YamlReader;

bool is_hex64(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

// The directories a set's data paths may lie below (issue 10: confined data paths): its own data
// root, and the shipped records and motion sets of runsafe's data directory (so a set anywhere may
// use the shipped records; not the whole source tree of a build, which holds the build itself).
std::vector<std::filesystem::path> data_roots(const std::filesystem::path& own) {
  std::vector<std::filesystem::path> roots{own};
  const ResolvedPath shipped = resolve_data_root();
  if (shipped.exists)
    for (const char* sub : {"data", "motion_sets"}) roots.push_back(shipped.path / sub);
  return roots;
}

}  // namespace

std::filesystem::path motion_set_data_root(const std::filesystem::path& set_file) {
  const std::filesystem::path dir = std::filesystem::absolute(set_file).lexically_normal().parent_path();
  return dir.filename() == "motion_sets" ? dir.parent_path() : dir;
}

namespace {
MotionSet load_motion_set_unchecked(const std::filesystem::path& file);
}  // namespace

MotionSet load_motion_set(const std::filesystem::path& file) {
  // Whatever yaml-cpp throws on odd input becomes a located InputError (exit 3),
  // never an "internal error" (exit 4).
  try {
    return load_motion_set_unchecked(file);
  } catch (const Error&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw InputError(file.string(), e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, e.msg);
  }
}

namespace {
MotionSet load_motion_set_unchecked(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name, 0, "motion set not found");
  YAML::Node root;
  root = detail::load_yaml_strict(file);  // duplicates, aliases, complex keys, size: refused
  const Reader r(name);
  r.keys(
      root, "",
      {"schema", "id", "title", "description", "normalise_pga_gal", "edition_template", "motions"},
      {"schema", "id", "title", "motions"});
  if (r.str(root["schema"], "schema") != "runsafe-motion-set/1")
    r.fail(root["schema"], "schema", "must be 'runsafe-motion-set/1'");
  MotionSet set;
  set.file = file;
  set.file_sha256 = sha256_file(file);
  set.id = r.str(root["id"], "id");
  set.title = r.str(root["title"], "title");
  if (root["description"]) set.description = r.str(root["description"], "description");
  if (root["edition_template"]) {
    const std::string t = r.str(root["edition_template"], "edition_template");
    if (std::filesystem::path(t).is_absolute())
      r.fail(root["edition_template"], "edition_template",
             "must be relative (to the motion-set file's folder)");
    const auto roots = data_roots(motion_set_data_root(file));
    try {  // below the data root: a template is read like any data file
      set.edition_template = resolve_confined(file.parent_path(), t, false, roots);
    } catch (const MissingFileError&) {
      set.edition_template = file.parent_path() / t;  // reported when (and if) it is loaded
    } catch (const Error& x) {
      r.fail(root["edition_template"], "edition_template",
             fmt::format("{}; expected a template below the motion set's data directory (the "
                         "file was not read)",
                         x.what()));
    }
  }
  double pga = 100.0;
  if (root["normalise_pga_gal"]) pga = r.num(root["normalise_pga_gal"], "normalise_pga_gal");
  const YAML::Node ms = root["motions"];
  if (!ms.IsSequence() || ms.size() == 0) r.fail(ms, "motions", "must be a non-empty list");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const YAML::Node m = ms[i];
    const std::string where = fmt::format("motions[{}]", i);
    r.keys(m, where,
           {"label", "kind", "file", "format", "units", "component", "sha256", "ground_class",
            "level", "motion", "normalise_pga_gal", "baseline", "stands_in_for", "why", "optional"},
           {"label", "kind", "stands_in_for", "why"});
    MotionSetEntry e;
    e.line = Reader::line(m);
    e.label = r.str(m["label"], where + ".label");
    if (!labels.insert(e.label).second) r.fail(m["label"], where + ".label", "duplicate label");
    e.kind = r.str(m["kind"], where + ".kind");
    e.stands_in_for = r.str(m["stands_in_for"], where + ".stands_in_for");
    e.why = r.str(m["why"], where + ".why");
    e.normalise_pga_gal = m["normalise_pga_gal"] ? r.num(m["normalise_pga_gal"], where + ".normalise_pga_gal") : pga;
    if (!(e.normalise_pga_gal > 0.0))
      r.fail(m["normalise_pga_gal"] ? m["normalise_pga_gal"] : m, where + ".normalise_pga_gal", "must be > 0");
    if (m["baseline"]) {
      e.baseline = r.str(m["baseline"], where + ".baseline");
      if (e.baseline != "none" && e.baseline != "mean" && e.baseline != "linear")
        r.fail(m["baseline"], where + ".baseline", "must be none, mean or linear");
    }
    if (m["optional"]) e.optional = r.boolean(m["optional"], where + ".optional");
    if (m["component"]) e.component = r.str(m["component"], where + ".component");
    if (e.kind == "record") {
      for (const char* k : {"ground_class", "level", "motion"})
        if (m[k]) r.fail(m[k], fmt::format("{}.{}", where, k), "only for kind: design");
      if (!m["file"]) r.fail(m, where + ".file", "missing (kind: record)");
      if (!m["sha256"]) r.fail(m, where + ".sha256", "missing (kind: record)");
      e.file = r.str(m["file"], where + ".file");
      e.file_line = Reader::line(m["file"]);
      if (std::filesystem::path(e.file).is_absolute())
        r.fail(m["file"], where + ".file", "must be relative (to the motion-set file's folder)");
      e.sha256 = r.str(m["sha256"], where + ".sha256");
      if (!is_hex64(e.sha256)) r.fail(m["sha256"], where + ".sha256", "must be 64 lower-case hex digits");
      if (m["format"]) e.format = r.str(m["format"], where + ".format");
      if (m["units"]) e.units = r.str(m["units"], where + ".units");
    } else if (e.kind == "design") {
      for (const char* k : {"file", "format", "units", "sha256"})
        if (m[k]) r.fail(m[k], fmt::format("{}.{}", where, k), "only for kind: record (design motions are pinned by their ground-class file)");
      if (!m["ground_class"]) r.fail(m, where + ".ground_class", "missing (kind: design)");
      if (!m["level"]) r.fail(m, where + ".level", "missing (kind: design)");
      e.ground_class = r.str(m["ground_class"], where + ".ground_class");
      e.level = r.str(m["level"], where + ".level");
      if (m["motion"]) {
        const double v = r.num(m["motion"], where + ".motion");
        if (v < 0 || v != std::floor(v)) r.fail(m["motion"], where + ".motion", "must be an index >= 0");
        e.motion_index = static_cast<std::size_t>(v);
      }
    } else {
      r.fail(m["kind"], where + ".kind", fmt::format("must be 'record' or 'design', got '{}'", e.kind));
    }
    set.entries.push_back(std::move(e));
  }
  return set;
}
}  // namespace

PreparedSet prepare_motion_set(const MotionSet& set, const std::filesystem::path& records_dir,
                               const std::filesystem::path& ground_dir, bool allow_outside) {
  PreparedSet out;
  std::optional<GroundCatalog> catalog;
  std::string catalog_error;
  const std::string mfile = set.file.string();
  // Records are relative to the manifest unless the caller names another directory.
  const std::filesystem::path base = records_dir.empty() ? set.file.parent_path() : records_dir;
  const auto roots = data_roots(records_dir.empty() ? motion_set_data_root(set.file) : records_dir);
  for (std::size_t i = 0; i < set.entries.size(); ++i) {
    const MotionSetEntry& e = set.entries[i];
    auto unavailable = [&](const std::string& why) {
      if (!e.optional) throw InputError(mfile, e.line, fmt::format("motion '{}': {}", e.label, why));
      out.skipped.push_back(fmt::format("{}: {}", e.label, why));
    };
    Motion raw({0.0, 0.0}, 1.0);
    std::string sha;
    if (e.kind == "record") {
      std::filesystem::path path;
      try {
        // Below the data root and a regular file (no ../, absolute path or symlink out); refused
        // before anything is read or hashed, also for an optional entry.
        path = resolve_confined(base, e.file, allow_outside, roots);
      } catch (const MissingFileError&) {
        unavailable(fmt::format("record {} not found ({})", (base / e.file).string(),
                                records_dir.empty() ? "paths are relative to the motion-set file"
                                                    : "records directory " + records_dir.string()));
        continue;
      } catch (const Error& x) {
        throw InputError(mfile, e.file_line ? e.file_line : e.line,
                         fmt::format("motions[{}].file (motion '{}'): {}; expected a record file "
                                     "below the motion set's data directory (the file was not read)",
                                     i, utf8_or_escaped(e.label), x.what()));
      }
      require_regular_file(path, kMaxRecordBytes, "record");  // size cap before hashing
      sha = sha256_file(path);
      if (sha != e.sha256) {
        unavailable(fmt::format("{}: SHA-256 differs from the manifest's {} (the file's starts {}…)",
                                path.string(), e.sha256, sha.substr(0, 8)));
        continue;
      }
      RecordOptions o;
      o.format = e.format;
      if (!e.units.empty()) o.unit = parse_accel_unit(e.units);
      o.component = e.component;  // checked against the file's own component where it has one
      raw = read_record(path, o);
    } else {
      if (!catalog && catalog_error.empty()) {
        try {
          catalog = GroundCatalog::load(ground_dir);
        } catch (const std::exception& ex) {
          catalog_error = ex.what();
        }
      }
      if (!catalog) {
        unavailable(fmt::format("ground-class catalog {} not usable: {}", ground_dir.string(), catalog_error));
        continue;
      }
      try {
        const GroundLevel& lv = catalog->at(e.ground_class).level(e.level);
        if (e.motion_index >= lv.motions.size()) {
          unavailable(fmt::format("{} {} has {} design motions, index {} requested", e.ground_class,
                                  e.level, lv.motions.size(), e.motion_index));
          continue;
        }
        auto all = lv.load_motions();  // verifies every motion's SHA-256
        raw = all.at(e.motion_index);
        sha = lv.motions[e.motion_index].sha256;
      } catch (const std::exception& ex) {
        unavailable(ex.what());
        continue;
      }
    }
    Motion m = e.baseline == "mean" ? remove_mean(raw)
               : e.baseline == "linear" ? remove_linear_trend(raw)
                                        : raw;
    const double pga0 = m.pga();
    Motion scaled = scale_to_pga(m, e.normalise_pga_gal * 0.01);
    scaled.provenance().notes += fmt::format("{}baseline {}; normalised to PGA {:g} gal (x{:.6g})",
                                             scaled.provenance().notes.empty() ? "" : "; ", e.baseline,
                                             e.normalise_pga_gal, e.normalise_pga_gal * 0.01 / pga0);
    out.motions.push_back({e, std::move(scaled), sha, e.normalise_pga_gal * 0.01 / pga0, pga0});
  }
  return out;
}

}  // namespace runsafe

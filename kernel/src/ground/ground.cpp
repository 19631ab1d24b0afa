// Ground-class catalog: the classes of a directory (read at once or lazily, one by one), their
// lookup by id and level, the design motions of a level, and the piecewise target spectrum.
// Reading a class file is ground_file.cpp.
#include "runsafe/ground.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <exception>
#include <map>
#include <mutex>

#include "../read_once.hpp"
#include "ground_file_internal.hpp"
#include "motion_file_internal.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/units.hpp"

namespace runsafe {

double PowerLaw::at(double t) const {
  return coefficient * std::pow(t, exponent);
}

double TargetSpectrum::sa_in_unit(double period) const {
  if (!(period > 0.0) || !std::isfinite(period))
    throw Error(fmt::format("target spectrum: period must be a positive number of seconds, got {}",
                            period));
  if (rising && period < tb) return rising->at(period);
  if (period <= tc) return plateau;
  return falling.at(period);
}

double TargetSpectrum::sa(double period) const {
  return sa_in_unit(period) * unit_to_mps2;
}

double TargetSpectrum::max_corner_jump() const {
  double worst = 0.0;
  if (rising) worst = std::abs(rising->at(tb) - plateau) / plateau;
  return std::max(worst, std::abs(falling.at(tc) - plateau) / plateau);
}

std::string TargetSpectrum::formula() const {
  std::string s;
  if (rising)
    s += fmt::format("{:g}·T^{:g} (T < {:g} s); ", rising->coefficient, rising->exponent, tb);
  s += fmt::format("{:g} (T ≤ {:g} s); {:g}·T^{:g} (T > {:g} s) {}, h = {:g}", plateau, tc,
                   falling.coefficient, falling.exponent, tc, unit, damping);
  return s;
}

namespace {
// Ids are ASCII: compared without regard to ASCII case (spreadsheets and people write "g3", "l1").
std::string ascii_upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}
bool same_id(const std::string& a, const std::string& b) { return a.size() == b.size() && ascii_upper(a) == ascii_upper(b); }
}  // namespace

std::string canonical_level_id(const std::string& id) {
  std::string u = ascii_upper(id);
  return u == "L2" ? "L2-II" : u;
}

namespace {

// What the standard defines but the data does not ship is data (index.yaml), not code.
const NotShipped* find_not_shipped(const std::vector<NotShipped>& v, const std::string& id) {
  for (const auto& n : v)
    if (n.id == id) return &n;
  return nullptr;
}


constexpr const char* kHowToSupply =
    "write a ground-class YAML file in the schema of docs/ground-classes.md into a directory of "
    "your own and use it as the ground-class directory (or set the environment variable "
    "RUNSAFE_GROUND_DIR)";


}  // namespace

GroundClass GroundCatalog::load_file(const std::filesystem::path& file) { return load_class(file, nullptr); }

namespace {
std::vector<std::filesystem::path> class_files(const std::filesystem::path& dir) {
  // Its class files are data of this run, also those it never reads (issue 23, N4). Design
  // motions are protected once read (by identity): `motions generate` writes new ones beside them.
  // The note's stat is also the check; anything else takes is_directory's own answer (it throws
  // on errors other than a missing directory).
  if (dir.empty() || !note_data_directory(dir, "ground classes", ".yaml", false)) {
    if (!std::filesystem::is_directory(dir))
      throw Error(
          fmt::format("ground-class directory '{}' not found ({})", dir.string(), kHowToSupply));
    note_data_directory(dir, "ground classes", ".yaml", false);
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".yaml" && e.path().filename() != kIndexFile)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

struct GroundCatalog::Lazy {
  std::mutex mutex;
  std::vector<std::filesystem::path> files;                // the class files, sorted
  std::deque<GroundClass> single;                          // read one by one; stable references
  std::map<std::string, std::exception_ptr> single_failed;  // a malformed file: the same error each time
  detail::ReadOnce<std::vector<GroundClass>> all;          // every file, read once
};

GroundCatalog GroundCatalog::load(const std::filesystem::path& dir) {
  const std::vector<std::filesystem::path> files = class_files(dir);
  GroundCatalog c;
  c.dir_ = dir;
  load_index(dir, c.classes_not_shipped_, c.levels_not_shipped_);
  for (const auto& f : files) {
    GroundClass g = load_class(f, &c.levels_not_shipped_);
    for (const auto& other : c.classes_)
      if (other.id == g.id)
        throw InputError(f.string(), 0, fmt::format("duplicate class {}", g.id));
    c.classes_.push_back(std::move(g));
  }
  std::sort(c.classes_.begin(), c.classes_.end(),
            [](const GroundClass& a, const GroundClass& b) { return a.id < b.id; });
  return c;
}

GroundCatalog GroundCatalog::open(const std::filesystem::path& dir) {
  auto lazy = std::make_shared<Lazy>();
  lazy->files = class_files(dir);
  GroundCatalog c;
  c.dir_ = dir;
  load_index(dir, c.classes_not_shipped_, c.levels_not_shipped_);
  c.lazy_ = std::move(lazy);
  return c;
}

const std::vector<GroundClass>& GroundCatalog::classes() const {
  if (!lazy_) return classes_;
  const std::lock_guard<std::mutex> lock(lazy_->mutex);
  return lazy_->all.get([this] { return load(dir_).classes_; });
}

std::vector<std::string> GroundCatalog::ids() const {
  std::vector<std::string> out;
  for (const auto& g : classes()) out.push_back(g.id);
  return out;
}

std::string GroundCatalog::canonical_id(const std::string& id) const {
  std::vector<std::string> names;
  if (lazy_)
    for (const auto& f : lazy_->files) names.push_back(f.stem().string());
  else
    for (const auto& g : classes_) names.push_back(g.id);
  for (const auto& n : classes_not_shipped_) names.push_back(n.id);
  for (const auto& n : names)
    if (n == id) return id;
  const std::string* match = nullptr;
  for (const auto& n : names)
    if (same_id(n, id)) {
      if (match && *match != n) return id;  // two classes differ only in case: no guess
      match = &n;
    }
  return match ? *match : id;
}

const GroundClass* GroundCatalog::find(const std::string& requested) const {
  const std::string id = canonical_id(requested);
  if (!lazy_) {
    for (const auto& g : classes_)
      if (g.id == id) return &g;
    return nullptr;
  }
  Lazy& z = *lazy_;
  const std::lock_guard<std::mutex> lock(z.mutex);
  for (const auto& g : z.single)
    if (g.id == id) return &g;
  const auto failed = z.single_failed.find(id);
  if (failed != z.single_failed.end()) std::rethrow_exception(failed->second);
  for (const auto& f : z.files) {
    if (f.stem().string() != id) continue;
    try {
      return &z.single.emplace_back(load_class(f, &levels_not_shipped_));
    } catch (...) {
      z.single_failed.emplace(id, std::current_exception());
      throw;
    }
  }
  return nullptr;
}

const GroundClass& GroundCatalog::at(const std::string& requested) const {
  if (const GroundClass* g = find(requested)) return *g;
  const std::string id = canonical_id(requested);
  std::string known;
  if (lazy_) {
    // a class file is named by its id (load_class checks it), so the names are the ids
    std::vector<std::string> ids;
    for (const auto& f : lazy_->files) ids.push_back(f.stem().string());
    std::sort(ids.begin(), ids.end());
    for (const auto& g : ids) known += (known.empty() ? "" : ", ") + g;
  } else {
    for (const auto& g : classes_) known += (known.empty() ? "" : ", ") + g.id;
  }
  if (const NotShipped* n = find_not_shipped(classes_not_shipped_, id))
    throw Error(fmt::format(
        "ground class {} ({}) is not in the shipped data ({}): {}. To use it, {}. Classes "
        "available: {}",
        id, n->name, dir_.string(), n->reason, kHowToSupply, known));
  throw Error(fmt::format("unknown ground class '{}' in {} (available: {}); to add a class, {}", id,
                          dir_.string(), known, kHowToSupply));
}

std::filesystem::path GroundCatalog::default_directory() {
  return resolve_data_directory(DataKind::ground_classes).path;
}

const GroundLevel& GroundClass::level(const std::string& requested) const {
  const std::string want = canonical_level_id(requested);
  for (const auto& l : levels)
    if (l.id == want) return l;
  for (const auto& l : levels)  // a level id a file spells in lower case
    if (same_id(l.id, want)) return l;
  std::string known;
  for (const auto& l : levels) known += (known.empty() ? "" : ", ") + l.id;
  if (const NotShipped* n = find_not_shipped(levels_not_shipped, want))
    throw Error(fmt::format(
        "level {} ({}) of {} is not in the shipped data ({}): {}. To use it, add a level with id "
        "'{}' (schema: docs/ground-classes.md) to a copy of this file in a directory of your own "
        "and use it as the ground-class directory (or set the environment variable "
        "RUNSAFE_GROUND_DIR). Levels available: {}",
        want, n->name, this->id, file.string(), n->reason, want, known));
  throw Error(
      fmt::format("unknown level '{}' of ground class {} (available: {}; 'L2' is an alias "
                  "of L2-II)",
                  requested, this->id, known));
}

std::vector<std::string> GroundClass::level_ids() const {
  std::vector<std::string> out;
  for (const auto& l : levels) out.push_back(l.id);
  return out;
}

std::vector<Motion> GroundLevel::load_motions() const {
  std::vector<Motion> out;
  for (const auto& d : motions) {
    // One stat for the three checks by name (found, regular, size; noted as an input) when it
    // passes them; anything else takes the checks one by one, each with its own message.
    struct stat st {};
    const bool checked = ::stat(d.file.c_str(), &st) == 0 && motion_file_ok(st);
    if (!checked && !std::filesystem::is_regular_file(d.file))
      throw Error(fmt::format("{}: design motion {} not found", d.file.string(), d.label));
    // one read: hashed and parsed
    const std::string bytes = checked ? read_motion_csv_bytes(d.file, st) : read_motion_csv_bytes(d.file);
    const std::string h = sha256_hex(bytes);
    if (h != d.sha256)
      throw Error(
          // Only a short prefix of the file's hash: enough to tell versions apart, not a way
          // to learn the hash of a file.
          fmt::format("{}: SHA-256 mismatch for design motion {} (the ground-class file expects "
                      "{}, the file's hash starts {}…); the file was changed or the YAML is out of date",
                      d.file.string(), d.label, d.sha256, h.substr(0, 8)));
    Motion m = parse_motion_csv(bytes, d.file.string());
    m.provenance().sha256 = h;
    m.provenance().station = d.label;
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace runsafe

// Edition files: strict YAML parsing with file/line/field messages.
#include "runsafe/edition.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>

#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"
#include "../read_once.hpp"
#include "../strict_yaml.hpp"
#include "../yaml_reader.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/suggest.hpp"

namespace runsafe {

using detail::YamlNode;  // the light tree (plugins/common/strict_tree.hpp)

namespace {

std::string join(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (auto p : parts) s.append(p);
  return s;
}

using Reader = detail::YamlReader;

nlohmann::ordered_json to_json(const YamlNode& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: return nullptr;
    case YAML::NodeType::Sequence: {
      auto a = nlohmann::ordered_json::array();
      for (const auto& e : n) a.push_back(to_json(e));
      return a;
    }
    case YAML::NodeType::Map: {
      auto o = nlohmann::ordered_json::object();
      for (auto it = n.begin(); it != n.end(); ++it) o[it->first.as<std::string>()] = to_json(it->second);
      return o;
    }
    case YAML::NodeType::Scalar: break;
  }
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted: always a string
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  if (s == "null" || s == "~") return nullptr;
  if (!s.empty() && s.find_first_of("xX") == std::string::npos) {  // hexadecimal stays text
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() + s.size() && std::isfinite(v)) {
      const bool integral = s.find_first_of(".eE") == std::string::npos;
      if (integral) {
        const long long i = std::strtoll(s.c_str(), &end, 10);
        if (end == s.c_str() + s.size()) return i;
      }
      return v;
    }
  }
  return s;
}

bool valid_id(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_';
  });
}

YamlNode load_yaml(const std::filesystem::path& file, std::string* sha256 = nullptr) {
  return detail::load_yaml_tree(file, sha256);
}

}  // namespace

std::string yaml_text_to_json(const std::string& yaml_text) {
  return to_json(detail::parse_yaml_tree(yaml_text, "<YAML text>")).dump();
}

bool is_confined_relative_path(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.find_first_of(std::string("\\\0", 2)) != std::string::npos)
    return false;
  for (std::size_t pos = 0;;) {
    const std::size_t slash = path.find('/', pos);
    const std::string part = path.substr(pos, slash == std::string::npos ? std::string::npos : slash - pos);
    if (part.empty() || part == "." || part == "..") return false;
    if (slash == std::string::npos) return true;
    pos = slash + 1;
  }
}

int compare_versions(const std::string& a, const std::string& b) {
  auto parse = [](const std::string& v) {
    std::vector<long> out;
    std::size_t pos = 0;
    while (pos <= v.size()) {
      const std::size_t dot = v.find('.', pos);
      const std::string part = v.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos);
      if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos)
        throw Error(join({"malformed version '", v, "' (expected MAJOR.MINOR.PATCH)"}));
      if (part.size() > 9)  // std::stol would throw out_of_range (an unlocated exit 4)
        throw Error(join({"malformed version '", v, "' (each part at most 9 digits)"}));
      out.push_back(std::stol(part));
      if (dot == std::string::npos) break;
      pos = dot + 1;
    }
    if (out.size() != 3) throw Error(join({"malformed version '", v, "' (expected MAJOR.MINOR.PATCH)"}));
    return out;
  };
  const auto va = parse(a), vb = parse(b);
  for (std::size_t i = 0; i < 3; ++i)
    if (va[i] != vb[i]) return va[i] < vb[i] ? -1 : 1;
  return 0;
}

namespace {

// The response definition: index, si_definition, structure.damping and the optional response:
// block (input_filter, pv_baseline, unit). Defaults keep files written before the block valid.
void read_response_definition(const Reader& r, const YamlNode& root, Edition& e) {
  ResponseDefinition& d = e.response;
  try {
    d.index = parse_index_kind(r.str(root["index"], "index"));
  } catch (const Error& x) {
    r.fail(root["index"], "index", x.what());
  }

  const YamlNode si = root["si_definition"];
  const std::set<std::string> si_keys{"spectrum", "damping", "t1_s", "t2_s", "step_s",
                                      "normalisation", "rule"};
  r.keys(si, "si_definition", si_keys, si_keys);
  d.si.name = e.id;
  const std::string kind = r.str(si["spectrum"], "si_definition.spectrum");
  if (kind == "PSV") d.si.spectrum = SpectrumKind::PSV;
  else if (kind == "SV") d.si.spectrum = SpectrumKind::SV;
  else r.fail(si["spectrum"], "si_definition.spectrum", join({"must be PSV or SV, got '", kind, "'"}));
  // Plausible ranges (docs/security.md, "Plausibility bounds"): wide around the standard's
  // values (h 0.05 or 0.2, 0.1-2.5 s, 0.01 s), narrow enough that a unit slip cannot pass.
  d.si.damping = r.num_in(si["damping"], "si_definition.damping", 0.0, 0.5, "(ratio)",
                          "SI oscillators are damped 5 % or 20 %; 5 for 0.05 is a percent slip");
  d.si.t1 = r.num_in(si["t1_s"], "si_definition.t1_s", 0.01, 5.0, "s", "the SI band starts at 0.1 s");
  d.si.t2 = r.num_in(si["t2_s"], "si_definition.t2_s", 0.05, 20.0, "s", "the SI band ends at 2.5 s");
  d.si.step = r.num_in(si["step_s"], "si_definition.step_s", 1e-4, 1.0, "s", "the SI grid step is 0.01 s");
  const std::string norm = r.str(si["normalisation"], "si_definition.normalisation");
  if (norm == "none") d.si.normalisation = SiNormalisation::none;
  else if (norm == "per_range") d.si.normalisation = SiNormalisation::per_range;
  else r.fail(si["normalisation"], "si_definition.normalisation",
              join({"must be none or per_range, got '", norm, "'"}));
  d.si.rule = r.str(si["rule"], "si_definition.rule");
  try {
    d.si.validate();
  } catch (const Error& x) {
    r.fail(si, "si_definition", x.what());
  }

  const YamlNode st = root["structure"];
  r.keys(st, "structure", {"damping"}, {"damping"});
  d.structure_damping = r.num_in(st["damping"], "structure.damping", 0.0, 0.5, "(ratio)",
                                 "structures are damped 2-10 %; 5 for 0.05 is a percent slip");

  const YamlNode rs = root["response"];
  if (!rs) return;
  r.keys(rs, "response", {"input_filter", "pv_baseline", "pv_velocity", "unit"}, {});
  if (const YamlNode f = rs["input_filter"]) {
    if (f.IsScalar()) {
      if (f.Scalar() != "none")
        r.fail(f, "response.input_filter", join({"must be none or {highpass_hz, order}, got '", f.Scalar(), "'"}));
    } else {
      r.keys(f, "response.input_filter", {"highpass_hz", "order"}, {"highpass_hz", "order"});
      d.input_filter.highpass_hz = r.num(f["highpass_hz"], "response.input_filter.highpass_hz");
      if (!(d.input_filter.highpass_hz > 0.0))
        r.fail(f["highpass_hz"], "response.input_filter.highpass_hz", "must be > 0 (or write input_filter: none)");
      (void)r.num_in(f["highpass_hz"], "response.input_filter.highpass_hz", 1e-3, 10.0, "Hz",
                     "a baseline high-pass sits at 0.01-1 Hz; above 10 Hz it removes the shaking itself");
      const double order = r.num(f["order"], "response.input_filter.order");
      if (order != std::floor(order) || order < 1 || order > 16)
        r.fail(f["order"], "response.input_filter.order", "must be a whole number in [1, 16]");
      d.input_filter.order = static_cast<int>(order);
    }
  }
  if (const YamlNode b = rs["pv_baseline"]) {
    const std::string name = r.str(b, "response.pv_baseline");
    try {
      d.pv_baseline = parse_baseline(name);
    } catch (const Error& x) {
      r.fail(b, "response.pv_baseline", x.what());
    }
    if (d.index != IndexKind::PV && d.pv_baseline != Baseline::none)
      r.fail(b, "response.pv_baseline", "applies to PV only; this edition's index is SI");
  }
  if (const YamlNode v = rs["pv_velocity"]) {
    const std::string name = r.str(v, "response.pv_velocity");
    try {
      d.pv_velocity = parse_pv_velocity(name);
    } catch (const Error& x) {
      r.fail(v, "response.pv_velocity", x.what());
    }
    if (d.index != IndexKind::PV)
      r.fail(v, "response.pv_velocity", "applies to PV only; this edition's index is SI");
    if (d.pv_velocity == PvVelocity::relative && d.input_filter.enabled())
      r.fail(v, "response.pv_velocity",
             "relative takes no input filter (the SDOF's own velocity; write input_filter: none)");
    if (d.pv_velocity == PvVelocity::relative && d.pv_baseline != Baseline::none)
      r.fail(v, "response.pv_velocity", "relative takes no baseline correction (write pv_baseline: none)");
  }
  if (const YamlNode u = rs["unit"]) {
    const std::string unit = r.str(u, "response.unit");
    if (unit != d.unit())
      r.fail(u, "response.unit", join({"is '", unit, "' but this definition gives ", d.symbol(), " in '",
                                       d.unit(), "'"}));
  }
}

bool is_hex64(const std::string& s) {
  return s.size() == 64 &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// basis.vehicle_file: {path, sha256} of the vehicle file the limit was derived from. The path is
// checked by its spelling only: a check never reads the file (the limit table is in the edition),
// and `runsafe bundle` reads it through resolve_confined below the edition's data root.
void read_vehicle_file(const Reader& r, const YamlNode& vf, Edition& e) {
  r.keys(vf, "basis.vehicle_file", {"path", "sha256"}, {"path", "sha256"});
  e.basis_vehicle_file = r.str(vf["path"], "basis.vehicle_file.path");
  if (!is_confined_relative_path(e.basis_vehicle_file))
    r.fail(vf["path"], "basis.vehicle_file.path",
           join({"must be a path relative to the data root, e.g. vehicles/NAME.yaml (no absolute path, no '.', "
                 "'..' or empty part, no backslash), got '",
                 e.basis_vehicle_file, "'"}));
  e.basis_vehicle_file_sha256 = r.str(vf["sha256"], "basis.vehicle_file.sha256");
  if (!is_hex64(e.basis_vehicle_file_sha256))
    r.fail(vf["sha256"], "basis.vehicle_file.sha256", "must be 64 lower-case hex digits");
}

// provenance.response_definition: the definition the limit data was derived with (written by
// `runsafe derive`). Checking with another definition would compare unlike quantities.
void check_derived_response(const Reader& r, const YamlNode& recorded, const ResponseDefinition& declared) {
  if (!recorded) return;
  const std::string text = r.str(recorded, "provenance.response_definition");
  if (text == declared.canonical()) return;
  std::string what = "the limit was derived with a different response definition than the one this edition "
                     "is checked with (derived vs declared:";
  for (const auto& line : canonical_differences(text, declared.canonical()))
    what.append(" ").append(line).append(";");
  what.append(" recorded: '").append(text).append("'); re-derive the edition, or declare the definition it "
                                                  "was derived with");
  r.fail(recorded, "provenance.response_definition", what);
}

}  // namespace

namespace {
Edition load_edition_unchecked(const std::filesystem::path& file);
}  // namespace

SiDefinition check_si_definition(const Edition& edition) {
  if (edition.response.index != IndexKind::SI)
    throw Error("edition '" + edition.id + "' checks " + to_string(edition.response.index) +
                ", not SI: it defines no SI (name an SI edition)");
  SiDefinition d = edition.response.si;  // the very definition the assessment evaluates
  d.name = "edition";
  return d;
}

Edition load_edition(const std::filesystem::path& file) {
  // Whatever yaml-cpp or nlohmann throws on odd input becomes a located InputError (exit 3),
  // never an "internal error" (exit 4).
  try {
    return load_edition_unchecked(file);
  } catch (const Error&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw InputError(file.string(), e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, e.msg);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), 0, e.what());
  }
}

namespace {
Edition load_edition_unchecked(const std::filesystem::path& file) {
  const Reader r(file.string());
  std::string file_sha256;
  const YamlNode root = load_yaml(file, &file_sha256);  // one read: the hash is of the text parsed
  r.keys(root, "", {"schema", "id", "title", "document", "publisher", "year", "status", "scope", "basis",
                    "plugin", "index", "si_definition", "structure", "response", "combination", "teq_range_s",
                    "clauses", "limit", "assumptions", "provenance"},
         {"schema", "id", "title", "document", "publisher", "year", "status", "scope", "plugin", "index",
          "si_definition", "structure", "combination", "teq_range_s", "clauses", "limit",
          "assumptions"});
  if (r.str(root["schema"], "schema") != "runsafe-edition/1")
    r.fail(root["schema"], "schema", "must be 'runsafe-edition/1'");
  Edition e;
  e.file = file;
  e.file_sha256 = std::move(file_sha256);
  e.id = r.str(root["id"], "id");
  if (!valid_id(e.id)) r.fail(root["id"], "id", "only a-z, 0-9, '-', '.', '_' are allowed");
  e.title = r.str(root["title"], "title");
  e.document = r.str(root["document"], "document");
  e.publisher = r.str(root["publisher"], "publisher");
  const double year = r.num(root["year"], "year");
  if (year != std::floor(year) || year < 1900 || year > 2200)
    r.fail(root["year"], "year", "must be a four-digit year");
  e.year = static_cast<int>(year);

  const std::string status = r.str(root["status"], "status");
  const auto ds = parse_data_status(status);
  if (!ds) r.fail(root["status"], "status", join({"must be one of ", data_status_names(), ", got '", status, "'"}));
  e.status = *ds;

  const YamlNode scope = root["scope"];
  r.keys(scope, "scope", {"levels", "source"}, {"levels", "source"});
  const YamlNode lv = scope["levels"];
  if (!lv.IsSequence() || lv.size() == 0)
    r.fail(lv, "scope.levels", "must be a non-empty list of seismic levels, e.g. [L1]");
  for (std::size_t i = 0; i < lv.size(); ++i) {
    const std::string w = join({"scope.levels[", std::to_string(i), "]"});
    const std::string id = r.str(lv[i], w);
    if (id == "L2") r.fail(lv[i], w, "'L2' is ambiguous: write L2-I or L2-II");
    if (std::find(e.levels.begin(), e.levels.end(), id) != e.levels.end()) r.fail(lv[i], w, "duplicate level");
    e.levels.push_back(id);
  }
  if (const YamlNode b = root["basis"]) {
    r.keys(b, "basis", {"kind", "vehicle", "vehicle_file", "criterion"}, {"kind"});
    e.basis_kind = r.str(b["kind"], "basis.kind");
    if (e.basis_kind != "standard" && e.basis_kind != "index-study")
      r.fail(b["kind"], "basis.kind", join({"must be standard or index-study, got '", e.basis_kind, "'"}));
    if (b["vehicle"]) e.basis_vehicle = r.str(b["vehicle"], "basis.vehicle");
    if (const YamlNode vf = b["vehicle_file"]) read_vehicle_file(r, vf, e);
    if (b["criterion"]) e.basis_criterion = r.str(b["criterion"], "basis.criterion");
  }
  e.levels_source = r.str(scope["source"], "scope.source");
  if (e.levels_source.empty()) r.fail(scope["source"], "scope.source", "must say where the scope comes from");

  const YamlNode plugin = root["plugin"];
  r.keys(plugin, "plugin", {"name", "min_version"}, {"name", "min_version"});
  e.plugin_name = r.str(plugin["name"], "plugin.name");
  e.plugin_min_version = r.str(plugin["min_version"], "plugin.min_version");
  try {
    compare_versions(e.plugin_min_version, "0.0.0");
  } catch (const Error& x) {
    r.fail(plugin["min_version"], "plugin.min_version", x.what());
  }

  read_response_definition(r, root, e);

  const std::string comb = r.str(root["combination"], "combination");
  if (comb == "mean") e.combination = Combination::mean;
  else if (comb == "max") e.combination = Combination::max;
  else r.fail(root["combination"], "combination", join({"must be mean or max, got '", comb, "'"}));

  const YamlNode range = root["teq_range_s"];
  if (!range.IsSequence() || range.size() != 2)
    r.fail(range, "teq_range_s", "must be a list [min, max] in seconds");
  e.teq_min = r.num_in(range[0], "teq_range_s[0]", 0.01, 20.0, "s", "structure periods of viaducts are 0.1-3 s");
  e.teq_max = r.num_in(range[1], "teq_range_s[1]", 0.01, 20.0, "s", "structure periods of viaducts are 0.1-3 s");
  e.teq_range_line = Reader::line(range);
  if (!(e.teq_min > 0.0 && e.teq_max > e.teq_min))
    r.fail(range, "teq_range_s", "needs 0 < min < max");

  const YamlNode cl = root["clauses"];
  r.keys(cl, "clauses", std::set<std::string>(std::begin(kClauseSteps), std::end(kClauseSteps)),
         {"response", "limit", "verdict"});
  for (const char* step : kClauseSteps)
    if (cl[step]) e.clauses[step] = r.str(cl[step], join({"clauses.", step}));
  // Steps without their own clause show the one they always showed (traces stay unchanged).
  for (const auto& [step, from] : {std::pair{"request", "verdict"}, std::pair{"validity", "limit"},
                                   std::pair{"combination", "response"}})
    if (!e.clauses.count(step)) e.clauses[step] = e.clauses.at(from);

  const YamlNode limit = root["limit"];
  if (!limit.IsMap()) r.fail(limit, "limit", "must be a map (the plugin's parameters)");
  e.limit_json = to_json(limit).dump();
  e.limit_line = Reader::line(limit);

  const YamlNode as = root["assumptions"];
  if (!as.IsSequence()) r.fail(as, "assumptions", "must be a list (may be empty: [])");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < as.size(); ++i) {
    const std::string w = join({"assumptions[", std::to_string(i), "]"});
    r.keys(as[i], w, {"id", "text", "alternatives"}, {"id", "text", "alternatives"});
    EditionAssumption a;
    a.id = r.str(as[i]["id"], w + ".id");
    if (!seen.insert(a.id).second) r.fail(as[i]["id"], w + ".id", "duplicate assumption id");
    a.text = r.str(as[i]["text"], w + ".text");
    const YamlNode alt = as[i]["alternatives"];
    if (!alt.IsSequence() || alt.size() == 0)
      r.fail(alt, w + ".alternatives", "must be a non-empty list of strings");
    for (std::size_t k = 0; k < alt.size(); ++k)
      a.alternatives.push_back(r.str(alt[k], join({w, ".alternatives[", std::to_string(k), "]"})));
    e.assumptions.push_back(std::move(a));
  }

  if (const YamlNode pv = root["provenance"]) {
    if (!pv.IsMap()) r.fail(pv, "provenance", "must be a map");
    for (auto it = pv.begin(); it != pv.end(); ++it) {
      const YamlNode v = it->second;  // a copy: it->second lives in a temporary proxy
      e.provenance.emplace_back(it->first.as<std::string>(),
                                v.IsScalar() ? v.Scalar() : to_json(v).dump());
    }
    check_derived_response(r, pv["response_definition"], e.response);
  }
  return e;
}
}  // namespace

const std::string& Edition::clause(const std::string& step) const {
  const auto it = clauses.find(step);
  if (it == clauses.end()) throw Error(join({"edition '", id, "': no clause for trace step '", step, "'"}));
  return it->second;
}

namespace {
const char* const kDefaultsFile = "defaults.yaml";
}  // namespace

struct EditionCatalog::Lazy {
  std::mutex mutex;
  std::deque<Edition> single;  // read one by one by at(); a deque keeps references stable
  detail::ReadOnce<std::vector<Edition>> all;  // every file, read once (a failure: the same error each time)
};

namespace {
// defaults.yaml: the default edition and level.
void read_defaults(const std::filesystem::path& f, std::string& edition, std::string& level,
                   std::string& sha256, YamlNode& defaults) {
  const Reader r(f.string());
  defaults = load_yaml(f, &sha256);
  r.keys(defaults, "", {"schema", "default_edition", "default_level", "notes"}, {"schema", "default_edition"});
  if (r.str(defaults["schema"], "schema") != "runsafe-defaults/1")
    r.fail(defaults["schema"], "schema", "must be 'runsafe-defaults/1'");
  edition = r.str(defaults["default_edition"], "default_edition");
  if (defaults["default_level"]) level = r.str(defaults["default_level"], "default_level");
}
}  // namespace

EditionCatalog EditionCatalog::load(const std::filesystem::path& dir) {
  EditionCatalog c;
  c.dir_ = dir;
  std::error_code ec;
  // Its files are data of this run, also those it never reads (issue 23, N4); translations too.
  // The note's stat is also the check (an empty name is no directory, as is_directory says).
  if (dir.empty() || !note_data_directory(dir, "editions", ".yaml", true))
    throw Error(join({"edition directory '", dir.string(), "' does not exist"}));
  std::vector<std::filesystem::path> files;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.is_regular_file() && f.path().extension() == ".yaml") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  YamlNode defaults;
  for (const auto& f : files) {
    if (f.filename() == kDefaultsFile) {
      read_defaults(f, c.default_edition_, c.default_level_, c.defaults_sha256_, defaults);
      c.defaults_file_ = f;
      continue;
    }
    Edition e = load_edition(f);
    for (const auto& other : c.editions_)
      if (other.id == e.id)
        throw InputError(f.string(), 0, join({"id: '", e.id, "' is already defined in ",
                                             other.file.string()}));
    c.editions_.push_back(std::move(e));
  }
  std::sort(c.editions_.begin(), c.editions_.end(),
            [](const Edition& a, const Edition& b) { return a.id < b.id; });
  if (!c.default_edition_.empty()) {
    const bool known = std::any_of(c.editions_.begin(), c.editions_.end(),
                                   [&](const Edition& e) { return e.id == c.default_edition_; });
    if (!known)
      throw InputError(c.defaults_file_.string(), Reader::line(defaults["default_edition"]),
                       join({"default_edition: no edition '", c.default_edition_, "' in ",
                             dir.string()}));
  }
  return c;
}

EditionCatalog EditionCatalog::open(const std::filesystem::path& dir) {
  EditionCatalog c;
  c.dir_ = dir;
  std::error_code ec;
  // Read lazily: no output may land there. The note's stat is also the check.
  if (dir.empty() || !note_data_directory(dir, "editions", ".yaml", true))
    throw Error(join({"edition directory '", dir.string(), "' does not exist"}));
  const std::filesystem::path f = dir / kDefaultsFile;
  if (std::filesystem::is_regular_file(f, ec)) {
    YamlNode defaults;
    read_defaults(f, c.default_edition_, c.default_level_, c.defaults_sha256_, defaults);
    c.defaults_file_ = f;
  }
  c.lazy_ = std::make_shared<Lazy>();
  return c;
}

// Every edition: load()'s own, or (open()) read once under the lock; the caller holds it.
const std::vector<Edition>& EditionCatalog::all() const {
  if (!lazy_) return editions_;
  return lazy_->all.get([this] { return load(dir_).editions_; });
}

const std::vector<Edition>& EditionCatalog::editions() const {
  if (!lazy_) return editions_;
  const std::lock_guard<std::mutex> lock(lazy_->mutex);
  return all();
}

std::filesystem::path EditionCatalog::default_directory() {
  return resolve_data_directory(DataKind::editions).path;
}

std::vector<std::string> EditionCatalog::ids() const {
  std::vector<std::string> out;
  for (const auto& e : editions()) out.push_back(e.id);
  return out;
}

const Edition* EditionCatalog::find(const std::string& id) const {
  if (!lazy_) {
    for (const auto& e : editions_)
      if (e.id == id) return &e;
    return nullptr;
  }
  Lazy& z = *lazy_;
  const std::lock_guard<std::mutex> lock(z.mutex);
  for (const auto& e : z.single)
    if (e.id == id) return &e;
  if (!z.all.attempted() && valid_id(id)) {
    // The usual case: provisions/<id>.yaml holds edition <id>; only that file is read.
    const std::filesystem::path f = dir_ / (id + ".yaml");
    std::error_code ec;
    if (std::filesystem::is_regular_file(f, ec)) {
      Edition e = load_edition(f);  // a malformed file is its own located error
      if (e.id == id) return &z.single.emplace_back(std::move(e));
    }
  }
  for (const auto& e : all())
    if (e.id == id) return &e;
  return nullptr;
}

const Edition& EditionCatalog::at(const std::string& id) const {
  if (const Edition* e = find(id)) return *e;
  std::string list;
  std::vector<std::string> ids;
  for (const auto& e : editions()) {
    list += (list.empty() ? "" : ", ") + e.id;
    ids.push_back(e.id);
  }
  // A typo gets the nearest ids, by the rule the CLI uses for commands and options.
  const auto near = nearest_names(id, ids);
  throw Error(join({"unknown edition '", id, "' (", near.empty() ? "" : "did you mean " + or_list(near) + "? ",
                    "known: ", list.empty() ? "none" : list, "; directory ", dir_.string(), ")"}));
}

}  // namespace runsafe

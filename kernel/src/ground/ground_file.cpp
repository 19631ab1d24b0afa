// Reading ground-class data: one class file (schema runsafe-ground-class/1) and a directory's
// index.yaml, through the strict YAML loader (unknown keys are errors, every error names file,
// line and field), with the plausibility bounds of a target spectrum. The catalog that uses
// these readers is ground.cpp.
#include "runsafe/ground.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "../strict_yaml.hpp"
#include "ground_file_internal.hpp"
#include "../yaml_reader.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/units.hpp"

namespace runsafe {

using detail::YamlNode;  // the light tree (plugins/common/strict_tree.hpp)

// Reads <dir>/index.yaml (schema runsafe-ground-index/1) if present: the classes and levels the
// standard defines that the directory does not contain, each with its reason.
void load_index(const std::filesystem::path& dir, std::vector<NotShipped>& classes,
                std::vector<NotShipped>& levels) {
  const auto file = dir / kIndexFile;
  if (!std::filesystem::is_regular_file(file)) return;
  const std::string name = file.string();
  const YamlNode root = detail::load_yaml_tree(file);  // the one strict loader
  const detail::YamlReader r(name);
  r.keys(root, "", {"schema", "standard", "not_shipped"}, {"schema", "not_shipped"});
  if (r.str(root["schema"], "schema") != "runsafe-ground-index/1")
    r.fail(root["schema"], "schema", "must be 'runsafe-ground-index/1'");
  const YamlNode ns = root["not_shipped"];
  r.keys(ns, "not_shipped", {"classes", "levels"}, {});
  auto list = [&](const char* key, std::vector<NotShipped>& out) {
    const YamlNode l = ns[key];
    if (!l) return;
    const std::string where = fmt::format("not_shipped.{}", key);
    if (!l.IsSequence()) r.fail(l, where, "must be a list");
    for (std::size_t i = 0; i < l.size(); ++i) {
      const std::string w = fmt::format("{}[{}]", where, i);
      r.keys(l[i], w, {"id", "name", "reason"}, {"id", "name", "reason"});
      out.push_back({r.str(l[i]["id"], w + ".id"), r.str(l[i]["name"], w + ".name"),
                     r.str(l[i]["reason"], w + ".reason")});
    }
  };
  list("classes", classes);
  list("levels", levels);
}

namespace {

// Walks one YAML file, producing "file:line: context: message" errors.
class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YamlNode& at, const std::string& ctx,
                         const std::string& what) const {
    const YAML::Mark m = at.Mark();
    const std::size_t line = m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0;
    throw InputError(file_.string(), line, ctx.empty() ? what : fmt::format("{}: {}", ctx, what));
  }

  // Checks that `map` is a map whose keys are all in `allowed`.
  void keys(const YamlNode& map, const std::string& ctx,
            const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, ctx, "expected a mapping (key: value lines)");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, ctx, fmt::format("unknown key '{}' (allowed: {})", k, list));
      }
    }
  }

  YamlNode required(const YamlNode& map, const std::string& key, const std::string& ctx) const {
    const YamlNode n = map[key];
    if (!n) fail(map, ctx, fmt::format("missing required field '{}'", key));
    return n;
  }

  std::string text(const YamlNode& map, const std::string& key, const std::string& ctx,
                   bool is_required = true) const {
    const YamlNode n = map[key];
    if (!n) {
      if (is_required) fail(map, ctx, fmt::format("missing required field '{}'", key));
      return {};
    }
    if (!n.IsScalar()) fail(n, ctx, fmt::format("'{}' must be a text value", key));
    const std::string s = n.as<std::string>();
    if (is_required && s.empty()) fail(n, ctx, fmt::format("'{}' must not be empty", key));
    return s;
  }

  // A number; `what` describes the expectation ("a positive number in gal").
  double number(const YamlNode& n, const std::string& key, const std::string& ctx,
                const std::string& what, bool positive) const {
    const std::string s = n.IsScalar() ? n.as<std::string>() : std::string("<not a scalar>");
    double v = 0.0;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    const auto r = std::from_chars(b, e, v);
    const bool ok = n.IsScalar() && r.ec == std::errc() && r.ptr == e && std::isfinite(v) &&
                    (!positive || v > 0.0);
    if (!ok) fail(n, ctx, fmt::format("'{}' must be {}, got \"{}\"", key, what, s));
    return v;
  }

  double number(const YamlNode& map, const std::string& key, const std::string& ctx,
                const std::string& what, bool positive, bool) const {
    return number(required(map, key, ctx), key, ctx, what, positive);
  }

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

PowerLaw read_power_law(const Reader& r, const YamlNode& n, const std::string& key,
                        const std::string& ctx, const std::string& unit) {
  const std::string c = fmt::format("{}: '{}'", ctx, key);
  r.keys(n, c, {"coefficient", "exponent"});
  PowerLaw p;
  p.coefficient = r.number(n, "coefficient", c,
                           fmt::format("a positive number in {}·s^-exponent", unit), true, true);
  p.exponent = r.number(n, "exponent", c, "a number", false, true);
  return p;
}

TargetSpectrum read_spectrum(const Reader& r, const YamlNode& n, const std::string& ctx,
                             GroundLevel& lvl) {
  r.keys(n, ctx,
         {"damping", "unit", "rising", "tb", "plateau", "tc", "falling", "sources",
          "discontinuity_reason", "note"});
  TargetSpectrum s;
  s.damping = r.number(n, "damping", ctx, "the damping ratio 0.05 (the shipped spectra are 5 %)",
                       true, true);
  if (std::abs(s.damping - 0.05) > 1e-12)
    r.fail(n["damping"], ctx,
           fmt::format("'damping' must be 0.05 (target spectra are defined for "
                       "5 % damping), got \"{}\"",
                       n["damping"].as<std::string>()));
  const YamlNode un = r.required(n, "unit", ctx);
  s.unit = r.text(n, "unit", ctx);
  try {
    s.unit_to_mps2 = to_mps2(parse_accel_unit(s.unit));
  } catch (const Error&) {
    r.fail(un, ctx, fmt::format("'unit' must be gal, m/s2 or g, got \"{}\"", s.unit));
  }
  const std::string in_unit = fmt::format("a positive number in {}", s.unit);
  if (n["rising"]) {
    s.rising = read_power_law(r, n["rising"], "rising", ctx, s.unit);
    s.tb = r.number(n, "tb", ctx, "a positive period in s (corner rising -> plateau)", true, true);
  } else if (n["tb"]) {
    r.fail(n["tb"], ctx,
           "'tb' given without a 'rising' branch (omit both for a plateau from T = 0)");
  }
  s.plateau = r.number(n, "plateau", ctx, in_unit, true, true);
  s.tc = r.number(n, "tc", ctx, "a positive period in s (corner plateau -> falling)", true, true);
  // Plausible ranges (docs/security.md, "Plausibility bounds"): the shipped plateaus are
  // 200-2200 gal and the corners 0.15-1.4 s; a factor-100 unit slip leaves these bands.
  {
    const double plateau_gal = s.plateau * s.unit_to_mps2 * 100.0;
    if (!(plateau_gal >= 20.0 && plateau_gal <= 10000.0))
      r.fail(n["plateau"], ctx,
             fmt::format("'plateau' = {} {} ({:.6g} gal) is outside the plausible range [20, 10000] gal of a "
                         "design spectrum's plateau (the shipped ones are 200-2200 gal; a unit slip?)",
                         s.plateau, s.unit, plateau_gal));
    for (const auto& [key, v] : {std::pair{"tb", s.tb}, std::pair{"tc", s.tc}})
      if (n[key] && !(v >= 0.01 && v <= 10.0))
        r.fail(n[key], ctx,
               fmt::format("'{}' = {} s is outside the plausible range [0.01, 10] s of a spectrum corner period "
                           "(the shipped ones are 0.15-1.4 s)",
                           key, v));
  }
  if (s.rising && !(s.tc > s.tb))
    r.fail(n["tc"], ctx, fmt::format("'tc' ({} s) must be greater than 'tb' ({} s)", s.tc, s.tb));
  s.falling = read_power_law(r, r.required(n, "falling", ctx), "falling", ctx, s.unit);
  // Plausible power laws (docs/security.md, "Plausibility bounds"): a design spectrum rises from
  // its PGA to the plateau (exponent > 0; the shipped 0.44 and 0.65) and falls between constant
  // spectral velocity (T^-1) and constant displacement (T^-2) (the shipped -1 and -1.137); the
  // branch at its corner is an acceleration of a plateau's size. An exponent's slip (0.44 → 44,
  // a lost sign) or a coefficient in the wrong unit leaves these bands even where a
  // discontinuity_reason lets the branches jump at the corners.
  const auto branch_check = [&](const char* key, const PowerLaw& law, double lo, double hi, double corner,
                                const char* corner_name) {
    const YamlNode b = n[key];
    if (!(law.exponent >= lo && law.exponent <= hi))
      r.fail(b["exponent"], ctx + ": '" + key + "'",
             fmt::format("'exponent' = {} is outside the plausible range [{}, {}] of a design spectrum's {} branch "
                         "(the shipped ones are {})",
                         law.exponent, lo, hi, key, std::string(key) == "rising" ? "0.44-0.65" : "-1.137 to -1"));
    const double at_gal = law.at(corner) * s.unit_to_mps2 * 100.0;
    if (!(at_gal >= 20.0 && at_gal <= 10000.0))
      r.fail(b["coefficient"], ctx + ": '" + key + "'",
             fmt::format("'coefficient' = {} gives {:.6g} gal at {} = {} s, outside the plausible range [20, 10000] "
                         "gal of a design spectrum (the plateau's range; a unit slip?)",
                         law.coefficient, at_gal, corner_name, corner));
  };
  if (s.rising) branch_check("rising", *s.rising, 0.1, 2.0, s.tb, "tb");
  branch_check("falling", s.falling, -3.0, -0.3, s.tc, "tc");
  if (n["discontinuity_reason"]) s.discontinuity_reason = r.text(n, "discontinuity_reason", ctx);

  // Every coefficient present needs a source.
  const YamlNode src = r.required(n, "sources", ctx);
  const std::string sctx = ctx + ": sources";
  r.keys(src, sctx, {"rising", "tb", "plateau", "tc", "falling"});
  std::vector<std::string> need = {"plateau", "tc", "falling"};
  if (s.rising) need.insert(need.begin(), {"rising", "tb"});
  for (const auto& k : need) lvl.coefficient_sources.emplace_back(k, r.text(src, k, sctx));
  for (const auto& kv : src) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(need.begin(), need.end(), k) == need.end())
      r.fail(kv.first, sctx,
             fmt::format("source given for '{}', which the spectrum does not have", k));
  }
  if (n["note"]) lvl.coefficient_sources.emplace_back("note", r.text(n, "note", ctx));

  const double jump = s.max_corner_jump();
  if (jump > 0.005 && s.discontinuity_reason.empty())
    r.fail(n, ctx,
           fmt::format("the spectrum jumps by {:.2f} % at a corner period (more than 0.5 %); "
                       "fix the corner periods or explain with 'discontinuity_reason'",
                       100.0 * jump));
  return s;
}

DataStatus read_status(const Reader& r, const YamlNode& n, const std::string& ctx) {
  const std::string s = r.text(n, "status", ctx);
  const auto ds = parse_data_status(s);
  if (!ds)
    r.fail(n["status"], ctx, fmt::format("'status' must be one of {}, got \"{}\"", data_status_names(), s));
  return *ds;
}

bool is_hex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

GroundLevel read_level(const Reader& r, const YamlNode& n, const std::string& class_ctx,
                       DataStatus class_status) {
  GroundLevel lvl;
  lvl.status = class_status;
  if (!n.IsMap()) r.fail(n, class_ctx, "each entry of 'levels' must be a mapping");
  lvl.id = r.text(n, "id", class_ctx + ": level");
  const std::string ctx = fmt::format("level {}", lvl.id);
  r.keys(n, ctx, {"id", "description", "source", "status", "spectrum", "motions", "generated_by", "seed"});
  if (n["status"]) lvl.status = read_status(r, n, ctx);
  lvl.description = r.text(n, "description", ctx);
  lvl.source = r.text(n, "source", ctx);
  lvl.target = read_spectrum(r, r.required(n, "spectrum", ctx), ctx, lvl);
  if (n["generated_by"]) lvl.generated_by = r.text(n, "generated_by", ctx);
  if (n["seed"]) {
    const double s = r.number(n["seed"], "seed", ctx, "a non-negative whole number", false);
    if (s < 0 || s != std::floor(s) || s > 9.0e15)
      r.fail(n["seed"], ctx,
             fmt::format("'seed' must be a non-negative whole number, got \"{}\"",
                         n["seed"].as<std::string>()));
    lvl.seed = static_cast<std::uint64_t>(s);
  }
  const YamlNode ms = r.required(n, "motions", ctx);
  if (!ms.IsSequence()) r.fail(ms, ctx, "'motions' must be a list (possibly empty: [])");
  std::set<std::string> labels;
  const std::filesystem::path base = r.file().parent_path();
  for (const auto& m : ms) {
    const std::string mctx = ctx + ": motion";
    if (!m.IsMap()) r.fail(m, mctx, "each motion must be a mapping {label, file, sha256}");
    r.keys(m, mctx, {"label", "file", "sha256"});
    DesignMotionRef d;
    d.label = r.text(m, "label", mctx);
    const std::string lctx = fmt::format("{} {}", mctx, d.label);
    if (!labels.insert(d.label).second) r.fail(m["label"], lctx, "duplicate motion label");
    const std::string rel = r.text(m, "file", lctx);
    try {  // below the class file's directory, a regular file (no ../, absolute or symlink escape)
      d.file = resolve_confined(base, rel);
    } catch (const Error& x) {
      r.fail(m["file"], lctx, fmt::format("motion file {}", x.what()));
    }
    d.sha256 = r.text(m, "sha256", lctx);
    if (!is_hex64(d.sha256))
      r.fail(m["sha256"], lctx,
             fmt::format("'sha256' must be 64 lower-case hex digits, got \"{}\"", d.sha256));
    lvl.motions.push_back(std::move(d));  // a regular file: resolve_confined checked it
  }
  return lvl;
}

}  // namespace

// One class file. `index_levels`: the levels of its directory's index.yaml when the caller has
// read it already (the catalog reads it once, not once per class).
GroundClass load_class(const std::filesystem::path& file, const std::vector<NotShipped>* index_levels) {
  YamlNode root;
  std::string file_sha256;  // one read per file: the hash is of the text parsed
  root = detail::load_yaml_tree(file, &file_sha256);  // duplicates, aliases, complex keys, size: refused
  Reader r(file);
  const std::string stem = file.stem().string();
  try {
    if (!root.IsMap())
      r.fail(root, "", "expected a ground-class mapping (see docs/ground-classes.md)");
    r.keys(root, "",
           {"schema", "id", "name", "description", "standard", "source", "status", "levels"});
    const std::string schema = r.text(root, "schema", "");
    if (schema != "runsafe-ground-class/1")
      r.fail(root["schema"], "",
             fmt::format("'schema' must be runsafe-ground-class/1, got \"{}\"", schema));
    GroundClass g;
    g.id = r.text(root, "id", "");
    if (g.id != stem)
      r.fail(root["id"], "",
             fmt::format("'id' is \"{}\" but the file is named {}.yaml (they must agree)", g.id,
                         stem));
    const std::string ctx = "class " + g.id;
    g.name = r.text(root, "name", ctx);
    g.description = r.text(root, "description", ctx);
    g.standard = r.text(root, "standard", ctx);
    g.source = r.text(root, "source", ctx);
    g.status = read_status(r, root, ctx);
    const YamlNode lv = r.required(root, "levels", ctx);
    if (!lv.IsSequence() || lv.size() == 0) r.fail(lv, ctx, "'levels' must be a non-empty list");
    std::set<std::string> ids;
    const ConfineRootsOnce roots_once;  // the file's directory resolved once for all its motions
    for (const auto& l : lv) {
      GroundLevel lvl = read_level(r, l, ctx, g.status);
      if (lvl.id == "L2") r.fail(l["id"], ctx, "level id 'L2' is ambiguous: write L2-I or L2-II");
      if (!ids.insert(lvl.id).second)
        r.fail(l["id"], ctx, fmt::format("duplicate level '{}'", lvl.id));
      g.levels.push_back(std::move(lvl));
    }
    g.file = std::filesystem::absolute(file);
    g.file_sha256 = std::move(file_sha256);
    if (index_levels) {
      g.levels_not_shipped = *index_levels;
    } else {
      std::vector<NotShipped> classes_unused;
      load_index(file.parent_path().empty() ? "." : file.parent_path(), classes_unused,
                 g.levels_not_shipped);
    }
    return g;
  } catch (const YAML::Exception& e) {  // e.g. a conversion yaml-cpp refuses
    throw InputError(file.string(),
                     e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, e.msg);
  }
}

}  // namespace runsafe

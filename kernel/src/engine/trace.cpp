// Trace JSON (schema runsafe-trace/1): deterministic writer and strict reader.
#include "runsafe/trace.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "runsafe/error.hpp"
#include "runsafe/strict_json.hpp"

namespace runsafe {

namespace {

using OJ = nlohmann::ordered_json;

// Non-finite numbers have no JSON form; they never occur in a well-formed trace, but if one
// does it is written as null and reported on reading.
OJ number(double v) { return std::isfinite(v) ? OJ(v) : OJ(nullptr); }

OJ quantities(const std::vector<TraceQuantity>& qs) {
  OJ a = OJ::array();
  for (const auto& q : qs) a.push_back(OJ{{"name", q.name}, {"value", number(q.value)}, {"unit", q.unit}});
  return a;
}

OJ request_obj(const TraceRequest& r) {
  OJ j{{"edition", r.edition}, {"ground_class", r.ground_class}, {"level", r.level},
       {"teq_s", number(r.teq_s)}, {"user_motion", r.user_motion}};
  if (r.user_motion) {
    j["motion"] = OJ{{"source", r.motion_source},
                     {"file_sha256", r.motion_file_sha256},
                     {"samples_sha256", r.motion_samples_sha256},
                     {"dt_s", number(r.motion_dt)},
                     {"samples", r.motion_samples}};
    // Only for a set of motions / a rule that is not the edition's: a one-motion trace (and its
    // request hash) stays what it was before sets existed.
    if (!r.more_motions.empty()) {
      OJ more = OJ::array();
      for (const auto& m : r.more_motions)
        more.push_back(OJ{{"source", m.source},
                          {"file_sha256", m.file_sha256},
                          {"samples_sha256", m.samples_sha256},
                          {"dt_s", number(m.dt)},
                          {"samples", m.samples}});
      j["more_motions"] = more;
    }
    if (!r.combination.empty()) j["combination"] = r.combination;
  }
  if (r.strict) j["strict"] = true;
  return j;
}

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw Error("trace: missing field '" + (where.empty() ? std::string(key) : where + "." + key) + "'");
  return j.at(key);
}
std::string str(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = field(j, key, where);
  if (!v.is_string()) throw Error("trace: field '" + where + "." + key + "' must be a string");
  return v.get<std::string>();
}
double num(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = field(j, key, where);
  if (!v.is_number()) throw Error("trace: field '" + where + "." + key + "' must be a number");
  return v.get<double>();
}
std::vector<TraceQuantity> read_quantities(const nlohmann::json& a, const std::string& where) {
  if (!a.is_array()) throw Error("trace: field '" + where + "' must be a list");
  std::vector<TraceQuantity> out;
  for (const auto& q : a) out.push_back({str(q, "name", where), num(q, "value", where), str(q, "unit", where)});
  return out;
}
std::vector<std::string> strings(const nlohmann::json& a, const std::string& where) {
  if (!a.is_array()) throw Error("trace: field '" + where + "' must be a list");
  std::vector<std::string> out;
  for (const auto& s : a) {
    if (!s.is_string()) throw Error("trace: field '" + where + "' must hold strings");
    out.push_back(s.get<std::string>());
  }
  return out;
}

// A whole number of samples, range-checked before the cast (a huge or negative double would be
// undefined behaviour).
std::size_t sample_count(const nlohmann::json& m, const std::string& where) {
  const double samples = num(m, "samples", where);
  if (!(samples >= 0.0 && samples <= 1e15 && samples == std::floor(samples)))
    throw Error("trace: field '" + where + ".samples' must be a whole number of samples");
  return static_cast<std::size_t>(samples);
}

}  // namespace

std::string request_json(const TraceRequest& request) { return request_obj(request).dump(); }

std::string to_json(const Trace& t) {
  OJ j;
  j["schema"] = t.schema;
  j["engine_version"] = t.engine_version;
  j["request"] = request_obj(t.request);
  j["request_sha256"] = t.request_sha256;
  j["verdict"] = OJ{{"status", t.status},   {"index", t.index},
                    {"response", number(t.response)}, {"limit", number(t.limit)},
                    {"unit", t.unit},       {"utilisation", number(t.utilisation)},
                    {"margin", number(t.margin)},     {"message", t.message},
                    {"indicative", t.indicative},     {"indicative_reasons", t.indicative_reasons}};
  if (!t.warnings.empty()) j["verdict"]["warnings"] = t.warnings;
  j["data_status"] = OJ{{"edition", t.edition_status},
                        {"edition_levels", t.edition_levels},
                        {"ground_class", t.ground_status}};
  j["edition"] = OJ{{"id", t.request.edition}, {"title", t.edition_title}};
  // Only when the edition names its vehicle: every other trace is byte-identical to before.
  if (!t.edition_vehicle.empty()) j["edition"]["vehicle"] = t.edition_vehicle;
  j["edition"]["sha256"] = t.edition_sha256;
  j["edition"]["combination"] = t.combination;
  j["edition"]["si_definition"] = t.si_definition;
  j["plugin"] = OJ{{"name", t.plugin.name},       {"version", t.plugin.version},
                   {"kind", t.plugin.kind},       {"index", t.plugin.index},
                   {"abi_version", t.plugin.abi_version}, {"abi_tag", t.plugin.abi_tag},
                   {"builtin", t.plugin.builtin}, {"file", t.plugin.file},
                   {"sha256", t.plugin.sha256}};
  OJ files = OJ::array();
  for (const auto& f : t.data_files) files.push_back(OJ{{"role", f.role}, {"name", f.name}, {"sha256", f.sha256}});
  j["data_files"] = files;
  OJ steps = OJ::array();
  for (const auto& s : t.steps)
    steps.push_back(OJ{{"id", s.id},
                       {"clause", s.clause},
                       {"description", s.description},
                       {"inputs", quantities(s.inputs)},
                       {"outputs", quantities(s.outputs)},
                       {"warnings", s.warnings}});
  j["steps"] = steps;
  OJ motions = OJ::array();
  for (const auto& m : t.motions)
    motions.push_back(OJ{{"label", m.label}, {"file", m.file}, {"sha256", m.sha256},
                         {"response", number(m.response)}, {"unit", m.unit},
                         {"pga_gal", number(m.pga_gal)}, {"dt_s", number(m.dt_s)},
                         {"duration_s", number(m.duration_s)}, {"samples", m.samples},
                         {"input_unit", m.input_unit}, {"unit_origin", m.unit_origin}});
  j["motions"] = motions;
  j["assumptions"] = t.assumptions;
  return j.dump(2) + "\n";
}

Trace trace_from_json(const std::string& text) {
  // Strict: a repeated key ("status":"pass","status":"fail") is refused with its position, and
  // the depth is bounded before anything is built (issue 23, N9).
  const nlohmann::json j = parse_json_strict(text, "trace");
  Trace t;
  t.schema = str(j, "schema", "");
  if (t.schema != kTraceSchema)
    throw Error("trace: schema '" + t.schema + "' is not supported (expected " + kTraceSchema + ")");
  t.engine_version = str(j, "engine_version", "");
  const auto& r = field(j, "request", "");
  t.request.edition = str(r, "edition", "request");
  t.request.ground_class = str(r, "ground_class", "request");
  t.request.level = str(r, "level", "request");
  t.request.teq_s = num(r, "teq_s", "request");
  const auto& um = field(r, "user_motion", "request");
  if (!um.is_boolean()) throw Error("trace: field 'request.user_motion' must be true or false");
  t.request.user_motion = um.get<bool>();
  if (t.request.user_motion) {
    const auto& m = field(r, "motion", "request");
    t.request.motion_source = str(m, "source", "request.motion");
    t.request.motion_file_sha256 = str(m, "file_sha256", "request.motion");
    t.request.motion_samples_sha256 = str(m, "samples_sha256", "request.motion");
    t.request.motion_dt = num(m, "dt_s", "request.motion");
    t.request.motion_samples = sample_count(m, "request.motion");
    if (r.contains("more_motions")) {
      const auto& more = r.at("more_motions");
      if (!more.is_array() || more.empty())
        throw Error("trace: field 'request.more_motions' must be a non-empty list");
      for (std::size_t i = 0; i < more.size(); ++i) {
        const std::string where = "request.more_motions[" + std::to_string(i) + "]";
        const auto& x = more[i];
        t.request.more_motions.push_back({str(x, "source", where), str(x, "file_sha256", where),
                                          str(x, "samples_sha256", where), num(x, "dt_s", where),
                                          sample_count(x, where)});
      }
    }
    if (r.contains("combination")) {
      t.request.combination = str(r, "combination", "request");
      if (t.request.combination != "max" && t.request.combination != "mean")
        throw Error("trace: field 'request.combination' must be \"max\" or \"mean\", got \"" +
                    t.request.combination + "\"");
    }
  }
  if (r.contains("strict")) {
    const auto& s = r.at("strict");
    if (!s.is_boolean()) throw Error("trace: field 'request.strict' must be true or false");
    t.request.strict = s.get<bool>();
  }
  t.request_sha256 = str(j, "request_sha256", "");
  const auto& v = field(j, "verdict", "");
  t.status = str(v, "status", "verdict");
  t.index = str(v, "index", "verdict");
  t.unit = str(v, "unit", "verdict");
  t.message = str(v, "message", "verdict");
  auto opt_num = [&](const char* k) {
    const auto& x = field(v, k, "verdict");
    if (x.is_null()) return 0.0;
    if (!x.is_number()) throw Error(std::string("trace: field 'verdict.") + k + "' must be a number");
    return x.get<double>();
  };
  t.response = opt_num("response");
  t.limit = opt_num("limit");
  t.utilisation = opt_num("utilisation");
  t.margin = opt_num("margin");
  // Data status: absent in traces written before it existed (they read as "not indicative", and
  // verify then reports the difference against the replay).
  if (v.contains("indicative")) {
    const auto& ind = v.at("indicative");
    if (!ind.is_boolean()) throw Error("trace: field 'verdict.indicative' must be true or false");
    t.indicative = ind.get<bool>();
    t.indicative_reasons = strings(field(v, "indicative_reasons", "verdict"), "verdict.indicative_reasons");
  }
  if (v.contains("warnings")) t.warnings = strings(v.at("warnings"), "verdict.warnings");
  if (j.contains("data_status")) {
    const auto& ds = j.at("data_status");
    t.edition_status = str(ds, "edition", "data_status");
    t.edition_levels = strings(field(ds, "edition_levels", "data_status"), "data_status.edition_levels");
    t.ground_status = str(ds, "ground_class", "data_status");
  }
  const auto& e = field(j, "edition", "");
  t.edition_title = str(e, "title", "edition");
  // Absent in traces written before it existed (and for editions that name no vehicle).
  if (e.contains("vehicle")) {
    t.edition_vehicle = str(e, "vehicle", "edition");
    if (t.edition_vehicle.empty()) throw Error("trace: field 'edition.vehicle' is empty (it is written only when set)");
  }
  t.edition_sha256 = str(e, "sha256", "edition");
  t.combination = str(e, "combination", "edition");
  t.si_definition = str(e, "si_definition", "edition");
  const auto& p = field(j, "plugin", "");
  t.plugin.name = str(p, "name", "plugin");
  t.plugin.version = str(p, "version", "plugin");
  t.plugin.kind = str(p, "kind", "plugin");
  t.plugin.index = str(p, "index", "plugin");
  const double abi = num(p, "abi_version", "plugin");
  if (!(abi >= 0.0 && abi <= 4294967295.0 && abi == std::floor(abi)))
    throw Error("trace: field 'plugin.abi_version' must be a whole number");
  t.plugin.abi_version = static_cast<unsigned>(abi);
  t.plugin.abi_tag = str(p, "abi_tag", "plugin");
  t.plugin.builtin = field(p, "builtin", "plugin").get<bool>();
  t.plugin.file = str(p, "file", "plugin");
  t.plugin.sha256 = str(p, "sha256", "plugin");
  for (const auto& f : field(j, "data_files", ""))
    t.data_files.push_back({str(f, "role", "data_files"), str(f, "name", "data_files"),
                            str(f, "sha256", "data_files")});
  for (const auto& s : field(j, "steps", "")) {
    TraceStep st;
    st.id = str(s, "id", "steps");
    st.clause = str(s, "clause", "steps");
    st.description = str(s, "description", "steps");
    st.inputs = read_quantities(field(s, "inputs", "steps"), "steps.inputs");
    st.outputs = read_quantities(field(s, "outputs", "steps"), "steps.outputs");
    st.warnings = strings(field(s, "warnings", "steps"), "steps.warnings");
    t.steps.push_back(std::move(st));
  }
  for (const auto& m : field(j, "motions", "")) {
    TraceMotion tm;
    tm.label = str(m, "label", "motions");
    tm.file = str(m, "file", "motions");
    tm.sha256 = str(m, "sha256", "motions");
    tm.response = num(m, "response", "motions");
    tm.unit = str(m, "unit", "motions");
    // The record description was added without a schema change: all of it or none of it.
    if (m.is_object() && m.contains("samples")) {
      tm.pga_gal = num(m, "pga_gal", "motions");
      tm.dt_s = num(m, "dt_s", "motions");
      tm.duration_s = num(m, "duration_s", "motions");
      const double n = num(m, "samples", "motions");
      if (!(n >= 0.0 && n <= 9007199254740992.0 && n == std::floor(n)))
        throw Error("trace: field 'motions.samples' must be a whole number");
      tm.samples = static_cast<std::size_t>(n);
      tm.input_unit = str(m, "input_unit", "motions");
      tm.unit_origin = str(m, "unit_origin", "motions");
    }
    t.motions.push_back(std::move(tm));
  }
  t.assumptions = strings(field(j, "assumptions", ""), "assumptions");
  return t;
}

}  // namespace runsafe

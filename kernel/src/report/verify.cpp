// Replay of a trace: recompute with the installed data and plugins, then compare field by field
// (numbers bit for bit, hashes and texts exactly).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <map>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/report.hpp"

namespace runsafe {

std::string TraceDifference::describe(bool detail) const {
  std::string s = fmt::format("{}: recorded {} → now {}", field, recorded, now);
  if (!numeric || !std::isfinite(recorded_value) || !std::isfinite(now_value)) return s;
  if (recorded_value != 0.0)
    s += fmt::format(" ({:+.4g} %)", 100.0 * (now_value - recorded_value) / std::fabs(recorded_value));
  if (detail) {
    s += fmt::format("; difference {:.6g}", now_value - recorded_value);
    const auto ia = std::bit_cast<std::int64_t>(recorded_value), ib = std::bit_cast<std::int64_t>(now_value);
    if ((ia < 0) == (ib < 0)) s += fmt::format("; {} units in the last place apart", ib > ia ? ib - ia : ia - ib);
    s += fmt::format("; bits {:016x} → {:016x}", std::bit_cast<std::uint64_t>(recorded_value),
                     std::bit_cast<std::uint64_t>(now_value));
  }
  return s;
}

namespace {

constexpr const char* kAbsent = "(absent)";

std::string num_text(double v) { return fmt::format("{}", v); }

struct Differ {
  std::vector<TraceDifference> out;

  void text(const std::string& kind, const std::string& field, const std::string& a, const std::string& b) {
    if (a != b) out.push_back({kind, field, a.empty() ? "\"\"" : a, b.empty() ? "\"\"" : b});
  }
  // Bit-for-bit: 0.1 + 0.2 vs 0.3 is a difference; so is −0 vs +0 (a changed computation).
  void number(const std::string& kind, const std::string& field, double a, double b) {
    if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) return;
    TraceDifference d{kind, field, num_text(a), num_text(b)};
    d.numeric = true;
    d.recorded_value = a;
    d.now_value = b;
    out.push_back(std::move(d));
  }
  void quantities(const std::string& kind, const std::string& where, const std::vector<TraceQuantity>& a,
                  const std::vector<TraceQuantity>& b) {
    const std::size_t n = std::max(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (i >= a.size()) {
        out.push_back({kind, fmt::format("{} {}", where, b[i].name), kAbsent,
                       fmt::format("{} {}", num_text(b[i].value), b[i].unit)});
        continue;
      }
      if (i >= b.size()) {
        out.push_back({kind, fmt::format("{} {}", where, a[i].name),
                       fmt::format("{} {}", num_text(a[i].value), a[i].unit), kAbsent});
        continue;
      }
      const std::string f = fmt::format("{} {}", where, a[i].name);
      text(kind, fmt::format("{}[{}] name", where, i), a[i].name, b[i].name);
      text(kind, f + " unit", a[i].unit, b[i].unit);
      number("value", f, a[i].value, b[i].value);
    }
  }
  void strings(const std::string& kind, const std::string& where, const std::vector<std::string>& a,
               const std::vector<std::string>& b) {
    const std::size_t n = std::max(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
      text(kind, fmt::format("{}[{}]", where, i), i < a.size() ? a[i] : kAbsent, i < b.size() ? b[i] : kAbsent);
  }
};

}  // namespace

std::vector<TraceDifference> compare_traces(const Trace& a, const Trace& b) {
  Differ d;
  // The recorded trace must be consistent with itself (an edited request changes its hash).
  const std::string own = sha256_hex(request_json(a.request));
  if (own != a.request_sha256)
    d.out.push_back({"trace", "request_sha256 (hash of the recorded request)", a.request_sha256, own});
  d.text("trace", "schema", a.schema, b.schema);
  d.text("engine", "engine_version", a.engine_version, b.engine_version);

  const auto& ra = a.request;
  const auto& rb = b.request;
  d.text("request", "edition", ra.edition, rb.edition);
  d.text("request", "ground_class", ra.ground_class, rb.ground_class);
  d.text("request", "level", ra.level, rb.level);
  d.number("request", "teq_s", ra.teq_s, rb.teq_s);
  d.text("request", "user_motion", ra.user_motion ? "true" : "false", rb.user_motion ? "true" : "false");
  d.text("request", "motion_source", ra.motion_source, rb.motion_source);
  d.text("request", "motion_file_sha256", ra.motion_file_sha256, rb.motion_file_sha256);
  d.text("request", "motion_samples_sha256", ra.motion_samples_sha256, rb.motion_samples_sha256);
  d.number("request", "motion_dt", ra.motion_dt, rb.motion_dt);
  d.text("request", "motion_samples", std::to_string(ra.motion_samples), std::to_string(rb.motion_samples));
  d.text("request", "motions in the set", std::to_string(ra.more_motions.size() + (ra.user_motion ? 1 : 0)),
         std::to_string(rb.more_motions.size() + (rb.user_motion ? 1 : 0)));
  for (std::size_t i = 0; i < std::min(ra.more_motions.size(), rb.more_motions.size()); ++i) {
    const auto& x = ra.more_motions[i];
    const auto& y = rb.more_motions[i];
    const std::string f = fmt::format("more_motions[{}] ", i);
    d.text("request", f + "source", x.source, y.source);
    d.text("request", f + "file_sha256", x.file_sha256, y.file_sha256);
    d.text("request", f + "samples_sha256", x.samples_sha256, y.samples_sha256);
    d.number("request", f + "dt", x.dt, y.dt);
    d.text("request", f + "samples", std::to_string(x.samples), std::to_string(y.samples));
  }
  d.text("request", "combination (of the user motions)", ra.combination, rb.combination);
  d.text("request", "request_sha256", a.request_sha256, b.request_sha256);

  d.text("edition", "edition_title", a.edition_title, b.edition_title);
  // A trace written before edition.vehicle existed has none. The field restates the edition
  // file's basis.vehicle, so when that file is byte-identical (same SHA-256) the replay's value
  // is the one the recorded run had: not a difference. Any other absence or change is one.
  const bool predates_vehicle = a.edition_vehicle.empty() && a.edition_sha256 == b.edition_sha256;
  if (!predates_vehicle) d.text("edition", "edition vehicle (basis.vehicle)", a.edition_vehicle, b.edition_vehicle);
  d.text("edition", "edition_sha256 (edition file changed)", a.edition_sha256, b.edition_sha256);
  d.text("edition", "combination", a.combination, b.combination);
  d.text("edition", "si_definition", a.si_definition, b.si_definition);

  const auto& pa = a.plugin;
  const auto& pb = b.plugin;
  d.text("plugin", "name", pa.name, pb.name);
  d.text("plugin", fmt::format("{} version", pa.name), pa.version, pb.version);
  d.text("plugin", fmt::format("{} kind", pa.name), pa.kind, pb.kind);
  d.text("plugin", fmt::format("{} index", pa.name), pa.index, pb.index);
  d.text("plugin", fmt::format("{} abi_version", pa.name), std::to_string(pa.abi_version),
         std::to_string(pb.abi_version));
  d.text("plugin", fmt::format("{} abi_tag", pa.name), pa.abi_tag, pb.abi_tag);
  d.text("plugin", fmt::format("{} builtin", pa.name), pa.builtin ? "true" : "false", pb.builtin ? "true" : "false");
  d.text("plugin", fmt::format("{} file", pa.name), pa.file, pb.file);
  d.text("plugin", fmt::format("{} sha256 (module file changed)", pa.name), pa.sha256, pb.sha256);

  // Data files, matched by (role, name): changed hash, missing now, new now.
  std::map<std::pair<std::string, std::string>, std::string> fa, fb;
  for (const auto& f : a.data_files) fa[{f.role, f.name}] = f.sha256;
  for (const auto& f : b.data_files) fb[{f.role, f.name}] = f.sha256;
  for (const auto& [k, h] : fa) {
    const auto it = fb.find(k);
    const std::string where = fmt::format("{} {}", k.first, k.second);
    if (it == fb.end())
      d.out.push_back({"data-file", where + " (not used now)", h, kAbsent});
    else if (it->second != h)
      d.out.push_back({"data-file", where + " sha256 (data file changed)", h, it->second});
  }
  for (const auto& [k, h] : fb)
    if (!fa.count(k)) d.out.push_back({"data-file", fmt::format("{} {} (new)", k.first, k.second), kAbsent, h});
  if (a.data_files.size() == b.data_files.size() && d.out.empty())
    for (std::size_t i = 0; i < a.data_files.size(); ++i)  // same set: the order must match too
      d.text("data-file", fmt::format("data_files[{}]", i), a.data_files[i].role + " " + a.data_files[i].name,
             b.data_files[i].role + " " + b.data_files[i].name);

  // Steps, in order.
  const std::size_t ns = std::max(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < ns; ++i) {
    if (i >= a.steps.size() || i >= b.steps.size()) {
      d.out.push_back({"step", fmt::format("step {}", i + 1), i < a.steps.size() ? a.steps[i].id : kAbsent,
                       i < b.steps.size() ? b.steps[i].id : kAbsent});
      continue;
    }
    const auto& sa = a.steps[i];
    const auto& sb = b.steps[i];
    const std::string w = fmt::format("step {} ({})", i + 1, sa.id);  // numbered as in the report
    d.text("step", w + " id", sa.id, sb.id);
    d.text("step", w + " clause", sa.clause, sb.clause);
    d.text("step", w + " description", sa.description, sb.description);
    d.quantities("step", w + ": inputs", sa.inputs, sb.inputs);
    d.quantities("step", w + ": outputs", sa.outputs, sb.outputs);
    d.strings("step", w + ": warnings", sa.warnings, sb.warnings);
  }

  const std::size_t nm = std::max(a.motions.size(), b.motions.size());
  for (std::size_t i = 0; i < nm; ++i) {
    if (i >= a.motions.size() || i >= b.motions.size()) {
      d.out.push_back({"motion", fmt::format("motion {}", i + 1), i < a.motions.size() ? a.motions[i].label : kAbsent,
                       i < b.motions.size() ? b.motions[i].label : kAbsent});
      continue;
    }
    const auto& ma = a.motions[i];
    const auto& mb = b.motions[i];
    const std::string w = fmt::format("motion {} ({})", i + 1, ma.label);
    d.text("motion", w + " label", ma.label, mb.label);
    d.text("motion", w + " file", ma.file, mb.file);
    d.text("motion", w + " sha256", ma.sha256, mb.sha256);
    d.number("value", w + " response", ma.response, mb.response);
    d.text("motion", w + " unit", ma.unit, mb.unit);
  }
  d.strings("assumption", "assumptions", a.assumptions, b.assumptions);

  d.text("verdict", "status", a.status, b.status);
  d.text("verdict", "index", a.index, b.index);
  d.number("value", "response", a.response, b.response);
  d.number("value", "limit", a.limit, b.limit);
  d.number("value", "utilisation", a.utilisation, b.utilisation);
  d.number("value", "margin", a.margin, b.margin);
  d.text("verdict", "unit", a.unit, b.unit);
  d.text("verdict", "message", a.message, b.message);
  d.strings("verdict", "warnings", a.warnings, b.warnings);
  d.text("data-status", "edition status", a.edition_status, b.edition_status);
  d.strings("data-status", "edition levels", a.edition_levels, b.edition_levels);
  d.text("data-status", "ground-class status", a.ground_status, b.ground_status);
  d.text("verdict", "indicative", a.indicative ? "yes" : "no", b.indicative ? "yes" : "no");
  d.strings("verdict", "indicative reasons", a.indicative_reasons, b.indicative_reasons);
  return d.out;
}

namespace {

const TraceStep* find_step(const Trace& t, const std::string& id) {
  for (const auto& s : t.steps)
    if (s.id == id) return &s;
  return nullptr;
}
const TraceQuantity* find_q(const std::vector<TraceQuantity>& qs, const std::string& name) {
  for (const auto& q : qs)
    if (q.name == name) return &q;
  return nullptr;
}
std::string qty(double v, const std::string& unit) {
  return unit.empty() || unit == "1" ? num_text(v) : fmt::format("{} {}", num_text(v), unit);
}

// The first limit-table entry that differs between the two limit steps, in words.
std::string limit_change(const Trace& a, const Trace& b) {
  const TraceStep* la = find_step(a, "limit");
  const TraceStep* lb = find_step(b, "limit");
  if (!la || !lb) return {};
  // Table entries: "SI_L[14]" next to "T_eq[14]".
  for (const auto& qa : la->inputs) {
    const auto open = qa.name.find('[');
    if (open == std::string::npos || qa.name.rfind("T_eq[", 0) == 0) continue;
    const TraceQuantity* qb = find_q(lb->inputs, qa.name);
    if (!qb || std::bit_cast<std::uint64_t>(qa.value) == std::bit_cast<std::uint64_t>(qb->value)) continue;
    const TraceQuantity* tq = find_q(la->inputs, fmt::format("T_eq{}", qa.name.substr(open)));
    return fmt::format("{}{} is {}, the trace recorded {}", qa.name.substr(0, open),
                       tq ? fmt::format(" at T_eq {} s", num_text(tq->value)) : fmt::format(" (table entry {})", qa.name),
                       num_text(qb->value), num_text(qa.value));
  }
  for (const auto& qa : la->outputs) {
    const TraceQuantity* qb = find_q(lb->outputs, qa.name);
    if (qb && std::bit_cast<std::uint64_t>(qa.value) != std::bit_cast<std::uint64_t>(qb->value))
      return fmt::format("{} at T_eq {} s is {}, the trace recorded {}", qa.name, num_text(a.request.teq_s),
                         qty(qb->value, qb->unit), qty(qa.value, qa.unit));
  }
  return {};
}

}  // namespace

std::string trace_self_check(const Trace& t) {
  if (sha256_hex(request_json(t.request)) != t.request_sha256)
    return "the trace itself was edited: its request hash does not match its request";
  if (t.status != "pass" && t.status != "fail") return {};
  const TraceStep* v = find_step(t, "verdict");
  if (!v) return fmt::format("the trace itself was edited: it has a {} verdict but no verdict step", t.status);
  std::vector<std::string> bad;
  const std::string sym = t.index;
  const TraceQuantity* r = find_q(v->inputs, sym);
  const TraceQuantity* l = find_q(v->inputs, sym + "_L");
  auto differs = [](const TraceQuantity* q, double x) {
    return !q || std::bit_cast<std::uint64_t>(q->value) != std::bit_cast<std::uint64_t>(x);
  };
  if (differs(r, t.response))
    bad.push_back(fmt::format("response {} (its steps: {})", num_text(t.response), r ? num_text(r->value) : "none"));
  if (differs(l, t.limit))
    bad.push_back(fmt::format("limit {} (its steps: {})", num_text(t.limit), l ? num_text(l->value) : "none"));
  if (r && l) {
    const std::string own = r->value <= l->value ? "pass" : "fail";
    if (own != t.status) bad.push_back(fmt::format("status {} (its steps give {})", t.status, own));
  }
  if (differs(find_q(v->outputs, "utilisation"), t.utilisation)) bad.push_back("utilisation");
  if (differs(find_q(v->outputs, "margin"), t.margin)) bad.push_back("margin");
  if (bad.empty()) return {};
  std::string list;
  for (const auto& b : bad) list += (list.empty() ? "" : ", ") + b;
  return fmt::format("the trace itself was edited: its verdict summary does not match its own steps: {}", list);
}

std::string root_cause(const Trace& a, const Trace& b, const std::vector<TraceDifference>& diffs) {
  if (diffs.empty()) return {};
  if (const std::string self = trace_self_check(a); !self.empty()) return self;
  if (a.schema != b.schema) return fmt::format("the trace schema differs: {} recorded, {} now", a.schema, b.schema);
  std::vector<std::string> causes;
  if (a.engine_version != b.engine_version)
    causes.push_back(fmt::format("runsafe changed: the trace was made with {}, this is {}", a.engine_version,
                                 b.engine_version));
  if (a.plugin.name != b.plugin.name || a.plugin.version != b.plugin.version || a.plugin.sha256 != b.plugin.sha256 ||
      a.plugin.builtin != b.plugin.builtin)
    causes.push_back(fmt::format("provision plugin changed: recorded {} {}{}, now {} {}{}", a.plugin.name,
                                 a.plugin.version, a.plugin.builtin ? " (built-in)" : "", b.plugin.name,
                                 b.plugin.version, b.plugin.builtin ? " (built-in)" : ""));
  if (a.edition_sha256 != b.edition_sha256) {
    std::string file = a.request.edition + ".yaml";
    for (const auto& f : a.data_files)
      if (f.role == "edition") file = f.name;
    const std::string what = limit_change(a, b);
    causes.push_back(fmt::format("edition file {} changed: {}", file,
                                 what.empty() ? "its SHA-256 differs" : what));
  }
  // Ground-class and motion files, by name.
  std::map<std::pair<std::string, std::string>, std::string> fb;
  for (const auto& f : b.data_files) fb[{f.role, f.name}] = f.sha256;
  for (const auto& f : a.data_files) {
    if (f.role == "edition") continue;
    const auto it = fb.find({f.role, f.name});
    if (it == fb.end()) causes.push_back(fmt::format("{} file {} is no longer used", f.role, f.name));
    else if (it->second != f.sha256) causes.push_back(fmt::format("{} file {} changed (its SHA-256 differs)", f.role, f.name));
  }
  if (a.status != b.status && a.status != "error" && b.status == "error")
    causes.push_back(fmt::format("the replay gives an error: {}", b.message));
  if (causes.empty()) {
    // Same files and code: the computation itself gives other numbers (or the trace was edited
    // in a field its hashes do not cover).
    for (const auto& d : diffs)
      if (d.kind == "value" || d.kind == "verdict" || d.kind == "request" || d.kind == "step")
        return fmt::format("same data files and plugin, but the result differs: {}", d.describe());
    return fmt::format("the trace differs from its replay: {}", diffs.front().describe());
  }
  std::string s;
  for (const auto& c : causes) s += (s.empty() ? "" : "; ") + c;
  return s;
}

VerifyResult verify_trace(Engine& engine, const Trace& recorded, std::optional<Motion> motion) {
  std::vector<Motion> motions;
  if (motion) motions.push_back(std::move(*motion));
  return verify_trace(engine, recorded, std::move(motions));
}

VerifyResult verify_trace(Engine& engine, const Trace& recorded, std::vector<Motion> motions) {
  if (recorded.schema != kTraceSchema)
    throw Error(fmt::format("trace schema is '{}', this runsafe reads '{}'", recorded.schema, kTraceSchema));
  if (!recorded.request.user_motion && !motions.empty())
    throw Error("the trace used the ground class's design motions; a motion is only given for traces of a "
                "user motion");
  VerifyResult r;
  AssessmentRequest req = request_from_trace(recorded, std::move(motions));
  // A trace made with the default edition (it records defaults.yaml) is replayed the same way, so
  // a changed default shows up as a changed defaults file and edition, not as a silent switch.
  if (std::any_of(recorded.data_files.begin(), recorded.data_files.end(),
                  [](const TraceDataFile& f) { return f.role == "defaults"; }))
    req.edition.clear();
  r.replay = engine.assess(req).trace;
  r.differences = compare_traces(recorded, r.replay);
  r.reproduced = r.differences.empty();
  r.root_cause = root_cause(recorded, r.replay, r.differences);
  return r;
}

}  // namespace runsafe

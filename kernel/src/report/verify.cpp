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

std::string TraceDifference::describe() const {
  return fmt::format("{} {}: recorded {} → now {}", kind, field, recorded, now);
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
    std::string now = num_text(b);
    if (std::isfinite(a) && std::isfinite(b)) {
      const auto ia = std::bit_cast<std::int64_t>(a), ib = std::bit_cast<std::int64_t>(b);
      const bool same_sign = (ia < 0) == (ib < 0);
      now += fmt::format(" (Δ = {:.3g}", b - a);
      if (same_sign) now += fmt::format(", {} ulp", ib > ia ? ib - ia : ia - ib);
      now += ")";
    }
    out.push_back({kind, field, num_text(a), now});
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
  d.text("request", "request_sha256", a.request_sha256, b.request_sha256);

  d.text("edition", "edition_title", a.edition_title, b.edition_title);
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
      d.out.push_back({"step", fmt::format("steps[{}]", i), i < a.steps.size() ? a.steps[i].id : kAbsent,
                       i < b.steps.size() ? b.steps[i].id : kAbsent});
      continue;
    }
    const auto& sa = a.steps[i];
    const auto& sb = b.steps[i];
    const std::string w = fmt::format("steps[{}] {}", i, sa.id);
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
      d.out.push_back({"motion", fmt::format("motions[{}]", i), i < a.motions.size() ? a.motions[i].label : kAbsent,
                       i < b.motions.size() ? b.motions[i].label : kAbsent});
      continue;
    }
    const auto& ma = a.motions[i];
    const auto& mb = b.motions[i];
    const std::string w = fmt::format("motions[{}] {}", i, ma.label);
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
  return d.out;
}

VerifyResult verify_trace(Engine& engine, const Trace& recorded, std::optional<Motion> motion) {
  if (recorded.schema != kTraceSchema)
    throw Error(fmt::format("trace schema is '{}', this runsafe reads '{}'", recorded.schema, kTraceSchema));
  if (!recorded.request.user_motion && motion)
    throw Error("the trace used the ground class's design motions; --motion is only for traces of a "
                "user motion");
  VerifyResult r;
  AssessmentRequest req = request_from_trace(recorded, std::move(motion));
  // A trace made with the default edition (it records defaults.yaml) is replayed the same way, so
  // a changed default shows up as a changed defaults file and edition, not as a silent switch.
  if (std::any_of(recorded.data_files.begin(), recorded.data_files.end(),
                  [](const TraceDataFile& f) { return f.role == "defaults"; }))
    req.edition.clear();
  r.replay = engine.assess(req).trace;
  r.differences = compare_traces(recorded, r.replay);
  r.reproduced = r.differences.empty();
  return r;
}

}  // namespace runsafe

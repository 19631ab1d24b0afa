// The C API (capi/include/runsafe.h) over the C++ kernel. Every entry point catches every
// exception: nothing but a status code, a plain pointer or a number leaves this file.
#define RUNSAFE_C_BUILDING 1
#include "runsafe.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <new>
#include <unordered_map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/builtin_plugins.hpp"
#include "runsafe/data_status.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/motion.hpp"
#include "runsafe/records.hpp"
#include "runsafe/text.hpp"
#include "runsafe/trace.hpp"
#include "runsafe/units.hpp"
#include "runsafe/version.hpp"

#include "handles.hpp"

using namespace runsafe_capi;

namespace {

runsafe_data_status data_status_of(const std::string& text) {
  if (text.empty()) return RUNSAFE_DATA_NONE;
  const auto s = runsafe::parse_data_status(text);
  if (!s) return RUNSAFE_DATA_NONE;
  switch (*s) {
    case runsafe::DataStatus::printed: return RUNSAFE_DATA_PRINTED;
    case runsafe::DataStatus::digitised: return RUNSAFE_DATA_DIGITISED;
    case runsafe::DataStatus::transcribed_unverified: return RUNSAFE_DATA_TRANSCRIBED_UNVERIFIED;
    case runsafe::DataStatus::reconstructed: return RUNSAFE_DATA_RECONSTRUCTED;
    case runsafe::DataStatus::derived: return RUNSAFE_DATA_DERIVED;
    case runsafe::DataStatus::fixture: return RUNSAFE_DATA_FIXTURE;
  }
  return RUNSAFE_DATA_NONE;
}

runsafe_verdict verdict_of(runsafe::VerdictStatus s) {
  switch (s) {
    case runsafe::VerdictStatus::pass: return RUNSAFE_VERDICT_PASS;
    case runsafe::VerdictStatus::fail: return RUNSAFE_VERDICT_FAIL;
    case runsafe::VerdictStatus::not_applicable: return RUNSAFE_VERDICT_NOT_APPLICABLE;
    case runsafe::VerdictStatus::error: return RUNSAFE_VERDICT_ERROR;
  }
  return RUNSAFE_VERDICT_ERROR;
}

bool decided(const runsafe_result* r) {
  return r->verdict.status == runsafe::VerdictStatus::pass || r->verdict.status == runsafe::VerdictStatus::fail;
}

/// Assesses `request` on `e` under its lock and hands the result to the caller.
runsafe_status run_assessment(runsafe_engine* e, runsafe::AssessmentRequest& request, runsafe_result** out) {
  auto result = std::make_unique<runsafe_result>();
  {
    const std::lock_guard<std::mutex> guard(e->lock);
    request.strict = request.strict || e->strict;
    result->verdict = e->engine->assess(request);
  }
  result->json = runsafe::to_json(result->verdict.trace);
  result->limit_status = data_status_of(result->verdict.trace.edition_status);
  result->spectrum_status = data_status_of(result->verdict.trace.ground_status);
  register_handle(result.get());
  *out = result.release();
  return RUNSAFE_OK;
}

// Shared checks of the assess functions; returns RUNSAFE_OK or the failure (message set).
runsafe_status check_assess_args(const char* where, runsafe_engine* e, double teq, runsafe_result** out) {
  if (out == nullptr) return fail(RUNSAFE_E_NULL, where, "out is NULL (give the address of a runsafe_result*)");
  *out = nullptr;
  if (e == nullptr) return fail(RUNSAFE_E_NULL, where, "engine is NULL");
  if (!live_handle(e, kEngineTag) || !e->engine)
    return fail(RUNSAFE_E_INVALID, where, "engine is not a live engine handle (freed, or not from runsafe_engine_create)");
  if (!valid_period(teq))
    return fail(RUNSAFE_E_INVALID, where, "teq_s: expected a period in s > 0, got " + number_text(teq));
  return RUNSAFE_OK;
}

// The int in an enum-typed object that a C caller filled. C allows any int there; in C++ a value
// outside the enumerators' range is undefined behaviour on load, so the bytes are copied instead.
template <class E>
int enum_bits(const E* e) {
  static_assert(sizeof(E) == sizeof(int), "C enums are int-sized");
  int v = 0;
  std::memcpy(&v, e, sizeof v);
  return v;
}

runsafe_status check_result(const char* where, const runsafe_result* r) {
  if (r == nullptr) return fail(RUNSAFE_E_NULL, where, "result is NULL");
  if (!live_handle(r, kResultTag))
    return fail(RUNSAFE_E_INVALID, where, "result is not a live result handle (freed, or not from runsafe_assess_*)");
  return RUNSAFE_OK;
}

template <class T, class Get>
runsafe_status read_field(const char* where, const runsafe_result* r, T* out, Get&& get) {
  if (const runsafe_status s = check_result(where, r); s != RUNSAFE_OK) return s;
  if (out == nullptr) return fail(RUNSAFE_E_NULL, where, "output pointer is NULL");
  return guarded(where, RUNSAFE_E_INTERNAL, [&] {
    *out = get(*r);
    return RUNSAFE_OK;
  });
}

runsafe_status read_value(const char* where, const runsafe_result* r, double* out, double runsafe::Verdict::*field) {
  if (const runsafe_status s = check_result(where, r); s != RUNSAFE_OK) return s;
  if (out == nullptr) return fail(RUNSAFE_E_NULL, where, "output pointer is NULL");
  if (!decided(r))
    return fail(RUNSAFE_E_NO_VALUE, where,
                std::string("the verdict is ") + runsafe::to_string(r->verdict.status) +
                    ": values exist only for pass and fail (see runsafe_result_message)");
  *out = r->verdict.*field;
  clear_error();
  return RUNSAFE_OK;
}

}  // namespace

extern "C" {

const char* runsafe_last_error(void) {
  return t_fallback != nullptr ? t_fallback : t_last_error.c_str();
}

runsafe_status runsafe_version(int* major, int* minor, int* patch, const char** text) {
  if (major != nullptr) *major = RUNSAFE_VERSION_MAJOR;
  if (minor != nullptr) *minor = RUNSAFE_VERSION_MINOR;
  if (patch != nullptr) *patch = RUNSAFE_VERSION_PATCH;
  if (text != nullptr) *text = runsafe::kEngineVersion;
  clear_error();
  return RUNSAFE_OK;
}

const char* runsafe_status_name(runsafe_status status) {
  switch (enum_bits(&status)) {
    case RUNSAFE_OK: return "ok";
    case RUNSAFE_E_NULL: return "null argument";
    case RUNSAFE_E_INVALID: return "invalid argument";
    case RUNSAFE_E_DATA: return "data error";
    case RUNSAFE_E_NO_VALUE: return "no value";
    case RUNSAFE_E_NO_MEMORY: return "out of memory";
    case RUNSAFE_E_INTERNAL: return "internal error";
  }
  return "unknown";
}

const char* runsafe_verdict_name(runsafe_verdict verdict) {
  switch (enum_bits(&verdict)) {
    case RUNSAFE_VERDICT_PASS: return "pass";
    case RUNSAFE_VERDICT_FAIL: return "fail";
    case RUNSAFE_VERDICT_NOT_APPLICABLE: return "not_applicable";
    case RUNSAFE_VERDICT_ERROR: return "error";
  }
  return "unknown";
}

const char* runsafe_data_status_name(runsafe_data_status status) {
  switch (enum_bits(&status)) {
    case RUNSAFE_DATA_NONE: return "none";
    case RUNSAFE_DATA_PRINTED: return runsafe::to_string(runsafe::DataStatus::printed);
    case RUNSAFE_DATA_DIGITISED: return runsafe::to_string(runsafe::DataStatus::digitised);
    case RUNSAFE_DATA_TRANSCRIBED_UNVERIFIED: return runsafe::to_string(runsafe::DataStatus::transcribed_unverified);
    case RUNSAFE_DATA_RECONSTRUCTED: return runsafe::to_string(runsafe::DataStatus::reconstructed);
    case RUNSAFE_DATA_DERIVED: return runsafe::to_string(runsafe::DataStatus::derived);
    case RUNSAFE_DATA_FIXTURE: return runsafe::to_string(runsafe::DataStatus::fixture);
  }
  return "unknown";
}

runsafe_status runsafe_engine_options_init(runsafe_engine_options* options) {
  if (options == nullptr) return fail(RUNSAFE_E_NULL, "runsafe_engine_options_init", "options is NULL");
  std::memset(options, 0, sizeof *options);
  options->size = sizeof *options;
  options->plugin_sources = RUNSAFE_PLUGINS_DYNAMIC_THEN_BUILTIN;
  options->cache_responses = 1;
  clear_error();
  return RUNSAFE_OK;
}

runsafe_status runsafe_engine_create(const runsafe_engine_options* options, runsafe_engine** out) {
  static const char* const where = "runsafe_engine_create";
  if (out == nullptr) return fail(RUNSAFE_E_NULL, where, "out is NULL (give the address of a runsafe_engine*)");
  *out = nullptr;
  return guarded(where, RUNSAFE_E_DATA, [&] {
    runsafe::EngineOptions o;
    if (options != nullptr) {
      // Version 1 of the struct is the whole struct; a later, larger one starts with it.
      if (options->size < sizeof(runsafe_engine_options))
        return fail(RUNSAFE_E_INVALID, where,
                    "options->size is " + std::to_string(options->size) + ", expected " +
                        std::to_string(sizeof(runsafe_engine_options)) +
                        " (fill the options with runsafe_engine_options_init first)");
      if (options->plugin_dir_count > 0 && options->plugin_dirs == nullptr)
        return fail(RUNSAFE_E_NULL, where, "options->plugin_dirs is NULL with plugin_dir_count " +
                                               std::to_string(options->plugin_dir_count));
      for (std::size_t i = 0; i < options->plugin_dir_count; ++i) {
        if (options->plugin_dirs[i] == nullptr)
          return fail(RUNSAFE_E_NULL, where, "options->plugin_dirs[" + std::to_string(i) + "] is NULL");
        o.plugin_dirs.emplace_back(options->plugin_dirs[i]);
      }
      const int sources = enum_bits(&options->plugin_sources);
      switch (sources) {
        case RUNSAFE_PLUGINS_DYNAMIC_THEN_BUILTIN: o.plugin_sources = runsafe::PluginSources::dynamic_then_builtin; break;
        case RUNSAFE_PLUGINS_BUILTIN_ONLY: o.plugin_sources = runsafe::PluginSources::builtin_only; break;
        case RUNSAFE_PLUGINS_DYNAMIC_ONLY: o.plugin_sources = runsafe::PluginSources::dynamic_only; break;
        default:
          return fail(RUNSAFE_E_INVALID, where,
                      "options->plugin_sources is " + std::to_string(sources) +
                          ", expected RUNSAFE_PLUGINS_DYNAMIC_THEN_BUILTIN, _BUILTIN_ONLY or _DYNAMIC_ONLY");
      }
      o.provisions_dir = str_or_empty(options->provisions_dir);
      o.ground_dir = str_or_empty(options->ground_dir);
      o.cache_responses = options->cache_responses != 0;
      for (const char* s : {options->provisions_dir, options->ground_dir})
        if (const runsafe_status st = check_string(where, "a directory option", s); st != RUNSAFE_OK) return st;
    }
    // The kernel links no plugin: this library brings the built-ins (idempotent, thread-safe).
    runsafe::initialize_builtin_plugins();
    auto e = std::make_unique<runsafe_engine>();
    e->engine = std::make_unique<runsafe::Engine>(std::move(o));
    e->strict = options != nullptr && options->strict != 0;
    register_handle(e.get());
    *out = e.release();
    return RUNSAFE_OK;
  });
}

void runsafe_engine_destroy(runsafe_engine* engine) {
  if (engine == nullptr) return;
  // ~Engine does not throw; only a live handle from runsafe_engine_create is deleted.
  if (!unregister_handle(engine, kEngineTag)) {
    fail(RUNSAFE_E_INVALID, "runsafe_engine_destroy", "not a live engine handle (already destroyed?); ignored");
    return;
  }
  delete engine;
}

runsafe_status runsafe_engine_default_edition(runsafe_engine* engine, const char** id) {
  static const char* const where = "runsafe_engine_default_edition";
  if (engine == nullptr) return fail(RUNSAFE_E_NULL, where, "engine is NULL");
  if (!live_handle(engine, kEngineTag) || !engine->engine)
    return fail(RUNSAFE_E_INVALID, where, "engine is not a live engine handle");
  if (id == nullptr) return fail(RUNSAFE_E_NULL, where, "id is NULL");
  *id = engine->engine->editions().default_edition().c_str();
  clear_error();
  return RUNSAFE_OK;
}

runsafe_status runsafe_assess_class(runsafe_engine* engine, const char* edition, const char* ground_class,
                                    const char* level, double teq_s, runsafe_result** out) {
  static const char* const where = "runsafe_assess_class";
  if (const runsafe_status s = check_assess_args(where, engine, teq_s, out); s != RUNSAFE_OK) return s;
  if (ground_class == nullptr) return fail(RUNSAFE_E_NULL, where, "ground_class is NULL (e.g. \"G3\")");
  if (*ground_class == '\0') return fail(RUNSAFE_E_INVALID, where, "ground_class is empty (e.g. \"G3\")");
  for (auto [n, s] : {std::pair{"edition", edition}, {"ground_class", ground_class}, {"level", level}})
    if (const runsafe_status st = check_string(where, n, s); st != RUNSAFE_OK) return st;
  return guarded(where, RUNSAFE_E_INVALID, [&] {
    runsafe::AssessmentRequest r;
    r.edition = str_or_empty(edition);
    r.ground_class = ground_class;
    r.level = str_or_empty(level);
    r.teq_s = teq_s;
    return run_assessment(engine, r, out);
  });
}

runsafe_status runsafe_assess_motion(runsafe_engine* engine, const char* edition, double teq_s,
                                     const double* samples, size_t count, double dt_s, const char* units,
                                     const char* source, runsafe_result** out) {
  static const char* const where = "runsafe_assess_motion";
  if (const runsafe_status s = check_assess_args(where, engine, teq_s, out); s != RUNSAFE_OK) return s;
  if (samples == nullptr) return fail(RUNSAFE_E_NULL, where, "samples is NULL");
  if (units == nullptr)
    return fail(RUNSAFE_E_NULL, where, "units is NULL (give \"gal\", \"m/s2\" or \"g\": a unit slip must not pass)");
  for (auto [n, s] : {std::pair{"edition", edition}, {"units", units}, {"source", source}})
    if (const runsafe_status st = check_string(where, n, s); st != RUNSAFE_OK) return st;
  return guarded(where, RUNSAFE_E_INVALID, [&] {
    const runsafe::AccelUnit unit = runsafe::parse_accel_unit(units);
    runsafe::Provenance p;
    // The trace is UTF-8 JSON: a name in another encoding is kept with its bad bytes escaped.
    p.source = runsafe::utf8_or_escaped(str_or_empty(source));
    p.format = "samples (C API)";
    p.unit_origin = "option";
    // The Motion constructor checks dt, the count and every sample, naming the offending value.
    runsafe::AssessmentRequest r;
    r.edition = str_or_empty(edition);
    r.teq_s = teq_s;
    r.motion.emplace(std::vector<double>(samples, samples + count), dt_s, unit, 0.0, std::move(p));
    return run_assessment(engine, r, out);
  });
}

runsafe_status runsafe_assess_record(runsafe_engine* engine, const char* edition, double teq_s, const char* path,
                                     const char* format, const char* units, double dt_s, runsafe_result** out) {
  static const char* const where = "runsafe_assess_record";
  if (const runsafe_status s = check_assess_args(where, engine, teq_s, out); s != RUNSAFE_OK) return s;
  if (path == nullptr) return fail(RUNSAFE_E_NULL, where, "path is NULL");
  for (auto [n, s] : {std::pair{"edition", edition}, {"path", path}, {"format", format}, {"units", units}})
    if (const runsafe_status st = check_string(where, n, s); st != RUNSAFE_OK) return st;
  if (!(std::isfinite(dt_s) && dt_s >= 0.0))
    return fail(RUNSAFE_E_INVALID, where, "dt_s: expected 0 (from the file) or a time step in s > 0, got " +
                                              number_text(dt_s));
  runsafe::RecordOptions o;
  try {
    // Argument errors are the caller's (RUNSAFE_E_INVALID); errors reading the file are data errors.
    if (format != nullptr && *format != '\0') o.format = format;
    if (units != nullptr && *units != '\0') o.unit = runsafe::parse_accel_unit(units);
    if (dt_s > 0.0) o.dt = dt_s;
  } catch (const runsafe::Error& e) {
    return fail(RUNSAFE_E_INVALID, where, e.what());
  } catch (...) {
    return fail(RUNSAFE_E_NO_MEMORY, where, "out of memory");
  }
  std::optional<runsafe::Motion> motion;
  if (const runsafe_status s = guarded(where, RUNSAFE_E_DATA, [&] {
        motion.emplace(runsafe::read_record(path, o));
        return RUNSAFE_OK;
      });
      s != RUNSAFE_OK)
    return s;
  return guarded(where, RUNSAFE_E_INVALID, [&] {
    runsafe::AssessmentRequest r;
    r.edition = str_or_empty(edition);
    r.teq_s = teq_s;
    r.motion = std::move(motion);
    return run_assessment(engine, r, out);
  });
}

void runsafe_result_destroy(runsafe_result* result) {
  if (result == nullptr) return;
  if (!unregister_handle(result, kResultTag)) {
    fail(RUNSAFE_E_INVALID, "runsafe_result_destroy", "not a live result handle (already destroyed?); ignored");
    return;
  }
  delete result;
}

runsafe_status runsafe_result_verdict(const runsafe_result* result, runsafe_verdict* verdict) {
  return read_field("runsafe_result_verdict", result, verdict,
                    [](const runsafe_result& r) { return verdict_of(r.verdict.status); });
}

runsafe_status runsafe_result_applicable(const runsafe_result* result, int* applicable) {
  return read_field("runsafe_result_applicable", result, applicable,
                    [](const runsafe_result& r) { return decided(&r) ? 1 : 0; });
}

runsafe_status runsafe_result_response(const runsafe_result* result, double* response) {
  return read_value("runsafe_result_response", result, response, &runsafe::Verdict::response);
}
runsafe_status runsafe_result_limit(const runsafe_result* result, double* limit) {
  return read_value("runsafe_result_limit", result, limit, &runsafe::Verdict::limit);
}
runsafe_status runsafe_result_utilisation(const runsafe_result* result, double* utilisation) {
  return read_value("runsafe_result_utilisation", result, utilisation, &runsafe::Verdict::utilisation);
}
runsafe_status runsafe_result_margin(const runsafe_result* result, double* margin) {
  return read_value("runsafe_result_margin", result, margin, &runsafe::Verdict::margin);
}

runsafe_status runsafe_result_unit(const runsafe_result* result, const char** unit) {
  return read_field("runsafe_result_unit", result, unit, [](const runsafe_result& r) {
    return decided(&r) ? r.verdict.unit.c_str() : "";
  });
}
runsafe_status runsafe_result_index(const runsafe_result* result, const char** index) {
  return read_field("runsafe_result_index", result, index,
                    [](const runsafe_result& r) { return runsafe::to_string(r.verdict.index); });
}
runsafe_status runsafe_result_edition(const runsafe_result* result, const char** edition) {
  return read_field("runsafe_result_edition", result, edition,
                    [](const runsafe_result& r) { return r.verdict.trace.request.edition.c_str(); });
}
runsafe_status runsafe_result_vehicle(const runsafe_result* result, const char** vehicle) {
  return read_field("runsafe_result_vehicle", result, vehicle,
                    [](const runsafe_result& r) { return r.verdict.trace.edition_vehicle.c_str(); });
}
runsafe_status runsafe_result_edition_title(const runsafe_result* result, const char** title) {
  return read_field("runsafe_result_edition_title", result, title,
                    [](const runsafe_result& r) { return r.verdict.trace.edition_title.c_str(); });
}
runsafe_status runsafe_result_message(const runsafe_result* result, const char** message) {
  return read_field("runsafe_result_message", result, message,
                    [](const runsafe_result& r) { return r.verdict.message.c_str(); });
}
runsafe_status runsafe_result_limit_status(const runsafe_result* result, runsafe_data_status* status) {
  return read_field("runsafe_result_limit_status", result, status,
                    [](const runsafe_result& r) { return r.limit_status; });
}
runsafe_status runsafe_result_spectrum_status(const runsafe_result* result, runsafe_data_status* status) {
  return read_field("runsafe_result_spectrum_status", result, status,
                    [](const runsafe_result& r) { return r.spectrum_status; });
}
runsafe_status runsafe_result_indicative(const runsafe_result* result, int* indicative) {
  return read_field("runsafe_result_indicative", result, indicative,
                    [](const runsafe_result& r) { return r.verdict.indicative ? 1 : 0; });
}
runsafe_status runsafe_result_indicative_reason_count(const runsafe_result* result, size_t* count) {
  return read_field("runsafe_result_indicative_reason_count", result, count,
                    [](const runsafe_result& r) { return r.verdict.indicative_reasons.size(); });
}
runsafe_status runsafe_result_warning_count(const runsafe_result* result, size_t* count) {
  return read_field("runsafe_result_warning_count", result, count,
                    [](const runsafe_result& r) { return r.verdict.warnings.size(); });
}
runsafe_status runsafe_result_warning(const runsafe_result* result, size_t index, const char** warning) {
  static const char* const where = "runsafe_result_warning";
  if (const runsafe_status s = check_result(where, result); s != RUNSAFE_OK) return s;
  if (warning == nullptr) return fail(RUNSAFE_E_NULL, where, "warning is NULL");
  const auto& w = result->verdict.warnings;
  if (index >= w.size())
    return fail(RUNSAFE_E_INVALID, where,
                "index " + std::to_string(index) + " out of range (" + std::to_string(w.size()) + " warnings)");
  *warning = w[index].c_str();
  clear_error();
  return RUNSAFE_OK;
}
runsafe_status runsafe_result_indicative_reason(const runsafe_result* result, size_t index, const char** reason) {
  static const char* const where = "runsafe_result_indicative_reason";
  if (const runsafe_status s = check_result(where, result); s != RUNSAFE_OK) return s;
  if (reason == nullptr) return fail(RUNSAFE_E_NULL, where, "reason is NULL");
  const auto& reasons = result->verdict.indicative_reasons;
  if (index >= reasons.size())
    return fail(RUNSAFE_E_INVALID, where,
                "index " + std::to_string(index) + " out of range (" + std::to_string(reasons.size()) + " reasons)");
  *reason = reasons[index].c_str();
  clear_error();
  return RUNSAFE_OK;
}

runsafe_status runsafe_result_trace_json(const runsafe_result* result, const char** json, size_t* length) {
  static const char* const where = "runsafe_result_trace_json";
  if (const runsafe_status s = check_result(where, result); s != RUNSAFE_OK) return s;
  if (json == nullptr) return fail(RUNSAFE_E_NULL, where, "json is NULL");
  *json = result->json.c_str();
  if (length != nullptr) *length = result->json.size();
  clear_error();
  return RUNSAFE_OK;
}

}  // extern "C"

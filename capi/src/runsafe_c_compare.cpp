// The C API's comparison (capi/include/runsafe.h, runsafe_compare): `runsafe compare --all`, its
// rows' words in the options' language. Every entry point catches every exception.
#define RUNSAFE_C_BUILDING 1
#include "runsafe.h"

#include <memory>
#include <string>
#include <utility>

#include "command_core.hpp"  // cli/: compare_editions, compare_rows_json (shared with the CLI and serve)
#include "handles.hpp"
#include "runsafe/summary.hpp"

using namespace runsafe_capi;

struct runsafe_comparison {
  std::uint64_t tag = kComparisonTag;
  std::uint64_t generation = 0;
  std::string json;  // {"rows": ..., "traces": ...}, built once so the pointer handed out stays valid
};

extern "C" {

runsafe_status runsafe_compare_options_init(runsafe_compare_options* options) {
  if (options == nullptr) return fail(RUNSAFE_E_NULL, "runsafe_compare_options_init", "options is NULL");
  std::memset(options, 0, sizeof *options);
  options->size = sizeof *options;
  clear_error();
  return RUNSAFE_OK;
}

runsafe_status runsafe_compare(runsafe_engine* engine, const char* ground_class, double teq_s,
                               const runsafe_compare_options* options, runsafe_comparison** out) {
  static const char* const where = "runsafe_compare";
  if (out == nullptr) return fail(RUNSAFE_E_NULL, where, "out is NULL (give the address of a runsafe_comparison*)");
  *out = nullptr;
  if (engine == nullptr) return fail(RUNSAFE_E_NULL, where, "engine is NULL");
  if (!live_handle(engine, kEngineTag) || !engine->engine)
    return fail(RUNSAFE_E_INVALID, where, "engine is not a live engine handle (freed, or not from runsafe_engine_create)");
  if (ground_class == nullptr || *ground_class == '\0')
    return fail(RUNSAFE_E_INVALID, where, "ground_class is required (e.g. \"G3\")");
  if (!valid_period(teq_s))
    return fail(RUNSAFE_E_INVALID, where, "teq_s: expected a period in s > 0, got " + number_text(teq_s));
  for (const auto& [name, text] : {std::pair<const char*, const char*>{"ground_class", ground_class},
                                   {"level", options ? options->level : nullptr},
                                   {"lang", options ? options->lang : nullptr}})
    if (const runsafe_status st = check_string(where, name, text); st != RUNSAFE_OK) return st;
  return guarded(where, RUNSAFE_E_INVALID, [&] {
    runsafe::DisplayOptions words;
    std::string level;
    if (options != nullptr) {
      // Version 1 of the struct is the whole struct; a later, larger one starts with it.
      if (options->size < sizeof(runsafe_compare_options))
        return fail(RUNSAFE_E_INVALID, where,
                    "options->size is " + std::to_string(options->size) + ", expected " +
                        std::to_string(sizeof(runsafe_compare_options)) +
                        " (fill the options with runsafe_compare_options_init first)");
      level = str_or_empty(options->level);
      const std::string lang = str_or_empty(options->lang);
      // The language's own error ("unknown language 'de' (choices: en, ja)"), as /api/compare's.
      if (!lang.empty()) words.lang = runsafe::parse_language(lang);
    }
    auto c = std::make_unique<runsafe_comparison>();
    {
      const std::lock_guard<std::mutex> guard(engine->lock);
      const auto verdicts = runsafe::cli::compare_editions(*engine->engine, ground_class, level, teq_s);
      words.editions_dir = engine->engine->editions().directory();
      c->json = "{\"rows\": " + runsafe::cli::compare_rows_json(verdicts, words).dump() +
                ",\n\"traces\": " + runsafe::cli::traces_json_array(verdicts) + "}\n";
    }
    register_handle(c.get());
    *out = c.release();
    return RUNSAFE_OK;
  });
}

runsafe_status runsafe_comparison_json(const runsafe_comparison* comparison, const char** json, size_t* length) {
  static const char* const where = "runsafe_comparison_json";
  if (comparison == nullptr) return fail(RUNSAFE_E_NULL, where, "comparison is NULL");
  if (!live_handle(comparison, kComparisonTag))
    return fail(RUNSAFE_E_INVALID, where, "comparison is not a live comparison handle (freed, or not from runsafe_compare)");
  if (json == nullptr) return fail(RUNSAFE_E_NULL, where, "json is NULL");
  *json = comparison->json.c_str();
  if (length != nullptr) *length = comparison->json.size();
  clear_error();
  return RUNSAFE_OK;
}

void runsafe_comparison_destroy(runsafe_comparison* comparison) {
  if (comparison == nullptr) return;
  if (!unregister_handle(comparison, kComparisonTag)) {
    fail(RUNSAFE_E_INVALID, "runsafe_comparison_destroy", "not a live comparison handle (already destroyed?); ignored");
    return;
  }
  delete comparison;
}

}  // extern "C"

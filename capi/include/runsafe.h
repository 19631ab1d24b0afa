/* runsafe.h — the C API of runsafe (library librunsafe_c.so, CMake target runsafe::c).
 *
 * C99 (and valid C++ of any standard from C++98 on): no C++ type and no exception crosses this
 * interface. It is the way to embed runsafe in C, in C++ older than C++20 (the C++ headers in
 * <runsafe/...> need C++20) and in other languages' foreign-function interfaces.
 *
 *   runsafe_engine* e = NULL;
 *   runsafe_result* r = NULL;
 *   if (runsafe_engine_create(NULL, &e) != RUNSAFE_OK) { puts(runsafe_last_error()); ... }
 *   if (runsafe_assess_class(e, NULL, "G3", "L1", 0.8, &r) == RUNSAFE_OK) {
 *     runsafe_verdict v; double si;
 *     runsafe_result_verdict(r, &v);
 *     if (runsafe_result_response(r, &si) == RUNSAFE_OK) printf("SI = %g\n", si);
 *   }
 *   runsafe_result_destroy(r);
 *   runsafe_engine_destroy(e);
 *
 * Rules (docs/embedding.md, "The C API"):
 *  - Every function that can fail returns a runsafe_status; RUNSAFE_OK is 0. On failure the
 *    message is in runsafe_last_error() (thread-local); a handle output (`runsafe_engine**`,
 *    `runsafe_result**`) is set to NULL, other outputs are left unchanged. Every pointer
 *    argument may be NULL: a NULL where a value is needed is RUNSAFE_E_NULL, never a crash.
 *  - Ownership: what a *_create / runsafe_assess_* function returns is the caller's, freed with
 *    the matching *_destroy (NULL is accepted, like free()). Strings returned through
 *    `const char**` belong to the handle they came from and stay valid until it is destroyed.
 *    Input strings and arrays are copied: the caller may free them when the call returns.
 *  - Threads: any number of engines may be used at once. Calls on one engine are serialised by
 *    a lock inside it (one engine per thread to assess in parallel). A result is immutable and
 *    may be read from any thread. runsafe_last_error() is per thread.
 *  - An assessment that the engine decides is an error (unknown ground class or edition, a
 *    plugin failure) is a result with verdict RUNSAFE_VERDICT_ERROR and the reason in
 *    runsafe_result_message(), exactly as `runsafe check` writes an error trace; a request the
 *    interface refuses before the engine sees it (NULL, T_eq not finite or <= 0, bad unit,
 *    bad samples) is a status code and no result.
 *  - Numbers are the kernel's, bit for bit the same as `runsafe check --json` for the same request.
 */
#ifndef RUNSAFE_H
#define RUNSAFE_H

#include <stddef.h>

/* Exported symbols of the shared library; everything else in it is hidden. */
#if defined(RUNSAFE_C_BUILDING) && defined(__GNUC__)
#define RUNSAFE_API __attribute__((visibility("default")))
#else
#define RUNSAFE_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Version of this interface: bumped (with the library's soname) when it changes incompatibly. */
#define RUNSAFE_C_API_VERSION 1

/* ---------------------------------------------------------------------------------------- */
/* Status codes, verdicts, data status                                                      */

/** What a call did. */
typedef enum runsafe_status {
  RUNSAFE_OK = 0,
  RUNSAFE_E_NULL = 1,         /**< a required pointer argument (handle, output, string) was NULL */
  RUNSAFE_E_INVALID = 2,      /**< an argument value was refused (T_eq not finite or <= 0, unknown
                                   unit, too few or non-finite samples, index out of range) */
  RUNSAFE_E_DATA = 3,         /**< data could not be used: edition directory unusable, record file
                                   unreadable or malformed (the message names file and line) */
  RUNSAFE_E_NO_VALUE = 4,     /**< the result has no such value: response, limit, utilisation and
                                   margin exist only for RUNSAFE_VERDICT_PASS / _FAIL */
  RUNSAFE_E_NO_MEMORY = 5,    /**< out of memory */
  RUNSAFE_E_INTERNAL = 6      /**< any other failure inside the library (a bug: please report) */
} runsafe_status;

/** The verdict; the values are the `runsafe check` exit codes. */
typedef enum runsafe_verdict {
  RUNSAFE_VERDICT_PASS = 0,
  RUNSAFE_VERDICT_FAIL = 1,
  RUNSAFE_VERDICT_NOT_APPLICABLE = 2, /**< T_eq outside the edition's range, level out of scope */
  RUNSAFE_VERDICT_ERROR = 3           /**< the engine could not assess (reason: the message) */
} runsafe_verdict;

/** How far a data set can be trusted (runsafe/data_status.hpp, docs/authoring-editions.md). Only
 *  PRINTED and DIGITISED data give a verdict that is more than indicative. */
typedef enum runsafe_data_status {
  RUNSAFE_DATA_NONE = -1,              /**< no such data set (e.g. no ground class: user motion) */
  RUNSAFE_DATA_PRINTED = 0,
  RUNSAFE_DATA_DIGITISED = 1,
  RUNSAFE_DATA_TRANSCRIBED_UNVERIFIED = 2,
  RUNSAFE_DATA_RECONSTRUCTED = 3,
  RUNSAFE_DATA_DERIVED = 4,
  RUNSAFE_DATA_FIXTURE = 5
} runsafe_data_status;

/** Where the engine takes its plugins from (runsafe::PluginSources). */
typedef enum runsafe_plugin_sources {
  RUNSAFE_PLUGINS_DYNAMIC_THEN_BUILTIN = 0, /**< modules from the search path, built-ins fill in */
  RUNSAFE_PLUGINS_BUILTIN_ONLY = 1,         /**< only the plugins inside the library (no dlopen) */
  RUNSAFE_PLUGINS_DYNAMIC_ONLY = 2          /**< only plugin modules */
} runsafe_plugin_sources;

/* ---------------------------------------------------------------------------------------- */
/* Library                                                                                  */

/** The message of the last call on this thread that failed, "" if the last call succeeded.
 *  Never NULL; valid until the next runsafe_* call on this thread. */
RUNSAFE_API const char* runsafe_last_error(void);

/** The engine version ("0.1.0", as recorded in traces) and its parts; each output may be NULL. */
RUNSAFE_API runsafe_status runsafe_version(int* major, int* minor, int* patch, const char** text);

/** Names for messages: "ok", "null argument", ...; "pass", "fail", "not_applicable", "error";
 *  "printed", "digitised", "transcribed-unverified", ... ("none" for RUNSAFE_DATA_NONE). An
 *  unknown value gives "unknown". Never NULL; static strings. */
RUNSAFE_API const char* runsafe_status_name(runsafe_status status);
RUNSAFE_API const char* runsafe_verdict_name(runsafe_verdict verdict);
RUNSAFE_API const char* runsafe_data_status_name(runsafe_data_status status);

/* ---------------------------------------------------------------------------------------- */
/* Engine                                                                                   */

typedef struct runsafe_engine runsafe_engine;

/** Where the engine finds its data and plugins (runsafe::EngineOptions). Fill it with
 *  runsafe_engine_options_init (which sets `size`), then change what you need. */
typedef struct runsafe_engine_options {
  size_t size;                   /**< sizeof(runsafe_engine_options), set by _init (lets the struct
                                      grow in later versions without breaking old callers) */
  const char* provisions_dir;    /**< edition directory; NULL or "": $RUNSAFE_PROVISIONS_DIR, else
                                      the shipped or installed provisions/ */
  const char* ground_dir;        /**< ground-class directory; NULL or "": $RUNSAFE_GROUND_DIR, else
                                      the shipped or installed ground_classes/ */
  const char* const* plugin_dirs; /**< extra plugin directories, searched first (may be NULL) */
  size_t plugin_dir_count;       /**< number of entries in plugin_dirs */
  runsafe_plugin_sources plugin_sources; /**< default RUNSAFE_PLUGINS_DYNAMIC_THEN_BUILTIN */
  int cache_responses;           /**< nonzero (default): cache design-motion responses */
  int strict;                    /**< nonzero: a PASS/FAIL that rests on a plausibility warning
                                      (runsafe_result_warning) is an ERROR verdict (`--strict`);
                                      default 0 */
} runsafe_engine_options;

/** Sets the defaults. */
RUNSAFE_API runsafe_status runsafe_engine_options_init(runsafe_engine_options* options);

/** Loads plugins, editions and ground classes. `options` NULL: all defaults. Fails with
 *  RUNSAFE_E_DATA when the edition directory is unusable (a missing ground-class directory is
 *  allowed: class-based requests then give an error verdict). */
RUNSAFE_API runsafe_status runsafe_engine_create(const runsafe_engine_options* options, runsafe_engine** out);

/** Frees the engine (NULL: nothing). Results it produced stay valid. */
RUNSAFE_API void runsafe_engine_destroy(runsafe_engine* engine);

/** The default edition's id (provisions/defaults.yaml); owned by the engine. */
RUNSAFE_API runsafe_status runsafe_engine_default_edition(runsafe_engine* engine, const char** id);

/* ---------------------------------------------------------------------------------------- */
/* Assessment                                                                               */

typedef struct runsafe_result runsafe_result;

/** Assesses a structure of equivalent natural period `teq_s` [s] on ground class
 *  `ground_class` ("G3") at seismic level `level` (NULL or "": "L1") under `edition` (NULL or "":
 *  the default edition). `runsafe check --ground G3 --level L1 --teq 0.8`. */
RUNSAFE_API runsafe_status runsafe_assess_class(runsafe_engine* engine, const char* edition,
                                                const char* ground_class, const char* level, double teq_s,
                                                runsafe_result** out);

/** Assesses a structure under a user ground motion: `count` acceleration samples at time step
 *  `dt_s` [s] in `units` ("gal", "cm/s2", "m/s2", "g"; required: a unit slip must not become a
 *  pass). `source` names the motion in the trace (its file name; NULL: "user motion"). The trace
 *  records the samples' SHA-256 and no file SHA-256 (use runsafe_assess_record for a file). */
RUNSAFE_API runsafe_status runsafe_assess_motion(runsafe_engine* engine, const char* edition, double teq_s,
                                                 const double* samples, size_t count, double dt_s,
                                                 const char* units, const char* source, runsafe_result** out);

/** Assesses a structure under a record file read by the kernel's readers (docs/records.md):
 *  `format` NULL or "auto" detects it; `units` (NULL: as the file states) is required for files
 *  that state none (eqsig text, some plain text); `dt_s` (0: from the file) for one-column plain
 *  text. `runsafe check --motion FILE [--motion-format F] [--motion-units U] [--motion-dt DT]`:
 *  same trace, byte for byte. A file that cannot be read is RUNSAFE_E_DATA. */
RUNSAFE_API runsafe_status runsafe_assess_record(runsafe_engine* engine, const char* edition, double teq_s,
                                                 const char* path, const char* format, const char* units,
                                                 double dt_s, runsafe_result** out);

/** Frees a result (NULL: nothing). Every handle carries a tag and a generation number and is
 *  looked up among the live handles before it is used: a freed, foreign or garbage handle given to
 *  any function is refused with RUNSAFE_E_INVALID (a second destroy is ignored, with
 *  runsafe_last_error set), never read. Strings (edition, class, level, source, units, format,
 *  path) longer than 4096 bytes are RUNSAFE_E_INVALID; a `source` that is not UTF-8 is recorded
 *  with its bad bytes escaped ("caf\\xE9"), as the command line does. */
RUNSAFE_API void runsafe_result_destroy(runsafe_result* result);

/* ---------------------------------------------------------------------------------------- */
/* Reading a result                                                                         */

RUNSAFE_API runsafe_status runsafe_result_verdict(const runsafe_result* result, runsafe_verdict* verdict);
/** 1 when the edition applied and decided (PASS or FAIL), 0 when not applicable or error. */
RUNSAFE_API runsafe_status runsafe_result_applicable(const runsafe_result* result, int* applicable);
/** Combined response index, in runsafe_result_unit (RUNSAFE_E_NO_VALUE unless PASS/FAIL). */
RUNSAFE_API runsafe_status runsafe_result_response(const runsafe_result* result, double* response);
/** The edition's limit at T_eq, in runsafe_result_unit (RUNSAFE_E_NO_VALUE unless PASS/FAIL). */
RUNSAFE_API runsafe_status runsafe_result_limit(const runsafe_result* result, double* limit);
/** response / limit (RUNSAFE_E_NO_VALUE unless PASS/FAIL). */
RUNSAFE_API runsafe_status runsafe_result_utilisation(const runsafe_result* result, double* utilisation);
/** limit − response, in runsafe_result_unit (RUNSAFE_E_NO_VALUE unless PASS/FAIL). */
RUNSAFE_API runsafe_status runsafe_result_margin(const runsafe_result* result, double* margin);
/** "cm/s" (or "cm" for an un-normalised SI); "" when the verdict has no values. */
RUNSAFE_API runsafe_status runsafe_result_unit(const runsafe_result* result, const char** unit);
/** "SI" or "PV". */
RUNSAFE_API runsafe_status runsafe_result_index(const runsafe_result* result, const char** index);
/** The resolved edition id. */
RUNSAFE_API runsafe_status runsafe_result_edition(const runsafe_result* result, const char** edition);
/** The vehicle model behind the edition's limit (its basis.vehicle, e.g. "multibody 1.1.0
 *  (shinkansen-200-type)"); "" when the edition names none. */
RUNSAFE_API runsafe_status runsafe_result_vehicle(const runsafe_result* result, const char** vehicle);
/** The edition's title, as `runsafe check` prints it beside the verdict: what the limit rests on
 *  ("derived by runsafe", "not the printed curve", and a car's calibration label such as "calibrated
 *  to published behaviour, not a manufacturer's data"). Added 2026-12-25, a compatible addition. */
RUNSAFE_API runsafe_status runsafe_result_edition_title(const runsafe_result* result, const char** title);
/** One line: why (not applicable / error reason), or the comparison ("SI = ... > SI_L = ..."). */
RUNSAFE_API runsafe_status runsafe_result_message(const runsafe_result* result, const char** message);
/** Status of the edition's limit data, and of the ground class's design spectra at the level
 *  used (RUNSAFE_DATA_NONE with a user motion, or when the engine stopped before). */
RUNSAFE_API runsafe_status runsafe_result_limit_status(const runsafe_result* result, runsafe_data_status* status);
RUNSAFE_API runsafe_status runsafe_result_spectrum_status(const runsafe_result* result,
                                                          runsafe_data_status* status);
/** 1 when a PASS/FAIL rests on data that is not printed or digitised (indicative only). */
RUNSAFE_API runsafe_status runsafe_result_indicative(const runsafe_result* result, int* indicative);
/** The reasons for `indicative`, in words: count, then each by index (RUNSAFE_E_INVALID when
 *  `index` >= count). */
RUNSAFE_API runsafe_status runsafe_result_indicative_reason_count(const runsafe_result* result, size_t* count);
RUNSAFE_API runsafe_status runsafe_result_indicative_reason(const runsafe_result* result, size_t index,
                                                            const char** reason);
/** The plausibility warnings the verdict rests on (unit/PGA, time step and time scale, duration
 *  of the motion; `runsafe check` prints them beside the verdict): count, then each by index
 *  (RUNSAFE_E_INVALID when `index` >= count). A PASS with warnings is only as good as its record;
 *  runsafe_engine_options.strict makes such a verdict an ERROR. */
RUNSAFE_API runsafe_status runsafe_result_warning_count(const runsafe_result* result, size_t* count);
RUNSAFE_API runsafe_status runsafe_result_warning(const runsafe_result* result, size_t index, const char** warning);
/** The trace JSON (docs/trace-schema.md) exactly as `runsafe check --json FILE` writes it
 *  (UTF-8, trailing newline, NUL-terminated); `length` (may be NULL) gets its byte count. */
RUNSAFE_API runsafe_status runsafe_result_trace_json(const runsafe_result* result, const char** json,
                                                     size_t* length);

/* ---------------------------------------------------------------------------------------- */
/* Comparison                                                                               */

/** How runsafe_compare runs and in which language it words its rows. Fill it with
 *  runsafe_compare_options_init (which sets `size`), then change what you need. Added
 *  2026-12-25, a compatible addition. */
typedef struct runsafe_compare_options {
  size_t size;       /**< sizeof(runsafe_compare_options), set by _init (lets the struct grow in
                          later versions without breaking old callers) */
  const char* level; /**< seismic level; NULL or "": L1 */
  const char* lang;  /**< language of the rows' words: NULL, "" or "en" English (default), "ja"
                          Japanese, as `runsafe compare --lang ja` and /api/compare's `lang`; the
                          traces stay English in both */
} runsafe_compare_options;

/** Sets the defaults. */
RUNSAFE_API runsafe_status runsafe_compare_options_init(runsafe_compare_options* options);

typedef struct runsafe_comparison runsafe_comparison;

/** One structure of equivalent natural period `teq_s` [s] on ground class `ground_class` through
 *  every edition, in id order (`runsafe compare --all --ground G3 --teq 0.8`; POST /api/compare).
 *  `options` NULL: all defaults. As `runsafe compare`, runsafe_engine_options.strict does not
 *  apply. An edition that errs is an ERROR row, not a failure of the call. */
RUNSAFE_API runsafe_status runsafe_compare(runsafe_engine* engine, const char* ground_class, double teq_s,
                                           const runsafe_compare_options* options, runsafe_comparison** out);

/** The comparison as JSON, the body of POST /api/compare?view=summary for the same request:
 *  {"rows": [...], "traces": [...]}, a row per edition with its words in the options' `lang`
 *  (edition, status, verdict, headline, edition_title, indicative, indicative_reasons,
 *  comparison, message; docs/http-api.md) and the traces as `runsafe compare --all --json`
 *  writes them (UTF-8, trailing newline, NUL-terminated); `length` (may be NULL) gets its byte
 *  count. Owned by the comparison. */
RUNSAFE_API runsafe_status runsafe_comparison_json(const runsafe_comparison* comparison, const char** json,
                                                   size_t* length);

/** Frees a comparison (NULL: nothing; a handle that is not live is ignored, with
 *  runsafe_last_error set). */
RUNSAFE_API void runsafe_comparison_destroy(runsafe_comparison* comparison);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* RUNSAFE_H */

/* Embedding runsafe through its C API (docs/embedding.md). Valid C99 and C++ (built by ctest as
 * both, and against an installed tree):
 *   embed [DATA_DIR [T_EQ]]   DATA_DIR holds provisions/ and ground_classes/ (share/runsafe)
 * Exit code: 0 pass, 1 fail, 2 not applicable, 3 error verdict, 4 a call failed. */
#include <stdio.h>
#include <stdlib.h>

#include <runsafe.h>

/* Prints the failed call's message; every runsafe_* function returns a status code. */
static int failed(const char* what, runsafe_status s) {
  fprintf(stderr, "embed: %s: %s: %s\n", what, runsafe_status_name(s), runsafe_last_error());
  return 4;
}

int main(int argc, char** argv) {
  char provisions[1024], ground[1024];
  const double teq_s = argc > 2 ? atof(argv[2]) : 0.8; /* equivalent natural period [s] */
  runsafe_engine_options options;
  runsafe_engine* engine = NULL;
  runsafe_result* result = NULL;
  runsafe_verdict verdict = RUNSAFE_VERDICT_ERROR;
  runsafe_data_status limit_status = RUNSAFE_DATA_NONE, spectrum_status = RUNSAFE_DATA_NONE;
  const char *edition = NULL, *index = NULL, *unit = NULL, *message = NULL, *version = NULL;
  double response = 0.0, limit = 0.0, utilisation = 0.0;
  size_t reasons = 0, i;
  runsafe_status s;

  runsafe_version(NULL, NULL, NULL, &version);
  runsafe_engine_options_init(&options);
  if (argc > 1) { /* else $RUNSAFE_PROVISIONS_DIR / $RUNSAFE_GROUND_DIR, then the shipped data */
    snprintf(provisions, sizeof provisions, "%s/provisions", argv[1]);
    snprintf(ground, sizeof ground, "%s/ground_classes", argv[1]);
    options.provisions_dir = provisions;
    options.ground_dir = ground;
  }
  options.plugin_sources = RUNSAFE_PLUGINS_BUILTIN_ONLY; /* the plugins inside the library */
  if ((s = runsafe_engine_create(&options, &engine)) != RUNSAFE_OK) return failed("engine", s);

  /* runsafe check --ground G3 --level L1 --teq 0.8, under the default edition */
  s = runsafe_assess_class(engine, NULL, "G3", "L1", teq_s, &result);
  if (s != RUNSAFE_OK) {
    runsafe_engine_destroy(engine);
    return failed("assess", s);
  }
  runsafe_result_verdict(result, &verdict);
  runsafe_result_edition(result, &edition);
  runsafe_result_message(result, &message);
  printf("runsafe %s, edition %s\n", version, edition);
  if (runsafe_result_response(result, &response) == RUNSAFE_OK) { /* only for pass / fail */
    runsafe_result_limit(result, &limit);
    runsafe_result_utilisation(result, &utilisation);
    runsafe_result_index(result, &index);
    runsafe_result_unit(result, &unit);
    printf("%s = %.4g %s, limit %.4g %s, utilisation %.3f\n", index, response, unit, limit, unit, utilisation);
  }
  if (verdict == RUNSAFE_VERDICT_PASS || verdict == RUNSAFE_VERDICT_FAIL)
    printf("verdict %s\n", runsafe_verdict_name(verdict));
  else /* why not applicable, or the error */
    printf("verdict %s: %s\n", runsafe_verdict_name(verdict), message);
  runsafe_result_limit_status(result, &limit_status);
  runsafe_result_spectrum_status(result, &spectrum_status);
  printf("data: limit %s, spectra %s\n", runsafe_data_status_name(limit_status),
         runsafe_data_status_name(spectrum_status));
  runsafe_result_indicative_reason_count(result, &reasons);
  for (i = 0; i < reasons; ++i) {
    const char* reason = NULL;
    runsafe_result_indicative_reason(result, i, &reason);
    printf("indicative: %s\n", reason);
  }
  /* runsafe_result_trace_json(result, &json, &length) gives the audit trace (the CLI's --json). */

  runsafe_result_destroy(result);
  runsafe_engine_destroy(engine);
  return verdict; /* the values are the CLI's exit codes */
}

/* Tests of the C API, part two (the test_capi executable; test_capi.c has main and the comparisons
 * with the CLI): every refusal is a status code with a message that says what and where, and
 * issue 23's warnings, handles, lengths and UTF-8 checks. C99 (-std=c99 -pedantic -Werror). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_capi.h"

/* Every refusal is a status code with a message that says what and where. */
void test_errors(void) {
  runsafe_engine* e = make_engine(RUNSAFE_PLUGINS_BUILTIN_ONLY);
  runsafe_result* r = NULL;
  runsafe_result* sentinel = (runsafe_result*)&failures; /* never dereferenced: must become NULL */
  runsafe_verdict v = RUNSAFE_VERDICT_PASS;
  runsafe_engine_options o;
  runsafe_engine* bad = NULL;
  double x = 42.0, ok_samples[3] = {0.0, 1.0, 0.0}, nan_samples[3];
  const char* s = NULL;
  int applicable = -1;
  if (e == NULL) return;

  /* T_eq: NaN, negative, zero, infinite are refused before the engine (as `check --teq`). */
  r = sentinel;
  CHECK(runsafe_assess_class(e, NULL, "G3", "L1", nan(""), &r) == RUNSAFE_E_INVALID);
  CHECK(r == NULL);
  printf("NaN T_eq: %s\n", runsafe_last_error());
  CHECK(contains(runsafe_last_error(), "runsafe_assess_class: teq_s: expected a period in s > 0, got nan"));
  CHECK(runsafe_assess_class(e, NULL, "G3", "L1", -0.8, &r) == RUNSAFE_E_INVALID);
  CHECK(contains(runsafe_last_error(), "got -0.8"));
  CHECK(runsafe_assess_class(e, NULL, "G3", "L1", 0.0, &r) == RUNSAFE_E_INVALID);
  CHECK(runsafe_assess_class(e, NULL, "G3", "L1", HUGE_VAL, &r) == RUNSAFE_E_INVALID);
  CHECK(runsafe_assess_motion(e, NULL, nan(""), ok_samples, 3, 0.01, "gal", NULL, &r) == RUNSAFE_E_INVALID);
  CHECK(runsafe_assess_record(e, NULL, -1.0, "x.at2", NULL, NULL, 0.0, &r) == RUNSAFE_E_INVALID);

  /* A successful call clears the message. */
  CHECK_OK(runsafe_version(NULL, NULL, NULL, NULL));
  CHECK(strcmp(runsafe_last_error(), "") == 0);

  /* Unknown ground class: an error verdict with the engine's reason (the CLI's exit 3). */
  CHECK_OK(runsafe_assess_class(e, NULL, "G9", "L1", 0.8, &r));
  if (r != NULL) {
    CHECK_OK(runsafe_result_verdict(r, &v));
    CHECK(v == RUNSAFE_VERDICT_ERROR);
    CHECK_OK(runsafe_result_message(r, &s));
    printf("G9: %s\n", s);
    CHECK(contains(s, "G9"));
    CHECK_OK(runsafe_result_applicable(r, &applicable));
    CHECK(applicable == 0);
    CHECK(runsafe_result_response(r, &x) == RUNSAFE_E_NO_VALUE && x == 42.0);
    CHECK(contains(runsafe_last_error(), "values exist only for pass and fail"));
    CHECK_OK(runsafe_result_trace_json(r, &s, NULL));
    CHECK(contains(s, "\"status\": \"error\""));
    runsafe_result_destroy(r);
    r = NULL;
  }
  /* Unknown edition: also an error verdict. */
  CHECK_OK(runsafe_assess_class(e, "no-such-edition", "G3", "L1", 0.8, &r));
  if (r != NULL) {
    CHECK_OK(runsafe_result_verdict(r, &v));
    CHECK(v == RUNSAFE_VERDICT_ERROR);
    CHECK_OK(runsafe_result_message(r, &s));
    CHECK(contains(s, "no-such-edition"));
    runsafe_result_destroy(r);
    r = NULL;
  }
  /* T_eq outside the edition's range: not applicable, no values. */
  CHECK_OK(runsafe_assess_class(e, NULL, "G3", "L1", 3.0, &r));
  if (r != NULL) {
    CHECK_OK(runsafe_result_verdict(r, &v));
    CHECK(v == RUNSAFE_VERDICT_NOT_APPLICABLE);
    CHECK_OK(runsafe_result_applicable(r, &applicable));
    CHECK(applicable == 0);
    CHECK_OK(runsafe_result_message(r, &s));
    printf("T_eq 3.0 s: %s\n", s);
    CHECK(s != NULL && s[0] != '\0');
    CHECK(runsafe_result_limit(r, &x) == RUNSAFE_E_NO_VALUE);
    CHECK(contains(runsafe_last_error(), "not_applicable"));
    CHECK_OK(runsafe_result_unit(r, &s));
    CHECK(strcmp(s, "") == 0);
    runsafe_result_destroy(r);
    r = NULL;
  }
  CHECK(runsafe_assess_class(e, NULL, "", "L1", 0.8, &r) == RUNSAFE_E_INVALID);

  /* NULL handles and outputs: a status code, never a crash. */
  CHECK(runsafe_assess_class(NULL, NULL, "G3", "L1", 0.8, &r) == RUNSAFE_E_NULL);
  CHECK(contains(runsafe_last_error(), "engine is NULL"));
  CHECK(runsafe_assess_class(e, NULL, "G3", "L1", 0.8, NULL) == RUNSAFE_E_NULL);
  CHECK(runsafe_assess_class(e, NULL, NULL, "L1", 0.8, &r) == RUNSAFE_E_NULL);
  CHECK(runsafe_assess_motion(e, NULL, 0.8, NULL, 3, 0.01, "gal", NULL, &r) == RUNSAFE_E_NULL);
  CHECK(runsafe_assess_motion(e, NULL, 0.8, ok_samples, 3, 0.01, NULL, NULL, &r) == RUNSAFE_E_NULL);
  CHECK(contains(runsafe_last_error(), "units is NULL"));
  CHECK(runsafe_assess_record(e, NULL, 0.8, NULL, NULL, NULL, 0.0, &r) == RUNSAFE_E_NULL);
  CHECK(runsafe_result_verdict(NULL, &v) == RUNSAFE_E_NULL);
  CHECK(contains(runsafe_last_error(), "runsafe_result_verdict: result is NULL"));
  CHECK(runsafe_result_response(NULL, &x) == RUNSAFE_E_NULL);
  CHECK(runsafe_result_trace_json(NULL, &s, NULL) == RUNSAFE_E_NULL);
  CHECK(runsafe_result_indicative_reason(NULL, 0, &s) == RUNSAFE_E_NULL);
  CHECK(runsafe_engine_default_edition(NULL, &s) == RUNSAFE_E_NULL);
  CHECK(runsafe_engine_create(NULL, NULL) == RUNSAFE_E_NULL);
  CHECK(runsafe_engine_options_init(NULL) == RUNSAFE_E_NULL);
  runsafe_result_destroy(NULL);
  runsafe_engine_destroy(NULL);

  /* Bad motions: unit, samples, dt. */
  CHECK(runsafe_assess_motion(e, NULL, 0.8, ok_samples, 3, 0.01, "furlongs", NULL, &r) == RUNSAFE_E_INVALID);
  printf("bad unit: %s\n", runsafe_last_error());
  CHECK(contains(runsafe_last_error(), "furlongs"));
  nan_samples[0] = 0.0;
  nan_samples[1] = nan("");
  nan_samples[2] = 0.0;
  CHECK(runsafe_assess_motion(e, NULL, 0.8, nan_samples, 3, 0.01, "gal", NULL, &r) == RUNSAFE_E_INVALID);
  printf("NaN sample: %s\n", runsafe_last_error());
  CHECK(runsafe_assess_motion(e, NULL, 0.8, ok_samples, 1, 0.01, "gal", NULL, &r) == RUNSAFE_E_INVALID);
  CHECK(runsafe_assess_motion(e, NULL, 0.8, ok_samples, 3, -0.01, "gal", NULL, &r) == RUNSAFE_E_INVALID);
  CHECK(r == NULL);

  /* Records: a missing file is a data error naming it; a bad dt is the caller's. */
  CHECK(runsafe_assess_record(e, NULL, 0.8, "/nonexistent/rec.at2", NULL, NULL, 0.0, &r) == RUNSAFE_E_DATA);
  printf("missing record: %s\n", runsafe_last_error());
  CHECK(contains(runsafe_last_error(), "/nonexistent/rec.at2"));
  CHECK(runsafe_assess_record(e, NULL, 0.8, "x.txt", NULL, NULL, nan(""), &r) == RUNSAFE_E_INVALID);
  CHECK(runsafe_assess_record(e, NULL, 0.8, "x.txt", NULL, "parsecs", 0.0, &r) == RUNSAFE_E_INVALID);

  /* Engine options: uninitialised struct, unusable edition directory, bad enum. */
  memset(&o, 0, sizeof o);
  CHECK(runsafe_engine_create(&o, &bad) == RUNSAFE_E_INVALID && bad == NULL);
  CHECK(contains(runsafe_last_error(), "runsafe_engine_options_init"));
  CHECK_OK(runsafe_engine_options_init(&o));
  o.provisions_dir = "/nonexistent/provisions";
  CHECK(runsafe_engine_create(&o, &bad) == RUNSAFE_E_DATA && bad == NULL);
  printf("bad provisions dir: %s\n", runsafe_last_error());
  CHECK(contains(runsafe_last_error(), "/nonexistent/provisions"));
  CHECK_OK(runsafe_engine_options_init(&o));
  o.plugin_sources = (runsafe_plugin_sources)7;
  CHECK(runsafe_engine_create(&o, &bad) == RUNSAFE_E_INVALID);
  CHECK(contains(runsafe_last_error(), "options->plugin_sources is 7"));
  CHECK_OK(runsafe_engine_options_init(&o));
  o.plugin_dir_count = 1;
  CHECK(runsafe_engine_create(&o, &bad) == RUNSAFE_E_NULL);

  /* A missing ground-class directory is allowed; class requests then give an error verdict. */
  {
    char provisions[2048];
    snprintf(provisions, sizeof provisions, "%s/provisions", source_dir);
    CHECK_OK(runsafe_engine_options_init(&o));
    o.provisions_dir = provisions;
    o.ground_dir = "/nonexistent/ground";
    o.plugin_sources = RUNSAFE_PLUGINS_BUILTIN_ONLY;
    CHECK_OK(runsafe_engine_create(&o, &bad));
    CHECK_OK(runsafe_assess_class(bad, NULL, "G3", "L1", 0.8, &r));
    if (r != NULL) {
      CHECK_OK(runsafe_result_verdict(r, &v));
      CHECK(v == RUNSAFE_VERDICT_ERROR);
      CHECK_OK(runsafe_result_message(r, &s));
      printf("no ground dir: %s\n", s);
      runsafe_result_destroy(r);
    }
    runsafe_engine_destroy(bad);
  }

  /* Names. */
  CHECK(strcmp(runsafe_status_name(RUNSAFE_E_NO_VALUE), "no value") == 0);
  CHECK(strcmp(runsafe_status_name((runsafe_status)99), "unknown") == 0);
  CHECK(strcmp(runsafe_verdict_name(RUNSAFE_VERDICT_NOT_APPLICABLE), "not_applicable") == 0);
  CHECK(strcmp(runsafe_data_status_name(RUNSAFE_DATA_TRANSCRIBED_UNVERIFIED), "transcribed-unverified") == 0);
  CHECK(strcmp(runsafe_data_status_name(RUNSAFE_DATA_NONE), "none") == 0);
  CHECK(strcmp(runsafe_verdict_name((runsafe_verdict)42), "unknown") == 0);
  CHECK(strcmp(runsafe_data_status_name((runsafe_data_status)-7), "unknown") == 0);
  runsafe_engine_destroy(e);
}

/* Issue 23: warnings travel (N1); handles, lengths and UTF-8 are checked (N12). */
void test_handles(void) {
  char record[2048];
  size_t count = 0, n = 0, i;
  double dt = 0.0;
  double* samples;
  const char* w = NULL;
  const char* json = NULL;
  runsafe_verdict v = RUNSAFE_VERDICT_ERROR;
  runsafe_engine* e = make_engine(RUNSAFE_PLUGINS_BUILTIN_ONLY);
  runsafe_engine* strict = NULL;
  runsafe_engine_options o;
  runsafe_result* r = NULL;
  runsafe_result* freed = NULL;
  char* garbage;
  char* longname;
  if (e == NULL) return;
  snprintf(record, sizeof record, "%s/data/records/eqsig_test_motion/test_motion_dt0p01.txt", source_dir);
  samples = read_eqsig(record, &count, &dt);
  CHECK(samples != NULL && count > 2);
  if (samples == NULL) return;
  /* m/s² samples declared as gal: a PASS 100x too weak, with its PGA warning readable here. */
  CHECK_OK(runsafe_assess_motion(e, NULL, 0.8, samples, count, dt, "gal", "eqsig.txt", &r));
  CHECK_OK(runsafe_result_verdict(r, &v));
  CHECK(v == RUNSAFE_VERDICT_PASS);
  CHECK_OK(runsafe_result_warning_count(r, &n));
  CHECK(n == 1);
  CHECK_OK(runsafe_result_warning(r, 0, &w));
  printf("warning: %s\n", w);
  CHECK(contains(w, "check its unit"));
  CHECK(runsafe_result_warning(r, 1, &w) == RUNSAFE_E_INVALID);
  /* A strict engine makes the same request an error verdict. */
  CHECK_OK(runsafe_engine_options_init(&o));
  o.plugin_sources = RUNSAFE_PLUGINS_BUILTIN_ONLY;
  o.strict = 1;
  CHECK_OK(runsafe_engine_create(&o, &strict));
  if (strict != NULL) {
    runsafe_result* s = NULL;
    CHECK_OK(runsafe_assess_motion(strict, NULL, 0.8, samples, count, dt, "gal", "eqsig.txt", &s));
    CHECK_OK(runsafe_result_verdict(s, &v));
    CHECK(v == RUNSAFE_VERDICT_ERROR);
    runsafe_result_destroy(s);
    runsafe_engine_destroy(strict);
  }
  /* A freed result, a double free and a garbage handle are refused, never read. */
  freed = r;
  runsafe_result_destroy(r);
  CHECK(runsafe_result_verdict(freed, &v) == RUNSAFE_E_INVALID);
  printf("freed: %s\n", runsafe_last_error());
  runsafe_result_destroy(freed); /* ignored */
  CHECK(contains(runsafe_last_error(), "not a live result handle"));
  garbage = (char*)malloc(4096);
  if (garbage != NULL) {
    memset(garbage, 0x41, 4096);
    CHECK(runsafe_result_verdict((runsafe_result*)garbage, &v) == RUNSAFE_E_INVALID);
    CHECK(runsafe_assess_class((runsafe_engine*)garbage, NULL, "G3", "L1", 0.8, &r) == RUNSAFE_E_INVALID);
    runsafe_engine_destroy((runsafe_engine*)garbage); /* ignored: not a live engine */
    free(garbage);
  }
  /* Over-long strings are refused by length, not echoed; a non-UTF-8 source is escaped. */
  longname = (char*)malloc(100001);
  if (longname != NULL) {
    memset(longname, 'x', 100000);
    longname[100000] = '\0';
    CHECK(runsafe_assess_class(e, longname, "G3", "L1", 0.8, &r) == RUNSAFE_E_INVALID);
    CHECK(strlen(runsafe_last_error()) < 200);
    free(longname);
  }
  CHECK_OK(runsafe_assess_motion(e, NULL, 0.8, samples, count, dt, "m/s2", "caf\xe9\x83.txt", &r));
  CHECK_OK(runsafe_result_trace_json(r, &json, NULL));
  CHECK(contains(json, "caf\\\\xE9\\\\x83.txt"));
  CHECK_OK(runsafe_result_warning_count(r, &n));
  for (i = 0; i < n; ++i) CHECK_OK(runsafe_result_warning(r, i, &w));
  runsafe_result_destroy(r);
  free(samples);
  runsafe_engine_destroy(e);
  CHECK(runsafe_engine_default_edition(e, &w) == RUNSAFE_E_INVALID); /* a destroyed engine */
}

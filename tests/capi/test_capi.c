/* Tests of the C API, compiled as C99 (-std=c99 -pedantic -Werror): the numbers and the trace
 * equal the CLI's for the same request, bit for bit, and every error path gives a status code
 * and a message.
 *
 *   test_capi MODE CLI SOURCE_DIR WORK_DIR
 *   MODE: default-job | record | errors | threads | handles | compare | version MAJOR.MINOR.PATCH
 *
 * This file has main, the comparisons with the CLI, threads, version and compare; the refusals
 * (errors) and issue 23's handles are in test_capi_errors.c (shared helpers: test_capi.h).
 *
 * The CLI is run by system() with --json into WORK_DIR; its trace is the reference. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "test_capi.h"

int failures = 0;

const char* cli_path;
const char* source_dir;
const char* work_dir;

static char* read_file(const char* path, size_t* length) {
  FILE* f = fopen(path, "rb");
  char* buf;
  long n;
  if (f == NULL) return NULL;
  if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
    fclose(f);
    return NULL;
  }
  buf = (char*)malloc((size_t)n + 1);
  if (buf == NULL || fread(buf, 1, (size_t)n, f) != (size_t)n) {
    free(buf);
    fclose(f);
    return NULL;
  }
  buf[n] = '\0';
  fclose(f);
  if (length != NULL) *length = (size_t)n;
  return buf;
}

/* Runs the CLI with `args` and --json OUT; returns its exit code (-1: did not run). */
static int run_cli(const char* args, const char* out) {
  char cmd[4096];
  int rc;
  snprintf(cmd, sizeof cmd, "\"%s\" check %s --provisions \"%s/provisions\" --ground-dir \"%s/ground_classes\" "
                            "--json \"%s\" --quiet",
           cli_path, args, source_dir, source_dir, out);
  remove(out);
  rc = system(cmd);
  if (rc == -1 || !WIFEXITED(rc)) return -1;
  return WEXITSTATUS(rc);
}

/* The number after `"key": ` in the "verdict" object of a trace (which comes before "motions",
 * whose entries also have a "response"). strtod reads the shortest round-trip form exactly. */
static double verdict_number(const char* json, const char* key) {
  char pattern[64];
  const char* v = strstr(json, "\"verdict\": {");
  const char* p;
  if (v == NULL) return nan("");
  snprintf(pattern, sizeof pattern, "\"%s\": ", key);
  p = strstr(v, pattern);
  if (p == NULL) return nan("");
  return strtod(p + strlen(pattern), NULL);
}

/* Copies the string value after `"key": "` (first occurrence) into out. */
static int json_string(const char* json, const char* key, char* out, size_t size) {
  char pattern[64];
  const char* p;
  size_t n = 0;
  snprintf(pattern, sizeof pattern, "\"%s\": \"", key);
  p = strstr(json, pattern);
  if (p == NULL) return 0;
  p += strlen(pattern);
  while (p[n] != '"' && p[n] != '\0' && n + 1 < size) {
    out[n] = p[n];
    ++n;
  }
  out[n] = '\0';
  return 1;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* The verdict's numbers equal the CLI trace's, bit for bit. */
static void compare_numbers(const runsafe_result* r, const char* cli_json, const char* label) {
  static const char* const keys[4] = {"response", "limit", "utilisation", "margin"};
  double mine[4] = {0, 0, 0, 0};
  int i;
  CHECK_OK(runsafe_result_response(r, &mine[0]));
  CHECK_OK(runsafe_result_limit(r, &mine[1]));
  CHECK_OK(runsafe_result_utilisation(r, &mine[2]));
  CHECK_OK(runsafe_result_margin(r, &mine[3]));
  for (i = 0; i < 4; ++i) {
    const double cli = verdict_number(cli_json, keys[i]);
    printf("%s %-11s C API %.17g  CLI %.17g\n", label, keys[i], mine[i], cli);
    CHECK(isfinite(cli));
    CHECK(same_bits(mine[i], cli));
  }
}

runsafe_engine* make_engine(runsafe_plugin_sources sources) {
  char provisions[2048], ground[2048];
  runsafe_engine_options o;
  runsafe_engine* e = NULL;
  snprintf(provisions, sizeof provisions, "%s/provisions", source_dir);
  snprintf(ground, sizeof ground, "%s/ground_classes", source_dir);
  CHECK_OK(runsafe_engine_options_init(&o));
  o.provisions_dir = provisions;
  o.ground_dir = ground;
  o.plugin_sources = sources;
  CHECK_OK(runsafe_engine_create(&o, &e));
  CHECK(e != NULL);
  return e;
}

/* The README's default job: G3, L1, T_eq = 0.8 s, default edition, built-in plugins. */
static void test_default_job(void) {
  char out[2048], field[256];
  char* cli_json;
  size_t cli_len = 0, len = 0, n = 0, i;
  int code, applicable = -1, indicative = -1;
  const char *json = NULL, *unit = NULL, *index = NULL, *edition = NULL, *message = NULL, *vehicle = NULL;
  const char* title = NULL;
  runsafe_engine* e = make_engine(RUNSAFE_PLUGINS_BUILTIN_ONLY);
  runsafe_result* r = NULL;
  runsafe_verdict v = RUNSAFE_VERDICT_ERROR;
  runsafe_data_status limit_status = RUNSAFE_DATA_NONE, spectrum_status = RUNSAFE_DATA_NONE;

  snprintf(out, sizeof out, "%s/capi_default_job.json", work_dir);
  code = run_cli("--ground G3 --level L1 --teq 0.8 --builtin-plugins", out);
  cli_json = read_file(out, &cli_len);
  CHECK(cli_json != NULL);
  if (cli_json == NULL || e == NULL) return;

  CHECK_OK(runsafe_assess_class(e, NULL, "G3", "L1", 0.8, &r));
  CHECK(r != NULL);
  if (r == NULL) return;
  CHECK_OK(runsafe_result_verdict(r, &v));
  printf("default job: CLI exit %d, C API verdict %s\n", code, runsafe_verdict_name(v));
  CHECK(code == (int)v); /* the CLI exit code is the verdict */
  CHECK(v == RUNSAFE_VERDICT_PASS || v == RUNSAFE_VERDICT_FAIL);
  CHECK(json_string(cli_json, "status", field, sizeof field) && strcmp(field, runsafe_verdict_name(v)) == 0);
  CHECK_OK(runsafe_result_applicable(r, &applicable));
  CHECK(applicable == 1);

  compare_numbers(r, cli_json, "default job");

  CHECK_OK(runsafe_result_trace_json(r, &json, &len));
  CHECK(json != NULL && len == strlen(json));
  CHECK(len == cli_len && memcmp(json, cli_json, len) == 0); /* the whole trace, byte for byte */

  CHECK_OK(runsafe_result_unit(r, &unit));
  CHECK(json_string(cli_json, "unit", field, sizeof field) && strcmp(unit, field) == 0);
  CHECK_OK(runsafe_result_index(r, &index));
  CHECK(json_string(cli_json, "index", field, sizeof field) && strcmp(index, field) == 0);
  CHECK_OK(runsafe_result_edition(r, &edition));
  CHECK(json_string(cli_json, "edition", field, sizeof field) && strcmp(edition, field) == 0);
  /* The car behind the limit: the default edition names one, as its trace's edition.vehicle. */
  CHECK_OK(runsafe_result_vehicle(r, &vehicle));
  CHECK(vehicle != NULL && vehicle[0] != '\0');
  CHECK(json_string(cli_json, "vehicle", field, sizeof field) && strcmp(vehicle, field) == 0);
  printf("default job: vehicle behind the limit: %s\n", vehicle);
  /* What the limit rests on, as check prints it beside the verdict: the trace's edition.title. */
  CHECK_OK(runsafe_result_edition_title(r, &title));
  CHECK(title != NULL && strstr(title, "derived by runsafe") != NULL);
  CHECK(json_string(cli_json, "title", field, sizeof field) && strcmp(title, field) == 0);
  CHECK_OK(runsafe_result_message(r, &message));
  CHECK(json_string(cli_json, "message", field, sizeof field) && strcmp(message, field) == 0);
  printf("default job: %s %s, edition %s: %s\n", index, unit, edition, message);

  /* Data status: the edition's limit and the G3 L1 spectra, as the trace's "data_status" says. */
  CHECK_OK(runsafe_result_limit_status(r, &limit_status));
  CHECK_OK(runsafe_result_spectrum_status(r, &spectrum_status));
  CHECK(limit_status != RUNSAFE_DATA_NONE && spectrum_status != RUNSAFE_DATA_NONE);
  {
    const char* ds = strstr(cli_json, "\"data_status\": {");
    CHECK(ds != NULL);
    if (ds != NULL) {
      CHECK(json_string(ds, "edition", field, sizeof field) &&
            strcmp(field, runsafe_data_status_name(limit_status)) == 0);
      CHECK(json_string(ds, "ground_class", field, sizeof field) &&
            strcmp(field, runsafe_data_status_name(spectrum_status)) == 0);
    }
  }
  printf("default job: limit %s, spectra %s\n", runsafe_data_status_name(limit_status),
         runsafe_data_status_name(spectrum_status));
  CHECK_OK(runsafe_result_indicative(r, &indicative));
  CHECK(indicative == (strstr(cli_json, "\"indicative\": true") != NULL));
  CHECK_OK(runsafe_result_indicative_reason_count(r, &n));
  CHECK((n > 0) == (indicative == 1));
  for (i = 0; i < n; ++i) {
    const char* reason = NULL;
    CHECK_OK(runsafe_result_indicative_reason(r, i, &reason));
    CHECK(reason != NULL && strstr(cli_json, reason) != NULL);
  }
  {
    const char* reason = NULL;
    CHECK(runsafe_result_indicative_reason(r, n, &reason) == RUNSAFE_E_INVALID && reason == NULL);
  }
  {
    const char* id = NULL;
    CHECK_OK(runsafe_engine_default_edition(e, &id));
    CHECK(id != NULL && strcmp(id, edition) == 0);
  }

  /* The same request again (cached responses) gives the same trace. */
  {
    runsafe_result* again = NULL;
    const char* json2 = NULL;
    CHECK_OK(runsafe_assess_class(e, "", "G3", "", 0.8, &again));
    CHECK_OK(runsafe_result_trace_json(again, &json2, NULL));
    CHECK(json2 != NULL && strcmp(json2, json) == 0);
    runsafe_result_destroy(again);
  }
  runsafe_engine_destroy(e); /* a result outlives its engine */
  CHECK_OK(runsafe_result_trace_json(r, &json, NULL));
  CHECK(strcmp(json, cli_json) == 0);
  runsafe_result_destroy(r);
  free(cli_json);
}

/* Reads an eqsig text record: name line, "npts dt" line, one value a line. */
double* read_eqsig(const char* path, size_t* count, double* dt) {
  FILE* f = fopen(path, "r");
  char line[256];
  unsigned long npts = 0;
  size_t n, i;
  double* v;
  if (f == NULL) return NULL;
  if (fgets(line, sizeof line, f) == NULL || fscanf(f, "%lu %lf", &npts, dt) != 2 || npts == 0) {
    fclose(f);
    return NULL;
  }
  n = (size_t)npts;
  v = (double*)malloc(n * sizeof *v);
  for (i = 0; v != NULL && i < n; ++i) {
    if (fscanf(f, "%lf", &v[i]) != 1) {
      free(v);
      v = NULL;
    }
  }
  fclose(f);
  *count = n;
  return v;
}

/* A user motion from a shipped record (eqsig test motion, m/s2), with the plugin modules of the
 * build tree (default plugin sources, as the CLI): through the kernel's reader the trace is the
 * CLI's byte for byte; as samples + dt + units the numbers and the samples' SHA-256 are. */
static void test_record(void) {
  char record[2048], out[2048], cli_sha[128], mine_sha[128], field[256];
  char* cli_json;
  const char* json = NULL;
  size_t cli_len = 0, len = 0, count = 0;
  double dt = 0.0;
  double* samples;
  int code;
  runsafe_engine* e = make_engine(RUNSAFE_PLUGINS_DYNAMIC_THEN_BUILTIN);
  runsafe_result* r = NULL;
  runsafe_verdict v = RUNSAFE_VERDICT_ERROR;
  runsafe_data_status st = RUNSAFE_DATA_PRINTED;

  snprintf(record, sizeof record, "%s/data/records/eqsig_test_motion/test_motion_dt0p01.txt", source_dir);
  snprintf(out, sizeof out, "%s/capi_record.json", work_dir);
  {
    char args[4096];
    snprintf(args, sizeof args, "--teq 0.8 --motion \"%s\" --motion-units m/s2", record);
    code = run_cli(args, out);
  }
  cli_json = read_file(out, &cli_len);
  CHECK(cli_json != NULL);
  if (cli_json == NULL || e == NULL) return;

  CHECK_OK(runsafe_assess_record(e, NULL, 0.8, record, NULL, "m/s2", 0.0, &r));
  if (r == NULL) return;
  CHECK_OK(runsafe_result_verdict(r, &v));
  printf("record: CLI exit %d, C API verdict %s\n", code, runsafe_verdict_name(v));
  CHECK(code == (int)v);
  CHECK(v == RUNSAFE_VERDICT_PASS || v == RUNSAFE_VERDICT_FAIL);
  compare_numbers(r, cli_json, "record");
  CHECK_OK(runsafe_result_trace_json(r, &json, &len));
  CHECK(len == cli_len && memcmp(json, cli_json, len) == 0);
  CHECK(strstr(json, "\"builtin\": false") != NULL); /* a plugin module was loaded, as by the CLI */
  CHECK_OK(runsafe_result_spectrum_status(r, &st));
  CHECK(st == RUNSAFE_DATA_NONE); /* no ground class with a user motion */
  runsafe_result_destroy(r);
  r = NULL;

  samples = read_eqsig(record, &count, &dt);
  CHECK(samples != NULL && count > 2);
  if (samples != NULL) {
    CHECK_OK(runsafe_assess_motion(e, NULL, 0.8, samples, count, dt, "m/s2", "test_motion_dt0p01.txt", &r));
    free(samples);
  }
  if (r != NULL) {
    CHECK_OK(runsafe_result_verdict(r, &v));
    CHECK(code == (int)v);
    compare_numbers(r, cli_json, "samples");
    CHECK_OK(runsafe_result_trace_json(r, &json, NULL));
    CHECK(json_string(cli_json, "samples_sha256", cli_sha, sizeof cli_sha));
    CHECK(json_string(json, "samples_sha256", mine_sha, sizeof mine_sha));
    printf("samples sha256 C API %s\n               CLI   %s\n", mine_sha, cli_sha);
    CHECK(strlen(cli_sha) == 64 && strcmp(cli_sha, mine_sha) == 0);
    CHECK(json_string(json, "source", field, sizeof field) && strcmp(field, "test_motion_dt0p01.txt") == 0);
    CHECK(json_string(json, "file_sha256", field, sizeof field) && field[0] == '\0'); /* no file */
    runsafe_result_destroy(r);
  }
  runsafe_engine_destroy(e);
  free(cli_json);
}

int contains(const char* text, const char* part) { return text != NULL && strstr(text, part) != NULL; }


/* Threads: engines on two threads, and one engine shared by both (its lock serialises them),
 * give the same trace; each thread has its own last error. */
struct job {
  runsafe_engine* engine; /* NULL: make one */
  char json[1 << 16];
  int ok;
  int error_isolated;
};

static void* thread_main(void* arg) {
  struct job* j = (struct job*)arg;
  runsafe_engine* e = j->engine != NULL ? j->engine : make_engine(RUNSAFE_PLUGINS_BUILTIN_ONLY);
  runsafe_result* r = NULL;
  const char* json = NULL;
  int k;
  j->ok = 0;
  for (k = 0; k < 3 && e != NULL; ++k) {
    if (runsafe_assess_class(e, NULL, "G3", "L1", 0.8, &r) != RUNSAFE_OK) break;
    j->ok = runsafe_result_trace_json(r, &json, NULL) == RUNSAFE_OK && strlen(json) < sizeof j->json;
    if (j->ok) strcpy(j->json, json);
    runsafe_result_destroy(r);
    if (!j->ok) break;
  }
  j->error_isolated = strcmp(runsafe_last_error(), "") == 0; /* the main thread's error is not ours */
  if (j->engine == NULL) runsafe_engine_destroy(e);
  return NULL;
}

static void test_threads(void) {
  static struct job jobs[4];
  pthread_t t[4];
  int i;
  runsafe_engine* shared = make_engine(RUNSAFE_PLUGINS_BUILTIN_ONLY);
  runsafe_result* r = NULL;
  CHECK(runsafe_assess_class(NULL, NULL, "G3", "L1", 0.8, &r) == RUNSAFE_E_NULL); /* an error here */
  for (i = 0; i < 4; ++i) {
    jobs[i].engine = i < 2 ? NULL : shared;
    CHECK(pthread_create(&t[i], NULL, thread_main, &jobs[i]) == 0);
  }
  for (i = 0; i < 4; ++i) CHECK(pthread_join(t[i], NULL) == 0);
  CHECK(contains(runsafe_last_error(), "engine is NULL")); /* still ours */
  for (i = 0; i < 4; ++i) {
    CHECK(jobs[i].ok == 1);
    CHECK(jobs[i].error_isolated == 1);
    CHECK(strcmp(jobs[i].json, jobs[0].json) == 0);
  }
  CHECK(contains(jobs[0].json, "\"schema\": \"runsafe-trace/1\""));
  runsafe_engine_destroy(shared);
}

static void test_version(const char* expected) {
  int major = -1, minor = -1, patch = -1;
  const char* text = NULL;
  char built[64];
  CHECK_OK(runsafe_version(&major, &minor, &patch, &text));
  snprintf(built, sizeof built, "%d.%d.%d", major, minor, patch);
  printf("version %s (%s), C API %d\n", text, built, RUNSAFE_C_API_VERSION);
  CHECK(text != NULL && strcmp(text, expected) == 0);
  CHECK(strcmp(built, expected) == 0);
}

/* runsafe_compare: `runsafe compare --all`, its rows' words in the options' language (en by
 * default, ja as `compare --lang ja` and /api/compare's `lang`), the traces the CLI's bytes in both. */
static void test_compare(void) {
  char out[2048], cmd[8192];
  char* cli_json;
  size_t cli_len = 0, len = 0;
  int rc;
  const char *en = NULL, *ja = NULL, *traces = NULL, *traces_ja = NULL;
  runsafe_engine* e = make_engine(RUNSAFE_PLUGINS_BUILTIN_ONLY);
  runsafe_compare_options o;
  runsafe_comparison *ce = NULL, *cj = NULL, *bad = NULL;

  snprintf(out, sizeof out, "%s/capi_compare.json", work_dir);
  snprintf(cmd, sizeof cmd, "\"%s\" compare --all --ground G3 --teq 0.8 --builtin-plugins --provisions \"%s/provisions\" "
                            "--ground-dir \"%s/ground_classes\" --json \"%s\" >/dev/null",
           cli_path, source_dir, source_dir, out);
  remove(out);
  rc = system(cmd);
  CHECK(rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) <= 2);
  cli_json = read_file(out, &cli_len);
  CHECK(cli_json != NULL);
  if (cli_json == NULL || e == NULL) return;

  CHECK_OK(runsafe_compare(e, "G3", 0.8, NULL, &ce)); /* no options: English, level L1 */
  CHECK_OK(runsafe_comparison_json(ce, &en, &len));
  CHECK(en != NULL && len == strlen(en));
  CHECK(contains(en, "{\"rows\": [{\"comparison\":\"SI = "));
  CHECK(contains(en, "\"verdict\":\"PASS\""));
  CHECK(!contains(en, "\xe5\x90\x88\xe6\xa0\xbc")); /* 合格 */
  traces = strstr(en, ",\n\"traces\": ");
  CHECK(traces != NULL);
  if (traces != NULL) {
    traces += strlen(",\n\"traces\": ");
    CHECK(strlen(traces) == cli_len + 2 && strncmp(traces, cli_json, cli_len) == 0 && strcmp(traces + cli_len, "}\n") == 0);
  }

  CHECK_OK(runsafe_compare_options_init(&o));
  CHECK(o.size == sizeof o && o.level == NULL && o.lang == NULL);
  o.level = "L1";
  o.lang = "ja";
  CHECK_OK(runsafe_compare(e, "G3", 0.8, &o, &cj));
  CHECK_OK(runsafe_comparison_json(cj, &ja, NULL));
  printf("compare: %zu bytes in English, %zu in Japanese\n", len, ja != NULL ? strlen(ja) : 0);
  CHECK(contains(ja, "\"verdict\":\"\xe5\x90\x88\xe6\xa0\xbc\"")); /* 合格 */
  CHECK(!contains(ja, "\"verdict\":\"PASS\""));
  CHECK(contains(ja, "runsafe \xe3\x81\xab\xe3\x82\x88\xe3\x82\x8b\xe8\xa8\xb3")); /* a title's "runsafe による訳" */
  traces_ja = ja != NULL ? strstr(ja, ",\n\"traces\": ") : NULL;
  CHECK(traces != NULL && traces_ja != NULL && strcmp(traces_ja + strlen(",\n\"traces\": "), traces) == 0);

  o.lang = "de";
  CHECK(runsafe_compare(e, "G3", 0.8, &o, &bad) == RUNSAFE_E_INVALID && bad == NULL);
  CHECK(contains(runsafe_last_error(), "unknown language 'de' (choices: en, ja)"));
  o.lang = NULL;
  o.size = 0; /* not filled by runsafe_compare_options_init */
  CHECK(runsafe_compare(e, "G3", 0.8, &o, &bad) == RUNSAFE_E_INVALID && contains(runsafe_last_error(), "options->size"));
  CHECK(runsafe_compare(e, NULL, 0.8, NULL, &bad) == RUNSAFE_E_INVALID);
  CHECK(runsafe_compare(e, "G3", -1.0, NULL, &bad) == RUNSAFE_E_INVALID && bad == NULL);
  CHECK(runsafe_compare(e, "G3", 0.8, NULL, NULL) == RUNSAFE_E_NULL);
  CHECK(runsafe_compare_options_init(NULL) == RUNSAFE_E_NULL);
  runsafe_comparison_destroy(ce);
  CHECK(runsafe_comparison_json(ce, &en, NULL) == RUNSAFE_E_INVALID); /* freed: refused, not read */
  runsafe_comparison_destroy(ce);                                     /* a second destroy is ignored */
  runsafe_comparison_destroy(cj);
  runsafe_engine_destroy(e);
  free(cli_json);
}

int main(int argc, char** argv) {
  if (argc < 5) {
    fprintf(stderr, "usage: test_capi default-job|record|errors|threads|handles|compare|version CLI SOURCE_DIR WORK_DIR [VERSION]\n");
    return 64;
  }
  cli_path = argv[2];
  source_dir = argv[3];
  work_dir = argv[4];
  if (strcmp(argv[1], "default-job") == 0) test_default_job();
  else if (strcmp(argv[1], "record") == 0) test_record();
  else if (strcmp(argv[1], "errors") == 0) test_errors();
  else if (strcmp(argv[1], "threads") == 0) test_threads();
  else if (strcmp(argv[1], "handles") == 0) test_handles();
  else if (strcmp(argv[1], "compare") == 0) test_compare();
  else if (strcmp(argv[1], "version") == 0 && argc > 5) test_version(argv[5]);
  else {
    fprintf(stderr, "test_capi: unknown mode '%s'\n", argv[1]);
    return 64;
  }
  printf("%s: %d failed check(s)\n", argv[1], failures);
  return failures == 0 ? 0 : 1;
}

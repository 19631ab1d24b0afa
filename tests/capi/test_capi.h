/* What the C API tests share (test_capi.c, test_capi_errors.c: one executable, test_capi): the
 * failure count and CHECK macros, the run's arguments and the helpers both files use. C99. */
#ifndef RUNSAFE_TEST_CAPI_H
#define RUNSAFE_TEST_CAPI_H
#include <stddef.h>
#include <stdio.h>

#include "runsafe.h"

extern int failures;

#define CHECK(cond)                                                         \
  do {                                                                      \
    if (!(cond)) {                                                          \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                           \
    }                                                                       \
  } while (0)

/* A call that must succeed; prints the library's message when it does not. */
#define CHECK_OK(call)                                                                       \
  do {                                                                                       \
    runsafe_status s_ = (call);                                                              \
    if (s_ != RUNSAFE_OK) {                                                                  \
      fprintf(stderr, "%s:%d: %s -> %s: %s\n", __FILE__, __LINE__, #call, runsafe_status_name(s_), \
              runsafe_last_error());                                                         \
      ++failures;                                                                            \
    }                                                                                        \
  } while (0)

/* The arguments of the run: the CLI, the source tree, a scratch directory. */
extern const char* cli_path;
extern const char* source_dir;
extern const char* work_dir;

/* An engine on the source tree's editions and ground classes. */
runsafe_engine* make_engine(runsafe_plugin_sources sources);
/* Reads an eqsig text record: name line, "npts dt" line, one value a line (malloc'd samples). */
double* read_eqsig(const char* path, size_t* count, double* dt);
/* Whether `text` (NULL: no) contains `part`. */
int contains(const char* text, const char* part);

/* test_capi_errors.c: the refusals (errors) and issue 23's handles, lengths and UTF-8 (handles). */
void test_errors(void);
void test_handles(void);

#endif

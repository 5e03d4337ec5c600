/* check.h -- a minimal test harness for the C suite. Each CHECK states one
   fact; the program ends with the line "N passed, N failed" and exits
   non-zero if anything failed. */
#ifndef JM_CHECK_H
#define JM_CHECK_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int check_passed = 0, check_failed = 0;

#define CHECK(cond) do { if (cond) { check_passed++; } else { check_failed++; \
  fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); } } while (0)

#define CHECK_CODE(expr, code) do { int got_ = (int)(expr); if (got_ == (int)(code)) { check_passed++; } \
  else { check_failed++; fprintf(stderr, "%s:%d: %s gave %d, expected %s = %d\n", \
  __FILE__, __LINE__, #expr, got_, #code, (int)(code)); } } while (0)

static int check_summary(const char *name)
{
  printf("%s: %d passed, %d failed\n", name, check_passed, check_failed);
  return check_failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
#endif

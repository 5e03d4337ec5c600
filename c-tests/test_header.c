/* test_header.c -- what jmInclude.h promises a caller, compiled twice by
   run.sh: as C89 (-pedantic -Wwrite-strings -Werror) and as C++ (g++
   -Wall -Wextra -Werror), each time with test_header_pi.c, a second file
   that defines its own PI and MAXNAXES before the include.
   - String literals and const strings pass to jmPrintTrajectory and
     jmPerror without a diagnostic (their labels are const char[]).
   - JM_PI and JM_MAXNAXES; the legacy PI and MAXNAXES equal to them where
     the caller defines neither, and redefinable after the include with
     the 1999 header's own text; a caller's own PI and MAXNAXES kept, with
     struct jmPS the same in both files.
   - Each column holds n_T doubles, indices 0 to n_T - 1 (all read here,
     under valgrind), and segment n_T - 1 ends at the struct's end state.
   - *pTS need not be NULL on entry: its old value is never read or freed,
     overwritten on success (with NULL for jmFastestTime), kept on an
     error. */
#include "jmInclude.h"
#include "check.h"

/* The 1999 header's own definitions, repeated after the include as legacy
   code may have them: a redefinition spelled the same is no diagnostic. */
#define PI 3.1415926535897932
#define MAXNAXES 6

/* test_header_pi.c, which defines PI as 3.0f and MAXNAXES as 2. */
void caller_own_names(double *pi, double *jm_pi, int *maxnaxes, int *jm_maxnaxes, size_t *size);
int caller_reads(struct jmPS *ps, double *last_p, double *end_p);

/* The memo's 1-degree TylerB step: v_max 0.67, a_max 0.2. */
static double p0[1] = {0.}, v0[1] = {0.}, pf[1] = {1.}, vf[1] = {0.}, af[1] = {0.},
              v_max[1] = {0.67}, a_max[1] = {0.2};

static enum jmErrorCodes calc(enum jmCalc mode, double dt, double *T, struct jmPS **pps)
{
  return jmCalcTrajectory(mode, jmTylerB, dt, 1, p0, v0, pf, vf, af, 0., v_max, a_max, T, pps);
}

/* Whether the first line of what was written to f (then closed) is want:
   jmPrintTrajectory's title line. */
static int first_line_is(FILE *f, const char *want)
{
  char line[128];
  int ok;
  if (f == NULL) return 0;
  rewind(f);
  ok = fgets(line, (int)sizeof line, f) != NULL && strcmp(line, want) == 0;
  fclose(f);
  return ok;
}

int main(void)
{
  static const char label[] = "a const label";
  double T = 0., sum = 0., pi = 0., jm_pi = 0., last_p = 0., end_p = 0., p[1], v[1], a[1], dt;
  int maxnaxes = 0, jm_maxnaxes = 0, i, j, n = 0;
  size_t size = 0;
  struct jmPS *ps = NULL, *old, *out, *unset;
  char *junk;
  FILE *f;

  /* The names. */
  CHECK(JM_PI == 3.1415926535897932);
  CHECK(JM_PI == 4. * atan(1.));
  CHECK(PI == JM_PI);
  CHECK(JM_MAXNAXES == 6 && MAXNAXES == JM_MAXNAXES);
  CHECK(sizeof ps->pP / sizeof ps->pP[0] == JM_MAXNAXES);
  caller_own_names(&pi, &jm_pi, &maxnaxes, &jm_maxnaxes, &size);
  CHECK(pi == 3.);                    /* the caller's own PI stays */
  CHECK(jm_pi == JM_PI);
  CHECK(maxnaxes == 2 && jm_maxnaxes == JM_MAXNAXES);
  CHECK(size == sizeof(struct jmPS)); /* the same struct in both files */

  /* The columns: n_T doubles each, indices 0 to n_T - 1. */
  CHECK_CODE(calc(jmFastest, 0.01, &T, &ps), jmNoError);
  CHECK(ps != NULL);
  if (ps == NULL) return check_summary("test_header");
  n = ps->n_T;
  dt = ps->dt;
  CHECK(ps->nAxes == 1 && n >= 1 && fabs(n * dt - T) < 1e-9);
  CHECK(ps->pP[0] != NULL && ps->pV[0] != NULL && ps->pA[0] != NULL);
  for (i = ps->nAxes; i < JM_MAXNAXES; i++)
    CHECK(ps->pP[i] == NULL && ps->pV[i] == NULL && ps->pA[i] == NULL);
  /* Every valid index, read: valgrind reports a read past a column's end
     and a use of memory never written. */
  for (j = 0; j < n; j++) sum += ps->pP[0][j] + ps->pV[0][j] + ps->pA[0][j];
  CHECK(sum > 0. && sum < 1e6);
  /* Segment n_T - 1 ends at the end state (its parabola passes through the
     sampled end position, to an ulp here; 1e-12 is about 4,500 ulps of 1). */
  CHECK(fabs(ps->pP[0][n - 1] + ps->pV[0][n - 1] * dt + ps->pA[0][n - 1] * dt * dt / 2. - ps->pf[0]) < 1e-12);
  CHECK(fabs(ps->pf[0] - pf[0]) < 1e-12 && ps->vf[0] == 0. && ps->af[0] == 0.);
  /* One step after the end, evaluation continues from pf, vf, af. */
  CHECK_CODE(jmEvalTrajectory(ps, ps->t_first + (n + 1) * dt, p, v, a), jmNoError);
  CHECK(p[0] == ps->pf[0] && v[0] == 0. && a[0] == 0.);
  /* The other file reads the same struct: JM_MAXNAXES axes there too. */
  CHECK(caller_reads(ps, &last_p, &end_p) == JM_MAXNAXES);
  CHECK(last_p == ps->pP[0][n - 1] && end_p == ps->pf[0]);

  /* String literals and a const array as labels. */
  f = tmpfile();
  CHECK_CODE(jmPrintTrajectory(f, ps, "a literal label", 1), jmNoError);
  CHECK(first_line_is(f, "jmPrintTrajectory: a literal label\n"));
  f = tmpfile();
  CHECK_CODE(jmPrintTrajectory(f, ps, label, 1), jmNoError);
  CHECK(first_line_is(f, "jmPrintTrajectory: a const label\n"));
  CHECK_CODE(jmPerror(jmcNegDtError, "test_header: a literal label"), jmNoError);
  CHECK_CODE(jmPerror(jmFailed, label), jmNoError);

  /* *pTS non-NULL on entry: a struct of the caller's. */
  old = ps;
  out = old;
  CHECK_CODE(calc(jmFastest, 0.02, &T, &out), jmNoError);
  CHECK(out != NULL && out != old && out->dt == 0.02);
  CHECK(old->n_T == n && old->pP[0][n - 1] == last_p);  /* untouched, not freed */
  CHECK_CODE(jmFreeTrajectory(&out), jmNoError);
  out = old;
  CHECK_CODE(calc(jmFastestTime, 0.01, &T, &out), jmNoError);
  CHECK(out == NULL);
  out = old;
  CHECK_CODE(calc(jmFastest, -0.01, &T, &out), jmcNegDtError);
  CHECK(out == old);
  CHECK(old->n_T == n && old->pP[0][0] == ps->pP[0][0]);
  /* A pointer to no struct, a 1-byte block: nothing of it is read (valgrind
     would report reading a struct there) and it is not freed (the free
     below would then be a second one). */
  junk = (char *)malloc(1);
  CHECK(junk != NULL);
  out = (struct jmPS *)(void *)junk;
  CHECK_CODE(calc(jmFastest, 0.01, &T, &out), jmNoError);
  CHECK(out != NULL && out != (struct jmPS *)(void *)junk && out->n_T == n);
  CHECK_CODE(jmFreeTrajectory(&out), jmNoError);
  free(junk);
  /* Never set: the old value is not read (valgrind reports a branch on,
     or a dereference of, an uninitialised value). */
  CHECK_CODE(calc(jmFastest, 0.01, &T, &unset), jmNoError);
  CHECK(unset != NULL && unset->n_T == n);
  CHECK_CODE(jmFreeTrajectory(&unset), jmNoError);

  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);
  CHECK(ps == NULL);
#ifdef __cplusplus
  return check_summary("test_header (C++)");
#else
  return check_summary("test_header");
#endif
}

/* test_errors.c -- every error path of the C API, with its exact code, and
   the exact jmStrError text of all 57 codes (the memo's 49, the online
   planner's three and the limited generator's five) and of unknown
   numbers. */
#define _POSIX_C_SOURCE 200809L
#include <unistd.h>
#include "jmInclude.h"
#include "check.h"

static double p0[MAXNAXES], v0[MAXNAXES], pf[MAXNAXES], vf[MAXNAXES], af[MAXNAXES],
              v_max[MAXNAXES], a_max[MAXNAXES], P[MAXNAXES], zeta[MAXNAXES];

/* The 1-degree step on every axis, v_max 0.67, a_max 0.2, P = 1, zeta = 0. */
static void reset(void)
{
  int i;
  for (i = 0; i < MAXNAXES; i++) {
    p0[i] = 0.; v0[i] = 0.; pf[i] = 1.; vf[i] = 0.; af[i] = 0.;
    v_max[i] = 0.67; a_max[i] = 0.2; P[i] = 1.; zeta[i] = 0.;
  }
}

static struct jmPS *const SENTINEL = (struct jmPS *)&p0;

/* One call of each generator; *pTS starts as a sentinel so we can check that
   errors leave it alone and successes are freed. */
static int calc(int mode, int funct, double dt, int n, double tf, double T)
{
  struct jmPS *ps = SENTINEL;
  double t = T;
  int s = (int)jmCalcTrajectory((enum jmCalc)mode, (enum jmFunct)funct, dt, n, p0, v0, pf, vf, af,
                                tf, v_max, a_max, &t, &ps);
  if (s == jmNoError && ps != NULL) jmFreeTrajectory(&ps);
  else if (s != jmNoError) CHECK(ps == SENTINEL);
  return s;
}

static int posi(int mode, int funct, double dt, int n, double tf, double T)
{
  struct jmPS *ps = SENTINEL;
  double t = T;
  int s = (int)jmPosicastTrajectory((enum jmCalc)mode, (enum jmFunct)funct, dt, n, p0, v0, pf, vf, af,
                                    tf, v_max, a_max, P, zeta, &t, &ps);
  if (s == jmNoError && ps != NULL) jmFreeTrajectory(&ps);
  else if (s != jmNoError) CHECK(ps == SENTINEL);
  return s;
}

static void test_generators(void)
{
  double nan = 0. / 0., inf = 1. / 0., T = 0.;
  struct jmPS *ps = NULL;
  int m;

  reset();
  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmNoError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmNoError);
  /* nAxes */
  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 0, 0., 0.), jmcNAxesError);
  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 7, 0., 0.), jmcNAxesError);
  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, -1, 0., 0.), jmcNAxesError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 0, 0., 0.), jmpNAxesError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 7, 0., 0.), jmpNAxesError);
  /* modes: the private ones and out-of-range ints */
  for (m = -2; m < 12; m++) {
    if (m == jmFastest || m == jmFastestTime || m == jmSpecifyTime) continue;
    CHECK_CODE(calc(m, jmTylerA, 0.1, 1, 0., 5.), jmcUnrecMode1Error);
    CHECK_CODE(calc(m, jmTylerA, 0.1, 2, 0., 5.), jmcUnrecMode2Error);
    CHECK_CODE(posi(m, jmTylerA, 0.1, 1, 0., 5.), jmpUnrecMode1Error);
    CHECK_CODE(posi(m, jmTylerA, 0.1, 3, 0., 5.), jmpUnrecMode2Error);
  }
  CHECK_CODE(calc(2147483647, jmTylerA, 0.1, 1, 0., 5.), jmcUnrecMode1Error);
  /* functions */
  CHECK_CODE(calc(jmFastest, 5, 0.1, 1, 0., 0.), jmcFunctEnumError);
  CHECK_CODE(calc(jmFastest, -1, 0.1, 1, 0., 0.), jmcFunctEnumError);
  CHECK_CODE(posi(jmFastest, 99, 0.1, 1, 0., 0.), jmcFunctEnumError);
  /* NULL pointers */
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, NULL, v0, pf, vf, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, NULL, pf, vf, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, NULL, vf, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, NULL, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, NULL, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., NULL, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, NULL, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, NULL, &ps), jmcBadTError);
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, &T, NULL), jmcTSAlocError);
  CHECK_CODE(jmPosicastTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, NULL, zeta, &T, &ps), jmpNAxesError);
  CHECK_CODE(jmPosicastTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, P, NULL, &T, &ps), jmpNAxesError);
  CHECK_CODE(jmPosicastTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, P, zeta, NULL, &ps), jmpBadTError);
  CHECK_CODE(jmPosicastTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, P, zeta, &T, NULL), jmpTSAlocError);
  CHECK(ps == NULL);
  /* dt */
  CHECK_CODE(calc(jmFastest, jmTylerA, 0., 1, 0., 0.), jmcNegDtError);
  CHECK_CODE(calc(jmFastest, jmTylerA, -0.1, 1, 0., 0.), jmcNegDtError);
  CHECK_CODE(calc(jmFastest, jmTylerA, nan, 1, 0., 0.), jmcNegDtError);
  CHECK_CODE(calc(jmFastest, jmTylerA, inf, 1, 0., 0.), jmcNegDtError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0., 1, 0., 0.), jmpNegDtError);
  /* limits, checked on the second axis too */
  reset(); v_max[1] = 0.;   CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 2, 0., 0.), jmcNegVmaxError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 2, 0., 0.), jmpNegVmaxError);
  reset(); v_max[0] = nan;  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmcNegVmaxError);
  reset(); v_max[0] = inf;  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmcNegVmaxError);
  reset(); a_max[0] = -1.;  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmcNegAmaxError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpNegAmaxError);
  reset(); v0[0] = 0.7;     CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmcV0BigError);
  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmcVOBigError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpV0BigError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpVOBigError);
  reset(); v0[0] = nan;     CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmcV0BigError);
  reset(); vf[0] = -0.7;    CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmcVfBigError);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpVfBigError);
  reset(); af[0] = 0.3;     CHECK_CODE(calc(jmFastest, jmTylerB, 0.1, 1, 5., 0.), jmcAfBigError);
  CHECK_CODE(posi(jmFastest, jmTylerB, 0.1, 1, 5., 0.), jmpAfBigError);
  reset(); af[0] = 0.2;     CHECK_CODE(calc(jmFastest, jmTylerC, 0.1, 1, 0., 0.), jmcAfBigError);
  reset(); af[0] = 0.01;    CHECK_CODE(calc(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmcAfNonzeroError);
  CHECK_CODE(calc(jmFastest, jmTylerC, 0.1, 1, 0., 0.), jmNoError);
  reset(); p0[0] = nan;     CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmFailed);
  reset(); pf[0] = inf;     CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmFailed);
  reset();                  CHECK_CODE(calc(jmFastest, jmTylerA, 0.1, 1, nan, 0.), jmFailed);
  /* Posicast's own parameters */
  reset(); P[0] = -1.;      CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpNegP0Error);
  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpNegPOError);
  reset(); P[0] = nan;      CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpNegP0Error);
  reset(); zeta[0] = -0.1;  CHECK_CODE(posi(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmpNegZetaError);
  /* specified times */
  reset();
  CHECK_CODE(calc(jmSpecifyTime, jmTylerA, 0.1, 1, 0., 5.0), jmNoError);
  CHECK_CODE(calc(jmSpecifyTime, jmTylerA, 0.1, 1, 0., 4.55), jmcBadTError);
  CHECK_CODE(calc(jmSpecifyTime, jmTylerA, 0.1, 1, 0., 0.), jmcBadTError);
  CHECK_CODE(calc(jmSpecifyTime, jmTylerA, 0.1, 1, 0., -5.), jmcBadTError);
  CHECK_CODE(calc(jmSpecifyTime, jmTylerA, 0.1, 1, 0., nan), jmcBadTError);
  CHECK_CODE(calc(jmSpecifyTime, jmTylerA, 0.1, 1, 0., 4.4), jmFailed);
  CHECK_CODE(posi(jmSpecifyTime, jmTylerA, 0.1, 1, 0., 4.55), jmpBadTError);
  CHECK_CODE(posi(jmSpecifyTime, jmTylerA, 0.1, 1, 0., 4.4), jmFailed);
  CHECK_CODE(calc(jmSpecifyTime, jmTylerA, 1e-3, 1, 0., 1e7), jmcPAlocError);
  CHECK_CODE(posi(jmSpecifyTime, jmTylerA, 1e-3, 1, 0., 1e7), jmpPAlocError);
  /* the search's limits */
  reset(); pf[0] = 10.; vf[0] = 0.67;
  CHECK_CODE(calc(jmFastestTime, jmTylerA, 0.1, 1, 1e-6, 0.), jmcKbigFailure);
  CHECK_CODE(posi(jmFastestTime, jmTylerA, 0.1, 1, 1e-6, 0.), jmpKbigFailure);
  /* Past the memo's 30 trials (2^15 steps) the answer is still the first
     feasible multiple of dt: 44,722 steps of 1e-4 (jm?BigKtotalError is no
     longer returned). */
  reset(); ps = SENTINEL; T = 0.;
  CHECK_CODE(jmCalcTrajectory(jmFastestTime, jmTylerA, 1e-4, 1, p0, v0, pf, vf, af, 0., v_max, a_max, &T, &ps), jmNoError);
  CHECK(ps == NULL && T == 44722. * 1e-4);
  /* jmFastestTime returns T and a NULL trajectory */
  reset(); ps = SENTINEL; T = 0.;
  CHECK_CODE(jmCalcTrajectory(jmFastestTime, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, &T, &ps), jmNoError);
  CHECK(ps == NULL);
  CHECK(T > 4.5 - 1e-9 && T < 4.5 + 1e-9);
}

static void test_struct_functions(void)
{
  struct jmPS *ps = NULL, local;
  double T = 0., p[MAXNAXES], v[MAXNAXES], a[MAXNAXES], save;
  int n, nt;
  double t_first, dt;
  FILE *devnull = fopen("/dev/null", "w");

  reset();
  CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerB, 0.1, 2, p0, v0, pf, vf, af, 0., v_max, a_max, &T, &ps), jmNoError);
  CHECK(ps != NULL);
  /* jmHeadTrajectory */
  CHECK_CODE(jmHeadTrajectory(NULL, &n, &nt, &t_first, &dt), jmhTSNullError);
  CHECK_CODE(jmHeadTrajectory(ps, &n, &nt, &t_first, &dt), jmNoError);
  CHECK(n == 2 && nt == 64 && t_first == 0. && dt == 0.1);
  CHECK_CODE(jmHeadTrajectory(ps, NULL, NULL, NULL, NULL), jmNoError);
  /* jmEvalTrajectory */
  CHECK_CODE(jmEvalTrajectory(NULL, 1., p, v, a), jmeTSNullError);
  CHECK_CODE(jmEvalTrajectory(ps, 1., NULL, v, a), jmePNullError);
  CHECK_CODE(jmEvalTrajectory(ps, 1., p, NULL, a), jmePNullError);
  CHECK_CODE(jmEvalTrajectory(ps, 1., p, v, NULL), jmePNullError);
  CHECK_CODE(jmEvalTrajectory(ps, 0. / 0., p, v, a), jmpEvalError);
  CHECK_CODE(jmEvalTrajectory(ps, 1. / 0., p, v, a), jmpEvalError);
  CHECK_CODE(jmEvalTrajectory(ps, 100., p, v, a), jmNoError);
  CHECK(p[0] > 1. - 1e-12 && p[0] < 1. + 1e-12 && v[0] == 0. && a[0] == 0.);
  {
    /* Extrapolated past the doubles: TylerC ends on a target that goes on
       accelerating at 0.05, so 1e300 s after the end p is out of range. */
    struct jmPS *pc = NULL;
    double Tc = 0.;
    af[0] = 0.05;
    CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerC, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, &Tc, &pc), jmNoError);
    af[0] = 0.;
    p[0] = 42.;
    CHECK_CODE(jmEvalTrajectory(pc, 1e10, p, v, a), jmNoError);
    CHECK(p[0] > 2.4e18 && p[0] < 2.6e18);
    p[0] = 42.;
    CHECK_CODE(jmEvalTrajectory(pc, 1e300, p, v, a), jmpEvalError);
    CHECK(p[0] == 42.);  /* nothing written */
    jmFreeTrajectory(&pc);
  }
  save = (double)ps->nAxes;
  ps->nAxes = 0;  CHECK_CODE(jmEvalTrajectory(ps, 1., p, v, a), jmfNAxesError);
  ps->nAxes = 7;  CHECK_CODE(jmEvalTrajectory(ps, 1., p, v, a), jmfNAxesError);
  ps->nAxes = (int)save;
  { double *col = ps->pP[1]; ps->pP[1] = NULL;
    CHECK_CODE(jmEvalTrajectory(ps, 1., p, v, a), jmePNullError);
    ps->pP[1] = col; }
  nt = ps->n_T; ps->n_T = 0; CHECK_CODE(jmEvalTrajectory(ps, 1., p, v, a), jmePNullError); ps->n_T = nt;
  /* jmPrintTrajectory */
  CHECK_CODE(jmPrintTrajectory(devnull, NULL, "x", 0), jmeTSNullError);
  CHECK_CODE(jmPrintTrajectory(NULL, ps, "x", 0), jmFailed);
  CHECK_CODE(jmPrintTrajectory(devnull, ps, NULL, 0), jmNoError);
  CHECK_CODE(jmPrintTrajectory(devnull, ps, "a label that is far longer than forty characters", 3), jmNoError);
  {
    /* A full disk: the stream buffers the table, and the write fails
       only when the buffer goes out, which jmPrintTrajectory waits for. */
    FILE *full = fopen("/dev/full", "w");
    if (full != NULL) {
      CHECK_CODE(jmPrintTrajectory(full, ps, "x", 0), jmFailed);
      fclose(full);
    }
  }
  /* jmFreeTrajectory */
  CHECK_CODE(jmFreeTrajectory(NULL), jmfTSNullError);
  nt = ps->nAxes; ps->nAxes = 9; CHECK_CODE(jmFreeTrajectory(&ps), jmfNAxesError); ps->nAxes = nt;
  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);
  CHECK(ps == NULL);
  CHECK_CODE(jmFreeTrajectory(&ps), jmfTSNullError);
  /* jmAlocTrajectory */
  CHECK_CODE(jmAlocTrajectory(&ps, jmFastest), jmaUnrecModeError);
  CHECK_CODE(jmAlocTrajectory(&ps, (enum jmCalc)42), jmaUnrecModeError);
  CHECK_CODE(jmAlocTrajectory(NULL, jmAlocAndInit), jmaPSAlocError);
  CHECK_CODE(jmAlocTrajectory(&ps, jmInitOnly), jmaPSAlocError);
  CHECK_CODE(jmAlocTrajectory(&ps, jmAlocAndInit), jmNoError);
  CHECK(ps != NULL && ps->nAxes == 0 && ps->pP[0] == NULL);
  CHECK_CODE(jmEvalTrajectory(ps, 1., p, v, a), jmfNAxesError);
  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);
  memset(&local, 0xff, sizeof local);
  ps = &local;
  CHECK_CODE(jmAlocTrajectory(&ps, jmInitOnly), jmNoError);
  CHECK(local.nAxes == 0 && local.n_T == 0 && local.pA[5] == NULL && local.a3[5] == 0.);
  fclose(devnull);
}

/* Appendix A's table, transcribed: code, exact text; then the online
   planner's three (jmOnline.h), numbered after it. */
static const char *const MESSAGES[57] = {
  "Normal successful return", "Specified trajectory is not feasible", "jmAlocTrajectory failed",
  "malloc error allocating A array", "Final acceleration is greater than Amax",
  "Time is not an integral multiple of dt", "Unrecognized function (e.g. not jmTylerB)",
  "Phase-space mapping error", "Number of axes incorrect", "Amax is less than zero",
  "dt is less than zero", "Vmax is less than zero", "malloc error allocating P array",
  "jmAlocTrajectory failed", "Unrecognized function (e.g. not jmTylerB)",
  "Unrecognized jmMode value (e.g. not jmFastest)", "Unrecognized jmMode value (e.g. not jmFastest)",
  "Initial velocity is greater than Vmax", "malloc error allocating V array",
  "Final velocity is greater than Vmax", "Null trajectory", "Null trajectory Object",
  "unreasonable nAxes in private struct", "private struct is NULL", "private struct is NULL",
  "malloc error allocating A array", "Final acceleration is greater than Amax",
  "Time is not an integral multiple of dt", "jmEvalTrajectory failed", "Number of axes incorrect",
  "Amax is less than zero", "dt is less than zero", "Period is less than zero",
  "Vmax is less than zero", "Damping factor is less than zero", "malloc error allocating P array",
  "jmAlocTrajectory failed", "Unrecognized jmMode value (e.g. not jmFastest)",
  "Unrecognized jmMode value (e.g. not jmFastest)", "Unrecognized shape",
  "Initial velocity is greater than Vmax", "malloc error allocating V array",
  "Final velocity is greater than Vmax", "k_trial reached 2**30",
  "Nonzero final acceleration requires jmTylerC", "k_total reached 30", "k_trial reached 2**30",
  "k_total reached 30", "Unrecognized mode value (e.g. not jmInitOnly)",
  "online planner is NULL", "Null array given to the online planner",
  "malloc error allocating the online planner",
  "A jerk limit needs a smooth profile (not jmTylerA or jmTylerAC)",
  "Jerk limit is not positive",
  "Position limits are invalid or exclude the start or target",
  "No trajectory stays within the position limits",
  "Unrecognized sync mode (e.g. not jmSyncTime)"
};

static void test_messages(void)
{
  char buf[JM_MAX_ERROR_MSG_LENGTH];
  int i;
  for (i = 0; i < 57; i++) {
    memset(buf, 'x', sizeof buf);
    CHECK_CODE(jmStrError((enum jmErrorCodes)i, buf), jmNoError);
    if (strcmp(buf, MESSAGES[i]) != 0) fprintf(stderr, "code %d: \"%s\"\n", i, buf);
    CHECK(strcmp(buf, MESSAGES[i]) == 0);
  }
  jmStrError((enum jmErrorCodes)57, buf);   CHECK(strcmp(buf, "unrecognized error number 57") == 0);
  jmStrError((enum jmErrorCodes)-7, buf);   CHECK(strcmp(buf, "unrecognized error number -7") == 0);
  jmStrError((enum jmErrorCodes)2147483647, buf);
  CHECK(strcmp(buf, "unrecognized error number 2147483647") == 0);
  CHECK(strlen(buf) < JM_MAX_ERROR_MSG_LENGTH);
  CHECK_CODE(jmStrError(jmFailed, NULL), jmFailed);
}

static void test_perror(void)
{
  char line[200];
  FILE *f;
  int saved;
  fflush(stderr);
  saved = dup(2);
  if (saved < 0 || freopen("perror.out", "w", stderr) == NULL) { CHECK(0); return; }
  fprintf(stderr, "before\n");
  CHECK_CODE(jmPerror(jmcNegDtError, "in test"), jmNoError);
  fprintf(stderr, "after\n");
  CHECK_CODE(jmPerror(jmFailed, NULL), jmNoError);
  fflush(stderr);
  dup2(saved, 2);
  close(saved);
  clearerr(stderr);
  f = fopen("perror.out", "r");
  CHECK(f != NULL);
  if (f == NULL) return;
  CHECK(fgets(line, sizeof line, f) && strcmp(line, "before\n") == 0);
  CHECK(fgets(line, sizeof line, f) && strcmp(line, "in test: dt is less than zero\n") == 0);
  CHECK(fgets(line, sizeof line, f) && strcmp(line, "after\n") == 0);
  CHECK(fgets(line, sizeof line, f) && strcmp(line, "Specified trajectory is not feasible\n") == 0);
  fclose(f);
  remove("perror.out");
}

int main(void)
{
  test_generators();
  test_struct_functions();
  test_messages();
  test_perror();
  return check_summary("test_errors");
}

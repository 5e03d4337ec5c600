/* test_limited.c -- jmLimitedTrajectory and jmPeakJerk (jmLimited.h):
   the jerk-limited step's known time and its peak jerk, position limits
   that hold TylerB's overshoot below 2, phase synchronisation on one
   straight line, the legacy generators' structs bit for bit when no limit
   is given, and every refusal's exact code. Runs under valgrind (no
   leaks: every struct is freed, and the record of peak jerks with it). */
#include <math.h>
#include <stddef.h>
#include "jmLimited.h"
#include "check.h"
#include "same_struct.h"

#define N 3
static double p0[N], v0[N], a0[N], pf[N], vf[N], af[N], v_max[N], a_max[N], j_max[N], p_min[N],
              p_max[N];

/* The 1-unit step from rest on every axis, v_max 0.67, a_max 0.2, no
   jerk limit (HUGE_VAL) and no position limits (-HUGE_VAL, HUGE_VAL). */
static void reset(void)
{
  int i;
  for (i = 0; i < N; i++) {
    p0[i] = 0.; v0[i] = 0.; a0[i] = 0.; pf[i] = 1.; vf[i] = 0.; af[i] = 0.;
    v_max[i] = 0.67; a_max[i] = 0.2; j_max[i] = HUGE_VAL; p_min[i] = -HUGE_VAL; p_max[i] = HUGE_VAL;
  }
}

static struct jmPS *const SENTINEL = (struct jmPS *)&p0;

/* One call with the arrays above (j_max, p_min, p_max as given: NULL or
   the globals); on an error *pTS and the time must be left alone. */
static int limited(int mode, int funct, double dt, int n, double *a0_, double *jm, double *lo,
                   double *hi, int sync, double *t, struct jmPS **ps)
{
  double t_in = *t;
  int s;
  *ps = SENTINEL;
  s = (int)jmLimitedTrajectory((enum jmCalc)mode, (enum jmFunct)funct, dt, n, p0, v0, a0_, pf, vf,
                               af, 0., v_max, a_max, jm, lo, hi, (enum jmSync)sync, t, ps);
  if (s != jmNoError) {
    CHECK(*ps == SENTINEL);
    CHECK(memcmp(t, &t_in, sizeof t_in) == 0);
    *ps = NULL;
  }
  return s;
}

/* The code of a jmFastest call (its struct freed). */
static int code(int funct, int n, double *jm, double *lo, double *hi, int sync)
{
  double t = 0.;
  struct jmPS *ps;
  int s = limited(jmFastest, funct, 0.01, n, NULL, jm, lo, hi, sync, &t, &ps);
  if (ps != NULL) jmFreeTrajectory(&ps);
  return s;
}

/* The largest table position of axis i. */
static double max_p(const struct jmPS *ps, int i)
{
  int j;
  double m = ps->pP[i][0];
  for (j = 1; j < ps->n_T; j++) if (ps->pP[i][j] > m) m = ps->pP[i][j];
  return m;
}

/* TylerB's 1-unit step within j_max 0.05 at dt 0.001: the jerk limit
   binds (the mean acceleration 1/t^2 = 0.04 and the velocity 1/t = 0.2
   are inside the limits), so each of the two regions lasts t with
   J_p/t^3 = j_max, J_p = 2 pi: T = 2 (2 pi/0.05)^(1/3) = 10.0178 s,
   rounded up to whole steps, 10.018 s. The peak jerk jmPeakJerk gives is
   at most j_max, no more than the rounding below it, and agrees with the
   table: the largest difference of the per-step accelerations over dt is
   the jerk averaged over about a step, within a relative 1e-3 of the
   peak (the jerk's curvature over one step of 5 s regions is ~1e-7 of
   it; the fit's rounding is 1e-16/dt^2 relative to 1e-2: far below). */
static void known_answer(void)
{
  double t = 0., k, j = -1., dmax = 0., d;
  struct jmPS *ps;
  int i;
  reset();
  j_max[0] = 0.05;
  CHECK_CODE(limited(jmFastestTime, jmTylerB, 0.001, 1, NULL, j_max, NULL, NULL, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK(ps == NULL);
  k = ceil(2. * pow(2. * JM_PI / 0.05, 1. / 3.) / 0.001);
  CHECK(k == 10018.);
  CHECK(fabs(t - k * 0.001) < 1e-9);
  t = 0.;
  CHECK_CODE(limited(jmFastest, jmTylerB, 0.001, 1, NULL, j_max, NULL, NULL, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK(fabs(t - 10.018) < 1e-9);
  CHECK(ps != NULL && ps->n_T == 10018);
  if (ps == NULL) return;
  CHECK_CODE(jmPeakJerk(ps, 0, &j), jmNoError);
  CHECK(j <= 0.05 && j >= 0.05 * 0.9999);
  for (i = 0; i + 1 < ps->n_T; i++) {
    d = fabs(ps->pA[0][i + 1] - ps->pA[0][i]) / ps->dt;
    if (d > dmax) dmax = d;
  }
  CHECK(fabs(dmax - j) < 1e-3 * j);
  /* The same move without the jerk limit is faster, and its jerk higher. */
  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);
  CHECK_CODE(limited(jmFastest, jmTylerB, 0.001, 1, NULL, NULL, NULL, NULL, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK(t < 10.);
  CHECK_CODE(jmPeakJerk(ps, 0, &j), jmNoError);
  CHECK(j > 0.05);
  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);
  /* TylerA without a jerk limit (HUGE_VAL): its jerk is unbounded. */
  j_max[0] = HUGE_VAL;
  CHECK_CODE(limited(jmFastest, jmTylerA, 0.01, 1, NULL, j_max, NULL, NULL, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK_CODE(jmPeakJerk(ps, 0, &j), jmNoError);
  CHECK(j == HUGE_VAL);
  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);
}

/* From 0.6 toward 1.0, TylerB's fastest plan (11.66 s at dt 0.01)
   overshoots past 2.1; with p_max 2.0 the plan is lengthened and every
   table row stays at or below 2.0 (to 1e-9: the rows are the plan's
   positions at the steps, and the plan is inside to some ulps). */
static void position_limits(void)
{
  double t = 0., t_free, t_limited;
  struct jmPS *ps;
  reset();
  v0[0] = 0.6;
  CHECK_CODE(limited(jmFastest, jmTylerB, 0.01, 1, NULL, NULL, NULL, NULL, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK(fabs(t - 11.66) < 1e-9);
  CHECK(ps != NULL && max_p(ps, 0) > 2.1);
  jmFreeTrajectory(&ps);
  t_free = t;
  p_min[0] = 0.;
  p_max[0] = 2.;
  CHECK_CODE(limited(jmFastest, jmTylerB, 0.01, 1, NULL, NULL, p_min, p_max, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK(t > t_free + 0.005);
  CHECK(ps != NULL && max_p(ps, 0) <= 2. + 1e-9);
  CHECK(ps != NULL && fabs(ps->pf[0] - 1.) < 1e-12);
  jmFreeTrajectory(&ps);
  /* A bound above only (-HUGE_VAL below): the same time, the lower limit
     never binding. */
  p_min[0] = -HUGE_VAL;
  t_limited = t;
  CHECK_CODE(limited(jmFastestTime, jmTylerB, 0.01, 1, NULL, NULL, p_min, p_max, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK(t == t_limited);
  p_min[0] = 0.;
  /* The plan needs about 1.8 to stop: below that no plan stays inside. */
  p_max[0] = 1.7;
  CHECK_CODE(limited(jmFastest, jmTylerB, 0.01, 1, NULL, NULL, p_min, p_max, jmSyncTime, &t, &ps),
             jmlOutsideError);
  /* A given time whose plan leaves the limits. */
  p_max[0] = 2.;
  t = 11.66;
  CHECK_CODE(limited(jmSpecifyTime, jmTylerB, 0.01, 1, NULL, NULL, p_min, p_max, jmSyncTime, &t, &ps),
             jmlOutsideError);
}

/* Three axes from rest to rest, of lengths 1, -2 and 1.5: with
   jmSyncPhase every table row is on the line p0 + s (pf - p0), s read off
   the longest axis (to 1e-9); with jmSyncTime the axes do not keep to it
   (the longest axis coasts at v_max, the others do not), which shows the
   check can fail. */
static double off_line(int sync)
{
  double t = 0., s, d, worst = 0.;
  struct jmPS *ps;
  int i, j;
  reset();
  p0[0] = 0.; pf[0] = 1.;
  p0[1] = 1.; pf[1] = -1.;
  p0[2] = -1.; pf[2] = 0.5;
  CHECK_CODE(limited(jmFastest, jmTylerB, 0.01, 3, NULL, NULL, NULL, NULL, sync, &t, &ps), jmNoError);
  if (ps == NULL) return HUGE_VAL;
  for (j = 0; j < ps->n_T; j++) {
    s = (ps->pP[1][j] - p0[1]) / (pf[1] - p0[1]);
    for (i = 0; i < 3; i++) {
      d = fabs(ps->pP[i][j] - (p0[i] + s * (pf[i] - p0[i])));
      if (d > worst) worst = d;
    }
  }
  jmFreeTrajectory(&ps);
  return worst;
}

static void phase(void)
{
  CHECK(off_line(jmSyncPhase) <= 1e-9);
  CHECK(off_line(jmSyncTime) > 1e-3);
}

/* Without limits (NULL arrays, or HUGE_VAL and the pair -HUGE_VAL,
   HUGE_VAL) and with jmSyncTime: jmCalcTrajectory's struct and time, bit
   for bit, and with a0 jmStateTrajectory's; a legacy struct records no
   peak jerk (NaN). */
static void legacy(void)
{
  double t = 0., tc = 0., j = 0.;
  struct jmPS *ps, *pc = NULL;
  int funct, none;
  for (funct = jmTylerA; funct <= jmSvH4; funct++) {
    for (none = 0; none < 2; none++) {
      reset();
      v0[0] = 0.1; pf[1] = -2.; vf[1] = -0.05;
      if (funct == jmTylerC) af[0] = 0.01;
      CHECK_CODE(limited(jmFastest, funct, 0.01, 2, NULL, none ? NULL : j_max, none ? NULL : p_min,
                         none ? NULL : p_max, jmSyncTime, &t, &ps), jmNoError);
      CHECK_CODE(jmCalcTrajectory(jmFastest, (enum jmFunct)funct, 0.01, 2, p0, v0, pf, vf, af, 0.,
                                  v_max, a_max, &tc, &pc), jmNoError);
      CHECK(same_doubles(&t, &tc, 1));
      CHECK(ps != NULL && pc != NULL && same_struct(ps, pc));
      CHECK_CODE(jmPeakJerk(pc, 0, &j), jmNoError);
      CHECK(j != j);
      jmFreeTrajectory(&ps);
      jmFreeTrajectory(&pc);
    }
  }
  reset();
  a0[0] = 0.05; a0[1] = -0.1;
  CHECK_CODE(limited(jmFastest, jmSvH3, 0.01, 2, a0, NULL, NULL, NULL, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmSvH3, 0.01, 2, p0, v0, a0, pf, vf, af, 0., v_max, a_max,
                               &tc, &pc), jmNoError);
  CHECK(same_doubles(&t, &tc, 1));
  CHECK(ps != NULL && pc != NULL && same_struct(ps, pc));
  jmFreeTrajectory(&ps);
  jmFreeTrajectory(&pc);
}

/* Every refusal's code (nothing written, as limited() checks). */
static void refusals(void)
{
  double t = 0., j = 0., zero = 0.;
  struct jmPS *ps = NULL;
  reset();
  /* A finite jerk limit on TylerA, whose jerk is unbounded. */
  j_max[0] = 0.1;
  CHECK_CODE(code(jmTylerA, 1, j_max, NULL, NULL, jmSyncTime), jmlJerkProfileError);
  /* Jerk limits that are not positive. */
  j_max[0] = 0.;
  CHECK_CODE(code(jmTylerB, 1, j_max, NULL, NULL, jmSyncTime), jmlNegJmaxError);
  j_max[0] = -0.1;
  CHECK_CODE(code(jmTylerB, 1, j_max, NULL, NULL, jmSyncTime), jmlNegJmaxError);
  j_max[0] = zero / zero;
  CHECK_CODE(code(jmTylerB, 1, j_max, NULL, NULL, jmSyncTime), jmlNegJmaxError);
  j_max[0] = 0.1; j_max[1] = -HUGE_VAL;
  CHECK_CODE(code(jmSvH4, 2, j_max, NULL, NULL, jmSyncTime), jmlNegJmaxError);
  reset();
  /* Sync values outside enum jmSync. */
  CHECK_CODE(code(jmTylerB, 1, NULL, NULL, NULL, 3), jmlSyncEnumError);
  CHECK_CODE(code(jmTylerB, 1, NULL, NULL, NULL, -1), jmlSyncEnumError);
  /* Position limits: one array NULL, unordered, the start or the target
     outside, NaN. (A bound on one side only, the other infinite, is
     accepted.) */
  CHECK_CODE(code(jmTylerB, 1, NULL, p_min, NULL, jmSyncTime), jmlPosLimitsError);
  CHECK_CODE(code(jmTylerB, 1, NULL, NULL, p_max, jmSyncTime), jmlPosLimitsError);
  p_min[0] = -1.;
  CHECK_CODE(code(jmTylerB, 1, NULL, p_min, p_max, jmSyncTime), jmNoError);
  p_min[0] = 2.; p_max[0] = -2.;
  CHECK_CODE(code(jmTylerB, 1, NULL, p_min, p_max, jmSyncTime), jmlPosLimitsError);
  p_min[0] = 0.5; p_max[0] = 2.;
  CHECK_CODE(code(jmTylerB, 1, NULL, p_min, p_max, jmSyncTime), jmlPosLimitsError);
  p_min[0] = -1.; p_max[0] = 0.5;
  CHECK_CODE(code(jmTylerB, 1, NULL, p_min, p_max, jmSyncTime), jmlPosLimitsError);
  p_min[0] = zero / zero; p_max[0] = 2.;
  CHECK_CODE(code(jmTylerB, 1, NULL, p_min, p_max, jmSyncTime), jmlPosLimitsError);
  p_min[0] = -1.;
  CHECK_CODE(code(jmTylerB, 1, NULL, p_min, p_max, jmSyncTime), jmNoError);
  reset();
  /* NULL required arrays, a NULL time, a NULL struct pointer, nAxes, a bad
     mode or profile: jmCalcTrajectory's codes. */
  CHECK_CODE(jmLimitedTrajectory(jmFastest, jmTylerB, 0.01, 1, NULL, v0, NULL, pf, vf, af, 0., v_max,
                                 a_max, NULL, NULL, NULL, jmSyncTime, &t, &ps), jmcNAxesError);
  CHECK_CODE(jmLimitedTrajectory(jmFastest, jmTylerB, 0.01, 1, p0, v0, NULL, pf, vf, af, 0., NULL,
                                 a_max, NULL, NULL, NULL, jmSyncTime, &t, &ps), jmcNAxesError);
  CHECK_CODE(jmLimitedTrajectory(jmFastest, jmTylerB, 0.01, 1, p0, v0, NULL, pf, vf, af, 0., v_max,
                                 a_max, NULL, NULL, NULL, jmSyncTime, NULL, &ps), jmcBadTError);
  CHECK_CODE(jmLimitedTrajectory(jmFastest, jmTylerB, 0.01, 1, p0, v0, NULL, pf, vf, af, 0., v_max,
                                 a_max, NULL, NULL, NULL, jmSyncTime, &t, NULL), jmcTSAlocError);
  CHECK_CODE(code(jmTylerB, 0, NULL, NULL, NULL, jmSyncTime), jmcNAxesError);
  CHECK_CODE(code(jmTylerB, MAXNAXES + 1, NULL, NULL, NULL, jmSyncTime), jmcNAxesError);
  CHECK_CODE(code(7, 1, NULL, NULL, NULL, jmSyncTime), jmcFunctEnumError);
  CHECK_CODE(limited(jmTrial, jmTylerB, 0.01, 1, NULL, NULL, NULL, NULL, jmSyncTime, &t, &ps),
             jmcUnrecMode1Error);
  CHECK_CODE(limited(99, jmTylerB, 0.01, 2, NULL, NULL, NULL, NULL, jmSyncTime, &t, &ps),
             jmcUnrecMode2Error);
  CHECK(ps == NULL);
  /* jmPeakJerk's own: NULL struct, NULL output, an axis it lacks. */
  CHECK_CODE(jmPeakJerk(NULL, 0, &j), jmeTSNullError);
  CHECK_CODE(limited(jmFastest, jmTylerB, 0.01, 1, NULL, NULL, NULL, NULL, jmSyncTime, &t, &ps),
             jmNoError);
  CHECK_CODE(jmPeakJerk(ps, 0, NULL), jmePNullError);
  CHECK_CODE(jmPeakJerk(ps, 1, &j), jmfNAxesError);
  CHECK_CODE(jmPeakJerk(ps, -1, &j), jmfNAxesError);
  jmFreeTrajectory(&ps);
}

int main(void)
{
  known_answer();
  position_limits();
  phase();
  legacy();
  refusals();
  return check_summary("test_limited");
}

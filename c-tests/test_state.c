/* test_state.c -- jmStateTrajectory: with a0 = 0 (the frame's
   acceleration) its struct is jmCalcTrajectory's byte for byte, for all
   five profiles and each mode; with a0 != 0 the table starts at a0 and
   ends on the target; and every NULL and bad value has its exact code. */
#include <stddef.h>
#include "jmInclude.h"
#include "check.h"
#include "same_struct.h"

static double p0[MAXNAXES], v0[MAXNAXES], a0[MAXNAXES], pf[MAXNAXES], vf[MAXNAXES],
              af[MAXNAXES], v_max[MAXNAXES], a_max[MAXNAXES];

/* The 1-degree step on every axis from rest, v_max 0.67, a_max 0.2. */
static void reset(void)
{
  int i;
  for (i = 0; i < MAXNAXES; i++) {
    p0[i] = 0.; v0[i] = 0.; a0[i] = 0.; pf[i] = 1.; vf[i] = 0.; af[i] = 0.;
    v_max[i] = 0.67; a_max[i] = 0.2;
  }
}

static struct jmPS *const SENTINEL = (struct jmPS *)&p0;

/* One jmStateTrajectory call; an error must leave *pTS alone, a success
   is freed. */
static int state(int mode, int funct, double dt, int n, double tf, double T)
{
  struct jmPS *ps = SENTINEL;
  double t = T;
  int s = (int)jmStateTrajectory((enum jmCalc)mode, (enum jmFunct)funct, dt, n, p0, v0, a0, pf,
                                 vf, af, tf, v_max, a_max, &t, &ps);
  if (s == jmNoError && ps != NULL) jmFreeTrajectory(&ps);
  else if (s != jmNoError) CHECK(ps == SENTINEL);
  return s;
}

/* A move of n axes for both generators: jmCalcTrajectory, then
   jmStateTrajectory with a0 (0 but for TylerC, whose frame accelerates at
   af); both must succeed, with the same T and the same struct (NULL for
   jmFastestTime). Returns 1 when they agree. */
static int agree(int mode, int funct, double dt, int n, double tf, double T)
{
  struct jmPS *x = NULL, *y = NULL;
  double tx = T, ty = T;
  int i, ok, sx, sy;
  for (i = 0; i < n; i++) a0[i] = funct == jmTylerC ? af[i] : 0.;
  sx = (int)jmCalcTrajectory((enum jmCalc)mode, (enum jmFunct)funct, dt, n, p0, v0, pf, vf, af, tf,
                             v_max, a_max, &tx, &x);
  sy = (int)jmStateTrajectory((enum jmCalc)mode, (enum jmFunct)funct, dt, n, p0, v0, a0, pf, vf, af,
                              tf, v_max, a_max, &ty, &y);
  ok = sx == jmNoError && sy == jmNoError && same_doubles(&tx, &ty, 1);
  if (mode == jmFastestTime) ok = ok && x == NULL && y == NULL;
  else ok = ok && x != NULL && y != NULL && same_struct(x, y);
  if (!ok) fprintf(stderr, "mode %d funct %d n %d: codes %d %d, T %.17g %.17g\n", mode, funct, n, sx, sy, tx, ty);
  if (x != NULL) jmFreeTrajectory(&x);
  if (y != NULL) jmFreeTrajectory(&y);
  return ok;
}

/* a0 = 0 (the frame's acceleration) is the memo's start: every field of the
   struct is jmCalcTrajectory's, for every profile, mode and move here. */
static void test_memo_start_is_jmCalcTrajectory(void)
{
  int f, m;
  const int modes[3] = {jmFastest, jmFastestTime, jmSpecifyTime};
  for (f = jmTylerA; f <= jmSvH4; f++) {
    for (m = 0; m < 3; m++) {
      /* The memo's 1-degree step, and a long one. */
      reset();
      CHECK(agree(modes[m], f, 0.1, 1, 0., 12.0));
      reset(); pf[0] = 30.;
      CHECK(agree(modes[m], f, 0.01, 1, 0., 60.0));
      /* Moving start and end states, a moving target (tf != 0), two axes. */
      reset(); v0[0] = 0.1; vf[0] = -0.05; p0[1] = 2.; pf[1] = -1.; v0[1] = -0.2;
      CHECK(agree(modes[m], f, 0.02, 2, 0., 20.0));
      reset(); pf[0] = 2.; vf[0] = 0.01; af[0] = 0.001; p0[1] = -1.; pf[1] = 0.5; vf[1] = 0.02;
      CHECK(agree(modes[m], f, 0.02, 2, 9.9, 20.0));
      /* Six axes with their own limits. */
      reset();
      { int i; for (i = 0; i < MAXNAXES; i++) { pf[i] = 0.5 * (i + 1); v_max[i] = 0.3 + 0.1 * i; a_max[i] = 0.1 + 0.05 * i; } }
      CHECK(agree(modes[m], f, 0.05, MAXNAXES, 0., 30.0));
    }
  }
  /* TylerC toward an accelerating end (tf = 0, af != 0): a0 = af is the
     memo's start, checked above and here at the memo's own af. */
  reset(); af[0] = 0.05;
  CHECK(agree(jmFastest, jmTylerC, 0.1, 1, 0., 0.));
}

/* The acceleration the first segment's parabola gives for a smooth
   profile's level start at a0 (jmInclude.h: memo Step 9's fit): a0 plus
   7 a''(0) dt^2/48 to leading order. The lead-in blends a0 to 0 along the
   falling half of a region of length 2 tau, tau = |a0|/a_max v_max/(8 a_max)
   rounded up to whole steps, shortened to the steps in which its mean
   acceleration a0/k (k the peak factor) keeps the velocity within v_max;
   so for TylerB (k = 2, a raised cosine) a(t) = a0 (1 + cos(pi t/tau))/2
   and a''(0) = -a0 pi^2/(2 tau^2). */
static double tyler_b_first_a(double a0_, double v0_, double v_max_, double a_max_, double dt)
{
  double r = a0_ / 2., room = v_max_ - (r > 0. ? v0_ : -v0_);
  double steps = ceil(0.125 * fabs(a0_) / a_max_ * v_max_ / a_max_ / dt - 1e-9), most = floor(room / (fabs(r) * dt));
  double tau = (steps < most ? steps : most) * dt;
  return a0_ - 7. / 48. * a0_ * PI * PI / (2. * tau * tau) * dt * dt;
}

/* The blend's length tau, as above (the rule is the same for every
   profile), which bounds the fit's first A: off a0 by at most
   |a0| (pi dt/tau)^2 (the leading order is 7/48 |a''(0)| dt^2, and
   |a''(0)| <= pi^2 |a0|/tau^2 for every shape), and off the leading-order
   prediction by at most |a0| (pi dt/tau)^4 (the next order). */
static double blend_tau(double a0_, double v0_, double v_max_, double a_max_, double dt)
{
  double r = a0_ / 2., room = v_max_ - (r > 0. ? v0_ : -v0_);
  double steps = ceil(0.125 * fabs(a0_) / a_max_ * v_max_ / a_max_ / dt - 1e-9), most = floor(room / (fabs(r) * dt));
  return (steps < most ? steps : most) * dt;
}

/* With a0 != 0 the table starts at (p0, v0, a0) and ends on the target. */
static void test_start_from_a0(void)
{
  const double dt = 0.01, a0s[4] = {0.1, -0.15, 0.19, 0.3};
  struct jmPS *ps;
  double T, p[MAXNAXES], v[MAXNAXES], a[MAXNAXES];
  int f, j, n;
  for (f = jmTylerA; f <= jmSvH4; f++) {
    for (j = 0; j < 4; j++) {
      reset(); a0[0] = a0s[j]; v0[0] = 0.05; ps = NULL;
      CHECK_CODE(jmStateTrajectory(jmFastest, (enum jmFunct)f, dt, 1, p0, v0, a0, pf, vf, af, 0., v_max,
                                   a_max, &T, &ps), jmNoError);
      if (ps == NULL) continue;
      n = ps->n_T;
      CHECK(ps->pP[0][0] == 0.);
      /* The fit's V at a level start is v0 to within the next order
         (a''(0) dt^3, below 1e-6 here). */
      CHECK(fabs(ps->pV[0][0] - 0.05) < 1e-6);
      if (f == jmTylerA) {
        /* TylerA steps to its own constant accelerations at once, as from
           rest: a0 changes nothing, the struct is jmCalcTrajectory's. */
        struct jmPS *calc = NULL;
        double Tc = 0.;
        CHECK_CODE(jmCalcTrajectory(jmFastest, jmTylerA, dt, 1, p0, v0, pf, vf, af, 0., v_max, a_max, &Tc, &calc),
                   jmNoError);
        CHECK(calc != NULL && same_struct(ps, calc) && Tc == T);
        if (calc != NULL) jmFreeTrajectory(&calc);
      } else if (f == jmTylerB) {
        /* The fit's offset from a0 predicted to leading order, within the
           next order. (a0 = 0.3 is above a_max: the plan starts there all
           the same.) */
        double want = tyler_b_first_a(a0s[j], 0.05, 0.67, 0.2, dt);
        double x = PI * dt / blend_tau(a0s[j], 0.05, 0.67, 0.2, dt);
        CHECK(fabs(ps->pA[0][0] - want) <= fabs(a0s[j]) * x * x * x * x);
        CHECK(fabs(ps->pA[0][0] - a0s[j]) <= fabs(a0s[j]) * x * x);
      } else {
        /* TylerC (a frame at af = 0 here) and the von Hoerner shapes are
           level at the start too, within the same bound. */
        double x = PI * dt / blend_tau(a0s[j], 0.05, 0.67, 0.2, dt);
        CHECK(fabs(ps->pA[0][0] - a0s[j]) <= fabs(a0s[j]) * x * x);
      }
      /* The end of the last segment is the target (the fitted parabola
         passes through the step's end sample), and so is the
         extrapolation after it; the fit's end velocity is the target's to
         about a'' dt^3/7 (the motion ends level), below 1e-6 here. */
      {
        double e = ps->pP[0][n - 1] + ps->pV[0][n - 1] * dt + ps->pA[0][n - 1] * dt * dt / 2.;
        double ve = ps->pV[0][n - 1] + ps->pA[0][n - 1] * dt;
        CHECK(fabs(e - 1.) < 1e-12 && fabs(ve) < 1e-6);
      }
      CHECK_CODE(jmEvalTrajectory(ps, T + 1., p, v, a), jmNoError);
      CHECK(fabs(p[0] - 1.) < 1e-12 && v[0] == 0. && a[0] == 0.);
      CHECK(ps->v0[0] == 0.05);
      jmFreeTrajectory(&ps);
    }
  }
  /* A start above v_max (no jmcV0BigError here) is braked inside the
     limits: the table starts at v0 and no later row is faster than
     v_max. */
  reset(); v0[0] = 1.0; ps = NULL;
  CHECK_CODE(jmStateTrajectory(jmFastest, jmSvH4, dt, 1, p0, v0, a0, pf, vf, af, 0., v_max, a_max, &T, &ps),
             jmNoError);
  if (ps != NULL) {
    int k, first_inside = -1, stays = 1;
    CHECK(fabs(ps->pV[0][0] - 1.0) < 1e-6);
    for (k = 0; k < ps->n_T; k++) {
      if (first_inside < 0 && fabs(ps->pV[0][k]) <= 0.67) first_inside = k;
      if (first_inside >= 0 && fabs(ps->pV[0][k]) > 0.67 * (1. + 1e-12)) stays = 0;
      /* The brake holds exactly a_max; its fitted A, a second difference
         of positions near 1, is off by the rounding (3e-11 of it here). */
      if (fabs(ps->pA[0][k]) > 0.2 * (1. + 1e-9)) stays = 0;
    }
    CHECK(first_inside > 0 && stays);
    jmFreeTrajectory(&ps);
  }
  /* Two axes from their states: the slower sets T, both end on target. */
  reset(); a0[0] = 0.1; a0[1] = -0.1; v0[1] = 0.2; pf[1] = -2.; ps = NULL;
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, dt, 2, p0, v0, a0, pf, vf, af, 0., v_max, a_max, &T, &ps),
             jmNoError);
  if (ps != NULL) {
    CHECK(ps->slowest[0] + ps->slowest[1] == 1);
    CHECK_CODE(jmEvalTrajectory(ps, T, p, v, a), jmNoError);
    CHECK(fabs(p[0] - 1.) < 1e-12 && fabs(p[1] + 2.) < 1e-12);
    {
      double x0 = PI * dt / blend_tau(0.1, 0., 0.67, 0.2, dt), x1 = PI * dt / blend_tau(-0.1, 0.2, 0.67, 0.2, dt);
      CHECK(fabs(ps->pA[0][0] - 0.1) <= 0.1 * x0 * x0 && fabs(ps->pA[1][0] + 0.1) <= 0.1 * x1 * x1);
    }
    jmFreeTrajectory(&ps);
  }
  /* jmFastestTime gives jmFastest's T and no struct; jmSpecifyTime at
     that T gives jmFastest's struct; one step less is infeasible. */
  {
    struct jmPS *x = NULL, *y = SENTINEL;
    double tx = 0., ty = 0.;
    reset(); a0[0] = 0.1;
    CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, dt, 1, p0, v0, a0, pf, vf, af, 0., v_max, a_max, &tx, &x), jmNoError);
    CHECK_CODE(jmStateTrajectory(jmFastestTime, jmTylerB, dt, 1, p0, v0, a0, pf, vf, af, 0., v_max, a_max, &ty, &y), jmNoError);
    CHECK(y == NULL && tx == ty);
    CHECK_CODE(jmStateTrajectory(jmSpecifyTime, jmTylerB, dt, 1, p0, v0, a0, pf, vf, af, 0., v_max, a_max, &ty, &y), jmNoError);
    CHECK(x != NULL && y != NULL && y != SENTINEL);
    if (x == NULL || y == NULL || y == SENTINEL) return;
    /* but for the flag of the axis that set the time, which a given time
       has not */
    CHECK(x->slowest[0] == 1 && y->slowest[0] == 0);
    y->slowest[0] = 1;
    CHECK(same_struct(x, y));
    jmFreeTrajectory(&x);
    jmFreeTrajectory(&y);
    CHECK_CODE(state(jmSpecifyTime, jmTylerB, dt, 1, 0., tx - dt), jmFailed);
    /* A time shorter than the lead-in leaves no step for the memo's plan. */
    CHECK_CODE(state(jmSpecifyTime, jmTylerB, dt, 1, 0., 0.5), jmFailed);
  }
}

/* Every NULL pointer and every bad value, with its exact code. */
static void test_codes(void)
{
  double nan = 0. / 0., inf = 1. / 0., T = 0.;
  struct jmPS *ps = NULL;
  int m;
  reset(); a0[0] = 0.1;
  CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmNoError);
  /* nAxes */
  CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 0, 0., 0.), jmcNAxesError);
  CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 7, 0., 0.), jmcNAxesError);
  CHECK_CODE(state(jmFastest, jmTylerB, 0.1, -1, 0., 0.), jmcNAxesError);
  /* NULL arrays (a0 too) are jmcNAxesError, NULL outputs as for jmCalcTrajectory */
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, NULL, v0, a0, pf, vf, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, NULL, a0, pf, vf, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, NULL, pf, vf, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, a0, NULL, vf, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, a0, pf, NULL, af, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, a0, pf, vf, NULL, 0., v_max, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, a0, pf, vf, af, 0., NULL, a_max, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, a0, pf, vf, af, 0., v_max, NULL, &T, &ps), jmcNAxesError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, a0, pf, vf, af, 0., v_max, a_max, NULL, &ps), jmcBadTError);
  CHECK_CODE(jmStateTrajectory(jmFastest, jmTylerB, 0.1, 1, p0, v0, a0, pf, vf, af, 0., v_max, a_max, &T, NULL), jmcTSAlocError);
  CHECK(ps == NULL);
  /* modes: jmTrial, the other private ones and out-of-range ints */
  CHECK_CODE(state(jmTrial, jmTylerB, 0.1, 1, 0., 5.), jmcUnrecMode1Error);
  CHECK_CODE(state(jmTrial, jmTylerB, 0.1, 2, 0., 5.), jmcUnrecMode2Error);
  for (m = -2; m < 12; m++) {
    if (m == jmFastest || m == jmFastestTime || m == jmSpecifyTime) continue;
    CHECK_CODE(state(m, jmTylerB, 0.1, 1, 0., 5.), jmcUnrecMode1Error);
    CHECK_CODE(state(m, jmTylerB, 0.1, 3, 0., 5.), jmcUnrecMode2Error);
  }
  /* functions */
  CHECK_CODE(state(jmFastest, 5, 0.1, 1, 0., 0.), jmcFunctEnumError);
  CHECK_CODE(state(jmFastest, -1, 0.1, 1, 0., 0.), jmcFunctEnumError);
  /* dt and the limits, on the second axis too */
  CHECK_CODE(state(jmFastest, jmTylerB, 0., 1, 0., 0.), jmcNegDtError);
  CHECK_CODE(state(jmFastest, jmTylerB, nan, 1, 0., 0.), jmcNegDtError);
  reset(); v_max[1] = 0.;  CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 2, 0., 0.), jmcNegVmaxError);
  reset(); a_max[0] = -1.; CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmcNegAmaxError);
  reset(); a_max[0] = inf; CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmcNegAmaxError);
  /* the start: above v_max is allowed, a non-number is not */
  reset(); v0[0] = 0.7;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmNoError);
  reset(); v0[0] = -5.;    CHECK_CODE(state(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmNoError);
  reset(); v0[0] = nan;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmFailed);
  reset(); v0[0] = inf;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmFailed);
  reset(); a0[0] = 0.5;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmNoError);
  reset(); a0[0] = nan;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmFailed);
  reset(); a0[0] = -inf;   CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmFailed);
  reset(); a0[0] = 1e101;  CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmFailed);
  reset(); a0[0] = 1e-101; CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmFailed);
  /* TylerA ignores a0 but for its domain */
  reset(); a0[0] = nan;    CHECK_CODE(state(jmFastest, jmTylerA, 0.1, 1, 0., 0.), jmFailed);
  /* the second axis's a0 is checked as it is reached */
  reset(); a0[1] = nan;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 2, 0., 0.), jmFailed);
  /* the target */
  reset(); vf[0] = -0.7;   CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmcVfBigError);
  reset(); af[0] = 0.3;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 5., 0.), jmcAfBigError);
  reset(); af[0] = 0.2;    CHECK_CODE(state(jmFastest, jmTylerC, 0.1, 1, 0., 0.), jmcAfBigError);
  reset(); af[0] = 0.01;   CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmcAfNonzeroError);
  reset(); pf[0] = nan;    CHECK_CODE(state(jmFastest, jmTylerB, 0.1, 1, 0., 0.), jmFailed);
  /* specified times */
  reset(); a0[0] = 0.1;
  CHECK_CODE(state(jmSpecifyTime, jmTylerB, 0.1, 1, 0., 10.), jmNoError);
  CHECK_CODE(state(jmSpecifyTime, jmTylerB, 0.1, 1, 0., 10.05), jmcBadTError);
  CHECK_CODE(state(jmSpecifyTime, jmTylerB, 0.1, 1, 0., -1.), jmcBadTError);
  CHECK_CODE(state(jmSpecifyTime, jmTylerB, 1e-3, 1, 0., 1e7), jmcPAlocError);
  /* a lead-in of more than 2^53 steps: braking from 1e50 at a_max 1 in
     steps of 1e-10 */
  reset(); v0[0] = 1e50; v_max[0] = 1.; a_max[0] = 1.;
  CHECK_CODE(state(jmFastest, jmTylerB, 1e-10, 1, 0., 0.), jmcPAlocError);
  CHECK_CODE(state(jmFastest, jmTylerA, 1e-10, 1, 0., 0.), jmcPAlocError);
}

int main(void)
{
  test_memo_start_is_jmCalcTrajectory();
  test_start_from_a0();
  test_codes();
  return check_summary("test_state");
}

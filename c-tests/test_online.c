/* test_online.c -- the online planner (jmOnline.h): every NULL pointer and
   every bad value with its exact code, the new codes' messages, a 1 kHz
   control loop whose target jumps, whose commands stay within the limits
   and arrive on the final target, and what jmOnlineInfo reports. */
#include "jmOnline.h"
#include "check.h"

#define N 2
static double v_max[N] = {0.67, 0.5}, a_max[N] = {0.2, 0.3};
static struct jmOnline *const SENTINEL = (struct jmOnline *)&v_max;

/* jmOnlineNew with *pOnline starting as a sentinel: an error must leave it
   alone; a success is freed. */
static int make(int funct, double dt, int n)
{
  struct jmOnline *o = SENTINEL;
  int s = (int)jmOnlineNew(&o, (enum jmFunct)funct, dt, n, v_max, a_max);
  if (s == jmNoError) {
    CHECK(o != NULL && o != SENTINEL);
    CHECK_CODE(jmOnlineFree(&o), jmNoError);
  } else {
    CHECK(o == SENTINEL);
  }
  return s;
}

static void test_new_and_free(void)
{
  double nan = 0. / 0., inf = 1. / 0.;
  struct jmOnline *o = NULL;
  CHECK_CODE(make(jmTylerB, 0.001, N), jmNoError);
  CHECK_CODE(make(jmTylerA, 0.01, 1), jmNoError);
  CHECK_CODE(make(jmSvH4, 0.001, N), jmNoError);
  /* NULL pointers */
  CHECK_CODE(jmOnlineNew(NULL, jmTylerB, 0.001, N, v_max, a_max), jmoNullError);
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, 0.001, N, NULL, a_max), jmoArrayNullError);
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, 0.001, N, v_max, NULL), jmoArrayNullError);
  CHECK(o == NULL);
  /* nAxes, before the arrays */
  CHECK_CODE(make(jmTylerB, 0.001, 0), jmcNAxesError);
  CHECK_CODE(make(jmTylerB, 0.001, 7), jmcNAxesError);
  CHECK_CODE(make(jmTylerB, 0.001, -1), jmcNAxesError);
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, 0.001, 0, NULL, NULL), jmcNAxesError);
  /* funct out of range, before the values */
  CHECK_CODE(make(5, 0.001, N), jmcFunctEnumError);
  CHECK_CODE(make(-1, 0.001, N), jmcFunctEnumError);
  CHECK_CODE(make(2147483647, 0., N), jmcFunctEnumError);
  /* dt */
  CHECK_CODE(make(jmTylerB, 0., N), jmcNegDtError);
  CHECK_CODE(make(jmTylerB, -0.001, N), jmcNegDtError);
  CHECK_CODE(make(jmTylerB, nan, N), jmcNegDtError);
  CHECK_CODE(make(jmTylerB, inf, N), jmcNegDtError);
  CHECK_CODE(make(jmTylerB, 1e-101, N), jmFailed);
  /* the limits, axis by axis, v_max before a_max */
  v_max[1] = 0.;    CHECK_CODE(make(jmTylerB, 0.001, N), jmcNegVmaxError);
  a_max[0] = -1.;   CHECK_CODE(make(jmTylerB, 0.001, N), jmcNegAmaxError);
  a_max[0] = 0.2;
  v_max[1] = nan;   CHECK_CODE(make(jmTylerB, 0.001, N), jmcNegVmaxError);
  v_max[1] = inf;   CHECK_CODE(make(jmTylerB, 0.001, N), jmcNegVmaxError);
  CHECK_CODE(make(jmTylerB, 0.001, 1), jmNoError); /* axis 1 is not read */
  v_max[1] = 1e101; CHECK_CODE(make(jmTylerB, 0.001, N), jmFailed);
  v_max[1] = 0.5;
  a_max[1] = 0.;    CHECK_CODE(make(jmTylerB, 0.001, N), jmcNegAmaxError);
  a_max[1] = 0.3;
  /* jmOnlineFree: NULL, a NULL planner, and twice */
  CHECK_CODE(jmOnlineFree(NULL), jmoNullError);
  o = NULL;
  CHECK_CODE(jmOnlineFree(&o), jmoNullError);
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, 0.001, N, v_max, a_max), jmNoError);
  CHECK_CODE(jmOnlineFree(&o), jmNoError);
  CHECK(o == NULL);
  CHECK_CODE(jmOnlineFree(&o), jmoNullError);
}

/* One jmOnlineUpdate from the state (p0, v0, a0) toward the target (pf0,
   vf0, af0) on axis 0 (axis 1 at rest at 0, its target); the outputs start
   as 42 and must stay so on an error. A success's command of axis 0 is
   kept in last[]. */
static double last[3];
static int update(struct jmOnline *o, double p0, double v0, double a0, double pf0, double vf0, double af0)
{
  double p[N], v[N], a[N], pf[N], vf[N], af[N];
  double pn[N], vn[N], an[N];
  int s;
  p[0] = p0; v[0] = v0; a[0] = a0; pf[0] = pf0; vf[0] = vf0; af[0] = af0;
  p[1] = v[1] = a[1] = pf[1] = vf[1] = af[1] = 0.;
  pn[0] = pn[1] = vn[0] = vn[1] = an[0] = an[1] = 42.;
  s = (int)jmOnlineUpdate(o, p, v, a, pf, vf, af, pn, vn, an);
  if (s != jmNoError) CHECK(pn[0] == 42. && vn[0] == 42. && an[0] == 42. && pn[1] == 42.);
  else { last[0] = pn[0]; last[1] = vn[0]; last[2] = an[0]; }
  return s;
}

static void test_update_codes(void)
{
  double nan = 0. / 0., inf = 1. / 0.;
  double x[N] = {0., 0.}, y[N] = {1., 1.}, z[N] = {0., 0.};
  struct jmOnline *o = NULL, *c = NULL;
  int i;
  double first[3];
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, 0.001, N, v_max, a_max), jmNoError);
  CHECK_CODE(jmOnlineNew(&c, jmTylerC, 0.001, N, v_max, a_max), jmNoError);
  CHECK_CODE(update(o, 0., 0., 0., 1., 0., 0.), jmNoError);
  memcpy(first, last, sizeof first);
  CHECK(first[0] > 0. && first[1] > 0. && first[2] > 0.);
  /* NULL pointers: the planner, then each of the nine arrays */
  CHECK_CODE(jmOnlineUpdate(NULL, x, x, x, y, z, z, x, x, x), jmoNullError);
  for (i = 0; i < 9; i++) {
    double *arg[9];
    int j;
    for (j = 0; j < 9; j++) arg[j] = j < 3 ? x : j == 3 ? y : j < 6 ? z : x;
    arg[i] = NULL;
    CHECK_CODE(jmOnlineUpdate(o, arg[0], arg[1], arg[2], arg[3], arg[4], arg[5], arg[6], arg[7], arg[8]),
               jmoArrayNullError);
  }
  /* the target */
  CHECK_CODE(update(o, 0., 0., 0., 1., 0.7, 0.), jmcVfBigError);
  CHECK_CODE(update(o, 0., 0., 0., 1., nan, 0.), jmcVfBigError);
  CHECK_CODE(update(o, 0., 0., 0., 1., 0., 0.25), jmcAfBigError);
  /* a NaN af is the acceleration's own fault */
  CHECK_CODE(update(o, 0., 0., 0., 1., 0., nan), jmcAfBigError);
  /* the velocity checked is the target's one step on, vf + af dt: here
     0.67 + 1e-4, above v_max though vf is not */
  CHECK_CODE(update(o, 0., 0., 0., 1., 0.67, 0.1), jmcVfBigError);
  CHECK_CODE(update(c, 0., 0., 0., 1., 0., 0.2), jmcAfBigError); /* TylerC: |af| < a_max */
  CHECK_CODE(update(o, 0., 0., 0., nan, 0., 0.), jmFailed);
  CHECK_CODE(update(o, 0., 0., 0., inf, 0., 0.), jmFailed);
  CHECK_CODE(update(o, 0., 0., 0., 1e101, 0., 0.), jmFailed);
  /* a target that accelerates away until it is faster than v_max */
  CHECK_CODE(update(o, 0., 0., 0., 1., 0.1, 0.19), jmcKbigFailure);
  /* the state: outside the limits is no error, a non-number is */
  CHECK_CODE(update(o, 0., 1.0, 0., 1., 0., 0.), jmNoError);
  CHECK_CODE(update(o, 0., 0., 0.5, 1., 0., 0.), jmNoError);
  CHECK_CODE(update(o, nan, 0., 0., 1., 0., 0.), jmFailed);
  CHECK_CODE(update(o, 0., inf, 0., 1., 0., 0.), jmFailed);
  CHECK_CODE(update(o, 0., 0., nan, 1., 0., 0.), jmFailed);
  /* below the domain's smallest magnitude a value is taken as 0 (a
     loop's own commands come that close to it) */
  CHECK_CODE(update(o, 0., 0., 1e-101, 1., 0., 0.), jmNoError);
  /* a state so far outside the limits that its lead-in passes 2^53 steps */
  CHECK_CODE(update(o, 0., 1e50, 0., 1., 0., 0.), jmcPAlocError);
  /* after the errors the planner goes on: the same request, the same
     command */
  CHECK_CODE(update(o, 0., 0., 0., 1., 0., 0.), jmNoError);
  CHECK(memcmp(first, last, sizeof first) == 0);
  CHECK_CODE(jmOnlineFree(&o), jmNoError);
  CHECK_CODE(jmOnlineFree(&c), jmNoError);
}

/* The new codes' numbers (after the legacy 0..48) and messages. */
static void test_messages(void)
{
  char buf[JM_MAX_ERROR_MSG_LENGTH];
  CHECK(jmoNullError == 49 && jmoArrayNullError == 50 && jmoAlocError == 51);
  jmStrError(jmoNullError, buf);      CHECK(strcmp(buf, "online planner is NULL") == 0);
  jmStrError(jmoArrayNullError, buf); CHECK(strcmp(buf, "Null array given to the online planner") == 0);
  jmStrError(jmoAlocError, buf);      CHECK(strcmp(buf, "malloc error allocating the online planner") == 0);
  jmStrError((enum jmErrorCodes)57, buf); CHECK(strcmp(buf, "unrecognized error number 57") == 0);
}

/* The control loop: 1 kHz, TylerB, two axes, the target jumping at a few
   cycles (from rest, mid-acceleration, after arriving, while cruising,
   during a reversal), each command fed back as the next state. Every
   command is within v_max and a_max to a relative 1e-12 (the plan keeps
   the limits exactly; its evaluation rounds at about 1e-16 relative);
   where the target stays long enough the axes arrive on it and stay
   there, exactly. */
static void test_control_loop(void)
{
  enum { CYCLES = 120000, JUMPS = 5 };
  const double dt = 0.001, tol = 1e-12;
  /* (cycle, target of axis 0, target of axis 1) */
  const double jumps[JUMPS][3] = {
    {0., 1.0, -0.3},       /* from rest */
    {1500., -0.5, 0.4},    /* mid-acceleration, reversing */
    {40000., 8.0, 6.0},    /* at rest on that target: far */
    {50000., -4.0, 3.0},   /* while cruising, reversing axis 0 */
    {51000., -4.5, 2.5}    /* during that reversal; the last target */
  };
  double p[N] = {0., 0.}, v[N] = {0., 0.}, a[N] = {0., 0.}, pf[N], vf[N] = {0., 0.}, af[N] = {0., 0.};
  double vmax_seen[N] = {0., 0.}, amax_seen[N] = {0., 0.}, at_jump[JUMPS][3];
  struct jmOnline *o = NULL;
  int k, i, j = 0, bad = 0, within = 1;
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, dt, N, v_max, a_max), jmNoError);
  if (o == NULL) return;
  for (k = 0; k < CYCLES; k++) {
    if (j < JUMPS && k == (int)jumps[j][0]) {
      /* axis 0's state when its target jumps */
      at_jump[j][0] = p[0]; at_jump[j][1] = v[0]; at_jump[j][2] = a[0];
      if (j == 2) CHECK(p[0] == pf[0] && p[1] == pf[1] && v[0] == 0. && v[1] == 0.); /* arrived */
      pf[0] = jumps[j][1]; pf[1] = jumps[j][2]; j++;
    }
    if (jmOnlineUpdate(o, p, v, a, pf, vf, af, p, v, a) != jmNoError) bad++;
    for (i = 0; i < N; i++) {
      if (fabs(v[i]) > vmax_seen[i]) vmax_seen[i] = fabs(v[i]);
      if (fabs(a[i]) > amax_seen[i]) amax_seen[i] = fabs(a[i]);
      if (fabs(v[i]) > v_max[i] * (1. + tol) || fabs(a[i]) > a_max[i] * (1. + tol)) within = 0;
    }
  }
  CHECK(bad == 0);
  CHECK(within);
  CHECK(j == JUMPS);
  /* The jumps came where they were meant to: mid-acceleration toward the
     first target, cruising toward the far one, then braking. */
  CHECK(at_jump[1][1] > 0. && at_jump[1][2] > 0.5 * a_max[0]);
  CHECK(at_jump[3][1] > 0.9 * v_max[0] && at_jump[3][2] == 0.);
  CHECK(at_jump[4][1] > 0. && at_jump[4][2] < 0.);
  /* The limits were used, not just kept: axis 0 reached full speed and
     both axes full acceleration (to a part in 1e4: the plans' times are
     whole steps; axis 1 moves in step with axis 0, below its speed). */
  CHECK(vmax_seen[0] > v_max[0] * (1. - 1e-4));
  CHECK(amax_seen[0] > a_max[0] * (1. - 1e-4) && amax_seen[1] > a_max[1] * (1. - 1e-4));
  /* On the last target, at rest, exactly. */
  CHECK(p[0] == -4.5 && p[1] == 2.5);
  CHECK(v[0] == 0. && v[1] == 0. && a[0] == 0. && a[1] == 0.);
  printf("control loop: max |v|/v_max %.15f %.15f, |a|/a_max %.15f %.15f\n",
         vmax_seen[0] / v_max[0], vmax_seen[1] / v_max[1], amax_seen[0] / a_max[0], amax_seen[1] / a_max[1]);
  CHECK_CODE(jmOnlineFree(&o), jmNoError);
}

/* A moving target (the memo's: it moves on at vf), which the loop moves
   itself each cycle: the axis catches it and then moves with it. */
static void test_moving_target(void)
{
  const double dt = 0.001;
  double p[1] = {0.}, v[1] = {0.}, a[1] = {0.}, pf[1] = {2.}, vf[1] = {0.1}, af[1] = {0.};
  struct jmOnline *o = NULL;
  int k, bad = 0;
  CHECK_CODE(jmOnlineNew(&o, jmSvH3, dt, 1, v_max, a_max), jmNoError);
  if (o == NULL) return;
  for (k = 0; k < 20000; k++) {
    if (jmOnlineUpdate(o, p, v, a, pf, vf, af, p, v, a) != jmNoError) bad++;
    pf[0] += vf[0] * dt;  /* the target now, for the next cycle */
    if (fabs(v[0]) > v_max[0] * (1. + 1e-12) || fabs(a[0]) > a_max[0] * (1. + 1e-12)) bad++;
  }
  CHECK(bad == 0);
  /* With the target: its position to the rounding of 20,000 additions
     of 1e-4 (about 20,000 ulps of 4, 2e-11), its velocity exactly. */
  CHECK(fabs(p[0] - pf[0]) < 1e-9 && fabs(v[0] - 0.1) < 1e-12 && fabs(a[0]) < 1e-12);
  CHECK_CODE(jmOnlineFree(&o), jmNoError);
}

/* jmOnlineInfo: its NULLs (nothing written), its zeros before the first
   update, and what it reports of a 1 kHz TylerB loop: one plan from rest
   (carrying on nothing), a second of it done; then the target moved a
   little a second into the first region (3.125 s long), so that axis 0's
   new plan carries on the 2.125 s left of that region, and axis 1, at
   rest on its target, nothing. */
static void test_info(void)
{
  const double dt = 0.001;
  double p[N] = {0., 0.}, v[N] = {0., 0.}, a[N] = {0., 0.}, pf[N] = {1., 0.}, vf[N] = {0., 0.}, af[N] = {0., 0.};
  double duration = 42., elapsed = 42., carried[N] = {42., 42.};
  unsigned long replans = 42;
  struct jmOnline *o = NULL;
  int k;
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, dt, N, v_max, a_max), jmNoError);
  if (o == NULL) return;
  CHECK_CODE(jmOnlineInfo(NULL, &replans, &duration, &elapsed, carried), jmoNullError);
  CHECK_CODE(jmOnlineInfo(o, NULL, &duration, &elapsed, carried), jmoArrayNullError);
  CHECK_CODE(jmOnlineInfo(o, &replans, NULL, &elapsed, carried), jmoArrayNullError);
  CHECK_CODE(jmOnlineInfo(o, &replans, &duration, NULL, carried), jmoArrayNullError);
  CHECK_CODE(jmOnlineInfo(o, &replans, &duration, &elapsed, NULL), jmoArrayNullError);
  CHECK(replans == 42 && duration == 42. && elapsed == 42. && carried[0] == 42. && carried[1] == 42.);
  CHECK_CODE(jmOnlineInfo(o, &replans, &duration, &elapsed, carried), jmNoError);
  CHECK(replans == 0 && duration == 0. && elapsed == 0. && carried[0] == 0. && carried[1] == 0.);
  for (k = 0; k < 1000; k++) CHECK_CODE(jmOnlineUpdate(o, p, v, a, pf, vf, af, p, v, a), jmNoError);
  CHECK_CODE(jmOnlineInfo(o, &replans, &duration, &elapsed, carried), jmNoError);
  CHECK(replans == 1 && carried[0] == 0. && carried[1] == 0.);
  /* 1,000 steps done, to the rounding of k dt, of 6,325: two regions of
     3.125 s and a coast of 0.075 s */
  CHECK(fabs(elapsed - 1.) < 1e-12 && fabs(duration - 6.325) < 1e-9);
  pf[0] = 1.01;
  CHECK_CODE(jmOnlineUpdate(o, p, v, a, pf, vf, af, p, v, a), jmNoError);
  CHECK_CODE(jmOnlineInfo(o, &replans, &duration, &elapsed, carried), jmNoError);
  CHECK(replans == 2 && fabs(elapsed - dt) < 1e-15);
  CHECK(fabs(carried[0] - 2.125) < 1e-9 && carried[1] == 0.);
  CHECK_CODE(jmOnlineFree(&o), jmNoError);
}

int main(void)
{
  test_new_and_free();
  test_update_codes();
  test_messages();
  test_control_loop();
  test_moving_target();
  test_info();
  return check_summary("test_online");
}

/* test_online_alloc.c -- what the online planner allocates. Run as
   `test_online_alloc N` under valgrind: one planner runs N rounds of a
   control loop at 1 kHz, each round 12,000 cycles toward targets that
   jump four times (so the planner plans again at least four times a
   round, and continues its plan in between), ending on the round's last
   target. `test_online_alloc N new` also makes and frees one more planner
   each round. run.sh compares valgrind's heap counts for two N:
   jmOnlineUpdate must take no heap block at all, and a jmOnlineNew of two
   axes six (the planner, its axes, and each axis's plan history and
   impulses), all freed by jmOnlineFree. */
#include "jmOnline.h"
#include "check.h"

int main(int argc, char **argv)
{
  double v_max[2] = {0.67, 0.5}, a_max[2] = {0.2, 0.3};
  double p[2] = {0., 0.}, v[2] = {0., 0.}, a[2] = {0., 0.}, pf[2], vf[2] = {0., 0.}, af[2] = {0., 0.};
  /* Each round's targets, the sign flipping from round to round, with
     the cycle each is set at. */
  const double targets[4][2] = {{1.0, -0.5}, {-0.5, 0.5}, {0.6, 0.2}, {0.25, 0.75}};
  const long at[4] = {0, 700, 1400, 2100};
  long n = argc > 1 ? atol(argv[1]) : 1, r, k, bad = 0, off_target = 0;
  int extra = argc > 2 && strcmp(argv[2], "new") == 0, j;
  struct jmOnline *o = NULL, *other;
  CHECK_CODE(jmOnlineNew(&o, jmTylerB, 0.001, 2, v_max, a_max), jmNoError);
  if (o == NULL) return check_summary("test_online_alloc");
  for (r = 0; r < n; r++) {
    double sign = r % 2 == 0 ? 1. : -1.;
    if (extra) {
      other = NULL;
      if (jmOnlineNew(&other, jmSvH3, 0.001, 2, v_max, a_max) != jmNoError || other == NULL) bad++;
      if (jmOnlineFree(&other) != jmNoError) bad++;
    }
    for (k = 0; k < 12000; k++) {
      for (j = 0; j < 4; j++)
        if (k == at[j]) { pf[0] = sign * targets[j][0]; pf[1] = sign * targets[j][1]; }
      if (jmOnlineUpdate(o, p, v, a, pf, vf, af, p, v, a) != jmNoError) bad++;
    }
    /* each round ends on its last target, at rest */
    if (p[0] != pf[0] || p[1] != pf[1] || v[0] != 0. || v[1] != 0.) off_target++;
  }
  CHECK(n >= 1);
  CHECK(bad == 0);
  CHECK(off_target == 0);
  CHECK_CODE(jmOnlineFree(&o), jmNoError);
  return check_summary("test_online_alloc");
}

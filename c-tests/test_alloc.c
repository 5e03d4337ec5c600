/* test_alloc.c -- what the generators allocate. Run as
   `test_alloc N` under valgrind: each of the N rounds makes one
   jmFastestTime call of each kind below (one axis, the demo's two, six
   axes, Posicast) and one jmFastest call on the demo's two axes, which it
   frees. run.sh runs it for two N and compares valgrind's heap counts:
   jmFastestTime must allocate nothing, and jmFastest only its table, three
   columns an axis and the struct (7 blocks for two axes), with no second
   copy. */
#include "jmInclude.h"
#include "check.h"

int main(int argc, char **argv)
{
  double p0[6] = {0., -1., 0., 2., 0., 5.}, v0[6] = {0., 0.1, 0., 0., -0.05, 0.},
         pf[6] = {1., 3., 10., -2., 0.5, 5.5}, vf[6] = {0., 0., 0.05, 0., 0., 0.},
         af[6] = {0., 0., 0., 0., 0., 0.}, v_max[6] = {0.67, 0.67, 0.67, 0.5, 0.4, 0.67},
         a_max[6] = {0.2, 0.2, 0.1, 0.2, 0.3, 0.2}, P[6] = {1.5, 0., 0., 0., 0., 0.},
         zeta[6] = {0.05, 0., 0., 0., 0., 0.}, T;
  struct jmPS *ps;
  long n = argc > 1 ? atol(argv[1]) : 1, i, bad = 0;
  for (i = 0; i < n; i++) {
    ps = NULL;
    if (jmCalcTrajectory(jmFastestTime, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, &T, &ps) != jmNoError || ps != NULL) bad++;
    if (jmCalcTrajectory(jmFastestTime, jmTylerB, 0.02, 2, p0, v0, pf, vf, af, 9.9, v_max, a_max, &T, &ps) != jmNoError || ps != NULL) bad++;
    if (jmCalcTrajectory(jmFastestTime, jmSvH3, 0.01, 6, p0, v0, pf, vf, af, 0., v_max, a_max, &T, &ps) != jmNoError || ps != NULL) bad++;
    if (jmPosicastTrajectory(jmFastestTime, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., v_max, a_max, P, zeta, &T, &ps) != jmNoError || ps != NULL) bad++;
    if (jmCalcTrajectory(jmFastest, jmTylerB, 0.02, 2, p0, v0, pf, vf, af, 9.9, v_max, a_max, &T, &ps) != jmNoError || ps == NULL) bad++;
    if (jmFreeTrajectory(&ps) != jmNoError) bad++;
  }
  CHECK(n >= 1);
  CHECK(bad == 0);
  return check_summary("test_alloc");
}

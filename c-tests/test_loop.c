/* test_loop.c -- 100,000 calc/eval/free cycles: every call succeeds, every
   result is the same, and (under valgrind) nothing leaks. */
#include "jmInclude.h"
#include "check.h"

int main(void)
{
  double p0[1] = {0.}, v0[1] = {0.}, pf[1] = {1.}, vf[1] = {0.}, af[1] = {0.},
         v_max[1] = {0.67}, a_max[1] = {0.2}, T, p[1], v[1], a[1], first_p = 0.;
  struct jmPS *ps;
  long i, bad = 0;
  for (i = 0; i < 100000; i++) {
    ps = NULL;
    if (jmCalcTrajectory(jmFastest, jmTylerA, 0.1, 1, p0, v0, pf, vf, af, 0., v_max, a_max, &T, &ps) != jmNoError) bad++;
    if (jmEvalTrajectory(ps, 2.25 + (i % 7) * 0.01, p, v, a) != jmNoError) bad++;
    if (i == 0) first_p = p[0];
    if (i % 7 == 0 && p[0] != first_p) bad++;
    if (T < 4.5 - 1e-9 || T > 4.5 + 1e-9) bad++;
    if (jmFreeTrajectory(&ps) != jmNoError || ps != NULL) bad++;
  }
  CHECK(bad == 0);
  CHECK(first_p > 0.49 && first_p < 0.51); /* half way at the midpoint */
  return check_summary("test_loop");
}

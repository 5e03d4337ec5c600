/* test_shaper.c -- the input-shaper entry point (jmShaper.h):
   a ZVD-shaped step takes the plain fastest time plus ZVD's one period,
   starts at p0 and ends on the target; two modes on one axis; an unshaped
   axis beside a shaped one; 3-hump EI at a 40 Hz mode; bad ids, counts, periods and NULL arrays give
   their codes; every struct is freed (valgrind checks). */
#include <math.h>
#include "jmShaper.h"
#include "check.h"

int main(void)
{
  double p0[2] = {0., 0.}, v0[2] = {0., 0.}, pf[2] = {1., 0.5}, vf[2] = {0., 0.};
  double af[2] = {0., 0.}, vmax[2] = {0.67, 0.67}, amax[2] = {0.2, 0.2};
  int n_modes[2] = {1, 0}, ids[2] = {jmsZVD, jmsZV};
  double period[2] = {1., 0.4}, zeta[2] = {0., 0.};
  double t = 0., p[2], v[2], a[2], plain = 0.;
  struct jmPS *ps = NULL;

  /* The plain fastest time of the 1-unit step at dt 0.01: 4.48 s. */
  CHECK_CODE(jmCalcTrajectory(jmFastestTime, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0.,
                              vmax, amax, &plain, &ps), jmNoError);
  CHECK(fabs(plain - 4.48) < 1e-9);

  /* ZVD for a 1 s mode adds one period. */
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmNoError);
  CHECK(fabs(t - (plain + 1.)) < 1e-9);
  CHECK(ps != NULL && ps->n_T == 548);
  CHECK_CODE(jmEvalTrajectory(ps, 0., p, v, a), jmNoError);
  CHECK(fabs(p[0]) < 1e-12 && fabs(v[0]) < 1e-12);
  CHECK_CODE(jmEvalTrajectory(ps, t, p, v, a), jmNoError);
  CHECK(fabs(p[0] - 1.) < 1e-9 && fabs(v[0]) < 1e-9);
  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);

  /* Two modes on axis 0 (ZVD at 1 s convolved with ZV at 0.4 s), axis 1
     unshaped; the shaped axis is the slower. */
  n_modes[0] = 2;
  n_modes[1] = 0;
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 2, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmNoError);
  CHECK(fabs(t - (plain + 1.2)) < 1e-9); /* ZVD 1 s + ZV 0.2 s */
  CHECK(ps->slowest[0] == 1 && ps->slowest[1] == 0);
  CHECK_CODE(jmEvalTrajectory(ps, t, p, v, a), jmNoError);
  CHECK(fabs(p[0] - 1.) < 1e-9 && fabs(p[1] - 0.5) < 1e-9);
  CHECK_CODE(jmFreeTrajectory(&ps), jmNoError);

  /* The fastest time alone: no struct. */
  n_modes[0] = 1;
  CHECK_CODE(jmShapedTrajectory(jmFastestTime, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax,
                                amax, n_modes, ids, period, zeta, 0., &t, &ps), jmNoError);
  CHECK(ps == NULL && fabs(t - (plain + 1.)) < 1e-9);

  /* Double-cycle Posicast adds one and a half periods. */
  ids[0] = jmsPosicastDouble;
  CHECK_CODE(jmShapedTrajectory(jmFastestTime, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax,
                                amax, n_modes, ids, period, zeta, 0., &t, &ps), jmNoError);
  CHECK(ps == NULL && fabs(t - (plain + 1.5)) < 1e-9);

  /* 3-hump EI for a 40 Hz mode (P = 0.025 s, zeta 0.02), at dt 1 ms: the
     design is the same at any unit of time, so it exists here as at 1 s.
     It adds its duration, 0.0498 s, to within two steps. */
  ids[0] = jms3HumpEI;
  period[0] = 0.025;
  zeta[0] = 0.02;
  CHECK_CODE(jmCalcTrajectory(jmFastestTime, jmTylerA, 0.001, 1, p0, v0, pf, vf, af, 0.,
                              vmax, amax, &plain, &ps), jmNoError);
  CHECK_CODE(jmShapedTrajectory(jmFastestTime, jmTylerA, 0.001, 1, p0, v0, pf, vf, af, 0., vmax,
                                amax, n_modes, ids, period, zeta, 0., &t, &ps), jmNoError);
  CHECK(ps == NULL && fabs(t - plain - 0.0498) < 0.0021);
  period[0] = 1.;
  zeta[0] = 0.;

  /* Bad input: each its code, *pTS untouched. */
  ids[0] = jmsPosicastDouble + 1;
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmpUnrecShapeError);
  ids[0] = 99;
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmpUnrecShapeError);
  ids[0] = jmsZVD;
  n_modes[0] = JM_MAX_MODES + 1;
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmpUnrecShapeError);
  n_modes[0] = 1;
  period[0] = -1.;
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmpNegP0Error);
  period[0] = 1.;
  zeta[0] = 1.;
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmpNegZetaError);
  zeta[0] = 0.;
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                NULL, ids, period, zeta, 0., &t, &ps), jmpNAxesError);
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, NULL, period, zeta, 0., &t, &ps), jmpNAxesError);
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 0, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmpNAxesError);
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, -0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 0., &t, &ps), jmpNegDtError);
  CHECK_CODE(jmShapedTrajectory((enum jmCalc)42, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax,
                                amax, n_modes, ids, period, zeta, 0., &t, &ps), jmpUnrecMode1Error);
  CHECK_CODE(jmShapedTrajectory(jmFastest, jmTylerA, 0.01, 1, p0, v0, pf, vf, af, 0., vmax, amax,
                                n_modes, ids, period, zeta, 2., &t, &ps), jmFailed);
  CHECK(ps == NULL);
  return check_summary("test_shaper");
}

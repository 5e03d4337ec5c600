/* test_multifault.c -- inputs with several faults at once get the code the
   1999 code returns first, because jm checks in the memo's order (memo
   sec. 2.1 E1-E10, sec. 3.1 E21-E30):

   jmCalcTrajectory: nAxes (E1); axis 0's dt, v_max, a_max, v0, vf, af and
   the af-nonzero rule (E2-E8); the mode (UnrecMode1/2); for jmSpecifyTime
   the time (E9); the profile (E10); then axis by axis, each axis's checks
   only after the earlier axes are searched or solved (Step 13 calls the
   function once per axis).

   jmPosicastTrajectory: nAxes (E21); axis 0's dt .. af, P, zeta (E22-E29);
   with one axis and P = 0 everything else is jmCalcTrajectory's (Step 22),
   with jmc codes; otherwise the mode (jmp), the time (E30, jmp), then the
   inner jmCalcTrajectory's af-nonzero rule and profile (jmc codes).

   Each row says where in the memo its answer comes from. (NULL pointers
   are this library's own codes: after the mode.) */
#include <math.h>
#include "jmInclude.h"
#include "check.h"

struct row {
  const char *why;
  int posicast, mode, funct, n;
  double dt, tf, T;
  double p0[2], v0[2], pf[2], vf[2], af[2], vmax[2], amax[2], P[2], zeta[2];
  int expected;
};

#define AX2(a, b) {a, b}
static const struct row rows[] = {
  /* several faults at once */
  {"E2 before the mode", 0, 99, jmTylerA, 1, -0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcNegDtError},
  {"E3 before E10", 0, jmFastest, 99, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(-1, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcNegVmaxError},
  {"E9 before E10", 0, jmSpecifyTime, 99, 1, 0.1, 0, 4.55,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcBadTError},
  {"E28; Posicast has no E8 of its own", 1, jmFastest, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0.01, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(-1, 0), AX2(0, 0), jmpNegP0Error},
  {"P = 0 is jmCalcTrajectory's: E9", 1, jmSpecifyTime, jmTylerA, 1, 0.1, 0, 4.55,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcBadTError},
  {"P = 0 is jmCalcTrajectory's: its mode", 1, 99, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcUnrecMode1Error},
  /* jmCalcTrajectory, one axis */
  {"E1 first", 0, 99, 99, 0, -1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(-1, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcNAxesError},
  {"E4 before E5", 0, jmFastest, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(5, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(-0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcNegAmaxError},
  {"E5 before E6", 0, jmFastest, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(5, 0), AX2(1, 1), AX2(5, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcV0BigError},
  {"E7 before E8", 0, jmFastest, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0.5, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcAfBigError},
  {"E8 before the mode", 0, 99, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0.01, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcAfNonzeroError},
  {"E8 with a bad profile (not jmTylerC)", 0, jmFastest, 99, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0.01, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcAfNonzeroError},
  {"the mode before E10", 0, 99, 99, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcUnrecMode1Error},
  {"E10 in the search's first trial", 0, jmFastestTime, 99, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcFunctEnumError},
  {"E11 after the checks: too short", 0, jmSpecifyTime, jmTylerA, 1, 0.1, 0, 4.4,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmFailed},
  /* jmCalcTrajectory, two axes (Step 13) */
  {"axis 1 is checked after the mode", 0, 99, jmTylerA, 2, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, -1), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcUnrecMode2Error},
  {"axis 0 before axis 1", 0, jmFastest, jmTylerA, 2, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, -1), AX2(-0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcNegAmaxError},
  {"axis 0's search fails before axis 1 is checked", 0, jmFastest, jmTylerB, 2, 0.1, 1, 0,
   AX2(0, 0), AX2(0, 0), AX2(100, 1), AX2(0.67, 0), AX2(0, 0), AX2(0.67, -1), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcKbigFailure},
  {"axis 0 searched, then axis 1 checked", 0, jmFastestTime, jmTylerA, 2, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, -1), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcNegVmaxError},
  {"axis 0 solved (too short) before axis 1 is checked", 0, jmSpecifyTime, jmTylerA, 2, 0.1, 0, 4.4,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, -1), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmFailed},
  {"axis 0's E9 before axis 1", 0, jmSpecifyTime, jmTylerA, 2, 0.1, 0, 4.55,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, -1), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcBadTError},
  {"axis 0's E10 before axis 1", 0, jmSpecifyTime, 99, 2, 0.1, 0, 10,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, -1), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcFunctEnumError},
  {"axis 1's E8 after axis 0 is solved", 0, jmSpecifyTime, jmTylerA, 2, 0.1, 0, 10,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0.01), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcAfNonzeroError},
  /* jmPosicastTrajectory */
  {"E25 before E29", 1, jmFastest, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(5, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(1, 0), AX2(-1, 0), jmpV0BigError},
  {"P = 0 handed over: E8 before the mode", 1, 99, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0.01, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmcAfNonzeroError},
  {"P > 0: the mode is Posicast's", 1, 99, jmTylerA, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(1, 0), AX2(0, 0), jmpUnrecMode1Error},
  {"P > 0: E30 before the inner E8", 1, jmSpecifyTime, jmTylerA, 1, 0.1, 0, 4.55,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0.01, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(1, 0), AX2(0, 0), jmpBadTError},
  {"P > 0: the inner E8 is jmc", 1, jmSpecifyTime, jmTylerA, 1, 0.1, 0, 10,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0.01, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(1, 0), AX2(0, 0), jmcAfNonzeroError},
  {"P > 0: E30 before the inner E10", 1, jmSpecifyTime, 99, 1, 0.1, 0, 4.55,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(1, 0), AX2(0, 0), jmpBadTError},
  {"P > 0: the inner E10 is jmc", 1, jmFastest, 99, 1, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(1, 0), AX2(0, 0), jmcFunctEnumError},
  {"two axes: the mode is Posicast's even with P = 0", 1, 99, jmTylerA, 2, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 0), AX2(0, 0), jmpUnrecMode2Error},
  {"two axes: axis 0 with P = 0 has jmc's E9", 1, jmSpecifyTime, jmTylerA, 2, 0.1, 0, 4.55,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(0, 1), AX2(0, 0), jmcBadTError},
  {"two axes: axis 0 with P > 0 has jmp's E30", 1, jmSpecifyTime, jmTylerA, 2, 0.1, 0, 4.55,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, 0.67), AX2(0.2, 0.2), AX2(1, 0), AX2(0, 0), jmpBadTError},
  {"two axes: axis 1's checks are Posicast's", 1, jmFastest, jmTylerA, 2, 0.1, 0, 0,
   AX2(0, 0), AX2(0, 0), AX2(1, 1), AX2(0, 0), AX2(0, 0), AX2(0.67, -1), AX2(0.2, 0.2), AX2(0, 1), AX2(0, 0), jmpNegVmaxError},
};

int main(void)
{
  size_t i;
  for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    const struct row *r = &rows[i];
    double p0[2], v0[2], pf[2], vf[2], af[2], vmax[2], amax[2], P[2], zeta[2], T = r->T;
    struct jmPS *ps = NULL;
    int j, got;
    for (j = 0; j < 2; j++) {
      p0[j] = r->p0[j]; v0[j] = r->v0[j]; pf[j] = r->pf[j]; vf[j] = r->vf[j]; af[j] = r->af[j];
      vmax[j] = r->vmax[j]; amax[j] = r->amax[j]; P[j] = r->P[j]; zeta[j] = r->zeta[j];
    }
    if (r->posicast)
      got = jmPosicastTrajectory((enum jmCalc)r->mode, (enum jmFunct)r->funct, r->dt, r->n,
                                 p0, v0, pf, vf, af, r->tf, vmax, amax, P, zeta, &T, &ps);
    else
      got = jmCalcTrajectory((enum jmCalc)r->mode, (enum jmFunct)r->funct, r->dt, r->n,
                             p0, v0, pf, vf, af, r->tf, vmax, amax, &T, &ps);
    if (got == r->expected && ps == NULL) {
      check_passed++;
    } else {
      char want[JM_MAX_ERROR_MSG_LENGTH], have[JM_MAX_ERROR_MSG_LENGTH];
      jmStrError(r->expected, want);
      jmStrError(got, have);
      check_failed++;
      fprintf(stderr, "row %d (%s): got %d \"%s\", expected %d \"%s\"%s\n", (int)i, r->why,
              got, have, r->expected, want, ps ? " (and a table)" : "");
      jmFreeTrajectory(&ps);
    }
  }
  return check_summary("test_multifault");
}

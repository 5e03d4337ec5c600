/* test_layout.c -- the generated header against the legacy definitions,
   transcribed from the memo's Appendix B: every enum value (and the online
   planner's codes after the legacy ones), the #defines, and
   sizeof/offsetof of every struct jmPS field. */
#include <stddef.h>
#include "jmInclude.h"
#include "check.h"

#define LEGACY_MAXNAXES 6
/* Appendix B, verbatim but for the name. */
struct legacy_jmPS {
  int    nAxes, n_T, slowest[LEGACY_MAXNAXES];
  double t_first, dt, v0[LEGACY_MAXNAXES], pf[LEGACY_MAXNAXES], vf[LEGACY_MAXNAXES], af[LEGACY_MAXNAXES],
         *pP[LEGACY_MAXNAXES], *pV[LEGACY_MAXNAXES], *pA[LEGACY_MAXNAXES];
  double t1, t2, t3, x[LEGACY_MAXNAXES], y[LEGACY_MAXNAXES],
         a1[LEGACY_MAXNAXES], v2[LEGACY_MAXNAXES], a3[LEGACY_MAXNAXES];
};

#define SAME_FIELD(f) do { \
  CHECK(offsetof(struct jmPS, f) == offsetof(struct legacy_jmPS, f)); \
  CHECK(sizeof(((struct jmPS *)0)->f) == sizeof(((struct legacy_jmPS *)0)->f)); } while (0)

int main(void)
{
  /* enum jmErrorCodes {jmNoError = 0, jmFailed, ...} in Appendix B's order
     (with the digit zero for the scan's VO/PO). */
  const int codes[] = {jmNoError, jmFailed, jmaPSAlocError, jmcAAlocError,
                   jmcAfBigError, jmcBadTError,
                   jmcFunctEnumError, jmcImpossError, jmcNAxesError,
                   jmcNegAmaxError, jmcNegDtError, jmcNegVmaxError,
                   jmcPAlocError, jmcTSAlocError, jmcUnrecFunctError,
                   jmcUnrecMode1Error, jmcUnrecMode2Error,
                   jmcV0BigError, jmcVAlocError, jmcVfBigError,
                   jmePNullError, jmeTSNullError, jmfNAxesError,
                   jmfTSNullError, jmhTSNullError, jmpAAlocError,
                   jmpAfBigError, jmpBadTError, jmpEvalError,
                   jmpNAxesError, jmpNegAmaxError, jmpNegDtError,
                   jmpNegP0Error, jmpNegVmaxError, jmpNegZetaError,
                   jmpPAlocError, jmpTSAlocError, jmpUnrecMode1Error,
                   jmpUnrecMode2Error, jmpUnrecShapeError,
                   jmpV0BigError, jmpVAlocError, jmpVfBigError,
                   jmcKbigFailure, jmcAfNonzeroError, jmcBigKtotalError,
                   jmpKbigFailure, jmpBigKtotalError, jmaUnrecModeError,
                   /* after the legacy codes, never renumbering them */
                   jmoNullError, jmoArrayNullError, jmoAlocError,
                   jmlJerkProfileError, jmlNegJmaxError, jmlPosLimitsError,
                   jmlOutsideError, jmlSyncEnumError};
  int i;
  CHECK(sizeof codes / sizeof codes[0] == 57);
  for (i = 0; i < 57; i++) CHECK(codes[i] == i);
  CHECK(jmaUnrecModeError == 48);
  CHECK(jmoNullError == 49 && jmoArrayNullError == 50 && jmoAlocError == 51);
  /* the letter-O spellings */
  CHECK(jmcVOBigError == jmcV0BigError && jmpVOBigError == jmpV0BigError && jmpNegPOError == jmpNegP0Error);
  /* enum jmFunct and enum jmCalc */
  CHECK(jmTylerA == 0 && jmTylerB == 1 && jmTylerC == 2 && jmSvH3 == 3 && jmSvH4 == 4);
  CHECK(jmFastest == 0 && jmFastestTime == 1 && jmSpecifyTime == 2 && jmTrial == 3 &&
        jmNoAloc == 4 && jmAlocAndInit == 5 && jmInitOnly == 6);
  CHECK(sizeof(enum jmCalc) == sizeof(int) && sizeof(enum jmErrorCodes) == sizeof(int));
  /* #defines */
  CHECK(MAXNAXES == 6);
  CHECK(JM_MAX_ERROR_MSG_LENGTH == 80);
  CHECK(PI == 3.1415926535897932);
  /* struct jmPS */
  CHECK(sizeof(struct jmPS) == sizeof(struct legacy_jmPS));
  SAME_FIELD(nAxes); SAME_FIELD(n_T); SAME_FIELD(slowest);
  SAME_FIELD(t_first); SAME_FIELD(dt); SAME_FIELD(v0); SAME_FIELD(pf); SAME_FIELD(vf); SAME_FIELD(af);
  SAME_FIELD(pP); SAME_FIELD(pV); SAME_FIELD(pA);
  SAME_FIELD(t1); SAME_FIELD(t2); SAME_FIELD(t3);
  SAME_FIELD(x); SAME_FIELD(y); SAME_FIELD(a1); SAME_FIELD(v2); SAME_FIELD(a3);
  /* math.h, stdio.h and stdlib.h come with the header, as in the original */
  CHECK(sqrt(4.0) == 2.0);
  CHECK(EXIT_SUCCESS == 0 && EOF < 0);
  /* the version macros match the library's version string */
  {
    char v[32];
    sprintf(v, "%d.%d.%d", JM_VERSION_MAJOR, JM_VERSION_MINOR, JM_VERSION_PATCH);
    CHECK(strcmp(v, jmVersion()) == 0);
  }
  return check_summary("test_layout");
}

/* jmDemoProgram -- program to illustrate use of jm package
   1999-12-13: D.Wells, NRAO-CV
   The memo's Figure 3, with the scan's losses restored (braces, nAxes = 2,
   `enum jmErrorCodes status`). It writes jmDemoProgramOut.txt in the
   current directory; c-tests/run.sh compares it with
   c-tests/expected/jmDemoProgramOut.txt byte for byte. */
#include "jmInclude.h"

int main(void)
{
  FILE   *fp;
  int    nAxes, n_rows, h_nAxes, h_n_T;
  double T, dt, tf, h_dt, h_t_first, T_e, p_e[2], v_e[2], a_e[2],
         p0[2], v0[2], pf[2], vf[2], af[2], v_max[2], a_max[2];
  char   string[JM_MAX_ERROR_MSG_LENGTH];
  enum   jmErrorCodes status;
  struct jmPS *pPS;

  fp = fopen("jmDemoProgramOut.txt", "w");
  if (fp == NULL) exit(EXIT_FAILURE);
  dt       = 0.020;      nAxes    = 2;
  /* initial conditions for trajectory: */
  p0[0]    = 104.144423; p0[1]    = 48.766487;
  v0[0]    = -0.000404;  v0[1]    = 0.000000;
  /* target trajectory to match: */
  tf = 9.9;
  pf[0]    = 106.603651; pf[1]    = 47.693706;
  vf[0]    = 0.003625;   vf[1]    = 0.003136;
  af[0]    = 0.;         af[1]    = 0.;
  /* capabilities of the system: */
  v_max[0] = 0.66;       v_max[1] = 0.33;
  a_max[0] = 0.2;        a_max[1] = 0.2;

  status = jmCalcTrajectory(jmFastest, jmTylerB, dt, nAxes,
                            p0, v0, pf, vf, af, tf, v_max, a_max, &T, &pPS);
  jmStrError(status,string); fprintf(fp,"jmCalcTrajectory() status: %s\n",string);
  if (status!=jmNoError) exit(EXIT_FAILURE);
  status = jmHeadTrajectory(pPS, &h_nAxes, &h_n_T, &h_t_first, &h_dt);
  jmStrError(status,string); fprintf(fp,"jmHeadTrajectory() status: %s\n",string);
  if (status!=jmNoError) exit(EXIT_FAILURE);
  T_e = 9.0137;
  status = jmEvalTrajectory(pPS, T_e, p_e, v_e, a_e);
  jmStrError(status,string); fprintf(fp,"jmEvalTrajectory() status: %s\n",string);
  if (status!=jmNoError) exit(EXIT_FAILURE);
  fprintf(fp, "T=%g, nAxes=%d, n_T=%d, dt=%g, T_e=%g, pva_e[1]=%g %g %g\n",
          T, h_nAxes, h_n_T, h_dt, T_e, p_e[1], v_e[1], a_e[1]);
  n_rows = 1.0 / dt; /* specify 1-second spacing in table */
  status = jmPrintTrajectory(fp, pPS, "jmDemoProgram output", -n_rows);
  jmStrError(status,string); fprintf(fp,"jmPrintTrajectory() status: %s\n",string);
  if (status!=jmNoError) exit(EXIT_FAILURE);
  status = jmFreeTrajectory(&pPS);
  jmStrError(status,string); fprintf(fp,"jmFreeTrajectory() status: %s\n", string);
  if (status!=jmNoError) exit(EXIT_FAILURE);
  fclose(fp);
  exit(EXIT_SUCCESS);
}

/* test_header_pi.c -- a caller that defines PI and MAXNAXES itself before
   including jmInclude.h (linked into test_header, which checks what these
   functions report). It compiles without a diagnostic, keeps its own
   values, and sees struct jmPS as every other caller does: the header
   defines the legacy names only where they are not defined, and sizes the
   struct with JM_MAXNAXES. */
#define PI 3.0f
#define MAXNAXES 2
#include "jmInclude.h"

void caller_own_names(double *pi, double *jm_pi, int *maxnaxes, int *jm_maxnaxes, size_t *size);
int caller_reads(struct jmPS *ps, double *last_p, double *end_p);

/* This file's PI and MAXNAXES, the header's JM_PI and JM_MAXNAXES, and
   its struct jmPS's size. */
void caller_own_names(double *pi, double *jm_pi, int *maxnaxes, int *jm_maxnaxes, size_t *size)
{
  *pi = PI;
  *jm_pi = JM_PI;
  *maxnaxes = MAXNAXES;
  *jm_maxnaxes = JM_MAXNAXES;
  *size = sizeof(struct jmPS);
}

/* Axis 0's last table position and the last axis's end position, read
   through this file's view of the struct; returns the number of per-axis
   columns that view has (0 if jmHeadTrajectory refuses the struct). */
int caller_reads(struct jmPS *ps, double *last_p, double *end_p)
{
  int n_axes = 0, n_T = 0;
  if (jmHeadTrajectory(ps, &n_axes, &n_T, NULL, NULL) != jmNoError || n_axes < 1 || n_T < 1)
    return 0;
  *last_p = ps->pP[0][n_T - 1];
  *end_p = ps->pf[n_axes - 1];
  return (int)(sizeof ps->pP / sizeof ps->pP[0]);
}

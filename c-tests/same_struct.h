/* same_struct.h -- byte-for-byte comparison of two trajectories, for the
   C suite's tests that hold one entry point's struct to another's. */
#ifndef JM_SAME_STRUCT_H
#define JM_SAME_STRUCT_H
#include <string.h>
#include "jmInclude.h"

/* Whether two arrays of doubles hold the same bytes. */
static int same_doubles(const double *x, const double *y, int n)
{
  return memcmp(x, y, (size_t)n * sizeof(double)) == 0;
}

/* Whether two structs are the same trajectory, byte for byte: every
   header field and every column of every axis. */
static int same_struct(const struct jmPS *x, const struct jmPS *y)
{
  int i, n = x->nAxes;
  if (x->nAxes != y->nAxes || x->n_T != y->n_T) return 0;
  if (memcmp(x->slowest, y->slowest, sizeof x->slowest) != 0) return 0;
  if (!same_doubles(&x->t_first, &y->t_first, 1) || !same_doubles(&x->dt, &y->dt, 1)) return 0;
  if (!same_doubles(&x->t1, &y->t1, 1) || !same_doubles(&x->t2, &y->t2, 1) ||
      !same_doubles(&x->t3, &y->t3, 1)) return 0;
  if (!same_doubles(x->v0, y->v0, n) || !same_doubles(x->pf, y->pf, n) ||
      !same_doubles(x->vf, y->vf, n) || !same_doubles(x->af, y->af, n)) return 0;
  if (!same_doubles(x->x, y->x, n) || !same_doubles(x->y, y->y, n) || !same_doubles(x->a1, y->a1, n) ||
      !same_doubles(x->v2, y->v2, n) || !same_doubles(x->a3, y->a3, n)) return 0;
  for (i = 0; i < n; i++)
    if (!same_doubles(x->pP[i], y->pP[i], x->n_T) || !same_doubles(x->pV[i], y->pV[i], x->n_T) ||
        !same_doubles(x->pA[i], y->pA[i], x->n_T)) return 0;
  return 1;
}

#endif

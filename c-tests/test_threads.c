/* test_threads.c -- simultaneous calls from several threads are safe and give
   the same numbers as sequential calls (the memo: "permits multiple
   invocations ... to execute simultaneously"). */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include "jmInclude.h"
#include "check.h"

#define N_THREADS 4
#define N_ROUNDS 25
#define N_SAMPLES 64

typedef struct { double T, p[N_SAMPLES][2], v[N_SAMPLES][2]; int status; } result;

/* The demo, or a Posicast 1-degree step, by kind. */
static void run(int kind, result *r)
{
  double p0[2] = {104.144423, 48.766487}, v0[2] = {-0.000404, 0.}, pf[2] = {106.603651, 47.693706},
         vf[2] = {0.003625, 0.003136}, af[2] = {0., 0.}, v_max[2] = {0.66, 0.33}, a_max[2] = {0.2, 0.2},
         P[2] = {1.0, 0.7}, zeta[2] = {0.0, 0.05}, pe[2], ve[2], ae[2];
  struct jmPS *ps = NULL;
  int i;
  if (kind == 0)
    r->status = jmCalcTrajectory(jmFastest, jmTylerB, 0.02, 2, p0, v0, pf, vf, af, 9.9, v_max, a_max, &r->T, &ps);
  else
    r->status = jmPosicastTrajectory(jmFastest, jmTylerA, 0.02, 2, p0, v0, pf, vf, af, 9.9, v_max, a_max, P, zeta, &r->T, &ps);
  for (i = 0; i < N_SAMPLES && r->status == jmNoError; i++) {
    r->status = jmEvalTrajectory(ps, -0.5 + i * (r->T + 1.0) / N_SAMPLES, pe, ve, ae);
    r->p[i][0] = pe[0]; r->p[i][1] = pe[1]; r->v[i][0] = ve[0]; r->v[i][1] = ve[1];
  }
  if (ps != NULL) jmFreeTrajectory(&ps);
}

static result reference[2];
static int mismatches[N_THREADS];

static void *worker(void *arg)
{
  int id = *(int *)arg, k;
  result r;
  for (k = 0; k < N_ROUNDS; k++) {
    int kind = (id + k) % 2;
    run(kind, &r);
    if (r.status != jmNoError || r.T != reference[kind].T ||
        memcmp(r.p, reference[kind].p, sizeof r.p) != 0 || memcmp(r.v, reference[kind].v, sizeof r.v) != 0)
      mismatches[id]++;
  }
  return NULL;
}

int main(void)
{
  pthread_t th[N_THREADS];
  int ids[N_THREADS], i;
  run(0, &reference[0]);
  run(1, &reference[1]);
  CHECK(reference[0].status == jmNoError && reference[1].status == jmNoError);
  CHECK(reference[0].T > 9.9 - 1e-9 && reference[0].T < 9.9 + 1e-9);
  for (i = 0; i < N_THREADS; i++) { ids[i] = i; CHECK(pthread_create(&th[i], NULL, worker, &ids[i]) == 0); }
  for (i = 0; i < N_THREADS; i++) { CHECK(pthread_join(th[i], NULL) == 0); CHECK(mismatches[i] == 0); }
  return check_summary("test_threads");
}

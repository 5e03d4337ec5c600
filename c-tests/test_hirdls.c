/* test_hirdls.c -- the HIRDLS C API (hirdls.h): tables from CSV with line
   and column errors, interpolation, the pretest, safing, the emergency stop,
   NULL pointers and bad enums, and every status message.
   `test_hirdls huge` instead feeds tables larger than the address space
   that run.sh gives it (ulimit -v 700000, about 683 MiB; not under
   valgrind): each is hirdlsOutOfMemory, never an abort. */
#include <math.h>
#include <string.h>
#include "hirdls.h"
#include "check.h"

static HirdlsConfig config(void)
{
  HirdlsConfig c;
  HirdlsAxisConfig a;
  memset(&c, 0, sizeof c);
  a.min = -50000.; a.max = 50000.; a.rate_max = 20000.; a.accel_max = 200000.;
  a.inertia = 2e-9; a.torque_constant = 0.05; a.resistance = 10.; a.spring = 0.; a.neutral = 0.;
  a.safe = 0.; a.safing_accel = 100000.; a.emergency_accel = 150000.;
  c.az = a;
  c.el = a;
  c.el.spring = 1e-7;
  return c;
}

/* Tables too large for a 683 MiB address space. The text is rows of
   "1,0,0,0,0" (10 bytes); an entry takes 40 bytes, its motion 128. */
static int huge(void)
{
  const char *head = "dt,az,el,az_rate,el_rate\n";
  size_t hl = strlen(head), n = 20000000UL, i;
  HirdlsTable *t = NULL;
  HirdlsMotion *m = NULL;
  HirdlsReport r;
  HirdlsConfig c = config();
  int line = -1, col = -1;
  char *csv = (char *)malloc(hl + n * 10 + 1); /* 200 MB */
  CHECK(csv != NULL);
  if (csv == NULL) return check_summary("test_hirdls huge");
  memcpy(csv, head, hl);
  for (i = 0; i < n; i++) memcpy(csv + hl + i * 10, "1,0,0,0,0\n", 10);
  csv[hl + n * 10] = '\0';
  /* 20 million entries (800 MB) do not fit beside their text */
  CHECK_CODE(hirdlsTableFromCsv(csv, NULL, &t, &line, &col), hirdlsOutOfMemory);
  CHECK(t == NULL && line == -1 && col == -1); /* nothing made, no position */
  /* 5 million (200 MB, 335 MB reserved) fit; their motion (640 MB) does not */
  csv[hl + 5000000UL * 10] = '\0';
  CHECK_CODE(hirdlsTableFromCsv(csv, NULL, &t, &line, &col), hirdlsOk);
  free(csv);
  CHECK(hirdlsTableLength(t) == 5000000);
  CHECK_CODE(hirdlsMotionNew(t, 2, &m), hirdlsOutOfMemory);
  CHECK(m == NULL);
  /* the pretest reads the entries in constant memory: it runs */
  CHECK_CODE(hirdlsPretest(t, &c, 0, &r), hirdlsOk);
  CHECK(r.n_violations == 0 && r.duration == 5e6);
  hirdlsTableFree(t);
  CHECK(strcmp(hirdlsStrError(hirdlsOutOfMemory), "out of memory: the table is too large for the memory available") == 0);
  return check_summary("test_hirdls huge");
}

int main(int argc, char **argv)
{
  const char *csv = "dt,az,el,az_rate,el_rate\n# two steps\n0.5,1000,-2000,0,0\n0.5,1000,-2000,0,0\n";
  HirdlsTable *t = NULL;
  HirdlsMotion *m = NULL;
  HirdlsAxisState s;
  HirdlsReport r;
  HirdlsSafing sf;
  HirdlsEStop es;
  HirdlsState st;
  HirdlsConfig c = config();
  int line = 0, col = 0, stopped = -1, i;
  if (argc > 1 && strcmp(argv[1], "huge") == 0) return huge();

  /* tables */
  CHECK_CODE(hirdlsTableFromCsv(csv, &c.initial, &t, &line, &col), hirdlsOk);
  CHECK(hirdlsTableLength(t) == 2);
  CHECK_CODE(hirdlsTableFromCsv("dt,az,el,az_rate,el_rate\n1,2,x,4,5\n", NULL, &t, &line, &col), hirdlsCsvError);
  CHECK(line == 2 && col == 5);
  CHECK_CODE(hirdlsTableFromCsv("dt,az,el,az_rate,el_rate\n0,2,3,4,5\n", NULL, &t, NULL, NULL), hirdlsCsvError);
  CHECK_CODE(hirdlsTableFromCsv(NULL, NULL, &t, NULL, NULL), hirdlsNullPointer);
  CHECK_CODE(hirdlsTableFromCsv(csv, NULL, NULL, NULL, NULL), hirdlsNullPointer);
  CHECK(hirdlsTableLength(NULL) == 0);
  CHECK(hirdlsTableLength(t) == 2); /* errors left the table alone */

  /* interpolation: the end of entry 1 is exactly its state, for each profile */
  for (i = 0; i < 3; i++) {
    CHECK_CODE(hirdlsMotionNew(t, i, &m), hirdlsOk);
    CHECK(hirdlsMotionDuration(m) == 1.0);
    CHECK_CODE(hirdlsMotionEval(m, 0, 0.5, &s), hirdlsOk);
    CHECK(fabs(s.angle - 1000.) < 1e-9 && fabs(s.rate) < 1e-9);
    CHECK_CODE(hirdlsMotionEval(m, 1, 0.25, &s), hirdlsOk);
    CHECK(fabs(s.angle + 1000.) < 1e-9); /* half way at the mid-point */
    hirdlsMotionFree(m);
    m = NULL;
  }
  CHECK_CODE(hirdlsMotionNew(t, 3, &m), hirdlsBadProfile);
  CHECK_CODE(hirdlsMotionNew(t, -1, &m), hirdlsBadProfile);
  CHECK_CODE(hirdlsMotionNew(NULL, 0, &m), hirdlsNullPointer);
  CHECK_CODE(hirdlsMotionNew(t, 0, NULL), hirdlsNullPointer);
  CHECK(m == NULL);
  CHECK_CODE(hirdlsMotionNew(t, 0, &m), hirdlsOk);
  CHECK_CODE(hirdlsMotionEval(m, 2, 0., &s), hirdlsBadAxis);
  CHECK_CODE(hirdlsMotionEval(m, 0, 0. / 0., &s), hirdlsBadNumber);
  CHECK_CODE(hirdlsMotionEval(m, 0, 0., NULL), hirdlsNullPointer);
  CHECK_CODE(hirdlsMotionEval(NULL, 0, 0., &s), hirdlsNullPointer);
  { double d = hirdlsMotionDuration(NULL); CHECK(d != d); } /* NaN (C89 has no isnan) */

  /* the pretest: constant acceleration 4*1000/0.5^2 = 16000 on az */
  CHECK_CODE(hirdlsPretest(t, &c, 0, &r), hirdlsOk);
  CHECK(fabs(r.az.peak_accel - 16000.) < 1e-9 && r.n_violations == 0 && r.duration == 1.0);
  CHECK(r.az.avg_power > 0. && r.el.min_angle == -2000.);
  CHECK_CODE(hirdlsPretest(t, &c, 2, &r), hirdlsOk);
  CHECK(fabs(r.az.peak_accel - 32000.) < 1e-9); /* versine: twice the mean */
  c.az.max = 500.;
  CHECK_CODE(hirdlsPretest(t, &c, 0, &r), hirdlsOk);
  CHECK(r.n_violations == 2); /* entries 1 and 2 pass az max */
  c.az.max = c.az.min;
  CHECK_CODE(hirdlsPretest(t, &c, 0, &r), hirdlsBadConfig);
  c = config();
  CHECK_CODE(hirdlsPretest(t, NULL, 0, &r), hirdlsNullPointer);
  CHECK_CODE(hirdlsPretest(t, &c, 7, &r), hirdlsBadProfile);

  /* safing from a state, and during the table */
  st.az = 4000.; st.el = -3000.; st.az_rate = 0.; st.el_rate = -500.; /* el moving away: case 1 */
  CHECK_CODE(hirdlsSafeFromState(&c, &st, 0., 0, &sf), hirdlsOk);
  CHECK(sf.interval > 0. && sf.speed_limit_met == 1 && sf.az_case == 3 && sf.el_case == 1);
  CHECK(sf.method == 0 && sf.within_limits == 1 && sf.limit_axis == -1 && sf.estop == 0);
  CHECK(sf.az_n_pieces == 2 && sf.el_n_pieces == 2 && sf.el_travel_max <= 0.);
  CHECK_CODE(hirdlsSafeDuring(m, &c, 0.2, &sf), hirdlsOk);
  CHECK(sf.start_time == 0.25 && fabs(sf.start.az - 500.) < 1e-9);
  /* the memo's three alternatives at t = 0.2, where az accelerates at 16000
     and el at -32000: (1) at once, (2) at the half-interval, (3) by threshold */
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 1, 0., &sf), hirdlsOk);
  CHECK(sf.start_time == 0.2 && fabs(sf.start.az - 320.) < 1e-9 && fabs(sf.start.el_rate + 6400.) < 1e-9);
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 2, 0., &sf), hirdlsOk);
  CHECK(sf.start_time == 0.25);
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 3, 40000., &sf), hirdlsOk);
  CHECK(sf.start_time == 0.2);
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 3, 20000., &sf), hirdlsOk);
  CHECK(sf.start_time == 0.25); /* el's 32000 is above it */
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 3, -1., &sf), hirdlsBadNumber);
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 0, 0., &sf), hirdlsBadAlternative);
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 4, 0., &sf), hirdlsBadAlternative);
  CHECK_CODE(hirdlsSafeWhen(NULL, &c, 0.2, 1, 0., &sf), hirdlsNullPointer);
  CHECK_CODE(hirdlsSafeWhen(m, &c, 0.2, 1, 0., NULL), hirdlsNullPointer);
  /* alpha_x and alpha_E from the drives (the memo's derivation): 2 drives of
     50, spring 0.5 over +-40, inertia 2: (100 - 0.5*40)/2 and (100 + 0.5*30)/2 */
  {
    HirdlsAxisConfig ax = c.el, out;
    HirdlsMotor mo;
    ax.inertia = 2.; ax.spring = 0.5; ax.min = -40.; ax.max = 40.; ax.neutral = 0.;
    mo.torque = 50.; mo.drives = 2; mo.working = 2;
    CHECK_CODE(hirdlsAxisWithMotor(&ax, &mo, &out), hirdlsOk);
    CHECK(out.safing_accel == 40. && out.emergency_accel == 57.5 && out.max == 40.);
    mo.working = 1; /* one elevation drive out */
    CHECK_CODE(hirdlsAxisWithMotor(&ax, &mo, &ax), hirdlsOk); /* in place */
    CHECK(ax.safing_accel == 15. && ax.emergency_accel == 32.5);
    mo.working = 3;
    CHECK_CODE(hirdlsAxisWithMotor(&ax, &mo, &out), hirdlsBadConfig);
    mo.working = 1; mo.torque = 10.; /* cannot hold the spring at the limit */
    CHECK_CODE(hirdlsAxisWithMotor(&ax, &mo, &out), hirdlsBadConfig);
    CHECK_CODE(hirdlsAxisWithMotor(NULL, &mo, &out), hirdlsNullPointer);
    CHECK_CODE(hirdlsAxisWithMotor(&ax, NULL, &out), hirdlsNullPointer);
    CHECK_CODE(hirdlsAxisWithMotor(&ax, &mo, NULL), hirdlsNullPointer);
  }
  /* the first plan found to pass a limit (rates as examples/limits.toml): the memo's plan
     would pass az max 50000; braking first stops at 46125 and stays inside */
  c.az.rate_max = 40000.; c.el.rate_max = 40000.; c.el.safe = -10000.;
  st.az = 40000.; st.el = -10000.; st.az_rate = 35000.; st.el_rate = 0.;
  CHECK_CODE(hirdlsSafeFromState(&c, &st, 0., 0, &sf), hirdlsOk);
  CHECK(sf.method == 2 && sf.within_limits == 1 && sf.speed_limit_met == 1 && sf.estop == 0);
  CHECK(sf.limit_axis == 0 && sf.limit == 50000.);
  CHECK(sf.az_n_pieces == 3 && fabs(sf.az_travel_max - 46125.) < 1e-6 && sf.az_travel_max <= 50000.);
  CHECK(fabs(sf.az_pieces[0].duration - 0.35) < 1e-12 && sf.az_pieces[0].accel == -100000.);
  /* unstoppable even at alpha_E: the e-stop takes over, and says where it ends */
  st.az = 49900.; st.az_rate = 19000.;
  CHECK_CODE(hirdlsSafeFromState(&c, &st, 0., 0, &sf), hirdlsOk);
  CHECK(sf.method == 3 && sf.estop == 1 && sf.within_limits == 0 && sf.estop_info.az_stop_angle > 50000.);
  c = config();
  st.az = 1. / 0.;
  CHECK_CODE(hirdlsSafeFromState(&c, &st, 0., 0, &sf), hirdlsBadNumber);
  CHECK_CODE(hirdlsSafeFromState(&c, NULL, 0., 0, &sf), hirdlsNullPointer);
  CHECK_CODE(hirdlsSafeDuring(m, &c, 0. / 0., &sf), hirdlsBadNumber);

  /* the emergency stop: the table stays inside, a fast ramp does not */
  CHECK_CODE(hirdlsEmergencyMonitor(m, &c, 100., &es, &stopped), hirdlsOk);
  CHECK(stopped == 0);
  hirdlsMotionFree(m);
  hirdlsTableFree(t);
  st.az = 40000.; st.el = 0.; st.az_rate = 20000.; st.el_rate = 0.;
  CHECK_CODE(hirdlsTableFromCsv("dt,az,el,az_rate,el_rate\n2,80000,0,20000,0\n", &st, &t, NULL, NULL), hirdlsOk);
  CHECK_CODE(hirdlsMotionNew(t, 0, &m), hirdlsOk);
  CHECK_CODE(hirdlsEmergencyMonitor(m, &c, 50., &es, &stopped), hirdlsOk);
  CHECK(stopped == 1 && es.axis == 0 && es.az_stop_angle <= c.az.max && es.az_stop_angle > 40000.);
  CHECK_CODE(hirdlsEmergencyMonitor(m, &c, 0., &es, &stopped), hirdlsBadNumber);
  CHECK_CODE(hirdlsEmergencyMonitor(m, &c, 50., NULL, &stopped), hirdlsNullPointer);
  hirdlsMotionFree(m);
  hirdlsTableFree(t);
  hirdlsTableFree(NULL);
  hirdlsMotionFree(NULL);

  /* messages */
  for (i = 0; i <= hirdlsOutOfMemory; i++) CHECK(hirdlsStrError(i) != NULL && strlen(hirdlsStrError(i)) > 0);
  CHECK(strcmp(hirdlsStrError(hirdlsCsvError), "malformed scan-table CSV") == 0);
  CHECK(strcmp(hirdlsStrError(99), "unknown HIRDLS status") == 0);
  return check_summary("test_hirdls");
}

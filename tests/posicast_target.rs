//! Posicast toward a moving, accelerating target (tf != 0,
//! af != 0) lands on it at T for every profile, not af*lead²/2 away as
//! the 1999 code did for all but TylerC.
//!
//! Undamped, the table's last segment ends on the target position to
//! rounding, and its end velocity is the target's to the half-step fit's
//! accuracy: within a_max*dt²/2 when P/4 is a whole number of steps (the
//! kink where the delayed copy leaves the inner trajectory falls on T; what
//! is left is the inner table's own fit at dt/4; measured up to 0.24
//! a_max*dt²), otherwise within a_max*dt/4 (the kink falls inside the last
//! step; measured up to 0.105 a_max*dt). The header carries the target's
//! exact pf and vf, which evaluation after T uses.

mod common;
use common::Rng;
use jm::{Generator, Move, Profile};

const PROFILES: [Profile; 5] = [
    Profile::TylerA,
    Profile::TylerB,
    Profile::TylerC,
    Profile::SvH3,
    Profile::SvH4,
];

#[test]
fn posicast_lands_on_an_accelerating_target() {
    let mut r = Rng::new(14);
    let mut landed = [0; 5];
    for k in 0..1500 {
        let pi = k % 5;
        let profile = PROFILES[pi];
        let (v_max, a_max) = (r.range(0.3, 1.), r.range(0.1, 0.4));
        // TylerC needs |af| < a_max/3 (docs/c.md); the others any af.
        let af = r.range(-0.3, 0.3) * a_max;
        let tf = r.range(0.5, 3.);
        let vf = r.range(-0.2, 0.2) * v_max;
        let dt = [0.1, 0.02, 0.001][r.below(3)];
        // Half of the periods make P/4 a whole number of steps.
        let period = if r.chance(0.5) {
            4. * dt * (r.range(0.6, 1.5) / (4. * dt)).round()
        } else {
            r.range(0.6, 1.5)
        };
        let m = Move::new(r.range(-1., 1.), r.range(-2., 2.), v_max, a_max)
            .velocities(r.range(-0.3, 0.3) * v_max, vf)
            .final_accel(af)
            .posicast(period, 0.);
        let Ok(t) = Generator::new(profile, dt)
            .target_time(tf)
            .axis(m.clone())
            .fastest()
        else {
            continue; // an infeasible target (it outruns v_max)
        };
        let a = &t.axes()[0];
        let n = t.n_t() - 1;
        let end = a.positions()[n] + a.velocities()[n] * dt + a.accelerations()[n] * dt * dt / 2.;
        let v_end = a.velocities()[n] + a.accelerations()[n] * dt;
        let td = t.duration() - tf;
        let (pfp, vfp) = (m.pf + vf * td + af * td * td / 2., vf + af * td);
        assert_eq!((a.header.pf, a.header.vf), (pfp, vfp), "{profile:?} {m:?}");
        let scale = 1. + pfp.abs() + m.p0.abs();
        assert!(
            (end - pfp).abs() <= 1e-12 * scale,
            "{profile:?} dt {dt} {m:?}: ends {end}, target {pfp}"
        );
        let aligned = ((period / 4. / dt) - (period / 4. / dt).round()).abs() < 1e-9;
        let v_tol = if aligned {
            a_max * dt * dt / 2.
        } else {
            a_max * dt / 4.
        };
        assert!(
            (v_end - vfp).abs() <= v_tol,
            "{profile:?} dt {dt} P {period} {m:?}: v {v_end}, target {vfp}"
        );
        landed[pi] += 1;
    }
    assert!(landed.iter().all(|&c| c > 100), "{landed:?}");
}

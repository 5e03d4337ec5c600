//! Long moves and large positions: no artificial limit on `T/dt`,
//! and a PVA fit whose velocities and accelerations do not depend on where
//! the move starts.

use jm::{Generator, Move, Profile};

/// The largest |A| and |V| of a table.
fn peaks(t: &jm::Trajectory) -> (f64, f64) {
    let a = &t.axes()[0];
    let pa = a
        .accelerations()
        .iter()
        .fold(0., |m: f64, x| m.max(x.abs()));
    let pv = a.velocities().iter().fold(0., |m: f64, x| m.max(x.abs()));
    (pa, pv)
}

/// 360° slews at 100 Hz and 1 kHz and a 100° move at 10 kHz: the fastest
/// whole multiple of dt (T - dt is infeasible, T is not), and the table ends
/// on target, for TylerA, TylerB, SvH3 and Posicast.
#[test]
fn full_slews_at_servo_rates() {
    let cases = [(360., 0.01), (360., 0.001), (100., 0.0001)];
    let shapes: [(Profile, bool); 4] = [
        (Profile::TylerA, false),
        (Profile::TylerB, false),
        (Profile::SvH3, false),
        (Profile::TylerA, true),
    ];
    for (pf, dt) in cases {
        for (profile, posicast) in shapes {
            let mut m = Move::new(0.0, pf, 0.67, 0.2);
            if posicast {
                m = m.posicast(1.0, 0.0);
            }
            let g = Generator::new(profile, dt).axis(m);
            let t = g.fastest_time().unwrap();
            let n = (t / dt).round();
            assert_eq!(t, n * dt, "{profile} {pf} {dt}");
            assert!(n > 32768., "past the memo's 2^15 steps");
            assert_eq!(g.trial(t), Ok(true));
            assert_eq!(
                g.trial(t - dt),
                Ok(false),
                "{profile} {pf} {dt}: T - dt feasible"
            );
            if profile == Profile::TylerA && !posicast {
                // Accelerate for v/a, coast, brake: T* = pf/v + v/a.
                assert_eq!(n, ((pf / 0.67 + 0.67 / 0.2) / dt).ceil());
            }
            let traj = g.fastest().unwrap();
            assert_eq!(traj.n_t() as f64, n);
            let a = traj.axes()[0].clone();
            let last = a.positions().len() - 1;
            let end = a.positions()[last]
                + a.velocities()[last] * dt
                + 0.5 * a.accelerations()[last] * dt * dt;
            assert!(
                (end - pf).abs() < 1e-9 * pf,
                "{profile} {pf} {dt}: ends at {end}"
            );
            assert_eq!(traj.eval(t + 1.0).unwrap()[0].p, pf);
            let (pa, pv) = peaks(&traj);
            let a_tol = if posicast { 5e-3 } else { 1e-6 };
            assert!(pa <= 0.2 * (1. + a_tol), "{profile} {pf} {dt}: |A| {pa}");
            assert!(pv <= 0.67 + 0.2 * dt / 3., "{profile} {pf} {dt}: |V| {pv}");
        }
    }
}

/// After the fit, |A| <= a_max (1 + 1e-6) and |V| <= v_max + a_max dt/3 for
/// positions offset up to 1e10, at dt 0.1, 0.02 and 0.001 (every profile);
/// Posicast's table at an offset equals its table at 0 to 1e-6 a_max.
#[test]
fn tables_far_from_zero_keep_their_limits() {
    for dt in [0.1, 0.02, 0.001] {
        for offset in [0., 1e4, 1e8, 1e10, -1e10] {
            for profile in Profile::ALL {
                for (d, v0, vf, af) in [
                    (1., 0., 0., 0.),
                    (-10., 0.1, -0.05, 0.),
                    (3., 0., 0.02, 0.05),
                ] {
                    if af != 0. && profile != Profile::TylerC {
                        continue;
                    }
                    let m = Move::new(offset, offset + d, 0.67, 0.2)
                        .velocities(v0, vf)
                        .final_accel(af);
                    let traj = Generator::new(profile, dt).axis(m).fastest().unwrap();
                    let (pa, pv) = peaks(&traj);
                    assert!(
                        pa <= 0.2 * (1. + 1e-6),
                        "{profile} dt {dt} at {offset}: |A| {pa}"
                    );
                    assert!(
                        pv <= 0.67 + 0.2 * dt / 3.,
                        "{profile} dt {dt} at {offset}: |V| {pv}"
                    );
                }
            }
            let near = Generator::new(Profile::TylerB, dt)
                .axis(Move::new(0., 1., 0.67, 0.2).posicast(1.0, 0.05))
                .fastest()
                .unwrap();
            let far = Generator::new(Profile::TylerB, dt)
                .axis(Move::new(offset, offset + 1., 0.67, 0.2).posicast(1.0, 0.05))
                .fastest()
                .unwrap();
            assert_eq!(near.n_t(), far.n_t());
            let (an, af) = (
                near.axes()[0].accelerations(),
                far.axes()[0].accelerations(),
            );
            let worst = an
                .iter()
                .zip(af)
                .map(|(x, y)| (x - y).abs())
                .fold(0., f64::max);
            assert!(
                worst <= 0.2e-6,
                "Posicast dt {dt} at {offset}: A moved by {worst}"
            );
        }
    }
}

//! The numeric domain. Inside it (every input 0 or of magnitude
//! 1e-100..1e100) a trajectory is finite and honours its bounds at any
//! scale; outside it the request is refused with `Failed` (C: `jmFailed`),
//! never answered with NaN rows or a wrong `T` as success.

mod common;
use common::Rng;
use jm::trajectory::{out_of_domain, DOMAIN_MAX, DOMAIN_MIN};
use jm::{Code, ErrorKind, Generator, Move, Profile, Trajectory};

/// Every profile, the C enum's five and TylerAC: the domain and the scale
/// invariance are the same for all.
const PROFILES: [Profile; 6] = Profile::ALL;

/// A moderate random move (the scale-1 problem); for the accelerated frame
/// (TylerC, TylerAC), with a final acceleration.
fn base(r: &mut Rng, profile: Profile) -> Move {
    let v_max = r.range(0.1, 2.);
    let a_max = r.range(0.05, 1.);
    let af = if profile.accelerated_frame() {
        r.range(-0.5, 0.5) * a_max
    } else {
        0.
    };
    Move::new(r.range(-50., 50.), r.range(-50., 50.), v_max, a_max)
        .velocities(r.range(-0.9, 0.9) * v_max, r.range(-0.9, 0.9) * v_max)
        .final_accel(af)
}

fn scaled(m: &Move, s: f64) -> Move {
    Move {
        p0: m.p0 * s,
        v0: m.v0 * s,
        pf: m.pf * s,
        vf: m.vf * s,
        af: m.af * s,
        v_max: m.v_max * s,
        a_max: m.a_max * s,
        cancel: m.cancel.clone(),
        a0: m.a0.map(|a| a * s),
        j_max: m.j_max.map(|j| j * s),
        p_limits: m.p_limits.map(|(lo, hi)| (lo * s, hi * s)),
    }
}

/// Every value finite, |V| <= v_max + a_max*dt/3 and |A| <= a_max, with
/// the relative slack the invariants test allows (1e-9 on V, 1e-6 on A).
fn honours(t: &Trajectory, moves: &[Move], dt: f64) -> Result<(), String> {
    for (i, (ax, m)) in t.axes().iter().zip(moves).enumerate() {
        let v_lim = (m.v_max + m.a_max * dt / 3.) * (1. + 1e-9);
        let a_lim = m.a_max * (1. + 1e-6);
        for ((p, v), a) in ax
            .positions()
            .iter()
            .zip(ax.velocities())
            .zip(ax.accelerations())
        {
            if !(p.is_finite() && v.is_finite() && a.is_finite()) {
                return Err(format!("axis {i}: non-finite row {p} {v} {a}"));
            }
            if v.abs() > v_lim || a.abs() > a_lim {
                return Err(format!("axis {i}: |V| {v} > {v_lim} or |A| {a} > {a_lim}"));
            }
        }
    }
    Ok(())
}

/// Scale invariance from 1e-90 to 1e90: scaling every position, velocity
/// and acceleration by `s` leaves the fastest `T` alone and scales the
/// table by `s` (to the rounding of either side: 16 (n+1) ulps of the
/// positions, over dt for V and dt^2 for A), every table honouring its
/// bounds.
#[test]
fn any_scale_in_the_domain_gives_the_same_motion() {
    let mut r = Rng::new(10);
    let mut same = 0;
    for k in 0..2000 {
        let profile = PROFILES[k % 6];
        let dt = [0.02, 0.1, 0.05][(k / 6) % 3];
        let m = base(&mut r, profile);
        let s = 10f64.powf(r.range(-90., 90.));
        let g = |m: Move| Generator::new(profile, dt).axis(m);
        let (one, big) = (g(m.clone()).fastest(), g(scaled(&m, s)).fastest());
        let (one, big) = match (one, big) {
            (Ok(a), Ok(b)) => (a, b),
            // An infeasible move is refused alike at every scale.
            (Err(a), Err(b)) if a == b => {
                same += 1;
                continue;
            }
            (a, b) => panic!("{profile:?} {m:?} x {s}: {:?} vs {:?}", a.err(), b.err()),
        };
        honours(&big, &[scaled(&m, s)], dt).unwrap_or_else(|e| panic!("{m:?} x {s}: {e}"));
        // T is a whole multiple of dt found by rounding: a borderline case
        // may land one step apart at another scale, never further.
        let dn = big.n_t() as i64 - one.n_t() as i64;
        assert!(
            dn.abs() <= 1,
            "{profile:?} {m:?} x {s}: {} vs {}",
            one.n_t(),
            big.n_t()
        );
        if dn != 0 {
            continue;
        }
        same += 1;
        let (a, b) = (&one.axes()[0], &big.axes()[0]);
        // Each side rounds its own way: the positions agree to the rounding
        // of a motion n steps long (16 (n+1) ulps of the largest |P|; the
        // region times carry it), and V and A, fitted from the positions,
        // to that over dt and dt^2.
        let p_size = a.positions().iter().fold(0f64, |m, v| m.max(v.abs())) * s;
        for (k, (x, y)) in [
            (a.positions(), b.positions()),
            (a.velocities(), b.velocities()),
            (a.accelerations(), b.accelerations()),
        ]
        .into_iter()
        .enumerate()
        {
            let size = x.iter().fold(0f64, |m, v| m.max(v.abs())) * s;
            let n = one.n_t() as f64 + 1.;
            let tol = 1e-13 * size + 16. * n * f64::EPSILON * p_size / dt.powi(k as i32);
            for (u, w) in x.iter().zip(y) {
                assert!(
                    (u * s - w).abs() <= tol,
                    "{profile:?} {m:?} x {s}: column {k}: {} vs {w}",
                    u * s
                );
            }
        }
    }
    assert!(same >= 1990, "{same} of 2000 at the same T");
}

/// Independent random magnitudes over the whole domain: every answer is a
/// refusal or a table that honours its bounds.
#[test]
fn random_magnitudes_over_the_domain_are_refused_or_honoured() {
    let mut r = Rng::new(11);
    let mag = |r: &mut Rng| 10f64.powf(r.range(-100., 100.));
    let (mut built, mut refused) = (0, 0);
    for k in 0..20_000 {
        let profile = PROFILES[k % 6];
        let dt = mag(&mut r);
        let v_max = mag(&mut r);
        let a_max = mag(&mut r);
        let sign = |r: &mut Rng| if r.chance(0.5) { 1. } else { -1. };
        let m = Move::new(
            sign(&mut r) * mag(&mut r),
            sign(&mut r) * mag(&mut r),
            v_max,
            a_max,
        )
        .velocities(r.range(-1., 1.) * v_max, r.range(-1., 1.) * v_max);
        let g = Generator::new(profile, dt).axis(m.clone());
        match g.fastest_time() {
            Err(_) => refused += 1,
            Ok(t) => {
                assert!(t.is_finite() && t > 0., "{m:?} dt {dt}: T {t}");
                // Only tables of a sensible size are built.
                if t / dt <= 20_000. {
                    let traj = g.fastest().expect("fastest_time succeeded");
                    honours(&traj, std::slice::from_ref(&m), dt)
                        .unwrap_or_else(|e| panic!("{m:?} dt {dt}: {e}"));
                    built += 1;
                }
            }
        }
    }
    assert!(
        built > 500 && refused > 500,
        "{built} built, {refused} refused"
    );
}

/// Just outside the domain, each input in turn is refused with `Failed`
/// and named by `out_of_domain`; so are a move whose distance overflows
/// and one whose limits are below the domain.
#[test]
fn outside_the_domain_is_failed() {
    let ok = Move::new(0., 1., 0.67, 0.2);
    for (x, name) in [(DOMAIN_MAX * 1.0001, "big"), (DOMAIN_MIN * 0.9999, "small")] {
        let fields: [(&str, Move); 7] = [
            (
                "p0",
                Move {
                    p0: x,
                    ..ok.clone()
                },
            ),
            (
                "v0",
                Move {
                    v0: x.min(0.5),
                    ..ok.clone()
                },
            ),
            (
                "pf",
                Move {
                    pf: x,
                    ..ok.clone()
                },
            ),
            (
                "vf",
                Move {
                    vf: x.min(0.5),
                    ..ok.clone()
                },
            ),
            (
                "af",
                Move {
                    af: x.min(0.1),
                    ..ok.clone()
                },
            ),
            (
                "v_max",
                Move {
                    v_max: x,
                    ..ok.clone()
                },
            ),
            (
                "a_max",
                Move {
                    a_max: x,
                    ..ok.clone()
                },
            ),
        ];
        for (field, m) in fields {
            if field.starts_with('v') && field != "v_max" && x > 1. || field == "af" && x > 1. {
                continue; // would be refused as v0/vf/af too big first
            }
            let g = Generator::new(Profile::TylerC, 0.1).axis(m.clone());
            let e = g.fastest().unwrap_err();
            assert_eq!(e.kind(), ErrorKind::OutOfDomain, "{name} {field}");
            assert_eq!((e.axis(), e.field()), (Some(0), Some(field)), "{name}");
            assert_eq!(e.code(g.entry()), Code::Failed);
            assert_eq!(
                out_of_domain(0.1, 0., &[m]),
                Some(format!("axis 0 {field}"))
            );
        }
        let g = Generator::new(Profile::TylerA, x).axis(ok.clone());
        let e = g.fastest().unwrap_err();
        assert_eq!(
            (e.kind(), e.axis(), e.field()),
            (ErrorKind::OutOfDomain, None, Some("dt")),
            "{name}"
        );
        let g = Generator::new(Profile::TylerA, 0.1)
            .target_time(x)
            .axis(ok.clone());
        let e = g.fastest().unwrap_err();
        assert_eq!(
            (e.kind(), e.axis(), e.field()),
            (ErrorKind::OutOfDomain, None, Some("tf")),
            "{name}"
        );
        let pc = ok.clone().posicast(x, 0.);
        assert_eq!(
            out_of_domain(0.1, 0., std::slice::from_ref(&pc)),
            Some("axis 0 period".into())
        );
        let g = Generator::new(Profile::TylerA, 0.1).axis(pc);
        let e = g.fastest().unwrap_err();
        assert_eq!(
            (e.kind(), e.field()),
            (ErrorKind::OutOfDomain, Some("period")),
            "{name}"
        );
        assert_eq!(e.code(g.entry()), Code::Failed);
    }
    // A move from 1e308 to -1e308 (its distance overflows), and one of
    // 1e-170 with limits of 1e-170 (below the domain).
    let huge = Move::new(1e308, -1e308, 0.67, 0.2);
    assert_eq!(
        Generator::new(Profile::TylerA, 0.1)
            .axis(huge)
            .with_duration(10.)
            .unwrap_err()
            .field(),
        Some("p0")
    );
    let tiny = Move::new(0., 1e-170, 1e-170, 1e-170);
    assert_eq!(
        Generator::new(Profile::TylerA, 0.1)
            .axis(tiny)
            .fastest()
            .unwrap_err()
            .kind(),
        ErrorKind::OutOfDomain
    );
    // At the edge of the domain the same problem is solved, with T = 2
    // (d/v + v/a for TylerA from rest: 1 + 1).
    let edge = Move::new(0., 1e-100, 1e-100, 1e-100);
    let t = Generator::new(Profile::TylerA, 0.1)
        .axis(edge)
        .fastest_time()
        .unwrap();
    let unit = Generator::new(Profile::TylerA, 0.1)
        .axis(Move::new(0., 1., 1., 1.))
        .fastest_time()
        .unwrap();
    assert_eq!(t, unit);
}

/// Through C: the overflowing move and the one below the domain are
/// `jmFailed`, with no table.
#[test]
#[cfg(feature = "capi")]
fn outside_the_domain_is_jm_failed_in_c() {
    for (p0, pf, v, a) in [(1e308, -1e308, 0.67, 0.2), (0., 1e-170, 1e-170, 1e-170)] {
        let (s, ps) = common::c_specify_time_tyler_a(Move::new(p0, pf, v, a), 0.1, 10.0);
        assert_eq!(s, jm::ffi::jmErrorCodes::jmFailed as i32, "{p0:?} {pf:?}");
        assert!(ps.is_null());
    }
}

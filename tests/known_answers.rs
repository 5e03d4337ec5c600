//! Known answers from the memo: the demonstration program's T, table
//! size, slowest axis and accelerations, and the 1-degree step's fastest
//! times for each profile, with and without Posicast.

mod common;
use approx::assert_relative_eq;
use common::{demo, step};
use jm::{Generator, Profile};

/// Distance of (x, y) inside Figure 1's outer boundary.
fn boundary_gap(x: f64, y: f64) -> f64 {
    let lo = (y * y + 2. * y - 1.) / 4.;
    let hi = (1. + 2. * y - y * y) / 4.;
    (x - lo).min(hi - x)
}

#[test]
fn demo_program_facts() {
    let t = demo().fastest().unwrap();
    // "T = 9.9 s", n_T = 9.9/0.02.
    assert_relative_eq!(t.duration(), 9.9, epsilon = 1e-12);
    assert_eq!(t.n_t(), 495);
    assert_eq!(t.dt(), 0.02);
    assert_eq!(t.t_first(), 0.0);
    // "we see that the first axis is slowest in this case"
    assert!(t.axes()[0].header.slowest);
    assert!(!t.axes()[1].header.slowest);
    // "The magnitude of these accelerations is half of the a_max = 0.2 value"
    for a in t.axes() {
        assert_relative_eq!(a.header.a1.abs(), 0.1, epsilon = 1e-15);
        assert_relative_eq!(a.header.a3.abs(), 0.1, epsilon = 1e-15);
    }
    // "the slowest axis will be closest to an outer boundary ... other axes
    // will be closer to the origin"
    let (h0, h1) = (t.axes()[0].header, t.axes()[1].header);
    assert!(boundary_gap(h0.x, h0.y) >= 0.0);
    assert!(boundary_gap(h0.x, h0.y) < 0.001, "{h0:?}");
    assert!(boundary_gap(h0.x, h0.y) < boundary_gap(h1.x, h1.y));
    assert!(h0.x.hypot(h0.y) > h1.x.hypot(h1.y));
    // The header times are the slowest axis's and add up to T.
    let h = t.header();
    assert_relative_eq!(h.t1 + h.t2 + h.t3, 9.9, epsilon = 1e-12);
    // Both axes osculate with the moving targets at T: pf + vf*(T - tf) = pf.
    let end = t.eval(9.9).unwrap();
    assert_relative_eq!(end[0].p, 106.603651, epsilon = 1e-9);
    assert_relative_eq!(end[1].p, 47.693706, epsilon = 1e-9);
    assert_relative_eq!(end[0].v, 0.003625, epsilon = 1e-12);
}

#[test]
fn demo_fastest_minus_one_step_is_infeasible() {
    let g = demo();
    assert_eq!(g.fastest_time().unwrap(), 9.9);
    let e = g.with_duration(9.88).unwrap_err();
    assert!(e.is_infeasible(), "{e}");
    assert_eq!(e.code(g.entry()), jm::Code::Failed);
}

#[test]
fn one_degree_step_times() {
    // T is a whole number of steps of dt = 0.1, n*dt, so it is the
    // memo's value to a few ulps; 1e-12 allows that rounding and nothing
    // near a step.
    let a = Generator::new(Profile::TylerA, 0.1).axis(step());
    assert_relative_eq!(a.fastest_time().unwrap(), 4.5, epsilon = 1e-12);
    // Closed form: 2*sqrt(1/0.2) = 4.472 s, rounded up to dt.
    let b = Generator::new(Profile::TylerB, 0.1)
        .axis(step())
        .fastest_time()
        .unwrap();
    // TylerB's mean acceleration is a_max/2 = 0.1 and its peak speed 0.32
    // stays below v_max: 2*sqrt(1/0.1) = 6.325 s continuous (the memo's
    // Figure 7 shows about 6.3 s), rounded up to dt: 64 steps, 6.4 s.
    assert_relative_eq!(b, 6.4, epsilon = 1e-12);
    // At dt = 0.02 the TylerA step is 4.472 s rounded up to 4.48 s (224
    // steps).
    let a02 = Generator::new(Profile::TylerA, 0.02)
        .axis(step())
        .fastest_time()
        .unwrap();
    assert_relative_eq!(a02, 4.48, epsilon = 1e-12);
}

#[test]
fn smoother_profiles_take_longer() {
    let t = |p| Generator::new(p, 0.02).axis(step()).fastest_time().unwrap();
    let (a, b, s3, s4) = (
        t(Profile::TylerA),
        t(Profile::TylerB),
        t(Profile::SvH3),
        t(Profile::SvH4),
    );
    assert!(a < b && b < s3 && s3 < s4, "{a} {b} {s3} {s4}");
    // Rest to rest, no velocity limit reached: T = 2*sqrt(d/am), rounded up.
    for (p, got) in [(Profile::SvH3, s3), (Profile::SvH4, s4)] {
        let exact = 2. * (1. / p.mean_accel(0.2, 0.)).sqrt();
        assert!(
            got >= exact && got < exact + 0.02 + 1e-9,
            "{p}: {got} vs {exact}"
        );
    }
}

#[test]
fn posicast_adds_about_half_a_period() {
    for dt in [0.1, 0.02] {
        let plain = Generator::new(Profile::TylerA, dt)
            .axis(step())
            .fastest_time()
            .unwrap();
        let pc = Generator::new(Profile::TylerA, dt)
            .axis(step().posicast(1.0, 0.0))
            .fastest_time()
            .unwrap();
        let extra = pc - plain;
        assert!(
            (0.5 - 1e-9..=0.6 + 1e-9).contains(&extra),
            "dt {dt}: {plain} -> {pc}"
        );
    }
}

#[test]
fn posicast_with_zero_period_is_the_plain_generator() {
    let plain = Generator::new(Profile::SvH3, 0.05)
        .axis(step())
        .fastest()
        .unwrap();
    let p0 = Generator::new(Profile::SvH3, 0.05)
        .axis(step().posicast(0.0, 0.1))
        .fastest()
        .unwrap();
    assert_eq!(plain, p0);
}

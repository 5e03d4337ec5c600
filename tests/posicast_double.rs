//! What the double-cycle Posicast shaper leaves at the second and third
//! harmonics of its mode.
//!
//! Its seven impulses sit a quarter of a damped period apart, so at a mode
//! `k` times as fast with the same damping (period `P/k`) the impulse `i`
//! turns by `k*i` quarter turns and decays by `q^k` per step, where
//! `q = exp(-zeta*w*Td/4)` is the design's own step decay. The residual is
//! then a finite sum in closed form (integer powers of `q` and of the
//! imaginary unit, no trigonometry):
//!
//! `V_k = |sum_i b_i q^i q^(k*(6-i)) j^(k*i)| / sum_i b_i q^i`, `b = 1, 2, 3, 4, 3, 2, 1`.
//!
//! Undamped (`q = 1`) the sum is zero at `k = 2` and `k = 3`; damped it is
//! not, since the design's weights follow the mode's decay, not twice or
//! three times that.

use jm::shaper::{Design, Mode, Shaper};

/// `V_k` of the closed form above, for the design at damping `zeta`.
fn closed_form(zeta: f64, k: usize) -> f64 {
    let root = (1. - zeta * zeta).sqrt();
    let q = (-zeta * std::f64::consts::PI / (2. * root)).exp();
    let b = [1., 2., 3., 4., 3., 2., 1.];
    // j^n as (re, im).
    let j = |n: usize| [(1., 0.), (0., 1.), (-1., 0.), (0., -1.)][n % 4];
    let (mut re, mut im, mut sum) = (0., 0., 0.);
    for (i, bi) in b.iter().enumerate() {
        let w = bi * q.powi(i as i32);
        sum += w;
        let e = w * q.powi((k * (6 - i)) as i32);
        let (c, s) = j(k * i);
        re += e * c;
        im += e * s;
    }
    f64::hypot(re, im) / sum
}

fn residual_at_harmonic(zeta: f64, k: u32) -> f64 {
    let period = 0.8;
    let s = Shaper::design(Design::PosicastDouble, Mode { period, zeta }).unwrap();
    s.residual(Mode {
        period: period / f64::from(k),
        zeta,
    })
}

#[test]
fn undamped_the_second_and_third_harmonics_are_cancelled_exactly() {
    for k in [1, 2, 3] {
        let v = residual_at_harmonic(0., k);
        assert!(v < 1e-12, "harmonic {k}: {v}");
        assert!(closed_form(0., k as usize) < 1e-15);
    }
}

/// At zeta = 0.1 the mode itself is still cancelled, but its harmonics
/// (same damping) are left 0.24% and 1.27%. Both sides are sums of seven
/// terms of size at most 1 in doubles (the library's phases are
/// `sin_cos` of multiples of a quarter turn, good to a few ulps), so they
/// agree to far better than 1e-9 of values near 1e-2.
#[test]
fn damped_the_harmonics_are_left_a_little() {
    let zeta = 0.1;
    assert!(residual_at_harmonic(zeta, 1) < 1e-12);
    let expect = [(2, 0.002_406_402_3), (3, 0.012_669_853_4)];
    for (k, rounded) in expect {
        let exact = closed_form(zeta, k as usize);
        assert!((exact - rounded).abs() < 1e-10, "closed form {k}: {exact}");
        let v = residual_at_harmonic(zeta, k);
        assert!(
            (v - exact).abs() <= 1e-9 * exact,
            "harmonic {k}: {v} against {exact}"
        );
    }
    // More damping, more left at the harmonics.
    for k in [2, 3] {
        assert!(residual_at_harmonic(0.2, k) > residual_at_harmonic(zeta, k));
    }
}

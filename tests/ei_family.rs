//! The damped EI family (Singhose's extra-insensitive shapers) against its
//! definition, checked with a vibration formula written out here rather
//! than the library's: the zeros and humps the literature defines, the
//! same design at any unit of time, the dampings where each design exists,
//! and the published fits Klipper ships (`shaper_defs.py`, Singhose's
//! polynomial fits in the damping, at a 5% tolerance).

use jm::shaper::{Design, Mode, Shaper, ShaperError};
use std::f64::consts::PI;

/// `|V|` at frequency ratio `r` to a mode of period `p` and damping `z`:
/// `|sum A_i exp(-z w (t_n - t_i)) exp(i w sqrt(1 - z²) t_i)|`, `w = 2 PI r/p`.
fn vibration(s: &Shaper, p: f64, z: f64, r: f64) -> f64 {
    let w = 2. * PI * r / p;
    let wd = w * (1. - z * z).sqrt();
    let tn = s.duration();
    let (mut c, mut si) = (0., 0.);
    for (t, a) in s.times().iter().zip(s.amplitudes()) {
        let e = a * (-z * w * (tn - t)).exp();
        c += e * (wd * t).cos();
        si += e * (wd * t).sin();
    }
    c.hypot(si)
}

/// The local extremum of `f` on `[a, b]` (a minimum if `min`), by golden
/// section to 1e-13.
fn extremum(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, min: bool) -> f64 {
    let g = (5f64.sqrt() - 1.) / 2.;
    let sign = if min { 1. } else { -1. };
    while b - a > 1e-13 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if sign * f(c) < sign * f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    0.5 * (a + b)
}

/// The local minima and maxima of `|V|` outward from the mode on one side
/// (`dir` -1 or +1), as (ratio, value, is a minimum), from a scan in steps
/// of 1e-3 refined by golden section, up to `reach` from 1.
fn features(s: &Shaper, z: f64, dir: f64, reach: f64) -> Vec<(f64, f64, bool)> {
    let v = |r: f64| vibration(s, 1., z, r);
    let mut out = Vec::new();
    let h = 1e-3;
    let mut r = 1. + dir * h;
    while (r - 1.).abs() < reach {
        let (a, b, c) = (v(r - h), v(r), v(r + h));
        if (b < a && b < c) || (b > a && b > c) {
            let min = b < a;
            let x = extremum(&v, r - h, r + h, min);
            out.push((x, v(x), min));
        }
        r += dir * h;
    }
    out
}

/// The EI family's vibration curves, at the dampings and tolerances given:
/// at the mode, EI and 3-hump EI leave `vtol` and 2-hump EI nothing; then
/// outward on either side, each design's zeros (`|V| = 0`) and humps
/// (`|V| = vtol`) in the order the literature defines (EI: a zero; 2-hump
/// EI: a hump, then a zero; 3-hump EI: a zero, a hump, a zero), all to
/// 1e-10, and nowhere between the outer zeros above `vtol`. The dampings
/// are those where each design exists at all three tolerances (the test
/// below gives where they end at 5%).
#[test]
fn the_curves_have_the_literatures_zeros_and_humps() {
    let cases = [
        (
            Design::Ei { vtol: 0.05 },
            &[0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5][..],
            1usize,
        ),
        (
            Design::TwoHumpEi { vtol: 0.05 },
            &[0.0, 0.05, 0.1, 0.2, 0.28][..],
            2,
        ),
        (
            Design::ThreeHumpEi { vtol: 0.05 },
            &[0.0, 0.02, 0.1, 0.2][..],
            3,
        ),
    ];
    for (d0, dampings, count) in cases {
        for vtol in [0.03, 0.05, 0.1] {
            let d = d0.with_vtol(vtol);
            for &z in dampings {
                let s = Shaper::design(
                    d,
                    Mode {
                        period: 1.0,
                        zeta: z,
                    },
                )
                .unwrap_or_else(|e| panic!("{d:?} at {z}: {e}"));
                let at_mode = vibration(&s, 1., z, 1.);
                assert!(
                    (at_mode - d.residual_at_mode()).abs() < 1e-10,
                    "{d:?} {z}: {at_mode}"
                );
                for dir in [-1., 1.] {
                    let f = features(&s, z, dir, if dir < 0. { 0.95 } else { 4. });
                    assert!(f.len() >= count, "{d:?} {z} {dir}: {f:?}");
                    let mut outer = 1.;
                    for (i, &(r, v, min)) in f[..count].iter().enumerate() {
                        // Outward: zero, hump alternate, ending on a zero.
                        assert_eq!(min, (count - i) % 2 == 1, "{d:?} {z} {dir}: {f:?}");
                        let want = if min { 0. } else { vtol };
                        assert!((v - want).abs() < 1e-10, "{d:?} {z} {dir} {r}: {v}");
                        outer = r;
                    }
                    // Between the mode and the outer zero, at most vtol.
                    for k in 0..=2000 {
                        let r = 1. + (outer - 1.) * k as f64 / 2000.;
                        let v = vibration(&s, 1., z, r);
                        assert!(v <= vtol + 1e-10, "{d:?} {z} at {r}: {v}");
                    }
                }
                // Amplitudes positive, summing to 1; times from 0, increasing.
                assert!(s.amplitudes().iter().all(|a| *a > 0.));
                assert!((s.amplitudes().iter().sum::<f64>() - 1.).abs() < 1e-12);
                assert_eq!(s.times()[0], 0.);
                assert!(s.times().windows(2).all(|p| p[0] < p[1]));
            }
        }
    }
}

/// The design does not depend on the unit of time: from a 1 µs to a
/// 1e6 s period (12 decades), the amplitudes are the same, and the times
/// divided by the period are the same, to 1e-12.
#[test]
fn the_design_is_the_same_at_every_unit_of_time() {
    for d in [
        Design::Ei { vtol: 0.05 },
        Design::TwoHumpEi { vtol: 0.05 },
        Design::ThreeHumpEi { vtol: 0.05 },
    ] {
        for z in [0.0, 0.02, 0.1, 0.2] {
            let unit = Shaper::design(
                d,
                Mode {
                    period: 1.0,
                    zeta: z,
                },
            )
            .unwrap();
            for e in -6..=6 {
                for m in [1.0, 2.0, 3.7, 2.5] {
                    let p = m * 10f64.powi(e);
                    let s = Shaper::design(d, Mode { period: p, zeta: z })
                        .unwrap_or_else(|e| panic!("{d:?} {z} at {p}: {e}"));
                    for (a, b) in s.amplitudes().iter().zip(unit.amplitudes()) {
                        assert!((a - b).abs() <= 1e-12, "{d:?} {z} {p}");
                    }
                    for (t, u) in s.times().iter().zip(unit.times()) {
                        assert!((t / p - u).abs() <= 1e-12 * u.max(1.), "{d:?} {z} {p}");
                    }
                }
            }
        }
    }
}

/// Where each design exists at a 5% tolerance: from undamped to the
/// damping where its curve stops existing (EI's and 2-hump EI's last two
/// impulses meet; 3-hump EI's outer hump above the mode flattens into its
/// zero), at a 40 Hz mode (25 ms) as at 1 s. Past that, `NoDesign`.
#[test]
fn each_design_exists_up_to_its_limit() {
    for (d, last, gone) in [
        (Design::Ei { vtol: 0.05 }, 0.69, 0.70),
        (Design::TwoHumpEi { vtol: 0.05 }, 0.44, 0.45),
        (Design::ThreeHumpEi { vtol: 0.05 }, 0.27, 0.28),
    ] {
        for p in [1e-6, 1e-3, 0.025, 1.0, 2.0, 3.7, 100.0, 1e6] {
            for k in 0..=(last * 100.0f64).round() as usize {
                let z = k as f64 / 100.;
                assert!(
                    Shaper::design(d, Mode { period: p, zeta: z }).is_ok(),
                    "{d:?} at P {p}, zeta {z}"
                );
            }
            assert_eq!(
                Shaper::design(
                    d,
                    Mode {
                        period: p,
                        zeta: gone
                    }
                ),
                Err(ShaperError::NoDesign),
                "{d:?} at P {p}"
            );
        }
    }
}

/// `c0 + c1 z + c2 z² + c3 z³`.
fn cubic(c: [f64; 4], z: f64) -> f64 {
    ((c[3] * z + c[2]) * z + c[1]) * z + c[0]
}

/// At damping `z` (period 1): jm's `design`, and the shaper of a published
/// fit whose times `t` and amplitudes `a` are cubics in the damping.
fn design_and_fit(design: Design, t: &[[f64; 4]], a: &[[f64; 4]], z: f64) -> (Shaper, Shaper) {
    let s = Shaper::design(
        design,
        Mode {
            period: 1.0,
            zeta: z,
        },
    )
    .unwrap();
    let kt: Vec<f64> = t.iter().map(|c| cubic(*c, z)).collect();
    let ka: Vec<f64> = a.iter().map(|c| cubic(*c, z)).collect();
    (s, Shaper::from_impulses(&kt, &ka).unwrap())
}

/// Klipper's published 2-hump EI (5%), its cubic fits in the damping of
/// each impulse's time in undamped periods and its amplitude (normalised
/// here). Over the fit's range, zeta 0 to 0.3, jm's design is within the
/// fit's own error: at zeta 0, where the exact design is Singhose's closed
/// form, the fit is 1.3e-3 off in amplitude and 2.5e-3 in time; over the
/// range jm is within 1.5e-3 and 4.5e-3. jm's curve meets the constraints
/// (`V(1) = 0`), where the fit's leaves up to 3e-3 at the mode.
#[test]
fn two_hump_ei_is_klippers_published_fit() {
    let t = [
        [0., 0., 0., 0.],
        [0.49890, 0.16270, -0.54262, 6.16180],
        [0.99748, 0.18382, -1.58270, 8.17120],
        [1.49920, -0.09297, -0.28338, 1.85710],
    ];
    let a = [
        [0.16054, 0.76699, 2.26560, -1.22750],
        [0.33911, 0.45081, -2.58080, 1.73650],
        [0.34089, -0.61533, -0.68765, 0.42261],
        [0.15997, -0.60246, 1.00280, -0.93145],
    ];
    let (mut da, mut dt) = (0f64, 0f64);
    for k in 0..=30 {
        let z = k as f64 / 100.;
        let (s, fit) = design_and_fit(Design::TwoHumpEi { vtol: 0.05 }, &t, &a, z);
        for (x, y) in s.amplitudes().iter().zip(fit.amplitudes()) {
            da = da.max((x - y).abs());
        }
        for (x, y) in s.times().iter().zip(fit.times()) {
            dt = dt.max((x - y).abs());
        }
        assert!(vibration(&s, 1., z, 1.) < 1e-12);
        assert!(vibration(&fit, 1., z, 1.) < 3.3e-3, "{z}");
    }
    assert!(da < 1.5e-3 && dt < 4.5e-3, "{da} {dt}");
}

/// Klipper's published 3-hump EI (5%): jm's amplitudes are within 1e-3 of
/// the fit's, and its first four times within 3e-3, from zeta 0 to 0.2.
/// The fit's last time departs (by 0.05 periods at 0.2), and its curve then
/// leaves 0.044 at the mode instead of the 0.05 the definition asks, where
/// jm's leaves 0.05.
#[test]
fn three_hump_ei_is_klippers_published_fit() {
    let t = [
        [0., 0., 0., 0.],
        [0.49974, 0.23834, 0.44559, 12.4720],
        [0.99849, 0.29808, -2.36460, 23.3990],
        [1.49870, 0.10306, -2.01390, 17.0320],
        [1.99960, -0.28231, 0.61536, 5.40450],
    ];
    let a = [
        [0.11275, 0.76632, 3.29160, -1.44380],
        [0.23698, 0.61164, -2.57850, 4.85220],
        [0.30008, -0.19062, -2.14560, 0.13744],
        [0.23775, -0.73297, 0.46885, -2.08650],
        [0.11244, -0.45439, 0.96382, -1.46000],
    ];
    for k in 0..=20 {
        let z = k as f64 / 100.;
        let (s, fit) = design_and_fit(Design::ThreeHumpEi { vtol: 0.05 }, &t, &a, z);
        for (x, y) in s.amplitudes().iter().zip(fit.amplitudes()) {
            assert!((x - y).abs() < 1e-3, "{z}: {x} {y}");
        }
        for (x, y) in s.times()[..4].iter().zip(fit.times()) {
            assert!((x - y).abs() < 3e-3, "{z}: {x} {y}");
        }
        assert!((vibration(&s, 1., z, 1.) - 0.05).abs() < 1e-12);
        if k == 20 {
            let v = vibration(&fit, 1., z, 1.);
            assert!((v - 0.044).abs() < 5e-4, "{v}");
        }
    }
}

/// docs/shapers.md's table of the damped designs (zeta 0.1 at design and
/// actual mode): duration, 5% band and the vibration at periods off the
/// design's 1 s.
#[test]
fn guide_damped_table_is_the_residuals() {
    let guide = std::fs::read_to_string("docs/shapers.md").unwrap();
    let design = Mode {
        period: 1.0,
        zeta: 0.1,
    };
    for d in [
        Design::Zvd,
        Design::Ei { vtol: 0.05 },
        Design::TwoHumpEi { vtol: 0.05 },
        Design::ThreeHumpEi { vtol: 0.05 },
    ] {
        let s = Shaper::design(d, design).unwrap();
        let (lo, hi) = s.band(design, 0.05).unwrap();
        let cells: Vec<String> = [0.8, 0.9, 0.95, 1.05, 1.1, 1.2]
            .iter()
            .map(|&p| {
                format!(
                    "{:.1}%",
                    100. * s.residual(Mode {
                        period: p,
                        zeta: 0.1
                    })
                )
            })
            .collect();
        let row = format!(
            "| {} | {:.3} s | {lo:.3}..{hi:.3} | {} |",
            d.name(),
            s.duration(),
            cells.join(" | ")
        );
        assert!(guide.contains(&row), "docs/shapers.md lacks {row}");
    }
}

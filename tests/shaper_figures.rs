//! The figures a printer's calibration reports for a shaper (smoothing,
//! the largest acceleration for a smoothing, the vibration over a damping
//! range), against numbers from running Klipper's own calibration code
//! (`shaper_calibrate.py`, `_get_shaper_smoothing` and
//! `find_shaper_max_accel`, on its ZV, MZV and ZVD, which are the same
//! closed forms as jm's); and the robust choice, against a brute-force
//! search over design periods.

use jm::shaper::{robust, Design, Mode, Shaper, ShaperError, PRINTER};

/// Klipper's figures: (design, frequency Hz, damping, smoothing at 5000
/// mm/s² and 5 mm/s, smoothing at 3000 mm/s² and 0, max_accel at 5 mm/s
/// for 0.12 mm), printed by its code.
const KLIPPER: [(Design, f64, f64, f64, f64, f64); 6] = [
    (
        Design::Zv,
        50.0,
        0.1,
        0.067695531395811,
        0.03695019299425769,
        9742.844917097831,
    ),
    (
        Design::Zv,
        37.5,
        0.0,
        0.11111111111111113,
        0.06666666666666668,
        5399.999999997629,
    ),
    (
        Design::Mzv,
        50.0,
        0.1,
        0.08146831336402312,
        0.04888098801841386,
        7364.826583786309,
    ),
    (
        Design::Mzv,
        37.5,
        0.0,
        0.14644660940672627,
        0.08786796564403575,
        4097.056274845304,
    ),
    (
        Design::Zvd,
        50.0,
        0.1,
        0.123167309980859,
        0.0739003859885154,
        4871.422458547391,
    ),
    (
        Design::Zvd,
        37.5,
        0.0,
        0.22222222222222227,
        0.13333333333333336,
        2699.999999997968,
    ),
];

/// jm's smoothing equals Klipper's to rounding (1e-14 relative: the same
/// sums in another order), and its largest acceleration, found exactly,
/// lies within Klipper's bisection tolerance (1e-8) above Klipper's.
#[test]
fn figures_equal_klippers() {
    for (d, f, z, s5000, s3000, accel) in KLIPPER {
        let s = Shaper::design(
            d,
            Mode {
                period: 1. / f,
                zeta: z,
            },
        )
        .unwrap();
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        assert!(
            rel(s.smoothing(PRINTER.accel, PRINTER.scv), s5000) < 1e-14,
            "{d:?} {f}"
        );
        assert!(rel(s.smoothing(3000., 0.), s3000) < 1e-14, "{d:?} {f}");
        let a = s.max_accel(PRINTER.smoothing, PRINTER.scv);
        assert!(
            a >= accel - 1e-9 && a - accel <= 1e-8 + 1e-12 * accel,
            "{d:?} {f}: {a} {accel}"
        );
    }
}

/// The largest acceleration: the smoothing there is the target, and the
/// corner speed alone smoothing more than the target leaves none.
#[test]
fn max_accel_meets_the_target() {
    let s = Shaper::design(
        Design::Ei { vtol: 0.05 },
        Mode {
            period: 0.02,
            zeta: 0.1,
        },
    )
    .unwrap();
    for (target, scv) in [(0.12, 5.0), (0.05, 0.0), (0.3, 20.0)] {
        let a = s.max_accel(target, scv);
        assert!(
            (s.smoothing(a, scv) - target).abs() < 1e-14,
            "{target} {scv}"
        );
    }
    assert_eq!(s.max_accel(1e-6, 5.0), 0.0);
    let one = Shaper::from_impulses(&[0.0], &[1.0]).unwrap();
    assert_eq!(one.smoothing(5000., 5.), 0.0);
    assert_eq!(one.max_accel(0.12, 5.0), f64::INFINITY);
}

/// The vibration over a damping range is the largest at its ends and
/// middle: a design at 0.1 leaves nothing at 0.1, and more at both ends.
#[test]
fn vibration_over_a_damping_range() {
    let s = Shaper::design(
        Design::Mzv,
        Mode {
            period: 0.02,
            zeta: 0.1,
        },
    )
    .unwrap();
    let at = |z: f64| {
        s.residual(Mode {
            period: 0.02,
            zeta: z,
        })
    };
    assert!(at(0.1) < 1e-15);
    let v = s.vibration_over(0.02, (0.075, 0.15));
    assert_eq!(v, at(0.075).max(at(0.1125)).max(at(0.15)));
    assert!(v > at(0.075).min(at(0.15)));
}

/// Whether a shaper designed for `mode` stays within `vtol` (+1e-13) at
/// 1001 periods from `lo` to `hi`, at each damping of `zetas`.
fn covers(s: &Shaper, (lo, hi): (f64, f64), zetas: &[f64], vtol: f64) -> bool {
    (0..=1000).all(|i| {
        let q = lo + (hi - lo) * i as f64 / 1000.;
        zetas
            .iter()
            .all(|&zeta| s.residual(Mode { period: q, zeta }) <= vtol + 1e-13)
    })
}

/// The robust choice is the shortest covering design: no design, at any
/// design period on a grid from half the shortest period to 1.5 times the
/// longest (steps of 1e-3 of the range's centre) and at any of the judged
/// dampings, covers the ranges and is shorter by more than the grid's
/// step, among the designs with positive impulses. Its own design covers
/// them.
#[test]
fn robust_is_the_shortest_covering_design() {
    for (periods, zetas) in [
        ((0.9, 1.1), (0.0, 0.0)),
        ((0.97, 1.03), (0.0, 0.0)),
        ((0.8, 1.25), (0.0, 0.0)),
        ((1. / 52., 1. / 48.), (0.075, 0.15)),
        ((4.0, 5.0), (0.01, 0.05)),
    ] {
        let judged = [zetas.0, 0.5 * (zetas.0 + zetas.1), zetas.1];
        let r = robust(periods, zetas, 0.05).unwrap().unwrap();
        assert!(covers(&r.shaper, periods, &judged, 0.05), "{periods:?}");
        assert!(r.worst <= 0.05 + 1e-13);
        let centre = 0.5 * (periods.0 + periods.1);
        let step = 1e-3 * centre;
        for d in Design::ALL {
            for zd in judged {
                // The design at period 1, scaled (the design at any period
                // is this one scaled, as tests/ei_family.rs shows).
                let Ok(unit) = Shaper::design(
                    d,
                    Mode {
                        period: 1.0,
                        zeta: zd,
                    },
                ) else {
                    continue;
                };
                // Negative impulses are not offered (quarter-cycle Posicast).
                if unit.amplitudes().iter().any(|a| *a < 0.) {
                    continue;
                }
                let mut p = 0.5 * periods.0;
                while p < 1.5 * periods.1 {
                    let times: Vec<f64> = unit.times().iter().map(|t| t * p).collect();
                    let s = Shaper::from_impulses(&times, unit.amplitudes()).unwrap();
                    if s.duration() < r.shaper.duration() - step * 2. {
                        assert!(
                            !covers(&s, periods, &judged, 0.05),
                            "{periods:?}: {d:?} at {p}, {zd} covers in {}, robust took {:?} ({})",
                            s.duration(),
                            r.design,
                            r.shaper.duration()
                        );
                    }
                    p += step;
                }
            }
        }
    }
}

/// A range a tenth wide: EI designed outside it, at 0.8803 s, shorter
/// than EI at the range's own 0.9 s.
#[test]
fn robust_designs_outside_the_range() {
    let r = robust((0.9, 1.1), (0.0, 0.0), 0.05).unwrap().unwrap();
    assert_eq!(r.design, Design::Ei { vtol: 0.05 });
    assert!(
        (r.design_mode.period - 0.8803).abs() < 1e-4,
        "{:?}",
        r.design_mode
    );
    assert!(r.shaper.duration() < 0.9);
}

/// Ranges that are not ranges are errors; one no design covers is `None`.
#[test]
fn robust_refuses_bad_ranges() {
    assert_eq!(
        robust((1.1, 0.9), (0., 0.), 0.05),
        Err(ShaperError::BadPeriodRange)
    );
    assert_eq!(
        robust((0., 1.), (0., 0.), 0.05),
        Err(ShaperError::BadPeriodRange)
    );
    assert_eq!(
        robust((1., f64::NAN), (0., 0.), 0.05),
        Err(ShaperError::BadPeriodRange)
    );
    assert_eq!(
        robust((0.9, 1.1), (0.2, 0.1), 0.05),
        Err(ShaperError::BadZetaRange)
    );
    assert_eq!(
        robust((0.9, 1.1), (0., 1.), 0.05),
        Err(ShaperError::BadZetaRange)
    );
    assert_eq!(
        robust((0.9, 1.1), (0., 0.), 0.),
        Err(ShaperError::BadTolerance)
    );
    assert_eq!(robust((0.1, 1.0), (0., 0.), 0.05), Ok(None));
}

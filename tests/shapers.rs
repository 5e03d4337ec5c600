//! The shapers: impulses against their closed forms (1e-12:
//! they are computed from the same formulas in a different order, so they
//! agree to rounding), the residual vibration each leaves at its design
//! mode, and the damped EI family against its constraint equations.

use jm::shaper::{Design, Mode, Shaper, DEFAULT_VTOL};
use std::f64::consts::PI;

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

const DAMPINGS: [f64; 4] = [0.0, 0.05, 0.1, 0.2];

/// ZV, ZVD, ZVDD and MZV equal their closed forms at every damping, with
/// impulses spaced by the damped period.
#[test]
fn zero_vibration_designs_equal_their_closed_forms() {
    for zeta in DAMPINGS {
        let mode = Mode { period: 0.8, zeta };
        let r = (1. - zeta * zeta).sqrt();
        let td = 0.8 / r;
        let k = (-zeta * PI / r).exp();
        let norm = |w: Vec<f64>| {
            let s: f64 = w.iter().sum();
            w.into_iter().map(|x| x / s).collect::<Vec<_>>()
        };
        let cases = [
            (Design::Zv, norm(vec![1., k]), vec![0., td / 2.]),
            (
                Design::Zvd,
                norm(vec![1., 2. * k, k * k]),
                vec![0., td / 2., td],
            ),
            (
                Design::Zvdd,
                norm(vec![1., 3. * k, 3. * k * k, k * k * k]),
                vec![0., td / 2., td, 1.5 * td],
            ),
            (
                Design::Mzv,
                {
                    let k = (-0.75 * zeta * PI / r).exp();
                    let a1 = 1. - 1. / 2f64.sqrt();
                    norm(vec![a1, (2f64.sqrt() - 1.) * k, a1 * k * k])
                },
                vec![0., 0.375 * td, 0.75 * td],
            ),
        ];
        for (d, amps, times) in cases {
            let s = Shaper::design(d, mode).unwrap();
            assert!(close(s.amplitudes(), &amps, 1e-12), "{d:?} {zeta}: {s:?}");
            assert!(close(s.times(), &times, 1e-12), "{d:?} {zeta}: {s:?}");
        }
    }
}

/// Singhose's undamped EI family, from his closed forms.
#[test]
fn undamped_ei_family_equals_singhose() {
    let mode = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    for v in [0.02, 0.05, 0.1] {
        let ei = Shaper::design(Design::Ei { vtol: v }, mode).unwrap();
        assert!(close(
            ei.amplitudes(),
            &[(1. + v) / 4., (1. - v) / 2., (1. + v) / 4.],
            1e-15
        ));
        assert!(close(ei.times(), &[0., 0.5, 1.], 0.));
        let x = (v * v * ((1. - v * v).sqrt() + 1.)).cbrt();
        let a1 = (3. * x * x + 2. * x + 3. * v * v) / (16. * x);
        let two = Shaper::design(Design::TwoHumpEi { vtol: v }, mode).unwrap();
        assert!(close(
            two.amplitudes(),
            &[a1, 0.5 - a1, 0.5 - a1, a1],
            1e-15
        ));
        let b1 = (1. + 3. * v + 2. * (2. * v * (v + 1.)).sqrt()) / 16.;
        let b2 = (1. - v) / 4.;
        let three = Shaper::design(Design::ThreeHumpEi { vtol: v }, mode).unwrap();
        assert!(close(
            three.amplitudes(),
            &[b1, b2, 1. - 2. * (b1 + b2), b2, b1],
            1e-15
        ));
        assert!(close(three.times(), &[0., 0.5, 1., 1.5, 2.], 0.));
    }
}

/// Every zero-vibration design leaves at most 1e-12 at its mode (rounding
/// of a sum of a few unit phasors), damped and undamped; EI and 3-hump EI
/// leave exactly `vtol` (to 1e-12), 2-hump EI none.
#[test]
fn residual_at_the_design_mode() {
    for zeta in DAMPINGS {
        let mode = Mode { period: 1.3, zeta };
        for d in [Design::Zv, Design::Zvd, Design::Zvdd, Design::Mzv] {
            let v = Shaper::design(d, mode).unwrap().residual(mode);
            assert!(v <= 1e-12, "{d:?} zeta {zeta}: {v}");
        }
        for vtol in [0.03, DEFAULT_VTOL, 0.1] {
            for d in [
                Design::Ei { vtol },
                Design::TwoHumpEi { vtol },
                Design::ThreeHumpEi { vtol },
            ] {
                let s = Shaper::design(d, mode).unwrap_or_else(|e| panic!("{d:?} {zeta}: {e}"));
                let v = s.residual(mode);
                assert!(
                    (v - d.residual_at_mode()).abs() <= 1e-12,
                    "{d:?} zeta {zeta}: {v}"
                );
                assert!((s.amplitudes().iter().sum::<f64>() - 1.).abs() <= 1e-12);
            }
        }
    }
}

/// The memo's Posicast as a shaper: its weights, half an undamped period
/// apart; zero vibration undamped, and (its approximate weight) a small
/// residual when damped.
#[test]
fn posicast_is_the_memos() {
    let mode = Mode {
        period: 1.0,
        zeta: 0.1,
    };
    let s = Shaper::design(Design::Posicast, mode).unwrap();
    let (a, b) = jm::Posicast::new(mode).weights();
    assert_eq!(s.amplitudes(), [a, b]);
    assert_eq!(s.times(), [0., 0.5]);
    let undamped = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    assert!(
        Shaper::design(Design::Posicast, undamped)
            .unwrap()
            .residual(undamped)
            < 1e-15
    );
    // exp(-PI zeta) against the exact exp(-PI zeta/sqrt(1 - zeta²)), and the
    // undamped spacing: a residual of about 1.5%, where exact ZV has none.
    let v = s.residual(mode);
    assert!(v > 1e-3 && v < 0.05, "{v}");
}

/// Each EI-family design stays at or below `vtol` over its band, and the
/// band is wider than ZV's and ZVD's.
#[test]
fn insensitive_designs_have_wider_bands() {
    for zeta in [0.0, 0.1] {
        insensitive_designs_have_wider_bands_at(Mode { period: 1.0, zeta });
    }
}

fn insensitive_designs_have_wider_bands_at(mode: Mode) {
    let band = |d| {
        let (lo, hi) = Shaper::design(d, mode)
            .unwrap()
            .band(mode, DEFAULT_VTOL)
            .unwrap();
        hi - lo
    };
    let (zv, zvd, ei) = (
        band(Design::Zv),
        band(Design::Zvd),
        band(Design::Ei { vtol: 0.05 }),
    );
    let (two, three) = (
        band(Design::TwoHumpEi { vtol: 0.05 }),
        band(Design::ThreeHumpEi { vtol: 0.05 }),
    );
    assert!(
        zv < zvd && zvd < ei && ei < two && two < three,
        "{zv} {zvd} {ei} {two} {three}"
    );
    for d in [
        Design::Ei { vtol: 0.05 },
        Design::TwoHumpEi { vtol: 0.05 },
        Design::ThreeHumpEi { vtol: 0.05 },
    ] {
        let s = Shaper::design(d, mode).unwrap();
        let (lo, hi) = s.band(mode, 0.05).unwrap();
        let ratios: Vec<f64> = (0..=1000)
            .map(|i| lo + (hi - lo) * i as f64 / 1000.)
            .collect();
        let worst = s.sensitivity(mode, &ratios).into_iter().fold(0., f64::max);
        assert!(worst <= 0.05 + 1e-12, "{d:?}: {worst}");
    }
}

/// Two modes cancelled together by convolving their shapers.
#[test]
fn convolved_shapers_cancel_both_modes() {
    let (m1, m2) = (
        Mode {
            period: 1.0,
            zeta: 0.02,
        },
        Mode {
            period: 0.37,
            zeta: 0.1,
        },
    );
    for (d1, d2) in [
        (Design::Zv, Design::Zvd),
        (Design::Mzv, Design::Zvdd),
        (Design::Zvd, Design::Mzv),
    ] {
        let s = Shaper::design(d1, m1)
            .unwrap()
            .convolve(&Shaper::design(d2, m2).unwrap());
        assert!(
            s.residual(m1) <= 1e-12 && s.residual(m2) <= 1e-12,
            "{d1:?} {d2:?}"
        );
        assert!((s.amplitudes().iter().sum::<f64>() - 1.).abs() <= 1e-12);
        assert!(s.times().windows(2).all(|p| p[0] < p[1]));
    }
}

#[test]
fn bad_modes_and_tolerances_are_errors() {
    use jm::shaper::ShaperError as E;
    let d = Design::Zv;
    assert_eq!(
        Shaper::design(
            d,
            Mode {
                period: f64::NAN,
                zeta: 0.
            }
        ),
        Err(E::BadPeriod)
    );
    assert_eq!(
        Shaper::design(
            d,
            Mode {
                period: -1.,
                zeta: 0.
            }
        ),
        Err(E::BadPeriod)
    );
    assert_eq!(
        Shaper::design(
            d,
            Mode {
                period: 1.,
                zeta: 1.
            }
        ),
        Err(E::BadZeta)
    );
    assert_eq!(
        Shaper::design(
            d,
            Mode {
                period: 1.,
                zeta: -0.1
            }
        ),
        Err(E::BadZeta)
    );
    let m = Mode {
        period: 1.,
        zeta: 0.,
    };
    assert_eq!(
        Shaper::design(Design::Ei { vtol: 0. }, m),
        Err(E::BadTolerance)
    );
    assert_eq!(
        Shaper::design(Design::Ei { vtol: 1. }, m),
        Err(E::BadTolerance)
    );
    assert_eq!(
        "zz".parse::<Design>().unwrap_err().to_string(),
        "unknown shaper `zz` (one of zv, zvd, zvdd, mzv, ei, 2hump_ei, 3hump_ei, posicast, posicast_quarter, posicast_double)"
    );
}

/// A vibration written out as a function of the frequency ratio.
type Vibration = Box<dyn Fn(f64) -> f64>;

/// The bands where the undamped designs stay within 5%, against the
/// vibration written out by hand for each (an independent formula, its
/// outer edge found by bisection): ZV `|cos(PI r/2)|`, ZVD its square, EI
/// `|(1+V)/2 cos(PI r) + (1-V)/2|`, 2-hump EI
/// `|2 a1 cos(3 PI r/2) + 2 a2 cos(PI r/2)|`, 3-hump EI
/// `|2 b1 cos(2 PI r) + 2 b2 cos(PI r) + b3|` (each shaper's phasor about
/// its centre).
#[test]
fn bands_equal_the_written_out_vibration() {
    let mode = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    let v: f64 = 0.05;
    let x = (v * v * ((1. - v * v).sqrt() + 1.)).cbrt();
    let a1 = (3. * x * x + 2. * x + 3. * v * v) / (16. * x);
    let b1 = (1. + 3. * v + 2. * (2. * v * (v + 1.)).sqrt()) / 16.;
    let b2 = (1. - v) / 4.;
    let formulas: [(Design, Vibration); 5] = [
        (Design::Zv, Box::new(|r: f64| (PI * r / 2.).cos().abs())),
        (Design::Zvd, Box::new(|r: f64| (PI * r / 2.).cos().powi(2))),
        (
            Design::Ei { vtol: v },
            Box::new(move |r: f64| ((1. + v) / 2. * (PI * r).cos() + (1. - v) / 2.).abs()),
        ),
        (
            Design::TwoHumpEi { vtol: v },
            Box::new(move |r: f64| {
                (2. * a1 * (1.5 * PI * r).cos() + 2. * (0.5 - a1) * (0.5 * PI * r).cos()).abs()
            }),
        ),
        (
            Design::ThreeHumpEi { vtol: v },
            Box::new(move |r: f64| {
                (2. * b1 * (2. * PI * r).cos() + 2. * b2 * (PI * r).cos() + 1. - 2. * (b1 + b2))
                    .abs()
            }),
        ),
    ];
    let mut widths = Vec::new();
    for (d, f) in formulas {
        let s = Shaper::design(d, mode).unwrap();
        // The formula is the shaper's vibration.
        for r in [0.5, 0.8, 0.93, 1.0, 1.07, 1.3, 1.6] {
            assert!(
                (s.sensitivity(mode, &[r])[0] - f(r)).abs() < 1e-14,
                "{d:?} at {r}"
            );
        }
        // Its band: from 1 outward in steps of 1e-3 to the first r above 5%,
        // then bisection.
        let edge = |dir: f64| {
            let mut r = 1.;
            while f(r + dir * 1e-3) <= v {
                r += dir * 1e-3;
            }
            let (mut a, mut b) = (r, r + dir * 1e-3);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if f(m) <= v {
                    a = m;
                } else {
                    b = m;
                }
            }
            a
        };
        let (lo, hi) = s.band(mode, v).unwrap();
        assert!(
            (lo - edge(-1.)).abs() < 1e-9 && (hi - edge(1.)).abs() < 1e-9,
            "{d:?}"
        );
        widths.push(hi - lo);
    }
    // ZV's and ZVD's in closed form: 2*(2/PI)*asin(0.05), and of sqrt(0.05).
    assert!((widths[0] - 4. / PI * 0.05f64.asin()).abs() < 1e-9);
    assert!((widths[1] - 4. / PI * 0.05f64.sqrt().asin()).abs() < 1e-9);
    // EI's: cos(PI r) = (3V - 1)/(1 + V) at the edges.
    let ei_lo = ((3. * v - 1.) / (1. + v)).acos() / PI;
    assert!((widths[2] - 2. * (1. - ei_lo)).abs() < 1e-9);
    assert!(widths.windows(2).all(|w| w[0] < w[1]), "{widths:?}");
}

/// docs/shapers.md's table of the ringing left off the design period: its rows are
/// exactly these shapers' residuals, in this order, and nothing else.
#[test]
fn guide_table_is_the_residuals() {
    let guide = std::fs::read_to_string("docs/shapers.md").unwrap();
    let design = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    let periods = [0.8, 0.9, 0.95, 1.05, 1.1, 1.2];
    let expected: Vec<String> = [
        Design::Posicast,
        Design::Zvd,
        Design::Ei { vtol: 0.05 },
        Design::ThreeHumpEi { vtol: 0.05 },
        Design::PosicastDouble,
    ]
    .into_iter()
    .map(|d| {
        let s = Shaper::design(d, design).unwrap();
        let cells: Vec<String> = periods
            .iter()
            .map(|&p| {
                format!(
                    "{:.1}%",
                    100. * s.residual(Mode {
                        period: p,
                        zeta: 0.
                    })
                )
            })
            .collect();
        format!(
            "| {} | {} s | {} |",
            d.name(),
            s.duration(),
            cells.join(" | ")
        )
    })
    .collect();
    // The table under its header line, less the `|---|` rule.
    let header = "| shaper | duration | P = 0.8 s | 0.9 s | 0.95 s | 1.05 s | 1.1 s | 1.2 s |";
    let table: Vec<&str> = guide
        .lines()
        .skip_while(|l| *l != header)
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .collect();
    assert_eq!(table, expected, "docs/shapers.md's undamped residual table");
}

/// Smith's quarter-cycle Posicast as the memo gives it: impulses at 0, P/8
/// and P/4, the outer ones 1.707, the middle one -2.414 undamped; zero
/// vibration at the mode, damped too.
#[test]
fn quarter_cycle_posicast_is_the_memos() {
    let s = Shaper::design(
        Design::PosicastQuarter,
        Mode {
            period: 1.0,
            zeta: 0.0,
        },
    )
    .unwrap();
    let outer = 1. + 1. / 2f64.sqrt();
    assert!(
        close(s.amplitudes(), &[outer, -(1. + 2f64.sqrt()), outer], 1e-12),
        "{s:?}"
    );
    assert!(close(s.times(), &[0., 0.125, 0.25], 1e-15));
    assert!((s.amplitudes()[0] - 1.707).abs() < 1e-3); // the memo's "1.707"
    for zeta in DAMPINGS {
        let mode = Mode { period: 0.9, zeta };
        let s = Shaper::design(Design::PosicastQuarter, mode).unwrap();
        assert!(
            s.residual(mode) <= 1e-12,
            "zeta {zeta}: {}",
            s.residual(mode)
        );
        assert!((s.amplitudes().iter().sum::<f64>() - 1.).abs() <= 1e-12);
        assert!((s.duration() - mode.damped_period() / 4.).abs() <= 1e-15);
    }
}

/// Double-cycle Posicast, von Hoerner's even-cycle move as a shaper: a step
/// shaped by its continuous limit is his two-cycle move (accelerate for one
/// cycle, decelerate for the next), and jm's set samples each one-cycle box
/// at quarters: undamped, impulses `k/4` of a period apart with weights
/// `1, 2, 3, 4, 3, 2, 1` (/16); vibration `(sin(PI r) / (4 sin(PI r / 4)))²`
/// at a frequency ratio `r`, so a double zero at the mode and zeros at its
/// second and third harmonics (undamped only: `tests/posicast_double.rs`);
/// exact at the mode damped, all weights positive, and more robust than ZVD
/// off the mode.
#[test]
fn double_cycle_posicast_is_von_hoerners_even_cycle_move() {
    let undamped = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    let s = Shaper::design(Design::PosicastDouble, undamped).unwrap();
    let w = [1., 2., 3., 4., 3., 2., 1.].map(|x| x / 16.);
    assert!(close(s.amplitudes(), &w, 1e-15), "{s:?}");
    let t: Vec<f64> = (0..7).map(|k| f64::from(k) * 0.25).collect();
    assert!(close(s.times(), &t, 1e-15));
    assert_eq!(s.gain(), 1.0);
    for r in [0.5, 0.8, 0.9, 1.1, 1.3, 1.7, 2.5] {
        let v = s.residual(Mode {
            period: 1. / r,
            zeta: 0.,
        });
        let box_v = (PI * r).sin() / (4. * (PI * r / 4.).sin());
        assert!((v - box_v * box_v).abs() <= 1e-12, "r {r}: {v}");
    }
    for r in [2., 3.] {
        let v = s.residual(Mode {
            period: 1. / r,
            zeta: 0.,
        });
        assert!(v <= 1e-12, "harmonic {r}: {v}");
    }
    // More robust than ZVD, a half cycle longer.
    let zvd = Shaper::design(Design::Zvd, undamped).unwrap();
    for p in [0.8, 0.9, 1.1, 1.2] {
        let m = Mode {
            period: p,
            zeta: 0.,
        };
        assert!(s.residual(m) < zvd.residual(m), "P {p}");
    }
    assert_eq!(s.duration() - zvd.duration(), 0.5);
    // docs/shapers.md: ZVDD, as long, has the wider 5% band (ZVD the narrower).
    let width = |x: &Shaper| {
        let (lo, hi) = x.band(undamped, DEFAULT_VTOL).unwrap();
        hi - lo
    };
    let zvdd = Shaper::design(Design::Zvdd, undamped).unwrap();
    assert_eq!(zvdd.duration(), s.duration());
    assert!(width(&zvd) < width(&s) && width(&s) < width(&zvdd));
    for zeta in DAMPINGS {
        let mode = Mode { period: 0.9, zeta };
        let s = Shaper::design(Design::PosicastDouble, mode).unwrap();
        assert!(s.residual(mode) <= 1e-12, "zeta {zeta}");
        assert!((s.amplitudes().iter().sum::<f64>() - 1.).abs() <= 1e-12);
        assert!((s.duration() - 1.5 * mode.damped_period()).abs() <= 1e-15);
        // A double zero: flat at the mode, as ZVD's.
        let near = |f: f64| {
            s.residual(Mode {
                period: 0.9 / f,
                zeta,
            })
        };
        assert!(near(1.001) <= 1e-5 && near(0.999) <= 1e-5, "zeta {zeta}");
    }
}

/// Periods, damping ratios and tolerances outside jm's numeric domain
/// (subnormal, below 1e-100, above 1e100) are refused by every design, as
/// the C entry point, the CLI and Python all design through it; at its
/// ends every design is one whose every number is finite.
#[test]
fn modes_outside_the_numeric_domain_are_refused() {
    use jm::shaper::ShaperError as E;
    use jm::trajectory::{DOMAIN_MAX, DOMAIN_MIN};
    for d in Design::ALL {
        for period in [
            1e-310,
            f64::MIN_POSITIVE,
            DOMAIN_MIN / 2.,
            DOMAIN_MAX * 2.,
            1e300,
        ] {
            assert_eq!(
                Shaper::design(d, Mode { period, zeta: 0. }),
                Err(E::BadPeriod),
                "{period:e}"
            );
        }
        for zeta in [1e-310, DOMAIN_MIN / 2.] {
            assert_eq!(
                Shaper::design(d, Mode { period: 1., zeta }),
                Err(E::BadZeta),
                "{zeta:e}"
            );
        }
        for period in [DOMAIN_MIN, DOMAIN_MAX] {
            let mode = Mode { period, zeta: 0. };
            let s = Shaper::design(d, mode).unwrap_or_else(|e| panic!("{d:?} {period:e}: {e}"));
            let numbers = s.times().iter().chain(s.amplitudes()).copied();
            let curve = s.sensitivity(mode, &[0.5, 1.0, 1.5]);
            assert!(
                numbers
                    .chain(curve)
                    .chain([s.residual(mode)])
                    .all(f64::is_finite),
                "{d:?} {period:e}"
            );
        }
    }
    assert_eq!(
        Shaper::design(
            Design::Ei { vtol: 1e-310 },
            Mode {
                period: 1.,
                zeta: 0.
            }
        ),
        Err(E::BadTolerance)
    );
}

/// One shaper cancels at most MAX_MODES modes, the C cap per axis; the
/// cap is checked before any design (a bad fifth mode is still "too
/// many"), and at the cap the impulses are the product of the modes'.
#[test]
fn at_most_max_modes_are_shaped_at_once() {
    use jm::shaper::{ShaperError as E, MAX_MODES};
    #[cfg(feature = "capi")]
    assert_eq!(MAX_MODES, jm::ffi::shaper::JM_MAX_MODES);
    let m = |period| Mode { period, zeta: 0. };
    // Periods whose half-period sums all differ: no impulses merge.
    let four: Vec<(Design, Mode)> = [1., 1.3, 1.7, 2.9].map(|p| (Design::Zv, m(p))).to_vec();
    assert_eq!(four.len(), MAX_MODES);
    let s = Shaper::for_designs(&four).unwrap();
    assert_eq!(s.times().len(), 1 << MAX_MODES);
    for &(_, mode) in &four {
        assert!(s.residual(mode) < 1e-12);
    }
    let mut more = four.clone();
    more.push((Design::Zv, m(-1.)));
    assert_eq!(Shaper::for_designs(&more), Err(E::TooManyModes));
    assert_eq!(
        E::TooManyModes.to_string(),
        format!("at most {MAX_MODES} modes may be shaped at once (their impulses multiply)")
    );
    assert_eq!(
        Shaper::for_designs(&[(Design::Zv, m(0.))]),
        Err(E::BadPeriod)
    );
}

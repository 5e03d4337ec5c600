//! `jm::identify`: two simulated modes found from a free decay and from a
//! chirp, at a telescope's scale and a machine's, and the recommended
//! shaper; and the refusals of bad records.

mod common;

use common::synth::{chirp, free_decay, Record, TrueMode};
use jm::identify::{identify, recommend, IdentifyError, Method, Options, RECOMMEND_VTOL};
use jm::shaper::{Design, Shaper};

const TELESCOPE: [TrueMode; 2] = [
    TrueMode {
        period: 1.3,
        zeta: 0.02,
    },
    TrueMode {
        period: 4.7,
        zeta: 0.05,
    },
];
const MACHINE: [TrueMode; 2] = [
    TrueMode {
        period: 1. / 110.,
        zeta: 0.05,
    },
    TrueMode {
        period: 1. / 45.,
        zeta: 0.1,
    },
];

/// The modes are found to 1% in frequency and 30% in damping, and the
/// recommendation leaves less vibration at the true modes than a ZV for
/// either mode alone. Returns the methods of the two modes.
fn check(rec: &Record, truth: [TrueMode; 2], options: &Options) -> [Method; 2] {
    let cols: Vec<&[f64]> = match options.input {
        Some(_) => vec![&rec.signal, &rec.command],
        None => vec![&rec.signal],
    };
    let found = identify(&rec.t, &cols, options).unwrap();
    assert_eq!(found.modes.len(), 2, "{:?}", found.modes);
    // Lowest frequency first.
    let mut truth = truth;
    truth.sort_by(|a, b| a.frequency().total_cmp(&b.frequency()));
    for (m, t) in found.modes.iter().zip(truth) {
        let df = (m.frequency - t.frequency()).abs() / t.frequency();
        let dz = (m.zeta - t.zeta).abs() / t.zeta;
        assert!(
            df < 0.01,
            "frequency {} against {}",
            m.frequency,
            t.frequency()
        );
        assert!(dz < 0.3, "zeta {} against {}", m.zeta, t.zeta);
        assert!((m.period * m.frequency - 1.).abs() < 1e-12);
        assert!(m.frequency_sigma >= 0. && m.zeta_sigma >= 0.);
    }
    let r = recommend(&found.modes, RECOMMEND_VTOL).unwrap();
    let s = Shaper::for_designs(
        &r.recommended
            .design_period
            .iter()
            .zip(&r.recommended.zeta)
            .zip(r.recommended.name.split('+'))
            .map(|((&period, &zeta), name)| {
                (
                    name.parse::<Design>().unwrap(),
                    jm::shaper::Mode { period, zeta },
                )
            })
            .collect::<Vec<_>>(),
    )
    .unwrap();
    assert_eq!(s.times(), r.recommended.times);
    let left = |s: &Shaper| {
        truth
            .iter()
            .map(|t| s.residual(t.mode()))
            .fold(0., f64::max)
    };
    for t in truth {
        let zv = Shaper::design(Design::Zv, t.mode()).unwrap();
        assert!(
            left(&s) < left(&zv),
            "{} leaves {} against ZV's {}",
            r.recommended.name,
            left(&s),
            left(&zv)
        );
    }
    [found.modes[0].method, found.modes[1].method]
}

#[test]
fn telescope_free_decay() {
    let rec = free_decay(TELESCOPE, 20., 120., 0.02, 1);
    let m = check(&rec, TELESCOPE, &Options::default());
    assert_eq!(m, [Method::TimeDomain; 2]);
}

#[test]
fn machine_free_decay() {
    let rec = free_decay(MACHINE, 2000., 0.5, 0.02, 2);
    let m = check(&rec, MACHINE, &Options::default());
    assert_eq!(m, [Method::TimeDomain; 2]);
}

/// A record that is mostly noise after the modes have decayed (2 s of a
/// machine's 45 Hz and 110 Hz, noise 20% of the record's rms): the
/// spectrum's noise bumps on the modes' tails are not reported as modes,
/// the two modes are, from the time-domain fit.
#[test]
fn a_long_noisy_tail_adds_no_modes() {
    for seed in 4..8 {
        let rec = free_decay(MACHINE, 2000., 2.0, 0.2, seed);
        let m = check(&rec, MACHINE, &Options::default());
        assert_eq!(m, [Method::TimeDomain; 2], "seed {seed}");
    }
}

/// Long telescope records, where a fast-decaying mode rings for a few
/// seconds of minutes: 5 s (zeta 0.01) and 1 s (zeta 0.05) at 10 Hz over
/// 100 s and 300 s, noise-free and with noise; and 10 s with 0.5 s at
/// 100 Hz over 300 s. Both modes are found.
#[test]
fn long_records_keep_the_fast_decaying_mode() {
    let slow = [
        TrueMode {
            period: 5.0,
            zeta: 0.01,
        },
        TrueMode {
            period: 1.0,
            zeta: 0.05,
        },
    ];
    for (span, noise) in [(100., 0.), (300., 0.), (100., 0.05), (300., 0.05)] {
        let rec = free_decay(slow, 10., span, noise, 9);
        check(&rec, slow, &Options::default());
    }
    let wide = [
        TrueMode {
            period: 10.0,
            zeta: 0.01,
        },
        TrueMode {
            period: 0.5,
            zeta: 0.05,
        },
    ];
    let rec = free_decay(wide, 100., 300., 0.02, 10);
    check(&rec, wide, &Options::default());
}

#[test]
fn telescope_chirp() {
    let rec = chirp(TELESCOPE, 20., (0.05, 2.0), 300., 60., 0.02, 3);
    let o = Options::default().with_input(Some(1));
    let m = check(&rec, TELESCOPE, &o);
    assert_eq!(m, [Method::FrequencyResponse; 2]);
}

#[test]
fn machine_chirp() {
    let rec = chirp(MACHINE, 2000., (10., 300.), 3., 0.5, 0.02, 4);
    let o = Options::default().with_input(Some(1));
    let m = check(&rec, MACHINE, &o);
    assert_eq!(m, [Method::FrequencyResponse; 2]);
}

/// Without its input column, a chirp's response is not a free decay (the
/// time-domain fit is refused) and the modes come from the spectral peaks,
/// which the chirp's own spectrum shifts: 1.5% here.
#[test]
fn chirp_without_input_is_spectral() {
    for (truth, rec) in [
        (
            TELESCOPE,
            chirp(TELESCOPE, 20., (0.05, 2.0), 300., 60., 0.02, 3),
        ),
        (
            MACHINE,
            chirp(MACHINE, 2000., (10., 300.), 3., 0.5, 0.02, 4),
        ),
    ] {
        let found = identify(&rec.t, &[&rec.signal], &Options::default()).unwrap();
        assert_eq!(found.modes.len(), 2);
        let mut truth = truth;
        truth.sort_by(|a, b| a.frequency().total_cmp(&b.frequency()));
        for (m, t) in found.modes.iter().zip(truth) {
            assert_eq!(m.method, Method::Spectral);
            assert!(m.time_domain.is_none() && m.frequency_response.is_none());
            assert!((m.frequency / t.frequency() - 1.).abs() < 0.025, "{m:?}");
        }
    }
}

/// One mode asked for: the highest peak only.
#[test]
fn max_modes_takes_the_highest_peaks() {
    let rec = free_decay(TELESCOPE, 20., 120., 0.02, 1);
    let o = Options::default().with_max_modes(1);
    let found = identify(&rec.t, &[&rec.signal], &o).unwrap();
    assert_eq!(found.modes.len(), 1);
    let all = identify(&rec.t, &[&rec.signal], &Options::default()).unwrap();
    let highest = all
        .modes
        .iter()
        .max_by(|a, b| {
            let p = |m: &jm::identify::IdentifiedMode| {
                let i = all
                    .spectrum
                    .frequency
                    .partition_point(|f| *f < m.spectral.frequency);
                all.spectrum.power[i.saturating_sub(2)..(i + 2).min(all.spectrum.power.len())]
                    .iter()
                    .fold(0., |a: f64, v| a.max(*v))
            };
            p(a).total_cmp(&p(b))
        })
        .unwrap();
    assert!((found.modes[0].frequency / highest.frequency - 1.).abs() < 0.01);
}

#[test]
fn bad_records_are_refused() {
    let t: Vec<f64> = (0..64).map(|i| i as f64 * 0.01).collect();
    let y: Vec<f64> = t.iter().map(|t| (40. * t).sin()).collect();
    let o = Options::default();
    let e = |t: &[f64], cols: &[&[f64]], o: &Options| identify(t, cols, o).unwrap_err();
    assert_eq!(e(&t, &[], &o), IdentifyError::NoSignal);
    assert_eq!(
        e(&t[..15], &[&y[..15]], &o),
        IdentifyError::TooFewSamples { n: 15 }
    );
    assert_eq!(
        e(&t, &[&y, &y[..63]], &o),
        IdentifyError::LengthMismatch {
            column: 1,
            len: 63,
            expected: 64
        }
    );
    let mut bad = t.clone();
    bad[7] = f64::NAN;
    assert_eq!(
        e(&bad, &[&y], &o),
        IdentifyError::TimeNotFinite { index: 7 }
    );
    let mut bad = y.clone();
    bad[9] = f64::INFINITY;
    assert_eq!(
        e(&t, &[&y, &bad], &o),
        IdentifyError::SignalNotFinite {
            column: 1,
            index: 9
        }
    );
    let mut bad = t.clone();
    bad.swap(30, 31);
    assert_eq!(
        e(&bad, &[&y], &o),
        IdentifyError::NotIncreasing { index: 31 }
    );
    let mut bad = t.clone();
    bad[40] += 0.002;
    assert_eq!(e(&bad, &[&y], &o), IdentifyError::NotUniform { index: 40 });
    // From -1e308 to 1e308: each time finite, the span not.
    let wide: Vec<f64> = (0..64).map(|i| 1e308 * (i as f64 / 31.5 - 1.)).collect();
    assert_eq!(e(&wide, &[&y], &o), IdentifyError::SpanNotFinite);
    let flat = vec![3.0; 64];
    assert_eq!(e(&t, &[&flat], &o), IdentifyError::NoSignalVariation);
    let line: Vec<f64> = t.iter().map(|t| 2. * t - 1.).collect();
    assert_eq!(e(&t, &[&line], &o), IdentifyError::NoSignalVariation);
    let o1 = o.with_input(Some(1));
    assert_eq!(
        e(&t, &[&y], &o1),
        IdentifyError::BadInputColumn { column: 1, n: 1 }
    );
    assert_eq!(
        e(&t, &[&y], &o.with_max_modes(5)),
        IdentifyError::BadMaxModes(5)
    );
    assert_eq!(
        e(&t, &[&y], &o.with_max_modes(0)),
        IdentifyError::BadMaxModes(0)
    );
    let cols = vec![&y[..]; 17];
    assert_eq!(e(&t, &cols, &o), IdentifyError::TooManyColumns { n: 17 });
    // White noise has no peak that stands out by 3 dB over the noise floor.
    let mut rng = common::Rng::new(9);
    let t: Vec<f64> = (0..4096).map(|i| i as f64).collect();
    let noise: Vec<f64> = t.iter().map(|_| rng.range(-1., 1.)).collect();
    assert_eq!(e(&t, &[&noise], &o), IdentifyError::NoModes);
}

#[test]
fn too_many_samples_is_refused_before_any_work() {
    let n = jm::identify::MAX_SAMPLES + 1;
    let t: Vec<f64> = (0..n).map(|i| i as f64).collect();
    let e = identify(&t, &[&t], &Options::default()).unwrap_err();
    assert_eq!(e, IdentifyError::TooManySamples { n });
}

#[test]
fn recommend_refuses_bad_input() {
    use jm::identify::{Estimate, IdentifiedMode};
    use jm::shaper::ShaperError;
    let m = |f: f64, zeta: f64| {
        IdentifiedMode::from_estimates(
            Estimate {
                frequency: f,
                zeta,
                frequency_sigma: 0.,
                zeta_sigma: 0.,
            },
            None,
            None,
        )
    };
    assert_eq!(
        recommend(&[], 0.05).unwrap_err(),
        IdentifyError::NoModesToShape
    );
    assert_eq!(
        recommend(&[m(1., 0.)], 1.5).unwrap_err(),
        IdentifyError::Shaper(ShaperError::BadTolerance)
    );
    assert_eq!(
        recommend(&[m(1., 1.2)], 0.05).unwrap_err(),
        IdentifyError::Shaper(ShaperError::BadZeta)
    );
    assert_eq!(
        recommend(&[m(1., 0.); 5], 0.05).unwrap_err(),
        IdentifyError::Shaper(ShaperError::TooManyModes)
    );
    // Exact modes: a zero-vibration design is recommended, and every
    // candidate with negative impulses (quarter-cycle Posicast) is listed
    // but not chosen.
    let r = recommend(&[m(2., 0.05), m(7., 0.02)], 0.05).unwrap();
    assert_eq!(r.recommended.name, "zv+zv");
    assert!(r.recommended.vibration < 1e-12);
    assert!(r.shapers.iter().any(|c| c.gain > 1.));
    assert_eq!(r.shapers.len(), 10 * 3);
}

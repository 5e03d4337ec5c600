//! Records of two modes for the identification tests, simulated exactly by
//! `jm::sim`: a free decay after a move, and the response to a chirp; each
//! with deterministic noise.

use super::Rng;
use jm::sim::{Piece, Plant, Response};
use jm::{Generator, Move, Profile};
use std::f64::consts::PI;

/// A mode: undamped period and damping ratio.
#[derive(Clone, Copy, Debug)]
pub struct TrueMode {
    pub period: f64,
    pub zeta: f64,
}

impl TrueMode {
    pub fn frequency(&self) -> f64 {
        1. / self.period
    }
    pub fn mode(&self) -> jm::shaper::Mode {
        jm::shaper::Mode {
            period: self.period,
            zeta: self.zeta,
        }
    }
}

/// A record: the times, the signal (the sum of the two modes' lags `x - y`,
/// plus noise) and the command `y` itself.
pub struct Record {
    pub t: Vec<f64>,
    pub signal: Vec<f64>,
    pub command: Vec<f64>,
}

/// Uniform noise of rms `rms` (uniform in `-+sqrt(3) rms`).
fn add_noise(x: &mut [f64], fraction: f64, seed: u64) {
    let rms = (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    let mut rng = Rng::new(seed);
    let a = 3f64.sqrt() * fraction * rms;
    for v in x {
        *v += rng.range(-a, a);
    }
}

/// The free decay of two modes after a TylerA move (from its end, at
/// `rate` samples per unit time, for `span`), with noise of `noise` of the
/// signal's rms. The move's limits are scaled to the faster mode, so both
/// ring.
pub fn free_decay(modes: [TrueMode; 2], rate: f64, span: f64, noise: f64, seed: u64) -> Record {
    let fast = modes[0].period.min(modes[1].period);
    // A unit move that accelerates and decelerates within 1/40 of a fast
    // period, cruising for 0.37 of one (0.5 or 1 would cancel that mode).
    let v_max = 2.7 / fast;
    let a_max = 40.0 * v_max / fast;
    let traj = Generator::new(Profile::TylerA, fast / 40.)
        .axis(Move::new(0.0, 1.0, v_max, a_max))
        .fastest()
        .expect("the move");
    let end = traj.duration() + traj.t_first();
    let responses: Vec<Response> = modes
        .iter()
        .map(|m| Response::of(&traj, 0, Plant::from_period(m.period, m.zeta).unwrap()).unwrap())
        .collect();
    let n = (span * rate) as usize;
    let t: Vec<f64> = (0..n).map(|i| end + i as f64 / rate).collect();
    let mut signal: Vec<f64> = t
        .iter()
        .map(|&t| responses.iter().map(|r| r.at(t).x - r.at(t).y).sum())
        .collect();
    let command = t.iter().map(|&t| responses[0].at(t).y).collect();
    add_noise(&mut signal, noise, seed);
    Record { t, signal, command }
}

/// The response of two modes to a linear chirp of the commanded position,
/// amplitude 1, from `f0` to `f1` over `sweep`, then held at 0 for `tail`
/// (the command as quadratic pieces of one sample each).
pub fn chirp(
    modes: [TrueMode; 2],
    rate: f64,
    (f0, f1): (f64, f64),
    sweep: f64,
    tail: f64,
    noise: f64,
    seed: u64,
) -> Record {
    let k = (f1 - f0) / sweep;
    let phase = |t: f64| 2. * PI * (f0 * t + 0.5 * k * t * t);
    let n_sweep = (sweep * rate) as usize;
    let dt = 1. / rate;
    let mut pieces: Vec<Piece> = (0..n_sweep)
        .map(|i| {
            let t = i as f64 * dt;
            let (w, dw) = (2. * PI * (f0 + k * t), 2. * PI * k);
            let (s, c) = phase(t).sin_cos();
            Piece {
                t0: t,
                dt,
                p: s,
                v: w * c,
                a: dw * c - w * w * s,
            }
        })
        .collect();
    pieces.push(Piece {
        t0: n_sweep as f64 * dt,
        dt: f64::INFINITY,
        p: 0.,
        v: 0.,
        a: 0.,
    });
    let responses: Vec<Response> = modes
        .iter()
        .map(|m| {
            let p = Plant::from_period(m.period, m.zeta).unwrap();
            // From rest: the command starts at 0 with velocity 2 PI f0.
            Response::new(p, &pieces, 0., 0.).unwrap()
        })
        .collect();
    let n = ((sweep + tail) * rate) as usize;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let mut signal: Vec<f64> = t
        .iter()
        .map(|&t| responses.iter().map(|r| r.at(t).x - r.at(t).y).sum())
        .collect();
    let command = t.iter().map(|&t| responses[0].at(t).y).collect();
    add_noise(&mut signal, noise, seed);
    Record { t, signal, command }
}

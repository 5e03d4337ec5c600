//! The EI family's designs (Singhose): undamped closed forms, and the
//! damped designs solved from their full constraint equations.
//!
//! Every design is computed for a mode of period 1 and its times are then
//! multiplied by the mode's period, so a design does not depend on the
//! unit of time: amplitudes are the same at any period, and times scale
//! with it.

use super::numeric::gauss_newton;
use super::{phasor, Design, Mode, Shaper, ShaperError};
use std::f64::consts::PI;

/// Singhose's undamped EI family, impulses half a period `td` apart.
pub(super) fn ei_undamped(design: Design, v: f64, td: f64) -> Shaper {
    let amplitudes = match design {
        Design::Ei { .. } => vec![(1. + v) / 4., (1. - v) / 2., (1. + v) / 4.],
        Design::TwoHumpEi { .. } => {
            let x = (v * v * ((1. - v * v).sqrt() + 1.)).cbrt();
            let a1 = (3. * x * x + 2. * x + 3. * v * v) / (16. * x);
            vec![a1, 0.5 - a1, 0.5 - a1, a1]
        }
        _ => {
            let a1 = (1. + 3. * v + 2. * (2. * v * (v + 1.)).sqrt()) / 16.;
            let a2 = (1. - v) / 4.;
            vec![a1, a2, 1. - 2. * (a1 + a2), a2, a1]
        }
    };
    Shaper {
        times: (0..amplitudes.len()).map(|i| i as f64 * 0.5 * td).collect(),
        amplitudes,
    }
}

/// What the vibration curve does at a frequency the design constrains.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Feature {
    /// `V = 0` (its real and imaginary parts).
    Zero,
    /// `|V| = vtol` with zero slope: a hump.
    Hump,
}

/// The features of each design's vibration curve, at the mode and then
/// outward from it on either side (the same on both), as the literature
/// defines the family:
///
/// - EI: a hump at the mode, then a zero either side;
/// - 2-hump EI: a zero at the mode, then a hump and a zero either side;
/// - 3-hump EI: a hump at the mode, then a zero, a hump and a zero either
///   side.
fn features(design: Design) -> (Feature, &'static [Feature]) {
    use Feature::{Hump, Zero};
    match design {
        Design::Ei { .. } => (Hump, &[Zero]),
        Design::TwoHumpEi { .. } => (Zero, &[Hump, Zero]),
        _ => (Hump, &[Zero, Hump, Zero]),
    }
}

/// The frequency ratios of the undamped design's features outward from the
/// mode on the side `sign` (-1 below, +1 above): its local minima (zeros)
/// and maxima (humps) of `|V|`, in order, found on a grid of step 1e-4 and
/// refined by bisection on the slope.
fn undamped_features(s: &Shaper, sign: f64, count: usize) -> Vec<f64> {
    let w0 = 2. * PI;
    let slope = |r: f64| {
        let ((c, s_), (dc, ds)) = phasor(&s.times, &s.amplitudes, r * w0, 0.);
        c * dc + s_ * ds
    };
    let step = sign * 1e-4;
    let mut out = Vec::with_capacity(count);
    let mut r = 1. + step;
    let mut last = slope(r);
    while out.len() < count && (r - 1.).abs() < 0.95 {
        let next = r + step;
        let here = slope(next);
        // d|V|²/dr changes sign at an extremum (exactly 0 at a zero of V
        // is caught as a sign change too, the grid never lands on it).
        if here.signum() != last.signum() {
            let (mut a, mut b) = (r, next);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if slope(m).signum() == last.signum() {
                    a = m;
                } else {
                    b = m;
                }
            }
            out.push(0.5 * (a + b));
        }
        last = here;
        r = next;
    }
    out
}

/// The damped EI family, solved from the undamped design on the full
/// constraint equations of the literature (Singhose's extra-insensitive
/// shapers). Frequencies are ratios `r` to the mode's, and `V(r)` is the
/// complex vibration ([`Shaper::residual`] is its modulus). Besides
/// `sum A = 1`, each feature of the curve ([`features`]) gives equations:
/// a zero, `Re V = Im V = 0`; a hump, `|V|² = vtol²` and `d|V|²/dr = 0`.
/// The unknowns are the amplitudes, every time but the first (0), and the
/// ratio of each feature away from the mode, so the system is square:
///
/// | design | impulses | unknowns = equations |
/// |---|---|---|
/// | EI | 3 | 3 + 2 + 2 = 7 |
/// | 2-hump EI | 4 | 4 + 3 + 4 = 11 |
/// | 3-hump EI | 5 | 5 + 4 + 6 = 15 |
///
/// It is solved by continuation in the damping from the undamped design
/// (steps of at most 0.01, halved down to 1e-5 where a step fails), each
/// step by damped Gauss-Newton from the last. The design is refused
/// ([`ShaperError::NoDesign`]) unless every equation holds to 1e-12, every
/// amplitude is positive, the times increase and the features stay in
/// order either side of the mode: past that damping the family's curve no
/// longer exists.
pub(super) fn ei_damped(design: Design, vtol: f64, mode: Mode) -> Result<Shaper, ShaperError> {
    let unit = solve_unit(design, vtol, mode.zeta)?;
    Ok(Shaper {
        times: unit.times.iter().map(|t| t * mode.period).collect(),
        amplitudes: unit.amplitudes,
    })
}

/// [`ei_damped`] for a mode of period 1.
fn solve_unit(design: Design, vtol: f64, zeta: f64) -> Result<Shaper, ShaperError> {
    let w0 = 2. * PI;
    let start = ei_undamped(design, vtol, 1.);
    let n = start.amplitudes.len();
    let (at_mode, outward) = features(design);
    let k = outward.len();
    // x = [A_1..A_n, t_2..t_n, below_1..below_k, above_1..above_k].
    let mut x: Vec<f64> = start.amplitudes.clone();
    x.extend(&start.times[1..]);
    let below = undamped_features(&start, -1., k);
    let above = undamped_features(&start, 1., k);
    if below.len() < k || above.len() < k {
        return Err(ShaperError::NoDesign);
    }
    x.extend(&below);
    x.extend(&above);
    let times_of = |x: &[f64]| -> Vec<f64> {
        std::iter::once(0.)
            .chain(x[n..2 * n - 1].iter().copied())
            .collect()
    };
    let eqs = |x: &[f64], z: f64| -> Vec<f64> {
        let amps = &x[..n];
        let times = times_of(x);
        let mut f = Vec::with_capacity(x.len());
        f.push(amps.iter().sum::<f64>() - 1.);
        let mut at = |r: f64, feature: Feature| {
            let ((c, s), (dc, ds)) = phasor(&times, amps, r * w0, z);
            match feature {
                Feature::Zero => f.extend([c, s]),
                // d|V|²/dr = 2 w0 (re d re/dw + im d im/dw).
                Feature::Hump => {
                    f.extend([c * c + s * s - vtol * vtol, 2. * w0 * (c * dc + s * ds)])
                }
            }
        };
        at(1., at_mode);
        let r = &x[2 * n - 1..];
        for (i, &feature) in outward.iter().enumerate() {
            at(r[i], feature);
            at(r[k + i], feature);
        }
        f
    };
    let valid = |x: &[f64], z: f64| {
        let times = times_of(x);
        let r = &x[2 * n - 1..];
        // Below: 1 > r_1 > r_2 ... > 0; above: 1 < r_1 < r_2 ...
        let ordered = (0..k).all(|i| {
            let (lo_prev, hi_prev) = if i == 0 {
                (1., 1.)
            } else {
                (r[i - 1], r[k + i - 1])
            };
            r[i] < lo_prev && r[i] > 0. && r[k + i] > hi_prev
        });
        eqs(x, z).iter().all(|v| v.is_finite() && v.abs() < 1e-12)
            && x[..n].iter().all(|a| *a > 0.)
            && times.windows(2).all(|p| p[0] < p[1])
            && ordered
    };
    let (mut z, mut step) = (0., 0.01f64);
    while z < zeta {
        let next = (z + step).min(zeta);
        let trial = gauss_newton(&|x: &[f64]| eqs(x, next), x.clone());
        if valid(&trial, next) {
            x = trial;
            z = next;
            step = (step * 2.).min(0.01);
        } else if step > 1e-5 {
            step *= 0.5;
        } else {
            return Err(ShaperError::NoDesign);
        }
    }
    Ok(Shaper {
        times: times_of(&x),
        amplitudes: x[..n].to_vec(),
    })
}

//! The EI family's designs (Singhose): undamped closed forms and the damped
//! constraint equations.

use super::numeric::{gauss_newton, golden};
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

/// The damped EI family, solved from the undamped design on Singhose's
/// constraint equations. Frequencies are ratios `r` to the mode's; `V(r)`
/// is the complex vibration ([`Shaper::residual`] is its modulus). The
/// equations:
///
/// - EI (3 impulses): `sum A = 1`; `|V(1)|² = vtol²` and `d|V|²/dr = 0`
///   at 1 (the hump is at the mode); `V = 0` at a zero below and one above.
/// - 2-hump EI (4 impulses): `sum A = 1`; `V(1) = 0`; `|V|² = vtol²` with
///   zero slope at a hump below and one above.
/// - 3-hump EI (5 impulses): `sum A = 1`; `|V|² = vtol²` with zero slope at
///   the mode and at a hump below and one above; `V = 0` at the two zeros
///   between them.
///
/// The unknowns are the amplitudes, every time but the first (0), and the
/// frequencies of the zeros and outer humps: EI has as many unknowns as
/// equations, 2-hump and 3-hump EI two more, and the solution taken is the
/// one the damped minimum-norm Gauss-Newton steps (Levenberg–Marquardt)
/// reach from the undamped design, the nearest to it.
///
/// The slopes are `d|V|²/dr`, from the phasor's exact derivative; the design
/// is refused unless every equation holds to 1e-12, every amplitude is
/// positive and the times increase.
pub(super) fn ei_damped(design: Design, vtol: f64, mode: Mode) -> Result<Shaper, ShaperError> {
    let w0 = 2. * PI / mode.period;
    // The undamped design for the mode's own period, its zeros and humps.
    let start = ei_undamped(design, vtol, mode.period);
    let n = start.amplitudes.len();
    let zero = |sign: f64| find_zero(&start, w0, sign);
    let hump = |sign: f64| find_hump(&start, w0, sign);
    // (zero ratios, hump ratios, the mode a zero?, a hump?)
    let (zeros, humps, zero_at_mode, hump_at_mode) = match design {
        Design::Ei { .. } => (vec![zero(-1.), zero(1.)], vec![], false, true),
        Design::TwoHumpEi { .. } => (vec![], vec![hump(-1.), hump(1.)], true, false),
        _ => (
            vec![zero(-1.), zero(1.)],
            vec![hump(-1.), hump(1.)],
            false,
            true,
        ),
    };
    let nz = zeros.len();
    // x = [A_1..A_n, t_2..t_n, zero ratios, hump ratios].
    let mut x: Vec<f64> = start.amplitudes.clone();
    x.extend(&start.times[1..]);
    x.extend(&zeros);
    x.extend(&humps);
    let times_of = |x: &[f64]| -> Vec<f64> {
        std::iter::once(0.)
            .chain(x[n..2 * n - 1].iter().copied())
            .collect()
    };
    let eqs = |x: &[f64], z: f64| -> Vec<f64> {
        let amps = &x[..n];
        let times = times_of(x);
        let zr = &x[2 * n - 1..2 * n - 1 + nz];
        let hr = &x[2 * n - 1 + nz..];
        let v2 = |r: f64| {
            let (c, s) = phasor(&times, amps, r * w0, z).0;
            c * c + s * s
        };
        // d|V|²/dr = 2 w0 (re d re/dw + im d im/dw).
        let slope = |r: f64| {
            let ((c, s), (dc, ds)) = phasor(&times, amps, r * w0, z);
            2. * w0 * (c * dc + s * ds)
        };
        let mut f = vec![amps.iter().sum::<f64>() - 1.];
        let mut zero_at = |r: f64| {
            let (c, s) = phasor(&times, amps, r * w0, z).0;
            f.extend([c, s]);
        };
        if zero_at_mode {
            zero_at(1.);
        }
        zr.iter().for_each(|&r| zero_at(r));
        if hump_at_mode {
            f.extend([v2(1.) - vtol * vtol, slope(1.)]);
        }
        for &r in hr {
            f.extend([v2(r) - vtol * vtol, slope(r)]);
        }
        f
    };
    // Continuation in the damping, in steps of at most 0.01, each solved
    // from the last.
    let steps = (mode.zeta / 0.01).ceil().max(1.) as usize;
    for k in 1..=steps {
        let z = mode.zeta * k as f64 / steps as f64;
        x = gauss_newton(&|x: &[f64]| eqs(x, z), x);
    }
    let times = times_of(&x);
    let ok = eqs(&x, mode.zeta).iter().all(|v| v.abs() < 1e-12)
        && x[..n].iter().all(|a| *a > 0.)
        && times.windows(2).all(|p| p[0] < p[1]);
    if !ok {
        return Err(ShaperError::NoDesign);
    }
    Ok(Shaper {
        times,
        amplitudes: x[..n].to_vec(),
    })
}

/// The frequency ratio of the undamped shaper's first zero of vibration
/// below (`sign < 0`) or above the mode (its own design, undamped).
fn find_zero(s: &Shaper, w0: f64, sign: f64) -> f64 {
    let v = |r: f64| s.vibration(r * w0, 0.);
    // Scan for the minimum nearest 1, then refine by golden section.
    let mut best = (f64::INFINITY, 1.);
    let mut r = 1.;
    for _ in 0..800 {
        r += sign * 1e-3;
        let x = v(r);
        if x < best.0 {
            best = (x, r);
        } else if x > best.0 + 1e-3 && best.0 < 1e-3 {
            break;
        }
    }
    golden(&v, best.1 - 1e-3, best.1 + 1e-3)
}

/// The frequency ratio of the undamped shaper's first hump below or above
/// the mode (a local maximum of the vibration), not counting a hump at the
/// mode itself: walking outward in steps of 0.001, past any descent from
/// the mode, to where the vibration stops rising.
fn find_hump(s: &Shaper, w0: f64, sign: f64) -> f64 {
    let v = |r: f64| s.vibration(r * w0, 0.);
    let step = sign * 1e-3;
    let mut r = 1. + step;
    let mut rising = false;
    while (r - 1.).abs() < 0.9 {
        let up = v(r + step) > v(r);
        if rising && !up {
            return golden(&|x| -v(x), r - 1e-3, r + 1e-3);
        }
        rising |= up;
        r += step;
    }
    r
}

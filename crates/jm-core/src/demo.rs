//! The memo's demonstration program (Figure 3, §2.3).
//!
//! [`write()`] computes the memo's two-axis jmTylerB trajectory in jmFastest
//! mode and writes what `jmDemoProgram` writes to `jmDemoProgramOut.txt`: a
//! status line after each call, the summary line, and the
//! `jmPrintTrajectory` dump with one row a second. `cargo run --example demo`
//! prints it; the C program `c-tests/jmDemoProgram.c` writes the same bytes
//! through the C ABI, and both are checked against
//! `c-tests/expected/jmDemoProgramOut.txt`.
//!
//! Layer 5 (the tools): uses the public API and [`crate::print`].

use crate::error::{Code, Entry, Error};
use crate::print::Rows;
use crate::problem::{Cancel, Move};
use crate::profile::Profile;
use crate::text::fmt_g;
use crate::trajectory::Generator;
use std::io::{self, Write};

/// The step of the demonstration, 20 ms.
///
/// ```
/// assert_eq!(jm_core::demo::DT, 0.02);
/// ```
pub const DT: f64 = 0.020;

/// The time at which the demonstration evaluates the trajectory.
///
/// ```
/// assert_eq!(jm_core::demo::T_E, 9.0137);
/// ```
pub const T_E: f64 = 9.0137;

/// The time at which the demonstration's targets are at `pf` with `vf`.
///
/// ```
/// assert_eq!(jm_core::demo::TF, 9.9);
/// ```
pub const TF: f64 = 9.9;

/// The demonstration's two moves: targets moving at about the sidereal rate.
///
/// ```
/// let [az, el] = jm_core::demo::inputs();
/// assert_eq!((az.v_max, el.v_max), (0.66, 0.33));
/// ```
#[must_use]
pub fn inputs() -> [Move; 2] {
    [
        Move {
            p0: 104.144423,
            v0: -0.000404,
            pf: 106.603651,
            vf: 0.003625,
            af: 0.,
            v_max: 0.66,
            a_max: 0.2,
            cancel: Cancel::None,
            a0: None,
            j_max: None,
            p_limits: None,
        },
        Move {
            p0: 48.766487,
            v0: 0.000000,
            pf: 47.693706,
            vf: 0.003136,
            af: 0.,
            v_max: 0.33,
            a_max: 0.2,
            cancel: Cancel::None,
            a0: None,
            j_max: None,
            p_limits: None,
        },
    ]
}

/// The demonstration's inputs: two axes, jmTylerB, osculating at `tf = 9.9`
/// with targets moving at about the sidereal rate.
///
/// ```
/// let t = jm_core::demo::generator().fastest()?;
/// assert_eq!(t.n_t(), 495);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[must_use]
pub fn generator() -> Generator {
    Generator::new(Profile::TylerB, DT)
        .target_time(TF)
        .axes(inputs())
}

/// The demonstration's status line: the `jmStrError` text of `code`.
fn status<W: Write>(out: &mut W, call: &str, code: Code) -> io::Result<()> {
    writeln!(out, "{call}() status: {code}")
}

/// The status line of a failed call through `entry`.
fn failed<W: Write>(out: &mut W, call: &str, entry: Entry, e: Error) -> io::Result<()> {
    status(out, call, e.code(entry))
}

/// Writes the demonstration's output.
///
/// ```
/// let mut out = Vec::new();
/// jm_core::demo::write(&mut out).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.contains("T=9.9, nAxes=2, n_T=495, dt=0.02, T_e=9.0137"));
/// ```
pub fn write<W: Write>(out: &mut W) -> io::Result<()> {
    let traj = match generator().fastest() {
        Ok(t) => t,
        Err(e) => return failed(out, "jmCalcTrajectory", Entry::Calc, e),
    };
    status(out, "jmCalcTrajectory", Code::NoError)?;
    status(out, "jmHeadTrajectory", Code::NoError)?;
    let pva = match traj.eval(T_E) {
        Ok(p) => p,
        Err(e) => return failed(out, "jmEvalTrajectory", Entry::Eval, e),
    };
    status(out, "jmEvalTrajectory", Code::NoError)?;
    let h = traj.header();
    writeln!(
        out,
        "T={}, nAxes={}, n_T={}, dt={}, T_e={}, pva_e[1]={} {} {}",
        fmt_g(traj.duration(), 6),
        traj.axes().len(),
        h.n_t,
        fmt_g(h.dt, 6),
        fmt_g(T_E, 6),
        fmt_g(pva[1].p, 6),
        fmt_g(pva[1].v, 6),
        fmt_g(pva[1].a, 6)
    )?;
    let n_rows = (1.0 / DT) as usize; // one row a second, as in the memo
    traj.print(out, "jmDemoProgram output", Rows::Every(n_rows))?;
    status(out, "jmPrintTrajectory", Code::NoError)?;
    drop(traj);
    status(out, "jmFreeTrajectory", Code::NoError)
}

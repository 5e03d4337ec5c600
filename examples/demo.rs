//! The memo's demonstration program (Figure 3, §2.3) in Rust.
//!
//! It computes the memo's two-axis jmTylerB trajectory in jmFastest mode and
//! prints what `jmDemoProgram` writes to `jmDemoProgramOut.txt`: a status line
//! after each call, the summary line, and the `jmPrintTrajectory` dump with
//! one row a second. The C version (`c-tests/jmDemoProgram.c`) writes the same
//! bytes; the test suite checks both against one golden file.
//!
//! Run it with `cargo run --release --example demo`.

use jm::print::fmt_g;
use jm::{Error, Generator, Move, Profile};
use std::io::{self, Write};

fn status(out: &mut impl Write, call: &str, r: Result<(), Error>) -> io::Result<bool> {
    let e = r.err().unwrap_or(Error::NoError);
    writeln!(out, "{call}() status: {e}")?;
    Ok(e == Error::NoError)
}

fn main() -> io::Result<()> {
    let stdout = io::stdout();
    let mut out = stdout.lock();
    let dt = 0.020;
    let gen = Generator::new(Profile::TylerB, dt)
        .target_time(9.9)
        .axis(Move {
            p0: 104.144423,
            v0: -0.000404,
            pf: 106.603651,
            vf: 0.003625,
            af: 0.,
            v_max: 0.66,
            a_max: 0.2,
            posicast: None,
        })
        .axis(Move {
            p0: 48.766487,
            v0: 0.000000,
            pf: 47.693706,
            vf: 0.003136,
            af: 0.,
            v_max: 0.33,
            a_max: 0.2,
            posicast: None,
        });
    let traj = gen.fastest();
    if !status(
        &mut out,
        "jmCalcTrajectory",
        traj.as_ref().map(|_| ()).map_err(|e| *e),
    )? {
        std::process::exit(1);
    }
    let traj = traj.expect("checked above");
    status(&mut out, "jmHeadTrajectory", Ok(()))?;
    let t_e = 9.0137;
    let pva = traj.eval(t_e);
    if !status(
        &mut out,
        "jmEvalTrajectory",
        pva.as_ref().map(|_| ()).map_err(|e| *e),
    )? {
        std::process::exit(1);
    }
    let pva = pva.expect("checked above");
    let h = traj.header();
    writeln!(
        out,
        "T={}, nAxes={}, n_T={}, dt={}, T_e={}, pva_e[1]={} {} {}",
        fmt_g(traj.duration(), 6),
        traj.axes().len(),
        h.n_t,
        fmt_g(h.dt, 6),
        fmt_g(t_e, 6),
        fmt_g(pva[1].p, 6),
        fmt_g(pva[1].v, 6),
        fmt_g(pva[1].a, 6)
    )?;
    let n_rows = (1.0 / dt) as i32; // one row a second, as in the memo
    traj.print(&mut out, "jmDemoProgram output", -n_rows)?;
    status(&mut out, "jmPrintTrajectory", Ok(()))?;
    drop(traj);
    status(&mut out, "jmFreeTrajectory", Ok(()))?;
    Ok(())
}

//! Residual ringing of the memo's 1-degree step profiles on a 1 s mode
//! (Figure 7's plant: P = 1 s, Q_d = 0.05), simulated exactly:
//! `cargo run --release --example residuals`.

use jm::sim::{Plant, Residuals};
use jm::{Generator, Move, Profile};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let plant = Plant::from_memo(1.0, 0.05)?;
    let step = Move::new(0.0, 1.0, 0.67, 0.2);
    println!(
        "{:<16} {:>6} {:>14} {:>14} {:>14}",
        "profile", "T [s]", "peak during", "peak after", "ringing"
    );
    for (name, p, m) in [
        ("TylerA", Profile::TylerA, step.clone()),
        ("TylerB", Profile::TylerB, step.clone()),
        ("SvH3", Profile::SvH3, step.clone()),
        ("SvH4", Profile::SvH4, step.clone()),
        (
            "TylerA+Posicast",
            Profile::TylerA,
            step.posicast(1.0, plant.zeta()),
        ),
    ] {
        let t = Generator::new(p, 0.02).axis(m).fastest()?;
        let r = Residuals::of(&t, 0, plant, 5.0)?;
        println!(
            "{name:<16} {:>6.2} {:>14.3e} {:>14.3e} {:>14.3e}",
            r.duration, r.peak_during, r.peak_after, r.ringing
        );
    }
    Ok(())
}

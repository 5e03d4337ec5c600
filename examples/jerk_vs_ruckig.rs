//! Jerk-limited jm (TylerB, SvH3, SvH4 with `Move::jerk_limit`) against
//! ruckig's time-optimal jerk-limited trajectory, under the same velocity,
//! acceleration and jerk bounds and the same `dt`: each command's
//! duration, the peak jerk it reaches, and the residual vibration it
//! leaves on two lightly damped modes. Prints the markdown table of
//! docs/limits.md: `cargo run --release --example jerk_vs_ruckig`.

#[path = "jerk_vs_ruckig/compare.rs"]
mod compare;

fn main() {
    print!("{}", compare::table(&compare::rows()));
}

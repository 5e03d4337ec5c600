//! The memo's demonstration program (Figure 3, §2.3): `cargo run --release --example demo`.
//!
//! Prints what the memo's `jmDemoProgram` writes to `jmDemoProgramOut.txt`
//! (see `jm::demo`). The C version is `c-tests/jmDemoProgram.c`.

fn main() -> std::io::Result<()> {
    jm::demo::write(&mut std::io::stdout().lock())
}

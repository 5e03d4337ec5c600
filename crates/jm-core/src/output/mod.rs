//! Layer 3, the output: the PVA table of a solved motion.
//!
//! [`text`] (C's `%g` and the quoting of input in messages), [`table`]
//! (fitting any position sampler, evaluating with extrapolation),
//! `sweep` (a [`Solution`](crate::solve::Solution) sampled fast),
//! `shaped` (the Posicast and shaper convolutions as samplers) and [`print`]
//! (`jmPrintTrajectory`'s layout). Uses the model and the solver.

pub mod print;
pub(crate) mod shaped;
pub(crate) mod sweep;
pub mod table;
pub mod text;

//! Layer 3, the output: the PVA table of a solved motion.
//!
//! [`table`] (fitting any position sampler, evaluating with extrapolation),
//! `sweep` (a [`Solution`](crate::solve::Solution) sampled fast),
//! `shaped` (the Posicast convolution as a sampler) and [`print`]
//! (`jmPrintTrajectory`'s layout). Uses the model and the solver.

pub mod print;
pub(crate) mod shaped;
pub(crate) mod sweep;
pub mod table;

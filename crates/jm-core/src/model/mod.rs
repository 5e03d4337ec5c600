//! Layer 1, the model: what a problem is, before anything is solved.
//!
//! [`error`] (the memo's codes), [`profile`] (the five acceleration shapes),
//! `domain` (the magnitudes every input must have), [`mode`] (a resonant
//! mode, and Posicast for one), [`header`] (what a trajectory reports beside
//! its table), [`shaper`] (input shapers: impulses and their residual
//! vibration) and [`problem`] (an axis's [`Move`](problem::Move), the mode
//! it cancels, and the checks of every input). Nothing here imports another
//! layer.

pub(crate) mod domain;
pub mod error;
pub mod header;
pub mod mode;
pub mod problem;
pub mod profile;
pub mod shaper;

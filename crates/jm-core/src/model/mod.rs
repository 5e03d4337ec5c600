//! Layer 1, the model: what a problem is, before anything is solved.
//!
//! [`error`] (the memo's codes), [`profile`] (the five acceleration shapes),
//! [`problem`] (an axis's [`Move`](problem::Move), the Posicast mode, the
//! numeric domain and the checks of every input) and [`header`] (what a
//! trajectory reports beside its table), and [`shaper`] (input shapers:
//! impulses and their residual vibration). Nothing here imports another layer.

pub mod error;
pub mod header;
pub mod problem;
pub mod profile;
pub mod shaper;

//! Layer 2, the solver: from a checked problem to a total time `T` and the
//! three regions that make the move in it.
//!
//! `jerk` (the three regions' lengths under a jerk limit, crate-private),
//! [`solve`] (Tyler's three-region solve and the memo's trial), [`posicast`]
//! (Posicast's inner move and its trial), `closed` (the closed-form
//! feasible times, crate-private) and [`search`] (the fastest whole multiple of `dt`) [`state`] (the lead-in
//! from a state with an initial acceleration) and `range` (a planned motion's
//! position range, crate-private), in that order: each uses only the model and the modules before it.

pub(crate) mod closed;
pub(crate) mod jerk;
pub mod posicast;
pub(crate) mod range;
pub mod search;
pub mod solve;
pub mod state;

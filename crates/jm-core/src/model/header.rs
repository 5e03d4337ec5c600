//! The header of a trajectory and of each axis (the `jmPS` fields beside
//! the columns): what the solver reports with a table.
//!
//! Layer 1 (the model): plain data, no imports.

/// The header of a trajectory: its timing and Tyler's region times of the
/// axis that set it.
///
/// ```
/// # use jm_core::{Generator, Move, Profile};
/// let h = Generator::new(Profile::TylerB, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2))
///     .with_duration(7.0)?.header();
/// assert_eq!((h.n_t, h.t_first), (70, 0.0));
/// assert!((h.t1 + h.t2 + h.t3 - 7.0).abs() < 1e-12);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct Header {
    /// Number of PVA segments.
    pub n_t: usize,
    /// Time of the first segment (0 for generated trajectories).
    pub t_first: f64,
    /// Segment length.
    pub dt: f64,
    /// Duration of region 1 (of the slowest axis, or axis 0).
    pub t1: f64,
    /// Duration of region 2.
    pub t2: f64,
    /// Duration of region 3.
    pub t3: f64,
}

/// Per-axis values of a trajectory (the `jmPS` per-axis fields).
///
/// ```
/// # use jm_core::{Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerB, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// let a = t.axes()[0].header;
/// assert!(a.slowest && a.a1 == 0.1 && a.a3 == -0.1);
/// // TylerB's sin² regions: the peak jerk is 2π a1 / t1.
/// let t1 = t.header().t1;
/// assert!((a.peak_jerk - 2.0 * std::f64::consts::PI * 0.1 / t1).abs() < 1e-12);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct AxisHeader {
    /// This axis set `T` in a fastest-time trajectory.
    pub slowest: bool,
    /// Initial velocity.
    pub v0: f64,
    /// Final position reached (`pfp`).
    pub pf: f64,
    /// Final velocity (`vfp`).
    pub vf: f64,
    /// Final acceleration (TylerC's `af`, else 0).
    pub af: f64,
    /// Normalised position change.
    pub x: f64,
    /// Normalised velocity change.
    pub y: f64,
    /// Region-1 acceleration.
    pub a1: f64,
    /// Region-2 velocity.
    pub v2: f64,
    /// Region-3 acceleration.
    pub a3: f64,
    /// The motion's peak `|jerk|`, in closed form from its regions
    /// (`|a| J_p / t` for each; a lead-in's blends too): infinite for
    /// TylerA and TylerAC, whose acceleration steps. For a Posicast or
    /// shaped axis it is its inner move's, which bounds the command's
    /// (the command is a weighted mean of the inner move over the
    /// impulses, which sum to 1; with negative impulses the inner move's
    /// limits are divided by their gain).
    pub peak_jerk: f64,
}

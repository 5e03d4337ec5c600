//! The header of a trajectory and of each axis (the `jmPS` fields beside
//! the columns): what the solver reports with a table.
//!
//! Layer 1 (the model): plain data, no imports. How the axes shared
//! their time ([`Sync`]) is defined here, as the header reports it; the
//! request takes it through [`crate::problem`], which re-exports it.

/// How the axes of a request share their time (memo Step 13 runs every
/// axis at the slowest one's `T`), set by the generator's `sync` and
/// reported, as the mode actually used, in [`Header::sync`].
///
/// - [`Sync::Time`], the default: every axis at the slowest axis's `T`,
///   each with its own three-region motion (the memo's Step 13).
/// - [`Sync::Phase`]: every axis on one straight line in joint space,
///   `p_i(t) = p0_i + Δp_i·s(t)`, `Δp_i = pf_i − p0_i`, for one normalised
///   motion `s` from 0 to 1 whose limits are the tightest of the axes'
///   (`v_max_i/|Δp_i|`, `a_max_i/|Δp_i|`, and `j_max_i/|Δp_i|` over the axes
///   with a jerk limit), so every axis keeps its own limits and an axis with
///   `Δp_i = 0` stands still. It applies when `tf == 0`, every `af` is 0, no
///   axis has an initial acceleration other than 0, every axis cancels a
///   mode the same way (none, the same Posicast mode or the same shaper),
///   and the velocities lie along the move: `v0_i = c0·Δp_i` and
///   `vf_i = cf·Δp_i` with the same `c0` and `cf` for every axis (to
///   `1e-12` relative; rest to rest is `c0 = cf = 0`, and an axis with
///   `Δp_i = 0` then has `v0 = vf = 0`), each within its `v_max`, and at
///   least one axis moves. Otherwise the request runs as [`Sync::Time`]
///   (bit for bit) and its header says `Time`.
/// - [`Sync::None`]: each axis at its own fastest `T`; the table has the
///   longest axis's rows, and a shorter axis holds its end state after its
///   own `T` as the table's extrapolation past the end does
///   ([`AxisHeader::duration`] is each axis's own). A given total time is
///   common to every axis, so with one the request runs as [`Sync::Time`]
///   and its header says so.
///
/// ```
/// use jm_core::{Generator, Move, Profile, Sync};
/// assert_eq!(Sync::default(), Sync::Time);
/// // Phase: a tf != 0 request cannot be one line, so it runs as Time.
/// let g = Generator::new(Profile::TylerB, 0.1)
///     .axes([Move::new(0.0, 1.0, 0.67, 0.2), Move::new(0.0, 2.0, 0.67, 0.2)])
///     .sync(Sync::Phase);
/// assert_eq!(g.fastest()?.header().sync, Sync::Phase);
/// assert_eq!(g.clone().target_time(9.0).fastest()?.header().sync, Sync::Time);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
#[non_exhaustive]
pub enum Sync {
    /// Every axis ends at the slowest axis's `T` (memo Step 13): the
    /// default, and what the legacy C entry points do.
    #[default]
    Time,
    /// Every axis on one straight line in joint space: each a scaled copy
    /// of one normalised motion, where the start and end states allow it
    /// (see [`Sync`]); otherwise as [`Sync::Time`], and the header says so.
    Phase,
    /// Each axis at its own fastest `T`; a shorter axis holds its end
    /// state until the longest ends.
    None,
}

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
    /// How the axes shared their time: the mode actually used, which is
    /// [`Sync::Time`] where the request asked for another that does not
    /// apply to it (see [`Sync`]). A trajectory read back from the C
    /// struct says `Time`.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile, Sync};
    /// let g = Generator::new(Profile::TylerA, 0.1)
    ///     .axes([Move::new(0.0, 1.0, 0.67, 0.2), Move::new(0.0, 0.5, 0.67, 0.2)]);
    /// assert_eq!(g.fastest()?.header().sync, Sync::Time);
    /// assert_eq!(g.clone().sync(Sync::None).fastest()?.header().sync, Sync::None);
    /// // A given time is common to every axis: Sync::None runs as Time.
    /// assert_eq!(g.sync(Sync::None).with_duration(6.0)?.header().sync, Sync::Time);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[cfg_attr(feature = "serde", serde(default))]
    pub sync: Sync,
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
    /// Final position reached (`pfp`), at the table's end: for a shorter
    /// axis of [`Sync::None`], its end state held on to the longest axis's
    /// end (`pfp + vfp·τ + af·τ²/2`, `τ` the time between the two ends).
    pub pf: f64,
    /// Final velocity (`vfp`), at the table's end as `pf` is.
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
    ///
    /// With [`Sync::Phase`], `a1`, `v2` and `a3` are the normalised
    /// motion's times `Δp_i`, and `x` and `y` its times the sign of `Δp_i`
    /// (they are ratios to the move's own mean acceleration): the values of
    /// this axis's own three-region solve with the normalised limits scaled
    /// back by `|Δp_i|`. An axis that stands still has them all 0.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile, Sync};
    /// let t = Generator::new(Profile::TylerB, 0.1)
    ///     .axes([Move::new(0.0, 1.0, 1.0, 1.0), Move::new(5.0, 3.0, 1.0, 1.0)])
    ///     .sync(Sync::Phase)
    ///     .fastest()?;
    /// let (a, b) = (t.axes()[0].header, t.axes()[1].header);
    /// assert_eq!(b.a1, -2.0 * a.a1); // Δp = -2 against 1
    /// assert_eq!((b.x, b.y), (-a.x, -a.y));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub a3: f64,
    /// The motion's peak `|jerk|`, in closed form from its regions
    /// (`|a| J_p / t` for each; a lead-in's blends too): infinite for
    /// TylerA and TylerAC, whose acceleration steps. For a Posicast or
    /// shaped axis it is its inner move's, which bounds the command's
    /// (the command is a weighted mean of the inner move over the
    /// impulses, which sum to 1; with negative impulses the inner move's
    /// limits are divided by their gain).
    pub peak_jerk: f64,
    /// This axis's own duration: the trajectory's `T` with [`Sync::Time`]
    /// and [`Sync::Phase`], and the axis's own fastest time with
    /// [`Sync::None`] (after which it holds its end state). Not in the
    /// serde form, which keeps the legacy per-axis fields; a header read
    /// back from the C struct has 0.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile, Sync};
    /// let g = Generator::new(Profile::TylerA, 0.1)
    ///     .axes([Move::new(0.0, 1.0, 0.67, 0.2), Move::new(0.0, 0.25, 0.67, 0.2)]);
    /// let time = g.fastest()?;
    /// assert_eq!(time.axes()[1].header.duration, time.duration());
    /// let own = g.sync(Sync::None).fastest()?;
    /// assert!((own.axes()[1].header.duration - 2.3).abs() < 1e-9); // its own fastest
    /// assert!((own.axes()[0].header.duration - 4.5).abs() < 1e-9);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[cfg_attr(feature = "serde", serde(skip))]
    pub duration: f64,
}

//! The five acceleration profiles (memo Steps 4 and 10).
//!
//! Each profile is a shape for Tyler's regions 1 and 3. In region 1 of length
//! `t1` the position is `p0 + v0*t + a1*F(t, t1)` and in region 3 (mirrored,
//! with `s = T - t`) it is `(p0 + dp) - (v0 + dv)*s + a3*F(s, t3)`; region 2 is
//! constant velocity. `F` has unit mean second derivative, `F(t1) = t1²/2`,
//! `F'(t1) = t1`, so all profiles share the three-region solve; they differ
//! in the mean acceleration [`Profile::mean_accel`] and the shape.
//!
//! Adding a sixth profile means adding a variant and one arm in each of the
//! `match`es below; nothing else in the crate looks inside a profile.
//!
//! Layer 1 (the model): uses only [`crate::error`].

use std::f64::consts::PI;

/// A profile function (`enum jmFunct`).
///
/// ```
/// use jm_core::Profile;
/// assert_eq!(Profile::TylerB as i32, 1);
/// assert_eq!(Profile::try_from(4), Ok(Profile::SvH4));
/// assert!(Profile::try_from(5).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(i32)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum Profile {
    /// Constant maximum acceleration: fastest, and the jerkiest.
    TylerA = 0,
    /// Raised cosine (`sin²`) acceleration, "CPP-B".
    TylerB = 1,
    /// TylerB in a frame accelerating with the target (`af != 0`).
    TylerC = 2,
    /// von Hoerner's `sin³` acceleration.
    SvH3 = 3,
    /// von Hoerner's `sin⁴` acceleration.
    SvH4 = 4,
    /// TylerA in TylerC's frame accelerating with the target (`af != 0`):
    /// the constant profile's counterpart of TylerC, which the memo says
    /// "obviously we need". Rust and the command line only: the
    /// C `enum jmFunct` keeps the memo's five.
    TylerAC = 5,
}

/// A profile as a compile-time constant, for code compiled once per profile
/// (the fastest-time search and the table fill), so that every `match` on
/// the profile in its inner loop is resolved by the compiler. `P` is the
/// profile's discriminant.
pub(crate) struct Const<const P: i32>;

impl<const P: i32> Const<P> {
    /// The profile whose discriminant is `P`.
    pub(crate) const PROFILE: Profile = match P {
        0 => Profile::TylerA,
        1 => Profile::TylerB,
        2 => Profile::TylerC,
        3 => Profile::SvH3,
        4 => Profile::SvH4,
        5 => Profile::TylerAC,
        _ => panic!("not a profile"),
    };
}

/// Calls `$f::<P>($args…)` with `P` the discriminant of the profile `$p`,
/// one call per profile (one copy of `$f` each, with the profile a constant).
macro_rules! per_profile {
    ($p:expr, $f:ident($($arg:expr),* $(,)?)) => {
        match $p {
            $crate::profile::Profile::TylerA => $f::<0>($($arg),*),
            $crate::profile::Profile::TylerB => $f::<1>($($arg),*),
            $crate::profile::Profile::TylerC => $f::<2>($($arg),*),
            $crate::profile::Profile::SvH3 => $f::<3>($($arg),*),
            $crate::profile::Profile::SvH4 => $f::<4>($($arg),*),
            $crate::profile::Profile::TylerAC => $f::<5>($($arg),*),
        }
    };
}
pub(crate) use per_profile;

impl TryFrom<i32> for Profile {
    type Error = crate::error::Error;

    /// Converts a C `enum jmFunct` value; anything else is
    /// [`ErrorKind::BadProfile`](crate::error::ErrorKind::BadProfile)
    /// (C: `jmcFunctEnumError`).
    fn try_from(v: i32) -> Result<Self, Self::Error> {
        usize::try_from(v)
            .ok()
            .and_then(|i| Profile::C_ENUM.get(i).copied())
            .ok_or_else(|| crate::error::Error::bad_profile(v))
    }
}

/// A name that is no profile ([`Profile`]'s `FromStr`): the name as given,
/// and a message listing the profiles.
///
/// ```
/// let e = "TylerD".parse::<jm_core::Profile>().unwrap_err();
/// assert_eq!(e.name(), "TylerD");
/// assert_eq!(e.to_string(), "unknown profile `TylerD` (TylerA, TylerB, TylerC, SvH3, SvH4, TylerAC)");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown profile `{name}` (TylerA, TylerB, TylerC, SvH3, SvH4, TylerAC)")]
pub struct ParseProfileError {
    name: String,
}

impl ParseProfileError {
    /// The name that was given.
    ///
    /// ```
    /// assert_eq!("x".parse::<jm_core::Profile>().unwrap_err().name(), "x");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
}

impl std::str::FromStr for Profile {
    type Err = ParseProfileError;

    /// Parses a profile name, with or without the `jm` prefix, in any case.
    ///
    /// ```
    /// assert_eq!("jmTylerB".parse::<jm_core::Profile>(), Ok(jm_core::Profile::TylerB));
    /// assert_eq!("svh3".parse::<jm_core::Profile>(), Ok(jm_core::Profile::SvH3));
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bare = s.strip_prefix("jm").unwrap_or(s);
        Profile::ALL
            .iter()
            .copied()
            .find(|p| p.name().eq_ignore_ascii_case(bare))
            .ok_or_else(|| ParseProfileError { name: s.into() })
    }
}

impl std::fmt::Display for Profile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Profile {
    /// The C `enum jmFunct`'s profiles, in its order.
    ///
    /// ```
    /// assert_eq!(jm_core::Profile::C_ENUM.len(), 5);
    /// let e = jm_core::Profile::try_from(5).unwrap_err(); // TylerAC is Rust's
    /// assert_eq!((e.kind(), e.value()), (jm_core::ErrorKind::BadProfile, Some(5.0)));
    /// ```
    pub const C_ENUM: [Profile; 5] = [
        Profile::TylerA,
        Profile::TylerB,
        Profile::TylerC,
        Profile::SvH3,
        Profile::SvH4,
    ];

    /// All profiles: the C enum's five, then [`Profile::TylerAC`].
    ///
    /// ```
    /// assert_eq!(jm_core::Profile::ALL.len(), 6);
    /// assert_eq!(jm_core::Profile::ALL[..5], jm_core::Profile::C_ENUM);
    /// ```
    pub const ALL: [Profile; 6] = [
        Profile::TylerA,
        Profile::TylerB,
        Profile::TylerC,
        Profile::SvH3,
        Profile::SvH4,
        Profile::TylerAC,
    ];

    /// The name without the `jm` prefix.
    ///
    /// ```
    /// assert_eq!(jm_core::Profile::SvH4.name(), "SvH4");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Profile::TylerA => "TylerA",
            Profile::TylerB => "TylerB",
            Profile::TylerC => "TylerC",
            Profile::SvH3 => "SvH3",
            Profile::SvH4 => "SvH4",
            Profile::TylerAC => "TylerAC",
        }
    }

    /// Whether this profile matches a final acceleration (TylerC and
    /// TylerAC).
    ///
    /// ```
    /// assert!(jm_core::Profile::TylerC.accelerated_frame());
    /// assert!(jm_core::Profile::TylerAC.accelerated_frame());
    /// assert!(!jm_core::Profile::TylerA.accelerated_frame());
    /// ```
    #[must_use]
    pub const fn accelerated_frame(self) -> bool {
        matches!(self, Profile::TylerC | Profile::TylerAC)
    }

    /// Whether the profile's acceleration is continuous, so that its jerk
    /// is bounded (TylerB, TylerC, SvH3, SvH4), not a step (TylerA,
    /// TylerAC).
    ///
    /// ```
    /// assert!(jm_core::Profile::SvH3.smooth());
    /// assert!(!jm_core::Profile::TylerAC.smooth());
    /// ```
    #[must_use]
    pub const fn smooth(self) -> bool {
        !matches!(self, Profile::TylerA | Profile::TylerAC)
    }

    /// Mean acceleration `am` over regions 1 and 3 (memo Step 4).
    ///
    /// TylerC uses `(a_max - |af|)/2`, not the scanned listing's
    /// `a_max - |af|/2`: its real acceleration `a1*(1 - cos) + af` then
    /// peaks at exactly `a_max`, and at `af = 0` it is TylerB.
    ///
    /// ```
    /// use jm_core::Profile;
    /// assert_eq!(Profile::TylerB.mean_accel(0.2, 0.0), 0.1);
    /// assert_eq!(Profile::TylerC.mean_accel(0.2, 0.0), 0.1);
    /// ```
    #[must_use]
    pub fn mean_accel(self, a_max: f64, af: f64) -> f64 {
        match self {
            Profile::TylerA => a_max,
            Profile::TylerB => a_max * (1. / 2.),
            Profile::TylerC => (a_max - af.abs()) / 2.,
            // Constant: the real acceleration am + af peaks at a_max.
            Profile::TylerAC => a_max - af.abs(),
            Profile::SvH3 => a_max * 4. / (3. * PI),
            Profile::SvH4 => a_max * 3. / 8.,
        }
    }

    /// Peak of the shape's second derivative over its mean (1 for TylerA,
    /// 2 for TylerB/C, `3π/4` for SvH3, `8/3` for SvH4): `am` times this is
    /// the peak acceleration of regions 1 and 3.
    ///
    /// ```
    /// let p = jm_core::Profile::SvH4;
    /// assert!((p.mean_accel(0.3, 0.0) * p.peak_factor() - 0.3).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn peak_factor(self) -> f64 {
        match self {
            Profile::TylerA | Profile::TylerAC => 1.,
            Profile::TylerB | Profile::TylerC => 2.,
            Profile::SvH3 => 3. * PI / 4.,
            Profile::SvH4 => 8. / 3.,
        }
    }

    /// The peak of `|F'''|` over a region of unit length: a region of
    /// length `t` whose mean acceleration is `a` peaks at jerk
    /// `|a| * jerk_factor() / t`. TylerB and TylerC `2π`, SvH3 `√3 π²/2`
    /// (`sin² z cos z` peaks where `cos z = 1/√3`), SvH4 `2√3 π`
    /// (`sin³ z cos z` peaks where `tan² z = 3`); TylerA and TylerAC step
    /// their acceleration, so their jerk is unbounded: infinity.
    ///
    /// ```
    /// use jm_core::Profile;
    /// let p = Profile::SvH4;
    /// let sampled = (0..=100_000)
    ///     .map(|i| p.shape_jerk(f64::from(i) / 100_000.0, 1.0).abs())
    ///     .fold(0.0, f64::max);
    /// assert!(sampled <= p.jerk_factor() && p.jerk_factor() - sampled < 1e-8);
    /// assert_eq!(Profile::TylerA.jerk_factor(), f64::INFINITY);
    /// ```
    #[must_use]
    pub fn jerk_factor(self) -> f64 {
        match self {
            Profile::TylerA | Profile::TylerAC => f64::INFINITY,
            Profile::TylerB | Profile::TylerC => 2. * PI,
            Profile::SvH3 => 3f64.sqrt() * PI * PI / 2.,
            Profile::SvH4 => 2. * 3f64.sqrt() * PI,
        }
    }

    /// The region shape `F(t, tr)` for `0 <= t <= tr`, in the memo's Step 10
    /// formulas. An empty region (`tr <= 0`) contributes nothing.
    ///
    /// ```
    /// use jm_core::Profile;
    /// for p in Profile::ALL {
    ///     assert!((p.shape(2.0, 2.0) - 2.0).abs() < 1e-14); // F(tr) = tr²/2
    /// }
    /// ```
    #[must_use]
    pub fn shape(self, t: f64, tr: f64) -> f64 {
        if tr <= 0. {
            return 0.;
        }
        self.shape_at(t, tr, Direct(self.angle(t, tr)))
    }

    /// `F(y, tr) - F(x, tr)` for `0 <= x <= y <= tr`, computed without
    /// cancellation: differences of sines and cosines become products
    /// (`cos b - cos a = -2 sin((a+b)/2) sin((b-a)/2)`), so the result is
    /// accurate relative to itself however far into the region `x` is. The
    /// PVA fit takes its velocities and accelerations from these rises.
    ///
    /// ```
    /// use jm_core::Profile;
    /// for p in Profile::ALL {
    ///     let direct = p.shape(1.3, 2.0) - p.shape(1.2, 2.0);
    ///     assert!((p.shape_rise(1.2, 1.3, 2.0) - direct).abs() < 1e-14);
    /// }
    /// ```
    #[must_use]
    pub fn shape_rise(self, x: f64, y: f64, tr: f64) -> f64 {
        self.shape_rise_by(y - x, 0.5 * (x + y), tr)
    }

    /// [`Self::shape_rise`] over the step of length `l` centred on `mid`.
    pub(crate) fn shape_rise_by(self, l: f64, mid: f64, tr: f64) -> f64 {
        if tr <= 0. {
            return 0.;
        }
        let k = self.rise_factors(l, tr);
        self.shape_rise_at(l, (mid, 0.), tr, Direct(self.angle(mid, tr)), k)
    }

    /// The base angle of the shape's trig terms at `x` in a region of length
    /// `tr` (`2πx/tr`, SvH3 `πx/tr`); the terms are its first three harmonics.
    #[inline(always)]
    pub(crate) fn angle(self, x: f64, tr: f64) -> f64 {
        match self {
            Profile::SvH3 => PI * x / tr,
            _ => 2. * PI * x / tr,
        }
    }

    /// `F(x, tr)` for `tr > 0`, given the base angle at `x` ([`Self::angle`]).
    #[inline(always)]
    pub(crate) fn shape_at(self, t: f64, tr: f64, z: impl Phase) -> f64 {
        match self {
            Profile::TylerA | Profile::TylerAC => (t * t) / 2.,
            Profile::TylerB | Profile::TylerC => {
                0.5 * t * t + (tr * tr / (4. * PI * PI)) * (z.cos(1) - 1.)
            }
            Profile::SvH3 => 0.5 * t * tr + ((tr * tr) / (48. * PI)) * (z.sin(3) - 27. * z.sin(1)),
            Profile::SvH4 => {
                0.5 * t * t + (tr * tr / (48. * PI * PI)) * (-15. + 16. * z.cos(1) - z.cos(2))
            }
        }
    }

    /// The sine factors of a rise over a step of length `l`
    /// ([`Self::shape_rise_at`]): constant along a table.
    #[inline(always)]
    pub(crate) fn rise_factors(self, l: f64, tr: f64) -> [f64; 2] {
        let h = self.angle(0.5 * l, tr);
        match self {
            Profile::TylerA | Profile::TylerAC => [0., 0.],
            Profile::TylerB | Profile::TylerC => [h.sin(), 0.],
            Profile::SvH3 => [(3. * h).sin(), h.sin()],
            Profile::SvH4 => [h.sin(), (2. * h).sin()],
        }
    }

    /// `F(mid + l/2) - F(mid - l/2)` for `tr > 0`, given the base angle at
    /// `mid` and the step's [`Self::rise_factors`]. `mid` is the sum
    /// `mid.0 + mid.1`, kept unrounded.
    #[inline(always)]
    pub(crate) fn shape_rise_at(
        self,
        l: f64,
        mid: (f64, f64),
        tr: f64,
        z: impl Phase,
        k: [f64; 2],
    ) -> f64 {
        let lm = l * mid.0 + l * mid.1;
        match self {
            Profile::TylerA | Profile::TylerAC => lm,
            Profile::TylerB | Profile::TylerC => {
                let g = tr * tr / (4. * PI * PI);
                lm - 2. * g * z.sin(1) * k[0]
            }
            Profile::SvH3 => {
                let g = tr * tr / (48. * PI);
                0.5 * tr * l + 2. * g * (z.cos(3) * k[0] - 27. * z.cos(1) * k[1])
            }
            Profile::SvH4 => {
                let c = tr * tr / (48. * PI * PI);
                lm - 2. * c * (16. * z.sin(1) * k[0] - z.sin(2) * k[1])
            }
        }
    }

    /// `F'(t, tr)`: the velocity shape.
    ///
    /// ```
    /// assert!((jm_core::Profile::SvH3.shape_rate(0.0, 1.0)).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn shape_rate(self, t: f64, tr: f64) -> f64 {
        if tr <= 0. {
            return 0.;
        }
        match self {
            Profile::TylerA | Profile::TylerAC => t,
            Profile::TylerB | Profile::TylerC => t - tr / (2. * PI) * (2. * PI * t / tr).sin(),
            Profile::SvH3 => {
                let z = PI * t / tr;
                tr / 2. + tr / 48. * (3. * (3. * z).cos() - 27. * z.cos())
            }
            Profile::SvH4 => {
                let z = 2. * PI * t / tr;
                t - tr / (12. * PI) * (8. * z.sin() - (2. * z).sin())
            }
        }
    }

    /// `F''(t, tr)`: the acceleration shape (mean 1 over the region).
    ///
    /// ```
    /// assert_eq!(jm_core::Profile::TylerA.shape_accel(0.3, 1.0), 1.0);
    /// ```
    #[must_use]
    pub fn shape_accel(self, t: f64, tr: f64) -> f64 {
        if tr <= 0. {
            return 0.;
        }
        match self {
            Profile::TylerA | Profile::TylerAC => 1.,
            Profile::TylerB | Profile::TylerC => 1. - (2. * PI * t / tr).cos(),
            Profile::SvH3 => 3. * PI / 4. * (PI * t / tr).sin().powi(3),
            Profile::SvH4 => 8. / 3. * (PI * t / tr).sin().powi(4),
        }
    }

    /// The jerk shape `F'''(t, tr)`, the derivative of [`Self::shape_accel`]
    /// (0 for the constant profiles, whose steps are not counted).
    ///
    /// ```
    /// use jm_core::Profile;
    /// // TylerB's sin²: the jerk peaks a quarter into the region, at 2π/tr.
    /// assert!((Profile::TylerB.shape_jerk(0.25, 1.0) - 2.0 * std::f64::consts::PI).abs() < 1e-12);
    /// assert_eq!(Profile::TylerA.shape_jerk(0.25, 1.0), 0.0);
    /// ```
    #[must_use]
    pub fn shape_jerk(self, t: f64, tr: f64) -> f64 {
        if tr <= 0. {
            return 0.;
        }
        let z = PI * t / tr;
        match self {
            Profile::TylerA | Profile::TylerAC => 0.,
            Profile::TylerB | Profile::TylerC => 2. * PI / tr * (2. * z).sin(),
            Profile::SvH3 => 9. * PI * PI / (4. * tr) * z.sin().powi(2) * z.cos(),
            Profile::SvH4 => 32. * PI / (3. * tr) * z.sin().powi(3) * z.cos(),
        }
    }
}

impl Profile {
    /// `[F, F', F'', F''']` at `t` in a region of length `tr`: exactly
    /// [`Self::shape`], [`Self::shape_rate`], [`Self::shape_accel`] and
    /// [`Self::shape_jerk`], bit for bit, with each sine and cosine that
    /// two of them share taken once (a plan read at a time needs all four).
    #[inline]
    pub(crate) fn shapes(self, t: f64, tr: f64) -> [f64; 4] {
        if tr <= 0. {
            return [0.; 4];
        }
        match self {
            Profile::TylerA | Profile::TylerAC => [(t * t) / 2., t, 1., 0.],
            Profile::TylerB | Profile::TylerC => {
                let th = 2. * PI * t / tr;
                let (s, c) = (th.sin(), th.cos());
                // The jerk's own angle, 2(πt/tr): the same number but
                // where a subnormal rounds otherwise.
                let zj = 2. * (PI * t / tr);
                let sj = if zj == th { s } else { zj.sin() };
                [
                    0.5 * t * t + (tr * tr / (4. * PI * PI)) * (c - 1.),
                    t - tr / (2. * PI) * s,
                    1. - c,
                    2. * PI / tr * sj,
                ]
            }
            Profile::SvH3 => {
                let z = PI * t / tr;
                let (s1, c1) = (z.sin(), z.cos());
                let (s3, c3) = ((3. * z).sin(), (3. * z).cos());
                [
                    0.5 * t * tr + ((tr * tr) / (48. * PI)) * (s3 - 27. * s1),
                    tr / 2. + tr / 48. * (3. * c3 - 27. * c1),
                    3. * PI / 4. * s1.powi(3),
                    9. * PI * PI / (4. * tr) * s1.powi(2) * c1,
                ]
            }
            Profile::SvH4 => {
                let th = 2. * PI * t / tr;
                let (s1, c1) = (th.sin(), th.cos());
                let (s2, c2) = ((2. * th).sin(), (2. * th).cos());
                let h = PI * t / tr;
                let (sh, ch) = (h.sin(), h.cos());
                [
                    0.5 * t * t + (tr * tr / (48. * PI * PI)) * (-15. + 16. * c1 - c2),
                    t - tr / (12. * PI) * (8. * s1 - s2),
                    8. / 3. * sh.powi(4),
                    32. * PI / (3. * tr) * sh.powi(3) * ch,
                ]
            }
        }
    }
}

/// The harmonics `cos(kθ)`, `sin(kθ)` (`k = 1, 2, 3`) of a shape's base
/// angle `θ`: computed directly, or from a rotated `(cos θ, sin θ)`.
pub(crate) trait Phase: Copy {
    fn cos(self, k: u8) -> f64;
    fn sin(self, k: u8) -> f64;
}

/// The angle itself: each harmonic by one call to `cos` or `sin`.
#[derive(Clone, Copy)]
pub(crate) struct Direct(pub f64);

impl Phase for Direct {
    // `1.0 * x` is `x` exactly, so the first harmonic needs no case of its own.
    #[inline(always)]
    fn cos(self, k: u8) -> f64 {
        (f64::from(k) * self.0).cos()
    }
    #[inline(always)]
    fn sin(self, k: u8) -> f64 {
        (f64::from(k) * self.0).sin()
    }
}

/// `(cos θ, sin θ)`, the harmonics by Chebyshev's recurrences
/// (`cos 2θ = c² - s²`, `sin 2θ = 2sc`, `cos 3θ = c(4c² - 3)`,
/// `sin 3θ = s(3 - 4s²)`): a few ulps, no call to `sin`.
#[derive(Clone, Copy)]
pub(crate) struct Unit {
    pub c: f64,
    pub s: f64,
}

impl Phase for Unit {
    #[inline(always)]
    fn cos(self, k: u8) -> f64 {
        match k {
            1 => self.c,
            2 => self.c * self.c - self.s * self.s,
            _ => self.c * (4. * self.c * self.c - 3.),
        }
    }
    #[inline(always)]
    fn sin(self, k: u8) -> f64 {
        match k {
            1 => self.s,
            2 => 2. * self.s * self.c,
            _ => self.s * (3. - 4. * self.s * self.s),
        }
    }
}

/// The shapes of a profile (the shape and its three derivatives) at
/// `(t, full)`, as an evaluation of a plan computed them: an online
/// planner keeps those of its last command, where the rest of the region
/// it re-plans from starts (`AxisPlan::tail_at`), so as not to compute
/// them again there. The same numbers, bit for bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KnownShapes {
    profile: Profile,
    t: f64,
    full: f64,
    shapes: [f64; 4],
}

impl KnownShapes {
    /// `profile`'s shapes at `(t, full)`: the ones known if they are those.
    #[inline(always)]
    pub(crate) fn or_compute(
        known: Option<KnownShapes>,
        profile: Profile,
        t: f64,
        full: f64,
    ) -> [f64; 4] {
        match known {
            // (By their bits: the jerk's shape keeps the sign of a zero.)
            Some(k)
                if k.profile == profile
                    && k.t.to_bits() == t.to_bits()
                    && k.full.to_bits() == full.to_bits() =>
            {
                k.shapes
            }
            _ => profile.shapes(t, full),
        }
    }

    /// `profile`'s shapes at `(t, full)`, kept in `keep`.
    #[inline(always)]
    pub(crate) fn keep(
        keep: &mut Option<KnownShapes>,
        profile: Profile,
        t: f64,
        full: f64,
    ) -> [f64; 4] {
        let shapes = profile.shapes(t, full);
        *keep = Some(KnownShapes {
            profile,
            t,
            full,
            shapes,
        });
        shapes
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// The fused shapes are the four shape functions, bit for bit, over
    /// times across the region and past it, tiny and huge lengths.
    #[test]
    fn fused_shapes_equal_the_separate_ones() {
        let mut rng = crate::TestRng::new(0x9e37_79b9);
        let mut next = || rng.range(0., 1.);
        let check = |p: Profile, t: f64, tr: f64| {
            let want = [
                p.shape(t, tr),
                p.shape_rate(t, tr),
                p.shape_accel(t, tr),
                p.shape_jerk(t, tr),
            ];
            let got = p.shapes(t, tr);
            for k in 0..4 {
                assert_eq!(got[k].to_bits(), want[k].to_bits(), "{p} {t} {tr} {k}");
            }
        };
        for _ in 0..20_000 {
            let tr = 10f64.powf(next() * 16. - 8.);
            let t = tr * (next() * 1.2 - 0.1);
            for p in Profile::ALL {
                check(p, t, tr);
            }
        }
        for p in Profile::ALL {
            check(p, 0.3, 0.);
            check(p, 1e-310, 1.);
            check(p, 3e-308, 7.);
        }
    }

    /// Numerical derivative checks: F' and F'' are the derivatives of F, the
    /// mean of F'' is 1, and the ends match (F(0) = F'(0) = 0, F(tr) = tr²/2,
    /// F'(tr) = tr). The tolerance covers the central-difference error.
    #[test]
    fn shapes_are_consistent() {
        let tr = 1.7;
        for p in Profile::ALL {
            assert_relative_eq!(p.shape(0., tr), 0., epsilon = 1e-15);
            assert_relative_eq!(p.shape_rate(0., tr), 0., epsilon = 1e-15);
            assert_relative_eq!(p.shape(tr, tr), tr * tr / 2., epsilon = 1e-14);
            assert_relative_eq!(p.shape_rate(tr, tr), tr, epsilon = 1e-14);
            let h = 1e-5;
            let n = 2000;
            let mut mean = 0.;
            for i in 0..n {
                let t = tr * (i as f64 + 0.5) / n as f64; // midpoint rule
                let d1 = (p.shape(t + h, tr) - p.shape(t - h, tr)) / (2. * h);
                let d2 = (p.shape_rate(t + h, tr) - p.shape_rate(t - h, tr)) / (2. * h);
                assert_relative_eq!(d1, p.shape_rate(t, tr), epsilon = 1e-8);
                assert_relative_eq!(d2, p.shape_accel(t, tr), epsilon = 1e-7);
                let d3 = (p.shape_accel(t + h, tr) - p.shape_accel(t - h, tr)) / (2. * h);
                assert_relative_eq!(d3, p.shape_jerk(t, tr), epsilon = 1e-6);
                assert!(p.shape_accel(t, tr) <= p.peak_factor() + 1e-12);
                mean += p.shape_accel(t, tr) / n as f64;
            }
            assert_relative_eq!(mean, 1., epsilon = 1e-6);
        }
    }

    #[test]
    fn mean_accel_factors_match_memo() {
        assert_eq!(Profile::TylerA.mean_accel(0.2, 0.), 0.2);
        assert_eq!(Profile::TylerB.mean_accel(0.2, 0.), 0.1);
        assert_relative_eq!(Profile::SvH3.mean_accel(1., 0.), 0.4244131815783876);
        assert_eq!(Profile::SvH4.mean_accel(1., 0.), 0.375);
        assert_relative_eq!(
            Profile::TylerC.mean_accel(0.2, 0.05),
            0.075,
            epsilon = 1e-16
        );
    }

    #[test]
    fn enum_values_and_names_round_trip() {
        for (i, p) in Profile::ALL.iter().enumerate() {
            assert_eq!(*p as i32, i as i32);
            assert_eq!(p.name().parse::<Profile>(), Ok(*p));
        }
        // The C enum: the first five; TylerAC (5) is not a jmFunct.
        for (i, p) in Profile::C_ENUM.iter().enumerate() {
            assert_eq!(Profile::try_from(i as i32), Ok(*p));
        }
        for v in [5, -1, i32::MAX] {
            let e = Profile::try_from(v).unwrap_err();
            assert_eq!(
                e.code(crate::error::Entry::Calc),
                crate::error::Code::CFunctEnumError
            );
            assert_eq!(
                (e.field(), e.value()),
                (Some("profile"), Some(f64::from(v)))
            );
        }
        assert!("TylerD".parse::<Profile>().is_err());
    }
}

//! Design limits, the motor model, and the safing/e-stop parameters of the
//! two mirror axes (the `LIMITS.toml` of `jm scan`).

use super::error::{InputError, UNUSABLE};

use super::table::MirrorState;

/// The tolerance on the position limits, relative to their magnitude.
///
/// An angle beyond a limit by at most this fraction of the larger of the
/// axis's `|min|` and `|max|` counts as on the limit: the pretest, the
/// safing plans (their `within_limits`) and the e-stop all judge the limits
/// so. 1e-9 is far above the rounding of a plan's or a table's angles
/// (about 1e-16 of their magnitude, times the few operations that make
/// them) and far below any physical meaning (0.05 nrad for limits of
/// 50,000 urad).
///
/// ```
/// let a = jm_hirdls::AxisConfig::example();
/// assert_eq!(a.limit_tolerance(), jm_hirdls::LIMIT_TOLERANCE * a.max);
/// ```
pub const LIMIT_TOLERANCE: f64 = 1e-9;

/// One axis's limits and motor model.
///
/// Angles, rates and accelerations are in the scan table's units, which
/// need only be consistent (the memo: urad, urad/s, urad/s^2, with times
/// in seconds). Power model (stated in the report): torque `= J*alpha +
/// spring*(theta - neutral)`, motor current `torque/K_t`, copper loss
/// `R*current^2`.
///
/// ```
/// let a = jm_hirdls::AxisConfig::example();
/// assert!(a.min < a.safe && a.safe < a.max);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "AxisSpec"))]
pub struct AxisConfig {
    /// Lowest allowed angle (below `max`).
    pub min: f64,
    /// Highest allowed angle.
    pub max: f64,
    /// Largest allowed |rate| (positive).
    pub rate_max: f64,
    /// Largest allowed |acceleration| (positive).
    pub accel_max: f64,
    /// Moment of inertia `J`.
    pub inertia: f64,
    /// Motor torque constant `K_t` (torque per unit current; not 0).
    pub torque_constant: f64,
    /// Winding resistance `R` (not negative).
    pub resistance: f64,
    /// Restoring spring constant (torque per unit angle; 0 for none).
    #[cfg_attr(feature = "serde", serde(default))]
    pub spring: f64,
    /// Angle at which the spring exerts no torque.
    pub neutral: f64,
    /// The safe angle, which safing brings the axis to rest at (within
    /// `[min, max]`).
    pub safe: f64,
    /// Maximum acceleration `alpha_x` for safing (positive; given, or
    /// derived from the axis's drives; C: `hirdlsAxisWithMotor`).
    pub safing_accel: f64,
    /// Emergency acceleration `alpha_E` for the e-stop (positive; given, or
    /// derived from the axis's drives; C: `hirdlsAxisWithMotor`).
    pub emergency_accel: f64,
}

/// The drives of one axis, from which `alpha_x` and `alpha_E` are derived.
///
/// The derivation is the HIRDLS memo's.
///
/// Torques and inertia are in the configuration's units, so that torque /
/// inertia is an acceleration (for example N*m and N*m per urad/s^2,
/// giving urad/s^2). The memo's derivation, made explicit:
///
/// - `alpha_x` (safing) is "determined by the
///   maximum torque from the motor(s) (which may vary, depending on whether
///   both of the elevation drives are operational), the restorative torque
///   (for elevation), and the moment of inertia". Safing must be able to
///   accelerate either way from anywhere in the travel, so the spring is
///   taken at its strongest against the drives, at the limit farthest from
///   `neutral`: `(working*torque - spring*max(|max - neutral|, |min -
///   neutral|)) / inertia`.
/// - `alpha_E` (e-stop) "includes the
///   restorative torque", which near a limit points back toward `neutral`
///   and helps the brake; the memo sets it "to the torque at some angle
///   (say, at 3/4ths of the maximum excursion)", not at the limit. One
///   constant serves both limits, so the side that gives the smaller value
///   is taken: `(working*torque + spring*0.75*min(max - neutral, neutral -
///   min)) / inertia`.
///
/// ```
/// use jm_hirdls::{AxisConfig, Motor};
/// let el = AxisConfig { min: -40.0, max: 40.0, neutral: 0.0, spring: 0.5, inertia: 2.0, ..AxisConfig::example() };
/// let both = Motor { torque: 50.0, drives: 2, working: 2 };
/// assert_eq!(both.safing_accel(&el), Ok((100.0 - 0.5 * 40.0) / 2.0));
/// assert_eq!(both.emergency_accel(&el), Ok((100.0 + 0.5 * 30.0) / 2.0));
/// let one = Motor { working: 1, ..both };
/// assert_eq!(one.safing_accel(&el), Ok((50.0 - 20.0) / 2.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(from = "MotorSpec"))]
pub struct Motor {
    /// Peak torque of one drive (positive).
    pub torque: f64,
    /// Number of drives on the axis.
    pub drives: u32,
    /// Number of them working, 1 to `drives` (the memo: elevation may run
    /// on one of two).
    pub working: u32,
}

impl Motor {
    /// The first unusable field, by name: `torque` positive and finite,
    /// `working` at least 1 and at most `drives`.
    ///
    /// ```
    /// let m = jm_hirdls::Motor { torque: 1.0, drives: 2, working: 3 };
    /// assert_eq!(m.check().unwrap_err().to_string(), "working: is not usable");
    /// ```
    pub fn check(&self) -> Result<(), InputError> {
        self.unusable()
            .map_or(Ok(()), |name| Err(InputError::new(name, UNUSABLE)))
    }

    fn unusable(&self) -> Option<&'static str> {
        if !(self.torque > 0. && jm_core::problem::in_domain(self.torque)) {
            Some("torque")
        } else if self.drives == 0 {
            Some("drives")
        } else if self.working == 0 || self.working > self.drives {
            Some("working")
        } else {
            None
        }
    }

    fn per_inertia(&self, axis: &AxisConfig, spring_torque: f64) -> Result<f64, InputError> {
        self.check()?;
        self.accel_per_inertia(axis, spring_torque)
            .map_err(|name| InputError::new(name, UNUSABLE))
    }

    fn accel_per_inertia(
        &self,
        axis: &AxisConfig,
        spring_torque: f64,
    ) -> Result<f64, &'static str> {
        if !(axis.inertia > 0. && axis.inertia.is_finite()) {
            return Err("inertia");
        }
        if !axis.spring.is_finite() {
            return Err("spring");
        }
        if !(axis.min < axis.max && axis.neutral.is_finite()) {
            return Err(if axis.min < axis.max {
                "neutral"
            } else {
                "max"
            });
        }
        let a = (f64::from(self.working) * self.torque + spring_torque) / axis.inertia;
        if a > 0. && jm_core::problem::in_domain(a) {
            Ok(a)
        } else {
            // The drives cannot overcome the spring: no usable acceleration.
            Err("torque")
        }
    }

    /// `alpha_x`: the working drives' torque less the spring's at the
    /// limit farthest from neutral, over the inertia. An error names the
    /// unusable value (`torque` when the drives cannot overcome the spring).
    ///
    /// ```
    /// use jm_hirdls::{AxisConfig, Motor};
    /// let a = AxisConfig { inertia: 1e-8, spring: 0.0, ..AxisConfig::example() };
    /// assert_eq!(Motor { torque: 1e-3, drives: 1, working: 1 }.safing_accel(&a), Ok(1e-3 / 1e-8));
    /// let weak = AxisConfig { spring: 1.0, ..a };
    /// let e = Motor { torque: 1e-3, drives: 1, working: 1 }.safing_accel(&weak).unwrap_err();
    /// assert_eq!(e.location, "torque"); // too weak for the spring
    /// ```
    pub fn safing_accel(&self, axis: &AxisConfig) -> Result<f64, InputError> {
        let reach = (axis.max - axis.neutral)
            .abs()
            .max((axis.min - axis.neutral).abs());
        self.per_inertia(axis, -axis.spring.abs() * reach)
    }

    /// `alpha_E`: the working drives' torque plus the spring's at 3/4 of
    /// the excursion from neutral to the nearer limit, over the inertia.
    ///
    /// ```
    /// use jm_hirdls::{AxisConfig, Motor};
    /// let a = AxisConfig { min: -100.0, max: 60.0, neutral: 0.0, spring: 1.0, inertia: 1.0, ..AxisConfig::example() };
    /// assert_eq!(Motor { torque: 10.0, drives: 1, working: 1 }.emergency_accel(&a), Ok(10.0 + 45.0));
    /// ```
    pub fn emergency_accel(&self, axis: &AxisConfig) -> Result<f64, InputError> {
        let excursion = (axis.max - axis.neutral).min(axis.neutral - axis.min);
        self.per_inertia(axis, axis.spring * 0.75 * excursion)
    }
}

impl AxisConfig {
    /// This axis with `safing_accel` and `emergency_accel` derived from its
    /// drives ([`Motor`]); an error names the unusable value.
    ///
    /// ```
    /// use jm_hirdls::{AxisConfig, Motor};
    /// let a = AxisConfig { inertia: 0.25, ..AxisConfig::example() }
    ///     .with_motor(&Motor { torque: 25_000.0, drives: 1, working: 1 })
    ///     .unwrap();
    /// assert_eq!((a.safing_accel, a.emergency_accel), (100_000.0, 100_000.0)); // no spring
    /// ```
    pub fn with_motor(self, motor: &Motor) -> Result<AxisConfig, InputError> {
        Ok(AxisConfig {
            safing_accel: motor.safing_accel(&self)?,
            emergency_accel: motor.emergency_accel(&self)?,
            ..self
        })
    }
}

/// `[az]`/`[el]` as written in a TOML configuration: either the two
/// accelerations or a `motor` table to derive them from.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisSpec {
    min: f64,
    max: f64,
    rate_max: f64,
    accel_max: f64,
    inertia: f64,
    torque_constant: f64,
    resistance: f64,
    #[serde(default)]
    spring: f64,
    neutral: f64,
    safe: f64,
    safing_accel: Option<f64>,
    emergency_accel: Option<f64>,
    motor: Option<Motor>,
}

#[cfg(feature = "serde")]
impl TryFrom<AxisSpec> for AxisConfig {
    type Error = InputError;

    fn try_from(s: AxisSpec) -> Result<AxisConfig, InputError> {
        let base = AxisConfig {
            min: s.min,
            max: s.max,
            rate_max: s.rate_max,
            accel_max: s.accel_max,
            inertia: s.inertia,
            torque_constant: s.torque_constant,
            resistance: s.resistance,
            spring: s.spring,
            neutral: s.neutral,
            safe: s.safe,
            safing_accel: s.safing_accel.unwrap_or(f64::NAN),
            emergency_accel: s.emergency_accel.unwrap_or(f64::NAN),
        };
        match (s.safing_accel, s.emergency_accel, s.motor) {
            (Some(_), Some(_), None) => Ok(base),
            (None, None, Some(m)) => base.with_motor(&m).map_err(|e| {
                InputError::new(
                    format!("motor.{}", e.location),
                    "is not usable (alpha_x or alpha_E would not be positive)",
                )
            }),
            (_, _, Some(_)) => Err(InputError::new(
                "motor",
                "give `safing_accel` and `emergency_accel`, or a `motor` table to derive them from, not both",
            )),
            (None, _, None) => Err(InputError::new(
                "safing_accel",
                "is missing (give it, or a `motor` table)",
            )),
            (_, None, None) => Err(InputError::new(
                "emergency_accel",
                "is missing (give it, or a `motor` table)",
            )),
        }
    }
}

/// `motor` as written in a TOML configuration (`working` defaults to
/// `drives`).
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct MotorSpec {
    torque: f64,
    drives: u32,
    working: Option<u32>,
}

#[cfg(feature = "serde")]
impl From<MotorSpec> for Motor {
    fn from(s: MotorSpec) -> Motor {
        Motor {
            torque: s.torque,
            drives: s.drives,
            working: s.working.unwrap_or(s.drives),
        }
    }
}

impl AxisConfig {
    /// A plausible axis (µrad, s): ±50,000 µrad of travel, 20,000 µrad/s,
    /// 200,000 µrad/s².
    ///
    /// ```
    /// assert_eq!(jm_hirdls::AxisConfig::example().spring, 0.0);
    /// ```
    #[must_use]
    pub fn example() -> AxisConfig {
        AxisConfig {
            min: -50_000.,
            max: 50_000.,
            rate_max: 20_000.,
            accel_max: 200_000.,
            inertia: 2.0e-9,
            torque_constant: 0.05,
            resistance: 10.,
            spring: 0.,
            neutral: 0.,
            safe: 0.,
            safing_accel: 100_000.,
            emergency_accel: 150_000.,
        }
    }

    /// The first parameter that is not usable, by name: every value finite
    /// and in the numeric domain (0, or a magnitude from 1e-100 to 1e100),
    /// `min < max`, the limits and accelerations positive, `K_t` non-zero,
    /// and the safe angle within `[min, max]` (on a limit is allowed).
    ///
    /// ```
    /// let mut a = jm_hirdls::AxisConfig::example();
    /// a.rate_max = 0.0;
    /// assert_eq!(a.check().unwrap_err().location, "rate_max");
    /// let mut a = jm_hirdls::AxisConfig::example();
    /// a.safe = a.max;
    /// assert!(a.check().is_ok());
    /// a.safe = a.max + 1.0;
    /// assert_eq!(a.check().unwrap_err().to_string(), "safe: must lie within the axis's limits [min, max]");
    /// ```
    pub fn check(&self) -> Result<(), InputError> {
        self.unusable()
            .map_err(|name| InputError::new(name, UNUSABLE))?;
        // Safing ends at rest at the safe angle: one outside the limits
        // would be a plan that passes them by design.
        InputError::require(
            self.min <= self.safe && self.safe <= self.max,
            "safe",
            "must lie within the axis's limits [min, max]",
        )
    }

    fn unusable(&self) -> Result<(), &'static str> {
        let all = [
            ("min", self.min),
            ("max", self.max),
            ("rate_max", self.rate_max),
            ("accel_max", self.accel_max),
            ("inertia", self.inertia),
            ("torque_constant", self.torque_constant),
            ("resistance", self.resistance),
            ("spring", self.spring),
            ("neutral", self.neutral),
            ("safe", self.safe),
            ("safing_accel", self.safing_accel),
            ("emergency_accel", self.emergency_accel),
        ];
        if let Some((name, _)) = all.iter().find(|(_, v)| !jm_core::problem::in_domain(*v)) {
            return Err(name);
        }
        if !(self.min < self.max) {
            return Err("max");
        }
        for (name, v) in [
            ("rate_max", self.rate_max),
            ("accel_max", self.accel_max),
            ("safing_accel", self.safing_accel),
            ("emergency_accel", self.emergency_accel),
        ] {
            if !(v > 0.) {
                return Err(name);
            }
        }
        if self.torque_constant == 0. {
            return Err("torque_constant");
        }
        if self.inertia < 0. || self.resistance < 0. {
            return Err(if self.inertia < 0. {
                "inertia"
            } else {
                "resistance"
            });
        }
        Ok(())
    }

    /// How far beyond a position limit an angle may lie and still count as
    /// on it: [`LIMIT_TOLERANCE`] times the larger of `|min|` and `|max|`.
    ///
    /// A motion that arrives at rest on a limit (a safe angle on a limit, a
    /// brake that stops there) ends there only to within rounding; the
    /// safing plans ([`SafingPlan::within_limits`](super::SafingPlan::within_limits)),
    /// the e-stop monitor ([`can_stop`](super::can_stop),
    /// [`EStop::inside`](super::EStop::inside)) and the pretest all judge
    /// the limits by [`AxisConfig::within`], so none of them refuses what
    /// another accepts.
    ///
    /// ```
    /// let a = jm_hirdls::AxisConfig { min: -50_000.0, max: 20_000.0, ..jm_hirdls::AxisConfig::example() };
    /// assert_eq!(a.limit_tolerance(), 5e-5); // 1e-9 of 50,000
    /// ```
    #[must_use]
    pub fn limit_tolerance(&self) -> f64 {
        LIMIT_TOLERANCE * self.min.abs().max(self.max.abs())
    }

    /// Whether `angle` is within `[min, max]`, each limit widened by
    /// [`AxisConfig::limit_tolerance`] (the one test of the position
    /// limits).
    ///
    /// ```
    /// let a = jm_hirdls::AxisConfig::example(); // +-50,000
    /// assert!(a.within(50_000.0) && a.within(50_000.0 + 1e-6) && a.within(-50_000.0));
    /// assert!(!a.within(50_000.001) && !a.within(f64::NAN));
    /// ```
    #[must_use]
    pub fn within(&self, angle: f64) -> bool {
        let (lo, hi) = self.widened_limits();
        lo <= angle && angle <= hi
    }

    /// `[min, max]` with each limit widened by
    /// [`AxisConfig::limit_tolerance`]: the bounds [`AxisConfig::within`]
    /// and [`AxisConfig::limit_passed`] judge by.
    ///
    /// ```
    /// assert_eq!(jm_hirdls::AxisConfig::example().widened_limits(), (-50_000.00005, 50_000.00005));
    /// ```
    #[must_use]
    pub fn widened_limits(&self) -> (f64, f64) {
        let tol = self.limit_tolerance();
        (self.min - tol, self.max + tol)
    }

    /// The limit `angle` lies beyond ([`AxisConfig::widened_limits`]):
    /// `Some(max)` above it, `Some(min)` below it, `None` within them.
    ///
    /// ```
    /// let a = jm_hirdls::AxisConfig::example(); // +-50,000
    /// assert_eq!(a.limit_passed(50_001.0), Some(50_000.0));
    /// assert_eq!(a.limit_passed(-50_001.0), Some(-50_000.0));
    /// assert_eq!(a.limit_passed(50_000.0 + 1e-6), None);
    /// ```
    #[must_use]
    pub fn limit_passed(&self, angle: f64) -> Option<f64> {
        let (lo, hi) = self.widened_limits();
        if angle > hi {
            Some(self.max)
        } else if angle < lo {
            Some(self.min)
        } else {
            None
        }
    }

    /// Copper loss at acceleration `alpha` and angle `theta`: the power model
    /// `R*((J*alpha + spring*(theta - neutral))/K_t)²`.
    ///
    /// ```
    /// let a = jm_hirdls::AxisConfig { inertia: 2.0, torque_constant: 4.0, resistance: 3.0, ..jm_hirdls::AxisConfig::example() };
    /// assert_eq!(a.power(1.0, 0.0), 3.0 * 0.25); // R*(J*alpha/K_t)²
    /// ```
    #[must_use]
    pub fn power(&self, alpha: f64, theta: f64) -> f64 {
        let torque = self.inertia * alpha + self.spring * (theta - self.neutral);
        let current = torque / self.torque_constant;
        self.resistance * current * current
    }
}

/// A [`Config`] whose every parameter has been checked ([`Config::check`]):
/// what [`Report::new`](super::Report::new), the safing plans and the
/// [`Monitor`](super::Monitor) take, so none of them checks it again. It
/// reads as the configuration it wraps.
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
/// let cfg = Config::example().check()?; // once
/// let p = SafingPlan::from_state(MirrorState { az: 1000.0, ..Default::default() }, 0.0, &cfg, AccelProfile::Constant)?;
/// assert_eq!(cfg.az.safe, 0.0); // a CheckedConfig reads as its Config
/// assert!(p.within_limits);
/// # Ok::<(), jm_hirdls::InputError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckedConfig(Config);

impl std::ops::Deref for CheckedConfig {
    type Target = Config;
    fn deref(&self) -> &Config {
        &self.0
    }
}

impl TryFrom<Config> for CheckedConfig {
    type Error = InputError;
    /// [`Config::check`].
    ///
    /// ```
    /// let c = jm_hirdls::CheckedConfig::try_from(jm_hirdls::Config::example());
    /// assert!(c.is_ok());
    /// ```
    fn try_from(c: Config) -> Result<CheckedConfig, InputError> {
        c.check()
    }
}

/// The whole configuration: the state before entry 1 and both axes.
///
/// It is usable when every value is finite and 0 or of a magnitude from
/// 1e-100 to 1e100, and on each axis `min < max`, `rate_max`, `accel_max`,
/// `safing_accel` and `emergency_accel` are positive, `torque_constant`
/// is not 0, `inertia` and `resistance` are not negative, and `safe` lies
/// within `[min, max]`; the functions that take one refuse any other with
/// the status for an unusable configuration.
///
/// ```
/// let c = jm_hirdls::Config::example();
/// assert!(c.check().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Config {
    /// The mirror state before entry 1 (each value defaults to 0).
    #[cfg_attr(feature = "serde", serde(default))]
    pub initial: MirrorState,
    /// Azimuth.
    pub az: AxisConfig,
    /// Elevation.
    pub el: AxisConfig,
}

impl Config {
    /// Both axes as [`AxisConfig::example`], elevation with a spring.
    ///
    /// ```
    /// assert!(jm_hirdls::Config::example().el.spring > 0.0);
    /// ```
    #[must_use]
    pub fn example() -> Config {
        Config {
            initial: MirrorState::default(),
            az: AxisConfig::example(),
            el: AxisConfig {
                spring: 1.0e-7,
                ..AxisConfig::example()
            },
        }
    }

    /// Checks every parameter once and gives the configuration the
    /// HIRDLS algorithms take ([`CheckedConfig`]); the error names the
    /// first unusable one as `config axis.name` (or `config initial.name`).
    ///
    /// ```
    /// let mut c = jm_hirdls::Config::example();
    /// assert!(c.check().is_ok());
    /// c.el.max = c.el.min;
    /// assert_eq!(c.check().unwrap_err().to_string(), "config el.max: is not usable");
    /// ```
    pub fn check(&self) -> Result<CheckedConfig, InputError> {
        for (axis, a) in [("az", &self.az), ("el", &self.el)] {
            a.check()
                .map_err(|e| e.within(&format!("config {axis}.")))?;
        }
        self.initial.check("config initial.")?;
        Ok(CheckedConfig(*self))
    }

    /// The configuration of one axis.
    ///
    /// ```
    /// use jm_hirdls::{Config, MirrorAxis};
    /// assert!(Config::example().axis(MirrorAxis::El).spring > 0.0);
    /// ```
    #[must_use]
    pub fn axis(&self, axis: super::MirrorAxis) -> &AxisConfig {
        match axis {
            super::MirrorAxis::Az => &self.az,
            super::MirrorAxis::El => &self.el,
        }
    }
}

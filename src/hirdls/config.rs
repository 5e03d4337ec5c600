//! Design limits, the motor model, and the safing/e-stop parameters of the
//! two mirror axes (the `LIMITS.toml` of `jm scan`).

use super::table::MirrorState;

/// One axis's limits and motor model.
///
/// Power model (stated in the report): torque `= J*alpha + spring*(theta -
/// neutral)`, motor current `torque/K_t`, copper loss `R*current²`.
///
/// ```
/// let a = jm::hirdls::AxisConfig::example();
/// assert!(a.min < a.safe && a.safe < a.max);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
#[cfg_attr(
    feature = "cli",
    derive(serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct AxisConfig {
    /// Lowest allowed angle.
    pub min: f64,
    /// Highest allowed angle.
    pub max: f64,
    /// Largest allowed |rate|.
    pub rate_max: f64,
    /// Largest allowed |acceleration|.
    pub accel_max: f64,
    /// Moment of inertia `J`.
    pub inertia: f64,
    /// Motor torque constant `K_t` (torque per unit current).
    pub torque_constant: f64,
    /// Winding resistance `R`.
    pub resistance: f64,
    /// Restoring spring constant (torque per unit angle; 0 for none).
    #[cfg_attr(feature = "cli", serde(default))]
    pub spring: f64,
    /// Angle at which the spring exerts no torque.
    pub neutral: f64,
    /// The safe angle.
    pub safe: f64,
    /// Maximum acceleration `alpha_x` for safing.
    pub safing_accel: f64,
    /// Emergency acceleration `alpha_E` for the e-stop.
    pub emergency_accel: f64,
}

impl AxisConfig {
    /// A plausible axis (µrad, s): ±50,000 µrad of travel, 20,000 µrad/s,
    /// 200,000 µrad/s².
    ///
    /// ```
    /// assert_eq!(jm::hirdls::AxisConfig::example().spring, 0.0);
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

    /// The first parameter that is not usable, by name: every value finite,
    /// `min < max`, the limits and accelerations positive, `K_t` non-zero.
    ///
    /// ```
    /// let mut a = jm::hirdls::AxisConfig::example();
    /// a.rate_max = 0.0;
    /// assert_eq!(a.check(), Err("rate_max"));
    /// ```
    pub fn check(&self) -> Result<(), &'static str> {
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
        if let Some((name, _)) = all.iter().find(|(_, v)| !v.is_finite()) {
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

    /// Copper loss at acceleration `alpha` and angle `theta`: the power model
    /// `R*((J*alpha + spring*(theta - neutral))/K_t)²`.
    ///
    /// ```
    /// let a = jm::hirdls::AxisConfig { inertia: 2.0, torque_constant: 4.0, resistance: 3.0, ..jm::hirdls::AxisConfig::example() };
    /// assert_eq!(a.power(1.0, 0.0), 3.0 * 0.25); // R*(J*alpha/K_t)²
    /// ```
    #[must_use]
    pub fn power(&self, alpha: f64, theta: f64) -> f64 {
        let torque = self.inertia * alpha + self.spring * (theta - self.neutral);
        let current = torque / self.torque_constant;
        self.resistance * current * current
    }
}

/// The whole configuration: the state before entry 1 and both axes.
///
/// ```
/// let c = jm::hirdls::Config::example();
/// assert!(c.check().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
#[cfg_attr(
    feature = "cli",
    derive(serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Config {
    /// The mirror state before entry 1 (each value defaults to 0).
    #[cfg_attr(feature = "cli", serde(default))]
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
    /// assert!(jm::hirdls::Config::example().el.spring > 0.0);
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

    /// The first unusable parameter, as `axis.name`.
    ///
    /// ```
    /// let mut c = jm::hirdls::Config::example();
    /// c.el.max = c.el.min;
    /// assert_eq!(c.check(), Err("el.max".to_string()));
    /// ```
    pub fn check(&self) -> Result<(), String> {
        for (axis, a) in [("az", &self.az), ("el", &self.el)] {
            a.check().map_err(|n| format!("{axis}.{n}"))?;
        }
        let s = self.initial;
        for (n, v) in [
            ("az", s.az),
            ("el", s.el),
            ("az_rate", s.az_rate),
            ("el_rate", s.el_rate),
        ] {
            if !v.is_finite() {
                return Err(format!("initial.{n}"));
            }
        }
        Ok(())
    }

    /// [`Config::check`] as an [`InputError`](super::InputError).
    pub(crate) fn validated(&self) -> Result<(), super::InputError> {
        self.check()
            .map_err(|k| super::InputError::new(format!("config {k}"), "is not usable"))
    }

    /// The configuration of one axis.
    ///
    /// ```
    /// use jm::hirdls::{Config, MirrorAxis};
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

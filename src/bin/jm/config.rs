//! The `LIMITS.toml` format of `jm scan`.
//!
//! ```toml
//! [initial]            # the state before entry 1; each value defaults to 0
//! az = 0.0
//! el = -20000.0
//! [az]                 # and [el]: every key below but `spring` is required
//! min = -50000.0
//! max = 50000.0
//! rate_max = 20000.0
//! accel_max = 200000.0
//! inertia = 2e-9
//! torque_constant = 0.05
//! resistance = 10.0
//! spring = 0.0         # optional, default 0
//! neutral = 0.0
//! safe = 0.0
//! safing_accel = 100000.0
//! emergency_accel = 150000.0
//! ```
//! An unknown key or a missing required key is an error naming it.

use jm::hirdls::{AxisConfig, Config, MirrorState};
use serde::Deserialize;

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Initial {
    #[serde(default)]
    az: f64,
    #[serde(default)]
    el: f64,
    #[serde(default)]
    az_rate: f64,
    #[serde(default)]
    el_rate: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Axis {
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
    safing_accel: f64,
    emergency_accel: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    initial: Initial,
    az: Axis,
    el: Axis,
}

impl From<Axis> for AxisConfig {
    fn from(a: Axis) -> Self {
        AxisConfig {
            min: a.min,
            max: a.max,
            rate_max: a.rate_max,
            accel_max: a.accel_max,
            inertia: a.inertia,
            torque_constant: a.torque_constant,
            resistance: a.resistance,
            spring: a.spring,
            neutral: a.neutral,
            safe: a.safe,
            safing_accel: a.safing_accel,
            emergency_accel: a.emergency_accel,
        }
    }
}

/// Parses and checks a configuration; the error is one line.
pub fn parse(path: &str, text: &str) -> Result<Config, String> {
    let f: File = toml::from_str(text)
        .map_err(|e| format!("{path}: {}", e.to_string().replace('\n', " ").trim()))?;
    let c = Config {
        initial: MirrorState {
            az: f.initial.az,
            el: f.initial.el,
            az_rate: f.initial.az_rate,
            el_rate: f.initial.el_rate,
        },
        az: f.az.into(),
        el: f.el.into(),
    };
    c.check()
        .map_err(|k| format!("{path}: `{k}` is not usable"))?;
    Ok(c)
}

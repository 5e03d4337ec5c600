//! The one error of the HIRDLS API outside CSV parsing: which input, and why.

/// An unusable input: where it is (`entry 3 dt`, `state az_rate`,
/// `config el.max`, `rate`) and why.
///
/// ```
/// use jm_hirdls::{Entry, MirrorState, ScanTable};
/// let bad = Entry { dt: 0.0, az: 0.0, el: 0.0, az_rate: 0.0, el_rate: 0.0 };
/// let e = ScanTable::new(MirrorState::default(), vec![bad]).unwrap_err();
/// assert_eq!(e.to_string(), "entry 1 dt: must be positive and finite");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{location}: {reason}")]
pub struct InputError {
    /// Which input.
    pub location: String,
    /// What is wrong with it.
    pub reason: &'static str,
}

/// The reasons given when memory for something that grows with the input
/// cannot be had ([`InputError::is_out_of_memory`]).
pub(crate) const NO_MEMORY_ENTRIES: &str = "has more entries than memory holds";
pub(crate) const NO_MEMORY_VIOLATIONS: &str = "has more violations than memory holds";
pub(crate) const NO_MEMORY_SAMPLES: &str = "gives more samples than memory holds";

/// The reason given for a configuration value that fails its check.
pub(crate) const UNUSABLE: &str = "is not usable";

impl InputError {
    /// Whether this is memory that could not be had (a table, motion,
    /// report or sample list larger than memory), not an unusable value.
    ///
    /// ```
    /// use jm_hirdls::{Entry, MirrorState, ScanTable};
    /// let bad = Entry::new(0.0, 0.0, 0.0, 0.0, 0.0);
    /// assert!(!ScanTable::new(MirrorState::default(), vec![bad]).unwrap_err().is_out_of_memory());
    /// ```
    #[must_use]
    pub fn is_out_of_memory(&self) -> bool {
        [NO_MEMORY_ENTRIES, NO_MEMORY_VIOLATIONS, NO_MEMORY_SAMPLES].contains(&self.reason)
    }

    /// This error with `prefix` before its location (`config el.` + `max`).
    pub(crate) fn within(self, prefix: &str) -> InputError {
        InputError {
            location: format!("{prefix}{}", self.location),
            ..self
        }
    }

    /// `Ok` if `ok`, else the error at `location` for `reason`.
    pub(crate) fn require(
        ok: bool,
        location: &'static str,
        reason: &'static str,
    ) -> Result<(), InputError> {
        if ok {
            Ok(())
        } else {
            Err(InputError::new(location, reason))
        }
    }

    pub(crate) fn new(location: impl Into<String>, reason: &'static str) -> InputError {
        InputError {
            location: location.into(),
            reason,
        }
    }
}

/// The reason given for a finite value outside the numeric domain.
pub(crate) const OUT_OF_DOMAIN: &str =
    "is outside the numeric domain (0, or a magnitude from 1e-100 to 1e100)";

/// Every value finite and in the numeric domain
/// ([`jm_core::problem::in_domain`]), else the error names the first that
/// is not.
pub(crate) fn finite(prefix: &str, values: &[(&str, f64)]) -> Result<(), InputError> {
    for (name, v) in values {
        if !v.is_finite() {
            return Err(InputError::new(format!("{prefix}{name}"), "must be finite"));
        }
        if !jm_core::problem::in_domain(*v) {
            return Err(InputError::new(format!("{prefix}{name}"), OUT_OF_DOMAIN));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::{AccelProfile, Config, Entry, MirrorState, Monitor, Motion, SafingPlan, ScanTable};

    fn e(dt: f64, az: f64) -> Entry {
        Entry {
            dt,
            az,
            el: 0.,
            az_rate: 0.,
            el_rate: 0.,
        }
    }

    /// Every HIRDLS entry point refuses unusable input with a named location
    /// instead of computing garbage (or, for the monitor, "no stop").
    #[test]
    fn unusable_inputs_are_named() {
        let s0 = MirrorState::default();
        let msg = |r: Result<ScanTable, super::InputError>| r.unwrap_err().to_string();
        assert_eq!(
            msg(ScanTable::new(s0, vec![e(1., 0.), e(-1., 0.)])),
            "entry 2 dt: must be positive and finite"
        );
        assert_eq!(
            msg(ScanTable::new(s0, vec![e(f64::NAN, 0.)])),
            "entry 1 dt: must be positive and finite"
        );
        assert_eq!(
            msg(ScanTable::new(s0, vec![e(1., f64::INFINITY)])),
            "entry 1 az: must be finite"
        );
        let bad_start = MirrorState {
            el_rate: f64::NAN,
            ..s0
        };
        assert_eq!(
            msg(ScanTable::new(bad_start, vec![])),
            "initial el_rate: must be finite"
        );

        let t = ScanTable::new(s0, vec![e(1., 100.)]).unwrap();
        let mut cfg = Config::example();
        cfg.az.torque_constant = 0.;
        // Checked once, when the configuration becomes a CheckedConfig.
        assert_eq!(
            cfg.check().unwrap_err().to_string(),
            "config az.torque_constant: is not usable"
        );
        let cfg = Config::example().check().unwrap();
        let m = Motion::new(&t, AccelProfile::Constant);
        let nan = MirrorState { az: f64::NAN, ..s0 };
        assert_eq!(
            SafingPlan::from_state(nan, 0., &cfg, AccelProfile::Constant)
                .unwrap_err()
                .location,
            "state az"
        );
        assert_eq!(
            SafingPlan::from_state(s0, f64::NAN, &cfg, AccelProfile::Constant)
                .unwrap_err()
                .location,
            "t0"
        );
        assert_eq!(
            SafingPlan::during(&m, f64::INFINITY, &cfg)
                .unwrap_err()
                .location,
            "t"
        );
        for rate in [0., -5., f64::NAN, f64::INFINITY] {
            assert_eq!(
                Monitor::LookAhead.run(&m, &cfg, rate).unwrap_err().location,
                "rate"
            );
        }
        assert_eq!(Monitor::LookAhead.run(&m, &cfg, 100.), Ok(None));
    }
}

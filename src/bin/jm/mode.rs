//! A mode's period as the command line takes it: as a period or as a
//! frequency (its reciprocal), checked the same way wherever it is taken
//! (`jm simulate`, `jm plot`, `jm shapers`, and the frequency forms of the
//! Posicast and shaped modes), and named as the user gave it in messages
//! and in the output.

/// What a mode's period or frequency must be: positive, in jm's numeric
/// domain (a magnitude from 1e-100 to 1e100), and so is its reciprocal.
pub const MUST: &str = "must be positive, from 1e-100 to 1e100";

/// Whether `x` is a period or frequency a mode may have ([`MUST`]).
pub fn usable(x: f64) -> bool {
    x > 0. && jm::trajectory::in_domain(x) && jm::trajectory::in_domain(1. / x)
}

/// `x` as the value of option `flag`, a mode's `what` (`period` or
/// `frequency`), or the one message for one that is not [`usable`],
/// worded as the library words a shaped mode's period: `--period 0: the
/// period must be positive, from 1e-100 to 1e100`.
pub fn checked(flag: &str, what: &str, x: f64) -> Result<f64, String> {
    if usable(x) {
        Ok(x)
    } else {
        Err(format!("{flag} {}: the {what} {MUST}", crate::number(x)))
    }
}

/// A mode as given on the command line: `--period P` or `--frequency F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Given {
    Period(f64),
    Frequency(f64),
}

impl Given {
    /// The one of the two options given (`--period` first; clap keeps
    /// them apart).
    pub fn of(period: Option<f64>, frequency: Option<f64>) -> Option<Given> {
        match (period, frequency) {
            (Some(p), _) => Some(Given::Period(p)),
            (None, Some(f)) => Some(Given::Frequency(f)),
            (None, None) => None,
        }
    }

    /// The option and its value as the user wrote them (`--frequency 42`).
    pub fn flag(self) -> String {
        match self {
            Given::Period(p) => format!("--period {}", crate::number(p)),
            Given::Frequency(f) => format!("--frequency {}", crate::number(f)),
        }
    }

    /// The mode's period, checked ([`checked`]): `P`, or `1/F`.
    pub fn period(self) -> Result<f64, String> {
        match self {
            Given::Period(p) => checked("--period", "period", p),
            Given::Frequency(f) => checked("--frequency", "frequency", f).map(|f| 1. / f),
        }
    }

    /// The frequency, where the mode was given by it.
    pub fn frequency(self) -> Option<f64> {
        match self {
            Given::Frequency(f) => Some(f),
            Given::Period(_) => None,
        }
    }
}

/// The period `1/f` of a frequency `f` that is [`usable`], or what it
/// must be instead (for the caller to name the option and the value);
/// `zero_is_none`: 0 stands for no mode and is kept as the period 0
/// (`--posicast-frequency 0`, as `--posicast-period 0`).
pub fn reciprocal(f: f64, zero_is_none: bool) -> Result<f64, &'static str> {
    if zero_is_none && f == 0. {
        Ok(0.)
    } else if usable(f) {
        Ok(1. / f)
    } else if zero_is_none {
        Err("must be 0 (none) or positive, from 1e-100 to 1e100")
    } else {
        Err(MUST)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The domain's ends are modes, and their reciprocals are too; just
    /// past them, 0, negatives and non-finite values are refused with one
    /// wording that names the option.
    #[test]
    fn one_check_at_the_domains_ends() {
        for x in [1e-100, 1e100, 1., 42.] {
            assert_eq!(checked("--period", "period", x), Ok(x));
            assert_eq!(Given::Frequency(x).period(), Ok(1. / x));
        }
        for x in [0., -1., 1e-101, 1e101, 1e200, f64::NAN, f64::INFINITY] {
            let e = Given::Frequency(x).period().unwrap_err();
            assert!(e.starts_with("--frequency ") && e.ends_with(MUST), "{e}");
            assert!(e.contains(": the frequency must be positive"), "{e}");
        }
        assert_eq!(
            Given::Period(0.).period().unwrap_err(),
            "--period 0: the period must be positive, from 1e-100 to 1e100"
        );
        assert_eq!(reciprocal(0., true), Ok(0.));
        assert_eq!(reciprocal(4., true), Ok(0.25));
        assert_eq!(reciprocal(0., false), Err(MUST));
        assert!(reciprocal(-4., true)
            .unwrap_err()
            .starts_with("must be 0 (none)"));
    }
}

//! The jm error codes: one Rust type, one-to-one with the C `enum jmErrorCodes`.
//!
//! Every value of the legacy enumeration (memo Appendix B) is a variant
//! here, with the same number ([`Error::code`]) and the same `jmStrError` text
//! ([`Error::message`], also the `Display` text). This module is the only place
//! the numbers and messages are written down: the C layer, the printers and the
//! tests read them from here.
//!
//! The prefixes follow the original: `C…` codes come from the plain generator
//! (`jmCalcTrajectory`), `P…` from Posicast (`jmPosicastTrajectory`), `E…` from
//! evaluation, `F…` from freeing, `H…` from `jmHeadTrajectory`, `A…` from
//! allocation.
//!
//! [`Error::NoError`] exists so that the type covers the whole C enumeration
//! (`Error::from_code(0)`); the Rust API never returns it inside an `Err`.
//!
//! Layer 1 (the model): imports nothing from the crate.

/// Which entry point an error belongs to: the plain generator (`jmc…` codes) or
/// Posicast (`jmp…` codes).
///
/// The two share their checks; only the numbers differ.
///
/// ```
/// use jm_core::{Error, Family};
/// assert_eq!(Family::Calc.neg_dt(), Error::CNegDtError);
/// assert_eq!(Family::Posicast.neg_dt(), Error::PNegDtError);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Family {
    /// `jmCalcTrajectory`: codes `jmc…`.
    Calc,
    /// `jmPosicastTrajectory`: codes `jmp…`.
    Posicast,
}

macro_rules! family_codes {
    ($($(#[$doc:meta])* $name:ident => $calc:ident, $posi:ident;)*) => {
        impl Family {
            $(
                $(#[$doc])*
                ///
                /// ```
                #[doc = concat!("let (c, p) = (jm_core::Family::Calc.", stringify!($name), "(), jm_core::Family::Posicast.", stringify!($name), "());")]
                /// assert!(c.c_name().starts_with("jmc") && p.c_name().starts_with("jmp"));
                /// assert_eq!(c.message(), p.message());
                /// ```
                #[must_use]
                pub const fn $name(self) -> Error {
                    match self {
                        Family::Calc => Error::$calc,
                        Family::Posicast => Error::$posi,
                    }
                }
            )*
        }
    };
}

family_codes! {
    /// nAxes outside 1..=6.
    n_axes => CNAxesError, PNAxesError;
    /// `dt <= 0` (or not finite).
    neg_dt => CNegDtError, PNegDtError;
    /// A specified time that is not a positive whole multiple of dt.
    bad_t => CBadTError, PBadTError;
    /// `v_max <= 0` (or not finite).
    neg_vmax => CNegVmaxError, PNegVmaxError;
    /// `a_max <= 0` (or not finite).
    neg_amax => CNegAmaxError, PNegAmaxError;
    /// `|v0| > v_max` (or v0 not finite).
    v0_big => CV0BigError, PV0BigError;
    /// `|vf| > v_max` (or vf not finite).
    vf_big => CVfBigError, PVfBigError;
    /// `|af| > a_max` (`>=` for TylerC), or af not finite.
    af_big => CAfBigError, PAfBigError;
    /// The search's doubling reached 2^30.
    k_big => CKbigFailure, PKbigFailure;
    /// The search needed more than 30 trials.
    big_k_total => CBigKtotalError, PBigKtotalError;
    /// Unrecognised mode with one axis.
    unrec_mode1 => CUnrecMode1Error, PUnrecMode1Error;
    /// Unrecognised mode with several axes.
    unrec_mode2 => CUnrecMode2Error, PUnrecMode2Error;
    /// The P array could not be allocated.
    p_aloc => CPAlocError, PPAlocError;
    /// The V array could not be allocated.
    v_aloc => CVAlocError, PVAlocError;
    /// The A array could not be allocated.
    a_aloc => CAAlocError, PAAlocError;
    /// The trajectory struct could not be allocated.
    ts_aloc => CTSAlocError, PTSAlocError;
}

macro_rules! error_codes {
    ($($(#[$doc:meta])* $variant:ident = $code:literal, $c:literal, $msg:literal;)*) => {
        /// A jm status: the C `enum jmErrorCodes`, one variant per value.
        ///
        /// ```
        /// use jm_core::Error;
        /// assert_eq!(Error::Failed.code(), 1);
        /// assert_eq!(Error::Failed.to_string(), "Specified trajectory is not feasible");
        /// assert_eq!(Error::from_code(48), Some(Error::AUnrecModeError));
        /// ```
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, thiserror::Error)]
        #[repr(i32)]
        #[non_exhaustive]
        pub enum Error {
            $(
                $(#[$doc])*
                #[doc = concat!("\n\nC name `", $c, "` = ", stringify!($code), ": \"", $msg, "\".")]
                #[error($msg)]
                $variant = $code,
            )*
        }

        impl Error {
            /// Every code, in numeric order (`ALL[i].code() == i`).
            ///
            /// ```
            /// assert_eq!(jm_core::Error::ALL.len(), 49);
            /// ```
            pub const ALL: &'static [Error] = &[$(Error::$variant),*];

            /// The exact `jmStrError` text.
            ///
            /// ```
            /// assert_eq!(jm_core::Error::CNegDtError.message(), "dt is less than zero");
            /// ```
            #[must_use]
            pub const fn message(self) -> &'static str {
                match self { $(Error::$variant => $msg,)* }
            }

            /// The C enumerator's name, e.g. `"jmcV0BigError"`.
            ///
            /// ```
            /// assert_eq!(jm_core::Error::PNegP0Error.c_name(), "jmpNegP0Error");
            /// ```
            #[must_use]
            pub const fn c_name(self) -> &'static str {
                match self { $(Error::$variant => $c,)* }
            }
        }
    };
}

error_codes! {
    /// Success (never inside an `Err` from the Rust API).
    NoError = 0, "jmNoError", "Normal successful return";
    /// The trajectory cannot be done: infeasible at the specified time, or the
    /// velocity limit would be passed. Also for non-finite positions or `tf`.
    Failed = 1, "jmFailed", "Specified trajectory is not feasible";
    /// `jmAlocTrajectory` could not allocate the struct.
    APSAlocError = 2, "jmaPSAlocError", "jmAlocTrajectory failed";
    /// The A array could not be allocated.
    CAAlocError = 3, "jmcAAlocError", "malloc error allocating A array";
    /// `|af| > a_max` (`>=` for TylerC).
    CAfBigError = 4, "jmcAfBigError", "Final acceleration is greater than Amax";
    /// The specified time is not a positive whole multiple of dt.
    CBadTError = 5, "jmcBadTError", "Time is not an integral multiple of dt";
    /// The profile (`funct`) is not one of the five.
    CFunctEnumError = 6, "jmcFunctEnumError", "Unrecognized function (e.g. not jmTylerB)";
    /// The phase-space point fell in no region (should not happen).
    CImpossError = 7, "jmcImpossError", "Phase-space mapping error";
    /// nAxes outside 1..=6.
    CNAxesError = 8, "jmcNAxesError", "Number of axes incorrect";
    /// `a_max <= 0`.
    CNegAmaxError = 9, "jmcNegAmaxError", "Amax is less than zero";
    /// `dt <= 0`.
    CNegDtError = 10, "jmcNegDtError", "dt is less than zero";
    /// `v_max <= 0`.
    CNegVmaxError = 11, "jmcNegVmaxError", "Vmax is less than zero";
    /// The P array could not be allocated.
    CPAlocError = 12, "jmcPAlocError", "malloc error allocating P array";
    /// The trajectory struct could not be allocated.
    CTSAlocError = 13, "jmcTSAlocError", "jmAlocTrajectory failed";
    /// Unrecognised profile inside the sampler (unreachable in this port).
    CUnrecFunctError = 14, "jmcUnrecFunctError", "Unrecognized function (e.g. not jmTylerB)";
    /// Unrecognised mode with one axis.
    CUnrecMode1Error = 15, "jmcUnrecMode1Error", "Unrecognized jmMode value (e.g. not jmFastest)";
    /// Unrecognised mode with several axes.
    CUnrecMode2Error = 16, "jmcUnrecMode2Error", "Unrecognized jmMode value (e.g. not jmFastest)";
    /// `|v0| > v_max`.
    CV0BigError = 17, "jmcV0BigError", "Initial velocity is greater than Vmax";
    /// The V array could not be allocated.
    CVAlocError = 18, "jmcVAlocError", "malloc error allocating V array";
    /// `|vf| > v_max`.
    CVfBigError = 19, "jmcVfBigError", "Final velocity is greater than Vmax";
    /// The table pointers are NULL or the table is empty.
    EPNullError = 20, "jmePNullError", "Null trajectory";
    /// The trajectory pointer is NULL.
    ETSNullError = 21, "jmeTSNullError", "Null trajectory Object";
    /// nAxes in a trajectory struct is outside 1..=6 (also: an axis index
    /// that the trajectory does not have).
    FNAxesError = 22, "jmfNAxesError", "unreasonable nAxes in private struct";
    /// `jmFreeTrajectory` was given NULL.
    FTSNullError = 23, "jmfTSNullError", "private struct is NULL";
    /// `jmHeadTrajectory` was given NULL.
    HTSNullError = 24, "jmhTSNullError", "private struct is NULL";
    /// The A array could not be allocated (Posicast).
    PAAlocError = 25, "jmpAAlocError", "malloc error allocating A array";
    /// `|af| > a_max` (Posicast).
    PAfBigError = 26, "jmpAfBigError", "Final acceleration is greater than Amax";
    /// The specified time is not a positive whole multiple of dt (Posicast).
    PBadTError = 27, "jmpBadTError", "Time is not an integral multiple of dt";
    /// Evaluation failed: a time that is not finite.
    PEvalError = 28, "jmpEvalError", "jmEvalTrajectory failed";
    /// nAxes outside 1..=6 (Posicast).
    PNAxesError = 29, "jmpNAxesError", "Number of axes incorrect";
    /// `a_max <= 0` (Posicast).
    PNegAmaxError = 30, "jmpNegAmaxError", "Amax is less than zero";
    /// `dt <= 0` (Posicast).
    PNegDtError = 31, "jmpNegDtError", "dt is less than zero";
    /// `P < 0` or not finite.
    PNegP0Error = 32, "jmpNegP0Error", "Period is less than zero";
    /// `v_max <= 0` (Posicast).
    PNegVmaxError = 33, "jmpNegVmaxError", "Vmax is less than zero";
    /// `zeta < 0` or not finite.
    PNegZetaError = 34, "jmpNegZetaError", "Damping factor is less than zero";
    /// The P array could not be allocated (Posicast).
    PPAlocError = 35, "jmpPAlocError", "malloc error allocating P array";
    /// The trajectory struct could not be allocated (Posicast).
    PTSAlocError = 36, "jmpTSAlocError", "jmAlocTrajectory failed";
    /// Unrecognised mode with one axis (Posicast).
    PUnrecMode1Error = 37, "jmpUnrecMode1Error", "Unrecognized jmMode value (e.g. not jmFastest)";
    /// Unrecognised mode with several axes (Posicast).
    PUnrecMode2Error = 38, "jmpUnrecMode2Error", "Unrecognized jmMode value (e.g. not jmFastest)";
    /// Unrecognised shaper: an unknown id or mode count given to `jmShapedTrajectory` (`jmShaper.h`).
    PUnrecShapeError = 39, "jmpUnrecShapeError", "Unrecognized shape";
    /// `|v0| > v_max` (Posicast).
    PV0BigError = 40, "jmpV0BigError", "Initial velocity is greater than Vmax";
    /// The V array could not be allocated (Posicast).
    PVAlocError = 41, "jmpVAlocError", "malloc error allocating V array";
    /// `|vf| > v_max` (Posicast).
    PVfBigError = 42, "jmpVfBigError", "Final velocity is greater than Vmax";
    /// The search's doubling reached 2^30.
    CKbigFailure = 43, "jmcKbigFailure", "k_trial reached 2**30";
    /// `tf == 0`, `af != 0` and the profile is not TylerC.
    CAfNonzeroError = 44, "jmcAfNonzeroError", "Nonzero final acceleration requires jmTylerC";
    /// The search needed more than 30 trials (T/dt above about 2^15).
    CBigKtotalError = 45, "jmcBigKtotalError", "k_total reached 30";
    /// The search's doubling reached 2^30 (Posicast).
    PKbigFailure = 46, "jmpKbigFailure", "k_trial reached 2**30";
    /// The search needed more than 30 trials (Posicast).
    PBigKtotalError = 47, "jmpBigKtotalError", "k_total reached 30";
    /// `jmAlocTrajectory` was given a mode other than jmAlocAndInit/jmInitOnly.
    AUnrecModeError = 48, "jmaUnrecModeError", "Unrecognized mode value (e.g. not jmInitOnly)";
}

impl Error {
    /// The C value of this code (`enum jmErrorCodes`).
    ///
    /// ```
    /// assert_eq!(jm_core::Error::AUnrecModeError.code(), 48);
    /// ```
    #[must_use]
    pub const fn code(self) -> i32 {
        self as i32
    }

    /// The code with C value `code`, if there is one.
    ///
    /// ```
    /// assert_eq!(jm_core::Error::from_code(1), Some(jm_core::Error::Failed));
    /// assert_eq!(jm_core::Error::from_code(49), None);
    /// ```
    #[must_use]
    pub fn from_code(code: i32) -> Option<Error> {
        usize::try_from(code)
            .ok()
            .and_then(|i| Error::ALL.get(i).copied())
    }

    /// The `jmStrError` text for any number: the message of a known code, or
    /// `unrecognized error number N`.
    ///
    /// ```
    /// assert_eq!(jm_core::Error::describe(0), "Normal successful return");
    /// assert_eq!(jm_core::Error::describe(-3), "unrecognized error number -3");
    /// ```
    #[must_use]
    pub fn describe(code: i32) -> std::borrow::Cow<'static, str> {
        match Error::from_code(code) {
            Some(e) => e.message().into(),
            None => format!("unrecognized error number {code}").into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_dense_and_in_legacy_order() {
        assert_eq!(Error::ALL.len(), 49);
        for (i, e) in Error::ALL.iter().enumerate() {
            assert_eq!(e.code() as usize, i, "{e:?}");
            assert_eq!(Error::from_code(i as i32), Some(*e));
        }
        assert_eq!(Error::from_code(-1), None);
        // Spot checks against the memo's Appendix B order.
        assert_eq!(Error::CV0BigError.code(), 17);
        assert_eq!(Error::PV0BigError.code(), 40);
        assert_eq!(Error::PNegP0Error.code(), 32);
        assert_eq!(Error::CKbigFailure.code(), 43);
    }

    #[test]
    fn c_names_match_variant_names() {
        for e in Error::ALL {
            let rust = format!("{e:?}");
            let c = e.c_name();
            let expect = if rust.starts_with(|c: char| c.is_ascii_uppercase())
                && rust.len() > 1
                && matches!(&rust[..1], "A" | "C" | "P" | "E" | "F" | "H")
                && rust.as_bytes()[1].is_ascii_uppercase()
            {
                format!("jm{}{}", rust[..1].to_ascii_lowercase(), &rust[1..])
            } else {
                format!("jm{rust}")
            };
            assert_eq!(c, expect);
        }
    }

    #[test]
    fn family_maps_each_check_to_its_prefix() {
        for f in [Family::Calc, Family::Posicast] {
            let p = if f == Family::Calc { "jmc" } else { "jmp" };
            for e in [
                f.n_axes(),
                f.neg_dt(),
                f.bad_t(),
                f.neg_vmax(),
                f.neg_amax(),
                f.v0_big(),
                f.vf_big(),
                f.af_big(),
                f.k_big(),
                f.big_k_total(),
                f.unrec_mode1(),
                f.unrec_mode2(),
                f.p_aloc(),
                f.v_aloc(),
                f.a_aloc(),
                f.ts_aloc(),
            ] {
                assert!(e.c_name().starts_with(p), "{e:?}");
            }
        }
    }
}

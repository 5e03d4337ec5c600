//! What went wrong: [`Error`], which says which input is wrong, on which
//! axis, and what it was; and the C codes, [`Code`] (the 49 legacy ones and
//! the online planner's three), which C callers (and the Python and
//! command-line parity fields) see.
//!
//! The Rust API returns [`Error`]: a [`kind`](Error::kind), the
//! [`axis`](Error::axis) it concerns, the [`field`](Error::field) (the
//! input's name, `"v_max"`, `"dt"`, …) and its [`value`](Error::value).
//! Its `Display` names them: `axis 0: v_max must be positive and finite,
//! got 0`. What it is does not depend on the entry point the request would
//! be in C, nor on whether an axis carries Posicast parameters.
//!
//! The legacy codes (the C `enum jmErrorCodes`, memo Appendix B) are data
//! here: each [`Code`] has its number, its C name and its exact `jmStrError`
//! text, written down only in this module. [`Error::code`] gives the code an
//! entry point ([`Entry`]) returns for an error, so that the C layer, the
//! Python package and the command line keep exact parity with the 1999
//! library. The codes no Rust input can cause (a NULL pointer, an
//! allocation only the C layer makes, an enum argument out of range,
//! `jmNoError`) come from the C layer alone.
//!
//! The prefixes follow the original: `C…` codes come from the plain generator
//! (`jmCalcTrajectory`), `P…` from Posicast (`jmPosicastTrajectory`), `E…` from
//! evaluation, `F…` from freeing, `H…` from `jmHeadTrajectory`, `A…` from
//! allocation; the codes after the legacy ones, `O…`, from the online
//! planner's C functions (`jmOnline.h`).
//!
//! Layer 1 (the model): imports nothing from the crate.

use std::fmt;

/// Which legacy code family a check reports in: the plain generator's
/// (`jmc…` codes) or Posicast's (`jmp…` codes).
///
/// The two share their checks; only the numbers differ.
///
/// ```
/// use jm_core::{Code, Family};
/// assert_eq!(Family::Calc.neg_dt(), Code::CNegDtError);
/// assert_eq!(Family::Posicast.neg_dt(), Code::PNegDtError);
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
                pub const fn $name(self) -> Code {
                    match self {
                        Family::Calc => Code::$calc,
                        Family::Posicast => Code::$posi,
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

macro_rules! legacy_codes {
    ($($(#[$doc:meta])* $variant:ident = $code:literal, $c:literal, $msg:literal;)*) => {
        /// A jm status: the C `enum jmErrorCodes`, one variant per value,
        /// with its number, C name and `jmStrError` text: the 49 legacy
        /// codes (0 to 48, memo Appendix B) and, after them, the online
        /// planner's (49 to 51).
        ///
        /// ```
        /// use jm_core::Code;
        /// assert_eq!(Code::Failed.number(), 1);
        /// assert_eq!(Code::Failed.to_string(), "Specified trajectory is not feasible");
        /// assert_eq!(Code::from_number(48), Some(Code::AUnrecModeError));
        /// ```
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[repr(i32)]
        #[non_exhaustive]
        pub enum Code {
            $(
                $(#[$doc])*
                #[doc = concat!("\n\nC name `", $c, "` = ", stringify!($code), ": \"", $msg, "\".")]
                $variant = $code,
            )*
        }

        impl Code {
            /// Every code, in numeric order (`ALL[i].number() == i`).
            ///
            /// ```
            /// assert_eq!(jm_core::Code::ALL.len(), 57);
            /// ```
            pub const ALL: &'static [Code] = &[$(Code::$variant),*];

            /// The exact `jmStrError` text.
            ///
            /// ```
            /// assert_eq!(jm_core::Code::CNegDtError.message(), "dt is less than zero");
            /// ```
            #[must_use]
            pub const fn message(self) -> &'static str {
                match self { $(Code::$variant => $msg,)* }
            }

            /// The C enumerator's name, e.g. `"jmcV0BigError"`.
            ///
            /// ```
            /// assert_eq!(jm_core::Code::PNegP0Error.c_name(), "jmpNegP0Error");
            /// ```
            #[must_use]
            pub const fn c_name(self) -> &'static str {
                match self { $(Code::$variant => $c,)* }
            }
        }
    };
}

legacy_codes! {
    /// Success.
    NoError = 0, "jmNoError", "Normal successful return";
    /// The trajectory cannot be done: infeasible at the specified time, or the
    /// velocity limit would be passed. Also for non-finite positions or `tf`,
    /// and any value outside the numeric domain.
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
    /// The P array could not be allocated (also: more segments than an
    /// `int` counts).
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
    /// The online planner's C handle is NULL (`jmOnline.h`): `jmOnlineNew`
    /// given no place for it, `jmOnlineUpdate` no planner, `jmOnlineFree`
    /// a NULL pointer or a NULL planner (as it leaves one it freed).
    /// (This and the next two follow the legacy codes: they are the
    /// online planner's own.)
    ONullError = 49, "jmoNullError", "online planner is NULL";
    /// A NULL array given to `jmOnlineNew` or `jmOnlineUpdate`.
    OArrayNullError = 50, "jmoArrayNullError", "Null array given to the online planner";
    /// `jmOnlineNew` could not allocate the planner.
    OAlocError = 51, "jmoAlocError", "malloc error allocating the online planner";
    /// A jerk limit on jmTylerA or jmTylerAC, whose jerk is unbounded
    /// (`jmLimitedTrajectory`; this and the next four are its own).
    LJerkProfileError = 52, "jmlJerkProfileError", "A jerk limit needs a smooth profile (not jmTylerA or jmTylerAC)";
    /// A jerk limit that is not positive and finite.
    LNegJmaxError = 53, "jmlNegJmaxError", "Jerk limit is not positive";
    /// Position limits not ordered (p_min <= p_max, not NaN), or a start or
    /// target outside them.
    LPosLimitsError = 54, "jmlPosLimitsError", "Position limits are invalid or exclude the start or target";
    /// No trajectory keeps the path within the position limits.
    LOutsideError = 55, "jmlOutsideError", "No trajectory stays within the position limits";
    /// A sync value that is none of `enum jmSync`'s.
    LSyncEnumError = 56, "jmlSyncEnumError", "Unrecognized sync mode (e.g. not jmSyncTime)";
}

impl Code {
    /// The C value of this code (`enum jmErrorCodes`).
    ///
    /// ```
    /// assert_eq!(jm_core::Code::AUnrecModeError.number(), 48);
    /// ```
    #[must_use]
    pub const fn number(self) -> i32 {
        self as i32
    }

    /// The code with C value `number`, if there is one.
    ///
    /// ```
    /// assert_eq!(jm_core::Code::from_number(1), Some(jm_core::Code::Failed));
    /// assert_eq!(jm_core::Code::from_number(51), Some(jm_core::Code::OAlocError));
    /// assert_eq!(jm_core::Code::from_number(57), None);
    /// ```
    #[must_use]
    pub fn from_number(number: i32) -> Option<Code> {
        usize::try_from(number)
            .ok()
            .and_then(|i| Code::ALL.get(i).copied())
    }

    /// The `jmStrError` text for any number: the message of a known code, or
    /// `unrecognized error number N`.
    ///
    /// ```
    /// assert_eq!(jm_core::Code::describe(0), "Normal successful return");
    /// assert_eq!(jm_core::Code::describe(-3), "unrecognized error number -3");
    /// ```
    #[must_use]
    pub fn describe(number: i32) -> std::borrow::Cow<'static, str> {
        match Code::from_number(number) {
            Some(e) => e.message().into(),
            None => format!("unrecognized error number {number}").into(),
        }
    }
}

impl fmt::Display for Code {
    /// The `jmStrError` text.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

/// The C entry point an error is reported through, which decides its
/// legacy code ([`Error::code`]).
///
/// A [`Generator`](crate::Generator) is [`Entry::Calc`]'s
/// `jmCalcTrajectory` unless an axis carries Posicast parameters (then
/// `jmPosicastTrajectory`, even with a period of 0) or a shaper (then
/// `jmShapedTrajectory`): [`Generator::entry`](crate::Generator::entry).
/// `jmHeadTrajectory`, `jmFreeTrajectory` and `jmAlocTrajectory` have no
/// entry here: every fault they report is the C layer's own (a NULL
/// pointer, a struct the caller filled in).
///
/// ```
/// use jm_core::{Entry, Family};
/// assert_eq!(Entry::Shaped.family(), Family::Posicast);
/// assert_eq!(Entry::Calc.family(), Family::Calc);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Entry {
    /// `jmCalcTrajectory`.
    Calc,
    /// `jmPosicastTrajectory`.
    Posicast,
    /// `jmShapedTrajectory` (`jmShaper.h`), whose codes are Posicast's.
    Shaped,
    /// `jmEvalTrajectory`.
    Eval,
}

impl Entry {
    /// The code family of the entry point's own checks: Posicast's for
    /// `jmPosicastTrajectory` and `jmShapedTrajectory`, else the plain
    /// generator's.
    ///
    /// ```
    /// assert_eq!(jm_core::Entry::Posicast.family(), jm_core::Family::Posicast);
    /// ```
    #[must_use]
    pub const fn family(self) -> Family {
        match self {
            Entry::Posicast | Entry::Shaped => Family::Posicast,
            Entry::Calc | Entry::Eval => Family::Calc,
        }
    }
}

/// What is wrong ([`Error::kind`]).
///
/// The kinds are the faults of the legacy codes a Rust input can cause,
/// one kind for each, made more precise where one code had several causes
/// (`jmFailed` is [`OutOfDomain`](ErrorKind::OutOfDomain) or
/// [`Infeasible`](ErrorKind::Infeasible)).
///
/// ```
/// use jm_core::{ErrorKind, Generator, Move, Profile};
/// let e = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.0, 0.2)).fastest().unwrap_err();
/// assert_eq!(e.kind(), ErrorKind::BadVMax);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The number of axes is not 1 to [`MAX_AXES`](crate::MAX_AXES) (memo E1, E21).
    NAxes,
    /// An axis index the generator or trajectory does not have.
    NoSuchAxis,
    /// `dt` is not positive and finite (E2, E22).
    BadDt,
    /// `v_max` is not positive and finite (E3, E23).
    BadVMax,
    /// `a_max` is not positive and finite (E4, E24).
    BadAMax,
    /// `|v0|` is above `v_max`, or `v0` is not a number (E5, E25).
    V0TooBig,
    /// `|vf|` is above `v_max`, or `vf` is not a number (E6, E26).
    VfTooBig,
    /// `|af|` is above `a_max` (for TylerC: not below it), or `af` is not a
    /// number (E7, E27).
    AfTooBig,
    /// `af` is not 0 while `tf` is 0, without TylerC (E8).
    AfNeedsTylerC,
    /// A Posicast period that is negative or not finite (E28).
    PosicastPeriod,
    /// A Posicast damping ratio that is negative or not finite (E29).
    PosicastDamping,
    /// A value outside the numeric domain ([`DOMAIN_MAX`](crate::problem::DOMAIN_MAX)),
    /// a position or `tf` that is not finite, or a shaper whose impulses
    /// leave the domain.
    OutOfDomain,
    /// A specified total time that is not a positive whole multiple of
    /// `dt` (E9, E30).
    BadTime,
    /// A table of more segments than the C struct's `int` counts.
    TooBig,
    /// No memory for a table column ([`Error::field`]: `"p"`, `"v"` or
    /// `"a"`; [`Error::value`]: its length).
    Alloc,
    /// No trajectory within the limits takes the time given (or the
    /// searched one): the move cannot be made then.
    Infeasible,
    /// The fastest-time search found no feasible time within its limit
    /// (the memo's `k_trial reached 2**30`).
    SearchLimit,
    /// The memo's literal search needed more than its 30 trials
    /// ([`SearchRule::Literal`](crate::search::SearchRule::Literal) only).
    TooManyTrials,
    /// The phase-space point fell in no region: an internal error, not
    /// expected.
    Impossible,
    /// A C profile number that is none of `enum jmFunct`'s.
    BadProfile,
    /// An evaluation time that is not finite.
    BadEvalTime,
    /// The motion at the evaluation time is beyond the range of a double
    /// (extrapolated too far).
    EvalOverflow,
    /// An axis that starts from a state ([`Move::initial_accel`](crate::Move::initial_accel))
    /// while it cancels a resonant mode: a one-shot plan shapes a move from
    /// rest; an online planner ([`crate::plan::Online`]) re-plans a shaped
    /// axis's inner move instead. (C: `jmFailed`; no C entry makes one.)
    StateWithCancel,
    /// A jerk limit on TylerA or TylerAC, whose acceleration steps: their
    /// jerk is unbounded ([`Move::jerk_limit`](crate::Move::jerk_limit)).
    JerkUnbounded,
    /// A jerk limit that is not positive and finite.
    BadJerkLimit,
    /// Position limits that are not ordered, `p_min <= p_max` (NaN is
    /// not; one side may be infinite), or a start or target outside them.
    BadPositionLimits,
    /// No plan can keep the path within the position limits
    /// ([`Move::position_limits`](crate::Move::position_limits)). Its
    /// [`Error::field`] says why: `"v0"`, the start's velocity carries the
    /// axis past a limit before the quickest stop can stop it; `"t_total"`,
    /// the plan of that given total time leaves the limits; `"pf"`, the
    /// moving target is outside them at the total time (the value is the
    /// target's position then; with [`Sync::None`](crate::Sync::None), a
    /// shorter axis's target, which it follows after its own end, outside
    /// them before the slowest axis ends); none, the search found no plan within
    /// its bounds (none of the growing steps up to 2^53 steps of `dt`, nor
    /// any of the 16384 steps past the fastest time).
    ///
    /// ```
    /// use jm_core::{ErrorKind, Generator, Move, Profile};
    /// // From 0.6 deg/s toward a target 1 deg away, TylerB needs 1.8 deg
    /// // to stop (0.6²/(2 × 0.1)): a limit at 1.2 cannot be kept.
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.6, 0.0).position_limits(-1.0, 1.2);
    /// let e = Generator::new(Profile::TylerB, 0.01).axis(m).fastest().unwrap_err();
    /// assert_eq!((e.kind(), e.axis(), e.field()), (ErrorKind::OutsidePositionLimits, Some(0), Some("v0")));
    /// assert!(e.to_string().starts_with("axis 0: the start's velocity v0 0.6 carries the path past"));
    /// ```
    OutsidePositionLimits,
}

/// The input an error is about (stored as a byte; [`Error::field`] gives
/// its name).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub(crate) enum Field {
    None,
    Dt,
    Tf,
    P0,
    V0,
    A0,
    Pf,
    Vf,
    Af,
    VMax,
    AMax,
    Period,
    Zeta,
    TTotal,
    T,
    Axes,
    Axis,
    Profile,
    P,
    V,
    A,
    Shaper,
    JMax,
}

impl Field {
    const fn name(self) -> Option<&'static str> {
        Some(match self {
            Field::None => return None,
            Field::Dt => "dt",
            Field::Tf => "tf",
            Field::P0 => "p0",
            Field::V0 => "v0",
            Field::A0 => "a0",
            Field::Pf => "pf",
            Field::Vf => "vf",
            Field::Af => "af",
            Field::VMax => "v_max",
            Field::AMax => "a_max",
            Field::Period => "period",
            Field::Zeta => "zeta",
            Field::TTotal => "t_total",
            Field::T => "t",
            Field::Axes => "axes",
            Field::Axis => "axis",
            Field::Profile => "profile",
            Field::P => "p",
            Field::V => "v",
            Field::A => "a",
            Field::Shaper => "shaper",
            Field::JMax => "j_max",
        })
    }
}

/// No axis named yet ([`Error::axis`] is `None`; [`Error::on_axis`] names
/// one).
const NO_AXIS: u32 = u32::MAX;
/// About no axis, for good (`dt`, `tf`, a total time, the axis count).
const GLOBAL: u32 = u32::MAX - 1;

/// A jm error: what is wrong ([`kind`](Error::kind)), on which axis
/// ([`axis`](Error::axis)), with which input ([`field`](Error::field)) and
/// its value ([`value`](Error::value)).
///
/// Its `Display` says so in one line:
///
/// ```
/// use jm_core::{Entry, ErrorKind, Generator, Move, Profile};
/// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.0, 0.2));
/// let e = g.fastest().unwrap_err();
/// assert_eq!(e.to_string(), "axis 0: v_max must be positive and finite, got 0");
/// assert_eq!((e.kind(), e.axis(), e.field(), e.value()), (ErrorKind::BadVMax, Some(0), Some("v_max"), Some(0.0)));
/// assert!(e.is_invalid_input());
/// // The code jmCalcTrajectory returns for it, and jmPosicastTrajectory:
/// assert_eq!(e.code(Entry::Calc).c_name(), "jmcNegVmaxError");
/// assert_eq!(e.code(Entry::Posicast).c_name(), "jmpNegVmaxError");
/// ```
///
/// Two errors are equal when every part is, the value bit for bit (so a
/// NaN value equals itself).
#[derive(Clone, Copy, thiserror::Error)]
#[non_exhaustive]
pub struct Error {
    value: f64,
    axis: u32,
    kind: ErrorKind,
    field: Field,
    has_value: bool,
    /// Met while the axis ran shaped (Posicast with a period above 0, or
    /// a shaper): its later faults (the time, the search, the columns)
    /// then have Posicast's codes, else the plain generator's, which the
    /// memo hands an unshaped axis to.
    shaped: bool,
}

impl Error {
    /// An error of `kind` about no particular axis or input.
    pub(crate) const fn new(kind: ErrorKind) -> Error {
        Error {
            value: 0.,
            axis: NO_AXIS,
            kind,
            field: Field::None,
            has_value: false,
            shaped: false,
        }
    }

    /// An error of `kind` about `field`, whose value is `value`.
    pub(crate) const fn of(kind: ErrorKind, field: Field, value: f64) -> Error {
        Error {
            value,
            field,
            has_value: true,
            ..Error::new(kind)
        }
    }

    /// No trajectory within the limits takes `t_total`
    /// ([`ErrorKind::Infeasible`]).
    pub(crate) const fn infeasible(t_total: f64) -> Error {
        Error::of(ErrorKind::Infeasible, Field::TTotal, t_total)
    }

    /// A C profile number `v` that is none of `enum jmFunct`'s
    /// ([`ErrorKind::BadProfile`]).
    pub(crate) const fn bad_profile(v: i32) -> Error {
        Error::of(ErrorKind::BadProfile, Field::Profile, v as f64).global()
    }

    /// The same error, about axis `axis` (kept if it names one already,
    /// or is about no axis: [`Error::global`]). Indices past `2^32 - 3`
    /// read as that.
    #[must_use]
    /// The same error, moved from axis 0 to axis `axis` (an error of a
    /// one-axis request made of axis `axis` of a larger one).
    pub(crate) const fn moved_from_axis_0(self, axis: usize) -> Error {
        if self.axis == 0 {
            Error {
                axis: NO_AXIS,
                ..self
            }
            .on_axis(axis)
        } else {
            self
        }
    }

    pub(crate) const fn on_axis(self, axis: usize) -> Error {
        if self.axis != NO_AXIS {
            return self;
        }
        let axis = if axis >= GLOBAL as usize {
            GLOBAL - 1
        } else {
            axis as u32
        };
        Error { axis, ..self }
    }

    /// The same error, about no axis however it is passed on (a fault of
    /// `dt`, `tf`, a total time or the axis count).
    #[must_use]
    pub(crate) const fn global(self) -> Error {
        Error {
            axis: GLOBAL,
            ..self
        }
    }

    /// The same error, met while its axis ran shaped (or not): what decides
    /// the family of a later fault's code.
    #[must_use]
    pub(crate) const fn when_shaped(self, shaped: bool) -> Error {
        Error { shaped, ..self }
    }

    /// What is wrong.
    ///
    /// ```
    /// use jm_core::{ErrorKind, Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert_eq!(g.with_duration(4.4).unwrap_err().kind(), ErrorKind::Infeasible);
    /// ```
    #[must_use]
    pub const fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The axis the error is about, if one (its index in the request).
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let ok = Move::new(0.0, 1.0, 0.67, 0.2);
    /// let bad = Move { a_max: -1.0, ..ok.clone() };
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(ok.clone()).axis(bad);
    /// assert_eq!(g.fastest().unwrap_err().axis(), Some(1));
    /// assert_eq!(Generator::new(Profile::TylerA, -0.1).axis(ok).fastest().unwrap_err().axis(), None);
    /// ```
    #[must_use]
    pub const fn axis(&self) -> Option<usize> {
        if self.axis >= GLOBAL {
            None
        } else {
            Some(self.axis as usize)
        }
    }

    /// The input the error is about, by the name the Rust API gives it:
    /// `"dt"`, `"tf"`, a [`Move`](crate::Move)'s `"p0"`, `"v0"`, `"pf"`,
    /// `"vf"`, `"af"`, `"v_max"`, `"a_max"`, its Posicast `"period"` and
    /// `"zeta"`, `"t_total"` (a total time), `"t"` (an evaluation time),
    /// `"axes"` (their number), `"axis"` (an index), `"profile"` (a C
    /// profile number), a column `"p"`, `"v"` or `"a"`, or `"shaper"`.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, f64::NAN, 0.67, 0.2));
    /// assert_eq!(g.fastest().unwrap_err().field(), Some("pf"));
    /// ```
    #[must_use]
    pub const fn field(&self) -> Option<&'static str> {
        self.field.name()
    }

    /// The value of the input ([`Error::field`]), where there is one.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert_eq!(g.with_duration(4.55).unwrap_err().value(), Some(4.55));
    /// ```
    #[must_use]
    pub const fn value(&self) -> Option<f64> {
        if self.has_value {
            Some(self.value)
        } else {
            None
        }
    }

    /// Whether an input is unusable: a number out of its range, a time
    /// that is not a whole multiple of `dt`, an axis count or index, a C
    /// profile number, an evaluation time that is not finite. The same
    /// request fails again; a different one may not.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.0).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert!(g.fastest().unwrap_err().is_invalid_input());
    /// ```
    #[must_use]
    pub const fn is_invalid_input(&self) -> bool {
        use ErrorKind as K;
        matches!(
            self.kind,
            K::NAxes
                | K::NoSuchAxis
                | K::BadDt
                | K::BadVMax
                | K::BadAMax
                | K::V0TooBig
                | K::VfTooBig
                | K::AfTooBig
                | K::AfNeedsTylerC
                | K::PosicastPeriod
                | K::PosicastDamping
                | K::OutOfDomain
                | K::BadTime
                | K::BadProfile
                | K::BadEvalTime
                | K::JerkUnbounded
                | K::BadJerkLimit
                | K::BadPositionLimits
        )
    }

    /// Whether no trajectory was found for usable inputs: none meets the
    /// limits in the time given ([`ErrorKind::Infeasible`]), or the search
    /// for the fastest time found none within its limits
    /// ([`ErrorKind::SearchLimit`], [`ErrorKind::TooManyTrials`]).
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert!(g.with_duration(4.4).unwrap_err().is_infeasible()); // the fastest is 4.5
    /// ```
    #[must_use]
    pub const fn is_infeasible(&self) -> bool {
        matches!(
            self.kind,
            ErrorKind::Infeasible | ErrorKind::SearchLimit | ErrorKind::TooManyTrials
        )
    }

    /// Whether the answer is too big to hold: a table of more segments
    /// than an `int` counts ([`ErrorKind::TooBig`]), a column the memory
    /// cannot hold ([`ErrorKind::Alloc`]), or a motion beyond the range of
    /// a double ([`ErrorKind::EvalOverflow`]).
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 1e-3).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert!(g.with_duration(1e7).unwrap_err().is_too_big()); // 1e10 segments
    /// ```
    #[must_use]
    pub const fn is_too_big(&self) -> bool {
        matches!(
            self.kind,
            ErrorKind::TooBig | ErrorKind::Alloc | ErrorKind::EvalOverflow
        )
    }

    /// Whether the error is an internal one ([`ErrorKind::Impossible`]),
    /// which no input should cause.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert!(!g.with_duration(4.4).unwrap_err().is_internal());
    /// ```
    #[must_use]
    pub const fn is_internal(&self) -> bool {
        matches!(self.kind, ErrorKind::Impossible)
    }

    /// The legacy code entry point `entry` returns for this error, exactly
    /// as the 1999 library does (C callers see it; the Python package and
    /// the command line show it).
    ///
    /// The checks of the entry point's own arguments have its family's
    /// code (`jmp…` for `jmPosicastTrajectory` and `jmShapedTrajectory`);
    /// an axis's later faults (its time, its search, its columns) have
    /// Posicast's codes where the axis runs shaped, and the plain
    /// generator's where it does not (the memo hands such an axis to
    /// `jmCalcTrajectory`); the final-acceleration rule, the profile and
    /// the phase-space mapping keep their `jmc` codes; evaluation has
    /// `jmpEvalError` and `jmfNAxesError`.
    ///
    /// ```
    /// use jm_core::{Code, Entry, Generator, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2);
    /// let plain = Generator::new(Profile::TylerA, 0.1).axis(m.clone()).axis(m.clone().posicast(1.0, 0.0));
    /// let e = plain.with_duration(4.55).unwrap_err(); // axis 0 is not shaped
    /// assert_eq!(e.code(Entry::Posicast), Code::CBadTError);
    /// let shaped = Generator::new(Profile::TylerA, 0.1).axis(m.clone().posicast(1.0, 0.0)).axis(m);
    /// assert_eq!(shaped.with_duration(4.55).unwrap_err().code(Entry::Posicast), Code::PBadTError);
    /// ```
    #[must_use]
    pub const fn code(&self, entry: Entry) -> Code {
        use ErrorKind as K;
        let own = entry.family();
        let late = match (entry, self.shaped) {
            (Entry::Posicast | Entry::Shaped, true) => Family::Posicast,
            _ => Family::Calc,
        };
        match self.kind {
            K::NAxes | K::NoSuchAxis => match entry {
                Entry::Eval => Code::FNAxesError,
                _ => own.n_axes(),
            },
            K::BadDt => own.neg_dt(),
            K::BadVMax => own.neg_vmax(),
            K::BadAMax => own.neg_amax(),
            K::V0TooBig => own.v0_big(),
            K::VfTooBig => own.vf_big(),
            K::AfTooBig => own.af_big(),
            K::AfNeedsTylerC => Code::CAfNonzeroError,
            K::PosicastPeriod => Code::PNegP0Error,
            K::PosicastDamping => Code::PNegZetaError,
            K::OutOfDomain | K::Infeasible | K::StateWithCancel => Code::Failed,
            K::BadTime => late.bad_t(),
            K::TooBig => late.p_aloc(),
            K::Alloc => match self.field {
                Field::V => late.v_aloc(),
                Field::A => late.a_aloc(),
                _ => late.p_aloc(),
            },
            K::SearchLimit => late.k_big(),
            K::TooManyTrials => late.big_k_total(),
            K::Impossible => Code::CImpossError,
            K::BadProfile => Code::CFunctEnumError,
            K::JerkUnbounded => Code::LJerkProfileError,
            K::BadJerkLimit => Code::LNegJmaxError,
            K::BadPositionLimits => Code::LPosLimitsError,
            K::OutsidePositionLimits => Code::LOutsideError,
            K::BadEvalTime | K::EvalOverflow => Code::PEvalError,
        }
    }

    /// What the value must be, for `Display` (after the field's name).
    fn rule(&self) -> &'static str {
        use ErrorKind as K;
        match self.kind {
            K::NAxes => "must be 1 to 6",
            K::BadDt | K::BadVMax | K::BadAMax => "must be positive and finite",
            K::V0TooBig | K::VfTooBig => "must not exceed v_max in magnitude",
            K::AfTooBig => "must not exceed a_max in magnitude (with TylerC: must be below it)",
            K::AfNeedsTylerC => "must be 0 when tf is 0, except with TylerC",
            K::PosicastPeriod | K::PosicastDamping => "must be 0 or positive, and finite",
            K::OutOfDomain => "must be 0 or of a magnitude from 1e-100 to 1e100",
            K::BadTime => "must be a positive whole multiple of dt",
            K::BadProfile => "must be one of jmFunct's 0 to 4",
            K::BadEvalTime => "must be finite",
            _ => "",
        }
    }
}

/// A number as the messages write it: `0`, `-1`, `0.68`, `1e300`, `NaN`,
/// `inf`.
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if a.is_finite() && a != 0. && !(1e-4..1e16).contains(&a) {
            write!(f, "{x:e}")
        } else {
            write!(f, "{x}")
        }
    }
}

impl fmt::Display for Error {
    /// One line: the axis, the input, what it must be and what it was.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let m = Move::new(0.0, 1e300, 0.67, 0.2);
    /// let e = Generator::new(Profile::TylerA, 0.1).axis(m).fastest().unwrap_err();
    /// assert_eq!(e.to_string(), "axis 0: pf must be 0 or of a magnitude from 1e-100 to 1e100, got 1e300");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ErrorKind as K;
        if let Some(i) = self.axis() {
            write!(f, "axis {i}: ")?;
        }
        let name = self.field().unwrap_or("");
        let got = Num(self.value);
        match self.kind {
            K::NAxes => write!(f, "the number of axes {}, got {got}", self.rule()),
            K::NoSuchAxis => f.write_str("no such axis"),
            K::TooBig if matches!(self.field, Field::A0 | Field::V0) => write!(
                f,
                "the lead-in from this state ({name} {got}) takes more than 2^53 steps of dt"
            ),
            K::TooBig if self.field == Field::Period => write!(
                f,
                "a shaper {got} long is more than 2^20 steps of dt for the online planner's history"
            ),
            K::TooBig => write!(
                f,
                "a total time of {got} is more segments of dt than a table can count (2147483647)"
            ),
            K::Alloc if self.field == Field::Period => write!(
                f,
                "no memory for the online planner's history of a shaper {got} long"
            ),
            K::Alloc => write!(
                f,
                "no memory for the table's {name} column of {got} segments"
            ),
            K::Infeasible if self.has_value => write!(
                f,
                "no trajectory within the limits takes a total time of {got}"
            ),
            K::Infeasible => f.write_str("no trajectory within the limits takes this time"),
            K::SearchLimit => f.write_str(
                "the fastest-time search found no feasible time within its limit (2^30 steps of dt)",
            ),
            K::TooManyTrials => {
                f.write_str("the memo's fastest-time search needed more than its 30 trials")
            }
            K::Impossible => {
                f.write_str("the phase-space point fell in no region (an internal error)")
            }
            K::EvalOverflow => write!(
                f,
                "the motion at t = {got} is beyond the range of a double"
            ),
            K::StateWithCancel => f.write_str(
                "an initial acceleration cannot be given to an axis that cancels a mode (plan it online)",
            ),
            K::JerkUnbounded => f.write_str(
                "a jerk limit needs a smooth profile (TylerB, TylerC, SvH3 or SvH4): TylerA's and TylerAC's acceleration steps, so their jerk is unbounded",
            ),
            K::BadJerkLimit => write!(f, "j_max must be positive and finite, got {got}"),
            K::BadPositionLimits if self.has_value => write!(
                f,
                "{name} {got} is outside the position limits"
            ),
            K::BadPositionLimits => {
                f.write_str("the position limits must be ordered, p_min <= p_max (not NaN)")
            }
            K::OutsidePositionLimits if self.field == Field::V0 => write!(
                f,
                "the start's velocity v0 {got} carries the path past a position limit before the quickest stop (braking within the profile's mean acceleration and the jerk limit) can stop it"
            ),
            K::OutsidePositionLimits if self.field == Field::TTotal => write!(
                f,
                "the trajectory of total time {got} leaves the position limits"
            ),
            K::OutsidePositionLimits if self.field == Field::Pf => write!(
                f,
                "the moving target is outside the position limits at the total time, at {got}"
            ),
            K::OutsidePositionLimits => f.write_str(
                "no trajectory the search tried (growing steps of dt past the fastest time, and each of the first 16384) keeps the path within the position limits",
            ),
            K::OutOfDomain if self.field == Field::Shaper => write!(
                f,
                "the shaper's impulse times and amplitudes {}, got {got}",
                self.rule()
            ),
            _ if self.has_value => write!(f, "{name} {}, got {got}", self.rule()),
            _ => write!(f, "{name} {}", self.rule()),
        }
    }
}

impl fmt::Debug for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Error")
            .field("kind", &self.kind)
            .field("axis", &self.axis())
            .field("field", &self.field())
            .field("value", &self.value())
            .finish()
    }
}

impl PartialEq for Error {
    fn eq(&self, other: &Error) -> bool {
        self.kind == other.kind
            && self.axis() == other.axis()
            && self.field == other.field
            && self.value().map(f64::to_bits) == other.value().map(f64::to_bits)
            && self.shaped == other.shaped
    }
}

impl Eq for Error {}

impl std::hash::Hash for Error {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        (self.kind, self.axis(), self.field, self.shaped).hash(h);
        self.value().map(f64::to_bits).hash(h);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_dense_and_in_legacy_order() {
        assert_eq!(Code::ALL.len(), 57);
        for (i, e) in Code::ALL.iter().enumerate() {
            assert_eq!(e.number() as usize, i, "{e:?}");
            assert_eq!(Code::from_number(i as i32), Some(*e));
        }
        assert_eq!(Code::from_number(-1), None);
        // Spot checks against the memo's Appendix B order.
        assert_eq!(Code::CV0BigError.number(), 17);
        assert_eq!(Code::PV0BigError.number(), 40);
        assert_eq!(Code::PNegP0Error.number(), 32);
        assert_eq!(Code::CKbigFailure.number(), 43);
        assert_eq!(Code::AUnrecModeError.number(), 48);
        // The online planner's, after the legacy ones.
        assert_eq!(Code::ONullError.number(), 49);
        assert_eq!(Code::OArrayNullError.number(), 50);
        assert_eq!(Code::OAlocError.number(), 51);
    }

    /// The legacy codes' C names and messages, byte for byte (memo
    /// Appendices A and B; the scan's `VO`/`PO` read with the digit 0).
    #[test]
    fn legacy_names_and_messages_are_the_memos() {
        let legacy: [(&str, &str); 49] = [
            ("jmNoError", "Normal successful return"),
            ("jmFailed", "Specified trajectory is not feasible"),
            ("jmaPSAlocError", "jmAlocTrajectory failed"),
            ("jmcAAlocError", "malloc error allocating A array"),
            ("jmcAfBigError", "Final acceleration is greater than Amax"),
            ("jmcBadTError", "Time is not an integral multiple of dt"),
            (
                "jmcFunctEnumError",
                "Unrecognized function (e.g. not jmTylerB)",
            ),
            ("jmcImpossError", "Phase-space mapping error"),
            ("jmcNAxesError", "Number of axes incorrect"),
            ("jmcNegAmaxError", "Amax is less than zero"),
            ("jmcNegDtError", "dt is less than zero"),
            ("jmcNegVmaxError", "Vmax is less than zero"),
            ("jmcPAlocError", "malloc error allocating P array"),
            ("jmcTSAlocError", "jmAlocTrajectory failed"),
            (
                "jmcUnrecFunctError",
                "Unrecognized function (e.g. not jmTylerB)",
            ),
            (
                "jmcUnrecMode1Error",
                "Unrecognized jmMode value (e.g. not jmFastest)",
            ),
            (
                "jmcUnrecMode2Error",
                "Unrecognized jmMode value (e.g. not jmFastest)",
            ),
            ("jmcV0BigError", "Initial velocity is greater than Vmax"),
            ("jmcVAlocError", "malloc error allocating V array"),
            ("jmcVfBigError", "Final velocity is greater than Vmax"),
            ("jmePNullError", "Null trajectory"),
            ("jmeTSNullError", "Null trajectory Object"),
            ("jmfNAxesError", "unreasonable nAxes in private struct"),
            ("jmfTSNullError", "private struct is NULL"),
            ("jmhTSNullError", "private struct is NULL"),
            ("jmpAAlocError", "malloc error allocating A array"),
            ("jmpAfBigError", "Final acceleration is greater than Amax"),
            ("jmpBadTError", "Time is not an integral multiple of dt"),
            ("jmpEvalError", "jmEvalTrajectory failed"),
            ("jmpNAxesError", "Number of axes incorrect"),
            ("jmpNegAmaxError", "Amax is less than zero"),
            ("jmpNegDtError", "dt is less than zero"),
            ("jmpNegP0Error", "Period is less than zero"),
            ("jmpNegVmaxError", "Vmax is less than zero"),
            ("jmpNegZetaError", "Damping factor is less than zero"),
            ("jmpPAlocError", "malloc error allocating P array"),
            ("jmpTSAlocError", "jmAlocTrajectory failed"),
            (
                "jmpUnrecMode1Error",
                "Unrecognized jmMode value (e.g. not jmFastest)",
            ),
            (
                "jmpUnrecMode2Error",
                "Unrecognized jmMode value (e.g. not jmFastest)",
            ),
            ("jmpUnrecShapeError", "Unrecognized shape"),
            ("jmpV0BigError", "Initial velocity is greater than Vmax"),
            ("jmpVAlocError", "malloc error allocating V array"),
            ("jmpVfBigError", "Final velocity is greater than Vmax"),
            ("jmcKbigFailure", "k_trial reached 2**30"),
            (
                "jmcAfNonzeroError",
                "Nonzero final acceleration requires jmTylerC",
            ),
            ("jmcBigKtotalError", "k_total reached 30"),
            ("jmpKbigFailure", "k_trial reached 2**30"),
            ("jmpBigKtotalError", "k_total reached 30"),
            (
                "jmaUnrecModeError",
                "Unrecognized mode value (e.g. not jmInitOnly)",
            ),
        ];
        for (i, (name, msg)) in legacy.iter().enumerate() {
            let c = Code::ALL[i];
            assert_eq!((c.c_name(), c.message()), (*name, *msg), "code {i}");
        }
        // Every message fits jmStrError's buffer (80 bytes, the NUL
        // included) whole, the new ones too.
        for c in Code::ALL {
            assert!(c.message().len() < 80, "{c:?}");
        }
    }

    #[test]
    fn c_names_match_variant_names() {
        for e in Code::ALL {
            let rust = format!("{e:?}");
            let c = e.c_name();
            let expect = if rust.starts_with(|c: char| c.is_ascii_uppercase())
                && rust.len() > 1
                && matches!(&rust[..1], "A" | "C" | "P" | "E" | "F" | "H" | "O" | "L")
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

    /// The codes no Rust input can cause are never an error's: a NULL
    /// pointer, an allocation only the C layer makes, an enum argument out
    /// of range, success, the unreachable profile code, and the shaper ids
    /// (a Rust shaper is a type).
    #[test]
    fn no_error_has_a_c_only_code() {
        let kinds = [
            ErrorKind::NAxes,
            ErrorKind::NoSuchAxis,
            ErrorKind::BadDt,
            ErrorKind::BadVMax,
            ErrorKind::BadAMax,
            ErrorKind::V0TooBig,
            ErrorKind::VfTooBig,
            ErrorKind::AfTooBig,
            ErrorKind::AfNeedsTylerC,
            ErrorKind::PosicastPeriod,
            ErrorKind::PosicastDamping,
            ErrorKind::OutOfDomain,
            ErrorKind::BadTime,
            ErrorKind::TooBig,
            ErrorKind::Alloc,
            ErrorKind::Infeasible,
            ErrorKind::SearchLimit,
            ErrorKind::TooManyTrials,
            ErrorKind::Impossible,
            ErrorKind::BadProfile,
            ErrorKind::BadEvalTime,
            ErrorKind::EvalOverflow,
            ErrorKind::StateWithCancel,
            ErrorKind::JerkUnbounded,
            ErrorKind::BadJerkLimit,
            ErrorKind::BadPositionLimits,
            ErrorKind::OutsidePositionLimits,
        ];
        let c_only = [
            Code::NoError,
            Code::APSAlocError,
            Code::CTSAlocError,
            Code::PTSAlocError,
            Code::CUnrecFunctError,
            Code::CUnrecMode1Error,
            Code::CUnrecMode2Error,
            Code::PUnrecMode1Error,
            Code::PUnrecMode2Error,
            Code::EPNullError,
            Code::ETSNullError,
            Code::FTSNullError,
            Code::HTSNullError,
            Code::PUnrecShapeError,
            Code::AUnrecModeError,
            Code::ONullError,
            Code::OArrayNullError,
            Code::OAlocError,
            Code::LSyncEnumError,
        ];
        let mut reached = std::collections::HashSet::new();
        for k in kinds {
            for field in [Field::None, Field::P, Field::V, Field::A] {
                for shaped in [false, true] {
                    let e = Error::of(k, field, 1.).when_shaped(shaped);
                    for entry in [Entry::Calc, Entry::Posicast, Entry::Shaped, Entry::Eval] {
                        let c = e.code(entry);
                        assert!(!c_only.contains(&c), "{e:?} {entry:?}: {c:?}");
                        reached.insert(c);
                    }
                }
            }
        }
        // Every other code is some error's.
        assert_eq!(reached.len() + c_only.len(), Code::ALL.len());
        // For jmCalcTrajectory whether an axis ran shaped does not matter:
        // no axis of it is.
        for k in kinds {
            let e = Error::new(k);
            assert_eq!(
                e.when_shaped(true).code(Entry::Calc),
                e.code(Entry::Calc),
                "{k:?}"
            );
        }
    }

    #[test]
    fn numbers_read_as_written() {
        let s = |x| Num(x).to_string();
        assert_eq!(s(0.), "0");
        assert_eq!(s(-1.), "-1");
        assert_eq!(s(0.68), "0.68");
        assert_eq!(s(4.55), "4.55");
        assert_eq!(s(1e300), "1e300");
        assert_eq!(s(-1e-170), "-1e-170");
        assert_eq!(s(1e7), "10000000");
        assert_eq!(s(f64::NAN), "NaN");
        assert_eq!(s(f64::NEG_INFINITY), "-inf");
    }

    /// An error is two words, so that a `Result<bool, Error>` (the
    /// search's trial) stays small.
    #[test]
    fn an_error_is_sixteen_bytes() {
        assert_eq!(std::mem::size_of::<Error>(), 16);
        assert_eq!(std::mem::size_of::<Result<bool, Error>>(), 16);
    }
}

#[cfg(test)]
mod display_tests {
    use super::*;

    /// Each message names the input and says what was wrong with it.
    #[test]
    fn every_kind_reads_as_a_sentence() {
        let cases = [
            (
                Error::of(ErrorKind::NAxes, Field::Axes, 7.).global(),
                "the number of axes must be 1 to 6, got 7",
            ),
            (
                Error::of(ErrorKind::NoSuchAxis, Field::Axis, 3.).on_axis(3),
                "axis 3: no such axis",
            ),
            (
                Error::of(ErrorKind::V0TooBig, Field::V0, 0.68).on_axis(1),
                "axis 1: v0 must not exceed v_max in magnitude, got 0.68",
            ),
            (
                Error::of(ErrorKind::AfNeedsTylerC, Field::Af, 0.01).on_axis(0),
                "axis 0: af must be 0 when tf is 0, except with TylerC, got 0.01",
            ),
            (
                Error::of(ErrorKind::PosicastPeriod, Field::Period, -1.).on_axis(0),
                "axis 0: period must be 0 or positive, and finite, got -1",
            ),
            (
                Error::of(ErrorKind::BadTime, Field::TTotal, 4.55).global(),
                "t_total must be a positive whole multiple of dt, got 4.55",
            ),
            (
                Error::of(ErrorKind::TooBig, Field::TTotal, 1e7).global(),
                "a total time of 10000000 is more segments of dt than a table can count (2147483647)",
            ),
            (
                Error::of(ErrorKind::TooBig, Field::A0, 1e90).on_axis(0),
                "axis 0: the lead-in from this state (a0 1e90) takes more than 2^53 steps of dt",
            ),
            (
                Error::of(ErrorKind::TooBig, Field::Period, 1e4).on_axis(1),
                "axis 1: a shaper 10000 long is more than 2^20 steps of dt for the online planner's history",
            ),
            (
                Error::of(ErrorKind::Alloc, Field::V, 1e8).on_axis(0),
                "axis 0: no memory for the table's v column of 100000000 segments",
            ),
            (
                Error::infeasible(4.4).on_axis(0),
                "axis 0: no trajectory within the limits takes a total time of 4.4",
            ),
            (
                Error::new(ErrorKind::SearchLimit).on_axis(0),
                "axis 0: the fastest-time search found no feasible time within its limit (2^30 steps of dt)",
            ),
            (
                Error::bad_profile(9),
                "profile must be one of jmFunct's 0 to 4, got 9",
            ),
            (
                Error::of(ErrorKind::EvalOverflow, Field::T, 1e300).on_axis(0),
                "axis 0: the motion at t = 1e300 is beyond the range of a double",
            ),
            (
                Error::of(ErrorKind::OutOfDomain, Field::Shaper, 1e120).on_axis(2),
                "axis 2: the shaper's impulse times and amplitudes must be 0 or of a magnitude from 1e-100 to 1e100, got 1e120",
            ),
        ];
        for (e, text) in cases {
            assert_eq!(e.to_string(), text, "{e:?}");
        }
    }

    /// A global error stays about no axis however it is passed on; an
    /// axis's error keeps the first axis named.
    #[test]
    fn the_axis_is_named_once() {
        let dt = Error::of(ErrorKind::BadDt, Field::Dt, 0.).global();
        assert_eq!(dt.on_axis(2).axis(), None);
        let e = Error::new(ErrorKind::Impossible).on_axis(1).on_axis(2);
        assert_eq!(e.axis(), Some(1));
        assert_eq!(
            Error::new(ErrorKind::Impossible).on_axis(usize::MAX).axis(),
            Some(GLOBAL as usize - 1)
        );
    }
}

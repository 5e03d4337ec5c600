//! The C layer's one panic boundary, and its NULL checks.
//!
//! Every exported function's body is one [`ffi_panic_boundary!`]: a panic
//! (which the safe core should never raise) is caught there and turned
//! into the function's documented failure value for its return type
//! ([`OnPanic`]), so no unwind ever crosses into C. The headers are
//! generated from the functions' signatures as written (cbindgen reads the
//! sources, not macro expansions), so the functions are not made by a
//! macro; the test `every_exported_function_runs_in_the_boundary` holds
//! every `extern "C" fn` to the boundary, and every function the headers
//! declare to one the test found.
//!
//! [`try_ref!`] and [`try_mut!`] turn a pointer argument into a reference
//! under the pointer contract (`ffi` module docs), returning the
//! function's code for NULL.

use super::types::Status;
use crate::Code;
use std::os::raw::{c_char, c_int};

/// What an exported function returns when its body panicked.
pub(crate) trait OnPanic {
    /// The failure value.
    fn on_panic() -> Self;
}

/// A jm status: `jmFailed`.
impl OnPanic for Status {
    fn on_panic() -> Self {
        Code::Failed.into()
    }
}

/// A count (`hirdlsTableLength`): 0, as for a NULL table.
impl OnPanic for c_int {
    fn on_panic() -> Self {
        0
    }
}

/// A duration (`hirdlsMotionDuration`): NaN, as for a NULL motion.
impl OnPanic for f64 {
    fn on_panic() -> Self {
        f64::NAN
    }
}

/// A static message (`jmVersion`, `hirdlsStrError`): the empty string,
/// never NULL.
impl OnPanic for *const c_char {
    fn on_panic() -> Self {
        c"".as_ptr()
    }
}

/// Nothing (the `…Free` functions).
impl OnPanic for () {
    fn on_panic() -> Self {}
}

/// Runs an exported function's body (statements, ending in its value; a
/// `return` returns from the body) and gives [`OnPanic::on_panic`] of the
/// body's type if it panicked.
///
/// ```text
/// pub unsafe extern "C" fn jmHeadTrajectory(pTS: *mut jmPS, ...) -> Status {
///     ffi_panic_boundary! {
///         let s = try_ref!(pTS, Code::HTSNullError);
///         ...
///         Status::OK
///     }
/// }
/// ```
macro_rules! ffi_panic_boundary {
    ($($body:tt)*) => {
        match ::std::panic::catch_unwind(::std::panic::AssertUnwindSafe(|| { $($body)* })) {
            Ok(value) => value,
            Err(_) => $crate::ffi::boundary::OnPanic::on_panic(),
        }
    };
}
pub(crate) use ffi_panic_boundary;

/// `&*ptr`, or a `return` of `code` (into the body's type) for NULL.
///
/// The pointer must satisfy the pointer contract (`ffi` module docs): NULL
/// or valid for reads for the whole call.
macro_rules! try_ref {
    ($ptr:expr, $code:expr) => {
        // SAFETY: NULL (refused here) or valid for reads for the call, per
        // the pointer contract.
        match unsafe { ($ptr).as_ref() } {
            Some(r) => r,
            None => return ($code).into(),
        }
    };
}
pub(crate) use try_ref;

/// `&mut *ptr`, or a `return` of `code` (into the body's type) for NULL.
///
/// The pointer must satisfy the pointer contract (`ffi` module docs): NULL
/// or valid for reads and writes for the whole call, and aliased by no
/// other argument the function uses meanwhile.
macro_rules! try_mut {
    ($ptr:expr, $code:expr) => {
        // SAFETY: NULL (refused here) or valid for reads and writes for the
        // call and not aliased, per the pointer contract.
        match unsafe { ($ptr).as_mut() } {
            Some(r) => r,
            None => return ($code).into(),
        }
    };
}
pub(crate) use try_mut;

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;
    use std::ffi::CStr;

    #[test]
    fn a_panic_gives_each_return_types_failure_value() {
        let failed = || -> Status {
            ffi_panic_boundary! { panic!("boom") }
        };
        assert_eq!(failed(), Status(1));
        assert_eq!(ffi_panic_boundary! { Status::OK }, Status(0));
        let count = || -> c_int {
            ffi_panic_boundary! { panic!("boom") }
        };
        assert_eq!(count(), 0);
        assert_eq!(ffi_panic_boundary! { 7 as c_int }, 7);
        let duration = || -> f64 {
            ffi_panic_boundary! { panic!("boom") }
        };
        assert!(duration().is_nan());
        let message = || -> *const c_char {
            ffi_panic_boundary! { panic!("boom") }
        };
        // SAFETY: on_panic gives a static NUL-terminated string.
        assert_eq!(unsafe { CStr::from_ptr(message()) }.to_bytes(), b"");
        let nothing = || -> () {
            ffi_panic_boundary! { panic!("boom") }
        };
        nothing();
    }

    #[test]
    fn null_checks_return_the_code_and_pass_the_rest() {
        fn head(p: *const i32) -> Status {
            ffi_panic_boundary! {
                let x = try_ref!(p, Code::HTSNullError);
                Status(*x)
            }
        }
        assert_eq!(head(std::ptr::null()), Status(Code::HTSNullError.number()));
        assert_eq!(head(&7), Status(7));
        fn bump(p: *mut i32) -> Status {
            ffi_panic_boundary! {
                let x = try_mut!(p, Code::FTSNullError);
                *x += 1;
                Status::OK
            }
        }
        let mut x = 1;
        assert_eq!(bump(&mut x), Status::OK);
        assert_eq!(x, 2);
        assert_eq!(
            bump(std::ptr::null_mut()),
            Status(Code::FTSNullError.number())
        );
    }

    /// The C functions the committed headers declare, by name.
    fn declared() -> BTreeSet<String> {
        let mut out = BTreeSet::new();
        for h in [
            include_str!("../../include/jmInclude.h"),
            include_str!("../../include/jmShaper.h"),
            include_str!("../../include/jmOnline.h"),
            include_str!("../../include/jmLimited.h"),
            include_str!("../../include/hirdls.h"),
        ] {
            // A declaration: code (not in a comment) with a `(` whose
            // name starts `jm` or `hirdls`, ending in `);` later.
            let mut in_comment = false;
            for line in h.lines() {
                let t = line.trim();
                if t.starts_with("/*") {
                    in_comment = !t.contains("*/");
                    continue;
                }
                if in_comment {
                    in_comment = !t.contains("*/");
                    continue;
                }
                if t.starts_with('#') || t.starts_with("typedef") || !t.contains('(') {
                    continue;
                }
                let before = &t[..t.find('(').unwrap()];
                let name = before
                    .rsplit(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .next()
                    .unwrap_or("");
                if name.starts_with("jm") || name.starts_with("hirdls") {
                    out.insert(name.to_string());
                }
            }
        }
        out
    }

    /// Every `extern "C" fn` in the C layer's sources starts its body with
    /// the boundary (the HIRDLS ones as `code(ffi_panic_boundary! …)`; a
    /// body that does not is a function whose panic would unwind into C),
    /// and they are exactly the functions the headers declare (so none is
    /// missed by this reading).
    #[test]
    fn every_exported_function_runs_in_the_boundary() {
        let mut found = BTreeSet::new();
        for (file, text) in [
            ("mod.rs", include_str!("mod.rs")),
            ("hirdls.rs", include_str!("hirdls.rs")),
            ("shaper.rs", include_str!("shaper.rs")),
            ("online.rs", include_str!("online.rs")),
            ("limited.rs", include_str!("limited.rs")),
        ] {
            let mut rest = text;
            while let Some(i) = rest.find("extern \"C\" fn ") {
                let after = &rest[i..];
                let name: String = after["extern \"C\" fn ".len()..]
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                let open = after.find("{\n").expect("a body");
                // The first line of code (after any `// SAFETY:` comment).
                let first = after[open + 2..]
                    .lines()
                    .map(str::trim_start)
                    .find(|l| !l.starts_with("//"))
                    .unwrap_or("");
                assert!(
                    first.starts_with("ffi_panic_boundary! {")
                        || first.starts_with("code(ffi_panic_boundary! {"),
                    "{file}: {name} does not start in ffi_panic_boundary!: {}",
                    &first[..first.len().min(60)]
                );
                assert!(found.insert(name.clone()), "{name} twice");
                rest = &after[open..];
            }
        }
        assert_eq!(
            found,
            declared(),
            "the functions found and the headers' declarations"
        );
    }
}

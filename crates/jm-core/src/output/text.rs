//! Text helpers shared by every writer of numbers and messages: C's
//! `%g` ([`fmt_g`], which `jmPrintTrajectory`'s layout, the demonstration,
//! the command line and the HIRDLS reports print numbers with) and the
//! quoting of a user's input in an error message.
//!
//! Layer 3 (the output): imports nothing.

/// Formats `x` like C's `printf("%.{prec}g", x)`.
///
/// ```
/// use jm_core::text::fmt_g;
/// assert_eq!(fmt_g(9.9, 6), "9.9");
/// assert_eq!(fmt_g(0.000404, 6), "0.000404");
/// assert_eq!(fmt_g(-4.04e-5, 6), "-4.04e-05");
/// assert_eq!(fmt_g(104.144423, 10), "104.144423");
/// assert_eq!(fmt_g(1e20, 6), "1e+20");
/// assert_eq!(fmt_g(0.0, 6), "0");
/// ```
#[must_use]
pub fn fmt_g(x: f64, prec: usize) -> String {
    if x.is_nan() {
        return if x.is_sign_negative() { "-nan" } else { "nan" }.into();
    }
    if x.is_infinite() {
        return if x < 0. { "-inf" } else { "inf" }.into();
    }
    let p = prec.max(1);
    let sci = format!("{:.*e}", p - 1, x);
    let (mant, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let trim = |s: &str| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if exp < -4 || exp >= p as i32 {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{}{:02}", trim(mant), sign, exp.unsigned_abs())
    } else {
        let decimals = (p as i32 - 1 - exp).max(0) as usize;
        trim(&format!("{x:.decimals$}"))
    }
}

/// The longest piece of a user's input an error message quotes, in
/// characters (for the command line's and the HIRDLS readers' messages).
///
/// ```
/// use jm_core::text::{shorten, MAX_QUOTE};
/// let at_most = "z".repeat(MAX_QUOTE);
/// assert_eq!(shorten(&at_most), at_most); // quoted whole
/// assert!(shorten(&"z".repeat(MAX_QUOTE + 1)).ends_with("(81 bytes)"));
/// ```
#[doc(hidden)]
pub const MAX_QUOTE: usize = 80;

/// `s` as an error message quotes it: whole up to [`MAX_QUOTE`] characters,
/// else its start, an ellipsis and its length (a 50 MB CSV field is not
/// echoed whole).
///
/// ```
/// use jm_core::text::shorten;
/// assert_eq!(shorten("x1"), "x1");
/// let long = "y".repeat(1000);
/// assert_eq!(shorten(&long), format!("{}... (1000 bytes)", "y".repeat(60)));
/// ```
#[must_use]
#[doc(hidden)]
pub fn shorten(s: &str) -> String {
    if s.chars().count() <= MAX_QUOTE {
        return s.to_string();
    }
    let head: String = s.chars().take(60).collect();
    format!("{head}... ({} bytes)", s.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmt_g_matches_c_printf() {
        // Expected strings are what glibc's printf("%g"/"%.10g") prints.
        let cases: &[(f64, usize, &str)] = &[
            (0.02, 6, "0.02"),
            (100000., 6, "100000"),
            (1000000., 6, "1e+06"),
            (0.0001, 6, "0.0001"),
            (0.00001, 6, "1e-05"),
            (-0.1, 10, "-0.1"),
            (2.0 / 3.0, 10, "0.6666666667"),
            (123456789012.0, 10, "1.23456789e+11"),
            (9.999999, 6, "10"),
            (-0.0, 6, "-0"),
        ];
        for &(x, p, s) in cases {
            assert_eq!(fmt_g(x, p), s, "{x} %.{p}g");
        }
    }
}

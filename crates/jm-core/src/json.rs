//! JSON output (feature "json"), always RFC 8259: numbers go through
//! [`num`], which refuses NaN and infinities (serde_json would write them as
//! `null`), and strings are escaped by serde_json. Large arrays stream
//! ([`Column`]). The command line and the Python package share it, so their
//! JSON is the same.
//!
//! Layer 5 (the tools): imports nothing from the crate; HIRDLS and the
//! command line write through it.

use serde::ser::{Error as _, SerializeSeq};
use serde_json::Value;
use std::io::Write;

/// A finite number as JSON; a non-finite one is an error naming `what`.
///
/// ```
/// assert_eq!(jm_core::json::num("x", 0.5), Ok(serde_json::json!(0.5)));
/// assert!(jm_core::json::num("x", f64::NAN).is_err());
/// ```
pub fn num(what: &str, x: f64) -> Result<Value, String> {
    serde_json::Number::from_f64(x)
        .map(Value::Number)
        .ok_or_else(|| format!("{what} is {x}: JSON has no such number"))
}

/// Writes `v` and a newline through a buffer.
///
/// ```
/// let mut out = Vec::new();
/// jm_core::json::write(&mut out, &serde_json::json!({"a": 1})).unwrap();
/// assert_eq!(out, b"{\"a\":1}\n");
/// ```
pub fn write(out: &mut impl Write, v: &impl serde::Serialize) -> Result<(), String> {
    let mut w = std::io::BufWriter::new(out);
    serde_json::to_writer(&mut w, v).map_err(|e| e.to_string())?;
    writeln!(w).map_err(|e| e.to_string())?;
    w.flush().map_err(|e| e.to_string())
}

/// A column of numbers serialized as a JSON array as it is written (no
/// copy); a non-finite value is an error.
///
/// ```
/// let s = serde_json::to_string(&jm_core::json::Column(&[1.0, 2.5])).unwrap();
/// assert_eq!(s, "[1.0,2.5]");
/// ```
pub struct Column<'a>(pub &'a [f64]);

/// A column and one value more at its end, as [`Column`] (a table's rows
/// and its end state).
///
/// ```
/// let s = serde_json::to_string(&jm_core::json::ColumnThen(&[1.0], 3.0)).unwrap();
/// assert_eq!(s, "[1.0,3.0]");
/// ```
pub struct ColumnThen<'a>(pub &'a [f64], pub f64);

impl serde::Serialize for ColumnThen<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        finite_seq(
            s,
            self.0.len() + 1,
            self.0.iter().chain(std::iter::once(&self.1)),
        )
    }
}

impl serde::Serialize for Column<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        finite_seq(s, self.0.len(), self.0.iter())
    }
}

/// A JSON array of `len` numbers, refusing any that is not finite.
fn finite_seq<'a, S: serde::Serializer>(
    s: S,
    len: usize,
    values: impl Iterator<Item = &'a f64>,
) -> Result<S::Ok, S::Error> {
    let mut seq = s.serialize_seq(Some(len))?;
    for &x in values {
        if !x.is_finite() {
            return Err(S::Error::custom(format!("a table value is {x}")));
        }
        seq.serialize_element(&x)?;
    }
    seq.end()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_numbers_are_errors() {
        assert_eq!(num("x", 1.5), Ok(serde_json::json!(1.5)));
        assert!(num("x", f64::NAN).unwrap_err().contains("x is NaN"));
        assert!(num("x", f64::INFINITY).is_err());
        let mut out = Vec::new();
        assert!(write(&mut out, &Column(&[1., f64::NAN])).is_err());
        let mut out = Vec::new();
        write(&mut out, &Column(&[1., -0.5])).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "[1.0,-0.5]\n");
    }
}

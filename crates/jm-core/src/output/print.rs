//! The `jmPrintTrajectory` dump (memo §2.2–2.3), to any
//! [`std::io::Write`].
//!
//! The memo's Figure 4 is lost, so the layout is this crate's, fixed by the
//! golden file `c-tests/expected/jmDemoProgramOut.txt`:
//!
//! ```text
//! jmPrintTrajectory: <label, at most 40 characters>
//! nAxes=2 n_T=495 dt=0.02 t_first=0
//! t1=… t2=… t3=…
//! axis j=0: slowest=1
//!   v0=… pf=… vf=… af=…
//!   x=… y=… a1=… v2=… a3=…
//! axis j=1: …
//!     j          t  P[0]  V[0]  A[0]  P[1] …
//!    -1      -0.02  …   (one step before the start, extrapolated)
//!     0          0  …   (the selected table rows)
//!   494       9.88  …   (always the last row, j = n_T - 1)
//!   495        9.9  …   (the end time, extrapolated)
//! ```
//!
//! Numbers are printed like C's `%.10g` (`%g` for times and header values).
//! Which rows is [`Rows`]: every row, every `n`th, or the first and the
//! last `n` (the memo's `k_rows` 0 or 1, `-n` and `n`: [`Rows::from_k_rows`]).
//!
//! Layer 3 (the output): uses [`crate::table`], [`crate::text`] and
//! [`crate::header`].

use crate::header::{AxisHeader, Header};
use crate::table::TableRef;
use crate::text::fmt_g;
use std::io::{self, Write};

/// Longest label printed, in characters (the memo's "up to 40 char").
///
/// ```
/// # use jm_core::{print::Rows, Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// let mut out = Vec::new();
/// t.print(&mut out, &"x".repeat(100), Rows::All)?;
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.contains(&"x".repeat(jm_core::print::MAX_LABEL)));
/// assert!(!text.contains(&"x".repeat(jm_core::print::MAX_LABEL + 1)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub const MAX_LABEL: usize = 40;

fn g(x: f64) -> String {
    fmt_g(x, 6)
}

/// Which rows of the table the dump prints (memo §2.2–2.3); the last row
/// (`j = n_T - 1`) is printed whichever this is.
///
/// ```
/// use jm_core::print::{selected_rows, Rows};
/// assert_eq!(selected_rows(5, Rows::All), vec![0, 1, 2, 3, 4]);
/// assert_eq!(selected_rows(7, Rows::Every(3)), vec![0, 3, 6]);
/// assert_eq!(selected_rows(8, Rows::Every(3)), vec![0, 3, 6, 7]);
/// assert_eq!(selected_rows(10, Rows::FirstAndLast(2)), vec![0, 1, 8, 9]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Rows {
    /// Every row.
    All,
    /// The rows `j` that are multiples of `n` (`Every(0)` and `Every(1)`:
    /// every row).
    Every(usize),
    /// The first `n` rows and the last `n`.
    FirstAndLast(usize),
}

impl Rows {
    /// The memo's `k_rows` (`jmPrintTrajectory`'s argument): 0 or 1 every
    /// row, a negative `k_rows` every `|k_rows|`th row (the memo's
    /// demonstration passes `-1/dt`, one row a second), a positive one the
    /// first and the last `k_rows` rows.
    ///
    /// ```
    /// use jm_core::print::Rows;
    /// assert_eq!(Rows::from_k_rows(0), Rows::All);
    /// assert_eq!(Rows::from_k_rows(1), Rows::All);
    /// assert_eq!(Rows::from_k_rows(-50), Rows::Every(50));
    /// assert_eq!(Rows::from_k_rows(3), Rows::FirstAndLast(3));
    /// assert_eq!(Rows::from_k_rows(i32::MIN), Rows::Every(1 << 31));
    /// ```
    #[must_use]
    pub fn from_k_rows(k_rows: i32) -> Rows {
        let k = k_rows.unsigned_abs() as usize;
        match k_rows {
            0 | 1 => Rows::All,
            ..0 => Rows::Every(k),
            _ => Rows::FirstAndLast(k),
        }
    }
}

/// Which rows `rows` selects out of `n` (memo §2.2–2.3), always with the
/// last.
///
/// ```
/// use jm_core::print::{selected_rows, Rows};
/// assert_eq!(selected_rows(5, Rows::from_k_rows(0)), vec![0, 1, 2, 3, 4]);
/// assert_eq!(selected_rows(7, Rows::from_k_rows(-3)), vec![0, 3, 6]);
/// assert_eq!(selected_rows(8, Rows::from_k_rows(-3)), vec![0, 3, 6, 7]);
/// assert_eq!(selected_rows(10, Rows::from_k_rows(2)), vec![0, 1, 8, 9]);
/// ```
#[must_use]
pub fn selected_rows(n: usize, rows: Rows) -> Vec<usize> {
    row_indices(n, rows).collect()
}

/// The rows of [`selected_rows`], one at a time (the dump streams them:
/// no list of `n` indices is built).
fn row_indices(n: usize, rows: Rows) -> impl Iterator<Item = usize> {
    // Every `every`th row, or (`ends`) the first and the last `k`.
    let (every, ends) = match rows {
        Rows::All => (1, None),
        Rows::Every(k) => (k.max(1), None),
        Rows::FirstAndLast(k) => (1, Some(k)),
    };
    let last = n.checked_sub(1);
    let keep = move |j: usize| match ends {
        None => j.is_multiple_of(every),
        Some(k) => j < k || j >= n.saturating_sub(k),
    };
    // The first-and-last case jumps the middle instead of testing every row.
    let head = ends.map_or(n, |k| k.min(n));
    let tail_start = ends.map_or(n, |k| n.saturating_sub(k).max(head));
    (0..head)
        .chain(tail_start..n)
        .filter(move |&j| keep(j))
        .chain(last.filter(move |&l| !keep(l)))
}

/// Truncates a label to [`MAX_LABEL`] characters.
fn label(s: &str) -> &str {
    s.char_indices().nth(MAX_LABEL).map_or(s, |(i, _)| &s[..i])
}

/// Writes the dump of a trajectory given as its header and axis views.
#[doc(hidden)]
pub fn write<W: Write>(
    w: &mut W,
    title: &str,
    h: &Header,
    axes: &[(AxisHeader, TableRef<'_>)],
    rows: Rows,
) -> io::Result<()> {
    writeln!(w, "jmPrintTrajectory: {}", label(title))?;
    writeln!(
        w,
        "nAxes={} n_T={} dt={} t_first={}",
        axes.len(),
        h.n_t,
        g(h.dt),
        g(h.t_first)
    )?;
    writeln!(w, "t1={} t2={} t3={}", g(h.t1), g(h.t2), g(h.t3))?;
    for (j, (a, _)) in axes.iter().enumerate() {
        writeln!(w, "axis j={j}: slowest={}", i32::from(a.slowest))?;
        writeln!(
            w,
            "  v0={} pf={} vf={} af={}",
            g(a.v0),
            g(a.pf),
            g(a.vf),
            g(a.af)
        )?;
        writeln!(
            w,
            "  x={} y={} a1={} v2={} a3={}",
            g(a.x),
            g(a.y),
            g(a.a1),
            g(a.v2),
            g(a.a3)
        )?;
    }
    write!(w, "{:>6} {:>10}", "j", "t")?;
    for j in 0..axes.len() {
        for c in ["P", "V", "A"] {
            write!(w, " {:>17}", format!("{c}[{j}]"))?;
        }
    }
    writeln!(w)?;
    let row = |w: &mut W, j: i64, t: f64, vals: &mut dyn Iterator<Item = (f64, f64, f64)>| {
        write!(w, "{j:>6} {:>10}", g(t))?;
        for (p, v, a) in vals {
            write!(
                w,
                " {:>17} {:>17} {:>17}",
                fmt_g(p, 10),
                fmt_g(v, 10),
                fmt_g(a, 10)
            )?;
        }
        writeln!(w)
    };
    let at = |t: f64| {
        axes.iter()
            .map(move |(_, tab)| tab.eval(t))
            .map(|s| (s.p, s.v, s.a))
    };
    let t0 = h.t_first;
    row(w, -1, t0 - h.dt, &mut at(t0 - h.dt))?;
    for j in row_indices(h.n_t, rows) {
        let t = t0 + j as f64 * h.dt;
        let mut entries = axes
            .iter()
            .filter_map(|(_, tab)| tab.entry(j))
            .map(|s| (s.p, s.v, s.a));
        row(w, j as i64, t, &mut entries)?;
    }
    let t_end = t0 + h.n_t as f64 * h.dt;
    row(w, h.n_t as i64, t_end, &mut at(t_end))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_positive_k_larger_than_table_prints_each_once() {
        assert_eq!(selected_rows(3, Rows::from_k_rows(5)), vec![0, 1, 2]);
        assert_eq!(selected_rows(4, Rows::from_k_rows(i32::MIN)), vec![0, 3]);
    }

    /// The streamed rows are that selection, written out plainly.
    #[test]
    fn rows_match_the_plain_selection() {
        let plain = |n: usize, k_rows: i32| {
            let k = k_rows.unsigned_abs() as usize;
            let mut v: Vec<usize> = (0..n)
                .filter(|&j| match k_rows {
                    0 | 1 => true,
                    k_rows if k_rows < 0 => j.is_multiple_of(k),
                    _ => j < k || j + k >= n,
                })
                .collect();
            if n > 0 && v.last() != Some(&(n - 1)) {
                v.push(n - 1);
            }
            v
        };
        for n in 0..40 {
            for k in -12..12 {
                let got: Vec<_> = row_indices(n, Rows::from_k_rows(k)).collect();
                assert_eq!(got, plain(n, k), "{n} {k}");
            }
            for k in [i32::MIN, i32::MAX] {
                let got: Vec<_> = row_indices(n, Rows::from_k_rows(k)).collect();
                assert_eq!(got, plain(n, k), "{n} {k}");
            }
        }
    }

    #[test]
    fn label_is_cut_at_forty_characters() {
        let long = "é".repeat(50);
        assert_eq!(label(&long).chars().count(), 40);
        assert_eq!(label("short"), "short");
    }
}

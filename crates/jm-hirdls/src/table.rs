//! HIRDLS scan tables (Ames 1998, "Normal Operation"): an initial mirror state
//! and entries `(dt, az, el, az_rate, el_rate)`, read from CSV.
//!
//! The CSV has the header `dt,az,el,az_rate,el_rate`; blank lines and lines
//! starting with `#` are skipped. Any malformed line is an error naming its
//! line, its column and the reason, and a table with an error is never
//! returned in part.

/// The mirror's state on both axes.
///
/// Angles and rates in the scan table's units (for example urad and
/// urad/s).
///
/// ```
/// let s = jm_hirdls::MirrorState { az: 1.0, ..Default::default() };
/// assert_eq!((s.az, s.el_rate), (1.0, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct MirrorState {
    /// Azimuth angle.
    pub az: f64,
    /// Elevation angle.
    pub el: f64,
    /// Azimuth rate (angle per second).
    pub az_rate: f64,
    /// Elevation rate (angle per second).
    pub el_rate: f64,
}

/// One scan-table entry: reach `(az, el)` with rates `(az_rate, el_rate)`
/// after `dt` (time units as the table's; `dt > 0`).
///
/// ```
/// let e = jm_hirdls::Entry { dt: 0.5, az: 10.0, el: -3.0, az_rate: 0.0, el_rate: 2.0 };
/// assert_eq!(e.state().el_rate, 2.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry {
    /// Time allowed to reach this state.
    pub dt: f64,
    /// Azimuth angle at the end.
    pub az: f64,
    /// Elevation angle at the end.
    pub el: f64,
    /// Azimuth rate at the end.
    pub az_rate: f64,
    /// Elevation rate at the end.
    pub el_rate: f64,
}

impl MirrorState {
    /// Every value finite (`prefix` starts the error's location).
    pub(crate) fn check(&self, prefix: &str) -> Result<(), super::InputError> {
        super::error::finite(
            prefix,
            &[
                ("az", self.az),
                ("el", self.el),
                ("az_rate", self.az_rate),
                ("el_rate", self.el_rate),
            ],
        )
    }
}

impl Entry {
    /// An entry: its interval `dt`, then the angles and rates it reaches
    /// (the CSV's column order).
    ///
    /// ```
    /// use jm_hirdls::{Entry, MirrorState, ScanTable};
    /// let t = ScanTable::new(MirrorState::default(), vec![Entry::new(1.0, 100.0, 0.0, 0.0, 0.0)])?;
    /// assert_eq!(t.entries()[0].az, 100.0);
    /// # Ok::<(), jm_hirdls::InputError>(())
    /// ```
    #[must_use]
    pub const fn new(dt: f64, az: f64, el: f64, az_rate: f64, el_rate: f64) -> Entry {
        Entry {
            dt,
            az,
            el,
            az_rate,
            el_rate,
        }
    }

    /// The mirror state this entry reaches.
    ///
    /// ```
    /// let e = jm_hirdls::Entry { dt: 1.0, az: 1.0, el: 2.0, az_rate: 3.0, el_rate: 4.0 };
    /// assert_eq!(e.state().el, 2.0);
    /// ```
    #[must_use]
    pub fn state(&self) -> MirrorState {
        MirrorState {
            az: self.az,
            el: self.el,
            az_rate: self.az_rate,
            el_rate: self.el_rate,
        }
    }
}

/// A scan table: the state before entry 1, and the entries in order.
///
/// ```
/// use jm_hirdls::{MirrorState, ScanTable};
/// let csv = "dt,az,el,az_rate,el_rate\n# a limb scan step\n1.0,10,0,0,0\n";
/// let t = ScanTable::from_csv(MirrorState::default(), csv)?;
/// assert_eq!(t.entries().len(), 1);
/// # Ok::<(), jm_hirdls::CsvError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ScanTable {
    initial: MirrorState,
    entries: Vec<Entry>,
}

/// Why a CSV line was refused.
///
/// ```
/// assert_eq!(jm_hirdls::CsvErrorKind::MissingField.to_string(), "missing field");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum CsvErrorKind {
    /// The first non-comment line is not `dt,az,el,az_rate,el_rate`.
    #[error("expected the header `dt,az,el,az_rate,el_rate`")]
    BadHeader,
    /// Fewer than five fields.
    #[error("missing field")]
    MissingField,
    /// More than five fields.
    #[error("extra field")]
    ExtraField,
    /// A field that is not a number.
    #[error("`{0}` is not a number")]
    NotANumber(String),
    /// NaN or an infinity.
    #[error("`{0}` is not finite")]
    NotFinite(String),
    /// A finite number outside the numeric domain (0, or a magnitude from
    /// 1e-100 to 1e100).
    #[error("`{0}` is outside the numeric domain (0, or a magnitude from 1e-100 to 1e100)")]
    OutOfDomain(String),
    /// `dt <= 0`.
    #[error("dt must be greater than zero, not {0}")]
    NonPositiveDt(String),
    /// No header at all.
    #[error("the table is empty (no header)")]
    Empty,
    /// The entries up to this line fill the memory there is (the line is
    /// the first that did not fit).
    #[error("the table has more entries than memory holds")]
    OutOfMemory,
    /// The initial state (not a line of the text) is unusable: its
    /// [`InputError`](super::InputError) (line and column are 0).
    #[error("{0}")]
    BadInitial(super::InputError),
}

/// A malformed scan-table line: where, and why. Lines and columns count
/// from 1; the column is that of the field's first character.
///
/// ```
/// use jm_hirdls::{MirrorState, ScanTable};
/// let e = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n1,2,x,4,5\n").unwrap_err();
/// assert_eq!((e.line, e.column), (2, 5));
/// assert_eq!(e.to_string(), "line 2, column 5: `x` is not a number");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("line {line}, column {column}: {kind}")]
pub struct CsvError {
    /// 1-based line number.
    pub line: usize,
    /// 1-based column of the offending field (or of the line's end).
    pub column: usize,
    /// The reason.
    pub kind: CsvErrorKind,
}

/// The header every scan table starts with.
///
/// ```
/// assert_eq!(jm_hirdls::CSV_HEADER.join(","), "dt,az,el,az_rate,el_rate");
/// ```
pub const CSV_HEADER: [&str; 5] = ["dt", "az", "el", "az_rate", "el_rate"];

/// The first six fields of a line as `(column, trimmed field)` pairs, and
/// how many of them there are (six meaning "more than five": a line of any
/// length takes no more memory than this).
fn fields(line: &str) -> ([(usize, &str); 6], usize) {
    let mut out = [(0, ""); 6];
    let mut start = 0;
    let mut n = 0;
    for (slot, piece) in out.iter_mut().zip(line.split(',')) {
        let lead = piece.len() - piece.trim_start().len();
        *slot = (start + lead + 1, piece.trim());
        start += piece.len() + 1;
        n += 1;
    }
    (out, n)
}

impl ScanTable {
    /// A table from its parts: every value finite and in the numeric domain
    /// (0, or a magnitude from 1e-100 to 1e100) and every `dt > 0`, else the
    /// error names the first that is not (entries count from 1).
    ///
    /// ```
    /// use jm_hirdls::{Entry, MirrorState, ScanTable};
    /// let t = ScanTable::new(MirrorState::default(), vec![]).unwrap();
    /// assert!(t.entries().is_empty());
    /// ```
    pub fn new(initial: MirrorState, entries: Vec<Entry>) -> Result<ScanTable, super::InputError> {
        initial.check("initial ")?;
        for (i, e) in entries.iter().enumerate() {
            let at = format!("entry {} ", i + 1);
            if !(e.dt > 0. && e.dt.is_finite()) {
                return Err(super::InputError::new(
                    format!("{at}dt"),
                    "must be positive and finite",
                ));
            }
            super::error::finite(&at, &[("dt", e.dt)])?;
            e.state().check(&at)?;
        }
        Ok(ScanTable { initial, entries })
    }

    /// A table from values already known to be usable (a safing plan's).
    pub(crate) fn trusted(initial: MirrorState, entries: Vec<Entry>) -> ScanTable {
        ScanTable { initial, entries }
    }

    /// Parses CSV text (see the module docs), all or nothing. The entries
    /// are held fallibly: a table larger than memory is
    /// [`CsvErrorKind::OutOfMemory`], never an abort.
    ///
    /// ```
    /// use jm_hirdls::{CsvErrorKind, MirrorState, ScanTable};
    /// let bad = "dt,az,el,az_rate,el_rate\n0,1,2,3,4\n";
    /// let e = ScanTable::from_csv(MirrorState::default(), bad).unwrap_err();
    /// assert_eq!(e.kind, CsvErrorKind::NonPositiveDt("0".into()));
    /// // The initial state is checked too (line and column 0: not a line).
    /// let nan = MirrorState { az: f64::NAN, ..Default::default() };
    /// let e = ScanTable::from_csv(nan, "dt,az,el,az_rate,el_rate\n").unwrap_err();
    /// assert_eq!(e.kind.to_string(), "initial az: must be finite");
    /// ```
    pub fn from_csv(initial: MirrorState, text: &str) -> Result<ScanTable, CsvError> {
        initial.check("initial ").map_err(|e| CsvError {
            line: 0,
            column: 0,
            kind: CsvErrorKind::BadInitial(e),
        })?;
        let mut entries = Vec::new();
        let mut header_seen = false;
        // A UTF-8 byte-order mark and old-Mac CR-only line ends are read as
        // a user would expect, not as a bad header.
        let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
        let cr_only = text.contains('\r') && !text.contains('\n');
        let lines = || -> Box<dyn Iterator<Item = &str>> {
            if cr_only {
                Box::new(text.split('\r'))
            } else {
                Box::new(text.lines())
            }
        };
        for (i, raw) in lines().enumerate() {
            let line = i + 1;
            let trimmed = raw.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            let (f, n) = fields(raw);
            let f = &f[..n];
            if !header_seen {
                if n != CSV_HEADER.len() || f.iter().zip(CSV_HEADER).any(|((_, s), h)| *s != h) {
                    return Err(CsvError {
                        line,
                        column: 1,
                        kind: CsvErrorKind::BadHeader,
                    });
                }
                header_seen = true;
                continue;
            }
            if f.len() < 5 {
                return Err(CsvError {
                    line,
                    column: raw.len() + 1,
                    kind: CsvErrorKind::MissingField,
                });
            }
            if f.len() > 5 {
                return Err(CsvError {
                    line,
                    column: f[5].0,
                    kind: CsvErrorKind::ExtraField,
                });
            }
            let mut v = [0.; 5];
            for (k, &(column, s)) in f.iter().enumerate() {
                let err = |kind| CsvError { line, column, kind };
                if s.is_empty() {
                    return Err(err(CsvErrorKind::MissingField));
                }
                let quoted = || jm_core::text::shorten(s);
                let x: f64 = s
                    .parse()
                    .map_err(|_| err(CsvErrorKind::NotANumber(quoted())))?;
                if !x.is_finite() {
                    return Err(err(CsvErrorKind::NotFinite(quoted())));
                }
                if k == 0 && x <= 0. {
                    return Err(err(CsvErrorKind::NonPositiveDt(quoted())));
                }
                if !jm_core::problem::in_domain(x) {
                    return Err(err(CsvErrorKind::OutOfDomain(quoted())));
                }
                v[k] = x;
            }
            entries.try_reserve(1).map_err(|_| CsvError {
                line,
                column: 1,
                kind: CsvErrorKind::OutOfMemory,
            })?;
            entries.push(Entry {
                dt: v[0],
                az: v[1],
                el: v[2],
                az_rate: v[3],
                el_rate: v[4],
            });
        }
        if !header_seen {
            return Err(CsvError {
                line: lines().count().max(1),
                column: 1,
                kind: CsvErrorKind::Empty,
            });
        }
        Ok(ScanTable { initial, entries })
    }

    /// The state before entry 1.
    ///
    /// ```
    /// # use jm_hirdls::{MirrorState, ScanTable};
    /// assert_eq!(ScanTable::new(MirrorState::default(), vec![]).unwrap().initial().az, 0.0);
    /// ```
    #[must_use]
    pub fn initial(&self) -> MirrorState {
        self.initial
    }

    /// The entries, in file order.
    ///
    /// ```
    /// # use jm_hirdls::{MirrorState, ScanTable};
    /// assert!(ScanTable::new(MirrorState::default(), vec![]).unwrap().entries().is_empty());
    /// ```
    #[must_use]
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(body: &str) -> Result<ScanTable, CsvError> {
        ScanTable::from_csv(
            MirrorState::default(),
            &format!("dt,az,el,az_rate,el_rate\n{body}"),
        )
    }

    fn at(body: &str) -> (usize, usize, CsvErrorKind) {
        let e = parse(body).unwrap_err();
        (e.line, e.column, e.kind)
    }

    #[test]
    fn good_table_with_comments_and_blank_lines() {
        let t = parse("# comment\n\n 1.5, 10, -2, 0.5, 0\n2,11,-2,0,0\n").unwrap();
        assert_eq!(t.entries().len(), 2);
        assert_eq!(
            t.entries()[0],
            Entry {
                dt: 1.5,
                az: 10.,
                el: -2.,
                az_rate: 0.5,
                el_rate: 0.
            }
        );
    }

    #[test]
    fn every_malformed_case_gives_line_and_column() {
        use CsvErrorKind::*;
        assert_eq!(at("1,2,3,4\n"), (2, 8, MissingField));
        assert_eq!(at("1,2,,4,5\n"), (2, 5, MissingField));
        assert_eq!(at("1,2,3,4,5,6\n"), (2, 11, ExtraField));
        assert_eq!(
            at("# c\n1,2,3,4,5\n1,zz,3,4,5\n"),
            (4, 3, NotANumber("zz".into()))
        );
        assert_eq!(at("1,2,3,NaN,5\n"), (2, 7, NotFinite("NaN".into())));
        assert_eq!(at("1,2,3,4,inf\n"), (2, 9, NotFinite("inf".into())));
        assert_eq!(at("-1,2,3,4,5\n"), (2, 1, NonPositiveDt("-1".into())));
        assert_eq!(at("0,2,3,4,5\n"), (2, 1, NonPositiveDt("0".into())));
        let e = ScanTable::from_csv(MirrorState::default(), "t,az\n1,2\n").unwrap_err();
        assert_eq!((e.line, e.kind), (1, BadHeader));
        let e = ScanTable::from_csv(MirrorState::default(), "# only a comment\n").unwrap_err();
        assert_eq!(e.kind, Empty);
    }
}

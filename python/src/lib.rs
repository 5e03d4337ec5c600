//! `jm._native`: the pyo3 binding of the jm crate. It converts Python
//! values to the Rust API's and back (numpy arrays for tables) and copies
//! nothing of the algorithms; `jm/__init__.py` is the public face.

use jm::search::SearchRule;
use jm::shaper::{Design, Mode, ShaperError};
use numpy::ndarray::Dimension;
use numpy::{
    AllowTypeChange, PyArray, PyArray1, PyArray2, PyArrayDyn, PyArrayLike1, PyArrayMethods,
    PyUntypedArrayMethods,
};
use pyo3::basic::CompareOp;
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyMemoryError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList, PyString, PyTuple};
use pyo3::IntoPyObjectExt;
use std::hash::{Hash, Hasher};
use std::io::{self, Write};
use std::ops::Range;

/// A numpy vector and a numpy (rows, axes) array.
type Col<'py> = Bound<'py, PyArray1<f64>>;
type Grid<'py> = Bound<'py, PyArray2<f64>>;
/// A numpy array of any shape: what an array-like of times gives back.
type Cube<'py> = Bound<'py, PyArrayDyn<f64>>;

create_exception!(
    _native,
    JmError,
    PyException,
    "A jm error: what is wrong (.field, .axis, .value; str() says it), and the \
     C library's code for the same request (.code, .name, .message).\n\n    \
     >>> try:\n    \
     ...     jm.fastest(\"TylerA\", 0.1, [jm.Move(0.0, 1.0, v_max=0.0, a_max=0.2)])\n    \
     ... except jm.JmError as e:\n    \
     ...     print(e.name, e.code, e.field, e.axis, e.value)\n    \
     jmcNegVmaxError 11 v_max 0 0.0\n"
);

/// A jm error as a Python `JmError`: its text is the C code's name and the
/// error's own message (`jmcNegDtError: dt must be positive and finite, got
/// -0.1`); `.code`, `.name` and `.message` are the legacy code entry point
/// `entry` gives for it (C parity), `.field`, `.axis` and `.value` what it
/// is about (None where it is about none).
fn jm_err(py: Python<'_>, e: jm::Error, entry: jm::Entry) -> PyErr {
    let code = e.code(entry);
    let err = JmError::new_err(format!("{}: {e}", code.c_name()));
    let v = err.value(py);
    let _ = v.setattr("code", code.number());
    let _ = v.setattr("name", code.c_name());
    let _ = v.setattr("message", code.message());
    let _ = v.setattr("field", e.field());
    let _ = v.setattr("axis", e.axis());
    let _ = v.setattr("value", e.value());
    err
}

/// Points, rows or samples computed between two looks for a pending signal
/// (Ctrl-C raises KeyboardInterrupt within one such chunk).
const CHUNK: usize = 1 << 16;

/// Bytes of printed text between two looks for a pending signal.
const CHUNK_BYTES: usize = 1 << 20;

/// A new float64 numpy array of `shape` (C order; every element is written
/// by the caller before it is returned). numpy allocates it, so memory it
/// cannot have is numpy's MemoryError; a shape whose byte size does not fit
/// an `isize` is a MemoryError here, before any product can overflow.
fn new_array<'py, D: Dimension>(
    py: Python<'py>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArray<f64, D>>> {
    let fits = shape
        .iter()
        .try_fold(std::mem::size_of::<f64>(), |bytes, &d| bytes.checked_mul(d))
        .is_some_and(|bytes| isize::try_from(bytes).is_ok());
    if !fits {
        return Err(PyMemoryError::new_err(format!(
            "an array of shape {shape:?} of float64 is too large to allocate"
        )));
    }
    let empty = py
        .import(pyo3::intern!(py, "numpy"))?
        .getattr(pyo3::intern!(py, "empty"))?;
    let a = empty.call1((PyTuple::new(py, shape)?, pyo3::intern!(py, "float64")))?;
    Ok(a.cast_into::<PyArray<f64, D>>()?)
}

/// Runs `step` on `0..n` cut into ranges of [`CHUNK`], in order, without
/// the GIL, and looks for a pending signal (Ctrl-C) after each: its
/// exception (KeyboardInterrupt) is the outer error. The first error of
/// `step` stops the walk and is the inner one.
fn by_chunks<E: Send>(
    py: Python<'_>,
    n: usize,
    mut step: impl FnMut(Range<usize>) -> Result<(), E> + Send,
) -> PyResult<Result<(), E>> {
    let mut start = 0;
    while start < n {
        let end = n.min(start + CHUNK);
        if let Err(e) = py.detach(|| step(start..end)) {
            return Ok(Err(e));
        }
        py.check_signals()?;
        start = end;
    }
    Ok(Ok(()))
}

/// [`by_chunks`] of a `step` that cannot fail.
fn by_chunks_ok(
    py: Python<'_>,
    n: usize,
    mut step: impl FnMut(Range<usize>) + Send,
) -> PyResult<()> {
    by_chunks(py, n, |r| {
        step(r);
        Ok::<(), std::convert::Infallible>(())
    })?
    .unwrap_or_else(|never| match never {});
    Ok(())
}

/// Text for Python (the printed dump, a JSON report) as it is written: it
/// grows fallibly (memory it cannot have is a MemoryError) and looks for a
/// pending signal every [`CHUNK_BYTES`]. The Python exception that stopped
/// the writing is kept in `halt`; the writer itself only reports an I/O
/// error.
struct Text<'py> {
    py: Python<'py>,
    buf: Vec<u8>,
    /// Bytes written since the last look for a signal.
    unlooked: usize,
    halt: Option<PyErr>,
}

impl<'py> Text<'py> {
    fn new(py: Python<'py>) -> Self {
        Text {
            py,
            buf: Vec::new(),
            unlooked: 0,
            halt: None,
        }
    }

    /// The text as a Python `str` when `written` (the writer's outcome) is
    /// Ok, made fallibly (pyo3's conversion of a `String` would panic when
    /// Python has no memory for it); else the exception that stopped the
    /// writing, or ValueError for any other error.
    fn into_str<E: std::fmt::Display>(
        mut self,
        written: Result<(), E>,
    ) -> PyResult<Bound<'py, PyString>> {
        if let Err(e) = written {
            return Err(self
                .halt
                .take()
                .unwrap_or_else(|| PyValueError::new_err(e.to_string())));
        }
        let text = std::mem::take(&mut self.buf);
        PyString::from_bytes(self.py, &text)
    }
}

impl Write for Text<'_> {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        if self.buf.try_reserve(bytes.len()).is_err() {
            self.halt = Some(PyMemoryError::new_err(format!(
                "the text, {} bytes so far, is too large to allocate",
                self.buf.len()
            )));
            return Err(io::ErrorKind::OutOfMemory.into());
        }
        self.buf.extend_from_slice(bytes);
        self.unlooked += bytes.len();
        if self.unlooked >= CHUNK_BYTES {
            self.unlooked = 0;
            if let Err(e) = self.py.check_signals() {
                self.halt = Some(e);
                // Not ErrorKind::Interrupted, which write_all would retry.
                return Err(io::Error::other("stopped by a signal"));
            }
        }
        Ok(bytes.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

// ---- Values: array-likes in; literals, hashes and fingerprints out ------

/// An array-like argument, read in place: its numbers in C order (a
/// numpy float64 array of any strides, a broadcast view too, is not
/// copied) and the shape of the results, the argument's (a number's is
/// `(1,)`, as `[number]`).
struct Values<'py> {
    array: numpy::PyReadonlyArrayDyn<'py, f64>,
    shape: Vec<usize>,
}

impl<'py> Values<'py> {
    /// `obj` as numbers: a number (a Python int or float, a numpy scalar,
    /// a 0-D array) is one; anything else goes through
    /// `numpy.asarray(obj, dtype="float64")` and keeps its shape (a list
    /// or tuple of numbers, nested ones, a numpy array of any shape and of
    /// any dtype that converts; a float64 array as it is). A str, bytes or
    /// None is a TypeError naming `what` (numpy would read "1.5" as a
    /// number and None as nan); numpy's TypeError or ValueError for what
    /// it cannot convert is raised again with `what` in front.
    fn of(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Values<'py>> {
        let py = obj.py();
        if obj.is_none()
            || obj.is_instance_of::<PyString>()
            || obj.is_instance_of::<pyo3::types::PyBytes>()
        {
            return Err(PyTypeError::new_err(format!(
                "{what} must be a number or an array-like of numbers, not {}",
                obj.get_type().name()?
            )));
        }
        let a = py
            .import(pyo3::intern!(py, "numpy"))?
            .getattr(pyo3::intern!(py, "asarray"))?
            .call1((obj, pyo3::intern!(py, "float64")))
            .map_err(|e| {
                let told = format!("{what}: {}", e.value(py));
                if e.is_instance_of::<PyTypeError>(py) {
                    PyTypeError::new_err(told)
                } else if e.is_instance_of::<PyValueError>(py) {
                    PyValueError::new_err(told)
                } else {
                    e
                }
            })?
            .cast_into::<PyArrayDyn<f64>>()?;
        let shape = match a.shape() {
            [] => vec![1],
            s => s.to_vec(),
        };
        Ok(Values {
            array: a.try_readonly()?,
            shape,
        })
    }

    /// How many numbers.
    fn len(&self) -> usize {
        self.array.len()
    }

    /// The numbers, in C order.
    fn numbers(&self) -> impl Iterator<Item = f64> + Send + '_ {
        self.array.as_array().into_iter().copied()
    }

    /// The results' shape with `last` appended (eval's axes).
    fn shape_and(&self, last: usize) -> Vec<usize> {
        let mut s = self.shape.clone();
        s.push(last);
        s
    }
}

/// `x` as Python source that evaluates to it: the shortest decimal that
/// reads back as the same double (`0.1`, `1e300`, `-0.0`), and
/// `float('nan')`, `float('inf')`, `-float('inf')` for the others.
fn lit(x: f64) -> String {
    if x.is_nan() {
        "float('nan')".into()
    } else if x == f64::INFINITY {
        "float('inf')".into()
    } else if x == f64::NEG_INFINITY {
        "-float('inf')".into()
    } else {
        format!("{x:?}")
    }
}

/// `x` into a hash as Python's `==` compares it: 0.0 and -0.0 alike
/// (a NaN equals nothing, so how it hashes does not matter).
fn hash_num<H: Hasher>(x: f64, h: &mut H) {
    let bits = if x == 0. { 0 } else { x.to_bits() };
    bits.hash(h);
}

/// A hash of `f`'s feed for Python's `__hash__`.
fn hash_of(f: impl FnOnce(&mut std::collections::hash_map::DefaultHasher)) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    f(&mut h);
    h.finish()
}

/// `==` and `!=` by `same` for two objects of class `T`; any other
/// comparison, or another class, is NotImplemented (Python then tries
/// the other side, and `==` falls back to identity).
fn compare<T: pyo3::PyClass<Frozen = pyo3::pyclass::boolean_struct::True> + Sync>(
    py: Python<'_>,
    other: &Bound<'_, PyAny>,
    op: CompareOp,
    same: impl FnOnce(&T) -> bool,
) -> PyResult<Py<PyAny>> {
    let Ok(o) = other.cast::<T>() else {
        return Ok(py.NotImplemented());
    };
    match op {
        CompareOp::Eq => same(o.get()).into_py_any(py),
        CompareOp::Ne => (!same(o.get())).into_py_any(py),
        _ => Ok(py.NotImplemented()),
    }
}

/// A fingerprint of doubles: FNV-1a over their bit patterns, a word at a
/// time, so that any one value changed in any bit changes it (each step is
/// a bijection of the running hash). Its arithmetic is fixed here (the
/// standard library's hasher may change between builds), so a pickle made
/// by one build of jm is checked by another.
struct Fingerprint(u64);

impl Fingerprint {
    fn new() -> Fingerprint {
        Fingerprint(0xcbf2_9ce4_8422_2325)
    }
    fn word(&mut self, w: u64) {
        self.0 = (self.0 ^ w).wrapping_mul(0x0000_0100_0000_01b3);
    }
    fn num(&mut self, x: f64) {
        self.word(x.to_bits());
    }
}

/// The search rules by their Python names (`jm.SearchRule`'s values).
const RULES: [(&str, SearchRule); 3] = [
    ("memo", SearchRule::Memo),
    ("shortest", SearchRule::Shortest),
    ("literal", SearchRule::Literal),
];

/// The name (from [`RULES`]) and the rule of `rule=`: a `jm.SearchRule`
/// (a str enum) or its value.
fn search_rule(name: &str) -> PyResult<(&'static str, SearchRule)> {
    RULES
        .iter()
        .find(|(n, _)| *n == name)
        .copied()
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "rule {name:?}: expected jm.SearchRule.MEMO (\"memo\"), SHORTEST (\"shortest\") \
                 or LITERAL (\"literal\")"
            ))
        })
}

/// The moves of a call, from any iterable of `Move`s, each with its
/// shaper if it has one. At most one more than [`jm::MAX_AXES`] are read,
/// so that a huge or endless iterable costs no copy and is the library's
/// too-many-axes error. That error's code is the Posicast one (jmp) as soon
/// as any move carries Posicast parameters or a shaper, so the rest of a
/// sized collection (a list, a tuple: finite, already in memory) is
/// searched for one, which then takes the last kept place.
fn moves(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Move>> {
    fn one(m: PyResult<Bound<'_, PyAny>>) -> PyResult<Move> {
        Ok(m?.extract::<PyRef<'_, Move>>()?.clone())
    }
    let special = |m: &Move| !m.inner.cancel.is_none();
    let mut items = obj.try_iter()?;
    let mut kept = Vec::with_capacity(jm::MAX_AXES + 1);
    for m in items.by_ref().take(jm::MAX_AXES + 1) {
        kept.push(one(m)?);
    }
    if kept.len() > jm::MAX_AXES && !kept.iter().any(special) && obj.len().is_ok() {
        for (i, m) in items.enumerate() {
            let m = one(m)?;
            if special(&m) {
                kept[jm::MAX_AXES] = m;
                break;
            }
            if i % CHUNK == CHUNK - 1 {
                obj.py().check_signals()?;
            }
        }
    }
    Ok(kept)
}

fn profile(name: &str) -> PyResult<jm::Profile> {
    // The same names (and messages) as the command line's --profile.
    name.parse()
        .map_err(|e: jm::ParseProfileError| PyValueError::new_err(e.to_string()))
}

/// `posicast=`: any sequence of two numbers (a tuple, a list, a numpy
/// array), `(period, zeta)`.
fn posicast_of(obj: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
    let xs: Vec<f64> = obj.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "posicast must be (period, zeta), two numbers, not {}",
            obj.get_type()
                .name()
                .map_or_else(|_| "that".into(), |n| n.to_string())
        ))
    })?;
    match xs.as_slice() {
        &[period, zeta] => Ok((period, zeta)),
        other => Err(PyValueError::new_err(format!(
            "posicast: give two numbers (period, zeta), not {}",
            other.len()
        ))),
    }
}

/// One axis's move: start, target, limits, and an optional Posicast mode
/// (period, zeta) or input shaper (a jm.Shaper, or a list of them: their
/// convolution). a0 is the initial acceleration of a move from a measured
/// state (None: the memo's start, 0, or the target's af for TylerC and
/// TylerAC).
///
/// j_max limits the jerk: the fastest whole multiple of dt whose peak
/// |jerk| is at most j_max (TylerB, TylerC, SvH3, SvH4 and shaped or
/// Posicast axes; TylerA and TylerAC refuse it, JmError
/// jmlJerkProfileError). p_min and p_max keep the path within [p_min,
/// p_max]: the fastest plan that stays inside is taken, lengthened where the
/// fastest would leave them. One alone (or the other infinite) is a bound
/// on that side only.
///
///     >>> jm.fastest_time("TylerB", 0.001, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, j_max=0.05)])
///     10.018
///     >>> jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, p_min=-0.5, p_max=1.5)
///     jm.Move(p0=0.0, pf=1.0, v_max=0.67, a_max=0.2, v0=0.0, vf=0.0, af=0.0, p_min=-0.5, p_max=1.5)
///     >>> m = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, v0=0.6, p_max=2.0)
///     >>> (m.p_min, m.p_max, jm.fastest_time("TylerB", 0.01, [m]) > 11.66)
///     (None, 2.0, True)
///
/// A Move is an immutable value: its attributes cannot be set, two are
/// equal (==) when every argument is (as Python compares floats: 0.0 ==
/// -0.0, and a Move with a NaN equals none), equal Moves hash alike, and
/// its repr is the call that makes it again. It pickles and copies.
///
///     >>> m = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, posicast=[1.0, 0.0])
///     >>> m
///     jm.Move(p0=0.0, pf=1.0, v_max=0.67, a_max=0.2, v0=0.0, vf=0.0, af=0.0, posicast=(1.0, 0.0))
///     >>> eval(repr(m)) == m, m == jm.Move(0, 1, 0.67, 0.2, posicast=(1, 0)), len({m, eval(repr(m))})
///     (True, True, 1)
///     >>> m.pf = 2.0
///     Traceback (most recent call last):
///     ...
///     AttributeError: ...
#[pyclass(module = "jm", frozen)]
#[derive(Clone)]
struct Move {
    /// The move, with its Posicast mode or its shaper's impulses.
    inner: jm::Move,
    /// The axis's shaper as given (its `inner` is in `inner.cancel`), if
    /// it has one.
    shaper: Option<Shaper>,
}

impl Move {
    /// The arguments in the constructor's order but for the shaper:
    /// `(p0, pf, v_max, a_max, v0, vf, af)`.
    fn numbers(&self) -> [f64; 7] {
        let m = &self.inner;
        [m.p0, m.pf, m.v_max, m.a_max, m.v0, m.vf, m.af]
    }

    fn posicast_mode(&self) -> Option<(f64, f64)> {
        self.inner
            .cancel
            .posicast()
            .map(|p| (p.mode.period, p.mode.zeta))
    }

    /// Every argument equal, as Python compares floats.
    fn same(&self, other: &Move) -> bool {
        self.numbers() == other.numbers()
            && self.posicast_mode() == other.posicast_mode()
            && self.inner.a0 == other.inner.a0
            && self.inner.j_max == other.inner.j_max
            && self.inner.p_limits == other.inner.p_limits
            && match (&self.shaper, &other.shaper) {
                (None, None) => true,
                (Some(a), Some(b)) => a.same(b),
                _ => false,
            }
    }

    fn hash_into<H: Hasher>(&self, h: &mut H) {
        for x in self.numbers() {
            hash_num(x, h);
        }
        if let Some((period, zeta)) = self.posicast_mode() {
            hash_num(period, h);
            hash_num(zeta, h);
        }
        if let Some(a0) = self.inner.a0 {
            hash_num(a0, h);
        }
        if let Some(s) = &self.shaper {
            s.hash_into(h);
        }
        // Tagged: a jerk limit and position limits of the same numbers
        // as an a0 hash apart.
        if let Some(j) = self.inner.j_max {
            "j_max".hash(h);
            hash_num(j, h);
        }
        if let Some((lo, hi)) = self.inner.p_limits {
            "p_limits".hash(h);
            hash_num(lo, h);
            hash_num(hi, h);
        }
    }
}

#[pymethods]
impl Move {
    #[new]
    #[pyo3(signature = (p0, pf, v_max, a_max, v0=0.0, vf=0.0, af=0.0, posicast=None, shaper=None, a0=None, j_max=None, p_min=None, p_max=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        p0: f64,
        pf: f64,
        v_max: f64,
        a_max: f64,
        v0: f64,
        vf: f64,
        af: f64,
        posicast: Option<&Bound<'_, PyAny>>,
        shaper: Option<&Bound<'_, PyAny>>,
        a0: Option<f64>,
        j_max: Option<f64>,
        p_min: Option<f64>,
        p_max: Option<f64>,
    ) -> PyResult<Move> {
        let posicast = posicast.map(posicast_of).transpose()?;
        let mut m = jm::Move::new(p0, pf, v_max, a_max)
            .velocities(v0, vf)
            .final_accel(af);
        if let Some(a0) = a0 {
            m = m.initial_accel(a0);
        }
        if let Some(j) = j_max {
            m = m.jerk_limit(j);
        }
        // One side alone is a bound on that side only (the other infinite);
        // both infinite are no limits.
        let (lo, hi) = (
            p_min.unwrap_or(f64::NEG_INFINITY),
            p_max.unwrap_or(f64::INFINITY),
        );
        if !(lo == f64::NEG_INFINITY && hi == f64::INFINITY) {
            m = m.position_limits(lo, hi);
        }
        if let Some((period, zeta)) = posicast {
            m = m.posicast(period, zeta);
        }
        let shaper = shaper.map(Shaper::of_argument).transpose()?;
        if posicast.is_some() && shaper.is_some() {
            return Err(PyValueError::new_err(
                "give posicast= or shaper=, not both (a shaper replaces the Posicast mode)",
            ));
        }
        if let Some(s) = &shaper {
            m = m.shaped(s.inner.clone());
        }
        Ok(Move { inner: m, shaper })
    }

    #[getter]
    fn p0(&self) -> f64 {
        self.inner.p0
    }
    #[getter]
    fn pf(&self) -> f64 {
        self.inner.pf
    }
    #[getter]
    fn v0(&self) -> f64 {
        self.inner.v0
    }
    #[getter]
    fn vf(&self) -> f64 {
        self.inner.vf
    }
    #[getter]
    fn af(&self) -> f64 {
        self.inner.af
    }
    /// The initial acceleration given (`a0=`), or None: the memo's start.
    #[getter]
    fn a0(&self) -> Option<f64> {
        self.inner.a0
    }
    #[getter]
    fn v_max(&self) -> f64 {
        self.inner.v_max
    }
    #[getter]
    fn a_max(&self) -> f64 {
        self.inner.a_max
    }
    /// The Posicast mode (period, zeta), a tuple, or None.
    #[getter]
    fn posicast(&self) -> Option<(f64, f64)> {
        self.posicast_mode()
    }
    /// The axis's shaper (one `jm.Shaper`: a list given is convolved), or None.
    #[getter]
    fn shaper(&self) -> Option<Shaper> {
        self.shaper.clone()
    }
    /// The jerk limit given (`j_max=`), or None.
    #[getter]
    fn j_max(&self) -> Option<f64> {
        self.inner.j_max
    }
    /// The lower position limit given (`p_min=`), or None (none, or
    /// `-inf`: no bound below).
    #[getter]
    fn p_min(&self) -> Option<f64> {
        self.inner
            .p_limits
            .map(|(lo, _)| lo)
            .filter(|lo| *lo != f64::NEG_INFINITY)
    }
    /// The upper position limit given (`p_max=`), or None (none, or
    /// `inf`: no bound above).
    #[getter]
    fn p_max(&self) -> Option<f64> {
        self.inner
            .p_limits
            .map(|(_, hi)| hi)
            .filter(|hi| *hi != f64::INFINITY)
    }

    fn __richcmp__(
        &self,
        py: Python<'_>,
        other: &Bound<'_, PyAny>,
        op: CompareOp,
    ) -> PyResult<Py<PyAny>> {
        compare::<Move>(py, other, op, |o| self.same(o))
    }

    fn __hash__(&self) -> u64 {
        hash_of(|h| self.hash_into(h))
    }

    /// Pickles as the call that makes it: `jm.Move(*args)`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let mut args = self
            .numbers()
            .iter()
            .map(|x| x.into_bound_py_any(py))
            .collect::<PyResult<Vec<_>>>()?;
        args.extend([
            self.posicast_mode().into_bound_py_any(py)?,
            self.shaper.clone().into_bound_py_any(py)?,
            self.inner.a0.into_bound_py_any(py)?,
            self.inner.j_max.into_bound_py_any(py)?,
            self.p_min().into_bound_py_any(py)?,
            self.p_max().into_bound_py_any(py)?,
        ]);
        let args = PyTuple::new(py, args)?;
        PyTuple::new(py, [py.get_type::<Move>().into_any(), args.into_any()])
    }

    /// An immutable value is its own copy.
    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }
    fn __deepcopy__<'py>(slf: Bound<'py, Self>, _memo: &Bound<'py, PyAny>) -> Bound<'py, Self> {
        slf
    }

    fn __repr__(&self) -> String {
        let m = &self.inner;
        let pc = self
            .posicast_mode()
            .map_or(String::new(), |(period, zeta)| {
                format!(", posicast=({}, {})", lit(period), lit(zeta))
            });
        let sh = self
            .shaper
            .as_ref()
            .map_or(String::new(), |s| format!(", shaper={}", s.__repr__()));
        let a0 = m.a0.map_or(String::new(), |a0| format!(", a0={}", lit(a0)));
        let jerk = m
            .j_max
            .map_or(String::new(), |j| format!(", j_max={}", lit(j)));
        let limits = [("p_min", self.p_min()), ("p_max", self.p_max())]
            .iter()
            .filter_map(|(name, x)| x.map(|x| format!(", {name}={}", lit(x))))
            .collect::<String>();
        format!(
            "jm.Move(p0={}, pf={}, v_max={}, a_max={}, v0={}, vf={}, af={}{pc}{sh}{a0}{jerk}{limits})",
            lit(m.p0),
            lit(m.pf),
            lit(m.v_max),
            lit(m.a_max),
            lit(m.v0),
            lit(m.vf),
            lit(m.af)
        )
    }
}

/// The sync modes' names, as `sync=` takes them and `.sync` gives them.
const SYNCS: [(&str, jm::Sync); 3] = [
    ("time", jm::Sync::Time),
    ("phase", jm::Sync::Phase),
    ("none", jm::Sync::None),
];

/// The mode of `sync=`: a `jm.Sync` (a str enum) or its value.
fn sync_of(name: &str) -> PyResult<jm::Sync> {
    SYNCS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|&(_, s)| s)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "sync {name:?}: expected jm.Sync.TIME (\"time\"), PHASE (\"phase\") or NONE \
                 (\"none\")"
            ))
        })
}

/// The name of a sync mode (one of [`SYNCS`]).
fn sync_name(sync: jm::Sync) -> &'static str {
    SYNCS
        .iter()
        .find(|&&(_, s)| s == sync)
        .map_or("time", |&(n, _)| n)
}

/// What a trajectory or a plan was made from: the call's profile, dt,
/// moves (as given: each shaper with its designs), tf, search rule, sync
/// mode (as asked for) and timing, and the generator they make. It is how they pickle (made
/// again from it) and, timing aside, part of what they compare by.
#[derive(Clone)]
struct Request {
    profile: jm::Profile,
    dt: f64,
    tf: f64,
    /// The search rule's name (one of [`RULES`]).
    rule: &'static str,
    /// The sync mode asked for (the header has the one used).
    sync: jm::Sync,
    moves: Vec<Move>,
    timing: jm::Timing,
    generator: jm::Generator,
}

impl Request {
    fn new(
        profile: jm::Profile,
        dt: f64,
        tf: f64,
        rule: (&'static str, SearchRule),
        sync: jm::Sync,
        moves: Vec<Move>,
        timing: jm::Timing,
    ) -> Request {
        let generator = jm::Generator::new(profile, dt)
            .target_time(tf)
            .search_rule(rule.1)
            .sync(sync)
            .axes(moves.iter().map(|m| m.inner.clone()));
        Request {
            profile,
            dt,
            tf,
            rule: rule.0,
            sync,
            moves,
            timing,
            generator,
        }
    }

    /// The request of a call's arguments, read in the order the errors
    /// are told: the profile's name, the moves, the rule, the sync mode.
    #[allow(clippy::too_many_arguments)]
    fn of_call(
        profile_name: &str,
        dt: f64,
        given: &Bound<'_, PyAny>,
        tf: f64,
        rule: &str,
        sync: &str,
        timing: jm::Timing,
    ) -> PyResult<Request> {
        let p = profile(profile_name)?;
        let ms = moves(given)?;
        let rule = search_rule(rule)?;
        Ok(Request::new(p, dt, tf, rule, sync_of(sync)?, ms, timing))
    }

    /// The same profile, dt, tf, rule, sync mode and moves (the timing
    /// aside: a table at the fastest time and one at that time given are
    /// told apart by their headers).
    fn same(&self, other: &Request) -> bool {
        self.profile == other.profile
            && self.dt == other.dt
            && self.tf == other.tf
            && self.rule == other.rule
            && self.sync == other.sync
            && self.moves.len() == other.moves.len()
            && self.moves.iter().zip(&other.moves).all(|(a, b)| a.same(b))
    }

    fn hash_into<H: Hasher>(&self, h: &mut H) {
        self.profile.hash(h);
        hash_num(self.dt, h);
        hash_num(self.tf, h);
        self.rule.hash(h);
        self.sync.hash(h);
        for m in &self.moves {
            m.hash_into(h);
        }
    }

    /// The arguments its restoring function takes, `fingerprint` last:
    /// `(profile, dt, moves, tf, rule, duration or None, sync,
    /// fingerprint)` (a pickle without sync, which asked for the default,
    /// still loads: [`sync_and_fingerprint`]).
    fn args<'py>(&self, py: Python<'py>, fingerprint: u64) -> PyResult<Bound<'py, PyTuple>> {
        let duration = match self.timing {
            jm::Timing::Fixed(t) => Some(t),
            _ => None,
        };
        let moves = PyTuple::new(py, self.moves.iter().cloned())?;
        (
            self.profile.name(),
            self.dt,
            moves,
            self.tf,
            self.rule,
            duration,
            sync_name(self.sync),
            fingerprint,
        )
            .into_pyobject(py)
    }

    fn timing_of(duration: Option<f64>) -> jm::Timing {
        duration.map_or(jm::Timing::Fastest, jm::Timing::Fixed)
    }
}

/// A computed trajectory: its header (duration, n_t, dt, t_first,
/// n_axes, regions, headers) and its PVA table (table(), eval(times)).
///
/// duration is the Rust Trajectory::duration, n_t * dt: one IEEE
/// product, the T the fastest search solved at (n * dt, so it equals
/// jm.fastest_time's bit for bit). 7 steps of 0.1 are 0.7000000000000001,
/// since 0.1 is not a tenth in binary; repr shows that double exactly
/// (the shortest text that reads back as it). The table's times are
/// t_first + j * dt, each one product, its last row t_first + duration.
///
/// A Trajectory is immutable: it compares equal (==) to another made by
/// the same request (profile, dt, moves, tf, rule) with the same table,
/// hashes by its request, and pickles and deep-copies. Unpickled, it is
/// made again from its request and checked against a fingerprint of the
/// pickled table: the same table bit for bit, or a ValueError.
///
///     >>> t = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 0.1, v_max=1.0, a_max=1.0)])
///     >>> t.n_t, t.duration, t.duration == t.n_t * t.dt
///     (7, 0.7000000000000001, True)
///     >>> import pickle, copy
///     >>> pickle.loads(pickle.dumps(t)) == t == copy.deepcopy(t)
///     True
#[pyclass(module = "jm", frozen)]
#[derive(Clone)]
struct Trajectory {
    inner: jm::Trajectory,
    /// What made it: `jm.sim.residuals` takes each axis's unshaped move
    /// from its generator, and it pickles by it.
    request: Request,
}

impl Trajectory {
    /// The request's trajectory (the call's work, without the GIL).
    fn made(py: Python<'_>, request: Request) -> PyResult<Trajectory> {
        let g = &request.generator;
        let inner = py
            .detach(|| g.generate(request.timing))
            .map_err(|e| jm_err(py, e, g.entry()))?;
        Ok(Trajectory { inner, request })
    }

    /// Every number of the header and the table, in a fixed order.
    fn fingerprint(&self) -> u64 {
        let t = &self.inner;
        let mut f = Fingerprint::new();
        let h = t.header();
        f.word(h.n_t as u64);
        for x in [h.t_first, h.dt, h.t1, h.t2, h.t3] {
            f.num(x);
        }
        for ax in t.axes() {
            let a = ax.header;
            f.word(u64::from(a.slowest));
            for x in [a.v0, a.pf, a.vf, a.af, a.x, a.y, a.a1, a.v2, a.a3] {
                f.num(x);
            }
            for col in [ax.positions(), ax.velocities(), ax.accelerations()] {
                f.word(col.len() as u64);
                for &x in col {
                    f.num(x);
                }
            }
        }
        f.0
    }
}

#[pymethods]
impl Trajectory {
    /// Total time T: n_t * dt, one product (the Rust Trajectory::duration).
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }
    /// Number of table rows (steps of dt).
    #[getter]
    fn n_t(&self) -> usize {
        self.inner.n_t()
    }
    /// The step.
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt()
    }
    /// Time of the first row.
    #[getter]
    fn t_first(&self) -> f64 {
        self.inner.t_first()
    }
    /// Number of axes.
    #[getter]
    fn n_axes(&self) -> usize {
        self.inner.axes().len()
    }
    /// The three region durations (t1, t2, t3) of the header.
    #[getter]
    fn regions(&self) -> (f64, f64, f64) {
        let h = self.inner.header();
        (h.t1, h.t2, h.t3)
    }
    /// How the axes shared their time, the mode actually used: "time",
    /// "phase" or "none" (a jm.Sync's value). "phase" or "none" asked for
    /// where it does not apply runs as "time", and this says so.
    ///
    ///     >>> line = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2), jm.Move(0.0, -2.0, v_max=0.67, a_max=0.2)]
    ///     >>> jm.fastest("TylerB", 0.1, line).sync, jm.fastest("TylerB", 0.1, line, sync="phase").sync
    ///     ('time', 'phase')
    ///     >>> jm.fastest("TylerB", 0.1, line, tf=9.0, sync="phase").sync  # a moving target's time: no line
    ///     'time'
    #[getter]
    fn sync(&self) -> &'static str {
        sync_name(self.inner.header().sync)
    }
    /// Each axis's header, a jm.AxisHeader (the memo's x, y, a1, v2, a3,
    /// slowest, ..., its peak jerk and its own duration).
    #[getter]
    fn headers<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let class = py.import("jm")?.getattr("AxisHeader")?;
        self.inner
            .axes()
            .iter()
            .map(|a| {
                let h = a.header;
                let d = PyDict::new(py);
                d.set_item("slowest", h.slowest)?;
                for (k, v) in [
                    ("v0", h.v0),
                    ("pf", h.pf),
                    ("vf", h.vf),
                    ("af", h.af),
                    ("x", h.x),
                    ("y", h.y),
                    ("a1", h.a1),
                    ("v2", h.v2),
                    ("a3", h.a3),
                    ("peak_jerk", h.peak_jerk),
                    ("duration", h.duration),
                ] {
                    d.set_item(k, v)?;
                }
                class.call((), Some(&d))
            })
            .collect()
    }

    /// (t, P, V, A): t of shape (n_t + 1,), the rest (n_t + 1, n_axes);
    /// the last row is the end state at T. t[j] is t_first + j * dt, each
    /// one product (so t[-1] is t_first + duration). Raises MemoryError
    /// when the arrays cannot be allocated; Ctrl-C stops it
    /// (KeyboardInterrupt).
    ///
    ///     >>> t = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
    ///     >>> times, P, V, A = t.table()
    ///     >>> times.shape, P.shape, float(times[3]), float(times[-1]) == t.duration
    ///     ((46,), (46, 1), 0.30000000000000004, True)
    ///     >>> float(P[-1, 0]), float(V[-1, 0])
    ///     (1.0, 0.0)
    fn table<'py>(&self, py: Python<'py>) -> PyResult<(Col<'py>, Grid<'py>, Grid<'py>, Grid<'py>)> {
        let t = &self.inner;
        let (n, k) = (t.n_t(), t.axes().len());
        let axes = t.axes();
        let whole = |ax: &jm::Axis| {
            [ax.positions(), ax.velocities(), ax.accelerations()]
                .iter()
                .all(|c| c.len() == n)
        };
        if !axes.iter().all(whole) {
            return Err(PyValueError::new_err(
                "the trajectory's columns are not n_t rows long",
            ));
        }
        let rows = n + 1;
        let times = new_array(py, &[rows])?;
        let grids: [Grid<'py>; 3] = [
            new_array(py, &[rows, k])?,
            new_array(py, &[rows, k])?,
            new_array(py, &[rows, k])?,
        ];
        {
            let mut w = times.try_readwrite()?;
            let out = w.as_slice_mut()?;
            let (t0, dt) = (t.t_first(), t.dt());
            by_chunks_ok(py, rows, |r| {
                for j in r {
                    out[j] = t0 + j as f64 * dt;
                }
            })?;
        }
        let [mut p, mut v, mut a] = [
            grids[0].try_readwrite()?,
            grids[1].try_readwrite()?,
            grids[2].try_readwrite()?,
        ];
        let (p, v, a) = (p.as_slice_mut()?, v.as_slice_mut()?, a.as_slice_mut()?);
        by_chunks_ok(py, n, |r| {
            for j in r {
                for (i, ax) in axes.iter().enumerate() {
                    p[j * k + i] = ax.positions()[j];
                    v[j * k + i] = ax.velocities()[j];
                    a[j * k + i] = ax.accelerations()[j];
                }
            }
        })?;
        for i in 0..k {
            let end = t
                .eval_axis(i, t.t_first() + t.duration())
                .map_err(|e| jm_err(py, e, jm::Entry::Eval))?;
            p[n * k + i] = end.p;
            v[n * k + i] = end.v;
            a[n * k + i] = end.a;
        }
        let [p, v, a] = grids;
        Ok((times, p, v, a))
    }

    /// (p, v, a) at each of times, extrapolated before the start and after
    /// the end as in C. times: a number (one time, as [number]) or any
    /// array-like of numbers (a list, a tuple, nested ones, a numpy array
    /// of any shape); each result has the shape of times with the axis
    /// added last: times of shape S give arrays of shape S + (n_axes,),
    /// so one time gives (1, n_axes), a list of n (n, n_axes), a (2, 2)
    /// array (2, 2, n_axes). A time that is not finite raises JmError
    /// (jmpEvalError, field "t", with .time); a str, None or what numpy
    /// cannot read as float64 raises TypeError or ValueError naming times;
    /// arrays that cannot be allocated raise MemoryError; Ctrl-C stops it
    /// (KeyboardInterrupt).
    ///
    ///     >>> t = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
    ///     >>> p, v, a = t.eval([0.0, 1.0, 9.0])
    ///     >>> p.shape, [round(float(x), 12) for x in p[:, 0]]
    ///     ((3, 1), [0.0, 0.1, 1.0])
    ///     >>> t.eval(np.zeros((2, 2)))[0].shape
    ///     (2, 2, 1)
    fn eval<'py>(
        &self,
        py: Python<'py>,
        times: &Bound<'py, PyAny>,
    ) -> PyResult<(Cube<'py>, Cube<'py>, Cube<'py>)> {
        let given = Values::of(times, "times")?;
        let t = &self.inner;
        let tables: Vec<_> = (0..t.axes().len()).filter_map(|i| t.table(i)).collect();
        let (n, k) = (given.len(), tables.len());
        let shape = given.shape_and(k);
        let grids: [Cube<'py>; 3] = [
            new_array(py, &shape)?,
            new_array(py, &shape)?,
            new_array(py, &shape)?,
        ];
        {
            let [mut p, mut v, mut a] = [
                grids[0].try_readwrite()?,
                grids[1].try_readwrite()?,
                grids[2].try_readwrite()?,
            ];
            let (p, v, a) = (p.as_slice_mut()?, v.as_slice_mut()?, a.as_slice_mut()?);
            // Row-major (time, axis); a time that is not finite stops the walk.
            let mut ts = given.numbers();
            let walk = by_chunks(py, n, |r| {
                for (j, s) in r.zip(ts.by_ref()) {
                    if let Err(e) = jm::table::eval_time(s) {
                        return Err((s, e));
                    }
                    for (i, tab) in tables.iter().enumerate() {
                        let e = tab.eval(s);
                        p[j * k + i] = e.p;
                        v[j * k + i] = e.v;
                        a[j * k + i] = e.a;
                    }
                }
                Ok(())
            })?;
            if let Err((bad, e)) = walk {
                let e = jm_err(py, e, jm::Entry::Eval);
                e.value(py).setattr("time", bad)?;
                return Err(e);
            }
        }
        let [p, v, a] = grids;
        Ok((p, v, a))
    }

    /// The table as a pandas DataFrame (jm.to_pandas; needs pandas).
    ///
    ///     >>> df = jm.demo().to_pandas()
    ///     >>> list(df.columns)[:3], df.index.name
    ///     (['p_0', 'v_0', 'a_0'], 't')
    fn to_pandas<'py>(slf: Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        slf.py().import("jm")?.getattr("to_pandas")?.call1((slf,))
    }

    /// The jmPrintTrajectory text. Raises MemoryError when the text cannot
    /// be held; Ctrl-C stops it (KeyboardInterrupt).
    ///
    ///     >>> t = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
    ///     >>> print(t.print("step", 3).splitlines()[1])
    ///     nAxes=1 n_T=45 dt=0.1 t_first=0
    #[pyo3(signature = (label="jm", k_rows=0))]
    fn print<'py>(
        &self,
        py: Python<'py>,
        label: &str,
        k_rows: i32,
    ) -> PyResult<Bound<'py, PyString>> {
        let mut out = Text::new(py);
        let written = self
            .inner
            .print(&mut out, label, jm::print::Rows::from_k_rows(k_rows));
        out.into_str(written)
    }

    fn __richcmp__(
        &self,
        py: Python<'_>,
        other: &Bound<'_, PyAny>,
        op: CompareOp,
    ) -> PyResult<Py<PyAny>> {
        compare::<Trajectory>(py, other, op, |o| {
            self.request.same(&o.request) && self.inner == o.inner
        })
    }

    fn __hash__(&self) -> u64 {
        hash_of(|h| self.request.hash_into(h))
    }

    /// Pickles as its request and a fingerprint of its table
    /// (`jm._native._trajectory`).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let remake = py.import("jm._native")?.getattr("_trajectory")?;
        let args = self.request.args(py, self.fingerprint())?;
        PyTuple::new(py, [remake, args.into_any()])
    }

    /// An immutable value is its own copy; a deep copy is another object
    /// holding the same table.
    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }
    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Trajectory {
        self.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Trajectory(duration={}, n_t={}, dt={}, n_axes={})",
            self.inner.duration(),
            self.inner.n_t(),
            self.inner.dt(),
            self.inner.axes().len()
        )
    }
}

/// The end of a pickle's arguments ([`Request::args`]): `(sync,
/// fingerprint)`, or `(fingerprint,)` from a jm before sync=, whose
/// requests all had the default, "time".
fn sync_and_fingerprint(rest: &Bound<'_, PyTuple>) -> PyResult<(String, u64)> {
    match rest.len() {
        1 => Ok(("time".into(), rest.get_item(0)?.extract()?)),
        2 => Ok((rest.get_item(0)?.extract()?, rest.get_item(1)?.extract()?)),
        n => Err(PyTypeError::new_err(format!(
            "a pickled request ends with (sync, fingerprint), not {n} values"
        ))),
    }
}

/// Remakes a pickled trajectory (Trajectory.__reduce__): its request
/// again, whose table must have the pickled fingerprint, else ValueError.
#[pyfunction]
#[pyo3(name = "_trajectory", signature = (profile, dt, moves, tf, rule, duration, *rest))]
#[allow(clippy::too_many_arguments)]
fn remake_trajectory(
    py: Python<'_>,
    profile: &str,
    dt: f64,
    moves: &Bound<'_, PyAny>,
    tf: f64,
    rule: &str,
    duration: Option<f64>,
    rest: &Bound<'_, PyTuple>,
) -> PyResult<Trajectory> {
    let (sync, fingerprint) = sync_and_fingerprint(rest)?;
    let timing = Request::timing_of(duration);
    let r = Request::of_call(profile, dt, moves, tf, rule, &sync, timing)?;
    let t = Trajectory::made(py, r)?;
    if t.fingerprint() != fingerprint {
        return Err(PyValueError::new_err(format!(
            "the pickled trajectory's table is not the one this jm ({}) computes for its \
             request: it was pickled by a jm that computes differently; make it again with \
             jm.fastest or jm.with_duration",
            env!("CARGO_PKG_VERSION")
        )));
    }
    Ok(t)
}

/// The fastest trajectory (jmFastest). moves: 1 to 6 Moves, from any
/// iterable, read no further than the seventh: too many is JmError
/// jmcNAxesError, or jmpNAxesError when a Move of a list or tuple has
/// Posicast parameters. rule: the fastest-time search's answer where
/// feasibility is not monotone in T (a jm.SearchRule or its value; the
/// memo's by default). sync: how the axes share their time (a jm.Sync or
/// its value): "time", every axis at the slowest one's T (the memo's, the
/// default); "phase", every axis on one straight line where the ends
/// allow it (else as "time"); "none", each axis at its own fastest time,
/// holding its end state after it. The trajectory's .sync is the mode
/// used.
///
///     >>> t = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
///     >>> t.duration, t.n_t, t.n_axes
///     (4.5, 45, 1)
///     >>> coast = [jm.Move(0.0, 0.3, v_max=0.67, a_max=0.2, v0=0.6, vf=0.6)]
///     >>> jm.fastest("TylerA", 0.1, coast).duration, jm.fastest("TylerA", 0.1, coast, rule=jm.SearchRule.SHORTEST).duration
///     (11.5, 0.5)
///     >>> two = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2), jm.Move(0.0, 0.25, v_max=0.67, a_max=0.2)]
///     >>> own = jm.fastest("TylerA", 0.1, two, sync="none")
///     >>> own.sync, [round(h.duration, 9) for h in own.headers]
///     ('none', [4.5, 2.3])
#[pyfunction]
#[pyo3(signature = (profile, dt, moves, tf=0.0, rule="memo", sync="time"))]
#[allow(clippy::too_many_arguments)]
fn fastest(
    py: Python<'_>,
    profile: &str,
    dt: f64,
    moves: &Bound<'_, PyAny>,
    tf: f64,
    rule: &str,
    sync: &str,
) -> PyResult<Trajectory> {
    let r = Request::of_call(profile, dt, moves, tf, rule, sync, jm::Timing::Fastest)?;
    Trajectory::made(py, r)
}

/// The trajectory of total time t (jmSpecifyTime): a whole number of
/// steps of dt (within the memo's 1e-8), solved at t as given; its table
/// has n_t = t / dt rows, and its duration is n_t * dt. sync as for
/// fastest, but a given time is every axis's: "none" runs as "time" (and
/// .sync says so).
///
///     >>> t = jm.with_duration("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)], 5.0)
///     >>> t.n_t, t.duration
///     (50, 5.0)
///     >>> jm.with_duration("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)], 5.0, sync="none").sync
///     'time'
#[pyfunction]
#[pyo3(signature = (profile, dt, moves, t, tf=0.0, sync="time"))]
fn with_duration(
    py: Python<'_>,
    profile: &str,
    dt: f64,
    moves: &Bound<'_, PyAny>,
    t: f64,
    tf: f64,
    sync: &str,
) -> PyResult<Trajectory> {
    let r = Request::of_call(profile, dt, moves, tf, "memo", sync, jm::Timing::Fixed(t))?;
    Trajectory::made(py, r)
}

/// The fastest total time (jmFastestTime): n * dt for the fewest whole
/// steps n, one product, equal bit for bit to jm.fastest's duration.
/// rule and sync as for fastest (with sync="none", the longest axis's
/// own time).
///
///     >>> jm.fastest_time("TylerB", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
///     6.4
///     >>> line = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2), jm.Move(0.0, -2.0, v_max=0.67, a_max=0.2)]
///     >>> jm.fastest_time("TylerB", 0.1, line, sync="phase") >= jm.fastest_time("TylerB", 0.1, line)
///     True
#[pyfunction]
#[pyo3(signature = (profile, dt, moves, tf=0.0, rule="memo", sync="time"))]
#[allow(clippy::too_many_arguments)]
fn fastest_time(
    py: Python<'_>,
    profile: &str,
    dt: f64,
    moves: &Bound<'_, PyAny>,
    tf: f64,
    rule: &str,
    sync: &str,
) -> PyResult<f64> {
    let r = Request::of_call(profile, dt, moves, tf, rule, sync, jm::Timing::Fastest)?;
    let g = &r.generator;
    py.detach(|| g.fastest_time())
        .map_err(|e| jm_err(py, e, g.entry()))
}

/// The memo's demonstration trajectory (two axes, TylerB, dt 0.02, tf 9.9).
///
///     >>> t = jm.demo()
///     >>> t.n_t, t.n_axes, [h.slowest for h in t.headers]
///     (495, 2, [True, False])
#[pyfunction]
fn demo(py: Python<'_>) -> PyResult<Trajectory> {
    let moves = jm::demo::inputs()
        .into_iter()
        .map(|inner| Move {
            inner,
            shaper: None,
        })
        .collect();
    let r = Request::new(
        jm::Profile::TylerB,
        jm::demo::DT,
        jm::demo::TF,
        RULES[0],
        jm::Sync::Time,
        moves,
        jm::Timing::Fastest,
    );
    Trajectory::made(py, r)
}

/// The first input outside the numeric domain (every value 0 or of a
/// magnitude from DOMAIN_MIN to DOMAIN_MAX, 1e-100 to 1e100), by name:
/// "dt", "tf", "axis 1 p0", "axis 0 period", ...; None when every input is
/// inside it. The check jm.fastest and the others make first (their
/// JmError names the same input as .field and .axis). moves: any iterable
/// of Moves, every one read.
///
///     >>> ok = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)
///     >>> jm.out_of_domain(0.1, [ok]) is None
///     True
///     >>> jm.out_of_domain(0.1, [ok, jm.Move(1e308, -1e308, 0.67, 0.2)])
///     'axis 1 p0'
///     >>> jm.out_of_domain(1e-200, [ok])
///     'dt'
#[pyfunction]
#[pyo3(signature = (dt, moves, tf=0.0))]
fn out_of_domain(dt: f64, moves: &Bound<'_, PyAny>, tf: f64) -> PyResult<Option<String>> {
    let ms = moves
        .try_iter()?
        .map(|m| Ok(m?.extract::<PyRef<'_, Move>>()?.inner.clone()))
        .collect::<PyResult<Vec<jm::Move>>>()?;
    Ok(jm::problem::out_of_domain(dt, tf, &ms))
}

/// Whether x is in the numeric domain: 0, or finite with a magnitude from
/// DOMAIN_MIN to DOMAIN_MAX (1e-100 to 1e100).
///
///     >>> jm.in_domain(0.0), jm.in_domain(-3.5), jm.in_domain(jm.DOMAIN_MAX)
///     (True, True, True)
///     >>> jm.in_domain(1e308), jm.in_domain(1e-170), jm.in_domain(float("nan"))
///     (False, False, False)
#[pyfunction]
fn in_domain(x: f64) -> bool {
    jm::problem::in_domain(x)
}

// ---- Plans and the online planner (jm::Plan, jm::plan::Online) ----------

/// A planned motion of every axis (jm.plan): the memo's regions after a
/// lead-in from each axis's state, or a Posicast or shaped axis's
/// convolution, evaluated exactly at any time; its PVA table is built
/// only when asked for.
///
/// A Plan is immutable: it compares equal (==) to another planned from
/// the same request (profile, dt, moves, tf, rule) with the same motion,
/// hashes by its request, and pickles and deep-copies (unpickled, it is
/// planned again and checked against a fingerprint of the pickled one's
/// duration and motion: the same bit for bit, or a ValueError).
///
///     >>> plan = jm.plan("TylerB", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
///     >>> plan.duration, plan.n_axes, plan.profile
///     (6.4, 1, 'TylerB')
///     >>> import pickle
///     >>> pickle.loads(pickle.dumps(plan)) == plan
///     True
#[pyclass(module = "jm", frozen)]
#[derive(Clone)]
struct Plan {
    inner: jm::Plan,
    /// What planned it: the table's `jm.Trajectory` keeps it, and it
    /// pickles by it.
    request: Request,
}

impl Plan {
    /// The request's plan (without the GIL).
    fn made(py: Python<'_>, request: Request) -> PyResult<Plan> {
        let g = &request.generator;
        let inner = py
            .detach(|| match request.timing {
                jm::Timing::Fixed(t) => g.plan_with_duration(t),
                _ => g.plan(),
            })
            .map_err(|e| jm_err(py, e, g.entry()))?;
        Ok(Plan { inner, request })
    }

    /// Its duration, and p, v, a, j of every axis at the start, at each
    /// quarter of T and at the end.
    fn fingerprint(&self) -> u64 {
        let plan = &self.inner;
        let mut f = Fingerprint::new();
        let t_total = plan.duration();
        f.num(t_total);
        f.word(plan.n_axes() as u64);
        for q in 0..=4 {
            let t = t_total * f64::from(q) / 4.;
            for i in 0..plan.n_axes() {
                match plan.eval_axis(i, t) {
                    Ok(s) => {
                        for x in [s.p, s.v, s.a, s.j] {
                            f.num(x);
                        }
                    }
                    Err(_) => f.word(u64::MAX),
                }
            }
        }
        f.0
    }
}

/// One number, or a 1-D float64 numpy array of them: an argument of
/// `Online.update` that takes either.
enum Numbers<'py> {
    One(f64),
    Many(Bound<'py, PyArray1<f64>>),
}

impl<'py> Numbers<'py> {
    /// `obj` as numbers: a Python float or int, or a 1-D float64 array, as
    /// it is; anything else through `numpy.asarray(obj, dtype="float64")`,
    /// whose 0-D result (a numpy scalar, a 0-D array) is one number. Any
    /// other dimension is a TypeError naming `what`, None too (numpy would
    /// read it as nan).
    fn of(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Numbers<'py>> {
        if let Ok(x) = obj.cast::<pyo3::types::PyFloat>() {
            return Ok(Numbers::One(x.value()));
        }
        if let Ok(a) = obj.cast::<PyArray1<f64>>() {
            return Ok(Numbers::Many(a.clone()));
        }
        if obj.is_instance_of::<pyo3::types::PyInt>() {
            return Ok(Numbers::One(obj.extract()?));
        }
        let not = |what_it_is: String| {
            pyo3::exceptions::PyTypeError::new_err(format!(
                "{what} must be a number or a 1-D sequence of numbers, not {what_it_is}"
            ))
        };
        if obj.is_none() {
            return Err(not("None".into()));
        }
        let py = obj.py();
        let a = py
            .import(pyo3::intern!(py, "numpy"))?
            .getattr(pyo3::intern!(py, "asarray"))?
            .call1((obj, pyo3::intern!(py, "float64")))?;
        let ndim = a.cast::<numpy::PyUntypedArray>()?.ndim();
        match ndim {
            0 => Ok(Numbers::One(a.extract()?)),
            1 => Ok(Numbers::Many(a.cast_into::<PyArray1<f64>>()?)),
            d => Err(not(format!("a {d}-D array"))),
        }
    }
}

#[pymethods]
impl Plan {
    /// Total time T: the fastest n * dt (one product), or the duration
    /// given (as given: its table's duration, n_t * dt, may differ from
    /// it in the last bit, 0.7000000000000001 for 0.7 at dt 0.1).
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }
    /// Number of axes.
    #[getter]
    fn n_axes(&self) -> usize {
        self.inner.n_axes()
    }
    /// The step of the plan's times (its total time is a whole number of them).
    #[getter]
    fn dt(&self) -> f64 {
        self.request.dt
    }
    /// The profile's name.
    #[getter]
    fn profile(&self) -> &str {
        self.request.profile.name()
    }
    /// How the axes share their time, the mode actually used (as
    /// Trajectory.sync): "time", "phase" or "none".
    ///
    ///     >>> ms = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2), jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, v0=0.1)]
    ///     >>> jm.plan("TylerB", 0.1, ms, sync="phase").sync  # a start velocity off the line
    ///     'time'
    #[getter]
    fn sync(&self) -> &'static str {
        sync_name(self.inner.sync())
    }
    /// Each axis's peak |jerk|, in closed form from its regions: a float64
    /// array of n_axes (inf for TylerA and TylerAC, whose acceleration
    /// steps; a Posicast or shaped axis's inner move's, which bounds its
    /// command's).
    ///
    ///     >>> m = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)
    ///     >>> jm.plan("TylerA", 0.01, [m]).peak_jerk.tolist()
    ///     [inf]
    ///     >>> bool(jm.plan("TylerB", 0.01, [jm.Move(0.0, 1.0, 0.67, 0.2, j_max=0.05)]).peak_jerk[0] <= 0.05)
    ///     True
    #[getter]
    fn peak_jerk<'py>(&self, py: Python<'py>) -> PyResult<Col<'py>> {
        let plan = &self.inner;
        let xs = (0..plan.n_axes())
            .map(|i| plan.peak_jerk(i))
            .collect::<Result<Vec<f64>, _>>()
            .map_err(|e| jm_err(py, e, jm::Entry::Eval))?;
        Ok(PyArray1::from_vec(py, xs))
    }
    /// Each axis's position range over [0, T]: a float64 array of shape
    /// (n_axes, 2), the rows (lowest, highest). Exact (to rounding) for a
    /// plain axis, with or without a lead-in from its state; for a
    /// Posicast or shaped axis a bound of its command's range.
    ///
    ///     >>> m = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, v0=0.6)
    ///     >>> free = jm.plan("TylerB", 0.01, [m]).position_range
    ///     >>> free.shape, float(free[0, 0]), bool(free[0, 1] > 2.12)
    ///     ((1, 2), 0.0, True)
    ///     >>> kept = jm.plan("TylerB", 0.01, [jm.Move(0.0, 1.0, 0.67, 0.2, v0=0.6, p_min=-1.0, p_max=2.0)])
    ///     >>> bool(kept.position_range[0, 1] <= 2.0)
    ///     True
    #[getter]
    fn position_range<'py>(&self, py: Python<'py>) -> PyResult<Grid<'py>> {
        let plan = &self.inner;
        let k = plan.n_axes();
        let grid: Grid<'py> = new_array(py, &[k, 2])?;
        {
            let mut w = grid.try_readwrite()?;
            let out = w.as_slice_mut()?;
            for i in 0..k {
                let (lo, hi) = plan
                    .position_range(i)
                    .map_err(|e| jm_err(py, e, jm::Entry::Eval))?;
                (out[2 * i], out[2 * i + 1]) = (lo, hi);
            }
        }
        Ok(grid)
    }
    /// Each axis's own duration, after which it holds its end state: a
    /// float64 array of n_axes, every one the plan's duration but with
    /// sync "none", where each is the axis's own fastest time.
    ///
    ///     >>> ms = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2), jm.Move(0.0, 0.25, v_max=0.67, a_max=0.2)]
    ///     >>> [round(float(x), 9) for x in jm.plan("TylerA", 0.1, ms, sync="none").axis_durations]
    ///     [4.5, 2.3]
    #[getter]
    fn axis_durations<'py>(&self, py: Python<'py>) -> Col<'py> {
        let plan = &self.inner;
        let xs = (0..plan.n_axes())
            .map(|i| plan.axis_duration(i).unwrap_or(f64::NAN))
            .collect();
        PyArray1::from_vec(py, xs)
    }

    /// (p, v, a, j) at each of times: the motion itself, exactly,
    /// extrapolated before the start (at the start's velocity) and after
    /// the end (with the target). times: a number (one time, as [number])
    /// or any array-like of numbers (a list, a tuple, nested ones, a numpy
    /// array of any shape); times of shape S give arrays of shape S +
    /// (n_axes,): one time (1, n_axes), a list of n (n, n_axes), a (2, 2)
    /// array (2, 2, n_axes). A time that is not finite raises JmError
    /// (jmpEvalError, field "t", with .time); a str, None or what numpy
    /// cannot read as float64 raises TypeError or ValueError naming times;
    /// arrays that cannot be allocated raise MemoryError; Ctrl-C stops it
    /// (KeyboardInterrupt).
    ///
    ///     >>> plan = jm.plan("SvH3", 0.01, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, v0=0.1, a0=0.15)])
    ///     >>> p, v, a, j = plan.eval([0.0, plan.duration])
    ///     >>> p.shape, float(v[0, 0]), float(a[0, 0]), round(float(p[1, 0]), 12)
    ///     ((2, 1), 0.1, 0.15, 1.0)
    ///     >>> plan.eval(0.0)[0].shape, plan.eval(np.zeros((2, 3)))[0].shape
    ///     ((1, 1), (2, 3, 1))
    #[allow(clippy::type_complexity)]
    fn eval<'py>(
        &self,
        py: Python<'py>,
        times: &Bound<'py, PyAny>,
    ) -> PyResult<(Cube<'py>, Cube<'py>, Cube<'py>, Cube<'py>)> {
        let given = Values::of(times, "times")?;
        let plan = &self.inner;
        let (n, k) = (given.len(), plan.n_axes());
        let shape = given.shape_and(k);
        let grids: [Cube<'py>; 4] = [
            new_array(py, &shape)?,
            new_array(py, &shape)?,
            new_array(py, &shape)?,
            new_array(py, &shape)?,
        ];
        {
            let [mut p, mut v, mut a, mut j] = [
                grids[0].try_readwrite()?,
                grids[1].try_readwrite()?,
                grids[2].try_readwrite()?,
                grids[3].try_readwrite()?,
            ];
            let (p, v, a, j) = (
                p.as_slice_mut()?,
                v.as_slice_mut()?,
                a.as_slice_mut()?,
                j.as_slice_mut()?,
            );
            // Row-major (time, axis); the first error stops the walk.
            let mut ts = given.numbers();
            let walk = by_chunks(py, n, |r| {
                for (row, t) in r.zip(ts.by_ref()) {
                    for i in 0..k {
                        let s = plan.eval_axis(i, t).map_err(|e| (t, e))?;
                        let at = row * k + i;
                        (p[at], v[at], a[at], j[at]) = (s.p, s.v, s.a, s.j);
                    }
                }
                Ok(())
            })?;
            if let Err((bad, e)) = walk {
                let e = jm_err(py, e, jm::Entry::Eval);
                e.value(py).setattr("time", bad)?;
                return Err(e);
            }
        }
        let [p, v, a, j] = grids;
        Ok((p, v, a, j))
    }

    /// The memo's PVA table of this plan: the jm.Trajectory that
    /// jm.fastest (or jm.with_duration) gives for the same request, bit
    /// for bit.
    ///
    ///     >>> ms = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)]
    ///     >>> jm.plan("TylerB", 0.1, ms).table() == jm.fastest("TylerB", 0.1, ms)
    ///     True
    fn table(&self, py: Python<'_>) -> PyResult<Trajectory> {
        let inner = py
            .detach(|| self.inner.table())
            .map_err(|e| jm_err(py, e, self.request.generator.entry()))?;
        Ok(Trajectory {
            inner,
            request: self.request.clone(),
        })
    }

    fn __richcmp__(
        &self,
        py: Python<'_>,
        other: &Bound<'_, PyAny>,
        op: CompareOp,
    ) -> PyResult<Py<PyAny>> {
        compare::<Plan>(py, other, op, |o| {
            self.request.same(&o.request) && self.inner == o.inner
        })
    }

    fn __hash__(&self) -> u64 {
        hash_of(|h| self.request.hash_into(h))
    }

    /// Pickles as its request and a fingerprint of its motion
    /// (`jm._native._plan`).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let remake = py.import("jm._native")?.getattr("_plan")?;
        let args = self.request.args(py, self.fingerprint())?;
        PyTuple::new(py, [remake, args.into_any()])
    }

    /// An immutable value is its own copy; a deep copy is another object
    /// holding the same plan.
    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }
    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Plan {
        self.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan(profile='{}', dt={}, duration={}, n_axes={})",
            self.request.profile.name(),
            self.request.dt,
            self.inner.duration(),
            self.inner.n_axes()
        )
    }
}

/// Remakes a pickled plan (Plan.__reduce__): its request planned again,
/// whose motion must have the pickled fingerprint, else ValueError.
#[pyfunction]
#[pyo3(name = "_plan", signature = (profile, dt, moves, tf, rule, duration, *rest))]
#[allow(clippy::too_many_arguments)]
fn remake_plan(
    py: Python<'_>,
    profile: &str,
    dt: f64,
    moves: &Bound<'_, PyAny>,
    tf: f64,
    rule: &str,
    duration: Option<f64>,
    rest: &Bound<'_, PyTuple>,
) -> PyResult<Plan> {
    let (sync, fingerprint) = sync_and_fingerprint(rest)?;
    let timing = Request::timing_of(duration);
    let r = Request::of_call(profile, dt, moves, tf, rule, &sync, timing)?;
    let p = Plan::made(py, r)?;
    if p.fingerprint() != fingerprint {
        return Err(PyValueError::new_err(format!(
            "the pickled plan is not the one this jm ({}) plans for its request: it was \
             pickled by a jm that computes differently; plan it again with jm.plan",
            env!("CARGO_PKG_VERSION")
        )));
    }
    Ok(p)
}

/// The plan of moves (as for fastest): the fastest (by rule, as for
/// fastest), or the one of total time duration (as for with_duration),
/// evaluated exactly without a table: planning costs the same whatever
/// duration / dt. sync as for fastest (with a duration, as for
/// with_duration). Raises the JmErrors of fastest and with_duration.
///
///     >>> ms = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)]
///     >>> jm.plan("TylerB", 0.1, ms).duration, jm.plan("TylerB", 0.1, ms, duration=8.0).duration
///     (6.4, 8.0)
///     >>> line = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2), jm.Move(0.0, -2.0, v_max=0.67, a_max=0.2)]
///     >>> jm.plan("TylerB", 0.1, line, sync="phase").sync
///     'phase'
#[pyfunction]
#[pyo3(signature = (profile, dt, moves, tf=0.0, duration=None, rule="memo", sync="time"))]
#[allow(clippy::too_many_arguments)]
fn plan(
    py: Python<'_>,
    profile: &str,
    dt: f64,
    moves: &Bound<'_, PyAny>,
    tf: f64,
    duration: Option<f64>,
    rule: &str,
    sync: &str,
) -> PyResult<Plan> {
    let timing = Request::timing_of(duration);
    let r = Request::of_call(profile, dt, moves, tf, rule, sync, timing)?;
    Plan::made(py, r)
}

/// The most values an `Online` argument is read for: one past the most
/// axes, so that a longer one is the library's wrong-count error.
const READ: usize = jm::MAX_AXES + 1;

/// numpy's ndarray type and its float64 descriptor, which numpy keeps for
/// as long as it is loaded (held here all the same): what an `Online`
/// argument is compared with to be read at once (see [`read_values`]).
struct NumpyKinds {
    ndarray: Py<PyAny>,
    float64: Py<PyAny>,
    /// Whether numpy's arrays have memory handlers (numpy 1.22 on).
    handlers: bool,
}

/// The memory handler numpy would allocate a new array's data with now.
enum Handler<'py> {
    /// numpy before 1.22: arrays have none.
    NoHandlers,
    Current(Bound<'py, PyAny>),
}

impl NumpyKinds {
    fn new(py: Python<'_>) -> NumpyKinds {
        use numpy::npyffi::{NpyTypes, PY_ARRAY_API};
        use numpy::Element;
        // SAFETY: the type object numpy's C API gives for ndarray is a
        // static type of numpy's module (a borrowed pointer, valid for as
        // long as numpy is loaded: for good, once imported); a new
        // reference to it is taken before it is kept.
        #[allow(unsafe_code)]
        let ndarray = unsafe {
            let ty = PY_ARRAY_API.get_type_object(py, NpyTypes::PyArray_Type);
            Bound::from_borrowed_ptr(py, ty.cast()).unbind()
        };
        // SAFETY: a function of numpy's C API every numpy has.
        #[allow(unsafe_code)]
        let version = unsafe { PY_ARRAY_API.PyArray_GetNDArrayCFeatureVersion(py) };
        NumpyKinds {
            ndarray,
            float64: f64::get_dtype(py).into_any().unbind(),
            // NPY_1_22_API_VERSION: the version that gave arrays handlers.
            handlers: version >= 0x0f,
        }
    }

    /// The memory handler of a new array now (numpy's context variable:
    /// what `PyArray_NewFromDescr` takes); None if numpy cannot say, its
    /// error cleared (a new array then reports it itself).
    fn handler<'py>(&self, py: Python<'py>) -> Option<Handler<'py>> {
        use numpy::npyffi::PY_ARRAY_API;
        if !self.handlers {
            return Some(Handler::NoHandlers);
        }
        // SAFETY: PyDataMem_GetHandler (numpy 1.22 on, checked above)
        // returns a new reference to the current handler, or null with a
        // Python exception set.
        #[allow(unsafe_code)]
        let h = unsafe { Bound::from_owned_ptr_or_opt(py, PY_ARRAY_API.PyDataMem_GetHandler(py)) };
        if h.is_none() {
            drop(PyErr::take(py));
        }
        h.map(Handler::Current)
    }

    /// `obj` as a 1-D float64 array if it is exactly numpy's ndarray, of
    /// one dimension and numpy's own float64 descriptor (what numpy's
    /// arrays of float64 have, and what this module makes): an array
    /// `obj.cast::<PyArray1<f64>>()` would take too.
    fn f64_vector<'a, 'py>(
        &self,
        obj: &'a Bound<'py, PyAny>,
    ) -> Option<&'a Bound<'py, PyArray1<f64>>> {
        if obj.get_type_ptr().cast() != self.ndarray.as_ptr() {
            return None;
        }
        // SAFETY: `obj`'s type is exactly ndarray, so it is a
        // PyArrayObject, whose `nd` and `descr` are read (the GIL held).
        #[allow(unsafe_code)]
        unsafe {
            let arr = obj.as_ptr().cast::<numpy::npyffi::PyArrayObject>();
            let ok = (*arr).nd == 1 && (*arr).descr.cast() == self.float64.as_ptr();
            ok.then(|| obj.cast_unchecked::<PyArray1<f64>>())
        }
    }
}

/// Where the numbers of an `Online` argument go: the `i`th into place
/// `i` (`i` < [`READ`]).
trait Sink {
    fn put(&mut self, i: usize, x: f64);
}

/// A limit's numbers, one per axis.
impl Sink for [f64; READ] {
    fn put(&mut self, i: usize, x: f64) {
        self[i] = x;
    }
}

/// Which of the three numbers of each axis's state an argument gives.
#[derive(Clone, Copy)]
enum StatePart {
    P,
    V,
    A,
}

impl StatePart {
    fn of(self, s: &jm::plan::State) -> f64 {
        match self {
            StatePart::P => s.p,
            StatePart::V => s.v,
            StatePart::A => s.a,
        }
    }
}

/// One part of each axis's state (the state now, or the target).
impl Sink for ([jm::plan::State; READ], StatePart) {
    fn put(&mut self, i: usize, x: f64) {
        let s = &mut self.0[i];
        match self.1 {
            StatePart::P => s.p = x,
            StatePart::V => s.v = x,
            StatePart::A => s.a = x,
        }
    }
}

/// Up to [`READ`] numbers of an `Online` argument into `buf`; returns how
/// many it has (a longer one is not read past the first [`READ`]). None is
/// `n` zeros, left as `buf` has them (zeros, all of them); otherwise as
/// [`Numbers::of`], lists and tuples read in place. The common cases are
/// read first, each as the general reading would read it but with the
/// fewest calls: an exact 1-D float64 ndarray (of numpy's own float64
/// descriptor), an exact float and an exact list of exact floats.
fn read_values(
    obj: Option<&Bound<'_, PyAny>>,
    what: &str,
    n: usize,
    buf: &mut impl Sink,
    kinds: &NumpyKinds,
) -> PyResult<usize> {
    let Some(obj) = obj else {
        return Ok(n);
    };
    if let Some(a) = kinds.f64_vector(obj) {
        return Ok(read_array(a, buf));
    }
    if let Ok(x) = obj.cast_exact::<PyFloat>() {
        buf.put(0, x.value());
        return Ok(1);
    }
    if let Ok(l) = obj.cast_exact::<PyList>() {
        if let Some(len) = read_floats(l, buf) {
            return Ok(len);
        }
    }
    if let Ok(l) = obj.cast::<PyList>() {
        for (i, x) in l.iter().take(READ).enumerate() {
            buf.put(i, x.extract()?);
        }
        return Ok(l.len());
    }
    if let Ok(t) = obj.cast::<PyTuple>() {
        for (i, x) in t.iter().take(READ).enumerate() {
            buf.put(i, x.extract()?);
        }
        return Ok(t.len());
    }
    match Numbers::of(obj, what)? {
        Numbers::One(x) => {
            buf.put(0, x);
            Ok(1)
        }
        Numbers::Many(a) => Ok(read_array(&a, buf)),
    }
}

/// An exact list's first [`READ`] items into `buf` if each is an exact
/// float (read as `extract` reads it; no Python code runs meanwhile, so
/// the list cannot change), and its length; None as soon as one is not.
fn read_floats(l: &Bound<'_, PyList>, buf: &mut impl Sink) -> Option<usize> {
    let len = l.len();
    for i in 0..len.min(READ) {
        // SAFETY: `i` < the list's length, so PyList_GetItem returns a
        // borrowed reference to its item; the list holds it while it is
        // read: no Python code runs in between (a type comparison and an
        // exact float's value).
        #[allow(unsafe_code)]
        let x = unsafe {
            let x = pyo3::ffi::PyList_GetItem(l.as_ptr(), i as pyo3::ffi::Py_ssize_t);
            if x.is_null() {
                // Not for an index in range; the general reading says.
                drop(PyErr::take(l.py()));
                return None;
            }
            if pyo3::ffi::Py_TYPE(x) != std::ptr::addr_of_mut!(pyo3::ffi::PyFloat_Type) {
                return None;
            }
            pyo3::ffi::PyFloat_AsDouble(x)
        };
        buf.put(i, x);
    }
    Some(len)
}

/// Up to [`READ`] elements of a 1-D float64 array into `buf`; returns its
/// length.
fn read_array(a: &Bound<'_, PyArray1<f64>>, buf: &mut impl Sink) -> usize {
    let (len, stride, base) = (a.len(), a.strides()[0], a.data().cast::<u8>());
    for i in 0..len.min(READ) {
        // SAFETY: element i < len of a 1-D numpy array is the float64 at
        // data + i * strides[0] bytes (any stride: negative, zero, not a
        // multiple of 8), read unaligned; the GIL held, the array's memory
        // cannot be freed meanwhile. numpy's own C code reads arrays so;
        // rust-numpy's borrow tracking (try_readonly) would cost more than
        // the update itself, and no array given to this module is ever
        // borrowed mutably by it.
        #[allow(unsafe_code)]
        let x = unsafe {
            base.offset(i as isize * stride)
                .cast::<f64>()
                .read_unaligned()
        };
        buf.put(i, x);
    }
    len
}

/// A wrong-count JmError told with `text` and the whole `count` as its
/// value (the library is given no more than [`READ`] values).
fn recount(py: Python<'_>, err: &PyErr, text: String, count: usize) {
    let v = err.value(py);
    let _ = v.setattr("args", (text,));
    let _ = v.setattr("value", count as f64);
}

/// A new 1-D float64 numpy array holding `xs`, made by numpy's C API
/// (the control loop's three small outputs: `numpy.empty` through Python
/// would cost more than the update itself). Memory numpy cannot have is
/// its MemoryError.
#[allow(unsafe_code)]
fn small_col<'py>(py: Python<'py>, xs: &[f64], kinds: &NumpyKinds) -> PyResult<Col<'py>> {
    use numpy::npyffi::{npy_intp, PY_ARRAY_API};
    let mut dims = [xs.len() as npy_intp];
    // SAFETY: PyArray_NewFromDescr with null strides and data allocates a
    // new C-contiguous array of `dims` of ndarray's own type and steals
    // the descriptor's reference (`into_ptr` hands over a new one); it
    // returns a new reference or null with a Python exception set, which
    // `from_owned_ptr_or_err` takes. The descriptor is float64's, so the
    // array is a PyArray1<f64>, and its `xs.len()` elements are ours alone
    // until it is returned.
    unsafe {
        let ptr = PY_ARRAY_API.PyArray_NewFromDescr(
            py,
            kinds.ndarray.as_ptr().cast(),
            kinds.float64.clone_ref(py).into_ptr().cast(),
            1,
            dims.as_mut_ptr(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            0,
            std::ptr::null_mut(),
        );
        let col = Bound::from_owned_ptr_or_err(py, ptr)?.cast_into_unchecked::<PyArray1<f64>>();
        std::ptr::copy_nonoverlapping(xs.as_ptr(), col.data(), xs.len());
        Ok(col)
    }
}

/// numpy's array object as its headers lay it out from numpy 1.22 on
/// (where arrays have memory handlers): the fields rust-numpy declares,
/// then the buffer protocol's cache and the handler that allocated the
/// data.
#[repr(C)]
struct ArrayWithHandler {
    fields: numpy::npyffi::PyArrayObject,
    _buffer_info: *mut std::ffi::c_void,
    mem_handler: *mut pyo3::ffi::PyObject,
}

/// One result array of `Online.update` kept by the planner, and the flags
/// numpy made it with.
struct Kept {
    array: Py<PyArray1<f64>>,
    flags: std::ffi::c_int,
}

/// The result arrays of an `Online`'s last two updates, kept so that a
/// set nothing else holds any more serves again in place of three new
/// arrays (numpy's allocation and freeing of them cost more than the
/// update itself). In a loop that feeds back each command, `p, v, a =
/// online.update(p, v, a, target)`, the set returned two cycles ago is the
/// one let go; the one returned last cycle is the loop's arguments.
#[derive(Default)]
struct Results {
    sets: [[Option<Kept>; 3]; 2],
    /// Which set the last update returned.
    last: usize,
}

impl Results {
    /// New 1-D float64 arrays holding the p, v and a of each of `next`
    /// (at most [`jm::MAX_AXES`]): the arrays of the set not returned
    /// last, each written in place where [`Results::unseen`] says nothing
    /// can tell it from a new one, else made anew (and that set's old
    /// array let go).
    fn fresh<'py>(
        &mut self,
        py: Python<'py>,
        next: &[jm::plan::State],
        kinds: &NumpyKinds,
    ) -> PyResult<(Col<'py>, Col<'py>, Col<'py>)> {
        let s = 1 - self.last;
        let n = next.len().min(jm::MAX_AXES);
        let handler = kinds.handler(py);
        let [p, v, a] = &mut self.sets[s];
        let one = |slot: &mut Option<Kept>, part: StatePart| -> PyResult<Col<'py>> {
            let mut col = [0.; jm::MAX_AXES];
            for (x, s) in col.iter_mut().zip(next) {
                *x = part.of(s);
            }
            let xs = &col[..n];
            if let Some(kept) = slot {
                if Self::unseen(kept, n, kinds, handler.as_ref()) {
                    let array = kept.array.bind(py);
                    // SAFETY: `unseen` holds. The planner's reference is
                    // the array's only one (count 1, no weak reference,
                    // not listed by the garbage collector), so no
                    // variable, view, memoryview, buffer or export reads
                    // it now or later except through what this returns;
                    // and it is a 1-D C-contiguous writeable float64 array
                    // of n elements owning its data (no base), so `data()`
                    // is n f64s of its own allocation. The GIL held (an
                    // abi3 build runs on no free-threaded Python), nothing
                    // else runs while they are written. What is returned
                    // is thus indistinguishable from a new array holding
                    // `xs`: numpy's type, shape, strides, descriptor,
                    // flags and memory handler for a new one.
                    #[allow(unsafe_code)]
                    unsafe {
                        std::ptr::copy_nonoverlapping(xs.as_ptr(), array.data(), n);
                    }
                    return Ok(array.clone());
                }
            }
            let array = small_col(py, xs, kinds)?;
            // SAFETY: a new PyArrayObject's flags, read with the GIL held.
            #[allow(unsafe_code)]
            let flags = unsafe { (*array.as_array_ptr()).flags };
            *slot = Some(Kept {
                array: array.clone().unbind(),
                flags,
            });
            Ok(array)
        };
        let out = (
            one(p, StatePart::P)?,
            one(v, StatePart::V)?,
            one(a, StatePart::A)?,
        );
        self.last = s;
        Ok(out)
    }

    /// Whether a kept array can be written again and returned as a new one
    /// without anything telling the difference: nothing holds it but this
    /// planner (its reference count is 1, the one `kept` has; a view, a
    /// memoryview, a buffer, a ctypes object or any variable would hold
    /// one more), nothing can reach it (no weak reference to it, and
    /// numpy's arrays are not tracked by the garbage collector, so
    /// `gc.get_objects` does not list it), and it is still what numpy made:
    /// ndarray itself, one dimension of `n` float64 elements 8 bytes apart,
    /// of numpy's own float64 descriptor, owning its data (no base), its
    /// flags as numpy set them (writeable, contiguous, aligned), and, where
    /// numpy has memory handlers, allocated by the handler a new array
    /// would be (`handler`; None where that cannot be told: not reused).
    fn unseen(kept: &Kept, n: usize, kinds: &NumpyKinds, handler: Option<&Handler>) -> bool {
        let ob = kept.array.as_ptr();
        // SAFETY: `ob` is a live object (`kept` holds a reference), read
        // with the GIL held: its reference count and type, then, once its
        // type is exactly ndarray, its PyArrayObject fields; its dimensions
        // and strides only when it has one dimension (numpy allocates one
        // of each per dimension); its memory handler only where numpy's
        // arrays have one (`handler` is `Handler::Current` only there). An
        // abi3 build runs on no free-threaded Python, so a reference count
        // of 1 with the GIL held cannot change while this planner is the
        // only holder.
        #[allow(unsafe_code)]
        unsafe {
            if pyo3::ffi::Py_REFCNT(ob) != 1
                || pyo3::ffi::Py_TYPE(ob).cast() != kinds.ndarray.as_ptr()
            {
                return false;
            }
            let arr = ob.cast::<numpy::npyffi::PyArrayObject>();
            let f = &*arr;
            let same = f.nd == 1
                && *f.dimensions == n as numpy::npyffi::npy_intp
                && *f.strides == 8
                && f.descr.cast() == kinds.float64.as_ptr()
                && f.base.is_null()
                && f.weakreflist.is_null()
                && f.flags == kept.flags
                && !f.data.is_null();
            same && match handler {
                Some(Handler::NoHandlers) => true,
                Some(Handler::Current(h)) => {
                    (*ob.cast::<ArrayWithHandler>()).mem_handler == h.as_ptr()
                }
                None => false,
            }
        }
    }
}

/// The online planner of a control loop (the Rust `jm::plan::Online`):
/// each cycle, `update` takes the axes' state and the target now and
/// returns the commanded state one `dt` later on the fastest plan to the
/// target, re-planning only when the state or the target leaves the
/// current plan.
///
///     >>> online = jm.Online("TylerB", 0.01, v_max=[0.67], a_max=[0.2])
///     >>> p, v, a = online.update(0.0, 0.0, 0.0, [1.0])
///     >>> for k in range(700):
///     ...     p, v, a = online.update(p, v, a, [1.0])
///     >>> p.tolist(), v.tolist(), online.replans
///     ([1.0], [0.0], 1)
#[pyclass(module = "jm")]
struct Online {
    inner: jm::plan::Online,
    profile: jm::Profile,
    dt: f64,
    kinds: NumpyKinds,
    results: Results,
}

#[pymethods]
impl Online {
    /// `v_max` and `a_max`: each axis's limits (1 to 6 axes, the same
    /// number of each; a number is one axis). Bad limits or `dt` raise the
    /// JmError the generator gives them.
    #[new]
    #[pyo3(signature = (profile, dt, v_max, a_max))]
    fn new(
        py: Python<'_>,
        profile: &str,
        dt: f64,
        v_max: &Bound<'_, PyAny>,
        a_max: &Bound<'_, PyAny>,
    ) -> PyResult<Online> {
        let pr = self::profile(profile)?;
        let kinds = NumpyKinds::new(py);
        let (mut vs, mut as_) = ([0.; READ], [0.; READ]);
        let nv = read_values(Some(v_max), "v_max", 0, &mut vs, &kinds)?;
        let na = read_values(Some(a_max), "a_max", 0, &mut as_, &kinds)?;
        if nv != na {
            return Err(PyValueError::new_err(format!(
                "v_max has {nv} values and a_max {na}: give one of each per axis"
            )));
        }
        let limits: Vec<jm::plan::Limits> = vs[..nv.min(READ)]
            .iter()
            .zip(&as_[..na.min(READ)])
            .map(|(&v_max, &a_max)| jm::plan::Limits { v_max, a_max })
            .collect();
        let inner = jm::plan::Online::new(pr, dt, &limits).map_err(|e| {
            let err = jm_err(py, e, jm::Entry::Calc);
            if nv > READ {
                // Read no further than one past the most axes: the whole count.
                let text = format!(
                    "{}: v_max and a_max have {nv} values: the most axes are {}",
                    e.code(jm::Entry::Calc).c_name(),
                    jm::MAX_AXES
                );
                recount(py, &err, text, nv);
            }
            err
        })?;
        Ok(Online {
            inner,
            profile: pr,
            dt,
            kinds,
            results: Results::default(),
        })
    }

    /// One control cycle: `p`, `v`, `a` are each axis's state now, `pf`,
    /// `vf`, `af` its target now (moving on at `vf` and `af`), each of
    /// n_axes numbers (None is zeros). Returns `(p, v, a)`, the commanded
    /// state one `dt` later, as new numpy float64 arrays of n_axes. A wrong
    /// count, a value that is not finite and a target faster than `v_max`
    /// raise JmError; after one the planner keeps its plan.
    ///
    /// The planner keeps its last two results, and writes one again in
    /// place of a new array once nothing else holds it (no variable, view,
    /// buffer or weak reference): a result counts one reference more than
    /// a new array (`ndarray.resize` in place needs `refcheck=False`), and
    /// a weak reference to one let go lives until the planner lets it go.
    ///
    /// >>> import jm
    /// >>> online = jm.Online("TylerB", 0.001, v_max=[0.67], a_max=[0.2])
    /// >>> p, v, a = online.update([0.0], [0.0], [0.0], [1.0])
    /// >>> bool(0.0 < p[0] < v[0] < a[0] < 0.2), online.replans
    /// (True, 1)
    /// >>> p, v, a = online.update(p, v, a, [1.0])  # on the plan: followed
    /// >>> online.replans
    /// 1
    #[pyo3(signature = (p, v, a, pf, vf=None, af=None))]
    #[allow(clippy::too_many_arguments)]
    fn update<'py>(
        &mut self,
        py: Python<'py>,
        p: Option<&Bound<'py, PyAny>>,
        v: Option<&Bound<'py, PyAny>>,
        a: Option<&Bound<'py, PyAny>>,
        pf: Option<&Bound<'py, PyAny>>,
        vf: Option<&Bound<'py, PyAny>>,
        af: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(Col<'py>, Col<'py>, Col<'py>)> {
        const NAMES: [&str; 6] = ["p", "v", "a", "pf", "vf", "af"];
        const PARTS: [StatePart; 3] = [StatePart::P, StatePart::V, StatePart::A];
        let n = self.inner.n_axes();
        let none = [jm::plan::State::default(); READ];
        let (mut current, mut target) = ((none, StatePart::P), (none, StatePart::P));
        let mut lens = [0; 6];
        for (k, obj) in [p, v, a, pf, vf, af].into_iter().enumerate() {
            let states = if k < 3 { &mut current } else { &mut target };
            states.1 = PARTS[k % 3];
            lens[k] = read_values(obj, NAMES[k], n, states, &self.kinds)?;
        }
        let (current, target) = (&current.0, &target.0);
        // A count other than n_axes is the library's error for it.
        let wrong = lens.iter().position(|&l| l != n);
        let count = |r: Range<usize>| match wrong {
            Some(k) if r.contains(&k) => lens[k].min(READ),
            _ => n,
        };
        let (nc, nt) = (count(0..3), count(3..6));
        let next = match self.inner.update(&current[..nc], &target[..nt]) {
            Ok(next) => next,
            Err(e) => {
                let err = jm_err(py, e, jm::Entry::Calc);
                if let Some(k) = wrong {
                    // Which argument, and its whole length.
                    let text = format!(
                        "{}: {} has {} values for the planner's {n} axes",
                        e.code(jm::Entry::Calc).c_name(),
                        NAMES[k],
                        lens[k]
                    );
                    recount(py, &err, text, lens[k]);
                }
                return Err(err);
            }
        };
        self.results.fresh(py, next, &self.kinds)
    }

    /// Number of axes.
    #[getter]
    fn n_axes(&self) -> usize {
        self.inner.n_axes()
    }
    /// The control period.
    #[getter]
    fn dt(&self) -> f64 {
        self.dt
    }
    /// The profile's name.
    #[getter]
    fn profile(&self) -> &str {
        self.profile.name()
    }
    /// How many times `update` has planned.
    #[getter]
    fn replans(&self) -> u64 {
        self.inner.replans()
    }
    /// The current plan's total time (0 before the first update).
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }
    /// The time on the current plan of the last command.
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }
    /// How long the current plan carries on, on each axis, the region of
    /// its shape that the previous plan was in (to a whole step), before
    /// its own regions start: 0 where it planned from the state alone.
    #[getter]
    fn carried(&self) -> Vec<f64> {
        (0..self.inner.n_axes())
            .map(|i| self.inner.carried(i))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Online(profile='{}', dt={}, n_axes={}, replans={}, time={}, duration={})",
            self.profile.name(),
            self.dt,
            self.inner.n_axes(),
            self.inner.replans(),
            self.inner.time(),
            self.inner.duration()
        )
    }
}

// ---- Input shapers (jm::shaper) -----------------------------------------
//
// A `jm.Shaper` is the library's shaper together with the modes it was
// designed for: one, or several for the convolution of shapers (`s1 * s2`,
// or a list given to `Move(shaper=...)`). The library's `ShaperError` is a
// ValueError with its message, after what was asked for.

/// A number for a message (`1.0`, `1e-100`), nan and inf spelt as Python
/// spells them.
fn num(x: f64) -> String {
    match x {
        _ if x.is_nan() => "nan".into(),
        f64::INFINITY => "inf".into(),
        f64::NEG_INFINITY => "-inf".into(),
        _ => format!("{x:?}"),
    }
}

/// The library's check of a mode: a ZV design (two impulses) checks the
/// period and the damping ratio exactly as every design does, and costs no
/// more than the check.
fn checked_mode(period: f64, zeta: f64) -> Result<Mode, ShaperError> {
    let mode = Mode { period, zeta };
    jm::shaper::Shaper::design(Design::Zv, mode).map(|_| mode)
}

/// The library's check of a vibration tolerance: an undamped EI design
/// (a closed form) checks it as every design does.
fn checked_vtol(vtol: f64) -> Result<f64, ShaperError> {
    let unit = Mode {
        period: 1.,
        zeta: 0.,
    };
    jm::shaper::Shaper::design(Design::Ei { vtol }, unit).map(|_| vtol)
}

/// A shaper error after the mode asked for, as a ValueError.
fn shaper_err(what: &str, period: f64, zeta: f64, e: ShaperError) -> PyErr {
    PyValueError::new_err(format!(
        "{what} for period {}, zeta {}: {e}",
        num(period),
        num(zeta)
    ))
}

/// The undamped period from `period=` (seconds) or `frequency=` (Hz):
/// exactly one of them.
fn period_of(period: Option<f64>, frequency: Option<f64>) -> PyResult<f64> {
    match (period, frequency) {
        (Some(p), None) => Ok(p),
        (None, Some(f)) if f > 0. && f.is_finite() => Ok(1. / f),
        (None, Some(f)) => Err(PyValueError::new_err(format!(
            "frequency {}: must be positive and finite",
            num(f)
        ))),
        (Some(_), Some(_)) => Err(PyValueError::new_err(
            "give period= or frequency=, not both",
        )),
        (None, None) => Err(PyValueError::new_err(
            "give period= (the undamped period, s) or frequency= (Hz)",
        )),
    }
}

/// The tolerated vibration of a design, for the EI family (None for the
/// others).
fn design_vtol(d: Design) -> Option<f64> {
    match d {
        Design::Ei { vtol } | Design::TwoHumpEi { vtol } | Design::ThreeHumpEi { vtol } => {
            Some(vtol)
        }
        _ => None,
    }
}

/// One mode a shaper was designed for.
#[derive(Clone, Copy)]
struct Part {
    design: Design,
    mode: Mode,
    /// The tolerance given with the design (`vtol=`): the EI family's design
    /// value, and every design's default band tolerance.
    tolerance: f64,
}

/// An input shaper: impulses at times from 0 with amplitudes summing to 1,
/// designed for one mode (jm.shaper) or the convolution of several (s1 *
/// s2: it cancels each of their modes; at most MAX_MODES in all). For a
/// convolved shaper name, design_period, zeta and vtol are tuples, one
/// entry per mode in the order they were convolved.
///
/// A Shaper is an immutable value: two are equal (==) when made for the
/// same designs, modes and tolerances in the same order (s1 * s2 and
/// s2 * s1 differ: their names' order does), equal shapers hash alike,
/// its repr is the call that makes it again, and it pickles and copies.
///
///     >>> zv = jm.shaper("zv", period=1.0)
///     >>> zv, zv.times.tolist(), zv.amplitudes.tolist()
///     (jm.shaper("zv", period=1.0, zeta=0.0), [0.0, 0.5], [0.5, 0.5])
///     >>> two = zv * jm.shaper("ei", period=0.4, vtol=0.1)
///     >>> two
///     jm.shaper("zv", period=1.0, zeta=0.0) * jm.shaper("ei", period=0.4, zeta=0.0, vtol=0.1)
///     >>> eval(repr(two)) == two, two.name
///     (True, ('zv', 'ei'))
#[pyclass(module = "jm", frozen)]
#[derive(Clone)]
struct Shaper {
    inner: jm::shaper::Shaper,
    /// The modes it cancels, in the order they were convolved (one or more).
    parts: Vec<Part>,
}

impl Shaper {
    /// The design `name` for a mode, `vtol` checked whatever the design.
    fn designed(name: &str, period: f64, zeta: f64, vtol: f64) -> PyResult<Shaper> {
        let d: Design = name
            .parse()
            .map_err(|e: jm::shaper::ParseDesignError| PyValueError::new_err(e.to_string()))?;
        Shaper::of_design(d, Mode { period, zeta }, vtol)
            .map_err(|e| shaper_err(d.name(), period, zeta, e))
    }

    /// The design `d` for `mode`, `vtol` checked whatever the design.
    fn of_design(d: Design, mode: Mode, vtol: f64) -> Result<Shaper, ShaperError> {
        checked_vtol(vtol)?;
        let design = d.with_vtol(vtol);
        Ok(Shaper {
            inner: jm::shaper::Shaper::design(design, mode)?,
            parts: vec![Part {
                design,
                mode,
                tolerance: vtol,
            }],
        })
    }

    /// The convolution of shapers (`Shaper::for_designs` of all their modes):
    /// at most `jm::shaper::MAX_MODES` modes in all.
    fn product<'a>(shapers: impl IntoIterator<Item = &'a Shaper>) -> PyResult<Shaper> {
        let parts: Vec<Part> = shapers
            .into_iter()
            .flat_map(|s| s.parts.iter().copied())
            .collect();
        let modes: Vec<(Design, Mode)> = parts.iter().map(|p| (p.design, p.mode)).collect();
        let inner = jm::shaper::Shaper::for_designs(&modes)
            .map_err(|e| PyValueError::new_err(format!("{} modes: {e}", modes.len())))?;
        Ok(Shaper { inner, parts })
    }

    /// `Move(shaper=...)`: a `jm.Shaper`, or an iterable of them (their
    /// convolution; at least one).
    fn of_argument(obj: &Bound<'_, PyAny>) -> PyResult<Shaper> {
        if let Ok(s) = obj.extract::<PyRef<'_, Shaper>>() {
            return Ok(s.clone());
        }
        let mut list = Vec::new();
        for item in obj.try_iter().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err("shaper= takes a jm.Shaper or a list of them")
        })? {
            list.push(item?.extract::<PyRef<'_, Shaper>>()?.clone());
            if list.len() > jm::shaper::MAX_MODES {
                break;
            }
        }
        if list.is_empty() {
            return Err(PyValueError::new_err(
                "shaper=[]: give a jm.Shaper or a list of 1 to 4 of them",
            ));
        }
        Shaper::product(&list)
    }

    /// The same designs, modes and tolerances, in the same order.
    fn same(&self, other: &Shaper) -> bool {
        self.parts.len() == other.parts.len()
            && self.parts.iter().zip(&other.parts).all(|(a, b)| {
                a.design == b.design
                    && a.mode.period == b.mode.period
                    && a.mode.zeta == b.mode.zeta
                    && a.tolerance == b.tolerance
            })
    }

    fn hash_into<H: Hasher>(&self, h: &mut H) {
        for p in &self.parts {
            p.design.name().hash(h);
            for x in [p.mode.period, p.mode.zeta, p.tolerance] {
                hash_num(x, h);
            }
            if let Some(v) = design_vtol(p.design) {
                hash_num(v, h);
            }
        }
    }

    /// The call `jm.shaper(...)` of one part: `vtol=` where it is the
    /// EI family's design value or not the default band tolerance.
    fn part_call(p: &Part) -> String {
        let v = match design_vtol(p.design) {
            Some(v) => format!(", vtol={}", num(v)),
            None if p.tolerance != jm::shaper::DEFAULT_VTOL => {
                format!(", vtol={}", num(p.tolerance))
            }
            None => String::new(),
        };
        format!(
            "jm.shaper({:?}, period={}, zeta={}{v})",
            p.design.name(),
            num(p.mode.period),
            num(p.mode.zeta)
        )
    }

    /// The single mode of a shaper designed for one, else None.
    fn single(&self) -> Option<Part> {
        match self.parts.as_slice() {
            [p] => Some(*p),
            _ => None,
        }
    }

    /// A figure all the parts share, else ValueError telling to give `arg`.
    fn common(&self, arg: &str, f: impl Fn(&Part) -> f64) -> PyResult<f64> {
        let first = f(&self.parts[0]);
        if self.parts.iter().all(|p| f(p) == first) {
            Ok(first)
        } else {
            Err(PyValueError::new_err(format!(
                "the modes of this convolved shaper differ in {arg}: give {arg}="
            )))
        }
    }

    /// The design mode a band or a sensitivity is relative to: the given
    /// one, or the shaper's own (a convolved shaper has none).
    fn relative_to(&self, period: Option<f64>, zeta: Option<f64>) -> PyResult<Mode> {
        let period = match (period, self.single()) {
            (Some(p), _) => p,
            (None, Some(p)) => p.mode.period,
            (None, None) => {
                return Err(PyValueError::new_err(
                    "a convolved shaper has several design modes: give period= (and zeta=)",
                ))
            }
        };
        let zeta = match zeta {
            Some(z) => z,
            None => self.common("zeta", |p| p.mode.zeta)?,
        };
        checked_mode(period, zeta).map_err(|e| shaper_err("the mode", period, zeta, e))
    }

    /// One figure per part: a float, or a tuple for a convolved shaper.
    fn per_part<'py, T: IntoPyObject<'py>>(
        &self,
        py: Python<'py>,
        f: impl Fn(&Part) -> T,
    ) -> PyResult<Bound<'py, PyAny>> {
        if let Some(p) = self.single() {
            return f(&p).into_bound_py_any(py);
        }
        let items = self
            .parts
            .iter()
            .map(|p| f(p).into_bound_py_any(py))
            .collect::<PyResult<Vec<_>>>()?;
        Ok(PyTuple::new(py, items)?.into_any())
    }
}

#[pymethods]
impl Shaper {
    /// The design's name (`jm.SHAPERS`); a tuple of them for a convolved
    /// shaper.
    #[getter]
    fn name<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.per_part(py, |p| p.design.name())
    }
    /// The undamped period it was designed for (s); a tuple for a
    /// convolved shaper.
    #[getter]
    fn design_period<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.per_part(py, |p| p.mode.period)
    }
    /// The damping ratio it was designed for; a tuple for a convolved shaper.
    #[getter]
    fn zeta<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.per_part(py, |p| p.mode.zeta)
    }
    /// The EI family's tolerated vibration at the mode (None for the other
    /// designs); a tuple for a convolved shaper.
    #[getter]
    fn vtol<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.per_part(py, |p| design_vtol(p.design))
    }
    /// The single-mode shapers it is the convolution of (itself alone for
    /// a shaper of one mode).
    #[getter]
    fn parts(&self) -> PyResult<Vec<Shaper>> {
        self.parts
            .iter()
            .map(|p| {
                Shaper::of_design(p.design, p.mode, p.tolerance)
                    .map_err(|e| shaper_err(p.design.name(), p.mode.period, p.mode.zeta, e))
            })
            .collect()
    }
    /// The impulse times (s, from 0), a float64 array.
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Col<'py> {
        PyArray1::from_slice(py, self.inner.times())
    }
    /// The impulse amplitudes (summing to 1), a float64 array.
    #[getter]
    fn amplitudes<'py>(&self, py: Python<'py>) -> Col<'py> {
        PyArray1::from_slice(py, self.inner.amplitudes())
    }
    /// The time of the last impulse (s): the time the shaper adds to a move.
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }
    /// The sum of the amplitudes' magnitudes: 1 for positive impulses;
    /// above 1 (quarter-cycle Posicast) the shaped move gets 1/gain of
    /// the limits.
    #[getter]
    fn gain(&self) -> f64 {
        self.inner.gain()
    }
    /// The amplitude-weighted mean impulse time (s).
    #[getter]
    fn centroid(&self) -> f64 {
        self.inner.centroid()
    }

    /// The vibration a shaped step leaves at an actual mode, as a fraction
    /// of the unshaped step's: undamped `period` (s) and damping ratio
    /// `zeta` (default the design's; a convolved shaper's modes must share
    /// it, else give it). ValueError for a period or zeta the designs refuse.
    ///
    ///     >>> zv = jm.shaper("zv", period=1.0)
    ///     >>> zv.residual(1.0) < 1e-12, round(zv.residual(1.1), 4)
    ///     (True, 0.1423)
    #[pyo3(signature = (period, zeta=None))]
    fn residual(&self, period: f64, zeta: Option<f64>) -> PyResult<f64> {
        let zeta = match zeta {
            Some(z) => z,
            None => self.common("zeta", |p| p.mode.zeta)?,
        };
        let mode =
            checked_mode(period, zeta).map_err(|e| shaper_err("residual", period, zeta, e))?;
        Ok(self.inner.residual(mode))
    }

    /// `(low, high)`: the ratios of actual to design frequency around 1
    /// within which the vibration stays at or below `vtol` (default the
    /// `vtol` the shaper was made with), capped at 10; None where it
    /// exceeds it at the design mode itself. Relative to the design mode,
    /// or to `period` and `zeta` (a convolved shaper needs period=).
    ///
    ///     >>> low, high = jm.shaper("zv", period=1.0).band()
    ///     >>> round(low, 4), round(high, 4)
    ///     (0.9682, 1.0318)
    #[pyo3(signature = (vtol=None, period=None, zeta=None))]
    fn band(
        &self,
        py: Python<'_>,
        vtol: Option<f64>,
        period: Option<f64>,
        zeta: Option<f64>,
    ) -> PyResult<Option<(f64, f64)>> {
        let mode = self.relative_to(period, zeta)?;
        let vtol = match vtol {
            Some(v) => v,
            None => self.common("vtol", |p| p.tolerance)?,
        };
        checked_vtol(vtol)
            .map_err(|e| PyValueError::new_err(format!("band for vtol {}: {e}", num(vtol))))?;
        Ok(py.detach(|| self.inner.band(mode, vtol)))
    }

    /// The vibration (as `residual`) at each ratio of actual to design
    /// frequency in `ratios`, a float64 array of the ratios' shape: a
    /// number (as [number]) or any array-like of numbers (a list, nested
    /// ones, a numpy array of any shape). Relative to the design mode, or
    /// to `period` and `zeta` (a convolved shaper needs period=). A ratio
    /// whose period the designs refuse (not positive, not finite) is a
    /// ValueError; Ctrl-C stops it (KeyboardInterrupt).
    ///
    ///     >>> s = jm.shaper("zv", period=1.0).sensitivity([[1.0, 1.1], [0.9, 2.0]])
    ///     >>> s.shape, s.round(4).tolist()
    ///     ((2, 2), [[0.0, 0.1564], [0.1564, 1.0]])
    #[pyo3(signature = (ratios, period=None, zeta=None))]
    fn sensitivity<'py>(
        &self,
        py: Python<'py>,
        ratios: &Bound<'py, PyAny>,
        period: Option<f64>,
        zeta: Option<f64>,
    ) -> PyResult<Cube<'py>> {
        let mode = self.relative_to(period, zeta)?;
        let given = Values::of(ratios, "ratios")?;
        let n = given.len();
        let out: Cube<'py> = new_array(py, &given.shape)?;
        {
            let mut w = out.try_readwrite()?;
            let vs = w.as_slice_mut()?;
            let mut rs = given.numbers();
            let walk = by_chunks(py, n, |r| {
                for (j, ratio) in r.zip(rs.by_ref()) {
                    if !(ratio > 0. && ratio.is_finite()) {
                        return Err((
                            ratio,
                            "an actual/design frequency ratio must be positive and finite"
                                .to_string(),
                        ));
                    }
                    checked_mode(mode.period / ratio, mode.zeta)
                        .map_err(|e| (ratio, e.to_string()))?;
                    vs[j] = self.inner.sensitivity(mode, &[ratio])[0];
                }
                Ok(())
            })?;
            if let Err((ratio, e)) = walk {
                return Err(PyValueError::new_err(format!("ratio {}: {e}", num(ratio))));
            }
        }
        Ok(out)
    }

    /// The convolution of two shapers: one that cancels the modes of both
    /// (at most 4 modes in all, else ValueError).
    ///
    ///     >>> s = jm.shaper("zv", period=1.0) * jm.shaper("zv", period=0.5)
    ///     >>> s.name, s.times.tolist()
    ///     (('zv', 'zv'), [0.0, 0.25, 0.5, 0.75])
    fn __mul__(&self, other: PyRef<'_, Shaper>) -> PyResult<Shaper> {
        Shaper::product([self, &*other])
    }

    fn __richcmp__(
        &self,
        py: Python<'_>,
        other: &Bound<'_, PyAny>,
        op: CompareOp,
    ) -> PyResult<Py<PyAny>> {
        compare::<Shaper>(py, other, op, |o| self.same(o))
    }

    fn __hash__(&self) -> u64 {
        hash_of(|h| self.hash_into(h))
    }

    /// Pickles as the calls that make it: `jm.shaper(...)` for one mode,
    /// `jm._native._shaper_product(parts)` for a convolution.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let native = py.import("jm._native")?;
        if let Some(p) = self.single() {
            let args = (
                p.design.name(),
                p.mode.period,
                None::<f64>,
                p.mode.zeta,
                p.tolerance,
            )
                .into_pyobject(py)?;
            return PyTuple::new(py, [native.getattr("shaper")?, args.into_any()]);
        }
        let parts = PyTuple::new(py, self.parts()?)?;
        let args = PyTuple::new(py, [parts])?;
        PyTuple::new(py, [native.getattr("_shaper_product")?, args.into_any()])
    }

    /// An immutable value is its own copy.
    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }
    fn __deepcopy__<'py>(slf: Bound<'py, Self>, _memo: &Bound<'py, PyAny>) -> Bound<'py, Self> {
        slf
    }

    fn __repr__(&self) -> String {
        self.parts
            .iter()
            .map(Shaper::part_call)
            .collect::<Vec<_>>()
            .join(" * ")
    }
}

/// The shaper `name` (one of `jm.SHAPERS`) for the mode of undamped
/// `period` (s) or `frequency` (Hz; exactly one of the two) and damping
/// ratio `zeta`; `vtol` is the EI family's tolerated vibration and every
/// shaper's default band tolerance. ValueError for an unknown name (the
/// message lists the names) or a mode, tolerance or design the library
/// refuses.
///
/// The default `vtol`, 0.05, is the library's `DEFAULT_VTOL` (the command
/// line's default; the tests compare them).
///
///     >>> zvd = jm.shaper("zvd", frequency=2.0)
///     >>> zvd.name, zvd.design_period, zvd.times.tolist(), zvd.amplitudes.tolist()
///     ('zvd', 0.5, [0.0, 0.25, 0.5], [0.25, 0.5, 0.25])
#[pyfunction]
#[pyo3(signature = (name, period=None, frequency=None, zeta=0.0, vtol=0.05))]
fn shaper(
    name: &str,
    period: Option<f64>,
    frequency: Option<f64>,
    zeta: f64,
    vtol: f64,
) -> PyResult<Shaper> {
    Shaper::designed(name, period_of(period, frequency)?, zeta, vtol)
}

/// The convolution of the single-mode shapers `parts`, in order: how a
/// convolved shaper unpickles (Shaper.__reduce__).
#[pyfunction]
#[pyo3(name = "_shaper_product")]
fn shaper_product(parts: Vec<PyRef<'_, Shaper>>) -> PyResult<Shaper> {
    Shaper::product(parts.iter().map(|s| &**s))
}

/// Every design for one mode, in the order of `jm.SHAPERS` (`jm shapers`'
/// table); None in the place of an EI design that does not exist at this
/// damping. ValueError as `jm.shaper` for the mode or the tolerance.
///
///     >>> table = jm.shapers(period=1.0)
///     >>> [s.name for s in table][:3] == list(jm.SHAPERS[:3]), table[0].duration
///     (True, 0.5)
#[pyfunction]
#[pyo3(signature = (period=None, frequency=None, zeta=0.0, vtol=0.05))]
fn shapers(
    period: Option<f64>,
    frequency: Option<f64>,
    zeta: f64,
    vtol: f64,
) -> PyResult<Vec<Option<Shaper>>> {
    let period = period_of(period, frequency)?;
    let mode = Mode { period, zeta };
    checked_mode(period, zeta).map_err(|e| shaper_err("shapers", period, zeta, e))?;
    checked_vtol(vtol).map_err(|e| shaper_err("shapers", period, zeta, e))?;
    Design::ALL
        .iter()
        .map(|&d| match Shaper::of_design(d, mode, vtol) {
            Ok(s) => Ok(Some(s)),
            Err(ShaperError::NoDesign) => Ok(None),
            Err(e) => Err(shaper_err(d.name(), period, zeta, e)),
        })
        .collect()
}

/// A pair `(low, high)` from any sequence of two numbers.
fn pair(arg: &str, obj: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
    match obj.extract::<Vec<f64>>()?.as_slice() {
        &[lo, hi] => Ok((lo, hi)),
        other => Err(PyValueError::new_err(format!(
            "{arg}: give two numbers (low, high), not {}",
            other.len()
        ))),
    }
}

/// The robust choice (`jm::shaper::robust`, `jm shapers --range`): the
/// shortest shaper of any design whose vibration stays within `vtol` at
/// every period of `period_range` (pmin, pmax) and every damping of
/// `zeta_range` (zmin, zmax; default undamped), with its design period
/// anywhere, inside or outside the range. `(shaper, worst)`: the shaper and
/// the largest vibration it leaves over the ranges (checked at 1001 periods
/// and the dampings' ends and middle); None when no design covers them.
/// ValueError for ranges that are not `0 < pmin < pmax`, `0 <= zmin <= zmax
/// < 1`, or a `vtol` outside (0, 1). The ranges are any sequences of two
/// numbers (tuples, lists, numpy arrays).
///
///     >>> s, worst = jm.robust((0.9, 1.1))
///     >>> s.name, round(s.design_period, 4), worst <= 0.05 + 1e-13
///     ('ei', 0.8803, True)
///     >>> jm.robust([0.1, 1.0]) is None
///     True
#[pyfunction]
#[pyo3(signature = (period_range, zeta_range=None, vtol=0.05))]
fn robust(
    py: Python<'_>,
    period_range: &Bound<'_, PyAny>,
    zeta_range: Option<&Bound<'_, PyAny>>,
    vtol: f64,
) -> PyResult<Option<(Shaper, f64)>> {
    let periods = pair("period_range", period_range)?;
    let zetas = zeta_range
        .map(|z| pair("zeta_range", z))
        .transpose()?
        .unwrap_or((0., 0.));
    let chosen = py
        .detach(|| jm::shaper::robust(periods, zetas, vtol))
        .map_err(|e| {
            PyValueError::new_err(format!(
                "robust for periods ({}, {}), zeta ({}, {}), vtol {}: {e}",
                num(periods.0),
                num(periods.1),
                num(zetas.0),
                num(zetas.1),
                num(vtol)
            ))
        })?;
    Ok(chosen.map(|r| {
        let part = Part {
            design: r.design,
            mode: r.design_mode,
            tolerance: vtol,
        };
        let s = Shaper {
            inner: r.shaper,
            parts: vec![part],
        };
        (s, r.worst)
    }))
}

/// Registers the shaper API in `jm._native`.
fn add_shapers(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Shaper>()?;
    m.add_function(wrap_pyfunction!(shaper, m)?)?;
    m.add_function(wrap_pyfunction!(shapers, m)?)?;
    m.add_function(wrap_pyfunction!(robust, m)?)?;
    m.add_function(wrap_pyfunction!(shaper_product, m)?)?;
    let names: Vec<&str> = Design::ALL.iter().map(|d| d.name()).collect();
    m.add("SHAPERS", PyTuple::new(m.py(), names)?)?;
    m.add("MAX_MODES", jm::shaper::MAX_MODES)?;
    Ok(())
}

// ---- end of input shapers -----------------------------------------------

/// The mode of a spring-mass plant: period and damping ratio, from a
/// period or a frequency and a damping ratio zeta or the memo's log
/// decrement qd (default undamped). An immutable value: == compares
/// period and zeta, equal plants hash alike, its repr is the call that
/// makes it again, and it pickles and copies.
///
///     >>> p = jm.sim.Plant(frequency=2.0, qd=0.05)
///     >>> p.period, round(p.zeta, 6)
///     (0.5, 0.007958)
///     >>> eval(repr(p)) == p
///     True
#[pyclass(module = "jm.sim", frozen)]
#[derive(Clone, Copy)]
struct Plant {
    inner: jm::sim::Plant,
}

#[pymethods]
impl Plant {
    /// From a period or a frequency, and a damping ratio `zeta` or the
    /// memo's log decrement `qd` (default undamped).
    #[new]
    #[pyo3(signature = (period=None, frequency=None, zeta=None, qd=None))]
    fn new(
        period: Option<f64>,
        frequency: Option<f64>,
        zeta: Option<f64>,
        qd: Option<f64>,
    ) -> PyResult<Plant> {
        let period = match (period, frequency) {
            (Some(p), None) => p,
            (None, Some(f)) => 1. / f,
            _ => {
                return Err(PyValueError::new_err(
                    "give period or frequency (one of them)",
                ))
            }
        };
        let zeta = match (zeta, qd) {
            (Some(z), None) => z,
            (None, Some(q)) => q / (2. * std::f64::consts::PI),
            (None, None) => 0.,
            _ => return Err(PyValueError::new_err("give zeta or qd, not both")),
        };
        jm::sim::Plant::new(jm::Mode::new(period, zeta))
            .map(|inner| Plant { inner })
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }
    #[getter]
    fn period(&self) -> f64 {
        self.inner.period()
    }
    #[getter]
    fn zeta(&self) -> f64 {
        self.inner.zeta()
    }
    fn __richcmp__(
        &self,
        py: Python<'_>,
        other: &Bound<'_, PyAny>,
        op: CompareOp,
    ) -> PyResult<Py<PyAny>> {
        compare::<Plant>(py, other, op, |o| {
            (self.inner.period(), self.inner.zeta()) == (o.inner.period(), o.inner.zeta())
        })
    }

    fn __hash__(&self) -> u64 {
        hash_of(|h| {
            hash_num(self.inner.period(), h);
            hash_num(self.inner.zeta(), h);
        })
    }

    /// Pickles as `jm.sim.Plant(period=..., zeta=...)`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let args = (self.inner.period(), None::<f64>, self.inner.zeta()).into_pyobject(py)?;
        PyTuple::new(py, [py.get_type::<Plant>().into_any(), args.into_any()])
    }

    /// An immutable value is its own copy.
    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }
    fn __deepcopy__<'py>(slf: Bound<'py, Self>, _memo: &Bound<'py, PyAny>) -> Bound<'py, Self> {
        slf
    }

    fn __repr__(&self) -> String {
        format!(
            "jm.sim.Plant(period={}, zeta={})",
            lit(self.inner.period()),
            lit(self.inner.zeta())
        )
    }
}

fn response(t: &Trajectory, axis: usize, plant: &Plant) -> PyResult<jm::sim::Response> {
    jm::sim::Response::of(&t.inner, axis, plant.inner).ok_or_else(|| {
        PyValueError::new_err(format!(
            "axis {axis}: the trajectory has {} axes",
            t.inner.axes().len()
        ))
    })
}

/// The ringing figures of one axis on a plant: duration, peak_during,
/// peak_after, ringing, offset, amplitude and vs_unshaped (jm simulate
/// --json), of any trajectory: plain, Posicast or shaped
/// (`Move(shaper=...)`). `vs_unshaped` is the residual vibration as
/// shapers define it, the amplitude relative to the same move's without
/// its shaper or Posicast (1 for a plain move), None where that move
/// leaves no vibration.
///
///     >>> step = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)
///     >>> plant = jm.sim.Plant(period=1.0)
///     >>> plain = jm.sim.residuals(jm.fastest("TylerA", 0.02, [step]), plant)
///     >>> pc = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, posicast=(1.0, 0.0))
///     >>> shaped = jm.sim.residuals(jm.fastest("TylerA", 0.02, [pc]), plant)
///     >>> plain["ringing"] > 5e-3, shaped["ringing"] < 1e-12, plain["vs_unshaped"]
///     (True, True, 1.0)
#[pyfunction]
#[pyo3(signature = (trajectory, plant, axis=0, periods_after=5.0))]
fn residuals<'py>(
    py: Python<'py>,
    trajectory: PyRef<'_, Trajectory>,
    plant: PyRef<'_, Plant>,
    axis: usize,
    periods_after: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let _ = response(&trajectory, axis, &plant)?;
    let g = &trajectory.request.generator;
    let unshaped = g
        .unshaped(axis, trajectory.inner.duration())
        .map_err(|e| jm_err(py, e, g.entry()))?;
    let r = jm::sim::Residuals::of(&trajectory.inner, axis, plant.inner, periods_after)
        .and_then(|r| r.versus(&unshaped, 0, plant.inner))
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let d = PyDict::new(py);
    for (k, v) in [
        ("duration", r.duration),
        ("peak_during", r.peak_during),
        ("peak_after", r.peak_after),
        ("ringing", r.ringing),
        ("offset", r.offset),
        ("periods_after", r.periods_after),
        ("amplitude", r.amplitude),
    ] {
        d.set_item(k, v)?;
    }
    d.set_item("vs_unshaped", r.vs_unshaped)?;
    Ok(d)
}

/// The mass `x` and the command `y` of one axis at `times`, simulated
/// exactly (from rest relative to the command before the start), each a
/// float64 array of the times' shape: a number (as [number]) or any
/// array-like of numbers (a list, nested ones, a numpy array of any
/// shape). A time that is not finite raises ValueError; arrays that cannot
/// be allocated raise MemoryError; Ctrl-C stops it (KeyboardInterrupt).
///
///     >>> t = jm.fastest("TylerA", 0.02, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
///     >>> x, y = jm.sim.respond(t, jm.sim.Plant(period=1.0), [0.0, 20.0])
///     >>> x.shape, float(y[0]), float(y[1]), abs(float(x[1]) - 1.0) < 0.01
///     ((2,), 0.0, 1.0, True)
#[pyfunction]
#[pyo3(signature = (trajectory, plant, times, axis=0))]
fn respond<'py>(
    py: Python<'py>,
    trajectory: PyRef<'_, Trajectory>,
    plant: PyRef<'_, Plant>,
    times: &Bound<'py, PyAny>,
    axis: usize,
) -> PyResult<(Cube<'py>, Cube<'py>)> {
    let r = response(&trajectory, axis, &plant)?;
    let given = Values::of(times, "times")?;
    let n = given.len();
    let (x, y): (Cube<'py>, Cube<'py>) =
        (new_array(py, &given.shape)?, new_array(py, &given.shape)?);
    {
        let (mut xw, mut yw) = (x.try_readwrite()?, y.try_readwrite()?);
        let (xs, ys) = (xw.as_slice_mut()?, yw.as_slice_mut()?);
        let first = trajectory.inner.t_first();
        let mut ts = given.numbers();
        let walk = by_chunks(py, n, |rg| {
            for (j, t) in rg.zip(ts.by_ref()) {
                if !t.is_finite() {
                    return Err(());
                }
                let s = r.at(t.max(first));
                (xs[j], ys[j]) = (s.x, s.y);
            }
            Ok(())
        })?;
        if walk.is_err() {
            return Err(PyValueError::new_err("times must be finite"));
        }
    }
    Ok((x, y))
}

/// A file's text through the library's bounded reader: at most `limit`
/// bytes (`jm.hirdls.MAX_CONFIG_BYTES` for a configuration,
/// `MAX_TABLE_BYTES` for a scan table), a larger file a ValueError naming
/// it and the limit, read no further than one byte past it; memory that
/// cannot be had is a MemoryError.
fn read_limited(path: &str, limit: u64) -> PyResult<String> {
    // A file's text passed where its path is meant: say so, not echo it.
    if path.contains('\n') {
        return Err(PyValueError::new_err(format!(
            "expected a path to a file, got text of {} lines (write it to a file and pass the path)",
            path.lines().count()
        )));
    }
    jm::hirdls::read_text(path, limit).map_err(|e| match e {
        jm::hirdls::ReadError::OutOfMemory { .. } => PyMemoryError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    })
}

/// A scan table's text.
fn read(path: &str) -> PyResult<String> {
    read_limited(path, jm::hirdls::MAX_TABLE_BYTES)
}

/// A configuration file's text.
fn read_config(path: &str) -> PyResult<String> {
    read_limited(path, jm::hirdls::MAX_CONFIG_BYTES)
}

/// A motion that could not be built: MemoryError where its memory could
/// not be had, else ValueError.
fn motion_err(e: jm::hirdls::InputError) -> PyErr {
    if e.is_out_of_memory() {
        PyMemoryError::new_err(e.to_string())
    } else {
        PyValueError::new_err(e.to_string())
    }
}

fn hirdls_config(path: &str) -> PyResult<jm::hirdls::CheckedConfig> {
    let text = read_config(path)?;
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(&text);
    let c: jm::hirdls::Config = toml::from_str(text).map_err(|e| {
        PyValueError::new_err(format!("{path}: {}", e.message().replace('\n', " ")))
    })?;
    c.check().map_err(|e| {
        let key = e.location.trim_start_matches("config ");
        PyValueError::new_err(format!("{path}: `{key}` {}", e.reason))
    })
}

fn hirdls_profile(name: &str) -> PyResult<jm::hirdls::AccelProfile> {
    match name {
        "const" => Ok(jm::hirdls::AccelProfile::Constant),
        "sine-bell" => Ok(jm::hirdls::AccelProfile::SineBell),
        "versine" => Ok(jm::hirdls::AccelProfile::Versine),
        _ => Err(PyValueError::new_err(format!(
            "profile {name:?}: expected \"const\", \"sine-bell\" or \"versine\""
        ))),
    }
}

fn hirdls_table(path: &str, cfg: &jm::hirdls::Config) -> PyResult<jm::hirdls::ScanTable> {
    jm::hirdls::ScanTable::from_csv(cfg.initial, &read(path)?)
        .map_err(|e| PyValueError::new_err(format!("{path}: {e}")))
}

/// A configuration that judges nothing, for a pretest without one: each
/// axis's limits at the numeric domain's edge (`DOMAIN_MAX`) and no motor
/// loss (no resistance, inertia or spring), the initial state a
/// configuration's default (at rest at 0). The report's motion (peaks,
/// extreme travel) does not depend on the limits or the motor model.
fn judging_nothing(initial: jm::hirdls::MirrorState) -> PyResult<jm::hirdls::CheckedConfig> {
    let edge = jm::problem::DOMAIN_MAX;
    let mut axis = jm::hirdls::AxisConfig::example();
    (axis.min, axis.max, axis.rate_max, axis.accel_max) = (-edge, edge, edge, edge);
    (axis.inertia, axis.resistance, axis.spring) = (0., 0., 0.);
    (axis.neutral, axis.safe) = (0., 0.);
    jm::hirdls::Config {
        initial,
        az: axis,
        el: axis,
    }
    .check()
    .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The pretest report as JSON text: with a configuration, `jm scan check
/// --json`'s; without one (`config_path` None), its motion alone, the
/// report without what needs the configuration (the violations, each
/// axis's avg_power), from `initial` `(az, el, az_rate, el_rate)` (at
/// rest at 0 when None); with one, `initial` must be None (its `[initial]`
/// is the start).
#[pyfunction]
#[pyo3(signature = (csv_path, config_path, profile="const", initial=None))]
fn hirdls_pretest_json<'py>(
    py: Python<'py>,
    csv_path: &str,
    config_path: Option<&str>,
    profile: &str,
    initial: Option<(f64, f64, f64, f64)>,
) -> PyResult<Bound<'py, PyString>> {
    let cfg = match (config_path, initial) {
        (Some(path), None) => hirdls_config(path)?,
        (Some(path), Some(_)) => {
            return Err(PyValueError::new_err(format!(
                "initial: {path} gives the start in its [initial]; give the start there or \
                 pretest without the configuration"
            )))
        }
        (None, s) => {
            let (az, el, az_rate, el_rate) = s.unwrap_or_default();
            judging_nothing(jm::hirdls::MirrorState {
                az,
                el,
                az_rate,
                el_rate,
            })?
        }
    };
    let t = hirdls_table(csv_path, &cfg)?;
    let r = jm::hirdls::Report::new(&t, &cfg, hirdls_profile(profile)?).map_err(|e| {
        match config_path {
            Some(_) => PyValueError::new_err(e.to_string()),
            // Without a configuration only the table's numbers can be at fault.
            None => PyValueError::new_err(format!("{csv_path}: {}", e.reason)),
        }
    })?;
    let mut j = r.json().map_err(PyValueError::new_err)?;
    if config_path.is_none() {
        if let Some(report) = j.as_object_mut() {
            report.shift_remove("violations");
            if let Some(axes) = report.get_mut("axes").and_then(|a| a.as_object_mut()) {
                for (_, axis) in axes.iter_mut() {
                    if let Some(axis) = axis.as_object_mut() {
                        axis.shift_remove("avg_power");
                    }
                }
            }
        }
    }
    json_text(py, &j)
}

/// A JSON value as compact Python text (as `serde_json::to_string` writes
/// it), through [`Text`].
fn json_text<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyString>> {
    let mut out = Text::new(py);
    let written = serde_json::to_writer(&mut out, v);
    out.into_str(written)
}

/// The safing plan as JSON text (jm scan safe --json), from a state or
/// from a time during a table.
#[pyfunction]
#[pyo3(signature = (config_path, state=None, table=None, at=None, profile="const"))]
fn hirdls_safe_json<'py>(
    py: Python<'py>,
    config_path: &str,
    state: Option<(f64, f64, f64, f64)>,
    table: Option<&str>,
    at: Option<f64>,
    profile: &str,
) -> PyResult<Bound<'py, PyString>> {
    let cfg = hirdls_config(config_path)?;
    let p = hirdls_profile(profile)?;
    let err = |e: jm::hirdls::InputError| PyValueError::new_err(e.to_string());
    let plan = match (state, table, at) {
        (Some((az, el, az_rate, el_rate)), None, None) => {
            let s = jm::hirdls::MirrorState {
                az,
                el,
                az_rate,
                el_rate,
            };
            jm::hirdls::SafingPlan::from_state(s, 0., &cfg, p).map_err(err)?
        }
        (None, Some(path), Some(t)) => {
            let m =
                jm::hirdls::Motion::try_new(&hirdls_table(path, &cfg)?, p).map_err(motion_err)?;
            jm::hirdls::SafingPlan::during(&m, t, &cfg).map_err(err)?
        }
        _ => {
            return Err(PyValueError::new_err(
                "give state=(az, el, az_rate, el_rate), or table= with at=",
            ))
        }
    };
    let v = plan.json(&cfg).map_err(PyValueError::new_err)?;
    json_text(py, &v)
}

/// The interpolated motion sampled at `rate` (jm scan sample): a dict of
/// numpy arrays t, az, az_rate, az_accel, el, el_rate, el_accel. Arrays
/// that cannot be allocated raise MemoryError; Ctrl-C stops it
/// (KeyboardInterrupt).
#[pyfunction]
#[pyo3(signature = (csv_path, config_path, rate, profile="const"))]
fn hirdls_sample<'py>(
    py: Python<'py>,
    csv_path: &str,
    config_path: &str,
    rate: f64,
    profile: &str,
) -> PyResult<Bound<'py, PyDict>> {
    const KEYS: [&str; 7] = [
        "t", "az", "az_rate", "az_accel", "el", "el_rate", "el_accel",
    ];
    let cfg = hirdls_config(config_path)?;
    let m = jm::hirdls::Motion::try_new(&hirdls_table(csv_path, &cfg)?, hirdls_profile(profile)?)
        .map_err(motion_err)?;
    let err = |e: jm::hirdls::InputError| PyValueError::new_err(e.to_string());
    let n = m.sample_count(rate).map_err(err)?;
    let mut rows = m.samples(rate).map_err(err)?;
    let cols = KEYS
        .iter()
        .map(|_| new_array(py, &[n]))
        .collect::<PyResult<Vec<Col<'py>>>>()?;
    {
        let mut ws = cols
            .iter()
            .map(|c| c.try_readwrite())
            .collect::<Result<Vec<_>, _>>()?;
        let mut outs = ws
            .iter_mut()
            .map(|w| w.as_slice_mut())
            .collect::<Result<Vec<_>, _>>()?;
        let walk = by_chunks(py, n, |r| {
            for j in r {
                let Some((t, az, el)) = rows.next() else {
                    return Err(j);
                };
                let row = [t, az.angle, az.rate, az.accel, el.angle, el.rate, el.accel];
                for (out, x) in outs.iter_mut().zip(row) {
                    out[j] = x;
                }
            }
            Ok(())
        })?;
        if let Err(j) = walk {
            return Err(PyValueError::new_err(format!(
                "the motion gave {j} of its {n} samples"
            )));
        }
    }
    let d = PyDict::new(py);
    for (k, c) in KEYS.iter().zip(cols) {
        d.set_item(k, c)?;
    }
    Ok(d)
}

// The modes of a measurement and the recommended shaper (jm::identify).

/// One identified mode (`jm.identify(...).modes`): frequency, period,
/// zeta, their uncertainties and the method reported.
///
///     >>> t = np.arange(0.0, 30.0, 0.01)
///     >>> decay = np.exp(-0.02 * 2 * np.pi * t) * np.cos(2 * np.pi * t * np.sqrt(1 - 0.02**2))
///     >>> mode = jm.identify(t, decay).modes[0]
///     >>> round(mode.period, 3), round(mode.frequency, 3), round(mode.zeta, 3), mode.method
///     (1.0, 1.0, 0.02, 'time_domain')
#[pyclass(module = "jm", frozen, get_all, name = "IdentifiedMode")]
#[derive(Clone)]
struct PyIdentifiedMode {
    frequency: f64,
    period: f64,
    zeta: f64,
    frequency_sigma: f64,
    period_sigma: f64,
    zeta_sigma: f64,
    method: &'static str,
}

#[pymethods]
impl PyIdentifiedMode {
    fn __repr__(&self) -> String {
        format!(
            "IdentifiedMode(frequency={}, period={}, zeta={}, frequency_sigma={}, zeta_sigma={}, method={:?})",
            self.frequency, self.period, self.zeta, self.frequency_sigma, self.zeta_sigma, self.method
        )
    }
}

/// A candidate shaper (`.recommended`, `.shapers`): its name, design
/// periods and dampings, impulses, duration, the vibration it leaves at
/// the modes, the worst over their uncertainty, and its gain.
///
///     >>> t = np.arange(0.0, 30.0, 0.01)
///     >>> decay = np.exp(-0.02 * 2 * np.pi * t) * np.cos(2 * np.pi * t * np.sqrt(1 - 0.02**2))
///     >>> best = jm.identify(t, decay).recommended
///     >>> best.name, [round(p, 3) for p in best.design_period], len(best.times)
///     ('zv', [1.0], 2)
#[pyclass(module = "jm", frozen, get_all, name = "ShaperChoice")]
#[derive(Clone)]
struct PyShaperChoice {
    name: String,
    design_period: Vec<f64>,
    zeta: Vec<f64>,
    times: Vec<f64>,
    amplitudes: Vec<f64>,
    duration: f64,
    vibration: f64,
    worst: f64,
    gain: f64,
}

#[pymethods]
impl PyShaperChoice {
    fn __repr__(&self) -> String {
        format!(
            "ShaperChoice(name={:?}, design_period={:?}, duration={}, vibration={})",
            self.name, self.design_period, self.duration, self.vibration
        )
    }
}

impl From<jm::identify::Candidate> for PyShaperChoice {
    fn from(c: jm::identify::Candidate) -> PyShaperChoice {
        PyShaperChoice {
            name: c.name,
            design_period: c.design_period,
            zeta: c.zeta,
            times: c.times,
            amplitudes: c.amplitudes,
            duration: c.duration,
            vibration: c.vibration,
            worst: c.worst,
            gain: c.gain,
        }
    }
}

/// What `jm.identify` returns: `.modes`, `.recommended`, `.shapers` and
/// the spectrum (`.frequency`, `.power`).
///
///     >>> t = np.arange(0.0, 30.0, 0.01)
///     >>> decay = np.exp(-0.02 * 2 * np.pi * t) * np.cos(2 * np.pi * t * np.sqrt(1 - 0.02**2))
///     >>> found = jm.identify(t, decay)
///     >>> len(found.modes), found.recommended.name in [s.name for s in found.shapers]
///     (1, True)
#[pyclass(module = "jm", frozen, get_all, name = "Identification")]
struct PyIdentification {
    modes: Vec<PyIdentifiedMode>,
    recommended: PyShaperChoice,
    shapers: Vec<PyShaperChoice>,
    frequency: Vec<f64>,
    power: Vec<f64>,
}

/// The resonant modes of a record and the recommended shaper. `t`: the
/// sample times; `signal`: one column (1-D) or several (2-D, a column
/// each); `input`: the column (from 0) that is a sweep's input. Bad input
/// raises ValueError with the library's message.
///
///     >>> t = np.arange(0.0, 30.0, 0.01)
///     >>> decay = np.exp(-0.02 * 2 * np.pi * t) * np.cos(2 * np.pi * t * np.sqrt(1 - 0.02**2))
///     >>> found = jm.identify(t, decay)
///     >>> mode = found.modes[0]
///     >>> round(mode.period, 3), round(mode.zeta, 3), found.recommended.name
///     (1.0, 0.02, 'zv')
#[pyfunction]
#[pyo3(signature = (t, signal, input=None, max_modes=4, vtol=0.05))]
fn identify<'py>(
    t: PyArrayLike1<'py, f64, AllowTypeChange>,
    signal: numpy::PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    input: Option<usize>,
    max_modes: usize,
    vtol: f64,
) -> PyResult<PyIdentification> {
    let t = t.as_array().to_vec();
    let s = signal.as_array();
    let cols: Vec<Vec<f64>> = match s.ndim() {
        1 => vec![s.iter().copied().collect()],
        2 => (0..s.shape()[1])
            .map(|c| (0..s.shape()[0]).map(|r| s[[r, c]]).collect())
            .collect(),
        d => {
            return Err(PyValueError::new_err(format!(
                "signal must be 1-D or 2-D (a column each), not {d}-D"
            )))
        }
    };
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    let options = jm::identify::Options::default()
        .with_max_modes(max_modes)
        .with_input(input);
    let err = |e: jm::identify::IdentifyError| PyValueError::new_err(e.to_string());
    let found = jm::identify::identify(&t, &refs, &options).map_err(err)?;
    let rec = jm::identify::recommend(&found.modes, vtol).map_err(err)?;
    Ok(PyIdentification {
        modes: found
            .modes
            .iter()
            .map(|m| PyIdentifiedMode {
                frequency: m.frequency,
                period: m.period,
                zeta: m.zeta,
                frequency_sigma: m.frequency_sigma,
                period_sigma: m.period_sigma,
                zeta_sigma: m.zeta_sigma,
                method: m.method.name(),
            })
            .collect(),
        recommended: rec.recommended.into(),
        shapers: rec.shapers.into_iter().map(Into::into).collect(),
        frequency: found.spectrum.frequency,
        power: found.spectrum.power,
    })
}
// End of the identification block.

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("JmError", m.py().get_type::<JmError>())?;
    m.add("MAX_CONFIG_BYTES", jm::hirdls::MAX_CONFIG_BYTES)?;
    m.add("MAX_TABLE_BYTES", jm::hirdls::MAX_TABLE_BYTES)?;
    let example = toml::to_string(&jm::hirdls::Config::example())
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    m.add("EXAMPLE_CONFIG", example)?;
    m.add_class::<Move>()?;
    m.add_class::<Trajectory>()?;
    add_shapers(m)?;
    m.add_class::<Plant>()?;
    m.add_function(wrap_pyfunction!(fastest, m)?)?;
    m.add_function(wrap_pyfunction!(with_duration, m)?)?;
    m.add_function(wrap_pyfunction!(fastest_time, m)?)?;
    m.add_function(wrap_pyfunction!(demo, m)?)?;
    m.add_function(wrap_pyfunction!(remake_trajectory, m)?)?;
    m.add_function(wrap_pyfunction!(remake_plan, m)?)?;
    m.add_function(wrap_pyfunction!(out_of_domain, m)?)?;
    m.add_function(wrap_pyfunction!(in_domain, m)?)?;
    m.add("DOMAIN_MIN", jm::problem::DOMAIN_MIN)?;
    m.add("DOMAIN_MAX", jm::problem::DOMAIN_MAX)?;
    // The package's version (python/Cargo.toml's, which the tests hold
    // equal to pyproject.toml's).
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<Plan>()?;
    m.add_class::<Online>()?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(residuals, m)?)?;
    m.add_function(wrap_pyfunction!(respond, m)?)?;
    m.add_function(wrap_pyfunction!(hirdls_pretest_json, m)?)?;
    m.add_function(wrap_pyfunction!(hirdls_safe_json, m)?)?;
    m.add_function(wrap_pyfunction!(hirdls_sample, m)?)?;
    // The identification block.
    m.add_class::<PyIdentifiedMode>()?;
    m.add_class::<PyShaperChoice>()?;
    m.add_class::<PyIdentification>()?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    Ok(())
}

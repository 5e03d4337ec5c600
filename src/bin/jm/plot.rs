//! The command line's plots (`jm plot`, `jm figures`, `jm shapers --plot`):
//! panels stacked over one x axis (and, where a figure has one, a second x
//! axis above in other units), each panel with its y axis's name and
//! units, its own legend in the corner its curves leave most free, and the
//! vertical marks (each trajectory's `T`, a design frequency). One drawing
//! routine writes both the SVG (text as SVG text) and the PNG (drawn here;
//! text with the DejaVu Sans font when the system has it, e.g. Debian's
//! fonts-dejavu-core), so the two show the same.

use std::fmt::Write as _;

/// A colour.
pub type Rgb = (u8, u8, u8);

/// How a curve is stroked.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Style {
    Solid,
    Dashed,
    Dotted,
    DashDot,
}

impl Style {
    /// The dash pattern in pixels: on, off, on, off… (empty: solid).
    fn pattern(self) -> &'static [f64] {
        match self {
            Style::Solid => &[],
            Style::Dashed => &[7., 4.],
            Style::Dotted => &[2., 3.],
            Style::DashDot => &[9., 3., 2., 3.],
        }
    }

    /// Whether arc length `s` along a stroke falls in a dash.
    fn on(self, s: f64) -> bool {
        let p = self.pattern();
        let period: f64 = p.iter().sum();
        if p.is_empty() || !(period > 0.) {
            return true;
        }
        let mut r = s.rem_euclid(period);
        for (i, len) in p.iter().enumerate() {
            if r < *len {
                return i % 2 == 0;
            }
            r -= len;
        }
        true
    }
}

/// One curve: its legend label (empty: not in the legend), points, colour,
/// stroke and line width. A non-finite point breaks the line.
pub struct Curve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: Rgb,
    pub style: Style,
    pub width: f64,
}

impl Curve {
    /// A solid curve.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, color: Rgb) -> Curve {
        Curve {
            label: label.into(),
            points,
            color,
            style: Style::Solid,
            width: 1.6,
        }
    }

    /// The same curve stroked with `style`.
    pub fn styled(mut self, style: Style) -> Curve {
        self.style = style;
        self
    }
}

/// A panel's vertical scale.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Scale {
    Linear,
    /// Decades; values at or below 0 are drawn off the bottom.
    Log,
}

/// An impulse (a step of the curve's integral, e.g. of the acceleration
/// where the jerk is plotted): an arrow from 0 to the panel's edge, up for
/// a step up; its length is not a value (an impulse has none), and the
/// legend keys it with an arrow of its colour ([`Panel::impulse_key`]).
pub struct Impulse {
    pub x: f64,
    pub up: bool,
    pub color: Rgb,
}

/// One panel: its y axis's name with units, curves, and what else it shows.
pub struct Panel {
    pub y_label: String,
    pub curves: Vec<Curve>,
    pub scale: Scale,
    /// A fixed range instead of the curves' own ([`data_range`]).
    pub range: Option<(f64, f64)>,
    /// Legend entries that are not curves (what solid and dashed mean).
    pub keys: Vec<(String, Rgb, Style)>,
    /// The legend's entry for the impulses, keyed by an arrow of their
    /// colour (black if they have several).
    pub impulse_key: Option<String>,
    /// The y ticks, instead of round ones over the range (a jerk that is
    /// 0 between its impulses has the one tick 0: no other value on its
    /// axis means anything).
    pub ticks: Option<Vec<f64>>,
    /// A line written above the panel, at its left (what its scale is),
    /// where it covers no data: the figure leaves room for it.
    pub note: Option<String>,
    /// Labels at data coordinates, written right-aligned just above them.
    pub texts: Vec<(f64, f64, String)>,
    pub impulses: Vec<Impulse>,
}

impl Panel {
    /// A linear panel of `curves`, nothing else.
    pub fn new(y_label: impl Into<String>, curves: Vec<Curve>) -> Panel {
        Panel {
            y_label: y_label.into(),
            curves,
            scale: Scale::Linear,
            range: None,
            keys: vec![],
            impulse_key: None,
            ticks: None,
            note: None,
            texts: vec![],
            impulses: vec![],
        }
    }

    /// The legend: each distinct labelled curve once (a wide one wide
    /// in it too), then the keys, then the impulses' key (`true`: keyed
    /// by an arrow).
    fn legend(&self) -> Vec<(String, Rgb, Style, f64, bool)> {
        let mut out: Vec<(String, Rgb, Style, f64, bool)> = Vec::new();
        for c in &self.curves {
            if !c.label.is_empty() && !out.iter().any(|e| e.0 == c.label) {
                out.push((c.label.clone(), c.color, c.style, c.width.max(2.), false));
            }
        }
        out.extend(
            self.keys
                .iter()
                .map(|(l, c, s)| (l.clone(), *c, *s, 2., false)),
        );
        if let (Some(key), Some(first)) = (&self.impulse_key, self.impulses.first()) {
            let one = self.impulses.iter().all(|i| i.color == first.color);
            let c = if one { first.color } else { BLACK };
            out.push((key.clone(), c, Style::Solid, 1.6, true));
        }
        out
    }
}

/// A figure of panels stacked over one x axis.
pub struct Figure {
    pub title: String,
    pub x_label: String,
    /// A second x axis above the first panel: its name and the factor its
    /// values are of the x values (ratio = Hz × factor).
    pub top_axis: Option<(String, f64)>,
    /// A fixed x range instead of the curves' own.
    pub x_range: Option<(f64, f64)>,
    pub panels: Vec<Panel>,
    /// Vertical markers through every panel: (x, colour).
    pub marks: Vec<(f64, Rgb)>,
}

/// One colour per trajectory or axis.
pub const PALETTE: [Rgb; 6] = [
    (31, 119, 180),
    (214, 39, 40),
    (44, 160, 44),
    (148, 103, 189),
    (255, 127, 14),
    (23, 190, 207),
];

/// Ten distinct colours (matplotlib's tab10), for the shapers.
pub const TEN: [Rgb; 10] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
];

const BLACK: Rgb = (0, 0, 0);

const W: f64 = 900.;
/// The least height of a figure.
const H: f64 = 640.;
const LEFT: f64 = 86.;
const RIGHT: f64 = 24.;
const GAP: f64 = 18.;
/// The room a panel's note takes above it, besides the gap.
const NOTE: f64 = 14.;
const BOTTOM: f64 = 58.;
/// Legend rows and the sample line's length.
const ROW: f64 = 16.;
const SAMPLE: f64 = 24.;

/// The range of `curves`' finite values (positive ones on a log scale),
/// padded by 6% (a twentieth of a decade on a log scale); a flat or empty
/// set gets a range of its own around its value.
pub fn data_range(curves: &[Curve], scale: Scale) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in curves {
        for &(_, y) in &c.points {
            if y.is_finite() && (scale == Scale::Linear || y > 0.) {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
    }
    match scale {
        Scale::Linear => {
            if !(lo < hi) {
                let m = if lo.is_finite() { lo } else { 0. };
                let half = if m == 0. { 1. } else { 0.1 * m.abs() };
                return (m - half, m + half);
            }
            let pad = 0.06 * (hi - lo);
            (lo - pad, hi + pad)
        }
        Scale::Log => {
            if !(lo < hi) {
                let m = if lo.is_finite() { lo } else { 1. };
                return (m / 10., m * 10.);
            }
            let pad = 0.05 * (hi / lo).log10();
            (lo / 10f64.powf(pad), hi * 10f64.powf(pad))
        }
    }
}

/// A rectangle: x0, y0, x1, y1 in pixels.
#[derive(Clone, Copy, PartialEq, Debug)]
struct Rect {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Rect {
    fn contains(&self, (x, y): (f64, f64), margin: f64) -> bool {
        x >= self.x0 - margin
            && x <= self.x1 + margin
            && y >= self.y0 - margin
            && y <= self.y1 + margin
    }
}

/// A panel placed: its rectangle and its y range.
struct Placed {
    rect: Rect,
    lo: f64,
    hi: f64,
    scale: Scale,
}

impl Placed {
    fn f(&self, v: f64) -> f64 {
        match self.scale {
            Scale::Linear => v,
            Scale::Log => {
                if v > 0. {
                    v.log10()
                } else {
                    // Far below the bottom: a notch to zero runs off it.
                    self.lo.log10() - 50.
                }
            }
        }
    }
    fn y(&self, v: f64) -> f64 {
        let (a, b) = (self.f(self.lo), self.f(self.hi));
        self.rect.y1 - (self.f(v) - a) / (b - a) * (self.rect.y1 - self.rect.y0)
    }
}

/// The figure's layout: canvas height, x range and the placed panels.
struct Layout {
    h: f64,
    top: f64,
    x_lo: f64,
    x_hi: f64,
    panels: Vec<Placed>,
}

impl Layout {
    fn of(f: &Figure) -> Layout {
        let (mut x_lo, mut x_hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for c in f.panels.iter().flat_map(|p| &p.curves) {
            for &(x, _) in &c.points {
                if x.is_finite() {
                    x_lo = x_lo.min(x);
                    x_hi = x_hi.max(x);
                }
            }
        }
        if let Some(r) = f.x_range {
            (x_lo, x_hi) = r;
        }
        if !(x_lo < x_hi) {
            (x_lo, x_hi) = (0., 1.);
        }
        // 900 x 640 px, taller where the panels would be under 140 px; a
        // panel's note has a line of its own above it.
        let n = f.panels.len().max(1);
        let top = if f.top_axis.is_some() { 86. } else { 46. };
        let notes = f.panels.iter().filter(|p| p.note.is_some()).count() as f64 * NOTE;
        let ph = ((H - top - BOTTOM - GAP * (n - 1) as f64 - notes) / n as f64).max(140.);
        let mut y0 = top;
        let panels = f
            .panels
            .iter()
            .map(|p| {
                let (lo, hi) = p.range.unwrap_or_else(|| data_range(&p.curves, p.scale));
                if p.note.is_some() {
                    y0 += NOTE;
                }
                let rect = Rect {
                    x0: LEFT,
                    y0,
                    x1: W - RIGHT,
                    y1: y0 + ph,
                };
                y0 += ph + GAP;
                Placed {
                    rect,
                    lo,
                    hi,
                    scale: p.scale,
                }
            })
            .collect();
        Layout {
            h: y0 - GAP + BOTTOM,
            top,
            x_lo,
            x_hi,
            panels,
        }
    }

    fn x(&self, x: f64) -> f64 {
        LEFT + (x - self.x_lo) / (self.x_hi - self.x_lo) * (W - LEFT - RIGHT)
    }
}

/// Round tick positions covering [lo, hi] and their step: at most about
/// `2n`, and just the two ends (no step) when the span is too narrow (a
/// few ulps) or not finite to have round steps.
fn ticks(lo: f64, hi: f64, n: usize) -> (Vec<f64>, Option<f64>) {
    let raw = (hi - lo) / n as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1., 2., 5., 10.]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10. * mag);
    let first = (lo / step).ceil() * step;
    let count = ((hi - first) / step + 1e-12).floor() + 1.;
    // A step below the ulp of the values would never advance.
    if !(step > 0. && count.is_finite() && count >= 1. && count <= 4. * n as f64)
        || first + step == first
    {
        return if lo.is_finite() && hi.is_finite() {
            (vec![lo, hi], None)
        } else {
            (vec![], None)
        };
    }
    let at = (0..count as usize)
        .map(|k| first + k as f64 * step)
        .map(|v| if v.abs() < 1e-12 * step { 0. } else { v })
        .collect();
    (at, Some(step))
}

/// Ticks of a log axis: the decades in [lo, hi] (every other one past 8),
/// with 2 and 5 between them when fewer than three decades show.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    if !(lo > 0. && hi > lo && hi.is_finite()) {
        return vec![];
    }
    let (a, b) = (lo.log10().ceil() as i32, hi.log10().floor() as i32);
    let every = if b - a > 8 { 2 } else { 1 };
    let mut out: Vec<f64> = (a..=b)
        .filter(|k| (k - a) % every == 0)
        .map(|k| 10f64.powi(k))
        .collect();
    if b - a < 3 {
        for k in (a - 1)..=b {
            for m in [2., 5.] {
                let v = m * 10f64.powi(k);
                if v >= lo && v <= hi {
                    out.push(v);
                }
            }
        }
        out.sort_by(f64::total_cmp);
    }
    out
}

/// A tick's label, written as the panels all write them: in plain digits
/// with as many decimals as the ticks' `step` has, trailing zeros dropped
/// (`10000`, `0.5`, `1`, `-0.05`), for steps from 1e-4 and values below 1e7 in magnitude; else
/// in short exponent form (`1e8`, `2.5e-5`); without a step (two ends of
/// a span too narrow for round ticks), to 6 digits.
fn label(v: f64, step: Option<f64>) -> String {
    let Some(step) = step else {
        return jm::text::fmt_g(v, 6);
    };
    if v == 0. {
        return "0".into();
    }
    if step >= 1e-4 && v.abs() < 1e7 {
        let decimals = (-step.log10().floor()).max(0.) as usize;
        let s = format!("{v:.decimals$}");
        return if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
    }
    let e = format!("{v:.3e}");
    match e.split_once('e') {
        Some((m, x)) if m.contains('.') => {
            format!("{}e{x}", m.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => e,
    }
}

/// The width of `s` in DejaVu Sans at `size` px, estimated from its
/// characters' classes (the layout is the same for SVG and PNG).
fn text_width(s: &str, size: f64) -> f64 {
    s.chars()
        .map(|c| match c {
            ' ' | '.' | ',' | ':' | ';' | '(' | ')' | '[' | ']' | 'i' | 'l' | 'j' | '|' | '/'
            | 't' | 'f' | 'r' | '\'' => 0.36,
            'm' | 'w' | 'M' | 'W' | '×' | '≥' | '−' | '²' | '³' => 0.84,
            c if c.is_ascii_uppercase() || c.is_ascii_digit() => 0.68,
            _ => 0.61,
        })
        .sum::<f64>()
        * size
}

/// The part of segment `a`–`b` inside `r` (Liang-Barsky), as parameters
/// `(u0, u1)` along it, or None when none of it is (or an end is not
/// finite).
fn clip(a: (f64, f64), b: (f64, f64), r: Rect) -> Option<(f64, f64)> {
    if ![a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
        return None;
    }
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut u0, mut u1) = (0f64, 1f64);
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0. {
            if q < 0. {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0. {
                u0 = u0.max(t);
            } else {
                u1 = u1.min(t);
            }
        }
    }
    (u0 <= u1).then_some((u0, u1))
}

/// What the drawing routine draws on: the SVG writer or the PNG canvas.
trait Surface {
    /// A polyline, clipped to `clip`, dashes continuing along it.
    fn polyline(&mut self, pts: &[(f64, f64)], c: Rgb, style: Style, width: f64, clip: Rect) {
        self.stroke(pts, c, style, width, clip, None);
    }
    /// The same, a data curve's if `curve` names it (the SVG tags it
    /// `class="curve" data-label="…"`).
    fn stroke(
        &mut self,
        pts: &[(f64, f64)],
        c: Rgb,
        style: Style,
        width: f64,
        clip: Rect,
        curve: Option<&str>,
    );
    /// A filled rectangle, `alpha` opaque.
    fn fill(&mut self, r: Rect, c: Rgb, alpha: f64);
    /// Text with its baseline at `y`; `anchor` 0 left, 0.5 centre, 1
    /// right; `vertical`: rotated to read upwards, `(x, y)` then the
    /// baseline's point.
    fn text(&mut self, s: &str, x: f64, y: f64, size: f64, anchor: f64, vertical: bool);
}

/// The whole canvas, as a clip rectangle.
fn canvas(h: f64) -> Rect {
    Rect {
        x0: -2.,
        y0: -2.,
        x1: W + 2.,
        y1: h + 2.,
    }
}

/// Draws `f` laid out as `l` on `s`.
fn draw(f: &Figure, l: &Layout, s: &mut dyn Surface) {
    let all = canvas(l.h);
    let grid = (222, 222, 222);
    s.text(&f.title, W / 2., 26., 16., 0.5, false);
    let (xt, x_step) = ticks(l.x_lo, l.x_hi, 8);
    for (p, q) in f.panels.iter().zip(&l.panels) {
        let r = q.rect;
        // A log tick m·10^k is labelled with the decimals of 10^k.
        let yt: Vec<(f64, Option<f64>)> = match (&p.ticks, q.scale) {
            (Some(t), _) => t.iter().map(|&v| (v, None)).collect(),
            (None, Scale::Linear) => {
                let (t, step) = ticks(q.lo, q.hi, 4);
                t.into_iter().map(|v| (v, step)).collect()
            }
            (None, Scale::Log) => log_ticks(q.lo, q.hi)
                .into_iter()
                .map(|v| (v, Some(v)))
                .collect(),
        };
        for &(v, step) in &yt {
            let y = q.y(v);
            s.polyline(&[(r.x0, y), (r.x1, y)], grid, Style::Solid, 1., all);
            s.polyline(&[(r.x0 - 4., y), (r.x0, y)], BLACK, Style::Solid, 1., all);
            s.text(&label(v, step), r.x0 - 7., y + 4., 12., 1., false);
        }
        for &v in &xt {
            let x = l.x(v);
            s.polyline(&[(x, r.y0), (x, r.y1)], grid, Style::Solid, 1., all);
        }
        s.text(&p.y_label, 20., (r.y0 + r.y1) / 2., 13., 0.5, true);
        for &(x, c) in &f.marks {
            let x = l.x(x);
            s.polyline(&[(x, r.y0), (x, r.y1)], c, Style::Dotted, 1.2, r);
        }
        for c in &p.curves {
            let pts: Vec<(f64, f64)> = c.points.iter().map(|&(x, v)| (l.x(x), q.y(v))).collect();
            for run in pts.split(|(x, y)| !(x.is_finite() && y.is_finite())) {
                if run.len() >= 2 {
                    s.stroke(run, c.color, c.style, c.width, r, Some(&c.label));
                }
            }
        }
        for i in &p.impulses {
            let (base, tip) = arrow(i, q, l);
            s.polyline(&[base, tip], i.color, Style::Solid, 1.6, r);
            let (x, y) = tip;
            let back = if i.up { 7. } else { -7. };
            s.polyline(
                &[(x - 4., y + back), (x, y), (x + 4., y + back)],
                i.color,
                Style::Solid,
                1.6,
                r,
            );
        }
        for (x, y, t) in &p.texts {
            s.text(t, l.x(*x) - 4., q.y(*y) - 4., 12., 1., false);
        }
        s.polyline(
            &[
                (r.x0, r.y0),
                (r.x1, r.y0),
                (r.x1, r.y1),
                (r.x0, r.y1),
                (r.x0, r.y0),
            ],
            BLACK,
            Style::Solid,
            1.,
            all,
        );
        if let Some(n) = &p.note {
            s.text(n, r.x0, r.y0 - 5., 12., 0., false);
        }
        legend(p, q, l, s);
    }
    let bottom = l.panels.last().map_or(l.top, |q| q.rect.y1);
    for &v in &xt {
        let x = l.x(v);
        s.polyline(
            &[(x, bottom), (x, bottom + 4.)],
            BLACK,
            Style::Solid,
            1.,
            all,
        );
        s.text(&label(v, x_step), x, bottom + 18., 12., 0.5, false);
    }
    s.text(
        &f.x_label,
        (LEFT + W - RIGHT) / 2.,
        bottom + 40.,
        13.,
        0.5,
        false,
    );
    if let (Some((name, factor)), Some(q)) = (&f.top_axis, l.panels.first()) {
        let y0 = q.rect.y0;
        let (a, b) = (l.x_lo * factor, l.x_hi * factor);
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        let (top_ticks, step) = ticks(a, b, 8);
        for v in top_ticks {
            let x = l.x(v / factor);
            s.polyline(&[(x, y0 - 4.), (x, y0)], BLACK, Style::Solid, 1., all);
            s.text(&label(v, step), x, y0 - 8., 12., 0.5, false);
        }
        s.text(name, (LEFT + W - RIGHT) / 2., y0 - 26., 13., 0.5, false);
    }
}

/// An impulse's arrow on its panel, in pixels: from the panel's 0 (or
/// the edge nearer it) to the edge it points at, kept off the panel's
/// left and right edges so that the frame does not hide it.
fn arrow(i: &Impulse, q: &Placed, l: &Layout) -> ((f64, f64), (f64, f64)) {
    let r = q.rect;
    let x = l.x(i.x).clamp(r.x0 + 3., r.x1 - 3.);
    let base = q.y(0.).clamp(r.y0, r.y1);
    let tip = if i.up { r.y0 + 2. } else { r.y1 - 2. };
    ((x, base), (x, tip))
}

/// A panel's legend, where its curves leave the most room: the corner (or
/// the middle of the top or bottom edge) whose box covers the fewest of
/// their points. Nothing for a panel of one unlabelled kind of curve.
fn legend(p: &Panel, q: &Placed, l: &Layout, s: &mut dyn Surface) {
    let entries = p.legend();
    if entries.is_empty() {
        return;
    }
    let r = q.rect;
    // Two columns for many entries: a shorter box.
    let cols = if entries.len() > 6 { 2 } else { 1 };
    let rows = entries.len().div_ceil(cols);
    let col_w = entries
        .iter()
        .map(|e| text_width(&e.0, 12.))
        .fold(0., f64::max)
        + SAMPLE
        + 20.;
    let width = col_w * cols as f64;
    let height = ROW * rows as f64 + 8.;
    // Every curve's points on the panel, every 3 px along each segment.
    let mut pts = Vec::new();
    for c in &p.curves {
        let px: Vec<(f64, f64)> = c.points.iter().map(|&(x, v)| (l.x(x), q.y(v))).collect();
        for w in px.windows(2) {
            let (a, b) = (w[0], w[1]);
            if let Some((u0, u1)) = clip(a, b, r) {
                let len = (b.0 - a.0).hypot(b.1 - a.1) * (u1 - u0);
                let n = (len / 3.).ceil().max(1.) as usize;
                for k in 0..=n {
                    let u = u0 + (u1 - u0) * k as f64 / n as f64;
                    pts.push((a.0 + (b.0 - a.0) * u, a.1 + (b.1 - a.1) * u));
                }
            }
        }
    }
    // And the impulses' arrows, every 3 px, with their heads' width.
    for i in &p.impulses {
        let ((x, y0), (_, y1)) = arrow(i, q, l);
        let n = ((y1 - y0).abs() / 3.).ceil().max(1.) as usize;
        for dx in [-5., 0., 5.] {
            pts.extend((0..=n).map(|k| (x + dx, y0 + (y1 - y0) * k as f64 / n as f64)));
        }
    }
    let (xl, xr, xm) = (r.x0 + 8., r.x1 - 8. - width, (r.x0 + r.x1 - width) / 2.);
    let (yt, yb) = (r.y0 + 8., r.y1 - 8. - height);
    let candidates = [(xr, yt), (xl, yt), (xm, yt), (xr, yb), (xl, yb), (xm, yb)];
    let (bx, by) = candidates
        .iter()
        .copied()
        .min_by_key(|&(x, y)| {
            let b = Rect {
                x0: x,
                y0: y,
                x1: x + width,
                y1: y + height,
            };
            pts.iter().filter(|&&pt| b.contains(pt, 3.)).count()
        })
        .unwrap_or((xr, yt));
    let b = Rect {
        x0: bx,
        y0: by,
        x1: bx + width,
        y1: by + height,
    };
    s.fill(b, (255, 255, 255), 0.88);
    s.polyline(
        &[
            (b.x0, b.y0),
            (b.x1, b.y0),
            (b.x1, b.y1),
            (b.x0, b.y1),
            (b.x0, b.y0),
        ],
        (170, 170, 170),
        Style::Solid,
        1.,
        canvas(l.h),
    );
    for (i, (t, c, st, w, is_arrow)) in entries.iter().enumerate() {
        let y = by + 4. + ROW * ((i % rows) as f64 + 0.5);
        let x = bx + col_w * (i / rows) as f64;
        if *is_arrow {
            // An upward arrow, as the impulses are drawn.
            let xa = x + 8. + SAMPLE / 2.;
            let (top, bottom) = (y - 6., y + 6.);
            s.polyline(&[(xa, bottom), (xa, top)], *c, *st, *w, canvas(l.h));
            s.polyline(
                &[(xa - 4., top + 5.), (xa, top), (xa + 4., top + 5.)],
                *c,
                *st,
                *w,
                canvas(l.h),
            );
        } else {
            s.polyline(
                &[(x + 8., y), (x + 8. + SAMPLE, y)],
                *c,
                *st,
                *w,
                canvas(l.h),
            );
        }
        s.text(t, x + 14. + SAMPLE, y + 4., 12., 0., false);
    }
}

fn rgb((r, g, b): Rgb) -> String {
    format!("rgb({r},{g},{b})")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The SVG writer.
struct Svg {
    out: String,
    clips: Vec<Rect>,
}

impl Surface for Svg {
    fn stroke(
        &mut self,
        pts: &[(f64, f64)],
        c: Rgb,
        style: Style,
        width: f64,
        clip: Rect,
        curve: Option<&str>,
    ) {
        let id = match self.clips.iter().position(|r| *r == clip) {
            Some(i) => i,
            None => {
                self.clips.push(clip);
                let i = self.clips.len() - 1;
                let _ = writeln!(
                    self.out,
                    "<clipPath id=\"c{i}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
                    clip.x0,
                    clip.y0,
                    clip.x1 - clip.x0,
                    clip.y1 - clip.y0
                );
                i
            }
        };
        let h = clip.y1 - clip.y0;
        let pts: Vec<String> = pts
            .iter()
            // Far off the panel the exact place does not show.
            .map(|&(x, y)| format!("{x:.2},{:.2}", y.clamp(clip.y0 - h, clip.y1 + h)))
            .collect();
        let dash = style.pattern();
        let dash = if dash.is_empty() {
            String::new()
        } else {
            let d: Vec<String> = dash.iter().map(|v| format!("{v}")).collect();
            format!(" stroke-dasharray=\"{}\"", d.join(","))
        };
        let tag = curve.map_or(String::new(), |l| {
            format!(
                " class=\"curve\" data-label=\"{}\"",
                esc(l).replace('"', "&quot;")
            )
        });
        let _ = writeln!(
            self.out,
            "<polyline{tag} fill=\"none\" stroke=\"{}\" stroke-width=\"{width}\"{dash} clip-path=\"url(#c{id})\" points=\"{}\"/>",
            rgb(c),
            pts.join(" ")
        );
    }

    fn fill(&mut self, r: Rect, c: Rgb, alpha: f64) {
        let _ = writeln!(
            self.out,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{}\" fill-opacity=\"{alpha}\"/>",
            r.x0,
            r.y0,
            r.x1 - r.x0,
            r.y1 - r.y0,
            rgb(c)
        );
    }

    fn text(&mut self, s: &str, x: f64, y: f64, size: f64, anchor: f64, vertical: bool) {
        let a = if anchor < 0.25 {
            "start"
        } else if anchor > 0.75 {
            "end"
        } else {
            "middle"
        };
        let rot = if vertical {
            format!(" transform=\"rotate(-90 {x:.1} {y:.1})\"")
        } else {
            String::new()
        };
        let _ = writeln!(
            self.out,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-size=\"{size}\" text-anchor=\"{a}\"{rot}>{}</text>",
            esc(s)
        );
    }
}

/// The figure as an SVG document.
pub fn svg(f: &Figure) -> String {
    let l = Layout::of(f);
    let mut s = Svg {
        out: String::new(),
        clips: vec![],
    };
    let _ = write!(s.out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{}\" viewBox=\"0 0 {W} {}\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n", l.h, l.h);
    draw(f, &l, &mut s);
    s.out.push_str("</svg>\n");
    s.out
}

/// An RGB canvas.
struct Canvas {
    w: usize,
    h: usize,
    px: Vec<u8>,
    font: Option<fontdue::Font>,
    /// A polyline's coverage of each pixel (its largest), reset after it.
    cover: Vec<f32>,
    touched: Vec<usize>,
}

impl Canvas {
    fn new(w: usize, h: usize) -> Canvas {
        let font = [
            "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
            "/usr/share/fonts/TTF/DejaVuSans.ttf",
            "/usr/share/fonts/dejavu/DejaVuSans.ttf",
        ]
        .iter()
        .find_map(|p| std::fs::read(p).ok())
        .and_then(|b| fontdue::Font::from_bytes(b, fontdue::FontSettings::default()).ok());
        Canvas {
            w,
            h,
            px: vec![255; w * h * 3],
            font,
            cover: vec![0.; w * h],
            touched: vec![],
        }
    }

    fn blend(&mut self, x: i64, y: i64, c: Rgb, a: f64) {
        if x < 0 || y < 0 || x >= self.w as i64 || y >= self.h as i64 {
            return;
        }
        let i = (y as usize * self.w + x as usize) * 3;
        for (k, v) in [c.0, c.1, c.2].into_iter().enumerate() {
            let old = f64::from(self.px[i + k]);
            self.px[i + k] = (old + (f64::from(v) - old) * a.clamp(0., 1.)).round() as u8;
        }
    }

    /// Marks the pixels within `width/2` of segment `a`–`b` (of arc length
    /// `s0` at `a` along its polyline), where the dash pattern is on.
    fn cover_segment(&mut self, a: (f64, f64), b: (f64, f64), s0: f64, style: Style, width: f64) {
        let r = width / 2.;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = dx * dx + dy * dy;
        let (x0, x1) = (a.0.min(b.0) - r - 1., a.0.max(b.0) + r + 1.);
        let (y0, y1) = (a.1.min(b.1) - r - 1., a.1.max(b.1) + r + 1.);
        let (x0, x1) = (
            x0.max(0.).floor() as usize,
            x1.min(self.w as f64 - 1.).ceil(),
        );
        let (y0, y1) = (
            y0.max(0.).floor() as usize,
            y1.min(self.h as f64 - 1.).ceil(),
        );
        if x1 < 0. || y1 < 0. {
            return;
        }
        let len = len2.sqrt();
        for py in y0..=y1 as usize {
            for px in x0..=x1 as usize {
                let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
                let u = if len2 > 0. {
                    (((cx - a.0) * dx + (cy - a.1) * dy) / len2).clamp(0., 1.)
                } else {
                    0.
                };
                let d = (cx - a.0 - u * dx).hypot(cy - a.1 - u * dy);
                let cov = (r + 0.5 - d).clamp(0., 1.);
                if cov <= 0. || !style.on(s0 + u * len) {
                    continue;
                }
                let i = py * self.w + px;
                if self.cover[i] == 0. {
                    self.touched.push(i);
                }
                self.cover[i] = self.cover[i].max(cov as f32);
            }
        }
    }

    fn text_at(&mut self, s: &str, x: f64, y: f64, size: f64, anchor: f64, vertical: bool) {
        let Some(font) = self.font.take() else { return };
        let size = size as f32;
        let width: f32 = s
            .chars()
            .map(|ch| font.metrics(ch, size).advance_width)
            .sum();
        let mut pen = -f64::from(width) * anchor;
        for ch in s.chars() {
            let (m, bitmap) = font.rasterize(ch, size);
            let top = -f64::from(m.height as i32 + m.ymin);
            for row in 0..m.height {
                for col in 0..m.width {
                    let a = f64::from(bitmap[row * m.width + col]) / 255.;
                    if a > 0. {
                        // Offsets along the baseline (u) and down from it (v).
                        let u = (pen + f64::from(m.xmin)).round() + col as f64;
                        let v = top.round() + row as f64;
                        let (px, py) = if vertical {
                            (x + v, y - u)
                        } else {
                            (x + u, y + v)
                        };
                        self.blend(px as i64, py as i64, BLACK, a);
                    }
                }
            }
            pen += f64::from(m.advance_width);
        }
        self.font = Some(font);
    }

    fn png(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::new();
        let mut enc = png::Encoder::new(&mut out, self.w as u32, self.h as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut wr = enc.write_header().map_err(|e| e.to_string())?;
        wr.write_image_data(&self.px).map_err(|e| e.to_string())?;
        wr.finish().map_err(|e| e.to_string())?;
        Ok(out)
    }
}

impl Surface for Canvas {
    fn stroke(
        &mut self,
        pts: &[(f64, f64)],
        c: Rgb,
        style: Style,
        width: f64,
        clip_to: Rect,
        _curve: Option<&str>,
    ) {
        let mut s = 0.;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = (b.0 - a.0).hypot(b.1 - a.1);
            // Only the part inside is drawn (a huge or non-finite end, e.g.
            // a residual far off its panel, would otherwise cost without
            // bound).
            if let Some((u0, u1)) = clip(a, b, clip_to) {
                let at = |u: f64| (a.0 + (b.0 - a.0) * u, a.1 + (b.1 - a.1) * u);
                self.cover_segment(at(u0), at(u1), s + u0 * len, style, width);
            }
            if len.is_finite() {
                s += len;
            }
        }
        for i in std::mem::take(&mut self.touched) {
            let a = f64::from(self.cover[i]);
            self.cover[i] = 0.;
            self.blend((i % self.w) as i64, (i / self.w) as i64, c, a);
        }
    }

    fn fill(&mut self, r: Rect, c: Rgb, alpha: f64) {
        for y in r.y0.max(0.).round() as i64..r.y1.min(self.h as f64).round() as i64 {
            for x in r.x0.max(0.).round() as i64..r.x1.min(self.w as f64).round() as i64 {
                self.blend(x, y, c, alpha);
            }
        }
    }

    fn text(&mut self, s: &str, x: f64, y: f64, size: f64, anchor: f64, vertical: bool) {
        self.text_at(s, x, y, size, anchor, vertical);
    }
}

/// The figure as a PNG image; `false` in the flag when no font was found
/// (the plot is drawn without text).
pub fn png(f: &Figure) -> Result<(Vec<u8>, bool), String> {
    let l = Layout::of(f);
    let mut c = Canvas::new(W as usize, l.h.ceil() as usize);
    let has_font = c.font.is_some();
    draw(f, &l, &mut c);
    Ok((c.png()?, has_font))
}

/// Writes `f` as `STEM.svg` and `STEM.png`; `false` when the PNG has no
/// text (no font found).
pub fn write(stem: &str, f: &Figure) -> Result<bool, String> {
    std::fs::write(format!("{stem}.svg"), svg(f)).map_err(|e| format!("{stem}.svg: {e}"))?;
    let (png, font) = png(f)?;
    std::fs::write(format!("{stem}.png"), png).map_err(|e| format!("{stem}.png: {e}"))?;
    Ok(font)
}

/// The largest 1-2-5 number at most `x` (for a magnification that reads
/// round), or None for a non-positive or non-finite `x`.
pub fn round_down_125(x: f64) -> Option<f64> {
    if !(x > 0. && x.is_finite()) {
        return None;
    }
    let mag = 10f64.powf(x.log10().floor());
    [5., 2., 1.]
        .iter()
        .map(|m| m * mag)
        .find(|v| *v <= x * (1. + 1e-12))
        .or(Some(mag))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dash_patterns_alternate() {
        assert!(Style::Solid.on(123.4));
        assert!(Style::Dashed.on(1.) && !Style::Dashed.on(8.) && Style::Dashed.on(12.));
        assert!(Style::DashDot.on(13.) && !Style::DashDot.on(15.5));
    }

    #[test]
    fn round_magnifications() {
        assert_eq!(round_down_125(46.), Some(20.));
        assert_eq!(round_down_125(10.), Some(10.));
        assert_eq!(round_down_125(0.7), Some(0.5));
        assert_eq!(round_down_125(0.), None);
    }

    /// Ticks read in plain digits at the step's decimals, trailing zeros
    /// dropped (a jerk of 1e4 is `10000`, not `1e+04`; 1 at a step of 0.5
    /// is `1`), and in short exponents far from 1.
    #[test]
    fn tick_labels_are_plain() {
        let (t, step) = ticks(-13000., 13000., 4);
        let l: Vec<String> = t.iter().map(|&v| label(v, step)).collect();
        assert_eq!(l, ["-10000", "0", "10000"]);
        let (t, step) = ticks(-0.07, 0.07, 4);
        let l: Vec<String> = t.iter().map(|&v| label(v, step)).collect();
        assert_eq!(l, ["-0.05", "0", "0.05"]);
        let (t, step) = ticks(0., 1.05, 4);
        let l: Vec<String> = t.iter().map(|&v| label(v, step)).collect();
        assert_eq!(l, ["0", "0.5", "1"]);
        assert_eq!(label(0.30000000000000004, Some(0.1)), "0.3");
        assert_eq!(label(2.5e-5, Some(5e-6)), "2.5e-5");
        assert_eq!(label(1e8, Some(5e7)), "1e8");
        assert_eq!(label(0.01, Some(0.01)), "0.01");
        assert_eq!(label(1., Some(0.5)), "1");
        assert_eq!(label(1.5, Some(0.5)), "1.5");
        assert_eq!(label(200., Some(200.)), "200");
    }

    #[test]
    fn log_ticks_are_decades() {
        assert_eq!(log_ticks(0.005, 150.), vec![0.01, 0.1, 1., 10., 100.]);
        assert_eq!(log_ticks(1.5, 30.), vec![2., 5., 10., 20.]);
    }
}

//! Plots in the memo's style (Figures 7, 9, 12–14): the commanded motions
//! and the responses above, the residuals `x - y` magnified below, and each
//! trajectory's `T` marked by a vertical line. Written as SVG (text as SVG
//! text) and PNG (drawn here; text with the DejaVu Sans font when the
//! system has it, e.g. Debian's fonts-dejavu-core).

use std::fmt::Write as _;

/// One curve: points, colour, and whether it is dashed.
pub struct Curve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: (u8, u8, u8),
    pub dashed: bool,
}

/// A figure of panels stacked over one time axis: (label, curves) each.
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub panels: Vec<(String, Vec<Curve>)>,
    /// Vertical markers: (time, colour).
    pub marks: Vec<(f64, (u8, u8, u8))>,
}

/// The command `y` (solid), the response `x` (dashed) and the magnified
/// residual of axis `axis` of `t` on `plant`, traced at 50 Hz to `t_end`.
pub fn curves(
    label: &str,
    t: &jm::Trajectory,
    axis: usize,
    plant: jm::sim::Plant,
    magnify: f64,
    color: (u8, u8, u8),
    t_end: f64,
) -> Result<Curves, String> {
    let r = jm::sim::Response::of(t, axis, plant).ok_or_else(|| format!("no axis {axis}"))?;
    let span = t_end - t.t_first();
    if !(span * 50. <= MAX_POINTS) {
        return Err(format!(
            "the plot would span {} s, more than {} s at 50 points a second ({} points): use a shorter --period",
            jm::text::fmt_g(span, 6),
            MAX_POINTS / 50.,
            MAX_POINTS
        ));
    }
    let tr = r
        .trace(t.t_first(), t_end, 50.)
        .map_err(|e| e.to_string())?;
    let curve = |suffix: &str, f: &dyn Fn(&jm::sim::Sample) -> f64, dashed| Curve {
        label: format!("{label} {suffix}"),
        points: tr.iter().map(|s| (s.t, f(s))).collect(),
        color,
        dashed,
    };
    let pva = |s: &jm::sim::Sample| {
        t.eval_axis(axis, s.t).unwrap_or(jm::Pva {
            p: f64::NAN,
            v: f64::NAN,
            a: f64::NAN,
        })
    };
    Ok(Curves {
        y: curve("y", &|s| s.y, false),
        x: curve("x", &|s| s.x, true),
        v: curve("v", &|s| pva(s).v, false),
        a: curve("a", &|s| pva(s).a, false),
        residual: curve(
            &format!("(x-y)x{magnify}"),
            &|s| (s.x - s.y) * magnify,
            false,
        ),
    })
}

/// One axis's curves for a plot.
pub struct Curves {
    /// The command y (position).
    pub y: Curve,
    /// The response x (dashed).
    pub x: Curve,
    /// The command's velocity and acceleration.
    pub v: Curve,
    pub a: Curve,
    /// The residual x - y, magnified.
    pub residual: Curve,
}

/// The most points one plotted curve may have (a 20,000 s plot at 50 Hz).
pub const MAX_POINTS: f64 = 1e6;

pub const PALETTE: [(u8, u8, u8); 6] = [
    (31, 119, 180),
    (214, 39, 40),
    (44, 160, 44),
    (148, 103, 189),
    (255, 127, 14),
    (23, 190, 207),
];

const W: f64 = 900.;
const H: f64 = 640.;
const LEFT: f64 = 90.;
const RIGHT: f64 = 200.;

struct Panel {
    y0: f64,
    y1: f64,
    lo: f64,
    hi: f64,
}

struct Layout {
    t_lo: f64,
    t_hi: f64,
    panels: Vec<Panel>,
}

fn range(curves: &[Curve]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in curves {
        for &(_, y) in &c.points {
            if y.is_finite() {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
    }
    if !(lo < hi) {
        let m = if lo.is_finite() { lo } else { 0. };
        return (m - 1., m + 1.);
    }
    let pad = 0.06 * (hi - lo);
    (lo - pad, hi + pad)
}

impl Figure {
    fn layout(&self) -> Layout {
        let (mut t_lo, mut t_hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for c in self.panels.iter().flat_map(|(_, c)| c) {
            for &(t, _) in &c.points {
                t_lo = t_lo.min(t);
                t_hi = t_hi.max(t);
            }
        }
        if !(t_lo < t_hi) {
            (t_lo, t_hi) = (0., 1.);
        }
        // The panels share 50..580 px, 30 px apart.
        let n = self.panels.len().max(1) as f64;
        let h = (530. - 30. * (n - 1.)) / n;
        Layout {
            t_lo,
            t_hi,
            panels: self
                .panels
                .iter()
                .enumerate()
                .map(|(i, (_, curves))| {
                    let (lo, hi) = range(curves);
                    let y0 = 50. + i as f64 * (h + 30.);
                    Panel {
                        y0,
                        y1: y0 + h,
                        lo,
                        hi,
                    }
                })
                .collect(),
        }
    }
}

impl Layout {
    fn x(&self, t: f64) -> f64 {
        LEFT + (t - self.t_lo) / (self.t_hi - self.t_lo) * (W - LEFT - RIGHT)
    }
    fn y(&self, p: usize, v: f64) -> f64 {
        let q = &self.panels[p];
        q.y1 - (v - q.lo) / (q.hi - q.lo) * (q.y1 - q.y0)
    }
}

/// Round tick positions covering [lo, hi]: at most about `2n`, and just
/// the two ends when the span is too narrow (a few ulps) or not finite to
/// have round steps.
fn ticks(lo: f64, hi: f64, n: usize) -> Vec<f64> {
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
            vec![lo, hi]
        } else {
            vec![]
        };
    }
    (0..count as usize)
        .map(|k| first + k as f64 * step)
        .map(|v| if v.abs() < 1e-12 * step { 0. } else { v })
        .collect()
}

/// The part of a segment inside `[-2, w + 2] x [-2, h + 2]` (Liang-Barsky),
/// or None when none of it is (or an end is not finite).
fn clip(a: (f64, f64), b: (f64, f64), w: f64, h: f64) -> Option<((f64, f64), (f64, f64))> {
    if ![a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
        return None;
    }
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut u0, mut u1) = (0f64, 1f64);
    for (p, q) in [
        (-dx, a.0 + 2.),
        (dx, w + 2. - a.0),
        (-dy, a.1 + 2.),
        (dy, h + 2. - a.1),
    ] {
        if p == 0. {
            if q < 0. {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0. {
                u0 = u0.max(r);
            } else {
                u1 = u1.min(r);
            }
        }
    }
    (u0 <= u1).then_some((
        (a.0 + u0 * dx, a.1 + u0 * dy),
        (a.0 + u1 * dx, a.1 + u1 * dy),
    ))
}

fn label(v: f64) -> String {
    jm::text::fmt_g(v, 4)
}

fn rgb((r, g, b): (u8, u8, u8)) -> String {
    format!("rgb({r},{g},{b})")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The figure as an SVG document.
pub fn svg(f: &Figure) -> String {
    let l = f.layout();
    let mut s = String::new();
    let _ = write!(s, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"28\" font-size=\"16\" text-anchor=\"middle\">{}</text>",
        W / 2.,
        esc(&f.title)
    );
    for (p, (curves, name)) in f.panels.iter().map(|(l, c)| (c, l)).enumerate() {
        let q = &l.panels[p];
        let _ = writeln!(s, "<rect x=\"{LEFT}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>", q.y0, W - LEFT - RIGHT, q.y1 - q.y0);
        for v in ticks(q.lo, q.hi, 5) {
            let y = l.y(p, v);
            let _ = writeln!(s, "<line x1=\"{LEFT}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>", W - RIGHT, LEFT - 6., y + 4., label(v));
        }
        let _ = writeln!(
            s,
            "<text transform=\"translate(18,{:.1}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
            (q.y0 + q.y1) / 2.,
            esc(name)
        );
        for &(t, c) in &f.marks {
            let x = l.x(t);
            let _ = writeln!(s, "<line x1=\"{x:.1}\" y1=\"{}\" x2=\"{x:.1}\" y2=\"{}\" stroke=\"{}\" stroke-dasharray=\"2,3\"/>", q.y0, q.y1, rgb(c));
        }
        for c in curves.iter() {
            let pts: Vec<String> = c
                .points
                .iter()
                .map(|&(t, v)| (l.x(t), l.y(p, v)))
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                // Far off the canvas the exact place does not show.
                .map(|(x, y)| format!("{:.2},{:.2}", x, y.clamp(-H, 2. * H)))
                .collect();
            let dash = if c.dashed {
                " stroke-dasharray=\"6,4\""
            } else {
                ""
            };
            let _ = writeln!(
                s,
                "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"{dash} points=\"{}\"/>",
                rgb(c.color),
                pts.join(" ")
            );
        }
    }
    for t in ticks(l.t_lo, l.t_hi, 8) {
        let x = l.x(t);
        let _ = writeln!(
            s,
            "<text x=\"{x:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
            l.panels.last().map_or(0., |p| p.y1) + 16.,
            label(t)
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
        (LEFT + W - RIGHT) / 2.,
        H - 20.,
        esc(&f.x_label)
    );
    for (i, c) in f.panels.iter().flat_map(|(_, c)| c).enumerate() {
        let y = 60. + 18. * i as f64;
        let dash = if c.dashed {
            " stroke-dasharray=\"6,4\""
        } else {
            ""
        };
        let _ = writeln!(s, "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"{}\" stroke-width=\"2\"{dash}/><text x=\"{}\" y=\"{}\">{}</text>", W - RIGHT + 12., W - RIGHT + 40., rgb(c.color), W - RIGHT + 46., y + 4., esc(&c.label));
    }
    s.push_str("</svg>\n");
    s
}

/// An RGB canvas.
struct Canvas {
    w: usize,
    h: usize,
    px: Vec<u8>,
    font: Option<fontdue::Font>,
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
        }
    }

    fn blend(&mut self, x: i64, y: i64, c: (u8, u8, u8), a: f64) {
        if x < 0 || y < 0 || x >= self.w as i64 || y >= self.h as i64 {
            return;
        }
        let i = (y as usize * self.w + x as usize) * 3;
        for (k, v) in [c.0, c.1, c.2].into_iter().enumerate() {
            let old = f64::from(self.px[i + k]);
            self.px[i + k] = (old + (f64::from(v) - old) * a.clamp(0., 1.)).round() as u8;
        }
    }

    /// A line of width ~1.6 px, anti-aliased by coverage; `dash` in px (0: solid).
    fn line(
        &mut self,
        (x0, y0): (f64, f64),
        (x1, y1): (f64, f64),
        c: (u8, u8, u8),
        dash: f64,
        phase: &mut f64,
    ) {
        // Only the part on the canvas is drawn (a huge or non-finite end,
        // e.g. a residual magnified by 1e308, would otherwise cost without
        // bound).
        let Some(((x0, y0), (x1, y1))) = clip((x0, y0), (x1, y1), self.w as f64, self.h as f64)
        else {
            *phase += (x1 - x0).hypot(y1 - y0);
            return;
        };
        let len = (x1 - x0).hypot(y1 - y0);
        let n = (len * 2.).ceil().max(1.) as usize;
        for k in 0..=n {
            let u = k as f64 / n as f64;
            let d = *phase + u * len;
            if dash > 0. && (d / dash) as i64 % 2 == 1 {
                continue;
            }
            let (x, y) = (x0 + (x1 - x0) * u, y0 + (y1 - y0) * u);
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let (px, py) = (x.round() as i64 + dx, y.round() as i64 + dy);
                    let dist = (px as f64 - x).hypot(py as f64 - y);
                    self.blend(px, py, c, (1.3 - dist).clamp(0., 1.) * 0.6);
                }
            }
        }
        *phase += len;
    }

    fn text(&mut self, s: &str, x: f64, y: f64, size: f32, anchor: f64) {
        let Some(font) = self.font.take() else { return };
        let width: f32 = s
            .chars()
            .map(|ch| font.metrics(ch, size).advance_width)
            .sum();
        let mut pen = x - f64::from(width) * anchor;
        for ch in s.chars() {
            let (m, bitmap) = font.rasterize(ch, size);
            let top = y - f64::from(m.height as i32 + m.ymin);
            for r in 0..m.height {
                for col in 0..m.width {
                    let a = f64::from(bitmap[r * m.width + col]) / 255.;
                    if a > 0. {
                        self.blend(
                            (pen + f64::from(m.xmin)) as i64 + col as i64,
                            top as i64 + r as i64,
                            (0, 0, 0),
                            a,
                        );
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

/// The figure as a PNG image; `false` in the flag when no font was found
/// (the plot is drawn without text).
pub fn png(f: &Figure) -> Result<(Vec<u8>, bool), String> {
    let l = f.layout();
    let mut c = Canvas::new(W as usize, H as usize);
    let has_font = c.font.is_some();
    let grey = (200, 200, 200);
    let black = (0, 0, 0);
    c.text(&f.title, W / 2., 28., 16., 0.5);
    for (p, (curves, name)) in f.panels.iter().map(|(l, c)| (c, l)).enumerate() {
        let q = &l.panels[p];
        for v in ticks(q.lo, q.hi, 5) {
            let y = l.y(p, v);
            c.line((LEFT, y), (W - RIGHT, y), grey, 0., &mut 0.);
            c.text(&label(v), LEFT - 6., y + 4., 12., 1.);
        }
        let corners = [
            (LEFT, q.y0),
            (W - RIGHT, q.y0),
            (W - RIGHT, q.y1),
            (LEFT, q.y1),
            (LEFT, q.y0),
        ];
        for w in corners.windows(2) {
            c.line(w[0], w[1], black, 0., &mut 0.);
        }
        c.text(name, 8., q.y0 - 6., 12., 0.);
        for &(t, col) in &f.marks {
            let x = l.x(t);
            c.line((x, q.y0), (x, q.y1), col, 3., &mut 0.);
        }
        for cv in curves.iter() {
            let mut phase = 0.;
            let pts: Vec<(f64, f64)> = cv
                .points
                .iter()
                .map(|&(t, v)| (l.x(t), l.y(p, v)))
                .collect();
            for w in pts.windows(2) {
                c.line(
                    w[0],
                    w[1],
                    cv.color,
                    if cv.dashed { 6. } else { 0. },
                    &mut phase,
                );
            }
        }
    }
    for t in ticks(l.t_lo, l.t_hi, 8) {
        c.text(
            &label(t),
            l.x(t),
            l.panels.last().map_or(0., |p| p.y1) + 18.,
            12.,
            0.5,
        );
    }
    c.text(&f.x_label, (LEFT + W - RIGHT) / 2., H - 20., 12., 0.5);
    for (i, cv) in f.panels.iter().flat_map(|(_, c)| c).enumerate() {
        let y = 60. + 18. * i as f64;
        c.line(
            (W - RIGHT + 12., y),
            (W - RIGHT + 40., y),
            cv.color,
            if cv.dashed { 6. } else { 0. },
            &mut 0.,
        );
        c.text(&cv.label, W - RIGHT + 46., y + 4., 12., 0.);
    }
    Ok((c.png()?, has_font))
}

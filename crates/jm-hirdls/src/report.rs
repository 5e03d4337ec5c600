//! The pretest report: the memo's "test algorithm" that checks a proposed
//! scan table before it is uploaded — peak accelerations, peak rates,
//! extreme travel, average power, and every violation of the design limits.

use super::config::{AxisConfig, CheckedConfig};
#[cfg(test)]
use super::interp::Motion;
use super::interp::{AccelProfile, Half, MirrorAxis, Segment};
use super::table::ScanTable;
use std::fmt::Write as _;

/// What one axis does over the whole table.
///
/// Times in seconds from the table's start; angles, rates and
/// accelerations in the table's units; power in the units the motor model
/// gives (`R*current^2`).
///
/// ```
/// let r = jm_hirdls::AxisReport::default();
/// assert_eq!(r.peak_accel, 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub struct AxisReport {
    /// Largest |acceleration| (the profile's peak, not its mean).
    pub peak_accel: f64,
    /// Largest |rate| (the initial state's included).
    pub peak_rate: f64,
    /// When the largest |rate| occurs.
    pub peak_rate_time: f64,
    /// Lowest angle, including the initial state and turning points inside
    /// intervals.
    pub min_angle: f64,
    /// When the lowest angle occurs.
    pub min_angle_time: f64,
    /// Highest angle (as `min_angle`).
    pub max_angle: f64,
    /// When the highest angle occurs.
    pub max_angle_time: f64,
    /// Copper loss averaged over the table's duration.
    pub avg_power: f64,
}

/// Which design limit an entry passes.
///
/// ```
/// assert_eq!(jm_hirdls::ViolationKind::Rate.name(), "rate");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ViolationKind {
    /// The angle leaves `[min, max]`.
    Angle,
    /// |rate| passes `rate_max`.
    Rate,
    /// |acceleration| passes `accel_max`.
    Accel,
}

impl ViolationKind {
    /// `"angle"`, `"rate"` or `"accel"`.
    ///
    /// ```
    /// assert_eq!(jm_hirdls::ViolationKind::Accel.name(), "accel");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ViolationKind::Angle => "angle",
            ViolationKind::Rate => "rate",
            ViolationKind::Accel => "accel",
        }
    }
}

/// One violation: entry (from 1, in file order), axis, kind, the worst value
/// in that entry, and the limit it passes.
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, Entry, MirrorAxis, MirrorState, Report, ScanTable, ViolationKind};
/// let cfg = Config::example().check().unwrap();
/// let past = cfg.el.max + 1.0; // an entry that ends above elevation's limit
/// let e = Entry { dt: 1000.0, az: 0.0, el: past, az_rate: 0.0, el_rate: 0.0 };
/// let t = ScanTable::new(MirrorState::default(), vec![e])?;
/// let v = Report::new(&t, &cfg, AccelProfile::Constant)?.violations[0];
/// assert_eq!((v.entry, v.axis, v.kind), (1, MirrorAxis::El, ViolationKind::Angle));
/// assert!(v.value > v.limit);
/// # Ok::<(), jm_hirdls::InputError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Violation {
    /// Entry number, from 1.
    pub entry: usize,
    /// The axis.
    pub axis: MirrorAxis,
    /// The limit passed.
    pub kind: ViolationKind,
    /// The worst value within the entry (signed for angles and rates).
    pub value: f64,
    /// The limit (`min` or `max` for angles).
    pub limit: f64,
}

/// The pretest report of a table under a configuration and a profile.
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, Report, ScanTable};
/// let c = Config::example().check().unwrap();
/// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n0.5,1000,0,0,0\n")?;
/// let r = Report::new(&t, &c, AccelProfile::Constant).unwrap();
/// assert!(r.violations.is_empty());
/// assert_eq!(r.az.peak_accel, 16_000.0); // 4*1000/0.5²
/// # Ok::<(), jm_hirdls::CsvError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Report {
    /// The profile evaluated.
    pub profile: AccelProfile,
    /// Total duration of the table.
    pub duration: f64,
    /// Azimuth.
    pub az: AxisReport,
    /// Elevation.
    pub el: AxisReport,
    /// Every violation, in entry order, then azimuth before elevation.
    pub violations: Vec<Violation>,
}

/// 8-point Gauss–Legendre on [-1, 1]: exact for polynomials up to degree
/// 15, and within about 1e-10 of the sinusoidal profiles' spring terms.
const GAUSS: [(f64, f64); 8] = [
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// The 8 quadrature nodes of a half as fractions `u` of it, with the sine
/// and cosine of the profile's phase there (fixed for every half, since the
/// phase is `PI*u` or `2*PI*u`), and the weights.
struct Nodes([(f64, f64, f64, f64); 8]);

impl Nodes {
    fn new(profile: AccelProfile) -> Nodes {
        Nodes(GAUSS.map(|(x, w)| {
            let u = 0.5 * (x + 1.);
            let phase = profile.phase(u, 1.);
            (u, 0.5 * w, phase.sin(), phase.cos())
        }))
    }
}

/// Energy of one half: `R/K_t² * ∫ (J*alpha + k*(theta - neutral))²`.
/// The `J²*∫alpha²` part is closed form (`∫alpha² = a²h * 1, PI²/8, 3/2`);
/// only the spring terms need quadrature.
fn half_energy(half: &Half, profile: AccelProfile, nodes: &Nodes, c: &AxisConfig) -> f64 {
    let (a, h) = (half.a, half.h);
    let alpha2 = a
        * a
        * h
        * match profile {
            AccelProfile::Constant => 1.,
            AccelProfile::SineBell => std::f64::consts::PI * std::f64::consts::PI / 8.,
            AccelProfile::Versine => 1.5,
        };
    let mut torque2 = c.inertia * c.inertia * alpha2;
    if c.spring != 0. {
        for &(u, w, sin_x, cos_x) in &nodes.0 {
            let p = half.at_phase(profile, u * h, sin_x, cos_x);
            let d = c.spring * (p.angle - c.neutral);
            torque2 += h * w * (2. * c.inertia * p.accel * d + d * d);
        }
    }
    c.resistance * torque2 / (c.torque_constant * c.torque_constant)
}

/// Extremes of one axis over one entry.
struct EntryStats {
    peak_accel: f64,
    rate: (f64, f64), // signed value with the largest |rate|, time
    min: (f64, f64),  // angle, time
    max: (f64, f64),  // angle, time
    energy: f64,
}

fn entry_stats(
    seg: &Segment,
    profile: AccelProfile,
    nodes: &Nodes,
    cfg: &AxisConfig,
) -> EntryStats {
    let halves = seg.halves();
    let mut st = EntryStats {
        peak_accel: 0.,
        rate: (seg.w0, seg.t0),
        min: (seg.th0, seg.t0),
        max: (seg.th0, seg.t0),
        energy: 0.,
    };
    let see = |angle: f64, rate: f64, t: f64, st: &mut EntryStats| {
        if rate.abs() > st.rate.0.abs() {
            st.rate = (rate, t);
        }
        if angle < st.min.0 {
            st.min = (angle, t);
        }
        if angle > st.max.0 {
            st.max = (angle, t);
        }
    };
    for half in &halves {
        let Half { t0, a, h, .. } = *half;
        st.peak_accel = st.peak_accel.max(a.abs() * profile.peak_factor());
        // The rate's extremes are at the half's ends (it is monotone inside);
        // the angle's are there or where the rate crosses zero.
        let (angle, rate) = half.end();
        see(angle, rate, t0 + h, &mut st);
        if let Some(s) = half.turn(profile) {
            let x = half.at(profile, s);
            see(x.angle, x.rate, t0 + s, &mut st);
        }
        st.energy += half_energy(half, profile, nodes, cfg);
    }
    st
}

impl Report {
    /// Pretests `table` under the checked configuration `cfg`
    /// ([`CheckedConfig`]) with `profile`. The violations are held
    /// fallibly: more than memory holds is an error (`table`), not an abort.
    pub fn new(
        table: &ScanTable,
        cfg: &CheckedConfig,
        profile: AccelProfile,
    ) -> Result<Report, super::InputError> {
        let nodes = Nodes::new(profile);
        let mut violations = Vec::new();
        let init = table.initial();
        // One pass over the entries, both axes, each segment made on the fly
        // (no Motion is built: a pretest reads every segment once).
        let mut axes = [
            (MirrorAxis::Az, init.az, init.az_rate),
            (MirrorAxis::El, init.el, init.el_rate),
        ]
        .map(|(axis, th, w)| {
            (
                axis,
                AxisReport {
                    peak_rate: w.abs(),
                    min_angle: th,
                    max_angle: th,
                    ..AxisReport::default()
                },
                0.,
            )
        });
        let (mut prev, mut t0) = (init, 0.);
        for (i, e) in table.entries().iter().enumerate() {
            let segs = [
                Segment::new(t0, e.dt, prev.az, prev.az_rate, e.az, e.az_rate),
                Segment::new(t0, e.dt, prev.el, prev.el_rate, e.el, e.el_rate),
            ];
            for ((axis, r, energy), seg) in axes.iter_mut().zip(&segs) {
                let c = cfg.axis(*axis);
                let st = entry_stats(seg, profile, &nodes, c);
                *energy += st.energy;
                r.peak_accel = r.peak_accel.max(st.peak_accel);
                if st.rate.0.abs() > r.peak_rate {
                    (r.peak_rate, r.peak_rate_time) = (st.rate.0.abs(), st.rate.1);
                }
                if st.min.0 < r.min_angle {
                    (r.min_angle, r.min_angle_time) = st.min;
                }
                if st.max.0 > r.max_angle {
                    (r.max_angle, r.max_angle_time) = st.max;
                }
                // Held fallibly: a table can have millions of violations.
                let mut flag = |kind, value, limit| {
                    violations.try_reserve(1).map_err(|_| {
                        super::InputError::new("table", super::error::NO_MEMORY_VIOLATIONS)
                    })?;
                    violations.push(Violation {
                        entry: i + 1,
                        axis: *axis,
                        kind,
                        value,
                        limit,
                    });
                    Ok::<(), super::InputError>(())
                };
                // Each side on its own (an entry can pass both).
                if c.limit_passed(st.min.0) == Some(c.min) {
                    flag(ViolationKind::Angle, st.min.0, c.min)?;
                }
                if c.limit_passed(st.max.0) == Some(c.max) {
                    flag(ViolationKind::Angle, st.max.0, c.max)?;
                }
                if st.rate.0.abs() > c.rate_max {
                    flag(ViolationKind::Rate, st.rate.0, c.rate_max)?;
                }
                if st.peak_accel > c.accel_max {
                    flag(ViolationKind::Accel, st.peak_accel, c.accel_max)?;
                }
            }
            t0 += e.dt;
            prev = e.state();
        }
        let duration = t0;
        for (_, r, energy) in &mut axes {
            r.avg_power = if duration > 0. {
                *energy / duration
            } else {
                0.
            };
        }
        // Inside the numeric domain the motion is finite, but the power
        // model multiplies three inputs: never report an overflow as a value.
        for (axis, r, _) in &axes {
            let all = [
                r.peak_accel,
                r.peak_rate,
                r.min_angle,
                r.max_angle,
                r.avg_power,
            ];
            if !all.iter().all(|x| x.is_finite()) {
                return Err(super::InputError::new(
                    format!("config {}", axis.name()),
                    "gives a result that is not finite (the table's and the motor model's numbers are too large together)",
                ));
            }
        }
        Ok(Report {
            profile,
            duration,
            az: axes[0].1,
            el: axes[1].1,
            violations,
        })
    }

    /// The report as one JSON value (the `jm scan check --json` format;
    /// feature `json`, as [`SafingPlan::json`](super::SafingPlan::json)). A
    /// non-finite number is an error naming it (a report never holds one:
    /// [`Report::new`] refuses them).
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, Report, ScanTable};
    /// let c = Config::example().check().unwrap();
    /// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n0.5,1000,0,0,0\n").unwrap();
    /// let j = Report::new(&t, &c, AccelProfile::Constant).unwrap().json().unwrap();
    /// assert_eq!((j["profile"].as_str(), j["duration"].as_f64()), (Some("const"), Some(0.5)));
    /// assert_eq!(j["axes"]["az"]["max_angle"], 1000.0);
    /// assert!(j["violations"].as_array().unwrap().is_empty());
    /// ```
    #[cfg(feature = "json")]
    pub fn json(&self) -> Result<serde_json::Value, String> {
        use jm_core::json::num;
        let axis = |a: &AxisReport| -> Result<serde_json::Value, String> {
            Ok(serde_json::json!({
                "peak_accel": num("peak_accel", a.peak_accel)?,
                "peak_rate": num("peak_rate", a.peak_rate)?,
                "peak_rate_time": num("peak_rate_time", a.peak_rate_time)?,
                "min_angle": num("min_angle", a.min_angle)?,
                "min_angle_time": num("min_angle_time", a.min_angle_time)?,
                "max_angle": num("max_angle", a.max_angle)?,
                "max_angle_time": num("max_angle_time", a.max_angle_time)?,
                "avg_power": num("avg_power", a.avg_power)?,
            }))
        };
        let violations = self
            .violations
            .iter()
            .map(|v| {
                Ok(serde_json::json!({
                    "entry": v.entry,
                    "axis": v.axis.name(),
                    "kind": v.kind.name(),
                    "value": num("value", v.value)?,
                    "limit": num("limit", v.limit)?,
                }))
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(serde_json::json!({
            "profile": self.profile.name(),
            "duration": num("duration", self.duration)?,
            "axes": {"az": axis(&self.az)?, "el": axis(&self.el)?},
            "violations": violations,
        }))
    }

    /// The report as readable text.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, Report, ScanTable};
    /// let c = Config::example().check().unwrap();
    /// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n0.5,1000,0,0,0\n").unwrap();
    /// let text = Report::new(&t, &c, AccelProfile::Versine).unwrap().to_text();
    /// assert!(text.contains("no limit violated"));
    /// ```
    #[must_use]
    pub fn to_text(&self) -> String {
        use jm_core::text::fmt_g;
        let g = |x: f64| fmt_g(x, 7);
        let mut s = String::new();
        let _ = writeln!(
            s,
            "HIRDLS scan-table pretest: profile {}, duration {}",
            self.profile.name(),
            g(self.duration)
        );
        let _ = writeln!(
            s,
            "power model: torque = J*alpha + spring*(angle - neutral), loss = R*(torque/K_t)^2, averaged over the table"
        );
        let _ = writeln!(
            s,
            "{:<4} {:>14} {:>14} {:>10} {:>14} {:>10} {:>14} {:>10} {:>14}",
            "axis",
            "peak accel",
            "peak rate",
            "at t",
            "min angle",
            "at t",
            "max angle",
            "at t",
            "avg power"
        );
        for (name, a) in [("az", &self.az), ("el", &self.el)] {
            let _ = writeln!(
                s,
                "{name:<4} {:>14} {:>14} {:>10} {:>14} {:>10} {:>14} {:>10} {:>14}",
                g(a.peak_accel),
                g(a.peak_rate),
                g(a.peak_rate_time),
                g(a.min_angle),
                g(a.min_angle_time),
                g(a.max_angle),
                g(a.max_angle_time),
                g(a.avg_power)
            );
        }
        if self.violations.is_empty() {
            let _ = writeln!(s, "no limit violated");
        } else {
            let _ = writeln!(s, "{} violation(s):", self.violations.len());
            for v in &self.violations {
                let _ = writeln!(
                    s,
                    "  entry {}: {} {} {} beyond limit {}",
                    v.entry,
                    v.axis.name(),
                    v.kind.name(),
                    g(v.value),
                    g(v.limit)
                );
            }
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::at_rest;
    use crate::{Config, Entry, MirrorState};
    use approx::assert_relative_eq;

    /// An interior extreme: the rate goes through zero inside a half.
    #[test]
    fn interior_extreme_of_travel_is_found() {
        // From angle 0 at rate +1000 to angle 100 at rest in 1 s:
        // a_F = 4*100 - 3*1000 = -2600 and w_m = 200 - 500 = -300, so the
        // rate crosses zero inside the first half and the mirror overshoots.
        let t = ScanTable::new(
            MirrorState {
                az_rate: 1000.,
                ..Default::default()
            },
            vec![Entry::new(1., 100., 0., 0., 0.)],
        )
        .unwrap();
        let c = Config::example().check().unwrap();
        for p in [
            AccelProfile::Constant,
            AccelProfile::SineBell,
            AccelProfile::Versine,
        ] {
            let r = Report::new(&t, &c, p).unwrap();
            assert!(r.az.max_angle > 100.0, "{p:?}: {}", r.az.max_angle);
            assert!(r.az.max_angle_time > 0. && r.az.max_angle_time < 0.5);
            // A true maximum: a fine scan of the motion finds nothing higher.
            let m = Motion::new(&t, p);
            let scan = (0..=100_000)
                .map(|i| m.eval(MirrorAxis::Az, i as f64 * 1e-5).angle)
                .fold(f64::MIN, f64::max);
            assert!(r.az.max_angle >= scan - 1e-9);
            assert_relative_eq!(r.az.max_angle, scan, max_relative = 1e-9);
            // And the rate is zero there.
            assert!(m.eval(MirrorAxis::Az, r.az.max_angle_time).rate.abs() < 1e-6);
        }
        // Constant acceleration, closed form: w0²/(2|a_F|) at s = w0/|a_F|.
        let r = Report::new(&t, &c, AccelProfile::Constant).unwrap();
        assert_relative_eq!(
            r.az.max_angle,
            1000. * 1000. / (2. * 2600.),
            max_relative = 1e-12
        );
        assert_relative_eq!(r.az.max_angle_time, 1000. / 2600., max_relative = 1e-12);
    }

    /// Average power matches the closed form for constant acceleration.
    #[test]
    fn average_power_closed_form_for_constant_acceleration() {
        let c = Config::example().check().unwrap();
        let t = ScanTable::new(
            MirrorState::default(),
            vec![
                Entry::new(0.5, 1000., 200., 0., 100.),
                Entry::new(0.25, 900., 300., 50., 0.),
            ],
        )
        .unwrap();
        let r = Report::new(&t, &c, AccelProfile::Constant).unwrap();
        // Azimuth has no spring: loss R*(J*a/K_t)² constant in each half.
        let m = Motion::new(&t, AccelProfile::Constant);
        let a = &c.az;
        let energy: f64 = m
            .segments(MirrorAxis::Az)
            .iter()
            .map(|s| {
                let h = s.dt / 2.;
                [s.a_first, s.a_second]
                    .iter()
                    .map(|acc| a.resistance * (a.inertia * acc / a.torque_constant).powi(2) * h)
                    .sum::<f64>()
            })
            .sum();
        assert_relative_eq!(r.az.avg_power, energy / 0.75, max_relative = 1e-12);
        assert!(r.az.avg_power > 0.);
    }

    /// Average power matches a fine quadrature for every profile (with the
    /// elevation spring, whose terms are integrated by 8-point Gauss–Legendre).
    #[test]
    fn average_power_matches_fine_quadrature() {
        let mut c = Config::example();
        c.el.spring = 5e-6;
        let c = c.check().unwrap();
        let t = ScanTable::new(
            MirrorState {
                el: 100.,
                ..Default::default()
            },
            vec![
                Entry::new(0.5, 1000., 2000., 0., 100.),
                Entry::new(0.25, 900., 3000., 50., 0.),
                Entry::new(1.0, 0., -500., 0., 0.),
            ],
        )
        .unwrap();
        for p in [
            AccelProfile::Constant,
            AccelProfile::SineBell,
            AccelProfile::Versine,
        ] {
            let r = Report::new(&t, &c, p).unwrap();
            let m = Motion::new(&t, p);
            for (axis, got) in [
                (MirrorAxis::Az, r.az.avg_power),
                (MirrorAxis::El, r.el.avg_power),
            ] {
                // Midpoint rule inside each half separately, so that no node
                // sits on a jump of the acceleration.
                let n = 4000;
                let mut energy = 0.;
                for seg in m.segments(axis) {
                    let h = seg.dt / 2.;
                    for k in 0..2 * n {
                        let t = seg.t0 + h * (k as f64 + 0.5) / n as f64;
                        let s = m.eval(axis, t);
                        energy += c.axis(axis).power(s.accel, s.angle) * h / n as f64;
                    }
                }
                let fine = energy / m.duration();
                // Measured: <= 2.4e-9 (the reference's own error included).
                assert_relative_eq!(got, fine, max_relative = 1e-7);
            }
        }
    }

    #[test]
    fn violations_name_entry_axis_kind_value_and_limit() {
        let c = Config::example().check().unwrap();
        let t = at_rest(vec![
            Entry::new(1., 1000., 0., 0., 0.),
            Entry::new(0.1, 1000., 60_000., 0., 0.),
            Entry::new(1., 1000., 0., 30_000., 0.),
        ]);
        let r = Report::new(&t, &c, AccelProfile::Constant).unwrap();
        let kinds: Vec<(usize, MirrorAxis, ViolationKind)> = r
            .violations
            .iter()
            .map(|v| (v.entry, v.axis, v.kind))
            .collect();
        assert!(kinds.contains(&(2, MirrorAxis::El, ViolationKind::Angle)));
        assert!(kinds.contains(&(2, MirrorAxis::El, ViolationKind::Accel)));
        assert!(kinds.contains(&(2, MirrorAxis::El, ViolationKind::Rate)));
        assert!(kinds.contains(&(3, MirrorAxis::Az, ViolationKind::Rate)));
        assert!(!kinds.iter().any(|k| k.0 == 1));
        let v = r
            .violations
            .iter()
            .find(|v| v.kind == ViolationKind::Angle)
            .unwrap();
        assert_eq!((v.value, v.limit), (60_000., 50_000.));
        assert!(r
            .to_text()
            .contains("entry 2: el angle 60000 beyond limit 50000"));
        #[cfg(feature = "json")]
        assert!(r.json().unwrap()["violations"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!({
                "entry": 2, "axis": "el", "kind": "angle", "value": 60000.0, "limit": 50000.0
            })));
    }
}

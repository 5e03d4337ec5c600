//! A safing plan as JSON (feature `json`): what `jm scan safe --json`
//! writes and the Python package returns.

use super::{AxisSafing, Pieces, SafingPlan};
use crate::config::{AxisConfig, Config};
use jm_core::json::num;
use serde_json::{json, Value};

impl SafingPlan {
    /// The plan as `jm scan safe --json` prints it (feature "json"): each
    /// axis's case, accelerations, pieces, travel and `alpha_x`/`alpha_E`,
    /// the method, the limits and the e-stop; a number that is not finite
    /// is an error.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let c = Config::example().check().unwrap();
    /// let p = SafingPlan::from_state(MirrorState { az: 1000.0, ..Default::default() }, 0.0, &c, AccelProfile::Constant).unwrap();
    /// let j = p.json(&c).unwrap();
    /// assert_eq!(j["method"], "memo");
    /// assert_eq!(j["az"]["pieces"].as_array().unwrap().len(), 2);
    /// ```
    pub fn json(&self, cfg: &Config) -> Result<Value, String> {
        let p = self;
        let pieces = |ps: &Pieces| {
            ps.as_slice()
                .iter()
                .map(|q| Ok(json!({"duration": num("duration", q.duration)?, "accel": num("accel", q.accel)?})))
                .collect::<Result<Vec<Value>, String>>()
        };
        let axis = |a: &AxisSafing, c: &AxisConfig| -> Result<Value, String> {
            Ok(json!({
                "case": a.case.number(),
                "accel_first": num("accel_first", a.accel_first)?,
                "accel_second": num("accel_second", a.accel_second)?,
                "pieces": pieces(&a.pieces)?,
                "travel": {"min": num("travel", a.travel.min)?, "max": num("travel", a.travel.max)?},
                "safing_accel": num("safing_accel", c.safing_accel)?,
                "emergency_accel": num("emergency_accel", c.emergency_accel)?,
            }))
        };
        let limit = match p.limit_passed {
            Some((ax, l)) => json!({"axis": ax.name(), "limit": num("limit", l)?}),
            None => Value::Null,
        };
        let mut doc = json!({
            "interval": num("interval", p.interval)?,
            "start_time": num("start_time", p.start_time)?,
            "start": {
                "az": num("az", p.start.az)?,
                "el": num("el", p.start.el)?,
                "az_rate": num("az_rate", p.start.az_rate)?,
                "el_rate": num("el_rate", p.start.el_rate)?,
            },
            "az": axis(&p.az, &cfg.az)?,
            "el": axis(&p.el, &cfg.el)?,
            "extended": p.extended,
            "speed_limit_met": p.speed_limit_met,
            "method": p.method.name(),
            "profile": p.profile().name(),
            "within_limits": p.within_limits,
            "limit_passed": limit.clone(),
            "duration": num("duration", p.duration())?,
        });
        if let Some(e) = &p.estop {
            doc["estop"] = json!({
                "time": num("time", e.time)?,
                "axis": e.axis.name(),
                "limit": limit,
                "az": e.az.json(e.time)?,
                "el": e.el.json(e.time)?,
            });
        }
        Ok(doc)
    }
}

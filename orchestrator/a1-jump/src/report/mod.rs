//! The jumping sections of a run's report: the evaluation (summary.json), the paper's
//! figures (CoM and pitch with contact phases, Figs. 5, 6, 9; ground-reaction forces,
//! Figs. 7, 8; torques against the motor limit; the friction cone; MPC solve times) and an
//! animation of the planar robot over the stones; for a 3D run also a top view and the
//! lateral drift, yaw and roll ([`three_d`]). The sweep report is [`sweep`].
//!
//! Every plot reads its columns from results.csv by name; a column the scenario did not log
//! leaves its line out and says so on the page (the report never invents a signal).

mod animation;
mod figures;
pub mod reference;
pub mod sweep;
pub mod three_d;

use std::path::Path;

use fmi_master::Spread;
use run_report::{Marker, Page, ReportError, Run};
use serde_json::Value;

pub use animation::{animated_svg, robot_frames, Frame};

/// summary.json as the report reads it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct JumpSummary {
    /// The verdict.
    pub success: bool,
    /// Landing stones.
    pub stones_total: u64,
    /// Stones landed.
    pub stones_landed: u64,
    /// `(kind, reason, time)` of the failure.
    pub failure: Option<(String, String, f64)>,
    /// `(stone, time, front error, rear error)` per landed stone.
    pub landings: Vec<(u64, f64, f64, f64)>,
    /// `(jump, foot, time, stone, error)` per touchdown after a flight.
    pub touchdowns: Vec<(u64, String, f64, i64, f64)>,
    /// Max |torque| per motor.
    pub max_abs_torque_n_m: Vec<f64>,
    /// Max |Fx/Fz|.
    pub max_abs_fx_over_fz: Option<f64>,
    /// Solve-time spread.
    pub mpc_solve_time_ms: Option<Spread>,
    /// A 3D run's lateral verdict and where its feet came down; `None` for a planar run.
    pub three_d: Option<three_d::Summary3D>,
}

impl JumpSummary {
    /// Reads `path` (summary.json); a malformed file names its line and column.
    pub fn read(path: &Path) -> Result<JumpSummary, ReportError> {
        let v = run_report::read_json(path)?;
        let missing = |what: &str| ReportError::Missing {
            path: path.to_path_buf(),
            what: format!("no {what} (is this a jumping run's summary.json?)"),
        };
        let f = |v: &Value, k: &str| v.get(k).and_then(Value::as_f64).unwrap_or(f64::NAN);
        let success = v
            .get("success")
            .and_then(Value::as_bool)
            .ok_or_else(|| missing("\"success\""))?;
        let list = |k: &str| {
            v.get(k)
                .and_then(Value::as_array)
                .cloned()
                .unwrap_or_default()
        };
        Ok(JumpSummary {
            success,
            stones_total: v
                .get("stones_total")
                .and_then(Value::as_u64)
                .ok_or_else(|| missing("\"stones_total\""))?,
            stones_landed: v.get("stones_landed").and_then(Value::as_u64).unwrap_or(0),
            failure: v.get("failure").filter(|x| !x.is_null()).map(|x| {
                (
                    x.get("kind")
                        .and_then(Value::as_str)
                        .unwrap_or("")
                        .to_string(),
                    x.get("reason")
                        .and_then(Value::as_str)
                        .unwrap_or("")
                        .to_string(),
                    f(x, "time_s"),
                )
            }),
            landings: list("landings")
                .iter()
                .map(|l| {
                    (
                        l.get("stone").and_then(Value::as_u64).unwrap_or(0),
                        f(l, "time_s"),
                        f(l, "front_error_m"),
                        f(l, "rear_error_m"),
                    )
                })
                .collect(),
            touchdowns: list("touchdowns")
                .iter()
                .map(|t| {
                    (
                        t.get("jump").and_then(Value::as_u64).unwrap_or(0),
                        t.get("foot")
                            .and_then(Value::as_str)
                            .unwrap_or("")
                            .to_string(),
                        f(t, "time_s"),
                        t.get("stone").and_then(Value::as_i64).unwrap_or(-1),
                        f(t, "error_m"),
                    )
                })
                .collect(),
            max_abs_torque_n_m: list("max_abs_torque_n_m")
                .iter()
                .map(|x| x.as_f64().unwrap_or(f64::NAN))
                .collect(),
            max_abs_fx_over_fz: v.get("max_abs_fx_over_fz").and_then(Value::as_f64),
            mpc_solve_time_ms: v.get("mpc_solve_time_ms").and_then(|s| {
                Some(Spread {
                    median: s.get("median")?.as_f64()?,
                    p99: s.get("p99")?.as_f64()?,
                    max: s.get("max")?.as_f64()?,
                })
            }),
            three_d: three_d::Summary3D::read(&v),
        })
    }
}

/// Whether `dir` holds a jumping run (a summary.json beside its run.json).
pub fn is_jumping_run(dir: &Path) -> bool {
    dir.join("summary.json").is_file()
}

/// The whole report of a jumping run: the generic page with the jumping sections first.
/// A failed run's failure time (from summary.json) is marked in every plot.
pub fn page(run: &mut Run) -> Result<Page, ReportError> {
    let summary = JumpSummary::read(&run.dir.join("summary.json"))?;
    if run.failure.is_none() {
        if let Some((kind, reason, t)) = &summary.failure {
            run.failure = Some(Marker {
                time_s: *t,
                label: format!("{kind}: {reason}"),
            });
        }
    }
    let mut page = run_report::generic::base_page(run);
    figures::add_summary(run, &summary, &mut page);
    animation::add(run, &mut page);
    three_d::add(run, &summary, &mut page);
    figures::add_paper_figures(run, &summary, &mut page);
    run_report::generic::add_time_plots(run, &mut page, true);
    run_report::generic::add_provenance(run, &mut page);
    Ok(page)
}

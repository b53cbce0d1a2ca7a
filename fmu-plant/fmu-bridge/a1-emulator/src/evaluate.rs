//! `a1-emulator evaluate`: the jump evaluation of a bridge run on the emulator's ground truth,
//! and the estimator's errors against it (x, z, pitch and the velocities; with a 3D physics's
//! truth also y, roll and yaw).

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Parser;
use fmi_master::Overrides;

#[derive(Parser)]
pub(crate) struct EvalArgs {
    /// The scenario the bridge ran.
    #[arg(long)]
    scenario: PathBuf,
    /// The emulator's ground-truth log.
    #[arg(long)]
    truth: PathBuf,
    /// The bridge run's results.csv (MPC signals; Plant.base_* are the estimates).
    #[arg(long)]
    results: PathBuf,
    /// Where to write the evaluation (JSON).
    #[arg(long)]
    output: PathBuf,
}

/// A CSV of numbers by column name.
pub(crate) struct Table {
    pub(crate) cols: HashMap<String, usize>,
    pub(crate) rows: Vec<Vec<f64>>,
}

impl Table {
    pub(crate) fn read(path: &Path) -> Result<Table> {
        let (header, rows) =
            fmi_master::read_csv(path).with_context(|| format!("reading {}", path.display()))?;
        let cols = header
            .iter()
            .enumerate()
            .map(|(i, h)| (h.clone(), i))
            .collect();
        let rows = rows
            .iter()
            .map(|r| {
                r.iter()
                    .map(|v| v.parse::<f64>().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect();
        Ok(Table { cols, rows })
    }

    pub(crate) fn col(&self, name: &str) -> Result<usize> {
        self.cols
            .get(name)
            .copied()
            .with_context(|| format!("no column {name}"))
    }
}

pub(crate) fn evaluate(a: &EvalArgs) -> Result<bool> {
    let loaded = fmi_master::load(&a.scenario, &Overrides::default(), orchestrator::TASKS)?;
    let Some(te) = loaded.spec.evaluator.clone() else {
        bail!("{} has no evaluation", a.scenario.display());
    };
    let mut ev = (te.make)();
    let truth = Table::read(&a.truth)?;
    let results = Table::read(&a.results)?;
    let t_col = truth.col("time")?;
    let tick_col = truth.col("tick")?;
    let Some(first) = truth.rows.first() else {
        bail!("{} is empty", a.truth.display());
    };
    let t0_tick = first[tick_col] - first[t_col];
    // Events: (physics time, group, values).
    let mut events: Vec<(f64, usize, Vec<f64>)> = Vec::new();
    let groups = ev.signals();
    let res_time = results.col("time")?;
    let res_tick = results.col("Plant.link_tick")?;
    // The run ends with the newest state the bridge received: after it the master has stopped,
    // the robot holds the last command until its own watchdog puts it in damping and then
    // sinks (the emulator runs on for a second), which is not part of the run.
    let physics_end = truth.rows.last().map_or(0.0, |r| r[t_col]);
    let run_end = results
        .rows
        .iter()
        .map(|r| r[res_tick] - t0_tick)
        .filter(|t| t.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let run_end = if run_end.is_finite() {
        run_end.min(physics_end)
    } else {
        physics_end
    };
    println!(
        "evaluated on the truth up to the run's end, t = {run_end:.3} s (the newest state the \
         bridge received; the emulator's log goes on to {physics_end:.3} s)"
    );
    for (g, group) in groups.iter().enumerate() {
        if group.component == "Plant" {
            // An optional group the truth lacks (the 3D signals of a planar physics's truth)
            // is skipped, as the master skips it for a plant without them.
            let cols: Vec<usize> = match group
                .variables
                .iter()
                .map(|v| truth.col(v))
                .collect::<Result<Vec<_>>>()
            {
                Ok(c) => c,
                Err(_) if group.optional => continue,
                Err(e) => return Err(e),
            };
            for r in truth.rows.iter().filter(|r| r[t_col] <= run_end) {
                events.push((r[t_col], g, cols.iter().map(|&c| r[c]).collect()));
            }
        } else {
            let cols: Vec<usize> = match group
                .variables
                .iter()
                .map(|v| results.col(&format!("{}.{v}", group.component)))
                .collect::<Result<Vec<_>>>()
            {
                Ok(c) => c,
                Err(_) if group.optional => continue,
                Err(e) => return Err(e),
            };
            // The master's time, mapped to the physics time of the state the bridge had.
            let mut last = f64::NEG_INFINITY;
            for r in &results.rows {
                let _ = r[res_time];
                let t = r[res_tick] - t0_tick;
                if t.is_finite() && t > last {
                    last = t;
                    events.push((t, g, cols.iter().map(|&c| r[c]).collect()));
                }
            }
        }
    }
    events.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    for (t, g, v) in &events {
        ev.sample(*g, *t, v);
    }
    let report = ev.finish(run_end, 0.0);
    println!("{}", report.text);

    // Estimator errors: the bridge's outputs at each logged step against the truth of the same
    // robot tick.
    let by_tick: BTreeMap<i64, usize> = truth
        .rows
        .iter()
        .enumerate()
        .map(|(i, r)| ((r[tick_col] * 1e6).round() as i64, i))
        .collect();
    // The first collision or fall in the truth: after it the robot tumbles and the errors
    // say more about the tumble than about the filter, so they are given both ways.
    let (cc, cf) = (truth.col("collision")?, truth.col("fallen")?);
    let t_fail = truth
        .rows
        .iter()
        .find(|r| r[t_col] <= run_end && (r[cc] != 0.0 || r[cf] != 0.0))
        .map_or(f64::INFINITY, |r| r[t_col]);
    let quantities = Quantity::present(&results, &truth)?;
    let errors = |until: f64| {
        let mut e = Errors::new(quantities.len());
        for r in &results.rows {
            let Some(&i) = by_tick.get(&((r[res_tick] * 1e6).round() as i64)) else {
                continue;
            };
            if truth.rows[i][t_col] >= until {
                continue;
            }
            e.add(&quantities, r, &truth.rows[i]);
        }
        e
    };
    let whole = errors(f64::INFINITY);
    let before = errors(t_fail);
    println!("{}", whole.describe(&quantities, "over the run"));
    if t_fail.is_finite() {
        println!(
            "{}",
            before.describe(
                &quantities,
                &format!("before the first collision or fall, t < {t_fail:.3} s")
            )
        );
    }
    let json = format!(
        "{{\n  \"evaluation\": {},\n  \"estimator\": {},\n  \"estimator_before_failure\": \
         {},\n  \"first_collision_or_fall_s\": {}\n}}\n",
        report.json.trim(),
        whole.json(&quantities),
        before.json(&quantities),
        if t_fail.is_finite() {
            t_fail.to_string()
        } else {
            "null".into()
        }
    );
    std::fs::write(&a.output, json).with_context(|| format!("writing {}", a.output.display()))?;
    Ok(report.success)
}

/// One estimated quantity against its truth.
struct Quantity {
    /// The JSON key's stem (`x` → `x_rms_m`, `x_max_m`).
    key: &'static str,
    /// The unit's suffix in the keys.
    unit: &'static str,
    /// An angle: compared the shorter way round, and printed in degrees.
    angle: bool,
    /// Printed as RMS and max (else RMS only).
    with_max: bool,
    /// Column in the bridge's results and in the truth.
    result_col: usize,
    truth_col: usize,
}

impl Quantity {
    /// The planar five always; y, vy, roll and yaw when both logs have them (a 3D physics's
    /// truth and a bridge that reports them).
    fn present(results: &Table, truth: &Table) -> Result<Vec<Quantity>> {
        const ALL: [(&str, &str, bool, bool, bool); 9] = [
            // (variable, unit, angle, with max, planar)
            ("x", "m", false, true, true),
            ("z", "m", false, true, true),
            ("pitch", "rad", true, true, true),
            ("vx", "m_s", false, false, true),
            ("vz", "m_s", false, false, true),
            ("y", "m", false, true, false),
            ("vy", "m_s", false, false, false),
            ("roll", "rad", true, true, false),
            ("yaw", "rad", true, true, false),
        ];
        let mut out = Vec::new();
        for (key, unit, angle, with_max, planar) in ALL {
            let name = format!("base_{key}");
            let cols = (results.col(&format!("Plant.{name}")), truth.col(&name));
            let (result_col, truth_col) = match cols {
                (Ok(r), Ok(t)) => (r, t),
                (r, t) if planar => (r?, t?),
                _ => continue,
            };
            out.push(Quantity {
                key,
                unit,
                angle,
                with_max,
                result_col,
                truth_col,
            });
        }
        Ok(out)
    }
}

/// Squared sums and maxima of the estimator's errors.
struct Errors {
    n: usize,
    sq: Vec<f64>,
    max: Vec<f64>,
}

impl Errors {
    fn new(len: usize) -> Self {
        Self {
            n: 0,
            sq: vec![0.0; len],
            max: vec![0.0; len],
        }
    }

    fn add(&mut self, q: &[Quantity], result: &[f64], truth: &[f64]) {
        self.n += 1;
        for (k, x) in q.iter().enumerate() {
            let mut d = result[x.result_col] - truth[x.truth_col];
            if x.angle {
                d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
            }
            self.sq[k] += d * d;
            self.max[k] = self.max[k].max(d.abs());
        }
    }

    fn rms(&self, k: usize) -> f64 {
        (self.sq[k] / self.n.max(1) as f64).sqrt()
    }

    fn describe(&self, q: &[Quantity], what: &str) -> String {
        let parts: Vec<String> = q
            .iter()
            .enumerate()
            .map(|(k, x)| {
                let (scale, unit) = match (x.angle, x.unit) {
                    (true, _) => (180.0 / std::f64::consts::PI, "deg"),
                    (false, "m") => (100.0, "cm"),
                    _ => (1.0, "m/s"),
                };
                let name = if x.unit == "m" {
                    format!("base {}", x.key)
                } else {
                    x.key.to_string()
                };
                if x.with_max {
                    format!(
                        "{name} RMS {:.3} {unit}, max {:.3} {unit}",
                        self.rms(k) * scale,
                        self.max[k] * scale
                    )
                } else {
                    format!("{name} RMS {:.3} {unit}", self.rms(k) * scale)
                }
            })
            .collect();
        format!(
            "estimator vs truth {what} ({} steps): {} (targets: max 3 cm, pitch 2 deg)",
            self.n,
            parts.join("; ")
        )
    }

    fn json(&self, q: &[Quantity]) -> String {
        let mut fields = vec![format!("\"steps\": {}", self.n)];
        for (k, x) in q.iter().enumerate() {
            fields.push(format!("\"{}_rms_{}\": {}", x.key, x.unit, self.rms(k)));
            if x.with_max {
                fields.push(format!("\"{}_max_{}\": {}", x.key, x.unit, self.max[k]));
            }
        }
        format!("{{{}}}", fields.join(", "))
    }
}

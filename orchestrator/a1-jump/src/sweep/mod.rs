//! Monte Carlo sweeps: N courses drawn from a spec's distributions ([`spec`], [`draw`]),
//! each run as a jumping scenario through the master, in parallel, with one row per course
//! in `sweep.csv` and the statistics in `sweep.json` ([`table`]).
//!
//! Each course is written out as an ordinary scenario (`courses/NNNNN/scenario.toml`, with
//! its results, run record and summary beside it), so any course of a sweep can be rerun
//! alone with `orchestrator run`. A shard `K/N` (K from 0) runs the courses whose index is
//! K modulo N; [`merge`] joins the shards' files into what the unsharded run writes (all but
//! the wall-clock column `wall_time_s`, which is each course's own).

pub mod draw;
pub mod spec;
pub mod table;

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use fmi_master::{execute, load, ExecuteError, Overrides, RunError, RunOptions};
use rayon::prelude::*;

use crate::evaluate::{signals, Summary};
pub use draw::CourseDraw;
pub use spec::{Distribution, SweepSpec};
pub use table::{wilson_95, Interruption, Layout, SweepSummary};

/// The Tracker -> Plant motor-command connections an actuation latency is put on: each
/// motor's torque and its joint-PD setpoints and gains, which a real robot's motors all
/// receive in one late command.
pub const MOTOR_COMMAND_CONNECTIONS: [&str; 20] = [
    "tau_front_hip",
    "tau_front_knee",
    "tau_rear_hip",
    "tau_rear_knee",
    "q_des_front_hip",
    "q_des_front_knee",
    "q_des_rear_hip",
    "q_des_rear_knee",
    "dq_des_front_hip",
    "dq_des_front_knee",
    "dq_des_rear_hip",
    "dq_des_rear_knee",
    "kp_front_hip",
    "kp_front_knee",
    "kp_rear_hip",
    "kp_rear_knee",
    "kd_front_hip",
    "kd_front_knee",
    "kd_rear_hip",
    "kd_rear_knee",
];

/// A slice of a sweep: the courses `i` with `i % n == k`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// This shard, `0..n`.
    pub k: usize,
    /// Number of shards.
    pub n: usize,
}

impl Shard {
    /// Parses `K/N` (K from 0, as `SLURM_ARRAY_TASK_ID` with `--array=0-(N-1)` and
    /// `JOB_COMPLETION_INDEX` give it).
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard {s:?}: expected K/N, e.g. 0/4"))?;
        let k: usize = k
            .trim()
            .parse()
            .map_err(|_| format!("--shard {s:?}: K is not a whole number"))?;
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| format!("--shard {s:?}: N is not a whole number"))?;
        if n == 0 || k >= n {
            return Err(format!("--shard {s:?}: need 0 <= K < N"));
        }
        Ok(Shard { k, n })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// How to run a sweep.
#[derive(Clone, Debug, Default)]
pub struct SweepOptions {
    /// Folder for sweep.csv, sweep.json and courses/.
    pub output: PathBuf,
    /// Only this slice.
    pub shard: Option<Shard>,
    /// Worker threads (default: one per core).
    pub threads: Option<usize>,
    /// `--replace` for every course.
    pub replace: Vec<(String, PathBuf)>,
}

/// A sweep's error (a course's own failure is a row, not an error).
#[derive(Debug)]
pub struct SweepError(pub String);

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SweepError {}

fn io_error(path: &Path, e: std::io::Error) -> SweepError {
    SweepError(format!("{}: {e}", path.display()))
}

/// What a sweep (or a merge) wrote.
#[derive(Debug)]
pub struct SweepOutcome {
    /// sweep.csv.
    pub csv: PathBuf,
    /// sweep.json.
    pub json: PathBuf,
    /// Its content.
    pub summary: SweepSummary,
}

impl SweepOutcome {
    /// A few lines for the terminal.
    pub fn describe(&self) -> String {
        let s = &self.summary;
        let mut out = format!(
            "sweep: {} courses{}, {} succeeded",
            s.courses_run,
            s.shard
                .as_ref()
                .map(|k| format!(" (shard {k} of {})", s.courses))
                .unwrap_or_default(),
            s.successes
        );
        if let (Some(p), Some([lo, hi])) = (s.success_rate, s.wilson_95) {
            let _ = write!(
                out,
                ": {:.1} % (95 % Wilson interval {:.1}–{:.1} %)",
                100.0 * p,
                100.0 * lo,
                100.0 * hi
            );
        }
        out.push('\n');
        if !s.failures.is_empty() {
            let f: Vec<String> = s.failures.iter().map(|(k, n)| format!("{k} {n}")).collect();
            let _ = writeln!(out, "failures: {}", f.join(", "));
        }
        if let (Some(f), Some(r)) = (s.rms_front_landing_error_m, s.rms_rear_landing_error_m) {
            let _ = writeln!(
                out,
                "RMS landing error over {} landings: front {f:.3} m, rear {r:.3} m",
                s.landings
            );
        }
        if let Some(t) = &s.three_d {
            let spread = |x: &Option<fmi_master::Spread>| {
                x.map_or("–".into(), |x| {
                    format!("median {:.3}, max {:.3}", x.median, x.max)
                })
            };
            let off: Vec<String> = t.feet_off.iter().map(|(k, n)| format!("{k} {n}")).collect();
            let _ = writeln!(
                out,
                "3D over {} courses: max |trunk y| (m) {}; max |yaw| (rad) {}; {} with a \
                 non-foot contact; feet off their stone in the failed jump: {}",
                t.courses,
                spread(&t.max_abs_base_y_m),
                spread(&t.max_abs_yaw_rad),
                t.courses_with_non_foot_contact,
                if off.is_empty() {
                    "none".into()
                } else {
                    off.join(", ")
                }
            );
        }
        let _ = writeln!(out, "({}, {})", self.csv.display(), self.json.display());
        out
    }
}

/// The per-motor command connections of the 3D system (the tracker's outputs and A1Plant3D's
/// inputs of the same names): each of the 12 motors' torque, setpoints and gains.
pub fn per_motor_command_connections() -> Vec<String> {
    ["tau", "q_des", "dq_des", "kp", "kd"]
        .iter()
        .flat_map(|s| {
            a1_model::motors::MOTOR_NAMES
                .iter()
                .map(move |m| format!("{s}_{m}"))
        })
        .collect()
}

/// The scenario text of one course; `plant_3d`: the plant has the 3D signals, whose trunk
/// y, yaw and roll the thin log then keeps too.
fn scenario_text(spec: &SweepSpec, c: &CourseDraw, plant_3d: bool) -> Result<String, SweepError> {
    let system = std::path::absolute(&spec.system).map_err(|e| io_error(&spec.system, e))?;
    let toml_str = |s: &str| toml::Value::String(s.to_string()).to_string();
    let list = |v: &[f64]| {
        let items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
        format!("[{}]", items.join(", "))
    };
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# Course {} of the sweep {} (seed {}), drawn by orchestrator sweep.",
        c.index,
        spec.file.display(),
        spec.seed
    );
    let _ = writeln!(t, "system = {}", toml_str(&system.to_string_lossy()));
    let _ = writeln!(t, "stop_time = {}", toml_str(&spec.stop_time));
    for (component, fmu) in &spec.components {
        let fmu = std::path::absolute(fmu).map_err(|e| io_error(fmu, e))?;
        let _ = writeln!(
            t,
            "\n[components.{}]\nfmu = {}",
            toml_str(component),
            toml_str(&fmu.to_string_lossy())
        );
    }
    let _ = writeln!(t, "\n[course]\ndistances = {}", list(&c.gaps_m));
    if !c.heights_m.is_empty() {
        let _ = writeln!(t, "heights = {}", list(&c.heights_m));
    }
    if let Some([mass, x, z]) = c.payload {
        let _ = writeln!(t, "\n[payload]\nmass = {mass:?}\nx = {x:?}\nz = {z:?}");
    }
    // Drawn plant parameters after the spec's own, which they replace.
    let mut drawn: Vec<(String, String, String)> = Vec::new();
    if let Some(mu) = c.friction_mu {
        drawn.push(("Plant".into(), "friction_mu".into(), format!("{mu:?}")));
    }
    for (parameter, v) in &c.noise {
        drawn.push(("Plant".into(), parameter.to_string(), format!("{v:?}")));
    }
    if !c.noise.is_empty() {
        // Each course its own noise sequence, reproducible from (seed, course index).
        drawn.push((
            "Plant".into(),
            "noise_seed".into(),
            c.noise_seed.to_string(),
        ));
    }
    for (component, variable, v) in &c.parameters {
        drawn.push((component.clone(), variable.clone(), format!("{v:?}")));
    }
    let mut components: Vec<&str> = spec
        .parameters
        .iter()
        .map(|p| p.0.as_str())
        .chain(drawn.iter().map(|p| p.0.as_str()))
        .collect();
    components.dedup();
    components.sort_unstable();
    components.dedup();
    for component in components {
        let _ = writeln!(t, "\n[parameters.{}]", toml_str(component));
        for (c0, var, value) in spec.parameters.iter() {
            let replaced = drawn.iter().any(|d| &d.0 == c0 && &d.1 == var);
            if c0 == component && !replaced {
                let _ = writeln!(t, "{} = {value}", toml_str(var));
            }
        }
        for (c0, var, value) in &drawn {
            if c0 == component {
                let _ = writeln!(t, "{} = {value}", toml_str(var));
            }
        }
    }
    let latency_ms = c
        .latency_s
        .map(|l| (l / draw::LATENCY_GRID_S).round() as u64)
        .unwrap_or(0);
    if latency_ms > 0 {
        // A 3D plant takes the tracker's per-motor commands (its pair inputs are ignored
        // then): the latency goes on those too.
        let per_motor = plant_3d.then(per_motor_command_connections);
        for motor in MOTOR_COMMAND_CONNECTIONS
            .iter()
            .map(|m| m.to_string())
            .chain(per_motor.into_iter().flatten())
        {
            let _ = writeln!(
                t,
                "\n[[connections]]\nfrom = \"Tracker.{motor}\"\nto = \"Plant.{motor}\"\nlatency = \"{latency_ms}/1000\""
            );
        }
    }
    // A thin log: the row of sweep.csv and summary.json are what a sweep is for (a 3D
    // course's report draws its top view from these and summary.json's touchdowns).
    let variables = if plant_3d {
        r#"["base_x", "base_z", "base_pitch", "base_y", "base_yaw", "base_roll"]"#
    } else {
        r#"["base_x", "base_z", "base_pitch"]"#
    };
    let _ = write!(
        t,
        "\n[log]\nperiod = \"1/1000\"\ndecimation = 100\nvariables = {{ Plant = {variables} }}\n"
    );
    Ok(t)
}

/// One course's sweep.csv row, before the layout is known.
struct Row {
    /// The planar columns but the wall clock.
    planar: Vec<String>,
    /// The [`Layout::Extended`] columns but the wall clock.
    extended: Vec<String>,
    /// `wall_time_s`.
    wall: String,
}

impl Row {
    fn line(&self, layout: Layout) -> String {
        let mut f = self.planar.clone();
        if layout == Layout::Extended {
            f.extend(self.extended.iter().cloned());
        }
        f.push(self.wall.clone());
        f.join(",")
    }
}

/// The extended columns of a course: its drawn parameters, and its 3D results if any.
fn extended_columns(c: &CourseDraw, s: Option<&Summary>) -> Vec<String> {
    let parameters: Vec<String> = c
        .parameters
        .iter()
        .map(|(component, variable, v)| format!("{component}.{variable}={v:?}"))
        .collect();
    let mut f = vec![table::field(&parameters.join(";"))];
    match s.and_then(|s| s.three_d.as_ref().map(|m| (s, m))) {
        Some((s, m)) => {
            let off: Vec<String> = s
                .touchdowns
                .iter()
                .filter(|t| t.jump > s.stones_landed && t.stone != t.jump as i32)
                .map(|t| format!("{}@{}", t.foot, t.jump))
                .collect();
            f.extend([
                table::number(Some(m.max_abs_base_y_m)),
                table::number(Some(m.final_base_y_m)),
                table::number(Some(m.max_abs_yaw_rad)),
                table::number(Some(m.final_yaw_rad)),
                table::number(Some(m.max_abs_roll_rad)),
                table::number(m.first_non_foot_contact_s),
                off.join(";"),
            ]);
        }
        None => f.extend(std::iter::repeat_n(String::new(), 7)),
    }
    f
}

/// One course's row, from its run.
fn row(c: &CourseDraw, result: Result<(Summary, f64), String>) -> Row {
    let join = |v: &[f64]| {
        let items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
        items.join(";")
    };
    let noise: Vec<String> = c.noise.iter().map(|(p, v)| format!("{p}={v:?}")).collect();
    let mut f = vec![
        c.index.to_string(),
        join(&c.gaps_m),
        join(&c.heights_m),
        table::number(c.payload.map(|p| p[0])),
        table::number(c.payload.map(|p| p[1])),
        table::number(c.payload.map(|p| p[2])),
        table::number(c.friction_mu),
        table::number(c.latency_s),
        table::field(&noise.join(";")),
    ];
    let extended = extended_columns(c, result.as_ref().ok().map(|(s, _)| s));
    let wall = match result {
        Ok((s, wall)) => {
            let rms = |e: &dyn Fn(&crate::evaluate::Landing) -> f64| {
                (!s.landings.is_empty()).then(|| {
                    (s.landings.iter().map(|l| e(l).powi(2)).sum::<f64>() / s.landings.len() as f64)
                        .sqrt()
                })
            };
            let torque = s.max_abs_torque_n_m.iter().copied().fold(0.0, f64::max);
            f.extend([
                s.success.to_string(),
                s.stones_landed.to_string(),
                s.stones_total.to_string(),
                s.failure
                    .as_ref()
                    .map(|x| x.kind.name().to_string())
                    .unwrap_or_default(),
                table::field(s.failure.as_ref().map_or("", |x| x.reason.as_str())),
                s.landings.len().to_string(),
                table::number(rms(&|l| l.front_error_m)),
                table::number(rms(&|l| l.rear_error_m)),
                table::number(Some(torque)),
            ]);
            table::number(Some(wall))
        }
        Err(message) => {
            f.extend([
                "false".into(),
                "0".into(),
                c.gaps_m.len().to_string(),
                "error".into(),
                table::field(&message),
                "0".into(),
                String::new(),
                String::new(),
                String::new(),
            ]);
            String::new()
        }
    };
    Row {
        planar: f,
        extended,
        wall,
    }
}

/// What became of one course.
enum CourseRun {
    /// It ran, or the run itself stopped on an FMU error: its sweep.csv row either way.
    Done(Row),
    /// A termination signal stopped it mid-run (its run.json says so).
    Interrupted,
    /// A termination signal had arrived before it started.
    NotStarted,
}

/// Runs one course; `Err` only when the sweep cannot go on (its files cannot be written).
fn run_course(
    spec: &SweepSpec,
    c: &CourseDraw,
    dir: &Path,
    overrides: &Overrides,
    plant_3d: bool,
) -> Result<CourseRun, SweepError> {
    fs::create_dir_all(dir).map_err(|e| io_error(dir, e))?;
    let path = dir.join("scenario.toml");
    fs::write(&path, scenario_text(spec, c, plant_3d)?).map_err(|e| io_error(&path, e))?;
    let loaded = load(&path, overrides, &[crate::TASK]).map_err(|e| SweepError(e.to_string()))?;
    let options = RunOptions {
        output: dir.to_path_buf(),
        real_time: None,
        fmu_logging: false,
    };
    Ok(match execute(&loaded, &options, &mut |_, _| {}) {
        Ok(outcome) => CourseRun::Done(row(
            c,
            match outcome
                .summary
                .as_ref()
                .and_then(|(r, _)| crate::summary(r))
            {
                Some(s) => Ok((s.clone(), outcome.wall_time_s)),
                None => Err(outcome
                    .evaluation_note
                    .unwrap_or_else(|| "no jump evaluation".into())),
            },
        )),
        Err(ExecuteError::NotStarted { .. }) => CourseRun::NotStarted,
        Err(e) if matches!(e.run_error(), Some(RunError::Interrupted { .. })) => {
            CourseRun::Interrupted
        }
        Err(e) => CourseRun::Done(row(c, Err(e.to_string()))),
    })
}

/// Checks, before any course runs, that the FMUs have the parameters the noise and
/// parameter draws set (errors name the spec's line), and says whether the plant is a 3D
/// one (it has every signal the 3D evaluation reads).
fn check_fmus(spec: &SweepSpec, first: &Path, overrides: &Overrides) -> Result<bool, SweepError> {
    let loaded = load(first, overrides, &[crate::TASK]).map_err(|e| SweepError(e.to_string()))?;
    let open = |component: &str| {
        let c = loaded.spec.component(component).ok_or_else(|| {
            SweepError(format!(
                "{}: the system has no component {component}",
                spec.system.display()
            ))
        })?;
        let fmu = fmi_master::UnpackedFmu::open(&c.fmu, &fmi_master::OpenOptions::default())
            .map_err(|e| SweepError(e.to_string()))?;
        Ok::<_, SweepError>((c.fmu.clone(), fmu))
    };
    let (plant_path, plant) = open("Plant")?;
    let has = |fmu: &fmi_master::UnpackedFmu, name: &str| {
        fmu.model_description()
            .model_variables
            .iter()
            .any(|v| v.name == name)
    };
    for n in &spec.draws.noise {
        if !has(&plant, n.parameter) {
            return Err(SweepError(format!(
                "{}:{}: field `draw.{}`: the plant FMU {} has no parameter `{}`, so this \
                 sweep cannot draw it; remove the field, or add the parameter to the plant \
                 (modelDescription/A1Plant.xml) first",
                spec.file.display(),
                n.line,
                n.field,
                plant_path.display(),
                n.parameter
            )));
        }
    }
    for p in &spec.draws.parameters {
        let (path, fmu) = if p.component == "Plant" {
            (plant_path.clone(), None)
        } else {
            open(&p.component).map(|(path, fmu)| (path, Some(fmu)))?
        };
        let is_parameter = fmu
            .as_ref()
            .unwrap_or(&plant)
            .model_description()
            .model_variables
            .iter()
            .any(|v| v.name == p.variable && v.causality.as_str() == "parameter");
        if !is_parameter {
            return Err(SweepError(format!(
                "{}:{}: field `draw.parameters.\"{}\"`: the FMU {} of {} has no parameter `{}`",
                spec.file.display(),
                p.line,
                p.name(),
                path.display(),
                p.component,
                p.variable
            )));
        }
    }
    Ok(signals::plant_3d::ALL.iter().all(|n| has(&plant, n)))
}

/// Runs the sweep (or its shard); `progress(done, total)` after each course.
pub fn run(
    spec: &SweepSpec,
    options: &SweepOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<SweepOutcome, SweepError> {
    let indices: Vec<usize> = (0..spec.courses)
        .filter(|i| options.shard.is_none_or(|s| i % s.n == s.k))
        .collect();
    let overrides = Overrides {
        replace: options.replace.clone(),
        ..Overrides::default()
    };
    let courses_dir = options.output.join("courses");
    let dir_of = |i: usize| courses_dir.join(format!("{i:05}"));
    let mut plant_3d = false;
    if let Some(&first) = indices.first() {
        let dir = dir_of(first);
        fs::create_dir_all(&dir).map_err(|e| io_error(&dir, e))?;
        let path = dir.join("scenario.toml");
        fs::write(&path, scenario_text(spec, &draw::draw(spec, first), false)?)
            .map_err(|e| io_error(&path, e))?;
        plant_3d = check_fmus(spec, &path, &overrides)?;
    }
    // Known before any course runs, so every shard of a sweep has the same columns.
    let layout = if plant_3d || !spec.draws.parameters.is_empty() {
        Layout::Extended
    } else {
        Layout::Planar
    };
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(t) = options.threads {
        pool = pool.num_threads(t);
    }
    let pool = pool
        .build()
        .map_err(|e| SweepError(format!("cannot start the worker threads: {e}")))?;
    let done = AtomicUsize::new(0);
    let total = indices.len();
    let runs: Vec<Result<(usize, CourseRun), SweepError>> = pool.install(|| {
        indices
            .par_iter()
            .map(|&i| {
                let c = draw::draw(spec, i);
                let r = run_course(spec, &c, &dir_of(i), &overrides, plant_3d).map(|r| (i, r));
                progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
                r
            })
            .collect()
    });
    let (mut rows, mut finished, mut interrupted, mut not_run) = (vec![], vec![], vec![], vec![]);
    for r in runs {
        match r? {
            (i, CourseRun::Done(row)) => {
                rows.push(row.line(layout));
                finished.push(i);
            }
            (i, CourseRun::Interrupted) => interrupted.push(i),
            (i, CourseRun::NotStarted) => not_run.push(i),
        }
    }
    // A signal that came after the last course finished stopped nothing.
    let interruption = fmi_master::pending_signal()
        .filter(|_| !(interrupted.is_empty() && not_run.is_empty()))
        .map(|signal| Interruption {
            complete: false,
            interrupted_by: fmi_master::signal_name(signal),
            courses_finished: finished,
            courses_interrupted: interrupted,
            courses_not_run: not_run,
        });
    write_outputs(
        &options.output,
        SweepSummary {
            spec_file: spec.file.display().to_string(),
            seed: spec.seed,
            courses: spec.courses,
            shard: options.shard.map(|s| s.to_string()),
            spec: spec.text.clone(),
            interruption,
            ..SweepSummary::default()
        },
        layout,
        rows,
    )
}

/// Writes sweep.csv (the rows, by course) and sweep.json (`summary`'s identity and
/// interruption, and the statistics of the rows), each atomically.
fn write_outputs(
    output: &Path,
    summary: SweepSummary,
    layout: Layout,
    mut rows: Vec<String>,
) -> Result<SweepOutcome, SweepError> {
    rows.sort_by_key(|r| table::course_of(r));
    let stats = table::statistics(&rows, layout).map_err(SweepError)?;
    let n = stats.rows;
    let summary = SweepSummary {
        courses_run: n,
        successes: stats.successes,
        success_rate: (n > 0).then(|| stats.successes as f64 / n as f64),
        wilson_95: wilson_95(stats.successes, n),
        failures: stats.failures,
        landings: stats.landings,
        rms_front_landing_error_m: stats.rms.map(|r| r[0]),
        rms_rear_landing_error_m: stats.rms.map(|r| r[1]),
        three_d: stats.three_d,
        ..summary
    };
    fs::create_dir_all(output).map_err(|e| io_error(output, e))?;
    let csv = output.join("sweep.csv");
    let mut text = String::from(layout.header());
    text.push('\n');
    for r in &rows {
        text.push_str(r);
        text.push('\n');
    }
    fmi_master::write_atomic(&csv, text.as_bytes()).map_err(|e| io_error(&csv, e))?;
    let json = output.join("sweep.json");
    let j = serde_json::to_string_pretty(&summary)
        .map_err(|e| SweepError(format!("{}: {e}", json.display())))?;
    fmi_master::write_atomic(&json, (j + "\n").as_bytes()).map_err(|e| io_error(&json, e))?;
    Ok(SweepOutcome { csv, json, summary })
}

/// Joins shard outputs (folders with sweep.csv and sweep.json) into what the unsharded
/// sweep writes. Refuses shards of different sweeps, a shard given twice, or a missing one.
pub fn merge(shards: &[PathBuf], output: &Path) -> Result<SweepOutcome, SweepError> {
    #[derive(serde::Deserialize)]
    struct ShardJson {
        spec_file: String,
        seed: u64,
        courses: usize,
        shard: Option<String>,
        spec: String,
        complete: Option<bool>,
        interrupted_by: Option<String>,
        #[serde(default)]
        courses_interrupted: Vec<usize>,
        #[serde(default)]
        courses_not_run: Vec<usize>,
    }
    let mut first: Option<ShardJson> = None;
    let mut layout: Option<Layout> = None;
    let mut seen: Vec<usize> = Vec::new();
    let mut count = None;
    let mut rows = Vec::new();
    for dir in shards {
        let json_path = dir.join("sweep.json");
        let text = fs::read_to_string(&json_path).map_err(|e| io_error(&json_path, e))?;
        let j: ShardJson = serde_json::from_str(&text)
            .map_err(|e| SweepError(format!("{}: {e}", json_path.display())))?;
        // Its rows are a part of the shard, and the merged sweep.json would not say so.
        if j.complete == Some(false) {
            return Err(SweepError(format!(
                "{}: this shard was interrupted ({}; {} of its courses not finished); rerun it \
                 before merging",
                json_path.display(),
                j.interrupted_by.as_deref().unwrap_or("a signal"),
                j.courses_interrupted.len() + j.courses_not_run.len()
            )));
        }
        let shard = j
            .shard
            .as_deref()
            .ok_or_else(|| {
                SweepError(format!(
                    "{}: not a shard's output (shard is null)",
                    json_path.display()
                ))
            })
            .and_then(|s| {
                Shard::parse(s).map_err(|e| SweepError(format!("{}: {e}", json_path.display())))
            })?;
        if let Some(f) = &first {
            if (f.spec.as_str(), f.seed, f.courses, f.spec_file.as_str())
                != (j.spec.as_str(), j.seed, j.courses, j.spec_file.as_str())
            {
                return Err(SweepError(format!(
                    "{}: a shard of another sweep (spec, seed or course count differ from {})",
                    json_path.display(),
                    shards[0].join("sweep.json").display()
                )));
            }
        }
        if count.is_some_and(|n| n != shard.n) {
            return Err(SweepError(format!(
                "{}: shard {shard}, but the others are of {}",
                json_path.display(),
                count.unwrap_or(0)
            )));
        }
        count = Some(shard.n);
        if seen.contains(&shard.k) {
            return Err(SweepError(format!(
                "{}: shard {shard} given twice",
                json_path.display()
            )));
        }
        seen.push(shard.k);
        let csv_path = dir.join("sweep.csv");
        let csv = fs::read_to_string(&csv_path).map_err(|e| io_error(&csv_path, e))?;
        let mut lines = csv.lines();
        let Some(this) = lines.next().and_then(Layout::of_header) else {
            return Err(SweepError(format!(
                "{}: not a sweep.csv of this version (header differs)",
                csv_path.display()
            )));
        };
        if layout.is_some_and(|l| l != this) {
            return Err(SweepError(format!(
                "{}: its columns differ from {}'s (a 3D plant's or parameter draws' in one of \
                 them only): a shard of another sweep",
                csv_path.display(),
                shards[0].join("sweep.csv").display()
            )));
        }
        layout = Some(this);
        rows.extend(lines.map(str::to_string));
        if first.is_none() {
            first = Some(j);
        }
    }
    let (Some(f), Some(n), Some(layout)) = (first, count, layout) else {
        return Err(SweepError("sweep merge: no shards given".into()));
    };
    let missing: Vec<String> = (0..n)
        .filter(|k| !seen.contains(k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(SweepError(format!(
            "sweep merge: shards {} are missing",
            missing.join(", ")
        )));
    }
    write_outputs(
        output,
        SweepSummary {
            spec_file: f.spec_file,
            seed: f.seed,
            courses: f.courses,
            spec: f.spec,
            ..SweepSummary::default()
        },
        layout,
        rows,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluate::{Evaluator, Foot3D, PlantSample3D};

    fn spec(extra: &str) -> SweepSpec {
        SweepSpec::parse(
            Path::new("/x/s.toml"),
            format!(
                "system = \"sys\"\nstop_time = 6\ncourses = 2\nseed = 3\njumps = 1\n[draw]\n\
                 gap_m = {{ value = 0.7 }}\n{extra}"
            ),
        )
        .unwrap()
    }

    #[test]
    fn a_course_scenario_has_the_component_fmu_and_the_drawn_parameters() {
        let s = spec(
            "[draw.parameters]\n\"Plant.joint_damping\" = { uniform = [0.0, 0.5] }\n\
             [components.Plant]\nfmu = \"../fmu/A1Plant3D.fmu\"\n\
             [parameters.Plant]\ninit_x = 0.0\njoint_damping = 9.0\n",
        );
        let c = draw::draw(&s, 1);
        let damping = c.parameters[0].2;
        let text = scenario_text(&s, &c, true).unwrap();
        assert!(
            text.contains("[components.\"Plant\"]\nfmu = \"/x/../fmu/A1Plant3D.fmu\"\n"),
            "{text}"
        );
        // The draw replaces the spec's own value.
        assert!(
            text.contains(&format!("\"joint_damping\" = {damping:?}\n")),
            "{text}"
        );
        assert!(!text.contains("= 9.0"), "{text}");
        assert!(
            text.contains("\"base_y\", \"base_yaw\", \"base_roll\""),
            "{text}"
        );
        let planar = scenario_text(&spec(""), &draw::draw(&spec(""), 1), false).unwrap();
        assert!(!planar.contains("components") && !planar.contains("base_y"));
    }

    /// A one-jump 3D run whose FL foot comes down 0.6 m out on stone 1.
    fn sideways() -> Summary {
        let c = crate::Course {
            distances: vec![0.7],
            heights: vec![],
            stone_length: crate::course::STONE_LENGTH,
            first_stone_length: 1.0,
            last_stone_length: 1.0,
            foot_spacing: crate::course::FOOT_SPACING,
            blocks: vec![],
        };
        let mut e = Evaluator::new(&c);
        for i in 0..60 {
            let stone = usize::from(i >= 50);
            let front = c.front_target(stone).unwrap();
            let x = [front, front, front - c.foot_spacing, front - c.foot_spacing];
            let mut s = PlantSample3D {
                feet: [0, 1, 2, 3].map(|k| Foot3D {
                    contact: i == 0 || i >= 50 + k,
                    x: x[k],
                    y: if k == 1 && stone == 1 { 0.6 } else { 0.1 },
                    stone: if k == 1 && stone == 1 {
                        -1
                    } else {
                        stone as i32
                    },
                }),
                base_y: 0.2,
                yaw: -0.1,
                stone_width: 1.0,
                ..PlantSample3D::default()
            };
            s.planar.time = i as f64 * 0.001;
            e.plant_3d(&s);
        }
        e.finish(0.06, 0.01)
    }

    #[test]
    fn a_3d_course_row_has_its_lateral_columns() {
        let s = spec("[draw.parameters]\n\"Plant.stone_width\" = { value = 1.0 }\n");
        let c = draw::draw(&s, 0);
        let summary = sideways();
        assert_eq!(
            summary.failure.as_ref().map(|f| f.kind.name()),
            Some("off_stone_sideways")
        );
        let r = row(&c, Ok((summary, 2.5)));
        let line = r.line(Layout::Extended);
        let f = table::split(&line);
        assert_eq!(f.len(), Layout::Extended.columns());
        let get = |name: &str| f[Layout::Extended.column(name).unwrap()].as_str();
        assert_eq!(get("parameters"), "Plant.stone_width=1.0");
        assert_eq!(get("max_abs_base_y_m"), "0.2");
        assert_eq!(get("max_abs_yaw_rad"), "0.1");
        assert_eq!(get("feet_off"), "FL@1");
        assert_eq!(get("wall_time_s"), "2.5");
        assert_eq!(get("failure"), "off_stone_sideways");
        // The same row of a planar sweep has the planar columns only.
        let planar = r.line(Layout::Planar);
        assert_eq!(table::split(&planar).len(), Layout::Planar.columns());
        assert!(planar.ends_with(",2.5"));
        // An errored course: empty 3D columns, no wall clock.
        let e = row(&c, Err("boom".into())).line(Layout::Extended);
        let f = table::split(&e);
        assert_eq!(f.len(), Layout::Extended.columns());
        assert_eq!(f[Layout::Extended.column("max_abs_base_y_m").unwrap()], "");
        assert_eq!(f[Layout::Extended.column("failure").unwrap()], "error");
    }

    /// The shipped 3D sweeps parse, draw every 3D factor, and draw their planar
    /// counterpart's courses.
    #[test]
    fn the_shipped_3d_sweeps_are_their_planar_sweeps_plus_the_3d_draws() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps");
        for name in ["nominal", "latency", "hard"] {
            let planar = SweepSpec::load(&dir.join(format!("{name}.toml"))).unwrap();
            let three_d = SweepSpec::load(&dir.join(format!("3d/{name}.toml")))
                .unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(
                (
                    three_d.seed,
                    three_d.courses,
                    three_d.jumps,
                    &three_d.stop_time
                ),
                (planar.seed, planar.courses, planar.jumps, &planar.stop_time)
            );
            assert_eq!(three_d.system, dir.join("3d/../../3d/a1_jumping_3d"));
            assert!(three_d.system.join("SystemStructure.ssd").is_file());
            assert!(three_d.components.is_empty());
            let drawn: Vec<String> = three_d.draws.parameters.iter().map(|p| p.name()).collect();
            for p in [
                "Plant.trunk_com_offset_x",
                "Plant.trunk_com_offset_y",
                "Plant.joint_damping",
                "Plant.joint_frictionloss",
                "Plant.stone_width",
                "Plant.init_yaw",
            ] {
                assert!(drawn.iter().any(|d| d == p), "{name}: {p}");
            }
            for i in [0, 7, 199] {
                let (a, b) = (draw::draw(&planar, i), draw::draw(&three_d, i));
                assert_eq!(
                    CourseDraw {
                        parameters: Vec::new(),
                        ..b.clone()
                    },
                    a,
                    "{name} course {i}"
                );
                let yaw = b.parameters.iter().find(|p| p.1 == "init_yaw").unwrap().2;
                assert!(yaw.abs() <= 3f64.to_radians(), "{yaw}");
            }
        }
    }
}

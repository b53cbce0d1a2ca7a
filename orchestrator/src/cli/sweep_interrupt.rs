//! SIGINT, SIGTERM or SIGHUP during `orchestrator sweep`.
//!
//! The signal handler is fmi-master's (`catch_termination_signals`, the one `run` uses), not
//! a second one from a crate such as `ctrlc` or `signal-hook`: a process has one handler per
//! signal, and every course's run loop already polls fmi-master's flag, stopping after its
//! current tick with run.json marked `interrupted`. So a signal stops the courses that are
//! running within a tick each, and the courses not yet started stop at their first tick.
//!
//! The sweep itself (a1-jump) then writes every course as a row, the interrupted ones as
//! errors. Here those rows are taken out again: sweep.csv keeps the courses that finished,
//! and sweep.json is recomputed from them and marked `"complete": false`, with the signal,
//! the courses finished and the ones interrupted or never run, so nothing that finished is
//! lost and nothing interrupted passes for a result. Both files are written atomically.

use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};

use a1_jump::sweep::table;
use a1_jump::sweep::{wilson_95, SweepSummary};

/// What an interrupted sweep kept.
pub struct Interrupted {
    /// Courses whose rows were kept.
    pub finished: usize,
    /// Courses the sweep (or shard) has.
    pub total: usize,
}

/// The CSV records of `text`: lines, except that a quoted field (an error message) may
/// hold line breaks.
fn records(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut start = 0;
    let mut quoted = false;
    for (i, c) in text.char_indices() {
        match c {
            '"' => quoted = !quoted,
            '\n' if !quoted => {
                out.push(text[start..i].strip_suffix('\r').unwrap_or(&text[start..i]));
                start = i + 1;
            }
            _ => {}
        }
    }
    if start < text.len() {
        out.push(&text[start..]);
    }
    out
}

/// A row a1-jump wrote for a course whose run was stopped by the signal: `failure = error`
/// and the run's message, which starts with the master's "interrupted by SIG…".
fn is_interrupted(fields: &[String]) -> bool {
    fields.get(12).is_some_and(|f| f == "error")
        && fields
            .get(13)
            .is_some_and(|r| r.starts_with("interrupted by "))
}

/// Rewrites `output`'s sweep.csv and sweep.json after `signal` stopped the sweep.
/// `indices`: the courses of this sweep (or shard).
pub fn finish(output: &Path, signal: &str, indices: &[usize]) -> Result<Interrupted> {
    let csv = output.join("sweep.csv");
    let json = output.join("sweep.json");
    let text = std::fs::read_to_string(&csv).with_context(|| format!("{}", csv.display()))?;
    let mut lines = records(&text).into_iter();
    if lines.next() != Some(table::HEADER) {
        bail!("{}: not the sweep.csv this version writes", csv.display());
    }
    let mut kept = Vec::new();
    let mut interrupted = Vec::new();
    for line in lines {
        let fields = table::split(line);
        let course = table::course_of(line)
            .ok_or_else(|| anyhow!("{}: a row without a course index: {line}", csv.display()))?;
        if is_interrupted(&fields) {
            // Courses that never started (fmi-master's NotStarted) are "not run" below.
            if !fields[13].contains("before the run started") {
                interrupted.push(course);
            }
        } else {
            kept.push((course, line.to_string()));
        }
    }
    let finished: Vec<usize> = kept.iter().map(|(c, _)| *c).collect();
    let not_run: Vec<usize> = indices
        .iter()
        .copied()
        .filter(|i| !finished.contains(i) && !interrupted.contains(i))
        .collect();
    let rows: Vec<String> = kept.into_iter().map(|(_, l)| l).collect();
    let stats = table::statistics(&rows).map_err(|e| anyhow!("{}: {e}", csv.display()))?;

    let old: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(&json).with_context(|| format!("{}", json.display()))?,
    )
    .with_context(|| format!("{}", json.display()))?;
    let n = stats.rows;
    let summary = SweepSummary {
        spec_file: old["spec_file"].as_str().unwrap_or_default().to_string(),
        seed: old["seed"].as_u64().unwrap_or_default(),
        courses: old["courses"]
            .as_u64()
            .and_then(|c| usize::try_from(c).ok())
            .unwrap_or_default(),
        shard: old["shard"].as_str().map(str::to_string),
        courses_run: n,
        successes: stats.successes,
        success_rate: (n > 0).then(|| stats.successes as f64 / n as f64),
        wilson_95: wilson_95(stats.successes, n),
        failures: stats.failures,
        landings: stats.landings,
        rms_front_landing_error_m: stats.rms.map(|r| r[0]),
        rms_rear_landing_error_m: stats.rms.map(|r| r[1]),
        spec: old["spec"].as_str().unwrap_or_default().to_string(),
    };
    let mut value = serde_json::to_value(&summary)?;
    if let Some(map) = value.as_object_mut() {
        map.insert("complete".into(), false.into());
        map.insert("interrupted_by".into(), signal.into());
        map.insert("courses_finished".into(), finished.clone().into());
        map.insert("courses_interrupted".into(), interrupted.into());
        map.insert("courses_not_run".into(), not_run.into());
    }

    let mut out = String::from(table::HEADER);
    out.push('\n');
    for r in &rows {
        out.push_str(r);
        out.push('\n');
    }
    fmi_master::write_atomic(&csv, out.as_bytes())
        .with_context(|| format!("cannot write {}", csv.display()))?;
    fmi_master::write_atomic(
        &json,
        (serde_json::to_string_pretty(&value)? + "\n").as_bytes(),
    )
    .with_context(|| format!("cannot write {}", json.display()))?;
    Ok(Interrupted {
        finished: finished.len(),
        total: indices.len(),
    })
}

/// Refuses to merge a shard whose sweep was interrupted: its rows are a part of the shard,
/// and the merged sweep.json would not say so.
pub fn check_complete(shard: &Path) -> Result<()> {
    let json = shard.join("sweep.json");
    let Ok(text) = std::fs::read_to_string(&json) else {
        return Ok(()); // the merge names a missing file itself
    };
    let Ok(v) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Ok(());
    };
    if v["complete"] == serde_json::Value::Bool(false) {
        bail!(
            "{}: this shard was interrupted ({}; {} of its courses not finished); rerun it before \
             merging",
            json.display(),
            v["interrupted_by"].as_str().unwrap_or("a signal"),
            v["courses_interrupted"].as_array().map_or(0, Vec::len)
                + v["courses_not_run"].as_array().map_or(0, Vec::len)
        );
    }
    Ok(())
}

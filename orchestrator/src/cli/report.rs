//! `orchestrator report RUN_DIR`, and the `--report` / `--figures` of `run` and `sweep`:
//! the generic report for any run, with the jumping task's sections when the run has a
//! jump evaluation (summary.json).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};

use a1_jump::report as jump;
use run_report::Run;

/// What to write besides report.html.
#[derive(Clone, Debug, Default)]
pub struct ReportOptions {
    /// Also write every figure as an SVG file here.
    pub figures: Option<PathBuf>,
    /// Also write the robot's motion as an animated (SMIL) SVG file here.
    pub animated_svg: Option<PathBuf>,
    /// Also write results.csv as an MCAP file (Foxglove) here.
    pub mcap: Option<PathBuf>,
}

/// Writes `dir/report.html` (and the figures); prints where and how long it took.
pub fn write_run_report(dir: &Path, options: &ReportOptions) -> Result<PathBuf> {
    let start = Instant::now();
    let mut run = Run::open(dir).with_context(|| format!("cannot report on {}", dir.display()))?;
    let page = if jump::is_jumping_run(dir) {
        jump::page(&mut run)?
    } else {
        run_report::generic_page(&run)
    };
    let out = dir.join("report.html");
    page.write(&out)?;
    let bytes = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
    println!(
        "report: {} ({:.1} MB, {} figures, {} rows, written in {:.3} s)",
        out.display(),
        bytes as f64 / 1e6,
        page.figures.len(),
        run.table.rows(),
        start.elapsed().as_secs_f64()
    );
    if let Some(fig) = &options.figures {
        let files = page.write_figures(fig)?;
        println!("figures: {} SVG files in {}", files.len(), fig.display());
    }
    if let Some(file) = &options.mcap {
        let m = run_report::write_mcap(&run, file)?;
        println!(
            "mcap: {} ({} messages on {})",
            file.display(),
            m.messages,
            m.topics.join(", ")
        );
    }
    if let Some(file) = &options.animated_svg {
        let last_landing = jump::JumpSummary::read(&dir.join("summary.json"))
            .ok()
            .and_then(|s| s.landings.last().map(|l| l.1));
        let svg = jump::animated_svg(&run, last_landing).ok_or_else(|| {
            anyhow::anyhow!(
                "{}: no animation: the trunk pose and feet (Plant.base_*, Plant.foot_*) are not logged",
                dir.display()
            )
        })?;
        run_report::page::write_atomic(file, svg.as_bytes())?;
        println!(
            "animation: {} ({:.0} kB)",
            file.display(),
            svg.len() as f64 / 1e3
        );
    }
    Ok(out)
}

/// Writes `dir/report.html` for a sweep folder (sweep.csv, sweep.json, courses/), and the
/// run report of each failed course it links to.
pub fn write_sweep_report(dir: &Path) -> Result<PathBuf> {
    let start = Instant::now();
    let page = jump::sweep::page(dir)?;
    let out = dir.join("report.html");
    page.write(&out)?;
    let (courses, errors) = jump::sweep::write_failed_course_reports(dir)?;
    // A merged sweep has no course folders: one line, not one per course.
    if let Some((course, e)) = errors.first() {
        eprintln!(
            "warning: no run report for {} failed courses (course {course}: {e})",
            errors.len()
        );
    }
    println!(
        "report: {} and {courses} failed courses' reports (written in {:.3} s)",
        out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(out)
}

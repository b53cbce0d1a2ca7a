//! What every run's report has, whatever the system: its outcome, a time plot of each
//! logged variable, and its provenance from run.json.

use std::fmt::Write as _;

use crate::page::{table, Page, Section};
use crate::plot::{esc, Style, TimePlot};
use crate::record::Run;

/// The page with its title and the run's outcome.
pub fn base_page(run: &Run) -> Page {
    let name = run
        .dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| run.dir.display().to_string());
    let mut page = Page::new(&format!("Run report: {name}"));
    let outcome = run.record.get("outcome");
    let status = outcome
        .and_then(|o| o.get("status"))
        .and_then(|s| s.as_str())
        .unwrap_or("unknown");
    let until = outcome
        .and_then(|o| o.get("simulated_until_s"))
        .and_then(|s| s.as_f64());
    let mut lead = format!(
        "Run <b>{}</b>, {} rows of {} logged variables",
        esc(status),
        run.table.rows(),
        run.table.names.len().saturating_sub(1)
    );
    if let Some(t) = until {
        let _ = write!(lead, ", simulated until {t} s");
    }
    if let Some(f) = &run.failure {
        let _ = write!(
            lead,
            r#". <span class="bad">Failed at {} s: {}</span>"#,
            f.time_s,
            esc(&f.label)
        );
    }
    lead.push('.');
    page.lead.push(lead);
    for n in &run.notes {
        page.lead
            .push(format!(r#"<span class="note">{}</span>"#, esc(n)));
    }
    page
}

/// The y-axis label of a logged variable: its name and unit.
pub fn axis_label(run: &Run, name: &str) -> String {
    match run.unit(name) {
        "" => format!("{name} (1)"),
        u => format!("{name} ({u})"),
    }
}

/// A section with one time plot per logged variable, in the order of results.csv.
pub fn add_time_plots(run: &Run, page: &mut Page, collapsed: bool) {
    let mut sec = Section::new("variables", "Logged variables");
    sec.collapsed = collapsed;
    sec.html.push_str(
        "<p>Every column of results.csv against time; hover for the exact logged values. \
A unit of (1): dimensionless, or none declared in the FMU's modelDescription.</p>",
    );
    let t = run.table.time();
    for (c, name) in run.table.names.iter().enumerate().skip(1) {
        let id = format!("var-{}", file_safe(name));
        let plot = TimePlot::new(&id, name, &axis_label(run, name)).line(
            name,
            t,
            &run.table.columns[c],
            Style::Actual,
            0,
        );
        page.figure(&mut sec, plot.svg(run.failure.as_ref()));
    }
    page.sections.push(sec);
}

/// The provenance section: components and FMU hashes, parameters set, the scenario.
pub fn add_provenance(run: &Run, page: &mut Page) {
    let mut sec = Section::new("provenance", "Provenance (run.json)");
    let field = |k: &str| {
        run.record
            .get(k)
            .map(|v| match v {
                serde_json::Value::String(s) => s.clone(),
                other => other.to_string(),
            })
            .unwrap_or_default()
    };
    let master = run
        .record
        .get("master")
        .map(|m| {
            format!(
                "{} {}",
                m.get("name").and_then(|v| v.as_str()).unwrap_or(""),
                m.get("version").and_then(|v| v.as_str()).unwrap_or("")
            )
        })
        .unwrap_or_default();
    let scenario_file = run
        .record
        .get("scenario")
        .and_then(|s| s.get("file"))
        .and_then(|v| v.as_str())
        .unwrap_or("");
    let rows = [
        ("master", master),
        ("started at", field("started_at")),
        ("system", field("system")),
        ("scenario", scenario_file.to_string()),
        ("start time (s)", field("start_time_s")),
        ("stop time (s)", field("stop_time_s")),
        ("wall time (s)", field("wall_time_s")),
        ("run folder", run.dir.display().to_string()),
    ];
    let rows: Vec<Vec<String>> = rows.iter().map(|(k, v)| vec![esc(k), esc(v)]).collect();
    sec.html.push_str(&table(&["", ""], &rows));
    let comps: Vec<Vec<String>> = run
        .components
        .iter()
        .map(|c| {
            vec![
                esc(&c.name),
                esc(&c.model_name),
                esc(&c.fmu),
                format!("<code>{}</code>", esc(&c.sha256)),
                esc(&c.guid),
                esc(&c.period_s),
                c.steps.map(|s| s.to_string()).unwrap_or_default(),
            ]
        })
        .collect();
    sec.html.push_str("<h3>Components</h3>");
    sec.html.push_str(&table(
        &[
            "name",
            "model",
            "FMU",
            "SHA-256",
            "GUID",
            "period (s)",
            "steps",
        ],
        &comps,
    ));
    let params: Vec<Vec<String>> = run
        .parameters_set
        .iter()
        .map(|p| vec![esc(&p.variable), esc(&p.value), esc(&p.from)])
        .collect();
    let _ = write!(
        sec.html,
        "<h3>Parameters set ({})</h3><details><summary>show</summary>{}</details>",
        params.len(),
        table(&["variable", "value", "set by"], &params)
    );
    if let Some(text) = run.scenario_text() {
        let _ = write!(sec.html, "<h3>Scenario</h3><pre>{}</pre>", esc(text));
    }
    page.sections.push(sec);
}

/// A name made safe for a file and an element id.
pub fn file_safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect()
}

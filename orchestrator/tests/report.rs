//! `orchestrator report` and `run --report` on systems that are not the jumping robot: the
//! generic report (one time plot per logged variable, the provenance, no jumping section),
//! a failed run's failure time in every plot, `--figures`, and a clear error for a
//! malformed results file.
#![cfg(target_os = "linux")]

#[path = "../fmi-master/tests/common/mod.rs"]
mod common;
mod support;

use std::fs;
use std::path::{Path, PathBuf};

use common::probe::{self, Comp, ProbeSpec};
use support::{orchestrator, text};

/// Two FirstOrder lags in an SSP and a scenario logging them for 1 s.
fn lags(dir: &Path) -> PathBuf {
    let sys = dir.join("lags");
    fs::create_dir_all(&sys).unwrap();
    fs::copy(common::fmu("FirstOrder"), sys.join("FirstOrder.fmu")).unwrap();
    let ssd = probe::ssd(
        &[
            Comp {
                name: "A",
                source: "FirstOrder.fmu",
                period: "1/100",
                parameters: &[("T", "0.2"), ("x0", "1")],
            },
            Comp {
                name: "B",
                source: "FirstOrder.fmu",
                period: "1/1000",
                parameters: &[],
            },
        ],
        &[("A.y", "B.u", "")],
        "1",
    );
    fs::write(sys.join("SystemStructure.ssd"), ssd).unwrap();
    let scenario = dir.join("lags.toml");
    fs::write(
        &scenario,
        "system = \"lags\"\nstop_time = 1\n[log]\nperiod = \"1/1000\"\nvariables = { A = [\"x\", \"y\"], B = [\"x\", \"y\"] }\n",
    )
    .unwrap();
    scenario
}

fn plots(html: &str) -> Vec<&str> {
    html.match_indices("<svg ")
        .map(|(i, _)| &html[i..i + html[i..].find("</svg>").unwrap()])
        .filter(|s| s.contains("class=\"plot "))
        .collect()
}

#[test]
fn a_first_order_system_gets_the_generic_report() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = lags(dir.path());
    let out = dir.path().join("out");
    let figures = dir.path().join("fig");
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
        "--report",
        "--figures",
        figures.to_str().unwrap(),
    ]);
    let stdout = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{stdout}{}", text(&o.stderr));
    assert!(stdout.contains("report: "), "{stdout}");
    let html = fs::read_to_string(out.join("report.html")).unwrap();
    // One plot per logged column, nothing of the jumping task.
    let all = plots(&html);
    assert_eq!(all.len(), 4);
    for word in [
        "Animation",
        "Evaluation",
        "stone",
        "anim-scene",
        "<script src",
        "http://",
        "https://",
    ] {
        let hits: Vec<_> = html.match_indices(word).collect();
        // The SVG namespace is the one URL allowed: it is a name, not a fetch.
        let fetches = hits
            .iter()
            .filter(|(i, _)| !html[*i..].starts_with("http://www.w3.org/2000/svg"))
            .count();
        assert_eq!(fetches, 0, "{word:?} in the generic report");
    }
    // Units from FirstOrder's modelDescription; the plot's samples are the CSV's.
    let (header, rows) = fmi_master::read_csv(&out.join("results.csv")).unwrap();
    assert_eq!(rows.len(), 1001);
    let a_x = all.iter().find(|s| s.contains("id=\"var-A-x\"")).unwrap();
    assert!(a_x.contains(">time (s)</text>"));
    let c = header.iter().position(|h| h == "A.x").unwrap();
    let key = "data-v=\"";
    let at = a_x.find(key).unwrap() + key.len();
    let drawn: Vec<&str> = a_x[at..at + a_x[at..].find('"').unwrap()]
        .split(' ')
        .collect();
    let csv: Vec<&str> = rows.iter().map(|r| r[c].as_str()).collect();
    assert_eq!(
        drawn, csv,
        "1001 samples fit the plot: every one is drawn, as written"
    );
    assert!(html.contains("Provenance"));
    assert!(html.contains(&fmi_master::sha256_file(&common::fmu("FirstOrder")).unwrap()));
    // --figures: one SVG file per plot.
    let files = fs::read_dir(&figures).unwrap().count();
    assert_eq!(files, 4);
    let svg = fs::read_to_string(figures.join("var-A-x.svg")).unwrap();
    assert!(svg.starts_with("<?xml") && svg.contains("xmlns=\"http://www.w3.org/2000/svg\""));
}

#[test]
fn a_failed_run_is_reported_with_its_failure_time_in_every_plot() {
    let dir = tempfile::tempdir().unwrap();
    let sys = dir.path().join("sys");
    fs::create_dir_all(&sys).unwrap();
    probe::fmu(&sys, "p.fmu", &ProbeSpec::default());
    let ssd = probe::ssd(
        &[Comp {
            name: "Bad",
            source: "p.fmu",
            period: "0.001",
            parameters: &[("fail_time", "0.25")],
        }],
        &[],
        "1",
    );
    fs::write(sys.join("SystemStructure.ssd"), ssd).unwrap();
    let out = dir.path().join("o");
    let o = orchestrator(&[
        "run",
        sys.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
        "--report",
    ]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "the run failed: {}",
        text(&o.stderr)
    );
    let html = fs::read_to_string(out.join("report.html")).expect("a report of the failed run");
    let all = plots(&html);
    assert!(!all.is_empty());
    for p in &all {
        assert_eq!(p.matches("class=\"failure-marker\"").count(), 1, "{p}");
    }
    assert!(html.contains("Failed at 0.25 s"), "the failure in the lead");
}

#[test]
fn a_malformed_results_file_is_named_with_its_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = lags(dir.path());
    let out = dir.path().join("out");
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let csv = out.join("results.csv");
    let mut t = fs::read_to_string(&csv).unwrap();
    t = t.replacen("\n0.001,", "\n0.001,x", 1);
    fs::write(&csv, t).unwrap();
    let o = orchestrator(&["report", out.to_str().unwrap()]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("results.csv:3:7:") && e.contains("is not a number"),
        "{e}"
    );
    assert!(!e.contains("panicked"), "{e}");
    fs::write(
        out.join("run.json"),
        "{\"results\": \"results.csv\",\n  oops",
    )
    .unwrap();
    let o = orchestrator(&["report", out.to_str().unwrap()]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("run.json:2:"), "{e}");
    let o = orchestrator(&["report", dir.path().join("nothing").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("run.json"), "{}", text(&o.stderr));
}

#[test]
fn the_mcap_export_holds_every_row_of_every_component() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = lags(dir.path());
    let out = dir.path().join("out");
    let file = dir.path().join("run.mcap");
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
        "--report",
        "--mcap",
        file.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let (header, rows) = fmi_master::read_csv(&out.join("results.csv")).unwrap();
    let bytes = fs::read(&file).unwrap();
    let mut per_topic: std::collections::BTreeMap<String, Vec<serde_json::Value>> =
        Default::default();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        assert_eq!(m.channel.message_encoding, "json");
        let schema = m.channel.schema.as_ref().unwrap();
        assert_eq!(schema.encoding, "jsonschema");
        let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
        // Log time is the simulated time, in nanoseconds.
        let t = v["time"].as_f64().unwrap();
        assert_eq!(m.log_time, (t * 1e9).round() as u64);
        per_topic
            .entry(m.channel.topic.clone())
            .or_default()
            .push(v);
    }
    assert_eq!(per_topic.keys().collect::<Vec<_>>(), ["/A", "/B"]);
    for (topic, msgs) in &per_topic {
        assert_eq!(msgs.len(), rows.len(), "{topic}");
        let component = &topic[1..];
        for (c, name) in header.iter().enumerate().skip(1) {
            let Some(var) = name.strip_prefix(&format!("{component}.")) else {
                continue;
            };
            for (row, msg) in rows.iter().zip(msgs).step_by(97) {
                let csv: f64 = row[c].parse().unwrap();
                assert_eq!(
                    msg[var].as_f64().unwrap().to_bits(),
                    csv.to_bits(),
                    "{name}"
                );
            }
        }
    }
}

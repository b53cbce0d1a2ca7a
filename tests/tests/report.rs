//! The run report of the jumping system (`orchestrator report`, `run --report`), on Case I
//! logged at 1 kHz with every signal it draws (`scenarios/report/case1_full_log.toml`):
//!
//! - the drawn data are the CSV's data, value for value (read back with the master's own
//!   CSV reader), and the decimation keeps each column's extremes;
//! - every plot has both axes labelled with a unit;
//! - the paper's figures, the landing errors and the provenance are there and agree with
//!   summary.json and the FMUs;
//! - a failed run (the box experiment without the MPC) has its failure time marked in every
//!   time plot;
//! - the page rendered by headless Chromium: no script error, every plot element present,
//!   the animation advances when played (the robot's drawn x read from the DOM at two
//!   instants), and a screenshot that is not blank. Chromium comes from `cargo xtask test`
//!   (Debian's `chromium`, installed like the Python venv); where it cannot be found the test
//!   says it skipped, except in CI, where it fails;
//! - the 3D section of a 3D run (`scenarios/3d/case1.toml`, its first 3 s, on A1Plant3D):
//!   the top view, the lateral drift and the yaw and roll plots are on the page, agree with
//!   summary.json, and in Chromium are laid out, visible, drawn (every line of positive
//!   length) and not blank in a screenshot.

use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use fmi_master::{execute, load, Overrides, Rational, RunOptions, VarRef};
use serde_json::Value;
use tests::{fmu, jumping_fmus, workspace_root};

/// Runs `scenario` (relative to the workspace) with the packaged FMUs into a fresh folder
/// under the system's temporary folder and writes its report; returns the folder.
fn run_with_report(scenario: &str, set: &[(&str, &str, &str)], tag: &str) -> PathBuf {
    let overrides = Overrides {
        stop_time: None,
        replace: jumping_fmus(),
        set: set
            .iter()
            .map(|(c, v, x)| {
                (
                    VarRef {
                        component: c.to_string(),
                        variable: v.to_string(),
                    },
                    x.to_string(),
                )
            })
            .collect(),
    };
    run_overrides_with_report(scenario, &overrides, tag)
}

/// As [`run_with_report`], with the command line's `overrides`.
fn run_overrides_with_report(scenario: &str, overrides: &Overrides, tag: &str) -> PathBuf {
    let path = workspace_root().join(scenario);
    let loaded = load(&path, overrides, orchestrator::TASKS)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let out = std::env::temp_dir().join(format!("a1-report-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let options = RunOptions {
        output: out.clone(),
        real_time: None,
        fmu_logging: false,
    };
    execute(&loaded, &options, &mut |_, _| {}).unwrap_or_else(|e| panic!("{scenario}: {e}"));
    let mut run = run_report::Run::open(&out).unwrap();
    let page = a1_jump::report::page(&mut run).unwrap();
    page.write(&out.join("report.html")).unwrap();
    out
}

/// Case I at 1 kHz, run once for all the tests of this file.
fn case1() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| run_with_report("scenarios/report/case1_full_log.toml", &[], "case1"))
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Every `<svg …>…</svg>` element of the page (none nest).
fn svgs(html: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(a) = rest.find("<svg ") {
        let b = rest[a..].find("</svg>").expect("an unclosed <svg>") + a + 6;
        out.push(&rest[a..b]);
        rest = &rest[b..];
    }
    out
}

/// The value of attribute `name` in the first tag of `s`.
fn attr<'a>(s: &'a str, name: &str) -> Option<&'a str> {
    let tag = &s[..s.find('>')?];
    let key = format!(" {name}=\"");
    let a = tag.find(&key)? + key.len();
    Some(&tag[a..a + tag[a..].find('"')?])
}

fn plots(html: &str) -> Vec<&str> {
    svgs(html)
        .into_iter()
        .filter(|s| attr(s, "class").is_some_and(|c| c.split(' ').any(|w| w == "plot")))
        .collect()
}

fn plot<'a>(html: &'a str, id: &str) -> &'a str {
    svgs(html)
        .into_iter()
        .find(|s| attr(s, "id") == Some(id))
        .unwrap_or_else(|| panic!("no plot {id}"))
}

/// The drawn samples `(t, v)` of the series `name` in `svg`.
fn series(svg: &str, name: &str) -> Vec<(f64, f64)> {
    let key = format!("data-name=\"{name}\"");
    let at = svg.find(&key).unwrap_or_else(|| panic!("no series {name}"));
    let start = svg[..at].rfind("<path").unwrap();
    let tag = &svg[start..];
    let nums = |a: &str| -> Vec<f64> {
        attr(tag, a)
            .unwrap()
            .split(' ')
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().unwrap())
            .collect()
    };
    let (t, v) = (nums("data-t"), nums("data-v"));
    assert_eq!(t.len(), v.len(), "{name}");
    t.into_iter().zip(v).collect()
}

/// The text of every element with class `class` in `svg`.
fn texts<'a>(svg: &'a str, class: &str) -> Vec<&'a str> {
    let key = format!("class=\"{class}\"");
    svg.match_indices(&key)
        .map(|(i, _)| {
            let a = svg[i..].find('>').unwrap() + i + 1;
            &svg[a..a + svg[a..].find('<').unwrap()]
        })
        .collect()
}

#[test]
fn drawn_data_are_the_csv_data() {
    let dir = case1();
    let html = read(&dir.join("report.html"));
    let (header, rows) = fmi_master::read_csv(&dir.join("results.csv")).unwrap();
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let times: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
    assert_eq!(rows.len(), 15_001, "Case I at 1 kHz");
    let checks = [
        ("com-x", "Plant.com_x"),
        ("com-z", "Plant.com_z"),
        ("pitch", "Plant.base_pitch"),
        ("grf-front-z", "Plant.force_front_z"),
        ("grf-front-z", "MPC.f_front_z"),
        ("grf-rear-x", "MPC.f_ref_rear_x"),
        ("torque-rear", "Tracker.tau_rear_knee"),
        ("solve-time", "MPC.solve_time_ms"),
        ("var-Plant-foot_front_x", "Plant.foot_front_x"),
    ];
    for (id, name) in checks {
        let drawn = series(plot(&html, id), name);
        let c = column(name);
        assert!(drawn.len() > 200, "{id} {name}: {} samples", drawn.len());
        assert!(drawn.len() < rows.len(), "{id} {name}: not decimated");
        for (t, v) in &drawn {
            let i = times.partition_point(|x| x < t);
            assert_eq!(times[i], *t, "{id} {name}: no row at t = {t}");
            let csv: f64 = rows[i][c].parse().unwrap();
            assert_eq!(csv.to_bits(), v.to_bits(), "{id} {name} at t = {t}");
        }
        // The envelope survives the decimation: the column's extremes over the plotted time
        // range are drawn.
        let svg = plot(&html, id);
        let x0: f64 = attr(svg, "data-x0").unwrap().parse().unwrap();
        let x1: f64 = attr(svg, "data-x1").unwrap().parse().unwrap();
        let col: Vec<f64> = rows
            .iter()
            .zip(&times)
            .filter(|(_, t)| (x0..=x1).contains(*t))
            .map(|(r, _)| r[c].parse::<f64>().unwrap())
            .collect();
        let max = col.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let min = col.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            drawn.iter().any(|d| d.1 == max),
            "{id} {name}: max {max} not drawn"
        );
        assert!(
            drawn.iter().any(|d| d.1 == min),
            "{id} {name}: min {min} not drawn"
        );
    }
}

#[test]
fn every_plot_has_labelled_axes_with_units() {
    let html = read(&case1().join("report.html"));
    let all = plots(&html);
    assert!(all.len() > 20, "{} plots", all.len());
    for svg in &all {
        let id = attr(svg, "id").unwrap();
        let x = texts(svg, "axis-label x-label");
        let y = texts(svg, "axis-label y-label");
        assert_eq!((x.len(), y.len()), (1, 1), "{id}");
        for label in [x[0], y[0]] {
            let unit = label
                .rsplit_once(" (")
                .and_then(|(_, u)| u.strip_suffix(')'))
                .unwrap_or_else(|| panic!("{id}: {label:?} has no unit"));
            assert!(!unit.is_empty(), "{id}: {label:?}");
        }
        if attr(svg, "class").unwrap().contains("time-plot") {
            assert_eq!(x[0], "time (s)", "{id}");
        }
    }
    // Units from the FMUs' modelDescriptions and the figures' physics.
    for (id, label) in [
        ("com-x", "x (m)"),
        ("grf-front-z", "Fz (N)"),
        ("torque-front", "torque (N m)"),
        ("pitch", "pitch (rad)"),
        ("var-Plant-base_x", "Plant.base_x (m)"),
        ("var-Plant-base_vx", "Plant.base_vx (m/s)"),
        ("landing-errors", "landing error (m)"),
    ] {
        assert_eq!(
            texts(plot(&html, id), "axis-label y-label"),
            [label],
            "{id}"
        );
    }
}

#[test]
fn the_figures_evaluation_and_provenance_match_the_run() {
    let dir = case1();
    let html = read(&dir.join("report.html"));
    let (header, _) = fmi_master::read_csv(&dir.join("results.csv")).unwrap();
    let figures = [
        "com-x",
        "com-z",
        "pitch",
        "grf-front-x",
        "grf-front-z",
        "grf-rear-x",
        "grf-rear-z",
        "torque-front",
        "torque-rear",
        "friction",
        "solve-time",
        "landing-errors",
    ];
    for id in figures {
        plot(&html, id);
    }
    // One generic plot per logged column besides those.
    assert_eq!(plots(&html).len(), figures.len() + header.len() - 1);
    // The paper's figures show the jumps: up to a second after the last landing.
    let last_landing = summary_landing_end(dir);
    let com_x = plot(&html, "com-x");
    assert_eq!(
        attr(com_x, "data-x1").unwrap().parse::<f64>().unwrap(),
        last_landing + 1.0
    );
    // The gait reference, recomputed from the tracker's schedule and its FMU's gait library,
    // follows the plant over the jumps: centimetres in the CoM, hundredths of a radian in
    // pitch. A wrong origin, distance or gait kind would be off by decimetres.
    for (id, actual, bound) in [
        ("com-x", "Plant.com_x", 0.05),
        ("com-z", "Plant.com_z", 0.03),
        ("pitch", "Plant.base_pitch", 0.06),
    ] {
        let svg = plot(&html, id);
        let a: std::collections::HashMap<u64, f64> = series(svg, actual)
            .into_iter()
            .map(|(t, v)| (t.to_bits(), v))
            .collect();
        let r = series(svg, "gait reference");
        let d: Vec<f64> = r
            .iter()
            .filter(|(t, v)| *t > 0.5 && *t < last_landing && v.is_finite())
            .filter_map(|(t, v)| a.get(&t.to_bits()).map(|x| x - v))
            .collect();
        assert!(d.len() > 100, "{id}: {} common samples", d.len());
        let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
        assert!(rms < bound, "{id}: RMS {rms} from the reference");
    }
    // Torque limits at the motor's ±33.5 N m; the friction cone at the MPC's μ.
    let torque = plot(&html, "torque-rear");
    assert!(texts(torque, "limit-label").contains(&"+33.5 N m"));
    assert!(texts(plot(&html, "friction"), "limit-label").contains(&"cone μ = 0.6"));
    // The landing-error bars are summary.json's values.
    let summary: serde_json::Value =
        serde_json::from_str(&read(&dir.join("summary.json"))).unwrap();
    let bars = plot(&html, "landing-errors");
    let drawn: Vec<f64> = bars
        .match_indices("data-v=\"")
        .map(|(i, k)| {
            let a = i + k.len();
            bars[a..a + bars[a..].find('"').unwrap()].parse().unwrap()
        })
        .collect();
    let landings = summary["landings"].as_array().unwrap();
    assert_eq!(landings.len(), 10);
    // Bars are drawn stone by stone, front then rear.
    let expected: Vec<f64> = landings
        .iter()
        .flat_map(|l| {
            [
                l["front_error_m"].as_f64().unwrap(),
                l["rear_error_m"].as_f64().unwrap(),
            ]
        })
        .collect();
    assert_eq!(drawn, expected);
    // Provenance: each FMU's hash as run.json has it, and as the file has it.
    for (_, fmu) in jumping_fmus() {
        let hash = fmi_master::sha256_file(&fmu).unwrap();
        assert!(
            html.contains(&hash),
            "{} hash {hash} not in the report",
            fmu.display()
        );
    }
    assert!(
        html.contains("distances = [0.67, 0.78"),
        "the scenario's text"
    );
    // The animation has a frame per 20 ms and the stones of the course.
    let scene = plot(&html, "anim-scene");
    assert_eq!(attr(scene, "data-frames"), Some("751"));
    assert_eq!(scene.matches("class=\"stone\"").count(), 11);
    // Case I's stones are level: the controller's map agrees and is not drawn apart.
    assert_eq!(scene.matches("class=\"known-stone\"").count(), 0);
    assert!(
        !html.contains("class=\"failure-marker\""),
        "a successful run"
    );
}

/// The last landing's front touchdown time in summary.json.
fn summary_landing_end(dir: &Path) -> f64 {
    let summary: serde_json::Value =
        serde_json::from_str(&read(&dir.join("summary.json"))).unwrap();
    summary["touchdowns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["time_s"].as_f64().unwrap())
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn a_failed_run_has_its_failure_time_marked_in_every_plot() {
    let dir = run_with_report(
        "scenarios/experiment_box.toml",
        &[("Tracker", "mpc_enabled", "false")],
        "box-pd",
    );
    let summary: serde_json::Value =
        serde_json::from_str(&read(&dir.join("summary.json"))).unwrap();
    assert_eq!(summary["success"], false);
    let t = summary["failure"]["time_s"].as_f64().unwrap();
    let html = read(&dir.join("report.html"));
    let time_plots: Vec<&str> = plots(&html)
        .into_iter()
        .filter(|s| attr(s, "class").unwrap().contains("time-plot"))
        .collect();
    assert!(time_plots.len() > 20);
    let marker = format!("class=\"failure-marker\" data-t=\"{t:?}\"");
    for svg in &time_plots {
        assert_eq!(
            svg.matches(&marker).count(),
            1,
            "{}",
            attr(svg, "id").unwrap()
        );
    }
    assert!(
        html.contains("missed stone 1"),
        "the failure reason on the page"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_report_of_a_15_s_run_at_1_khz_is_under_5_mb() {
    let bytes = std::fs::metadata(case1().join("report.html"))
        .unwrap()
        .len();
    assert!(bytes < 5_000_000, "{bytes} bytes");
}

/// Chromium: `$A1_CHROMIUM`, else `chromium` on the PATH.
fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("A1_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("chromium"))
        .find(|p| p.is_file())
}

/// Headless Chromium on `url` with `args`; returns (stdout, stderr).
fn headless(chrome: &Path, url: &str, args: &[&str]) -> (String, String) {
    let profile = tempfile::tempdir().unwrap();
    let o = Command::new(chrome)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--no-first-run",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(args)
        .arg(url)
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", chrome.display()));
    let (out, err) = (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    );
    assert!(o.status.success(), "chromium failed: {err}");
    (out, err)
}

/// Script errors seen by the page's own trap (in the DOM) or by Chromium (console log).
fn script_errors(dom: &str, stderr: &str) -> Vec<String> {
    let mut e: Vec<String> = stderr
        .lines()
        .filter(|l| l.contains("CONSOLE") || l.contains("Uncaught"))
        .map(str::to_string)
        .collect();
    if let Some(i) = dom.find("data-js-errors=") {
        e.push(dom[i..dom.len().min(i + 200)].to_string());
    }
    e
}

fn robot(dom: &str) -> (f64, usize) {
    let at = dom.find("<g id=\"robot\"").expect("the robot in the DOM");
    let tag = &dom[at..];
    (
        attr(tag, "data-x").unwrap().parse().unwrap(),
        attr(tag, "data-frame").unwrap().parse().unwrap(),
    )
}

#[test]
fn the_report_renders_and_plays_in_headless_chromium() {
    let Some(chrome) = chromium() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "chromium is missing, and CI must run the browser test: `cargo xtask test` installs it (apt-get install chromium)"
        );
        eprintln!("SKIPPED the browser test: no chromium (Debian: apt-get install chromium; `cargo xtask test` installs it where it can)");
        return;
    };
    // The check can fail: a page with a script error is caught.
    let bad_dir = tempfile::tempdir().unwrap();
    let bad = bad_dir.path().join("bad.html");
    let mut page = run_report::Page::new("broken");
    page.scripts.push("no_such_function();".into());
    page.write(&bad).unwrap();
    let (dom, err) = headless(
        &chrome,
        &format!("file://{}", bad.display()),
        &["--dump-dom"],
    );
    assert!(
        !script_errors(&dom, &err).is_empty(),
        "a script error went unseen:\n{dom}\n{err}"
    );

    let dir = case1();
    let html = read(&dir.join("report.html"));
    let url = format!("file://{}", dir.join("report.html").display());
    // Played from load (`#play`) at 1×: the DOM after 0.5 s and 2.5 s of (virtual) time.
    let mut seen = Vec::new();
    for budget in ["500", "2500"] {
        let (dom, err) = headless(
            &chrome,
            &format!("{url}#play"),
            &[&format!("--virtual-time-budget={budget}"), "--dump-dom"],
        );
        let errors = script_errors(&dom, &err);
        assert!(errors.is_empty(), "script errors: {errors:?}");
        assert_eq!(
            plots(&dom).len(),
            plots(&html).len(),
            "plot elements in the DOM"
        );
        assert!(plots(&dom).len() > 20);
        seen.push(robot(&dom));
    }
    let (early, late) = (seen[0], seen[1]);
    assert!(
        late.1 > early.1 + 50,
        "the animation did not advance: {seen:?}"
    );
    // About 1.2 m/s over the jumps.
    assert!(late.0 > early.0 + 1.0, "the robot did not move: {seen:?}");

    let shot = bad_dir.path().join("report.png");
    headless(
        &chrome,
        &url,
        &[
            &format!("--screenshot={}", shot.display()),
            "--window-size=1400,1800",
        ],
    );
    let (w, h, luma) = png_luma(&std::fs::read(&shot).unwrap());
    assert_eq!((w, h), (1400, 1800));
    let n = luma.len() as f64;
    let mean = luma.iter().map(|&v| f64::from(v)).sum::<f64>() / n;
    let var = luma
        .iter()
        .map(|&v| (f64::from(v) - mean).powi(2))
        .sum::<f64>()
        / n;
    let dark = luma.iter().filter(|&&v| v < 128).count() as f64 / n;
    // A white page has variance 0; text, plots and the robot give far more.
    assert!(
        var > 100.0 && dark > 0.01,
        "blank screenshot? variance {var}, dark {dark}"
    );
}

/// Decodes an 8-bit, non-interlaced RGB or RGBA PNG (what Chromium writes) to luminance.
fn png_luma(png: &[u8]) -> (usize, usize, Vec<u8>) {
    let (w, h, rgb) = png_rgb(png);
    let luma = rgb
        .iter()
        .map(|px| {
            let l =
                (299 * u32::from(px[0]) + 587 * u32::from(px[1]) + 114 * u32::from(px[2])) / 1000;
            l as u8
        })
        .collect();
    (w, h, luma)
}

/// Decodes an 8-bit, non-interlaced RGB or RGBA PNG to its pixels' RGB, row by row.
fn png_rgb(png: &[u8]) -> (usize, usize, Vec<[u8; 3]>) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    let (mut w, mut h, mut channels) = (0usize, 0usize, 0usize);
    let mut idat = Vec::new();
    let mut at = 8;
    while at + 8 <= png.len() {
        let len = u32::from_be_bytes(png[at..at + 4].try_into().unwrap()) as usize;
        let kind = &png[at + 4..at + 8];
        let data = &png[at + 8..at + 8 + len];
        match kind {
            b"IHDR" => {
                w = u32::from_be_bytes(data[0..4].try_into().unwrap()) as usize;
                h = u32::from_be_bytes(data[4..8].try_into().unwrap()) as usize;
                assert_eq!((data[8], data[12]), (8, 0), "8-bit, not interlaced");
                channels = match data[9] {
                    2 => 3,
                    6 => 4,
                    c => panic!("PNG colour type {c}"),
                };
            }
            b"IDAT" => idat.extend_from_slice(data),
            b"IEND" => break,
            _ => {}
        }
        at += 12 + len;
    }
    let mut raw = Vec::new();
    flate2::read::ZlibDecoder::new(&idat[..])
        .read_to_end(&mut raw)
        .unwrap();
    let stride = w * channels;
    assert_eq!(raw.len(), h * (stride + 1));
    let mut prev = vec![0u8; stride];
    let mut rgb = Vec::with_capacity(w * h);
    for y in 0..h {
        let filter = raw[y * (stride + 1)];
        let mut line = raw[y * (stride + 1) + 1..(y + 1) * (stride + 1)].to_vec();
        for i in 0..stride {
            let a = if i >= channels { line[i - channels] } else { 0 };
            let b = prev[i];
            let c = if i >= channels { prev[i - channels] } else { 0 };
            let p = match filter {
                0 => 0,
                1 => a,
                2 => b,
                3 => ((u16::from(a) + u16::from(b)) / 2) as u8,
                4 => {
                    let (pa, pb, pc) = (
                        (i16::from(b) - i16::from(c)).abs(),
                        (i16::from(a) - i16::from(c)).abs(),
                        (i16::from(a) + i16::from(b) - 2 * i16::from(c)).abs(),
                    );
                    if pa <= pb && pa <= pc {
                        a
                    } else if pb <= pc {
                        b
                    } else {
                        c
                    }
                }
                f => panic!("PNG filter {f}"),
            };
            line[i] = line[i].wrapping_add(p);
        }
        for px in line.chunks(channels) {
            rgb.push([px[0], px[1], px[2]]);
        }
        prev = line;
    }
    (w, h, rgb)
}

#[test]
fn the_sweep_report_links_each_failed_course_to_its_run_report() {
    use a1_jump::sweep::{self, SweepOptions, SweepSpec};
    // Stones up to 25 cm above or below the plan: some courses fail, whatever the controller.
    let text = r#"
system = "../a1_jumping"
stop_time = 5
courses = 6
seed = 5
jumps = 2
[draw]
gap_m = { uniform = [0.60, 0.90] }
height_m = { uniform = [-0.25, 0.25] }
payload_mass_kg = { uniform = [0.0, 2.0] }
[parameters.Plant]
init_on_first_stone = false
init_x = 0.0
"#;
    let file = workspace_root().join("scenarios/sweeps/test-report.toml");
    let spec = SweepSpec::parse(&file, text.to_string()).unwrap_or_else(|e| panic!("{e}"));
    let out = std::env::temp_dir().join(format!("a1-report-sweep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let options = SweepOptions {
        output: out.clone(),
        shard: None,
        threads: Some(2),
        replace: jumping_fmus(),
    };
    sweep::run(&spec, &options, &|_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let page = a1_jump::report::sweep::page(&out).unwrap();
    page.write(&out.join("report.html")).unwrap();
    let (written, errors) = a1_jump::report::sweep::write_failed_course_reports(&out).unwrap();
    assert!(errors.is_empty(), "{errors:?}");
    let html = read(&out.join("report.html"));
    // Outcomes from sweep.csv itself, read independently of the report.
    let csv = read(&out.join("sweep.csv"));
    let rows: Vec<Vec<String>> = csv.lines().skip(1).map(sweep::table::split).collect();
    let failed: Vec<&Vec<String>> = rows.iter().filter(|r| r[9] == "false").collect();
    assert!(!failed.is_empty(), "the spec is meant to make courses fail");
    let ok = rows.len() - failed.len();
    assert!(
        html.contains(&format!("{ok} of 6 courses succeeded")),
        "the lead"
    );
    let map = plot(&html, "gap-payload-map");
    assert_eq!(map.matches("<circle class=\"dot").count(), 6);
    for id in [
        "success-vs-gap",
        "success-vs-payload",
        "landing-error-histogram",
    ] {
        plot(&html, id);
    }
    for r in &failed {
        let course = format!("courses/{:05}", r[0].parse::<usize>().unwrap());
        let link = format!("href=\"{course}/report.html\"");
        // From the map and from the failure table.
        assert_eq!(html.matches(&link).count(), 2, "{link}");
        let dir = format!("{}/{course}", out.display());
        assert!(html.contains(&format!("orchestrator report {dir}")));
        assert!(html.contains(&format!(
            "orchestrator run {dir}/scenario.toml --output {dir} --report"
        )));
        // The linked report exists: the course's own run report, its failure marked.
        let linked = read(&Path::new(&dir).join("report.html"));
        assert!(linked.contains("class=\"failure-marker\""), "{dir}");
        let n: usize = r[0].parse().unwrap();
        assert!(
            linked.contains(&format!("<h1>Run report: {n:05}</h1>")),
            "{dir}"
        );
    }
    assert_eq!(written, failed.len());
    let _ = std::fs::remove_dir_all(&out);
}

/// The 3D section's elements: (id, the series each time plot draws).
const SECTION_3D: [(&str, &[&str]); 3] = [
    ("top-view", &[]),
    (
        "lateral-drift",
        &[
            "Plant.base_y",
            "Plant.foot_FR_y",
            "Plant.foot_FL_y",
            "Plant.foot_RR_y",
            "Plant.foot_RL_y",
        ],
    ),
    ("yaw-roll", &["Plant.base_yaw", "Plant.base_roll"]),
];

/// 3D Case I (`scenarios/3d/case1.toml`, A1Plant3D as the plant) for its first 3 s:
/// standing, the start jump and two periodic jumps, so the top view has touchdowns on three
/// stones. Run once for the tests of this file that need it.
fn case1_3d() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let overrides = Overrides {
            stop_time: Some(Rational::integer(3)),
            replace: [
                ("Plant", "A1Plant3D"),
                ("Tracker", "A1JumpTracker"),
                ("MPC", "A1JumpMPC"),
            ]
            .iter()
            .map(|(c, m)| (c.to_string(), fmu(m)))
            .collect(),
            set: Vec::new(),
        };
        run_overrides_with_report("scenarios/3d/case1.toml", &overrides, "case1-3d")
    })
}

/// summary.json's 3D touchdowns that the top view can draw (finite x and y), as
/// `(foot, jump, x, y)`.
fn drawable_touchdowns(dir: &Path) -> Vec<(String, u64, f64, f64)> {
    let summary: Value = serde_json::from_str(&read(&dir.join("summary.json"))).unwrap();
    assert!(summary["three_d"].is_object(), "a 3D run's summary");
    summary["touchdowns"]
        .as_array()
        .expect("summary.json: touchdowns")
        .iter()
        .filter_map(|t| {
            let (x, y) = (t["x_m"].as_f64()?, t["y_m"].as_f64()?);
            (x.is_finite() && y.is_finite()).then(|| {
                (
                    t["foot"].as_str().unwrap().to_string(),
                    t["jump"].as_u64().unwrap(),
                    x,
                    y,
                )
            })
        })
        .collect()
}

#[test]
fn a_3d_run_has_its_3d_section_with_the_top_view_drift_and_angles() {
    let dir = case1_3d();
    let html = read(&dir.join("report.html"));
    let at = html
        .find("<section id=\"three-d\">")
        .expect("the 3D section");
    let section = &html[at..at + html[at..].find("</section>").expect("closed")];
    let top = plot(section, "top-view");
    // Case I's eleven stones, the trunk's path and every touchdown of summary.json.
    assert_eq!(top.matches("class=\"top-stone\"").count(), 11);
    assert_eq!(top.matches("class=\"trunk-path\"").count(), 1);
    // Three landings (start jump, two periodic) of four feet each.
    let touchdowns = drawable_touchdowns(dir);
    assert!(touchdowns.len() >= 12, "{touchdowns:?}");
    // Each drawn where summary.json has it (the legend's dots carry no data-foot).
    let drawn: Vec<(String, u64, f64, f64)> = top
        .match_indices("<circle class=\"touchdown")
        .filter_map(|(i, _)| {
            let c = &top[i..];
            Some((
                attr(c, "data-foot")?.to_string(),
                attr(c, "data-jump")?.parse().unwrap(),
                attr(c, "data-x")?.parse().unwrap(),
                attr(c, "data-y")?.parse().unwrap(),
            ))
        })
        .collect();
    assert_eq!(drawn, touchdowns, "touchdowns drawn");
    let (header, rows) = fmi_master::read_csv(&dir.join("results.csv")).unwrap();
    for (id, names) in SECTION_3D.iter().skip(1) {
        let svg = plot(section, id);
        for name in *names {
            // Drawn from the CSV: its first sample is the column's first value.
            let c = header.iter().position(|h| h == name).unwrap();
            let drawn = series(svg, name);
            assert!(drawn.len() > 100, "{id} {name}: {} samples", drawn.len());
            let first: f64 = rows[0][c].parse().unwrap();
            assert_eq!(drawn[0].1.to_bits(), first.to_bits(), "{id} {name}");
        }
    }
}

/// What the page's layout says of the 3D section's elements, measured in Chromium by a
/// script appended to a copy of the page (after the page's own scripts, once it has loaded),
/// which writes its findings into the DOM as JSON for `--dump-dom`: each element's box in
/// page coordinates, whether it is rendered (`checkVisibility`: no `display: none`,
/// `visibility: hidden` or zero opacity on it or an ancestor), how many of its marks have a
/// non-empty bounding box, and the drawn length of each series and of the trunk's path.
const PROBE_3D: &str = r#"
window.addEventListener("load", () => {
  const out = {};
  for (const id of ["top-view", "lateral-drift", "yaw-roll"]) {
    const el = document.getElementById(id);
    if (!el) { out[id] = null; continue; }
    const r = el.getBoundingClientRect();
    const marks = [...el.querySelectorAll("path, polyline, rect, circle, line")];
    out[id] = {
      left: r.left + window.scrollX, top: r.top + window.scrollY,
      width: r.width, height: r.height,
      visible: el.checkVisibility({ opacityProperty: true, visibilityProperty: true }),
      marks: marks.filter((e) => { const b = e.getBBox(); return b.width > 0 || b.height > 0; }).length,
      series: Object.fromEntries([...el.querySelectorAll("path[data-name]")]
        .map((p) => [p.dataset.name, p.getTotalLength()])),
      stones: el.querySelectorAll("rect.top-stone").length,
      touchdowns: el.querySelectorAll("circle.touchdown[data-foot]").length,
      trunk: [...el.querySelectorAll("polyline.trunk-path")].map((p) => p.getTotalLength()),
    };
  }
  const pre = document.createElement("pre");
  pre.id = "probe-3d";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
"#;

/// Chromium's window for the 3D checks: wide as the other screenshot, tall enough that the
/// 3D section (below the evaluation and the animation) is in it without scrolling.
const WINDOW_3D: (usize, usize) = (1400, 2800);

/// Over a rectangle `(x0, y0, x1, y1)` of a `w`-wide image: the variance of the luminance,
/// the fraction of dark (luminance < 128) pixels and the number of coloured ones (channels
/// more than 60 apart). A white or flat area has variance 0 and neither; text, axes and the
/// grid give the first two; only the data lines and markers (and their legend keys), drawn
/// in the series' colours (the rest of a plot is grey), give the third.
fn contrast(
    rgb: &[[u8; 3]],
    w: usize,
    (x0, y0, x1, y1): (usize, usize, usize, usize),
) -> (f64, f64, usize) {
    let px: Vec<[u8; 3]> = (y0..y1)
        .flat_map(|y| rgb[y * w + x0..y * w + x1].iter().copied())
        .collect();
    let n = px.len() as f64;
    assert!(n > 0.0, "an empty rectangle");
    let luma: Vec<f64> = px
        .iter()
        .map(|p| 0.299 * f64::from(p[0]) + 0.587 * f64::from(p[1]) + 0.114 * f64::from(p[2]))
        .collect();
    let mean = luma.iter().sum::<f64>() / n;
    let var = luma.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let dark = luma.iter().filter(|&&v| v < 128.0).count() as f64 / n;
    let coloured = px
        .iter()
        .filter(|p| p.iter().max().unwrap_or(&0) - p.iter().min().unwrap_or(&0) > 60)
        .count();
    (var, dark, coloured)
}

#[test]
fn the_3d_section_renders_in_headless_chromium() {
    let Some(chrome) = chromium() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "chromium is missing, and CI must run the browser test: `cargo xtask test` installs it (apt-get install chromium)"
        );
        eprintln!("SKIPPED the 3D browser test: no chromium (Debian: apt-get install chromium; `cargo xtask test` installs it where it can)");
        return;
    };
    let dir = case1_3d();
    let html = read(&dir.join("report.html"));
    let body = html.rfind("</body>").expect("</body>");
    let copy = tempfile::tempdir().unwrap();
    let page = copy.path().join("report-3d.html");
    std::fs::write(
        &page,
        format!(
            "{}<script>{PROBE_3D}</script>{}",
            &html[..body],
            &html[body..]
        ),
    )
    .unwrap();
    let url = format!("file://{}", page.display());
    let window = format!("--window-size={},{}", WINDOW_3D.0, WINDOW_3D.1);
    let (dom, err) = headless(
        &chrome,
        &url,
        &["--virtual-time-budget=1000", &window, "--dump-dom"],
    );
    let errors = script_errors(&dom, &err);
    assert!(errors.is_empty(), "script errors: {errors:?}");
    let key = "<pre id=\"probe-3d\">";
    let at = dom.find(key).expect("the probe ran") + key.len();
    // JSON as text content: the DOM escapes only &, < and >, which the probe never writes.
    let probe: Value = serde_json::from_str(&dom[at..at + dom[at..].find("</pre>").unwrap()])
        .unwrap_or_else(|e| panic!("the probe's JSON: {e}"));

    let shot = copy.path().join("report-3d.png");
    headless(
        &chrome,
        &url,
        &[&format!("--screenshot={}", shot.display()), &window],
    );
    let (w, h, rgb) = png_rgb(&std::fs::read(&shot).unwrap());
    assert_eq!((w, h), WINDOW_3D, "screenshot size");

    let touchdowns = drawable_touchdowns(dir);
    for (id, names) in SECTION_3D {
        let p = &probe[id];
        assert!(p.is_object(), "#{id} is not in the page: {probe}");
        assert_eq!(p["visible"], true, "#{id} is not rendered: {p}");
        let num = |k: &str| p[k].as_f64().unwrap_or_else(|| panic!("#{id}: {k} in {p}"));
        let (left, top, width, height) = (num("left"), num("top"), num("width"), num("height"));
        // Laid out at a readable size (the figures are 1040 and 720 px wide, 200 px and more
        // high), within the window, so within the screenshot.
        assert!(
            width >= 500.0 && height >= 150.0,
            "#{id}: {width} x {height} px"
        );
        assert!(
            left >= 0.0 && top >= 0.0,
            "#{id} at ({left}, {top}) px is off the page"
        );
        assert!(
            left + width <= WINDOW_3D.0 as f64 && top + height <= WINDOW_3D.1 as f64,
            "#{id} ends at ({}, {}) px, outside the {WINDOW_3D:?} window: make it taller",
            left + width,
            top + height
        );
        // Marks with extent: background, frame, grid, and the data.
        assert!(num("marks") >= 10.0, "#{id}: {} drawn marks", p["marks"]);
        let series = p["series"].as_object().expect("series");
        let mut drawn: Vec<&str> = series.keys().map(String::as_str).collect();
        let mut expected = names.to_vec();
        drawn.sort_unstable();
        expected.sort_unstable();
        assert_eq!(drawn, expected, "#{id}: series");
        for name in names {
            let length = series.get(*name).and_then(Value::as_f64);
            // A drawn line of a run's signal: far longer than one px.
            assert!(
                length.is_some_and(|l| l > 50.0),
                "#{id}: {name} drawn {length:?} px long"
            );
        }
        if id == "top-view" {
            assert_eq!(p["stones"], 11, "#{id}: stones");
            assert_eq!(p["touchdowns"], touchdowns.len(), "#{id}: touchdowns");
            let trunk = p["trunk"][0].as_f64().unwrap_or(0.0);
            // 2.9 m of trunk travel at about 107 px/m (the 8.3 m course in 960 px) is 310 px;
            // a third of it at least.
            assert!(trunk > 100.0, "#{id}: trunk path {trunk} px");
        }
        // Pixels: the element's box in the screenshot is neither blank nor bare axes.
        let rect = (
            left.ceil() as usize,
            top.ceil() as usize,
            (left + width).floor() as usize,
            (top + height).floor() as usize,
        );
        let (var, dark, coloured) = contrast(&rgb, w, rect);
        // Coloured pixels, measured with the data hidden and shown: a touchdown dot (r = 3.5
        // px) has about 30, as has its legend key; a series' line across a 720 px plot about
        // 1000 to 1400, while its legend key and the limit lines come to about 150 a series.
        // So at least 20 a dot and 300 a series: the data are painted, not just their keys.
        let least = if id == "top-view" {
            // The touchdowns and the legend's four keys.
            20 * (touchdowns.len() + 4)
        } else {
            300 * names.len()
        };
        assert!(
            var > 100.0 && dark > 0.002 && coloured >= least,
            "#{id} blank in the screenshot, or its data not painted? variance {var}, dark \
             {dark}, {coloured} coloured pixels (at least {least})"
        );
        eprintln!(
            "#{id}: {width} x {height} px at ({left}, {top}); variance {var:.0}, dark {dark:.4}, \
             {coloured} coloured pixels"
        );
    }
}

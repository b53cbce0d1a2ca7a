//! The shipped jumping scenarios give exactly the results they gave when their checksums were
//! blessed: the SHA-256 of each run's `results.csv`, without its wall-clock columns, is held
//! to the value stored in `tests/golden/results.sha256`; so is the `sweep.csv` (without its
//! wall-clock column) of a four-course sweep, which holds the success count, failure kinds
//! and landing errors of random courses to their blessed values too.
//!
//! This is what holds refactors to "bit-identical results" (issue 10), and what an
//! intentional change of behaviour (a controller or plant change) re-blesses, in one command:
//!
//! ```sh
//! cargo xtask fmus                                            # the FMUs under test
//! BLESS=1 cargo test -p tests --test results_checksums        # rewrite the stored checksums
//! ```
//!
//! then commit `tests/golden/results.sha256` with the change that explains it.
//!
//! Canonical text: the CSV's lines as written, each split at commas (no logged name or value
//! holds one), with the wall-clock columns removed and the rest joined again by `,` and `\n`.
//! The wall-clock columns are those whose values come from a clock on the wall rather than
//! from the simulation ([`WALL_CLOCK_COLUMNS`]); everything else the FMUs compute is
//! deterministic (the MPC's wall-clock solve budget is off by default).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use a1_jump::sweep::{self, SweepOptions, SweepSpec};
use fmi_master::Overrides;
use fmi_master::{execute, load, RunOptions};
use tests::{jumping_fmus, workspace_root};

/// The scenarios held to their checksums (files under `scenarios/`).
const SCENARIOS: [&str; 4] = [
    "case1.toml",
    "case2.toml",
    "case3.toml",
    "experiment_box.toml",
];

/// Columns measured on the wall clock: they differ between two runs of the same system.
const WALL_CLOCK_COLUMNS: [&str; 1] = ["MPC.solve_time_ms"];

/// The stored checksums, relative to the workspace root.
const GOLDEN: &str = "tests/golden/results.sha256";

/// The checksum of one results.csv, and its size, for the stored file.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Checksum {
    sha256: String,
    rows: usize,
    columns: usize,
}

/// The canonical text of a results.csv (see the module docs).
fn canonical(csv: &str) -> (String, usize, usize) {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let keep: Vec<bool> = header
        .iter()
        .map(|name| !WALL_CLOCK_COLUMNS.contains(&name.trim_matches('"')))
        .collect();
    let mut text = String::new();
    let mut rows = 0;
    for line in std::iter::once(header.join(",").as_str())
        .chain(lines)
        .collect::<Vec<_>>()
    {
        let fields: Vec<&str> = line
            .split(',')
            .zip(&keep)
            .filter_map(|(f, k)| k.then_some(f))
            .collect();
        assert_eq!(
            line.split(',').count(),
            keep.len(),
            "a results.csv row with another column count than its header: {line:?}"
        );
        text.push_str(&fields.join(","));
        text.push('\n');
        rows += 1;
    }
    let columns = keep.iter().filter(|k| **k).count();
    (text, rows - 1, columns)
}

fn checksum(csv: &str) -> Checksum {
    let (text, rows, columns) = canonical(csv);
    digest(&text, rows, columns)
}

fn digest(text: &str, rows: usize, columns: usize) -> Checksum {
    let digest = Sha256::digest(text.as_bytes());
    let mut sha256 = String::new();
    for b in digest {
        let _ = write!(sha256, "{b:02x}");
    }
    Checksum {
        sha256,
        rows,
        columns,
    }
}

/// Runs one scenario with the freshly packaged FMUs; returns its results.csv.
fn results_of(scenario: &str) -> String {
    let path = workspace_root().join("scenarios").join(scenario);
    let overrides = Overrides {
        replace: jumping_fmus(),
        ..Overrides::default()
    };
    let loaded = load(&path, &overrides, orchestrator::TASKS)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let out = output_dir(scenario);
    let options = RunOptions {
        output: out.clone(),
        real_time: None,
        fmu_logging: false,
    };
    let outcome = execute(&loaded, &options, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let csv = std::fs::read_to_string(&outcome.results)
        .unwrap_or_else(|e| panic!("{}: {e}", outcome.results.display()));
    let _ = std::fs::remove_dir_all(&out);
    csv
}

fn output_dir(scenario: &str) -> PathBuf {
    std::env::temp_dir().join(format!(
        "a1-checksum-{}-{}",
        Path::new(scenario)
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("run"),
        std::process::id()
    ))
}

/// The sweep held to its checksum: four courses of three jumps, latency and friction drawn.
const SWEEP: &str = "sweep-small";
const SWEEP_SPEC: &str = r#"
system = "../a1_jumping"
stop_time = 6
courses = 4
seed = 2
jumps = 3
[draw]
gap_m = { uniform = [0.60, 0.90] }
height_m = { uniform = [-0.06, 0.06] }
payload_mass_kg = { uniform = [0.0, 2.0] }
friction_mu = { uniform = [0.5, 0.9] }
latency_s = { uniform = [0.0, 0.002] }
[parameters.Plant]
init_on_first_stone = false
init_x = 0.0
"#;

/// The canonical sweep.csv: every row without its last field, `wall_time_s`.
fn sweep_csv() -> String {
    let file = workspace_root().join("scenarios/sweeps/checksum.toml");
    let spec = SweepSpec::parse(&file, SWEEP_SPEC.to_string()).unwrap_or_else(|e| panic!("{e}"));
    let output = output_dir(SWEEP);
    let options = SweepOptions {
        output: output.clone(),
        threads: Some(2),
        replace: jumping_fmus(),
        ..SweepOptions::default()
    };
    let outcome = sweep::run(&spec, &options, &|_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let text = std::fs::read_to_string(&outcome.csv)
        .unwrap_or_else(|e| panic!("{}: {e}", outcome.csv.display()));
    let _ = std::fs::remove_dir_all(&output);
    let mut out = String::new();
    for line in text.lines() {
        let mut fields = sweep::table::split(line);
        assert_eq!(
            fields
                .pop()
                .as_deref()
                .map(|f| f.is_empty() || f.parse::<f64>().is_ok() || f == "wall_time_s"),
            Some(true),
            "{line}"
        );
        let fields: Vec<String> = fields.iter().map(|f| sweep::table::field(f)).collect();
        out.push_str(&fields.join(","));
        out.push('\n');
    }
    out
}

/// The stored file: `scenario sha256 rows columns` per line, `#` comments.
fn read_golden(path: &Path) -> BTreeMap<String, Checksum> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; bless it with `BLESS=1 cargo test -p tests --test results_checksums`",
            path.display()
        )
    });
    let mut out = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        let parsed = match f.as_slice() {
            [name, sha, rows, columns] => {
                rows.parse()
                    .ok()
                    .zip(columns.parse().ok())
                    .map(|(rows, columns)| {
                        (
                            name.to_string(),
                            Checksum {
                                sha256: sha.to_string(),
                                rows,
                                columns,
                            },
                        )
                    })
            }
            _ => None,
        };
        let (name, c) = parsed.unwrap_or_else(|| {
            panic!(
                "{}:{}: expected `scenario sha256 rows columns`, got {line:?}",
                path.display(),
                i + 1
            )
        });
        out.insert(name, c);
    }
    out
}

fn write_golden(path: &Path, sums: &BTreeMap<String, Checksum>) {
    let mut text = String::from(
        "# SHA-256 of each scenario's results.csv without its wall-clock columns, and of a\n\
         # small sweep's sweep.csv without wall_time_s (tests/tests/results_checksums.rs).\n\
         # Columns: name, sha256, rows, columns.\n\
         # Re-bless after an intentional change of behaviour:\n\
         #   cargo xtask fmus && BLESS=1 cargo test -p tests --test results_checksums\n",
    );
    for (name, c) in sums {
        let _ = writeln!(text, "{name} {} {} {}", c.sha256, c.rows, c.columns);
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    }
    std::fs::write(path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

/// One test for all four, run in turn: the machine has few cores, and blessing writes one
/// file.
#[test]
fn jumping_scenarios_match_their_stored_checksums() {
    let golden = workspace_root().join(GOLDEN);
    let mut measured: BTreeMap<String, Checksum> = SCENARIOS
        .iter()
        .map(|s| (s.to_string(), checksum(&results_of(s))))
        .collect();
    // Already canonical (its reasons hold quoted commas, which canonical() does not split).
    let sweep = sweep_csv();
    let columns = sweep::table::split(sweep.lines().next().unwrap_or("")).len();
    let rows = sweep.lines().count().saturating_sub(1);
    measured.insert(SWEEP.to_string(), digest(&sweep, rows, columns));
    if std::env::var_os("BLESS").is_some_and(|v| v != "0" && !v.is_empty()) {
        write_golden(&golden, &measured);
        println!("blessed {}", golden.display());
        return;
    }
    let stored = read_golden(&golden);
    let mut differences = Vec::new();
    for (name, m) in &measured {
        match stored.get(name) {
            Some(s) if s == m => {}
            Some(s) => differences.push(format!(
                "{name}: results.csv is {} ({} rows, {} columns), stored {} ({} rows, {} \
                 columns)",
                m.sha256, m.rows, m.columns, s.sha256, s.rows, s.columns
            )),
            None => differences.push(format!("{name}: no stored checksum")),
        }
    }
    assert!(
        differences.is_empty(),
        "the results differ from {}:\n  {}\nIf the change of behaviour is intended, re-bless: \
         `BLESS=1 cargo test -p tests --test results_checksums` (after `cargo xtask fmus`)",
        golden.display(),
        differences.join("\n  ")
    );
}

#[test]
fn canonical_text_drops_only_the_wall_clock_columns() {
    let csv = "\"time\",\"Plant.x\",\"MPC.solve_time_ms\",\"MPC.f\"\n0,1.5,0.3,2\n0.01,1.6,0.4,3\n";
    let (text, rows, columns) = canonical(csv);
    assert_eq!(
        text,
        "\"time\",\"Plant.x\",\"MPC.f\"\n0,1.5,2\n0.01,1.6,3\n"
    );
    assert_eq!((rows, columns), (2, 3));
    let other = csv.replace("0.3", "0.9");
    assert_eq!(checksum(csv), checksum(&other));
    assert_ne!(checksum(csv), checksum(&csv.replace("1.6", "1.7")));
}

//! The Case I command log that the 3D plant's MuJoCo oracle replays
//! (`tests/golden/plant3d_case1_commands.{json,bin}`, format in `plant3d_replay/mod.rs`) is
//! what Case I gives today: this test runs `scenarios/3d/case1.toml` through the master for
//! its first 2.5 s with the packaged FMUs, logging every signal between Tracker and Plant at
//! every 1 ms communication point, makes the two files from that run, and holds them to the
//! committed bytes. After an intentional change of the controller or the plant:
//!
//! ```sh
//! cargo xtask fmus && BLESS=1 cargo test -p tests --test plant3d_case1_log
//! ```
//!
//! and commit both files with the change that explains them.
//!
//! The run is the CLI's `orchestrator run scenarios/3d/case1.toml --stop-time 2.5 --set
//! Plant.per_motor_command=false` (the plant on the tracker's pair commands, which the log
//! holds, rather than on its per-motor ones) with the scenario's `[log]` replaced (the library calls the binary makes): the Plant's command
//! inputs and the Tracker's outputs feeding them (held equal here, bit for bit: the
//! connections have no latency), and the Plant's exact state outputs (Case I has no sensor
//! noise), whose hashes let the oracle check that its replay is this run.

mod plant3d_replay;

use std::path::PathBuf;

use fmi_master::{execute, load, LogSpec, Origin, Overrides, Rational, RunOptions, VarRef};
use plant3d_replay::{self as replay, Log, Row, COLUMNS};
use serde_json::Value;
use tests::{fmu, workspace_root};

/// The log of a fresh run (see the module docs).
fn record() -> Log {
    let root = workspace_root();
    let scenario = root.join(replay::SCENARIO);
    let rational = |(n, d): (u64, u64)| Rational::new(n, d).expect("a nonzero denominator");
    let overrides = Overrides {
        stop_time: Some(rational(replay::STOP_TIME_S)),
        // The FMUs `cargo xtask fmus` just packaged, whatever the system names.
        replace: [
            ("Plant", "A1Plant3D"),
            ("Tracker", "A1JumpTracker"),
            ("MPC", "A1JumpMPC"),
        ]
        .iter()
        .map(|(c, m)| (c.to_string(), fmu(m)))
        .collect(),
        // The 3D system drives the plant with the tracker's per-motor commands; the log
        // holds the 20 pair commands, so the plant takes those here (the tracker's lateral
        // law, whose output only the per-motor commands carry, then acts on nothing).
        set: vec![(
            VarRef {
                component: "Plant".into(),
                variable: "per_motor_command".into(),
            },
            "false".into(),
        )],
    };
    let mut loaded = load(&scenario, &overrides, orchestrator::TASKS)
        .unwrap_or_else(|e| panic!("{}: {e}", scenario.display()));
    let origin =
        Origin::Derived("the Case I command log (tests/tests/plant3d_case1_log.rs)".into());
    let state = replay::state_outputs();
    let variables = COLUMNS
        .iter()
        .flat_map(|c| [("Tracker", c.to_string()), ("Plant", c.to_string())])
        .chain(state.iter().map(|s| ("Plant", s.clone())))
        .map(|(c, v)| (c.to_string(), v, origin.clone()))
        .collect();
    loaded.spec.log = LogSpec {
        period: Some((rational(replay::STEP_S), origin.clone())),
        decimation: 1,
        variables,
    };
    let out = tempfile::tempdir().expect("tempdir");
    let options = RunOptions {
        output: out.path().to_path_buf(),
        real_time: None,
        fmu_logging: false,
    };
    let outcome = execute(&loaded, &options, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{}: {e}", scenario.display()));
    let steps = replay::steps();
    assert_eq!(
        outcome.steps.iter().find(|(c, _)| c == "Plant"),
        Some(&("Plant".to_string(), steps as u64)),
        "Plant steps"
    );

    let (header, rows) = fmi_master::read_csv(&outcome.results).expect("results.csv");
    let column = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("results.csv has no column {name}"))
    };
    // A row per communication point from 0 to the stop time, at the master's binary64 times.
    assert_eq!(rows.len(), steps + 1, "rows");
    let number = |row: &[String], c: usize| -> f64 {
        row[c]
            .parse()
            .unwrap_or_else(|e| panic!("{}: {:?}: {e}", header[c], row[c]))
    };
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(
            number(row, 0).to_bits(),
            replay::time_s(k).to_bits(),
            "row {k}'s time"
        );
    }
    let tracker: Vec<usize> = COLUMNS
        .iter()
        .map(|c| column(&format!("Tracker.{c}")))
        .collect();
    let plant: Vec<usize> = COLUMNS
        .iter()
        .map(|c| column(&format!("Plant.{c}")))
        .collect();
    // The commands at t_k drive the Plant's step from t_k; the last row's drive none.
    let commands: Vec<Row> = rows[..steps]
        .iter()
        .enumerate()
        .map(|(k, row)| {
            core::array::from_fn(|c| {
                let (sent, got) = (number(row, tracker[c]), number(row, plant[c]));
                assert_eq!(
                    sent.to_bits(),
                    got.to_bits(),
                    "{} at row {k}: the Tracker sent {sent}, the Plant got {got}",
                    COLUMNS[c]
                );
                got
            })
        })
        .collect();
    let state_columns: Vec<usize> = state
        .iter()
        .map(|s| column(&format!("Plant.{s}")))
        .collect();
    let states: Vec<Vec<f64>> = rows[1..]
        .iter()
        .map(|row| state_columns.iter().map(|&c| number(row, c)).collect())
        .collect();

    // The parameters the master set on the Plant, from its record.
    let text = std::fs::read_to_string(&outcome.record).expect("run.json");
    let record: Value = serde_json::from_str(&text).expect("run.json is JSON");
    let parameters = record["parameters_set"]
        .as_array()
        .expect("run.json: parameters_set")
        .iter()
        .filter_map(|p| {
            let name = p["variable"].as_str()?.strip_prefix("Plant.")?;
            Some((name.to_string(), p["value"].clone()))
        })
        .collect::<Vec<_>>();
    assert!(
        parameters.iter().any(|(n, _)| n == "stone_count"),
        "the course's stones are among them: {parameters:?}"
    );
    Log {
        parameters,
        commands,
        state_hashes: replay::block_hashes(&states),
    }
}

#[test]
fn the_committed_case1_command_log_is_what_case1_gives_today() {
    let log = record();
    let (manifest, commands) = log.to_files();
    let root = workspace_root();
    let (manifest_path, commands_path): (PathBuf, PathBuf) =
        (root.join(replay::MANIFEST), root.join(replay::COMMANDS));
    if std::env::var_os("BLESS").is_some_and(|v| v != "0" && !v.is_empty()) {
        std::fs::write(&manifest_path, &manifest)
            .unwrap_or_else(|e| panic!("{}: {e}", manifest_path.display()));
        std::fs::write(&commands_path, &commands)
            .unwrap_or_else(|e| panic!("{}: {e}", commands_path.display()));
        eprintln!(
            "BLESSED {} and {} ({} bytes)",
            manifest_path.display(),
            commands_path.display(),
            commands.len()
        );
        return;
    }
    // The files hold the run: the reader gets back exactly what was recorded.
    assert_eq!(replay::decode(&commands).as_ref(), Ok(&log.commands));
    // A compact fixture: the brief for it was at most about 300 kB.
    assert!(commands.len() < 300_000, "{} bytes", commands.len());
    let committed = std::fs::read_to_string(&manifest_path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; make it with `{}`",
            manifest_path.display(),
            replay::REGENERATE
        )
    });
    let committed_bin = std::fs::read(&commands_path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; make it with `{}`",
            commands_path.display(),
            replay::REGENERATE
        )
    });
    assert!(
        committed == manifest,
        "{} is not what Case I gives today (its parameters or the Plant's states differ); \
         if the change is intended, regenerate with `{}`. Today's:\n{manifest}",
        manifest_path.display(),
        replay::REGENERATE
    );
    if committed_bin != commands {
        let old = replay::decode(&committed_bin);
        let first = old.as_ref().ok().and_then(|old| {
            old.iter()
                .zip(&log.commands)
                .position(|(a, b)| a.map(f64::to_bits) != b.map(f64::to_bits))
        });
        panic!(
            "{} is not what Case I gives today (first different step: {first:?}; {} bytes \
             committed, {} today); if the change is intended, regenerate with `{}`",
            commands_path.display(),
            committed_bin.len(),
            commands.len(),
            replay::REGENERATE
        );
    }
}

#[test]
fn the_command_file_round_trips_and_its_reader_refuses_damage() {
    // Every bit pattern that matters to the replay: signed zeros, subnormals, a repeat
    // (not stored again) and a change in one column only.
    let mut a: Row = core::array::from_fn(|c| c as f64 * 0.1);
    a[0] = -0.0;
    a[1] = f64::from_bits(1);
    let mut b = a;
    b[0] = 0.0;
    let mut c = b;
    c[19] = 33.5;
    let rows = vec![a, a, b, c];
    let bytes = replay::encode(&rows);
    // 4 masks, 20 values, then one each for the changes of b and c.
    assert_eq!(bytes.len(), 4 * 4 + 8 * (20 + 1 + 1));
    let back = replay::decode(&bytes).expect("decodes");
    let bits = |r: &[Row]| -> Vec<[u64; 20]> { r.iter().map(|r| r.map(f64::to_bits)).collect() };
    assert_eq!(bits(&back), bits(&rows));
    assert!(replay::decode(&bytes[..bytes.len() - 1])
        .expect_err("truncated")
        .contains("step 3"));
    let mut bad = bytes.clone();
    bad[3] = 0x80;
    assert!(replay::decode(&bad)
        .expect_err("mask")
        .contains("names no column"));
    let mut partial = bytes;
    partial[0] = 0xfe;
    assert!(replay::decode(&partial)
        .expect_err("first row")
        .contains("every column"));
}

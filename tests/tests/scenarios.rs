//! The shipped scenarios run to their expected outcome through the project's master with the
//! packaged FMUs (`target/fmu`, or `$A1_FMU_DIR`): the paper's Cases I–III succeed, and the
//! hardware experiment of Fig. 10 (a 5 cm box under the front feet, unknown to the
//! controller) lands on target with the MPC and falls short without it.
//!
//! What is asserted is the master's own evaluation (`summary.json`), which a user reads:
//! success (every stone landed by both feet, the right stone each time, no knee/hip/trunk
//! collision, no fall, standing still at the end), landing errors, torque and friction.

use std::path::{Path, PathBuf};

use a1_jump::Summary;
use fmi_master::{execute, load, RunOptions};
use fmi_master::{Overrides, VarRef};
use tests::{jumping_fmus, workspace_root};

/// Distance from a foot target to the nearer edge of a 0.5 m stone (m): beyond the front
/// target, behind the rear target (both foot pairs stand on one stone, 0.366 m apart).
const NEAR_EDGE_M: f64 = 0.25 - 0.183;
/// Distance from a foot target to the farther edge (m).
const FAR_EDGE_M: f64 = 0.25 + 0.183;
/// The box experiment's stones are 0.58 m long: distance from its foot targets to the nearer
/// edge (m).
const BOX_NEAR_EDGE_M: f64 = 0.29 - 0.183;
/// How much stone a landed foot's centre must keep towards the near edge (m): the foot
/// sphere's 2 cm radius and 1 cm more, so the foot stands on the stone, not on its edge.
const FOOT_ON_STONE_M: f64 = 0.03;
/// The box experiment's front feet land on their target within this (m): the Cartesian
/// landing PD puts them there (0.1–0.2 cm measured).
const BOX_FRONT_ERROR_M: f64 = 0.02;
/// Motor torque limit (N m): the commands are clipped to it.
const TAU_MAX: f64 = 33.5;
/// Friction coefficient of the MPC's cone (7c).
const MU: f64 = 0.6;

/// Runs `scenario` (under `scenarios/`) with the packaged FMUs and `set` overrides; returns
/// the evaluation.
fn run(scenario: &str, set: &[(&str, &str, &str)]) -> Summary {
    let path = workspace_root().join("scenarios").join(scenario);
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
    let loaded = load(&path, &overrides, orchestrator::TASKS)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let out = output_dir(scenario, set.len());
    let options = RunOptions {
        output: out.clone(),
        real_time: None,
        fmu_logging: false,
    };
    let outcome = execute(&loaded, &options, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (report, _) = outcome
        .summary
        .unwrap_or_else(|| panic!("{scenario}: no evaluation: {:?}", outcome.evaluation_note));
    println!("{scenario} {set:?}:\n{}", report.text);
    let _ = std::fs::remove_dir_all(&out);
    a1_jump::summary(&report)
        .unwrap_or_else(|| panic!("{scenario}: not a jump evaluation"))
        .clone()
}

fn output_dir(scenario: &str, variant: usize) -> PathBuf {
    std::env::temp_dir().join(format!(
        "a1-scenario-{}-{variant}-{}",
        Path::new(scenario)
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("run"),
        std::process::id()
    ))
}

fn check_case(scenario: &str) {
    let s = run(scenario, &[]);
    assert!(s.success, "{scenario}: {:?}", s.failure);
    assert_eq!((s.stones_landed, s.landings.len()), (10, 10));
    for l in &s.landings {
        assert!(
            (-FAR_EDGE_M..NEAR_EDGE_M).contains(&l.front_error_m)
                && (-NEAR_EDGE_M..FAR_EDGE_M).contains(&l.rear_error_m),
            "{scenario}: stone {} landed {:+.3} / {:+.3} m from its targets",
            l.stone,
            l.front_error_m,
            l.rear_error_m
        );
    }
    assert!(s.max_abs_torque_n_m.iter().all(|t| *t <= TAU_MAX));
    let ratio = s.max_abs_fx_over_fz.expect("MPC forces were evaluated");
    assert!(ratio <= MU + 1e-9, "{scenario}: |Fx/Fz| {ratio}");
    assert!(s.standing_still_at_end);
}

#[test]
fn case_i_random_distances_succeeds() {
    check_case("case1.toml");
}

#[test]
fn case_ii_unknown_heights_succeeds() {
    check_case("case2.toml");
}

#[test]
fn case_iii_unknown_payload_succeeds() {
    check_case("case3.toml");
}

/// Paper Fig. 10b/10c. With the MPC, both foot pairs land on the target stone: the front
/// feet within 1 cm of their target, the rear feet short (4.9 cm with the plant's old
/// friction anchor, 5.2 cm since its fix of 2026-12-22, 5.5 cm with the front foot's landing
/// lead and the rear landing's follow, 6.1 cm with the trunk impedance), 4.6 cm inside the
/// stone's rear edge (targets 0.107 m from the edges of the 0.58 m stone); asserted: on the
/// stone with the foot sphere clear of the edge.
/// With the joint PD and feed-forward alone the trunk keeps the box's 7.8° nose-up pitch through
/// the take-off and the rear feet come back down on the start stone, on the box, short of
/// the target stone by more than the 2 cm gap.
#[test]
fn the_box_experiment_lands_with_the_mpc_and_falls_short_without_it() {
    let on = run("experiment_box.toml", &[]);
    assert!(on.success, "MPC on: {:?}", on.failure);
    let l = &on.landings[0];
    assert!(
        l.front_error_m.abs() < BOX_FRONT_ERROR_M
            && l.rear_error_m > -(BOX_NEAR_EDGE_M - FOOT_ON_STONE_M),
        "MPC on: landed {:+.3} / {:+.3} m from the targets",
        l.front_error_m,
        l.rear_error_m
    );

    let off = run(
        "experiment_box.toml",
        &[("Tracker", "mpc_enabled", "false")],
    );
    assert!(!off.success);
    assert_eq!(off.stones_landed, 0);
    let reason = &off.failure.as_ref().expect("a failure").reason;
    assert!(
        reason.contains("missed stone 1: the rear foot came back down on stone 0"),
        "{reason}"
    );
    let rear = off
        .touchdowns
        .iter()
        .find(|t| t.foot == "rear")
        .expect("the rear feet came down");
    assert_eq!(rear.stone, 0);
    assert!(rear.error_m < -0.08, "rear {:+.3} m", rear.error_m);
}

/// Issue 11: the cases with what a real robot brings between its state and its motors. With
/// 1 ms and 2 ms of actuation latency on every motor command, and under a Jacobi-style
/// exchange (every FMU stepped every 1 ms, every input 1 ms old: FMPy's container FMU,
/// libcosim), each case lands every stone by the same rules as without. (Before the joint PD
/// moved into the motor drivers, 1 ms of latency made all three end in a collision after
/// 2-3 stones.)
#[test]
fn the_cases_succeed_with_actuation_latency_and_under_a_jacobi_exchange() {
    for case in ["case1", "case2", "case3"] {
        for variant in ["latency1", "latency2", "jacobi"] {
            check_case(&format!("latency/{case}_{variant}.toml"));
        }
    }
}

/// The box experiment with latency: the MPC still lands both foot pairs on the target stone.
#[test]
fn the_box_experiment_lands_with_actuation_latency() {
    for variant in ["latency1", "latency2"] {
        let s = run(&format!("latency/experiment_box_{variant}.toml"), &[]);
        assert!(s.success, "{variant}: {:?}", s.failure);
        let l = &s.landings[0];
        assert!(
            l.front_error_m.abs() < BOX_FRONT_ERROR_M
                && l.rear_error_m > -(BOX_NEAR_EDGE_M - FOOT_ON_STONE_M),
            "{variant}: landed {:+.3} / {:+.3} m from the targets",
            l.front_error_m,
            l.rear_error_m
        );
    }
}

/// How many stones a course may have is the bound FMUs' to say (their `stone[*]` arrays),
/// not a constant of the master or the task: a course of 40 jumps, beyond the 32 stones the
/// packaged A1Plant holds, is refused where its parameters are applied, naming the scenario
/// line, the course section and the first missing variable.
#[test]
fn a_course_beyond_the_plants_stone_arrays_is_refused_naming_the_variable() {
    let dir = tempfile::tempdir().expect("temp dir");
    let scenario = dir.path().join("long.toml");
    let system = workspace_root().join("scenarios/a1_jumping");
    let distances = vec!["0.7"; 40].join(", ");
    std::fs::write(
        &scenario,
        format!(
            "system = {:?}\nstop_time = 0.01\n\n[course]\ndistances = [{distances}]\n",
            system.display().to_string()
        ),
    )
    .expect("write the scenario");
    let overrides = Overrides {
        stop_time: None,
        replace: jumping_fmus(),
        set: vec![],
    };
    let loaded = load(&scenario, &overrides, orchestrator::TASKS);
    let options = RunOptions {
        output: dir.path().join("out"),
        real_time: None,
        fmu_logging: false,
    };
    let e = match loaded.map(|l| execute(&l, &options, &mut |_, _| {}).map(|_| ())) {
        Ok(Ok(())) => panic!("a 41-stone course was run"),
        Ok(Err(e)) => e.to_string(),
        Err(e) => e.to_string(),
    };
    assert!(e.contains("long.toml:4 (course)"), "{e}");
    assert!(e.contains("Plant.stone[32].x"), "{e}");
    assert!(!e.contains("stone[31].x"), "stones 0..=31 fit: {e}");
}

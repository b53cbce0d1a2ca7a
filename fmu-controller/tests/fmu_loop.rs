//! The packaged FMUs (`target/fmu/{A1Plant,A1JumpTracker,A1JumpMPC}.fmu`, made by
//! `cargo xtask fmus`; `$A1_FMU_DIR` overrides the folder) in closed loop through the
//! project's FMI importer, as a single-rate master runs them: all three stepped every 1 ms.
//! The MPC FMU keeps its own 30 Hz clock (with its default `resolve_on_event = false`, no
//! re-solve between samples).
//!
//! The loop must reproduce the in-process closed loop with the same timing
//! (`MpcTiming::MillisecondGrid`, no re-solve on touchdown) **bit for bit**: the FMI layer
//! (value references, lazy feedthrough evaluation, held outputs, sample clocks) adds nothing
//! to the controller. And Case I must succeed through it.

#[path = "closed_loop/mod.rs"]
mod closed_loop;

use std::collections::HashMap;
use std::path::PathBuf;

use closed_loop::{library, run, Course, MpcTiming, RunConfig};
use fmi_master::{Fmu, Instance};

fn fmu_path(name: &str) -> PathBuf {
    let dir = std::env::var_os("A1_FMU_DIR").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"),
        PathBuf::from,
    );
    let p = dir.join(format!("{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run `cargo xtask fmus` first",
        p.display()
    );
    p
}

/// An instance with its variables by name.
struct Slave {
    inst: Instance,
    vr: HashMap<String, u32>,
}

impl Slave {
    fn new(fmu: &Fmu, name: &str) -> Self {
        let vr = fmu
            .model_description()
            .model_variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let inst = fmu.instantiate(name, false, false).expect("instantiates");
        Self { inst, vr }
    }

    fn r(&self, name: &str) -> u32 {
        *self
            .vr
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    fn set_reals(&mut self, names: &[String], values: &[f64]) {
        let vrs: Vec<u32> = names.iter().map(|n| self.r(n)).collect();
        self.inst.set_real(&vrs, values).expect("set_real");
    }

    fn get_reals(&self, names: &[String]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| self.r(n)).collect();
        let mut v = vec![0.0; vrs.len()];
        self.inst.get_real(&vrs, &mut v).expect("get_real");
        v
    }

    fn set_real(&mut self, name: &str, v: f64) {
        self.set_reals(&[name.to_string()], &[v]);
    }

    fn set_int(&mut self, name: &str, v: i32) {
        let r = self.r(name);
        self.inst.set_integer(&[r], &[v]).expect("set_integer");
    }

    fn get_int(&self, name: &str) -> i32 {
        let mut v = [0];
        self.inst
            .get_integer(&[self.r(name)], &mut v)
            .expect("get_integer");
        v[0]
    }

    fn set_bool(&mut self, name: &str, v: bool) {
        let r = self.r(name);
        self.inst.set_boolean(&[r], &[v]).expect("set_boolean");
    }

    fn get_bool(&self, name: &str) -> bool {
        let mut v = [false];
        self.inst
            .get_boolean(&[self.r(name)], &mut v)
            .expect("get_boolean");
        v[0]
    }
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

struct FmuRun {
    /// `(stone, front error, rear error)` per landed stone, as the in-process harness counts.
    landings: Vec<(usize, f64, f64)>,
    final_q: [f64; 7],
    failure: Option<String>,
    mpc_solves: i32,
    /// When the tracker's `gait_low_friction` first read true (s).
    low_friction_from_s: Option<f64>,
}

/// What one millisecond of the loop observed.
struct Observation {
    contact: [bool; 2],
    stone: [i32; 2],
    foot_x: [f64; 2],
    base_x: f64,
    failed: bool,
    low_friction: bool,
}

/// The three FMUs wired as the SSD system wires them, stepped together every 1 ms.
struct Loop {
    plant: Slave,
    tracker: Slave,
    mpc: Slave,
    base: Vec<String>,
    forces: Vec<String>,
    gait_reals: Vec<String>,
    /// The motor commands: torques and the joint PD's setpoints and gains.
    commands: Vec<String>,
    /// The plant's motor torque estimates and the tracker's inputs they feed (slip detector).
    applied: Vec<String>,
    measured: Vec<String>,
    // The FMUs must outlive their instances.
    _fmus: [Fmu; 3],
}

impl Loop {
    /// The loop on `course`, its ground's friction coefficient `mu`.
    fn new(course: &Course, stop_time_s: f64, mu: f64) -> Self {
        let fmus = [
            Fmu::open(fmu_path("A1Plant")).expect("A1Plant"),
            Fmu::open(fmu_path("A1JumpTracker")).expect("A1JumpTracker"),
            Fmu::open(fmu_path("A1JumpMPC")).expect("A1JumpMPC"),
        ];
        let mut plant = Slave::new(&fmus[0], "Plant");
        let mut tracker = Slave::new(&fmus[1], "Tracker");
        let mut mpc = Slave::new(&fmus[2], "MPC");
        // Parameters: the plant gets the whole course, the tracker what the robot knows.
        let stones = course.stones();
        plant.set_int("stone_count", stones.len() as i32);
        tracker.set_int("stone_count", stones.len() as i32);
        for (i, s) in stones.iter().enumerate() {
            plant.set_real(&format!("stone[{i}].x"), s.x_start_m);
            plant.set_real(&format!("stone[{i}].length"), s.length_m);
            plant.set_real(&format!("stone[{i}].height"), s.top_z_m);
            tracker.set_real(&format!("stone[{i}].x"), s.x_start_m);
            tracker.set_real(&format!("stone[{i}].length"), s.length_m);
        }
        // Feet on their targets on stone 0 (the trunk origin midway between them).
        plant.set_bool("init_on_first_stone", false);
        plant.set_real("init_x", 0.0);
        plant.set_real("friction_mu", mu);
        for s in [&mut plant, &mut tracker, &mut mpc] {
            s.inst
                .setup_experiment(None, 0.0, Some(stop_time_s))
                .expect("setup");
            s.inst.enter_initialization_mode().expect("enter init");
            s.inst.exit_initialization_mode().expect("exit init");
        }
        Self {
            plant,
            tracker,
            mpc,
            base: names(&[
                "base_x",
                "base_z",
                "base_pitch",
                "base_vx",
                "base_vz",
                "base_pitch_rate",
                "q_front_hip",
                "q_front_knee",
                "q_rear_hip",
                "q_rear_knee",
                "dq_front_hip",
                "dq_front_knee",
                "dq_rear_hip",
                "dq_rear_knee",
            ]),
            forces: names(&[
                "f_front_x",
                "f_front_z",
                "f_rear_x",
                "f_rear_z",
                "f_ref_front_x",
                "f_ref_front_z",
                "f_ref_rear_x",
                "f_ref_rear_z",
            ]),
            gait_reals: names(&[
                "jump_distance",
                "gait_time",
                "gait_origin_x",
                "gait_origin_z",
            ]),
            commands: ["tau", "q_des", "dq_des", "kp", "kd"]
                .iter()
                .flat_map(|p| {
                    ["front_hip", "front_knee", "rear_hip", "rear_knee"].map(|j| format!("{p}_{j}"))
                })
                .collect(),
            applied: ["front_hip", "front_knee", "rear_hip", "rear_knee"]
                .map(|j| format!("tau_applied_{j}"))
                .to_vec(),
            measured: ["front_hip", "front_knee", "rear_hip", "rear_knee"]
                .map(|j| format!("tau_measured_{j}"))
                .to_vec(),
            _fmus: fmus,
        }
    }

    /// Exchanges the signals at `t` in the dependency order the modelDescriptions declare
    /// (Plant → Tracker schedule → MPC → Tracker torques → Plant), then steps all three
    /// over `h` unless `last`.
    fn step(&mut self, t: f64, h: f64, last: bool) -> Observation {
        let state = self.plant.get_reals(&self.base);
        let contact = [
            self.plant.get_bool("contact_front"),
            self.plant.get_bool("contact_rear"),
        ];
        let tracker = &mut self.tracker;
        tracker.set_reals(&self.base, &state);
        tracker.set_bool("contact_front", contact[0]);
        tracker.set_bool("contact_rear", contact[1]);
        let torques = self.plant.get_reals(&self.applied);
        tracker.set_reals(&self.measured, &torques);
        let gait = tracker.get_reals(&self.gait_reals);
        let kind = tracker.get_int("gait_kind");
        let seq = tracker.get_int("gait_seq");
        let hold = tracker.get_bool("gait_hold");
        let low_friction = tracker.get_bool("gait_low_friction");
        let mpc = &mut self.mpc;
        mpc.set_reals(&self.base, &state);
        mpc.set_bool("contact_front", contact[0]);
        mpc.set_bool("contact_rear", contact[1]);
        mpc.set_reals(&self.gait_reals, &gait);
        mpc.set_int("gait_kind", kind);
        mpc.set_int("gait_seq", seq);
        mpc.set_bool("gait_hold", hold);
        mpc.set_bool("gait_low_friction", low_friction);
        let f = mpc.get_reals(&self.forces);
        self.tracker.set_reals(&self.forces, &f);
        let cmd = self.tracker.get_reals(&self.commands);
        self.plant.set_reals(&self.commands, &cmd);
        let obs = Observation {
            contact,
            stone: [
                self.plant.get_int("stone_front"),
                self.plant.get_int("stone_rear"),
            ],
            foot_x: {
                let x = self
                    .plant
                    .get_reals(&names(&["foot_front_x", "foot_rear_x"]));
                [x[0], x[1]]
            },
            base_x: state[0],
            failed: self.plant.get_bool("collision") || self.plant.get_bool("fallen"),
            low_friction,
        };
        if !last {
            for s in [&mut self.plant, &mut self.tracker, &mut self.mpc] {
                s.inst.do_step(t, h, true).expect("doStep");
            }
        }
        obs
    }
}

/// Case I in process with the FMUs' timing (every 1 ms, the MPC FMU's default of no re-solve
/// between samples), on ground of friction `mu`.
fn in_process(mu: f64, stop_time_s: f64) -> closed_loop::RunResult {
    let mut cfg = RunConfig::case(1);
    cfg.ground_mu = mu;
    cfg.mpc_timing = MpcTiming::MillisecondGrid;
    cfg.resolve_on_touchdown = false;
    cfg.stop_time_s = stop_time_s;
    run(&cfg, &library())
}

/// `(stone, front error, rear error)` per landing, as [`FmuRun::landings`].
fn landings(r: &closed_loop::RunResult) -> Vec<(usize, f64, f64)> {
    r.landings
        .iter()
        .map(|l| (l.stone, l.front_error_m, l.rear_error_m))
        .collect()
}

fn run_fmus(course: &Course, stop_time_s: f64, mu: f64) -> FmuRun {
    let mut lp = Loop::new(course, stop_time_s, mu);
    let h = 1e-3;
    let steps = (stop_time_s / h).round() as u64;
    let mut out = FmuRun {
        landings: Vec::new(),
        final_q: [0.0; 7],
        failure: None,
        mpc_solves: 0,
        low_friction_from_s: None,
    };
    let (mut current, mut landed, mut errs) = (0usize, [false; 2], [f64::NAN; 2]);
    let mut prev_contact = [true, true];
    for i in 0..=steps {
        let t = i as f64 * h;
        let o = lp.step(t, h, i == steps);
        if o.low_friction && out.low_friction_from_s.is_none() {
            out.low_friction_from_s = Some(t);
        }
        // The in-process harness's landing bookkeeping.
        if o.failed {
            out.failure = Some(format!("collision or fall at t = {t:.3} s"));
            break;
        }
        for foot in 0..2 {
            if i == 0 || !o.contact[foot] || prev_contact[foot] {
                continue;
            }
            let Ok(st) = usize::try_from(o.stone[foot]) else {
                out.failure = Some(format!("foot {foot} off the stones at t = {t:.3} s"));
                break;
            };
            if st == current + 1 {
                landed[foot] = true;
                let target = if foot == 0 {
                    course.front_target(st)
                } else {
                    course.rear_target(st)
                };
                errs[foot] = o.foot_x[foot] - target;
            }
        }
        if landed == [true, true] {
            current += 1;
            out.landings.push((current, errs[0], errs[1]));
            landed = [false, false];
        }
        prev_contact = o.contact;
    }
    let q = lp.plant.get_reals(&names(&[
        "base_x",
        "base_z",
        "base_pitch",
        "q_front_hip",
        "q_front_knee",
        "q_rear_hip",
        "q_rear_knee",
    ]));
    out.final_q.copy_from_slice(&q);
    out.mpc_solves = lp.mpc.get_int("solve_count");
    out
}

#[test]
fn fmu_states_replay_the_closed_loop_bit_for_bit() {
    // Saved mid-jump (1.5 s: the second jump's stance), serialized and restored, the three
    // FMUs retrace the next half second exactly: schedule, MPC clock and plant included. On
    // ground of μ = 0.5, so that the slip detector has switched to the low-friction library
    // by then (its latch and the segment's library are part of the state).
    let course = Course::paper(false);
    let mut lp = Loop::new(&course, 3.0, 0.5);
    let h = 1e-3;
    let mut low_friction = false;
    for i in 0..1500u32 {
        low_friction = lp.step(f64::from(i) * h, h, false).low_friction;
    }
    assert!(low_friction, "switched before the state is saved");
    let mut saved = Vec::new();
    for s in [&mut lp.plant, &mut lp.tracker, &mut lp.mpc] {
        let st = s.inst.get_fmu_state().expect("get state");
        let bytes = s.inst.serialize_fmu_state(&st).expect("serialize");
        s.inst.free_fmu_state(st).expect("free");
        saved.push(bytes);
    }
    let trace = |lp: &mut Loop| -> Vec<u64> {
        (1500..2000u32)
            .map(|i| lp.step(f64::from(i) * h, h, false).base_x.to_bits())
            .collect()
    };
    let first = trace(&mut lp);
    for (s, bytes) in [&mut lp.plant, &mut lp.tracker, &mut lp.mpc]
        .into_iter()
        .zip(&saved)
    {
        let st = s.inst.deserialize_fmu_state(bytes).expect("deserialize");
        s.inst.set_fmu_state(&st).expect("set state");
        s.inst.free_fmu_state(st).expect("free");
    }
    assert_eq!(trace(&mut lp), first);
}

#[test]
fn the_fmus_reproduce_the_in_process_loop_bit_for_bit_and_jump_case_i() {
    let course = Course::paper(false);
    let stop = 9.0;
    let fmus = run_fmus(&course, stop, 0.8);
    assert_eq!(fmus.failure, None);

    let r = in_process(0.8, stop);
    assert!(r.success, "{:?}", r.failure);
    assert_eq!(fmus.landings, landings(&r));
    assert_eq!(fmus.final_q, r.final_q);
    // 30 Hz over 9 s: 271 samples, 0 included, and nothing else.
    assert_eq!(fmus.mpc_solves, 271, "{} solves", fmus.mpc_solves);
    assert_eq!(fmus.landings.len(), 10);
    for (stone, front, rear) in &fmus.landings {
        assert!(
            front.abs() < 0.067 && rear.abs() < 0.067,
            "stone {stone}: {front:+.3} / {rear:+.3} m"
        );
    }
}

#[test]
fn on_slippery_ground_the_fmus_switch_to_the_low_friction_library_as_the_in_process_loop_does() {
    // Case I on ground of μ = 0.5: a stance foot slides, the tracker switches its library
    // and tells the MPC (`gait_low_friction`), which plays the same one; the packaged FMUs
    // (both carrying resources/low_friction/) must do exactly what the in-process loop does.
    let course = Course::paper(false);
    let stop = 9.0;
    let mu = 0.5;
    let fmus = run_fmus(&course, stop, mu);
    let r = in_process(mu, stop);
    let switched = r.slip_at_s.expect("the in-process tracker switches");
    // The gait playing switches at the sample the detector fires.
    let from = fmus.low_friction_from_s.expect("the FMUs switch");
    assert_eq!(from, switched);
    assert_eq!(fmus.landings, landings(&r));
    if r.failure.is_none() {
        assert_eq!(fmus.final_q, r.final_q);
    }
}

//! The Rust half of the plant-vs-MuJoCo cost comparison (issue 15):
//! `tests/python/mujoco_side_by_side.py` runs this example as a subprocess and
//! MuJoCo in its own process, on the same planar A1.
//!
//! * `mujoco_side_by_side mjcf` prints the MJCF of the plant's own model: every
//!   mass, centre of mass and `I_yy` is read from the [`PlanarModel`] that
//!   [`Plant::new`] builds from `PlantConfig::default()` (so from `A1Params`,
//!   with the sagittal legs doubled and the hip motors merged into the trunk
//!   exactly as the plant does), the collision geometry from its `Geometry`,
//!   the ground from the default flat terrain, the friction coefficient from
//!   `ContactParams::DEFAULT`, the start poses from `initial_configuration`
//!   and the joint PD of the scenarios below. The two models cannot drift.
//! * `mujoco_side_by_side time [--rounds N]` times the plant: per scenario,
//!   `N` rounds of 1 s simulated (1000 communication steps of 1 ms, 10 internal
//!   steps each) from clones of the same start, in thread CPU time
//!   (`CLOCK_THREAD_CPUTIME_ID`), and prints one JSON object per scenario with
//!   the cost of every round in µs per simulated ms, plus the state after 1 s
//!   from an untimed run.
//! * `mujoco_side_by_side dynamics` prints, as JSON, the plant model's mass
//!   matrix `M(q)` and bias `h(q, q̇)` (`M q̈ + h = τ`) at a few states, for the
//!   script to compare with MuJoCo's `qM` and `qfrc_bias` on the generated MJCF.
//!
//! Scenarios (both simulators): `stand` — feet touching the ground at the
//! Menagerie `home` pose (hip 0.9, knee −1.8 rad), zero velocity, the motor-side
//! joint PD holding that pose; `drop5` — the same, released with the feet 5 cm
//! above the ground (≈ 0.1 s of flight, then the landing impact and settling).
//!
//! Build with `--release`; the numbers are meaningless otherwise.

use std::fmt::Write as _;

#[path = "../benches/common/cpu.rs"]
mod cpu;

use a1_model::{body, idx, PlanarModel, QVec, NQ};
use fmu_plant::{initial_configuration, InitialPose, MotorCommand, Plant, PlantConfig};

/// The standing pose the PD holds, per motor `[front hip, front knee, rear hip, rear knee]`.
const Q_DES: [f64; 4] = [0.9, -1.8, 0.9, -1.8];
/// Motor-side PD gains per motor (the joint PD of `benches/parts.rs`).
const KP_PER_MOTOR: f64 = 60.0;
/// Motor-side PD damping per motor (N m s/rad).
const KD_PER_MOTOR: f64 = 2.0;
/// Communication step of the plant (s).
const H_S: f64 = 1e-3;
/// Simulated time of one round (s).
const ROUND_S: f64 = 1.0;

/// The scenarios: name and foot clearance at release (m).
const SCENARIOS: [(&str, f64); 2] = [("stand", 0.0), ("drop5", 0.05)];

fn config(clearance_m: f64) -> PlantConfig {
    PlantConfig {
        initial: InitialPose {
            foot_clearance_m: clearance_m,
            ..InitialPose::default()
        },
        ..PlantConfig::default()
    }
}

fn command() -> MotorCommand {
    MotorCommand {
        q_des_rad: Q_DES,
        kp_n_m_per_rad: [KP_PER_MOTOR; 4],
        kd_n_m_s_per_rad: [KD_PER_MOTOR; 4],
        ..MotorCommand::default()
    }
}

fn fmt(v: f64) -> String {
    // Shortest representation that round-trips: the XML carries the exact f64.
    format!("{v:?}")
}

fn vec3(x: f64, y: f64, z: f64) -> String {
    format!("{} {} {}", fmt(x), fmt(y), fmt(z))
}

/// `<inertial>` of a planar body: mass, CoM `(x, 0, z)` and `I_yy` about the CoM.
/// `I_xx` and `I_zz` are set equal to `I_yy`: with only y rotations and x/z
/// translations they never enter the dynamics, and equal moments satisfy
/// MuJoCo's triangle inequality.
fn inertial(model: &PlanarModel, b: usize) -> String {
    let inertia = model.bodies[b].inertia;
    let c = inertia.com().expect("every moving body has mass");
    let i = inertia.iyy_com();
    format!(
        "<inertial pos=\"{}\" mass=\"{}\" diaginertia=\"{}\"/>",
        vec3(c.x, 0.0, c.y),
        fmt(inertia.m),
        vec3(i, i, i)
    )
}

fn qpos(q: &QVec) -> String {
    (0..NQ).map(|i| fmt(q[i])).collect::<Vec<_>>().join(" ")
}

fn mjcf() -> String {
    let cfg = PlantConfig::default();
    let plant = Plant::new(cfg).expect("default config is valid");
    let model = *plant.model();
    let g = model.geometry;
    let robot = cfg.params.robot;
    let stone = cfg.terrain.stones()[0];
    assert_eq!(cfg.terrain.stones().len(), 1, "flat ground is one stone");
    let floor = cfg.terrain.floor_z_m();
    let mu = cfg.contact.friction_coefficient;
    // The sagittal joint torque is twice the per-motor one (two motors per sagittal joint).
    let k = a1_model::actuation::planar_torque_from_motor(1.0);
    let tau_max = k * robot.motor_torque_limit_n_m;
    let (kp, kv) = (k * KP_PER_MOTOR, k * KD_PER_MOTOR);
    assert_eq!(model.armature, [0.0; NQ], "ideal drivetrain: no armature");
    assert_eq!(
        cfg.params.drivetrain,
        a1_model::Drivetrain::IDEAL,
        "ideal drivetrain: no damping or joint friction to transcribe"
    );

    let mut x = String::new();
    let w = &mut x;
    let _ = writeln!(
        w,
        "<!-- Generated by `cargo run --release -p fmu-plant --example mujoco_side_by_side -- mjcf`\n     \
         from the fmu-plant default configuration (A1Params::nominal(), flat ground). Do not edit:\n     \
         the planar A1 of the plant, for the MuJoCo cost comparison (tests/python/mujoco_side_by_side.py). -->"
    );
    let _ = writeln!(w, "<mujoco model=\"a1_planar\">");
    let _ = writeln!(w, "  <compiler angle=\"radian\" autolimits=\"true\"/>");
    let _ = writeln!(
        w,
        "  <!-- MuJoCo's usual setup: 1 ms step, implicitfast, Newton solver, pyramidal cone (defaults). -->"
    );
    let _ = writeln!(
        w,
        "  <option timestep=\"0.001\" integrator=\"implicitfast\" gravity=\"0 0 {}\"/>",
        fmt(-model.gravity_m_s2)
    );
    let _ = writeln!(w, "  <default>");
    let _ = writeln!(
        w,
        "    <!-- Robot geoms collide with the ground only (contype 1 / conaffinity 0). -->"
    );
    let _ = writeln!(
        w,
        "    <geom contype=\"1\" conaffinity=\"0\" condim=\"3\" friction=\"{} 0.005 0.0001\"/>",
        fmt(mu)
    );
    let _ = writeln!(w, "  </default>");
    let _ = writeln!(w, "  <worldbody>");
    // The stone: a box from x_start to x_end, from the floor up to its top.
    let _ = writeln!(
        w,
        "    <geom name=\"stone0\" type=\"box\" contype=\"0\" conaffinity=\"1\" pos=\"{}\" size=\"{}\"/>",
        vec3(
            stone.x_start_m + 0.5 * stone.length_m,
            0.0,
            0.5 * (stone.top_z_m + floor)
        ),
        vec3(0.5 * stone.length_m, 0.5, 0.5 * (stone.top_z_m - floor))
    );
    let _ = writeln!(w, "    <body name=\"trunk\">");
    let _ = writeln!(
        w,
        "      <joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>\n      \
         <joint name=\"z\" type=\"slide\" axis=\"0 0 1\"/>\n      \
         <joint name=\"pitch\" type=\"hinge\" axis=\"0 1 0\"/>"
    );
    let _ = writeln!(
        w,
        "      <!-- trunk shell + 2 front + 2 rear hip (abduction) motor bodies, as the plant merges them -->"
    );
    let _ = writeln!(w, "      {}", inertial(&model, body::TRUNK));
    let _ = writeln!(
        w,
        "      <geom name=\"trunk\" type=\"box\" size=\"{}\"/>",
        vec3(
            g.trunk_half_extents_m.x,
            0.097, // Menagerie trunk box half width; out of plane, only the ground sees it
            g.trunk_half_extents_m.y
        )
    );
    let legs = [
        ("front", body::FRONT_THIGH, body::FRONT_CALF, 0usize),
        ("rear", body::REAR_THIGH, body::REAR_CALF, 1usize),
    ];
    for (name, thigh, calf, l) in legs {
        let hip = g.hip_m[l];
        assert_eq!(
            model.bodies[thigh].placement, hip,
            "thigh joint on the trunk"
        );
        assert_eq!(
            model.bodies[calf].parent,
            Some(thigh),
            "calf hangs on its thigh"
        );
        let knee = model.bodies[calf].placement;
        let foot = g.foot_in_calf_m;
        let _ = writeln!(
            w,
            "      <body name=\"{name}_thigh\" pos=\"{}\">",
            vec3(hip.x, 0.0, hip.y)
        );
        let _ = writeln!(
            w,
            "        <joint name=\"{name}_hip\" type=\"hinge\" axis=\"0 1 0\" range=\"{} {}\"/>",
            fmt(robot.hip_range_rad[0]),
            fmt(robot.hip_range_rad[1])
        );
        let _ = writeln!(
            w,
            "        <!-- left + right thigh (one sagittal leg stands for both) -->"
        );
        let _ = writeln!(w, "        {}", inertial(&model, thigh));
        let _ = writeln!(
            w,
            "        <geom name=\"{name}_hip\" type=\"sphere\" size=\"{}\"/>",
            fmt(g.hip_radius_m)
        );
        let _ = writeln!(
            w,
            "        <body name=\"{name}_calf\" pos=\"{}\">",
            vec3(knee.x, 0.0, knee.y)
        );
        let _ = writeln!(
            w,
            "          <joint name=\"{name}_knee\" type=\"hinge\" axis=\"0 1 0\" range=\"{} {}\"/>",
            fmt(robot.knee_range_rad[0]),
            fmt(robot.knee_range_rad[1])
        );
        let _ = writeln!(w, "          {}", inertial(&model, calf));
        let _ = writeln!(
            w,
            "          <geom name=\"{name}_knee\" type=\"sphere\" size=\"{}\"/>",
            fmt(g.knee_radius_m)
        );
        let _ = writeln!(
            w,
            "          <geom name=\"{name}_foot\" type=\"sphere\" size=\"{}\" pos=\"{}\"/>",
            fmt(g.foot_radius_m),
            vec3(foot.x, 0.0, foot.y)
        );
        let _ = writeln!(w, "        </body>\n      </body>");
    }
    let _ = writeln!(w, "    </body>\n  </worldbody>");
    let _ = writeln!(
        w,
        "  <!-- Motor-side joint PD of the plant's MotorCommand: per sagittal joint twice the per-motor\n       \
         kp = {KP_PER_MOTOR}, kd = {KD_PER_MOTOR} and torque limit {} N m (two motors per joint). -->",
        fmt(robot.motor_torque_limit_n_m)
    );
    let _ = writeln!(w, "  <actuator>");
    for j in ["front_hip", "front_knee", "rear_hip", "rear_knee"] {
        let _ = writeln!(
            w,
            "    <position name=\"{j}\" joint=\"{j}\" kp=\"{}\" kv=\"{}\" forcerange=\"{} {}\"/>",
            fmt(kp),
            fmt(kv),
            fmt(-tau_max),
            fmt(tau_max)
        );
    }
    let _ = writeln!(w, "  </actuator>");
    let _ = writeln!(w, "  <keyframe>");
    let ctrl = Q_DES.map(fmt).join(" ");
    for (name, clearance) in SCENARIOS {
        let c = config(clearance);
        let q = initial_configuration(&model, &c.terrain, &c.initial).expect("valid pose");
        let _ = writeln!(
            w,
            "    <key name=\"{name}\" qpos=\"{}\" ctrl=\"{ctrl}\"/>",
            qpos(&q)
        );
    }
    let _ = writeln!(w, "  </keyframe>\n</mujoco>");
    x
}

fn time(rounds: usize) {
    let cmd = command();
    let steps = (ROUND_S / H_S).round() as usize;
    let sim_ms = ROUND_S * 1e3;
    for (name, clearance) in SCENARIOS {
        let start = Plant::new(config(clearance)).expect("valid config");
        // Untimed reference run: the state after 1 s and the lowest trunk height on the way.
        let mut p = start.clone();
        let mut z_min = f64::INFINITY;
        for _ in 0..steps {
            p.do_step_command(H_S, &cmd).expect("stable");
            z_min = z_min.min(p.state().q[idx::Z]);
        }
        let q = p.state().q;
        let o = p.outputs();
        let pen = p.last_substep().foot_penetration_m;
        // Warm-up round (caches, branch predictors), then the timed ones.
        let mut us_per_ms = Vec::with_capacity(rounds);
        for r in 0..=rounds {
            let mut p = start.clone();
            let t0 = cpu::thread_cpu();
            for _ in 0..steps {
                p.do_step_command(std::hint::black_box(H_S), std::hint::black_box(&cmd))
                    .expect("stable");
            }
            let dt = cpu::thread_cpu() - t0;
            std::hint::black_box(&p);
            if r > 0 {
                us_per_ms.push(dt.as_secs_f64() * 1e6 / sim_ms);
            }
        }
        let list = us_per_ms
            .iter()
            .map(|v| format!("{v:.4}"))
            .collect::<Vec<_>>()
            .join(",");
        println!(
            "{{\"sim\":\"plant\",\"scenario\":\"{name}\",\"step_ms\":{},\"internal_step_ms\":{},\
             \"round_s\":{ROUND_S},\"trunk_x_m\":{:.6},\"trunk_z_m\":{:.6},\"pitch_rad\":{:.6},\
             \"trunk_z_min_m\":{:.6},\"q\":[{}],\"foot_contact\":[{},{}],\
             \"foot_penetration_m\":[{:.7},{:.7}],\"us_per_ms\":[{list}]}}",
            H_S * 1e3,
            start.config().internal_step_s * 1e3,
            q[idx::X],
            q[idx::Z],
            q[idx::PITCH],
            z_min,
            (0..NQ)
                .map(|i| format!("{:.6}", q[i]))
                .collect::<Vec<_>>()
                .join(","),
            o.foot_contact[0],
            o.foot_contact[1],
            pen[0],
            pen[1],
        );
    }
}

/// `M(q)` and `h(q, q̇)` of the plant's model at a few states (the start pose at rest,
/// then arbitrary poses with velocities), one JSON object per line.
fn dynamics() {
    let plant = Plant::new(PlantConfig::default()).expect("default config is valid");
    let model = *plant.model();
    let q0 = plant.state().q;
    let states = [
        (q0, QVec::zeros()),
        (
            QVec::from([0.3, 0.28, 0.2, 0.5, -1.2, 1.1, -2.0]),
            QVec::from([0.4, -0.7, 1.3, -2.1, 3.0, 1.7, -0.9]),
        ),
        (
            QVec::from([-1.0, 0.4, -0.6, 2.0, -1.0, -0.5, -2.5]),
            QVec::from([-1.5, 2.0, -4.0, 6.0, -8.0, 5.0, 7.0]),
        ),
    ];
    let row = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:?}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    for (q, qd) in states {
        let (m, h) = model.mass_matrix_and_bias(&q, &qd);
        let rows = (0..NQ)
            .map(|i| format!("[{}]", row(&(0..NQ).map(|j| m[(i, j)]).collect::<Vec<_>>())))
            .collect::<Vec<_>>()
            .join(",");
        println!(
            "{{\"q\":[{}],\"qd\":[{}],\"M\":[{rows}],\"h\":[{}]}}",
            row(q.as_slice()),
            row(qd.as_slice()),
            row(h.as_slice())
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("mjcf") => print!("{}", mjcf()),
        Some("dynamics") => dynamics(),
        Some("time") => {
            let mut rounds = 50;
            let mut it = args[1..].iter();
            while let Some(a) = it.next() {
                match a.as_str() {
                    "--rounds" => {
                        rounds = it
                            .next()
                            .and_then(|v| v.parse().ok())
                            .filter(|&n: &usize| n > 0)
                            .expect("--rounds takes a positive integer");
                    }
                    other => panic!("unknown argument {other}"),
                }
            }
            time(rounds);
        }
        _ => {
            eprintln!("usage: mujoco_side_by_side (mjcf | dynamics | time [--rounds N])");
            std::process::exit(2);
        }
    }
}

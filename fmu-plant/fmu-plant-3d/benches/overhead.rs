//! What the FMU costs over bare MuJoCo: CPU µs per simulated millisecond of
//! (a) a bare loop on the same compiled model (`mj_step` × 2 per ms, `ctrl` from the same
//!     motor PD), and
//! (b) the FMU through its C functions: `fmi2DoStep` alone, and a master's whole millisecond
//!     (one fmi2SetReal of the 60 per-motor inputs, fmi2DoStep, one fmi2GetReal of every Real
//!     output and the Boolean and Integer outputs),
//! interleaved in blocks on the same trajectory (both sides stay bit-identical), on a standing
//! robot and on a 2 s stand–crouch–hop–land sequence. Prints median and p99 per millisecond.
//!
//! ```text
//! cargo bench -p fmu-plant-3d --bench overhead
//! ```

#[path = "../tests/common/mod.rs"]
mod common;

use std::time::Instant;

use common::{hold, rich_command, var, Fmu};
use fmi2::abi::{fmi2Boolean, fmi2OK};
use fmi2::vars::{Causality, VarType};
use fmu_plant_3d::fmu::VARIABLES;
use fmu_plant_3d::motors::{MENAGERIE_JOINT_NAMES, MOTOR_NAMES, MOTOR_TORQUE_LIMIT_N_M};
use fmu_plant_3d::{menagerie_a1_xml, MotorCommand, Plant3d, Plant3dConfig, MOTORS};
use mujoco_rs::prelude::{MjData, MjModel, MjtObjBase};

const H: f64 = 1e-3;
/// Simulated milliseconds per block of one side before switching to the other.
const BLOCK: usize = 50;

/// The bare loop: the model, its data, the joint addresses.
struct Bare<'m> {
    data: MjData<&'m MjModel>,
    qadr: [usize; MOTORS],
    dadr: [usize; MOTORS],
    act: [usize; MOTORS],
}

impl<'m> Bare<'m> {
    fn new(model: &'m MjModel, qpos0: &[f64]) -> Self {
        let mut qadr = [0; MOTORS];
        let mut dadr = [0; MOTORS];
        let mut act = [0; MOTORS];
        for (m, name) in MENAGERIE_JOINT_NAMES.iter().enumerate() {
            let j = model
                .name_to_id(MjtObjBase::mjOBJ_JOINT, name)
                .unwrap_or_else(|| panic!("no joint {name}"));
            qadr[m] = model.jnt_qposadr()[j] as usize;
            dadr[m] = model.jnt_dofadr()[j] as usize;
            act[m] = model
                .actuator_trnid()
                .iter()
                .position(|t| t[0] as usize == j)
                .unwrap_or_else(|| panic!("no actuator on {name}"));
        }
        let mut b = Self {
            data: MjData::new(model),
            qadr,
            dadr,
            act,
        };
        b.reset(qpos0);
        b
    }

    fn reset(&mut self, qpos0: &[f64]) {
        self.data.reset();
        self.data.qpos_mut().copy_from_slice(qpos0);
        self.data.forward();
    }

    fn millisecond(&mut self, cmd: &[MotorCommand; MOTORS]) {
        for _ in 0..2 {
            let mut tau = [0.0; MOTORS];
            {
                let (q, dq) = (self.data.qpos(), self.data.qvel());
                for m in 0..MOTORS {
                    tau[m] = cmd[m].saturated_torque_n_m(
                        q[self.qadr[m]],
                        dq[self.dadr[m]],
                        MOTOR_TORQUE_LIMIT_N_M,
                    );
                }
            }
            let ctrl = self.data.ctrl_mut();
            for m in 0..MOTORS {
                ctrl[self.act[m]] = tau[m];
            }
            self.data.step();
        }
    }
}

/// The FMU side: the instance, its initial state and the value references a master uses.
struct Side {
    fmu: Fmu,
    initial: fmi2::abi::fmi2FMUstate,
    inputs: Vec<u32>,
    reals: Vec<u32>,
    booleans: Vec<u32>,
    integers: Vec<u32>,
}

impl Side {
    fn new() -> Self {
        let fmu = Fmu::initialized("bench", &[("per_motor_command", 1.0)]);
        let initial = fmu.get_state();
        let inputs = MOTOR_NAMES
            .iter()
            .flat_map(|m| {
                ["tau", "q_des", "dq_des", "kp", "kd"].map(|p| var(&format!("{p}_{m}")).0)
            })
            .collect();
        let of = |t: VarType| {
            VARIABLES
                .iter()
                .filter(|v| v.causality == Causality::Output && v.var_type == t)
                .map(|v| v.vr)
                .collect::<Vec<_>>()
        };
        Self {
            fmu,
            initial,
            inputs,
            reals: of(VarType::Real),
            booleans: of(VarType::Boolean),
            integers: of(VarType::Integer),
        }
    }

    fn set_command(&self, cmd: &[MotorCommand; MOTORS]) {
        let values: Vec<f64> = cmd
            .iter()
            .flat_map(|c| {
                [
                    c.tau_n_m,
                    c.q_des_rad,
                    c.dq_des_rad_s,
                    c.kp_n_m_per_rad,
                    c.kd_n_m_s_per_rad,
                ]
            })
            .collect();
        // SAFETY: FFI edge: arrays of the same length, a valid component.
        let s = unsafe {
            fmu_plant_3d::fmu::fmi2SetReal(
                self.fmu.c,
                self.inputs.as_ptr(),
                self.inputs.len(),
                values.as_ptr(),
            )
        };
        assert_eq!(s, fmi2OK);
    }

    fn get_outputs(&self, reals: &mut [f64], flags: &mut [fmi2Boolean], ints: &mut [i32]) {
        // SAFETY: FFI edge: each value array is as long as its reference array.
        unsafe {
            let c = self.fmu.c;
            let r = &self.reals;
            assert_eq!(
                fmu_plant_3d::fmu::fmi2GetReal(c, r.as_ptr(), r.len(), reals.as_mut_ptr()),
                fmi2OK
            );
            let b = &self.booleans;
            assert_eq!(
                fmu_plant_3d::fmu::fmi2GetBoolean(c, b.as_ptr(), b.len(), flags.as_mut_ptr()),
                fmi2OK
            );
            let i = &self.integers;
            assert_eq!(
                fmu_plant_3d::fmu::fmi2GetInteger(c, i.as_ptr(), i.len(), ints.as_mut_ptr()),
                fmi2OK
            );
        }
    }
}

#[derive(Default)]
struct Samples {
    bare: Vec<f64>,
    step: Vec<f64>,
    master: Vec<f64>,
}

fn percentile(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    let i = ((v.len() as f64 - 1.0) * p).round() as usize;
    v[i.min(v.len() - 1)]
}

/// Runs `cycles` × `len` ms of `command` on all three sides, interleaved in blocks.
fn run(name: &str, len: usize, cycles: usize, command: &dyn Fn(f64) -> [MotorCommand; MOTORS]) {
    let plant = Plant3d::new(Plant3dConfig::default(), menagerie_a1_xml()).expect("plant");
    let model = plant.model();
    let side = Side::new();
    let qpos0 = plant.data().qpos().to_vec();
    let mut bare = Bare::new(model, &qpos0);
    let mut s = Samples::default();
    let mut reals = vec![0.0; side.reals.len()];
    let mut flags = vec![0; side.booleans.len()];
    let mut ints = vec![0; side.integers.len()];
    for _ in 0..cycles {
        bare.reset(&qpos0);
        assert_eq!(side.fmu.set_state(side.initial), fmi2OK);
        for block in 0..len.div_ceil(BLOCK) {
            let ks = block * BLOCK..((block + 1) * BLOCK).min(len);
            for k in ks.clone() {
                let cmd = command(k as f64 * H);
                let t0 = Instant::now();
                bare.millisecond(&cmd);
                s.bare.push(t0.elapsed().as_secs_f64() * 1e6);
            }
            for (i, k) in ks.enumerate() {
                let t = k as f64 * H;
                let cmd = command(t);
                // Alternate the two FMU measurements millisecond by millisecond.
                if i % 2 == 0 {
                    side.set_command(&cmd);
                    let t0 = Instant::now();
                    assert_eq!(side.fmu.step(t, H), fmi2OK);
                    s.step.push(t0.elapsed().as_secs_f64() * 1e6);
                    side.get_outputs(&mut reals, &mut flags, &mut ints);
                } else {
                    let t0 = Instant::now();
                    side.set_command(&cmd);
                    assert_eq!(side.fmu.step(t, H), fmi2OK);
                    side.get_outputs(&mut reals, &mut flags, &mut ints);
                    s.master.push(t0.elapsed().as_secs_f64() * 1e6);
                }
            }
        }
        // Both sides ran the same trajectory.
        assert_eq!(
            bare.data.qpos()[2].to_bits(),
            side.fmu.get("base_z").to_bits(),
            "{name}: the bare loop and the FMU diverged"
        );
    }
    let row = |label: &str, v: &mut Vec<f64>, base: f64| {
        let med = percentile(v, 0.5);
        let p99 = percentile(v, 0.99);
        let over = 100.0 * (med / base - 1.0);
        println!("{name:<10} {label:<36} {med:>8.2} {p99:>8.2} {over:>+9.1} %");
        med
    };
    let base = percentile(&mut s.bare, 0.5);
    row("(a) bare mj_step loop", &mut s.bare, base);
    row("(b) fmi2DoStep", &mut s.step, base);
    row("(b) set inputs + fmi2DoStep + get all", &mut s.master, base);
}

fn main() {
    // `cargo bench` passes `--bench`; a test run (`cargo test --benches`) does one short pass.
    let quick = !std::env::args().any(|a| a == "--bench");
    let cycles = if quick { 1 } else { 10 };
    println!(
        "{:<10} {:<36} {:>8} {:>8} {:>10}",
        "scenario", "µs per simulated ms", "median", "p99", "vs bare"
    );
    let stand = hold(60.0, 2.0);
    run("standing", 2000, cycles, &|_| stand);
    run("hopping", 2000, cycles, &rich_command);
}

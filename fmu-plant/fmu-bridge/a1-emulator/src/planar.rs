//! The planar physics: the packaged A1Plant FMU through the project's importer (so the
//! emulated physics is exactly the validated FMU), with the plant's seeded white noise on the
//! encoders and the gyroscope, and the emulator's accelerometer (the mean specific force over
//! each millisecond, from the trunk's velocity change, as an oversampling IMU reports it).

use std::collections::HashMap;
use std::path::Path;

use anyhow::{bail, Context, Result};
use fmi_master::{Fmu, Instance, Literal};
use fmu_bridge::mapping::planar_command;
use fmu_bridge::robot::{low_state, Sensed, SensorErrors};
use fmu_bridge::wire::{LowCmd, LowState};
use model_description::{Causality, VarType};

use crate::physics::{normal, Physics};

/// Sensor noise the hosted plant adds itself (its `*_noise_std` parameters).
#[derive(Clone, Copy, Debug)]
pub(crate) struct PlantNoise {
    /// Encoder noise (rad).
    pub joint_rad: f64,
    /// Joint rate noise (rad/s).
    pub joint_rate_rad_s: f64,
    /// Gyroscope noise (rad/s).
    pub gyro_rad_s: f64,
    /// The plant's `noise_seed`.
    pub seed: i64,
}

/// The hosted A1Plant, by variable name.
pub(crate) struct Plant {
    inst: Instance,
    vars: HashMap<String, (u32, VarType)>,
    reals: Vec<(String, u32)>,
    ints: Vec<(String, u32)>,
    bools: Vec<(String, u32)>,
    cmd_vrs: [[u32; 4]; 5],
    /// The command the next step applies.
    inputs: [[f64; 4]; 5],
    /// The accelerometer's noise (m/s²), drawn from the emulator's stream.
    acc_noise_m_s2: f64,
    /// Trunk velocity `(x, z)` at the previous report (m/s).
    v_prev: [f64; 2],
    fmu_path: String,
    /// Last: the instance above must be dropped before its FMU's library.
    _fmu: Fmu,
}

const JOINTS: [&str; 4] = ["front_hip", "front_knee", "rear_hip", "rear_knee"];

impl Plant {
    /// Opens `fmu`, sets the scenario's Plant `parameters` and the plant's `noise`, and leaves
    /// it initialized; the accelerometer's noise is `acc_noise_m_s2`.
    pub(crate) fn new(
        fmu: &Path,
        parameters: &[(String, Literal)],
        noise: PlantNoise,
        acc_noise_m_s2: f64,
        damping_kd: f64,
    ) -> Result<Plant> {
        let mut plant = Self::open(fmu, acc_noise_m_s2, damping_kd)?;
        plant.inst.setup_experiment(None, 0.0, None)?;
        plant.inst.enter_initialization_mode()?;
        for (name, value) in parameters {
            plant.set(name, value)?;
        }
        for (name, v) in [
            ("joint_noise_std", Literal::Float(noise.joint_rad)),
            (
                "joint_rate_noise_std",
                Literal::Float(noise.joint_rate_rad_s),
            ),
            ("imu_gyro_noise_std", Literal::Float(noise.gyro_rad_s)),
            // The accelerometer is the emulator's own (see `low_state`).
            ("imu_acc_noise_std", Literal::Float(0.0)),
            ("noise_seed", Literal::Int(noise.seed)),
        ] {
            plant.set(name, &v)?;
        }
        plant.inst.exit_initialization_mode()?;
        Ok(plant)
    }

    fn open(fmu: &Path, acc_noise_m_s2: f64, damping_kd: f64) -> Result<Plant> {
        let f = Fmu::open(fmu).with_context(|| format!("opening {}", fmu.display()))?;
        let md = f.model_description();
        let mut vars = HashMap::new();
        let (mut reals, mut ints, mut bools) = (Vec::new(), Vec::new(), Vec::new());
        for v in &md.model_variables {
            vars.insert(v.name.clone(), (v.value_reference, v.var_type));
            // The truth log has every output and every input (the commands the plant got).
            if matches!(v.causality, Causality::Output | Causality::Input) {
                let e = (v.name.clone(), v.value_reference);
                match v.var_type {
                    VarType::Real => reals.push(e),
                    VarType::Integer | VarType::Enumeration => ints.push(e),
                    VarType::Boolean => bools.push(e),
                    VarType::String => {}
                }
            }
        }
        let vr = |n: &str| -> Result<u32> {
            vars.get(n)
                .map(|x: &(u32, VarType)| x.0)
                .with_context(|| format!("{} has no variable {n}", fmu.display()))
        };
        let mut cmd_vrs = [[0; 4]; 5];
        for (f_i, field) in ["tau", "q_des", "dq_des", "kp", "kd"].iter().enumerate() {
            for (j, joint) in JOINTS.iter().enumerate() {
                cmd_vrs[f_i][j] = vr(&format!("{field}_{joint}"))?;
            }
        }
        let inst = f.instantiate("emulated A1", false, false)?;
        Ok(Plant {
            inst,
            vars,
            reals,
            ints,
            bools,
            cmd_vrs,
            inputs: damping(damping_kd),
            acc_noise_m_s2,
            v_prev: [0.0; 2],
            fmu_path: fmu.display().to_string(),
            _fmu: f,
        })
    }

    fn set(&mut self, name: &str, value: &Literal) -> Result<()> {
        let (vr, ty) = *self
            .vars
            .get(name)
            .with_context(|| format!("the plant has no parameter {name}"))?;
        let text = value.to_string();
        match (ty, value) {
            (VarType::Real, Literal::Float(v)) => self.inst.set_real(&[vr], &[*v])?,
            (VarType::Real, Literal::Int(v)) => self.inst.set_real(&[vr], &[*v as f64])?,
            (VarType::Integer, Literal::Int(v)) => self
                .inst
                .set_integer(&[vr], &[i32::try_from(*v).context("integer out of range")?])?,
            (VarType::Boolean, Literal::Bool(v)) => self.inst.set_boolean(&[vr], &[*v])?,
            (VarType::Real, Literal::Text(t)) => self.inst.set_real(
                &[vr],
                &[t.parse().with_context(|| format!("{name} = {t}"))?],
            )?,
            _ => bail!("cannot set {name} ({ty:?}) to {text}"),
        }
        Ok(())
    }

    fn real(&self, name: &str) -> Result<f64> {
        let (vr, _) = *self
            .vars
            .get(name)
            .with_context(|| format!("the plant FMU has no variable {name}"))?;
        let mut v = [0.0];
        self.inst.get_real(&[vr], &mut v)?;
        Ok(v[0])
    }

    fn sensed(&self) -> Result<Sensed> {
        let r = |n: &str| self.real(n);
        let j = |p: &str| -> Result<[f64; 4]> {
            Ok([
                r(&format!("{p}_front_hip"))?,
                r(&format!("{p}_front_knee"))?,
                r(&format!("{p}_rear_hip"))?,
                r(&format!("{p}_rear_knee"))?,
            ])
        };
        Ok(Sensed {
            pitch_rad: r("imu_pitch")?,
            pitch_rate_rad_s: r("imu_pitch_rate")?,
            accel_body_m_s2: [r("imu_acc_x")?, r("imu_acc_z")?],
            q_rad: j("q")?,
            dq_rad_s: j("dq")?,
            tau_n_m: j("tau_applied")?,
            foot_force_n: [
                [r("force_front_x")?, r("force_front_z")?],
                [r("force_rear_x")?, r("force_rear_z")?],
            ],
        })
    }

    fn apply(&mut self, c: &[[f64; 4]; 5]) -> Result<()> {
        for (f, row) in c.iter().enumerate() {
            self.inst.set_real(&self.cmd_vrs[f], row)?;
        }
        Ok(())
    }

    fn write_row(&self, out: &mut String) -> Result<()> {
        use std::fmt::Write as _;
        for (_, vr) in &self.reals {
            let mut v = [0.0];
            self.inst.get_real(&[*vr], &mut v)?;
            let _ = write!(out, ",{}", v[0]);
        }
        for (_, vr) in &self.ints {
            let mut v = [0];
            self.inst.get_integer(&[*vr], &mut v)?;
            let _ = write!(out, ",{}", v[0]);
        }
        for (_, vr) in &self.bools {
            let mut v = [false];
            self.inst.get_boolean(&[*vr], &mut v)?;
            let _ = write!(out, ",{}", u8::from(v[0]));
        }
        Ok(())
    }
}

/// Commands from the wire to the plant's inputs: the planar command, with damping (or a
/// zero gain) meaning no position loop.
fn plant_inputs(cmd: &LowCmd) -> [[f64; 4]; 5] {
    let p = planar_command(&cmd.motor);
    let mut q_des = p.q_des_rad;
    let mut dq_des = p.dq_des_rad_s;
    for k in 0..4 {
        // PosStopF / VelStopF, or any setpoint under a zero gain, is "no loop".
        if p.kp_n_m_per_rad[k] == 0.0 || q_des[k].abs() > 1e3 {
            q_des[k] = 0.0;
        }
        if p.kd_n_m_s_per_rad[k] == 0.0 || dq_des[k].abs() > 1e3 {
            dq_des[k] = 0.0;
        }
    }
    [
        p.tau_n_m,
        q_des,
        dq_des,
        p.kp_n_m_per_rad.map(|v| v.max(0.0)),
        p.kd_n_m_s_per_rad.map(|v| v.max(0.0)),
    ]
}

fn damping(kd: f64) -> [[f64; 4]; 5] {
    [[0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4], [kd; 4]]
}

impl Physics for Plant {
    fn describe(&self) -> String {
        format!("{} (planar physics)", self.fmu_path)
    }

    fn columns(&self) -> Vec<String> {
        // The truth log has every output and every input (the commands the plant got).
        self.reals
            .iter()
            .chain(&self.ints)
            .chain(&self.bools)
            .map(|(n, _)| n.clone())
            .collect()
    }

    fn command(&mut self, cmd: &LowCmd) {
        self.inputs = plant_inputs(cmd);
    }

    fn damp(&mut self, kd_n_m_s_per_rad: f64) {
        self.inputs = damping(kd_n_m_s_per_rad);
    }

    fn step(&mut self, t_s: f64, h_s: f64) -> Result<()> {
        let inputs = self.inputs;
        self.apply(&inputs)?;
        self.inst.do_step(t_s, h_s, true)?;
        Ok(())
    }

    fn low_state(
        &mut self,
        errors: &SensorErrors,
        stepping: bool,
        unit: &mut dyn FnMut() -> f64,
        tick_us: u32,
        echo: u32,
    ) -> Result<LowState> {
        let mut s = self.sensed()?;
        // The accelerometer as an IMU with internal oversampling reports it: the mean specific
        // force over the millisecond, from the change of the trunk velocity, plus noise. (The
        // plant's imu_acc_* is now also a 1 ms mean, of each internal step's value in its own
        // trunk frame; the emulator keeps this form, with which the bridge was measured. A
        // single 0.1 ms sample would catch a touchdown's contact spike, which a 1 kHz
        // integration turns into a velocity jump.)
        let v_now = [self.real("base_vx")?, self.real("base_vz")?];
        if stepping {
            let g = a1_model::A1Params::nominal().gravity_m_s2;
            let f = [
                (v_now[0] - self.v_prev[0]) / 1e-3,
                (v_now[1] - self.v_prev[1]) / 1e-3 + g,
            ];
            let (sn, c) = s.pitch_rad.sin_cos();
            s.accel_body_m_s2 = [
                c * f[0] - sn * f[1] + self.acc_noise_m_s2 * normal(unit),
                sn * f[0] + c * f[1] + self.acc_noise_m_s2 * normal(unit),
            ];
        }
        self.v_prev = v_now;
        Ok(low_state(&s, errors, tick_us, echo))
    }

    fn row(&self, out: &mut String) -> Result<()> {
        self.write_row(out)
    }
}

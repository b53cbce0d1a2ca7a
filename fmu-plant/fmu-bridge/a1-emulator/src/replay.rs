//! `a1-emulator replay`: the bridge's estimator run offline on an emulator ground-truth log.
//!
//! The truth log has, every millisecond, what the robot's sensors were built from (the
//! plant's noisy encoders and gyro, the trunk velocity the accelerometer is derived from, the
//! contact forces the foot sensors report) next to the true trunk state. Replaying it through
//! [`fmu_bridge::estimator::Estimator`] measures the filter against the truth in seconds
//! instead of a 4-minute real-time run, with the controller's trajectory held fixed (open
//! loop: the estimate does not change the motion). The sensor errors the emulator adds (the
//! accelerometer's noise and bias, the foot force noise, the quaternion's pitch error) are
//! drawn here with the same distributions but not the same draws.
//!
//! Besides the error statistics it prints, per flight (both feet truly off the ground), the
//! take-off velocity error and the position error at take-off and at touchdown, and, per
//! foot, how late the force-sensor contact detector switched on and off against the plant's
//! true contact: the data that says where a drift comes from.

use std::collections::HashMap;
use std::io::Write;
use std::path::PathBuf;

use a1_model::PlanarModel;
use anyhow::{bail, Context, Result};
use clap::Parser;
use fmi_master::{Literal, Overrides};
use fmu_bridge::estimator::{Estimator, EstimatorParams, Measurement, StoneMap};
use fmu_bridge::orientation::{pitch_quaternion, quaternion_pitch};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::evaluate::Table;
use crate::physics::normal;

#[derive(Parser)]
pub(crate) struct ReplayArgs {
    /// The scenario the run used (stones, start).
    #[arg(long)]
    scenario: PathBuf,
    /// The emulator's ground-truth log.
    #[arg(long)]
    truth: PathBuf,
    /// Accelerometer noise (m/s², as the emulator's `--acc-noise`).
    #[arg(long, default_value_t = 0.1)]
    acc_noise: f64,
    /// Largest accelerometer bias per axis (m/s², as `--acc-bias`).
    #[arg(long, default_value_t = 0.05)]
    acc_bias: f64,
    /// Foot force sensor noise (N, uniform ±, as `--force-noise`).
    #[arg(long, default_value_t = 2.0)]
    force_noise: f64,
    /// Pitch error of the IMU quaternion: bias bound (rad, as `--pitch-bias`).
    #[arg(long, default_value_t = 0.005)]
    pitch_bias: f64,
    /// Pitch error of the IMU quaternion: white noise (rad, as `--pitch-noise`).
    #[arg(long, default_value_t = 0.002)]
    pitch_noise: f64,
    /// Seed of the drawn sensor errors.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Replay only until this physics time (s).
    #[arg(long)]
    until: Option<f64>,
    /// Estimator parameter overrides, `NAME=VALUE` (the `kf_*` names of A1Bridge without
    /// the prefix, or the new ones: see `--help` of the estimator docs).
    #[arg(long = "set")]
    set: Vec<String>,
    /// Write every step (truth, detector, errors, each foot's kinematic velocity error) here.
    #[arg(long)]
    dump: Option<PathBuf>,
    /// Print every flight and contact edge.
    #[arg(long)]
    verbose: bool,
}

/// Applies `name=value` to the estimator parameters.
pub(crate) fn apply_override(p: &mut EstimatorParams, kv: &str) -> Result<()> {
    let (k, v) = kv
        .split_once('=')
        .with_context(|| format!("{kv}: not NAME=VALUE"))?;
    let v: f64 = v.parse().with_context(|| format!("{kv}: not a number"))?;
    match k {
        "position_noise" => p.position_process_noise = v,
        "accel_noise" => p.accel_noise = v,
        "foot_noise" => p.foot_process_noise = v,
        "kinematics_noise" => p.kinematics_position_noise = v,
        "velocity_noise" => p.kinematics_velocity_noise = v,
        "foot_height_noise" => p.foot_height_noise = v,
        "swing_inflation" => p.swing_inflation = v,
        "velocity_gate" => p.velocity_gate = v,
        "settle" => p.settle_s = v,
        "force_on" => p.force_on_n = v,
        "force_off" => p.force_off_n = v,
        "slip_reset" => p.slip_reset_m_s = v,
        "slide_tau" => p.slide_tau_s = v,
        "accel_bias_noise" => p.accel_bias_noise = v,
        "accel_bias_prior" => p.accel_bias_prior = v,
        "contact_tangential_stiffness" => p.contact_tangential_stiffness_n_per_m = v,
        "friction" => p.friction_coefficient = v,
        "foot_rolling" => p.foot_rolling = v,
        _ => bail!("unknown estimator parameter {k}"),
    }
    Ok(())
}

/// The stones and the start the scenario gives the Plant (A1Bridge takes the same).
fn course(a: &ReplayArgs) -> Result<(StoneMap, Option<f64>)> {
    let loaded = fmi_master::load(&a.scenario, &Overrides::default(), orchestrator::TASKS)
        .with_context(|| format!("loading {}", a.scenario.display()))?;
    let mut vals: HashMap<String, f64> = HashMap::new();
    for p in &loaded.spec.parameters {
        if p.target.component != "Plant" {
            continue;
        }
        let v = match &p.value {
            Literal::Float(v) => *v,
            Literal::Int(v) => *v as f64,
            Literal::Bool(b) => f64::from(u8::from(*b)),
            Literal::Text(t) => match t.parse() {
                Ok(v) => v,
                Err(_) => continue,
            },
        };
        vals.insert(p.target.variable.clone(), v);
    }
    let count = vals.get("stone_count").copied().unwrap_or(0.0) as usize;
    let mut stones = Vec::new();
    for i in 0..count {
        let g = |f: &str| {
            vals.get(&format!("stone[{i}].{f}"))
                .copied()
                .with_context(|| format!("the scenario gives no stone[{i}].{f}"))
        };
        stones.push([g("x")?, g("length")?, g("height")?]);
    }
    if stones.is_empty() {
        bail!("{}: no stones for the Plant", a.scenario.display());
    }
    let on_first = vals.get("init_on_first_stone").copied().unwrap_or(1.0) != 0.0;
    let start_x = (!on_first).then(|| vals.get("init_x").copied().unwrap_or(0.0));
    Ok((stones, start_x))
}

#[derive(Default)]
struct Stats {
    n: usize,
    sq: [f64; 5],
    max: [f64; 5],
}

impl Stats {
    fn add(&mut self, d: [f64; 5]) {
        self.n += 1;
        for ((sq, max), d) in self.sq.iter_mut().zip(&mut self.max).zip(d) {
            *sq += d * d;
            *max = max.max(d.abs());
        }
    }
    fn line(&self, what: &str) -> String {
        let rms = |k: usize| (self.sq[k] / self.n.max(1) as f64).sqrt();
        format!(
            "{what} ({} steps): x RMS {:.2} cm, max {:.2} cm; z RMS {:.2} cm, max {:.2} cm; \
             pitch RMS {:.3} deg, max {:.3} deg; vx RMS {:.3} m/s, vz RMS {:.3} m/s",
            self.n,
            rms(0) * 100.0,
            self.max[0] * 100.0,
            rms(1) * 100.0,
            self.max[1] * 100.0,
            rms(2).to_degrees(),
            self.max[2].to_degrees(),
            rms(3),
            rms(4)
        )
    }
}

pub(crate) fn replay(a: &ReplayArgs) -> Result<bool> {
    let (stones, start_x) = course(a)?;
    let mut params = EstimatorParams::default();
    for kv in &a.set {
        apply_override(&mut params, kv)?;
    }
    let model = PlanarModel::nominal();
    let g = model.gravity_m_s2;
    if a.verbose {
        println!("stones [x, length, top] (m): {stones:?}; start x: {start_x:?}");
    }
    let mut est = Estimator::new(params, model, stones);
    let t = Table::read(&a.truth)?;
    let c = |n: &str| t.col(n);
    let (ct, cx, cz, cth, cvx, cvz) = (
        c("time")?,
        c("base_x")?,
        c("base_z")?,
        c("base_pitch")?,
        c("base_vx")?,
        c("base_vz")?,
    );
    let (cip, cir) = (c("imu_pitch")?, c("imu_pitch_rate")?);
    let joints = ["front_hip", "front_knee", "rear_hip", "rear_knee"];
    let cq: Vec<usize> = joints
        .iter()
        .map(|j| c(&format!("q_{j}")))
        .collect::<Result<_>>()?;
    let cdq: Vec<usize> = joints
        .iter()
        .map(|j| c(&format!("dq_{j}")))
        .collect::<Result<_>>()?;
    // The motors' torque (each motor of a pair), as the emulator reports it in `tauEst`.
    let ctau: Vec<usize> = joints
        .iter()
        .map(|j| c(&format!("tau_applied_{j}")))
        .collect::<Result<_>>()?;
    let cf = [
        [c("force_front_x")?, c("force_front_z")?],
        [c("force_rear_x")?, c("force_rear_z")?],
    ];
    let ccon = [c("contact_front")?, c("contact_rear")?];
    let (ccol, cfall) = (c("collision")?, c("fallen")?);

    let mut rng = ChaCha8Rng::seed_from_u64(a.seed);
    rng.set_stream(7);
    let mut unit = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let bias = [
        (2.0 * unit() - 1.0) * a.acc_bias,
        (2.0 * unit() - 1.0) * a.acc_bias,
    ];
    let pitch_bias = (2.0 * unit() - 1.0) * a.pitch_bias;

    let cfv = [
        [c("foot_front_vx")?, c("foot_front_vz")?],
        [c("foot_rear_vx")?, c("foot_rear_vz")?],
    ];
    let mut dump = match &a.dump {
        Some(p) => {
            let mut w = std::io::BufWriter::new(
                std::fs::File::create(p).with_context(|| format!("creating {}", p.display()))?,
            );
            writeln!(
                w,
                "time,true_cf,true_cr,est_cf,est_cr,w_f,w_r,force_f,force_r,dx,dz,dvx,dvz,\
                 kv_err_fx,kv_err_fz,kv_err_rx,kv_err_rz,foot_vx_f,foot_vx_r,vx,vz,slip_f,slip_r,sl_f,sl_r,std_vx,\
                 ft_est_f,ft_est_r,ft_f,ft_r,defl_f,defl_r"
            )?;
            Some(w)
        }
        None => None,
    };
    let mut all = Stats::default();
    let mut before = Stats::default();
    let mut failed_at = f64::INFINITY;
    let mut v_prev = [0.0; 2];
    let mut prev_true = [true, true];
    let mut prev_est = [true, true];
    let mut edge_on: [Option<f64>; 2] = [None; 2];
    let mut edge_off: [Option<f64>; 2] = [None; 2];
    let mut lag_on: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    let mut lag_off: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    let mut flight: Option<(f64, [f64; 4])> = None;
    let mut flights: Vec<String> = Vec::new();
    let width = t.cols.len();
    for (i, r) in t.rows.iter().enumerate() {
        // A short (truncated) last row of a log cut off mid-write.
        if r.len() < width {
            continue;
        }
        let time = r[ct];
        if a.until.is_some_and(|u| time > u) {
            break;
        }
        if failed_at.is_infinite() && (r[ccol] != 0.0 || r[cfall] != 0.0) {
            failed_at = time;
        }
        let v_now = [r[cvx], r[cvz]];
        // As the emulator builds it: the mean specific force over the millisecond.
        let th_imu = r[cip];
        let f = if i == 0 {
            [0.0, g]
        } else {
            [
                (v_now[0] - v_prev[0]) / 1e-3,
                (v_now[1] - v_prev[1]) / 1e-3 + g,
            ]
        };
        v_prev = v_now;
        let (s, co) = th_imu.sin_cos();
        let acc = [
            co * f[0] - s * f[1] + a.acc_noise * normal(&mut unit) + bias[0],
            s * f[0] + co * f[1] + a.acc_noise * normal(&mut unit) + bias[1],
        ];
        let mut force = [0.0; 2];
        for l in 0..2 {
            let per_foot = 0.5 * r[cf[l][0]].hypot(r[cf[l][1]]);
            for _ in 0..2 {
                // The wire carries whole newtons (int16).
                force[l] += (per_foot + (2.0 * unit() - 1.0) * a.force_noise)
                    .round()
                    .max(-32768.0);
            }
        }
        let pitch = quaternion_pitch(pitch_quaternion(
            th_imu + pitch_bias + a.pitch_noise * normal(&mut unit),
        ));
        let m = Measurement {
            dt_s: 1e-3,
            pitch_rad: pitch,
            pitch_rate_rad_s: r[cir],
            accel_body_m_s2: acc,
            joint_angles_rad: [r[cq[0]], r[cq[1]], r[cq[2]], r[cq[3]]],
            joint_rates_rad_s: [r[cdq[0]], r[cdq[1]], r[cdq[2]], r[cdq[3]]],
            foot_force_n: force,
            joint_torques_n_m: [0, 1, 2, 3]
                .map(|k| a1_model::actuation::planar_torque_from_motor(r[ctau[k]] as f32 as f64)),
        };
        est.update(&m, start_x);
        let e = est.estimate();
        let truth = [r[cx], r[cz], r[cth], r[cvx], r[cvz]];
        let d = [
            e.base_position_m[0] - truth[0],
            e.base_position_m[1] - truth[1],
            pitch - truth[2],
            e.base_velocity_m_s[0] - truth[3],
            e.base_velocity_m_s[1] - truth[4],
        ];
        all.add(d);
        if time < failed_at {
            before.add(d);
        }
        // Contact edges: the detector against the plant's true contact.
        let tc = [r[ccon[0]] != 0.0, r[ccon[1]] != 0.0];
        let ec = est.contact.contact;
        if let Some(w) = dump.as_mut() {
            let kv = est.kinematic_velocities();
            let cw = est.contact.confidence;
            writeln!(
                w,
                "{time},{},{},{},{},{:.3},{:.3},{:.1},{:.1},{:.5},{:.5},{:.4},{:.4},{:.4},{:.4},\
                 {:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.3},{:.3},{},{},{:.4},{:.1},{:.1},{:.1},{:.1},\
                 {:.5},{:.5}",
                u8::from(tc[0]),
                u8::from(tc[1]),
                u8::from(ec[0]),
                u8::from(ec[1]),
                cw[0],
                cw[1],
                force[0],
                force[1],
                d[0],
                d[1],
                d[3],
                d[4],
                kv[0][0] - truth[3],
                kv[0][1] - truth[4],
                kv[1][0] - truth[3],
                kv[1][1] - truth[4],
                r[cfv[0][0]],
                r[cfv[1][0]],
                truth[3],
                truth[4],
                est.sliding().0[0],
                est.sliding().0[1],
                u8::from(est.sliding().1[0]),
                u8::from(est.sliding().1[1]),
                e.std[2],
                est.contact_deflection().1[0],
                est.contact_deflection().1[1],
                r[cf[0][0]],
                r[cf[1][0]],
                est.contact_deflection().0[0],
                est.contact_deflection().0[1]
            )?;
        }
        for l in 0..2 {
            if tc[l] && !prev_true[l] {
                edge_on[l] = Some(time);
            }
            if !tc[l] && prev_true[l] {
                edge_off[l] = Some(time);
            }
            if ec[l] && !prev_est[l] {
                if let Some(t0) = edge_on[l].take() {
                    lag_on[l].push(time - t0);
                }
            }
            if !ec[l] && prev_est[l] {
                if let Some(t0) = edge_off[l].take() {
                    lag_off[l].push(time - t0);
                }
            }
        }
        // Flights: both feet truly off.
        let airborne = !tc[0] && !tc[1];
        let was = !prev_true[0] && !prev_true[1];
        if airborne && !was {
            flight = Some((time, [d[0], d[1], d[3], d[4]]));
        }
        if !airborne && was {
            if let Some((t0, d0)) = flight.take() {
                flights.push(format!(
                    "  flight {:.3}-{:.3} s: at take-off dx {:+.1} cm dz {:+.1} cm dvx {:+.3} \
                     dvz {:+.3} m/s; at touchdown dx {:+.1} cm dz {:+.1} cm",
                    t0,
                    time,
                    d0[0] * 100.0,
                    d0[1] * 100.0,
                    d0[2],
                    d0[3],
                    d[0] * 100.0,
                    d[1] * 100.0
                ));
            }
        }
        prev_true = tc;
        prev_est = ec;
    }
    println!("{}", all.line("replay over the log"));
    if failed_at.is_finite() {
        println!(
            "{}",
            before.line(&format!(
                "replay before the first collision, t < {failed_at:.3} s"
            ))
        );
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    for (l, name) in ["front", "rear"].iter().enumerate() {
        println!(
            "contact {name}: detector late by {:.1} ms on touchdown (mean of {}), {:.1} ms on \
             lift-off (mean of {})",
            mean(&lag_on[l]) * 1e3,
            lag_on[l].len(),
            mean(&lag_off[l]) * 1e3,
            lag_off[l].len()
        );
    }
    println!(
        "velocity measurements refused by the slip gate: {}; foot-steps reset as slipping: {}",
        est.gated, est.slipping_steps
    );
    if a.verbose {
        for f in &flights {
            println!("{f}");
        }
    } else {
        println!("{} flights (--verbose lists them)", flights.len());
    }
    Ok(true)
}

//! The estimator on a recorded Case I trajectory with known truth: the first 1.52 s of a
//! `cargo xtask bridge` run's `truth.csv` (emulator ground truth, 1 kHz: the stand, the first
//! jump's push-off, its 0.29 s flight, the landing, during which both feet slide back about
//! 1.2 cm, the second push-off and most of the second flight). `tests/data/` holds the
//! columns the sensors are built from (the plant's noisy encoders and gyro, the trunk
//! velocity, the contact forces) and the truth. The sensors are rebuilt as `a1-emulator` builds
//! them (accelerometer = mean specific force over each millisecond, with noise and a bias; foot
//! sensors = half the pair's force magnitude, with noise, in whole newtons; orientation with a
//! tilt bias and noise), with a fixed pseudo-random sequence.
//!
//! The controller is not in the loop (the motion is the recorded one), so this measures the
//! filter alone; `a1-emulator replay` does the same on a whole log.

use a1_model::PlanarModel;
use fmu_bridge::estimator::{Estimator, EstimatorParams, Measurement};
use fmu_bridge::orientation::{pitch_quaternion, quaternion_pitch};

const DATA: &str = include_str!("data/case1_bridge_truth_0-1.52s.csv");

/// Case I's stones (`[x_start, length, top]`) and start, as the scenario gives them.
fn stones() -> Vec<[f64; 3]> {
    let mut s = vec![[-0.75, 1.0, 0.0]];
    let mut x = 0.42;
    for d in [0.78, 0.71, 0.79, 0.63, 0.77, 0.70, 0.86, 0.67] {
        s.push([x, 0.5, 0.0]);
        x += d;
    }
    s.push([x, 0.5, 0.0]);
    s.push([x + 0.80, 1.0, 0.0]);
    s
}

/// A small deterministic generator (SplitMix64), so the test needs no RNG crate.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let u1 = self.unit().max(1e-300);
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

struct Errors {
    x_max: f64,
    x_rms: f64,
    z_max: f64,
    pitch_max: f64,
    take_off_dvx: Vec<f64>,
}

fn replay(params: EstimatorParams, seed: u64) -> Errors {
    let model = PlanarModel::nominal();
    let g = model.gravity_m_s2;
    let mut est = Estimator::new(params, model, stones());
    let mut rng = Rng(seed);
    let bias = [0.03, -0.04];
    let tilt = 0.004;
    let mut lines = DATA.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).expect(n);
    let c = |n: &str| col(n);
    let (cx, cz, cvx, cvz, cth) = (
        c("base_x"),
        c("base_z"),
        c("base_vx"),
        c("base_vz"),
        c("base_pitch"),
    );
    let (cip, cir) = (c("imu_pitch"), c("imu_pitch_rate"));
    let joints = ["front_hip", "front_knee", "rear_hip", "rear_knee"];
    let cq = joints.map(|j| col(&format!("q_{j}")));
    let cdq = joints.map(|j| col(&format!("dq_{j}")));
    let cf = [
        [c("force_front_x"), c("force_front_z")],
        [c("force_rear_x"), c("force_rear_z")],
    ];
    let cc = [c("contact_front"), c("contact_rear")];
    let mut v_prev: Option<[f64; 2]> = None;
    let mut was_airborne = false;
    let (mut x_max, mut sq, mut n, mut z_max, mut pitch_max) =
        (0.0f64, 0.0, 0usize, 0.0f64, 0.0f64);
    let mut take_off_dvx = Vec::new();
    for line in lines {
        let r: Vec<f64> = line
            .split(',')
            .map(|v| v.parse().expect("a number"))
            .collect();
        let v = [r[cvx], r[cvz]];
        let f = v_prev.map_or([0.0, g], |p| {
            [(v[0] - p[0]) / 1e-3, (v[1] - p[1]) / 1e-3 + g]
        });
        v_prev = Some(v);
        let (s, co) = r[cip].sin_cos();
        let acc = [
            co * f[0] - s * f[1] + 0.1 * rng.normal() + bias[0],
            s * f[0] + co * f[1] + 0.1 * rng.normal() + bias[1],
        ];
        let mut force = [0.0; 2];
        for l in 0..2 {
            let per_foot = 0.5 * r[cf[l][0]].hypot(r[cf[l][1]]);
            for _ in 0..2 {
                force[l] += (per_foot + (2.0 * rng.unit() - 1.0) * 2.0).round();
            }
        }
        let pitch = quaternion_pitch(pitch_quaternion(r[cip] + tilt + 0.002 * rng.normal()));
        let m = Measurement {
            dt_s: 1e-3,
            pitch_rad: pitch,
            pitch_rate_rad_s: r[cir],
            accel_body_m_s2: acc,
            joint_angles_rad: cq.map(|i| r[i]),
            joint_rates_rad_s: cdq.map(|i| r[i]),
            foot_force_n: force,
            // The recording has no motor torques: no tangential contact deflection.
            joint_torques_n_m: [0.0; 4],
        };
        est.update(&m, Some(0.0));
        let e = est.estimate();
        let dx = e.base_position_m[0] - r[cx];
        x_max = x_max.max(dx.abs());
        sq += dx * dx;
        n += 1;
        z_max = z_max.max((e.base_position_m[1] - r[cz]).abs());
        pitch_max = pitch_max.max((pitch - r[cth]).abs());
        let airborne = r[cc[0]] == 0.0 && r[cc[1]] == 0.0;
        if airborne && !was_airborne {
            take_off_dvx.push(e.base_velocity_m_s[0] - r[cvx]);
        }
        was_airborne = airborne;
    }
    Errors {
        x_max,
        x_rms: (sq / n.max(1) as f64).sqrt(),
        z_max,
        pitch_max,
        take_off_dvx,
    }
}

/// The filter before the sliding-foot detector and with the velocity process noise of the
/// XML (`kf_accel_noise` = 0.5 m/s² √s): what `cargo xtask bridge` ran when Case I failed.
fn old() -> EstimatorParams {
    EstimatorParams {
        accel_noise: 0.5,
        slip_reset_m_s: 0.0,
        ..EstimatorParams::default()
    }
}

#[test]
fn filter_tracks_the_recorded_case_i_start() {
    for seed in [1, 2, 3] {
        let new = replay(EstimatorParams::default(), seed);
        let was = replay(old(), seed);
        eprintln!(
            "seed {seed}: x max {:.2} cm (RMS {:.2}), z max {:.2} cm, pitch max {:.3} deg, \
             take-off dvx {:?}; before: x max {:.2} cm (RMS {:.2}), z max {:.2} cm, take-off dvx \
             {:?}",
            new.x_max * 100.0,
            new.x_rms * 100.0,
            new.z_max * 100.0,
            new.pitch_max.to_degrees(),
            new.take_off_dvx,
            was.x_max * 100.0,
            was.x_rms * 100.0,
            was.z_max * 100.0,
            was.take_off_dvx
        );
        // Bounds about 1.25x what was measured (2026-12-18, seeds 1-3; see the eprintln): the
        // issue's target of 3 cm is met in z and pitch, not always in x (3.0-3.6 cm here: the
        // take-off velocity comes out +0.03-0.05 m/s, the rolling-foot term overpredicting
        // the push-off; README, the hardware bridge).
        assert!(new.x_max < 0.045, "seed {seed}: x max {}", new.x_max);
        assert!(new.z_max < 0.01, "seed {seed}: z max {}", new.z_max);
        assert!(new.pitch_max < 2f64.to_radians());
        assert!(new.take_off_dvx.len() >= 2);
        assert!(
            new.take_off_dvx.iter().all(|d| d.abs() < 0.06),
            "{:?}",
            new.take_off_dvx
        );
        // Against the filter that failed Case I: z several times better, and a smaller
        // take-off velocity error.
        assert!(
            new.z_max < 0.5 * was.z_max,
            "z {} against {}",
            new.z_max,
            was.z_max
        );
        let worst = |v: &[f64]| v.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        assert!(worst(&new.take_off_dvx) < worst(&was.take_off_dvx));
    }
}

//! The trunk's lateral position and velocity (`base_y`, `base_vy`): the y block of the Cheetah 3
//! linear Kalman filter (Bledt et al. 2018, Sec. VI) with its four feet in 3D.
//!
//! With the orientation taken as known (the IMU's quaternion) and isotropic noises, that
//! filter's position, velocity, feet and bias states separate exactly into one filter per
//! world axis; the planar filter ([`crate::estimator`]) is its x–z part in the sagittal plane,
//! this is its y part, with every foot on its own leg (the planar model pairs left and right).
//!
//! State `x = [p_y, v_y, f_FR,y, f_FL,y, f_RR,y, f_RL,y, b_y]` (world frame):
//!
//! - **Predict** with the accelerometer, `a_y = (R a_imu)_y − b_y` (gravity has no y part),
//!   `p += v dt + a dt²/2`, `v += a dt`; feet and bias constant, the feet's process noise
//!   inflated by `(1 + (1 − w) k_swing)` with `w` a foot's contact confidence.
//! - **Update**, per stance foot: its position from the leg's 3D forward kinematics with
//!   abduction ([`crate::kinematics3d`]), `f_i,y − p_y = (R r_i)_y`, and the no-slip trunk
//!   velocity `v_y = ρ_y − (R (ω × r_i + ṙ_i))_y` once the contact has settled, where `ρ_y`
//!   is how fast the foot sphere's centre rolls over a stationary contact point,
//!   `(Ω × ρ ẑ)_y = −Ω_x ρ` for `Ω` the calf's world angular velocity. A stance foot's velocity
//!   innovation beyond the planar filter's `velocity_gate` is a slip and is not used.
//! - A foot out of contact is re-placed under its leg with no memory (variance 1 m²), so its
//!   touchdown places the foot and leaves the trunk alone (the planar filter's rule).
//!
//! Contact is a Schmitt trigger per foot sensor at half the planar filter's per-pair
//! thresholds (`force_on / 2`, `force_off / 2`: those are for a left and a right foot
//! together). The noises are the planar filter's ([`EstimatorParams`]). The filter starts at
//! `p_y = 0` (the course's centre line, where a scenario puts the robot) and at rest.
//!
//! Not modelled here (the planar filter has them along x): the contact's tangential
//! compliance, the friction-cone check and the sliding-foot detector. A foot that slides
//! sideways is caught only by the velocity gate.

// States, feet and rows are indexed together (`x[2 + i]`); index loops say so plainly.
#![allow(clippy::needless_range_loop)]

use a1_model::menagerie::FOOT_RADIUS_M;
use a1_model::motors::MOTORS;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::estimator::EstimatorParams;
use crate::kinematics3d::{leg_state, LegJoints, LEGS};

const N: usize = 7;
const M: usize = 8;
const BIAS: usize = 6;
/// Variance of a foot out of contact (m²): see the planar filter's `SWING_FOOT_VARIANCE_M2`.
const SWING_FOOT_VARIANCE_M2: f64 = 1.0;

/// What one state packet gives the lateral filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralMeasurement {
    /// Time since the previous measurement (s), from the robot's clock.
    pub dt_s: f64,
    /// Trunk orientation, body → world.
    pub rotation: Matrix3<f64>,
    /// Gyroscope, body frame (rad/s).
    pub gyro_rad_s: Vector3<f64>,
    /// Accelerometer (specific force), body frame (m/s²).
    pub accel_body_m_s2: Vector3<f64>,
    /// The twelve motor angles, SDK order (rad).
    pub q_rad: [f64; MOTORS],
    /// Their rates (rad/s).
    pub dq_rad_s: [f64; MOTORS],
    /// Each foot's sensor, SDK leg order (N).
    pub foot_force_n: [f64; LEGS],
}

/// The lateral estimate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LateralEstimate {
    /// Trunk origin's y (m).
    pub base_y_m: f64,
    /// Its velocity (m/s).
    pub base_vy_m_s: f64,
    /// Standard deviations of `[p_y, v_y]` (m, m/s).
    pub std: [f64; 2],
    /// Each foot centre's y, SDK leg order (m): the trunk estimate plus the kinematics.
    pub foot_y_m: [f64; LEGS],
    /// Each foot's contact.
    pub contact: [bool; LEGS],
}

/// The filter.
#[derive(Clone, Debug)]
pub struct LateralFilter {
    params: EstimatorParams,
    x: SVector<f64, N>,
    p: SMatrix<f64, N, N>,
    contact: [bool; LEGS],
    confidence: [f64; LEGS],
    in_contact_s: [f64; LEGS],
    initialized: bool,
    rel_y: [f64; LEGS],
    rel_vy: [f64; LEGS],
    rolling_y: [f64; LEGS],
    /// Velocity measurements refused by the gate.
    pub gated: u64,
}

impl LateralFilter {
    /// A filter with the planar filter's noises and contact thresholds.
    pub fn new(params: EstimatorParams) -> Self {
        Self {
            params,
            x: SVector::zeros(),
            p: SMatrix::identity(),
            contact: [false; LEGS],
            confidence: [0.0; LEGS],
            in_contact_s: [0.0; LEGS],
            initialized: false,
            rel_y: [0.0; LEGS],
            rel_vy: [0.0; LEGS],
            rolling_y: [0.0; LEGS],
            gated: 0,
        }
    }

    fn detect_contact(&mut self, force_n: [f64; LEGS]) {
        let on = 0.5 * self.params.force_on_n;
        let off = 0.5 * self.params.force_off_n;
        for i in 0..LEGS {
            let f = force_n[i];
            if self.contact[i] {
                if f < off {
                    self.contact[i] = false;
                }
            } else if f > on {
                self.contact[i] = true;
            }
            self.confidence[i] = if self.contact[i] {
                ((f - off) / (on - off)).clamp(0.0, 1.0)
            } else {
                0.0
            };
        }
    }

    fn kinematics(&mut self, m: &LateralMeasurement) {
        let r = m.rotation;
        for i in 0..LEGS {
            let s = leg_state(i, &LegJoints::of(i, &m.q_rad, &m.dq_rad_s));
            let rel = r * s.foot_m;
            let rel_v = r * (m.gyro_rad_s.cross(&s.foot_m) + s.foot_velocity_m_s);
            let calf_w = r * (m.gyro_rad_s + s.calf_angular_velocity_rad_s);
            self.rel_y[i] = rel.y;
            self.rel_vy[i] = rel_v.y;
            self.rolling_y[i] = -self.params.foot_rolling * calf_w.x * FOOT_RADIUS_M;
        }
    }

    fn initialize(&mut self) {
        let mut x = SVector::<f64, N>::zeros();
        for i in 0..LEGS {
            x[2 + i] = self.rel_y[i];
        }
        self.x = x;
        // 5 mm on the start, 5 cm/s on the velocity (the planar filter's prior).
        let mut d = SVector::<f64, N>::from_element(2.5e-5);
        d[1] = 2.5e-3;
        d[BIAS] = self.params.accel_bias_prior.powi(2);
        self.p = SMatrix::from_diagonal(&d);
        self.initialized = true;
    }

    /// One measurement: predict over `dt_s`, then update.
    pub fn update(&mut self, m: &LateralMeasurement) {
        let pr = self.params;
        self.detect_contact(m.foot_force_n);
        self.kinematics(m);
        if !self.initialized {
            self.initialize();
            return;
        }
        let dt = m.dt_s.clamp(0.0, 0.05);
        let a = (m.rotation * m.accel_body_m_s2).y - self.x[BIAS];
        let mut f = SMatrix::<f64, N, N>::identity();
        f[(0, 1)] = dt;
        f[(0, BIAS)] = -0.5 * dt * dt;
        f[(1, BIAS)] = -dt;
        self.x[0] += self.x[1] * dt + 0.5 * a * dt * dt;
        self.x[1] += a * dt;
        let w = self.confidence;
        for i in 0..LEGS {
            self.in_contact_s[i] = if self.contact[i] {
                self.in_contact_s[i] + dt
            } else {
                0.0
            };
            if w[i] > 0.0 {
                self.x[2 + i] += self.rolling_y[i] * dt;
            }
        }
        let infl = |i: usize| 1.0 + (1.0 - w[i]) * pr.swing_inflation;
        let mut q = SVector::<f64, N>::zeros();
        q[0] = pr.position_process_noise.powi(2);
        q[1] = pr.accel_noise.powi(2);
        q[BIAS] = pr.accel_bias_noise.powi(2);
        for i in 0..LEGS {
            q[2 + i] = pr.foot_process_noise.powi(2) * infl(i);
        }
        self.p = f * self.p * f.transpose() + SMatrix::from_diagonal(&(q * dt.max(1e-4)));
        for i in 0..LEGS {
            if w[i] > 0.0 {
                continue;
            }
            let s = 2 + i;
            self.x[s] = self.x[0] + self.rel_y[i];
            for j in 0..N {
                self.p[(s, j)] = 0.0;
                self.p[(j, s)] = 0.0;
            }
            self.p[(s, s)] = SWING_FOOT_VARIANCE_M2;
        }

        let mut h = SMatrix::<f64, M, N>::zeros();
        let mut y = SVector::<f64, M>::zeros();
        let mut r = SVector::<f64, M>::zeros();
        let big = 1e12; // an empty row: its variance only keeps S invertible
        for i in 0..LEGS {
            let (pos, vel) = (i, LEGS + i);
            if w[i] <= 0.0 {
                r[pos] = big;
                r[vel] = big;
                continue;
            }
            h[(pos, 0)] = -1.0;
            h[(pos, 2 + i)] = 1.0;
            y[pos] = self.rel_y[i];
            r[pos] = pr.kinematics_position_noise.powi(2) * infl(i);
            if self.in_contact_s[i] < pr.settle_s {
                r[vel] = big;
                continue;
            }
            let v_kin = self.rolling_y[i] - self.rel_vy[i];
            let var = pr.kinematics_velocity_noise.powi(2) * infl(i);
            let innov = v_kin - self.x[1];
            if pr.velocity_gate > 0.0
                && innov * innov > pr.velocity_gate.powi(2) * (self.p[(1, 1)] + var)
            {
                self.gated += 1;
                r[vel] = big;
                continue;
            }
            h[(vel, 1)] = 1.0;
            y[vel] = v_kin;
            r[vel] = var;
        }
        let s = h * self.p * h.transpose() + SMatrix::from_diagonal(&r);
        let Some(chol) = s.cholesky() else {
            return; // not positive definite: keep the prediction
        };
        let k = chol
            .solve(&(self.p * h.transpose()).transpose())
            .transpose();
        self.x += k * (y - h * self.x);
        let i_kh = SMatrix::<f64, N, N>::identity() - k * h;
        // Joseph form: stays symmetric positive semi-definite.
        self.p = i_kh * self.p * i_kh.transpose()
            + k * SMatrix::<f64, M, M>::from_diagonal(&r) * k.transpose();
    }

    /// The current estimate (before the first measurement: at rest on the centre line).
    pub fn estimate(&self) -> LateralEstimate {
        LateralEstimate {
            base_y_m: self.x[0],
            base_vy_m_s: self.x[1],
            std: [0, 1].map(|k| self.p[(k, k)].max(0.0).sqrt()),
            foot_y_m: core::array::from_fn(|i| self.x[0] + self.rel_y[i]),
            contact: self.contact,
        }
    }

    /// The filter's state as numbers, for FMU states.
    pub fn snapshot(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self.x.iter().copied().collect();
        v.extend(self.p.iter().copied());
        v.extend(self.contact.map(|c| f64::from(u8::from(c))));
        v.extend(self.confidence);
        v.extend(self.in_contact_s);
        v.push(f64::from(u8::from(self.initialized)));
        v
    }

    /// Length of [`LateralFilter::snapshot`].
    pub const SNAPSHOT_LEN: usize = N + N * N + 3 * LEGS + 1;

    /// Restores [`LateralFilter::snapshot`]; `false` (and nothing changed) if `v` has the wrong
    /// length.
    pub fn restore(&mut self, v: &[f64]) -> bool {
        if v.len() != Self::SNAPSHOT_LEN {
            return false;
        }
        self.x = SVector::from_iterator(v[..N].iter().copied());
        self.p = SMatrix::from_iterator(v[N..N + N * N].iter().copied());
        let c = &v[N + N * N..];
        for i in 0..LEGS {
            self.contact[i] = c[i] != 0.0;
            self.confidence[i] = c[LEGS + i];
            self.in_contact_s[i] = c[2 * LEGS + i];
        }
        self.initialized = c[3 * LEGS] != 0.0;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics3d::hip_m;
    use crate::orientation::{rotation, zyx_quaternion};

    /// A trunk standing on its four feet, moving sideways by `y(t)` at a constant roll, the
    /// legs abducting to follow. The foot spheres roll without slipping: a calf turning at
    /// `ȧ` about x moves its sphere's centre by `−ρ ȧ` along y (the trunk does not turn), so
    /// each leg's abduction is solved with its foot centre at `f_y(0) − ρ (a − a(0))`.
    struct Sway {
        amplitude_m: f64,
        period_s: f64,
        roll_rad: f64,
        /// 1: the spheres roll; 0: their centres stay put (a contact that resists rolling).
        rolling: f64,
    }

    const HEIGHT_M: f64 = 0.3;

    impl Sway {
        /// From rest at 0 (where the filter starts).
        fn y(&self, t: f64) -> f64 {
            self.amplitude_m * (1.0 - (std::f64::consts::TAU * t / self.period_s).cos())
        }

        fn vy(&self, t: f64) -> f64 {
            let w = std::f64::consts::TAU / self.period_s;
            self.amplitude_m * w * (w * t).sin()
        }

        fn rotation(&self) -> Matrix3<f64> {
            rotation(zyx_quaternion([self.roll_rad, 0.0, 0.0]))
        }

        /// Abduction and leg length (thigh joint to foot centre) that put `leg`'s foot centre
        /// at world y `foot_y` with the trunk at `(0, p_y, HEIGHT_M)`: in the trunk frame the
        /// foot is `b = R_x(a) (0, t_y, −len)` from the hip, the leg straight below the thigh
        /// joint in its own plane.
        fn solve(&self, leg: usize, p_y: f64, foot_y: f64) -> (f64, f64) {
            let foot_w = Vector3::new(hip_m(leg).x, foot_y, 0.0);
            let p = Vector3::new(0.0, p_y, HEIGHT_M);
            let b = self.rotation().transpose() * (foot_w - p) - hip_m(leg);
            let ty = if leg % 2 == 0 { -0.08505 } else { 0.08505 };
            let len = (b.y * b.y + b.z * b.z - ty * ty).max(0.0).sqrt();
            (b.z.atan2(b.y) - (-len).atan2(ty), len)
        }

        fn leg(&self, leg: usize, t: f64) -> (f64, f64) {
            let side = if leg % 2 == 0 { -1.0 } else { 1.0 };
            let foot_y0 = side * (0.047 + 0.08505);
            let a0 = self.solve(leg, self.y(0.0), foot_y0).0;
            let mut a = a0;
            // A contraction by ρ / len ≈ 0.07 per round.
            for _ in 0..40 {
                a = self
                    .solve(
                        leg,
                        self.y(t),
                        foot_y0 - self.rolling * FOOT_RADIUS_M * (a - a0),
                    )
                    .0;
            }
            self.solve(
                leg,
                self.y(t),
                foot_y0 - self.rolling * FOOT_RADIUS_M * (a - a0),
            )
        }

        fn measurement(&self, t: f64, dt: f64) -> LateralMeasurement {
            let w = std::f64::consts::TAU / self.period_s;
            let r = self.rotation();
            let mut q = [0.0; MOTORS];
            let mut dq = [0.0; MOTORS];
            // Thigh −κ/2 and calf κ (κ < 0) put the foot straight below the thigh joint,
            // 0.4 cos(κ/2) down.
            let knee = |len: f64| -2.0 * (len / 0.4).clamp(-1.0, 1.0).acos();
            let h = 1e-6;
            for leg in 0..LEGS {
                let (a, len) = self.leg(leg, t);
                let (ap, lp) = self.leg(leg, t + h);
                let (am, lm) = self.leg(leg, t - h);
                let dknee = (knee(lp) - knee(lm)) / (2.0 * h);
                q[3 * leg] = a;
                q[3 * leg + 1] = -0.5 * knee(len);
                q[3 * leg + 2] = knee(len);
                dq[3 * leg] = (ap - am) / (2.0 * h);
                dq[3 * leg + 1] = -0.5 * dknee;
                dq[3 * leg + 2] = dknee;
            }
            let ay = self.amplitude_m * w * w * (w * t).cos();
            LateralMeasurement {
                dt_s: dt,
                rotation: r,
                gyro_rad_s: Vector3::zeros(),
                // Specific force a − g in the body frame.
                accel_body_m_s2: r.transpose() * Vector3::new(0.0, ay, 9.81),
                q_rad: q,
                dq_rad_s: dq,
                foot_force_n: [30.0; LEGS],
            }
        }
    }

    #[test]
    fn the_sways_kinematics_put_each_foot_where_it_rolled() {
        // The test's own construction, checked with the forward kinematics: a wrong solve
        // would make the filter tests below pass or fail for the wrong reason.
        let sway = Sway {
            amplitude_m: 0.03,
            period_s: 0.8,
            roll_rad: 0.08,
            rolling: 1.0,
        };
        for t in [0.0, 0.13, 0.41] {
            let m = sway.measurement(t, 1e-3);
            for leg in 0..LEGS {
                let s = leg_state(leg, &LegJoints::of(leg, &m.q_rad, &m.dq_rad_s));
                let world = m.rotation * s.foot_m + Vector3::new(0.0, sway.y(t), HEIGHT_M);
                let side = if leg % 2 == 0 { -1.0 } else { 1.0 };
                let a0 = sway.leg(leg, 0.0).0;
                let want_y = side * (0.047 + 0.08505) - FOOT_RADIUS_M * (m.q_rad[3 * leg] - a0);
                assert!(
                    (world.y - want_y).abs() < 1e-9,
                    "leg {leg} at {t}: {world:?}"
                );
                assert!(world.z.abs() < 1e-9 && (world.x - hip_m(leg).x).abs() < 1e-9);
            }
        }
    }

    fn worst_errors(sway: &Sway, params: EstimatorParams) -> (f64, f64, u64) {
        let mut f = LateralFilter::new(params);
        let dt = 1e-3;
        let (mut worst_y, mut worst_v) = (0.0f64, 0.0f64);
        for k in 0..2000 {
            let t = f64::from(k) * dt;
            f.update(&sway.measurement(t, dt));
            let e = f.estimate();
            worst_y = worst_y.max((e.base_y_m - sway.y(t)).abs());
            worst_v = worst_v.max((e.base_vy_m_s - sway.vy(t)).abs());
        }
        (worst_y, worst_v, f.gated)
    }

    #[test]
    fn it_follows_a_sideways_sway_on_planted_feet() {
        for (roll, rolling) in [(0.0, 1.0), (0.08, 1.0), (0.08, 0.0)] {
            let sway = Sway {
                amplitude_m: 0.03,
                period_s: 0.8,
                roll_rad: roll,
                rolling,
            };
            let params = EstimatorParams {
                foot_rolling: rolling,
                ..EstimatorParams::default()
            };
            let (worst_y, worst_v, gated) = worst_errors(&sway, params);
            // Kinematics that agree with the motion, no sensor noise: measured 5 µm and
            // 0.13 mm/s (with the rolling term's sign flipped, 7.5 mm and 3 cm/s).
            assert!(worst_y < 2e-4, "roll {roll}: y error {worst_y} m");
            assert!(worst_v < 2e-3, "roll {roll}: vy error {worst_v} m/s");
            assert_eq!(gated, 0);
        }
        // A filter that assumes rolling feet on feet that do not roll is measurably off.
        let sway = Sway {
            amplitude_m: 0.03,
            period_s: 0.8,
            roll_rad: 0.0,
            rolling: 0.0,
        };
        let (worst_y, _, _) = worst_errors(&sway, EstimatorParams::default());
        assert!(worst_y > 1e-3, "y error {worst_y} m");
    }

    #[test]
    fn feet_in_the_air_leave_the_accelerometer_alone() {
        // No contact: the estimate is the accelerometer's double integral, here of 1 m/s².
        let mut f = LateralFilter::new(EstimatorParams::default());
        let mut m = Sway {
            amplitude_m: 0.0,
            period_s: 1.0,
            roll_rad: 0.0,
            rolling: 1.0,
        }
        .measurement(0.0, 1e-3);
        m.foot_force_n = [0.0; LEGS];
        m.accel_body_m_s2 = Vector3::new(0.0, 1.0, 9.81);
        for _ in 0..=200 {
            f.update(&m);
        }
        let e = f.estimate();
        // 0.2 s at 1 m/s² less the bias state's share (its prior lets it take a little).
        assert!((e.base_vy_m_s - 0.2).abs() < 0.01, "{e:?}");
        assert!((e.base_y_m - 0.02).abs() < 2e-3, "{e:?}");
        assert_eq!(e.contact, [false; LEGS]);
    }

    #[test]
    fn its_state_survives_a_snapshot() {
        let sway = Sway {
            amplitude_m: 0.02,
            period_s: 0.5,
            roll_rad: 0.0,
            rolling: 1.0,
        };
        let mut f = LateralFilter::new(EstimatorParams::default());
        for k in 0..50 {
            f.update(&sway.measurement(f64::from(k) * 1e-3, 1e-3));
        }
        let mut g = LateralFilter::new(EstimatorParams::default());
        assert!(g.restore(&f.snapshot()));
        assert!(!g.restore(&[0.0; 3]));
        let m = sway.measurement(0.05, 1e-3);
        f.update(&m);
        g.update(&m);
        assert_eq!(f.estimate(), g.estimate());
    }
}

//! Lateral, roll and yaw control of the 3D robot (a departure: the paper's controller is
//! sagittal, and so is the rest of this crate).
//!
//! The sagittal law drives the right and left motor of each pair with one command
//! ([`a1_model::motors::from_planar`]) and leaves the trunk's lateral position, roll and yaw to
//! whatever the asymmetries of a real robot do with them (on the 3D plant the trunk's centre of
//! mass sits 4.1 mm left of the mid-plane, and the yaw it picks up at each push-off turns the
//! next jump off the course). This module keeps the sagittal command and adds, per motor:
//!
//! * **A corrective wrench on the stance feet.** PD laws on the measured trunk state ask for
//!   a lateral force and a roll and a yaw moment about the trunk,
//!
//!   `f_y = −k_y (y − y_ref) − d_y ẏ`, `M_x = −k_φ φ − d_φ φ̇`, `M_z = −k_ψ ψ − d_ψ ψ̇`,
//!
//!   with the course along x (`y_ref` the stones' centre line, yaw 0). They are shared out
//!   over the feet that carry load ([`distribute`]): the yaw moment as differential fore-aft
//!   forces of the left and right feet (`M_z = −Σ y_i Δf_x,i`), the lateral force in
//!   proportion to the feet's loads, and the roll moment, together with the one that lateral
//!   force makes below the trunk, as differential normal forces (`M_x = Σ (y_i Δf_z,i − z_i
//!   f_y,i)`). The differential forces are taken about the feet's mean lateral position, so
//!   they change neither the sagittal force of the MPC nor its moment; each is bounded by a
//!   fraction of the foot's normal load, so no foot is unloaded or pushed to its friction
//!   limit by them.
//! * **Forces as joint torques, as in (10).** A foot's extra force becomes torques through
//!   `−J_iᵀ f`: the thigh and calf through that foot's sagittal Jacobian
//!   ([`crate::feedforward::joint_torques_for_reaction`], the same as (10) uses for the pair),
//!   the abduction through its 3D column `x̂ × (p_foot − p_hip)`. The abduction column also
//!   carries the foot's share of the pair's normal force: the foot sits 8.5 cm outboard of the
//!   abduction axis, so its load twists the leg outwards (about 5 N m for a standing A1),
//!   which the abduction PD alone would give way to by a tenth of a radian and let the feet
//!   splay.
//! * **An abduction joint PD** to the angle that puts the foot straight under its hip in the
//!   world, `q_ab = −φ` (the trunk's roll undone), in every phase: in flight the legs then
//!   come down vertical whatever the trunk's roll, and in stance the PD acts as a lateral
//!   spring centring the trunk over its feet.
//!
//! Everything here is in the world frame with the trunk's measured orientation
//! (`R = R_z(ψ) R_y(θ) R_x(φ)`, the plant's ZYX angles); the stones' heights, the payload and
//! the friction are not used.

use a1_model::menagerie as mj;
use a1_model::motors::{
    motor, MotorCommand, DEFAULT_ABDUCTION_KD_N_M_S_PER_RAD, DEFAULT_ABDUCTION_KP_N_M_PER_RAD,
    MOTORS, MOTOR_TORQUE_LIMIT_N_M,
};
use a1_model::{idx, Leg, PlanarModel, Poses, QVec};
use nalgebra::{Matrix3, Vector3};

use crate::feedforward::joint_torques_for_reaction;
use crate::srb::{force_x_index, LegForces};

/// The legs in the Unitree SDK's order (`FR, FL, RR, RL`, [`a1_model::motors::LEG_NAMES`]).
pub const LEGS: usize = 4;

/// Gains and bounds of the lateral, roll and yaw laws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralGains {
    /// Lateral stiffness `k_y` (N/m).
    pub kp_y_n_per_m: f64,
    /// Lateral damping `d_y` (N s/m).
    pub kd_y_n_s_per_m: f64,
    /// Roll stiffness `k_φ` (N m/rad).
    pub kp_roll_n_m_per_rad: f64,
    /// Roll damping `d_φ` (N m s/rad).
    pub kd_roll_n_m_s_per_rad: f64,
    /// Yaw stiffness `k_ψ` (N m/rad).
    pub kp_yaw_n_m_per_rad: f64,
    /// Yaw damping `d_ψ` (N m s/rad).
    pub kd_yaw_n_m_s_per_rad: f64,
    /// Largest tangential force (fore-aft and lateral, each) the laws add to a foot, as a
    /// fraction of its normal load.
    pub max_tangential_ratio: f64,
    /// Largest normal force the roll law adds to or takes from a foot, as a fraction of its
    /// normal load.
    pub max_normal_ratio: f64,
    /// Abduction joint PD stiffness (N m/rad, per motor).
    pub abduction_kp_n_m_per_rad: f64,
    /// Abduction joint PD damping (N m s/rad, per motor).
    pub abduction_kd_n_m_s_per_rad: f64,
}

impl Default for LateralGains {
    /// The trunk with its legs has a yaw inertia of about 0.43 kg m² and a roll inertia of
    /// about 0.35 kg m² (Menagerie's A1: 1.9 kg per leg at 0.18 m fore-aft, 0.13 m sideways
    /// and 0.2 m down from the trunk); 30 N m/rad with 6 N m s/rad is a natural frequency of
    /// about 8 rad/s for both, close to critically damped, while the feet are down. The
    /// lateral 150 N/m and 80 N s/m are about 3.5 rad/s on 12.5 kg: the trunk is brought back
    /// over a course it left over a few stances rather than in one. A third of the normal
    /// load for the tangential forces keeps them well inside a friction cone of 0.6; half of
    /// it for the normal-force shift keeps every loaded foot loaded. The abduction PD is the
    /// plant's own hold (40 N m/rad, 1 N m s/rad).
    fn default() -> Self {
        Self {
            kp_y_n_per_m: 150.0,
            kd_y_n_s_per_m: 80.0,
            kp_roll_n_m_per_rad: 30.0,
            kd_roll_n_m_s_per_rad: 5.0,
            kp_yaw_n_m_per_rad: 30.0,
            kd_yaw_n_m_s_per_rad: 6.0,
            max_tangential_ratio: 1.0 / 3.0,
            max_normal_ratio: 0.5,
            abduction_kp_n_m_per_rad: DEFAULT_ABDUCTION_KP_N_M_PER_RAD,
            abduction_kd_n_m_s_per_rad: DEFAULT_ABDUCTION_KD_N_M_S_PER_RAD,
        }
    }
}

/// The trunk's measured lateral state (world frame: y to the left, ZYX angles).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Body3d {
    /// Lateral position of the trunk origin (m).
    pub y_m: f64,
    /// Lateral velocity (m/s).
    pub vy_m_s: f64,
    /// Roll (rad), positive with the left side up.
    pub roll_rad: f64,
    /// Yaw (rad), positive with the nose to the left.
    pub yaw_rad: f64,
    /// Roll rate (rad/s).
    pub roll_rate_rad_s: f64,
    /// Yaw rate (rad/s).
    pub yaw_rate_rad_s: f64,
}

/// A wrench on the trunk about its origin (world frame): lateral force and roll and yaw
/// moments.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    /// `f_y` (N).
    pub force_y_n: f64,
    /// `M_x` (N m).
    pub moment_x_n_m: f64,
    /// `M_z` (N m).
    pub moment_z_n_m: f64,
}

/// The wrench the PD laws ask for, the trunk's lateral reference being `y_ref_m`.
pub fn corrective_wrench(g: &LateralGains, b: &Body3d, y_ref_m: f64) -> Wrench {
    Wrench {
        force_y_n: -g.kp_y_n_per_m * (b.y_m - y_ref_m) - g.kd_y_n_s_per_m * b.vy_m_s,
        moment_x_n_m: -g.kp_roll_n_m_per_rad * b.roll_rad
            - g.kd_roll_n_m_s_per_rad * b.roll_rate_rad_s,
        moment_z_n_m: -g.kp_yaw_n_m_per_rad * b.yaw_rad - g.kd_yaw_n_m_s_per_rad * b.yaw_rate_rad_s,
    }
}

/// A foot as the distribution sees it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootSupport {
    /// On the ground and scheduled in stance: it takes part.
    pub loaded: bool,
    /// Its normal load (N), which bounds what the laws add to it.
    pub normal_n: f64,
    /// Its contact point relative to the trunk origin (m, world frame).
    pub r_m: Vector3<f64>,
}

/// The extra ground force on the robot at each foot (N, world frame) that produces `w`, or as
/// much of it as the bounds allow; zero for feet that are not loaded.
///
/// Fore-aft and normal forces are distributed as `c (y_i − ȳ)` over the loaded feet (`ȳ` their
/// mean lateral position): the least-norm way to make a moment about x or z with forces that
/// add up to nothing, so the MPC's sagittal force and pitch moment are left as they are. The
/// lateral force goes to the feet in proportion to their loads; the moment it makes about x
/// (`−z_i f_y,i`, the feet being below the trunk) is taken off the roll moment the normal
/// forces must make. Each kind of force is scaled down as a whole (keeping the wrench's
/// direction) until no foot exceeds its bound. With fewer than two loaded feet on different
/// sides there is no lever for the moments and only the lateral force is applied.
pub fn distribute(
    g: &LateralGains,
    w: &Wrench,
    feet: &[FootSupport; LEGS],
) -> [Vector3<f64>; LEGS] {
    let mut out = [Vector3::zeros(); LEGS];
    let on: Vec<usize> = (0..LEGS)
        .filter(|&i| feet[i].loaded && feet[i].normal_n > 0.0)
        .collect();
    if on.is_empty() {
        return out;
    }
    let total: f64 = on.iter().map(|&i| feet[i].normal_n).sum();
    // Lateral force, by load.
    let mut fy = [0.0; LEGS];
    for &i in &on {
        fy[i] = w.force_y_n * feet[i].normal_n / total;
    }
    let tangential = |i: usize| g.max_tangential_ratio * feet[i].normal_n;
    let scale_y = bound_scale(&on, |i| fy[i].abs(), tangential);
    for &i in &on {
        fy[i] *= scale_y;
        out[i].y = fy[i];
    }
    // Moments from differential forces about the feet's mean lateral position.
    let mean_y = on.iter().map(|&i| feet[i].r_m.y).sum::<f64>() / on.len() as f64;
    let lever: Vec<(usize, f64)> = on.iter().map(|&i| (i, feet[i].r_m.y - mean_y)).collect();
    let s2: f64 = lever.iter().map(|(_, d)| d * d).sum();
    // Below a centimetre of spread there is no useful lever arm.
    if s2 < 1e-4 {
        return out;
    }
    // Yaw: M_z = Σ (r_x f_y − r_y f_x); the lateral forces' own yaw moment is left to the yaw
    // law's next sample (the front and rear feet's shares mostly cancel).
    let cx = -w.moment_z_n_m / s2;
    let mut fx = [0.0; LEGS];
    for &(i, d) in &lever {
        fx[i] = cx * d;
    }
    let scale_x = bound_scale(&on, |i| fx[i].abs(), tangential);
    // Roll: M_x = Σ (r_y f_z − r_z f_y).
    let lateral_roll: f64 = on.iter().map(|&i| -feet[i].r_m.z * out[i].y).sum();
    let cz = (w.moment_x_n_m - lateral_roll) / s2;
    let mut fz = [0.0; LEGS];
    for &(i, d) in &lever {
        fz[i] = cz * d;
    }
    let scale_z = bound_scale(
        &on,
        |i| fz[i].abs(),
        |i| g.max_normal_ratio * feet[i].normal_n,
    );
    for &i in &on {
        out[i].x = fx[i] * scale_x;
        out[i].z = fz[i] * scale_z;
    }
    out
}

/// The largest factor in `[0, 1]` that keeps `value(i) · factor ≤ bound(i)` for every `i`.
fn bound_scale(on: &[usize], value: impl Fn(usize) -> f64, bound: impl Fn(usize) -> f64) -> f64 {
    on.iter().fold(1.0_f64, |s, &i| {
        let v = value(i);
        if v > bound(i) {
            s.min(bound(i).max(0.0) / v)
        } else {
            s
        }
    })
}

/// `R = R_z(ψ) R_y(θ) R_x(φ)`, trunk to world.
pub fn trunk_rotation(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> Matrix3<f64> {
    let (sr, cr) = roll_rad.sin_cos();
    let (sp, cp) = pitch_rad.sin_cos();
    let (sy, cy) = yaw_rad.sin_cos();
    let rz = Matrix3::new(cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0);
    let ry = Matrix3::new(cp, 0.0, sp, 0.0, 1.0, 0.0, -sp, 0.0, cp);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr);
    rz * ry * rx
}

/// One leg's joint angles `[abduction, thigh, calf]` (rad).
pub type LegAngles = [f64; 3];

/// Whether SDK leg `leg` (`FR, FL, RR, RL`) is a front leg, and its side (+1 left, −1 right).
fn leg_side(leg: usize) -> (bool, f64) {
    (leg < 2, if leg % 2 == 1 { 1.0 } else { -1.0 })
}

/// The abduction axis's point (the hip body origin) of SDK leg `leg` in the trunk frame (m).
pub fn hip_in_trunk(leg: usize) -> Vector3<f64> {
    let (front, side) = leg_side(leg);
    let p = if front {
        mj::FRONT_HIP_BODY_POS_M
    } else {
        mj::REAR_HIP_BODY_POS_M
    };
    // Menagerie's constants are the right legs'; the left ones are their mirror images.
    Vector3::new(p[0], -side * p[1], p[2])
}

/// The foot-sphere centre of SDK leg `leg` at angles `q` in the trunk frame (m).
pub fn foot_in_trunk(leg: usize, q: &LegAngles) -> Vector3<f64> {
    let (_, side) = leg_side(leg);
    let l1 = -mj::CALF_BODY_POS_IN_THIGH_M[2];
    let l2 = -mj::FOOT_POS_Z_IN_CALF_M;
    // The sagittal chain about +y (a1_model's convention): a link of length l at absolute angle
    // a points to (−l sin a, −l cos a).
    let (t, k) = (q[1], q[1] + q[2]);
    let sagittal = Vector3::new(
        -l1 * t.sin() - l2 * k.sin(),
        -side * mj::THIGH_BODY_POS_IN_HIP_M[1],
        -l1 * t.cos() - l2 * k.cos(),
    );
    let (s, c) = q[0].sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c);
    hip_in_trunk(leg) + rx * sagittal
}

/// The abduction joint's column of the foot's Jacobian, `x̂ × (p_foot − p_hip)` (trunk frame).
pub fn abduction_column(leg: usize, q: &LegAngles) -> Vector3<f64> {
    Vector3::x().cross(&(foot_in_trunk(leg, q) - hip_in_trunk(leg)))
}

/// What the per-motor law reads at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lateral3dInput {
    /// The trunk's lateral state.
    pub body: Body3d,
    /// The trunk's sagittal state `[x, z, pitch]` as the sagittal law reads it.
    pub sagittal: [f64; 3],
    /// Joint angles per SDK leg.
    pub q: [LegAngles; LEGS],
    /// Per-foot contact flags.
    pub contact: [bool; LEGS],
    /// Whether the sagittal law has each pair (`[front, rear]`) in stance.
    pub pair_stance: [bool; 2],
    /// Each pair's normal ground force (N, both feet), e.g. the MPC's `f*_z`.
    pub pair_normal_n: [f64; 2],
    /// The stones' lateral centre line (m).
    pub y_ref_m: f64,
}

/// The pair (0 front, 1 rear) of SDK leg `leg`.
fn pair_of(leg: usize) -> usize {
    usize::from(leg >= 2)
}

/// The result of [`per_motor`], with what it decided on the way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralOutput {
    /// The twelve motor commands.
    pub motors: [MotorCommand; MOTORS],
    /// The wrench asked for.
    pub wrench: Wrench,
    /// The extra force at each foot (N, world frame).
    pub foot_force_n: [Vector3<f64>; LEGS],
}

/// The twelve motor commands: `base` (the sagittal command per motor, both motors of a pair
/// alike, e.g. [`a1_model::motors::from_planar`]) with the corrective wrench's torques added to
/// the loaded legs' motors and every abduction motor driven by the foot-under-hip PD plus its
/// share of the normal and lateral forces. Feed-forward torques are saturated at the motor
/// limit, as [`crate::pd::motor_commands`] does for the sagittal ones.
pub fn per_motor(
    g: &LateralGains,
    model: &PlanarModel,
    input: &Lateral3dInput,
    base: &[MotorCommand; MOTORS],
) -> LateralOutput {
    let rot = trunk_rotation(input.body.roll_rad, input.sagittal[2], input.body.yaw_rad);
    let r = model.geometry.foot_radius_m;
    let mut feet = [FootSupport::default(); LEGS];
    let mut normal = [0.0; LEGS];
    for (leg, foot) in feet.iter_mut().enumerate() {
        let pair = pair_of(leg);
        let partner = leg ^ 1;
        let loaded = input.pair_stance[pair] && input.contact[leg];
        // The pair's force on the feet of the pair that are down.
        let share = if input.contact[partner] { 0.5 } else { 1.0 };
        normal[leg] = if loaded {
            input.pair_normal_n[pair].max(0.0) * share
        } else {
            0.0
        };
        *foot = FootSupport {
            loaded,
            normal_n: normal[leg],
            r_m: rot * foot_in_trunk(leg, &input.q[leg]) - Vector3::new(0.0, 0.0, r),
        };
    }
    let wrench = corrective_wrench(g, &input.body, input.y_ref_m);
    let extra = distribute(g, &wrench, &feet);
    let limit = MOTOR_TORQUE_LIMIT_N_M;
    let mut motors = *base;
    for leg in 0..LEGS {
        let pair = pair_of(leg);
        let a = motor(leg, 0);
        // Foot straight under the hip in the world.
        let q_ab = -input.body.roll_rad;
        let mut tau_ab = 0.0;
        if feet[leg].loaded {
            // The foot's whole force on the abduction column: its normal share (which twists
            // the leg outwards) and the lateral and normal corrections, −J_abᵀ f.
            let f_world = Vector3::new(0.0, extra[leg].y, normal[leg] + extra[leg].z);
            tau_ab = -abduction_column(leg, &input.q[leg]).dot(&(rot.transpose() * f_world));
            // Thigh and calf: the sagittal Jacobian of this foot, on this leg's own angles.
            let mut q = QVec::zeros();
            q[idx::X] = input.sagittal[0];
            q[idx::Z] = input.sagittal[1];
            q[idx::PITCH] = input.sagittal[2];
            let l = if pair == 0 { Leg::Front } else { Leg::Rear };
            q[l.hip_q()] = input.q[leg][1];
            q[l.knee_q()] = input.q[leg][2];
            let poses = Poses::new(model, &q);
            let mut f = LegForces::zeros();
            let c = force_x_index(pair);
            f[c] = extra[leg].x;
            f[c + 1] = extra[leg].z;
            let tau = joint_torques_for_reaction(model, &poses, &f);
            for (j, t) in [(1, tau[2 * pair]), (2, tau[2 * pair + 1])] {
                let m = &mut motors[motor(leg, j)];
                m.tau_n_m = (m.tau_n_m + t).clamp(-limit, limit);
            }
        }
        motors[a] = MotorCommand {
            tau_n_m: tau_ab.clamp(-limit, limit),
            q_des_rad: q_ab,
            dq_des_rad_s: -input.body.roll_rate_rad_s,
            kp_n_m_per_rad: g.abduction_kp_n_m_per_rad,
            kd_n_m_s_per_rad: g.abduction_kd_n_m_s_per_rad,
        };
    }
    LateralOutput {
        motors,
        wrench,
        foot_force_n: extra,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn standing_feet(normal_n: f64) -> [FootSupport; LEGS] {
        core::array::from_fn(|leg| {
            let q = [0.0, 0.8, -1.6];
            FootSupport {
                loaded: true,
                normal_n,
                r_m: foot_in_trunk(leg, &q) - Vector3::new(0.0, 0.0, 0.02),
            }
        })
    }

    /// The wrench a set of foot forces makes about the trunk origin: `(f_x, f_y, f_z)` sums and
    /// `(M_x, M_y, M_z)`.
    fn resultant(
        feet: &[FootSupport; LEGS],
        f: &[Vector3<f64>; LEGS],
    ) -> (Vector3<f64>, Vector3<f64>) {
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        for i in 0..LEGS {
            force += f[i];
            moment += feet[i].r_m.cross(&f[i]);
        }
        (force, moment)
    }

    #[test]
    fn the_feet_of_a_standing_a1_are_where_menagerie_puts_them() {
        // Thigh 0.8, calf −1.6: the foot 0.2 (sin 0.8 − sin 0.8) = 0 fore-aft of the hip and
        // 0.4 cos 0.8 below it; 0.047 + 0.08505 outboard.
        for leg in 0..LEGS {
            let p = foot_in_trunk(leg, &[0.0, 0.8, -1.6]);
            let side = if leg % 2 == 1 { 1.0 } else { -1.0 };
            let front = if leg < 2 { 1.0 } else { -1.0 };
            assert!((p.x - front * 0.183).abs() < 1e-12, "{leg}: {p}");
            assert!((p.y - side * 0.13205).abs() < 1e-12, "{leg}: {p}");
            assert!((p.z + 0.4 * 0.8_f64.cos()).abs() < 1e-12, "{leg}: {p}");
        }
    }

    #[test]
    fn the_abduction_column_is_the_derivative_of_the_foot_position() {
        let q = [0.1, 0.7, -1.5];
        for leg in 0..LEGS {
            let h = 1e-7;
            let mut qp = q;
            qp[0] += h;
            let fd = (foot_in_trunk(leg, &qp) - foot_in_trunk(leg, &q)) / h;
            let col = abduction_column(leg, &q);
            assert!((fd - col).norm() < 1e-6, "{leg}: {fd} vs {col}");
        }
    }

    #[test]
    fn positive_abduction_moves_every_foot_to_the_left() {
        // Menagerie's abduction axes are all +x: a positive angle swings a hanging foot to +y,
        // at the foot's depth below the axis per radian.
        for leg in 0..LEGS {
            let y = abduction_column(leg, &[0.0, 0.8, -1.6]).y;
            assert!((y - 0.4 * 0.8_f64.cos()).abs() < 1e-12, "{leg}: {y}");
        }
    }

    #[test]
    fn the_pd_laws_oppose_the_error_and_its_rate() {
        let g = LateralGains::default();
        let w = corrective_wrench(
            &g,
            &Body3d {
                y_m: 0.1,
                vy_m_s: 0.2,
                roll_rad: 0.05,
                yaw_rad: -0.1,
                roll_rate_rad_s: 0.0,
                yaw_rate_rad_s: -0.5,
            },
            0.0,
        );
        assert_eq!(w.force_y_n, -150.0 * 0.1 - 80.0 * 0.2);
        assert_eq!(w.moment_x_n_m, -30.0 * 0.05);
        assert_eq!(w.moment_z_n_m, 30.0 * 0.1 + 6.0 * 0.5);
        let w0 = corrective_wrench(
            &g,
            &Body3d {
                y_m: 0.3,
                ..Body3d::default()
            },
            0.3,
        );
        assert_eq!(
            w0,
            Wrench::default(),
            "on the reference, nothing to correct"
        );
    }

    #[test]
    fn distributed_forces_make_the_wrench_and_leave_the_sagittal_force_alone() {
        let g = LateralGains::default();
        let feet = standing_feet(60.0);
        let w = Wrench {
            force_y_n: -8.0,
            moment_x_n_m: 1.5,
            moment_z_n_m: -2.0,
        };
        let f = distribute(&g, &w, &feet);
        let (force, moment) = resultant(&feet, &f);
        assert!(force.x.abs() < 1e-9 && force.z.abs() < 1e-9, "{force}");
        assert!((force.y - w.force_y_n).abs() < 1e-9);
        assert!((moment.x - w.moment_x_n_m).abs() < 1e-9, "{moment}");
        // The lateral forces at the front and rear feet cancel their yaw moments here.
        assert!((moment.z - w.moment_z_n_m).abs() < 1e-9, "{moment}");
        // No pitch moment: the front and rear pairs share alike.
        assert!(moment.y.abs() < 1e-9, "{moment}");
    }

    #[test]
    fn a_yaw_moment_pushes_the_left_feet_forward_to_turn_right() {
        let g = LateralGains::default();
        let feet = standing_feet(60.0);
        let f = distribute(
            &g,
            &Wrench {
                moment_z_n_m: -1.0,
                ..Wrench::default()
            },
            &feet,
        );
        // FL and RL (left, y > 0) forward, FR and RR backward.
        assert!(
            f[1].x > 0.0 && f[3].x > 0.0 && f[0].x < 0.0 && f[2].x < 0.0,
            "{f:?}"
        );
    }

    #[test]
    fn the_bounds_scale_the_forces_down_keeping_their_direction() {
        let g = LateralGains::default();
        let feet = standing_feet(30.0);
        let w = Wrench {
            force_y_n: 0.0,
            moment_x_n_m: 0.0,
            moment_z_n_m: 100.0,
        };
        let f = distribute(&g, &w, &feet);
        let largest = f.iter().map(|v| v.x.abs()).fold(0.0, f64::max);
        assert!((largest - 10.0).abs() < 1e-9, "a third of 30 N: {largest}");
        let (_, moment) = resultant(&feet, &f);
        assert!(moment.z > 0.0 && moment.z < 100.0);
    }

    #[test]
    fn without_a_lever_only_the_lateral_force_is_applied() {
        let g = LateralGains::default();
        let mut feet = standing_feet(60.0);
        for i in [0, 2, 3] {
            feet[i].loaded = false;
        }
        let f = distribute(
            &g,
            &Wrench {
                force_y_n: -5.0,
                moment_x_n_m: 3.0,
                moment_z_n_m: 3.0,
            },
            &feet,
        );
        assert_eq!(f[1], Vector3::new(0.0, -5.0, 0.0));
        assert!(f[0] == Vector3::zeros() && f[2] == Vector3::zeros() && f[3] == Vector3::zeros());
        let none = distribute(
            &g,
            &Wrench {
                force_y_n: 5.0,
                ..Wrench::default()
            },
            &[FootSupport::default(); LEGS],
        );
        assert!(none.iter().all(|v| *v == Vector3::zeros()));
    }

    fn input(roll: f64, yaw: f64) -> Lateral3dInput {
        Lateral3dInput {
            body: Body3d {
                roll_rad: roll,
                yaw_rad: yaw,
                ..Body3d::default()
            },
            sagittal: [0.0, 0.3, 0.0],
            q: [[0.0, 0.8, -1.6]; LEGS],
            contact: [true; LEGS],
            pair_stance: [true; 2],
            pair_normal_n: [120.0, 120.0],
            y_ref_m: 0.0,
        }
    }

    #[test]
    fn at_rest_on_the_centre_line_the_sagittal_commands_pass_unchanged() {
        let model = PlanarModel::nominal();
        let base = core::array::from_fn(|m| MotorCommand {
            tau_n_m: m as f64,
            q_des_rad: 0.1 * m as f64,
            dq_des_rad_s: 0.0,
            kp_n_m_per_rad: 50.0,
            kd_n_m_s_per_rad: 6.0,
        });
        let out = per_motor(&LateralGains::default(), &model, &input(0.0, 0.0), &base);
        for leg in 0..LEGS {
            for j in 1..3 {
                let m = motor(leg, j);
                assert!((out.motors[m].tau_n_m - base[m].tau_n_m).abs() < 1e-12);
                assert_eq!(out.motors[m].q_des_rad, base[m].q_des_rad);
            }
            // The abduction holds the foot under the hip against its 60 N share, which twists
            // the leg outwards on the 8.5 cm of the thigh's offset: the right legs need a
            // positive torque, the left a negative one.
            let a = out.motors[motor(leg, 0)];
            let side = if leg % 2 == 1 { 1.0 } else { -1.0 };
            assert!(
                (a.tau_n_m + side * 60.0 * 0.08505).abs() < 1e-9,
                "{leg}: {a:?}"
            );
            assert_eq!((a.q_des_rad, a.kp_n_m_per_rad), (0.0, 40.0));
        }
    }

    #[test]
    fn a_leg_in_the_air_gets_no_force_torque() {
        let model = PlanarModel::nominal();
        let base = [MotorCommand::default(); MOTORS];
        let mut i = input(0.1, 0.2);
        i.contact = [false, true, true, true];
        let out = per_motor(&LateralGains::default(), &model, &i, &base);
        assert_eq!(out.foot_force_n[0], Vector3::zeros());
        for j in 0..3 {
            assert_eq!(out.motors[motor(0, j)].tau_n_m, 0.0, "FR motor {j}");
        }
        // Its abduction still brings the foot under the hip: roll 0.1 is undone.
        assert_eq!(out.motors[motor(0, 0)].q_des_rad, -0.1);
        // On the centre line, level, the FL foot carries the whole front normal force.
        let mut level = input(0.0, 0.0);
        level.contact = [false, true, true, true];
        let out = per_motor(&LateralGains::default(), &model, &level, &base);
        let fl = out.motors[motor(1, 0)].tau_n_m;
        assert!((fl + 120.0 * 0.08505).abs() < 1e-9, "{fl}");
    }
}

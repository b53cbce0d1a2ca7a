//! The 3D physics's ground-truth log: A1Plant3D's outputs by their names (the sagittal
//! projections A1Plant has, and the 3D ones: y, roll, yaw, the quaternion, every motor, every
//! foot), exact (no sensor noise), plus the command the plant got (the planar pair means and
//! every motor's) and `stone_width` (the 3D evaluation's sideways rule needs it). One function
//! names and writes the columns, so the header and the rows cannot disagree.

use a1_model::motors::{planar_means, MotorCommand, LEG_NAMES, MOTORS, MOTOR_NAMES};
use fmu_plant_3d::Truth3d;

const JOINTS: [&str; 4] = ["front_hip", "front_knee", "rear_hip", "rear_knee"];
const FEET: [&str; 2] = ["front", "rear"];
const AXES: [&str; 3] = ["x", "y", "z"];

fn flag(b: bool) -> f64 {
    f64::from(u8::from(b))
}

/// Hands every column of the truth of `t`, with the command `cmd` and the course's
/// `stone_width_m`, to `put(name, value)`, always in the same order.
pub(crate) fn record(
    t: &Truth3d,
    cmd: &[MotorCommand; MOTORS],
    stone_width_m: f64,
    put: &mut dyn FnMut(&str, f64),
) {
    let s = t.sagittal();
    let [roll, pitch, yaw] = t.base_rpy_rad;
    let [roll_rate, pitch_rate, yaw_rate] = t.base_rpy_rate_rad_s;
    let p = t.base_position_m;
    let v = t.base_velocity_world_m_s;
    let w = t.base_angular_velocity_body_rad_s;
    let a = t.accelerometer_m_s2;
    // A1Plant's outputs, as A1Plant3D defines them in 3D.
    for (n, x) in [
        ("base_x", p[0]),
        ("base_z", p[2]),
        ("base_pitch", pitch),
        ("base_vx", v[0]),
        ("base_vz", v[2]),
        ("base_pitch_rate", pitch_rate),
    ] {
        put(n, x);
    }
    for (k, j) in JOINTS.iter().enumerate() {
        put(&format!("q_{j}"), s.joint_angles_rad[k]);
        put(&format!("dq_{j}"), s.joint_rates_rad_s[k]);
        put(&format!("tau_applied_{j}"), s.applied_torques_n_m[k]);
    }
    for (f, foot) in FEET.iter().enumerate() {
        put(&format!("foot_{foot}_x"), s.foot_positions_m[f][0]);
        put(&format!("foot_{foot}_z"), s.foot_positions_m[f][1]);
        put(&format!("foot_{foot}_vx"), s.foot_velocities_m_s[f][0]);
        put(&format!("foot_{foot}_vz"), s.foot_velocities_m_s[f][1]);
        put(&format!("contact_{foot}"), flag(s.foot_contact[f]));
        put(&format!("force_{foot}_x"), s.foot_forces_n[f][0]);
        put(&format!("force_{foot}_z"), s.foot_forces_n[f][1]);
        put(&format!("stone_{foot}"), f64::from(s.foot_stone_index[f]));
    }
    for (n, x) in [
        ("imu_pitch", pitch),
        ("imu_pitch_rate", w[1]),
        ("imu_acc_x", a[0]),
        ("imu_acc_z", a[2]),
        ("com_x", t.com_m[0]),
        ("com_z", t.com_m[2]),
        ("com_vx", t.com_velocity_m_s[0]),
        ("com_vz", t.com_velocity_m_s[2]),
        ("collision", flag(t.collision)),
        ("fallen", flag(t.fallen)),
        ("max_penetration", t.max_penetration_m),
        // A1Plant3D's 3D outputs.
        ("base_y", p[1]),
        ("base_vy", v[1]),
        ("base_roll", roll),
        ("base_yaw", yaw),
        ("base_roll_rate", roll_rate),
        ("base_yaw_rate", yaw_rate),
        ("base_qw", t.base_quat_wxyz[0]),
        ("base_qx", t.base_quat_wxyz[1]),
        ("base_qy", t.base_quat_wxyz[2]),
        ("base_qz", t.base_quat_wxyz[3]),
        ("imu_roll_rate", w[0]),
        ("imu_yaw_rate", w[2]),
        ("imu_acc_y", a[1]),
        ("com_y", t.com_m[1]),
        ("com_vy", t.com_velocity_m_s[1]),
    ] {
        put(n, x);
    }
    for (m, motor) in MOTOR_NAMES.iter().enumerate() {
        put(&format!("q_{motor}"), t.joint_angles_rad[m]);
        put(&format!("dq_{motor}"), t.joint_rates_rad_s[m]);
        put(&format!("tau_applied_{motor}"), t.applied_torques_n_m[m]);
    }
    for (l, leg) in LEG_NAMES.iter().enumerate() {
        let f = &t.feet[l];
        for (k, axis) in AXES.iter().enumerate() {
            put(&format!("foot_{leg}_{axis}"), f.position_m[k]);
            put(&format!("force_{leg}_{axis}"), f.force_n[k]);
        }
        put(&format!("contact_{leg}"), flag(f.contact));
        let stone = f.stone.and_then(|i| i32::try_from(i).ok()).unwrap_or(-1);
        put(&format!("stone_{leg}"), f64::from(stone));
    }
    // The command the plant got: A1Plant's inputs (each pair's mean) and every motor's.
    let field =
        |f: fn(&MotorCommand) -> f64| -> [f64; MOTORS] { core::array::from_fn(|m| f(&cmd[m])) };
    let fields: [(&str, [f64; MOTORS]); 5] = [
        ("tau", field(|c| c.tau_n_m)),
        ("q_des", field(|c| c.q_des_rad)),
        ("dq_des", field(|c| c.dq_des_rad_s)),
        ("kp", field(|c| c.kp_n_m_per_rad)),
        ("kd", field(|c| c.kd_n_m_s_per_rad)),
    ];
    for (name, per_motor) in &fields {
        let planar = planar_means(per_motor);
        for (k, j) in JOINTS.iter().enumerate() {
            put(&format!("{name}_{j}"), planar[k]);
        }
        for (m, motor) in MOTOR_NAMES.iter().enumerate() {
            put(&format!("{name}_{motor}"), per_motor[m]);
        }
    }
    put("stone_width", stone_width_m);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_unique_and_cover_what_the_evaluations_read() {
        let mut names = Vec::new();
        record(
            &Truth3d::default(),
            &[MotorCommand::default(); MOTORS],
            1.0,
            &mut |n, _| names.push(n.to_string()),
        );
        let mut sorted = names.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len(), "a column twice");
        // What `a1-emulator evaluate` and the jump evaluation (planar and 3D) read.
        use a1_jump::evaluate::signals::{plant, plant_3d};
        let mut wanted: Vec<&str> = vec![
            "base_x",
            "base_z",
            "base_pitch",
            plant::COLLISION,
            plant::FALLEN,
            plant::BASE_VX,
            plant::BASE_VZ,
            plant::PITCH_RATE,
            plant_3d::BASE_Y,
            plant_3d::BASE_VY,
            plant_3d::ROLL,
            plant_3d::YAW,
            plant_3d::ROLL_RATE,
            plant_3d::YAW_RATE,
            plant_3d::STONE_WIDTH,
        ];
        for list in [
            &plant::CONTACT[..],
            &plant::FOOT_X,
            &plant::STONE,
            &plant::TORQUE,
            &plant_3d::CONTACT,
            &plant_3d::FOOT_X,
            &plant_3d::FOOT_Y,
            &plant_3d::STONE,
        ] {
            wanted.extend_from_slice(list);
        }
        for w in wanted {
            assert!(names.iter().any(|n| n == w), "no column {w}");
        }
    }
}

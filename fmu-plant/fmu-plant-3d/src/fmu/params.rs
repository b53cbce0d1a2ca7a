//! The FMU's parameters as `A1Plant3D.xml` names them, and their translation into a
//! [`Plant3dConfig`]; errors name the FMU variable a user set.

use a1_model::terrain::Stone;

use crate::config::{InitialPose3d, Integrator, Payload3d, Plant3dConfig};
use crate::error::Plant3dError;
use crate::noise::SensorNoise;

/// Stone capacity of the FMU interface: the length of the `stone[i]` array in `A1Plant3D.xml`.
pub const STONE_CAPACITY: usize = super::md::array_len::STONE;

/// Every parameter, as set through fmi2SetXXX: the struct generated from `A1Plant3D.xml`.
pub(crate) use super::md::Parameters as FmuParams;

impl FmuParams {
    /// The plant configuration these parameters describe; errors name the FMU variable.
    pub(crate) fn plant_config(&self) -> Result<Plant3dConfig, String> {
        let count = usize::try_from(self.stone_count)
            .ok()
            .filter(|&n| (1..=STONE_CAPACITY).contains(&n))
            .ok_or_else(|| {
                format!(
                    "parameter 'stone_count' = {} must be between 1 and {STONE_CAPACITY}",
                    self.stone_count
                )
            })?;
        let integrator = Integrator::from_name(&self.integrator).ok_or_else(|| {
            let names: Vec<&str> = Integrator::ALL.iter().map(|(_, n)| *n).collect();
            format!(
                "parameter 'integrator' = '{}' is not a MuJoCo integrator (one of {})",
                self.integrator,
                names.join(", ")
            )
        })?;
        let config = Plant3dConfig {
            stones: self.stone[..count]
                .iter()
                .map(|s| Stone::new(s.x, s.length, s.height))
                .collect(),
            stone_width_m: self.stone_width,
            floor_z_m: self.floor_z,
            friction_mu: self.friction_mu,
            payload: Payload3d {
                mass_kg: self.payload_mass,
                position_m: [self.payload_x, self.payload_z],
            },
            trunk_com_offset_m: [self.trunk_com_offset_x, self.trunk_com_offset_y],
            joint_damping_n_m_s_per_rad: self.joint_damping,
            joint_armature_kg_m2: self.joint_armature,
            joint_frictionloss_n_m: self.joint_frictionloss,
            internal_step_s: self.internal_step,
            integrator,
            initial: InitialPose3d {
                joint_angles_rad: [
                    self.init_q_front_hip,
                    self.init_q_front_knee,
                    self.init_q_rear_hip,
                    self.init_q_rear_knee,
                ],
                pitch_rad: self.init_pitch,
                yaw_rad: self.init_yaw,
                x_m: (!self.init_on_first_stone).then_some(self.init_x),
                y_m: self.init_y,
                foot_clearance_m: self.init_foot_clearance,
            },
            sagittal_lock: self.sagittal_lock,
            sensor_noise: SensorNoise {
                // The seed's bits as they are: any Integer is a valid seed.
                seed: u64::from(self.noise_seed as u32),
                joint_angle_std_rad: self.joint_noise_std,
                joint_rate_std_rad_s: self.joint_rate_noise_std,
                gyro_std_rad_s: self.imu_gyro_noise_std,
                accel_std_m_s2: self.imu_acc_noise_std,
            },
        };
        config.validate().map_err(|e| plant_error(&e))?;
        Ok(config)
    }
}

/// A plant error in the FMU's own variable names where they map one to one.
pub(crate) fn plant_error(e: &Plant3dError) -> String {
    let text = e.to_string();
    // The configuration names fields by path; map the ones a user sets through the FMU.
    const RENAMES: [(&str, &str); 22] = [
        (
            "`stones` must hold",
            "parameter 'stone_count': the stones must be",
        ),
        ("stones[", "stone["),
        ("].x_start_m", "].x"),
        ("].length_m", "].length"),
        ("].top_z_m", "].height"),
        ("floor_z_m", "floor_z"),
        ("stone_width_m", "stone_width"),
        ("payload.mass_kg", "payload_mass"),
        ("payload.position_m[0]", "payload_x"),
        ("payload.position_m[1]", "payload_z"),
        ("trunk_com_offset_m[0]", "trunk_com_offset_x"),
        ("trunk_com_offset_m[1]", "trunk_com_offset_y"),
        ("joint_damping_n_m_s_per_rad", "joint_damping"),
        ("joint_armature_kg_m2", "joint_armature"),
        ("joint_frictionloss_n_m", "joint_frictionloss"),
        ("internal_step_s", "internal_step"),
        ("initial.pitch_rad", "init_pitch"),
        ("initial.yaw_rad", "init_yaw"),
        ("initial.x_m", "init_x"),
        ("initial.y_m", "init_y"),
        ("initial.foot_clearance_m", "init_foot_clearance"),
        ("sagittal_lock", "sagittal_lock"),
    ];
    RENAMES
        .iter()
        .fold(text, |t, (from, to)| t.replace(from, to))
        .replace('`', "'")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_fmu_parameter() {
        let mut p = FmuParams::default();
        assert!(p.plant_config().is_ok());
        p.stone_count = 2;
        p.stone[1].x = 0.5;
        p.stone[1].length = 0.3;
        let e = p.plant_config().expect_err("overlap");
        assert!(e.contains("'stone[1].x'") && e.contains("overlaps"), "{e}");
        p.stone[1].x = 1.2;
        p.stone[1].length = 0.0;
        let e = p.plant_config().expect_err("length");
        assert!(e.contains("'stone[1].length'"), "{e}");
        let p = FmuParams {
            integrator: "Verlet".into(),
            ..FmuParams::default()
        };
        let e = p.plant_config().expect_err("integrator");
        assert!(
            e.contains("'integrator'") && e.contains("implicitfast"),
            "{e}"
        );
        let p = FmuParams {
            stone_width: 0.0,
            ..FmuParams::default()
        };
        let e = p.plant_config().expect_err("width");
        assert!(e.contains("'stone_width'"), "{e}");
        let mut p = FmuParams::default();
        p.stone[0].height = -2.0;
        let e = p.plant_config().expect_err("below floor");
        assert!(
            e.contains("'stone[0].height'") && e.contains("'floor_z'"),
            "{e}"
        );
    }
}

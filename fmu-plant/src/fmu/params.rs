//! The FMU's parameters as the modelDescription names them, and their translation into a
//! [`PlantConfig`]. Errors from the physics crate name its own fields; here they are renamed to
//! the FMU variables a user actually set.

use a1_model::{Drivetrain, Payload, PlantParams};

use crate::{
    ContactParams, InitialPose, PlantConfig, PlantError, SensorNoise, Stone, Terrain, TerrainError,
};

/// Stone capacity of the FMU interface: the length of the `stone[i]` array in `A1Plant.xml`.
pub const STONE_CAPACITY: usize = super::md::array_len::STONE;

/// Every parameter, as set through fmi2SetXXX: the struct generated from `A1Plant.xml`
/// (`model_description::codegen`), so a new parameter is an XML edit and a use in
/// [`FmuParams::plant_config`].
pub(crate) use super::md::Parameters as FmuParams;

impl FmuParams {
    /// The plant configuration these parameters describe; errors name the FMU variable.
    pub(crate) fn plant_config(&self) -> Result<PlantConfig, String> {
        let count = usize::try_from(self.stone_count)
            .ok()
            .filter(|&n| (1..=STONE_CAPACITY).contains(&n))
            .ok_or_else(|| {
                format!(
                    "parameter 'stone_count' = {} must be between 1 and {STONE_CAPACITY}",
                    self.stone_count
                )
            })?;
        let stones: Vec<Stone> = self.stone[..count]
            .iter()
            .map(|s| Stone::new(s.x, s.length, s.height))
            .collect();
        let terrain = Terrain::with_floor(&stones, self.floor_z).map_err(terrain_error)?;
        let params = PlantParams {
            payload: Payload {
                mass_kg: self.payload_mass,
                position_m: [self.payload_x, self.payload_z],
                iyy_kg_m2: 0.0,
            },
            drivetrain: Drivetrain {
                damping_n_m_s_per_rad: self.joint_damping,
                armature_kg_m2: self.joint_armature,
                coulomb_friction_n_m: self.joint_friction,
            },
            ..PlantParams::nominal()
        };
        let contact = ContactParams {
            stiffness_n_per_m_pow: self.contact_stiffness,
            exponent: self.contact_exponent,
            dissipation_s_per_m: self.contact_dissipation,
            friction_coefficient: self.friction_mu,
            tangential_stiffness_n_per_m: self.contact_tangential_stiffness,
            tangential_damping_n_s_per_m: self.contact_tangential_damping,
        };
        Ok(PlantConfig {
            params,
            terrain,
            contact,
            internal_step_s: self.internal_step,
            initial: InitialPose {
                joint_angles_rad: [
                    self.init_q_front_hip,
                    self.init_q_front_knee,
                    self.init_q_rear_hip,
                    self.init_q_rear_knee,
                ],
                pitch_rad: self.init_pitch,
                x_m: (!self.init_on_first_stone).then_some(self.init_x),
                foot_clearance_m: self.init_foot_clearance,
            },
            sensor_noise: SensorNoise {
                // The seed's bits as they are: any Integer is a valid seed.
                seed: u64::from(self.noise_seed as u32),
                joint_angle_std_rad: self.joint_noise_std,
                joint_rate_std_rad_s: self.joint_rate_noise_std,
                gyro_std_rad_s: self.imu_gyro_noise_std,
                accel_std_m_s2: self.imu_acc_noise_std,
            },
            ..PlantConfig::default()
        })
    }
}

/// A terrain error in the FMU's own variable names.
fn terrain_error(e: TerrainError) -> String {
    match e {
        TerrainError::NonPositiveLength { index, value } => {
            format!("parameter 'stone[{index}].length' must be > 0, got {value}")
        }
        TerrainError::TopBelowFloor { index, top, floor } => format!(
            "parameter 'stone[{index}].height' = {top} must be above 'floor_z' = {floor}"
        ),
        TerrainError::Overlap {
            index,
            x_start,
            previous_end,
        } => format!(
            "parameter 'stone[{index}].x' = {x_start} overlaps or precedes stone {} ending at {previous_end} ('stone[{}].x' + 'stone[{}].length'); stones must be sorted by x and must not overlap",
            index - 1,
            index - 1,
            index - 1
        ),
        other => format!("stone parameters ('stone[i].x', 'stone[i].length', 'stone[i].height'): {other}"),
    }
}

/// A plant construction error in the FMU's own variable names where they map one to one.
pub fn plant_error(e: &PlantError) -> String {
    let text = e.to_string();
    // The physics crate names fields by path; map the ones a user sets through the FMU.
    const RENAMES: [(&str, &str); 12] = [
        ("payload.mass_kg", "payload_mass"),
        ("payload.position_m", "payload_x / payload_z"),
        ("drivetrain.damping_n_m_s_per_rad", "joint_damping"),
        ("drivetrain.armature_kg_m2", "joint_armature"),
        ("drivetrain.coulomb_friction_n_m", "joint_friction"),
        ("contact.stiffness_n_per_m_pow", "contact_stiffness"),
        ("contact.exponent", "contact_exponent"),
        ("contact.dissipation_s_per_m", "contact_dissipation"),
        ("contact.friction_coefficient", "friction_mu"),
        (
            "contact.tangential_stiffness_n_per_m",
            "contact_tangential_stiffness",
        ),
        (
            "contact.tangential_damping_n_s_per_m",
            "contact_tangential_damping",
        ),
        ("internal_step_s", "internal_step"),
    ];
    RENAMES
        .iter()
        .fold(text, |t, (from, to)| t.replace(from, to))
}

#[cfg(test)]
mod tests {
    use super::super::md::VARIABLES;
    use super::*;

    #[test]
    fn every_parameter_is_a_field_and_the_state_encoding_round_trips() {
        use fmi2::export::{Decode, Decoder, Encoder};
        let mut p = FmuParams::default();
        for (k, v) in VARIABLES.iter().enumerate() {
            if v.causality != fmi2::vars::Causality::Parameter {
                continue;
            }
            match v.var_type {
                fmi2::vars::VarType::Real => {
                    let slot = p.real_mut(v.vr);
                    *slot.unwrap_or_else(|| panic!("{} has no field", v.name)) = 0.25 + k as f64;
                }
                fmi2::vars::VarType::Integer => {
                    let slot = p.integer_mut(v.vr);
                    *slot.unwrap_or_else(|| panic!("{} has no field", v.name)) = k as i32;
                }
                fmi2::vars::VarType::Boolean => {
                    let slot = p.boolean_mut(v.vr);
                    *slot.unwrap_or_else(|| panic!("{} has no field", v.name)) = k % 2 == 0;
                }
                _ => panic!("{}: a parameter type the plant does not have", v.name),
            }
        }
        let height = VARIABLES
            .iter()
            .find(|v| v.name == "stone[31].height")
            .map(|v| v.vr)
            .expect("stone[31].height");
        assert_eq!(p.real(height), Some(&p.stone[31].height));
        let mut e = Encoder::new();
        e.put(&p);
        let bytes = e.into_bytes();
        let mut d = Decoder::new(&bytes);
        assert_eq!(FmuParams::decode(&mut d), Ok(p));
        assert!(d.finish().is_ok());
    }

    #[test]
    fn stone_count_is_bounded_by_the_stone_array() {
        let v = VARIABLES
            .iter()
            .find(|v| v.name == "stone_count")
            .unwrap_or_else(|| panic!("stone_count is not in A1Plant.xml"));
        assert_eq!(v.max, Some(STONE_CAPACITY as f64));
    }
}

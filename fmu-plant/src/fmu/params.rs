//! The FMU's parameters as the modelDescription names them, and their translation into a
//! [`PlantConfig`]. Errors from the physics crate name its own fields; here they are renamed to
//! the FMU variables a user actually set.

use a1_model::{Drivetrain, Payload, PlantParams};

use super::md::vr;
use crate::{
    ContactParams, InitialPose, PlantConfig, PlantError, SensorNoise, Stone, Terrain, TerrainError,
};

/// Stone capacity of the FMU interface: the length of the `stone[i]` array in `A1Plant.xml`.
pub const STONE_CAPACITY: usize = super::md::array_len::STONE;

/// `stone[i].x`, `.length`, `.height` are consecutive Real value references, stone after
/// stone (checked against the generated table by a test).
pub const STONE_FIELDS: u32 = 3;

/// Every parameter, as set through fmi2SetXXX.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FmuParams {
    pub(crate) stone_count: i32,
    /// `[x, length, height]` per stone (m).
    pub(crate) stones: [[f64; 3]; STONE_CAPACITY],
    pub(crate) floor_z: f64,
    pub(crate) payload_mass: f64,
    pub(crate) payload_x: f64,
    pub(crate) payload_z: f64,
    pub(crate) friction_mu: f64,
    pub(crate) contact_stiffness: f64,
    pub(crate) contact_exponent: f64,
    pub(crate) contact_dissipation: f64,
    pub(crate) contact_tangential_stiffness: f64,
    pub(crate) contact_tangential_damping: f64,
    pub(crate) joint_damping: f64,
    pub(crate) joint_armature: f64,
    pub(crate) joint_friction: f64,
    /// `[front hip, front knee, rear hip, rear knee]` (rad).
    pub(crate) init_q: [f64; 4],
    pub(crate) init_pitch: f64,
    pub(crate) init_on_first_stone: bool,
    pub(crate) init_x: f64,
    pub(crate) init_foot_clearance: f64,
    pub(crate) internal_step: f64,
    pub(crate) noise_seed: i32,
    pub(crate) joint_noise_std: f64,
    pub(crate) joint_rate_noise_std: f64,
    pub(crate) imu_gyro_noise_std: f64,
    pub(crate) imu_acc_noise_std: f64,
}

impl Default for FmuParams {
    /// Placeholders only: the export glue applies the XML's start values right after
    /// instantiation, so these are never simulated.
    fn default() -> Self {
        Self {
            stone_count: 0,
            stones: [[0.0; 3]; STONE_CAPACITY],
            floor_z: 0.0,
            payload_mass: 0.0,
            payload_x: 0.0,
            payload_z: 0.0,
            friction_mu: 0.0,
            contact_stiffness: 0.0,
            contact_exponent: 0.0,
            contact_dissipation: 0.0,
            contact_tangential_stiffness: 0.0,
            contact_tangential_damping: 0.0,
            joint_damping: 0.0,
            joint_armature: 0.0,
            joint_friction: 0.0,
            init_q: [0.0; 4],
            init_pitch: 0.0,
            init_on_first_stone: true,
            init_x: 0.0,
            init_foot_clearance: 0.0,
            internal_step: 0.0,
            noise_seed: 0,
            joint_noise_std: 0.0,
            joint_rate_noise_std: 0.0,
            imu_gyro_noise_std: 0.0,
            imu_acc_noise_std: 0.0,
        }
    }
}

/// The stone and field of a stone parameter's value reference.
fn stone_slot(r: u32) -> Option<(usize, usize)> {
    let first = vr::STONE_0_X;
    let last = first + STONE_CAPACITY as u32 * STONE_FIELDS;
    (first..last).contains(&r).then(|| {
        (
            ((r - first) / STONE_FIELDS) as usize,
            ((r - first) % STONE_FIELDS) as usize,
        )
    })
}

const INIT_Q: [u32; 4] = [
    vr::INIT_Q_FRONT_HIP,
    vr::INIT_Q_FRONT_KNEE,
    vr::INIT_Q_REAR_HIP,
    vr::INIT_Q_REAR_KNEE,
];

/// One match for both the shared and the mutable accessor: `real_slot!(p, r)` or
/// `real_slot!(p, r, mut)`.
macro_rules! real_slot {
    ($p:expr, $r:expr $(, $m:tt)?) => {{
        let r = $r;
        if let Some((i, f)) = stone_slot(r) {
            Some(&$($m)? $p.stones[i][f])
        } else if let Some(j) = INIT_Q.iter().position(|&v| v == r) {
            Some(&$($m)? $p.init_q[j])
        } else {
            match r {
                vr::FLOOR_Z => Some(&$($m)? $p.floor_z),
                vr::PAYLOAD_MASS => Some(&$($m)? $p.payload_mass),
                vr::PAYLOAD_X => Some(&$($m)? $p.payload_x),
                vr::PAYLOAD_Z => Some(&$($m)? $p.payload_z),
                vr::FRICTION_MU => Some(&$($m)? $p.friction_mu),
                vr::CONTACT_STIFFNESS => Some(&$($m)? $p.contact_stiffness),
                vr::CONTACT_EXPONENT => Some(&$($m)? $p.contact_exponent),
                vr::CONTACT_DISSIPATION => Some(&$($m)? $p.contact_dissipation),
                vr::CONTACT_TANGENTIAL_STIFFNESS => Some(&$($m)? $p.contact_tangential_stiffness),
                vr::CONTACT_TANGENTIAL_DAMPING => Some(&$($m)? $p.contact_tangential_damping),
                vr::JOINT_DAMPING => Some(&$($m)? $p.joint_damping),
                vr::JOINT_ARMATURE => Some(&$($m)? $p.joint_armature),
                vr::JOINT_FRICTION => Some(&$($m)? $p.joint_friction),
                vr::INIT_PITCH => Some(&$($m)? $p.init_pitch),
                vr::INIT_X => Some(&$($m)? $p.init_x),
                vr::INIT_FOOT_CLEARANCE => Some(&$($m)? $p.init_foot_clearance),
                vr::JOINT_NOISE_STD => Some(&$($m)? $p.joint_noise_std),
                vr::JOINT_RATE_NOISE_STD => Some(&$($m)? $p.joint_rate_noise_std),
                vr::IMU_GYRO_NOISE_STD => Some(&$($m)? $p.imu_gyro_noise_std),
                vr::IMU_ACC_NOISE_STD => Some(&$($m)? $p.imu_acc_noise_std),
                vr::INTERNAL_STEP => Some(&$($m)? $p.internal_step),
                _ => None,
            }
        }
    }};
}

impl FmuParams {
    /// The Real parameter `r`, or `None` if `r` is not a Real parameter.
    pub fn real_mut(&mut self, r: u32) -> Option<&mut f64> {
        real_slot!(self, r, mut)
    }

    /// Reads a Real parameter.
    pub fn real(&self, r: u32) -> Option<f64> {
        real_slot!(self, r).copied()
    }

    /// The plant configuration these parameters describe; errors name the FMU variable.
    pub fn to_config(&self) -> Result<PlantConfig, String> {
        let count = usize::try_from(self.stone_count)
            .ok()
            .filter(|&n| (1..=STONE_CAPACITY).contains(&n))
            .ok_or_else(|| {
                format!(
                    "parameter 'stone_count' = {} must be between 1 and {STONE_CAPACITY}",
                    self.stone_count
                )
            })?;
        let stones: Vec<Stone> = self.stones[..count]
            .iter()
            .map(|s| Stone::new(s[0], s[1], s[2]))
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
                joint_angles_rad: self.init_q,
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
    fn stone_value_references_follow_the_documented_layout() {
        for i in 0..STONE_CAPACITY {
            for (f, field) in ["x", "length", "height"].iter().enumerate() {
                let name = format!("stone[{i}].{field}");
                let v = VARIABLES
                    .iter()
                    .find(|v| v.name == name)
                    .unwrap_or_else(|| panic!("{name} is not in A1Plant.xml"));
                assert_eq!(stone_slot(v.vr), Some((i, f)), "{name}");
            }
        }
        assert_eq!(vr::STONE_0_X.checked_sub(1).and_then(stone_slot), None);
        assert_eq!(stone_slot(vr::STONE_0_X + 96), None);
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

//! What defines a 3D plant instance, its defaults and their checks.

use a1_model::terrain::Stone;

use crate::error::Plant3dError;
use crate::noise::SensorNoise;

/// Most stones a plant can have: the FMU's `stone[i]` parameter array in `A1Plant3D.xml`.
pub const MAX_STONES: usize = crate::fmu::STONE_CAPACITY;

/// Default MuJoCo timestep (s): 0.5 ms resolves Menagerie's foot contact (its solimp width
/// 0.031 and MuJoCo's default solref time constant 0.02 s need a step well below 10 ms) and
/// keeps a 1 ms communication step at two MuJoCo steps.
pub const DEFAULT_INTERNAL_STEP_S: f64 = 5.0e-4;

/// Default viscous joint damping (N m s/rad). Menagerie's 2 N m s/rad (1 on abduction) is a
/// stand-in that keeps its kp = 100 position servos calm, not a measured loss: at the 20 rad/s
/// of a jump it would cost 40 N m, more than the 33.5 N m a motor has, so the robot of the paper
/// could not jump. 0.1 N m s/rad is the order of a geared drive's viscous loss (2 N m at
/// 20 rad/s, 6 % of the peak torque); the Coulomb part stays Menagerie's `frictionloss` 0.2 N m.
pub const DEFAULT_JOINT_DAMPING_N_M_S_PER_RAD: f64 = 0.1;

/// Menagerie's joint armature (kg m²).
pub const DEFAULT_JOINT_ARMATURE_KG_M2: f64 = 0.01;

/// Menagerie's joint `frictionloss` (N m).
pub const DEFAULT_JOINT_FRICTIONLOSS_N_M: f64 = 0.2;

/// Default stone width along y (m), centred on y = 0.
pub const DEFAULT_STONE_WIDTH_M: f64 = 1.0;

/// Default floor height (m): far below the stones, so a missed stone is a fall.
pub const DEFAULT_FLOOR_Z_M: f64 = -1.0;

/// Default foot–stone friction coefficient (Menagerie's foot friction, and A1Plant's default).
pub const DEFAULT_FRICTION_MU: f64 = 0.8;

/// MuJoCo's integrators as the FMU's `integrator` parameter names them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Integrator {
    /// Semi-implicit Euler (`Euler`), implicit in the joint damping.
    Euler,
    /// Fourth-order Runge–Kutta (`RK4`).
    Rk4,
    /// Implicit in velocity (`implicit`).
    Implicit,
    /// Implicit in velocity without the Coriolis terms (`implicitfast`), MuJoCo's recommendation
    /// for robots.
    #[default]
    ImplicitFast,
}

impl Integrator {
    /// Every integrator with its MJCF name.
    pub const ALL: [(Self, &'static str); 4] = [
        (Self::Euler, "Euler"),
        (Self::Rk4, "RK4"),
        (Self::Implicit, "implicit"),
        (Self::ImplicitFast, "implicitfast"),
    ];

    /// The integrator of its MJCF name (case-sensitive, as MJCF).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(_, n)| *n == name).map(|(i, _)| *i)
    }

    /// Its MJCF name.
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(i, _)| *i == self)
            .map_or("implicitfast", |(_, n)| n)
    }
}

/// The payload welded to the trunk (paper Case III).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Payload3d {
    /// Mass (kg); 0 adds nothing.
    pub mass_kg: f64,
    /// CoM in the trunk frame `(x, z)` (m), on the mid-plane y = 0.
    pub position_m: [f64; 2],
}

/// The start pose: A1Plant's `init_*` parameters plus yaw and y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialPose3d {
    /// `[front hip, front knee, rear hip, rear knee]` (rad), left and right alike; abduction 0.
    pub joint_angles_rad: [f64; 4],
    /// Trunk pitch (rad, ZYX Euler).
    pub pitch_rad: f64,
    /// Trunk yaw (rad, ZYX Euler).
    pub yaw_rad: f64,
    /// Trunk-origin x (m); `None` centres the feet (in x) on the first stone.
    pub x_m: Option<f64>,
    /// Trunk-origin y (m).
    pub y_m: f64,
    /// Gap between the lowest foot sphere and the first stone's top (m); 0 = touching.
    pub foot_clearance_m: f64,
}

impl Default for InitialPose3d {
    /// Menagerie's `home` keyframe pose (thigh 0.9, calf −1.8 rad), feet touching stone 0.
    fn default() -> Self {
        Self {
            joint_angles_rad: [0.9, -1.8, 0.9, -1.8],
            pitch_rad: 0.0,
            yaw_rad: 0.0,
            x_m: None,
            y_m: 0.0,
            foot_clearance_m: 0.0,
        }
    }
}

/// Everything that defines a [`crate::Plant3d`].
#[derive(Clone, Debug, PartialEq)]
pub struct Plant3dConfig {
    /// Stepping stones, sorted by x, not overlapping; each a box from [`Self::floor_z_m`] up to
    /// its top, [`Self::stone_width_m`] wide and centred on y = 0.
    pub stones: Vec<Stone>,
    /// Stone width along y (m).
    pub stone_width_m: f64,
    /// Floor height (m); any robot geom touching it latches `fallen`.
    pub floor_z_m: f64,
    /// Foot–stone (and foot–floor) sliding friction coefficient.
    pub friction_mu: f64,
    /// Payload welded to the trunk.
    pub payload: Payload3d,
    /// Added to Menagerie's trunk CoM `(x, y)` (m).
    pub trunk_com_offset_m: [f64; 2],
    /// Viscous damping of every joint (N m s/rad).
    pub joint_damping_n_m_s_per_rad: f64,
    /// Armature of every joint (kg m²).
    pub joint_armature_kg_m2: f64,
    /// Coulomb friction (MuJoCo `frictionloss`) of every joint (N m).
    pub joint_frictionloss_n_m: f64,
    /// MuJoCo timestep (s).
    pub internal_step_s: f64,
    /// MuJoCo integrator.
    pub integrator: Integrator,
    /// Start pose.
    pub initial: InitialPose3d,
    /// Diagnosis: the trunk welded to a carrier that only slides in x and z and turns about y
    /// (a planarizing boom), so the lateral, roll and yaw freedoms are locked while the legs,
    /// abduction included, stay free. Needs a zero start yaw.
    pub sagittal_lock: bool,
    /// Sensor noise the FMU adds to its outputs (the plant's [`crate::Truth3d`] is exact).
    pub sensor_noise: SensorNoise,
}

impl Default for Plant3dConfig {
    /// A1Plant's default course (one 1.5 m stone from x = −0.5 m, top at z = 0) and the
    /// defaults of `A1Plant3D.xml`.
    fn default() -> Self {
        Self {
            stones: vec![Stone::new(-0.5, 1.5, 0.0)],
            stone_width_m: DEFAULT_STONE_WIDTH_M,
            floor_z_m: DEFAULT_FLOOR_Z_M,
            friction_mu: DEFAULT_FRICTION_MU,
            payload: Payload3d::default(),
            trunk_com_offset_m: [0.0; 2],
            joint_damping_n_m_s_per_rad: DEFAULT_JOINT_DAMPING_N_M_S_PER_RAD,
            joint_armature_kg_m2: DEFAULT_JOINT_ARMATURE_KG_M2,
            joint_frictionloss_n_m: DEFAULT_JOINT_FRICTIONLOSS_N_M,
            internal_step_s: DEFAULT_INTERNAL_STEP_S,
            integrator: Integrator::default(),
            initial: InitialPose3d::default(),
            sagittal_lock: false,
            sensor_noise: SensorNoise::default(),
        }
    }
}

fn finite(name: &str, v: f64) -> Result<(), Plant3dError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Plant3dError::Config(format!(
            "`{name}` must be finite, got {v}"
        )))
    }
}

fn positive(name: &str, v: f64) -> Result<(), Plant3dError> {
    finite(name, v)?;
    if v > 0.0 {
        Ok(())
    } else {
        Err(Plant3dError::Config(format!(
            "`{name}` must be > 0, got {v}"
        )))
    }
}

fn non_negative(name: &str, v: f64) -> Result<(), Plant3dError> {
    finite(name, v)?;
    if v >= 0.0 {
        Ok(())
    } else {
        Err(Plant3dError::Config(format!(
            "`{name}` must be >= 0, got {v}"
        )))
    }
}

impl Plant3dConfig {
    /// Checks every field; errors name it (`stones[2].x_start_m`, `internal_step_s`, ...).
    pub fn validate(&self) -> Result<(), Plant3dError> {
        if self.stones.is_empty() || self.stones.len() > MAX_STONES {
            return Err(Plant3dError::Config(format!(
                "`stones` must hold 1 to {MAX_STONES} stones, got {}",
                self.stones.len()
            )));
        }
        finite("floor_z_m", self.floor_z_m)?;
        for (i, s) in self.stones.iter().enumerate() {
            finite(&format!("stones[{i}].x_start_m"), s.x_start_m)?;
            positive(&format!("stones[{i}].length_m"), s.length_m)?;
            finite(&format!("stones[{i}].top_z_m"), s.top_z_m)?;
            if s.top_z_m <= self.floor_z_m {
                return Err(Plant3dError::Config(format!(
                    "`stones[{i}].top_z_m` = {} must be above `floor_z_m` = {}",
                    s.top_z_m, self.floor_z_m
                )));
            }
            if i > 0 && s.x_start_m < self.stones[i - 1].x_end_m() {
                return Err(Plant3dError::Config(format!(
                    "`stones[{i}].x_start_m` = {} overlaps or precedes stones[{}] ending at {} \
                     (stones must be sorted by x and must not overlap)",
                    s.x_start_m,
                    i - 1,
                    self.stones[i - 1].x_end_m()
                )));
            }
        }
        positive("stone_width_m", self.stone_width_m)?;
        non_negative("friction_mu", self.friction_mu)?;
        non_negative("payload.mass_kg", self.payload.mass_kg)?;
        finite("payload.position_m[0]", self.payload.position_m[0])?;
        finite("payload.position_m[1]", self.payload.position_m[1])?;
        finite("trunk_com_offset_m[0]", self.trunk_com_offset_m[0])?;
        finite("trunk_com_offset_m[1]", self.trunk_com_offset_m[1])?;
        non_negative(
            "joint_damping_n_m_s_per_rad",
            self.joint_damping_n_m_s_per_rad,
        )?;
        non_negative("joint_armature_kg_m2", self.joint_armature_kg_m2)?;
        non_negative("joint_frictionloss_n_m", self.joint_frictionloss_n_m)?;
        positive("internal_step_s", self.internal_step_s)?;
        for (k, a) in self.initial.joint_angles_rad.iter().enumerate() {
            finite(&format!("initial.joint_angles_rad[{k}]"), *a)?;
        }
        finite("initial.pitch_rad", self.initial.pitch_rad)?;
        finite("initial.yaw_rad", self.initial.yaw_rad)?;
        if self.sagittal_lock && self.initial.yaw_rad != 0.0 {
            return Err(Plant3dError::Config(format!(
                "`initial.yaw_rad` = {} must be 0 with `sagittal_lock` (the carrier holds the \
                 trunk in the x-z plane)",
                self.initial.yaw_rad
            )));
        }
        if let Some(x) = self.initial.x_m {
            finite("initial.x_m", x)?;
        }
        finite("initial.y_m", self.initial.y_m)?;
        non_negative("initial.foot_clearance_m", self.initial.foot_clearance_m)?;
        let n = &self.sensor_noise;
        for (name, v) in [
            ("sensor_noise.joint_angle_std_rad", n.joint_angle_std_rad),
            ("sensor_noise.joint_rate_std_rad_s", n.joint_rate_std_rad_s),
            ("sensor_noise.gyro_std_rad_s", n.gyro_std_rad_s),
            ("sensor_noise.accel_std_m_s2", n.accel_std_m_s2),
        ] {
            non_negative(name, v)?;
        }
        Ok(())
    }

    /// The lowest stone top (m): a trunk origin below it has fallen.
    pub fn lowest_top_z_m(&self) -> f64 {
        self.stones
            .iter()
            .map(|s| s.top_z_m)
            .fold(f64::INFINITY, f64::min)
    }
}

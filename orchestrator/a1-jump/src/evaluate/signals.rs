//! The names of the signals the evaluation reads, in one place. They follow the interfaces of
//! issue 3 (A1Plant) and issue 6 (A1JumpMPC) as written in `scenarios/a1_jumping`; if an
//! FMU names a signal differently, this file and the SSD are what change.

/// Per-foot signals are `[front, rear]`.
pub const FEET: [&str; 2] = ["front", "rear"];

/// A1Plant outputs.
pub mod plant {
    /// Foot touching the terrain (Boolean).
    pub const CONTACT: [&str; 2] = ["contact_front", "contact_rear"];
    /// Foot sphere centre x in the world (Real, m).
    pub const FOOT_X: [&str; 2] = ["foot_front_x", "foot_rear_x"];
    /// Index of the stone each foot stands on, -1 if none (Integer).
    pub const STONE: [&str; 2] = ["stone_front", "stone_rear"];
    /// A knee, hip or the trunk touched the terrain (Boolean).
    pub const COLLISION: &str = "collision";
    /// Latched fall (Boolean).
    pub const FALLEN: &str = "fallen";
    /// Trunk velocity (Real, m/s) and pitch rate (rad/s), for "standing still".
    pub const BASE_VX: &str = "base_vx";
    /// Trunk vertical velocity (Real, m/s).
    pub const BASE_VZ: &str = "base_vz";
    /// Trunk pitch rate (Real, rad/s).
    pub const PITCH_RATE: &str = "base_pitch_rate";
    /// Per-motor torque inputs (Real, N m).
    pub const TORQUE: [&str; 4] = [
        "tau_front_hip",
        "tau_front_knee",
        "tau_rear_hip",
        "tau_rear_knee",
    ];
}

/// A1Plant3D's outputs beyond A1Plant's (which it has too, as sagittal projections), and
/// the parameter the sideways rule needs. Their presence is what makes a run 3D.
pub mod plant_3d {
    /// Per foot, FR, FL, RR, RL (`evaluate::FEET_3D`): in contact (Boolean).
    pub const CONTACT: [&str; 4] = ["contact_FR", "contact_FL", "contact_RR", "contact_RL"];
    /// Foot centre x in the world (Real, m).
    pub const FOOT_X: [&str; 4] = ["foot_FR_x", "foot_FL_x", "foot_RR_x", "foot_RL_x"];
    /// Foot centre y in the world (Real, m).
    pub const FOOT_Y: [&str; 4] = ["foot_FR_y", "foot_FL_y", "foot_RR_y", "foot_RL_y"];
    /// Index of the stone each foot stands on, -1 if none (Integer).
    pub const STONE: [&str; 4] = ["stone_FR", "stone_FL", "stone_RR", "stone_RL"];
    /// Trunk y (Real, m).
    pub const BASE_Y: &str = "base_y";
    /// Trunk lateral velocity (Real, m/s).
    pub const BASE_VY: &str = "base_vy";
    /// Trunk roll, ZYX Euler (Real, rad).
    pub const ROLL: &str = "base_roll";
    /// Trunk yaw, ZYX Euler (Real, rad).
    pub const YAW: &str = "base_yaw";
    /// Roll rate (Real, rad/s).
    pub const ROLL_RATE: &str = "base_roll_rate";
    /// Yaw rate (Real, rad/s).
    pub const YAW_RATE: &str = "base_yaw_rate";
    /// Width of every stone across y (Real parameter, m), the stones centred on y = 0.
    pub const STONE_WIDTH: &str = "stone_width";

    /// Every name above: a plant with all of them is judged in 3D.
    pub const ALL: [&str; 23] = [
        CONTACT[0],
        CONTACT[1],
        CONTACT[2],
        CONTACT[3],
        FOOT_X[0],
        FOOT_X[1],
        FOOT_X[2],
        FOOT_X[3],
        FOOT_Y[0],
        FOOT_Y[1],
        FOOT_Y[2],
        FOOT_Y[3],
        STONE[0],
        STONE[1],
        STONE[2],
        STONE[3],
        BASE_Y,
        BASE_VY,
        ROLL,
        YAW,
        ROLL_RATE,
        YAW_RATE,
        STONE_WIDTH,
    ];
}

/// A1JumpMPC outputs.
pub mod mpc {
    /// f*_MPC per foot, world frame (Real, N): `[(Fx, Fz) front, (Fx, Fz) rear]`.
    pub const FORCE: [(&str, &str); 2] = [("f_front_x", "f_front_z"), ("f_rear_x", "f_rear_z")];
    /// Wall time of the last QP solve (Real, ms).
    pub const SOLVE_TIME_MS: &str = "solve_time_ms";
}

//! What a 3D plant (A1Plant3D) adds to the evaluation: its four feet, and the trunk's
//! lateral motion, which a planar robot cannot have and a planar controller does not
//! correct (drift in y, yaw, roll).

use serde::Serialize;

use super::{PlantSample, Touchdown};

/// The 3D plant's feet, in the order of every per-foot array: the front pair, then the rear.
pub const FEET_3D: [&str; 4] = ["FR", "FL", "RR", "RL"];

/// One foot of a 3D plant at one tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Foot3D {
    /// In contact with the terrain.
    pub contact: bool,
    /// Foot centre x in the world (m).
    pub x: f64,
    /// Foot centre y in the world (m); the stones are centred on y = 0.
    pub y: f64,
    /// The plant stone it stands on, -1 for none.
    pub stone: i32,
}

/// A 3D plant's signals at one of its ticks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantSample3D {
    /// The signals a planar plant has too (time, flags, trunk velocity, pitch rate, torques);
    /// its two-foot fields are not read: the four feet are.
    pub planar: PlantSample,
    /// FR, FL, RR, RL.
    pub feet: [Foot3D; 4],
    /// Trunk y (m).
    pub base_y: f64,
    /// Trunk lateral velocity (m/s).
    pub base_vy: f64,
    /// Trunk roll (rad, ZYX Euler).
    pub roll: f64,
    /// Trunk yaw (rad, ZYX Euler).
    pub yaw: f64,
    /// Roll rate (rad/s).
    pub roll_rate: f64,
    /// Yaw rate (rad/s).
    pub yaw_rate: f64,
    /// The plant's `stone_width` parameter (m): every stone spans y in ±stone_width / 2.
    pub stone_width: f64,
}

/// The lateral motion of a 3D run (summary.json `three_d`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Motion3D {
    /// The plant's stone width (m), read at its first tick.
    pub stone_width_m: f64,
    /// Largest |trunk y| over the run (m).
    pub max_abs_base_y_m: f64,
    /// Trunk y at the end (m).
    pub final_base_y_m: f64,
    /// Largest |yaw| over the run (rad).
    pub max_abs_yaw_rad: f64,
    /// Yaw at the end (rad).
    pub final_yaw_rad: f64,
    /// Largest |roll| over the run (rad).
    pub max_abs_roll_rad: f64,
    /// Roll at the end (rad).
    pub final_roll_rad: f64,
    /// First tick with a non-foot contact (s), also after the run's first failure.
    pub first_non_foot_contact_s: Option<f64>,
    /// Largest |y| of a foot at its first touchdown after a flight (m), if any.
    pub max_abs_foot_y_at_touchdown_m: Option<f64>,
}

/// |x| of the largest magnitude; a NaN wins, so a diverged run does not look calm.
pub(super) fn largest_abs<const N: usize>(v: [f64; N]) -> f64 {
    v.iter().fold(0.0, |m: f64, x| {
        if m.is_nan() || x.is_nan() {
            f64::NAN
        } else {
            m.max(x.abs())
        }
    })
}

/// Accumulates [`Motion3D`] tick by tick.
#[derive(Clone, Debug)]
pub(super) struct MotionStats {
    stone_width_m: f64,
    max_abs: [f64; 3],
    last: [f64; 3],
    first_contact: Option<f64>,
}

impl MotionStats {
    pub(super) fn new(stone_width_m: f64) -> MotionStats {
        MotionStats {
            stone_width_m,
            max_abs: [0.0; 3],
            last: [f64::NAN; 3],
            first_contact: None,
        }
    }

    /// Half the stone width (m): how far from y = 0 a foot centre may land.
    pub(super) fn half_width_m(&self) -> f64 {
        self.stone_width_m / 2.0
    }

    pub(super) fn add(&mut self, s: &PlantSample3D) {
        let now = [s.base_y, s.yaw, s.roll];
        for (m, v) in self.max_abs.iter_mut().zip(now) {
            *m = largest_abs([*m, v]);
        }
        self.last = now;
        if s.planar.collision && self.first_contact.is_none() {
            self.first_contact = Some(s.planar.time);
        }
    }

    pub(super) fn finish(self, touchdowns: &[Touchdown]) -> Motion3D {
        let ys: Vec<f64> = touchdowns.iter().filter_map(|t| t.y_m).collect();
        Motion3D {
            stone_width_m: self.stone_width_m,
            max_abs_base_y_m: self.max_abs[0],
            final_base_y_m: self.last[0],
            max_abs_yaw_rad: self.max_abs[1],
            final_yaw_rad: self.last[1],
            max_abs_roll_rad: self.max_abs[2],
            final_roll_rad: self.last[2],
            first_non_foot_contact_s: self.first_contact,
            max_abs_foot_y_at_touchdown_m: (!ys.is_empty())
                .then(|| ys.iter().fold(0.0, |m, y| largest_abs([m, *y]))),
        }
    }
}

//! Trunk impedance between MPC solves (a departure from the paper).
//!
//! The MPC corrects the reference forces at 30 Hz, and its correction is held for up to
//! 33 ms. A landing lasts about as long: after a weak take-off the trunk arrives a few
//! centimetres lower and some tenths of a metre per second faster downwards than planned,
//! the landing legs fold along the planned (folding) joint reference, and the next MPC
//! solve comes when the front knee is already near the stone. This adds, at the tracker's
//! 1 kHz, a vertical force on the legs in contact that pushes the trunk back towards its
//! reference height and pitch:
//!
//! `f_z = clamp(k_z (z_ref − z) + d_z (ż_ref − ż), 0, f_max)`, split equally between the
//! legs in contact, and with both feet down `±clamp((k_θ (θ − θ_ref) + d_θ (θ̇ − θ̇_ref)) / ℓ,
//! −f_θ, f_θ)` on the front / rear foot (`ℓ` the measured distance between the contact
//! points; θ positive nose down, so a trunk pitched further down than planned gets more
//! front force).
//!
//! The height term only ever pushes up: pulling the trunk down towards a lower reference
//! would unload feet the MPC has just loaded (a two-sided term lands fewer courses). The
//! forces become joint torques as the MPC's do, through (10)'s
//! `−J_jᵀ f` ([`crate::feedforward::joint_torques_for_reaction`]). Only measured quantities
//! enter: the estimated trunk state and the reference; no stone height, payload or friction.

use crate::srb::{force_x_index, LegForces};

/// Gains and bounds of the trunk impedance (sagittal: both feet of a pair together).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrunkImpedance {
    /// Height stiffness `k_z` (N/m).
    pub kp_height_n_per_m: f64,
    /// Height damping `d_z` (N s/m).
    pub kd_height_n_s_per_m: f64,
    /// Largest upward force of the height term, summed over the feet (N).
    pub max_force_n: f64,
    /// Pitch stiffness `k_θ` (N m/rad).
    pub kp_pitch_n_m_per_rad: f64,
    /// Pitch damping `d_θ` (N m s/rad).
    pub kd_pitch_n_m_s_per_rad: f64,
    /// Largest force of the pitch term on each foot (N).
    pub max_pitch_force_n: f64,
}

impl Default for TrunkImpedance {
    /// 4000 N/m and 300 N s/m stop a trunk 3 cm low and 0.35 m/s fast with about 220 N
    /// (twice its weight) within the 400 N bound; the pitch term is small (at most 40 N per
    /// foot). Chosen on the hard Monte Carlo courses (docs/controller.md).
    fn default() -> Self {
        Self {
            kp_height_n_per_m: 4000.0,
            kd_height_n_s_per_m: 300.0,
            max_force_n: 400.0,
            kp_pitch_n_m_per_rad: 200.0,
            kd_pitch_n_m_s_per_rad: 10.0,
            max_pitch_force_n: 40.0,
        }
    }
}

/// The trunk's state against its reference, world frame (m, m/s, rad, rad/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrunkError {
    /// `z_ref − z`: positive when the trunk is lower than planned.
    pub height_m: f64,
    /// `ż_ref − ż`: positive when it moves down faster (or up slower) than planned.
    pub height_rate_m_s: f64,
    /// `θ − θ_ref`: positive when it is pitched further nose down than planned.
    pub pitch_rad: f64,
    /// `θ̇ − θ̇_ref`.
    pub pitch_rate_rad_s: f64,
}

/// The impedance's ground reactions on the robot (`[front x, front z, rear x, rear z]`, N)
/// for the legs `on` the ground whose contact points are `span_m` apart along x (front
/// minus rear; only used with both feet down).
pub fn trunk_forces(
    gains: &TrunkImpedance,
    error: &TrunkError,
    on: [bool; 2],
    span_m: f64,
) -> LegForces {
    let mut f = LegForces::zeros();
    let n = on.iter().filter(|&&c| c).count();
    if n == 0 {
        return f;
    }
    let lift = (gains.kp_height_n_per_m * error.height_m
        + gains.kd_height_n_s_per_m * error.height_rate_m_s)
        .clamp(0.0, gains.max_force_n);
    for (l, _) in on.iter().enumerate().filter(|(_, &c)| c) {
        f[force_x_index(l) + 1] = lift / n as f64;
    }
    // A span below a foot's width means the feet are not where a stance puts them; no
    // moment arm to work with.
    if n == 2 && span_m > 0.05 {
        let moment = gains.kp_pitch_n_m_per_rad * error.pitch_rad
            + gains.kd_pitch_n_m_s_per_rad * error.pitch_rate_rad_s;
        let m = gains.max_pitch_force_n;
        let df = (moment / span_m).clamp(-m, m);
        f[force_x_index(0) + 1] += df;
        f[force_x_index(1) + 1] -= df;
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(height_m: f64, height_rate_m_s: f64, pitch_rad: f64) -> TrunkError {
        TrunkError {
            height_m,
            height_rate_m_s,
            pitch_rad,
            pitch_rate_rad_s: 0.0,
        }
    }

    #[test]
    fn on_reference_it_is_silent() {
        let g = TrunkImpedance::default();
        let f = trunk_forces(&g, &err(0.0, 0.0, 0.0), [true, true], 0.37);
        assert_eq!(f, LegForces::zeros());
    }

    #[test]
    fn a_low_falling_trunk_is_pushed_up_by_the_feet_on_the_ground() {
        let g = TrunkImpedance::default();
        // The traced landing: 3 cm low, 0.35 m/s faster down: 4000·0.03 + 300·0.35 = 225 N.
        let f = trunk_forces(&g, &err(0.03, 0.35, 0.0), [true, false], 0.37);
        assert!((f[1] - 225.0).abs() < 1e-9, "{f}");
        assert_eq!((f[0], f[2], f[3]), (0.0, 0.0, 0.0));
        let both = trunk_forces(&g, &err(0.03, 0.35, 0.0), [true, true], 0.37);
        assert!((both[1] - 112.5).abs() < 1e-9 && (both[3] - 112.5).abs() < 1e-9);
        // Bounded, and never pulling down.
        let hard = trunk_forces(&g, &err(0.2, 2.0, 0.0), [true, true], 0.37);
        assert!((hard[1] + hard[3] - g.max_force_n).abs() < 1e-9);
        let high = trunk_forces(&g, &err(-0.05, -0.5, 0.0), [true, true], 0.37);
        assert_eq!(high, LegForces::zeros());
        assert_eq!(
            trunk_forces(&g, &err(0.03, 0.35, 0.0), [false, false], 0.37),
            LegForces::zeros()
        );
    }

    #[test]
    fn a_nose_down_error_loads_the_front_foot_and_unloads_the_rear() {
        let g = TrunkImpedance::default();
        let f = trunk_forces(&g, &err(0.0, 0.0, 0.05), [true, true], 0.4);
        // 200 · 0.05 / 0.4 = 25 N each way: a pure moment, no net force.
        assert!(
            (f[1] - 25.0).abs() < 1e-9 && (f[3] + 25.0).abs() < 1e-9,
            "{f}"
        );
        let big = trunk_forces(&g, &err(0.0, 0.0, 1.0), [true, true], 0.4);
        assert!((big[1] - g.max_pitch_force_n).abs() < 1e-12);
        // One foot down: no moment arm for a pair of forces.
        let one = trunk_forces(&g, &err(0.0, 0.0, 0.05), [false, true], 0.4);
        assert_eq!(one, LegForces::zeros());
    }
}

//! The summary in a few sentences, for the terminal. A planar run's text is as it always was;
//! a 3D run's adds the feet one by one and the lateral motion.

use std::fmt::Write as _;

use super::{Landing, Motion3D, Summary, FEET_3D};

impl Summary {
    /// The summary in a few sentences.
    pub fn describe(&self) -> String {
        let mut s = String::new();
        if self.success {
            let _ = writeln!(
                s,
                "Success: the robot landed on all {} stones with {}, with no collision \
                 and no fall, and stands still on the last stone.",
                self.stones_total,
                if self.three_d.is_some() {
                    "all four feet"
                } else {
                    "both feet"
                }
            );
        } else if let Some(f) = &self.failure {
            let _ = writeln!(
                s,
                "Failure at t = {:.3} s: {}. Stones landed: {} of {}.",
                f.time_s, f.reason, self.stones_landed, self.stones_total
            );
        }
        if !self.landings.is_empty() {
            let (front, rear) = if self.three_d.is_some() {
                (
                    "Front-pair (FR, FL mean) landing x error per jump (m)",
                    "Rear-pair (RR, RL mean) landing x error per jump (m)",
                )
            } else {
                (
                    "Front-foot landing error per jump (m)",
                    "Rear-foot landing error per jump (m)",
                )
            };
            let per_jump = |e: &dyn Fn(&Landing) -> f64| {
                let v: Vec<String> = self
                    .landings
                    .iter()
                    .map(|l| format!("{:+.3}", e(l)))
                    .collect();
                v.join(", ")
            };
            let _ = writeln!(s, "{front}: {}.", per_jump(&|l| l.front_error_m));
            let _ = writeln!(s, "{rear}: {}.", per_jump(&|l| l.rear_error_m));
        }
        if self.three_d.is_some() {
            feet_lines(&mut s, &self.landings);
        }
        // Where the feet of an unfinished jump came down.
        let unfinished: Vec<String> = self
            .touchdowns
            .iter()
            .filter(|t| t.jump > self.stones_landed)
            .map(|t| {
                let on = if t.stone < 0 {
                    "off the stones".to_string()
                } else {
                    format!("on stone {}", t.stone)
                };
                let y = t
                    .y_m
                    .map(|y| format!(" at y = {y:+.3} m"))
                    .unwrap_or_default();
                format!(
                    "{} foot {on}{y} at t = {:.3} s, {:+.3} m from its target on stone {}",
                    t.foot, t.time_s, t.error_m, t.jump
                )
            })
            .collect();
        if !unfinished.is_empty() {
            let _ = writeln!(
                s,
                "Touchdowns of the unfinished jump: {}.",
                unfinished.join("; ")
            );
        }
        if let Some(m) = &self.three_d {
            motion_lines(&mut s, m);
        }
        let _ = writeln!(
            s,
            "Max |torque| per motor (N m): front hip {:.1}, front knee {:.1}, rear hip {:.1}, \
             rear knee {:.1}.",
            self.max_abs_torque_n_m[0],
            self.max_abs_torque_n_m[1],
            self.max_abs_torque_n_m[2],
            self.max_abs_torque_n_m[3]
        );
        if let Some(r) = self.max_abs_fx_over_fz {
            let _ = writeln!(s, "Max |Fx/Fz| of the MPC forces: {r:.3}.");
        }
        if let Some(t) = &self.mpc_solve_time_ms {
            let _ = writeln!(
                s,
                "MPC solve time: median {:.3} ms, p99 {:.3} ms, max {:.3} ms.",
                t.median, t.p99, t.max
            );
        }
        let _ = writeln!(
            s,
            "Simulated {:.3} s in {:.3} s of wall time ({:.1}x real time).",
            self.simulated_time_s, self.wall_time_s, self.real_time_factor
        );
        s
    }
}

/// Per foot: its landing errors in x and its y, jump by jump.
fn feet_lines(s: &mut String, landings: &[Landing]) {
    if landings.is_empty() {
        return;
    }
    for (k, name) in FEET_3D.iter().enumerate() {
        let per_jump: Vec<String> = landings
            .iter()
            .map(|l| {
                l.feet
                    .as_ref()
                    .and_then(|f| f.get(k))
                    .map_or("–".into(), |f| {
                        format!("{:+.3}/{:+.3}", f.x_error_m, f.y_m)
                    })
            })
            .collect();
        let _ = writeln!(
            s,
            "{name} landing x error / y per jump (m): {}.",
            per_jump.join(", ")
        );
    }
}

fn motion_lines(s: &mut String, m: &Motion3D) {
    let _ = writeln!(
        s,
        "Stones {:.3} m wide (a foot must land within ±{:.3} m of y = 0).",
        m.stone_width_m,
        m.stone_width_m / 2.0
    );
    if let Some(y) = m.max_abs_foot_y_at_touchdown_m {
        let _ = writeln!(s, "Largest |y| of a foot at a landing touchdown: {y:.3} m.");
    }
    let _ = writeln!(
        s,
        "Lateral drift of the trunk: max |y| {:.3} m, final y {:+.3} m. Yaw: max |yaw| {:.3} \
         rad, final {:+.3} rad. Roll: max |roll| {:.3} rad, final {:+.3} rad.",
        m.max_abs_base_y_m,
        m.final_base_y_m,
        m.max_abs_yaw_rad,
        m.final_yaw_rad,
        m.max_abs_roll_rad,
        m.final_roll_rad
    );
    match m.first_non_foot_contact_s {
        Some(t) => {
            let _ = writeln!(s, "Non-foot contact first at t = {t:.3} s.");
        }
        None => s.push_str("No non-foot contact.\n"),
    }
}

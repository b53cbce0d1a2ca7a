//! Slip detection: the tracker's evidence that the ground is more slippery than the gait
//! library was planned for (a departure from the paper; its measured effect is in
//! `docs/controller.md`).
//!
//! The controller never sees the ground's friction coefficient. What it can see is a stance
//! foot that slides while it pushes: the foot's contact point (the calf's material point under
//! the foot sphere, at rest while the foot rolls without slipping) moves along the ground.
//! A foot counts as *pushing* once it has been in contact for [`SlipDetector::settle_s`]
//! (touchdown skid and impact are over) and carries more than [`SlipDetector::min_load_n`]
//! of normal force. That force is not measured either: it is the ground force that balances
//! the motors' measured torques in the leg's statics, `f = −J⁻ᵀ τ` (the A1 reports a torque
//! estimate per motor, `tauEst`; the plant FMU and the hardware bridge output it as
//! `tau_applied_*`). Swing and landing legs carry no such torque, so an unconnected torque
//! input (zeros) never fires the detector.
//!
//! A slide also measures the ground: a sliding contact carries `|f_x| = μ f_z` (Coulomb), so
//! the ratio of the torque-estimated forces over the slide estimates μ
//! ([`SlipMonitor::friction_estimate`]). Good ground gives way too, when a landing or a push
//! asks more than its μ; such a slide reveals a high μ and is ignored
//! ([`SlipDetector::max_friction`]).
//!
//! When the slide of one foot, accumulated while it pushes (and forgotten with a time
//! constant of [`SlipDetector::memory_s`], so that a slow creep does not add up), exceeds
//! [`SlipDetector::distance_m`] and reveals a μ below [`SlipDetector::max_friction`], the
//! detector fires and the scheduler latches
//! [`crate::schedule::ScheduleState::low_friction`]: the gait playing is switched at once to
//! the low-friction library's gait of the same kind and distance (planned for μ = 0.5), every
//! later segment comes from that library, and the MPC narrows its friction cone to match.
//! Speed thresholds do not work: landing feet skid and unloading feet roll on any ground, so a
//! speed threshold fires on good ground as well as on slippery ground.

use a1_model::{idx, JointVec, Leg, PlanarModel, Poses, QVec, Twists};
use nalgebra::{Matrix2, Vector2};

/// The detector's thresholds. `distance_m = 0` turns it off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlipDetector {
    /// Slide of a pushing foot's contact point that fires the detector (m): 0.02.
    pub distance_m: f64,
    /// Time in contact before a foot's slide counts (s): 0.03.
    pub settle_s: f64,
    /// Normal force, from the measured torques, above which a foot pushes (N): 50, about a
    /// quarter of the robot's weight per sagittal foot pair.
    pub min_load_n: f64,
    /// A slide fires only if the friction it reveals is below this (see
    /// [`SlipMonitor::friction_estimate`]; `f64::INFINITY`: any slide): 0.7. The estimate
    /// reads high (the statics leave out the legs' inertia and the creep), so 0.7 switches
    /// for ground below about 0.63, where the low-friction library lands more.
    pub max_friction: f64,
    /// Time constant with which a slide is forgotten (s; `f64::INFINITY`: never): 0.2. A
    /// foot sliding on slippery ground goes 2 cm in 40–100 ms; a foot on good ground that
    /// creeps at 0.1 m/s through a long push (the plant's stick–slip contact under a demand
    /// near its μ, after a short landing) would sum 2 cm over 200 ms and fire, falsely. With
    /// the memory such a creep settles at `v τ` = 2 cm and does not.
    pub memory_s: f64,
}

impl Default for SlipDetector {
    /// The thresholds chosen on the hard Monte Carlo courses (docs/controller.md).
    fn default() -> Self {
        Self {
            distance_m: 0.02,
            settle_s: 0.03,
            min_load_n: 50.0,
            max_friction: 0.7,
            memory_s: 0.2,
        }
    }
}

impl SlipDetector {
    /// Whether the detector can fire.
    pub fn enabled(&self) -> bool {
        self.distance_m > 0.0
    }
}

/// What the detector accumulates between samples (part of the tracker's state).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SlipMonitor {
    /// Time each foot `[front, rear]` has been in contact (s).
    pub contact_s: [f64; 2],
    /// Slide of each foot's contact point along x since it began to push (m).
    pub slide_m: [f64; 2],
    /// `Σ |f_x| |Δx|` and `Σ f_z |Δx|` over that slide (N m), from the measured torques, with
    /// the same memory as the slide.
    pub work_n_m: [[f64; 2]; 2],
    /// The friction coefficient the last slide past the threshold revealed, `Σ |f_x| |Δx| /
    /// Σ f_z |Δx|`: a sliding contact carries `|f_x| = μ f_z` (Coulomb), so this estimates
    /// the ground's μ, up to the legs' inertia the statics leave out.
    pub friction_estimate: Option<f64>,
}

/// One sample of what the detector reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlipSample<'a> {
    /// `q` (m, rad), world frame.
    pub q: &'a QVec,
    /// `q̇` (m/s, rad/s).
    pub qd: &'a QVec,
    /// Contact flags `[front, rear]`.
    pub contact: [bool; 2],
    /// Each foot's centre is over a stone's top, at least a foot radius inside its edges
    /// (from the stone map's x extents): a foot on an edge touches the corner, not the point
    /// under its sphere, and rolls over it without sliding.
    pub on_top: [bool; 2],
    /// Measured sagittal joint torques (N m, both motors of a pair), a1-model joint order.
    pub joint_torque_n_m: &'a JointVec,
    /// Time since the previous sample (s).
    pub dt_s: f64,
}

/// The ground force `[f_x, f_z]` on `leg` that balances its joint torques `tau` in the leg's
/// statics, `f = −J⁻ᵀ τ` (N; zero where the leg's Jacobian is singular, a straight knee).
pub fn force_from_torques(
    model: &PlanarModel,
    poses: &Poses,
    leg: Leg,
    joint_torque_n_m: &JointVec,
) -> Vector2<f64> {
    let l = leg.index();
    let (hip, knee) = (idx::JOINTS + 2 * l, idx::JOINTS + 2 * l + 1);
    let j = poses.point_jacobian(model, leg.calf_body(), poses.foot(model, leg));
    let jl = Matrix2::new(j[(0, hip)], j[(0, knee)], j[(1, hip)], j[(1, knee)]);
    let tau = Vector2::new(joint_torque_n_m[2 * l], joint_torque_n_m[2 * l + 1]);
    // τ = −Jᵀ f for the ground force f on the foot at rest.
    jl.transpose()
        .lu()
        .solve(&(-tau))
        .unwrap_or_else(Vector2::zeros)
}

impl SlipMonitor {
    /// Accumulates one sample; true when a pushing foot has slid past the threshold.
    pub fn observe(
        &mut self,
        detector: &SlipDetector,
        model: &PlanarModel,
        sample: &SlipSample<'_>,
    ) -> bool {
        if !detector.enabled() {
            return false;
        }
        let poses = Poses::new(model, sample.q);
        let twists = Twists::new(model, &poses, sample.qd);
        let lowered = Vector2::new(0.0, model.geometry.foot_radius_m);
        let mut fired = false;
        for leg in Leg::ALL {
            let l = leg.index();
            self.contact_s[l] = if sample.contact[l] {
                self.contact_s[l] + sample.dt_s
            } else {
                0.0
            };
            // Settled: strictly more than `settle_s` (with a 1e-9 s allowance for the sum of
            // sample periods).
            let settled = self.contact_s[l] > detector.settle_s + 1e-9;
            let f = force_from_torques(model, &poses, leg, sample.joint_torque_n_m);
            if settled && sample.on_top[l] && f.y > detector.min_load_n {
                let point = poses.foot(model, leg) - lowered;
                let v = twists.point_velocity(&poses, leg.calf_body(), point);
                let dx = v.x * sample.dt_s;
                let keep = (-sample.dt_s / detector.memory_s).exp();
                self.slide_m[l] = keep * self.slide_m[l] + dx;
                self.work_n_m[l][0] = keep * self.work_n_m[l][0] + f.x.abs() * dx.abs();
                self.work_n_m[l][1] = keep * self.work_n_m[l][1] + f.y * dx.abs();
                if self.slide_m[l].abs() > detector.distance_m {
                    let [t, n] = self.work_n_m[l];
                    let mu = t / n;
                    self.friction_estimate = Some(mu);
                    if mu < detector.max_friction {
                        fired = true;
                    } else {
                        // Good ground that gave way once (a demand beyond its μ): start over.
                        self.slide_m[l] = 0.0;
                        self.work_n_m[l] = [0.0; 2];
                    }
                }
            } else {
                self.slide_m[l] = 0.0;
                self.work_n_m[l] = [0.0; 2];
            }
        }
        fired
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The standing pose with the feet below the hips, and the joint torques that carry
    /// `load_n` on each foot in its statics (τ = −Jᵀ f).
    fn standing(load_n: f64) -> (PlanarModel, QVec, JointVec) {
        standing_with(Vector2::new(0.0, load_n))
    }

    /// [`standing`] with the ground force `f` (N) on each foot.
    fn standing_with(f: Vector2<f64>) -> (PlanarModel, QVec, JointVec) {
        let model = PlanarModel::nominal();
        let q = QVec::from([0.0, 0.27, 0.0, 0.9, -1.8, 0.9, -1.8]);
        let poses = Poses::new(&model, &q);
        let mut tau = JointVec::zeros();
        for leg in Leg::ALL {
            let l = leg.index();
            let j = poses.point_jacobian(&model, leg.calf_body(), poses.foot(&model, leg));
            for k in 0..2 {
                let c = idx::JOINTS + 2 * l + k;
                tau[2 * l + k] = -(j[(0, c)] * f.x + j[(1, c)] * f.y);
            }
        }
        (model, q, tau)
    }

    #[test]
    fn the_force_estimate_inverts_the_statics() {
        let (model, q, tau) = standing_with(Vector2::new(-30.0, 120.0));
        let poses = Poses::new(&model, &q);
        for leg in Leg::ALL {
            let f = force_from_torques(&model, &poses, leg, &tau);
            assert!(
                (f - Vector2::new(-30.0, 120.0)).norm() < 1e-9,
                "{leg:?}: {f}"
            );
        }
    }

    /// Runs `ms` samples of 1 ms with the trunk moving at `vx` (every point of the robot
    /// then slides at `vx`) and both feet in contact; returns the sample that fired.
    fn slide(detector: &SlipDetector, load_n: f64, vx: f64, ms: usize) -> Option<usize> {
        slide_with(detector, Vector2::new(0.0, load_n), vx, ms, true).0
    }

    /// [`slide`] with the ground force `f` on each foot, the feet over a stone's top or on
    /// its edge; also the monitor at the end.
    fn slide_with(
        detector: &SlipDetector,
        f: Vector2<f64>,
        vx: f64,
        ms: usize,
        on_top: bool,
    ) -> (Option<usize>, SlipMonitor) {
        let (model, mut q, tau) = standing_with(f);
        let mut qd = QVec::zeros();
        qd[idx::X] = vx;
        let mut m = SlipMonitor::default();
        for k in 0..ms {
            let s = SlipSample {
                q: &q,
                qd: &qd,
                contact: [true, true],
                on_top: [on_top; 2],
                joint_torque_n_m: &tau,
                dt_s: 1e-3,
            };
            if m.observe(detector, &model, &s) {
                return (Some(k), m);
            }
            q[idx::X] += vx * 1e-3;
        }
        (None, m)
    }

    #[test]
    fn a_pushing_foot_that_slides_fires_after_the_settle_time_and_the_distance() {
        let d = SlipDetector::default();
        // 0.45 m/s: samples 0–29 settle (30 ms in contact at the end of sample 29), then
        // 0.45 mm per sample from sample 30 on, forgotten at 0.2 s: after n samples the slide
        // is 0.45 mm (1 − e^(−n/200)) / (1 − e^(−1/200)), past 2 cm at n = 51, sample 80
        // (without the memory at the 45th, sample 74).
        assert_eq!(slide(&d, 100.0, 0.45, 200), Some(80));
        let sum = SlipDetector {
            memory_s: f64::INFINITY,
            ..d
        };
        assert_eq!(slide(&sum, 100.0, 0.45, 200), Some(74));
    }

    #[test]
    fn a_slow_creep_does_not_add_up() {
        // 0.09 m/s settles at 0.09 m/s × 0.2 s = 1.8 cm of remembered slide: never 2 cm. Summed
        // without the memory it would pass 2 cm after 0.22 s.
        let d = SlipDetector::default();
        assert_eq!(slide(&d, 150.0, 0.09, 3000), None);
        let sum = SlipDetector {
            memory_s: f64::INFINITY,
            ..d
        };
        assert!(slide(&sum, 150.0, 0.09, 3000).is_some());
    }

    #[test]
    fn a_slide_on_ground_that_holds_more_than_max_friction_does_not_fire() {
        let d = SlipDetector::default();
        // Sliding backwards under a forward push of 0.8 f_z (ground of μ = 0.8 giving way):
        // the estimate reads 0.8, above the 0.7 threshold; the slide starts over each time.
        let (fired, m) = slide_with(&d, Vector2::new(80.0, 100.0), -0.45, 500, true);
        assert_eq!(fired, None);
        let mu = m.friction_estimate.expect("slides were measured");
        assert!((mu - 0.8).abs() < 1e-9, "{mu}");
        assert!(m.slide_m[0].abs() <= d.distance_m);
        // At 0.6 f_z it fires, as soon as the slide passes 2 cm, with the estimate 0.6.
        let (fired, m) = slide_with(&d, Vector2::new(60.0, 100.0), -0.45, 500, true);
        assert_eq!(fired, Some(80));
        assert!((m.friction_estimate.expect("measured") - 0.6).abs() < 1e-9);
        // Without the gate any slide fires.
        let any = SlipDetector {
            max_friction: f64::INFINITY,
            ..d
        };
        assert_eq!(
            slide_with(&any, Vector2::new(80.0, 100.0), -0.45, 500, true).0,
            Some(80)
        );
    }

    #[test]
    fn an_unloaded_foot_or_a_foot_at_rest_does_not_fire() {
        let d = SlipDetector::default();
        // Below the load threshold (an unconnected torque input gives 0 N).
        assert_eq!(slide(&d, 40.0, 0.5, 500), None);
        assert_eq!(slide(&d, 0.0, 0.5, 500), None);
        // Loaded but at rest.
        assert_eq!(slide(&d, 150.0, 0.0, 500), None);
        // Sliding, loaded, but on a stone's edge (rolling over the corner).
        let f = Vector2::new(0.0, 150.0);
        assert_eq!(slide_with(&d, f, 0.45, 500, false).0, None);
        assert!(slide_with(&d, f, 0.45, 500, true).0.is_some());
        // Off.
        let off = SlipDetector {
            distance_m: 0.0,
            ..d
        };
        assert_eq!(slide(&off, 150.0, 0.5, 500), None);
    }

    #[test]
    fn a_rolling_foot_does_not_slide() {
        // The calf pitching about the contact point (hip joint rotating with the trunk held):
        // the foot sphere rolls; its contact point has no x velocity only if the contact
        // point, not the sphere centre, is the one followed. Here the whole robot rotates
        // about the front contact point.
        let (model, q, tau) = standing(100.0);
        let poses = Poses::new(&model, &q);
        let r = model.geometry.foot_radius_m;
        let c = poses.foot(&model, Leg::Front) - Vector2::new(0.0, r);
        // A rotation ω about c: base velocity v = ω × (base − c), in the x–z plane with pitch
        // positive nose down (about +y): v_x = ω (z − c_z), v_z = −ω (x − c_x).
        let w = 2.0;
        let mut qd = QVec::zeros();
        qd[idx::PITCH] = w;
        qd[idx::X] = w * (q[idx::Z] - c.y);
        qd[idx::Z] = -w * (q[idx::X] - c.x);
        let twists = Twists::new(&model, &poses, &qd);
        let v = twists.point_velocity(&poses, Leg::Front.calf_body(), c);
        assert!(v.norm() < 1e-9, "contact point moves at {v:?}");
        let mut m = SlipMonitor::default();
        let d = SlipDetector::default();
        for _ in 0..200 {
            let s = SlipSample {
                q: &q,
                qd: &qd,
                contact: [true, false],
                on_top: [true, true],
                joint_torque_n_m: &tau,
                dt_s: 1e-3,
            };
            assert!(!m.observe(&d, &model, &s));
        }
        assert!(m.slide_m[0].abs() < 1e-9);
    }
}

//! The MPC posed on the gait reference: from the measured robot state and the
//! tracker's [`GaitCommand`] (which gait, its distance, the time in it, where
//! it lies in the world) to one MPC tick (4)–(9).
//!
//! The MPC carries the gait library itself, so the Tracker → MPC interface is
//! six numbers rather than a streamed horizon; any other MPC implementation
//! reproduces the references from the same library files (JSON, documented in
//! `gaits/library/README.md`) by the linear interpolation (3a)–(3b) and the
//! sampling rules of [`crate::reference`].
//!
//! * **State** `x_t`: the CoM and its velocity from the measured `q`, `q̇` with
//!   the nominal model (the payload is unknown to the controller), trunk pitch
//!   and pitch rate, `g`.
//! * **Levers**: contact points (foot centres lowered by the foot radius,
//!   from the measured joint angles) relative to the CoM for the feet on the
//!   ground; the reference's for the others (see [`HorizonPlan::build`]).
//! * **Horizon**: `N` stages of `step_s` from the command's gait time, the
//!   reference held at take-off past it; the stop gait has no take-off and
//!   its horizon holds the final standing state; a held command (`hold`)
//!   freezes the reference at its time with full-length stages (standing).
//!   Each stage's force reference is the mean of the gait's over the stage.
//! * **State reference** ([`StateReference`]): either the gait's own states
//!   at the stage ends (the paper's `X_d`), or the single-rigid-body
//!   *rollout* of the gait's forces from the gait's state now. The gait comes
//!   from the full 7-DoF dynamics, in which the legs carry 40 % of the mass
//!   and the trunk pitch is not the whole body's rotation: fed its own `F_d`,
//!   the SRB model of (5) does not reproduce its `X_d`, so with the literal
//!   `X_d` the MPC "corrects" a robot that tracks its reference perfectly.
//!   The rollout is the same QP (7)–(9) with `X_d` replaced by what the model
//!   predicts for the reference itself; the optimum then depends on the
//!   measured deviation `x_t − x_d(t)` only (zero deviation, zero correction),
//!   which is exactly an MPC of the error dynamics linearised along the gait.
//!   Which one lands better depends on the library: with the current one
//!   (central-difference gaits with acceleration and force-rate
//!   regularization, whose SRB mismatch is small) the gait's `X_d` does, and
//!   is the default ([`GaitMpcSettings::default`]).

use std::sync::Arc;

use a1_model::{Centroidal, Leg, PlanarModel, Poses, QVec, Twists};
use gaits::gait::GaitKind;
use gaits::library::Library;
use nalgebra::Vector2;
use thiserror::Error;

use crate::error::MpcError;
use crate::horizon::{FootMeasurement, HorizonPlan, HorizonSource, ReferenceSample, Stage};
use crate::reference::{GaitPlayback, PlaybackError};
use crate::schedule::GaitCommand;
use crate::solve::{Mpc, MpcOutput, MpcSettings};
use crate::srb::{srb_state, DiscreteStep, LegForces, SrbParams, SrbState};
use crate::StageWeights;

/// A tick that cannot be posed.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum GaitMpcError {
    /// Malformed MPC input.
    #[error(transparent)]
    Mpc(#[from] MpcError),
    /// The library cannot provide the commanded gait.
    #[error("gait library: {0}")]
    Library(String),
    /// The gait cannot be played.
    #[error(transparent)]
    Playback(#[from] PlaybackError),
    /// A non-finite measurement or command.
    #[error("non-finite {0}")]
    NonFinite(&'static str),
}

/// Which state reference the MPC tracks (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StateReference {
    /// The gait's states `X_d` at the stage ends.
    Gait,
    /// The SRB rollout of the gait's forces from the gait's state now.
    Rollout,
}

impl StateReference {
    /// Integer code for an FMU parameter: 0 gait, 1 rollout.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(StateReference::Gait),
            1 => Some(StateReference::Rollout),
            _ => None,
        }
    }
}

/// Settings of the gait MPC.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitMpcSettings {
    /// Horizon: `N`, stage length, weights (last stage dominant), (7c).
    pub plan: HorizonPlan,
    /// Solver settings (`stages` must equal `plan.stages`).
    pub solver: MpcSettings,
    /// State reference.
    pub state_reference: StateReference,
    /// Stage and last-stage weights while the start gait plays (`plan` has the others').
    pub start_weights: [StageWeights; 2],
    /// The friction cone's `μ` (7c) while a gait of the low-friction library plays
    /// ([`GaitCommand::low_friction`]): 0.5, what that library was planned for.
    pub low_friction_mu: f64,
}

/// Bryson weight of the pitch rate during the start gait (rad/s; see
/// [`GaitMpcSettings::default`]).
pub const START_SIGMA_PITCH_RATE: f64 = 0.5;

impl Default for GaitMpcSettings {
    /// `N = 10` stages of 1/30 s (the MPC's own period: one solve per stage, 0.33 s, the
    /// whole stance of a jump); Bryson weights accepting 2 cm of CoM position, 0.2 rad of
    /// pitch, 0.1 m/s, 1.4 rad/s and 72 N of force deviation, three times heavier on the last
    /// stage; `μ = 0.6`, `0 ≤ f_z ≤ 700 N` per sagittal foot pair (about 6 body weights, the
    /// gait optimizer's bound (2j)); the gait's own states as `X_d`. The weights were tuned
    /// in closed loop with the plant (`examples/course.rs --sweep`: Cases I–III under varied
    /// friction, payload and start position): velocity errors at take-off decide where a
    /// jump lands, so they dominate; a loose pitch weight lets the MPC trade a little pitch
    /// for the CoM velocity rather than saturate the legs fighting both. In the same spirit
    /// the pitch-rate weight is 1.4 rad/s for the periodic and stop gaits (tuned on the Monte
    /// Carlo courses, `docs/controller.md`); the start gait keeps 0.5 rad/s: it takes off from
    /// the standing pose, whose pitch error it must remove (the box experiment starts 7.8°
    /// nose-up, and its rear feet land short with the looser weight).
    fn default() -> Self {
        let w = StageWeights::bryson(0.02, 0.2, 0.1, 1.4, 72.0);
        let start = StageWeights::bryson(0.02, 0.2, 0.1, START_SIGMA_PITCH_RATE, 72.0);
        let plan = HorizonPlan {
            stages: 10,
            step_s: 1.0 / 30.0,
            weights: w,
            terminal_weights: w.scaled(3.0),
            limits: crate::ForceLimits::paper(0.0, 700.0),
        };
        Self {
            plan,
            solver: MpcSettings::default(),
            state_reference: StateReference::Gait,
            start_weights: [start, start.scaled(3.0)],
            low_friction_mu: LOW_FRICTION_MU,
        }
    }
}

/// The friction coefficient the low-friction library is planned for, and the MPC's cone
/// while it plays (`gaitgen all --mu 0.5`; `docs/controller.md`).
pub const LOW_FRICTION_MU: f64 = 0.5;

/// What the MPC measures (world frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasuredRobot {
    /// `q` (m, rad).
    pub q: QVec,
    /// `q̇` (m/s, rad/s).
    pub qd: QVec,
    /// Contact flags `[front, rear]`.
    pub contact: [bool; 2],
}

struct Source<'a> {
    playback: &'a GaitPlayback,
    origin: Vector2<f64>,
    frozen: Option<f64>,
    radius: f64,
    gravity: f64,
}

impl HorizonSource for Source<'_> {
    fn sample(&mut self, t_s: f64) -> ReferenceSample {
        let t = self.frozen.unwrap_or(t_s);
        self.playback
            .srb_sample(t, self.origin, self.radius, self.gravity)
    }

    fn stage_force(&mut self, t0_s: f64, t1_s: f64) -> LegForces {
        match self.frozen {
            Some(t) => self.playback.mean_force(t, t),
            None => self.playback.mean_force(t0_s, t1_s),
        }
    }
}

/// The MPC of the jumping controller.
pub struct GaitMpc {
    library: Arc<Library>,
    low_friction: Option<Arc<Library>>,
    model: PlanarModel,
    settings: GaitMpcSettings,
    mpc: Mpc,
    prelanding_knots: usize,
    cache: Option<(bool, GaitKind, u64, GaitPlayback)>,
    stages: Vec<Stage>,
}

impl GaitMpc {
    /// An MPC over `library` with the nominal A1 locked in its standing pose
    /// as the single rigid body.
    pub fn new(library: Arc<Library>, settings: GaitMpcSettings) -> Result<Self, GaitMpcError> {
        let model = PlanarModel::nominal();
        let stand = QVec::from([0.0, 0.27, 0.0, 0.9, -1.8, 0.9, -1.8]);
        let srb = SrbParams::locked(&model, &stand);
        if settings.solver.stages != settings.plan.stages {
            return Err(MpcError::InvalidParameter {
                name: "settings.solver.stages",
                value: settings.solver.stages as f64,
            }
            .into());
        }
        let mpc = Mpc::new(srb, settings.solver)?;
        let prelanding_knots = library
            .gaits(GaitKind::Periodic)
            .first()
            .map_or(10, |g| g.settings.prelanding_knots);
        if !(settings.low_friction_mu.is_finite() && settings.low_friction_mu > 0.0) {
            return Err(MpcError::InvalidParameter {
                name: "settings.low_friction_mu",
                value: settings.low_friction_mu,
            }
            .into());
        }
        Ok(Self {
            library,
            low_friction: None,
            model,
            settings,
            mpc,
            prelanding_knots,
            cache: None,
            stages: Vec::with_capacity(settings.plan.stages),
        })
    }

    /// The MPC with the low-friction library, which the commands flagged
    /// [`GaitCommand::low_friction`] are played from (the tracker's scheduler has the same).
    pub fn with_low_friction(mut self, library: Arc<Library>) -> Self {
        self.low_friction = Some(library);
        self
    }

    /// The settings.
    pub fn settings(&self) -> &GaitMpcSettings {
        &self.settings
    }

    /// The single rigid body.
    pub fn srb(&self) -> &SrbParams {
        self.mpc.srb()
    }

    /// The last horizon (for diagnostics and benches).
    pub fn stages(&self) -> &[Stage] {
        &self.stages
    }

    /// The underlying MPC.
    pub fn mpc(&self) -> &Mpc {
        &self.mpc
    }

    fn playback(
        &mut self,
        low: bool,
        kind: GaitKind,
        distance_m: f64,
    ) -> Result<&GaitPlayback, GaitMpcError> {
        let key = distance_m.to_bits();
        let hit = matches!(&self.cache, Some((l, k, d, _)) if *l == low && *k == kind && *d == key);
        if !hit {
            let library = match (&self.low_friction, low) {
                (Some(l), true) => l,
                (None, true) => {
                    return Err(GaitMpcError::Library(
                        "a low-friction gait is commanded, but the MPC has no low-friction \
                         library (resources/low_friction/)"
                            .into(),
                    ))
                }
                _ => &self.library,
            };
            let r = library
                .interpolate(kind, distance_m)
                .map_err(|e| GaitMpcError::Library(e.to_string()))?;
            let p = GaitPlayback::new(&r, self.prelanding_knots, &self.model)?;
            self.cache = Some((low, kind, key, p));
        }
        match &self.cache {
            Some((_, _, _, p)) => Ok(p),
            None => Err(GaitMpcError::Library("gait cache empty".into())),
        }
    }

    /// The SRB state and the contact-point levers of a measured robot.
    pub fn measure(&self, robot: &MeasuredRobot) -> (SrbState, FootMeasurement) {
        let model = &self.model;
        let poses = Poses::new(model, &robot.q);
        let twists = Twists::new(model, &poses, &robot.qd);
        let c = Centroidal::new(model, &poses, &twists, &robot.qd);
        let x = srb_state(
            c.com_m,
            robot.q[a1_model::idx::PITCH],
            c.com_vel_m_s,
            robot.qd[a1_model::idx::PITCH],
            model.gravity_m_s2,
        );
        let lowered = Vector2::new(0.0, model.geometry.foot_radius_m);
        let lever = |leg| poses.foot(model, leg) - lowered - c.com_m;
        (
            x,
            FootMeasurement {
                foot_from_com_m: [lever(Leg::Front), lever(Leg::Rear)],
                contact: robot.contact,
            },
        )
    }

    /// One tick.
    pub fn tick(
        &mut self,
        robot: &MeasuredRobot,
        command: &GaitCommand,
    ) -> Result<MpcOutput, GaitMpcError> {
        for &v in robot.q.iter().chain(robot.qd.iter()) {
            if !v.is_finite() {
                return Err(GaitMpcError::NonFinite("measured state"));
            }
        }
        let cmd_ok = command.time_s.is_finite()
            && command.distance_m.is_finite()
            && command.origin_m.iter().all(|v| v.is_finite());
        if !cmd_ok {
            return Err(GaitMpcError::NonFinite("gait command"));
        }
        let (x0, feet) = self.measure(robot);
        let radius = self.model.geometry.foot_radius_m;
        let gravity = self.model.gravity_m_s2;
        let mut plan = self.settings.plan;
        if command.kind != GaitKind::Periodic {
            [plan.weights, plan.terminal_weights] = self.settings.start_weights;
        }
        if command.low_friction {
            // The cone the gait was planned with, never wider than the one set.
            plan.limits.friction_coefficient = plan
                .limits
                .friction_coefficient
                .min(self.settings.low_friction_mu);
        }
        let horizon_s = plan.step_s * (plan.stages as f64 + 1.0);
        let mut stages = std::mem::take(&mut self.stages);
        let playback = self.playback(command.low_friction, command.kind, command.distance_m)?;
        let now = command.time_s;
        let (takeoff, frozen) = if command.hold {
            // Full-length stages around a frozen reference.
            (now + horizon_s, Some(now))
        } else {
            // The stop gait stands at its end: no take-off to hold at.
            let t = playback.takeoff_s().unwrap_or(now + horizon_s);
            (t, None)
        };
        let mut source = Source {
            playback,
            origin: command.origin_m,
            frozen,
            radius,
            gravity,
        };
        let start = source.sample(now).state;
        let built = plan.build(now, takeoff, &feet, source, &mut stages);
        if built.is_ok() && self.settings.state_reference == StateReference::Rollout {
            let srb = *self.mpc.srb();
            let mut x = start;
            for st in stages.iter_mut() {
                let mut f = st.force_ref_n;
                for (leg, on) in st.contact.iter().enumerate() {
                    if !on {
                        f[2 * leg] = 0.0;
                        f[2 * leg + 1] = 0.0;
                    }
                }
                x = DiscreteStep::exact(&srb, &st.foot_from_com_m, st.duration_s).apply(&x, &f);
                st.state_ref = x;
            }
        }
        let out = built.and_then(|()| self.mpc.solve(&x0, &stages));
        self.stages = stages;
        Ok(out?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use a1_model::A1Params;

    fn load(dir: &std::path::Path) -> Arc<Library> {
        Arc::new(Library::load_dir(dir, &A1Params::nominal()).expect("library loads"))
    }

    /// The robot on the periodic gait's reference at `t_s`, in double contact, but 0.4 m/s
    /// slower than the reference: the MPC asks for more forward force.
    fn slow_robot(p: &GaitPlayback, t_s: f64) -> MeasuredRobot {
        let k = p.knot_at(t_s);
        let mut qd = k.v;
        qd[a1_model::idx::X] -= 0.4;
        MeasuredRobot {
            q: k.q,
            qd,
            contact: p.stance_at(t_s),
        }
    }

    #[test]
    fn a_low_friction_command_plays_the_low_friction_library_in_its_narrower_cone() {
        let main = load(&Library::default_dir());
        let low = load(&Library::default_dir().join(crate::resources::LOW_FRICTION_DIR));
        let settings = GaitMpcSettings::default();
        let mut mpc = GaitMpc::new(Arc::clone(&main), settings)
            .expect("valid")
            .with_low_friction(Arc::clone(&low));
        let r = low.interpolate(GaitKind::Periodic, 0.7).expect("gait");
        let p = GaitPlayback::new(&r, 10, &PlanarModel::nominal()).expect("playback");
        // In double contact, pushing off.
        let t = (0..300)
            .map(|k| k as f64 * 1e-3)
            .find(|&t| p.stance_at(t) == [true, true])
            .expect("double contact")
            + 0.02;
        let robot = slow_robot(&p, t);
        let mut cmd = GaitCommand {
            kind: GaitKind::Periodic,
            distance_m: 0.7,
            time_s: t,
            origin_m: Vector2::zeros(),
            hold: false,
            seq: 0,
            low_friction: true,
        };
        let ratio = |f: &LegForces| {
            (0..2)
                .filter(|&l| f[2 * l + 1] > 1.0)
                .map(|l| (f[2 * l] / f[2 * l + 1]).abs())
                .fold(0.0, f64::max)
        };
        let o = mpc.tick(&robot, &cmd).expect("tick");
        assert!(!o.fallback, "{o:?}");
        // (7c) at the low-friction μ, to the solver's tolerance.
        assert!(ratio(&o.force_n) <= LOW_FRICTION_MU + 1e-6, "{o:?}");
        // Its force reference is the low-friction gait's.
        let f_low = o.reference_force_n;
        cmd.low_friction = false;
        let o = mpc.tick(&robot, &cmd).expect("tick");
        assert_ne!(o.reference_force_n, f_low, "the main library's gait");
        assert!(
            ratio(&o.force_n) > LOW_FRICTION_MU + 1e-3,
            "the wider cone is used: {o:?}"
        );

        // An MPC without the library says so rather than play the wrong gait.
        let mut plain = GaitMpc::new(main, settings).expect("valid");
        cmd.low_friction = true;
        let e = plain
            .tick(&robot, &cmd)
            .expect_err("no low-friction library");
        assert!(e.to_string().contains("low-friction"), "{e}");
    }
}

//! Open-loop replay of stored gaits in a plant (issue 4, item 4b): the gait's
//! torques as feed-forward plus a joint PD on its joint trajectory, on stones
//! placed at its nominal distance, and where the feet land.
//!
//! The replay is plant-agnostic ([`ReplayPlant`]); the tests drive the
//! `fmu-plant` physics with it (`tests/plant_replay.rs`,
//! `cargo run --release -p gait-optimizer --example replay`).
//!
//! # Reference and control law
//!
//! A replay plays a [`Timeline`] of gaits back to back (a periodic gait twice,
//! or the start gait then the periodic gait) so that the rear feet, which land
//! one front-leg phase after the front feet, land inside the timeline too.
//! The gaits satisfy central differences on a 10 ms grid
//! ([`crate::transcription`], [`gaits::gait`]): `q_k` is the configuration at
//! `t_k`, `q̇_k` the mean velocity of the step before it (the velocity at
//! `t_k − dt/2`), and `τ_k` acts over `[t_k − dt/2, t_k + dt/2]`. The replay
//! samples exactly that with [`gaits::sampler`], the rule the controller's
//! playback uses too, at every control instant `t`:
//!
//! * it starts half a step early, at `t = −dt/2` in the state
//!   `(q_0 − (dt/2) q̇_0, q̇_0)` (for a periodic gait the feet are then
//!   `(dt/2)|ż|` ≈ 8 mm above the stone and touch down at `t ≈ 0`, as in the
//!   gait; a start gait is at rest, `q̇_0 = 0`);
//! * feed-forward `τ_ff(t) = τ_k` for `t ∈ [t_k − dt/2, t_k + dt/2)`
//!   (zero-order hold centred on the knots: the impulse `τ_k dt` lands where
//!   the scheme puts it; holding it over `[t_k, t_{k+1})` instead delays every
//!   torque by 5 ms);
//! * joint reference `q_J,ref(t)` linear between the knots and `q̇_J,ref(t)`
//!   linear between the knot velocities `(q̇_J,k + q̇_J,k+1)/2` (the
//!   second-order estimate of `q̇(t_k)`, extrapolated at the last knot; the
//!   step-mean `q̇_J,k+1` as a rate reference is off by up to `a dt/2` within
//!   each step, 5 rad/s at the 1000 rad/s² of a take-off, which the D term
//!   turned into 20 N m of spurious torque);
//! * per sagittal joint `τ = τ_ff + K_p (q_J,ref − q_J) + K_d (q̇_J,ref − q̇_J)`,
//!   held over the control step ([`ReplaySettings::control_step_s`], 1 ms:
//!   the paper's 1 kHz joint PD), sent as per-motor torques `τ/2` (the two
//!   motors of a sagittal pair, `a1_model::actuation`) which the plant
//!   saturates at its motor limit.
//!
//! The gains are the same for every gait and every phase
//! ([`ReplayGains::default`]). There is no feedback on the trunk or the feet:
//! this is the paper's joint-PD-only baseline. The plant's contact is
//! compliant where the optimizer's is rigid, so the figures measure how well
//! the stored reference transfers.
//!
//! # Stones and landing
//!
//! Stone `i` of a replay holds both foot pairs of a gait standing at
//! `i D` (front) and `i D − d` (rear): it spans `[i D − d − m, i D + m]` with
//! the margin `m` ([`ReplaySettings::stone_margin_m`]), top at `z = 0` as in
//! problem (2). A foot *lands* at the first internal plant step after the
//! gait's take-off in which it touches the terrain having been in the air for
//! at least [`ReplaySettings::min_air_time_s`]. Its landing point is the
//! sphere's rolling contact point `x_foot − r φ_calf` (what (2b)–(2c)
//! constrain) of the state in which the contact was first detected; the
//! target is the stone point `i D` (front) or `i D − d` (rear) of the gait.

use std::fmt;

use gaits::gait::{Gait, GaitKind, Trajectory};
use gaits::sampler::TrajectorySampler;
use thiserror::Error;

use crate::model::{GaitModel, NJ, NQ};

/// Joint PD gains per sagittal joint (both motors of a pair).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReplayGains {
    /// Proportional gain (N m/rad).
    pub kp_n_m_per_rad: f64,
    /// Derivative gain (N m s/rad).
    pub kd_n_m_s_per_rad: f64,
}

impl Default for ReplayGains {
    /// `K_p = 200 N m/rad`, `K_d = 4 N m s/rad` per sagittal joint (100 and 2
    /// per motor): the joint PD (12) of the project's controller, so that the
    /// replay measures the reference with the gains it will be tracked with.
    /// On the lightest link, a calf pair (0.015 kg m² about the knee), they
    /// give `ω_n ≈ 117 rad/s`, `ζ ≈ 1.2` and `K_d h / I = 0.27` at the 1 ms
    /// control step, well inside the sampled loop's limit of 2. The landing
    /// figures depend on the gains: 150/3 to 400/8 land every front foot pair
    /// within 2.7 cm, 100/2 and 800/16 miss by up to 4.2 cm.
    fn default() -> Self {
        Self {
            kp_n_m_per_rad: 200.0,
            kd_n_m_s_per_rad: 4.0,
        }
    }
}

/// Replay settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReplaySettings {
    /// Period of the joint PD and of the feed-forward samples (s): 1 ms.
    pub control_step_s: f64,
    /// Joint PD gains.
    pub gains: ReplayGains,
    /// Stone length beyond the feet's nominal points on either side (m):
    /// 0.05 m, so that the 0.5 m gait still leaves a 3.4 cm gap between
    /// stones (`D − d − 2m`).
    pub stone_margin_m: f64,
    /// Air time before a contact counts as a landing (s): 50 ms, a sixth of
    /// the flight, so that contact chatter at lift-off is not a landing.
    pub min_air_time_s: f64,
}

impl Default for ReplaySettings {
    fn default() -> Self {
        Self {
            control_step_s: 1e-3,
            gains: ReplayGains::default(),
            stone_margin_m: 0.05,
            min_air_time_s: 0.05,
        }
    }
}

/// What the replay reads from the plant after a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantSample {
    /// Simulation time (s).
    pub time_s: f64,
    /// Generalized coordinates (`a1-model` order).
    pub q: [f64; NQ],
    /// Generalized velocities.
    pub v: [f64; NQ],
    /// Foot-sphere centres `[front, rear][x, z]` (m).
    pub foot_centre_m: [[f64; 2]; 2],
    /// Foot touching the terrain during the last internal step.
    pub foot_contact: [bool; 2],
    /// Stone each foot touched during the last internal step.
    pub foot_stone: [Option<usize>; 2],
    /// A knee, hip or the trunk touched the terrain during the last step.
    pub collision: bool,
    /// The plant reports a fall.
    pub fallen: bool,
}

/// A plant the replay can drive (implemented for `fmu_plant::Plant` in the
/// tests).
pub trait ReplayPlant {
    /// The plant's fixed internal step (s); the replay steps at this size to
    /// time the landings, holding its commands over a control step.
    fn internal_step_s(&self) -> f64;
    /// Places the plant in the state `(q, v)`.
    fn set_state(&mut self, q: &[f64; NQ], v: &[f64; NQ]) -> Result<(), String>;
    /// Advances by `h_s` with per-motor torque commands
    /// `[front hip, front knee, rear hip, rear knee]` (N m).
    fn step(&mut self, h_s: f64, motor_torques_n_m: &[f64; NJ]) -> Result<(), String>;
    /// The current sample.
    fn sample(&self) -> PlantSample;
}

/// Why a replay could not run.
#[derive(Debug, Error)]
pub enum ReplayError {
    /// The timeline's gaits do not fit together.
    #[error("replay timeline: {0}")]
    Timeline(String),
    /// The control step is not a whole number of plant steps, or the gait
    /// step not a whole number of control steps.
    #[error("replay steps: {0}")]
    Steps(String),
    /// The plant refused a state or a step.
    #[error("plant: {0}")]
    Plant(String),
}

/// Gaits played back to back, each starting where the previous one ended.
#[derive(Clone, Debug)]
pub struct Timeline<'a> {
    segments: Vec<&'a Gait>,
    /// World x offset of each segment's frame (m): a periodic gait's frame
    /// moves by `D` per period.
    offsets: Vec<f64>,
    /// Steps of each segment.
    steps: Vec<usize>,
    dt: f64,
    distance: f64,
    foot_distance: f64,
    /// The segments joined into one trajectory in the world frame, sampled
    /// as the controller samples a gait.
    sampler: TrajectorySampler,
}

impl<'a> Timeline<'a> {
    /// One jump of `gait` (periodic or start) plus the front-leg phase of the
    /// periodic gait that follows it, in which the rear feet land: the
    /// periodic gait twice, or the start gait then `periodic`.
    pub fn one_jump(gait: &'a Gait, periodic: &'a Gait) -> Result<Self, ReplayError> {
        if periodic.kind != GaitKind::Periodic {
            return Err(ReplayError::Timeline(format!(
                "the follow-up gait must be periodic, got {}",
                periodic.kind.name()
            )));
        }
        if gait.kind == GaitKind::Stop {
            return Err(ReplayError::Timeline(
                "a stop gait does not jump; replay periodic or start gaits".into(),
            ));
        }
        let same = |a: f64, b: f64| a == b;
        if !same(gait.distance_m, periodic.distance_m)
            || !same(gait.dt_s, periodic.dt_s)
            || !same(gait.foot_distance_m, periodic.foot_distance_m)
        {
            return Err(ReplayError::Timeline(format!(
                "{} gait D = {} m and periodic gait D = {} m differ in distance, dt or d",
                gait.kind.name(),
                gait.distance_m,
                periodic.distance_m
            )));
        }
        let d = gait.distance_m;
        let segments = vec![gait, periodic];
        let offsets = vec![0.0, d];
        let joined = join(&segments, &offsets);
        let sampler = TrajectorySampler::new(&joined, gait.dt_s)
            .map_err(|e| ReplayError::Timeline(e.to_string()))?;
        Ok(Self {
            steps: segments.iter().map(|g| g.trajectory.steps()).collect(),
            segments,
            offsets,
            dt: gait.dt_s,
            distance: d,
            foot_distance: gait.foot_distance_m,
            sampler,
        })
    }

    /// Total duration (s).
    pub fn duration_s(&self) -> f64 {
        self.steps.iter().sum::<usize>() as f64 * self.dt
    }

    /// Segment and step of global step index `k`, `None` past the end.
    fn locate(&self, mut k: usize) -> Option<(usize, usize)> {
        for (s, &n) in self.steps.iter().enumerate() {
            if k < n {
                return Some((s, k));
            }
            k -= n;
        }
        None
    }

    /// Total number of steps.
    fn total_steps(&self) -> usize {
        self.steps.iter().sum()
    }

    /// Reference state (world frame) and feed-forward torques at control
    /// instant `i` of `per_knot` per step, `t = i h_c` with `i` from
    /// `−per_knot/2` (see the module docs). `None` from the end of the last
    /// torque's window, `t_N − dt/2`, on.
    fn sample(&self, i: i64, per_knot: i64, h_c: f64) -> Option<([f64; NQ], [f64; NQ], [f64; NJ])> {
        if (i + per_knot / 2).div_euclid(per_knot) >= self.total_steps() as i64 {
            return None;
        }
        let t = i as f64 * h_c;
        let (q, v) = self.sampler.state_at(t);
        Some((q, v, self.sampler.tau_at(t)))
    }

    /// Stones `[x_start, length, top_z]` (m) for the timeline: stone 0 under
    /// the start, one more per jump, and a spare one (a long jump is not
    /// caught by a stone that is not there).
    pub fn stones(&self, margin_m: f64) -> Vec<[f64; 3]> {
        let d = self.foot_distance;
        (0..3)
            .map(|i| {
                let front = i as f64 * self.distance;
                [front - d - margin_m, d + 2.0 * margin_m, 0.0]
            })
            .collect()
    }

    /// Nominal take-off: the knot after the first segment's last stance step.
    fn take_off_knot(&self) -> Option<usize> {
        let tr = &self.segments[0].trajectory;
        (0..tr.steps())
            .rev()
            .find(|&k| tr.stance[k].front || tr.stance[k].rear)
            .map(|k| k + 1)
    }

    /// Nominal landing of `leg` after the take-off: time (s), foot-centre x
    /// (m) and target point x (m) of its first touchdown, and the stone it
    /// targets (the index of the segment whose stance it begins).
    fn nominal_landing(&self, leg: usize) -> Option<(f64, f64, f64, usize)> {
        let take_off = self.take_off_knot()?;
        // Global step k → (segment, step in segment).
        let total: usize = self.steps.iter().sum();
        let held = |k: usize| {
            self.locate(k)
                .is_some_and(|(s, ks)| self.segments[s].trajectory.stance[ks].has(leg))
        };
        let k = (take_off.max(1)..total).find(|&k| held(k) && !held(k - 1))?;
        let (s, ks) = self.locate(k)?;
        // The touchdown knot k is the first knot of step k; at a segment
        // boundary it is also the previous segment's last knot (the gaits
        // join there), so take it from the segment that owns step k.
        let x = self.offsets[s] + self.segments[s].trajectory.foot_centre[ks][leg][0];
        let target = self.offsets[s] - if leg == 0 { 0.0 } else { self.foot_distance };
        Some((k as f64 * self.dt, x, target, s))
    }
}

/// Where and when one foot pair landed, against its nominal landing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Landing {
    /// Plant time of the first contact (s).
    pub time_s: f64,
    /// The gait's touchdown time (s).
    pub nominal_time_s: f64,
    /// Foot-sphere centre x at first contact (m).
    pub foot_centre_x_m: f64,
    /// The gait's foot-sphere centre x at its touchdown (m).
    pub nominal_foot_centre_x_m: f64,
    /// Rolling contact point `x_foot − r φ_calf` at first contact (m).
    pub contact_x_m: f64,
    /// Target point on the stone (m): `i D` or `i D − d`.
    pub target_x_m: f64,
    /// Stone the foot touched.
    pub stone: Option<usize>,
    /// Stone it should land on.
    pub target_stone: usize,
}

impl Landing {
    /// Landing error of the rolling contact point (m), `contact − target`.
    pub fn error_m(&self) -> f64 {
        self.contact_x_m - self.target_x_m
    }

    /// Error of the sphere centre against the gait's own sphere centre (m).
    pub fn centre_error_m(&self) -> f64 {
        self.foot_centre_x_m - self.nominal_foot_centre_x_m
    }

    /// Touchdown time error (s), positive = late.
    pub fn time_error_s(&self) -> f64 {
        self.time_s - self.nominal_time_s
    }

    /// Landed on the stone it targets.
    pub fn on_target_stone(&self) -> bool {
        self.stone == Some(self.target_stone)
    }
}

impl fmt::Display for Landing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "error {:+6.1} mm (centre {:+6.1} mm), {:+5.1} ms, stone {} (target {})",
            self.error_m() * 1e3,
            self.centre_error_m() * 1e3,
            self.time_error_s() * 1e3,
            self.stone.map_or("none".to_string(), |s| s.to_string()),
            self.target_stone
        )
    }
}

/// Plant state and reference at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracePoint {
    /// Time since the start of the replay (s).
    pub time_s: f64,
    /// Plant generalized coordinates.
    pub q: [f64; NQ],
    /// Plant generalized velocities.
    pub v: [f64; NQ],
    /// Reference coordinates (world frame).
    pub q_ref: [f64; NQ],
    /// Reference velocities.
    pub v_ref: [f64; NQ],
    /// The plant's feet touch the terrain.
    pub foot_contact: [bool; 2],
}

impl TracePoint {
    /// Plant minus reference, coordinates.
    pub fn dq(&self) -> [f64; NQ] {
        std::array::from_fn(|i| self.q[i] - self.q_ref[i])
    }

    /// Plant minus reference, velocities.
    pub fn dv(&self) -> [f64; NQ] {
        std::array::from_fn(|i| self.v[i] - self.v_ref[i])
    }
}

/// Outcome of one replay.
#[derive(Clone, Debug, PartialEq)]
pub struct ReplayReport {
    /// Front feet landing, if they landed.
    pub front: Option<Landing>,
    /// Rear feet landing, if they landed.
    pub rear: Option<Landing>,
    /// Plant state against the reference at the first segment's take-off
    /// knot (the end of its last stance step).
    pub take_off: Option<TracePoint>,
    /// Largest joint tracking error `|q_J − q_J,ref|` before the front
    /// landing (rad).
    pub max_joint_error_rad: f64,
    /// Fraction of control steps in which a motor command was saturated.
    pub saturated_fraction: f64,
    /// A knee, hip or the trunk touched a stone.
    pub collision: bool,
    /// The plant reported a fall.
    pub fallen: bool,
    /// Plant state against the reference at every control instant until the
    /// run ends (for plots and diagnosis).
    pub trace: Vec<TracePoint>,
}

/// Replays `timeline` on `plant` from the first gait's initial state (half a
/// step before it, see the module docs).
pub fn replay<P: ReplayPlant>(
    plant: &mut P,
    model: &GaitModel,
    timeline: &Timeline<'_>,
    settings: &ReplaySettings,
) -> Result<ReplayReport, ReplayError> {
    let h_in = plant.internal_step_s();
    let h_c = settings.control_step_s;
    let ratio = |a: f64, b: f64, what: &str| -> Result<usize, ReplayError> {
        let n = (a / b).round();
        if !(n >= 1.0 && (n * b - a).abs() <= 1e-9 * a) {
            return Err(ReplayError::Steps(format!(
                "{what}: {a} s is not a whole multiple of {b} s"
            )));
        }
        Ok(n as usize)
    };
    let sub = ratio(h_c, h_in, "control step / plant step")?;
    let per_knot = ratio(timeline.dt, h_c, "gait step / control step")?;
    if per_knot % 2 != 0 {
        return Err(ReplayError::Steps(format!(
            "the gait step holds {per_knot} control steps; the half-step start needs an even number"
        )));
    }
    let per_knot = per_knot as i64;
    let half = per_knot / 2;
    let Some((q_start, v_start, _)) = timeline.sample(-half, per_knot, h_c) else {
        return Err(ReplayError::Timeline("empty timeline".into()));
    };
    plant
        .set_state(&q_start, &v_start)
        .map_err(ReplayError::Plant)?;

    let nominal = [timeline.nominal_landing(0), timeline.nominal_landing(1)];
    let take_off_knot = timeline.take_off_knot();
    // Contacts before the nominal take-off belong to the jump that ended in
    // the initial state (the periodic gait's rear feet touch down on stone 0
    // 80 ms after the start), not to the one being measured.
    let t_take_off = take_off_knot.map_or(0.0, |k| k as f64 * timeline.dt);
    let r = model.foot_radius;
    let tau_limit_motor = a1_model::actuation::motor_torque_from_planar(model.tau_max);
    let g = settings.gains;

    let mut landing: [Option<Landing>; 2] = [None, None];
    let mut air_since: [Option<f64>; 2] = [None, None];
    let mut take_off = None;
    let mut max_joint_error: f64 = 0.0;
    let mut saturated = 0usize;
    let mut controls = 0usize;
    let mut collision = false;
    let mut fallen = false;
    let mut trace = Vec::new();
    let mut prev = plant.sample();
    // Times are reported from the gait's t = 0, half a step after the start.
    let t_zero = prev.time_s + half as f64 * h_c;
    let mut i = -half;
    'run: while let Some((q_ref, v_ref, tau_ff)) = timeline.sample(i, per_knot, h_c) {
        let point = TracePoint {
            time_s: prev.time_s - t_zero,
            q: prev.q,
            v: prev.v,
            q_ref,
            v_ref,
            foot_contact: prev.foot_contact,
        };
        if i >= 0 && i % per_knot == 0 && take_off_knot == Some((i / per_knot) as usize) {
            take_off = Some(point);
        }
        trace.push(point);
        let mut motor = [0.0; NJ];
        let mut sat = false;
        for j in 0..NJ {
            let e = q_ref[3 + j] - prev.q[3 + j];
            if landing[0].is_none() {
                max_joint_error = max_joint_error.max(e.abs());
            }
            let tau = tau_ff[j]
                + g.kp_n_m_per_rad * e
                + g.kd_n_m_s_per_rad * (v_ref[3 + j] - prev.v[3 + j]);
            motor[j] = a1_model::actuation::motor_torque_from_planar(tau);
            sat |= motor[j].abs() > tau_limit_motor;
        }
        controls += 1;
        saturated += usize::from(sat);
        for _ in 0..sub {
            plant.step(h_in, &motor).map_err(ReplayError::Plant)?;
            let now = plant.sample();
            collision |= now.collision;
            fallen |= now.fallen;
            for leg in 0..2 {
                if !now.foot_contact[leg] {
                    air_since[leg].get_or_insert(now.time_s);
                    continue;
                }
                let airborne_long =
                    air_since[leg].is_some_and(|t0| now.time_s - t0 >= settings.min_air_time_s);
                air_since[leg] = None;
                if landing[leg].is_some() || !airborne_long || now.time_s - t_zero < t_take_off {
                    continue;
                }
                let Some((t_nom, x_nom, target, stone)) = nominal[leg] else {
                    continue;
                };
                // The contact flag describes the last internal step, which
                // started from `prev`'s state: that is the touchdown state.
                let phi = prev.q[2] + prev.q[3 + 2 * leg] + prev.q[4 + 2 * leg];
                let x = prev.foot_centre_m[leg][0];
                landing[leg] = Some(Landing {
                    time_s: prev.time_s - t_zero,
                    nominal_time_s: t_nom,
                    foot_centre_x_m: x,
                    nominal_foot_centre_x_m: x_nom,
                    contact_x_m: x - r * phi,
                    target_x_m: target,
                    stone: now.foot_stone[leg],
                    target_stone: stone,
                });
            }
            prev = now;
            if landing.iter().all(Option::is_some) || fallen {
                break 'run;
            }
        }
        i += 1;
    }
    Ok(ReplayReport {
        front: landing[0],
        rear: landing[1],
        take_off,
        max_joint_error_rad: max_joint_error,
        saturated_fraction: if controls > 0 {
            saturated as f64 / controls as f64
        } else {
            0.0
        },
        collision,
        fallen,
        trace,
    })
}

/// `segments` back to back as one trajectory in the world frame: each moved
/// along x by its offset, its first knot replacing the previous segment's last
/// (the gaits join there).
fn join(segments: &[&Gait], offsets: &[f64]) -> Trajectory {
    let mut out = Trajectory {
        t: Vec::new(),
        stance: Vec::new(),
        q: Vec::new(),
        v: Vec::new(),
        tau: Vec::new(),
        force: Vec::new(),
        foot_centre: Vec::new(),
        foot_contact: Vec::new(),
    };
    let moved = |p: &[[f64; 2]; 2], dx: f64| p.map(|[x, z]| [x + dx, z]);
    for (s, (g, &dx)) in segments.iter().zip(offsets).enumerate() {
        let tr = &g.trajectory;
        let last = s + 1 == segments.len();
        let knots = if last { tr.steps() + 1 } else { tr.steps() };
        let t0 = out.tau.len() as f64 * g.dt_s;
        for k in 0..knots {
            let mut q = tr.q[k];
            q[0] += dx;
            out.q.push(q);
            out.v.push(tr.v[k]);
            out.t.push(t0 + tr.t[k]);
            out.foot_centre.push(moved(&tr.foot_centre[k], dx));
            out.foot_contact.push(moved(&tr.foot_contact[k], dx));
        }
        out.tau.extend_from_slice(&tr.tau);
        out.force.extend_from_slice(&tr.force);
        out.stance.extend_from_slice(&tr.stance);
    }
    out
}

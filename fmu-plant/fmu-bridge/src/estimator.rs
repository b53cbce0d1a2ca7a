//! State estimation from what a real A1 reports: joint encoders, an IMU and foot force sensors.
//!
//! **Choice.** The linear Kalman filter of the MIT Cheetah 3 state estimator (G. Bledt, M. J.
//! Powell, B. Katz, J. Di Carlo, P. M. Wensing, S. Kim, "MIT Cheetah 3: Design and Control of a
//! Robust, Dynamic Quadruped Robot", IROS 2018, Sec. VI), reduced to the sagittal plane. The
//! orientation comes from the IMU and is taken as known; with it the problem is linear, so
//! the filter is exact-Gaussian, has no linearization point to diverge from, and costs one
//! 10×10 solve per millisecond. A contact-aided invariant EKF (Hartley et al. 2018) would also
//! estimate the orientation, which the A1's IMU already delivers, and needs the bias states to
//! pay off; for a 15 s run on a level course the linear filter is the simpler, testable choice.
//!
//! State `x = [p_x, p_z, v_x, v_z, f1_x, f1_z, f2_x, f2_z, b_x, b_z]` in the world frame: the
//! trunk origin, its velocity, the two sagittal feet (sphere centres) and an accelerometer
//! bias (a random walk; it also takes the tilt error of the reported orientation, which leaks
//! `g sin δθ` into x; the bias states of the contact-aided invariant EKF, Hartley et al. 2018,
//! in their simplest linear form).
//!
//! - **Predict** with the accelerometer: `a = R(θ) a_imu + g − b`, `p += v dt + a dt²/2`,
//!   `v += a dt`; feet and bias constant; `dt` is the robot's `tick` difference of
//!   consecutive accepted states (a master step without a new state runs no filter step).
//!   Process noise `Q = diag(σ_p², σ_p², σ_a², σ_a², σ_f², …, σ_b², σ_b²) dt`,
//!   the feet's inflated by `(1 + (1 − w) k_swing)` where `w ∈ [0, 1]` is the foot's contact
//!   confidence, so a swinging foot's state follows its measurement freely.
//! - **Update**, per foot: the foot relative to the trunk from leg kinematics,
//!   `f_i − p = R(θ) r_i(q)` (noise `σ_r`); the trunk velocity from the foot not slipping,
//!   `v = −d/dt (R r_i)` (noise `σ_v`); and, where the bridge knows the stone under the foot,
//!   its height, `f_i,z = top + r_foot` (noise `σ_h`, off when `σ_h = 0`). All noises are
//!   inflated by `(1 + (1 − w) k_swing)` as above, which is how the Cheetah 3 filter blends
//!   feet in and out of contact without switching its structure; a foot out of contact
//!   (`w = 0`) contributes no measurement at all (measured: even inflated by 10⁴, 300 flight
//!   measurements of a swinging foot's velocity bias the trunk velocity by ~1 m/s).
//!
//! - **Rolling feet and touchdown** (additions to the Cheetah 3 filter, which has point feet):
//!   the A1's feet are spheres (radius ρ) that roll on their contact point, so a stance
//!   foot's centre moves at `ω_calf ρ` along x: the prediction moves it so and the velocity
//!   measurement is `v = ω_calf ρ x̂ − d/dt (R r_i)` (measured in a Case I run through the
//!   bridge: without it the take-off velocity came out 0.3 m/s low). A foot's velocity is not
//!   used in its first `settle` seconds of contact (default 10 ms): at touchdown the foot
//!   still slides and bounces.
//! - **Tangential contact compliance** (an addition): the plant's contact holds a stance
//!   foot with a tangential anchor spring (`k_t` = 3·10⁴ N/m per foot pair; a real foot's rubber
//!   is compliant too), so under a tangential ground force `f_t` its contact point stands
//!   `s = −f_t / k_t` from where it touched down (`s = 0` at touchdown, where the force is 0).
//!   The foot centre then moves by `ω ρ dt + Δs`, and the no-slip velocity measurement is
//!   `v = (ω ρ + ṡ) x̂ − d/dt (R r_i)`. `f_t` is the quasi-static ground force the joint
//!   torques balance (`τ + Jᵀ F = 0`, the motors' `tauEst`); `ṡ` is low-passed over 5 ms
//!   (the torque-based force moves ±10 N from one millisecond to the next with the encoder
//!   noise in the motor PD). Measured on the truth of the Case I run through the bridge that
//!   failed (`a1-emulator replay --until 2.5`, seeds 1-4, with the friction cone below): x
//!   RMS 2.2-3.4 → 0.13-0.19 cm, x max 4.3-9.1 → 0.50-0.71 cm, take-off velocity error of
//!   the first three jumps +0.006..+0.040 → −0.010..+0.002 m/s. This was the systematic error
//!   that made the robot jump short: on each
//!   rear push-off the contact point creeps back 0.4-0.5 cm as the force grows to ~160 N,
//!   which the rolling term alone counts as trunk motion.
//! - **Friction cone** (an addition): a stance foot whose torque-based ground force is outside
//!   the cone, `|f_x| > μ f_z` (μ = 0.8, the study's ground), slips by Coulomb's law and is
//!   treated as out of contact for that step, at once (the speed-based detector below needs
//!   its 10 ms low-pass). Measured with `a1-emulator replay` (seeds 1-2): on the truth of the
//!   lossy Case I run that failed at 4.69 s, x RMS 3.7 → 0.24-0.29 cm, max 10.4-10.8 →
//!   0.8-1.05 cm (a front foot sliding forward at the cone while the rear foot bounced at its
//!   touchdown had dragged the velocity 0.1 m/s off, and both feet were then excluded as
//!   "sliding" against that wrong velocity for the whole next stance); on the two other Case I
//!   truths, no worse (x max 0.51-0.81 → 0.54-0.83 cm, 1.30-1.38 → 1.24-1.31 cm). A margin
//!   inside the cone (0.85 μ, 0.9 μ) was measured and is not better.
//! - **Slip gate** (an addition to the Cheetah 3 filter): a stance foot's velocity
//!   measurement whose normalized innovation exceeds `velocity_gate` standard deviations is
//!   dropped for that step. Measured on the recorded hop of `tests/on_plant.rs`: a foot slipping
//!   at lift-off (1–2.7 m/s while its sensor still reads 60 N) otherwise drags the take-off
//!   velocity 0.4 m/s off, which the flight then integrates.
//! - **Sliding feet** (an addition; Bledt et al. 2018 blend feet by a trust factor from the
//!   gait phase, which the bridge does not know): a stance foot's speed over the ground is the
//!   trunk velocity its kinematics imply against the accelerometer's prediction,
//!   `s = |v_kin,i − v̂⁻|`, low-passed over `slide_tau_s` (10 ms: the compliant contact's anchor
//!   makes it ring at ±0.1 m/s for a few ms without the foot going anywhere). Above
//!   `slip_reset_m_s` (0.08 m/s) the foot is sliding and is treated as out of contact
//!   (re-placed under the legs, no measurement) until `s` falls below half that. This needs
//!   the accelerometer-trusting `accel_noise` (0.05): with 0.5 the prediction follows the
//!   sliding foot and the detector only adds resets (measured with `a1-emulator replay`).
//!
//! Where the drift came from (measured with `a1-emulator replay` on the ground truth of
//! Case I runs through the bridge, 2026-12-18): the take-off velocity error is the kinematic
//! velocity's error at push-off, which with `accel_noise` = 0.5 the filter follows within
//! 3 ms (the contact point rings at ±0.1 m/s on the tangential anchor spring of the plant's
//! contact, 3·10⁴ N/m); and at a landing both feet can slide back 1.1-1.2 cm over 60-80 ms
//! (true foot-centre displacement −0.40 cm against +0.72 cm of rolling, front; +1.07 against
//! +2.28, rear), which a filter that pins the stance feet turns into +1.4 cm of trunk x
//! error; and the rolling term alone overpredicted the rear foot centre's travel on each
//! push-off stance (the contact point creeps back under the tangential force, at ~0.04 m/s,
//! below the sliding threshold: the anchor spring's deflection, now modelled, see
//! "Tangential contact compliance"), so the take-off velocity came out +0.03-0.05 m/s high,
//! the estimate ended ahead and the robot jumped short. Not the cause: the
//! contact detector (on within 1 ms of the plant's contact and off within 0 ms on the
//! closed-loop run), stale states (each accepted packet is one predict over its own `tick`
//! difference; a master step without a packet runs no filter step), nor the IMU lever arm
//! (the emulator's accelerometer is the trunk origin's).
//!
//! Contact is a Schmitt trigger on the foot force sensors: on above `force_on`, off below
//! `force_off`; the confidence `w` ramps linearly from 0 at `force_off` to 1 at `force_on`
//! (and is 0 while the trigger is off).
//!
//! **On a 3D robot** this filter stays sagittal: it rotates by the pitch alone and reads each
//! pair's mean joint angles, so its x and z are along the trunk's heading and up (a yaw ψ
//! makes its x the distance travelled along the heading, not world x: off by `d (1 − cos ψ)`
//! after `d`; a roll leaks into its z and its bias state). The lateral position is
//! [`crate::lateral`]'s, the full 3D filter's y part.

// The filter indexes state rows, feet and axes together (`x[4 + 2 l + k]`); index loops say
// that more plainly than zipped iterators.
#![allow(clippy::needless_range_loop)]

use a1_model::{FootState, Leg, PlanarModel, Poses, QVec, Twists};
use nalgebra::{SMatrix, SVector};

/// Stones the estimator knows (`[x_start, length, top_z]`, m).
pub type StoneMap = Vec<[f64; 3]>;

/// Noise and contact settings (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EstimatorParams {
    /// Random walk of the accelerometer bias state σ_b (m/s²/√s).
    pub accel_bias_noise: f64,
    /// Prior standard deviation of the accelerometer bias state (m/s²); 0 turns the bias
    /// state off (it stays 0).
    pub accel_bias_prior: f64,
    /// Position process noise σ_p (m/√s).
    pub position_process_noise: f64,
    /// Accelerometer (velocity process) noise σ_a (m/s²·√s). Small: over the 30-50 ms it takes
    /// the filter to average the stance feet's velocities, the accelerometer is the better
    /// sensor (white noise 0.1 m/s² per 1 kHz sample is 0.003 m/s²·√s; a 0.05 m/s² bias moves
    /// the velocity 2.5 mm/s in 50 ms), while a stance foot's kinematic velocity rings at
    /// ±0.1 m/s with the compliant contact and slides at touchdown.
    pub accel_noise: f64,
    /// Foot process noise in stance σ_f (m/√s).
    pub foot_process_noise: f64,
    /// Leg-kinematics foot position noise σ_r (m).
    pub kinematics_position_noise: f64,
    /// Leg-kinematics velocity noise σ_v (m/s).
    pub kinematics_velocity_noise: f64,
    /// Stance-foot height noise σ_h (m); 0 turns the height measurement off.
    pub foot_height_noise: f64,
    /// Inflation of a swinging foot's noises `k_swing` (1).
    pub swing_inflation: f64,
    /// Gate of a stance foot's velocity measurement (in standard deviations of its
    /// innovation): a foot whose kinematic velocity disagrees more is slipping and is not
    /// used this step; 0 turns the gate off.
    pub velocity_gate: f64,
    /// A foot's velocity measurement is used only once it has been in contact this long (s):
    /// at touchdown the foot is still sliding and bouncing.
    pub settle_s: f64,
    /// A stance foot whose speed over the ground (low-passed, see `slide_tau_s`) exceeds this
    /// is sliding and is treated as out of contact until it is below half of it (m/s); 0 turns
    /// the sliding detector off.
    pub slip_reset_m_s: f64,
    /// Time constant of the sliding detector's low-pass of a foot's speed (s).
    pub slide_tau_s: f64,
    /// Contact on above this normal force per sagittal foot pair (N).
    pub force_on_n: f64,
    /// Contact off below this (N).
    pub force_off_n: f64,
    /// Tangential stiffness of a stance foot's contact per sagittal foot pair `k_t` (N/m):
    /// under a tangential ground force `f_t` the contact point stands `−f_t / k_t` from where
    /// it touched down, so the foot centre moves by `ω ρ dt` plus the change of that
    /// deflection. `f_t` is the quasi-static force the joint torques balance. 0 turns it off.
    pub contact_tangential_stiffness_n_per_m: f64,
    /// Friction coefficient of the ground μ: a stance foot whose torque-based ground force is
    /// outside the friction cone (`|f_x| > μ f_z`) is slipping (Coulomb) and is treated as out
    /// of contact for that step; 0 turns it off.
    pub friction_coefficient: f64,
    /// How much of a rolling sphere's motion a stance foot's centre makes: 1 rolls it by
    /// `ω_calf ρ` (measured on A1Plant's contact, see "Rolling feet"), 0 holds it where it
    /// touched down (a contact that resists rolling, as MuJoCo's `condim` 6 with Menagerie's
    /// rolling friction does). The lateral filter's rolling term scales with it too.
    pub foot_rolling: f64,
}

impl Default for EstimatorParams {
    /// The values tuned on recorded Case I trajectories (`a1-emulator replay`, and the test
    /// `tests/recorded_case1.rs`). The XML's start values are the same (`kf_*`).
    fn default() -> Self {
        Self {
            accel_bias_noise: 0.01,
            accel_bias_prior: 0.1,
            position_process_noise: 0.002,
            accel_noise: 0.05,
            foot_process_noise: 0.002,
            kinematics_position_noise: 0.003,
            kinematics_velocity_noise: 0.05,
            foot_height_noise: 0.005,
            swing_inflation: 1e4,
            velocity_gate: 3.0,
            settle_s: 0.01,
            slip_reset_m_s: 0.08,
            slide_tau_s: 0.01,
            force_on_n: 40.0,
            force_off_n: 15.0,
            contact_tangential_stiffness_n_per_m: 3.0e4,
            friction_coefficient: 0.8,
            foot_rolling: 1.0,
        }
    }
}

/// Contact from foot force: thresholds with hysteresis, and a confidence.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactDetector {
    /// Current state `[front, rear]`.
    pub contact: [bool; 2],
    /// Confidence `[front, rear]` in [0, 1].
    pub confidence: [f64; 2],
}

impl ContactDetector {
    /// Updates from the normal force of each sagittal foot pair (N).
    pub fn update(&mut self, force_n: [f64; 2], on_n: f64, off_n: f64) {
        for l in 0..2 {
            let f = force_n[l];
            if self.contact[l] {
                if f < off_n {
                    self.contact[l] = false;
                }
            } else if f > on_n {
                self.contact[l] = true;
            }
            self.confidence[l] = if self.contact[l] {
                ((f - off_n) / (on_n - off_n)).clamp(0.0, 1.0)
            } else {
                0.0
            };
        }
    }
}

/// What one state packet gives the estimator, already planar.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measurement {
    /// Time since the previous measurement (s), from the robot's clock.
    pub dt_s: f64,
    /// Trunk pitch (rad, positive nose down).
    pub pitch_rad: f64,
    /// Pitch rate (rad/s).
    pub pitch_rate_rad_s: f64,
    /// Specific force in the trunk frame `(x, z)` (m/s²).
    pub accel_body_m_s2: [f64; 2],
    /// `[front hip, front knee, rear hip, rear knee]` (rad).
    pub joint_angles_rad: [f64; 4],
    /// Joint rates (rad/s).
    pub joint_rates_rad_s: [f64; 4],
    /// Normal force per sagittal foot pair `[front, rear]` (N).
    pub foot_force_n: [f64; 2],
    /// Sagittal joint torques (both motors of a pair together) `[front hip, front knee, rear
    /// hip, rear knee]` (N m), from the motors' `tauEst`; all 0 if unknown (the tangential
    /// deflection is then 0).
    pub joint_torques_n_m: [f64; 4],
}

const N: usize = 10;
/// Variance of a foot's position while it is out of contact (m²): (1 m)², far above anything
/// the legs' reach makes plausible, so a touchdown measurement places the foot alone.
const SWING_FOOT_VARIANCE_M2: f64 = 1.0;
const M: usize = 10;
/// Longest a stance foot is treated as sliding (s): the landing slides measured on Case I
/// last 60-80 ms (0.1 s cut some of them short: x max on the Case I replays 4.1 → 6.4 cm).
const SLIDE_MAX_S: f64 = 0.2;
/// Time constant of the low-pass of a stance foot's contact deflection rate (s). Measured with
/// `a1-emulator replay` on the truth of nine Case I runs through the bridge (clean and lossy,
/// seeds 1-3 of the replay's sensor draws, 27 replays, with the friction-cone check): mean x
/// RMS 0.51 cm and worst x max 3.68 cm at 3 ms, 0.55 / 1.71 cm at 5 ms, 0.97 / 4.08 cm at
/// 10 ms, 1.02 / 5.35 cm at 20 ms (on one truth alone, before the cone check: x RMS 0.40-0.57
/// cm unfiltered, 0.11-0.23 at 3 ms, 0.28-0.69 at 5 ms). Shorter lets the torque-based
/// force's noise through (±10-15 N from one millisecond to the next, ±0.3-0.5 m/s of rate);
/// longer lags the push-off's force ramp.
const DEFLECTION_RATE_TAU_S: f64 = 0.005;
/// A sliding foot stops sliding below this fraction of `slip_reset_m_s`.
const SLIDE_OFF_FRACTION: f64 = 0.5;

/// The filter.
#[derive(Clone, Debug)]
pub struct Estimator {
    params: EstimatorParams,
    model: PlanarModel,
    stones: StoneMap,
    x: SVector<f64, N>,
    p: SMatrix<f64, N, N>,
    /// Contact detection.
    pub contact: ContactDetector,
    initialized: bool,
    /// Velocity measurements refused by the slip gate.
    pub gated: u64,
    /// Foot-steps treated as out of contact because the foot moved over the ground.
    pub slipping_steps: u64,
    /// Foot positions relative to the trunk, world frame, of the last measurement.
    rel_feet: [[f64; 2]; 2],
    rel_feet_vel: [[f64; 2]; 2],
    /// Rolling speed of each foot sphere's centre over a stationary contact point (m/s).
    rolling: [f64; 2],
    /// Quasi-static tangential (world x) ground force on each foot pair from the joint
    /// torques (N), of the last measurement.
    tangential_force_n: [f64; 2],
    /// Its normal (world z) component (N).
    normal_force_n: [f64; 2],
    /// Each stance foot's tangential contact deflection `−f_t / k_t` (m), and its rate (m/s).
    deflection_m: [f64; 2],
    deflection_rate_m_s: [f64; 2],
    /// Time each foot has been in contact (s).
    in_contact_s: [f64; 2],
    /// Each foot's speed over the ground from kinematics and the predicted trunk (m/s).
    slip_m_s: [f64; 2],
    /// Whether each foot is sliding.
    sliding: [bool; 2],
    /// For how long (s).
    sliding_s: [f64; 2],
    /// Taken back after SLIDE_MAX_S: not excluded again until its speed came down.
    slide_blocked: [bool; 2],
}

/// The estimate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Estimate {
    /// Trunk origin (m).
    pub base_position_m: [f64; 2],
    /// Its velocity (m/s).
    pub base_velocity_m_s: [f64; 2],
    /// Feet `[front, rear]` (m): the trunk estimate plus the leg kinematics.
    pub foot_positions_m: [[f64; 2]; 2],
    /// Their velocities (m/s).
    pub foot_velocities_m_s: [[f64; 2]; 2],
    /// Standard deviations of `[p_x, p_z, v_x, v_z]` (m, m/s).
    pub std: [f64; 4],
}

fn rotate(theta: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = theta.sin_cos();
    let r = a1_model::planar::rotate(c, s, nalgebra::Vector2::new(v[0], v[1]));
    [r.x, r.y]
}

impl Estimator {
    /// A filter for `model` with the stones it knows; it starts at the first measurement, with
    /// the feet on `start_stone` and the trunk at `start_x` (None: feet centred on the stone).
    pub fn new(params: EstimatorParams, model: PlanarModel, stones: StoneMap) -> Self {
        Self {
            params,
            model,
            stones,
            x: SVector::zeros(),
            p: SMatrix::identity(),
            contact: ContactDetector::default(),
            initialized: false,
            gated: 0,
            slipping_steps: 0,
            rel_feet: [[0.0; 2]; 2],
            rel_feet_vel: [[0.0; 2]; 2],
            rolling: [0.0; 2],
            tangential_force_n: [0.0; 2],
            normal_force_n: [0.0; 2],
            deflection_m: [0.0; 2],
            deflection_rate_m_s: [0.0; 2],
            in_contact_s: [0.0; 2],
            slip_m_s: [0.0; 2],
            sliding: [false; 2],
            sliding_s: [0.0; 2],
            slide_blocked: [false; 2],
        }
    }

    /// The trunk velocity each foot's kinematics says, assuming it does not slip,
    /// `[front, rear][x, z]` (m/s), of the last measurement (for diagnostics).
    pub fn kinematic_velocities(&self) -> [[f64; 2]; 2] {
        [0, 1].map(|l| {
            [
                self.rolling[l] + self.deflection_rate_m_s[l] - self.rel_feet_vel[l][0],
                -self.rel_feet_vel[l][1],
            ]
        })
    }

    /// Each stance foot's low-passed speed over the ground (m/s) and whether it is sliding.
    pub fn sliding(&self) -> ([f64; 2], [bool; 2]) {
        (self.slip_m_s, self.sliding)
    }

    /// Whether a measurement has initialized the filter.
    pub fn is_initialized(&self) -> bool {
        self.initialized
    }

    /// The top of the stone under `x` (m), if the map has one there.
    fn stone_top(&self, x: f64) -> Option<f64> {
        self.stones
            .iter()
            .find(|s| x >= s[0] && x <= s[0] + s[1])
            .map(|s| s[2])
    }

    fn kinematics(&mut self, m: &Measurement) {
        let j = m.joint_angles_rad;
        let dj = m.joint_rates_rad_s;
        let q = QVec::from([0.0, 0.0, m.pitch_rad, j[0], j[1], j[2], j[3]]);
        let qd = QVec::from([0.0, 0.0, m.pitch_rate_rad_s, dj[0], dj[1], dj[2], dj[3]]);
        let poses = Poses::new(&self.model, &q);
        let twists = Twists::new(&self.model, &poses, &qd);
        let rho = self.model.geometry.foot_radius_m;
        for leg in Leg::ALL {
            let l = leg.index();
            let f = FootState::new(&self.model, &poses, &twists, leg);
            self.rel_feet[l] = [f.position.x, f.position.y];
            self.rel_feet_vel[l] = [f.velocity.x, f.velocity.y];
            // The calf's absolute rate: trunk pitch rate + hip + knee (all about +y). A sphere
            // of radius ρ rolling on a stationary contact point below it moves its centre at
            // ω ρ along +x (planar::y_cross of (0, −ρ)).
            let omega = m.pitch_rate_rad_s + dj[2 * l] + dj[2 * l + 1];
            self.rolling[l] = self.params.foot_rolling * omega * rho;
            // The pair's joint torques balance the ground force on its foot, quasi-statically
            // (the legs are light): τ + Jᵀ F = 0, J the foot's Jacobian in hip and knee.
            let jj = nalgebra::Matrix2::new(
                f.jacobian[(0, leg.hip_q())],
                f.jacobian[(0, leg.knee_q())],
                f.jacobian[(1, leg.hip_q())],
                f.jacobian[(1, leg.knee_q())],
            );
            let tau =
                nalgebra::Vector2::new(m.joint_torques_n_m[2 * l], m.joint_torques_n_m[2 * l + 1]);
            let force = jj
                .transpose()
                .try_inverse()
                .map_or(nalgebra::Vector2::zeros(), |inv| -(inv * tau));
            self.tangential_force_n[l] = force.x;
            self.normal_force_n[l] = force.y;
        }
    }

    /// The tangential deflection of each stance foot's contact (m) and its quasi-static
    /// tangential force (N), of the last measurement (for diagnostics).
    pub fn contact_deflection(&self) -> ([f64; 2], [f64; 2]) {
        (self.deflection_m, self.tangential_force_n)
    }

    /// Starts the filter: trunk at `x0` (m), the lower foot on the stone under it.
    fn initialize(&mut self, x0: Option<f64>) {
        let r = self.model.geometry.foot_radius_m;
        let first = self.stones.first().copied().unwrap_or([-1.0, 2.0, 0.0]);
        let px = x0.unwrap_or_else(|| {
            first[0] + 0.5 * first[1] - 0.5 * (self.rel_feet[0][0] + self.rel_feet[1][0])
        });
        let lowest = self.rel_feet[0][1].min(self.rel_feet[1][1]);
        let pz = first[2] + r - lowest;
        self.x = SVector::from([
            px,
            pz,
            0.0,
            0.0,
            px + self.rel_feet[0][0],
            pz + self.rel_feet[0][1],
            px + self.rel_feet[1][0],
            pz + self.rel_feet[1][1],
            0.0,
            0.0,
        ]);
        // 5 mm on the start pose, 5 cm/s on the velocity.
        self.p = SMatrix::from_diagonal(&SVector::from([
            2.5e-5,
            2.5e-5,
            2.5e-3,
            2.5e-3,
            2.5e-5,
            2.5e-5,
            2.5e-5,
            2.5e-5,
            self.params.accel_bias_prior.powi(2),
            self.params.accel_bias_prior.powi(2),
        ]));
        self.initialized = true;
    }

    /// One measurement: predict over `dt_s`, then update. `start_x` is used by the first one.
    pub fn update(&mut self, m: &Measurement, start_x: Option<f64>) {
        let pr = self.params;
        self.contact
            .update(m.foot_force_n, pr.force_on_n, pr.force_off_n);
        self.kinematics(m);
        if !self.initialized {
            self.initialize(start_x);
            return;
        }
        let dt = m.dt_s.clamp(0.0, 0.05);
        // Tangential contact compliance. The plant's (and a rubber foot's) contact holds the
        // foot with a tangential spring: under a tangential force f_t the contact point stands
        // s = −f_t / k_t from where the foot touched down (s = 0 at touchdown, no force), so
        // the foot centre moves by ω ρ dt + Δs and the no-slip trunk velocity is
        // ω ρ + ṡ − d/dt (R r). Measured on Case I's push-offs: the rear foot's contact point
        // creeps back 0.4-0.5 cm as the push-off force grows to ~160 N (3·10⁴ N/m).
        let kt = pr.contact_tangential_stiffness_n_per_m;
        let mut deflection_step = [0.0; 2];
        for l in 0..2 {
            let s_now = if self.contact.contact[l] && kt > 0.0 {
                -self.tangential_force_n[l] / kt
            } else {
                0.0
            };
            deflection_step[l] = s_now - self.deflection_m[l];
            // Its rate, low-passed: the torque-based force carries the motor PD's share of the
            // encoder noise, ±10 N from one millisecond to the next, which is ±0.3 m/s of
            // deflection rate.
            let rate = if dt > 0.0 {
                deflection_step[l] / dt
            } else {
                0.0
            };
            let beta = (dt / DEFLECTION_RATE_TAU_S).min(1.0);
            self.deflection_rate_m_s[l] = if self.contact.contact[l] {
                self.deflection_rate_m_s[l] + beta * (rate - self.deflection_rate_m_s[l])
            } else {
                0.0
            };
            self.deflection_m[l] = s_now;
        }
        // Predict.
        let g = self.model.gravity_m_s2;
        let a_w = rotate(m.pitch_rad, m.accel_body_m_s2);
        // The accelerometer's bias, and the tilt error of the reported orientation (which
        // leaks g sin(δθ) into x), as one world-frame bias b: a = R a_imu + g − b.
        let a = [a_w[0] - self.x[8], a_w[1] - g - self.x[9]];
        let mut f = SMatrix::<f64, N, N>::identity();
        f[(0, 2)] = dt;
        f[(1, 3)] = dt;
        for k in 0..2 {
            f[(k, 8 + k)] = -0.5 * dt * dt;
            f[(2 + k, 8 + k)] = -dt;
        }
        for k in 0..2 {
            self.x[k] += self.x[k + 2] * dt + 0.5 * a[k] * dt * dt;
            self.x[k + 2] += a[k] * dt;
        }
        // Sliding feet. A stance foot's speed over the ground is the kinematic trunk velocity
        // it implies against the trunk velocity the accelerometer predicts; low-passed over
        // `slide_tau_s` (the compliant contact's anchor makes the instantaneous value ring at
        // ±0.1 m/s without the foot going anywhere) and with hysteresis, a foot faster than
        // `slip_reset_m_s` is sliding and is treated as out of contact: re-placed under the
        // legs, no measurement. Kept, a foot that slides 1-2 cm at a touchdown drags the trunk
        // estimate with it (measured on Case I through the bridge: +1.4 cm and +0.06 m/s in
        // the first 50 ms after the first landing).
        let kv = self.kinematic_velocities();
        let alpha = (dt / pr.slide_tau_s.max(1e-6)).min(1.0);
        let mut w = self.contact.confidence;
        for l in 0..2 {
            let speed_now = (kv[l][0] - self.x[2]).hypot(kv[l][1] - self.x[3]);
            if !self.contact.contact[l] {
                self.slip_m_s[l] = 0.0;
                self.sliding[l] = false;
                self.slide_blocked[l] = false;
                self.sliding_s[l] = 0.0;
                continue;
            }
            self.slip_m_s[l] = if self.in_contact_s[l] == 0.0 {
                speed_now
            } else {
                self.slip_m_s[l] + alpha * (speed_now - self.slip_m_s[l])
            };
            let speed = self.slip_m_s[l];
            if pr.slip_reset_m_s > 0.0 {
                if speed < SLIDE_OFF_FRACTION * pr.slip_reset_m_s {
                    self.sliding[l] = false;
                    self.slide_blocked[l] = false;
                } else if speed > pr.slip_reset_m_s && !self.slide_blocked[l] {
                    self.sliding[l] = true;
                }
            }
            // A "slide" that outlasts SLIDE_MAX_S is rather the trunk velocity estimate being
            // off (after a long flight on a tilted or biased accelerometer): with every stance
            // foot excluded nothing would ever correct it (measured on the noisy hop of
            // tests/on_plant.rs: z drifted 5 cm while both feet stood). The foot is taken
            // back and not excluded again until its speed has come down.
            self.sliding_s[l] = if self.sliding[l] {
                self.sliding_s[l] + dt
            } else {
                0.0
            };
            if self.sliding_s[l] > SLIDE_MAX_S {
                self.sliding[l] = false;
                self.slide_blocked[l] = true;
                self.sliding_s[l] = 0.0;
            }
            // At the friction cone the contact slips (Coulomb): the torque-based force says so
            // at once, where the speed above needs its low-pass.
            let at_cone = pr.friction_coefficient > 0.0
                && self.tangential_force_n[l].abs()
                    > pr.friction_coefficient * self.normal_force_n[l].max(0.0);
            if self.sliding[l] || at_cone {
                w[l] = 0.0;
                self.slipping_steps += 1;
            }
        }
        for l in 0..2 {
            self.in_contact_s[l] = if self.contact.contact[l] {
                self.in_contact_s[l] + dt
            } else {
                0.0
            };
            // A stance foot's centre rolls with the calf.
            if w[l] > 0.0 {
                self.x[4 + 2 * l] += self.rolling[l] * dt + deflection_step[l];
            }
        }
        let infl = |l: usize| 1.0 + (1.0 - w[l]) * pr.swing_inflation;
        let mut q = SVector::<f64, N>::zeros();
        q[0] = pr.position_process_noise.powi(2);
        q[1] = q[0];
        q[2] = pr.accel_noise.powi(2);
        q[3] = q[2];
        q[8] = pr.accel_bias_noise.powi(2);
        q[9] = q[8];
        for l in 0..2 {
            let v = pr.foot_process_noise.powi(2) * infl(l);
            q[4 + 2 * l] = v;
            q[5 + 2 * l] = v;
        }
        self.p = f * self.p * f.transpose() + SMatrix::from_diagonal(&(q * dt.max(1e-4)));
        // A foot out of contact is where the legs put it, with no memory of where it stood and
        // no correlation with the trunk: at its touchdown the position measurement then places
        // the foot and leaves the trunk alone. (Kept at its lift-off point instead, a foot that
        // flew 0.7 m pulls the trunk back by its share of the innovation: 5-10 cm per landing,
        // measured on Case I through the bridge.)
        for l in 0..2 {
            if w[l] > 0.0 {
                continue;
            }
            for k in 0..2 {
                let i = 4 + 2 * l + k;
                self.x[i] = self.x[k] + self.rel_feet[l][k];
                for j in 0..N {
                    self.p[(i, j)] = 0.0;
                    self.p[(j, i)] = 0.0;
                }
                self.p[(i, i)] = SWING_FOOT_VARIANCE_M2;
            }
        }

        // Update.
        let mut h = SMatrix::<f64, M, N>::zeros();
        let mut y = SVector::<f64, M>::zeros();
        let mut r = SVector::<f64, M>::zeros();
        let big = 1e12; // an empty row (H = 0): its variance only keeps S invertible
        for l in 0..2 {
            let rel = self.rel_feet[l];
            let rel_v = self.rel_feet_vel[l];
            // A foot out of contact says nothing about the trunk: its rows stay empty.
            let used = w[l] > 0.0;
            for k in 0..2 {
                // f_l - p = rel
                let row = 2 * l + k;
                if !used {
                    r[row] = big;
                    r[row + 4] = big;
                    continue;
                }
                h[(row, k)] = -1.0;
                h[(row, 4 + 2 * l + k)] = 1.0;
                y[row] = rel[k];
                r[row] = pr.kinematics_position_noise.powi(2) * infl(l);
                // v = rolling - rel_v, once the contact has settled
                let row = 4 + 2 * l + k;
                if self.in_contact_s[l] < pr.settle_s {
                    r[row] = big;
                    continue;
                }
                h[(row, 2 + k)] = 1.0;
                let roll = if k == 0 {
                    self.rolling[l] + self.deflection_rate_m_s[l]
                } else {
                    0.0
                };
                y[row] = roll - rel_v[k];
                r[row] = pr.kinematics_velocity_noise.powi(2) * infl(l);
            }
            let row = 8 + l;
            let top = self.stone_top(self.x[4 + 2 * l]);
            match top {
                Some(top) if used && pr.foot_height_noise > 0.0 => {
                    h[(row, 5 + 2 * l)] = 1.0;
                    y[row] = top + self.model.geometry.foot_radius_m;
                    r[row] = pr.foot_height_noise.powi(2) * infl(l);
                }
                _ => r[row] = big,
            }
        }
        // Slip gate: a stance foot whose velocity innovation is beyond the gate is not used.
        if pr.velocity_gate > 0.0 {
            for l in 0..2 {
                if r[4 + 2 * l] >= big {
                    continue;
                }
                let mut d2 = 0.0;
                for k in 0..2 {
                    let row = 4 + 2 * l + k;
                    let innov = y[row] - self.x[2 + k];
                    d2 += innov * innov / (self.p[(2 + k, 2 + k)] + r[row]);
                }
                if d2 > pr.velocity_gate * pr.velocity_gate {
                    self.gated += 1;
                    for k in 0..2 {
                        let row = 4 + 2 * l + k;
                        h[(row, 2 + k)] = 0.0;
                        r[row] = big;
                    }
                }
            }
        }
        let s = h * self.p * h.transpose() + SMatrix::from_diagonal(&r);
        let Some(chol) = s.cholesky() else {
            return; // not positive definite: skip the update, keep the prediction
        };
        let pht = self.p * h.transpose();
        let k = chol.solve(&pht.transpose()).transpose();
        let innovation = y - h * self.x;
        self.x += k * innovation;
        let i_kh = SMatrix::<f64, N, N>::identity() - k * h;
        // Joseph form: stays symmetric positive semi-definite.
        self.p = i_kh * self.p * i_kh.transpose()
            + k * SMatrix::<f64, M, M>::from_diagonal(&r) * k.transpose();
    }

    /// The current estimate.
    pub fn estimate(&self) -> Estimate {
        let p = [self.x[0], self.x[1]];
        let v = [self.x[2], self.x[3]];
        let mut e = Estimate {
            base_position_m: p,
            base_velocity_m_s: v,
            std: [0, 1, 2, 3].map(|k| self.p[(k, k)].max(0.0).sqrt()),
            ..Estimate::default()
        };
        for l in 0..2 {
            for k in 0..2 {
                e.foot_positions_m[l][k] = p[k] + self.rel_feet[l][k];
                e.foot_velocities_m_s[l][k] = v[k] + self.rel_feet_vel[l][k];
            }
        }
        e
    }
}

impl Estimator {
    /// The filter's state as numbers (mean, covariance, contact, initialized), for FMU states.
    pub fn snapshot(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self.x.iter().copied().collect();
        v.extend(self.p.iter().copied());
        for l in 0..2 {
            v.push(f64::from(u8::from(self.contact.contact[l])));
            v.push(self.contact.confidence[l]);
        }
        v.push(f64::from(u8::from(self.initialized)));
        v.extend(self.in_contact_s);
        v.extend(self.deflection_m);
        v.extend(self.deflection_rate_m_s);
        v
    }

    /// Length of [`Estimator::snapshot`].
    pub const SNAPSHOT_LEN: usize = N + N * N + 4 + 1 + 2 + 4;

    /// Restores [`Estimator::snapshot`]; `false` (and nothing changed) if `v` has the wrong
    /// length.
    pub fn restore(&mut self, v: &[f64]) -> bool {
        if v.len() != Self::SNAPSHOT_LEN {
            return false;
        }
        self.x = SVector::from_iterator(v[..N].iter().copied());
        self.p = SMatrix::from_iterator(v[N..N + N * N].iter().copied());
        let c = &v[N + N * N..];
        for l in 0..2 {
            self.contact.contact[l] = c[2 * l] != 0.0;
            self.contact.confidence[l] = c[2 * l + 1];
        }
        self.initialized = c[4] != 0.0;
        self.in_contact_s = [c[5], c[6]];
        self.deflection_m = [c[7], c[8]];
        self.deflection_rate_m_s = [c[9], c[10]];
        true
    }
}

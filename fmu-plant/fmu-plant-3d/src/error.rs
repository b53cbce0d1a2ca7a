//! The plant's errors. Each names what is wrong: the configuration field, the command field
//! and motor, the MuJoCo message.

use thiserror::Error;

/// Why a plant could not be built or stepped.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum Plant3dError {
    /// A configuration field is out of its domain; the message names the field.
    #[error("configuration: {0}")]
    Config(String),
    /// The MJCF text (Menagerie's `a1.xml`) could not be parsed or lacks an element the plant
    /// needs.
    #[error("robot model (a1.xml): {0}")]
    Model(String),
    /// MuJoCo refused to compile the scene.
    #[error("MuJoCo could not compile the scene: {0}")]
    Compile(String),
    /// The initial pose does not fit the first stone.
    #[error("initial pose: {0}")]
    InitialPose(String),
    /// A motor command field is not finite; the state is unchanged.
    #[error("motor command `{field}` of motor {motor} must be finite, got {value}")]
    NonFiniteCommand {
        /// Field (`tau`, `q_des`, `dq_des`, `kp`, `kd`).
        field: &'static str,
        /// Motor name (`FR_abduction`, ...).
        motor: &'static str,
        /// The offending value.
        value: f64,
    },
    /// The communication step is not a positive whole multiple of the internal step.
    #[error(
        "communication step {h_s} s is not a positive whole multiple of the internal step \
         {dt_s} s (parameter `internal_step`)"
    )]
    StepSize {
        /// Requested communication step (s).
        h_s: f64,
        /// MuJoCo timestep (s).
        dt_s: f64,
    },
    /// MuJoCo reported a fatal error; the plant cannot continue (restore a saved state or
    /// rebuild it).
    #[error("MuJoCo error at t = {time_s} s: {message}")]
    MuJoCo {
        /// Simulation time of the failing step (s).
        time_s: f64,
        /// MuJoCo's message.
        message: String,
    },
    /// The simulation diverged or MuJoCo's arena overflowed; MuJoCo's warning is named. The
    /// plant cannot continue (restore a saved state or rebuild it).
    #[error("simulation failed at t = {time_s} s: {message}")]
    Diverged {
        /// Simulation time where it was detected (s).
        time_s: f64,
        /// MuJoCo's warning.
        message: String,
    },
    /// A state vector of the wrong length or with non-finite entries.
    #[error("state: {0}")]
    State(String),
    /// An earlier error left the MuJoCo data inconsistent.
    #[error("the plant failed earlier ({0}); restore a saved state or rebuild it")]
    Failed(String),
}

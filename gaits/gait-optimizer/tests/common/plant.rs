//! `gait_optimizer::replay::ReplayPlant` for the `fmu-plant` physics, and the plant of
//! a replay: the default plant configuration (nominal robot, ideal
//! drivetrain, Hunt–Crossley contact with stick–slip friction μ = 0.8, 0.1 ms
//! internal step) on the timeline's stones. Shared by `tests/plant_replay.rs`
//! and `examples/replay.rs`.

use a1_model::QVec;
use fmu_plant::{Plant, PlantConfig, Stone, Terrain};
use gait_optimizer::model::{NJ, NQ};
use gait_optimizer::replay::{PlantSample, ReplayPlant, Timeline};

/// The `fmu-plant` physics behind [`ReplayPlant`].
pub struct FmuPlant(pub Plant);

impl FmuPlant {
    /// Default plant on the stones of `timeline` (margin `margin_m`).
    pub fn for_timeline(timeline: &Timeline<'_>, margin_m: f64) -> Result<Self, String> {
        let stones: Vec<Stone> = timeline
            .stones(margin_m)
            .iter()
            .map(|s| Stone::new(s[0], s[1], s[2]))
            .collect();
        let terrain = Terrain::new(&stones).map_err(|e| e.to_string())?;
        Plant::new(PlantConfig::on(terrain))
            .map(FmuPlant)
            .map_err(|e| e.to_string())
    }
}

impl ReplayPlant for FmuPlant {
    fn internal_step_s(&self) -> f64 {
        self.0.config().internal_step_s
    }

    fn set_state(&mut self, q: &[f64; NQ], v: &[f64; NQ]) -> Result<(), String> {
        self.0
            .set_state(&QVec::from_column_slice(q), &QVec::from_column_slice(v))
            .map_err(|e| e.to_string())
    }

    fn step(&mut self, h_s: f64, motor_torques_n_m: &[f64; NJ]) -> Result<(), String> {
        self.0
            .do_step(h_s, motor_torques_n_m)
            .map_err(|e| e.to_string())
    }

    fn sample(&self) -> PlantSample {
        let o = self.0.outputs();
        let st = self.0.state();
        PlantSample {
            time_s: o.time_s,
            q: std::array::from_fn(|i| st.q[i]),
            v: std::array::from_fn(|i| st.qd[i]),
            foot_centre_m: o.foot_positions_m,
            foot_contact: o.foot_contact,
            foot_stone: o.foot_stone_index.map(|i| usize::try_from(i).ok()),
            collision: o.collision,
            fallen: o.fallen,
        }
    }
}

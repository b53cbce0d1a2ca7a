//! The jump evaluation as the master sees it: an [`fmi_master::Evaluator`] that asks for the
//! plant's and the MPC's signals by name (`evaluate::signals`) and decodes each tick's
//! values by the position it recorded when it asked, never by a bare index.

use fmi_master::{Evaluator as MasterEvaluator, Report, SignalGroup};

use crate::course::Course;
use crate::evaluate::{signals, Evaluator, MpcSample, PlantSample};
use crate::sections::Roles;

/// Where each plant signal is in its group's values.
struct PlantLayout {
    contact: [usize; 2],
    foot_x: [usize; 2],
    stone: [usize; 2],
    collision: usize,
    fallen: usize,
    base_v: [usize; 2],
    pitch_rate: usize,
    torque: [usize; 4],
}

/// Where each MPC signal is in its group's values.
struct MpcLayout {
    force: [[usize; 2]; 2],
    solve_time_ms: usize,
}

/// Names asked for, and the position each one got.
#[derive(Default)]
struct Asked(Vec<String>);

impl Asked {
    fn at(&mut self, name: &str) -> usize {
        self.0.push(name.to_string());
        self.0.len() - 1
    }
}

const PLANT: usize = 0;
const MPC: usize = 1;

/// The jump evaluation, fed by the master.
pub struct JumpObserver {
    evaluator: Evaluator,
    groups: Vec<SignalGroup>,
    plant: PlantLayout,
    mpc: MpcLayout,
}

impl JumpObserver {
    /// Judges a run of `course`, reading the components named by `roles`.
    pub fn new(course: &Course, roles: &Roles) -> JumpObserver {
        use signals::{mpc as m, plant as p};
        let mut a = Asked::default();
        let plant = PlantLayout {
            contact: p::CONTACT.map(|n| a.at(n)),
            foot_x: p::FOOT_X.map(|n| a.at(n)),
            stone: p::STONE.map(|n| a.at(n)),
            collision: a.at(p::COLLISION),
            fallen: a.at(p::FALLEN),
            base_v: [a.at(p::BASE_VX), a.at(p::BASE_VZ)],
            pitch_rate: a.at(p::PITCH_RATE),
            torque: p::TORQUE.map(|n| a.at(n)),
        };
        let plant_vars = std::mem::take(&mut a.0);
        let mpc = MpcLayout {
            force: m::FORCE.map(|(fx, fz)| [a.at(fx), a.at(fz)]),
            solve_time_ms: a.at(m::SOLVE_TIME_MS),
        };
        let groups = vec![
            SignalGroup {
                component: roles.plant.clone(),
                variables: plant_vars,
                optional: false,
            },
            // Without an MPC (a PD-only system) there are no forces to judge.
            SignalGroup {
                component: roles.mpc.clone(),
                variables: a.0,
                optional: true,
            },
        ];
        JumpObserver {
            evaluator: Evaluator::new(course),
            groups,
            plant,
            mpc,
        }
    }
}

impl MasterEvaluator for JumpObserver {
    fn signals(&self) -> Vec<SignalGroup> {
        self.groups.clone()
    }

    fn sample(&mut self, group: usize, time_s: f64, v: &[f64]) {
        match group {
            PLANT => {
                let l = &self.plant;
                let b = |i: usize| v[i] != 0.0;
                self.evaluator.plant(&PlantSample {
                    time: time_s,
                    contact: l.contact.map(b),
                    foot_x: l.foot_x.map(|i| v[i]),
                    // Integer outputs arrive exact in an f64.
                    stone: l.stone.map(|i| v[i] as i32),
                    collision: b(l.collision),
                    fallen: b(l.fallen),
                    base_v: l.base_v.map(|i| v[i]),
                    pitch_rate: v[l.pitch_rate],
                    torque: l.torque.map(|i| v[i]),
                });
            }
            MPC => {
                let l = &self.mpc;
                self.evaluator.mpc(&MpcSample {
                    time: time_s,
                    force: l.force.map(|f| f.map(|i| v[i])),
                    solve_time_ms: v[l.solve_time_ms],
                });
            }
            _ => {}
        }
    }

    fn finish(self: Box<Self>, simulated_s: f64, wall_time_s: f64) -> Report {
        let summary = self.evaluator.finish(simulated_s, wall_time_s);
        Report {
            success: summary.success,
            text: summary.describe(),
            json: serde_json::to_string_pretty(&summary).unwrap_or_default(),
            detail: Box::new(summary),
        }
    }
}

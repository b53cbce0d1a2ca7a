//! The jump evaluation as the master sees it: an [`fmi_master::Evaluator`] that asks for the
//! plant's and the MPC's signals by name (`evaluate::signals`) and decodes each tick's
//! values by the position it recorded when it asked, never by a bare index.
//!
//! A 3D plant's extra signals are a group of their own, optional: the master skips it for a
//! plant that lacks one of them (A1Plant), and the run is judged as planar, exactly as
//! before. The group comes first in [`JumpObserver::signals`], so at a plant tick its values
//! arrive before the planar group's, which then judges the tick in 3D.

use fmi_master::{Evaluator as MasterEvaluator, Report, SignalGroup};

use crate::course::Course;
use crate::evaluate::{signals, Evaluator, Foot3D, MpcSample, PlantSample, PlantSample3D};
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

/// Where each 3D plant signal is in its group's values.
struct Plant3DLayout {
    contact: [usize; 4],
    foot_x: [usize; 4],
    foot_y: [usize; 4],
    stone: [usize; 4],
    base_y: usize,
    base_vy: usize,
    roll: usize,
    yaw: usize,
    roll_rate: usize,
    yaw_rate: usize,
    stone_width: usize,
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

const PLANT_3D: usize = 0;
const PLANT: usize = 1;
const MPC: usize = 2;

/// The jump evaluation, fed by the master.
pub struct JumpObserver {
    evaluator: Evaluator,
    groups: Vec<SignalGroup>,
    plant: PlantLayout,
    plant_3d: Plant3DLayout,
    mpc: MpcLayout,
    /// This tick's 3D values, until the planar group's arrive: (time, sample without them).
    pending_3d: Option<(f64, PlantSample3D)>,
}

impl JumpObserver {
    /// Judges a run of `course`, reading the components named by `roles`.
    pub fn new(course: &Course, roles: &Roles) -> JumpObserver {
        use signals::{mpc as m, plant as p, plant_3d as p3};
        let mut a = Asked::default();
        let plant_3d = Plant3DLayout {
            contact: p3::CONTACT.map(|n| a.at(n)),
            foot_x: p3::FOOT_X.map(|n| a.at(n)),
            foot_y: p3::FOOT_Y.map(|n| a.at(n)),
            stone: p3::STONE.map(|n| a.at(n)),
            base_y: a.at(p3::BASE_Y),
            base_vy: a.at(p3::BASE_VY),
            roll: a.at(p3::ROLL),
            yaw: a.at(p3::YAW),
            roll_rate: a.at(p3::ROLL_RATE),
            yaw_rate: a.at(p3::YAW_RATE),
            stone_width: a.at(p3::STONE_WIDTH),
        };
        let plant_3d_vars = std::mem::take(&mut a.0);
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
            // A planar plant has none of these: then there is no 3D group.
            SignalGroup {
                component: roles.plant.clone(),
                variables: plant_3d_vars,
                optional: true,
            },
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
            plant_3d,
            mpc,
            pending_3d: None,
        }
    }
}

impl MasterEvaluator for JumpObserver {
    fn signals(&self) -> Vec<SignalGroup> {
        self.groups.clone()
    }

    fn sample(&mut self, group: usize, time_s: f64, v: &[f64]) {
        let b = |i: usize| v[i] != 0.0;
        match group {
            PLANT_3D => {
                let l = &self.plant_3d;
                let foot = |k: usize| Foot3D {
                    contact: b(l.contact[k]),
                    x: v[l.foot_x[k]],
                    y: v[l.foot_y[k]],
                    stone: v[l.stone[k]] as i32,
                };
                self.pending_3d = Some((
                    time_s,
                    PlantSample3D {
                        feet: [0, 1, 2, 3].map(foot),
                        base_y: v[l.base_y],
                        base_vy: v[l.base_vy],
                        roll: v[l.roll],
                        yaw: v[l.yaw],
                        roll_rate: v[l.roll_rate],
                        yaw_rate: v[l.yaw_rate],
                        stone_width: v[l.stone_width],
                        ..PlantSample3D::default()
                    },
                ));
            }
            PLANT => {
                let l = &self.plant;
                let planar = PlantSample {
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
                };
                match self.pending_3d.take() {
                    Some((t, s)) if t == time_s => {
                        self.evaluator.plant_3d(&PlantSample3D { planar, ..s })
                    }
                    _ => self.evaluator.plant(&planar),
                }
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

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;
    use crate::course;

    fn course() -> Course {
        Course {
            distances: vec![0.7],
            heights: vec![],
            stone_length: course::STONE_LENGTH,
            first_stone_length: 1.0,
            last_stone_length: 1.0,
            foot_spacing: course::FOOT_SPACING,
            blocks: vec![],
        }
    }

    /// A group's values from `named` (variables not named are 0).
    fn values(group: &SignalGroup, named: &HashMap<&str, f64>) -> Vec<f64> {
        group
            .variables
            .iter()
            .map(|v| named.get(v.as_str()).copied().unwrap_or(0.0))
            .collect()
    }

    fn summary(o: Box<JumpObserver>) -> crate::Summary {
        let report = MasterEvaluator::finish(o, 1.0, 1.0);
        crate::summary(&report).cloned().unwrap()
    }

    #[test]
    fn the_3d_group_is_optional_and_comes_first() {
        let o = JumpObserver::new(&course(), &Roles::default());
        let g = o.signals();
        assert_eq!(g.len(), 3);
        assert!(g[PLANT_3D].optional && !g[PLANT].optional && g[MPC].optional);
        assert_eq!(g[PLANT_3D].component, "Plant");
        // What the sweep checks a plant for is what the observer asks for.
        let mut asked = g[PLANT_3D].variables.clone();
        let mut all: Vec<String> = signals::plant_3d::ALL.map(String::from).to_vec();
        asked.sort();
        all.sort();
        assert_eq!(asked, all);
        for name in [
            "contact_FL",
            "foot_RR_y",
            "stone_RL",
            "base_yaw",
            "stone_width",
        ] {
            assert!(g[PLANT_3D].variables.iter().any(|v| v == name), "{name}");
        }
        // None of the 3D names is one the planar plant has.
        assert!(g[PLANT_3D]
            .variables
            .iter()
            .all(|v| !g[PLANT].variables.contains(v)));
    }

    #[test]
    fn a_3d_tick_is_judged_in_3d_and_a_planar_one_as_before() {
        let c = course();
        let front = c.front_target(0).unwrap();
        let mut named: HashMap<&str, f64> = HashMap::new();
        for k in 0..4 {
            named.insert(signals::plant_3d::CONTACT[k], 1.0);
            named.insert(
                signals::plant_3d::FOOT_X[k],
                if k < 2 { front } else { front - c.foot_spacing },
            );
            named.insert(signals::plant_3d::FOOT_Y[k], 0.1);
        }
        named.insert("stone_width", 0.8);
        named.insert("base_y", 0.25);
        named.insert("contact_front", 1.0);
        named.insert("contact_rear", 1.0);

        let mut o = Box::new(JumpObserver::new(&c, &Roles::default()));
        let g = o.signals();
        for t in [0.0, 0.001] {
            o.sample(PLANT_3D, t, &values(&g[PLANT_3D], &named));
            o.sample(PLANT, t, &values(&g[PLANT], &named));
        }
        let m = summary(o).three_d.expect("a 3D summary");
        assert_eq!((m.stone_width_m, m.max_abs_base_y_m), (0.8, 0.25));

        // Without the 3D group's samples (a planar plant): the planar summary.
        let mut o = Box::new(JumpObserver::new(&c, &Roles::default()));
        for t in [0.0, 0.001] {
            o.sample(PLANT, t, &values(&g[PLANT], &named));
        }
        assert_eq!(summary(o).three_d, None);
    }
}

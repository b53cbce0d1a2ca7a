//! The jumping task's scenario tables, and what the master gets from them: parameter
//! bindings for the plant's terrain and payload and the controller's stone map, and the
//! jump evaluation.
//!
//! ```toml
//! [course]                       # the stepping stones, metres (see `course`)
//! distances = [0.67, 0.78]       # stone-to-stone, one per jump
//! heights = [-0.04, 0.0]         # optional: landing stones' tops relative to the first
//! # stone_length = 0.5           # first_stone_length / last_stone_length = 1.0
//! # foot_spacing = 0.366
//! # blocks = [{ x = 0.1, length = 0.15, height = 0.05 }]  # boxes on stones, plant only
//! # plant = "Plant"              # gets the stones with heights
//! # known_to = ["Tracker"]       # get the stones without heights
//!
//! [payload]                      # on the plant only: the controller does not know it
//! mass = 2.0                     # kg; x, z (m, trunk frame) default 0
//! # component = "Plant"
//!
//! [evaluate]                     # which components play which role (these are defaults)
//! plant = "Plant"
//! tracker = "Tracker"
//! mpc = "MPC"
//! ```
//!
//! Bindings come in this order: the plant's stones, the controller's map (each of
//! `known_to`), the payload; the scenario's `[parameters]` come after them and win.

use std::sync::Arc;

use fmi_master::{
    Binding, Evaluator, Literal, Origin, ScenarioError, ScenarioSource, TaskSetup, VarRef,
};
use serde::Deserialize;
use toml::Spanned;

use crate::course::{self, Block, Course};
use crate::observer::JumpObserver;

/// A course, checked, with where it goes.
#[derive(Clone, Debug)]
pub struct CourseSpec {
    /// The geometry.
    pub course: Course,
    /// The component that gets the stones with heights (the plant's terrain).
    pub plant: String,
    /// The components that get the stones without heights (the controller's map).
    pub known_to: Vec<String>,
    /// The `[course]` table.
    pub origin: Origin,
}

/// A payload on the plant's trunk.
#[derive(Clone, Debug)]
pub struct Payload {
    /// kg.
    pub mass_kg: f64,
    /// Position in the trunk frame (m).
    pub x_m: f64,
    /// Position in the trunk frame (m).
    pub z_m: f64,
    /// The component that carries it.
    pub component: String,
    /// The `[payload]` table.
    pub origin: Origin,
}

/// The components the evaluation reads, by role.
#[derive(Clone, Debug)]
pub struct Roles {
    /// The plant (terrain contact, feet, torques).
    pub plant: String,
    /// The tracking controller.
    pub tracker: String,
    /// The MPC (its forces and solve times are evaluated when it is there).
    pub mpc: String,
}

impl Default for Roles {
    fn default() -> Roles {
        Roles {
            plant: "Plant".into(),
            tracker: "Tracker".into(),
            mpc: "MPC".into(),
        }
    }
}

/// The task's tables of one scenario.
#[derive(Clone, Debug, Default)]
pub struct JumpSections {
    /// `[course]`.
    pub course: Option<CourseSpec>,
    /// `[payload]`.
    pub payload: Option<Payload>,
    /// `[evaluate]`, defaults filled in.
    pub roles: Roles,
}

// ---- the tables' shape --------------------------------------------------------------------

/// Only the task's tables; the master checks the others.
#[derive(Deserialize)]
struct File {
    course: Option<Spanned<CourseFile>>,
    payload: Option<Spanned<PayloadFile>>,
    evaluate: Option<RolesFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CourseFile {
    distances: Vec<f64>,
    #[serde(default)]
    heights: Vec<f64>,
    stone_length: Option<f64>,
    first_stone_length: Option<f64>,
    last_stone_length: Option<f64>,
    foot_spacing: Option<f64>,
    #[serde(default)]
    blocks: Vec<BlockFile>,
    plant: Option<String>,
    known_to: Option<Vec<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BlockFile {
    x: f64,
    length: f64,
    height: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PayloadFile {
    mass: f64,
    #[serde(default)]
    x: f64,
    #[serde(default)]
    z: f64,
    component: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RolesFile {
    plant: Option<String>,
    tracker: Option<String>,
    mpc: Option<String>,
}

/// Reads the task's tables; errors name the file, line and field.
pub fn read(source: &ScenarioSource<'_>) -> Result<JumpSections, ScenarioError> {
    let file: File = source.parse()?;
    let course = match &file.course {
        None => None,
        Some(c) => {
            let span = c.span();
            let c = c.get_ref();
            let course = Course {
                distances: c.distances.clone(),
                heights: c.heights.clone(),
                stone_length: c.stone_length.unwrap_or(course::STONE_LENGTH),
                first_stone_length: c.first_stone_length.unwrap_or(course::END_STONE_LENGTH),
                last_stone_length: c.last_stone_length.unwrap_or(course::END_STONE_LENGTH),
                foot_spacing: c.foot_spacing.unwrap_or(course::FOOT_SPACING),
                blocks: c
                    .blocks
                    .iter()
                    .map(|b| Block {
                        x: b.x,
                        length: b.length,
                        height: b.height,
                    })
                    .collect(),
            };
            course.check().map_err(|m| {
                let (field, message) = m.split_once(": ").unwrap_or(("", &m));
                source.error(&span, &format!("course.{field}"), message)
            })?;
            Some(CourseSpec {
                course,
                plant: c.plant.clone().unwrap_or_else(|| "Plant".into()),
                known_to: c.known_to.clone().unwrap_or_else(|| vec!["Tracker".into()]),
                origin: source.origin(&span, "course"),
            })
        }
    };
    let payload = match &file.payload {
        None => None,
        Some(p) => {
            let span = p.span();
            let p = p.get_ref();
            if !(p.mass.is_finite() && p.mass >= 0.0) {
                return Err(source.error(
                    &span,
                    "payload.mass",
                    format!("{} is not a mass", p.mass),
                ));
            }
            Some(Payload {
                mass_kg: p.mass,
                x_m: p.x,
                z_m: p.z,
                component: p.component.clone().unwrap_or_else(|| "Plant".into()),
                origin: source.origin(&span, "payload"),
            })
        }
    };
    let mut roles = Roles::default();
    if let Some(r) = &file.evaluate {
        if let Some(p) = &r.plant {
            roles.plant = p.clone();
        }
        if let Some(t) = &r.tracker {
            roles.tracker = t.clone();
        }
        if let Some(m) = &r.mpc {
            roles.mpc = m.clone();
        }
    }
    Ok(JumpSections {
        course,
        payload,
        roles,
    })
}

impl JumpSections {
    /// The parameter bindings, in the order they apply.
    pub fn bindings(&self) -> Vec<Binding> {
        let mut out = Vec::new();
        let mut push = |component: &str, list: Vec<(String, Literal)>, origin: &Origin| {
            for (variable, value) in list {
                out.push(Binding {
                    target: VarRef {
                        component: component.to_string(),
                        variable,
                    },
                    value,
                    origin: origin.clone(),
                });
            }
        };
        if let Some(cs) = &self.course {
            let (pieces, _) = cs.course.plant_stones();
            push(
                &cs.plant,
                course::plant_stone_parameters(&pieces),
                &cs.origin,
            );
            let stones = cs.course.stones();
            for k in &cs.known_to {
                push(
                    k,
                    course::known_stone_parameters(&stones, cs.course.stone_length),
                    &cs.origin,
                );
            }
        }
        if let Some(p) = &self.payload {
            push(
                &p.component,
                course::payload_parameters(p.mass_kg, p.x_m, p.z_m),
                &p.origin,
            );
        }
        out
    }

    /// The master's view: bindings, and the jump evaluation when there is a course.
    pub fn setup(&self) -> TaskSetup {
        let evaluator = self.course.as_ref().map(|cs| {
            let course = cs.course.clone();
            let roles = self.roles.clone();
            let make: fmi_master::EvaluatorFactory = Arc::new(move || {
                Box::new(JumpObserver::new(&course, &roles)) as Box<dyn Evaluator>
            });
            make
        });
        TaskSetup {
            bindings: self.bindings(),
            evaluator,
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    fn read_text(text: &str) -> Result<JumpSections, ScenarioError> {
        read(&ScenarioSource {
            file: Path::new("/x/s.toml"),
            text,
        })
    }

    #[test]
    fn errors_name_file_line_and_field() {
        let e = read_text("system = \"s\"\n\n[course]\ndistnces = [1.0]\n").unwrap_err();
        let m = e.to_string();
        assert_eq!(e.line, Some(4), "{m}");
        assert!(m.starts_with("/x/s.toml:4: field `course.distnces`"), "{m}");

        let e = read_text("system = \"s\"\n[course]\ndistances = [0.7, 0.2]\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("course.distances[1]"), "{e}");
        assert_eq!(e.line, Some(2), "{e}");

        let e = read_text("system = \"s\"\n[payload]\nmass = -1.0\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("payload.mass"), "{e}");
    }

    #[test]
    fn bindings_come_stones_first_then_the_map_then_the_payload() {
        let s = read_text(
            "system = \"s\"\n[course]\ndistances = [0.7]\n[payload]\nmass = 2.0\n[evaluate]\nmpc = \"M\"\n",
        )
        .unwrap();
        assert_eq!(s.roles.mpc, "M");
        let b = s.bindings();
        let at = |c: &str, v: &str| {
            b.iter()
                .position(|x| x.target.component == c && x.target.variable == v)
                .unwrap()
        };
        assert!(at("Plant", "stone_count") < at("Tracker", "stone_count"));
        assert!(at("Tracker", "landing_zone") < at("Plant", "payload_mass"));
        assert_eq!(b[at("Plant", "payload_mass")].value, Literal::Float(2.0));
        assert!(b
            .iter()
            .all(|x| x.target.component == "Plant" || !x.target.variable.contains("height")));
        assert!(s.setup().evaluator.is_some());
        // A payload alone is bindings, no evaluation.
        let s = read_text("system = \"s\"\n[payload]\nmass = 1.0\n").unwrap();
        assert!(s.setup().evaluator.is_none());
    }
}

/// The shipped 3D scenarios against the planar ones they copy.
#[cfg(test)]
mod scenarios_3d {
    use std::path::{Path, PathBuf};

    use fmi_master::Scenario;

    fn scenarios() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
    }

    /// (file, the task's tables, the generic parameters and connections).
    fn read(path: &Path) -> (Scenario, super::JumpSections) {
        let s = Scenario::load(path, &[crate::TASK]).unwrap_or_else(|e| panic!("{e}"));
        let text = std::fs::read_to_string(path).unwrap();
        let t = super::read(&fmi_master::ScenarioSource {
            file: path,
            text: &text,
        })
        .unwrap();
        (s, t)
    }

    #[test]
    fn each_3d_scenario_is_its_planar_one_with_the_3d_plant_and_log() {
        let root = scenarios();
        let mut pairs = Vec::new();
        for case in ["case1", "case2", "case3", "experiment_box"] {
            pairs.push((format!("{case}.toml"), format!("3d/{case}.toml")));
            for l in ["1", "2"] {
                pairs.push((
                    format!("latency/{case}_latency{l}.toml"),
                    format!("3d/latency/{case}_latency{l}.toml"),
                ));
            }
        }
        for (planar, three_d) in pairs {
            let (p, pt) = read(&root.join(&planar));
            let (d, dt) = read(&root.join(&three_d));
            let course = |t: &super::JumpSections| t.course.as_ref().map(|c| c.course.clone());
            assert_eq!(course(&dt), course(&pt), "{three_d}");
            let payload =
                |t: &super::JumpSections| t.payload.as_ref().map(|p| (p.mass_kg, p.x_m, p.z_m));
            assert_eq!(payload(&dt), payload(&pt), "{three_d}");
            let params = |s: &Scenario| {
                s.parameters
                    .iter()
                    .map(|(c, v, l, _)| (c.clone(), v.clone(), l.clone()))
                    .collect::<Vec<_>>()
            };
            assert_eq!(params(&d), params(&p), "{three_d}");
            let conns = |s: &Scenario| {
                s.connections
                    .iter()
                    .map(|c| (c.from.clone(), c.to.clone(), c.delay, c.latency))
                    .collect::<Vec<_>>()
            };
            assert_eq!(conns(&d), conns(&p), "{three_d}");
            assert_eq!(d.stop_time, p.stop_time, "{three_d}");
            assert!(d.components.is_empty(), "{three_d}");
            let system = root.join("3d/a1_jumping_3d").canonicalize().unwrap();
            assert_eq!(d.system.canonicalize().ok(), Some(system), "{three_d}");
            let logged: Vec<&str> = d.log.variables.iter().map(|v| v.1.as_str()).collect();
            for glob in [
                "base_*",
                "foot_*",
                "contact_*",
                "stone_*",
                "force_*",
                "q_*",
                "dq_*",
            ] {
                assert!(logged.contains(&glob), "{three_d}: {glob}");
            }
        }
    }

    /// The 3D system is the planar one with A1Plant3D for the plant: nothing else differs
    /// but the names, the comments and the FMU paths (one folder deeper).
    #[test]
    fn the_3d_system_is_the_planar_one_with_the_3d_plant() {
        let root = scenarios();
        let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
        let planar = read("a1_jumping/SystemStructure.ssd");
        let three_d = read("3d/a1_jumping_3d/SystemStructure.ssd");
        /// The text without its comments.
        fn bare(s: &str) -> String {
            let mut out = String::new();
            let mut rest = s;
            while let Some(a) = rest.find("<!--") {
                out.push_str(&rest[..a]);
                let b = rest[a..].find("-->").map_or(rest.len(), |b| a + b + 3);
                rest = &rest[b..];
            }
            out.push_str(rest);
            out
        }
        let expected = bare(&planar)
            .replace("name=\"a1_jumping\"", "name=\"a1_jumping_3d\"")
            .replace(
                "description=\"A1 continuous jumping on stepping stones: plant, tracker and MPC\"",
                "description=\"A1 continuous jumping on stepping stones: the 3D plant, the planar tracker and MPC\"",
            )
            .replace("source=\"../../target/fmu/A1Plant.fmu\"", "source=\"../../../target/fmu/A1Plant3D.fmu\"")
            .replace("source=\"../../target/fmu/", "source=\"../../../target/fmu/");
        assert_eq!(bare(&three_d), expected);
        assert!(three_d.contains("A1Plant3D.fmu") && three_d.contains("A1JumpTracker.fmu"));
    }
}

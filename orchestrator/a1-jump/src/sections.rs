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
            // The planar scenario's connections, then the same latency on the 60 per-motor
            // commands the 3D plant takes.
            let mut expected = conns(&p);
            if let Some(latency) = expected.first().map(|c| c.3) {
                for m in crate::sweep::per_motor_command_connections() {
                    let end = |c: &str| (c.to_string(), m.clone());
                    expected.push((end("Tracker"), end("Plant"), false, latency));
                }
            }
            assert_eq!(conns(&d), expected, "{three_d}");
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

    /// The `(start element, start connector, end element, end connector)` of every
    /// `<ssd:Connection>` of an SSD, and its components' `(name, source)`.
    fn ssd_graph(text: &str) -> (Vec<[String; 4]>, Vec<(String, String)>) {
        let attr = |tag: &str, name: &str| {
            let key = format!("{name}=\"");
            tag.find(&key).map(|i| {
                let rest = &tag[i + key.len()..];
                rest[..rest.find('"').unwrap_or(rest.len())].to_string()
            })
        };
        let tags = |element: &str| {
            text.split(&format!("<ssd:{element} "))
                .skip(1)
                .map(|t| t[..t.find('>').unwrap_or(t.len())].to_string())
                .collect::<Vec<_>>()
        };
        let connections = tags("Connection")
            .iter()
            .map(|t| {
                [
                    "startElement",
                    "startConnector",
                    "endElement",
                    "endConnector",
                ]
                .map(|k| attr(t, k).unwrap_or_default())
            })
            .collect();
        let components = tags("Component")
            .iter()
            .map(|t| {
                (
                    attr(t, "name").unwrap_or_default(),
                    attr(t, "source").unwrap_or_default(),
                )
            })
            .collect();
        (connections, components)
    }

    /// The 3D system is the planar one with A1Plant3D for the plant, plus what only a 3D plant
    /// has: the tracker's per-motor commands to the plant's per-motor inputs, and the plant's
    /// 3D state to the tracker's inputs of the same names. Every planar connection is kept
    /// (the plant ignores its pair commands once `per_motor_command` is set).
    #[test]
    fn the_3d_system_is_the_planar_one_with_the_3d_plant_and_its_3d_signals() {
        let root = scenarios();
        let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
        let planar = read("a1_jumping/SystemStructure.ssd");
        let three_d = read("3d/a1_jumping_3d/SystemStructure.ssd");
        let (pc, pcomp) = ssd_graph(&planar);
        let (dc, dcomp) = ssd_graph(&three_d);
        let expected: Vec<(String, String)> = pcomp
            .iter()
            .map(|(n, s)| {
                let s = s.replace("A1Plant.fmu", "A1Plant3D.fmu");
                (
                    n.clone(),
                    s.replace("../../target/fmu/", "../../../target/fmu/"),
                )
            })
            .collect();
        assert_eq!(dcomp, expected);
        for c in &pc {
            assert!(
                dc.contains(c),
                "the 3D system lacks the planar connection {c:?}"
            );
        }
        let per_motor = |name: &str| {
            ["tau_", "q_des_", "dq_des_", "kp_", "kd_"].iter().any(|p| {
                name.strip_prefix(p)
                    .is_some_and(|m| a1_model::motors::MOTOR_NAMES.contains(&m))
            })
        };
        let mut commands = 0;
        for c in dc.iter().filter(|c| !pc.contains(c)) {
            match (c[0].as_str(), c[2].as_str()) {
                ("Tracker", "Plant") => {
                    assert!(per_motor(&c[1]) && c[1] == c[3], "unexpected command {c:?}");
                    commands += 1;
                }
                ("Plant", "Tracker") => assert_eq!(c[1], c[3], "{c:?}"),
                _ => panic!("a 3D-only connection between other components: {c:?}"),
            }
        }
        assert_eq!(commands, 60, "every motor's five command signals");
        assert!(
            three_d.contains(
                "<ssv:Parameter name=\"per_motor_command\"><ssv:Boolean value=\"true\"/>"
            ),
            "the plant must take the per-motor commands"
        );
    }
}

//! Sweep specifications (TOML): which system, how many courses, and the distributions each
//! course is drawn from.
//!
//! ```toml
//! system = "../a1_jumping"      # SSP folder, .ssd or .ssp, relative to this file
//! stop_time = 15                # s, per course
//! courses = 200
//! seed = 1
//! jumps = 10
//!
//! [draw]                        # each: { value = x }, { uniform = [a, b] } or
//! gap_m = { uniform = [0.60, 0.90] }          # { normal = [mean, std] }
//! height_m = { uniform = [-0.06, 0.06] }      # each landing stone, unknown to the robot
//! payload_mass_kg = { uniform = [0.0, 2.0] }  # on the trunk, unknown to the robot
//! # payload_x_m, payload_z_m                  # its place, trunk frame (default 0)
//! # friction_mu = { uniform = [0.5, 0.9] }     # Plant.friction_mu
//! # latency_s = { uniform = [0.0, 0.003] }     # on the Tracker -> Plant motor commands
//! # joint_noise_std_rad, joint_rate_noise_std_rad_s, imu_gyro_noise_std_rad_s,
//! # imu_acc_noise_std_m_s2                      # the plant's sensor noise (A1Plant *_noise_std)
//!
//! [draw.parameters]             # any other parameter, by "Component.variable"
//! "Plant.joint_damping" = { uniform = [0.0, 0.5] }   # N m s/rad
//!
//! [components.Plant]            # another FMU with the same interface (as --replace),
//! fmu = "../../target/fmu/A1Plant-patched.fmu"  # relative to this file
//!
//! [parameters.Plant]            # passed to every course, as in a scenario
//! init_on_first_stone = false
//! init_x = 0.0
//! ```
//!
//! A `[draw.parameters]` entry may not name what another draw or the course sets (the
//! friction, the noise levels and their seed, the stones, the payload): one value, one
//! place. Every error names the file, the line and the field.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use fmi_master::{ScenarioError, ScenarioSource};
use serde::Deserialize;
use toml::Spanned;

/// A distribution a course parameter is drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Always this value (draws nothing from the stream).
    Value(f64),
    /// Uniform on `[low, high)`.
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal (Gaussian).
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (> 0).
        std: f64,
    },
}

/// What each course is drawn from; `None` leaves the scenario's (or the plant's) default.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Draws {
    /// Stone-to-stone distance of each jump (m).
    pub gap_m: Option<Distribution>,
    /// Top of each landing stone relative to the first (m).
    pub height_m: Option<Distribution>,
    /// Payload on the trunk (kg).
    pub payload_mass_kg: Option<Distribution>,
    /// Payload position, trunk frame (m).
    pub payload_x_m: Option<Distribution>,
    /// Payload position, trunk frame (m).
    pub payload_z_m: Option<Distribution>,
    /// Plant's Coulomb friction coefficient.
    pub friction_mu: Option<Distribution>,
    /// Actuation latency on the Tracker -> Plant motor-command connections (s).
    pub latency_s: Option<Distribution>,
    /// Sensor-noise draws, each mapped to a plant parameter only if the plant FMU has it
    /// (checked before the first course runs).
    pub noise: Vec<NoiseDraw>,
    /// `[draw.parameters]`, by name (checked against the FMUs before the first course).
    pub parameters: Vec<ParameterDraw>,
}

/// A parameter of any component drawn per course (`[draw.parameters]`).
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterDraw {
    /// The component.
    pub component: String,
    /// Its parameter.
    pub variable: String,
    /// The distribution.
    pub distribution: Distribution,
    /// The entry's line in the spec.
    pub line: usize,
}

impl ParameterDraw {
    /// `Component.variable`, as the spec writes it.
    pub fn name(&self) -> String {
        format!("{}.{}", self.component, self.variable)
    }
}

/// A noise level drawn per course and given to a plant parameter of that name.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseDraw {
    /// The spec field (`draw.joint_noise_std_rad`).
    pub field: &'static str,
    /// The plant parameter it maps to.
    pub parameter: &'static str,
    /// The distribution.
    pub distribution: Distribution,
    /// The field's line in the spec.
    pub line: usize,
}

/// A checked sweep specification.
#[derive(Clone, Debug)]
pub struct SweepSpec {
    /// The spec file.
    pub file: PathBuf,
    /// Its text, recorded in sweep.json.
    pub text: String,
    /// The system, resolved against the spec's folder.
    pub system: PathBuf,
    /// Simulated time per course (s), as written (an exact time literal).
    pub stop_time: String,
    /// Number of courses.
    pub courses: usize,
    /// Seed of the ChaCha streams (one stream per course).
    pub seed: u64,
    /// Jumps per course.
    pub jumps: usize,
    /// The distributions.
    pub draws: Draws,
    /// `[parameters.Component]` tables, passed to every course: (component, variable,
    /// value as TOML).
    pub parameters: Vec<(String, String, String)>,
    /// `[components.NAME] fmu = ...`: (component, FMU resolved against the spec's folder).
    pub components: Vec<(String, PathBuf)>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    system: String,
    stop_time: Spanned<toml::Value>,
    courses: Spanned<i64>,
    seed: Spanned<i64>,
    jumps: Spanned<i64>,
    #[serde(default)]
    draw: DrawFile,
    #[serde(default)]
    parameters: BTreeMap<String, BTreeMap<String, toml::Value>>,
    #[serde(default)]
    components: BTreeMap<String, ComponentFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ComponentFile {
    fmu: String,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct DrawFile {
    gap_m: Option<Spanned<DistFile>>,
    height_m: Option<Spanned<DistFile>>,
    payload_mass_kg: Option<Spanned<DistFile>>,
    payload_x_m: Option<Spanned<DistFile>>,
    payload_z_m: Option<Spanned<DistFile>>,
    friction_mu: Option<Spanned<DistFile>>,
    latency_s: Option<Spanned<DistFile>>,
    joint_noise_std_rad: Option<Spanned<DistFile>>,
    joint_rate_noise_std_rad_s: Option<Spanned<DistFile>>,
    imu_gyro_noise_std_rad_s: Option<Spanned<DistFile>>,
    imu_acc_noise_std_m_s2: Option<Spanned<DistFile>>,
    #[serde(default)]
    parameters: BTreeMap<String, Spanned<DistFile>>,
}

#[derive(Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct DistFile {
    value: Option<f64>,
    uniform: Option<[f64; 2]>,
    normal: Option<[f64; 2]>,
}

/// Plant parameters the noise fields map to (`draw.X` -> `Plant.Y`), when the plant has them.
const NOISE_PARAMETERS: [(&str, &str); 4] = [
    ("joint_noise_std_rad", "joint_noise_std"),
    ("joint_rate_noise_std_rad_s", "joint_rate_noise_std"),
    ("imu_gyro_noise_std_rad_s", "imu_gyro_noise_std"),
    ("imu_acc_noise_std_m_s2", "imu_acc_noise_std"),
];

impl SweepSpec {
    /// Reads and checks a spec file.
    pub fn load(path: &Path) -> Result<SweepSpec, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError {
            file: path.to_path_buf(),
            line: None,
            field: None,
            message: format!("cannot read: {e}"),
        })?;
        SweepSpec::parse(path, text)
    }

    /// Parses spec text as if read from `path`.
    pub fn parse(path: &Path, text: String) -> Result<SweepSpec, ScenarioError> {
        let src = ScenarioSource {
            file: path,
            text: &text,
        };
        let f: File = src.parse()?;
        let count = |v: &Spanned<i64>, field: &str, min: i64| {
            if *v.get_ref() < min {
                return Err(src.error(&v.span(), field, format!("must be at least {min}")));
            }
            Ok(*v.get_ref())
        };
        let courses = count(&f.courses, "courses", 1)? as usize;
        let jumps = count(&f.jumps, "jumps", 1)? as usize;
        let seed = count(&f.seed, "seed", 0)? as u64;
        let stop_time = match f.stop_time.get_ref() {
            toml::Value::Integer(i) if *i > 0 => i.to_string(),
            toml::Value::Float(x) if *x > 0.0 && x.is_finite() => format!("{x:?}"),
            toml::Value::String(s) => s.clone(),
            other => {
                return Err(src.error(
                    &f.stop_time.span(),
                    "stop_time",
                    format!("{other} is not a time (s)"),
                ))
            }
        };
        let d = &f.draw;
        let dist = |v: &Option<Spanned<DistFile>>, field: &str| -> Result<_, ScenarioError> {
            let Some(v) = v else { return Ok(None) };
            let err = |m: String| src.error(&v.span(), &format!("draw.{field}"), m);
            let x = v.get_ref();
            let d = match (x.value, x.uniform, x.normal) {
                (Some(x), None, None) if x.is_finite() => Distribution::Value(x),
                (None, Some([low, high]), None) if low.is_finite() && high.is_finite() => {
                    if low > high {
                        return Err(err(format!("uniform = [{low}, {high}]: low > high")));
                    }
                    Distribution::Uniform { low, high }
                }
                (None, None, Some([mean, std])) if mean.is_finite() && std.is_finite() => {
                    if std <= 0.0 {
                        return Err(err(format!("normal = [{mean}, {std}]: std must be > 0")));
                    }
                    Distribution::Normal { mean, std }
                }
                _ => {
                    return Err(err(
                        "give exactly one of value = x, uniform = [low, high], normal = \
                         [mean, std], with finite numbers"
                            .into(),
                    ))
                }
            };
            Ok(Some(d))
        };
        let draws = Draws {
            gap_m: dist(&d.gap_m, "gap_m")?,
            height_m: dist(&d.height_m, "height_m")?,
            payload_mass_kg: dist(&d.payload_mass_kg, "payload_mass_kg")?,
            payload_x_m: dist(&d.payload_x_m, "payload_x_m")?,
            payload_z_m: dist(&d.payload_z_m, "payload_z_m")?,
            friction_mu: dist(&d.friction_mu, "friction_mu")?,
            latency_s: dist(&d.latency_s, "latency_s")?,
            noise: Vec::new(),
            parameters: Vec::new(),
        };
        let mut draws = draws;
        for (field, parameter) in NOISE_PARAMETERS {
            let given = match field {
                "joint_noise_std_rad" => &d.joint_noise_std_rad,
                "joint_rate_noise_std_rad_s" => &d.joint_rate_noise_std_rad_s,
                "imu_gyro_noise_std_rad_s" => &d.imu_gyro_noise_std_rad_s,
                _ => &d.imu_acc_noise_std_m_s2,
            };
            if let (Some(v), Some(distribution)) = (given, dist(given, field)?) {
                draws.noise.push(NoiseDraw {
                    field,
                    parameter,
                    distribution,
                    line: src.line(&v.span()),
                });
            }
        }
        for (name, v) in &d.parameters {
            let field = format!("parameters.\"{name}\"");
            let err = |m: String| src.error(&v.span(), &format!("draw.{field}"), m);
            let Some((component, variable)) = name
                .split_once('.')
                .filter(|(c, v)| !c.is_empty() && !v.is_empty())
            else {
                return Err(err(
                    "name a parameter as \"Component.variable\", e.g. \"Plant.joint_damping\""
                        .into(),
                ));
            };
            if let Some(why) = drawn_elsewhere(&draws, component, variable) {
                return Err(err(format!("{name} {why}; draw it in one place")));
            }
            let Some(distribution) = dist(&Some(v.clone()), &field)? else {
                continue;
            };
            draws.parameters.push(ParameterDraw {
                component: component.to_string(),
                variable: variable.to_string(),
                distribution,
                line: src.line(&v.span()),
            });
        }
        let Some(gap) = draws.gap_m else {
            return Err(ScenarioError {
                file: path.to_path_buf(),
                line: None,
                field: Some("draw.gap_m".into()),
                message: "a sweep needs a gap distribution".into(),
            });
        };
        // Distributions that could produce impossible courses are refused here rather than
        // failing one course in a hundred.
        let refuse = |v: &Option<Spanned<DistFile>>, field: &str, why: &str| {
            let span = v.as_ref().map(|v| v.span()).unwrap_or(0..0);
            src.error(&span, &format!("draw.{field}"), why.to_string())
        };
        if !matches!(gap, Distribution::Value(_) | Distribution::Uniform { .. })
            || lowest(gap) <= crate::course::STONE_LENGTH
        {
            return Err(refuse(
                &d.gap_m,
                "gap_m",
                "gaps must be a value or uniform, above the 0.5 m stone length",
            ));
        }
        if let Some(m) = draws.payload_mass_kg {
            if !matches!(m, Distribution::Value(_) | Distribution::Uniform { .. })
                || lowest(m) < 0.0
            {
                return Err(refuse(
                    &d.payload_mass_kg,
                    "payload_mass_kg",
                    "a mass must be a value or uniform, >= 0",
                ));
            }
        }
        if let Some(l) = draws.latency_s {
            if !matches!(l, Distribution::Value(_) | Distribution::Uniform { .. })
                || lowest(l) < 0.0
            {
                return Err(refuse(
                    &d.latency_s,
                    "latency_s",
                    "a latency must be a value or uniform, >= 0",
                ));
            }
        }
        let mut parameters = Vec::new();
        for (component, vars) in &f.parameters {
            for (var, value) in vars {
                parameters.push((component.clone(), var.clone(), value.to_string()));
            }
        }
        let base = path.parent().unwrap_or(Path::new("."));
        let components = f
            .components
            .iter()
            .map(|(name, c)| (name.clone(), base.join(&c.fmu)))
            .collect();
        Ok(SweepSpec {
            file: path.to_path_buf(),
            system: base.join(&f.system),
            stop_time,
            courses,
            seed,
            jumps,
            draws,
            parameters,
            components,
            text,
        })
    }
}

/// Why `component.variable` may not be a `[draw.parameters]` entry: another draw or the
/// course sets it (the plant's stones and payload come from `[course]` and `[payload]`).
fn drawn_elsewhere(draws: &Draws, component: &str, variable: &str) -> Option<String> {
    if component != "Plant" {
        return None;
    }
    if variable == "friction_mu" && draws.friction_mu.is_some() {
        return Some("is drawn by draw.friction_mu".into());
    }
    if let Some(n) = draws.noise.iter().find(|n| n.parameter == variable) {
        return Some(format!("is drawn by draw.{}", n.field));
    }
    if variable == "noise_seed" {
        return Some("is drawn per course with the noise levels".into());
    }
    if variable == "stone_count" || variable.starts_with("stone[") {
        return Some("comes from the course (draw.gap_m, draw.height_m)".into());
    }
    if variable.starts_with("payload_") {
        return Some(
            "comes from the payload (draw.payload_mass_kg, payload_x_m, payload_z_m)".into(),
        );
    }
    None
}

/// The lowest value a value or uniform distribution gives.
fn lowest(d: Distribution) -> f64 {
    match d {
        Distribution::Value(x) => x,
        Distribution::Uniform { low, .. } => low,
        Distribution::Normal { .. } => f64::NEG_INFINITY,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<SweepSpec, ScenarioError> {
        SweepSpec::parse(Path::new("/x/sweep.toml"), text.to_string())
    }

    const HEAD: &str = "system = \"sys\"\nstop_time = 15\ncourses = 4\nseed = 1\njumps = 2\n";

    #[test]
    fn a_spec_parses() {
        let s = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ uniform = [0.6, 0.9] }}\nlatency_s = {{ value = 0.002 }}\n\
             [parameters.Plant]\ninit_x = 0.0\n"
        ))
        .unwrap();
        assert_eq!(s.system, Path::new("/x/sys"));
        assert_eq!((s.courses, s.jumps, s.seed), (4, 2, 1));
        assert_eq!(
            s.draws.gap_m,
            Some(Distribution::Uniform {
                low: 0.6,
                high: 0.9
            })
        );
        assert_eq!(s.draws.latency_s, Some(Distribution::Value(0.002)));
        assert_eq!(s.parameters[0].2, "0.0");
    }

    #[test]
    fn spec_errors_name_the_file_line_and_field() {
        let e = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ uniform = [0.9, 0.6] }}\n"
        ))
        .unwrap_err();
        assert_eq!(e.line, Some(7), "{e}");
        assert_eq!(e.field.as_deref(), Some("draw.gap_m"), "{e}");
        assert!(
            e.to_string()
                .starts_with("/x/sweep.toml:7: field `draw.gap_m`"),
            "{e}"
        );

        let e = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ uniform = [0.6, 0.9] }}\nfriction = 1\n"
        ))
        .unwrap_err();
        assert_eq!(e.line, Some(8), "{e}");
        assert_eq!(e.field.as_deref(), Some("draw.friction"), "{e}");

        // A noise field is kept with its line, for the check against the plant's FMU.
        let s = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ uniform = [0.6, 0.9] }}\n\
             joint_noise_std_rad = {{ value = 0.001 }}\n"
        ))
        .unwrap();
        assert_eq!(s.draws.noise[0].line, 8);
        assert_eq!(s.draws.noise[0].parameter, "joint_noise_std");

        let e = parse(&HEAD.replace("courses = 4", "courses = 0")).unwrap_err();
        assert_eq!(
            (e.line, e.field.as_deref()),
            (Some(3), Some("courses")),
            "{e}"
        );

        let e = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ uniform = [0.3, 0.9] }}\n"
        ))
        .unwrap_err();
        assert_eq!(e.line, Some(7), "{e}");

        let e = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ value = 0.7 }}\nheight_m = {{ normal = [0.0, 0.0] }}\n"
        ))
        .unwrap_err();
        assert_eq!(
            (e.line, e.field.as_deref()),
            (Some(8), Some("draw.height_m")),
            "{e}"
        );
    }

    #[test]
    fn parameter_draws_and_a_component_fmu_parse() {
        let s = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ value = 0.7 }}\n\
             [draw.parameters]\n\
             \"Plant.joint_damping\" = {{ uniform = [0.0, 0.5] }}\n\
             \"Plant.init_yaw\" = {{ normal = [0.0, 0.02] }}\n\
             [components.Plant]\nfmu = \"../fmu/A1Plant3D.fmu\"\n"
        ))
        .unwrap();
        // In name order, each with its line.
        let p = &s.draws.parameters;
        assert_eq!(p.len(), 2);
        assert_eq!((p[0].name(), p[0].line), ("Plant.init_yaw".to_string(), 10));
        assert_eq!(
            (p[1].component.as_str(), p[1].variable.as_str(), p[1].line),
            ("Plant", "joint_damping", 9)
        );
        assert_eq!(
            p[1].distribution,
            Distribution::Uniform {
                low: 0.0,
                high: 0.5
            }
        );
        assert_eq!(
            s.components,
            vec![(
                "Plant".to_string(),
                PathBuf::from("/x/../fmu/A1Plant3D.fmu")
            )]
        );
    }

    #[test]
    fn parameter_draw_errors_name_the_line_and_the_field() {
        let spec = |entries: &str| {
            parse(&format!(
                "{HEAD}[draw]\ngap_m = {{ value = 0.7 }}\nfriction_mu = {{ value = 0.6 }}\n\
                 [draw.parameters]\n{entries}"
            ))
            .unwrap_err()
        };
        let field = |e: &ScenarioError| (e.line, e.field.clone());
        let e = spec("\"Plant.joint_damping\" = { uniform = [0.5, 0.0] }\n");
        assert_eq!(
            field(&e),
            (
                Some(10),
                Some("draw.parameters.\"Plant.joint_damping\"".into())
            ),
            "{e}"
        );
        assert!(e.to_string().contains("low > high"), "{e}");
        let e = spec("ok = { value = 1.0 }\n");
        assert_eq!(field(&e), (Some(10), Some("draw.parameters.\"ok\"".into())));
        assert!(e.to_string().contains("\"Component.variable\""), "{e}");
        // One value, one place: not what draw.friction_mu, the course or the payload set.
        let e = spec("\"Plant.friction_mu\" = { value = 0.5 }\n");
        assert_eq!(e.line, Some(10), "{e}");
        assert!(e.to_string().contains("draw.friction_mu"), "{e}");
        let e = spec("\n\"Plant.stone[2].x\" = { value = 0.5 }\n");
        assert_eq!(e.line, Some(11), "{e}");
        let e = spec("\"Plant.payload_mass\" = { value = 1.0 }\n");
        assert!(e.to_string().contains("draw.payload_mass_kg"), "{e}");
        let e = spec("\"Plant.joint_damping\" = { unifrm = [0.0, 0.5] }\n");
        assert_eq!(e.line, Some(10), "{e}");
        // An unknown key of a component table.
        let e = parse(&format!(
            "{HEAD}[draw]\ngap_m = {{ value = 0.7 }}\n[components.Plant]\nfmu = \"a.fmu\"\nperiod = 1\n"
        ))
        .unwrap_err();
        assert_eq!(e.line, Some(10), "{e}");
    }
}

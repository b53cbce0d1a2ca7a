//! Comparing two FMUs' interfaces, for `--replace`: a component may be swapped only for an
//! FMU that offers the same inputs and outputs (names, types, causality, units).

use model_description::{Causality, ModelDescription, ScalarVariable};

use crate::ssp::{Connector, ConnectorKind};

/// One input or output as the comparison sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Port {
    /// The variable (connector) name.
    pub name: String,
    /// `"input"` or `"output"`.
    pub causality: &'static str,
    /// `None` where an SSP connector leaves the type to the FMU.
    pub var_type: Option<String>,
    /// The declared unit, if any.
    pub unit: Option<String>,
}

impl Port {
    fn describe(&self) -> String {
        let mut s = format!("{} {}", self.causality, self.name);
        if let Some(t) = &self.var_type {
            s.push_str(&format!(" ({t}"));
            if let Some(u) = &self.unit {
                s.push_str(&format!(", unit {u}"));
            }
            s.push(')');
        }
        s
    }
}

/// The inputs and outputs of a modelDescription, in file order.
pub fn ports(md: &ModelDescription) -> Vec<Port> {
    md.model_variables
        .iter()
        .filter(|v| matches!(v.causality, Causality::Input | Causality::Output))
        .map(port)
        .collect()
}

fn port(v: &ScalarVariable) -> Port {
    Port {
        name: v.name.clone(),
        causality: v.causality.as_str(),
        var_type: Some(v.var_type.as_str().to_string()),
        unit: v.unit.clone(),
    }
}

/// The inputs and outputs an SSP component declares (for when its own FMU is not there).
pub fn declared_ports(connectors: &[Connector]) -> Vec<Port> {
    connectors
        .iter()
        .filter(|c| matches!(c.kind, ConnectorKind::Input | ConnectorKind::Output))
        .map(|c| Port {
            name: c.name.clone(),
            causality: c.kind.as_str(),
            var_type: c.var_type.map(|t| t.as_str().to_string()),
            unit: c.unit.clone(),
        })
        .collect()
}

/// Every difference between the expected interface and the offered one, in words; empty
/// when they match. Where the expected side leaves a type or unit open, any is accepted.
pub fn differences(expected: &[Port], offered: &[Port]) -> Vec<String> {
    let mut out = Vec::new();
    for e in expected {
        match offered.iter().find(|o| o.name == e.name) {
            None => out.push(format!("missing {}", e.describe())),
            Some(o) => {
                if o.causality != e.causality {
                    out.push(format!(
                        "{}: causality {}, expected {}",
                        e.name, o.causality, e.causality
                    ));
                }
                if let (Some(et), Some(ot)) = (&e.var_type, &o.var_type) {
                    if et != ot {
                        out.push(format!("{}: type {ot}, expected {et}", e.name));
                    }
                }
                if e.var_type.is_some() && e.unit != o.unit {
                    out.push(format!(
                        "{}: unit {}, expected {}",
                        e.name,
                        o.unit.as_deref().unwrap_or("(none)"),
                        e.unit.as_deref().unwrap_or("(none)")
                    ));
                }
            }
        }
    }
    for o in offered {
        if !expected.iter().any(|e| e.name == o.name) {
            out.push(format!("extra {}", o.describe()));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(name: &str, causality: &'static str, ty: &str, unit: Option<&str>) -> Port {
        Port {
            name: name.into(),
            causality,
            var_type: Some(ty.into()),
            unit: unit.map(str::to_string),
        }
    }

    #[test]
    fn every_difference_is_listed() {
        let old = vec![
            p("u", "input", "Real", None),
            p("y", "output", "Real", Some("m")),
            p("n", "output", "Integer", None),
        ];
        let new = vec![
            p("u", "output", "Real", None),
            p("y", "output", "Real", Some("mm")),
            p("z", "output", "Boolean", None),
        ];
        let d = differences(&old, &new);
        assert_eq!(
            d,
            vec![
                "u: causality output, expected input",
                "y: unit mm, expected m",
                "missing output n (Integer)",
                "extra output z (Boolean)",
            ]
        );
        assert!(differences(&old, &old).is_empty());
    }
}

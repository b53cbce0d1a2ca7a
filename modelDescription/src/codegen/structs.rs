//! Value structs generated from the XML: one Rust struct per causality (`Parameters`,
//! `Inputs`, `Outputs`) with a field per variable, start values as `Default`, access by value
//! reference per base type, and `fmi2::export::{Encode, Decode}` for FMU states.
//!
//! An FMU that keeps its variables in these structs needs nothing but its XML to add one: the
//! field, its start value, its getter and setter and its place in a serialized FMU state all
//! follow from the `<ScalarVariable>`. Names become fields as written (`kp_stance_hip` →
//! `kp_stance_hip`); `name[i]` becomes an array field `name: [T; n]` and `name[i].f` an array
//! of element structs (`stone[3].x` → `stone[3].x`). Other names are converted to snake case
//! (`tauFront` → `tau_front`).

use std::fmt::Write as _;

use crate::codegen::{const_ident, f64_literal};
use crate::model::*;

/// Where a variable lives in its struct.
#[derive(Clone, Debug, PartialEq)]
enum Place {
    /// `self.name`.
    Scalar(String),
    /// `self.base[i]`.
    Element(String, usize),
    /// `self.base[i].field`.
    Member(String, usize, String),
}

impl Place {
    fn of(name: &str) -> Result<Place, String> {
        if let Some((base, rest)) = name.split_once('[') {
            let (index, tail) = rest
                .split_once(']')
                .ok_or_else(|| format!("variable '{name}': '[' without ']'"))?;
            let index: usize = index
                .parse()
                .map_err(|_| format!("variable '{name}': index '{index}' is not a number"))?;
            let base = field_ident(base)?;
            if tail.is_empty() {
                return Ok(Place::Element(base, index));
            }
            let member = tail.strip_prefix('.').ok_or_else(|| {
                format!("variable '{name}': expected '.field' or nothing after ']'")
            })?;
            return Ok(Place::Member(base, index, field_ident(member)?));
        }
        Ok(Place::Scalar(field_ident(name)?))
    }

    fn path(&self) -> String {
        match self {
            Place::Scalar(n) => n.clone(),
            Place::Element(b, i) => format!("{b}[{i}]"),
            Place::Member(b, i, f) => format!("{b}[{i}].{f}"),
        }
    }
}

/// A Rust field name for an XML name part: snake case, keywords escaped.
fn field_ident(part: &str) -> Result<String, String> {
    let ident = const_ident(part).to_ascii_lowercase();
    if ident
        .chars()
        .any(|c| !(c.is_ascii_alphanumeric() || c == '_'))
    {
        return Err(format!("'{part}' gives no Rust field name"));
    }
    const KEYWORDS: [&str; 12] = [
        "type", "match", "in", "ref", "mod", "fn", "loop", "move", "self", "use", "where", "box",
    ];
    Ok(if KEYWORDS.contains(&ident.as_str()) {
        format!("r#{ident}")
    } else {
        ident
    })
}

/// The Rust type and the accessor name of a base type.
fn rust_type(t: VarType) -> (&'static str, &'static str) {
    match t {
        VarType::Real => ("f64", "real"),
        VarType::Integer | VarType::Enumeration => ("i32", "integer"),
        VarType::Boolean => ("bool", "boolean"),
        VarType::String => ("String", "string"),
    }
}

fn start_literal(v: &ScalarVariable) -> String {
    match (&v.start, v.var_type) {
        (Some(Start::Real(x)), _) => f64_literal(*x),
        (Some(Start::Integer(i)), _) => format!("{i}"),
        (Some(Start::Boolean(b)), _) => format!("{b}"),
        (Some(Start::String(s)), _) => format!("String::from({s:?})"),
        (None, VarType::Real) => "0.0".into(),
        (None, VarType::Integer | VarType::Enumeration) => "0".into(),
        (None, VarType::Boolean) => "false".into(),
        (None, VarType::String) => "String::new()".into(),
    }
}

/// Members `(name, variable)` of one array element; the name is `None` for `base[i]`.
type Element<'a> = Vec<(Option<String>, &'a ScalarVariable)>;

/// One field of the struct: a scalar or an array (of values or of element structs).
struct Field<'a> {
    name: String,
    scalar: Option<&'a ScalarVariable>,
    elements: Vec<Element<'a>>,
    /// The element struct's name, for arrays of `base[i].member`.
    element_struct: Option<String>,
}

/// Appends the struct `name` for the variables of `causality` to `s`.
pub(crate) fn generate_struct(
    md: &ModelDescription,
    causality: Causality,
    name: &str,
    s: &mut String,
) -> Result<(), String> {
    let vars: Vec<(&ScalarVariable, Place)> = md
        .model_variables
        .iter()
        .filter(|v| v.causality == causality)
        .map(|v| Place::of(&v.name).map(|p| (v, p)))
        .collect::<Result<_, _>>()?;
    let fields = collect_fields(name, &vars)?;
    // Copy unless a String makes it impossible: FMUs hold these by value.
    let derive = if vars.iter().any(|(v, _)| v.var_type == VarType::String) {
        "Clone, Debug, PartialEq"
    } else {
        "Clone, Copy, Debug, PartialEq"
    };

    for f in &fields {
        let Some(ty) = &f.element_struct else {
            continue;
        };
        let _ = writeln!(
            s,
            "/// One element of [`{name}::{}`].\n#[derive({derive})]\n#[allow(dead_code)]\npub struct {ty} {{",
            f.name
        );
        for (m, v) in &f.elements[0] {
            let _ = writeln!(
                s,
                "    /// Member `{}`.\n    pub {}: {},",
                m.as_deref().unwrap_or(""),
                m.as_deref().unwrap_or(""),
                rust_type(v.var_type).0
            );
        }
        s.push_str("}\n\n");
    }

    let _ = writeln!(
        s,
        "/// The variables of causality `{causality}`, as the XML names them.\n#[derive({derive})]\n#[allow(dead_code)]\npub struct {name} {{"
    );
    for f in &fields {
        match f.scalar {
            Some(v) => {
                let unit = v
                    .unit
                    .as_deref()
                    .map(|u| format!(" ({u})"))
                    .unwrap_or_default();
                let doc = v.description.as_deref().unwrap_or("").replace('\n', " ");
                let _ = writeln!(
                    s,
                    "    /// `{}`{unit}: {doc}\n    pub {}: {},",
                    v.name,
                    f.name,
                    rust_type(v.var_type).0
                );
            }
            None => {
                let n = f.elements.len();
                let ty = match &f.element_struct {
                    Some(t) => t.clone(),
                    None => rust_type(f.elements[0][0].1.var_type).0.to_string(),
                };
                let _ = writeln!(
                    s,
                    "    /// `{0}[0]` … `{0}[{1}]`.\n    pub {0}: [{ty}; {n}],",
                    f.name,
                    n - 1
                );
            }
        }
    }
    s.push_str("}\n\n");

    let _ = writeln!(
        s,
        "impl Default for {name} {{\n    /// The XML's start values.\n    fn default() -> Self {{\n        Self {{"
    );
    for f in &fields {
        let value = match f.scalar {
            Some(v) => start_literal(v),
            None => {
                let items: Vec<String> = f
                    .elements
                    .iter()
                    .map(|e| match &f.element_struct {
                        Some(t) => {
                            let members: Vec<String> = e
                                .iter()
                                .map(|(m, v)| {
                                    format!("{}: {}", m.as_deref().unwrap_or(""), start_literal(v))
                                })
                                .collect();
                            format!("{t} {{ {} }}", members.join(", "))
                        }
                        None => start_literal(e[0].1),
                    })
                    .collect();
                format!("[{}]", items.join(", "))
            }
        };
        let _ = writeln!(s, "            {}: {value},", f.name);
    }
    s.push_str("        }\n    }\n}\n\n");

    let _ = writeln!(s, "#[allow(dead_code)]\nimpl {name} {{");
    for t in [
        VarType::Real,
        VarType::Integer,
        VarType::Boolean,
        VarType::String,
    ] {
        let (rt, suffix) = rust_type(t);
        let of_type: Vec<&(&ScalarVariable, Place)> = vars
            .iter()
            .filter(|(v, _)| rust_type(v.var_type).1 == suffix)
            .collect();
        for (m, amp) in [("", "&"), ("_mut", "&mut ")] {
            let _ = writeln!(
                s,
                "    /// The `{rt}` field of value reference `vr`, if it is one of these variables.\n    pub fn {suffix}{m}({amp}self, vr: u32) -> Option<{amp}{rt}> {{"
            );
            if of_type.is_empty() {
                s.push_str("        let _ = vr;\n        None\n    }\n");
                continue;
            }
            s.push_str("        match vr {\n");
            for (v, p) in &of_type {
                let _ = writeln!(
                    s,
                    "            {} => Some({amp}self.{}),",
                    v.value_reference,
                    p.path()
                );
            }
            s.push_str("            _ => None,\n        }\n    }\n");
        }
    }
    s.push_str("}\n\n");

    let _ = writeln!(
        s,
        "impl ::fmi2::export::Encode for {name} {{\n    fn encode(&self, e: &mut ::fmi2::export::Encoder) {{"
    );
    if vars.is_empty() {
        s.push_str("        let _ = e;\n");
    }
    for (_, p) in &vars {
        let _ = writeln!(s, "        e.put(&self.{});", p.path());
    }
    s.push_str("    }\n}\n\n");
    let _ = writeln!(
        s,
        "impl ::fmi2::export::Decode for {name} {{\n    #[allow(clippy::field_reassign_with_default)]\n    fn decode(d: &mut ::fmi2::export::Decoder<'_>) -> Result<Self, ::fmi2::export::DecodeError> {{"
    );
    if vars.is_empty() {
        s.push_str("        let _ = d;\n        Ok(Self::default())\n    }\n}\n\n");
        return Ok(());
    }
    // Field by field in XML order (the encoding's order); arrays make a literal impractical.
    s.push_str("        let mut v = Self::default();\n");
    for (var, p) in &vars {
        let _ = writeln!(
            s,
            "        v.{} = <{} as ::fmi2::export::Decode>::decode(d)?;",
            p.path(),
            rust_type(var.var_type).0
        );
    }
    s.push_str("        Ok(v)\n    }\n}\n\n");
    Ok(())
}

/// Groups the variables into fields; arrays must have every index and the same members (of
/// the same types) in every element.
fn collect_fields<'a>(
    owner: &str,
    vars: &[(&'a ScalarVariable, Place)],
) -> Result<Vec<Field<'a>>, String> {
    let mut fields: Vec<Field<'a>> = Vec::new();
    for (v, place) in vars {
        let (base, index, member) = match place {
            Place::Scalar(n) => {
                if fields.iter().any(|f| f.name == *n) {
                    return Err(format!("variable '{}': field '{n}' defined twice", v.name));
                }
                fields.push(Field {
                    name: n.clone(),
                    scalar: Some(v),
                    elements: Vec::new(),
                    element_struct: None,
                });
                continue;
            }
            Place::Element(b, i) => (b, *i, None),
            Place::Member(b, i, m) => (b, *i, Some(m.clone())),
        };
        let k = match fields.iter().position(|f| f.name == *base) {
            Some(k) => k,
            None => {
                fields.push(Field {
                    name: base.clone(),
                    scalar: None,
                    elements: Vec::new(),
                    element_struct: None,
                });
                fields.len() - 1
            }
        };
        let field = &mut fields[k];
        if field.scalar.is_some() {
            return Err(format!(
                "variable '{}': '{base}' is also a scalar variable",
                v.name
            ));
        }
        if field.elements.len() <= index {
            field.elements.resize_with(index + 1, Vec::new);
        }
        field.elements[index].push((member, v));
    }
    for f in &mut fields {
        if f.scalar.is_some() {
            continue;
        }
        let shape = |e: &Element| {
            e.iter()
                .map(|(m, v)| (m.clone(), rust_type(v.var_type).0))
                .collect::<Vec<_>>()
        };
        let first = shape(&f.elements[0]);
        for (i, e) in f.elements.iter().enumerate() {
            if e.is_empty() {
                return Err(format!("variable array '{}' has no element {i}", f.name));
            }
            if shape(e) != first {
                return Err(format!(
                    "variable array '{}': element {i} has other members than element 0",
                    f.name
                ));
            }
        }
        let named = first.iter().filter(|(m, _)| m.is_some()).count();
        if named > 0 && named < first.len() || named == 0 && first.len() > 1 {
            return Err(format!(
                "variable array '{0}' mixes '{0}[i]' and '{0}[i].member', or repeats an element",
                f.name
            ));
        }
        if named > 0 {
            f.element_struct = Some(element_type(owner, &f.name));
        }
    }
    Ok(fields)
}

/// `Parameters` + `stone` → `ParametersStone`.
fn element_type(owner: &str, base: &str) -> String {
    let mut t = owner.to_string();
    for part in base.trim_start_matches("r#").split('_') {
        let mut c = part.chars();
        if let Some(first) = c.next() {
            t.push(first.to_ascii_uppercase());
            t.extend(c);
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn md(vars: &str) -> ModelDescription {
        let xml = format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="T" guid="{{0}}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="T"/>
  <ModelVariables>
{vars}
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#
        );
        crate::parse(&xml).expect("valid XML")
    }

    fn param(name: &str, vr: u32, start: &str) -> String {
        format!(
            r#"    <ScalarVariable name="{name}" valueReference="{vr}" causality="parameter" variability="fixed"><Real start="{start}"/></ScalarVariable>"#
        )
    }

    #[test]
    fn scalars_arrays_and_element_structs_become_fields_with_their_starts() {
        let m = md(&[
            param("gain", 0, "2.5"),
            param("w[0]", 1, "1"),
            param("w[1]", 2, "2"),
            param("stone[0].x", 3, "0.1"),
            param("stone[0].length", 4, "0.5"),
            param("stone[1].x", 5, "0.7"),
            param("stone[1].length", 6, "0.4"),
        ]
        .join("\n"));
        let mut s = String::new();
        generate_struct(&m, Causality::Parameter, "Parameters", &mut s).expect("generates");
        for want in [
            "pub gain: f64,",
            "pub w: [f64; 2],",
            "pub stone: [ParametersStone; 2],",
            "pub struct ParametersStone {",
            "gain: 2.5,",
            "w: [1.0, 2.0],",
            "stone: [ParametersStone { x: 0.1, length: 0.5 }, ParametersStone { x: 0.7, length: 0.4 }],",
            "6 => Some(&mut self.stone[1].length),",
            "e.put(&self.stone[1].length);",
        ] {
            assert!(s.contains(want), "missing `{want}` in\n{s}");
        }
    }

    #[test]
    fn arrays_with_gaps_or_uneven_elements_are_refused_by_name() {
        let gap = md(&[param("w[0]", 0, "1"), param("w[2]", 1, "1")].join("\n"));
        let e = generate_struct(&gap, Causality::Parameter, "P", &mut String::new())
            .expect_err("index 1 missing");
        assert!(e.contains("'w' has no element 1"), "{e}");
        let uneven = md(&[
            param("s[0].x", 0, "1"),
            param("s[0].y", 1, "1"),
            param("s[1].x", 2, "1"),
        ]
        .join("\n"));
        let e = generate_struct(&uneven, Causality::Parameter, "P", &mut String::new())
            .expect_err("element 1 lacks y");
        assert!(e.contains("element 1 has other members"), "{e}");
        let clash = md(&[param("a", 0, "1"), param("a[0]", 1, "1")].join("\n"));
        let e = generate_struct(&clash, Causality::Parameter, "P", &mut String::new())
            .expect_err("scalar and array");
        assert!(e.contains("also a scalar"), "{e}");
    }
}

//! SSP parameter sets (`<ssv:ParameterSet>`), inline in the .ssd or in a `.ssv` file.

use std::fs;
use std::path::Path;

use super::error::SspError;
use super::xml::{self, Element, SspElement};
use super::Parameter;
use crate::origin::Origin;
use crate::value::Literal;

/// Reads the .ssv at `file` (named `display` in messages), appending its parameters.
pub(super) fn read_file(
    file: &Path,
    display: &Path,
    prefix: &str,
    out: &mut Vec<Parameter>,
) -> Result<(), SspError> {
    let bytes = fs::read(file).map_err(|e| SspError::file(display, format!("cannot read: {e}")))?;
    let text =
        String::from_utf8(bytes).map_err(|_| SspError::file(display, "not UTF-8".to_string()))?;
    let root = xml::read(display, &text)?;
    if root.name != "ParameterSet" {
        return Err(root.error(
            display,
            None,
            "the root element of a .ssv file must be <ssv:ParameterSet>",
        ));
    }
    parameter_set(display, &root, prefix, out)
}

/// Appends the parameters of one `<ssv:ParameterSet>`, each name with `prefix` prepended.
pub(super) fn parameter_set(
    file: &Path,
    set: &Element,
    prefix: &str,
    out: &mut Vec<Parameter>,
) -> Result<(), SspError> {
    set.required(file, "version")?;
    set.required(file, "name")?;
    let Some(list) = set.child(file, "Parameters")? else {
        return Ok(());
    };
    for p in list.children_named("Parameter") {
        let name = p.required(file, "name")?;
        let typed = p
            .children
            .iter()
            .find(|c| {
                matches!(
                    c.name.as_str(),
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary"
                )
            })
            .ok_or_else(|| {
                p.error(
                    file,
                    None,
                    "has no value element (<ssv:Real>, <ssv:Integer>, <ssv:Boolean>, \
                     <ssv:String> or <ssv:Enumeration>)",
                )
            })?;
        let text = typed.required(file, "value")?;
        let bad = |what: &str| typed.error(file, Some("value"), &format!("{text:?} is not {what}"));
        let value = match typed.name.as_str() {
            "Real" => Literal::Float(text.trim().parse::<f64>().map_err(|_| bad("a Real"))?),
            "Integer" | "Enumeration" => {
                Literal::Int(text.trim().parse::<i64>().map_err(|_| bad("an Integer"))?)
            }
            "Boolean" => Literal::Bool(match text.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("a Boolean")),
            }),
            "String" => Literal::Text(text.to_string()),
            _ => return Err(typed.error(file, None, "Binary parameters are not supported")),
        };
        out.push(Parameter {
            name: format!("{prefix}{name}"),
            value,
            origin: Origin::file(
                file,
                Some(typed.line),
                format!("<ssv:Parameter name={name:?}>"),
            ),
        });
    }
    Ok(())
}

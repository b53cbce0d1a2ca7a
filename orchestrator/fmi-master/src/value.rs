//! Typed values of FMI variables as the master moves them: parameters from files and the
//! command line, and what run.json records.

use std::fmt;

use model_description::VarType;

/// One value of an FMI 2.0 scalar variable: the workspace's one typed value, shared with the
/// modelDescription's start values.
pub use model_description::Value;

/// A value as written by a user, before the variable's type is known.
#[derive(Clone, Debug, PartialEq)]
pub enum Literal {
    /// A TOML float.
    Float(f64),
    /// A TOML integer.
    Int(i64),
    /// A TOML Boolean.
    Bool(bool),
    /// Text from the command line or an attribute: parsed according to the variable's type.
    Text(String),
}

impl fmt::Display for Literal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Literal::Float(x) => write!(f, "{x:?}"),
            Literal::Int(i) => write!(f, "{i}"),
            Literal::Bool(b) => write!(f, "{b}"),
            Literal::Text(s) => write!(f, "{s:?}"),
        }
    }
}

/// For run.json: numbers as numbers (non-finite reals as strings, which JSON lacks).
pub fn value_json(v: &Value) -> serde_json::Value {
    match v {
        Value::Real(x) if x.is_finite() => serde_json::json!(x),
        Value::Real(x) => serde_json::json!(format!("{x}")),
        Value::Integer(i) => serde_json::json!(i),
        Value::Boolean(b) => serde_json::json!(b),
        Value::String(s) => serde_json::json!(s),
    }
}

impl Literal {
    /// Converts to a value of `ty`, or says why it cannot be one.
    pub fn to_value(&self, ty: VarType) -> Result<Value, String> {
        match (ty, self) {
            (VarType::Real, Literal::Float(x)) => Ok(Value::Real(*x)),
            // i64 → f64 may round past 2^53; a parameter that large as an integer is a typo.
            (VarType::Real, Literal::Int(i)) => Ok(Value::Real(*i as f64)),
            (VarType::Real, Literal::Text(s)) => s
                .trim()
                .parse::<f64>()
                .map(Value::Real)
                .map_err(|_| format!("{s:?} is not a Real")),
            (VarType::Integer | VarType::Enumeration, Literal::Int(i)) => i32::try_from(*i)
                .map(Value::Integer)
                .map_err(|_| format!("{i} does not fit an fmi2Integer (32 bits)")),
            (VarType::Integer | VarType::Enumeration, Literal::Text(s)) => s
                .trim()
                .parse::<i32>()
                .map(Value::Integer)
                .map_err(|_| format!("{s:?} is not an Integer")),
            (VarType::Boolean, Literal::Bool(b)) => Ok(Value::Boolean(*b)),
            (VarType::Boolean, Literal::Text(s)) => match s.trim() {
                "true" | "1" => Ok(Value::Boolean(true)),
                "false" | "0" => Ok(Value::Boolean(false)),
                other => Err(format!("{other:?} is not a Boolean (true, false, 1 or 0)")),
            },
            (VarType::String, Literal::Text(s)) => Ok(Value::String(s.clone())),
            (ty, lit) => Err(format!("{lit} cannot be given to a variable of type {ty}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_convert_by_the_variable_type() {
        assert_eq!(
            Literal::Int(3).to_value(VarType::Real),
            Ok(Value::Real(3.0))
        );
        assert_eq!(
            Literal::Text("1e-3".into()).to_value(VarType::Real),
            Ok(Value::Real(0.001))
        );
        assert_eq!(
            Literal::Text("7".into()).to_value(VarType::Integer),
            Ok(Value::Integer(7))
        );
        assert_eq!(
            Literal::Text("true".into()).to_value(VarType::Boolean),
            Ok(Value::Boolean(true))
        );
        assert!(Literal::Float(1.5).to_value(VarType::Integer).is_err());
        assert!(Literal::Int(1 << 40).to_value(VarType::Integer).is_err());
        assert!(Literal::Text("x".into()).to_value(VarType::Real).is_err());
        assert!(Literal::Bool(true).to_value(VarType::String).is_err());
    }
}

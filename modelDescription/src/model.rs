//! The FMI 2.0 modelDescription data model: what the parser produces and the code generator
//! and the importer consume. Only what a co-simulation master or an FMU needs is kept; every
//! other element of a valid file is accepted and skipped by the parser.

use std::fmt;

/// Scalar variable type (the child element of `<ScalarVariable>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// `causality` attribute (FMI 2.0.4 section 2.2.7). Default `local`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` attribute. Default `continuous`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` attribute. When absent, its default follows from causality and variability
/// (table in section 2.2.7); see [`Initial::default_for`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// One typed value of an FMI 2.0 scalar variable, the only such enum in the workspace: start
/// values read from a modelDescription, the values a master sets and records, and (with
/// `S = &'static str`) the start values compiled into an FMU's variable table
/// (`fmi2::vars::StartValue`). Enumerations travel as integers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value<S = String> {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer (and Enumeration).
    Integer(i32),
    /// fmi2Boolean.
    Boolean(bool),
    /// fmi2String.
    String(S),
}

/// A start value, typed like its variable.
pub type Start = Value<String>;

impl<S> Value<S> {
    /// The FMI type's name, for messages.
    pub fn var_type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
        }
    }
}

impl<S: std::fmt::Debug> std::fmt::Display for Value<S> {
    /// Reals with all their digits (`{:?}`), strings quoted.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x:?}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => write!(f, "{s:?}"),
        }
    }
}

/// One `<ScalarVariable>`.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    /// As written in the file; `None` means the standard's default applies.
    pub initial: Option<Initial>,
    pub var_type: VarType,
    pub start: Option<Start>,
    /// `declaredType` of the type element, if any.
    pub declared_type: Option<String>,
    /// `unit` of a Real (or of its declared type, resolved by the parser).
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// 1-based position in `<ModelVariables>`, the index `<ModelStructure>` refers to.
    pub index: usize,
    /// Line of the `<ScalarVariable>` element in the file, for error messages.
    pub line: usize,
}

/// The `<CoSimulation>` element's capabilities.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// `<DefaultExperiment>`.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// One `<Unknown>` of `<ModelStructure>`: the variable (1-based index into the model
/// variables) and, when given, the indices it depends on. `dependencies: None` means the
/// attribute was absent, which the standard defines as "depends on all knowns".
#[derive(Clone, Debug, PartialEq)]
pub struct Unknown {
    pub index: usize,
    pub dependencies: Option<Vec<usize>>,
    pub dependencies_kind: Option<Vec<String>>,
}

#[derive(Clone, Debug, PartialEq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

/// A whole modelDescription.xml.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub generation_tool: Option<String>,
    pub variable_naming_convention: Option<String>,
    pub number_of_event_indicators: Option<u32>,
    pub co_simulation: Option<CoSimulation>,
    /// Present only so a master can say "this FMU is ME-only" instead of "no CoSimulation".
    pub model_exchange_identifier: Option<String>,
    pub default_experiment: Option<DefaultExperiment>,
    pub model_variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
}

impl ModelDescription {
    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.iter().find(|v| v.name == name)
    }

    /// The variable at a 1-based `<ModelStructure>` index.
    pub fn variable_at(&self, index: usize) -> Option<&ScalarVariable> {
        index
            .checked_sub(1)
            .and_then(|i| self.model_variables.get(i))
    }
}

impl Initial {
    /// The default of `initial` when the attribute is absent (FMI 2.0.4 section 2.2.7 table).
    /// `None` where the standard says `initial` must not be given (e.g. inputs, independent).
    pub fn default_for(causality: Causality, variability: Variability) -> Option<Initial> {
        use Causality as C;
        use Variability as V;
        match (causality, variability) {
            (C::Parameter, V::Fixed | V::Tunable) => Some(Initial::Exact),
            (C::CalculatedParameter, V::Fixed | V::Tunable) => Some(Initial::Calculated),
            (C::Output, V::Constant) | (C::Local, V::Constant) => Some(Initial::Exact),
            (C::Output, _) | (C::Local, _) => Some(Initial::Calculated),
            _ => None,
        }
    }
}

macro_rules! keyword_enum {
    ($ty:ident { $($variant:ident => $text:literal),* $(,)? }) => {
        impl $ty {
            /// The attribute value as written in modelDescription.xml.
            pub fn as_str(self) -> &'static str {
                match self { $($ty::$variant => $text),* }
            }
            /// Parses the attribute value; `None` if it is not one of the standard's keywords.
            pub fn from_keyword(s: &str) -> Option<Self> {
                match s { $($text => Some($ty::$variant),)* _ => None }
            }
        }
        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

keyword_enum!(VarType {
    Real => "Real",
    Integer => "Integer",
    Boolean => "Boolean",
    String => "String",
    Enumeration => "Enumeration",
});
keyword_enum!(Causality {
    Parameter => "parameter",
    CalculatedParameter => "calculatedParameter",
    Input => "input",
    Output => "output",
    Local => "local",
    Independent => "independent",
});
keyword_enum!(Variability {
    Constant => "constant",
    Fixed => "fixed",
    Tunable => "tunable",
    Discrete => "discrete",
    Continuous => "continuous",
});
keyword_enum!(Initial {
    Exact => "exact",
    Approx => "approx",
    Calculated => "calculated",
});

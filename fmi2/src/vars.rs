//! Static description of an FMU's variables, generated at build time from its
//! modelDescription.xml by `model_description::codegen`. The export glue checks every
//! get/set call against this table (value reference, type, causality, variability, range).

pub use model_description::{Causality, Initial, VarType, Variability};

/// A start value as it appears in the generated table: the workspace's one typed value
/// ([`model_description::Value`]) with its string compiled in.
pub type StartValue = model_description::Value<&'static str>;

/// One scalar variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VarDesc {
    pub name: &'static str,
    pub vr: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// The effective `initial` (the standard's default applied when the XML omits it).
    pub initial: Option<Initial>,
    pub start: Option<StartValue>,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// The identity and interface of one FMU model.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub guid: &'static str,
    /// In modelDescription order (not sorted); lookups go through [`ModelInfo::find`].
    pub variables: &'static [VarDesc],
    /// Direct lookup tables, one per base type in [`type_slot`] order: entry `vr` is the
    /// index into `variables` of the variable with that value reference (the first, for
    /// aliases), or [`NO_VARIABLE`]. The master looks up every value of every get/set call,
    /// a thousand times per simulated second, so [`ModelInfo::find`] is one load. An empty
    /// table (hand-written tables in tests, or value references too sparse for a table)
    /// means `find` scans.
    pub by_vr: [&'static [u16]; 4],
}

/// An empty slot of [`ModelInfo::by_vr`].
pub const NO_VARIABLE: u16 = u16::MAX;

/// Which [`ModelInfo::by_vr`] table holds `ty`: Enumeration shares Integer's value
/// references.
pub const fn type_slot(ty: VarType) -> usize {
    match ty {
        VarType::Real => 0,
        VarType::Integer | VarType::Enumeration => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

impl ModelInfo {
    /// The variable with value reference `vr` and type `ty`. FMI 2.0 value references are
    /// unique per base type, so the type is part of the key.
    pub fn find(&self, vr: u32, ty: VarType) -> Option<&'static VarDesc> {
        let table = self.by_vr[type_slot(ty)];
        if !table.is_empty() {
            let i = usize::try_from(vr)
                .ok()
                .and_then(|vr| table.get(vr).copied());
            return i
                .filter(|&i| i != NO_VARIABLE)
                .and_then(|i| self.variables.get(usize::from(i)));
        }
        let wanted = match ty {
            VarType::Enumeration => VarType::Integer,
            t => t,
        };
        self.variables.iter().find(|v| {
            v.vr == vr
                && match v.var_type {
                    VarType::Enumeration => VarType::Integer,
                    t => t,
                } == wanted
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const fn var(name: &'static str, vr: u32, var_type: VarType) -> VarDesc {
        VarDesc {
            name,
            vr,
            var_type,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            start: None,
            unit: None,
            min: None,
            max: None,
        }
    }

    /// Out of order, types sharing value references, an alias and an enumeration.
    static VARS: &[VarDesc] = &[
        var("r3", 3, VarType::Real),
        var("i0", 0, VarType::Integer),
        var("r0", 0, VarType::Real),
        var("alias_a", 7, VarType::Real),
        var("e1", 1, VarType::Enumeration),
        var("b0", 0, VarType::Boolean),
        var("alias_b", 7, VarType::Real),
        var("s2", 2, VarType::String),
    ];

    #[test]
    fn the_tables_find_what_the_scan_finds() {
        // What the code generator writes for VARS.
        let mut tables = [vec![], vec![], vec![], vec![]];
        for (i, v) in VARS.iter().enumerate() {
            let t = &mut tables[type_slot(v.var_type)];
            let vr = v.vr as usize;
            if t.len() <= vr {
                t.resize(vr + 1, NO_VARIABLE);
            }
            if t[vr] == NO_VARIABLE {
                t[vr] = i as u16;
            }
        }
        let by_vr = tables.map(|t| &*Box::leak(t.into_boxed_slice()));
        let info = |by_vr| ModelInfo {
            model_name: "m",
            model_identifier: "m",
            guid: "g",
            variables: VARS,
            by_vr,
        };
        let (indexed, scanned) = (info(by_vr), info([&[]; 4]));
        let types = [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
            VarType::Enumeration,
        ];
        for ty in types {
            for vr in 0..10 {
                assert_eq!(
                    indexed.find(vr, ty).map(|v| v.name),
                    scanned.find(vr, ty).map(|v| v.name),
                    "{ty:?} {vr}"
                );
            }
        }
        assert_eq!(
            indexed.find(7, VarType::Real).map(|v| v.name),
            Some("alias_a")
        );
        assert_eq!(
            indexed.find(1, VarType::Integer).map(|v| v.name),
            Some("e1")
        );
        assert_eq!(indexed.find(3, VarType::Integer), None);
    }
}

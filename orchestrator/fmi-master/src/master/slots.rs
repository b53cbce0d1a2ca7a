//! Where the master keeps the values it read: typed slot arrays, and the kinds of values.

use model_description::VarType;

use super::line::Sample;

/// How a variable's values are stored and moved: Enumerations travel as Integers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    Real,
    Int,
    Bool,
    Str,
}

impl Kind {
    pub fn of(ty: VarType) -> Kind {
        match ty {
            VarType::Real => Kind::Real,
            VarType::Integer | VarType::Enumeration => Kind::Int,
            VarType::Boolean => Kind::Bool,
            VarType::String => Kind::Str,
        }
    }
}

/// Where the master holds the last value read of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SlotRef {
    /// Which slot array.
    pub kind: Kind,
    /// The index in it.
    pub index: usize,
}

/// A value in a slot, borrowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ValueRef<'a> {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer.
    Int(i32),
    /// fmi2Boolean.
    Bool(bool),
    /// fmi2String.
    Str(&'a str),
}

#[derive(Debug, Default)]
pub(crate) struct Slots {
    pub(crate) reals: Vec<f64>,
    pub(crate) ints: Vec<i32>,
    pub(crate) bools: Vec<bool>,
    pub(crate) strs: Vec<String>,
}

impl Slots {
    pub(crate) fn alloc(&mut self, kind: Kind) -> usize {
        match kind {
            Kind::Real => {
                self.reals.push(0.0);
                self.reals.len() - 1
            }
            Kind::Int => {
                self.ints.push(0);
                self.ints.len() - 1
            }
            Kind::Bool => {
                self.bools.push(false);
                self.bools.len() - 1
            }
            Kind::Str => {
                self.strs.push(String::new());
                self.strs.len() - 1
            }
        }
    }

    pub(crate) fn sample(&self, kind: Kind, slot: usize) -> Sample {
        match kind {
            Kind::Real => Sample::Real(self.reals[slot]),
            Kind::Int => Sample::Int(self.ints[slot]),
            Kind::Bool => Sample::Bool(self.bools[slot]),
            Kind::Str => Sample::Str(self.strs[slot].clone()),
        }
    }
}

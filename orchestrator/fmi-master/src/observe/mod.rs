//! Observers of a run: the CSV results ([`csv`]), the variable patterns that choose what goes
//! in them ([`glob`]), and the run record ([`record`]).

pub mod csv;
pub mod glob;
pub mod record;

//! The jumping gait library at run time (Nguyen, Bao, Nguyen, Section III): the versioned
//! gait file format ([`gait`]), loading the files of `gaits/library/` with the check that they
//! were optimized for the current A1 parameters, the interpolation (3a)–(3b) for a measured
//! jump distance ([`library`]), and the rule by which a gait is sampled between its knots
//! ([`sampler`]).
//!
//! This is all the FMUs need, so it is kept small: the optimizer that writes the files (SQP,
//! transcription, `gaitgen`) is the `gait-optimizer` crate, which depends on this one, so an
//! FMU build never compiles it.

#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub mod gait;
pub mod library;
pub mod sampler;

//! `run-report`: a self-contained HTML report of any `fmi-master` run folder (results.csv
//! and run.json), and its figures as SVG files.
//!
//! The report knows nothing of the system that ran: it draws every logged variable against
//! time, marks a failed run's failure time in every plot, and lists the run's provenance.
//! A task adds its own sections to the [`Page`] (the jumping task its paper figures and
//! animation) with the same plot types ([`plot`]). Plots are generated SVG: exact control
//! over what each element carries (the drawn samples' exact values, for tooltips and
//! tests), no dependency to build, and one rendering for the page and the figure files.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod error;
pub mod generic;
mod mcap_export;
pub mod page;
pub mod plot;
pub mod record;
pub mod table;

pub use error::ReportError;
pub use mcap_export::{write_mcap, McapSummary};
pub use page::{Figure, Page, Section};
pub use record::{read_json, FmuCache, Marker, Run};
pub use table::Table;

/// The report of a run with no task sections: outcome, every logged variable, provenance.
pub fn generic_page(run: &Run) -> Page {
    let mut page = generic::base_page(run);
    generic::add_time_plots(run, &mut page, false);
    generic::add_provenance(run, &mut page);
    page
}

//! Output files of the subcommands not yet moved into `benthic-report`: the one atomic writer of
//! `benthic-io`.

pub use crate::output::print_json;
pub use benthic_io::{write_csv, write_json, write_text, Written};

/// Lists written files on stderr.
pub trait ReportWritten {
    /// Prints them.
    fn report(&self);
}

impl ReportWritten for Written {
    fn report(&self) {
        crate::output::report(self)
    }
}

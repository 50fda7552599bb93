//! `der adapt`: the arguments.

use crate::studies::adapt::GridChange;

/// `der adapt`.
#[derive(Debug, clap::Args)]
pub struct AdaptArgs {
    /// Output directory (report.md, figures).
    #[arg(long, value_name = "DIR")]
    pub out: std::path::PathBuf,
    /// Grid change at t_c: lg-x<FACTOR> (grid inductance times FACTOR),
    /// vg-sag[:PU] (default 0.85 pu), r-x<FACTOR> (resistance drift, r-x1.5
    /// is +50 %) or fg-step:<HZ> (grid frequency step); repeatable
    /// [default: lg-x2, lg-x4, vg-sag, r-x1.5, fg-step:0.5].
    #[arg(long = "change", value_name = "CHANGE", value_parser = parse_change)]
    pub changes: Vec<GridChange>,
    /// Time of the change t_c (s).
    #[arg(long, default_value_t = 0.2)]
    pub t_change: f64,
    /// From the change to the start of the data window (s).
    #[arg(long, default_value_t = 0.1)]
    pub delay: f64,
}

fn parse_change(s: &str) -> Result<GridChange, String> {
    s.parse()
}

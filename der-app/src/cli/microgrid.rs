//! `der microgrid [--config FILE] --out DIR`: run the three-bus scenario and
//! write `report.md` (figures, tracking table, real-time factor),
//! `trajectory.csv` and `summary.txt` into DIR.
//!
//! The DER's inner loop is the state feedback u = ue + K (x - xe). By default
//! K is designed at run time from a data experiment on the DER's own plant
//! ([`crate::studies::microgrid::design_default_gain`]); `--k` / `--gain` override it. K
//! sits inside the P/Q outer PI loops of `control::pq` (the paper's Section
//! 4.2 arrangement), tuned ten times slower than the inner bandwidth, taken
//! as the slowest |Re lambda| of the lumped A + B K at the initial
//! equilibrium (or `--inner-bandwidth`). With `--no-pq` the power references
//! go through eq. (5) straight to the current set-points.

use super::{
    arg_err, load_config, parse_gain_inline, read_gains_file, BridgeArg, Cli, CliError,
    ConverterArg, Outcome,
};
use crate::cli::values::DesignArg;
use crate::params::ConfigError;
use crate::report::ReportWriter;
use crate::sim::SimStatus;
use crate::studies::microgrid::{run_study, write_section, StudySettings};
use crate::studies::StudyError;
use std::path::PathBuf;

/// `der microgrid`.
#[derive(Debug, clap::Args)]
pub struct MicrogridArgs {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Gain K (2 x 3) as JSON: [[..],[..]] or {"K": [[..],[..]]}, with K_i
    /// (integral action) when the file has it [default: designed from data
    /// at run time].
    #[arg(long, value_name = "FILE", conflicts_with = "k")]
    pub gain: Option<PathBuf>,
    /// Gain K inline: "k11,k12,k13;k21,k22,k23" [default: designed from data].
    #[arg(long, allow_hyphen_values = true)]
    pub k: Option<String>,
    /// DER bridge model [default: config microgrid.converter].
    #[arg(long, value_enum)]
    pub converter: Option<ConverterArg>,
    /// Bridge topology [default: config switched.bridge].
    #[arg(long, value_enum)]
    pub bridge: Option<BridgeArg>,
    /// Simulated time (s) [default: config microgrid.duration].
    #[arg(long)]
    pub duration: Option<f64>,
    /// No P/Q outer loops: references -> eq. (5) -> current set-points.
    #[arg(long)]
    pub no_pq: bool,
    /// Inner-loop bandwidth (rad/s) the outer loops are tuned against.
    #[arg(long)]
    pub inner_bandwidth: Option<f64>,
    /// The data-driven design when no gain is given: `auto` runs the plain
    /// and the integral-action design and keeps the one that tracks P and Q
    /// better (the summary says which, with both scores).
    #[arg(long, value_enum, default_value_t = DesignArg::Auto, conflicts_with_all = ["gain", "k"])]
    pub design: DesignArg,
}

/// Run `der microgrid`.
pub fn run_command(cli: &Cli, a: &MicrogridArgs) -> Result<Outcome, CliError> {
    let mut cfg = load_config(&cli.config)?;
    if let Some(c) = a.converter {
        cfg.microgrid.converter = c.into();
    }
    if let Some(b) = a.bridge {
        cfg.switched.bridge = b.into();
    }
    if let Some(d) = a.duration {
        cfg.microgrid.duration = d;
    }
    cfg.validate().map_err(|e| match (a.duration, &e) {
        // A duration from the flag that the configured steps do not fit:
        // the flag is the place to fix.
        (Some(d), ConfigError::Invalid { field, value, .. })
            if field == "microgrid.duration" || field.starts_with("microgrid.steps[") =>
        {
            let message = if field == "microgrid.duration" {
                format!("{d}: must be a finite positive number of seconds")
            } else {
                format!(
                    "{d} s ends before the power step at {value} s ({field} in the config); \
                     give a longer duration"
                )
            };
            arg_err("--duration", message)
        }
        _ => CliError::Config(e),
    })?;
    let (k, k_i) = match (&a.gain, &a.k) {
        (Some(p), _) => {
            let (k, k_i) = read_gains_file(p)?;
            (Some(k), k_i)
        }
        (None, Some(k)) => (Some(parse_gain_inline(k)?), None),
        (None, None) => (None, None),
    };
    let settings = StudySettings {
        k,
        k_i,
        no_pq: a.no_pq,
        inner_bandwidth: a.inner_bandwidth,
        design: a.design.into(),
    };
    let study = run_study(&cfg, &settings).map_err(|e| match e {
        // The study names its settings; here they are flags.
        StudyError::Setting { setting, message } => arg_err(flag_of(setting), message),
        other => CliError::Study(other),
    })?;
    let report_err = |e: crate::report::ReportError| CliError::Report(e.to_string());
    let mut w = ReportWriter::new(&a.out, "Three-bus microgrid (Section 4.5)").map_err(|e| {
        arg_err(
            "--out",
            format!("cannot create directory {}: {e}", a.out.display()),
        )
    })?;
    write_section(&mut w, &study).map_err(report_err)?;
    let (report, _) = w.finish().map_err(report_err)?;
    let mut text = study.summary();
    let csv_path = a.out.join("trajectory.csv");
    let sum_path = a.out.join("summary.txt");
    crate::files::write_atomic(&csv_path, study.trajectory_csv())?;
    crate::files::write_atomic(&sum_path, &text)?;
    text.push_str(&format!(
        "wrote {}, {} and {}\n",
        report.display(),
        csv_path.display(),
        sum_path.display()
    ));
    let diverged = !matches!(study.run.status, SimStatus::Completed);
    Ok(Outcome::of_run(text, diverged))
}

/// The flag that sets a field of the microgrid study's settings.
fn flag_of(setting: &str) -> &'static str {
    match setting {
        "inner_bandwidth" => "--inner-bandwidth",
        "k" => "--k",
        _ => "der microgrid",
    }
}

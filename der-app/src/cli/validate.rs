//! `der validate` and `der compare`: the arguments and their glue to
//! [`crate::studies::validation`].

use super::PlantArg;
use crate::cli::{
    apply_noise, arg_err, load_config, parse_gain_inline, parse_noise, read_gain_file,
    read_gains_file, Cli, CliError, Outcome,
};
use crate::data::csv::read_data_set;
use crate::data::experiment::DesignData;
use crate::params::NoiseKind;
use crate::sim::{Gain, IntegralGain};
use crate::studies::validation::{run_compare, run_validate, scenarios, ValidateOptions};
use crate::validate::standard_bandwidths;
use clap::Args;
use std::path::PathBuf;

/// The gain K, from a file or inline.
#[derive(Debug, Args)]
pub struct GainArgs {
    /// Gain K (2 x 3) as JSON: [[..],[..]] or {"K": [[..],[..]]}; `der
    /// validate` also runs K_i when the file has it (`der design --integral --out`).
    #[arg(long, value_name = "FILE", conflicts_with = "k")]
    pub gain: Option<PathBuf>,
    /// Gain K inline: "k11,k12,k13;k21,k22,k23".
    #[arg(long, allow_hyphen_values = true)]
    pub k: Option<String>,
}

impl GainArgs {
    fn read(&self) -> Result<Option<Gain>, CliError> {
        match (&self.gain, &self.k) {
            (Some(p), _) => Ok(Some(read_gain_file(p)?)),
            (None, Some(k)) => Ok(Some(parse_gain_inline(k)?)),
            (None, None) => Ok(None),
        }
    }

    /// K and, from a file of an integral-action design, K_i.
    fn read_with_integral(&self) -> Result<Option<(Gain, Option<IntegralGain>)>, CliError> {
        match (&self.gain, &self.k) {
            (Some(p), _) => Ok(Some(read_gains_file(p)?)),
            (None, Some(k)) => Ok(Some((parse_gain_inline(k)?, None))),
            (None, None) => Ok(None),
        }
    }
}

/// `der validate`.
#[derive(Debug, Args)]
pub struct ValidateArgs {
    /// The gain (required).
    #[command(flatten)]
    pub gain: GainArgs,
    /// Scenario: startup (from zero current), step (set-point step at 0.1 s
    /// to 20 A, 5 A), or all.
    #[arg(long, default_value = "all")]
    pub scenario: String,
    /// Plant model.
    #[arg(long, value_enum, default_value_t = PlantArg::Lumped)]
    pub plant: PlantArg,
    /// Duration of each scenario (s) [default: startup 0.3, step 0.5].
    #[arg(long)]
    pub duration: Option<f64>,
    /// Skip the P/Q tracking study.
    #[arg(long)]
    pub no_pq: bool,
    /// Data set (CSV) for the data-only remainder test.
    #[arg(long, value_name = "FILE")]
    pub data: Option<PathBuf>,
    /// DD = SCALE * I_2 of the remainder test's DR = E DD (units of X1).
    #[arg(long, default_value_t = 1.0)]
    pub dd: f64,
    /// Measurement noise on the feedback: `none`, `gaussian:SIGMA`, `uniform:PERCENT`.
    #[arg(long, value_parser = parse_noise)]
    pub noise: Option<(NoiseKind, f64)>,
    /// Output directory (report.md, figures, trajectories).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

/// `der compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The gain (optional: without it only vector control runs).
    #[command(flatten)]
    pub gain: GainArgs,
    /// Vector-control bandwidth wc (rad/s); repeatable [default: 3.6 (the
    /// paper's 1.1 s) and 2 pi x 50, 100, 200].
    #[arg(
        long = "bandwidth",
        value_name = "RAD_PER_S",
        allow_negative_numbers = true
    )]
    pub bandwidths: Vec<f64>,
    /// Scenario: step or startup.
    #[arg(long, default_value = "step")]
    pub scenario: String,
    /// Plant model.
    #[arg(long, value_enum, default_value_t = PlantArg::Lumped)]
    pub plant: PlantArg,
    /// Duration (s); long enough for the slowest tuning.
    #[arg(long, default_value_t = 2.5)]
    pub duration: f64,
    /// Bandwidth (rad/s) of the vector-control inner loop of the P/Q
    /// comparison; 0 skips it.
    #[arg(long, default_value_t = 2.0 * std::f64::consts::PI * 100.0)]
    pub pq_bandwidth: f64,
    /// Output directory.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

fn positive(arg: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(arg_err(
            arg,
            format!("`{v}` must be a finite positive number"),
        ))
    }
}

/// Run `der validate`.
pub fn validate(cli: &Cli, a: &ValidateArgs) -> Result<Outcome, CliError> {
    let mut cfg = load_config(&cli.config)?;
    if let Some((kind, v)) = a.noise {
        apply_noise(&mut cfg, kind, v);
    }
    cfg.validate()?;
    let (k, k_i) = a.gain.read_with_integral()?.ok_or_else(|| {
        arg_err(
            "--gain",
            "validate needs a gain: --gain FILE or --k \"...\"",
        )
    })?;
    if let Some(d) = a.duration {
        positive("--duration", d)?;
    }
    let dd_scale = positive("--dd", a.dd)?;
    let scs =
        scenarios(&a.scenario, a.plant.into(), a.duration).map_err(|m| arg_err("--scenario", m))?;
    let data = match &a.data {
        Some(p) => Some(DesignData::from_data_set(&read_data_set(p)?, &cfg.plant)),
        None => None,
    };
    let opts = ValidateOptions {
        scenarios: scs,
        pq: !a.no_pq,
        data,
        dd_scale,
        summary: true,
        integral: k_i,
    };
    let s = run_validate(&cfg, &k, &opts, &a.out)?;
    Ok(Outcome::of_run(s.text, s.diverged))
}

/// Run `der compare`.
pub fn compare(cli: &Cli, a: &CompareArgs) -> Result<Outcome, CliError> {
    let cfg = load_config(&cli.config)?;
    let k = a.gain.read()?;
    let bandwidths = if a.bandwidths.is_empty() {
        standard_bandwidths()
    } else {
        a.bandwidths
            .iter()
            .map(|&w| positive("--bandwidth", w))
            .collect::<Result<_, _>>()?
    };
    let duration = positive("--duration", a.duration)?;
    let mut scs = scenarios(&a.scenario, a.plant.into(), Some(duration))
        .map_err(|m| arg_err("--scenario", m))?;
    if scs.len() != 1 {
        return Err(arg_err(
            "--scenario",
            "compare runs one scenario: step or startup",
        ));
    }
    let sc = scs.remove(0);
    let pq = if a.pq_bandwidth == 0.0 {
        None
    } else {
        Some(positive("--pq-bandwidth", a.pq_bandwidth)?)
    };
    let s = run_compare(&cfg, k.as_ref(), &bandwidths, &sc, pq, &a.out)?;
    Ok(Outcome::of_run(s.text, s.diverged))
}

//! The `der` command line: parsed arguments ([`Cli`]) are turned into a
//! validated [`Config`] plus the command's own settings, then run.

pub mod adapt;
pub mod design;
pub mod microgrid;
pub mod report;
pub mod validate;
pub mod values;

pub use values::{BridgeArg, ConverterArg, DerivativeArg, ExcitationArg, PlantArg};

use crate::data::csv::{read_data_set, trajectory_csv, write_data_set, DataError};
use crate::data::experiment::{run_experiment, ExperimentError};
use crate::equilibrium::{self, Equilibrium, EquilibriumError};
use crate::files::{write_atomic, FileError};
use crate::params::{Config, ConfigError, EventSpec, NoiseKind, PlantParam};
use crate::plant::{INPUTS, STATES};
use crate::sim::{
    simulate, Gain, IntegralGain, PlantKind, Scenario, SimError, SimStatus, StateFeedback,
};
use clap::{Args, Parser, Subcommand};
use std::path::{Path, PathBuf};

/// Exit codes of `der` (as `lmi`'s where they mean the same).
pub mod exit {
    /// Success.
    pub const SUCCESS: i32 = 0;
    /// Bad input: arguments, configuration, data or gain files, a set-point
    /// without an equilibrium, a spec with errors.
    pub const BAD_INPUT: i32 = 2;
    /// The design's LMI is infeasible (no K).
    pub const INFEASIBLE: i32 = 3;
    /// A K that is not certified (the check or the remainder bound failed).
    pub const NOT_CERTIFIED: i32 = 4;
    /// A run that diverged, or a solve, simulation or report that failed.
    pub const FAILED: i32 = 5;
}

/// The exit codes as `der --help` lists them.
pub const EXIT_CODES_HELP: &str = "Exit codes:
  0  success
  2  bad input (arguments, configuration, data or gain file, set-point, spec)
  3  infeasible: the design found no K
  4  not certified: a K that is conditional, falsified or failed its check
     (the levels: der design --help)
  5  a run that diverged, or a solve, simulation or report that failed

User guide: the book in docs/ (`mdbook build docs`), chapter \"The DER application\"
(certificate levels, configuration reference, studies, the report).";

/// Grid-connected DER: equilibria, data experiments and simulations.
#[derive(Debug, Parser)]
#[command(name = "der", version, about, after_help = EXIT_CODES_HELP)]
pub struct Cli {
    /// Configuration file (TOML; `der params` prints the defaults).
    #[arg(long, global = true, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print the configuration as TOML: the commented defaults, or the
    /// resolved `--config` file.
    Params,
    /// Print the equilibrium (xe, ue) for current or power references.
    Equilibrium(EquilibriumArgs),
    /// Run the data experiment and write the data set CSV.
    Collect(CollectArgs),
    /// Simulate an open- or closed-loop scenario and write the trajectory CSV.
    Simulate(SimulateArgs),
    /// Validate a data set CSV (own or user data) and print its summary.
    Inspect(InspectArgs),
    /// Validate a gain K in closed loop (metrics, P/Q tracking, figures, report.md).
    Validate(validate::ValidateArgs),
    /// Compare K with dq vector control at several tunings (table, figures, report.md).
    Compare(validate::CompareArgs),
    /// Design K from a data set with program (20) (and check what it certifies).
    Design(design::DesignArgs),
    /// Run collect, design, validation, comparison and the noise study; write DIR/report.md.
    Report(report::ReportArgs),
    /// The main job on built-in defaults: `der report --out out/demo`.
    Demo(report::ReportArgs),
    /// Three-bus microgrid scenario (Section 4.5): report.md with figures,
    /// trajectory CSV and summary; K designed from data unless --k is given.
    Microgrid(microgrid::MicrogridArgs),
    /// Online re-design when the grid changes: fixed K vs K re-designed from
    /// a fresh data window (report.md with table and figures).
    Adapt(adapt::AdaptArgs),
}

/// `der inspect`.
#[derive(Debug, Args)]
#[command(after_help = design::COLUMNS_HELP)]
pub struct InspectArgs {
    /// The data set file: der's CSV, or the user's own CSV, `.npy` or
    /// `.mat` read through --columns / a [columns] config section.
    pub file: PathBuf,
    /// Column map of the user's own file: KEY=NAME or KEY=NAME:SCALE,
    /// comma-separated (repeatable); e.g. `t=time:1e-3,i_od=Id,i_oq=Iq`.
    #[arg(long, value_name = "KEY=NAME[:SCALE],...")]
    pub columns: Vec<String>,
}

/// `der equilibrium`.
#[derive(Debug, Args)]
pub struct EquilibriumArgs {
    /// d-axis current reference (A) [default: config setpoint.i_d].
    #[arg(long, requires = "iq", conflicts_with_all = ["p", "q"], allow_negative_numbers = true)]
    pub id: Option<f64>,
    /// q-axis current reference (A).
    #[arg(long, requires = "id", allow_negative_numbers = true)]
    pub iq: Option<f64>,
    /// Active power reference at the PCC (W).
    #[arg(long, requires = "q", conflicts_with_all = ["id", "iq"], allow_negative_numbers = true)]
    pub p: Option<f64>,
    /// Reactive power reference at the PCC (VAR).
    #[arg(long, requires = "p", allow_negative_numbers = true)]
    pub q: Option<f64>,
    /// Print JSON with keys `xe` and `ue`.
    #[arg(long)]
    pub json: bool,
}

/// `der collect`.
#[derive(Debug, Args)]
pub struct CollectArgs {
    /// Number of data samples T [default: config experiment.samples].
    #[arg(long)]
    pub samples: Option<usize>,
    /// Seed of excitation and noise [default: config experiment.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Measurement noise: `none`, `gaussian:SIGMA` or `uniform:PERCENT_OF_RMS`.
    #[arg(long, value_parser = parse_noise)]
    pub noise: Option<(NoiseKind, f64)>,
    /// Derivative estimator: central, savitzky_golay or exact.
    #[arg(long, value_enum)]
    pub derivative: Option<DerivativeArg>,
    /// Excitation: multilevel or multisine.
    #[arg(long, value_enum)]
    pub excitation: Option<ExcitationArg>,
    /// Plant to collect from.
    #[arg(long, value_enum, default_value_t = PlantArg::Lumped)]
    pub plant: PlantArg,
    /// Output data set (CSV).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// `der simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Plant model.
    #[arg(long, value_enum, default_value_t = PlantArg::Lumped)]
    pub plant: PlantArg,
    /// Duration (s) [default: config simulation.duration].
    #[arg(long)]
    pub duration: Option<f64>,
    /// Gain K (2 x 3) as JSON: [[..],[..]] or {"K": [[..],[..]]}; closed loop
    /// u = ue + K (x - xe). Without --gain/--k: open loop, u = ue.
    #[arg(long, value_name = "FILE", conflicts_with = "k")]
    pub gain: Option<PathBuf>,
    /// Gain K inline: "k11,k12,k13;k21,k22,k23".
    #[arg(long, allow_hyphen_values = true)]
    pub k: Option<String>,
    /// Initial state "i_od,i_oq,delta" [default: the equilibrium]; the
    /// filtered plant starts with this output current and angle, its PCC
    /// voltage and converter current at their steady-state values.
    #[arg(long, allow_hyphen_values = true)]
    pub x0: Option<String>,
    /// Set-point step "T:ID:IQ" (s, A, A); repeatable.
    #[arg(long = "step", value_name = "T:ID:IQ", allow_hyphen_values = true)]
    pub steps: Vec<String>,
    /// Parameter change "T:NAME:VALUE" (NAME = r, l, vg, omega_g); repeatable.
    #[arg(
        long = "param",
        value_name = "T:NAME:VALUE",
        allow_hyphen_values = true
    )]
    pub params: Vec<String>,
    /// Measurement noise: `none`, `gaussian:SIGMA` or `uniform:PERCENT_OF_RMS`.
    #[arg(long, value_parser = parse_noise)]
    pub noise: Option<(NoiseKind, f64)>,
    /// Noise seed [default: config experiment.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output trajectory (CSV).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// A failed command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad configuration.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// No equilibrium.
    #[error(transparent)]
    Equilibrium(#[from] EquilibriumError),
    /// Experiment failure.
    #[error(transparent)]
    Experiment(#[from] ExperimentError),
    /// Simulation failure.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// Data file failure.
    #[error(transparent)]
    Data(#[from] DataError),
    /// An output file could not be written.
    #[error(transparent)]
    File(#[from] FileError),
    /// A report could not be produced.
    #[error("{0}")]
    Report(String),
    /// The design failed (bad spec, data or solver error).
    #[error(transparent)]
    Design(#[from] crate::design::DesignError),
    /// A study (validate, compare) failed.
    #[error(transparent)]
    Study(#[from] crate::studies::StudyError),
    /// A bad argument value.
    #[error("{arg}: {message}")]
    Arg {
        /// The argument.
        arg: String,
        /// What is wrong.
        message: String,
    },
}

/// What a command prints and its exit code.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outcome {
    /// Text for standard output.
    pub stdout: String,
    /// Warnings for standard error (the command still succeeded).
    pub warnings: Vec<String>,
    /// Process exit code (see [`exit`]).
    pub exit_code: i32,
}

impl Outcome {
    /// A run's outcome: success, or [`exit::FAILED`] when it diverged.
    pub fn of_run(stdout: String, diverged: bool) -> Self {
        Outcome {
            stdout,
            exit_code: if diverged {
                exit::FAILED
            } else {
                exit::SUCCESS
            },
            ..Default::default()
        }
    }
}

impl CliError {
    /// The process exit code for this error (see [`exit`]).
    pub fn exit_code(&self) -> i32 {
        use crate::data::experiment::ExperimentError as X;
        use crate::design::DesignError as D;
        use crate::studies::StudyError as S;
        use lmi_dsl::program::ProgramError as P;
        let design = |e: &D| match e {
            D::Program(P::Solve(_)) => exit::FAILED,
            _ => exit::BAD_INPUT,
        };
        let sim = |e: &SimError| match e {
            SimError::Config(_) | SimError::Equilibrium { .. } => exit::BAD_INPUT,
        };
        let experiment = |e: &X| match e {
            X::Diverged { .. } => exit::FAILED,
            _ => exit::BAD_INPUT,
        };
        match self {
            CliError::Config(_)
            | CliError::Equilibrium(_)
            | CliError::Data(_)
            | CliError::File(_)
            | CliError::Arg { .. } => exit::BAD_INPUT,
            CliError::Experiment(e) => experiment(e),
            CliError::Sim(e) => sim(e),
            CliError::Design(e) => design(e),
            CliError::Report(_) => exit::FAILED,
            CliError::Study(e) => match e {
                S::Config(_) | S::Equilibrium(_) | S::Scenario(_) | S::Setting { .. } => {
                    exit::BAD_INPUT
                }
                S::Sim(e) => sim(e),
                S::Experiment(e) => experiment(e),
                S::Design(e) => design(e),
                _ => exit::FAILED,
            },
        }
    }
}

pub(crate) fn arg_err(arg: &str, message: impl Into<String>) -> CliError {
    CliError::Arg {
        arg: arg.to_string(),
        message: message.into(),
    }
}

pub(crate) fn parse_noise(s: &str) -> Result<(NoiseKind, f64), String> {
    let (kind, value) = match s.split_once(':') {
        Some((k, v)) => (k, Some(v)),
        None => (s, None),
    };
    let num = |v: Option<&str>| -> Result<f64, String> {
        let v = v.ok_or_else(|| format!("`{kind}` needs a value, e.g. `{kind}:1.0`"))?;
        let x: f64 = v.parse().map_err(|_| format!("`{v}` is not a number"))?;
        if x.is_finite() && x >= 0.0 {
            Ok(x)
        } else {
            Err(format!("`{v}` must be a finite non-negative number"))
        }
    };
    match kind {
        "none" => Ok((NoiseKind::None, 0.0)),
        "gaussian" => Ok((NoiseKind::Gaussian, num(value)?)),
        "uniform" => Ok((NoiseKind::Uniform, num(value)?)),
        other => Err(format!(
            "unknown noise `{other}` (expected none, gaussian:SIGMA or uniform:PERCENT)"
        )),
    }
}

fn parse_numbers(arg: &str, s: &str, sep: char, n: usize) -> Result<Vec<f64>, CliError> {
    let parts: Vec<&str> = s.split(sep).map(str::trim).collect();
    if parts.len() != n {
        return Err(arg_err(
            arg,
            format!("`{s}` needs {n} values separated by `{sep}`"),
        ));
    }
    parts
        .iter()
        .map(|p| match p.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(arg_err(
                arg,
                format!("`{p}` in `{s}` is not a finite number"),
            )),
        })
        .collect()
}

/// Parse "k11,k12,k13;k21,k22,k23".
pub fn parse_gain_inline(s: &str) -> Result<Gain, CliError> {
    let rows: Vec<&str> = s.split(';').collect();
    if rows.len() != 2 {
        return Err(arg_err(
            "--k",
            format!("`{s}` needs 2 rows separated by `;`"),
        ));
    }
    let mut k = [[0.0; 3]; 2];
    for (i, r) in rows.iter().enumerate() {
        let v = parse_numbers("--k", r, ',', 3)?;
        k[i].copy_from_slice(&v);
    }
    Ok(k)
}

/// The gain file: `[[..3], [..3]]` or an object with key `K` or `k` (and
/// `K_i` for an integral-action design, as `der design --integral --out` writes).
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum GainFile {
    Rows(Vec<Vec<f64>>),
    Upper {
        #[serde(rename = "K")]
        k: Vec<Vec<f64>>,
    },
    Lower {
        k: Vec<Vec<f64>>,
    },
}

/// The `K_i` entry of a gain file, when it has one.
#[derive(serde::Deserialize)]
struct IntegralEntry {
    #[serde(rename = "K_i")]
    k_i: Option<Vec<Vec<f64>>>,
}

/// Read a gain file that may carry K_i (commands that run integral action).
pub fn read_gains_file(path: &Path) -> Result<(Gain, Option<IntegralGain>), CliError> {
    let k = read_k(path)?;
    let name = path.display().to_string();
    let text =
        crate::files::read_input(path).map_err(|e| arg_err("--gain", format!("{name}: {e}")))?;
    let k_i = match serde_json::from_str::<IntegralEntry>(&text) {
        Ok(IntegralEntry { k_i: Some(rows) }) => {
            if rows.len() != 2 || rows.iter().any(|r| r.len() != 2) {
                return Err(arg_err(
                    "--gain",
                    format!("{name}: K_i must be 2 x 2, [[ki11, ki12], [ki21, ki22]]"),
                ));
            }
            Some([[rows[0][0], rows[0][1]], [rows[1][0], rows[1][1]]])
        }
        Ok(IntegralEntry { k_i: None }) | Err(_) => None,
    };
    Ok((k, k_i))
}

/// Read a gain file for a command that runs u = ue + K x~ only: a file with
/// K_i is refused (its integral action would be dropped).
pub fn read_gain_file(path: &Path) -> Result<Gain, CliError> {
    match read_gains_file(path)? {
        (k, None) => Ok(k),
        (_, Some(_)) => Err(arg_err(
            "--gain",
            format!(
                "{}: the file carries K_i (an integral-action design); this command runs \
                 u = ue + K (x - xe) only and would drop it: use `der validate --gain` or \
                 `der microgrid --gain`, which run K with K_i",
                path.display()
            ),
        )),
    }
}

/// K of a gain file: JSON [[..3],[..3]] or an object with key `K` or `k`.
fn read_k(path: &Path) -> Result<Gain, CliError> {
    let name = path.display().to_string();
    let text =
        crate::files::read_input(path).map_err(|e| arg_err("--gain", format!("{name}: {e}")))?;
    if let Err(e) = serde_json::from_str::<serde_json::Value>(&text) {
        return Err(arg_err("--gain", format!("{name}: {e}")));
    }
    let rows = match serde_json::from_str::<GainFile>(&text) {
        Ok(GainFile::Rows(k) | GainFile::Upper { k } | GainFile::Lower { k }) => k,
        Err(_) => {
            return Err(arg_err(
                "--gain",
                format!(
                "{name}: K must be a 2 x 3 array of numbers, [[k11, k12, k13], [k21, k22, k23]], \
                     or an object with that array under the key `K`"
            ),
            ))
        }
    };
    if rows.len() != 2 || rows.iter().any(|r| r.len() != 3) {
        return Err(arg_err(
            "--gain",
            format!("{name}: K must be 2 x 3 (m x n)"),
        ));
    }
    Ok([
        [rows[0][0], rows[0][1], rows[0][2]],
        [rows[1][0], rows[1][1], rows[1][2]],
    ])
}

pub(crate) fn load_config(path: &Option<PathBuf>) -> Result<Config, ConfigError> {
    match path {
        Some(p) => Config::from_file(p),
        None => Ok(Config::default()),
    }
}

fn fmt_vec(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.6}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Human-readable equilibrium.
pub fn describe_equilibrium(eq: &Equilibrium) -> String {
    let mut s = String::new();
    for (sig, v) in STATES.iter().zip(&eq.xe) {
        s.push_str(&format!("xe.{:<8} = {:>12.6} {}\n", sig.name, v, sig.unit));
    }
    for (sig, v) in INPUTS.iter().zip(&eq.ue) {
        s.push_str(&format!("ue.{:<8} = {:>12.6} {}\n", sig.name, v, sig.unit));
    }
    let p = eq.power();
    s.push_str(&format!(
        "P at PCC    = {:>12.3} W\nQ at PCC    = {:>12.3} VAR\n",
        p.p, p.q
    ));
    s
}

/// Warnings when the equilibrium input of a set-point lies outside the
/// configured input limits (the plant cannot be held there).
fn input_warnings(cfg: &Config, eq: &Equilibrium) -> Vec<String> {
    cfg.limits
        .violations(&eq.ue)
        .into_iter()
        .map(|v| {
            format!("the equilibrium input {v}: the set-point cannot be held within the limits")
        })
        .collect()
}

/// Run a parsed command.
pub fn run(cli: &Cli) -> Result<Outcome, CliError> {
    let ok = |stdout: String| Outcome {
        stdout,
        exit_code: 0,
        ..Default::default()
    };
    match &cli.command {
        Command::Params => match &cli.config {
            None => Ok(ok(crate::params::DEFAULT_TOML.to_string())),
            Some(_) => Ok(ok(load_config(&cli.config)?.to_toml())),
        },
        Command::Equilibrium(a) => {
            let cfg = load_config(&cli.config)?;
            let eq = match (a.id, a.iq, a.p, a.q) {
                (Some(id), Some(iq), _, _) => equilibrium::from_currents(&cfg.plant, id, iq)?,
                (_, _, Some(p), Some(q)) => equilibrium::from_power(&cfg.plant, p, q)?,
                _ => equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)?,
            };
            let stdout = if a.json {
                let text = serde_json::to_string_pretty(&eq)
                    .map_err(|e| arg_err("--json", e.to_string()))?;
                text + "\n"
            } else {
                describe_equilibrium(&eq)
            };
            Ok(Outcome {
                stdout,
                warnings: input_warnings(&cfg, &eq),
                ..Default::default()
            })
        }
        Command::Collect(a) => collect(cli, a),
        Command::Simulate(a) => run_simulate(cli, a),
        Command::Validate(a) => validate::validate(cli, a),
        Command::Compare(a) => validate::compare(cli, a),
        Command::Microgrid(a) => microgrid::run_command(cli, a),
        Command::Adapt(a) => run_adapt(cli, a),
        Command::Design(a) => run_design(cli, a),
        Command::Report(a) => run_report(cli, a, None),
        Command::Demo(a) => run_report(cli, a, Some("out/demo")),
        Command::Inspect(a) => {
            let cfg = load_config(&cli.config)?;
            let (data, notes) = read_user_data(&cfg, &a.file, &a.columns)?;
            let mut s = format!(
                "{}: {} samples, valid\n",
                a.file.display(),
                data.samples.len()
            );
            for n in &notes {
                s.push_str(&format!("{n}\n"));
            }
            for (k, v) in &data.meta {
                s.push_str(&format!("{k} = {v}\n"));
            }
            s.push_str(&describe_equilibrium(&data.equilibrium));
            s.push_str(&column_table(&data));
            s.push_str(&describe_information(&data));
            s.push_str(&match crate::design::certify::data_form_of(&data) {
                Ok(Some(crate::design::prior_bound::DataForm::Integral { tau, h })) => format!(
                    "form: integral data (slots of {tau} s, raw samples every {h} s): a remainder bound can be derived from the priors\n"
                ),
                Ok(Some(crate::design::prior_bound::DataForm::Exact)) => "form: exact derivatives (simulation only): a remainder bound can be derived from the priors\n".to_string(),
                Ok(None) => "form: derivative estimates with no derived error bound: a design on them is at most conditional\n".to_string(),
                Err(e) => format!("form: {e}\n"),
            });
            Ok(ok(s))
        }
    }
}

fn collect(cli: &Cli, a: &CollectArgs) -> Result<Outcome, CliError> {
    let mut cfg = load_config(&cli.config)?;
    if let Some(t) = a.samples {
        let min = crate::signals::MIN_SAMPLES;
        let max = crate::params::MAX_SAMPLES;
        if !(min..=max).contains(&t) {
            return Err(arg_err(
                "--samples",
                format!("{t}: must be between {min} (n + m) and {max}"),
            ));
        }
        cfg.experiment.samples = t;
    }
    if let Some(s) = a.seed {
        cfg.experiment.seed = s;
    }
    if let Some((kind, v)) = a.noise {
        apply_noise(&mut cfg, kind, v);
    }
    if let Some(d) = a.derivative {
        cfg.experiment.derivative = d.into();
    }
    if let Some(e) = a.excitation {
        cfg.experiment.excitation = e.into();
    }
    cfg.validate()?;
    let out = run_experiment(&cfg, a.plant.into())?;
    write_data_set(&a.out, &out.data)?;
    let mut s = format!(
        "wrote {} samples to {} (h = {} s, stride {}, derivative {}, noise {})\n",
        out.data.samples.len(),
        a.out.display(),
        cfg.experiment.h,
        cfg.experiment.stride,
        cfg.experiment.derivative,
        out.data
            .meta
            .iter()
            .find(|(k, _)| k == "noise")
            .map_or("none", |(_, v)| v.as_str())
    );
    s.push_str(&describe_equilibrium(&out.data.equilibrium));
    s.push_str(&format!(
        "max |delta - xe3| = {:.6} rad\n",
        out.max_delta_deviation
    ));
    s.push_str(&column_table(&out.data));
    Ok(Outcome {
        stdout: s,
        warnings: input_warnings(&cfg, &out.data.equilibrium),
        ..Default::default()
    })
}

/// Rank of [X0; U0] and, when the data are too short or uninformative, why.
pub fn describe_information(data: &crate::data::DataSet) -> String {
    let m = data.design_matrices();
    match crate::design::remainder::projected_gram(&m.x1, &m.x0, &m.u0) {
        Ok((_, rank)) => {
            let mut s = format!(
                "rank [X0; U0] = {rank} of n + m = {} needed, T = {}\n",
                crate::design::certify::NEEDED_RANK,
                data.samples.len()
            );
            if let Some(p) =
                crate::design::certify::data_problem(data.samples.len(), rank, &m.x0, &m.u0)
            {
                s.push_str(&format!(
                    "NOT informative: {p}; no design on these data is certified\n"
                ));
            }
            s
        }
        Err(e) => format!("{e}\n"),
    }
}

/// The min / max table of a data set's columns.
pub fn column_table(data: &crate::data::DataSet) -> String {
    let mut s = format!("{:<22} {:>16} {:>16}\n", "column", "min", "max");
    for (name, lo, hi) in data.column_ranges() {
        s.push_str(&format!("{name:<22} {lo:>16.6} {hi:>16.6}\n"));
    }
    s
}

pub(crate) fn apply_noise(cfg: &mut Config, kind: NoiseKind, v: f64) {
    cfg.noise.kind = kind;
    match kind {
        NoiseKind::Gaussian => cfg.noise.sigma = v,
        NoiseKind::Uniform => cfg.noise.percent_rms = v,
        NoiseKind::None => {}
    }
}

fn parse_event(arg: &str, s: &str) -> Result<EventSpec, CliError> {
    let parts: Vec<&str> = s.split(':').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(arg_err(
            arg,
            format!("`{s}` needs three fields separated by `:`"),
        ));
    }
    let num = |p: &str| match p.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(arg_err(
            arg,
            format!("`{p}` in `{s}` is not a finite number"),
        )),
    };
    let t = num(parts[0])?;
    if arg == "--step" {
        Ok(EventSpec::SetPoint {
            t,
            i_d: num(parts[1])?,
            i_q: num(parts[2])?,
        })
    } else {
        let name: PlantParam = parts[1].parse().map_err(|e: String| arg_err(arg, e))?;
        Ok(EventSpec::Parameter {
            t,
            name,
            value: num(parts[2])?,
        })
    }
}

fn run_simulate(cli: &Cli, a: &SimulateArgs) -> Result<Outcome, CliError> {
    let mut cfg = load_config(&cli.config)?;
    if let Some(d) = a.duration {
        cfg.simulation.duration = d;
    }
    for s in &a.steps {
        cfg.simulation.events.push(parse_event("--step", s)?);
    }
    for s in &a.params {
        cfg.simulation.events.push(parse_event("--param", s)?);
    }
    if let Some((kind, v)) = a.noise {
        apply_noise(&mut cfg, kind, v);
    }
    cfg.validate()?;
    let gain = match (&a.gain, &a.k) {
        (Some(p), _) => Some(read_gain_file(p)?),
        (None, Some(k)) => Some(parse_gain_inline(k)?),
        (None, None) => None,
    };
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)?;
    let x0 = match &a.x0 {
        Some(s) => {
            let v = parse_numbers("--x0", s, ',', 3)?;
            [v[0], v[1], v[2]]
        }
        None => eq.xe,
    };
    let scenario = Scenario {
        seed: a.seed.unwrap_or(cfg.experiment.seed),
        config: cfg,
        plant: a.plant.into(),
        x0,
        noise_rms: eq.xe.map(f64::abs),
    };
    let mut controller = StateFeedback {
        nominal: scenario.config.plant,
        target: eq,
        gain,
    };
    let traj = simulate(&scenario, &mut controller)?;
    write_atomic(&a.out, trajectory_csv(&traj, &scenario, &controller.gain))?;
    let last = traj.records.last();
    let mut s = format!(
        "{} loop, {} plant: {} ({} records written to {})\n",
        if controller.gain.is_some() {
            "closed"
        } else {
            "open"
        },
        PlantKind::from(a.plant),
        traj.status,
        traj.records.len(),
        a.out.display()
    );
    if let Some(r) = last {
        s.push_str(&format!(
            "final t = {:.6} s: x = [{}], u = [{}], P = {:.3} W, Q = {:.3} VAR\n",
            r.t,
            fmt_vec(&r.x),
            fmt_vec(&r.u),
            r.power.p,
            r.power.q
        ));
    }
    s.push_str(&format!(
        "saturated controller samples: {} of {}\n",
        traj.saturated_samples, traj.controller_samples
    ));
    let mut warnings = input_warnings(&scenario.config, &eq);
    if traj.controller_samples > 0 && traj.saturated_samples == traj.controller_samples {
        let note = format!(
            "the input was saturated in all {} controller samples: the run completed, but \
             the controller never acted within the [limits]",
            traj.controller_samples
        );
        s.push_str(&format!("note: {note}\n"));
        warnings.push(note);
    }
    let exit_code = if matches!(traj.status, SimStatus::Diverged { .. }) {
        exit::FAILED
    } else {
        exit::SUCCESS
    };
    Ok(Outcome {
        stdout: s,
        exit_code,
        warnings,
    })
}

/// The data set of a file: der's own CSV format, or, with a column map
/// (`--columns`, the config's `[columns]`) or a `.npy`/`.mat` file, the
/// user's own columns ([`crate::data::columns`]); with what the reader did.
pub fn read_user_data(
    cfg: &Config,
    path: &Path,
    columns: &[String],
) -> Result<(crate::data::DataSet, Vec<String>), CliError> {
    use crate::data::columns::{read_mapped, ColumnMap};
    let map = ColumnMap::from_config(&cfg.columns)
        .map_err(|m| arg_err("--config", m))?
        .overlay(ColumnMap::from_flags(columns).map_err(|m| arg_err("--columns", m))?);
    let binary = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("npy") || e.eq_ignore_ascii_case("mat"));
    if map.is_empty() && !binary {
        return Ok((read_data_set(path)?, Vec::new()));
    }
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q).ok();
    let m = read_mapped(path, &map, eq)?;
    Ok((m.data, m.notes))
}

fn run_design(cli: &Cli, a: &design::DesignArgs) -> Result<Outcome, CliError> {
    let cfg = load_config(&cli.config)?;
    let options = a
        .options(&cfg.plant)
        .map_err(|e| arg_err("der design", e))?;
    let (set, notes) = read_user_data(&cfg, &a.data, &a.columns)?;
    let form = crate::design::certify::data_form_of(&set)
        .map_err(|e| arg_err("--data", format!("{}: {e}", a.data.display())))?;
    let data = crate::data::experiment::DesignData::from_data_set(&set, &cfg.plant);
    let cert = crate::design::certify::certify(
        &data,
        &crate::design::certify::CertifyOptions {
            design: options,
            bound: a.bound(),
            form,
            prior: cfg.prior,
            truth_known: false,
            margin: !a.no_margin,
        },
    )?;
    let o = &cert.outcome;
    if let Some(path) = &a.out {
        if let Some(k) = o.k {
            let json = serde_json::json!({
                "K": k,
                "K_i": o.k_i,
                "certified": cert.level == crate::design::certify::Level::Certified,
                "level": cert.level,
            });
            write_atomic(path, format!("{json}\n"))?;
        }
    }
    let stdout = if a.json {
        let mut j = crate::design::to_json(o, &data);
        if let Some(obj) = j.as_object_mut() {
            obj.insert(
                "certified".into(),
                serde_json::json!(cert.level == crate::design::certify::Level::Certified),
            );
            obj.insert("level".into(), serde_json::json!(cert.level));
            if !notes.is_empty() {
                obj.insert("data_notes".into(), serde_json::json!(notes));
            }
            obj.insert(
                "certificate".into(),
                serde_json::json!({
                    "level": cert.level,
                    "reasons": cert.reasons,
                    "bound": cert.bound,
                    "required": cert.required,
                    "data_lower_bound": cert.data_lower_bound,
                    "margin": cert.margin,
                    "samples": cert.samples,
                    "rank": cert.rank,
                    "data_problem": cert.data_problem,
                }),
            );
        }
        format!("{j}\n")
    } else {
        let data_notes: String = notes.iter().map(|n| format!("data: {n}\n")).collect();
        format!(
            "{data_notes}{}{}",
            crate::report::format::design(o),
            cert.describe()
        )
    };
    Ok(Outcome {
        stdout,
        exit_code: cert.level.exit_code(),
        ..Default::default()
    })
}

fn run_report(
    cli: &Cli,
    a: &report::ReportArgs,
    default_out: Option<&str>,
) -> Result<Outcome, CliError> {
    let cfg = load_config(&cli.config)?;
    let settings = a.settings(&cfg).map_err(|e| arg_err("der report", e))?;
    let out = match (&a.out, default_out) {
        (Some(p), _) => p.clone(),
        (None, Some(d)) => PathBuf::from(d),
        (None, None) => return Err(arg_err("--out", "der report needs --out DIR")),
    };
    let bar = report::progress_bar();
    let r = crate::studies::run_report(&cfg, &settings, &out, &bar)?;
    // A written report is the command's success, whatever it found (an
    // uncertified K or a diverging run is a finding, stated in the report).
    let _ = (r.diverged, &r.design);
    Ok(Outcome {
        stdout: r.text,
        exit_code: 0,
        ..Default::default()
    })
}

fn run_adapt(cli: &Cli, a: &adapt::AdaptArgs) -> Result<Outcome, CliError> {
    let cfg = load_config(&cli.config)?;
    let settings = crate::studies::adapt::AdaptSettings {
        t_change: a.t_change,
        delay: a.delay,
        ..Default::default()
    };
    let changes = if a.changes.is_empty() {
        crate::studies::adapt::default_changes()
    } else {
        a.changes.clone()
    };
    let mut w = crate::report::ReportWriter::new(&a.out, "Online re-design when the grid changes")
        .map_err(|e| arg_err("--out", e.to_string()))?;
    let (mut text, runs) = crate::studies::adapt::run_and_write(&cfg, &changes, &settings, &mut w)
        .map_err(|e| match e {
            crate::studies::adapt::AdaptError::Settings(m) => arg_err("der adapt", m),
            other => CliError::Report(other.to_string()),
        })?;
    let (path, _) = w.finish().map_err(|e| CliError::Report(e.to_string()))?;
    text.push_str(&format!("report: {}\n", path.display()));
    // A diverging fixed-K run is a finding of the study; exit code 5 says the
    // run with the re-design diverged.
    let diverged = runs.iter().any(|r| r.reports[1].diverged());
    Ok(Outcome::of_run(text, diverged))
}

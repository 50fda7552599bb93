//! `lmi`: solve and check LMI problems.
//!
//! Exit codes: 0 solved and certified, 2 bad input, 3 infeasible, 4 solved
//! (or infeasibility claimed) but not certified, 5 other solver failure,
//! 6 unbounded; see `lmi_dsl::report::exit_code` and `EXIT_CODES_HELP`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Args, Parser, Subcommand};
use lmi_dsl::pipeline::solve_checked;
use lmi_dsl::report::{self, EXIT_BAD_INPUT};
use lmi_dsl::solve::{KktMethod, MergeMethod, SolverSettings};
use lmi_dsl::{check::CheckTolerances, sdpa, sdplib};

// Printing that survives a closed pipe: the library's macros.
use lmi_dsl::{errln, out, outln};

#[derive(Parser)]
#[command(
    name = "lmi",
    version,
    about = "Linear matrix inequalities: compile to Clarabel, solve, check, verify",
    long_about = "Linear matrix inequalities: compile to Clarabel, solve, check the answer, and verify it with rigorous floating-point bounds (VSDP's methods). Verification is on by default; `--verify check` (solve, sdpa, sdpa-table) skips its perturbed re-solves, `--verify none` skips it altogether (nothing is then reported verified). The user guide is the book in docs/ (`mdbook build docs`, then open docs/book/index.html): the language reference, how the passes work, a cookbook of worked specs.",
    after_help = report::EXIT_CODES_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// The DSL subcommands (`check`, `solve`, `expand`, `export`) join this enum with the
// front end; they reuse `SolverArgs`, `report::summary` / `report::to_json` and
// `report::exit_code`.
#[derive(Subcommand)]
enum Command {
    /// Parse and elaborate a spec (and bind it, when data are given); print
    /// the diagnostics. Exit 0 when it is well formed, 2 otherwise.
    Check {
        file: PathBuf,
        #[command(flatten)]
        inputs: InputArgs,
    },
    /// Solve a spec: bind its data, compile, solve, check the answer.
    Solve {
        file: PathBuf,
        #[command(flatten)]
        inputs: InputArgs,
        /// Print one JSON object instead of the summary.
        #[arg(long)]
        json: bool,
        /// Also write the result as one self-contained HTML page (status and
        /// level, checks with margins, variables, outputs, attempts, timings,
        /// the spec) to this file.
        #[arg(long, value_name = "OUT")]
        html: Option<PathBuf>,
        /// Solve the full program: no data reduction of a T x n variable
        /// seen only through data (see lmi_dsl::passes::reduce).
        #[arg(long)]
        no_reduce: bool,
        #[command(flatten)]
        solver: SolverArgs,
    },
    /// Print the canonical program (after all passes) in the DSL's syntax.
    Expand {
        file: PathBuf,
        /// Margin of strict inequalities (`A < 0` means `A <= -eps I`).
        #[arg(long, default_value_t = 1e-6)]
        eps: f64,
    },
    /// Write a spec, its data bound, for another solver: `--sdpa OUT` (SDPA
    /// sparse format, readable by `lmi sdpa`, SDPA, CSDP, MOSEK, SCS;
    /// `maximize f` is written as `minimize -f`) and/or `--cbf OUT` (Conic
    /// Benchmark Format, with second-order and exponential cones; MOSEK).
    Export {
        file: PathBuf,
        #[command(flatten)]
        inputs: InputArgs,
        /// Write the SDPA sparse format (`.dat-s`) to this file.
        #[arg(long, value_name = "OUT")]
        sdpa: Option<PathBuf>,
        /// Write the Conic Benchmark Format (`.cbf`) to this file.
        #[arg(long, value_name = "OUT")]
        cbf: Option<PathBuf>,
    },
    /// Solve an SDPA sparse file (`.dat-s`); the objective is SDPA's primal c'x.
    Sdpa {
        file: PathBuf,
        /// Print one JSON object instead of the summary.
        #[arg(long)]
        json: bool,
        /// Do not solve: write the problem as Clarabel receives it, with the
        /// settings, in the JSON of Clarabel's `write_to_file` (read by
        /// `clarabel.load_from_file`; see bench/README.md).
        #[arg(long, value_name = "OUT")]
        clarabel_json: Option<PathBuf>,
        #[command(flatten)]
        solver: SolverArgs,
    },
    /// Solve every problem of an SDPLIB folder listed in its README and print the
    /// conformance table (exit 0 even if some disagree; see the table).
    SdpaTable {
        dir: PathBuf,
        /// Only these problems (comma-separated names).
        #[arg(long, value_delimiter = ',')]
        only: Vec<String>,
        /// Relative error accepted as agreement.
        #[arg(long, default_value_t = 1e-6)]
        tol_rel: f64,
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        solver: SolverArgs,
    },
}

/// Data and parameters of a spec.
#[derive(Args, Clone)]
struct InputArgs {
    /// `NAME=PATH` (CSV / whitespace text, a JSON matrix, a NumPy `.npy`
    /// array, or variable NAME of a MATLAB `.mat`), `NAME=FILE.mat:VAR`, or
    /// `PATH.json` / `PATH.mat` (every matrix of the file, by name; MAT-files
    /// level 5, as `save -v7` writes; v7.3/HDF5 is not read); repeatable.
    #[arg(long = "data", value_name = "NAME=PATH")]
    data: Vec<String>,
    /// `NAME=VALUE` overriding a `param`; repeatable.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    param: Vec<String>,
    /// Margin of strict inequalities (`A < 0` means `A <= -eps I`).
    #[arg(long, default_value_t = 1e-6)]
    eps: f64,
}

impl InputArgs {
    fn inputs(&self) -> Result<lmi_dsl::cli_frontend::Inputs, String> {
        if !(self.eps.is_finite() && self.eps > 0.0) {
            return Err(format!(
                "--eps: expected a positive number, found {}",
                self.eps
            ));
        }
        Ok(lmi_dsl::cli_frontend::Inputs {
            data: self.data.clone(),
            params: self.param.clone(),
            eps: self.eps,
            no_reduce: false,
        })
    }
}

/// Solver settings reachable from the command line.
#[derive(Args, Clone)]
struct SolverArgs {
    /// Print clarabel's iteration log (to stdout).
    #[arg(long)]
    verbose: bool,
    #[arg(long, default_value_t = 200)]
    max_iter: u32,
    /// Seconds per solver attempt.
    #[arg(long)]
    time_limit: Option<f64>,
    #[arg(long, default_value_t = 1e-8)]
    tol_gap_abs: f64,
    #[arg(long, default_value_t = 1e-8)]
    tol_gap_rel: f64,
    #[arg(long, default_value_t = 1e-8)]
    tol_feas: f64,
    /// Disable clarabel's chordal decomposition.
    #[arg(long)]
    no_chordal: bool,
    /// Clique merge method: clique_graph, parent_child or none.
    #[arg(long, default_value = "clique_graph")]
    merge_method: String,
    #[arg(long)]
    no_equilibrate: bool,
    /// KKT factorisation: qdldl (simplicial, 1 thread), faer (supernodal,
    /// all cores) or auto (Clarabel's choice by the flops per nonzero of L).
    #[arg(long, default_value = "auto")]
    kkt: String,
    /// Do not retry with other settings when the check fails.
    #[arg(long)]
    no_retry: bool,
    /// Relative tolerance of the primal check.
    #[arg(long, default_value_t = CheckTolerances::default().primal)]
    check_tol_primal: f64,
    /// Relative tolerance of the dual and gap checks.
    #[arg(long, default_value_t = CheckTolerances::default().dual)]
    check_tol_dual: f64,
    /// Rigorous verification after the check: `full` (default; may re-solve
    /// a perturbed problem when the answer sits on the boundary), `check`
    /// (rigorous bounds of the answer at hand only, no re-solve) or `none`
    /// (no verification: nothing is reported verified).
    #[arg(long, value_name = "LEVEL", default_value = "full")]
    verify: String,
}

impl SolverArgs {
    fn settings(&self) -> Result<(SolverSettings, CheckTolerances), String> {
        let merge_method = MergeMethod::parse(&self.merge_method).ok_or_else(|| {
            format!(
                "--merge-method: expected clique_graph, parent_child or none, found `{}`",
                self.merge_method
            )
        })?;
        let kkt = KktMethod::parse(&self.kkt)
            .ok_or_else(|| format!("--kkt: expected qdldl, faer or auto, found `{}`", self.kkt))?;
        for (name, v) in [
            ("--tol-gap-abs", self.tol_gap_abs),
            ("--tol-gap-rel", self.tol_gap_rel),
            ("--tol-feas", self.tol_feas),
            ("--check-tol-primal", self.check_tol_primal),
            ("--check-tol-dual", self.check_tol_dual),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name}: expected a positive number, found {v}"));
            }
        }
        let time_limit = match self.time_limit {
            Some(t) if t.is_nan() || t <= 0.0 => {
                return Err(format!(
                    "--time-limit: expected a positive number, found {t}"
                ))
            }
            Some(t) => t,
            None => f64::INFINITY,
        };
        let s = SolverSettings {
            verbose: self.verbose,
            max_iter: self.max_iter,
            time_limit,
            tol_gap_abs: self.tol_gap_abs,
            tol_gap_rel: self.tol_gap_rel,
            tol_feas: self.tol_feas,
            equilibrate: !self.no_equilibrate,
            chordal_decomposition: !self.no_chordal,
            merge_method,
            presolve: true,
            kkt,
        };
        let verify = lmi_dsl::verify::VerifyLevel::parse(&self.verify).ok_or_else(|| {
            format!(
                "--verify: expected none, check or full, found `{}`",
                self.verify
            )
        })?;
        let t = CheckTolerances {
            verify,
            primal: self.check_tol_primal,
            dual: self.check_tol_dual,
            gap: self.check_tol_dual,
            ..CheckTolerances::default()
        };
        Ok((s, t))
    }
}

fn code(c: i32) -> ExitCode {
    ExitCode::from(c.clamp(0, 255) as u8)
}

fn run_sdpa(
    file: &std::path::Path,
    json: bool,
    clarabel_json: Option<&std::path::Path>,
    solver: &SolverArgs,
) -> i32 {
    let (settings, tol) = match solver.settings() {
        Ok(s) => s,
        Err(e) => {
            errln!("error: {e}");
            return EXIT_BAD_INPUT;
        }
    };
    let t0 = Instant::now();
    let problem = match sdpa::read_file(file) {
        Ok(p) => p,
        Err(e) => {
            errln!("error: {e}");
            return EXIT_BAD_INPUT;
        }
    };
    let read = t0.elapsed().as_secs_f64();
    if let Some(path) = clarabel_json {
        let written = lmi_dsl::compile::compile(&problem)
            .map_err(|e| e.to_string())
            .and_then(|c| lmi_dsl::solve::write_clarabel_json(&c, &settings, path));
        return match written {
            Ok(()) => 0,
            Err(e) => {
                errln!("error: {e}");
                EXIT_BAD_INPUT
            }
        };
    }
    let out = match solve_checked(&problem, &problem, &settings, &tol, !solver.no_retry) {
        Ok(o) => o,
        Err(e) => {
            errln!("error: {e}");
            return EXIT_BAD_INPUT;
        }
    };
    let extra = [("read", read)];
    if json {
        outln!("{}", report::to_json(&problem, &out, &extra));
    } else {
        out!("{}", report::summary(&problem, &out, &extra));
    }
    report::exit_code(&out)
}

fn run_table(
    dir: &std::path::Path,
    only: &[String],
    tol_rel: f64,
    json: bool,
    solver: &SolverArgs,
) -> i32 {
    let (settings, check_tol) = match solver.settings() {
        Ok(s) => s,
        Err(e) => {
            errln!("error: {e}");
            return EXIT_BAD_INPUT;
        }
    };
    let published = match sdplib::published_values(dir) {
        Ok(p) => p,
        Err(e) => {
            errln!("error: {e}");
            return EXIT_BAD_INPUT;
        }
    };
    for name in only {
        if !published.iter().any(|(n, _)| n == name) {
            errln!(
                "error: --only: `{name}` is not in {}/README.md",
                dir.display()
            );
            return EXIT_BAD_INPUT;
        }
    }
    let mut rows = Vec::new();
    for (name, value) in &published {
        if !only.is_empty() && !only.contains(name) {
            continue;
        }
        let row = sdplib::run_one_with(
            dir,
            name,
            value,
            &settings,
            &check_tol,
            tol_rel,
            !solver.no_retry,
        );
        if !json {
            errln!("{name}: {} {:.2}s", row.status, row.seconds);
        }
        rows.push(row);
    }
    if json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&rows).unwrap_or_default()
        );
    } else {
        out!("{}", sdplib::format_table(&rows));
        let agree = rows.iter().filter(|r| r.agrees).count();
        outln!(
            "{agree} of {} agree with the published result (rel. tol {tol_rel:e})",
            rows.len()
        );
        println!("\nverified enclosures of the optimal value:");
        print!("{}", sdplib::format_verify_table(&rows));
        let both = rows.iter().filter(|r| r.width.is_some()).count();
        let contain = rows
            .iter()
            .filter(|r| r.contains_published == Some(true))
            .count();
        println!(
            "{} of {} verified; {both} with both ends verified, {contain} of them containing the published optimum",
            rows.iter().filter(|r| r.verified).count(),
            rows.len()
        );
    }
    0
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let c = match &cli.command {
        Command::Check { file, inputs } => match inputs.inputs() {
            Ok(i) => lmi_dsl::cli_frontend::run_check(file, &i),
            Err(e) => {
                errln!("error: {e}");
                EXIT_BAD_INPUT
            }
        },
        Command::Solve {
            file,
            inputs,
            json,
            html,
            no_reduce,
            solver,
        } => match (inputs.inputs(), solver.settings()) {
            (Ok(mut i), Ok((s, t))) => {
                i.no_reduce = *no_reduce;
                let out = lmi_dsl::cli_frontend::Outputs {
                    json: *json,
                    html: html.clone(),
                };
                lmi_dsl::cli_frontend::run_solve(file, &i, &out, &s, &t, !solver.no_retry)
            }
            (Err(e), _) | (_, Err(e)) => {
                errln!("error: {e}");
                EXIT_BAD_INPUT
            }
        },
        Command::Expand { file, eps } => {
            if eps.is_finite() && *eps > 0.0 {
                lmi_dsl::cli_frontend::run_expand(file, *eps)
            } else {
                errln!("error: --eps: expected a positive number, found {eps}");
                EXIT_BAD_INPUT
            }
        }
        Command::Export {
            file,
            inputs,
            sdpa,
            cbf,
        } => match inputs.inputs() {
            Ok(i) => {
                let targets = lmi_dsl::cli_frontend::ExportTargets {
                    sdpa: sdpa.clone(),
                    cbf: cbf.clone(),
                };
                lmi_dsl::cli_frontend::run_export(file, &i, &targets)
            }
            Err(e) => {
                errln!("error: {e}");
                EXIT_BAD_INPUT
            }
        },
        Command::Sdpa {
            file,
            json,
            clarabel_json,
            solver,
        } => run_sdpa(file, *json, clarabel_json.as_deref(), solver),
        Command::SdpaTable {
            dir,
            only,
            tol_rel,
            json,
            solver,
        } => run_table(dir, only, *tol_rel, *json, solver),
    };
    code(c)
}

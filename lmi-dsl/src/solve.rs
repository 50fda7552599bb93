//! Run Clarabel on a [`ConicProblem`] and map its answer to the crate's own types.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus as ClStatus,
};
use serde::Serialize;

use crate::compile::ConicProblem;

/// How clarabel merges the cliques of a chordal decomposition.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum MergeMethod {
    CliqueGraph,
    ParentChild,
    None,
}

impl MergeMethod {
    fn as_clarabel(self) -> &'static str {
        match self {
            MergeMethod::CliqueGraph => "clique_graph",
            MergeMethod::ParentChild => "parent_child",
            MergeMethod::None => "none",
        }
    }

    /// Parses `clique_graph`, `parent_child` or `none`.
    pub fn parse(s: &str) -> Option<MergeMethod> {
        match s {
            "clique_graph" | "clique-graph" => Some(MergeMethod::CliqueGraph),
            "parent_child" | "parent-child" => Some(MergeMethod::ParentChild),
            "none" => Some(MergeMethod::None),
            _ => None,
        }
    }
}

/// Clarabel's sparse LDL factorisation of the KKT system (`direct_solve_method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum KktMethod {
    /// QDLDL: simplicial, one thread.
    Qdldl,
    /// faer's supernodal LDL (Clarabel's `faer-sparse` feature), on all cores.
    Faer,
    /// Clarabel's own rule: after an AMD ordering, faer when the factorisation
    /// does at least 40 flops per nonzero of L (dense fronts), QDLDL otherwise.
    Auto,
}

impl KktMethod {
    pub fn as_clarabel(self) -> &'static str {
        match self {
            KktMethod::Qdldl => "qdldl",
            KktMethod::Faer => "faer",
            KktMethod::Auto => "auto",
        }
    }

    /// Parses `qdldl`, `faer` or `auto`.
    pub fn parse(s: &str) -> Option<KktMethod> {
        match s {
            "qdldl" => Some(KktMethod::Qdldl),
            "faer" => Some(KktMethod::Faer),
            "auto" => Some(KktMethod::Auto),
            _ => None,
        }
    }
}

/// Solver settings the user can reach (everything else is clarabel's default).
///
/// The default clique merging stays Clarabel's `clique_graph`, by measurement
/// (SDPLIB subset, `lmi sdpa-table ../shared/sdplib --time-limit 60 --only
/// ...` with each merge method, 2026-12-12, load average 4-6 on 2 cores):
/// the same 20 of 36 problems agree with the published values either way, but
/// `none` is several times slower on the problems with chordal structure
/// (seconds, clique_graph vs none: control3 0.67 vs 7.8, control4 4.2 vs 38,
/// truss5 4.6 vs 18, theta1 6.9 vs 18, mcp100 1.2 vs 5.8, mcp124-2 3.0 vs 24,
/// qap6 1.7 vs 6.3) and control2/3/4 then need a second attempt.
/// The case where merging hurt, a big arrow-shaped block (program (20) in full
/// form: 2.2 s vs 75 ms at T = 200), no longer reaches Clarabel as one block:
/// [`crate::compile::arrow`] splits it at compile time into blocks of side
/// `n + 1`, which neither merge method changes (see `benches/program20.md`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SolverSettings {
    pub verbose: bool,
    pub max_iter: u32,
    /// Seconds; `f64::INFINITY` for none.
    pub time_limit: f64,
    pub tol_gap_abs: f64,
    pub tol_gap_rel: f64,
    pub tol_feas: f64,
    pub equilibrate: bool,
    pub chordal_decomposition: bool,
    pub merge_method: MergeMethod,
    pub presolve: bool,
    /// The KKT factorisation; `auto` by default (see [`KktMethod::Auto`]).
    pub kkt: KktMethod,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            verbose: false,
            max_iter: 200,
            time_limit: f64::INFINITY,
            tol_gap_abs: 1e-8,
            tol_gap_rel: 1e-8,
            tol_feas: 1e-8,
            equilibrate: true,
            chordal_decomposition: true,
            merge_method: MergeMethod::CliqueGraph,
            presolve: true,
            kkt: KktMethod::Auto,
        }
    }
}

impl SolverSettings {
    /// One-line description for reports.
    pub fn describe(&self) -> String {
        format!(
            "kkt={} chordal={} merge={} equilibrate={} max_iter={} tol_feas={:e} tol_gap_rel={:e}",
            self.kkt.as_clarabel(),
            self.chordal_decomposition,
            self.merge_method.as_clarabel(),
            self.equilibrate,
            self.max_iter,
            self.tol_feas,
            self.tol_gap_rel
        )
    }
}

/// Outcome of a solve, in the crate's terms.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub enum SolveStatus {
    Solved,
    AlmostSolved,
    PrimalInfeasible,
    AlmostPrimalInfeasible,
    /// Dual infeasible: the primal is unbounded (or infeasible too).
    DualInfeasible,
    AlmostDualInfeasible,
    MaxIterations,
    MaxTime,
    NumericalError,
    InsufficientProgress,
    /// Clarabel refused the problem or the settings, or failed internally.
    SolverError(String),
}

impl SolveStatus {
    /// Solved to full or reduced accuracy.
    pub fn has_solution(&self) -> bool {
        matches!(self, SolveStatus::Solved | SolveStatus::AlmostSolved)
    }

    pub fn is_primal_infeasible(&self) -> bool {
        matches!(
            self,
            SolveStatus::PrimalInfeasible | SolveStatus::AlmostPrimalInfeasible
        )
    }

    pub fn is_dual_infeasible(&self) -> bool {
        matches!(
            self,
            SolveStatus::DualInfeasible | SolveStatus::AlmostDualInfeasible
        )
    }

    /// snake_case name for JSON and tables.
    pub fn name(&self) -> &'static str {
        match self {
            SolveStatus::Solved => "solved",
            SolveStatus::AlmostSolved => "almost_solved",
            SolveStatus::PrimalInfeasible => "infeasible",
            SolveStatus::AlmostPrimalInfeasible => "almost_infeasible",
            SolveStatus::DualInfeasible => "unbounded",
            SolveStatus::AlmostDualInfeasible => "almost_unbounded",
            SolveStatus::MaxIterations => "max_iterations",
            SolveStatus::MaxTime => "max_time",
            SolveStatus::NumericalError => "numerical_error",
            SolveStatus::InsufficientProgress => "insufficient_progress",
            SolveStatus::SolverError(_) => "solver_error",
        }
    }

    fn from_clarabel(s: ClStatus) -> SolveStatus {
        match s {
            ClStatus::Solved => SolveStatus::Solved,
            ClStatus::AlmostSolved => SolveStatus::AlmostSolved,
            ClStatus::PrimalInfeasible => SolveStatus::PrimalInfeasible,
            ClStatus::AlmostPrimalInfeasible => SolveStatus::AlmostPrimalInfeasible,
            ClStatus::DualInfeasible => SolveStatus::DualInfeasible,
            ClStatus::AlmostDualInfeasible => SolveStatus::AlmostDualInfeasible,
            ClStatus::MaxIterations => SolveStatus::MaxIterations,
            ClStatus::MaxTime => SolveStatus::MaxTime,
            ClStatus::NumericalError => SolveStatus::NumericalError,
            ClStatus::InsufficientProgress => SolveStatus::InsufficientProgress,
            ClStatus::Unsolved => SolveStatus::SolverError("solver did not run".into()),
            ClStatus::CallbackTerminated => {
                SolveStatus::SolverError("terminated by callback".into())
            }
        }
    }
}

impl std::fmt::Display for SolveStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolveStatus::SolverError(msg) => write!(f, "solver_error: {msg}"),
            s => f.write_str(s.name()),
        }
    }
}

/// Clarabel's answer: primal `x`, slack `s`, dual `z` (for `A x + s = b`, `s in K`).
#[derive(Clone, Debug, Serialize)]
pub struct SolveResult {
    pub status: SolveStatus,
    pub x: Vec<f64>,
    pub s: Vec<f64>,
    pub z: Vec<f64>,
    /// `q'x` as clarabel minimised it.
    pub primal_cost: f64,
    /// Clarabel's dual cost `-b'z`.
    pub dual_cost: f64,
    pub iterations: u32,
    /// Clarabel's primal / dual residuals.
    pub r_prim: f64,
    pub r_dual: f64,
    /// Wall time of setup + solve, seconds.
    pub solve_seconds: f64,
    /// Clarabel's own `solve_time` (its solve call, setup excluded), seconds.
    pub clarabel_seconds: f64,
    pub settings: SolverSettings,
    /// The KKT factorisation Clarabel used (empty when setup failed).
    pub kkt: KktInfo,
}

/// Clarabel's report of its KKT factorisation.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct KktInfo {
    /// `qdldl` or `faer` (what `auto` chose).
    pub solver: String,
    pub threads: usize,
    /// Side of the KKT matrix (after presolve and chordal decomposition).
    pub dim: usize,
    /// Nonzeros of its upper triangle and of the factor L.
    pub nnz: usize,
    pub nnz_l: usize,
}

impl KktInfo {
    /// `faer (2 threads), KKT 1234, nnz 5678, nnz(L) 9012`; empty when unknown.
    pub fn describe(&self) -> String {
        if self.solver.is_empty() {
            return String::new();
        }
        format!(
            "{} ({} thread{}), KKT side {}, nnz {}, nnz(L) {}",
            self.solver,
            self.threads,
            if self.threads == 1 { "" } else { "s" },
            self.dim,
            self.nnz,
            self.nnz_l
        )
    }
}

impl SolveResult {
    fn failed(status: SolveStatus, settings: &SolverSettings, seconds: f64) -> Self {
        SolveResult {
            status,
            x: Vec::new(),
            s: Vec::new(),
            z: Vec::new(),
            primal_cost: f64::NAN,
            dual_cost: f64::NAN,
            iterations: 0,
            r_prim: f64::NAN,
            r_dual: f64::NAN,
            solve_seconds: seconds,
            clarabel_seconds: 0.0,
            settings: settings.clone(),
            kkt: KktInfo::default(),
        }
    }
}

/// Clarabel's settings for `settings` (everything else Clarabel's default).
pub fn clarabel_settings(settings: &SolverSettings) -> Result<DefaultSettings<f64>, String> {
    DefaultSettingsBuilder::default()
        .verbose(settings.verbose)
        .max_iter(settings.max_iter)
        .time_limit(settings.time_limit)
        .tol_gap_abs(settings.tol_gap_abs)
        .tol_gap_rel(settings.tol_gap_rel)
        .tol_feas(settings.tol_feas)
        .equilibrate_enable(settings.equilibrate)
        .chordal_decomposition_enable(settings.chordal_decomposition)
        .chordal_decomposition_merge_method(settings.merge_method.as_clarabel().to_string())
        .presolve_enable(settings.presolve)
        .direct_solve_method(settings.kkt.as_clarabel().to_string())
        .build()
        .map_err(|e| e.to_string())
}

/// Writes `problem` and `settings` as the JSON of Clarabel's `write_to_file`
/// (`P`, `q`, `A`, `b`, `cones`, `settings`), which Clarabel's
/// `load_from_file` (Rust, Python) reads: the problem exactly as [`solve`]
/// hands it to Clarabel, for timing another Clarabel build on it.
pub fn write_clarabel_json(
    problem: &ConicProblem,
    settings: &SolverSettings,
    path: &std::path::Path,
) -> Result<(), String> {
    let mut cl = clarabel_settings(settings)?;
    // JSON has no infinity; Clarabel's own writer stores f64::MAX instead.
    if cl.time_limit == f64::INFINITY {
        cl.time_limit = f64::MAX;
    }
    let json = serde_json::json!({
        "P": CscMatrix::<f64>::zeros((problem.n, problem.n)),
        "q": problem.q,
        "A": problem.a_csc(),
        "b": problem.b,
        "cones": problem.clarabel_cones(),
        "settings": cl,
    });
    std::fs::write(path, json.to_string()).map_err(|e| format!("{}: {e}", path.display()))
}

/// Solves `problem` with clarabel. Never panics: setup errors and internal panics of
/// the solver become [`SolveStatus::SolverError`].
pub fn solve(problem: &ConicProblem, settings: &SolverSettings) -> SolveResult {
    let start = Instant::now();
    let cl_settings = match clarabel_settings(settings) {
        Ok(s) => s,
        Err(e) => {
            return SolveResult::failed(
                SolveStatus::SolverError(format!("bad settings: {e}")),
                settings,
                0.0,
            )
        }
    };
    let p = CscMatrix::<f64>::zeros((problem.n, problem.n));
    let a = problem.a_csc();
    let cones = problem.clarabel_cones();
    let run = catch_unwind(AssertUnwindSafe(|| {
        let mut solver = DefaultSolver::new(&p, &problem.q, &a, &problem.b, &cones, cl_settings)
            .map_err(|e| format!("setup failed: {e}"))?;
        solver.solve();
        let li = &solver.info.linsolver;
        let kkt = KktInfo {
            solver: li.name.clone(),
            threads: li.threads,
            dim: solver.data.n + solver.data.m,
            nnz: li.nnzA,
            nnz_l: li.nnzL,
        };
        Ok::<_, String>((solver.solution, kkt))
    }));
    let seconds = start.elapsed().as_secs_f64();
    let (sol, kkt) = match run {
        Ok(Ok(sol_kkt)) => sol_kkt,
        Ok(Err(msg)) => {
            return SolveResult::failed(SolveStatus::SolverError(msg), settings, seconds)
        }
        Err(panic) => {
            let msg = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "unknown panic".into());
            return SolveResult::failed(
                SolveStatus::SolverError(format!("solver panicked: {msg}")),
                settings,
                seconds,
            );
        }
    };
    SolveResult {
        status: SolveStatus::from_clarabel(sol.status),
        x: sol.x,
        s: sol.s,
        z: sol.z,
        primal_cost: sol.obj_val,
        dual_cost: sol.obj_val_dual,
        iterations: sol.iterations,
        r_prim: sol.r_prim,
        r_dual: sol.r_dual,
        solve_seconds: seconds,
        clarabel_seconds: sol.solve_time,
        settings: settings.clone(),
        kkt,
    }
}

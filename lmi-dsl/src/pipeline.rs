//! compile -> solve -> check, retrying with other solver settings when the check fails.

use std::time::Instant;

use faer::Mat;
use serde::Serialize;

use crate::check::{check, CheckReport, CheckTolerances};
use crate::compile::{compile, CompileError, ConicProblem};
use crate::ir::{Objective, Problem};
use crate::solve::{solve, MergeMethod, SolveResult, SolveStatus, SolverSettings};

/// One solver run and what the check said of it.
#[derive(Clone, Debug, Serialize)]
pub struct Attempt {
    pub settings: String,
    pub status: String,
    pub iterations: u32,
    pub seconds: f64,
    pub certified: bool,
    pub failures: Vec<String>,
    /// The KKT factorisation Clarabel used ([`crate::solve::KktInfo::describe`]).
    pub kkt: String,
}

/// Wall times of the stages, seconds.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Timings {
    pub compile: f64,
    /// All attempts together.
    pub solve: f64,
    pub check: f64,
    /// The verification of the reported answer ([`crate::verify`]).
    pub verify: f64,
}

/// Size of the compiled problem.
#[derive(Clone, Debug, Serialize)]
pub struct ConicStats {
    pub unknowns: usize,
    pub rows: usize,
    pub nonzeros: usize,
    pub zero_rows: usize,
    pub nonneg_rows: usize,
    /// Side of each PSD block.
    pub psd_blocks: Vec<usize>,
}

impl ConicStats {
    fn of(c: &ConicProblem) -> Self {
        let mut s = ConicStats {
            unknowns: c.n,
            rows: c.m,
            nonzeros: c.a_triplets.len(),
            zero_rows: 0,
            nonneg_rows: 0,
            psd_blocks: Vec::new(),
        };
        for cone in &c.cones {
            match *cone {
                crate::compile::Cone::Zero(d) => s.zero_rows += d,
                crate::compile::Cone::Nonneg(d) => s.nonneg_rows += d,
                crate::compile::Cone::PsdTriangle(n) => s.psd_blocks.push(n),
            }
        }
        s
    }
}

/// The outcome of [`solve_checked`].
#[derive(Clone, Debug)]
pub struct Outcome {
    pub conic: ConicProblem,
    pub stats: ConicStats,
    /// The attempt whose result is reported (first certified one, else the first
    /// with a solution, else the first).
    pub result: SolveResult,
    pub report: CheckReport,
    pub attempts: Vec<Attempt>,
    pub timings: Timings,
    /// Rigorous verification of the reported answer ([`crate::verify::verify`]).
    pub verification: crate::verify::VerifyReport,
}

impl Outcome {
    pub fn status(&self) -> &SolveStatus {
        &self.result.status
    }

    /// The user's objective at the solution (`None` for feasibility or no solution).
    pub fn objective(&self, problem: &Problem) -> Option<f64> {
        if matches!(problem.objective, Objective::Feasibility) || !self.result.status.has_solution()
        {
            return None;
        }
        Some(self.conic.user_objective(&self.result.x))
    }

    /// Value of every variable (name, matrix), if there is a solution.
    pub fn variable_values(&self, problem: &Problem) -> Vec<(String, Mat<f64>)> {
        if !self.result.status.has_solution() {
            return Vec::new();
        }
        problem
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.value(&self.result.x)))
            .collect()
    }

    /// Every output evaluated at the solution (an error string where evaluation fails).
    pub fn output_values(&self, problem: &Problem) -> Vec<(String, Result<Mat<f64>, String>)> {
        if !self.result.status.has_solution() {
            return Vec::new();
        }
        problem
            .outputs
            .iter()
            .map(|o| {
                (
                    o.name.clone(),
                    o.expr.eval(&self.result.x).map_err(|e| e.to_string()),
                )
            })
            .collect()
    }
}

/// The settings tried after `first`, in order: chordal decomposition off; another
/// merge method; no equilibration.
pub fn fallback_settings(first: &SolverSettings) -> Vec<SolverSettings> {
    let mut out = Vec::new();
    if first.chordal_decomposition {
        out.push(SolverSettings {
            chordal_decomposition: false,
            ..first.clone()
        });
        let other = if first.merge_method == MergeMethod::CliqueGraph {
            MergeMethod::ParentChild
        } else {
            MergeMethod::CliqueGraph
        };
        out.push(SolverSettings {
            merge_method: other,
            ..first.clone()
        });
    } else {
        out.push(SolverSettings {
            chordal_decomposition: true,
            ..first.clone()
        });
    }
    out.push(SolverSettings {
        equilibrate: !first.equilibrate,
        ..first.clone()
    });
    out
}

/// Compiles `canonical`, solves it, checks the answer against `source` (the user's
/// constraints; its unknowns must be a prefix of `canonical`'s), and on a failed
/// check retries (unless `retry` is false; no retry after the time limit is hit):
/// first the same settings on the problem equilibrated by
/// [`crate::scaling::equilibrate`] (badly scaled data: the DER programs in
/// units times 1e-6), then each of [`fallback_settings`].
pub fn solve_checked(
    source: &Problem,
    canonical: &Problem,
    settings: &SolverSettings,
    tol: &CheckTolerances,
    retry: bool,
) -> Result<Outcome, CompileError> {
    let t0 = Instant::now();
    let conic = compile(canonical)?;
    // The solver is not called on an empty problem (it cannot take one).
    if conic.n == 0 {
        return Err(CompileError::Empty("no unknowns"));
    }
    if conic.m == 0 {
        return Err(CompileError::Empty("no constraints"));
    }
    let mut timings = Timings {
        compile: t0.elapsed().as_secs_f64(),
        ..Timings::default()
    };
    // (settings, whether to solve the equilibrated problem): the first
    // retry is the same settings on the problem of `scaling::equilibrate`.
    let mut candidates = vec![(settings.clone(), false)];
    if retry {
        if settings.equilibrate {
            candidates.push((settings.clone(), true));
        }
        candidates.extend(fallback_settings(settings).into_iter().map(|s| (s, false)));
    }
    let mut attempts = Vec::new();
    let mut runs: Vec<(SolveResult, CheckReport)> = Vec::new();
    let mut equilibrated = None;
    for (s, prescale) in candidates {
        let res = if prescale {
            let (scaled, scaling) =
                equilibrated.get_or_insert_with(|| crate::scaling::equilibrate(&conic));
            let mut res = solve(scaled, &s);
            scaling.unscale(&mut res);
            res
        } else {
            solve(&conic, &s)
        };
        timings.solve += res.solve_seconds;
        let t1 = Instant::now();
        let rep = check(source, &conic, &res, tol);
        timings.check += t1.elapsed().as_secs_f64();
        attempts.push(Attempt {
            settings: if prescale {
                format!("{} prescale=equilibrated", s.describe())
            } else {
                s.describe()
            },
            status: res.status.to_string(),
            iterations: res.iterations,
            seconds: res.solve_seconds,
            certified: rep.certified,
            failures: rep.failures.clone(),
            kkt: res.kkt.describe(),
        });
        // Another attempt would hit the same wall-clock limit again.
        let done = rep.certified || res.status == SolveStatus::MaxTime;
        runs.push((res, rep));
        if done {
            break;
        }
    }
    let pick = runs
        .iter()
        .position(|(_, r)| r.certified)
        .or_else(|| runs.iter().position(|(s, _)| s.status.has_solution()))
        .unwrap_or(0);
    let (result, report) = runs.swap_remove(pick);
    let verification = if conic.tail_cones.is_empty() {
        crate::verify::verify_with(
            source,
            canonical,
            &conic,
            &result,
            report.certified,
            tol.verify,
        )
    } else {
        // The rigorous verification covers semidefinite, nonnegative and
        // zero cones only.
        crate::verify::VerifyReport {
            verified: false,
            feasibility_verified: false,
            constraints: Vec::new(),
            enclosure: None,
            infeasibility: None,
            nearby: None,
            level: tol.verify,
            failures: vec![
                "second-order and exponential cones are not covered by the rigorous verification (the check covers them)".into(),
            ],
            seconds: 0.0,
            data: crate::verify::DATA_NOTE,
        }
    };
    timings.verify = verification.seconds;
    Ok(Outcome {
        stats: ConicStats::of(&conic),
        conic,
        result,
        report,
        attempts,
        timings,
        verification,
    })
}

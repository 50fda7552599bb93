//! The a-posteriori check: the solver's answer re-evaluated with faer.
//!
//! * Primal, on the *source* constraints (before passes): for `M(x) <= -m I` the
//!   largest eigenvalue of `M(x)` must satisfy `lambda_max <= -m + tol`; for
//!   `M(x) >= m I`, `lambda_min >= m - tol`; for `M(x) = 0`, `max |M_ij| <= tol`;
//!   elementwise `.<=` / `.>=` likewise on the extreme entry. Here
//!   `tol = primal_tol * (1 + max_ij |M(x)_ij|)`.
//! * Dual (problems with an objective), on the compiled problem
//!   `min q'x s.t. A x + s = b, s in K` whose dual is `max -b'z s.t. A'z + q = 0, z in K*`:
//!   the residual `||A'z + q||_inf <= dual_tol (1 + ||q||_inf)`; every dual block in
//!   its cone (`lambda_min(smat z_k) >= -dual_tol (1 + ||z_k||_inf)` for a PSD block,
//!   `min z_k >= -...` for a nonnegative one) — the blocks are those of the original
//!   LMIs, as clarabel completes the dual of a chordal decomposition; and the gap
//!   `|q'x + b'z| <= gap_tol (1 + |q'x| + |b'z|)`.
//! * Infeasibility certificates: primal infeasible needs `z in K*`, `b'z < 0`,
//!   `||A'z||_inf <= infeas_tol |b'z|`; dual infeasible (unbounded) needs `q'x < 0`
//!   and `-A x in K` up to `infeas_tol |q'x|`.
//!
//! * Second-order and exponential cones ([`crate::ir::ConeConstraint`]) have
//!   their own residuals ([`tail_membership`]): primal `t - ||v||` and
//!   `z - y exp(x / y)`, dual `t - ||v||` (self-dual) and `e w + u exp(v / u)`
//!   (`u < 0`), each against the same relative tolerances; they take part in
//!   the infeasibility certificates too.
//!
//! A result is *certified* only if every applicable check passes.

use faer::{Mat, Side};
use serde::Serialize;

use crate::compile::svec::smat;
use crate::compile::{dot, Cone, ConicProblem};
use crate::ir::{ConeKind, ConstraintKind, Problem, Span};
use crate::solve::{SolveResult, SolveStatus};

/// Tolerances of the check (all relative, see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CheckTolerances {
    pub primal: f64,
    pub dual: f64,
    pub gap: f64,
    pub infeasibility: f64,
    /// How much rigorous verification follows the check ([`crate::verify`]).
    pub verify: VerifyLevel,
}

impl Default for CheckTolerances {
    fn default() -> Self {
        CheckTolerances {
            primal: 1e-7,
            dual: 1e-6,
            gap: 1e-6,
            infeasibility: 1e-6,
            verify: VerifyLevel::Full,
        }
    }
}

/// How much verification to do (`lmi --verify`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum VerifyLevel {
    /// No verification (nothing is claimed verified).
    None,
    /// Rigorous checks of the answer at hand, no perturbed re-solve.
    Check,
    /// Everything, with the perturbed re-solves when needed.
    #[default]
    Full,
}

impl VerifyLevel {
    /// `none`, `check` or `full`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "none" => Some(VerifyLevel::None),
            "check" => Some(VerifyLevel::Check),
            "full" => Some(VerifyLevel::Full),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            VerifyLevel::None => "none",
            VerifyLevel::Check => "check",
            VerifyLevel::Full => "full",
        }
    }
}

/// The check of one source constraint at the solution.
#[derive(Clone, Debug, Serialize)]
pub struct ConstraintCheck {
    pub index: usize,
    pub text: String,
    pub span: Option<Span>,
    pub kind: &'static str,
    /// What `value` is: `max eigenvalue`, `min eigenvalue`, `max |residual|`, ...
    pub measure: &'static str,
    pub value: f64,
    /// Required margin `m` (0 for non-strict constraints and equalities).
    pub margin: f64,
    /// How far inside the required set the point is (negative: violated by that much).
    pub slack: f64,
    pub tolerance: f64,
    pub passed: bool,
}

/// The check of one dual block.
#[derive(Clone, Debug, Serialize)]
pub struct DualBlockCheck {
    /// Source constraint, when the block belongs to exactly one.
    pub constraint: Option<usize>,
    pub cone: Cone,
    /// Smallest eigenvalue (PSD) or smallest entry (nonnegative).
    pub min_value: f64,
    pub tolerance: f64,
    pub passed: bool,
}

/// The dual check of one second-order or exponential cone.
#[derive(Clone, Debug, Serialize)]
pub struct TailConeCheck {
    /// Index into `Problem::cones`.
    pub cone: usize,
    pub kind: ConeKind,
    pub min_value: f64,
    pub tolerance: f64,
    pub passed: bool,
}

/// Membership value of `v` in a second-order or exponential cone (`dual`:
/// in its dual cone); `>= 0` means inside. Second-order (self-dual):
/// `v_0 - ||v_1..||`. Exponential, `(x, y, z)`: `z - y exp(x / y)` for
/// `y > 0`, `min(-x, z)` for `y = 0`, `y` for `y < 0`. Its dual,
/// `(u, v, w)`: `e w + u exp(v / u)` for `u < 0`, `min(v, w)` for `u = 0`,
/// `-u` for `u > 0`.
pub fn tail_membership(kind: ConeKind, v: &[f64], dual: bool) -> f64 {
    match kind {
        ConeKind::SecondOrder => {
            let t = v.first().copied().unwrap_or(0.0);
            let n = v.iter().skip(1).map(|a| a * a).sum::<f64>().sqrt();
            t - n
        }
        ConeKind::Exp => {
            let (a, b, c) = (v[0], v[1], v[2]);
            if !dual {
                if b > 0.0 {
                    c - b * (a / b).exp()
                } else if b == 0.0 {
                    (-a).min(c)
                } else {
                    b
                }
            } else if a < 0.0 {
                std::f64::consts::E * c + a * (b / a).exp()
            } else if a == 0.0 {
                b.min(c)
            } else {
                -a
            }
        }
    }
}

/// Dual feasibility and duality gap.
#[derive(Clone, Debug, Serialize)]
pub struct DualCheck {
    pub residual: f64,
    pub residual_tolerance: f64,
    pub residual_passed: bool,
    pub blocks: Vec<DualBlockCheck>,
    /// The second-order and exponential cones.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub tail_cones: Vec<TailConeCheck>,
    /// `q'x` and `-b'z` (clarabel's minimisation form).
    pub primal_cost: f64,
    pub dual_cost: f64,
    pub gap: f64,
    pub gap_tolerance: f64,
    pub gap_passed: bool,
    pub passed: bool,
}

/// Check of an infeasibility (or unboundedness) certificate.
#[derive(Clone, Debug, Serialize)]
pub struct InfeasibilityCheck {
    /// `primal_infeasible` or `dual_infeasible`.
    pub claim: &'static str,
    /// `-b'z` (primal) or `-q'x` (dual): must be positive.
    pub certificate_value: f64,
    /// Normalised residual `||A'z|| / |b'z|` or worst normalised cone violation of `-Ax`.
    pub residual: f64,
    /// Worst normalised cone violation.
    pub cone_violation: f64,
    pub tolerance: f64,
    /// Primal infeasibility: the certificate proves that no feasible `x`
    /// has `||x||_inf` below `|b'z| / ||A'z||_1` (for feasible `x`,
    /// `b'z = z'Ax + z's >= -||A'z||_1 ||x||_inf`). A small bound means a
    /// weak certificate: the problem may be feasible with large unknowns.
    pub no_feasible_point_below: Option<f64>,
    pub passed: bool,
}

/// Everything the check found.
#[derive(Clone, Debug, Serialize)]
pub struct CheckReport {
    pub constraints: Vec<ConstraintCheck>,
    pub dual: Option<DualCheck>,
    pub infeasibility: Option<InfeasibilityCheck>,
    pub certified: bool,
    /// One line per failed check.
    pub failures: Vec<String>,
    /// Findings that do not decide certification (e.g. whether a bound
    /// uncertainty lies in its declared set, see [`crate::bound_check`]).
    pub notes: Vec<String>,
    pub tolerances: CheckTolerances,
}

/// Eigenvalues (ascending) of the symmetric part of `m`; `None` if they cannot be computed.
pub fn sym_eigenvalues(m: &Mat<f64>) -> Option<Vec<f64>> {
    let n = m.nrows();
    if n == 0 {
        return Some(Vec::new());
    }
    let s = Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]));
    if (0..n).any(|j| (0..n).any(|i| !s[(i, j)].is_finite())) {
        return None;
    }
    s.self_adjoint_eigenvalues(Side::Lower).ok()
}

fn max_abs(m: &Mat<f64>) -> f64 {
    let mut v: f64 = 0.0;
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            v = v.max(m[(i, j)].abs());
        }
    }
    v
}

fn inf_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// Checks every constraint of `source` at the point `x` (unknowns beyond `x` count as 0).
pub fn check_primal(source: &Problem, x: &[f64], tol: &CheckTolerances) -> Vec<ConstraintCheck> {
    source
        .constraints
        .iter()
        .enumerate()
        .map(|(index, c)| {
            let psd = matches!(c.kind, ConstraintKind::PsdLe | ConstraintKind::PsdGe);
            if psd && c.expr.rows() >= crate::compile::arrow::MIN_SIDE {
                if let Some(chk) = check_arrow(index, c, x, tol) {
                    return chk;
                }
            }
            let v = c.expr.eval(x);
            let scale = max_abs(&v);
            let tolerance = tol.primal * (1.0 + scale);
            let entries = || {
                (0..v.ncols()).flat_map({
                    let v = &v;
                    move |j| (0..v.nrows()).map(move |i| v[(i, j)])
                })
            };
            let (measure, value, slack) = match c.kind {
                ConstraintKind::Eq => {
                    let r = scale;
                    ("max |residual|", r, -r)
                }
                ConstraintKind::ElemLe => {
                    let hi = entries().fold(f64::NEG_INFINITY, f64::max);
                    ("max entry", hi, -hi - c.margin)
                }
                ConstraintKind::ElemGe => {
                    let lo = entries().fold(f64::INFINITY, f64::min);
                    ("min entry", lo, lo - c.margin)
                }
                ConstraintKind::PsdLe | ConstraintKind::PsdGe => {
                    let le = c.kind == ConstraintKind::PsdLe;
                    match sym_eigenvalues(&v) {
                        Some(ev) if le => {
                            let hi = ev.last().copied().unwrap_or(f64::NEG_INFINITY);
                            ("max eigenvalue", hi, -hi - c.margin)
                        }
                        Some(ev) => {
                            let lo = ev.first().copied().unwrap_or(f64::INFINITY);
                            ("min eigenvalue", lo, lo - c.margin)
                        }
                        None => ("eigenvalues (failed)", f64::NAN, f64::NAN),
                    }
                }
            };
            // An empty constraint (0 x 0 or all entries absent) has infinite slack.
            let slack = if slack.is_infinite() && slack > 0.0 {
                f64::MAX
            } else {
                slack
            };
            ConstraintCheck::of(index, c, measure, value, slack, tolerance)
        })
        .chain(source.cones.iter().enumerate().map(|(k, c)| {
            let v: Vec<f64> = c.args.iter().map(|e| e.eval(x)).collect();
            let scale = inf_norm(&v);
            let tolerance = tol.primal * (1.0 + scale);
            let slack = tail_membership(c.kind, &v, false);
            ConstraintCheck {
                index: source.constraints.len() + k,
                text: c.origin.text.clone(),
                span: c.origin.span,
                kind: c.kind.label(),
                measure: "cone slack",
                value: slack,
                margin: 0.0,
                slack,
                tolerance,
                passed: slack >= -tolerance,
            }
        }))
        .collect()
}

impl ConstraintCheck {
    /// The check of constraint `index` with its measure, value, slack and
    /// tolerance (passed when the slack is at least `-tolerance`, never for NaN).
    fn of(
        index: usize,
        c: &crate::ir::Constraint,
        measure: &'static str,
        value: f64,
        slack: f64,
        tolerance: f64,
    ) -> Self {
        ConstraintCheck {
            index,
            text: c.origin.text.clone(),
            span: c.origin.span,
            kind: c.kind.label(),
            measure,
            value,
            margin: if c.kind == ConstraintKind::Eq {
                0.0
            } else {
                c.margin
            },
            slack,
            tolerance,
            passed: slack >= -tolerance,
        }
    }
}

/// The check of a big arrow-shaped LMI through
/// [`crate::compile::arrow::arrow_eigen_range`] (no dense matrix of its side).
fn check_arrow(
    index: usize,
    c: &crate::ir::Constraint,
    x: &[f64],
    tol: &CheckTolerances,
) -> Option<ConstraintCheck> {
    let (lo, hi, scale) = crate::compile::arrow::arrow_eigen_range(&c.expr, x, 2000)?;
    let tolerance = tol.primal * (1.0 + scale);
    let (measure, value, slack) = if c.kind == ConstraintKind::PsdLe {
        ("max eigenvalue", hi, -hi - c.margin)
    } else {
        ("min eigenvalue", lo, lo - c.margin)
    };
    Some(ConstraintCheck::of(
        index, c, measure, value, slack, tolerance,
    ))
}

/// Smallest "membership value" of `v` in `cone` (>= 0 means inside): the least
/// eigenvalue of `smat(v)`, the least entry, or `-max |v|` for the zero cone.
fn cone_membership(cone: Cone, v: &[f64]) -> f64 {
    match cone {
        Cone::Zero(_) => -inf_norm(v),
        Cone::Nonneg(_) => v.iter().copied().fold(f64::INFINITY, f64::min),
        Cone::PsdTriangle(_) => sym_eigenvalues(&smat(v))
            .and_then(|e| e.first().copied())
            .unwrap_or(f64::NAN),
    }
}

/// Dual feasibility, dual cone membership and the duality gap of a solved problem.
pub fn check_dual(conic: &ConicProblem, res: &SolveResult, tol: &CheckTolerances) -> DualCheck {
    let z = &res.z;
    let mut r = conic.at_mul(z);
    for (ri, qi) in r.iter_mut().zip(&conic.q) {
        *ri += qi;
    }
    let residual = inf_norm(&r);
    let residual_tolerance = tol.dual * (1.0 + inf_norm(&conic.q));
    let residual_passed = residual <= residual_tolerance;
    let mut blocks = Vec::new();
    for blk in &conic.layout.blocks {
        if let Cone::Zero(_) = blk.cone {
            continue; // the dual of the zero cone is free
        }
        let zk = &z[blk.first_row..blk.first_row + blk.cone.dim()];
        let min_value = cone_membership(blk.cone, zk);
        let tolerance = tol.dual * (1.0 + inf_norm(zk));
        blocks.push(DualBlockCheck {
            constraint: blk.constraint,
            cone: blk.cone,
            min_value,
            tolerance,
            passed: min_value >= -tolerance,
        });
    }
    let tail_cones: Vec<TailConeCheck> = conic
        .tail_cones
        .iter()
        .map(|t| {
            let zk = &z[t.first_row..t.first_row + t.dim];
            let min_value = tail_membership(t.kind, zk, true);
            let tolerance = tol.dual * (1.0 + inf_norm(zk));
            TailConeCheck {
                cone: t.cone,
                kind: t.kind,
                min_value,
                tolerance,
                passed: min_value >= -tolerance,
            }
        })
        .collect();
    let primal_cost = dot(&conic.q, &res.x);
    let dual_cost = -dot(&conic.b, z);
    let gap = (primal_cost - dual_cost).abs();
    let gap_tolerance = tol.gap * (1.0 + primal_cost.abs() + dual_cost.abs());
    let gap_passed = gap <= gap_tolerance;
    let passed = residual_passed
        && gap_passed
        && blocks.iter().all(|b| b.passed)
        && tail_cones.iter().all(|b| b.passed);
    DualCheck {
        residual,
        residual_tolerance,
        residual_passed,
        blocks,
        tail_cones,
        primal_cost,
        dual_cost,
        gap,
        gap_tolerance,
        gap_passed,
        passed,
    }
}

/// Checks clarabel's certificate of primal infeasibility (`z`) or unboundedness (`x`).
pub fn check_infeasibility(
    conic: &ConicProblem,
    res: &SolveResult,
    tol: &CheckTolerances,
) -> Option<InfeasibilityCheck> {
    if res.status.is_primal_infeasible() {
        let z = &res.z;
        let t = -dot(&conic.b, z);
        let atz = conic.at_mul(z);
        let residual = inf_norm(&atz) / t.abs();
        let atz_1: f64 = atz.iter().map(|v| v.abs()).sum();
        let bound = if atz_1 > 0.0 {
            t.abs() / atz_1
        } else {
            f64::INFINITY
        };
        let mut cone_violation: f64 = 0.0;
        for blk in &conic.layout.blocks {
            if let Cone::Zero(_) = blk.cone {
                continue;
            }
            let zk: Vec<f64> = z[blk.first_row..blk.first_row + blk.cone.dim()]
                .iter()
                .map(|v| v / t.abs())
                .collect();
            cone_violation = cone_violation.max(-cone_membership(blk.cone, &zk));
        }
        for tc in &conic.tail_cones {
            let zk: Vec<f64> = z[tc.first_row..tc.first_row + tc.dim]
                .iter()
                .map(|v| v / t.abs())
                .collect();
            cone_violation = cone_violation.max(-tail_membership(tc.kind, &zk, true));
        }
        let passed =
            t > 0.0 && residual <= tol.infeasibility && cone_violation <= tol.infeasibility;
        Some(InfeasibilityCheck {
            claim: "primal_infeasible",
            certificate_value: t,
            residual,
            cone_violation,
            tolerance: tol.infeasibility,
            no_feasible_point_below: Some(bound),
            passed,
        })
    } else if res.status.is_dual_infeasible() {
        let x = &res.x;
        let t = -dot(&conic.q, x);
        let ax = conic.a_mul(x);
        let mut cone_violation: f64 = 0.0;
        for blk in &conic.layout.blocks {
            let sk: Vec<f64> = ax[blk.first_row..blk.first_row + blk.cone.dim()]
                .iter()
                .map(|v| -v / t.abs())
                .collect();
            cone_violation = cone_violation.max(-cone_membership(blk.cone, &sk));
        }
        for tc in &conic.tail_cones {
            let sk: Vec<f64> = ax[tc.first_row..tc.first_row + tc.dim]
                .iter()
                .map(|v| -v / t.abs())
                .collect();
            cone_violation = cone_violation.max(-tail_membership(tc.kind, &sk, false));
        }
        let passed = t > 0.0 && cone_violation <= tol.infeasibility;
        Some(InfeasibilityCheck {
            claim: "dual_infeasible",
            certificate_value: t,
            residual: cone_violation,
            cone_violation,
            tolerance: tol.infeasibility,
            no_feasible_point_below: None,
            passed,
        })
    } else {
        None
    }
}

/// Runs every check that applies to `res`: primal checks on `source` and the dual
/// check when the status claims a solution; the certificate check when it claims
/// infeasibility. Other statuses are never certified.
pub fn check(
    source: &Problem,
    conic: &ConicProblem,
    res: &SolveResult,
    tol: &CheckTolerances,
) -> CheckReport {
    let mut failures = Vec::new();
    let mut constraints = Vec::new();
    let mut dual = None;
    let mut infeasibility = None;
    if res.status.has_solution() {
        constraints = check_primal(source, &res.x, tol);
        for c in constraints.iter().filter(|c| !c.passed) {
            failures.push(format!(
                "constraint {} `{}`: {} = {:.3e}, slack {:.3e} below -{:.1e}",
                c.index + 1,
                c.text,
                c.measure,
                c.value,
                c.slack,
                c.tolerance
            ));
        }
        if conic.has_objective {
            let d = check_dual(conic, res, tol);
            if !d.residual_passed {
                failures.push(format!(
                    "dual residual ||A'z + q|| = {:.3e} > {:.1e}",
                    d.residual, d.residual_tolerance
                ));
            }
            for b in d.blocks.iter().filter(|b| !b.passed) {
                let name = b
                    .constraint
                    .and_then(|i| source.constraints.get(i))
                    .map_or("merged rows".to_string(), |c| {
                        format!("`{}`", c.origin.text)
                    });
                failures.push(format!(
                    "dual block of {name}: min {:.3e} < -{:.1e}",
                    b.min_value, b.tolerance
                ));
            }
            for b in d.tail_cones.iter().filter(|b| !b.passed) {
                let name = source
                    .cones
                    .get(b.cone)
                    .map_or("a cone".to_string(), |c| format!("`{}`", c.origin.text));
                failures.push(format!(
                    "dual {} cone of {name}: {:.3e} < -{:.1e}",
                    b.kind.label(),
                    b.min_value,
                    b.tolerance
                ));
            }
            if !d.gap_passed {
                failures.push(format!(
                    "duality gap {:.3e} > {:.1e} (primal {:.9e}, dual {:.9e})",
                    d.gap, d.gap_tolerance, d.primal_cost, d.dual_cost
                ));
            }
            dual = Some(d);
        }
    } else if let Some(ic) = check_infeasibility(conic, res, tol) {
        if !ic.passed {
            failures.push(format!(
                "{} certificate: value {:.3e}, residual {:.3e}, cone violation {:.3e} (tolerance {:.1e})",
                ic.claim, ic.certificate_value, ic.residual, ic.cone_violation, ic.tolerance
            ));
        }
        if matches!(
            res.status,
            SolveStatus::AlmostPrimalInfeasible | SolveStatus::AlmostDualInfeasible
        ) {
            failures.push(format!(
                "solver status {}: the certificate holds only to reduced accuracy{}; infeasibility is not certified",
                res.status,
                ic.no_feasible_point_below.map_or(String::new(), |b| format!(
                    " (it shows only that no feasible point has ||x||_inf < {b:.3e})"
                ))
            ));
        }
        infeasibility = Some(ic);
    } else {
        failures.push(format!("solver status {}: nothing to certify", res.status));
    }
    CheckReport {
        certified: failures.is_empty(),
        constraints,
        dual,
        infeasibility,
        failures,
        notes: Vec::new(),
        tolerances: *tol,
    }
}

//! IR -> Clarabel's conic form
//!
//! ```text
//! minimize q'x   subject to   A x + s = b,   s in K = K_1 x ... x K_p
//! ```
//!
//! One cone per constraint (adjacent zero / nonnegative rows are merged):
//!
//! | constraint `M(x) = M0 + sum_k x_k M_k` | slack `s = b - A x`          | `A` rows           | `b`              | cone |
//! |-----------------------------------------|------------------------------|--------------------|------------------|------|
//! | `Eq`:  `M = 0`                          | `s = 0`                       | `M_k(i,j)`         | `-M0(i,j)`       | zero |
//! | `ElemLe`: `M_ij <= -m`                  | `s = -M_ij - m`               | `M_k(i,j)`         | `-M0(i,j) - m`   | nonneg |
//! | `ElemGe`: `M_ij >= m`                   | `s = M_ij - m`                | `-M_k(i,j)`        | `M0(i,j) - m`    | nonneg |
//! | `PsdLe`: `M <= -m I`                    | `s = svec(-M - m I)`          | `svec(M_k)`        | `svec(-M0 - m I)`| PSD triangle |
//! | `PsdGe`: `M >= m I`                     | `s = svec(M - m I)`           | `-svec(M_k)`       | `svec(M0 - m I)` | PSD triangle |
//!
//! An equality on a structurally symmetric square `M` uses its upper triangle only.
//! Entries that are identically zero produce no triplet (and no row, except inside
//! a PSD block, whose size is fixed, or where a margin makes `0 >= m` a real
//! requirement). A `1 x 1` LMI becomes one nonnegative row. A big
//! arrow-shaped LMI (a small head, a long tail with no tail-tail entries, as
//! program (20) in full form) is split into one small block per tail index
//! with extra unknowns after the problem's own ([`arrow`]). Maximisation is
//! `minimize -c'x`; [`ConicProblem::user_objective`] undoes the sign.
//!
//! The second-order and exponential cones of [`crate::ir::ConeConstraint`]
//! come last, one cone each ([`ConicProblem::tail_cones`]): the slack is the
//! cone's coordinates, `s = args(x)`, so `A = -coefficients`, `b = constants`.
//! They are kept out of [`Cone`] and [`Layout::blocks`] (whose consumers
//! know the semidefinite, nonnegative and zero cones only).

pub mod arrow;
pub mod svec;

use clarabel::algebra::CscMatrix;
use clarabel::solver::SupportedConeT;
use serde::Serialize;

use crate::ir::{AffineMat, ConstraintKind, LinExpr, Objective, Problem, VarKind};
use svec::{svec_index, svec_len};

/// Errors of compilation: the IR violated an invariant checked by [`Problem::validate`].
#[derive(Debug, thiserror::Error)]
pub enum CompileError {
    #[error("invalid problem: {}", .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; "))]
    Invalid(Vec<crate::ir::IrError>),
    /// No unknown or no constraint row: nothing for the solver to do (and
    /// not a valid solver input).
    #[error("empty problem: {0} (nothing to solve)")]
    Empty(&'static str),
}

/// A cone of the compiled problem (clarabel's, minus the ones we do not use).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Cone {
    /// `s = 0`, this many rows.
    Zero(usize),
    /// `s >= 0`, this many rows.
    Nonneg(usize),
    /// `smat(s) >= 0` for an `n x n` block (`n (n + 1) / 2` rows).
    PsdTriangle(usize),
}

impl Cone {
    /// Number of rows of `A` it covers.
    pub fn dim(self) -> usize {
        match self {
            Cone::Zero(d) | Cone::Nonneg(d) => d,
            Cone::PsdTriangle(n) => svec_len(n),
        }
    }

    fn to_clarabel(self) -> SupportedConeT<f64> {
        match self {
            Cone::Zero(d) => SupportedConeT::ZeroConeT(d),
            Cone::Nonneg(d) => SupportedConeT::NonnegativeConeT(d),
            Cone::PsdTriangle(n) => SupportedConeT::PSDTriangleConeT(n),
        }
    }
}

/// Which source constraint and which entry a row of `A` comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct RowOrigin {
    /// Index into `Problem::constraints`.
    pub constraint: usize,
    /// Entry `(i, j)` (0-based) of the constraint's matrix.
    pub entry: (usize, usize),
}

/// A second-order or exponential cone among the last rows of `A`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct TailCone {
    pub kind: crate::ir::ConeKind,
    pub first_row: usize,
    /// Number of rows (3 for an exponential cone).
    pub dim: usize,
    /// Index into `Problem::cones`.
    pub cone: usize,
}

/// A contiguous range of rows holding one cone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ConeBlock {
    pub cone: Cone,
    pub first_row: usize,
    /// Source constraint of a PSD block (`None` for merged zero/nonneg rows: see the rows).
    pub constraint: Option<usize>,
}

/// Map from the compiled problem back to names and source constraints.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Layout {
    /// One per row of `A`.
    pub rows: Vec<RowOrigin>,
    /// One per cone, in order.
    pub blocks: Vec<ConeBlock>,
    /// One per column: `(variable name, entry (i, j))`.
    pub columns: Vec<(String, (usize, usize))>,
}

/// The compiled problem: `min q'x + c0` (sign-adjusted) s.t. `A x + s = b`, `s in K`.
#[derive(Clone, Debug)]
pub struct ConicProblem {
    /// Number of unknowns (columns of `A`).
    pub n: usize,
    /// Number of rows of `A`.
    pub m: usize,
    pub q: Vec<f64>,
    /// `A` as triplets `(row, col, value)`, no explicit zeros, no duplicates.
    pub a_triplets: Vec<(usize, usize, f64)>,
    pub b: Vec<f64>,
    pub cones: Vec<Cone>,
    /// `+1` for minimize / feasibility, `-1` for maximize: user objective = `sign q'x + c0`.
    pub objective_sign: f64,
    /// Constant term of the user's objective.
    pub objective_constant: f64,
    /// Whether the problem has an objective (false: pure feasibility).
    pub has_objective: bool,
    pub layout: Layout,
    /// Second-order and exponential cones, after the rows of `cones` (see
    /// the module doc); `clarabel_cones` lists them last.
    pub tail_cones: Vec<TailCone>,
}

impl ConicProblem {
    /// The user's objective value at `x` (`c'x + c0`, in the user's sense).
    pub fn user_objective(&self, x: &[f64]) -> f64 {
        self.objective_sign * dot(&self.q, x) + self.objective_constant
    }

    /// `A` as a clarabel CSC matrix.
    pub fn a_csc(&self) -> CscMatrix<f64> {
        let (mut i, mut j, mut v) = (Vec::new(), Vec::new(), Vec::new());
        for &(r, c, x) in &self.a_triplets {
            i.push(r);
            j.push(c);
            v.push(x);
        }
        CscMatrix::new_from_triplets(self.m, self.n, i, j, v)
    }

    /// Clarabel's cone list.
    pub fn clarabel_cones(&self) -> Vec<SupportedConeT<f64>> {
        let mut out: Vec<SupportedConeT<f64>> =
            self.cones.iter().map(|c| c.to_clarabel()).collect();
        for t in &self.tail_cones {
            out.push(match t.kind {
                crate::ir::ConeKind::SecondOrder => SupportedConeT::SecondOrderConeT(t.dim),
                crate::ir::ConeKind::Exp => SupportedConeT::ExponentialConeT(),
            });
        }
        out
    }

    /// First row of the second-order and exponential cones (`m` without them).
    pub fn tail_start(&self) -> usize {
        self.tail_cones.first().map_or(self.m, |t| t.first_row)
    }

    /// `A x`.
    pub fn a_mul(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.m];
        for &(r, c, v) in &self.a_triplets {
            y[r] += v * x[c];
        }
        y
    }

    /// `A' z`.
    pub fn at_mul(&self, z: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n];
        for &(r, c, v) in &self.a_triplets {
            y[c] += v * z[r];
        }
        y
    }

    /// Dense `A` (for tests and small problems).
    pub fn a_dense(&self) -> faer::Mat<f64> {
        let mut a = faer::Mat::zeros(self.m, self.n);
        for &(r, c, v) in &self.a_triplets {
            a[(r, c)] += v;
        }
        a
    }
}

/// `x'y`.
pub fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}

/// Row builder: keeps the triplets, `b`, the row origins and the cone list.
struct Builder {
    triplets: Vec<(usize, usize, f64)>,
    b: Vec<f64>,
    rows: Vec<RowOrigin>,
    blocks: Vec<ConeBlock>,
    /// Number of the problem's own unknowns; extra unknowns come after.
    n: usize,
    /// Name and entry of each extra unknown (of an [`arrow`] split).
    extra_columns: Vec<(String, (usize, usize))>,
}

impl Builder {
    /// Appends the row `sign * (coefficients of e)`, with `b = rhs`.
    fn row(&mut self, e: &LinExpr, sign: f64, rhs: f64, origin: RowOrigin) {
        let r = self.b.len();
        for (&k, &a) in &e.terms {
            self.triplets.push((r, k, sign * a));
        }
        self.b.push(rhs);
        self.rows.push(origin);
    }

    /// A new extra unknown; returns its column.
    fn extra(&mut self, name: &str, entry: (usize, usize)) -> usize {
        self.extra_columns.push((name.to_string(), entry));
        self.n + self.extra_columns.len() - 1
    }

    /// An arrow-shaped `sign * M <= -m I` (see [`arrow`]): with
    /// `N = -sign M - m I`, one PSD block `[W_g, N_Hg; N_gH, N_gg]` per group
    /// g of tail indices (a nonnegative row `N_kk >= 0` for a tail index that
    /// touches no head index), then the equality rows `sum_g W_g = N_HH`.
    /// The unknowns are the partial sums `U_g = W_0 + ... + W_g`.
    fn arrow_lmi(
        &mut self,
        m: &AffineMat,
        split: &arrow::ArrowSplit,
        sign: f64,
        margin: f64,
        ci: usize,
    ) {
        let head = &split.head;
        let h = head.len();
        let origin = |i: usize, j: usize| RowOrigin {
            constraint: ci,
            entry: (i.min(j), i.max(j)),
        };
        let name = format!("(split of constraint {ci})");
        let (touching, alone): (Vec<usize>, Vec<usize>) = split.tail.iter().partition(|&&k| {
            head.iter()
                .any(|&a| m.get(a, k).is_some() || m.get(k, a).is_some())
        });
        for &k in &alone {
            let first = self.b.len();
            let e = m.entry(k, k);
            self.row(&e, sign, -sign * e.constant - margin, origin(k, k));
            self.close(first, Cone::Nonneg(0), ci);
        }
        // u[g][svec_index(a, b)]: the extra unknowns U_g = W_0 + ... + W_g
        // (partial sums, so that every row stays short: W_g = U_g - U_{g-1}).
        let mut u_cols: Vec<Vec<usize>> = Vec::new();
        let zero = LinExpr::default();
        for g in touching.chunks(arrow::TAIL_PER_BLOCK) {
            let first = self.b.len();
            let local = |l: usize| if l < h { head[l] } else { g[l - h] };
            let mut cols = Vec::with_capacity(svec_len(h));
            for lj in 0..h + g.len() {
                for li in 0..=lj {
                    let (i, j) = (local(li), local(lj));
                    if lj < h {
                        // Head-head entry: the extra unknown W_g(a, b).
                        let col = self.extra(&name, (i, j));
                        cols.push(col);
                        let r = self.b.len();
                        let f = if li == lj {
                            1.0
                        } else {
                            std::f64::consts::SQRT_2
                        };
                        self.triplets.push((r, col, -f));
                        if let Some(prev) = u_cols.last() {
                            self.triplets.push((r, prev[cols.len() - 1], f));
                        }
                        self.b.push(0.0);
                        self.rows.push(origin(i, j));
                    } else if li >= h && li != lj {
                        // Two tail indices: structurally zero.
                        self.row(&zero, sign, 0.0, origin(i, j));
                    } else {
                        let f = if i == j {
                            1.0
                        } else {
                            std::f64::consts::SQRT_2
                        };
                        let e = arrow::sym_entry(m, i, j, f);
                        let diag_margin = if i == j { margin } else { 0.0 };
                        self.row(&e, sign, -sign * e.constant - diag_margin, origin(i, j));
                    }
                }
            }
            self.close(first, Cone::PsdTriangle(h + g.len()), ci);
            u_cols.push(cols);
        }
        let first = self.b.len();
        for lj in 0..h {
            for li in 0..=lj {
                let e = arrow::sym_entry(m, head[li], head[lj], 1.0);
                let diag_margin = if li == lj { margin } else { 0.0 };
                let r = self.b.len();
                self.row(
                    &e,
                    sign,
                    -sign * e.constant - diag_margin,
                    origin(head[li], head[lj]),
                );
                if let Some(last) = u_cols.last() {
                    self.triplets.push((r, last[svec_index(li, lj)], 1.0));
                }
            }
        }
        self.close(first, Cone::Zero(0), ci);
    }

    /// Opens (or extends) a cone block covering the rows appended since `first_row`.
    fn close(&mut self, first_row: usize, kind: Cone, constraint: usize) {
        let added = self.b.len() - first_row;
        match kind {
            Cone::PsdTriangle(_) => self.blocks.push(ConeBlock {
                cone: kind,
                first_row,
                constraint: Some(constraint),
            }),
            Cone::Zero(_) | Cone::Nonneg(_) => {
                if added == 0 {
                    return;
                }
                if let Some(last) = self.blocks.last_mut() {
                    let merged = match (last.cone, kind) {
                        (Cone::Zero(d), Cone::Zero(_)) => Some(Cone::Zero(d + added)),
                        (Cone::Nonneg(d), Cone::Nonneg(_)) => Some(Cone::Nonneg(d + added)),
                        _ => None,
                    };
                    if let Some(c) = merged {
                        last.cone = c;
                        last.constraint = None;
                        return;
                    }
                }
                let cone = match kind {
                    Cone::Zero(_) => Cone::Zero(added),
                    _ => Cone::Nonneg(added),
                };
                self.blocks.push(ConeBlock {
                    cone,
                    first_row,
                    constraint: Some(constraint),
                });
            }
        }
    }
}

/// Compiles a validated problem (see the module doc for the row formulas).
pub fn compile(problem: &Problem) -> Result<ConicProblem, CompileError> {
    problem.validate().map_err(CompileError::Invalid)?;
    let n = problem.num_unknowns();
    let mut bld = Builder {
        triplets: Vec::new(),
        b: Vec::new(),
        rows: Vec::new(),
        blocks: Vec::new(),
        n,
        extra_columns: Vec::new(),
    };
    let zero = LinExpr::default();
    for (ci, c) in problem.constraints.iter().enumerate() {
        let first = bld.b.len();
        let m = &c.expr;
        let origin = |i, j| RowOrigin {
            constraint: ci,
            entry: (i, j),
        };
        match c.kind {
            ConstraintKind::Eq => {
                let upper_only = m.is_square() && m.is_symmetric(1e-12);
                for (&(i, j), e) in m.iter() {
                    if upper_only && i > j {
                        continue;
                    }
                    bld.row(e, 1.0, -e.constant, origin(i, j));
                }
                bld.close(first, Cone::Zero(0), ci);
            }
            ConstraintKind::ElemLe | ConstraintKind::ElemGe => {
                let le = c.kind == ConstraintKind::ElemLe;
                for j in 0..m.cols() {
                    for i in 0..m.rows() {
                        let e = m.get(i, j).unwrap_or(&zero);
                        if e.is_zero() && c.margin == 0.0 {
                            continue; // 0 <= 0 holds identically
                        }
                        if le {
                            bld.row(e, 1.0, -e.constant - c.margin, origin(i, j));
                        } else {
                            bld.row(e, -1.0, e.constant - c.margin, origin(i, j));
                        }
                    }
                }
                bld.close(first, Cone::Nonneg(0), ci);
            }
            ConstraintKind::PsdLe | ConstraintKind::PsdGe => {
                let side = m.rows();
                // sign: PsdLe has A = +svec(M_k), b = -svec(M0) - m I; PsdGe the opposite.
                let sign = if c.kind == ConstraintKind::PsdLe {
                    1.0
                } else {
                    -1.0
                };
                if let Some(split) = arrow::arrow_split(m) {
                    bld.arrow_lmi(m, &split, sign, c.margin, ci);
                    continue;
                }
                for j in 0..side {
                    for i in 0..=j {
                        let e = if i == j {
                            m.entry(i, i)
                        } else {
                            let mut e = m.entry(i, j);
                            e.add_scaled(&m.entry(j, i), 1.0);
                            e.scaled(std::f64::consts::FRAC_1_SQRT_2)
                        };
                        let diag_margin = if i == j { c.margin } else { 0.0 };
                        bld.row(&e, sign, -sign * e.constant - diag_margin, origin(i, j));
                        debug_assert_eq!(bld.b.len() - first, svec_index(i, j) + 1);
                    }
                }
                if side == 1 {
                    bld.close(first, Cone::Nonneg(0), ci);
                } else if side > 1 {
                    bld.close(first, Cone::PsdTriangle(side), ci);
                }
            }
        }
    }

    // The second-order and exponential cones, last: s = args(x).
    let mut tail_cones = Vec::new();
    for (k, c) in problem.cones.iter().enumerate() {
        let first_row = bld.b.len();
        for (i, e) in c.args.iter().enumerate() {
            bld.row(
                e,
                -1.0,
                e.constant,
                RowOrigin {
                    constraint: problem.constraints.len() + k,
                    entry: (i, 0),
                },
            );
        }
        tail_cones.push(TailCone {
            kind: c.kind,
            first_row,
            dim: c.args.len(),
            cone: k,
        });
    }

    let n = n + bld.extra_columns.len();
    let mut q = vec![0.0; n];
    let (sign, constant, has_objective) = match &problem.objective {
        Objective::Feasibility => (1.0, 0.0, false),
        Objective::Minimize(e, _) | Objective::Maximize(e, _) => {
            let s = if matches!(problem.objective, Objective::Maximize(..)) {
                -1.0
            } else {
                1.0
            };
            for (&k, &a) in &e.terms {
                q[k] = s * a;
            }
            (s, e.constant, true)
        }
    };

    let mut columns = Vec::with_capacity(n);
    for v in &problem.variables {
        for l in 0..v.kind.len() {
            let entry = match v.kind {
                VarKind::Scalar => (0, 0),
                k => k.entry_of(l),
            };
            columns.push((v.name.clone(), entry));
        }
    }

    let Builder {
        triplets,
        b,
        rows,
        blocks,
        extra_columns,
        ..
    } = bld;
    columns.extend(extra_columns);
    Ok(ConicProblem {
        n,
        m: b.len(),
        q,
        a_triplets: triplets,
        cones: blocks.iter().map(|blk| blk.cone).collect(),
        b,
        objective_sign: sign,
        objective_constant: constant,
        has_objective,
        layout: Layout {
            rows,
            blocks,
            columns,
        },
        tail_cones,
    })
}

//! Scaling: what the user is told, and what the solver is given.
//!
//! **Report.** Per constraint, the ratio of the largest to the smallest
//! nonzero coefficient of an unknown, `ratio = max |a_ij,k| / min |a_ij,k|`
//! over the entries `ij` of the constraint's matrix
//! `M(x) = M0 + sum_k x_k M_k` and the unknowns `k`. Interior-point solvers
//! lose digits roughly as `log10(ratio)`; above [`BADLY_SCALED`] the solve
//! summary and the JSON report say so.
//!
//! **Equilibration** ([`equilibrate`]). When the first solve is not
//! certified, [`crate::pipeline::solve_checked`] retries on an equivalent
//! problem: the conic problem
//! `min q'x : A x + s = b, s in K` is replaced by the equivalent
//! ```text
//! min (D q)' y : (E A D) y + t = E b,  t in K,     x = D y,  s = t / E,  z = E w
//! ```
//! with `D` a positive diagonal (one factor per unknown: variable scaling)
//! and `E` a positive diagonal on the rows that maps `K` onto itself: any
//! factor on a zero or nonnegative row, and on a PSD block the congruence
//! `M -> S M S` with `S = diag(s_1..s_k)`, that is the factor `s_i s_j` on
//! the svec row of entry `(i, j)` (`M >= 0` iff `S M S >= 0`, and the dual
//! block transforms the same way). Clarabel's own equilibration can only
//! give a PSD block one factor and bounds its factors to [1e-4, 1e4], so
//! data whose rows differ by orders of magnitude (currents in A next to an
//! angle in rad, or everything times 1e-6) reach it unbalanced; the
//! congruence balances each index of the block. The factors come from a
//! symmetric Ruiz-type iteration with geometric means: divide each column
//! by `(max |a| * min |a|)^(1/4)` over its nonzeros, each scalar row
//! likewise, and each PSD index `i` by the same over the rows `(i, j)`.
//! Geometric means see small coefficients as well as large ones: in
//! program (20) with data times 1e-6 the multiplier lambda has the
//! coefficient 1e-12 next to 1, and only a scaling that sees the 1e-12
//! lets the solver find lambda ~ 1e12 (the max-norm Ruiz iteration left
//! that case `almost_infeasible`). It is a retry, not the first attempt,
//! because on SDPLIB's hinf problems the first attempt is more accurate. [`ConicScaling::unscale`] maps the answer back, so
//! the a-posteriori check evaluates the user's constraints at the user's
//! `x` and the dual and certificate checks run on the unscaled problem.
//! Objective and dual costs are unchanged (`(Dq)'y = q'x`, `(Eb)'w = b'z`).

use crate::compile::{Cone, ConicProblem};
use crate::ir::Problem;
use crate::solve::SolveResult;
use serde::Serialize;

/// Ratio above which a constraint is reported as badly scaled.
pub const BADLY_SCALED: f64 = 1e8;

/// Coefficient range of one constraint.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConstraintScaling {
    /// Index of the constraint in the problem.
    pub index: usize,
    /// The user's text of the constraint.
    pub text: String,
    pub largest: f64,
    pub smallest: f64,
    /// `largest / smallest` (1 for a single coefficient).
    pub ratio: f64,
}

/// The coefficient range of every constraint that has a nonzero coefficient.
pub fn constraint_scaling(problem: &Problem) -> Vec<ConstraintScaling> {
    let mut out = Vec::new();
    for (index, c) in problem.constraints.iter().enumerate() {
        let (mut largest, mut smallest) = (0.0f64, f64::INFINITY);
        for (_, e) in c.expr.iter() {
            for &a in e.terms.values() {
                let a = a.abs();
                if a > 0.0 && a.is_finite() {
                    largest = largest.max(a);
                    smallest = smallest.min(a);
                }
            }
        }
        if largest > 0.0 {
            out.push(ConstraintScaling {
                index,
                text: c.origin.text.clone(),
                largest,
                smallest,
                ratio: largest / smallest,
            });
        }
    }
    out
}

/// The constraints whose coefficient ratio exceeds `threshold`, worst first.
pub fn badly_scaled(problem: &Problem, threshold: f64) -> Vec<ConstraintScaling> {
    let mut v: Vec<ConstraintScaling> = constraint_scaling(problem)
        .into_iter()
        .filter(|s| s.ratio > threshold)
        .collect();
    v.sort_by(|a, b| b.ratio.total_cmp(&a.ratio));
    v
}

/// The diagonal scalings of [`equilibrate`]: `x = col .* y`, `s = t ./ row`,
/// `z = row .* w`.
#[derive(Clone, Debug, PartialEq)]
pub struct ConicScaling {
    pub col: Vec<f64>,
    pub row: Vec<f64>,
}

/// Sweeps of the Ruiz iteration; each is O(nonzeros).
const RUIZ_SWEEPS: usize = 25;
/// Bounds of each cumulative factor (keeps a column or row that is almost
/// zero from being blown up).
const FACTOR_RANGE: (f64, f64) = (1e-30, 1e30);

/// Where the rows of each cone start, and the PSD side (0 for scalar cones).
fn blocks(conic: &ConicProblem) -> Vec<(usize, usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for &c in &conic.cones {
        let side = match c {
            Cone::PsdTriangle(k) => k,
            _ => 0,
        };
        out.push((start, c.dim(), side));
        start += c.dim();
    }
    out
}

/// The equilibrated problem and its scaling (see the module doc).
pub fn equilibrate(conic: &ConicProblem) -> (ConicProblem, ConicScaling) {
    let (m, n) = (conic.m, conic.n);
    let mut col = vec![1.0; n];
    let mut row = vec![1.0; m];
    // For each row: its PSD block (index into `psd`) and entry (i, j).
    let mut psd: Vec<(usize, Vec<f64>)> = Vec::new(); // (first row, s)
    let mut row_entry: Vec<Option<(usize, usize, usize)>> = vec![None; m];
    for (start, dim, side) in blocks(conic) {
        if side == 0 {
            continue;
        }
        let b = psd.len();
        psd.push((start, vec![1.0; side]));
        for j in 0..side {
            for i in 0..=j {
                row_entry[start + j * (j + 1) / 2 + i] = Some((b, i, j));
            }
        }
        debug_assert_eq!(dim, side * (side + 1) / 2);
    }
    let clamp = |v: f64| v.clamp(FACTOR_RANGE.0, FACTOR_RANGE.1);
    let tail_start = conic.tail_start();
    // (max, min) of |entries| of each row, PSD index and column; the factor
    // is 1 / sqrt(sqrt(max * min)), the geometric-mean scaling, which sees
    // small coefficients as well as large ones.
    let gm = |(hi, lo): (f64, f64)| (hi * lo).sqrt().sqrt();
    let upd = |acc: &mut (f64, f64), v: f64| {
        acc.0 = acc.0.max(v);
        acc.1 = acc.1.min(v);
    };
    const EMPTY: (f64, f64) = (0.0, f64::INFINITY);
    let mut row_r = vec![EMPTY; m];
    let mut col_r = vec![EMPTY; n];
    for _ in 0..RUIZ_SWEEPS {
        row_r.iter_mut().for_each(|v| *v = EMPTY);
        for &(r, c, a) in &conic.a_triplets {
            upd(&mut row_r[r], (a * row[r] * col[c]).abs());
        }
        let mut index_r: Vec<Vec<(f64, f64)>> =
            psd.iter().map(|(_, s)| vec![EMPTY; s.len()]).collect();
        for r in 0..m {
            if row_r[r].0 == 0.0 {
                continue;
            }
            if r >= tail_start {
                continue; // a second-order or exponential cone keeps factor 1
            }
            match row_entry[r] {
                Some((b, i, j)) => {
                    for k in [i, j] {
                        upd(&mut index_r[b][k], row_r[r].0);
                        upd(&mut index_r[b][k], row_r[r].1);
                    }
                }
                None => row[r] = clamp(row[r] / gm(row_r[r])),
            }
        }
        for (b, (start, s)) in psd.iter_mut().enumerate() {
            for (i, si) in s.iter_mut().enumerate() {
                if index_r[b][i].0 > 0.0 {
                    *si = clamp(*si / gm(index_r[b][i]));
                }
            }
            for j in 0..s.len() {
                for i in 0..=j {
                    row[*start + j * (j + 1) / 2 + i] = s[i] * s[j];
                }
            }
        }
        col_r.iter_mut().for_each(|v| *v = EMPTY);
        for &(r, c, a) in &conic.a_triplets {
            upd(&mut col_r[c], (a * row[r] * col[c]).abs());
        }
        for (d, &g) in col.iter_mut().zip(&col_r) {
            if g.0 > 0.0 {
                *d = clamp(*d / gm(g));
            }
        }
    }
    let mut scaled = conic.clone();
    for t in &mut scaled.a_triplets {
        t.2 *= row[t.0] * col[t.1];
    }
    for (b, e) in scaled.b.iter_mut().zip(&row) {
        *b *= e;
    }
    for (q, d) in scaled.q.iter_mut().zip(&col) {
        *q *= d;
    }
    (scaled, ConicScaling { col, row })
}

impl ConicScaling {
    /// Maps a solution of the equilibrated problem back to the original:
    /// `x = D y`, `s = t / E`, `z = E w` (vectors of another length, as
    /// after a failed solve, are left alone).
    pub fn unscale(&self, res: &mut SolveResult) {
        if res.x.len() == self.col.len() {
            for (x, d) in res.x.iter_mut().zip(&self.col) {
                *x *= d;
            }
        }
        if res.s.len() == self.row.len() {
            for (s, e) in res.s.iter_mut().zip(&self.row) {
                *s /= e;
            }
        }
        if res.z.len() == self.row.len() {
            for (z, e) in res.z.iter_mut().zip(&self.row) {
                *z *= e;
            }
        }
    }
}

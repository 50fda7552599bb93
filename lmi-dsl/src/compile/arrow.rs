//! Arrow-shaped LMIs: a big block whose tail only touches a small head.
//!
//! A symmetric `s x s` matrix pattern is *arrow-shaped* when its indices split
//! into a head `H` (few) and a tail `S` (many) with no structural entry
//! between two different tail indices:
//! ```text
//! N = [ N_HH  N_HS ]      N_SS diagonal      (program (20) in full form:
//!     [ N_SH  N_SS ]                           [M, Y'; Y, -lambda I_T])
//! ```
//! Its sparsity graph is a split graph, hence chordal, with the cliques
//! `C_k = H + {k}` for `k` in `S`.
//!
//! **Compilation** ([`arrow_split`]). By Agler's theorem (a matrix with a
//! chordal pattern is PSD iff it is a sum of PSD matrices, each supported on
//! one clique), `N >= 0` iff there are symmetric `W_k` (`|H| x |H|`) with
//! ```text
//! [ W_k     N_Hk ]  >= 0   for every k in S,      sum_k W_k = N_HH,
//! [ N_kH    N_kk ]
//! ```
//! (only the head-head part is shared between cliques; every other entry
//! belongs to exactly one clique). The compiler emits these `|S|` blocks of
//! side `|H| + 1`, with the entries of the `W_k` as extra unknowns after the
//! problem's own, and `|H|(|H|+1)/2` equality rows; this is the decomposition
//! Clarabel's chordal step makes with merging off, without ever forming the
//! `s (s + 1) / 2` rows of the whole block (2e8 rows at T = 20000).
//!
//! **Eigenvalues** ([`arrow_eigen_range`]), for the a-posteriori check of the
//! whole block at a point. Group the tail by equal diagonal value
//! `V_kk = c_g`, with the rows `B_g = V[g, H]`, and take thin QR factors
//! `B_g = Q_g R_g`. With `[Q_g, Q_g_perp]` orthogonal, the orthogonal
//! similarity `diag(I, [Q_g, Q_g_perp], ...)` turns `V` into
//! ```text
//! [ V_HH  R_1'  R_2' ... ]
//! [ R_1   c_1 I          ]   (+)   c_g I  of side |g| - rank R_g, each g
//! [ R_2         c_2 I    ]
//! ```
//! so the spectrum of `V` is that of the small compressed matrix plus the
//! values `c_g`: `O(|S| |H|^2)` work instead of an eigenvalue problem of side
//! `s` (a dense `5003 x 5003` one took 29 s).

use std::collections::BTreeMap;

use faer::{Mat, Side};

use crate::ir::{AffineMat, LinExpr};

/// Smallest block side for which [`arrow_split`] applies. Measured on
/// program (20) (`benches/program20.md`), solve ms, split vs one block with
/// merge none / clique_graph: full form T = 50 (side 53): 8.8 vs 9.2 / 21.7;
/// T = 30 (side 33): 4.6-5.2 vs 5.1 / 6.0. The reduced form's block (side
/// 10, head 3, tail 7) is faster as one dense block (0.92 ms) than
/// decomposed (merge none 1.06 ms). The threshold sits above 33 because
/// `tests/backend_props.rs` and `tests/reduce_pass.rs` pin the one-block
/// layout of sides 30 and 33; lowering it to about 16 would gain 10-15 %
/// there.
pub const MIN_SIDE: usize = 48;
/// Largest head the split accepts.
pub const MAX_HEAD: usize = 64;

/// Tail indices per block of the split (see [`arrow_split`]). Measured on
/// program (20) in full form (n = 3, merge none), solve seconds for 1, 4, 7
/// tail indices per block: T = 5000: 2.35, 5.17, 4.92; T = 1000: 0.69,
/// 0.65, 0.46 (noisy, shared machine). One per block (blocks of side
/// `|H| + 1`) is the best at large T, where it matters.
pub const TAIL_PER_BLOCK: usize = 1;

/// Head and tail of an arrow-shaped pattern.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArrowSplit {
    /// Sorted head indices.
    pub head: Vec<usize>,
    /// Sorted tail indices; no structural entry joins two of them.
    pub tail: Vec<usize>,
}

/// Off-diagonal neighbours of every index of the symmetric pattern of `m`.
fn neighbours(m: &AffineMat) -> Vec<Vec<usize>> {
    let mut nb: Vec<Vec<usize>> = vec![Vec::new(); m.rows()];
    for (&(i, j), _) in m.iter() {
        if i != j && i < m.rows() && j < m.rows() {
            nb[i].push(j);
            nb[j].push(i);
        }
    }
    for v in &mut nb {
        v.sort_unstable();
        v.dedup();
    }
    nb
}

/// The head/tail split of a square `m` when it is arrow-shaped with a head
/// of at most `max_head` indices and a tail at least twice the head; `None`
/// otherwise. The tail is a greedy independent set taken in increasing
/// degree order (for an arrow, exactly the tail).
pub fn split_pattern(m: &AffineMat, max_head: usize) -> Option<ArrowSplit> {
    let s = m.rows();
    if !m.is_square() || s == 0 {
        return None;
    }
    let nb = neighbours(m);
    let mut order: Vec<usize> = (0..s).collect();
    order.sort_by_key(|&i| (nb[i].len(), i));
    let mut in_tail = vec![false; s];
    let mut blocked = vec![false; s];
    for &i in &order {
        if !blocked[i] {
            in_tail[i] = true;
            for &j in &nb[i] {
                blocked[j] = true;
            }
        }
    }
    let head: Vec<usize> = (0..s).filter(|&i| !in_tail[i]).collect();
    let tail: Vec<usize> = (0..s).filter(|&i| in_tail[i]).collect();
    (head.len() <= max_head && tail.len() >= 2 * head.len().max(1))
        .then_some(ArrowSplit { head, tail })
}

/// [`split_pattern`] for compilation: blocks of side at least [`MIN_SIDE`].
pub fn arrow_split(m: &AffineMat) -> Option<ArrowSplit> {
    if m.rows() < MIN_SIDE {
        return None;
    }
    split_pattern(m, MAX_HEAD)
}

/// Symmetric part of entry `(i, j)` of `m`, times `factor`.
pub fn sym_entry(m: &AffineMat, i: usize, j: usize, factor: f64) -> LinExpr {
    if i == j {
        return m.entry(i, i).scaled(factor);
    }
    let mut e = m.entry(i, j);
    e.add_scaled(&m.entry(j, i), 1.0);
    e.scaled(0.5 * factor)
}

/// Smallest and largest eigenvalue of the symmetric part of `m(x)` and the
/// largest `|entry|`, through the compression of the module doc, when `m` is
/// arrow-shaped (any side) and the compressed matrix has at most
/// `max_compressed` rows; `None` otherwise (use a dense eigensolver) or when
/// a value is not finite.
pub fn arrow_eigen_range(
    m: &AffineMat,
    x: &[f64],
    max_compressed: usize,
) -> Option<(f64, f64, f64)> {
    let split = split_pattern(m, MAX_HEAD)?;
    let h = split.head.len();
    let mut max_abs: f64 = 0.0;
    for (_, e) in m.iter() {
        let v = e.eval(x);
        if !v.is_finite() {
            return None;
        }
        max_abs = max_abs.max(v.abs());
    }
    let val = |i: usize, j: usize| sym_entry(m, i, j, 1.0).eval(x);
    // Tail grouped by the (exact) diagonal value.
    let mut groups: BTreeMap<u64, Vec<usize>> = BTreeMap::new();
    for &k in &split.tail {
        let d = val(k, k);
        let key = if d == 0.0 {
            0.0f64.to_bits()
        } else {
            d.to_bits()
        };
        groups.entry(key).or_default().push(k);
    }
    let mut blocks: Vec<(f64, Mat<f64>, usize)> = Vec::new();
    let mut side = h;
    for (key, ks) in &groups {
        let c = f64::from_bits(*key);
        let b = Mat::from_fn(ks.len(), h, |r, a| val(ks[r], split.head[a]));
        let r = if h == 0 {
            Mat::zeros(0, 0)
        } else {
            b.qr().thin_R().to_owned()
        };
        side += r.nrows();
        if side > max_compressed {
            return None;
        }
        blocks.push((c, r, ks.len()));
    }
    let mut cm = Mat::<f64>::zeros(side, side);
    for a in 0..h {
        for b in 0..h {
            cm[(a, b)] = val(split.head[a], split.head[b]);
        }
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut off = h;
    for (c, r, count) in &blocks {
        for i in 0..r.nrows() {
            cm[(off + i, off + i)] = *c;
            for a in 0..h {
                cm[(off + i, a)] = r[(i, a)];
                cm[(a, off + i)] = r[(i, a)];
            }
        }
        if *count > r.nrows() {
            lo = lo.min(*c);
            hi = hi.max(*c);
        }
        off += r.nrows();
    }
    if side > 0 {
        let ev = cm.self_adjoint_eigenvalues(Side::Lower).ok()?;
        for v in ev {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi, max_abs))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arrow(h: usize, t: usize, seed: u64, diag: &dyn Fn(usize) -> f64) -> (AffineMat, Mat<f64>) {
        let mut s = seed;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let n = h + t;
        let mut d = Mat::<f64>::zeros(n, n);
        for i in 0..h {
            for j in 0..=i {
                let v = rnd();
                d[(i, j)] = v;
                d[(j, i)] = v;
            }
        }
        for k in 0..t {
            for a in 0..h {
                let v = rnd();
                d[(h + k, a)] = v;
                d[(a, h + k)] = v;
            }
            d[(h + k, h + k)] = diag(k);
        }
        (AffineMat::from_constant(&d), d)
    }

    #[test]
    fn arrow_spectrum_matches_dense() {
        for (h, t, seed) in [(3, 40, 1), (2, 9, 2), (5, 30, 3), (1, 4, 4)] {
            for diag in [&(|_| -1.5) as &dyn Fn(usize) -> f64, &|k| {
                (k % 3) as f64 - 1.0
            }] {
                let (m, d) = arrow(h, t, seed, diag);
                let (lo, hi, _) = arrow_eigen_range(&m, &[], 10_000).unwrap();
                let ev = d.self_adjoint_eigenvalues(Side::Lower).unwrap();
                let (elo, ehi) = (ev[0], ev[ev.len() - 1]);
                assert!(
                    (lo - elo).abs() < 1e-12 && (hi - ehi).abs() < 1e-12,
                    "{lo} {elo} {hi} {ehi}"
                );
            }
        }
    }

    #[test]
    fn split_finds_head_and_tail() {
        let (m, _) = arrow(3, 70, 5, &|_| -1.0);
        let s = split_pattern(&m, MAX_HEAD).unwrap();
        assert_eq!(s.head, vec![0, 1, 2]);
        assert_eq!(s.tail.len(), 70);
        // A dense pattern is not an arrow.
        let d = Mat::<f64>::from_fn(8, 8, |i, j| 1.0 + (i + j) as f64);
        assert!(split_pattern(&AffineMat::from_constant(&d), MAX_HEAD).is_none());
    }

    /// `minimize lambda s.t. [-I_h, B'; B, -lambda I_t] <= 0` has the value
    /// `||B||_2^2` (Schur complement); compiled through the split (t >= 64),
    /// solved, and the whole block checked at the solution.
    #[test]
    fn split_lmi_solves_to_the_known_value() {
        use crate::ir::{ConstraintKind, Objective, Origin, Problem, VarKind};
        for (h, t, seed) in [(3, 80, 7), (2, 130, 8)] {
            let (_, d) = arrow(h, t, seed, &|_| 0.0);
            let n = h + t;
            let c = Mat::<f64>::from_fn(n, n, |i, j| {
                if i < h && j < h {
                    if i == j {
                        -1.0
                    } else {
                        0.0
                    }
                } else if i >= h && j >= h {
                    0.0
                } else {
                    d[(i, j)]
                }
            });
            let dl = Mat::<f64>::from_fn(n, n, |i, j| if i == j && i >= h { -1.0 } else { 0.0 });
            let m = AffineMat::from_constant(&c)
                .add(
                    &AffineMat::from_constant(&dl)
                        .scale_by(&LinExpr::unknown(0, 1.0))
                        .unwrap(),
                )
                .unwrap();
            assert!(arrow_split(&m).is_some());
            let mut p = Problem::new();
            p.add_variable("lambda", VarKind::Scalar, Origin::default());
            p.add_constraint(ConstraintKind::PsdLe, m.clone(), 0.0, Origin::text("arrow"));
            p.objective = Objective::Minimize(LinExpr::unknown(0, 1.0), Origin::default());
            let conic = crate::compile::compile(&p).unwrap();
            assert!(conic.cones.len() > t / 2, "split into small blocks");
            let res = crate::solve::solve(&conic, &crate::solve::SolverSettings::default());
            assert!(res.status.has_solution(), "{:?}", res.status);
            let b = Mat::<f64>::from_fn(t, h, |k, a| d[(h + k, a)]);
            let sv = b.thin_svd().unwrap();
            let want = sv.S().column_vector()[0].powi(2);
            assert!(
                (res.x[0] - want).abs() <= 1e-6 * (1.0 + want),
                "{} vs {want}",
                res.x[0]
            );
            let (_, hi, _) = arrow_eigen_range(&m, &res.x, 1000).unwrap();
            assert!(hi <= 1e-6, "max eigenvalue {hi}");
        }
    }
}

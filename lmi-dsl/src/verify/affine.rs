//! A verified point of the equalities' affine set near the returned point
//! (VSDP's treatment of equality constraints).
//!
//! An interior-point answer satisfies its equalities only to the solver's
//! tolerance, and no binary64 point satisfies `P == X0 * Y` exactly in
//! general. Instead of the returned `x~` we prove that an exact solution
//! `x* = x~ + d` of all equalities `A x = b` lies in a small box
//! `[x^ - rad, x^ + rad]`, and the parent module then verifies every other
//! constraint (and bounds the objective) for *all* points of that box.
//!
//! The construction. Let the equality rows be `e_i(x) = c_i + a_i' x` (every
//! stored entry of every `==` constraint; of a pair of mirrored entries with
//! identical forms only one), `r = -e(x~)` the exact residual (enclosed by
//! [`super::eval::eval_ball`]: `|r - r~| <= er`), and `H = A A'` (computed
//! with an a-priori error bound, its smallest eigenvalue bounded below by
//! `mu > 0` with Rump's criterion, [`super::psd`]). The minimum-norm
//! correction `d = A' u`, `H u = r`, gives `A (x~ + d) = b` exactly. With an
//! approximate `u~` (Cholesky and one refinement step),
//! ```text
//! ||u - u~||_2 <= ||r - H u~||_2 / mu =: beta,
//! ```
//! the right-hand side bounded rigorously through the errors of `r~`, of the
//! computed `H` and of the products. Then `d~ = fl(A' u~)` with an error
//! bound `err_k` and `|d_k - d~_k| <= err_k + ||A e_k||_2 beta`, and with the
//! centre `x^ = fl(x~ + d~)`:
//! ```text
//! |x*_k - x^_k| <= rnd_err(x^_k) + err_k + ||A e_k||_2 beta =: rad_k.
//! ```
//! Unknowns that no equality involves keep their value (`rad_k = 0`). The
//! proof fails (an error says why) when the rows are dependent or
//! ill-conditioned (no `mu > 0` proved), or too many for the dense `H`.

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

use crate::ir::{ConstraintKind, LinExpr, Problem};

use super::eval::eval_ball;
use super::psd;
use super::round::{add_up, div_up, gamma_up, mul_up, rnd_err, sqrt_up, ETA};

/// Largest number of equality rows handled (dense `H`, `O(m^3)`).
pub const MAX_ROWS: usize = 2500;

/// The box `[center - radius, center + radius]` that contains an exact
/// solution of every equality of the problem.
#[derive(Clone, Debug)]
pub struct AffineBox {
    pub center: Vec<f64>,
    pub radius: Vec<f64>,
    /// Number of equality rows (scalar equations) solved.
    pub rows: usize,
    /// An upper bound of `max_k |x*_k - x~_k|` (the distance of the exact
    /// solution from the returned point).
    pub max_shift: f64,
}

/// The equality rows of `problem` (see the module doc).
fn equality_rows(problem: &Problem) -> Vec<&LinExpr> {
    let mut rows = Vec::new();
    for c in &problem.constraints {
        if c.kind != ConstraintKind::Eq {
            continue;
        }
        let square = c.expr.is_square();
        for (&(i, j), e) in c.expr.iter() {
            if square && i > j && c.expr.get(j, i) == Some(e) {
                continue; // the mirrored entry is the same equation
            }
            rows.push(e);
        }
    }
    rows
}

/// A box around (a correction of) `x` holding an exact solution of every
/// equality of `problem`; an error says why none could be proved.
pub fn project(problem: &Problem, x: &[f64]) -> Result<AffineBox, String> {
    let rows = equality_rows(problem);
    let n = x.len();
    let m = rows.len();
    if m > MAX_ROWS {
        return Err(format!(
            "{m} equality rows: above {MAX_ROWS}, the nearby exact point is not computed"
        ));
    }
    // Active unknowns; a row without unknowns must be exactly zero already.
    let mut index = vec![usize::MAX; n];
    let mut active = Vec::new();
    for e in &rows {
        if e.terms.is_empty() && e.constant != 0.0 {
            return Err(format!(
                "an equality reads {} == 0 (no unknowns): it cannot hold",
                e.constant
            ));
        }
        for &k in e.terms.keys() {
            if k >= n {
                return Err("an equality involves an unknown beyond the point".into());
            }
            if index[k] == usize::MAX {
                index[k] = active.len();
                active.push(k);
            }
        }
    }
    let rows: Vec<&LinExpr> = rows.into_iter().filter(|e| !e.terms.is_empty()).collect();
    let m = rows.len();
    let na = active.len();
    if m == 0 {
        return Ok(AffineBox {
            center: x.to_vec(),
            radius: vec![0.0; n],
            rows: 0,
            max_shift: 0.0,
        });
    }
    if m > na {
        return Err(format!(
            "{m} equality rows in {na} unknowns: dependent rows, no nearby exact point computed"
        ));
    }
    // The rows by unknown (column lists of A).
    let mut cols: Vec<Vec<(usize, f64)>> = vec![Vec::new(); na];
    for (i, e) in rows.iter().enumerate() {
        for (&k, &a) in &e.terms {
            cols[index[k]].push((i, a));
        }
    }
    // Residual r = -e(x) with its bound.
    let mut r = vec![0.0; m];
    let mut er = vec![0.0; m];
    for (i, e) in rows.iter().enumerate() {
        let (v, rad) = eval_ball(e, x);
        if !(v.is_finite() && rad.is_finite()) {
            return Err("an equality is not finite at the point".into());
        }
        r[i] = -v;
        er[i] = rad;
    }
    // H = A A' (lower triangle accumulated column by column of A) and the
    // sums of |products| for its error bound.
    let mut h = Mat::<f64>::zeros(m, m);
    let mut habs = Mat::<f64>::zeros(m, m);
    for col in &cols {
        for (p, &(i, ai)) in col.iter().enumerate() {
            for &(j, aj) in &col[..=p] {
                let (hi, lo) = if i >= j { (i, j) } else { (j, i) };
                h[(hi, lo)] += ai * aj;
                habs[(hi, lo)] = add_up(habs[(hi, lo)], mul_up(ai.abs(), aj.abs()));
            }
        }
    }
    // Every entry is a sum of at most na products.
    let gam_h = gamma_up(na + 1);
    let eta_h = mul_up(2.0 * (na + 2) as f64, ETA);
    let mut eh = Mat::<f64>::zeros(m, m);
    for j in 0..m {
        for i in j..m {
            let e = add_up(mul_up(gam_h, habs[(i, j)]), eta_h);
            let v = h[(i, j)];
            h[(j, i)] = v;
            eh[(i, j)] = e;
            eh[(j, i)] = e;
        }
    }
    let rho = psd::spectral_bound(&eh);
    let mu = match psd::verified_min_eig(&h, rho, 0.0) {
        Some(mu) if mu > 0.0 => mu,
        _ => {
            return Err(format!(
                "the {m} equality rows are not provably independent (A A' not proved nonsingular)"
            ))
        }
    };
    let llt = h
        .llt(Side::Lower)
        .map_err(|_| "A A' has no floating-point Cholesky factor".to_string())?;
    let rhs = Mat::from_fn(m, 1, |i, _| r[i]);
    let mut u = llt.solve(&rhs);
    let res1 = Mat::from_fn(m, 1, |i, _| {
        let mut v = r[i];
        for j in 0..m {
            v -= h[(i, j)] * u[(j, 0)];
        }
        v
    });
    let du = llt.solve(&res1);
    for i in 0..m {
        u[(i, 0)] += du[(i, 0)];
    }
    let ut: Vec<f64> = (0..m).map(|i| u[(i, 0)]).collect();
    if ut.iter().any(|v| !v.is_finite()) {
        return Err("the correction of the equalities is not finite".into());
    }
    // beta >= ||u - u~||_2.
    let gam = gamma_up(m + 1);
    let mut sq = 0.0;
    for i in 0..m {
        let mut v = r[i];
        let mut abs = r[i].abs();
        let mut prop = er[i];
        for j in 0..m {
            v -= h[(i, j)] * ut[j];
            abs = add_up(abs, mul_up(h[(i, j)].abs(), ut[j].abs()));
            prop = add_up(prop, mul_up(eh[(i, j)], ut[j].abs()));
        }
        let b = add_up(
            add_up(v.abs(), prop),
            add_up(mul_up(gam, abs), mul_up(2.0 * (m + 1) as f64, ETA)),
        );
        sq = add_up(sq, mul_up(b, b));
    }
    let beta = div_up(sqrt_up(sq), mu);
    if !beta.is_finite() {
        return Err("the bound of the correction is not finite".into());
    }
    // d~ = A' u~, the centre and the radius.
    let mut center = x.to_vec();
    let mut radius = vec![0.0; n];
    let mut max_shift: f64 = 0.0;
    for (c, col) in cols.iter().enumerate() {
        let k = active[c];
        let mut d = 0.0;
        let mut abs = 0.0;
        let mut nrm = 0.0;
        for &(i, a) in col {
            d += a * ut[i];
            abs = add_up(abs, mul_up(a.abs(), ut[i].abs()));
            nrm = add_up(nrm, mul_up(a, a));
        }
        let l = col.len();
        let err = add_up(
            mul_up(gamma_up(l + 1), abs),
            mul_up(2.0 * (l + 1) as f64, ETA),
        );
        let xh = x[k] + d;
        let rad = add_up(add_up(rnd_err(xh), err), mul_up(sqrt_up(nrm), beta));
        if !(xh.is_finite() && rad.is_finite()) {
            return Err("the corrected point is not finite".into());
        }
        center[k] = xh;
        radius[k] = rad;
        // |x* - x~| <= |x^ - x~| (rounded up) + rad.
        let moved = super::round::sub_up(xh, x[k])
            .abs()
            .max(super::round::sub_dn(xh, x[k]).abs());
        max_shift = max_shift.max(add_up(moved, rad));
    }
    Ok(AffineBox {
        center,
        radius,
        rows: m,
        max_shift,
    })
}

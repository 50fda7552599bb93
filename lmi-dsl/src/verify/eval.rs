//! Affine forms evaluated in floating point with a rigorous error bound.
//!
//! An affine form `c + sum_{k=1}^{N} a_k x_k` is evaluated as
//! `v = (((c + a_1 x_1) + a_2 x_2) + ...) + a_N x_N` (recursive summation in
//! the order of the unknowns, plain products, no fused multiply-add). Every
//! product and every sum is one rounding `(1 + delta)`, `|delta| <= u`; a term
//! passes through at most `N + 1` of them, so (Higham, *Accuracy and Stability
//! of Numerical Algorithms*, 2nd ed., Lemma 3.1 and (3.4))
//! ```text
//! |v - (c + sum a_k x_k)| <= gamma_{N+1} (|c| + sum |a_k x_k|),  gamma_k = k u / (1 - k u).
//! ```
//! Without gradual-underflow trouble; a product that underflows adds an
//! absolute error of at most `eta / 2` (sums of subnormals are exact), which
//! after at most `N` further roundings is below `eta`: we add `2 (N + 1) eta`.
//! The right-hand side itself is computed with every operation rounded upwards
//! ([`super::round`]), so the bound returned is rigorous for the exact value
//! of the form at the floating-point data and point.
//!
//! [`exactly_zero`] decides whether the exact value is 0 (an equality that the
//! point satisfies exactly), with error-free transformations (TwoProduct by a
//! fused multiply-add, TwoSum, and Shewchuk's expansion growth).

use crate::ir::LinExpr;

use super::round::{add_up, gamma_up, mul_up, ETA};

/// The computed value of `e` at `x` (unknowns beyond `x` count as 0) and a
/// rigorous bound of its error (see the module doc).
pub fn eval_ball(e: &LinExpr, x: &[f64]) -> (f64, f64) {
    let mut v = e.constant;
    let mut abs = e.constant.abs();
    let mut n = 0usize;
    for (&k, &a) in &e.terms {
        let xk = x.get(k).copied().unwrap_or(0.0);
        v += a * xk;
        abs = add_up(abs, mul_up(a.abs(), xk.abs()));
        n += 1;
    }
    if n == 0 {
        return (v, 0.0); // the constant itself, exact
    }
    let err = add_up(
        mul_up(gamma_up(n + 1), abs),
        mul_up(2.0 * (n + 1) as f64, ETA),
    );
    (v, err)
}

/// [`eval_ball`] at the centre `x` of a box of radii `rad` (empty: a point):
/// the returned bound also covers every point of the box, by
/// `|e(y) - e(x)| <= sum_k |a_k| rad_k` (rounded upwards).
pub fn eval_box(e: &LinExpr, x: &[f64], rad: &[f64]) -> (f64, f64) {
    let (v, err) = eval_ball(e, x);
    if rad.is_empty() {
        return (v, err);
    }
    let spread = e.terms.iter().fold(0.0, |s, (&k, &a)| {
        let r = rad.get(k).copied().unwrap_or(0.0);
        if r == 0.0 {
            s
        } else {
            add_up(s, mul_up(a.abs(), r))
        }
    });
    (v, add_up(err, spread))
}

/// `a + b = s + t` exactly (Knuth's TwoSum), barring overflow.
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let t = (a - (s - bb)) + (b - bb);
    (s, t)
}

/// Adds `b` to the nonoverlapping expansion `e` (Shewchuk's GROW-EXPANSION with
/// zero elimination): the sum of the components stays exact and nonoverlapping.
fn grow(e: &mut Vec<f64>, b: f64) {
    let mut q = b;
    let mut out = Vec::with_capacity(e.len() + 1);
    for &c in e.iter() {
        let (s, h) = two_sum(q, c);
        if h != 0.0 {
            out.push(h);
        }
        q = s;
    }
    if q != 0.0 {
        out.push(q);
    }
    *e = out;
}

/// `Some(true)` when the exact value of `e` at `x` is zero, `Some(false)` when
/// it is provably not zero, `None` when the error-free transformations do not
/// apply (a non-finite value, or a product too small for TwoProduct to be exact).
pub fn exactly_zero(e: &LinExpr, x: &[f64]) -> Option<bool> {
    let mut exp: Vec<f64> = Vec::new();
    grow(&mut exp, e.constant);
    for (&k, &a) in &e.terms {
        let xk = x.get(k).copied().unwrap_or(0.0);
        let p = a * xk;
        if !p.is_finite() {
            return None;
        }
        if p != 0.0 && p.abs() < 1e-280 {
            return None; // the low part of the product could underflow
        }
        if p == 0.0 && a != 0.0 && xk != 0.0 {
            return None; // underflowed product
        }
        let lo = a.mul_add(xk, -p); // exact: a * xk = p + lo
        grow(&mut exp, p);
        grow(&mut exp, lo);
    }
    if exp.iter().any(|c| !c.is_finite()) {
        return None;
    }
    // A nonoverlapping expansion is zero iff it has no (nonzero) component.
    Some(exp.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ball_contains_exact_value() {
        // 0.1 * 3 - 0.3 is not 0 in floating point; the exact value of the
        // form at the floats is tiny but the bound must cover the difference.
        let mut e = LinExpr::constant(-0.3);
        e.add_term(0, 0.1);
        let (v, err) = eval_ball(&e, &[3.0]);
        assert!(err > 0.0 && v.abs() <= 1e-15 && err < 1e-15);
        assert_eq!(exactly_zero(&e, &[3.0]), Some(false));
        let mut z = LinExpr::constant(-1.5);
        z.add_term(0, 0.5);
        assert_eq!(exactly_zero(&z, &[3.0]), Some(true));
    }
}

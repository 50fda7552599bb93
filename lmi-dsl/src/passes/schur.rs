//! Schur complement blocks.
//!
//! Source form (F affine, S affine and symmetric, c > 0 a number):
//! ```text
//! M + c * F' * inv(S) * F <= 0
//! ```
//! Target form:
//! ```text
//! [M, F'; F, -(1/c) * S] <= 0
//! S > 0
//! ```
//! (several such terms give one row and column of blocks each, with `0`
//! between them). The theorem: for S > 0, [M, F'; F, -S] <= 0 if and only
//! if M + F' S^-1 F <= 0 (Schur complement of the block -S < 0). So the pair
//! of target constraints is equivalent to the source one together with the
//! requirement S > 0 that `inv(S)` makes implicit; a scalar S (such as a
//! multiplier lambda) gets `-S * I`.
//!
//! Rejected with a diagnostic: the term on the wrong side (`M - F' inv(S) F
//! <= 0` is not convex in general), `inv` anywhere else in an LMI, and S
//! that is not affine (containing `inv` or a product of decision variables).

use super::algebra::{expand, is_scalar, neg, product, sum, transpose_simplified, Mono, Names};
use super::{as_le_zero, derived, map_constraints};
use crate::diagnostics::Diagnostic;
use crate::syntax::ast::{BinOp, Constraint, Expr, ExprKind, Item, RelOp, Span, Spec};
use crate::syntax::print;
use std::collections::BTreeSet;

/// One Schur term `c * F' * inv(S) * F` found in a constraint.
struct Term {
    f: Expr,
    /// The block: S / c.
    s: Expr,
    /// The matrix required positive definite: S.
    pd: Expr,
}

/// Turns every `F' * inv(S) * F` term of a semidefinite constraint into a block.
pub fn run(spec: &Spec) -> Result<Spec, Vec<Diagnostic>> {
    let names = Names::of(spec);
    let mut existing: BTreeSet<String> = BTreeSet::new();
    for item in &spec.items {
        if let Item::SubjectTo(s) = item {
            for c in &s.constraints {
                existing.insert(print::constraint(c));
            }
        }
    }
    map_constraints(spec, |c| {
        let Some((op, terms)) = as_le_zero(&c.relation) else {
            return Ok(vec![c.clone()]);
        };
        if !terms.iter().any(|(_, e)| has_inv(e)) {
            return Ok(vec![c.clone()]);
        }
        let mut rest = Vec::new();
        let mut schur = Vec::new();
        for (minus, e) in terms {
            if !has_inv(&e) {
                rest.push((minus, e));
                continue;
            }
            let t = schur_term(c, &e, minus, &names)?;
            schur.push(t);
        }
        let span = c.span;
        let m = sum(rest, span);
        let k = schur.len();
        let zero = || Expr::new(ExprKind::Num(0.0), span);
        let mut rows = Vec::with_capacity(k + 1);
        let mut first = vec![m];
        first.extend(schur.iter().map(|t| transpose_simplified(&t.f, &names)));
        rows.push(first);
        for (i, t) in schur.iter().enumerate() {
            let mut row = vec![t.f.clone()];
            for j in 0..k {
                row.push(if i == j {
                    neg_s(&t.s, &names, span)
                } else {
                    zero()
                });
            }
            rows.push(row);
        }
        let mut out = vec![derived(c, Expr::new(ExprKind::Block(rows), span), op)];
        for t in &schur {
            let mut pd = derived(c, t.pd.clone(), RelOp::Gt);
            pd.label = None;
            let text = print::constraint(&pd);
            if existing.insert(text) {
                out.push(pd);
            }
        }
        Ok(out)
    })
}

/// Whether `e` calls `inv`.
fn has_inv(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Call { func, args } => func.name == "inv" || args.iter().any(has_inv),
        ExprKind::Block(rows) => rows.iter().flatten().any(has_inv),
        ExprKind::Neg(a) | ExprKind::Transpose(a) | ExprKind::Index { base: a, .. } => has_inv(a),
        ExprKind::Binary {
            op: BinOp::Div,
            lhs,
            rhs,
        } => has_inv(lhs) || !matches!(rhs.kind, ExprKind::Num(_)) || has_inv(rhs),
        ExprKind::Binary { lhs, rhs, .. } => has_inv(lhs) || has_inv(rhs),
        _ => false,
    }
}

/// The factors of a product chain, in order.
fn chain(e: &Expr, out: &mut Vec<Expr>) {
    match &e.kind {
        ExprKind::Binary {
            op: BinOp::Mul,
            lhs,
            rhs,
        } => {
            chain(lhs, out);
            chain(rhs, out);
        }
        _ => out.push(e.clone()),
    }
}

fn reject(c: &Constraint, e: &Expr, why: &str) -> Diagnostic {
    Diagnostic::new(format!("cannot make a Schur block of `{}`", print::expr(e)), e.span, why)
        .with_label(c.span, "in this constraint")
        .with_note("a Schur block needs a term `F' * inv(S) * F` added on the smaller side of `<=` (F affine, S affine and symmetric)")
}

fn schur_term(c: &Constraint, e: &Expr, minus: bool, names: &Names) -> Result<Term, Diagnostic> {
    let mut fs = Vec::new();
    chain(e, &mut fs);
    let inv_at: Vec<usize> = (0..fs.len())
        .filter(|&i| matches!(&fs[i].kind, ExprKind::Call { func, .. } if func.name == "inv"))
        .collect();
    let [i] = inv_at.as_slice() else {
        return Err(reject(
            c,
            e,
            "expected exactly one `inv(S)` between F' and F",
        ));
    };
    let ExprKind::Call { args, .. } = &fs[*i].kind else {
        return Err(reject(c, e, "expected `inv(S)`"));
    };
    let [s] = args.as_slice() else {
        return Err(reject(c, e, "`inv` takes one argument"));
    };
    // leading numbers are the coefficient c
    let mut coef = if minus { -1.0 } else { 1.0 };
    let mut left: Vec<Expr> = Vec::new();
    for f in &fs[..*i] {
        match (&f.kind, left.is_empty()) {
            (ExprKind::Num(v), true) => coef *= v,
            _ => left.push(f.clone()),
        }
    }
    let right: Vec<Expr> = fs[i + 1..].to_vec();
    if left.is_empty() || right.is_empty() {
        return Err(reject(
            c,
            e,
            "`inv(S)` needs F' on its left and F on its right",
        ));
    }
    if coef <= 0.0 {
        return Err(reject(
            c,
            e,
            "the term is subtracted: M - F' inv(S) F <= 0 is not convex in general",
        ));
    }
    let f = product(right);
    let l = product(left);
    let as_monos = |x: &Expr| {
        expand(x, names)
            .map(super::algebra::collect)
            .map_err(|a| Diagnostic::new(a.message, a.span, "here"))
    };
    let fm = as_monos(&f)?;
    let lt: Vec<Mono> = as_monos(&l)?.iter().map(|m| m.transpose(names)).collect();
    let keys = |v: &[Mono]| {
        let mut k: Vec<String> = v
            .iter()
            .map(|m| format!("{:e} {}", m.coef, m.key()))
            .collect();
        k.sort();
        k
    };
    if keys(&fm) != keys(&lt) {
        return Err(reject(
            c,
            e,
            "the factor on the left of `inv` is not the transpose of the one on its right",
        ));
    }
    if has_inv(s) {
        return Err(reject(c, e, "S is not affine: it contains `inv`"));
    }
    let sm = as_monos(s)?;
    if sm.iter().any(|m| m.variable_factors(names) > 1)
        || fm.iter().any(|m| m.variable_factors(names) > 1)
    {
        return Err(reject(c, e, "not affine: a product of decision variables"));
    }
    let pd = s.clone();
    let s = if coef == 1.0 {
        s.clone()
    } else {
        product(vec![
            Expr::new(ExprKind::Num(1.0 / coef), s.span),
            s.clone(),
        ])
    };
    Ok(Term { f, s, pd })
}

/// `-S`, or `-S * I` when S is a scalar expression (names of scalars and numbers only).
fn neg_s(s: &Expr, names: &Names, span: Span) -> Expr {
    let scalar = is_scalar(s, names);
    // -(c * S) printed as -c * S
    let ns = match &s.kind {
        ExprKind::Binary {
            op: BinOp::Mul,
            lhs,
            rhs,
        } if matches!(lhs.kind, ExprKind::Num(_)) => {
            product(vec![neg((**lhs).clone()), (**rhs).clone()])
        }
        _ => neg(s.clone()),
    };
    if scalar {
        product(vec![ns, Expr::new(ExprKind::Identity, span)])
    } else {
        ns
    }
}

//! Young / Petersen elimination of norm-bounded uncertainty.
//!
//! Source form (R an `uncertain` with `R * R' <= Q`, for example Q = DR * DR'):
//! ```text
//! M + He(L * R * N) <= 0   for all R
//! ```
//! Target form, with a fresh scalar multiplier `lambda`:
//! ```text
//! M + lambda * L * Q * L' + N' * inv(lambda) * N <= 0
//! ```
//! (the [`super::schur`] pass then makes the last term a block). When N is
//! constant and L depends on the decision variables (the mirror case) the
//! roles swap: `M + mu * N' * N + (X' * L')' * inv(mu) * (X' * L') <= 0` with
//! Q written as `X * X'`.
//!
//! The pass finds L and N itself: it expands the terms that mention R into
//! monomials, checks that each is linear in R and has its transpose beside
//! it, and groups `sum_k c_k A_k R B_k` by a common left factor (L = A,
//! N = sum c_k B_k) or a common right factor. L must be constant and N
//! affine in the decision variables (or the mirror), so the result is affine
//! in (lambda, decision variables) once the Schur pass has run.
//!
//! Why it is sound: for any R with R R' <= Q and lambda > 0, Young's
//! inequality gives He(L R N) <= lambda L R R' L' + N' N / lambda
//! <= lambda L Q L' + N' N / lambda, so the target implies the source.
//! Why it loses nothing: {R : R R' <= Q} = {Q^(1/2) V : V V' <= I} (Douglas'
//! lemma), and by Petersen's lemma M + He(L Q^(1/2) V N) < 0 for all
//! ||V|| <= 1 holds if and only if some lambda > 0 gives
//! M + lambda L Q L' + N' N / lambda < 0 — for strict inequalities, and for
//! non-strict ones when L Q^(1/2) and N are both nonzero. Each uncertainty of
//! a constraint is eliminated in turn with its own multiplier; with several
//! independent blocks the step is sound but may be conservative (the
//! S-procedure with more than one multiplier is not lossless in general).

use super::algebra::{
    collect, expand, mono_expr, monos_expr, name, product, sum, transpose, Factor, Mono, Names,
};
use super::{as_le_zero, derived, map_constraints};
use crate::diagnostics::Diagnostic;
use crate::syntax::ast::{
    Constraint, Expr, ExprKind, Ident, Item, RelOp, Span, Spec, UncertainDecl, VarDecl, VarType,
};
use crate::syntax::print;
use std::collections::{BTreeMap, BTreeSet};

/// The bound of a declared uncertainty: `R * R' <= bound`.
struct Bound {
    rhs: Expr,
}

/// Eliminates every `for all` of the specification.
pub fn run(spec: &Spec) -> Result<Spec, Vec<Diagnostic>> {
    let mut names = Names::of(spec);
    let mut bounds: BTreeMap<String, Result<Bound, Diagnostic>> = BTreeMap::new();
    for item in &spec.items {
        if let Item::Uncertain(u) = item {
            bounds.insert(u.name.name.clone(), bound_of(u, &names));
        }
    }
    let mut multipliers: Vec<(String, Span)> = Vec::new();
    let out = map_constraints(spec, |c| {
        if c.for_all.is_empty() {
            return Ok(vec![c.clone()]);
        }
        let Some((op, mut terms)) = as_le_zero(&c.relation) else {
            return Err(Diagnostic::new(
                "`for all` needs a semidefinite constraint",
                c.relation.op_span,
                "here",
            )
            .with_note(
                "expected `<=`, `<`, `>=` or `>`; found an equality or an elementwise order",
            ));
        };
        for r in &c.for_all {
            let bound = match bounds.get(&r.name) {
                Some(Ok(b)) => b,
                Some(Err(d)) => return Err(d.clone()),
                None => {
                    return Err(Diagnostic::new(
                        format!("`{}` is not a declared uncertainty", r.name),
                        r.span,
                        "expected a name declared with `uncertain`",
                    ))
                }
            };
            let lambda = names.fresh("lambda");
            terms = eliminate(c, terms, r, bound, &lambda, &mut names)?;
            multipliers.push((lambda, c.span));
        }
        Ok(vec![derived(c, sum(terms, c.span), op)])
    })?;
    // Declare the multipliers, and drop the uncertainties no constraint mentions any more.
    let mut used = BTreeSet::new();
    for item in &out.items {
        if let Item::SubjectTo(s) = item {
            for c in &s.constraints {
                for r in &c.for_all {
                    used.insert(r.name.clone());
                }
            }
        }
    }
    let mut items = Vec::new();
    let mut declared = false;
    for item in out.items {
        if let Item::Uncertain(u) = &item {
            if !used.contains(&u.name.name) {
                continue;
            }
        }
        if matches!(item, Item::SubjectTo(_)) && !declared {
            declared = true;
            for (m, span) in &multipliers {
                items.push(Item::Var(VarDecl {
                    names: vec![Ident {
                        name: m.clone(),
                        span: *span,
                    }],
                    ty: VarType::Scalar,
                    span: *span,
                }));
            }
        }
        items.push(item);
    }
    Ok(Spec { items })
}

fn bound_of(u: &UncertainDecl, names: &Names) -> Result<Bound, Diagnostic> {
    let missing = || {
        Diagnostic::new(
            format!("the uncertainty `{}` has no usable bound", u.name.name),
            u.span,
            "expected `where R * R' <= Q`",
        )
        .with_note(format!(
            "write `uncertain {0} : p x q where {0} * {0}' <= DR * DR'`",
            u.name.name
        ))
    };
    let b = u.bound.as_ref().ok_or_else(missing)?;
    if b.op != RelOp::Le {
        return Err(missing());
    }
    let lhs = expand(&b.lhs, names).map_err(|_| missing())?;
    let key = format!("{0} * ({0})'", u.name.name);
    if lhs.len() != 1 || lhs[0].coef != 1.0 || lhs[0].key() != key {
        return Err(Diagnostic::new(
            format!(
                "the bound of `{}` must be of the form `{0} * {0}' <= Q`",
                u.name.name
            ),
            b.lhs.span,
            format!("found `{}`", print::expr(&b.lhs)),
        ));
    }
    Ok(Bound { rhs: b.rhs.clone() })
}

/// A monomial split around its one uncertain factor: `coef * left * R * right`.
struct Split {
    coef: f64,
    left: Vec<Factor>,
    right: Vec<Factor>,
}

fn key(fs: &[Factor]) -> String {
    Mono {
        coef: 1.0,
        factors: fs.to_vec(),
    }
    .key()
}

fn err(c: &Constraint, msg: String, label: &str) -> Diagnostic {
    Diagnostic::new(msg, c.span, label)
}

/// Replaces the terms of `E <= 0` that mention `r` by the Young bound.
fn eliminate(
    c: &Constraint,
    terms: Vec<(bool, Expr)>,
    r: &Ident,
    bound: &Bound,
    lambda: &str,
    names: &mut Names,
) -> Result<Vec<(bool, Expr)>, Diagnostic> {
    let rset = BTreeSet::from([r.name.clone()]);
    // The derived terms take the place of the first term that mentions R.
    let at = terms
        .iter()
        .position(|(_, e)| super::algebra::mentions(e, &rset))
        .unwrap_or(terms.len());
    let (with_r, kept): (Vec<_>, Vec<_>) = terms
        .into_iter()
        .enumerate()
        .partition(|(_, (_, e))| super::algebra::mentions(e, &rset));
    let with_r: Vec<(bool, Expr)> = with_r.into_iter().map(|(_, t)| t).collect();
    let (mut before, after): (Vec<_>, Vec<_>) = kept.into_iter().partition(|(i, _)| *i < at);
    let after: Vec<(bool, Expr)> = after.into_iter().map(|(_, t)| t).collect();
    let mut kept: Vec<(bool, Expr)> = before.drain(..).map(|(_, t)| t).collect();
    if with_r.is_empty() {
        return Err(err(
            c,
            format!(
                "`for all {}`, but the constraint does not mention `{}`",
                r.name, r.name
            ),
            "this constraint",
        ));
    }
    let mut monos = Vec::new();
    for (minus, e) in &with_r {
        let m = expand(e, names).map_err(|a| Diagnostic::new(a.message, a.span, "here"))?;
        monos.extend(m.into_iter().map(|mut x| {
            if *minus {
                x.coef = -x.coef;
            }
            x
        }));
    }
    let monos = collect(monos);
    let is_r = |f: &Factor| matches!(&f.atom.kind, ExprKind::Name(n) if n == &r.name);
    let mut plain = Vec::new();
    let mut straight: Vec<Split> = Vec::new();
    let mut transposed: Vec<Mono> = Vec::new();
    for m in monos {
        let hits: Vec<usize> = (0..m.factors.len())
            .filter(|&i| is_r(&m.factors[i]))
            .collect();
        let inside = m
            .factors
            .iter()
            .any(|f| !is_r(f) && super::algebra::mentions(&f.atom, &rset));
        if inside {
            return Err(err(
                c,
                format!("`{}` appears inside a call or block; the pass needs it as a factor of products", r.name),
                "in this constraint",
            ));
        }
        match hits.as_slice() {
            [] => plain.push(m),
            [i] if !m.factors[*i].transposed => straight.push(Split {
                coef: m.coef,
                left: m.factors[..*i].to_vec(),
                right: m.factors[i + 1..].to_vec(),
            }),
            [_] => transposed.push(m),
            _ => {
                return Err(err(
                    c,
                    format!(
                        "`{}` appears more than once in the product `{}`",
                        r.name,
                        m.key()
                    ),
                    "not linear in the uncertainty",
                ))
            }
        }
    }
    // Each L R N needs its transpose N' R' L' beside it: together He(L R N).
    for s in &straight {
        let m = Mono {
            coef: s.coef,
            factors: s
                .left
                .iter()
                .cloned()
                .chain(std::iter::once(Factor {
                    atom: name(&r.name, r.span),
                    transposed: false,
                }))
                .chain(s.right.iter().cloned())
                .collect(),
        };
        let t = m.transpose(names);
        match transposed
            .iter()
            .position(|x| x.key() == t.key() && x.coef == t.coef)
        {
            Some(p) => {
                transposed.remove(p);
            }
            None => {
                return Err(err(
                    c,
                    format!("the term `{}` has no transposed partner", m.key()),
                    "not symmetric in the uncertainty",
                )
                .with_note(
                    "the robust form is `M + He(L * R * N) <= 0`: each L R N comes with N' R' L'",
                ))
            }
        }
    }
    if let Some(m) = transposed.first() {
        return Err(err(
            c,
            format!("the term `{}` has no transposed partner", m.key()),
            "not symmetric in the uncertainty",
        ));
    }
    // Every term with R cancelled in the expansion (e.g. `He(0 * R * N)`).
    if straight.is_empty() {
        return Err(err(
            c,
            format!(
                "`for all {}`, but the terms with `{}` cancel out",
                r.name, r.name
            ),
            "this constraint does not depend on the uncertainty",
        )
        .with_note(format!(
            "remove `for all {}` (or the terms that cancel)",
            r.name
        )));
    }
    // Group by a common left factor (L), else by a common right factor (N).
    let (l, n): (Vec<Mono>, Vec<Mono>) = if straight
        .iter()
        .all(|s| key(&s.left) == key(&straight[0].left))
    {
        (
            vec![Mono {
                coef: 1.0,
                factors: straight[0].left.clone(),
            }],
            straight
                .iter()
                .map(|s| Mono {
                    coef: s.coef,
                    factors: s.right.clone(),
                })
                .collect(),
        )
    } else if straight
        .iter()
        .all(|s| key(&s.right) == key(&straight[0].right))
    {
        (
            straight
                .iter()
                .map(|s| Mono {
                    coef: s.coef,
                    factors: s.left.clone(),
                })
                .collect(),
            vec![Mono {
                coef: 1.0,
                factors: straight[0].right.clone(),
            }],
        )
    } else {
        return Err(err(
            c,
            format!(
                "`{}` enters through products with different factors on both sides",
                r.name
            ),
            "cannot write these terms as He(L * R * N)",
        ));
    };
    let l_var = l.iter().any(|m| m.variable_factors(names) > 0);
    let n_var = n.iter().any(|m| m.variable_factors(names) > 0);
    if l.iter().chain(&n).any(|m| m.variable_factors(names) > 1) {
        return Err(err(
            c,
            "a factor next to the uncertainty is not affine in the decision variables".into(),
            "products of decision variables",
        ));
    }
    let span = c.span;
    let lam = name(lambda, span);
    if !plain.is_empty() {
        kept.push((false, monos_expr(&plain, names, span)));
    }
    let q = bound.rhs.clone();
    match (l_var, n_var) {
        (false, _) => {
            // lambda * L * Q * L'  and  N' * inv(lambda) * N
            kept.push((false, sandwich(lam.clone(), &l, q, names, span)));
            kept.push((false, schur_form(&n, lam, names, span)));
        }
        (true, false) => {
            // mirror: mu * N' * N  and  (X' * L')' * inv(mu) * (X' * L'), Q = X * X'
            let x = factor_of_square(&q).ok_or_else(|| {
                err(
                    c,
                    format!("the uncertainty `{}` multiplies decision variables on its left", r.name),
                    "mirror case",
                )
                .with_note("write its bound as `R * R' <= X * X'` so that the pass can form the Schur block")
            })?;
            let nt: Vec<Mono> = n.iter().map(|m| m.transpose(names)).collect();
            let n_expr = monos_expr(&n, names, span);
            let nt_expr = monos_expr(&nt, names, span);
            kept.push((false, product(vec![lam.clone(), nt_expr, n_expr])));
            let lt: Vec<Mono> = l.iter().map(|m| m.transpose(names)).collect();
            let f = product(vec![transpose(x), monos_expr(&lt, names, span)]);
            kept.push((
                false,
                product(vec![
                    transpose(f.clone()),
                    super::algebra::call("inv", vec![lam], span),
                    f,
                ]),
            ));
        }
        (true, true) => {
            return Err(err(
                c,
                format!("decision variables on both sides of `{}`", r.name),
                "the Young bound would not be affine",
            )
            .with_note("L in He(L * R * N) or N must be constant"))
        }
    }
    kept.extend(after);
    Ok(kept)
}

/// `lambda * L * Q * L'`, with `L = c * F` simplified to `c^2 * lambda * F * Q * F'`.
fn sandwich(lam: Expr, l: &[Mono], q: Expr, names: &Names, span: Span) -> Expr {
    if let [m] = l {
        let c2 = m.coef * m.coef;
        let mut fs: Vec<Expr> = Vec::new();
        if c2 != 1.0 {
            fs.push(Expr::new(ExprKind::Num(c2), span));
        }
        fs.push(lam);
        let (_, fe) = mono_expr(
            &Mono {
                coef: 1.0,
                factors: m.factors.clone(),
            },
            span,
        );
        let has_f = !m.factors.is_empty()
            && !m
                .factors
                .iter()
                .all(|f| matches!(f.atom.kind, ExprKind::Identity));
        if has_f {
            fs.push(fe);
        }
        fs.extend(chain_factors(&q));
        if has_f {
            let (_, ft) = mono_expr(
                &Mono {
                    coef: 1.0,
                    factors: m.factors.clone(),
                }
                .transpose(names),
                span,
            );
            fs.push(ft);
        }
        return product(fs);
    }
    let le = monos_expr(l, names, span);
    let mut fs = vec![lam, le.clone()];
    fs.extend(chain_factors(&q));
    fs.push(transpose(le));
    product(fs)
}

/// `N' * inv(lambda) * N`, with `N = c * G` written `G' * inv(lambda) * G` when c = ±1.
fn schur_form(n: &[Mono], lam: Expr, names: &Names, span: Span) -> Expr {
    let inv = super::algebra::call("inv", vec![lam], span);
    let (g, gt) = match n {
        [m] if m.coef.abs() == 1.0 => {
            let one = Mono {
                coef: 1.0,
                factors: m.factors.clone(),
            };
            (
                mono_expr(&one, span).1,
                mono_expr(&one.transpose(names), span).1,
            )
        }
        _ => {
            let nt: Vec<Mono> = n.iter().map(|m| m.transpose(names)).collect();
            (monos_expr(n, names, span), monos_expr(&nt, names, span))
        }
    };
    product(vec![gt, inv, g])
}

/// X when `q` is written `X * X'`.
fn factor_of_square(q: &Expr) -> Option<Expr> {
    if let ExprKind::Binary {
        op: crate::syntax::ast::BinOp::Mul,
        lhs,
        rhs,
    } = &q.kind
    {
        if let ExprKind::Transpose(inner) = &rhs.kind {
            if print::expr(inner) == print::expr(lhs) {
                return Some((**lhs).clone());
            }
        }
    }
    None
}

/// The factors of a product chain `A * B * C` (the expression itself otherwise).
fn chain_factors(e: &Expr) -> Vec<Expr> {
    match &e.kind {
        ExprKind::Binary {
            op: crate::syntax::ast::BinOp::Mul,
            lhs,
            rhs,
        } => {
            let mut v = chain_factors(lhs);
            v.extend(chain_factors(rhs));
            v
        }
        _ => vec![e.clone()],
    }
}

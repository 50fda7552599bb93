//! A small symbolic algebra on AST expressions, for the rewriting passes.
//!
//! An expression is expanded into a sum of *monomials* `c * F1 * F2 * ... * Fk`
//! (a real coefficient times a product of factors, each an atom such as a
//! name, `I`, a literal or a call, possibly transposed). Products distribute
//! over sums, `He(M)` becomes `M + M'`, and `(F1 ... Fk)' = Fk' ... F1'` with
//! `X'' = X` and symmetric atoms (`I`, numbers, scalars, `sym`/`diag`
//! variables, params) equal to their own transposes. This is exact algebra:
//! the sum of the monomials equals the expression entry by entry.

use crate::syntax::ast::{BinOp, Expr, ExprKind, Ident, Item, Span, Spec, VarType};
use crate::syntax::print;
use std::collections::BTreeSet;

/// What the passes know of the names of a specification.
#[derive(Clone, Debug, Default)]
pub struct Names {
    /// Decision variables.
    pub vars: BTreeSet<String>,
    /// Names whose value is symmetric by declaration (sym/diag/scalar
    /// variables and params).
    pub symmetric: BTreeSet<String>,
    /// Scalar variables and params.
    pub scalars: BTreeSet<String>,
    /// Every declared name, to make fresh ones.
    pub all: BTreeSet<String>,
}

impl Names {
    pub fn of(spec: &Spec) -> Names {
        let mut n = Names::default();
        for item in &spec.items {
            match item {
                Item::Var(v) => {
                    for id in &v.names {
                        n.vars.insert(id.name.clone());
                        n.all.insert(id.name.clone());
                        if !matches!(v.ty, VarType::Mat(..)) {
                            n.symmetric.insert(id.name.clone());
                        }
                        if matches!(v.ty, VarType::Scalar) {
                            n.scalars.insert(id.name.clone());
                        }
                    }
                }
                Item::Param(p) => {
                    n.symmetric.insert(p.name.name.clone());
                    n.scalars.insert(p.name.name.clone());
                    n.all.insert(p.name.name.clone());
                }
                Item::Dim(d) => {
                    n.all.insert(d.name.name.clone());
                }
                Item::Data(d) => {
                    n.all.insert(d.name.name.clone());
                }
                Item::Uncertain(u) => {
                    n.all.insert(u.name.name.clone());
                }
                Item::Output(o) => {
                    n.all.insert(o.name.name.clone());
                }
                Item::SubjectTo(_) | Item::Objective(_) => {}
            }
        }
        n
    }

    /// `base`, or `base_2`, `base_3`, ... : the first that is not declared.
    pub fn fresh(&mut self, base: &str) -> String {
        let mut name = base.to_string();
        let mut k = 2;
        while self.all.contains(&name) {
            name = format!("{base}_{k}");
            k += 1;
        }
        self.all.insert(name.clone());
        name
    }
}

/// One factor of a monomial: an atom, transposed or not.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    pub atom: Expr,
    pub transposed: bool,
}

/// `coef * factors[0] * factors[1] * ...`; no factors means the scalar `coef`.
#[derive(Clone, Debug, PartialEq)]
pub struct Mono {
    pub coef: f64,
    pub factors: Vec<Factor>,
}

/// Why an expression could not be put in monomial form.
#[derive(Clone, Debug)]
pub struct AlgebraError {
    pub span: Span,
    pub message: String,
}

fn is_identity(f: &Factor) -> bool {
    matches!(f.atom.kind, ExprKind::Identity)
}

impl Mono {
    fn scalar(c: f64) -> Mono {
        Mono {
            coef: c,
            factors: vec![],
        }
    }

    /// The product `self * other`, dropping identities next to other factors.
    fn times(&self, other: &Mono) -> Mono {
        let mut factors: Vec<Factor> = self.factors.iter().chain(&other.factors).cloned().collect();
        if factors.iter().any(|f| !is_identity(f)) {
            factors.retain(|f| !is_identity(f));
        } else if factors.len() > 1 {
            factors.truncate(1);
        }
        Mono {
            coef: self.coef * other.coef,
            factors,
        }
    }

    /// The transpose: factors reversed, each transposed (symmetric atoms stay as they are).
    pub fn transpose(&self, names: &Names) -> Mono {
        let factors = self
            .factors
            .iter()
            .rev()
            .map(|f| Factor {
                atom: f.atom.clone(),
                transposed: if symmetric_atom(&f.atom, names) {
                    false
                } else {
                    !f.transposed
                },
            })
            .collect();
        Mono {
            coef: self.coef,
            factors,
        }
    }

    /// The product of the factors as text, a key for comparing monomials.
    pub fn key(&self) -> String {
        self.factors
            .iter()
            .map(factor_text)
            .collect::<Vec<_>>()
            .join(" * ")
    }

    /// Whether a factor mentions any of `names`.
    pub fn mentions(&self, names: &BTreeSet<String>) -> bool {
        self.factors.iter().any(|f| mentions(&f.atom, names))
    }

    /// Number of factors that mention a decision variable.
    pub fn variable_factors(&self, names: &Names) -> usize {
        self.factors
            .iter()
            .filter(|f| mentions(&f.atom, &names.vars))
            .count()
    }
}

fn factor_text(f: &Factor) -> String {
    let t = print::expr(&f.atom);
    if f.transposed {
        format!("({t})'")
    } else {
        t
    }
}

/// Whether an atom is symmetric by construction.
pub fn symmetric_atom(e: &Expr, names: &Names) -> bool {
    match &e.kind {
        ExprKind::Identity | ExprKind::Num(_) => true,
        ExprKind::Name(n) => names.symmetric.contains(n),
        ExprKind::Call { func, args } => match func.name.as_str() {
            "inv" | "eye" => args.iter().all(|a| symmetric_atom(a, names)),
            _ => false,
        },
        _ => false,
    }
}

/// Whether `e` mentions any of `names`.
pub fn mentions(e: &Expr, names: &BTreeSet<String>) -> bool {
    match &e.kind {
        ExprKind::Name(n) => names.contains(n),
        ExprKind::Num(_) | ExprKind::Identity | ExprKind::Literal(_) => false,
        ExprKind::Block(rows) => rows.iter().flatten().any(|x| mentions(x, names)),
        ExprKind::Call { args, .. } => args.iter().any(|x| mentions(x, names)),
        ExprKind::Neg(a) | ExprKind::Transpose(a) | ExprKind::Index { base: a, .. } => {
            mentions(a, names)
        }
        ExprKind::Binary { lhs, rhs, .. } => mentions(lhs, names) || mentions(rhs, names),
    }
}

/// Expands `e` into monomials (see the module doc).
pub fn expand(e: &Expr, names: &Names) -> Result<Vec<Mono>, AlgebraError> {
    Ok(match &e.kind {
        ExprKind::Num(v) => vec![Mono::scalar(*v)],
        ExprKind::Name(_)
        | ExprKind::Identity
        | ExprKind::Literal(_)
        | ExprKind::Block(_)
        | ExprKind::Index { .. } => {
            vec![Mono {
                coef: 1.0,
                factors: vec![Factor {
                    atom: e.clone(),
                    transposed: false,
                }],
            }]
        }
        ExprKind::Call { func, args } if func.name == "He" && args.len() == 1 => {
            let m = expand(&args[0], names)?;
            let t: Vec<Mono> = m.iter().map(|x| x.transpose(names)).collect();
            m.into_iter().chain(t).collect()
        }
        ExprKind::Call { .. } => {
            vec![Mono {
                coef: 1.0,
                factors: vec![Factor {
                    atom: e.clone(),
                    transposed: false,
                }],
            }]
        }
        ExprKind::Neg(a) => {
            let mut m = expand(a, names)?;
            for x in &mut m {
                x.coef = -x.coef;
            }
            m
        }
        ExprKind::Transpose(a) => expand(a, names)?
            .iter()
            .map(|x| x.transpose(names))
            .collect(),
        ExprKind::Binary { op, lhs, rhs } => {
            let l = expand(lhs, names)?;
            match op {
                BinOp::Add => l.into_iter().chain(expand(rhs, names)?).collect(),
                BinOp::Sub => {
                    let mut r = expand(rhs, names)?;
                    for x in &mut r {
                        x.coef = -x.coef;
                    }
                    l.into_iter().chain(r).collect()
                }
                BinOp::Mul => {
                    let r = expand(rhs, names)?;
                    let mut out = Vec::with_capacity(l.len() * r.len());
                    for a in &l {
                        for b in &r {
                            out.push(a.times(b));
                        }
                    }
                    out
                }
                BinOp::Div => match &rhs.kind {
                    ExprKind::Num(v) if *v != 0.0 => l
                        .into_iter()
                        .map(|m| Mono {
                            coef: m.coef / v,
                            ..m
                        })
                        .collect(),
                    _ => {
                        // X / s for a scalar s: X * inv(s)
                        let inv = call("inv", vec![(**rhs).clone()], rhs.span);
                        let f = Mono {
                            coef: 1.0,
                            factors: vec![Factor {
                                atom: inv,
                                transposed: false,
                            }],
                        };
                        l.iter().map(|m| m.times(&f)).collect()
                    }
                },
            }
        }
    })
}

/// Drops zero monomials and merges those with the same factors.
pub fn collect(monos: Vec<Mono>) -> Vec<Mono> {
    let mut out: Vec<Mono> = Vec::new();
    for m in monos {
        if let Some(x) = out.iter_mut().find(|x| x.key() == m.key()) {
            x.coef += m.coef;
        } else {
            out.push(m);
        }
    }
    out.retain(|m| m.coef != 0.0);
    out
}

pub fn call(name: &str, args: Vec<Expr>, span: Span) -> Expr {
    Expr::new(
        ExprKind::Call {
            func: Ident {
                name: name.into(),
                span,
            },
            args,
        },
        span,
    )
}

pub fn name(n: &str, span: Span) -> Expr {
    Expr::new(ExprKind::Name(n.into()), span)
}

pub fn binary(op: BinOp, lhs: Expr, rhs: Expr) -> Expr {
    let span = lhs.span.to(rhs.span);
    Expr::new(
        ExprKind::Binary {
            op,
            lhs: Box::new(lhs),
            rhs: Box::new(rhs),
        },
        span,
    )
}

pub fn transpose(e: Expr) -> Expr {
    let span = e.span;
    Expr::new(ExprKind::Transpose(Box::new(e)), span)
}

pub fn neg(e: Expr) -> Expr {
    let span = e.span;
    Expr::new(ExprKind::Neg(Box::new(e)), span)
}

/// The product `f1 * f2 * ...` (at least one factor).
pub fn product(factors: Vec<Expr>) -> Expr {
    let mut it = factors.into_iter();
    let first = it
        .next()
        .unwrap_or_else(|| Expr::new(ExprKind::Num(1.0), Span::default()));
    it.fold(first, |acc, f| binary(BinOp::Mul, acc, f))
}

/// A monomial as an expression with a non-negative leading coefficient, and
/// whether it is to be subtracted.
pub fn mono_expr(m: &Mono, span: Span) -> (bool, Expr) {
    let mut factors: Vec<Expr> = m
        .factors
        .iter()
        .map(|f| {
            if f.transposed {
                transpose(f.atom.clone())
            } else {
                f.atom.clone()
            }
        })
        .collect();
    let c = m.coef.abs();
    if c != 1.0 || factors.is_empty() {
        factors.insert(0, Expr::new(ExprKind::Num(c), span));
    }
    (m.coef < 0.0, product(factors))
}

/// `t1 + t2 - t3 ...` from signed terms (`true` = subtract); `0` when empty.
pub fn sum(terms: Vec<(bool, Expr)>, span: Span) -> Expr {
    let mut it = terms.into_iter();
    let Some((neg0, first)) = it.next() else {
        return Expr::new(ExprKind::Num(0.0), span);
    };
    let first = if neg0 { neg(first) } else { first };
    it.fold(first, |acc, (minus, t)| {
        binary(if minus { BinOp::Sub } else { BinOp::Add }, acc, t)
    })
}

/// The sum of monomials, with pairs `m + m'` (m not symmetric) folded back
/// into `He(m)` so the text stays close to what a person writes.
pub fn monos_expr(monos: &[Mono], names: &Names, span: Span) -> Expr {
    let mut used = vec![false; monos.len()];
    let mut terms = Vec::new();
    for i in 0..monos.len() {
        if used[i] {
            continue;
        }
        used[i] = true;
        let t = monos[i].transpose(names);
        let partner = if t.key() != monos[i].key() {
            (i + 1..monos.len())
                .find(|&j| !used[j] && monos[j].key() == t.key() && monos[j].coef == monos[i].coef)
        } else {
            None
        };
        let (minus, e) = mono_expr(&monos[i], span);
        match partner {
            Some(j) => {
                used[j] = true;
                terms.push((minus, he_of(e, span)));
            }
            None => terms.push((minus, e)),
        }
    }
    sum(terms, span)
}

/// `He(e)`, or `c * He(rest)` when `e` is `c * rest` with a number `c`.
fn he_of(e: Expr, span: Span) -> Expr {
    if let ExprKind::Binary {
        op: BinOp::Mul,
        lhs,
        rhs,
    } = &e.kind
    {
        if matches!(lhs.kind, ExprKind::Num(_)) {
            return binary(
                BinOp::Mul,
                (**lhs).clone(),
                call("He", vec![(**rhs).clone()], span),
            );
        }
        // a leading number deeper in a left-nested product
        if let Some((c, rest)) = split_leading_number(&e) {
            return binary(BinOp::Mul, c, call("He", vec![rest], span));
        }
    }
    call("He", vec![e], span)
}

fn split_leading_number(e: &Expr) -> Option<(Expr, Expr)> {
    match &e.kind {
        ExprKind::Binary {
            op: BinOp::Mul,
            lhs,
            rhs,
        } => {
            if matches!(lhs.kind, ExprKind::Num(_)) {
                Some(((**lhs).clone(), (**rhs).clone()))
            } else {
                let (c, rest) = split_leading_number(lhs)?;
                Some((c, binary(BinOp::Mul, rest, (**rhs).clone())))
            }
        }
        _ => None,
    }
}

/// The top-level additive terms of `e`, with their signs (`true` = subtracted).
pub fn terms(e: &Expr) -> Vec<(bool, Expr)> {
    let mut out = Vec::new();
    signed_terms(e, false, &mut out);
    out.into_iter().map(|(m, t)| (m, t.clone())).collect()
}

/// [`terms`] without copying: the terms of `e` appended to `out`, each
/// with its sign (`true` = subtracted; `minus` flips them all).
pub fn signed_terms<'e>(e: &'e Expr, minus: bool, out: &mut Vec<(bool, &'e Expr)>) {
    match &e.kind {
        ExprKind::Binary {
            op: BinOp::Add,
            lhs,
            rhs,
        } => {
            signed_terms(lhs, minus, out);
            signed_terms(rhs, minus, out);
        }
        ExprKind::Binary {
            op: BinOp::Sub,
            lhs,
            rhs,
        } => {
            signed_terms(lhs, minus, out);
            signed_terms(rhs, !minus, out);
        }
        ExprKind::Neg(a) => signed_terms(a, !minus, out),
        _ => out.push((minus, e)),
    }
}

/// Whether `e` is the number 0.
pub fn is_zero(e: &Expr) -> bool {
    matches!(e.kind, ExprKind::Num(v) if v == 0.0)
}

/// Whether `e` is a scalar by construction: numbers and names of scalars and
/// params combined by arithmetic.
pub fn is_scalar(e: &Expr, names: &Names) -> bool {
    match &e.kind {
        ExprKind::Num(_) => true,
        ExprKind::Name(n) => names.scalars.contains(n),
        ExprKind::Neg(a) | ExprKind::Transpose(a) | ExprKind::Index { base: a, .. } => {
            is_scalar(a, names)
        }
        ExprKind::Binary { lhs, rhs, .. } => is_scalar(lhs, names) && is_scalar(rhs, names),
        _ => false,
    }
}

/// `e'`, simplified when `e` is one monomial (`(B' * P)'` is `P * B` for a
/// symmetric P; a symmetric name is its own transpose).
pub fn transpose_simplified(e: &Expr, names: &Names) -> Expr {
    match expand(e, names).map(collect) {
        Ok(m) if m.len() == 1 => {
            let (minus, t) = mono_expr(&m[0].transpose(names), e.span);
            if minus {
                neg(t)
            } else {
                t
            }
        }
        _ => transpose(e.clone()),
    }
}

//! The eigenvalue atoms `lambda_max(M)` and `lambda_min(M)` (M symmetric)
//! in their epigraph form.
//!
//! Source forms and targets (`t` a fresh scalar variable):
//! ```text
//! minimize lambda_max(M)         ->  var t : scalar;  M <= t * I;  minimize t
//! maximize lambda_min(M)         ->  var t : scalar;  M >= t * I;  maximize t
//! lambda_max(M) <= s  (s >= ..)  ->  M <= s * I
//! lambda_min(M) >= s  (s <= ..)  ->  M >= s * I
//! ```
//! (`<` and `>` stay strict.) Exact: `lambda_max(M) <= s` if and only if
//! `M <= s I`. The atom must be the whole objective or a whole side of a
//! scalar `<=`/`>=` constraint in the convex direction; anything else
//! (`maximize lambda_max(M)`, `lambda_max(M) >= 1`, the atom inside a sum)
//! is an error: it is not convex, or not written in a form the pass proves.

use super::algebra::{binary, name, Names};
use crate::diagnostics::Diagnostic;
use crate::syntax::ast::{
    BinOp, Constraint, Expr, ExprKind, Ident, Item, RelOp, Relation, Sense, Spec, SubjectTo,
    VarDecl, VarType,
};

/// The atoms this pass rewrites.
pub const ATOMS: &[&str] = &["lambda_max", "lambda_min"];

/// `Some((is_max, M))` when `e` is `lambda_max(M)` or `lambda_min(M)`.
fn atom(e: &Expr) -> Option<(bool, &Expr)> {
    match &e.kind {
        ExprKind::Call { func, args } if args.len() == 1 => match func.name.as_str() {
            "lambda_max" => Some((true, &args[0])),
            "lambda_min" => Some((false, &args[0])),
            _ => None,
        },
        _ => None,
    }
}

/// The first use of an atom inside `e` (for the error on unsupported places).
fn find_atom(e: &Expr) -> Option<&Expr> {
    if let ExprKind::Call { func, .. } = &e.kind {
        if ATOMS.contains(&func.name.as_str()) {
            return Some(e);
        }
    }
    match &e.kind {
        ExprKind::Neg(a) | ExprKind::Transpose(a) | ExprKind::Index { base: a, .. } => find_atom(a),
        ExprKind::Block(rows) => rows.iter().flatten().find_map(find_atom),
        ExprKind::Call { args, .. } => args.iter().find_map(find_atom),
        ExprKind::Binary { lhs, rhs, .. } => find_atom(lhs).or_else(|| find_atom(rhs)),
        _ => None,
    }
}

fn times_identity(s: Expr) -> Expr {
    let span = s.span;
    binary(BinOp::Mul, s, Expr::new(ExprKind::Identity, span))
}

fn misplaced(at: &Expr) -> Diagnostic {
    Diagnostic::new(
        "`lambda_max` / `lambda_min` in a place the epigraph form does not cover",
        at.span,
        "here",
    )
    .with_note("supported: `minimize lambda_max(M)`, `maximize lambda_min(M)`, `lambda_max(M) <= s`, `lambda_min(M) >= s` (M symmetric, s scalar)")
    .with_note("`lambda_max` is convex and `lambda_min` concave: the other directions are not convex programs")
}

/// Rewrites the atoms; a spec without them is returned unchanged.
pub fn run(spec: &Spec) -> Result<Spec, Vec<Diagnostic>> {
    let mentions_atom = spec.items.iter().any(|i| match i {
        Item::Objective(o) => find_atom(&o.expr).is_some(),
        Item::SubjectTo(s) => s
            .constraints
            .iter()
            .any(|c| find_atom(&c.relation.lhs).is_some() || find_atom(&c.relation.rhs).is_some()),
        _ => false,
    });
    if !mentions_atom {
        return Ok(spec.clone());
    }
    let mut names = Names::of(spec);
    let mut errors = Vec::new();
    let mut out = spec.clone();
    let mut new_vars: Vec<Ident> = Vec::new();
    let mut new_constraints: Vec<Constraint> = Vec::new();
    for item in &mut out.items {
        match item {
            Item::Objective(o) if o.bisection.is_none() => {
                let Some((is_max, m)) = atom(&o.expr) else {
                    if let Some(a) = find_atom(&o.expr) {
                        errors.push(misplaced(a));
                    }
                    continue;
                };
                let convex = matches!(
                    (is_max, o.sense),
                    (true, Sense::Minimize) | (false, Sense::Maximize)
                );
                if !convex {
                    errors.push(misplaced(&o.expr));
                    continue;
                }
                let t = names.fresh(if is_max {
                    "t_lambda_max"
                } else {
                    "t_lambda_min"
                });
                names.vars.insert(t.clone());
                names.scalars.insert(t.clone());
                let span = o.expr.span;
                let tv = name(&t, span);
                let op = if is_max { RelOp::Le } else { RelOp::Ge };
                new_constraints.push(Constraint {
                    label: None,
                    relation: Relation {
                        lhs: m.clone(),
                        op,
                        op_span: span,
                        rhs: times_identity(tv.clone()),
                        span,
                    },
                    for_all: vec![],
                    span: o.span,
                });
                new_vars.push(Ident { name: t, span });
                o.expr = tv;
            }
            // In outputs the atoms are evaluated after the solve.
            Item::SubjectTo(s) => {
                for c in &mut s.constraints {
                    match rewrite(&c.relation) {
                        Ok(Some(r)) => c.relation = r,
                        Ok(None) => {}
                        Err(d) => errors.push(d),
                    }
                }
            }
            _ => {}
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    if !new_vars.is_empty() {
        // The epigraph variables after the user's declarations, the new
        // constraints in the first `subject to` block.
        let at = out
            .items
            .iter()
            .position(|i| matches!(i, Item::SubjectTo(_)))
            .unwrap_or(out.items.len());
        for v in new_vars {
            let span = v.span;
            out.items.insert(
                at,
                Item::Var(VarDecl {
                    names: vec![v],
                    ty: VarType::Scalar,
                    span,
                }),
            );
        }
        match out.items.iter_mut().find_map(|i| match i {
            Item::SubjectTo(s) => Some(s),
            _ => None,
        }) {
            Some(s) => s.constraints.extend(new_constraints),
            None => {
                let span = new_constraints
                    .first()
                    .map_or_else(Default::default, |c| c.span);
                out.items.push(Item::SubjectTo(SubjectTo {
                    constraints: new_constraints,
                    span,
                }));
            }
        }
    }
    Ok(out)
}

/// `lambda_max(M) <= s` to `M <= s * I` (and the mirror forms); `None`
/// without an atom.
fn rewrite(r: &Relation) -> Result<Option<Relation>, Diagnostic> {
    if find_atom(&r.lhs).is_none() && find_atom(&r.rhs).is_none() {
        return Ok(None);
    }
    // Normalise to `atom OP other` with OP as seen from the atom.
    let (a, other, op) = match (atom(&r.lhs), atom(&r.rhs)) {
        (Some(a), None) if find_atom(&r.rhs).is_none() => (a, &r.rhs, r.op),
        (None, Some(a)) if find_atom(&r.lhs).is_none() => {
            let flipped = match r.op {
                RelOp::Le => RelOp::Ge,
                RelOp::Ge => RelOp::Le,
                RelOp::Lt => RelOp::Gt,
                RelOp::Gt => RelOp::Lt,
                o => o,
            };
            (a, &r.lhs, flipped)
        }
        _ => {
            let at = find_atom(&r.lhs)
                .or_else(|| find_atom(&r.rhs))
                .unwrap_or(&r.lhs);
            return Err(misplaced(at));
        }
    };
    let (is_max, m) = a;
    let convex = match op {
        RelOp::Le | RelOp::Lt => is_max,
        RelOp::Ge | RelOp::Gt => !is_max,
        _ => false,
    };
    if !convex {
        return Err(misplaced(if atom(&r.lhs).is_some() {
            &r.lhs
        } else {
            &r.rhs
        }));
    }
    Ok(Some(Relation {
        lhs: m.clone(),
        op,
        op_span: r.op_span,
        rhs: times_identity(other.clone()),
        span: r.span,
    }))
}

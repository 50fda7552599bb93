//! Structured remainders.
//!
//! Source form:
//! ```text
//! uncertain R = E * D  where  D * D' <= Q
//! ...  M(R) <= 0  for all R
//! ```
//! Target form:
//! ```text
//! uncertain D  where  D * D' <= Q
//! ...  M(E * D) <= 0  for all D
//! ```
//! Exact: the set {E D : D D' <= Q} is the set the user described, so the
//! robust constraint is the same; the next pass ([`super::young`])
//! eliminates D with the bound Q. With Q = DD * DD' the multiplier term it
//! produces is `lambda * L * E * DD * DD' * E' * L'`, i.e. DR = E DD
//! (NOTES.md, "Incorporating prior knowledge").

use super::algebra::{mentions, Names};
use super::map_constraints;
use crate::diagnostics::Diagnostic;
use crate::syntax::ast::{Expr, ExprKind, Ident, Item, Spec, UncertainDecl};
use std::collections::{BTreeMap, BTreeSet};

/// Replaces every structured uncertainty by its inner one.
pub fn run(spec: &Spec) -> Result<Spec, Vec<Diagnostic>> {
    let mut defs: BTreeMap<String, (Expr, Ident)> = BTreeMap::new();
    let mut errors = Vec::new();
    let names = Names::of(spec);
    let mut items = Vec::new();
    for item in &spec.items {
        let Item::Uncertain(u) = item else {
            items.push(item.clone());
            continue;
        };
        let Some(def) = &u.def else {
            items.push(item.clone());
            continue;
        };
        match inner_name(def, u, &names) {
            Ok(inner) => {
                defs.insert(u.name.name.clone(), (def.clone(), inner.clone()));
                items.push(Item::Uncertain(UncertainDecl {
                    name: inner,
                    shape: None,
                    def: None,
                    bound: u.bound.clone(),
                    vertices: Vec::new(),
                    span: u.span,
                }));
            }
            Err(d) => errors.push(d),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    if defs.is_empty() {
        return Ok(spec.clone());
    }
    let spec = Spec { items };
    map_constraints(&spec, |c| {
        let mut c = c.clone();
        c.relation.lhs = substitute(&c.relation.lhs, &defs);
        c.relation.rhs = substitute(&c.relation.rhs, &defs);
        for id in &mut c.for_all {
            if let Some((_, inner)) = defs.get(&id.name) {
                *id = Ident {
                    name: inner.name.clone(),
                    span: id.span,
                };
            }
        }
        Ok(vec![c])
    })
}

/// The one name in `def` that is not declared elsewhere: the inner uncertainty,
/// which the `where` bound must constrain.
fn inner_name(def: &Expr, u: &UncertainDecl, names: &Names) -> Result<Ident, Diagnostic> {
    let mut free = BTreeSet::new();
    collect_names(def, &mut free);
    free.retain(|n| !names.all.contains(n) || n == &u.name.name);
    let bound_names = u.bound.as_ref().map(|b| {
        let mut s = BTreeSet::new();
        collect_names(&b.lhs, &mut s);
        s
    });
    let candidates: Vec<&String> = free
        .iter()
        .filter(|n| bound_names.as_ref().is_some_and(|s| s.contains(*n)))
        .collect();
    match candidates.as_slice() {
        [one] if !mentions(def, &BTreeSet::from([u.name.name.clone()])) => Ok(Ident {
            name: (*one).clone(),
            span: def.span,
        }),
        _ => Err(Diagnostic::new(
            format!("cannot tell the inner uncertainty of `{}`", u.name.name),
            def.span,
            "expected a product of known matrices and one new name",
        )
        .with_note(
            "write it as `uncertain R = E * D where D * D' <= DD * DD'`: D appears in the definition and in the bound and is declared nowhere else",
        )),
    }
}

fn collect_names(e: &Expr, out: &mut BTreeSet<String>) {
    match &e.kind {
        ExprKind::Name(n) => {
            out.insert(n.clone());
        }
        ExprKind::Num(_) | ExprKind::Identity | ExprKind::Literal(_) => {}
        ExprKind::Block(rows) => rows.iter().flatten().for_each(|x| collect_names(x, out)),
        ExprKind::Call { args, .. } => args.iter().for_each(|x| collect_names(x, out)),
        ExprKind::Neg(a) | ExprKind::Transpose(a) | ExprKind::Index { base: a, .. } => {
            collect_names(a, out)
        }
        ExprKind::Binary { lhs, rhs, .. } => {
            collect_names(lhs, out);
            collect_names(rhs, out);
        }
    }
}

/// `e` with each structured uncertainty replaced by its definition.
fn substitute(e: &Expr, defs: &BTreeMap<String, (Expr, Ident)>) -> Expr {
    let kind = match &e.kind {
        ExprKind::Name(n) => match defs.get(n) {
            Some((def, _)) => return def.clone(),
            None => ExprKind::Name(n.clone()),
        },
        ExprKind::Block(rows) => ExprKind::Block(
            rows.iter()
                .map(|r| r.iter().map(|x| substitute(x, defs)).collect())
                .collect(),
        ),
        ExprKind::Call { func, args } => ExprKind::Call {
            func: func.clone(),
            args: args.iter().map(|x| substitute(x, defs)).collect(),
        },
        ExprKind::Neg(a) => ExprKind::Neg(Box::new(substitute(a, defs))),
        ExprKind::Transpose(a) => ExprKind::Transpose(Box::new(substitute(a, defs))),
        ExprKind::Index { base, rows, cols } => ExprKind::Index {
            base: Box::new(substitute(base, defs)),
            rows: rows.clone(),
            cols: cols.clone(),
        },
        ExprKind::Binary { op, lhs, rhs } => ExprKind::Binary {
            op: *op,
            lhs: Box::new(substitute(lhs, defs)),
            rhs: Box::new(substitute(rhs, defs)),
        },
        k => k.clone(),
    };
    Expr::new(kind, e.span)
}

//! Instantiation of a robust constraint at one particular uncertainty that
//! the user binds as data (`lmi solve ... --data R=file`).
//!
//! Source form (the user's spec):
//! ```text
//! uncertain R [: p x q] [= E * D] where R * R' <= Q
//! subject to  M(x) + He(L * R * N(x)) <= 0  for all R
//! ```
//! Target form (a spec the check evaluates, never solved):
//! ```text
//! data R : p x q                     # the user's matrix
//! subject to
//!   M(x) + He(L * R * N(x)) <= 0     # the user's constraint at that R
//!   R * R' <= Q                      # is R inside the declared set?
//! ```
//! When the user binds the inner uncertainty `D` of a structured
//! `R = E * D`, the [`super::structured`] pass runs first, so the constraint
//! is instantiated at `R = E * D`.
//!
//! Why this is worth checking: the derived LMI (Young/Petersen, then Schur)
//! implies the source constraint for every R in the set; re-evaluating the
//! source at a bound R in that set tests the derivation and the solver
//! numerically, and at an R outside the set it tells the user whether the
//! design still holds there. Only the constraints whose every `for all` is
//! bound are kept; other constraints are checked in their derived form.

use super::structured;
use crate::diagnostics::Diagnostic;
use crate::syntax::ast::{
    BinOp, Constraint, DataDecl, DimDecl, DimExpr, DimExprKind, Expr, ExprKind, Ident, Item, RelOp,
    Relation, ShapeExpr, Span, Spec, SubjectTo, UncertainDecl,
};
use std::collections::{BTreeMap, BTreeSet};

/// What a constraint of the instantiated spec stands for.
#[derive(Clone, Debug, PartialEq)]
pub enum Role {
    /// The user's robust constraint at the bound uncertainties.
    Robust,
    /// `R * R' <= Q` for the bound uncertainty of this name.
    Membership(String),
}

/// The instantiated spec and the role of each of its constraints, in order.
#[derive(Clone, Debug)]
pub struct Instantiated {
    pub spec: Spec,
    pub roles: Vec<Role>,
}

/// The names an uncertainty can be bound under: every declared `uncertain`
/// and the inner uncertainty of each structured one (`D` of `R = E * D`).
pub fn uncertain_names(spec: &Spec) -> BTreeSet<String> {
    let mut out = declared_uncertain(spec);
    if let Ok(s) = structured::run(spec) {
        out.extend(declared_uncertain(&s));
    }
    out
}

fn declared_uncertain(spec: &Spec) -> BTreeSet<String> {
    spec.items
        .iter()
        .filter_map(|i| match i {
            Item::Uncertain(u) => Some(u.name.name.clone()),
            _ => None,
        })
        .collect()
}

/// The spec with each bound uncertainty (name and the shape of the user's
/// matrix) made data, and each free dim fixed to its value in `dims` (so
/// the literal shape of R compares with `n x T`); `None` when no robust
/// constraint has all of its `for all` bound.
pub fn run(
    spec: &Spec,
    bound: &BTreeMap<String, (usize, usize)>,
    dims: &BTreeMap<String, usize>,
) -> Result<Option<Instantiated>, Vec<Diagnostic>> {
    // A bound inner uncertainty (D of R = E * D) needs R replaced by its
    // definition first; a bound R keeps the user's spec as written.
    let declared = declared_uncertain(spec);
    let spec = if bound.keys().any(|n| declared.contains(n)) {
        spec.clone()
    } else {
        structured::run(spec)?
    };
    let lit = |v: usize, span| DimExpr {
        kind: DimExprKind::Lit(v as u64),
        span,
    };
    let declared_dims: BTreeSet<&String> = spec
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Dim(d) => Some(&d.name.name),
            _ => None,
        })
        .collect();
    let first = spec.items.first().map_or(Span::new(0, 0), item_span);
    let mut items: Vec<Item> = dims
        .iter()
        .filter(|(n, _)| !declared_dims.contains(n))
        .map(|(n, &v)| {
            Item::Dim(DimDecl {
                name: Ident {
                    name: n.clone(),
                    span: first,
                },
                value: Some(lit(v, first)),
                span: first,
            })
        })
        .collect();
    let mut memberships = Vec::new();
    for item in &spec.items {
        match item {
            Item::Dim(d) if d.value.is_none() && dims.contains_key(&d.name.name) => {
                items.push(Item::Dim(DimDecl {
                    value: Some(lit(dims[&d.name.name], d.name.span)),
                    ..d.clone()
                }));
            }
            Item::Uncertain(u) => match bound.get(&u.name.name) {
                Some(&(rows, cols)) => {
                    let shape = u.shape.clone().unwrap_or(ShapeExpr {
                        rows: lit(rows, u.name.span),
                        cols: lit(cols, u.name.span),
                        span: u.name.span,
                    });
                    items.push(Item::Data(DataDecl {
                        name: u.name.clone(),
                        shape: Some(shape),
                        value: None,
                        span: u.span,
                    }));
                    if let Some(relation) = membership(u) {
                        memberships.push((u.name.name.clone(), relation, u.span));
                    }
                }
                // An unbound uncertainty stays declared (the constraints that
                // need it are dropped below).
                None => items.push(item.clone()),
            },
            Item::SubjectTo(_) | Item::Objective(_) | Item::Output(_) => {}
            other => items.push(other.clone()),
        }
    }
    let mut constraints = Vec::new();
    let mut roles = Vec::new();
    for item in &spec.items {
        let Item::SubjectTo(s) = item else { continue };
        for c in &s.constraints {
            if !c.for_all.is_empty() && c.for_all.iter().all(|r| bound.contains_key(&r.name)) {
                constraints.push(Constraint {
                    for_all: Vec::new(),
                    ..c.clone()
                });
                roles.push(Role::Robust);
            }
        }
    }
    if constraints.is_empty() {
        return Ok(None);
    }
    for (name, relation, span) in memberships {
        constraints.push(Constraint {
            label: Some(Ident {
                name: format!("bound_of_{name}"),
                span,
            }),
            relation,
            for_all: Vec::new(),
            span,
        });
        roles.push(Role::Membership(name));
    }
    let used: BTreeSet<&String> = spec
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Uncertain(u) => Some(&u.name.name),
            _ => None,
        })
        .collect();
    if let Some(n) = bound.keys().find(|n| !used.contains(n)) {
        return Err(vec![Diagnostic::new(
            format!("`{n}` and the uncertainty it belongs to are both bound"),
            constraints[0].span,
            "the check is instantiated at one of them",
        )
        .with_note(
            "bind either R or the inner D of `uncertain R = E * D`, not both",
        )]);
    }
    let span = constraints[0].span;
    items.push(Item::SubjectTo(SubjectTo { constraints, span }));
    Ok(Some(Instantiated {
        spec: Spec { items },
        roles,
    }))
}

/// The set membership of a bound uncertainty as a constraint on the data:
/// `R * R' <= Q` as declared, or for a structured `R = E * D` with
/// `D * D' <= Q` the equivalent `R * R' <= E * Q * E'` (Douglas' lemma:
/// R R' <= (E Q^(1/2))(E Q^(1/2))' exactly when R = E Q^(1/2) V with
/// V V' <= I, i.e. R = E D with D = Q^(1/2) V, D D' <= Q). `None` when the
/// bound is not of the form `_ <= Q` or the definition not `E * D`.
fn membership(u: &UncertainDecl) -> Option<Relation> {
    let b = u.bound.as_ref()?;
    if b.op != RelOp::Le {
        return None;
    }
    let Some(def) = &u.def else {
        return Some(b.clone());
    };
    let ExprKind::Binary {
        op: BinOp::Mul,
        lhs: e,
        rhs: d,
    } = &def.kind
    else {
        return None;
    };
    if !matches!(d.kind, ExprKind::Name(_)) {
        return None;
    }
    let span = b.span;
    let mul = |a: Expr, b: Expr| {
        Expr::new(
            ExprKind::Binary {
                op: BinOp::Mul,
                lhs: Box::new(a),
                rhs: Box::new(b),
            },
            span,
        )
    };
    let name = Expr::new(ExprKind::Name(u.name.name.clone()), u.name.span);
    let transpose = |x: Expr| Expr::new(ExprKind::Transpose(Box::new(x)), span);
    Some(Relation {
        lhs: mul(name.clone(), transpose(name)),
        op: RelOp::Le,
        op_span: b.op_span,
        rhs: mul(mul((**e).clone(), b.rhs.clone()), transpose((**e).clone())),
        span,
    })
}

fn item_span(item: &Item) -> Span {
    match item {
        Item::Dim(d) => d.span,
        Item::Data(d) => d.span,
        Item::Param(p) => p.span,
        Item::Var(v) => v.span,
        Item::Uncertain(u) => u.span,
        Item::SubjectTo(s) => s.span,
        Item::Objective(o) => o.span,
        Item::Output(o) => o.span,
    }
}

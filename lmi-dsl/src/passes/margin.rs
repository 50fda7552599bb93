//! Strict inequalities as stated margins.
//!
//! Source form: `A < B`, `A > B` (semidefinite). Target form:
//! ```text
//! param eps = 1e-06        # the margin, a setting (kept if the user declared it)
//! A <= B - eps * I         # (or A <= -eps * I when B is 0)
//! A >= B + eps * I
//! ```
//! A solver works with closed cones, so `A < 0` can only be enforced as
//! `A <= -eps I` for a chosen eps > 0; this pass makes the choice visible
//! (`lmi expand` prints it) and the a-posteriori check verifies the margin.
//! For scalar expressions `eps` is used without `* I`.

use super::algebra::{binary, is_scalar, is_zero, name, neg, product, Names};
use crate::syntax::ast::{BinOp, Expr, ExprKind, Ident, Item, ParamDecl, RelOp, Span, Spec};

use super::PassSettings;
use crate::diagnostics::Diagnostic;

/// The first strict inequality (`<` or `>`) of the spec.
fn first_strict(spec: &Spec) -> Option<&crate::syntax::ast::Constraint> {
    spec.items.iter().find_map(|i| match i {
        Item::SubjectTo(s) => s
            .constraints
            .iter()
            .find(|c| matches!(c.relation.op, RelOp::Lt | RelOp::Gt)),
        _ => None,
    })
}

/// A strict inequality needs a positive margin: the error when the spec has a
/// `<` or `>` and its margin (a declared `param eps`, else `settings.eps`) is
/// not a positive finite number.
pub fn non_positive(spec: &Spec, settings: &PassSettings) -> Option<Diagnostic> {
    let first = first_strict(spec)?;
    let declared = spec.items.iter().find_map(|i| match i {
        Item::Param(p) if p.name.name == "eps" => Some(p),
        _ => None,
    });
    let (value, from) = match declared {
        Some(p) => (p.value, "`param eps`"),
        None => (settings.eps, "the margin setting (--eps)"),
    };
    if value.is_finite() && value > 0.0 {
        return None;
    }
    let mut d = Diagnostic::new(
        format!("strict inequality with a non-positive margin: {from} is {value}"),
        first.relation.span,
        "`<` and `>` mean `<= -eps I` and `>= eps I`, so eps must be > 0",
    );
    if let Some(p) = declared {
        d = d.with_label(p.span, "the margin is declared here");
    }
    Some(d.with_note("write `<=` / `>=` for a non-strict inequality, or give eps > 0"))
}

/// The name of the margin parameter of `spec` (the user's spec, before
/// the passes): `eps` when declared (or free), a fresh name otherwise;
/// `None` without strict inequalities.
pub fn margin_param(spec: &Spec) -> Option<(String, bool)> {
    first_strict(spec)?;
    let declared = spec
        .items
        .iter()
        .any(|i| matches!(i, Item::Param(p) if p.name.name == "eps"));
    Some(if declared {
        ("eps".to_string(), true)
    } else {
        (Names::of(spec).fresh("eps"), false)
    })
}

/// The error for `--param eps=VALUE` (the margin of the strict
/// inequalities) with a value that is not positive, pointing at the first
/// strict inequality of the user's `spec`.
pub fn non_positive_override(
    spec: &Spec,
    params: &std::collections::BTreeMap<String, f64>,
) -> Option<Diagnostic> {
    let (name, _) = margin_param(spec)?;
    let value = *params.get(&name)?;
    if value.is_finite() && value > 0.0 {
        return None;
    }
    let first = first_strict(spec)?;
    Some(
        Diagnostic::new(
            format!("strict inequality with a non-positive margin: --param {name}={value}"),
            first.relation.span,
            format!("`<` and `>` mean `<= -{name} I` and `>= {name} I`, so {name} must be > 0"),
        )
        .with_note("write `<=` / `>=` for a non-strict inequality, or give a positive margin"),
    )
}

/// Rewrites every `<` and `>`; adds `param eps` when needed.
pub fn run(spec: &Spec, settings: &PassSettings) -> Spec {
    let names = Names::of(spec);
    let Some((eps, declared)) = margin_param(spec) else {
        return spec.clone();
    };
    let mut out = spec.clone();
    for item in &mut out.items {
        if let Item::SubjectTo(s) = item {
            for c in &mut s.constraints {
                let r = &mut c.relation;
                let (op, sign) = match r.op {
                    RelOp::Lt => (RelOp::Le, true),
                    RelOp::Gt => (RelOp::Ge, false),
                    _ => continue,
                };
                let span = r.span;
                let scalar =
                    is_scalar(&r.lhs, &names) && (is_zero(&r.rhs) || is_scalar(&r.rhs, &names));
                let with_i = |e: Expr| {
                    if scalar {
                        e
                    } else {
                        product(vec![e, Expr::new(ExprKind::Identity, span)])
                    }
                };
                let margin = with_i(name(&eps, span));
                r.rhs = match (is_zero(&r.rhs), sign) {
                    (true, true) => with_i(neg(name(&eps, span))),
                    (true, false) => margin,
                    (false, true) => binary(BinOp::Sub, r.rhs.clone(), margin),
                    (false, false) => binary(BinOp::Add, r.rhs.clone(), margin),
                };
                r.op = op;
            }
        }
    }
    if !declared {
        let at = out
            .items
            .iter()
            .position(|i| !matches!(i, Item::Dim(_) | Item::Data(_) | Item::Param(_)))
            .unwrap_or(out.items.len());
        out.items.insert(
            at,
            Item::Param(ParamDecl {
                name: Ident {
                    name: eps,
                    span: Span::default(),
                },
                value: settings.eps,
                span: Span::default(),
            }),
        );
    }
    out
}

//! [`Spec`] back to canonical text: one statement per line, constraints
//! indented under `subject to`, single spaces around binary operators, and
//! parentheses only where precedence needs them. Comments are not kept.
//! `parse(&print(spec)) == spec` for every tree the parser can produce.

use super::ast::*;
use std::fmt::Write;

/// Canonical text of a specification.
pub fn print(spec: &Spec) -> String {
    let mut out = String::new();
    for item in &spec.items {
        print_item(&mut out, item);
    }
    out
}

fn print_item(out: &mut String, item: &Item) {
    match item {
        Item::Dim(d) => {
            let _ = write!(out, "dim {}", d.name.name);
            if let Some(v) = &d.value {
                let _ = write!(out, " = {}", dim_expr(v));
            }
            out.push('\n');
        }
        Item::Data(d) => {
            let _ = write!(out, "data {}", d.name.name);
            if let Some(s) = &d.shape {
                let _ = write!(out, " : {}", shape(s));
            }
            if let Some(v) = &d.value {
                let _ = write!(out, " = {}", expr(v));
            }
            out.push('\n');
        }
        Item::Param(p) => {
            let _ = writeln!(out, "param {} = {}", p.name.name, number(p.value));
        }
        Item::Var(v) => {
            let names: Vec<&str> = v.names.iter().map(|n| n.name.as_str()).collect();
            let _ = writeln!(out, "var {} : {}", names.join(", "), var_type(&v.ty));
        }
        Item::Uncertain(u) => {
            let _ = write!(out, "uncertain {}", u.name.name);
            if let Some(s) = &u.shape {
                let _ = write!(out, " : {}", shape(s));
            }
            if let Some(d) = &u.def {
                let _ = write!(out, " = {}", expr(d));
            }
            if !u.vertices.is_empty() {
                let v: Vec<String> = u.vertices.iter().map(expr).collect();
                let _ = write!(out, " in co({})", v.join(", "));
            }
            if let Some(b) = &u.bound {
                let _ = write!(out, " where {}", relation(b));
            }
            out.push('\n');
        }
        Item::SubjectTo(s) => {
            out.push_str("subject to\n");
            for c in &s.constraints {
                let _ = writeln!(out, "  {}", constraint(c));
            }
        }
        Item::Objective(o) => {
            let kw = match o.sense {
                Sense::Minimize => "minimize",
                Sense::Maximize => "maximize",
            };
            match &o.bisection {
                Some(b) => {
                    let _ = writeln!(
                        out,
                        "{kw} {} by bisection in [{}, {}]",
                        expr(&o.expr),
                        number(b.lo),
                        number(b.hi)
                    );
                }
                None => {
                    let _ = writeln!(out, "{kw} {}", expr(&o.expr));
                }
            }
        }
        Item::Output(o) => {
            let _ = writeln!(out, "output {} = {}", o.name.name, expr(&o.expr));
        }
    }
}

/// `[label: ] lhs op rhs [for all R, S]`.
pub fn constraint(c: &Constraint) -> String {
    let mut s = String::new();
    if let Some(l) = &c.label {
        let _ = write!(s, "{}: ", l.name);
    }
    s.push_str(&relation(&c.relation));
    if !c.for_all.is_empty() {
        let names: Vec<&str> = c.for_all.iter().map(|n| n.name.as_str()).collect();
        let _ = write!(s, " for all {}", names.join(", "));
    }
    s
}

pub fn relation(r: &Relation) -> String {
    format!("{} {} {}", expr(&r.lhs), r.op.as_str(), expr(&r.rhs))
}

pub fn shape(s: &ShapeExpr) -> String {
    format!("{} x {}", dim_expr(&s.rows), dim_expr(&s.cols))
}

fn var_type(t: &VarType) -> String {
    match t {
        VarType::Scalar => "scalar".into(),
        VarType::Sym(n) => format!("sym({})", dim_expr(n)),
        VarType::Diag(n) => format!("diag({})", dim_expr(n)),
        VarType::Mat(m, n) => format!("mat({}, {})", dim_expr(m), dim_expr(n)),
    }
}

/// A number in the shortest text that reads back to the same `f64`.
pub fn number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        // `{:?}` is the shortest round-trip form and uses an exponent for
        // very large or small magnitudes (`1e-7`), which the grammar reads.
        format!("{v:?}")
    }
}

pub fn dim_expr(d: &DimExpr) -> String {
    dim_prec(d, 0)
}

/// Precedence: 1 for `+ -`, 2 for `*`, 3 for atoms.
fn dim_prec(d: &DimExpr, min: u8) -> String {
    let (p, s) = match &d.kind {
        DimExprKind::Lit(v) => (3, v.to_string()),
        DimExprKind::Name(n) => (3, n.clone()),
        DimExprKind::Add(a, b) => (1, format!("{} + {}", dim_prec(a, 1), dim_prec(b, 2))),
        DimExprKind::Sub(a, b) => (1, format!("{} - {}", dim_prec(a, 1), dim_prec(b, 2))),
        DimExprKind::Mul(a, b) => (2, format!("{} * {}", dim_prec(a, 2), dim_prec(b, 3))),
    };
    if p < min {
        format!("({s})")
    } else {
        s
    }
}

/// `:`, `i` or `lo:hi`.
fn index_range(r: &crate::syntax::ast::IndexRange) -> String {
    use crate::syntax::ast::IndexRange;
    match r {
        IndexRange::All => ":".into(),
        IndexRange::One(d) => dim_expr(d),
        IndexRange::Span(a, b) => format!("{}:{}", dim_expr(a), dim_expr(b)),
    }
}

/// Canonical text of an expression.
pub fn expr(e: &Expr) -> String {
    expr_prec(e, 0)
}

const P_ADD: u8 = 1;
const P_MUL: u8 = 2;
const P_NEG: u8 = 3;
const P_POSTFIX: u8 = 4;
const P_ATOM: u8 = 5;

/// Prints `e`, in parentheses if its precedence is below `min`. Binary
/// operators are left-associative: the left operand may have the same
/// precedence, the right one must bind tighter.
fn expr_prec(e: &Expr, min: u8) -> String {
    let (p, s) = match &e.kind {
        ExprKind::Num(v) => (P_ATOM, number(*v)),
        ExprKind::Name(n) => (P_ATOM, n.clone()),
        ExprKind::Identity => (P_ATOM, "I".into()),
        ExprKind::Literal(rows) => {
            let rows: Vec<String> = rows
                .iter()
                .map(|r| r.iter().map(|v| number(*v)).collect::<Vec<_>>().join(" "))
                .collect();
            (P_ATOM, format!("[{}]", rows.join("; ")))
        }
        ExprKind::Block(rows) => {
            let rows: Vec<String> = rows
                .iter()
                .map(|r| r.iter().map(expr).collect::<Vec<_>>().join(", "))
                .collect();
            (P_ATOM, format!("[{}]", rows.join("; ")))
        }
        ExprKind::Call { func, args } => {
            let args: Vec<String> = args.iter().map(expr).collect();
            (P_ATOM, format!("{}({})", func.name, args.join(", ")))
        }
        ExprKind::Neg(a) => (P_NEG, format!("-{}", expr_prec(a, P_NEG))),
        ExprKind::Transpose(a) => (P_POSTFIX, format!("{}'", expr_prec(a, P_POSTFIX))),
        ExprKind::Index { base, rows, cols } => (
            P_POSTFIX,
            format!(
                "{}[{}, {}]",
                expr_prec(base, P_POSTFIX),
                index_range(rows),
                index_range(cols)
            ),
        ),
        ExprKind::Binary { op, lhs, rhs } => {
            let p = match op {
                BinOp::Add | BinOp::Sub => P_ADD,
                BinOp::Mul | BinOp::Div => P_MUL,
            };
            (
                p,
                format!(
                    "{} {} {}",
                    expr_prec(lhs, p),
                    op.as_str(),
                    expr_prec(rhs, p + 1)
                ),
            )
        }
    };
    if p < min {
        format!("({s})")
    } else {
        s
    }
}

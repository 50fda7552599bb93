//! Data reduction: a `T x n` variable seen only through data shrinks to `r x n`.
//!
//! Unlike the other passes this one needs the data values, so it runs at bind
//! time on the canonical spec (after [`super::run_all`]).
//!
//! Source form (W_i bound data with T columns, c a scalar, `Y : mat(T, n)`):
//! ```text
//! ... W_i * Y ...      (anywhere, also Y' * W_i' and in outputs)
//! [M, Y'; Y, c * I] <= 0   (Y only in the block row and column of c * I_T)
//! ```
//! Target form, with `Q` (`T x r`) an orthonormal basis of the row space of
//! `W = [W_1; W_2; ...]` (thin SVD of `W'`, rank tolerance
//! `max(T, rows W) * eps * sigma_max`), new data `W_i_Q = W_i * Q` and
//! `Z : mat(r, n)`:
//! ```text
//! ... W_i_Q * Z ...
//! [M, Z'; Z, c * I] <= 0   (now n + r instead of n + T)
//! ```
//! and `Y = Q * Z` maps a solution back (outputs are written with `W_i_Q * Z`,
//! which equals `W_i * Y`).
//!
//! The argument. Let `Pi = Q Q'`, the orthogonal projector onto the row space
//! of W, so `W_i Pi = W_i`.
//! - Full feasible => reduced feasible: given Y, take `Z = Q' Y`. Then
//!   `W_i Q Z = W_i Pi Y = W_i Y`, so every product is unchanged, and
//!   `Z' Z = Y' Pi Y <= Y' Y`. The block is equivalent (Schur complement,
//!   for c < 0) to `M - Y' Y / c <= 0`, and `-Z'Z / c <= -Y'Y / c`, so it
//!   still holds (for `==` the block is 0 and so is `Z = Q' Y`).
//! - Reduced feasible => full feasible: given Z, take `Y = Q Z`. With the
//!   orthogonal `[Q, Q_perp]`, the congruence `diag(I, [Q, Q_perp])` turns the
//!   full block into `[M, Z', 0; Z, c I_r, 0; 0, 0, c I_{T-r}]`, which is
//!   `<= 0` exactly when the reduced block is (its `c I_r` part gives
//!   `c <= 0`, as r >= 1); a right-hand side `-e * I` (a margin) transforms
//!   the same way.
//!
//! So feasibility and every data product (hence P and K of program (20)) are
//! the same; only the size changes. The pass applies when all of the
//! following hold, and otherwise returns `None` (nothing changes): the
//! variable is `mat(rows, cols)`; every occurrence is `W * Y` or `Y' * W'`
//! with W bound data declared `_ x rows`, or a block entry `Y` / `Y'` in the
//! block row / column of a scalar multiple of `I` (or `eye(rows)`), the block
//! being a whole side of a semidefinite or `==` constraint whose other side is
//! `0` or a scalar multiple of `I`; the data are finite; and `0 < r < T`.

use super::algebra::{is_scalar, is_zero, Names};
use crate::syntax::ast::{
    BinOp, DataDecl, DimDecl, DimExpr, DimExprKind, Expr, ExprKind, Ident, Item, RelOp, ShapeExpr,
    Span, Spec, VarType,
};
use faer::Mat;
use std::collections::BTreeMap;

/// One variable replaced by `Y = basis * Z`.
#[derive(Clone, Debug)]
pub struct Reduction {
    /// The user's variable (Y).
    pub var: String,
    /// The variable that replaces it (Z).
    pub reduced_var: String,
    /// The constant dimension declared for r.
    pub rank_dim: String,
    /// Q: `T x r`, orthonormal columns.
    pub basis: Mat<f64>,
    /// `(W_i, W_i_Q)`: each data factor and its reduced name.
    pub factors: Vec<(String, String)>,
}

impl Reduction {
    /// `Y = Q * Z` from the value of Z.
    pub fn lift(&self, z: &Mat<f64>) -> Mat<f64> {
        &self.basis * z
    }

    /// One line: `Y : 1000 x 3 -> Z_Y : 8 x 3 (rank of [X0; X1; U0])`.
    pub fn describe(&self) -> String {
        let names: Vec<&str> = self.factors.iter().map(|(w, _)| w.as_str()).collect();
        format!(
            "{} : {} rows -> {} : {} rows (rank of [{}])",
            self.var,
            self.basis.nrows(),
            self.reduced_var,
            self.basis.ncols(),
            names.join("; ")
        )
    }
}

/// The reduced spec, the data it adds, and how to map back.
#[derive(Clone, Debug)]
pub struct Reduced {
    pub spec: Spec,
    /// Only the new data (`W_i_Q`); the original data stay bound as they are.
    pub data: BTreeMap<String, Mat<f64>>,
    pub reductions: Vec<Reduction>,
}

/// Reduces every variable the pass applies to; `None` when there is none.
pub fn run(spec: &Spec, data: &BTreeMap<String, Mat<f64>>) -> Option<Reduced> {
    let mut out = Reduced {
        spec: spec.clone(),
        data: BTreeMap::new(),
        reductions: Vec::new(),
    };
    let candidates: Vec<(String, DimExpr)> = spec
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Var(v) => match &v.ty {
                VarType::Mat(r, _) => Some(
                    v.names
                        .iter()
                        .map(|n| (n.name.clone(), r.clone()))
                        .collect::<Vec<_>>(),
                ),
                _ => None,
            },
            _ => None,
        })
        .flatten()
        .collect();
    for (y, rows) in candidates {
        if let Some((spec, new_data, red)) = reduce_one(&out.spec, data, &y, &rows) {
            out.spec = spec;
            out.data.extend(new_data);
            out.reductions.push(red);
        }
    }
    if out.reductions.is_empty() {
        return None;
    }
    out.spec = prune_unused(out.spec);
    Some(out)
}

/// Drops declarations of bound data (`data X : ..` without a value) and of
/// free dims that nothing references any more (the factors W_i once replaced
/// by W_i_Q, and T), so binding the reduced spec copies no `T`-sized data.
pub fn prune_unused(mut spec: Spec) -> Spec {
    loop {
        let mut used = std::collections::BTreeSet::new();
        for item in &spec.items {
            item_names(item, &mut used);
        }
        let before = spec.items.len();
        spec.items.retain(|i| match i {
            Item::Data(d) => d.value.is_some() || used.contains(&d.name.name),
            Item::Dim(d) => d.value.is_some() || used.contains(&d.name.name),
            _ => true,
        });
        if spec.items.len() == before {
            return spec;
        }
    }
}

fn item_names(item: &Item, used: &mut std::collections::BTreeSet<String>) {
    let shape = |s: &ShapeExpr, u: &mut std::collections::BTreeSet<String>| {
        dim_names(&s.rows, u);
        dim_names(&s.cols, u);
    };
    match item {
        Item::Dim(d) => {
            if let Some(v) = &d.value {
                dim_names(v, used)
            }
        }
        Item::Data(d) => {
            if let Some(s) = &d.shape {
                shape(s, used)
            }
            if let Some(v) = &d.value {
                expr_names(v, used)
            }
        }
        Item::Param(_) => {}
        Item::Var(v) => match &v.ty {
            VarType::Scalar => {}
            VarType::Sym(d) | VarType::Diag(d) => dim_names(d, used),
            VarType::Mat(a, b) => {
                dim_names(a, used);
                dim_names(b, used)
            }
        },
        Item::Uncertain(u) => {
            if let Some(s) = &u.shape {
                shape(s, used)
            }
            if let Some(d) = &u.def {
                expr_names(d, used)
            }
            if let Some(b) = &u.bound {
                expr_names(&b.lhs, used);
                expr_names(&b.rhs, used)
            }
        }
        Item::SubjectTo(s) => {
            for c in &s.constraints {
                expr_names(&c.relation.lhs, used);
                expr_names(&c.relation.rhs, used);
            }
        }
        Item::Objective(o) => expr_names(&o.expr, used),
        Item::Output(o) => expr_names(&o.expr, used),
    }
}

fn dim_names(d: &DimExpr, used: &mut std::collections::BTreeSet<String>) {
    match &d.kind {
        DimExprKind::Lit(_) => {}
        DimExprKind::Name(n) => {
            used.insert(n.clone());
        }
        DimExprKind::Add(a, b) | DimExprKind::Sub(a, b) | DimExprKind::Mul(a, b) => {
            dim_names(a, used);
            dim_names(b, used)
        }
    }
}

fn expr_names(e: &Expr, used: &mut std::collections::BTreeSet<String>) {
    match &e.kind {
        ExprKind::Name(n) => {
            used.insert(n.clone());
        }
        ExprKind::Block(rows) => rows.iter().flatten().for_each(|x| expr_names(x, used)),
        ExprKind::Call { args, .. } => args.iter().for_each(|x| expr_names(x, used)),
        ExprKind::Neg(a) | ExprKind::Transpose(a) | ExprKind::Index { base: a, .. } => {
            expr_names(a, used)
        }
        ExprKind::Binary { lhs, rhs, .. } => {
            expr_names(lhs, used);
            expr_names(rhs, used)
        }
        _ => {}
    }
}

/// What the scan of one variable needs and finds.
struct Scan<'a> {
    y: &'a str,
    rows: &'a DimExpr,
    names: Names,
    /// Bound data declared with `rows` columns: allowed left factors.
    factors_ok: Vec<String>,
    /// Factors met, in order of first use.
    found: Vec<String>,
    z: String,
    rank_dim: String,
    suffix: String,
}

impl Scan<'_> {
    fn is_y(&self, e: &Expr) -> bool {
        matches!(&e.kind, ExprKind::Name(n) if n == self.y)
    }
    fn is_yt(&self, e: &Expr) -> bool {
        matches!(&e.kind, ExprKind::Transpose(a) if self.is_y(a))
    }
    fn factor(&mut self, e: &Expr) -> Option<String> {
        if let ExprKind::Name(w) = &e.kind {
            if self.factors_ok.contains(w) {
                if !self.found.contains(w) {
                    self.found.push(w.clone());
                }
                return Some(format!("{w}{}", self.suffix));
            }
        }
        None
    }
    fn contains_y(&self, e: &Expr) -> bool {
        match &e.kind {
            ExprKind::Name(n) => n == self.y,
            ExprKind::Block(rows) => rows.iter().flatten().any(|x| self.contains_y(x)),
            ExprKind::Call { args, .. } => args.iter().any(|x| self.contains_y(x)),
            ExprKind::Neg(a) | ExprKind::Transpose(a) | ExprKind::Index { base: a, .. } => {
                self.contains_y(a)
            }
            ExprKind::Binary { lhs, rhs, .. } => self.contains_y(lhs) || self.contains_y(rhs),
            _ => false,
        }
    }

    /// `c * I`, `-(c * I)`, `I * c`, `eye(rows)` with c scalar.
    fn scaled_identity(&self, e: &Expr) -> bool {
        match &e.kind {
            ExprKind::Identity => true,
            ExprKind::Call { func, args } => {
                func.name == "eye" && args.len() == 1 && self.is_rows(&args[0])
            }
            ExprKind::Neg(a) => self.scaled_identity(a),
            ExprKind::Binary {
                op: BinOp::Mul,
                lhs,
                rhs,
            } => {
                (is_scalar(lhs, &self.names) && self.scaled_identity(rhs))
                    || (self.scaled_identity(lhs) && is_scalar(rhs, &self.names))
            }
            ExprKind::Binary {
                op: BinOp::Div,
                lhs,
                rhs,
            } => self.scaled_identity(lhs) && is_scalar(rhs, &self.names),
            _ => false,
        }
    }

    fn is_rows(&self, e: &Expr) -> bool {
        match (&e.kind, &self.rows.kind) {
            (ExprKind::Name(a), DimExprKind::Name(b)) => a == b,
            (ExprKind::Num(a), DimExprKind::Lit(b)) => *a == *b as f64,
            _ => false,
        }
    }

    /// `eye(rows)` becomes `eye(r)` (in the diagonal block of a Y row).
    fn shrink_identity(&self, e: &Expr) -> Expr {
        let mut e = e.clone();
        match &mut e.kind {
            ExprKind::Call { func, args } if func.name == "eye" => {
                args[0] = Expr::new(ExprKind::Name(self.rank_dim.clone()), args[0].span);
            }
            ExprKind::Neg(a) => **a = self.shrink_identity(a),
            ExprKind::Binary { lhs, rhs, .. } => {
                **lhs = self.shrink_identity(lhs);
                **rhs = self.shrink_identity(rhs);
            }
            _ => {}
        }
        e
    }

    fn name(&self, n: &str, span: Span) -> Expr {
        Expr::new(ExprKind::Name(n.to_string()), span)
    }

    /// The rewritten expression, or `None` if Y occurs in a form the pass
    /// does not cover. `top`: a whole side of a constraint allowed to hold a block.
    fn go(&mut self, e: &Expr, top: bool) -> Option<Expr> {
        let sp = e.span;
        let kind = match &e.kind {
            ExprKind::Name(n) if n == self.y => return None,
            ExprKind::Binary {
                op: BinOp::Mul,
                lhs,
                rhs,
            } if self.is_y(rhs) => {
                let w = self.factor(lhs)?;
                ExprKind::Binary {
                    op: BinOp::Mul,
                    lhs: Box::new(self.name(&w, lhs.span)),
                    rhs: Box::new(self.name(&self.z.clone(), rhs.span)),
                }
            }
            ExprKind::Binary {
                op: BinOp::Mul,
                lhs,
                rhs,
            } if self.is_yt(lhs) => {
                let ExprKind::Transpose(w) = &rhs.kind else {
                    return None;
                };
                let w = self.factor(w)?;
                let zt = ExprKind::Transpose(Box::new(self.name(&self.z.clone(), lhs.span)));
                let wt = ExprKind::Transpose(Box::new(self.name(&w, rhs.span)));
                ExprKind::Binary {
                    op: BinOp::Mul,
                    lhs: Box::new(Expr::new(zt, lhs.span)),
                    rhs: Box::new(Expr::new(wt, rhs.span)),
                }
            }
            ExprKind::Block(rows)
                if rows.iter().flatten().any(|x| self.is_y(x) || self.is_yt(x)) =>
            {
                if !top {
                    return None;
                }
                return self.block(rows, sp);
            }
            ExprKind::Block(rows) => {
                let mut out = Vec::new();
                for r in rows {
                    let mut row = Vec::new();
                    for x in r {
                        row.push(self.go(x, false)?);
                    }
                    out.push(row);
                }
                ExprKind::Block(out)
            }
            ExprKind::Call { func, args } => {
                let mut a = Vec::new();
                for x in args {
                    a.push(self.go(x, false)?);
                }
                ExprKind::Call {
                    func: func.clone(),
                    args: a,
                }
            }
            ExprKind::Neg(a) => ExprKind::Neg(Box::new(self.go(a, false)?)),
            ExprKind::Transpose(a) => ExprKind::Transpose(Box::new(self.go(a, false)?)),
            ExprKind::Index { base, rows, cols } => ExprKind::Index {
                base: Box::new(self.go(base, false)?),
                rows: rows.clone(),
                cols: cols.clone(),
            },
            ExprKind::Binary { op, lhs, rhs } => ExprKind::Binary {
                op: *op,
                lhs: Box::new(self.go(lhs, false)?),
                rhs: Box::new(self.go(rhs, false)?),
            },
            k => k.clone(),
        };
        Some(Expr::new(kind, sp))
    }

    /// A block with Y entries: each block row k holding `Y` must have a scaled
    /// identity on its diagonal and only `Y` or `0` elsewhere; its column only
    /// `Y'` or `0`; and `Y'` may occur only in such columns.
    fn block(&mut self, rows: &[Vec<Expr>], span: Span) -> Option<Expr> {
        let k = rows.len();
        if rows.iter().any(|r| r.len() != k) {
            return None;
        }
        let y_rows: Vec<bool> = rows
            .iter()
            .map(|r| r.iter().any(|x| self.is_y(x)))
            .collect();
        for (i, r) in rows.iter().enumerate() {
            for (j, x) in r.iter().enumerate() {
                let ok = if y_rows[i] && i == j {
                    self.scaled_identity(x) && !self.contains_y(x)
                } else if y_rows[i] {
                    self.is_y(x) || is_zero(x)
                } else if y_rows[j] {
                    self.is_yt(x) || is_zero(x)
                } else {
                    !self.is_yt(x)
                };
                if !ok {
                    return None;
                }
            }
        }
        let mut out = Vec::new();
        for (i, r) in rows.iter().enumerate() {
            let mut row = Vec::new();
            for (j, x) in r.iter().enumerate() {
                let e = if y_rows[i] && i == j {
                    self.shrink_identity(x)
                } else if self.is_y(x) {
                    self.name(&self.z.clone(), x.span)
                } else if self.is_yt(x) {
                    let z = self.name(&self.z.clone(), x.span);
                    Expr::new(ExprKind::Transpose(Box::new(z)), x.span)
                } else {
                    self.go(x, false)?
                };
                row.push(e);
            }
            out.push(row);
        }
        Some(Expr::new(ExprKind::Block(out), span))
    }
}

fn fresh(names: &Names, base: String) -> String {
    let mut n = base;
    while names.all.contains(&n) {
        n.push('_');
    }
    n
}

fn reduce_one(
    spec: &Spec,
    data: &BTreeMap<String, Mat<f64>>,
    y: &str,
    rows: &DimExpr,
) -> Option<(Spec, BTreeMap<String, Mat<f64>>, Reduction)> {
    let names = Names::of(spec);
    // Bound data declared with `rows` columns.
    let mut factor_decls: BTreeMap<String, DataDecl> = BTreeMap::new();
    for item in &spec.items {
        if let Item::Data(d) = item {
            if let Some(s) = &d.shape {
                if d.value.is_none() && &s.cols == rows && data.contains_key(&d.name.name) {
                    factor_decls.insert(d.name.name.clone(), d.clone());
                }
            }
        }
    }
    let mut suffix = "_Q".to_string();
    while factor_decls
        .keys()
        .any(|w| names.all.contains(&format!("{w}{suffix}")))
    {
        suffix.push('_');
    }
    let mut scan = Scan {
        y,
        rows,
        factors_ok: factor_decls.keys().cloned().collect(),
        found: Vec::new(),
        z: fresh(&names, format!("Z_{y}")),
        rank_dim: fresh(&names, format!("r_{y}")),
        suffix,
        names,
    };
    let mut out = spec.clone();
    for item in &mut out.items {
        match item {
            Item::SubjectTo(s) => {
                for c in &mut s.constraints {
                    let r = &c.relation;
                    let semidefinite = matches!(
                        r.op,
                        RelOp::Le | RelOp::Ge | RelOp::Lt | RelOp::Gt | RelOp::Eq
                    );
                    let side_ok = |e: &Expr| is_zero(e) || scan.scaled_identity(e);
                    let lhs_top = semidefinite && side_ok(&r.rhs);
                    let rhs_top = semidefinite && side_ok(&r.lhs);
                    let lhs = scan.go(&r.lhs, lhs_top)?;
                    let rhs = scan.go(&r.rhs, rhs_top)?;
                    c.relation.lhs = lhs;
                    c.relation.rhs = rhs;
                }
            }
            Item::Objective(o) => o.expr = scan.go(&o.expr, false)?,
            Item::Output(o) => o.expr = scan.go(&o.expr, false)?,
            Item::Uncertain(u) => {
                let uses = u.def.iter().any(|e| scan.contains_y(e))
                    || u.bound
                        .iter()
                        .any(|b| scan.contains_y(&b.lhs) || scan.contains_y(&b.rhs));
                if uses {
                    return None;
                }
            }
            _ => {}
        }
    }
    if scan.found.is_empty() {
        return None;
    }
    // W = [W_1; W_2; ...] (p x T), finite, consistent T.
    let ws: Vec<&Mat<f64>> = scan.found.iter().map(|w| &data[w]).collect();
    let t = ws[0].ncols();
    if ws.iter().any(|w| w.ncols() != t) {
        return None;
    }
    let p: usize = ws.iter().map(|w| w.nrows()).sum();
    if p == 0 || t == 0 {
        return None;
    }
    let all_finite = ws
        .iter()
        .all(|w| (0..t).all(|j| (0..w.nrows()).all(|i| w[(i, j)].is_finite())));
    if !all_finite {
        return None;
    }
    let basis = row_space_basis_of(&ws)?;
    let r = basis.ncols();
    if r == 0 || r >= t {
        return None;
    }
    // Declarations: `dim r_Y = r`, `data W_Q : rows(W) x r_Y` before `var Y`,
    // and `var Y` itself becomes `var Z_Y : mat(r_Y, cols)`.
    let mut new_data = BTreeMap::new();
    let mut factors = Vec::new();
    let mut items = Vec::new();
    for item in out.items {
        if let Item::Var(v) = &item {
            if v.names.iter().any(|n| n.name == y) {
                let sp = v.span;
                let ident = |n: &str| Ident {
                    name: n.to_string(),
                    span: sp,
                };
                let dim_name = DimExpr {
                    kind: DimExprKind::Name(scan.rank_dim.clone()),
                    span: sp,
                };
                items.push(Item::Dim(DimDecl {
                    name: ident(&scan.rank_dim),
                    value: Some(DimExpr {
                        kind: DimExprKind::Lit(r as u64),
                        span: sp,
                    }),
                    span: sp,
                }));
                for w in &scan.found {
                    let d = &factor_decls[w];
                    let name = format!("{w}{}", scan.suffix);
                    let rows_w = d.shape.as_ref().map(|s| s.rows.clone())?;
                    items.push(Item::Data(DataDecl {
                        name: ident(&name),
                        shape: Some(ShapeExpr {
                            rows: rows_w,
                            cols: dim_name.clone(),
                            span: sp,
                        }),
                        value: None,
                        span: sp,
                    }));
                    new_data.insert(name.clone(), &data[w] * &basis);
                    factors.push((w.clone(), name));
                }
                // Split a `var A, Y : mat(..)` declaration.
                let mut v = v.clone();
                let cols = match &v.ty {
                    VarType::Mat(_, c) => c.clone(),
                    _ => return None,
                };
                v.names.retain(|n| n.name != y);
                if !v.names.is_empty() {
                    items.push(Item::Var(v.clone()));
                }
                items.push(Item::Var(crate::syntax::ast::VarDecl {
                    names: vec![ident(&scan.z)],
                    ty: VarType::Mat(dim_name, cols),
                    span: sp,
                }));
                continue;
            }
        }
        items.push(item);
    }
    let red = Reduction {
        var: y.to_string(),
        reduced_var: scan.z.clone(),
        rank_dim: scan.rank_dim.clone(),
        basis,
        factors,
    };
    Some((Spec { items }, new_data, red))
}

/// Orthonormal basis of the column space of `wt` (T x p): the left singular
/// vectors whose singular value exceeds `max(T, p) * eps * sigma_max`.
/// `None` if the SVD fails.
pub fn row_space_basis(wt: &Mat<f64>) -> Option<Mat<f64>> {
    let w = wt.transpose().to_owned();
    row_space_basis_of(&[&w])
}

/// Rows of `W'` per chunk of the tall-skinny QR.
const CHUNK: usize = 4096;

/// [`row_space_basis`] of `W' = [W_1; W_2; ...]'`, from the factors (each
/// `p_i x T`) without forming `W'`. In O(T p^2) work:
/// 1. `R` (p x p) of a thin QR `W' = Q1 R`, by a tall-skinny QR over chunks
///    of rows (`R` of `[R_prev; chunk]`, chunk by chunk);
/// 2. the SVD `R = U S V'`; the kept part `S_r`, `V_r` (singular values of
///    `W'` above the rank tolerance);
/// 3. `B = W' V_r S_r^-1` (`= Q1 U_r`, the left singular vectors);
/// 4. one Cholesky re-orthogonalisation `B <- B L'^-1` with `B'B = L L'`, so
///    the basis is orthonormal to rounding however small the kept `S_r`.
pub fn row_space_basis_of(ws: &[&Mat<f64>]) -> Option<Mat<f64>> {
    let t = ws.first()?.ncols();
    let p: usize = ws.iter().map(|w| w.nrows()).sum();
    if p == 0 || t == 0 || ws.iter().any(|w| w.ncols() != t) {
        return None;
    }
    let row_into = |j: usize, out: &mut Mat<f64>, r: usize| {
        let mut off = 0;
        for w in ws {
            for i in 0..w.nrows() {
                out[(r, off + i)] = w[(i, j)];
            }
            off += w.nrows();
        }
    };
    // 1. Tall-skinny QR: R of [R_prev; W'(chunk, :)].
    let mut r_acc: Option<Mat<f64>> = None;
    let mut start = 0;
    while start < t {
        let end = (start + CHUNK).min(t);
        let k0 = r_acc.as_ref().map_or(0, |r| r.nrows());
        let mut stack = Mat::<f64>::zeros(k0 + end - start, p);
        if let Some(r) = &r_acc {
            for j in 0..p {
                for i in 0..k0 {
                    stack[(i, j)] = r[(i, j)];
                }
            }
        }
        for j in start..end {
            row_into(j, &mut stack, k0 + j - start);
        }
        r_acc = Some(stack.qr().thin_R().to_owned());
        start = end;
    }
    let rr = r_acc?;
    // 2. SVD of the small R.
    let svd = rr.thin_svd().ok()?;
    let s = svd.S().column_vector();
    let k = s.nrows();
    let smax = (0..k).map(|i| s[i].abs()).fold(0.0, f64::max);
    let tol = (t.max(p) as f64) * f64::EPSILON * smax;
    let keep: Vec<usize> = (0..k).filter(|&i| s[i].abs() > tol && smax > 0.0).collect();
    let r = keep.len();
    if r == 0 {
        return Some(Mat::zeros(t, 0));
    }
    let v = svd.V();
    // 3. B = W' V_r S_r^-1, row by row.
    let vs = Mat::<f64>::from_fn(p, r, |a, c| v[(a, keep[c])] / s[keep[c]]);
    let mut b = Mat::<f64>::zeros(t, r);
    let mut row = Mat::<f64>::zeros(1, p);
    for j in 0..t {
        row_into(j, &mut row, 0);
        for c in 0..r {
            let mut acc = 0.0;
            for a in 0..p {
                acc += row[(0, a)] * vs[(a, c)];
            }
            b[(j, c)] = acc;
        }
    }
    // 4. Re-orthogonalise: B'B = L L', basis = B L'^-1.
    let g = b.transpose() * &b;
    let l = g.llt(faer::Side::Lower).ok()?.L().to_owned();
    let mut linv_t = Mat::<f64>::identity(r, r);
    // Solve L' X = I (upper triangular) column by column.
    for c in 0..r {
        for i in (0..r).rev() {
            let mut acc = if i == c { 1.0 } else { 0.0 };
            for m in i + 1..r {
                acc -= l[(m, i)] * linv_t[(m, c)];
            }
            linv_t[(i, c)] = acc / l[(i, i)];
        }
    }
    // b <- b * L'^-1, in place row by row (no second T x r matrix).
    let mut buf = vec![0.0; r];
    for j in 0..t {
        for (c, out) in buf.iter_mut().enumerate() {
            *out = (0..=c).map(|m| b[(j, m)] * linv_t[(m, c)]).sum();
        }
        for (c, v) in buf.iter().enumerate() {
            b[(j, c)] = *v;
        }
    }
    Some(b)
}

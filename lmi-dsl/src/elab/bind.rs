//! Binding: an [`Elaborated`] spec plus named matrices and parameter values
//! to an [`ir::Problem`].
//!
//! Free dims are solved from the shapes of the bound data (each data shape
//! entry that is a single free dim fixes it; the others are checked), then
//! every size is a number, inline data are evaluated, and each expression is
//! lowered to an [`ir::AffineMat`] (constraints, objective) or an
//! [`ir::OutputExpr`] (outputs).

use super::dims::{Dim, DimSym, Shape};
use super::texpr::{TExpr, TKind};
use super::{Elaborated, TConstraint, TConstraintKind, VarClass};
use crate::ir::{
    self, AffineMat, ConeConstraint, ConeKind, ConstraintKind, LinExpr, Origin, OutFn, OutputExpr,
    VarKind,
};
use crate::syntax::ast::Span;
use faer::Mat;
use std::collections::BTreeMap;

/// Largest size (of a dim, a variable or a matrix) accepted when binding.
pub const MAX_SIZE: i64 = 1_000_000;
/// Most scalar unknowns accepted in a bound problem.
pub const MAX_UNKNOWNS: usize = 10_000_000;
/// Most nonzero entries accepted in all semidefinite constraints, counted
/// by a structural bound before they are built (see
/// `Binder::nonzero_bound`). Each lowered entry costs about 100 bytes, so
/// this keeps binding near 1 GB (a dense `sym(4100)` LMI, 1.7e7 entries,
/// needed more than 2 GB: a fuzz finding).
pub const MAX_PSD_ROWS: usize = 10_000_000;

/// Run-time inputs: data matrices and parameter overrides, by name.
#[derive(Clone, Debug, Default)]
pub struct Bindings {
    pub data: BTreeMap<String, Mat<f64>>,
    pub params: BTreeMap<String, f64>,
    /// Margin of strict inequalities (`None`: [`ir::ProblemSettings`] default).
    pub strict_margin: Option<f64>,
}

/// Why binding failed. `at` is `file:line:col` of the declaration or
/// constraint concerned.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BindError {
    #[error("data `{name}` declared at {at} is not bound (give it with --data {name}=FILE)")]
    Unbound { name: String, at: String },
    #[error("data `{name}` is given but the spec declares no such data")]
    UnknownData { name: String },
    #[error("data `{name}` has a value in the spec ({at}) and cannot also be bound")]
    AlreadyDefined { name: String, at: String },
    #[error("param `{name}` is given but the spec declares no such param")]
    UnknownParam { name: String },
    #[error("param `{name}` = {value} is not a finite number")]
    BadParam { name: String, value: f64 },
    #[error("data `{name}` contains {value} at row {row}, column {col}; only finite numbers are allowed")]
    NonFinite {
        name: String,
        row: usize,
        col: usize,
        value: f64,
    },
    #[error("data `{name}` is {found} but declared {declared} at {at}{detail}")]
    ShapeMismatch {
        name: String,
        declared: String,
        found: String,
        at: String,
        detail: String,
    },
    #[error("dim `{name}` ({at}) is not fixed by the shape of any bound data")]
    UnfixedDim { name: String, at: String },
    #[error("dim `{name}` would be {value} (from the shape of `{from}`), a negative size")]
    NegativeDim {
        name: String,
        value: i64,
        from: String,
    },
    #[error("a size at {at} evaluates to {value}, which is negative")]
    NegativeSize { at: String, value: i64 },
    #[error("data `{name}` must be symmetric for the constraint at {at} (`{text}`), but entry ({i}, {j}) = {a} and entry ({j}, {i}) = {b}")]
    NotSymmetric {
        name: String,
        at: String,
        text: String,
        i: usize,
        j: usize,
        a: f64,
        b: f64,
    },
    #[error("{at}: {message}")]
    Eval { at: String, message: String },
    #[error("the bound problem is inconsistent: {0}")]
    Ir(ir::IrError),
}

/// State of one binding.
struct Binder<'a> {
    spec: &'a Elaborated,
    free: Vec<Option<i64>>,
    data: Vec<Option<Mat<f64>>>,
    params: Vec<f64>,
    /// The data whose shape fixed each free dim.
    fixed_by: Vec<Option<String>>,
    problem: ir::Problem,
}

impl<'a> Binder<'a> {
    fn new(spec: &'a Elaborated) -> Self {
        Binder {
            spec,
            free: vec![None; spec.free_dims.len()],
            data: vec![None; spec.data.len()],
            params: spec.params.iter().map(|p| p.value).collect(),
            fixed_by: vec![None; spec.free_dims.len()],
            problem: ir::Problem::new(),
        }
    }
}

fn shape_text(r: usize, c: usize) -> String {
    format!("{r} x {c}")
}

impl Elaborated {
    /// `file:line:col` of a span.
    pub fn at(&self, span: Span) -> String {
        let (l, c) = self.file.line_col(span.start);
        format!("{}:{l}:{c}", self.file.name)
    }

    /// The value of each free dim (such as `T`) fixed by the shapes of the
    /// bound data, by name.
    pub fn free_dim_values(
        &self,
        inputs: &Bindings,
    ) -> Result<BTreeMap<String, usize>, Vec<BindError>> {
        let mut b = Binder::new(self);
        let mut errs = b.inputs(inputs);
        if errs.is_empty() {
            errs.extend(b.free_dims());
        }
        if !errs.is_empty() {
            return Err(errs);
        }
        Ok(self
            .free_names()
            .into_iter()
            .zip(&b.free)
            .map(|(n, v)| (n, v.map_or(0, |v| v.max(0) as usize)))
            .collect())
    }

    /// Binds data and params and lowers the spec to an [`ir::Problem`].
    /// Reports every binding error found.
    pub fn bind(&self, inputs: &Bindings) -> Result<ir::Problem, Vec<BindError>> {
        let mut b = Binder::new(self);
        if let Some(m) = inputs.strict_margin {
            b.problem.settings.strict_margin = m;
        }
        let mut errs = b.inputs(inputs);
        if errs.is_empty() {
            errs.extend(b.free_dims());
        }
        if errs.is_empty() {
            errs.extend(b.data_shapes());
        }
        if errs.is_empty() {
            errs.extend(b.inline_data());
        }
        if errs.is_empty() {
            errs.extend(b.symmetry_obligations());
        }
        if errs.is_empty() {
            errs.extend(b.problem_items());
        }
        if !errs.is_empty() {
            return Err(errs);
        }
        b.problem
            .validate()
            .map_err(|es| es.into_iter().map(BindError::Ir).collect::<Vec<_>>())?;
        Ok(b.problem)
    }
}

impl Binder<'_> {
    fn inputs(&mut self, inputs: &Bindings) -> Vec<BindError> {
        let spec = self.spec;
        let mut errs = Vec::new();
        for (name, m) in &inputs.data {
            match spec.data.iter().position(|d| &d.name == name) {
                None => errs.push(BindError::UnknownData { name: name.clone() }),
                Some(i) if spec.data[i].value.is_some() => errs.push(BindError::AlreadyDefined {
                    name: name.clone(),
                    at: spec.at(spec.data[i].span),
                }),
                Some(i) => {
                    let bad = (0..m.ncols())
                        .flat_map(|j| (0..m.nrows()).map(move |r| (r, j)))
                        .find(|&(r, j)| !m[(r, j)].is_finite());
                    if let Some((r, j)) = bad {
                        errs.push(BindError::NonFinite {
                            name: name.clone(),
                            row: r + 1,
                            col: j + 1,
                            value: m[(r, j)],
                        });
                    }
                    self.data[i] = Some(m.clone());
                }
            }
        }
        for (name, v) in &inputs.params {
            match spec.params.iter().position(|p| &p.name == name) {
                None => errs.push(BindError::UnknownParam { name: name.clone() }),
                Some(_) if !v.is_finite() => errs.push(BindError::BadParam {
                    name: name.clone(),
                    value: *v,
                }),
                Some(i) => self.params[i] = *v,
            }
        }
        for (i, d) in spec.data.iter().enumerate() {
            if d.value.is_none() && self.data[i].is_none() {
                errs.push(BindError::Unbound {
                    name: d.name.clone(),
                    at: spec.at(d.span),
                });
            }
        }
        errs
    }

    /// Solves free dims from bound data shapes.
    fn free_dims(&mut self) -> Vec<BindError> {
        let spec = self.spec;
        let names = spec.free_names();
        let mut errs = Vec::new();
        // (dim, value, data index)
        let mut pending: Vec<(Dim, i64, usize)> = Vec::new();
        for (i, d) in spec.data.iter().enumerate() {
            if d.value.is_some() {
                continue;
            }
            let (Some(shape), Some(m)) = (&d.shape, &self.data[i]) else {
                continue;
            };
            pending.push((shape.rows.clone(), m.nrows() as i64, i));
            pending.push((shape.cols.clone(), m.ncols() as i64, i));
        }
        loop {
            let mut progress = false;
            let mut rest = Vec::new();
            for (dim, value, i) in pending {
                let d = self.subst(&dim);
                let frees: Vec<(usize, i64)> = d
                    .terms
                    .iter()
                    .filter_map(|(s, a)| match s {
                        DimSym::Free(k) => Some((*k, *a)),
                        DimSym::Hole(_) => None,
                    })
                    .collect();
                match frees.as_slice() {
                    [(k, c)] if *c == 1 || *c == -1 => {
                        let v = value.saturating_sub(d.constant).saturating_mul(*c);
                        if v < 0 {
                            errs.push(BindError::NegativeDim {
                                name: names[*k].clone(),
                                value: v,
                                from: spec.data[i].name.clone(),
                            });
                        }
                        self.free[*k] = Some(v);
                        self.fixed_by[*k] = Some(spec.data[i].name.clone());
                        progress = true;
                    }
                    [] => {}
                    _ => rest.push((dim, value, i)),
                }
            }
            pending = rest;
            if !progress || pending.is_empty() {
                break;
            }
        }
        for (k, v) in self.free.iter().enumerate() {
            if v.is_none() {
                errs.push(BindError::UnfixedDim {
                    name: names[k].clone(),
                    at: spec.at(spec.free_dims[k].span),
                });
            }
        }
        errs
    }

    fn subst(&self, d: &Dim) -> Dim {
        d.substitute(&|s| match s {
            DimSym::Free(k) => self.free.get(k).copied().flatten().map(Dim::lit),
            DimSym::Hole(_) => None,
        })
    }

    /// The numeric value of a dim (after free dims are fixed).
    fn eval_dim(&self, d: &Dim, span: Span) -> Result<usize, BindError> {
        let v = self.subst(d);
        match v.as_const() {
            Some(c) if c > MAX_SIZE => Err(BindError::Eval {
                at: self.spec.at(span),
                message: format!("a size evaluates to {c}, more than the supported {MAX_SIZE}"),
            }),
            Some(c) if c >= 0 => Ok(c as usize),
            Some(c) => Err(BindError::NegativeSize {
                at: self.spec.at(span),
                value: c,
            }),
            None => Err(BindError::Eval {
                at: self.spec.at(span),
                message: "a size depends on an unknown dim".into(),
            }),
        }
    }

    fn eval_shape(&self, s: &Shape, span: Span) -> Result<(usize, usize), BindError> {
        Ok((self.eval_dim(&s.rows, span)?, self.eval_dim(&s.cols, span)?))
    }

    /// Checks every bound matrix against its declared shape.
    fn data_shapes(&mut self) -> Vec<BindError> {
        let spec = self.spec;
        let names = spec.free_names();
        let mut errs = Vec::new();
        for (i, d) in spec.data.iter().enumerate() {
            let (Some(shape), Some(m)) = (&d.shape, &self.data[i]) else {
                continue;
            };
            if d.value.is_some() {
                continue;
            }
            let want = match self.eval_shape(shape, d.span) {
                Ok(w) => w,
                Err(e) => {
                    errs.push(e);
                    continue;
                }
            };
            if want != (m.nrows(), m.ncols()) {
                let mut detail = String::new();
                let fixed: Vec<String> = shape
                    .rows
                    .terms
                    .keys()
                    .chain(shape.cols.terms.keys())
                    .filter_map(|s| match s {
                        DimSym::Free(k) => self.free[*k].map(|v| match &self.fixed_by[*k] {
                            Some(from) if from != &d.name => {
                                format!("{} = {v} from `{from}`", names[*k])
                            }
                            _ => format!("{} = {v}", names[*k]),
                        }),
                        DimSym::Hole(_) => None,
                    })
                    .collect();
                let mut fixed = fixed;
                fixed.dedup();
                if !fixed.is_empty() {
                    detail = format!(
                        " (with {}), i.e. {}",
                        fixed.join(", "),
                        shape_text(want.0, want.1)
                    );
                }
                errs.push(BindError::ShapeMismatch {
                    name: d.name.clone(),
                    declared: shape.display(&names),
                    found: shape_text(m.nrows(), m.ncols()),
                    at: spec.at(d.span),
                    detail,
                });
            }
        }
        errs
    }

    fn inline_data(&mut self) -> Vec<BindError> {
        let spec = self.spec;
        for (i, d) in spec.data.iter().enumerate() {
            if let Some(v) = &d.value {
                match self.lower(v) {
                    Ok(a) => match a.as_constant() {
                        Some(m) => self.data[i] = Some(m),
                        None => {
                            return vec![BindError::Eval {
                                at: spec.at(v.span),
                                message: format!("the value of `{}` is not constant", d.name),
                            }]
                        }
                    },
                    Err(e) => return vec![e],
                }
            }
        }
        Vec::new()
    }

    fn symmetry_obligations(&self) -> Vec<BindError> {
        let spec = self.spec;
        let mut errs = Vec::new();
        for (i, d) in spec.data.iter().enumerate() {
            let (Some(&c), Some(m)) = (d.must_be_symmetric.first(), &self.data[i]) else {
                continue;
            };
            let scale = (0..m.ncols())
                .flat_map(|j| (0..m.nrows()).map(move |r| (r, j)))
                .fold(0.0f64, |s, (r, j)| s.max(m[(r, j)].abs()));
            'outer: for j in 0..m.ncols() {
                for r in 0..j.min(m.nrows()) {
                    let (a, b) = (m[(r, j)], m[(j, r)]);
                    if (a - b).abs() > 1e-12 * scale {
                        let con = &spec.constraints[c];
                        errs.push(BindError::NotSymmetric {
                            name: d.name.clone(),
                            at: spec.at(con.span),
                            text: con.text.clone(),
                            i: r + 1,
                            j: j + 1,
                            a,
                            b,
                        });
                        break 'outer;
                    }
                }
            }
        }
        errs
    }

    fn origin(&self, span: Span, text: &str) -> Origin {
        Origin {
            span: Some(self.spec.ir_span(span)),
            text: text.to_string(),
            pass: None,
        }
    }

    fn problem_items(&mut self) -> Vec<BindError> {
        let spec = self.spec;
        let mut errs = Vec::new();
        let mut unknowns = 0usize;
        for v in &spec.vars {
            let kind = match &v.class {
                VarClass::Scalar => Ok(VarKind::Scalar),
                VarClass::Sym(n) => self.eval_dim(n, v.span).map(VarKind::Sym),
                VarClass::Diag(n) => self.eval_dim(n, v.span).map(VarKind::Diag),
                VarClass::Mat(m, n) => self
                    .eval_dim(m, v.span)
                    .and_then(|a| Ok(VarKind::Mat(a, self.eval_dim(n, v.span)?))),
            };
            let kind = kind.and_then(|k| {
                unknowns = unknowns.saturating_add(k.len());
                if unknowns > MAX_UNKNOWNS {
                    Err(BindError::Eval {
                        at: spec.at(v.span),
                        message: format!(
                            "the variables up to `{}` have {unknowns} scalar unknowns, more than the supported {MAX_UNKNOWNS}",
                            v.name
                        ),
                    })
                } else {
                    Ok(k)
                }
            });
            match kind {
                Ok(k) => {
                    let o = self.origin(v.span, &v.name);
                    self.problem.add_variable(v.name.clone(), k, o);
                }
                Err(e) => errs.push(e),
            }
        }
        if !errs.is_empty() {
            return errs;
        }
        let mut psd_rows = 0usize;
        for c in &spec.constraints {
            if matches!(c.kind, TConstraintKind::PsdLe | TConstraintKind::PsdGe) {
                // A bound on the structural nonzeros of the constraint's
                // matrix, before anything of that size is built (a big
                // arrow-shaped block such as [M, Y'; Y, -lambda I_T] is sparse
                // and compiled in small blocks; a dense T x T product is not).
                let nnz = self
                    .nonzero_bound(&c.lhs)
                    .saturating_add(self.nonzero_bound(&c.rhs));
                psd_rows = psd_rows.saturating_add(nnz);
                if psd_rows > MAX_PSD_ROWS {
                    errs.push(BindError::Eval {
                        at: spec.at(c.span),
                        message: format!(
                            "the semidefinite constraints up to this one may have more than {MAX_PSD_ROWS} nonzero entries"
                        ),
                    });
                    return errs;
                }
            }
            if let TConstraintKind::Atom(f) = c.kind {
                // `normfro(M) <= s`, `logdet(M) >= s`, ...: epigraph form.
                let r = self
                    .lower(&c.lhs)
                    .and_then(|a| Ok((a, self.lower(&c.rhs)?.entry(0, 0))))
                    .and_then(|(a, s)| {
                        let o = self.origin(c.span, &c.text);
                        self.epigraph(f, &a, s, o, c.span)
                    });
                if let Err(e) = r {
                    errs.push(e);
                }
                continue;
            }
            let m = self
                .lower(&c.lhs)
                .and_then(|l| Ok((l, self.lower(&c.rhs)?)))
                .and_then(|(l, r)| {
                    l.sub(&r).map_err(|e| BindError::Eval {
                        at: spec.at(c.span),
                        message: e.to_string(),
                    })
                });
            let m = match m {
                Ok(m) => m,
                Err(e) => {
                    errs.push(e);
                    continue;
                }
            };
            // `D .>= c` for `var D : diag(n)`: the structural zeros of D are
            // not constrained (they are no unknowns); only the diagonal is.
            let m = if diag_elementwise(spec, c) {
                let n = m.rows().min(m.cols());
                let mut d = AffineMat::zeros(n, 1);
                for k in 0..n {
                    d.set(k, 0, m.entry(k, k));
                }
                d
            } else {
                m
            };
            let kind = match c.kind {
                TConstraintKind::Eq => ConstraintKind::Eq,
                TConstraintKind::PsdLe => ConstraintKind::PsdLe,
                TConstraintKind::PsdGe => ConstraintKind::PsdGe,
                TConstraintKind::ElemLe => ConstraintKind::ElemLe,
                TConstraintKind::ElemGe => ConstraintKind::ElemGe,
                TConstraintKind::Atom(_) => unreachable!("handled above"),
            };
            let margin = if c.strict {
                self.problem.settings.strict_margin
            } else {
                0.0
            };
            let o = self.origin(c.span, &c.text);
            self.problem.add_constraint(kind, m, margin, o);
        }
        if let Some(o) = &spec.objective {
            match self.lower(&o.expr) {
                Ok(a) => {
                    let mut e = a.entry(0, 0);
                    let origin = self.origin(o.span, &o.text);
                    // Each atom term `coef * f(M)`: a new scalar t with
                    // f(M) <= t (convex f) or f(M) >= t (concave f).
                    for term in &o.atoms {
                        let r = self.lower(&term.arg).and_then(|arg| {
                            let name =
                                format!("{}#{}", term.func.name(), self.problem.variables.len());
                            let id = self.problem.add_variable(
                                name,
                                VarKind::Scalar,
                                self.origin(term.span, &self.spec.file.text[term.span.range()]),
                            );
                            let t = LinExpr::unknown(self.problem.variable(id).offset, 1.0);
                            e.add_scaled(&t, term.coef);
                            self.epigraph(term.func, &arg, t, origin.clone(), term.span)
                        });
                        if let Err(err) = r {
                            errs.push(err);
                        }
                    }
                    self.problem.objective = match o.sense {
                        crate::syntax::ast::Sense::Minimize => ir::Objective::Minimize(e, origin),
                        crate::syntax::ast::Sense::Maximize => ir::Objective::Maximize(e, origin),
                    };
                }
                Err(e) => errs.push(e),
            }
        }
        for out in &spec.outputs {
            match self.lower_output(&out.expr) {
                Ok(e) => {
                    let origin = self.origin(out.span, &out.text);
                    self.problem.outputs.push(ir::Output {
                        name: out.name.clone(),
                        expr: e,
                        origin,
                    });
                }
                Err(e) => errs.push(e),
            }
        }
        errs
    }

    /// `f(arg) <= s` for a convex atom (`norm2`, `normfro`), `f(arg) >= s`
    /// for a concave one (`log`, `logdet`), as cones:
    /// * `norm2(M) <= s`: `[s I, M; M', s I] >= 0`;
    /// * `normfro(M) <= s`: the second-order cone `(s, entries of M)`;
    /// * `log(x) >= s`: the exponential cone `(s, 1, x)`;
    /// * `logdet(M) >= s` (M symmetric): with `L` lower triangular (the
    ///   unknowns of a new `sym(n)` variable) and `u` a new `n x 1`,
    ///   `[M, L; L', diag(diag(L))] >= 0`, `(u_i, 1, L_ii)` exponential cones
    ///   (`u_i <= log L_ii`) and `sum u_i >= s`. Exact: the block says
    ///   `M >= L D^-1 L'` with `det(L D^-1 L') = prod L_ii`, and `L = C diag(C)`
    ///   for the Cholesky factor `C` of M attains `prod L_ii = det M`.
    fn epigraph(
        &mut self,
        f: OutFn,
        arg: &AffineMat,
        s: LinExpr,
        origin: Origin,
        span: Span,
    ) -> Result<(), BindError> {
        let (m, n) = arg.shape();
        match f {
            OutFn::Norm2 => {
                let mut b = AffineMat::zeros(m + n, m + n);
                for i in 0..m + n {
                    b.set(i, i, s.clone());
                }
                for (&(i, j), e) in arg.iter() {
                    b.set(i, m + j, e.clone());
                    b.set(m + j, i, e.clone());
                }
                self.problem
                    .add_constraint(ConstraintKind::PsdGe, b, 0.0, origin);
            }
            OutFn::NormFro => {
                let mut args = vec![s];
                args.extend(arg.iter().map(|(_, e)| e.clone()));
                self.problem.cones.push(ConeConstraint {
                    kind: ConeKind::SecondOrder,
                    args,
                    origin,
                });
            }
            OutFn::Log => {
                if (m, n) != (1, 1) {
                    return Err(BindError::Eval {
                        at: self.spec.at(span),
                        message: format!(
                            "`log` of a {m}x{n} matrix in a constraint: expected a scalar"
                        ),
                    });
                }
                self.problem.cones.push(ConeConstraint {
                    kind: ConeKind::Exp,
                    args: vec![s, LinExpr::constant(1.0), arg.entry(0, 0)],
                    origin,
                });
            }
            OutFn::LogDet => {
                arg.check_symmetric(1e-12).map_err(|e| BindError::Eval {
                    at: self.spec.at(span),
                    message: format!("the argument of `logdet`: {e}"),
                })?;
                let k = self.problem.variables.len();
                let lid = self.problem.add_variable(
                    format!("logdet#{k}.L"),
                    VarKind::Sym(n),
                    origin.clone(),
                );
                let uid = self.problem.add_variable(
                    format!("logdet#{k}.u"),
                    VarKind::Mat(n, 1),
                    origin.clone(),
                );
                let (loff, uoff) = (
                    self.problem.variable(lid).offset,
                    self.problem.variable(uid).offset,
                );
                let l = |i: usize, j: usize| {
                    LinExpr::unknown(loff + VarKind::Sym(n).local_index(i, j).unwrap_or(0), 1.0)
                };
                let mut b = AffineMat::zeros(2 * n, 2 * n);
                for (&(i, j), e) in arg.iter() {
                    b.set(i, j, e.clone());
                }
                for j in 0..n {
                    for i in j..n {
                        b.set(i, n + j, l(i, j));
                        b.set(n + j, i, l(i, j));
                    }
                    b.set(n + j, n + j, l(j, j));
                }
                self.problem
                    .add_constraint(ConstraintKind::PsdGe, b, 0.0, origin.clone());
                let mut total = LinExpr::default();
                for i in 0..n {
                    self.problem.cones.push(ConeConstraint {
                        kind: ConeKind::Exp,
                        args: vec![
                            LinExpr::unknown(uoff + i, 1.0),
                            LinExpr::constant(1.0),
                            l(i, i),
                        ],
                        origin: origin.clone(),
                    });
                    total.add_term(uoff + i, 1.0);
                }
                total.add_scaled(&s, -1.0);
                self.problem.add_constraint(
                    ConstraintKind::ElemGe,
                    AffineMat::scalar(total),
                    0.0,
                    origin,
                );
            }
            _ => {
                return Err(BindError::Eval {
                    at: self.spec.at(span),
                    message: format!("`{}` has no epigraph form", f.name()),
                })
            }
        }
        Ok(())
    }

    /// Rows `lo:hi` (1-based, inclusive; `None`: all) of `n`, as a 0-based
    /// half-open range; out of range is an error at `span`.
    fn index_range(
        &self,
        r: &Option<(Dim, Dim)>,
        n: usize,
        what: &str,
        span: Span,
    ) -> Result<(usize, usize), BindError> {
        let Some((lo, hi)) = r else {
            return Ok((0, n));
        };
        let (lo, hi) = (self.eval_dim(lo, span)?, self.eval_dim(hi, span)?);
        if lo < 1 || hi < lo || hi > n {
            return Err(BindError::Eval {
                at: self.spec.at(span),
                message: format!(
                    "index out of range: {what}s {lo}:{hi} of a matrix with {n} {what}s (indices are 1-based, ranges include both ends)"
                ),
            });
        }
        Ok((lo - 1, hi))
    }

    /// An upper bound on the structurally nonzero entries of `t` once
    /// lowered (saturating; the full size where a dim cannot be evaluated).
    fn nonzero_bound(&self, t: &TExpr) -> usize {
        let (r, c) = self
            .eval_shape(&t.shape, t.span)
            .unwrap_or((usize::MAX, usize::MAX));
        let full = r.saturating_mul(c);
        let bound = match &t.kind {
            TKind::Num(_) | TKind::Param(_) | TKind::DimValue(_) => 1,
            TKind::Data(_) | TKind::Uncertain(_) | TKind::Literal(_) => full,
            TKind::Var(_) => full,
            TKind::Identity => r.min(c),
            TKind::Zeros => 0,
            TKind::Add(a, b) | TKind::Sub(a, b) => {
                self.nonzero_bound(a).saturating_add(self.nonzero_bound(b))
            }
            TKind::Neg(a) | TKind::Transpose(a) | TKind::Div(a, _) => self.nonzero_bound(a),
            TKind::Scale(a, b) => {
                // one side is 1 x 1
                self.nonzero_bound(a).max(self.nonzero_bound(b))
            }
            TKind::He(a) => self.nonzero_bound(a).saturating_mul(2),
            TKind::MatMul(a, b) => {
                let (na, nb) = (self.nonzero_bound(a), self.nonzero_bound(b));
                let (ra, _) = self.eval_shape(&a.shape, a.span).unwrap_or((r, 0));
                let (_, cb) = self.eval_shape(&b.shape, b.span).unwrap_or((0, c));
                // each nonzero of a meets at most one row of b, each of b
                // at most one column of a
                na.saturating_mul(cb).min(nb.saturating_mul(ra))
            }
            TKind::Trace(_) => 1,
            TKind::Inv(_) | TKind::Broadcast(_) => full,
            TKind::Index { .. } | TKind::DiagOf(_) | TKind::Kron(..) | TKind::Func(..) => full,
            TKind::DiagMat(a) => self.nonzero_bound(a),
            TKind::Blkdiag(parts) => parts
                .iter()
                .fold(0usize, |acc, x| acc.saturating_add(self.nonzero_bound(x))),
            TKind::Block(rows) => rows
                .iter()
                .flatten()
                .fold(0usize, |acc, x| acc.saturating_add(self.nonzero_bound(x))),
        };
        bound.min(full)
    }

    fn eval_err(&self, t: &TExpr, e: impl std::fmt::Display) -> BindError {
        BindError::Eval {
            at: self.spec.at(t.span),
            message: e.to_string(),
        }
    }

    /// Lowers an affine expression.
    fn lower(&self, t: &TExpr) -> Result<AffineMat, BindError> {
        let scalar = |v: f64| AffineMat::scalar(LinExpr::constant(v));
        Ok(match &t.kind {
            TKind::Num(v) => scalar(*v),
            TKind::Param(i) => scalar(self.params[*i]),
            TKind::DimValue(d) => scalar(self.eval_dim(d, t.span)? as f64),
            TKind::Data(i) => match &self.data[*i] {
                Some(m) => AffineMat::from_constant(m),
                None => {
                    return Err(self.eval_err(
                        t,
                        format!("data `{}` has no value yet", self.spec.data[*i].name),
                    ))
                }
            },
            TKind::Var(i) => self.problem.variables[*i].as_affine(),
            TKind::Uncertain(_) => {
                return Err(self.eval_err(t, "uncertain matrices need the robust passes"))
            }
            TKind::Identity => AffineMat::identity(self.eval_dim(&t.shape.rows, t.span)?),
            TKind::Zeros => {
                let (r, c) = self.eval_shape(&t.shape, t.span)?;
                AffineMat::zeros(r, c)
            }
            TKind::Literal(rows) => {
                let m = Mat::from_fn(rows.len(), rows.first().map_or(0, Vec::len), |i, j| {
                    rows[i][j]
                });
                AffineMat::from_constant(&m)
            }
            TKind::Add(a, b) => self
                .lower(a)?
                .add(&self.lower(b)?)
                .map_err(|e| self.eval_err(t, e))?,
            TKind::Sub(a, b) => self
                .lower(a)?
                .sub(&self.lower(b)?)
                .map_err(|e| self.eval_err(t, e))?,
            TKind::Neg(a) => self.lower(a)?.neg(),
            TKind::Scale(s, m) => {
                let s = self.lower(s)?;
                self.lower(m)?
                    .scale_by(&s.entry(0, 0))
                    .map_err(|e| self.eval_err(t, e))?
            }
            TKind::MatMul(a, b) => self
                .lower(a)?
                .mul(&self.lower(b)?)
                .map_err(|e| self.eval_err(t, e))?,
            TKind::Div(a, b) => {
                let d = self.lower(b)?.entry(0, 0);
                if !d.is_constant() || d.constant == 0.0 {
                    return Err(self.eval_err(b, "division by zero"));
                }
                self.lower(a)?.scale(1.0 / d.constant)
            }
            TKind::Transpose(a) => self.lower(a)?.transpose(),
            TKind::He(a) => self.lower(a)?.he().map_err(|e| self.eval_err(t, e))?,
            TKind::Trace(a) => {
                AffineMat::scalar(self.lower(a)?.trace().map_err(|e| self.eval_err(t, e))?)
            }
            TKind::Inv(a) => {
                let a = self.lower(a)?;
                if !a.is_constant() {
                    return Err(self.eval_err(t, "inv() of a decision variable in a constraint"));
                }
                let inv = OutputExpr::Inv(Box::new(OutputExpr::Affine(a)))
                    .eval(&[])
                    .map_err(|e| self.eval_err(t, e))?;
                AffineMat::from_constant(&inv)
            }
            TKind::Block(rows) => {
                let mut blocks = Vec::new();
                for r in rows {
                    let mut row = Vec::new();
                    for e in r {
                        row.push(self.lower(e)?);
                    }
                    blocks.push(row);
                }
                AffineMat::block(&blocks).map_err(|e| self.eval_err(t, e))?
            }
            TKind::Index { arg, rows, cols } => {
                let a = self.lower(arg)?;
                let r = self.index_range(rows, a.rows(), "row", t.span)?;
                let c = self.index_range(cols, a.cols(), "column", t.span)?;
                let mut m = AffineMat::zeros(r.1 - r.0, c.1 - c.0);
                for (&(i, j), e) in a.iter() {
                    if (r.0..r.1).contains(&i) && (c.0..c.1).contains(&j) {
                        m.set(i - r.0, j - c.0, e.clone());
                    }
                }
                m
            }
            TKind::DiagOf(a) => {
                let a = self.lower(a)?;
                if !a.is_square() {
                    return Err(self.eval_err(
                        t,
                        format!(
                            "`diag` of a {}x{} matrix: expected a square matrix or a vector",
                            a.rows(),
                            a.cols()
                        ),
                    ));
                }
                let mut m = AffineMat::zeros(a.rows(), 1);
                for i in 0..a.rows() {
                    m.set(i, 0, a.entry(i, i));
                }
                m
            }
            TKind::DiagMat(a) => {
                let a = self.lower(a)?;
                let n = a.rows().max(a.cols());
                let mut m = AffineMat::zeros(n, n);
                for (&(i, j), e) in a.iter() {
                    let k = i.max(j);
                    m.set(k, k, e.clone());
                }
                m
            }
            TKind::Blkdiag(parts) => {
                let parts = parts
                    .iter()
                    .map(|p| self.lower(p))
                    .collect::<Result<Vec<_>, _>>()?;
                let (r, c) = parts
                    .iter()
                    .fold((0, 0), |(r, c), p| (r + p.rows(), c + p.cols()));
                let mut m = AffineMat::zeros(r, c);
                let (mut r0, mut c0) = (0, 0);
                for p in &parts {
                    for (&(i, j), e) in p.iter() {
                        m.set(r0 + i, c0 + j, e.clone());
                    }
                    r0 += p.rows();
                    c0 += p.cols();
                }
                m
            }
            TKind::Kron(a, b) => {
                let (a, b) = (self.lower(a)?, self.lower(b)?);
                if !a.is_constant() && !b.is_constant() {
                    return Err(self.eval_err(
                        t,
                        "`kron` of two expressions with decision variables is not affine",
                    ));
                }
                let (rb, cb) = b.shape();
                let mut m = AffineMat::zeros(a.rows() * rb, a.cols() * cb);
                for (&(i, j), ea) in a.iter() {
                    for (&(k, l), eb) in b.iter() {
                        let e = if ea.is_constant() {
                            eb.scaled(ea.constant)
                        } else {
                            ea.scaled(eb.constant)
                        };
                        if !e.is_zero() {
                            m.set(i * rb + k, j * cb + l, e);
                        }
                    }
                }
                m
            }
            TKind::Func(f, a) => {
                let a = self.lower(a)?;
                let Some(c) = a.as_constant() else {
                    return Err(
                        self.eval_err(t, format!("`{}` of a decision variable here", f.name()))
                    );
                };
                AffineMat::from_constant(&f.apply(&c).map_err(|e| self.eval_err(t, e))?)
            }
            TKind::Broadcast(a) => {
                let e = self.lower(a)?.entry(0, 0);
                let (r, c) = self.eval_shape(&t.shape, t.span)?;
                let mut m = AffineMat::zeros(r, c);
                for j in 0..c {
                    for i in 0..r {
                        m.set(i, j, e.clone());
                    }
                }
                m
            }
        })
    }

    /// Lowers an output: affine parts as [`OutputExpr::Affine`], the rest as
    /// operation nodes evaluated after the solve.
    fn lower_output(&self, t: &TExpr) -> Result<OutputExpr, BindError> {
        if t.affine {
            return Ok(OutputExpr::Affine(self.lower(t)?));
        }
        let b = |e: &TExpr| self.lower_output(e).map(Box::new);
        Ok(match &t.kind {
            TKind::Add(x, y) => OutputExpr::Add(b(x)?, b(y)?),
            TKind::Sub(x, y) => OutputExpr::Sub(b(x)?, b(y)?),
            TKind::Neg(x) => OutputExpr::Neg(b(x)?),
            TKind::Scale(x, y) | TKind::MatMul(x, y) => OutputExpr::Mul(b(x)?, b(y)?),
            TKind::Div(x, y) => {
                let d = self.lower(y)?.entry(0, 0);
                if !d.is_constant() || d.constant == 0.0 {
                    return Err(self.eval_err(y, "division by zero"));
                }
                OutputExpr::Mul(
                    Box::new(OutputExpr::Affine(AffineMat::scalar(LinExpr::constant(
                        1.0 / d.constant,
                    )))),
                    b(x)?,
                )
            }
            TKind::Transpose(x) => OutputExpr::Transpose(b(x)?),
            TKind::He(x) => OutputExpr::He(b(x)?),
            TKind::Inv(x) => OutputExpr::Inv(b(x)?),
            TKind::Func(f, x) => OutputExpr::Func(*f, b(x)?),
            TKind::DiagOf(x) => OutputExpr::DiagOf(b(x)?),
            TKind::DiagMat(x) => OutputExpr::DiagMat(b(x)?),
            TKind::Kron(x, y) => OutputExpr::Kron(b(x)?, b(y)?),
            TKind::Blkdiag(parts) => OutputExpr::Blkdiag(
                parts
                    .iter()
                    .map(|p| self.lower_output(p))
                    .collect::<Result<Vec<_>, _>>()?,
            ),
            TKind::Index { arg, rows, cols } => {
                let (r, c) = self.eval_shape(&arg.shape, arg.span)?;
                OutputExpr::Slice {
                    arg: b(arg)?,
                    rows: self.index_range(rows, r, "row", t.span)?,
                    cols: self.index_range(cols, c, "column", t.span)?,
                }
            }
            _ => return Err(self.eval_err(t, "this output expression is not supported")),
        })
    }
}

/// An elementwise constraint between a `diag(n)` variable and a repeated
/// scalar (`D .>= 0.1`): it bounds the diagonal entries only.
pub(crate) fn diag_elementwise(spec: &Elaborated, c: &TConstraint) -> bool {
    let is_diag = |t: &TExpr| matches!(t.kind, TKind::Var(i) if spec.vars.get(i).is_some_and(|v| matches!(v.class, VarClass::Diag(_))));
    let is_scalar = |t: &TExpr| matches!(t.kind, TKind::Broadcast(_));
    matches!(c.kind, TConstraintKind::ElemLe | TConstraintKind::ElemGe)
        && ((is_diag(&c.lhs) && is_scalar(&c.rhs)) || (is_scalar(&c.lhs) && is_diag(&c.rhs)))
}

//! Elaboration: [`ast::Spec`] to an [`Elaborated`] spec (names resolved,
//! shapes checked, semidefinite constraints proven symmetric), which
//! [`Elaborated::bind`] turns into an [`ir::Problem`] once the data are known.
//!
//! ```text
//! ast::Spec --elaborate--> Elaborated --bind(data, params)--> ir::Problem
//! ```
//!
//! Elaboration reports every error it finds, each with its place, the source
//! line and what was expected vs found. Sizes may still depend on free dims
//! (such as the number of samples `T`, fixed by the data), so shapes are
//! symbolic ([`dims::Dim`]).
//!
//! Rules:
//! - Names are global and declared once; declarations may come in any order,
//!   except that a `data` value may only use data declared before it or
//!   with a declared shape.
//! - A name in a `data` shape that is declared nowhere is a free dim (as if
//!   `dim T` had been written).
//! - `I` and `0` take their size from context; a `1 x 1` factor of a product is
//!   a scalar multiple.
//! - `<= >= < >` are semidefinite and need square, provably symmetric sides;
//!   `<` and `>` get the margin `eps` ([`ir::ProblemSettings::strict_margin`]).
//! - `.<=` and `.>=` are elementwise; a `1 x 1` side is repeated over the
//!   other side's shape.
//! - `uncertain`, `for all` and `inv()` of decision variables inside
//!   constraints are parsed but rejected: they need the robust passes.

pub mod bind;
pub mod dims;
mod shapes;
mod symmetry;
pub mod texpr;

pub use bind::{BindError, Bindings};
pub use dims::{Dim, DimSym, Shape};
pub use texpr::{TExpr, TKind};

use crate::diagnostics::{Diagnostic, SourceFile};
use crate::ir;
use crate::syntax::ast::{self, DimExpr, DimExprKind, Item, RelOp, Span};
use shapes::{Ctx, Mode};
use std::collections::{BTreeSet, HashMap};

/// A free dim: fixed by the shapes of bound data.
#[derive(Clone, Debug, PartialEq)]
pub struct FreeDim {
    pub name: String,
    pub span: Span,
    /// Introduced by use in a `data` shape rather than by `dim NAME`.
    pub implicit: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct DataInfo {
    pub name: String,
    pub span: Span,
    /// Declared or inferred shape (`None` only while elaborating).
    pub shape: Option<Shape>,
    /// Inline value; `None` means bound at run time.
    pub value: Option<TExpr>,
    /// Constraints (indices) whose symmetry proof assumed this data symmetric.
    pub must_be_symmetric: Vec<usize>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ParamInfo {
    pub name: String,
    pub value: f64,
    pub span: Span,
}

/// The shape class of a variable, with symbolic sizes.
#[derive(Clone, Debug, PartialEq)]
pub enum VarClass {
    Scalar,
    Sym(Dim),
    Diag(Dim),
    Mat(Dim, Dim),
}

#[derive(Clone, Debug, PartialEq)]
pub struct VarInfo {
    pub name: String,
    pub span: Span,
    pub class: VarClass,
    pub shape: Shape,
}

/// Kind of an elaborated constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TConstraintKind {
    Eq,
    PsdLe,
    PsdGe,
    ElemLe,
    ElemGe,
    /// `f(lhs) <= rhs` for a convex atom (`norm2`, `normfro`), `f(lhs) >=
    /// rhs` for a concave one (`log`, `logdet`); `rhs` is a scalar.
    Atom(ir::OutFn),
}

/// A term `coef * f(arg)` of an objective (`f` an epigraph atom).
#[derive(Clone, Debug, PartialEq)]
pub struct TAtomTerm {
    pub func: ir::OutFn,
    pub coef: f64,
    pub arg: TExpr,
    pub span: Span,
}

/// The atoms with an epigraph form in constraints and objectives (besides
/// `lambda_max` / `lambda_min`, rewritten by the atoms pass).
fn epigraph_atom(e: &ast::Expr) -> Option<(ir::OutFn, &ast::Expr)> {
    use ir::OutFn;
    match &e.kind {
        ast::ExprKind::Call { func, args } if args.len() == 1 => match OutFn::of_name(&func.name) {
            Some(f @ (OutFn::LogDet | OutFn::Log | OutFn::Norm2 | OutFn::NormFro)) => {
                Some((f, &args[0]))
            }
            _ => None,
        },
        _ => None,
    }
}

/// Convex (`norm2`, `normfro`) or concave (`log`, `logdet`).
fn atom_is_convex(f: ir::OutFn) -> bool {
    matches!(f, ir::OutFn::Norm2 | ir::OutFn::NormFro)
}

/// `coef * f(arg)`, `f(arg) * coef`, `f(arg) / coef`, `f(arg)` with a
/// numeric coefficient.
fn atom_term(e: &ast::Expr) -> Option<(f64, ir::OutFn, &ast::Expr)> {
    use ast::{BinOp, ExprKind};
    if let Some((f, a)) = epigraph_atom(e) {
        return Some((1.0, f, a));
    }
    match &e.kind {
        ExprKind::Binary {
            op: BinOp::Mul,
            lhs,
            rhs,
        } => match (&lhs.kind, &rhs.kind) {
            (ExprKind::Num(k), _) => epigraph_atom(rhs).map(|(f, a)| (*k, f, a)),
            (_, ExprKind::Num(k)) => epigraph_atom(lhs).map(|(f, a)| (*k, f, a)),
            _ => None,
        },
        ExprKind::Binary {
            op: BinOp::Div,
            lhs,
            rhs,
        } => match &rhs.kind {
            ExprKind::Num(k) if *k != 0.0 => epigraph_atom(lhs).map(|(f, a)| (1.0 / k, f, a)),
            _ => None,
        },
        _ => None,
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct TConstraint {
    pub label: Option<String>,
    pub kind: TConstraintKind,
    pub strict: bool,
    pub lhs: TExpr,
    pub rhs: TExpr,
    pub span: Span,
    /// The user's text of the constraint.
    pub text: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TObjective {
    pub sense: ast::Sense,
    /// The affine part.
    pub expr: TExpr,
    /// Terms `coef * f(M)` of epigraph atoms (`maximize logdet(X)`).
    pub atoms: Vec<TAtomTerm>,
    pub span: Span,
    pub text: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TOutput {
    pub name: String,
    pub expr: TExpr,
    pub span: Span,
    pub text: String,
}

/// A checked specification, not yet bound to data.
#[derive(Clone, Debug)]
pub struct Elaborated {
    pub file: SourceFile,
    pub free_dims: Vec<FreeDim>,
    pub data: Vec<DataInfo>,
    pub params: Vec<ParamInfo>,
    pub vars: Vec<VarInfo>,
    pub constraints: Vec<TConstraint>,
    pub objective: Option<TObjective>,
    pub outputs: Vec<TOutput>,
    /// `maximize alpha by bisection in [lo, hi]`: the program is a
    /// feasibility problem at each fixed value of the param.
    pub bisection: Option<TBisection>,
}

/// A quasi-convex objective: a `param` optimised by bisection.
#[derive(Clone, Debug, PartialEq)]
pub struct TBisection {
    /// The param's name.
    pub param: String,
    pub sense: ast::Sense,
    pub lo: f64,
    pub hi: f64,
    pub span: Span,
    pub text: String,
}

impl Elaborated {
    pub fn free_names(&self) -> Vec<String> {
        self.free_dims.iter().map(|d| d.name.clone()).collect()
    }

    /// Data to be bound at run time, with their declared shapes.
    pub fn unbound_data(&self) -> Vec<(&str, String)> {
        let names = self.free_names();
        self.data
            .iter()
            .filter(|d| d.value.is_none())
            .map(|d| {
                (
                    d.name.as_str(),
                    d.shape.as_ref().map_or("?".into(), |s| s.display(&names)),
                )
            })
            .collect()
    }

    /// The IR location of a span.
    pub fn ir_span(&self, span: Span) -> ir::Span {
        let (line, col) = self.file.line_col(span.start);
        ir::Span {
            start: span.start,
            end: span.end,
            line,
            col,
        }
    }
}

/// What a name refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sym {
    Dim(usize),
    Data(usize),
    Param(usize),
    Var(usize),
    Uncertain(usize),
    Output(usize),
}

struct DimEntry {
    value: Option<Dim>,
    /// Its definition had an error (already reported).
    failed: bool,
}

/// State of one elaboration.
struct Elaborator<'a> {
    spec: &'a ast::Spec,
    out: Elaborated,
    names: HashMap<String, Sym>,
    decl_spans: HashMap<String, Span>,
    dims: Vec<DimEntry>,
    data_failed: Vec<bool>,
    outputs_spans: Vec<Span>,
    output_values: Vec<Option<TExpr>>,
    diags: Vec<Diagnostic>,
}

/// Parses and elaborates a source file, without the passes (see
/// [`crate::front::front_text`] for the whole front end).
pub fn check_source(file: &SourceFile) -> Result<Elaborated, Vec<Diagnostic>> {
    let spec = crate::syntax::parse(&file.text).map_err(|d| vec![d])?;
    let labels = duplicate_labels(&spec);
    if !labels.is_empty() {
        return Err(labels);
    }
    elaborate(&spec, file)
}

/// Constraint labels used twice in the user's spec. (Checked before the
/// passes, which give derived constraints the label of their source.)
pub fn duplicate_labels(spec: &ast::Spec) -> Vec<Diagnostic> {
    let mut seen: HashMap<&str, Span> = HashMap::new();
    let mut out = Vec::new();
    for item in &spec.items {
        let Item::SubjectTo(s) = item else { continue };
        for l in s.constraints.iter().filter_map(|c| c.label.as_ref()) {
            match seen.get(l.name.as_str()) {
                Some(first) => out.push(
                    Diagnostic::new(
                        format!("the label `{}` is used twice", l.name),
                        l.span,
                        "used again",
                    )
                    .with_label(*first, "first used here"),
                ),
                None => {
                    seen.insert(&l.name, l.span);
                }
            }
        }
    }
    out
}

/// Elaborates a parsed spec; `file` is its source (for origins and messages).
pub fn elaborate(spec: &ast::Spec, file: &SourceFile) -> Result<Elaborated, Vec<Diagnostic>> {
    let mut e = Elaborator {
        spec,
        out: Elaborated {
            file: file.clone(),
            free_dims: Vec::new(),
            data: Vec::new(),
            params: Vec::new(),
            vars: Vec::new(),
            constraints: Vec::new(),
            objective: None,
            outputs: Vec::new(),
            bisection: None,
        },
        names: HashMap::new(),
        decl_spans: HashMap::new(),
        dims: Vec::new(),
        data_failed: Vec::new(),
        outputs_spans: Vec::new(),
        output_values: Vec::new(),
        diags: Vec::new(),
    };
    e.declare_names();
    e.dims_and_shapes();
    e.data_values();
    e.constraints_and_objective();
    e.outputs();
    if e.diags.is_empty() {
        Ok(e.out)
    } else {
        e.diags.sort_by_key(|d| d.primary.span.start);
        Err(e.diags)
    }
}

impl Elaborator<'_> {
    fn free_names(&self) -> Vec<String> {
        self.out.free_names()
    }

    /// The source text of a span without its `#` comments (a span can end
    /// with the trivia that follows its last token, a trailing comment
    /// included; the language has no `#` inside an expression).
    fn text(&self, span: Span) -> String {
        let src = self.out.file.text.get(span.range()).unwrap_or("");
        let lines: Vec<&str> = src
            .lines()
            .map(|l| l.split('#').next().unwrap_or("").trim_end())
            .collect();
        lines.join("\n").trim().to_string()
    }

    /// Registers a name, reporting a clash with an earlier declaration.
    fn declare(&mut self, id: &ast::Ident, sym: Sym) -> bool {
        if shapes::FUNCTIONS.contains(&id.name.as_str()) {
            self.diags.push(
                Diagnostic::new(
                    format!(
                        "`{}` is a built-in function and cannot be declared",
                        id.name
                    ),
                    id.span,
                    "reserved name",
                )
                .with_note(format!("reserved: {}", shapes::FUNCTIONS.join(", "))),
            );
            return false;
        }
        if let Some(first) = self.decl_spans.get(&id.name) {
            self.diags.push(
                Diagnostic::new(
                    format!("`{}` is declared twice", id.name),
                    id.span,
                    "declared again",
                )
                .with_label(*first, "first declared here"),
            );
            return false;
        }
        self.decl_spans.insert(id.name.clone(), id.span);
        self.names.insert(id.name.clone(), sym);
        true
    }

    /// First pass: every declared name, then implicit free dims.
    fn declare_names(&mut self) {
        let spec = self.spec;
        let mut uncertain = 0;
        for item in &spec.items {
            match item {
                Item::Dim(d) => {
                    let j = self.dims.len();
                    self.dims.push(DimEntry {
                        value: None,
                        failed: false,
                    });
                    self.declare(&d.name, Sym::Dim(j));
                }
                Item::Data(d) => {
                    let i = self.out.data.len();
                    self.out.data.push(DataInfo {
                        name: d.name.name.clone(),
                        span: d.name.span,
                        shape: None,
                        value: None,
                        must_be_symmetric: Vec::new(),
                    });
                    self.data_failed.push(false);
                    self.declare(&d.name, Sym::Data(i));
                }
                Item::Param(p) => {
                    let i = self.out.params.len();
                    self.out.params.push(ParamInfo {
                        name: p.name.name.clone(),
                        value: p.value,
                        span: p.name.span,
                    });
                    self.declare(&p.name, Sym::Param(i));
                }
                Item::Var(v) => {
                    for n in &v.names {
                        let i = self.out.vars.len();
                        self.out.vars.push(VarInfo {
                            name: n.name.clone(),
                            span: n.span,
                            class: VarClass::Scalar,
                            shape: Shape::scalar(),
                        });
                        self.declare(n, Sym::Var(i));
                    }
                }
                Item::Uncertain(u) => {
                    self.declare(&u.name, Sym::Uncertain(uncertain));
                    uncertain += 1;
                    self.diags.push(
                        Diagnostic::new(
                            "`uncertain` declarations are not supported yet",
                            u.span,
                            "not supported yet: needs the robust passes",
                        )
                        .with_note("the robust passes (Young / Petersen elimination of `for all`) are not implemented yet"),
                    );
                }
                Item::Output(o) => {
                    let i = self.outputs_spans.len();
                    self.outputs_spans.push(o.name.span);
                    self.declare(&o.name, Sym::Output(i));
                }
                Item::SubjectTo(_) | Item::Objective(_) => {}
            }
        }
        // Names in data shapes declared nowhere become free dims.
        for item in &spec.items {
            if let Item::Data(ast::DataDecl { shape: Some(s), .. }) = item {
                for d in [&s.rows, &s.cols] {
                    if let DimExprKind::Name(n) = &d.kind {
                        if !self.names.contains_key(n) {
                            let k = self.out.free_dims.len();
                            self.out.free_dims.push(FreeDim {
                                name: n.clone(),
                                span: d.span,
                                implicit: true,
                            });
                            let j = self.dims.len();
                            self.dims.push(DimEntry {
                                value: Some(Dim::sym(DimSym::Free(k))),
                                failed: false,
                            });
                            self.names.insert(n.clone(), Sym::Dim(j));
                            self.decl_spans.insert(n.clone(), d.span);
                        }
                    }
                }
            }
        }
    }

    /// Evaluates a dim expression; `None` after an error.
    fn dim(&mut self, d: &DimExpr) -> Option<Dim> {
        match &d.kind {
            DimExprKind::Lit(v) => match i64::try_from(*v) {
                Ok(v) => Some(Dim::lit(v)),
                Err(_) => {
                    self.diags
                        .push(Diagnostic::new("dimension too large", d.span, "too large"));
                    None
                }
            },
            DimExprKind::Name(n) => match self.names.get(n).copied() {
                Some(Sym::Dim(j)) => match &self.dims[j].value {
                    Some(v) => Some(v.clone()),
                    None if self.dims[j].failed => None,
                    None => {
                        let decl = self.decl_spans.get(n).copied().unwrap_or_default();
                        self.diags.push(
                            Diagnostic::new(
                                format!("dim `{n}` is defined in terms of itself"),
                                d.span,
                                "circular definition",
                            )
                            .with_label(decl, "defined here"),
                        );
                        None
                    }
                },
                Some(_) => {
                    let decl = self.decl_spans.get(n).copied().unwrap_or_default();
                    self.diags.push(
                        Diagnostic::new(
                            format!("`{n}` is not a dimension"),
                            d.span,
                            "expected a dim",
                        )
                        .with_label(decl, "declared here")
                        .with_note("expected: an integer or a `dim` name"),
                    );
                    None
                }
                None => {
                    self.diags.push(
                        Diagnostic::new(format!("unknown dimension `{n}`"), d.span, "not declared")
                            .with_note(format!("declare it with `dim {n} = VALUE`, or `dim {n}` to take it from the data")),
                    );
                    None
                }
            },
            DimExprKind::Add(a, b) | DimExprKind::Sub(a, b) | DimExprKind::Mul(a, b) => {
                let (x, y) = (self.dim(a), self.dim(b));
                let (x, y) = (x?, y?);
                match &d.kind {
                    DimExprKind::Add(..) => Some(x.add(&y)),
                    DimExprKind::Sub(..) => Some(x.sub(&y)),
                    _ => {
                        let m = x.mul(&y);
                        if m.is_none() {
                            self.diags.push(
                                Diagnostic::new(
                                    "product of two free dims",
                                    d.span,
                                    "not an affine size",
                                )
                                .with_note("expected: at least one factor a constant"),
                            );
                        }
                        m
                    }
                }
            }
        }
    }

    fn shape(&mut self, s: &ast::ShapeExpr) -> Option<Shape> {
        let r = self.dim(&s.rows);
        let c = self.dim(&s.cols);
        Some(Shape::new(r?, c?))
    }

    /// Whether every dim `d` mentions has been evaluated (or failed).
    fn dim_ready(&self, d: &DimExpr) -> bool {
        match &d.kind {
            DimExprKind::Lit(_) => true,
            DimExprKind::Name(n) => match self.names.get(n) {
                Some(Sym::Dim(j)) => self.dims[*j].value.is_some() || self.dims[*j].failed,
                _ => true,
            },
            DimExprKind::Add(a, b) | DimExprKind::Sub(a, b) | DimExprKind::Mul(a, b) => {
                self.dim_ready(a) && self.dim_ready(b)
            }
        }
    }

    /// Evaluates `dim NAME [= VALUE]` (the `j`-th dim declaration).
    fn define_dim(&mut self, j: usize, d: &ast::DimDecl) {
        let value = match &d.value {
            Some(v) => self.dim(v),
            None => {
                let k = self.out.free_dims.len();
                self.out.free_dims.push(FreeDim {
                    name: d.name.name.clone(),
                    span: d.name.span,
                    implicit: false,
                });
                Some(Dim::sym(DimSym::Free(k)))
            }
        };
        if let Some(v) = &value {
            if v.as_const().is_some_and(|c| c < 0) {
                self.diags.push(
                    Diagnostic::new(
                        format!("dim `{}` is negative", d.name.name),
                        d.span,
                        format!("evaluates to {}", v.constant),
                    )
                    .with_note("expected: a size >= 0"),
                );
            }
        }
        // Only entries of explicit dims: implicit ones come after them.
        if let Some(e) = self.dims.get_mut(j) {
            e.failed = value.is_none();
            e.value = value;
        }
    }

    /// Dims (in dependency order), then data shapes and variable shapes.
    fn dims_and_shapes(&mut self) {
        let spec = self.spec;
        let (mut data_index, mut var_index) = (0, 0);
        // Explicit dims, in dependency order (a dim may use one defined later);
        // what is left when no more can be evaluated is a cycle, reported by
        // `dim`.
        let mut pending: Vec<(usize, &ast::DimDecl)> = spec
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Dim(d) => Some(d),
                _ => None,
            })
            .enumerate()
            .collect();
        loop {
            let (ready, rest): (Vec<_>, Vec<_>) = pending
                .into_iter()
                .partition(|(_, d)| d.value.as_ref().is_none_or(|v| self.dim_ready(v)));
            let progress = !ready.is_empty();
            for (j, d) in ready {
                self.define_dim(j, d);
            }
            pending = rest;
            if !progress || pending.is_empty() {
                break;
            }
        }
        for (j, d) in pending {
            self.define_dim(j, d);
        }
        for item in &spec.items {
            match item {
                Item::Data(d) => {
                    let i = data_index;
                    data_index += 1;
                    if let Some(s) = &d.shape {
                        match self.shape(s) {
                            Some(sh) => self.out.data[i].shape = Some(sh),
                            None => self.data_failed[i] = true,
                        }
                    } else if d.value.is_none() {
                        self.data_failed[i] = true;
                        self.diags.push(
                            Diagnostic::new(
                                format!("data `{}` has neither a shape nor a value", d.name.name),
                                d.span,
                                "cannot be bound",
                            )
                            .with_note(format!(
                                "expected: `data {0} : ROWS x COLS` (bound at run time) or `data {0} = VALUE`",
                                d.name.name
                            )),
                        );
                    }
                }
                Item::Var(v) => {
                    let class = match &v.ty {
                        ast::VarType::Scalar => Some(VarClass::Scalar),
                        ast::VarType::Sym(n) => self.dim(n).map(VarClass::Sym),
                        ast::VarType::Diag(n) => self.dim(n).map(VarClass::Diag),
                        ast::VarType::Mat(m, n) => {
                            let (a, b) = (self.dim(m), self.dim(n));
                            a.zip(b).map(|(a, b)| VarClass::Mat(a, b))
                        }
                    };
                    for _ in &v.names {
                        let i = var_index;
                        var_index += 1;
                        if let Some(c) = &class {
                            let shape = match c {
                                VarClass::Scalar => Shape::scalar(),
                                VarClass::Sym(n) | VarClass::Diag(n) => {
                                    Shape::new(n.clone(), n.clone())
                                }
                                VarClass::Mat(m, n) => Shape::new(m.clone(), n.clone()),
                            };
                            self.out.vars[i].class = c.clone();
                            self.out.vars[i].shape = shape;
                        }
                    }
                }
                _ => {}
            }
        }
    }

    /// Inline data values, in source order.
    fn data_values(&mut self) {
        let spec = self.spec;
        let mut data_index = 0;
        for item in &spec.items {
            let Item::Data(d) = item else { continue };
            let i = data_index;
            data_index += 1;
            let Some(value) = &d.value else { continue };
            let mut ctx = Ctx::default();
            let Some(mut t) = self.expr(&mut ctx, value, Mode::Constant) else {
                self.data_failed[i] = true;
                continue;
            };
            if let Some(declared) = self.out.data[i].shape.clone() {
                let decl_expr = TExpr {
                    kind: TKind::Zeros,
                    shape: declared,
                    span: d.shape.as_ref().map_or(d.name.span, |s| s.span),
                    has_var: false,
                    affine: true,
                };
                self.same_shape(
                    &mut ctx,
                    &decl_expr,
                    &t,
                    format!(
                        "the value of `{}` does not have its declared shape",
                        d.name.name
                    ),
                    value.span,
                    "the declared shape",
                );
            }
            if self.finish(&mut ctx, &mut t) {
                self.out.data[i].shape = Some(t.shape.clone());
                self.out.data[i].value = Some(t);
            } else {
                self.data_failed[i] = true;
            }
        }
    }

    fn constraints_and_objective(&mut self) {
        let spec = self.spec;
        for item in &spec.items {
            match item {
                Item::SubjectTo(s) => {
                    for c in &s.constraints {
                        self.constraint(c);
                    }
                }
                Item::Objective(o) => self.objective(o),
                _ => {}
            }
        }
    }

    fn objective(&mut self, o: &ast::Objective) {
        let earlier = self.out.objective.as_ref().map(|t| t.span).or(self
            .out
            .bisection
            .as_ref()
            .map(|b| b.span));
        if let Some(first) = earlier {
            self.diags.push(
                Diagnostic::new("more than one objective", o.span, "second objective")
                    .with_label(first, "first objective"),
            );
            return;
        }
        if let Some(b) = &o.bisection {
            self.bisection(o, b);
            return;
        }
        let mut terms = Vec::new();
        crate::passes::algebra::signed_terms(&o.expr, false, &mut terms);
        let mut atoms = Vec::new();
        let mut rest: Option<ast::Expr> = None;
        let mut failed = false;
        for (minus, e) in terms {
            let Some((k, f, arg)) = atom_term(e) else {
                let e = e.clone();
                rest = Some(match rest {
                    None if minus => {
                        ast::Expr::new(ast::ExprKind::Neg(Box::new(e.clone())), e.span)
                    }
                    None => e,
                    Some(r) => {
                        let span = r.span.to(e.span);
                        ast::Expr::new(
                            ast::ExprKind::Binary {
                                op: if minus {
                                    ast::BinOp::Sub
                                } else {
                                    ast::BinOp::Add
                                },
                                lhs: Box::new(r),
                                rhs: Box::new(e),
                            },
                            span,
                        )
                    }
                });
                continue;
            };
            let coef = if minus { -k } else { k };
            if coef == 0.0 {
                continue;
            }
            let convex = atom_is_convex(f);
            let ok = match o.sense {
                ast::Sense::Minimize => convex == (coef > 0.0),
                ast::Sense::Maximize => convex != (coef > 0.0),
            };
            if !ok {
                let (kind, good) = if convex {
                    (
                        "convex",
                        format!("`minimize {0}(M)` (or `maximize -{0}(M)`)", f.name()),
                    )
                } else {
                    (
                        "concave",
                        format!("`maximize {0}(M)` (or `minimize -{0}(M)`)", f.name()),
                    )
                };
                let sense = match o.sense {
                    ast::Sense::Minimize => "minimize",
                    ast::Sense::Maximize => "maximize",
                };
                self.diags.push(
                    Diagnostic::new(
                        format!("`{sense}` of this `{}` term is not a convex program", f.name()),
                        e.span,
                        format!("`{}` is {kind}", f.name()),
                    )
                    .with_note(format!("supported: {good}, a positive multiple, plus affine terms"))
                    .with_note(if convex {
                        "maximizing a convex function (or minimizing a concave one) is not a convex problem".to_string()
                    } else {
                        "minimizing a concave function (or maximizing a convex one) is not a convex problem".to_string()
                    }),
                );
                failed = true;
                continue;
            }
            let mut ctx = Ctx::default();
            let Some(mut a) = self.expr(&mut ctx, arg, Mode::Affine) else {
                failed = true;
                continue;
            };
            self.atom_argument(&mut ctx, f, &a);
            if !self.finish(&mut ctx, &mut a) || !self.atom_symmetric(f, &a) {
                failed = true;
                continue;
            }
            atoms.push(TAtomTerm {
                func: f,
                coef,
                arg: a,
                span: e.span,
            });
        }
        if failed {
            return;
        }
        let mut ctx = Ctx::default();
        let t = match &rest {
            Some(r) => self.expr(&mut ctx, r, Mode::Affine),
            None => Some(TExpr {
                kind: TKind::Num(0.0),
                shape: Shape::scalar(),
                span: o.expr.span,
                has_var: false,
                affine: true,
            }),
        };
        let Some(mut t) = t else {
            return;
        };
        self.scalar(&mut ctx, &t, "an objective");
        if self.finish(&mut ctx, &mut t) {
            self.out.objective = Some(TObjective {
                sense: o.sense,
                expr: t,
                atoms,
                span: o.span,
                text: self.text(o.span),
            });
        }
    }

    /// `maximize alpha by bisection in [lo, hi]`: `alpha` must be a `param`.
    fn bisection(&mut self, o: &ast::Objective, b: &ast::Bisection) {
        let ast::ExprKind::Name(name) = &o.expr.kind else {
            self.diags.push(
                Diagnostic::new(
                    "a bisection runs over one `param`",
                    o.expr.span,
                    "not a name",
                )
                .with_note("declare `param alpha = 0`, use `alpha` in the constraints, and write `maximize alpha by bisection in [LO, HI]`"),
            );
            return;
        };
        if !matches!(self.names.get(name), Some(Sym::Param(_))) {
            let mut d = Diagnostic::new(
                format!("`{name}` is not a `param`: a bisection runs over a param"),
                o.expr.span,
                "not a param",
            )
            .with_note(format!(
                "declare `param {name} = 0`; each step of the bisection fixes its value and solves a feasibility problem"
            ));
            if let Some(s) = self.decl_spans.get(name) {
                d = d.with_label(*s, "declared here");
            }
            self.diags.push(d);
            return;
        }
        if b.lo >= b.hi {
            self.diags.push(
                Diagnostic::new(
                    "empty bisection bracket",
                    b.span,
                    "the lower end must be below the upper end",
                )
                .with_note(format!(
                    "expected: [LO, HI] with LO < HI\nfound: [{}, {}]",
                    crate::syntax::print::number(b.lo),
                    crate::syntax::print::number(b.hi)
                )),
            );
            return;
        }
        self.out.bisection = Some(TBisection {
            param: name.clone(),
            sense: o.sense,
            lo: b.lo,
            hi: b.hi,
            span: o.span,
            text: self.text(o.span),
        });
    }

    /// The shape rules of an atom's argument: `logdet` square, `log` 1 x 1.
    fn atom_argument(&mut self, ctx: &mut Ctx, f: ir::OutFn, a: &TExpr) {
        match f {
            ir::OutFn::LogDet => self.square(ctx, a, "`logdet`"),
            ir::OutFn::Log => self.scalar(ctx, a, "the argument of `log`"),
            _ => {}
        }
    }

    /// `f` with the program's names so far and its square data, for the
    /// symmetry proofs (data are taken as possibly asymmetric: bind checks
    /// the matrices themselves).
    fn with_symmetry_names<R>(&self, f: impl FnOnce(&symmetry::Names, &BTreeSet<usize>) -> R) -> R {
        let data_names: Vec<String> = self.out.data.iter().map(|d| d.name.clone()).collect();
        let params: Vec<String> = self.out.params.iter().map(|p| p.name.clone()).collect();
        let vars: Vec<String> = self.out.vars.iter().map(|v| v.name.clone()).collect();
        let var_symmetric: Vec<bool> = self
            .out
            .vars
            .iter()
            .map(|v| !matches!(v.class, VarClass::Mat(..)))
            .collect();
        let names = symmetry::Names {
            data: &data_names,
            params: &params,
            vars: &vars,
            var_symmetric: &var_symmetric,
            uncertain: &[],
        };
        let square_data: BTreeSet<usize> = self
            .out
            .data
            .iter()
            .enumerate()
            .filter(|(_, d)| d.shape.as_ref().is_some_and(|s| s.rows == s.cols))
            .map(|(i, _)| i)
            .collect();
        f(&names, &square_data)
    }

    /// `logdet(M)` needs a provably symmetric M (reported here otherwise).
    fn atom_symmetric(&mut self, f: ir::OutFn, a: &TExpr) -> bool {
        if f != ir::OutFn::LogDet {
            return true;
        }
        if self.with_symmetry_names(|n, sq| symmetry::prove(a, n, sq).is_ok()) {
            return true;
        }
        self.diags.push(
            Diagnostic::new(
                "cannot prove that the argument of `logdet` is symmetric",
                a.span,
                "`logdet` needs a symmetric matrix",
            )
            .with_note("symmetric matrices are never symmetrised silently; write He(M) for M + M'"),
        );
        false
    }

    /// `normfro(M) <= s`, `norm2(M) <= s`, `log(x) >= s`, `logdet(M) >= s`
    /// (either side): false when the relation holds no such atom.
    fn atom_constraint(&mut self, c: &ast::Constraint) -> bool {
        let r = &c.relation;
        let flip = |op: RelOp| match op {
            RelOp::Le => RelOp::Ge,
            RelOp::Ge => RelOp::Le,
            RelOp::Lt => RelOp::Gt,
            RelOp::Gt => RelOp::Lt,
            RelOp::ElemLe => RelOp::ElemGe,
            RelOp::ElemGe => RelOp::ElemLe,
            o => o,
        };
        let (f, arg, other, op) = match (epigraph_atom(&r.lhs), epigraph_atom(&r.rhs)) {
            (Some((f, a)), _) => (f, a, &r.rhs, r.op),
            (None, Some((f, a))) => (f, a, &r.lhs, flip(r.op)),
            _ => return false,
        };
        let convex = atom_is_convex(f);
        let ok = match op {
            RelOp::Le | RelOp::ElemLe => convex,
            RelOp::Ge | RelOp::ElemGe => !convex,
            _ => false,
        };
        if !ok {
            let good = if convex {
                format!("`{}(M) <= s` (convex: bounded above)", f.name())
            } else {
                format!("`{}(M) >= s` (concave: bounded below)", f.name())
            };
            self.diags.push(
                Diagnostic::new(
                    format!("`{}` on this side of `{}` is not a convex constraint", f.name(), r.op.as_str()),
                    r.span,
                    format!("`{}` is {}", f.name(), if convex { "convex" } else { "concave" }),
                )
                .with_note(format!("supported: {good}, s an affine scalar; `==`, `<` and `>` are not supported with atoms")),
            );
            return true;
        }
        let mut ctx = Ctx::default();
        let a = self.expr(&mut ctx, arg, Mode::Affine);
        let s = self.expr(&mut ctx, other, Mode::Affine);
        let (Some(mut a), Some(mut s)) = (a, s) else {
            return true;
        };
        self.scalar(&mut ctx, &s, &format!("the bound of `{}`", f.name()));
        self.atom_argument(&mut ctx, f, &a);
        let ok = self.finish(&mut ctx, &mut a) && self.finish(&mut ctx, &mut s);
        if !ok || !self.atom_symmetric(f, &a) {
            return true;
        }
        self.out.constraints.push(TConstraint {
            label: c.label.as_ref().map(|l| l.name.clone()),
            kind: TConstraintKind::Atom(f),
            strict: false,
            lhs: a,
            rhs: s,
            span: c.span,
            text: self.text(c.span),
        });
        true
    }

    fn constraint(&mut self, c: &ast::Constraint) {
        if let Some(first) = c.for_all.first() {
            let last = c.for_all.last().map_or(first.span, |l| l.span);
            self.diags.push(
                Diagnostic::new("`for all` is not supported yet", first.span.to(last), "not supported yet: needs the robust passes")
                    .with_note("the robust passes (Young / Petersen elimination of `for all`) are not implemented yet"),
            );
            return;
        }
        if self.atom_constraint(c) {
            return;
        }
        let r = &c.relation;
        let mut ctx = Ctx::default();
        let lhs = self.expr(&mut ctx, &r.lhs, Mode::Affine);
        let rhs = self.expr(&mut ctx, &r.rhs, Mode::Affine);
        let (Some(mut lhs), Some(mut rhs)) = (lhs, rhs) else {
            return;
        };
        let op = r.op.as_str();
        let (kind, strict) = match r.op {
            RelOp::Eq => (TConstraintKind::Eq, false),
            RelOp::Le => (TConstraintKind::PsdLe, false),
            RelOp::Lt => (TConstraintKind::PsdLe, true),
            RelOp::Ge => (TConstraintKind::PsdGe, false),
            RelOp::Gt => (TConstraintKind::PsdGe, true),
            RelOp::ElemLe => (TConstraintKind::ElemLe, false),
            RelOp::ElemGe => (TConstraintKind::ElemGe, false),
        };
        let psd = matches!(kind, TConstraintKind::PsdLe | TConstraintKind::PsdGe);
        let elementwise = matches!(kind, TConstraintKind::ElemLe | TConstraintKind::ElemGe);
        let (sl, sr) = (
            self.resolved(&ctx, &lhs.shape),
            self.resolved(&ctx, &rhs.shape),
        );
        if elementwise && sl.is_scalar() != sr.is_scalar() && !sl.has_holes() && !sr.has_holes() {
            // Repeat the 1 x 1 side over the other side's shape.
            if sl.is_scalar() {
                lhs = broadcast(lhs, rhs.shape.clone());
            } else {
                rhs = broadcast(rhs, lhs.shape.clone());
            }
        } else {
            self.same_shape(
                &mut ctx,
                &lhs,
                &rhs,
                format!("the two sides of `{op}` have different shapes"),
                r.op_span,
                &format!("both sides of `{op}` of the same shape"),
            );
        }
        if psd {
            self.square(
                &mut ctx,
                &lhs,
                &format!("the semidefinite constraint `{op}`"),
            );
        }
        let ok_l = self.finish(&mut ctx, &mut lhs);
        let ok_r = ok_l && self.finish(&mut ctx, &mut rhs);
        if !(ok_l && ok_r) {
            return;
        }
        let index = self.out.constraints.len();
        if psd {
            let diff = TExpr {
                shape: lhs.shape.clone(),
                span: r.span,
                has_var: lhs.has_var || rhs.has_var,
                affine: true,
                kind: TKind::Sub(Box::new(lhs.clone()), Box::new(rhs.clone())),
            };
            match self.with_symmetry_names(|n, sq| symmetry::prove(&diff, n, sq)) {
                Ok(assumed) => {
                    for i in assumed {
                        self.out.data[i].must_be_symmetric.push(index);
                    }
                }
                Err(a) => {
                    let mut d = Diagnostic::new(
                        format!("cannot prove that the sides of `{op}` are symmetric"),
                        r.span,
                        "a semidefinite constraint needs a symmetric matrix",
                    );
                    // A block matrix: name the offending pair of blocks in
                    // the user's text (not the expansion).
                    let found = self
                        .with_symmetry_names(|n, sq| {
                            symmetry::block_asymmetry(&lhs, n, sq)
                                .or_else(|| symmetry::block_asymmetry(&rhs, n, sq))
                        })
                        .filter(|(_, _, a, b)| {
                            a.span.end > a.span.start && b.span.end > b.span.start
                        });
                    if let Some((i, j, bij, bji)) = found {
                        let one_line =
                            |t: String| t.split_whitespace().collect::<Vec<_>>().join(" ");
                        let (tij, tji) =
                            (one_line(self.text(bij.span)), one_line(self.text(bji.span)));
                        let (i, j) = (i + 1, j + 1);
                        d = if i == j {
                            d.with_label(bij.span, format!("block ({i}, {i}) is not symmetric"))
                                .with_note(format!(
                                    "block ({i}, {i}) `{tij}` is on the diagonal and must be symmetric"
                                ))
                        } else {
                            d.with_label(bij.span, format!("block ({i}, {j})"))
                                .with_label(bji.span, format!("block ({j}, {i})"))
                                .with_note(format!(
                                    "expected: block ({j}, {i}) the transpose of block ({i}, {j}) `{tij}`"
                                ))
                                .with_note(format!("found: block ({j}, {i}) `{tji}`"))
                        };
                        d = d.with_note("symmetric matrices are never symmetrised silently; write He(M) for M + M'");
                        self.diags.push(d);
                        return;
                    }
                    d = d
                    .with_note(format!(
                        "expected: the transpose `{}` of the term `{}` with the same coefficient {}",
                        a.transpose,
                        a.term,
                        crate::syntax::print::number(a.coef)
                    ))
                    .with_note(format!(
                        "found: coefficient {} for `{}` in lhs - rhs = {}",
                        crate::syntax::print::number(a.transpose_coef),
                        a.transpose,
                        a.expansion
                    ))
                    .with_note("symmetric matrices are never symmetrised silently; write He(M) for M + M'");
                    if matches!(a.transpose_coef, 0.0) && a.term == a.transpose {
                        d = d.with_note("the expression contains a non-square or unknown factor");
                    }
                    self.diags.push(d);
                    return;
                }
            }
        }
        self.out.constraints.push(TConstraint {
            label: c.label.as_ref().map(|l| l.name.clone()),
            kind,
            strict,
            lhs,
            rhs,
            span: c.span,
            text: self.text(c.span),
        });
    }

    fn outputs(&mut self) {
        let spec = self.spec;
        for item in &spec.items {
            let Item::Output(o) = item else { continue };
            let mut ctx = Ctx::default();
            let t = self
                .expr(&mut ctx, &o.expr, Mode::Output)
                .and_then(|mut t| self.finish(&mut ctx, &mut t).then_some(t));
            if let Some(t) = &t {
                self.out.outputs.push(TOutput {
                    name: o.name.name.clone(),
                    expr: t.clone(),
                    span: o.span,
                    text: self.text(o.span),
                });
            }
            self.output_values.push(t);
        }
    }
}

fn broadcast(t: TExpr, shape: Shape) -> TExpr {
    TExpr {
        span: t.span,
        has_var: t.has_var,
        affine: t.affine,
        shape,
        kind: TKind::Broadcast(Box::new(t)),
    }
}

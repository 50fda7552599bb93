//! The spanned abstract syntax tree of a `.lmi` specification.
//!
//! Every node carries the byte range it came from. Spans never take part in
//! equality: two trees are equal when they say the same thing, wherever it was
//! written (so `parse(print(spec)) == spec`).

pub use crate::diagnostics::Span;

/// A name as written, with its place.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// A whole specification: its statements in source order.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Spec {
    pub items: Vec<Item>,
}

// One spec holds few items, built once: boxing the large `uncertain`
// declaration would change every pass for no gain.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    Dim(DimDecl),
    Data(DataDecl),
    Param(ParamDecl),
    Var(VarDecl),
    Uncertain(UncertainDecl),
    SubjectTo(SubjectTo),
    Objective(Objective),
    Output(OutputDecl),
}

/// `dim n = 3` (constant) or `dim T` (free, fixed by bound data).
#[derive(Clone, Debug, PartialEq)]
pub struct DimDecl {
    pub name: Ident,
    pub value: Option<DimExpr>,
    pub span: Span,
}

/// Integer arithmetic on dimensions.
#[derive(Clone, Debug, PartialEq)]
pub struct DimExpr {
    pub kind: DimExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum DimExprKind {
    Lit(u64),
    Name(String),
    Add(Box<DimExpr>, Box<DimExpr>),
    Sub(Box<DimExpr>, Box<DimExpr>),
    Mul(Box<DimExpr>, Box<DimExpr>),
}

/// `rows x cols`.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeExpr {
    pub rows: DimExpr,
    pub cols: DimExpr,
    pub span: Span,
}

/// `data NAME [: r x c] [= EXPR]`: without a value it is bound at run time.
#[derive(Clone, Debug, PartialEq)]
pub struct DataDecl {
    pub name: Ident,
    pub shape: Option<ShapeExpr>,
    pub value: Option<Expr>,
    pub span: Span,
}

/// `param NAME = VALUE`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamDecl {
    pub name: Ident,
    pub value: f64,
    pub span: Span,
}

/// `var A, B : TYPE`.
#[derive(Clone, Debug, PartialEq)]
pub struct VarDecl {
    pub names: Vec<Ident>,
    pub ty: VarType,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Scalar,
    Sym(DimExpr),
    Diag(DimExpr),
    Mat(DimExpr, DimExpr),
}

/// `uncertain R [: p x q] [= EXPR | in co(V1, ..., Vk)] [where RELATION]`
/// (for the robust passes).
#[derive(Clone, Debug, PartialEq)]
pub struct UncertainDecl {
    pub name: Ident,
    pub shape: Option<ShapeExpr>,
    pub def: Option<Expr>,
    pub bound: Option<Relation>,
    /// `in co(V1, ..., Vk)`: a polytope given by its vertices (empty: none).
    pub vertices: Vec<Expr>,
    pub span: Span,
}

/// `subject to` and its constraints.
#[derive(Clone, Debug, PartialEq)]
pub struct SubjectTo {
    pub constraints: Vec<Constraint>,
    pub span: Span,
}

/// `[label:] LHS REL RHS [for all R, ...]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    pub label: Option<Ident>,
    pub relation: Relation,
    pub for_all: Vec<Ident>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Relation {
    pub lhs: Expr,
    pub op: RelOp,
    pub op_span: Span,
    pub rhs: Expr,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RelOp {
    /// `==`
    Eq,
    /// `<=` semidefinite: rhs - lhs is positive semidefinite.
    Le,
    /// `>=` semidefinite.
    Ge,
    /// `<` semidefinite with a margin.
    Lt,
    /// `>` semidefinite with a margin.
    Gt,
    /// `.<=` elementwise.
    ElemLe,
    /// `.>=` elementwise.
    ElemGe,
}

impl RelOp {
    pub fn as_str(self) -> &'static str {
        match self {
            RelOp::Eq => "==",
            RelOp::Le => "<=",
            RelOp::Ge => ">=",
            RelOp::Lt => "<",
            RelOp::Gt => ">",
            RelOp::ElemLe => ".<=",
            RelOp::ElemGe => ".>=",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sense {
    Minimize,
    Maximize,
}

/// `minimize EXPR` / `maximize EXPR` [`by bisection in [LO, HI]`].
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    pub sense: Sense,
    pub expr: Expr,
    /// A quasi-convex objective: `EXPR` is a `param`, optimised by a
    /// bisection of feasibility solves over this bracket.
    pub bisection: Option<Bisection>,
    pub span: Span,
}

/// `by bisection in [lo, hi]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Bisection {
    pub lo: f64,
    pub hi: f64,
    pub span: Span,
}

/// `output NAME = EXPR`, evaluated from the solution.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputDecl {
    pub name: Ident,
    pub expr: Expr,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// A non-negative number (a minus sign is [`ExprKind::Neg`]).
    Num(f64),
    /// A name: data, param, variable, dim or uncertain.
    Name(String),
    /// `I`, the identity whose size comes from context.
    Identity,
    /// `[1 0; 0 1]`: a matrix of numbers, row by row.
    Literal(Vec<Vec<f64>>),
    /// `[A, B; C, D]`: a block matrix, row by row.
    Block(Vec<Vec<Expr>>),
    /// `f(args)`: `He`, `trace`, `eye`, `zeros`, `inv`, ...
    Call {
        func: Ident,
        args: Vec<Expr>,
    },
    Neg(Box<Expr>),
    /// `M'`
    Transpose(Box<Expr>),
    /// `M[rows, cols]`: 1-based, ranges inclusive (`X[1:3, 2]`, `X[:, 1]`).
    Index {
        base: Box<Expr>,
        rows: IndexRange,
        cols: IndexRange,
    },
    Binary {
        op: BinOp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
    },
}

/// One side of an index `M[rows, cols]`, 1-based and inclusive.
#[derive(Clone, Debug, PartialEq)]
pub enum IndexRange {
    /// `:`, every row (or column).
    All,
    /// `i`: one row.
    One(DimExpr),
    /// `lo:hi`, rows `lo` to `hi` inclusive.
    Span(DimExpr, DimExpr),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
}

impl BinOp {
    pub fn as_str(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
        }
    }
}

impl Expr {
    pub fn new(kind: ExprKind, span: Span) -> Self {
        Expr { kind, span }
    }
}

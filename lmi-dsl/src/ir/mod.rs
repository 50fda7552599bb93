//! The intermediate representation: what elaboration produces, passes rewrite, the
//! compiler consumes and the check re-evaluates.
//!
//! # Scalar unknowns
//! A [`Problem`] has `n` scalar unknowns `x in R^n`. Each [`Variable`] owns the
//! contiguous range `x[offset .. offset + kind.len()]`:
//!
//! | kind        | unknowns | entry `(i, j)` of the variable            |
//! |-------------|----------|-------------------------------------------|
//! | `Scalar`    | 1        | `x[offset]`                               |
//! | `Sym(n)`    | n(n+1)/2 | `x[offset + j(j+1)/2 + i]` for `i <= j` (upper triangle by columns), mirrored |
//! | `Mat(m, n)` | m n      | `x[offset + i + j m]` (column-major)      |
//! | `Diag(n)`   | n        | `x[offset + i]` if `i == j`, else 0       |
//!
//! Passes only *append* variables, so a solution of the canonical problem restricted
//! to the first `n` unknowns is a point of the source problem.
//!
//! # Constraints
//! Every [`Constraint`] holds `M(x) = lhs - rhs`, an [`AffineMat`] `M0 + sum x_k M_k`,
//! and a margin `m >= 0`:
//!
//! | kind     | meaning                          | source                 |
//! |----------|----------------------------------|------------------------|
//! | `Eq`     | `M(x) = 0` (every entry)         | `lhs == rhs`           |
//! | `PsdLe`  | `M(x) <= -m I` (semidefinite)    | `lhs <= rhs`, `<` with `m = eps` |
//! | `PsdGe`  | `M(x) >= m I`                    | `lhs >= rhs`, `>`      |
//! | `ElemLe` | `M(x)_ij <= -m` for every entry  | `lhs .<= rhs`          |
//! | `ElemGe` | `M(x)_ij >= m` for every entry   | `lhs .>= rhs`          |
//!
//! A semidefinite constraint's `M` must be square and structurally symmetric
//! ([`AffineMat::check_symmetric`]); [`Problem::validate`] enforces it, it is never
//! symmetrised silently.
//!
//! # Objective and outputs
//! `minimize` / `maximize` an affine scalar ([`LinExpr`]) or pure feasibility.
//! Outputs are [`OutputExpr`] trees evaluated numerically after the solve; they may
//! use `inv()` of a solved matrix.

mod affine;
mod output;

pub use affine::{AffineMat, LinExpr};
pub use output::{kron, OutFn, OutputError, OutputExpr};

use faer::Mat;

/// Errors of IR construction (shape misuse, non-affine products, asymmetry).
/// Span-free: the elaborator attaches the source location.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IrError {
    #[error("shapes do not match for `{op}`: {}x{} vs {}x{}", left.0, left.1, right.0, right.1)]
    ShapeMismatch {
        op: &'static str,
        left: (usize, usize),
        right: (usize, usize),
    },
    #[error("`{op}` needs a square matrix, found {}x{}", shape.0, shape.1)]
    NotSquare {
        op: &'static str,
        shape: (usize, usize),
    },
    #[error("product of two non-constant expressions is not affine")]
    Bilinear,
    #[error("block row {block_row}: {detail}")]
    BlockLayout { block_row: usize, detail: String },
    #[error("matrix is not symmetric: entry ({}, {}) differs from entry ({}, {})", row + 1, col + 1, col + 1, row + 1)]
    NotSymmetric { row: usize, col: usize },
    #[error("constraint {index} ({text}): {source}")]
    InConstraint {
        index: usize,
        text: String,
        #[source]
        source: Box<IrError>,
    },
    #[error("constraint {index} ({text}) uses scalar unknown {unknown} but the problem has only {count}")]
    UnknownOutOfRange {
        index: usize,
        text: String,
        unknown: usize,
        count: usize,
    },
    #[error("cone constraint {index} ({text}) has {len} coordinates (an exponential cone has 3, a second-order cone at least 1)")]
    BadCone {
        index: usize,
        text: String,
        len: usize,
    },
    #[error("constraint {index} ({text}) has margin {margin}, expected a finite value >= 0")]
    BadMargin {
        index: usize,
        text: String,
        margin: f64,
    },
}

/// A location in the source text (byte offsets plus 1-based line and column of `start`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Span {
    pub start: usize,
    pub end: usize,
    pub line: usize,
    pub col: usize,
}

/// Where an IR item came from: the user's text, and the pass if a pass made it.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Origin {
    /// Source location; `None` for items with no source (e.g. read from SDPA).
    pub span: Option<Span>,
    /// The user's text of the item (e.g. the constraint's line), for reports.
    pub text: String,
    /// Name of the pass that derived this item, `None` if written by the user.
    pub pass: Option<String>,
}

impl Origin {
    /// An origin with text only.
    pub fn text(text: impl Into<String>) -> Self {
        Origin {
            span: None,
            text: text.into(),
            pass: None,
        }
    }
}

/// Shape class of a decision variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum VarKind {
    Scalar,
    Sym(usize),
    Mat(usize, usize),
    Diag(usize),
}

impl VarKind {
    /// Number of scalar unknowns.
    pub fn len(self) -> usize {
        match self {
            VarKind::Scalar => 1,
            VarKind::Sym(n) => n * (n + 1) / 2,
            VarKind::Mat(m, n) => m * n,
            VarKind::Diag(n) => n,
        }
    }

    /// True when the kind has no unknowns (a 0-sized variable).
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }

    /// Matrix shape `(rows, cols)`.
    pub fn shape(self) -> (usize, usize) {
        match self {
            VarKind::Scalar => (1, 1),
            VarKind::Sym(n) | VarKind::Diag(n) => (n, n),
            VarKind::Mat(m, n) => (m, n),
        }
    }

    /// Local index (`0..len()`) of the unknown behind entry `(i, j)`; `None` for an
    /// entry that is structurally zero (off-diagonal of `Diag`).
    pub fn local_index(self, i: usize, j: usize) -> Option<usize> {
        match self {
            VarKind::Scalar => Some(0),
            VarKind::Sym(_) => {
                let (r, c) = (i.min(j), i.max(j));
                Some(c * (c + 1) / 2 + r)
            }
            VarKind::Mat(m, _) => Some(i + j * m),
            VarKind::Diag(_) => (i == j).then_some(i),
        }
    }

    /// Entry `(i, j)` (a representative one: upper triangle for `Sym`) of unknown `local`.
    pub fn entry_of(self, local: usize) -> (usize, usize) {
        match self {
            VarKind::Scalar => (0, 0),
            VarKind::Sym(_) => {
                let mut c = 0;
                while (c + 1) * (c + 2) / 2 <= local {
                    c += 1;
                }
                (local - c * (c + 1) / 2, c)
            }
            VarKind::Mat(m, _) => (local % m.max(1), local / m.max(1)),
            VarKind::Diag(_) => (local, local),
        }
    }
}

/// Index of a variable in [`Problem::variables`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub struct VarId(pub usize);

/// A decision variable owning `x[offset .. offset + kind.len()]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub kind: VarKind,
    pub offset: usize,
    pub origin: Origin,
}

impl Variable {
    /// The variable as an affine matrix (each entry the unknown behind it).
    pub fn as_affine(&self) -> AffineMat {
        let (r, c) = self.kind.shape();
        let mut m = AffineMat::zeros(r, c);
        for j in 0..c {
            for i in 0..r {
                if let Some(l) = self.kind.local_index(i, j) {
                    m.set(i, j, LinExpr::unknown(self.offset + l, 1.0));
                }
            }
        }
        m
    }

    /// The variable's value read from the solution vector `x`.
    pub fn value(&self, x: &[f64]) -> Mat<f64> {
        let (r, c) = self.kind.shape();
        Mat::from_fn(r, c, |i, j| {
            self.kind
                .local_index(i, j)
                .and_then(|l| x.get(self.offset + l).copied())
                .unwrap_or(0.0)
        })
    }
}

/// Kind of a constraint; see the module doc for the meaning of each.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum ConstraintKind {
    Eq,
    PsdLe,
    PsdGe,
    ElemLe,
    ElemGe,
}

impl ConstraintKind {
    pub fn is_psd(self) -> bool {
        matches!(self, ConstraintKind::PsdLe | ConstraintKind::PsdGe)
    }

    /// Short name used in reports.
    pub fn label(self) -> &'static str {
        match self {
            ConstraintKind::Eq => "==",
            ConstraintKind::PsdLe => "<= (psd)",
            ConstraintKind::PsdGe => ">= (psd)",
            ConstraintKind::ElemLe => ".<=",
            ConstraintKind::ElemGe => ".>=",
        }
    }
}

/// One constraint `M(x) = lhs - rhs` of the given kind with margin `m`.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    pub kind: ConstraintKind,
    pub expr: AffineMat,
    /// Required margin `m >= 0` (`eps` for a strict inequality, else 0; ignored by `Eq`).
    pub margin: f64,
    /// Whether the user wrote a strict inequality (`<`, `>`).
    pub strict: bool,
    pub origin: Origin,
}

/// A cone that is not semidefinite, nonnegative or zero (the epigraphs of
/// `normfro`, `log` and `logdet`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum ConeKind {
    /// `(t, v_1, ..., v_k)` with `||v||_2 <= t`.
    SecondOrder,
    /// `(x, y, z)` in the closure of `{y > 0, y exp(x / y) <= z}` (Clarabel's
    /// convention); `(u, 1, z)` says `u <= log z`.
    Exp,
}

impl ConeKind {
    /// Short name used in reports.
    pub fn label(self) -> &'static str {
        match self {
            ConeKind::SecondOrder => "soc",
            ConeKind::Exp => "exp",
        }
    }
}

/// A constraint `(args_1(x), ..., args_k(x))` in a [`ConeKind`] cone. Kept
/// apart from [`Constraint`] (whose matrix kinds every consumer of the IR
/// knows); compiled after all of them.
#[derive(Clone, Debug, PartialEq)]
pub struct ConeConstraint {
    pub kind: ConeKind,
    pub args: Vec<LinExpr>,
    pub origin: Origin,
}

/// The objective.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum Objective {
    #[default]
    Feasibility,
    Minimize(LinExpr, Origin),
    Maximize(LinExpr, Origin),
}

/// A named expression evaluated after the solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub name: String,
    pub expr: OutputExpr,
    pub origin: Origin,
}

/// Settings that belong to the problem text rather than to the solver.
#[derive(Clone, Debug, PartialEq)]
pub struct ProblemSettings {
    /// Margin used for strict inequalities (`A < B` means `A - B <= -eps I`).
    pub strict_margin: f64,
}

impl Default for ProblemSettings {
    fn default() -> Self {
        ProblemSettings {
            strict_margin: 1e-6,
        }
    }
}

/// A complete problem: variables, constraints, objective, outputs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Problem {
    pub variables: Vec<Variable>,
    pub constraints: Vec<Constraint>,
    pub objective: Objective,
    pub outputs: Vec<Output>,
    pub settings: ProblemSettings,
    /// Second-order and exponential cone constraints (see [`ConeConstraint`]).
    pub cones: Vec<ConeConstraint>,
}

impl Problem {
    pub fn new() -> Self {
        Problem::default()
    }

    /// Number of scalar unknowns `n`.
    pub fn num_unknowns(&self) -> usize {
        self.variables.last().map_or(0, |v| v.offset + v.kind.len())
    }

    /// Declares a variable at the end of the unknown vector and returns its id.
    pub fn add_variable(
        &mut self,
        name: impl Into<String>,
        kind: VarKind,
        origin: Origin,
    ) -> VarId {
        let offset = self.num_unknowns();
        self.variables.push(Variable {
            name: name.into(),
            kind,
            offset,
            origin,
        });
        VarId(self.variables.len() - 1)
    }

    pub fn variable(&self, id: VarId) -> &Variable {
        &self.variables[id.0]
    }

    /// Looks a variable up by name.
    pub fn find_variable(&self, name: &str) -> Option<VarId> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(VarId)
    }

    /// The variable owning scalar unknown `k`, with `k`'s local index in it.
    pub fn owner_of(&self, k: usize) -> Option<(VarId, usize)> {
        let pos = self
            .variables
            .partition_point(|v| v.offset + v.kind.len() <= k);
        let v = self.variables.get(pos)?;
        (k >= v.offset).then(|| (VarId(pos), k - v.offset))
    }

    /// Adds a constraint `lhs - rhs` of `kind`. Does not validate (see [`Self::validate`]).
    pub fn add_constraint(
        &mut self,
        kind: ConstraintKind,
        expr: AffineMat,
        margin: f64,
        origin: Origin,
    ) {
        self.constraints.push(Constraint {
            kind,
            expr,
            margin,
            strict: margin > 0.0,
            origin,
        });
    }

    /// Checks the invariants the compiler relies on: semidefinite constraints square
    /// and symmetric (relative tolerance `1e-12`), margins finite and >= 0, every
    /// unknown index in range. Reports every violation.
    pub fn validate(&self) -> Result<(), Vec<IrError>> {
        let n = self.num_unknowns();
        let mut errs = Vec::new();
        for (index, c) in self.constraints.iter().enumerate() {
            let text = || c.origin.text.clone();
            if c.kind.is_psd() {
                if let Err(e) = c.expr.check_symmetric(1e-12) {
                    errs.push(IrError::InConstraint {
                        index,
                        text: text(),
                        source: Box::new(e),
                    });
                }
            }
            if !(c.margin.is_finite() && c.margin >= 0.0) {
                errs.push(IrError::BadMargin {
                    index,
                    text: text(),
                    margin: c.margin,
                });
            }
            if let Some(k) = c.expr.max_index() {
                if k >= n {
                    errs.push(IrError::UnknownOutOfRange {
                        index,
                        text: text(),
                        unknown: k,
                        count: n,
                    });
                }
            }
        }
        for (index, c) in self.cones.iter().enumerate() {
            let bad_len = match c.kind {
                ConeKind::Exp => c.args.len() != 3,
                ConeKind::SecondOrder => c.args.is_empty(),
            };
            if bad_len {
                errs.push(IrError::BadCone {
                    index,
                    text: c.origin.text.clone(),
                    len: c.args.len(),
                });
            }
            if let Some(k) = c.args.iter().filter_map(LinExpr::max_index).max() {
                if k >= n {
                    errs.push(IrError::UnknownOutOfRange {
                        index: self.constraints.len() + index,
                        text: c.origin.text.clone(),
                        unknown: k,
                        count: n,
                    });
                }
            }
        }
        if errs.is_empty() {
            Ok(())
        } else {
            Err(errs)
        }
    }
}

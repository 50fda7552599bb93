//! Surface syntax: the spanned AST ([`ast`]), the parser ([`parse()`], pest
//! grammar in `src/grammar.pest` plus a Pratt parser for operators) and the
//! pretty-printer ([`print()`], canonical text).
//!
//! # The language
//! One statement per line; `#` comments; a line continues inside brackets and
//! parentheses and after a binary or relational operator.
//!
//! ```text
//! dim n = 3                  # a constant size (integer arithmetic: n + 1, 2 * m)
//! dim T                      # a free size, fixed by the shapes of bound data
//! data A : n x n             # bound at run time (--data A=FILE)
//! data X0 : n x T            # a name declared nowhere (T) is a free dim
//! data E : n x 2 = [1 0; 0 1; 0 0]   # inline: numbers, eye(n), zeros(m, n), ...
//! data DD = 0.1 * eye(2)     # shape taken from the value
//! param omega = 1e-3         # a scalar, overridable with --param omega=VALUE
//! var P : sym(n)             # also diag(n), mat(m, n), scalar; `var a, b : scalar`
//! uncertain R = E * D where D * D' <= DD * DD'   # for the robust passes
//! uncertain A in co(A1, A2, A3)  # a polytope: `... for all A` is written
//!                                # once per vertex (affine in A only)
//!
//! subject to
//!   P == X0 * Y                          # equality
//!   pos: P > 0                           # an optional label
//!   [A' * P + P * A, P * B;              # block matrix; I and 0 take their
//!    B' * P,         -g * I] <= 0        # size from their row and column
//!   He((X1 - R) * Y) + omega * I <= 0 for all R
//!   Y .>= 0                              # elementwise (.<= .>=)
//!
//! minimize trace(P)          # or maximize; no objective: feasibility
//! output K = U0 * Y * inv(P) # evaluated after the solve
//! ```
//!
//! A quasi-convex objective, a `param` that multiplies unknowns (so that the
//! program is an LMI only at a fixed value), is optimised by bisection:
//!
//! ```text
//! param alpha = 0
//! subject to
//!   A' * P + P * A + 2 * alpha * P <= 0
//! maximize alpha by bisection in [0, 10]     # or minimize ... by bisection
//! ```
//! Each step fixes `alpha` and solves the feasibility problem; `lmi solve`
//! reports the final bracket, every step, the certified feasible end and
//! the certified infeasible end ([`crate::bisect`]). A step that is not
//! certified (`almost_*`, a failed check, a solver failure) narrows
//! nothing and ends the bisection, saying so. `by`, `bisection` and `in`
//! are not reserved.
//!
//! A program needs at least one variable and one constraint. A file may
//! start with a UTF-8 byte-order mark.
//!
//! Expressions: numbers (`2`, `1e-3`), names, `I`, matrices of numbers
//! `[1 -2; 3 4]` (entries separated by spaces or commas, rows by `;` or new
//! lines), block matrices `[A, B; C, D]` (entries separated by commas; `[M
//! -N]`, a space before `-` and none after, is an error: MATLAB's block row
//! is written `[M, -N]` here, the difference `[M - N]`),
//! `+ - * /` (divisor a constant scalar), unary `-`, transpose `'`, and the
//! functions `He(M)` (`M + M'`), `trace`, `eye(n)`, `zeros(m, n)`, `inv`,
//! and the eigenvalue atoms `lambda_max(M)`, `lambda_min(M)` of a symmetric
//! M, in the convex places only: `minimize lambda_max(M)`, `maximize
//! lambda_min(M)`, `lambda_max(M) <= s`, `lambda_min(M) >= s` (the atoms
//! pass writes them as `M <= t * I` with a new scalar `t`).
//! Precedence, loosest first: `+ -`, `* /`, unary `-`, `'` and indexing.
//! A `1 x 1` factor of a product is a scalar multiple.
//!
//! Indexing is **1-based** with ranges **inclusive at both ends** (MATLAB's
//! convention, and that of every message: entry `(1, 2)`, block row 1):
//! `X[i, j]` is an entry (`1 x 1`), `X[1:3, 2:4]` a block, `X[:, j]` a
//! column, `X[i, :]` a row; an index is a dimension expression (`X[n, n]`,
//! `X[1:n, n + 1:2 * n]`). Bounds known when the spec is read are checked
//! then, the others when the data fix the sizes; both errors name the
//! index's line and column. A block of a symmetric matrix with equal row and
//! column ranges is symmetric. `X(i, j)` is not indexing (its error says so).
//!
//! Structure: `diag(M)` of a square M is its diagonal as a column; `diag(v)`
//! of a vector (`n x 1` or `1 x n`) the diagonal matrix; `blkdiag(A, B,
//! ...)` the block-diagonal matrix; `kron(A, B)` the Kronecker product, with
//! one factor free of decision variables (so that it stays affine).
//!
//! Atoms with a cone of their own, in their convex places only (the atom is
//! the whole side of a scalar `<=`/`>=`, or a term `c * f(M)` with a number
//! `c` of the objective, with affine terms beside it):
//!
//! | atom | convexity | allowed | compiled as |
//! |------|-----------|---------|-------------|
//! | `logdet(M)`, M symmetric | concave | `maximize logdet(M)`, `minimize -logdet(M)`, `logdet(M) >= s` | `[M, L; L', diag(diag(L))] >= 0`, L lower triangular, and exponential cones `u_i <= log L_ii`, `sum u_i >= s` (exact) |
//! | `log(x)`, x scalar | concave | `maximize log(x)`, `log(x) >= s` | one exponential cone `(s, 1, x)` |
//! | `norm2(M)` (largest singular value) | convex | `minimize norm2(M)`, `norm2(M) <= s` | `[s I, M; M', s I] >= 0` |
//! | `normfro(M)` (Frobenius) | convex | `minimize normfro(M)`, `normfro(M) <= s` | one second-order cone `(s, entries of M)` |
//!
//! The other direction (`minimize logdet(X)`, `maximize normfro(X)`,
//! `logdet(X) <= 1`, an atom inside a larger expression) is an error naming
//! its line and column. The value of the objective is reported with the
//! atom; the check covers every cone with its own residual (second-order:
//! `t - ||v||`; exponential: `z - y exp(x / y)`, and their dual cones).
//!
//! Functions of constants and of outputs (evaluated numerically): `sqrt`,
//! `abs`, `log` (elementwise), `eig` (eigenvalues of a symmetric matrix,
//! ascending, a column), `logdet`, `norm2`, `normfro`, `lambda_max`,
//! `lambda_min`, `diag`, `blkdiag`, `kron` and indexing: `output e =
//! eig(P)`, `output s = sqrt(abs(x))`; `P >= sqrt(2) * I` is a constant.
//!
//! When one shape error makes the enclosing operations wrong too (`A' * P +
//! P * A` with a 3 x 3 `A` and a 2 x 2 `P`), only the root cause is reported,
//! with the number of errors it explains.
//!
//! Relations: `==`; `<= >= < >` in the semidefinite order between square,
//! provably symmetric sides (`<` and `>` with a stated margin `eps`);
//! `.<= .>=` elementwise (a `1 x 1` side is repeated; for a `diag(n)`
//! variable against a `1 x 1` side, `D .>= 0.1`, only the diagonal entries
//! are constrained, not the structural zeros). A variable that appears in
//! no constraint and no objective gets a warning, and so does a certified
//! solution that meets a strict constraint only by its margin or has
//! entries beyond 1e6 times the largest coefficient. `>>`, `<<` and `X(i, j)`
//! are not the syntax; their errors say what is.

pub mod ast;
pub mod parse;
pub mod print;

pub use ast::Spec;
pub use parse::{parse, parse_expr};
pub use print::print;

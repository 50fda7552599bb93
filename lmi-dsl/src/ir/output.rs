//! Output expressions: evaluated numerically from a solution, after the solve.
//!
//! Unlike constraints they need not be affine: `K = U0 * Y * inv(P)` is a product
//! of solved matrices and an inverse.

use faer::Mat;

use super::AffineMat;

/// An expression tree over affine leaves, evaluated at a solution point.
#[derive(Clone, Debug, PartialEq)]
pub enum OutputExpr {
    /// Any affine matrix (constants, variables, affine combinations).
    Affine(AffineMat),
    Add(Box<OutputExpr>, Box<OutputExpr>),
    Sub(Box<OutputExpr>, Box<OutputExpr>),
    Neg(Box<OutputExpr>),
    /// Matrix product; a `1 x 1` factor acts as a scalar multiple.
    Mul(Box<OutputExpr>, Box<OutputExpr>),
    Transpose(Box<OutputExpr>),
    /// Inverse of a square, numerically non-singular matrix.
    Inv(Box<OutputExpr>),
    /// `He(M) = M + M'`.
    He(Box<OutputExpr>),
    /// A function of a solved matrix (`sqrt`, `abs`, `eig`, `logdet`, ...).
    Func(OutFn, Box<OutputExpr>),
    /// `M[r0..r1, c0..c1]` (0-based, half-open here; the surface syntax is
    /// 1-based and inclusive).
    Slice {
        arg: Box<OutputExpr>,
        rows: (usize, usize),
        cols: (usize, usize),
    },
    /// `diag(M)` of a square M: its diagonal as a column.
    DiagOf(Box<OutputExpr>),
    /// `diag(v)` of a vector: the diagonal matrix.
    DiagMat(Box<OutputExpr>),
    /// `blkdiag(A, B, ...)`.
    Blkdiag(Vec<OutputExpr>),
    /// `kron(A, B)`.
    Kron(Box<OutputExpr>, Box<OutputExpr>),
}

/// The functions of outputs and constants (evaluated numerically).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutFn {
    /// Elementwise square root (of entries `>= 0`).
    Sqrt,
    /// Elementwise absolute value.
    Abs,
    /// Elementwise natural logarithm (of entries `> 0`).
    Log,
    /// Eigenvalues of a symmetric matrix, ascending, as a column.
    Eig,
    /// `log det M` of a symmetric positive definite M.
    LogDet,
    /// Largest singular value.
    Norm2,
    /// Frobenius norm.
    NormFro,
    /// Largest eigenvalue of a symmetric matrix.
    LambdaMax,
    /// Smallest eigenvalue of a symmetric matrix.
    LambdaMin,
}

impl OutFn {
    /// The function's name in the surface syntax.
    pub fn name(self) -> &'static str {
        match self {
            OutFn::Sqrt => "sqrt",
            OutFn::Abs => "abs",
            OutFn::Log => "log",
            OutFn::Eig => "eig",
            OutFn::LogDet => "logdet",
            OutFn::Norm2 => "norm2",
            OutFn::NormFro => "normfro",
            OutFn::LambdaMax => "lambda_max",
            OutFn::LambdaMin => "lambda_min",
        }
    }

    /// The function of a surface name.
    pub fn of_name(name: &str) -> Option<OutFn> {
        Some(match name {
            "sqrt" => OutFn::Sqrt,
            "abs" => OutFn::Abs,
            "log" => OutFn::Log,
            "eig" => OutFn::Eig,
            "logdet" => OutFn::LogDet,
            "norm2" => OutFn::Norm2,
            "normfro" => OutFn::NormFro,
            "lambda_max" => OutFn::LambdaMax,
            "lambda_min" => OutFn::LambdaMin,
            _ => return None,
        })
    }

    /// Whether the argument must be square.
    pub fn needs_square(self) -> bool {
        matches!(
            self,
            OutFn::Eig | OutFn::LogDet | OutFn::LambdaMax | OutFn::LambdaMin
        )
    }

    /// Whether the result has the argument's shape (elementwise functions).
    pub fn elementwise(self) -> bool {
        matches!(self, OutFn::Sqrt | OutFn::Abs | OutFn::Log)
    }

    /// Applies the function to a value.
    pub fn apply(self, a: &Mat<f64>) -> Result<Mat<f64>, OutputError> {
        let (r, c) = shape(a);
        let domain = |what: &'static str| OutputError::Domain {
            func: self.name(),
            what,
        };
        if self.needs_square() && r != c {
            return Err(OutputError::NotSquare {
                op: self.name(),
                shape: (r, c),
            });
        }
        let eig = || -> Result<Vec<f64>, OutputError> {
            if (0..c).any(|j| {
                (0..r).any(|i| (a[(i, j)] - a[(j, i)]).abs() > 1e-9 * (1.0 + a[(i, j)].abs()))
            }) {
                return Err(domain("a symmetric matrix"));
            }
            if (0..c).any(|j| (0..r).any(|i| !a[(i, j)].is_finite())) {
                return Err(domain("finite entries"));
            }
            if r == 0 {
                return Ok(Vec::new());
            }
            let s = Mat::from_fn(r, c, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
            s.self_adjoint_eigenvalues(faer::Side::Lower)
                .map_err(|_| domain("an eigenvalue decomposition that converges"))
        };
        let scalar = |v: f64| Mat::from_fn(1, 1, |_, _| v);
        Ok(match self {
            OutFn::Sqrt | OutFn::Abs | OutFn::Log => {
                let mut out = Mat::zeros(r, c);
                for j in 0..c {
                    for i in 0..r {
                        let v = a[(i, j)];
                        out[(i, j)] = match self {
                            OutFn::Abs => v.abs(),
                            OutFn::Sqrt if v >= 0.0 => v.sqrt(),
                            OutFn::Sqrt => return Err(domain("entries >= 0")),
                            _ if v > 0.0 => v.ln(),
                            _ => return Err(domain("entries > 0")),
                        };
                    }
                }
                out
            }
            OutFn::Eig => {
                let e = eig()?;
                Mat::from_fn(e.len(), 1, |i, _| e[i])
            }
            OutFn::LambdaMax => scalar(eig()?.last().copied().unwrap_or(f64::NEG_INFINITY)),
            OutFn::LambdaMin => scalar(eig()?.first().copied().unwrap_or(f64::INFINITY)),
            OutFn::LogDet => {
                let e = eig()?;
                if e.iter().any(|&v| v <= 0.0) {
                    return Err(domain("a positive definite matrix"));
                }
                scalar(e.iter().map(|v| v.ln()).sum())
            }
            OutFn::NormFro => {
                let mut s = 0.0;
                for j in 0..c {
                    for i in 0..r {
                        s += a[(i, j)] * a[(i, j)];
                    }
                }
                scalar(s.sqrt())
            }
            OutFn::Norm2 => {
                if r == 0 || c == 0 {
                    scalar(0.0)
                } else {
                    if (0..c).any(|j| (0..r).any(|i| !a[(i, j)].is_finite())) {
                        return Err(domain("finite entries"));
                    }
                    let s = a
                        .singular_values()
                        .map_err(|_| domain("a matrix whose SVD converges"))?;
                    scalar(s.iter().copied().fold(0.0, f64::max))
                }
            }
        })
    }
}

/// Failure to evaluate an output.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OutputError {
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
    #[error("inv() of a numerically singular matrix (reciprocal condition number {rcond:.3e})")]
    Singular { rcond: f64 },
    #[error("`{func}` needs {what}")]
    Domain {
        func: &'static str,
        what: &'static str,
    },
    #[error("index out of range: {what}")]
    Index { what: String },
}

/// Reciprocal condition numbers below this make `inv()` fail.
pub const INV_RCOND_MIN: f64 = 1e-14;

fn shape(m: &Mat<f64>) -> (usize, usize) {
    (m.nrows(), m.ncols())
}

impl OutputExpr {
    /// Value at the solution point `x`.
    pub fn eval(&self, x: &[f64]) -> Result<Mat<f64>, OutputError> {
        Ok(match self {
            OutputExpr::Affine(a) => a.eval(x),
            OutputExpr::Add(a, b) | OutputExpr::Sub(a, b) => {
                let (a, b) = (a.eval(x)?, b.eval(x)?);
                let sub = matches!(self, OutputExpr::Sub(..));
                if shape(&a) != shape(&b) {
                    return Err(OutputError::ShapeMismatch {
                        op: if sub { "-" } else { "+" },
                        left: shape(&a),
                        right: shape(&b),
                    });
                }
                if sub {
                    &a - &b
                } else {
                    &a + &b
                }
            }
            OutputExpr::Neg(a) => -a.eval(x)?,
            OutputExpr::Mul(a, b) => {
                let (a, b) = (a.eval(x)?, b.eval(x)?);
                if shape(&a) == (1, 1) {
                    let s = a[(0, 0)];
                    Mat::from_fn(b.nrows(), b.ncols(), |i, j| s * b[(i, j)])
                } else if shape(&b) == (1, 1) {
                    let s = b[(0, 0)];
                    Mat::from_fn(a.nrows(), a.ncols(), |i, j| s * a[(i, j)])
                } else if a.ncols() != b.nrows() {
                    return Err(OutputError::ShapeMismatch {
                        op: "*",
                        left: shape(&a),
                        right: shape(&b),
                    });
                } else {
                    &a * &b
                }
            }
            OutputExpr::Transpose(a) => a.eval(x)?.transpose().to_owned(),
            OutputExpr::He(a) => {
                let a = a.eval(x)?;
                if a.nrows() != a.ncols() {
                    return Err(OutputError::NotSquare {
                        op: "He",
                        shape: shape(&a),
                    });
                }
                &a + a.transpose()
            }
            OutputExpr::Inv(a) => inverse(&a.eval(x)?)?,
            OutputExpr::Func(f, a) => f.apply(&a.eval(x)?)?,
            OutputExpr::Slice { arg, rows, cols } => {
                let a = arg.eval(x)?;
                if rows.1 > a.nrows() || cols.1 > a.ncols() || rows.0 > rows.1 || cols.0 > cols.1 {
                    return Err(OutputError::Index {
                        what: format!(
                            "rows {}..{} and columns {}..{} of a {}x{} matrix",
                            rows.0 + 1,
                            rows.1,
                            cols.0 + 1,
                            cols.1,
                            a.nrows(),
                            a.ncols()
                        ),
                    });
                }
                Mat::from_fn(rows.1 - rows.0, cols.1 - cols.0, |i, j| {
                    a[(rows.0 + i, cols.0 + j)]
                })
            }
            OutputExpr::DiagOf(a) => {
                let a = a.eval(x)?;
                if a.nrows() != a.ncols() {
                    return Err(OutputError::NotSquare {
                        op: "diag",
                        shape: shape(&a),
                    });
                }
                Mat::from_fn(a.nrows(), 1, |i, _| a[(i, i)])
            }
            OutputExpr::DiagMat(a) => {
                let a = a.eval(x)?;
                let v: Vec<f64> = if a.ncols() == 1 {
                    (0..a.nrows()).map(|i| a[(i, 0)]).collect()
                } else {
                    (0..a.ncols()).map(|j| a[(0, j)]).collect()
                };
                Mat::from_fn(v.len(), v.len(), |i, j| if i == j { v[i] } else { 0.0 })
            }
            OutputExpr::Blkdiag(parts) => {
                let vals = parts
                    .iter()
                    .map(|p| p.eval(x))
                    .collect::<Result<Vec<_>, _>>()?;
                let (r, c) = vals
                    .iter()
                    .fold((0, 0), |(r, c), m| (r + m.nrows(), c + m.ncols()));
                let mut out = Mat::zeros(r, c);
                let (mut r0, mut c0) = (0, 0);
                for m in &vals {
                    for j in 0..m.ncols() {
                        for i in 0..m.nrows() {
                            out[(r0 + i, c0 + j)] = m[(i, j)];
                        }
                    }
                    r0 += m.nrows();
                    c0 += m.ncols();
                }
                out
            }
            OutputExpr::Kron(a, b) => kron(&a.eval(x)?, &b.eval(x)?),
        })
    }
}

/// The Kronecker product `A (x) B`.
pub fn kron(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    let (rb, cb) = shape(b);
    Mat::from_fn(a.nrows() * rb, a.ncols() * cb, |i, j| {
        a[(i / rb, j / cb)] * b[(i % rb, j % cb)]
    })
}

/// Inverse through the SVD, refusing matrices with `sigma_min / sigma_max < INV_RCOND_MIN`.
pub fn inverse(a: &Mat<f64>) -> Result<Mat<f64>, OutputError> {
    let n = a.nrows();
    if n != a.ncols() {
        return Err(OutputError::NotSquare {
            op: "inv",
            shape: shape(a),
        });
    }
    if n == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    if (0..n).any(|j| (0..n).any(|i| !a[(i, j)].is_finite())) {
        return Err(OutputError::Singular { rcond: f64::NAN });
    }
    let svd = a
        .svd()
        .map_err(|_| OutputError::Singular { rcond: f64::NAN })?;
    let s = svd.S().column_vector();
    let (smax, smin) = (0..n).fold((0.0f64, f64::INFINITY), |(hi, lo), i| {
        let v = s[i].abs();
        (hi.max(v), lo.min(v))
    });
    let rcond = if smax > 0.0 { smin / smax } else { 0.0 };
    if rcond < INV_RCOND_MIN {
        return Err(OutputError::Singular { rcond });
    }
    // A^{-1} = V diag(1/s) U'
    let u = svd.U();
    let v = svd.V();
    Ok(Mat::from_fn(n, n, |i, j| {
        (0..n).map(|k| v[(i, k)] * u[(j, k)] / s[k]).sum()
    }))
}

//! The data-only test of the remainder bound; its dense linear algebra
//! (products, symmetric eigenvalues, an orthonormal basis of a row space) is
//! faer's, the decompositions through [`crate::num`].
//!
//! With W0 = [X0; U0] ((n+m) x T) and Pi = I - Q Q' the projector onto the
//! orthogonal complement of W0's row space (Q: orthonormal basis of the row
//! space, T x rank), W0 Pi = 0, so for ANY A, B the remainder
//! R = X1 - A X0 - B U0 satisfies R Pi = X1 Pi and, as Pi is a projector,
//!
//! ```text
//! L := X1 Pi X1' = R Pi R' <= R R'.
//! ```
//!
//! L is computable from the data alone. If the assumed bound R R' <= DR DR'
//! holds, then L <= DR DR'; so an eigenvalue of DR DR' - L below -tol proves
//! the assumption false ("falsified by the data"). The smallest s with
//! L <= s^2 DR DR' (a generalised eigenvalue on range(DR)) gives the smallest
//! multiple s DR of the chosen structure that the data do not falsify; it is
//! infinite when L has a component outside range(DR) (e.g. a nonzero
//! remainder in the delta row, which the structured DR = E DD excludes).
//!
//! Units: DR is in the units of X1 (A/s, A/s, rad/s for the default states),
//! so its meaning changes with the units of the data.

use crate::data::experiment::DesignData;
use crate::data::Matrix;
use crate::num::Dense;
use faer::{Mat, MatRef};
use serde::Serialize;

/// Relative rank tolerance of W0: singular values of the row-equilibrated W0
/// (each row scaled to unit norm) below `RANK_RTOL * sigma_max` count as zero.
pub const RANK_RTOL: f64 = 1e-9;
/// Tolerance of the eigenvalue tests relative to lambda_max(L):
/// `tol = EIG_RTOL * lambda_max(L) + ASSUMED_RTOL * lambda_max(DR DR')
/// + (64 eps ||X1||_F)^2`, the last term the rounding of X1 Pi itself.
pub const EIG_RTOL: f64 = 1e-9;
/// Rounding allowance relative to lambda_max(DR DR') (see [`EIG_RTOL`]).
pub const ASSUMED_RTOL: f64 = 1e-12;

/// Inconsistent inputs to the test.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RemainderError {
    /// Matrix sizes do not fit together.
    #[error("remainder test: {0}")]
    Shape(String),
    /// An eigenvalue or singular value problem did not converge.
    #[error("remainder test: {0}")]
    Numerics(#[from] crate::num::NoConvergence),
    /// A non-finite entry.
    #[error("remainder test: {name} has a non-finite entry at ({row}, {col})")]
    NotFinite {
        /// Which matrix.
        name: &'static str,
        /// Row.
        row: usize,
        /// Column.
        col: usize,
    },
}

/// Whether the data contradict the assumed bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// L <= DR DR' (within tolerance): the data do not contradict the bound.
    Consistent,
    /// DR DR' - L has an eigenvalue below -tol: the bound is false.
    FalsifiedByTheData,
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Verdict::Consistent => "consistent",
            Verdict::FalsifiedByTheData => "falsified by the data",
        })
    }
}

/// The smallest s with L <= s^2 DR DR'.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Scaling {
    /// s is finite: s DR is the smallest multiple the data do not falsify.
    Finite {
        /// The factor s.
        s: f64,
    },
    /// No s works: L has a component outside range(DR).
    Infinite {
        /// lambda_max of L restricted to the orthogonal complement of range(DR).
        outside: f64,
    },
}

impl std::fmt::Display for Scaling {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Scaling::Finite { s } => write!(f, "{s:.6e}"),
            Scaling::Infinite { outside } => write!(
                f,
                "infinite (the data have a remainder component outside range(DR): {outside:.3e})"
            ),
        }
    }
}

/// Result of the data-only remainder test. Its serialisation is the
/// `remainder` object of `der design --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RemainderTest {
    /// lambda_max(X1 Pi X1'), a lower bound on lambda_max(R R').
    pub lower_bound: f64,
    /// lambda_max(DR DR'), the assumed bound.
    pub assumed: f64,
    /// lambda_min(DR DR' - L): negative beyond -tol means falsified.
    #[serde(skip)]
    pub margin: f64,
    /// The tolerance of the verdict.
    #[serde(skip)]
    pub tolerance: f64,
    /// consistent / falsified by the data (in JSON as the words printed).
    #[serde(serialize_with = "serialize_display")]
    pub verdict: Verdict,
    /// Smallest s with L <= s^2 DR DR' (in JSON as `smallest_scaling`, a
    /// number or null, and `smallest_scaling_reason`).
    #[serde(flatten, serialize_with = "serialize_scaling")]
    pub smallest_scaling: Scaling,
    /// Rank of W0 = [X0; U0] at [`RANK_RTOL`].
    #[serde(skip)]
    pub rank_w0: usize,
    /// T - rank: the dimension of the space the test looks at (0: no
    /// information, L = 0).
    #[serde(skip)]
    pub complement_dim: usize,
    /// Number of samples T.
    #[serde(skip)]
    pub samples: usize,
    /// lambda_max(R R') with R = X1 - A X0 - B U0 for the analytic A, B
    /// (simulation only).
    #[serde(rename = "true_lambda_max")]
    pub true_remainder: Option<f64>,
    /// lambda_min(DR DR' - R R') for that true R (simulation only):
    /// negative means the true remainder is outside the assumed set, which
    /// the data alone cannot always detect.
    pub true_bound_margin: Option<f64>,
}

fn serialize_display<S: serde::Serializer>(
    v: &impl std::fmt::Display,
    s: S,
) -> Result<S::Ok, S::Error> {
    s.collect_str(v)
}

/// The factor (null when infinite) and, when infinite, why.
fn serialize_scaling<S: serde::Serializer>(v: &Scaling, s: S) -> Result<S::Ok, S::Error> {
    #[derive(Serialize)]
    struct Json {
        smallest_scaling: Option<f64>,
        smallest_scaling_reason: Option<String>,
    }
    let json = match *v {
        Scaling::Finite { s } => Json {
            smallest_scaling: Some(s),
            smallest_scaling_reason: None,
        },
        Scaling::Infinite { outside } => Json {
            smallest_scaling: None,
            smallest_scaling_reason: Some(format!(
                "no scaling of DR works: the data have a remainder component outside range(DR) \
                 (lambda_max {outside:.3e})"
            )),
        },
    };
    json.serialize(s)
}

impl RemainderTest {
    /// Sets the true remainder's figures (simulation only).
    pub fn set_true_remainder(
        &mut self,
        r: impl Dense,
        dr: impl Dense,
    ) -> Result<(), RemainderError> {
        let (rr, m) = (gram(r), gram(dr));
        self.true_remainder = Some(lambda_max(&rr)?);
        self.true_bound_margin = sym_eigen(m - rr)?.0.first().copied();
        Ok(())
    }

    /// The true remainder is known and lies outside the assumed set (beyond
    /// the test's tolerance).
    pub fn true_remainder_outside(&self) -> bool {
        self.true_bound_margin.is_some_and(|m| m < -self.tolerance)
    }

    /// Human-readable lines.
    pub fn describe(&self) -> String {
        let mut s = format!(
            "remainder lower bound lambda_max(X1 Pi X1') = {:.6e} (rank W0 = {}, T = {}, complement dim {})\n\
             assumed lambda_max(DR DR') = {:.6e}\n\
             remainder bound: {} (lambda_min(DR DR' - L) = {:.3e}, tol {:.1e})\n\
             smallest scaling s with L <= s^2 DR DR': {}\n",
            self.lower_bound,
            self.rank_w0,
            self.samples,
            self.complement_dim,
            self.assumed,
            self.verdict,
            self.margin,
            self.tolerance,
            self.smallest_scaling
        );
        if let Some(t) = self.true_remainder {
            s.push_str(&format!(
                "true lambda_max(R R') (analytic A, B) = {t:.6e}\n"
            ));
        }
        if let Some(m) = self.true_bound_margin {
            s.push_str(&format!(
                "true R R' <= DR DR' (analytic A, B): {} (lambda_min(DR DR' - R R') = {m:.3e})\n",
                if m < -self.tolerance {
                    "NO, the true remainder is outside the assumed set"
                } else {
                    "yes"
                }
            ));
        }
        if self.complement_dim == 0 {
            s.push_str("note: T <= rank(W0), the data carry no information on the remainder\n");
        }
        s
    }
}

/// What a design may claim, from the solver's answer and the data-only
/// remainder test: a K whose assumed bound the data falsify is not a
/// certified stabiliser, whatever the LMI solver says.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Certification {
    /// The LMI is certified and the data do not contradict its bound.
    Certified,
    /// The LMI is certified, but for a bound the data prove false.
    CertifiedForAFalsifiedBound,
    /// The solver did not certify the LMI.
    NotCertified,
}

impl std::fmt::Display for Certification {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Certification::Certified => {
                "certified (the data do not contradict the assumed remainder bound)"
            }
            Certification::CertifiedForAFalsifiedBound => {
                "NOT certified: the LMI holds, but the data prove its remainder bound false, \
                 so the stability guarantee does not apply"
            }
            Certification::NotCertified => "not certified (the LMI solver did not certify)",
        })
    }
}

/// Combine the solver's certificate with the remainder verdict.
pub fn certification(solver_certified: bool, test: &RemainderTest) -> Certification {
    match (solver_certified, test.verdict) {
        (false, _) => Certification::NotCertified,
        (true, Verdict::Consistent) => Certification::Certified,
        (true, Verdict::FalsifiedByTheData) => Certification::CertifiedForAFalsifiedBound,
    }
}

/// Eigen-decomposition of a symmetric matrix: (eigenvalues ascending,
/// eigenvectors as the columns, in the same order); see
/// [`crate::num::sym_eig`].
pub fn sym_eigen(a: impl Dense) -> Result<(Vec<f64>, Mat<f64>), RemainderError> {
    Ok(crate::num::sym_eig(a)?)
}

/// Largest eigenvalue of a symmetric matrix.
pub fn lambda_max(a: impl Dense) -> Result<f64, RemainderError> {
    Ok(sym_eigen(a)?.0.last().copied().unwrap_or(0.0))
}

/// M M' (faer's product).
pub fn gram(m: impl Dense) -> Mat<f64> {
    let m = m.as_mat_ref();
    m * m.transpose()
}

/// An orthonormal basis (the columns of a T x rank matrix) of the row
/// space of `w` (p x T); see [`crate::num::row_basis`]. Returns (basis, rank).
pub fn row_space_basis(w: impl Dense, rtol: f64) -> Result<(Mat<f64>, usize), RemainderError> {
    let q = crate::num::row_basis(w, rtol)?;
    let rank = q.ncols();
    Ok((q, rank))
}

fn check_finite(name: &'static str, m: MatRef<'_, f64>) -> Result<(), RemainderError> {
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            if !m[(i, j)].is_finite() {
                return Err(RemainderError::NotFinite {
                    name,
                    row: i,
                    col: j,
                });
            }
        }
    }
    Ok(())
}

/// L = X1 Pi X1' (n x n) and the rank of W0 = [X0; U0].
pub fn projected_gram(
    x1: impl Dense,
    x0: impl Dense,
    u0: impl Dense,
) -> Result<(Mat<f64>, usize), RemainderError> {
    let (x1, x0, u0) = (x1.as_mat_ref(), x0.as_mat_ref(), u0.as_mat_ref());
    let t = x1.ncols();
    if x0.ncols() != t || u0.ncols() != t {
        return Err(RemainderError::Shape(format!(
            "X1, X0, U0 need the same number of samples (columns): {}, {}, {}",
            x1.ncols(),
            x0.ncols(),
            u0.ncols()
        )));
    }
    if x0.nrows() != x1.nrows() {
        return Err(RemainderError::Shape(format!(
            "X1 has {} rows but X0 has {}",
            x1.nrows(),
            x0.nrows()
        )));
    }
    check_finite("X1", x1)?;
    check_finite("X0", x0)?;
    check_finite("U0", u0)?;
    let n = x0.nrows();
    let w0 = Mat::from_fn(n + u0.nrows(), t, |i, j| {
        if i < n {
            x0[(i, j)]
        } else {
            u0[(i - n, j)]
        }
    });
    let (q, rank) = row_space_basis(&w0, RANK_RTOL)?;
    if rank >= t {
        // Pi = 0: the data say nothing about the remainder.
        return Ok((Mat::zeros(x1.nrows(), x1.nrows()), rank));
    }
    // Z = X1 Pi = X1 - (X1 Q) Q', computed directly so that L = Z Z' is
    // positive semidefinite by construction (no cancellation in a difference
    // of Gram matrices).
    let z = x1 - (x1 * &q) * q.transpose();
    Ok((gram(&z), rank))
}

/// The data-only test of the assumed bound R R' <= DR DR' (`dr` is n x q;
/// for the structured case pass DR = E DD).
pub fn remainder_test(
    x1: impl Dense,
    x0: impl Dense,
    u0: impl Dense,
    dr: impl Dense,
) -> Result<RemainderTest, RemainderError> {
    let (x1, dr) = (x1.as_mat_ref(), dr.as_mat_ref());
    let n = x1.nrows();
    if dr.nrows() != n {
        return Err(RemainderError::Shape(format!(
            "DR has {} rows but the state has {n}",
            dr.nrows()
        )));
    }
    check_finite("DR", dr)?;
    let (l, rank) = projected_gram(x1, x0, u0)?;
    let m = gram(dr);
    let lower_bound = lambda_max(&l)?.max(0.0);
    let assumed = lambda_max(&m)?.max(0.0);
    let rounding = (64.0 * f64::EPSILON * x1.norm_l2()).powi(2);
    let tolerance =
        (EIG_RTOL * lower_bound + ASSUMED_RTOL * assumed + rounding).max(f64::MIN_POSITIVE);
    let margin = sym_eigen(&m - &l)?.0.first().copied().unwrap_or(0.0);
    let verdict = if margin < -tolerance {
        Verdict::FalsifiedByTheData
    } else {
        Verdict::Consistent
    };
    let smallest_scaling = scaling(l.as_ref(), m.as_ref(), lower_bound, rounding)?;
    Ok(RemainderTest {
        lower_bound,
        assumed,
        margin,
        tolerance,
        verdict,
        smallest_scaling,
        rank_w0: rank,
        complement_dim: x1.ncols().saturating_sub(rank),
        samples: x1.ncols(),
        true_remainder: None,
        true_bound_margin: None,
    })
}

/// Smallest s with L <= s^2 M, M = DR DR' (PSD, possibly singular): with
/// M = U diag(mu) U' and U_r the eigenvectors with mu > 0, s^2 =
/// lambda_max(D^-1/2 U_r' L U_r D^-1/2) when L vanishes outside range(U_r),
/// else infinite.
fn scaling(
    l: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    l_max: f64,
    rounding: f64,
) -> Result<Scaling, RemainderError> {
    let n = m.nrows();
    let (mu, u) = sym_eigen(m)?;
    let mu_max = mu.last().copied().unwrap_or(0.0);
    let range: Vec<usize> = (0..n)
        .filter(|&k| mu[k] > 1e-12 * mu_max && mu[k] > 0.0)
        .collect();
    // L restricted to the complement of range(M): P L P, P = I - U_r U_r'.
    let u_r = Mat::from_fn(n, range.len(), |i, c| u[(i, range[c])]);
    let p = Mat::<f64>::identity(n, n) - &u_r * u_r.transpose();
    let outside = lambda_max(&p * l * &p)?;
    if outside > EIG_RTOL * l_max + rounding && outside > 0.0 {
        return Ok(Scaling::Infinite { outside });
    }
    if range.is_empty() {
        return Ok(Scaling::Finite { s: 0.0 });
    }
    // D^-1/2 U_r' L U_r D^-1/2 with D = diag(mu on the range).
    let w = Mat::from_fn(n, range.len(), |i, c| u_r[(i, c)] / mu[range[c]].sqrt());
    Ok(Scaling::Finite {
        s: lambda_max(w.transpose() * l * &w)?.max(0.0).sqrt(),
    })
}

/// R = X1 - A X0 - B U0 (n x T).
pub fn true_remainder(
    x1: impl Dense,
    x0: impl Dense,
    u0: impl Dense,
    a: impl Dense,
    b: impl Dense,
) -> Mat<f64> {
    let (x1, x0, u0) = (x1.as_mat_ref(), x0.as_mat_ref(), u0.as_mat_ref());
    let (a, b) = (a.as_mat_ref(), b.as_mat_ref());
    x1 - a * x0 - b * u0
}

/// The test on a design data set, with the true lambda_max(R R') from the
/// analytic A, B the data set carries (simulation only).
pub fn remainder_test_design(
    data: &DesignData,
    dr: impl Dense,
) -> Result<RemainderTest, RemainderError> {
    let dr = dr.as_mat_ref();
    let mut t = remainder_test(&data.x1, &data.x0, &data.u0, dr)?;
    let r = true_remainder(&data.x1, &data.x0, &data.u0, &data.a, &data.b);
    t.set_true_remainder(&r, dr)?;
    Ok(t)
}

/// The paper's structured bound DR = E DD with E = [[1,0],[0,1],[0,0]] and
/// DD = scale * I_2 (the delta row has no remainder).
pub fn paper_dr(scale: f64) -> Matrix {
    Matrix::from_rows(&[[scale, 0.0], [0.0, scale], [0.0, 0.0]])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sym_eigen_reconstructs() {
        let a = Matrix::from_rows(&[[4.0, 1.0, 0.5], [1.0, 3.0, -0.2], [0.5, -0.2, 1.0]]);
        let (w, v) = sym_eigen(&a).unwrap();
        assert!(w[0] <= w[1] && w[1] <= w[2]);
        for i in 0..3 {
            for j in 0..3 {
                let r: f64 = (0..3).map(|k| v[(i, k)] * w[k] * v[(j, k)]).sum();
                assert!((r - a.get(i, j)).abs() < 1e-12, "({i},{j})");
            }
        }
        let tr: f64 = w.iter().sum();
        assert!((tr - 8.0).abs() < 1e-12);
    }

    #[test]
    fn row_space_basis_finds_rank() {
        // Third row = first + 2 * second.
        let w = Matrix::from_rows(&[
            [1.0, 0.0, 2.0, 1.0, 0.0],
            [0.0, 1.0, 1.0, -1.0, 3.0],
            [1.0, 2.0, 4.0, -1.0, 6.0],
        ]);
        let (q, rank) = row_space_basis(&w, RANK_RTOL).unwrap();
        assert_eq!(rank, 2);
        let qtq = q.transpose() * &q;
        for a in 0..rank {
            for b in 0..rank {
                let want = if a == b { 1.0 } else { 0.0 };
                assert!((qtq[(a, b)] - want).abs() < 1e-12);
            }
        }
    }
}

//! Numerics below the models: the RK4 step, the matrix exponential and the
//! tabulated responses of linear systems (the switched converter's exact
//! integrator), and thin faer wrappers for the small dense eigenvalue
//! problems of the design and validation (eigenvalues as faer's `c64`).
//! Imports nothing from the crate.

pub mod expm;
pub mod rk4;
pub mod table;

use faer::mat::AsMatRef;
use faer::{c64, Mat, MatRef, Side};

/// A dense real matrix that faer can view: faer's `Mat` and `MatRef` (and
/// references to them) and the crate's row-major data matrix.
pub trait Dense: AsMatRef<T = f64, Rows = usize, Cols = usize> {}
impl<M: AsMatRef<T = f64, Rows = usize, Cols = usize>> Dense for M {}

/// A dense eigenvalue or singular value problem that faer did not solve
/// (the iteration did not converge; only non-finite input does that).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the {0} did not converge")]
pub struct NoConvergence(pub &'static str);

fn all_finite(m: MatRef<'_, f64>) -> bool {
    (0..m.ncols()).all(|j| (0..m.nrows()).all(|i| m[(i, j)].is_finite()))
}

/// Eigen-decomposition of a symmetric n x n matrix (symmetrised against
/// rounding in the caller's products) by faer: (eigenvalues ascending,
/// eigenvectors as the columns of an n x n matrix, in the same order).
pub fn sym_eig(a: impl Dense) -> Result<(Vec<f64>, Mat<f64>), NoConvergence> {
    let a = a.as_mat_ref();
    let n = a.nrows();
    let fail = NoConvergence("symmetric eigendecomposition");
    if a.ncols() != n || !all_finite(a) {
        return Err(fail);
    }
    let m = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let evd = m.self_adjoint_eigen(Side::Lower).map_err(|_| fail)?;
    let s = evd.S().column_vector();
    Ok(((0..n).map(|i| s[i]).collect(), evd.U().to_owned()))
}

/// An orthonormal basis of the row space of `w` (p x t), as the columns of
/// a t x rank matrix, by faer's thin SVD of the matrix whose columns are
/// the rows of `w` scaled to unit norm (the span does not change; zero rows
/// are dropped). Singular values at most `rtol` times the largest count as
/// zero.
pub fn row_basis(w: impl Dense, rtol: f64) -> Result<Mat<f64>, NoConvergence> {
    let w = w.as_mat_ref();
    let t = w.ncols();
    let rows: Vec<(usize, f64)> = (0..w.nrows())
        .map(|i| (i, w.row(i).norm_l2()))
        .filter(|&(_, nrm)| nrm > 0.0)
        .collect();
    if rows.is_empty() {
        return Ok(Mat::zeros(t, 0));
    }
    let m = Mat::<f64>::from_fn(t, rows.len(), |i, j| w[(rows[j].0, i)] / rows[j].1);
    let svd = m
        .thin_svd()
        .map_err(|_| NoConvergence("singular value decomposition"))?;
    let s = svd.S().column_vector();
    let u = svd.U();
    let smax = (0..s.nrows()).map(|i| s[i]).fold(0.0, f64::max);
    let keep: Vec<usize> = (0..s.nrows())
        .filter(|&j| s[j] > rtol * smax && s[j] > 0.0)
        .collect();
    Ok(Mat::from_fn(t, keep.len(), |i, c| u[(i, keep[c])]))
}

/// Eigenvalues of a real square matrix by faer's real Schur form, sorted
/// by real part, then imaginary part (a real eigenvalue has im exactly 0).
/// NaN entries when the iteration does not converge (a matrix with
/// non-finite entries) or the matrix is not square, which no stability
/// test accepts.
pub fn eig(m: impl Dense) -> Vec<c64> {
    let m = m.as_mat_ref();
    let nan = || vec![c64::new(f64::NAN, f64::NAN); m.nrows()];
    let mut out = if m.nrows() == m.ncols() && all_finite(m) {
        m.eigenvalues().unwrap_or_else(|_| nan())
    } else {
        nan()
    };
    out.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    out
}

/// Eigenvalues of A + B K for n = 3, m = 2 (in simulation, where the
/// analytic A, B of eq. (13) are known), sorted as [`eig`] sorts them.
pub fn closed_loop_eigenvalues(
    a: &[[f64; 3]; 3],
    b: &[[f64; 2]; 3],
    k: &[[f64; 3]; 2],
) -> [c64; 3] {
    let a = Mat::<f64>::from_fn(3, 3, |i, j| a[i][j]);
    let b = Mat::<f64>::from_fn(3, 2, |i, j| b[i][j]);
    let k = Mat::<f64>::from_fn(2, 3, |i, j| k[i][j]);
    let ev = eig(a + b * k);
    [ev[0], ev[1], ev[2]]
}

//! The matrix exponential on faer matrices: scaling and squaring with the
//! [13/13] Padé approximant (N. J. Higham, "The scaling and squaring method
//! for the matrix exponential revisited", SIAM J. Matrix Anal. Appl. 26(4),
//! 2005, Algorithm 2.3 with m = 13 only), and the exact response of a linear
//! system to a held input by the exponential of the augmented matrix
//! [[A, B], [0, 0]] (Van Loan).
//!
//! Used once per run to build the exact propagators of the switched
//! converter's network (`plant::switched::exact`); a few exponentials of
//! matrices of side up to about 100, so the single Padé degree costs
//! nothing that matters.

use faer::linalg::solvers::Solve;
use faer::{Mat, MatRef};

/// Why an exponential was not computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum ExpmError {
    /// The matrix is not square.
    #[error("the matrix exponential needs a square matrix")]
    NotSquare,
    /// An entry of the matrix (or of the result) is not finite.
    #[error("the matrix exponential met a non-finite entry")]
    NotFinite,
}

/// theta_13 of Higham (2005), Table 2.3: the largest 1-norm for which the
/// [13/13] Padé approximant is accurate to double precision (backward error).
const THETA_13: f64 = 5.371_920_351_148_152;

/// Coefficients b_0 .. b_13 of the [13/13] Padé approximant of e^x.
const B13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];

/// Induced 1-norm (largest column sum of |a_ij|).
pub fn norm_1(a: MatRef<'_, f64>) -> f64 {
    (0..a.ncols())
        .map(|j| (0..a.nrows()).map(|i| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// e^A for a square real matrix A.
pub fn expm(a: MatRef<'_, f64>) -> Result<Mat<f64>, ExpmError> {
    let n = a.nrows();
    if a.ncols() != n {
        return Err(ExpmError::NotSquare);
    }
    if (0..n).any(|j| (0..n).any(|i| !a[(i, j)].is_finite())) {
        return Err(ExpmError::NotFinite);
    }
    if n == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    // Balance first (a diagonal similarity by powers of two, exact in
    // floating point): the network's matrices mix volts and amperes
    // (entries from 1 to 1e7), and the backward error of the approximant
    // is relative to the norm.
    let d = balance(a);
    let a = Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)] * d[j] / d[i]);
    let a = a.as_ref();
    let norm = norm_1(a);
    // Scale so that ||A / 2^s||_1 <= theta_13.
    let s = if norm > THETA_13 {
        (norm / THETA_13).log2().ceil().max(0.0) as i32
    } else {
        0
    };
    let scale = 0.5f64.powi(s);
    let a1 = Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)] * scale);
    let id = Mat::<f64>::identity(n, n);
    let a2 = &a1 * &a1;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let b = &B13;
    let u_inner = &a6 * (&a6 * b[13] + &a4 * b[11] + &a2 * b[9]);
    let u = &a1 * (u_inner + &a6 * b[7] + &a4 * b[5] + &a2 * b[3] + &id * b[1]);
    let v_inner = &a6 * (&a6 * b[12] + &a4 * b[10] + &a2 * b[8]);
    let v = v_inner + &a6 * b[6] + &a4 * b[4] + &a2 * b[2] + &id * b[0];
    let p = &v + &u;
    let q = &v - &u;
    let mut r = q.partial_piv_lu().solve(&p);
    for _ in 0..s {
        r = &r * &r;
    }
    let r = Mat::<f64>::from_fn(n, n, |i, j| r[(i, j)] * d[i] / d[j]);
    if (0..n).any(|j| (0..n).any(|i| !r[(i, j)].is_finite())) {
        return Err(ExpmError::NotFinite);
    }
    Ok(r)
}

/// Diagonal balancing D (powers of two) of Parlett and Reinsch, so that
/// D^-1 A D has rows and columns of comparable 1-norms (off the diagonal).
fn balance(a: MatRef<'_, f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut d = vec![1.0f64; n];
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += (a[(j, i)] * d[i] / d[j]).abs();
                    r += (a[(i, j)] * d[j] / d[i]).abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut f, s) = (1.0, c + r);
            // cc = c f^2 against r: the column sum c f against the row sum r / f.
            let (mut cc, rr) = (c, r);
            while cc < rr / 2.0 {
                cc *= 4.0;
                f *= 2.0;
            }
            while cc >= rr * 2.0 {
                cc /= 4.0;
                f /= 2.0;
            }
            // c and r after the scaling: c f, r / f.
            if (c * f + r / f) < 0.95 * s {
                converged = false;
                d[i] *= f;
            }
        }
        if converged {
            break;
        }
    }
    d
}

/// The exact discretisation of x' = A x + B w over h with w held:
/// (e^{A h}, int_0^h e^{A s} ds B), from the exponential of
/// [[A, B], [0, 0]] h.
pub fn held_input(
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    h: f64,
) -> Result<(Mat<f64>, Mat<f64>), ExpmError> {
    let (n, m) = (a.nrows(), b.ncols());
    if a.ncols() != n || b.nrows() != n {
        return Err(ExpmError::NotSquare);
    }
    let aug = Mat::<f64>::from_fn(n + m, n + m, |i, j| match (i < n, j < n) {
        (true, true) => a[(i, j)] * h,
        (true, false) => b[(i, j - n)] * h,
        _ => 0.0,
    });
    let e = expm(aug.as_ref())?;
    Ok((
        e.as_ref().submatrix(0, 0, n, n).to_owned(),
        e.as_ref().submatrix(0, n, n, m).to_owned(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::rk4::rk4_step;

    fn max_diff(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> f64 {
        let mut d = 0.0f64;
        for j in 0..a.ncols() {
            for i in 0..a.nrows() {
                d = d.max((a[(i, j)] - b[(i, j)]).abs());
            }
        }
        d
    }

    #[test]
    fn rotation_and_nilpotent_closed_forms() {
        // e^{[[0, -w], [w, 0]] t} is the rotation by w t; w t = 50 rad needs
        // scaling and squaring.
        for wt in [0.3, 3.0, 50.0] {
            let a = Mat::<f64>::from_fn(2, 2, |i, j| match (i, j) {
                (0, 1) => -wt,
                (1, 0) => wt,
                _ => 0.0,
            });
            let e = expm(a.as_ref()).expect("expm");
            let (s, c) = f64::sin_cos(wt);
            let r = Mat::<f64>::from_fn(2, 2, |i, j| match (i, j) {
                (0, 0) | (1, 1) => c,
                (0, 1) => -s,
                _ => s,
            });
            let d = max_diff(e.as_ref(), r.as_ref());
            assert!(d < 1e-13 * wt.max(1.0), "w t = {wt}: {d}");
        }
        // Jordan block: e^{[[l, 1], [0, l]]} = e^l [[1, 1], [0, 1]].
        let l = -2.5;
        let a = Mat::<f64>::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => 1.0,
            (0, 0) | (1, 1) => l,
            _ => 0.0,
        });
        let e = expm(a.as_ref()).expect("expm");
        let x = Mat::<f64>::from_fn(2, 2, |i, j| if i > j { 0.0 } else { l.exp() });
        assert!(max_diff(e.as_ref(), x.as_ref()) < 1e-15);
    }

    #[test]
    fn stiff_rlc_matches_fine_rk4() {
        // An RLC ladder with fast and slow modes (rho(A) h about 20): each
        // column of e^{A h} against 20 000 RK4 steps from the unit vector.
        let (r, l, c) = (0.5, 1e-3, 50e-6);
        let a = Mat::<f64>::from_fn(4, 4, |i, j| match (i, j) {
            (0, 0) => -r / l,
            (0, 1) => -1.0 / l,
            (1, 0) => 1.0 / c,
            (1, 2) => -1.0 / c,
            (2, 1) => 1.0 / (2.0 * l),
            (2, 2) => -3.0 * r / l,
            (2, 3) => -1.0 / (2.0 * l),
            (3, 2) => 1.0 / (0.1 * c),
            (3, 3) => -10.0,
            _ => 0.0,
        });
        let h = 2e-3;
        let e = expm((&a * h).as_ref()).expect("expm");
        let n = 20_000;
        for col in 0..4 {
            let mut x = [0.0; 4];
            x[col] = 1.0;
            let f = |x: &[f64; 4]| {
                let mut d = [0.0; 4];
                for i in 0..4 {
                    d[i] = (0..4).map(|k| a[(i, k)] * x[k]).sum();
                }
                d
            };
            for _ in 0..n {
                x = rk4_step(f, &x, h / n as f64);
            }
            let scale = (0..4).map(|i| e[(i, col)].abs()).fold(1.0, f64::max);
            for i in 0..4 {
                let d = (x[i] - e[(i, col)]).abs();
                assert!(d < 1e-10 * scale, "({i}, {col}): {d}");
            }
        }
    }

    #[test]
    fn held_input_is_the_integral_of_the_exponential() {
        // Scalar: int_0^h e^{a s} ds = (e^{a h} - 1) / a.
        let (a, h) = (-7.0e3, 1e-4);
        let am = Mat::<f64>::from_fn(1, 1, |_, _| a);
        let bm = Mat::<f64>::from_fn(1, 1, |_, _| 1.0);
        let (phi, gamma) = held_input(am.as_ref(), bm.as_ref(), h).expect("expm");
        assert!((phi[(0, 0)] - (a * h).exp()).abs() < 1e-15);
        let exact = (a * h).exp_m1() / a;
        assert!((gamma[(0, 0)] - exact).abs() < 1e-14 * exact.abs());
    }

    #[test]
    fn bad_input_is_an_error() {
        let a = Mat::<f64>::from_fn(2, 2, |i, _| if i == 0 { f64::NAN } else { 0.0 });
        assert_eq!(expm(a.as_ref()), Err(ExpmError::NotFinite));
        let b = Mat::<f64>::zeros(2, 3);
        assert_eq!(expm(b.as_ref()), Err(ExpmError::NotSquare));
    }
}

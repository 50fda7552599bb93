//! Integral action in the data-driven design: the state is augmented with
//! the integrals z of the current tracking errors, so that the loop keeps
//! zero steady-state current error when the plant changes.
//!
//! ```text
//! z' = i_ref - i = -C x~,  C = [I_2 0]            (two states the controller integrates itself)
//! x_a = [x~; z]:  x_a' = A_a x_a + B_a u~ + [R; 0],  A_a = [A 0; -C 0],  B_a = [B; 0]
//! data:  X1_a = [X1; -C X0],  X0_a = [X0; Z0],  U0         (computed from the experiment, not measured)
//! u = ue + K x~ + K_i z,  [K K_i] = U0 Y P^-1             (program (20) on the augmented data)
//! ```
//!
//! Why the guarantee carries over. The z rows of the augmented system are
//! exact (z is the controller's own integral: no remainder, no noise), and
//! the z columns of A_a are zero. So X1_a = A_a X0_a + B_a U0 + [R; 0]
//! holds for ANY samples Z0: the z rows of both sides are -C X0, the x rows
//! are the plain data's decomposition. Theorem 1's proof then goes through
//! unchanged with the remainder structure E_a = [E; 0] and the same bound
//! D D' <= DD DD' on D (the one [`crate::design::prior_bound`] derives from
//! the plain data, which the z rows do not change): (A_a + B_a K_a) P =
//! (X1_a - R_a) Y. The specs are the program (20) family with `dim n` free
//! and E = [I; 0] (`specs/der_program20*.lmi`): the augmentation is data,
//! not a second copy of the program.
//!
//! Z0 only has to make [X0_a; U0] full row rank (7). It is the running
//! integral of the z derivative over the columns (trapezoidal, in column
//! order), scaled so that its largest entry matches the currents' largest
//! deviation (a conditioning choice: any Z0 gives an exact decomposition).
//! The z coordinate itself is physical: K_i multiplies the integral of
//! the current error in A s (per unit: in I_base s).

use faer::{c64, Mat};

/// Rows of the plain state (i_od, i_oq, delta) and of z.
pub const PLAIN: usize = 3;
/// Integral states (one per current).
pub const INTEGRALS: usize = 2;

/// The augmented data (X1_a, X0_a) from the plain (X1, X0) (rows: i_od,
/// i_oq, delta; any units): see the module doc.
pub fn augment(x1: &Mat<f64>, x0: &Mat<f64>) -> (Mat<f64>, Mat<f64>) {
    let t = x0.ncols();
    let n = x0.nrows();
    // z' = -C x~ for every column.
    let zdot = Mat::<f64>::from_fn(INTEGRALS, t, |i, k| -x0[(i, k)]);
    let mut z = Mat::<f64>::zeros(INTEGRALS, t);
    for i in 0..INTEGRALS {
        let mut acc = 0.0;
        for k in 0..t {
            let half = 0.5 * zdot[(i, k)];
            acc += half;
            z[(i, k)] = acc;
            acc += half;
        }
    }
    let peak = |m: &Mat<f64>, rows: std::ops::Range<usize>| {
        rows.flat_map(|i| (0..t).map(move |k| (i, k)))
            .map(|(i, k)| m[(i, k)].abs())
            .fold(0.0, f64::max)
    };
    let (pz, px) = (peak(&z, 0..INTEGRALS), peak(x0, 0..INTEGRALS));
    let scale = if pz > 0.0 && px > 0.0 { px / pz } else { 1.0 };
    let x1a = Mat::<f64>::from_fn(n + INTEGRALS, t, |i, k| {
        if i < n {
            x1[(i, k)]
        } else {
            zdot[(i - n, k)]
        }
    });
    let x0a = Mat::<f64>::from_fn(n + INTEGRALS, t, |i, k| {
        if i < n {
            x0[(i, k)]
        } else {
            scale * z[(i - n, k)]
        }
    });
    (x1a, x0a)
}

/// The integral gain K_i (rows v_s, omega_s; columns z_d, z_q), SI:
/// V / (A s) and rad / (A s^2).
pub use crate::sim::IntegralGain;

/// A_a + B_a [K K_i] of the augmented linearisation.
pub fn closed_loop_matrix(
    a: &[[f64; 3]; 3],
    b: &[[f64; 2]; 3],
    k: &[[f64; 3]; 2],
    k_i: &IntegralGain,
) -> Mat<f64> {
    Mat::<f64>::from_fn(PLAIN + INTEGRALS, PLAIN + INTEGRALS, |i, j| {
        if i < PLAIN {
            let bk = |col: &dyn Fn(usize) -> f64| (0..2).map(|l| b[i][l] * col(l)).sum::<f64>();
            if j < PLAIN {
                a[i][j] + bk(&|l| k[l][j])
            } else {
                bk(&|l| k_i[l][j - PLAIN])
            }
        } else if j == i - PLAIN {
            -1.0
        } else {
            0.0
        }
    })
}

/// eig(A_a + B_a [K K_i]), sorted by real part (None: faer did not converge).
pub fn closed_loop_eigenvalues(
    a: &[[f64; 3]; 3],
    b: &[[f64; 2]; 3],
    k: &[[f64; 3]; 2],
    k_i: &IntegralGain,
) -> Option<Vec<c64>> {
    let mut ev = closed_loop_matrix(a, b, k, k_i).eigenvalues().ok()?;
    ev.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    Some(ev)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn augmented_rows_are_the_exact_integrator() {
        let x0 = Mat::<f64>::from_fn(3, 6, |i, k| ((i + 1) * (k + 2)) as f64 * 0.1 - 0.4);
        let x1 = Mat::<f64>::from_fn(3, 6, |i, k| (i as f64) - (k as f64));
        let (x1a, x0a) = augment(&x1, &x0);
        assert_eq!((x1a.nrows(), x0a.nrows(), x0a.ncols()), (5, 5, 6));
        for k in 0..6 {
            for i in 0..3 {
                assert_eq!(x1a[(i, k)], x1[(i, k)]);
                assert_eq!(x0a[(i, k)], x0[(i, k)]);
            }
            // z' = -C x~ exactly
            assert_eq!(x1a[(3, k)], -x0[(0, k)]);
            assert_eq!(x1a[(4, k)], -x0[(1, k)]);
        }
        // Z0 is a running (trapezoidal) integral: its increments follow z'.
        for k in 1..6 {
            let dz = x0a[(3, k)] - x0a[(3, k - 1)];
            let mid = 0.5 * (x1a[(3, k)] + x1a[(3, k - 1)]);
            assert!(dz * mid >= 0.0, "increment {dz} against derivative {mid}");
        }
    }

    #[test]
    fn closed_loop_matrix_is_the_augmented_system() {
        let a = [[-1.0, 2.0, 3.0], [-2.0, -1.0, 4.0], [0.0, 0.0, 0.0]];
        let b = [[1.0, 0.5], [0.0, -2.0], [0.0, -1.0]];
        let k = [[-3.0, 0.0, 1.0], [0.0, 2.0, 5.0]];
        let ki = [[7.0, 0.0], [0.0, -9.0]];
        let m = closed_loop_matrix(&a, &b, &k, &ki);
        // (A + B K)[0][2] = 3 + 1 * 1 + 0.5 * 5
        assert_eq!(m[(0, 2)], 6.5);
        // B K_i [1][1] = -2 * -9
        assert_eq!(m[(1, 4)], 18.0);
        assert_eq!(m[(3, 0)], -1.0);
        assert_eq!(m[(4, 1)], -1.0);
        assert_eq!(m[(3, 3)], 0.0);
        // No feedback at all: the integrators add two zero eigenvalues to
        // eig(A) = {-1 +- 2i, 0} (a defective triple zero: computed to
        // about eps^(1/3)).
        let zero = [[0.0; 3]; 2];
        let ev = closed_loop_eigenvalues(&a, &b, &zero, &[[0.0; 2]; 2]).expect("eig");
        assert_eq!(ev.iter().filter(|e| e.norm() < 1e-4).count(), 3, "{ev:?}");
        assert_eq!(
            ev.iter()
                .filter(|e| (e.re + 1.0).abs() < 1e-9 && (e.im.abs() - 2.0).abs() < 1e-9)
                .count(),
            2,
            "{ev:?}"
        );
    }
}

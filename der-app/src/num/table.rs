//! Outputs of a linear time-invariant system y' = N y, as functions of the
//! time s in [0, s_max], tabulated once and evaluated at any s in O(outputs)
//! operations: Taylor series around the centres of equal cells, with the
//! exact derivatives C N^k y(s_c) and y(s_c) from matrix exponentials
//! ([`super::expm`]). With cells of width w the truncation error of order
//! p is about (rho(N) w / 2)^(p + 1) / (p + 1)! of the outputs' scale;
//! [`TaylorTable::new`] takes cells and order from the caller, the tests
//! here and in `plant::switched::exact` check the result against direct
//! exponentials at the evaluation points.
//!
//! Why not a cache of e^{N s} per step length: the switching instants of a
//! carrier period depend continuously on the modulating signals, so no two
//! periods share their interval lengths; the table turns "an exponential
//! per distinct length" into one Horner evaluation.

use super::expm::{expm, ExpmError};
use faer::{Mat, MatRef};

/// Tabulated outputs C y(s) of y' = N y, y(0) = y0.
#[derive(Debug, Clone, PartialEq)]
pub struct TaylorTable {
    /// Cell width (s).
    width: f64,
    /// Number of cells.
    cells: usize,
    /// Series order p (p + 1 coefficients).
    order: usize,
    /// Number of outputs.
    outputs: usize,
    /// Coefficients [cell][k][output] of (s - s_c)^k.
    coef: Vec<f64>,
}

impl TaylorTable {
    /// Tabulate C y(s) on [0, s_max] with `cells` cells and series order
    /// `order`.
    pub fn new(
        n: MatRef<'_, f64>,
        y0: &[f64],
        c: MatRef<'_, f64>,
        s_max: f64,
        cells: usize,
        order: usize,
    ) -> Result<Self, ExpmError> {
        let dim = n.nrows();
        if n.ncols() != dim || y0.len() != dim || c.ncols() != dim || cells == 0 {
            return Err(ExpmError::NotSquare);
        }
        let width = s_max / cells as f64;
        let outputs = c.nrows();
        let half = expm((n * (0.5 * width)).as_ref())?;
        let step = expm((n * width).as_ref())?;
        let mut y = Mat::<f64>::from_fn(dim, 1, |i, _| y0[i]);
        y = &half * &y;
        let mut coef = vec![0.0; cells * (order + 1) * outputs];
        for j in 0..cells {
            // d^k / ds^k y = N^k y; stored divided by k!.
            let mut d = y.clone();
            let mut fact = 1.0;
            for k in 0..=order {
                if k > 0 {
                    d = n * &d;
                    fact *= k as f64;
                }
                let cd = c * &d;
                for i in 0..outputs {
                    coef[(j * (order + 1) + k) * outputs + i] = cd[(i, 0)] / fact;
                }
            }
            y = &step * &y;
        }
        if coef.iter().any(|v| !v.is_finite()) {
            return Err(ExpmError::NotFinite);
        }
        Ok(Self {
            width,
            cells,
            order,
            outputs,
            coef,
        })
    }

    /// Number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// Outputs `from..from + out.len()` at s (clamped to [0, s_max]) into `out`.
    #[inline]
    pub fn eval(&self, s: f64, from: usize, out: &mut [f64]) {
        let j = ((s / self.width) as usize).min(self.cells - 1);
        let d = s - (j as f64 + 0.5) * self.width;
        let base = j * (self.order + 1);
        let m = out.len();
        let top = &self.coef[(base + self.order) * self.outputs + from..][..m];
        out.copy_from_slice(top);
        for k in (0..self.order).rev() {
            let row = &self.coef[(base + k) * self.outputs + from..][..m];
            for (o, c) in out.iter_mut().zip(row) {
                *o = *o * d + c;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damped_oscillator_and_its_integral() {
        // y = [x1, x2, int x1]: x'' = -w^2 x - 2 z w x', x(0) = 1, x'(0) = 0;
        // against direct exponentials at uneven points.
        let (w, z) = (2.0e4, 0.05);
        let n = Mat::<f64>::from_fn(3, 3, |i, j| match (i, j) {
            (0, 1) => 1.0,
            (1, 0) => -w * w,
            (1, 1) => -2.0 * z * w,
            (2, 0) => 1.0,
            _ => 0.0,
        });
        let c = Mat::<f64>::from_fn(2, 3, |i, j| {
            if (i, j) == (0, 0) || (i, j) == (1, 2) {
                1.0
            } else {
                0.0
            }
        });
        let t = 1e-4;
        let tab =
            TaylorTable::new(n.as_ref(), &[1.0, 0.0, 0.0], c.as_ref(), t, 32, 8).expect("table");
        let mut worst = 0.0f64;
        for k in 0..=97 {
            let s = t * k as f64 / 97.0;
            let e = expm((&n * s).as_ref()).expect("expm");
            let mut out = [0.0; 2];
            tab.eval(s, 0, &mut out);
            worst = worst.max((out[0] - e[(0, 0)]).abs());
            worst = worst.max((out[1] - e[(2, 0)]).abs() * w);
            let mut second = [0.0];
            tab.eval(s, 1, &mut second);
            assert_eq!(second[0], out[1]);
        }
        assert!(worst < 1e-13, "{worst}");
    }
}

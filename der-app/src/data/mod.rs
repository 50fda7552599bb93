//! Data experiments, derivative estimation and data files.
//!
//! A data set holds T samples (t_k, x(t_k), u(t_k), xdot(t_k)) and the
//! equilibrium (xe, ue) used; [`DataSet::design_matrices`] gives the matrices
//! of eqs. (16)-(17):
//!
//! ```text
//! X1 = [xdot(t_1) ... xdot(t_T)]     (n x T)
//! X0 = [x(t_1) - xe ... x(t_T) - xe] (n x T)
//! U0 = [u(t_1) - ue ... u(t_T) - ue] (m x T)
//! ```

pub mod columns;
pub mod csv;
pub mod derivative;
pub mod experiment;
pub mod integral;

use crate::equilibrium::Equilibrium;
use crate::plant::{Input, State, N_INPUTS, N_STATES};
use serde::Serialize;

/// A dense row-major matrix (small: n x T data matrices, A, B).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Matrix {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// Entries, row after row.
    pub data: Vec<f64>,
}

impl Matrix {
    /// A zero matrix.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Self {
            rows,
            cols,
            data: vec![0.0; rows * cols],
        }
    }

    /// From rows of equal length.
    #[track_caller]
    pub fn from_rows<R: AsRef<[f64]>>(rows: &[R]) -> Self {
        let cols = rows.first().map_or(0, |r| r.as_ref().len());
        let mut data = Vec::with_capacity(rows.len() * cols);
        for r in rows {
            assert_eq!(r.as_ref().len(), cols, "ragged rows");
            data.extend_from_slice(r.as_ref());
        }
        Self {
            rows: rows.len(),
            cols,
            data,
        }
    }

    /// Entry (i, j).
    #[track_caller]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        assert!(
            i < self.rows && j < self.cols,
            "index ({i}, {j}) out of {}x{}",
            self.rows,
            self.cols
        );
        self.data[i * self.cols + j]
    }

    /// Set entry (i, j).
    #[track_caller]
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        assert!(
            i < self.rows && j < self.cols,
            "index ({i}, {j}) out of {}x{}",
            self.rows,
            self.cols
        );
        self.data[i * self.cols + j] = v;
    }

    /// Row i.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// Column j as a vector (one sample of a data matrix).
    pub fn column(&self, j: usize) -> Vec<f64> {
        (0..self.rows).map(|i| self.get(i, j)).collect()
    }

    /// The rows as nested vectors.
    pub fn to_rows(&self) -> Vec<Vec<f64>> {
        (0..self.rows).map(|i| self.row(i).to_vec()).collect()
    }
}

/// faer views the row-major entries in place (no copy).
impl faer::mat::AsMatRef for Matrix {
    type T = f64;
    type Rows = usize;
    type Cols = usize;
    type Owned = faer::Mat<f64>;

    fn as_mat_ref(&self) -> faer::MatRef<'_, f64> {
        faer::MatRef::from_row_major_slice(&self.data, self.rows, self.cols)
    }
}

/// One data sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Measured state.
    pub x: State,
    /// Applied input.
    pub u: Input,
    /// Derivative of the state (estimated or exact).
    pub dx: State,
}

/// A data set: samples and the equilibrium they are taken around.
#[derive(Debug, Clone, PartialEq)]
pub struct DataSet {
    /// The equilibrium used.
    pub equilibrium: Equilibrium,
    /// Free metadata (key, value), written as comment lines.
    pub meta: Vec<(String, String)>,
    /// The samples, by increasing time.
    pub samples: Vec<Sample>,
}

/// The data matrices of eq. (17) around (xe, ue).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignMatrices {
    /// X1 = derivative samples (n x T).
    pub x1: Matrix,
    /// X0 = x - xe (n x T).
    pub x0: Matrix,
    /// U0 = u - ue (m x T).
    pub u0: Matrix,
}

impl DataSet {
    /// X1, X0, U0 as column-per-sample matrices.
    pub fn design_matrices(&self) -> DesignMatrices {
        let t = self.samples.len();
        let (xe, ue) = (self.equilibrium.xe, self.equilibrium.ue);
        let mut x1 = Matrix::zeros(N_STATES, t);
        let mut x0 = Matrix::zeros(N_STATES, t);
        let mut u0 = Matrix::zeros(N_INPUTS, t);
        for (k, s) in self.samples.iter().enumerate() {
            for i in 0..N_STATES {
                x1.set(i, k, s.dx[i]);
                x0.set(i, k, s.x[i] - xe[i]);
            }
            for i in 0..N_INPUTS {
                u0.set(i, k, s.u[i] - ue[i]);
            }
        }
        DesignMatrices { x1, x0, u0 }
    }

    /// Smallest and largest value of each column (t, x, u, dx), in file order.
    pub fn column_ranges(&self) -> Vec<(String, f64, f64)> {
        let names = csv::column_names();
        let mut out: Vec<(String, f64, f64)> = names
            .into_iter()
            .map(|n| (n, f64::INFINITY, f64::NEG_INFINITY))
            .collect();
        for s in &self.samples {
            for (c, v) in csv::row_values(s).iter().enumerate() {
                out[c].1 = out[c].1.min(*v);
                out[c].2 = out[c].2.max(*v);
            }
        }
        out
    }
}

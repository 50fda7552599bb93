//! Affine scalars and affine matrices over the problem's scalar unknowns.
//!
//! Every decision variable owns a contiguous range of scalar unknowns
//! `x[offset..offset + len]` (see [`super::VarKind`]). An affine scalar is
//! `c + sum_k a_k x_k` ([`LinExpr`]); an affine matrix ([`AffineMat`]) stores one
//! such form per structurally non-zero entry: `M(x) = M0 + sum_k x_k M_k`.
//! Entries absent from the map are exactly zero, so sparsity (e.g. an arrow-shaped
//! LMI) survives every operation and reaches the compiler.

use std::collections::BTreeMap;

use faer::Mat;

use super::IrError;

/// `constant + sum_k terms[k] * x_k`, with `k` a global scalar-unknown index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LinExpr {
    pub constant: f64,
    /// Coefficients by scalar-unknown index; no stored coefficient is `0.0`.
    pub terms: BTreeMap<usize, f64>,
}

impl LinExpr {
    /// The constant form `c`.
    pub fn constant(c: f64) -> Self {
        LinExpr {
            constant: c,
            terms: BTreeMap::new(),
        }
    }

    /// The form `coef * x_index`.
    pub fn unknown(index: usize, coef: f64) -> Self {
        let mut e = LinExpr::default();
        e.add_term(index, coef);
        e
    }

    /// Adds `coef * x_index`, dropping the term if it cancels to exactly zero.
    pub fn add_term(&mut self, index: usize, coef: f64) {
        if coef == 0.0 {
            return;
        }
        let slot = self.terms.entry(index).or_insert(0.0);
        *slot += coef;
        if *slot == 0.0 {
            self.terms.remove(&index);
        }
    }

    /// `self += factor * other`.
    pub fn add_scaled(&mut self, other: &LinExpr, factor: f64) {
        if factor == 0.0 {
            return;
        }
        self.constant += factor * other.constant;
        for (&k, &a) in &other.terms {
            self.add_term(k, factor * a);
        }
    }

    /// `factor * self`.
    pub fn scaled(&self, factor: f64) -> LinExpr {
        let mut out = LinExpr::default();
        out.add_scaled(self, factor);
        out
    }

    /// True when the form is identically zero (no terms, constant exactly 0).
    pub fn is_zero(&self) -> bool {
        self.constant == 0.0 && self.terms.is_empty()
    }

    /// True when the form has no unknowns.
    pub fn is_constant(&self) -> bool {
        self.terms.is_empty()
    }

    /// Value at the point `x` (indices beyond `x.len()` count as 0).
    pub fn eval(&self, x: &[f64]) -> f64 {
        self.constant
            + self
                .terms
                .iter()
                .map(|(&k, &a)| a * x.get(k).copied().unwrap_or(0.0))
                .sum::<f64>()
    }

    /// Equal as affine forms, coefficients and constants within `tol * (1 + |a| + |b|)`.
    pub fn approx_eq(&self, other: &LinExpr, tol: f64) -> bool {
        let close = |a: f64, b: f64| (a - b).abs() <= tol * (1.0 + a.abs() + b.abs());
        if !close(self.constant, other.constant) {
            return false;
        }
        let keys: std::collections::BTreeSet<usize> = self
            .terms
            .keys()
            .chain(other.terms.keys())
            .copied()
            .collect();
        keys.into_iter().all(|k| {
            close(
                self.terms.get(&k).copied().unwrap_or(0.0),
                other.terms.get(&k).copied().unwrap_or(0.0),
            )
        })
    }

    /// Largest scalar-unknown index used, if any.
    pub fn max_index(&self) -> Option<usize> {
        self.terms.keys().next_back().copied()
    }
}

/// A `rows x cols` matrix whose every entry is an affine form in the scalar unknowns.
#[derive(Clone, Debug, PartialEq)]
pub struct AffineMat {
    rows: usize,
    cols: usize,
    /// Structurally non-zero entries keyed by `(row, col)`; never holds a zero form.
    entries: BTreeMap<(usize, usize), LinExpr>,
}

/// Shape pair for error messages.
fn shape(m: &AffineMat) -> (usize, usize) {
    (m.rows, m.cols)
}

impl AffineMat {
    /// The `rows x cols` zero matrix.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        AffineMat {
            rows,
            cols,
            entries: BTreeMap::new(),
        }
    }

    /// The `n x n` identity.
    pub fn identity(n: usize) -> Self {
        let mut m = AffineMat::zeros(n, n);
        for i in 0..n {
            m.set(i, i, LinExpr::constant(1.0));
        }
        m
    }

    /// A constant matrix (exact zeros are not stored).
    pub fn from_constant(c: &Mat<f64>) -> Self {
        let mut m = AffineMat::zeros(c.nrows(), c.ncols());
        for j in 0..c.ncols() {
            for i in 0..c.nrows() {
                let v = c[(i, j)];
                if v != 0.0 {
                    m.set(i, j, LinExpr::constant(v));
                }
            }
        }
        m
    }

    /// The `1 x 1` matrix holding `e`.
    pub fn scalar(e: LinExpr) -> Self {
        let mut m = AffineMat::zeros(1, 1);
        m.set(0, 0, e);
        m
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    pub fn cols(&self) -> usize {
        self.cols
    }

    /// `(rows, cols)`.
    pub fn shape(&self) -> (usize, usize) {
        shape(self)
    }

    pub fn is_square(&self) -> bool {
        self.rows == self.cols
    }

    /// Number of structurally non-zero entries.
    pub fn nnz(&self) -> usize {
        self.entries.len()
    }

    /// Entry `(i, j)`, `None` meaning exactly zero.
    ///
    /// # Panics
    /// On an index outside the shape (a programmer error).
    #[track_caller]
    pub fn get(&self, i: usize, j: usize) -> Option<&LinExpr> {
        assert!(
            i < self.rows && j < self.cols,
            "AffineMat index out of range"
        );
        self.entries.get(&(i, j))
    }

    /// Entry `(i, j)` as an owned form (zero form when absent).
    #[track_caller]
    pub fn entry(&self, i: usize, j: usize) -> LinExpr {
        self.get(i, j).cloned().unwrap_or_default()
    }

    /// Sets entry `(i, j)`; a zero form removes it.
    ///
    /// # Panics
    /// On an index outside the shape (a programmer error).
    #[track_caller]
    pub fn set(&mut self, i: usize, j: usize, e: LinExpr) {
        assert!(
            i < self.rows && j < self.cols,
            "AffineMat index out of range"
        );
        if e.is_zero() {
            self.entries.remove(&(i, j));
        } else {
            self.entries.insert((i, j), e);
        }
    }

    /// `M(i, j) += factor * e`.
    fn add_to(&mut self, i: usize, j: usize, e: &LinExpr, factor: f64) {
        let slot = self.entries.entry((i, j)).or_default();
        slot.add_scaled(e, factor);
        if slot.is_zero() {
            self.entries.remove(&(i, j));
        }
    }

    /// Iterates over the structurally non-zero entries as `((row, col), form)`.
    pub fn iter(&self) -> impl Iterator<Item = (&(usize, usize), &LinExpr)> {
        self.entries.iter()
    }

    /// True when no entry involves an unknown.
    pub fn is_constant(&self) -> bool {
        self.entries.values().all(LinExpr::is_constant)
    }

    /// The constant part `M0` as a dense matrix.
    pub fn constant_part(&self) -> Mat<f64> {
        let mut c = Mat::zeros(self.rows, self.cols);
        for (&(i, j), e) in &self.entries {
            c[(i, j)] = e.constant;
        }
        c
    }

    /// The matrix as a constant, or `None` when some entry involves an unknown.
    pub fn as_constant(&self) -> Option<Mat<f64>> {
        self.is_constant().then(|| self.constant_part())
    }

    /// Value `M(x)` at the point `x`.
    pub fn eval(&self, x: &[f64]) -> Mat<f64> {
        let mut v = Mat::zeros(self.rows, self.cols);
        for (&(i, j), e) in &self.entries {
            v[(i, j)] = e.eval(x);
        }
        v
    }

    /// `self + other`.
    pub fn add(&self, other: &AffineMat) -> Result<AffineMat, IrError> {
        self.combine(other, 1.0, "+")
    }

    /// `self - other`.
    pub fn sub(&self, other: &AffineMat) -> Result<AffineMat, IrError> {
        self.combine(other, -1.0, "-")
    }

    fn combine(
        &self,
        other: &AffineMat,
        factor: f64,
        op: &'static str,
    ) -> Result<AffineMat, IrError> {
        if shape(self) != shape(other) {
            return Err(IrError::ShapeMismatch {
                op,
                left: shape(self),
                right: shape(other),
            });
        }
        let mut out = self.clone();
        for (&(i, j), e) in &other.entries {
            out.add_to(i, j, e, factor);
        }
        Ok(out)
    }

    /// `-self`.
    pub fn neg(&self) -> AffineMat {
        self.scale(-1.0)
    }

    /// `factor * self`.
    pub fn scale(&self, factor: f64) -> AffineMat {
        let mut out = AffineMat::zeros(self.rows, self.cols);
        for (&(i, j), e) in &self.entries {
            out.set(i, j, e.scaled(factor));
        }
        out
    }

    /// `e * self` for an affine scalar `e`; needs `e` or `self` constant (else bilinear).
    pub fn scale_by(&self, e: &LinExpr) -> Result<AffineMat, IrError> {
        if e.is_constant() {
            return Ok(self.scale(e.constant));
        }
        if !self.is_constant() {
            return Err(IrError::Bilinear);
        }
        let mut out = AffineMat::zeros(self.rows, self.cols);
        for (&(i, j), x) in &self.entries {
            if x.constant != 0.0 {
                out.set(i, j, e.scaled(x.constant));
            }
        }
        Ok(out)
    }

    /// `self'`.
    pub fn transpose(&self) -> AffineMat {
        AffineMat {
            rows: self.cols,
            cols: self.rows,
            entries: self
                .entries
                .iter()
                .map(|(&(i, j), e)| ((j, i), e.clone()))
                .collect(),
        }
    }

    /// `He(M) = M + M'` (square `M` only).
    pub fn he(&self) -> Result<AffineMat, IrError> {
        if !self.is_square() {
            return Err(IrError::NotSquare {
                op: "He",
                shape: shape(self),
            });
        }
        self.add(&self.transpose())
    }

    /// `trace(M) = sum_i M(i, i)` (square `M` only).
    pub fn trace(&self) -> Result<LinExpr, IrError> {
        if !self.is_square() {
            return Err(IrError::NotSquare {
                op: "trace",
                shape: shape(self),
            });
        }
        let mut t = LinExpr::default();
        for i in 0..self.rows {
            if let Some(e) = self.entries.get(&(i, i)) {
                t.add_scaled(e, 1.0);
            }
        }
        Ok(t)
    }

    /// Matrix product. At least one factor must be constant (otherwise the product
    /// is not affine: [`IrError::Bilinear`]). A `1 x 1` factor times any matrix is a
    /// scalar multiple.
    pub fn mul(&self, other: &AffineMat) -> Result<AffineMat, IrError> {
        if shape(self) == (1, 1) && shape(other) != (1, 1) {
            return other.scale_by(&self.entry(0, 0));
        }
        if shape(other) == (1, 1) && shape(self) != (1, 1) {
            return self.scale_by(&other.entry(0, 0));
        }
        if self.cols != other.rows {
            return Err(IrError::ShapeMismatch {
                op: "*",
                left: shape(self),
                right: shape(other),
            });
        }
        if self.is_constant() {
            Ok(other.left_mul_const(&self.constant_part()))
        } else if other.is_constant() {
            Ok(self.right_mul_const(&other.constant_part()))
        } else {
            Err(IrError::Bilinear)
        }
    }

    /// `C * self` for a constant `C` with `C.ncols() == self.rows()`.
    ///
    /// # Panics
    /// On an inner-dimension mismatch (a programmer error; [`Self::mul`] checks it).
    #[track_caller]
    pub fn left_mul_const(&self, c: &Mat<f64>) -> AffineMat {
        assert_eq!(c.ncols(), self.rows, "left_mul_const: inner dimensions");
        let mut out = AffineMat::zeros(c.nrows(), self.cols);
        for (&(k, j), e) in &self.entries {
            for i in 0..c.nrows() {
                let a = c[(i, k)];
                if a != 0.0 {
                    out.add_to(i, j, e, a);
                }
            }
        }
        out
    }

    /// `self * C` for a constant `C` with `C.nrows() == self.cols()`.
    ///
    /// # Panics
    /// On an inner-dimension mismatch (a programmer error; [`Self::mul`] checks it).
    #[track_caller]
    pub fn right_mul_const(&self, c: &Mat<f64>) -> AffineMat {
        assert_eq!(c.nrows(), self.cols, "right_mul_const: inner dimensions");
        let mut out = AffineMat::zeros(self.rows, c.ncols());
        for (&(i, k), e) in &self.entries {
            for j in 0..c.ncols() {
                let a = c[(k, j)];
                if a != 0.0 {
                    out.add_to(i, j, e, a);
                }
            }
        }
        out
    }

    /// Block matrix `[B00, B01, ...; B10, ...]`. Blocks in one block row share their
    /// row count, blocks in one block column their column count.
    pub fn block(blocks: &[Vec<AffineMat>]) -> Result<AffineMat, IrError> {
        let Some(first) = blocks.first() else {
            return Ok(AffineMat::zeros(0, 0));
        };
        let ncol_blocks = first.len();
        let mut col_widths = Vec::with_capacity(ncol_blocks);
        for b in first {
            col_widths.push(b.cols);
        }
        let mut total_rows = 0;
        let mut row_heights = Vec::with_capacity(blocks.len());
        for (bi, row) in blocks.iter().enumerate() {
            if row.len() != ncol_blocks {
                return Err(IrError::BlockLayout {
                    block_row: bi,
                    detail: format!("{} blocks, expected {}", row.len(), ncol_blocks),
                });
            }
            let h = row.first().map_or(0, |b| b.rows);
            for (bj, b) in row.iter().enumerate() {
                if b.rows != h || b.cols != col_widths[bj] {
                    return Err(IrError::BlockLayout {
                        block_row: bi,
                        detail: format!(
                            "block ({}, {}) is {}x{}, expected {}x{}",
                            bi + 1,
                            bj + 1,
                            b.rows,
                            b.cols,
                            h,
                            col_widths[bj]
                        ),
                    });
                }
            }
            row_heights.push(h);
            total_rows += h;
        }
        let total_cols: usize = col_widths.iter().sum();
        let mut out = AffineMat::zeros(total_rows, total_cols);
        let mut r0 = 0;
        for (bi, row) in blocks.iter().enumerate() {
            let mut c0 = 0;
            for (bj, b) in row.iter().enumerate() {
                for (&(i, j), e) in &b.entries {
                    out.entries.insert((r0 + i, c0 + j), e.clone());
                }
                c0 += col_widths[bj];
            }
            r0 += row_heights[bi];
        }
        Ok(out)
    }

    /// `[A, B, ...]` (same row counts).
    pub fn hcat(parts: &[AffineMat]) -> Result<AffineMat, IrError> {
        AffineMat::block(&[parts.to_vec()])
    }

    /// `[A; B; ...]` (same column counts).
    pub fn vcat(parts: &[AffineMat]) -> Result<AffineMat, IrError> {
        let rows: Vec<Vec<AffineMat>> = parts.iter().map(|p| vec![p.clone()]).collect();
        AffineMat::block(&rows)
    }

    /// Exact structural symmetry: square, and entry `(i, j)` equals entry `(j, i)` as
    /// an affine form (constants and coefficients within `tol` relative). Returns the
    /// first offending `(row, col)` (0-based, `row < col`) otherwise.
    pub fn check_symmetric(&self, tol: f64) -> Result<(), IrError> {
        if !self.is_square() {
            return Err(IrError::NotSquare {
                op: "symmetry check",
                shape: shape(self),
            });
        }
        let zero = LinExpr::default();
        for (&(i, j), e) in &self.entries {
            if i == j {
                continue;
            }
            let mirror = self.entries.get(&(j, i)).unwrap_or(&zero);
            if !e.approx_eq(mirror, tol) {
                let (r, c) = (i.min(j), i.max(j));
                return Err(IrError::NotSymmetric { row: r, col: c });
            }
        }
        Ok(())
    }

    /// [`Self::check_symmetric`] as a bool.
    pub fn is_symmetric(&self, tol: f64) -> bool {
        self.check_symmetric(tol).is_ok()
    }

    /// Largest scalar-unknown index used, if any.
    pub fn max_index(&self) -> Option<usize> {
        self.entries.values().filter_map(LinExpr::max_index).max()
    }
}

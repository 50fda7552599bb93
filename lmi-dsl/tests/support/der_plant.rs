//! The DER plant of the paper for the tests of program (20): its
//! linearisation, data sets generated from it, and the spec files.

#![allow(dead_code)] // each test file uses part of it

use faer::Mat;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// The text of `specs/NAME`.
pub fn spec(name: &str) -> String {
    let path = format!("{}/../specs/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The DER plant's linearisation (NOTES.md eq. 13) at the paper's equilibrium.
pub fn der_a_b() -> (Mat<f64>, Mat<f64>) {
    let (l, r, vg, wg) = (2.62e-3, 3.5, 380.0, 377.0);
    let (xe1, xe2) = (15.0, 10.0);
    let xe3 = f64::asin(-(r / vg) * xe2 - (l / vg) * xe1 * wg);
    let a = Mat::from_fn(3, 3, |i, j| match (i, j) {
        (0, 0) | (1, 1) => -r / l,
        (0, 1) => wg,
        (1, 0) => -wg,
        (0, 2) => vg / l * xe3.sin(),
        (1, 2) => -vg / l * xe3.cos(),
        _ => 0.0,
    });
    let b = Mat::from_fn(3, 2, |i, j| match (i, j) {
        (0, 0) => 1.0 / l,
        (0, 1) => xe2,
        (1, 1) => -xe1,
        (2, 1) => -1.0,
        _ => 0.0,
    });
    (a, b)
}

/// Data X1 = A X0 + B U0 + E D (SI units) with a remainder D of size `rem`
/// in the two current rows (the structure the spec assumes).
pub fn data(t: usize, rem: f64, seed: u64) -> BTreeMap<String, Mat<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (a, b) = der_a_b();
    let x0 = Mat::from_fn(3, t, |i, _| rng.gen_range(-1.0..1.0) * [2.0, 2.0, 0.02][i]);
    let u0 = Mat::from_fn(2, t, |i, _| rng.gen_range(-1.0..1.0) * [10.0, 5.0][i]);
    let d = Mat::from_fn(3, t, |i, _| {
        if i < 2 {
            rng.gen_range(-rem..=rem)
        } else {
            0.0
        }
    });
    let x1 = &a * &x0 + &b * &u0 + d;
    BTreeMap::from([("X1".into(), x1), ("X0".into(), x0), ("U0".into(), u0)])
}

/// The largest real part of the eigenvalues (NaN if they cannot be computed).
pub fn max_real_eigenvalue(m: &Mat<f64>) -> f64 {
    m.eigenvalues()
        .map(|e| e.iter().map(|z| z.re).fold(f64::MIN, f64::max))
        .unwrap_or(f64::NAN)
}

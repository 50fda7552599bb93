//! Test support: a stabilising state-feedback gain for the lumped model by
//! pole placement (Ackermann on u = f v), computed from the analytic A, B of
//! eq. (13) (`plant::lumped`), never hard-coded.

#![allow(dead_code, clippy::needless_range_loop)]

use der_app::params::PlantParams;
use der_app::plant::LumpedModel;
use der_app::sim::Gain;
use der_app::Equilibrium;

type M3 = [[f64; 3]; 3];

fn mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn mul_v(a: &M3, v: &[f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

fn shift(a: &M3, p: f64) -> M3 {
    let mut c = *a;
    for i in 0..3 {
        c[i][i] -= p;
    }
    c
}

fn det(a: &M3) -> f64 {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

fn inverse(a: &M3) -> M3 {
    let d = det(a);
    let mut inv = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let (r0, r1) = ((j + 1) % 3, (j + 2) % 3);
            let (c0, c1) = ((i + 1) % 3, (i + 2) % 3);
            inv[i][j] = (a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]) / d;
        }
    }
    inv
}

/// K (2 x 3) with the eigenvalues of A + B K at `poles` (real, rad/s):
/// u~ = f v, v = -k' x~, k' = e3' C^-1 phi(A), C = [b, A b, A^2 b], b = B f.
/// Returns K and the closed-loop matrix A + B K.
pub fn pole_placement(
    params: &PlantParams,
    eq: &Equilibrium,
    poles: [f64; 3],
    f: [f64; 2],
) -> (Gain, M3) {
    let (a, b2) = LumpedModel::new(*params).linearize(&eq.xe, &eq.ue);
    let b = [0, 1, 2].map(|i| b2[i][0] * f[0] + b2[i][1] * f[1]);
    let ab = mul_v(&a, &b);
    let aab = mul_v(&a, &ab);
    let ctrb = [0, 1, 2].map(|i| [b[i], ab[i], aab[i]]);
    assert!(det(&ctrb).abs() > 1e-9, "(A, B f) must be controllable");
    let phi = mul(
        &mul(&shift(&a, poles[0]), &shift(&a, poles[1])),
        &shift(&a, poles[2]),
    );
    let ci = inverse(&ctrb);
    let k: [f64; 3] = [0, 1, 2].map(|j| (0..3).map(|m| ci[2][m] * phi[m][j]).sum());
    let gain: Gain = [k.map(|v| -f[0] * v), k.map(|v| -f[1] * v)];
    let mut acl = a;
    for i in 0..3 {
        for j in 0..3 {
            acl[i][j] += b2[i][0] * gain[0][j] + b2[i][1] * gain[1][j];
        }
    }
    (gain, acl)
}

/// det(s I - M) at real s (zero at an eigenvalue).
pub fn char_poly(m: &M3, s: f64) -> f64 {
    det(&shift(m, s))
}

/// The DER's state feedback for the microgrid tests: poles -300, -800, -1500
/// at the equilibrium of the microgrid's initial P, Q references.
pub fn microgrid_controller(cfg: &der_app::params::Config) -> der_app::sim::StateFeedback {
    let mp = &cfg.microgrid;
    let eq = der_app::equilibrium::from_power(&cfg.plant, mp.p0, mp.q0).expect("equilibrium");
    let (k, _) = pole_placement(&cfg.plant, &eq, [-300.0, -800.0, -1500.0], [1.0, 1.0]);
    der_app::sim::StateFeedback {
        nominal: cfg.plant,
        target: eq,
        gain: Some(k),
    }
}

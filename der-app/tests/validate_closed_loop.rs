//! Closed-loop validation of a gain K on the nonlinear plant.

mod validate_support;

use der_app::num::eig;
use der_app::plant::LumpedModel;
use der_app::sim::SimStatus;
use der_app::validate::{closed_loop_eigenvalues, validate, ValidationScenario};
use der_app::{equilibrium, Config};
use faer::{c64, Mat};
use validate_support::{coarse_config, lqr_gain};

#[test]
fn lqr_gain_settles_on_the_nonlinear_plant() {
    let cfg = coarse_config();
    let k = lqr_gain(&cfg);
    let eq = equilibrium::from_currents(&cfg.plant, 15.0, 10.0).expect("eq");
    let (a, b) = LumpedModel::new(cfg.plant).linearize(&eq.xe, &eq.ue);
    let ev = closed_loop_eigenvalues(&a, &b, &k);
    println!("K = {k:?}\neig(A+BK) = {ev:?}");
    assert!(ev.iter().all(|e| e.re < 0.0), "{ev:?}");
    for sc in [
        ValidationScenario::startup(0.3),
        ValidationScenario::step(0.4, 20.0, 5.0),
    ] {
        let r = validate(&cfg, &k, &sc).expect("runs");
        println!("{}: {} {:#?}", sc.name, r.status, r.segments.last());
        assert_eq!(r.status, SimStatus::Completed);
        let ts = r.settling_time().expect("settles");
        // Measured 3 ms (startup) and 6 ms (step) for this LQR gain.
        assert!(ts > 0.0 && ts < 0.02, "{ts}");
        let last = r.segments.last().expect("segment");
        for c in &last.channels {
            assert!(c.steady_state_error < last.band, "{c:?}");
        }
    }
    let _ = Config::default();
}

#[test]
fn eigenvalues_of_3x3_matrices() {
    let eig3 = |m: &[[f64; 3]; 3]| eig(Mat::from_fn(3, 3, |i, j| m[i][j]));
    // Block diag(rotation-like 2x2 with eigenvalues -1 +- 2j, -5), then a
    // similarity transform to mix the blocks.
    let d = [[-1.0, 2.0, 0.0], [-2.0, -1.0, 0.0], [0.0, 0.0, -5.0]];
    let t = [[1.0, 2.0, 0.0], [0.0, 1.0, 3.0], [1.0, 0.0, 1.0]];
    // inverse of t (det = 7)
    let ti = [
        [1.0 / 7.0, -2.0 / 7.0, 6.0 / 7.0],
        [3.0 / 7.0, 1.0 / 7.0, -3.0 / 7.0],
        [-1.0 / 7.0, 2.0 / 7.0, 1.0 / 7.0],
    ];
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                for l in 0..3 {
                    m[i][j] += t[i][k] * d[k][l] * ti[l][j];
                }
            }
        }
    }
    let ev = eig3(&m);
    assert!((ev[0].re + 5.0).abs() < 1e-9 && ev[0].im == 0.0, "{ev:?}");
    assert!(
        (ev[1].re + 1.0).abs() < 1e-9 && (ev[1].im + 2.0).abs() < 1e-9,
        "{ev:?}"
    );
    assert!(
        (ev[2].re + 1.0).abs() < 1e-9 && (ev[2].im - 2.0).abs() < 1e-9,
        "{ev:?}"
    );
    // Real distinct eigenvalues of a triangular matrix.
    let ev = eig3(&[[-3.0, 1.0, 7.0], [0.0, 2.0, 4.0], [0.0, 0.0, -1336.0]]);
    assert!((ev[0].re + 1336.0).abs() < 1e-9 && (ev[1].re + 3.0).abs() < 1e-9);
    assert!((ev[2].re - 2.0).abs() < 1e-9);
    // Non-finite entries give NaN, which no stability test accepts.
    let ev = eig3(&[[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert!(ev.iter().all(|z| z.re.is_nan()), "{ev:?}");
}

#[test]
fn divergence_is_reported_not_assumed_away() {
    // A gain that makes A + BK unstable: the run reports where it left.
    let cfg = coarse_config();
    let k = [[50.0, 0.0, 0.0], [0.0, 0.0, 0.0]];
    let r = validate(&cfg, &k, &ValidationScenario::startup(0.2)).expect("runs");
    assert!(r.diverged(), "{}", r.status);
    assert_eq!(r.settling_time(), None);
    assert!(!r.segments[0].completed);
}

/// A + B K of the paper's program (20) K at the default set-point (summed
/// by hand) and its eigenvalues by `closed_loop_eigenvalues` (faer).
fn papers_closed_loop() -> ([[f64; 3]; 3], [c64; 3]) {
    let cfg = Config::default();
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)
        .expect("equilibrium");
    let (a, b) = LumpedModel::new(cfg.plant).linearize(&eq.xe, &eq.ue);
    let k = [
        [-8.101786e-1, -1.514009e1, -1.596893e3],
        [2.238343e2, 7.460032e2, 8.635831e4],
    ];
    let ev = closed_loop_eigenvalues(&a, &b, &k);
    let mut m = a;
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] += b[i][0] * k[0][j] + b[i][1] * k[1][j];
        }
    }
    (m, ev)
}

#[test]
fn eigenvalues_spanning_four_decades_match_the_characteristic_polynomial() {
    // A + B K of the paper's program (20) K at the default set-point: the
    // eigenvalues span -98191 to -17 (they were computed from the
    // characteristic cubic before faer; printed -98191.818, -81.700, -17.485).
    let (m, ev) = papers_closed_loop();
    let tr = m[0][0] + m[1][1] + m[2][2];
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    assert!(ev.iter().all(|e| e.im == 0.0), "{ev:?}");
    let sum: f64 = ev.iter().map(|e| e.re).sum();
    let prod: f64 = ev.iter().map(|e| e.re).product();
    assert!((sum - tr).abs() <= 1e-9 * tr.abs(), "{sum} vs trace {tr}");
    assert!(
        (prod - det).abs() <= 1e-6 * det.abs(),
        "{prod} vs det {det}"
    );
    for (e, printed) in ev.iter().zip([-98191.818, -81.700, -17.485]) {
        // K above is rounded to 7 digits, so allow 1e-6 relative.
        assert!(
            (e.re - printed).abs() < 1e-6 * printed.abs() + 2e-3,
            "{ev:?}"
        );
    }
}

/// faer's eigenvalues of the paper's A + B K (spanning -98191 to -17)
/// against a reference computed without faer: each real root of the
/// characteristic cubic det(lambda I - M), refined by Newton's method in
/// f64 from faer's value, and the residual of each eigenvalue as
/// sigma_min(M - lambda I) relative to ||M||.
#[test]
fn eigenvalues_spanning_four_decades_match_a_reference() {
    let (m, ev) = papers_closed_loop();
    // p(l) = l^3 - c2 l^2 + c1 l - c0 (trace, sum of principal 2x2 minors, det).
    let c2 = m[0][0] + m[1][1] + m[2][2];
    let minor = |i: usize, j: usize| m[i][i] * m[j][j] - m[i][j] * m[j][i];
    let c1 = minor(0, 1) + minor(0, 2) + minor(1, 2);
    let c0 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let p = |l: f64| ((l - c2) * l + c1) * l - c0;
    let dp = |l: f64| (3.0 * l - 2.0 * c2) * l + c1;
    let norm = Mat::from_fn(3, 3, |i, j| m[i][j]).norm_l2();
    for z in &ev {
        assert_eq!(z.im, 0.0, "{ev:?}");
        let mut l = z.re;
        for _ in 0..50 {
            let step = p(l) / dp(l);
            l -= step;
            if step.abs() <= 1e-15 * l.abs() {
                break;
            }
        }
        assert!(
            (z.re - l).abs() <= 1e-9 * l.abs(),
            "faer {} vs the cubic's root {l}",
            z.re
        );
        let shifted = Mat::from_fn(3, 3, |i, j| m[i][j] - if i == j { z.re } else { 0.0 });
        let s = shifted.singular_values().expect("svd");
        let smin = s.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(smin <= 1e-12 * norm, "sigma_min {smin} for {}", z.re);
    }
    // The three roots are distinct: -98191.8, -81.7, -17.5.
    assert!(
        ev[0].re < -9.8e4
            && (-82.0..-81.0).contains(&ev[1].re)
            && (-18.0..-17.0).contains(&ev[2].re),
        "{ev:?}"
    );
}

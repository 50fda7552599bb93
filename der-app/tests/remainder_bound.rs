//! The data-only test of the remainder bound on synthetic data with a known
//! remainder: X1 = A X0 + B U0 + R.

use der_app::design::remainder::{
    certification, gram, lambda_max, paper_dr, remainder_test, remainder_test_design,
    true_remainder, Certification, Scaling, Verdict,
};
use der_app::{design_data, Config, Matrix};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

struct Synthetic {
    x1: Matrix,
    x0: Matrix,
    u0: Matrix,
    r: Matrix,
    a: Matrix,
    b: Matrix,
}

fn random(rng: &mut ChaCha8Rng, rows: usize, cols: usize, s: f64) -> Matrix {
    let mut m = Matrix::zeros(rows, cols);
    for i in 0..rows {
        for j in 0..cols {
            m.set(i, j, s * rng.gen_range(-1.0..1.0));
        }
    }
    m
}

/// Random A, B, X0, U0 and a remainder R = [D; delta_row * d] (D 2 x T of
/// size `rem`, the delta row of size `rem_delta`).
fn synthetic(seed: u64, t: usize, rem: f64, rem_delta: f64) -> Synthetic {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let a = random(&mut rng, 3, 3, 1000.0);
    let b = random(&mut rng, 3, 2, 400.0);
    let x0 = random(&mut rng, 3, t, 1.0);
    let u0 = random(&mut rng, 2, t, 10.0);
    let mut r = random(&mut rng, 3, t, rem);
    for j in 0..t {
        r.set(2, j, rem_delta * rng.gen_range(-1.0..1.0));
    }
    let zero = Matrix::zeros(3, t);
    // X1 = A X0 + B U0 + R: true_remainder(0 - ...) = -(A X0 + B U0).
    let lin = true_remainder(&zero, &x0, &u0, &a, &b);
    let mut x1 = r.clone();
    for i in 0..3 {
        for j in 0..t {
            x1.set(i, j, r.get(i, j) - lin.get(i, j));
        }
    }
    Synthetic {
        x1,
        x0,
        u0,
        r,
        a,
        b,
    }
}

fn truth(s: &Synthetic) -> f64 {
    lambda_max(gram(&s.r)).expect("eigenvalues")
}

#[test]
fn lower_bound_never_exceeds_the_true_remainder() {
    for seed in 0..20 {
        let t = 6 + (seed as usize * 7) % 60;
        let s = synthetic(seed, t, 50.0, 0.0);
        let rt = remainder_test(&s.x1, &s.x0, &s.u0, paper_dr(1.0)).expect("test");
        let tr = truth(&s);
        assert!(
            rt.lower_bound <= tr * (1.0 + 1e-9),
            "seed {seed}: {} > {tr}",
            rt.lower_bound
        );
        assert_eq!(rt.rank_w0, 5);
        assert_eq!(rt.complement_dim, t - 5);
        // The remainder found from data is the true one with A, B analytic.
        let r2 = true_remainder(&s.x1, &s.x0, &s.u0, &s.a, &s.b);
        assert!((lambda_max(gram(&r2)).expect("eigenvalues") - tr).abs() <= 1e-6 * tr);
        // With many samples the projected part is most of the remainder.
        if t >= 40 {
            assert!(
                rt.lower_bound > 0.3 * tr,
                "seed {seed}: {} vs {tr}",
                rt.lower_bound
            );
        }
    }
}

#[test]
fn verdict_and_smallest_scaling_behave() {
    let s = synthetic(7, 50, 20.0, 0.0);
    let tr = truth(&s);
    // A bound that holds: DR DR' = (1.01 lambda_max(R R')) E E' >= R R'.
    let ok = remainder_test(&s.x1, &s.x0, &s.u0, paper_dr((1.01 * tr).sqrt())).expect("test");
    assert_eq!(ok.verdict, Verdict::Consistent, "{}", ok.describe());
    // A bound far too small: the data prove it false.
    let small = remainder_test(&s.x1, &s.x0, &s.u0, paper_dr(1e-2 * tr.sqrt())).expect("test");
    assert_eq!(
        small.verdict,
        Verdict::FalsifiedByTheData,
        "{}",
        small.describe()
    );
    let Scaling::Finite { s: factor } = small.smallest_scaling else {
        panic!("finite scaling expected: {}", small.describe());
    };
    assert!(factor > 1.0);
    // s DR is just not falsified, 0.99 s DR is.
    let scale = 1e-2 * tr.sqrt();
    let at =
        remainder_test(&s.x1, &s.x0, &s.u0, paper_dr(factor * scale * (1.0 + 1e-6))).expect("test");
    assert_eq!(at.verdict, Verdict::Consistent, "{}", at.describe());
    let below = remainder_test(&s.x1, &s.x0, &s.u0, paper_dr(0.99 * factor * scale)).expect("test");
    assert_eq!(below.verdict, Verdict::FalsifiedByTheData);
    // The scaled bound never exceeds the truth's: s^2 lambda(DR DR') <= lambda_max(R R').
    assert!(factor * factor * scale * scale <= tr * (1.0 + 1e-9));
}

#[test]
fn remainder_in_the_delta_row_is_outside_the_structured_bound() {
    let s = synthetic(3, 50, 20.0, 5.0);
    let rt = remainder_test(&s.x1, &s.x0, &s.u0, paper_dr(1e6)).expect("test");
    assert!(
        matches!(rt.smallest_scaling, Scaling::Infinite { .. }),
        "{}",
        rt.describe()
    );
    assert_eq!(rt.verdict, Verdict::FalsifiedByTheData, "{}", rt.describe());
    assert!(rt.describe().contains("infinite"));
    // An unstructured DR (n x n) covers it.
    let full = Matrix::from_rows(&[[1e3, 0.0, 0.0], [0.0, 1e3, 0.0], [0.0, 0.0, 1e3]]);
    let rt = remainder_test(&s.x1, &s.x0, &s.u0, &full).expect("test");
    assert_eq!(rt.verdict, Verdict::Consistent, "{}", rt.describe());
    assert!(matches!(rt.smallest_scaling, Scaling::Finite { .. }));
}

#[test]
fn linear_data_have_no_remainder_to_find() {
    let s = synthetic(5, 30, 0.0, 0.0);
    let rt = remainder_test(&s.x1, &s.x0, &s.u0, paper_dr(1e-6)).expect("test");
    assert_eq!(rt.verdict, Verdict::Consistent, "{}", rt.describe());
    // Rounding of entries near 1e4 only.
    assert!(rt.lower_bound < 1e-12, "{}", rt.describe());
}

#[test]
fn too_few_samples_carry_no_information() {
    let s = synthetic(2, 5, 20.0, 0.0);
    let rt = remainder_test(&s.x1, &s.x0, &s.u0, paper_dr(1e-6)).expect("test");
    assert_eq!(rt.complement_dim, 0);
    assert_eq!(rt.lower_bound, 0.0);
    assert!(rt.describe().contains("no information"));
}

#[test]
fn shape_and_value_errors_are_reported() {
    let s = synthetic(1, 10, 1.0, 0.0);
    let bad = Matrix::zeros(2, 2);
    let e = remainder_test(&s.x1, &s.x0, &s.u0, &bad).expect_err("DR rows");
    assert!(e.to_string().contains("DR has 2 rows"), "{e}");
    let mut x1 = s.x1.clone();
    x1.set(1, 4, f64::NAN);
    let e = remainder_test(&x1, &s.x0, &s.u0, paper_dr(1.0)).expect_err("NaN");
    assert!(
        e.to_string()
            .contains("X1 has a non-finite entry at (1, 4)"),
        "{e}"
    );
}

#[test]
fn default_experiment_falsifies_the_papers_unit_bound() {
    // The paper's DR = E (DD = I, SI units) against the default data.
    let data = design_data(&Config::default()).expect("experiment");
    let rt = remainder_test_design(&data, paper_dr(1.0)).expect("test");
    println!("{}", rt.describe());
    let tr = rt.true_remainder.expect("simulation");
    assert!(rt.lower_bound <= tr * (1.0 + 1e-9));
    assert_eq!(rt.verdict, Verdict::FalsifiedByTheData);
    assert!(tr > 1.0, "{tr}");
    // A solver certificate for this bound is not a stability certificate.
    assert_eq!(
        certification(true, &rt),
        Certification::CertifiedForAFalsifiedBound
    );
    assert!(certification(true, &rt)
        .to_string()
        .starts_with("NOT certified"));
    // The smallest unfalsified structured bound: s DD.
    let Scaling::Finite { s } = rt.smallest_scaling else {
        panic!("{}", rt.describe());
    };
    let ok = remainder_test_design(&data, paper_dr(s * 1.001)).expect("test");
    assert_eq!(certification(true, &ok), Certification::Certified);
    assert_eq!(certification(false, &ok), Certification::NotCertified);
}

/// A remainder in the row space of [X0; U0] (R = G X0) is invisible to the
/// data (X1 Pi X1' does not see it): the test says consistent, and only the
/// simulation's true R shows that the assumed set is wrong.
#[test]
fn a_remainder_the_data_cannot_see_is_reported_from_the_true_r() {
    let s = synthetic(11, 40, 0.0, 0.0);
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let mut g = random(&mut rng, 3, 3, 50.0);
    for j in 0..3 {
        g.set(2, j, 0.0);
    }
    // X1 = A X0 + B U0 + G X0: the same data as the plant (A + G, B).
    let zero = Matrix::zeros(3, 40);
    let gx0 = true_remainder(&zero, &s.x0, Matrix::zeros(2, 40), &g, Matrix::zeros(3, 2));
    let mut x1 = s.x1.clone();
    for i in 0..3 {
        for j in 0..40 {
            x1.set(i, j, s.x1.get(i, j) - gx0.get(i, j));
        }
    }
    let dr = paper_dr(1.0);
    let mut t = remainder_test(&x1, &s.x0, &s.u0, &dr).expect("test");
    assert_eq!(t.verdict, Verdict::Consistent, "{t:?}");
    let r = true_remainder(&x1, &s.x0, &s.u0, &s.a, &s.b);
    t.set_true_remainder(&r, &dr).expect("eigenvalues");
    assert!(t.true_remainder_outside(), "{t:?}");
    assert!(
        t.describe().contains("NO, the true remainder is outside"),
        "{}",
        t.describe()
    );
}

//! The check of the user's `for all` constraint at an uncertainty the user
//! binds (`--data R=...`, or the inner D of `uncertain R = E * D`): the
//! robust constraint of specs/der_program20.lmi is re-evaluated at that R,
//! with the set membership of R reported as a note.

use faer::Mat;
use lmi_dsl::program::{Program, ProgramError, SolveOptions, Solved};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

fn spec() -> String {
    let path = format!("{}/../specs/der_program20.lmi", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A stable 3-state plant's data X1 = A X0 + B U0 + E D, with |D| <= 0.1.
fn data(t: usize, seed: u64) -> BTreeMap<String, Mat<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let a = Mat::from_fn(3, 3, |i, j| match (i, j) {
        (0, 0) | (1, 1) => -2.0,
        (0, 1) => 1.0,
        (1, 0) => -1.0,
        (2, 2) => -0.5,
        (0, 2) => 0.3,
        _ => 0.0,
    });
    let b = Mat::from_fn(3, 2, |i, j| if i == j { 1.0 } else { 0.1 });
    let x0 = Mat::from_fn(3, t, |_, _| rng.gen_range(-1.0..1.0));
    let u0 = Mat::from_fn(2, t, |_, _| rng.gen_range(-1.0..1.0));
    let d = Mat::from_fn(
        3,
        t,
        |i, _| {
            if i < 2 {
                rng.gen_range(-0.1..0.1)
            } else {
                0.0
            }
        },
    );
    let x1 = &a * &x0 + &b * &u0 + d;
    BTreeMap::from([("X1".into(), x1), ("X0".into(), x0), ("U0".into(), u0)])
}

/// Orthonormal rows V (2 x t): V V' = I, so R = E * dr * V is an extreme
/// point of the set { E D : D D' <= dr^2 I }.
fn orthonormal_rows(t: usize, seed: u64) -> Mat<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let g = Mat::from_fn(t, 2, |_, _| rng.gen_range(-1.0..1.0));
    let q = g.qr().compute_thin_Q();
    q.transpose().to_owned()
}

fn solve_with(extra: &[(&str, Mat<f64>)], dr: f64) -> Result<Solved, ProgramError> {
    let mut d = data(20, 7);
    for (k, v) in extra {
        d.insert(k.to_string(), v.clone());
    }
    let p = Program::from_text("der_program20.lmi", &spec(), 1e-6).expect("spec");
    p.solve(
        d,
        BTreeMap::from([("dr".to_string(), dr)]),
        &SolveOptions::default(),
    )
}

fn e_times(v: &Mat<f64>, scale: f64) -> Mat<f64> {
    Mat::from_fn(
        3,
        v.ncols(),
        |i, j| if i < 2 { scale * v[(i, j)] } else { 0.0 },
    )
}

fn at_bound(s: &Solved) -> Vec<&lmi_dsl::check::ConstraintCheck> {
    s.outcome
        .report
        .constraints
        .iter()
        .filter(|c| c.text.contains("[at the bound"))
        .collect()
}

#[test]
fn robust_constraint_holds_at_an_extreme_remainder_of_the_set() {
    let dr = 0.2;
    let r = e_times(&orthonormal_rows(20, 1), dr);
    let s = solve_with(&[("R", r)], dr).expect("solve");
    assert!(s.certified(), "failures: {:?}", s.failures());
    let checks = at_bound(&s);
    assert_eq!(checks.len(), 1, "one robust constraint at R");
    assert!(
        checks[0].text.starts_with("stability"),
        "{}",
        checks[0].text
    );
    assert!(checks[0].passed && checks[0].slack > 0.0, "{:?}", checks[0]);
    let notes = &s.outcome.report.notes;
    assert!(
        notes.iter().any(|n| n.starts_with("R is inside")),
        "{notes:?}"
    );
    // The design itself does not depend on R: the same K as without it.
    let plain = solve_with(&[], dr).expect("solve");
    let (k1, k0) = (
        s.output("K").unwrap().unwrap(),
        plain.output("K").unwrap().unwrap(),
    );
    assert!((&k1 - &k0).norm_max() <= 1e-9 * (1.0 + k0.norm_max()));
}

#[test]
fn binding_the_inner_uncertainty_instantiates_r_as_e_times_d() {
    let dr = 0.2;
    let d = orthonormal_rows(20, 2) * faer::Scale(dr);
    let s = solve_with(&[("D", d)], dr).expect("solve");
    assert!(s.certified(), "failures: {:?}", s.failures());
    assert_eq!(at_bound(&s).len(), 1);
    assert!(s
        .outcome
        .report
        .notes
        .iter()
        .any(|n| n.starts_with("D is inside")));
}

#[test]
fn a_remainder_outside_the_set_that_breaks_the_constraint_is_not_certified() {
    // R = X1 - X0 gives (X1 - R) Y = X0 Y = P > 0, so He(P) + omega I > 0:
    // the constraint fails at this R, which is outside the set (third row).
    let d = data(20, 7);
    let r = &d["X1"] - &d["X0"];
    let s = solve_with(&[("R", r)], 0.2).expect("solve");
    assert!(!s.certified());
    let checks = at_bound(&s);
    assert_eq!(checks.len(), 1);
    assert!(!checks[0].passed, "{:?}", checks[0]);
    assert!(
        s.failures()
            .iter()
            .any(|f| f.contains("[at the bound R]") && f.contains("outside its declared set")),
        "{:?}",
        s.failures()
    );
    assert!(s
        .outcome
        .report
        .notes
        .iter()
        .any(|n| n.starts_with("R is OUTSIDE")));
}

#[test]
fn a_bound_remainder_of_the_wrong_shape_names_the_constraint() {
    let r = Mat::<f64>::zeros(3, 7);
    let e = solve_with(&[("R", r)], 0.2).err().expect("an error");
    let msg = e.to_string();
    assert!(msg.contains("der_program20.lmi:"), "{msg}");
    assert!(msg.contains("3 x 7") || msg.contains("3x7"), "{msg}");
}

#[test]
fn binding_both_r_and_d_is_an_error() {
    let v = orthonormal_rows(20, 3);
    let e = solve_with(&[("R", e_times(&v, 0.1)), ("D", v)], 0.2)
        .err()
        .expect("an error");
    assert!(e.to_string().contains("both bound"), "{e}");
}

#[test]
fn lmi_solve_reports_the_check_at_the_bound_r() {
    let dir = std::env::temp_dir().join(format!("lmi-bound-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut d = data(20, 7);
    let r = &d["X1"] - &d["X0"];
    d.insert("R".into(), r);
    let json = |m: &Mat<f64>| {
        let rows: Vec<String> = (0..m.nrows())
            .map(|i| {
                let row: Vec<String> = (0..m.ncols()).map(|j| format!("{:e}", m[(i, j)])).collect();
                format!("[{}]", row.join(","))
            })
            .collect();
        format!("[{}]", rows.join(","))
    };
    let body: Vec<String> = d
        .iter()
        .map(|(k, v)| format!("\"{k}\": {}", json(v)))
        .collect();
    let file = dir.join("data.json");
    std::fs::write(&file, format!("{{{}}}", body.join(",\n"))).unwrap();
    let spec = format!("{}/../specs/der_program20.lmi", env!("CARGO_MANIFEST_DIR"));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_lmi"))
        .args(["solve", &spec, "--data"])
        .arg(&file)
        .args(["--param", "dr=0.2"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(4), "{stdout}");
    assert!(stdout.contains("[FAIL] stability"), "{stdout}");
    assert!(stdout.contains("[at the bound R]"), "{stdout}");
    assert!(
        stdout.contains("note: R is OUTSIDE its declared set"),
        "{stdout}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

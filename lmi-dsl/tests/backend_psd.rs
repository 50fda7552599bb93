//! Small semidefinite problems built directly in the IR, solved and checked.

use faer::{Mat, Side};
use lmi_dsl::check::CheckTolerances;
use lmi_dsl::ir::{
    AffineMat, ConstraintKind, LinExpr, Objective, Origin, Output, OutputExpr, Problem, VarKind,
};
use lmi_dsl::pipeline::{solve_checked, Outcome};
use lmi_dsl::solve::{SolveStatus, SolverSettings};

fn run(p: &Problem) -> Outcome {
    solve_checked(
        p,
        p,
        &SolverSettings::default(),
        &CheckTolerances::default(),
        true,
    )
    .expect("compiles")
}

fn mat(rows: &[&[f64]]) -> Mat<f64> {
    Mat::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

/// `minimize t  s.t.  A <= t I` (its value is lambda_max(A)).
fn lambda_max_problem(a: &Mat<f64>) -> Problem {
    let mut p = Problem::new();
    let t = p.add_variable("t", VarKind::Scalar, Origin::default());
    let ti = AffineMat::identity(a.nrows())
        .scale_by(&p.variable(t).as_affine().entry(0, 0))
        .unwrap();
    p.add_constraint(
        ConstraintKind::PsdLe,
        AffineMat::from_constant(a).sub(&ti).unwrap(),
        0.0,
        Origin::text("A <= t I"),
    );
    p.objective = Objective::Minimize(LinExpr::unknown(0, 1.0), Origin::default());
    p
}

/// min t s.t. A <= t I  gives lambda_max(A).
#[test]
fn largest_eigenvalue_by_sdp() {
    let a = mat(&[
        &[2.0, -1.0, 0.5, 0.0],
        &[-1.0, 3.0, 0.2, 1.0],
        &[0.5, 0.2, -1.0, 0.3],
        &[0.0, 1.0, 0.3, 0.5],
    ]);
    let want = *a
        .self_adjoint_eigenvalues(Side::Lower)
        .unwrap()
        .last()
        .unwrap();
    let p = lambda_max_problem(&a);
    let out = run(&p);
    assert_eq!(out.result.status, SolveStatus::Solved);
    assert!(out.report.certified, "{:?}", out.report.failures);
    let f = out.objective(&p).unwrap();
    assert!((f - want).abs() <= 1e-7 * want.abs(), "{f} vs {want}");
    // the LMI is active: its max eigenvalue is ~0
    assert!(out.report.constraints[0].value.abs() < 1e-6);
}

/// Lyapunov: find P >= I with A'P + PA <= -I.
fn lyapunov(a: &Mat<f64>) -> (Problem, Outcome) {
    let n = a.nrows();
    let mut p = Problem::new();
    let pv = p.add_variable("P", VarKind::Sym(n), Origin::text("var P"));
    let pm = p.variable(pv).as_affine();
    let ap = pm.left_mul_const(&a.transpose().to_owned());
    let lyap = ap.add(&ap.transpose()).unwrap();
    p.add_constraint(
        ConstraintKind::PsdLe,
        lyap.add(&AffineMat::identity(n)).unwrap(),
        0.0,
        Origin::text("A'P + PA <= -I"),
    );
    p.add_constraint(
        ConstraintKind::PsdGe,
        pm.sub(&AffineMat::identity(n)).unwrap(),
        0.0,
        Origin::text("P >= I"),
    );
    let out = run(&p);
    (p, out)
}

#[test]
fn lyapunov_stable_is_feasible_and_certified() {
    let a = mat(&[&[0.0, 1.0, 0.0], &[0.0, 0.0, 1.0], &[-6.0, -11.0, -6.0]]); // poles -1, -2, -3
    let (p, out) = lyapunov(&a);
    assert_eq!(out.result.status, SolveStatus::Solved);
    assert!(out.report.certified, "{:?}", out.report.failures);
    assert!(out.objective(&p).is_none());
    // independent check of the returned P
    let pval = p.variables[0].value(&out.result.x);
    let l = a.transpose() * &pval + &pval * &a;
    let ev = l.self_adjoint_eigenvalues(Side::Lower).unwrap();
    assert!(*ev.last().unwrap() <= -1.0 + 1e-6, "{ev:?}");
}

#[test]
fn lyapunov_unstable_is_infeasible() {
    let a = mat(&[&[0.5, 1.0], &[0.0, -1.0]]);
    let (_, out) = lyapunov(&a);
    assert!(
        out.result.status.is_primal_infeasible(),
        "{:?}",
        out.result.status
    );
    assert!(out.report.certified, "{:?}", out.report.failures);
    assert_eq!(
        lmi_dsl::report::exit_code(&out),
        lmi_dsl::report::EXIT_INFEASIBLE
    );
}

/// Bounded-real lemma for G(s) = c / (s + a): the H-infinity norm is c / a.
/// min g s.t. [2 a(-p), p b, c; p b, -g, 0; c, 0, -g] <= 0, p > 0.
#[test]
fn hinf_norm_first_order() {
    let (a, b, c) = (-2.0, 1.0, 3.0); // |G|_inf = 1.5
    let mut p = Problem::new();
    let pv = p.add_variable("P", VarKind::Sym(1), Origin::default());
    let gv = p.add_variable("g", VarKind::Scalar, Origin::default());
    let pm = p.variable(pv).as_affine();
    let gm = p.variable(gv).as_affine();
    let s = |v: f64| AffineMat::from_constant(&mat(&[&[v]]));
    let blk = AffineMat::block(&[
        vec![pm.scale(2.0 * a), pm.scale(b), s(c)],
        vec![pm.scale(b), gm.neg(), s(0.0)],
        vec![s(c), s(0.0), gm.neg()],
    ])
    .unwrap();
    p.add_constraint(ConstraintKind::PsdLe, blk, 0.0, Origin::text("BRL"));
    p.add_constraint(
        ConstraintKind::PsdGe,
        pm.clone(),
        1e-8,
        Origin::text("P > 0"),
    );
    p.objective = Objective::Minimize(gm.entry(0, 0), Origin::default());
    p.outputs.push(Output {
        name: "invP".into(),
        expr: OutputExpr::Inv(Box::new(OutputExpr::Affine(pm.clone()))),
        origin: Origin::default(),
    });
    let out = run(&p);
    assert!(out.report.certified, "{:?}", out.report.failures);
    let f = out.objective(&p).unwrap();
    assert!((f - 1.5).abs() <= 1e-6 * 1.5, "{f}");
    let outs = out.output_values(&p);
    let pval = out.result.x[0];
    let inv = outs[0].1.as_ref().unwrap();
    assert!((inv[(0, 0)] * pval - 1.0).abs() < 1e-9);
}

/// A check that cannot pass (gap tolerance below rounding) is retried on the
/// equilibrated problem and with every fallback setting, reported, and the result is "solved but not certified" (exit 4).
#[test]
fn failed_check_is_retried_and_reported() {
    let a = mat(&[&[1.0, 0.3], &[0.3, -2.0]]);
    let p = lambda_max_problem(&a);
    let tol = CheckTolerances {
        gap: 1e-300,
        ..CheckTolerances::default()
    };
    let settings = SolverSettings::default();
    let out = solve_checked(&p, &p, &settings, &tol, true).unwrap();
    // first attempt, the same on the equilibrated problem, then the fallbacks
    let expected_attempts = 2 + lmi_dsl::pipeline::fallback_settings(&settings).len();
    assert_eq!(out.attempts.len(), expected_attempts);
    assert!(out
        .attempts
        .iter()
        .all(|a| !a.certified && a.failures.iter().any(|f| f.contains("duality gap"))));
    assert!(out.attempts[1].settings.contains("prescale=equilibrated"));
    assert!(out.attempts[2].settings.contains("chordal=false"));
    assert!(!out.report.certified);
    assert_eq!(
        lmi_dsl::report::exit_code(&out),
        lmi_dsl::report::EXIT_NOT_CERTIFIED
    );
    let json = lmi_dsl::report::to_json(&p, &out, &[]);
    assert_eq!(json["certified"], false);
    assert_eq!(
        json["attempts"].as_array().unwrap().len(),
        expected_attempts
    );
    // without retry: one attempt
    let once = solve_checked(&p, &p, &settings, &tol, false).unwrap();
    assert_eq!(once.attempts.len(), 1);
}

/// The JSON report has the fields the CLI promises.
#[test]
fn json_report_fields() {
    let a = mat(&[&[0.0, 1.0], &[-2.0, -3.0]]);
    let (p, out) = lyapunov(&a);
    let j = lmi_dsl::report::to_json(&p, &out, &[("parse", 0.0)]);
    assert_eq!(j["status"], "solved");
    assert_eq!(j["certified"], true);
    assert!(
        j.get("objective").is_none(),
        "feasibility problem has no objective"
    );
    assert_eq!(j["variables"]["P"].as_array().unwrap().len(), 2);
    let checks = j["checks"].as_array().unwrap();
    assert_eq!(checks.len(), 2);
    assert_eq!(checks[0]["text"], "A'P + PA <= -I");
    assert_eq!(checks[0]["passed"], true);
    for k in ["parse", "compile", "solve", "check"] {
        assert!(j["timings"][k].is_number(), "{k}");
    }
}

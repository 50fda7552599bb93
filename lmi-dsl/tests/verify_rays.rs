//! Verified unboundedness certificates ([`lmi_dsl::verify::verify_ray`]): an
//! improving ray is accepted when it is one and refused when it is not.

#[path = "support/visible.rs"]
mod visible;

use lmi_dsl::check::CheckTolerances;
use lmi_dsl::ir::{AffineMat, ConstraintKind, LinExpr, Objective, Origin, Problem, VarKind};
use lmi_dsl::pipeline::solve_checked;
use lmi_dsl::solve::SolverSettings;
use lmi_dsl::verify::verify_ray;

/// `min c0 x + c1 y` s.t. `[[x + 1, y], [y, 2]] >= 0` and `x - y == 3 * k`
/// (k = 0: `x == y`, only with `with_eq`).
fn problem(c: [f64; 2], with_eq: bool) -> Problem {
    let mut p = Problem::new();
    p.add_variable("x", VarKind::Scalar, Origin::text("x"));
    p.add_variable("y", VarKind::Scalar, Origin::text("y"));
    let mut m = AffineMat::zeros(2, 2);
    let mut e00 = LinExpr::constant(1.0);
    e00.add_term(0, 1.0);
    m.set(0, 0, e00);
    let y = LinExpr::unknown(1, 1.0);
    m.set(0, 1, y.clone());
    m.set(1, 0, y);
    m.set(1, 1, LinExpr::constant(2.0));
    p.add_constraint(
        ConstraintKind::PsdGe,
        m,
        0.0,
        Origin::text("[x + 1, y; y, 2] >= 0"),
    );
    if with_eq {
        let mut e = LinExpr::default();
        e.add_term(0, 0.1);
        e.add_term(1, -0.1);
        let mut m = AffineMat::zeros(1, 1);
        m.set(0, 0, e);
        p.add_constraint(ConstraintKind::Eq, m, 0.0, Origin::text("0.1 x == 0.1 y"));
    }
    let mut g = LinExpr::default();
    g.add_term(0, c[0]);
    g.add_term(1, c[1]);
    p.objective = Objective::Minimize(g, Origin::text("min c'x"));
    p
}

#[test]
fn improving_rays_are_verified_and_other_directions_refused() {
    // min -x: the ray (1, 0) keeps [[1, 0], [0, 0]] >= 0, but that matrix
    // is singular: Rump's test cannot prove it (VSDP's limitation too).
    let p = problem([-1.0, 0.0], false);
    let v = verify_ray(&p, &[1.0, 0.0]);
    assert!(!v.verified, "a singular recession matrix cannot be proved");
    // The homogeneous LMI has the constant 2 dropped, so rays live in
    // {[x, y; y, 0] >= 0} = {y = 0, x >= 0}: direction (1, 1e-3) is not one.
    assert!(!verify_ray(&p, &[1.0, 1e-3]).verified);
    // Not improving: min +x along (1, 0).
    let q = problem([1.0, 0.0], false);
    let v = verify_ray(&q, &[1.0, 0.0]);
    assert!(!v.verified);
    // Away from the cone: (-1, 0).
    assert!(!verify_ray(&p, &[-1.0, 0.0]).verified);
}

/// An unbounded problem with a strictly interior ray: `min -x - y` s.t.
/// `x .>= 0`, `y .>= 0`, `0.1 x == 0.1 y` (an equality, met along the ray at
/// a nearby exact direction). The solver reports unbounded and the ray is
/// verified.
#[test]
fn an_unbounded_problem_has_a_verified_ray() {
    let mut p = Problem::new();
    p.add_variable("x", VarKind::Scalar, Origin::text("x"));
    p.add_variable("y", VarKind::Scalar, Origin::text("y"));
    for k in 0..2 {
        let mut m = AffineMat::zeros(1, 1);
        m.set(0, 0, LinExpr::unknown(k, 1.0));
        p.add_constraint(ConstraintKind::ElemGe, m, 0.0, Origin::text("v .>= 0"));
    }
    let mut e = LinExpr::default();
    e.add_term(0, 0.1);
    e.add_term(1, -0.1);
    let mut m = AffineMat::zeros(1, 1);
    m.set(0, 0, e);
    p.add_constraint(ConstraintKind::Eq, m, 0.0, Origin::text("0.1 x == 0.1 y"));
    let mut g = LinExpr::default();
    g.add_term(0, -1.0);
    g.add_term(1, -1.0);
    p.objective = Objective::Minimize(g, Origin::text("min -x - y"));
    // Directly: the ray (1, 1 + 1e-12) is one only up to the equality.
    let v = verify_ray(&p, &[1.0, 1.0 + 1e-12]);
    assert!(v.verified, "{}", v.note);
    assert!(v.bound.expect("bound") < 0.0);
    let out = solve_checked(
        &p,
        &p,
        &SolverSettings::default(),
        &CheckTolerances::default(),
        true,
    )
    .expect("compiles");
    assert!(out.status().is_dual_infeasible(), "{}", out.status());
    let i = out.verification.infeasibility.as_ref().expect("ray");
    assert_eq!(i.claim, "dual_infeasible");
    if out.report.certified {
        assert!(i.verified, "{}", i.note);
        assert!(out.verification.verified, "{:?}", out.verification.failures);
    }
}

/// SDPLIB's dual-infeasible infd1 and infd2: the solver's ray is verified
/// (VSDP 2012 verifies neither). Skipped with a line when the folder is
/// absent (a failure under CI).
#[test]
fn sdplib_infd_rays_are_verified() {
    let Some(dir) = visible::sdplib_dir("sdplib_infd_rays_are_verified") else {
        return;
    };
    for name in ["infd1", "infd2"] {
        let p = lmi_dsl::sdpa::read_file(&dir.join(format!("{name}.dat-s"))).expect("reads");
        let out = solve_checked(
            &p,
            &p,
            &SolverSettings::default(),
            &CheckTolerances::default(),
            true,
        )
        .expect("compiles");
        assert!(
            out.status().is_dual_infeasible(),
            "{name}: {}",
            out.status()
        );
        let i = out.verification.infeasibility.as_ref().expect("ray");
        assert!(i.verified, "{name}: {}", i.note);
        assert!(
            out.verification.verified,
            "{name}: {:?}",
            out.verification.failures
        );
    }
}

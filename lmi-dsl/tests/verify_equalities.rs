//! Equalities verified at a nearby exact point ([`lmi_dsl::verify::affine`],
//! VSDP's approach): program (20), whose `P == X0 * Y` no binary64 point
//! meets exactly, is verified; the proof refuses what is false (an equality
//! whose affine set misses the other constraints by a known, tiny, exact
//! amount); and the `--verify` levels.

#[path = "support/der_plant.rs"]
mod der_plant;

use std::collections::BTreeMap;

use lmi_dsl::check::CheckTolerances;
use lmi_dsl::ir::{AffineMat, ConstraintKind, LinExpr, Objective, Origin, Problem, VarKind};
use lmi_dsl::pipeline::solve_checked;
use lmi_dsl::program::{Program, SolveOptions};
use lmi_dsl::solve::SolverSettings;
use lmi_dsl::verify::{verify_point, VerifyLevel};
use proptest::prelude::*;

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256)
}

/// `a x + b y == c`, `x .>= p`, `y .>= q` (scalars as 1 x 1 matrices), with
/// an optional objective `min x + y`.
fn line_problem(a: f64, b: f64, c: f64, p: f64, q: f64, objective: bool) -> Problem {
    let mut pr = Problem::new();
    pr.add_variable("x", VarKind::Scalar, Origin::text("x"));
    pr.add_variable("y", VarKind::Scalar, Origin::text("y"));
    let mut eq = LinExpr::constant(-c);
    eq.add_term(0, a);
    eq.add_term(1, b);
    let mut m = AffineMat::zeros(1, 1);
    m.set(0, 0, eq);
    pr.add_constraint(ConstraintKind::Eq, m, 0.0, Origin::text("a x + b y == c"));
    for (k, bound, text) in [(0, p, "x .>= p"), (1, q, "y .>= q")] {
        let mut e = LinExpr::constant(-bound);
        e.add_term(k, 1.0);
        let mut m = AffineMat::zeros(1, 1);
        m.set(0, 0, e);
        pr.add_constraint(ConstraintKind::ElemGe, m, 0.0, Origin::text(text));
    }
    if objective {
        let mut g = LinExpr::default();
        g.add_term(0, 1.0);
        g.add_term(1, 1.0);
        pr.objective = Objective::Minimize(g, Origin::text("min x + y"));
    }
    pr
}

/// Dyadic numbers `k 2^-e`: products and sums of a few are exact, so the
/// feasibility of the test problems is known exactly.
fn dyadic(lo: i64, hi: i64, e: i32) -> impl Strategy<Value = f64> {
    (lo..hi).prop_map(move |k| k as f64 * 2f64.powi(-e))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    /// `a p + b q - c = delta 2^-40 > 0` exactly (a, b > 0): every point of
    /// the line has `a x + b y = c < a p + b q`, so `x >= p, y >= q` cannot
    /// both hold. Whatever point is offered (near the corner, on either
    /// side), nothing is verified feasible.
    #[test]
    fn an_equality_missing_the_other_constraints_is_never_verified(
        a in dyadic(1, 1 << 12, 10),
        b in dyadic(1, 1 << 12, 10),
        p in dyadic(-(1 << 20), 1 << 20, 10),
        q in dyadic(-(1 << 20), 1 << 20, 10),
        delta in 1i64..1000,
        dx in -1e-6f64..1e-6,
        dy in -1e-6f64..1e-6,
    ) {
        let c = a * p + b * q - delta as f64 * 2f64.powi(-40);
        // The construction is exact: the difference is what it says.
        prop_assume!(a * p + b * q - c == delta as f64 * 2f64.powi(-40));
        let pr = line_problem(a, b, c, p, q, false);
        let proof = verify_point(&pr, &[p + dx, q + dy]);
        prop_assert!(!proof.feasible, "verified an infeasible point: {:?}", proof.constraints);
    }

    /// `a p + b q - c = -s < 0`, `s` comfortably above the rounding level:
    /// the point `(p + s / (2a), q + s / (2b))` (meeting the equality to
    /// rounding) is verified at a nearby exact point.
    #[test]
    fn an_equality_with_room_is_verified_at_a_nearby_point(
        a in dyadic(1, 1 << 12, 10),
        b in dyadic(1, 1 << 12, 10),
        p in dyadic(-(1 << 20), 1 << 20, 10),
        q in dyadic(-(1 << 20), 1 << 20, 10),
        s in 1e-3f64..10.0,
    ) {
        let c = a * p + b * q + s;
        let x = [p + s / (2.0 * a) * 1.0000001, q + s / (2.0 * b) * 0.9999999];
        let pr = line_problem(a, b, c, p, q, false);
        let proof = verify_point(&pr, &x);
        prop_assert!(proof.feasible, "{:?}", proof.constraints);
        // The rounded point can meet the equality exactly (a = 0.072265625,
        // b = 0.037109375, p = 125.251953125, q = 176.5400390625,
        // s = 0.397304787828452 does): then it is verified as it stands.
        // Otherwise it is verified at a nearby exact point.
        let exact = rational_residual_is_zero(a, x[0], b, x[1], c);
        match proof.nearby.as_ref() {
            Some(n) => {
                prop_assert!(!exact, "a nearby point for an exact point");
                prop_assert!(n.max_shift < 1e-3 * (1.0 + x[0].abs() + x[1].abs()));
            }
            None => prop_assert!(exact, "no nearby point for a point that misses the equality"),
        }
    }
}

/// `0.1 x + 0.2 y == 0.3` (the parsed binary64 data), `x, y >= 0`,
/// `min x + y`: solved, the equality is not met exactly at the returned
/// point, and the enclosure holds the exact optimum `fl(0.3) / fl(0.2)`
/// (y alone, the cheaper one) with both ends verified.
#[test]
fn an_optimisation_problem_with_an_equality_gets_an_enclosure() {
    let p = line_problem(0.1, 0.2, 0.3, 0.0, 0.0, true);
    let out = solve_checked(
        &p,
        &p,
        &SolverSettings::default(),
        &CheckTolerances::default(),
        true,
    )
    .expect("compiles");
    assert!(out.report.certified, "{:?}", out.report.failures);
    let v = &out.verification;
    assert!(v.verified, "{:?}", v.failures);
    let e = v.enclosure.as_ref().expect("enclosure");
    let (lo, hi) = (e.lower.expect("lower"), e.upper.expect("upper"));
    // The exact optimum 0.3 / 0.2 of the parsed data lies within a few ulps
    // of 1.5; the enclosure must hold [1.5 - 1e-14, 1.5 + 1e-14] or be wide.
    assert!(lo <= 1.5 + 1e-14 && 1.5 - 1e-14 <= hi, "[{lo}, {hi}]");
    assert!(hi - lo < 1e-6, "width {}", hi - lo);
}

/// Program (20) on data of the DER plant (remainder well inside the bound):
/// certified, and verified through the nearby exact point of `P == X0 * Y`.
/// At `--verify none` nothing is claimed; at `check` the same proof (no
/// re-solve is needed for a feasibility problem).
#[test]
fn program_20_is_verified_through_its_equality() {
    let p = Program::from_text(
        "der_program20.lmi",
        &der_plant::spec("der_program20.lmi"),
        1e-6,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    for level in [VerifyLevel::Full, VerifyLevel::Check, VerifyLevel::None] {
        let options = SolveOptions {
            tolerances: CheckTolerances {
                verify: level,
                ..CheckTolerances::default()
            },
            ..SolveOptions::default()
        };
        let s = p
            .solve(der_plant::data(20, 1e-3, 11), BTreeMap::new(), &options)
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(s.certified(), "{:?}", s.failures());
        let v = &s.outcome.verification;
        eprintln!(
            "{}: verified {} in {:.3} ms; nearby {:?}; {:?}",
            level.name(),
            v.verified,
            v.seconds * 1e3,
            v.nearby,
            v.failures
        );
        if level == VerifyLevel::None {
            assert!(!v.verified);
            assert!(v.constraints.is_empty());
            continue;
        }
        assert!(v.verified, "{:?}", v.failures);
        let n = v
            .nearby
            .as_ref()
            .expect("P == X0 * Y needs the nearby point");
        assert!(n.equality_rows >= 6, "{n:?}");
        assert!(n.max_shift < 1e-6, "{n:?}");
        assert!(v
            .constraints
            .iter()
            .any(|c| c.kind == ConstraintKind::Eq.label() && c.at_nearby_point));
    }
}

/// Whether `a x + b y - c` is exactly zero for these binary64 numbers: each
/// product is split exactly into a sum of two binary64 numbers (Dekker's
/// two-product by fused multiply-add), and the five terms are summed without
/// rounding error by repeated two-sums until they are zero or settle.
fn rational_residual_is_zero(a: f64, x: f64, b: f64, y: f64, c: f64) -> bool {
    let two_prod = |u: f64, v: f64| {
        let p = u * v;
        (p, u.mul_add(v, -p))
    };
    let (p1, e1) = two_prod(a, x);
    let (p2, e2) = two_prod(b, y);
    let mut t = vec![p1, e1, p2, e2, -c];
    // Exact renormalisation: two-sum passes keep the exact sum of `t`.
    for _ in 0..10 {
        let mut out = Vec::new();
        let mut acc = 0.0f64;
        for &v in &t {
            let s = acc + v;
            let bb = s - acc;
            let err = (acc - (s - bb)) + (v - bb);
            if err != 0.0 {
                out.push(err);
            }
            acc = s;
        }
        out.push(acc);
        out.retain(|v| *v != 0.0);
        if out.len() <= 1 {
            return out.is_empty();
        }
        t = out;
    }
    false
}

/// The case the property found: the rounded point meets the equality
/// exactly, and is verified as it stands (no nearby point).
#[test]
fn a_point_on_the_equality_is_verified_without_a_nearby_point() {
    let (a, b, p, q, s) = (
        0.072265625,
        0.037109375,
        125.251953125,
        176.5400390625,
        0.397304787828452,
    );
    let c = a * p + b * q + s;
    let x = [p + s / (2.0 * a) * 1.0000001, q + s / (2.0 * b) * 0.9999999];
    assert!(rational_residual_is_zero(a, x[0], b, x[1], c));
    assert!(!rational_residual_is_zero(a, x[0], b, x[1], c + 1e-12));
    let proof = verify_point(&line_problem(a, b, c, p, q, false), &x);
    assert!(proof.feasible, "{:?}", proof.constraints);
    assert!(proof.nearby.is_none());
}

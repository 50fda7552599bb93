//! The largest remainder bound dr for which program (20) stays feasible
//! with a decay rate and a gain limit (specs/der_program20_max_dr.lmi),
//! found by bisection; both ends are checked again on the block form of
//! Theorem 1 written by hand (the multiplier lambda explicit, no passes), and
//! the gain at the certified end on the plant the data came from.

/// Program (20) with decay rate and gain limit, the block form by hand.
const EXPLICIT: &str = "dim n = 3
dim m = 2
dim q = 2
dim T
data X1 : n x T
data X0 : n x T
data U0 : m x T
data E : n x q = [1 0; 0 1; 0 0]
param omega = 0.001
param dr = 1
param alpha = 10
param kmax = 100
var P : sym(n)
var Y : mat(T, n)
var lambda : scalar
subject to
  P == X0 * Y
  P >= I
  [X1 * Y + (X1 * Y)' + 2 * alpha * P + lambda * dr * dr * E * E' + omega * I, Y'; Y, -lambda * I] <= 0
  lambda >= 0
  [kmax * I, (U0 * Y)'; U0 * Y, kmax * I] >= 0
output K = U0 * Y * inv(P)
";

#[path = "support/der_plant.rs"]
mod der_plant;

use der_plant::{data, der_a_b, max_real_eigenvalue, spec};
use lmi_dsl::bisect::{self, BisectOptions};
use lmi_dsl::program::{Program, SolveOptions};
use lmi_dsl::solve::SolveStatus;
use std::collections::BTreeMap;

#[test]
fn max_dr_of_program_20_is_certified_and_agrees_with_the_explicit_form() {
    let p = Program::from_text(
        "der_program20_max_dr.lmi",
        &spec("der_program20_max_dr.lmi"),
        1e-6,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let d = data(6, 1e-3, 11);
    let r = bisect::run(&p, d.clone(), BTreeMap::new(), &BisectOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let s = r.summary();
    assert!(r.certified(), "{s}");
    // A margin well above the remainder of the data (1e-3) and far below
    // the bracket's top.
    assert!(r.lo > 1e-3 && r.hi < 10000.0, "{s}");
    assert!(r.hi - r.lo <= 1e-3 * r.hi.max(1.0), "{s}");
    eprintln!(
        "program (20): dr in [{:.6e}, {:.6e}] after {} solves",
        r.lo,
        r.hi,
        r.steps.len()
    );
    // The hand-written block form (lambda explicit) at both ends: feasible
    // at lo, infeasible at hi.
    let explicit =
        Program::from_text("explicit.lmi", EXPLICIT, 1e-6).unwrap_or_else(|e| panic!("{e}"));
    let at = |dr: f64| {
        explicit
            .solve(
                d.clone(),
                BTreeMap::from([("dr".to_string(), dr)]),
                &SolveOptions::default(),
            )
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let lo = at(r.lo);
    assert!(
        lo.certified() && lo.status().has_solution(),
        "{}",
        lo.status()
    );
    let hi = at(r.hi * (1.0 + 1e-3));
    assert!(
        hi.certified() && *hi.status() == SolveStatus::PrimalInfeasible,
        "{}",
        hi.status()
    );
    // The gain at the certified end stabilises the plant.
    let fe = r.feasible_end().expect("feasible end");
    let k = fe.solved.output("K").expect("K").expect("K value");
    let (a, b) = der_a_b();
    let re = max_real_eigenvalue(&(&a + &b * &k));
    assert!(re < 0.0, "max Re eig(A + BK) = {re}");
}

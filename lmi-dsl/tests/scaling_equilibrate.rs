//! The equilibration of `scaling::equilibrate` and its undo
//! (`ConicScaling::unscale`):
//! - on random SDPA problems (PSD and diagonal blocks, coefficients from
//!   1e-6 to 1e6): the scaled problem is `E A D`, `E b`, `D q` with positive
//!   factors, the factors of each PSD block form a congruence `s_i s_j` (so
//!   the cone is mapped onto itself), and `unscale` is the inverse of the
//!   scaling of a point (`y = x / D`, `t = E s`, `w = z / E`), keeping the
//!   residual `A x + s - b` (up to `E`), the objective and the dual cost;
//! - a solve of the equilibrated problem, unscaled, satisfies the original
//!   constraints: the a-posteriori check on the unscaled problem certifies
//!   it (program (20) with the data times 1e-6 and 1e6, SDPLIB truss1 and
//!   control1 when the SDPLIB folder is there).

use faer::Mat;
use lmi_dsl::check::{check, CheckTolerances};
use lmi_dsl::compile::{compile, dot, Cone, ConicProblem};
use lmi_dsl::program::{Program, SolveOptions};
use lmi_dsl::scaling::{equilibrate, ConicScaling};
use lmi_dsl::solve::{solve, SolveResult, SolveStatus, SolverSettings};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

#[path = "support/der_plant.rs"]
mod der_plant;
#[path = "support/visible.rs"]
mod visible;

/// A number of magnitude 10^[-6, 6] and random sign.
fn wide(rng: &mut ChaCha8Rng) -> f64 {
    let mag = 10f64.powf(rng.gen_range(-6.0..6.0));
    if rng.gen_bool(0.5) {
        mag
    } else {
        -mag
    }
}

/// A random SDPA problem: m unknowns, a PSD block of side 1..4 and a
/// diagonal block of size 1..3, entries of every magnitude.
fn random_sdpa(rng: &mut ChaCha8Rng) -> String {
    let m = rng.gen_range(1..5);
    let k = rng.gen_range(1..5);
    let d = rng.gen_range(1..4);
    let mut s = format!("{m}\n2\n{k} -{d}\n");
    for _ in 0..m {
        s.push_str(&format!("{:e} ", wide(rng)));
    }
    s.push('\n');
    for mat in 0..=m {
        for i in 1..=k {
            for j in i..=k {
                if rng.gen_bool(0.6) {
                    s.push_str(&format!("{mat} 1 {i} {j} {:e}\n", wide(rng)));
                }
            }
        }
        for i in 1..=d {
            if rng.gen_bool(0.7) {
                s.push_str(&format!("{mat} 2 {i} {i} {:e}\n", wide(rng)));
            }
        }
    }
    s
}

fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / (1e-300 + x.abs().max(y.abs())))
        .fold(0.0, f64::max)
}

fn result(status: SolveStatus, x: Vec<f64>, s: Vec<f64>, z: Vec<f64>) -> SolveResult {
    SolveResult {
        status,
        x,
        s,
        z,
        primal_cost: 0.0,
        dual_cost: 0.0,
        iterations: 0,
        r_prim: 0.0,
        r_dual: 0.0,
        solve_seconds: 0.0,
        clarabel_seconds: 0.0,
        settings: SolverSettings::default(),
        kkt: Default::default(),
    }
}

/// The scaled problem is E A D, E b, D q with positive finite factors, and
/// each PSD block is scaled by a congruence.
fn assert_is_a_diagonal_scaling(c: &ConicProblem, scaled: &ConicProblem, sc: &ConicScaling) {
    assert_eq!((sc.col.len(), sc.row.len()), (c.n, c.m));
    assert!(sc
        .col
        .iter()
        .chain(&sc.row)
        .all(|v| v.is_finite() && *v > 0.0));
    assert_eq!(scaled.a_triplets.len(), c.a_triplets.len());
    for (&(r, k, a), &(rs, ks, as_)) in c.a_triplets.iter().zip(&scaled.a_triplets) {
        assert_eq!((r, k), (rs, ks));
        let want = a * sc.row[r] * sc.col[k];
        assert!((as_ - want).abs() <= 1e-14 * want.abs(), "{as_} vs {want}");
    }
    let eb: Vec<f64> = c.b.iter().zip(&sc.row).map(|(b, e)| b * e).collect();
    assert!(rel_diff(&scaled.b, &eb) < 1e-14);
    let dq: Vec<f64> = c.q.iter().zip(&sc.col).map(|(q, d)| q * d).collect();
    assert!(rel_diff(&scaled.q, &dq) < 1e-14);
    assert_eq!(scaled.cones, c.cones);
    // PSD block of side k: the factor of svec entry (i, j) is s_i s_j, so
    // (factor of (i, j))^2 = (factor of (i, i)) (factor of (j, j)).
    let mut start = 0;
    for cone in &c.cones {
        if let Cone::PsdTriangle(k) = *cone {
            let f = |i: usize, j: usize| sc.row[start + j * (j + 1) / 2 + i];
            for j in 0..k {
                for i in 0..j {
                    let (fij, fii, fjj) = (f(i, j), f(i, i), f(j, j));
                    assert!(
                        (fij * fij - fii * fjj).abs() <= 1e-12 * fii * fjj,
                        "PSD factors are not a congruence: ({i},{j}) {fij} vs {fii} {fjj}"
                    );
                }
            }
        }
        start += cone.dim();
    }
}

#[test]
fn unscale_inverts_the_scaling_on_random_data() {
    let mut rng = ChaCha8Rng::seed_from_u64(20);
    let mut spread_before = 0.0f64;
    let mut spread_after = 0.0f64;
    for case in 0..200 {
        let text = random_sdpa(&mut rng);
        let data = lmi_dsl::sdpa::parse(&text, "random.dat-s")
            .unwrap_or_else(|e| panic!("case {case}: {e}\n{text}"));
        let problem = lmi_dsl::sdpa::to_problem(&data, "random.dat-s");
        let c = compile(&problem).unwrap_or_else(|e| panic!("case {case}: {e}"));
        let (scaled, sc) = equilibrate(&c);
        assert_is_a_diagonal_scaling(&c, &scaled, &sc);
        // A point of the original problem and its image in the scaled one.
        let x: Vec<f64> = (0..c.n).map(|_| wide(&mut rng)).collect();
        let s: Vec<f64> = (0..c.m).map(|_| wide(&mut rng)).collect();
        let z: Vec<f64> = (0..c.m).map(|_| wide(&mut rng)).collect();
        let y: Vec<f64> = x.iter().zip(&sc.col).map(|(x, d)| x / d).collect();
        let t: Vec<f64> = s.iter().zip(&sc.row).map(|(s, e)| s * e).collect();
        let w: Vec<f64> = z.iter().zip(&sc.row).map(|(z, e)| z / e).collect();
        // The residual of the scaled problem is E times the original one.
        let r0: Vec<f64> = (0..c.m).map(|i| c.a_mul(&x)[i] + s[i] - c.b[i]).collect();
        let ay = scaled.a_mul(&y);
        for i in 0..c.m {
            let r1 = ay[i] + t[i] - scaled.b[i];
            let scale = (c.a_mul(&x)[i].abs() + s[i].abs() + c.b[i].abs()) * sc.row[i];
            assert!(
                (r1 - sc.row[i] * r0[i]).abs() <= 1e-12 * scale,
                "case {case}, row {i}: {r1} vs {}",
                sc.row[i] * r0[i]
            );
        }
        // Objective and dual cost are unchanged.
        let (qx, dqy) = (dot(&c.q, &x), dot(&scaled.q, &y));
        assert!(
            (qx - dqy).abs() <= 1e-12 * (1.0 + qx.abs()),
            "{qx} vs {dqy}"
        );
        let (bz, ebw) = (dot(&c.b, &z), dot(&scaled.b, &w));
        let mag: f64 = c.b.iter().zip(&z).map(|(b, z)| (b * z).abs()).sum();
        assert!((bz - ebw).abs() <= 1e-12 * (1e-300 + mag), "{bz} vs {ebw}");
        // The undo maps the scaled point back.
        let mut res = result(SolveStatus::Solved, y, t, w);
        sc.unscale(&mut res);
        assert!(rel_diff(&res.x, &x) < 1e-14, "case {case}: x");
        assert!(rel_diff(&res.s, &s) < 1e-14, "case {case}: s");
        assert!(rel_diff(&res.z, &z) < 1e-14, "case {case}: z");
        // After a failed solve (empty vectors) there is nothing to undo.
        let mut failed = result(SolveStatus::NumericalError, vec![], vec![], vec![]);
        sc.unscale(&mut failed);
        assert!(failed.x.is_empty() && failed.s.is_empty() && failed.z.is_empty());
        // Spread of the coefficients, before and after.
        let spread = |p: &ConicProblem| {
            let (hi, lo) = p
                .a_triplets
                .iter()
                .fold((0.0f64, f64::INFINITY), |(h, l), t| {
                    (h.max(t.2.abs()), l.min(t.2.abs()))
                });
            if hi > 0.0 {
                (hi / lo).log10()
            } else {
                0.0
            }
        };
        spread_before += spread(&c);
        spread_after += spread(&scaled);
    }
    // And it does balance the coefficients (mean decades of max/min |a|;
    // measured 8.75 before, 4.57 after).
    println!(
        "mean log10(max|a| / min|a|): {:.2} before, {:.2} after",
        spread_before / 200.0,
        spread_after / 200.0
    );
    assert!(
        spread_after < 0.7 * spread_before,
        "{spread_after} vs {spread_before}"
    );
}

/// Solves the equilibrated `conic`, unscales, and checks the answer against
/// the original problem and constraints.
fn solve_equilibrated_and_check(
    what: &str,
    source: &lmi_dsl::ir::Problem,
    conic: &ConicProblem,
) -> SolveResult {
    let (scaled, sc) = equilibrate(conic);
    let mut res = solve(&scaled, &SolverSettings::default());
    assert!(res.status.has_solution(), "{what}: {}", res.status);
    let y = res.x.clone();
    sc.unscale(&mut res);
    assert_ne!(
        res.x, y,
        "{what}: the scaling is the identity, nothing is tested"
    );
    let rep = check(source, conic, &res, &CheckTolerances::default());
    assert!(rep.certified, "{what}: {:?}", rep.failures);
    assert!(rep.constraints.iter().all(|c| c.passed));
    println!("{what}: {} after unscaling, certified", res.status);
    res
}

#[test]
fn equilibrated_solution_unscaled_satisfies_program20_in_badly_scaled_units() {
    let p = Program::from_text(
        "der_program20.lmi",
        &der_plant::spec("der_program20.lmi"),
        1e-6,
    )
    .expect("spec");
    for (name, s) in [("x 1e-6", 1e-6), ("x 1e6", 1e6)] {
        let d: BTreeMap<String, Mat<f64>> = der_plant::data(40, 0.1, 1)
            .into_iter()
            .map(|(k, m)| {
                let scaled = Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)] * s);
                (k, scaled)
            })
            .collect();
        let params = BTreeMap::from([("dr".to_string(), s)]);
        let opts = SolveOptions {
            retry: false,
            ..SolveOptions::default()
        };
        let solved = p.solve(d, params, &opts).expect("solve");
        solve_equilibrated_and_check(
            &format!("program (20) {name}"),
            &solved.problem,
            &solved.outcome.conic,
        );
    }
}

#[test]
fn equilibrated_solution_unscaled_satisfies_sdplib_problems() {
    let Some(dir) = visible::sdplib_dir("equilibrated_solution_unscaled_satisfies_sdplib_problems")
    else {
        return;
    };
    for name in ["truss1", "control1"] {
        let problem = lmi_dsl::sdpa::read_file(&dir.join(format!("{name}.dat-s"))).expect(name);
        let conic = compile(&problem).expect(name);
        let res = solve_equilibrated_and_check(name, &problem, &conic);
        let f = conic.user_objective(&res.x);
        let published = if name == "truss1" {
            -8.999996
        } else {
            17.78463
        };
        assert!(
            (f - published).abs() <= 1e-5 * published.abs(),
            "{name}: {f} vs {published}"
        );
    }
}

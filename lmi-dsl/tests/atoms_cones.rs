//! The atoms with cones of their own (`logdet`, `log`: exponential cones;
//! `normfro`: a second-order cone; `norm2`: a Schur block), the functions of
//! outputs (`sqrt`, `abs`, `eig`, ...) and indexing, `diag`, `blkdiag`,
//! `kron`: known answers against closed forms or faer, and the errors, each
//! naming its line and column.

use faer::Mat;
use lmi_dsl::program::{Program, ProgramError, SolveOptions, Solved};
use std::collections::BTreeMap;

fn program(text: &str) -> Result<Program, ProgramError> {
    Program::from_text("atoms.lmi", text, 1e-6)
}

fn solve(text: &str, data: &[(&str, Mat<f64>)]) -> Solved {
    let p = program(text).unwrap_or_else(|e| panic!("{e}"));
    let d: BTreeMap<String, Mat<f64>> = data
        .iter()
        .map(|(n, m)| (n.to_string(), m.clone()))
        .collect();
    let s = p
        .solve(d, BTreeMap::new(), &SolveOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(s.certified(), "{}: {:?}", s.status(), s.failures());
    s
}

fn objective(s: &Solved) -> f64 {
    s.outcome.objective(&s.problem).expect("objective")
}

fn output(s: &Solved, name: &str) -> Mat<f64> {
    s.output(name)
        .unwrap_or_else(|| panic!("no output {name}"))
        .unwrap_or_else(|e| panic!("output {name}: {e}"))
}

fn mat(rows: &[&[f64]]) -> Mat<f64> {
    Mat::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

/// The error text of a spec that must not elaborate.
fn spec_error(text: &str) -> String {
    match program(text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

/// The maximum-volume ellipsoid `{B u + d : ||u|| <= 1}` inside the
/// polytope `{x : a_i' x <= b_i}`: `maximize logdet(B)` with
/// `norm2(B a_i) <= b_i - a_i' d` (Boyd & Vandenberghe 8.4.2).
fn inscribed(halfspaces: &[([f64; 2], f64)]) -> String {
    let mut t = String::from("var B : sym(2)\nvar d : mat(2, 1)\nsubject to\n");
    for (a, b) in halfspaces {
        t.push_str(&format!(
            "  norm2(B * [{}; {}]) <= {} - [{} {}] * d\n",
            a[0], a[1], b, a[0], a[1]
        ));
    }
    t.push_str("maximize logdet(B)\noutput v = logdet(B)\noutput e = eig(B)\n");
    t
}

#[test]
fn max_volume_ellipsoid_in_a_box() {
    // The box |x1| <= 1, |x2| <= 2: B = diag(1, 2), d = 0, logdet = log 2.
    let s = solve(
        &inscribed(&[
            ([1.0, 0.0], 1.0),
            ([-1.0, 0.0], 1.0),
            ([0.0, 1.0], 2.0),
            ([0.0, -1.0], 2.0),
        ]),
        &[],
    );
    assert!(close(objective(&s), 2f64.ln(), 1e-7), "{}", objective(&s));
    // The reported value and the output logdet(B) of the solved B agree.
    assert!(close(output(&s, "v")[(0, 0)], 2f64.ln(), 1e-7));
    let e = output(&s, "e");
    assert!(close(e[(0, 0)], 1.0, 1e-6) && close(e[(1, 0)], 2.0, 1e-6));
    let d = s.variable("d").expect("d");
    assert!(d[(0, 0)].abs() < 1e-6 && d[(1, 0)].abs() < 1e-6);
}

#[test]
fn max_volume_ellipsoid_in_a_triangle_is_the_steiner_inellipse() {
    // Triangle (0,0), (1,0), (0,1): the largest inscribed ellipse is the
    // Steiner inellipse, of area pi / (3 sqrt 3) times the triangle's area
    // 1/2, so det B = 1 / (6 sqrt 3); its centre is the centroid.
    let s = solve(
        &inscribed(&[([-1.0, 0.0], 0.0), ([0.0, -1.0], 0.0), ([1.0, 1.0], 1.0)]),
        &[],
    );
    let want = -(6.0 * 3f64.sqrt()).ln();
    assert!(
        close(objective(&s), want, 1e-6),
        "{} vs {want}",
        objective(&s)
    );
    let d = s.variable("d").expect("d");
    assert!(
        // (the optimum is flat in d: the value is accurate to 1e-9, d to ~1e-5)
        (d[(0, 0)] - 1.0 / 3.0).abs() < 1e-4 && (d[(1, 0)] - 1.0 / 3.0).abs() < 1e-4,
        "{d:?}"
    );
}

#[test]
fn min_volume_ellipsoid_around_a_square_with_normfro() {
    // {x : ||A x + b|| <= 1} around (+-1, +-1): the circle of radius sqrt 2,
    // A = I / sqrt 2, logdet A = -log 2. normfro of a vector is its norm
    // (a second-order cone each).
    let mut t = String::from("var A : sym(2)\nvar b : mat(2, 1)\nsubject to\n");
    for (x, y) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
        t.push_str(&format!("  normfro(A * [{x}; {y}] + b) <= 1\n"));
    }
    t.push_str("maximize logdet(A)\n");
    let s = solve(&t, &[]);
    assert!(
        close(objective(&s), -(2f64.ln()), 1e-7),
        "{}",
        objective(&s)
    );
    let a = s.variable("A").expect("A");
    let r = std::f64::consts::FRAC_1_SQRT_2;
    assert!((a[(0, 0)] - r).abs() < 1e-5 && a[(0, 1)].abs() < 1e-5 && (a[(1, 1)] - r).abs() < 1e-5);
    // The compiled problem has one second-order cone per point.
    assert_eq!(
        s.outcome
            .conic
            .tail_cones
            .iter()
            .filter(|c| c.kind == lmi_dsl::ir::ConeKind::SecondOrder)
            .count(),
        4
    );
}

#[test]
fn logdet_with_an_affine_term_and_a_bound() {
    // max logdet(X) - trace(X) over X > 0: X = I, value -n.
    let s = solve(
        "var X : sym(3)\nsubject to\n  X >= 0\nmaximize logdet(X) - trace(X)\n",
        &[],
    );
    assert!(close(objective(&s), -3.0, 1e-6), "{}", objective(&s));
    // minimize -logdet is the same program; the value changes sign.
    let s = solve(
        "var X : sym(3)\nsubject to\n  X >= 0\nminimize trace(X) - 2 * logdet(X)\n",
        &[],
    );
    // X = 2 I: 6 - 2 * 3 log 2.
    assert!(
        close(objective(&s), 6.0 - 6.0 * 2f64.ln(), 1e-6),
        "{}",
        objective(&s)
    );
    // logdet(X) >= s as a constraint: least trace with det X >= e^3 is
    // X = e I (trace 3e).
    let s = solve(
        "var X : sym(3)\nsubject to\n  logdet(X) >= 3\nminimize trace(X)\n",
        &[],
    );
    assert!(
        close(objective(&s), 3.0 * std::f64::consts::E, 1e-6),
        "{}",
        objective(&s)
    );
}

#[test]
fn log_of_a_scalar() {
    let s = solve(
        "var x : scalar\nsubject to\n  x <= 3\nmaximize log(x)\n",
        &[],
    );
    assert!(close(objective(&s), 3f64.ln(), 1e-7), "{}", objective(&s));
    let s = solve(
        "var x : scalar\nsubject to\n  log(x) >= 2\nminimize x\n",
        &[],
    );
    assert!(close(objective(&s), 2f64.exp(), 1e-6), "{}", objective(&s));
}

#[test]
fn norm2_and_normfro_of_data_against_faer() {
    let c = mat(&[&[1.0, -2.0], &[0.5, 3.0], &[4.0, 0.25]]);
    let sigma = c.singular_values().expect("svd");
    let smax = sigma.iter().copied().fold(0.0, f64::max);
    let fro = c.norm_l2();
    let s = solve(
        "data C : 3 x 2\nvar t : scalar\nsubject to\n  norm2(C) <= t\nminimize t\noutput n2 = norm2(C)\n",
        &[("C", c.clone())],
    );
    assert!(
        close(objective(&s), smax, 1e-7),
        "{} vs {smax}",
        objective(&s)
    );
    assert!(close(output(&s, "n2")[(0, 0)], smax, 1e-12));
    let s = solve(
        "data C : 3 x 2\nvar t : scalar\nsubject to\n  t >= normfro(C)\nminimize t\noutput nf = normfro(C)\n",
        &[("C", c.clone())],
    );
    assert!(
        close(objective(&s), fro, 1e-7),
        "{} vs {fro}",
        objective(&s)
    );
    assert!(close(output(&s, "nf")[(0, 0)], fro, 1e-12));
}

#[test]
fn nearest_traceless_matrix_in_frobenius_and_spectral_norm() {
    // min ||X - C||_F over trace(X) = 0: X = C - (tr C / 2) I, distance |tr C| / sqrt 2.
    let c = mat(&[&[3.0, 1.0], &[-2.0, 2.0]]);
    let s = solve(
        "data C : 2 x 2\nvar X : mat(2, 2)\nsubject to\n  trace(X) == 0\nminimize normfro(X - C)\n",
        &[("C", c.clone())],
    );
    assert!(
        close(objective(&s), 5.0 / 2f64.sqrt(), 1e-7),
        "{}",
        objective(&s)
    );
    // The spectral norm: min ||C - x I||_2 over x, checked against faer's
    // SVD at the solved x (and the minimum is not below the value at the
    // centre of the spectrum, x = tr C / 2).
    let s = solve(
        "data C : 2 x 2\nvar x : scalar\nminimize norm2(C - x * I)\n",
        &[("C", c.clone())],
    );
    let x = s.variable("x").expect("x")[(0, 0)];
    let m = Mat::from_fn(2, 2, |i, j| c[(i, j)] - if i == j { x } else { 0.0 });
    let at_x = m.singular_values().expect("svd")[0];
    assert!(
        close(objective(&s), at_x, 1e-6),
        "{} vs {at_x}",
        objective(&s)
    );
}

#[test]
fn indexing_diag_and_blocks() {
    // diag(X) = (1, 2, 3) and X >= 0: the largest X[1, 2] is sqrt(1 * 2).
    let s = solve(
        "var X : sym(3)\nsubject to\n  diag(X) == [1; 2; 3]\n  X >= 0\nmaximize X[1, 2]\noutput top = X[1:2, 1:2]\noutput col = X[:, 3]\n",
        &[],
    );
    assert!(close(objective(&s), 2f64.sqrt(), 1e-6), "{}", objective(&s));
    let x = s.variable("X").expect("X");
    let top = output(&s, "top");
    assert_eq!((top.nrows(), top.ncols()), (2, 2));
    assert!((top[(1, 1)] - 2.0).abs() < 1e-6 && (top[(0, 1)] - x[(0, 1)]).abs() < 1e-12);
    let col = output(&s, "col");
    assert_eq!((col.nrows(), col.ncols()), (3, 1));
    assert!((col[(2, 0)] - 3.0).abs() < 1e-6);
    // diag(v) builds: diag(v) >= [2 1; 1 2] needs (v1 - 2)(v2 - 2) >= 1, min v1 + v2 = 6.
    let s = solve(
        "var v : mat(2, 1)\nsubject to\n  diag(v) >= [2 1; 1 2]\nminimize v[1, 1] + v[2, 1]\n",
        &[],
    );
    assert!(close(objective(&s), 6.0, 1e-6), "{}", objective(&s));
    // blkdiag: blkdiag(P, q) >= I with the least trace(P) + q = 3.
    let s = solve(
        "var P : sym(2)\nvar q : scalar\nsubject to\n  blkdiag(P, q) >= I\nminimize trace(P) + q\n",
        &[],
    );
    assert!(close(objective(&s), 3.0, 1e-6), "{}", objective(&s));
    // A block of a symmetric variable with equal row and column ranges is
    // symmetric: X[2:3, 2:3] <= 4 I is a semidefinite constraint.
    let s = solve(
        "var X : sym(3)\nsubject to\n  X[2:3, 2:3] <= 4 * I\n  X >= 0\nmaximize trace(X[2:3, 2:3])\n",
        &[],
    );
    assert!(close(objective(&s), 8.0, 1e-6), "{}", objective(&s));
}

#[test]
fn kron_against_a_hand_built_matrix() {
    // kron(A, X) == K with K = A (x) X0 built by hand: X = X0.
    let a = mat(&[&[1.0, 2.0], &[3.0, 4.0]]);
    let x0 = mat(&[&[0.5, -1.0], &[2.0, 0.25]]);
    let mut k = Mat::zeros(4, 4);
    for i in 0..2 {
        for j in 0..2 {
            for p in 0..2 {
                for q in 0..2 {
                    k[(2 * i + p, 2 * j + q)] = a[(i, j)] * x0[(p, q)];
                }
            }
        }
    }
    let s = solve(
        "data A : 2 x 2\ndata K : 4 x 4\nvar X : mat(2, 2)\nsubject to\n  kron(A, X) == K\noutput KX = kron(X, A)\noutput KA = kron(A, [1 0; 0 1])\n",
        &[("A", a.clone()), ("K", k.clone())],
    );
    let x = s.variable("X").expect("X");
    for i in 0..2 {
        for j in 0..2 {
            assert!((x[(i, j)] - x0[(i, j)]).abs() < 1e-7, "{x:?}");
        }
    }
    // kron(X, A) in an output: entry (2 p + i, 2 q + j) = X0[p, q] A[i, j].
    let kx = output(&s, "KX");
    assert!((kx[(3, 2)] - x0[(1, 1)] * a[(1, 0)]).abs() < 1e-6);
    let ka = output(&s, "KA");
    assert_eq!(ka[(2, 0)], 3.0);
    assert_eq!(ka[(2, 3)], 0.0);
    assert_eq!(ka[(1, 3)], 2.0);
}

#[test]
fn functions_of_outputs() {
    let p = mat(&[&[2.0, 1.0], &[1.0, 3.0]]);
    let s = solve(
        "data P0 : 2 x 2\nvar P : sym(2)\nvar x : scalar\nsubject to\n  P == P0\n  x == -4\noutput a = abs(x)\noutput r = sqrt(abs(x))\noutput e = eig(P)\noutput lmax = lambda_max(P)\noutput ld = logdet(P)\noutput c = sqrt(2) * [1 0]\n",
        &[("P0", p.clone())],
    );
    assert!((output(&s, "a")[(0, 0)] - 4.0).abs() < 1e-7);
    assert!((output(&s, "r")[(0, 0)] - 2.0).abs() < 1e-7);
    let ev = p.self_adjoint_eigenvalues(faer::Side::Lower).expect("eig");
    let e = output(&s, "e");
    assert!((e[(0, 0)] - ev[0]).abs() < 1e-7 && (e[(1, 0)] - ev[1]).abs() < 1e-7);
    assert!((output(&s, "lmax")[(0, 0)] - ev[1]).abs() < 1e-7);
    assert!((output(&s, "ld")[(0, 0)] - 5f64.ln()).abs() < 1e-7);
    assert!((output(&s, "c")[(0, 0)] - 2f64.sqrt()).abs() < 1e-15);
}

#[test]
fn sqrt_of_constants_in_constraints() {
    // A constant function is a number: P >= sqrt(2) * I, least trace 2 sqrt 2.
    let s = solve(
        "var P : sym(2)\nsubject to\n  P >= sqrt(2) * I\nminimize trace(P)\n",
        &[],
    );
    assert!(close(objective(&s), 2.0 * 2f64.sqrt(), 1e-7));
}

#[test]
fn convexity_errors_name_line_and_column() {
    let e = spec_error("var X : sym(2)\nsubject to\n  X <= I\nminimize logdet(X)\n");
    assert!(e.contains("atoms.lmi:4:10"), "{e}");
    assert!(
        e.contains("not a convex program") && e.contains("`logdet` is concave"),
        "{e}"
    );
    assert!(e.contains("maximize logdet(M)"), "{e}");

    let e = spec_error("var X : sym(2)\nsubject to\n  X <= I\nmaximize normfro(X)\n");
    assert!(
        e.contains("atoms.lmi:4:10") && e.contains("`normfro` is convex"),
        "{e}"
    );

    let e = spec_error("var X : sym(2)\nsubject to\n  logdet(X) <= 1\nmaximize trace(X)\n");
    assert!(
        e.contains("atoms.lmi:3:3") && e.contains("not a convex constraint"),
        "{e}"
    );

    let e = spec_error("var X : sym(2)\nvar t : scalar\nsubject to\n  t <= norm2(X)\nminimize t\n");
    assert!(
        e.contains("atoms.lmi:4:3") && e.contains("`norm2` is convex"),
        "{e}"
    );

    // An atom inside a larger expression is not in epigraph form.
    let e = spec_error("var X : sym(2)\nsubject to\n  X <= I\nmaximize 2 * (logdet(X) + 1)\n");
    assert!(
        e.contains("atoms.lmi:4:15") && e.contains("epigraph form does not cover"),
        "{e}"
    );

    // sqrt of decision variables only in outputs.
    let e = spec_error("var x : scalar\nsubject to\n  sqrt(x) >= 1\n");
    assert!(
        e.contains("atoms.lmi:3:3") && e.contains("`output` expressions"),
        "{e}"
    );

    // logdet of a matrix that is not provably symmetric.
    let e = spec_error("var Y : mat(2, 2)\nsubject to\n  Y[1, 2] == 0\nmaximize logdet(Y)\n");
    assert!(
        e.contains("atoms.lmi:4:17") && e.contains("symmetric"),
        "{e}"
    );
}

#[test]
fn index_and_kron_errors_name_line_and_column() {
    let e = spec_error("var X : sym(2)\nsubject to\n  X[3, 1] >= 0\n");
    assert!(
        e.contains("atoms.lmi:3:5") && e.contains("row 3 of a matrix with 2 rows"),
        "{e}"
    );
    let e = spec_error("var X : sym(2)\nsubject to\n  X[1:2, 2:4] == 0\n");
    assert!(
        e.contains("atoms.lmi:3:10") && e.contains("column 4 of a matrix with 2 columns"),
        "{e}"
    );
    let e = spec_error("var X : sym(2)\nsubject to\n  X[0, 1] == 0\n");
    assert!(
        e.contains("atoms.lmi:3:5") && e.contains("indices start at 1"),
        "{e}"
    );
    let e = spec_error("var X : sym(3)\nsubject to\n  X[3:2, 1] == 0\n");
    assert!(
        e.contains("atoms.lmi:3:5") && e.contains("empty range"),
        "{e}"
    );
    let e = spec_error("var X, Y : sym(2)\nsubject to\n  kron(X, Y) >= 0\n");
    assert!(
        e.contains("atoms.lmi:3:3") && e.contains("not affine"),
        "{e}"
    );
    // A free size: the bound is checked when the data fix it.
    let p = program("data Z : n x n\nvar x : scalar\nsubject to\n  x * Z[4, 4] >= 1\nminimize x\n")
        .expect("spec");
    let d = BTreeMap::from([("Z".to_string(), Mat::<f64>::identity(3, 3))]);
    let e = p
        .solve(d, BTreeMap::new(), &SolveOptions::default())
        .err()
        .expect("out of range")
        .to_string();
    assert!(
        e.contains("4:7") && e.contains("rows 4:4 of a matrix with 3 rows"),
        "{e}"
    );
}

#[test]
fn index_syntax_round_trips() {
    for text in [
        "var X : sym(3)\nsubject to\n  X[1:2, 2:3]' * X[:, 1] .>= X[2, n + 1:2 * n]\n",
        "var X : sym(3)\nsubject to\n  kron(X[1, 1], blkdiag(I, diag(X)))' >= 0\n",
    ] {
        let a = lmi_dsl::syntax::parse(text).expect("parse");
        let printed = lmi_dsl::syntax::print(&a);
        let b = lmi_dsl::syntax::parse(&printed).expect("reparse");
        assert_eq!(a, b, "{printed}");
        assert!(
            printed.contains("X[1:2, 2:3]'") || printed.contains("kron(X[1, 1]"),
            "{printed}"
        );
    }
}

#[test]
fn cone_membership_values() {
    use lmi_dsl::check::tail_membership;
    use lmi_dsl::ir::ConeKind::{Exp, SecondOrder};
    assert!((tail_membership(SecondOrder, &[5.0, 3.0, 4.0], false)).abs() < 1e-15);
    assert!(tail_membership(SecondOrder, &[4.0, 3.0, 4.0], false) < 0.0);
    // (u, 1, z) with u = log z is on the boundary; u larger is outside.
    assert!(tail_membership(Exp, &[2f64.ln(), 1.0, 2.0], false).abs() < 1e-15);
    assert!(tail_membership(Exp, &[1.0, 1.0, 2.0], false) < 0.0);
    // The dual cone: (-1, 0, 1/e) is on its boundary ( -u e^{v/u} = e w ).
    assert!(tail_membership(Exp, &[-1.0, 0.0, (-1f64).exp()], true).abs() < 1e-15);
    assert!(tail_membership(Exp, &[1.0, 0.0, 1.0], true) < 0.0);
}

#[test]
fn the_worked_spec_gives_the_steiner_inellipse() {
    let path = format!(
        "{}/../specs/max_volume_ellipsoid.lmi",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("spec");
    let s = solve(&text, &[]);
    let want = -(6.0 * 3f64.sqrt()).ln();
    assert!(close(objective(&s), want, 1e-6), "{}", objective(&s));
    let area = output(&s, "area")[(0, 0)];
    let want = std::f64::consts::PI / (6.0 * 3f64.sqrt());
    assert!(close(area, want, 1e-6), "{area} vs {want}");
}

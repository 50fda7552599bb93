//! `lmi export FILE --cbf OUT`: the file is read back by an independent CBF
//! reader written here from the format's definition (MOSEK's "The CBF
//! format": `g = A x + b` in `L=`, `L+`, `Q`, `EXP` with the bound first,
//! `G = sum x_k H_k + D >= 0` from lower triangles), handed to Clarabel
//! directly, and its optimal value compared with `lmi solve` of the spec.

#[path = "support/lmi_cli.rs"]
mod lmi_cli;
use clarabel::algebra::CscMatrix;
use clarabel::solver::SupportedConeT;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus};
use lmi_cli::lmi;
use std::collections::BTreeMap;

fn temp(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("lmi_export_cbf_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name).to_string_lossy().into_owned()
}

/// A CBF problem as read: `min/max c'x + c0`, scalar cones over `A x + b`,
/// PSD constraints `sum x_k H_k + D`.
#[derive(Default, Debug)]
struct Cbf {
    max: bool,
    n: usize,
    cones: Vec<(String, usize)>,
    psd: Vec<usize>,
    c: BTreeMap<usize, f64>,
    c0: f64,
    a: Vec<(usize, usize, f64)>,
    b: BTreeMap<usize, f64>,
    h: Vec<(usize, usize, usize, usize, f64)>,
    d: Vec<(usize, usize, usize, f64)>,
}

fn read_cbf(text: &str) -> Cbf {
    let mut lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    let mut p = Cbf::default();
    let nums = |l: &str| -> Vec<String> { l.split_whitespace().map(String::from).collect() };
    while let Some(key) = lines.next() {
        let mut next = || nums(lines.next().expect("truncated CBF"));
        match key {
            "VER" => assert_eq!(next()[0], "3"),
            "OBJSENSE" => p.max = next()[0] == "MAX",
            "VAR" => {
                let h = next();
                p.n = h[0].parse().unwrap();
                for _ in 0..h[1].parse::<usize>().unwrap() {
                    assert_eq!(next()[0], "F", "free variables only");
                }
            }
            "CON" => {
                let h = next();
                for _ in 0..h[1].parse::<usize>().unwrap() {
                    let l = next();
                    p.cones.push((l[0].clone(), l[1].parse().unwrap()));
                }
            }
            "PSDCON" => {
                let k: usize = next()[0].parse().unwrap();
                for _ in 0..k {
                    p.psd.push(next()[0].parse().unwrap());
                }
            }
            "OBJACOORD" | "ACOORD" | "BCOORD" | "HCOORD" | "DCOORD" => {
                let k: usize = next()[0].parse().unwrap();
                for _ in 0..k {
                    let l = next();
                    let u = |i: usize| l[i].parse::<usize>().unwrap();
                    let f = |i: usize| l[i].parse::<f64>().unwrap();
                    match key {
                        "OBJACOORD" => {
                            p.c.insert(u(0), f(1));
                        }
                        "ACOORD" => p.a.push((u(0), u(1), f(2))),
                        "BCOORD" => {
                            p.b.insert(u(0), f(1));
                        }
                        "HCOORD" => p.h.push((u(0), u(1), u(2), u(3), f(4))),
                        _ => p.d.push((u(0), u(1), u(2), f(3))),
                    }
                }
            }
            "OBJBCOORD" => p.c0 = next()[0].parse().unwrap(),
            k => panic!("unexpected CBF keyword {k}"),
        }
    }
    p
}

/// Solves a read CBF problem with Clarabel: `min sign c'x` s.t. `s = b' - A' x`
/// in the cones; returns the CBF objective `c'x + c0`.
fn solve_cbf(p: &Cbf) -> f64 {
    let sign = if p.max { -1.0 } else { 1.0 };
    let mut rows: Vec<(BTreeMap<usize, f64>, f64)> = Vec::new();
    let mut cones = Vec::new();
    // Scalar constraints, cone by cone.
    let mut by_row: BTreeMap<usize, BTreeMap<usize, f64>> = BTreeMap::new();
    for &(i, k, v) in &p.a {
        *by_row.entry(i).or_default().entry(k).or_default() += v;
    }
    let mut first = 0;
    for (name, dim) in &p.cones {
        let idx: Vec<usize> = (first..first + dim).collect();
        first += dim;
        // Clarabel's exponential cone (x, y, z) is CBF's (z, y, x).
        let order: Vec<usize> = if name == "EXP" {
            idx.iter().rev().copied().collect()
        } else {
            idx
        };
        for i in order {
            // s = A x + b  <=>  s = b - (-A) x
            let coefs = by_row
                .get(&i)
                .map(|m| m.iter().map(|(&k, &v)| (k, -v)).collect())
                .unwrap_or_default();
            rows.push((coefs, p.b.get(&i).copied().unwrap_or(0.0)));
        }
        cones.push(match name.as_str() {
            "L=" => SupportedConeT::ZeroConeT(*dim),
            "L+" => SupportedConeT::NonnegativeConeT(*dim),
            "Q" => SupportedConeT::SecondOrderConeT(*dim),
            "EXP" => SupportedConeT::ExponentialConeT(),
            c => panic!("cone {c}"),
        });
    }
    // PSD constraints: svec (upper triangle by columns, sqrt 2 off the diagonal).
    for (ci, &n) in p.psd.iter().enumerate() {
        let mut coef: BTreeMap<(usize, usize), BTreeMap<usize, f64>> = BTreeMap::new();
        let mut cst: BTreeMap<(usize, usize), f64> = BTreeMap::new();
        for &(c, k, i, j, v) in &p.h {
            if c == ci {
                *coef
                    .entry((j.min(i), j.max(i)))
                    .or_default()
                    .entry(k)
                    .or_default() += v;
            }
        }
        for &(c, i, j, v) in &p.d {
            if c == ci {
                *cst.entry((j.min(i), j.max(i))).or_default() += v;
            }
        }
        for j in 0..n {
            for i in 0..=j {
                let f = if i == j {
                    1.0
                } else {
                    std::f64::consts::SQRT_2
                };
                let a = coef
                    .get(&(i, j))
                    .map(|m| m.iter().map(|(&k, &v)| (k, -v * f)).collect())
                    .unwrap_or_default();
                rows.push((a, f * cst.get(&(i, j)).copied().unwrap_or(0.0)));
            }
        }
        cones.push(SupportedConeT::PSDTriangleConeT(n));
    }
    let (mut ii, mut jj, mut vv) = (Vec::new(), Vec::new(), Vec::new());
    for (r, (a, _)) in rows.iter().enumerate() {
        for (&k, &v) in a {
            ii.push(r);
            jj.push(k);
            vv.push(v);
        }
    }
    let a = CscMatrix::new_from_triplets(rows.len(), p.n, ii, jj, vv);
    let b: Vec<f64> = rows.iter().map(|(_, b)| *b).collect();
    let q: Vec<f64> = (0..p.n)
        .map(|k| sign * p.c.get(&k).copied().unwrap_or(0.0))
        .collect();
    let pm = CscMatrix::<f64>::zeros((p.n, p.n));
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .build()
        .unwrap();
    let mut s = DefaultSolver::new(&pm, &q, &a, &b, &cones, settings).expect("setup");
    s.solve();
    assert_eq!(
        s.solution.status,
        SolverStatus::Solved,
        "{:?}",
        s.solution.status
    );
    let x = &s.solution.x;
    (0..p.n)
        .map(|k| p.c.get(&k).copied().unwrap_or(0.0) * x[k])
        .sum::<f64>()
        + p.c0
}

/// Exports `spec` (a text) to CBF and compares the value of the read-back
/// problem with `lmi solve`. Returns (lmi solve, CBF via Clarabel, the CBF text).
fn round_trip(name: &str, spec: &str) -> (f64, f64, String) {
    let path = temp(&format!("{name}.lmi"));
    std::fs::write(&path, spec).expect("write spec");
    let out = temp(&format!("{name}.cbf"));
    let (code, stdout, err) = lmi(&["export", &path, "--cbf", &out]);
    assert_eq!(code, 0, "{stdout}{err}");
    assert!(
        stdout.contains("wrote") && stdout.contains("CBF"),
        "{stdout}"
    );
    let (code, json, err) = lmi(&["solve", &path, "--json"]);
    assert_eq!(code, 0, "{json}{err}");
    let v: serde_json::Value = serde_json::from_str(&json).expect("json");
    assert_eq!(v["certified"], serde_json::json!(true), "{json}");
    let direct = v["objective"].as_f64().expect("objective");
    let text = std::fs::read_to_string(&out).expect("cbf");
    let via = solve_cbf(&read_cbf(&text));
    assert!(
        (direct - via).abs() <= 1e-6 * (1.0 + direct.abs()),
        "{name}: lmi solve {direct}, the CBF export {via}\n{text}"
    );
    (direct, via, text)
}

#[test]
fn logdet_with_exponential_and_semidefinite_cones() {
    // The max-volume ellipsoid in the box |x1| <= 1, |x2| <= 2: log 2.
    let (direct, _, text) = round_trip(
        "box",
        "var B : sym(2)\nvar d : mat(2, 1)\nsubject to\n  norm2(B * [1; 0]) <= 1 - [1 0] * d\n  norm2(B * [-1; 0]) <= 1 + [1 0] * d\n  norm2(B * [0; 1]) <= 2 - [0 1] * d\n  norm2(B * [0; -1]) <= 2 + [0 1] * d\nmaximize logdet(B)\n",
    );
    assert!((direct - 2f64.ln()).abs() < 1e-7, "{direct}");
    assert!(
        text.contains("OBJSENSE\nMAX") && text.contains("EXP 3") && text.contains("PSDCON"),
        "{text}"
    );
}

#[test]
fn second_order_cones_and_an_objective_constant() {
    // min ||X - C||_F + 5 over trace(X) = 0, C = [3 1; -2 2]: 5 / sqrt 2 + 5.
    let (direct, _, text) = round_trip(
        "fro",
        "data C = [3 1; -2 2]\nvar X : mat(2, 2)\nsubject to\n  trace(X) == 0\nminimize normfro(X - C) + 5\n",
    );
    assert!(
        (direct - (5.0 / 2f64.sqrt() + 5.0)).abs() < 1e-7,
        "{direct}"
    );
    assert!(
        text.contains("Q 5") && text.contains("L= 1") && text.contains("OBJBCOORD"),
        "{text}"
    );
}

#[test]
fn a_plain_sdp() {
    // maximize lambda_min(P) with trace(P) == 1 (the atoms pass): 1/3.
    let (direct, _, _) = round_trip(
        "sdp",
        "var P : sym(3)\nsubject to\n  trace(P) == 1\n  P[1, 2] .>= 0.01\nmaximize lambda_min(P)\n",
    );
    assert!(direct > 0.3 && direct < 1.0 / 3.0, "{direct}");
}

#[test]
fn sdpa_export_refuses_exponential_cones() {
    let path = temp("logdet.lmi");
    std::fs::write(
        &path,
        "var X : sym(2)\nsubject to\n  X <= I\nmaximize logdet(X)\n",
    )
    .unwrap();
    let out = temp("logdet.dat-s");
    let (code, stdout, err) = lmi(&["export", &path, "--sdpa", &out]);
    assert_eq!(code, 2, "{stdout}{err}");
    assert!(
        err.contains("no SDPA form") && err.contains("--cbf"),
        "{err}"
    );
}

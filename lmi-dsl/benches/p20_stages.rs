//! Where the time of one `lmi solve specs/der_program20.lmi` goes, stage by
//! stage, in process (medians over many repetitions).
//!
//! Run: `cargo bench -p lmi-dsl --bench p20_stages -- DIR [REPS [full]]` with DIR a
//! folder of `X0.csv`, `X1.csv`, `U0.csv` (the program20 bench writes them
//! under `$TMPDIR/lmi-bench-program20/T<T>`).

use lmi_dsl::check::CheckTolerances;
use lmi_dsl::cli_frontend::front;
use lmi_dsl::pipeline::solve_checked;
use lmi_dsl::program::bind_for_solve;
use lmi_dsl::solve::{solve, MergeMethod, SolverSettings};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

const SPEC_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../specs/der_program20.lmi");

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn time<R>(v: &mut Vec<f64>, f: impl FnOnce() -> R) -> R {
    let t = Instant::now();
    let r = f();
    v.push(t.elapsed().as_secs_f64() * 1e3);
    r
}

/// The O(T) work of the reduction: W' assembled, its thin QR, thin Q.
fn basis_parts(b: &lmi_dsl::elab::Bindings, reps: usize) {
    let ws: Vec<&faer::Mat<f64>> = ["X0", "X1", "U0"]
        .iter()
        .filter_map(|n| b.data.get(*n))
        .collect();
    let t = ws.first().map(|w| w.ncols()).unwrap_or(0);
    let p: usize = ws.iter().map(|w| w.nrows()).sum();
    let names = ["assemble W'", "qr", "thin Q", "row_space_basis_of (new)"];
    let mut tm: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for _ in 0..reps {
        let wt = time(&mut tm[0], || {
            let mut wt = faer::Mat::<f64>::zeros(t, p);
            let mut off = 0;
            for w in &ws {
                for i in 0..w.nrows() {
                    for j in 0..t {
                        wt[(j, off + i)] = w[(i, j)];
                    }
                }
                off += w.nrows();
            }
            wt
        });
        let qr = time(&mut tm[1], || wt.qr());
        let q = time(&mut tm[2], || qr.compute_thin_Q());
        std::hint::black_box(q);
        let bs = time(&mut tm[3], || {
            lmi_dsl::passes::reduce::row_space_basis_of(&ws)
        });
        std::hint::black_box(bs);
    }
    for (n, v) in names.iter().zip(tm.iter_mut()) {
        println!("  {n:<40} {:8.3} ms", median(v));
    }
}

/// The front end and the reduced binding, piece by piece.
fn sub_stages(b: &lmi_dsl::elab::Bindings, reps: usize) {
    use lmi_dsl::diagnostics::SourceFile;
    let text = std::fs::read_to_string(SPEC_PATH).unwrap_or_default();
    let file = SourceFile::new("der_program20.lmi", text.clone());
    let names = [
        "parse",
        "passes",
        "elaborate canonical",
        "elaborate source",
        "reduce::run",
        "elaborate reduced",
        "bind reduced",
    ];
    let mut t: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for _ in 0..reps {
        let spec = time(&mut t[0], || lmi_dsl::syntax::parse(&text)).unwrap();
        let canonical = time(&mut t[1], || {
            lmi_dsl::passes::run_all(&spec, &lmi_dsl::passes::PassSettings { eps: 1e-6 })
        })
        .unwrap();
        let _e = time(&mut t[2], || lmi_dsl::elab::elaborate(&canonical, &file));
        let _s = time(&mut t[3], || lmi_dsl::elab::elaborate(&spec, &file).ok());
        let red = time(&mut t[4], || {
            lmi_dsl::passes::reduce::run(&canonical, &b.data)
        })
        .unwrap();
        let el = time(&mut t[5], || lmi_dsl::elab::elaborate(&red.spec, &file)).unwrap();
        let mut data = red.data.clone();
        for d in &el.data {
            if let Some(m) = b.data.get(&d.name) {
                data.entry(d.name.clone()).or_insert_with(|| m.clone());
            }
        }
        let rb = lmi_dsl::elab::Bindings {
            data,
            params: b.params.clone(),
            strict_margin: b.strict_margin,
        };
        let _p = time(&mut t[6], || el.bind(&rb));
    }
    for (n, v) in names.iter().zip(t.iter_mut()) {
        println!("  {n:<40} {:8.3} ms", median(v));
    }
}

fn clarabel_variants(c: &lmi_dsl::compile::ConicProblem, reps: usize) {
    use clarabel::algebra::CscMatrix;
    use clarabel::solver::{DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver};
    let base = || {
        let mut b = DefaultSettingsBuilder::default();
        b.verbose(false);
        b
    };
    let variants: Vec<(&str, DefaultSettings<f64>)> = vec![
        ("default", base().build().unwrap()),
        (
            "no iter. refinement",
            base().iterative_refinement_enable(false).build().unwrap(),
        ),
        (
            "no equilibrate",
            base().equilibrate_enable(false).build().unwrap(),
        ),
        (
            "no chordal",
            base().chordal_decomposition_enable(false).build().unwrap(),
        ),
        (
            "merge none",
            base()
                .chordal_decomposition_merge_method("none".into())
                .build()
                .unwrap(),
        ),
        (
            "no presolve",
            base().presolve_enable(false).build().unwrap(),
        ),
        ("max_threads 1", base().max_threads(1).build().unwrap()),
        (
            "no chordal, no presolve, no equil",
            base()
                .chordal_decomposition_enable(false)
                .presolve_enable(false)
                .equilibrate_enable(false)
                .build()
                .unwrap(),
        ),
    ];
    let p = CscMatrix::<f64>::zeros((c.n, c.n));
    let a = c.a_csc();
    let cones = c.clarabel_cones();
    for (name, s) in variants {
        let (mut setup, mut run, mut it) = (vec![], vec![], 0);
        for _ in 0..reps {
            let t = Instant::now();
            let mut solver = DefaultSolver::new(&p, &c.q, &a, &c.b, &cones, s.clone()).unwrap();
            setup.push(t.elapsed().as_secs_f64() * 1e3);
            let t = Instant::now();
            solver.solve();
            run.push(t.elapsed().as_secs_f64() * 1e3);
            it = solver.solution.iterations;
        }
        println!(
            "  clarabel {name:<34} setup {:6.3} ms, solve {:6.3} ms, {it} iterations",
            median(&mut setup),
            median(&mut run)
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().filter(|a| a != "--bench").collect();
    let dir = PathBuf::from(
        args.get(1)
            .cloned()
            .unwrap_or_else(|| "/tmp/lmi-bench-program20/T50".into()),
    );
    let reps: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(200);
    // `full` as the third argument: no data reduction.
    let reduce = args.get(3).map(String::as_str) != Some("full");
    let data_args: Vec<String> = ["X0", "X1", "U0"]
        .iter()
        .map(|n| format!("{n}={}", dir.join(format!("{n}.csv")).display()))
        .collect();
    let names = [
        "front (read, parse, passes, elaborate)",
        "load data",
        "bind (+reduce)",
        "compile+solve+check",
        "summary text",
        "json text",
        "bare solve default",
        "bare solve merge none",
        "bare solve no chordal",
        "bare solve no presolve",
        "drop the bound problems",
    ];
    let mut t: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let settings = SolverSettings::default();
    let tol = CheckTolerances::default();
    let mut iters = BTreeMap::new();
    let mut last_conic = None;
    let mut last_bind = None;
    for _ in 0..reps {
        let Ok(f) = time(&mut t[0], || front(Path::new(SPEC_PATH), 1e-6)) else {
            eprintln!("front failed");
            return;
        };
        let Ok(data) = time(&mut t[1], || lmi_dsl::data::load_data_args(&data_args)) else {
            eprintln!("data failed");
            return;
        };
        let b = lmi_dsl::elab::Bindings {
            data,
            params: BTreeMap::from([("dr".to_string(), 0.01)]),
            strict_margin: Some(1e-6),
        };
        let Ok((source, canonical, _red)) = time(&mut t[2], || bind_for_solve(&f, &b, reduce))
        else {
            eprintln!("bind failed");
            return;
        };
        let Ok(out) = time(&mut t[3], || {
            solve_checked(&source, &canonical, &settings, &tol, true)
        }) else {
            eprintln!("solve failed");
            return;
        };
        let extra = [("parse", 0.0), ("bind", 0.0)];
        let s = time(&mut t[4], || {
            lmi_dsl::report::summary(&source, &out, &extra)
        });
        let j = time(&mut t[5], || {
            lmi_dsl::report::to_json(&source, &out, &extra).to_string()
        });
        std::hint::black_box((s, j));
        last_conic = Some(out.conic.clone());
        last_bind = Some(b.clone());
        time(&mut t[10], || drop((source, canonical)));
        for (k, s) in [
            (6, settings.clone()),
            (
                7,
                SolverSettings {
                    merge_method: MergeMethod::None,
                    ..settings.clone()
                },
            ),
            (
                8,
                SolverSettings {
                    chordal_decomposition: false,
                    ..settings.clone()
                },
            ),
            (
                9,
                SolverSettings {
                    presolve: false,
                    ..settings.clone()
                },
            ),
        ] {
            let r = time(&mut t[k], || solve(&out.conic, &s));
            iters.insert(k, (r.iterations, r.status.name()));
        }
    }
    if let Some(c) = last_conic.as_ref().filter(|_| reduce) {
        clarabel_variants(c, reps);
    }
    if let Some(b) = last_bind.as_ref().filter(|_| reduce) {
        sub_stages(b, reps);
        basis_parts(b, reps);
    }
    println!("stage medians over {reps} runs, {}:", dir.display());
    for (k, (n, v)) in names.iter().zip(t.iter_mut()).enumerate() {
        let it = iters
            .get(&k)
            .map(|(i, s)| format!(" ({i} iterations, {s})"))
            .unwrap_or_default();
        println!("  {n:<40} {:8.3} ms{it}", median(v));
    }
}

//! Inputs found by the fuzzers in `fuzz/` (and pathological ones written by
//! hand) run through the same code as the fuzz targets: the spec front end,
//! the data loaders and the SDPA reader must return an error or a result,
//! never panic, overflow the stack or allocate without bound.
//!
//! Each file of `tests/fuzz_regressions/{spec,data,sdpa,binary}/` is one input; files
//! listed in `EXPECTED` must also give the stated message. Runs on a thread
//! with a 2 MiB stack (the default of test threads), so a recursion that is
//! not bounded shows up here.

use lmi_dsl::diagnostics::{render, SourceFile};
use lmi_dsl::elab::Bindings;
use lmi_dsl::front::front_text;
use std::path::{Path, PathBuf};

/// (file, a substring of its error message).
const EXPECTED: &[(&str, &str)] = &[
    ("spec/deep_parens.lmi", "brackets nested more than 64 deep"),
    (
        "spec/deep_brackets.lmi",
        "brackets nested more than 64 deep",
    ),
    ("spec/long_sum.lmi", "more than 1000 operators"),
    ("spec/long_sum_lines.lmi", "more than 1000 operators"),
    ("spec/many_negations.lmi", "more than 1000 operators"),
    ("spec/many_transposes.lmi", "more than 1000 operators"),
    ("spec/huge_dim.lmi", "more than the supported 1000000"),
    (
        "spec/huge_dim_overflow.lmi",
        "more than the supported 1000000",
    ),
    (
        "spec/huge_sym.lmi",
        "scalar unknowns, more than the supported",
    ),
    // spec/huge_eye.lmi (`x * eye(900000) >= 0`) binds and compiles in a
    // bounded run since the PSD limit counts structural nonzeros (it is
    // diagonal, compiled as 900000 blocks of side 1).
    ("spec/huge_literal.lmi", "dimension too large"),
    // `He(0 * R * N) ... for all R`: the Young pass indexed an empty list
    // of R terms (found by the spec target, session 2).
    ("spec/young_cancelled_r.lmi", "cancel out"),
    // `var P : sym(4100)` with `-P >= 0`: 1.7e7 entries took more than 2 GB
    // to bind (an out-of-memory found by the spec target, session 2).
    ("spec/dense_sym_4100.lmi", "nonzero entries"),
    ("sdpa/huge_m.dat-s", "m = 100000000000000 but only"),
    ("sdpa/huge_block_count.dat-s", "blocks declared but only"),
    ("sdpa/huge_block.dat-s", "at most 10000000 is supported"),
    ("sdpa/huge_psd_total.dat-s", "more than 50000000 entries"),
    ("data/nan.csv", "is not finite"),
    ("data/ragged.csv", "row 2 has 1 entries, expected 2"),
    ("data/deep.json", "recursion limit"),
    ("binary/v73.mat", "v7.3 MAT-file (HDF5): these are not read"),
    (
        "binary/huge_npy_shape.npy",
        "needs more entries than the file has bytes",
    ),
    ("binary/deep_npy_header.npy", "nested more than"),
    ("binary/npy_header_4gb.npy", "at most 65536 are read"),
    ("binary/mat_huge_element.mat", "declares 4294967280 bytes"),
    ("binary/mat_zlib_garbage.mat", "is corrupt"),
    (
        "binary/mat_zlib_short.mat",
        "inflates to 8 bytes, its tag declares 4294967280",
    ),
    ("binary/mat_dims_overflow.mat", "do not agree"),
];

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions")
}

fn files(kind: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir().join(kind))
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.retain(|p| p.is_file());
    v.sort();
    v
}

fn expected(path: &Path) -> Option<&'static str> {
    let rel = path
        .strip_prefix(dir())
        .ok()?
        .to_string_lossy()
        .replace('\\', "/");
    EXPECTED.iter().find(|(f, _)| *f == rel).map(|(_, m)| *m)
}

/// What the `spec` fuzz target does; the error text, if any.
fn run_spec(text: &str) -> Option<String> {
    match front_text(SourceFile::new("fuzz.lmi", text), 1e-6) {
        Ok(front) => {
            let _ = lmi_dsl::syntax::print(&front.canonical);
            match lmi_dsl::program::bind_both(&front, &Bindings::default()) {
                Ok((_, canonical)) => match lmi_dsl::compile::compile(&canonical) {
                    Ok(_) => {
                        // As the fuzz target: the primal check at a point.
                        let x = vec![0.5; canonical.num_unknowns()];
                        let _ = lmi_dsl::check::check_primal(&canonical, &x, &Default::default());
                        None
                    }
                    Err(e) => Some(e.to_string()),
                },
                Err(e) => Some(e),
            }
        }
        Err((file, diags)) => Some(render(&file, &diags, false)),
    }
}

/// What the `data` fuzz target does (lmi-dsl's loaders); the error texts.
fn run_data(text: &str) -> Option<String> {
    let a = lmi_dsl::data::parse_text(text, "fuzz.csv").err();
    let b = lmi_dsl::data::parse_json(text, "fuzz.json").err();
    match (a, b) {
        (None, None) => None,
        (a, b) => Some(format!(
            "{}\n{}",
            a.map(|e| e.to_string()).unwrap_or_default(),
            b.map(|e| e.to_string()).unwrap_or_default()
        )),
    }
}

/// What the `binary` fuzz target does (the .npy and .mat readers); the
/// error texts, with the reasons of variables that are not read.
fn run_binary(bytes: &[u8]) -> Option<String> {
    let a = lmi_dsl::data::npy::parse_npy(bytes, "fuzz.npy").err();
    let b = match lmi_dsl::data::mat::parse_mat(bytes, "fuzz.mat") {
        Ok(vars) => vars
            .iter()
            .filter_map(|(n, m)| m.as_ref().err().map(|e| format!("{n}: {e}")))
            .collect::<Vec<_>>()
            .join("\n"),
        Err(e) => e.to_string(),
    };
    Some(format!(
        "{}\n{b}",
        a.map(|e| e.to_string()).unwrap_or_default()
    ))
}

/// What the `sdpa` fuzz target does; the error text, if any.
fn run_sdpa(text: &str) -> Option<String> {
    match lmi_dsl::sdpa::parse(text, "fuzz.dat-s") {
        Ok(d) => {
            let p = lmi_dsl::sdpa::to_problem(&d, "fuzz.dat-s");
            // As the fuzz target: compile (linear in the block sizes) only
            // within a budget that keeps the run short.
            let rows = d.cone_rows();
            if rows > 100_000 {
                return None;
            }
            let c = lmi_dsl::compile::compile(&p).err().map(|e| e.to_string());
            let _ = lmi_dsl::sdpa::write(&p);
            c
        }
        Err(e) => Some(e.to_string()),
    }
}

fn run_all(kind: &'static str, f: fn(&str) -> Option<String>) {
    let handle = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(move || {
            let list = files(kind);
            assert!(
                !list.is_empty(),
                "no files in tests/fuzz_regressions/{kind}"
            );
            for path in list {
                let bytes = std::fs::read(&path).unwrap_or_default();
                let Ok(text) = String::from_utf8(bytes) else {
                    continue; // the fuzz targets skip non-UTF-8 input too
                };
                let t0 = std::time::Instant::now();
                let err = f(&text);
                // A bounded run: generous, but far from a hang.
                assert!(
                    t0.elapsed().as_secs() < 60,
                    "{}: took {:?}",
                    path.display(),
                    t0.elapsed()
                );
                if let Some(want) = expected(&path) {
                    let got = err.unwrap_or_default();
                    assert!(
                        got.contains(want),
                        "{}: expected an error containing `{want}`, got:\n{got}",
                        path.display()
                    );
                }
            }
        })
        .expect("spawn the test thread");
    if let Err(e) = handle.join() {
        std::panic::resume_unwind(e);
    }
}

#[test]
fn spec_inputs_give_diagnostics_not_crashes() {
    run_all("spec", run_spec);
}

#[test]
fn data_inputs_give_errors_not_crashes() {
    run_all("data", run_data);
}

#[test]
fn binary_inputs_give_errors_not_crashes() {
    let handle = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(|| {
            let list = files("binary");
            assert!(
                !list.is_empty(),
                "no files in tests/fuzz_regressions/binary"
            );
            for path in list {
                let bytes = std::fs::read(&path).unwrap_or_default();
                let t0 = std::time::Instant::now();
                let err = run_binary(&bytes).unwrap_or_default();
                assert!(
                    t0.elapsed().as_secs() < 60,
                    "{}: took {:?}",
                    path.display(),
                    t0.elapsed()
                );
                if let Some(want) = expected(&path) {
                    assert!(
                        err.contains(want),
                        "{}: expected an error containing `{want}`, got:\n{err}",
                        path.display()
                    );
                }
            }
        })
        .expect("spawn the test thread");
    if let Err(e) = handle.join() {
        std::panic::resume_unwind(e);
    }
}

#[test]
fn sdpa_inputs_give_errors_not_crashes() {
    run_all("sdpa", run_sdpa);
}

/// Just under the limits, a long sum and many variables still work.
#[test]
fn sums_and_variables_under_the_limits_elaborate() {
    let handle = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(|| {
            for name in ["spec/sum_under_limit.lmi", "spec/many_vars.lmi"] {
                let text = std::fs::read_to_string(dir().join(name)).unwrap_or_default();
                assert!(!text.is_empty(), "{name} missing");
                assert_eq!(run_spec(&text), None, "{name}");
            }
        })
        .expect("spawn the test thread");
    if let Err(e) = handle.join() {
        std::panic::resume_unwind(e);
    }
}

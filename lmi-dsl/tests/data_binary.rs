//! `--data` in NumPy `.npy` and MATLAB level-5 `.mat` form: the checked-in
//! fixtures of `tests/data_binary/` (made by `make_fixtures.py` with numpy
//! and scipy), hand-built malformed files, and, where Python with numpy and
//! scipy is installed, random files written by them.

use faer::Mat;
use lmi_dsl::data::{load_data_args, load_matrix, mat, npy, DataError};
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data_binary")
        .join(name)
}

fn rows(m: &Mat<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

fn load(name: &str) -> Result<Mat<f64>, DataError> {
    load_matrix("A", &fixture(name))
}

fn err(name: &str) -> String {
    match load(name) {
        Ok(m) => panic!("{name}: read as {:?}", rows(&m)),
        Err(e) => e.to_string(),
    }
}

const A: [[f64; 3]; 2] = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.5]];

#[test]
fn npy_float64_c_and_fortran_order_read_the_same_matrix() {
    for f in ["a_f8_c.npy", "a_f8_fortran.npy"] {
        assert_eq!(
            rows(&load(f).unwrap()),
            A.map(|r| r.to_vec()).to_vec(),
            "{f}"
        );
    }
}

#[test]
fn npy_float32_int32_and_big_endian() {
    assert_eq!(
        rows(&load("a_f4.npy").unwrap()),
        vec![vec![1.5, -2.0], vec![0.25, 4.0]]
    );
    // 1-D: a column.
    assert_eq!(
        rows(&load("col_i4.npy").unwrap()),
        vec![vec![1.0], vec![-2.0], vec![3.0]]
    );
    assert_eq!(
        rows(&load("a_f8_big_endian.npy").unwrap()),
        vec![vec![1.0, 2.0], vec![3.0, 4.0]]
    );
}

#[test]
fn npy_errors_name_the_file_and_what_is_wrong() {
    let e = err("bad_3d.npy");
    assert!(
        e.contains("bad_3d.npy") && e.contains("shape (2, 2, 2) is 3-D"),
        "{e}"
    );
    let e = err("bad_complex.npy");
    assert!(
        e.contains("dtype `<c16` is not supported") && e.contains("complex"),
        "{e}"
    );
    let e = err("bad_nan.npy");
    assert!(
        e.contains("bad_nan.npy") && e.contains("row 2, column 1: NaN is not finite"),
        "{e}"
    );
    let e = err("bad_truncated.npy");
    assert!(
        e.contains("truncated") && e.contains("needs 48 bytes of data, the file has 44"),
        "{e}"
    );
}

/// A .npy preamble and header around `data`.
fn npy_bytes(header: &str, data: &[u8]) -> Vec<u8> {
    let mut h = header.to_string();
    while !(10 + h.len() + 1).is_multiple_of(64) {
        h.push(' ');
    }
    h.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(h.len() as u16).to_le_bytes());
    out.extend_from_slice(h.as_bytes());
    out.extend_from_slice(data);
    out
}

#[test]
fn hand_built_npy_files_give_errors_not_panics() {
    let ones: Vec<u8> = (0..4).flat_map(|_| 1.0f64.to_le_bytes()).collect();
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (b"not numpy".to_vec(), "not a NumPy .npy file"),
        (b"\x93NUMPY\x01".to_vec(), "truncated"),
        (b"\x93NUMPY\x09\x00\x10\x00".to_vec(), "version 9.0"),
        (
            b"\x93NUMPY\x01\x00\xff\x00{}".to_vec(),
            "truncated: the header",
        ),
        (
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (4294967296, 4294967296, 16), }",
                &ones,
            ),
            "needs more entries than the file has bytes",
        ),
        (
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2), }",
                &ones[..24],
            ),
            "needs 32 bytes of data, the file has 24",
        ),
        (
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }",
                &ones,
            ),
            "8 bytes after the data",
        ),
        (
            npy_bytes(
                "{'descr': '<M8[s]', 'fortran_order': False, 'shape': (4,), }",
                &ones,
            ),
            "dtype `<M8[s]` is not supported",
        ),
        (
            npy_bytes(
                "{'descr': [('a', '<f8')], 'fortran_order': False, 'shape': (4,), }",
                &ones,
            ),
            "structured",
        ),
        (
            npy_bytes("{'descr': '<f8', 'fortran_order': False, }", &ones),
            "one `'shape': (...)` entry",
        ),
        (
            npy_bytes(
                &format!(
                    "{{'descr': {}'<f8'{}, 'shape': (4,)}}",
                    "[".repeat(5000),
                    "]".repeat(5000)
                ),
                &ones,
            ),
            "nested more than",
        ),
        (
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': 'yes', 'shape': (4,), }",
                &ones,
            ),
            "not a valid .npy header",
        ),
        (
            npy_bytes(
                "{'descr': '<i8', 'fortran_order': False, 'shape': (1,), }",
                &i64::MAX.to_le_bytes(),
            ),
            "beyond 2^53",
        ),
        (
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (0, 3), }",
                &[],
            ),
            "empty",
        ),
    ];
    for (bytes, want) in cases {
        let e = npy::parse_npy(&bytes, "x.npy").unwrap_err().to_string();
        assert!(
            e.starts_with("x.npy: ") && e.contains(want),
            "want `{want}`, got: {e}"
        );
    }
    let ok = npy::parse_npy(
        &npy_bytes(
            "{'descr': '<f8', 'fortran_order': True, 'shape': (2, 2), }",
            &ones,
        ),
        "x.npy",
    )
    .unwrap();
    assert_eq!(rows(&ok), vec![vec![1.0, 1.0], vec![1.0, 1.0]]);
}

#[test]
fn mat_files_bind_every_matrix_by_name_compressed_or_not() {
    for f in ["named.mat", "named_z.mat"] {
        let p = fixture(f).display().to_string();
        let m = load_data_args(std::slice::from_ref(&p)).unwrap_or_else(|e| panic!("{f}: {e:?}"));
        assert_eq!(
            m.keys().cloned().collect::<Vec<_>>(),
            ["A", "B", "k", "n"],
            "{f}"
        );
        assert_eq!(rows(&m["A"]), A.map(|r| r.to_vec()).to_vec());
        assert_eq!(rows(&m["B"]), vec![vec![7.0], vec![8.0]]);
        assert_eq!(rows(&m["n"]), vec![vec![3.0]]);
        assert_eq!(rows(&m["k"]), vec![vec![1.0, 2.0]]);
        // One variable under another name, and NAME=FILE.mat (variable NAME).
        let one = load_data_args(&[format!("X={p}:B"), format!("A={p}")]).unwrap();
        assert_eq!(rows(&one["X"]), vec![vec![7.0], vec![8.0]]);
        assert_eq!(rows(&one["A"]), A.map(|r| r.to_vec()).to_vec());
    }
}

#[test]
fn mat_variables_of_other_kinds_are_named_in_errors() {
    let p = fixture("mixed.mat").display().to_string();
    // One numeric variable of a file with others is fine.
    let ok = load_data_args(&[format!("M={p}:A")]).unwrap();
    assert_eq!(rows(&ok["M"]), A.map(|r| r.to_vec()).to_vec());
    for (var, want) in [
        ("label", "a char array"),
        ("Z", "complex"),
        ("S", "a sparse matrix"),
        ("C", "a cell array"),
    ] {
        let e = load_data_args(&[format!("M={p}:{var}")]).unwrap_err();
        let e = e[0].to_string();
        assert!(
            e.contains("mixed.mat") && e.contains(&format!("variable `{var}`")) && e.contains(want),
            "{var}: {e}"
        );
    }
    // The whole file: the first variable that is not a numeric matrix is
    // an error naming it (nothing is dropped silently).
    let e = load_data_args(std::slice::from_ref(&p)).unwrap_err()[0].to_string();
    assert!(e.contains("variable `") && e.contains(":VAR"), "{e}");
    let e = load_data_args(&[format!("M={p}:nothere")]).unwrap_err()[0].to_string();
    assert!(
        e.contains("no matrix named `nothere`") && e.contains("A, label"),
        "{e}"
    );
    let e = err("bad_inf.mat");
    assert!(
        e.contains("variable `A`") && e.contains("row 1, column 3: inf is not finite"),
        "{e}"
    );
    let e = load_matrix("T", &fixture("bad_3d.mat"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("variable `T`") && e.contains("3-D array (2x2x2)"),
        "{e}"
    );
}

#[test]
fn mat_v73_and_other_files_are_refused_clearly() {
    let e = load_data_args(&[fixture("v73.mat").display().to_string()]).unwrap_err()[0].to_string();
    assert!(
        e.contains("v7.3") && e.contains("not read") && e.contains("-v7"),
        "{e}"
    );
    let e = mat::parse_mat(b"\x89HDF\r\n\x1a\n", "h.mat")
        .unwrap_err()
        .to_string();
    assert!(e.contains("v7.3"), "{e}");
    let e = mat::parse_mat(b"1 2 3\n", "t.mat").unwrap_err().to_string();
    assert!(e.contains("not a MATLAB level-5 MAT-file"), "{e}");
}

#[test]
fn written_mat_files_read_back_exactly() {
    let m = Mat::from_fn(3, 4, |i, j| (i as f64 + 1.0) / (j as f64 + 3.0) - 0.1);
    for compress in [false, true] {
        let bytes = mat::write_mat(&[("M", m.as_ref()), ("Mt", m.transpose())], compress);
        let vars = mat::parse_mat(&bytes, "w.mat").unwrap();
        assert_eq!(vars.len(), 2);
        assert_eq!(vars[0].0, "M");
        assert_eq!(rows(vars[0].1.as_ref().unwrap()), rows(&m));
        assert_eq!(
            rows(vars[1].1.as_ref().unwrap()),
            rows(&m.transpose().to_owned())
        );
    }
}

/// Every prefix and many one-byte corruptions of the fixtures: an error or
/// a matrix, never a panic.
#[test]
fn damaged_fixtures_give_errors_not_panics() {
    for f in [
        "named.mat",
        "named_z.mat",
        "mixed.mat",
        "a_f8_c.npy",
        "a_f4.npy",
        "col_i4.npy",
    ] {
        let bytes = std::fs::read(fixture(f)).unwrap();
        let run = |b: &[u8]| {
            if f.ends_with(".mat") {
                let _ = mat::parse_mat(b, f);
            } else {
                let _ = npy::parse_npy(b, f);
            }
        };
        for n in 0..bytes.len() {
            run(&bytes[..n]);
        }
        for k in 0..bytes.len() {
            for v in [0u8, 0xff, 0x7f, 0x80, bytes[k] ^ 1] {
                let mut b = bytes.clone();
                b[k] = v;
                run(&b);
            }
        }
    }
}

/// Hand-built MAT elements: a double stored as uint8 (as MATLAB saves
/// integer-valued doubles), the small element format, big-endian files.
#[test]
fn hand_built_mat_elements() {
    fn header(endian: &[u8; 2]) -> Vec<u8> {
        let mut h = b"MATLAB 5.0 MAT-file, hand-built".to_vec();
        h.resize(116, b' ');
        h.extend_from_slice(&[0; 8]);
        if endian == b"IM" {
            h.extend_from_slice(&0x0100u16.to_le_bytes());
        } else {
            h.extend_from_slice(&0x0100u16.to_be_bytes());
        }
        h.extend_from_slice(endian);
        h
    }
    fn el(out: &mut Vec<u8>, kind: u32, data: &[u8], be: bool) {
        let w = |v: u32| if be { v.to_be_bytes() } else { v.to_le_bytes() };
        out.extend_from_slice(&w(kind));
        out.extend_from_slice(&w(data.len() as u32));
        out.extend_from_slice(data);
        out.resize(out.len().div_ceil(8) * 8, 0);
    }
    for be in [false, true] {
        let w = |v: u32| if be { v.to_be_bytes() } else { v.to_le_bytes() };
        let mut content = Vec::new();
        let mut flags = w(6).to_vec();
        flags.extend_from_slice(&[0; 4]);
        el(&mut content, 6, &flags, be);
        let mut dims = w(2).to_vec();
        dims.extend_from_slice(&w(2));
        el(&mut content, 5, &dims, be);
        // The name in the small element format: 2 bytes, type miINT8.
        let small = (2u32 << 16) | 1; // the same word in either byte order
        content.extend_from_slice(&w(small));
        content.extend_from_slice(b"Ab\0\0");
        // Doubles stored as uint8.
        el(&mut content, 2, &[1, 2, 3, 250], be);
        let mut file = header(if be { b"MI" } else { b"IM" });
        el(&mut file, 14, &content, be);
        let vars = mat::parse_mat(&file, "h.mat").unwrap_or_else(|e| panic!("be={be}: {e}"));
        assert_eq!(vars[0].0, "Ab");
        assert_eq!(
            rows(vars[0].1.as_ref().unwrap()),
            vec![vec![1.0, 3.0], vec![2.0, 250.0]],
            "be={be}"
        );
        // The dimensions and the data disagree: the variable is named.
        let mut bad = content.clone();
        bad.truncate(bad.len() - 16);
        el(&mut bad, 2, &[1, 2, 3], be);
        let mut file = header(if be { b"MI" } else { b"IM" });
        el(&mut file, 14, &bad, be);
        let e = mat::parse_mat(&file, "h.mat").unwrap()[0]
            .1
            .clone()
            .unwrap_err();
        assert!(e.contains("dimensions 2x2 and 3 stored entries"), "{e}");
    }
}

/// Random arrays written by numpy and scipy (when installed) read back
/// exactly.
#[test]
fn files_written_by_numpy_and_scipy_read_back() {
    let script = r#"
import sys, numpy as np, scipy.io
d = sys.argv[1]
rng = np.random.default_rng(7)
a = rng.standard_normal((5, 7))
np.save(d + '/c.npy', a)
np.save(d + '/f.npy', np.asfortranarray(a))
np.save(d + '/s.npy', a.astype(np.float32))
scipy.io.savemat(d + '/m.mat', {'a': a, 'v': a[:, 0]}, do_compression=True)
scipy.io.savemat(d + '/u.mat', {'a': a}, do_compression=False)
np.savetxt(d + '/a.csv', a, delimiter=',', fmt='%.17g')
"#;
    let dir = std::env::temp_dir().join(format!("lmi-binary-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ran = std::process::Command::new("python3")
        .arg("-c")
        .arg(script)
        .arg(&dir)
        .output();
    match ran {
        Ok(o) if o.status.success() => {}
        Ok(o) => {
            eprintln!(
                "SKIPPED files_written_by_numpy_and_scipy_read_back: python3 with numpy and scipy is not usable here (`pip install numpy scipy`): {}",
                String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or("")
            );
            return;
        }
        Err(e) => {
            eprintln!("SKIPPED files_written_by_numpy_and_scipy_read_back: no python3 ({e})");
            return;
        }
    }
    let text = load_matrix("a", &dir.join("a.csv")).unwrap();
    for f in ["c.npy", "f.npy", "m.mat", "u.mat"] {
        let m = load_matrix("a", &dir.join(f)).unwrap();
        assert_eq!(rows(&m), rows(&text), "{f}");
    }
    let s = load_matrix("a", &dir.join("s.npy")).unwrap();
    for i in 0..5 {
        for j in 0..7 {
            assert_eq!(s[(i, j)], f64::from(text[(i, j)] as f32));
        }
    }
    // A 1-D vector saved by savemat is a 1 x n row.
    let v = load_matrix("v", &dir.join("m.mat")).unwrap();
    assert_eq!((v.nrows(), v.ncols()), (1, 5));
    assert_eq!(v[(0, 3)], text[(3, 0)]);
    let _ = std::fs::remove_dir_all(&dir);
}

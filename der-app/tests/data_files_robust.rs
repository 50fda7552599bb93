//! The data-set reader on the inputs found by the `data` fuzz target
//! (`fuzz/`, files in `lmi-dsl/tests/fuzz_regressions/data/`): an error or a
//! data set, never a panic; what is read writes back and reads again as the
//! same data set. And output files: a missing or unwritable target
//! directory is a clear error.

use der_app::data::csv::{parse_data_set, to_csv_string};
use der_app::files::write_atomic;
use std::path::{Path, PathBuf};

fn inputs() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut v = Vec::new();
    let d = root.join("../lmi-dsl/tests/fuzz_regressions/data");
    let rd = std::fs::read_dir(&d)
        .unwrap_or_else(|e| panic!("the regression inputs {}: {e}", d.display()));
    v.extend(
        rd.filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file()),
    );
    v.sort();
    v
}

#[test]
fn fuzz_inputs_give_errors_not_panics() {
    let files = inputs();
    assert!(!files.is_empty(), "no regression inputs found");
    for p in files {
        let Ok(text) = String::from_utf8(std::fs::read(&p).unwrap_or_default()) else {
            continue;
        };
        if let Ok(ds) = parse_data_set(&text, "fuzz.csv") {
            let again = to_csv_string(&ds);
            let back = parse_data_set(&again, "again.csv").unwrap_or_else(|e| {
                panic!("{}: a data set read does not read back: {e}", p.display())
            });
            assert_eq!(back, ds, "{}: written and read back differs", p.display());
        }
    }
}

#[test]
fn writing_into_a_missing_directory_is_a_clear_error() {
    let dir = std::env::temp_dir().join(format!("der-no-such-dir-{}", std::process::id()));
    let e = write_atomic(&dir.join("out.csv"), "x\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("does not exist"), "{e}");
    assert!(e.contains(&dir.display().to_string()), "{e}");
}

#[test]
fn writing_over_a_directory_or_under_a_file_is_an_error() {
    let base = std::env::temp_dir().join(format!("der-out-{}", std::process::id()));
    std::fs::create_dir_all(&base).unwrap();
    let file = base.join("plain.txt");
    std::fs::write(&file, "keep\n").unwrap();
    let e = write_atomic(&file.join("out.csv"), "x\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("not a directory"), "{e}");
    // The target is a directory: the rename fails, nothing is left behind.
    let sub = base.join("sub");
    std::fs::create_dir_all(&sub).unwrap();
    assert!(write_atomic(&sub, "x\n").is_err());
    let left: Vec<_> = std::fs::read_dir(&base)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep\n");
}

#[cfg(unix)]
#[test]
fn writing_into_a_read_only_directory_is_a_clear_error() {
    use std::os::unix::fs::PermissionsExt;
    let dir = std::env::temp_dir().join(format!("der-ro-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o555)).unwrap();
    let r = write_atomic(&dir.join("out.csv"), "x\n");
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).unwrap();
    // root (as CI runs) ignores directory permission bits: there the
    // unwritable directory is /sys, which refuses new files even to root.
    let r = match r {
        Ok(()) => write_atomic(Path::new("/sys/der-test-out.csv"), "x\n"),
        e => e,
    };
    let e = r
        .expect_err("an unwritable directory is an error")
        .to_string();
    assert!(e.contains("cannot write in the directory"), "{e}");
}

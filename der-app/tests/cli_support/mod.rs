//! Running the `der` binary in the CLI tests, and checking the report
//! directories it writes.

#![allow(dead_code)] // each test file uses part of it

use std::path::Path;
use std::process::{Command, Output};

/// Runs `der ARGS`.
pub fn der(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_der"))
        .args(args)
        .output()
        .expect("runs the der binary")
}

/// `report.md` in `dir` contains every needle, and every file is there
/// with more than 100 bytes.
pub fn assert_report(dir: &Path, needles: &[&str], files: &[&str]) {
    let report = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    for needle in needles {
        assert!(report.contains(needle), "{needle}: {report}");
    }
    for f in files {
        let len = std::fs::metadata(dir.join(f)).map(|m| m.len()).unwrap_or(0);
        assert!(len > 100, "{f}: {len} bytes");
    }
}

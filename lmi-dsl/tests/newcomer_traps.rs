//! The traps a new user falls into (issue 15, item 5), each as the user meets
//! it: through the `lmi` binary or the library entry point.

use lmi_dsl::diagnostics::SourceFile;
use lmi_dsl::front::front_text;
use lmi_dsl::program::{Program, ProgramError, SolveOptions};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "support/lmi_cli.rs"]
mod lmi_cli;
use lmi_cli::{lmi, root};

/// A file in a fresh directory of this test binary.
fn write(name: &str, contents: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lmi_traps_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, contents).expect("write");
    p
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

fn spec_error(text: &str) -> String {
    match Program::from_text("t.lmi", text, 1e-6) {
        Err(ProgramError::Spec(d)) => d.to_string(),
        Err(e) => panic!("expected a spec error, got {e}"),
        Ok(_) => panic!("expected a spec error for:\n{text}"),
    }
}

#[test]
fn empty_programs_get_a_message_and_no_solve() {
    let cases: &[(&str, &str, &str)] = &[
        ("empty.lmi", "", "empty program"),
        ("comment.lmi", "# nothing yet\n", "empty program"),
        ("only_subject_to.lmi", "subject to\n", "no variable"),
        ("no_var.lmi", "data A = eye(2)\nsubject to\n", "no variable"),
        (
            "no_constraint.lmi",
            "var x : scalar\nminimize x\n",
            "no constraint",
        ),
        (
            "empty_subject_to.lmi",
            "var P : sym(2)\nsubject to\nminimize trace(P)\n",
            "no constraint",
        ),
    ];
    for (name, text, want) in cases {
        let p = write(name, text.as_bytes());
        for cmd in ["check", "solve"] {
            let (code, out, err) = lmi(&[cmd, s(&p)]);
            assert_eq!(code, 2, "{cmd} {name}: {out}{err}");
            assert!(err.contains(want), "{cmd} {name}: {err}");
            assert!(err.contains("nothing to solve"), "{cmd} {name}: {err}");
            assert!(!err.contains("panicked"), "{cmd} {name}: {err}");
            assert!(!out.contains("ok:") && !out.contains("attempt"), "{out}");
        }
        let d = spec_error(text);
        assert!(d.contains(want), "{d}");
    }
}

#[test]
fn check_does_not_say_ok_for_what_solve_refuses() {
    // Inline data used where an LMI needs it symmetric.
    let p = write(
        "inline_nonsym.lmi",
        b"data Q : 2 x 2 = [1 2; 3 4]\nvar P : sym(2)\nsubject to\n  P + Q >= 0\nminimize trace(P)\n",
    );
    let (code_solve, _, err_solve) = lmi(&["solve", s(&p)]);
    assert_eq!(code_solve, 2, "{err_solve}");
    let (code, out, err) = lmi(&["check", s(&p)]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(!out.contains("ok"), "ok printed with an error: {out}");
    assert!(err.contains("symmetric"), "{err}");
    // Over the size limit, all sizes constant.
    let (code, out, err) = lmi(&["check", "lmi-dsl/tests/fuzz_regressions/spec/huge_sym.lmi"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(!out.contains("ok"), "{out}");
    assert!(err.contains("more than the supported"), "{err}");
    // A zero margin for strict inequalities.
    let (code, out, err) = lmi(&["check", "specs/lyapunov.lmi", "--param", "eps=0"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(!out.contains("ok"), "{out}");
    assert!(err.contains("non-positive margin"), "{err}");
    // And the symmetric inline case is fine, with the bound counts.
    let p = write(
        "inline_sym.lmi",
        b"data Q : 2 x 2 = [1 2; 2 5]\nvar P : sym(2)\nsubject to\n  P + Q >= 0\nminimize trace(P)\n",
    );
    let (code, out, err) = lmi(&["check", s(&p)]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("bound: 3 scalar unknowns, 1 constraint(s)"),
        "{out}"
    );
}

#[test]
fn diag_variable_elementwise_bounds_only_its_diagonal() {
    let p = Program::from_text(
        "d.lmi",
        "var D : diag(3)\nsubject to\n  D .>= 0.1\nminimize trace(D)\n",
        1e-6,
    )
    .expect("spec");
    let sol = p
        .solve(BTreeMap::new(), BTreeMap::new(), &SolveOptions::default())
        .expect("solve");
    assert!(sol.certified(), "{}: {:?}", sol.status(), sol.failures());
    let f = sol.outcome.objective(&sol.problem).expect("objective");
    assert!((f - 0.3).abs() < 1e-6, "trace(D) = {f}");
    let d = sol.variable("D").expect("D");
    for i in 0..3 {
        assert!((d[(i, i)] - 0.1).abs() < 1e-6, "{:?}", d[(i, i)]);
    }
    // `.<=` and the scalar on the left as well.
    let p = Program::from_text(
        "d.lmi",
        "var D : diag(2)\nsubject to\n  1 .>= D\nmaximize trace(D)\n",
        1e-6,
    )
    .expect("spec");
    let sol = p
        .solve(BTreeMap::new(), BTreeMap::new(), &SolveOptions::default())
        .expect("solve");
    assert!(sol.certified(), "{}", sol.status());
    let f = sol.outcome.objective(&sol.problem).expect("objective");
    assert!((f - 2.0).abs() < 1e-6, "trace(D) = {f}");
    // A full matrix on the other side still constrains every entry
    // (`0 >= 1` off the diagonal: infeasible, as written).
    let p = Program::from_text(
        "d.lmi",
        "data C : 2 x 2 = [1 1; 1 1]\nvar D : diag(2)\nsubject to\n  D .>= C\n",
        1e-6,
    )
    .expect("spec");
    let sol = p
        .solve(BTreeMap::new(), BTreeMap::new(), &SolveOptions::default())
        .expect("solve");
    assert!(sol.status().is_primal_infeasible(), "{}", sol.status());
}

#[test]
fn matlab_block_row_with_a_minus_is_an_error() {
    let d = spec_error("var P : sym(2)\nsubject to\n  [P -P] .<= 0\n");
    assert!(d.contains("ambiguous `-` inside brackets"), "{d}");
    assert!(d.contains("t.lmi:3:6"), "{d}");
    assert!(d.contains("[M, -N]"), "{d}");
    // Unambiguous forms are accepted.
    for ok in ["[P, -P]", "[P - P, P]", "[P-P, P]", "(P -P)"] {
        let text = format!("var P : sym(2)\nsubject to\n  {ok} .<= 1\n");
        assert!(
            Program::from_text("t.lmi", &text, 1e-6).is_ok(),
            "{ok} rejected"
        );
    }
    // A matrix of numbers keeps MATLAB's reading: two entries.
    assert!(Program::from_text(
        "t.lmi",
        "var x : scalar\nsubject to\n  [1 -2] .<= x\n",
        1e-6
    )
    .is_ok());
}

#[test]
fn unbounded_has_its_own_exit_code_listed_in_help() {
    let p = write(
        "unbounded.lmi",
        b"var x : scalar\nsubject to\n  x .>= 0\nmaximize x\n",
    );
    let (code, out, err) = lmi(&["solve", s(&p)]);
    assert_eq!(code, lmi_dsl::report::EXIT_UNBOUNDED, "{out}{err}");
    let (code, out, err) = lmi(&[
        "solve",
        "specs/lyapunov.lmi",
        "--data",
        "A=specs/data/lyapunov_unstable.csv",
    ]);
    assert_eq!(code, lmi_dsl::report::EXIT_INFEASIBLE, "{out}{err}");
    assert_ne!(
        lmi_dsl::report::EXIT_UNBOUNDED,
        lmi_dsl::report::EXIT_INFEASIBLE
    );
    let (code, out, _) = lmi(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("Exit codes:"), "{out}");
    assert!(out.contains("3  infeasible"), "{out}");
    assert!(out.contains("6  unbounded"), "{out}");
}

#[test]
fn byte_order_marks_are_accepted() {
    let spec = std::fs::read(root().join("specs/lyapunov.lmi")).expect("spec");
    let data = std::fs::read(root().join("specs/data/lyapunov_stable.csv")).expect("data");
    let bom = |b: &[u8]| [&[0xEF, 0xBB, 0xBF][..], b].concat();
    let sp = write("bom.lmi", &bom(&spec));
    let dp = write("bom.csv", &bom(&data));
    let (code, out, err) = lmi(&["check", s(&sp)]);
    assert_eq!(code, 0, "{out}{err}");
    let arg = format!("A={}", s(&dp));
    let (code, out, err) = lmi(&["solve", s(&sp), "--data", &arg]);
    assert_eq!(code, 0, "{out}{err}");
    let json = write("bom.json", &bom(br#"{"A": [[-1, 2], [0, -3]]}"#));
    let (code, out, err) = lmi(&["solve", s(&sp), "--data", s(&json)]);
    assert_eq!(code, 0, "{out}{err}");
    // The library entry point too; the place of an error is still right.
    let text = String::from_utf8(bom(b"var P : sym(2)\nsubject to\n  P >= Q\n")).expect("utf-8");
    let d = spec_error(&text);
    assert!(d.contains("t.lmi:3:8"), "{d}");
}

/// Runs `lmi ARGS` with stdout and stderr on a pipe whose reader is gone.
fn lmi_into_closed_pipe(args: &[&str]) -> i32 {
    let script = r#"exec 3> >(exec true); sleep 0.3; "$@" >&3 2>&3; echo "$?""#;
    let out = Command::new("bash")
        .arg("-c")
        .arg(script)
        .arg("lmi")
        .arg(env!("CARGO_BIN_EXE_lmi"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("bash runs");
    let text = String::from_utf8_lossy(&out.stdout);
    text.trim()
        .parse()
        .unwrap_or_else(|_| panic!("exit code: {text:?}"))
}

#[test]
fn a_closed_pipe_keeps_the_exit_code() {
    if Command::new("bash").arg("-c").arg("true").output().is_err() {
        eprintln!("no bash: skipped");
        return;
    }
    assert_eq!(lmi_into_closed_pipe(&["check", "specs/lyapunov.lmi"]), 0);
    assert_eq!(
        lmi_into_closed_pipe(&["check", "lmi-dsl/tests/golden/many_errors.lmi"]),
        2
    );
    assert_eq!(
        lmi_into_closed_pipe(&[
            "solve",
            "specs/lyapunov.lmi",
            "--data",
            "A=specs/data/lyapunov_stable.csv"
        ]),
        0
    );
}

#[test]
fn other_languages_syntax_gets_hints() {
    let d = spec_error("var P : sym(2)\nsubject to\n  P >> 0\n");
    assert!(d.contains("syntax error"), "{d}");
    assert!(d.contains("hint: `>>` and `<<` are not operators"), "{d}");
    let d = spec_error("var P : sym(2)\nsubject to\n  P << I\n");
    assert!(d.contains("hint: `>>` and `<<`"), "{d}");
    let d = spec_error("var X : mat(2, 2)\nvar g : scalar\nsubject to\n  X(1,2) .>= g\n");
    assert!(d.contains("unknown function `X`"), "{d}");
    assert!(
        d.contains("declared here as a matrix, not a function"),
        "{d}"
    );
}

#[test]
fn unused_variables_are_warned_about() {
    let text =
        "var P : sym(2)\nvar Q : sym(2)\nvar g : scalar\nsubject to\n  P > 0\noutput G = g\n";
    let f = front_text(SourceFile::new("u.lmi", text), 1e-6).unwrap_or_else(|_| panic!("spec"));
    let names: Vec<&str> = f.warnings.iter().map(|w| w.message.as_str()).collect();
    assert_eq!(
        names,
        ["variable `Q` is not used", "variable `g` is not used"]
    );
    let p = write("unused.lmi", text.as_bytes());
    let (code, out, err) = lmi(&["check", s(&p)]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(err.contains("warning: variable `Q` is not used"), "{err}");
    assert!(err.contains("unused.lmi:2:5"), "{err}");
    // None for a spec that uses all its variables.
    let (_, _, err) = lmi(&["check", "specs/lyapunov.lmi"]);
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn a_huge_certified_solution_is_warned_about() {
    let p = write(
        "huge.lmi",
        b"var x : scalar\nsubject to\n  1e-8 * x .>= 1\nminimize x\n",
    );
    let (code, out, err) = lmi(&["solve", s(&p)]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        err.contains("warning: `x` has entries up to 1.000e8"),
        "{err}"
    );
    // Not for an ordinary one.
    let (code, _, err) = lmi(&[
        "solve",
        "specs/lyapunov.lmi",
        "--data",
        "A=specs/data/lyapunov_stable.csv",
    ]);
    assert_eq!(code, 0);
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn a_strict_constraint_at_its_margin_is_warned_about() {
    let p = write(
        "at_margin.lmi",
        b"var x : scalar\nsubject to\n  x > 0\nminimize x\n",
    );
    let (code, out, err) = lmi(&["solve", s(&p)]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        err.contains("warning: the strict constraint `x > 0` holds only at its margin"),
        "{err}"
    );
    // A strict constraint with room to spare: no warning.
    let p = write(
        "inside.lmi",
        b"var x : scalar\nsubject to\n  x > 0\n  x .>= 1\nminimize x\n",
    );
    let (code, out, err) = lmi(&["solve", s(&p)]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn a_trailing_comment_is_not_part_of_the_constraint_text() {
    let p = write(
        "comment_label.lmi",
        b"dim n = 2\nvar P : sym(n)\nsubject to\n  pos: P >= I  # the label's note\nminimize trace(P)\n",
    );
    let (code, out, err) = lmi(&["solve", s(&p)]);
    assert_eq!(code, 0, "{out}{err}");
    let line = out
        .lines()
        .find(|l| l.contains("[ok] pos:"))
        .unwrap_or_else(|| panic!("no check line for `pos`:\n{out}"));
    assert!(!line.contains('#'), "comment in the check line: {line}");
    assert!(line.contains("pos: P >= I"), "{line}");
}

#[test]
fn an_uncertain_name_outside_its_for_all_is_named_as_such() {
    let text = "dim n = 2\ndim q = 1\ndata E : n x q = [1; 0]\nvar P : sym(n)\n\
                uncertain R = E * D where D * D' <= 1\nsubject to\n  c1: P + R * R' >= I\n\
                minimize trace(P)\n";
    let e = spec_error(text);
    assert!(
        e.contains("`R` is uncertain but the constraint does not say `for all R`"),
        "{e}"
    );
    assert!(e.contains("t.lmi:7:3"), "{e}");
    assert!(!e.contains("unknown name"), "{e}");
}

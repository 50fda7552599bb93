//! `lmi solve --html OUT`: one self-contained page per solve (status and
//! level badges, the checks with their margins, variables, outputs,
//! attempts, timings, the spec), checked as text and, where Chromium is
//! installed, in a real browser (screenshot under target/browser/).

#[path = "support/lmi_cli.rs"]
mod lmi_cli;
use lmi_cli::{lmi, root};

#[path = "../../tests/browser/support.rs"]
mod browser;

fn out_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("lmi-html-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

/// No fetch from outside: no script, no stylesheet link, no http(s) `src` or `href`.
fn assert_self_contained(h: &str) {
    assert!(
        h.starts_with("<!DOCTYPE html>"),
        "{}",
        &h[..80.min(h.len())]
    );
    assert!(h.trim_end().ends_with("</html>"));
    let lower = h.to_ascii_lowercase();
    assert!(!lower.contains("<script"), "a script");
    assert!(!lower.contains("<link"), "a link element");
    for attr in [
        "src=\"http",
        "href=\"http",
        "src='http",
        "href='http",
        "url(http",
        "@import",
    ] {
        assert!(!lower.contains(attr), "`{attr}` in the page");
    }
}

#[test]
fn solve_html_has_status_checks_variables_outputs_and_the_spec() {
    let d = out_dir("lqr");
    let page = d.join("lqr.html");
    let (code, stdout, stderr) = lmi(&[
        "solve",
        "specs/lqr.lmi",
        "--data",
        "specs/data/lqr_double_integrator.json",
        "--html",
        page.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    // The summary still goes to stdout, then where the page went.
    assert!(stdout.contains("status: solved"), "{stdout}");
    assert!(
        stdout.contains(&format!("wrote {}", page.display())),
        "{stdout}"
    );
    let h = std::fs::read_to_string(&page).expect("page written");
    assert_self_contained(&h);
    // Verdicts at a glance: the solver's status and the check's level.
    assert!(
        h.contains("<span class=\"badge pass\">solved</span>"),
        "{h}"
    );
    assert!(
        h.contains("<span class=\"badge pass\">certified</span>"),
        "{h}"
    );
    // Sections, linked from the contents.
    for s in [
        "Checks",
        "Variables",
        "Outputs",
        "Attempts",
        "Timings",
        "Spec",
        "Terminal summary",
    ] {
        assert!(h.contains(&format!("</span> {s} <a")), "no {s} section");
    }
    let toc = h.split("<nav class=\"toc\"").nth(1).expect("contents");
    let links = toc.matches("<a href=\"#s").count();
    assert!(links >= 5, "{links} links in the contents");
    // The checks with their margins and slacks, one row per constraint.
    let summary_checks = stdout.lines().filter(|l| l.starts_with("  [ok]")).count();
    assert!(summary_checks >= 1, "{stdout}");
    let checks = h.split("class=\"badge pass\">ok</span>").count() - 1;
    assert_eq!(checks, summary_checks, "one ok badge per check");
    assert!(h.contains("<th>margin</th>") && h.contains("<th>slack</th>"));
    // P and K (the README: K = [1 sqrt3]).
    assert!(
        h.contains("<code>P</code>") && h.contains("<code>K</code>"),
        "{h}"
    );
    assert!(h.contains("1.732051e0"), "sqrt 3 in K or P");
    // The spec's text, escaped (`<=` becomes `&lt;=`).
    let spec = std::fs::read_to_string(root().join("specs/lqr.lmi")).expect("spec");
    let first = spec
        .lines()
        .find(|l| l.contains("<=") || l.contains(">="))
        .expect("an LMI line");
    let escaped = first
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('\'', "&#39;");
    assert!(h.contains(&escaped), "{escaped}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn solve_html_of_an_infeasible_problem_and_of_a_bisection() {
    let d = out_dir("other");
    let page = d.join("unstable.html");
    let (code, stdout, stderr) = lmi(&[
        "solve",
        "specs/lyapunov.lmi",
        "--data",
        "A=specs/data/lyapunov_unstable.csv",
        "--json",
        "--html",
        page.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 3, "{stdout}{stderr}");
    // Under --json stdout is the JSON object alone.
    let v: serde_json::Value = serde_json::from_str(&stdout).expect("stdout is JSON");
    assert_eq!(v["status"], "infeasible");
    assert!(stderr.contains("wrote "), "{stderr}");
    let h = std::fs::read_to_string(&page).expect("page");
    assert_self_contained(&h);
    assert!(
        h.contains("<span class=\"badge info\">infeasible</span>"),
        "{h}"
    );
    assert!(
        h.contains("Certificate of"),
        "the infeasibility certificate"
    );

    let page = d.join("decay.html");
    let (code, stdout, stderr) = lmi(&[
        "solve",
        "specs/decay_rate.lmi",
        "--data",
        "A=specs/data/decay_rate_A.csv",
        "--html",
        page.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    let h = std::fs::read_to_string(&page).expect("page");
    assert_self_contained(&h);
    assert!(
        h.contains(">Bisection<") && h.contains("feasible end"),
        "{h}"
    );
    let steps = h.matches("<td class=\"num\">").count();
    assert!(steps > 10, "bisection steps tabulated: {steps}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn solve_html_refuses_to_write_over_an_input_and_reports_unwritable_paths() {
    let (code, _, stderr) = lmi(&[
        "solve",
        "specs/lyapunov.lmi",
        "--data",
        "A=specs/data/lyapunov_stable.csv",
        "--html",
        "specs/data/lyapunov_stable.csv",
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--html specs/data/lyapunov_stable.csv: that is an input"),
        "{stderr}"
    );
    let (code, _, stderr) = lmi(&[
        "solve",
        "specs/lyapunov.lmi",
        "--data",
        "A=specs/data/lyapunov_stable.csv",
        "--html",
        "no/such/dir/out.html",
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("cannot write no/such/dir/out.html"),
        "{stderr}"
    );
}

#[test]
fn solve_html_renders_in_a_browser() {
    let d = out_dir("browser");
    let page = d.join("lqr.html");
    let (code, stdout, stderr) = lmi(&[
        "solve",
        "specs/lqr.lmi",
        "--data",
        "specs/data/lqr_double_integrator.json",
        "--html",
        page.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    let png = browser::target_dir().join("browser/lmi-solve.png");
    let Some(l) = browser::load(&page, &png) else {
        return;
    };
    browser::assert_renders(&l, 0);
    assert_eq!(l.title, "lmi solve specs/lqr.lmi");
    let words: Vec<&str> = l.badges.iter().map(|b| b.0.as_str()).collect();
    assert!(
        words.contains(&"solved") && words.contains(&"certified"),
        "{words:?}"
    );
    println!(
        "browser: {} x {} screenshot {} ({} colours, {:.1} % not white), {} badges",
        l.pixels.width,
        l.pixels.height,
        l.screenshot.display(),
        l.pixels.colours,
        100.0 * l.pixels.non_white,
        l.badges.len()
    );
    let _ = std::fs::remove_dir_all(&d);
}

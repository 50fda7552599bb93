//! The README's main job, `der demo`, end to end: both designs are
//! certified on the defaults with required <= margin, the decay + gain-limit
//! K settles the sampled nonlinear loop within the band the README states,
//! the paper's own setting is reported (not certified; its K diverges in the
//! sampled loop), and the report, its sections and figures are written.
//! Slow in a debug build: `.ci/run` runs it in release.

mod cli_support;
use cli_support::der;

#[path = "../../tests/browser/support.rs"]
mod browser;

fn number_after(text: &str, key: &str) -> f64 {
    let at = text
        .find(key)
        .unwrap_or_else(|| panic!("`{key}` not in the output"));
    let rest = &text[at + key.len()..];
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | 'e' | '-' | '+')))
        .unwrap_or(rest.len());
    rest[..end]
        .parse()
        .unwrap_or_else(|e| panic!("`{key}` followed by {:?}: {e}", &rest[..end]))
}

#[test]
fn der_demo_certifies_on_the_defaults_and_writes_the_report() {
    let dir = std::env::temp_dir().join(format!("der-demo-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = der(&["demo", "--out", dir.to_str().expect("utf8")]);
    let stdout = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(
        o.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );

    // Both designs on the default experiment: certified, with the three
    // bounds in order: data lower bound <= required <= margin.
    let designs: Vec<&str> = stdout.split("== design: ").skip(1).collect();
    assert_eq!(designs.len(), 2, "{stdout}");
    for d in &designs {
        assert!(d.contains("certificate: certified\n"), "{d}");
        let required = number_after(d, "required ||DR|| = ");
        let lower = number_after(d, "data lower bound ||R|| >= ");
        let margin = number_after(d, "robustness margin ||DR|| <= ");
        assert!(
            lower < required && required <= margin,
            "lower {lower}, required {required}, margin {margin}"
        );
        assert!(d.contains("required <= margin"), "{d}");
        // The figures the README states (seeded, so they repeat): required
        // 8.3e2, data lower bound 62, margin 4.6e3 / 4.0e3 A/s.
        assert!((7.9e2..8.8e2).contains(&required), "required {required}");
        assert!((58.0..66.0).contains(&lower), "lower bound {lower}");
        assert!((3.8e3..4.9e3).contains(&margin), "margin {margin}");
        assert!(d.contains("(Hurwitz)"), "{d}");
    }
    // The decay + gain-limit K settles the 15/10 A -> 20/5 A step of the
    // sampled nonlinear loop in under 50 ms (the README: about 30 ms).
    let limited = designs[1];
    let settling = number_after(limited, "scenario step: completed, settling ");
    assert!(settling > 0.0 && settling < 0.05, "settling {settling} s");

    // The paper's own setting, reported: not certified, and its K diverges
    // in the sampled closed loop.
    let paper = stdout
        .split("== the paper's setting\n")
        .nth(1)
        .expect("the paper's setting section");
    let level = paper
        .lines()
        .find_map(|l| l.strip_prefix("certificate: "))
        .expect("a certificate line");
    assert_ne!(level, "certified", "{paper}");
    assert!(
        paper.contains("paper's setting K in the sampled closed loop (step scenario): diverged"),
        "{paper}"
    );
    // The data prove the paper's bound false by a wide factor (the README
    // states ||R|| >= 57 A/s against the assumed 1).
    let lower = number_after(paper, "data lower bound ||R|| >= ");
    assert!((54.0..60.0).contains(&lower), "{lower}");

    // The report: certificate section with its tables and figures, the
    // estimator table, the noise study, microgrid and adapt sections.
    let report = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    for needle in [
        "## Certificates: the bound they rest on",
        "| integral |",
        "| central |",
        "certificate_amplitude.svg",
        "certificate_samples.svg",
        "## Measurement noise (paper Section 4.4)",
        "## Three-bus microgrid (paper Section 4.5)",
        "Certificate: **certified**",
    ] {
        assert!(report.contains(needle), "{needle} not in report.md");
    }
    // The integral row of the estimator table is certified, central is not.
    let row = |name: &str| {
        report
            .lines()
            .find(|l| l.starts_with(&format!("| {name} |")))
            .unwrap_or_else(|| panic!("no {name} row"))
            .to_string()
    };
    assert!(
        row("integral").ends_with("| certified |"),
        "{}",
        row("integral")
    );
    assert!(
        !row("central").ends_with("| certified |"),
        "{}",
        row("central")
    );
    for f in [
        "certificate_amplitude.svg",
        "certificate_amplitude.png",
        "certificate_samples.png",
        "validate_paper/report.md",
        "validate_limited/report.md",
        "compare/report.md",
        "microgrid/report.md",
        "adapt/report.md",
        "noise_0.png",
    ] {
        let len = std::fs::metadata(dir.join(f)).map(|m| m.len()).unwrap_or(0);
        assert!(len > 100, "{f}: {len} bytes");
    }
    report_html(&dir, &report);
    let _ = std::fs::remove_dir_all(&dir);
}

/// report.html beside report.md: every figure of report.md inline as SVG,
/// nothing fetched, the verdicts at the top (both designs certified, the
/// paper's setting not, its K diverged), links to the sub-reports' pages;
/// then, where Chromium is installed, the page in a real browser (the
/// screenshot kept as target/browser/demo-report.png).
fn report_html(dir: &std::path::Path, report_md: &str) {
    let h = std::fs::read_to_string(dir.join("report.html")).expect("report.html");
    let lower = h.to_ascii_lowercase();
    for bad in [
        "<script",
        "<link",
        "src=\"http",
        "href=\"http",
        "url(http",
        "<img",
    ] {
        assert!(!lower.contains(bad), "`{bad}` in report.html");
    }
    let figures = report_md.matches("![").count();
    assert!(figures >= 8, "{figures} figures in report.md");
    assert_eq!(
        h.matches("<svg").count(),
        figures,
        "one inline <svg> per figure"
    );
    assert_eq!(h.matches("<figure>").count(), figures);
    let top = h
        .split("<nav class=\"toc\"")
        .next()
        .expect("before the contents");
    let badge = |tone: &str, word: &str| format!("<span class=\"badge {tone}\">{word}</span>");
    let designs: Vec<&str> = top
        .lines()
        .filter(|l| l.contains("certificate of the design: "))
        .collect();
    assert_eq!(designs.len(), 2, "{top}");
    for line in &designs {
        assert!(line.contains(&badge("pass", "certified")), "{line}");
    }
    let paper = top
        .lines()
        .find(|l| l.contains("certificate in the paper"))
        .expect("the paper's setting's verdict");
    assert!(!paper.contains(&badge("pass", "certified")), "{paper}");
    assert!(
        paper.contains("badge fail") || paper.contains("badge caution"),
        "{paper}"
    );
    let paper_k = top
        .lines()
        .find(|l| l.contains("K in the sampled loop"))
        .expect("the paper's K's verdict");
    assert!(paper_k.contains(&badge("fail", "diverged")), "{paper_k}");
    // Every section in the contents; the sub-reports linked as HTML.
    let sections = report_md.lines().filter(|l| l.starts_with("## ")).count();
    let toc = h.split("<nav class=\"toc\"").nth(1).expect("contents");
    let toc = toc.split("</nav>").next().expect("end of the contents");
    assert_eq!(toc.matches("<li><a href=\"#s").count(), sections);
    for sub in [
        "validate_paper",
        "validate_limited",
        "compare",
        "microgrid",
        "adapt",
    ] {
        assert!(
            h.contains(&format!("href=\"{sub}/report.html\"")),
            "{sub} link"
        );
        let len = std::fs::metadata(dir.join(sub).join("report.html")).map_or(0, |m| m.len());
        assert!(len > 1000, "{sub}/report.html: {len} bytes");
    }
    let png = browser::target_dir().join("browser/demo-report.png");
    let Some(l) = browser::load(&dir.join("report.html"), &png) else {
        return;
    };
    browser::assert_renders(&l, figures);
    assert_eq!(l.svgs.len(), figures);
    println!(
        "browser: demo report.html, {} figures, page height {} px, screenshot {} x {} at {} \
         ({} colours, {:.1} % not white), {} badges",
        l.figures,
        l.height,
        l.pixels.width,
        l.pixels.height,
        l.screenshot.display(),
        l.pixels.colours,
        100.0 * l.pixels.non_white,
        l.badges.len()
    );
}

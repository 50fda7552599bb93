//! report.html beside report.md: one self-contained page (inline SVG
//! figures, tables, verdict badges at the top linking to their sections, a
//! table of contents, every text escaped, nothing fetched), checked as text
//! and, where Chromium is installed, in a real browser.

use der_app::report::{Figure, Panel, ReportWriter, Series, Table, Tone};

#[path = "../../tests/browser/support.rs"]
mod browser;

fn figure(title: &str) -> Figure {
    let t: Vec<f64> = (0..400).map(|k| k as f64 * 1e-3).collect();
    Figure {
        title: title.into(),
        x_label: "t [s]".into(),
        panels: vec![Panel {
            y_label: "i_od [A]".into(),
            series: vec![
                Series::solid(
                    "i_od",
                    0,
                    t.iter()
                        .map(|&x| (x, 15.0 * (1.0 - (-x / 0.03).exp())))
                        .collect(),
                ),
                Series::dashed("reference", 7, t.iter().map(|&x| (x, 15.0)).collect()),
            ],
        }],
    }
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("der-report-html-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A report with two sections, two figures, a table, code and verdicts;
/// the text carries `<`, `&` and a raw `<script>` tag.
fn sample(dir: &std::path::Path) -> (String, String) {
    let mut w = ReportWriter::new(dir, "Report <A & B>").expect("dir");
    w.meta("data", "T = 100 samples, seed 7 <x>");
    w.paragraph("Intro with **bold**, `code` and a tag <script>alert(1)</script> & more.");
    w.heading("Design: K < 0 & stable");
    w.verdict("design <one>", "certified", Tone::Pass);
    w.source("Spec specs/x.lmi", "var P : sym(3)\nsubject to P >= I\n");
    let mut t = Table::new(&["estimator", "||R|| <= x", "level"]);
    t.row(vec!["integral".into(), "1.0e2".into(), "certified".into()]);
    t.row(vec![
        "central <c>".into(),
        "6.2e1".into(),
        "falsified".into(),
    ]);
    w.table(&t);
    w.code("K = [[1 < 2, 3 & 4]]");
    w.figure("fig_a", &figure("Currents <A>")).expect("figure");
    w.paragraph("Sub-report: [sub/report.md](sub/report.md).");
    w.heading("Validation");
    w.verdict("scenario step", "diverged", Tone::Fail);
    w.verdict("paper's setting", "conditional", Tone::Caution);
    w.figure("fig_b", &figure("Second")).expect("figure");
    let md = w.markdown();
    let (path, _) = w.finish().expect("finish");
    assert_eq!(std::fs::read_to_string(&path).expect("report.md"), md);
    let html = std::fs::read_to_string(dir.join("report.html")).expect("report.html");
    (md, html)
}

#[test]
fn report_html_is_self_contained_escaped_and_has_verdicts() {
    let dir = tmp("text");
    let (md, h) = sample(&dir);
    // report.md is the terminal's: no verdict badges, no spec text, the
    // figures linked as files.
    assert!(md.starts_with("# Report <A & B>\n\n"));
    assert!(md.contains("![Currents <A>](fig_a.svg)") && !md.contains("badge"));
    assert!(!md.contains("var P : sym(3)"));

    assert!(h.starts_with("<!DOCTYPE html>") && h.trim_end().ends_with("</html>"));
    // Nothing fetched: no script, no link element, no remote src/href.
    let lower = h.to_ascii_lowercase();
    assert!(!lower.contains("<script"), "a script element");
    assert!(!lower.contains("<link"), "a link element");
    for attr in ["src=\"http", "href=\"http", "url(http", "@import", "<img"] {
        assert!(!lower.contains(attr), "`{attr}` in the page");
    }
    // Every figure inline: one <svg> per figure, inside a <figure>.
    assert_eq!(h.matches("<figure>").count(), 2);
    assert_eq!(h.matches("<svg").count(), 2);
    assert!(!h.contains("<?xml"));
    assert!(h.contains("href=\"fig_a.png\"") && h.contains("href=\"fig_a.svg\""));
    // Escaped text: title, meta, paragraph, table, code, captions.
    assert!(h.contains("<title>Report &lt;A &amp; B&gt;</title>"));
    assert!(h.contains("seed 7 &lt;x&gt;"));
    assert!(
        h.contains("&lt;script&gt;alert(1)&lt;/script&gt; &amp; more"),
        "{h}"
    );
    assert!(h.contains("<strong>bold</strong>") && h.contains("<code>code</code>"));
    assert!(h.contains("<td>central &lt;c&gt;</td>"));
    assert!(h.contains("<th>||R|| &lt;= x</th>"));
    assert!(h.contains("K = [[1 &lt; 2, 3 &amp; 4]]"));
    assert!(h.contains("Currents &lt;A&gt;"));
    assert!(h.contains("subject to P &gt;= I"), "the spec, folded");
    // Links between reports go to the HTML twin.
    assert!(h.contains("href=\"sub/report.html\""));
    // Verdicts at the top, each linking to its section; the badges.
    let top = h
        .split("<nav class=\"toc\"")
        .next()
        .expect("before contents");
    assert!(top.contains("<h2>Verdicts</h2>"));
    for (tone, word) in [
        ("pass", "certified"),
        ("fail", "diverged"),
        ("caution", "conditional"),
    ] {
        assert!(
            top.contains(&format!("<span class=\"badge {tone}\">{word}</span>")),
            "{word} badge at the top"
        );
    }
    assert!(
        top.contains("<a href=\"#s1-design-k-0-stable\">design &lt;one&gt;</a>"),
        "{top}"
    );
    assert!(
        top.contains("<a href=\"#s2-validation\">scenario step</a>"),
        "{top}"
    );
    assert!(h.contains("<section id=\"s1-design-k-0-stable\">"));
    // Verdict words in tables are badges too.
    assert!(h.contains("<td><span class=\"badge fail\">falsified</span></td>"));
    // The contents link every section.
    let toc = h.split("<nav class=\"toc\"").nth(1).expect("contents");
    assert!(
        toc.contains("href=\"#s1-design-k-0-stable\"") && toc.contains("href=\"#s2-validation\"")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_html_renders_in_a_browser() {
    let dir = tmp("browser");
    let _ = sample(&dir);
    let png = browser::target_dir().join("browser/report-sample.png");
    let Some(l) = browser::load(&dir.join("report.html"), &png) else {
        return;
    };
    browser::assert_renders(&l, 2);
    assert_eq!(l.svgs.len(), 2);
    assert_eq!(l.figures, 2);
    assert_eq!(l.title, "Report <A & B>");
    // The figures keep the aspect of their SVG at the page width.
    let svg = std::fs::read_to_string(dir.join("fig_a.svg")).expect("svg");
    let attr = |name: &str| -> f64 {
        let at = svg.find(&format!(" {name}=\"")).expect(name) + name.len() + 3;
        svg[at..]
            .split('"')
            .next()
            .expect("value")
            .parse()
            .expect("number")
    };
    let aspect = attr("width") / attr("height");
    for (w, h) in &l.svgs {
        assert!(
            (w / h - aspect).abs() < 0.02 * aspect,
            "{w} x {h}, svg aspect {aspect}"
        );
    }
    println!(
        "browser: {} x {} screenshot {} ({} colours, {:.1} % not white)",
        l.pixels.width,
        l.pixels.height,
        l.screenshot.display(),
        l.pixels.colours,
        100.0 * l.pixels.non_white
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The browser check sees what it must reject: a resource that fails to
/// load, a console error, a figure rendered with no size, a blank page.
#[test]
fn browser_check_detects_errors_and_empty_figures() {
    let dir = tmp("broken");
    std::fs::create_dir_all(&dir).expect("dir");
    let page = dir.join("broken.html");
    std::fs::write(
        &page,
        "<!DOCTYPE html><html><head><title>broken</title></head><body>\
         <img src=\"missing.png\"><svg width=\"0\" height=\"0\"></svg></body></html>",
    )
    .expect("write");
    let png = dir.join("broken.png");
    let Some(l) = browser::load(&page, &png) else {
        return;
    };
    assert!(
        l.console_errors.iter().any(|e| e.contains("missing.png")),
        "{:?}",
        l.console_errors
    );
    assert_eq!(l.svgs, vec![(0.0, 0.0)]);
    assert!(l.pixels.non_white < 0.01, "{:?}", l.pixels);
    let r = std::panic::catch_unwind(|| browser::assert_renders(&l, 1));
    assert!(r.is_err(), "assert_renders accepted a broken page");
    let _ = std::fs::remove_dir_all(&dir);
}

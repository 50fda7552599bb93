//! `der adapt --out DIR` end to end: writes report.md with the fixed vs
//! re-designed comparison table and the current figures of each change;
//! a bad `--change` is an error naming it.

mod cli_support;

use cli_support::{assert_report, der};

#[test]
fn adapt_writes_its_report_and_figures() {
    let dir = std::env::temp_dir().join(format!("der-adapt-{}", std::process::id()));
    let out = dir.join("out");
    let o = out.to_str().expect("utf8");
    let r = der(&[
        "adapt", "--out", o, "--change", "lg-x2", "--change", "vg-sag",
    ]);
    let text = String::from_utf8_lossy(&r.stdout);
    assert!(
        r.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&r.stderr)
    );
    assert!(
        text.contains("re-designed K") && text.contains("fixed K0"),
        "{text}"
    );
    assert_report(
        &out,
        &[
            "design time [ms]",
            "Change: L_g x 2",
            "Change: v_g sag to 0.85 pu",
            "adapt_lg_x2.svg",
            "Bumpless transfer",
        ],
        &[
            "adapt_lg_x2.svg",
            "adapt_lg_x2.png",
            "adapt_lg_x2_zoom.svg",
            "adapt_vg_sag_0p85.png",
        ],
    );
    let r = der(&["adapt", "--out", o, "--change", "weaker"]);
    assert!(!r.status.success());
    assert!(
        String::from_utf8_lossy(&r.stderr).contains("weaker"),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

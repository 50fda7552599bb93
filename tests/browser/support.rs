//! The real-browser check of an HTML report, shared by the tests of both
//! crates (`#[path]`-included): headless Chromium loads the page
//! (`tests/browser/load_page.py`, the DevTools protocol over a pipe), a
//! screenshot is taken, and the caller asserts on what the browser saw.
//!
//! Chromium is `$CHROMIUM`, else `chromium` / `chromium-browser` /
//! `google-chrome` on the PATH. Where there is none the check prints a SKIP
//! notice and returns `None`, unless `REQUIRE_BROWSER=1` (CI), where that is
//! a failure.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// What the browser saw.
#[derive(Debug)]
pub struct Loaded {
    /// console.error / assert, uncaught exceptions, log entries of level error.
    pub console_errors: Vec<String>,
    /// Rendered width and height of every `<svg>`, CSS pixels.
    pub svgs: Vec<(f64, f64)>,
    /// Number of `<figure>` elements.
    pub figures: usize,
    /// Text and rendered size of every verdict badge.
    pub badges: Vec<(String, f64, f64)>,
    pub title: String,
    /// The page's scroll height.
    pub height: f64,
    pub screenshot: PathBuf,
    pub pixels: PixelStats,
}

/// Statistics of the screenshot.
#[derive(Debug)]
pub struct PixelStats {
    pub width: u32,
    pub height: u32,
    /// Distinct RGB colours.
    pub colours: usize,
    /// Fraction of pixels that are not (near) white.
    pub non_white: f64,
}

fn on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

fn chromium() -> Option<PathBuf> {
    if let Some(c) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(c));
    }
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|n| on_path(n))
}

fn skip(why: &str) -> Option<Loaded> {
    if std::env::var("REQUIRE_BROWSER").is_ok_and(|v| v == "1") {
        panic!("REQUIRE_BROWSER=1 but {why}");
    }
    println!("SKIP browser test: {why} (install it with `apt-get install chromium`)");
    None
}

/// The workspace's `target/` directory (or `$CARGO_TARGET_DIR`).
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR"))
            .ancestors()
            .find(|d| d.join("Cargo.lock").is_file())
            .unwrap_or(Path::new("."))
            .join("target"),
    }
}

/// Loads `page` in headless Chromium and writes its screenshot to `png`;
/// `None` (SKIP printed) where no browser or no python3 is installed.
pub fn load(page: &Path, png: &Path) -> Option<Loaded> {
    let Some(chromium) = chromium() else {
        return skip("chromium is not installed");
    };
    let Some(python) = on_path("python3") else {
        return skip("python3 is not installed");
    };
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .map(|d| d.join("tests/browser/load_page.py"))
        .find(|p| p.is_file())
        .expect("tests/browser/load_page.py");
    let out = Command::new(python)
        .arg(&script)
        .arg(&chromium)
        .arg(page)
        .arg(png)
        .output()
        .expect("run load_page.py");
    assert!(
        out.status.success(),
        "load_page.py failed: {}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "load_page.py printed no JSON ({e}): {}",
            String::from_utf8_lossy(&out.stdout)
        )
    });
    let strings = |k: &str| -> Vec<String> {
        v[k].as_array()
            .into_iter()
            .flatten()
            .map(|s| s.as_str().unwrap_or_default().to_string())
            .collect()
    };
    let svgs = v["svgs"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|p| (p[0].as_f64().unwrap_or(0.0), p[1].as_f64().unwrap_or(0.0)))
        .collect();
    Some(Loaded {
        console_errors: strings("console_errors"),
        svgs,
        figures: v["figures"].as_u64().unwrap_or(0) as usize,
        badges: v["badges"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|b| {
                (
                    b[0].as_str().unwrap_or_default().to_string(),
                    b[1].as_f64().unwrap_or(0.0),
                    b[2].as_f64().unwrap_or(0.0),
                )
            })
            .collect(),
        title: v["title"].as_str().unwrap_or_default().to_string(),
        height: v["height"].as_f64().unwrap_or(0.0),
        screenshot: png.to_path_buf(),
        pixels: pixel_stats(png),
    })
}

/// Decodes a PNG (8-bit RGB or RGBA) and counts its colours.
pub fn pixel_stats(png_path: &Path) -> PixelStats {
    let file = std::fs::File::open(png_path).expect("screenshot");
    let mut dec = png::Decoder::new(std::io::BufReader::new(file));
    dec.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = dec.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("png frame");
    let channels = info.color_type.samples();
    assert!(
        channels >= 3,
        "screenshot colour type {:?}",
        info.color_type
    );
    let mut colours = std::collections::HashSet::new();
    let mut non_white = 0usize;
    let n = (info.width * info.height) as usize;
    for px in buf[..n * channels].chunks(channels) {
        let rgb = [px[0], px[1], px[2]];
        colours.insert(rgb);
        if rgb.iter().any(|&c| c < 235) {
            non_white += 1;
        }
    }
    PixelStats {
        width: info.width,
        height: info.height,
        colours: colours.len(),
        non_white: non_white as f64 / n.max(1) as f64,
    }
}

/// The assertions every report page must pass: loaded without console
/// errors, every `<svg>` (at least `min_svgs`) rendered with a non-zero
/// size, a screenshot that is not blank.
pub fn assert_renders(l: &Loaded, min_svgs: usize) {
    assert!(
        l.console_errors.is_empty(),
        "console errors: {:#?}",
        l.console_errors
    );
    assert!(
        l.svgs.len() >= min_svgs,
        "{} <svg> elements, expected at least {min_svgs}",
        l.svgs.len()
    );
    for (i, (w, h)) in l.svgs.iter().enumerate() {
        assert!(*w > 0.0 && *h > 0.0, "svg {i} rendered {w} x {h}");
    }
    assert!(!l.badges.is_empty(), "no verdict badge");
    for (text, w, h) in &l.badges {
        assert!(*w > 0.0 && *h > 0.0, "badge `{text}` rendered {w} x {h}");
    }
    let p = &l.pixels;
    assert!(
        p.width >= 800 && p.height >= 600,
        "screenshot {} x {}",
        p.width,
        p.height
    );
    assert!(p.colours >= 16, "{} distinct colours: blank?", p.colours);
    assert!(
        (0.02..0.9).contains(&p.non_white),
        "non-white fraction {:.3}",
        p.non_white
    );
}

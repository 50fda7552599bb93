//! The user guide (`docs/`, an mdBook) is run by this test: every fenced
//! block that is a command or a spec is executed against the built `lmi` and
//! `der` binaries and compared with what the page states, so the book cannot
//! drift from the binaries. The conventions are the book's contributing page
//! (`docs/src/contributing.md`):
//!
//! - ```` ```lmi file=NAME.lmi ```` (or ```` ```lmi ```` alone): a complete
//!   spec, written to the page's working directory and checked with
//!   `lmi check` (exit 0, or exit 2 with the flag `fails`).
//! - ```` ```console ````: `$ COMMAND` lines, each followed by its expected
//!   output (stdout and stderr as one stream; trailing spaces and blank
//!   lines at the end are ignored). A line `...` stands for any
//!   number of lines, `...` inside a line for any text; a last line
//!   `[exit N]` states the exit status (0 otherwise). `tol=X` compares the
//!   numbers of each line within a relative tolerance X (absolute below 1).
//!   The flag `release` runs the block only in a release build (the CI's
//!   release step, `cargo test --release -p der-app --test book`); the flag
//!   `manual` marks a block of `cargo` / `mdbook` commands only (the build
//!   itself, which CI runs as its own steps).
//! - ```` ```toml ```` (optionally `file=NAME.toml`, written like a spec): a
//!   `der` configuration (whole or part), parsed by
//!   [`Config::from_toml_str`]; it must be accepted.
//! - `text`, `json`, `python`, `matlab`: listings, not run. Any other
//!   language, or a block without one, is an error.
//!
//! Commands run with `sh`, in a fresh directory per page whose entries link
//! to the repository's top level (so `specs/...` paths work as from the
//! root), with the binaries' directory first on `PATH` and `NO_COLOR=1`.
//! The config reference table (`der-config.md`) is checked against [`Config`]'s
//! fields and defaults. `mdbook build docs` is run when `mdbook` is
//! installed (CI installs it); otherwise the test says it did not run.

use der_app::params::Config;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest a command may run before it is reported as hanging.
const COMMAND_LIMIT: Duration = Duration::from_secs(300);

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .expect("repository root")
}

fn book_src() -> PathBuf {
    root().join("docs").join("src")
}

/// One fenced block of a page.
#[derive(Debug)]
struct Block {
    page: String,
    /// 1-based line of the opening fence.
    line: usize,
    lang: String,
    attrs: BTreeMap<String, String>,
    body: Vec<String>,
}

impl Block {
    fn place(&self) -> String {
        format!("docs/src/{}:{}", self.page, self.line)
    }
    fn flag(&self, name: &str) -> bool {
        self.attrs.contains_key(name)
    }
}

/// The fenced blocks of a Markdown page (backtick fences of 3 or more).
fn blocks_of(page: &str, text: &str) -> Result<Vec<Block>, String> {
    let mut out = Vec::new();
    let mut lines = text.lines().enumerate();
    while let Some((i, line)) = lines.next() {
        let trimmed = line.trim_start();
        let ticks = trimmed.chars().take_while(|&c| c == '`').count();
        if ticks < 3 {
            continue;
        }
        let fence = "`".repeat(ticks);
        let info = trimmed[ticks..].trim();
        let mut words = info.split_whitespace();
        let lang = words.next().unwrap_or("").to_string();
        let mut attrs = BTreeMap::new();
        for w in words {
            match w.split_once('=') {
                Some((k, v)) => attrs.insert(k.to_string(), v.to_string()),
                None => attrs.insert(w.to_string(), String::new()),
            };
        }
        let mut body = Vec::new();
        let mut closed = false;
        for (_, l) in lines.by_ref() {
            if l.trim() == fence {
                closed = true;
                break;
            }
            body.push(l.to_string());
        }
        if !closed {
            return Err(format!(
                "docs/src/{page}:{}: the fenced block is not closed",
                i + 1
            ));
        }
        out.push(Block {
            page: page.to_string(),
            line: i + 1,
            lang,
            attrs,
            body,
        });
    }
    Ok(out)
}

/// Every `.md` file under `dir`, sorted, relative to it.
fn pages(dir: &Path) -> Vec<String> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<String>) {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
            .map(|e| e.expect("directory entry").path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(base, &p, out);
            } else if p.extension().is_some_and(|x| x == "md") {
                let rel = p.strip_prefix(base).expect("under the book");
                out.push(rel.to_string_lossy().replace('\\', "/"));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out
}

// ------------------------------------------------------------------ matching

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Char(char),
    Num(String),
    Any,
}

/// A line as characters and numbers; `...` becomes [`Tok::Any`] when
/// `wild`. A number starts at a digit (or `-`/`.` before one) that does not
/// follow a letter, digit or `_`, so `X0` and `dd1` are text.
fn tokens(line: &str, wild: bool) -> Vec<Tok> {
    let c: Vec<char> = line.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        if wild && c[i..].starts_with(&['.', '.', '.']) {
            out.push(Tok::Any);
            i += 3;
            continue;
        }
        let prev_word = i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_');
        let digit_at = |j: usize| j < c.len() && c[j].is_ascii_digit();
        let starts = !prev_word
            && (digit_at(i)
                || (c[i] == '-'
                    && (digit_at(i + 1) || (c[i + 1..].first() == Some(&'.') && digit_at(i + 2))))
                || (c[i] == '.' && digit_at(i + 1)));
        if !starts {
            out.push(Tok::Char(c[i]));
            i += 1;
            continue;
        }
        let s = i;
        if c[i] == '-' {
            i += 1;
        }
        while digit_at(i) {
            i += 1;
        }
        if i < c.len() && c[i] == '.' && digit_at(i + 1) {
            i += 1;
            while digit_at(i) {
                i += 1;
            }
        }
        if i < c.len() && (c[i] == 'e' || c[i] == 'E') {
            let mut j = i + 1;
            if j < c.len() && (c[j] == '+' || c[j] == '-') {
                j += 1;
            }
            if digit_at(j) {
                i = j;
                while digit_at(i) {
                    i += 1;
                }
            }
        }
        out.push(Tok::Num(c[s..i].iter().collect()));
    }
    out
}

fn num_eq(expected: &str, actual: &str, tol: Option<f64>) -> bool {
    match tol {
        None => expected == actual,
        Some(t) => match (expected.parse::<f64>(), actual.parse::<f64>()) {
            (Ok(e), Ok(a)) => (e - a).abs() <= t * e.abs().max(1.0),
            _ => false,
        },
    }
}

/// Does `actual` match the expected line (wildcards, numbers within `tol`)?
fn line_matches(expected: &str, actual: &str, tol: Option<f64>) -> bool {
    let e = tokens(expected.trim_end(), true);
    let a = tokens(actual.trim_end(), false);
    // m[i][j]: e[i..] matches a[j..]
    let mut m = vec![vec![false; a.len() + 1]; e.len() + 1];
    m[e.len()][a.len()] = true;
    for i in (0..e.len()).rev() {
        for j in (0..=a.len()).rev() {
            m[i][j] = match &e[i] {
                Tok::Any => m[i + 1][j] || (j < a.len() && m[i][j + 1]),
                Tok::Char(x) => j < a.len() && a[j] == Tok::Char(*x) && m[i + 1][j + 1],
                Tok::Num(x) => {
                    j < a.len()
                        && matches!(&a[j], Tok::Num(y) if num_eq(x, y, tol))
                        && m[i + 1][j + 1]
                }
            };
        }
    }
    m[0][0]
}

/// Does the output match the expected lines (a line `...` for any lines)?
fn output_matches(expected: &[String], actual: &[&str], tol: Option<f64>) -> bool {
    let (e, a) = (expected, actual);
    let mut m = vec![vec![false; a.len() + 1]; e.len() + 1];
    m[e.len()][a.len()] = true;
    for i in (0..e.len()).rev() {
        for j in (0..=a.len()).rev() {
            m[i][j] = if e[i].trim() == "..." {
                m[i + 1][j] || (j < a.len() && m[i][j + 1])
            } else {
                j < a.len() && line_matches(&e[i], a[j], tol) && m[i + 1][j + 1]
            };
        }
    }
    m[0][0]
}

// ------------------------------------------------------------------- running

/// The directory of the built binaries, with `lmi` and `der` checked.
fn bin_dir() -> Result<PathBuf, String> {
    let der = PathBuf::from(env!("CARGO_BIN_EXE_der"));
    let dir = der.parent().expect("binary directory").to_path_buf();
    let lmi = dir.join(format!("lmi{}", std::env::consts::EXE_SUFFIX));
    let profile = if cfg!(debug_assertions) {
        ""
    } else {
        " --release"
    };
    let meta = std::fs::metadata(&lmi).map_err(|_| {
        format!(
            "the `lmi` binary is not at {} (it is built beside `der`): run \
             `cargo build{profile} -p lmi-dsl --bin lmi` first (a workspace `cargo test` builds it)",
            lmi.display()
        )
    })?;
    // A stale `lmi` would check the book against old code: it must be newer
    // than every source file of lmi-dsl.
    let built = meta.modified().map_err(|e| e.to_string())?;
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    let mut stack = vec![root().join("lmi-dsl").join("src")];
    stack.push(root().join("lmi-dsl").join("Cargo.toml"));
    while let Some(p) = stack.pop() {
        if p.is_dir() {
            for e in std::fs::read_dir(&p).map_err(|e| e.to_string())? {
                stack.push(e.map_err(|e| e.to_string())?.path());
            }
        } else if let Ok(t) = std::fs::metadata(&p).and_then(|m| m.modified()) {
            if newest.as_ref().is_none_or(|(n, _)| t > *n) {
                newest = Some((t, p));
            }
        }
    }
    if let Some((t, p)) = newest {
        if t > built {
            return Err(format!(
                "the `lmi` binary at {} is older than {}: run `cargo build{profile} -p lmi-dsl --bin lmi`",
                lmi.display(),
                p.display()
            ));
        }
    }
    Ok(dir)
}

/// A fresh working directory for a page, its entries linked to the
/// repository's top level (all but `target` and `.git`).
fn workdir(page: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "book-{}-{}",
        std::process::id(),
        page.replace(['/', '.'], "_")
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    for e in std::fs::read_dir(root()).expect("repository root") {
        let e = e.expect("entry");
        let name = e.file_name();
        if name == "target" || name == ".git" {
            continue;
        }
        #[cfg(unix)]
        std::os::unix::fs::symlink(e.path(), dir.join(&name)).expect("symlink");
        #[cfg(not(unix))]
        panic!("the book test needs symbolic links (unix)");
    }
    dir
}

/// Run `cmd` with `sh` in `dir`; (exit code, merged stdout and stderr).
fn run(cmd: &str, dir: &Path, bins: &Path) -> Result<(i32, String, Duration), String> {
    let path = format!(
        "{}:{}",
        bins.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out_file = dir.join(".book-output");
    let file = std::fs::File::create(&out_file).map_err(|e| e.to_string())?;
    let err = file.try_clone().map_err(|e| e.to_string())?;
    let t0 = Instant::now();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(cmd)
        .current_dir(dir)
        .env("PATH", path)
        .env("NO_COLOR", "1")
        .env("COLUMNS", "100")
        .stdin(Stdio::null())
        .stdout(file)
        .stderr(err)
        .spawn()
        .map_err(|e| format!("cannot start sh: {e}"))?;
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if t0.elapsed() > COMMAND_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!(
                "still running after {} s (killed)",
                COMMAND_LIMIT.as_secs()
            ));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let text = std::fs::read_to_string(&out_file).map_err(|e| e.to_string())?;
    let _ = std::fs::remove_file(&out_file);
    Ok((status.code().unwrap_or(-1), text, t0.elapsed()))
}

/// The `$ command` lines of a console block with their expected output and
/// exit status.
fn commands(b: &Block) -> Result<Vec<(String, Vec<String>, i32)>, String> {
    let mut out: Vec<(String, Vec<String>, i32)> = Vec::new();
    for (k, l) in b.body.iter().enumerate() {
        if let Some(cmd) = l.strip_prefix("$ ") {
            out.push((cmd.trim().to_string(), Vec::new(), 0));
        } else if let Some(last) = out.last_mut() {
            last.1.push(l.clone());
        } else {
            return Err(format!(
                "{}: line {} of the block comes before any `$ ` command",
                b.place(),
                k + 1
            ));
        }
    }
    if out.is_empty() {
        return Err(format!(
            "{}: a console block without a `$ ` command",
            b.place()
        ));
    }
    for (cmd, expected, code) in &mut out {
        while expected.last().is_some_and(|l| l.trim().is_empty()) {
            expected.pop();
        }
        if let Some(last) = expected.last() {
            let t = last.trim();
            if let Some(n) = t.strip_prefix("[exit ").and_then(|r| r.strip_suffix(']')) {
                *code = n.parse().map_err(|_| {
                    format!("{}: `{t}` after `{cmd}`: not an exit status", b.place())
                })?;
                expected.pop();
            }
        }
    }
    Ok(out)
}

#[derive(Default)]
struct Tally {
    specs: usize,
    commands: usize,
    configs: usize,
    release_deferred: Vec<String>,
    manual: usize,
    listings: usize,
    slowest: Vec<(Duration, String)>,
}

fn run_console(b: &Block, dir: &Path, bins: &Path, tally: &mut Tally, fails: &mut Vec<String>) {
    let cmds = match commands(b) {
        Ok(c) => c,
        Err(e) => return fails.push(e),
    };
    if b.flag("manual") {
        for (cmd, _, _) in &cmds {
            let first = cmd.split_whitespace().next().unwrap_or("");
            if first != "cargo" && first != "mdbook" {
                fails.push(format!(
                    "{}: `manual` blocks hold cargo/mdbook commands only; `{cmd}` must be run by the test",
                    b.place()
                ));
            }
        }
        tally.manual += 1;
        return;
    }
    if b.flag("release") && cfg!(debug_assertions) {
        let list: Vec<&str> = cmds.iter().map(|c| c.0.as_str()).collect();
        tally
            .release_deferred
            .push(format!("{}: {}", b.place(), list.join("; ")));
        return;
    }
    let tol = match b.attrs.get("tol").map(|t| t.parse::<f64>()) {
        None => None,
        Some(Ok(t)) if t >= 0.0 => Some(t),
        Some(_) => {
            return fails.push(format!("{}: `tol=` needs a number", b.place()));
        }
    };
    for (cmd, expected, code) in cmds {
        tally.commands += 1;
        match run(&cmd, dir, bins) {
            Err(e) => fails.push(format!("{}: `{cmd}`: {e}", b.place())),
            Ok((got, text, took)) => {
                tally.slowest.push((took, format!("{}: {cmd}", b.place())));
                let mut lines: Vec<&str> = text.lines().collect();
                while lines.last().is_some_and(|l| l.trim().is_empty()) {
                    lines.pop();
                }
                let same = output_matches(&expected, &lines, tol);
                if got != code || !same {
                    let mut msg = format!("{}: `{cmd}`", b.place());
                    if got != code {
                        let _ = write!(msg, "\n  exit status {got}, the book says {code}");
                    }
                    if !same {
                        let _ = write!(
                            msg,
                            "\n  output differs{}.\n  --- the book\n{}\n  --- the binary\n{}",
                            tol.map(|t| format!(" (numbers to {t})"))
                                .unwrap_or_default(),
                            expected.join("\n"),
                            text.trim_end()
                        );
                    }
                    fails.push(msg);
                }
            }
        }
    }
}

fn run_spec(b: &Block, dir: &Path, bins: &Path, tally: &mut Tally, fails: &mut Vec<String>) {
    let name = match b.attrs.get("file") {
        Some(f) if !f.contains("..") && !f.starts_with('/') && f.ends_with(".lmi") => f.clone(),
        Some(f) => {
            return fails.push(format!(
                "{}: file={f}: a relative name ending in .lmi",
                b.place()
            ))
        }
        None => format!("block_{}.lmi", b.line),
    };
    let path = dir.join(&name);
    if path.exists() && std::fs::symlink_metadata(&path).is_ok_and(|m| m.file_type().is_symlink()) {
        return fails.push(format!(
            "{}: file={name} would hide a repository entry",
            b.place()
        ));
    }
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).expect("spec directory");
    }
    std::fs::write(&path, b.body.join("\n") + "\n").expect("write spec");
    tally.specs += 1;
    let want = if b.flag("fails") { 2 } else { 0 };
    match run(&format!("lmi check {name}"), dir, bins) {
        Err(e) => fails.push(format!("{}: `lmi check {name}`: {e}", b.place())),
        Ok((code, text, _)) if code != want => fails.push(format!(
            "{}: `lmi check {name}` exit status {code}, expected {want}{}\n{}",
            b.place(),
            if want == 0 {
                ""
            } else {
                " (the block is marked `fails`)"
            },
            text.trim_end()
        )),
        Ok(_) => {}
    }
}

fn run_config(b: &Block, dir: &Path, tally: &mut Tally, fails: &mut Vec<String>) {
    tally.configs += 1;
    let text = b.body.join("\n") + "\n";
    if let Err(e) = Config::from_toml_str(&text, &b.place()) {
        fails.push(format!("{}: the config block is rejected: {e}", b.place()));
    }
    match b.attrs.get("file") {
        None => {}
        Some(f) if !f.contains("..") && !f.starts_with('/') && f.ends_with(".toml") => {
            std::fs::write(dir.join(f), text).expect("write config");
        }
        Some(f) => fails.push(format!(
            "{}: file={f}: a relative name ending in .toml",
            b.place()
        )),
    }
}

#[test]
fn every_command_and_spec_of_the_book_runs_as_stated() {
    let src = book_src();
    let bins = match bin_dir() {
        Ok(d) => d,
        Err(e) => panic!("{e}"),
    };
    let mut fails = Vec::new();
    let mut tally = Tally::default();
    let summary = std::fs::read_to_string(src.join("SUMMARY.md")).expect("docs/src/SUMMARY.md");
    for page in pages(&src) {
        if page != "SUMMARY.md" && !summary.contains(&format!("({page})")) {
            fails.push(format!("docs/src/{page} is not listed in SUMMARY.md"));
        }
        let text = std::fs::read_to_string(src.join(&page)).expect("page");
        let blocks = match blocks_of(&page, &text) {
            Ok(b) => b,
            Err(e) => {
                fails.push(e);
                continue;
            }
        };
        if blocks.is_empty() {
            continue;
        }
        let dir = workdir(&page);
        for b in &blocks {
            match b.lang.as_str() {
                "lmi" => run_spec(b, &dir, &bins, &mut tally, &mut fails),
                "console" => run_console(b, &dir, &bins, &mut tally, &mut fails),
                "toml" => run_config(b, &dir, &mut tally, &mut fails),
                "text" | "json" | "python" | "matlab" => {
                    if b.body.iter().any(|l| l.starts_with("$ ")) {
                        fails.push(format!(
                            "{}: a `{}` block with a `$ ` command: make it a console block",
                            b.place(),
                            b.lang
                        ));
                    }
                    tally.listings += 1;
                }
                "" => fails.push(format!("{}: a fenced block without a language", b.place())),
                other => fails.push(format!(
                    "{}: language `{other}`: use lmi, console, toml (run) or text, json, python, matlab (listings)",
                    b.place()
                )),
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
    tally.slowest.sort_by_key(|e| std::cmp::Reverse(e.0));
    println!(
        "book: {} specs checked, {} commands run, {} config blocks parsed, {} manual (cargo/mdbook) blocks, {} listings",
        tally.specs,
        tally.commands,
        tally.configs,
        tally.manual,
        tally.listings
    );
    for (t, what) in tally.slowest.iter().take(5) {
        println!("book: {:.2} s  {what}", t.as_secs_f64());
    }
    for d in &tally.release_deferred {
        println!(
            "book: not run in this debug build, marked `release` (CI: cargo test --release -p der-app --test book): {d}"
        );
    }
    assert!(
        tally.commands > 0 && tally.specs > 0,
        "the book has no command or spec"
    );
    assert!(
        fails.is_empty(),
        "{} block(s) of the book disagree with the binaries:\n\n{}",
        fails.len(),
        fails.join("\n\n")
    );
}

// --------------------------------------------------------- config reference

/// `section.key` -> default value, from `Config`'s serialisation; the
/// optional fields (`None` by default) are found by serialising a config
/// that sets them, and have no default.
fn config_fields() -> BTreeMap<String, Option<toml::Value>> {
    fn flatten(prefix: &str, v: &toml::Value, out: &mut BTreeMap<String, toml::Value>) {
        match v {
            toml::Value::Table(t) => {
                for (k, v) in t {
                    let key = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    if v.is_table() {
                        flatten(&key, v, out);
                    } else {
                        out.insert(key, v.clone());
                    }
                }
            }
            _ => {
                out.insert(prefix.to_string(), v.clone());
            }
        }
    }
    let mut defaults = BTreeMap::new();
    flatten(
        "",
        &toml::Value::try_from(Config::default()).expect("config serialises"),
        &mut defaults,
    );
    let mut full = Config::default();
    full.limits.v_s = Some([0.0, 800.0]);
    full.limits.omega_s = Some([360.0, 394.0]);
    let mut all = BTreeMap::new();
    flatten(
        "",
        &toml::Value::try_from(full).expect("config serialises"),
        &mut all,
    );
    all.into_keys()
        .map(|k| {
            let d = defaults.get(&k).cloned();
            (k, d)
        })
        .collect()
}

/// Rows `| `section.key` | `default` | ... |` of the config reference.
fn book_config_table(text: &str) -> Vec<(String, String)> {
    text.lines()
        .filter_map(|l| {
            let cells: Vec<&str> = l
                .trim()
                .trim_matches('|')
                .split('|')
                .map(str::trim)
                .collect();
            let key = cells.first()?.strip_prefix('`')?.strip_suffix('`')?;
            if !key.contains('.') || key.contains(' ') {
                return None;
            }
            Some((key.to_string(), cells.get(1).unwrap_or(&"").to_string()))
        })
        .collect()
}

#[test]
fn config_reference_lists_every_field_with_its_default() {
    let text =
        std::fs::read_to_string(book_src().join("der-config.md")).expect("docs/src/der-config.md");
    let rows = book_config_table(&text);
    let fields = config_fields();
    let mut fails = Vec::new();
    let mut seen = BTreeSet::new();
    for (key, cell) in &rows {
        if !seen.insert(key.clone()) {
            fails.push(format!("`{key}` is listed twice"));
            continue;
        }
        let Some(default) = fields.get(key) else {
            fails.push(format!("`{key}` is in the book but not a config field"));
            continue;
        };
        match default {
            None => {
                if cell != "(none)" {
                    fails.push(format!("`{key}` has no default; the book says {cell}"));
                }
            }
            Some(v) => {
                let value = cell.trim_matches('`');
                match toml::from_str::<toml::Table>(&format!("x = {value}")) {
                    Ok(t) if t.get("x") == Some(v) => {}
                    Ok(_) => fails.push(format!(
                        "`{key}`: the book says {cell}, the default is `{v}`"
                    )),
                    Err(_) => fails.push(format!(
                        "`{key}`: the default cell {cell} is not a TOML value"
                    )),
                }
            }
        }
    }
    for key in fields.keys() {
        if !seen.contains(key) {
            fails.push(format!(
                "config field `{key}` is missing from the book's reference"
            ));
        }
    }
    assert!(
        rows.len() > 40,
        "the config table has only {} rows",
        rows.len()
    );
    assert!(
        fails.is_empty(),
        "config reference (docs/src/der-config.md):\n{}",
        fails.join("\n")
    );
}

// ----------------------------------------------------------------- mdbook

/// `mdbook` on `PATH`, else where `cargo install` puts it.
fn mdbook() -> Option<PathBuf> {
    let mut candidates = vec![PathBuf::from("mdbook")];
    if let Some(home) = std::env::var_os("CARGO_HOME") {
        candidates.push(PathBuf::from(home).join("bin").join("mdbook"));
    }
    if let Some(home) = std::env::var_os("HOME") {
        candidates.push(
            PathBuf::from(home)
                .join(".cargo")
                .join("bin")
                .join("mdbook"),
        );
    }
    candidates.into_iter().find(|c| {
        Command::new(c)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    })
}

#[test]
fn mdbook_builds_the_book() {
    let Some(mdbook) = mdbook() else {
        assert!(
            std::env::var_os("BOOK_REQUIRE_MDBOOK").is_none(),
            "BOOK_REQUIRE_MDBOOK is set but mdbook is not installed"
        );
        println!("mdbook is not installed: `mdbook build docs` NOT run (CI installs it; see docs/src/contributing.md)");
        return;
    };
    let v = Command::new(&mdbook)
        .arg("--version")
        .output()
        .expect("mdbook runs");
    println!("{}", String::from_utf8_lossy(&v.stdout).trim());
    let dest = std::env::temp_dir().join(format!("book-html-{}", std::process::id()));
    let out = Command::new(&mdbook)
        .args(["build", "docs", "--dest-dir"])
        .arg(&dest)
        .current_dir(root())
        .output()
        .expect("mdbook runs");
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let ok = out.status.success() && dest.join("index.html").exists();
    let warnings: Vec<&str> = log
        .lines()
        .filter(|l| l.contains("WARN") || l.contains("ERROR"))
        .collect();
    let _ = std::fs::remove_dir_all(&dest);
    assert!(ok, "mdbook build docs failed:\n{log}");
    assert!(
        warnings.is_empty(),
        "mdbook build docs warned:\n{}",
        warnings.join("\n")
    );
}

// ------------------------------------------------------ the matcher itself

#[test]
fn matcher_wildcards_numbers_and_exit_lines() {
    let tol = Some(1e-6);
    assert!(line_matches("time: ... s", "time: 0.123 s", None));
    assert!(!line_matches("time: 1 s", "time: 0.123 s", None));
    assert!(line_matches("gamma = 1.0000001", "gamma = 1.0000002", tol));
    assert!(!line_matches("gamma = 1.0001", "gamma = 1.0002", tol));
    assert!(!line_matches("X0 is 3 x 5", "X1 is 3 x 5", tol));
    assert!(line_matches("a -2.5e-3 b", "a -2.5000001e-3 b", tol));
    assert!(!line_matches(
        "status: solved",
        "status: solved, certified",
        None
    ));
    let want: Vec<String> = ["a", "...", "z"].iter().map(|s| s.to_string()).collect();
    assert!(output_matches(&want, &["a", "b", "c", "z"], None));
    assert!(output_matches(&want, &["a", "z"], None));
    assert!(!output_matches(&want, &["a", "b"], None));
    let b = Block {
        page: "t.md".into(),
        line: 1,
        lang: "console".into(),
        attrs: BTreeMap::new(),
        body: vec!["$ lmi x".into(), "out".into(), "[exit 3]".into(), "".into()],
    };
    let c = commands(&b).expect("parses");
    assert_eq!(c, vec![("lmi x".to_string(), vec!["out".to_string()], 3)]);
}

//! The module graph of `lmi-dsl` runs one way: every `crate::MODULE` a
//! module of `src/` names in its code (a `use` line or an inline path; not
//! comments, not its `#[cfg(test)]` tail) is a module below it in
//! [`LAYERS`]. A lower module naming a higher one, a cycle between modules or
//! a module missing from the list fails this test.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The top-level modules, lowest first: the pipeline order of `lib.rs`.
const LAYERS: &[&str] = &[
    "diagnostics",
    "syntax",
    "passes",
    "ir",
    "elab",
    "data",
    "compile",
    "solve",
    "check",
    "scaling",
    "verify",
    "pipeline",
    "report",
    "html",
    "sdpa",
    "cbf",
    "sdplib",
    "front",
    "bound_check",
    "program",
    "bisect",
    "cli_frontend",
];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// The top-level module a file of `src/` belongs to (`None`: `lib.rs`, the binaries).
fn module_of(rel: &Path) -> Option<String> {
    let mut parts = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned());
    let first = parts.next()?;
    if first == "bin" || first == "lib.rs" {
        return None;
    }
    Some(first.trim_end_matches(".rs").to_string())
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("read src") {
        let p = e.expect("dir entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The `crate::NAME` references of a source text, outside comments and
/// before its first `#[cfg(test)]`.
fn references(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("#[cfg(test)]") {
            break;
        }
        let code = match t.find("//") {
            Some(i) => &t[..i],
            None => t,
        };
        let mut rest = code;
        while let Some(i) = rest.find("crate::") {
            let after = &rest[i + "crate::".len()..];
            let name: String = after
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            // `use crate::{a, b}` names several modules.
            if name.is_empty() && after.starts_with('{') {
                let inner = &after[1..after.find('}').unwrap_or(after.len())];
                for part in inner.split(',') {
                    let n: String = part
                        .trim()
                        .chars()
                        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                        .collect();
                    if !n.is_empty() {
                        out.insert(n);
                    }
                }
            } else if !name.is_empty() {
                out.insert(name);
            }
            rest = after;
        }
    }
    out
}

/// Module -> the modules it names.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let root = src();
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(&root).expect("under src");
        let Some(m) = module_of(rel) else { continue };
        let text = std::fs::read_to_string(&f).expect("read file");
        let refs = references(&text);
        let entry = g.entry(m.clone()).or_default();
        for r in refs {
            if r != m {
                entry.insert(r);
            }
        }
    }
    g
}

/// A cycle in the graph, if any (depth-first search).
fn cycle(g: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        g: &BTreeMap<String, BTreeSet<String>>,
        n: &str,
        stack: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = stack.iter().position(|s| s == n) {
            let mut c = stack[i..].to_vec();
            c.push(n.to_string());
            return Some(c);
        }
        if done.contains(n) {
            return None;
        }
        stack.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            if let Some(c) = visit(g, m, stack, done) {
                return Some(c);
            }
        }
        stack.pop();
        done.insert(n.to_string());
        None
    }
    let mut done = BTreeSet::new();
    for n in g.keys() {
        if let Some(c) = visit(g, n, &mut Vec::new(), &mut done) {
            return Some(c);
        }
    }
    None
}

#[test]
fn every_module_is_in_the_layer_list() {
    let g = graph();
    let listed: BTreeSet<String> = LAYERS.iter().map(|s| s.to_string()).collect();
    let found: BTreeSet<String> = g.keys().cloned().collect();
    assert_eq!(
        found, listed,
        "the modules of src/ and LAYERS differ: add a new module to LAYERS at its place"
    );
}

#[test]
fn no_module_names_a_higher_layer() {
    let g = graph();
    let rank = |m: &str| LAYERS.iter().position(|l| *l == m);
    let mut bad = Vec::new();
    for (m, refs) in &g {
        let Some(rm) = rank(m) else { continue };
        for r in refs {
            match rank(r) {
                Some(rr) if rr < rm => {}
                Some(_) => bad.push(format!("{m} -> {r}")),
                None => bad.push(format!("{m} -> {r} (not a listed module)")),
            }
        }
    }
    assert!(bad.is_empty(), "imports against the layer order: {bad:?}");
}

#[test]
fn no_import_cycle() {
    let g = graph();
    assert_eq!(cycle(&g), None, "an import cycle between modules");
}

#[test]
fn the_scanner_sees_cycles_and_inverted_imports() {
    // The checks above would pass on an empty graph; make sure they can fail.
    let refs = references(
        "use crate::front::Front;\nuse crate::{ir, solve::X};\n// crate::cli_frontend\nlet x = crate::program::f();\n#[cfg(test)]\nuse crate::report;\n",
    );
    let want: BTreeSet<String> = ["front", "ir", "solve", "program"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(refs, want);
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    g.entry("a".into()).or_default().insert("b".into());
    g.entry("b".into()).or_default().insert("c".into());
    assert_eq!(cycle(&g), None);
    g.entry("c".into()).or_default().insert("a".into());
    assert!(cycle(&g).is_some());
    // And the real graph is not empty.
    let real = graph();
    assert!(real.get("program").is_some_and(|r| r.contains("front")));
}

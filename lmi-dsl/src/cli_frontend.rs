//! The DSL subcommands of the `lmi` CLI: `check`, `solve` and `expand`.
//!
//! ```text
//! FILE --parse--> ast --passes--> ast (canonical) --elaborate--> Elaborated
//!      --bind(--data, --param)--> ir::Problem --solve_checked--> Outcome
//! ```
//! Each handler prints its diagnostics and returns the process exit code
//! (see [`crate::report`]).

use crate::check::CheckTolerances;
use crate::data::load_data_args;
use crate::diagnostics::{render, Diagnostic, SourceFile};
use crate::elab::{elaborate, Bindings, Elaborated};
use crate::passes::{run_all, PassSettings};
use crate::pipeline::solve_checked;
use crate::report::{self, EXIT_BAD_INPUT, EXIT_CERTIFIED};
use crate::solve::SolverSettings;
use crate::syntax::{self, ast};
use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::Path;
use std::time::Instant;

/// Data and parameter arguments of `check` and `solve`.
#[derive(Clone, Debug, Default)]
pub struct Inputs {
    /// `NAME=PATH` or `PATH.json`.
    pub data: Vec<String>,
    /// `NAME=VALUE`.
    pub params: Vec<String>,
    /// Margin of strict inequalities.
    pub eps: f64,
    /// `lmi solve --no-reduce`: skip the data reduction ([`crate::passes::reduce`]).
    pub no_reduce: bool,
}

/// A spec read, parsed, rewritten by the passes and elaborated.
pub struct Front {
    pub file: SourceFile,
    pub spec: ast::Spec,
    pub canonical: ast::Spec,
    /// The canonical spec, elaborated.
    pub elaborated: Elaborated,
    /// The user's spec itself, elaborated when that is possible (no robust
    /// constructs): its constraints are the ones the check re-evaluates.
    pub source: Option<Elaborated>,
    pub seconds: f64,
}

fn color() -> bool {
    std::env::var_os("NO_COLOR").is_none() && std::io::stderr().is_terminal()
}

fn report_diags(file: &SourceFile, diags: &[Diagnostic]) {
    eprint!("{}", render(file, diags, color()));
    let n = diags.len();
    eprintln!(
        "{n} error{} in {}",
        if n == 1 { "" } else { "s" },
        file.name
    );
}

/// Reads and checks a spec through elaboration; prints diagnostics on failure.
pub fn front(path: &Path, eps: f64) -> Result<Front, i32> {
    let t0 = Instant::now();
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: cannot read {}: {e}", path.display());
            return Err(EXIT_BAD_INPUT);
        }
    };
    let file = SourceFile::new(path.display().to_string(), text);
    match front_text(file, eps) {
        Ok(mut f) => {
            f.seconds = t0.elapsed().as_secs_f64();
            Ok(f)
        }
        Err((file, d)) => {
            report_diags(&file, &d);
            Err(EXIT_BAD_INPUT)
        }
    }
}

/// Parse, passes and elaboration of a source text: what `lmi check` does,
/// returning the diagnostics instead of printing them.
#[allow(clippy::result_large_err)]
pub fn front_text(file: SourceFile, eps: f64) -> Result<Front, (SourceFile, Vec<Diagnostic>)> {
    let t0 = Instant::now();
    let spec = match syntax::parse(&file.text) {
        Ok(s) => s,
        Err(d) => return Err((file, vec![d])),
    };
    let labels = crate::elab::duplicate_labels(&spec);
    if !labels.is_empty() {
        return Err((file, labels));
    }
    let canonical = match run_all(&spec, &PassSettings { eps }) {
        Ok(c) => c,
        Err(d) => return Err((file, d)),
    };
    let elaborated = match elaborate(&canonical, &file) {
        Ok(e) => e,
        Err(d) => return Err((file, d)),
    };
    let source = if canonical == spec {
        Some(elaborated.clone())
    } else {
        elaborate(&spec, &file).ok()
    };
    Ok(Front {
        file,
        spec,
        canonical,
        elaborated,
        source,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

fn parse_params(args: &[String]) -> Result<BTreeMap<String, f64>, String> {
    let mut out = BTreeMap::new();
    for a in args {
        let Some((name, value)) = a.split_once('=') else {
            return Err(format!("--param `{a}`: expected NAME=VALUE"));
        };
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("--param `{a}`: `{value}` is not a number"))?;
        if !v.is_finite() {
            return Err(format!("--param `{a}`: the value must be finite"));
        }
        if out.insert(name.trim().to_string(), v).is_some() {
            return Err(format!("--param: `{name}` is given twice"));
        }
    }
    Ok(out)
}

fn bindings(inputs: &Inputs) -> Result<Bindings, i32> {
    let data = load_data_args(&inputs.data).map_err(|errs| {
        for e in errs {
            eprintln!("error: {e}");
        }
        EXIT_BAD_INPUT
    })?;
    let params = parse_params(&inputs.params).map_err(|e| {
        eprintln!("error: {e}");
        EXIT_BAD_INPUT
    })?;
    Ok(Bindings {
        data,
        params,
        strict_margin: Some(inputs.eps),
    })
}

fn bind(e: &Elaborated, b: &Bindings) -> Result<crate::ir::Problem, i32> {
    e.bind(b).map_err(|errs| {
        for err in &errs {
            eprintln!("error: {err}");
        }
        EXIT_BAD_INPUT
    })
}

/// `lmi check FILE [--data ...] [--param ...]`: parse and elaborate (and bind,
/// when data are given); print a summary or the diagnostics.
pub fn run_check(path: &Path, inputs: &Inputs) -> i32 {
    let f = match front(path, inputs.eps) {
        Ok(f) => f,
        Err(c) => return c,
    };
    let e = &f.elaborated;
    let names = e.free_names();
    println!(
        "{}: ok: {} variable(s), {} constraint(s), {}",
        f.file.name,
        e.vars.len(),
        e.constraints.len(),
        match &e.objective {
            Some(o) => match o.sense {
                ast::Sense::Minimize => "minimize",
                ast::Sense::Maximize => "maximize",
            },
            None => "feasibility",
        }
    );
    for v in &e.vars {
        println!("  var {} : {}", v.name, v.shape.display(&names));
    }
    // The user's constraints when they elaborate without the passes.
    for c in &f.source.as_ref().unwrap_or(e).constraints {
        use crate::elab::TConstraintKind as K;
        let kind = match (c.kind, c.strict) {
            (K::Eq, _) => "equality",
            (K::PsdLe | K::PsdGe, false) => "semidefinite",
            (K::PsdLe | K::PsdGe, true) => "semidefinite, strict (margin eps)",
            (K::ElemLe | K::ElemGe, _) => "elementwise",
        };
        let (line, _) = f.file.line_col(c.span.start);
        let text: String = c.text.split_whitespace().collect::<Vec<_>>().join(" ");
        let text = if text.chars().count() > 60 {
            format!("{}...", text.chars().take(57).collect::<String>())
        } else {
            text
        };
        println!(
            "  line {line}: {text}  [{}, {kind}]",
            c.lhs.shape.display(&names)
        );
    }
    let unbound = e.unbound_data();
    if !unbound.is_empty() {
        let list: Vec<String> = unbound.iter().map(|(n, s)| format!("{n} : {s}")).collect();
        println!("  data to bind: {}", list.join(", "));
    }
    if !names.is_empty() {
        println!("  dims taken from the data: {}", names.join(", "));
    }
    let symmetric: Vec<&str> = e
        .data
        .iter()
        .filter(|d| !d.must_be_symmetric.is_empty())
        .map(|d| d.name.as_str())
        .collect();
    if !symmetric.is_empty() {
        println!(
            "  must be symmetric (for the symmetry of an LMI; checked when bound): {}",
            symmetric.join(", ")
        );
    }
    if inputs.data.is_empty() && inputs.params.is_empty() {
        return EXIT_CERTIFIED;
    }
    let mut b = match bindings(inputs) {
        Ok(b) => b,
        Err(c) => return c,
    };
    let (data, uncertain) = crate::bound_check::split_uncertain(&f, std::mem::take(&mut b.data));
    if !uncertain.is_empty() {
        let names: Vec<&str> = uncertain.keys().map(String::as_str).collect();
        println!(
            "  bound uncertainty {}: not used by the solve; `lmi solve` checks the `for all` constraints at it",
            names.join(", ")
        );
    }
    let b = Bindings { data, ..b };
    if let Some(d) = crate::passes::margin::non_positive_override(&f.spec, &b.params) {
        report_diags(&f.file, &[d]);
        return EXIT_BAD_INPUT;
    }
    match bind(e, &b) {
        Ok(p) => {
            println!(
                "  bound: {} scalar unknowns, {} constraint(s)",
                p.num_unknowns(),
                p.constraints.len()
            );
            EXIT_CERTIFIED
        }
        Err(c) => c,
    }
}

/// `lmi expand FILE`: the canonical program (after all passes) in the DSL.
pub fn run_expand(path: &Path, eps: f64) -> i32 {
    match front(path, eps) {
        Ok(f) => {
            print!("{}", syntax::print(&f.canonical));
            EXIT_CERTIFIED
        }
        Err(c) => c,
    }
}

/// `lmi solve FILE --data ... [--param ...] [--json]`.
pub fn run_solve(
    path: &Path,
    inputs: &Inputs,
    json: bool,
    settings: &SolverSettings,
    tol: &CheckTolerances,
    retry: bool,
) -> i32 {
    let f = match front(path, inputs.eps) {
        Ok(f) => f,
        Err(c) => return c,
    };
    let mut b = match bindings(inputs) {
        Ok(b) => b,
        Err(c) => return c,
    };
    // A bound uncertainty (`--data R=...`) is for the check only.
    let (data, uncertain) = crate::bound_check::split_uncertain(&f, std::mem::take(&mut b.data));
    let b = Bindings { data, ..b };
    let t0 = Instant::now();
    // The check re-evaluates the user's own constraints when the spec can be
    // bound without the passes; otherwise the canonical ones (reduced, when
    // the data reduction applies).
    let (source, canonical, reductions) =
        match crate::program::bind_for_solve(&f, &b, !inputs.no_reduce) {
            Ok(x) => x,
            Err(e) => {
                eprintln!("{e}");
                return EXIT_BAD_INPUT;
            }
        };
    let bind_seconds = t0.elapsed().as_secs_f64();
    let mut out = match solve_checked(&source, &canonical, settings, tol, retry) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_BAD_INPUT;
        }
    };
    if let Err(e) = crate::bound_check::run(&f, &b, &uncertain, &source, &reductions, &mut out, tol)
    {
        eprintln!("{e}");
        return EXIT_BAD_INPUT;
    }
    let extra = [("parse", f.seconds), ("bind", bind_seconds)];
    if json {
        println!("{}", report::to_json(&source, &out, &extra));
    } else {
        print!("{}", report::summary(&source, &out, &extra));
        for r in &reductions {
            println!("reduction: {}", r.describe());
        }
    }
    report::exit_code(&out)
}

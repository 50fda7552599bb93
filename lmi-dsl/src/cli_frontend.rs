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
use crate::diagnostics::{render, render_warnings, Diagnostic, SourceFile};
use crate::elab::Bindings;
use crate::front::{front_text, Front};
use crate::pipeline::solve_checked;
use crate::report::{self, EXIT_BAD_INPUT, EXIT_CERTIFIED};
use crate::solve::SolverSettings;
use crate::syntax::{self, ast};
use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::Path;
use std::time::Instant;

// Printing that survives a closed pipe (`lmi check x.lmi 2>&1 | head -2`):
// a failed write to stdout or stderr is ignored, so the exit code stays the
// one the command computed (`println!` would panic). `outln!`, `out!` and
// `errln!` are exported for the `lmi` binary.
#[macro_export]
macro_rules! outln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}
#[macro_export]
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($t)*);
    }};
}
#[macro_export]
macro_rules! errln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($t)*);
    }};
}
macro_rules! err {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stderr(), $($t)*);
    }};
}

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

fn color() -> bool {
    std::env::var_os("NO_COLOR").is_none() && std::io::stderr().is_terminal()
}

fn report_diags(file: &SourceFile, diags: &[Diagnostic]) {
    err!("{}", render(file, diags, color()));
    let n = diags.len();
    errln!(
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
            errln!("error: cannot read {}: {e}", path.display());
            return Err(EXIT_BAD_INPUT);
        }
    };
    let file = SourceFile::new(path.display().to_string(), text);
    match front_text(file, eps) {
        Ok(mut f) => {
            f.seconds = t0.elapsed().as_secs_f64();
            if !f.warnings.is_empty() {
                err!("{}", render_warnings(&f.file, &f.warnings, color()));
            }
            Ok(f)
        }
        Err((file, d)) => {
            report_diags(&file, &d);
            Err(EXIT_BAD_INPUT)
        }
    }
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
            errln!("error: {e}");
        }
        EXIT_BAD_INPUT
    })?;
    let params = parse_params(&inputs.params).map_err(|e| {
        errln!("error: {e}");
        EXIT_BAD_INPUT
    })?;
    Ok(Bindings {
        data,
        params,
        strict_margin: Some(inputs.eps),
    })
}

/// `lmi check FILE [--data ...] [--param ...]`: parse and elaborate, and
/// bind when data are given or none are needed (all data inline, no free
/// dims), so that `ok` is never printed for a spec `lmi solve` would refuse
/// before calling the solver (size limits, inline data that must be
/// symmetric, `--param eps=0`); print a summary or the diagnostics.
pub fn run_check(path: &Path, inputs: &Inputs) -> i32 {
    let f = match front(path, inputs.eps) {
        Ok(f) => f,
        Err(c) => return c,
    };
    let e = &f.elaborated;
    let names = e.free_names();
    let needs_nothing = e.unbound_data().is_empty() && names.is_empty();
    let mut bound = None;
    let mut uncertain_names = Vec::new();
    if !(inputs.data.is_empty() && inputs.params.is_empty()) || needs_nothing {
        let mut b = match bindings(inputs) {
            Ok(b) => b,
            Err(c) => return c,
        };
        let (data, uncertain) =
            crate::bound_check::split_uncertain(&f, std::mem::take(&mut b.data));
        uncertain_names = uncertain.keys().cloned().collect();
        let b = Bindings { data, ..b };
        // What `lmi solve` binds (without the data reduction, so that the
        // counts are those of the full program).
        match crate::program::bind_for_solve(&f, &b, false) {
            Ok((_, p, _)) => bound = Some(p),
            Err(msg) => {
                errln!("{msg}");
                return EXIT_BAD_INPUT;
            }
        }
    }
    outln!(
        "{}: ok: {} variable(s), {} constraint(s), {}",
        f.file.name,
        e.vars.len(),
        e.constraints.len(),
        match (&e.objective, &e.bisection) {
            (Some(o), _) => match o.sense {
                ast::Sense::Minimize => "minimize".to_string(),
                ast::Sense::Maximize => "maximize".to_string(),
            },
            (None, Some(b)) => format!(
                "{} {} by bisection in [{}, {}] (a feasibility solve per step)",
                match b.sense {
                    ast::Sense::Minimize => "minimize",
                    ast::Sense::Maximize => "maximize",
                },
                b.param,
                syntax::print::number(b.lo),
                syntax::print::number(b.hi)
            ),
            (None, None) => "feasibility".to_string(),
        }
    );
    for v in &e.vars {
        outln!("  var {} : {}", v.name, v.shape.display(&names));
    }
    // The user's constraints when they elaborate without the passes.
    for c in &f.source.as_ref().unwrap_or(e).constraints {
        use crate::elab::TConstraintKind as K;
        let kind = match (c.kind, c.strict) {
            (K::Eq, _) => "equality",
            (K::PsdLe | K::PsdGe, false) => "semidefinite",
            (K::PsdLe | K::PsdGe, true) => "semidefinite, strict (margin eps)",
            (K::ElemLe | K::ElemGe, _) => "elementwise",
            (K::Atom(crate::ir::OutFn::NormFro), _) => "second-order cone",
            (K::Atom(crate::ir::OutFn::Log | crate::ir::OutFn::LogDet), _) => "exponential cones",
            (K::Atom(_), _) => "semidefinite (epigraph)",
        };
        let (line, _) = f.file.line_col(c.span.start);
        let text: String = c.text.split_whitespace().collect::<Vec<_>>().join(" ");
        let text = if text.chars().count() > 60 {
            format!("{}...", text.chars().take(57).collect::<String>())
        } else {
            text
        };
        outln!(
            "  line {line}: {text}  [{}, {kind}]",
            c.lhs.shape.display(&names)
        );
    }
    let unbound = e.unbound_data();
    if !unbound.is_empty() {
        let list: Vec<String> = unbound.iter().map(|(n, s)| format!("{n} : {s}")).collect();
        outln!("  data to bind: {}", list.join(", "));
    }
    if !names.is_empty() {
        outln!("  dims taken from the data: {}", names.join(", "));
    }
    let symmetric: Vec<&str> = e
        .data
        .iter()
        .filter(|d| !d.must_be_symmetric.is_empty())
        .map(|d| d.name.as_str())
        .collect();
    if !symmetric.is_empty() {
        outln!(
            "  must be symmetric (for the symmetry of an LMI; checked when bound): {}",
            symmetric.join(", ")
        );
    }
    if !uncertain_names.is_empty() {
        outln!(
            "  bound uncertainty {}: not used by the solve; `lmi solve` checks the `for all` constraints at it",
            uncertain_names.join(", ")
        );
    }
    if let Some(p) = bound {
        outln!(
            "  bound: {} scalar unknowns, {} constraint(s)",
            p.num_unknowns(),
            p.constraints.len()
        );
    }
    EXIT_CERTIFIED
}

/// `lmi expand FILE`: the canonical program (after all passes) in the DSL.
pub fn run_expand(path: &Path, eps: f64) -> i32 {
    match front(path, eps) {
        Ok(f) => {
            out!("{}", syntax::print(&f.canonical));
            EXIT_CERTIFIED
        }
        Err(c) => c,
    }
}

/// What `lmi solve` writes besides its exit code.
#[derive(Clone, Debug, Default)]
pub struct Outputs {
    /// `--json`: one JSON object on stdout instead of the summary.
    pub json: bool,
    /// `--html OUT`: the result as a self-contained page ([`crate::html`]).
    pub html: Option<std::path::PathBuf>,
}

/// `--html OUT` must not be an input (the spec or a data file).
fn html_target_is_input(path: &Path, inputs: &Inputs, out: &Outputs) -> bool {
    let Some(h) = &out.html else { return false };
    let mut read: Vec<&Path> = vec![path];
    for d in &inputs.data {
        read.push(Path::new(d.split_once('=').map_or(d.as_str(), |(_, p)| p)));
    }
    match read.iter().find(|r| same_file(r, h)) {
        Some(r) => {
            errln!(
                "error: --html {}: that is an input ({}); choose another output file",
                h.display(),
                r.display()
            );
            true
        }
        None => false,
    }
}

/// Writes the `--html` page of a report; false (the error printed) when the
/// file cannot be written.
fn write_html(
    spec: &SourceFile,
    inputs: &Inputs,
    out: &Outputs,
    json: &serde_json::Value,
    summary: &str,
) -> bool {
    let Some(h) = &out.html else { return true };
    let mut args: Vec<String> = inputs.data.iter().map(|d| format!("--data {d}")).collect();
    args.extend(inputs.params.iter().map(|p| format!("--param {p}")));
    let page = crate::html::solve_page(&spec.name, &spec.text, &args, json, summary);
    match std::fs::write(h, page) {
        Ok(()) => {
            // stdout carries only the JSON object under --json.
            if out.json {
                errln!("wrote {}", h.display());
            } else {
                outln!("wrote {}", h.display());
            }
            true
        }
        Err(e) => {
            errln!("error: cannot write {}: {e}", h.display());
            false
        }
    }
}

/// `lmi solve FILE --data ... [--param ...] [--json] [--html OUT]`.
pub fn run_solve(
    path: &Path,
    inputs: &Inputs,
    outputs: &Outputs,
    settings: &SolverSettings,
    tol: &CheckTolerances,
    retry: bool,
) -> i32 {
    if html_target_is_input(path, inputs, outputs) {
        return EXIT_BAD_INPUT;
    }
    let f = match front(path, inputs.eps) {
        Ok(f) => f,
        Err(c) => return c,
    };
    let mut b = match bindings(inputs) {
        Ok(b) => b,
        Err(c) => return c,
    };
    if f.elaborated.bisection.is_some() {
        return run_bisection(f, b, inputs, outputs, settings, tol, retry);
    }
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
                errln!("{e}");
                return EXIT_BAD_INPUT;
            }
        };
    let bind_seconds = t0.elapsed().as_secs_f64();
    let mut out = match solve_checked(&source, &canonical, settings, tol, retry) {
        Ok(o) => o,
        Err(e) => {
            errln!("error: {e}");
            return EXIT_BAD_INPUT;
        }
    };
    if let Err(e) = crate::bound_check::run(&f, &b, &uncertain, &source, &reductions, &mut out, tol)
    {
        errln!("{e}");
        return EXIT_BAD_INPUT;
    }
    let extra = [("parse", f.seconds), ("bind", bind_seconds)];
    let mut summary = report::summary(&source, &out, &extra);
    for r in &reductions {
        summary.push_str(&format!("reduction: {}\n", r.describe()));
    }
    let json =
        (outputs.json || outputs.html.is_some()).then(|| report::to_json(&source, &out, &extra));
    match &json {
        Some(j) if outputs.json => outln!("{j}"),
        _ => out!("{summary}"),
    }
    for w in crate::program::solution_warnings(&source, &out) {
        errln!("{w}");
    }
    if let Some(j) = &json {
        if !write_html(&f.file, inputs, outputs, j, &summary) {
            return EXIT_BAD_INPUT;
        }
    }
    report::exit_code(&out)
}

/// Where `lmi export` writes.
#[derive(Clone, Debug, Default)]
pub struct ExportTargets {
    /// `--sdpa OUT`: SDPA sparse format (`.dat-s`).
    pub sdpa: Option<std::path::PathBuf>,
    /// `--cbf OUT`: the Conic Benchmark Format (`.cbf`, [`crate::cbf`]).
    pub cbf: Option<std::path::PathBuf>,
}

/// The same file, for the rule that no command writes over a file it read.
fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

/// `lmi export FILE [--data ...] [--param ...] --sdpa OUT`: the program as
/// `lmi solve` compiles it (all passes, the data bound, without the data
/// reduction: the unknowns are those of the full program), written for
/// another solver. A `maximize f` is written as `minimize -f`, and a
/// constant term of the objective is not representable; both are stated
/// in the file's comments and on stdout.
pub fn run_export(path: &Path, inputs: &Inputs, targets: &ExportTargets) -> i32 {
    if targets.sdpa.is_none() && targets.cbf.is_none() {
        errln!("error: lmi export: give an output, `--sdpa OUT` or `--cbf OUT`");
        return EXIT_BAD_INPUT;
    }
    let mut read: Vec<&Path> = vec![path];
    for d in &inputs.data {
        read.push(Path::new(d.split_once('=').map_or(d.as_str(), |(_, p)| p)));
    }
    for (flag, out) in [("--sdpa", &targets.sdpa), ("--cbf", &targets.cbf)] {
        let Some(out_path) = out else { continue };
        if let Some(r) = read.iter().find(|r| same_file(r, out_path)) {
            errln!(
                "error: {flag} {}: that is an input ({}); choose another output file",
                out_path.display(),
                r.display()
            );
            return EXIT_BAD_INPUT;
        }
    }
    let f = match front(path, inputs.eps) {
        Ok(f) => f,
        Err(c) => return c,
    };
    let mut b = match bindings(inputs) {
        Ok(b) => b,
        Err(c) => return c,
    };
    let (data, _uncertain) = crate::bound_check::split_uncertain(&f, std::mem::take(&mut b.data));
    let b = Bindings { data, ..b };
    let canonical = match crate::program::bind_for_solve(&f, &b, false) {
        Ok((_, c, _)) => c,
        Err(e) => {
            errln!("{e}");
            return EXIT_BAD_INPUT;
        }
    };
    // The text of one format, written to `path`; the error already printed.
    let write_out = |path: &std::path::Path, text: Result<String, String>| -> Result<(), ()> {
        let text = text.map_err(|e| errln!("error: {e}"))?;
        std::fs::write(path, text)
            .map_err(|e| errln!("error: cannot write {}: {e}", path.display()))
    };
    if let Some(out_path) = &targets.cbf {
        if write_out(
            out_path,
            crate::cbf::write(&canonical).map_err(|e| e.to_string()),
        )
        .is_err()
        {
            return EXIT_BAD_INPUT;
        }
        outln!(
            "wrote {}: CBF, {} unknowns, {} constraint(s) and {} cone constraint(s); the objective in the user's sense",
            out_path.display(),
            canonical.num_unknowns(),
            canonical.constraints.len(),
            canonical.cones.len()
        );
    }
    let Some(out_path) = &targets.sdpa else {
        return EXIT_CERTIFIED;
    };
    if write_out(
        out_path,
        crate::sdpa::write(&canonical).map_err(|e| e.to_string()),
    )
    .is_err()
    {
        return EXIT_BAD_INPUT;
    }
    let constant = |c: f64| {
        if c == 0.0 {
            String::new()
        } else {
            format!(
                " (objective constant {} not included)",
                crate::syntax::print::number(c)
            )
        }
    };
    let sense = match &canonical.objective {
        crate::ir::Objective::Feasibility => "feasibility (c = 0)".to_string(),
        crate::ir::Objective::Minimize(e, _) => format!("minimize{}", constant(e.constant)),
        crate::ir::Objective::Maximize(e, _) => {
            format!("maximize f written as minimize -f{}", constant(e.constant))
        }
    };
    outln!(
        "wrote {}: SDPA, {} unknowns, {} constraint(s); {sense}",
        out_path.display(),
        canonical.num_unknowns(),
        canonical.constraints.len()
    );
    EXIT_CERTIFIED
}

/// `lmi solve` of a spec with `... by bisection in [lo, hi]`.
fn run_bisection(
    f: crate::front::Front,
    b: Bindings,
    inputs: &Inputs,
    outputs: &Outputs,
    settings: &SolverSettings,
    tol: &CheckTolerances,
    retry: bool,
) -> i32 {
    let spec = outputs.html.as_ref().map(|_| f.file.clone());
    let program = crate::program::Program::from_front(f);
    let options = crate::bisect::BisectOptions {
        solve: crate::program::SolveOptions {
            solver: settings.clone(),
            tolerances: *tol,
            retry,
            eps: inputs.eps,
            reduce: !inputs.no_reduce,
        },
        ..Default::default()
    };
    match crate::bisect::run(&program, b.data, b.params, &options) {
        Ok(r) => {
            let (json, summary) = (r.to_json(), r.summary());
            if outputs.json {
                outln!("{json}");
            } else {
                out!("{summary}");
            }
            if let Some(spec) = &spec {
                if !write_html(spec, inputs, outputs, &json, &summary) {
                    return EXIT_BAD_INPUT;
                }
            }
            r.exit_code
        }
        Err(e) => {
            errln!("{e}");
            EXIT_BAD_INPUT
        }
    }
}

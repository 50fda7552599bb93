//! `lmi_dsl._native`: the extension module behind the Python package
//! `lmi_dsl` (`python/lmi_dsl/__init__.py`).
//!
//! It does what `lmi solve --json`, `lmi check` and `lmi expand` do, through
//! the library ([`lmi_dsl::program::Program`], [`lmi_dsl::report::to_json`]),
//! and hands back the same JSON text; the Python side turns its matrices into
//! NumPy arrays. Data come in as C-ordered little-endian f64 bytes with their
//! shape (the Python side converts and checks the arrays) or as file paths
//! read by [`lmi_dsl::data::load_matrix`]. The solve runs without the GIL.
//!
//! Errors are raised as the exception classes of `lmi_dsl._errors`
//! (`SpecError` with the rendered diagnostics, `DataError`, `SolveError`).
//!
//! The module is written without PyO3's macros (`#[pyfunction]`,
//! `#[pymodule]`): its functions are closures ([`PyCFunction::new_closure`])
//! taking positional arguments, and the module is created from a plain
//! `PyModuleDef`. This keeps PyO3's proc-macro crate (and the `syn`
//! features it enables) out of the build, so that the dependencies are the
//! very ones the workspace's own builds have compiled and `pip install
//! ./python` reuses them from the workspace target.

use std::collections::BTreeMap;
use std::path::Path;

use faer::Mat;
use lmi_dsl::check::{CheckTolerances, VerifyLevel};
use lmi_dsl::diagnostics::{render_warnings, SourceFile, SpecDiagnostics};
use lmi_dsl::front::{front_text, Front};
use lmi_dsl::program::{Program, ProgramError, SolveOptions};
use lmi_dsl::solve::SolverSettings;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyCFunction, PyDict, PyList, PyTuple};
use serde_json::{json, Value};

/// Why a call failed, before it becomes a Python exception (built with the
/// GIL released, so plain data).
enum Failure {
    Spec(SpecDiagnostics),
    Data(String),
    Solve(String),
}

impl From<ProgramError> for Failure {
    fn from(e: ProgramError) -> Self {
        match e {
            ProgramError::Spec(d) => Failure::Spec(d),
            ProgramError::Bind(m) => Failure::Data(m),
            ProgramError::Solve(m) => Failure::Solve(m),
        }
    }
}

/// An instance of `lmi_dsl._errors.<class>(message[, diagnostics])`, as a `PyErr`.
fn error_of(
    py: Python<'_>,
    class: &str,
    message: String,
    diagnostics: Option<Bound<'_, PyList>>,
) -> PyErr {
    let built = py
        .import("lmi_dsl._errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| match diagnostics {
            Some(d) => c.call1((message, d)),
            None => c.call1((message,)),
        });
    match built {
        Ok(e) => PyErr::from_value(e),
        Err(e) => e,
    }
}

fn data_error(py: Python<'_>, msg: String) -> PyErr {
    error_of(py, "DataError", msg, None)
}

impl Failure {
    fn into_pyerr(self, py: Python<'_>) -> PyErr {
        match self {
            Failure::Spec(d) => spec_error(py, &d),
            Failure::Data(m) => data_error(py, m),
            Failure::Solve(m) => error_of(py, "SolveError", m, None),
        }
    }
}

/// `SpecError(message, diagnostics)`: the message is the rendering of
/// `lmi check` (without colour, with `file:line:column`), the diagnostics a
/// list of dicts (message, line, column, label, notes).
fn spec_error(py: Python<'_>, d: &SpecDiagnostics) -> PyErr {
    let n = d.diagnostics.len();
    let message = format!(
        "{}{n} error{} in {}",
        d.render(false),
        if n == 1 { "" } else { "s" },
        d.file.name
    );
    let list = || -> PyResult<Bound<'_, PyList>> {
        let list = PyList::empty(py);
        for diag in &d.diagnostics {
            let (line, column) = d.file.line_col(diag.primary.span.start);
            let item = PyDict::new(py);
            item.set_item("message", &diag.message)?;
            item.set_item("line", line)?;
            item.set_item("column", column)?;
            item.set_item("label", &diag.primary.message)?;
            item.set_item("notes", diag.notes.clone())?;
            list.append(item)?;
        }
        Ok(list)
    };
    match list() {
        Ok(l) => error_of(py, "SpecError", message, Some(l)),
        Err(e) => e,
    }
}

/// The front end (parse, passes, elaboration) of a spec's text.
fn front(name: &str, text: &str, eps: f64) -> Result<Front, Failure> {
    front_text(SourceFile::new(name, text), eps)
        .map_err(|(file, diags)| Failure::Spec(SpecDiagnostics::new(file, diags)))
}

/// The front end's warnings, one rendered string each.
fn front_warnings(f: &Front) -> Vec<String> {
    f.warnings
        .iter()
        .map(|w| {
            render_warnings(&f.file, std::slice::from_ref(w), false)
                .trim_end()
                .to_string()
        })
        .collect()
}

/// A matrix from C-ordered little-endian f64 bytes; every entry finite.
fn matrix_from_bytes(
    name: &str,
    rows: usize,
    cols: usize,
    bytes: &[u8],
) -> Result<Mat<f64>, String> {
    let expected = rows
        .checked_mul(cols)
        .and_then(|n| n.checked_mul(8))
        .ok_or_else(|| format!("data `{name}`: {rows} x {cols} is too large"))?;
    if bytes.len() != expected {
        return Err(format!(
            "data `{name}`: {} bytes for a {rows} x {cols} matrix of f64 (expected {expected})",
            bytes.len()
        ));
    }
    if rows == 0 || cols == 0 {
        return Err(format!(
            "data `{name}`: the array is empty ({rows} x {cols})"
        ));
    }
    let at = |i: usize, j: usize| {
        let k = (i * cols + j) * 8;
        let mut b = [0u8; 8];
        b.copy_from_slice(&bytes[k..k + 8]);
        f64::from_le_bytes(b)
    };
    for i in 0..rows {
        for j in 0..cols {
            let v = at(i, j);
            if !v.is_finite() {
                return Err(format!(
                    "data `{name}`: entry ({}, {}) is {v} (NaN and infinities are not allowed)",
                    i + 1,
                    j + 1
                ));
            }
        }
    }
    Ok(Mat::from_fn(rows, cols, at))
}

/// The matrices given as arrays, with the GIL held (the bytes are Python's).
fn array_data(
    arrays: &[(String, usize, usize, Bound<'_, PyBytes>)],
) -> Result<BTreeMap<String, Mat<f64>>, String> {
    let mut data = BTreeMap::new();
    for (name, rows, cols, bytes) in arrays {
        let m = matrix_from_bytes(name, *rows, *cols, bytes.as_bytes())?;
        if data.insert(name.clone(), m).is_some() {
            return Err(format!("data `{name}` is given twice"));
        }
    }
    Ok(data)
}

/// Adds the matrices read from files (`NAME -> path`), as `--data NAME=PATH`.
fn file_data(
    data: &mut BTreeMap<String, Mat<f64>>,
    files: &[(String, String)],
) -> Result<(), Failure> {
    let mut errs = Vec::new();
    for (name, path) in files {
        match lmi_dsl::data::load_matrix(name, Path::new(path)) {
            Ok(m) => {
                if data.insert(name.clone(), m).is_some() {
                    errs.push(format!("data `{name}` is given twice"));
                }
            }
            Err(e) => errs.push(format!("data `{name}`: {e}")),
        }
    }
    if errs.is_empty() {
        Ok(())
    } else {
        Err(Failure::Data(errs.join("\n")))
    }
}

fn positive(name: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{name}: expected a positive number, found {v}"))
    }
}

/// The solver settings of `lmi solve`'s flags, checked as the CLI checks them.
#[allow(clippy::too_many_arguments)]
fn options(
    eps: f64,
    reduce: bool,
    retry: bool,
    verify: &str,
    max_iter: u32,
    time_limit: Option<f64>,
    verbose: bool,
    tol_gap_abs: f64,
    tol_gap_rel: f64,
    tol_feas: f64,
) -> Result<SolveOptions, String> {
    let verify = VerifyLevel::parse(verify).ok_or_else(|| {
        format!("verify: expected \"none\", \"check\" or \"full\", found {verify:?}")
    })?;
    let time_limit = match time_limit {
        Some(t) => positive("time_limit", t)?,
        None => f64::INFINITY,
    };
    Ok(SolveOptions {
        solver: SolverSettings {
            verbose,
            max_iter,
            time_limit,
            tol_gap_abs: positive("tol_gap_abs", tol_gap_abs)?,
            tol_gap_rel: positive("tol_gap_rel", tol_gap_rel)?,
            tol_feas: positive("tol_feas", tol_feas)?,
            ..SolverSettings::default()
        },
        tolerances: CheckTolerances {
            verify,
            ..CheckTolerances::default()
        },
        retry,
        eps: positive("eps", eps)?,
        reduce,
    })
}

/// Solves a spec's text on its data: the JSON object of `lmi solve --json`
/// (for a `... by bisection` objective, the bisection's), with two more
/// members: `warnings` (the front end's and the solution's, rendered) and
/// `reductions` (the variables the data reduction replaced, one line each).
fn solve_value(
    name: &str,
    text: &str,
    mut data: BTreeMap<String, Mat<f64>>,
    files: &[(String, String)],
    params: BTreeMap<String, f64>,
    options: &SolveOptions,
) -> Result<Value, Failure> {
    let f = front(name, text, options.eps)?;
    file_data(&mut data, files)?;
    let mut warnings = front_warnings(&f);
    let program = Program::from_front(f);
    let mut root = if program.bisection().is_some() {
        let b = lmi_dsl::bisect::BisectOptions {
            solve: options.clone(),
            ..Default::default()
        };
        lmi_dsl::bisect::run(&program, data, params, &b)?.to_json()
    } else {
        let s = program.solve(data, params, options)?;
        let extra = [("parse", program.front_seconds()), ("bind", s.bind_seconds)];
        let mut v = lmi_dsl::report::to_json(&s.problem, &s.outcome, &extra);
        warnings.extend(s.warnings());
        if let Value::Object(m) = &mut v {
            m.insert(
                "reductions".into(),
                json!(s
                    .reductions
                    .iter()
                    .map(|r| r.describe())
                    .collect::<Vec<_>>()),
            );
        }
        v
    };
    if let Value::Object(m) = &mut root {
        m.insert("warnings".into(), json!(warnings));
    }
    Ok(root)
}

/// `(name, rows, cols, bytes)` of each array given.
type Arrays<'py> = Vec<(String, usize, usize, Bound<'py, PyBytes>)>;
/// `(name, path)` of each data file given.
type Files = Vec<(String, String)>;
/// `(name, value)` of each param given.
type Params = Vec<(String, f64)>;
/// `(eps, reduce, retry, verify, max_iter, time_limit, verbose, tol_gap_abs,
/// tol_gap_rel, tol_feas)`.
type Options = (
    f64,
    bool,
    bool,
    String,
    u32,
    Option<f64>,
    bool,
    f64,
    f64,
    f64,
);
/// The arguments of `solve_json`.
type SolveArgs<'py> = (String, String, Arrays<'py>, Files, Params, Options);
/// The arguments of `check_json`.
type CheckArgs<'py> = (String, String, Arrays<'py>, Files, Params, f64);

/// `solve_json(name, text, arrays, files, params, options)`: see
/// [`solve_value`]. `arrays` are `(name, rows, cols, bytes)` with C-ordered
/// little-endian f64 bytes, `files` `(name, path)`, `params` `(name,
/// value)`; `options` is `(eps, reduce, retry, verify, max_iter, time_limit,
/// verbose, tol_gap_abs, tol_gap_rel, tol_feas)`.
fn solve_json(args: &Bound<'_, PyTuple>) -> PyResult<String> {
    let py = args.py();
    let (name, text, arrays, files, params, o): SolveArgs<'_> = args.extract()?;
    let opts = options(o.0, o.1, o.2, &o.3, o.4, o.5, o.6, o.7, o.8, o.9)
        .map_err(|m| error_of(py, "LmiError", m, None))?;
    let data = array_data(&arrays).map_err(|m| data_error(py, m))?;
    drop(arrays);
    let params = param_map(py, params)?;
    py.detach(move || solve_value(&name, &text, data, &files, params, &opts).map(|v| v.to_string()))
        .map_err(|f| f.into_pyerr(py))
}

fn param_map(py: Python<'_>, params: Vec<(String, f64)>) -> PyResult<BTreeMap<String, f64>> {
    let mut out = BTreeMap::new();
    for (k, v) in params {
        if !v.is_finite() {
            return Err(data_error(
                py,
                format!("param `{k}`: the value must be finite, found {v}"),
            ));
        }
        out.insert(k, v);
    }
    Ok(out)
}

/// What `lmi check` reports, as JSON: the variables and their shapes, the
/// data to bind, the dims taken from the data, the objective, the number of
/// constraints, the warnings; with data or params given (or none needed),
/// the bound problem's size (`bound`), as `lmi solve` would bind it.
fn check_value(
    name: &str,
    text: &str,
    mut data: BTreeMap<String, Mat<f64>>,
    files: &[(String, String)],
    params: BTreeMap<String, f64>,
    eps: f64,
) -> Result<Value, Failure> {
    let f = front(name, text, eps)?;
    file_data(&mut data, files)?;
    let e = &f.elaborated;
    let names = e.free_names();
    let objective = match (&e.objective, &e.bisection) {
        (Some(o), _) => match o.sense {
            lmi_dsl::syntax::ast::Sense::Minimize => json!("minimize"),
            lmi_dsl::syntax::ast::Sense::Maximize => json!("maximize"),
        },
        (None, Some(b)) => json!({
            "bisection": b.param,
            "sense": match b.sense {
                lmi_dsl::syntax::ast::Sense::Minimize => "minimize",
                lmi_dsl::syntax::ast::Sense::Maximize => "maximize",
            },
            "interval": [b.lo, b.hi],
        }),
        (None, None) => json!("feasibility"),
    };
    let vars: serde_json::Map<String, Value> = e
        .vars
        .iter()
        .map(|v| (v.name.clone(), json!(v.shape.display(&names))))
        .collect();
    let unbound: serde_json::Map<String, Value> = e
        .unbound_data()
        .into_iter()
        .map(|(n, s)| (n.to_string(), json!(s)))
        .collect();
    let params_declared: serde_json::Map<String, Value> = e
        .params
        .iter()
        .map(|p| (p.name.clone(), json!(p.value)))
        .collect();
    let mut root = json!({
        "name": f.file.name,
        "variables": vars,
        "data": unbound,
        "params": params_declared,
        "dims_from_data": names,
        "objective": objective,
        "constraints": f.source.as_ref().unwrap_or(e).constraints.len(),
        "warnings": front_warnings(&f),
    });
    let needs_nothing = e.unbound_data().is_empty() && e.free_names().is_empty();
    if !(data.is_empty() && params.is_empty()) || needs_nothing {
        let (data, _uncertain) = lmi_dsl::bound_check::split_uncertain(&f, data);
        let b = lmi_dsl::elab::Bindings {
            data,
            params,
            strict_margin: Some(eps),
        };
        let (_, p, _) = lmi_dsl::program::bind_for_solve(&f, &b, false).map_err(Failure::Data)?;
        root["bound"] = json!({
            "unknowns": p.num_unknowns(),
            "constraints": p.constraints.len(),
        });
    }
    Ok(root)
}

/// `check_json(name, text, arrays, files, params, eps)`: see [`check_value`].
fn check_json(args: &Bound<'_, PyTuple>) -> PyResult<String> {
    let py = args.py();
    let (name, text, arrays, files, params, eps): CheckArgs<'_> = args.extract()?;
    let eps = positive("eps", eps).map_err(|m| error_of(py, "LmiError", m, None))?;
    let data = array_data(&arrays).map_err(|m| data_error(py, m))?;
    drop(arrays);
    let params = param_map(py, params)?;
    py.detach(move || check_value(&name, &text, data, &files, params, eps).map(|v| v.to_string()))
        .map_err(|f| f.into_pyerr(py))
}

/// `expand(name, text, eps)`: the canonical program after the passes, in the
/// DSL's syntax (`lmi expand`).
fn expand(args: &Bound<'_, PyTuple>) -> PyResult<String> {
    let py = args.py();
    let (name, text, eps): (String, String, f64) = args.extract()?;
    let eps = positive("eps", eps).map_err(|m| error_of(py, "LmiError", m, None))?;
    py.detach(move || {
        Program::from_text(&name, &text, eps)
            .map(|p| p.expanded())
            .map_err(Failure::from)
    })
    .map_err(|f| f.into_pyerr(py))
}

/// A function of the module: `f(*args)`, positional arguments only.
fn add_function(
    m: &Bound<'_, PyModule>,
    name: &'static std::ffi::CStr,
    doc: &'static std::ffi::CStr,
    f: fn(&Bound<'_, PyTuple>) -> PyResult<String>,
) -> PyResult<()> {
    let func = PyCFunction::new_closure(
        m.py(),
        Some(name),
        Some(doc),
        move |args: &Bound<'_, PyTuple>, kwargs: Option<&Bound<'_, PyDict>>| -> PyResult<String> {
            if kwargs.is_some_and(|k| !k.is_empty()) {
                return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                    "{}: positional arguments only",
                    name.to_string_lossy()
                )));
            }
            f(args)
        },
    )?;
    m.add(name.to_string_lossy().as_ref(), func)
}

fn module(py: Python<'_>, m: *mut pyo3::ffi::PyObject) -> PyResult<Bound<'_, PyModule>> {
    // SAFETY: `m` is the new reference `PyModule_Create` returned (or null
    // with the error set).
    let m = unsafe { Bound::from_owned_ptr_or_err(py, m)? }.cast_into::<PyModule>()?;
    add_function(
        &m,
        c"solve_json",
        c"solve_json(name, text, arrays, files, params, options) -> JSON text",
        solve_json,
    )?;
    add_function(
        &m,
        c"check_json",
        c"check_json(name, text, arrays, files, params, eps) -> JSON text",
        check_json,
    )?;
    add_function(
        &m,
        c"expand",
        c"expand(name, text, eps) -> DSL text",
        expand,
    )?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(m)
}

/// The module's definition (single-phase initialisation: one module per
/// process, `m_size = -1`).
static mut MODULE_DEF: pyo3::ffi::PyModuleDef = pyo3::ffi::PyModuleDef {
    m_base: pyo3::ffi::PyModuleDef_HEAD_INIT,
    m_name: c"lmi_dsl._native".as_ptr(),
    m_doc: c"The extension module of lmi_dsl; use the package lmi_dsl.".as_ptr(),
    m_size: -1,
    m_methods: std::ptr::null_mut(),
    m_slots: std::ptr::null_mut(),
    m_traverse: None,
    m_clear: None,
    m_free: None,
};

/// The entry point Python calls on `import lmi_dsl._native`.
///
/// # Safety
/// Called by the interpreter, attached, once per import.
#[no_mangle]
pub unsafe extern "C" fn PyInit__native() -> *mut pyo3::ffi::PyObject {
    Python::attach(|py| {
        // SAFETY: the definition is static and handed to Python only here.
        let raw = unsafe { pyo3::ffi::PyModule_Create(&raw mut MODULE_DEF) };
        match module(py, raw) {
            Ok(m) => m.into_ptr(),
            Err(e) => {
                e.restore(py);
                std::ptr::null_mut()
            }
        }
    })
}

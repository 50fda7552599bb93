//! A user's own data set: columns named and ordered as the user's logger
//! wrote them, possibly in other units, read through a column map.
//!
//! The map says which column of the file is which column of a data set and
//! by what factor its values become SI units:
//!
//! ```text
//! --columns t=time:1e-3,i_od=Id,i_oq=Iq,delta=theta,v_s=Vs,omega_s=w
//! [columns]                      # the same in the configuration file
//! t = "time:1e-3"                # ms -> s
//! i_od = "Id"
//! ```
//!
//! Keys: `t`, `i_od`, `i_oq`, `delta`, `v_s`, `omega_s` and the derivatives
//! `di_od`, `di_oq`, `ddelta` (the full header names such as `i_od [A]` or
//! `d(i_od)/dt [A/s]` work too). A value is `NAME` or `NAME:SCALE`; the
//! part after the last `:` is the factor (SI value = file value x SCALE).
//! A key left out is looked for under its standard header (`i_od [A]`) or
//! its bare key (`i_od`) with factor 1. The three derivative columns may be
//! absent all together: they are then estimated by central differences
//! (eq. (25)), the first and last samples dropped, and a design on them is
//! at most conditional. Columns of the file that the map does not use are
//! ignored and listed.
//!
//! Sources: a CSV file (header names; `#` lines before the header are kept
//! as metadata, `# xe = ...` / `# ue = ...` in SI units give the
//! equilibrium), a 2-D `.npy` array of one row per sample (columns named by
//! their 0-based index: `--columns t=0,i_od=1,...`) or a `.mat` file of
//! vectors (columns named by variable). Without `# xe`/`# ue` the caller's
//! equilibrium (the configuration's set-point) is used, and said so.

use super::csv::{DataError, MIN_SAMPLES, TIME_STEP_TOL};
use super::{DataSet, Sample};
use crate::equilibrium::Equilibrium;
use crate::plant::{N_INPUTS, N_STATES};
use std::collections::BTreeMap;
use std::path::Path;

/// The keys of the columns, in data-set order.
pub const KEYS: [&str; 9] = [
    "t", "i_od", "i_oq", "delta", "v_s", "omega_s", "di_od", "di_oq", "ddelta",
];

/// The first derivative column.
const FIRST_DERIVATIVE: usize = 6;

/// Where one column of the data set comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct Source {
    /// The column's name in the file (a header name, a variable name or a
    /// 0-based index).
    pub name: String,
    /// Factor to SI units.
    pub scale: f64,
}

/// Which file column gives each data-set column (by [`KEYS`] index).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ColumnMap {
    entries: [Option<Source>; 9],
}

/// The index in [`KEYS`] of a key or of a standard header name.
fn key_index(key: &str) -> Option<usize> {
    let names = super::csv::column_names();
    let k = key.trim();
    KEYS.iter()
        .position(|x| *x == k)
        .or_else(|| names.iter().position(|n| n == k))
        .or_else(|| {
            // `d(i_od)/dt` without the unit.
            names.iter().position(|n| n.split(" [").next() == Some(k))
        })
}

impl ColumnMap {
    /// From `(key, "NAME[:SCALE]")` pairs; `given_in` names their place in
    /// errors (`--columns`, `config [columns]`).
    pub fn from_pairs<'a>(
        pairs: impl IntoIterator<Item = (&'a str, &'a str)>,
        given_in: &str,
    ) -> Result<Self, String> {
        let mut map = ColumnMap::default();
        for (key, value) in pairs {
            let Some(i) = key_index(key) else {
                return Err(format!(
                    "{given_in}: `{}` is not a column of a data set; the columns are {}",
                    key.trim(),
                    KEYS.join(", ")
                ));
            };
            let value = value.trim();
            let (name, scale) = match value.rsplit_once(':') {
                Some((name, s)) => {
                    let scale: f64 = s.trim().parse().map_err(|_| {
                        format!(
                            "{given_in}: {}: scale `{s}` of column `{name}` is not a number (SI value = file value x SCALE, e.g. `{name}:1e-3` for mA)",
                            KEYS[i]
                        )
                    })?;
                    if !(scale.is_finite() && scale != 0.0) {
                        return Err(format!(
                            "{given_in}: {}: scale {scale} of column `{name}` must be a finite, nonzero number",
                            KEYS[i]
                        ));
                    }
                    (name.trim(), scale)
                }
                None => (value, 1.0),
            };
            if name.is_empty() {
                return Err(format!("{given_in}: {}: no column name", KEYS[i]));
            }
            if let Some(first) = &map.entries[i] {
                return Err(format!(
                    "{given_in}: {} is given twice (`{}` and `{name}`)",
                    KEYS[i], first.name
                ));
            }
            map.entries[i] = Some(Source {
                name: name.to_string(),
                scale,
            });
        }
        Ok(map)
    }

    /// From `--columns` values, each `KEY=NAME[:SCALE],...` (repeatable).
    pub fn from_flags(flags: &[String]) -> Result<Self, String> {
        let mut pairs = Vec::new();
        for f in flags {
            for item in f.split(',').filter(|s| !s.trim().is_empty()) {
                let Some((k, v)) = item.split_once('=') else {
                    return Err(format!(
                        "--columns: `{item}` is not KEY=NAME or KEY=NAME:SCALE"
                    ));
                };
                pairs.push((k, v));
            }
        }
        Self::from_pairs(pairs, "--columns")
    }

    /// From the `[columns]` section of the configuration.
    pub fn from_config(section: &BTreeMap<String, String>) -> Result<Self, String> {
        Self::from_pairs(
            section.iter().map(|(k, v)| (k.as_str(), v.as_str())),
            "config [columns]",
        )
    }

    /// This map with the entries of `over` replacing its own.
    pub fn overlay(mut self, over: ColumnMap) -> Self {
        for (mine, theirs) in self.entries.iter_mut().zip(over.entries) {
            if theirs.is_some() {
                *mine = theirs;
            }
        }
        self
    }

    /// No entry at all.
    pub fn is_empty(&self) -> bool {
        self.entries.iter().all(Option::is_none)
    }

    /// `key=NAME:SCALE,...` of the given entries (kept as metadata).
    pub fn describe(&self) -> String {
        self.entries
            .iter()
            .zip(KEYS)
            .filter_map(|(e, k)| {
                e.as_ref().map(|s| {
                    if s.scale == 1.0 {
                        format!("{k}={}", s.name)
                    } else {
                        format!("{k}={}:{}", s.name, s.scale)
                    }
                })
            })
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// The columns a file offers, found by name; `kind` says what a name is
/// (`column`, `variable`, `column index`).
struct Resolved {
    /// File column and factor of each key (`None`: absent).
    cols: [Option<(usize, f64)>; 9],
    ignored: Vec<String>,
}

fn resolve(
    names: &[String],
    map: &ColumnMap,
    origin: &str,
    kind: &str,
    hint: &str,
) -> Result<Resolved, String> {
    let standard = super::csv::column_names();
    let listed = || {
        let mut v: Vec<&str> = names.iter().map(String::as_str).collect();
        v.truncate(40);
        v.join(", ")
    };
    let find = |name: &str| -> Result<Option<usize>, String> {
        let hits: Vec<usize> = (0..names.len()).filter(|&j| names[j] == name).collect();
        match hits[..] {
            [] => Ok(None),
            [j] => Ok(Some(j)),
            _ => Err(format!(
                "{origin}: {kind} `{name}` appears {} times (at positions {})",
                hits.len(),
                hits.iter()
                    .map(|j| (j + 1).to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        }
    };
    let mut cols = [None; 9];
    for (i, slot) in cols.iter_mut().enumerate() {
        *slot = match &map.entries[i] {
            Some(s) => match find(&s.name)? {
                Some(j) => Some((j, s.scale)),
                None => {
                    return Err(format!(
                        "{origin}: no {kind} `{}` (mapped to {}); the file has: {}",
                        s.name,
                        KEYS[i],
                        listed()
                    ))
                }
            },
            None => {
                let mut hit = None;
                for cand in [standard[i].as_str(), KEYS[i]] {
                    if let Some(j) = find(cand)? {
                        hit = Some((j, 1.0));
                        break;
                    }
                }
                if hit.is_none() && i < FIRST_DERIVATIVE {
                    return Err(format!(
                        "{origin}: missing required column {} (`{}`): map a {kind} to it with --columns {}=NAME{hint}; the file has: {}",
                        KEYS[i],
                        standard[i],
                        KEYS[i],
                        listed()
                    ));
                }
                hit
            }
        };
    }
    for a in 0..9 {
        for b in a + 1..9 {
            if let (Some((ja, _)), Some((jb, _))) = (cols[a], cols[b]) {
                if ja == jb {
                    return Err(format!(
                        "{origin}: {kind} `{}` is mapped to both {} and {}",
                        names[ja], KEYS[a], KEYS[b]
                    ));
                }
            }
        }
    }
    let given = cols[FIRST_DERIVATIVE..]
        .iter()
        .filter(|c| c.is_some())
        .count();
    if given != 0 && given != 3 {
        let missing: Vec<&str> = (FIRST_DERIVATIVE..9)
            .filter(|&i| cols[i].is_none())
            .map(|i| KEYS[i])
            .collect();
        return Err(format!(
            "{origin}: missing derivative column(s) {}: give all three derivative columns, or none (they are then estimated by central differences)",
            missing.join(", ")
        ));
    }
    let used: Vec<usize> = cols.iter().flatten().map(|(j, _)| *j).collect();
    let ignored = (0..names.len())
        .filter(|j| !used.contains(j))
        .map(|j| names[j].clone())
        .collect();
    Ok(Resolved { cols, ignored })
}

/// A data set read through a map, and what the reader did to it.
#[derive(Debug, Clone)]
pub struct MappedData {
    /// The samples (SI units) and the equilibrium.
    pub data: DataSet,
    /// What was mapped, ignored, estimated or assumed, one line each.
    pub notes: Vec<String>,
}

/// The values read, by key, before the checks of a data set.
struct Table {
    values: [Vec<f64>; 9],
    /// The 1-based line of each row (CSV), for errors.
    lines: Vec<usize>,
    xe: Option<[f64; N_STATES]>,
    ue: Option<[f64; N_INPUTS]>,
    meta: Vec<(String, String)>,
}

fn invalid(
    origin: &str,
    line: usize,
    row: Option<usize>,
    column: Option<&str>,
    message: String,
) -> DataError {
    DataError::Invalid {
        origin: origin.to_string(),
        line,
        row,
        column: column.map(str::to_string),
        message,
    }
}

fn plain(origin: &str, message: String) -> DataError {
    DataError::Mapped {
        origin: origin.to_string(),
        message,
    }
}

/// The `#` lines before the header: metadata, and the equilibrium if given.
#[allow(clippy::type_complexity)]
fn preamble(
    text: &str,
    origin: &str,
) -> Result<
    (
        Vec<(String, String)>,
        Option<[f64; N_STATES]>,
        Option<[f64; N_INPUTS]>,
        usize,
        usize,
    ),
    DataError,
> {
    let (mut meta, mut xe, mut ue) = (Vec::new(), None, None);
    let (mut at, mut line) = (0, 1);
    for raw in text.split_inclusive('\n') {
        let l = raw.trim_end_matches(['\n', '\r']);
        let Some(c) = l.strip_prefix('#') else { break };
        let c = c.trim();
        match c.split_once('=') {
            Some((k, v)) if k.trim() == "xe" => {
                xe = Some(super::csv::parse_vector_at::<N_STATES>(
                    v.trim(),
                    origin,
                    line,
                    "xe",
                )?)
            }
            Some((k, v)) if k.trim() == "ue" => {
                ue = Some(super::csv::parse_vector_at::<N_INPUTS>(
                    v.trim(),
                    origin,
                    line,
                    "ue",
                )?)
            }
            Some((k, v)) => meta.push((k.trim().to_string(), v.trim().to_string())),
            None if c.is_empty() || l == super::csv::MAGIC => {}
            None => meta.push(("comment".into(), c.to_string())),
        }
        at += raw.len();
        line += 1;
    }
    Ok((meta, xe, ue, at, line))
}

/// Reads a CSV file of the user's own columns through `map`.
fn read_csv(text: &str, origin: &str, map: &ColumnMap) -> Result<(Table, Vec<String>), DataError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let (meta, xe, ue, at, hl) = preamble(text, origin)?;
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(&text.as_bytes()[at..]);
    let mut record = csv::StringRecord::new();
    let line_of = |r: &csv::StringRecord| r.position().map_or(hl, |p| hl + p.line() as usize - 1);
    let csv_err = |e: csv::Error| {
        let ln = e.position().map_or(hl, |p| hl + p.line() as usize - 1);
        invalid(origin, ln, None, None, e.to_string())
    };
    if !reader.read_record(&mut record).map_err(csv_err)? {
        return Err(invalid(origin, hl, None, None, "no header line".into()));
    }
    let names: Vec<String> = record.iter().map(|s| s.trim().to_string()).collect();
    let r = resolve(&names, map, origin, "column", "").map_err(|m| {
        invalid(
            origin,
            line_of(&record),
            None,
            None,
            m.trim_start_matches(&format!("{origin}: ")).to_string(),
        )
    })?;
    let mut values: [Vec<f64>; 9] = Default::default();
    let mut lines = Vec::new();
    let mut row = 0;
    while reader.read_record(&mut record).map_err(csv_err)? {
        row += 1;
        let ln = line_of(&record);
        if record.len() != names.len() {
            return Err(invalid(
                origin,
                ln,
                Some(row),
                None,
                format!(
                    "{} fields, expected {} (as in the header)",
                    record.len(),
                    names.len()
                ),
            ));
        }
        for (i, c) in r.cols.iter().enumerate() {
            let Some((j, scale)) = *c else { continue };
            let f = record.get(j).unwrap_or("").trim();
            let col = Some(names[j].as_str());
            if f.is_empty() {
                return Err(invalid(origin, ln, Some(row), col, "missing value".into()));
            }
            let x: f64 = f
                .parse()
                .map_err(|_| invalid(origin, ln, Some(row), col, format!("not a number: `{f}`")))?;
            if !x.is_finite() {
                return Err(invalid(
                    origin,
                    ln,
                    Some(row),
                    col,
                    format!("value is not finite: `{f}`"),
                ));
            }
            values[i].push(x * scale);
        }
        lines.push(ln);
    }
    let notes = notes_of(&r, &names);
    Ok((
        Table {
            values,
            lines,
            xe,
            ue,
            meta,
        },
        notes,
    ))
}

fn notes_of(r: &Resolved, names: &[String]) -> Vec<String> {
    let mut notes = Vec::new();
    let mapped: Vec<String> = r
        .cols
        .iter()
        .zip(KEYS)
        .filter_map(|(c, k)| {
            c.map(|(j, s)| {
                if s == 1.0 {
                    format!("{k} <- {}", names[j])
                } else {
                    format!("{k} <- {} x {s}", names[j])
                }
            })
        })
        .collect();
    notes.push(format!("columns: {}", mapped.join(", ")));
    if !r.ignored.is_empty() {
        notes.push(format!(
            "ignored columns (not mapped): {}",
            r.ignored.join(", ")
        ));
    }
    notes
}

/// Reads a 2-D `.npy` array, one row per sample, columns named by index.
fn read_npy(
    bytes: &[u8],
    origin: &str,
    map: &ColumnMap,
) -> Result<(Table, Vec<String>), DataError> {
    let m = lmi_dsl::data::npy::parse_npy(bytes, origin)
        .map_err(|e| plain(origin, strip(&e.to_string(), origin)))?;
    let names: Vec<String> = (0..m.ncols()).map(|j| j.to_string()).collect();
    let r = resolve(
        &names,
        map,
        origin,
        "column index",
        " (a .npy array has no column names: map each column by its 0-based index, e.g. --columns t=0,i_od=1,i_oq=2,delta=3,v_s=4,omega_s=5)",
    )
    .map_err(|e| plain(origin, strip(&e, origin)))?;
    let mut values: [Vec<f64>; 9] = Default::default();
    for (i, c) in r.cols.iter().enumerate() {
        if let Some((j, s)) = *c {
            values[i] = (0..m.nrows()).map(|k| m[(k, j)] * s).collect();
        }
    }
    let notes = notes_of(&r, &names);
    Ok((
        Table {
            values,
            lines: Vec::new(),
            xe: None,
            ue: None,
            meta: Vec::new(),
        },
        notes,
    ))
}

/// Reads a `.mat` file whose variables are the columns (vectors of one
/// length T); `xe` (3 entries) and `ue` (2 entries) variables give the
/// equilibrium when present.
fn read_mat(
    bytes: &[u8],
    origin: &str,
    map: &ColumnMap,
) -> Result<(Table, Vec<String>), DataError> {
    let vars = lmi_dsl::data::mat::parse_mat(bytes, origin)
        .map_err(|e| plain(origin, strip(&e.to_string(), origin)))?;
    let names: Vec<String> = vars.iter().map(|(n, _)| n.clone()).collect();
    let r = resolve(&names, map, origin, "variable", "")
        .map_err(|e| plain(origin, strip(&e, origin)))?;
    let mut values: [Vec<f64>; 9] = Default::default();
    let mut len: Option<(usize, &str)> = None;
    for (i, c) in r.cols.iter().enumerate() {
        let Some((j, s)) = *c else { continue };
        let (name, m) = &vars[j];
        let m = m
            .as_ref()
            .map_err(|why| plain(origin, format!("variable `{name}` ({}): {why}", KEYS[i])))?;
        if m.nrows() != 1 && m.ncols() != 1 {
            return Err(plain(
                origin,
                format!(
                    "variable `{name}` ({}) is {}x{}, not a vector",
                    KEYS[i],
                    m.nrows(),
                    m.ncols()
                ),
            ));
        }
        let v: Vec<f64> = (0..m.nrows())
            .flat_map(|a| (0..m.ncols()).map(move |b| (a, b)))
            .map(|(a, b)| m[(a, b)] * s)
            .collect();
        match len {
            Some((n, first)) if n != v.len() => {
                return Err(plain(
                    origin,
                    format!(
                        "variable `{name}` ({}) has {} entries, `{first}` has {n}",
                        KEYS[i],
                        v.len()
                    ),
                ))
            }
            None => len = Some((v.len(), name)),
            _ => {}
        }
        values[i] = v;
    }
    let vector = |n: &str, k: usize| -> Result<Option<Vec<f64>>, DataError> {
        match vars.iter().find(|(v, _)| v == n) {
            None => Ok(None),
            Some((_, Ok(m))) if m.nrows() * m.ncols() == k => Ok(Some(
                (0..m.nrows())
                    .flat_map(|a| (0..m.ncols()).map(move |b| (a, b)))
                    .map(|(a, b)| m[(a, b)])
                    .collect(),
            )),
            Some((_, Ok(m))) => Err(plain(
                origin,
                format!(
                    "variable `{n}` has {} entries, the equilibrium needs {k}",
                    m.nrows() * m.ncols()
                ),
            )),
            Some((_, Err(why))) => Err(plain(origin, format!("variable `{n}`: {why}"))),
        }
    };
    let xe = vector("xe", N_STATES)?.map(|v| [v[0], v[1], v[2]]);
    let ue = vector("ue", N_INPUTS)?.map(|v| [v[0], v[1]]);
    let ignored: Vec<String> = r
        .ignored
        .iter()
        .filter(|n| !(n.as_str() == "xe" && xe.is_some() || n.as_str() == "ue" && ue.is_some()))
        .cloned()
        .collect();
    let r = Resolved {
        cols: r.cols,
        ignored,
    };
    let notes = notes_of(&r, &names);
    Ok((
        Table {
            values,
            lines: Vec::new(),
            xe,
            ue,
            meta: Vec::new(),
        },
        notes,
    ))
}

/// `origin: message` without the repeated origin.
fn strip(message: &str, origin: &str) -> String {
    message
        .strip_prefix(&format!("{origin}: "))
        .unwrap_or(message)
        .to_string()
}

/// The checked data set of a table: uniform increasing time, enough
/// samples, the equilibrium, the derivatives (estimated when absent).
fn to_data_set(
    t: Table,
    origin: &str,
    map: &ColumnMap,
    fallback: Option<Equilibrium>,
    mut notes: Vec<String>,
) -> Result<MappedData, DataError> {
    let n = t.values[0].len();
    let line = |k: usize| t.lines.get(k).copied().unwrap_or(0);
    let time = &t.values[0];
    let mut step: Option<f64> = None;
    for k in 1..n {
        let d = time[k] - time[k - 1];
        let fail = |m: String| match t.lines.get(k) {
            Some(_) => invalid(origin, line(k), Some(k + 1), Some("t"), m),
            None => plain(origin, format!("row {}, column t: {m}", k + 1)),
        };
        if d.is_nan() || d <= 0.0 {
            return Err(fail(format!(
                "time stamps must increase: {} after {} (in s, after the scale)",
                time[k],
                time[k - 1]
            )));
        }
        match step {
            None => step = Some(d),
            Some(h) if (d - h).abs() > TIME_STEP_TOL * h => {
                return Err(fail(format!(
                    "non-uniform time step {d} s (rows 1-2 have {h} s)"
                )))
            }
            _ => {}
        }
    }
    let estimate = t.values[FIRST_DERIVATIVE].is_empty();
    let first = usize::from(estimate);
    let kept = n.saturating_sub(2 * first);
    if kept < MIN_SAMPLES {
        return Err(plain(
            origin,
            format!(
                "{n} data rows{}, at least {MIN_SAMPLES} samples are needed (n + m)",
                if estimate {
                    format!(" ({kept} after the central differences drop the first and last)")
                } else {
                    String::new()
                }
            ),
        ));
    }
    let equilibrium = match (t.xe, t.ue, fallback) {
        (Some(xe), Some(ue), _) => Equilibrium { xe, ue },
        (None, None, Some(eq)) => {
            notes.push("equilibrium: the file gives none (`# xe`/`# ue`); the configuration's set-point is used".into());
            eq
        }
        (xe, ue, _) => {
            return Err(plain(
                origin,
                format!(
                    "the equilibrium is incomplete: {} given; give both `# xe = ...` and `# ue = ...` (SI units)",
                    if xe.is_some() { "xe" } else if ue.is_some() { "ue" } else { "neither" }
                ),
            ))
        }
    };
    let h = step.unwrap_or(0.0);
    let v = &t.values;
    let samples: Vec<Sample> = (first..n - first)
        .map(|k| {
            let dx = if estimate {
                let d = |i: usize| (v[i][k + 1] - v[i][k - 1]) / (2.0 * h);
                [d(1), d(2), d(3)]
            } else {
                [v[6][k], v[7][k], v[8][k]]
            };
            Sample {
                t: v[0][k],
                x: [v[1][k], v[2][k], v[3][k]],
                u: [v[4][k], v[5][k]],
                dx,
            }
        })
        .collect();
    let mut meta = t.meta;
    meta.push(("columns".into(), map.describe()));
    if estimate {
        meta.retain(|(k, _)| k != "derivative");
        meta.push(("derivative".into(), "central".into()));
        meta.push(("h".into(), format!("{h:?}")));
        notes.push(format!(
            "derivatives: estimated by central differences (h = {h} s); the first and last samples dropped, {} kept",
            samples.len()
        ));
    }
    Ok(MappedData {
        data: DataSet {
            equilibrium,
            meta,
            samples,
        },
        notes,
    })
}

/// Reads the user's data file at `path` (`.npy`, `.mat`, anything else as
/// CSV) through `map`; `fallback` is the equilibrium used when the file
/// gives none.
pub fn read_mapped(
    path: &Path,
    map: &ColumnMap,
    fallback: Option<Equilibrium>,
) -> Result<MappedData, DataError> {
    let origin = path.display().to_string();
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let io = |e| DataError::Io(crate::files::FileError::new(path, e));
    let (table, notes) = match ext.as_str() {
        "npy" | "mat" => {
            let bytes = std::fs::read(path).map_err(io)?;
            crate::files::register_input(path);
            if ext == "npy" {
                read_npy(&bytes, &origin, map)?
            } else {
                read_mat(&bytes, &origin, map)?
            }
        }
        _ => read_csv(&crate::files::read_input(path).map_err(io)?, &origin, map)?,
    };
    to_data_set(table, &origin, map, fallback, notes)
}

/// [`read_mapped`] of CSV text (for tests and fuzzing).
pub fn parse_mapped_csv(
    text: &str,
    origin: &str,
    map: &ColumnMap,
    fallback: Option<Equilibrium>,
) -> Result<MappedData, DataError> {
    let (table, notes) = read_csv(text, origin, map)?;
    to_data_set(table, origin, map, fallback, notes)
}

/// [`read_mapped`] of the bytes of a `.npy` file (for tests and fuzzing).
pub fn parse_mapped_npy(
    bytes: &[u8],
    origin: &str,
    map: &ColumnMap,
    fallback: Option<Equilibrium>,
) -> Result<MappedData, DataError> {
    let (table, notes) = read_npy(bytes, origin, map)?;
    to_data_set(table, origin, map, fallback, notes)
}

/// [`read_mapped`] of the bytes of a `.mat` file (for tests and fuzzing).
pub fn parse_mapped_mat(
    bytes: &[u8],
    origin: &str,
    map: &ColumnMap,
    fallback: Option<Equilibrium>,
) -> Result<MappedData, DataError> {
    let (table, notes) = read_mat(bytes, origin, map)?;
    to_data_set(table, origin, map, fallback, notes)
}

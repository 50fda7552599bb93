//! The CSV files of der: the data set (written by `der collect`, read back
//! with validation; user data in the same format loads the same way) and
//! the trajectories of `der simulate`, the validation report and `der
//! microgrid`. Fields are split, quoted and joined by the `csv` crate; the
//! `#` metadata lines before the header are this format's own.
//!
//! ```text
//! # der data set v1
//! # xe = 15,10,-0.13147...        equilibrium state (i_od A, i_oq A, delta rad)
//! # ue = 419.34...,377            equilibrium input (v_s V, omega_s rad/s)
//! # <key> = <value>               any further metadata (kept on reading)
//! t [s],i_od [A],i_oq [A],delta [rad],v_s [V],omega_s [rad/s],d(i_od)/dt [A/s],d(i_oq)/dt [A/s],d(delta)/dt [rad/s]
//! 0.001,15.2,...
//! ```
//!
//! Comment lines (`#`) come only before the header; `xe` and `ue` are
//! required. Numbers are written in Rust's shortest round-trip form, so a
//! write-read cycle is exact. Rules on reading: the header must be exactly the
//! column names above; every row has all 9 fields, each a finite number; time
//! stamps increase with a uniform step (relative tolerance 1e-6); at least
//! [`MIN_SAMPLES`] rows. Fields may be quoted (RFC 4180).

use super::{DataSet, Sample};
use crate::equilibrium::Equilibrium;
use crate::files::{write_atomic, FileError};
use crate::microgrid::MicrogridRun;
use crate::params::Config;
use crate::plant::{INPUTS, N_INPUTS, N_STATES, STATES};
use crate::sim::{Gain, Scenario, Trajectory};
use std::path::Path;

pub use crate::signals::MIN_SAMPLES;

/// Relative tolerance on the uniformity of the time step.
pub const TIME_STEP_TOL: f64 = 1e-6;

/// First line of a data file.
pub const MAGIC: &str = "# der data set v1";

/// A data file that cannot be read or is invalid.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    /// The file could not be read or written.
    #[error(transparent)]
    Io(#[from] FileError),
    /// A problem at a place in the file.
    #[error("{origin}: line {line}{}{}: {message}", row.map(|r| format!(" (data row {r})")).unwrap_or_default(), column.as_ref().map(|c| format!(", column `{c}`")).unwrap_or_default())]
    Invalid {
        /// File name.
        origin: String,
        /// 1-based line number.
        line: usize,
        /// 1-based data row, when in the data.
        row: Option<usize>,
        /// Column name, when one column is at fault.
        column: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// A problem with a file read through a column map, not at a line.
    #[error("{origin}: {message}")]
    Mapped {
        /// File name.
        origin: String,
        /// What is wrong (with its row, column or variable).
        message: String,
    },
}

/// Column names with units, in file order.
pub fn column_names() -> Vec<String> {
    let mut v = vec!["t [s]".to_string()];
    v.extend(STATES.iter().map(|s| format!("{} [{}]", s.name, s.unit)));
    v.extend(INPUTS.iter().map(|s| format!("{} [{}]", s.name, s.unit)));
    v.extend(
        STATES
            .iter()
            .map(|s| format!("d({})/dt [{}/s]", s.name, s.unit)),
    );
    v
}

/// The values of a sample in file order.
pub fn row_values(s: &Sample) -> Vec<f64> {
    let mut v = vec![s.t];
    v.extend_from_slice(&s.x);
    v.extend_from_slice(&s.u);
    v.extend_from_slice(&s.dx);
    v
}

/// Numbers in Rust's shortest round-trip form (`15.0`, `1e-300`): what a
/// reader parses back to the same binary64.
fn exact(values: &[f64]) -> Vec<String> {
    values.iter().map(|v| format!("{v:?}")).collect()
}

/// A CSV file's text: the `#` comment lines, then the header and the rows
/// as the csv crate writes them (`\n` line ends, a field quoted only when it
/// needs it).
#[allow(clippy::expect_used)]
fn csv_text<R>(comments: &[String], header: &[String], rows: R) -> String
where
    R: IntoIterator,
    R::Item: IntoIterator,
    <R::Item as IntoIterator>::Item: AsRef<[u8]>,
{
    let mut out = Vec::new();
    for c in comments {
        out.extend_from_slice(c.as_bytes());
        out.push(b'\n');
    }
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(out);
    // Into memory, and every field comes from a &str: neither the writes
    // nor the UTF-8 conversion can fail.
    w.write_record(header).expect("CSV into memory");
    for r in rows {
        w.write_record(r).expect("CSV into memory");
    }
    let bytes = w.into_inner().expect("CSV into memory");
    String::from_utf8(bytes).expect("CSV of UTF-8 fields")
}

/// The file text of a data set.
pub fn to_csv_string(data: &DataSet) -> String {
    let mut comments = vec![
        MAGIC.to_string(),
        format!("# xe = {}", exact(&data.equilibrium.xe).join(",")),
        format!("# ue = {}", exact(&data.equilibrium.ue).join(",")),
    ];
    comments.extend(data.meta.iter().map(|(k, v)| format!("# {k} = {v}")));
    csv_text(
        &comments,
        &column_names(),
        data.samples.iter().map(|s| exact(&row_values(s))),
    )
}

/// Write a data set file atomically.
pub fn write_data_set(path: &Path, data: &DataSet) -> Result<(), DataError> {
    Ok(write_atomic(path, to_csv_string(data))?)
}

/// Read and validate a data set file.
pub fn read_data_set(path: &Path) -> Result<DataSet, DataError> {
    let text = crate::files::read_input(path).map_err(|source| FileError::new(path, source))?;
    parse_data_set(&text, &path.display().to_string())
}

/// A place in a data file, for errors.
struct Origin<'a>(&'a str);

impl Origin<'_> {
    fn err(
        &self,
        line: usize,
        row: Option<usize>,
        column: Option<&str>,
        message: String,
    ) -> DataError {
        DataError::Invalid {
            origin: self.0.to_string(),
            line,
            row,
            column: column.map(str::to_string),
            message,
        }
    }
}

fn parse_vector<const N: usize>(
    value: &str,
    origin: &Origin,
    line: usize,
    key: &str,
) -> Result<[f64; N], DataError> {
    let err = |message: String| origin.err(line, None, None, message);
    let parts: Vec<&str> = value.split(',').map(str::trim).collect();
    if parts.len() != N {
        return Err(err(format!(
            "`{key}` needs {N} comma-separated numbers, found {}",
            parts.len()
        )));
    }
    let mut out = [0.0; N];
    for (i, p) in parts.iter().enumerate() {
        let v: f64 = p
            .parse()
            .map_err(|_| err(format!("`{key}` entry {} is not a number: `{p}`", i + 1)))?;
        if !v.is_finite() {
            return Err(err(format!("`{key}` entry {} is not finite: `{p}`", i + 1)));
        }
        out[i] = v;
    }
    Ok(out)
}

/// [`parse_vector`] for the column-map reader.
pub(crate) fn parse_vector_at<const N: usize>(
    value: &str,
    origin: &str,
    line: usize,
    key: &str,
) -> Result<[f64; N], DataError> {
    parse_vector::<N>(value, &Origin(origin), line, key)
}

/// The `#` block before the header: the equilibrium and the metadata.
struct Preamble {
    xe: [f64; N_STATES],
    ue: [f64; N_INPUTS],
    meta: Vec<(String, String)>,
    /// 1-based line of the header.
    header_line: usize,
    /// Byte offset of the header in the text.
    header_at: usize,
}

fn parse_preamble(text: &str, origin: &Origin) -> Result<Preamble, DataError> {
    let (mut xe, mut ue) = (None, None);
    let mut meta = Vec::new();
    let mut at = 0;
    let mut header = None;
    for (i, raw) in text.split_inclusive('\n').enumerate() {
        let ln = i + 1;
        let line = raw.trim_end_matches('\n').trim_end_matches('\r');
        let Some(comment) = line.strip_prefix('#') else {
            header = Some(ln);
            break;
        };
        at += raw.len();
        let comment = comment.trim();
        if line == MAGIC || comment.is_empty() {
            continue;
        }
        let Some((key, value)) = comment.split_once('=') else {
            return Err(origin.err(
                ln,
                None,
                None,
                format!("comment is not `key = value`: `{line}` (a file of one's own format: map its columns with --columns or a [columns] section, see `der design --help`)"),
            ));
        };
        let (key, value) = (key.trim(), value.trim());
        match key {
            "xe" => xe = Some(parse_vector::<N_STATES>(value, origin, ln, key)?),
            "ue" => ue = Some(parse_vector::<N_INPUTS>(value, origin, ln, key)?),
            _ => meta.push((key.to_string(), value.to_string())),
        }
    }
    let Some(hl) = header else {
        return Err(origin.err(
            text.lines().count().max(1),
            None,
            None,
            "no header line".into(),
        ));
    };
    let Some(xe) = xe else {
        return Err(origin.err(
            hl,
            None,
            None,
            "missing `# xe = ...` line (the equilibrium state) before the header".into(),
        ));
    };
    let Some(ue) = ue else {
        return Err(origin.err(
            hl,
            None,
            None,
            "missing `# ue = ...` line (the equilibrium input) before the header".into(),
        ));
    };
    Ok(Preamble {
        xe,
        ue,
        meta,
        header_line: hl,
        header_at: at,
    })
}

/// One data row: the 9 fields as finite numbers, or what is wrong and in
/// which column.
fn parse_row(
    fields: &[&str],
    names: &[String],
    fail: impl Fn(Option<&str>, String) -> DataError,
) -> Result<Sample, DataError> {
    if fields.len() != names.len() {
        let column = names.get(fields.len()).map(String::as_str);
        return Err(fail(
            if fields.len() < names.len() {
                column
            } else {
                None
            },
            format!("{} fields, expected {}", fields.len(), names.len()),
        ));
    }
    let mut v = [0.0; 9];
    for ((out, f), name) in v.iter_mut().zip(fields).zip(names) {
        if f.is_empty() {
            return Err(fail(Some(name), "missing value".into()));
        }
        let x: f64 = f
            .parse()
            .map_err(|_| fail(Some(name), format!("not a number: `{f}`")))?;
        if !x.is_finite() {
            return Err(fail(Some(name), format!("value is not finite: `{f}`")));
        }
        *out = x;
    }
    Ok(Sample {
        t: v[0],
        x: [v[1], v[2], v[3]],
        u: [v[4], v[5]],
        dx: [v[6], v[7], v[8]],
    })
}

/// Parse and validate data set text; `origin` names it in errors.
pub fn parse_data_set(text: &str, origin: &str) -> Result<DataSet, DataError> {
    let names = column_names();
    let origin = Origin(origin);
    // A byte-order mark (spreadsheet exports) is not part of the first line.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let pre = parse_preamble(text, &origin)?;
    let hl = pre.header_line;
    let body = &text[pre.header_at..];
    // The csv crate skips empty lines; the format refuses them between rows
    // (trailing blank lines at the end of the file are allowed).
    let blank: Vec<usize> = body
        .lines()
        .enumerate()
        .filter(|(_, l)| l.trim().is_empty())
        .map(|(i, _)| hl + i)
        .collect();
    let last = body
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, _)| hl + i)
        .last()
        .unwrap_or(hl);
    let mut blank = blank.into_iter().filter(|&b| b > hl && b < last).peekable();
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(body.as_bytes());
    let mut record = csv::StringRecord::new();
    let mut header = true;
    let mut samples: Vec<Sample> = Vec::new();
    let mut first_step: Option<f64> = None;
    loop {
        let line_of = |p: &csv::Position| hl + p.line() as usize - 1;
        match reader.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) => {
                let ln = e.position().map_or(last, line_of);
                return Err(origin.err(ln, Some(ln - hl), None, e.to_string()));
            }
        }
        let ln = record.position().map_or(last, line_of);
        if header {
            header = false;
            // An empty header line (skipped by the reader) is a header of
            // one empty column.
            let found: Vec<&str> = if ln == hl {
                record.iter().map(str::trim).collect()
            } else {
                vec![""]
            };
            check_header(&found, &names, &origin, hl)?;
            continue;
        }
        if ln > last {
            break; // blank lines at the end of the file
        }
        let row = ln - hl;
        if let Some(b) = blank.next_if(|&b| b <= ln) {
            return Err(origin.err(b, Some(b - hl), None, "empty row".into()));
        }
        if record.get(0).is_some_and(|f| f.starts_with('#')) {
            return Err(origin.err(
                ln,
                Some(row),
                None,
                "comment lines are allowed only before the header".into(),
            ));
        }
        let fields: Vec<&str> = record.iter().map(str::trim).collect();
        let fail = |column: Option<&str>, message| origin.err(ln, Some(row), column, message);
        let s = parse_row(&fields, &names, fail)?;
        if let Some(prev) = samples.last() {
            let step = s.t - prev.t;
            if step <= 0.0 {
                return Err(fail(
                    Some(&names[0]),
                    format!("time stamps must increase: {} after {}", s.t, prev.t),
                ));
            }
            match first_step {
                None => first_step = Some(step),
                Some(h) => {
                    if (step - h).abs() > TIME_STEP_TOL * h {
                        return Err(fail(
                            Some(&names[0]),
                            format!("non-uniform time step {step} s (rows 1-2 have {h} s)"),
                        ));
                    }
                }
            }
        }
        samples.push(s);
    }
    if header {
        // No record at all: the header line is empty and nothing follows.
        check_header(&[""], &names, &origin, hl)?;
    }
    if samples.len() < MIN_SAMPLES {
        return Err(origin.err(
            last,
            None,
            None,
            format!(
                "{} data rows, at least {MIN_SAMPLES} are needed (n + m)",
                samples.len()
            ),
        ));
    }
    Ok(DataSet {
        equilibrium: Equilibrium {
            xe: pre.xe,
            ue: pre.ue,
        },
        meta: pre.meta,
        samples,
    })
}

fn check_header(
    found: &[&str],
    names: &[String],
    origin: &Origin,
    hl: usize,
) -> Result<(), DataError> {
    if found.len() != names.len() {
        return Err(origin.err(
            hl,
            None,
            None,
            format!(
                "header has {} columns, expected {}: {}",
                found.len(),
                names.len(),
                names.join(",")
            ),
        ));
    }
    for (i, (f, e)) in found.iter().zip(names).enumerate() {
        if f != e {
            return Err(origin.err(
                hl,
                None,
                Some(f),
                format!(
                    "column {} should be `{e}` (a file of other column names, order or units: map them with --columns or a [columns] section, see `der design --help`)",
                    i + 1
                ),
            ));
        }
    }
    Ok(())
}

/// The trajectory file: comment lines (status, gain, equilibrium), a header
/// with units, then one row per record.
pub fn trajectory_csv(traj: &Trajectory, sc: &Scenario, gain: &Option<Gain>) -> String {
    let comments = vec![
        "# der trajectory v1".to_string(),
        format!("# status = {}", traj.status),
        format!("# plant = {}", sc.plant),
        match gain {
            Some(k) => format!(
                "# K = {};{}",
                exact(&k[0]).join(","),
                exact(&k[1]).join(",")
            ),
            None => "# K = none (open loop)".to_string(),
        },
    ];
    let mut cols = vec!["t [s]".to_string()];
    cols.extend(STATES.iter().map(|s| format!("{} [{}]", s.name, s.unit)));
    cols.extend(
        STATES
            .iter()
            .map(|s| format!("{}_meas [{}]", s.name, s.unit)),
    );
    cols.extend(INPUTS.iter().map(|s| format!("{} [{}]", s.name, s.unit)));
    cols.push("p [W]".into());
    cols.push("q [VAR]".into());
    let rows = traj.records.iter().map(|r| {
        let mut v = vec![r.t];
        v.extend_from_slice(&r.x);
        v.extend_from_slice(&r.y);
        v.extend_from_slice(&r.u);
        v.push(r.power.p);
        v.push(r.power.q);
        exact(&v)
    });
    csv_text(&comments, &cols, rows)
}

/// The microgrid trajectory (`der microgrid`): comment lines with the
/// settings, then one row per record (numbers in Rust's `Display` form).
pub fn microgrid_trajectory_csv(config: &Config, run: &MicrogridRun, controller: &str) -> String {
    let mp = &config.microgrid;
    let comments = [
        "# der microgrid trajectory v1".to_string(),
        format!("# controller = {controller}"),
        format!(
            "# converter = {}, bridge = {}, f_sw = {} Hz, v_dc = {} V",
            mp.converter, config.switched.bridge, config.switched.f_sw, config.switched.v_dc
        ),
        format!("# status = {}", run.status),
    ];
    let header = [
        "t [s]",
        "v1 [pu]",
        "v2 [pu]",
        "v3 [pu]",
        "P [W]",
        "Q [VAR]",
        "P_ref [W]",
        "Q_ref [VAR]",
        "i_od [A]",
        "i_oq [A]",
        "i_d_ref [A]",
        "i_q_ref [A]",
        "delta [rad]",
        "v_c [V]",
        "omega_s [rad/s]",
        "omega_pll [rad/s]",
        "P_wind [W]",
        "Q_wind [VAR]",
        "P_bat [W]",
        "Q_bat [VAR]",
        "soc [1]",
        "P_grid [W]",
        "Q_grid [VAR]",
    ]
    .map(String::from);
    let rows = run.records.iter().map(|r| {
        [
            r.t,
            r.v_pu[0],
            r.v_pu[1],
            r.v_pu[2],
            r.der_power[0],
            r.der_power[1],
            r.der_ref[0],
            r.der_ref[1],
            r.i_o[0],
            r.i_o[1],
            r.i_ref[0],
            r.i_ref[1],
            r.delta,
            r.u[0],
            r.u[1],
            r.omega_pll,
            r.wind[0],
            r.wind[1],
            r.battery[0],
            r.battery[1],
            r.soc,
            r.grid[0],
            r.grid[1],
        ]
        .map(|v| v.to_string())
    });
    csv_text(&comments, &header, rows)
}
#[cfg(test)]
mod tests {
    use super::*;

    fn sample_set() -> DataSet {
        let samples = (0..8)
            .map(|k| {
                let t = 1e-3 * (k as f64 + 1.0);
                Sample {
                    t,
                    x: [
                        15.0 + 0.1 * t.sin(),
                        10.0 - t / 3.0,
                        -0.131_473 + 1e-17 * k as f64,
                    ],
                    u: [419.343 + k as f64 / 7.0, 377.0 - 1.0 / 3.0],
                    dx: [1e-300, -2.5e7, std::f64::consts::PI],
                }
            })
            .collect();
        DataSet {
            equilibrium: Equilibrium {
                xe: [15.0, 10.0, -0.131_473_123],
                ue: [419.343_456, 377.0],
            },
            meta: vec![("h".into(), "0.0005".into()), ("seed".into(), "3".into())],
            samples,
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let d = sample_set();
        let back = parse_data_set(&to_csv_string(&d), "rt").expect("parses");
        assert_eq!(back, d);
    }

    #[test]
    fn atomic_write_then_read() {
        let dir = std::env::temp_dir().join(format!("der-csv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("tmp dir");
        let p = dir.join("d.csv");
        let d = sample_set();
        write_data_set(&p, &d).expect("write");
        assert_eq!(read_data_set(&p).expect("read"), d);
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Replace line `n` (1-based) of the good file and parse.
    fn with_line(n: usize, new: &str) -> String {
        let text = to_csv_string(&sample_set());
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        lines[n - 1] = new.to_string();
        let msg = match parse_data_set(&(lines.join("\n") + "\n"), "bad.csv") {
            Ok(_) => panic!("accepted bad line {n}: {new}"),
            Err(e) => e.to_string(),
        };
        msg
    }

    // Good file layout: 1 magic, 2 xe, 3 ue, 4-5 meta, 6 header, 7.. data rows.
    #[test]
    fn bad_values_name_row_and_column() {
        let nan = with_line(8, "0.002,NaN,10,0,419,377,0,0,0");
        assert!(
            nan.contains("line 8 (data row 2), column `i_od [A]`") && nan.contains("not finite"),
            "{nan}"
        );
        let inf = with_line(8, "0.002,15,10,0,inf,377,0,0,0");
        assert!(
            inf.contains("column `v_s [V]`") && inf.contains("not finite"),
            "{inf}"
        );
        let word = with_line(9, "0.003,15,10,0,419,377,0,abc,0");
        assert!(
            word.contains("data row 3")
                && word.contains("d(i_oq)/dt [A/s]")
                && word.contains("`abc`"),
            "{word}"
        );
        let missing = with_line(8, "0.002,15,,0,419,377,0,0,0");
        assert!(
            missing.contains("column `i_oq [A]`") && missing.contains("missing value"),
            "{missing}"
        );
    }

    #[test]
    fn ragged_and_empty_rows() {
        let short = with_line(10, "0.004,15,10,0,419,377,0");
        assert!(
            short.contains("data row 4") && short.contains("7 fields, expected 9"),
            "{short}"
        );
        assert!(
            short.contains("d(i_oq)/dt"),
            "names the first missing column: {short}"
        );
        let long = with_line(10, "0.004,15,10,0,419,377,0,0,0,1");
        assert!(long.contains("10 fields"), "{long}");
        let empty = with_line(9, "");
        assert!(
            empty.contains("line 9 (data row 3)") && empty.contains("empty row"),
            "{empty}"
        );
    }

    #[test]
    fn bad_time_stamps() {
        let back = with_line(9, "0.001,15,10,0,419,377,0,0,0");
        assert!(
            back.contains("(data row 3), column `t [s]`") && back.contains("must increase"),
            "{back}"
        );
        let uneven = with_line(10, "0.0045,15,10,0,419,377,0,0,0");
        assert!(
            uneven.contains("data row 4") && uneven.contains("non-uniform"),
            "{uneven}"
        );
    }

    #[test]
    fn bad_header_and_metadata() {
        let renamed = with_line(6, "t [s],i_d [A],i_oq [A],delta [rad],v_s [V],omega_s [rad/s],d(i_od)/dt [A/s],d(i_oq)/dt [A/s],d(delta)/dt [rad/s]");
        assert!(
            renamed.contains("line 6, column `i_d [A]`")
                && renamed.contains("should be `i_od [A]`"),
            "{renamed}"
        );
        let unit = with_line(6, "t [ms],i_od [A],i_oq [A],delta [rad],v_s [V],omega_s [rad/s],d(i_od)/dt [A/s],d(i_oq)/dt [A/s],d(delta)/dt [rad/s]");
        assert!(unit.contains("`t [ms]`"), "{unit}");
        let few = with_line(6, "t [s],i_od [A]");
        assert!(few.contains("header has 2 columns"), "{few}");
        let no_xe = with_line(2, "# note = nothing");
        assert!(no_xe.contains("missing `# xe"), "{no_xe}");
        let bad_xe = with_line(2, "# xe = 1,2");
        assert!(
            bad_xe.contains("line 2") && bad_xe.contains("needs 3"),
            "{bad_xe}"
        );
    }

    #[test]
    fn too_few_samples() {
        let mut d = sample_set();
        d.samples.truncate(MIN_SAMPLES - 1);
        let e = parse_data_set(&to_csv_string(&d), "few.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("4 data rows, at least 5"), "{e}");
    }

    /// A file as the hand-written writer before the csv crate wrote it
    /// (same `#` lines, header and number forms).
    const WRITTEN_BEFORE: &str = "# der data set v1\n\
        # xe = 15.0,10.0,-0.13147343159926209\n\
        # ue = 419.34312795247297,377.0\n\
        # plant = lumped\n\
        # h = 0.0001\n\
        t [s],i_od [A],i_oq [A],delta [rad],v_s [V],omega_s [rad/s],d(i_od)/dt [A/s],d(i_oq)/dt [A/s],d(delta)/dt [rad/s]\n\
        0.0002,15.0,10.0,-0.13147343159926209,419.34312795247297,377.0,0.0,0.0,0.0\n\
        0.0004,15.5,9.75,-0.1314,430.0,377.0,1e-5,-25000000.0,3.141592653589793\n\
        0.0006,15.25,9.5,-0.1313,410.0,376.5,120.5,-3.0,0.0\n\
        0.0008,15.125,9.25,-0.1312,400.0,377.5,1e300,1e-300,-0.0\n\
        0.001,15.0,9.0,-0.1311,419.0,377.0,0.5,0.25,0.125\n";

    #[test]
    fn files_written_before_read_and_write_back_the_same() {
        let d = parse_data_set(WRITTEN_BEFORE, "old.csv").expect("reads");
        assert_eq!(d.samples.len(), 5);
        assert_eq!(d.samples[1].dx, [1e-5, -2.5e7, std::f64::consts::PI]);
        assert_eq!(d.samples[3].dx[0], 1e300);
        assert_eq!(
            d.meta,
            vec![
                ("plant".to_string(), "lumped".to_string()),
                ("h".to_string(), "0.0001".to_string())
            ]
        );
        // The csv crate writes the same text, byte for byte.
        assert_eq!(to_csv_string(&d), WRITTEN_BEFORE);
    }

    #[test]
    fn crlf_quotes_and_a_byte_order_mark_read_the_same() {
        let plain = parse_data_set(WRITTEN_BEFORE, "a.csv").expect("reads");
        let crlf = WRITTEN_BEFORE.replace('\n', "\r\n");
        assert_eq!(parse_data_set(&crlf, "b.csv").expect("CRLF"), plain);
        let bom = format!("\u{feff}{WRITTEN_BEFORE}");
        assert_eq!(parse_data_set(&bom, "c.csv").expect("BOM"), plain);
        let quoted = WRITTEN_BEFORE.replace("0.0006,15.25", "\"0.0006\",\"15.25\"");
        assert_eq!(parse_data_set(&quoted, "d.csv").expect("quoted"), plain);
        // Trailing blank lines are allowed, a blank line between rows is not.
        let trailing = format!("{WRITTEN_BEFORE}\n  \n\n");
        assert_eq!(parse_data_set(&trailing, "e.csv").expect("trailing"), plain);
        let gap = WRITTEN_BEFORE.replace("\n0.0006", "\n\n0.0006");
        let e = parse_data_set(&gap, "f.csv").unwrap_err().to_string();
        assert!(e.contains("f.csv: line 9 (data row 3): empty row"), "{e}");
    }

    #[test]
    fn a_bad_cell_in_a_file_names_the_file_row_and_column() {
        let dir = std::env::temp_dir().join(format!("der-csv-bad-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("tmp dir");
        let p = dir.join("bad.csv");
        let text = WRITTEN_BEFORE.replace("410.0,376.5", "4l0.0,376.5");
        std::fs::write(&p, text).expect("write");
        let e = read_data_set(&p).unwrap_err().to_string();
        assert_eq!(
            e,
            format!(
                "{}: line 9 (data row 3), column `v_s [V]`: not a number: `4l0.0`",
                p.display()
            )
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn broken_csv_is_an_error_not_a_panic() {
        for text in [
            "# der data set v1\n# xe = 1,2,3\n# ue = 1,2\n",
            "# xe = 1,2,3\n# ue = 1,2\n\n",
            "# xe = 1,2,3\n# ue = 1,2\n\n0.1,1,2,3,4,5,6,7,8\n",
            &WRITTEN_BEFORE.replace("0.0008,", "\"0.0008,"),
            &WRITTEN_BEFORE.replace("0.0008,", "0.0008\r0.0009,"),
            &WRITTEN_BEFORE.replace("\n", "\r"),
            &WRITTEN_BEFORE.replace("0.0004,", "# late comment\n0.0004,"),
        ] {
            assert!(parse_data_set(text, "x.csv").is_err(), "{text}");
        }
    }
}

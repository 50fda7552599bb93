//! NumPy `.npy` files (what `numpy.save` writes), read with the `npyz`
//! crate.
//!
//! - dtypes: float64 and float32, the integers (`i1`..`i8`, `u1`..`u8`) and
//!   booleans, little- or big-endian (npyz swaps the bytes); an integer
//!   beyond 2^53 in magnitude, which f64 cannot hold exactly, is an error.
//! - shapes: 1-D (a column, `n x 1`), 2-D (`rows x cols`) and 0-D (`1 x 1`),
//!   C or Fortran order. More dimensions are an error.
//! - NaN and infinities are rejected with their row and column.
//!
//! Before the bytes reach npyz, the preamble is checked here so that a
//! hostile file gives an error rather than a huge allocation or an
//! arithmetic overflow: the header length against the file's size (and at
//! most [`MAX_HEADER`] bytes), the nesting of its brackets, and the product
//! of the shape against the bytes that follow the header.

use super::DataError;
use faer::{Mat, MatRef};

/// The longest header read (NumPy's own reader refuses more than 10000 bytes
/// by default).
pub const MAX_HEADER: usize = 1 << 16;
/// The deepest nesting of brackets in the header (a plain dtype has none
/// beyond the shape's tuple).
const MAX_NESTING: usize = 8;
/// The largest integer magnitude that f64 holds exactly.
const EXACT_INT: u64 = 1 << 53;

fn err(path: &str, message: impl Into<String>) -> DataError {
    DataError::Npy {
        path: path.into(),
        message: message.into(),
    }
}

/// The header text, shortened for a message.
fn shown(text: &str) -> String {
    let t = text.trim_end();
    if t.chars().count() > 120 {
        format!("{}...", t.chars().take(120).collect::<String>())
    } else {
        t.to_string()
    }
}

/// `(5, 3)` of `'shape': (5, 3)` in the header text, as numbers; `None` when
/// the text has no such entry (npyz then reports the header).
fn shape_of(text: &str) -> Option<Result<Vec<u64>, String>> {
    let at = text.find("'shape'").or_else(|| text.find("\"shape\""))?;
    let rest = text[at + 7..].trim_start().strip_prefix(':')?.trim_start();
    let close = match rest.chars().next()? {
        '(' => ')',
        '[' => ']',
        _ => return None,
    };
    let end = rest.find(close)?;
    let mut dims = Vec::new();
    for part in rest[1..end].split(',') {
        let p = part.trim();
        if p.is_empty() {
            continue;
        }
        match p.parse::<u64>() {
            Ok(d) => dims.push(d),
            Err(_) => return Some(Err(format!("shape entry `{p}` is not a whole number"))),
        }
    }
    Some(Ok(dims))
}

fn shape_text(shape: &[u64]) -> String {
    match shape {
        [d] => format!("({d},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(u64::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Reads the numbers as `T`, then as f64 through `to_f64` (which refuses
/// what f64 cannot hold exactly).
fn read_as<T: npyz::Deserialize>(
    header: npyz::NpyHeader,
    data: &[u8],
    to_f64: impl Fn(T) -> Option<f64>,
) -> Result<Vec<f64>, (usize, String)> {
    let npy = npyz::NpyFile::with_header(header, data);
    let reader = npy.data::<T>().map_err(|e| (0, e.to_string()))?;
    let mut out = Vec::with_capacity(data.len() / std::mem::size_of::<T>().max(1));
    for (k, v) in reader.enumerate() {
        let v = v.map_err(|e| (k, e.to_string()))?;
        out.push(
            to_f64(v).ok_or((
                k,
                "an integer beyond 2^53 in magnitude, which a 64-bit float does not hold exactly"
                    .to_string(),
            ))?,
        );
    }
    Ok(out)
}

/// Parses the bytes of a `.npy` file; `path` names it in errors.
pub fn parse_npy(bytes: &[u8], path: &str) -> Result<Mat<f64>, DataError> {
    const MAGIC: &[u8] = b"\x93NUMPY";
    if !bytes.starts_with(MAGIC) {
        if bytes.starts_with(b"PK\x03\x04") {
            return Err(err(
                path,
                "a NumPy .npz archive, not an .npy file: save each array with numpy.save and bind it with NAME=FILE.npy",
            ));
        }
        return Err(err(
            path,
            "not a NumPy .npy file (it does not start with the bytes \\x93NUMPY)",
        ));
    }
    let Some(&[major, minor]) = bytes.get(6..8) else {
        return Err(err(
            path,
            "truncated: the file ends inside the .npy preamble",
        ));
    };
    let (len_bytes, start) = match major {
        1 => (2, 10),
        2 | 3 => (4, 12),
        _ => {
            return Err(err(
                path,
                format!(
                    ".npy format version {major}.{minor} is not supported (1.0, 2.0 and 3.0 are)"
                ),
            ))
        }
    };
    let Some(len) = bytes.get(8..8 + len_bytes) else {
        return Err(err(
            path,
            "truncated: the file ends inside the .npy preamble",
        ));
    };
    let header_len = len
        .iter()
        .rev()
        .fold(0usize, |acc, &b| (acc << 8) | usize::from(b));
    if header_len > MAX_HEADER {
        return Err(err(
            path,
            format!("header of {header_len} bytes: at most {MAX_HEADER} are read"),
        ));
    }
    let data_start = start + header_len;
    let Some(header_bytes) = bytes.get(start..data_start) else {
        return Err(err(
            path,
            format!(
                "truncated: the header should have {header_len} bytes, the file ends after {}",
                bytes.len() - start.min(bytes.len())
            ),
        ));
    };
    let text = String::from_utf8_lossy(header_bytes);
    let mut depth = 0usize;
    for c in text.chars() {
        match c {
            '(' | '[' | '{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(err(
                        path,
                        format!(
                            "header `{}`: brackets nested more than {MAX_NESTING} deep (a structured dtype, which is not read)",
                            shown(&text)
                        ),
                    ));
                }
            }
            ')' | ']' | '}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    // The number of entries, checked here: npyz multiplies the shape
    // without an overflow check.
    // A header that numpy.save writes has one plain `'shape': (...)` entry
    // and no escape sequences; anything else is refused before npyz sees it.
    if text.contains('\\') || text.matches("shape").count() != 1 {
        return Err(err(
            path,
            format!(
                "header `{}` is not a .npy header as numpy.save writes it (one `'shape': (...)` entry, no escapes)",
                shown(&text)
            ),
        ));
    }
    {
        let Some(shape) = shape_of(&text) else {
            return Err(err(
                path,
                format!("header `{}`: no `'shape': (...)` entry", shown(&text)),
            ));
        };
        let shape = shape.map_err(|m| err(path, format!("header `{}`: {m}", shown(&text))))?;
        if shape
            .iter()
            .try_fold(1u64, |acc, &d| acc.checked_mul(d))
            .is_none_or(|n| n > bytes.len() as u64)
        {
            return Err(err(
                path,
                format!(
                    "truncated: shape {} needs more entries than the file has bytes ({})",
                    shape_text(&shape),
                    bytes.len()
                ),
            ));
        }
    }
    let header = npyz::NpyHeader::from_reader(bytes).map_err(|e| {
        err(
            path,
            format!("header `{}` is not a valid .npy header: {e}", shown(&text)),
        )
    })?;
    let shape = header.shape().to_vec();
    let (rows, cols) = match shape[..] {
        [] => (1, 1),
        [n] => (n as usize, 1),
        [r, c] => (r as usize, c as usize),
        _ => {
            return Err(err(
                path,
                format!(
                    "shape {} is {}-D: only 1-D (a column) and 2-D arrays are read",
                    shape_text(&shape),
                    shape.len()
                ),
            ))
        }
    };
    let fortran = shape.len() == 2 && header.order() == npyz::Order::Fortran;
    let dtype = header.dtype();
    let npyz::DType::Plain(ts) = &dtype else {
        return Err(err(
            path,
            format!(
                "dtype {} is a structured (record) dtype: only plain numbers are read (float64, float32, integers)",
                dtype.descr()
            ),
        ));
    };
    let size = ts.size_field();
    let n = rows * cols;
    let need = (n as u64).saturating_mul(size);
    let have = (bytes.len() - data_start) as u64;
    if have < need {
        return Err(err(
            path,
            format!(
                "truncated: shape {} of `{ts}` needs {need} bytes of data, the file has {have}",
                shape_text(&shape)
            ),
        ));
    }
    if have > need {
        return Err(err(
            path,
            format!(
                "{} bytes after the data of shape {} of `{ts}` (a damaged or concatenated file)",
                have - need,
                shape_text(&shape)
            ),
        ));
    }
    use npyz::TypeChar as C;
    let data = &bytes[data_start..];
    let exact_i = |v: i64| (v.unsigned_abs() <= EXACT_INT).then_some(v as f64);
    let exact_u = |v: u64| (v <= EXACT_INT).then_some(v as f64);
    let little = ts.endianness() == npyz::Endianness::Little;
    let values = match (ts.type_char(), size) {
        // The common case, decoded here directly (npyz reads one entry
        // per call through io::Read, about as slow as parsing text).
        (C::Float, 8) if little => Ok(data
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
            .collect()),
        (C::Float, 4) if little => Ok(data
            .chunks_exact(4)
            .map(|c| f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])))
            .collect()),
        (C::Float, 8) => read_as::<f64>(header, data, Some),
        (C::Float, 4) => read_as::<f32>(header, data, |v| Some(f64::from(v))),
        (C::Int, 1) => read_as::<i8>(header, data, |v| Some(f64::from(v))),
        (C::Int, 2) => read_as::<i16>(header, data, |v| Some(f64::from(v))),
        (C::Int, 4) => read_as::<i32>(header, data, |v| Some(f64::from(v))),
        (C::Int, 8) => read_as::<i64>(header, data, exact_i),
        (C::Uint, 1) => read_as::<u8>(header, data, |v| Some(f64::from(v))),
        (C::Uint, 2) => read_as::<u16>(header, data, |v| Some(f64::from(v))),
        (C::Uint, 4) => read_as::<u32>(header, data, |v| Some(f64::from(v))),
        (C::Uint, 8) => read_as::<u64>(header, data, exact_u),
        (C::Bool, 1) => read_as::<bool>(header, data, |v| Some(f64::from(u8::from(v)))),
        _ => {
            return Err(err(
                path,
                format!(
                    "dtype `{ts}` is not supported: give float64 (`<f8`), float32 (`<f4`) or integers{}",
                    if ts.type_char() == C::Complex {
                        " (a complex array: bind its real and imaginary parts as two arrays)"
                    } else {
                        ""
                    }
                ),
            ))
        }
    };
    // Row and column (1-based) of the k-th stored entry.
    let place = |k: usize| -> (usize, usize) {
        if cols == 0 || rows == 0 {
            (1, 1)
        } else if fortran {
            (k % rows + 1, k / rows + 1)
        } else {
            (k / cols + 1, k % cols + 1)
        }
    };
    let values = values.map_err(|(k, m)| {
        let (r, c) = place(k);
        err(path, format!("row {r}, column {c}: {m}"))
    })?;
    if n == 0 {
        return Err(err(
            path,
            format!("shape {}: the array is empty", shape_text(&shape)),
        ));
    }
    if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        let (r, c) = place(k);
        return Err(err(
            path,
            format!(
                "row {r}, column {c}: {} is not finite (NaN and infinities are not allowed)",
                values[k]
            ),
        ));
    }
    Ok(if fortran {
        Mat::from_fn(rows, cols, |i, j| values[j * rows + i])
    } else {
        Mat::from_fn(rows, cols, |i, j| values[i * cols + j])
    })
}

/// A NumPy `.npy` file (format 1.0) of `m` as a C-order little-endian
/// float64 array: what `numpy.save` writes for it. For tests, fixtures and
/// the load-time measurement (as [`super::mat::write_mat`]).
pub fn write_npy(m: MatRef<'_, f64>) -> Vec<u8> {
    let mut h = format!(
        "{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}",
        m.nrows(),
        m.ncols()
    );
    // The header is padded so that the data start on a 64-byte boundary.
    while !(10 + h.len() + 1).is_multiple_of(64) {
        h.push(' ');
    }
    h.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(h.len() as u16).to_le_bytes());
    out.extend_from_slice(h.as_bytes());
    out.reserve(8 * m.nrows() * m.ncols());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            out.extend_from_slice(&m[(i, j)].to_le_bytes());
        }
    }
    out
}

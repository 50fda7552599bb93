//! MATLAB level-5 MAT-files (what `save` writes by default, `-v7`, and
//! `-v6`; scipy.io.savemat), read here, with zlib streams inflated by
//! `flate2`.
//!
//! Every variable is a real, full, numeric 2-D array (vectors included) of
//! any numeric class (double, single, the integers, logical); the entries
//! may be stored in a smaller type than the class (MATLAB does that for
//! integer-valued doubles). Little- and big-endian files are read.
//!
//! Variables of another kind are returned as a reason naming their kind
//! (complex, sparse, cell, struct, char, object, function handle, N-D), so
//! that the caller can name the variable; v7.3 files (HDF5) are refused with
//! a message that says so and suggests `save -v7`.
//!
//! Limits against hostile files: every length is checked against the bytes
//! that are there; an element is inflated only up to the length its tag
//! declares, into a buffer that grows as the data arrive.

use super::DataError;
use faer::{Mat, MatRef};
use std::io::Read;

/// The largest integer magnitude that f64 holds exactly.
const EXACT_INT: u64 = 1 << 53;

// Data types (the `mi*` constants of the format).
const MI_INT8: u32 = 1;
const MI_UINT8: u32 = 2;
const MI_INT16: u32 = 3;
const MI_UINT16: u32 = 4;
const MI_INT32: u32 = 5;
const MI_UINT32: u32 = 6;
const MI_SINGLE: u32 = 7;
const MI_DOUBLE: u32 = 9;
const MI_INT64: u32 = 12;
const MI_UINT64: u32 = 13;
const MI_MATRIX: u32 = 14;
const MI_COMPRESSED: u32 = 15;
const MI_UTF8: u32 = 16;

/// One variable of the file: its matrix, or why it is not read.
pub type Variable = (String, Result<Mat<f64>, String>);

fn err(path: &str, message: impl Into<String>) -> DataError {
    DataError::Mat {
        path: path.into(),
        message: message.into(),
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Endian {
    Little,
    Big,
}

impl Endian {
    fn u32(self, b: &[u8]) -> u32 {
        let a = [b[0], b[1], b[2], b[3]];
        match self {
            Endian::Little => u32::from_le_bytes(a),
            Endian::Big => u32::from_be_bytes(a),
        }
    }
    fn u64(self, b: &[u8]) -> u64 {
        let a = [b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]];
        match self {
            Endian::Little => u64::from_le_bytes(a),
            Endian::Big => u64::from_be_bytes(a),
        }
    }
    fn u16(self, b: &[u8]) -> u16 {
        let a = [b[0], b[1]];
        match self {
            Endian::Little => u16::from_le_bytes(a),
            Endian::Big => u16::from_be_bytes(a),
        }
    }
}

/// A data element: its type, its data, and the offset just past it.
struct Element<'a> {
    kind: u32,
    data: &'a [u8],
    next: usize,
}

/// The element at byte `at` of `buf` (normal or small format). Every
/// element but a compressed one is followed by padding to 8 bytes.
fn element(buf: &[u8], at: usize, e: Endian) -> Result<Element<'_>, String> {
    let tag = buf
        .get(at..at + 8)
        .ok_or_else(|| format!("truncated: a data element tag at byte {at} runs past the end"))?;
    let first = e.u32(&tag[..4]);
    // Small data element format: the byte count in the upper 16 bits of
    // the first word, up to 4 bytes of data in the second.
    let small = first >> 16;
    if small != 0 {
        let n = small as usize;
        if n > 4 {
            return Err(format!(
                "a small data element at byte {at} declares {n} bytes (at most 4)"
            ));
        }
        return Ok(Element {
            kind: first & 0xffff,
            data: &tag[4..4 + n],
            next: at + 8,
        });
    }
    let kind = first;
    let n = e.u32(&tag[4..]) as usize;
    let start = at + 8;
    let data = buf.get(start..start.saturating_add(n)).ok_or_else(|| {
        format!(
            "truncated: a data element at byte {at} declares {n} bytes, {} are left",
            buf.len() - start.min(buf.len())
        )
    })?;
    let next = if kind == MI_COMPRESSED {
        start + n
    } else {
        (start + n).div_ceil(8) * 8
    };
    Ok(Element { kind, data, next })
}

fn class_name(class: u32) -> &'static str {
    match class {
        1 => "a cell array",
        2 => "a struct",
        3 => "an object",
        4 => "a char array (text)",
        5 => "a sparse matrix",
        16 => "a function handle",
        17 => "an object (opaque class, e.g. a string, table or datetime)",
        _ => "of an unknown class",
    }
}

/// The entries of a numeric sub-element as f64, in stored order.
fn numbers(kind: u32, data: &[u8], e: Endian) -> Result<Vec<f64>, String> {
    let size = match kind {
        MI_INT8 | MI_UINT8 => 1,
        MI_INT16 | MI_UINT16 => 2,
        MI_INT32 | MI_UINT32 | MI_SINGLE => 4,
        MI_DOUBLE | MI_INT64 | MI_UINT64 => 8,
        _ => return Err(format!("its data have the non-numeric type {kind}")),
    };
    if !data.len().is_multiple_of(size) {
        return Err(format!(
            "its data have {} bytes, not a whole number of {size}-byte entries",
            data.len()
        ));
    }
    let chunks = data.chunks_exact(size);
    // One loop per type (the type is matched once, not per entry).
    let out: Vec<f64> = match kind {
        MI_INT8 => chunks.map(|c| f64::from(c[0] as i8)).collect(),
        MI_UINT8 => chunks.map(|c| f64::from(c[0])).collect(),
        MI_INT16 => chunks.map(|c| f64::from(e.u16(c) as i16)).collect(),
        MI_UINT16 => chunks.map(|c| f64::from(e.u16(c))).collect(),
        MI_INT32 => chunks.map(|c| f64::from(e.u32(c) as i32)).collect(),
        MI_UINT32 => chunks.map(|c| f64::from(e.u32(c))).collect(),
        MI_SINGLE => chunks
            .map(|c| f64::from(f32::from_bits(e.u32(c))))
            .collect(),
        MI_DOUBLE => chunks.map(|c| f64::from_bits(e.u64(c))).collect(),
        _ => {
            let signed = kind == MI_INT64;
            let mut out = Vec::with_capacity(data.len() / size);
            for c in chunks {
                let v = e.u64(c);
                let (mag, x) = if signed {
                    ((v as i64).unsigned_abs(), v as i64 as f64)
                } else {
                    (v, v as f64)
                };
                if mag > EXACT_INT {
                    return Err(format!("entry {} is an integer beyond 2^53 in magnitude, which a 64-bit float does not hold exactly", out.len() + 1));
                }
                out.push(x);
            }
            out
        }
    };
    Ok(out)
}

/// The variable in the content of a miMATRIX element. `Err` before the name
/// is known: the element is broken (a file error); `Ok((name, Err))`: a
/// variable that is not read, and why.
fn matrix(data: &[u8], at: usize, e: Endian) -> Result<Variable, String> {
    let place = |m: String| format!("the variable at byte {at}: {m}");
    let flags = element(data, 0, e).map_err(place)?;
    if flags.kind != MI_UINT32 || flags.data.len() != 8 {
        return Err(place("its array flags are missing".into()));
    }
    let word = e.u32(flags.data);
    let class = word & 0xff;
    let complex = word & 0x0800 != 0;
    let name_of = |el: &Element| -> Result<String, String> {
        if el.kind != MI_INT8 && el.kind != MI_UTF8 && el.kind != MI_UINT8 {
            return Err(place("its name is missing".into()));
        }
        Ok(String::from_utf8_lossy(el.data).into_owned())
    };
    if class == 17 {
        // Opaque: flags, name, class name, data (no dimensions).
        let name = element(data, flags.next, e).map_err(place)?;
        return Ok((name_of(&name)?, Err(class_name(17).into())));
    }
    let dims_el = element(data, flags.next, e).map_err(place)?;
    if dims_el.kind != MI_INT32 || !dims_el.data.len().is_multiple_of(4) || dims_el.data.len() < 8 {
        return Err(place("its dimensions are missing".into()));
    }
    let name_el = element(data, dims_el.next, e).map_err(place)?;
    let name = name_of(&name_el)?;
    let dims: Vec<i64> = dims_el
        .data
        .chunks_exact(4)
        .map(|c| i64::from(e.u32(c) as i32))
        .collect();
    let dims_text = dims
        .iter()
        .map(i64::to_string)
        .collect::<Vec<_>>()
        .join("x");
    if !(6..=15).contains(&class) {
        return Ok((
            name,
            Err(format!(
                "{}{}; only real, full numeric matrices are read",
                class_name(class),
                if class == 5 {
                    " (save it with full(...))"
                } else {
                    ""
                }
            )),
        ));
    }
    if complex {
        return Ok((
            name,
            Err("complex; only real matrices are read (save real(...) and imag(...) as two variables)".into()),
        ));
    }
    if dims.iter().any(|&d| d < 0) {
        return Ok((name, Err(format!("negative dimensions {dims_text}"))));
    }
    if dims[2..].iter().any(|&d| d != 1) {
        return Ok((
            name,
            Err(format!(
                "a {}-D array ({dims_text}); only 2-D matrices (and vectors) are read",
                dims.len()
            )),
        ));
    }
    let (rows, cols) = (dims[0] as usize, dims[1] as usize);
    let real = match element(data, name_el.next, e) {
        Ok(r) => r,
        Err(m) => return Ok((name, Err(m))),
    };
    let values = match numbers(real.kind, real.data, e) {
        Ok(v) => v,
        Err(m) => return Ok((name, Err(m))),
    };
    let Some(n) = rows.checked_mul(cols).filter(|&n| n == values.len()) else {
        return Ok((
            name,
            Err(format!(
                "dimensions {dims_text} and {} stored entries do not agree",
                values.len()
            )),
        ));
    };
    if n == 0 {
        return Ok((name, Err(format!("empty ({dims_text})"))));
    }
    // Column-major: entry k is at row k % rows, column k / rows.
    if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        return Ok((
            name,
            Err(format!(
                "row {}, column {}: {} is not finite (NaN and infinities are not allowed)",
                k % rows + 1,
                k / rows + 1,
                values[k]
            )),
        ));
    }
    Ok((
        name,
        Ok(Mat::from_fn(rows, cols, |i, j| values[j * rows + i])),
    ))
}

/// Inflates a miCOMPRESSED element: the tag of the element inside first,
/// then exactly the bytes it declares.
fn inflate(data: &[u8], at: usize, e: Endian) -> Result<Vec<u8>, String> {
    let corrupt =
        |m: std::io::Error| format!("the compressed element at byte {at} is corrupt ({m})");
    let mut z = flate2::read::ZlibDecoder::new(data);
    let mut tag = [0u8; 8];
    z.read_exact(&mut tag).map_err(corrupt)?;
    let n = if e.u32(&tag[..4]) >> 16 != 0 {
        0
    } else {
        u64::from(e.u32(&tag[4..]))
    };
    let mut out = tag.to_vec();
    z.take(n).read_to_end(&mut out).map_err(corrupt)?;
    if (out.len() as u64) < 8 + n {
        return Err(format!(
            "the compressed element at byte {at} inflates to {} bytes, its tag declares {}",
            out.len() - 8,
            n
        ));
    }
    Ok(out)
}

/// Parses the bytes of a MAT-file; `path` names it in errors. The variables
/// come in file order, each with its matrix or the reason it is not read.
pub fn parse_mat(bytes: &[u8], path: &str) -> Result<Vec<Variable>, DataError> {
    const HDF5: &[u8] = b"\x89HDF\r\n\x1a\n";
    let v73 = || {
        err(
            path,
            "a MATLAB v7.3 MAT-file (HDF5): these are not read; save it as a level-5 MAT-file with `save(FILE, ..., '-v7')` (MATLAB's default format)",
        )
    };
    if bytes.starts_with(HDF5) || bytes.get(512..520) == Some(HDF5) {
        return Err(v73());
    }
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(116)]).into_owned();
    if head.starts_with("MATLAB 7.3") {
        return Err(v73());
    }
    if !head.starts_with("MATLAB 5.0 MAT-file") {
        return Err(err(
            path,
            "not a MATLAB level-5 MAT-file (it does not begin with `MATLAB 5.0 MAT-file`); save it with `save(FILE, ..., '-v7')`",
        ));
    }
    if bytes.len() < 128 {
        return Err(err(
            path,
            "truncated: the file ends inside its 128-byte header",
        ));
    }
    let e = match &bytes[126..128] {
        b"IM" => Endian::Little,
        b"MI" => Endian::Big,
        other => {
            return Err(err(
                path,
                format!(
                    "the endian indicator (bytes 126-127) is {:?}, neither `IM` nor `MI`",
                    String::from_utf8_lossy(other)
                ),
            ))
        }
    };
    let version = e.u16(&bytes[124..126]);
    if version != 0x0100 {
        return Err(err(
            path,
            format!("MAT-file version {version:#06x} is not read (level 5 is 0x0100)"),
        ));
    }
    // Subsystem data (used by objects), not a variable.
    let subsys = &bytes[116..124];
    let subsys_at = if subsys.iter().all(|&b| b == 0 || b == b' ') {
        None
    } else {
        usize::try_from(e.u64(subsys)).ok()
    };
    let mut out = Vec::new();
    let mut at = 128;
    while at < bytes.len() {
        if bytes[at..].iter().all(|&b| b == 0) && bytes.len() - at < 8 {
            break; // padding at the end
        }
        let el = element(bytes, at, e).map_err(|m| err(path, m))?;
        if Some(at) == subsys_at {
            at = el.next;
            continue;
        }
        let var = match el.kind {
            MI_MATRIX => matrix(el.data, at, e),
            MI_COMPRESSED => inflate(el.data, at, e).and_then(|inner| {
                let inner_el = element(&inner, 0, e)?;
                if inner_el.kind != MI_MATRIX {
                    return Err(format!(
                        "the compressed element at byte {at} holds an element of type {}, not a variable",
                        inner_el.kind
                    ));
                }
                matrix(inner_el.data, at, e)
            }),
            k => Err(format!(
                "the data element at byte {at} has type {k}, not a variable (miMATRIX or miCOMPRESSED)"
            )),
        }
        .map_err(|m| err(path, m))?;
        if !var.0.is_empty() {
            out.push(var);
        }
        at = el.next;
    }
    Ok(out)
}

fn tagged(out: &mut Vec<u8>, kind: u32, data: &[u8]) {
    out.extend_from_slice(&kind.to_le_bytes());
    out.extend_from_slice(&(data.len() as u32).to_le_bytes());
    out.extend_from_slice(data);
    out.resize(out.len().div_ceil(8) * 8, 0);
}

/// A level-5 MAT-file (little-endian, double matrices, compressed or not)
/// holding `vars`: what MATLAB's `save` writes for them. For tests, fixtures
/// and the load-time measurement.
pub fn write_mat(vars: &[(&str, MatRef<'_, f64>)], compress: bool) -> Vec<u8> {
    let mut out = Vec::new();
    let mut text = b"MATLAB 5.0 MAT-file, written by lmi-dsl".to_vec();
    text.resize(116, b' ');
    out.extend_from_slice(&text);
    out.extend_from_slice(&[0; 8]);
    out.extend_from_slice(&0x0100u16.to_le_bytes());
    out.extend_from_slice(b"IM");
    for (name, m) in vars {
        let mut content = Vec::new();
        let mut flags = 6u32.to_le_bytes().to_vec();
        flags.extend_from_slice(&[0; 4]);
        tagged(&mut content, MI_UINT32, &flags);
        let mut dims = (m.nrows() as i32).to_le_bytes().to_vec();
        dims.extend_from_slice(&(m.ncols() as i32).to_le_bytes());
        tagged(&mut content, MI_INT32, &dims);
        tagged(&mut content, MI_INT8, name.as_bytes());
        let mut real = Vec::with_capacity(8 * m.nrows() * m.ncols());
        for j in 0..m.ncols() {
            for i in 0..m.nrows() {
                real.extend_from_slice(&m[(i, j)].to_le_bytes());
            }
        }
        tagged(&mut content, MI_DOUBLE, &real);
        let mut element = Vec::with_capacity(content.len() + 8);
        tagged(&mut element, MI_MATRIX, &content);
        if compress {
            use std::io::Write;
            let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
            // Into memory: cannot fail.
            let packed = match z.write_all(&element) {
                Ok(()) => z.finish().unwrap_or_default(),
                Err(_) => Vec::new(),
            };
            out.extend_from_slice(&MI_COMPRESSED.to_le_bytes());
            out.extend_from_slice(&(packed.len() as u32).to_le_bytes());
            out.extend_from_slice(&packed);
        } else {
            out.extend_from_slice(&element);
        }
    }
    out
}

//! SDPA sparse format (`.dat-s`), in and out.
//!
//! SDPA's primal: `min c'x  s.t.  F(x) = sum_i F_i x_i - F_0 >= 0` with `x in R^m`
//! free, `F_i` block-diagonal. Reading gives a [`Problem`] with one variable
//! `x : mat(m, 1)`, one `PsdGe` constraint `F(x) >= 0` per block of side > 1 (a block
//! of side 1 too), and one `ElemGe` constraint on the diagonal of each diagonal
//! block (negative size). The objective `minimize c'x` is SDPA's primal value.
//!
//! File layout: comment lines start with `"` or `*` (before the data); then `m`;
//! then the number of blocks; then the block sizes (punctuation `, ( ) { }` ignored);
//! then `c` (m numbers); then entries `matno blkno i j value`, upper triangle (an
//! entry below the diagonal is mirrored to the same place; repeated entries add up).
//!
//! Writing goes the other way for any problem whose constraints are LMIs, elementwise
//! inequalities and equalities: `Eq` rows become two diagonal entries (`a'x + c >= 0`
//! and `-(a'x + c) >= 0`), `Maximize f` becomes `min -f` (the file says so in a comment).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::Serialize;

use crate::compile::{compile, CompileError, Cone};
use crate::ir::{AffineMat, ConstraintKind, LinExpr, Objective, Origin, Problem, VarKind};

/// A problem in the SDPA file, with a position for every error.
#[derive(Debug, thiserror::Error)]
pub enum SdpaError {
    #[error("{file}:{line}: {message}")]
    Parse {
        file: String,
        line: usize,
        message: String,
    },
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    #[error("cannot write SDPA: {0}")]
    Unsupported(String),
    #[error(transparent)]
    Compile(#[from] CompileError),
}

/// The SDPA data as read, before conversion.
#[derive(Clone, Debug, Serialize)]
pub struct SdpaData {
    pub m: usize,
    /// Block sizes as in the file (negative: diagonal block).
    pub block_sizes: Vec<i64>,
    pub c: Vec<f64>,
    /// Entries `(matno, block (0-based), i, j (0-based, i <= j), value, line)`.
    pub entries: Vec<(usize, usize, usize, usize, f64, usize)>,
}

impl SdpaData {
    /// Rows of the compiled problem's cones: `n (n + 1) / 2` per PSD block
    /// of side `n`, `n` per diagonal block (compiling is linear in it).
    pub fn cone_rows(&self) -> u64 {
        self.block_sizes
            .iter()
            .map(|&s| {
                let n = s.unsigned_abs();
                if s > 0 {
                    n * (n + 1) / 2
                } else {
                    n
                }
            })
            .sum()
    }
}

struct Tokens<'a> {
    file: &'a str,
    toks: Vec<(usize, String)>,
    pos: usize,
    last_line: usize,
}

impl Tokens<'_> {
    fn err(&self, line: usize, message: impl Into<String>) -> SdpaError {
        SdpaError::Parse {
            file: self.file.to_string(),
            line,
            message: message.into(),
        }
    }

    fn next(&mut self, what: &str) -> Result<(usize, String), SdpaError> {
        match self.toks.get(self.pos) {
            Some(t) => {
                self.pos += 1;
                Ok(t.clone())
            }
            None => Err(self.err(
                self.last_line,
                format!("unexpected end of file, expected {what}"),
            )),
        }
    }

    fn int(&mut self, what: &str) -> Result<(usize, i64), SdpaError> {
        let (line, t) = self.next(what)?;
        let v = parse_number(&t)
            .filter(|v| v.fract() == 0.0 && v.abs() < 1e15)
            .ok_or_else(|| self.err(line, format!("expected {what} (an integer), found `{t}`")))?;
        Ok((line, v as i64))
    }

    fn float(&mut self, what: &str) -> Result<(usize, f64), SdpaError> {
        let (line, t) = self.next(what)?;
        let v = parse_number(&t)
            .filter(|v| v.is_finite())
            .ok_or_else(|| self.err(line, format!("expected {what} (a number), found `{t}`")))?;
        Ok((line, v))
    }
}

/// Parses a number, accepting Fortran `D` exponents.
fn parse_number(t: &str) -> Option<f64> {
    t.parse::<f64>()
        .ok()
        .or_else(|| t.replace(['D', 'd'], "e").parse::<f64>().ok())
}

/// Largest block side accepted (diagonal blocks included).
pub const MAX_BLOCK_SIDE: u64 = 10_000_000;
/// Largest total of `n (n + 1) / 2` over the semidefinite blocks (rows of the
/// compiled cones) accepted.
pub const MAX_PSD_ROWS: u64 = 50_000_000;

/// Parses SDPA sparse text; `file` names the source in errors.
pub fn parse(text: &str, file: &str) -> Result<SdpaData, SdpaError> {
    let mut toks = Vec::new();
    let mut in_header = true;
    let mut last_line = 1;
    for (ln, raw) in text.lines().enumerate() {
        let line = ln + 1;
        last_line = line;
        let trimmed = raw.trim_start();
        if in_header && (trimmed.starts_with('"') || trimmed.starts_with('*')) {
            continue;
        }
        if !trimmed.is_empty() {
            in_header = false;
        }
        // Some writers append `= mDIM` style annotations; strip from a `"` or `=` on.
        let body = raw.split(['"', '=']).next().unwrap_or("");
        let cleaned: String = body
            .chars()
            .map(|ch| if ",(){}".contains(ch) { ' ' } else { ch })
            .collect();
        for t in cleaned.split_whitespace() {
            toks.push((line, t.to_string()));
        }
    }
    let mut tk = Tokens {
        file,
        toks,
        pos: 0,
        last_line,
    };
    let (line, m) = tk.int("the number of constraint matrices m")?;
    if m < 0 {
        return Err(tk.err(line, format!("m must be >= 0, found {m}")));
    }
    let (line, nb) = tk.int("the number of blocks")?;
    if nb < 1 {
        return Err(tk.err(
            line,
            format!("the number of blocks must be >= 1, found {nb}"),
        ));
    }
    // Each block size and each c[i] is a token of the file: more than the
    // tokens left cannot be read (and must not be allocated).
    let left = tk.toks.len() - tk.pos;
    if nb as usize > left {
        return Err(tk.err(
            line,
            format!("{nb} blocks declared but only {left} numbers follow"),
        ));
    }
    let mut block_sizes = Vec::with_capacity(nb as usize);
    let mut psd_rows: u64 = 0;
    for k in 0..nb {
        let (line, s) = tk.int(&format!("the size of block {}", k + 1))?;
        if s == 0 {
            return Err(tk.err(line, format!("block {} has size 0", k + 1)));
        }
        let side = s.unsigned_abs();
        if side > MAX_BLOCK_SIDE {
            return Err(tk.err(
                line,
                format!(
                    "block {} has size {s}; at most {MAX_BLOCK_SIDE} is supported",
                    k + 1
                ),
            ));
        }
        if s > 0 {
            psd_rows += side * (side + 1) / 2;
            if psd_rows > MAX_PSD_ROWS {
                return Err(tk.err(
                    line,
                    format!(
                        "the semidefinite blocks up to block {} have more than {MAX_PSD_ROWS} entries in their upper triangles",
                        k + 1
                    ),
                ));
            }
        }
        block_sizes.push(s);
    }
    let m = m as usize;
    let left = tk.toks.len() - tk.pos;
    if m > left {
        return Err(tk.err(
            line,
            format!("m = {m} but only {left} numbers follow the block sizes (c has m entries)"),
        ));
    }
    let mut c = Vec::with_capacity(m);
    for i in 0..m {
        c.push(tk.float(&format!("c[{}]", i + 1))?.1);
    }
    let mut entries = Vec::new();
    while tk.pos < tk.toks.len() {
        let (line, matno) = tk.int("a matrix number")?;
        let (_, blk) = tk.int("a block number")?;
        let (_, i) = tk.int("a row index")?;
        let (_, j) = tk.int("a column index")?;
        let (vline, v) = tk.float("an entry value")?;
        if vline != line {
            return Err(tk.err(line, "an entry `matno block i j value` must be on one line"));
        }
        if matno < 0 || matno as usize > m {
            return Err(tk.err(line, format!("matrix number {matno} outside 0..={m}")));
        }
        if blk < 1 || blk > nb {
            return Err(tk.err(line, format!("block number {blk} outside 1..={nb}")));
        }
        let size = block_sizes[(blk - 1) as usize];
        let side = size.unsigned_abs() as i64;
        if i < 1 || i > side || j < 1 || j > side {
            return Err(tk.err(
                line,
                format!("entry ({i}, {j}) outside block {blk} of size {side}"),
            ));
        }
        if size < 0 && i != j {
            return Err(tk.err(
                line,
                format!("off-diagonal entry ({i}, {j}) in diagonal block {blk}"),
            ));
        }
        let (i, j) = ((i.min(j) - 1) as usize, (i.max(j) - 1) as usize);
        entries.push((matno as usize, (blk - 1) as usize, i, j, v, line));
    }
    Ok(SdpaData {
        m,
        block_sizes,
        c,
        entries,
    })
}

/// Converts parsed SDPA data to a problem (see the module doc).
pub fn to_problem(d: &SdpaData, file: &str) -> Problem {
    let mut p = Problem::new();
    let x = p.add_variable(
        "x",
        VarKind::Mat(d.m, 1),
        Origin::text(format!("{file}: x")),
    );
    let offset = p.variable(x).offset;
    // Per block: (i, j) -> affine form of F(x)_ij = sum_k F_k(i,j) x_k - F_0(i,j)
    let mut blocks: Vec<BTreeMap<(usize, usize), LinExpr>> =
        vec![BTreeMap::new(); d.block_sizes.len()];
    for &(matno, blk, i, j, v, _) in &d.entries {
        let e = blocks[blk].entry((i, j)).or_default();
        if matno == 0 {
            e.constant -= v;
        } else {
            e.add_term(offset + matno - 1, v);
        }
    }
    for (k, (&size, entries)) in d.block_sizes.iter().zip(blocks).enumerate() {
        let side = size.unsigned_abs() as usize;
        let origin = Origin::text(format!(
            "{file}: block {} ({}{})",
            k + 1,
            if size < 0 { "diagonal " } else { "" },
            side
        ));
        if size < 0 {
            let mut diag = AffineMat::zeros(side, 1);
            for ((i, _), e) in entries {
                diag.set(i, 0, e);
            }
            p.add_constraint(ConstraintKind::ElemGe, diag, 0.0, origin);
        } else {
            let mut f = AffineMat::zeros(side, side);
            for ((i, j), e) in entries {
                if i != j {
                    f.set(j, i, e.clone());
                }
                f.set(i, j, e);
            }
            p.add_constraint(ConstraintKind::PsdGe, f, 0.0, origin);
        }
    }
    let mut obj = LinExpr::default();
    for (k, &ck) in d.c.iter().enumerate() {
        obj.add_term(offset + k, ck);
    }
    p.objective = Objective::Minimize(obj, Origin::text(format!("{file}: minimize c'x")));
    p
}

/// Reads an SDPA sparse file into a problem.
pub fn read_file(path: &std::path::Path) -> Result<Problem, SdpaError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| SdpaError::Io {
        file: name.clone(),
        message: e.to_string(),
    })?;
    let d = parse(&text, &name)?;
    Ok(to_problem(&d, &name))
}

/// Writes `problem` in SDPA sparse format. The SDPA variables are the problem's
/// scalar unknowns, in order. Constant terms of the objective cannot be expressed
/// and are stated in a comment, as is a sign flip for `maximize`.
pub fn write(problem: &Problem) -> Result<String, SdpaError> {
    let conic = compile(problem)?;
    if !conic.tail_cones.is_empty() {
        return Err(SdpaError::Unsupported(
            "second-order and exponential cones (normfro, log, logdet) have no SDPA form; write CBF (`--cbf OUT`)".into(),
        ));
    }
    // F(x) = sum_k F_k x_k - F_0 >= 0 is s = b - A x in K with F_k = -A_k, F_0 = -b.
    // Blocks: one per PSD cone; all zero / nonneg rows gathered into one diagonal block,
    // zero rows as the pair  s >= 0, -s >= 0.
    let mut out = String::new();
    let _ = writeln!(
        out,
        "\"written by lmi-dsl: min c'x s.t. sum F_i x_i - F_0 >= 0"
    );
    match &problem.objective {
        Objective::Feasibility => {
            let _ = writeln!(out, "\"feasibility problem: c = 0");
        }
        Objective::Minimize(e, _) if e.constant != 0.0 => {
            let _ = writeln!(out, "\"objective constant {:e} not included", e.constant);
        }
        Objective::Maximize(e, _) => {
            let _ = writeln!(
                out,
                "\"maximize f written as minimize -f; objective constant {:e} not included",
                e.constant
            );
        }
        _ => {}
    }
    // Group the rows of A by row.
    let mut by_row: Vec<Vec<(usize, f64)>> = vec![Vec::new(); conic.m];
    for &(r, c, v) in &conic.a_triplets {
        by_row[r].push((c, v));
    }
    // Map rows to (block, i, j, factor) entries.
    struct Target {
        block: usize,
        i: usize,
        j: usize,
        factor: f64,
    }
    let mut targets: Vec<Vec<Target>> = (0..conic.m).map(|_| Vec::new()).collect();
    let mut sizes: Vec<i64> = Vec::new();
    let mut diag_rows = 0usize;
    let has_diag = conic
        .cones
        .iter()
        .any(|c| !matches!(c, Cone::PsdTriangle(_)));
    let diag_block = if has_diag {
        sizes.push(0);
        Some(0)
    } else {
        None
    };
    for blk in &conic.layout.blocks {
        match blk.cone {
            Cone::PsdTriangle(n) => {
                let bno = sizes.len();
                sizes.push(n as i64);
                let mut r = blk.first_row;
                for j in 0..n {
                    for i in 0..=j {
                        let factor = if i == j {
                            1.0
                        } else {
                            std::f64::consts::FRAC_1_SQRT_2
                        };
                        targets[r].push(Target {
                            block: bno,
                            i,
                            j,
                            factor,
                        });
                        r += 1;
                    }
                }
            }
            Cone::Nonneg(d) | Cone::Zero(d) => {
                let zero = matches!(blk.cone, Cone::Zero(_));
                let bno = diag_block.unwrap_or(0);
                for row_targets in &mut targets[blk.first_row..blk.first_row + d] {
                    row_targets.push(Target {
                        block: bno,
                        i: diag_rows,
                        j: diag_rows,
                        factor: 1.0,
                    });
                    diag_rows += 1;
                    if zero {
                        row_targets.push(Target {
                            block: bno,
                            i: diag_rows,
                            j: diag_rows,
                            factor: -1.0,
                        });
                        diag_rows += 1;
                    }
                }
            }
        }
    }
    if let Some(b) = diag_block {
        if diag_rows == 0 {
            return Err(SdpaError::Unsupported("empty diagonal block".into()));
        }
        sizes[b] = -(diag_rows as i64);
    }
    if sizes.is_empty() {
        return Err(SdpaError::Unsupported(
            "the problem has no constraints".into(),
        ));
    }
    let _ = writeln!(out, "{}", conic.n);
    let _ = writeln!(out, "{}", sizes.len());
    let _ = writeln!(
        out,
        "{}",
        sizes
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    );
    let _ = writeln!(
        out,
        "{}",
        conic
            .q
            .iter()
            .map(|v| format!("{v:.17e}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    // Entries per matrix: F_0 = -b, F_k = -A(:, k).
    let mut lines: BTreeMap<(usize, usize, usize, usize), f64> = BTreeMap::new();
    for r in 0..conic.m {
        for t in &targets[r] {
            if conic.b[r] != 0.0 {
                *lines.entry((0, t.block, t.i, t.j)).or_default() += -conic.b[r] * t.factor;
            }
            for &(c, v) in &by_row[r] {
                *lines.entry((c + 1, t.block, t.i, t.j)).or_default() += -v * t.factor;
            }
        }
    }
    for ((mat, blk, i, j), v) in lines {
        if v != 0.0 {
            let _ = writeln!(out, "{} {} {} {} {:.17e}", mat, blk + 1, i + 1, j + 1, v);
        }
    }
    Ok(out)
}

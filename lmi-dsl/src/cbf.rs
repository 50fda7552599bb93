//! The Conic Benchmark Format (CBF, version 3; MOSEK's and CBLIB's `.cbf`),
//! written from the compiled problem ([`crate::compile`]), so it carries
//! every cone the solver gets: zero, nonnegative, semidefinite, second-order
//! and exponential.
//!
//! The compiled problem is `min q'x` (`sign q'x + c0` in the user's sense)
//! subject to `s = b - A x` in `K`. In CBF:
//! ```text
//! OBJSENSE MIN or MAX      the user's sense: MAX with c = -q for `maximize`
//! OBJACOORD / OBJBCOORD    c and the objective's constant (exact)
//! VAR n 1 / F n            the problem's scalar unknowns, free, in order
//! CON m k                  g = -A x + b for the scalar cones, in order:
//!                          L= (zero), L+ (nonnegative), Q (second-order,
//!                          `g_1 >= ||g_2..||`), EXP
//! PSDCON / HCOORD / DCOORD G = sum_k x_k H_k + D >= 0 for each
//!                          semidefinite block (lower triangles, 0-based)
//! ```
//! Clarabel's exponential cone `(x, y, z)`, `z >= y exp(x / y)`, is CBF's
//! `EXP` with its coordinates reversed: `(z, y, x)`, the bound first. A
//! semidefinite block's rows are `svec` (upper triangle by columns,
//! off-diagonal entries times sqrt 2): entry `(i, j)` of `G` is the row
//! divided by sqrt 2 off the diagonal.

use std::fmt::Write as _;

use crate::compile::{compile, svec::svec_index, CompileError, Cone};
use crate::ir::{ConeKind, Problem};

/// Why a problem cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum CbfError {
    #[error(transparent)]
    Compile(#[from] CompileError),
}

/// The CBF text of `problem` (see the module doc).
pub fn write(problem: &Problem) -> Result<String, CbfError> {
    let conic = compile(problem)?;
    let mut out = String::new();
    let _ = writeln!(out, "# written by lmi-dsl: the compiled conic problem");
    let _ = writeln!(out, "VER\n3\n");
    let max = conic.has_objective && conic.objective_sign < 0.0;
    let _ = writeln!(out, "OBJSENSE\n{}\n", if max { "MAX" } else { "MIN" });
    let _ = writeln!(out, "VAR\n{} 1\nF {}\n", conic.n, conic.n);

    // Rows of A by row.
    let mut by_row: Vec<Vec<(usize, f64)>> = vec![Vec::new(); conic.m];
    for &(r, c, v) in &conic.a_triplets {
        by_row[r].push((c, v));
    }
    // Scalar constraints: (cone name, rows in CBF order).
    let mut groups: Vec<(String, Vec<usize>)> = Vec::new();
    let mut push = |name: &str, rows: Vec<usize>, merge: bool| {
        if rows.is_empty() {
            return;
        }
        if merge {
            if let Some((last, r)) = groups.last_mut() {
                if last == name {
                    r.extend(rows);
                    return;
                }
            }
        }
        groups.push((name.to_string(), rows));
    };
    let mut psd: Vec<(usize, usize)> = Vec::new(); // (first row, side)
    for blk in &conic.layout.blocks {
        let rows = blk.first_row..blk.first_row + blk.cone.dim();
        match blk.cone {
            Cone::Zero(_) => push("L=", rows.collect(), true),
            Cone::Nonneg(_) => push("L+", rows.collect(), true),
            Cone::PsdTriangle(n) => psd.push((blk.first_row, n)),
        }
    }
    for t in &conic.tail_cones {
        let rows: Vec<usize> = (t.first_row..t.first_row + t.dim).collect();
        match t.kind {
            ConeKind::SecondOrder => push("Q", rows, false),
            ConeKind::Exp => push("EXP", rows.into_iter().rev().collect(), false),
        }
    }
    let order: Vec<usize> = groups.iter().flat_map(|(_, r)| r.iter().copied()).collect();
    if !order.is_empty() {
        let _ = writeln!(out, "CON\n{} {}", order.len(), groups.len());
        for (name, rows) in &groups {
            let _ = writeln!(out, "{name} {}", rows.len());
        }
        let _ = writeln!(out);
    }
    if !psd.is_empty() {
        let _ = writeln!(out, "PSDCON\n{}", psd.len());
        for (_, n) in &psd {
            let _ = writeln!(out, "{n}");
        }
        let _ = writeln!(out);
    }
    // Objective: the user's c (MAX) or q (MIN), and the constant.
    let c: Vec<(usize, f64)> = conic
        .q
        .iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(k, v)| (k, if max { -v } else { *v }))
        .collect();
    if !c.is_empty() {
        let _ = writeln!(out, "OBJACOORD\n{}", c.len());
        for (k, v) in c {
            let _ = writeln!(out, "{k} {v:.17e}");
        }
        let _ = writeln!(out);
    }
    if conic.objective_constant != 0.0 {
        let _ = writeln!(out, "OBJBCOORD\n{:.17e}\n", conic.objective_constant);
    }
    // g = -A x + b.
    let mut a_lines = Vec::new();
    let mut b_lines = Vec::new();
    for (i, &r) in order.iter().enumerate() {
        for &(k, v) in &by_row[r] {
            if v != 0.0 {
                a_lines.push(format!("{i} {k} {:.17e}", -v));
            }
        }
        if conic.b[r] != 0.0 {
            b_lines.push(format!("{i} {:.17e}", conic.b[r]));
        }
    }
    for (name, lines) in [("ACOORD", a_lines), ("BCOORD", b_lines)] {
        if !lines.is_empty() {
            let _ = writeln!(out, "{name}\n{}", lines.len());
            for l in lines {
                let _ = writeln!(out, "{l}");
            }
            let _ = writeln!(out);
        }
    }
    // G = sum_k x_k H_k + D: entry (i, j), i >= j, of the block is the svec
    // row of (j, i) (times 1/sqrt 2 off the diagonal).
    let mut h_lines = Vec::new();
    let mut d_lines = Vec::new();
    for (p, &(first, n)) in psd.iter().enumerate() {
        for j in 0..n {
            for i in j..n {
                let r = first + svec_index(j, i);
                let f = if i == j {
                    1.0
                } else {
                    std::f64::consts::FRAC_1_SQRT_2
                };
                for &(k, v) in &by_row[r] {
                    if v != 0.0 {
                        h_lines.push(format!("{p} {k} {i} {j} {:.17e}", -v * f));
                    }
                }
                if conic.b[r] != 0.0 {
                    d_lines.push(format!("{p} {i} {j} {:.17e}", conic.b[r] * f));
                }
            }
        }
    }
    for (name, lines) in [("HCOORD", h_lines), ("DCOORD", d_lines)] {
        if !lines.is_empty() {
            let _ = writeln!(out, "{name}\n{}", lines.len());
            for l in lines {
                let _ = writeln!(out, "{l}");
            }
            let _ = writeln!(out);
        }
    }
    Ok(out)
}

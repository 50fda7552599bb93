//! `lmi-dsl`: linear matrix inequalities as text, compiled to Clarabel, solved,
//! and checked a posteriori.
//!
//! ```text
//! &str --parse--> ast --passes--> ast --elaborate--> ir::Problem --compile--> compile::ConicProblem
//!      --solve--> solve::SolveResult --check--> check::CheckReport
//! SDPA .dat-s --sdpa::read--> ir::Problem        ir::Problem --sdpa::write--> .dat-s
//! ```
//!
//! Front end: [`diagnostics`] (spans, rendering), [`syntax`] (parser,
//! printer), [`passes`] (AST rewrites), [`elab`] (names, shapes, symmetry;
//! binding data into the IR), together in [`front::front_text`].
//! Applications call [`program::Program`] ([`bisect::run`] for a
//! `... by bisection in [lo, hi]` objective); the `lmi` binary calls
//! [`cli_frontend`], which prints.
//!
//! Back end (IR onwards):
//! - [`ir`]: variables own ranges of scalar unknowns; constraints are affine
//!   matrices `M(x) = M0 + sum x_k M_k` with a kind (`==`, semidefinite `<=`/`>=`
//!   with a margin, elementwise) and the user's text.
//! - [`compile`]: `min q'x s.t. A x + s = b, s in K` with clarabel's zero,
//!   nonnegative and PSD-triangle cones (`svec`: upper triangle by columns,
//!   off-diagonals times sqrt 2), sparse triplets, and a layout map back.
//! - [`solve`]: clarabel run, status mapped to [`solve::SolveStatus`].
//! - [`check`]: the user's constraints re-evaluated with faer eigenvalues, dual
//!   feasibility and gap recomputed, infeasibility certificates checked.
//! - [`pipeline::solve_checked`]: compile -> solve -> check, retrying with other
//!   settings when the check fails; [`report`]: summary, JSON and exit codes.
//! - [`sdpa`], [`sdplib`]: SDPA sparse files in and out, SDPLIB conformance table.

// No unwrap/expect on paths that depend on user input (tests may use them).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

// The modules in pipeline order: each uses only the ones above it
// (`tests/tidy_layers.rs` checks this).

// Source positions and diagnostics; the surface syntax.
pub mod diagnostics;

pub mod syntax;

// Rewrites of the AST (strict margins, Schur, robust elimination, reduction).
pub mod passes;

// The IR and the elaboration of an AST into it.
pub mod ir;

pub mod elab;

// Data files.
pub mod data;

// Compile, solve, check, retry.
pub mod compile;

pub mod solve;

pub mod check;

pub mod scaling;

// Rigorous floating-point bounds of the returned point, the optimal value
// and infeasibility certificates.
pub mod verify;

pub mod pipeline;

pub mod report;

/// Self-contained HTML pages (`lmi solve --html`, der's `report.html`).
pub mod html;

// SDPA files and the SDPLIB table.
pub mod sdpa;

/// The Conic Benchmark Format writer (`lmi export --cbf`).
pub mod cbf;

pub mod sdplib;

// The front end, the bound-uncertainty check, the library entry point, the CLI.
pub mod front;

pub mod bound_check;

pub mod program;

// Quasi-convex objectives: a bisection of feasibility solves.
pub mod bisect;

pub mod cli_frontend;

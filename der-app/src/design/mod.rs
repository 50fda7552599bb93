//! The design of the feedback gain K from data with program (20).
//!
//! ```text
//! DesignData (X1, X0, U0 around (xe, ue))
//!   --scale (SI or per unit)--> data matrices --lmi_dsl::Program::solve--> K, check
//!   --remainder test (data only)--> verdict on the bound R R' <= DR DR'
//!   --(simulation) analytic A, B--> eig(A + B K), true lambda_max(R R')
//! ```
//! The spec is `specs/der_program20.lmi` (built in; a variant or the user's
//! own file can be given). K is reported as *certified stabilising* only when
//! the LMI solution passed the a-posteriori check AND the data do not
//! falsify the assumed bound on the remainder: Theorem 1's guarantee rests on
//! R R' <= DR DR', and a "certified" K whose bound the data contradict
//! certifies nothing about the plant.
//!
//! Units. In SI the data rows are A/s, A/s, rad/s (X1), A, A, rad (X0) and
//! V, rad/s (U0); DR is then in the units of X1. With `per_unit`, states are
//! divided by the bases (I_base, I_base, 1 rad), inputs by (V_base, omega_base),
//! time stays in seconds, and DR is in per unit per second; K is mapped back
//! to SI: K_SI = D_u K_pu D_x^-1.

pub mod certify;
pub mod integral;
pub mod prior_bound;
pub mod remainder;

use crate::data::experiment::DesignData;
use crate::data::Matrix;
use crate::design::remainder::{remainder_test, true_remainder, RemainderTest, Verdict};
use crate::num::closed_loop_eigenvalues;
use crate::sim::Gain;
use faer::{c64, Mat};
use lmi_dsl::program::{Program, ProgramError, SolveOptions};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Program (20) as the robust requirement (the passes derive the block form).
pub const PROGRAM20: &str = include_str!("../../../specs/der_program20.lmi");
/// Program (20) with a decay rate `alpha`.
pub const PROGRAM20_DECAY: &str = include_str!("../../../specs/der_program20_decay.lmi");
/// Program (20) with a decay rate `alpha` and a gain limit `kmax`.
pub const PROGRAM20_LIMITED: &str = include_str!("../../../specs/der_program20_limited.lmi");

/// Which program to solve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum ProgramChoice {
    /// The paper's feasibility form.
    Paper,
    /// With decay rate alpha (1/s): Re eig(A + BK) < -alpha.
    Decay { alpha: f64 },
    /// With decay rate alpha and ||K|| <= kmax (in the units of the design).
    Limited { alpha: f64, kmax: f64 },
    /// A user's spec file: it must declare data X1, X0, U0 and output K.
    File(PathBuf),
}

impl std::fmt::Display for ProgramChoice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ProgramChoice::Paper => {
                f.write_str("the paper's program (no decay rate, no gain limit)")
            }
            ProgramChoice::Decay { alpha } => write!(f, "decay rate alpha = {alpha} 1/s"),
            ProgramChoice::Limited { alpha, kmax } => {
                write!(
                    f,
                    "decay rate alpha = {alpha} 1/s and gain limit ||K|| <= {kmax}"
                )
            }
            ProgramChoice::File(p) => write!(f, "the spec file {}", p.display()),
        }
    }
}

/// Per-unit bases (documented defaults: S_base = 10 kVA, V_base = v_g).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Bases {
    /// Current base (A): S_base / (1.5 V_base).
    pub current: f64,
    /// Voltage base (V).
    pub voltage: f64,
    /// Frequency base (rad/s).
    pub frequency: f64,
}

impl Bases {
    /// S_base = 10 kVA, V_base = v_g, omega_base = omega_g.
    pub fn for_plant(p: &crate::params::PlantParams) -> Bases {
        let s_base = 10e3;
        Bases {
            current: s_base / (1.5 * p.vg),
            voltage: p.vg,
            frequency: p.omega_g,
        }
    }
    fn state(&self) -> [f64; 3] {
        [self.current, self.current, 1.0]
    }
    fn input(&self) -> [f64; 2] {
        [self.voltage, self.frequency]
    }
}

/// Settings of a design.
#[derive(Clone, Debug, Serialize)]
pub struct DesignOptions {
    pub program: ProgramChoice,
    /// Omega = omega I in (20).
    pub omega: f64,
    /// DR = dr * E * DD (E = [1 0; 0 1; 0 0], DD = I), in the design's units.
    pub dr: f64,
    /// Design in per unit instead of SI.
    pub per_unit: Option<Bases>,
    /// DD = diag(dd) of the structured bound DR = dr * E * DD, in SI (the
    /// units of X1); `None` keeps the spec's DD = I. A bound derived from the
    /// priors ([`crate::design::prior_bound`]) is passed here with dr = 1.
    pub dd: Option<[f64; 2]>,
    /// Integral action: design [K K_i] on the state augmented with the
    /// integrals of the current errors ([`integral`]).
    pub integral: bool,
}

impl Default for DesignOptions {
    fn default() -> Self {
        DesignOptions {
            program: ProgramChoice::Paper,
            omega: 1e-3,
            dr: 1.0,
            per_unit: None,
            dd: None,
            integral: false,
        }
    }
}

/// Why a design produced no gain.
#[derive(Debug, thiserror::Error)]
pub enum DesignError {
    #[error("cannot read the spec {path}: {source}")]
    SpecFile {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Program(#[from] ProgramError),
    #[error("the design data: {0}")]
    Data(String),
    /// The remainder test could not run on the data.
    #[error("the design data: {0}")]
    Remainder(#[from] crate::design::remainder::RemainderError),
}

/// Wall times, seconds.
#[derive(Clone, Debug, Serialize)]
pub struct DesignTimings {
    /// Parse, passes, elaboration.
    pub front: f64,
    pub bind: f64,
    pub compile: f64,
    pub solve: f64,
    pub check: f64,
    pub total: f64,
}

/// What a design found. Its serialisation is the JSON of `der design
/// --json` (with [`to_json`]'s equilibrium and verdict).
#[derive(Clone, Debug, Serialize)]
pub struct DesignOutcome {
    /// Solver status, as lmi-dsl reports it.
    pub status: String,
    /// The LMI solution passed the a-posteriori check.
    pub lmi_certified: bool,
    /// lmi_certified and the remainder bound is not falsified by the data.
    /// Not a certificate by itself: whether the bound is derived or only
    /// assumed is [`certify`]'s to say (its [`certify::Level`]).
    pub not_falsified: bool,
    /// The LMI solution is *verified* by lmi-dsl's rigorous floating-point
    /// bounds (above certified; for the parsed binary64 data), and, when it
    /// is not, the first reason; when it is, at the exact solution of the
    /// equalities near the returned point, what was proved there.
    pub lmi_verified: bool,
    pub verify_note: Option<String>,
    /// Failed checks (empty when lmi_certified).
    pub check_failures: Vec<String>,
    /// K in SI units (rows: v_s, omega_s; columns: i_od, i_oq, delta), when solved.
    #[serde(rename = "K")]
    pub k: Option<Gain>,
    /// K_i in SI (rows: v_s, omega_s; columns: the integrals of the i_od,
    /// i_oq errors), for an integral design: u = ue + K x~ + K_i z.
    #[serde(rename = "K_i")]
    pub k_i: Option<integral::IntegralGain>,
    /// The lambda multiplier and lambda_min(P), when solved (printed, not
    /// in the JSON).
    #[serde(skip)]
    pub lambda: Option<f64>,
    #[serde(skip)]
    pub p_min_eigenvalue: Option<f64>,
    /// The data-only test of the assumed bound, in the design's units.
    pub remainder: RemainderTest,
    /// eig(A + B K) for the analytic A, B (known in simulation; nominal
    /// parameters for user data). In JSON (with the augmented ones) as
    /// `closed_loop_eigenvalues`, see [`to_json`].
    #[serde(skip)]
    pub closed_loop_eigenvalues: Option<[c64; 3]>,
    /// eig(A_a + B_a [K K_i]) of the augmented analytic linearisation, for
    /// an integral design (then `closed_loop_eigenvalues` is None).
    #[serde(skip)]
    pub augmented_eigenvalues: Option<Vec<faer::c64>>,
    /// The units of the design ("SI" or "per unit").
    pub units: String,
    /// The data reductions lmi-dsl applied (`Y : T rows -> Z_Y : r rows`);
    /// empty when it solved the full form.
    pub reductions: Vec<String>,
    pub timings: DesignTimings,
}

impl DesignOutcome {
    /// Whether A + B K is Hurwitz for the analytic A, B.
    pub fn model_stable(&self) -> Option<bool> {
        if let Some(ev) = &self.augmented_eigenvalues {
            return Some(ev.iter().all(|e| e.re < 0.0));
        }
        self.closed_loop_eigenvalues
            .map(|e| e.iter().all(|z| z.re < 0.0))
    }

    /// One line: what to believe about this K.
    pub fn verdict(&self) -> String {
        match (self.lmi_certified, self.remainder.verdict) {
            (true, Verdict::Consistent) if self.remainder.true_remainder_outside() => format!(
                "NOT certified: the LMI check passed and the data do not falsify the remainder \
                 bound, but in this simulation the true remainder is outside it \
                 (lambda_min(DR DR' - R R') = {:.3e}): the data cannot see it, and Theorem 1's \
                 assumption is false here",
                self.remainder.true_bound_margin.unwrap_or(f64::NAN)
            ),
            (true, Verdict::Consistent) => {
                "conditional: the LMI check passed and the data do not falsify the remainder bound \
                 R R' <= DR DR'; the guarantee holds if that bound does (design::certify says \
                 whether it is derived or only assumed)"
                    .into()
            }
            (true, Verdict::FalsifiedByTheData) => format!(
                "falsified: the LMI check passed, but the data falsify the bound R R' <= DR DR' \
                 (lambda_min(DR DR' - X1 Pi X1') = {:.3e} < -{:.1e}; lambda_max of the lower bound \
                 {:.3e}, of DR DR' {:.3e}; smallest scaling of DR the data allow: {}); \
                 Theorem 1 guarantees nothing here",
                self.remainder.margin,
                self.remainder.tolerance,
                self.remainder.lower_bound,
                self.remainder.assumed,
                self.remainder.smallest_scaling
            ),
            (false, _) if self.check_failures.is_empty() => {
                format!("NOT certified: {}", self.status)
            }
            (false, _) => format!(
                "NOT certified: {} ({})",
                self.status,
                self.check_failures.join("; ")
            ),
        }
    }
}

/// A data matrix in the design's units (row i divided by `row_scale[i]`), as
/// faer's matrix: the one copy that both the program and the remainder test
/// read.
fn to_mat(m: &Matrix, row_scale: &[f64]) -> Mat<f64> {
    Mat::from_fn(m.rows, m.cols, |i, j| m.get(i, j) / row_scale[i])
}

/// Designs K from the data (see the module doc).
pub fn design(data: &DesignData, options: &DesignOptions) -> Result<DesignOutcome, DesignError> {
    let t0 = std::time::Instant::now();
    let (n, m) = (data.x0.rows, data.u0.rows);
    if n != 3 || m != 2 || data.x1.rows != 3 {
        return Err(DesignError::Data(format!(
            "expected 3 states and 2 inputs, found X0 {}x{}, U0 {}x{}",
            data.x0.rows, data.x0.cols, data.u0.rows, data.u0.cols
        )));
    }
    let (sx, su) = match options.per_unit {
        Some(b) => (b.state().to_vec(), b.input().to_vec()),
        None => (vec![1.0; 3], vec![1.0; 2]),
    };
    let (text, name, mut params) = match &options.program {
        ProgramChoice::Paper => (
            PROGRAM20.to_string(),
            "specs/der_program20.lmi".to_string(),
            BTreeMap::new(),
        ),
        ProgramChoice::Decay { alpha } => (
            PROGRAM20_DECAY.to_string(),
            "specs/der_program20_decay.lmi".to_string(),
            BTreeMap::from([("alpha".to_string(), *alpha)]),
        ),
        ProgramChoice::Limited { alpha, kmax } => (
            PROGRAM20_LIMITED.to_string(),
            "specs/der_program20_limited.lmi".to_string(),
            BTreeMap::from([("alpha".to_string(), *alpha), ("kmax".to_string(), *kmax)]),
        ),
        ProgramChoice::File(p) => (
            crate::files::read_input(p).map_err(|source| DesignError::SpecFile {
                path: p.clone(),
                source,
            })?,
            p.display().to_string(),
            BTreeMap::new(),
        ),
    };
    let builtin = !matches!(options.program, ProgramChoice::File(_));
    if builtin {
        params.insert("omega".into(), options.omega);
        params.insert("dr".into(), options.dr);
    }
    let program = Program::from_text(&name, &text, SolveOptions::default().eps)?;
    let (x1, x0, u0) = (
        to_mat(&data.x1, &sx),
        to_mat(&data.x0, &sx),
        to_mat(&data.u0, &su),
    );
    let (x1m, x0m) = if options.integral {
        integral::augment(&x1, &x0)
    } else {
        (x1.clone(), x0.clone())
    };
    let n_design = x0m.nrows();
    let bound = BTreeMap::from([
        ("X1".to_string(), x1m),
        ("X0".to_string(), x0m),
        ("U0".to_string(), u0.clone()),
    ]);
    // DD in the design's units (E picks the current rows 1 and 2 of X1).
    let dd_design = options.dd.map(|dd| [dd[0] / sx[0], dd[1] / sx[1]]);
    if let (true, Some(dd)) = (builtin, dd_design) {
        params.insert("dd1".into(), dd[0]);
        params.insert("dd2".into(), dd[1]);
    }
    let solved = program.solve(bound, params, &SolveOptions::default())?;
    let k_output = solved.output("K");
    let k_error = match &k_output {
        Some(Err(e)) => Some(format!("output K could not be evaluated: {e}")),
        None if solved.status().has_solution() => Some("the spec has no `output K`".to_string()),
        _ => None,
    };
    let k_error = k_error.or_else(|| match &k_output {
        Some(Ok(kd)) if (kd.nrows(), kd.ncols()) != (2, n_design) => Some(format!(
            "output K is {} x {}, expected 2 x {n_design}",
            kd.nrows(),
            kd.ncols()
        )),
        _ => None,
    });
    let k_design = k_output
        .and_then(|r| r.ok())
        .filter(|kd| (kd.nrows(), kd.ncols()) == (2, n_design));
    let k = k_design.as_ref().map(|kd| {
        let mut k = [[0.0; 3]; 2];
        for (i, row) in k.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = su[i] * kd[(i, j)] / sx[j];
            }
        }
        k
    });
    // z is in the units of the currents times seconds.
    let k_i = k_design.as_ref().filter(|_| options.integral).map(|kd| {
        let mut ki = [[0.0; integral::INTEGRALS]; 2];
        for (i, row) in ki.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = su[i] * kd[(i, integral::PLAIN + j)] / sx[j];
            }
        }
        ki
    });
    let lambda = solved.variable("lambda").map(|l| l[(0, 0)]);
    let p_min_eigenvalue = solved
        .variable("P")
        .and_then(|p| p.self_adjoint_eigenvalues(faer::Side::Lower).ok())
        .and_then(|e| e.first().copied());
    // The remainder test in the design's units, with the DR the program assumed.
    let dd = dd_design.unwrap_or([1.0, 1.0]);
    let dr = Matrix::from_rows(&[
        [options.dr * dd[0], 0.0],
        [0.0, options.dr * dd[1]],
        [0.0, 0.0],
    ]);
    let mut remainder = remainder_test(&x1, &x0, &u0, &dr)?;
    // lambda_max(R R') of the true remainder (the model's A, B), in the same units
    let r_si = true_remainder(&data.x1, &data.x0, &data.u0, &data.a, &data.b);
    let r = Mat::from_fn(r_si.nrows(), r_si.ncols(), |i, j| r_si[(i, j)] / sx[i]);
    remainder.set_true_remainder(&r, &dr)?;
    let a: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| data.a.get(i, j)));
    let b: [[f64; 2]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| data.b.get(i, j)));
    let closed_loop_eigenvalues = k
        .filter(|_| !options.integral)
        .map(|k| closed_loop_eigenvalues(&a, &b, &k));
    let augmented_eigenvalues = match (k, k_i) {
        (Some(k), Some(ki)) => integral::closed_loop_eigenvalues(&a, &b, &k, &ki),
        _ => None,
    };
    // A solution without a usable K (e.g. P too ill-conditioned to invert)
    // certifies nothing about a controller.
    let lmi_certified = solved.certified() && k.is_some();
    let mut check_failures = solved.failures().to_vec();
    check_failures.extend(k_error);
    let t = &solved.outcome.timings;
    Ok(DesignOutcome {
        status: solved.status().to_string(),
        lmi_certified,
        lmi_verified: solved.outcome.verification.verified,
        verify_note: {
            let v = &solved.outcome.verification;
            match (&v.nearby, v.failures.first()) {
                (_, Some(f)) => Some(f.clone()),
                (Some(p), None) if v.verified => Some(format!(
                    "proved at an exact solution of the {} equality rows within {:.1e} of the \
                     returned point (every constraint verified on a box of radius {:.1e} around \
                     it)",
                    p.equality_rows, p.max_shift, p.max_radius
                )),
                _ => None,
            }
        },
        not_falsified: lmi_certified && remainder.verdict == Verdict::Consistent,
        check_failures,
        k,
        k_i,
        lambda,
        p_min_eigenvalue,
        remainder,
        closed_loop_eigenvalues,
        augmented_eigenvalues,
        units: if options.per_unit.is_some() {
            "per unit".into()
        } else {
            "SI".into()
        },
        reductions: solved.reductions.iter().map(|r| r.describe()).collect(),
        timings: DesignTimings {
            front: program.front_seconds(),
            bind: solved.bind_seconds,
            compile: t.compile,
            solve: t.solve,
            check: t.check,
            total: t0.elapsed().as_secs_f64(),
        },
    })
}

/// The JSON of `der design --json`: the outcome's own serialisation, with
/// the equilibrium of the data and the verdict.
pub fn to_json(o: &DesignOutcome, data: &DesignData) -> serde_json::Value {
    #[derive(Serialize)]
    struct Json<'a> {
        #[serde(flatten)]
        outcome: &'a DesignOutcome,
        xe: [f64; 3],
        ue: [f64; 2],
        /// The augmented eigenvalues of an integral design, else eig(A + B K).
        closed_loop_eigenvalues: Option<Vec<[f64; 2]>>,
        verdict: String,
    }
    let eig = match &o.augmented_eigenvalues {
        Some(ev) => Some(ev.as_slice()),
        None => o.closed_loop_eigenvalues.as_ref().map(|e| e.as_slice()),
    };
    serde_json::to_value(Json {
        outcome: o,
        xe: data.equilibrium.xe,
        ue: data.equilibrium.ue,
        closed_loop_eigenvalues: eig.map(|e| e.iter().map(|z| [z.re, z.im]).collect()),
        verdict: o.verdict(),
    })
    // Cannot fail: every map key is a string, and serde_json writes a
    // non-finite number as null.
    .unwrap_or(serde_json::Value::Null)
}

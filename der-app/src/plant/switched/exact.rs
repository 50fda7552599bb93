//! Exact integration of the switched converter and a linear grid side
//! between switching instants.
//!
//! The filter of Fig. 1 and a linear network (RL branches, capacitors, a
//! stiff source) are linear time-invariant; in the stationary alpha-beta
//! frame both axes obey the same equations (three-wire, so the zero
//! sequence is never excited and is not integrated). Per axis the state is
//! x = [i_c, v_o, i_o, grid states]; the combined real state is
//! z = [x_alpha, x_beta, sources], where every source (the grid's EMF, a
//! held current injection) is a phasor rotating at the fixed frequency
//! omega: r' = omega J r, exact for a source at omega. Within a carrier
//! period the only other input is the bridge's pole voltage, constant
//! between the switching edges that [`crate::plant::pwm::edges`] gives in
//! closed form. By superposition, with e^{M s} the free response:
//!
//! ```text
//! z(T)  = e^{M T} z(0) + g(T) v(0) + sum over edges e of g(T - t_e) dv_e
//! g(s)  = int_0^s e^{A sigma} b d sigma      (per axis, unit step of v)
//! ```
//!
//! and likewise the moments int_0^T (tau - T/2)^k x(tau) d tau (k = 0, 1, 2)
//! of i_c, v_o, i_o (the period means in the converter frame, whose angle
//! turns by omega_s T within the period) and the voltages at T/2 that the
//! PLLs see. e^{M T}, e^{M T / 2} and the moment matrices come from
//! matrix exponentials (Van Loan's block matrices, [`crate::num::expm`]);
//! g and the edges' moment responses, functions of the edge time, are
//! tabulated once ([`crate::num::table::TaylorTable`]) and evaluated per
//! edge by a Horner sum. No step size: the result is the exact solution
//! of the linear circuit to rounding and the table's truncation (below
//! 1e-12 relative, tested here).
//!
//! Not linear in the state, held or stepped once per carrier period:
//! - the PLLs (Park at their own angle): one RK4 step over the period with
//!   the exact voltages at its start, middle and end
//!   ([`pll_step_sampled`]);
//! - the grid side's discrete blocks (e.g. the microgrid's bus-2 devices):
//!   [`LinearGridSide::after_period`] with the sampled voltages; a current
//!   injection they produce is a source rotating at omega from its angle at
//!   mid-period (a PLL frequency off omega by d_omega misplaces it by at
//!   most d_omega T / 2 rad).
//!
//! The error against the fine-step RK4 integrator is measured in
//! `tests/microgrid_exact.rs`.

use super::{
    ConverterKind, GridSide, PeriodSummary, StiffGrid, SwitchedDer, DER_STATES, I_C, I_O,
    STIFF_STATES, THETA_S, V_O,
};
use crate::num::expm::{expm, ExpmError};
use crate::num::table::TaylorTable;
use crate::plant::abc::{balanced, clarke, inverse_clarke, power_alpha_beta};
use crate::plant::grid::park;
use crate::plant::pwm;
use crate::plant::{Input, Pll, PllState, State};
use faer::Mat;

/// Largest combined state the per-period loop handles (stack buffers).
pub const MAX_STATES: usize = 64;
/// Largest number of voltages sampled for the grid side's blocks.
pub const MAX_PROBES: usize = 3;
/// Cells and order of the tabulated edge responses: cells of T / 64 (1.6 us
/// at 10 kHz) and order 6 keep the truncation below 1e-12 relative for
/// network modes up to about 1e5 rad/s ((1e5 x 0.8e-6)^7 / 7!).
const CELLS: usize = 64;
const ORDER: usize = 6;

/// A phasor rotating at [`LinearGrid::omega`] that drives the grid side.
#[derive(Debug, Clone, PartialEq)]
pub struct RotatingSource {
    /// Its contribution to the grid states' derivatives (per axis, n_g).
    pub into: Vec<f64>,
    /// Its share of the PCC voltage (per axis).
    pub pcc: f64,
}

/// A voltage (per axis) the grid side's blocks sample at the start, middle
/// and end of each carrier period.
#[derive(Debug, Clone, PartialEq)]
pub struct Probe {
    /// Coefficients over the grid states (n_g).
    pub states: Vec<f64>,
    /// Coefficients over the sources.
    pub sources: Vec<f64>,
}

/// The linear part of a grid side, per alpha-beta axis (both identical).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearGrid {
    /// Rotation frequency of the sources (rad/s).
    pub omega: f64,
    /// The grid states' matrix (n_g rows of n_g).
    pub a: Vec<Vec<f64>>,
    /// Derivative of each grid state per ampere of the converter's i_o.
    pub from_i_o: Vec<f64>,
    /// PCC voltage (converter side) as coefficients over the grid states.
    pub pcc: Vec<f64>,
    /// The rotating sources.
    pub sources: Vec<RotatingSource>,
    /// Index in the combined state array of the (alpha, beta) components
    /// of each grid state.
    pub index: Vec<[usize; 2]>,
    /// Voltages sampled for [`LinearGridSide::after_period`].
    pub probes: Vec<Probe>,
}

/// A grid side the exact integrator can handle: its linear description,
/// the sources' phasors at the start of each period, and what is not
/// linear, advanced once per period.
pub trait LinearGridSide<const N: usize>: GridSide<N> {
    /// The linear description (read once, when the tables are built).
    fn linear(&self) -> LinearGrid;
    /// The sources' (alpha, beta) values at the start of a period of length
    /// `h` from the combined state `x`.
    fn sources(&self, x: &[f64; N], h: f64, out: &mut [[f64; 2]]);
    /// After a period of length h whose linear states are already in `x`:
    /// advance the rest (source angles, discrete blocks) from the probes'
    /// (alpha, beta) voltages at the start, middle and end of the period.
    fn after_period(&mut self, x: &mut [f64; N], probes: &[[[f64; 2]; 3]], h: f64);
}

/// One RK4 step of a PLL over h with its input voltage known at the start,
/// middle and end of the step (the stage times of RK4), instead of held.
pub fn pll_step_sampled(pll: &Pll, state: &mut PllState, v: [[f64; 2]; 3], h: f64) {
    let rhs = |x: [f64; 2], v: [f64; 2]| {
        let vq = park(x[1], v[0], v[1])[1];
        let s = PllState {
            integral: x[0],
            theta: x[1],
        };
        [vq, pll.omega(&s, vq)]
    };
    let x = [state.integral, state.theta];
    let add = |a: [f64; 2], s: f64, b: [f64; 2]| [a[0] + s * b[0], a[1] + s * b[1]];
    let k1 = rhs(x, v[0]);
    let k2 = rhs(add(x, 0.5 * h, k1), v[1]);
    let k3 = rhs(add(x, 0.5 * h, k2), v[1]);
    let k4 = rhs(add(x, h, k3), v[2]);
    state.integral = x[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]);
    state.theta = x[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]);
}

/// Number of per-axis converter states (i_c, v_o, i_o).
const NC: usize = 3;
/// Outputs of the edge-response table beyond the n states: the three
/// moments of i_c, v_o, i_o.
const NMOM: usize = 3 * NC;

/// The precomputed propagators of one converter + linear grid side over a
/// carrier period.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactTables {
    /// Per-axis states n = 3 + n_g.
    n: usize,
    /// Combined state size 2 n + 2 sources.
    dim: usize,
    /// Number of sources.
    sources: usize,
    /// Number of probes, the PCC first.
    probes: usize,
    /// Carrier period (s).
    period: f64,
    /// v_dc / 2 (V).
    half_dc: f64,
    /// Rows over z(0), stored by column (dim columns of `rows`): per axis
    /// (alpha, then beta) z(T)'s n states, the moments [k][i_c, v_o, i_o]
    /// (9) and the probes at T/2, then z(T)'s sources; by column so the
    /// product is a sum of scaled columns (vectorised, no reductions).
    lin: Vec<f64>,
    /// Number of rows of `lin`.
    rows: usize,
    /// The rows of each column of `lin` that can be nonzero.
    col_range: Vec<(usize, usize)>,
    /// The probes' nonzero coefficients over z [probe][axis] (for their
    /// values at 0 and T).
    probe_rows: Vec<Vec<(usize, f64)>>,
    /// Edge responses per axis as functions of the lag L = T - t_e: g(L)
    /// (n), moments (9), then the probes' share of g(L) (for the middle).
    table: TaylorTable,
    /// The table at L = T (the levels held from the start), exact.
    full: Vec<f64>,
    /// The probes' share of g(T / 2), exact.
    mid_full: Vec<f64>,
    /// Grid-state indices in the combined state.
    index: Vec<[usize; 2]>,
}

impl ExactTables {
    /// Build the tables for `der`'s filter and carrier, behind `grid`.
    pub fn new(der: &SwitchedDer, grid: &LinearGrid) -> Result<Self, ExpmError> {
        let f = der.circuit.filter;
        let ng = grid.a.len();
        let n = NC + ng;
        let ns = grid.sources.len();
        let dim = 2 * n + 2 * ns;
        let np = 1 + grid.probes.len();
        let shape_ok = grid.a.iter().all(|r| r.len() == ng)
            && grid.from_i_o.len() == ng
            && grid.pcc.len() == ng
            && grid.index.len() == ng
            && grid.sources.iter().all(|s| s.into.len() == ng)
            && grid
                .probes
                .iter()
                .all(|p| p.states.len() == ng && p.sources.len() == ns);
        if !shape_ok || dim > MAX_STATES || np > MAX_PROBES + 1 {
            return Err(ExpmError::NotSquare);
        }
        // Per-axis A and b.
        let mut a = Mat::<f64>::zeros(n, n);
        a[(0, 0)] = -f.r_c / f.l_c;
        a[(0, 1)] = -1.0 / f.l_c;
        a[(1, 0)] = 1.0 / f.c_f;
        a[(1, 2)] = -1.0 / f.c_f;
        a[(2, 1)] = 1.0 / f.l_g;
        a[(2, 2)] = -f.r_g / f.l_g;
        for g in 0..ng {
            a[(2, NC + g)] = -grid.pcc[g] / f.l_g;
            a[(NC + g, 2)] = grid.from_i_o[g];
            for h in 0..ng {
                a[(NC + g, NC + h)] = grid.a[g][h];
            }
        }
        let mut b = vec![0.0; n];
        b[0] = 1.0 / f.l_c;
        // Source couplings per axis.
        let src_col = |r: &RotatingSource| {
            let mut c = vec![0.0; n];
            c[2] = -r.pcc / f.l_g;
            c[NC..NC + ng].copy_from_slice(&r.into);
            c
        };
        let mut m = Mat::<f64>::zeros(dim, dim);
        for ax in 0..2 {
            for i in 0..n {
                for j in 0..n {
                    m[(ax * n + i, ax * n + j)] = a[(i, j)];
                }
            }
        }
        for (r, s) in grid.sources.iter().enumerate() {
            let c = src_col(s);
            let col = 2 * n + 2 * r;
            for ax in 0..2 {
                for i in 0..n {
                    m[(ax * n + i, col + ax)] = c[i];
                }
            }
            m[(col, col + 1)] = -grid.omega;
            m[(col + 1, col)] = grid.omega;
        }
        let t = der.params.period();
        let phi = expm((&m * t).as_ref())?;
        let phi_half = expm((&m * (0.5 * t)).as_ref())?;
        // Moments of the free response: block [[M, I, 0, 0], [0, 0, I, 0],
        // [0, 0, 0, I], [0, 0, 0, 0]]; its exponential's first block row
        // holds F_k = int_0^T e^{M rho} (T - rho)^(k-1) / (k-1)! d rho.
        // In time units of T (identity blocks 1, not T, for balance): the
        // block (0, k) of e^{B} is F_k / T^k.
        let big = Mat::<f64>::from_fn(4 * dim, 4 * dim, |i, j| {
            let (bi, bj) = (i / dim, j / dim);
            let (ii, jj) = (i % dim, j % dim);
            if bi == 0 && bj == 0 {
                m[(ii, jj)] * t
            } else if bj == bi + 1 && ii == jj {
                1.0
            } else {
                0.0
            }
        });
        let eb = expm(big.as_ref())?;
        let fblk = |k: usize, i: usize, j: usize| eb[(i, k * dim + j)] * t.powi(k as i32);
        let moment = |k: usize, i: usize, j: usize| match k {
            0 => fblk(1, i, j),
            1 => 0.5 * t * fblk(1, i, j) - fblk(2, i, j),
            _ => 0.25 * t * t * fblk(1, i, j) - t * fblk(2, i, j) + 2.0 * fblk(3, i, j),
        };
        // Probe rows over z.
        let mut probe_rows = vec![0.0; 2 * np * dim];
        let probe_per_axis = |p: usize| -> (Vec<f64>, Vec<f64>) {
            if p == 0 {
                (
                    grid.pcc.clone(),
                    grid.sources.iter().map(|s| s.pcc).collect(),
                )
            } else {
                let q = &grid.probes[p - 1];
                (q.states.clone(), q.sources.clone())
            }
        };
        for p in 0..np {
            let (st, so) = probe_per_axis(p);
            for ax in 0..2 {
                let row = &mut probe_rows[(2 * p + ax) * dim..][..dim];
                for g in 0..ng {
                    row[ax * n + NC + g] = st[g];
                }
                for r in 0..ns {
                    row[2 * n + 2 * r + ax] = so[r];
                }
            }
        }
        // Rows by axis (alpha block, beta block: n states, 9 moments, np
        // probes each), then the sources: a column of an axis' state only
        // reaches its own block.
        let ra = n + NMOM + np;
        let rows = 2 * ra + 2 * ns;
        let state_row = |i: usize| {
            if i < n {
                i
            } else if i < 2 * n {
                ra + i - n
            } else {
                2 * ra + i - 2 * n
            }
        };
        let mut lin = vec![0.0; rows * dim];
        for i in 0..dim {
            for j in 0..dim {
                lin[j * rows + state_row(i)] = phi[(i, j)];
            }
        }
        for k in 0..3 {
            for q in 0..NC {
                for ax in 0..2 {
                    let r = ax * ra + n + k * NC + q;
                    for j in 0..dim {
                        lin[j * rows + r] = moment(k, ax * n + q, j);
                    }
                }
            }
        }
        for p in 0..np {
            for ax in 0..2 {
                let r = ax * ra + n + NMOM + p;
                let pr = &probe_rows[(2 * p + ax) * dim..][..dim];
                for j in 0..dim {
                    lin[j * rows + r] = (0..dim).map(|i| pr[i] * phi_half[(i, j)]).sum();
                }
            }
        }
        let col_range: Vec<(usize, usize)> = (0..dim)
            .map(|j| {
                let col = &lin[j * rows..][..rows];
                let lo = col.iter().position(|c| *c != 0.0).unwrap_or(0);
                let hi = col.iter().rposition(|c| *c != 0.0).map_or(0, |h| h + 1);
                (lo, hi.max(lo))
            })
            .collect();
        let probe_rows: Vec<Vec<(usize, f64)>> = probe_rows
            .chunks(dim)
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|(_, c)| **c != 0.0)
                    .map(|(j, c)| (j, *c))
                    .collect()
            })
            .collect();
        // Edge responses per axis: Y = [g (n), I1, I2, I3 of i_c, v_o, i_o,
        // 1] with g' = A g + b, I1' = g, I2' = I1, I3' = I2 (Cauchy: I_(j+1)
        // = int (L - s)^j / j! g(s) ds); outputs g, the moments about T/2
        // of the response to a step at t_e = T - L, and the probes' share
        // of g.
        let ydim = n + NMOM + 1;
        let one = ydim - 1;
        let mut ny = Mat::<f64>::zeros(ydim, ydim);
        for i in 0..n {
            for j in 0..n {
                ny[(i, j)] = a[(i, j)];
            }
            ny[(i, one)] = b[i];
        }
        // The integrals are carried as J_k = I_k / T^k (same scale as g).
        for q in 0..NC {
            ny[(n + q, q)] = 1.0 / t;
            ny[(n + NC + q, n + q)] = 1.0 / t;
            ny[(n + 2 * NC + q, n + NC + q)] = 1.0 / t;
        }
        let outputs = n + NMOM + np;
        let mut c = Mat::<f64>::zeros(outputs, ydim);
        for i in 0..n {
            c[(i, i)] = 1.0;
        }
        for q in 0..NC {
            let (i1, i2, i3) = (n + q, n + NC + q, n + 2 * NC + q);
            // m_0 = I_1, m_1 = T/2 I_1 - I_2, m_2 = T^2/4 I_1 - T I_2 + 2 I_3.
            c[(n + q, i1)] = t;
            c[(n + NC + q, i1)] = 0.5 * t * t;
            c[(n + NC + q, i2)] = -t * t;
            c[(n + 2 * NC + q, i1)] = 0.25 * t * t * t;
            c[(n + 2 * NC + q, i2)] = -t * t * t;
            c[(n + 2 * NC + q, i3)] = 2.0 * t * t * t;
        }
        for p in 0..np {
            let (st, _) = probe_per_axis(p);
            for g in 0..ng {
                c[(n + NMOM + p, NC + g)] = st[g];
            }
        }
        let mut y0 = vec![0.0; ydim];
        y0[one] = 1.0;
        let table = TaylorTable::new(ny.as_ref(), &y0, c.as_ref(), t, CELLS, ORDER)?;
        let at = |s: f64| -> Result<Vec<f64>, ExpmError> {
            let e = expm((&ny * s).as_ref())?;
            let y = Mat::<f64>::from_fn(ydim, 1, |i, _| e[(i, one)]);
            let out = &c * &y;
            Ok((0..outputs).map(|i| out[(i, 0)]).collect())
        };
        let full = at(t)?[..n + NMOM].to_vec();
        let mid_full = at(0.5 * t)?[n + NMOM..].to_vec();
        Ok(Self {
            n,
            dim,
            sources: ns,
            probes: np,
            period: t,
            half_dc: 0.5 * der.params.v_dc,
            lin,
            rows,
            col_range,
            probe_rows,
            table,
            full,
            mid_full,
            index: grid.index.clone(),
        })
    }

    /// The carrier period the tables were built for (s).
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The table's edge responses at lag L (outputs `from..from + out.len()`),
    /// for the tests against direct exponentials.
    pub fn edge_response(&self, lag: f64, from: usize, out: &mut [f64]) {
        self.table.eval(lag, from, out);
    }
}

/// alpha-beta of a unit level on phase k (Clarke of e_k).
const UNIT: [[f64; 2]; 3] = [
    [2.0 / 3.0, 0.0],
    [-1.0 / 3.0, 0.577_350_269_189_625_8],
    [-1.0 / 3.0, -0.577_350_269_189_625_8],
];

impl SwitchedDer {
    /// Advance the combined state by one carrier period from time `t` under
    /// input u (held), after measurement `y`, exactly between the switching
    /// instants ([`ExactTables`], built for this converter and grid side).
    /// For the switched bridge; the bridge-averaged model keeps RK4
    /// ([`SwitchedDer::advance_period`]).
    pub fn advance_period_exact<const N: usize, G: LinearGridSide<N>>(
        &mut self,
        tb: &ExactTables,
        grid: &mut G,
        x: &mut [f64; N],
        t: f64,
        y: State,
        u: Input,
    ) -> PeriodSummary {
        if self.kind == ConverterKind::Averaged {
            return self.advance_period(grid, x, t, y, u);
        }
        let (n, dim, t_c) = (tb.n, tb.dim, tb.period);
        // Pack z(0).
        let mut z = [0.0; MAX_STATES];
        for (q, idx) in [I_C, V_O, I_O].into_iter().enumerate() {
            let ab = clarke([x[idx], x[idx + 1], x[idx + 2]]);
            z[q] = ab[0];
            z[n + q] = ab[1];
        }
        for (g, ix) in tb.index.iter().enumerate() {
            z[NC + g] = x[ix[0]];
            z[n + NC + g] = x[ix[1]];
        }
        let mut src = [[0.0; 2]; MAX_STATES / 2];
        grid.sources(x, t_c, &mut src[..tb.sources]);
        for r in 0..tb.sources {
            z[2 * n + 2 * r] = src[r][0];
            z[2 * n + 2 * r + 1] = src[r][1];
        }
        let np = tb.probes;
        let probe = |z: &[f64], p: usize, ax: usize| -> f64 {
            tb.probe_rows[2 * p + ax]
                .iter()
                .map(|&(j, c)| c * z[j])
                .sum()
        };
        let mut samples = [[[0.0; 2]; 3]; MAX_PROBES + 1];
        for (p, s) in samples.iter_mut().enumerate().take(np) {
            s[0] = [probe(&z[..], p, 0), probe(&z[..], p, 1)];
        }
        // Free response: z(T), moments, probes at T/2.
        let rows = tb.rows;
        let ra = n + NMOM + np;
        let mut out = [0.0; MAX_STATES + 2 * NMOM + 2 * (MAX_PROBES + 1)];
        {
            let o = &mut out[..rows];
            for (j, &zj) in z[..dim].iter().enumerate() {
                let (lo, hi) = tb.col_range[j];
                let col = &tb.lin[j * rows + lo..j * rows + hi];
                for (oi, c) in o[lo..hi].iter_mut().zip(col) {
                    *oi += c * zj;
                }
            }
        }
        // The bridge: levels at the start, then the edges.
        let theta0 = x[THETA_S];
        let theta_mid = theta0 + 0.5 * u[1] * t_c;
        let m = balanced(u[0] / tb.half_dc, theta_mid);
        let pw = pwm::edges(self.params.bridge, m);
        let mut levels = pw.start;
        let v0 = clarke(levels.map(|l| l * tb.half_dc));
        let nm = n + NMOM;
        {
            // resp = [g (n), moments (9)] matches each axis block's start.
            let apply = |resp: &[f64], dv: [f64; 2], o: &mut [f64]| {
                for (oi, r) in o[..nm].iter_mut().zip(resp) {
                    *oi += r * dv[0];
                }
                for (oi, r) in o[ra..ra + nm].iter_mut().zip(resp) {
                    *oi += r * dv[1];
                }
            };
            let apply_mid = |resp: &[f64], dv: [f64; 2], o: &mut [f64]| {
                for p in 0..np {
                    o[nm + p] += resp[p] * dv[0];
                    o[ra + nm + p] += resp[p] * dv[1];
                }
            };
            apply(&tb.full, v0, &mut out);
            apply_mid(&tb.mid_full, v0, &mut out);
            let mut resp = [0.0; MAX_STATES + NMOM];
            let mut presp = [0.0; MAX_PROBES + 1];
            for &(frac, k, l) in pw.edges() {
                let dl = l - levels[k];
                levels[k] = l;
                if dl == 0.0 {
                    continue;
                }
                let dv = [UNIT[k][0] * dl * tb.half_dc, UNIT[k][1] * dl * tb.half_dc];
                tb.table.eval(t_c * (1.0 - frac), 0, &mut resp[..nm]);
                apply(&resp[..nm], dv, &mut out);
                if frac < 0.5 {
                    tb.table.eval(t_c * (0.5 - frac), nm, &mut presp[..np]);
                    apply_mid(&presp[..np], dv, &mut out);
                }
            }
        }
        // Unpack z(T).
        let mut zt = [0.0; MAX_STATES];
        zt[..n].copy_from_slice(&out[..n]);
        zt[n..2 * n].copy_from_slice(&out[ra..ra + n]);
        zt[2 * n..dim].copy_from_slice(&out[2 * ra..rows]);
        for (q, idx) in [I_C, V_O, I_O].into_iter().enumerate() {
            let abc = inverse_clarke([zt[q], zt[n + q]]);
            x[idx..idx + 3].copy_from_slice(&abc);
        }
        for (g, ix) in tb.index.iter().enumerate() {
            x[ix[0]] = zt[NC + g];
            x[ix[1]] = zt[n + NC + g];
        }
        x[THETA_S] = theta0 + u[1] * t_c;
        for (p, s) in samples.iter_mut().enumerate().take(np) {
            s[1] = [out[nm + p], out[ra + nm + p]];
            s[2] = [probe(&zt[..], p, 0), probe(&zt[..], p, 1)];
        }
        // The PLL at the PCC (probe 0), then the grid side's blocks.
        pll_step_sampled(&self.pll, &mut self.pll_state, samples[0], t_c);
        grid.after_period(x, &samples[1..np], t_c);
        // Period means in the converter frame: theta_s = theta_mid + w s,
        // s = tau - T/2, e^{-j w s} = 1 - j w s - (w s)^2 / 2 + O((w T)^3).
        let w = u[1];
        let (sn, cs) = theta_mid.sin_cos();
        let mean = |q: usize| -> [f64; 2] {
            let mk = |k: usize| {
                let o = n + k * NC + q;
                [out[o], out[ra + o]]
            };
            let (m0, m1, m2) = (mk(0), mk(1), mk(2));
            // m0 - j w m1 - w^2 / 2 m2 (complex alpha + j beta).
            let re = m0[0] + w * m1[1] - 0.5 * w * w * m2[0];
            let im = m0[1] - w * m1[0] - 0.5 * w * w * m2[1];
            // e^{-j theta_mid} (re + j im) / T.
            [(re * cs + im * sn) / t_c, (-re * sn + im * cs) / t_c]
        };
        let (mi_c, mv_o, mi_o) = (mean(0), mean(1), mean(2));
        PeriodSummary {
            t,
            y,
            u,
            mean_i_o: mi_o,
            mean_i_c: mi_c,
            mean_power: power_alpha_beta(mv_o, mi_o),
            clamped: pw.clamped,
            steps: pw.count + 1,
        }
    }
}

/// The stiff grid as a linear grid side: no states, one source (the grid
/// voltage) that is the PCC voltage.
impl LinearGridSide<STIFF_STATES> for StiffGrid {
    fn linear(&self) -> LinearGrid {
        LinearGrid {
            omega: self.omega_g,
            a: Vec::new(),
            from_i_o: Vec::new(),
            pcc: Vec::new(),
            sources: vec![RotatingSource {
                into: Vec::new(),
                pcc: 1.0,
            }],
            index: Vec::new(),
            probes: Vec::new(),
        }
    }
    fn sources(&self, x: &[f64; STIFF_STATES], _h: f64, out: &mut [[f64; 2]]) {
        let (s, c) = x[DER_STATES].sin_cos();
        out[0] = [self.vg * c, self.vg * s];
    }
    fn after_period(&mut self, x: &mut [f64; STIFF_STATES], _p: &[[[f64; 2]; 3]], h: f64) {
        x[DER_STATES] += self.omega_g * h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Config;

    /// The tabulated edge responses against direct exponentials of the
    /// per-axis step response at uneven lags.
    #[test]
    fn tabulated_edge_response_matches_direct_exponential() {
        let cfg = Config::default();
        let der = SwitchedDer::new(
            cfg.switched,
            ConverterKind::Switched,
            cfg.filter,
            cfg.pll,
            cfg.plant.omega_g,
            0.0,
        );
        let grid = StiffGrid {
            vg: cfg.plant.vg,
            omega_g: cfg.plant.omega_g,
        };
        let lg = <StiffGrid as LinearGridSide<STIFF_STATES>>::linear(&grid);
        let tb = ExactTables::new(&der, &lg).expect("tables");
        let f = cfg.filter;
        // g(L) = int_0^L e^{A s} b ds for the filter shorted at the PCC.
        let a = Mat::<f64>::from_fn(3, 3, |i, j| match (i, j) {
            (0, 0) => -f.r_c / f.l_c,
            (0, 1) => -1.0 / f.l_c,
            (1, 0) => 1.0 / f.c_f,
            (1, 2) => -1.0 / f.c_f,
            (2, 1) => 1.0 / f.l_g,
            (2, 2) => -f.r_g / f.l_g,
            _ => 0.0,
        });
        let b = Mat::<f64>::from_fn(3, 1, |i, _| if i == 0 { 1.0 / f.l_c } else { 0.0 });
        let t = tb.period();
        let lags: Vec<f64> = (0..=41).map(|k| t * k as f64 / 41.0).collect();
        let exact: Vec<[f64; 3]> = lags
            .iter()
            .map(|&lag| {
                let (_, g) =
                    crate::num::expm::held_input(a.as_ref(), b.as_ref(), lag).expect("expm");
                [g[(0, 0)], g[(1, 0)], g[(2, 0)]]
            })
            .collect();
        for i in 0..3 {
            let scale = exact.iter().map(|g| g[i].abs()).fold(0.0, f64::max);
            assert!(scale > 0.0);
            for (lag, g) in lags.iter().zip(&exact) {
                let mut out = [0.0; 3];
                tb.edge_response(*lag, 0, &mut out);
                let err = (out[i] - g[i]).abs() / scale;
                assert!(
                    err < 1e-12,
                    "lag {lag}: state {i}: {} vs {} ({err:e})",
                    out[i],
                    g[i]
                );
            }
        }
    }
}

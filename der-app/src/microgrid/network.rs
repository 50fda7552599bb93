//! The three-bus network in the stationary alpha-beta frame (balanced
//! three-wire: no zero sequence), with the DER's abc filter attached at bus 1
//! through an ideal transformer, as one state vector for RK4.
//!
//! ```text
//! C_k dv_k/dt = sum of injections at bus k        (C_k: half of each line's C)
//! L_l di_l/dt = v_from - v_to - R_l i_l            (each line, pi section)
//! L_d di_d/dt = v_k - R_d i_d                      (series RL load at bus k)
//! L_s di_s/dt = e_s - v_3 - R_s i_s                (main grid: source behind Z_sc)
//! injections: bus 1 i_o / n (DER), bus 2 i_wind + i_battery, bus 3 i_s
//! ```
//!
//! Bus-2 devices (documented simplification, in place of six detailed DFIG
//! machines and a detailed battery converter): grid-following current
//! sources synchronised by one SRF-PLL at bus 2, each with a first-order
//! inner current loop (time constant `inverter_tau`):
//! - wind farm: aggregated source delivering the profile P_w(t) (and Q_w)
//!   through eq. (5): i_d* = P / (1.5 v_d), i_q* = -Q / (1.5 v_d);
//! - battery: P/Q-controlled inverter; P* = P_lp - P_w (smooths the wind
//!   with a first-order low-pass P_lp of time constant
//!   `battery_smoothing_tau`), limited to the rating and by the state of
//!   charge; Q* = `battery_q`; P_c = P* + w int(P* - P), same for Q, then
//!   eq. (5); SOC' = -P / E.
//!
//! These discrete blocks, and the injections they produce, are held over
//! each RK4 step (at most `switched.max_step`) with the RK4 integrator; with
//! the exact one ([`crate::plant::switched::exact`], the network is linear
//! in its states) they are stepped once per carrier period from the exact
//! bus-2 voltages at its start, middle and end, and their injection is a
//! current phasor rotating at omega from its angle at mid-period.

use super::params::MicrogridParams;
use crate::params::Config;
use crate::plant::abc::{clarke, inverse_clarke, inverse_park, power_alpha_beta};
use crate::plant::grid::park;
use crate::plant::switched::exact::{
    pll_step_sampled, LinearGrid, LinearGridSide, Probe, RotatingSource,
};
use crate::plant::switched::{GridSide, DER_STATES, I_O};
use crate::plant::{Pll, PllState};
use faer::c64;
use std::ops::{Add, Div, Mul, Sub};

/// Size of the combined state: converter (10) + 3 buses + 3 lines + grid
/// source + 3 loads (2 each, alpha beta) + theta_g.
pub const MG_STATES: usize = DER_STATES + 6 + 6 + 2 + 6 + 1;
/// First index of the bus voltages (bus k at V_BUS + 2 (k - 1)).
pub const V_BUS: usize = DER_STATES;
/// First index of the line currents.
pub const I_LINE: usize = V_BUS + 6;
/// Index of the grid source current.
pub const I_SRC: usize = I_LINE + 6;
/// First index of the load currents (load at bus k at I_LOAD + 2 (k - 1)).
pub const I_LOAD: usize = I_SRC + 2;
/// Index of the grid source angle.
pub const THETA_G: usize = I_LOAD + 6;

/// A series R, L branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Branch {
    /// Resistance (ohm).
    pub r: f64,
    /// Inductance (H).
    pub l: f64,
}

/// A line between buses (0-based) with its series branch and total C.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// Sending bus (0-based).
    pub from: usize,
    /// Receiving bus (0-based).
    pub to: usize,
    /// Series R, L.
    pub series: Branch,
    /// Total shunt capacitance (F).
    pub c: f64,
}

/// The bus-2 devices' discrete states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bus2State {
    /// Time (s).
    pub t: f64,
    /// PLL at bus 2 (fed the voltage scaled to the DER's vg, so the same
    /// gains give the same loop bandwidth).
    pub pll: PllState,
    /// Wind farm current in the bus-2 PLL frame (A).
    pub i_wind: [f64; 2],
    /// Battery current in the bus-2 PLL frame (A).
    pub i_bat: [f64; 2],
    /// Low-pass of the wind power (W).
    pub p_lp: f64,
    /// Integrals of the battery's P and Q errors (J, VAR s).
    pub integral: [f64; 2],
    /// State of charge (0..1).
    pub soc: f64,
    /// Last battery P, Q references (W, VAR).
    pub bat_ref: [f64; 2],
    /// Bus-2 voltage at the start of the current step (alpha beta).
    pub v2_prev: [f64; 2],
}

/// The network seen from the DER: implements [`GridSide`] for the combined
/// state of [`MG_STATES`] entries.
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    /// Settings.
    pub params: MicrogridParams,
    /// Lines.
    pub lines: Vec<Line>,
    /// Load branch at each bus, if any.
    pub loads: [Option<Branch>; 3],
    /// Main grid Thevenin branch.
    pub source: Branch,
    /// Main grid source amplitude (V, peak phase).
    pub e_source: f64,
    /// Grid frequency (rad/s).
    pub omega: f64,
    /// Shunt capacitance at each bus (F).
    pub c_bus: [f64; 3],
    /// Transformer ratio n = V_mv / vg (peak phase).
    pub ratio: f64,
    /// Bus-2 PLL.
    pub pll2: Pll,
    /// Bus-2 device states.
    pub bus2: Bus2State,
    /// Injection of the bus-2 devices, held over the step (alpha beta, A).
    pub injection2: [f64; 2],
}

fn bus_v<const N: usize>(x: &[f64; N], k: usize) -> [f64; 2] {
    [x[V_BUS + 2 * k], x[V_BUS + 2 * k + 1]]
}

impl Network {
    /// Build the network from the config (`plant.omega_g`, `plant.vg`, `pll`
    /// and `[microgrid]`); states are set by [`Network::initial_state`].
    pub fn new(config: &Config) -> Self {
        let p = config.microgrid.clone();
        let omega = config.plant.omega_g;
        let v = p.v_peak();
        let lines: Vec<Line> = p
            .lines
            .iter()
            .map(|l| Line {
                from: l.from - 1,
                to: l.to - 1,
                series: Branch {
                    r: p.line_r_per_km * l.length_km,
                    l: p.line_l_per_km * l.length_km,
                },
                c: p.line_c_per_km * l.length_km,
            })
            .collect();
        let mut c_bus = [0.0; 3];
        for l in &lines {
            c_bus[l.from] += 0.5 * l.c;
            c_bus[l.to] += 0.5 * l.c;
        }
        // Series RL drawing S = P + jQ at nominal V: Z = 1.5 V^2 (P + jQ) / |S|^2.
        let mut loads = [None; 3];
        for d in &p.loads {
            let s2 = d.p * d.p + d.q * d.q;
            loads[d.bus - 1] = Some(Branch {
                r: 1.5 * v * v * d.p / s2,
                l: 1.5 * v * v * d.q / s2 / omega,
            });
        }
        let z = 1.5 * v * v / p.grid_s_sc;
        let xr = p.grid_x_over_r;
        let source = Branch {
            r: z / (1.0 + xr * xr).sqrt(),
            l: z * xr / (1.0 + xr * xr).sqrt() / omega,
        };
        Network {
            e_source: v * p.grid_v_pu,
            lines,
            loads,
            source,
            omega,
            c_bus,
            ratio: v / config.plant.vg,
            pll2: Pll::new(config.pll, omega),
            bus2: Bus2State {
                t: 0.0,
                pll: PllState::default(),
                i_wind: [0.0; 2],
                i_bat: [0.0; 2],
                p_lp: p.wind_power(0.0),
                integral: [0.0; 2],
                soc: p.battery_soc0,
                bat_ref: [0.0, p.battery_q],
                v2_prev: [0.0; 2],
            },
            injection2: [0.0; 2],
            params: p,
        }
    }

    /// Voltage of bus k (0-based), alpha beta.
    pub fn bus_voltage<const N: usize>(&self, x: &[f64; N], k: usize) -> [f64; 2] {
        bus_v(x, k)
    }

    /// P, Q delivered by the main grid source into bus 3 (W, VAR).
    pub fn grid_power<const N: usize>(&self, x: &[f64; N]) -> [f64; 2] {
        power_alpha_beta(bus_v(x, 2), [x[I_SRC], x[I_SRC + 1]])
    }

    /// P, Q of the wind farm and the battery at bus 2 (W, VAR).
    pub fn bus2_power<const N: usize>(&self, x: &[f64; N]) -> ([f64; 2], [f64; 2]) {
        let v = bus_v(x, 1);
        let th = self.bus2.pll.theta;
        let iw = inverse_park(th, self.bus2.i_wind[0], self.bus2.i_wind[1]);
        let ib = inverse_park(th, self.bus2.i_bat[0], self.bus2.i_bat[1]);
        (power_alpha_beta(v, iw), power_alpha_beta(v, ib))
    }

    /// Recompute the bus-2 injection held over the next step of about `h`
    /// (angle at the middle of the step).
    fn update_injection(&mut self, h: f64) {
        let b = &self.bus2;
        let i = [b.i_wind[0] + b.i_bat[0], b.i_wind[1] + b.i_bat[1]];
        let th = b.pll.theta + 0.5 * h * self.pll2.frequency(&b.pll);
        self.injection2 = inverse_park(th, i[0], i[1]);
    }

    /// The bus-2 voltage as the PLL sees it: scaled by 1 / n to the DER's vg,
    /// so the configured PLL gains (tuned at vg) give the same bandwidth.
    fn pll2_input(&self, v2: [f64; 2]) -> [f64; 2] {
        [v2[0] / self.ratio, v2[1] / self.ratio]
    }

    /// Current references (bus-2 PLL frame) of the wind farm and the battery
    /// for the bus-2 voltage v2 (alpha beta), advancing the battery's
    /// integrators, low-pass and state of charge by h.
    fn bus2_references(&mut self, v2: [f64; 2], h: f64) -> ([f64; 2], [f64; 2]) {
        let p = &self.params;
        let b = &mut self.bus2;
        let vdq = park(b.pll.theta, v2[0], v2[1]);
        let vd = vdq[0].max(0.1 * p.v_peak());
        let p_w = p.wind_power(b.t);
        let i_w = [p_w / (1.5 * vd), -p.wind_q / (1.5 * vd)];
        // Battery: smooth the wind, within rating and state of charge.
        b.p_lp += (1.0 - (-h / p.battery_smoothing_tau).exp()) * (p_w - b.p_lp);
        let mut p_ref = (b.p_lp - p_w).clamp(-p.battery_rating, p.battery_rating);
        if (p_ref > 0.0 && b.soc <= 0.0) || (p_ref < 0.0 && b.soc >= 1.0) {
            p_ref = 0.0;
        }
        let q_ref = p.battery_q;
        let ib = inverse_park(b.pll.theta, b.i_bat[0], b.i_bat[1]);
        let s = power_alpha_beta(v2, ib);
        let w = p.battery_pq_bandwidth;
        b.integral[0] += h * (p_ref - s[0]);
        b.integral[1] += h * (q_ref - s[1]);
        let pc = p_ref + w * b.integral[0];
        let qc = q_ref + w * b.integral[1];
        b.soc -= h * s[0] / p.battery_energy;
        b.bat_ref = [p_ref, q_ref];
        (i_w, [pc / (1.5 * vd), -qc / (1.5 * vd)])
    }

    /// The sinusoidal steady state at t = 0 (theta_g = 0) with the DER
    /// injecting the converter-frame current `i_der` = i_od + j i_oq at angle
    /// delta = `delta` behind the bus-1 voltage, and the wind farm its profile
    /// power; the battery starts idle. Returns the bus voltages (phasors = alpha
    /// beta at t = 0) and fills the network states of `x` and the bus-2 blocks.
    /// Fixed-point iteration on the current injections (they depend on the
    /// bus voltages through eq. 5 and the DER's angle).
    pub fn initial_state<const N: usize>(
        &mut self,
        x: &mut [f64; N],
        i_der: [f64; 2],
        delta: f64,
    ) -> [c64; 3] {
        let w = self.omega;
        let y_of = |b: Branch| c64::new(1.0, 0.0).div(c64::new(b.r, w * b.l));
        let mut ymat = [[c64::default(); 3]; 3];
        for k in 0..3 {
            ymat[k][k] = c64::new(0.0, w * self.c_bus[k]);
            if let Some(d) = self.loads[k] {
                ymat[k][k] = ymat[k][k].add(y_of(d));
            }
        }
        for l in &self.lines {
            let y = y_of(l.series);
            ymat[l.from][l.from] = ymat[l.from][l.from].add(y);
            ymat[l.to][l.to] = ymat[l.to][l.to].add(y);
            ymat[l.from][l.to] = ymat[l.from][l.to].sub(y);
            ymat[l.to][l.from] = ymat[l.to][l.from].sub(y);
        }
        let ys = y_of(self.source);
        ymat[2][2] = ymat[2][2].add(ys);
        let e = c64::new(self.e_source, 0.0);
        let nominal = self.params.v_peak();
        let mut v = [c64::new(nominal, 0.0); 3];
        let p_w = self.params.wind_power(0.0);
        let mut i_w = [0.0; 2];
        for _ in 0..50 {
            // DER: i_o = (i_od + j i_oq) e^{j theta_s}, theta_s = angle(v1) - delta.
            let th_s = v[0].arg() - delta;
            let i1 = c64::new(i_der[0], i_der[1])
                .mul(c64::from_polar(1.0, th_s))
                .scale(1.0 / self.ratio);
            let vd = v[1].norm();
            i_w = [p_w / (1.5 * vd), -self.params.wind_q / (1.5 * vd)];
            let i2 = c64::new(i_w[0], i_w[1]).mul(c64::from_polar(1.0, v[1].arg()));
            let rhs = [i1, i2, ys.mul(e)];
            v = solve3(ymat, rhs);
        }
        for k in 0..3 {
            x[V_BUS + 2 * k] = v[k].re;
            x[V_BUS + 2 * k + 1] = v[k].im;
            if let Some(d) = self.loads[k] {
                let i = v[k].div(c64::new(d.r, w * d.l));
                x[I_LOAD + 2 * k] = i.re;
                x[I_LOAD + 2 * k + 1] = i.im;
            }
        }
        for (j, l) in self.lines.iter().enumerate() {
            let i = v[l.from]
                .sub(v[l.to])
                .div(c64::new(l.series.r, w * l.series.l));
            x[I_LINE + 2 * j] = i.re;
            x[I_LINE + 2 * j + 1] = i.im;
        }
        let is = e.sub(v[2]).mul(ys);
        x[I_SRC] = is.re;
        x[I_SRC + 1] = is.im;
        x[THETA_G] = 0.0;
        self.bus2.pll = PllState {
            integral: 0.0,
            theta: v[1].arg(),
        };
        self.bus2.i_wind = i_w;
        self.bus2.i_bat = [0.0; 2];
        self.bus2.v2_prev = [v[1].re, v[1].im];
        self.update_injection(0.0);
        v
    }
}

/// Solve the complex 3 x 3 system Y v = b (Gaussian elimination with partial
/// pivoting; Y is a diagonally dominant nodal admittance matrix here).
fn solve3(mut a: [[c64; 3]; 3], mut b: [c64; 3]) -> [c64; 3] {
    for c in 0..3 {
        let p = (c..3)
            .max_by(|&i, &j| a[i][c].norm().total_cmp(&a[j][c].norm()))
            .unwrap_or(c);
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..3 {
            let f = a[r][c].div(a[c][c]);
            for k in c..3 {
                a[r][k] = a[r][k].sub(f.mul(a[c][k]));
            }
            b[r] = b[r].sub(f.mul(b[c]));
        }
    }
    let mut v = [c64::default(); 3];
    for r in (0..3).rev() {
        let mut s = b[r];
        for k in r + 1..3 {
            s = s.sub(a[r][k].mul(v[k]));
        }
        v[r] = s.div(a[r][r]);
    }
    v
}

impl<const N: usize> GridSide<N> for Network {
    fn pcc_voltage(&self, x: &[f64; N]) -> [f64; 3] {
        let v = bus_v(x, 0);
        inverse_clarke([v[0] / self.ratio, v[1] / self.ratio])
    }

    fn rhs(&self, x: &[f64; N], dx: &mut [f64; N]) {
        let mut inj = [[0.0; 2]; 3];
        let i_der = clarke([x[I_O], x[I_O + 1], x[I_O + 2]]);
        inj[0] = [i_der[0] / self.ratio, i_der[1] / self.ratio];
        inj[1] = self.injection2;
        inj[2] = [x[I_SRC], x[I_SRC + 1]];
        for (j, l) in self.lines.iter().enumerate() {
            let i = [x[I_LINE + 2 * j], x[I_LINE + 2 * j + 1]];
            let (va, vb) = (bus_v(x, l.from), bus_v(x, l.to));
            for c in 0..2 {
                dx[I_LINE + 2 * j + c] = (va[c] - vb[c] - l.series.r * i[c]) / l.series.l;
                inj[l.from][c] -= i[c];
                inj[l.to][c] += i[c];
            }
        }
        for k in 0..3 {
            if let Some(d) = self.loads[k] {
                let v = bus_v(x, k);
                for c in 0..2 {
                    let i = x[I_LOAD + 2 * k + c];
                    dx[I_LOAD + 2 * k + c] = (v[c] - d.r * i) / d.l;
                    inj[k][c] -= i;
                }
            }
        }
        let th = x[THETA_G];
        let e = [self.e_source * th.cos(), self.e_source * th.sin()];
        let v3 = bus_v(x, 2);
        for c in 0..2 {
            dx[I_SRC + c] = (e[c] - v3[c] - self.source.r * x[I_SRC + c]) / self.source.l;
        }
        for k in 0..3 {
            for c in 0..2 {
                dx[V_BUS + 2 * k + c] = inj[k][c] / self.c_bus[k];
            }
        }
        dx[THETA_G] = self.omega;
    }

    fn after_step(&mut self, x: &[f64; N], h: f64) {
        let v2 = bus_v(x, 1);
        let prev = self.bus2.v2_prev;
        let mid = self.pll2_input([0.5 * (prev[0] + v2[0]), 0.5 * (prev[1] + v2[1])]);
        self.bus2_lags(prev, h);
        self.pll2.step(&mut self.bus2.pll, mid[0], mid[1], h);
        self.bus2.t += h;
        self.bus2.v2_prev = v2;
        self.update_injection(h);
    }
}

impl Network {
    /// The bus-2 inverters' first-order current loops over h towards the
    /// references for the bus-2 voltage `v2` (start of the step).
    fn bus2_lags(&mut self, v2: [f64; 2], h: f64) {
        let (i_w_ref, i_b_ref) = self.bus2_references(v2, h);
        let b = &mut self.bus2;
        let a = 1.0 - (-h / self.params.inverter_tau).exp();
        for c in 0..2 {
            b.i_wind[c] += a * (i_w_ref[c] - b.i_wind[c]);
            b.i_bat[c] += a * (i_b_ref[c] - b.i_bat[c]);
        }
    }

    /// Per-axis index of the grid states of the exact integrator: buses,
    /// lines, source, then the loads that exist.
    fn linear_layout(&self) -> (usize, Vec<usize>) {
        let src = 3 + self.lines.len();
        let loads: Vec<usize> = (0..3).filter(|&k| self.loads[k].is_some()).collect();
        (src, loads)
    }
}

impl<const N: usize> LinearGridSide<N> for Network {
    fn linear(&self) -> LinearGrid {
        let (src, loads) = self.linear_layout();
        let ng = src + 1 + loads.len();
        let mut a = vec![vec![0.0; ng]; ng];
        let mut from_i_o = vec![0.0; ng];
        let mut index = Vec::with_capacity(ng);
        for k in 0..3 {
            index.push([V_BUS + 2 * k, V_BUS + 2 * k + 1]);
        }
        for (j, l) in self.lines.iter().enumerate() {
            let r = 3 + j;
            a[r][l.from] += 1.0 / l.series.l;
            a[r][l.to] -= 1.0 / l.series.l;
            a[r][r] = -l.series.r / l.series.l;
            a[l.from][r] -= 1.0 / self.c_bus[l.from];
            a[l.to][r] += 1.0 / self.c_bus[l.to];
            index.push([I_LINE + 2 * j, I_LINE + 2 * j + 1]);
        }
        // Main grid source: L_s i_s' = e - v_3 - R_s i_s, into bus 3.
        a[src][2] = -1.0 / self.source.l;
        a[src][src] = -self.source.r / self.source.l;
        a[2][src] += 1.0 / self.c_bus[2];
        index.push([I_SRC, I_SRC + 1]);
        for (j, &k) in loads.iter().enumerate() {
            let r = src + 1 + j;
            let d = self.loads[k].unwrap_or(Branch { r: 0.0, l: 1.0 });
            a[r][k] = 1.0 / d.l;
            a[r][r] = -d.r / d.l;
            a[k][r] -= 1.0 / self.c_bus[k];
            index.push([I_LOAD + 2 * k, I_LOAD + 2 * k + 1]);
        }
        // The DER's i_o enters bus 1 through the transformer.
        from_i_o[0] = 1.0 / (self.ratio * self.c_bus[0]);
        let mut pcc = vec![0.0; ng];
        pcc[0] = 1.0 / self.ratio;
        let mut emf = vec![0.0; ng];
        emf[src] = 1.0 / self.source.l;
        let mut inj = vec![0.0; ng];
        inj[1] = 1.0 / self.c_bus[1];
        let mut v2 = vec![0.0; ng];
        v2[1] = 1.0;
        LinearGrid {
            omega: self.omega,
            a,
            from_i_o,
            pcc,
            sources: vec![
                RotatingSource {
                    into: emf,
                    pcc: 0.0,
                },
                RotatingSource {
                    into: inj,
                    pcc: 0.0,
                },
            ],
            index,
            probes: vec![Probe {
                states: v2,
                sources: vec![0.0, 0.0],
            }],
        }
    }

    fn sources(&self, x: &[f64; N], h: f64, out: &mut [[f64; 2]]) {
        let (s, c) = x[THETA_G].sin_cos();
        out[0] = [self.e_source * c, self.e_source * s];
        // The bus-2 injection at its angle at mid-period less omega h / 2
        // (it then turns at omega through the period).
        let b = &self.bus2;
        let i = [b.i_wind[0] + b.i_bat[0], b.i_wind[1] + b.i_bat[1]];
        let th = b.pll.theta + 0.5 * h * (self.pll2.frequency(&b.pll) - self.omega);
        out[1] = inverse_park(th, i[0], i[1]);
    }

    fn after_period(&mut self, x: &mut [f64; N], probes: &[[[f64; 2]; 3]], h: f64) {
        x[THETA_G] += self.omega * h;
        let v2 = probes[0];
        self.bus2_lags(v2[0], h);
        let scaled = v2.map(|v| self.pll2_input(v));
        pll_step_sampled(&self.pll2, &mut self.bus2.pll, scaled, h);
        self.bus2.t += h;
        self.bus2.v2_prev = v2[2];
        self.update_injection(h);
    }
}

//! Switched (or bridge-averaged) three-phase converter with the RLC(L) filter
//! of Fig. 1, in the abc frame, a DC-link source, carrier PWM
//! ([`super::pwm`]), and an SRF-PLL measuring at the PCC (the grid-side
//! terminal of L_g):
//!
//! ```text
//! L_c di_c/dt = -r_c i_c + v_conv - v_o        (per phase a, b, c)
//! C_f dv_o/dt =  i_c - i_o
//! L_g di_o/dt = -r_g i_o + v_o - v_pcc
//! d theta_s/dt = omega_s
//! ```
//!
//! v_conv is the bridge's pole voltage (levels x v_dc / 2) minus its zero
//! sequence: the filter capacitors' star point floats (three-wire), so the
//! common mode drives no current. [`ConverterKind::Averaged`] replaces the
//! bridge by its carrier-period average, v_conv = v_c cos(theta_s - k 2 pi / 3),
//! which in the frame at theta_s is exactly the averaged dq model of
//! [`super::filtered`].
//!
//! The controller is sampled once per carrier period T = 1 / f_sw at the
//! carrier peak (all poles at the same level there for the two-level bridge,
//! so the sample sees the ripple-free mean of i_c). It gets
//! y = [i_od, i_oq, delta]: i_o in the converter frame (Park at theta_s) and
//! delta = theta_pll - theta_s (the PCC voltage angle from the PLL). Its
//! output u = [v_c, omega_s] is held for the period; the modulating signals
//! m_k = v_c cos(theta_mid - k 2 pi / 3) / (v_dc / 2) use the angle at the
//! middle of the period, theta_mid = theta_s + omega_s T / 2, which cancels the
//! half-period delay of regular sampling.
//!
//! Integration between two switching instants (`switched.integrator`):
//! - `exact` (default, switched bridge behind a [`exact::LinearGridSide`]):
//!   the circuit is linear there; [`exact`] moves the state by tabulated
//!   matrix exponentials from the analytic switching instants, and steps the
//!   PLL and the grid side's nonlinear blocks once per period;
//! - `rk4` (and always for the bridge-averaged model): RK4 with steps of at
//!   most `max_step`, every switching instant on a step boundary (no
//!   switching-time error), the PLL and the grid blocks stepped with it.

use super::abc::{self, balanced, clarke, without_zero_sequence};
use super::pwm;
use super::{FilteredModel, Input, Pll, PllState, State};
use crate::num::rk4::rk4_step;
pub use crate::params::{ConverterKind, Integrator, SwitchedParams};

pub mod exact;
use crate::params::{FilterParams, PllParams};
use std::f64::consts::PI;

/// Number of converter states in a combined state vector (they come first).
pub const DER_STATES: usize = 10;
/// First index of i_c (a, b, c).
pub const I_C: usize = 0;
/// First index of v_o (a, b, c).
pub const V_O: usize = 3;
/// First index of i_o (a, b, c).
pub const I_O: usize = 6;
/// Index of the converter angle theta_s.
pub const THETA_S: usize = 9;

/// What drives the converter terminals during a segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive {
    /// Pole voltages (V) with the zero sequence removed, held.
    Poles([f64; 3]),
    /// Balanced v_c cos(theta_s - k 2 pi / 3) at the state's theta_s.
    Sinusoid(f64),
}

/// What the converter's grid-side terminal (the PCC) is connected to: the
/// states from index [`DER_STATES`] on, their dynamics and the PCC voltage.
pub trait GridSide<const N: usize> {
    /// PCC phase voltages (V) for the combined state.
    fn pcc_voltage(&self, x: &[f64; N]) -> [f64; 3];
    /// Derivatives of the grid-side states (indices >= DER_STATES) into `dx`;
    /// the converter's output current is x[I_O..I_O + 3].
    fn rhs(&self, x: &[f64; N], dx: &mut [f64; N]);
    /// Discrete blocks advanced after each RK4 step of length h (default: none).
    fn after_step(&mut self, _x: &[f64; N], _h: f64) {}
}

/// The filter circuit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DerCircuit {
    /// r_c, L_c, C_f, r_g, L_g.
    pub filter: FilterParams,
}

impl DerCircuit {
    /// Derivatives of the converter states (indices < DER_STATES) into `dx`.
    pub fn rhs_into<const N: usize>(
        &self,
        x: &[f64; N],
        drive: Drive,
        omega_s: f64,
        v_pcc: [f64; 3],
        dx: &mut [f64; N],
    ) {
        let f = &self.filter;
        let v_conv = match drive {
            Drive::Poles(v) => v,
            Drive::Sinusoid(v_c) => balanced(v_c, x[THETA_S]),
        };
        for k in 0..3 {
            let (ic, vo, io) = (x[I_C + k], x[V_O + k], x[I_O + k]);
            dx[I_C + k] = (-f.r_c * ic + v_conv[k] - vo) / f.l_c;
            dx[V_O + k] = (ic - io) / f.c_f;
            dx[I_O + k] = (-f.r_g * io + vo - v_pcc[k]) / f.l_g;
        }
        dx[THETA_S] = omega_s;
    }
}

/// Wrap an angle to (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

/// What happened during one carrier period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodSummary {
    /// Start of the period (s).
    pub t: f64,
    /// Measurement given to the controller at the start: [i_od, i_oq, delta].
    pub y: State,
    /// Input held over the period: [v_c, omega_s].
    pub u: Input,
    /// Mean of i_o in the converter frame over the period (A).
    pub mean_i_o: [f64; 2],
    /// Mean of i_c in the converter frame over the period (A).
    pub mean_i_c: [f64; 2],
    /// Mean P, Q at the filter capacitor v_o (W, VAR), as in the filtered model.
    pub mean_power: [f64; 2],
    /// Whether the modulating signal had to be clamped (over-modulation).
    pub clamped: bool,
    /// Integration steps in the period: RK4 steps, or for the exact
    /// integrator the intervals between switching edges.
    pub steps: usize,
}

/// The converter with its PLL: steps a combined state one carrier period.
#[derive(Debug, Clone, PartialEq)]
pub struct SwitchedDer {
    /// Bridge, DC link, switching frequency, step bound.
    pub params: SwitchedParams,
    /// Switched or bridge-averaged.
    pub kind: ConverterKind,
    /// The filter.
    pub circuit: DerCircuit,
    /// PLL at the PCC.
    pub pll: Pll,
    /// Its state.
    pub pll_state: PllState,
}

impl SwitchedDer {
    /// A converter; the PLL starts locked at angle `theta_pcc` (rad).
    pub fn new(
        params: SwitchedParams,
        kind: ConverterKind,
        filter: FilterParams,
        pll: PllParams,
        omega_ff: f64,
        theta_pcc: f64,
    ) -> Self {
        Self {
            params,
            kind,
            circuit: DerCircuit { filter },
            pll: Pll::new(pll, omega_ff),
            pll_state: PllState {
                integral: 0.0,
                theta: theta_pcc,
            },
        }
    }

    /// Converter states (abc, theta_s) of the sinusoidal steady state whose
    /// output is `y` = [i_od, i_oq, delta] for a PCC voltage of amplitude `v_pcc`
    /// at angle delta in the converter frame, frequency `omega`, converter
    /// angle `theta_s` ([`FilteredModel::state_from_output`]).
    pub fn steady_state_states(
        filter: FilterParams,
        v_pcc: f64,
        y: &State,
        omega: f64,
        theta_s: f64,
    ) -> [f64; DER_STATES] {
        let m = FilteredModel {
            filter,
            vg: v_pcc,
            omega_g: omega,
        };
        let xf = m.state_from_output(y, omega);
        let mut x = [0.0; DER_STATES];
        let parts = [(I_C, 0), (V_O, 2), (I_O, 4)];
        for (idx, j) in parts {
            let abc = abc::dq_to_abc(theta_s, [xf[j], xf[j + 1]]);
            x[idx..idx + 3].copy_from_slice(&abc);
        }
        x[THETA_S] = theta_s;
        x
    }

    /// The controller's measurement [i_od, i_oq, delta] of a combined state.
    pub fn measure<const N: usize>(&self, x: &[f64; N]) -> State {
        let th = x[THETA_S];
        let i = abc::abc_to_dq(th, [x[I_O], x[I_O + 1], x[I_O + 2]]);
        [i[0], i[1], wrap_angle(self.pll_state.theta - th)]
    }

    /// The drive segments (duration s, drive) of one period for input u.
    fn segments(&self, u: &Input, theta_s: f64) -> (Vec<(f64, Drive)>, bool) {
        let t_c = self.params.period();
        let half = 0.5 * self.params.v_dc;
        match self.kind {
            ConverterKind::Averaged => {
                let v = u[0].clamp(-half, half);
                (vec![(t_c, Drive::Sinusoid(v))], v != u[0])
            }
            ConverterKind::Switched => {
                let theta_mid = theta_s + 0.5 * u[1] * t_c;
                let m = balanced(u[0] / half, theta_mid);
                let p = pwm::pattern(self.params.bridge, m);
                let segs = p
                    .segments
                    .iter()
                    .map(|(a, b, l)| {
                        let v = without_zero_sequence([l[0] * half, l[1] * half, l[2] * half]);
                        ((b - a) * t_c, Drive::Poles(v))
                    })
                    .collect();
                (segs, p.clamped)
            }
        }
    }

    /// Advance the combined state by one carrier period from time `t` under
    /// input u (held), after measurement `y`; returns the period's means.
    pub fn advance_period<const N: usize, G: GridSide<N>>(
        &mut self,
        grid: &mut G,
        x: &mut [f64; N],
        t: f64,
        y: State,
        u: Input,
    ) -> PeriodSummary {
        let (segments, clamped) = self.segments(&u, x[THETA_S]);
        let t_c = self.params.period();
        // Trapezoidal means over the period of dq currents and power.
        let sample = |x: &[f64; N]| -> [f64; 6] {
            let th = x[THETA_S];
            let io = [x[I_O], x[I_O + 1], x[I_O + 2]];
            let ic = [x[I_C], x[I_C + 1], x[I_C + 2]];
            let vo = [x[V_O], x[V_O + 1], x[V_O + 2]];
            let a = abc::abc_to_dq(th, io);
            let c = abc::abc_to_dq(th, ic);
            let s = abc::power_alpha_beta(clarke(vo), clarke(io));
            [a[0], a[1], c[0], c[1], s[0], s[1]]
        };
        let mut acc = [0.0; 6];
        let mut steps = 0;
        let mut prev = sample(x);
        for (dur, drive) in segments {
            if dur <= 0.0 {
                continue;
            }
            let n = (dur / self.params.max_step).ceil().max(1.0) as usize;
            let h = dur / n as f64;
            steps += n;
            for _ in 0..n {
                let v_start = clarke(grid.pcc_voltage(x));
                let g: &G = grid;
                let circuit = &self.circuit;
                *x = rk4_step(
                    |s: &[f64; N]| {
                        let mut dx = [0.0; N];
                        circuit.rhs_into(s, drive, u[1], g.pcc_voltage(s), &mut dx);
                        g.rhs(s, &mut dx);
                        dx
                    },
                    x,
                    h,
                );
                // The PLL holds its input over the step: feed it the mean of
                // the PCC voltage at both ends (the mid-step angle), not the
                // start value, which would make it lag by omega h / 2.
                let v_end = clarke(grid.pcc_voltage(x));
                let v_mid = [0.5 * (v_start[0] + v_end[0]), 0.5 * (v_start[1] + v_end[1])];
                self.pll.step(&mut self.pll_state, v_mid[0], v_mid[1], h);
                grid.after_step(x, h);
                let next = sample(x);
                for i in 0..6 {
                    acc[i] += 0.5 * h * (prev[i] + next[i]);
                }
                prev = next;
            }
        }
        let mean = acc.map(|a| a / t_c);
        PeriodSummary {
            t,
            y,
            u,
            mean_i_o: [mean[0], mean[1]],
            mean_i_c: [mean[2], mean[3]],
            mean_power: [mean[4], mean[5]],
            clamped,
            steps,
        }
    }
}

/// A stiff grid vg cos(theta_g - k 2 pi / 3) at the PCC; theta_g is the
/// combined state's last entry (index [`DER_STATES`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffGrid {
    /// Amplitude (V).
    pub vg: f64,
    /// Frequency (rad/s).
    pub omega_g: f64,
}

/// Combined state size for the stiff grid: converter + theta_g.
pub const STIFF_STATES: usize = DER_STATES + 1;

impl GridSide<STIFF_STATES> for StiffGrid {
    fn pcc_voltage(&self, x: &[f64; STIFF_STATES]) -> [f64; 3] {
        balanced(self.vg, x[DER_STATES])
    }
    fn rhs(&self, _x: &[f64; STIFF_STATES], dx: &mut [f64; STIFF_STATES]) {
        dx[DER_STATES] = self.omega_g;
    }
}

//! Averaged dq model of the DER with the RLC filter of Fig. 1 and the grid
//! impedance, in the frame rotating at omega_s aligned with the converter
//! voltage v_c (real):
//!
//! ```text
//! L_c di_c/dt = -r_c i_c - j w L_c i_c + v_c - v_o
//! C_f dv_o/dt =          - j w C_f v_o + i_c - i_o
//! L_g di_o/dt = -r_g i_o - j w L_g i_o + v_o - vg e^{j delta}
//! d delta/dt  = omega_g - w
//! ```
//!
//! with w = omega_s. Input u = [v_c, omega_s] (the converter voltage takes the
//! place of the lumped model's v_s). As C_f -> 0 the capacitor carries no
//! current, i_c = i_o, and the model reduces to the lumped one with
//! r = r_c + r_g, L = L_c + L_g ([`FilteredModel::folded`]).

use super::{Input, State, OMEGA_S, V_S};
use crate::params::{FilterParams, PlantParams};
use faer::c64;
use std::ops::{Add, Div, Mul, Sub};

/// Number of states of the filtered model.
pub const N_FILTERED: usize = 7;
/// State [i_cd, i_cq, v_od, v_oq, i_od, i_oq, delta] (A, A, V, V, A, A, rad).
pub type FilteredState = [f64; N_FILTERED];

/// Index of i_cd (converter current, d) in [`FilteredState`].
pub const I_CD: usize = 0;
/// Index of i_cq.
pub const I_CQ: usize = 1;
/// Index of v_od (PCC voltage, d).
pub const V_OD: usize = 2;
/// Index of v_oq.
pub const V_OQ: usize = 3;
/// Index of i_od (output current, d).
pub const F_I_OD: usize = 4;
/// Index of i_oq.
pub const F_I_OQ: usize = 5;
/// Index of delta.
pub const F_DELTA: usize = 6;

/// Names and units of the filtered model's states, in vector order.
pub const FILTERED_STATES: [(&str, &str); N_FILTERED] = [
    ("i_cd", "A"),
    ("i_cq", "A"),
    ("v_od", "V"),
    ("v_oq", "V"),
    ("i_od", "A"),
    ("i_oq", "A"),
    ("delta", "rad"),
];

/// The filtered model: filter, grid impedance and the grid source.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilteredModel {
    /// r_c, L_c, C_f, r_g, L_g.
    pub filter: FilterParams,
    /// Grid voltage amplitude v_g (V).
    pub vg: f64,
    /// Grid frequency omega_g (rad/s).
    pub omega_g: f64,
}

impl FilteredModel {
    /// The model with the given filter and grid source (vg, omega_g of `grid`).
    pub fn new(filter: FilterParams, grid: &PlantParams) -> Self {
        Self {
            filter,
            vg: grid.vg,
            omega_g: grid.omega_g,
        }
    }

    /// The lumped parameters it folds into: r = r_c + r_g, L = L_c + L_g.
    pub fn folded(&self) -> PlantParams {
        PlantParams {
            l: self.filter.l_c + self.filter.l_g,
            r: self.filter.r_c + self.filter.r_g,
            vg: self.vg,
            omega_g: self.omega_g,
        }
    }

    /// The vector field.
    pub fn rhs(&self, x: &FilteredState, u: &Input) -> FilteredState {
        let FilterParams {
            r_c,
            l_c,
            c_f,
            r_g,
            l_g,
        } = self.filter;
        let w = u[OMEGA_S];
        let v_c = u[V_S];
        let (s, c) = x[F_DELTA].sin_cos();
        [
            (-r_c * x[I_CD] + v_c - x[V_OD]) / l_c + w * x[I_CQ],
            (-r_c * x[I_CQ] - x[V_OQ]) / l_c - w * x[I_CD],
            (x[I_CD] - x[F_I_OD]) / c_f + w * x[V_OQ],
            (x[I_CQ] - x[F_I_OQ]) / c_f - w * x[V_OD],
            (-r_g * x[F_I_OD] + x[V_OD] - self.vg * c) / l_g + w * x[F_I_OQ],
            (-r_g * x[F_I_OQ] + x[V_OQ] - self.vg * s) / l_g - w * x[F_I_OD],
            self.omega_g - w,
        ]
    }

    /// The measured output in the lumped model's coordinates: [i_od, i_oq, delta].
    pub fn output(x: &FilteredState) -> State {
        [x[F_I_OD], x[F_I_OQ], x[F_DELTA]]
    }

    /// A state whose output is exactly `y` = [i_od, i_oq, delta], with the PCC
    /// voltage and the converter current of the sinusoidal steady state at
    /// frequency `omega` for that output current: v_o = vg e^{j delta} + Z_g i_o,
    /// i_c = i_o + j omega C_f v_o. It is the model's steady state when y is one.
    pub fn state_from_output(&self, y: &State, omega: f64) -> FilteredState {
        let f = self.filter;
        let i_o = c64::new(y[0], y[1]);
        let v_g = c64::new(self.vg * y[2].cos(), self.vg * y[2].sin());
        let z_g = c64::new(f.r_g, omega * f.l_g);
        let v_o = v_g.add(z_g.mul(i_o));
        let i_c = i_o.add(c64::new(0.0, omega * f.c_f).mul(v_o));
        [i_c.re, i_c.im, v_o.re, v_o.im, i_o.re, i_o.im, y[2]]
    }

    /// The sinusoidal steady state for constant input u and angle delta, from
    /// the phasor circuit at frequency omega_s (exact when omega_s = omega_g,
    /// where delta stays constant).
    pub fn steady_state(&self, u: &Input, delta: f64) -> FilteredState {
        let f = self.filter;
        let w = u[OMEGA_S];
        let z_c = c64::new(f.r_c, w * f.l_c);
        let z_g = c64::new(f.r_g, w * f.l_g);
        let y_f = c64::new(0.0, w * f.c_f);
        let one = c64::new(1.0, 0.0);
        let v_c = c64::new(u[V_S], 0.0);
        let v_g = c64::new(self.vg * delta.cos(), self.vg * delta.sin());
        let num = v_c.div(z_c).add(v_g.div(z_g));
        let den = one.div(z_c).add(one.div(z_g)).add(y_f);
        let v_o = num.div(den);
        let i_c = v_c.sub(v_o).div(z_c);
        let i_o = v_o.sub(v_g).div(z_g);
        [i_c.re, i_c.im, v_o.re, v_o.im, i_o.re, i_o.im, delta]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::rk4::rk4_step;
    use crate::plant::LumpedModel;

    #[test]
    fn steady_state_is_an_equilibrium_of_the_ode() {
        let m = FilteredModel::new(FilterParams::default(), &PlantParams::default());
        let u = [419.343, 377.0];
        let x = m.steady_state(&u, -0.13);
        let dx = m.rhs(&x, &u);
        for (i, d) in dx.iter().enumerate() {
            assert!(d.abs() < 1e-6, "state {i}: derivative {d}");
        }
    }

    #[test]
    fn state_from_output_reproduces_the_steady_state() {
        let m = FilteredModel::new(FilterParams::default(), &PlantParams::default());
        let u = [419.343, 377.0];
        let ss = m.steady_state(&u, -0.13);
        let back = m.state_from_output(&FilteredModel::output(&ss), 377.0);
        for i in 0..N_FILTERED {
            assert!(
                (back[i] - ss[i]).abs() < 1e-9 * ss[i].abs().max(1.0),
                "state {i}"
            );
        }
    }

    /// Max deviation of i_o between the filtered model and the folded lumped
    /// model after a step of v_s, both started at their own steady state.
    fn fold_error(c_f: f64) -> (f64, f64) {
        let grid = PlantParams::default();
        let filter = FilterParams {
            c_f,
            ..FilterParams::default()
        };
        let fm = FilteredModel::new(filter, &grid);
        let lm = LumpedModel::new(fm.folded());
        let delta = -0.131_473;
        let u0 = [419.343, grid.omega_g];
        let u1 = [429.343, grid.omega_g];
        let mut xf = fm.steady_state(&u0, delta);
        let ss_l = lm.steady_state_currents(&u0, delta);
        let mut xl = [ss_l[0], ss_l[1], delta];
        let h = 2e-6;
        // Compare 0.5 ms window means: the slow transient, without the LC
        // ringing (near 20 kHz at C_f = 0.1 uF, barely damped).
        let window = 250;
        let (mut err, mut swing) = (0.0f64, 0.0f64);
        let i0 = xl[0];
        let (mut sf, mut sl) = ([0.0; 2], [0.0; 2]);
        for k in 1..=10_000 {
            xf = rk4_step(|x| fm.rhs(x, &u1), &xf, h);
            xl = rk4_step(|x| lm.rhs(x, &u1), &xl, h);
            let yf = FilteredModel::output(&xf);
            for i in 0..2 {
                sf[i] += yf[i];
                sl[i] += xl[i];
            }
            if k % window == 0 {
                for i in 0..2 {
                    err = err.max((sf[i] - sl[i]).abs() / window as f64);
                }
                swing = swing.max((sl[0] / window as f64 - i0).abs());
                sf = [0.0; 2];
                sl = [0.0; 2];
            }
        }
        (err, swing)
    }

    #[test]
    fn lumped_model_is_the_small_filter_limit() {
        // A 10 V step of v_s moves i_od by about 2.8 A over 20 ms in both models.
        let (e_small, swing) = fold_error(1e-7);
        let (e_mid, _) = fold_error(1e-6);
        assert!(swing > 1.0, "the step must excite the currents: {swing}");
        assert!(e_small < 0.01 * swing, "error {e_small} vs swing {swing}");
        // The discrepancy shrinks with C_f: the lumped model is the limit.
        assert!(e_small < 0.2 * e_mid, "{e_small} vs {e_mid}");
    }
}

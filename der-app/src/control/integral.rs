//! State feedback with integral action: u = ue + K (y - xe) + K_i z, where
//! z integrates the current errors, z' = i_ref - i (sampled: forward Euler
//! every controller period). The gains come from the augmented data-driven
//! design ([`crate::design::integral`]).
//!
//! Anti-windup: conditional integration (clamping). When the command falls
//! outside the configured input limits (`[limits]`; the simulator clips
//! it), the integrators are frozen for that sample if their step would push
//! a clipped input further out; they integrate as soon as the input is back
//! inside its range or the error reverses. Without limits this is the plain
//! integrator. A set-point change keeps z (bumpless: the feed-forward (xe,
//! ue) moves, the integrators carry what the model misses).

use crate::equilibrium::{self, Equilibrium};
use crate::params::{Limits, PlantParams, SetPoint};
use crate::plant::{Input, State, N_STATES};
use crate::sim::{Controller, Gain, IntegralGain, SimError};

/// How the integrators behave when an input saturates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AntiWindup {
    /// Always integrate (for comparison: the integrators wind up).
    None,
    /// Freeze the integrators while their step pushes a clipped input
    /// further out (conditional integration).
    Conditional,
}

/// u = ue + K (y - xe) + K_i z with z' = i_ref - i.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegralFeedback {
    /// Nominal plant parameters, used for the equilibrium of new set-points.
    pub nominal: PlantParams,
    /// Current operating point (its xe1, xe2 are the current references).
    pub target: Equilibrium,
    /// The state gain K.
    pub gain: Gain,
    /// The integral gain K_i.
    pub integral_gain: IntegralGain,
    /// Controller period (s): the integrator's step.
    pub period: f64,
    /// The input limits the simulator clips to.
    pub limits: Limits,
    /// The anti-windup scheme.
    pub anti_windup: AntiWindup,
    /// The integrals of the current errors (A s).
    z: [f64; 2],
    /// Largest |z| seen (A s), for reports and tests.
    peak: f64,
    /// Samples at which the integrators were frozen.
    frozen: usize,
}

impl IntegralFeedback {
    /// A controller at `target` with z = 0.
    pub fn new(
        nominal: PlantParams,
        target: Equilibrium,
        gain: Gain,
        integral_gain: IntegralGain,
        period: f64,
        limits: Limits,
    ) -> Self {
        IntegralFeedback {
            nominal,
            target,
            gain,
            integral_gain,
            period,
            limits,
            anti_windup: AntiWindup::Conditional,
            z: [0.0; 2],
            peak: 0.0,
            frozen: 0,
        }
    }

    /// The integrator states (A s).
    pub fn integrals(&self) -> [f64; 2] {
        self.z
    }

    /// The largest |z_i| over the run so far (A s).
    pub fn peak_integral(&self) -> f64 {
        self.peak
    }

    /// Samples at which anti-windup froze the integrators.
    pub fn frozen_samples(&self) -> usize {
        self.frozen
    }

    /// The command for measurement y with the present integrals.
    pub fn command(&self, y: &State) -> Input {
        let mut u = self.target.ue;
        for (i, ui) in u.iter_mut().enumerate() {
            for j in 0..N_STATES {
                *ui += self.gain[i][j] * (y[j] - self.target.xe[j]);
            }
            for j in 0..2 {
                *ui += self.integral_gain[i][j] * self.z[j];
            }
        }
        u
    }
}

impl Controller for IntegralFeedback {
    fn update(&mut self, _t: f64, y: &State) -> Input {
        let u = self.command(y);
        let dz = [
            self.period * (self.target.xe[0] - y[0]),
            self.period * (self.target.xe[1] - y[1]),
        ];
        let frozen = self.anti_windup == AntiWindup::Conditional
            && u.iter()
                .zip([self.limits.v_s, self.limits.omega_s])
                .enumerate()
                .any(|(i, (v, lim))| {
                    let du = self.integral_gain[i][0] * dz[0] + self.integral_gain[i][1] * dz[1];
                    matches!(lim, Some([lo, hi]) if (*v > hi && du > 0.0) || (*v < lo && du < 0.0))
                });
        if frozen {
            self.frozen += 1;
        } else {
            self.z = [self.z[0] + dz[0], self.z[1] + dz[1]];
            self.peak = self.peak.max(self.z[0].abs()).max(self.z[1].abs());
        }
        u
    }

    fn set_point(&mut self, t: f64, sp: SetPoint) -> Result<(), SimError> {
        self.target = equilibrium::from_currents(&self.nominal, sp.i_d, sp.i_q)
            .map_err(|source| SimError::Equilibrium { t, source })?;
        Ok(())
    }
}

/// Either feedback law, for code that runs a designed gain with or without
/// integral action.
#[derive(Debug, Clone, PartialEq)]
pub enum Feedback {
    /// u = ue + K (y - xe).
    Plain(crate::sim::StateFeedback),
    /// u = ue + K (y - xe) + K_i z.
    Integral(IntegralFeedback),
}

impl Controller for Feedback {
    fn update(&mut self, t: f64, y: &State) -> Input {
        match self {
            Feedback::Plain(c) => c.update(t, y),
            Feedback::Integral(c) => c.update(t, y),
        }
    }

    fn set_point(&mut self, t: f64, sp: SetPoint) -> Result<(), SimError> {
        match self {
            Feedback::Plain(c) => c.set_point(t, sp),
            Feedback::Integral(c) => c.set_point(t, sp),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn controller(limits: Limits) -> IntegralFeedback {
        let p = PlantParams::default();
        let eq = equilibrium::from_currents(&p, 15.0, 10.0).expect("eq");
        IntegralFeedback::new(
            p,
            eq,
            [[0.0; 3]; 2],
            [[100.0, 0.0], [0.0, 0.0]],
            1e-4,
            limits,
        )
    }

    #[test]
    fn integrates_the_current_error_and_adds_k_i_z() {
        let mut c = controller(Limits::default());
        let y = [14.0, 10.0, c.target.xe[2]];
        let u0 = c.update(0.0, &y);
        assert_eq!(u0, c.target.ue, "z starts at zero");
        c.update(1e-4, &y);
        // two samples of e = 1 A: z = 2e-4 A s
        assert!((c.integrals()[0] - 2e-4).abs() < 1e-15);
        let u = c.command(&y);
        assert!((u[0] - (c.target.ue[0] + 100.0 * 2e-4)).abs() < 1e-12);
    }

    #[test]
    fn conditional_integration_stops_windup_at_the_limit() {
        let limits = Limits {
            v_s: Some([0.0, 400.0]),
            omega_s: None,
        };
        // ue1 = 419 V is above the limit: every command is clipped, and a
        // positive current error would push v_s further up.
        let y = |c: &IntegralFeedback| [c.target.xe[0] - 1.0, c.target.xe[1], c.target.xe[2]];
        let mut c = controller(limits);
        for k in 0..1000 {
            let yk = y(&c);
            c.update(k as f64 * 1e-4, &yk);
        }
        assert_eq!(c.integrals(), [0.0, 0.0]);
        assert_eq!(c.frozen_samples(), 1000);
        let mut w = controller(limits);
        w.anti_windup = AntiWindup::None;
        for k in 0..1000 {
            let yk = y(&w);
            w.update(k as f64 * 1e-4, &yk);
        }
        assert!((w.integrals()[0] - 0.1).abs() < 1e-9, "{:?}", w.integrals());
        // An error of the other sign brings v_s back: integration resumes.
        let mut c = controller(limits);
        let yk = [c.target.xe[0] + 1.0, c.target.xe[1], c.target.xe[2]];
        c.update(0.0, &yk);
        assert!(c.integrals()[0] < 0.0);
    }
}

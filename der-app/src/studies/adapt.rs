//! Online re-design when the grid changes (`der adapt`): the paper's stated
//! aim of re-designing K from fresh data when parameters change.
//!
//! Plant: the lumped model, eqs. (1)-(3), simulated by [`crate::sim`] with
//! its parameter events. "The grid inductance" is the grid side L_g of the
//! folded L = L_c + L_g (config.filter), so `lg-x2` sets L' = L + L_g.
//!
//! ```text
//! t = 0          the DER runs u = ue + K0 (x - xe), K0 designed from the
//!                configured data experiment (nominal plant), (xe, ue) from the
//!                nominal model for the current set-point
//! t_c            the grid changes (the controller is not told)
//! t_c + delay    scheduled re-design: operating point (x_bar, u_bar) = means
//!                of y and u over the last 10 ms; for one data window of
//!                config.experiment (T samples, slots of stride h: 0.1 s by
//!                default) the input is u_bar + the experiment's excitation
//!                (open loop, held per slot, as in `der collect`); derivatives
//!                by the configured estimator from the raw samples
//!  window end    design(X1, X0, U0) (decay + gain limit, reduction pass on);
//!                the input stays at u_bar for the design latency
//!  switch        if the new K is certified (LMI check and remainder bound
//!                consistent) u = ue + K1 (x - xe) + b(t) with (xe, ue) of the
//!                set-point from the window's least-squares fit
//!                ([`DataEquilibrium`]), otherwise back to K0 and the nominal
//!                map with the same b(t): b(t) = b0 exp(-(t - t_s) / tau) with
//!                b0 = u_bar - (ue + K (x(t_s) - xe)), so the input does not
//!                jump at the switch (bumpless) and the offset fades in tau
//! t_step         a set-point step (both runs) to compare the dynamics
//! ```
//!
//! The run with the fixed K0 has the same change and step, no window. No
//! change detector is modelled: the re-design time is scheduled (the DER is
//! told, e.g. by the operator). Analytic A, B of the changed plant are used
//! only to report eig(A + B K) (validation), never by the controller.

use crate::control::integral::IntegralFeedback;
use crate::control::{VectorControl, VectorSettings};
use crate::data::derivative::{central, SavitzkyGolay};
use crate::data::experiment::{excitation, DesignData};
use crate::data::{DataSet, Matrix, Sample};
use crate::design::{design, DesignOptions, DesignOutcome};
use crate::equilibrium::{self, Equilibrium};
use crate::params::{Config, EventSpec, PlantParam, PlantParams, SetPoint};
use crate::plant::{Input, LumpedModel, State, N_INPUTS, N_STATES};
use crate::report::figures::comparison_figure;
use crate::report::{format, ReportError, ReportWriter, Table};
use crate::sim::{Controller, Gain, PlantKind, SimError, SimStatus, StateFeedback, Trajectory};
use crate::validate::{
    closed_loop_eigenvalues, validate_controller, Comparison, Start, ValidationReport,
    ValidationScenario,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::time::Instant;

/// Why an adapt study could not run.
#[derive(Debug, thiserror::Error)]
pub enum AdaptError {
    /// Bad settings.
    #[error("{0}")]
    Settings(String),
    /// The study could not go on (no gain, a controller refused its settings).
    #[error("{0}")]
    Study(String),
    /// The configuration is invalid.
    #[error(transparent)]
    Config(#[from] crate::params::ConfigError),
    /// The data experiment failed.
    #[error(transparent)]
    Experiment(#[from] crate::data::experiment::ExperimentError),
    /// A design failed.
    #[error(transparent)]
    Design(#[from] crate::design::DesignError),
    /// A set-point has no equilibrium.
    #[error(transparent)]
    Equilibrium(#[from] crate::equilibrium::EquilibriumError),
    /// A closed-loop run failed.
    #[error(transparent)]
    Validate(#[from] crate::validate::ValidateError),
    /// Writing the report failed.
    #[error(transparent)]
    Report(#[from] ReportError),
}

/// A change of the grid during the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GridChange {
    /// L_g multiplied by the factor (a weaker grid).
    Inductance {
        /// L_g' / L_g.
        factor: f64,
    },
    /// The grid voltage sags to `pu` of its nominal value.
    VoltageSag {
        /// vg' / vg.
        pu: f64,
    },
    /// The resistance r drifts (e.g. heating): r' = factor r.
    Resistance {
        /// r' / r.
        factor: f64,
    },
    /// The grid frequency steps by `hz`: omega_g' = omega_g + 2 pi hz.
    Frequency {
        /// The step (Hz).
        hz: f64,
    },
}

impl std::str::FromStr for GridChange {
    type Err = String;
    /// `lg-x<F>` (e.g. lg-x2, lg-x4), `vg-sag` (0.85 pu) / `vg-sag:<PU>`,
    /// `r-x<F>` (e.g. r-x1.5: r + 50 %) or `fg-step:<HZ>` (e.g. fg-step:0.5).
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || {
            format!(
                "unknown grid change `{s}` (expected lg-x<FACTOR>, e.g. lg-x2, vg-sag[:PU], \
                 r-x<FACTOR>, e.g. r-x1.5, or fg-step:<HZ>, e.g. fg-step:0.5)"
            )
        };
        if let Some(f) = s.strip_prefix("r-x") {
            let factor: f64 = f.parse().map_err(|_| bad())?;
            if !(factor.is_finite() && factor > 0.0) {
                return Err(format!("`{s}`: the factor must be a positive number"));
            }
            return Ok(GridChange::Resistance { factor });
        }
        if let Some(f) = s.strip_prefix("fg-step:") {
            let hz: f64 = f.parse().map_err(|_| bad())?;
            if !(hz.is_finite() && hz.abs() <= 5.0) {
                return Err(format!("`{s}`: the step must be within +-5 Hz"));
            }
            return Ok(GridChange::Frequency { hz });
        }
        if let Some(f) = s.strip_prefix("lg-x") {
            let factor: f64 = f.parse().map_err(|_| bad())?;
            if !(factor.is_finite() && factor > 0.0) {
                return Err(format!("`{s}`: the factor must be a positive number"));
            }
            return Ok(GridChange::Inductance { factor });
        }
        if s == "vg-sag" {
            return Ok(GridChange::VoltageSag { pu: 0.85 });
        }
        if let Some(p) = s.strip_prefix("vg-sag:") {
            let pu: f64 = p.parse().map_err(|_| bad())?;
            if !(pu.is_finite() && pu > 0.0 && pu <= 1.5) {
                return Err(format!("`{s}`: the voltage must be in (0, 1.5] pu"));
            }
            return Ok(GridChange::VoltageSag { pu });
        }
        Err(bad())
    }
}

impl GridChange {
    /// A short label.
    pub fn label(&self) -> String {
        match self {
            GridChange::Inductance { factor } => format!("L_g x {factor}"),
            GridChange::VoltageSag { pu } => format!("v_g sag to {pu} pu"),
            GridChange::Resistance { factor } => format!("r x {factor}"),
            GridChange::Frequency { hz } => format!("f_g step {hz:+} Hz"),
        }
    }

    /// A file-name stem.
    pub fn stem(&self) -> String {
        match self {
            GridChange::Inductance { factor } => format!("lg_x{factor}"),
            GridChange::VoltageSag { pu } => format!("vg_sag_{pu}"),
            GridChange::Resistance { factor } => format!("r_x{factor}"),
            GridChange::Frequency { hz } => format!("fg_step_{hz}"),
        }
        .replace('.', "p")
        .replace('-', "m")
    }

    /// The lumped parameters after the change (L' = L + (F - 1) L_g, vg' = pu vg,
    /// r' = F r, omega_g' = omega_g + 2 pi hz).
    pub fn changed(&self, cfg: &Config) -> PlantParams {
        let mut p = cfg.plant;
        match *self {
            GridChange::Inductance { factor } => p.l += (factor - 1.0) * cfg.filter.l_g,
            GridChange::VoltageSag { pu } => p.vg *= pu,
            GridChange::Resistance { factor } => p.r *= factor,
            GridChange::Frequency { hz } => p.omega_g += 2.0 * std::f64::consts::PI * hz,
        }
        p
    }

    /// The simulation event at time t.
    pub fn event(&self, t: f64, cfg: &Config) -> EventSpec {
        let p = self.changed(cfg);
        match self {
            GridChange::Inductance { .. } => EventSpec::Parameter {
                t,
                name: PlantParam::L,
                value: p.l,
            },
            GridChange::VoltageSag { .. } => EventSpec::Parameter {
                t,
                name: PlantParam::Vg,
                value: p.vg,
            },
            GridChange::Resistance { .. } => EventSpec::Parameter {
                t,
                name: PlantParam::R,
                value: p.r,
            },
            GridChange::Frequency { .. } => EventSpec::Parameter {
                t,
                name: PlantParam::OmegaG,
                value: p.omega_g,
            },
        }
    }
}

/// The timeline and design settings of a study.
#[derive(Debug, Clone)]
pub struct AdaptSettings {
    /// Time of the grid change t_c (s).
    pub t_change: f64,
    /// From the change to the start of the data window (s).
    pub delay: f64,
    /// Simulated time allowed for the design (input held at u_bar) (s).
    pub latency: f64,
    /// Decay time of the bumpless offset b(t) (s).
    pub tau: f64,
    /// Set-point step after the switch: time (s) and new current references.
    pub step: (f64, SetPoint),
    /// End of the run (s).
    pub duration: f64,
    /// The program of both designs.
    pub options: DesignOptions,
}

impl Default for AdaptSettings {
    fn default() -> Self {
        AdaptSettings {
            t_change: 0.2,
            delay: 0.1,
            latency: 0.05,
            tau: 0.02,
            step: (
                0.65,
                SetPoint {
                    i_d: 20.0,
                    i_q: 5.0,
                },
            ),
            duration: 0.95,
            options: DesignOptions {
                dr: ADAPT_DR,
                ..crate::studies::limited_design_options()
            },
        }
    }
}

/// DR = dr E of both designs of the study (A/s). With the default dr = 1
/// the data falsify the bound (the nominal data need dr >= 57, the windows
/// after L_g x 2 and x 4 about 39 and 30), so no K would be certified.
pub const ADAPT_DR: f64 = 100.0;

/// The equilibrium map estimated from the window: the least-squares fit
/// X1 ~ A_hat X0 + B_hat U0 around (x_bar, u_bar), then for a set-point
/// (i_d, i_q) the (delta, v_s, omega_s) that make A_hat x~ + B_hat u~ = 0.
/// The fit supplies the feed-forward only; K comes from the LMI.
#[derive(Debug, Clone, PartialEq)]
pub struct DataEquilibrium {
    /// The operating point of the window.
    pub operating_point: Equilibrium,
    /// A_hat (3 x 3).
    pub a: [[f64; 3]; 3],
    /// B_hat (3 x 2).
    pub b: [[f64; 2]; 3],
}

impl DataEquilibrium {
    /// The fit from the window's data matrices (None: [X0; U0] rank deficient).
    pub fn fit(op: Equilibrium, data: &DesignData) -> Option<Self> {
        use faer::linalg::solvers::Solve;
        let t = data.x0.cols;
        let w = faer::Mat::<f64>::from_fn(5, t, |i, k| {
            if i < 3 {
                data.x0.get(i, k)
            } else {
                data.u0.get(i - 3, k)
            }
        });
        let x1t = faer::Mat::<f64>::from_fn(t, 3, |k, i| data.x1.get(i, k));
        let gram = &w * w.transpose();
        let rhs = &w * &x1t;
        let theta = gram.partial_piv_lu().solve(&rhs);
        let mut a = [[0.0; 3]; 3];
        let mut b = [[0.0; 2]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = theta[(j, i)];
            }
            for j in 0..2 {
                b[i][j] = theta[(3 + j, i)];
            }
        }
        let finite = a
            .iter()
            .flatten()
            .chain(b.iter().flatten())
            .all(|v| v.is_finite());
        finite.then_some(DataEquilibrium {
            operating_point: op,
            a,
            b,
        })
    }

    /// The estimated equilibrium for current set-points (None: singular).
    pub fn equilibrium(&self, sp: SetPoint) -> Option<Equilibrium> {
        use faer::linalg::solvers::Solve;
        let (xb, ub) = (self.operating_point.xe, self.operating_point.ue);
        let di = [sp.i_d - xb[0], sp.i_q - xb[1]];
        let m = faer::Mat::<f64>::from_fn(3, 3, |i, j| match j {
            0 => self.a[i][2],
            _ => self.b[i][j - 1],
        });
        let rhs =
            faer::Mat::<f64>::from_fn(3, 1, |i, _| -(self.a[i][0] * di[0] + self.a[i][1] * di[1]));
        let z = m.partial_piv_lu().solve(&rhs);
        let z = [z[(0, 0)], z[(1, 0)], z[(2, 0)]];
        z.iter().all(|v| v.is_finite()).then_some(Equilibrium {
            xe: [sp.i_d, sp.i_q, xb[2] + z[0]],
            ue: [ub[0] + z[1], ub[1] + z[2]],
        })
    }
}

/// One re-design from the window.
#[derive(Debug, Clone)]
pub struct Redesign {
    /// Window start and end (s).
    pub window: [f64; 2],
    /// The operating point (x_bar, u_bar) the data are taken around.
    pub operating_point: Equilibrium,
    /// What the design found (K, verdict, eig with the changed plant's A, B
    /// at the operating point).
    pub outcome: DesignOutcome,
    /// Wall time of `design()` measured around the call (s).
    pub design_time: f64,
    /// Time the gain was switched (s), and whether the new K was taken.
    pub switched_at: f64,
    /// The new K was certified and switched in.
    pub accepted: bool,
    /// b0 of the bumpless transfer.
    pub bump: Input,
    /// The equilibrium map fitted on the window (used after the switch).
    pub map: Option<DataEquilibrium>,
}

/// What the adaptive controller is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// u = ue + K (x - xe) (+ b(t) after a switch).
    Feedback,
    /// Collecting the data window from time `t0`.
    Collecting { t0: f64 },
    /// Holding u_bar until `until` (the design latency).
    Holding { until: f64 },
}

/// The DER's controller with the online re-design.
#[derive(Debug, Clone)]
pub struct AdaptiveController {
    cfg: Config,
    /// The plant after the change (validation only: eig of A + B K).
    changed: PlantParams,
    options: DesignOptions,
    settings: AdaptSettings,
    /// The feedback in force (nominal equilibrium map, gain).
    pub feedback: StateFeedback,
    phase: Phase,
    recent: std::collections::VecDeque<(State, Input)>,
    raw: Vec<State>,
    u_dev: Vec<Input>,
    u_bar: Input,
    x_bar: State,
    bump: (f64, Input),
    /// The re-design, once done.
    pub redesign: Option<Redesign>,
    /// A failure of the design call (the old K is kept).
    pub error: Option<String>,
}

const RECENT: f64 = 0.01;

impl AdaptiveController {
    fn new(
        cfg: &Config,
        changed: PlantParams,
        settings: &AdaptSettings,
        k0: Gain,
        eq: Equilibrium,
    ) -> Self {
        AdaptiveController {
            cfg: cfg.clone(),
            changed,
            options: settings.options.clone(),
            settings: settings.clone(),
            feedback: StateFeedback {
                nominal: cfg.plant,
                target: eq,
                gain: Some(k0),
            },
            phase: Phase::Feedback,
            recent: Default::default(),
            raw: Vec::new(),
            u_dev: Vec::new(),
            u_bar: eq.ue,
            x_bar: eq.xe,
            bump: (0.0, [0.0; 2]),
            redesign: None,
            error: None,
        }
    }

    fn ts(&self) -> f64 {
        self.cfg.simulation.controller_period
    }

    fn feedback_input(&mut self, t: f64, y: &State) -> Input {
        let mut u = self.feedback.update(t, y);
        let (t_s, b0) = self.bump;
        if t >= t_s {
            let f = (-(t - t_s) / self.settings.tau).exp();
            for i in 0..N_INPUTS {
                u[i] += b0[i] * f;
            }
        }
        u
    }

    /// Build the data set of the window and design K.
    fn finish_window(&mut self, t0: f64, t: f64) {
        let x = &self.cfg.experiment;
        let offset = x.stride / 2;
        let channels: Vec<Vec<f64>> = (0..N_STATES)
            .map(|i| self.raw.iter().map(|s| s[i]).collect())
            .collect();
        let sg = match x.derivative {
            crate::params::DerivativeMethod::SavitzkyGolay => {
                match SavitzkyGolay::new(x.sg_window, x.sg_order) {
                    Ok(f) => Some(f),
                    Err(e) => {
                        self.error = Some(format!("experiment.sg_window: {e}"));
                        return;
                    }
                }
            }
            _ => None,
        };
        let mut samples = Vec::with_capacity(x.samples);
        let integral = x.derivative == crate::params::DerivativeMethod::Integral;
        if integral {
            let inputs: Vec<Input> = self
                .u_dev
                .iter()
                .take(x.samples)
                .map(|d| [self.u_bar[0] + d[0], self.u_bar[1] + d[1]])
                .collect();
            match crate::data::integral::integral_samples(
                &self.raw,
                &inputs,
                x.stride,
                x.h,
                &self.x_bar,
            ) {
                Some(mut s) => {
                    for sample in &mut s {
                        sample.t += t0;
                    }
                    samples = s;
                }
                None => {
                    self.error = Some("the online data window is shorter than its slots".into());
                    return;
                }
            }
        }
        for (k, d) in self
            .u_dev
            .iter()
            .enumerate()
            .take(x.samples)
            .filter(|_| !integral)
        {
            let j = k * x.stride + offset;
            let mut dx = [f64::NAN; N_STATES];
            for (i, v) in dx.iter_mut().enumerate() {
                let est = match &sg {
                    Some(f) => f.apply(&channels[i], j, x.h),
                    None => central(&channels[i], j, x.h),
                };
                *v = est.unwrap_or(f64::NAN);
            }
            samples.push(Sample {
                t: t0 + j as f64 * x.h,
                x: self.raw[j],
                u: [self.u_bar[0] + d[0], self.u_bar[1] + d[1]],
                dx,
            });
        }
        let op = Equilibrium {
            xe: self.x_bar,
            ue: self.u_bar,
        };
        let set = DataSet {
            equilibrium: op,
            meta: Vec::new(),
            samples,
        };
        let m = set.design_matrices();
        let (a, b) = LumpedModel::new(self.changed).linearize(&op.xe, &op.ue);
        let data = DesignData {
            equilibrium: op,
            x1: m.x1,
            x0: m.x0,
            u0: m.u0,
            a: Matrix::from_rows(&a),
            b: Matrix::from_rows(&b),
        };
        let start = Instant::now();
        let outcome = design(&data, &self.options);
        let design_time = start.elapsed().as_secs_f64();
        let map = DataEquilibrium::fit(op, &data);
        match outcome {
            Ok(o) => {
                self.redesign = Some(Redesign {
                    window: [t0, t],
                    operating_point: op,
                    map,
                    accepted: o.not_falsified && o.k.is_some(),
                    outcome: o,
                    design_time,
                    switched_at: t + self.settings.latency,
                    bump: [0.0; 2],
                });
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }
}

impl Controller for AdaptiveController {
    fn update(&mut self, t: f64, y: &State) -> Input {
        let ts = self.ts();
        let start = self.settings.t_change + self.settings.delay;
        match self.phase {
            Phase::Feedback => {
                if self.redesign.is_none() && self.error.is_none() && t >= start - 0.5 * ts {
                    // Operating point: means over the last 10 ms.
                    let n = self.recent.len().max(1) as f64;
                    let mut xb = [0.0; N_STATES];
                    let mut ub = [0.0; N_INPUTS];
                    for (xs, us) in &self.recent {
                        for i in 0..N_STATES {
                            xb[i] += xs[i] / n;
                        }
                        for i in 0..N_INPUTS {
                            ub[i] += us[i] / n;
                        }
                    }
                    self.x_bar = xb;
                    self.u_bar = ub;
                    let mut rng = ChaCha8Rng::seed_from_u64(self.cfg.experiment.seed);
                    self.u_dev = excitation(&self.cfg, &mut rng);
                    self.raw.clear();
                    self.phase = Phase::Collecting { t0: t };
                    return self.update(t, y);
                }
                let u = self.feedback_input(t, y);
                self.recent.push_back((*y, u));
                while self.recent.len() as f64 > (RECENT / ts).round().max(1.0) {
                    self.recent.pop_front();
                }
                u
            }
            Phase::Collecting { t0 } => {
                let x = &self.cfg.experiment;
                let per_h = (x.h / ts).round().max(1.0) as usize;
                let m = ((t - t0) / ts).round() as usize;
                let n_raw = x.samples * x.stride + 1;
                if m.is_multiple_of(per_h) && m / per_h == self.raw.len() {
                    self.raw.push(*y);
                }
                if self.raw.len() >= n_raw {
                    self.finish_window(t0, t);
                    let until = self
                        .redesign
                        .as_ref()
                        .map_or(t + self.settings.latency, |r| r.switched_at);
                    self.phase = Phase::Holding { until };
                    return self.update(t, y);
                }
                let slot = (m / (per_h * x.stride)).min(self.u_dev.len().saturating_sub(1));
                let d = self.u_dev.get(slot).copied().unwrap_or([0.0; 2]);
                [self.u_bar[0] + d[0], self.u_bar[1] + d[1]]
            }
            Phase::Holding { until } => {
                if t < until - 0.5 * ts {
                    return self.u_bar;
                }
                if let Some(r) = &mut self.redesign {
                    if r.accepted {
                        self.feedback.gain = r.outcome.k;
                        let sp = SetPoint {
                            i_d: self.feedback.target.xe[0],
                            i_q: self.feedback.target.xe[1],
                        };
                        if let Some(eq) = r.map.as_ref().and_then(|m| m.equilibrium(sp)) {
                            self.feedback.target = eq;
                        }
                    }
                    r.switched_at = t;
                }
                // Bumpless: b0 makes the input at the switch equal u_bar.
                let u_fb = self.feedback.update(t, y);
                let b0 = [self.u_bar[0] - u_fb[0], self.u_bar[1] - u_fb[1]];
                self.bump = (t, b0);
                if let Some(r) = &mut self.redesign {
                    r.bump = b0;
                }
                self.phase = Phase::Feedback;
                self.feedback_input(t, y)
            }
        }
    }

    fn set_point(&mut self, t: f64, sp: SetPoint) -> Result<(), SimError> {
        let fitted = self
            .redesign
            .as_ref()
            .filter(|r| r.accepted && t >= r.switched_at)
            .and_then(|r| r.map.as_ref())
            .and_then(|m| m.equilibrium(sp));
        match fitted {
            Some(eq) => {
                self.feedback.target = eq;
                Ok(())
            }
            None => self.feedback.set_point(t, sp),
        }
    }
}

/// One run's figures.
#[derive(Debug, Clone)]
pub struct RunFigures {
    /// Status.
    pub status: SimStatus,
    /// eig(A' + B' K) of the changed plant at the set-point's equilibrium for
    /// the K in force after the switch (or K0); with integral action the
    /// augmented eig(A_a' + B_a' [K K_i]); None for vector control.
    pub eigenvalues: Option<Vec<faer::c64>>,
    /// Time from the change until the currents stay within 2 % of max |xe|
    /// of the value they reach before the window (s).
    pub settling_after_change: Option<f64>,
    /// RMS current error (A) over the 0.1 s before the change.
    pub rms_before: f64,
    /// RMS current error (A) from the switch to the set-point step.
    pub rms_after: f64,
    /// Mean |i - i*| (A) over the last 20 ms before the set-point step.
    pub steady_after: f64,
    /// 2 % settling of the set-point step (s).
    pub step_settling: Option<f64>,
    /// Largest overshoot of the step (%).
    pub step_overshoot: Option<f64>,
}

/// The controllers of the comparison, in table order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contender {
    /// u = ue + K0 (x - xe), K0 from the nominal data.
    Fixed,
    /// u = ue + K x~ + K_i z, from the nominal data, augmented design.
    Integral,
    /// K0, then K re-designed from a data window after the change.
    Redesign,
    /// dq vector control at the standard tuning ([`STANDARD_BANDWIDTH`]).
    Vector,
}

/// The current-loop bandwidth of the vector-control baseline (rad/s):
/// 2 pi x 100 Hz, Kp = L wc, Ki = r wc (about 6 ms settling), a usual
/// tuning for a 10 kHz current controller.
pub const STANDARD_BANDWIDTH: f64 = 2.0 * std::f64::consts::PI * 100.0;

/// The integral-action design of the study: certified with the bound
/// derived from the priors (the certificate levels of `der design`).
#[derive(Debug, Clone)]
pub struct IntegralDesign {
    /// The certificate (level, bound, outcome with K and K_i).
    pub certificate: crate::design::certify::Certificate,
    /// Wall time of the design (s).
    pub design_time: f64,
}

/// The four controllers across one change.
#[derive(Debug, Clone)]
pub struct AdaptRun {
    /// The change.
    pub change: GridChange,
    /// K0 and its design (nominal data).
    pub nominal: DesignOutcome,
    /// Wall time of the nominal design (s).
    pub nominal_design_time: f64,
    /// The integral-action design (nominal data).
    pub integral: IntegralDesign,
    /// Which controller each run is.
    pub contenders: Vec<Contender>,
    /// The runs, in [`Contender`] order.
    pub reports: Vec<ValidationReport>,
    /// Their figures.
    pub figures: Vec<RunFigures>,
    /// The re-design (None: the design call failed, see `error`).
    pub redesign: Option<Redesign>,
    /// A design failure.
    pub error: Option<String>,
}

fn rms_window(traj: &Trajectory, t0: f64, t1: f64, target: &[f64; 2]) -> f64 {
    let errs: Vec<f64> = traj
        .records
        .iter()
        .filter(|r| r.t >= t0 && r.t < t1)
        .map(|r| (r.x[0] - target[0]).powi(2) + (r.x[1] - target[1]).powi(2))
        .collect();
    if errs.is_empty() {
        return f64::NAN;
    }
    (errs.iter().sum::<f64>() / errs.len() as f64).sqrt()
}

fn run_figures(
    r: &ValidationReport,
    changed: &PlantParams,
    gains: Option<(&Gain, Option<&crate::design::integral::IntegralGain>)>,
    cfg: &Config,
    s: &AdaptSettings,
    t_switch: f64,
) -> Result<RunFigures, crate::equilibrium::EquilibriumError> {
    let target = [cfg.setpoint.i_d, cfg.setpoint.i_q];
    let eq = equilibrium::from_currents(changed, target[0], target[1])?;
    let (a, b) = LumpedModel::new(*changed).linearize(&eq.xe, &eq.ue);
    let traj = &r.trajectory;
    let t_w = s.t_change + s.delay;
    let tail: Vec<_> = traj
        .records
        .iter()
        .filter(|x| x.t >= t_w - RECENT && x.t < t_w)
        .collect();
    let settling_after_change = if tail.is_empty() {
        None
    } else {
        let n = tail.len() as f64;
        let fin = [
            tail.iter().map(|x| x.x[0]).sum::<f64>() / n,
            tail.iter().map(|x| x.x[1]).sum::<f64>() / n,
        ];
        let band = 0.02 * target[0].abs().max(target[1].abs());
        let seg: Vec<_> = traj
            .records
            .iter()
            .filter(|x| x.t >= s.t_change && x.t < t_w)
            .collect();
        let out = seg
            .iter()
            .rposition(|x| (x.x[0] - fin[0]).abs() > band || (x.x[1] - fin[1]).abs() > band);
        match out {
            None => Some(0.0),
            Some(i) if i + 1 < seg.len() => Some(seg[i + 1].t - s.t_change),
            Some(_) => None,
        }
    };
    let t_step = s.step.0;
    let steady: Vec<_> = traj
        .records
        .iter()
        .filter(|x| x.t >= t_step - 0.02 && x.t < t_step)
        .collect();
    let steady_after = steady
        .iter()
        .map(|x| (x.x[0] - target[0]).hypot(x.x[1] - target[1]))
        .sum::<f64>()
        / steady.len().max(1) as f64;
    let last = r.segments.last();
    Ok(RunFigures {
        status: r.status.clone(),
        eigenvalues: match gains {
            Some((k, Some(ki))) => crate::design::integral::closed_loop_eigenvalues(&a, &b, k, ki),
            Some((k, None)) => Some(closed_loop_eigenvalues(&a, &b, k).to_vec()),
            None => None,
        },
        settling_after_change,
        rms_before: rms_window(traj, s.t_change - 0.1, s.t_change, &target),
        rms_after: rms_window(traj, t_switch, t_step, &target),
        steady_after,
        step_settling: if r.segments.len() > 1 {
            last.and_then(|m| m.settling_time)
        } else {
            None
        },
        step_overshoot: last.and_then(|m| {
            m.channels
                .iter()
                .filter_map(|c| c.overshoot_percent)
                .reduce(f64::max)
        }),
    })
}

/// Run fixed K0 and the re-design across `change`.
pub fn run_adapt(
    cfg: &Config,
    change: GridChange,
    s: &AdaptSettings,
) -> Result<AdaptRun, AdaptError> {
    cfg.validate()?;
    let ts = cfg.simulation.controller_period;
    crate::params::integer_ratio("experiment.h", cfg.experiment.h, ts).map_err(|e| {
        AdaptError::Settings(format!(
            "the online data window samples every experiment.h with the controller: {e}"
        ))
    })?;
    if cfg.experiment.derivative == crate::params::DerivativeMethod::Exact {
        return Err(AdaptError::Settings(format!(
            "experiment.derivative = {} is not available for the online window; online data \
             need central, savitzky_golay or integral",
            cfg.experiment.derivative
        )));
    }
    let window = cfg.experiment.samples as f64 * cfg.experiment.stride as f64 * cfg.experiment.h;
    let t_w = s.t_change + s.delay;
    let t_switch = t_w + window + s.latency;
    for (name, v) in [
        ("t_change", s.t_change),
        ("delay", s.delay),
        ("latency", s.latency),
        ("tau", s.tau),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(AdaptError::Settings(format!(
                "{name} = {v}: must be a positive number"
            )));
        }
    }
    if s.t_change < 0.1 || s.step.0 <= t_switch || s.duration <= s.step.0 {
        return Err(AdaptError::Settings(format!(
            "timeline: need 0.1 <= t_change ({}), the switch ({t_switch:.3} s: change + delay + \
             {window} s window + latency) < set-point step ({}) < duration ({})",
            s.t_change, s.step.0, s.duration
        )));
    }
    let start = Instant::now();
    let data = crate::data::experiment::design_data(cfg)?;
    let nominal = design(&data, &s.options)?;
    let nominal_design_time = start.elapsed().as_secs_f64();
    let k0 = nominal.k.ok_or_else(|| {
        AdaptError::Study(format!(
            "the nominal design gave no K: {}",
            nominal.verdict()
        ))
    })?;
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)?;
    let changed = change.changed(cfg);
    let scenario = ValidationScenario {
        name: format!("adapt_{}", change.stem()),
        plant: PlantKind::Lumped,
        start: Start::Equilibrium,
        duration: s.duration,
        events: vec![
            change.event(s.t_change, cfg),
            EventSpec::SetPoint {
                t: s.step.0,
                i_d: s.step.1.i_d,
                i_q: s.step.1.i_q,
            },
        ],
        seed: cfg.experiment.seed,
    };
    let mut fixed = StateFeedback {
        nominal: cfg.plant,
        target: eq,
        gain: Some(k0),
    };
    let r_fixed = validate_controller(cfg, "fixed K0", &mut fixed, &scenario)?;
    let mut adaptive = AdaptiveController::new(cfg, changed, s, k0, eq);
    let r_adapt = validate_controller(cfg, "re-designed K", &mut adaptive, &scenario)?;
    let k1 = adaptive.feedback.gain.unwrap_or(k0);
    let switched = adaptive
        .redesign
        .as_ref()
        .map_or(t_switch, |r| r.switched_at);
    let integral = integral_design(cfg, &data, &s.options)?;
    let (ki_k, ki) = integral_gains(&integral)?;
    let mut with_integral = IntegralFeedback::new(
        cfg.plant,
        eq,
        ki_k,
        ki,
        cfg.simulation.controller_period,
        cfg.limits,
    );
    let r_int = validate_controller(cfg, "K + integral action", &mut with_integral, &scenario)?;
    let mut vector = VectorControl::new(
        cfg.plant,
        VectorSettings::with_bandwidth(STANDARD_BANDWIDTH),
        cfg.simulation.controller_period,
        eq,
    )
    .map_err(AdaptError::Settings)?;
    let r_vec = validate_controller(
        cfg,
        &format!("vector control (wc = {STANDARD_BANDWIDTH:.0} rad/s)"),
        &mut vector,
        &scenario,
    )?;
    let fig = |r: &ValidationReport, g| run_figures(r, &changed, g, cfg, s, switched);
    let figures = vec![
        fig(&r_fixed, Some((&k0, None)))?,
        fig(&r_int, Some((&ki_k, Some(&ki))))?,
        fig(&r_adapt, Some((&k1, None)))?,
        fig(&r_vec, None)?,
    ];
    Ok(AdaptRun {
        change,
        nominal,
        nominal_design_time,
        integral,
        contenders: vec![
            Contender::Fixed,
            Contender::Integral,
            Contender::Redesign,
            Contender::Vector,
        ],
        reports: vec![r_fixed, r_int, r_adapt, r_vec],
        figures,
        redesign: adaptive.redesign,
        error: adaptive.error,
    })
}

/// The integral-action design from the nominal data with the study's program
/// (decay + gain limit), certified with the bound derived from the priors.
pub fn integral_design(
    cfg: &Config,
    data: &DesignData,
    program: &DesignOptions,
) -> Result<IntegralDesign, crate::design::DesignError> {
    use crate::design::certify::{certify, data_form, BoundRequest, CertifyOptions};
    let start = Instant::now();
    let x = &cfg.experiment;
    let certificate = certify(
        data,
        &CertifyOptions {
            design: DesignOptions {
                integral: true,
                dr: 1.0,
                dd: None,
                ..program.clone()
            },
            bound: BoundRequest::Derive,
            form: data_form(x.derivative, x.h, x.stride),
            prior: cfg.prior,
            truth_known: true,
            margin: false,
        },
    )?;
    Ok(IntegralDesign {
        certificate,
        design_time: start.elapsed().as_secs_f64(),
    })
}

/// K and K_i of an integral design, or why there are none.
pub fn integral_gains(
    d: &IntegralDesign,
) -> Result<(Gain, crate::design::integral::IntegralGain), AdaptError> {
    let o = &d.certificate.outcome;
    match (o.k, o.k_i) {
        (Some(k), Some(ki)) => Ok((k, ki)),
        _ => Err(AdaptError::Study(format!(
            "the integral-action design gave no gain: {}",
            d.certificate.level
        ))),
    }
}

fn eig_text(ev: &Option<Vec<faer::c64>>) -> String {
    ev.as_ref()
        .map_or_else(|| "-".to_string(), |e| format::eigenvalues(e))
}

fn gain_or_none(k: &Option<Gain>) -> String {
    k.as_ref()
        .map_or_else(|| "none (no K)".to_string(), format::gain)
}

fn opt(v: Option<f64>, digits: usize, none: &str) -> String {
    v.map_or(none.to_string(), |x| format!("{x:.digits$}"))
}

/// The comparison table: one row per (change, controller).
pub fn comparison_table(runs: &[AdaptRun]) -> Table {
    let mut t = Table::new(&[
        "change",
        "controller",
        "status",
        "eig(A'+B'K), changed plant (augmented with K_i)",
        "settling after change [s]",
        "RMS error before [A]",
        "RMS error after switch [A]",
        "steady error before step [A]",
        "step settling 2 % [s]",
        "step overshoot [%]",
        "design time [ms]",
        "verdict",
    ]);
    for a in runs {
        for (i, f) in a.figures.iter().enumerate() {
            let (time, verdict) = match a.contenders[i] {
                Contender::Fixed => (
                    format!("{:.1} (nominal data)", 1e3 * a.nominal_design_time),
                    a.nominal.verdict(),
                ),
                Contender::Integral => (
                    format!("{:.1} (nominal data)", 1e3 * a.integral.design_time),
                    format!(
                        "certificate: {} (bound derived from the priors)",
                        a.integral.certificate.level
                    ),
                ),
                Contender::Vector => ("-".into(), "model-based PI tuning (no certificate)".into()),
                Contender::Redesign => match (&a.redesign, &a.error) {
                    (Some(r), _) => (
                        format!("{:.1}", 1e3 * r.design_time),
                        format!(
                            "{}{}",
                            r.outcome.verdict(),
                            if r.accepted { "" } else { " -> K0 kept" }
                        ),
                    ),
                    (None, Some(e)) => ("-".into(), format!("design failed: {e} -> K0 kept")),
                    (None, None) => ("-".into(), "no re-design".into()),
                },
            };
            t.row(vec![
                a.change.label(),
                a.reports[i].controller.clone(),
                f.status.to_string(),
                eig_text(&f.eigenvalues),
                opt(f.settling_after_change, 4, "not settled"),
                format!("{:.3}", f.rms_before),
                format!("{:.3}", f.rms_after),
                format!("{:.3}", f.steady_after),
                opt(f.step_settling, 4, "not settled"),
                opt(f.step_overshoot, 1, "-"),
                time,
                verdict,
            ]);
        }
    }
    t
}

/// Append the study of `runs` to a report (text, table, figures per change).
pub fn write_section(
    w: &mut ReportWriter,
    cfg: &Config,
    s: &AdaptSettings,
    runs: &[AdaptRun],
) -> Result<String, AdaptError> {
    let window = cfg.experiment.samples as f64 * cfg.experiment.stride as f64 * cfg.experiment.h;
    w.paragraph(&format!(
        "Lumped plant (eqs. 1-3), controller sampled every {} s. At t_c = {} s the grid changes \
         (the controller is not told); at t_c + {} s the DER takes its operating point (means over \
         the last 10 ms), collects a {window} s window ({} samples, slots of {} x h = {} s, the \
         `der collect` excitation: v_s +-{} V, omega_s +-{} rad/s, open loop around u_bar) and \
         re-designs K with {} (lmi-dsl reduction pass on, the default of SolveOptions). The \
         input is held at u_bar for a {} s design latency, then the new K is switched in if it \
         is certified (LMI check passed and the remainder bound not falsified by the window), \
         otherwise K0 is kept. Bumpless transfer: u = ue + K (x - xe) + b(t), b(t) = b0 \
         exp(-(t - t_s) / {} s), b0 = u_bar - (ue + K (x(t_s) - xe)), so the input does not jump \
         at the switch. Feed-forward: the fixed-K run keeps the nominal model's equilibrium map \
         (xe, ue from eqs. 6-7 with the nominal L and v_g), which leaves a current offset after \
         the change; with an accepted re-design the controller takes (xe, ue) of its set-points \
         from the window's least-squares fit X1 ~ A_hat X0 + B_hat U0 (the fit gives the \
         feed-forward only; K is the LMI's). A set-point step at {} s to ({}, {}) A compares \
         the dynamics. DR = {} E (A/s): with dr = 1 the data falsify the bound and nothing \
         would be certified. The re-design trigger is scheduled (no change \
         detector). eig(A' + B' K): the changed plant's analytic linearisation at the set-point \
         (validation only).\n\n\
         Four controllers face each change: the fixed K0; K with integral action (u = ue + K x~ + \
         K_i z, z' = i_ref - i, designed once from the nominal data on the augmented state with \
         the same program, certified with the bound derived from the priors, conditional \
         integration against windup); the re-design above; and dq vector control at a standard \
         tuning (PI with decoupling, wc = {:.0} rad/s, Kp = L wc, Ki = r wc, nominal model). \
         Figures per controller: settling after the change (2 % of max |i*| around the value \
         reached before the window), RMS current error from the switch time to the set-point \
         step, mean |i - i*| over the 20 ms before the step (the steady error), and the step's \
         2 % settling and overshoot. Vector control regulates the grid-frame current; its steady \
         error in the table is in the converter frame of the set-point (i_od, i_oq) and comes \
         from the changed angle delta after the change, which its references (rotated by the \
         nominal xe3) do not follow.",
        cfg.simulation.controller_period,
        s.t_change,
        s.delay,
        cfg.experiment.samples,
        cfg.experiment.stride,
        cfg.experiment.stride as f64 * cfg.experiment.h,
        cfg.experiment.v_s_amplitude,
        cfg.experiment.omega_s_amplitude,
        s.options.program,
        s.latency,
        s.tau,
        s.step.0,
        s.step.1.i_d,
        s.step.1.i_q,
        s.options.dr,
        STANDARD_BANDWIDTH,
    ));
    let table = comparison_table(runs);
    w.table(&table);
    w.paragraph(&integral_vs_vector(runs));
    let mut text = table.to_text();
    for a in runs {
        w.heading(&format!("Change: {}", a.change.label()));
        let mut lines = format!("K0 = {}\n", gain_or_none(&a.nominal.k));
        let io = &a.integral.certificate.outcome;
        lines.push_str(&format!(
            "integral action: K = {}, K_i = {} (certificate: {})\n",
            gain_or_none(&io.k),
            io.k_i
                .as_ref()
                .map_or_else(|| "none".to_string(), format::integral_gain),
            a.integral.certificate.level
        ));
        if let Some(r) = &a.redesign {
            lines.push_str(&format!(
                "window [{:.3}, {:.3}] s around x_bar = [{:.3}, {:.3}, {:.4}], u_bar = [{:.2}, {:.2}]\n\
                 re-designed K = {}\ndesign time {:.1} ms (measured around design(); lmi-dsl \
                 stages: bind {:.1} ms, compile {:.1} ms, solve {:.1} ms, check {:.1} ms)\n\
                 switched at {:.4} s ({}), b0 = [{:.3} V, {:.4} rad/s]\nverdict: {}\n{}",
                r.window[0],
                r.window[1],
                r.operating_point.xe[0],
                r.operating_point.xe[1],
                r.operating_point.xe[2],
                r.operating_point.ue[0],
                r.operating_point.ue[1],
                gain_or_none(&r.outcome.k),
                1e3 * r.design_time,
                1e3 * r.outcome.timings.bind,
                1e3 * r.outcome.timings.compile,
                1e3 * r.outcome.timings.solve,
                1e3 * r.outcome.timings.check,
                r.switched_at,
                if r.accepted {
                    "new K"
                } else {
                    "K0 kept: not certified"
                },
                r.bump[0],
                r.bump[1],
                r.outcome.verdict(),
                r.outcome.remainder.describe()
            ));
        }
        if let Some(e) = &a.error {
            lines.push_str(&format!("re-design failed: {e}\n"));
        }
        w.code(&lines);
        text.push_str(&format!("== {}\n{lines}", a.change.label()));
        let cmp = Comparison {
            reports: a.reports.to_vec(),
        };
        let fig = comparison_figure(
            &cmp,
            &format!(
                "Currents across {}: fixed K0, K + integral action, re-designed K, vector control",
                a.change.label()
            ),
        );
        w.figure(&format!("adapt_{}", a.change.stem()), &fig)?;
        w.figure(
            &format!("adapt_{}_zoom", a.change.stem()),
            &fig.window(
                s.t_change - 0.02,
                s.t_change + s.delay + window + s.latency + 0.1,
                &format!(
                    "Zoom: change, data window and switch ({})",
                    a.change.label()
                ),
            ),
        )?;
    }
    Ok(text)
}

/// Where integral action stands against vector control, counted from the
/// runs (a sentence for the report): zero steady error, settling after the
/// change and step overshoot.
pub fn integral_vs_vector(runs: &[AdaptRun]) -> String {
    fn pick(a: &AdaptRun, c: Contender) -> Option<&RunFigures> {
        a.contenders
            .iter()
            .position(|x| *x == c)
            .map(|i| &a.figures[i])
    }
    let (mut faster, mut less_overshoot, mut exact, mut n) = (0, 0, 0, 0);
    for a in runs {
        let (Some(fi), Some(fv)) = (pick(a, Contender::Integral), pick(a, Contender::Vector))
        else {
            continue;
        };
        n += 1;
        if fi.steady_after < 0.01 {
            exact += 1;
        }
        let s = |f: &RunFigures| f.settling_after_change.unwrap_or(f64::INFINITY);
        if s(fv) < s(fi) {
            faster += 1;
        }
        let o = |f: &RunFigures| f.step_overshoot.unwrap_or(0.0);
        if o(fv) < o(fi) {
            less_overshoot += 1;
        }
    }
    format!(
        "Across the {n} changes: integral action ends with a steady error below 0.01 A in {exact}; \
         vector control settles faster after the change in {faster} and overshoots the \
         set-point step less in {less_overshoot} (the integral design is the slower loop there)."
    )
}

/// The changes `der adapt` and the report run by default.
pub fn default_changes() -> Vec<GridChange> {
    vec![
        GridChange::Inductance { factor: 2.0 },
        GridChange::Inductance { factor: 4.0 },
        GridChange::VoltageSag { pu: 0.85 },
        GridChange::Resistance { factor: 1.5 },
        GridChange::Frequency { hz: 0.5 },
    ]
}

/// Run the study for each change and write `DIR/report.md`; returns the text.
pub fn run_and_write(
    cfg: &Config,
    changes: &[GridChange],
    s: &AdaptSettings,
    w: &mut ReportWriter,
) -> Result<(String, Vec<AdaptRun>), AdaptError> {
    let runs = changes
        .iter()
        .map(|c| run_adapt(cfg, *c, s))
        .collect::<Result<Vec<_>, _>>()?;
    let text = write_section(w, cfg, s, &runs)?;
    Ok((text, runs))
}

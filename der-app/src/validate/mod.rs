//! Closed-loop validation of a gain K on the nonlinear plant (lumped, or the
//! filtered model), the comparison with dq vector control, and P/Q tracking.
//!
//! ```text
//! (Config, K, ValidationScenario) --sim::simulate(StateFeedback)--> Trajectory
//!     --metrics per set-point segment--> ValidationReport
//! (Config, K?, bandwidths)  --validate_controller(VectorControl ...)--> Comparison
//! (Config, inner, PqScenario) --PqController--> PqReport (tracking after each step)
//! ```
//!
//! Metrics of a segment (from a set-point change, or the start, to the next
//! one), for the currents i_od, i_oq against the segment's equilibrium xe:
//! - band = 2 % of the largest current step |xe_i - x_i(t0)| of the segment
//!   (2 % of max |xe_i| when nothing steps);
//! - settling time: from t0 to the first record after which both currents
//!   stay within the band until the segment ends (none: not settled);
//! - overshoot (%) of a stepped channel: max((x - xe) sign(step)) / |step|;
//! - steady-state error: mean |x - xe| over the last 10 % of the segment;
//! - RMS error over the segment; peak v_s and the range of omega_s.
//!
//! No region of attraction is assumed: a run that diverges is reported as
//! such, with the state, value and time.

use crate::control::{PqController, PqSample, PqSettings, PqStep, VectorControl, VectorSettings};
use crate::equilibrium::{self, Equilibrium, EquilibriumError};
use crate::params::{Config, EventSpec, SetPoint};
use crate::plant::{State, DELTA, I_OD, I_OQ, N_STATES, OMEGA_S, V_S};
use crate::sim::{
    simulate, Controller, Gain, PlantKind, Scenario, SimError, SimStatus, StateFeedback, Trajectory,
};
use serde::Serialize;

pub use crate::num::closed_loop_eigenvalues;

/// A validation run that could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum ValidateError {
    /// Simulation set-up failure.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// No equilibrium for a set-point.
    #[error(transparent)]
    Equilibrium(#[from] EquilibriumError),
    /// Bad controller settings.
    #[error("{0}")]
    Settings(String),
}

/// Where a validation run starts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Start {
    /// At the set-point's equilibrium.
    Equilibrium,
    /// Given currents, delta at the equilibrium's xe3.
    Currents {
        /// i_od (A).
        i_od: f64,
        /// i_oq (A).
        i_oq: f64,
    },
    /// A full state x0 = [i_od, i_oq, delta].
    State {
        /// The state.
        x0: State,
    },
}

/// A closed-loop test: start, duration and events (set-point steps and
/// parameter changes) on top of a configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidationScenario {
    /// Name used in tables and file names.
    pub name: String,
    /// The plant model.
    #[serde(skip)]
    pub plant: PlantKind,
    /// Initial state.
    pub start: Start,
    /// Duration (s).
    pub duration: f64,
    /// Events (set-point steps start new metric segments).
    #[serde(skip)]
    pub events: Vec<EventSpec>,
    /// Noise seed.
    pub seed: u64,
}

impl ValidationScenario {
    /// Start-up from zero current to the configured set-point (paper Fig. 4).
    pub fn startup(duration: f64) -> Self {
        Self {
            name: "startup".into(),
            plant: PlantKind::Lumped,
            start: Start::Currents {
                i_od: 0.0,
                i_oq: 0.0,
            },
            duration,
            events: Vec::new(),
            seed: 1,
        }
    }

    /// From the set-point's equilibrium, a step of the current references at
    /// t = 0.1 s to (i_d, i_q).
    pub fn step(duration: f64, i_d: f64, i_q: f64) -> Self {
        Self {
            name: "step".into(),
            plant: PlantKind::Lumped,
            start: Start::Equilibrium,
            duration,
            events: vec![EventSpec::SetPoint { t: 0.1, i_d, i_q }],
            seed: 1,
        }
    }

    /// A named preset: `startup` or `step` (to 20 A, 5 A).
    pub fn preset(name: &str, duration: f64) -> Result<Self, String> {
        match name {
            "startup" => Ok(Self::startup(duration)),
            "step" => Ok(Self::step(duration, 20.0, 5.0)),
            other => Err(format!("unknown scenario `{other}` (startup, step)")),
        }
    }
}

/// Metrics of one current channel in a segment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelMetrics {
    /// Channel name.
    pub name: &'static str,
    /// Step size xe_i - x_i(t0).
    pub step: f64,
    /// Overshoot in % of the step (None: the channel does not step).
    pub overshoot_percent: Option<f64>,
    /// Largest |x - xe| after the segment start.
    pub peak_error: f64,
    /// Mean |x - xe| over the last 10 % of the segment.
    pub steady_state_error: f64,
    /// RMS of x - xe over the segment.
    pub rms_error: f64,
}

/// Metrics of one set-point segment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metrics {
    /// Segment start (s).
    pub t_start: f64,
    /// Segment end (s).
    pub t_end: f64,
    /// The equilibrium tracked.
    pub reference: Equilibrium,
    /// The 2 % band (A).
    pub band: f64,
    /// 2 % settling time of the currents (s), None if not settled.
    pub settling_time: Option<f64>,
    /// i_od and i_oq.
    pub channels: Vec<ChannelMetrics>,
    /// Mean |delta - xe3| over the last 10 % (rad).
    pub delta_steady_state_error: f64,
    /// Largest v_s (V).
    pub peak_v_s: f64,
    /// Smallest and largest omega_s (rad/s).
    pub omega_s_range: [f64; 2],
    /// Whether the segment reached its end (false: the run diverged in it).
    pub completed: bool,
}

/// A closed-loop validation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidationReport {
    /// Controller description.
    pub controller: String,
    /// The scenario.
    pub scenario: ValidationScenario,
    /// Completed, or diverged with figures.
    #[serde(serialize_with = "status_text")]
    pub status: SimStatus,
    /// Metrics per segment.
    pub segments: Vec<Metrics>,
    /// Controller samples with a clipped input / all.
    pub saturated_samples: (usize, usize),
    /// The run.
    #[serde(skip)]
    pub trajectory: Trajectory,
}

fn status_text<S: serde::Serializer>(s: &SimStatus, ser: S) -> Result<S::Ok, S::Error> {
    ser.serialize_str(&s.to_string())
}

impl ValidationReport {
    /// Whether the run diverged.
    pub fn diverged(&self) -> bool {
        matches!(self.status, SimStatus::Diverged { .. })
    }

    /// Settling time of the last segment (the headline figure).
    pub fn settling_time(&self) -> Option<f64> {
        self.segments.last().and_then(|m| m.settling_time)
    }
}

/// The configuration and scenario of a validation run.
pub fn scenario_for(
    cfg: &Config,
    sc: &ValidationScenario,
) -> Result<(Scenario, Equilibrium), ValidateError> {
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)?;
    let mut config = cfg.clone();
    config.simulation.duration = sc.duration;
    config.simulation.events = sc.events.clone();
    config.validate().map_err(SimError::from)?;
    let x0 = match sc.start {
        Start::Equilibrium => eq.xe,
        Start::Currents { i_od, i_oq } => [i_od, i_oq, eq.xe[DELTA]],
        Start::State { x0 } => x0,
    };
    Ok((
        Scenario {
            config,
            plant: sc.plant,
            x0,
            seed: sc.seed,
            noise_rms: eq.xe.map(f64::abs),
        },
        eq,
    ))
}

/// Validate u = ue + K (x - xe) (the paper's controller) in a scenario.
pub fn validate(
    cfg: &Config,
    k: &Gain,
    sc: &ValidationScenario,
) -> Result<ValidationReport, ValidateError> {
    let (_, eq) = scenario_for(cfg, sc)?;
    let mut ctl = StateFeedback {
        nominal: cfg.plant,
        target: eq,
        gain: Some(*k),
    };
    validate_controller(cfg, "state feedback K", &mut ctl, sc)
}

/// Validate any current controller in a scenario.
pub fn validate_controller<C: Controller>(
    cfg: &Config,
    name: &str,
    ctl: &mut C,
    sc: &ValidationScenario,
) -> Result<ValidationReport, ValidateError> {
    let (scenario, eq0) = scenario_for(cfg, sc)?;
    let traj = simulate(&scenario, ctl)?;
    let segments = segment_metrics(cfg, &scenario, eq0, &traj)?;
    Ok(ValidationReport {
        controller: name.to_string(),
        scenario: sc.clone(),
        status: traj.status.clone(),
        segments,
        saturated_samples: (traj.saturated_samples, traj.controller_samples),
        trajectory: traj,
    })
}

/// The references (equilibria) in force over time: (start time, xe).
pub fn reference_schedule(
    cfg: &Config,
    eq0: Equilibrium,
    events: &[EventSpec],
) -> Result<Vec<(f64, Equilibrium)>, ValidateError> {
    let mut out = vec![(0.0, eq0)];
    let mut sps: Vec<(f64, SetPoint)> = events
        .iter()
        .filter_map(|e| match *e {
            EventSpec::SetPoint { t, i_d, i_q } => Some((t, SetPoint { i_d, i_q })),
            EventSpec::Parameter { .. } => None,
        })
        .collect();
    sps.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (t, sp) in sps {
        out.push((t, equilibrium::from_currents(&cfg.plant, sp.i_d, sp.i_q)?));
    }
    Ok(out)
}

fn segment_metrics(
    cfg: &Config,
    scenario: &Scenario,
    eq0: Equilibrium,
    traj: &Trajectory,
) -> Result<Vec<Metrics>, ValidateError> {
    let schedule = reference_schedule(cfg, eq0, &scenario.config.simulation.events)?;
    let t_final = scenario.config.simulation.duration;
    let diverged_at = match traj.status {
        SimStatus::Diverged { t, .. } => Some(t),
        SimStatus::Completed => None,
    };
    let half = 0.5 * scenario.config.simulation.step;
    let mut out = Vec::new();
    for (s, &(t0, eq)) in schedule.iter().enumerate() {
        let t1 = schedule.get(s + 1).map_or(t_final, |x| x.0);
        if diverged_at.is_some_and(|td| td < t0) {
            break;
        }
        let last = s + 1 == schedule.len();
        let recs: Vec<_> = traj
            .records
            .iter()
            .filter(|r| r.t >= t0 - half && (r.t < t1 - half || (last && r.t <= t1 + half)))
            .collect();
        if recs.is_empty() {
            continue;
        }
        let currents = [I_OD, I_OQ];
        let steps: Vec<f64> = currents.iter().map(|&i| eq.xe[i] - recs[0].x[i]).collect();
        let max_step = steps.iter().fold(0.0_f64, |a, s| a.max(s.abs()));
        let band = if max_step > 1e-9 {
            0.02 * max_step
        } else {
            0.02 * currents
                .iter()
                .fold(0.0_f64, |a, &i| a.max(eq.xe[i].abs()))
                .max(1e-9)
        };
        let completed = diverged_at.is_none_or(|td| td >= t1);
        // Settling: first index after which every record stays in the band.
        let mut settle_idx = None;
        for (k, r) in recs.iter().enumerate().rev() {
            let inside = currents.iter().all(|&i| (r.x[i] - eq.xe[i]).abs() <= band);
            if !inside {
                break;
            }
            settle_idx = Some(k);
        }
        let settling_time = if completed {
            settle_idx.map(|k| recs[k].t - t0)
        } else {
            None
        };
        let tail_from = t0 + 0.9 * (recs[recs.len() - 1].t - t0);
        let tail: Vec<_> = recs.iter().filter(|r| r.t >= tail_from).collect();
        let mean_abs = |i: usize| {
            tail.iter().map(|r| (r.x[i] - eq.xe[i]).abs()).sum::<f64>() / tail.len() as f64
        };
        let channels = currents
            .iter()
            .zip(&steps)
            .map(|(&i, &step)| {
                let errs: Vec<f64> = recs.iter().map(|r| r.x[i] - eq.xe[i]).collect();
                let overshoot_percent =
                    (step.abs() >= 0.05 * max_step && max_step > 1e-9).then(|| {
                        let worst = errs
                            .iter()
                            .map(|e| e * step.signum())
                            .fold(0.0_f64, f64::max);
                        100.0 * worst / step.abs()
                    });
                ChannelMetrics {
                    name: crate::plant::STATES[i].name,
                    step,
                    overshoot_percent,
                    peak_error: errs.iter().fold(0.0_f64, |a, e| a.max(e.abs())),
                    steady_state_error: mean_abs(i),
                    rms_error: (errs.iter().map(|e| e * e).sum::<f64>() / errs.len() as f64).sqrt(),
                }
            })
            .collect();
        let peak_v_s = recs.iter().fold(f64::NEG_INFINITY, |a, r| a.max(r.u[V_S]));
        let omega_s_range = recs
            .iter()
            .fold([f64::INFINITY, f64::NEG_INFINITY], |a, r| {
                [a[0].min(r.u[OMEGA_S]), a[1].max(r.u[OMEGA_S])]
            });
        out.push(Metrics {
            t_start: t0,
            t_end: t1,
            reference: eq,
            band,
            settling_time,
            channels,
            delta_steady_state_error: mean_abs(DELTA),
            peak_v_s,
            omega_s_range,
            completed,
        });
    }
    Ok(out)
}

/// One row of the controller comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// Controller name.
    pub controller: String,
    /// Completed / diverged text.
    pub status: String,
    /// Settling time (s) of the last segment.
    pub settling_time: Option<f64>,
    /// Largest overshoot of the currents in the last segment (%).
    pub overshoot_percent: Option<f64>,
    /// Largest steady-state current error (A).
    pub steady_state_error: f64,
    /// Largest RMS current error (A).
    pub rms_error: f64,
    /// Peak v_s (V).
    pub peak_v_s: f64,
    /// omega_s range (rad/s).
    pub omega_s_range: [f64; 2],
}

/// The comparison: one validation report per controller.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The runs, in table order.
    pub reports: Vec<ValidationReport>,
}

impl ComparisonRow {
    fn from_report(r: &ValidationReport) -> Self {
        let last = r.segments.last();
        let chan = |f: &dyn Fn(&ChannelMetrics) -> f64| {
            last.map_or(f64::NAN, |m| m.channels.iter().map(f).fold(0.0, f64::max))
        };
        Self {
            controller: r.controller.clone(),
            status: r.status.to_string(),
            settling_time: r.settling_time(),
            overshoot_percent: last.and_then(|m| {
                m.channels
                    .iter()
                    .filter_map(|c| c.overshoot_percent)
                    .reduce(f64::max)
            }),
            steady_state_error: chan(&|c| c.steady_state_error),
            rms_error: chan(&|c| c.rms_error),
            peak_v_s: last.map_or(f64::NAN, |m| m.peak_v_s),
            omega_s_range: last.map_or([f64::NAN; 2], |m| m.omega_s_range),
        }
    }
}

impl Comparison {
    /// The rows.
    pub fn rows(&self) -> Vec<ComparisonRow> {
        self.reports
            .iter()
            .map(ComparisonRow::from_report)
            .collect()
    }
}

/// The standard vector-control bandwidths of the comparison: the paper's slow
/// tuning (3.6 rad/s, 1.1 s) and 2 pi x 50, 100, 200 rad/s.
pub fn standard_bandwidths() -> Vec<f64> {
    let tau = 2.0 * std::f64::consts::PI;
    vec![
        VectorSettings::PAPER_BANDWIDTH,
        tau * 50.0,
        tau * 100.0,
        tau * 200.0,
    ]
}

/// Name of a vector-control row.
pub fn vector_name(wc: f64) -> String {
    let hz = wc / (2.0 * std::f64::consts::PI);
    if (wc - VectorSettings::PAPER_BANDWIDTH).abs() < 1e-9 {
        format!("vector control, wc = {wc:.1} rad/s (paper's 1.1 s)")
    } else {
        format!("vector control, wc = 2 pi {hz:.0} rad/s")
    }
}

/// Run the scenario with K (if given) and with vector control at each
/// bandwidth.
pub fn compare(
    cfg: &Config,
    k: Option<&Gain>,
    bandwidths: &[f64],
    sc: &ValidationScenario,
) -> Result<Comparison, ValidateError> {
    let mut reports = Vec::new();
    if let Some(k) = k {
        reports.push(validate(cfg, k, sc)?);
    }
    let (_, eq) = scenario_for(cfg, sc)?;
    for &wc in bandwidths {
        let mut vc = VectorControl::new(
            cfg.plant,
            VectorSettings::with_bandwidth(wc),
            cfg.simulation.controller_period,
            eq,
        )
        .map_err(ValidateError::Settings)?;
        reports.push(validate_controller(cfg, &vector_name(wc), &mut vc, sc)?);
    }
    Ok(Comparison { reports })
}

/// A P/Q tracking test (paper Section 4.2 / Fig. 5, and the 4.5 steps).
#[derive(Debug, Clone, PartialEq)]
pub struct PqScenario {
    /// Initial P reference (W); the run starts at its equilibrium.
    pub p0: f64,
    /// Initial Q reference (VAR).
    pub q0: f64,
    /// Reference steps.
    pub steps: Vec<PqStep>,
    /// Duration (s).
    pub duration: f64,
    /// Plant model.
    pub plant: PlantKind,
    /// Noise seed.
    pub seed: u64,
}

impl PqScenario {
    /// The paper's steps: P 3 -> 3.6 kW at 1 s, Q 2 -> 1.6 kVAR at 2 s, 3 s.
    pub fn paper() -> Self {
        Self {
            p0: 3000.0,
            q0: 2000.0,
            steps: vec![
                PqStep {
                    t: 1.0,
                    p: Some(3600.0),
                    q: None,
                },
                PqStep {
                    t: 2.0,
                    p: None,
                    q: Some(1600.0),
                },
            ],
            duration: 3.0,
            plant: PlantKind::Lumped,
            seed: 1,
        }
    }

    /// (P*, Q*) at time t.
    pub fn reference_at(&self, t: f64) -> [f64; 2] {
        let mut r = [self.p0, self.q0];
        for s in &self.steps {
            if s.t <= t {
                if let Some(p) = s.p {
                    r[0] = p;
                }
                if let Some(q) = s.q {
                    r[1] = q;
                }
            }
        }
        r
    }
}

/// Tracking after one reference change (or the initial interval).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PqWindow {
    /// Start (s).
    pub t_start: f64,
    /// End (s).
    pub t_end: f64,
    /// What changed at the start ("start", "P", "Q", "P, Q").
    pub change: String,
    /// References in the window [P*, Q*].
    pub reference: [f64; 2],
    /// 2 % settling time of the changed quantity (2 % of its step), s.
    pub settling_time: Option<f64>,
    /// RMS tracking error of P (W) and Q (VAR) over the window.
    pub rms_error: [f64; 2],
    /// Mean |error| over the last 10 % of the window [P, Q].
    pub final_error: [f64; 2],
    /// Largest |error| in the window [P, Q].
    pub peak_error: [f64; 2],
}

/// A P/Q tracking run.
#[derive(Debug, Clone, PartialEq)]
pub struct PqReport {
    /// Inner controller description.
    pub controller: String,
    /// How the run ended.
    pub status: SimStatus,
    /// The plant trajectory (P, Q at the PCC in each record).
    pub trajectory: Trajectory,
    /// The outer loop's log.
    pub log: Vec<PqSample>,
    /// Tracking per window.
    pub windows: Vec<PqWindow>,
    /// Samples whose current references had no equilibrium, and the first error.
    pub infeasible_references: (usize, Option<String>),
    /// The settings used.
    pub settings: PqSettings,
}

/// Run P/Q tracking with an inner controller built by `make_inner` at the
/// equilibrium of the initial references.
pub fn pq_tracking<C: Controller>(
    cfg: &Config,
    name: &str,
    sc: &PqScenario,
    settings: PqSettings,
    make_inner: impl FnOnce(Equilibrium) -> Result<C, String>,
) -> Result<PqReport, ValidateError> {
    let eq = equilibrium::from_power(&cfg.plant, sc.p0, sc.q0)?;
    let mut config = cfg.clone();
    config.simulation.duration = sc.duration;
    // Parameter events of the config stay (the controller is not told);
    // current set-point events are rejected by the P/Q controller.
    config.validate().map_err(SimError::from)?;
    let inner = make_inner(eq).map_err(ValidateError::Settings)?;
    let log_every = (config.simulation.record_period / config.simulation.controller_period)
        .round()
        .max(1.0) as usize;
    let mut ctl = PqController::new(
        inner,
        settings,
        sc.p0,
        sc.q0,
        sc.steps.clone(),
        eq.ue,
        log_every,
    )?;
    let scenario = Scenario {
        config,
        plant: sc.plant,
        x0: eq.xe,
        seed: sc.seed,
        noise_rms: eq.xe.map(f64::abs),
    };
    let traj = simulate(&scenario, &mut ctl)?;
    let windows = pq_windows(sc, &traj);
    Ok(PqReport {
        controller: name.to_string(),
        status: traj.status.clone(),
        trajectory: traj,
        log: std::mem::take(&mut ctl.log),
        windows,
        infeasible_references: ctl.infeasible_references.clone(),
        settings,
    })
}

fn pq_windows(sc: &PqScenario, traj: &Trajectory) -> Vec<PqWindow> {
    let mut bounds: Vec<(f64, String)> = vec![(0.0, "start".into())];
    let mut steps = sc.steps.clone();
    steps.sort_by(|a, b| a.t.total_cmp(&b.t));
    for s in &steps {
        let what = match (s.p, s.q) {
            (Some(_), Some(_)) => "P, Q",
            (Some(_), None) => "P",
            (None, Some(_)) => "Q",
            (None, None) => continue,
        };
        bounds.push((s.t, what.into()));
    }
    let end = traj.records.last().map_or(0.0, |r| r.t);
    let mut out = Vec::new();
    for (w, (t0, change)) in bounds.iter().enumerate() {
        let t1 = bounds.get(w + 1).map_or(sc.duration, |b| b.0);
        if *t0 > end {
            break;
        }
        let recs: Vec<_> = traj
            .records
            .iter()
            .filter(|r| r.t >= *t0 && (r.t < t1 || w + 1 == bounds.len()))
            .collect();
        if recs.is_empty() {
            continue;
        }
        let reference = sc.reference_at(*t0 + 1e-12);
        let before = if w == 0 {
            reference
        } else {
            sc.reference_at(*t0 - 1e-9)
        };
        let errs: Vec<[f64; 2]> = recs
            .iter()
            .map(|r| [r.power.p - reference[0], r.power.q - reference[1]])
            .collect();
        let rms =
            |i: usize| (errs.iter().map(|e| e[i] * e[i]).sum::<f64>() / errs.len() as f64).sqrt();
        let tail_from = *t0 + 0.9 * (recs[recs.len() - 1].t - *t0);
        let tail: Vec<_> = recs
            .iter()
            .zip(&errs)
            .filter(|(r, _)| r.t >= tail_from)
            .map(|(_, e)| *e)
            .collect();
        let final_err = |i: usize| tail.iter().map(|e| e[i].abs()).sum::<f64>() / tail.len() as f64;
        let peak = |i: usize| errs.iter().fold(0.0_f64, |a, e| a.max(e[i].abs()));
        // Settling of the changed quantity within 2 % of its step.
        let changed: Vec<usize> = (0..2)
            .filter(|&i| (reference[i] - before[i]).abs() > 0.0)
            .collect();
        let settling_time = if changed.is_empty() {
            None
        } else {
            let mut idx = None;
            for (k, e) in errs.iter().enumerate().rev() {
                let inside = changed
                    .iter()
                    .all(|&i| e[i].abs() <= 0.02 * (reference[i] - before[i]).abs());
                if !inside {
                    break;
                }
                idx = Some(k);
            }
            idx.map(|k| recs[k].t - *t0)
        };
        out.push(PqWindow {
            t_start: *t0,
            t_end: t1,
            change: change.clone(),
            reference,
            settling_time,
            rms_error: [rms(0), rms(1)],
            final_error: [final_err(0), final_err(1)],
            peak_error: [peak(0), peak(1)],
        });
    }
    out
}

/// The largest |x_i| of a trajectory's records (for a quick sanity line).
pub fn peak_state(traj: &Trajectory) -> State {
    let mut p = [0.0; N_STATES];
    for r in &traj.records {
        for i in 0..N_STATES {
            p[i] = f64::max(p[i], r.x[i].abs());
        }
    }
    p
}

/// Inner-loop bandwidth estimate from a measured 2 % settling time,
/// wi = 4 / ts (first-order loop), for tuning the outer P/Q loops.
///
/// A settling time below 1 us (a loop that never left the band) is taken as
/// 1 us, so the bandwidth stays finite.
pub fn bandwidth_from_settling(ts: f64) -> f64 {
    4.0 / ts.max(1e-6)
}

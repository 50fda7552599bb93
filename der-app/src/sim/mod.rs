//! Fixed-step simulation of a DER plant under a sampled controller.
//!
//! The loop, on the RK4 grid t_k = k * step:
//! 1. apply the events due at t_k (set-point steps, plant parameter changes);
//! 2. at each controller sample (every `controller_period`), measure
//!    y = C x + n (noise), ask the controller for u, saturate it to the
//!    configured limits and hold it (zero-order hold) until the next sample;
//! 3. record (t, x, y, u) every `record_period`;
//! 4. advance one RK4 step and check for divergence (a non-finite state, or
//!    |x_i| beyond the configured bound), which ends the run with that status.

pub mod noise;
pub mod switched;

/// The RK4 step (in [`crate::num::rk4`]).
pub use crate::num::rk4;

use crate::equilibrium::{self, Equilibrium, EquilibriumError};
use crate::num::rk4::rk4_step;
use crate::params::{integer_ratio, Config, ConfigError, EventSpec, Limits, PlantParam, SetPoint};
use crate::plant::filtered::{FilteredModel, FilteredState, FILTERED_STATES, N_FILTERED};
use crate::plant::{Input, LumpedModel, State, N_INPUTS, N_STATES, STATES};
use noise::NoiseModel;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A simulation that could not be set up or whose controller failed.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// Inconsistent settings.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A set-point without an equilibrium (at start or in an event).
    #[error("at t = {t} s: {source}")]
    Equilibrium {
        /// When.
        t: f64,
        /// Why.
        source: EquilibriumError,
    },
}

/// Which plant model to simulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlantKind {
    /// The lumped model, eqs. (1)-(3).
    #[default]
    Lumped,
    /// The averaged model with the RLC filter.
    Filtered,
}

/// The plant and its state.
#[derive(Debug, Clone, PartialEq)]
pub enum PlantState {
    /// Lumped model and x = [i_od, i_oq, delta].
    Lumped(LumpedModel, State),
    /// Filtered model and its 7 states.
    Filtered(FilteredModel, FilteredState),
}

impl PlantState {
    /// The plant of `kind` from the config with output `x` = [i_od, i_oq,
    /// delta]: exactly x for the lumped model; for the filtered one, the output
    /// current and angle x with the PCC voltage and converter current of the
    /// steady state at frequency `omega` ([`FilteredModel::state_from_output`]).
    pub fn with_output(kind: PlantKind, config: &Config, x: &State, omega: f64) -> Self {
        match kind {
            PlantKind::Lumped => PlantState::Lumped(LumpedModel::new(config.plant), *x),
            PlantKind::Filtered => {
                let m = FilteredModel::new(config.filter, &config.plant);
                let xf = m.state_from_output(x, omega);
                PlantState::Filtered(m, xf)
            }
        }
    }

    /// The plant of `kind` at rest under the constant input `u` (omega_s =
    /// omega_g): the lumped model at state `x` (an equilibrium for u), the
    /// filtered one at its phasor steady state for u and angle `x[DELTA]`.
    pub fn at_rest(kind: PlantKind, config: &Config, x: &State, u: &Input) -> Self {
        match kind {
            PlantKind::Lumped => PlantState::Lumped(LumpedModel::new(config.plant), *x),
            PlantKind::Filtered => {
                let m = FilteredModel::new(config.filter, &config.plant);
                let xf = m.steady_state(u, x[crate::plant::DELTA]);
                PlantState::Filtered(m, xf)
            }
        }
    }

    /// The lumped-coordinates output [i_od, i_oq, delta].
    pub fn output(&self) -> State {
        match self {
            PlantState::Lumped(_, x) => *x,
            PlantState::Filtered(_, x) => FilteredModel::output(x),
        }
    }

    /// The exact time derivative of the output under input u.
    pub fn output_derivative(&self, u: &Input) -> State {
        match self {
            PlantState::Lumped(m, x) => m.rhs(x, u),
            PlantState::Filtered(m, x) => FilteredModel::output(&m.rhs(x, u)),
        }
    }

    /// P and Q at the PCC: v_s on the d axis for the lumped model, the
    /// capacitor voltage v_o for the filtered one.
    pub fn pcc_power(&self, u: &Input) -> crate::plant::Power {
        use crate::plant::filtered::{F_I_OD, F_I_OQ, V_OD, V_OQ};
        match self {
            PlantState::Lumped(_, x) => crate::plant::pcc_power([u[0], 0.0], [x[0], x[1]]),
            PlantState::Filtered(_, x) => {
                crate::plant::pcc_power([x[V_OD], x[V_OQ]], [x[F_I_OD], x[F_I_OQ]])
            }
        }
    }

    /// One RK4 step with u held.
    pub fn step(&mut self, u: &Input, h: f64) {
        match self {
            PlantState::Lumped(m, x) => *x = rk4_step(|x| m.rhs(x, u), x, h),
            PlantState::Filtered(m, x) => *x = rk4_step(|x| m.rhs(x, u), x, h),
        }
    }

    /// Change a plant parameter (for the filtered model r and l are the grid
    /// side r_g, L_g).
    pub fn set_param(&mut self, name: PlantParam, value: f64) {
        match self {
            PlantState::Lumped(m, _) => match name {
                PlantParam::R => m.params.r = value,
                PlantParam::L => m.params.l = value,
                PlantParam::Vg => m.params.vg = value,
                PlantParam::OmegaG => m.params.omega_g = value,
            },
            PlantState::Filtered(m, _) => match name {
                PlantParam::R => m.filter.r_g = value,
                PlantParam::L => m.filter.l_g = value,
                PlantParam::Vg => m.vg = value,
                PlantParam::OmegaG => m.omega_g = value,
            },
        }
    }

    /// The first state that is not finite or beyond its bound, as
    /// (name, unit, value, bound).
    pub fn divergence(
        &self,
        bound: &[f64; N_STATES],
    ) -> Option<(&'static str, &'static str, f64, f64)> {
        if let PlantState::Filtered(_, x) = self {
            for i in 0..N_FILTERED {
                if !x[i].is_finite() {
                    let (n, u) = FILTERED_STATES[i];
                    return Some((n, u, x[i], f64::INFINITY));
                }
            }
        }
        let y = self.output();
        for i in 0..N_STATES {
            if !y[i].is_finite() || y[i].abs() > bound[i] {
                return Some((STATES[i].name, STATES[i].unit, y[i], bound[i]));
            }
        }
        None
    }
}

/// A sampled controller: called every controller period with the measured
/// state, returns the input to hold.
pub trait Controller {
    /// The input for measurement `y` at time `t`.
    fn update(&mut self, t: f64, y: &State) -> Input;
    /// New current set-points from a set-point event.
    fn set_point(&mut self, t: f64, sp: SetPoint) -> Result<(), SimError>;
}

/// A gain matrix K (m x n, row-major): u = ue + K (x - xe).
pub type Gain = [[f64; N_STATES]; N_INPUTS];

/// An integral gain K_i (rows v_s, omega_s; columns the integrals of the
/// i_od, i_oq errors, A s): u = ue + K x~ + K_i z.
pub type IntegralGain = [[f64; 2]; N_INPUTS];

/// u = ue + K (y - xe), or u = ue (open loop) without K. Set-point events move
/// (xe, ue) to the equilibrium of the new references for the nominal model.
#[derive(Debug, Clone, PartialEq)]
pub struct StateFeedback {
    /// Nominal plant parameters, used for the equilibrium of new set-points.
    pub nominal: crate::params::PlantParams,
    /// Current operating point.
    pub target: Equilibrium,
    /// The gain (None: open loop, u = ue).
    pub gain: Option<Gain>,
}

impl Controller for StateFeedback {
    fn update(&mut self, _t: f64, y: &State) -> Input {
        let mut u = self.target.ue;
        if let Some(k) = &self.gain {
            for (ui, row) in u.iter_mut().zip(k) {
                for j in 0..N_STATES {
                    *ui += row[j] * (y[j] - self.target.xe[j]);
                }
            }
        }
        u
    }

    fn set_point(&mut self, t: f64, sp: SetPoint) -> Result<(), SimError> {
        self.target = equilibrium::from_currents(&self.nominal, sp.i_d, sp.i_q)
            .map_err(|source| SimError::Equilibrium { t, source })?;
        Ok(())
    }
}

/// Clamp u to the configured limits; returns whether any input was clipped.
pub fn saturate(u: &mut Input, limits: &Limits) -> bool {
    let mut clipped = false;
    for (v, lim) in u.iter_mut().zip([limits.v_s, limits.omega_s]) {
        if let Some([lo, hi]) = lim {
            let c = v.clamp(lo, hi);
            if c != *v {
                clipped = true;
                *v = c;
            }
        }
    }
    clipped
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum SimStatus {
    /// Reached the end time.
    Completed,
    /// Stopped: a state became non-finite or left its bound.
    Diverged {
        /// Time of detection (s).
        t: f64,
        /// The state.
        state: &'static str,
        /// Its unit.
        unit: &'static str,
        /// Its value.
        value: f64,
        /// The bound it crossed.
        bound: f64,
    },
}

impl std::fmt::Display for SimStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimStatus::Completed => f.write_str("completed"),
            SimStatus::Diverged {
                t,
                state,
                unit,
                value,
                bound,
            } => write!(
                f,
                "diverged at t = {} s: {state} = {value} {unit} (bound {bound} {unit})",
                time_text(*t)
            ),
        }
    }
}

impl std::fmt::Display for PlantKind {
    /// The name used on the command line and in data files.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PlantKind::Lumped => "lumped",
            PlantKind::Filtered => "filtered",
        })
    }
}

/// A time for a message: rounded to 1 ns, so that an accumulated
/// 0.10041000000000001 s reads 0.10041 s.
pub fn time_text(t: f64) -> f64 {
    (t * 1e9).round() / 1e9
}

/// One recorded sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    /// Time (s).
    pub t: f64,
    /// True output state.
    pub x: State,
    /// Measured state (with noise) last seen by the controller.
    pub y: State,
    /// Input applied.
    pub u: Input,
    /// Active and reactive power at the PCC.
    pub power: crate::plant::Power,
}

/// The result of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Records every `record_period`, and the last state.
    pub records: Vec<Record>,
    /// How the run ended.
    pub status: SimStatus,
    /// Controller samples at which saturation clipped an input.
    pub saturated_samples: usize,
    /// Controller samples in all.
    pub controller_samples: usize,
}

/// Everything a run needs besides the controller.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The configuration (simulation, limits, noise).
    pub config: Config,
    /// The plant.
    pub plant: PlantKind,
    /// Initial state in lumped coordinates (the filtered model starts at the
    /// phasor steady state for the initial input and this delta).
    pub x0: State,
    /// Seed of the noise generator.
    pub seed: u64,
    /// RMS of each measured channel for the uniform noise model (`der
    /// simulate` takes |xe|, the operating point's magnitude).
    pub noise_rms: State,
}

/// Run the scenario with a controller. Events are applied at the step nearest
/// to their time; an event after the end is an error.
pub fn simulate<C: Controller>(
    scenario: &Scenario,
    controller: &mut C,
) -> Result<Trajectory, SimError> {
    let cfg = &scenario.config;
    let s = &cfg.simulation;
    let dt = s.step;
    let ctrl_every = integer_ratio("simulation.controller_period", s.controller_period, dt)?;
    let rec_every = integer_ratio("simulation.record_period", s.record_period, dt)?;
    let n_steps = (s.duration / dt).round() as usize;
    for (i, e) in s.events.iter().enumerate() {
        if e.time() > s.duration {
            return Err(SimError::Config(ConfigError::Invalid {
                field: format!("simulation.events[{i}].t"),
                value: e.time().to_string(),
                reason: format!("after the end of the run (duration {} s)", s.duration),
            }));
        }
    }
    let mut events: Vec<(usize, EventSpec)> = s
        .events
        .iter()
        .map(|e| ((e.time() / dt).round() as usize, *e))
        .collect();
    events.sort_by_key(|(k, _)| *k);

    let mut rng = ChaCha8Rng::seed_from_u64(scenario.seed);
    let mut u = controller.update(0.0, &scenario.x0);
    let mut plant =
        PlantState::with_output(scenario.plant, cfg, &scenario.x0, u[crate::plant::OMEGA_S]);
    let noise = NoiseModel::new(&cfg.noise, &scenario.noise_rms);

    let mut records = Vec::with_capacity(n_steps / rec_every + 2);
    let mut y = plant.output();
    let (mut saturated, mut samples) = (0usize, 0usize);
    let mut next_event = 0;
    let mut status = SimStatus::Completed;
    for k in 0..=n_steps {
        let t = k as f64 * dt;
        while next_event < events.len() && events[next_event].0 <= k {
            match events[next_event].1 {
                EventSpec::SetPoint { i_d, i_q, .. } => {
                    controller.set_point(t, SetPoint { i_d, i_q })?
                }
                EventSpec::Parameter { name, value, .. } => plant.set_param(name, value),
            }
            next_event += 1;
        }
        if k % ctrl_every == 0 {
            let x = plant.output();
            let n = noise.sample(&mut rng);
            y = [x[0] + n[0], x[1] + n[1], x[2] + n[2]];
            u = controller.update(t, &y);
            if saturate(&mut u, &cfg.limits) {
                saturated += 1;
            }
            samples += 1;
        }
        if k % rec_every == 0 || k == n_steps {
            records.push(Record {
                t,
                x: plant.output(),
                y,
                u,
                power: plant.pcc_power(&u),
            });
        }
        if k == n_steps {
            break;
        }
        plant.step(&u, dt);
        if let Some((state, unit, value, bound)) = plant.divergence(&s.divergence_bound) {
            let t = (k + 1) as f64 * dt;
            records.push(Record {
                t,
                x: plant.output(),
                y,
                u,
                power: plant.pcc_power(&u),
            });
            status = SimStatus::Diverged {
                t,
                state,
                unit,
                value,
                bound,
            };
            break;
        }
    }
    Ok(Trajectory {
        records,
        status,
        saturated_samples: saturated,
        controller_samples: samples,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_and_plant_read_as_words_and_rounded_times() {
        let s = SimStatus::Diverged {
            t: 0.10041000000000001,
            state: "i_od",
            unit: "A",
            value: -3855.0,
            bound: 1000.0,
        };
        assert_eq!(
            s.to_string(),
            "diverged at t = 0.10041 s: i_od = -3855 A (bound 1000 A)"
        );
        assert_eq!(PlantKind::Filtered.to_string(), "filtered");
    }
    use crate::params::PlantParams;

    fn open_loop(cfg: &Config, x0: State, ue: Input) -> StateFeedback {
        StateFeedback {
            nominal: cfg.plant,
            target: Equilibrium { xe: x0, ue },
            gain: None,
        }
    }

    #[test]
    fn simulator_rl_step_matches_closed_form() {
        // vg = 0 and omega_s = omega_g = 0 reduce the lumped model to an RL
        // circuit in i_od: i(t) = v/r (1 - exp(-r t / L)).
        let mut cfg = Config {
            plant: PlantParams {
                vg: 0.0,
                omega_g: 0.0,
                ..PlantParams::default()
            },
            ..Config::default()
        };
        cfg.simulation.duration = 5e-3;
        let sc = Scenario {
            config: cfg.clone(),
            plant: PlantKind::Lumped,
            x0: [0.0; 3],
            seed: 0,
            noise_rms: [0.0; 3],
        };
        let v = 50.0;
        let traj = simulate(&sc, &mut open_loop(&cfg, [0.0; 3], [v, 0.0])).expect("runs");
        assert_eq!(traj.status, SimStatus::Completed);
        let (l, r) = (cfg.plant.l, cfg.plant.r);
        for rec in &traj.records {
            let exact = v / r * (1.0 - (-r * rec.t / l).exp());
            assert!(
                (rec.x[0] - exact).abs() < 1e-9,
                "t = {}: {} vs {exact}",
                rec.t,
                rec.x[0]
            );
            assert_eq!(rec.x[1], 0.0);
        }
        assert!((traj.records.last().map(|r| r.t).unwrap_or(0.0) - 5e-3).abs() < 1e-12);
    }

    #[test]
    fn equilibrium_stays_put_and_divergence_is_reported() {
        let cfg = Config::default();
        let eq = equilibrium::from_currents(&cfg.plant, 15.0, 10.0).expect("eq");
        let sc = Scenario {
            config: cfg.clone(),
            plant: PlantKind::Lumped,
            x0: eq.xe,
            seed: 0,
            noise_rms: [0.0; 3],
        };
        let traj = simulate(&sc, &mut open_loop(&cfg, eq.xe, eq.ue)).expect("runs");
        let last = traj.records.last().expect("records");
        assert!((last.x[0] - 15.0).abs() < 1e-8 && (last.x[1] - 10.0).abs() < 1e-8);

        // A huge positive gain on i_od makes the loop unstable.
        let mut ctl = open_loop(&cfg, eq.xe, eq.ue);
        ctl.gain = Some([[50.0, 0.0, 0.0], [0.0, 0.0, 0.0]]);
        let sc2 = Scenario {
            x0: [eq.xe[0] + 0.1, eq.xe[1], eq.xe[2]],
            ..sc
        };
        let traj = simulate(&sc2, &mut ctl).expect("runs");
        match traj.status {
            SimStatus::Diverged { state, value, .. } => {
                assert_eq!(state, "i_od");
                assert!(value.abs() > 1e3 || !value.is_finite());
            }
            other => panic!("expected divergence, got {other}"),
        }
    }

    #[test]
    fn saturation_clips_to_limits() {
        let lim = Limits {
            v_s: Some([0.0, 400.0]),
            omega_s: None,
        };
        let mut u = [450.0, 1000.0];
        assert!(saturate(&mut u, &lim));
        assert_eq!(u, [400.0, 1000.0]);
        let mut u = [300.0, 1000.0];
        assert!(!saturate(&mut u, &lim));
    }

    #[test]
    fn saturation_binds_in_closed_loop_and_noise_repeats() {
        let mut cfg = Config::default();
        cfg.simulation.duration = 0.05;
        cfg.limits.v_s = Some([0.0, 425.0]);
        cfg.noise.kind = crate::params::NoiseKind::Gaussian;
        let eq = equilibrium::from_currents(&cfg.plant, 15.0, 10.0).expect("eq");
        let sc = Scenario {
            config: cfg.clone(),
            plant: PlantKind::Filtered,
            x0: [0.0, 0.0, eq.xe[2]],
            seed: 3,
            noise_rms: eq.xe.map(f64::abs),
        };
        let run = || {
            let mut ctl = open_loop(&cfg, eq.xe, eq.ue);
            ctl.gain = Some([[-2.0, 0.0, 0.0], [0.0, 0.0, 100.0]]);
            simulate(&sc, &mut ctl).expect("runs")
        };
        let a = run();
        assert_eq!(a.status, SimStatus::Completed);
        // From zero current, u1 = ue1 + 2 * 15 = 449 V is clipped to 425 V.
        assert!(a.saturated_samples > 0, "{}", a.saturated_samples);
        assert!(a.records.iter().all(|r| r.u[0] <= 425.0));
        assert_eq!(a, run(), "seeded noise repeats");
        assert!(
            a.records.iter().any(|r| r.y[0] != r.x[0]),
            "noise reaches the measurement"
        );
    }

    #[test]
    fn set_point_and_parameter_events_apply_at_their_time() {
        let mut cfg = Config::default();
        cfg.simulation.duration = 0.1;
        cfg.simulation.events = vec![EventSpec::SetPoint {
            t: 0.05,
            i_d: 20.0,
            i_q: 0.0,
        }];
        let eq = equilibrium::from_currents(&cfg.plant, 15.0, 10.0).expect("eq");
        let mut ctl = open_loop(&cfg, eq.xe, eq.ue);
        let sc = Scenario {
            config: cfg.clone(),
            plant: PlantKind::Lumped,
            x0: eq.xe,
            seed: 0,
            noise_rms: [0.0; 3],
        };
        let traj = simulate(&sc, &mut ctl).expect("runs");
        let before = traj.records.iter().find(|r| r.t > 0.049).expect("rec");
        assert!((before.x[0] - 15.0).abs() < 1e-6);
        // Open loop: the held input jumps to the new equilibrium's ue.
        let new_eq = equilibrium::from_currents(&cfg.plant, 20.0, 0.0).expect("eq");
        let after = traj.records.iter().find(|r| r.t > 0.0501).expect("rec");
        assert_eq!(after.u, new_eq.ue);
        assert_eq!(before.u, eq.ue);

        // A grid-voltage drop moves the open-loop currents away.
        cfg.simulation.events = vec![EventSpec::Parameter {
            t: 0.05,
            name: PlantParam::Vg,
            value: 370.0,
        }];
        let sc = Scenario {
            config: cfg.clone(),
            ..sc
        };
        let traj = simulate(&sc, &mut open_loop(&cfg, eq.xe, eq.ue)).expect("runs");
        let last = traj.records.last().expect("rec");
        assert!((last.x[0] - 15.0).abs() > 1.0, "{:?}", last.x);
    }
}

//! The switched converter's run behind a stiff grid: the controller sampled
//! once per carrier period around the model of [`crate::plant::switched`],
//! integrated as `switched.integrator` says (exact between switching
//! instants by default, RK4 for the bridge-averaged model).

use super::{saturate, Controller, SimError, SimStatus};
use crate::params::{Config, ConfigError, SetPoint};
use crate::plant::switched::exact::{ExactTables, LinearGridSide};
use crate::plant::switched::{
    ConverterKind, Integrator, PeriodSummary, StiffGrid, SwitchedDer, DER_STATES, STIFF_STATES,
};
use crate::signals::{State, STATES};

/// The result of a run behind a stiff grid.
#[derive(Debug, Clone, PartialEq)]
pub struct SwitchedRun {
    /// One summary per carrier period.
    pub periods: Vec<PeriodSummary>,
    /// How the run ended.
    pub status: SimStatus,
    /// Periods with saturated inputs (configured limits).
    pub saturated_periods: usize,
    /// Periods with over-modulation (|m| clamped to 1).
    pub overmodulated_periods: usize,
}

/// Run the converter behind the stiff grid of `config.plant` (vg, omega_g)
/// through the grid-side filter of `config.filter`, with the controller
/// sampled once per carrier period, from the steady state whose output is
/// `x0` = [i_od, i_oq, delta] (converter angle 0 at t = 0), for `duration`
/// seconds; `set_points` are (time, new current references) handed to the
/// controller at the first period starting at or after their time.
pub fn simulate_stiff_grid<C: Controller + ?Sized>(
    config: &Config,
    kind: ConverterKind,
    controller: &mut C,
    x0: &State,
    duration: f64,
    set_points: &[(f64, SetPoint)],
) -> Result<SwitchedRun, SimError> {
    config.switched.validate()?;
    let sp = config.switched;
    let grid = StiffGrid {
        vg: config.plant.vg,
        omega_g: config.plant.omega_g,
    };
    let t_c = sp.period();
    let n_periods = (duration / t_c).round() as usize;
    let mut u = controller.update(0.0, x0);
    let der_x = SwitchedDer::steady_state_states(config.filter, grid.vg, x0, u[1], 0.0);
    let mut x = [0.0; STIFF_STATES];
    x[..DER_STATES].copy_from_slice(&der_x);
    x[DER_STATES] = x0[2];
    let mut der = SwitchedDer::new(sp, kind, config.filter, config.pll, grid.omega_g, x0[2]);
    let mut g = grid;
    let tables = exact_tables(&der, &g.linear())?;
    let mut periods = Vec::with_capacity(n_periods);
    let mut pending: Vec<(f64, SetPoint)> = set_points.to_vec();
    pending.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut next = 0;
    let (mut saturated, mut overmod) = (0, 0);
    let mut status = SimStatus::Completed;
    let bound = config.simulation.divergence_bound;
    for k in 0..n_periods {
        let t = k as f64 * t_c;
        while next < pending.len() && pending[next].0 <= t + 1e-9 * t_c {
            controller.set_point(t, pending[next].1)?;
            next += 1;
        }
        let y = der.measure(&x);
        u = controller.update(t, &y);
        if saturate(&mut u, &config.limits) {
            saturated += 1;
        }
        let s = match &tables {
            Some(tb) => der.advance_period_exact(tb, &mut g, &mut x, t, y, u),
            None => der.advance_period(&mut g, &mut x, t, y, u),
        };
        overmod += usize::from(s.clamped);
        periods.push(s);
        let y_end = der.measure(&x);
        if let Some(i) = (0..3).find(|&i| !y_end[i].is_finite() || y_end[i].abs() > bound[i]) {
            let st = STATES[i];
            status = SimStatus::Diverged {
                t: t + t_c,
                state: st.name,
                unit: st.unit,
                value: y_end[i],
                bound: bound[i],
            };
            break;
        }
    }
    Ok(SwitchedRun {
        periods,
        status,
        saturated_periods: saturated,
        overmodulated_periods: overmod,
    })
}

/// The exact integrator's tables when `der` uses it (switched bridge,
/// `switched.integrator = "exact"`), else None (RK4).
pub fn exact_tables(
    der: &SwitchedDer,
    grid: &crate::plant::switched::exact::LinearGrid,
) -> Result<Option<ExactTables>, SimError> {
    if der.kind != ConverterKind::Switched || der.params.integrator != Integrator::Exact {
        return Ok(None);
    }
    ExactTables::new(der, grid).map(Some).map_err(|e| {
        SimError::Config(ConfigError::Invalid {
            field: "switched.integrator".into(),
            value: der.params.integrator.to_string(),
            reason: format!("the network's matrix exponential failed ({e}); use \"rk4\""),
        })
    })
}

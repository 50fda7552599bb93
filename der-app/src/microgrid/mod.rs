//! The three-bus microgrid study of Section 4.5 (Fig. 11-12): bus 1 the DER
//! (switched or bridge-averaged converter, [`crate::plant::switched`]) with a
//! controller supplied by the caller, bus 2 an aggregated wind farm with a
//! battery inverter, bus 3 the main grid, lines and RL loads
//! ([`network`], settings in [`params`]).
//!
//! ```text
//! Config --Network::new, initial_state (phasor steady state)--> x(0)
//!   every carrier period: y = [i_od, i_oq, delta] -> controller -> u = [v_c, omega_s]
//!   -> PWM edges -> exact propagation between switching instants (converter +
//!      network, plant::switched::exact), PLLs and bus-2 blocks once per period
//!      (or, with switched.integrator = "rk4" and for the averaged bridge, RK4
//!      steps with the blocks stepped along)
//!   -> records (bus voltages, DER P, Q, currents, wind, battery, grid) + CPU time
//! ```
//!
//! References: with [`References::PowerToCurrents`] each DER power
//! reference (P, Q) is mapped to current set-points by the exact eq. (5)
//! equilibrium of the nominal lumped plant (`equilibrium::from_power`) and
//! handed to `Controller::set_point` at its time (the plain state feedback
//! of the paper's current loop); with [`References::OwnedByController`] the
//! controller follows its own schedule (e.g. `control::pq` outer loops) and
//! the references are only recorded.

pub mod network;

/// The `[microgrid]` settings (in [`crate::params::microgrid`]).
pub use crate::params::microgrid as params;

use crate::equilibrium;
use crate::params::{Config, SetPoint};
use crate::plant::switched::exact::LinearGridSide;
use crate::plant::switched::{SwitchedDer, DER_STATES};
use crate::sim::switched::exact_tables;
use crate::sim::{saturate, Controller, SimError, SimStatus};
use network::{Network, MG_STATES};
use std::time::Instant;

pub use crate::params::MicrogridParams;

/// Who turns power references into the controller's set-points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum References {
    /// The simulator: eq. (5) equilibrium, then `Controller::set_point`.
    PowerToCurrents,
    /// The controller itself (it knows the schedule).
    OwnedByController,
}

/// One recorded sample (period means over the carrier period that ends at t
/// for the DER quantities; instantaneous for the network).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MicrogridRecord {
    /// Time (s).
    pub t: f64,
    /// Bus voltage magnitudes (per unit of nominal).
    pub v_pu: [f64; 3],
    /// DER P, Q at the filter capacitor (W, VAR), mean over the last period.
    pub der_power: [f64; 2],
    /// DER P, Q references (W, VAR).
    pub der_ref: [f64; 2],
    /// DER output current i_od, i_oq in the converter frame, period mean (A).
    pub i_o: [f64; 2],
    /// Current set-points i_d, i_q from the references (A); NaN when the
    /// controller owns the references ([`References::OwnedByController`]).
    pub i_ref: [f64; 2],
    /// Angle delta measured by the PLL (rad).
    pub delta: f64,
    /// Input held: v_c (V), omega_s (rad/s).
    pub u: [f64; 2],
    /// DER PLL frequency estimate (rad/s).
    pub omega_pll: f64,
    /// Wind farm P, Q (W, VAR).
    pub wind: [f64; 2],
    /// Battery P, Q (W, VAR).
    pub battery: [f64; 2],
    /// Battery state of charge.
    pub soc: f64,
    /// Main grid source P, Q into bus 3 (W, VAR).
    pub grid: [f64; 2],
}

/// Tracking of one reference segment: means over its last 20 % (at most 0.2 s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentTracking {
    /// Segment start and end (s).
    pub span: [f64; 2],
    /// References (W, VAR).
    pub reference: [f64; 2],
    /// Mean measured P, Q over the window (W, VAR).
    pub mean: [f64; 2],
    /// Mean error reference - measured (W, VAR).
    pub error: [f64; 2],
    /// Time after the segment start until the 10 ms trailing means of P and Q
    /// stay within 5 % of the step size (or of 5 % of |S*| for the first
    /// segment) of the segment's final mean, if reached (s).
    pub settling: Option<f64>,
    /// RMS of reference - measured over the whole segment (W, VAR).
    pub rms_error: [f64; 2],
}

/// The result of a microgrid run.
#[derive(Debug, Clone, PartialEq)]
pub struct MicrogridRun {
    /// Records every `record_period`.
    pub records: Vec<MicrogridRecord>,
    /// How the run ended.
    pub status: SimStatus,
    /// Tracking per reference segment.
    pub tracking: Vec<SegmentTracking>,
    /// Carrier periods with saturated inputs / with over-modulation.
    pub saturated_periods: usize,
    /// Carrier periods with |m| clamped to 1.
    pub overmodulated_periods: usize,
    /// Wall-clock time of the simulation loop (s).
    pub wall_time: f64,
    /// CPU time of the simulating thread over the loop (s), where the OS
    /// reports it (`CLOCK_THREAD_CPUTIME_ID`).
    pub cpu_time: Option<f64>,
    /// Simulated time (s).
    pub simulated_time: f64,
    /// Integration steps taken: RK4 steps, or intervals between switching
    /// instants for the exact integrator.
    pub steps: usize,
    /// The integrator of the switched bridge ("exact" or "rk4"; "rk4" for
    /// the bridge-averaged model).
    pub integrator: crate::params::Integrator,
}

impl MicrogridRun {
    /// Real-time factor on one core: CPU time of the simulating thread /
    /// simulated time (< 1: faster than real time); wall time where the CPU
    /// time is not available.
    pub fn real_time_factor(&self) -> f64 {
        self.cpu_time.unwrap_or(self.wall_time) / self.simulated_time.max(f64::MIN_POSITIVE)
    }

    /// Wall time / simulated time (includes waiting for a shared core).
    pub fn wall_real_time_factor(&self) -> f64 {
        self.wall_time / self.simulated_time.max(f64::MIN_POSITIVE)
    }

    /// How many times faster than real time on one core: simulated time /
    /// CPU time of the simulating thread (wall time where the CPU time is
    /// not available), the inverse of [`MicrogridRun::real_time_factor`].
    pub fn speed_up(&self) -> f64 {
        self.simulated_time
            / self
                .cpu_time
                .unwrap_or(self.wall_time)
                .max(f64::MIN_POSITIVE)
    }
}

/// CPU time of the calling thread (s): `clock_gettime` with
/// `CLOCK_THREAD_CPUTIME_ID` (exact to the nanosecond, unlike
/// `/proc/thread-self/schedstat`, which the kernel updates only at its
/// ticks, 4 ms here, too coarse for a 50 ms run). None where the clock is
/// not available.
pub fn thread_cpu_time() -> Option<f64> {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through the valid pointer.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    (rc == 0).then_some(ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9)
}

fn set_point_for(config: &Config, t: f64, pq: [f64; 2]) -> Result<SetPoint, SimError> {
    let eq = equilibrium::from_power(&config.plant, pq[0], pq[1])
        .map_err(|source| SimError::Equilibrium { t, source })?;
    Ok(SetPoint {
        i_d: eq.xe[0],
        i_q: eq.xe[1],
    })
}

/// Run the scenario of `config.microgrid` with `controller` on bus 1.
pub fn run<C: Controller + ?Sized>(
    config: &Config,
    controller: &mut C,
    references: References,
) -> Result<MicrogridRun, SimError> {
    config.validate()?;
    let mp = &config.microgrid;
    let sp = config.switched;
    let t_c = sp.period();
    let rec_every = crate::params::integer_ratio("microgrid.record_period", mp.record_period, t_c)?;
    let n_periods = (mp.duration / t_c).round() as usize;

    // Initial operating point: the equilibrium of the first references.
    let eq0 = equilibrium::from_power(&config.plant, mp.p0, mp.q0)
        .map_err(|source| SimError::Equilibrium { t: 0.0, source })?;
    let mut net = Network::new(config);
    let mut x = [0.0; MG_STATES];
    let v = net.initial_state(&mut x, [eq0.xe[0], eq0.xe[1]], eq0.xe[2]);
    let theta_s0 = v[0].arg() - eq0.xe[2];
    let v_pcc = v[0].norm() / net.ratio;
    let der_x = SwitchedDer::steady_state_states(
        config.filter,
        v_pcc,
        &eq0.xe,
        config.plant.omega_g,
        theta_s0,
    );
    x[..DER_STATES].copy_from_slice(&der_x);
    let mut der = SwitchedDer::new(
        sp,
        mp.converter,
        config.filter,
        config.pll,
        config.plant.omega_g,
        v[0].arg(),
    );
    let tables = exact_tables(&der, &LinearGridSide::<MG_STATES>::linear(&net))?;
    let integrator = if tables.is_some() {
        crate::params::Integrator::Exact
    } else {
        crate::params::Integrator::Rk4
    };
    // Current set-points are known only when the simulator sets them.
    let mut i_ref = match references {
        References::PowerToCurrents => [eq0.xe[0], eq0.xe[1]],
        References::OwnedByController => [f64::NAN; 2],
    };
    if references == References::PowerToCurrents {
        controller.set_point(0.0, set_point_for(config, 0.0, [mp.p0, mp.q0])?)?;
    }
    let mut next_step = 0;
    let bound = config.simulation.divergence_bound;
    let mut records = Vec::with_capacity(n_periods / rec_every + 2);
    let (mut saturated, mut overmod, mut steps) = (0, 0, 0usize);
    let mut status = SimStatus::Completed;
    let start = Instant::now();
    let cpu_start = thread_cpu_time();
    let mut last = None;
    // The measurement of the state at the period start (the end of the
    // previous period's, which the divergence check already took).
    let mut y = der.measure(&x);
    for k in 0..=n_periods {
        let t = k as f64 * t_c;
        if let Some(s) = last {
            if k % rec_every == 0 {
                records.push(record(config, &net, &der, &x, t, &s, i_ref));
            }
        }
        if k == n_periods {
            break;
        }
        while next_step < mp.steps.len() && mp.steps[next_step].t <= t + 1e-9 * t_c {
            let s = mp.steps[next_step];
            if references == References::PowerToCurrents {
                let sp = set_point_for(config, t, [s.p, s.q])?;
                i_ref = [sp.i_d, sp.i_q];
                controller.set_point(t, sp)?;
            }
            next_step += 1;
        }
        let mut u = controller.update(t, &y);
        if saturate(&mut u, &config.limits) {
            saturated += 1;
        }
        let s = match &tables {
            Some(tb) => der.advance_period_exact(tb, &mut net, &mut x, t, y, u),
            None => der.advance_period(&mut net, &mut x, t, y, u),
        };
        steps += s.steps;
        overmod += usize::from(s.clamped);
        last = Some(s);
        let y_end = der.measure(&x);
        y = y_end;
        let bad_net = x[DER_STATES..].iter().any(|v| !v.is_finite());
        if let Some(i) = (0..3).find(|&i| !y_end[i].is_finite() || y_end[i].abs() > bound[i]) {
            let st = crate::plant::STATES[i];
            status = SimStatus::Diverged {
                t: t + t_c,
                state: st.name,
                unit: st.unit,
                value: y_end[i],
                bound: bound[i],
            };
        } else if bad_net {
            status = SimStatus::Diverged {
                t: t + t_c,
                state: "network",
                unit: "",
                value: f64::NAN,
                bound: f64::INFINITY,
            };
        }
        if status != SimStatus::Completed {
            records.push(record(config, &net, &der, &x, t + t_c, &s, i_ref));
            break;
        }
    }
    let wall_time = start.elapsed().as_secs_f64();
    let cpu_time = match (cpu_start, thread_cpu_time()) {
        (Some(a), Some(b)) if b >= a => Some(b - a),
        _ => None,
    };
    let simulated_time = records.last().map_or(0.0, |r| r.t);
    let tracking = tracking(mp, &records);
    Ok(MicrogridRun {
        records,
        status,
        tracking,
        saturated_periods: saturated,
        overmodulated_periods: overmod,
        wall_time,
        cpu_time,
        simulated_time,
        steps,
        integrator,
    })
}

fn record(
    config: &Config,
    net: &Network,
    der: &SwitchedDer,
    x: &[f64; MG_STATES],
    t: f64,
    s: &crate::plant::switched::PeriodSummary,
    i_ref: [f64; 2],
) -> MicrogridRecord {
    let v_nom = config.microgrid.v_peak();
    let v_pu = [0, 1, 2].map(|k| {
        let v = net.bus_voltage(x, k);
        v[0].hypot(v[1]) / v_nom
    });
    let (wind, battery) = net.bus2_power(x);
    MicrogridRecord {
        t,
        v_pu,
        der_power: s.mean_power,
        der_ref: config
            .microgrid
            .reference(t - 0.5 * config.switched.period()),
        i_o: s.mean_i_o,
        i_ref,
        delta: s.y[2],
        u: s.u,
        omega_pll: der.pll.frequency(&der.pll_state),
        wind,
        battery,
        soc: net.bus2.soc,
        grid: net.grid_power(x),
    }
}

/// Length of the trailing mean the settling test looks at (s).
pub const SETTLING_SMOOTHING: f64 = 0.01;

/// Tracking figures per reference segment.
fn tracking(mp: &MicrogridParams, records: &[MicrogridRecord]) -> Vec<SegmentTracking> {
    let mut bounds = vec![0.0];
    bounds.extend(mp.steps.iter().map(|s| s.t));
    bounds.push(mp.duration);
    let mut out = Vec::new();
    let mut prev_ref: Option<[f64; 2]> = None;
    for w in bounds.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b <= a {
            continue;
        }
        let reference = mp.reference(a);
        let window = (0.2 * (b - a)).min(0.2);
        let sel: Vec<&MicrogridRecord> = records
            .iter()
            .filter(|r| r.t > b - window && r.t <= b + 1e-12)
            .collect();
        if sel.is_empty() {
            continue;
        }
        let n = sel.len() as f64;
        let mean = [
            sel.iter().map(|r| r.der_power[0]).sum::<f64>() / n,
            sel.iter().map(|r| r.der_power[1]).sum::<f64>() / n,
        ];
        let band = match prev_ref {
            Some(p) => {
                let d = (reference[0] - p[0]).abs().max((reference[1] - p[1]).abs());
                0.05 * d.max(1e-9)
            }
            None => 0.05 * reference[0].hypot(reference[1]),
        };
        // Settling relative to the segment's final mean (the reached value),
        // so a steady offset does not hide the dynamics; on a trailing mean
        // over SETTLING_SMOOTHING, so the PWM ripple of the period means does
        // not count as not settled.
        let in_seg: Vec<&MicrogridRecord> =
            records.iter().filter(|r| r.t > a && r.t <= b).collect();
        let smoothed: Vec<[f64; 2]> = (0..in_seg.len())
            .map(|i| {
                let from = in_seg[..=i]
                    .iter()
                    .rposition(|r| r.t <= in_seg[i].t - SETTLING_SMOOTHING)
                    .map_or(0, |j| j + 1);
                let w = &in_seg[from..=i];
                let n = w.len() as f64;
                [0, 1].map(|c| w.iter().map(|r| r.der_power[c]).sum::<f64>() / n)
            })
            .collect();
        let last_out = smoothed
            .iter()
            .rposition(|p| (p[0] - mean[0]).abs() > band || (p[1] - mean[1]).abs() > band);
        let settling = match last_out {
            None => Some(0.0),
            Some(i) if i + 1 < in_seg.len() => Some(in_seg[i + 1].t - a),
            Some(_) => None,
        };
        let ns = in_seg.len().max(1) as f64;
        let rms = |c: usize| {
            (in_seg
                .iter()
                .map(|r| (r.der_ref[c] - r.der_power[c]).powi(2))
                .sum::<f64>()
                / ns)
                .sqrt()
        };
        out.push(SegmentTracking {
            span: [a, b],
            reference,
            mean,
            error: [reference[0] - mean[0], reference[1] - mean[1]],
            settling,
            rms_error: [rms(0), rms(1)],
        });
        prev_ref = Some(reference);
    }
    out
}

/// A short text summary: status, real-time factor, tracking per segment.
pub fn summary(config: &Config, run: &MicrogridRun, controller: &str) -> String {
    let mp = &config.microgrid;
    let mut s = String::new();
    s.push_str(&format!(
        "microgrid: {} converter ({} bridge, {} Hz), controller {controller}\n",
        mp.converter, config.switched.bridge, config.switched.f_sw
    ));
    s.push_str(&format!("status: {}\n", run.status));
    s.push_str(&format!(
        "simulated {:.3} s in {} CPU, {:.3} s wall ({} integrator, {} {}): real-time factor {:.4} \
         (CPU / simulated time; {:.1}x faster than real time; {} on one core{}; wall {:.4})\n",
        run.simulated_time,
        run.cpu_time
            .map_or("n/a".to_string(), |c| format!("{c:.4} s")),
        run.wall_time,
        run.integrator,
        run.steps,
        match run.integrator {
            crate::params::Integrator::Exact => "switching intervals",
            crate::params::Integrator::Rk4 => "RK4 steps",
        },
        run.real_time_factor(),
        run.speed_up(),
        if run.cpu_time.is_some() {
            "CPU time"
        } else {
            "wall time"
        },
        if cfg!(debug_assertions) {
            ", debug build"
        } else {
            ""
        },
        run.wall_real_time_factor()
    ));
    s.push_str(&format!(
        "saturated periods {}, over-modulated periods {}\n",
        run.saturated_periods, run.overmodulated_periods
    ));
    for t in &run.tracking {
        s.push_str(&format!(
            "[{:.2}, {:.2}] s: P* = {:.0} W, Q* = {:.0} VAR; mean of last part P = {:.1} W, Q = {:.1} VAR; \
             error {:.1} W, {:.1} VAR; RMS error {:.1} W, {:.1} VAR; settling {}\n",
            t.span[0],
            t.span[1],
            t.reference[0],
            t.reference[1],
            t.mean[0],
            t.mean[1],
            t.error[0],
            t.error[1],
            t.rms_error[0],
            t.rms_error[1],
            t.settling
                .map_or("not reached".to_string(), |v| format!("{v:.3} s")),
        ));
    }
    if let (Some(lo), Some(hi)) = (
        run.records
            .iter()
            .map(|r| r.v_pu[0])
            .min_by(|a, b| a.total_cmp(b)),
        run.records
            .iter()
            .map(|r| r.v_pu[0])
            .max_by(|a, b| a.total_cmp(b)),
    ) {
        s.push_str(&format!("bus-1 voltage range {lo:.4} .. {hi:.4} pu\n"));
    }
    s
}

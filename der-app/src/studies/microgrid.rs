//! The microgrid study of Section 4.5 as a unit: the DER's gain (designed
//! from data at run time unless one is given), the run with the P/Q outer
//! loops, and its report section (Fig. 12-style figures, tracking table,
//! real-time factor).
//!
//! ```text
//! Config --(setpoint := eq. (5) currents of (p0, q0))--> data experiment on the
//!   DER's own plant (averaged filtered model of config.filter, config.plant)
//!   --design (decay + gain limit, specs/der_program20_limited.lmi)--> K, verdict
//! K --P/Q outer loops (control::pq) + microgrid::run--> MicrogridRun
//!   --> figures (P, Q, currents; bus voltages, wind / battery / grid) + table
//! ```
//!
//! The paper's program (20) as printed gives a K with a pole near -1e5 rad/s
//! that over-modulates the switched bridge; the decay + gain-limit variant
//! keeps ||K|| <= 1000 (SI), which is why it is the default here.

use crate::microgrid::{run, summary, MicrogridRun, References};

use super::StudyError;
use crate::control::integral::IntegralFeedback;
use crate::control::pq::{PqController, PqSample, PqSettings, PqStep};
use crate::data::csv::microgrid_trajectory_csv;
use crate::data::experiment::{run_experiment, DesignData};
use crate::design::{design, DesignOutcome};
use crate::equilibrium;
use crate::params::{Config, SetPoint};
use crate::plant::LumpedModel;
use crate::report::figures::{microgrid_network_figure, microgrid_pq_figure};
use crate::report::format;
use crate::report::{ReportError, ReportWriter, Table};
use crate::sim::{Gain, PlantKind, StateFeedback};

/// Where the DER's gain came from.
#[derive(Debug, Clone)]
pub enum GainSource {
    /// Given by the user (`--k` / `--gain`).
    Given,
    /// Designed from data at run time (the default).
    Designed(Box<DesignOutcome>),
}

/// Which data-driven design the DER runs when no gain is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DesignChoice {
    /// Design both, run both, keep the one that tracks P and Q better
    /// (smaller sum of the segments' RMS P and Q errors).
    #[default]
    Auto,
    /// State feedback K (decay + gain limit).
    Plain,
    /// K with integral action on the current errors (the augmented design).
    Integral,
}

impl std::fmt::Display for DesignChoice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            DesignChoice::Auto => "auto",
            DesignChoice::Plain => "plain",
            DesignChoice::Integral => "integral",
        })
    }
}

/// Settings of a microgrid study beyond the config.
#[derive(Debug, Clone, Default)]
pub struct StudySettings {
    /// The design when no gain is given.
    pub design: DesignChoice,
    /// A gain that overrides the data-driven default.
    pub k: Option<Gain>,
    /// With `k`: its integral gain (integral action).
    pub k_i: Option<crate::sim::IntegralGain>,
    /// No P/Q outer loops: references -> eq. (5) -> current set-points.
    pub no_pq: bool,
    /// Inner bandwidth the outer loops are tuned against (rad/s) [default:
    /// slowest |Re lambda| of the lumped A + B K].
    pub inner_bandwidth: Option<f64>,
}

/// A finished study.
#[derive(Debug, Clone)]
pub struct MicrogridStudy {
    /// The configuration run.
    pub config: Config,
    /// The DER's gain.
    pub k: Gain,
    /// Its integral gain, when the integral design runs.
    pub k_i: Option<crate::sim::IntegralGain>,
    /// Which design ran and why (the scores of `auto`).
    pub selection: String,
    /// Its origin (with the design's verdict when designed).
    pub source: GainSource,
    /// Controller description.
    pub controller: String,
    /// The run.
    pub run: MicrogridRun,
    /// The outer loops' log (current references), when they ran.
    pub pq_log: Vec<PqSample>,
}

/// The plant the default gain's data are collected on: the averaged dq model
/// of the DER's own filter (config.filter) behind the config's grid.
pub const DEFAULT_GAIN_PLANT: PlantKind = PlantKind::Filtered;

/// Design the default gain: a data experiment (config.experiment) on the
/// DER's plant at the microgrid's initial operating point (p0, q0), then the
/// decay + gain-limit program.
pub fn design_default_gain(cfg: &Config) -> Result<(DesignOutcome, DesignData), StudyError> {
    design_default(cfg, false)
}

/// [`design_default_gain`], with integral action when `integral`.
pub fn design_default(
    cfg: &Config,
    integral: bool,
) -> Result<(DesignOutcome, DesignData), StudyError> {
    let mp = &cfg.microgrid;
    let eq = equilibrium::from_power(&cfg.plant, mp.p0, mp.q0)?;
    let mut c = cfg.clone();
    c.setpoint = SetPoint {
        i_d: eq.xe[0],
        i_q: eq.xe[1],
    };
    let out = run_experiment(&c, DEFAULT_GAIN_PLANT)?;
    let data = DesignData::from_data_set(&out.data, &c.plant);
    let options = crate::design::DesignOptions {
        integral,
        ..crate::studies::limited_design_options()
    };
    let o = design(&data, &options)?;
    Ok((o, data))
}

/// One candidate run: the run, the outer loops' log, the controller text.
type CandidateRun = (MicrogridRun, Vec<PqSample>, String);

/// The sum over the segments of the RMS P (W) and Q (VAR) errors; infinite
/// when the run did not complete.
pub fn tracking_score(run: &MicrogridRun) -> f64 {
    if run.status != crate::sim::SimStatus::Completed {
        return f64::INFINITY;
    }
    run.tracking
        .iter()
        .map(|s| s.rms_error[0] + s.rms_error[1])
        .sum()
}

/// Run the network with `inner` as the current controller (with or without
/// the P/Q loops); `slowest` is the inner loop's slowest |Re lambda|.
fn run_with<C: crate::sim::Controller>(
    cfg: &Config,
    settings: &StudySettings,
    mut inner: C,
    slowest: Result<f64, String>,
    name: &str,
) -> Result<CandidateRun, StudyError> {
    if settings.no_pq {
        let run = run(cfg, &mut inner, References::PowerToCurrents)?;
        return Ok((
            run,
            Vec::new(),
            format!("{name}, references through eq. (5)"),
        ));
    }
    let wi = match settings.inner_bandwidth {
        Some(w) if w.is_finite() && w > 0.0 => w,
        Some(w) => {
            return Err(StudyError::Setting {
                setting: "inner_bandwidth",
                message: format!("{w}: must be > 0"),
            })
        }
        None => slowest.map_err(|message| StudyError::Setting {
            setting: "k",
            message,
        })?,
    };
    let mp = &cfg.microgrid;
    let eq = equilibrium::from_power(&cfg.plant, mp.p0, mp.q0)?;
    let mut pq = PqSettings::ten_times_slower(wi, cfg.switched.period(), cfg);
    // The switched model's PLL at the PCC already supplies delta.
    pq.pll = None;
    let steps = mp.steps.iter().map(PqStep::from).collect();
    let log_every = crate::params::integer_ratio(
        "microgrid.record_period",
        mp.record_period,
        cfg.switched.period(),
    )?;
    let mut ctl = PqController::new(inner, pq, mp.p0, mp.q0, steps, eq.ue, log_every)?;
    let run = run(cfg, &mut ctl, References::OwnedByController)?;
    Ok((
        run,
        ctl.log,
        format!(
            "{name} in P/Q outer loops (wi = {wi:.1} rad/s, wo = {:.1} rad/s)",
            pq.outer_bandwidth
        ),
    ))
}

/// The slowest |Re lambda| of a stable loop, or why it is not stable.
fn slowest_mode(ev: &[faer::c64]) -> Result<f64, String> {
    let slowest = ev.iter().map(|e| -e.re).fold(f64::INFINITY, f64::min);
    if slowest.is_finite() && slowest > 0.0 {
        Ok(slowest)
    } else {
        Err(format!(
            "the loop is not stable at the initial equilibrium (eigenvalues {}); give an inner \
             bandwidth or run without the P/Q loops",
            format::eigenvalues(ev)
        ))
    }
}

/// Run the study: the gain (given or designed), the outer loops, the run.
/// Without a given gain the design is `settings.design`; `auto` runs the
/// plain and the integral design and keeps the better tracker.
pub fn run_study(cfg: &Config, settings: &StudySettings) -> Result<MicrogridStudy, StudyError> {
    cfg.validate()?;
    let mp = cfg.microgrid.clone();
    let eq = equilibrium::from_power(&cfg.plant, mp.p0, mp.q0)?;
    let (am, bm) = LumpedModel::new(cfg.plant).linearize(&eq.xe, &eq.ue);
    let plain = |k: Gain| StateFeedback {
        nominal: cfg.plant,
        target: eq,
        gain: Some(k),
    };
    let plain_slowest = |k: &Gain| slowest_mode(&crate::num::closed_loop_eigenvalues(&am, &bm, k));
    // K, with K_i when given; `bandwidth` overrides the inner bandwidth the
    // outer loops of an integral loop are tuned against.
    let run_gain =
        |k: Gain, k_i: Option<crate::sim::IntegralGain>, bandwidth: Option<f64>| match k_i {
            Some(ki) => {
                let slowest = bandwidth.map(Ok).unwrap_or_else(|| {
                    slowest_mode(
                        &crate::design::integral::closed_loop_eigenvalues(&am, &bm, &k, &ki)
                            .unwrap_or_default(),
                    )
                });
                let inner =
                    IntegralFeedback::new(cfg.plant, eq, k, ki, cfg.switched.period(), cfg.limits);
                run_with(
                    cfg,
                    settings,
                    inner,
                    slowest,
                    "state feedback K with integral action K_i",
                )
            }
            None => run_with(
                cfg,
                settings,
                plain(k),
                plain_slowest(&k),
                "state feedback K",
            ),
        };
    if let Some(k) = settings.k {
        let (run, pq_log, controller) = run_gain(k, settings.k_i, None)?;
        return Ok(MicrogridStudy {
            config: cfg.clone(),
            k,
            k_i: settings.k_i,
            selection: "the given gain".into(),
            source: GainSource::Given,
            controller,
            run,
            pq_log,
        });
    }
    let wanted: &[bool] = match settings.design {
        DesignChoice::Auto => &[false, true],
        DesignChoice::Plain => &[false],
        DesignChoice::Integral => &[true],
    };
    // The integrators' slowest mode on the lumped model (about -0.01 rad/s
    // for the filtered plant's data) says little about the inner loop on the
    // DER's own plant; a designed integral loop's outer loops are tuned
    // against the decay rate the program imposes instead.
    let alpha = match crate::studies::limited_design_options().program {
        crate::design::ProgramChoice::Limited { alpha, .. } => alpha,
        _ => 50.0,
    };
    let mut candidates = Vec::new();
    let mut refused = Vec::new();
    for &integral in wanted {
        let (o, _) = design_default(cfg, integral)?;
        let label = if integral { "integral" } else { "plain" };
        let Some(k) = o.k else {
            refused.push(format!("{label}: no K ({})", o.verdict()));
            continue;
        };
        let candidate = run_gain(k, o.k_i.filter(|_| integral), Some(alpha))?;
        let score = tracking_score(&candidate.0);
        candidates.push((label, o, candidate, score));
    }
    if candidates.is_empty() {
        return Err(StudyError::Setting {
            setting: "k",
            message: format!(
                "the data-driven design of the DER's default gain gave no K ({}); give one",
                refused.join("; ")
            ),
        });
    }
    let scores: Vec<String> = candidates
        .iter()
        .map(|(l, _, _, sc)| format!("{l} {sc:.1}"))
        .collect();
    let best = candidates
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .3.total_cmp(&b.1 .3))
        .map(|(i, _)| i)
        .unwrap_or(0);
    let (label, o, (run, pq_log, controller), _) = candidates.swap_remove(best);
    let selection = match settings.design {
        DesignChoice::Auto => format!(
            "the {label} design: it tracks better (sum of the segments' RMS P and Q errors, \
             W + VAR: {}){}",
            scores.join(", "),
            if refused.is_empty() {
                String::new()
            } else {
                format!("; {}", refused.join("; "))
            }
        ),
        _ => format!("the {label} design (--design {})", settings.design),
    };
    Ok(MicrogridStudy {
        config: cfg.clone(),
        k: o.k.unwrap_or_default(),
        k_i: o.k_i,
        selection,
        source: GainSource::Designed(Box::new(o)),
        controller,
        run,
        pq_log,
    })
}

/// K as text.
pub fn gain_text(k: &Gain) -> String {
    format!("K = {}", format::gain(k))
}

impl MicrogridStudy {
    /// Where K came from (without K and the verdict).
    fn gain_origin(&self) -> String {
        format!(
            "K designed at run time from a data experiment on the DER's plant ({} model, \
             operating point P = {} W, Q = {} VAR) with specs/der_program20_limited.lmi \
             (alpha 50, kmax 1000){}; runs {}",
            DEFAULT_GAIN_PLANT,
            self.config.microgrid.p0,
            self.config.microgrid.q0,
            if self.k_i.is_some() {
                ", on the state augmented with the integrals of the current errors"
            } else {
                ""
            },
            self.selection,
        )
    }

    /// Which K ran, and what its design certified.
    pub fn gain_description(&self) -> String {
        let gains = match &self.k_i {
            Some(ki) => format!(
                "{}, K_i = {}",
                gain_text(&self.k),
                format::integral_gain(ki)
            ),
            None => gain_text(&self.k),
        };
        match &self.source {
            GainSource::Given => format!("{gains} (given with --k / --gain)\n"),
            GainSource::Designed(o) => format!(
                "{}; {}\n{}\n",
                gains,
                self.gain_origin(),
                format::verdict(o)
            ),
        }
    }

    /// The terminal summary (run, tracking, gain).
    pub fn summary(&self) -> String {
        let mut s = summary(&self.config, &self.run, &self.controller);
        s.push_str(&self.gain_description());
        s
    }

    /// The trajectory CSV.
    pub fn trajectory_csv(&self) -> String {
        microgrid_trajectory_csv(
            &self.config,
            &self.run,
            &format!("{}; {}", self.controller, gain_text(&self.k)),
        )
    }
}

/// Tracking after each reference step: settling (5 % band), steady error
/// (mean over the segment's last 20 %, at most 0.2 s), RMS over the segment.
pub fn tracking_table(run: &MicrogridRun) -> Table {
    let mut t = Table::new(&[
        "segment [s]",
        "P* [W]",
        "Q* [VAR]",
        "settling 5 % [s]",
        "steady error P [W]",
        "steady error Q [VAR]",
        "RMS error P [W]",
        "RMS error Q [VAR]",
    ]);
    for s in &run.tracking {
        t.row(vec![
            format!("{:.2} - {:.2}", s.span[0], s.span[1]),
            format!("{:.0}", s.reference[0]),
            format!("{:.0}", s.reference[1]),
            s.settling
                .map_or("not reached".into(), |v| format!("{v:.3}")),
            format!("{:.1}", s.error[0]),
            format!("{:.1}", s.error[1]),
            format!("{:.1}", s.rms_error[0]),
            format!("{:.1}", s.rms_error[1]),
        ]);
    }
    t
}

/// Append the study to a report: settings, gain and verdict, run status and
/// real-time factor, tracking table, the two figures, the trajectory CSV.
pub fn write_section(w: &mut ReportWriter, study: &MicrogridStudy) -> Result<(), ReportError> {
    let cfg = &study.config;
    let mp = &cfg.microgrid;
    let r = &study.run;
    w.paragraph(&format!(
        "Three-bus microgrid (paper Section 4.5, Figs. 11-12): bus 1 the DER ({} converter, {} bridge, \
         f_sw = {} Hz, v_dc = {} V, behind an ideal transformer to {} kV), bus 2 an aggregated \
         wind farm with a battery inverter (documented simplified models, `src/microgrid/network.rs`), \
         bus 3 the main grid ({} MVA short-circuit power); {} lines; P {} -> {} W, Q {} -> {} VAR \
         as scheduled in the config. Controller: {}.",
        mp.converter,
        cfg.switched.bridge,
        cfg.switched.f_sw,
        cfg.switched.v_dc,
        mp.v_ll_rms / 1e3,
        mp.grid_s_sc / 1e6,
        mp.lines.len(),
        mp.p0,
        mp.steps.last().map_or(mp.p0, |s| s.p),
        mp.q0,
        mp.steps.last().map_or(mp.q0, |s| s.q),
        study.controller
    ));
    match &study.source {
        GainSource::Given => w.paragraph(&study.gain_description()),
        GainSource::Designed(o) => {
            w.paragraph(&format!("{}:", study.gain_origin()));
            w.code(&format!("{}{}\n", format::design(o), format::verdict(o)));
        }
    }
    w.paragraph(&format!(
        "Status: **{}**. Simulated {:.3} s in {} CPU time on one core ({:.3} s wall; {} \
         integrator): real-time factor **{:.4}** (CPU / simulated time, {:.1}x faster than \
         real time){} (wall {:.4}). Over-modulated carrier periods: {}; saturated inputs: {}.",
        r.status,
        r.simulated_time,
        r.cpu_time
            .map_or("n/a".to_string(), |c| format!("{c:.4} s")),
        r.wall_time,
        r.integrator,
        r.real_time_factor(),
        r.speed_up(),
        if cfg!(debug_assertions) {
            " (debug build)"
        } else {
            ""
        },
        r.wall_real_time_factor(),
        r.overmodulated_periods,
        r.saturated_periods
    ));
    w.paragraph(
        "Tracking of the DER's P and Q (at the filter capacitor) after each reference step: \
         settling: the 10 ms trailing means of P and Q stay in a 5 % band of the step around the value reached, steady error = \
         reference - mean over the segment's last 20 % (at most 0.2 s), RMS of reference - \
         measured over the whole segment (including the step response).",
    );
    w.table(&tracking_table(r));
    w.paragraph(
        "Start-up: the network starts in the phasor steady state with the DER at the lumped \
         model's equilibrium (xe, ue) for (p0, q0), whose v_g = 380 V is not the actual PCC \
         voltage (bus 1 at about 0.985 pu) and whose L folds the filter; u = ue is therefore \
         not the DER's steady input, and the first tenths of a second show the outer loops \
         removing that mismatch (it is in the first segment's RMS error).",
    );
    w.figure(
        "microgrid_der",
        &microgrid_pq_figure(
            r,
            &study.pq_log,
            "Microgrid: DER P, Q and currents (Fig. 12)",
        ),
    )?;
    w.figure(
        "microgrid_network",
        &microgrid_network_figure(r, "Microgrid: bus voltages and bus-2 / grid powers"),
    )?;
    w.attach("microgrid_trajectory.csv", &study.trajectory_csv())?;
    w.paragraph("Trajectory: [microgrid_trajectory.csv](microgrid_trajectory.csv).");
    Ok(())
}

//! The work of `der validate` and `der compare`: run the studies for a given
//! gain K, write the report directory, and return the terminal summary.

use super::StudyError;
use crate::control::integral::{Feedback, IntegralFeedback};
use crate::control::{PqSettings, VectorControl, VectorSettings};
use crate::data::experiment::DesignData;
use crate::design::remainder::{paper_dr, remainder_test_design, RemainderTest};
use crate::equilibrium;
use crate::params::Config;
use crate::plant::LumpedModel;
use crate::report::figures::{comparison_figure, currents_figure, pq_comparison_figure, pq_figure};
use crate::report::{format, ReportWriter, Table, Tone};
use crate::sim::{Gain, IntegralGain, PlantKind, StateFeedback};
use crate::validate::validate_controller;
use crate::validate::{
    bandwidth_from_settling, closed_loop_eigenvalues, compare, pq_tracking, scenario_for, validate,
    PqReport, PqScenario, ValidateError, ValidationReport, ValidationScenario,
};
use std::path::Path;

/// What the command prints, and whether any run diverged.
#[derive(Debug, Clone, PartialEq)]
pub struct StudySummary {
    /// Terminal text.
    pub text: String,
    /// True when a closed-loop run diverged (exit code 2).
    pub diverged: bool,
}

/// Options of `der validate`.
#[derive(Debug, Clone)]
pub struct ValidateOptions {
    /// Scenarios to run.
    pub scenarios: Vec<ValidationScenario>,
    /// Run the P/Q tracking study.
    pub pq: bool,
    /// Data set for the remainder test (with the paper's structured DR = E DD).
    pub data: Option<DesignData>,
    /// DD = scale * I_2 of the remainder test.
    pub dd_scale: f64,
    /// Put K, eig(A + B K) and the remainder test in the terminal text (the
    /// sub-report always has them); off where a design summary printed them.
    pub summary: bool,
    /// K_i of an integral-action design: the controller is then u = ue +
    /// K x~ + K_i z ([`IntegralFeedback`]).
    pub integral: Option<IntegralGain>,
}

/// The controller of a validation: K, with K_i when given.
fn feedback(
    cfg: &Config,
    k: &Gain,
    k_i: Option<&IntegralGain>,
    eq: crate::equilibrium::Equilibrium,
) -> Feedback {
    match k_i {
        Some(ki) => Feedback::Integral(IntegralFeedback::new(
            cfg.plant,
            eq,
            *k,
            *ki,
            cfg.simulation.controller_period,
            cfg.limits,
        )),
        None => Feedback::Plain(StateFeedback {
            nominal: cfg.plant,
            target: eq,
            gain: Some(*k),
        }),
    }
}

fn gain_text(k: &Gain) -> String {
    format!("K = {}", format::gain(k))
}

/// Metrics table of one validation report (one row per segment and channel).
pub fn metrics_table(r: &ValidationReport) -> Table {
    let mut t = Table::new(&[
        "segment [s]",
        "reference (i_d, i_q) [A]",
        "settling 2 % [s]",
        "channel",
        "step [A]",
        "overshoot [%]",
        "steady-state error [A]",
        "RMS error [A]",
        "peak v_s [V]",
        "omega_s range [rad/s]",
    ]);
    for m in &r.segments {
        for (k, c) in m.channels.iter().enumerate() {
            let first = k == 0;
            t.row(vec![
                if first {
                    format!("{:.3} - {:.3}", m.t_start, m.t_end)
                } else {
                    String::new()
                },
                if first {
                    format!("{:.2}, {:.2}", m.reference.xe[0], m.reference.xe[1])
                } else {
                    String::new()
                },
                if first {
                    m.settling_time.map_or(
                        if m.completed {
                            "not settled".into()
                        } else {
                            "diverged".into()
                        },
                        |s| format!("{s:.4}"),
                    )
                } else {
                    String::new()
                },
                c.name.to_string(),
                format!("{:.3}", c.step),
                c.overshoot_percent
                    .map_or("-".into(), |o| format!("{o:.1}")),
                format!("{:.3e}", c.steady_state_error),
                format!("{:.3}", c.rms_error),
                if first {
                    format!("{:.1}", m.peak_v_s)
                } else {
                    String::new()
                },
                if first {
                    format!("{:.1} .. {:.1}", m.omega_s_range[0], m.omega_s_range[1])
                } else {
                    String::new()
                },
            ]);
        }
    }
    t
}

fn eigen_text(cfg: &Config, k: &Gain, k_i: Option<&IntegralGain>) -> Result<String, ValidateError> {
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)?;
    let (a, b) = LumpedModel::new(cfg.plant).linearize(&eq.xe, &eq.ue);
    if let Some(ki) = k_i {
        let ev =
            crate::design::integral::closed_loop_eigenvalues(&a, &b, k, ki).unwrap_or_default();
        return Ok(format!(
            "eig(A_a + B_a [K K_i]), analytic A, B of eq. (13) with the integrators at the \
             set-point (validation only): {}",
            format::eigenvalues(&ev)
        ));
    }
    let ev = closed_loop_eigenvalues(&a, &b, k);
    Ok(format!(
        "eig(A + B K), analytic A, B of eq. (13) at the set-point (validation only): {}",
        format::eigenvalues(&ev)
    ))
}

fn remainder_section(w: &mut ReportWriter, rt: &RemainderTest, dd: f64) {
    w.heading("Remainder bound: what the data say");
    w.paragraph(&format!(
        "Assumed bound R R' <= DR DR' with the paper's structure DR = E DD, E = [[1,0],[0,1],[0,0]], \
         DD = {dd} I_2, in the units of X1 (A/s, A/s, rad/s). The data-only lower bound \
         L = X1 Pi X1' (Pi: projector onto the complement of the row space of [X0; U0]) holds \
         for every A, B, so L not <= DR DR' proves the assumption false."
    ));
    w.code(&rt.describe());
}

/// Run `der validate` with gain `k` and write the report into `out`.
pub fn run_validate(
    cfg: &Config,
    k: &Gain,
    opts: &ValidateOptions,
    out: &Path,
) -> Result<StudySummary, StudyError> {
    let mut w = ReportWriter::new(out, "Closed-loop validation of K")?;
    let mut s = write_validation(&mut w, cfg, k, opts)?;
    let (path, _) = w.finish()?;
    s.text.push_str(&format!("report: {}\n", path.display()));
    Ok(s)
}

/// Append the validation of `k` (eigenvalues, remainder test, scenarios,
/// P/Q tracking) to a report, e.g. after a design section of `der report`.
pub fn write_validation(
    w: &mut ReportWriter,
    cfg: &Config,
    k: &Gain,
    opts: &ValidateOptions,
) -> Result<StudySummary, StudyError> {
    let mut text = String::new();
    let ki = opts.integral.as_ref();
    let gains = match ki {
        Some(ki) => format!("{}, K_i = {}", gain_text(k), format::integral_gain(ki)),
        None => gain_text(k),
    };
    if opts.summary {
        text.push_str(&format!("{gains}\n"));
    }
    w.paragraph(&format!(
        "Controller u = ue + K (x - xe){}, sampled every {} s with zero-order hold, on the \
         nonlinear plant (RK4 step {} s). {gains}",
        if ki.is_some() {
            " + K_i z, z' = i_ref - i (integral action, conditional integration at the limits)"
        } else {
            ""
        },
        cfg.simulation.controller_period,
        cfg.simulation.step,
    ));
    let eig = eigen_text(cfg, k, ki)?;
    w.paragraph(&eig);
    if opts.summary {
        text.push_str(&eig);
        text.push('\n');
    }
    if let Some(data) = &opts.data {
        let rt = remainder_test_design(data, paper_dr(opts.dd_scale))?;
        remainder_section(w, &rt, opts.dd_scale);
        if opts.summary {
            text.push_str(&rt.describe());
        }
    }
    let mut diverged = false;
    let mut step_settling = None;
    for sc in &opts.scenarios {
        let r = match ki {
            Some(_) => {
                let (_, eq) = scenario_for(cfg, sc)?;
                let mut ctl = feedback(cfg, k, ki, eq);
                validate_controller(cfg, "state feedback K with integral action", &mut ctl, sc)?
            }
            None => validate(cfg, k, sc)?,
        };
        diverged |= r.diverged();
        w.heading(&format!("Scenario `{}` ({} plant)", sc.name, sc.plant));
        w.paragraph(&format!(
            "Status: **{}**. Input saturation clipped {} of {} controller samples.",
            r.status, r.saturated_samples.0, r.saturated_samples.1
        ));
        let (word, tone) = if r.diverged() {
            ("diverged", Tone::Fail)
        } else {
            ("completed", Tone::Pass)
        };
        w.verdict(&format!("scenario {}", sc.name), word, tone);
        w.table(&metrics_table(&r));
        let name = format!("currents_{}", sc.name);
        w.figure(
            &name,
            &currents_figure(&r, &format!("State feedback K, scenario {}", sc.name)),
        )?;
        let (scenario, _) = scenario_for(cfg, sc)?;
        w.attach(
            &format!("trajectory_{}.csv", sc.name),
            &crate::data::csv::trajectory_csv(&r.trajectory, &scenario, &Some(*k)),
        )?;
        text.push_str(&format!(
            "scenario {}: {}, settling {}\n",
            sc.name,
            r.status,
            r.settling_time()
                .map_or("none (not settled)".into(), |s| format!("{s:.4} s"))
        ));
        // The outer loops are tuned against the settling of a set-point step
        // (the start-up is an initial-condition response).
        if step_settling.is_none() || sc.name == "step" {
            step_settling = r.settling_time().or(step_settling);
        }
    }
    if opts.pq {
        match step_settling {
            Some(ts) => {
                let pq = pq_study_with(cfg, k, ki, ts)?;
                diverged |= pq.status != crate::sim::SimStatus::Completed;
                w.heading("P/Q tracking (paper Section 4.2)");
                w.paragraph(&pq_text(&pq));
                w.table(&pq.table());
                w.figure("pq_tracking", &pq_figure(&pq, "P/Q tracking, inner loop K"))?;
                text.push_str(&format!(
                    "P/Q tracking: {}\n{}",
                    pq.status,
                    pq.table().to_text()
                ));
            }
            None => {
                w.heading("P/Q tracking (paper Section 4.2)");
                w.paragraph(
                    "Skipped: the current loop did not settle in the first scenario, so there is \
                     no inner bandwidth to tune the outer loops against.",
                );
                text.push_str("P/Q tracking skipped: the current loop did not settle\n");
            }
        }
    }
    Ok(StudySummary { text, diverged })
}

fn pq_text(pq: &PqReport) -> String {
    let s = &pq.settings;
    format!(
        "Status: **{}**. Outer PI loops through eq. (5): wo = {:.1} rad/s, 10x slower than the \
         inner bandwidth wi = {:.1} rad/s (Kp_o = wo/wi, Ki_o = wo), feed-forward {}, PLL {}. \
         Current references without an equilibrium: {}.",
        pq.status,
        s.outer_bandwidth,
        s.inner_bandwidth,
        if s.feedforward { "on" } else { "off" },
        if s.pll.is_some() { "on" } else { "off" },
        pq.infeasible_references.0
    )
}

/// P/Q tracking with K as inner loop, tuned 10x slower than the inner
/// bandwidth 4 / ts from the measured current settling time `ts`.
pub fn pq_study(cfg: &Config, k: &Gain, ts: f64) -> Result<PqReport, ValidateError> {
    pq_study_with(cfg, k, None, ts)
}

/// [`pq_study`] with K_i when given (integral action in the inner loop).
pub fn pq_study_with(
    cfg: &Config,
    k: &Gain,
    k_i: Option<&IntegralGain>,
    ts: f64,
) -> Result<PqReport, ValidateError> {
    let wi = bandwidth_from_settling(ts);
    let settings = PqSettings::ten_times_slower(wi, cfg.simulation.controller_period, cfg);
    pq_tracking(
        cfg,
        if k_i.is_some() {
            "state feedback K with integral action"
        } else {
            "state feedback K"
        },
        &PqScenario::paper(),
        settings,
        |eq| Ok(feedback(cfg, k, k_i, eq)),
    )
}

/// P/Q tracking with vector control at bandwidth wc as inner loop.
pub fn pq_study_vector(cfg: &Config, wc: f64) -> Result<PqReport, ValidateError> {
    let settings = PqSettings::ten_times_slower(wc, cfg.simulation.controller_period, cfg);
    pq_tracking(
        cfg,
        &crate::validate::vector_name(wc),
        &PqScenario::paper(),
        settings,
        |eq| {
            VectorControl::new(
                cfg.plant,
                VectorSettings::with_bandwidth(wc),
                cfg.simulation.controller_period,
                eq,
            )
        },
    )
}

/// Run `der compare`: K (if given) against vector control at `bandwidths`
/// in `scenario`, and P/Q tracking with both inner loops (`pq_bandwidth`).
pub fn run_compare(
    cfg: &Config,
    k: Option<&Gain>,
    bandwidths: &[f64],
    scenario: &ValidationScenario,
    pq_bandwidth: Option<f64>,
    out: &Path,
) -> Result<StudySummary, StudyError> {
    let mut w = ReportWriter::new(out, "Comparison with dq vector control")?;
    let mut s = write_comparison(&mut w, cfg, k, bandwidths, scenario, pq_bandwidth)?;
    let (path, _) = w.finish()?;
    s.text.push_str(&format!("report: {}\n", path.display()));
    Ok(s)
}

/// Append the comparison with vector control (table, figures, P/Q with both
/// inner loops when `pq_bandwidth` is given) to a report.
pub fn write_comparison(
    w: &mut ReportWriter,
    cfg: &Config,
    k: Option<&Gain>,
    bandwidths: &[f64],
    scenario: &ValidationScenario,
    pq_bandwidth: Option<f64>,
) -> Result<StudySummary, StudyError> {
    w.paragraph(
        "Vector control: PI current loops in the grid-voltage frame with decoupling and \
         grid-voltage feed-forward, Kp = L wc, Ki = r wc (nominal L, r), each loop wc / (s + wc). \
         Its voltage vector v = v_d + j v_q maps to the plant's inputs as u1 = v_s = |v| and \
         u2 = omega_s = omega_g + k_angle wrap(delta - delta*), delta* = -arg(v): the plant has \
         no angle input, so the angle is realised through the frequency. The paper's 1.1 s \
         corresponds to wc = 3.6 rad/s; ordinary tunings are 2 pi 50 to 2 pi 200 rad/s. \
         The PI integrators start at the values they hold at the initial set-point's \
         equilibrium (bumpless), the counterpart of ue in u = ue + K (x - xe); both use the \
         model (eqs. 6-7) for that steady state.",
    );
    if let Some(k) = k {
        w.paragraph(&format!(
            "State feedback: {}. {}",
            gain_text(k),
            eigen_text(cfg, k, None)?
        ));
    }
    let cmp = compare(cfg, k, bandwidths, scenario)?;
    let diverged = cmp.reports.iter().any(ValidationReport::diverged);
    w.heading(&format!(
        "Current loops, scenario `{}` ({} plant, {} s)",
        scenario.name, scenario.plant, scenario.duration
    ));
    let table = cmp.table();
    w.table(&table);
    let fig = comparison_figure(&cmp, "Current tracking: state feedback vs vector control");
    w.figure("comparison_currents", &fig)?;
    // The fast transients vanish on the slow tuning's time scale: a zoom on
    // the first 40 ms after the first set-point change.
    let t_step = cmp
        .reports
        .first()
        .and_then(|r| r.segments.last())
        .map_or(0.0, |m| m.t_start);
    w.figure(
        "comparison_currents_zoom",
        &fig.window(
            (t_step - 0.005).max(0.0),
            t_step + 0.04,
            "Current tracking, first 40 ms after the change",
        ),
    )?;
    let mut text = table.to_text();
    if let Some(wc) = pq_bandwidth {
        let mut runs = Vec::new();
        if let (Some(k), Some(r)) = (k, cmp.reports.first()) {
            if let Some(ts) = r.settling_time() {
                runs.push(pq_study(cfg, k, ts)?);
            }
        }
        runs.push(pq_study_vector(cfg, wc)?);
        w.heading("P/Q tracking with each inner loop");
        for r in &runs {
            w.paragraph(&format!("**{}**: {}", r.controller, pq_text(r)));
            w.table(&r.table());
            text.push_str(&format!("P/Q, {}:\n{}", r.controller, r.table().to_text()));
        }
        let refs: Vec<&PqReport> = runs.iter().collect();
        w.figure(
            "comparison_pq",
            &pq_comparison_figure(&refs, "P/Q tracking"),
        )?;
    }
    Ok(StudySummary { text, diverged })
}

/// Scenarios by name (`startup`, `step`, `all`) on a plant.
pub fn scenarios(
    name: &str,
    plant: PlantKind,
    duration: Option<f64>,
) -> Result<Vec<ValidationScenario>, String> {
    let names: Vec<&str> = match name {
        "all" => vec!["startup", "step"],
        n => vec![n],
    };
    names
        .into_iter()
        .map(|n| {
            let default = if n == "startup" { 0.3 } else { 0.5 };
            let mut sc = ValidationScenario::preset(n, duration.unwrap_or(default))?;
            sc.plant = plant;
            Ok(sc)
        })
        .collect()
}

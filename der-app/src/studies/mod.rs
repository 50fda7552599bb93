//! The paper's studies end to end, and `der demo` / `der report`.
//!
//! ```text
//! experiment (default or noisy) --design--> K, verdict
//!   --validate--> metrics, P/Q tracking        (validation.rs)
//!   --compare--> vector control at several tunings (validation.rs)
//!   --noise study--> successes over seeds, per noise model and derivative estimator
//!   --microgrid (Section 4.5, K designed from data)--> tracking, real-time factor (microgrid.rs)
//!   --adapt (grid change, online re-design)--> fixed vs re-designed K (adapt.rs)
//!   --> DIR/report.md (+ validate/, compare/, microgrid/, adapt/ sub-reports with figures)
//! ```

pub mod adapt;
pub mod certificate;
pub mod microgrid;
pub mod validation;

use crate::data::experiment::{design_data, DesignData};
use crate::design::certify::Certificate;
use crate::design::remainder::Verdict;
use crate::design::{design, DesignOptions, DesignOutcome};
use crate::params::{Config, DerivativeMethod, NoiseKind};
use crate::report::format;
use crate::report::{ReportWriter, Table, Tone};
use crate::sim::{PlantKind, SimStatus};
use crate::studies::validation::{run_compare, run_validate, scenarios, ValidateOptions};
use crate::validate::{validate, ValidationScenario};
use serde::Serialize;

/// A study that could not run or be written. The settings it names are the
/// fields of the study's settings, not command-line flags.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// Bad configuration.
    #[error(transparent)]
    Config(#[from] crate::params::ConfigError),
    /// No equilibrium.
    #[error(transparent)]
    Equilibrium(#[from] crate::equilibrium::EquilibriumError),
    /// The data experiment failed.
    #[error(transparent)]
    Experiment(#[from] crate::data::experiment::ExperimentError),
    /// A simulation failed.
    #[error(transparent)]
    Sim(#[from] crate::sim::SimError),
    /// The design failed (bad spec, data or solver error).
    #[error(transparent)]
    Design(#[from] crate::design::DesignError),
    /// Simulation or scenario failure.
    #[error(transparent)]
    Validate(#[from] crate::validate::ValidateError),
    /// Writing the report failed.
    #[error(transparent)]
    Report(#[from] crate::report::ReportError),
    /// The remainder test failed on the data.
    #[error(transparent)]
    Remainder(#[from] crate::design::remainder::RemainderError),
    /// The online re-design study failed.
    #[error(transparent)]
    Adapt(#[from] adapt::AdaptError),
    /// A scenario name or preset that does not exist.
    #[error("{0}")]
    Scenario(String),
    /// A study setting out of range; `setting` is the field of the study's
    /// settings (for example `inner_bandwidth`, `k`).
    #[error("{setting}: {message}")]
    Setting {
        /// The field.
        setting: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The study produced nothing to report (for example no gain).
    #[error("{0}")]
    Nothing(String),
}
use std::path::Path;

/// One noise setting of the study (paper Section 4.4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NoiseCase {
    pub kind: NoiseKind,
    /// sigma (A) for Gaussian, % of RMS for uniform.
    pub level: f64,
}

impl NoiseCase {
    /// The paper's settings: Gaussian sigma 0.5, 1, 2 A; uniform 10, 15, 20 % of RMS.
    pub fn paper() -> Vec<NoiseCase> {
        let g = [0.5, 1.0, 2.0].map(|level| NoiseCase {
            kind: NoiseKind::Gaussian,
            level,
        });
        let u = [10.0, 15.0, 20.0].map(|level| NoiseCase {
            kind: NoiseKind::Uniform,
            level,
        });
        g.into_iter().chain(u).collect()
    }

    pub fn label(&self) -> String {
        match self.kind {
            NoiseKind::Gaussian => format!("Gaussian sigma {} A", self.level),
            NoiseKind::Uniform => format!("uniform {} % RMS", self.level),
            NoiseKind::None => "none".into(),
        }
    }

    fn apply(&self, cfg: &mut Config) {
        cfg.noise.kind = self.kind;
        match self.kind {
            NoiseKind::Gaussian => cfg.noise.sigma = self.level,
            NoiseKind::Uniform => cfg.noise.percent_rms = self.level,
            NoiseKind::None => {}
        }
    }
}

/// What happened over the seeds of one (noise, estimator) cell.
#[derive(Clone, Debug, Serialize)]
pub struct NoiseRow {
    pub noise: String,
    pub estimator: String,
    pub seeds: usize,
    /// The LMI was solved and passed its check.
    pub lmi_certified: usize,
    /// ... and the data did not falsify the remainder bound.
    pub certified: usize,
    /// Remainder verdict "consistent".
    pub consistent: usize,
    /// A + BK Hurwitz for the analytic A, B.
    pub model_stable: usize,
    /// The nonlinear closed loop (with noise on the feedback) completed without diverging
    /// and settled into the 2 % band.
    pub settled: usize,
    /// Median RMS current error (A) over the seeds whose run completed.
    pub median_rms_error: Option<f64>,
}

/// Settings of the noise study.
#[derive(Clone, Debug)]
pub struct NoiseStudy {
    pub cases: Vec<NoiseCase>,
    pub estimators: Vec<DerivativeMethod>,
    pub seeds: Vec<u64>,
    /// Closed-loop run length (s).
    pub duration: f64,
}

impl Default for NoiseStudy {
    fn default() -> Self {
        NoiseStudy {
            cases: NoiseCase::paper(),
            estimators: vec![DerivativeMethod::Central, DerivativeMethod::SavitzkyGolay],
            seeds: (1..=5).collect(),
            duration: 0.5,
        }
    }
}

fn estimator_name(d: DerivativeMethod) -> &'static str {
    match d {
        DerivativeMethod::Central => "central difference",
        DerivativeMethod::SavitzkyGolay => "Savitzky-Golay",
        DerivativeMethod::Exact => "exact",
        DerivativeMethod::Integral => "integral (derivative-free)",
    }
}

fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    Some(v[v.len() / 2])
}

/// Section 4.4 is run on the paper's sampling (h = 0.5 ms, T = 50, stride 4).
fn paper_sampling(cfg: &mut Config) {
    let paper = crate::params::ExperimentParams::paper();
    cfg.experiment.h = paper.h;
    cfg.experiment.samples = paper.samples;
    cfg.experiment.stride = paper.stride;
}

/// Runs the noise study: for each case, estimator and seed, collect noisy
/// data, design K, and run the closed loop with the same noise on the feedback.
pub fn noise_study(
    base: &Config,
    study: &NoiseStudy,
    options: &DesignOptions,
    progress: &dyn Fn(usize, usize),
) -> Result<Vec<NoiseRow>, StudyError> {
    let total = study.cases.len() * study.estimators.len() * study.seeds.len();
    let mut done = 0;
    let mut rows = Vec::new();
    for case in &study.cases {
        for &est in &study.estimators {
            let mut row = NoiseRow {
                noise: case.label(),
                estimator: estimator_name(est).into(),
                seeds: study.seeds.len(),
                lmi_certified: 0,
                certified: 0,
                consistent: 0,
                model_stable: 0,
                settled: 0,
                median_rms_error: None,
            };
            let mut rms = Vec::new();
            for &seed in &study.seeds {
                let mut cfg = base.clone();
                case.apply(&mut cfg);
                paper_sampling(&mut cfg);
                cfg.experiment.seed = seed;
                cfg.experiment.derivative = est;
                if est == DerivativeMethod::SavitzkyGolay {
                    // window 3, order 2 is the central difference itself: smooth over 5
                    cfg.experiment.sg_window = cfg.experiment.sg_window.max(5);
                }
                let data = design_data(&cfg)?;
                let o = design(&data, options)?;
                row.lmi_certified += o.lmi_certified as usize;
                row.certified += o.not_falsified as usize;
                row.consistent += (o.remainder.verdict == Verdict::Consistent) as usize;
                row.model_stable += (o.model_stable() == Some(true)) as usize;
                if let Some(k) = o.k {
                    let mut sc = ValidationScenario::preset("step", study.duration)
                        .map_err(StudyError::Scenario)?;
                    sc.seed = seed;
                    if let Ok(r) = validate(&cfg, &k, &sc) {
                        if r.status == SimStatus::Completed {
                            let m = r.segments.last();
                            if m.and_then(|m| m.settling_time).is_some() {
                                row.settled += 1;
                            }
                            if let Some(m) = m {
                                let e: f64 = m
                                    .channels
                                    .iter()
                                    .take(2)
                                    .map(|c| c.rms_error * c.rms_error)
                                    .sum();
                                rms.push(e.sqrt());
                            }
                        }
                    }
                }
                done += 1;
                progress(done, total);
            }
            row.median_rms_error = median(rms);
            rows.push(row);
        }
    }
    Ok(rows)
}

/// The noise study as a table.
pub fn noise_table(rows: &[NoiseRow]) -> Table {
    let mut t = Table::new(&[
        "noise",
        "derivative / program",
        "seeds",
        "LMI certified",
        "bound consistent",
        "bound not falsified (assumed DR: conditional)",
        "A+BK Hurwitz",
        "settled (nonlinear, noisy feedback)",
        "median RMS error (A)",
    ]);
    for r in rows {
        t.row(vec![
            r.noise.clone(),
            r.estimator.clone(),
            r.seeds.to_string(),
            r.lmi_certified.to_string(),
            r.consistent.to_string(),
            r.certified.to_string(),
            r.model_stable.to_string(),
            r.settled.to_string(),
            r.median_rms_error.map_or("-".into(), |e| format!("{e:.3}")),
        ]);
    }
    t
}

/// Settings of `der report` / `der demo`.
#[derive(Clone, Debug)]
pub struct ReportSettings {
    /// The paper's program (20) as printed.
    pub design: DesignOptions,
    /// The variant with a decay rate and a gain limit (validated and compared too).
    pub limited: DesignOptions,
    pub noise: NoiseStudy,
    /// Vector-control bandwidths of the comparison (rad/s).
    pub bandwidths: Vec<f64>,
}

/// The decay-rate and gain-limit variant of program (20) the demo, the
/// microgrid's default gain and the online re-design use
/// (`specs/der_program20_limited.lmi`, alpha = 50 1/s, ||K|| <= 1000 in SI).
pub fn limited_design_options() -> DesignOptions {
    DesignOptions {
        program: crate::design::ProgramChoice::Limited {
            alpha: 50.0,
            kmax: 1000.0,
        },
        ..DesignOptions::default()
    }
}

impl Default for ReportSettings {
    fn default() -> Self {
        ReportSettings {
            design: DesignOptions::default(),
            limited: limited_design_options(),
            noise: NoiseStudy::default(),
            bandwidths: crate::validate::standard_bandwidths(),
        }
    }
}

/// What `der report` did, for its terminal output and exit code.
pub struct ReportSummary {
    pub text: String,
    pub design: DesignOutcome,
    pub diverged: bool,
}

/// Runs collect, design, validate, compare and the noise study; writes
/// `out/report.md` with the sub-reports `out/validate/` and `out/compare/`.
pub fn run_report(
    cfg: &Config,
    settings: &ReportSettings,
    out: &Path,
    progress: &dyn Fn(usize, usize),
) -> Result<ReportSummary, StudyError> {
    let data: DesignData = design_data(cfg)?;
    let mut w = ReportWriter::new(out, "Data-driven control of a grid-connected DER")?;
    w.paragraph(&format!(
        "Everything below was computed by `der report` from the configuration shown by `der params` \
         (the paper's case study: L = {} H, r = {} ohm, v_g = {} V, omega_g = {} rad/s, \
         i_d = {} A, i_q = {} A), T = {} samples at h = {} s; controller sampled every {} s.",
        cfg.plant.l, cfg.plant.r, cfg.plant.vg, cfg.plant.omega_g, cfg.setpoint.i_d, cfg.setpoint.i_q,
        cfg.experiment.samples, cfg.experiment.h, cfg.simulation.controller_period
    ));
    w.meta(
        "data",
        &format!(
            "simulated experiment: T = {} samples at h = {} s, seed {}, stride {}",
            cfg.experiment.samples, cfg.experiment.h, cfg.experiment.seed, cfg.experiment.stride
        ),
    );
    w.meta(
        "specs",
        "specs/der_program20.lmi, specs/der_program20_limited.lmi",
    );
    let mut text = String::new();
    let mut diverged = false;
    let mut first = None;
    let mut compare_k = None;
    let mut certificates = Vec::new();
    for (label, dir, options, spec, spec_text) in [
        (
            "the paper's program (20)",
            "validate_paper",
            &settings.design,
            "specs/der_program20.lmi",
            crate::design::PROGRAM20,
        ),
        (
            "program (20) with decay rate and gain limit",
            "validate_limited",
            &settings.limited,
            "specs/der_program20_limited.lmi",
            crate::design::PROGRAM20_LIMITED,
        ),
    ] {
        let cert = crate::studies::certificate::certify_data(cfg, &data, options, true)?;
        let o = cert.outcome.clone();
        w.heading(&format!("Design: {label}"));
        w.paragraph(&format!(
            "Spec `{spec}` (robust form; the passes derive the block LMI), {}. Certificate: **{}**.",
            options.program,
            cert.level
        ));
        w.verdict(
            &format!("certificate of the design: {label}"),
            &cert.level.to_string(),
            cert.level.tone(),
        );
        w.source(&format!("Spec {spec}"), spec_text);
        let summary = format!("{}{}", format::design(&o), cert.describe());
        w.code(&summary);
        text.push_str(&format!("== design: {label}\n{summary}"));
        certificates.push((label, cert));
        if let Some(k) = o.k {
            let scs = scenarios("all", PlantKind::Lumped, None).map_err(StudyError::Scenario)?;
            let vopts = ValidateOptions {
                scenarios: scs,
                pq: true,
                data: Some(data.clone()),
                dd_scale: options.dr,
                // K, eig(A + B K) and the remainder test are in the design's summary.
                summary: false,
                integral: None,
            };
            let v = run_validate(cfg, &k, &vopts, &out.join(dir))?;
            diverged |= v.diverged;
            w.paragraph(&format!(
                "Closed-loop validation of this K (metrics, P/Q tracking, figures): [{dir}/report.md]({dir}/report.md).{}",
                if v.diverged { " **A run diverged**: see the sub-report." } else { "" }
            ));
            let (word, tone) = if v.diverged {
                ("diverged", Tone::Fail)
            } else {
                ("completed", Tone::Pass)
            };
            w.verdict(
                &format!("closed-loop validation of that K: {label}"),
                word,
                tone,
            );
            w.code(&v.text);
            text.push_str(&v.text);
            if !v.diverged {
                compare_k = Some(k);
            }
        }
        first.get_or_insert(o);
    }
    if let Some(k) = compare_k {
        let sc = ValidationScenario::preset("step", 2.5).map_err(StudyError::Scenario)?;
        let c = run_compare(
            cfg,
            Some(&k),
            &settings.bandwidths,
            &sc,
            Some(2.0 * std::f64::consts::PI * 100.0),
            &out.join("compare"),
        )?;
        w.heading("Comparison with dq vector control");
        w.paragraph("State feedback: the last designed K whose validation did not diverge. Tables and figures: [compare/report.md](compare/report.md).");
        w.code(&c.text);
        text.push_str(&c.text);
    }
    text.push_str(&certificate_section(&mut w, cfg, settings, &certificates)?);
    w.heading("Measurement noise (paper Section 4.4)");
    let mut rows = noise_study(cfg, &settings.noise, &settings.design, progress)?;
    for r in &mut rows {
        r.estimator = format!("{} / paper (20)", r.estimator);
    }
    let mut limited = noise_study(cfg, &settings.noise, &settings.limited, progress)?;
    for r in &mut limited {
        r.estimator = format!("{} / decay + gain limit", r.estimator);
    }
    rows.extend(limited);
    w.paragraph(&format!(
        "Noise on i_od and i_oq, in the data and on the feedback; {} seeds per cell; closed loop: \
         a {} s set-point step on the nonlinear plant. Counts are successes out of the seeds.",
        settings.noise.seeds.len(),
        settings.noise.duration
    ));
    let t = noise_table(&rows);
    w.table(&t);
    text.push_str(&t.to_text());
    // Figures in the style of the paper's Figs. 7-10: the currents of one
    // seed per noise case, K from that case's noisy data (decay + gain limit),
    // the same noise on the feedback.
    w.paragraph("Currents under each noise model (seed 1; K designed from that noisy data with the decay-rate and gain-limit program):");
    for (i, case) in settings.noise.cases.iter().enumerate() {
        let mut c = cfg.clone();
        case.apply(&mut c);
        paper_sampling(&mut c);
        c.experiment.seed = 1;
        let d = design_data(&c)?;
        let o = design(&d, &settings.limited)?;
        let Some(k) = o.k else { continue };
        let sc = ValidationScenario::preset("step", settings.noise.duration)
            .map_err(StudyError::Scenario)?;
        let r = validate(&c, &k, &sc)?;
        let fig =
            crate::report::figures::currents_figure(&r, &format!("Currents, {}", case.label()));
        w.figure(&format!("noise_{i}"), &fig)?;
    }
    text.push_str(&microgrid_section(&mut w, cfg, out)?);
    text.push_str(&adapt_section(&mut w, cfg, out)?);
    let (path, _) = w.finish()?;
    text.push_str(&format!("report: {}\n", path.display()));
    let design = first.ok_or_else(|| StudyError::Nothing("no design ran".into()))?;
    Ok(ReportSummary {
        text,
        design,
        diverged,
    })
}

/// What the certificates rest on: the estimator table, the trade-off of the
/// bounds against the excitation and T, and the paper's own setting.
fn certificate_section(
    w: &mut ReportWriter,
    cfg: &Config,
    settings: &ReportSettings,
    certificates: &[(&str, Certificate)],
) -> Result<String, StudyError> {
    use crate::studies::certificate::{
        certify_experiment, estimator_table, estimator_table_markdown, sweep, sweep_figure,
        sweep_table, SweepOver,
    };
    let mut text = String::new();
    w.heading("Certificates: the bound they rest on");
    w.paragraph(
        "A design is *certified* only when the remainder bound R R' <= DR DR' of Theorem 1 is \
         derived from the declared priors (the `[prior]` section) and the measured data, not \
         falsified by the data, and the data carry information (T > n + m, rank [X0; U0] = n + m). \
         The robustness margin is the largest multiple of that DR for which the program still \
         passes its check (bisection). All bounds in A/s (the units of X1).",
    );
    let mut t = Table::new(&[
        "design",
        "level",
        "required ||DR||",
        "data lower bound",
        "margin",
        "true ||R|| (simulation)",
    ]);
    for (label, c) in certificates {
        t.row(vec![
            label.to_string(),
            c.level.to_string(),
            format!("{:.3e}", c.required),
            format!("{:.3e}", c.data_lower_bound),
            c.margin.map_or("-".into(), |m| format!("{:.3e}", m.norm)),
            c.true_norm().map_or("-".into(), |r| format!("{r:.3e}")),
        ]);
    }
    w.table(&t);
    text.push_str(&t.to_text());
    w.paragraph(&format!(
        "The same experiment (seed {}, T = {}, h = {} s, stride {}) with each derivative estimator, \
         the decay + gain-limit program: the true remainder of the simulated plant, what the data \
         prove, the derived bound where one exists, and the level.",
        cfg.experiment.seed, cfg.experiment.samples, cfg.experiment.h, cfg.experiment.stride
    ));
    let rows = estimator_table(cfg, &settings.limited)?;
    let t = estimator_table_markdown(&rows);
    w.table(&t);
    text.push_str(&t.to_text());
    let amplitudes = [0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0];
    let rows = sweep(cfg, &settings.limited, SweepOver::Amplitude, &amplitudes)?;
    w.paragraph(&format!(
        "Against the excitation amplitude (v_s {} V, omega_s {} rad/s and the delta band {} rad \
         times the factor): a small excitation gives data whose signal the remainder drowns, a \
         large one a large Taylor remainder; the certified region is where the margin exceeds \
         the required bound.",
        cfg.experiment.v_s_amplitude, cfg.experiment.omega_s_amplitude, cfg.experiment.delta_band
    ));
    let t = sweep_table(&rows, "amplitude factor");
    w.table(&t);
    text.push_str(&t.to_text());
    w.figure(
        "certificate_amplitude",
        &sweep_figure(
            &rows,
            "excitation amplitude factor",
            "Bounds against the excitation",
        ),
    )?;
    let counts = [6.0, 10.0, 25.0, 50.0, 100.0, 250.0, 500.0, 1000.0];
    let rows = sweep(cfg, &settings.limited, SweepOver::Samples, &counts)?;
    let t = sweep_table(&rows, "T");
    w.paragraph("Against the number of samples T (same slot length, so the experiment's length grows with T):");
    w.table(&t);
    text.push_str(&t.to_text());
    w.figure(
        "certificate_samples",
        &sweep_figure(&rows, "samples T", "Bounds against T"),
    )?;
    // The paper's own setting, verdict and all.
    let mut paper = cfg.clone();
    paper.experiment = crate::params::ExperimentParams {
        seed: cfg.experiment.seed,
        ..crate::params::ExperimentParams::paper()
    };
    let (_, c) = certify_experiment(&paper, &settings.design, true)?;
    let mut summary = format!("{}{}", format::design(&c.outcome), c.describe());
    // Its K in the sampled closed loop (10 kHz controller), the step scenario.
    let mut loop_verdict = None;
    let closed_loop = match c.outcome.k {
        Some(k) => {
            let sc = ValidationScenario::preset("step", 0.3).map_err(StudyError::Scenario)?;
            let r = validate(cfg, &k, &sc)?;
            loop_verdict = Some(if r.diverged() {
                ("diverged", Tone::Fail)
            } else {
                ("completed", Tone::Pass)
            });
            format!("in the sampled closed loop (step scenario): {}", r.status)
        }
        None => "no K".to_string(),
    };
    summary.push_str(&format!("paper's setting K {closed_loop}\n"));
    w.paragraph(&format!(
        "The paper's setting (T = 50 at h = 0.5 ms, central differences, DR = [I; 0] in SI, \
         program (20)): certificate **{}**; its K {closed_loop}.",
        c.level
    ));
    w.verdict(
        "certificate in the paper's setting (T = 50, h = 0.5 ms)",
        &c.level.to_string(),
        c.level.tone(),
    );
    if let Some((word, tone)) = loop_verdict {
        w.verdict("the paper's-setting K in the sampled loop", word, tone);
    }
    w.code(&summary);
    text.push_str(&format!("== the paper's setting\n{summary}"));
    Ok(text)
}

/// The microgrid study (Section 4.5) with its default, data-designed K:
/// the summary and tracking table in the main report, figures and the
/// trajectory in `out/microgrid/`.
fn microgrid_section(w: &mut ReportWriter, cfg: &Config, out: &Path) -> Result<String, StudyError> {
    use crate::studies::microgrid::{run_study, tracking_table, write_section, StudySettings};
    w.heading("Three-bus microgrid (paper Section 4.5)");
    let study = run_study(cfg, &StudySettings::default())?;
    let dir = out.join("microgrid");
    let mut sub = ReportWriter::new(&dir, "Three-bus microgrid (Section 4.5)")?;
    write_section(&mut sub, &study)?;
    sub.finish()?;
    let r = &study.run;
    w.paragraph(&format!(
        "The DER's K is designed at run time from data (decay + gain limit); {} s simulated \
         ({} bridge), status **{}**, real-time factor {:.3} (CPU time on one core{}). Figures \
         (P, Q, currents; bus voltages, wind, battery and grid powers) and the trajectory: \
         [microgrid/report.md](microgrid/report.md).",
        r.simulated_time,
        cfg.microgrid.converter,
        r.status,
        r.real_time_factor(),
        if cfg!(debug_assertions) {
            ", debug build"
        } else {
            ""
        }
    ));
    let (word, tone) = match r.status {
        crate::sim::SimStatus::Completed => ("completed", Tone::Pass),
        _ => ("diverged", Tone::Fail),
    };
    w.verdict("microgrid run with the data-designed K", word, tone);
    w.paragraph(&study.gain_description());
    let t = tracking_table(r);
    w.table(&t);
    w.figure(
        "microgrid_der",
        &crate::report::figures::microgrid_pq_figure(
            r,
            &study.pq_log,
            "Microgrid: DER P, Q and currents (Fig. 12)",
        ),
    )?;
    Ok(format!("== microgrid\n{}{}", study.summary(), t.to_text()))
}

/// The online re-design study (`der adapt` defaults): the comparison table
/// in the main report, the per-change figures in `out/adapt/`.
fn adapt_section(w: &mut ReportWriter, cfg: &Config, out: &Path) -> Result<String, StudyError> {
    use crate::studies::adapt::{comparison_table, default_changes, run_and_write, AdaptSettings};
    w.heading("Online re-design when the grid changes");
    let settings = AdaptSettings::default();
    let dir = out.join("adapt");
    let mut sub = ReportWriter::new(&dir, "Online re-design when the grid changes")?;
    let (text, runs) = run_and_write(cfg, &default_changes(), &settings, &mut sub)?;
    sub.finish()?;
    w.paragraph(
        "Five changes (L_g x 2, L_g x 4, a v_g sag to 0.85 pu, r + 50 %, an f_g step of \
         +0.5 Hz), four controllers: the fixed K0 (designed from the nominal data), K with \
         integral action (the augmented design from the same data, certified), K re-designed \
         from a 0.1 s data window taken after the change, and dq vector control at a standard \
         tuning (lumped plant; details, the bumpless switch and the figures: \
         [adapt/report.md](adapt/report.md)).",
    );
    w.table(&comparison_table(&runs));
    w.paragraph(&crate::studies::adapt::integral_vs_vector(&runs));
    Ok(format!("== adapt\n{text}"))
}

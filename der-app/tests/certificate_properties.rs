//! Zero false certificates: over random plants, priors that contain them,
//! set-points, seeds, sample counts (including T <= n + m), excitation
//! amplitudes, derivative estimators and units, every design that
//! `certify` calls `certified` has the TRUE remainder of the simulated plant
//! inside its bound and makes the true A + B K Hurwitz; and the derived bound
//! holds sample by sample whenever one is derived.
//!
//! The certifier is run as a user would run it (`truth_known = false`), so
//! its own simulation-only safety net cannot hide a wrong derivation. The
//! branch counts are printed (`cargo test -- --nocapture`) and a minimum of
//! certified cases is asserted, so the property is exercised where it
//! matters. About a third of the cases design with integral action (the
//! augmented state), whose A_a + B_a [K K_i] must be Hurwitz when certified.
//! `PROPTEST_CASES` sets the number of cases (default 48).

use der_app::design::certify::{
    certify, data_form, BoundRequest, BoundUsed, CertifyOptions, Level,
};
use der_app::design::prior_bound::PriorParams;
use der_app::design::remainder::true_remainder;
use der_app::design::{Bases, DesignOptions, ProgramChoice};
use der_app::params::{Config, DerivativeMethod};
use der_app::sim::PlantKind;
use der_app::{run_experiment, DesignData};
use proptest::prelude::*;
use proptest::test_runner::{Config as PtConfig, TestCaseError, TestRunner};
use std::collections::BTreeMap;
use std::sync::Mutex;

#[derive(Debug, Clone)]
struct Case {
    l: f64,
    r: f64,
    vg: f64,
    omega_g: f64,
    i_d: f64,
    i_q: f64,
    /// Prior half-widths (relative) below and above the plant's values.
    widen: [f64; 2],
    seed: u64,
    samples: usize,
    amplitude: f64,
    estimator: DerivativeMethod,
    per_unit: bool,
    limited: bool,
    /// omega_s not excited: rank [X0; U0] < n + m.
    omega_off: bool,
    /// Integral action: the design on the state augmented with the
    /// integrals of the current errors (its A_a + B_a [K K_i] is checked).
    integral: bool,
}

fn case() -> impl Strategy<Value = Case> {
    (
        (
            2.0e-3..3.5e-3f64,
            2.0..5.0f64,
            300.0..420.0f64,
            370.0..385.0f64,
        ),
        (5.0..25.0f64, -10.0..15.0f64),
        (0.0..0.15f64, 0.0..0.15f64),
        any::<u64>(),
        prop_oneof![
            2 => 3usize..=6,
            1 => 7usize..=12,
            6 => 100usize..=500,
        ],
        prop_oneof![
            1 => Just(0.0),
            2 => Just(0.1),
            2 => Just(0.5),
            4 => Just(1.0),
            2 => Just(2.0),
            2 => Just(4.0),
        ],
        prop_oneof![
            4 => Just(DerivativeMethod::Integral),
            1 => Just(DerivativeMethod::Exact),
            1 => Just(DerivativeMethod::Central),
            1 => Just(DerivativeMethod::SavitzkyGolay),
        ],
        (
            any::<bool>(),
            any::<bool>(),
            prop::bool::weighted(0.1),
            prop::bool::weighted(0.35),
        ),
    )
        .prop_map(
            |(
                (l, r, vg, omega_g),
                (i_d, i_q),
                (w0, w1),
                seed,
                samples,
                amplitude,
                estimator,
                (per_unit, limited, omega_off, integral),
            )| {
                Case {
                    l,
                    r,
                    vg,
                    omega_g,
                    i_d,
                    i_q,
                    widen: [w0, w1],
                    seed,
                    samples,
                    amplitude,
                    estimator,
                    per_unit,
                    limited,
                    omega_off,
                    integral,
                }
            },
        )
}

fn prior_around(c: &Case) -> PriorParams {
    let range = |v: f64| [v * (1.0 - c.widen[0]), v * (1.0 + c.widen[1])];
    PriorParams {
        l: range(c.l),
        r: range(c.r),
        vg: range(c.vg),
        omega_g: [c.omega_g - 1.0, c.omega_g + 1.0],
        current_noise: 0.0,
    }
}

fn config(c: &Case) -> Config {
    let mut cfg = Config::default();
    cfg.plant.l = c.l;
    cfg.plant.r = c.r;
    cfg.plant.vg = c.vg;
    cfg.plant.omega_g = c.omega_g;
    cfg.setpoint.i_d = c.i_d;
    cfg.setpoint.i_q = c.i_q;
    cfg.experiment.seed = c.seed;
    cfg.experiment.samples = c.samples;
    cfg.experiment.h = 1e-4;
    cfg.experiment.stride = 2;
    cfg.experiment.v_s_amplitude = 10.0 * c.amplitude;
    cfg.experiment.omega_s_amplitude = if c.omega_off { 0.0 } else { 5.0 * c.amplitude };
    cfg.experiment.delta_band = 0.02 * c.amplitude.max(0.1);
    cfg.experiment.derivative = c.estimator;
    if c.estimator == DerivativeMethod::SavitzkyGolay {
        cfg.experiment.sg_window = 3;
        cfg.experiment.sg_order = 2;
    }
    cfg
}

#[test]
fn every_certified_design_carries_its_guarantee() {
    let cases: u32 = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48);
    let counts: Mutex<BTreeMap<String, usize>> = Mutex::new(BTreeMap::new());
    let bump = |k: &str| *counts.lock().unwrap().entry(k.to_string()).or_default() += 1;
    let mut runner = TestRunner::new(PtConfig {
        cases,
        failure_persistence: None,
        ..PtConfig::default()
    });
    let result = runner.run(&case(), |c| {
        let cfg = config(&c);
        let out = match run_experiment(&cfg, PlantKind::Lumped) {
            Ok(o) => o,
            Err(e) => {
                bump(&format!(
                    "experiment refused: {}",
                    e.to_string().split(':').next().unwrap_or("")
                ));
                return Ok(());
            }
        };
        let data = DesignData::from_data_set(&out.data, &cfg.plant);
        let program = if c.limited {
            ProgramChoice::Limited {
                alpha: 10.0,
                kmax: 1e4,
            }
        } else {
            ProgramChoice::Paper
        };
        let options = CertifyOptions {
            design: DesignOptions {
                program,
                per_unit: c.per_unit.then(|| Bases::for_plant(&cfg.plant)),
                integral: c.integral,
                ..DesignOptions::default()
            },
            bound: BoundRequest::Derive,
            form: data_form(c.estimator, cfg.experiment.h, cfg.experiment.stride),
            prior: prior_around(&c),
            truth_known: false,
            margin: false,
        };
        let cert = certify(&data, &options).map_err(|e| TestCaseError::fail(e.to_string()))?;
        bump(&format!("level {}", cert.level));
        // The derived bound holds sample by sample for the true remainder.
        if let BoundUsed::Derived(b) = &cert.bound {
            bump("bound derived");
            let r = true_remainder(&data.x1, &data.x0, &data.u0, &data.a, &data.b);
            for (k, bk) in b.per_sample.iter().enumerate() {
                for (i, b_ik) in bk.iter().enumerate() {
                    let v = r.get(i, k).abs();
                    prop_assert!(
                        v <= b_ik * (1.0 + 1e-9) + 1e-9,
                        "sample {k} row {i}: |R| = {v:e} > b = {b_ik:e} ({c:?})"
                    );
                }
                prop_assert!(r.get(2, k).abs() <= 1e-6 * (1.0 + data.u0.get(1, k).abs()));
            }
        }
        if c.samples <= 5 || c.amplitude == 0.0 || c.omega_off {
            bump("short, constant or rank-deficient data");
            prop_assert_ne!(
                cert.level,
                Level::Certified,
                "uninformative data certified: {:?}",
                c
            );
            prop_assert!(
                cert.data_problem.is_some()
                    || cert.level == Level::Infeasible
                    || cert.level == Level::NotCertified,
                "{:?}: {}",
                c,
                cert.describe()
            );
        }
        if cert.level == Level::Certified {
            prop_assert!(matches!(cert.bound, BoundUsed::Derived(_)));
            let t = &cert.outcome.remainder;
            let m = t.true_bound_margin.expect("simulation data carry A, B");
            prop_assert!(
                m >= -t.tolerance,
                "certified, but the true remainder is outside the bound: \
                 lambda_min(DR DR' - R R') = {m:e} ({c:?})"
            );
            prop_assert_eq!(
                cert.outcome.model_stable(),
                Some(true),
                "certified, but A + B K is not Hurwitz: {:?} {:?} ({:?})",
                cert.outcome.closed_loop_eigenvalues,
                cert.outcome.augmented_eigenvalues,
                c
            );
            if c.integral {
                bump("integral action certified");
                // The augmented true linearisation, not only A + B K.
                prop_assert!(cert.outcome.k_i.is_some());
                let ev = cert
                    .outcome
                    .augmented_eigenvalues
                    .as_ref()
                    .expect("augmented eigenvalues for an integral design");
                prop_assert_eq!(ev.len(), 5);
                prop_assert!(ev.iter().all(|e| e.re < 0.0), "{:?} ({:?})", ev, c);
            }
            prop_assert_eq!(cert.level.exit_code(), 0);
        } else {
            prop_assert_ne!(cert.level.exit_code(), 0);
        }
        Ok(())
    });
    let counts = counts.into_inner().unwrap();
    println!("certificate property, {cases} cases: {counts:?}");
    if let Err(e) = result {
        panic!("{e}");
    }
    let certified = counts.get("level certified").copied().unwrap_or(0);
    let derived = counts.get("bound derived").copied().unwrap_or(0);
    assert!(
        certified * 5 >= cases as usize,
        "the certified branch ran {certified} times in {cases} cases: {counts:?}"
    );
    assert!(derived * 3 >= cases as usize, "{counts:?}");
    let integral = counts
        .get("integral action certified")
        .copied()
        .unwrap_or(0);
    assert!(
        integral * 20 >= cases as usize,
        "the certified integral-action branch ran {integral} times in {cases} cases: {counts:?}"
    );
}

/// The five-sample regression: `der collect --samples 5` on the defaults gave
/// a "certified" K that destabilised the plant. Now the data are too short
/// to test any bound, and the design says so.
#[test]
fn five_samples_are_never_certified() {
    for estimator in [DerivativeMethod::Central, DerivativeMethod::Integral] {
        let mut cfg = Config::default();
        cfg.experiment.samples = 5;
        cfg.experiment.derivative = estimator;
        let (_, cert) = der_app::studies::certificate::certify_experiment(
            &cfg,
            &DesignOptions::default(),
            false,
        )
        .expect("the experiment and the design run");
        assert_ne!(cert.level, Level::Certified, "{}", cert.describe());
        assert_ne!(cert.level.exit_code(), 0);
        let why = cert
            .data_problem
            .clone()
            .expect("a data problem is reported");
        assert!(why.contains("T = 5") && why.contains("at least 6"), "{why}");
        assert!(
            cert.describe().contains(&why),
            "the summary states the reason: {}",
            cert.describe()
        );
    }
}

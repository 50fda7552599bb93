//! Integral action: the augmented design from the default experiment is
//! certified, keeps the steady current error below 1 % of the set-point
//! after the grid inductance doubles and after a v_g sag, on the lumped AND
//! the filtered plant (where the fixed K without integrators does not), and
//! its anti-windup keeps the integrators bounded when the converter
//! saturates.

use der_app::control::integral::{AntiWindup, IntegralFeedback};
use der_app::data::experiment::design_data;
use der_app::design::certify::Level;
use der_app::equilibrium;
use der_app::params::{Config, EventSpec, PlantParam};
use der_app::sim::{Controller, PlantKind, StateFeedback, Trajectory};
use der_app::studies::adapt::{integral_design, integral_gains};
use der_app::studies::limited_design_options;
use der_app::validate::{validate_controller, Start, ValidationScenario};

fn steady_error(traj: &Trajectory, t0: f64, t1: f64, target: [f64; 2]) -> f64 {
    let tail: Vec<_> = traj
        .records
        .iter()
        .filter(|r| r.t >= t0 && r.t < t1)
        .collect();
    assert!(!tail.is_empty());
    tail.iter()
        .map(|r| (r.x[0] - target[0]).hypot(r.x[1] - target[1]))
        .sum::<f64>()
        / tail.len() as f64
}

fn run<C: Controller>(
    cfg: &Config,
    ctl: &mut C,
    plant: PlantKind,
    events: Vec<EventSpec>,
    duration: f64,
) -> Trajectory {
    let sc = ValidationScenario {
        name: "integral".into(),
        plant,
        start: Start::Equilibrium,
        duration,
        events,
        seed: 1,
    };
    let r = validate_controller(cfg, "test", ctl, &sc).expect("simulation runs");
    assert_eq!(r.status.to_string(), "completed");
    r.trajectory
}

#[test]
fn integral_action_removes_the_steady_error_after_grid_changes() {
    let cfg = Config::default();
    let data = design_data(&cfg).expect("experiment");
    let d = integral_design(&cfg, &data, &limited_design_options()).expect("design");
    assert_eq!(
        d.certificate.level,
        Level::Certified,
        "{}",
        d.certificate.describe()
    );
    let (k, ki) = integral_gains(&d).expect("K and K_i");
    let ev = d
        .certificate
        .outcome
        .augmented_eigenvalues
        .clone()
        .expect("augmented eigenvalues");
    assert!(ev.iter().all(|e| e.re < 0.0), "{ev:?}");
    let k0 = der_app::design::design(&data, &limited_design_options())
        .expect("plain design")
        .k
        .expect("K0");
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)
        .expect("equilibrium");
    let target = [cfg.setpoint.i_d, cfg.setpoint.i_q];
    let band = 0.01 * target[0].hypot(target[1]);
    let ts = cfg.simulation.controller_period;
    for plant in [PlantKind::Lumped, PlantKind::Filtered] {
        // Grid-side parameters: the lumped L folds L_g in; the filtered
        // model's L is L_g itself.
        let l_doubled = match plant {
            PlantKind::Lumped => cfg.plant.l + cfg.filter.l_g,
            PlantKind::Filtered => 2.0 * cfg.filter.l_g,
        };
        let changes = [
            ("L_g x 2", PlantParam::L, l_doubled),
            ("v_g sag 0.85 pu", PlantParam::Vg, 0.85 * cfg.plant.vg),
        ];
        for (label, name, value) in changes {
            let events = vec![EventSpec::Parameter {
                t: 0.1,
                name,
                value,
            }];
            let mut with_integral = IntegralFeedback::new(cfg.plant, eq, k, ki, ts, cfg.limits);
            let traj = run(&cfg, &mut with_integral, plant, events.clone(), 0.6);
            let before = steady_error(&traj, 0.07, 0.1, target);
            let after = steady_error(&traj, 0.55, 0.6, target);
            assert!(
                after < band,
                "{plant} {label}: steady error {after:.4} A with integral action (band {band:.3} A)"
            );
            assert!(before < band, "{plant}: {before:.4} A before the change");
            // The fixed K without integrators leaves an offset: the test
            // would see a controller that does nothing special.
            let mut fixed = StateFeedback {
                nominal: cfg.plant,
                target: eq,
                gain: Some(k0),
            };
            let traj = run(&cfg, &mut fixed, plant, events, 0.6);
            let offset = steady_error(&traj, 0.55, 0.6, target);
            println!(
                "{plant} {label}: steady error {after:.2e} A with integral action, {offset:.3} A \
                 with the fixed K"
            );
            assert!(
                offset > 5.0 * band,
                "{plant} {label}: the fixed K leaves {offset:.4} A"
            );
        }
    }
}

#[test]
fn anti_windup_keeps_the_integrators_bounded_under_saturation() {
    let mut cfg = Config::default();
    // ue1 = 419 V at 15/10 A; 30 A needs about 470 V: the converter saturates.
    cfg.limits.v_s = Some([0.0, 440.0]);
    let data = design_data(&Config::default()).expect("experiment");
    let d = integral_design(&cfg, &data, &limited_design_options()).expect("design");
    let (k, ki) = integral_gains(&d).expect("K and K_i");
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)
        .expect("equilibrium");
    let events = vec![
        EventSpec::SetPoint {
            t: 0.05,
            i_d: 30.0,
            i_q: 10.0,
        },
        EventSpec::SetPoint {
            t: 0.35,
            i_d: 15.0,
            i_q: 10.0,
        },
    ];
    let ts = cfg.simulation.controller_period;
    let mut clamped = IntegralFeedback::new(cfg.plant, eq, k, ki, ts, cfg.limits);
    let a = run(&cfg, &mut clamped, PlantKind::Lumped, events.clone(), 0.6);
    let mut wound = IntegralFeedback::new(cfg.plant, eq, k, ki, ts, cfg.limits);
    wound.anti_windup = AntiWindup::None;
    let b = run(&cfg, &mut wound, PlantKind::Lumped, events, 0.6);
    assert!(
        a.saturated_samples > 100 && b.saturated_samples > 100,
        "the set-point must saturate: {} / {} samples",
        a.saturated_samples,
        b.saturated_samples
    );
    assert!(
        clamped.frozen_samples() > 100,
        "{}",
        clamped.frozen_samples()
    );
    // Without anti-windup the integrator of the unreachable i_d error grows
    // for the whole 0.3 s; with it, it stays where saturation began.
    assert!(
        clamped.peak_integral() < 0.25 * wound.peak_integral(),
        "peak |z|: {} with anti-windup, {} without",
        clamped.peak_integral(),
        wound.peak_integral()
    );
    // After the set-point returns, the clamped loop is back within 1 % by
    // 0.5 s; the wound-up one is slower.
    let target = [15.0f64, 10.0];
    let band = 0.01 * target[0].hypot(target[1]);
    let ea = steady_error(&a, 0.45, 0.5, target);
    let eb = steady_error(&b, 0.45, 0.5, target);
    println!(
        "anti-windup: peak |z| {:.4} vs {:.4} A s, frozen {} samples, error at 0.45-0.5 s {ea:.4} vs \
         {eb:.4} A",
        clamped.peak_integral(),
        wound.peak_integral(),
        clamped.frozen_samples()
    );
    assert!(ea < band, "with anti-windup: {ea:.4} A at 0.45-0.5 s");
    assert!(eb > ea, "without anti-windup: {eb:.4} A, with: {ea:.4} A");
}

/// Program (20)'s equality P == X0 Y is verified at a nearby exact point,
/// so both the plain and the integral design are *verified*, and the
/// summary says what was proved.
#[test]
fn the_default_designs_are_verified_at_a_nearby_exact_point() {
    let cfg = Config::default();
    let data = design_data(&cfg).expect("experiment");
    for integral in [false, true] {
        let o = der_app::design::design(
            &data,
            &der_app::design::DesignOptions {
                integral,
                ..limited_design_options()
            },
        )
        .expect("design");
        assert!(o.lmi_verified, "integral {integral}: {:?}", o.verify_note);
        let note = o.verify_note.clone().unwrap_or_default();
        assert!(note.contains("equality rows"), "{note}");
        assert!(der_app::report::format::design(&o).contains("LMI verified"));
    }
}

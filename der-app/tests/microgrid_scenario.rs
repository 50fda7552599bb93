#![allow(clippy::needless_range_loop)]
//! The three-bus microgrid (Section 4.5) on a short horizon: starts in its
//! steady state, the DER under state feedback (pole placement on the lumped
//! model's A, B) inside the P/Q outer loops follows the paper's P and Q steps
//! (timeline compressed), the wind farm and battery exchange power with the
//! grid, bad settings are errors naming the field.

mod switched_support;

use der_app::control::pq::{PqController, PqSettings, PqStep};
use der_app::microgrid::params::PowerStep;
use der_app::microgrid::{self, References};
use der_app::params::Config;
use der_app::plant::switched::ConverterKind;
use der_app::sim::{SimStatus, StateFeedback};
use switched_support::microgrid_controller as controller;

/// The paper's timeline compressed: P 3 -> 3.6 kW at 0.15 s, Q 2 -> 1.6 kVAR
/// at 0.3 s, 0.45 s in all.
fn short(converter: ConverterKind) -> Config {
    let mut cfg = Config::default();
    cfg.microgrid.duration = 0.45;
    cfg.microgrid.converter = converter;
    cfg.microgrid.steps = vec![
        PowerStep {
            t: 0.15,
            p: 3600.0,
            q: 2000.0,
        },
        PowerStep {
            t: 0.3,
            p: 3600.0,
            q: 1600.0,
        },
    ];
    cfg
}

/// The paper's P/Q tracking (Section 4.2): outer PI loops ten times slower
/// than the inner loop (`control::pq`, written elsewhere) around the state
/// feedback; the DER's PLL already gives delta, so no second PLL.
fn pq_controller(cfg: &Config) -> PqController<StateFeedback> {
    let inner = controller(cfg);
    let ue = inner.target.ue;
    let mut settings = PqSettings::ten_times_slower(300.0, cfg.switched.period(), cfg);
    settings.pll = None;
    let steps = cfg.microgrid.steps.iter().map(PqStep::from).collect();
    let mp = &cfg.microgrid;
    PqController::new(inner, settings, mp.p0, mp.q0, steps, ue, 100).expect("settings")
}

#[test]
fn microgrid_starts_steady_and_tracks_the_power_steps() {
    for kind in [ConverterKind::Averaged, ConverterKind::Switched] {
        let cfg = short(kind);
        let mut ctl = pq_controller(&cfg);
        let run = microgrid::run(&cfg, &mut ctl, References::OwnedByController).expect("runs");
        assert_eq!(run.status, SimStatus::Completed, "{kind:?}");
        eprintln!(
            "{kind:?}:\n{}",
            microgrid::summary(&cfg, &run, "pole placement + P/Q PI")
        );
        let first = run.records.first().expect("records");
        // Network steady state from t = 0: bus voltages near nominal, the
        // 6 MW wind farm exporting, the battery idle at the start.
        for v in first.v_pu {
            assert!((0.9..1.1).contains(&v), "{:?}", first.v_pu);
        }
        assert!((first.wind[0] - 6e6).abs() < 0.05 * 6e6, "{:?}", first.wind);
        assert!(first.battery[0].abs() < 0.05e6, "{:?}", first.battery);
        // The wind ramp (from 0.5 s) has not started, so the battery stays idle;
        // the grid absorbs the surplus of wind over the loads.
        let last = run.records.last().expect("records");
        assert!(last.grid[0] < -2e6, "grid P {:?}", last.grid);
        // Each segment ends near its references (P at the capacitor, so the
        // filter's share of Q shows as a small offset).
        assert_eq!(run.tracking.len(), 3);
        for t in &run.tracking {
            assert!(t.error[0].abs() < 0.03 * t.reference[0], "{kind:?}: {t:?}");
            // 5 %, as microgrid_default_gain.rs states (measured under 1.7 %).
            assert!(t.error[1].abs() < 0.05 * t.reference[1], "{kind:?}: {t:?}");
        }
        // Track the step: the segment means differ by about the steps.
        let (a, b, c) = (
            run.tracking[0].mean,
            run.tracking[1].mean,
            run.tracking[2].mean,
        );
        assert!((b[0] - a[0] - 600.0).abs() < 60.0, "{a:?} {b:?}");
        assert!((c[1] - b[1] + 400.0).abs() < 60.0, "{b:?} {c:?}");
        // CPU time per simulated second, measured in release: 0.19-0.21
        // with the averaged bridge (RK4), 0.017-0.025 with the switched one
        // (exact integrator); a debug build or a loaded machine is slower, a
        // hang far slower.
        let rtf = run.real_time_factor();
        assert!(rtf > 0.0 && rtf < 20.0, "real-time factor {rtf}");
    }
}

#[test]
fn bad_microgrid_settings_name_the_field() {
    let mut cfg = Config::default();
    cfg.microgrid.lines.pop();
    let err = cfg.validate().expect_err("bus 3 disconnected");
    assert!(err.to_string().contains("microgrid.lines"), "{err}");
    let text = "[microgrid]\nloads = [{ bus = 4, p = 1.0, q = 0.0 }]\n";
    let err = Config::from_toml_str(text, "mg.toml").expect_err("bus 4");
    assert!(err.to_string().contains("microgrid.loads[0].bus"), "{err}");
    let text = "[microgrid]\nrecord_period = 0.00015\n";
    let cfg = Config::from_toml_str(text, "mg.toml").expect("parses");
    let err = microgrid::run(&cfg, &mut controller(&cfg), References::PowerToCurrents)
        .expect_err("not a multiple of the carrier period");
    assert!(err.to_string().contains("microgrid.record_period"), "{err}");
}

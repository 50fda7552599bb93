//! The exact integrator (matrix exponentials between switching instants,
//! PLLs and bus-2 blocks stepped once per carrier period) against the
//! fine-step RK4 integrator (5 us steps, every block stepped with them) on
//! short runs of the three-bus microgrid and of the stiff grid, same
//! controller, same set-point step: the recorded waveforms agree within the
//! tolerances stated below.

mod switched_support;

use der_app::equilibrium;
use der_app::microgrid::params::PowerStep;
use der_app::microgrid::{self, MicrogridRun, References};
use der_app::params::{Config, Integrator};
use der_app::plant::switched::ConverterKind;
use der_app::sim::switched::simulate_stiff_grid;
use der_app::sim::{SimStatus, StateFeedback};
use switched_support::{microgrid_controller as controller, pole_placement};

fn short(integrator: Integrator, max_step: f64) -> Config {
    let mut cfg = Config::default();
    cfg.switched.integrator = integrator;
    cfg.switched.max_step = max_step;
    cfg.microgrid.duration = 0.06;
    cfg.microgrid.converter = ConverterKind::Switched;
    cfg.microgrid.steps = vec![PowerStep {
        t: 0.02,
        p: 3600.0,
        q: 1600.0,
    }];
    cfg
}

fn run(integrator: Integrator, max_step: f64) -> MicrogridRun {
    let cfg = short(integrator, max_step);
    let r = microgrid::run(&cfg, &mut controller(&cfg), References::PowerToCurrents).expect("runs");
    assert_eq!(r.status, SimStatus::Completed);
    assert_eq!(r.integrator, integrator);
    r
}

/// Largest |a - b| over the records of one recorded quantity.
fn worst(
    a: &MicrogridRun,
    b: &MicrogridRun,
    f: impl Fn(&microgrid::MicrogridRecord) -> f64,
) -> f64 {
    assert_eq!(a.records.len(), b.records.len());
    a.records
        .iter()
        .zip(&b.records)
        .map(|(x, y)| {
            assert!((x.t - y.t).abs() < 1e-12);
            (f(x) - f(y)).abs()
        })
        .fold(0.0, f64::max)
}

/// [i_o (A), P (W), Q (VAR), delta (rad), bus voltages (pu), grid P (W)].
fn differences(a: &MicrogridRun, b: &MicrogridRun) -> [f64; 6] {
    [
        worst(a, b, |r| r.i_o[0]).max(worst(a, b, |r| r.i_o[1])),
        worst(a, b, |r| r.der_power[0]),
        worst(a, b, |r| r.der_power[1]),
        worst(a, b, |r| r.delta),
        (0..3)
            .map(|k| worst(a, b, |r| r.v_pu[k]))
            .fold(0.0, f64::max),
        worst(a, b, |r| r.grid[0]),
    ]
}

/// Stated tolerances of the exact integrator against RK4 at 1 us steps
/// over 60 ms with a P and Q step at 20 ms: period-mean DER currents
/// within 5e-3 A (0.025 % of the 20 A set-point), DER P and Q within
/// 2.5 W / VAR (0.07 % of 3.6 kW), the PLL angle within 5e-6 rad, bus
/// voltages within 1e-4 pu, the main grid's P within 200 W (4e-5 of its
/// 5 MW). Measured: 2.0e-3 A, 1.05 W, 1.2 VAR, 8e-7 rad, 4.3e-5 pu, 73 W.
/// RK4 converges towards the exact solution: RK4 at 5 us (the default
/// step) is further from it than RK4 at 1 us.
#[test]
fn exact_integrator_agrees_with_fine_rk4_on_the_microgrid() {
    let exact = run(Integrator::Exact, 5e-6);
    let fine = run(Integrator::Rk4, 1e-6);
    let coarse = run(Integrator::Rk4, 5e-6);
    assert!(exact.records.len() >= 60);
    let d = differences(&exact, &fine);
    let dc = differences(&exact, &coarse);
    // The step moved the currents, so the comparison covers a transient.
    let swing = fine
        .records
        .iter()
        .map(|r| r.i_o[0])
        .fold(f64::MIN, f64::max)
        - fine
            .records
            .iter()
            .map(|r| r.i_o[0])
            .fold(f64::MAX, f64::min);
    eprintln!(
        "exact vs RK4 1 us: |di_o| {:.2e} A, |dP| {:.2e} W, |dQ| {:.2e} VAR, |ddelta| {:.2e} rad, \
         |dv| {:.2e} pu, |dP_grid| {:.2e} W (i_od swing {swing:.2} A)\n\
         exact vs RK4 5 us: |di_o| {:.2e} A, |dP| {:.2e} W, |dQ| {:.2e} VAR, |ddelta| {:.2e} rad, \
         |dv| {:.2e} pu, |dP_grid| {:.2e} W\nCPU: exact {:?} s, RK4 1 us {:?} s, RK4 5 us {:?} s",
        d[0],
        d[1],
        d[2],
        d[3],
        d[4],
        d[5],
        dc[0],
        dc[1],
        dc[2],
        dc[3],
        dc[4],
        dc[5],
        exact.cpu_time,
        fine.cpu_time,
        coarse.cpu_time
    );
    assert!(swing > 1.0, "the step must move i_od: {swing}");
    assert!(d[0] < 5e-3, "i_o {}", d[0]);
    assert!(d[1] < 2.5 && d[2] < 2.5, "P {}, Q {}", d[1], d[2]);
    assert!(d[3] < 5e-6, "delta {}", d[3]);
    assert!(d[4] < 1e-4, "v {}", d[4]);
    assert!(d[5] < 200.0, "grid P {}", d[5]);
    assert!(
        d[0] < dc[0] && d[4] < dc[4],
        "RK4 at 1 us must be nearer: {d:?} vs {dc:?}"
    );
}

/// Behind the stiff grid (no network blocks, only the PLL stepped once per
/// period): period-mean output currents within 2e-4 A of RK4's at the
/// default 5 us step (measured 2.9e-5 A).
#[test]
fn exact_integrator_agrees_with_fine_rk4_behind_a_stiff_grid() {
    let mut cfg = Config::default();
    let eq = equilibrium::from_currents(&cfg.plant, cfg.setpoint.i_d, cfg.setpoint.i_q)
        .expect("equilibrium");
    let (k, _) = pole_placement(&cfg.plant, &eq, [-300.0, -800.0, -1500.0], [1.0, 1.0]);
    let ctl = || StateFeedback {
        nominal: cfg.plant,
        target: eq,
        gain: Some(k),
    };
    let sp = der_app::params::SetPoint {
        i_d: 20.0,
        i_q: 5.0,
    };
    let mut runs = Vec::new();
    for integrator in [Integrator::Exact, Integrator::Rk4] {
        cfg.switched.integrator = integrator;
        let r = simulate_stiff_grid(
            &cfg,
            ConverterKind::Switched,
            &mut ctl(),
            &eq.xe,
            0.03,
            &[(0.01, sp)],
        )
        .expect("runs");
        assert_eq!(r.status, SimStatus::Completed);
        runs.push(r);
    }
    let err = runs[0]
        .periods
        .iter()
        .zip(&runs[1].periods)
        .map(|(a, b)| {
            (a.mean_i_o[0] - b.mean_i_o[0])
                .abs()
                .max((a.mean_i_o[1] - b.mean_i_o[1]).abs())
        })
        .fold(0.0, f64::max);
    eprintln!("stiff grid, exact vs RK4: max |d mean i_o| = {err:.2e} A");
    assert!(err < 2e-4, "{err}");
}

//! Online re-design (`der adapt`): after the grid inductance doubles, the K
//! designed from the fresh 0.1 s window is LMI-certified with a consistent
//! remainder bound, A' + B' K is Hurwitz for the changed plant's analytic
//! linearisation (computed here independently of the study), the switch is
//! bumpless, and the re-designed loop removes the offset the fixed K leaves.

use der_app::design::remainder::Verdict;
use der_app::equilibrium;
use der_app::params::Config;
use der_app::plant::LumpedModel;
use der_app::sim::SimStatus;
use der_app::studies::adapt::{run_adapt, AdaptSettings, GridChange};
use der_app::validate::closed_loop_eigenvalues;

#[test]
fn redesign_after_the_inductance_doubles_is_certified_stable_and_bumpless() {
    let cfg = Config::default();
    let s = AdaptSettings::default();
    let change: GridChange = "lg-x2".parse().expect("parses");
    let run = run_adapt(&cfg, change, &s).expect("study runs");
    let r = run.redesign.as_ref().expect("a re-design happened");
    assert!(run.error.is_none(), "{:?}", run.error);
    // Certified: the LMI check passed and the window does not falsify DR.
    assert!(r.outcome.lmi_certified, "{}", r.outcome.verdict());
    assert_eq!(r.outcome.remainder.verdict, Verdict::Consistent);
    assert!(r.outcome.not_falsified && r.accepted);
    let k = r.outcome.k.expect("K");
    // The window is 0.1 s long and starts delay after the change.
    assert!(
        (r.window[0] - (s.t_change + s.delay)).abs() < 2e-4,
        "{:?}",
        r.window
    );
    assert!(
        (r.window[1] - r.window[0] - 0.1).abs() < 2e-4,
        "{:?}",
        r.window
    );
    // A re-design takes milliseconds (4-10 ms measured in release).
    assert!(
        r.design_time > 0.0 && r.design_time < 0.5,
        "{} s",
        r.design_time
    );

    // eig(A' + B' K) for the changed plant (L' = L + L_g) at the set-point.
    let mut changed = cfg.plant;
    changed.l += cfg.filter.l_g;
    let eq = equilibrium::from_currents(&changed, cfg.setpoint.i_d, cfg.setpoint.i_q)
        .expect("equilibrium");
    let (a, b) = LumpedModel::new(changed).linearize(&eq.xe, &eq.ue);
    let ev = closed_loop_eigenvalues(&a, &b, &k);
    assert!(ev.iter().all(|e| e.re < -10.0), "{ev:?}");

    // Both runs complete; the re-designed loop settles on the set-point.
    use der_app::adapt::Contender;
    assert_eq!(
        run.contenders,
        [
            Contender::Fixed,
            Contender::Integral,
            Contender::Redesign,
            Contender::Vector
        ]
    );
    let [fixed, integral, adapted, vector] = &run.reports[..] else {
        panic!("four runs expected, got {}", run.reports.len());
    };
    for r in [fixed, integral, adapted, vector] {
        assert_eq!(r.status, SimStatus::Completed, "{}", r.controller);
    }
    let [f_fixed, f_integral, f_adapt, f_vector] = &run.figures[..] else {
        panic!("four figure rows expected");
    };
    // Integral action: no steady error (1 % of the set-point), and its
    // design is certified with the derived bound.
    assert!(
        f_integral.steady_after < 0.01 * 15f64.hypot(10.0),
        "{}",
        f_integral.steady_after
    );
    assert_eq!(
        run.integral.certificate.level,
        der_app::design::certify::Level::Certified
    );
    assert!(f_integral
        .eigenvalues
        .as_ref()
        .is_some_and(|e| e.len() == 5 && e.iter().all(|v| v.re < 0.0)));
    // Vector control has no data design: no eigenvalues reported.
    assert!(f_vector.eigenvalues.is_none());
    // 2 % of the 15 A set-point (measured 0.25 A on the default 500-slot
    // window at h = 0.1 ms; 0.12 A on the paper's 50 samples at 0.5 ms).
    assert!(f_adapt.steady_after < 0.3, "{}", f_adapt.steady_after);
    assert!(
        f_fixed.steady_after > 5.0 * f_adapt.steady_after,
        "fixed {} vs re-designed {}",
        f_fixed.steady_after,
        f_adapt.steady_after
    );
    assert!(
        f_adapt.step_settling.is_some_and(|t| t < 0.1),
        "{:?}",
        f_adapt.step_settling
    );

    // Bumpless: the input at the switch is the operating input u_bar held
    // during the design latency.
    let recs = &adapted.trajectory.records;
    let at = |t: f64| {
        recs.iter()
            .min_by(|x, y| (x.t - t).abs().total_cmp(&(y.t - t).abs()))
            .expect("records")
    };
    let u_bar = r.operating_point.ue;
    let before = at(r.switched_at - 1e-3);
    let after = at(r.switched_at);
    for i in 0..2 {
        assert!(
            (before.u[i] - u_bar[i]).abs() < 1e-9,
            "{:?} {u_bar:?}",
            before.u
        );
        assert!(
            (after.u[i] - u_bar[i]).abs() < 1e-6 * u_bar[i].abs(),
            "{:?} {u_bar:?}",
            after.u
        );
    }
}

#[test]
fn grid_changes_parse_and_bad_ones_are_errors() {
    assert_eq!(
        "lg-x4".parse::<GridChange>(),
        Ok(GridChange::Inductance { factor: 4.0 })
    );
    assert_eq!(
        "vg-sag:0.8".parse::<GridChange>(),
        Ok(GridChange::VoltageSag { pu: 0.8 })
    );
    assert_eq!(
        "r-x1.5".parse::<GridChange>(),
        Ok(GridChange::Resistance { factor: 1.5 })
    );
    assert_eq!(
        "fg-step:0.5".parse::<GridChange>(),
        Ok(GridChange::Frequency { hz: 0.5 })
    );
    for bad in ["lg-x0", "lg-xfoo", "vg-sag:2", "weak", "r-x-1", "fg-step:9"] {
        let e = bad.parse::<GridChange>().expect_err(bad);
        assert!(e.contains(bad), "{e}");
    }
    // A timeline whose switch comes after the set-point step is refused.
    let s = AdaptSettings {
        delay: 0.5,
        ..AdaptSettings::default()
    };
    let e = run_adapt(
        &Config::default(),
        GridChange::Inductance { factor: 2.0 },
        &s,
    )
    .expect_err("timeline");
    assert!(e.to_string().contains("timeline"), "{e}");
}

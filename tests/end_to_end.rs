//! End to end, the product's main path: the default experiment, the design
//! of K with specs/der_program20.lmi through lmi-dsl, and the nonlinear closed
//! loop, which must settle to the set-point.

use der_app::design::{design, DesignOptions, ProgramChoice};
use der_app::sim::SimStatus;
use der_app::validate::{validate, ValidationScenario};
use der_app::{design_data, Config};

#[test]
fn default_experiment_design_and_closed_loop_settle_to_the_set_point() {
    let cfg = Config::default();
    let data = design_data(&cfg).expect("the default experiment runs");
    assert_eq!((data.x1.rows, data.x1.cols), (3, cfg.experiment.samples));
    let o = design(&data, &DesignOptions::default()).expect("the design runs");
    assert!(
        o.lmi_certified,
        "the LMI check failed: {:?}",
        o.check_failures
    );
    assert!(o.k.is_some(), "a gain");
    // The default experiment (integral data) is certified: the bound derived
    // from the priors holds, the data do not falsify it, the margin covers it.
    let (_, cert) =
        der_app::studies::certificate::certify_experiment(&cfg, &DesignOptions::default(), true)
            .expect("the certification runs");
    assert_eq!(
        cert.level,
        der_app::design::certify::Level::Certified,
        "{}",
        cert.describe()
    );
    let m = cert.margin.expect("a margin");
    assert!(m.s_feasible >= 1.0 && m.norm >= cert.required, "{m:?}");
    assert!(cert.data_lower_bound <= cert.required);
    assert_eq!(
        o.model_stable(),
        Some(true),
        "eig(A + BK) = {:?}",
        o.closed_loop_eigenvalues
    );
    // The paper's K has a pole near -1e5 rad/s that a 10 kHz sampled
    // controller cannot realise; the variant with a decay rate and a gain
    // limit is what the closed loop runs on.
    let limited = DesignOptions {
        program: ProgramChoice::Limited {
            alpha: 50.0,
            kmax: 1000.0,
        },
        ..DesignOptions::default()
    };
    let o = design(&data, &limited).expect("the design runs");
    assert!(
        o.lmi_certified,
        "the LMI check failed: {:?}",
        o.check_failures
    );
    let k = o.k.expect("a gain");
    assert_eq!(
        o.model_stable(),
        Some(true),
        "eig(A + BK) = {:?}",
        o.closed_loop_eigenvalues
    );
    let slowest = o
        .closed_loop_eigenvalues
        .unwrap()
        .iter()
        .map(|e| e.re)
        .fold(f64::MIN, f64::max);
    assert!(slowest < -50.0, "decay rate not met: {slowest}");
    // The nonlinear closed loop: a set-point step 15/10 A -> 20/5 A.
    let sc = ValidationScenario::preset("step", 0.3).expect("preset");
    let r = validate(&cfg, &k, &sc).expect("the simulation runs");
    assert_eq!(r.status, SimStatus::Completed);
    let last = r.segments.last().expect("a segment");
    // The README: about 30 ms.
    assert!(
        last.settling_time.is_some_and(|t| t < 0.05),
        "did not settle within 50 ms: {last:?}"
    );
    for c in last.channels.iter().take(2) {
        assert!(
            c.steady_state_error.abs() < 0.02 * 20.0,
            "{}: steady-state error {}",
            c.name,
            c.steady_state_error
        );
    }
}

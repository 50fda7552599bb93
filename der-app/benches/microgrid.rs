//! The three-bus microgrid study's run (3 s, switched three-level bridge,
//! the default config) with the exact integrator and with the RK4 one, in
//! the same process on the same inputs: the DER's gain designed once from
//! data (the plain decay + gain-limit design of `der microgrid`), then each
//! integrator's run inside the P/Q outer loops; prints CPU time, wall time
//! and the real-time factor (CPU / simulated time) of each, median of 3.
//!
//! Run: `cargo bench -p der-app --bench microgrid`

use der_app::params::{Config, Integrator};
use der_app::studies::microgrid::{design_default_gain, run_study, StudySettings};

fn main() {
    let cfg = Config::default();
    let k = match design_default_gain(&cfg) {
        Ok((o, _)) => match o.k {
            Some(k) => k,
            None => {
                eprintln!("the default design gave no K");
                std::process::exit(1)
            }
        },
        Err(e) => {
            eprintln!("design failed: {e}");
            std::process::exit(1)
        }
    };
    let mut rows = Vec::new();
    for integrator in [Integrator::Exact, Integrator::Rk4] {
        let mut c = cfg.clone();
        c.switched.integrator = integrator;
        let settings = StudySettings {
            k: Some(k),
            ..StudySettings::default()
        };
        let mut runs = Vec::new();
        for _ in 0..3 {
            match run_study(&c, &settings) {
                Ok(s) => runs.push(s.run),
                Err(e) => {
                    eprintln!("{integrator}: {e}");
                    std::process::exit(1)
                }
            }
        }
        runs.sort_by(|a, b| a.real_time_factor().total_cmp(&b.real_time_factor()));
        let r = &runs[1];
        println!(
            "{integrator:>5}: simulated {:.3} s ({}), CPU {} s, wall {:.4} s: real-time factor {:.4} \
             (CPU / simulated; {:.1}x faster than real time), median of 3",
            r.simulated_time,
            r.status,
            r.cpu_time.map_or("n/a".into(), |c| format!("{c:.4}")),
            r.wall_time,
            r.real_time_factor(),
            r.speed_up()
        );
        rows.push(r.real_time_factor());
    }
    println!(
        "exact is {:.1}x faster than RK4 (ratio of the CPU times)",
        rows[1] / rows[0]
    );
}

//! The figures of the studies, from validation and P/Q reports:
//! currents against references (paper Fig. 4), P and Q (Fig. 5), the
//! controller comparison (Fig. 6).

use super::plot::{curve_color, Figure, Panel, Series, REFERENCE_COLOR};
use crate::plant::{DELTA, I_OD, I_OQ, OMEGA_S, V_S};
use crate::validate::{Comparison, PqReport, ValidationReport};

fn reference_at(r: &ValidationReport, t: f64, i: usize) -> f64 {
    r.segments
        .iter()
        .rev()
        .find(|m| m.t_start <= t + 1e-12)
        .or(r.segments.first())
        .map_or(f64::NAN, |m| m.reference.xe[i])
}

fn state_series(r: &ValidationReport, i: usize, label: &str, color: usize) -> Series {
    Series::solid(
        label,
        color,
        r.trajectory.records.iter().map(|x| (x.t, x.x[i])).collect(),
    )
}

fn reference_series(r: &ValidationReport, i: usize, label: &str, color: usize) -> Series {
    Series::dashed(
        label,
        color,
        r.trajectory
            .records
            .iter()
            .map(|x| (x.t, reference_at(r, x.t, i)))
            .collect(),
    )
}

/// States against their references, and the inputs (paper Fig. 4).
pub fn currents_figure(r: &ValidationReport, title: &str) -> Figure {
    let recs = &r.trajectory.records;
    Figure {
        title: title.to_string(),
        x_label: "t [s]".into(),
        panels: vec![
            Panel {
                y_label: "current [A]".into(),
                series: vec![
                    state_series(r, I_OD, "i_od", 0),
                    reference_series(r, I_OD, "i_od ref", REFERENCE_COLOR),
                    state_series(r, I_OQ, "i_oq", 1),
                    reference_series(r, I_OQ, "i_oq ref", 3),
                ],
            },
            Panel {
                y_label: "delta [rad]".into(),
                series: vec![
                    state_series(r, DELTA, "delta", 2),
                    reference_series(r, DELTA, "xe3", REFERENCE_COLOR),
                ],
            },
            Panel {
                y_label: "v_s [V]".into(),
                series: vec![Series::solid(
                    "v_s",
                    0,
                    recs.iter().map(|x| (x.t, x.u[V_S])).collect(),
                )],
            },
            Panel {
                y_label: "omega_s [rad/s]".into(),
                series: vec![Series::solid(
                    "omega_s",
                    1,
                    recs.iter().map(|x| (x.t, x.u[OMEGA_S])).collect(),
                )],
            },
        ],
    }
}

/// P and Q against their references, and the current references of the outer
/// loops (paper Fig. 5).
pub fn pq_figure(r: &PqReport, title: &str) -> Figure {
    let recs = &r.trajectory.records;
    Figure {
        title: title.to_string(),
        x_label: "t [s]".into(),
        panels: vec![
            Panel {
                y_label: "P [W]".into(),
                series: vec![
                    Series::solid("P", 0, recs.iter().map(|x| (x.t, x.power.p)).collect()),
                    Series::dashed(
                        "P ref",
                        REFERENCE_COLOR,
                        r.log.iter().map(|s| (s.t, s.p_ref)).collect(),
                    ),
                ],
            },
            Panel {
                y_label: "Q [VAR]".into(),
                series: vec![
                    Series::solid("Q", 1, recs.iter().map(|x| (x.t, x.power.q)).collect()),
                    Series::dashed(
                        "Q ref",
                        REFERENCE_COLOR,
                        r.log.iter().map(|s| (s.t, s.q_ref)).collect(),
                    ),
                ],
            },
            Panel {
                y_label: "current [A]".into(),
                series: vec![
                    Series::solid("i_od", 0, recs.iter().map(|x| (x.t, x.x[I_OD])).collect()),
                    Series::dashed(
                        "i_od ref (outer loop)",
                        REFERENCE_COLOR,
                        r.log.iter().map(|s| (s.t, s.i_ref[0])).collect(),
                    ),
                    Series::solid("i_oq", 1, recs.iter().map(|x| (x.t, x.x[I_OQ])).collect()),
                    Series::dashed(
                        "i_oq ref (outer loop)",
                        3,
                        r.log.iter().map(|s| (s.t, s.i_ref[1])).collect(),
                    ),
                ],
            },
        ],
    }
}

/// i_od and i_oq of every controller of a comparison, with the references
/// (paper Fig. 6).
pub fn comparison_figure(c: &Comparison, title: &str) -> Figure {
    let mut panels = Vec::new();
    for (i, name) in [(I_OD, "i_od [A]"), (I_OQ, "i_oq [A]")] {
        let mut series: Vec<Series> = c
            .reports
            .iter()
            .enumerate()
            .map(|(k, r)| state_series(r, i, &r.controller, curve_color(k)))
            .collect();
        if let Some(r) = c.reports.first() {
            series.push(reference_series(r, i, "reference", REFERENCE_COLOR));
        }
        panels.push(Panel {
            y_label: name.into(),
            series,
        });
    }
    Figure {
        title: title.to_string(),
        x_label: "t [s]".into(),
        panels,
    }
}

/// P of several P/Q runs (e.g. state feedback vs vector control inner loops).
pub fn pq_comparison_figure(runs: &[&PqReport], title: &str) -> Figure {
    let mut p = Vec::new();
    let mut q = Vec::new();
    for (k, r) in runs.iter().enumerate() {
        let recs = &r.trajectory.records;
        p.push(Series::solid(
            &r.controller,
            curve_color(k),
            recs.iter().map(|x| (x.t, x.power.p)).collect(),
        ));
        q.push(Series::solid(
            &r.controller,
            curve_color(k),
            recs.iter().map(|x| (x.t, x.power.q)).collect(),
        ));
    }
    if let Some(r) = runs.first() {
        p.push(Series::dashed(
            "P ref",
            3,
            r.log.iter().map(|s| (s.t, s.p_ref)).collect(),
        ));
        q.push(Series::dashed(
            "Q ref",
            3,
            r.log.iter().map(|s| (s.t, s.q_ref)).collect(),
        ));
    }
    Figure {
        title: title.to_string(),
        x_label: "t [s]".into(),
        panels: vec![
            Panel {
                y_label: "P [W]".into(),
                series: p,
            },
            Panel {
                y_label: "Q [VAR]".into(),
                series: q,
            },
        ],
    }
}

/// The DER in the microgrid (paper Fig. 12): P and Q against their
/// references, and the output currents (with the outer loops' current
/// references where logged).
pub fn microgrid_pq_figure(
    run: &crate::microgrid::MicrogridRun,
    pq_log: &[crate::control::PqSample],
    title: &str,
) -> Figure {
    let recs = &run.records;
    let series =
        |label: &str, color: usize, f: &dyn Fn(&crate::microgrid::MicrogridRecord) -> f64| {
            Series::solid(label, color, recs.iter().map(|r| (r.t, f(r))).collect())
        };
    let reference = |label: &str, f: &dyn Fn(&crate::microgrid::MicrogridRecord) -> f64| {
        Series::dashed(
            label,
            REFERENCE_COLOR,
            recs.iter().map(|r| (r.t, f(r))).collect(),
        )
    };
    let mut currents = vec![
        series("i_od", 0, &|r| r.i_o[0]),
        series("i_oq", 1, &|r| r.i_o[1]),
    ];
    if !pq_log.is_empty() {
        currents.push(Series::dashed(
            "i_od ref (outer loop)",
            REFERENCE_COLOR,
            pq_log.iter().map(|s| (s.t, s.i_ref[0])).collect(),
        ));
        currents.push(Series::dashed(
            "i_oq ref (outer loop)",
            3,
            pq_log.iter().map(|s| (s.t, s.i_ref[1])).collect(),
        ));
    } else if recs.iter().any(|r| r.i_ref[0].is_finite()) {
        currents.push(reference("i_od ref", &|r| r.i_ref[0]));
        currents.push(Series::dashed(
            "i_oq ref",
            3,
            recs.iter().map(|r| (r.t, r.i_ref[1])).collect(),
        ));
    }
    Figure {
        title: title.to_string(),
        x_label: "t [s]".into(),
        panels: vec![
            Panel {
                y_label: "P [W]".into(),
                series: vec![
                    series("P (DER)", 0, &|r| r.der_power[0]),
                    reference("P ref", &|r| r.der_ref[0]),
                ],
            },
            Panel {
                y_label: "Q [VAR]".into(),
                series: vec![
                    series("Q (DER)", 1, &|r| r.der_power[1]),
                    reference("Q ref", &|r| r.der_ref[1]),
                ],
            },
            Panel {
                y_label: "current [A]".into(),
                series: currents,
            },
        ],
    }
}

/// The network of the microgrid run: bus voltages (pu) and the active
/// powers of the wind farm, the battery and the main grid (MW).
pub fn microgrid_network_figure(run: &crate::microgrid::MicrogridRun, title: &str) -> Figure {
    let recs = &run.records;
    let volt = |k: usize| {
        Series::solid(
            &format!("bus {}", k + 1),
            curve_color(k),
            recs.iter().map(|r| (r.t, r.v_pu[k])).collect(),
        )
    };
    let mw = |label: &str, color: usize, f: &dyn Fn(&crate::microgrid::MicrogridRecord) -> f64| {
        Series::solid(
            label,
            color,
            recs.iter().map(|r| (r.t, f(r) * 1e-6)).collect(),
        )
    };
    Figure {
        title: title.to_string(),
        x_label: "t [s]".into(),
        panels: vec![
            Panel {
                y_label: "|v| [pu]".into(),
                series: (0..3).map(volt).collect(),
            },
            Panel {
                y_label: "P [MW]".into(),
                series: vec![
                    mw("wind farm", 2, &|r| r.wind[0]),
                    mw("battery", 4, &|r| r.battery[0]),
                    mw("main grid (into bus 3)", 3, &|r| r.grid[0]),
                ],
            },
            Panel {
                y_label: "Q [MVAR]".into(),
                series: vec![
                    mw("wind farm", 2, &|r| r.wind[1]),
                    mw("battery", 4, &|r| r.battery[1]),
                    mw("main grid (into bus 3)", 3, &|r| r.grid[1]),
                ],
            },
        ],
    }
}

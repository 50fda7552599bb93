//! `der microgrid` without --k: the DER's K is designed at run time from a
//! data experiment on its own (filtered) plant with the decay + gain-limit
//! program, and the paper's scenario (3 s: P 3 -> 3.6 kW at 1 s, Q 2 -> 1.6
//! kVAR at 2 s) runs to completion, each segment settled within 0.8 s, with P and Q errors after settling below 3 % of P* and 5 % of
//! Q* (P, Q at the filter capacitor, the outer loops regulate the
//! converter-terminal estimate, so the filter's share remains).

use der_app::params::Config;
use der_app::plant::switched::ConverterKind;
use der_app::sim::SimStatus;
use der_app::studies::microgrid::{run_study, GainSource, StudySettings};

fn paper(converter: ConverterKind) -> Config {
    let mut cfg = Config::default();
    cfg.microgrid.converter = converter;
    cfg
}

#[test]
fn default_gain_is_designed_and_tracks_the_power_steps() {
    for kind in [ConverterKind::Averaged, ConverterKind::Switched] {
        let cfg = paper(kind);
        let study = run_study(&cfg, &StudySettings::default()).expect("study runs");
        let GainSource::Designed(o) = &study.source else {
            panic!("the default K must be designed");
        };
        assert!(o.lmi_certified, "{}", o.verdict());
        assert_eq!(o.k, Some(study.k));
        assert!(study.gain_description().contains("verdict"));
        let run = &study.run;
        assert_eq!(run.status, SimStatus::Completed, "{kind:?}");
        assert_eq!(run.overmodulated_periods, 0, "{kind:?}");
        assert_eq!(run.tracking.len(), 3);
        for t in &run.tracking {
            assert!(t.settling.is_some_and(|s| s < 0.8), "{kind:?}: {t:?}");
            assert!(t.error[0].abs() < 0.03 * t.reference[0], "{kind:?}: {t:?}");
            assert!(t.error[1].abs() < 0.05 * t.reference[1], "{kind:?}: {t:?}");
        }
        // The steps are followed: the segment means differ by about the steps.
        let m: Vec<[f64; 2]> = run.tracking.iter().map(|t| t.mean).collect();
        assert!((m[1][0] - m[0][0] - 600.0).abs() < 60.0, "{m:?}");
        assert!((m[2][1] - m[1][1] + 400.0).abs() < 60.0, "{m:?}");
        let rtf = run.real_time_factor();
        assert!(rtf > 0.0 && rtf < 20.0, "real-time factor {rtf}");
    }
}

/// `auto` runs the plain and the integral-action design, keeps the one with
/// the smaller tracking score and says which; each forced choice runs its
/// own design.
#[test]
fn the_default_design_is_the_better_tracker_and_says_so() {
    use der_app::studies::microgrid::{tracking_score, DesignChoice};
    let cfg = paper(ConverterKind::Averaged);
    let auto = run_study(&cfg, &StudySettings::default()).expect("auto");
    let plain = run_study(
        &cfg,
        &StudySettings {
            design: DesignChoice::Plain,
            ..StudySettings::default()
        },
    )
    .expect("plain");
    let integral = run_study(
        &cfg,
        &StudySettings {
            design: DesignChoice::Integral,
            ..StudySettings::default()
        },
    )
    .expect("integral");
    assert!(plain.k_i.is_none());
    assert!(integral.k_i.is_some(), "{}", integral.selection);
    let (sp, si) = (tracking_score(&plain.run), tracking_score(&integral.run));
    let sa = tracking_score(&auto.run);
    assert!(sp.is_finite() && si.is_finite(), "{sp} {si}");
    assert_eq!(sa, sp.min(si), "auto keeps the better score");
    let chosen = if si < sp { "integral" } else { "plain" };
    assert!(
        auto.selection.contains(&format!("the {chosen} design"))
            && auto.selection.contains("plain ")
            && auto.selection.contains("integral "),
        "{}",
        auto.selection
    );
    assert!(auto.summary().contains(&auto.selection));
}

//! The `der` binary end to end: each command with the paper's defaults, and
//! errors that name their place.

use std::path::PathBuf;
mod cli_support;

use cli_support::der;
use std::process::Output;

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("der-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    dir.join(name)
}

#[test]
fn params_prints_a_config_that_loads() {
    let o = der(&["params"]);
    assert!(o.status.success());
    let path = tmp("params.toml");
    std::fs::write(&path, stdout(&o)).expect("write");
    let p = path.to_str().expect("utf8");
    let o2 = der(&["params", "--config", p]);
    assert!(o2.status.success(), "{}", stderr(&o2));
    assert!(stdout(&o2).contains("l = 0.00262"), "{}", stdout(&o2));
}

#[test]
fn equilibrium_json_has_the_paper_values() {
    let o = der(&["equilibrium", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let xe3 = v["xe"][2].as_f64().expect("xe[2]");
    let ue1 = v["ue"][0].as_f64().expect("ue[0]");
    assert!(
        (xe3 + 0.131_473).abs() < 5e-7 && (ue1 - 419.343).abs() < 5e-4,
        "{v}"
    );
    let o = der(&["equilibrium", "--p", "3000", "--q", "2000", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = der(&["equilibrium", "--id", "400", "--iq", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("outside [-1, 1]"), "{}", stderr(&o));
    let o = der(&["equilibrium", "--id", "1", "--p", "3"]);
    assert!(!o.status.success());
}

#[test]
fn collect_is_reproducible_and_inspect_validates() {
    let (a, b) = (tmp("a.csv"), tmp("b.csv"));
    for f in [&a, &b] {
        let o = der(&[
            "collect",
            "--seed",
            "7",
            "--noise",
            "gaussian:0.5",
            "--out",
            f.to_str().expect("utf8"),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stdout(&o).contains("d(i_od)/dt [A/s]"));
    }
    let (ta, tb) = (std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
    assert_eq!(ta, tb, "same seed, same bytes");
    let o = der(&["inspect", a.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("500 samples, valid"));
    assert!(stdout(&o).contains("rank [X0; U0] = 5 of n + m = 5 needed, T = 500"));
    assert!(stdout(&o).contains("form: integral data"));

    // A corrupted copy is rejected with its line and column.
    let text = String::from_utf8(ta).expect("utf8");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let header = lines
        .iter()
        .position(|l| l.starts_with("t [s]"))
        .expect("header");
    let mut fields: Vec<String> = lines[header + 3].split(',').map(str::to_string).collect();
    fields[5] = "NaN".into();
    lines[header + 3] = fields.join(",");
    let bad = lines.join("\n");
    let c = tmp("c.csv");
    std::fs::write(&c, bad).expect("write");
    let o = der(&["inspect", c.to_str().expect("utf8")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("column `omega_s [rad/s]`") && stderr(&o).contains("not finite"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn simulate_reports_completion_and_divergence() {
    let out = tmp("traj.csv");
    let o = der(&[
        "simulate",
        "--x0",
        "0,0,0",
        "--k",
        "-2,0,0;0,0,100",
        "--step",
        "0.25:20:5",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("completed"));
    let text = std::fs::read_to_string(&out).expect("trajectory");
    assert!(text.contains("t [s],i_od [A]"));
    let o = der(&[
        "simulate",
        "--x0",
        "15.1,10,-0.13",
        "--k",
        "50,0,0;0,0,0",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(5), "{}", stdout(&o));
    assert!(stdout(&o).contains("diverged at t ="), "{}", stdout(&o));
}

#[test]
fn bad_config_names_the_field() {
    let path = tmp("bad.toml");
    std::fs::write(&path, "[experiment]\nh = -1.0\n").expect("write");
    let o = der(&["equilibrium", "--config", path.to_str().expect("utf8")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("experiment.h"), "{}", stderr(&o));
}

/// An output path that is an input of the same run (the config, or the data
/// set, under another spelling) is refused and the input is left as it was.
#[test]
fn outputs_never_overwrite_inputs() {
    let config = tmp("guard.toml");
    std::fs::write(&config, stdout(&der(&["params"]))).expect("write");
    let before = std::fs::read(&config).expect("read");
    let c = config.to_str().expect("utf8");
    let o = der(&["collect", "--config", c, "--out", c]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("is an input of this run"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read(&config).expect("read"), before);

    let data = tmp("guard.csv");
    let d = data.to_str().expect("utf8");
    let o = der(&["collect", "--out", d]);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = std::fs::read(&data).expect("read");
    let same = data.parent().expect("dir").join(".").join("guard.csv");
    let o = der(&["design", "--data", d, "--out", same.to_str().expect("utf8")]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("is an input of this run"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read(&data).expect("read"), before);
}

#[test]
fn help_lists_the_exit_codes_and_bad_input_exits_with_2() {
    let o = der(&["--help"]);
    assert!(o.status.success());
    let text = stdout(&o);
    for line in [
        "Exit codes:",
        "2  bad input",
        "3  infeasible",
        "4  not certified",
        "5  a run that diverged",
    ] {
        assert!(text.contains(line), "{line} missing from:\n{text}");
    }
    let o = der(&["collect", "--samples", "2", "--out", "/nonexistent/x.csv"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn a_data_file_with_a_byte_order_mark_loads() {
    let data = tmp("bom_src.csv");
    let o = der(&["collect", "--out", data.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut bytes = "\u{feff}".as_bytes().to_vec();
    bytes.extend(std::fs::read(&data).expect("read"));
    let bom = tmp("bom.csv");
    std::fs::write(&bom, bytes).expect("write");
    let o = der(&["inspect", bom.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("valid"), "{}", stdout(&o));
}

#[test]
fn huge_sample_counts_are_refused_before_anything_is_allocated() {
    let out = tmp("huge.csv");
    let o = der(&[
        "collect",
        "--samples",
        "100000000000",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--samples"), "{}", stderr(&o));
    let o = der(&[
        "collect",
        "--samples",
        "0",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--samples"), "{}", stderr(&o));
    let cfg = tmp("huge.toml");
    std::fs::write(&cfg, "[experiment]\nsamples = 100000000000\n").expect("write");
    let o = der(&[
        "collect",
        "--config",
        cfg.to_str().expect("utf8"),
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("experiment.samples"), "{}", stderr(&o));
}

#[test]
fn a_set_point_outside_the_input_limits_is_reported() {
    let cfg = tmp("limits.toml");
    std::fs::write(&cfg, "[limits]\nv_s = [0.0, 450.0]\n").expect("write");
    let c = cfg.to_str().expect("utf8");
    let o = der(&["equilibrium", "--config", c, "--id", "40", "--iq", "0"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning") && stderr(&o).contains("limits.v_s = [0, 450]"),
        "{}",
        stderr(&o)
    );
    let o = der(&["equilibrium", "--config", c]);
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
}

#[test]
fn design_json_gives_the_smallest_scaling_as_a_number() {
    let data = tmp("scaling.csv");
    let d = data.to_str().expect("utf8");
    let o = der(&["collect", "--out", d]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = der(&["design", "--data", d, "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let s = &v["remainder"]["smallest_scaling"];
    assert!(s.is_number(), "{s}");
    assert!(v["remainder"]["smallest_scaling_reason"].is_null());
}

#[test]
fn simulate_says_when_the_input_was_saturated_throughout() {
    let cfg = tmp("saturated.toml");
    std::fs::write(
        &cfg,
        "[setpoint]\ni_d = 40.0\ni_q = 0.0\n\n[limits]\nv_s = [0.0, 450.0]\n",
    )
    .expect("write");
    let out = tmp("saturated_traj.csv");
    let o = der(&[
        "simulate",
        "--config",
        cfg.to_str().expect("utf8"),
        "--duration",
        "0.01",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("saturated in all"), "{}", stdout(&o));
    assert!(stderr(&o).contains("limits.v_s"), "{}", stderr(&o));
}

#[test]
fn gain_files_in_each_form_load_and_bad_ones_are_named() {
    let out = tmp("gain_traj.csv");
    let run = |text: &str, name: &str| {
        let g = tmp(name);
        std::fs::write(&g, text).expect("write");
        der(&[
            "simulate",
            "--duration",
            "0.001",
            "--gain",
            g.to_str().expect("utf8"),
            "--out",
            out.to_str().expect("utf8"),
        ])
    };
    for (i, text) in [
        "[[0.1, 0.2, 0.3], [0.0, 0.0, 1.0]]",
        "{\"K\": [[0.1, 0.2, 0.3], [0.0, 0.0, 1.0]], \"certified\": false}",
        "{\"k\": [[0.1, 0.2, 0.3], [0.0, 0.0, 1.0]]}",
    ]
    .iter()
    .enumerate()
    {
        let o = run(text, &format!("gain{i}.json"));
        assert!(o.status.success(), "{text}: {}", stderr(&o));
        assert!(stdout(&o).contains("closed loop"), "{}", stdout(&o));
    }
    for text in ["{\"gain\": 1}", "[[1, 2], [3, 4]]", "[[1, 2, 3]"] {
        let o = run(text, "bad_gain.json");
        assert_eq!(o.status.code(), Some(2), "{text}");
        assert!(stderr(&o).contains("--gain"), "{}", stderr(&o));
    }
}

/// `der design` on success, with each option: the default experiment's data
/// (integral form) are certified with the derived bound in SI and per unit,
/// with the decay rate and gain limit too; `--json` carries the level and
/// the bounds; an assumed `--dr` is at most conditional (exit 4).
#[test]
fn design_options_on_success_and_the_levels_they_give() {
    let data = tmp("design-data.csv");
    let o = der(&["collect", "--out", data.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", stderr(&o));
    let d = data.to_str().expect("utf8");
    for extra in [
        &[][..],
        &["--per-unit"][..],
        &["--decay", "50", "--kmax", "1000"][..],
    ] {
        let mut args = vec!["design", "--data", d, "--json"];
        args.extend_from_slice(extra);
        let o = der(&args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{extra:?}: {}{}",
            stdout(&o),
            stderr(&o)
        );
        let j: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("one JSON object");
        assert_eq!(j["level"], "certified", "{extra:?}: {j}");
        assert_eq!(j["certified"], true);
        let c = &j["certificate"];
        let (req, low, margin) = (
            c["required"].as_f64().expect("required"),
            c["data_lower_bound"].as_f64().expect("lower bound"),
            c["margin"]["norm"].as_f64().expect("margin"),
        );
        assert!(low < req && req <= margin, "{extra:?}: {c}");
        assert_eq!(c["bound"]["kind"], "derived");
        assert!(j["K"].is_array());
    }
    // The text summary names the level and the three bounds.
    let o = der(&["design", "--data", d, "--decay", "50", "--kmax", "1000"]);
    let s = stdout(&o);
    assert!(
        s.contains("certificate: certified") && s.contains("required <= margin"),
        "{s}"
    );
    // An assumed bound is an assumption: exit 4, never certified.
    let o = der(&["design", "--data", d, "--dr", "200", "--json"]);
    assert_eq!(o.status.code(), Some(4), "{}", stdout(&o));
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(j["level"], "conditional", "{j}");
    assert!(
        j["certificate"]["reasons"].to_string().contains("--dr"),
        "{j}"
    );
    // Five samples: never certified, and der inspect says why.
    let five = tmp("design-five.csv");
    let o = der(&[
        "collect",
        "--samples",
        "5",
        "--out",
        five.to_str().expect("utf8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = der(&["design", "--data", five.to_str().expect("utf8")]);
    assert_ne!(o.status.code(), Some(0), "{}", stdout(&o));
    assert!(stdout(&o).contains("T = 5 samples"), "{}", stdout(&o));
    let o = der(&["inspect", five.to_str().expect("utf8")]);
    assert!(
        stdout(&o).contains("NOT informative: T = 5 samples"),
        "{}",
        stdout(&o)
    );
}

/// `der design --integral --out` writes K and K_i; `der validate --gain`
/// runs K with K_i; a command that runs K alone refuses the file instead of
/// dropping K_i.
#[test]
fn integral_designs_carry_k_i_through_the_gain_file() {
    let data = tmp("integral_data.csv");
    let o = der(&["collect", "--out", data.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", stderr(&o));
    let gain = tmp("integral_gain.json");
    let o = der(&[
        "design",
        "--data",
        data.to_str().expect("utf8"),
        "--integral",
        "--decay",
        "50",
        "--kmax",
        "1000",
        "--no-margin",
        "--out",
        gain.to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert!(stdout(&o).contains("K_i = [["), "{}", stdout(&o));
    assert!(
        stdout(&o).contains("eig(A_a + B_a [K K_i])"),
        "{}",
        stdout(&o)
    );
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&gain).expect("gain file")).expect("json");
    assert_eq!(j["K_i"].as_array().map(|r| r.len()), Some(2), "{j}");
    assert_eq!(j["level"], "certified");
    let out = tmp("integral_validate");
    let o = der(&[
        "validate",
        "--gain",
        gain.to_str().expect("utf8"),
        "--no-pq",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = stdout(&o);
    assert!(s.contains("K_i = [[") && s.contains("(Hurwitz)"), "{s}");
    let o = der(&[
        "simulate",
        "--gain",
        gain.to_str().expect("utf8"),
        "--out",
        tmp("integral_sim.csv").to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--gain") && stderr(&o).contains("K_i"),
        "{}",
        stderr(&o)
    );
}

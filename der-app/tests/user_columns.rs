//! `der design` / `der inspect` on the user's own data: columns named,
//! ordered and scaled differently (CSV, `.npy`, `.mat`), read through a
//! column map (`--columns`, `[columns]`), with errors that name the column.

mod cli_support;

use cli_support::der;
use der_app::data::columns::{parse_mapped_csv, read_mapped, ColumnMap};
use der_app::data::DataSet;
use der_app::params::Config;
use der_app::sim::PlantKind;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("der-columns-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    dir.join(name)
}

/// A data set of the default experiment.
fn collected() -> DataSet {
    der_app::run_experiment(&Config::default(), PlantKind::Lumped)
        .expect("experiment")
        .data
}

/// The data set as a logger might write it: other names, another order,
/// time in ms and currents in mA, an extra column, no derivative columns
/// when `derivatives` is false.
fn user_csv(d: &DataSet, derivatives: bool) -> String {
    let e = &d.equilibrium;
    let mut s = format!(
        "# exported by the lab logger\n# xe = {},{},{}\n# ue = {},{}\n",
        e.xe[0], e.xe[1], e.xe[2], e.ue[0], e.ue[1]
    );
    // The experiment's metadata (derivative form, h, stride, ...): what
    // the certificate level depends on.
    for (k, v) in &d.meta {
        s.push_str(&format!("# {k} = {v}\n"));
    }
    s.push_str("time_ms,Iq_mA,Id_mA,angle,Vs,w,Vdc");
    if derivatives {
        s.push_str(",dId,dIq,dDelta");
    }
    s.push('\n');
    for p in &d.samples {
        s.push_str(&format!(
            "{:?},{:?},{:?},{:?},{:?},{:?},700",
            p.t * 1e3,
            p.x[1] * 1e3,
            p.x[0] * 1e3,
            p.x[2],
            p.u[0],
            p.u[1]
        ));
        if derivatives {
            s.push_str(&format!(
                ",{:?},{:?},{:?}",
                p.dx[0] * 1e3,
                p.dx[1] * 1e3,
                p.dx[2]
            ));
        }
        s.push('\n');
    }
    s
}

const MAP: &str = "t=time_ms:1e-3,i_od=Id_mA:1e-3,i_oq=Iq_mA:1e-3,delta=angle,v_s=Vs,omega_s=w";
const DMAP: &str = "di_od=dId:1e-3,di_oq=dIq:1e-3,ddelta=dDelta";

fn map(flags: &[&str]) -> ColumnMap {
    ColumnMap::from_flags(&flags.iter().map(|s| s.to_string()).collect::<Vec<_>>())
        .expect("valid map")
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

fn assert_same(got: &DataSet, want: &DataSet) {
    assert_eq!(got.samples.len(), want.samples.len());
    assert_eq!(got.equilibrium, want.equilibrium);
    for (g, w) in got.samples.iter().zip(&want.samples) {
        let (g, w) = (
            der_app::data::csv::row_values(g),
            der_app::data::csv::row_values(w),
        );
        for (a, b) in g.iter().zip(&w) {
            assert!(close(*a, *b), "{g:?} vs {w:?}");
        }
    }
}

#[test]
fn renamed_reordered_and_scaled_columns_read_as_the_data_set() {
    let d = collected();
    let text = user_csv(&d, true);
    let m = parse_mapped_csv(&text, "user.csv", &map(&[MAP, DMAP]), None).expect("reads");
    assert_same(&m.data, &d);
    assert!(
        m.notes
            .iter()
            .any(|n| n == "ignored columns (not mapped): Vdc"),
        "{:?}",
        m.notes
    );
    assert!(
        m.notes
            .iter()
            .any(|n| n.contains("t <- time_ms x 0.001") && n.contains("i_od <- Id_mA x 0.001")),
        "{:?}",
        m.notes
    );
    // The free comment is kept as metadata, and so is the map.
    assert!(m
        .data
        .meta
        .iter()
        .any(|(k, v)| k == "comment" && v == "exported by the lab logger"));
    assert!(m
        .data
        .meta
        .iter()
        .any(|(k, v)| k == "columns" && v.contains("t=time_ms:0.001")));
}

#[test]
fn without_derivative_columns_they_are_estimated_by_central_differences() {
    let d = collected();
    let m = parse_mapped_csv(&user_csv(&d, false), "user.csv", &map(&[MAP]), None).expect("reads");
    let n = d.samples.len();
    assert_eq!(m.data.samples.len(), n - 2);
    let h = d.samples[1].t - d.samples[0].t;
    for (k, s) in m.data.samples.iter().enumerate() {
        let (a, b) = (&d.samples[k], &d.samples[k + 2]);
        assert!(close(s.t, d.samples[k + 1].t));
        for i in 0..3 {
            let want = (b.x[i] - a.x[i]) / (2.0 * h);
            assert!(
                (s.dx[i] - want).abs() <= 1e-6 * want.abs().max(1.0),
                "{k} {i}: {} vs {want}",
                s.dx[i]
            );
        }
    }
    assert!(m
        .data
        .meta
        .iter()
        .any(|(k, v)| k == "derivative" && v == "central"));
    assert!(
        m.notes.iter().any(|n| n.contains("central differences")),
        "{:?}",
        m.notes
    );
    // Two of the three derivative columns: an error naming the third.
    let e = parse_mapped_csv(
        &user_csv(&d, true),
        "user.csv",
        &map(&[MAP, "di_od=dId,di_oq=dIq"]),
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("missing derivative column(s) ddelta"), "{e}");
}

#[test]
fn map_and_header_errors_name_the_column() {
    let d = collected();
    let text = user_csv(&d, true);
    let read = |flags: &[&str], text: &str| {
        parse_mapped_csv(text, "user.csv", &map(flags), None)
            .map(|_| ())
            .unwrap_err()
            .to_string()
    };
    let e = read(
        &["t=time_ms:1e-3,i_od=Idx,i_oq=Iq_mA,delta=angle,v_s=Vs,omega_s=w"],
        &text,
    );
    assert!(
        e.contains(&format!("user.csv: line {}", 4 + d.meta.len()))
            && e.contains("no column `Idx` (mapped to i_od)")
            && e.contains("time_ms, Iq_mA"),
        "{e}"
    );
    let e = read(
        &["t=time_ms,i_od=Id_mA,i_oq=Iq_mA,delta=angle,omega_s=w"],
        &text,
    );
    assert!(
        e.contains("missing required column v_s (`v_s [V]`)") && e.contains("--columns v_s=NAME"),
        "{e}"
    );
    let e = read(
        &["t=time_ms,i_od=Id_mA,i_oq=Id_mA,delta=angle,v_s=Vs,omega_s=w"],
        &text,
    );
    assert!(
        e.contains("column `Id_mA` is mapped to both i_od and i_oq"),
        "{e}"
    );
    let twice = text.replace(",Vdc", ",Vs");
    let e = read(&[MAP], &twice);
    assert!(
        e.contains("column `Vs` appears 2 times (at positions 5, 7)"),
        "{e}"
    );
    // Comments, the header, then data row 3 two lines below the first row.
    let hl = 4 + d.meta.len();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut fields: Vec<String> = lines[hl + 2].split(',').map(str::to_string).collect();
    fields[2] = "12.5mA".into();
    lines[hl + 2] = fields.join(",");
    let e = read(&[MAP, DMAP], &(lines.join("\n") + "\n"));
    assert!(
        e.contains(&format!(
            "line {} (data row 3), column `Id_mA`: not a number: `12.5mA`",
            hl + 3
        )),
        "{e}"
    );
    for (flags, want) in [
        (
            "i_od=a,i_od=b",
            "--columns: i_od is given twice (`a` and `b`)",
        ),
        ("foo=a", "`foo` is not a column of a data set"),
        ("i_od=Id:mA", "scale `mA` of column `Id` is not a number"),
        ("i_od=Id:0", "must be a finite, nonzero number"),
        ("i_od", "is not KEY=NAME"),
    ] {
        let e = ColumnMap::from_flags(&[flags.to_string()]).unwrap_err();
        assert!(e.contains(want), "{flags}: {e}");
    }
    // No equilibrium in the file and none given.
    let no_eq: String = text
        .lines()
        .filter(|l| !l.starts_with("# xe") && !l.starts_with("# ue"))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = read(&[MAP, DMAP], &no_eq);
    assert!(e.contains("the equilibrium is incomplete"), "{e}");
    let ok = parse_mapped_csv(&no_eq, "user.csv", &map(&[MAP, DMAP]), Some(d.equilibrium))
        .expect("fallback");
    assert!(
        ok.notes
            .iter()
            .any(|n| n.contains("configuration's set-point")),
        "{:?}",
        ok.notes
    );
}

#[test]
fn npy_and_mat_trajectories_read_through_the_map() {
    let d = collected();
    let eq = Some(d.equilibrium);
    let n = d.samples.len();
    // .npy: one row per sample; columns t, delta, i_od (mA), i_oq, v_s, omega_s, d...
    let col = |k: usize, j: usize| {
        let s = &d.samples[k];
        [
            s.t,
            s.x[2],
            s.x[0] * 1e3,
            s.x[1],
            s.u[0],
            s.u[1],
            s.dx[0],
            s.dx[1],
            s.dx[2],
        ][j]
    };
    let p = tmp("traj.npy");
    std::fs::write(
        &p,
        lmi_dsl::data::npy::write_npy(faer::Mat::from_fn(n, 9, col).as_ref()),
    )
    .expect("write");
    let m = map(&["t=0,delta=1,i_od=2:1e-3,i_oq=3,v_s=4,omega_s=5,di_od=6,di_oq=7,ddelta=8"]);
    let got = read_mapped(&p, &m, eq).expect(".npy reads");
    assert_same(&got.data, &d);
    let e = read_mapped(&p, &map(&["t=0"]), eq).unwrap_err().to_string();
    assert!(
        e.contains("missing required column i_od") && e.contains("0-based index"),
        "{e}"
    );
    let e = read_mapped(&p, &map(&["t=0,i_od=12"]), eq)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no column index `12` (mapped to i_od)"), "{e}");
    // .mat: one vector per column, the equilibrium as variables xe, ue.
    let vec_of = |j: usize| faer::Mat::from_fn(1, n, |_, k| col(k, j));
    let vars: Vec<(String, faer::Mat<f64>)> =
        ["time", "theta", "Id", "Iq", "Vs", "w", "dId", "dIq", "dth"]
            .iter()
            .enumerate()
            .map(|(j, name)| (name.to_string(), vec_of(j)))
            .chain([
                (
                    "xe".to_string(),
                    faer::Mat::from_fn(3, 1, |i, _| d.equilibrium.xe[i]),
                ),
                (
                    "ue".to_string(),
                    faer::Mat::from_fn(2, 1, |i, _| d.equilibrium.ue[i]),
                ),
            ])
            .collect();
    let refs: Vec<(&str, faer::MatRef<'_, f64>)> =
        vars.iter().map(|(n, m)| (n.as_str(), m.as_ref())).collect();
    let p = tmp("traj.mat");
    std::fs::write(&p, lmi_dsl::data::mat::write_mat(&refs, true)).expect("write");
    let m = map(&[
        "t=time,delta=theta,i_od=Id:1e-3,i_oq=Iq,v_s=Vs,omega_s=w,di_od=dId,di_oq=dIq,ddelta=dth",
    ]);
    let got = read_mapped(&p, &m, None).expect(".mat reads");
    assert_same(&got.data, &d);
    let e = read_mapped(
        &p,
        &map(&["t=time,delta=theta,i_od=xe,i_oq=Iq,v_s=Vs,omega_s=w"]),
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("variable `xe` (i_od) has 3 entries, `time` has"),
        "{e}"
    );
}

#[test]
fn der_inspect_and_design_take_columns_from_the_flag_and_the_config() {
    let d = collected();
    let csv = tmp("user.csv");
    std::fs::write(&csv, user_csv(&d, true)).expect("write");
    let f = csv.to_str().expect("utf8");
    // Without a map the header is refused, with a hint.
    let o = der(&["inspect", f]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--columns"), "{err}");
    let cols = format!("{MAP},{DMAP}");
    let o = der(&["inspect", f, "--columns", &cols]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        out.contains(&format!("{} samples, valid", d.samples.len()))
            && out.contains("ignored columns (not mapped): Vdc"),
        "{out}"
    );
    // The same map in a [columns] section, one key overridden by the flag.
    let cfg = tmp("columns.toml");
    let mut toml = String::from("[columns]\n");
    for item in cols.split(',') {
        let (k, v) = item.split_once('=').expect("pair");
        toml.push_str(&format!("{k} = \"{v}\"\n"));
    }
    std::fs::write(&cfg, toml.replace("Vs\"", "Vx\"")).expect("write");
    let c = cfg.to_str().expect("utf8");
    let o = der(&["inspect", f, "--config", c]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no column `Vx` (mapped to v_s)"), "{err}");
    let o = der(&["inspect", f, "--config", c, "--columns", "v_s=Vs"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // der design on the user's file gives the design of the data set.
    let own = tmp("own.csv");
    der_app::data::csv::write_data_set(&own, &d).expect("write");
    let run = |args: &[&str]| {
        let o = der(args);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout)
            .unwrap_or_else(|_| panic!("json: {}", String::from_utf8_lossy(&o.stderr)));
        (o.status.code(), v)
    };
    let (code_a, a) = run(&[
        "design",
        "--data",
        own.to_str().expect("utf8"),
        "--no-margin",
        "--json",
    ]);
    let (code_b, b) = run(&[
        "design",
        "--data",
        f,
        "--columns",
        &cols,
        "--no-margin",
        "--json",
    ]);
    assert_eq!(code_a, code_b);
    assert_eq!(a["level"], b["level"]);
    assert!(
        b["data_notes"].as_array().is_some_and(|n| !n.is_empty()),
        "{b}"
    );
    let (ka, kb) = (&a["K"], &b["K"]);
    for i in 0..2 {
        for j in 0..3 {
            let (x, y) = (ka[i][j].as_f64().expect("K"), kb[i][j].as_f64().expect("K"));
            // The data agree to rounding (x 1e3 x 1e-3); the solver ends
            // at its own tolerance.
            assert!(
                (x - y).abs() <= 1e-4 * x.abs().max(1.0),
                "K[{i}][{j}]: {x} vs {y}"
            );
        }
    }
}

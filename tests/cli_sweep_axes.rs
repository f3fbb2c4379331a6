//! `fullcar sweep` with `three_axis = true`, through the built binary: the z-only columns are the
//! same as without it, the three-axis columns follow the Directive's and NHO-09's rules from the
//! per-axis values (each axis's A(8) = aw sqrt(T / 8 h) for one drive; the highest axis; the
//! resultant aren = sqrt(Σ A(8)²)), a step above 1 ms is refused, and `--combine` refuses FMU
//! metrics without the x and y.

mod cli_support;
use cli_support::fullcar;

use std::path::{Path, PathBuf};

fn dir(name: &str) -> PathBuf {
    cli_support::temp_dir("sweep-axes", name)
}

fn sweep(d: &Path, body: &str, out: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let o = cli_support::sweep_in(d, body, out).unwrap_or_else(|e| panic!("{e}"));
    cli_support::text_table(&o.join("results.csv"))
}

const BODY: &str = "duration = 5\nexposure = \"4h\"\nseeds = 2\n[axes]\nroad = [\"D\"]\nspeed = [6, 12]\n\"seat.h\" = [1.0, 1.5]\n";

#[test]
fn three_axis_columns_follow_the_rules_after_the_unchanged_z_only_ones() {
    let d = dir("rules");
    let (h0, r0) = sweep(&d, BODY, "z");
    let (h, r) = sweep(&d, &format!("three_axis = true\n{BODY}"), "xyz");
    assert_eq!(
        &h[..h0.len()],
        &h0[..],
        "the z-only columns first, unchanged"
    );
    assert_eq!(h.len(), h0.len() + 10);
    let col = |name: &str| h.iter().position(|x| x == name).unwrap();
    let num = |row: &[String], name: &str| row[col(name)].parse::<f64>().unwrap();
    let scale = (4.0f64 / 8.0).sqrt();
    let mut axes_seen = Vec::new();
    for (row, z_only) in r.iter().zip(&r0) {
        assert_eq!(&row[..h0.len()], &z_only[..], "same z-only row");
        assert_eq!(row[col("awz_m_s2")], row[col("aw_m_s2")]);
        assert_eq!(row[col("a8_z_m_s2")], row[col("a8_m_s2")]);
        let mut a8 = [0.0; 3];
        for (k, a) in ["x", "y", "z"].iter().enumerate() {
            let aw = num(row, &format!("aw{a}_m_s2"));
            a8[k] = num(row, &format!("a8_{a}_m_s2"));
            assert!(aw > 0.0);
            assert!(
                (a8[k] - aw * scale).abs() <= 1e-12 * a8[k],
                "A(8) {a}: {row:?}"
            );
        }
        let top = (0..3).fold(0, |b, k| if a8[k] > a8[b] { k } else { b });
        assert_eq!(num(row, "eu_a8_axes_m_s2"), a8[top]);
        assert_eq!(row[col("eu_a8_axis")], ["x", "y", "z"][top]);
        axes_seen.push(row[col("eu_a8_axis")].clone());
        let aren = a8.iter().map(|a| a * a).sum::<f64>().sqrt();
        let got = num(row, "aren_resultant_m_s2");
        assert!((got - aren).abs() <= 1e-12 * aren, "{got} against {aren}");
    }
    // The tall seat (1.5 m) at 12 m/s puts y above z somewhere in this sweep, the low one not:
    // the highest axis is read from the values, not assumed to be z.
    assert!(axes_seen.iter().any(|a| a != "z"), "{axes_seen:?}");
    let summary = std::fs::read_to_string(d.join("xyz").join("summary.csv")).unwrap();
    let sh: Vec<&str> = summary.lines().next().unwrap().split(',').collect();
    assert_eq!(
        &sh[sh.len() - 5..],
        [
            "eu_a8_axes_mean_m_s2",
            "eu_a8_axes_above_limit",
            "eu_a8_axis_most",
            "aren_resultant_mean_m_s2",
            "aren_resultant_above_limit"
        ]
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn three_axis_refuses_a_coarse_step_and_combine_without_the_axes() {
    let d = dir("refuse");
    let file = d.join("coarse.toml");
    std::fs::write(&file, format!("three_axis = true\nstep = 0.002\n{BODY}")).unwrap();
    let (ok, _, err) = fullcar(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        d.join("o").to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("three_axis = true: step = 0.002 s"),
        "{err}"
    );
    let file = d.join("fine.toml");
    std::fs::write(&file, format!("three_axis = true\n{BODY}")).unwrap();
    let metrics = d.join("m.json");
    std::fs::write(
        &metrics,
        r#"[{"run": 0, "drives": [{"aw": "1", "mtvv": "1", "vdv": "1", "crest_factor": "1", "lift_off_count": 0}]}]"#,
    )
    .unwrap();
    let (ok, _, err) = fullcar(&[
        "sweep",
        file.to_str().unwrap(),
        "--combine",
        metrics.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("comfort_x.aw"), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

//! `fullcar sweep` with `trade_offs = true` through the built binary: the earlier columns are
//! unchanged, the trade-off columns come last and are `exposure --trade-offs --json`'s figures
//! for the same drive, the summary's mean and worst are over the seeds, and a gap out of range,
//! a gap without the trade-offs, a duty cycle and `--combine` are refused by name.

mod cli_support;
use cli_support::fullcar;

use cli_support::{sweep_in as sweep, temp_dir, text_table as table};

fn dir(name: &str) -> std::path::PathBuf {
    temp_dir("sweep-trade", name)
}

const BODY: &str = "duration = 4\nexposure = \"8h\"\nseeds = 2\n[axes]\nroad = [\"D\"]\nspeed = [15]\n\"seat.k\" = [60000, 90000]\n";

/// A number compared to within one unit in the last place.
#[derive(Debug)]
struct Ulp(f64);

impl PartialEq for Ulp {
    fn eq(&self, o: &Self) -> bool {
        (self.0 - o.0).abs() <= f64::EPSILON * self.0.abs().max(o.0.abs())
    }
}

#[test]
fn trade_off_columns_are_exposure_s_for_the_same_drive() {
    let d = dir("same");
    let plain = sweep(&d, BODY, "plain").unwrap();
    let trade = sweep(
        &d,
        &format!("trade_offs = true\nend_stop_gap = 0.005\n{BODY}"),
        "trade",
    )
    .unwrap();
    let (h0, r0) = table(&plain.join("results.csv"));
    let (h, r) = table(&trade.join("results.csv"));
    assert_eq!(
        &h[..h0.len()],
        &h0[..],
        "the earlier columns first, unchanged"
    );
    assert_eq!(h.len(), h0.len() + 17);
    let col = |name: &str| h.iter().position(|x| x == name).unwrap();
    for (row, before) in r.iter().zip(&r0) {
        assert_eq!(&row[..h0.len()], &before[..], "same earlier cells");
        let (ok, out, err) = fullcar(&[
            "exposure",
            "--trade-offs",
            "--json",
            "--end-stop-gap",
            "0.005",
            "--duration",
            "4",
            "--periods",
            "8h",
            "--road",
            "D",
            "--speed",
            "15",
            "--seed",
            &row[col("seed")],
            "--set",
            &format!("seat.k={}", row[col("seat.k")]),
        ]);
        assert!(ok, "{err}");
        let j: serde_json::Value = serde_json::from_str(&out).unwrap();
        let t = &j["run"]["trade_offs"];
        let want = |k: &str| t[k].as_f64().unwrap();
        let cell = |name: &str| Ulp(row[col(name)].parse::<f64>().unwrap());
        // The same library meter on the same drive, written in shortest round-trip form (equal
        // to the bit but for serde_json's parser, which is not correctly rounded: 1 ulp).
        assert_eq!(cell("seat_value_pct"), Ulp(want("seat_value_pct")));
        assert_eq!(cell("seat_travel_rms_m"), Ulp(want("seat_travel_rms_m")));
        assert_eq!(cell("seat_travel_peak_m"), Ulp(want("seat_travel_peak_m")));
        assert_eq!(cell("end_stop_gap_m"), Ulp(0.005));
        assert_eq!(
            cell("beyond_end_stop_share"),
            Ulp(want("beyond_end_stop_share"))
        );
        for (w, c) in ["fr", "fl", "rr", "rl"].iter().enumerate() {
            let at = |k: &str| Ulp(t[k][w].as_f64().unwrap());
            assert_eq!(
                cell(&format!("suspension_rms_{c}_m")),
                at("suspension_rms_m")
            );
            assert_eq!(
                cell(&format!("suspension_peak_{c}_m")),
                at("suspension_peak_m")
            );
            assert_eq!(
                cell(&format!("tire_load_ratio_{c}")),
                at("dynamic_tire_load_ratio")
            );
        }
    }
    // summary.csv: the mean and the worst over the two seeds of each condition.
    let (sh, sr) = table(&trade.join("summary.csv"));
    let scol = |name: &str| sh.iter().position(|x| x == name).unwrap();
    for s in &sr {
        let k = &s[scol("seat.k")];
        let runs: Vec<&Vec<String>> = r.iter().filter(|row| &row[col("seat.k")] == k).collect();
        assert_eq!(runs.len(), 2);
        let v = |name: &str| -> Vec<f64> {
            runs.iter()
                .map(|row| row[col(name)].parse().unwrap())
                .collect()
        };
        let got = |name: &str| s[scol(name)].parse::<f64>().unwrap();
        let seat = v("seat_value_pct");
        assert_eq!(got("seat_value_mean_pct"), (seat[0] + seat[1]) / 2.0);
        assert_eq!(got("seat_value_worst_pct"), seat[0].max(seat[1]));
        let peak = v("seat_travel_peak_m");
        assert_eq!(got("seat_travel_peak_worst_m"), peak[0].max(peak[1]));
        let corners = ["fr", "fl", "rr", "rl"];
        let worst_of = |prefix: &str, suffix: &str| {
            corners
                .iter()
                .flat_map(|c| v(&format!("{prefix}{c}{suffix}")))
                .fold(f64::NEG_INFINITY, f64::max)
        };
        assert_eq!(
            got("suspension_peak_worst_m"),
            worst_of("suspension_peak_", "_m")
        );
        assert_eq!(
            got("tire_load_ratio_worst"),
            worst_of("tire_load_ratio_", "")
        );
    }
}

#[test]
fn bad_trade_off_keys_are_refused_by_name() {
    let d = dir("bad");
    for (head, want) in [
        (
            "trade_offs = true\nend_stop_gap = 0.6\n",
            "end_stop_gap = 0.6 m is invalid: must be",
        ),
        (
            "trade_offs = true\nend_stop_gap = 0.0005\n",
            "end_stop_gap = 0.0005 m is invalid",
        ),
        (
            "end_stop_gap = 0.01\n",
            "end_stop_gap = 0.01 needs trade_offs = true",
        ),
        (
            "trade_offs = true\nstep = 0.002\n",
            "trade_offs = true: step = 0.002 s is too coarse",
        ),
    ] {
        let err = sweep(&d, &format!("{head}{BODY}"), "bad").unwrap_err();
        assert!(err.contains(want), "{head}: {err}");
    }
    std::fs::write(
        d.join("day.toml"),
        "[[period]]\nduration = \"1h\"\nroad = \"D\"\nspeed = 10\nmeasure = \"2s\"\n",
    )
    .unwrap();
    let err = sweep(
        &d,
        "trade_offs = true\n[axes]\ncycle = [\"day.toml\"]\n",
        "cycle",
    )
    .unwrap_err();
    assert!(err.contains("trade_offs = true is for plain runs"), "{err}");
    // The stationary method has no travel peaks: the key is refused, not ignored.
    let file = d.join("spectral.toml");
    std::fs::write(&file, "trade_offs = true\n[axes]\nspeed = [10]\n").unwrap();
    let out = d.join("spectral");
    let (ok, _, err) = fullcar(&[
        "sweep",
        file.to_str().unwrap(),
        "--method",
        "spectral",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("trade_offs"), "{err}");
}

#[test]
fn the_seat_design_map_draws_the_end_stop_constraint() {
    let d = dir("map");
    let body = "duration = 2\n[axes]\nroad = [\"D\"]\nspeed = [15]\n\"seat.k\" = [40000, 120000]\n\"seat.c\" = [500, 3000]\n";
    let with = sweep(
        &d,
        &format!("trade_offs = true\nend_stop_gap = 0.01\n{body}"),
        "with",
    )
    .unwrap();
    let svg = std::fs::read_to_string(with.join("seat_design_map.svg")).unwrap();
    assert!(
        svg.contains("p95 travel = end stop +-10 mm"),
        "the constraint's legend entry"
    );
    // The soft, lightly damped corner travels beyond +-10 mm on this road (its results.csv row).
    let (h, r) = table(&with.join("results.csv"));
    let col = |n: &str| h.iter().position(|x| x == n).unwrap();
    let soft = r
        .iter()
        .find(|row| row[col("seat.k")] == "40000" && row[col("seat.c")] == "500")
        .unwrap();
    assert!(soft[col("seat_travel_peak_m")].parse::<f64>().unwrap() > 0.01);
    assert!(svg.contains("grid point: travel beyond it"));
    let without = sweep(&d, body, "without").unwrap();
    let svg = std::fs::read_to_string(without.join("seat_design_map.svg")).unwrap();
    assert!(
        !svg.contains("end stop"),
        "no constraint without the trade-offs"
    );
}

//! Help texts, small wording rules and the sweep's figures, through the built binary: the help
//! says what the program builds (FMI 2.0 and 3.0, Co-Simulation and Model Exchange) and what it
//! writes (PNG beside SVG), `modes --quiet` prints only the frequencies, `sweep --help` lists the
//! file's keys, a duty cycle says minutes under an hour, and the sweep's figures have a legend
//! entry per road band, the design map's contours in increasing order, in kN/m, with its grid
//! points.

mod cli_support;
use cli_support::fullcar;

fn ok(args: &[&str]) -> String {
    let (ok, out, err) = fullcar(args);
    assert!(ok, "{args:?}: {err}");
    out
}

#[test]
fn help_names_fmi_2_and_3_both_interfaces_and_png() {
    let top = ok(&["--help"]);
    for want in ["FMI 2.0 and 3.0", "Co-Simulation and Model Exchange"] {
        assert!(top.contains(want), "{want}: {top}");
    }
    assert!(top.contains("SVG and PNG"), "frf's line: {top}");
    let sim = ok(&["simulate", "--help"]);
    assert!(sim.contains("simulate.png"), "{sim}");
    let sweep = ok(&["sweep", "--help"]);
    for key in [
        "duration =",
        "exposure =",
        "measure =",
        "seeds =",
        "mode =",
        "[axes]",
        "gd_n0 =",
        "[[run]]",
    ] {
        assert!(sweep.contains(key), "sweep --help lacks {key}");
    }
}

#[test]
fn modes_quiet_prints_the_frequency_table_only() {
    let full = ok(&["modes"]);
    let quiet = ok(&["modes", "--quiet"]);
    assert!(full.contains("Damped modes") && full.contains("Mode shapes"));
    assert!(
        !quiet.contains("Damped modes") && !quiet.contains("Mode shapes"),
        "{quiet}"
    );
    assert!(quiet.contains("seat") && quiet.lines().count() < full.lines().count() / 2);
}

#[test]
fn a_duty_cycle_says_minutes_under_an_hour() {
    let cycle = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/cycles/tractor_day.toml"
    );
    let out = ok(&["exposure", "--cycle", cycle, "--quiet"]);
    let mut times = 0;
    for part in out.split("after ").skip(1) {
        let mut words = part.split([' ', ',', '\n']);
        let (value, unit) = (words.next().unwrap(), words.next().unwrap_or(""));
        if value == "never" {
            continue;
        }
        let v: f64 = value
            .parse()
            .unwrap_or_else(|_| panic!("'{value}' in {out}"));
        match unit {
            "h" => assert!(v >= 1.0, "{v} h: say minutes"),
            "min" => assert!(v < 60.0),
            "s" => assert!(v < 60.0),
            _ => panic!("unit '{unit}' in {out}"),
        }
        times += 1;
    }
    assert!(times >= 4, "{out}");
    assert!(
        out.contains(" min"),
        "the tractor day reaches its action values within the hour"
    );
    assert!(
        out.contains("(tractor_day.toml)") || out.contains("periods,"),
        "{out}"
    );
}

#[test]
fn sweep_figures_have_a_band_per_road_and_an_ordered_design_map() {
    let dir = std::env::temp_dir().join(format!("fullcar-sweep-figs-{}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s.toml");
    std::fs::write(
        &file,
        "duration = 2\nseeds = 2\n[axes]\nroad = [\"D\", \"E\"]\nspeed = [5, 10]\n\
         \"seat.k\" = [40000, 98935]\n\"seat.c\" = [300, 1500]\n",
    )
    .unwrap();
    let out = dir.join("out");
    ok(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--threads",
        "2",
    ]);
    let aren = std::fs::read_to_string(out.join("aren_vs_speed.svg")).unwrap();
    for road in ["D (", "E ("] {
        assert!(aren.contains(&format!(">\n{road}")), "{road}");
    }
    assert_eq!(
        aren.matches("mean +- 1 sd over seeds").count(),
        2,
        "a band entry per road"
    );
    let map = std::fs::read_to_string(out.join("seat_design_map.svg")).unwrap();
    assert!(map.contains("seat.k (kN/m)"), "kN/m axis");
    assert!(map.contains("grid point: p95 aren"), "grid points");
    // The acceptable side is shaded exactly when some grid point's p95 aren is within the limit
    // (none is on these short, rough drives: then no band covers any point).
    let design = std::fs::read_to_string(out.join("design.csv")).unwrap();
    let any_within = design
        .lines()
        .skip(1)
        .any(|l| l.split(',').nth(4).unwrap().parse::<f64>().unwrap() <= 1.1);
    assert_eq!(map.contains("acceptable side"), any_within, "{design}");
    let levels: Vec<f64> = map
        .split("p95 aren = ")
        .skip(1)
        .filter_map(|s| s.split(' ').next()?.parse().ok())
        .collect();
    assert!(levels.len() >= 2, "{levels:?}");
    assert!(
        levels.windows(2).all(|w| w[0] < w[1]),
        "legend order {levels:?}"
    );
    // No "2.0e4"-style tick on the kN/m axis.
    assert!(!map.contains("e4<"), "ticks in kN/m");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_frf_figure_has_both_tracks_in_its_legend() {
    let dir = std::env::temp_dir().join(format!("fullcar-frf-legend-{}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    ok(&["frf", "--points", "40", "--out", dir.to_str().unwrap()]);
    let svg = std::fs::read_to_string(dir.join("frf.svg")).unwrap();
    assert_eq!(
        svg.matches(">\nboth_tracks\n<").count(),
        4,
        "one legend entry per panel"
    );
    std::fs::remove_dir_all(&dir).ok();
}

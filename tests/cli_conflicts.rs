//! Contradicting options are refused, each the way clap refuses `--cycle` with `--speed`: one
//! line naming both options, never one silently overriding the other.

mod cli_support;
use cli_support::fullcar;

const ROAD: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/survey.csv");
const SPEED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/drive.csv");

#[test]
fn a_road_file_or_speed_file_beside_what_it_replaces_is_refused() {
    for cmd in ["simulate", "exposure"] {
        for (extra, both) in [
            (
                vec!["--road-file", ROAD, "--road", "C"],
                ["--road-file", "--road "],
            ),
            (
                vec!["--road-file", ROAD, "--seed", "3"],
                ["--road-file", "--seed"],
            ),
            (
                vec!["--road-file", ROAD, "--set", "road.Gd_n0=1e-4"],
                ["--road-file", "road.Gd_n0"],
            ),
            (
                vec!["--speed-file", SPEED, "--speed", "12"],
                ["--speed-file", "--speed "],
            ),
        ] {
            let mut args = vec![cmd, "--duration", "2"];
            args.extend(&extra);
            let (ok, _, err) = fullcar(&args);
            assert!(!ok, "{args:?} accepted");
            assert!(err.contains("cannot be used with"), "{args:?}: {err}");
            for flag in both {
                assert!(err.contains(flag), "{args:?}: {err}");
            }
        }
    }
    // Each file alone, or with options it does not replace, is fine.
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--road-file",
        ROAD,
        "--speed",
        "5",
        "--duration",
        "2",
    ]);
    assert!(ok, "{err}");
}

//! Ctrl-C (SIGINT) through the built binary: exit 130, a one-line message, no verdict, no
//! complete-looking simulate.csv, and a sweep that the same command resumes to the same table.

mod cli_support;
use cli_support::fullcar;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Upper limit for any phase; a process still running then is killed and the test fails.
const LIMIT: Duration = Duration::from_secs(60);

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fullcar-interrupt-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run fullcar")
}

/// Polls until `ready()` holds, failing if the process ends first or the limit passes.
fn wait_until(child: &mut Child, what: &str, ready: impl Fn() -> bool) {
    let start = Instant::now();
    while !ready() {
        if let Some(status) = child.try_wait().unwrap() {
            panic!("fullcar ended ({status}) before {what}");
        }
        if start.elapsed() > LIMIT {
            child.kill().ok();
            panic!("no {what} within {LIMIT:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Sends SIGINT (as Ctrl-C does) and collects the output; SIGKILL and fail after the limit.
fn interrupt(mut child: Child) -> Output {
    assert!(
        child.try_wait().unwrap().is_none(),
        "fullcar finished before the interrupt"
    );
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("run kill");
    assert!(sent.success());
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > LIMIT {
            child.kill().ok();
            panic!("fullcar still running {LIMIT:?} after SIGINT");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn an_interrupted_exposure_exits_130_with_one_line_and_no_verdict() {
    // A day's drive: over a minute of work, so it is running when the signal comes.
    let mut child = spawn(&["exposure", "--duration", "24h", "--seeds", "1"]);
    let start = Instant::now();
    wait_until(&mut child, "one second of running", || {
        start.elapsed() > Duration::from_secs(1)
    });
    let out = interrupt(child);
    let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    assert!(stderr.contains("interrupted (Ctrl-C)"), "{stderr:?}");
    for verdict in ["action", "below", "aren"] {
        assert!(!stdout.contains(verdict), "{stdout:?}");
    }
}

#[test]
fn an_interrupted_simulate_leaves_no_simulate_csv() {
    let d = dir("simulate");
    let out_dir = d.join("out");
    let csv = out_dir.join("simulate.csv");
    // Two simulated hours of three methods: well over a minute of work.
    let mut child = spawn(&[
        "simulate",
        "--duration",
        "2h",
        "--output-interval",
        "1",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    // The file exists once the run is under way.
    wait_until(&mut child, "simulate.csv", || csv.exists());
    let out = interrupt(child);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    assert!(stderr.contains("interrupted (Ctrl-C)"), "{stderr:?}");
    // The partial file is removed, not left looking whole.
    assert!(
        !csv.exists(),
        "partial simulate.csv left in {}",
        out_dir.display()
    );
    assert!(
        !text(&out.stdout).contains("wrote"),
        "{}",
        text(&out.stdout)
    );
}

fn sweep_args<'a>(file: &'a Path, out: &'a Path, threads: &'a str) -> Vec<&'a str> {
    vec![
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
    ]
}

#[test]
fn an_interrupted_sweep_says_how_far_it_got_and_resumes_to_the_same_table() {
    let d = dir("sweep");
    let file = d.join("s.toml");
    // Twelve runs of 300 s: several seconds on one thread.
    std::fs::write(&file, "duration = 300\nseeds = 12\n[axes]\nspeed = [10]\n").unwrap();
    let fresh = d.join("fresh");
    let (ok, _, err) = fullcar(&sweep_args(&file, &fresh, "2"));
    assert!(ok, "{err}");

    let out = d.join("interrupted");
    let results = out.join("results.csv");
    let mut child = spawn(&sweep_args(&file, &out, "1"));
    // Header and two rows: the sweep is mid-way.
    wait_until(&mut child, "two result rows", || {
        std::fs::read_to_string(&results).is_ok_and(|t| t.lines().count() >= 3)
    });
    let stopped = interrupt(child);
    let stderr = text(&stopped.stderr);
    assert_eq!(stopped.status.code(), Some(130), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    let kept = std::fs::read_to_string(&results).unwrap().lines().count() - 1;
    assert!((2..12).contains(&kept), "{kept} rows after the interrupt");
    assert!(
        stderr.contains(&format!("{kept} of 12 runs are in {}", results.display())),
        "{stderr:?}"
    );
    assert!(stderr.contains("the same command resumes"), "{stderr:?}");
    // No summary or plot from an unfinished sweep.
    assert!(!out.join("summary.csv").exists());

    // The same command again finishes, resumes the rows it has, and gives the fresh table.
    let (ok, stdout, err) = fullcar(&sweep_args(&file, &out, "1"));
    assert!(ok, "{err}");
    assert!(
        stdout.contains(&format!("12 runs ({kept} from an earlier run of it)")),
        "{stdout}"
    );
    assert_eq!(
        std::fs::read(&results).unwrap(),
        std::fs::read(fresh.join("results.csv")).unwrap()
    );
}

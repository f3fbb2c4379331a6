"""The fmpy examples in examples/python, each run as a user runs it (a subprocess, short
duration) and its output file checked."""

import csv
import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "python"
FMUS = ROOT / "target" / "fmu"


def run(script, tmp_path, duration, quiet=False):
    for fmu in ("FullCar.fmu", "Seat.fmu"):
        if not (FMUS / fmu).exists():
            pytest.fail(f"{FMUS / fmu} missing: run `cargo build --release && cargo run --release -- fmu`")
    p = subprocess.run([sys.executable, str(EXAMPLES / script), "--duration", str(duration),
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, f"{script} failed:\n{p.stdout}\n{p.stderr}"
    if quiet:  # a lawful run gives no warning (fmpy's "missing input" ones included)
        text = (p.stdout + p.stderr).lower()
        assert "warning" not in text and "missing" not in text, p.stdout + p.stderr
    return p.stdout


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def test_run_defaults_writes_the_seat_and_body_signals(tmp_path):
    out = run("run_defaults.py", tmp_path, 2)
    t = table(tmp_path / "run_defaults.csv")
    assert len(t["time"]) == 201 and t["time"][-1] == pytest.approx(2.0)
    assert np.all(np.isfinite(t["seat.a"])) and np.std(t["seat.a"]) > 0.1
    assert t["comfort.aw"][-1] > 0.5  # class E at 10 m/s is rough (aw = 4.8 m/s2 over 600 s)
    assert f"aw = {t['comfort.aw'][-1]:.3f}" in out


def test_own_road_reaches_both_axles_with_the_wheelbase_delay(tmp_path):
    out = run("own_road.py", tmp_path, 2, quiet=True)
    assert f"wrote {tmp_path / 'own_road.csv'}\nwrote {tmp_path / 'own_road.png'}\n" in out
    assert (tmp_path / "own_road.png").stat().st_size > 10000  # matplotlib is in the venv
    t = table(tmp_path / "own_road.csv")
    fr, rr = t["wheel_fr.road_z"], t["wheel_rr.road_z"]
    assert fr.max() == pytest.approx(0.05, abs=1e-4)  # the 5 cm bump, as the input table has it
    # Bump top at 11 m: front at t = 1.1 s, rear (1.55 + 1.98 m behind, 10 m/s) 0.353 s later.
    assert t["time"][np.argmax(fr)] == pytest.approx(1.1, abs=2e-3)
    assert t["time"][np.argmax(rr)] - t["time"][np.argmax(fr)] == pytest.approx(0.353, abs=2e-3)
    assert np.max(np.abs(t["seat.a"])) > 0.5
    assert np.max(np.abs(t["body.roll"])) > 1e-3  # one track only: the body rolls


def test_parameter_sweep_changes_the_comfort_with_the_seat_stiffness(tmp_path):
    run("parameter_sweep.py", tmp_path, 3)
    t = table(tmp_path / "parameter_sweep.csv")
    assert len(t["seat.k"]) == 5 and np.all(np.diff(t["seat.k"]) > 0)
    aw = t["comfort.aw"]
    assert np.all(aw > 0) and aw.max() > 1.2 * aw.min()


def test_seat_master_matches_the_monolithic_car(tmp_path):
    run("seat_master.py", tmp_path, 1)
    t = table(tmp_path / "seat_master.csv")
    c, m = t["seat.a coupled"], t["seat.a monolithic"]
    assert len(c) == 1000 and np.std(m) > 0.1
    # Jacobi with a first-order hold of the seat force at H = 1 ms: 0.020 % over 2 s at
    # 20 m/s in fmu/README-cosim.md; well under 1 % here.
    assert np.sqrt(np.mean((c - m) ** 2)) < 0.01 * np.sqrt(np.mean(m ** 2))


@pytest.mark.parametrize("script", ["run_defaults.py", "own_road.py"])
def test_without_out_an_example_writes_nothing_and_says_so(tmp_path, script):
    """The `fullcar` commands' rule: files only with --out, each one named. Run from an empty
    folder without --out, an example leaves it empty and says that it wrote nothing."""
    p = subprocess.run([sys.executable, str(EXAMPLES / script), "--duration", "0.5"],
                       capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "no --out: the results are printed, no file is written" in p.stdout, p.stdout
    assert "wrote" not in p.stdout, p.stdout
    assert list(tmp_path.iterdir()) == []

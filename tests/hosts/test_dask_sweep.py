"""The Dask runner (python/, fullcar-dask) on a real cluster: a `dask scheduler` and two
`dask worker` processes on 127.0.0.1 started here, the same sweep file as `fullcar sweep`, and
the same table. One worker is killed during the sweep; its task is retried on the other and the
table is still complete, with no row lost or repeated."""

import os
import pathlib
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "fullcar"
FMU = ROOT / "target" / "fmu" / "FullCar.fmu"
sys.path.insert(0, str(ROOT / "python"))

from fullcar_dask import run_sweep  # noqa: E402

# 36 runs of 60 s: road class x speed x seat stiffness x three seeds.
SWEEP = """
duration = 60
seeds = 3
[axes]
road = ["C", "E"]
speed = [6, 12]
"seat.k" = [60000, 80000, 98935]
"""


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = os.pathsep.join(p for p in [str(ROOT / "python"),
                                                   e.get("PYTHONPATH", "")] if p)
    return e


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def table(path):
    lines = path.read_text().splitlines()
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


def assert_same_table(a, b):
    """Equal to 1e-12 relative, number by number; text columns equal."""
    (ha, ra), (hb, rb) = table(a), table(b)
    assert ha == hb
    assert len(ra) == len(rb)
    for x, y in zip(ra, rb):
        for name, u, v in zip(ha, x, y):
            try:
                fu, fv = float(u), float(v)
            except ValueError:
                assert u == v, (name, x[0])
                continue
            assert fu == pytest.approx(fv, rel=1e-12, abs=0.0), (name, x[0], u, v)


def rust_sweep(file, out):
    r = subprocess.run([str(BIN), "sweep", str(file), "--out", str(out), "-q"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return out / "results.csv"


def local_dask(file, out):
    """fullcar-dask on a LocalCluster of one worker."""
    return subprocess.run([sys.executable, "-m", "fullcar_dask", str(file), "--out", str(out),
                           "--fmu", str(FMU), "--workers", "1"],
                          env=env(), capture_output=True, text=True, timeout=600)


@pytest.fixture
def cluster():
    port = free_port()
    addr = f"tcp://127.0.0.1:{port}"
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler",
                               "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    workers = []
    for name in ("w1", "w2"):
        w = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", addr,
                              "--nthreads", "1", "--no-nanny", "--host", "127.0.0.1",
                              "--no-dashboard", "--name", name],
                             env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        workers.append(w)
    procs += workers
    from dask.distributed import Client
    try:
        with Client(addr, timeout=60) as c:
            c.wait_for_workers(2, timeout=60)
        yield addr, workers
    finally:
        for p in procs:
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_a_cluster_gives_the_cli_table_and_survives_a_killed_worker(cluster, tmp_path):
    addr, workers = cluster
    assert BIN.exists() and FMU.exists(), "build first: cargo build --release && fullcar fmu"
    file = tmp_path / "sweep.toml"
    file.write_text(SWEEP)
    cli = rust_sweep(file, tmp_path / "cli")
    out = tmp_path / "dask"
    results = out / "results.csv"
    errors = []

    def run():
        try:
            run_sweep(file, out, FMU, scheduler=addr)
        except Exception as e:  # reported by the test below
            errors.append(e)

    t = threading.Thread(target=run)
    t.start()
    start = time.monotonic()
    rows_at_kill = None
    while t.is_alive() and time.monotonic() - start < 300:
        rows = len(results.read_text().splitlines()) - 1 if results.exists() else 0
        if rows >= 3:
            workers[0].send_signal(signal.SIGKILL)
            rows_at_kill = rows
            break
        time.sleep(0.01)
    t.join(timeout=600)
    assert not errors, errors
    assert rows_at_kill is not None and rows_at_kill < 36, rows_at_kill
    assert workers[0].wait(timeout=10) == -signal.SIGKILL
    _, rows = table(results)
    assert [int(r[0]) for r in rows] == list(range(36))
    assert_same_table(results, cli)
    # Same numbers computed the same way: the tables are the same text.
    assert results.read_text() == cli.read_text()


def test_the_local_cluster_runs_cycles_and_gd_runs_like_the_cli(tmp_path):
    """No scheduler given: a LocalCluster. A list of runs with a duty cycle (periods' seeds by the
    documented rule) and a Gd(n0) road with a parameter."""
    cycle = ROOT / "examples" / "cycles" / "tractor_day.toml"
    file = tmp_path / "list.toml"
    file.write_text(f"""
mode = "list"
measure = 4
duration = 5
seeds = [1, 2]
[[run]]
cycle = "{cycle}"
"seat.c" = 900
[[run]]
gd_n0 = 2.5e-4
speed = 9
"seat.m" = 70.5
""")
    cli = rust_sweep(file, tmp_path / "cli")
    # An earlier, killed run left two rows and a torn third: it resumes from the two.
    lines = cli.read_text().splitlines(keepends=True)
    (tmp_path / "dask").mkdir()
    (tmp_path / "dask" / "results.csv").write_text("".join(lines[:3]) + lines[3][:20])
    r = local_dask(file, tmp_path / "dask")
    assert r.returncode == 0, r.stderr
    assert "4 runs (2 from an earlier run of it)" in r.stdout, r.stdout
    assert_same_table(tmp_path / "dask" / "results.csv", cli)
    assert (tmp_path / "dask" / "results.csv").read_text() == cli.read_text()
    _, rows = table(cli)
    assert len(rows) == 4 and rows[0][1] == str(cycle) and rows[2][3] == "0.00025"


def test_three_axis_columns_from_the_fmu_are_the_cli_s_byte_for_byte(tmp_path):
    """three_axis = true: the FMU runs with seat.axes = 1, its comfort_x/comfort_y outputs go
    through `--combine`, and the table (the z-only columns, then per-axis aw and A(8), the
    Directive's highest axis and NHO-09's resultant) is `fullcar sweep`'s, byte for byte."""
    cycle = ROOT / "examples" / "cycles" / "tractor_day.toml"
    file = tmp_path / "axes.toml"
    file.write_text(f"""
mode = "list"
measure = 4
duration = 5
seeds = [1, 2]
three_axis = true
[[run]]
cycle = "{cycle}"
"seat.h" = 1.5
[[run]]
road = "D"
speed = 12
""")
    cli = rust_sweep(file, tmp_path / "cli")
    r = local_dask(file, tmp_path / "dask")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "dask" / "results.csv").read_text() == cli.read_text()
    header, rows = table(cli)
    assert header[-10:] == ["awx_m_s2", "awy_m_s2", "awz_m_s2", "a8_x_m_s2", "a8_y_m_s2",
                            "a8_z_m_s2", "eu_a8_axes_m_s2", "eu_a8_axis", "aren_resultant_m_s2",
                            "vdvr_resultant_m_s1_75"]
    col = {h: k for k, h in enumerate(header)}
    for row in rows:
        # z is the z-only day's; the Directive takes the highest axis, NHO-09 the resultant.
        assert row[col["awz_m_s2"]] == row[col["aw_m_s2"]]
        assert row[col["a8_z_m_s2"]] == row[col["a8_m_s2"]]
        a8 = {a: float(row[col[f"a8_{a}_m_s2"]]) for a in "xyz"}
        top = max(a8, key=a8.get)
        assert row[col["eu_a8_axis"]] == top and float(row[col["eu_a8_axes_m_s2"]]) == a8[top]
        assert float(row[col["aren_resultant_m_s2"]]) > float(row[col["aren_m_s2"]])


def test_the_python_side_refuses_what_the_cli_refuses(tmp_path):
    from fullcar_dask.plan import Plan, SweepError

    for text in ['[axes]\nspeed = []\n', 'mode = "grid"\n', 'seeds = 0\n',
                 '[axes]\nroad = ["E"]\ngd_n0 = [1e-4]\n', 'durat1on = 3\n']:
        f = tmp_path / "bad.toml"
        f.write_text(text)
        with pytest.raises(SweepError):
            Plan(f)
        r = subprocess.run([str(BIN), "sweep", str(f), "--out", str(tmp_path / "o")],
                           capture_output=True, text=True)
        assert r.returncode != 0, text


def test_resume_refuses_a_results_file_larger_than_a_sweep_writes(tmp_path):
    """An --out whose results.csv is over 1 GiB (sparse here) or a folder is refused by name
    before a byte is read, as `fullcar sweep` refuses it."""
    from fullcar_dask.cluster import MAX_RESULTS_BYTES, resume
    from fullcar_dask.plan import Plan, SweepError

    file = tmp_path / "s.toml"
    file.write_text("duration = 1\n")
    plan = Plan(file)
    big = tmp_path / "results.csv"
    with open(big, "wb") as f:
        f.truncate(MAX_RESULTS_BYTES + 1)
    with pytest.raises(SweepError, match=r"results.csv: 1073741825 bytes, more than .*at most "
                                         r"1073741824 bytes"):
        resume(big, plan, plan.header())
    folder = tmp_path / "dir.csv"
    folder.mkdir()
    with pytest.raises(SweepError, match="not a file"):
        resume(folder, plan, plan.header())


def test_the_runner_s_errors_are_one_line_like_the_cli_s(tmp_path):
    """A file that is not an FMU, or no file at all: one `error:` line and exit 1, no traceback."""
    file = tmp_path / "s.toml"
    file.write_text("duration = 1\n")
    not_fmu = tmp_path / "not.fmu"
    not_fmu.write_text("hello")
    for fmu, want in [(not_fmu, "not an FMU"), (tmp_path / "missing.fmu", "not a file")]:
        r = subprocess.run([sys.executable, "-m", "fullcar_dask", str(file), "--out",
                            str(tmp_path / "o"), "--fmu", str(fmu), "--workers", "1"],
                           env=env(), capture_output=True, text=True, timeout=120)
        assert r.returncode == 1, r.stderr
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: --fmu ") and want in lines[0], \
            r.stderr
        assert "Traceback" not in r.stderr


def test_the_plan_and_the_combination_come_from_fullcar(tmp_path, monkeypatch):
    """`Plan` is `fullcar sweep --plan` (header and inputs of results.csv, the drives' FMU start
    values) and `Plan.rows` is `fullcar sweep --combine`: the FMU metrics of the CLI's own
    single-drive runs give back its rows byte for byte, and a cycle run's drives are its periods."""
    from fullcar_dask.plan import Plan

    monkeypatch.setenv("FULLCAR_BIN", str(BIN))
    cycle = ROOT / "examples" / "cycles" / "tractor_day.toml"
    file = tmp_path / "s.toml"
    file.write_text('duration = 2\nseeds = 2\n[axes]\nspeed = [6, 12]\n"seat.c" = [900, 1400]\n')
    cli = rust_sweep(file, tmp_path / "cli")
    header, rows = table(cli)
    plan = Plan(file)
    assert plan.header() == header and len(plan.runs) == len(rows) == 8
    n = len(header) - 8
    results = []
    for i, row in enumerate(rows):
        assert plan.inputs(i) == row[:n]
        starts = dict(plan.task(i)["drives"][0]["starts"])
        assert starts["speed"] == row[4] and starts["seat.c"] == row[6] and starts["solver"] == "3"
        aw, mtvv, vdv, crest = (float(x) for x in row[n:n + 4])
        results.append((i, [{"aw": aw, "mtvv": mtvv, "vdv": vdv, "crest_factor": crest,
                             "lift_off_count": int(row[-1])}]))
    lines = cli.read_text().splitlines()[1:]
    assert plan.rows(results) == dict(enumerate(lines))

    cyc = tmp_path / "c.toml"
    cyc.write_text(f'mode = "list"\nmeasure = 3\n[[run]]\ncycle = "{cycle}"\n')
    drives = Plan(cyc).task(0)["drives"]
    assert len(drives) >= 2 and all(d["measure_s"] == 3 for d in drives)


def test_the_runner_prints_its_result_alone_on_stdout(tmp_path):
    """Runs whose FMU warns (tire lift-off on a class H road) on a LocalCluster of two workers:
    stdout is the one result line (the FMU's log goes to stderr), and the shutdown prints no
    CommClosedError traceback."""
    file = tmp_path / "rough.toml"
    file.write_text('duration = 3\nseeds = 2\n[axes]\nroad = ["H"]\nspeed = [20]\n')
    r = subprocess.run([sys.executable, "-m", "fullcar_dask", str(file), "--out",
                        str(tmp_path / "o"), "--fmu", str(FMU), "--workers", "2"],
                       env=env(), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == [f"sweep {file}: 2 runs (0 from an earlier run of it) -> "
                                     f"{tmp_path / 'o'}/results.csv"], r.stdout
    assert "lift-off" in r.stderr, r.stderr  # the FMU's warning, on stderr
    assert "Traceback" not in r.stderr and "CommClosedError" not in r.stderr, r.stderr
    _, rows = table(tmp_path / "o" / "results.csv")
    assert all(int(row[-1]) > 0 for row in rows)  # lift_off_count: the runs did lift off

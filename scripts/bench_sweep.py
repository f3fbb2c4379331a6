#!/usr/bin/env python3
"""Sweep throughput, measured in one run and printed as ratios: runs per second for 1 h drives at
1 kHz (h = 1 ms) with `fullcar sweep` on 1 and 2 threads and with the Dask runner (python/) on a
LocalCluster of 1 and 2 workers; Dask's overhead per task as a fraction of the run time (target
<= 5 % for 1 h drives) and the scaling from 1 to 2 workers; and what 10,000 such runs would cost
on 64 cores at the measured rates.

    .venv/bin/python scripts/bench_sweep.py [--runs 8] [--duration 3600]

Needs target/release/fullcar and target/fmu/FullCar.fmu (cargo build --release && fullcar fmu)."""

import argparse
import os
import pathlib
import platform
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
BIN = ROOT / "target" / "release" / "fullcar"
FMU = ROOT / "target" / "fmu" / "FullCar.fmu"


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def cli(file, out, threads):
    shutil.rmtree(out, ignore_errors=True)  # a fresh table: an existing one would be resumed
    t = time.perf_counter()
    subprocess.run([str(BIN), "sweep", str(file), "--out", str(out), "--threads", str(threads),
                    "-q"], check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


def dask(file, out, workers):
    """Wall time of the sweep on a LocalCluster of `workers` (started before the clock) and the
    tasks' compute time as the scheduler recorded it (Dask's task stream)."""
    from dask.distributed import Client, LocalCluster, as_completed, get_task_stream

    from fullcar_dask import plan as plan_mod
    from fullcar_dask import worker

    plan = plan_mod.Plan(file)
    fmu_bytes = FMU.read_bytes()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as c, Client(c) as client:
        [fut] = client.scatter([fmu_bytes], broadcast=True, hash=False)
        # Unpack the FMU on every worker outside the clock (once per worker process).
        client.run(lambda: None)
        warm = [client.submit(worker.run_task, fut, dict(plan.task(0), run=-1 - k), pure=False)
                for k in range(workers)]
        client.gather(warm)
        with get_task_stream(client) as ts:
            t = time.perf_counter()
            futures = [client.submit(worker.run_task, fut, plan.task(i), pure=False)
                       for i in range(len(plan.runs))]
            rows = plan.rows([f.result() for f in as_completed(futures)])
            wall = time.perf_counter() - t
        compute = sum(s["stop"] - s["start"] for d in ts.data for s in d["startstops"]
                      if s["action"] == "compute")
    text = ",".join(plan.header()) + "\n" + "".join(rows[i] + "\n" for i in sorted(rows))
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.csv").write_text(text)
    return wall, compute


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=8)
    p.add_argument("--duration", type=float, default=3600.0)
    p.add_argument("--repeat", type=int, default=2)
    a = p.parse_args()
    for f in (BIN, FMU):
        if not f.exists():
            sys.exit(f"{f} missing: cargo build --release && cargo run --release -- fmu")
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    file = tmp / "sweep.toml"
    file.write_text(f"duration = {a.duration}\nseeds = {a.runs}\n[axes]\nroad = [\"E\"]\n"
                    "speed = [10]\n")
    load = os.getloadavg()[0]
    print(f"machine: {os.cpu_count()} cores, {cpu_model()}, load average {load:.1f} at the start")
    print(f"{a.runs} runs of {a.duration:g} s at h = 1 ms ({a.duration / 1e-3:.3g} steps each)")
    # Repeated and interleaved; the minimum of each is the least disturbed by other load.
    t1 = t2 = d1 = d2 = float("inf")
    c1 = c2 = float("inf")
    for _ in range(a.repeat):
        t1 = min(t1, cli(file, tmp / "cli1", 1))
        t2 = min(t2, cli(file, tmp / "cli2", 2))
        w, c = dask(file, tmp / "dask1", 1)
        if w < d1:
            d1, c1 = w, c
        w, c = dask(file, tmp / "dask2", 2)
        if w < d2:
            d2, c2 = w, c
    same = all((tmp / d / "results.csv").read_text() == (tmp / "cli1" / "results.csv").read_text()
               for d in ("cli2", "dask1", "dask2"))
    for name, t in [("cli 1 thread", t1), ("cli 2 threads", t2), ("dask 1 worker", d1),
                    ("dask 2 workers", d2)]:
        print(f"  {name:<15} {a.runs / t:8.3f} runs/s  ({t / a.runs:.3f} s wall per run)")
    print(f"Dask overhead per task (1 worker: wall / task compute time - 1): "
          f"{100 * (d1 / c1 - 1):.1f} % (2 workers: {100 * (2 * d2 / c2 - 1):.1f} %; target <= 5 %)")
    print(f"FMU through fmpy against the CLI, per run: {c1 / t1:.2f}x "
          f"({c1 / a.runs:.3f} s against {t1 / a.runs:.3f} s)")
    print(f"scaling 1 -> 2 threads (CLI): {t1 / t2:.2f}x;  1 -> 2 workers (Dask): {d1 / d2:.2f}x")
    print(f"tables identical across the four: {same}")
    cost = 10_000 * (d1 / a.runs) / 64
    print(f"10,000 such runs on 64 cores at the Dask per-run time: {cost:.0f} s = "
          f"{cost / 60:.1f} min (perfect scaling; see README)")


if __name__ == "__main__":
    main()

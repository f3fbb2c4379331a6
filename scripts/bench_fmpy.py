#!/usr/bin/env python3
"""A 1 h drive through fmpy: FullCar.fmu, communication step H = 10 ms, internal
step h = 1 ms, default road (ISO 8608 class E at 10 m/s), outputs recorded every step.

Usage: .venv/bin/python scripts/bench_fmpy.py [--duration 3600] [--fmu target/fmu/FullCar.fmu]
Prints wall time, real-time factor and cost per fmi2DoStep."""

import argparse
import time

from fmpy import simulate_fmu

p = argparse.ArgumentParser()
p.add_argument("--fmu", default="target/fmu/FullCar.fmu")
p.add_argument("--duration", type=float, default=3600.0)
p.add_argument("--step", type=float, default=0.01)
a = p.parse_args()

t0 = time.perf_counter()
r = simulate_fmu(a.fmu, stop_time=a.duration, output_interval=a.step,
                 start_values={"solver.step": 0.001}, output=["seat.a", "comfort.aw", "comfort.aren"])
wall = time.perf_counter() - t0
n = int(round(a.duration / a.step))
print(f"fmpy drive of {a.duration:.0f} s, H = {a.step * 1e3:.0f} ms, h = 1 ms: {wall:.2f} s wall, "
      f"real-time factor {a.duration / wall:.0f}, {wall / n * 1e6:.1f} us per communication step "
      f"(fmpy overhead included); comfort.aw = {r['comfort.aw'][-1]:.4f} m/s2, aren = {r['comfort.aren'][-1]:.4f} m/s2")

#!/usr/bin/env python3
"""Times `fullcar simulate` against scipy.signal.lsim on the same 16-state system and road.

Issue 3, points 12-13: one run on one machine times

  * `fullcar simulate --solver state-space --duration D --output-interval D --json`
    (1 h at 1 kHz by default: the whole process, road synthesis and set-up included), and
  * scipy.signal.lsim on x' = A x + B zr with A, B, x0 and the road heights under the four
    wheels at every grid point exported by `fullcar export-system` (same class E road, seed 1,
    10 m/s, h = 1 ms), with the default first-order-hold input (interp=True), which is exactly
    the crate's discretisation,

checks that the seat displacements agree sample by sample, and prints the ratio.

Usage: python scripts/compare_lsim.py [--duration 3600] [--repeat 3] [--bin target/release/fullcar]
(needs numpy and scipy; build first with `cargo build --release`).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy import signal

# Agreement required between the two seat displacement histories (max |difference| relative to
# the r.m.s.): both are the exact FOH solution, so they differ by round-off and the matrix
# exponential's accuracy only.
REL_TOL = 1e-6


def run_fullcar(binary, duration, step):
    cmd = [binary, "simulate", "--solver", "state-space", "--duration", str(duration),
           "--step", str(step), "--output-interval", str(duration), "--json"]
    t0 = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    wall = time.perf_counter() - t0
    return wall, json.loads(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=3600.0, help="simulated time (s)")
    ap.add_argument("--step", type=float, default=1e-3, help="time step (s)")
    ap.add_argument("--repeat", type=int, default=3, help="fullcar runs (best is kept)")
    ap.add_argument("--bin", default=os.path.join("target", "release", "fullcar"))
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([args.bin, "export-system", "--duration", str(args.duration),
                        "--step", str(args.step), "--out", tmp],
                       check=True, capture_output=True)
        with open(os.path.join(tmp, "system.json")) as f:
            sysd = json.load(f)
        steps = sysd["steps"]
        road = np.fromfile(os.path.join(tmp, "road.f64"), dtype="<f8").reshape(steps + 1, 4)
        seat_crate = np.fromfile(os.path.join(tmp, "seat_z.f64"), dtype="<f8")

    a = np.array(sysd["a"])
    b = np.array(sysd["b"])
    x0 = np.array(sysd["x0"])
    c = np.zeros((1, 16))
    c[0, 0] = 1.0  # seat displacement q1 = x1
    d = np.zeros((1, 4))
    t = np.arange(steps + 1) * sysd["step_s"]

    runs = [run_fullcar(args.bin, args.duration, args.step) for _ in range(max(1, args.repeat))]
    wall, report = min(runs, key=lambda r: r[0])
    loop = min(r[1]["elapsed_s"] for r in runs)
    assert report["steps"] == steps, (report["steps"], steps)

    t0 = time.perf_counter()
    _, y, _ = signal.lsim((a, b, c, d), road, t, X0=x0, interp=True)
    t_lsim = time.perf_counter() - t0

    rms = np.sqrt(np.mean(seat_crate ** 2))
    max_dev = np.max(np.abs(y - seat_crate)) / rms
    rms_dev = abs(np.sqrt(np.mean(y ** 2)) - rms) / rms
    print(f"system: 16 states, 4 road inputs, {steps} steps of {sysd['step_s']} s "
          f"(class {sysd['road']}, {sysd['speed_m_s']} m/s, seed {sysd['seed']})")
    print(f"fullcar simulate (whole process, best of {len(runs)}): {wall:.3f} s "
          f"({1e9 * wall / steps:.1f} ns/step); integration loop alone {loop:.3f} s "
          f"({1e9 * loop / steps:.1f} ns/step)")
    print(f"scipy.signal.lsim: {t_lsim:.3f} s ({1e9 * t_lsim / steps:.1f} ns/step)")
    print(f"seat displacement: max |lsim - fullcar| / rms = {max_dev:.2e}, "
          f"rms relative difference = {rms_dev:.2e} (tolerance {REL_TOL:g})")
    print(f"ratio lsim/fullcar loop = {t_lsim / loop:.1f}x")
    print(f"ratio lsim/fullcar = {t_lsim / wall:.1f}x")
    if not (max_dev <= REL_TOL and rms_dev <= REL_TOL):
        print("FAIL: the two solutions disagree", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

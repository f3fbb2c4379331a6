#!/usr/bin/env python3
"""Times `fullcar simulate` against scipy.signal.lsim on the same 16-state system and road.

One run on one machine times

  * the user's command `fullcar simulate --solver state-space --duration D --step H` as a whole
    process (1 h at 1 kHz by default: start-up, road synthesis, set-up, the loop and the report
    of the four r.m.s. values over every step), wall time (time.perf_counter) and CPU time
    (user + system of the child, os.wait4), and
  * scipy.signal.lsim on x' = A x + B zr with A, B, x0 and the road heights under the four
    wheels at every grid point exported by `fullcar export-system` (same class E road, seed 1,
    10 m/s, h = 1 ms), with the default first-order-hold input (interp=True), which is exactly
    the crate's discretisation,

checks that the seat displacements agree sample by sample and that the r.m.s. the command
reports is lsim's, and prints medians over the repeats (and the best) with the ratio. Targets:
<= 100 ns/step for the whole command and >= 30x lsim (both on the medians).

Usage: python scripts/compare_lsim.py [--duration 3600] [--repeat 7] [--lsim-repeat 3]
       [--bin target/release/fullcar] [--check] [--summary FILE]
(needs numpy and scipy; build first with `cargo build --release`; --check exits 1 when a target
is missed, otherwise only a disagreement of the solutions fails; --summary writes the medians as
JSON for scripts/bench_loop.py).
"""

import argparse
import json
import os
import statistics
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


TARGET_NS_PER_STEP = 100.0
TARGET_RATIO = 30.0


def report_of(binary, duration, step):
    """The command's --json report (the same run as the timed one, with a JSON report)."""
    cmd = [binary, "simulate", "--solver", "state-space", "--duration", str(duration),
           "--step", str(step), "--json"]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def cpu_of(cmd):
    """Wall and CPU (user + system) seconds of one child process."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    if status != 0:
        raise SystemExit(f"{' '.join(cmd)} failed: {p.stderr.read().decode()}")
    return wall, ru.ru_utime + ru.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=3600.0, help="simulated time (s)")
    ap.add_argument("--step", type=float, default=1e-3, help="time step (s)")
    ap.add_argument("--repeat", type=int, default=7, help="fullcar runs (median and best shown)")
    ap.add_argument("--lsim-repeat", type=int, default=3, help="lsim runs")
    ap.add_argument("--check", action="store_true", help="exit 1 when a target is missed")
    ap.add_argument("--bin", default=os.path.join("target", "release", "fullcar"))
    ap.add_argument("--summary", help="write the medians (ns/step) as JSON to this file")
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

    cmd = [args.bin, "simulate", "--solver", "state-space", "--duration", str(args.duration),
           "--step", str(args.step)]
    times = [cpu_of(cmd) for _ in range(max(1, args.repeat))]
    walls = [w for w, _ in times]
    cpus = [c for _, c in times]
    report = report_of(args.bin, args.duration, args.step)
    assert report["steps"] == steps, (report["steps"], steps)

    lsims, lsim_cpus = [], []
    for _ in range(max(1, args.lsim_repeat)):
        t0, c0 = time.perf_counter(), time.process_time()
        _, y, _ = signal.lsim((a, b, c, d), road, t, X0=x0, interp=True)
        lsims.append(time.perf_counter() - t0)
        lsim_cpus.append(time.process_time() - c0)

    rms = np.sqrt(np.mean(seat_crate ** 2))
    max_dev = np.max(np.abs(y - seat_crate)) / rms
    # The command's r.m.s. covers the steps t_1 .. t_n (not the initial equilibrium).
    rms_lsim = np.sqrt(np.mean(y[1:] ** 2))
    rms_dev = abs(report["methods"][0]["rms"]["seat_z_m"] - rms_lsim) / rms_lsim
    med = statistics.median
    ns = lambda s: 1e9 * s / steps
    print(f"system: 16 states, 4 road inputs, {steps} steps of {sysd['step_s']} s "
          f"(class {sysd['road']}, {sysd['speed_m_s']} m/s, seed {sysd['seed']})")
    print(f"command: {' '.join(cmd[1:])}")
    print(f"fullcar (whole process, {len(walls)} runs): wall median {med(walls):.3f} s "
          f"({ns(med(walls)):.1f} ns/step), best {min(walls):.3f} s ({ns(min(walls)):.1f} ns/step); "
          f"CPU median {med(cpus):.3f} s ({ns(med(cpus)):.1f} ns/step)")
    print(f"scipy.signal.lsim ({len(lsims)} runs): wall median {med(lsims):.3f} s "
          f"({ns(med(lsims)):.1f} ns/step), best {min(lsims):.3f} s; CPU median "
          f"{med(lsim_cpus):.3f} s")
    print(f"seat displacement: max |lsim - fullcar| / rms = {max_dev:.2e}; the command's seat r.m.s. "
          f"vs lsim's: relative difference {rms_dev:.2e} (tolerance {REL_TOL:g})")
    ratio = med(lsims) / med(walls)
    print(f"ratio lsim / fullcar (medians, wall) = {ratio:.1f}x (best/best "
          f"{min(lsims) / min(walls):.1f}x)")
    # On a machine busier than its cores the wall time also counts waiting for a core; the CPU
    # time (charged only while the process runs) is then the figure that describes the program.
    load = os.getloadavg()[0]
    hit = ns(med(walls)) <= TARGET_NS_PER_STEP and ratio >= TARGET_RATIO
    cpu_ratio = med(lsim_cpus) / med(cpus)
    hit_cpu = ns(med(cpus)) <= TARGET_NS_PER_STEP and cpu_ratio >= TARGET_RATIO
    print(f"targets <= {TARGET_NS_PER_STEP:g} ns/step and >= {TARGET_RATIO:g}x: wall "
          f"{'met' if hit else 'MISSED'}; CPU {'met' if hit_cpu else 'MISSED'} "
          f"({ns(med(cpus)):.1f} ns/step, lsim / fullcar CPU {cpu_ratio:.1f}x); load average "
          f"{load:.1f} on {os.cpu_count()} cores{' (busy: wall times inflated)' if load > os.cpu_count() else ''}")
    if args.summary:
        with open(args.summary, "w") as f:
            json.dump({"steps": steps, "fullcar_wall_ns": ns(med(walls)),
                       "fullcar_best_ns": ns(min(walls)), "fullcar_cpu_ns": ns(med(cpus)),
                       "lsim_wall_ns": ns(med(lsims)), "lsim_cpu_ns": ns(med(lsim_cpus)),
                       "max_dev": max_dev, "load": load}, f)
    if not (max_dev <= REL_TOL and rms_dev <= REL_TOL):
        print("FAIL: the two solutions disagree", file=sys.stderr)
        return 1
    return 1 if args.check and not hit else 0


if __name__ == "__main__":
    sys.exit(main())

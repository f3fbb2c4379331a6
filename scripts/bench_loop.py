#!/usr/bin/env python3
"""The simulation loop's cost per internal step on every user path, and its wall time.

1. callgrind instructions per internal step, Ir(--duration 11) - Ir(--duration 1) over the
   10 000 steps between (h = 1 ms, class E road, 10 m/s; set-up cancels), with the breakdown by
   function, for the paths tests/loop_budget.rs guards: `simulate --solver S` (S = state-space,
   newmark, cfd), `exposure` (state space; four drives: the road and its class's three bounds),
   a one-run `sweep` (state space) and FullCar's fmi2DoStep through the C API
   (examples/dostep_budget.rs, 10 ms calls). Deterministic: the counts do not depend on the load.
2. Wall time, side by side in one run: the whole `fullcar simulate --solver state-space` process
   for a 1 h drive (--wall-duration) against scipy.signal.lsim on the same 16-state system and road
   (scripts/compare_lsim.py), and against the arithmetic limit (flops per step at the core's peak
   for the code the loop runs, AVX where the CPU has it, else SSE2; counted below), printed as ratios. Never an assertion: wall time depends on the machine.

Usage: scripts/bench_loop.py [--write-docs] [--repeat N] [--wall-duration S] [--no-wall]
  --write-docs  regenerates docs/performance.md from these measurements (nothing in it is typed)
(needs valgrind; builds target/release/fullcar and the example first; the wall part needs numpy
and scipy, e.g. .venv/bin/python scripts/bench_loop.py).
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "fullcar")
EXAMPLE = os.path.join(ROOT, "target", "release", "examples", "dostep_budget")
SHORT, LONG = 1, 11
STEPS = (LONG - SHORT) * 1000
# The goals of the loop (instructions per internal step).
GOAL = {"state-space": 600, "newmark": 700, "cfd": 700}

# Flops per internal step of `simulate` (1 MAC = 2 flops), counted from the code (modal forms of
# Table 1 at h = 1 ms, src/solver/mod.rs): the solver step (state space 16x4 input + eight 2x2
# blocks = 96 MAC; Newmark and central differences 16x8 + blocks = 160 MAC), then eight output
# rows on the carried vector (24 long; 32 for central differences): the seat q'' for the meter,
# which is also one of the four statistics signals, the other three, and the four tire forces of
# the lift-off check; road 66 flops (two axles x two tracks x cubic and slope, new intervals);
# Wk filter 4 biquads x 9 + meter 8 = 44; running sums of the statistics 4 x 3 = 12; the four
# total tire forces 4.
STEP_MAC = {"state-space": 96, "newmark": 160, "cfd": 160}
ROW = {"state-space": 24, "newmark": 24, "cfd": 32}
OTHER_FLOPS = 66 + 44 + 12 + 4


def flops(solver):
    return 2 * (STEP_MAC[solver] + 8 * ROW[solver]) + OTHER_FLOPS


def flops_per_cycle():
    """Peak f64 flops per cycle of the loop's code: the loops are compiled for baseline x86-64
    (SSE2, two lanes) and with AVX (four lanes), chosen at run time; no FMA either way, so two
    multiplies and two adds per cycle."""
    try:
        avx = any(l.startswith("flags") and " avx" in l for l in open("/proc/cpuinfo"))
    except OSError:
        avx = False
    return (16, "AVX: four f64 lanes") if avx else (8, "SSE2: two f64 lanes")


def ghz():
    """Nominal clock: lscpu's "CPU max MHz", else BogoMIPS / 2."""
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    m = re.search(r"CPU max MHz:\s*([\d.]+)", out)
    if m:
        return float(m.group(1)) / 1000
    m = re.search(r"BogoMIPS:\s*([\d.]+)", out)
    return float(m.group(1)) / 2000 if m else float("nan")


def callgrind(cmd, out):
    r = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"] + cmd,
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed under valgrind:\n{r.stderr}")
    total = int(re.search(r"Collected : (\d+)", r.stderr).group(1))
    ann = subprocess.run(["callgrind_annotate", "--threshold=100", out],
                         capture_output=True, text=True).stdout
    fns = {}
    for line in ann.splitlines():
        m = re.match(r"^\s*([\d,]+)\s+(?:\([\s\d.]+%\)\s+)?(.*?)(?:\s+\[.*\])?$", line)
        if not m or "PROGRAM TOTALS" in line or not m.group(2):
            continue
        name = m.group(2)
        i = name.find(":")
        if i >= 0 and not name[i + 1:].startswith(":"):
            name = name[i + 1:]
        fns[name] = fns.get(name, 0) + int(m.group(1).replace(",", ""))
    return total, fns


def paths(tmp):
    """(name, solver, drives, command for a duration)."""
    out = []
    for s in ["state-space", "newmark", "cfd"]:
        out.append((f"simulate --solver {s}", s, 1,
                    lambda d, s=s: [BIN, "simulate", "--solver", s, "--duration", str(d), "-q"]))
    out.append(("exposure (4 drives)", "state-space", 4,
                lambda d: [BIN, "exposure", "--duration", str(d), "--seeds", "1", "-q"]))

    def sweep(d):
        f = os.path.join(tmp, f"sweep{d}.toml")
        with open(f, "w") as fh:
            fh.write(f'duration = {d}\nseeds = 1\n\n[axes]\nroad = ["E"]\n')
        return [BIN, "sweep", "--out", os.path.join(tmp, f"sweep{d}"), "--threads", "1", "-q", f]
    out.append(("sweep (1 run)", "state-space", 1, sweep))
    for s, code in [("state-space", 3), ("newmark", 1), ("cfd", 2)]:
        out.append((f"fmi2DoStep {s}", s, 1,
                    lambda d, code=code: [EXAMPLE, str(code), str(d), "0.01"]))
    return out


def measure(tmp):
    rows = []
    for k, (name, solver, drives, cmd) in enumerate(paths(tmp)):
        a, fa = callgrind(cmd(SHORT), os.path.join(tmp, f"cg{k}s"))
        b, fb = callgrind(cmd(LONG), os.path.join(tmp, f"cg{k}l"))
        n = STEPS * drives
        by_fn = sorted(((fb[f] - fa.get(f, 0)) / n, f) for f in fb)
        by_fn = [(d, f) for d, f in reversed(by_fn) if abs(d) >= 2][:12]
        rows.append({"path": name, "solver": solver, "per_step": (b - a) / n, "by_fn": by_fn})
        print(f"{name:<28} {(b - a) / n:7.1f} instr/step (goal {GOAL[solver]})", flush=True)
        for d, f in by_fn:
            print(f"    {d:7.1f}  {f[:100]}")
    return rows


def wall(repeat, duration):
    """compare_lsim.py's medians for a drive of `duration` s, or None without numpy/scipy."""
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "compare_lsim.py"),
                            "--repeat", str(repeat), "--lsim-repeat", "3", "--bin", BIN,
                            "--duration", str(duration),
                            "--summary", f.name], capture_output=True, text=True)
        print(r.stdout, end="")
        if r.returncode != 0:
            print(f"compare_lsim.py failed ({r.stderr.strip()[-300:]}); no wall-time figures")
            return None
        return json.load(open(f.name))


def docs(rows, w, g, duration):
    fpc, lanes = flops_per_cycle()
    fmt = lambda x: f"{x:.0f}"
    lines = [
        "# Performance measurements",
        "",
        "Generated by `scripts/bench_loop.py --write-docs` from what it measured on the machine",
        "at hand; do not edit by hand (re-run it instead). tests/loop_budget.rs guards the same",
        "instruction counts in CI.",
        "",
        "## Instructions per internal step (callgrind)",
        "",
        f"Ir(--duration {LONG}) − Ir(--duration {SHORT}) over the {STEPS} internal steps between,",
        "class E road, 10 m/s, h = 1 ms (set-up cancels; deterministic, independent of the load).",
        "`exposure` runs four drives (the road and its class's three bounds, one seed each) and",
        "is divided by their steps; fmi2DoStep is called every 10 ms (examples/dostep_budget.rs).",
        "",
        "| path | solver | instructions/step | goal |",
        "| --- | --- | --- | --- |",
    ]
    for r in rows:
        lines.append(f"| {r['path']} | {r['solver']} | {fmt(r['per_step'])} | {GOAL[r['solver']]} |")
    lines += ["", "Breakdown of `simulate --solver state-space` by function (instructions/step):", ""]
    ss = rows[0]
    lines += ["| function | instructions/step |", "| --- | --- |"]
    for d, f in ss["by_fn"]:
        lines.append(f"| `{f.replace('|', '/')[:90]}` | {d:.1f} |")
    lines += [
        "",
        "## Arithmetic limit",
        "",
        "The per-step loops are compiled for baseline x86-64 and with AVX, chosen at run time; no",
        f"FMA. Here they run with {lanes}, at best {fpc} flops per cycle (two multiplies and two",
        f"adds of full registers); nominal clock here {g:.3f} GHz.",
        "Flops per step of `simulate` (scripts/bench_loop.py counts them from the code): solver",
        "step, eight 24-term output rows (32 for central differences: seat q'', three more",
        "statistics signals, four tire forces), road 66, comfort 44, statistics 12, tire totals 4.",
        "",
        "| solver | flops/step | limit ns/step |",
        "| --- | --- | --- |",
    ]
    for s in ["state-space", "newmark", "cfd"]:
        lines.append(f"| {s} | {flops(s)} | {flops(s) / (fpc * g):.1f} |")
    lines += ["", "## Wall time (one run, side by side)", ""]
    if w:
        limit = flops("state-space") / (fpc * g)
        lines += [
            f"Whole `fullcar simulate --solver state-space` process, {duration:g} s drive "
            f"({duration * 1000:.3g} steps), "
            "medians (scripts/compare_lsim.py):",
            "",
            "| | ns/step | ratio |",
            "| --- | --- | --- |",
            f"| fullcar, wall | {w['fullcar_wall_ns']:.1f} | {w['fullcar_wall_ns'] / limit:.1f}x the limit |",
            f"| fullcar, CPU | {w['fullcar_cpu_ns']:.1f} | {w['fullcar_cpu_ns'] / limit:.1f}x the limit |",
            f"| scipy.signal.lsim, wall | {w['lsim_wall_ns']:.1f} | {w['lsim_wall_ns'] / w['fullcar_wall_ns']:.1f}x fullcar |",
            f"| arithmetic limit | {limit:.1f} | goal: fullcar within 2x |",
            "",
            f"Load average during the run: {w['load']:.1f} on {os.cpu_count()} cores.",
        ]
    else:
        lines.append("Not measured in this run (numpy/scipy missing).")
    path = os.path.join(ROOT, "docs", "performance.md")
    # scripts/bench_study.py's section after its marker stays as that script wrote it.
    marker = "<!-- scripts/bench_study.py writes below this line -->"
    old = open(path).read() if os.path.exists(path) else ""
    tail = marker + old.split(marker, 1)[1] if marker in old else ""
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n" + ("\n" + tail if tail else ""))
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write-docs", action="store_true")
    ap.add_argument("--repeat", type=int, default=5, help="fullcar runs for the wall time")
    ap.add_argument("--wall-duration", type=float, default=3600.0,
                    help="simulated time of the wall-time runs (s)")
    ap.add_argument("--no-wall", action="store_true", help="instruction counts only")
    args = ap.parse_args()
    # --lib: the example loads target/release/libfullcar.so, which building the binary alone
    # leaves as it was.
    subprocess.run(["cargo", "build", "--release", "--quiet", "--lib", "--example", "dostep_budget",
                    "--bin", "fullcar"], cwd=ROOT, check=True)
    g = ghz()
    with tempfile.TemporaryDirectory() as tmp:
        rows = measure(tmp)
    w = None if args.no_wall else wall(args.repeat, args.wall_duration)
    if w:
        limit = flops("state-space") / (flops_per_cycle()[0] * g)
        print(f"wall ({args.wall_duration:g} s drive, medians): fullcar {w['fullcar_wall_ns']:.1f} ns/step = "
              f"{w['fullcar_wall_ns'] / limit:.1f}x the arithmetic limit ({limit:.1f} ns/step at "
              f"{g:.3f} GHz; goal 2x); scipy lsim {w['lsim_wall_ns']:.1f} ns/step = "
              f"{w['lsim_wall_ns'] / w['fullcar_wall_ns']:.1f}x fullcar")
    if args.write_docs:
        docs(rows, w, g, args.wall_duration)


if __name__ == "__main__":
    main()

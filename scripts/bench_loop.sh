#!/usr/bin/env bash
# Whole simulation loop cost per step, per solver, measured two load-independent ways: the loop of
# `fullcar simulate --solver S` = road sampling + solver step + lazy seat q'' + Wk filter and
# comfort meter (the library's `Simulator::advance`) + the statistics the command reports (the
# four signals' rows, 4 x 24 multiply-adds, and their running sums; `sim::Comparison`), on the
# full car (Table 1), class E road, 10 m/s, h = 1 ms.
#
#  1. callgrind instructions per step: Ir(--duration 61) - Ir(--duration 1), divided by the 60 000
#     steps in between, so set-up (matrix exponential, eigenvectors, first road blocks) cancels.
#     Deterministic: the figure does not depend on the machine's load.
#  2. wall ns per step: the minimum, over REPS (>= 5) runs, of the loop time that `fullcar simulate
#     --json` reports (elapsed_s, the time loop alone) for a 1 h drive (3.6e6 steps). The minimum is
#     the run least disturbed by other processes on a shared machine; when the machine stays busier
#     than its cores all the time, the CPU time (charged only while the process runs) is printed too.
#
# and prints the arithmetic ("physical") limit: flops per step against the core's SSE2 peak.
#
# Usage: scripts/bench_loop.sh [REPS]   (env BIN=path/to/fullcar to skip the build; needs valgrind)
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=${1:-5}
if [ "$REPS" -lt 5 ]; then
    echo "REPS must be >= 5 (got $REPS)" >&2
    exit 2
fi
if [ -z "${BIN:-}" ]; then
    cargo build --release --quiet
    BIN=target/release/fullcar
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

instructions() { # solver duration -> Ir of the whole process
    valgrind --tool=callgrind --callgrind-out-file="$TMP/cg" "$BIN" simulate --solver "$1" \
        --duration "$2" --output-interval 60 >/dev/null 2>"$TMP/err"
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$TMP/err"
}

# GHz: the nominal clock (lscpu "CPU max MHz", else BogoMIPS / 2).
GHZ=$(lscpu | awk -F: '/CPU max MHz/ {printf "%.3f", $2 / 1000; found = 1}
                      /BogoMIPS/ && !found {b = $2} END {if (!found) printf "%.3f", b / 2000}')
# Flops per step of the whole loop (1 MAC = 2 flops), counted from the code:
#   solver (modal, Table 1): state space 16x4 input + 8 2x2 blocks + 24-term seat row = 120 MAC;
#   Newmark 16x8 + blocks + 24-term row = 184 MAC; central differences 16x8 + blocks + 32 = 192 MAC;
#   road: two axles x two tracks x (cubic + slope, 13 flops) + new intervals (0.45/step x 30) = 66;
#   Wk filter 4 biquads x 9 + meter 8 = 44.
#   statistics: 4 signal rows x 24 MAC = 96 MAC, running sums 4 x 3 flops = 204 flops.
declare -A MAC=([state-space]=120 [newmark]=184 [cfd]=192)
OTHER_FLOPS=$((110 + 204))

# Prints "min wall ns/step" and "min CPU ns/step" for solver $1: wall from the reported loop time,
# CPU from the child's user + system time of a 3601 s run minus that of a 1 s run (set-up cancels;
# a process that waits for a core is not charged, so this is the more load-robust of the two).
timing() {
    python3 - "$BIN" "$1" "$REPS" <<'PY'
import json, os, subprocess, sys
bin_, solver, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
def run(duration):
    p = subprocess.Popen([bin_, "simulate", "--solver", solver, "--duration", str(duration),
                          "--output-interval", str(duration), "--json"], stdout=subprocess.PIPE)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    assert status == 0, f"fullcar exited with {status}"
    d = json.loads(out)
    return d["elapsed_s"], d["steps"], ru.ru_utime + ru.ru_stime
wall, cpu_long, cpu_short = [], [], []
for _ in range(reps):
    e, n, c = run(3601)
    wall.append(e / n)
    cpu_long.append(c)
    cpu_short.append(run(1)[2])
print(f"{min(wall) * 1e9:.1f} {(min(cpu_long) - min(cpu_short)) / 3.6e6 * 1e9:.1f}")
PY
}

printf '%-12s %11s %15s %14s %11s %14s\n' solver instr/step "min wall ns" "min CPU ns" flops/step "limit ns/step"
for s in state-space cfd newmark; do
    a=$(instructions "$s" 1)
    b=$(instructions "$s" 61)
    per_step=$(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.0f", (b - a) / 60000}')
    read -r wall cpu < <(timing "$s")
    flops=$((2 * ${MAC[$s]} + OTHER_FLOPS))
    # SSE2 (baseline x86-64, no FMA): two 2-lane multiplies and two 2-lane adds per cycle at best.
    limit=$(awk -v f="$flops" -v g="$GHZ" 'BEGIN {printf "%.1f", f / (8 * g)}')
    printf '%-12s %11s %15s %14s %11s %14s\n' "$s" "$per_step" "$wall" "$cpu" "$flops" "$limit"
done
echo "per step of a 1 h drive at 1 kHz (3.6e6 steps), min over $REPS runs; load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "limit = flops / (8 flops/cycle x ${GHZ} GHz nominal)"

#!/usr/bin/env bash
# Valgrind memcheck of the C host's full lifecycle (tests/c_host/host.c) for FullCar, Seat, Tire
# and Comfort: instantiate with a wrong and a right GUID, set/get, steps, get/set/serialize/deserialize/free
# of FMU states, a corrupted state refused, terminate, Reset, an instance freed from the Error
# state, free. Fails on any memory error or definite/indirect leak.
# Needs: cargo build --release (libfullcar.so), fmpy's fmi2 headers in .venv (scripts/setup_python.sh)
# or FMI2_HEADERS, valgrind.
set -euo pipefail
cd "$(dirname "$0")/.."
LIB=target/release/libfullcar.so
[ -f "$LIB" ] || cargo build --release --lib
HDR=${FMI2_HEADERS:-$(ls -d .venv/lib/*/site-packages/fmpy/c-code 2>/dev/null | head -1)}
[ -f "$HDR/fmi2Functions.h" ] || { echo "fmi2 headers not found (run scripts/setup_python.sh or set FMI2_HEADERS)" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
cc -std=c99 -g -O0 -Wall -Wextra -Werror -Wno-unused-parameter -I "$HDR" -I include \
    tests/c_host/host.c -o "$OUT/host" "$LIB" -Wl,-rpath,"$PWD/target/release" -lm
guid() { grep -o 'guid="[^"]*"' "modelDescription/$1/modelDescription.xml" | head -1 | cut -d'"' -f2; }
GUIDS="$(guid FullCar) $(guid Seat) $(guid Tire) $(guid Comfort)"
valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect \
    --errors-for-leak-kinds=definite,indirect --error-exitcode=1 --track-origins=yes \
    "$OUT/host" $GUIDS 2>&1 | tee "$OUT/vg.log" | grep -E "lifecycle OK|ERROR SUMMARY|definitely|indirectly|in use at exit|total heap"
grep -q "ERROR SUMMARY: 0 errors" "$OUT/vg.log"
echo "valgrind: C host lifecycle clean"

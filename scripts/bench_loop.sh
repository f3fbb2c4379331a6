#!/usr/bin/env bash
# Instructions per internal step on every user path (callgrind, with the breakdown by function)
# and the wall time against scipy's lsim and the arithmetic limit: see scripts/bench_loop.py.
# Usage: scripts/bench_loop.sh [--write-docs] [--repeat N] [--no-wall]   (needs valgrind)
set -euo pipefail
cd "$(dirname "$0")/.."
PY=python3
[ -x .venv/bin/python ] && PY=.venv/bin/python
exec "$PY" scripts/bench_loop.py "$@"

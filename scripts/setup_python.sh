#!/usr/bin/env bash
# Creates .venv with the FMI hosts the tests drive (fmpy, libcosimpy, ecospy) and the test tools.
# Idempotent: re-running only installs what is missing. Run from anywhere; the venv lives at the
# repository root.
set -euo pipefail
cd "$(dirname "$0")/.."

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    "$PY" -m venv .venv
fi
VPY=.venv/bin/python

# ecospy's native library links against oneTBB (Debian's libtbb12); the build embeds a font.
bash scripts/setup_system.sh --tests

# Quiet when everything is already there.
if ! "$VPY" -c "import fmpy, lxml, pytest, numpy, scipy, jsonschema, libcosimpy, ecospy, dask.distributed, matplotlib, flit_core" 2>/dev/null; then
    "$VPY" -m pip install --quiet --upgrade pip
    "$VPY" -m pip install --quiet -r scripts/requirements.txt
fi

"$VPY" -c "import fmpy, lxml, pytest, numpy, scipy; print('fmpy', fmpy.__version__)"
"$VPY" -c "import libcosimpy; print('libcosimpy ok')" || echo "libcosimpy unavailable" >&2
"$VPY" -c "import ecospy; print('ecospy ok')" || echo "ecospy unavailable" >&2

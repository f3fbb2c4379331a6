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

# Quiet when everything is already there.
if ! "$VPY" -c "import fmpy, lxml, pytest, numpy, scipy, libcosimpy, ecospy" 2>/dev/null; then
    "$VPY" -m pip install --quiet --upgrade pip
    "$VPY" -m pip install --quiet -r scripts/requirements.txt
fi

# ecospy's native library links against oneTBB; Debian ships it as libtbb12.
if ! "$VPY" -c "import ecospy" 2>/dev/null; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libtbb12 fonts-dejavu-core
    else
        echo "setup_python.sh: ecospy cannot import and apt-get is unavailable (not root); ecos tests will be skipped" >&2
    fi
fi

"$VPY" -c "import fmpy, lxml, pytest, numpy, scipy; print('fmpy', fmpy.__version__)"
"$VPY" -c "import libcosimpy; print('libcosimpy ok')" || echo "libcosimpy unavailable" >&2
"$VPY" -c "import ecospy; print('ecospy ok')" || echo "ecospy unavailable" >&2

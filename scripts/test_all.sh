#!/usr/bin/env bash
# Every test, from a fresh clone: installs what it needs (Debian packages, the Python venv), then
# checks formatting and lints, builds the FMU, runs the Rust tests and the FMI host suites.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "Python environment (fmpy, libcosimpy, ecospy, scipy)"
bash scripts/setup_python.sh
# Every host must be importable here: the host suites would otherwise skip rather than fail.
.venv/bin/python -c "import fmpy, libcosimpy, ecospy, dask.distributed"

step "Format and lints"
cargo fmt --all -- --check
cargo clippy --release --all-targets -- -D warnings

step "Build the FMU"
cargo build --release
cargo run --release --quiet -- fmu

step "Rust tests (unit, integration, C ABI, C host)"
cargo test --release

step "FMI host suites (fmpy, libcosim, ecos)"
.venv/bin/python -m pytest tests/hosts -q -p no:cacheprovider

#!/usr/bin/env bash
# The main job: build the FMU and reproduce the paper's case on the built-in defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
bash scripts/setup_system.sh
cargo build --release
cargo run --release --quiet -- fmu
cargo run --release --quiet -- paper --out "$out"

#!/usr/bin/env bash
# Debian packages the build and the tests need, installed only when missing (root and apt-get
# required then; otherwise it says what to install and stops):
#   fonts-dejavu-core  the font build.rs embeds for the text of the CLI's figures
#   libtbb12           oneTBB, which ecospy's native library links against (tests only)
#   valgrind           callgrind, which counts the loop's instructions per step in
#                      tests/loop_budget.rs and scripts/bench_loop.sh (tests only)
set -euo pipefail

need=()
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || [ -n "${FULLCAR_FONT:-}" ] ||
    need+=(fonts-dejavu-core)
if [ "${1:-}" = "--tests" ] && ! ldconfig -p 2>/dev/null | grep -q 'libtbb\.so\.12'; then
    need+=(libtbb12)
fi
if [ "${1:-}" = "--tests" ] && ! { command -v valgrind && command -v callgrind_annotate; } >/dev/null; then
    need+=(valgrind)
fi
[ ${#need[@]} -eq 0 ] && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}"
else
    echo "setup_system.sh: please install ${need[*]} (Debian/Ubuntu: sudo apt-get install ${need[*]})" >&2
    exit 1
fi

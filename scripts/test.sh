#!/usr/bin/env bash
# Installs what is missing, builds everything (with the optional peers) and runs the tests.
#   bash scripts/test.sh [BUILD_DIR] [extra cmake args...]
# Prints the wall time of each step (docs/building.md records them).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
step() { echo "test.sh: $1 took $(($(date +%s) - t0)) s"; t0=$(date +%s); }
t0=$(date +%s)
bash scripts/setup.sh --peers
step "setup"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" -j"$(nproc)"
step "configure + build"
cmake --build "$build" --target ece_header_check -j"$(nproc)"
step "header check"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
step "ctest"

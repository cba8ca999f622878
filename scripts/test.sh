#!/usr/bin/env bash
# Installs what is missing, builds everything (with the optional peers) and runs the tests.
#   bash scripts/test.sh [BUILD_DIR] [extra cmake args...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
bash scripts/setup.sh --peers
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" -j"$(nproc)"
cmake --build "$build" --target all_verify_interface_header_sets -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"

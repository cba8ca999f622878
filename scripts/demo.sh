#!/usr/bin/env bash
# The main job: install what is missing, build the ece tool, and run it on the bundled
# default problem (gripper_pomdp): check it, plan it with CERRT, execute the plan, draw it.
#   bash scripts/demo.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bash scripts/setup.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target ece_cli -j"$(nproc)"
ece="$build/bin/ece"
problem=data/problems/gripper_pomdp.json
mkdir -p out
"$ece" check "$problem"
"$ece" draw "$problem" -o out/gripper_pomdp_scene.svg
echo "wrote out/gripper_pomdp_scene.svg"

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
# Plan with CERRT (seed 1, the problem's own), then execute the plan 1000 times under fresh noise.
"$ece" plan "$problem" --planner cerrt --seed 1 --time-limit 30 \
  -o out/gripper_pomdp_plan.json --svg out/gripper_pomdp_tree.svg --plan-svg out/gripper_pomdp_plan.svg
"$ece" execute "$problem" out/gripper_pomdp_plan.json --trials 1000 --seed 1
echo "wrote out/gripper_pomdp_{scene,tree,plan}.svg and out/gripper_pomdp_plan.json"

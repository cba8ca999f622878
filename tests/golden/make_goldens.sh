#!/usr/bin/env bash
# Records the golden plans: every bundled problem × every planner × seeds 1 and 2, each with a
# fixed iteration budget and no time limit, so machine load cannot change them. The test
# (tests/golden/CMakeLists.txt) replans each case and compares the bytes.
#   bash tests/golden/make_goldens.sh <path to the ece binary> [output dir]
set -euo pipefail
ece=${1:?usage: make_goldens.sh <ece binary> [output dir]}
here=$(cd "$(dirname "$0")" && pwd)
out=${2:-$here/plans}
data=$here/../../data/problems
mkdir -p "$out"
source "$here/cases.sh"
iterations() { for e in "${GOLDEN_ITERATIONS[@]}"; do [[ ${e%%:*} == "$1" ]] && echo "${e#*:}"; done; }
for problem in "${GOLDEN_PROBLEMS[@]}"; do
  for planner in "${GOLDEN_PLANNERS[@]}"; do
    for seed in "${GOLDEN_SEEDS[@]}"; do
      name="${problem}_${planner}_s${seed}"
      start=$(date +%s.%N)
      "$ece" plan "$data/$problem.json" --planner "$planner" --seed "$seed" --time-limit 1e9 \
        --max-iterations "$(iterations "$problem")" -o "$out/$name.json" \
        --tree "$out/$name.tree.json" >/dev/null 2>&1 || true
      if [[ $planner == con* ]]; then rm -f "$out/$name.tree.json"; else
        sha256sum < "$out/$name.tree.json" | cut -d' ' -f1 > "$out/$name.tree.sha256"
        rm -f "$out/$name.tree.json"
      fi
      printf '%s %.2fs %s\n' "$name" "$(echo "$(date +%s.%N) - $start" | bc)" \
        "$(grep -o '"status":"[A-Z_]*"' "$out/$name.json" | head -1)" >&2
    done
  done
done

#!/usr/bin/env bash
# Reproduces the paper's figures as campaigns (docs/campaigns.md): Fig. 5 (planning time of
# CERRT, CET, CEET on the three planar problems), the 7-DOF figure (success of the six planners
# against σ_motion on wam_wall) and the pile study of §7 (roll and grasp success for H1–H3, R per
# object of the bin-picking orders), each run and then reported with its plots.
#
#   bash scripts/reproduce.sh [smoke|quick|paper] [-o DIR] [--jobs J]
#
#   smoke  CI: iteration budgets, deterministic, about two minutes on 2 cores (pile: 40 s)
#   quick  20 s (2-DOF) and 60 s (7-DOF) per run, 10 and 3 seeds: 28 min with --jobs 2 on 2 cores,
#          and pile_quick (10 trials per condition and orders per object): about 10 min more
#   paper  the paper's budgets (500 min per 2-DOF run, 50 min per 7-DOF run, 20 seeds): weeks on
#          one machine; run the specs' shards on a cluster instead (`ece campaign run --shard`)
#
# DIR (default results/<scale>) gets <fig>/runs (the campaign's results; re-running resumes) and
# <fig>/report (summary.md, report.json, OMPL logs, time.svg, success.svg; the pile study:
# pile.svg and no OMPL log). The ece binary is
# $ECE, else build/bin/ece of this checkout, else `ece` on PATH.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scale=smoke out="" jobs=1
usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }
while (($#)); do
  case $1 in
    smoke | quick | paper) scale=$1 ;;
    -o | --out) [[ $# -ge 2 ]] || { echo "reproduce.sh: $1 needs a directory" >&2; exit 2; }; out=$2; shift ;;
    --jobs) [[ $# -ge 2 && $2 =~ ^[1-9][0-9]*$ ]] || { echo "reproduce.sh: --jobs needs a positive integer, got '${2:-}'" >&2; exit 2; }; jobs=$2; shift ;;
    -h | --help) usage 0 ;;
    *) echo "reproduce.sh: unknown argument '$1' (expected smoke|quick|paper, -o DIR, --jobs J)" >&2; exit 2 ;;
  esac
  shift
done
out=${out:-results/$scale}
ece=${ECE:-}
if [[ -z $ece ]]; then
  if [[ -x $root/build/bin/ece ]]; then ece=$root/build/bin/ece; else ece=$(command -v ece || true); fi
fi
[[ -n $ece && -x $ece ]] || { echo "reproduce.sh: no ece binary (build it, or set ECE=/path/to/ece)" >&2; exit 2; }
if [[ $scale == paper ]]; then
  echo "reproduce.sh: the paper scale is weeks of planning on one machine; consider sharding" \
       "data/campaigns/fig*_paper.json on a cluster (docs/campaigns.md). Ctrl-C stops; re-running resumes." >&2
fi
mkdir -p "$out"
start=$(date +%s)
for fig in fig5 fig6 pile; do
  spec=$root/data/campaigns/${fig}_${scale}.json
  [[ -f $spec ]] || { echo "reproduce.sh: missing spec $spec" >&2; exit 2; }
  t0=$(date +%s)
  echo "== $fig ($scale): $spec"
  "$ece" campaign run "$spec" -o "$out/$fig/runs" --jobs "$jobs"
  "$ece" campaign report "$out/$fig/runs" -o "$out/$fig/report"
  echo "== $fig: $(( $(date +%s) - t0 )) s"
done
echo "reproduce.sh $scale: $(( $(date +%s) - start )) s with $jobs job(s); reports:"
for fig in fig5 fig6 pile; do
  echo "  $out/$fig/report/summary.md"
  for svg in "$out/$fig/report"/*.svg; do echo "  $svg"; done
done

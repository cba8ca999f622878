#!/usr/bin/env bash
# `ece campaign report` merges the shards of one spec (refusing a run recorded twice and another
# spec's directory) into summary.md, report.json, OMPL benchmark logs and SVG plots; when OMPL's
# ompl_benchmark_statistics is installed, the logs load into its database with every run. The
# plots (time.svg, success.svg with a σ grid) are well-formed, hold a series per planner with a
# point per cell (check_plots.py) and are the same bytes when the report is written again.
# Usage: campaign_report.sh ECE PROBLEMS WORKDIR
set -u
ece=$1 problems=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cat >spec.json <<JSON
{"campaign": "report_test", "seed": 5, "problems": ["$problems/gripper_pomdp.json"],
 "planners": ["cerrt", "rrt"], "replicates": 2, "budget": {"max_iterations": 400},
 "grid": [{"pointer": "/sigma_motion", "values": [[0.1, 0.1], [0.2, 0.2]]}], "trials": 20}
JSON
for k in 0 1; do
  "$ece" campaign run spec.json -o "shard$k" --shard "$k/2" >/dev/null 2>&1 || fail "shard $k failed"
done
"$ece" campaign report shard0 shard1 -o report >report.out 2>&1 || fail "report failed: $(cat report.out)"
grep -q "runs       8 of 8 recorded" report.out || fail "not 8 of 8 runs: $(cat report.out)"
grep -q "^| cerrt | 2 | " report/summary.md || fail "no cerrt row in summary.md"
[ "$(ls report/*.log | wc -l)" -eq 2 ] || fail "expected one OMPL log per grid cell (2)"
grep -q "^sigma_motion STRING = \[0.1,0.1\]$" report/gripper_pomdp-0.log || fail "no grid property"
if command -v python3 >/dev/null; then
  python3 "$here/check_plots.py" report cerrt,rrt success || fail "plots (above)"
else
  echo "python3 not installed: the plot check was skipped"
fi
"$ece" campaign report shard1 shard0 -o report2 >/dev/null 2>&1 || fail "second report failed"
for f in time.svg success.svg summary.md report.json; do
  cmp -s "report/$f" "report2/$f" || fail "$f differs between two reports of the same results"
done
# Without a grid: a time plot with one panel per problem, no success plot.
cat >flat.json <<JSON
{"campaign": "flat_test", "problems": ["$problems/gripper_pomdp.json", "$problems/gripper_maze.json"],
 "planners": ["cerrt", "cet", "ceet"], "budget": {"max_iterations": 200}}
JSON
"$ece" campaign run flat.json -o flat --jobs 2 >/dev/null 2>&1 || fail "flat campaign failed"
"$ece" campaign report flat -o flat_report >flat.out 2>&1 || fail "flat report failed: $(cat flat.out)"
grep -q "wrote      flat_report/time.svg" flat.out || fail "no time.svg in: $(cat flat.out)"
if command -v python3 >/dev/null; then
  python3 "$here/check_plots.py" flat_report cerrt,cet,ceet nosuccess || fail "flat plots (above)"
fi
cp -r shard0 again
"$ece" campaign report shard0 again -o x >dup.out 2>&1 && fail "a run recorded twice was accepted"
grep -q "is recorded twice" dup.out || fail "no duplicate message: $(cat dup.out)"
sed 's/"seed": 5/"seed": 6/' spec.json >other.json
"$ece" campaign run other.json -o other --shard 0/4 >/dev/null 2>&1 || fail "other spec failed"
"$ece" campaign report shard0 other -o x >mixed.out 2>&1 && fail "mixed specs were accepted"
grep -q "results of another spec" mixed.out || fail "no mixed-spec message: $(cat mixed.out)"
if command -v ompl_benchmark_statistics >/dev/null && command -v python3 >/dev/null; then
  ompl_benchmark_statistics report/*.log -d arena.db >stats.out 2>&1 || fail "OMPL could not read the logs: $(tail -3 stats.out)"
  runs=$(python3 -c "import sqlite3; print(sqlite3.connect('arena.db').execute('select count(*) from runs').fetchone()[0])")
  [ "$runs" -eq 8 ] || fail "the OMPL database holds $runs runs, expected 8"
  echo "OMPL database: $runs runs"
else
  echo "ompl_benchmark_statistics not installed: the database check was skipped"
fi
# Anytime checkpoints: every line has one per checkpoint, success.svg a panel per checkpoint,
# and the OMPL logs carry them as progress data (a row per run and checkpoint in the database).
cat >anytime.json <<JSON
{"campaign": "anytime_test", "seed": 2, "problems": ["$problems/gripper_pomdp.json"],
 "planners": ["concerrt", "cerrt"], "budget": {"time_limit": 4}, "checkpoints": [0.5, 1, 2],
 "grid": [{"pointer": "/sigma_motion", "values": [[0.1, 0.1]]}]}
JSON
"$ece" campaign run anytime.json -o anytime --jobs 2 >/dev/null 2>&1 || fail "anytime campaign failed"
"$ece" campaign report anytime -o anytime_report >anytime.out 2>&1 || fail "anytime report failed: $(cat anytime.out)"
grep -q "^4 progress properties for each run$" anytime_report/gripper_pomdp-0.log || fail "no progress block in the OMPL log"
grep -q "^Anytime checkpoints" anytime_report/summary.md || fail "no checkpoint table in summary.md"
if command -v python3 >/dev/null; then
  python3 "$here/check_plots.py" anytime_report concerrt,cerrt success || fail "anytime plots (above)"
fi
if command -v ompl_benchmark_statistics >/dev/null && command -v python3 >/dev/null; then
  ompl_benchmark_statistics anytime_report/*.log -d anytime.db >astats.out 2>&1 || fail "OMPL could not read the progress logs: $(tail -3 astats.out)"
  progress=$(python3 -c "import sqlite3; print(sqlite3.connect('anytime.db').execute('select count(*) from progress where time is not null and p_pi is not null').fetchone()[0])")
  [ "$progress" -eq 6 ] || fail "the OMPL progress table holds $progress rows, expected 6 (2 runs x 3 checkpoints)"
  echo "OMPL progress table: $progress rows"
fi
cat report.out
echo "PASS: campaign_report"

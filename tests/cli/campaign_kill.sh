#!/usr/bin/env bash
# A campaign killed with SIGKILL mid-run resumes, and its results then equal an uninterrupted
# run's (all fields but wall and planner times and the host). Usage: campaign_kill.sh ECE PROBLEMS WORKDIR
set -u
ece=$1 problems=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cat >spec.json <<JSON
{"campaign": "kill_test", "seed": 3,
 "problems": ["$problems/gripper_pomdp.json", "$problems/gripper_maze.json"],
 "planners": ["cerrt", "concerrt"], "replicates": 2,
 "budget": {"max_iterations": 800}, "trials": 20}
JSON
"$ece" campaign run spec.json -o whole >/dev/null 2>&1 || fail "uninterrupted run failed"
"$ece" campaign run spec.json -o killed --jobs 2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do  # until two runs are recorded, then kill without warning
  [ "$(cat killed/results-0-of-1.jsonl 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.05
done
kill -KILL "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
before=$(wc -l <killed/results-0-of-1.jsonl)
[ "$before" -lt 8 ] || fail "the campaign ended before the kill ($before runs)"
"$ece" campaign run spec.json -o killed >resume.out 2>&1 || fail "resume failed: $(cat resume.out)"
grep -Eq "skipped +$before " resume.out || fail "resume did not skip the $before finished runs"
strip() {
  sed -E 's/"time":[^,]*,//; s/"wall":[^,]*,//; s/"finished":"[^"]*",//; s/,"host":"[^"]*"//' "$1" | sort
}
diff <(strip whole/results-0-of-1.jsonl) <(strip killed/results-0-of-1.jsonl) ||
  fail "resumed results differ from the uninterrupted run's"
echo "killed after $before of 8 runs; resumed:"; cat resume.out
echo "PASS: campaign_kill"

#!/usr/bin/env bash
# Ctrl-C through the binary: SIGINT during `ece plan`, `ece execute` and `ece pile` ends each
# with exit code 130 and the work finished so far written, marked interrupted; the interrupted
# policy file is valid JSON that `ece execute` loads and runs.
# Usage: interrupt.sh <ece> <problems dir> <work dir> <plan|execute|pile>
set -u
ece=$1 problems=$2 work=$3 which=$4
mkdir -p "$work"
cd "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$which".out "$which".err; do echo "--- $f"; tail -20 "$f"; done; exit 1; }

# Waits (up to 300 s: the sanitizer build is 20-30x slower) for a line matching $2 in file $1.
wait_for() {
  for _ in $(seq 3000); do
    grep -Eq "$2" "$1" 2>/dev/null && return 0
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

interrupt() {  # sends SIGINT to $pid, returns its exit code
  kill -INT "$pid"
  wait "$pid"
}

case $which in
plan)
  # ConCERRT on the maze runs to its limit with P(pi) < 1; interrupt it once a policy with
  # P(pi) > 0 exists (its progress line says so), long before the 600 s limit.
  rm -f policy.json
  "$ece" plan "$problems/gripper_maze.json" --planner concerrt --seed 1 --time-limit 600 \
    -o policy.json -v >plan.out 2>plan.err &
  pid=$!
  wait_for plan.err 'P\(pi\) (0\.[0-9]*[1-9]|1\.)' || fail "no progress line with P(pi) > 0"
  interrupt
  rc=$?
  [ "$rc" -eq 130 ] || fail "exit code $rc, expected 130"
  grep -Eq 'stopped by +interrupted' plan.out || fail "no 'stopped by interrupted'"
  grep -q 'interrupted; the work finished so far was written' plan.err || fail "no message"
  grep -q '"interrupted": true' policy.json || fail "policy.json not marked interrupted"
  "$ece" execute "$problems/gripper_maze.json" policy.json --trials 100 >exec.out 2>&1 ||
    fail "ece execute refused the interrupted policy: $(cat exec.out)"
  grep -q 'success rate' exec.out || fail "no success rate"
  echo "interrupted plan:"; cat plan.out; tail -2 plan.err; echo "executed:"; cat exec.out
  ;;
execute)
  # A million trials of a solved plan: interrupted after the first progress of work.
  "$ece" plan "$problems/gripper_pomdp.json" --seed 1 --time-limit 60 -o plan.json >/dev/null ||
    fail "could not plan"
  "$ece" execute "$problems/gripper_pomdp.json" plan.json --trials 1000000 --json \
    >execute.out 2>execute.err &
  pid=$!
  sleep 2
  interrupt
  rc=$?
  [ "$rc" -eq 130 ] || fail "exit code $rc, expected 130"
  grep -q '"interrupted": true' execute.out || fail "report not marked interrupted"
  grep -q '"trials_requested": 1000000' execute.out || fail "no trials_requested"
  grep -Eq '"trials": [1-9][0-9]*,' execute.out || fail "no finished trials reported"
  grep -E '"(trials|trials_requested|successes|success_rate|interrupted)"' execute.out
  ;;
pile)
  "$ece" pile --hypothesis h1 --trials 200 --threads 1 --json >pile.out 2>pile.err &
  pid=$!
  wait_for pile.err 'trials' || fail "no progress"
  interrupt
  rc=$?
  [ "$rc" -eq 130 ] || fail "exit code $rc, expected 130"
  grep -q '"interrupted": true' pile.out || fail "report not marked interrupted"
  grep -E '"(n|successes|interrupted)"' pile.out | head -6
  ;;
*)
  fail "unknown case $which"
  ;;
esac
echo "PASS: $which"

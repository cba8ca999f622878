#!/usr/bin/env bash
# The pile study as a campaign ("kind": "pile", docs/campaigns.md): a spec of pile and order
# files expands to a stable run list (a trial per condition and replicate, an order per order
# file and replicate); two shards with two job slots give the lines of one process (all fields
# but wall time, host and finish time); re-running finds every run finished; the report holds a
# table per study with Wilson intervals, the R table, and pile.svg a point per condition; a bad
# spec names the file, the pointer and the value.
# Usage: campaign_pile.sh ECE DATA WORKDIR
set -u
ece=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
# Small piles and a short order, so the case takes seconds: H1 with 1 and 3 balls, an order
# of 1 from 3 items.
sed 's/"balls": \[1, 5, 10, 14, 15\]/"balls": [1, 3]/' "$data/piles/h1.json" >h1.json
sed -e 's/"items": 10/"items": 3/' -e 's/"order": 4/"order": 1/' \
    -e 's/"max_attempts": 30/"max_attempts": 3/' "$data/orders/lime.json" >lime.json
cat >spec.json <<JSON
{"campaign": "pile_test", "kind": "pile", "seed": 4, "piles": ["h1.json"],
 "orders": ["lime.json"], "replicates": 2}
JSON
"$ece" campaign list spec.json >list.out 2>&1 || fail "list failed: $(cat list.out)"
grep -q "pile_test: 6 runs" list.out || fail "expected 6 runs: $(cat list.out)"
grep -q "^0  h1/N=1/r1  seed " list.out || fail "first run is not h1/N=1/r1: $(cat list.out)"
grep -q "^5  lime/order/r2  seed " list.out || fail "last run is not lime/order/r2: $(cat list.out)"
"$ece" campaign run spec.json -o one >one.out 2>&1 || fail "one process failed: $(cat one.out)"
for k in 0 1; do
  "$ece" campaign run spec.json -o sharded --shard "$k/2" --jobs 2 >/dev/null 2>&1 ||
    fail "shard $k failed"
done
strip() {
  cat "$1"/results-*.jsonl | python3 -c '
import json, sys
for line in sys.stdin:
    j = json.loads(line)
    for k in ("wall", "host", "finished"):
        j.pop(k, None)
    print(json.dumps(j, sort_keys=True))' | sort
}
if command -v python3 >/dev/null; then
  [ "$(strip one | wc -l)" -eq 6 ] || fail "one process recorded $(strip one | wc -l) runs, expected 6"
  diff <(strip one) <(strip sharded) >/dev/null || fail "shards differ from one process"
  grep -q '"commit":"' one/results-0-of-1.jsonl || fail "no commit in the lines"
fi
"$ece" campaign run spec.json -o one >again.out 2>&1 || fail "resume failed"
grep -q "skipped    6" again.out || fail "a finished run ran again: $(cat again.out)"
"$ece" campaign report sharded -o report >report.out 2>&1 || fail "report failed: $(cat report.out)"
grep -q "runs       6 of 6 recorded" report.out || fail "not 6 of 6: $(cat report.out)"
grep -q "^## h1$" report/summary.md || fail "no h1 table in summary.md"
grep -q "^| N=3 | 2 | [0-2]/2, " report/summary.md || fail "no N=3 row with a rate"
grep -q "^| lime | 2 | " report/summary.md || fail "no R row for lime"
[ -s report/pile.svg ] || fail "no pile.svg"
points=$(grep -o 'class="point"' report/pile.svg | wc -l)
[ "$points" -eq 5 ] || fail "pile.svg has $points points, expected 5 (roll, grasp x 2 conditions, R)"
ls report/*.log >/dev/null 2>&1 && fail "a pile report wrote OMPL logs"
# Bad specs: the pointer and the value.
echo '{"campaign": "x", "kind": "pile", "piles": ["h1.json"], "planners": ["cerrt"]}' >bad1.json
"$ece" campaign list bad1.json >bad1.out 2>&1 && fail "a pile spec with planners was accepted"
grep -q "bad1.json: /planners: not a field of a pile campaign" bad1.out || fail "bad1: $(cat bad1.out)"
echo '{"campaign": "x", "kind": "piles", "piles": ["h1.json"]}' >bad2.json
"$ece" campaign list bad2.json >bad2.out 2>&1 && fail "kind piles was accepted"
grep -q 'bad2.json: /kind: expected "plan" or "pile", got "piles"' bad2.out || fail "bad2: $(cat bad2.out)"
echo '{"hypothesis": "h4"}' >h4.json
echo '{"campaign": "x", "kind": "pile", "piles": ["h4.json"]}' >bad3.json
"$ece" campaign list bad3.json >bad3.out 2>&1 && fail "a bad pile file was accepted"
grep -q 'h4.json: /hypothesis: expected one of h1, h2, h2_cylinders, h3, got "h4"' bad3.out || fail "bad3: $(cat bad3.out)"
echo "PASS: campaign_pile"

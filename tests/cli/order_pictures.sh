#!/usr/bin/env bash
# `ece pile --order FILE --svg-dir DIR` draws every attempt of order 1: one file per attempt,
# well-formed XML, the same bytes for the same seed, and the same results as without pictures.
# `--order-report` turns --json results into the R table and chart.
# Usage: order_pictures.sh <ece> <data/orders dir> <work dir>
set -u
ece=$1 orders=$2 work=$3
rm -rf "$work" && mkdir -p "$work/a" "$work/b"
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
# wall_seconds is the only field that may differ between two runs
run() { "$ece" pile --order "$orders/tennis_ball.json" --orders 1 --threads 1 --seed 1 --json "$@" \
          2>/dev/null; }
run --svg-dir a > with.json || fail "run with --svg-dir"
run --svg-dir b > /dev/null || fail "second run with --svg-dir"
run > without.json || fail "run without --svg-dir"
cmp -s <(grep -v wall_seconds with.json) <(grep -v wall_seconds without.json) ||
  fail "--svg-dir changed the results"
attempts=$(sed -n 's/^ *"attempts": \([0-9]*\),*$/\1/p' with.json | head -1)
[[ -n $attempts ]] || fail "no attempts in the result"
n=$(ls a/order1_attempt*.svg 2>/dev/null | wc -l)
[[ $n -eq $attempts ]] || fail "$n pictures for $attempts attempts"
for f in a/order1_attempt*.svg; do
  if command -v xmllint >/dev/null; then
    xmllint --noout "$f" || fail "$f: not well-formed XML"
  else
    python3 -c "import sys, xml.dom.minidom as m; m.parse(sys.argv[1])" "$f" || fail "$f: not XML"
  fi
  grep -q 'before' "$f" && grep -q 'after: ' "$f" || fail "$f: lacks the before/after panels"
  cmp -s "$f" "b/${f#a/}" || fail "$f: same seed, different bytes"
done
"$ece" pile --order-report with.json --plot r.svg > report.txt || fail "--order-report"
grep -q 'tennis_ball: R = .* paper 4.65' report.txt || fail "report: $(cat report.txt)"
grep -q 'class="paper"' r.svg || fail "R chart without the paper's marker"
echo "PASS: order_pictures ($n attempts drawn)"

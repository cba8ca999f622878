#!/usr/bin/env bash
# scripts/reproduce.sh at smoke scale end to end (about a minute and a half on 2 cores): the three
# campaigns run (fig5, fig6, pile), their reports written with their plots, which check_plots.py
# matches against the reports (the pile report: its tables and pile.svg).
# Usage: reproduce_smoke.sh ECE WORKDIR
set -u
ece=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"
ECE=$ece bash "$here/../../scripts/reproduce.sh" smoke --jobs 2 -o "$work" >"$work.out" 2>&1 ||
  fail "reproduce.sh smoke failed: $(tail -5 "$work.out")"
grep -q "runs       27 of 27 recorded" "$work.out" || fail "fig5_smoke: not 27 of 27 runs"
grep -q "runs       36 of 36 recorded" "$work.out" || fail "fig6_smoke: not 36 of 36 runs"
grep -q "runs       34 of 34 recorded" "$work.out" || fail "pile_smoke: not 34 of 34 runs"
for h in h1 h2 h3; do grep -q "^## $h$" "$work/pile/report/summary.md" || fail "no $h table"; done
grep -q "^## Bin-picking orders" "$work/pile/report/summary.md" || fail "no R table"
[ -s "$work/pile/report/pile.svg" ] || fail "no pile.svg"
grep "reproduce.sh smoke:" "$work.out"
if command -v python3 >/dev/null; then
  python3 "$here/check_plots.py" "$work/fig5/report" cerrt,cet,ceet nosuccess || fail "fig5 plots"
  python3 "$here/check_plots.py" "$work/fig6/report" cerrt,cet,ceet,concerrt,concet,conceet success ||
    fail "fig6 plots"
else
  for f in fig5/report/time.svg fig6/report/time.svg fig6/report/success.svg; do
    [ -s "$work/$f" ] || fail "no $f"
  done
fi
echo "PASS: reproduce_smoke"

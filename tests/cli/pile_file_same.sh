#!/usr/bin/env bash
# The bundled pile files (data/piles/) give the same results as the flags they replace, flags
# given beside a file override it, and the file's strategy reaches the trials.
# Usage: pile_file_same.sh <ece> <data/piles dir> <work dir>
set -u
ece=$1 piles=$2 work=$3
mkdir -p "$work"
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
# wall_seconds is the only field that may differ between two runs
run() { "$ece" pile "$@" --json 2>/dev/null | grep -v wall_seconds; }

for h in h1 h2 h2_cylinders h3; do
  run "$piles/$h.json" --trials 1 --only 0 > file_$h.json || fail "$h: file run"
  run --hypothesis "$h" --trials 1 --only 0 > flags_$h.json || fail "$h: flag run"
  cmp -s file_$h.json flags_$h.json || fail "$h: file and flags differ"
  grep -q '"per_trial"' file_$h.json || fail "$h: no trial in the output"
done
run "$piles/h2.json" --trials 1 --only 1 --seed 5 > file_seed.json || fail "seed override run"
run --hypothesis h2 --trials 1 --only 1 --seed 5 > flags_seed.json || fail "seed flag run"
cmp -s file_seed.json flags_seed.json || fail "--seed beside a file is not applied"
run "$piles/h2.json" --trials 1 --only 1 > file_seed1.json || fail "seed-1 run"
cmp -s file_seed.json file_seed1.json && fail "--seed 5 gave the seed-1 result"
sed 's/"slide": 0.3/"slide": 0.02/' "$piles/h2.json" > short_slide.json
run short_slide.json --trials 1 --only 0 > short.json || fail "short slide run"
cmp -s short.json file_h2.json && fail "the file's strategy/slide did not reach the trial"
# The strategy as data (strategy_file.hpp): h1.json and h3.json above carry the paper's sequence
# written out; a strategy file gives the parameter form's bytes, for a study and for an order.
run "$piles/h2.json" --strategy "$piles/strategy_paper.json" --trials 1 --only 0 > strat_h2.json ||
  fail "strategy file run"
cmp -s strat_h2.json file_h2.json || fail "strategy_paper.json differs from the parameter form"
orders=$piles/../orders
"$ece" pile --order "$orders/tennis_ball.json" --orders 1 --threads 1 --json 2>/dev/null |
  grep -v wall_seconds > order_params.json || fail "order run"
"$ece" pile --order "$orders/tennis_ball.json" --orders 1 --threads 1 --json \
  --strategy "$piles/strategy_paper.json" 2>/dev/null | grep -v wall_seconds > order_seq.json ||
  fail "order run with a strategy file"
cmp -s order_params.json order_seq.json || fail "an order's sequence differs from its parameters"
# A variant changes what it should: strategy_low_force.json's pushes stop at a contact force
# of 1 N here instead of 3 N. These trials' peaks lie between 1.4 and 3.1 N whichever compiler
# built ece (a pile's trajectory is chaotic, so g++ and clang builds reach different ones); 1 N
# is met by both, so the pushes stop on force, earlier than the paper's 17 N allows.
sed 's/"force": 3.0/"force": 1.0/g' "$piles/strategy_low_force.json" > force_1N.json
grep -q '"force": 1.0' force_1N.json || fail "the 1 N variant was not written"
run --hypothesis h2 --trials 2 --only 0 --seed 3 > paper_force.json || fail "paper force run"
run --hypothesis h2 --trials 2 --only 0 --seed 3 --strategy force_1N.json \
  > low_force.json || fail "low-force run"
cmp -s paper_force.json low_force.json && fail "the low-force sequence changed nothing"
grep -q '"stop": "force"' low_force.json || fail "the low-force push did not stop on force"
echo "PASS: pile_file_same"

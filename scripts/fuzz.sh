#!/usr/bin/env bash
# Builds the libFuzzer targets of the loaders (tests/fuzz, -DECE_FUZZ=ON, clang) and runs each
# on a copy of its seed corpus with the format dictionary (docs/fuzzing.md). Fails on any crash,
# sanitizer report, leak or timeout, and prints each target's executions, exec/s, cov and ft.
#
#   bash scripts/fuzz.sh                          # CI: 10^5 executions per target, <= 60 s each
#   bash scripts/fuzz.sh --runs 0 --time 3600     # a developer's hour per target (0: no cap)
#   bash scripts/fuzz.sh --time 600 scene plan    # only these targets
#   bash scripts/fuzz.sh --keep DIR               # keep the grown corpora and any crash in DIR
#
# Options: --build DIR (default build-fuzz), --runs N (default 100000), --time S (default 60),
# --jobs J (targets run side by side; default nproc), --keep DIR (default: a temporary dir).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-fuzz runs=100000 time=60 jobs=$(nproc) keep=""
targets=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --time) time=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[[ ${#targets[@]} -gt 0 ]] || targets=(problem scene plan policy execute)
# Longest input (bytes) per target: the seeds fit with room to grow; longer inputs only slow the
# search (plans carry beliefs and the execute target simulates every step).
declare -A max_len=([problem]=3072 [scene]=4096 [plan]=8192 [policy]=8192 [execute]=4096)

command -v clang++ >/dev/null || { apt-get update -qq && apt-get install -y -qq clang; }
if [[ ! -f $build/CMakeCache.txt ]]; then
  # -O2 with line tables: the sanitizer build's choice (docs/building.md); stacks name lines.
  cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" -DECE_FUZZ=ON \
    -DECE_BUILD_TESTS=OFF -DECE_BUILD_BENCH=OFF -DECE_BUILD_EXAMPLES=OFF -DECE_WITH_PEERS=OFF
fi
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

work=${keep:-$(mktemp -d)}
mkdir -p "$work"
run_one() {  # <target>: fuzz a copy of the seeds; the log and any artifact stay in $work/<target>
  local t=$1 dir=$work/$1
  rm -rf "$dir" && mkdir -p "$dir/corpus" "$dir/artifacts"
  cp tests/fuzz/corpus/"$t"/* "$dir/corpus/"
  local rc=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/fuzz/fuzz_$t" "$dir/corpus" -dict=tests/fuzz/ece.dict -runs="$runs" \
    -max_total_time="$time" -max_len="${max_len[$t]}" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/" >"$dir/log" 2>&1 || rc=$?
  echo "$rc" >"$dir/rc"
}
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [[ $running -ge $jobs ]]; then wait -n; running=$((running - 1)); fi
done
wait

status=0
printf '%-8s %10s %8s %6s %6s %s\n' target execs exec/s cov ft result
for t in "${targets[@]}"; do
  dir=$work/$t log=$work/$t/log
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  result=ok
  if [[ $(cat "$dir/rc") != 0 ]]; then
    result="FAILED: $(ls "$dir/artifacts" | tr '\n' ' ')"
    status=1
  elif [[ $runs -gt 0 && ${execs:-0} -lt $runs ]]; then
    result="time cap after ${execs:-0} of $runs executions"
  fi
  printf '%-8s %10s %8s %6s %6s %s\n' "$t" "${execs:-?}" "${speed:-?}" "${cov:-?}" "${ft:-?}" \
    "$result"
done
for t in "${targets[@]}"; do
  if [[ $(cat "$work/$t/rc") != 0 ]]; then
    echo "=== $t: $work/$t/log (last 60 lines); reproduce: $build/fuzz/fuzz_$t <artifact>"
    tail -60 "$work/$t/log"
  fi
done
[[ -n $keep ]] || [[ $status != 0 ]] || rm -rf "$work"
exit $status

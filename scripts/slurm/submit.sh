#!/usr/bin/env bash
# Submits an ece campaign to Slurm: an array of N shards and a report job that runs when all of
# them have succeeded (docs/slurm.md).
#
#   scripts/slurm/submit.sh SPEC OUTDIR [--shards N] [--cpus C] [--time T] [--partition P]
#                           [--account A] [--mem M] [--throttle K] [--ece PATH] [--wait]
#                           [-- SBATCH_ARGS...]
#
#   OUTDIR/results/   the shards' results-K-of-N.jsonl and campaign.json (one shared directory)
#   OUTDIR/report/    summary.md, report.json, OMPL benchmark logs (the report job)
#   OUTDIR/logs/      Slurm's stdout/stderr: array-<job>_<task>.out, report-<job>.out
#
# OUTDIR must be on a file system every node sees. To resume after a time limit, a failed node
# or scancel, run the same command again: every shard skips the runs already in OUTDIR/results,
# so only the missing ones run. The shard count may differ between submissions.
#
# Defaults come from the environment, then from the options:
#   ECE (the ece binary; else `ece` on PATH), ECE_SLURM_SHARDS (4), ECE_SLURM_CPUS (1, the job
#   slots per shard), ECE_SLURM_TIME (per shard, e.g. 04:00:00), ECE_SLURM_PARTITION,
#   ECE_SLURM_ACCOUNT, ECE_SLURM_MEM (per shard, e.g. 2G).
# --throttle K runs at most K shards at once (--array=0-(N-1)%K). --wait returns when the report
# job has ended, with its exit status (CI uses it). SBATCH_ARGS go to both submissions.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

usage() { sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 2 ] || usage
spec=$1 outdir=$2
shift 2
shards=${ECE_SLURM_SHARDS:-4} cpus=${ECE_SLURM_CPUS:-1} time=${ECE_SLURM_TIME:-}
partition=${ECE_SLURM_PARTITION:-} account=${ECE_SLURM_ACCOUNT:-} mem=${ECE_SLURM_MEM:-}
ece=${ECE:-} throttle='' wait=0 extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --shards) shards=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --time) time=$2; shift 2 ;;
    --partition) partition=$2; shift 2 ;;
    --account) account=$2; shift 2 ;;
    --mem) mem=$2; shift 2 ;;
    --throttle) throttle=$2; shift 2 ;;
    --ece) ece=$2; shift 2 ;;
    --wait) wait=1; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "submit.sh: unknown option $1" >&2; usage ;;
  esac
done
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --shards must be a positive integer" >&2; exit 2; }
[[ $cpus =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --cpus must be a positive integer" >&2; exit 2; }

# The jobs run elsewhere and in another directory: pass every path absolute.
[ -n "$ece" ] || ece=$(command -v ece) || { echo "submit.sh: no ece on PATH; set ECE or --ece" >&2; exit 2; }
ece=$(realpath "$ece")
[ -x "$ece" ] || { echo "submit.sh: $ece is not executable" >&2; exit 2; }
spec=$(realpath "$spec")
mkdir -p "$outdir/results" "$outdir/logs"
outdir=$(realpath "$outdir")

# Check the spec here, before anything queues: a typo should not cost a wait for the scheduler.
runs=$("$ece" campaign list "$spec" | sed -nE '1s/.*: ([0-9]+) runs.*/\1/p')
[ -n "$runs" ] || { echo "submit.sh: ece campaign list $spec failed" >&2; exit 2; }

common=(--parsable --chdir="$outdir")
[ -n "$partition" ] && common+=(--partition="$partition")
[ -n "$account" ] && common+=(--account="$account")
common+=("${extra[@]}")
shard_opts=(--cpus-per-task="$cpus")
[ -n "$time" ] && shard_opts+=(--time="$time")
[ -n "$mem" ] && shard_opts+=(--mem="$mem")

array="0-$((shards - 1))${throttle:+%$throttle}"
# BASE 0 with --array=0-(N-1): array task id = shard index (campaign_array.sbatch's header).
array_job=$(sbatch "${common[@]}" "${shard_opts[@]}" --array="$array" \
  --output="$outdir/logs/array-%A_%a.out" \
  "$here/campaign_array.sbatch" "$ece" "$spec" "$outdir/results" "$shards" 0)
array_job=${array_job%%;*}  # --parsable prints "id" or "id;cluster"
echo "campaign $(basename "$spec"): $runs runs in $shards shards, array job $array_job ($array)"

# afterok: only when every shard exited 0. --kill-on-invalid-dep: if one failed, the report job
# is cancelled instead of pending forever; resubmitting this command then resumes.
report_opts=(--dependency="afterok:$array_job" --kill-on-invalid-dep=yes
  --output="$outdir/logs/report-%j.out")
[ "$wait" -eq 1 ] && report_opts+=(--wait)
set +e
report_job=$(sbatch "${common[@]}" "${report_opts[@]}" \
  "$here/campaign_report.sbatch" "$ece" "$outdir/results" "$outdir/report")
status=$?
set -e
report_job=${report_job%%;*}
# sbatch --wait exits 0 for a job cancelled before it started (a shard failed, so afterok can
# never hold): a report job that ran has its log, one that did not has none.
if [ "$wait" -eq 1 ] && [ "$status" -eq 0 ] && [ ! -e "$outdir/logs/report-$report_job.out" ]; then
  echo "submit.sh: report job $report_job never ran: a shard failed (see $outdir/logs/array-${array_job}_*.out);" \
    "resubmit this command to resume" >&2
  status=1
fi
echo "report job ${report_job:-?} (afterok:$array_job) -> $outdir/report"
if [ "$wait" -eq 1 ]; then
  echo "logs in $outdir/logs"
else
  echo "logs in $outdir/logs; squeue -j $array_job,${report_job:-?} shows them queued"
fi
exit "$status"

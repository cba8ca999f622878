#!/usr/bin/env bash
# One Slurm array task = one shard of an ece campaign (docs/slurm.md).
#
#   sbatch --array=0-7 campaign_array.sbatch ECE SPEC RESULTS [N [BASE]]
#
# Task SLURM_ARRAY_TASK_ID runs `ece campaign run SPEC -o RESULTS --shard K/N` with
# K = SLURM_ARRAY_TASK_ID - BASE. `--shard` counts from 0 (0 <= K < N), Slurm's ids from whatever
# --array says, so:
#   * N and BASE given (scripts/slurm/submit.sh passes N and BASE=0 with --array=0-(N-1)): the
#     mapping is fixed, and a resubmission of only some ids (--array=2,5) still runs shards 2 and 5;
#   * not given: N = SLURM_ARRAY_TASK_COUNT and BASE = SLURM_ARRAY_TASK_MIN, which is right for any
#     contiguous step-1 array (--array=0-3 and --array=1-4 both give shards 0..3); anything else
#     (a list, a step) is refused, since it would silently skip or repeat shards.
# All tasks append to their own RESULTS/results-K-of-N.jsonl in one shared directory; finished
# runs are skipped, so resubmitting the same array resumes.
#
# Cluster defaults; submit.sh's options override these on the command line.
#SBATCH --job-name=ece-campaign
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
# A partition or account, if your site needs one:
##SBATCH --partition=normal
##SBATCH --account=myproject
set -euo pipefail

# Site software. `ece` is passed as an absolute path (a build on a shared file system, or an
# installed prefix); if it comes from a module instead, load it here and pass `ece` as ECE.
# module purge
# module load gcc/13 eigen/3.4 ece/1.0

[ $# -ge 3 ] || { echo "usage: sbatch --array=... $0 ECE SPEC RESULTS [N [BASE]]" >&2; exit 2; }
ece=$1 spec=$2 results=$3
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=...}"

if [ $# -ge 4 ]; then
  count=$4 base=${5:-0}
else
  count=${SLURM_ARRAY_TASK_COUNT:?needs Slurm >= 18 or an explicit N}
  base=${SLURM_ARRAY_TASK_MIN:?} step=${SLURM_ARRAY_TASK_STEP:-1}
  if [ "$step" -ne 1 ] || [ $((SLURM_ARRAY_TASK_MAX - base + 1)) -ne "$count" ]; then
    echo "array ${base}-${SLURM_ARRAY_TASK_MAX}:${step} with $count tasks is not contiguous;" \
      "pass N and BASE (e.g. via scripts/slurm/submit.sh)" >&2
    exit 2
  fi
fi
shard=$((SLURM_ARRAY_TASK_ID - base))
if [ "$shard" -lt 0 ] || [ "$shard" -ge "$count" ]; then
  echo "array task $SLURM_ARRAY_TASK_ID gives shard $shard, outside 0..$((count - 1))" >&2
  exit 2
fi

# One job slot per allocated CPU; the runs are independent and single-threaded.
jobs=${SLURM_CPUS_PER_TASK:-1}
echo "ece campaign: task ${SLURM_ARRAY_JOB_ID:-?}_${SLURM_ARRAY_TASK_ID} on $(hostname)," \
  "shard $shard/$count, $jobs job(s), results in $results"
# exec: scancel's SIGTERM reaches ece itself, which stops cleanly (runs in flight are not
# recorded and run again on resubmission) and exits 130.
exec "$ece" campaign run "$spec" -o "$results" --shard "$shard/$count" --jobs "$jobs"

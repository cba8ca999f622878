#!/usr/bin/env bash
# Merges the shards of an ece campaign into one report (docs/slurm.md). submit.sh queues it with
# --dependency=afterok:<array job>, so it starts once every shard has finished successfully.
#
#   sbatch campaign_report.sbatch ECE RESULTS REPORT
#
# Writes REPORT/summary.md, REPORT/report.json and the OMPL benchmark logs. Fails (exit 3) after
# writing them if some runs of the spec are missing, so an incomplete campaign never looks done.
#SBATCH --job-name=ece-report
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
##SBATCH --partition=normal
##SBATCH --account=myproject
set -euo pipefail

# Site software, as in campaign_array.sbatch.
# module purge
# module load gcc/13 eigen/3.4 ece/1.0

[ $# -eq 3 ] || { echo "usage: sbatch $0 ECE RESULTS REPORT" >&2; exit 2; }
ece=$1 results=$2 report=$3

out=$("$ece" campaign report "$results" -o "$report")
printf '%s\n' "$out"
# `ece campaign report` prints "runs       R of E recorded"; R < E means a shard lost runs.
read -r recorded expected < <(printf '%s\n' "$out" | sed -nE 's/^runs +([0-9]+) of ([0-9]+) recorded.*/\1 \2/p')
if [ -z "${recorded:-}" ] || [ "$recorded" -ne "$expected" ]; then
  echo "ece campaign report: ${recorded:-?} of ${expected:-?} runs recorded; resubmit the array" \
    "(finished runs are skipped) and then this job" >&2
  exit 3
fi

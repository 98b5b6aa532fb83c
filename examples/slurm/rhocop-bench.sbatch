#!/bin/bash
# One rhocop bench mission per task of a Slurm job array (docs/benchmarks.md).
#
#   rhocop bench --suite maps --seeds 5 --threads 1 --out "$PWD/bench-maps" --list > maps.jobs
#   sbatch --array=1-$(wc -l < maps.jobs) examples/slurm/rhocop-bench.sbatch maps.jobs
#   rhocop bench --collect "$PWD/bench-maps"       # once every task has ended
#
# Task K runs line K of the list: `rhocop bench ... --job K` with absolute
# paths, writing its own record into the bench's folder, which every node
# must see (a shared file system). Give --threads the --cpus-per-task below.
#SBATCH --job-name=rhocop-bench
#SBATCH --cpus-per-task=1
#SBATCH --output=rhocop-bench-%A_%a.out
set -euo pipefail

list=${1:?usage: sbatch --array=1-N rhocop-bench.sbatch JOBS_FILE (from rhocop bench --list)}
task=${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=1-N}
command=$(sed -n "${task}p" "$list")
if [[ -z $command ]]; then
  echo "rhocop-bench: $list has no line $task" >&2
  exit 1
fi
exec bash -c "$command"

#!/bin/bash
# A TerrLab Monte Carlo campaign as a Slurm job array: array task K of N runs slice K of the seeds
# (`terrlab montecarlo --shard K/N`) into OUT/shard-K; `terrlab montecarlo merge` then builds the campaign
# (campaign.json, ensemble_*.csv, campaign.html) in OUT/campaign, the same as one machine running every seed
# (wall-clock figures aside).
#
#   jid=$(sbatch --parsable --array=1-8 scenarios/cluster/montecarlo_array.sbatch scenarios/default.yaml 100 /shared/mc1)
#   sbatch --dependency=afterok:$jid --wrap "terrlab montecarlo merge /shared/mc1/shard-* --out /shared/mc1/campaign"
#
# Arguments: SCENARIO RUNS OUT [montecarlo options, e.g. --first-seed 1 --set duration_s=300].
# The array's size is the number of shards (any --array=1-N; each task takes its index). OUT must be on a
# filesystem every node sees, and the scenario's files (DTMs) at the same paths. TERRLAB names the terrlab
# executable (default: terrlab on PATH, e.g. build/release/bin of a checkout on the shared filesystem).
# Each task runs its seeds as many at a time as Slurm gives it CPUs (SLURM_CPUS_PER_TASK), each run pinned to
# one of them (docs/MONTE_CARLO.md, throughput on one machine); every run claims its own DDS domain on its node.
#SBATCH --job-name=terrlab-mc
#SBATCH --cpus-per-task=2
#SBATCH --output=terrlab-mc-%A_%a.out
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=1-N $0 SCENARIO RUNS OUT [terrlab montecarlo options]" >&2
  exit 2
fi
scenario="$1" runs="$2" out="$3"
shift 3
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
n="${SLURM_ARRAY_TASK_COUNT:-1}"
jobs="${SLURM_CPUS_PER_TASK:-2}"   # one run per CPU, each pinned to a CPU of its own
exec "${TERRLAB:-terrlab}" montecarlo "$scenario" --runs "$runs" --shard "$k/$n" --jobs "$jobs" \
  --out "$out/shard-$k" "$@"

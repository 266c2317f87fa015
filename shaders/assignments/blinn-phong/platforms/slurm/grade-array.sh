#!/usr/bin/env bash
# Regrade a whole course on a Slurm cluster: `sbatch grade-array.sh` runs 16 tasks, each
# grading every 16th submission (in name order) on 2 cores. Then join them:
#   sbatch --dependency=afterok:<job id> --wrap "pipette grade --merge results/shard-* --out scores.csv"
#SBATCH --job-name=grade-blinn-phong
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=00:30:00
set -euo pipefail
ASSIGNMENT=${ASSIGNMENT:-blinn-phong}
SUBMISSIONS=${SUBMISSIONS:-submissions}
COUNT=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
pipette grade "$ASSIGNMENT" --submissions "$SUBMISSIONS" --jobs "${SLURM_CPUS_PER_TASK:-2}" \
  --shard "$SLURM_ARRAY_TASK_ID/$COUNT" --out "results/shard-$SLURM_ARRAY_TASK_ID"

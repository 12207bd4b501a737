#!/usr/bin/env bash
# Slurm job array: the 30 evaluation games of one checkpoint, one game per array task.
# Submit from the project folder (on a file system all nodes share), one array per N:
#   for N in 0 5 10 30 50; do sbatch --export=ALL,RUN=runs/default,N=$N src/experiment/cluster/eval_array.sbatch; done
#SBATCH --job-name=passgrad-eval
#SBATCH --array=1-30
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
: "${RUN:?set RUN, e.g. --export=ALL,RUN=runs/default,N=10}" "${N:?set N}"
cd "${SLURM_SUBMIT_DIR:-.}"
exec src/experiment/cluster/eval_game.sh "$RUN" "$N" "$SLURM_ARRAY_TASK_ID"

#!/usr/bin/env bash
# The robust-gait recipe study of docs/recipe.md: which training configuration (optimizer, budget,
# number of training robots, fold, distance floor) gives gaits that walk on robots they never saw.
# Every campaign is then walked on the same 50 held-out robots (`gaitopt transfer`), and
# examples/recipe_table.py gathers one table. Resumable: rerun the same command and finished runs
# and transferred walks are skipped. About 40 minutes of both cores (300,000 walks).
#
#   examples/recipe_study.sh [OUT]          (default campaigns/recipe; GAITOPT=path/to/gaitopt)
set -euo pipefail
cd "$(dirname "$0")/.."
G="${GAITOPT:-build/gaitopt}"
OUT="${1:-campaigns/recipe}"
SEEDS=5
HELDOUT=50
THREADS="${THREADS:-2}"
mkdir -p "$OUT"

# The training objective of every stage: the robust mean over K robots with a 5 cm floor, unless
# the stage varies it.
robust() { echo --set "objective.robust=${1}" --set "objective.instances=${2}" --set "objective.min_distance=${3}"; }

campaign() {  # NAME compare-options...
  local name="$1"; shift
  "$G" compare --seeds "$SEEDS" --threads "$THREADS" --quiet --out "$OUT/$name" "$@"
  "$G" transfer "$OUT/$name" --instances "$HELDOUT" --threads "$THREADS" >/dev/null
}

sweep() {  # NAME sweep-options...
  local name="$1"; shift
  "$G" sweep --seeds "$SEEDS" --threads "$THREADS" --quiet --out "$OUT/$name" "$@"
  for d in "$OUT/$name"/*/; do
    "$G" transfer "$d" --instances "$HELDOUT" --threads "$THREADS" >/dev/null
  done
}

LEADERS=ssga,cmaes,xnes,corners,pagmo.xnes
PAIR=corners,pagmo.xnes

# 1. The optimizer, at 200 and 1,000 evaluations (4 robots: 800 and 4,000 walks per run).
campaign optimizers --optimizers "$LEADERS" --budget 200 $(robust mean 4 0.05)
campaign optimizers-1000 --optimizers ssga,corners,pagmo.xnes --budget 1000 $(robust mean 4 0.05)

# 2. The number of training robots at an equal cost of 1,600 walks per run (K x evaluations).
for k in 1 2 4 8 16; do
  campaign "robots-$k" --optimizers "$PAIR" --budget $((1600 / k)) $(robust mean "$k" 0.05)
done

# 3. The fold over 8 robots (200 evaluations, 1,600 walks): the mean is robots-8 above.
sweep folds --param objective.robust --values cvar:0.5,cvar:0.25,worst --optimizers "$PAIR" \
  --budget 200 --set objective.instances=8 --set objective.min_distance=0.05

# 4. The distance floor (4 robots, 200 evaluations): 5 cm is the optimizers campaign.
sweep floors --param objective.min_distance --values 0,0.08,0.1,0.13 --optimizers "$PAIR" \
  --budget 200 --set objective.robust=mean --set objective.instances=4

/usr/bin/python3 examples/recipe_table.py "$OUT" --csv "$OUT/recipe.csv"

#!/usr/bin/env bash
# `transfer` of one small gait campaign alone and under `mpirun -n RANKS` (each on its own copy):
# the same transfer.csv, summaries, statistics and printed table.
# Usage: same_transfer.sh GAITOPT WORK RANKS
set -euo pipefail
gaitopt=$1 work=$2 ranks=$3
here=$(cd "$(dirname "$0")" && pwd)
fast=(--set sim.step_time=0.1 --set sim.settle_time=0.1)
rm -rf "$work" && mkdir -p "$work/alone" "$work/mpi"
(cd "$work/alone" && "$gaitopt" compare --optimizers random,cmaes --budget 6 --seeds 2 "${fast[@]}" --quiet --out c)
cp -r "$work/alone/c" "$work/mpi/c"
(cd "$work/alone" && "$gaitopt" transfer c --instances 5 --threads 1 > stdout.txt)
(cd "$work/mpi" && mpirun --allow-run-as-root --oversubscribe -n "$ranks" "$gaitopt" transfer c --instances 5 --threads 1 > stdout.txt)
[ "$(wc -l < "$work/mpi/c/transfer.csv")" -eq 25 ] || { echo "expected 4 runs x 6 robots in transfer.csv"; exit 1; }
diff "$work/alone/stdout.txt" "$work/mpi/stdout.txt"
/usr/bin/python3 "$here/same_records.py" "$work/alone/c" "$work/mpi/c"

#!/usr/bin/env bash
# `evaluate --stdin` under `mpirun -n RANKS` answers the same lines in the same order as alone
# (rank 0 reads and answers; the other ranks wait and end with it).
# Usage: same_stdin.sh GAITOPT WORK RANKS
set -euo pipefail
gaitopt=$1 work=$2 ranks=$3
rm -rf "$work" && mkdir -p "$work"
/usr/bin/python3 - > "$work/in.txt" <<'PY'
import random
random.seed(7)
for _ in range(6):
    print(" ".join(f"{random.random():.6f}" for _ in range(65)))
PY
args=(evaluate --stdin --threads 2 --set sim.step_time=0.1 --set sim.settle_time=0.1)
"$gaitopt" "${args[@]}" < "$work/in.txt" > "$work/alone.txt"
mpirun --allow-run-as-root --oversubscribe -n "$ranks" "$gaitopt" "${args[@]}" < "$work/in.txt" > "$work/mpi.txt"
[ "$(wc -l < "$work/alone.txt")" -eq 6 ] || { echo "expected 6 answers alone"; exit 1; }
diff "$work/alone.txt" "$work/mpi.txt"

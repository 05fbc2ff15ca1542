#!/usr/bin/env bash
# Ranks with other options or another binary are refused with a message naming the rank, and
# nothing is written. Usage: mismatch.sh GAITOPT WORK
set -uo pipefail
gaitopt=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
mpi=(mpirun --allow-run-as-root --oversubscribe)
args=(compare --objective sphere --seeds 1 --quiet --out c)
"${mpi[@]}" -n 1 "$gaitopt" "${args[@]}" --budget 10 : -n 1 "$gaitopt" "${args[@]}" --budget 11 \
  > options.txt 2>&1 && { echo "other options were accepted"; exit 1; }
grep -q "rank 1 was started with other options than rank 0" options.txt || { cat options.txt; exit 1; }
cp "$gaitopt" other && printf 'x' >> other
"${mpi[@]}" -n 1 "$gaitopt" "${args[@]}" --budget 10 : -n 1 ./other "${args[@]}" --budget 10 \
  > binary.txt 2>&1 && { echo "another binary was accepted"; exit 1; }
grep -q "rank 1 runs a different gaitopt binary than rank 0" binary.txt || { cat binary.txt; exit 1; }
[ ! -e c ] || { echo "a refused job wrote c"; exit 1; }
echo "both refused"

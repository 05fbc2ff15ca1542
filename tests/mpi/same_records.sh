#!/usr/bin/env bash
# Runs one gaitopt command alone and under `mpirun -n RANKS` (each in its own folder, same
# relative --out) and checks that the records are identical apart from times and sessions.
# Usage: same_records.sh GAITOPT WORK RANKS -- gaitopt arguments (with --out c)
set -euo pipefail
gaitopt=$1 work=$2 ranks=$3
shift 4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work/alone" "$work/mpi"
(cd "$work/alone" && "$gaitopt" "$@" > stdout.txt)
(cd "$work/mpi" && mpirun --allow-run-as-root --oversubscribe -n "$ranks" "$gaitopt" "$@" > stdout.txt)
grep -q '"ranks": '"$ranks" "$work/mpi/c/manifest.json" || { echo "manifest.json does not record $ranks ranks"; exit 1; }
/usr/bin/python3 "$here/same_records.py" "$work/alone/c" "$work/mpi/c"

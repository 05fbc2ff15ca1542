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
if [ -f "$work/mpi/c/manifest.json" ]; then
  # A campaign: its sessions record the ranks (its printed summary holds wall times).
  grep -q '"ranks": '"$ranks" "$work/mpi/c/manifest.json" || { echo "manifest.json does not record $ranks ranks"; exit 1; }
else
  # Other commands print the same lines too.
  diff "$work/alone/stdout.txt" "$work/mpi/stdout.txt"
fi
/usr/bin/python3 "$here/same_records.py" "$work/alone/c" "$work/mpi/c"

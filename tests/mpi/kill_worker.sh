#!/usr/bin/env bash
# kill -9 of worker rank 1 mid-campaign: gaitopt's own message names the rank and prints the
# command that resumes, the job ends; that command without MPI then finishes the campaign with the
# records of an uninterrupted one.
# Usage: kill_worker.sh GAITOPT WORK
set -uo pipefail
gaitopt=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
args=(compare --optimizers cmaes,ssga --budget 60 --seeds 3 --set sim.step_time=0.1 --out c --quiet --threads 1)
rm -rf "$work" && mkdir -p "$work/ref" "$work/killed"
(cd "$work/ref" && "$gaitopt" "${args[@]}" > stdout.txt) || exit 1
cd "$work/killed"
mpirun --allow-run-as-root --oversubscribe -n 2 "$gaitopt" "${args[@]}" > mpirun.txt 2>&1 &
launcher=$!
# Waits for the first finished run, then kills the process of rank 1.
for _ in $(seq 600); do
  compgen -G "c/runs/*/*/run.json" > /dev/null && break
  sleep 0.05
done
victim=""
for pid in $(pgrep -P "$launcher"); do
  if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then victim=$pid; fi
done
[ -n "$victim" ] || { echo "no process of rank 1 found"; kill "$launcher"; exit 1; }
kill -9 "$victim"
wait "$launcher" && { echo "mpirun succeeded although rank 1 was killed"; exit 1; }
grep -q "^gaitopt: error: rank 1 (pid $victim on .*) ended unexpectedly" mpirun.txt ||
  { echo "no message of gaitopt names rank 1 and its pid:"; cat mpirun.txt; exit 1; }
grep -qE "^  [^ ]*gaitopt compare --optimizers cmaes,ssga --budget 60 --seeds 3 .*--threads 1\$" mpirun.txt ||
  { echo "gaitopt printed no command that resumes:"; cat mpirun.txt; exit 1; }
done_runs=$(compgen -G "c/runs/*/*/run.json" | wc -l)
[ "$done_runs" -lt 6 ] || { echo "the campaign finished before the kill"; exit 1; }
echo "killed rank 1 (pid $victim) after $done_runs of 6 runs"
"$gaitopt" "${args[@]}" > resumed.txt || exit 1
/usr/bin/python3 "$here/same_records.py" "$work/ref/c" "$work/killed/c"

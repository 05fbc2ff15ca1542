#!/usr/bin/env bash
# kill -9 of a worker rank mid-campaign: gaitopt's own message names the rank and prints the
# command that resumes.
#   default: mpirun -n 2, rank 1 killed; mpirun ends the job; the printed command without MPI
#            then finishes the campaign with the records of an uninterrupted one.
#   recover: mpirun -n 3 --mca orte_enable_recovery 1, rank 2 killed; the job goes on without it
#            (its points handed to the other workers) and ends with those same records. Not in
#            CTest: in 1 of 9 runs here the job did not exit after the campaign was complete.
# Usage: kill_worker.sh GAITOPT WORK [recover]
set -uo pipefail
gaitopt=$1 work=$2 mode=${3:-default}
here=$(cd "$(dirname "$0")" && pwd)
args=(compare --optimizers cmaes,ssga --budget 120 --seeds 3 --set sim.step_time=0.1 --out c --quiet --threads 1)
mpi=(mpirun --allow-run-as-root --oversubscribe -n 2)
victim_rank=1
if [ "$mode" = recover ]; then
  mpi=(mpirun --allow-run-as-root --oversubscribe --mca orte_enable_recovery 1 -n 3)
  victim_rank=2
fi
rm -rf "$work" && mkdir -p "$work/ref" "$work/killed"
(cd "$work/ref" && "$gaitopt" "${args[@]}" > stdout.txt) || exit 1
cd "$work/killed"
"${mpi[@]}" "$gaitopt" "${args[@]}" > mpirun.txt 2>&1 &
launcher=$!
# Waits for the campaign to start (its manifest) and half a second of work, then kills the
# process of the victim rank. (Not "the first finished run": the pool keeps every run in flight
# at once, so on an idle machine all six finish within milliseconds of each other.)
for _ in $(seq 600); do
  [ -e c/manifest.json ] && break
  sleep 0.05
done
sleep 0.5
victim=""
for pid in $(pgrep -P "$launcher"); do
  if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$victim_rank"; then victim=$pid; fi
done
[ -n "$victim" ] || { echo "no process of rank $victim_rank found"; kill "$launcher"; exit 1; }
kill -9 "$victim"
wait "$launcher"
status=$?
grep -q "^gaitopt: error: rank $victim_rank (pid $victim on .*) ended unexpectedly" mpirun.txt ||
  { echo "no message of gaitopt names rank $victim_rank and its pid:"; cat mpirun.txt; exit 1; }
grep -qE "^  [^ ]*gaitopt compare --optimizers cmaes,ssga --budget ${args[4]} --seeds 3 .*--threads 1\$" mpirun.txt ||
  { echo "gaitopt printed no command that resumes:"; cat mpirun.txt; exit 1; }
done_runs=$(compgen -G "c/runs/*/*/run.json" | wc -l)
if [ "$mode" = recover ]; then
  [ "$status" -eq 0 ] || { echo "the job did not go on without rank 2 (exit $status):"; cat mpirun.txt; exit 1; }
  echo "killed rank 2 (pid $victim); the job went on and recorded $done_runs of 6 runs"
else
  [ "$status" -ne 0 ] || { echo "mpirun succeeded although rank 1 was killed"; exit 1; }
  [ "$done_runs" -lt 6 ] || { echo "the campaign finished before the kill"; exit 1; }
  echo "killed rank 1 (pid $victim) after $done_runs of 6 runs"
  "$gaitopt" "${args[@]}" > resumed.txt || exit 1
fi
/usr/bin/python3 "$here/same_records.py" "$work/ref/c" "$work/killed/c"

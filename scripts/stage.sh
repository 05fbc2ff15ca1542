# Sourced by test.sh and hardening.sh: stage NAME command... runs the command and prints
# "stage NAME: N s", its wall time.
stage() {  # stage NAME command...: runs the command and prints its wall time
  local name="$1" start=$SECONDS
  shift
  echo "==> stage $name" >&2
  "$@"
  echo "stage $name: $((SECONDS - start)) s" >&2
}

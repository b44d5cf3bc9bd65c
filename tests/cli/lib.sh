# Helpers for the CLI end-to-end tests: each test script gets the CLI path and a scratch folder.
set -uo pipefail
CLI=$1
WORK=$2
rm -rf "$WORK" && mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# expect_exit CODE PATTERN -- command…: runs it, checks the exit code and that stderr matches PATTERN.
expect_exit() {
  local code=$1 pattern=$2
  shift 3
  "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
  local got=$?
  [[ $got == "$code" ]] || fail "'$*' exited $got, expected $code; stderr: $(cat "$WORK/err.txt")"
  grep -Eq -- "$pattern" "$WORK/err.txt" || fail "'$*' stderr does not match /$pattern/: $(cat "$WORK/err.txt")"
}
finish() {
  if ((failures > 0)); then
    echo "$failures check(s) failed" >&2
    exit 1
  fi
  echo "all checks passed"
}
# A tiny generated stack, made once per build and shared (generated privately, then renamed).
tiny_stack() {
  local dir=$(dirname "$WORK")/cli-tiny-stack
  if [[ ! -f $dir/ground_truth.json ]]; then
    local mine=$dir.tmp$$
    "$CLI" synth --preset tiny --out "$mine" >/dev/null 2>&1 || { echo "synth failed" >&2; exit 1; }
    mv -T "$mine" "$dir" 2>/dev/null || rm -rf "$mine"
  fi
  echo "$dir"
}
# Waits (up to 20 s) until process PID catches SIGINT: a job started with & in a script ignores
# SIGINT until the CLI installs its handler in main(), which on a loaded machine can be a second
# after the start (loading the shared libraries), so a signal sent earlier would be lost.
wait_for_sigint_handler() {
  local pid=$1 k
  for ((k = 0; k < 200; k++)); do
    local caught=$(awk '/^SigCgt:/ { print $2 }' "/proc/$pid/status" 2>/dev/null)
    [[ -n $caught ]] && (((16#$caught & 2) != 0)) && return 0
    sleep 0.1
  done
  return 1
}

#!/usr/bin/env bash
# Ctrl+C during a registration: exit code 3 within a second, and nothing (partial) written.
source "$(dirname "$0")/lib.sh"
stack=$(tiny_stack)
# The fine stage at level 0 and the paper's iteration counts: a run long enough to interrupt.
echo '{"fine": {"enabled": true, "maxSidePx": 0, "iterations": 2000, "samples": 8000}}' >"$WORK/long.json"
"$CLI" register --stack "$stack" --rois-from "$stack" --params "$WORK/long.json" --out "$WORK/out" -q >/dev/null 2>"$WORK/err.txt" &
pid=$!
wait_for_sigint_handler $pid || fail "the CLI did not install its SIGINT handler within 20 s"
sleep 0.3
kill -INT $pid
start=$(date +%s.%N)
wait $pid
code=$?
elapsed=$(echo "$(date +%s.%N) - $start" | bc 2>/dev/null || echo 0)
[[ $code == 3 ]] || fail "exit code $code after SIGINT, expected 3 ($(cat "$WORK/err.txt"))"
awk -v e="$elapsed" 'BEGIN { exit !(e < 1.5) }' || fail "took ${elapsed}s to stop"
[[ -z $(ls -A "$WORK/out" 2>/dev/null) ]] || fail "files left after cancel: $(ls "$WORK/out")"
finish

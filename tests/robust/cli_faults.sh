#!/usr/bin/env bash
# Faults through wsistack-cli: SIGINT at random moments (earlier results in the same folder stay,
# nothing partial), a slice truncated while the stack runs (that pair fails, exit 4, the stack goes
# on), a full disk under the output folder (clear error, nothing half-written).
#   cli_faults.sh CLI WORK CORPUS
set -uo pipefail
CLI=$1
WORK=$2
C=$3
rm -rf "$WORK" && mkdir -p "$WORK"
[[ -f $C/.complete ]] || { echo "corpus missing: $C (run the robust.corpus test)" >&2; exit 1; }
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
rows=()
row() { rows+=("$(printf '%-52s | %s' "$1" "$2")"); }
T=$C/tiny
roi=400,400,200,200,v1

# --- SIGINT at random moments, into a folder that holds an earlier result (--force) ---
out=$WORK/out
t0=$(date +%s.%N)
"$CLI" register --stack "$T" --roi $roi --out "$out" -q >/dev/null 2>&1 || fail "the earlier run failed"
full=$(echo "$(date +%s.%N) - $t0" | bc)
earlier=$(sha256sum "$out"/*.json "$out"/*.csv)
seed=${WSI_ROBUST_SEED:-$RANDOM}
RANDOM=$seed
cancelled=0 finished=0
for k in 1 2 3 4 5; do
  delay=$(echo "scale=2; $full * 1.2 * $((RANDOM % 100)) / 100" | bc)
  "$CLI" register --stack "$T" --roi $roi --out "$out" --force -q >/dev/null 2>"$WORK/err.txt" &
  pid=$!
  sleep "$delay"
  kill -INT $pid 2>/dev/null
  wait $pid
  code=$?
  ls "$out"/*.part >/dev/null 2>&1 && fail "SIGINT after ${delay}s: .part files left: $(ls "$out")"
  if [[ $code == 3 ]]; then
    cancelled=$((cancelled + 1))
    grep -q "cancelled, nothing partial was written" "$WORK/err.txt" || fail "SIGINT: message: $(cat "$WORK/err.txt")"
    [[ $(sha256sum "$out"/*.json "$out"/*.csv) == "$earlier" ]] || fail "SIGINT after ${delay}s changed the earlier result"
  elif [[ $code == 0 ]]; then
    finished=$((finished + 1))  # the signal came after the end: a complete new result replaces it
    python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$out/transforms.json" 2>/dev/null ||
      fail "finished run: transforms.json is not valid JSON"
    earlier=$(sha256sum "$out"/*.json "$out"/*.csv)
  else
    fail "SIGINT after ${delay}s: exit $code ($(cat "$WORK/err.txt"))"
  fi
done
[[ $(ls "$out") == $'params.json\nreport.csv\nreport.json\ntransforms.json' ]] || fail "result folder: $(ls "$out")"
row "SIGINT at 5 random moments (seed $seed)" "$cancelled cancelled (exit 3), $finished finished; earlier result intact, no .part"

# --- a slice truncated while the stack runs ---
mkdir -p "$WORK/stack"
cp "$T"/section-0[1-4].tif "$WORK/stack/"
"$CLI" register --stack "$WORK/stack" --roi $roi --out "$WORK/trunc" >"$WORK/trunc.out" 2>"$WORK/trunc.err" &
pid=$!
# Progress lines are throttled: on a fast machine the run may end before "slice 3 of 4" shows.
# Then the case was not reached (the core FaultTest covers it deterministically): a row, no failure.
reached=0
for _ in $(seq 1 600); do
  if grep -q "slice 3 of 4" "$WORK/trunc.err"; then reached=1; break; fi
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
((reached)) && truncate -s 20000 "$WORK/stack/section-04.tif"  # loaded only when "slice 4 of 4" starts
wait $pid
code=$?
if ((reached)); then
  [[ $code == 4 ]] || fail "truncated slice: exit $code, expected 4 ($(tail -3 "$WORK/trunc.err"))"
  grep -q "1 failed" "$WORK/trunc.out" || fail "truncated slice: summary: $(cat "$WORK/trunc.out")"
  grep -q "stack/section-04.tif: cannot read the TIFF header" "$WORK/trunc/report.json" ||
    fail "truncated slice: report.json does not name it"
  grep -q '"status": "failed"' "$WORK/trunc/transforms.json" || fail "truncated slice: no failed status in transforms.json"
  row "slice 4 truncated during the run" "exit $code; $(tail -1 "$WORK/trunc.out")"
else
  row "slice 4 truncated during the run" "not reached: the run ended (exit $code) before slice 3 showed"
fi

# --- a full disk under the output folder (tmpfs of 64 KiB, root only) ---
mnt=$WORK/small
mkdir -p "$mnt"
if mount -t tmpfs -o size=64k tmpfs "$mnt" 2>/dev/null; then
  for freeKb in 0 4 12; do
    rm -rf "$mnt"/*
    head -c $(((60 - freeKb) * 1024)) /dev/zero >"$mnt/fill" 2>/dev/null
    "$CLI" register --stack "$T" --roi $roi --out "$mnt/out" -q >/dev/null 2>"$WORK/err.txt"
    code=$?
    msg=$(head -1 "$WORK/err.txt")
    row "register --out on a full disk (~$freeKb KiB free)" "exit $code: $msg"
    if [[ $code == 0 ]]; then
      [[ $(ls "$mnt/out") == $'params.json\nreport.csv\nreport.json\ntransforms.json' ]] || fail "disk: $(ls "$mnt/out")"
    else
      [[ $code == 1 ]] || fail "full disk: exit $code"
      grep -Eq "$mnt/out(/[a-z.]+)?: (write failed \(disk full\?\)|cannot create)" "$WORK/err.txt" ||
        fail "full disk: unclear message: $msg"
      [[ -e $mnt/out/transforms.json ]] && fail "full disk: transforms.json written although the write failed"
      ls "$mnt/out"/*.part >/dev/null 2>&1 && fail "full disk: .part left"
    fi
  done
  umount "$mnt"
else
  row "register --out on a full disk" "skipped: cannot mount a tmpfs (needs root)"
  echo "skip: full disk — cannot mount a tmpfs here"
fi

echo
echo "=== CLI fault cases (${#rows[@]}) ==="
printf '%s\n' "${rows[@]}"
if ((failures > 0)); then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "all checks passed"

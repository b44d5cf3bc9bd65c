#!/usr/bin/env bash
# Load test (issue 7): generates one stack of N sections (default 100, 2048² px, 5 vessel ROIs),
# registers it end to end with the CLI and samples /proc/PID/status (VmRSS, VmHWM) once a second.
# Reports peak RSS when 10, 50 and N sections are registered, and the wall times.
#   bench/load100.sh CLI WORKDIR [SECTIONS] [SIZE]
# Run niced; it takes ~10-20 min on 2 cores. Writes WORKDIR/load100.tsv (samples) and
# WORKDIR/load100-summary.txt.
set -uo pipefail
CLI=${1:?usage: load100.sh CLI WORKDIR [SECTIONS] [SIZE]}
WORK=${2:?usage: load100.sh CLI WORKDIR [SECTIONS] [SIZE]}
N=${3:-100}
SIZE=${4:-2048}
mkdir -p "$WORK"
stack=$WORK/stack-$N-$SIZE
if [[ ! -f $stack/ground_truth.json ]]; then
  rm -rf "$stack"
  t0=$(date +%s.%N)
  # 4 main tubes + the branch tube = 5 vessels = 5 ROIs (--rois-from). Tilt limited to 10° so that
  # no vessel leaves the section over 100 sections (with the default 40°, seed 7 fails at section 73:
  # an empty lumen mask reaches cv::imwrite, see the issue-7 report).
  echo '{"maxTiltDeg": 10}' >"$WORK/synth-params.json"
  "$CLI" synth --preset demo --params "$WORK/synth-params.json" --sections "$N" --size "$SIZE" --vessels 4 --seed 7 \
    --out "$stack" >"$WORK/synth.log" 2>&1 ||
    { echo "synth failed: $(tail -3 "$WORK/synth.log")" >&2; exit 1; }
  echo "synth: $N x ${SIZE}² in $(echo "$(date +%s.%N) - $t0" | bc) s"
fi
rois=$(grep -o '"roi"' "$stack/ground_truth.json" | wc -l)
out=$WORK/out-$N
rm -rf "$out"
samples=$WORK/load100.tsv
echo -e "t_s\tpairs_done\tVmRSS_kB\tVmHWM_kB" >"$samples"
t0=$(date +%s.%N)
"$CLI" register --stack "$stack" --rois-from "$stack" --out "$out" 2>"$WORK/register.err" >"$WORK/register.out" &
pid=$!
while kill -0 $pid 2>/dev/null; do
  st=$(cat /proc/$pid/status 2>/dev/null) || break
  rss=$(awk '/^VmRSS/ {print $2}' <<<"$st")
  hwm=$(awk '/^VmHWM/ {print $2}' <<<"$st")
  # progress lines: "[register] k/n slice i of n" (k pairs done)
  done_=$(tr '\r' '\n' <"$WORK/register.err" | grep -o '\[register\] [0-9]*' | tail -1 | awk '{print $2}')
  [[ -n $rss ]] && echo -e "$(echo "$(date +%s.%N) - $t0" | bc)\t${done_:-0}\t$rss\t$hwm" >>"$samples"
  sleep 1
done
wait $pid
code=$?
wall=$(echo "$(date +%s.%N) - $t0" | bc)
{
  echo "register: $N sections of ${SIZE}², $rois ROI(s), exit code $code, wall ${wall} s"
  tail -1 "$WORK/register.out"
  for k in 10 50 $N; do
    # peak RSS (VmHWM) at the last sample with fewer than k sections registered (k-1 pairs done)
    awk -F'\t' -v k=$k 'NR > 1 && $2 + 1 <= k { h = $4; r = $3; t = $1 } END { if (h) printf "after %d sections: VmHWM %.0f MB, VmRSS %.0f MB (t = %.0f s)\n", k, h / 1024, r / 1024, t }' "$samples"
  done
} | tee "$WORK/load100-summary.txt"
exit $code

#!/usr/bin/env bash
# The main job's stack end to end: the demo preset (8 sections of 4096², any rotation, artefacts)
# registered around every vessel must reach the benchmark's threshold: regional Dice ≥ 0.95 × the
# ground-truth ceiling for every vessel, and a pairwise ROI-centre TRE median ≤ 2 px over all.
source "$(dirname "$0")/lib.sh"
"$CLI" synth --preset demo --out "$WORK/demo" >/dev/null 2>&1 || fail "synth demo failed"
"$CLI" register --stack "$WORK/demo" --rois-from "$WORK/demo" --masks "$WORK/demo" --out "$WORK/out" -q \
  >"$WORK/summary.txt" || fail "register failed: $(cat "$WORK/summary.txt")"
cat "$WORK/summary.txt"
# evaluation.csv: roi,vessel,variant,pair,dice,pair_tre_px,tre_px,lumen_error_px
awk -F, 'NR > 1 && $5 == $5 + 0 { s[$1 "," $3] += $5; n[$1 "," $3]++ }
  END { bad = 0
        for (k in s) { split(k, a, ","); if (a[2] == "regional") { r = s[k] / n[k]; t = s[a[1] ",truth"] / n[a[1] ",truth"]
              printf "%s: regional Dice %.3f, ceiling %.3f\n", a[1], r, t; if (r < 0.95 * t) bad = 1 } }
        exit bad }' "$WORK/out/evaluation.csv" || fail "regional Dice below 0.95 x ceiling"
awk -F, 'NR > 1 && $3 == "regional" && $6 == $6 + 0 { print $6 }' "$WORK/out/evaluation.csv" | sort -g |
  awk '{ v[NR] = $1 } END { med = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
        printf "pairwise TRE median %.2f px over %d pairs\n", med, NR; exit !(NR > 0 && med <= 2) }' ||
  fail "pairwise ROI-centre TRE median above 2 px"
finish

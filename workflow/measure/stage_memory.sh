#!/usr/bin/env bash
# Peak RSS and wall time of each workflow stage, measured with GNU time (/usr/bin/time -v) around
# the stage's job exactly as the workflow runs it (workflow/scripts/cohort_stage.py, one thread),
# on a generated stack: the basis of mem_mb in workflow/config/defaults.yaml (docs/cohorts.md).
#   workflow/measure/stage_memory.sh CLI WORKDIR PRESET [PRESET...]    (presets of 'wsistack-cli synth')
# Prints one line per preset and stage: preset, sections x side, ROIs, stage, peak RSS MB, seconds.
set -euo pipefail
cli=$(realpath "$1")
work=$2
shift 2
here=$(cd "$(dirname "$0")/.." && pwd)
stage_py=$here/scripts/cohort_stage.py
mkdir -p "$work"
printf 'preset\tstack\trois\tstage\tpeak_rss_mb\tseconds\n'
for preset in "$@"; do
  stack=$work/$preset-stack
  [[ -f $stack/ground_truth.json ]] || "$cli" synth --preset "$preset" --out "$stack" --force >/dev/null 2>&1
  dir=$work/$preset-result
  rm -rf "$dir" && mkdir -p "$dir/logs"
  rois=$("$cli" rois "$stack" | wc -l)
  size=$(ls "$stack"/section-*.tif | wc -l)x$("$cli" info "$stack/section-01.tif" | grep -oE '[0-9]+ x [0-9]+' | head -1 | tr -d ' ')
  for stage in register lumen mesh analyse export thumbs; do
    extra=()
    [[ $stage == register ]] && extra=(-- --stack "$stack" --rois-from "$stack")
    [[ $stage == export ]] && extra=(--kinds roi-stack,masks,dice)
    /usr/bin/time -v -o "$dir/logs/$stage.time" /usr/bin/python3 "$stage_py" "$stage" --cli "$cli" --dir "$dir" \
      --log "$dir/logs/$stage.log" --usage "$dir/logs/$stage.usage.json" --threads 1 "${extra[@]}"
    rss=$(awk -F': ' '/Maximum resident set size/ {printf "%.0f", $2 / 1024}' "$dir/logs/$stage.time")
    secs=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, t, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + t[i]; printf "%.1f", s}' "$dir/logs/$stage.time")
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$preset" "$size" "$rois" "$stage" "$rss" "$secs"
  done
done

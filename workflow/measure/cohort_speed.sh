#!/usr/bin/env bash
# Wall time of a generated cohort: the stacks one by one with wsistack-cli by hand (the same
# commands the workflow runs, the CLI's default threads), against the workflow with -j 2 (and
# -j 1); and whether every stack's transforms.json is the same file both ways.
#   workflow/measure/cohort_speed.sh CLI WORKDIR [STACKS=20] [REPEATS=3] [SIDE=1024]
# Stacks: 'synth --preset tiny' (4 x SIDE^2 px; the preset's 1024 by default) seeds 1..STACKS, ROIs
# v1 and v3. Repeats alternate the ways of running (the machine may be shared); prints each run and
# the medians.
set -euo pipefail
cli=$(realpath "$1")
work=$(realpath -m "$2")
n=${3:-20}
repeats=${4:-3}
side=${5:-1024}
snakefile=$(cd "$(dirname "$0")/.." && pwd)/Snakefile
mkdir -p "$work/data"
printf 'stack\tslides\trois\n' >"$work/cohort.tsv"
for ((k = 1; k <= n; k++)); do
  s=$work/data/s$k
  [[ -f $s/ground_truth.json ]] || "$cli" synth --preset tiny --size "$side" --seed "$k" --out "$s" --force >/dev/null 2>&1
  printf 's%d\t%s\t%s\n' "$k" "$s" "$("$cli" rois "$s" | grep -E ',v[13]$' | paste -sd';')" >>"$work/cohort.tsv"
done

by_hand() { # OUT: every stack one after the other, the workflow's commands
  local out=$1 s rois roi box d
  while IFS=$'\t' read -r s slides rois; do
    [[ $s == stack ]] && continue
    local o=$out/stacks/$s args=()
    IFS=';' read -ra boxes <<<"$rois"
    for box in "${boxes[@]}"; do args+=(--roi "$box"); done
    "$cli" register --stack "$slides" "${args[@]}" --out "$o/register" --force -q >/dev/null
    "$cli" lumen --registration "$o/register" --out "$o/lumen" --force -q >/dev/null
    mkdir -p "$o/analyse"
    # (exit 1: no ROI measurable, a result as in the workflow)
    "$cli" analyse --masks "$o/lumen" --out "$o/analyse/vessels.json" --force -q >/dev/null || true
    for box in "${boxes[@]}"; do
      roi=${box##*,}
      mkdir -p "$o/mesh"
      "$cli" mesh --masks "$o/lumen" --roi "$roi" --out "$o/mesh/$roi.stl" --force -q >/dev/null
      "$cli" export --registration "$o/register" --what roi-stack --roi "$roi" --out "$o/export" --force -q >/dev/null
      "$cli" export --registration "$o/register" --what masks --roi "$roi" --masks "$o/lumen/$roi" --out "$o/export" \
        --force -q >/dev/null
      IFS=, read -r _ _ w h _ <<<"$box"
      for ((d = 1; (w > h ? w : h) / d > 256; d *= 2)); do :; done
      "$cli" export --registration "$o/register" --what roi-stack --roi "$roi" --downsample $d --out "$o/thumbs" \
        --force -q >/dev/null
    done
    masks=()
    for box in "${boxes[@]}"; do masks+=(--masks "$o/lumen/${box##*,}"); done
    "$cli" export --registration "$o/register" --what dice "${masks[@]}" --out "$o/export" --force -q >/dev/null
  done <"$work/cohort.tsv"
}
workflow() { # OUT JOBS
  (cd "$work" && snakemake -s "$snakefile" --config sheet=cohort.tsv out="$1" cli="$cli" -j "$2" --keep-going -q) \
    >"$1.log" 2>&1
}
timed() { # NAME COMMAND...: prints NAME SECONDS
  local t0=$EPOCHREALTIME
  "${@:2}"
  awk -v n="$1" -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN {printf "%s %.1f\n", n, b - a}'
}

: >"$work/times.txt"
for ((r = 1; r <= repeats; r++)); do
  rm -rf "$work/hand" "$work/j2" "$work/j1"
  echo "repeat $r: load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  timed serial by_hand "$work/hand" | tee -a "$work/times.txt"
  timed j2 workflow "$work/j2" 2 | tee -a "$work/times.txt"
  ((r == 1)) && timed j1 workflow "$work/j1" 1 | tee -a "$work/times.txt"
done
same=0
for ((k = 1; k <= n; k++)); do
  cmp -s "$work/hand/stacks/s$k/register/transforms.json" "$work/j2/stacks/s$k/register/transforms.json" &&
    same=$((same + 1))
done
echo "transforms.json identical (by hand vs -j 2): $same of $n"
for w in serial j2 j1; do
  printf '%s median %s s\n' "$w" "$(awk -v w=$w '$1 == w {print $2}' "$work/times.txt" | sort -n |
    awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')"
done

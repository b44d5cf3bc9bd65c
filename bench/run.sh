#!/usr/bin/env bash
# The benchmark, one command:   bash bench/run.sh
# Installs what is missing (elastix included), builds (Release) into build/bench, generates 3 seeds x
# the bench preset (12 sections of 8192², 3 vessels), registers each with ours (whole-tissue only,
# +regional, +regional+fine) and with elastix (1 round, 2 rounds), scores everything with
# `wsistack-cli evaluate` and writes build/bench/results/summary.md (+ summary.csv, summary.json).
# Restartable: every finished step (stack, run, evaluation) is kept and skipped on the next call;
# delete a result folder to redo it. See docs/benchmark.md.
# Environment: BUILD_DIR (default build/bench), SEEDS (default "1 2 3"), JOBS (default 2),
# MAX_ROTATION_DEG (default 180 = the full circle; e.g. 15 for the small-rotation variant in which
# elastix's centre-of-gravity initialisation is in its comfort zone — results go to results-rot15/),
# SKIP_FINE=1 (leave out the slow optional fine stage),
# SYNTH_PRESET (default bench; any `wsistack-cli synth --preset` name, e.g. multistain or tiny — results
# go to results-<preset>/), SYNTH_PARAMS (a JSON file of SynthParams keys laid over the preset, as
# `synth --params` does — results go to results-<file name without .json>/; both can be combined),
# REGISTER_PARAMS (a JSON file of registration parameters for our runs, as `register --params` takes —
# results go to results[-…]-reg-<file name without .json>/ on the same stacks; elastix's runs are
# copied from the variant without it when they exist: they do not depend on our parameters).
set -euo pipefail
synth_params=${SYNTH_PARAMS:+$(realpath -m "$SYNTH_PARAMS")}
register_params=${REGISTER_PARAMS:+$(realpath -m "$REGISTER_PARAMS")}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
build=${BUILD_DIR:-$here/build/bench}
seeds=${SEEDS:-1 2 3}
jobs=${JOBS:-2}
rot=${MAX_ROTATION_DEG:-180}
rot_set=${MAX_ROTATION_DEG:+1}
preset=${SYNTH_PRESET:-bench}
suffix=""
[[ "$preset" == bench ]] || suffix+="-$preset"
[[ -z "$synth_params" ]] || suffix+="-$(basename "$synth_params" .json)"
[[ "$rot" == 180 ]] || suffix+="-rot$rot"
if [[ -n "$synth_params" && ! -f "$synth_params" ]]; then
  echo "bench: SYNTH_PARAMS=$synth_params: no such file" >&2
  exit 2
fi
if [[ -n "$register_params" && ! -f "$register_params" ]]; then
  echo "bench: REGISTER_PARAMS=$register_params: no such file" >&2
  exit 2
fi
data=$build/data$suffix
plain_res=$build/results$suffix  # without REGISTER_PARAMS: where elastix's runs can be copied from
res=$build/results$suffix${register_params:+-reg-$(basename "$register_params" .json)}
reg_args=()
[[ -z "$register_params" ]] || reg_args=(--params "$register_params")

WSI_SETUP_BENCH=1 bash scripts/setup.sh
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSI_BUILD_GUI=OFF -DWSI_WERROR=ON >/dev/null
cmake --build "$build" -j "$jobs" --target wsistack-cli wsi-bench-tool
cli=$build/app/wsistack-cli
tool=$build/bench/wsi-bench-tool

log() { echo "bench: $*" >&2; }

# run_timed NAME CMD...: runs CMD under /usr/bin/time -v, keeps the report in NAME.time.txt.
# Exit code 4 (some pairs failed) is a result, not an error.
run_timed() {
  local name=$1
  shift
  local rc=0
  /usr/bin/time -v -o "$name.time.txt" "$@" >"$name.log" 2>&1 || rc=$?
  if ((rc != 0 && rc != 4)); then
    log "FAILED ($rc): $* (see $name.log)"
    return 1
  fi
}

for seed in $seeds; do
  stack=$data/seed$seed
  out=$res/seed$seed
  mkdir -p "$out" "$data"
  if [[ ! -f "$stack/ground_truth.json" ]]; then
    log "seed $seed: generating $stack"
    # The preset, then SYNTH_PARAMS key by key, then MAX_ROTATION_DEG when it is set.
    python3 -c 'import json, sys
p = json.load(open(sys.argv[2])) if sys.argv[2] else {}
if sys.argv[3]:
    p["maxRotationDeg"] = float(sys.argv[1])
json.dump(p, sys.stdout)' "$rot" "$synth_params" "$rot_set" >"$data/synth-params.json"
    run_timed "$data/seed$seed.synth" "$cli" synth --preset "$preset" --seed "$seed" --out "$stack" --force \
      --params "$data/synth-params.json"
  fi
  declare -A flags=([ours-whole]="--whole-only" [ours-regional]="" [ours-fine]="--fine")
  variants="ours-whole ours-regional ours-fine"
  [[ "${SKIP_FINE:-0}" == 1 ]] && variants="ours-whole ours-regional"
  for variant in $variants; do
    if [[ ! -f "$out/$variant/transforms.json" ]]; then
      log "seed $seed: $variant"
      # shellcheck disable=SC2086
      run_timed "$out/$variant" "$cli" register --stack "$stack" --rois-from "$stack" ${flags[$variant]} \
        "${reg_args[@]}" --out "$out/$variant" --force -q
    fi
  done
  if [[ ! -f "$out/elastix-2/transforms.json" && "$res" != "$plain_res" && -f "$plain_res/seed$seed/elastix-2/transforms.json" ]]; then
    cp -r "$plain_res/seed$seed/elastix-1" "$plain_res/seed$seed/elastix-2" "$out/"
  fi
  if [[ ! -f "$out/elastix-2/transforms.json" ]]; then
    log "seed $seed: elastix (1 and 2 rounds)"
    run_timed "$out/elastix" python3 bench/elastix_baseline.py --stack "$stack" \
      --like "$out/ours-whole/transforms.json" --tool "$tool" --params-dir bench/elastix \
      --work "$build/elastix-work$suffix/seed$seed" --out1 "$out/elastix-1" --out2 "$out/elastix-2"
  fi
  for variant in ours-whole ours-regional ours-fine elastix-1 elastix-2; do
    [[ -f "$out/$variant/transforms.json" ]] || continue
    if [[ ! "$out/$variant/evaluation.json" -nt "$out/$variant/transforms.json" ]]; then
      "$cli" evaluate --stack "$stack" --out "$out/$variant" >"$out/$variant.evaluate.txt"
    fi
  done
done

# shellcheck disable=SC2086
python3 bench/summarize.py --results "$res" --seeds $seeds --preset "$preset${synth_params:+ + $synth_params}"
log "summary: $res/summary.md"

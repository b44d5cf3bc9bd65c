#!/usr/bin/env bash
# The real-data benchmark, one command:   bash bench/realdata.sh [--cli [NAME=]PATH]... [--only SETS] [--out DIR]
# Installs what is missing (elastix included), builds wsistack-cli and wsi-bench-tool (Release) into
# build/bench like bench/run.sh, then runs bench/realdata.py over every real set in ../shared/data
# (BIRL pairs, scanners trio, Paknezhad pair) with ours and elastix, and writes
# build/bench/realdata/summary.md (+ summary.json, checkerboards/). Restartable (finished runs are kept).
# Without --cli the build just made is used under the name "ours"; `--cli old=PATH --cli new=PATH` runs
# two builds side by side (elastix once). Other arguments go to bench/realdata.py (see its --help).
# Environment: BUILD_DIR (default build/bench), JOBS (default 2), DATA (default ../shared/data).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build/bench}
jobs=${JOBS:-2}
data=${DATA:-$here/../shared/data}
[[ -d "$data" ]] || data=/work/shared/data

args=("$@")
have_cli=0 have_out=0
for a in "${args[@]}"; do
  [[ "$a" == --cli || "$a" == --cli=* ]] && have_cli=1
  [[ "$a" == --out || "$a" == --out=* ]] && have_out=1
done

(cd "$here" && WSI_SETUP_BENCH=1 bash scripts/setup.sh)
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSI_BUILD_GUI=OFF -DWSI_WERROR=ON >/dev/null
cmake --build "$build" -j "$jobs" --target wsistack-cli wsi-bench-tool

((have_cli)) || args+=(--cli "ours=$build/app/wsistack-cli")
((have_out)) || args+=(--out "$build/realdata")
exec python3 "$here/bench/realdata.py" --tool "$build/bench/wsi-bench-tool" --data "$data" "${args[@]}"

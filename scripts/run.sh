#!/usr/bin/env bash
# The one entry script behind the README's two commands.
#   scripts/run.sh demo   install what is missing, build, generate the demo stack and register it
#   scripts/run.sh test   install what is missing, build, run the whole test suite (ctest)
# Environment: BUILD_DIR (default build/release), JOBS (default: nproc).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mode=${1:-demo}
build=${BUILD_DIR:-$here/build/release}
jobs=${JOBS:-$(nproc)}

bash scripts/setup.sh

configure_and_build() {
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSI_WERROR=ON >/dev/null
  cmake --build "$build" -j "$jobs"
}

case "$mode" in
  demo)
    configure_and_build
    cli="$build/app/wsistack-cli"
    demo="$build/demo/stack"
    if [[ ! -f "$demo/ground_truth.json" ]]; then
      "$cli" synth --preset demo --out "$demo" --force
    fi
    gui="$build/ui/wsistack"
    if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -x "$gui" && "${CI:-}" != true ]]; then
      # A display: open the GUI on the demo stack with the vessels' ROIs placed; press Register.
      mapfile -t rois < <("$cli" rois "$demo")
      args=()
      for r in "${rois[@]}"; do args+=(--roi "$r"); done
      exec "$gui" "$demo" "${args[@]}"
    fi
    "$cli" register --stack "$demo" --rois-from "$demo" --masks "$demo" --out "$build/demo/result" --force -q
    echo "demo: results in $build/demo/result (transforms.json, report.csv, evaluation.csv)"
    ;;
  test)
    configure_and_build
    ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
    ;;
  *)
    echo "usage: scripts/run.sh demo|test" >&2
    exit 2
    ;;
esac

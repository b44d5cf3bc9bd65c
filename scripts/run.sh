#!/usr/bin/env bash
# The one entry script behind the README's two commands.
#   scripts/run.sh demo   install what is missing, build, generate the demo stack and register it
#   scripts/run.sh test   install what is missing, build, run the whole test suite (ctest), check
#                         the Debian package, run the sanitizer build's tests and the fuzz targets
# Environment: BUILD_DIR (default build/release), JOBS (default: nproc), WSI_FUZZ_SECONDS (per fuzz
# target in the test run, default 30).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mode=${1:-demo}
build=${BUILD_DIR:-$here/build/release}
jobs=${JOBS:-$(nproc)}

bash scripts/setup.sh

configure_and_build() {  # configure_and_build [TARGET…]: every target when none is named
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSI_WERROR=ON >/dev/null
  local targets=()
  (($#)) && targets=(--target "$@")
  cmake --build "$build" -j "$jobs" "${targets[@]}"
}

case "$mode" in
  demo)
    # Only what the demo runs: the CLI, and the GUI when there is a display to open it on.
    open_gui=false
    [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && "${CI:-}" != true ]] && open_gui=true
    if $open_gui; then configure_and_build wsistack-cli wsistack; else configure_and_build wsistack-cli; fi
    cli="$build/app/wsistack-cli"
    demo="$build/demo/stack"
    if [[ ! -f "$demo/ground_truth.json" ]]; then
      "$cli" synth --preset demo --out "$demo" --force
    fi
    gui="$build/ui/wsistack"
    if $open_gui && [[ -x "$gui" ]]; then
      # A display: open the GUI on the demo stack with the vessels' ROIs placed; press Register.
      mapfile -t rois < <("$cli" rois "$demo")
      args=()
      for r in "${rois[@]}"; do args+=(--roi "$r"); done
      exec "$gui" "$demo" "${args[@]}"
    fi
    # Headless, the main job end to end: register every vessel's ROI (scored against the ground
    # truth), segment the lumen through the registered stack (Dice of consecutive sections), mesh
    # the first vessel in 3D and export its registered ROI stack for Fiji.
    out="$build/demo/result"
    "$cli" register --stack "$demo" --rois-from "$demo" --masks "$demo" --out "$out" --force -q
    "$cli" lumen --registration "$out" --out "$out/lumen" --force -q
    "$cli" mesh --masks "$out/lumen" --roi v1 --out "$out/vessel-v1.stl" --force -q
    "$cli" export --registration "$out" --what roi-stack --roi v1 --out "$out/export" --force -q
    echo "demo: results in $out: transforms.json, report.csv, evaluation.csv (registration vs ground"
    echo "      truth), lumen/dice.csv (Dice of consecutive lumen masks), vessel-v1.stl (3D surface),"
    echo "      export/ (the registered ROI stack as an ImageJ TIFF)"
    ;;
  test)
    configure_and_build
    ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
    # The Debian package: built, its contents and metadata checked, the extracted CLI run.
    bash scripts/ci-package.sh "$build"
    # ASan+UBSan build with a labelled test subset and LeakSanitizer, then the fuzz targets.
    bash scripts/ci-sanitize.sh "$build-asan" --fuzz-seconds "${WSI_FUZZ_SECONDS:-30}"
    ;;
  *)
    echo "usage: scripts/run.sh demo|test" >&2
    exit 2
    ;;
esac

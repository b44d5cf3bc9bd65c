#!/usr/bin/env bash
# Sanitizer and fuzz stage of CI (issue 7; one build since issue 16).
#   scripts/ci-sanitize.sh [BUILD_DIR] [--fuzz-seconds N] [--no-fuzz]
# One clang tree (BUILD_DIR, default build/h-asan) with ASan+UBSan (-DWSI_SANITIZE=ON,
# cmake/Warnings.cmake) and the libFuzzer targets (-DWSI_FUZZ=ON: core also carries the fuzzer's
# coverage instrumentation, which the sanitizer runtime answers in the ordinary executables):
# 1. builds core, the CLI, the core tests, the robustness tests and the fuzz targets, and runs a
#    labelled subset with LeakSanitizer on: the robustness tests (label "sanitize": bad-input corpus,
#    faults), the CLI bad-input, cancel and tiny end-to-end registration tests, and the fast core
#    unit suites. Any ASan/UBSan/LSan report fails the test that produced it.
# 2. seeds the fuzz targets from the corpus the robustness tests generated and runs each for
#    --fuzz-seconds (default 60) from a fixed libFuzzer seed (FUZZ_SEED, default 1), so that a run
#    can be repeated (work files in BUILD_DIR/fuzz-work). Inputs that crash are kept in
#    BUILD_DIR/fuzz-findings/<target>/, and the report with its stack is printed.
# Exits non-zero on any test failure or fuzz finding. Uses ccache (CCACHE_DIR=/work/.ccache if unset).
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
ASAN_DIR=$ROOT/build/h-asan
FUZZ_SECONDS=60
FUZZ=1
while (($#)); do
  case $1 in
    --fuzz-seconds) FUZZ_SECONDS=$2; shift 2 ;;
    --no-fuzz) FUZZ=0; shift ;;
    -h|--help) sed -n 2,15p "$0"; exit 0 ;;
    *) ASAN_DIR=$1; shift ;;
  esac
done
export CCACHE_DIR=${CCACHE_DIR:-/work/.ccache} CCACHE_BASEDIR=$ROOT
export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime  # cmake/Pch.cmake
JOBS=${JOBS:-2}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
t_start=$(date +%s)
status=0
step() { echo; echo "=== $* ($(($(date +%s) - t_start)) s) ==="; }

# --- 1. ASan + UBSan build and tests ---
step "configure $ASAN_DIR (clang, WSI_SANITIZE=ON, WSI_FUZZ=ON)"
fuzz_targets=(fuzz_project fuzz_params fuzz_transforms fuzz_slide fuzz_maskimport)
# -O1 and line tables only: the build is most of this stage's time; stacks keep file:line.
cmake -S "$ROOT" -B "$ASAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" -DWSI_SANITIZE=ON -DWSI_FUZZ=ON \
  -DWSI_BUILD_GUI=OFF -DWSI_BUILD_BENCH=OFF "${launcher[@]}" >"$ASAN_DIR.configure.log" 2>&1 ||
  { cat "$ASAN_DIR.configure.log"; exit 1; }
step "build (ASan+UBSan, fuzz targets)"
cmake --build "$ASAN_DIR" -j"$JOBS" --target wsistack-cli wsistack_core_tests wsistack_robust_tests wsistack_bad_corpus \
  "${fuzz_targets[@]}" || exit 1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=${LSAN_OPTIONS:-}
fast_core='^(Transform|SlideFactory|SlideSource|NaturalSort|Stack|Project|JsonShape|PyramidTiffWriter|MaskFolder|'
fast_core+='ImportFixture|LumenDice|SynthParams|RigidFit|SegmentParams|WholeTissueParams|KMeans|ElastixParameters)\.'
step "tests under ASan+UBSan+LSan: label sanitize, cli.{bad_input,cancel,register_e2e}, fast core suites"
ctest --test-dir "$ASAN_DIR" -j"$JOBS" --output-on-failure --timeout 900 \
  -R "^robust\.|^cli\.(bad_input|cancel|register_e2e)$|$fast_core" || status=1
grep -aE "ERROR: (Address|Leak)Sanitizer|runtime error:" "$ASAN_DIR/Testing/Temporary/LastTest.log" | sort | uniq -c |
  head -20
step "sanitizer tests done (status $status)"

# --- 2. fuzzing ---
if ((FUZZ)); then
  FUZZ_DIR=$ASAN_DIR/fuzz-work  # seeds, corpora, logs (the binaries are in $ASAN_DIR/fuzz)
  targets=("${fuzz_targets[@]}")
  corpus=$ASAN_DIR/tests/robust/bad-corpus
  [[ -f $corpus/.complete ]] || "$ASAN_DIR/tests/robust/wsistack_bad_corpus" "$corpus" >/dev/null || exit 1
  seed() {  # seed TARGET FILES…: copies the (small) files into DIR/seeds/TARGET
    local d=$FUZZ_DIR/seeds/$1
    shift
    mkdir -p "$d"
    for f in "$@"; do [[ -f $f && $(stat -c %s "$f") -le 300000 ]] && cp "$f" "$d/$(echo "$f" | md5sum | cut -c1-12)-$(basename "$f")"; done
  }
  seed fuzz_project "$corpus"/json/*.wsiproj
  seed fuzz_params "$corpus"/json/params-*.json "$corpus"/json/reg-valid/params.json
  seed fuzz_transforms "$corpus"/json/transforms-*.json "$corpus"/json/reg-valid/transforms.json
  seed fuzz_slide "$corpus"/slides/*.{tif,png,jpg,svs,ndpi} "$corpus"/stacks/sizes/section-02.tif
  for f in "$corpus"/masks/*/section-02_mask.png; do  # first byte: frame kind and transform
    [[ -f $f ]] || continue
    for b in 0 1 2 7; do
      mkdir -p "$FUZZ_DIR/seeds/fuzz_maskimport"
      { printf "\\x0$b"; cat "$f"; } >"$FUZZ_DIR/seeds/fuzz_maskimport/$b-$(basename "$(dirname "$f")").png"
    done
  done
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  for t in "${targets[@]}"; do
    step "fuzz $t for ${FUZZ_SECONDS} s"
    mkdir -p "$FUZZ_DIR/corpus/$t" "$ASAN_DIR/fuzz-findings/$t"
    TMPDIR=$FUZZ_DIR "$ASAN_DIR/fuzz/$t" "$FUZZ_DIR/corpus/$t" "$FUZZ_DIR/seeds/$t" -max_total_time="$FUZZ_SECONDS" \
      -seed="${FUZZ_SEED:-1}" -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=30 -max_len=262144 -print_final_stats=1 \
      -artifact_prefix="$ASAN_DIR/fuzz-findings/$t/" >"$FUZZ_DIR/$t.log" 2>&1
    code=$?
    grep -aE "^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+.*DONE" "$FUZZ_DIR/$t.log" | tail -3
    rm -rf "$FUZZ_DIR"/wsi-fuzz-*
    if ((code != 0)); then
      status=1
      echo "FINDING in $t (exit $code), inputs in $ASAN_DIR/fuzz-findings/$t/:"
      # the report with its stack (libFuzzer prints the allocating stack for out-of-memory too)
      grep -aE -A30 "ERROR: |runtime error" "$FUZZ_DIR/$t.log" | grep -avE "^(Corrupt JPEG|\[ WARN|imread_)" | head -40
      ls "$ASAN_DIR/fuzz-findings/$t/" | head -5
    fi
  done
fi
step "ci-sanitize finished, status $status, total $(($(date +%s) - t_start)) s"
exit $status

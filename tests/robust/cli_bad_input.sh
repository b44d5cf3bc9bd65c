#!/usr/bin/env bash
# Bad input through wsistack-cli against the generated corpus (tests/robust/BadCorpus.cpp):
# every case has an expected exit code and stderr fragment (the file and the problem); prints a
# table "case | exit | first stderr line".   cli_bad_input.sh CLI WORK CORPUS
set -uo pipefail
CLI=$1
WORK=$2
C=$3
rm -rf "$WORK" && mkdir -p "$WORK"
[[ -f $C/.complete ]] || { echo "corpus missing: $C (run the robust.corpus test)" >&2; exit 1; }
failures=0
rows=()
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# check NAME CODE FRAGMENT -- command…: exit code CODE and stderr containing FRAGMENT (fixed string).
check() {
  local name=$1 code=$2 fragment=$3
  shift 4
  "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
  local got=$?
  local first
  first=$(grep -av '^\[\|^TIFF\|^Premature\|^libpng\|Invalid tile byte count' "$WORK/err.txt" | head -1 | cut -c1-200)
  rows+=("$(printf '%-52s | %s | %s' "$name" "$got" "${first:-(no message)}")")
  ((got == 139 || got == 134 || got > 128)) && fail "$name: CRASH (exit $got)"
  [[ $got == "$code" ]] || fail "$name: exit $got, expected $code; stderr: $(head -3 "$WORK/err.txt")"
  [[ -z $fragment ]] || grep -aqF -- "$fragment" "$WORK/err.txt" ||
    fail "$name: stderr lacks '$fragment': $(head -3 "$WORK/err.txt")"
}

S=$C/slides
# --- slides (info) ---
check "info empty.tif" 1 "$S/empty.tif: file is empty (0 bytes)" -- "$CLI" info "$S/empty.tif"
check "info empty.png" 1 "$S/empty.png: file is empty (0 bytes)" -- "$CLI" info "$S/empty.png"
for f in truncated-header.tif truncated.tif truncated-half.tif bitflip-header.tif; do
  check "info $f" 1 "$S/$f: cannot read the TIFF header (truncated or damaged file)" -- "$CLI" info "$S/$f"
done
check "info truncated.png" 1 "$S/truncated.png: cannot decode png image" -- "$CLI" info "$S/truncated.png"
check "info huge-tiled.tif (10^6 x 10^6)" 1 "$S/huge-tiled.tif: claimed size 1000000 x 1000000 px is too large" -- \
  "$CLI" info "$S/huge-tiled.tif"
check "info huge-strip.tif (10^6 x 10^6)" 1 "$S/huge-strip.tif: claimed size 1000000 x 1000000 px is too large" -- \
  "$CLI" info "$S/huge-strip.tif"
check "info huge.png (10^6 x 10^6)" 1 "$S/huge.png: claimed size 1000000 x 1000000 px is too large" -- \
  "$CLI" info "$S/huge.png"
check "info text.svs" 1 "$S/text.svs: not a slide or image (unrecognised format)" -- "$CLI" info "$S/text.svs"
check "info random.ndpi" 1 "$S/random.ndpi: not a slide or image" -- "$CLI" info "$S/random.ndpi"
check "info folder.svs (a folder)" 1 "$S/folder.svs: is a directory, not a slide file" -- "$CLI" info "$S/folder.svs"
check "info tiff-named.png (wrong extension)" 0 "" -- "$CLI" info "$S/tiff-named.png"
grep -q "1024" "$WORK/out.txt" || fail "tiff-named.png: size not printed"
check "info png-named.tif (wrong extension)" 0 "" -- "$CLI" info "$S/png-named.tif"
if [[ $(id -u) == 0 ]]; then
  rows+=("$(printf '%-52s | %s | %s' "info unreadable.tif (chmod 000)" "-" "skipped: running as root, permissions ignored")")
  echo "skip: unreadable.tif — running as root, chmod 000 does not stop reading"
else
  check "info unreadable.tif (chmod 000)" 1 "$S/unreadable.tif: cannot read file: Permission denied" -- \
    "$CLI" info "$S/unreadable.tif"
fi
P="$C/paths/caf"$'\xe9'"-"$'\xff\xfe'"/stack"
check "info non-UTF-8 path" 0 "" -- "$CLI" info "$P/section-01.tif"
check "info missing file, non-UTF-8 path" 1 "$P/missing.tif: file not found" -- "$CLI" info "$P/missing.tif"

# --- stacks (register) ---
T=$C/tiny
roi=400,400,200,200,v1
check "register stacks/one (1 section)" 0 "" -- "$CLI" register --stack "$C/stacks/one" --roi $roi --out "$WORK/one" -q
[[ -f $WORK/one/transforms.json ]] || fail "one section: no transforms.json"
check "register stacks/notissue (white middle)" 0 "" -- "$CLI" register --stack "$C/stacks/notissue" --roi $roi \
  --whole-only --out "$WORK/notissue" -q
grep -q "section-02.tif.*fallback\|fallback" "$WORK/notissue/report.csv" || fail "white section not flagged in report.csv"
grep -q "flagged" "$WORK/out.txt" || fail "no summary line"
check "register stacks/badmiddle (truncated slice 2)" 4 "" -- "$CLI" register --stack "$C/stacks/badmiddle" --roi $roi \
  --whole-only --out "$WORK/badmiddle" -q
grep -q "1 failed" "$WORK/out.txt" || fail "badmiddle: summary does not count the failed pair: $(cat "$WORK/out.txt")"
grep -q "badmiddle/section-02.tif: cannot read the TIFF header" "$WORK/badmiddle/report.json" ||
  fail "badmiddle: report.json does not name the damaged slice"
check "register stacks/withdir (folder section-02.tif)" 0 "" -- "$CLI" register --stack "$C/stacks/withdir" --roi $roi \
  --whole-only --out "$WORK/withdir" -q
[[ $(grep -c '"file"' "$WORK/withdir/transforms.json") == 2 ]] || fail "withdir: the folder was taken as a slice"
check "register files incl. a folder" 4 "" -- "$CLI" register --stack "$C/stacks/withdir/section-01.tif" \
  "$C/stacks/withdir/section-02.tif" --roi $roi --whole-only --out "$WORK/withdir2" -q
grep -q "is a directory, not a slide file" "$WORK/withdir2/report.json" || fail "withdir2: reason not in report.json"
check "register unreadable reference" 1 "$S/truncated.tif: cannot read the TIFF header" -- \
  "$CLI" register --stack "$S/truncated.tif" "$T/section-02.tif" --reference 1 --roi $roi --out "$WORK/badref" -q
check "register ROI outside" 2 "outside the reference slice" -- "$CLI" register --stack "$T" --roi 2000,2000,50,50 \
  --out "$WORK/roi1" -q
check "register ROI partly outside" 2 "outside the reference slice" -- "$CLI" register --stack "$T" \
  --roi 1000,10,50,50 --out "$WORK/roi2" -q
check "register ROI zero area" 2 "width and height must be positive" -- "$CLI" register --stack "$T" --roi 5,5,0,0 \
  --out "$WORK/roi3" -q
check "register ROI not numbers" 2 "'1e3' is not a whole number" -- "$CLI" register --stack "$T" --roi 1e3,5,10,10 \
  --out "$WORK/roi4" -q
check "register ROI on the edge (2 sections)" 0 "" -- "$CLI" register --stack "$T/section-01.tif" "$T/section-02.tif" \
  --roi 824,824,200,200 --out "$WORK/edge" -q
for o in roi1 roi2 roi3 roi4 badref; do [[ -e $WORK/$o/transforms.json ]] && fail "$o: a result was written"; done

# --- parameter files ---
J=$C/json
check "register --params params-inf.json" 1 "$J/params-inf.json: not valid JSON" -- "$CLI" register --stack "$T" \
  --roi $roi --params "$J/params-inf.json" --out "$WORK/p1" -q
check "register --params params-nan.json" 1 "$J/params-nan.json: not valid JSON" -- "$CLI" register --stack "$T" \
  --roi $roi --params "$J/params-nan.json" --out "$WORK/p2" -q
check "register --params params-string.json" 2 "$J/params-string.json: invalid parameters:" -- "$CLI" register \
  --stack "$T" --roi $roi --params "$J/params-string.json" --out "$WORK/p3" -q
check "register --params params-truncated.json" 1 "$J/params-truncated.json: not valid JSON" -- "$CLI" register \
  --stack "$T" --roi $roi --params "$J/params-truncated.json" --out "$WORK/p4" -q
check "register --params params-empty.json" 1 "$J/params-empty.json: not valid JSON" -- "$CLI" register \
  --stack "$T" --roi $roi --params "$J/params-empty.json" --out "$WORK/p5" -q
check "register --params missing file" 1 "$J/nope.json: cannot open file" -- "$CLI" register \
  --stack "$T" --roi $roi --params "$J/nope.json" --out "$WORK/p6" -q
check "register --out is a file" 2 "output path exists and is not a folder" -- "$CLI" register --stack "$T" \
  --roi $roi --out "$J/params-valid.json" -q

# --- evaluation: transforms and masks ---
check "evaluate damaged transforms (inf)" 1 "transforms.json: not valid JSON" -- bash -c \
  "mkdir -p '$WORK/ev-inf' && cp '$J/transforms-inf.json' '$WORK/ev-inf/transforms.json' && \
   '$CLI' evaluate --stack '$T' --out '$WORK/ev-inf'"
check "register eval/ (3x3 and empty lumen mask)" 0 "" -- "$CLI" register --stack "$C/eval" --rois-from "$C/eval" \
  --whole-only --out "$WORK/eval" -q
check "evaluate eval/ (empty mask file)" 1 "masks/section-03_v1.png: cannot read lumen mask" -- \
  "$CLI" evaluate --stack "$C/eval" --out "$WORK/eval"

# --- results no registration produces (issue 16): refused by every reader, file and field named ---
for c in singular 1e300; do
  case $c in
    singular) field="transforms.slices[1].rois[0].matrix: singular matrix" ;;
    1e300) field="transforms.slices[1].whole_tissue: scale 1e+300 outside [0.001, 1000]" ;;
  esac
  check "export --registration reg-$c" 1 "$J/reg-$c/transforms.json: $field" -- "$CLI" export \
    --registration "$J/reg-$c" --what roi-stack --roi v1 --out "$WORK/export-$c" -q
  check "lumen --registration reg-$c" 1 "$J/reg-$c/transforms.json: $field" -- "$CLI" lumen \
    --registration "$J/reg-$c" --out "$WORK/lumen-$c" -q
  check "evaluate reg-$c" 1 "transforms.json: $field" -- bash -c \
    "cp -r '$J/reg-$c' '$WORK/ev-$c' && '$CLI' evaluate --stack '$T' --out '$WORK/ev-$c'"
  check "rois reg-$c/transforms.json" 1 "$J/reg-$c/transforms.json: $field" -- "$CLI" rois "$J/reg-$c/transforms.json"
  [[ -z $(find "$WORK/export-$c" "$WORK/lumen-$c" -type f 2>/dev/null) ]] || fail "reg-$c: files written"
done
F=$C/maskfolders
check "mesh maskfolders/valid" 0 "" -- "$CLI" mesh --masks "$F/valid" --out "$WORK/mesh-valid.stl" -q
[[ -s $WORK/mesh-valid.stl ]] || fail "mesh of the valid mask folder: no STL"
check "mesh maskfolders/downsample-1e300" 1 "$F/downsample-1e300/masks.json: downsample: must be in [0.001, 1000]" \
  -- "$CLI" mesh --masks "$F/downsample-1e300" --out "$WORK/mesh-ds.stl" -q
check "mesh maskfolders/box-negative" 1 "$F/box-negative/masks.json: box: must lie in the reference slice" \
  -- "$CLI" mesh --masks "$F/box-negative" --out "$WORK/mesh-box.stl" -q
check "export --masks maskfolders/mpp-negative" 1 "$F/mpp-negative/masks.json: mpp[0]: must be in [0, 1000], got -0.5" \
  -- "$CLI" export --registration "$J/reg-valid" --what masks --masks "$F/mpp-negative" --out "$WORK/export-mpp" -q
for o in mesh-ds.stl mesh-box.stl export-mpp; do [[ -e $WORK/$o ]] && fail "$o: written from an absurd mask folder"; done

# --- lumen mask import (core/lumen) onto the two-section registration json/reg-valid ---
M=$C/masks
check "lumen --import-masks good" 0 "" -- "$CLI" lumen --registration "$J/reg-valid" --import-masks "$M/good" \
  --out "$WORK/lumen-good" -q
check "lumen --import-masks aspect (300x200)" 1 "$M/aspect/section-02_mask.png: mask is 300x200, its aspect ratio" -- \
  "$CLI" lumen --registration "$J/reg-valid" --import-masks "$M/aspect" --out "$WORK/lumen-aspect" -q
check "lumen --import-masks larger than the slide" 1 "$M/larger/section-02_mask.png: mask is 2048x2048, larger" -- \
  "$CLI" lumen --registration "$J/reg-valid" --import-masks "$M/larger" --out "$WORK/lumen-larger" -q
check "lumen --import-masks empty file" 1 "$M/emptyfile/section-02_mask.png: cannot read mask image" -- \
  "$CLI" lumen --registration "$J/reg-valid" --import-masks "$M/emptyfile" --out "$WORK/lumen-empty" -q
check "lumen --import-masks all-zero mask" 0 "" -- "$CLI" lumen --registration "$J/reg-valid" \
  --import-masks "$M/allzero" --out "$WORK/lumen-zero" -q
grep -aq "empty mask" "$WORK/out.txt" "$WORK/err.txt" "$WORK/lumen-zero"/* 2>/dev/null ||
  fail "all-zero mask: 'empty mask' not reported"
check "lumen --import-masks missing folder" 1 "$M/nope: mask folder does not exist" -- "$CLI" lumen \
  --registration "$J/reg-valid" --import-masks "$M/nope" --out "$WORK/lumen-nope" -q
for o in lumen-aspect lumen-larger lumen-empty lumen-nope; do
  [[ -z $(find "$WORK/$o" -type f 2>/dev/null) ]] || fail "$o: files left after the error: $(find "$WORK/$o" -type f)"
done

# --- odd paths: spaces and non-UTF-8 bytes, in the input and the output folder ---
check "register path with spaces" 0 "" -- "$CLI" register --stack "$C/paths/with space/stack dir" --roi $roi \
  --whole-only --out "$WORK/out dir with space" -q
[[ -f "$WORK/out dir with space/transforms.json" ]] || fail "spaces: no transforms.json"
# Slice paths with bytes invalid in UTF-8: written as {"bytes": hex} in transforms.json, and the
# result reads back (rois lists the ROI from it).
check "register non-UTF-8 path" 0 "" -- "$CLI" register --stack "$P" --roi $roi --whole-only \
  --out "$WORK/out-"$'\xff' -q
[[ -f "$WORK/out-"$'\xff'"/transforms.json" ]] || fail "non-UTF-8 slice path: no transforms.json"
check "rois of a non-UTF-8 result" 0 "" -- "$CLI" rois "$WORK/out-"$'\xff'"/transforms.json"
ls "$WORK/out-"$'\xff'/*.part 2>/dev/null && fail "non-UTF-8: .part files left"

echo
echo "=== CLI robustness cases (${#rows[@]}) ==="
printf '%-52s | %s | %s\n' "case" "exit" "first stderr line"
printf '%s\n' "${rows[@]}"
if ((failures > 0)); then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "all checks passed"

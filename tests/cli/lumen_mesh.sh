#!/usr/bin/env bash
# End to end: register → lumen (segment, then import of its own masks) → mesh in every format;
# bad input gives a clear message and a documented exit code.
source "$(dirname "$0")/lib.sh"
stack=$(tiny_stack)

# Two of the stack's ROIs (v1 and v3) keep the registration short.
mapfile -t rois < <("$CLI" rois "$stack" | grep -E ',v[13]$')
((${#rois[@]} == 2)) || fail "rois: expected v1 and v3, got ${rois[*]}"
"$CLI" register --stack "$stack" --roi "${rois[0]}" --roi "${rois[1]}" --out "$WORK/reg" -q >/dev/null || fail "register failed"

# Segmentation: one mask folder per ROI, Dice files, a plausible mean Dice per ROI.
"$CLI" lumen --registration "$WORK/reg" --out "$WORK/lumen" -q >"$WORK/lumen.txt" || fail "lumen failed: $(cat "$WORK/lumen.txt")"
for f in dice.csv dice.json v1/masks.json v1/section-01.png v1/section-04.png v3/masks.json; do
  [[ -s $WORK/lumen/$f ]] || fail "lumen: missing $f"
done
awk -F, '$2 == "mean" { if ($5 + 0 < 0.8) bad = 1; n++ } END { exit (bad || n != 2) }' "$WORK/lumen/dice.csv" ||
  fail "lumen: mean consecutive Dice below 0.8 (or not 2 ROIs): $(grep mean "$WORK/lumen/dice.csv")"
grep -q "ROI v1: Dice of consecutive sections" "$WORK/lumen.txt" || fail "lumen: summary line missing"
# Every section has a status line and its report in masks.json (the tiny stack's lumens are clean).
(($(grep -c '^  section [0-9]: ok (' "$WORK/lumen.txt") == 8)) || fail "lumen: section status lines: $(cat "$WORK/lumen.txt")"
(($(grep -c '"status": "ok"' "$WORK/lumen/v1/masks.json") == 4)) || fail "lumen: masks.json lacks the section reports"

# Import the written masks back as ROI-local masks, by pattern: the same Dice.
"$CLI" lumen --registration "$WORK/reg" --roi v1 --import-masks "$WORK/lumen/v1" --pattern 'section-{index2}.png' \
  --mask-frame roi --out "$WORK/imported" -q >"$WORK/import.txt" || fail "import failed: $(cat "$WORK/import.txt")"
grep -q "4 of 4 section(s) have a mask" "$WORK/import.txt" || fail "import: match report: $(cat "$WORK/import.txt")"
[[ $(grep '^v1,mean' "$WORK/imported/dice.csv") == $(grep '^v1,mean' "$WORK/lumen/dice.csv") ]] ||
  fail "import: Dice differs from the segmented masks"

# Mesh: every format, the same point count printed, volume and length reported.
for ext in stl ply vtp obj; do
  "$CLI" mesh --masks "$WORK/lumen" --roi v1 --out "$WORK/v1.$ext" -q >"$WORK/mesh-$ext.txt" || fail "mesh .$ext failed"
  [[ -s $WORK/v1.$ext ]] || fail "mesh: no $ext file"
done
grep -Eq "ROI v1: [0-9]+ triangles, [0-9]+ points; volume [0-9]+ um\^3 \([0-9.]+ mm\^3\), length [0-9.]+ um" "$WORK/mesh-stl.txt" ||
  fail "mesh: summary line: $(cat "$WORK/mesh-stl.txt")"
cmp -s "$WORK/mesh-stl.txt" <(sed 's/v1\.vtp/v1.stl/' "$WORK/mesh-vtp.txt") || fail "mesh: stats differ between formats"
grep -q "^note:" "$WORK/mesh-stl.txt" && fail "mesh: a note about um per px on a stack that gives them"
# Slides without um per px (PNG, JPEG): the figures are in level-0 px taken as 1 um, and it says so.
cp -r "$WORK/lumen/v1" "$WORK/nompp"
python3 - "$WORK/nompp/masks.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); m["mpp"] = [0.0, 0.0]; json.dump(m, open(sys.argv[1], "w"))
PY
"$CLI" mesh --masks "$WORK/nompp" --out "$WORK/nompp.stl" -q >"$WORK/nompp.txt" || fail "mesh without um per px failed"
grep -q "^note: the slides give no um per px" "$WORK/nompp.txt" || fail "mesh: no note on unknown um per px: $(cat "$WORK/nompp.txt")"
"$CLI" mesh --masks "$WORK/lumen/v1" --z-scale 0.5 --max-triangles 2000 --out "$WORK/small.vtp" -q >"$WORK/small.txt" ||
  fail "mesh with options failed"
tri=$(head -1 "$WORK/small.txt" | sed -E 's/.*: ([0-9]+) triangles.*/\1/')
((tri <= 2000 && tri > 0)) || fail "mesh: --max-triangles 2000 gave $tri"

# Bad input.
expect_exit 2 "several ROIs .*choose one with --roi" -- "$CLI" mesh --masks "$WORK/lumen" --out "$WORK/x.stl"
expect_exit 2 "unknown mesh format" -- "$CLI" mesh --masks "$WORK/lumen/v1" --out "$WORK/x.xyz"
expect_exit 2 "exists.*--force" -- "$CLI" mesh --masks "$WORK/lumen/v1" --out "$WORK/v1.stl"
expect_exit 1 "transforms\.json" -- "$CLI" lumen --registration "$WORK/nothing" --out "$WORK/l1"
expect_exit 2 "no ROI \"v9\"" -- "$CLI" lumen --registration "$WORK/reg" --roi v9 --out "$WORK/l2"
expect_exit 2 "outside the ROI" -- "$CLI" lumen --registration "$WORK/reg" --roi v1 --seed 1,1 --out "$WORK/l3"
mkdir -p "$WORK/badmasks"
printf 'not a png' >"$WORK/badmasks/section-01_mask.png"
expect_exit 1 "section-01_mask\.png: cannot read mask image" -- "$CLI" lumen --registration "$WORK/reg" --roi v1 \
  --import-masks "$WORK/badmasks" --out "$WORK/l4"
expect_exit 2 "pattern: must be" -- "$CLI" lumen --registration "$WORK/reg" --import-masks "$WORK/badmasks" \
  --pattern fixed.png --out "$WORK/l5"
expect_exit 1 "masks\.json" -- "$CLI" mesh --masks "$WORK/badmasks/none" --out "$WORK/y.stl"
finish

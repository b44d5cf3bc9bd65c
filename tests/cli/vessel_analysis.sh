#!/usr/bin/env bash
# End to end: register -> analyse (the generated stack's true masks, scored against its tube model;
# then the lumen command's masks) -> suggest on the reference slide; bad input gives a clear message.
source "$(dirname "$0")/lib.sh"
stack=$(tiny_stack)

mapfile -t rois < <("$CLI" rois "$stack" | grep -E ',v[13]$')
((${#rois[@]} == 2)) || fail "rois: expected v1 and v3, got ${rois[*]}"
"$CLI" register --stack "$stack" --roi "${rois[0]}" --roi "${rois[1]}" --out "$WORK/reg" -q >/dev/null || fail "register failed"

# The true masks through the registration, scored: every ROI's centre line within 4 um (median).
"$CLI" analyse --masks "$stack" --registration "$WORK/reg" --truth "$stack" --vtp --out "$WORK/an/truth.json" -q \
  >"$WORK/truth.txt" || fail "analyse (truth) failed: $(cat "$WORK/truth.txt")"
for f in truth.json truth.csv truth-centreline.csv truth-v1.vtp truth-v3.vtp; do
  [[ -s $WORK/an/$f ]] || fail "analyse: missing $f"
done
for key in length_um tortuosity volume_um3 branch_points centreline surface_um2; do
  grep -q "\"$key\"" "$WORK/an/truth.json" || fail "analyse: no $key in the JSON"
done
n=$(grep -Ec "^ROI v[13] vs truth: centre line median [0-3]\.[0-9]+ " "$WORK/truth.txt")
((n == 2)) || fail "analyse: centre line not within 4 um of the truth: $(grep 'vs truth' "$WORK/truth.txt")"
awk -F, 'NR > 1 && $2 == "ok" && $3 == "um" && $4 > 5 { n++ } END { exit n != 2 }' "$WORK/an/truth.csv" ||
  fail "analyse: figures CSV: $(cat "$WORK/an/truth.csv")"

# The lumen command's masks: a 'lumen --out' folder, one ROI.
"$CLI" lumen --registration "$WORK/reg" --out "$WORK/lumen" -q >/dev/null || fail "lumen failed"
"$CLI" analyse --masks "$WORK/lumen" --roi v1 --out "$WORK/an/seg.json" -q >"$WORK/seg.txt" ||
  fail "analyse (segmented) failed: $(cat "$WORK/seg.txt")"
grep -Eq "^ROI v1: length [0-9.]+ um \(trunk [0-9.]+, tortuosity [0-9.]+\), mean radius [0-9.]+ um" "$WORK/seg.txt" ||
  fail "analyse: summary line: $(cat "$WORK/seg.txt")"

# A section the lumen step flagged (a leak) is analysed as it is, with a note naming it.
cp -r "$WORK/lumen" "$WORK/lumen-flagged"
sed -i -E -e '0,/"status": *"ok"/s//"status": "flagged"/' -e '0,/"flags": *\[\]/s//"flags": ["leak: test"]/' \
  "$WORK/lumen-flagged/v1/masks.json"
grep -q '"flagged"' "$WORK/lumen-flagged/v1/masks.json" || fail "test set-up: no section flagged"
"$CLI" analyse --masks "$WORK/lumen-flagged" --roi v1 --out "$WORK/an/flagged.json" -q >"$WORK/flagged.txt" ||
  fail "analyse (flagged) failed: $(cat "$WORK/flagged.txt")"
grep -Eq "note: the lumen step flagged section\(s\) [0-9]+ \(leak: test\)" "$WORK/flagged.txt" ||
  fail "analyse: no note on the flagged section: $(cat "$WORK/flagged.txt")"
grep -q "the lumen step flagged" "$WORK/an/flagged.json" || fail "analyse: the JSON lacks the note"

# Suggestion on the reference slide: x,y,w,h,name,score lines, best first, that register --roi takes.
"$CLI" suggest "$stack/section-01.tif" -q --json "$WORK/suggest.json" >"$WORK/suggest.txt" || fail "suggest failed"
grep -Eq '^[0-9]+,[0-9]+,[0-9]+,[0-9]+,s1,[01]\.[0-9]{3}$' "$WORK/suggest.txt" ||
  fail "suggest: output: $(cat "$WORK/suggest.txt")"
sort -t, -k6,6 -r -c "$WORK/suggest.txt" 2>/dev/null || fail "suggest: not best first"
grep -q '"wsistack-suggestions"' "$WORK/suggest.json" || fail "suggest: no JSON"
"$CLI" register --stack "$stack" --roi "$(head -1 "$WORK/suggest.txt" | cut -d, -f1-5)" --out "$WORK/reg-s1" -q \
  >/dev/null || fail "register does not take the suggested box"

# Scored against the stack's lumens: the tiny stack's reference lumens are found, the JSON says so.
"$CLI" suggest "$stack/section-01.tif" -q --truth "$stack" --json "$WORK/suggest-truth.json" >/dev/null \
  2>"$WORK/suggest-truth.txt" || fail "suggest --truth failed: $(cat "$WORK/suggest-truth.txt")"
grep -Eq '^wsistack-cli: truth: section 1: ([0-9]+) of \1 lumen\(s\) of radius >= 10 px found' \
  "$WORK/suggest-truth.txt" || fail "suggest --truth: not every lumen found: $(cat "$WORK/suggest-truth.txt")"
grep -q '"found_by"' "$WORK/suggest-truth.json" || fail "suggest --truth: no truth in the JSON"

# Bad input.
expect_exit 2 "--out must name a \.json" -- "$CLI" analyse --masks "$WORK/lumen" --out "$WORK/x.txt"
expect_exit 2 "exists.*--force" -- "$CLI" analyse --masks "$WORK/lumen" --roi v1 --out "$WORK/an/seg.json"
expect_exit 1 "no masks of ROI v9" -- "$CLI" analyse --masks "$WORK/lumen" --roi v9 --out "$WORK/y.json"
expect_exit 2 "need --registration" -- "$CLI" analyse --masks "$stack" --out "$WORK/z.json"
expect_exit 1 "file not found" -- "$CLI" suggest "$WORK/none.tif"
expect_exit 2 "maxCount" -- "$CLI" suggest "$stack/section-01.tif" --max 0
mkdir -p "$WORK/other" && cp "$stack/ground_truth.json" "$WORK/other/"
expect_exit 2 "not a section of the generated stack" -- "$CLI" suggest "$stack/section-01.tif" --truth "$WORK/other"
expect_exit 1 "ground_truth.json" -- "$CLI" suggest "$stack/section-01.tif" --truth "$WORK/reg"
finish

#!/usr/bin/env bash
# End to end: synth → info → register (with Dice against the ground truth) → evaluate.
source "$(dirname "$0")/lib.sh"
stack=$(tiny_stack)

"$CLI" info "$stack/section-01.tif" >"$WORK/info.txt" || fail "info failed"
grep -q "vendor:  generic-tiff" "$WORK/info.txt" || fail "info: vendor"
grep -q "level 0: 1024 x 1024" "$WORK/info.txt" || fail "info: level 0 size"
grep -q "mpp:     0.5" "$WORK/info.txt" || fail "info: mpp"

"$CLI" register --stack "$stack" --rois-from "$stack" --masks "$stack" --out "$WORK/out" -q >"$WORK/summary.txt" ||
  fail "register failed: $(cat "$WORK/summary.txt")"
for f in transforms.json params.json report.csv report.json evaluation.csv evaluation.json; do
  [[ -s $WORK/out/$f ]] || fail "missing $f"
done
ls "$WORK/out" | grep -q '\.part$' && fail "a .part file was left behind"
grep -q "registered 4 slices" "$WORK/summary.txt" || fail "summary line missing"

# Dice of the regional stage against the ground-truth ceiling, per ROI, from evaluation.csv:
# roi,vessel,variant,pair,dice,pair_tre_px,tre_px. Threshold from the benchmark: ≥ 0.9 × ceiling.
awk -F, 'NR > 1 && $5 == $5 + 0 { s[$1 "," $3] += $5; n[$1 "," $3]++ }
  END { bad = 0
        for (k in s) { split(k, a, ","); if (a[2] == "regional") { r = s[k] / n[k]; t = s[a[1] ",truth"] / n[a[1] ",truth"]
              printf "%s regional %.3f truth %.3f\n", a[1], r, t; if (r < 0.9 * t) bad = 1 } }
        exit bad }' "$WORK/out/evaluation.csv" || fail "regional Dice below 0.9 x ceiling"

# evaluate re-scores the same result identically.
cp "$WORK/out/evaluation.csv" "$WORK/first.csv"
"$CLI" evaluate --stack "$stack" --out "$WORK/out" >"$WORK/evaluate.txt" || fail "evaluate failed"
cmp -s "$WORK/first.csv" "$WORK/out/evaluation.csv" || fail "evaluate differs from register --masks"
# The vessel's geometry: lumen centre error against the true rigid transforms (0 for the truth
# itself) and the tilt, per variant, in the summary and in evaluation.json.
grep -Eq "^  regional .*lumen centre error median [0-9.]+ px \(p95 [0-9.]+\) +tilt [0-9.]+°" "$WORK/evaluate.txt" ||
  fail "no lumen centre error / tilt for regional: $(cat "$WORK/evaluate.txt")"
python3 - "$WORK/out/evaluation.json" <<'PY' || fail "evaluation.json geometry"
import json, sys
for v in json.load(open(sys.argv[1]))["vessels"]:
    # (No "regional" variant where the regional stage kept the whole-tissue transforms: the same.)
    t, r = v["variants"]["truth"], v["variants"].get("regional", v["variants"]["whole-tissue"])
    assert t["lumen_error_median_px"] == 0, t["lumen_error_median_px"]
    assert 0 <= t["tilt_deg"] <= 90 and 0 <= r["tilt_deg"] <= 90
    assert len(r["lumen_error_px"]) == len(r["tre_px"])
    # The tissue landmarks around the ROI: measured for every pair, and the local truth (their own
    # rigid motion) is its own lumen centres' reference.
    assert len(r["tissue_pair_tre_px"]) == len(r["pair_tre_px"]) and r["tissue_pair_tre_median_px"] is not None
    assert v["variants"]["truth-local"]["lumen_error_local_median_px"] == 0
PY

# A second run into the same folder needs --force; the first result stays intact.
sum=$(md5sum <"$WORK/out/transforms.json")
expect_exit 2 "not empty.*--force" -- "$CLI" register --stack "$stack" --roi 100,100,200,200 --out "$WORK/out"
[[ $(md5sum <"$WORK/out/transforms.json") == "$sum" ]] || fail "refused run changed the earlier result"

# Parameters round-trip: the written params.json is accepted back. An unnamed --roi is named as the
# GUI names it ("ROI k", never a name another box has).
"$CLI" register --stack "$stack" --rois-from "$stack" --params "$WORK/out/params.json" --whole-only \
  --roi 100,100,200,200 --roi 400,400,200,200,"ROI 2" --roi 600,600,200,200 --out "$WORK/whole" -q >/dev/null ||
  fail "register with params.json failed"
names=$(python3 -c 'import json,sys; print(",".join(r["name"] for r in json.load(open(sys.argv[1]))["rois"]))' \
  "$WORK/whole/transforms.json")
[[ $names == "ROI 1,ROI 2,ROI 3,"* ]] || fail "default ROI names: $names"

# --whole-only needs no box: one ROI "whole", the reference slide's level 0.
"$CLI" register --stack "$stack" --whole-only --out "$WORK/whole-only" -q >/dev/null || fail "--whole-only without --roi failed"
python3 -c 'import json,sys
t = json.load(open(sys.argv[1]))
assert [(r["name"], r["box"]) for r in t["rois"]] == [("whole", [0, 0, 1024, 1024])], t["rois"]' \
  "$WORK/whole-only/transforms.json" || fail "--whole-only ROI not the whole reference slide"
expect_exit 2 "at least one --roi" -- "$CLI" register --stack "$stack" --out "$WORK/no-roi"
expect_exit 2 "slice 99 does not exist" -- "$CLI" register --stack "$stack" --whole-only --reference 99 --out "$WORK/no-ref"

# Flagged pairs are listed under the summary with the reason: every regional correction counts as a
# jump here (and a coarse whole-tissue estimate makes the regional stage correct every pair).
echo '{"regional": {"maxPairShiftFraction": 1e-9}, "wholeTissue": {"refine": {"maxSide": 128, "levels": 1}}}' >"$WORK/jump.json"
"$CLI" register --stack "$stack" --roi 300,300,200,200,v --params "$WORK/jump.json" --out "$WORK/jump" -q \
  >"$WORK/jump.txt" || fail "register with the jump parameters failed"
grep -Eq "^  check: slice [0-9] onto [0-9]: v pair-shift-too-large" "$WORK/jump.txt" ||
  fail "flagged pairs not listed with their reason: $(cat "$WORK/jump.txt")"

# The stack-level solution: one more summary line, the residuals in report.json, and the evaluation
# line of the pairs worse than the true rigid transforms.
echo '{"stack": {"skipPairs": true}}' >"$WORK/skip.json"
"$CLI" register --stack "$stack" --rois-from "$stack" --masks "$stack" --params "$WORK/skip.json" --out "$WORK/skip" \
  -q >"$WORK/skip.txt" || fail "register with skip pairs failed"
grep -Eq "^stack-level solution over [1-9][0-9]* skip pair\(s\): pair residual median [0-9.]+ px" "$WORK/skip.txt" ||
  fail "no stack-level line: $(cat "$WORK/skip.txt")"
python3 -c 'import json,sys
pairs = json.load(open(sys.argv[1]))["pairs"]
assert any(r["stack"]["skip_fixed"] >= 0 for p in pairs for r in p["rois"]), "no skip pair in report.json"' \
  "$WORK/skip/report.json" || fail "report.json: no stack entries"
grep -Eq "regional: [0-9]+ of [0-9]+ pairs more than 2 px worse than the true rigid transforms" "$WORK/skip.txt" ||
  fail "evaluation summary without the pairs worse than the truth: $(cat "$WORK/skip.txt")"
finish

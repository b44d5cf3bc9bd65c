#!/usr/bin/env bash
# synth --stains / --lumen-content: the protocols reach ground_truth.json, a bad name is a usage error.
source "$(dirname "$0")/lib.sh"

"$CLI" synth --preset tiny --sections 3 --stains he,cd31 --lumen-content 1 --out "$WORK/stack" >"$WORK/out.txt" 2>&1 ||
  fail "synth --stains failed: $(cat "$WORK/out.txt")"
gt() { python3 -c "import json,sys; g=json.load(open(sys.argv[1])); print($1)" "$WORK/stack/ground_truth.json"; }
protocols=$(gt "','.join(s['stain']['protocol'] for s in g['sections'])")
[[ $protocols == "he,cd31,he" ]] || fail "protocols per section: '$protocols', expected he,cd31,he"
content=$(gt "min(v['content_fraction'] for s in g['sections'] for v in s['vessels']) > 0.1")
[[ $content == "True" ]] || fail "--lumen-content 1 left a lumen without content"
grep -q '"stains"' "$WORK/stack/synth_params.json" || fail "synth_params.json lacks stains"

expect_exit 2 "unknown stain protocol 'cd13'" -- "$CLI" synth --preset tiny --stains he,cd13 --out "$WORK/bad"
[[ ! -e $WORK/bad/section-01.tif ]] || fail "a rejected synth wrote sections"
expect_exit 2 "lumenContent" -- "$CLI" synth --preset tiny --lumen-content 2 --out "$WORK/bad2"
finish

#!/usr/bin/env bash
# wsistack-cli map and the merged field (issue 14): points through a ROI's transform, the whole-tissue
# transform and the merged field, there and back; bad point lists and arguments are clear errors;
# export --what field and whole-stack --field.
source "$(dirname "$0")/lib.sh"
stack=$(tiny_stack)
reg=$WORK/reg
"$CLI" register --stack "$stack" --rois-from "$stack" --out "$reg" -q >/dev/null || fail "register failed"
roi=$(grep -o '"name": *"[^"]*"' "$reg/transforms.json" | head -1 | sed 's/.*: *"\(.*\)"/\1/')
printf 'x,y\n100,200\n512.5,400.25\n900,950\n0,0\n' >"$WORK/pts.csv"

map() { "$CLI" map --registration "$reg" --section 2 "$@" 2>"$WORK/map.err"; }
# same A B TOL: two point lists agree within TOL px, line by line
same() {
  python3 - "$1" "$2" "$3" <<'PY' || fail "$1 and $2 differ by more than $3 px"
import sys
a, b = (open(p).read().split() for p in sys.argv[1:3])
assert a[0] == b[0] == "x,y" and len(a) == len(b), (a[:2], b[:2], len(a), len(b))
d = max(abs(float(u) - float(v)) for p, q in zip(a[1:], b[1:]) for u, v in zip(p.split(","), q.split(",")))
sys.exit(0 if d <= float(sys.argv[3]) else 1)
PY
}
for how in "--roi $roi" "--field whole-tissue" "--field merged" ""; do
  tag=$(printf '%s' "$how" | tr -c 'a-z0-9' '_')
  map --points "$WORK/pts.csv" $how >"$WORK/fwd$tag.csv" || fail "map $how: $(cat "$WORK/map.err")"
  (($(wc -l <"$WORK/fwd$tag.csv") == 5)) || fail "map $how: expected a header and 4 points"
  map --points "$WORK/fwd$tag.csv" $how --inverse --out "$WORK/back$tag.csv" || fail "map --inverse $how"
  same "$WORK/pts.csv" "$WORK/back$tag.csv" 0.01
done
same "$WORK/fwd.csv" "$WORK/fwd__field_merged.csv" 0  # merged is the default
# The whole-tissue mapping is transforms.json's matrix of slice 2.
python3 - "$reg/transforms.json" "$WORK/pts.csv" >"$WORK/expected.csv" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))["slices"][2]["whole_tissue"]
print("x,y")
for line in open(sys.argv[2]).read().split()[1:]:
    x, y = map(float, line.split(","))
    print(f"{m[0][0] * x + m[0][1] * y + m[0][2]:.3f},{m[1][0] * x + m[1][1] * y + m[1][2]:.3f}")
PY
same "$WORK/expected.csv" "$WORK/fwd__field_whole_tissue.csv" 0.002
# Leaving every ROI out of the merged field leaves the whole-tissue transform.
leave=$(grep -o '"roi": *"[^"]*"' "$reg/transforms.json" | sed 's/.*: *"\(.*\)"/--leave-out \1/' | sort -u | tr '\n' ' ')
map --points "$WORK/pts.csv" $leave >"$WORK/none.csv" || fail "map $leave: $(cat "$WORK/map.err")"
same "$WORK/none.csv" "$WORK/fwd__field_whole_tissue.csv" 0.002

# Bad input: named file and line, ranges, conflicting options, no overwrite.
printf 'x,y\n1,2\n3,oops\n' >"$WORK/bad.csv"
expect_exit 1 'bad\.csv.*line 3' -- "$CLI" map --registration "$reg" --section 1 --points "$WORK/bad.csv"
printf '1,2\n' >"$WORK/nohead.csv"
expect_exit 1 "nohead\.csv.*header line 'x,y'" -- "$CLI" map --registration "$reg" --section 1 --points "$WORK/nohead.csv"
expect_exit 1 'missing\.csv' -- "$CLI" map --registration "$reg" --section 1 --points "$WORK/missing.csv"
expect_exit 2 'not a section.*0\.\.3' -- "$CLI" map --registration "$reg" --section 9 --points "$WORK/pts.csv"
expect_exit 2 "no ROI named 'nosuch'" -- "$CLI" map --registration "$reg" --section 1 --points "$WORK/pts.csv" --roi nosuch
expect_exit 2 "no ROI named 'nosuch'" -- "$CLI" map --registration "$reg" --section 1 --points "$WORK/pts.csv" --leave-out nosuch
expect_exit 2 'excludes' -- "$CLI" map --registration "$reg" --section 1 --points "$WORK/pts.csv" --roi "$roi" --field merged
expect_exit 2 'exists' -- "$CLI" map --registration "$reg" --section 1 --points "$WORK/pts.csv" --out "$WORK/pts.csv"
expect_exit 1 'transforms\.json' -- "$CLI" map --registration "$WORK/nowhere" --section 1 --points "$WORK/pts.csv"

# The field for other tools, and the whole stack through it or through the whole-tissue matrix.
"$CLI" export --registration "$reg" --what field --downsample 4 --out "$WORK/field" -q >/dev/null 2>"$WORK/field.err" ||
  fail "export --what field: $(cat "$WORK/field.err")"
(($(ls "$WORK/field" | grep -c '^field\.[0-9]*\.mhd$') == 4)) || fail "export field: 4 .mhd expected ($(ls "$WORK/field"))"
grep -q '(Transform "DeformationFieldTransform")' "$WORK/field/TransformParameters.field.1.txt" ||
  fail "export field: transform type"
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert len(j["sections"]) == 4
assert all(s["min_jacobian"] > 0 for s in j["sections"]), j' "$WORK/field/field.json" || fail "field.json"
for f in merged whole-tissue; do
  "$CLI" export --registration "$reg" --what whole-stack --field $f --downsample 4 --out "$WORK/whole-$f" -q \
    >/dev/null 2>"$WORK/whole.err" || fail "export whole-stack --field $f: $(cat "$WORK/whole.err")"
done
cmp -s "$WORK/whole-merged/whole-stack.tif" "$WORK/whole-whole-tissue/whole-stack.tif" &&
  fail "whole-stack: the merged field gave the same pages as the whole-tissue transform"
finish

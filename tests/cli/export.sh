#!/usr/bin/env bash
# wsistack-cli export: every kind from a real registration of the tiny stack, the folder rules
# (non-empty needs --force, inputs are never written, an impossible folder is an IO error) and
# Ctrl+C (exit 3, nothing left).
source "$(dirname "$0")/lib.sh"
stack=$(tiny_stack)
reg=$WORK/reg
"$CLI" register --stack "$stack" --rois-from "$stack" --out "$reg" -q >/dev/null || fail "register failed"
roi=$(grep -o '"name": *"[^"]*"' "$reg/transforms.json" | head -1 | sed 's/.*: *"\(.*\)"/\1/')
nroi=$(grep -c '"name":' "$reg/transforms.json")

run_export() {  # NAME ARGS…: exports into $WORK/NAME, must succeed and leave no .part file
  local name=$1
  shift
  "$CLI" export --registration "$reg" --out "$WORK/$name" -q "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" ||
    fail "export $*: $(cat "$WORK/$name.err")"
  ls "$WORK/$name" 2>/dev/null | grep -q '\.part$' && fail "export $*: a .part file was left behind"
}
run_export roi --what roi-stack --roi "$roi"
[[ -s $WORK/roi/roi-$roi.tif ]] || fail "roi-stack: roi-$roi.tif missing ($(ls "$WORK/roi"))"
grep -aq "ImageJ=1.11a" "$WORK/roi/roi-$roi.tif" || fail "roi-stack: no ImageJ description"
grep -aq "images=4" "$WORK/roi/roi-$roi.tif" || fail "roi-stack: images=4 missing"
run_export whole --what whole-stack --format ome-tiff --downsample 4 --deflate --thickness 5
grep -aq 'SizeZ="4"' "$WORK/whole/whole-stack.ome.tif" || fail "whole-stack: OME-XML SizeZ"
grep -aq 'PhysicalSizeX="2"' "$WORK/whole/whole-stack.ome.tif" || fail "whole-stack: PhysicalSizeX 0.5 µm × 4"
grep -aq 'PhysicalSizeZ="5"' "$WORK/whole/whole-stack.ome.tif" || fail "whole-stack: PhysicalSizeZ"
if command -v xmllint >/dev/null; then  # the OME-XML is well-formed XML
  python3 -c 'import sys; b = open(sys.argv[1], "rb").read(); i = b.find(b"<?xml"); j = b.find(b"</OME>")
sys.stdout.buffer.write(b[i:j + 6])' "$WORK/whole/whole-stack.ome.tif" >"$WORK/ome.xml"
  xmllint --noout "$WORK/ome.xml" 2>"$WORK/xmllint.err" || fail "OME-XML is not well-formed: $(cat "$WORK/xmllint.err")"
  grep -c '<TiffData ' "$WORK/ome.xml" | grep -qx 4 || fail "OME-XML: 4 TiffData expected"
else
  echo "xmllint not installed: OME-XML well-formedness not checked"
fi
run_export transforms --what transforms
cmp -s "$reg/transforms.json" "$WORK/transforms/transforms.json" || fail "transforms.json differs from the registration's"
run_export elastix --what elastix --downsample 2
n=$(ls "$WORK/elastix" | grep -c '^TransformParameters\..*\.txt$')
((n == 4 * (nroi + 1))) || fail "elastix: $n files, expected $((4 * (nroi + 1)))"
grep -q '(Transform "AffineTransform")' "$WORK/elastix/TransformParameters.whole.1.txt" || fail "elastix: transform type"
run_export masks --what masks --masks "$stack"
((($(ls "$WORK/masks" | grep -c '^masks-.*\.tif$')) == nroi)) || fail "masks: one stack per ROI expected"
run_export dice --what dice --masks "$stack" --roi "$roi"
head -1 "$WORK/dice/dice.csv" | grep -q '^roi,pair,section_a,section_b,dice$' || fail "dice.csv header"
grep -Eq "^$roi,mean,,,0\.[5-9]" "$WORK/dice/dice.csv" || fail "dice: mean Dice of a registered vessel below 0.5"
run_export geojson --what geojson --masks "$stack"
(($(ls "$WORK/geojson" | grep -c '\.geojson$') == 4)) || fail "geojson: one file per section expected ($(ls "$WORK/geojson"))"
python3 - "$WORK/geojson/section-02.geojson" "$nroi" <<'PY' || fail "geojson: not QuPath's FeatureCollection"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["type"] == "FeatureCollection", j["type"]
kinds = [f["properties"]["classification"]["name"] for f in j["features"]]
assert kinds.count("ROI") == int(sys.argv[2]) and kinds.count("Lumen") >= 1, kinds
for f in j["features"]:
    assert f["geometry"]["type"] in ("Polygon", "MultiPolygon") and f["properties"]["name"]
    ring = f["geometry"]["coordinates"][0] if f["geometry"]["type"] == "Polygon" else f["geometry"]["coordinates"][0][0]
    assert ring[0] == ring[-1] and len(ring) >= 4
PY

# Folder rules.
expect_exit 2 "not empty.*--force" -- "$CLI" export --registration "$reg" --what transforms --out "$WORK/roi" -q
expect_exit 2 "refusing to overwrite an input" -- "$CLI" export --registration "$reg" --what transforms --out "$reg" --force -q
touch "$WORK/afile"
expect_exit 1 "io: $WORK/afile/x: cannot create the export folder" -- \
  "$CLI" export --registration "$reg" --what transforms --out "$WORK/afile/x" -q
expect_exit 2 "no ROI named 'nope'" -- "$CLI" export --registration "$reg" --what roi-stack --roi nope --out "$WORK/x" -q
[[ -e $WORK/x ]] && fail "a failed export left its folder"

# Ctrl+C: a long export (the tiny stack's sections repeated 400 times) stops with exit 3, nothing left.
long=$WORK/long
mkdir -p "$long"
{
  echo '{"format":"wsistack-transforms","format_version":1,"reference":0,"rois":[{"name":"r","box":[0,0,1024,1024]}],"slices":['
  for ((i = 0; i < 400; ++i)); do
    f=$stack/section-0$((i % 4 + 1)).tif
    ((i > 0)) && echo ','
    echo "{\"index\":$i,\"file\":\"$f\",\"whole_tissue\":[[1,0,0],[0,1,0],[0,0,1]],\"rois\":[{\"regional\":[[1,0,0],[0,1,0],[0,0,1]],\"matrix\":[[1,0,0],[0,1,0],[0,0,1]]}]}"
  done
  echo ']}'
} >"$long/transforms.json"
"$CLI" export --registration "$long" --what roi-stack --out "$WORK/cancelled" -q >/dev/null 2>"$WORK/cancel.err" &
pid=$!
wait_for_sigint_handler $pid || fail "the CLI did not install its SIGINT handler within 20 s"
sleep 0.3
kill -INT $pid
wait $pid
code=$?
[[ $code == 3 ]] || fail "exit code $code after SIGINT, expected 3 ($(cat "$WORK/cancel.err"))"
[[ -e $WORK/cancelled ]] && fail "files left after cancel: $(ls -A "$WORK/cancelled")"
finish

#!/usr/bin/env bash
# Bad input through the CLI: each a clear message naming the file and the reason, a documented
# exit code, never a crash.
source "$(dirname "$0")/lib.sh"
stack=$(tiny_stack)

expect_exit 1 "missing\.svs: file not found" -- "$CLI" info "$WORK/missing.svs"
: >"$WORK/empty.tif"
expect_exit 1 "empty\.tif: .*empty" -- "$CLI" info "$WORK/empty.tif"
echo "hello" >"$WORK/text.svs"
expect_exit 1 "text\.svs: not a slide or image" -- "$CLI" info "$WORK/text.svs"
head -c 20000 "$stack/section-01.tif" >"$WORK/truncated.tif"
expect_exit 1 "truncated\.tif" -- "$CLI" info "$WORK/truncated.tif"
mkdir -p "$WORK/empty-folder"
expect_exit 1 "no slides found" -- "$CLI" register --stack "$WORK/empty-folder" --roi 1,1,10,10 --out "$WORK/o1"
expect_exit 2 "outside the reference slice" -- "$CLI" register --stack "$stack" --roi 5000,5000,100,100 --out "$WORK/o2"
expect_exit 2 "width and height must be positive" -- "$CLI" register --stack "$stack" --roi 10,10,0,10 --out "$WORK/o3"
expect_exit 2 "expected x,y,w,h" -- "$CLI" register --stack "$stack" --roi 10,10 --out "$WORK/o4"
echo '{"regional": {"levels": 0}}' >"$WORK/bad-params.json"
expect_exit 2 "bad-params\.json: invalid parameters" -- "$CLI" register --stack "$stack" --roi 100,100,200,200 \
  --params "$WORK/bad-params.json" --out "$WORK/o5"
grep -q "regional.levels: must be in \[1, 8\], got 0" "$WORK/err.txt" || fail "bad params: field not named"
echo '{"regional": ' >"$WORK/truncated-params.json"
expect_exit 1 "truncated-params\.json: not valid JSON" -- "$CLI" register --stack "$stack" --roi 100,100,200,200 \
  --params "$WORK/truncated-params.json" --out "$WORK/o6"
expect_exit 2 "" -- "$CLI" register --roi 1,1,1,1
expect_exit 2 "" -- "$CLI" frobnicate
for o in o1 o2 o3 o4 o5 o6; do [[ -e $WORK/$o/transforms.json ]] && fail "$o: a result was written"; done
"$CLI" --version | grep -Eq "^wsistack-cli [0-9]+\.[0-9]+\.[0-9]+" || fail "--version"
finish

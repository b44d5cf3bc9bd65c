#!/usr/bin/env bash
# The cohort workflow on one machine (issue 15): a cohort of a generated stack (ROIs 'generated'),
# a stack mixed from two tissues (its middle pair is misregistered and must be flagged), a stack
# with an unreadable section (it finishes, that pair failed: 'partial'), a stack whose slides are
# missing and a row with a bad reference. The good stacks finish, the bad ones are reported with
# their errors; the workflow's transforms are the same bytes as 'wsistack-cli
# register' run by hand; a rerun redoes only the failed stacks; the report page is opened in a real
# headless Chromium (screenshot report.png, and the DOM after load: every picture loaded).
source "$(dirname "$0")/workflow_lib.sh"
need_commands snakemake chromium
start_time=$SECONDS

data=$WORK/data
tiny_stack "$data/gen" 1
tiny_stack "$data/other" 2
mkdir -p "$data/mixed" "$data/broken"
cp "$data/gen/section-01.tif" "$data/gen/section-02.tif" "$data/mixed/"
cp "$data/other/section-03.tif" "$data/other/section-04.tif" "$data/mixed/"
cp "$data/gen/section-01.tif" "$data/broken/"
printf 'not a slide' >"$data/broken/section-02.tif"
v1=$(roi_boxes "$data/gen" v1)
cat >"$WORK/cohort.tsv" <<EOF
# a test cohort
stack	slides	rois	reference	params
gen	data/gen	generated
mixed	data/mixed	$v1
broken	data/broken	$v1
missing	data/nowhere	$v1
badrow	data/gen	$v1	first
sugg	data/other	suggest	1
EOF
out=$WORK/out
run() { (cd "$WORK" && snakemake -s "$SNAKEFILE" --config sheet=cohort.tsv out="$out" -j 2 --keep-going "$@"); }

run >"$WORK/run1.log" 2>&1 && fail "run 1 should fail (two stacks cannot run)"
echo "run 1: $((SECONDS - start_time)) s"
summary=$out/cohort/summary.csv
[[ -s $summary && -s $out/cohort/report.html ]] || fail "no cohort report after a failed run: $(tail -5 "$WORK/run1.log")"
[[ $(cut -d, -f1 "$summary" | tail -n +2 | sort -u | paste -sd' ') == "badrow broken gen missing mixed sugg" ]] ||
  fail "summary should list every stack: $(cut -d, -f1 "$summary" | sort -u | paste -sd' ')"
[[ $(grep -c '^gen,v[1-4],ok,' "$summary") == 4 ]] || fail "gen: 4 ROIs ok expected: $(grep '^gen,' "$summary")"
dice=$(csv_field "$summary" gen v1 dice_mean)
"$PY" -c "import sys; sys.exit(not float('${dice:-0}') > 0.8)" || fail "gen v1: Dice mean '$dice' not > 0.8"
[[ $(csv_field "$summary" mixed v1 status) == ok ]] || fail "mixed: should finish: $(grep '^mixed,' "$summary")"
(($(csv_field "$summary" mixed v1 flagged_pairs) >= 1)) || fail "mixed: the pair across tissues should be flagged"
[[ $(grep '^gen,' "$summary" | cut -d, -f7 | paste -sd' ') == "0 0 0 0" ]] ||
  fail "gen (registered as its truth) should have no flagged pair: $(grep '^gen,' "$summary")"
[[ $(csv_field "$summary" broken v1 status),$(csv_field "$summary" broken v1 failed_pairs) == partial,1 ]] ||
  fail "broken: should finish with its pair failed: $(grep '^broken,' "$summary")"
csv_field "$summary" broken v1 error | grep -q "section-02.tif: not a slide" || fail "broken: the error should name the slide"
[[ $(csv_field "$summary" missing v1 status),$(csv_field "$summary" missing v1 stage) == failed,register ]] ||
  fail "missing: should fail at register: $(grep '^missing,' "$summary")"
csv_field "$summary" missing v1 error | grep -q "wsistack-cli: .*nowhere" || fail "missing: the CLI's error should name the folder"
csv_field "$summary" badrow v1 error | grep -q "reference 'first'" || fail "badrow: the error should name the reference"
(($(csv_field "$summary" gen v1 stack_peak_rss_mb) > 50)) || fail "gen: peak RSS not measured"

# rois 'suggest': the boxes 'wsistack-cli suggest' finds on the reference slide (index 1), best 3.
suggested=$("$CLI" suggest "$data/other/section-02.tif" --max 3 -q | cut -d, -f1-5 | paste -sd' ')
registered=$("$CLI" rois "$out/stacks/sugg/register/transforms.json" | paste -sd' ')
[[ -n $suggested && $registered == "$suggested" ]] || fail "sugg: registered ROIs '$registered' != suggested '$suggested'"
[[ $(csv_field "$summary" sugg '*' status) == ok ]] || fail "sugg: not ok: $(grep '^sugg,' "$summary")"

# The same transforms as the CLI run by hand on that stack (the workflow gives each job one thread).
"$CLI" register --stack "$data/gen" --rois-from "$data/gen" --out "$WORK/by-hand" -q >/dev/null
cmp "$WORK/by-hand/transforms.json" "$out/stacks/gen/register/transforms.json" ||
  fail "gen: transforms.json differs from 'wsistack-cli register' by hand"

# The vessel analysis: the figures 'wsistack-cli analyse' gives on the workflow's masks by hand, in
# the summary; a ROI with a lumen in one section only (broken) is reported, not measured.
"$CLI" analyse --masks "$out/stacks/gen/lumen" --out "$WORK/analyse-by-hand/vessels.json" -q >/dev/null
analysed=$out/stacks/gen/analyse/vessels.csv
cmp "$WORK/analyse-by-hand/vessels.csv" "$analysed" || fail "gen: analyse differs from by hand"
radius=$("$PY" -c "import csv; print([r['mean_radius'] for r in csv.DictReader(open('$analysed')) if r['roi'] == 'v2'][0])")
[[ $(csv_field "$summary" gen v2 mean_radius_um) == "$radius" ]] || fail "gen v2: summary radius != analyse's $radius"
"$PY" -c "import sys; sys.exit(not 5 < float('${radius:-0}') < 40)" || fail "gen v2: mean radius '$radius' um implausible"
[[ -z $(csv_field "$summary" broken v1 mean_radius_um) ]] || fail "broken: a one-section lumen should not be measured"

# Resumable: the finished stacks are not run again, the failed ones are.
gen_before=$(fingerprint "$out" gen)
run -n >"$WORK/dry.log" 2>&1
[[ $(stacks_of_jobs "$WORK/dry.log") == "badrow missing" ]] || fail "rerun would redo: '$(stacks_of_jobs "$WORK/dry.log")'"
run >"$WORK/run2.log" 2>&1
[[ $(stacks_of_jobs "$WORK/run2.log") == "badrow missing" ]] || fail "rerun redid: '$(stacks_of_jobs "$WORK/run2.log")'"
[[ $(fingerprint "$out" gen) == "$gen_before" ]] || fail "the rerun touched gen's results"

# Misuse stops before anything runs, with every problem named; the CLI is found on PATH or by cli=.
printf 'stack\tslides\textra\nA\tx\t\nA\ty\t\n' >"$WORK/bad.tsv"
(cd "$WORK" && snakemake -s "$SNAKEFILE" --config sheet=bad.tsv out="$WORK/bad" -n) >"$WORK/bad.log" 2>&1 &&
  fail "a bad sheet should stop the workflow"
for text in "missing column 'rois'" "unknown column 'extra'"; do
  grep -qF "$text" "$WORK/bad.log" || fail "bad sheet: no \"$text\" in $(tail -3 "$WORK/bad.log")"
done
nocli_path=$(tr ':' '\n' <<<"$PATH" | grep -vxF "$(dirname "$CLI")" | paste -sd:)
if ! PATH=$nocli_path command -v wsistack-cli >/dev/null; then # (an installed one would be found)
  (cd "$WORK" && PATH=$nocli_path snakemake -s "$SNAKEFILE" --config sheet=cohort.tsv out="$out" -n) \
    >"$WORK/nocli.log" 2>&1 && fail "without wsistack-cli on PATH the workflow should stop"
  grep -q "wsistack-cli is not on PATH" "$WORK/nocli.log" || fail "no CLI: $(tail -3 "$WORK/nocli.log")"
fi
(cd "$WORK" && PATH=$nocli_path snakemake -s "$SNAKEFILE" --config sheet=cohort.tsv out="$out" cli="$CLI" -n) \
  >"$WORK/cli.log" 2>&1 || fail "cli=PATH: $(tail -3 "$WORK/cli.log")"

# The page in a real browser: a screenshot to look at, and the DOM once loaded.
chrome=(chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking
  --disable-component-update --disable-sync --disable-quic --user-data-dir="$WORK/chromium" --window-size=1280,2400)
url=file://$out/cohort/report.html
timeout 120 "${chrome[@]}" --screenshot="$WORK/report.png" "$url" >"$WORK/chromium.log" 2>&1 ||
  fail "chromium screenshot failed: $(tail -3 "$WORK/chromium.log")"
timeout 120 "${chrome[@]}" --virtual-time-budget=5000 --dump-dom "$url" >"$WORK/dom.html" 2>>"$WORK/chromium.log" ||
  fail "chromium --dump-dom failed: $(tail -3 "$WORK/chromium.log")"
images=$(grep -oE 'data-images="[0-9]+/[0-9]+"' "$WORK/dom.html" | grep -oE '[0-9]+/[0-9]+')
[[ -n $images && ${images%/*} == "${images#*/}" && ${images%/*} -ge 3 ]] ||
  fail "the browser did not load every picture: '${images:-no data-images}'"
for text in "data-stack=\"missing\"" "section-02.tif" "data-pair=\"mixed-v1-" "<svg id=\"dice\"" "tortuosity"; do
  grep -qF "$text" "$WORK/dom.html" || fail "the rendered page lacks $text"
done
"$PY" - "$WORK/report.png" <<'EOF' || fail "report.png is not a rendered page"
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB")
colours = len(set(im.resize((320, 600)).getdata()))
sys.exit(not (im.size == (1280, 2400) and colours > 200))
EOF
echo "report: $WORK/report.png ($images pictures loaded); $((SECONDS - start_time)) s in all"
finish

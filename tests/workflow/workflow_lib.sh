# Helpers for the cohort workflow tests (tests/workflow/*.sh): each gets the CLI path and a scratch
# folder. Exit 77 = skipped (ctest SKIP_RETURN_CODE), only where the test truly cannot run; with
# CI=true a missing requirement is a failure (setup.sh installs everything these tests need).
set -uo pipefail
CLI=$1
WORK=$2
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
SNAKEFILE=$REPO/workflow/Snakefile
PY=/usr/bin/python3 # Debian's python: the one snakemake and Pillow (python3-pil) are installed for
rm -rf "$WORK" && mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
finish() {
  if ((failures > 0)); then
    echo "$failures check(s) failed" >&2
    exit 1
  fi
  echo "all checks passed"
  exit 0
}
cannot_run() {
  if [[ ${CI:-} == true ]]; then
    echo "FAIL (CI): $* — scripts/setup.sh should have made this possible" >&2
    exit 1
  fi
  echo "SKIP: $*" >&2
  exit 77
}
need_commands() {
  local missing=()
  for c in "$@"; do command -v "$c" >/dev/null || missing+=("$c"); done
  ((${#missing[@]} == 0)) || cannot_run "missing ${missing[*]} (bash scripts/setup.sh installs them)"
  "$PY" -c "import PIL" 2>/dev/null || cannot_run "python3-pil missing (bash scripts/setup.sh installs it)"
}
# The CLI on PATH, as the workflow finds it by default.
export PATH="$(dirname "$CLI"):$PATH"

# tiny_stack DIR SEED: a generated stack of 4 x 1024^2 px sections.
tiny_stack() {
  "$CLI" synth --preset tiny --seed "$2" --out "$1" >/dev/null 2>&1 || { echo "synth --seed $2 failed" >&2; exit 1; }
}
# roi_boxes DIR NAMES_REGEX: the generated stack's suggested boxes whose names match, ';'-joined.
roi_boxes() {
  "$CLI" rois "$1" | grep -E ",($2)\$" | paste -sd';'
}

# csv_field FILE STACK ROI COLUMN: one cell of the cohort summary (ROI '*' = the stack's first row).
csv_field() {
  "$PY" - "$@" <<'EOF'
import csv, sys
path, stack, roi, col = sys.argv[1:5]
for r in csv.DictReader(open(path)):
    if r["stack"] == stack and (roi == "*" or r["roi"] == roi):
        print(r[col]); break
EOF
}
# stacks_of_jobs LOG: the stacks whose jobs a snakemake log lists (dry run or real), sorted, unique.
stacks_of_jobs() {
  grep -oE 'stack=[A-Za-z0-9._-]+' "$1" | cut -d= -f2 | sort -u | paste -sd' '
}
# fingerprint DIR STACK: checksum and mtime of each stage's output of a stack.
fingerprint() {
  local f
  for f in register/transforms.json lumen/dice.csv mesh/vessels.tsv analyse/files.txt export/files.txt \
    thumbs/thumbs.txt; do
    [[ -f $1/stacks/$2/$f ]] && echo "$f $(md5sum <"$1/stacks/$2/$f" | cut -c1-32) $(stat -c %Y.%y "$1/stacks/$2/$f")"
  done
}

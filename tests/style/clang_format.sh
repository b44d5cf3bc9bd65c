#!/usr/bin/env bash
# The tree is formatted by its .clang-format (Debian 12's clang-format 14, installed by
# scripts/setup.sh). A file that differs fails this test with the file named; fix it with
#   clang-format-14 -i FILE
set -euo pipefail
root="$1"
fmt=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z "$fmt" ]]; then echo "clang-format is not installed (scripts/setup.sh installs it)"; exit 77; fi
cd "$root"
mapfile -t files < <(find app core ui tests bench fuzz packaging -name '*.cpp' -o -name '*.h' -o -name '*.inl' | sort)
bad=()
for f in "${files[@]}"; do
  if ! "$fmt" --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if ((${#bad[@]})); then
  echo "not formatted by .clang-format (${#bad[@]} of ${#files[@]} files):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "all ${#files[@]} source files formatted"

#!/usr/bin/env bash
# Builds the Debian package of a configured and built tree and checks it.
#   scripts/ci-package.sh BUILD_DIR
# Runs `cpack -G DEB` in BUILD_DIR, then checks: the package's contents (binaries, desktop entry,
# AppStream metainfo, icons, man pages, copyright), its control fields (shlibdeps ran, the
# Recommends), the desktop entry (desktop-file-validate) and the metainfo (appstreamcli validate
# --no-net), that apt could install it (apt-get -s), and runs the extracted wsistack-cli.
# Needs: cpack (cmake), dpkg-deb + dpkg-shlibdeps (dpkg-dev), appstreamcli (appstream),
# desktop-file-validate (desktop-file-utils), file, man (man-db; optional: the man page check).
# Exit status 0 when every check passed; otherwise 1 and a line "ci-package: FAIL: …" per problem.
set -uo pipefail

if [[ $# -ne 1 || ! -f "$1/CMakeCache.txt" ]]; then
  echo "usage: scripts/ci-package.sh BUILD_DIR   (a configured and built CMake tree)" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
failures=0
fail() { echo "ci-package: FAIL: $*"; failures=$((failures + 1)); }
note() { echo "ci-package: $*"; }

declare -A tool_pkg=([cpack]=cmake [dpkg-deb]=dpkg [dpkg-shlibdeps]=dpkg-dev
  [appstreamcli]=appstream [desktop-file-validate]=desktop-file-utils [file]=file)
for t in "${!tool_pkg[@]}"; do
  if ! command -v "$t" >/dev/null; then
    fail "$t is not installed (apt install ${tool_pkg[$t]})"
  fi
done
((failures == 0)) || exit 1

gui=OFF
grep -q '^WSI_BUILD_GUI:BOOL=ON' "$build/CMakeCache.txt" && gui=ON
app_id=io.github.wsistack.WSIStack

# --- build the package ------------------------------------------------------------------------
rm -f "$build"/wsistack_*.deb
log="$build/ci-package-cpack.log"
if ! (cd "$build" && cpack -G DEB) >"$log" 2>&1; then
  cat "$log" >&2
  fail "cpack -G DEB failed in $build (log above, also in $log)"
  exit 1
fi
shopt -s nullglob
debs=("$build"/wsistack_*.deb)
if ((${#debs[@]} != 1)); then
  fail "expected one wsistack_*.deb in $build, found ${#debs[@]}"
  exit 1
fi
deb=${debs[0]}
version=$(dpkg-deb -f "$deb" Version)
arch=$(dpkg-deb -f "$deb" Architecture)
[[ $(basename "$deb") == "wsistack_${version}_${arch}.deb" ]] ||
  fail "package file name $(basename "$deb") is not wsistack_${version}_${arch}.deb"
note "built $(basename "$deb") ($(du -h "$deb" | cut -f1)), GUI $gui"

# --- contents ---------------------------------------------------------------------------------
contents=$(dpkg-deb -c "$deb" | awk '{print $NF}')
expect=(./usr/bin/wsistack-cli ./usr/share/man/man1/wsistack-cli.1.gz
  ./usr/share/doc/wsistack/copyright ./usr/share/doc/wsistack/user-guide.md
  ./usr/share/doc/wsistack/file-formats.md)
if [[ $gui == ON ]]; then
  expect+=(./usr/bin/wsistack ./usr/share/man/man1/wsistack.1.gz
    "./usr/share/applications/$app_id.desktop" "./usr/share/metainfo/$app_id.metainfo.xml"
    "./usr/share/icons/hicolor/scalable/apps/$app_id.svg")
  for s in 16 22 24 32 48 64 128 256; do
    expect+=("./usr/share/icons/hicolor/${s}x${s}/apps/$app_id.png")
  done
fi
for f in "${expect[@]}"; do
  grep -qxF "$f" <<<"$contents" || fail "the package lacks $f"
done
if grep -E '^\./usr/(local|lib/cmake|include)/|\.a$' <<<"$contents"; then
  fail "the package contains development or /usr/local files (listed above)"
fi

# --- control fields ---------------------------------------------------------------------------
depends=$(dpkg-deb -f "$deb" Depends)
note "Depends: $depends"
grep -q 'libopenslide0' <<<"$depends" || fail "Depends lacks libopenslide0 (did dpkg-shlibdeps run?)"
grep -q 'libc6' <<<"$depends" || fail "Depends lacks libc6 (did dpkg-shlibdeps run?)"
if [[ $gui == ON ]]; then
  grep -q 'libqt6widgets6' <<<"$depends" || fail "Depends lacks libqt6widgets6"
  grep -q 'libqt6svg6' <<<"$depends" || fail "Depends lacks libqt6svg6 (the SVG icon plug-in)"
  recommends=$(dpkg-deb -f "$deb" Recommends)
  note "Recommends: $recommends"
  for r in fonts-noto-cjk qt6-translations-l10n; do
    grep -q "$r" <<<"$recommends" || fail "Recommends lacks $r"
  done
fi
if grep -qi 'qt5' <<<"$depends"; then fail "the package depends on Qt 5: $depends"; fi
if command -v apt-get >/dev/null; then
  if ! sim=$(apt-get install -s --no-install-recommends "$deb" 2>&1); then
    echo "$sim" >&2
    fail "apt-get cannot install the package (simulation above)"
  else
    note "apt-get install -s: $(grep -c '^Inst ' <<<"$sim") package(s) to install, dependencies resolve"
  fi
fi

# --- extracted files --------------------------------------------------------------------------
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dpkg-deb -x "$deb" "$tmp/root" || { fail "dpkg-deb -x failed"; exit 1; }
root=$tmp/root

cli=$root/usr/bin/wsistack-cli
if [[ -x $cli ]]; then
  if out=$("$cli" --version 2>&1); then
    [[ $out == "wsistack-cli $version" ]] || fail "wsistack-cli --version printed '$out', expected 'wsistack-cli $version'"
    note "extracted wsistack-cli --version: $out"
  else
    fail "the extracted wsistack-cli --version failed: $out"
  fi
  if out=$("$cli" --help 2>&1); then
    for c in info synth register evaluate rois; do
      grep -q "^  $c " <<<"$out" || fail "wsistack-cli --help does not list the subcommand $c"
    done
    # The man page is written by hand: every subcommand the program has must have its section.
    man_src=$(gzip -dc "$root/usr/share/man/man1/wsistack-cli.1.gz" 2>/dev/null)
    for c in $(sed -n '/^Subcommands:/,$s/^  \([a-z][a-z0-9-]*\) .*/\1/p' <<<"$out"); do
      grep -q "^\.SS $c\b" <<<"$man_src" ||
        fail "the man page wsistack-cli.1 has no section for the subcommand $c (packaging/man)"
    done
  else
    fail "the extracted wsistack-cli --help failed: $out"
  fi
fi
for b in "$root"/usr/bin/*; do
  missing=$(ldd "$b" 2>&1 | grep 'not found')
  [[ -z $missing ]] || fail "$(basename "$b") has unresolved libraries: $missing"
  if ldd "$b" | grep -q 'libQt5'; then fail "$(basename "$b") loads Qt 5"; fi
  if file -b "$b" | grep -q 'not stripped'; then fail "$(basename "$b") is not stripped"; fi
done

for page in "$root"/usr/share/man/man1/*.1.gz; do
  gzip -t "$page" || fail "$(basename "$page") is not a valid gzip file"
  if command -v man >/dev/null; then
    warnings=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$page" 2>&1 >/dev/null)
    [[ -z $warnings ]] || fail "man page $(basename "$page") has warnings: $warnings"
  fi
done

if [[ $gui == ON ]]; then
  desktop=$root/usr/share/applications/$app_id.desktop
  metainfo=$root/usr/share/metainfo/$app_id.metainfo.xml
  if [[ -f $desktop ]]; then
    out=$(desktop-file-validate "$desktop" 2>&1) && [[ -z $out ]] ||
      fail "desktop-file-validate: $out"
    grep -qx "Icon=$app_id" "$desktop" || fail "the desktop entry's Icon is not $app_id"
    grep -qx "Exec=wsistack %F" "$desktop" || fail "the desktop entry does not run wsistack"
  fi
  if [[ -f $metainfo ]]; then
    out=$(appstreamcli validate --no-net "$metainfo" 2>&1) || fail "appstreamcli validate: $out"
    # The installed tree as a whole: the metainfo's launchable desktop entry and icon are found.
    out=$(appstreamcli validate-tree --no-net "$root" 2>&1) || fail "appstreamcli validate-tree: $out"
    grep -q "<release version=\"$version\"" "$metainfo" ||
      fail "the metainfo has no release entry for version $version"
    grep -q "<launchable type=\"desktop-id\">$app_id.desktop</launchable>" "$metainfo" ||
      fail "the metainfo's launchable is not $app_id.desktop"
  fi
  for png in "$root"/usr/share/icons/hicolor/*x*/apps/$app_id.png; do
    size=$(basename "$(dirname "$(dirname "$png")")")   # e.g. 48x48
    info=$(file -b "$png")
    [[ $info == "PNG image data, ${size/x/ x },"* ]] ||
      fail "icon $size is not a ${size} PNG: $info"
  done
fi

if ((failures > 0)); then
  echo "ci-package: $failures check(s) failed for $(basename "$deb")"
  exit 1
fi
note "OK: $deb"

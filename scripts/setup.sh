#!/usr/bin/env bash
# Installs the Debian 12 packages WSIStack needs to build, test and run. Idempotent: when every
# package is present it only checks (dpkg-query) and returns in well under a second.
set -euo pipefail

PACKAGES=(
  cmake ninja-build g++ pkg-config file
  libopencv-dev libopenslide-dev libeigen3-dev libtiff-dev libjpeg-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev
  qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-charts-dev libqt6opengl6-dev qt6-svg-dev
  libvtk9-dev libgl1-mesa-dri
  xvfb xauth
  # the package check (scripts/ci-package.sh): dpkg-shlibdeps, appstreamcli, desktop-file-validate, man
  dpkg-dev appstream desktop-file-utils man-db
  # transformix checks the exported elastix parameters (tests/core/export)
  elastix
  # the libFuzzer targets and the sanitizer build (scripts/ci-sanitize.sh)
  clang libclang-rt-14-dev
  # the sources follow .clang-format (tests/style)
  clang-format-14
  # cohorts (workflow/, docs/cohorts.md): Snakemake 7.21, the report's pictures (Pillow), a real
  # one-node SLURM for tests/workflow (slurmctld + slurmd + clients, munge; ss finds free ports),
  # headless Chromium and a font for the report check, GNU time for the memory measurements
  snakemake python3-pil slurm-wlm munge iproute2 chromium fonts-dejavu-core time
)
# The benchmark needs nothing more (elastix, the paper's baseline, is above for the export test);
# WSI_SETUP_BENCH=1 is still accepted.

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "setup: installing ${#missing[@]} missing package(s): ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

#!/usr/bin/env bash
# Install the Debian 12 packages sphs needs, only those that are missing.
# Idempotent and quick when everything is present: dpkg is asked first,
# apt-get update runs only when something has to be installed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libtbb-dev libhdf5-dev libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libfftw3-dev libgsl-dev
  libopenmpi-dev openmpi-bin libmetis-dev
  python3-numpy python3-h5py python3-matplotlib python3-scipy python3-yt
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "sphs: installing missing packages: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

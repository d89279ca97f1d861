#!/usr/bin/env bash
# Installs the Debian packages colibri needs (../shared/deps.md), only when some are missing.
set -euo pipefail
packages=(build-essential cmake pkg-config ccache libgtest-dev
  libeigen3-dev libsundials-dev petsc-dev slepc-dev libgsl-dev libhdf5-dev
  libyaml-cpp-dev nlohmann-json3-dev openmpi-bin
  python3-numpy python3-matplotlib python3-h5py)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "dependencies: all present"
  exit 0
fi
echo "dependencies: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"

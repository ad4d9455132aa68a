#!/usr/bin/env bash
# Installs, only when missing, the Debian packages GranOO needs to build, test and plot.
# Idempotent and silent when everything is present.
set -euo pipefail

packages=(
  cmake ninja-build make g++ pkg-config
  libeigen3-dev libboost-serialization-dev libboost-iostreams-dev zlib1g-dev
  libtinyxml2-dev libhdf5-dev libgtest-dev libbenchmark-dev
  python3-matplotlib python3-numpy
  libpng-dev python3-h5py python3-vtk9
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq >/dev/null
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

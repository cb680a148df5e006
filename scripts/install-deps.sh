#!/usr/bin/env bash
# Installs, from Debian's archive, whatever Parallax needs that is not installed yet (idempotent).
# Run as root on Debian 12. Prints what it installs; does nothing when everything is present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  petsc-dev libhdf5-openmpi-dev libfftw3-dev libeigen3-dev libyaml-cpp-dev libgtest-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev
  openmpi-bin
  python3-matplotlib python3-numpy python3-h5py
  clang-format clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"

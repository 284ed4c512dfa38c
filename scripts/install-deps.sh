#!/usr/bin/env bash
# Installs the Debian 12 packages crater needs to build, test and make videos.
# Idempotent: when every package is already present it returns in about a second
# without touching the network.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libvtk9-dev libeigen3-dev libhdf5-dev hdf5-tools
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgles-dev
  libgtest-dev libgmock-dev libtomlplusplus-dev
  lammps openmpi-bin libopenmpi-dev
  # the sanitizer and fuzzing builds (scripts/sanitize.sh, scripts/fuzz.sh; CI's fuzzing
  # smoke run): clang with its sanitizer and libFuzzer runtimes, LLVM's OpenMP runtime and
  # its Archer tool for ThreadSanitizer, llvm-symbolizer for the reports' stacks
  clang-14 libclang-rt-14-dev libomp-14-dev llvm-14
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# python3-paraview conflicts with python3-vtk9 (pulled by libvtk9-dev): never let it in.
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"

#!/usr/bin/env bash
# Installs the Debian 12 packages crater needs to build, test and make videos.
# Idempotent: when every package is already present and ParaView's Python unpacked, it
# returns in about a second without touching the network.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libvtk9-dev libeigen3-dev libhdf5-dev hdf5-tools
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgles-dev
  libgtest-dev libgmock-dev libtomlplusplus-dev
  lammps openmpi-bin libopenmpi-dev
  paraview xvfb xauth
  # the sanitizer and fuzzing builds (scripts/sanitize.sh, scripts/fuzz.sh, which
  # scripts/test.sh runs for 20 s): clang with its sanitizer and libFuzzer runtimes, LLVM's
  # OpenMP runtime and its Archer tool for ThreadSanitizer, llvm-symbolizer for the stacks
  clang-14 libclang-rt-14-dev libomp-14-dev llvm-14
)

# ParaView's Python modules (python3-paraview) conflict with python3-vtk9, which libvtk9-dev
# needs, so they are never installed: the package is unpacked (dpkg-deb -x) into this
# folder, and the tests run /usr/bin/python3 with PYTHONPATH=$PARAVIEW_PYTHON_CACHE/usr/lib/python3/dist-packages
# under xvfb-run (pvpython would load the system vtkmodules first, and crash).
PARAVIEW_PYTHON_CACHE=${PARAVIEW_PYTHON_CACHE:-/var/cache/crater/paraview}

paraview_python() {
  local version stamp
  version=$(dpkg-query -W -f='${Version}' paraview)
  stamp="$PARAVIEW_PYTHON_CACHE/version"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version" ] &&
     [ -f "$PARAVIEW_PYTHON_CACHE/usr/lib/python3/dist-packages/paraview/simple.py" ]; then
    return 0
  fi
  echo "install-deps: unpacking python3-paraview $version into $PARAVIEW_PYTHON_CACHE"
  local work ok=1
  work=$(mktemp -d) || return 1
  # apt-get download writes into the current directory; run as root it downloads as _apt
  if [ "$(id -u)" -eq 0 ] && id _apt >/dev/null 2>&1; then chown _apt "$work"; fi
  # each step checked: in `if paraview_python` set -e does not stop at a failure
  (cd "$work" && apt-get download -qq "python3-paraview=$version") &&
    $SUDO rm -rf "$PARAVIEW_PYTHON_CACHE" &&
    $SUDO mkdir -p "$PARAVIEW_PYTHON_CACHE" &&
    $SUDO dpkg-deb -x "$work"/python3-paraview_*.deb "$PARAVIEW_PYTHON_CACHE" &&
    echo "$version" | $SUDO tee "$stamp" >/dev/null || ok=0
  rm -rf "$work"
  [ "$ok" = 1 ]
}

# The build needs python3-vtk9 and libvtk9-dev; python3-paraview must not have replaced them.
check_vtk_kept() {
  for p in libvtk9-dev python3-vtk9; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      echo "install-deps: $p is not installed (did python3-paraview replace it?)" >&2
      exit 1
    fi
  done
  if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
    echo "install-deps: python3-paraview is installed; it conflicts with python3-vtk9 (apt-get remove python3-paraview)" >&2
    exit 1
  fi
}

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  # --no-install-recommends: paraview recommends python3-paraview, which conflicts with
  # python3-vtk9 (pulled by libvtk9-dev): never let it in.
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
check_vtk_kept
if ! paraview_python; then
  # the package lists may be older than the installed paraview: refresh them once
  $SUDO apt-get update -qq
  paraview_python
fi
echo "install-deps: done"

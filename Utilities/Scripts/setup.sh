#!/usr/bin/env bash
# Shared by the README's two commands: install what is missing (Debian bookworm),
# configure and build in build/. Idempotent: a second run installs nothing and
# rebuilds only what changed. Source it; it sets ROOT, BUILD, PY_SITE and PLUGIN_DIR.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="${ACCENTPENCIL_BUILD_DIR:-$ROOT/build}"

# ParaView 5.11's SDK (with its own VTK 9.2) and what its CMake package looks for,
# OpenCV, GoogleTest, Google Benchmark, the tools. Never libvtk9-dev / python3-vtk9:
# they conflict with ParaView's VTK.
PACKAGES=(
  cmake ninja-build g++ pkg-config clang-format
  paraview paraview-dev python3-paraview python3-numpy python3-dev python3-mpi4py
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5opengl5-dev qtxmlpatterns5-dev-tools
  libopencv-dev libopencv-contrib-dev opencv-data libgtest-dev libbenchmark-dev libcli11-dev
  libhdf5-dev libutfcpp-dev libdouble-conversion-dev libnetcdf-dev libgl2ps-dev libglew-dev
  libgdal-dev libavformat-dev libavcodec-dev libavutil-dev libswscale-dev libswresample-dev
  libtheora-dev libboost-dev libexpat1-dev liblz4-dev liblzma-dev libjpeg-dev libtiff-dev
  libpng-dev libfreetype-dev libxml2-dev libopenmpi-dev libx11-dev libgl-dev libeigen3-dev
  openmpi-bin xvfb xauth dpkg-dev lintian
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null | grep -q '^ii' || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "== installing ${#missing[@]} missing Debian package(s): ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

echo "== configuring and building in $BUILD"
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD" -j "$(nproc)"

PY_SITE="$BUILD/$(/usr/bin/python3 -c 'import sys; print("lib/python%d.%d/dist-packages" % sys.version_info[:2])')"
PLUGIN_DIR="$BUILD/lib/paraview-5.11/plugins/AccentPencil"
export PYTHONPATH="$PY_SITE${PYTHONPATH:+:$PYTHONPATH}"
export PV_PLUGIN_PATH="$PLUGIN_DIR"

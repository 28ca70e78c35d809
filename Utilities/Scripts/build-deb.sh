#!/usr/bin/env bash
# Builds the Debian package accentpencil_<version>_amd64.deb: configures a build folder
# with the /usr prefix (no tests, no benchmarks), builds it, runs `cpack -G DEB` there
# and lintian on the result (errors fail; README, "Install", lists the warnings left).
# Usage: Utilities/Scripts/build-deb.sh [build folder, default build-deb]
# It prints the package's path last.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="$(realpath -m "${1:-$ROOT/build-deb}")"
for tool in dpkg-shlibdeps lintian; do
  if ! command -v "$tool" >/dev/null; then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends dpkg-dev lintian
    break
  fi
done
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
    -DBUILD_TESTING=OFF -DACCENTPENCIL_BUILD_BENCHMARKS=OFF
fi
cmake --build "$BUILD" -j "$(nproc)"
rm -f "$BUILD"/accentpencil_*.deb
(cd "$BUILD" && cpack -G DEB)
deb="$(ls "$BUILD"/accentpencil_*.deb)"
echo "== lintian $deb"
lintian --fail-on error "$deb"
echo "$deb"

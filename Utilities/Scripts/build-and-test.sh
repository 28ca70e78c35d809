#!/usr/bin/env bash
# The README's second command (and CI's): install what is missing, build, run every
# test: GoogleTest (C++), /usr/bin/python3, pvpython and pvbatch tests, through ctest.
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$BUILD"
ctest --output-on-failure -j "$(nproc)"

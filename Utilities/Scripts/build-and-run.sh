#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job
# on a bundled sample (today: a LIC picture of Data/Flow/vortex_street.vti).
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
OUT="${1:-$BUILD/flow_lic.png}"
/usr/bin/python3 "$ROOT/Examples/Python/flow_lic.py" "$ROOT/Data/Flow/vortex_street.vti" -o "$OUT"

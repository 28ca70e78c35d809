#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job on a
# bundled sample: the accentuated pencil drawing of Data/Photographs/chelsea.png (and,
# beside it, the uniform drawing of Mao et al. 2001 and a LIC of the bundled flow).
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
PHOTO="${1:-$ROOT/Data/Photographs/chelsea.png}"
OUT="${2:-$BUILD/drawing.png}"
"$BUILD/bin/accent-pencil" "$PHOTO" -o "$OUT"
"$BUILD/bin/accent-pencil" "$PHOTO" -o "${OUT%.png}_uniform.png" --uniform --quiet
/usr/bin/python3 "$ROOT/Examples/Python/flow_lic.py" "$ROOT/Data/Flow/vortex_street.vti" \
  -o "$BUILD/flow_lic.png"
echo "wrote $OUT (accentuated), ${OUT%.png}_uniform.png (uniform, Mao 2001), $BUILD/flow_lic.png"

#!/usr/bin/env bash
# Regenerates the desktop app's screenshots in docs/images with `strippilot --screenshot` (Qt's
# offscreen platform; no display needed). The README shows all four.
#
#   docs/generate-screenshots.sh                  # builds build/default (CMake preset) if needed
#   STRIPPILOT_APP=path/to/strippilot docs/generate-screenshots.sh
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
app="${STRIPPILOT_APP:-build/default/app/desktop/strippilot}"
if [[ -z ${STRIPPILOT_APP:-} ]]; then
    cmake --preset default >/dev/null
    cmake --build --preset default --target strippilot
fi
export QT_QPA_PLATFORM=offscreen
out=docs/images
# The plan view of the embedded demo as it opens: the paper's global spline, whose checks fail.
"$app" --screenshot "$out/plan-view.png" --view plan --lang en
"$app" --screenshot "$out/plan-view-zh_TW.png" --view plan --lang zh_TW
# The simulation view on the same field planned with straight rows: BSMC mid-turn at t = 120 s.
"$app" --screenshot "$out/simulation-view.png" --view simulation --path-style straight-rows --lang en
"$app" --screenshot "$out/simulation-view-zh_TW.png" --view simulation --path-style straight-rows --lang zh_TW
ls -l "$out"/plan-view*.png "$out"/simulation-view*.png

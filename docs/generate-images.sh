#!/usr/bin/env bash
# Regenerates the plots in docs/images with `strippilot-cli simulate --plots` (headless: the CLI
# picks Qt's offscreen platform itself). The README shows two of them; docs/simulate-cli.md all.
#
#   docs/generate-images.sh                       # builds build/default (CMake preset) if needed
#   STRIPPILOT_CLI=path/to/strippilot-cli docs/generate-images.sh
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
cli="${STRIPPILOT_CLI:-build/default/app/cli/strippilot-cli}"
if [[ -z ${STRIPPILOT_CLI:-} ]]; then
    cmake --preset default >/dev/null
    cmake --build --preset default --target strippilot-cli
fi
out=docs/images
speeds=(--row-speed 0.5 --turn-speed 0.3)
# BSMC at 0.5 m/s rows and 0.3 m/s turns: all five plots (the README shows the path and the margins).
"$cli" simulate --demo --controller bsmc "${speeds[@]}" --plots "$out" --plot-prefix demo-bsmc- >/dev/null
# Feed-forward only at the same speeds: the paper's Fig. 7, the robot drifting onto a bed.
"$cli" simulate --demo --controller feedforward "${speeds[@]}" --plots "$out" --plot-prefix demo-feedforward- >/dev/null
# BSMC at the paper's segment time of 40 s: Figs. 5, 6, 8, 9 at the paper's speed.
"$cli" simulate --demo --controller bsmc --segment-time 40 --plots "$out" --plot-prefix demo-bsmc-t40- >/dev/null
# Only the plots the docs show are kept.
rm -f "$out"/demo-feedforward-{heading,lane-margins,steering,sliding-surface}.png
ls -l "$out"/demo-*.png

#!/usr/bin/env bash
# Regenerates the turn figures of docs/row-order.md (docs/images/turn-*.svg) with the real planner.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
cmake --build --preset default --target turn_figures
build/default/docs/tools/turn_figures docs/images

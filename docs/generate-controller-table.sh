#!/usr/bin/env bash
# Regenerates docs/controller-comparison.md: all four controllers on the demo mission at the paper's
# segment time of 40 s and at 0.5 m/s rows with 0.3 m/s turns, with the default disturbances and
# seed 1, first on the paper's path (the global spline through the Table III points), then on the
# straight-rows path (docs/uturn.md). The simulator is deterministic, so the same build writes the
# same file.
#
#   docs/generate-controller-table.sh             # builds build/default (CMake preset) if needed
#   STRIPPILOT_CLI=path/to/strippilot-cli docs/generate-controller-table.sh
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
cli="${STRIPPILOT_CLI:-build/default/app/cli/strippilot-cli}"
if [[ -z ${STRIPPILOT_CLI:-} ]]; then
    cmake --preset default >/dev/null
    cmake --build --preset default --target strippilot-cli
fi
out=docs/controller-comparison.md
tmp="$(mktemp "$out.XXXXXX")"
trap 'rm -f "$tmp"' EXIT
{
    "$cli" compare --demo --segment-time 40 --row-speed 0.5 --turn-speed 0.3 --path-style paper-spline |
        sed '1s/$/, the paper'"'"'s path/'
    echo
    "$cli" compare --demo --segment-time 40 --row-speed 0.5 --turn-speed 0.3 --path-style straight-rows |
        sed '1s/$/, straight-rows path/'
} >"$tmp"
mv "$tmp" "$out"
trap - EXIT

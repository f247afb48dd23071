#!/usr/bin/env bash
# ctest fixture of the peer tests: installs node-mavlink (pinned by package-lock.json) into DIR,
# the build tree's copy of tests/peer, with `npm ci`. Does nothing when DIR already holds exactly
# that lock file's packages. Fails, never skips, when Node.js or the npm registry is missing: CI
# must really run the peer tests.
set -euo pipefail
dir=${1:?usage: npm_ci.sh DIR}
cd "$dir"

for tool in node npm; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "error: the peer tests (tests/peer) need '$tool' on PATH and it is missing; install the Debian packages nodejs and npm (packaging/deps.sh does when the commands are missing)." >&2
        exit 1
    fi
done
major=$(node -p 'process.versions.node.split(".")[0]')
if [ "$major" -lt 18 ]; then
    echo "error: the peer tests need Node.js 18 or newer (Debian 12 ships 18); 'node' here is $(node --version)." >&2
    exit 1
fi

stamp=node_modules/.strippilot-lock.sha256
want=$(sha256sum package-lock.json | cut -d' ' -f1)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && [ -f node_modules/node-mavlink/package.json ]; then
    echo "node-mavlink $(node -p 'require("node-mavlink/package.json").version') is installed in $dir/node_modules."
    exit 0
fi

echo "Installing node-mavlink with npm ci (node $(node --version), npm $(npm --version)) into $dir/node_modules"
if ! npm ci --no-audit --no-fund; then
    echo "error: 'npm ci' could not install node-mavlink from the npm registry ($(npm config get registry)) into $dir; the peer tests need it and do not skip without it. Check the network connection, the registry setting, and (behind a proxy that re-signs TLS: SELF_SIGNED_CERT_IN_CHAIN above) that its CA is trusted (update-ca-certificates, npm config cafile or NODE_EXTRA_CA_CERTS)." >&2
    exit 1
fi
echo "$want" > "$stamp"
echo "node-mavlink $(node -p 'require("node-mavlink/package.json").version') is installed in $dir/node_modules."

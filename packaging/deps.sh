# Sourced by ./run and ./test: installs what a fresh Debian 12 (bookworm) lacks, and nothing
# when everything is there. Keep this list in step with README.md and packaging/CMakeLists.txt.

STRIPPILOT_DEBIAN_PACKAGES=(
    # toolchain
    build-essential cmake ninja-build git pkg-config ca-certificates
    # libraries
    qt6-base-dev qt6-base-dev-tools qt6-serialport-dev qt6-positioning-dev qt6-tools-dev
    qt6-tools-dev-tools qt6-l10n-tools linguist-qt6
    libeigen3-dev libproj-dev proj-data libgdal-dev libqcustomplot-dev
    # Boost.Geometry (header-only): the R-trees of beds and boundary edges (core/field)
    libboost-dev
    # tests and benchmarks
    libgtest-dev libgmock-dev libbenchmark-dev
    # pty pairs for the serial link tests (tests/serial)
    socat
    # headless display for UI tests and screenshots
    xvfb xauth
    # the zh_TW interface: a CJK font (else Chinese renders as empty boxes) and Qt's own zh_TW strings
    fonts-noto-cjk qt6-translations-l10n
)
# The independent MAVLink peer of the tests (tests/peer) runs node-mavlink, from npm, on Node.js.
# Only when the commands are missing: a Node.js from elsewhere (nodesource's package bundles npm) conflicts
# with Debian's npm package, and Debian 12's node 18 is new enough.
command -v node >/dev/null 2>&1 || STRIPPILOT_DEBIAN_PACKAGES+=(nodejs)
command -v npm >/dev/null 2>&1 || STRIPPILOT_DEBIAN_PACKAGES+=(npm)

strippilot_missing_packages() {
    local pkg missing=()
    for pkg in "${STRIPPILOT_DEBIAN_PACKAGES[@]}"; do
        if [ "$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null)" != "install ok installed" ]; then
            missing+=("$pkg")
        fi
    done
    echo "${missing[@]}"
}

strippilot_ensure_deps() {
    if ! command -v dpkg-query >/dev/null 2>&1; then
        echo "StripPilot's set-up needs Debian 12 (dpkg and apt-get); install the packages listed in packaging/deps.sh by hand." >&2
        return 1
    fi
    local missing
    missing=$(strippilot_missing_packages)
    if [ -z "$missing" ]; then
        return 0
    fi
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            echo "These Debian packages are missing and installing them needs root: $missing" >&2
            return 1
        fi
    fi
    echo "Installing missing Debian packages: $missing"
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -q
    # shellcheck disable=SC2086
    "${sudo[@]}" apt-get install -y -q --no-install-recommends $missing
}

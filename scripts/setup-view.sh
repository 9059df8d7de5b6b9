#!/usr/bin/env bash
# The 3D view's build tools and its browser test, sourced from the repository root:
#   source scripts/setup-view.sh bundle    (setup.sh) Node packages from package-lock.json
#       (three.js and uPlot, bundled by esbuild into target/viewer/viewer.js, which
#       view.py inlines into out/view.html; playwright-core and pngjs for the test)
#   source scripts/setup-view.sh browser   (test.sh) Debian's chromium for the test
# Idempotent: each step is skipped when done.

_view_apt() {  # apt-get install the missing ones of "$@", one apt-get update first
    local missing=()
    for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "setup-view: installing ${missing[*]}"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq -o DPkg::Lock::Timeout=600
        apt-get install -y -qq -o DPkg::Lock::Timeout=600 --no-install-recommends "${missing[@]}" >/dev/null
    fi
}

if [ "${1:-}" = "browser" ]; then
    _view_apt chromium
    return 0
fi

command -v npm >/dev/null 2>&1 || _view_apt nodejs npm

# node_modules/ (not committed) is installed exactly as package-lock.json says, again
# when the lock file changes.
if [ ! -d node_modules ] || ! cmp -s package-lock.json node_modules/.package-lock.json.installed; then
    echo "setup-view: npm ci"
    npm ci --no-audit --no-fund --loglevel=error >/dev/null
    cp package-lock.json node_modules/.package-lock.json.installed
fi

# The viewer's script: three.js and viewer/*.js bundled into one minified file, rebuilt
# when a source or the lock file is newer than the bundle.
_view_bundle=target/viewer/viewer.js
if [ ! -f "$_view_bundle" ] || [ -n "$(find viewer package-lock.json -newer "$_view_bundle" -print -quit)" ]; then
    echo "setup-view: bundling viewer/ with three.js"
    mkdir -p target/viewer
    node_modules/.bin/esbuild viewer/main.js --bundle --minify --format=iife \
        --target=es2020 --legal-comments=none --log-level=warning --outfile="$_view_bundle"
fi

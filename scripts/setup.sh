#!/usr/bin/env bash
# Installs everything the project needs on a fresh Debian machine with Rust and
# Python 3, then builds and packages the FMUs. Safe to run again: each step is
# skipped when already done. Sourced by main.sh and test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# bindgen (through fmi-sys) needs libclang at build time.
if ! dpkg -s libclang-dev >/dev/null 2>&1; then
    echo "setup: installing libclang-dev"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq libclang-dev >/dev/null
fi

# A private Python environment, rebuilt when requirements.txt changes.
if [ ! -x .venv/bin/python ] || ! cmp -s requirements.txt .venv/requirements.txt; then
    echo "setup: creating the Python environment (.venv)"
    python3 -m venv .venv
    .venv/bin/pip install -q --disable-pip-version-check -r requirements.txt
    cp requirements.txt .venv/requirements.txt
fi
# The master, python/stewart_cosim, installed into .venv as the package of pyproject.toml
# (editable: the installed package is the checkout's code; console script stewart-cosim).
# --no-build-isolation --no-deps: it builds with the pinned setuptools above and adds
# nothing to the pins. Reinstalled when pyproject.toml changes.
if [ ! -x .venv/bin/stewart-cosim ] || ! cmp -s pyproject.toml .venv/pyproject.toml; then
    echo "setup: installing the stewart_cosim package into .venv (pip install -e .)"
    .venv/bin/pip install -q --disable-pip-version-check --no-build-isolation --no-deps -e .
    cp pyproject.toml .venv/pyproject.toml
fi
source scripts/masters.sh

# The 3D view's script: three.js from npm, bundled at build time (out/view.html is offline).
source scripts/setup-view.sh bundle

source scripts/build-args.sh
echo "setup: building the FMUs (release)${STEWART_BUILD_ARGS[*]:+, with the test binaries}"
cargo build --release --workspace --quiet "${STEWART_BUILD_ARGS[@]}"
# STEWART_PACKAGE_BINARIES: other platforms' staged libraries (folders, space-separated) to
# package too; test.sh sets it once the win64 DLLs are packaged, so that a later setup.sh
# of its run packages the same FMUs and changes no file.
package_args=()
for dir in ${STEWART_PACKAGE_BINARIES:-}; do package_args+=(--binaries "$dir"); done
bash scripts/fmu-package.sh "${package_args[@]}"

#!/usr/bin/env bash
# The release: every FMU with its Linux and Windows binaries,
#   target/fmu/<id>.fmu: binaries/linux64/<id>.so and binaries/win64/<id>.dll.
# The Linux libraries are the native build (rustup's toolchain, scripts/setup.sh); the
# Windows DLLs are cross-built with Debian's toolchain (scripts/cross-build.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
bash scripts/cross-build.sh x86_64-pc-windows-gnu win64
echo "release: packaging linux64 + win64"
bash scripts/fmu-package.sh --binaries target/cross/binaries/win64

#!/usr/bin/env bash
# The main job: builds and packages the FMUs, then runs the demo through fmpy and
# writes the report to out/ (or the folder given with --out). With --windows first,
# the FMUs are packaged as the release is, with their Windows DLLs too (scripts/release.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
if [ "${1:-}" = "--windows" ]; then
    shift
    bash scripts/release.sh
fi
.venv/bin/stewart-cosim "$@"

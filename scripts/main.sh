#!/usr/bin/env bash
# The main job: builds and packages the FMUs, then runs the demo through fmpy and
# writes the report to out/ (or the folder given with --out).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
PYTHONPATH=python .venv/bin/python -m stewart_cosim "$@"

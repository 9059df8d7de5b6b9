#!/usr/bin/env bash
# Every test of the project: the Rust crates (unit, physics and the Rust-side
# FMI master) and the Python suite that drives the packaged FMUs through fmpy.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh

echo "test: cargo test (release: the physics tests integrate seconds of motion)"
cargo test --release --workspace

echo "test: modelDescription/ is current"
cargo run --release --quiet --bin fmu-package -- --check

echo "test: pytest"
.venv/bin/python -m pytest tests/python -q

echo "test: Windows DLLs, under wine (scripts/test-windows.sh)"
bash scripts/test-windows.sh

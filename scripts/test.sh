#!/usr/bin/env bash
# Every test of the project: the Rust crates (unit, physics and the Rust-side
# FMI master) and the Python suite that drives the packaged FMUs through fmpy.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
source scripts/install_valgrind.sh

echo "test: cargo test (release: the physics tests integrate seconds of motion)"
# The packaged-FMU tests skip on a fresh clone; here (FMUs packaged by setup.sh) they must run.
STEWART_REQUIRE_FMUS=1 cargo test --release --workspace

echo "test: modelDescription/ is current"
cargo run --release --quiet --bin fmu-package -- --check

echo "test: the 3D view in headless chromium (node --test tests/viewer/)"
source scripts/setup-view.sh browser
node --test --test-reporter=spec tests/viewer/

echo "test: memory across unloads (valgrind and RSS over load/free cycles)"
bash tests/memory/run.sh

echo "test: Windows DLLs, under wine (scripts/test-windows.sh)"
bash scripts/test-windows.sh

echo "test: FMI 3.0 platforms, x86_64-windows and aarch64-linux (scripts/test-fmi3-platforms.sh)"
bash scripts/test-fmi3-platforms.sh

echo "test: pytest"
.venv/bin/python -m pytest tests/python -q -rs  # -rs: say why a test skipped (e.g. ../shared/tools absent)

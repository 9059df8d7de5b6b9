#!/usr/bin/env bash
# Runs the packager (src/bin/fmu-package.rs) as setup.sh builds it, with the same arguments:
#
#   bash scripts/fmu-package.sh [ARGS...]   e.g. --check, --binaries DIR
#
# `cargo run --bin fmu-package` would resolve the dependencies' features without the
# dev-dependencies and so, after setup.sh's build for the tests (STEWART_BUILD_TESTS=1),
# compile the library a second time; this builds what setup.sh builds (nothing when it is
# current) and runs target/release/fmu-package.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/build-args.sh
cargo build --release --quiet --workspace "${STEWART_BUILD_ARGS[@]}"
exec target/release/fmu-package "$@"

#!/usr/bin/env bash
# Every test of the project, by suite (tests/README.md says what each covers, needs and
# costs):
#
#   bash scripts/test.sh              # every suite, in the order below
#   bash scripts/test.sh SUITE...     # only these (e.g. cargo pytest)
#   bash scripts/test.sh --list       # the suites, one a line
#
# Each suite runs alone: setup.sh (sourced first) installs and builds what every suite
# needs; a suite installs its own extras (valgrind, chromium, wine, qemu) when missing.
# At the end it prints each suite's wall time.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# name|what it covers (the order is the default run's)
SUITES=(
    "cargo|Rust unit, physics and FMI-layer tests, and the packaged FMUs through a Rust master (cargo test --release --workspace)"
    "package|generated files are current: modelDescription/, docs/INTERFACE.md's variable lists (fmu-package --check), the results tables (scripts/results.py --check)"
    "view|the 3D view in headless chromium (node --test tests/viewer/)"
    "memory|memory across unloads: valgrind over dlopen/dlclose cycles, RSS over 1000 fmpy cycles (tests/memory/run.sh)"
    "windows|the win64 DLLs: cross build, exports and imports, the C harness and ecos under wine (scripts/test-windows.sh)"
    "fmi3-platforms|FMI 3.0 binaries for x86_64-windows and aarch64-linux, packaged into target/fmu3 (scripts/test-fmi3-platforms.sh)"
    "pytest|the FMUs through fmpy and the other masters, the Python package, the study (pytest tests/python)"
)

names() { local s; for s in "${SUITES[@]}"; do echo "${s%%|*}"; done; }

if [ "${1:-}" = "--list" ]; then
    for s in "${SUITES[@]}"; do printf '%-15s %s\n' "${s%%|*}" "${s#*|}"; done
    exit 0
fi
if [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
    sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
fi
selected=("$@")
[ ${#selected[@]} -gt 0 ] || mapfile -t selected < <(names)
for s in "${selected[@]}"; do
    names | grep -qx -- "$s" || { echo "test: no suite '$s'; the suites: $(names | tr '\n' ' ')" >&2; exit 2; }
done

source scripts/setup.sh

suite_cargo() {
    # The packaged-FMU tests skip on a fresh clone; here (FMUs packaged by setup.sh) they must run.
    # Release: the physics tests integrate seconds of motion.
    STEWART_REQUIRE_FMUS=1 cargo test --release --workspace
}
suite_package() {
    cargo run --release --quiet --bin fmu-package -- --check
    python3 scripts/results.py --check
}
suite_view() {
    source scripts/setup-view.sh browser
    node --test --test-reporter=spec tests/viewer/
}
suite_memory() {
    source scripts/install_valgrind.sh
    bash tests/memory/run.sh
}
suite_windows() { bash scripts/test-windows.sh; }
suite_fmi3-platforms() { bash scripts/test-fmi3-platforms.sh; }
suite_pytest() {
    # -rs: say why a test skipped (e.g. ../shared/tools absent, or a platform not built).
    .venv/bin/python -m pytest tests/python -q -rs
}

times=()
for s in "${selected[@]}"; do
    echo "test: $s: $(names_line=$(printf '%s\n' "${SUITES[@]}" | grep "^$s|"); echo "${names_line#*|}")"
    start=$SECONDS
    "suite_$s"
    times+=("$s $((SECONDS - start)) s")
done
echo "test: passed: $(IFS=,; echo "${times[*]}" | sed 's/,/, /g')"

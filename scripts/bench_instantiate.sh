#!/usr/bin/env bash
# The cost of one instantiation (fmi2Instantiate/fmi3InstantiateCoSimulation + free) of a
# packaged FMU's library: the wall-clock median of several runs, and callgrind's
# instruction count per pair (the difference between 41 and 1 pairs, over 40), which does
# not depend on the machine's load.
#   bash scripts/bench_instantiate.sh [library.so [modelDescription-dir]]
# (default: the plant of target/fmu and modelDescription/; another build's library needs
# its own modelDescription/ for the GUID and token)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
work=target/bench-instantiate
mkdir -p "$work"
cc -std=c99 -D_POSIX_C_SOURCE=200809L -O2 -o "$work/instantiate_cost" benches/instantiate_cost.c -ldl
lib=${1:-}
if [ -z "$lib" ]; then
    rm -rf "$work/StewartPlatform" && mkdir -p "$work/StewartPlatform"
    .venv/bin/python -m zipfile -e target/fmu/StewartPlatform.fmu "$work/StewartPlatform"
    lib=$work/StewartPlatform/binaries/linux64/StewartPlatform.so
fi
md=${2:-modelDescription}
guid=$(grep -o -m1 'guid="[^"]*"' "$md/StewartPlatform.xml" | cut -d'"' -f2)
token=$(grep -o -m1 'instantiationToken="[^"]*"' "$md/fmi3/StewartPlatform.xml" | cut -d'"' -f2)
echo "load: $(uptime)"
"$work/instantiate_cost" "$lib" "$guid" "$token" 200 7
if command -v valgrind >/dev/null; then
    count() {
        valgrind --tool=callgrind --callgrind-out-file=/dev/null "$work/instantiate_cost" "$lib" "$guid" "$token" "$1" 1 2>&1 \
            | grep -o 'Collected : [0-9]*' | grep -o '[0-9]*'
    }
    one=$(count 1)
    many=$(count 41)
    echo "callgrind: $(( (many - one) / 40 )) instructions per fmi2 + fmi3 instantiate/free pair"
fi

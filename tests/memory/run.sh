#!/usr/bin/env bash
# Memory across unloads, for every packaged FMU (target/fmu/*.fmu):
#  1. valgrind memcheck over dlopen/instantiate/initialize/5 steps/get 2 FMU states,
#     free 1/free instance/dlclose cycles (fmu_cycles.c): 0 bytes definitely or
#     indirectly lost is required (one state is left to fmi2FreeInstance on purpose);
#  2. RSS growth over 1000 fmpy load/instantiate/init/5 steps/free cycles in one
#     process (rss_cycles.py): at most 2 MB per FMU.
# Needs the FMUs packaged and .venv (scripts/setup.sh) and valgrind
# (scripts/install_valgrind.sh); prints its figures.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
work=target/memory
mkdir -p "$work"
cc -std=c99 -D_POSIX_C_SOURCE=200809L -Wall -Werror -O1 -g -o "$work/fmu_cycles" tests/memory/fmu_cycles.c -ldl
cycles=3
for fmu in target/fmu/*.fmu; do
    name=$(basename "$fmu" .fmu)
    case "$name" in StewartLoop_*) continue ;; esac  # the loops compose these same models (CI time)
    rm -rf "${work:?}/$name" && mkdir -p "$work/$name"
    .venv/bin/python -m zipfile -e "$fmu" "$work/$name"
    guid=$(grep -o -m1 'guid="[^"]*"' "$work/$name/modelDescription.xml" | cut -d'"' -f2)
    log="$work/$name.valgrind.log"
    # The plant's baseline vector path: valgrind 3.19 cannot decode every AVX encoding
    # in its AVX2 copy (the same code otherwise, and the same results).
    if ! STEWART_VECTOR_PATH=baseline valgrind --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect \
        --error-exitcode=3 --log-file="$log" \
        "$work/fmu_cycles" "$work/$name/binaries/linux64/$name.so" "$guid" "$cycles" >/dev/null; then
        echo "memory: $name: valgrind found errors or lost memory over $cycles cycles:" >&2
        cat "$log" >&2
        exit 1
    fi
    definite=$(grep -o 'definitely lost: [0-9,]* bytes' "$log" || echo "definitely lost: 0 bytes")
    indirect=$(grep -o 'indirectly lost: [0-9,]* bytes' "$log" || echo "indirectly lost: 0 bytes")
    heap=$(grep -o 'in use at exit: [0-9,]* bytes' "$log")
    echo "memory: $name: valgrind over $cycles dlopen..dlclose cycles: $definite, $indirect, $heap"
done
.venv/bin/python tests/memory/rss_cycles.py --cycles 1000 --limit-mb 2

#!/usr/bin/env bash
# A second, independent importer on the Windows side: ecos (pip ecospy, the Ecos C++
# co-simulation engine, a Jacobi master), whose wheel ships ecos.exe beside the Linux
# ecos. Runs the closed loop on the heave test (the SSD template ssp/stewart.ssd, 2 s at
# 1 ms) with ecos.exe under wine on the win64 DLLs and with the Linux ecos on the linux64
# libraries, and compares the two CSV files.
#
# AFLC and PDFC only: with the one step of delay a Jacobi master adds, TFL's loop
# saturates the valves from t = 0.25 s on and amplifies the last-bit differences of
# msvcrt's and glibc's sin/exp into different trajectories on the two sides.
#
# Called by scripts/test-windows.sh with WINEPREFIX set and the release FMUs extracted;
# skips with a message when the wheels cannot be fetched.
#   bash tests/windows/ecos.sh WORK_DIR
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
work=$1/ecos
wine=/usr/lib/wine/wine64
mkdir -p "$work"
# The wheels are only unpacked, never installed: ecos.exe and ecos are plain programs.
if [ ! -x "$work/ecospy/binaries/ecos" ]; then
    if ! .venv/bin/pip download -q --disable-pip-version-check --no-deps --only-binary=:all: \
        ecospy==0.7.2 tbb==2023.2.0 -d "$work/wheels"; then
        echo "test-windows: SKIPPED the ecos cross-check: cannot fetch the ecospy and tbb wheels"
        exit 0
    fi
    for wheel in "$work"/wheels/*.whl; do python3 -m zipfile -e "$wheel" "$work"; done
    chmod +x "$work/ecospy/binaries/ecos"
fi
# ecos.exe opens FMUs and SSPs with `unzip -o X -d DIR` when $SHELL names bash (Git Bash),
# with `tar -xf` otherwise; CI runs without SHELL, so it is set for ecos.exe below and
# unzip.bat is the test's stand-in for unzip.
mkdir -p "$WINEPREFIX/drive_c/test-bin"
printf '@echo off\r\nset marker=%%TEMP%%\\unzip-done-%%RANDOM%%%%RANDOM%%\r\nstart /unix /usr/bin/python3 %s "%%marker%%" %%*\r\n:wait\r\nif not exist "%%marker%%" goto wait\r\ndel "%%marker%%"\r\n' \
    "$PWD/tests/windows/unzip_shim.py" >"$WINEPREFIX/drive_c/test-bin/unzip.bat"

pairs=()
for controller in AFLC PDFC; do
    ssp="$work/$controller.ssp"
    python3 tests/windows/ecos_ssp.py ssp/stewart.ssd "$controller" target/fmu "$ssp"
    mkdir -p "$work/linux64" "$work/win64"
    (cd "$work/linux64" && LD_LIBRARY_PATH="$work/tbb-2023.2.0.data/data/lib" ../ecospy/binaries/ecos \
        simulate --path "$ssp" --parameterSet ecos --stopTime 2 --stepSize 0.001 -l warn)
    (cd "$work/win64" && SHELL=/bin/bash WINEPATH='C:\test-bin' timeout 300 "$wine" ../ecospy/binaries/ecos.exe \
        simulate --path "Z:${ssp//\//\\}" --parameterSet ecos --stopTime 2 --stepSize 0.001 -l warn)
    pairs+=("$work/linux64/$controller.csv" "$work/win64/$controller.csv")
done
python3 tests/windows/compare_csv.py "${pairs[@]}"

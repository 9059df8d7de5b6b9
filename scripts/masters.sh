#!/usr/bin/env bash
# Makes the third-party masters installed by requirements.txt runnable (sourced by
# setup.sh after the .venv exists): ecospy's wheel ships its `ecos` and `proxyfmu`
# binaries without the execute bit. Idempotent.
for exe in .venv/lib/python3*/site-packages/ecospy/binaries/ecos .venv/lib/python3*/site-packages/ecospy/binaries/proxyfmu; do
    if [ -f "$exe" ] && [ ! -x "$exe" ]; then
        chmod +x "$exe"
    fi
done

#!/usr/bin/env bash
# Makes the third-party masters installed by requirements.txt runnable (sourced by
# setup.sh after the .venv exists): ecospy's wheel ships its `ecos` and `proxyfmu`
# binaries without the execute bit. Idempotent.
for exe in .venv/lib/python3*/site-packages/ecospy/binaries/ecos .venv/lib/python3*/site-packages/ecospy/binaries/proxyfmu; do
    if [ -f "$exe" ] && [ ! -x "$exe" ]; then
        chmod +x "$exe"
    fi
done

# fmusim (the Reference FMUs' importer, prebuilt in ../shared/tools/fmusim where that is
# beside the repository) links Debian's libxml2, minizip and CVode: installed when the
# tool is there and the packages are not (its README names them).
if [ -x ../shared/tools/fmusim/fmusim ]; then
    fmusim_packages="libxml2 libminizip1 libsundials-cvode6"
    if ! dpkg -s $fmusim_packages >/dev/null 2>&1; then
        echo "setup: installing fmusim's runtime libraries ($fmusim_packages)"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq
        apt-get install -y -qq $fmusim_packages >/dev/null
    fi
fi

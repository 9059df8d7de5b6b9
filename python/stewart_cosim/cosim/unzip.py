"""Each FMU unzipped once per process (keyed by path and mtime) into one temporary folder,
removed at exit."""

from __future__ import annotations

import atexit
import pathlib
import shutil
import tempfile

from fmpy import extract

_UNZIPPED: dict = {}
_UNZIP_ROOT: list = []


def unzipped(fmu: pathlib.Path) -> str:
    fmu = pathlib.Path(fmu).resolve()
    key = (str(fmu), fmu.stat().st_mtime_ns)
    if key not in _UNZIPPED:
        if not _UNZIP_ROOT:
            _UNZIP_ROOT.append(tempfile.mkdtemp(prefix="stewart_fmus_"))
        d = pathlib.Path(_UNZIP_ROOT[0]) / f"{fmu.stem}_{len(_UNZIPPED)}"
        extract(str(fmu), unzipdir=str(d))
        _UNZIPPED[key] = str(d)
    return _UNZIPPED[key]


def remove_unzipped():
    for d in _UNZIP_ROOT:
        shutil.rmtree(d, ignore_errors=True)
    _UNZIP_ROOT.clear()
    _UNZIPPED.clear()



# Removed at exit even where nobody calls cleanup() (a test run, a script).
atexit.register(remove_unzipped)

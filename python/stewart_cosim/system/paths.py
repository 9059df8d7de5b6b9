"""Where the package finds the repository's files.

An installed package cannot know where the repository is, so it is told: the
environment variable ``STEWART_ROOT``, or else the current working directory (the
scripts, ``stewart-cosim`` through scripts/main.sh and the tests all run from the
repository's top). Two folders can be moved on their own, e.g. to try FMUs built
elsewhere: ``STEWART_FMU_DIR`` (the packaged FMUs, default ``target/fmu``) and
``STEWART_SSP_DIR`` (the SSP files written, default ``target/ssp``).

Read once, when the package is imported.
"""

from __future__ import annotations

import os
import pathlib


class RepositoryNotFound(FileNotFoundError):
    """A file of the repository is not where ROOT says: the message says how to point at it."""


def _env_path(name: str, default: pathlib.Path) -> pathlib.Path:
    value = os.environ.get(name)
    return pathlib.Path(value).resolve() if value else default


ROOT = _env_path("STEWART_ROOT", pathlib.Path.cwd())
FMU_DIR = _env_path("STEWART_FMU_DIR", ROOT / "target" / "fmu")
SSP_DIR = _env_path("STEWART_SSP_DIR", ROOT / "target" / "ssp")
# The generated modelDescription.xml of every FMU, checked in (the controller registry reads them).
MODEL_DESCRIPTIONS = ROOT / "modelDescription"
# The checked-in SSD template of the closed loop.
SSD_TEMPLATE = ROOT / "ssp" / "stewart.ssd"
# The 3D view's bundled script (scripts/setup-view.sh writes it).
VIEWER_BUNDLE = ROOT / "target" / "viewer" / "viewer.js"
OUT_DIR = ROOT / "out"

"""The console script ``stewart-cosim``: ``python -m stewart_cosim`` (``__main__.py``),
with one plain line instead of a traceback when the repository is not found (run it from
the repository's top folder, or set STEWART_ROOT: paths.py)."""

from __future__ import annotations

import sys

from .paths import RepositoryNotFound


def main(argv=None) -> int:
    try:
        from .__main__ import main as run

        return run(argv)
    except RepositoryNotFound as e:
        print(f"stewart-cosim: {e}", file=sys.stderr)
        return 2

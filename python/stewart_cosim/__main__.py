"""``python -m stewart_cosim``: the console script ``stewart-cosim`` (cli.py)."""

from .cli import main

raise SystemExit(main())

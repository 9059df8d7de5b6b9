"""Kept for ``python -m stewart_cosim.bench_study`` (the docs' command): study/bench.py."""

from .study.bench import main

if __name__ == "__main__":
    raise SystemExit(main())

"""Kept for ``python -m stewart_cosim.bench_libraries`` (the docs' command): experiments/bench_libraries.py."""

from .experiments.bench_libraries import main

if __name__ == "__main__":
    raise SystemExit(main())

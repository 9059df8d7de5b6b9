"""Kept for ``from stewart_cosim import loop_fmu`` (docs/INTEROP.md): system/loop_fmu.py."""

from .system.loop_fmu import *  # noqa: F401,F403

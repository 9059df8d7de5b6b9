"""The controllers, found in one place: the FMUs whose interface is the controllers'.

A controller is not listed here by name. It is every FMU among the generated
``modelDescription/*.xml`` (``paths.MODEL_DESCRIPTIONS``) that has the controllers'
interface of docs/INTERFACE.md: the reference and measurement inputs ``pose_ref``,
``pose_ref_dot``, ``pose_ref_ddot``, ``length``, ``pA``, ``pB`` and the outputs ``u`` and
``length_ref``, each ``[1..6]``. So a new law packaged as an FMU with that interface is
run, wired into the SSPs and drawn in the report without an edit here. A file that
cannot be read, or that means to be a controller and fails the check, is skipped with
its reasons on stderr (never a crash of ``--help``). A user's own controller FMU is not
added here: user_controllers.py adds it to one run.

Order and colours (presentation only, the same on every machine): the three of the
paper's comparison first, as the report always listed them (the baseline PDFC red, AFLC
blue, the model-based TFL green), then any other controller by name, each with the next
colour of a fixed palette.

Variants: a controller run with some parameters fixed, beside it as packaged (the
study's AFLC_TD), one line each in `VARIANTS`; `variants()` is what the study runs.
"""

from __future__ import annotations

import functools
import itertools
import pathlib
import sys
from dataclasses import dataclass, field

from . import interface_check, paths

# INTERFACE.md, the contract: what a controller reads and what it commands
# (interface_check.py checks an FMU against it, with the reasons).
from .interface_check import COMMAND_SIGNALS, DOF_COUNT, FEEDBACK_SIGNALS, REF_SIGNALS  # noqa: E402,F401

KNOWN_COLORS = {"PDFC": "tab:red", "AFLC": "tab:blue", "TFL": "tab:green"}  # and their order
# matplotlib's tab10 less the colours above and purple (the study's AFLC_TD).
PALETTE = ("tab:orange", "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray")


@dataclass(frozen=True)
class Variant:
    """A controller run with some of its parameters fixed, listed after it."""

    name: str
    controller: str
    parameters: dict = field(default_factory=dict)
    color: str = "tab:gray"
    text: str = ""  # what it is, as the study's report says it


VARIANTS = (
    Variant("AFLC_TD", "AFLC", {"H_form": 1}, "tab:purple", "AFLC with the time-delay estimate of H (`H_form = 1`)"),
)


def is_controller(model_description: pathlib.Path) -> bool:
    """Whether the modelDescription.xml at this path has the controllers' interface."""
    return interface_check.check(model_description).ok


def _warn(message: str):
    print(f"stewart-cosim: warning: {message}", file=sys.stderr)


@functools.cache
def _names(folder: pathlib.Path) -> tuple[str, ...]:
    files = sorted(folder.glob("*.xml"))
    if not files:
        raise paths.RepositoryNotFound(
            f"no modelDescription/*.xml in {folder}: run from the repository's top folder, "
            "or set STEWART_ROOT to it")
    found = []
    for f in files:
        itf = interface_check.check(f)
        if itf.ok:
            found.append(itf.model_identifier)
        elif itf.model is None or interface_check.looks_like_controller(itf.model):
            # A malformed file, or one that means to be a controller and is not: say why, go on.
            _warn(f"skipped as a controller: {itf.report()}")
    found.sort()
    return tuple([c for c in KNOWN_COLORS if c in found] + [c for c in found if c not in KNOWN_COLORS])


def names(folder: pathlib.Path | None = None, strict: bool = True) -> tuple[str, ...]:
    """The project's controllers: every controller's FMU name (its modelIdentifier, so
    target/fmu/<name>.fmu), in the order above. `strict=False`: none, instead of
    RepositoryNotFound, where there is no checkout (a Dask worker or scheduler started
    elsewhere)."""
    try:
        return _names(pathlib.Path(folder or paths.MODEL_DESCRIPTIONS).resolve())
    except paths.RepositoryNotFound:
        if strict:
            raise
        return ()


def variants(strict: bool = True) -> dict[str, tuple]:
    """{variant: (FMU name, fixed parameters)}: every controller as packaged, each
    followed by its `VARIANTS`, in the order of `names()`."""
    out = {}
    for c in names(strict=strict):
        out[c] = (c, {})
        out.update((v.name, (c, dict(v.parameters))) for v in VARIANTS if v.controller == c)
    return out


def variant_colors(strict: bool = True) -> dict[str, str]:
    """{variant: matplotlib colour}: a controller's own, a variant's from `VARIANTS`."""
    own = colors(names(strict=strict))
    fixed = {v.name: v.color for v in VARIANTS}
    return {v: own[v] if v in own else fixed[v] for v in variants(strict)}


def colors(controllers=None) -> dict[str, str]:
    """{controller: matplotlib colour}, in the order of `controllers` (default: `names()`)."""
    controllers = names() if controllers is None else tuple(controllers)
    free = itertools.cycle(PALETTE)
    return {c: KNOWN_COLORS[c] if c in KNOWN_COLORS else next(free) for c in controllers}

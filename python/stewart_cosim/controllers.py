"""The controllers, found in one place: the FMUs whose interface is the controllers'.

A controller is not listed here by name. It is every FMU among the generated
``modelDescription/*.xml`` (``paths.MODEL_DESCRIPTIONS``) that has the controllers'
interface of docs/INTERFACE.md: the reference and measurement inputs ``pose_ref``,
``pose_ref_dot``, ``pose_ref_ddot``, ``length``, ``pA``, ``pB`` and the outputs ``u`` and
``length_ref``, each ``[1..6]``. So a new law packaged as an FMU with that interface is
run, wired into the SSPs and drawn in the report without an edit here.

Order and colours (presentation only, the same on every machine): the three of the
paper's comparison first, as the report always listed them (the baseline PDFC red, AFLC
blue, the model-based TFL green), then any other controller by name, each with the next
colour of a fixed palette. Variants of a controller (the study's AFLC_TD) are
the study's business: ``study.VARIANTS`` and its colours.
"""

from __future__ import annotations

import functools
import itertools
import pathlib
import xml.etree.ElementTree as ET

from . import paths

# INTERFACE.md, the contract: what a controller reads and what it commands.
REF_SIGNALS = ("pose_ref", "pose_ref_dot", "pose_ref_ddot")
FEEDBACK_SIGNALS = ("length", "pA", "pB")
COMMAND_SIGNALS = ("u", "length_ref")
DOF_COUNT = 6

KNOWN_COLORS = {"PDFC": "tab:red", "AFLC": "tab:blue", "TFL": "tab:green"}  # and their order
# matplotlib's tab10 less the colours above and purple (the study's AFLC_TD).
PALETTE = ("tab:orange", "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray")


def _vector(signal: str) -> set[str]:
    return {f"{signal}[{i}]" for i in range(1, DOF_COUNT + 1)}


_INPUTS = set().union(*(_vector(s) for s in REF_SIGNALS + FEEDBACK_SIGNALS))
_OUTPUTS = set().union(*(_vector(s) for s in COMMAND_SIGNALS))


def is_controller(model_description: pathlib.Path) -> bool:
    """Whether the modelDescription.xml at this path has the controllers' interface."""
    root = ET.parse(model_description).getroot()
    by_causality: dict[str, set[str]] = {}
    for v in root.iter("ScalarVariable"):
        by_causality.setdefault(v.get("causality", "local"), set()).add(v.get("name"))
    return _INPUTS <= by_causality.get("input", set()) and _OUTPUTS <= by_causality.get("output", set())


def _model_identifier(model_description: pathlib.Path) -> str:
    cs = ET.parse(model_description).getroot().find("CoSimulation")
    if cs is None:
        raise ValueError(f"{model_description}: not a co-simulation FMU")
    return cs.get("modelIdentifier")


@functools.cache
def _names(folder: pathlib.Path) -> tuple[str, ...]:
    files = sorted(folder.glob("*.xml"))
    if not files:
        raise paths.RepositoryNotFound(
            f"no modelDescription/*.xml in {folder}: run from the repository's top folder, "
            "or set STEWART_ROOT to it")
    found = sorted(_model_identifier(f) for f in files if is_controller(f))
    return tuple([c for c in KNOWN_COLORS if c in found] + [c for c in found if c not in KNOWN_COLORS])


def names(folder: pathlib.Path | None = None) -> tuple[str, ...]:
    """Every controller's FMU name (its modelIdentifier, so target/fmu/<name>.fmu), in the
    order above."""
    return _names(pathlib.Path(folder or paths.MODEL_DESCRIPTIONS).resolve())


def colors(controllers=None) -> dict[str, str]:
    """{controller: matplotlib colour}, in the order of `controllers` (default: `names()`)."""
    controllers = names() if controllers is None else tuple(controllers)
    free = itertools.cycle(PALETTE)
    return {c: KNOWN_COLORS[c] if c in KNOWN_COLORS else next(free) for c in controllers}

"""The search space an FMU declares for a robust tuning, read from its modelDescription.xml.

A parameter's declared ``min``/``max`` say what the model accepts, not where a search is
worth making (the project's gains declare ``min = 0`` and no max), so an FMU can declare
its search space apart, as one tool's annotation at the top of its description (FMI 2.0
allows no annotation inside a ScalarVariable)::

    FMI 2.0: <VendorAnnotations><Tool name="org.stewart-cosim.tuning"><SearchSpace>…
    FMI 3.0: <Annotations><Annotation type="org.stewart-cosim.tuning"><SearchSpace>…

    <Gain variable="K_f" min="80" max="600" scale="log"/>
    <Coordinate name="omega_n" min="40" max="200" start="120" scale="log">
      <Sets variable="K_p" factor="1" power="2"/>     K_p = 1 · omega_n²
      <Sets variable="K_d" factor="1.5" power="1"/>   K_d = 1.5 · omega_n
    </Coordinate>

in the order of the search. The project's FMUs write it from their variable tables
(``Spec::search`` in src/); any other FMU may. Read with ElementTree, without fmpy.
"""

from __future__ import annotations

import pathlib
import xml.etree.ElementTree as ElementTree
import zipfile
from dataclasses import dataclass

TOOL = "org.stewart-cosim.tuning"
SCALES = ("linear", "log")


class SearchSpaceError(ValueError):
    """A search-space annotation that cannot be read: the message says where."""


@dataclass(frozen=True)
class Range:
    """A parameter searched over its own range (`scale`: "linear", "log", or None: not said)."""

    variable: str
    min: float
    max: float
    scale: str | None


@dataclass(frozen=True)
class Coordinate:
    """A coordinate that is not a parameter: it sets each of `sets`, (variable, factor,
    power), to factor · coordinate^power."""

    name: str
    min: float
    max: float
    start: float
    scale: str | None
    sets: tuple
    description: str = ""


def _description_text(path: pathlib.Path) -> bytes:
    if path.suffix.lower() == ".xml":
        return path.read_bytes()
    with zipfile.ZipFile(path) as z:
        return z.read("modelDescription.xml")


def _number(element, attribute: str, where: str) -> float:
    text = element.get(attribute)
    try:
        return float(text)
    except (TypeError, ValueError):
        raise SearchSpaceError(f"{where}: {attribute}={text!r} is not a number") from None


def _scale(element, where: str) -> str | None:
    scale = element.get("scale")
    if scale is not None and scale not in SCALES:
        raise SearchSpaceError(f"{where}: scale={scale!r}, not one of {', '.join(SCALES)}")
    return scale


def read(path) -> tuple | None:
    """The search space declared in the FMU (or bare modelDescription.xml) at `path`: a
    tuple of `Range` and `Coordinate` in search order, or None where it declares none."""
    path = pathlib.Path(path)
    root = ElementTree.fromstring(_description_text(path))
    holders = [t for t in root.findall("VendorAnnotations/Tool") if t.get("name") == TOOL]
    holders += [a for a in root.findall("Annotations/Annotation") if a.get("type") == TOOL]
    spaces = [s for h in holders for s in h.findall("SearchSpace")]
    if not spaces:
        return None
    if len(spaces) > 1:
        raise SearchSpaceError(f"{path.name}: {len(spaces)} search spaces of {TOOL}, one expected")
    entries = []
    for e in spaces[0]:
        if e.tag == "Gain":
            where = f"{path.name}: search space, Gain {e.get('variable')!r}"
            if not e.get("variable"):
                raise SearchSpaceError(f"{where}: no variable")
            entries.append(Range(e.get("variable"), _number(e, "min", where), _number(e, "max", where),
                                 _scale(e, where)))
        elif e.tag == "Coordinate":
            where = f"{path.name}: search space, Coordinate {e.get('name')!r}"
            sets = tuple((s.get("variable"), _number(s, "factor", where), int(_number(s, "power", where)))
                         for s in e.findall("Sets"))
            if not e.get("name") or not sets or not all(v for v, _, _ in sets):
                raise SearchSpaceError(f"{where}: needs a name and Sets variable=… factor=… power=…")
            entries.append(Coordinate(e.get("name"), _number(e, "min", where), _number(e, "max", where),
                                      _number(e, "start", where), _scale(e, where), sets,
                                      e.get("description", "")))
        else:
            raise SearchSpaceError(f"{path.name}: search space: unknown element <{e.tag}>")
    return tuple(entries)

"""The master's data: the bus every output is read into and every input set from, the
slots (one per component: its FMI calls of a communication point on the bus) and the
`Result` a run returns."""

from __future__ import annotations

import ctypes
from ctypes import c_int, c_uint
from dataclasses import dataclass

import numpy as np

from .instance import Instance

# ---------------------------------------------------------------------------- result


@dataclass
class Result:
    time: np.ndarray
    data: np.ndarray  # (n+1, ncols): row k = values at time[k]
    columns: list
    wall_time: float = 0.0
    order: str = "gauss-seidel"

    def __post_init__(self):
        self.index = {c: i for i, c in enumerate(self.columns)}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.index[name]]
        except KeyError:
            raise KeyError(f"{name!r} was not recorded (recorded: {', '.join(self.columns[:8])}, ...)") from None

    def __contains__(self, name):
        return name in self.index

    def block(self, comp: str, signal: str, n: int = 6) -> np.ndarray:
        """The (rows, n) matrix of comp.signal[1..n]."""
        return np.column_stack([self[f"{comp}.{signal}[{i}]"] for i in range(1, n + 1)])

    def to_csv(self, path, columns=None):
        cols = columns or self.columns
        idx = [self.index[c] for c in cols]
        arr = np.column_stack([self.time, self.data[:, idx]])
        np.savetxt(path, arr, delimiter=",", header=",".join(["time"] + list(cols)), comments="", fmt="%.9g")


# ------------------------------------------------------------------------------ bus
#
# The bus: one preallocated matrix, row k = every recorded or connected output at t_k,
# each component's outputs one contiguous block of columns in stepping order. FMI calls
# read outputs into a row and set inputs from it in place, by address: no copies, no
# Python floats in the loop.

_DOUBLE = 8  # bytes per bus entry (float64)


@dataclass(frozen=True)
class Link:
    """One connection on the bus: the output in bus column `column` feeds the input with
    value reference `value_reference` of the component that owns the link."""

    column: int
    value_reference: int
    factor: float = 1.0  # the input = factor * the output + offset (units: ssp.Connection)
    offset: float = 0.0


class Slot:
    """One component in the loop: its instance, its outputs' block on the bus, its inputs'
    links, and the three FMI calls of a communication point: `read_outputs(k)` (into bus
    row k), `set_inputs(k)` (from bus row k), `do_step(t, h)`. Each returns the FMI status.

    Inputs whose source columns form one contiguous run are set straight from the row;
    otherwise (Jacobi order) they are gathered into a small buffer first."""

    # Slots: the loop reads these attributes several times per step.
    __slots__ = ("name", "instance", "feedthrough", "outputs", "first_column", "links", "c", "get_real",
                 "set_real", "step", "bus", "row_bytes", "n_outputs", "output_vrs", "output_base", "n_inputs",
                 "input_vrs", "input_base", "gather", "buffer", "buffer_address", "scale", "shift")

    def __init__(self, name: str, instance: Instance, outputs: list[str]):
        self.name = name
        self.instance = instance
        self.feedthrough = instance.feedthrough
        self.outputs = outputs
        self.first_column = 0
        self.links: list[Link] = []
        self.c = instance.c
        self.get_real, self.set_real, self.step = instance.get_real, instance.set_real, instance.do_step

    def bind(self, bus: np.ndarray):
        """Make the calls' arguments once: value-reference arrays and byte offsets into `bus`."""
        variables = self.instance.comp.variables
        self.bus = bus
        self.row_bytes = bus.strides[0]
        self.n_outputs = len(self.outputs)
        self.output_vrs = (c_uint * self.n_outputs)(*[variables[x].valueReference for x in self.outputs])
        self.output_base = bus.ctypes.data + self.first_column * _DOUBLE  # its block in row 0
        self.links.sort(key=lambda link: link.column)
        columns = [link.column for link in self.links]
        self.n_inputs = len(columns)
        self.input_vrs = (c_uint * self.n_inputs)(*[link.value_reference for link in self.links])
        self.gather = None
        self.scale = self.shift = None
        self.input_base = bus.ctypes.data + (columns[0] * _DOUBLE if columns else 0)
        contiguous = not columns or columns == list(range(columns[0], columns[0] + len(columns)))
        converted = any((link.factor, link.offset) != (1.0, 0.0) for link in self.links)
        if converted:  # units converted on the way in: gathered, scaled, shifted
            self.scale = np.array([link.factor for link in self.links])
            self.shift = np.array([link.offset for link in self.links])
        if not contiguous or converted:
            self.gather = np.array(columns, dtype=np.intp)
            self.buffer = np.zeros(len(columns))
            self.buffer_address = self.buffer.ctypes.data

    def read_outputs(self, k: int) -> int:
        """fmi2GetReal of every output into bus row k."""
        return self.get_real(self.c, self.output_vrs, self.n_outputs, self.output_base + k * self.row_bytes)

    def set_inputs(self, k: int) -> int:
        """fmi2SetReal of every input from its source column in bus row k."""
        if self.gather is None:
            return self.set_real(self.c, self.input_vrs, self.n_inputs, self.input_base + k * self.row_bytes)
        np.take(self.bus[k], self.gather, out=self.buffer)
        if self.scale is not None:
            self.buffer *= self.scale
            self.buffer += self.shift
        return self.set_real(self.c, self.input_vrs, self.n_inputs, self.buffer_address)

    def do_step(self, t: float, h: float) -> int:
        """fmi2DoStep(t, h), no new step (the step is accepted)."""
        return self.step(self.c, t, h, 1)

    def use_null_calls(self):
        """Every FMI call of the slot replaced by a C function that returns fmi2OK at once."""
        self.get_real, self.set_real, self.step = _null(self.get_real), _null(self.set_real), _null(self.step)
        self.c = 0



_NULLS: dict = {}


def _null(f):
    """A prototype of libc's abs with the argument types of FMI function `f`: called with
    a component pointer of 0 it returns 0 (fmi2OK) without touching anything."""
    key = tuple(f.argtypes)
    if key not in _NULLS:
        libc = ctypes.CDLL(None)
        g = type(libc.abs)(("abs", libc))
        g.argtypes = list(f.argtypes)
        g.restype = c_int
        _NULLS[key] = g
    return _NULLS[key]


"""The linear model (A, B, C, D) of an FMI 2.0 Model Exchange FMU at an operating point,
through fmpy: nothing of any particular model.

    dx/dt = A dx + B du,   dy = C dx + D du

about the states x0 the FMU holds after initialization (or any set later), the inputs u0
and the outputs y0 there. The Jacobians come from the FMU's own directional derivatives
(`fmi2GetDirectionalDerivative`) where its modelDescription declares
`providesDirectionalDerivative="true"`, else from a Richardson-extrapolated central
difference of its derivatives and outputs; which one was used is part of the result
(`LinearModel.method`, `exact`) and of every file written from it.

Where the model is not smooth at the point (a kink of a valve's orifice at zero opening,
say), the two differ: an exact derivative is the one of the branch in force, the central
difference is the mean of both sides' slopes, which is also the gain a small symmetric
sinusoid sees.
"""

from __future__ import annotations

import dataclasses
from ctypes import c_double
import pathlib
import shutil
import tempfile
import time
from typing import Callable, Iterable

import numpy as np

FALLBACK = "finite differences (central, Richardson-extrapolated: steps h and h/2)"
EXACT = "directional derivatives of the FMU (fmi2GetDirectionalDerivative)"


@dataclasses.dataclass
class LinearModel:
    """The state-space model, its names and where it was taken."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    x0: np.ndarray
    u0: np.ndarray
    y0: np.ndarray
    #: How the Jacobians were computed (EXACT or FALLBACK).
    method: str
    #: Model evaluations (right-hand sides with outputs) and directional-derivative calls made.
    evaluations: int = 0
    directional_calls: int = 0
    seconds: float = 0.0
    #: What the operating point is (parameters and inputs set), as strings, for the files.
    meta: dict = dataclasses.field(default_factory=dict)

    @property
    def exact(self) -> bool:
        return self.method == EXACT

    def eigen(self) -> tuple[np.ndarray, np.ndarray]:
        """A's eigenvalues and right eigenvectors (columns)."""
        return np.linalg.eig(self.A)

    def frequency_response(self, frequencies_hz: Iterable[float], input_index: int) -> np.ndarray:
        """The outputs' response to input `input_index`, C (jωI − A)⁻¹ B + D, one row per
        frequency (complex, output units per input unit)."""
        n = self.A.shape[0]
        b = self.B[:, input_index]
        d = self.D[:, input_index]
        rows = []
        for f in frequencies_hz:
            s = 2j * np.pi * f
            rows.append(self.C @ np.linalg.solve(s * np.eye(n) - self.A, b) + d)
        return np.array(rows)

    def arrays(self) -> dict:
        """Everything, as arrays: what the .npz and .mat files hold."""
        out = dict(A=self.A, B=self.B, C=self.C, D=self.D,
                   state_names=np.array(self.states), input_names=np.array(self.inputs),
                   output_names=np.array(self.outputs), x0=self.x0, u0=self.u0, y0=self.y0,
                   method=np.array(self.method), exact=np.array(self.exact))
        for key, value in self.meta.items():
            out[f"meta_{key}"] = np.array(str(value))
        return out

    @classmethod
    def load_npz(cls, path: pathlib.Path) -> "LinearModel":
        """A model saved by `save_npz`, back (its meta as the strings written)."""
        with np.load(path) as d:
            meta = {k[len("meta_"):]: str(d[k]) for k in d.files if k.startswith("meta_")}
            return cls(A=d["A"], B=d["B"], C=d["C"], D=d["D"], states=[str(n) for n in d["state_names"]],
                       inputs=[str(n) for n in d["input_names"]], outputs=[str(n) for n in d["output_names"]],
                       x0=d["x0"], u0=d["u0"], y0=d["y0"], method=str(d["method"]), meta=meta)

    def save_npz(self, path: pathlib.Path) -> pathlib.Path:
        path = pathlib.Path(path)
        np.savez(path, **self.arrays())
        return path

    def save_mat(self, path: pathlib.Path) -> pathlib.Path:
        """A MATLAB file (scipy.io; scipy is the optional `tune` extra): the names as cell arrays."""
        try:
            from scipy.io import savemat
        except ImportError as e:  # pragma: no cover - scipy is in requirements.txt
            raise RuntimeError("writing a .mat file needs scipy (pip install 'stewart-cosim[tune]')") from e
        arrays = self.arrays()
        for key in ("state_names", "input_names", "output_names"):
            arrays[key] = np.array(arrays[key], dtype=object)
        arrays["method"] = self.method
        arrays["exact"] = self.exact
        path = pathlib.Path(path)
        savemat(path, arrays, do_compression=True)
        return path

    def state_space(self):
        """A python-control `StateSpace` with the names (pip `control`, the optional `linear` extra)."""
        try:
            import control
        except ImportError as e:
            raise RuntimeError("a StateSpace needs python-control (pip install 'stewart-cosim[linear]')") from e
        return control.ss(self.A, self.B, self.C, self.D, states=list(self.states),
                          inputs=list(self.inputs), outputs=list(self.outputs))


class ModelExchange:
    """One FMI 2.0 Model Exchange instance of an FMU in Continuous-Time Mode, as a solver or a
    linearization uses it: states and inputs in, derivatives and outputs out, each model
    evaluation counted."""

    def __init__(self, fmu: pathlib.Path | str, parameters: dict | None = None, inputs: dict | None = None,
                 instance_name: str = "linear"):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        self.path = pathlib.Path(fmu)
        md = read_model_description(str(self.path))
        if md.modelExchange is None:
            raise ValueError(f"{self.path.name} offers no Model Exchange")
        self.md = md
        self.provides_directional = bool(md.modelExchange.providesDirectionalDerivative)
        self._unzipped = extract(str(self.path), unzipdir=tempfile.mkdtemp(prefix="stewart_linear_"))
        by_name = {v.name: v for v in md.modelVariables}
        self._by_name = by_name
        self.state_vars = [d.variable.derivative for d in md.derivatives]
        self.derivative_vars = [d.variable for d in md.derivatives]
        self.input_vars = [v for v in md.modelVariables
                           if v.causality == "input" and v.variability == "continuous" and v.type == "Real"]
        self.output_vars = [o.variable for o in md.outputs if o.variable.type == "Real"]
        self.nx = len(self.state_vars)
        self.evaluations = 0
        self.directional_calls = 0
        self.fmu = FMU2Model(guid=md.guid, unzipDirectory=self._unzipped,
                             modelIdentifier=md.modelExchange.modelIdentifier, instanceName=instance_name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for name, value in (parameters or {}).items():
            self.set(name, value)
        for name, value in (inputs or {}).items():
            self.set(name, value)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        while self.fmu.newDiscreteStates()[0]:
            pass
        self.fmu.enterContinuousTimeMode()
        self._x = (c_double * self.nx)()
        self._dx = (c_double * self.nx)()
        self._state_vrs = [v.valueReference for v in self.state_vars]
        self._derivative_vrs = [v.valueReference for v in self.derivative_vars]
        self._input_vrs = [v.valueReference for v in self.input_vars]
        self._output_vrs = [v.valueReference for v in self.output_vars]

    def variable(self, name: str):
        try:
            return self._by_name[name]
        except KeyError:
            raise KeyError(f"{self.path.name} has no variable {name}") from None

    def set(self, name: str, value) -> None:
        v = self.variable(name)
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            raise TypeError(f"{name} is a {v.type}")

    def nominals(self) -> np.ndarray:
        out = (c_double * self.nx)()
        self.fmu.getNominalsOfContinuousStates(out, self.nx)
        return np.array(out)

    def states(self) -> np.ndarray:
        self.fmu.getContinuousStates(self._x, self.nx)
        return np.array(self._x)

    def inputs(self) -> np.ndarray:
        return np.array(self.fmu.getReal(self._input_vrs)) if self._input_vrs else np.zeros(0)

    def outputs(self) -> np.ndarray:
        return np.array(self.fmu.getReal(self._output_vrs)) if self._output_vrs else np.zeros(0)

    def set_time(self, t: float) -> None:
        self.fmu.setTime(float(t))

    def set_states(self, x) -> None:
        self._x[:] = [float(v) for v in x]
        self.fmu.setContinuousStates(self._x, self.nx)

    def set_inputs(self, u) -> None:
        if self._input_vrs:
            self.fmu.setReal(self._input_vrs, [float(v) for v in u])

    def derivatives(self) -> np.ndarray:
        """The derivatives at the states and inputs set: one model evaluation."""
        self.evaluations += 1
        self.fmu.getDerivatives(self._dx, self.nx)
        return np.array(self._dx)

    def evaluate(self, x, u) -> tuple[np.ndarray, np.ndarray]:
        """(derivatives, outputs) at x and u: one model evaluation (the outputs are read from it)."""
        self.set_states(x)
        self.set_inputs(u)
        dx = self.derivatives()
        return dx, self.outputs()

    def directional(self, unknowns: list[int], knowns: list[int], seed) -> np.ndarray:
        self.directional_calls += 1
        return np.array(self.fmu.getDirectionalDerivative(unknowns, knowns, [float(s) for s in seed]))

    def close(self) -> None:
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self._unzipped, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def richardson_jacobian(f: Callable[[np.ndarray], np.ndarray], z0: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """∂f/∂z at z0, column j by the central difference with step steps[j] and steps[j]/2,
    extrapolated (4 D(h/2) − D(h)) / 3: error O(h⁴) where f is smooth. 4 evaluations a column."""
    columns = []
    for j, h in enumerate(steps):
        def central(step):
            e = np.zeros_like(z0)
            e[j] = step
            return (f(z0 + e) - f(z0 - e)) / (2 * step)
        columns.append((4 * central(h / 2) - central(h)) / 3)
    return np.array(columns).T


def input_scale(variable) -> float:
    """The size an input varies over: its nominal, else the larger bound of its range, else 1."""
    nominal = getattr(variable, "nominal", None)
    if nominal:
        return abs(float(nominal))
    bounds = [abs(float(b)) for b in (variable.min, variable.max) if b is not None]
    return max(bounds) if bounds else 1.0


def linearize(model: ModelExchange, method: str = "auto", relative_step: float = 1e-6, meta: dict | None = None) -> LinearModel:
    """(A, B, C, D) of `model` at its present states and inputs. `method`: "auto" (the FMU's
    directional derivatives when it declares them, else finite differences), "exact" (refuse
    an FMU without them), "fd" (finite differences whatever the FMU offers)."""
    if method not in ("auto", "exact", "fd"):
        raise ValueError(f"method {method!r}: auto, exact or fd")
    if method == "exact" and not model.provides_directional:
        raise ValueError(f"{model.path.name} does not declare providesDirectionalDerivative=\"true\"")
    use_exact = model.provides_directional and method != "fd"
    x0, u0 = model.states(), model.inputs()
    start_evals, start_calls, t0 = model.evaluations, model.directional_calls, time.perf_counter()
    dx0, y0 = model.evaluate(x0, u0)
    nx, nu, ny = len(x0), len(u0), len(y0)
    if use_exact:
        unknowns = model._derivative_vrs + model._output_vrs
        jac = np.zeros((nx + ny, nx + nu))
        knowns = model._state_vrs + model._input_vrs
        for j in range(nx + nu):
            seed = np.zeros(nx + nu)
            seed[j] = 1.0
            jac[:, j] = model.directional(unknowns, knowns, seed)
    else:
        scale_x = np.maximum(np.abs(x0), model.nominals())
        scale_u = np.array([max(abs(u), input_scale(v)) for u, v in zip(u0, model.input_vars)])
        steps = relative_step * np.concatenate([scale_x, scale_u])

        def f(z):
            dx, y = model.evaluate(z[:nx], z[nx:])
            return np.concatenate([dx, y])

        jac = richardson_jacobian(f, np.concatenate([x0, u0]), steps)
        model.evaluate(x0, u0)  # leave the model where it was
    seconds = time.perf_counter() - t0
    return LinearModel(
        A=jac[:nx, :nx], B=jac[:nx, nx:], C=jac[nx:, :nx], D=jac[nx:, nx:],
        states=[v.name for v in model.state_vars], inputs=[v.name for v in model.input_vars],
        outputs=[v.name for v in model.output_vars], x0=x0, u0=u0, y0=y0,
        method=EXACT if use_exact else FALLBACK,
        evaluations=model.evaluations - start_evals, directional_calls=model.directional_calls - start_calls,
        seconds=seconds, meta={"fmu": model.path.name, "derivatives_at_point_max_abs": float(np.max(np.abs(dx0))),
                               **(meta or {})})


def modes(A: np.ndarray) -> list[dict]:
    """Each eigenvalue of A with its undamped frequency |λ|/2π, damping −Re λ/|λ| and
    eigenvector; a complex pair once (Im λ ≥ 0), slowest first."""
    values, vectors = np.linalg.eig(A)
    out = []
    for k, lam in enumerate(values):
        if lam.imag < 0:
            continue
        magnitude = abs(lam)
        out.append(dict(eigenvalue=lam, frequency_hz=magnitude / (2 * np.pi),
                        damped_hz=abs(lam.imag) / (2 * np.pi),
                        damping=(-lam.real / magnitude) if magnitude > 0 else float("nan"),
                        vector=vectors[:, k]))
    out.sort(key=lambda m: m["frequency_hz"])
    return out

"""The plant's linear model at an operating point, and its modes: `stewart-cosim linearize`.

The operating point is the Model Exchange plant as initialization leaves it: at rest at
`pose_start`, its chamber pressures the ones that statically hold the platform there (the
FMU solves for them). Options move it: a pose, a payload (a point mass at the platform's
centre of mass added to `m_p`), the valve commands held, any plant parameter.

The modes: A's eigenvalues as undamped frequency |λ|/2π and damping −Re λ/|λ|, each named by
the motion of its eigenvector (the platform's twist, rotations weighted by the platform's
radii of gyration, so a share is one of kinetic energy of the platform alone). An oil-column
mode is one the platform moves in; the spool's modes (80 Hz, ζ = 0.7) and the closed valves'
integrators (|λ| ≈ 0: the oil in a chamber only changes by valve flow, so with the valves
centred each chamber's oil volume is conserved, as is the quaternion's norm) are told apart.

The closed-valve heave prediction √(K/M): K = K_h Σ n_z,i², with the leg's hydraulic stiffness
at mid-stroke K_h = E (A1²/V_A + A2²/V_B) from the parameters and n_z,i = ∂l_i/∂z from the
linear model's C (kinematics only); M = 1/(∂v̇_z/∂F_z) from B's column of the external
heave force (mechanics only: heave decouples from the other DOFs at home by symmetry).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import pathlib
import sys

import numpy as np

from ..cosim import linear
from ..system.paths import FMU_DIR, OUT_DIR
from .metrics import DOF_NAMES

PLANT_FMU = FMU_DIR / "StewartPlatform.fmu"
# What "friction off" sets: the oil columns alone (the Coulomb sign's tanh, linearized at
# rest, is a damper of F_s / v_eps ≈ 2.5e5 N·s/m per leg that overdamps them).
FRICTIONLESS = {"F_c": 0.0, "F_s": 0.0, "b": 0.0}
TWIST = ("state.velocity[1]", "state.velocity[2]", "state.velocity[3]",
         "state.omega[1]", "state.omega[2]", "state.omega[3]")
# |λ| below this (rad/s) is an integrator of the closed valves (the slowest real mode
# otherwise, cross-piston leakage's, is ≈ 0.04 1/s: kept apart by the eigenvector's motion).
INTEGRATOR = 1e-6


@dataclasses.dataclass
class OperatingPoint:
    pose: tuple | None = None
    payload: float = 0.0
    valves: tuple | None = None
    parameters: dict = dataclasses.field(default_factory=dict)

    def fmu_parameters(self, md_start: dict) -> dict:
        out = dict(self.parameters)
        if self.pose is not None:
            out.update({f"pose_start[{k + 1}]": float(v) for k, v in enumerate(self.pose)})
        if self.payload:
            out["m_p"] = float(out.get("m_p", md_start["m_p"])) + float(self.payload)
        return out

    def fmu_inputs(self) -> dict:
        return {f"u[{k + 1}]": float(v) for k, v in enumerate(self.valves)} if self.valves is not None else {}

    def describe(self) -> dict:
        return {"pose_start": "default (home)" if self.pose is None else list(self.pose),
                "payload_kg": self.payload, "valves_V": "centred (0)" if self.valves is None else list(self.valves),
                "parameters": self.parameters or "defaults"}


def _starts(fmu: pathlib.Path) -> dict:
    from fmpy import read_model_description

    return {v.name: v.start for v in read_model_description(str(fmu)).modelVariables}


def plant_linear(point: OperatingPoint | None = None, fmu: pathlib.Path | None = None, method: str = "auto") -> linear.LinearModel:
    """The plant's (A, B, C, D) at `point` (default: rest at pose_start, equilibrium pressures)."""
    point = point or OperatingPoint()
    fmu = pathlib.Path(fmu or PLANT_FMU)
    if not fmu.is_file():
        raise FileNotFoundError(f"{fmu} is missing: run `bash scripts/setup.sh`")
    starts = _starts(fmu)
    with linear.ModelExchange(fmu, parameters=point.fmu_parameters(starts), inputs=point.fmu_inputs()) as me:
        return linear.linearize(me, method=method, meta={"operating_point": point.describe()})


def _index(lm: linear.LinearModel, name: str) -> int:
    return lm.states.index(name)


def dof_modes(lm: linear.LinearModel, inertia_radii: np.ndarray | None = None, nominals: np.ndarray | None = None) -> list[dict]:
    """Every mode (a complex pair once) with its kind ("oil column", "spool", "integrator",
    "pressure"), the DOF its platform motion is mostly in and that DOF's share."""
    radii = np.ones(3) if inertia_radii is None else np.asarray(inertia_radii)
    twist = [_index(lm, n) for n in TWIST]
    spool = [k for k, n in enumerate(lm.states) if n.endswith(".x_v") or n.endswith(".v_v")]
    scale = nominals if nominals is not None else np.maximum(np.abs(lm.x0), 1.0)
    out = []
    for m in linear.modes(lm.A):
        lam, v = m["eigenvalue"], m["vector"]
        # The platform's share: how much the eigenvector's rates of the six DOFs carry.
        motion = np.abs(v[twist]) * np.concatenate([np.ones(3), radii])
        scaled = np.abs(v) / scale
        spool_share = float(np.sum(scaled[spool] ** 2) / np.sum(scaled ** 2))
        dof = int(np.argmax(motion))
        total = float(np.sum(motion ** 2))
        if abs(lam) < INTEGRATOR:
            kind = "integrator"
        elif spool_share > 0.5:
            kind = "spool"
        elif total > 0 and abs(lam) > 1.0:
            kind = "oil column"
        else:
            kind = "pressure"
        out.append({**m, "kind": kind, "dof": DOF_NAMES[dof] if total > 0 else "-",
                    "share": float(motion[dof] ** 2 / total) if total > 0 else 0.0})
    return out


def heave_prediction(lm: linear.LinearModel, parameters: dict) -> dict:
    """√(K/M) of the closed valves at home (module docstring): K from the parameters and C's
    kinematics, M from B's external heave force."""
    p = {k: float(parameters[k]) for k in ("stroke", "V_0A", "V_0B", "A1", "A2", "E")}
    half = 0.5 * p["stroke"]
    v_a, v_b = p["V_0A"] + p["A1"] * half, p["V_0B"] + p["A2"] * half
    k_h = p["E"] * (p["A1"] ** 2 / v_a + p["A2"] ** 2 / v_b)
    z = _index(lm, "state.position[3]")
    n_z = np.array([lm.C[lm.outputs.index(f"length[{i}]"), z] for i in range(1, 7)])
    k = k_h * float(np.sum(n_z ** 2))
    inverse_mass = lm.B[_index(lm, "state.velocity[3]"), lm.inputs.index("wrench_ext[3]")]
    m = 1.0 / inverse_mass
    return {"K_h": k_h, "n_z": n_z, "K": k, "M": m, "frequency_hz": math.sqrt(k / m) / (2 * math.pi)}


def modes_table(lm: linear.LinearModel, kinds=("oil column",)) -> list[dict]:
    return [m for m in dof_modes(lm, inertia_radii(lm), nominals(lm)) if m["kind"] in kinds]


def inertia_radii(lm: linear.LinearModel) -> np.ndarray:
    """The platform's radii of gyration √(I_p/m_p) (m), from the FMU's start values."""
    starts = _starts(PLANT_FMU if not lm.meta.get("fmu_path") else pathlib.Path(lm.meta["fmu_path"]))
    m_p = float(starts["m_p"])
    return np.array([math.sqrt(float(starts[f"I_p[{k}]"]) / m_p) for k in (1, 2, 3)])


def nominals(lm: linear.LinearModel) -> np.ndarray:
    from fmpy import read_model_description

    md = read_model_description(str(PLANT_FMU))
    by_name = {v.name: v for v in md.modelVariables}
    return np.array([float(by_name[n].nominal or 1.0) if getattr(by_name[n], "nominal", None) else 1.0
                     for n in lm.states])


def format_modes(lm: linear.LinearModel, title: str) -> str:
    rows = [f"{title} ({lm.method}; {lm.evaluations} model evaluations, {lm.seconds * 1e3:.0f} ms)",
            f"{'kind':<11} {'DOF':<6} {'share':>6} {'f_n [Hz]':>9} {'zeta':>8}  eigenvalue [1/s]"]
    for m in dof_modes(lm, inertia_radii(lm), nominals(lm)):
        lam = m["eigenvalue"]
        rows.append(f"{m['kind']:<11} {m['dof']:<6} {m['share']:6.2f} {m['frequency_hz']:9.3f} {m['damping']:8.4f}  "
                    f"{lam.real:.4g}{lam.imag:+.4g}j")
    return "\n".join(rows)


def nonlinear_response(pattern, dof: int, frequency: float, amplitude: float, parameters: dict | None = None,
                       fmu: pathlib.Path | None = None, settle_periods: int = 2, periods: int = 4) -> complex:
    """pose[dof] per volt of the nonlinear plant (Co-Simulation, its own integrator) driven
    open-loop from rest by amplitude · pattern · sin(2πft) on the six valves: the first
    harmonic over the last whole `periods`, a linear trend (the valves' integrator drifting
    on the orifice's asymmetry) removed first. The command is held over each step at its
    mid-step value, so the hold adds no lag."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    fmu = pathlib.Path(fmu or PLANT_FMU)
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    step = min(1e-3, 1.0 / (50.0 * frequency))
    n_settle = int(round(settle_periods / (frequency * step)))
    n = int(round(periods / (frequency * step)))
    folder = extract(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="nonlinear_response")
    try:
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        for name, value in (parameters or {}).items():
            slave.setReal([vr[name]], [float(value)])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        valves = [vr[f"u[{i}]"] for i in range(1, 7)]
        pose = vr[f"pose[{dof + 1}]"]
        omega = 2 * math.pi * frequency
        ys = np.empty(n)
        for k in range(n_settle + n):
            t = k * step
            command = amplitude * math.sin(omega * (t + 0.5 * step))
            slave.setReal(valves, [command * w for w in pattern])
            slave.doStep(t, step)
            if k >= n_settle:
                ys[k - n_settle] = slave.getReal([pose])[0]
        slave.terminate()
    finally:
        slave.freeInstance()
        import shutil

        shutil.rmtree(folder, ignore_errors=True)
    t = (n_settle + 1 + np.arange(n)) * step
    trend = np.polyval(np.polyfit(t, ys, 1), t)
    harmonic = 2.0 / n * np.sum((ys - trend) * np.exp(-1j * omega * t))
    return complex(harmonic / (amplitude * -1j))


def _floats(text: str, n: int, what: str) -> tuple:
    values = tuple(float(x) for x in text.split(","))
    if len(values) != n:
        raise argparse.ArgumentTypeError(f"{what}: {n} comma-separated numbers, got {len(values)}")
    return values


def main(argv=None) -> int:
    p = argparse.ArgumentParser(
        prog="stewart-cosim linearize",
        description="The plant's linear model (A, B, C, D) at an operating point, as .npz and MATLAB .mat, "
                    "with the state, input and output names, and its modes. Default point: at rest at "
                    "pose_start with the pressures that hold it (the FMU's initialization). The Jacobians are the "
                    "FMU's directional derivatives where it declares them, else a Richardson-extrapolated "
                    "central difference (said in the output and in the files' `method`).")
    p.add_argument("--pose", type=lambda s: _floats(s, 6, "--pose"), metavar="X,Y,Z,ROLL,PITCH,YAW",
                   help="pose_start in m and rad (default: the FMU's, home)")
    p.add_argument("--payload", type=float, default=0.0, metavar="KG",
                   help="a point mass at the platform's centre of mass, added to m_p (default 0)")
    p.add_argument("--valves", type=lambda s: _floats(s, 6, "--valves"), metavar="U1,...,U6",
                   help="valve commands held, in V (default: centred, 0)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="any plant parameter (repeatable)")
    p.add_argument("--frictionless", action="store_true", help="friction off (F_c = F_s = b = 0): the oil columns alone")
    p.add_argument("--method", choices=("auto", "exact", "fd"), default="auto",
                   help="auto: directional derivatives if the FMU declares them, else finite differences")
    p.add_argument("--fmu", type=pathlib.Path, default=PLANT_FMU, help=f"the plant FMU (default {PLANT_FMU})")
    p.add_argument("--out", type=pathlib.Path, default=OUT_DIR / "linear" / "plant",
                   help="files written: OUT.npz and OUT.mat (default out/linear/plant)")
    args = p.parse_args(argv)
    parameters = {}
    for item in args.set:
        name, sep, value = item.partition("=")
        if not sep:
            p.error(f"--set {item}: NAME=VALUE")
        parameters[name] = float(value)
    if args.frictionless:
        parameters.update(FRICTIONLESS)
    point = OperatingPoint(pose=args.pose, payload=args.payload, valves=args.valves, parameters=parameters)
    try:
        lm = plant_linear(point, args.fmu, args.method)
    except (FileNotFoundError, ValueError) as e:
        print(f"stewart-cosim linearize: {e}", file=sys.stderr)
        return 2
    args.out.parent.mkdir(parents=True, exist_ok=True)
    npz = lm.save_npz(args.out.with_suffix(".npz"))
    written = [npz]
    try:
        written.append(lm.save_mat(args.out.with_suffix(".mat")))
    except RuntimeError as e:
        print(f"stewart-cosim linearize: no .mat: {e}", file=sys.stderr)
    print(f"A {lm.A.shape}, B {lm.B.shape}, C {lm.C.shape}, D {lm.D.shape} at {point.describe()}")
    if not lm.exact:
        print("Jacobians: FALLBACK, finite differences (the FMU declares no directional derivatives)")
    print(format_modes(lm, "modes"))
    starts = {**_starts(args.fmu), **point.fmu_parameters(_starts(args.fmu))}
    if args.pose is None:
        h = heave_prediction(lm, starts)
        print(f"closed-valve heave prediction sqrt(K/M): K = {h['K']:.4e} N/m, M = {h['M']:.2f} kg -> "
              f"{h['frequency_hz']:.3f} Hz")
    print("wrote " + ", ".join(str(w) for w in written))
    return 0


if __name__ == "__main__":
    sys.exit(main())

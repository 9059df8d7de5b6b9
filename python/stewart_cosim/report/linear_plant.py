"""The report's section on the linearized plant: its oil-column modes per DOF at rest, as
the plant is and with friction off, against the closed-valve heave prediction √(K/M), and
the linear model's open-loop Bode per DOF (valve pattern of that DOF → pose)."""

from __future__ import annotations

import pathlib

import numpy as np

from ..experiments import linear_plant as lp
from ..experiments.metrics import DOF_NAMES
from .figures import log_axis, plt

FREQUENCIES = np.logspace(0, np.log10(300.0), 160)
# The nonlinear plant's points: open loop, valve sinusoids of the DOF's pattern at a small
# amplitude (spool ±2e-7 m, leg speeds well under the friction's v_eps: the linear regime)
# and a large one (friction breaks away).
NONLINEAR_FREQUENCIES = (2.0, 5.0, 10.0, 20.0, 50.0)
AMPLITUDES = (0.002, 0.2)


def dof_input(lm, dof: int) -> np.ndarray:
    """The valve pattern that drives DOF `dof` alone: each leg's command ∝ its length rate
    for a unit rate of that DOF (C's length_dot rows against the twist), largest 1 V."""
    twist = [lm.states.index(n) for n in lp.TWIST]
    rows = [lm.outputs.index(f"length_dot[{i}]") for i in range(1, 7)]
    pattern = lm.C[np.ix_(rows, twist)][:, dof]
    u = np.zeros(len(lm.inputs))
    for i in range(6):
        u[lm.inputs.index(f"u[{i + 1}]")] = pattern[i] / np.max(np.abs(pattern))
    return u


def dof_response(lm, dof: int, frequencies=FREQUENCIES) -> np.ndarray:
    """pose[dof] per volt of the DOF's valve pattern, complex, at `frequencies` (Hz)."""
    u = dof_input(lm, dof)
    row = lm.outputs.index(f"pose[{dof + 1}]")
    n = lm.A.shape[0]
    b = lm.B @ u
    return np.array([lm.C[row] @ np.linalg.solve(2j * np.pi * f * np.eye(n) - lm.A, b) + lm.D[row] @ u
                     for f in frequencies])


def _modes_rows(models: dict) -> list[str]:
    lines = ["| DOF | " + " | ".join(f"{name}: f_n [Hz] | ζ" for name in models) + " |",
             "|---|" + "---|---|" * len(models)]
    tables = {name: lp.modes_table(lm) for name, lm in models.items()}
    for dof in DOF_NAMES:
        cells = []
        for name in models:
            ms = sorted((m for m in tables[name] if m["dof"] == dof), key=lambda m: m["frequency_hz"])
            cells.append(" ".join(f"{m['frequency_hz']:.2f}" for m in ms) or "–")
            cells.append(" ".join(f"{m['damping']:.4f}" for m in ms) or "–")
        lines.append(f"| {dof} | " + " | ".join(cells) + " |")
    return lines


def linear_section(out: pathlib.Path, figure, dofs=DOF_NAMES) -> str:
    """The section's markdown; writes out/linear/*.npz|.mat and out/linear_bode.png. The
    nonlinear plant's points are run for `dofs` (the report's DOFs)."""
    folder = out / "linear"
    folder.mkdir(parents=True, exist_ok=True)
    rest = lp.plant_linear()
    free = lp.plant_linear(lp.OperatingPoint(parameters=dict(lp.FRICTIONLESS)))
    for name, lm in (("plant_rest", rest), ("plant_rest_frictionless", free)):
        lm.save_npz(folder / f"{name}.npz")
        lm.save_mat(folder / f"{name}.mat")
    starts = lp._starts(lp.PLANT_FMU)
    heave = lp.heave_prediction(free, starts)
    free_heave = next(m for m in lp.modes_table(free) if m["dof"] == "heave")
    values = np.linalg.eigvals(free.A)
    integrators = int(np.sum(np.abs(values) < lp.INTEGRATOR))

    fig, axes = plt.subplots(2, 6, figsize=(16, 5.5), sharex=True)
    agreement = []
    for dof, name in enumerate(DOF_NAMES):
        for lm, label, style in ((rest, "linear, as is", "-"), (free, "linear, friction off", "--")):
            g = dof_response(lm, dof)
            axes[0, dof].loglog(FREQUENCIES, np.abs(g), style, label=label)
            axes[1, dof].semilogx(FREQUENCIES, np.degrees(np.unwrap(np.angle(g))), style)
        if name not in dofs:
            continue
        pattern = dof_input(rest, dof)[[rest.inputs.index(f"u[{i}]") for i in range(1, 7)]]
        lin = dof_response(rest, dof, NONLINEAR_FREQUENCIES)
        lin_phase = np.degrees(np.unwrap(np.angle(dof_response(rest, dof, [FREQUENCIES[0], *NONLINEAR_FREQUENCIES]))))[1:]
        for amplitude, marker in zip(AMPLITUDES, ("o", "x")):
            g = np.array([lp.nonlinear_response(pattern, dof, f, amplitude) for f in NONLINEAR_FREQUENCIES])
            phase = lin_phase + (np.degrees(np.angle(g)) - lin_phase + 180.0) % 360.0 - 180.0
            axes[0, dof].loglog(NONLINEAR_FREQUENCIES, np.abs(g), marker, color="k",
                                label=f"nonlinear, {amplitude * 1e3:g} mV")
            axes[1, dof].semilogx(NONLINEAR_FREQUENCIES, phase, marker, color="k")
            agreement.append((name, amplitude, np.abs(g) / np.abs(lin), phase - lin_phase))
        axes[0, dof].set_title(name)
        for ax in axes[:, dof]:
            log_axis(ax)
        axes[1, dof].set_xlabel("Hz")
    axes[0, 0].set_ylabel("|pose / u| [m/V, rad/V]")
    axes[1, 0].set_ylabel("phase [deg]")
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    bode = out / "linear_bode.png"
    fig.savefig(bode, dpi=80)
    plt.close(fig)

    small = [a for a in agreement if a[1] == AMPLITUDES[0]]
    large = [a for a in agreement if a[1] == AMPLITUDES[1]]
    gain_small = max((float(np.max(np.abs(20 * np.log10(a[2])))) for a in small), default=float("nan"))
    phase_small = max((float(np.max(np.abs(a[3]))) for a in small), default=float("nan"))
    gain_large = max((float(np.max(20 * np.log10(a[2]))) for a in large), default=float("nan"))
    method = "the FMU's directional derivatives" if rest.exact else \
        "finite differences (the FMU declares no directional derivatives: a Richardson-extrapolated central difference, the fallback)"
    return "\n".join([
        "## The linearized plant", "",
        f"`stewart-cosim linearize` at rest at `pose_start` (home) with the pressures that hold it, valves centred; "
        f"Jacobians from {method}; {rest.A.shape[0]} states, {rest.B.shape[1]} inputs, {rest.C.shape[0]} outputs "
        "(`linear/plant_rest.npz|.mat`, and `linear/plant_rest_frictionless.*`). The oil-column modes (the "
        "eigenvalues whose eigenvector moves the platform, named by the DOF that carries most of its motion):", "",
        *_modes_rows({"as is": rest, "friction off": free}), "",
        f"Friction off, heave rings at {free_heave['frequency_hz']:.2f} Hz (ζ = {free_heave['damping']:.4f}, the "
        f"cross-piston leakage's); the closed-valve prediction √(K/M) with K = K_h Σ n_z² = {heave['K']:.4e} N/m "
        f"(K_h = {heave['K_h']:.4e} N/m) and M = {heave['M']:.2f} kg (the platform and the legs' moving share) is "
        f"{heave['frequency_hz']:.2f} Hz. As the plant is, the smoothed Coulomb sign linearized at zero velocity is a "
        "damper of ≈ F_s / v_eps = 2.5e5 N·s/m per leg: every oil column is overdamped into two real poles, "
        "a slow one near 5 Hz and a fast one. Besides: six spool pairs at 80 Hz, ζ = 0.7; six slow real "
        f"modes of the cross-piston leakage; and {integrators} zero eigenvalues (friction off), the closed "
        "valves' integrators (each leg's oil is conserved with the valve centred) and the quaternion's norm.", "",
        f"Beside the linear model, the nonlinear plant (Co-Simulation, open loop from rest, the same valve pattern "
        f"as a sinusoid at {', '.join(f'{f:g}' for f in NONLINEAR_FREQUENCIES)} Hz, first harmonic over 4 periods "
        f"after 2): at {AMPLITUDES[0] * 1e3:g} mV the two agree within {gain_small:.2f} dB and {phase_small:.1f}° "
        f"over {'all six DOFs' if len(small) == 6 else ', '.join(a[0] for a in small)}; at {AMPLITUDES[1] * 1e3:g} mV the legs move faster than the friction's v_eps, its "
        f"Coulomb sign saturates instead of damping, and the nonlinear gain rises up to {gain_large:.1f} dB above "
        "the linear one, towards the frictionless curve.", "",
        figure(bode, "Open-loop Bode per DOF: pose of that DOF over the valve pattern that drives it alone (legs' "
                     "commands in proportion to their length rates, largest 1 V); solid: the linear plant as it is, "
                     "dashed: friction off; markers: the nonlinear plant at two amplitudes. The low-frequency slope is "
                     "the valves' integrator."), ""])

"""The Trajectory FMU alone through fmpy's simulate_fmu: the reference of the paper's tests."""

import csv
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

from ..system.paths import FMU_DIR  # noqa: E402

# MODEL.md section 6: the paper's single-DOF tests (amplitude in m or rad, Hz).
PAPER_TESTS = {
    "surge": (1, 0.010, 2.5),
    "sway": (2, 0.010, 1.0),
    "heave": (3, 0.010, 3.0),
    "roll": (4, math.radians(5.0), 1.5),
    "pitch": (5, math.radians(2.0), 1.0),
    "yaw": (6, math.radians(5.0), 2.0),
}


def trajectory_demo(out: pathlib.Path, stop_time: float = 4.0) -> str:
    start_values = {}
    for index, amplitude, frequency in PAPER_TESTS.values():
        start_values[f"amplitude[{index}]"] = amplitude
        start_values[f"frequency[{index}]"] = frequency
    result = simulate_fmu(
        str(FMU_DIR / "Trajectory.fmu"),
        stop_time=stop_time,
        output_interval=1e-3,
        start_values=start_values,
    )
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "trajectory.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(result.dtype.names)
        writer.writerows(result.tolist())

    fig, axes = plt.subplots(6, 1, figsize=(8, 10), sharex=True)
    for ax, (name, (index, amplitude, frequency)) in zip(axes, PAPER_TESTS.items()):
        scale, unit = (1e3, "mm") if index <= 3 else (180 / math.pi, "deg")
        ax.plot(result["time"], scale * result[f"pose_ref[{index}]"])
        ax.set_ylabel(f"{name} [{unit}]")
        ax.grid(True)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Trajectory FMU: the paper's reference sinusoids (with 0.5 s fade-in)")
    fig.tight_layout()
    fig.savefig(out / "trajectory.png", dpi=100)
    plt.close(fig)

    rows = []
    for name, (index, amplitude, frequency) in PAPER_TESTS.items():
        steady = result["time"] >= 0.5
        peak = max(abs(result[f"pose_ref[{index}]"][steady]))
        scale, unit = (1e3, "mm") if index <= 3 else (180 / math.pi, "deg")
        rows.append(f"| {name} | {amplitude * scale:.3g} {unit} | {frequency} Hz | {peak * scale:.4g} {unit} |")
    return (
        "## Trajectory demo\n\n"
        "The Trajectory FMU run by fmpy (`simulate_fmu`, 1 ms communication step) with the\n"
        "paper's six reference sinusoids (MODEL.md section 6).\n\n"
        "| DOF | amplitude | frequency | peak after fade-in |\n|---|---|---|---|\n"
        + "\n".join(rows)
        + "\n\n![The Trajectory FMU's six reference sinusoids](trajectory.png)\n\n"
        "*The Trajectory FMU's six reference sinusoids with their fade-in, as fmpy recorded them.*\n\n"
        "Data: `trajectory.csv`.\n"
    )



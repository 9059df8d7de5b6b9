"""Writes the closed-loop plans the C harness (harness.c) runs: Trajectory -> controller
-> StewartPlatform for each controller on the heave and roll tests and a heave into the
end stops, 2 s at 1 ms.

    python3 plan.py FMU_DIR OUT_DIR

FMU_DIR holds the extracted FMUs (FMU_DIR/<id>/modelDescription.xml); value references
and GUIDs come from there, connections by equal names (the shared interface: an input is
fed by the output of the same name). Writes OUT_DIR/<controller>_<test>.plan and
OUT_DIR/guids.txt ("<id> <guid>" per line). Standard library only.
"""

import math
import pathlib
import sys
import xml.etree.ElementTree as ET

CONTROLLERS = ["AFLC", "PDFC", "TFL"]
# The paper's heave and roll tests (MODEL.md section 6): (DOF index 1..6, amplitude, Hz);
# and a heave beyond the stroke, which drives the legs into their end stops with the
# valves wide open: where the plant integrates with its Rosenbrock-W step (the stops
# warn, so there fmi2DoStep returns fmi2Warning).
TESTS = {"heave": (3, 0.010, 3.0), "roll": (4, math.radians(5.0), 1.5), "stops": (3, 0.6, 0.25)}
STEP, STOP, SAVE_AT = 1e-3, 2.0, 1.0
RAMP_TIME = 0.5


def variables(fmu_dir, model_id):
    root = ET.parse(fmu_dir / model_id / "modelDescription.xml").getroot()
    table = {v.get("name"): (int(v.get("valueReference")), v.get("causality")) for v in root.iter("ScalarVariable")}
    return root.get("guid"), table


def plan(fmu_dir, controller, test):
    ids = ["Trajectory", controller, "StewartPlatform"]
    described = [variables(fmu_dir, i) for i in ids]
    lines = [f"time {STEP!r} {STOP!r} {SAVE_AT!r}"]
    lines += [f"fmu {i} {guid}" for i, (guid, _) in zip(ids, described)]
    trajectory = described[0][1]
    dof, amplitude, frequency = TESTS[test]
    for name, value in [(f"amplitude[{dof}]", amplitude), (f"frequency[{dof}]", frequency), ("ramp_time", RAMP_TIME)]:
        lines.append(f"set 0 {trajectory[name][0]} {value!r}")
    # Gauss-Seidel order: the controller's inputs first, then what it feeds (the plant).
    for to in (1, 2):
        for name, (vr, causality) in described[to][1].items():
            if causality != "input":
                continue
            for src in range(3):
                if src != to and described[src][1].get(name, (0, ""))[1] == "output":
                    lines.append(f"link {src} {described[src][1][name][0]} {to} {vr}")
    for k, (_, table) in enumerate(described):
        lines += [f"record {k} {vr} {name}" for name, (vr, c) in table.items() if c == "output"]
    return "\n".join(lines) + "\n"


def main():
    fmu_dir, out_dir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    out_dir.mkdir(parents=True, exist_ok=True)
    for controller in CONTROLLERS:
        for test in TESTS:
            (out_dir / f"{controller}_{test}.plan").write_text(plan(fmu_dir, controller, test))
    guids = [f"{d.name} {variables(fmu_dir, d.name)[0]}" for d in sorted(fmu_dir.iterdir())]
    (out_dir / "guids.txt").write_text("\n".join(guids) + "\n")


if __name__ == "__main__":
    main()

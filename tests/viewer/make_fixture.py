"""Runs for the browser test of the 3D view, recorded with the packaged FMUs through the
master as the main job records them: three short closed-loop runs (PDFC and AFLC on the
heave test, to compare; AFLC yaw) and the slam run, then the page of all four.

    .venv/bin/python tests/viewer/make_fixture.py OUT_DIR   ->  OUT_DIR/runs/*.csv, OUT_DIR/view.html

Run from the repository's top folder (or with STEWART_ROOT set): the package finds the FMUs there.
"""

import pathlib
import sys

from stewart_cosim.experiments import protocol
from stewart_cosim.experiments.slam import slam
from stewart_cosim.system.ssp_writer import build_ssp
from stewart_cosim.view import write_page

out = pathlib.Path(sys.argv[1])
runs = out / "runs"
runs.mkdir(parents=True, exist_ok=True)
csvs = []
for controller, dof in (("PDFC", "heave"), ("AFLC", "heave"), ("AFLC", "yaw")):
    build_ssp(controller)
    run = protocol.single(controller, dof, duration=2.0)
    protocol.run_one(run, csv_dir=runs)
    csvs.append(runs / f"{run.name}.csv")
csvs.append(slam(runs / "plant_slam.csv"))
print(write_page(csvs, out / "view.html"))

"""The command line: --help, and a short run that writes the report."""

import pathlib
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from stewart_cosim import ssp  # noqa: E402
from stewart_cosim.__main__ import main  # noqa: E402

import fmu_harness as h  # noqa: E402

FMU_DIR = ssp.FMU_DIR


def test_help_lists_the_options():
    out = subprocess.run([sys.executable, "-m", "stewart_cosim", "--help"], cwd=REPO, capture_output=True,
                         text=True, env={"PYTHONPATH": str(REPO / "python"), "PATH": "/usr/bin:/bin"})
    assert out.returncode == 0, out.stderr
    for opt in ("--controller", "--dof", "--duration", "--out", "--no-sweep", "--processes", "--scheduler",
                "--study-plants"):
        assert opt in out.stdout
    for sub, opts in (("study", ("--plants", "--rerun", "--scheduler", "--fresh")),
                      ("tune", ("--train", "--holdout", "--evaluations", "--scheduler"))):
        out = subprocess.run([sys.executable, "-m", "stewart_cosim", sub, "--help"], cwd=REPO, capture_output=True,
                             text=True, env={"PYTHONPATH": str(REPO / "python"), "PATH": "/usr/bin:/bin"})
        assert out.returncode == 0, out.stderr
        for opt in opts:
            assert opt in out.stdout, (sub, opt)


def test_a_short_run_writes_the_report(tmp_path):
    """One controller, heave only, two sweep points: every part of the report appears."""
    h.require_fmus("Trajectory", "StewartPlatform", "AFLC")
    rc = main(["--controller", "AFLC", "--dof", "heave", "--duration", "2", "--frequencies", "1,3",
               "--out", str(tmp_path), "--processes", "1", "--no-progress", "--study-plants", "1"])
    assert rc == 0
    text = (tmp_path / "report.md").read_text()
    assert (tmp_path / "trajectory.png").is_file()
    assert "| AFLC | heave |" in text
    assert (tmp_path / "fig4_single.png").is_file() and (tmp_path / "bode.png").is_file()
    assert (tmp_path / "runs" / "AFLC_heave.csv").is_file() and (tmp_path / "protocol.csv").is_file()
    assert "AFLC_heave.csv" in (tmp_path / "view.html").read_text() and "## 3D view" in text
    assert "## Uncertainty study" in text and "| AFLC_TD | heave | 1/1 |" in text
    assert (tmp_path / "study" / "study_single.png").is_file()
    # the study's worst case of each controller variant is recorded and in the 3D view
    worst = sorted((tmp_path / "study" / "worst").glob("*_worst-*.csv"))
    assert sorted(p.name.split("_worst-")[0] for p in worst) == ["AFLC", "AFLC-TD"]
    assert all(p.name in (tmp_path / "view.html").read_text() for p in worst)

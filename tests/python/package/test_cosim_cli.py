"""The command line: --help, and a short run that writes the report."""

import pathlib
import subprocess
import sys

import fmu_harness as h
from stewart_cosim.system import controllers, ssp_writer
from stewart_cosim.cli import run as main
from stewart_cosim.system.paths import ROOT as REPO  # the repository (conftest.py: pytest's rootdir)

FMU_DIR = ssp_writer.FMU_DIR
# The console script that scripts/setup.sh installs with the package (pyproject.toml).
STEWART_COSIM = pathlib.Path(sys.executable).parent / "stewart-cosim"
BARE_ENV = {"PATH": "/usr/bin:/bin"}  # nothing of ours: the installed package is found by itself


def test_help_lists_the_options():
    out = subprocess.run([str(STEWART_COSIM), "--help"], cwd=REPO, capture_output=True, text=True, env=BARE_ENV)
    assert out.returncode == 0, out.stderr
    for opt in ("--controller", "--dof", "--duration", "--out", "--no-sweep", "--processes", "--scheduler",
                "--study-plants"):
        assert opt in out.stdout
    for sub, opts in (("study", ("--plants", "--rerun", "--scheduler", "--fresh")),
                      ("tune", ("--train", "--holdout", "--evaluations", "--scheduler"))):
        out = subprocess.run([sys.executable, "-m", "stewart_cosim", sub, "--help"], cwd=REPO, capture_output=True,
                             text=True, env=BARE_ENV)
        assert out.returncode == 0, out.stderr
        for opt in opts:
            assert opt in out.stdout, (sub, opt)


def test_the_repository_is_the_working_directory_or_STEWART_ROOT(tmp_path):
    """From another folder the command finds the repository through STEWART_ROOT; without
    it, it says in one line what it looked for and how to point at it."""
    out = subprocess.run([str(STEWART_COSIM), "--help"], cwd=tmp_path, capture_output=True, text=True,
                         env={**BARE_ENV, "STEWART_ROOT": str(REPO)})
    assert out.returncode == 0, out.stderr
    assert f"controller to run: {', '.join(controllers.names())}" in " ".join(out.stdout.split())
    out = subprocess.run([str(STEWART_COSIM), "--help"], cwd=tmp_path, capture_output=True, text=True, env=BARE_ENV)
    assert out.returncode == 2
    assert out.stderr.strip() == (f"stewart-cosim: no modelDescription/*.xml in {tmp_path.resolve() / 'modelDescription'}: "
                                  "run from the repository's top folder, or set STEWART_ROOT to it")


def test_a_short_run_writes_the_report(tmp_path):
    """One controller, heave only, two sweep points: every part of the report appears."""
    h.require_fmus("Trajectory", "StewartPlatform", "AFLC")
    rc = main(["--controller", "AFLC", "--dof", "heave", "--duration", "2", "--frequencies", "1,3",
               "--out", str(tmp_path), "--processes", "1", "--no-progress", "--study-plants", "1"])
    assert rc == 0
    text = (tmp_path / "report.md").read_text()
    assert (tmp_path / "trajectory.png").is_file()
    assert "| AFLC | heave |" in text
    # the header says how the report was made; every figure has a caption; one total time
    assert "Command: `stewart-cosim --controller AFLC --dof heave" in text and "Commit: " in text
    assert "Date: " in text and "Machine: " in text
    figures = text.count("![")
    assert figures >= 4 and all(f"*Figure {n}. " in text for n in range(1, figures - 1))
    assert "so far" not in text and "TOTAL" not in text and "the whole command (with figures" in text
    assert (tmp_path / "fig4_single.png").is_file() and (tmp_path / "bode.png").is_file()
    assert (tmp_path / "runs" / "AFLC_heave.csv").is_file() and (tmp_path / "protocol.csv").is_file()
    assert "AFLC_heave.csv" in (tmp_path / "view.html").read_text() and "## 3D view" in text
    assert "## Uncertainty study" in text and "| AFLC_TD | heave | 1/1 |" in text
    assert (tmp_path / "study" / "study_single.png").is_file()
    # the study's worst case of each controller variant is recorded and in the 3D view
    worst = sorted((tmp_path / "study" / "worst").glob("*_worst-*.csv"))
    assert sorted(p.name.split("_worst-")[0] for p in worst) == ["AFLC", "AFLC_TD"]
    assert all(p.name in (tmp_path / "view.html").read_text() for p in worst)

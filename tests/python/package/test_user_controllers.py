"""A user's own controller FMU (user_controllers.py, interface_check.py, docs/CONTROLLERS.md).

The worked example, examples/controllers/JointPD.py, is built here by a third-party
exporter (pythonfmu, pinned in requirements.txt) and run through the option
``--controller-fmu``: the protocol and the report, a 2-plant study, a 3-evaluation
tuning and the view, against the equivalent built-in law (PDFC with its friction
compensation off). Copies with a wrong interface (built the same way, their
modelDescription.xml edited as a tool might write it) are refused with their reasons.
One test per row of the table of the issue that asked for the option:

| row | test |
|---|---|
| `--controller MyPD` with the FMU in target/fmu/: invalid choice | test_the_main_command_runs_a_user_fmu_from_where_it_is_and_writes_nothing_into_the_repository |
| its XML in modelDescription/: the registry's test fails, every default run includes it | test_a_user_controller_joins_one_run_never_the_project_registry |
| FMU file named other than its modelIdentifier: "Waiting", exit 0 | test_the_main_command_runs_a_user_fmu_from_where_it_is_and_writes_nothing_into_the_repository (MyCtrl.fmu) |
| gains only by rebuilding; --set beyond max accepted; unknown name: traceback | test_set_is_checked_against_the_declared_range_and_names, test_set_reaches_the_user_fmu_and_a_larger_gain_lags_less |
| `tune --variant MyPD`: invalid choice, spaces hard-coded | test_the_search_space_is_read_from_the_fmu_or_given_with_gain, test_a_three_evaluation_tuning_of_the_user_fmu |
| study after replacing the FMU keeps the old one | test_a_two_plant_study_reruns_when_the_fmu_is_rebuilt, test_an_ssp_is_packed_again_when_an_fmu_changed |
| workers without the XML: KeyError; scheduler outside the repository: RepositoryNotFound | test_a_task_carries_its_controller_and_needs_no_registry_or_checkout |
| `replace=` with a relative path looked up inside the SSP | test_replace_resolves_a_relative_path_against_the_working_directory |
| `u[1..5]` or `length` a parameter: silently left out | test_wrong_interfaces_are_refused_with_one_reason_each |
| `length` in mm accepted without a word | test_a_length_in_mm_is_converted_when_declared_and_refused_when_not |
| ME-only or malformed XML in modelDescription/: every command crashes | test_bad_files_in_model_description_are_skipped_with_a_warning_and_help_works |
| OMSimulator: undefined symbol _Py_NoneStruct | docs/CONTROLLERS.md (LD_PRELOAD of libpython); test_third_party_masters runs OMSimulator on the project's SSPs |
"""

from __future__ import annotations

import os
import pathlib
import re
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest

import fmu_harness

REPO = fmu_harness.REPO
EXAMPLE = REPO / "examples" / "controllers" / "JointPD.py"
PYTHONFMU = pathlib.Path(sys.executable).with_name("pythonfmu")
NEEDS = pytest.mark.needs_fmus("Trajectory", "StewartPlatform", "PDFC")


def build(folder: pathlib.Path, source: str | None = None, name: str = "JointPD") -> pathlib.Path:
    """pythonfmu build of the example (or of `source`, a variant of it) into `folder`."""
    folder.mkdir(parents=True, exist_ok=True)
    script = folder / f"{name}.py"
    script.write_text(source if source is not None else EXAMPLE.read_text())
    done = subprocess.run([str(PYTHONFMU), "build", "-f", str(script), "-d", str(folder)], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return folder / f"{name}.fmu"


def edit_description(fmu: pathlib.Path, out: pathlib.Path, edit) -> pathlib.Path:
    """A copy of `fmu` with its modelDescription.xml passed through `edit(text)`."""
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            data = src.read(info.filename)
            if info.filename == "modelDescription.xml":
                data = edit(data.decode()).encode()
            dst.writestr(info, data)
    return out


@pytest.fixture(scope="module")
def joint_pd(tmp_path_factory) -> pathlib.Path:
    return build(tmp_path_factory.mktemp("joint_pd"))


@pytest.fixture(autouse=True)
def _fresh_registry():
    from stewart_cosim.system import user_controllers

    user_controllers.unregister_all()
    yield
    user_controllers.unregister_all()


def run_cli(args, cwd=REPO, env=None):
    e = dict(os.environ)
    e["STEWART_ROOT"] = str(REPO)
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "stewart_cosim", *args], cwd=cwd, env=e, capture_output=True,
                          text=True, timeout=1200)


def repository_state():
    """What a user's run must not touch: the checked-in descriptions and target/'s FMUs and SSPs."""
    files = {}
    for folder in (REPO / "modelDescription", REPO / "target" / "fmu", REPO / "target" / "ssp"):
        for p in folder.rglob("*"):
            if p.is_file() and not p.name.startswith(".StewartLoop"):
                files[str(p.relative_to(REPO))] = p.stat().st_mtime_ns
    return files


# ----------------------------------------------------------------- the check


def test_the_example_has_the_controllers_interface_with_direct_feedthrough(joint_pd):
    from stewart_cosim.system import interface_check

    itf = interface_check.check(joint_pd)
    assert itf.ok, itf.report()
    assert itf.fmi_version == "2.0" and itf.model_identifier == "JointPD"
    assert itf.warnings == []  # pythonfmu declares no dependencies: u depends on every input
    assert itf.feedthrough
    assert set(itf.elements) >= {f"u[{k}]" for k in range(1, 7)} | {f"pB[{k}]" for k in range(1, 7)}


@pytest.mark.parametrize("case", ["five_u", "length_parameter", "no_cosimulation", "u_constant", "u_integer",
                                  "length_ref_missing", "seven_pA", "not_a_zip", "no_dependencies", "pa_in_bar",
                                  "windows_only"])
def test_wrong_interfaces_are_refused_with_one_reason_each(joint_pd, tmp_path, case):
    from stewart_cosim.system import interface_check
    from stewart_cosim.system import user_controllers

    def drop(name):  # renamed, so that the ModelStructure's indices stay right
        return lambda t: t.replace(f'name="{name}"', 'name="spare"')

    def seventh(t):
        m = re.search(r'(\s*<ScalarVariable name="pA\[6\]".*?</ScalarVariable>)', t, flags=re.S)
        extra = m.group(1).replace('name="pA[6]"', 'name="pA[7]"').replace('valueReference="', 'valueReference="9')
        return t.replace("</ModelVariables>", extra + "\n</ModelVariables>")

    def causality(name, new):
        return lambda t: re.sub(rf'(name="{re.escape(name)}"[^>]*?)causality="input" variability="continuous"',
                                rf'\1causality="{new}" variability="fixed"', t)

    edits = {
        "five_u": (drop("u[6]"), "`u` has 5 element(s)"),
        "length_parameter": (lambda t: causality("length[1]", "parameter")(causality("length[2]", "parameter")(t)),
                             "`length` is declared parameter: it must be an input"),
        "no_cosimulation": (lambda t: t.replace("<CoSimulation", "<ModelExchange"), "has no Co-Simulation interface"),
        "u_constant": (lambda t: re.sub(r'(name="u\[3\]"[^>]*?)variability="continuous"', r'\1variability="constant"',
                                        t), "`u` has variability constant"),
        "u_integer": (lambda t: re.sub(r'(name="u\[2\]".*?)<Real ', r'\1<Integer ', t, count=1, flags=re.S),
                      "`u` is Integer"),
        "length_ref_missing": (lambda t: t.replace('name="length_ref[', 'name="lref['), "missing length_ref[1..6]"),
        "seven_pA": (seventh, "extra pA[7]"),
        "no_dependencies": (lambda t: re.sub(r'(<Unknown index="(\d+)")', r'\1 dependencies=""', t), None),
        "pa_in_bar": (lambda t: re.sub(r'(name="pA\[\d\]".*?)unit="Pa"', r'\1unit="bar"', t, flags=re.S),
                      "`bar`, which declares no base unit"),
    }
    if case == "not_a_zip":
        bad = tmp_path / "bad.fmu"
        bad.write_text("not an FMU")
        expect = "not an FMU (not a zip file)"
    elif case == "windows_only":
        bad = tmp_path / "win.fmu"
        with zipfile.ZipFile(joint_pd) as src, zipfile.ZipFile(bad, "w") as dst:
            for info in src.infolist():
                if not info.filename.startswith("binaries/linux64"):
                    dst.writestr(info, src.read(info.filename))
        expect = "has no binary for this platform (linux64; it has: win64)"
    else:
        edit, expect = edits[case]
        bad = edit_description(joint_pd, tmp_path / f"{case}.fmu", edit)
    itf = interface_check.check(bad)
    if case == "no_dependencies":  # runs, with the warning: a one-step delay
        assert itf.ok and not itf.feedthrough
        assert any("one communication step" in w and "Jacobi" in w for w in itf.warnings), itf.warnings
        return
    assert not itf.ok
    assert any(expect in e for e in itf.errors), itf.errors
    # One reason per problem: the edit made one (a parameter is also of the wrong variability);
    # beside it, fmpy's own validation of the file where the edit broke the standard too.
    ours = [e for e in itf.errors if not e.startswith("fmpy, which loads it")]
    assert len(ours) == (2 if case == "length_parameter" else 1), itf.errors
    with pytest.raises(user_controllers.ControllerError, match=re.escape(expect)):
        user_controllers.load(bad)
    if case not in ("five_u", "length_parameter", "not_a_zip"):
        return
    # Before any run, from the command line: the reason, no traceback.
    done = run_cli(["--controller-fmu", str(bad), "--no-sweep", "--study-plants", "0"])
    assert done.returncode != 0
    assert expect in done.stderr and "Traceback" not in done.stderr


def test_bad_files_in_model_description_are_skipped_with_a_warning_and_help_works(tmp_path, capsys):
    from stewart_cosim.system import controllers

    for name in ("Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"):
        shutil.copy(REPO / "modelDescription" / f"{name}.xml", tmp_path)
    text = (REPO / "modelDescription" / "PDFC.xml").read_text()
    (tmp_path / "MEOnly.xml").write_text(text.replace('<CoSimulation modelIdentifier="PDFC"',
                                                      '<ModelExchange modelIdentifier="MEOnly"'))
    (tmp_path / "Broken.xml").write_text(text[: len(text) // 2])  # a truncated file
    assert controllers.names(tmp_path) == ("PDFC", "AFLC", "TFL")
    err = capsys.readouterr().err
    assert "MEOnly.xml" in err and "has no Co-Simulation interface" in err
    assert "Broken.xml" in err and "cannot be read" in err
    # Every command's --help, with that folder as the repository's.
    root = tmp_path / "root"
    shutil.copytree(tmp_path, root / "modelDescription", ignore=shutil.ignore_patterns("root"))
    for args in (["--help"], ["study", "--help"], ["tune", "--help"], ["view", "--help"]):
        done = run_cli(args, env={"STEWART_ROOT": str(root)})
        assert done.returncode == 0, done.stderr
        assert "Traceback" not in done.stderr and "--controller-fmu" in done.stdout


# ---------------------------------------------------------- registry, options


def test_a_user_controller_joins_one_run_never_the_project_registry(joint_pd, tmp_path):
    from stewart_cosim.study import uncertainty
    from stewart_cosim.system import controllers
    from stewart_cosim.system import user_controllers

    user_controllers.register(user_controllers.load(joint_pd))
    assert controllers.names() == ("PDFC", "AFLC", "TFL")  # the project's, pinned
    assert list(uncertainty.VARIANTS) == ["PDFC", "AFLC", "AFLC_TD", "TFL"]
    assert user_controllers.run_names() == ("PDFC", "AFLC", "TFL", "JointPD")
    assert list(uncertainty.variants())[-1] == "JointPD"
    # A name of the project's is not taken over.
    with pytest.raises(user_controllers.ControllerError, match="one of the project's controllers"):
        user_controllers.register(user_controllers.load(joint_pd, "PDFC"))
    # A team's folder: its good FMUs, the others skipped with the reasons.
    team = tmp_path / "team"
    team.mkdir()
    shutil.copy(joint_pd, team / "Mine.fmu")
    (team / "junk.fmu").write_text("no")
    user_controllers.unregister_all()
    import argparse

    p = argparse.ArgumentParser()
    user_controllers.add_options(p)
    args = p.parse_args([])
    os.environ[user_controllers.ENV_FOLDER] = str(team)
    try:
        assert user_controllers.apply_options(args) == ["JointPD"]
    finally:
        del os.environ[user_controllers.ENV_FOLDER]
    args = p.parse_args(["--controller-fmu", str(joint_pd), "--name", "Other"])
    user_controllers.unregister_all()
    assert user_controllers.apply_options(args) == ["Other"]


def test_set_is_checked_against_the_declared_range_and_names(joint_pd):
    done = run_cli(["study", "--controller-fmu", str(joint_pd), "--rerun", "1001", "--variant", "JointPD", "--test",
                    "heave", "--set", "K_p=9999"])
    assert done.returncode != 0 and "K_p = 9999 1/s is above its declared max 80 1/s" in done.stderr
    assert "Traceback" not in done.stderr
    done = run_cli(["study", "--rerun", "1001", "--variant", "PDFC", "--test", "heave", "--set", "K_q=1"])
    assert done.returncode != 0 and "has no parameter 'K_q'" in done.stderr and "K_p" in done.stderr
    assert "Traceback" not in done.stderr
    done = run_cli(["--controller-fmu", str(joint_pd), "--set", "A1=0.004", "--set", "K_d=-1"])
    assert done.returncode != 0
    assert "A1 is parameter/fixed" not in done.stderr  # a fixed parameter can be set before the run
    assert "K_d = -1 1 is below its declared min 0 1" in done.stderr


# --------------------------------------------------------------------- runs


def _heave(name, params=None, duration=2.0):
    from stewart_cosim.experiments import protocol

    run = protocol.single(name, "heave", duration=duration)
    if params:
        run.parameters = {"controller": params}
    return protocol.run_one(run)


@NEEDS
def test_the_user_pd_moves_the_platform_as_the_builtin_pd_without_friction_compensation(joint_pd):
    """JointPD (pythonfmu, Python) and PDFC (Rust) with F_c = F_s = b = 0: the same law,
    u = (A1/k_q) K_p (l_d - l), so the same motion to rounding."""
    from stewart_cosim.system import ssp_writer
    from stewart_cosim.system import user_controllers

    user_controllers.register(user_controllers.load(joint_pd))
    ssp_writer.build_ssp("PDFC")
    mine = _heave("JointPD")
    pdfc = _heave("PDFC", {"F_c": 0.0, "F_s": 0.0, "b": 0.0})
    assert np.abs(mine["pose"][:, 2]).max() > 5e-3  # it moved (10 mm heave)
    assert np.abs(mine["pose"] - pdfc["pose"]).max() < 1e-9
    assert np.abs(mine["u"] - pdfc["u"]).max() < 1e-6
    # and not the same as PDFC with its friction compensation on
    assert np.abs(mine["u"] - _heave("PDFC")["u"]).max() > 1e-3


@NEEDS
def test_set_reaches_the_user_fmu_and_a_larger_gain_lags_less(joint_pd):
    from stewart_cosim.system import user_controllers

    user_controllers.register(user_controllers.load(joint_pd))
    lag = {k: _heave("JointPD", {"K_p": k})["rows"][0]["lag_deg"] for k in (10.0, 40.0)}
    assert lag[40.0] < lag[10.0] - 5.0, lag


@pytest.mark.needs_fmus("Trajectory", "StewartPlatform", "PDFC")
def test_an_fmi3_controller_runs_as_its_fmi2_twin():
    """The project's FMI 3.0 PDFC given as a user's FMU (arrays u, length, …) moves the
    platform as the FMI 2.0 PDFC does."""
    from stewart_cosim.system import ssp_writer
    from stewart_cosim.system import user_controllers

    fmu3 = REPO / "target" / "fmu3" / "PDFC.fmu"
    if not fmu3.is_file():
        pytest.fail(f"{fmu3} missing: run bash scripts/setup.sh")
    ctrl = user_controllers.register(user_controllers.load(fmu3, "PDFC3"))
    assert ctrl.interface.fmi_version.startswith("3.")
    ssp_writer.build_ssp("PDFC")
    a, b = _heave("PDFC3"), _heave("PDFC")
    assert np.abs(a["pose"][:, 2]).max() > 5e-3
    assert np.abs(a["pose"] - b["pose"]).max() < 1e-12


@NEEDS
def test_the_main_command_runs_a_user_fmu_from_where_it_is_and_writes_nothing_into_the_repository(joint_pd, tmp_path):
    """Named MyCtrl.fmu (modelIdentifier JointPD): run under its modelIdentifier beside
    PDFC, in the report's tables and figures; nothing written into the repository."""
    mine = tmp_path / "MyCtrl.fmu"
    shutil.copy(joint_pd, mine)
    before = repository_state()
    out = tmp_path / "out"
    done = run_cli(["--controller-fmu", str(mine), "--controller", "JointPD", "--controller", "PDFC", "--dof",
                    "heave", "--duration", "2", "--no-sweep", "--study-plants", "0", "--processes",
                    "1", "--no-progress", "--out", str(out)])
    assert done.returncode == 0, done.stderr[-3000:]
    report = (out / "report.md").read_text()
    assert "Waiting" not in report
    rows = [ln for ln in report.splitlines() if ln.startswith("| JointPD | heave |")]
    assert rows, report[:3000]
    assert (out / "runs" / "JointPD_heave.csv").is_file() and (out / "fig4_single.png").is_file()
    assert repository_state() == before
    # Without the option: a clear error, naming it.
    done = run_cli(["--controller", "JointPD"])
    assert done.returncode != 0 and "--controller-fmu" in done.stderr


@NEEDS
def test_the_view_runs_and_shows_a_user_fmu(joint_pd, tmp_path):
    page = tmp_path / "view.html"
    if not (REPO / "target" / "viewer" / "viewer.js").is_file():
        pytest.fail("target/viewer/viewer.js missing: run bash scripts/setup.sh")
    done = run_cli(["view", "--controller-fmu", str(joint_pd), "--test", "heave", "--out", str(page)])
    assert done.returncode == 0, done.stderr[-2000:]
    assert page.stat().st_size > 100_000 and (tmp_path / "runs" / "JointPD_heave.csv").is_file()


# ------------------------------------------------------------ SSPs, the store


@NEEDS
def test_an_ssp_is_packed_again_when_an_fmu_changed(tmp_path):
    from stewart_cosim.system import ssp_writer

    fmus = tmp_path / "fmu"
    fmus.mkdir()
    for n in ("Trajectory", "StewartPlatform", "PDFC", "AFLC"):
        shutil.copy2(REPO / "target" / "fmu" / f"{n}.fmu", fmus / f"{n}.fmu")
    first = ssp_writer.build_ssp("PDFC", out_dir=tmp_path, fmu_dir=fmus)
    stamp = first.stat().st_mtime_ns
    assert ssp_writer.build_ssp("PDFC", out_dir=tmp_path, fmu_dir=fmus).stat().st_mtime_ns == stamp  # unchanged: kept
    # Another FMU under the same name, with the old file's mtime (cp -p): noticed by content.
    old = (fmus / "PDFC.fmu").stat()
    shutil.copy(fmus / "AFLC.fmu", fmus / "PDFC.fmu")
    os.utime(fmus / "PDFC.fmu", ns=(old.st_atime_ns, old.st_mtime_ns))
    again = ssp_writer.build_ssp("PDFC", out_dir=tmp_path, fmu_dir=fmus)
    with zipfile.ZipFile(again) as z:
        assert z.read("resources/PDFC.fmu") == (fmus / "AFLC.fmu").read_bytes()


def test_replace_resolves_a_relative_path_against_the_working_directory(joint_pd, tmp_path, monkeypatch):
    from stewart_cosim.cosim import ssp
    from stewart_cosim.system import ssp_writer

    if not (REPO / "target" / "ssp" / "stewart_PDFC.ssp").is_file():
        ssp_writer.build_ssp("PDFC")
    here = tmp_path / "work"
    here.mkdir()
    shutil.copy(joint_pd, here / "x.fmu")
    monkeypatch.chdir(here)
    system = ssp.load_system(REPO / "target" / "ssp" / "stewart_PDFC.ssp", replace={"controller": "x.fmu"})
    assert system.components["controller"].fmu == here / "x.fmu"
    assert system.components["controller"].model.coSimulation.modelIdentifier == "JointPD"


@NEEDS
def test_a_task_carries_its_controller_and_needs_no_registry_or_checkout(joint_pd, tmp_path):
    """A worker or scheduler started outside a checkout imports the package and runs a
    user's case from the task alone: the SSP's bytes and (FMU name, parameters)."""
    import hashlib

    from stewart_cosim.experiments import protocol
    from stewart_cosim.study import uncertainty
    from stewart_cosim.system import user_controllers

    user_controllers.register(user_controllers.load(joint_pd))
    data = protocol.ssp_file("JointPD").read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    base = uncertainty.nominal()
    code = (
        "import pickle, sys\n"
        "from stewart_cosim.study import uncertainty; from stewart_cosim.system import controllers, user_controllers\n"
        "assert controllers.names(strict=False) == () and user_controllers.registered() == {}\n"
        "args = pickle.loads(sys.stdin.buffer.read())\n"
        "rows = uncertainty.run_case(*args)\n"
        "print(rows[0]['variant'], rows[0]['steady'], round(rows[0]['lag_deg'], 6), rows[0]['key'])\n")
    import pickle

    args = (-1, "JointPD", "heave", {"K_p": 30.0}, 2.0, base, data, digest, ("JointPD", {}), "k123")
    done = subprocess.run([sys.executable, "-c", code], input=pickle.dumps(args), cwd=tmp_path, capture_output=True,
                          env={k: v for k, v in os.environ.items() if k != "STEWART_ROOT"}, timeout=600)
    assert done.returncode == 0, done.stderr.decode()[-2000:]
    variant, steady, lag, key = done.stdout.decode().split()
    assert (variant, steady, key) == ("JointPD", "True", "k123")
    here = uncertainty.run_case(*args)
    assert float(lag) == pytest.approx(round(here[0]["lag_deg"], 6), abs=1e-6)


@NEEDS
def test_a_two_plant_study_reruns_when_the_fmu_is_rebuilt(tmp_path):
    """The store is keyed by the FMU's SHA-256: the same FMU resumes, a rebuilt one
    (another default K_p) runs again, with other results."""
    folder = tmp_path / "ctrl"
    fmu = build(folder)
    out = tmp_path / "study"
    common = ["study", "--controller-fmu", str(fmu), "--plants", "2", "--test", "heave", "--duration", "2",
              "--workers", "2", "--no-progress", "--out", str(out)]
    done = run_cli(common)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "(3 runs, 0 already stored)" in done.stdout
    assert "JointPD" in (out / "study.md").read_text()
    done = run_cli(common)
    assert "(0 runs, 3 already stored)" in done.stdout
    import pyarrow.parquet as pq

    lag_20 = sorted(r["lag_deg"] for r in pq.read_table(out / "study.parquet").to_pylist())
    build(folder, EXAMPLE.read_text().replace("self.K_p = 20.0", "self.K_p = 40.0"))
    done = run_cli(common)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "(3 runs, 0 already stored)" in done.stdout
    lag_40 = sorted(r["lag_deg"] for r in pq.read_table(out / "study.parquet").to_pylist())
    assert len(lag_40) == 3 and all(b < a - 5.0 for a, b in zip(lag_20, lag_40)), (lag_20, lag_40)


# ------------------------------------------------------------------- tuning


def test_the_search_space_is_read_from_the_fmu_or_given_with_gain(joint_pd):
    from stewart_cosim.study import tuning
    from stewart_cosim.system import user_controllers

    ctrl = user_controllers.register(user_controllers.load(joint_pd))
    space = tuning.fmu_space(ctrl.interface)
    assert [(g.name, g.low, g.high, g.default, g.log) for g in space] == [("K_p", 5.0, 80.0, 20.0, True),
                                                                          ("K_d", 0.0, 0.2, 0.0, False)]
    assert tuning.space_for("JointPD") == space
    [g] = tuning.space_for("JointPD", ["K_p=10:60:log"])
    assert (g.low, g.high, g.default, g.log) == (10.0, 60.0, 20.0, True)
    for bad, why in (("K_p=1:60", "leaves the declared range"), ("K_q=1:2", "no parameter 'K_q'"),
                     ("K_p=60:10", "finite LO < HI"), ("K_d=0:0.1:log", "log scale needs LO > 0")):
        with pytest.raises(tuning.SpaceError, match=re.escape(why)):
            tuning.space_for("JointPD", [bad])
    # The project's own controllers keep their searched ranges.
    assert [g.name for g in tuning.space_for("AFLC")] == ["K_p1", "h_filter", "K_pf", "damping_filter"]
    done = run_cli(["tune", "--controller-fmu", str(joint_pd), "--gain", "K_q=1:2"])
    assert done.returncode != 0 and "no parameter 'K_q'" in done.stderr and "Traceback" not in done.stderr


@NEEDS
def test_a_three_evaluation_tuning_of_the_user_fmu(joint_pd):
    from stewart_cosim.study import cluster
    from stewart_cosim.study import tuning
    from stewart_cosim.system import user_controllers

    user_controllers.register(user_controllers.load(joint_pd))
    tuning.space_for("JointPD", ["K_p=10:60:log"])
    with cluster.connect(None, 2) as client:
        r = tuning.tune(client, "JointPD", n_train=1, max_evaluations=3, tests=("heave",), progress=False,
                   log=lambda s: None, peak_frequencies=(), duration=2.0)
    assert r["evaluations"] == 3 and r["default"] == {"K_p": 20.0}
    assert r["best_score"]["J"] <= r["default_score"]["J"]
    # The heave lag falls with the gain: the search moved K_p up from 20.
    assert r["best"]["K_p"] > 20.0


# ------------------------------------------------------------------- units


@NEEDS
def test_a_length_in_mm_is_converted_when_declared_and_refused_when_not(joint_pd, tmp_path):
    from stewart_cosim.system import interface_check
    from stewart_cosim.system import user_controllers

    source = EXAMPLE.read_text().replace('LENGTH_UNIT = ("m", 1.0)', 'LENGTH_UNIT = ("mm", 0.001)')
    source = source.replace("class JointPD(", "class JointPDmm(")
    declared = build(tmp_path / "mm", source, "JointPDmm")  # declares mm = 0.001 m
    itf = interface_check.check(declared)
    assert itf.ok, itf.errors
    assert any("converts" in w for w in itf.warnings)
    assert itf.conversions["length[1]"] == (0.001, 0.0)
    # Without the definition (pythonfmu writes none of its own) "mm" cannot be converted.
    raw = edit_description(declared, tmp_path / "raw.fmu", lambda t: re.sub(
        r'\s*<Unit name="mm">.*?</Unit>', "", t, flags=re.S))
    itf = interface_check.check(raw)
    assert not itf.ok and any("`mm`, which declares no base unit" in e for e in itf.errors), itf.errors
    user_controllers.register(user_controllers.load(declared, "MM"))
    user_controllers.register(user_controllers.load(joint_pd))
    a, b = _heave("MM"), _heave("JointPD")
    assert np.abs(a["pose"] - b["pose"]).max() < 1e-9  # converted on the connection: the same motion


# ------------------------------------------------------- a C-only master


@NEEDS
def test_omsimulator_runs_the_python_controller_with_libpython_preloaded(joint_pd, tmp_path):
    """pythonfmu's binary calls into the host's Python: OMSimulator (C++) needs
    libpython preloaded (docs/CONTROLLERS.md); then it equals the project's master."""
    import csv
    import sysconfig

    from stewart_cosim.experiments import protocol
    from stewart_cosim.cosim import ssp
    from stewart_cosim.system import user_controllers
    from stewart_cosim.cosim.master import Master

    oms = REPO.parent / "shared" / "tools" / "omsimulator" / "bin" / "OMSimulator"
    if not oms.is_file():
        pytest.skip(f"{oms} is absent: this check runs where ../shared/tools is beside the repository")
    libpython = pathlib.Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("INSTSONAME")
    if not libpython.is_file():
        libpython = pathlib.Path("/usr/lib/x86_64-linux-gnu") / sysconfig.get_config_var("INSTSONAME")
    user_controllers.register(user_controllers.load(joint_pd))
    path = protocol.ssp_file("JointPD")
    env = dict(os.environ, LD_PRELOAD=str(libpython))
    done = subprocess.run([str(oms), "--stopTime=1", "--stepSize=0.001", "--resultFile=result.csv", str(path)],
                          capture_output=True, text=True, cwd=tmp_path, env=env, timeout=600)
    assert done.returncode == 0, (done.stdout + done.stderr)[-3000:]
    with open(tmp_path / "result.csv") as f:
        rows = csv.reader(f)
        head = [h.strip().strip('"') for h in next(rows)]
        data = np.array([[float(x) for x in row] for row in rows])
    col = next(i for i, h in enumerate(head) if h.endswith("platform.pose[3]"))
    times, last = np.unique(data[::-1, 0], return_index=True)
    heave = data[::-1, col][last]
    ref = Master(ssp.load_system(path), 1e-3, record={"platform": ["pose[3]"]}).run(1.0)["platform.pose[3]"]
    k = np.rint(times / 1e-3).astype(int)
    assert np.ptp(ref) > 5e-3
    assert np.abs(heave - ref[k]).max() < 1e-8

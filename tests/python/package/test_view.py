"""The 3D view's data (python/stewart_cosim/view.py): geometry from the plant's own
parameters, the slam run, the flags, the encoding, the command line and its errors.
The page itself is tested in headless chromium: tests/viewer/."""

import base64
import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest

from stewart_cosim.system.paths import ROOT as REPO  # the repository (conftest.py: pytest's rootdir)

from stewart_cosim import view  # noqa: E402
from stewart_cosim.experiments.slam import SLAM_COMMAND, slam  # noqa: E402

PLANT = view.PLANT_FMU


def _need_plant():
    if not PLANT.is_file():
        pytest.fail(f"{PLANT} is missing: run `bash scripts/setup.sh`", pytrace=False)


@pytest.fixture(scope="module")
def params():
    _need_plant()
    return view.plant_parameters()


@pytest.fixture(scope="module")
def slam_csv(tmp_path_factory):
    _need_plant()
    return slam(tmp_path_factory.mktemp("slam") / "plant_slam.csv")


def _decode(channel) -> np.ndarray:
    q = np.frombuffer(base64.b64decode(channel["q"]), dtype="<i2")
    return channel["offset"] + channel["scale"] * q


def _bits(b64) -> np.ndarray:
    raw = np.frombuffer(base64.b64decode(b64), dtype=np.uint8)
    return ((raw[:, None] >> np.arange(6)) & 1).astype(bool)


def test_parameters_are_the_plant_fmus_start_values(params):
    xml = (REPO / "modelDescription" / "StewartPlatform.xml").read_text()
    for name in view.GEOMETRY_PARAMETERS:
        m = re.search(rf'name="{re.escape(name)}"[^>]*>\s*<Real[^>]*start="([^"]+)"', xml)
        assert m, name
        assert params[name] == pytest.approx(float(m.group(1)), rel=1e-12), name


def test_joints_give_every_leg_l0_at_home_and_the_model_md_lean(params):
    a, b, H = view.joints(params)
    assert np.allclose(view.leg_lengths(np.zeros(6), a, b), params["l0"], atol=1e-12)
    # MODEL.md section 1: with the defaults H ≈ 1.620 m and the legs lean ≈ 27.7° from vertical.
    assert H == pytest.approx(1.620, abs=5e-4)
    lean = math.degrees(math.acos((params["z_a"] + H) / params["l0"]))
    assert lean == pytest.approx(27.7, abs=0.05)
    # The joints lie on the circles of radius R_u and R_d.
    assert np.allclose(np.hypot(a[:, 0], a[:, 1]), params["R_u"]) and np.allclose(np.hypot(b[:, 0], b[:, 1]), params["R_d"])


def test_the_drawing_matches_the_plants_own_kinematics(params, slam_csv):
    """The page draws legs from c + R a_i to b_i: over the slam run (tilts of tens of
    degrees) that must be the plant's recorded leg length to within its numerics."""
    a, b, _ = view.joints(params)
    t, cols = view.read_csv(slam_csv)
    pose = np.column_stack([cols[f"platform.pose[{i}]"] for i in range(1, 7)])
    length = np.column_stack([cols[f"platform.length[{i}]"] for i in range(1, 7)])
    assert np.ptp(pose[:, 4]) > 0.3  # the run does tilt the platform
    assert np.abs(view.leg_lengths(pose, a, b) - length).max() < 1e-6


def test_the_slam_run_drives_the_commanded_legs_into_their_stops(params, slam_csv):
    """Valves held fully open extend (u > 0) or retract (u < 0) their pistons into the
    end stops within the run; legs with a closed valve stay off their stops."""
    run = view.encode_run(slam_csv, params)
    commanded = [i + 1 for i, c in enumerate(SLAM_COMMAND) if c != 0]
    assert run["legs_in_stop"] == commanded
    assert run["legs_saturated"] == commanded
    high, low = _bits(run["stop_high"]), _bits(run["stop_low"])
    for i, c in enumerate(SLAM_COMMAND):
        assert high[-1, i] == (c > 0) and low[-1, i] == (c < 0), f"leg {i + 1}"
    assert not (high[0] | low[0]).any()  # the run starts at rest in mid-stroke


def test_quantized_channels_hold_the_decimated_signals(params, slam_csv):
    run = view.encode_run(slam_csv, params, display_step=0.004)
    t, cols = view.read_csv(slam_csv)
    stride = 4
    assert run["n"] == (len(t) - 1) // stride + 1 and run["dt"] == pytest.approx(0.004)
    for signal in ("pose", "length", "pA", "pB", "spool"):
        for i in range(6):
            x = cols[f"platform.{signal}[{i + 1}]"][::stride]
            ch = run["channels"][signal][i]
            assert np.abs(_decode(ch) - x).max() <= 0.5 * ch["scale"] * (1 + 1e-9), (signal, i)
    assert "pose_ref" not in run["channels"]  # the plant alone has no reference


def test_a_contact_shorter_than_the_display_step_is_not_lost(params, tmp_path):
    """One recorded sample in the end stop, between two displayed samples: the flag of
    the displayed sample that stands for it is set."""
    n = 41
    t = np.arange(n) * 1e-3
    cols = {"time": t}
    mid = params["l0"]
    for i in range(1, 7):
        cols[f"platform.pose[{i}]"] = np.zeros(n)
        length = np.full(n, mid)
        if i == 3:
            length[13] = mid + 0.5 * params["stroke"] + 1e-4  # just past the gland
        cols[f"platform.length[{i}]"] = length
        cols[f"platform.pA[{i}]"] = np.full(n, 2e6)
        cols[f"platform.pB[{i}]"] = np.full(n, 2e6)
    csv = tmp_path / "blip.csv"
    np.savetxt(csv, np.column_stack(list(cols.values())), delimiter=",", header=",".join(cols), comments="")
    run = view.encode_run(csv, params, display_step=0.01)
    high = _bits(run["stop_high"])
    assert high[:, 2].tolist() == [False, True, False, False, False]
    assert not high[:, [0, 1, 3, 4, 5]].any() and not _bits(run["stop_low"]).any()


def test_a_csv_without_the_needed_columns_is_refused_by_name(params, tmp_path):
    csv = tmp_path / "no_pose.csv"
    csv.write_text("time,platform.length[1]\n0,1.83\n0.001,1.83\n")
    with pytest.raises(view.ViewError, match=r"platform\.pose\[1\.\.6\]"):
        view.encode_run(csv, params)
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x\n0,1\n")
    with pytest.raises(view.ViewError, match="not a recorded run"):
        view.encode_run(bad, params)
    with pytest.raises(view.ViewError, match="no such file"):
        view.encode_run(tmp_path / "absent.csv", params)


def test_view_command_writes_a_self_contained_page(slam_csv, tmp_path):
    if not view.BUNDLE.is_file():
        pytest.fail(f"{view.BUNDLE} is missing: run `bash scripts/setup.sh`", pytrace=False)
    out = tmp_path / "one.html"
    env = {"PATH": "/usr/bin:/bin"}  # the installed package is found by itself
    r = subprocess.run([sys.executable, "-m", "stewart_cosim", "view", str(slam_csv), "--out", str(out)],
                       cwd=REPO, capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    html = out.read_text()
    assert "<script src" not in html and "<link" not in html  # nothing to fetch
    blob = re.search(r'<script type="application/json" id="view-data">(.*?)</script>', html, re.S).group(1)
    data = json.loads(blob)
    assert [run["name"] for run in data["runs"]] == ["plant_slam"]
    assert data["geometry"]["l0"] == view.plant_parameters()["l0"]
    # A run that cannot be shown: exit 2, the reason on stderr, no page.
    r = subprocess.run([sys.executable, "-m", "stewart_cosim", "view", str(tmp_path / "absent.csv"),
                        "--out", str(tmp_path / "none.html")], cwd=REPO, capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "absent.csv: no such file" in r.stderr
    assert not (tmp_path / "none.html").exists()


def test_a_runs_name_gives_one_spelling_of_its_controller():
    """`<controller>_<test>`: the longest known controller that prefixes the name, so the
    study's variant AFLC_TD is not read as AFLC; its older spelling AFLC-TD reads the same."""
    known = {"AFLC": "#1f77b4", "AFLC_TD": "#9467bd", "PDFC": "#d62728"}
    assert view.split_name("AFLC_TD_worst-heave-seed1003", known) == ("AFLC_TD", "worst-heave-seed1003")
    assert view.split_name("AFLC-TD_worst-heave-seed1003", known) == ("AFLC_TD", "worst-heave-seed1003")
    assert view.split_name("AFLC_heave", known) == ("AFLC", "heave")
    assert view.split_name("plant_slam", known) == ("plant", "slam")


def test_the_reference_is_stated_from_the_recorded_signal():
    """Amplitude and frequency of each driven DOF, from the signal itself (a 0.5 s fade-in
    as the Trajectory's), to the precision the legend prints."""
    t = np.arange(0, 3.0005, 1e-3)
    ref = np.zeros((len(t), 6))
    fade = np.clip(t / 0.5, 0, 1)
    ref[:, 2] = 0.010 * fade * np.sin(2 * np.pi * 3.0 * t)
    ref[:, 3] = np.radians(5) * fade * np.sin(2 * np.pi * 1.5 * t)
    d = view.describe_reference(t, ref)
    assert d["driven"] == [2, 3]
    assert d["amplitude"] == pytest.approx([0.010, np.radians(5)], rel=1e-3)
    assert d["frequency"] == pytest.approx([3.0, 1.5], rel=2e-3)
    assert d["text"] == "z 10 mm at 3 Hz, roll 5 ° at 1.5 Hz"
    assert view.describe_reference(t, None) is None

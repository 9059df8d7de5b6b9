"""The FMI 3.0 FMUs' other platforms: binaries/aarch64-linux run under qemu-aarch64, and
binaries/x86_64-windows under wine.

`scripts/test-fmi3-platforms.sh` (part of scripts/test.sh) cross-builds and packages them;
here the project's FMI 3.0 C harness (tests/fmi3/harness3.c), compiled natively and with
aarch64-linux-gnu-gcc, runs the closed loop Trajectory -> PDFC -> StewartPlatform (roll, 1 s
at 1 ms, with an FMU-state round trip at mid-run) on each platform's libraries, extracted
from the packaged FMUs: the aarch64 run must equal the x86_64 one bit for bit (PLATFORMS:
the same was seen with the FMI 2.0 harness), the Windows run to 1e-9 of each quantity's
size (the DLL's sin/exp/pow come from msvcrt; tests/windows' bound). Where a cross
toolchain, wine or the binaries are absent the test skips, saying so.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

import fmu_harness as h

FMU3_DIR = h.REPO / "target" / "fmu3"
HARNESS = h.REPO / "tests" / "fmi3" / "harness3.c"
LOOP = ["Trajectory", "PDFC", "StewartPlatform"]
SYSROOT = pathlib.Path("/usr/aarch64-linux-gnu")


WINE = pathlib.Path("/usr/lib/wine/wine64")
WINE_PREFIX = h.REPO / "target" / "wine-test" / "prefix"  # scripts/test-windows.sh makes it
WINE_ENV = dict(os.environ, WINEPREFIX=str(WINE_PREFIX), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")


@pytest.fixture(scope="module")
def wine_env():
    """The prefix's environment, with one persistent wineserver for the module: a wine started
    while the default server times out (3 s after its last client) loses its connection."""
    server = WINE.parent / "wineserver"
    if server.is_file() and (WINE_PREFIX / "system.reg").is_file():
        subprocess.run([str(server), "-p"], env=WINE_ENV, check=False)  # a running server stays
        yield WINE_ENV
        subprocess.run([str(server), "-k"], env=WINE_ENV, check=False)
    else:
        yield WINE_ENV


def extract(tmp: pathlib.Path, platform: str, names=LOOP) -> dict[str, tuple[str, str, dict]]:
    """{id: (token, library path, variables by name)} for the loop's FMUs on `platform`."""
    from fmpy import read_model_description

    out = {}
    for name in names:
        path = FMU3_DIR / f"{name}.fmu"
        md = read_model_description(str(path))
        member = f"binaries/{platform}/{name}.{'dll' if 'windows' in platform else 'so'}"
        with zipfile.ZipFile(path) as z:
            if member not in z.namelist():
                pytest.skip(f"{path} has no {member}: scripts/test-fmi3-platforms.sh builds and packages it")
            target = tmp / platform / pathlib.PurePath(member).name
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(z.read(member))
        # Under wine the library is a Windows path on the Z: drive (the host's root).
        library = "Z:" + str(target).replace("/", "\\") if "windows" in platform else str(target)
        out[name] = (md.instantiationToken, library, {v.name: v for v in md.modelVariables})
    return out


def plan(fmus: dict, path: pathlib.Path) -> pathlib.Path:
    """The closed loop for harness3 (its header documents the format)."""
    index = {name: i for i, name in enumerate(LOOP)}
    var = lambda fmu, name: fmus[fmu][2][name]  # noqa: E731
    size = lambda v: int(v.dimensions[0].start) if v.dimensions else 1  # noqa: E731
    lines = [f"fmu {name} {fmus[name][0]} {fmus[name][1]}" for name in LOOP]
    t = index["Trajectory"]
    lines.append(f"set {t} {var('Trajectory', 'amplitude[4]').valueReference} 1 {float(np.radians(5.0))!r}")
    frequency = var("Trajectory", "frequency")
    values = [float(x) for x in str(frequency.start).split()]
    values[3] = 1.5
    lines.append(f"set {t} {frequency.valueReference} {len(values)} " + " ".join(repr(x) for x in values))
    for base in ("pose_ref", "pose_ref_dot", "pose_ref_ddot"):
        for k in range(1, 7):
            a, b = var("Trajectory", f"{base}[{k}]"), var("PDFC", f"{base}[{k}]")
            lines.append(f"link {t} {a.valueReference} {index['PDFC']} {b.valueReference} 1")
    for base in ("length", "pA", "pB"):
        a, b = var("StewartPlatform", base), var("PDFC", base)
        lines.append(f"link {index['StewartPlatform']} {a.valueReference} {index['PDFC']} {b.valueReference} {size(a)}")
    u_out, u_in = var("PDFC", "u"), var("StewartPlatform", "u")
    lines.append(f"link {index['PDFC']} {u_out.valueReference} {index['StewartPlatform']} {u_in.valueReference} 6")
    for base in ("length", "pA", "pB"):
        lines.append(f"record {index['StewartPlatform']} {var('StewartPlatform', base).valueReference} 6")
    for k in range(1, 7):
        lines.append(f"record {index['StewartPlatform']} {var('StewartPlatform', f'pose[{k}]').valueReference} 1")
    lines.append(f"record {index['PDFC']} {u_out.valueReference} 6")
    lines.append("steps 1000 0.001")
    path.write_text("\n".join(lines) + "\n")
    return path


ONE_FMU = "StewartLoop_PDFC"


def plan_one_fmu(fmus: dict, path: pathlib.Path) -> pathlib.Path:
    """The same run on the one-FMU loop: its trajectory's parameters, the same records."""
    var = lambda name: fmus[ONE_FMU][2][name]  # noqa: E731
    lines = [f"fmu {ONE_FMU} {fmus[ONE_FMU][0]} {fmus[ONE_FMU][1]}"]
    lines.append(f"set 0 {var('trajectory.amplitude[4]').valueReference} 1 {float(np.radians(5.0))!r}")
    frequency = var("trajectory.frequency")
    values = [float(x) for x in str(frequency.start).split()]
    values[3] = 1.5
    lines.append(f"set 0 {frequency.valueReference} {len(values)} " + " ".join(repr(x) for x in values))
    # The loop's own defaults are the heave test: no heave here, as in the three-FMU run.
    lines.append(f"set 0 {var('trajectory.amplitude[3]').valueReference} 1 0.0")
    for base in ("length", "pA", "pB"):
        lines.append(f"record 0 {var(base).valueReference} 6")
    for k in range(1, 7):
        lines.append(f"record 0 {var(f'pose[{k}]').valueReference} 1")
    lines.append(f"record 0 {var('u').valueReference} 6")
    lines.append("steps 1000 0.001")
    path.write_text("\n".join(lines) + "\n")
    return path


def compile_harness(cc: str, out: pathlib.Path) -> pathlib.Path:
    libs = [] if "mingw" in cc else ["-ldl"]
    done = subprocess.run([cc, "-std=c11", "-O2", "-Wall", "-Werror", "-o", str(out), str(HARNESS), *libs],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return out


def run(command: list[str], plan_path: pathlib.Path, out: pathlib.Path, env: dict | None = None) -> np.ndarray:
    # The harness's output to files, not pipes: the services wine starts with its first program
    # (winedevice.exe) inherit them and live as long as the persistent wineserver, so reading a
    # pipe to its end waited for the timeout.
    with open(out.with_suffix(".stdout"), "w+") as stdout, open(out.with_suffix(".stderr"), "w+") as stderr:
        done = subprocess.run([*command, str(plan_path), str(out)], stdout=stdout, stderr=stderr,
                              stdin=subprocess.DEVNULL, timeout=600, env=env)
        stdout.seek(0)
        stderr.seek(0)
        printed, errors = stdout.read(), stderr.read()
    assert done.returncode == 0, printed + errors
    assert "0 failures" in printed, printed
    return np.loadtxt(out, delimiter=",")


@pytest.fixture(scope="module")
def native(tmp_path_factory):
    h.require_fmus()
    if shutil.which("gcc") is None:
        pytest.skip("gcc is absent")
    tmp = tmp_path_factory.mktemp("fmi3-native")
    fmus = extract(tmp, "x86_64-linux")
    rows = run([str(compile_harness("gcc", tmp / "harness3"))], plan(fmus, tmp / "loop.plan"), tmp / "rows.csv")
    return rows


def test_the_fmi3_harness_runs_the_loop_natively(native):
    assert native.shape == (1000, 18 + 6 + 6)
    roll = native[:, 18 + 3]
    assert np.ptp(roll) > np.radians(2.0), "the loop rolled the platform"


def test_the_aarch64_linux_binaries_under_qemu_equal_x86_64_bit_for_bit(native, tmp_path):
    cc, qemu = shutil.which("aarch64-linux-gnu-gcc"), shutil.which("qemu-aarch64")
    if cc is None or qemu is None or not SYSROOT.is_dir():
        pytest.skip("aarch64-linux-gnu-gcc, qemu-aarch64 or /usr/aarch64-linux-gnu is absent: "
                    "scripts/test-fmi3-platforms.sh installs them (apt)")
    fmus = extract(tmp_path, "aarch64-linux")
    for _, library, _ in fmus.values():
        kind = subprocess.run(["file", "-b", library], capture_output=True, text=True).stdout if shutil.which("file") else "ARM aarch64"
        assert "aarch64" in kind, kind
    harness = compile_harness(cc, tmp_path / "harness3-aarch64")
    rows = run([qemu, "-L", str(SYSROOT), str(harness)], plan(fmus, tmp_path / "loop.plan"), tmp_path / "rows.csv")
    assert rows.shape == native.shape
    differing = int(np.count_nonzero(rows != native))
    print(f"\naarch64-linux under qemu vs x86_64-linux: {differing} of {rows.size} values differ")
    assert differing == 0


def test_the_fmi3_fmus_carry_the_windows_dll():
    for name in ["Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"]:
        path = FMU3_DIR / f"{name}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} is missing: {h.RUN_SETUP}")
        with zipfile.ZipFile(path) as z:
            names = z.namelist()
        if f"binaries/x86_64-windows/{name}.dll" not in names:
            pytest.skip(f"{path} has no binaries/x86_64-windows: scripts/test-fmi3-platforms.sh packages it")
        assert f"binaries/x86_64-linux/{name}.so" in names


def test_the_x86_64_windows_dlls_under_wine_equal_linux_to_1e_9(native, tmp_path, wine_env):
    cc = shutil.which("x86_64-w64-mingw32-gcc")
    if cc is None or not WINE.is_file() or not (WINE_PREFIX / "system.reg").is_file():
        pytest.skip("mingw-w64, wine64 or the test's wine prefix (target/wine-test/prefix) is absent: "
                    "scripts/test-windows.sh installs and makes them")
    fmus = extract(tmp_path, "x86_64-windows")
    harness = compile_harness(cc, tmp_path / "harness3.exe")
    out = tmp_path / "rows.csv"
    plan_path = plan(fmus, tmp_path / "loop.plan")
    rows = run([str(WINE), str(harness)], plan_path, out, env=wine_env)
    assert rows.shape == native.shape
    scale = np.maximum(np.abs(native).max(axis=0), 1e-300)
    worst = float((np.abs(rows - native) / scale).max())
    print(f"\nx86_64-windows under wine vs x86_64-linux: worst difference {worst:.1e} of each quantity's size")
    assert worst <= 1e-9


def one_fmu_rows(tmp_path, platform, command, env=None):
    fmus = extract(tmp_path, platform, [ONE_FMU])
    return run(command, plan_one_fmu(fmus, tmp_path / "one.plan"), tmp_path / "one.csv", env=env)


def relative(rows, reference):
    scale = np.maximum(np.abs(reference).max(axis=0), 1e-300)
    return float((np.abs(rows - reference) / scale).max())


def test_the_one_fmu_loop_is_the_three_fmus_run(native, tmp_path):
    """StewartLoop_PDFC (FMI 3.0, with the harness's FMU-state round trip) against the three
    FMUs, natively. Not bit for bit: the harness keeps time as k·h in double, the loop on
    the master's nanosecond grid (an ulp apart from t = 0.009 s on): 1e-12 of each
    quantity's size."""
    rows = one_fmu_rows(tmp_path, "x86_64-linux", [str(compile_harness("gcc", tmp_path / "harness3"))])
    assert rows.shape == native.shape
    assert relative(rows, native) <= 1e-12


def test_the_one_fmu_loop_under_qemu_and_wine_equals_its_linux_run(tmp_path, wine_env):
    """The loop's aarch64-linux library under qemu: bit for bit its x86_64-linux run; its
    x86_64-windows DLL under wine: to 1e-9 of each quantity's size."""
    h.require_fmus()
    reference = one_fmu_rows(tmp_path / "n", "x86_64-linux", [str(compile_harness("gcc", tmp_path / "harness3"))])
    cc, qemu = shutil.which("aarch64-linux-gnu-gcc"), shutil.which("qemu-aarch64")
    ran = []
    if cc is not None and qemu is not None and SYSROOT.is_dir():
        harness = compile_harness(cc, tmp_path / "harness3-aarch64")
        rows = one_fmu_rows(tmp_path / "a", "aarch64-linux", [qemu, "-L", str(SYSROOT), str(harness)])
        assert int(np.count_nonzero(rows != reference)) == 0
        ran.append("qemu")
    mingw = shutil.which("x86_64-w64-mingw32-gcc")
    if mingw is not None and WINE.is_file() and (WINE_PREFIX / "system.reg").is_file():
        harness = compile_harness(mingw, tmp_path / "harness3.exe")
        rows = one_fmu_rows(tmp_path / "w", "x86_64-windows", [str(WINE), str(harness)], env=wine_env)
        assert relative(rows, reference) <= 1e-9
        ran.append("wine")
    if not ran:
        pytest.skip("neither qemu-aarch64 with its toolchain nor wine with mingw-w64 and the test's prefix: "
                    "scripts/test-fmi3-platforms.sh and scripts/test-windows.sh install them")

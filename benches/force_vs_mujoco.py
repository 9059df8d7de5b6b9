"""Force mode against MuJoCo: the same 13 bodies, the same forces, RK4 at 1 ms in MuJoCo.

Run through `bash scripts/bench_mujoco.sh` (it installs the pinned `mujoco` into .venv
and builds the two Rust benchmark binaries). In one run:

1. builds an MJCF model of our machine from `benches/force_machine.rs`'s JSON (joint
   positions, masses, inertias, end stops of the default parameters): the platform a
   free body; per leg a cylinder on a universal joint (two hinges) at `b_i`, a rod on a
   slide joint along the leg, and a `connect` equality at `a_i` closing the loop (the
   spherical joint); a motor on each slide joint;
2. checks that it is the same machine: under the static holding forces the MuJoCo
   platform must stay at home, and under the scenario's forces its heave and leg lengths
   must follow ours until the first end-stop contact (where the two contact models
   differ: our cushion against MuJoCo's soft joint limit);
3. times the `force` scenario of `benches/scenarios.rs` (static holding forces + 50 N at
   5 Hz per leg, 2000 ms at 1 ms steps) in MuJoCo (`mujoco.rollout`: the loop in C,
   integrator RK4, timestep 1 ms) and in our FMU instance (the `scenarios force 2000`
   binary), interleaved, `--repeats` times each; prints both medians and their ratio.

What differs between the two (and why the agreement is "rough", tens of µm):
- closing the loops: MuJoCo has 24 joint coordinates (free platform, 2 hinges + 1 slide
  per leg) and 6 `connect` equalities (18 rows) that its constraint solver enforces at
  every RK4 stage as *soft* constraints (here `solref` 2 ms, critically damped): they sag
  under load (the static run's ≈ 40 µm) and cost a constraint solve per stage. Ours is a
  minimal-coordinate model: the platform's 6 DOFs, the legs' motion from closed-form
  inverse kinematics, `M`, `C q̄̇`, `G` projected exactly (MODEL.md section 2);
- leg spin: two hinges at the base fix the legs' spin about their axes to what the
  universal joint's kinematics gives; ours neglects the spin (`ω_l = n × v_a / l`,
  MODEL.md), so the axial inertias (0.054 kg·m² per leg) enter MuJoCo's run only;
- end stops: ours is the cushion `k δ + c δ̇` (1e8 N/m, 2e5 N·s/m), MuJoCo's a soft
  joint limit on the slide (`solreflimit`, `--limit-timeconst`): the runs part after the
  first contact;
- integration: MuJoCo RK4 at a fixed 1 ms (4 evaluations per ms, no error control);
  ours Bogacki–Shampine 3(2) with error control inside each 1 ms doStep (3 evaluations per
  ms in smooth motion, more through the end-stop contacts);
- what is timed: MuJoCo's C loop (`rollout`, no Python per step); ours the whole FMI
  instance (`fmi2SetReal`, `fmi2DoStep`, outputs), as a master pays it.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import statistics
import subprocess
import sys
import time

import mujoco
import mujoco.rollout
import numpy as np


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def quat_z_to(n):
    """Quaternion (w, x, y, z) rotating the z axis onto unit vector n."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, n)
    s, c = np.linalg.norm(axis), float(np.dot(z, n))
    if s < 1e-15:
        return np.array([1.0, 0.0, 0.0, 0.0])
    angle = math.atan2(s, c)
    axis /= s
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])


def fmt(v):
    return " ".join(f"{x:.17g}" for x in np.ravel(v))


def mjcf(machine: dict, limit_timeconst: float) -> str:
    """The 13-body machine in MJCF; L is MuJoCo's world frame, home pose at qpos0."""
    upper, lower = np.array(machine["upper"]), np.array(machine["lower"])
    l0, stroke = machine["l0"], machine["stroke"]
    ia, ib = machine["i_a"], machine["i_b"]
    legs, equalities, motors = [], [], []
    for i in range(6):
        n = unit(upper[i] - lower[i])
        # Body frame z along the leg; x, y across it: the universal joint's two hinges.
        legs.append(f"""
    <body name="cylinder{i}" pos="{fmt(lower[i])}" quat="{fmt(quat_z_to(n))}">
      <joint name="u{i}x" type="hinge" axis="1 0 0"/>
      <joint name="u{i}y" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 {machine['e_b']!r}" mass="{machine['m_b']!r}" diaginertia="{ib[1]!r} {ib[1]!r} {ib[0]!r}"/>
      <body name="rod{i}" pos="0 0 {l0!r}">
        <joint name="slide{i}" type="slide" axis="0 0 1" range="{-stroke / 2!r} {stroke / 2!r}"/>
        <inertial pos="0 0 {-machine['e_a']!r}" mass="{machine['m_a']!r}" diaginertia="{ia[1]!r} {ia[1]!r} {ia[0]!r}"/>
      </body>
    </body>""")
        # The spherical joint: the rod's top (its frame's origin) stays on a_i.
        equalities.append(f'    <connect body1="rod{i}" body2="platform" anchor="0 0 0" solref="{2e-3!r} 1"/>')
        motors.append(f'    <motor name="force{i}" joint="slide{i}" gear="1"/>')
    ip = machine["i_p"]
    return f"""<mujoco model="stewart13">
  <option timestep="{machine['dt']!r}" integrator="RK4" gravity="{fmt(machine['gravity'])}"/>
  <default><joint solreflimit="{limit_timeconst!r} 1"/></default>
  <worldbody>
    <body name="platform">
      <freejoint name="platform"/>
      <inertial pos="0 0 0" mass="{machine['m_p']!r}" diaginertia="{fmt(ip)}"/>
    </body>{''.join(legs)}
  </worldbody>
  <equality>
{chr(10).join(equalities)}
  </equality>
  <actuator>
{chr(10).join(motors)}
  </actuator>
</mujoco>
"""


def controls(machine: dict, static_only: bool) -> np.ndarray:
    """The scenario's forces at each step's start, held over the step (as the FMU's inputs)."""
    k = np.arange(machine["steps"])[:, None]
    t = k * machine["dt"]
    f = np.array(machine["static_forces"])[None, :] + 0 * t
    if not static_only:
        f = f + 50.0 * np.cos(2 * math.pi * 5.0 * t + np.arange(6)[None, :])
    return f


class Mujoco:
    def __init__(self, machine: dict, limit_timeconst: float):
        self.model = mujoco.MjModel.from_xml_string(mjcf(machine, limit_timeconst))
        self.data = mujoco.MjData(self.model)
        m = self.model
        assert (m.nbody, m.nv, m.nu, m.neq) == (14, 24, 6, 6), (m.nbody, m.nv, m.nu, m.neq)
        self.slide = [m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"slide{i}")] for i in range(6)]
        self.l0 = machine["l0"]
        mujoco.mj_resetData(m, self.data)
        self.spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        self.initial = np.empty(mujoco.mj_stateSize(m, self.spec))
        mujoco.mj_getState(m, self.data, self.initial, self.spec)

    def rollout(self, ctrl: np.ndarray) -> np.ndarray:
        """qpos after each step (state = [time, qpos, qvel, ...])."""
        state, _ = mujoco.rollout.rollout(self.model, self.data, self.initial, ctrl)
        return state[0, :, 1 : 1 + self.model.nq]

    def heave_and_lengths(self, qpos: np.ndarray):
        return qpos[:, 2], self.l0 + qpos[:, self.slide]

    def seconds(self, ctrl: np.ndarray) -> float:
        start = time.perf_counter()
        mujoco.rollout.rollout(self.model, self.data, self.initial, ctrl)
        return time.perf_counter() - start

    def seconds_python_loop(self, ctrl: np.ndarray) -> float:
        """mj_step from Python, ctrl set each step: the same run with the binding's overhead."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        start = time.perf_counter()
        for row in ctrl:
            d.ctrl[:] = row
            mujoco.mj_step(m, d)
        return time.perf_counter() - start


def ours_us_per_ms(scenarios_bin: str, steps: int) -> float:
    out = subprocess.run([scenarios_bin, "force", str(steps)], check=True, capture_output=True, text=True).stdout
    return float(re.search(r"force: ([0-9.]+) µs per simulated ms", out).group(1))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--machine", required=True, help="JSON from `cargo bench --bench force_machine`")
    ap.add_argument("--scenarios-bin", required=True, help="the benches/scenarios.rs binary")
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--limit-timeconst", type=float, default=2e-3,
                    help="MuJoCo joint-limit time constant (s); ours is a 1e8 N/m cushion (≈ 4.5 ms period)")
    args = ap.parse_args()
    machine = json.load(open(args.machine))
    steps, dt = machine["steps"], machine["dt"]
    mj = Mujoco(machine, args.limit_timeconst)
    print(f"MuJoCo {mujoco.__version__}: {mj.model.nbody - 1} bodies, {mj.model.nv} DOFs, "
          f"{mj.model.neq} connect equalities (18 rows), integrator RK4, timestep {mj.model.opt.timestep * 1e3:g} ms")

    # 1. The same machine? Static forces: the platform must stay at home.
    heave_s, lengths_s = mj.heave_and_lengths(mj.rollout(controls(machine, static_only=True)))
    ours_s = np.array(machine["static"]["lengths"])
    print(f"static holding forces ({machine['static_forces'][0]:.3f} N per leg), {steps} ms: "
          f"MuJoCo max |heave| {np.abs(heave_s).max():.2e} m, max |l - l0| {np.abs(lengths_s - machine['l0']).max():.2e} m; "
          f"ours max |l - l0| {np.abs(ours_s - machine['l0']).max():.2e} m")

    # Scenario forces: heave and leg lengths against ours, before and after first contact.
    heave_m, lengths_m = mj.heave_and_lengths(mj.rollout(controls(machine, static_only=False)))
    heave_o, lengths_o = np.array(machine["scenario"]["heave"]), np.array(machine["scenario"]["lengths"])
    lo, hi = machine["l0"] - machine["stroke"] / 2, machine["l0"] + machine["stroke"] / 2
    outside = np.nonzero(((lengths_o < lo) | (lengths_o > hi)).any(axis=1))[0]
    contact = int(outside[0]) if len(outside) else steps
    t = (np.arange(steps) + 1) * dt
    free = slice(0, contact)
    dh, dl = np.abs(heave_m - heave_o), np.abs(lengths_m - lengths_o)
    print(f"scenario forces: first end-stop contact (ours) at t = {t[contact - 1] if contact < steps else t[-1]:.3f} s; "
          f"heave moved {np.abs(heave_o[free]).max() * 1e3:.3f} mm before it")
    print(f"  before contact: max |Δheave| {dh[free].max() * 1e6:.2f} µm, max |Δl| {dl[free].max() * 1e6:.2f} µm "
          f"(relative to the motion: {dh[free].max() / np.abs(heave_o[free]).max():.1e})")
    for probe in (0.5, 1.0, 1.4, 2.0):
        k = min(int(round(probe / dt)) - 1, steps - 1)
        print(f"  t = {t[k]:.1f} s: heave ours {heave_o[k] * 1e3:+9.3f} mm, MuJoCo {heave_m[k] * 1e3:+9.3f} mm")

    # 2. Cost, interleaved so that the machine's load hits both alike.
    ctrl = controls(machine, static_only=False)
    mj.seconds(ctrl)  # warm up
    ours_us_per_ms(args.scenarios_bin, steps)
    mujoco_us, ours_us = [], []
    for _ in range(args.repeats):
        mujoco_us.append(mj.seconds(ctrl) / steps * 1e6)
        ours_us.append(ours_us_per_ms(args.scenarios_bin, steps))
    loop_us = statistics.median(mj.seconds_python_loop(ctrl) / steps * 1e6 for _ in range(3))
    m_med, o_med = statistics.median(mujoco_us), statistics.median(ours_us)
    print(f"\nforce scenario, {steps} ms, medians of {args.repeats} interleaved runs (wall clock):")
    print("| | µs per simulated ms | real-time factor | runs min–max |")
    print("|---|---|---|---|")
    print(f"| MuJoCo {mujoco.__version__}, RK4 1 ms (rollout, C loop) | {m_med:.2f} | {1e3 / m_med:.0f}× | {min(mujoco_us):.2f}–{max(mujoco_us):.2f} |")
    print(f"| ours, force mode through the FMI instance | {o_med:.2f} | {1e3 / o_med:.0f}× | {min(ours_us):.2f}–{max(ours_us):.2f} |")
    print(f"ratio ours / MuJoCo: {o_med / m_med:.3f} of the medians, {min(ours_us) / min(mujoco_us):.3f} of the fastest runs "
          f"(on a loaded machine the fastest runs are the better estimate of the unloaded cost)")
    print(f"(MuJoCo's mj_step from a Python loop, setting ctrl each step: {loop_us:.2f} µs per ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""JointPD: a joint-space PD controller as a user would write one, packaged by pythonfmu.

The worked example of docs/CONTROLLERS.md. Build it (pythonfmu, from PyPI):

    .venv/bin/pythonfmu build -f examples/controllers/JointPD.py -d build/

which writes build/JointPD.fmu (FMI 2.0 Co-Simulation; the class name is its
modelIdentifier). Then run it beside the project's controllers:

    bash scripts/main.sh --controller-fmu build/JointPD.fmu --controller PDFC

The law, per leg i, from the controllers' interface of docs/INTERFACE.md:

    l_d,i = | p + R(φ, θ, ψ) a_i − b_i |          (closed-form inverse kinematics)
    e_i   = l_d,i − l_i
    u_i   = clamp((A1 / k_q) (K_p e_i + K_d ė_i), ±u_max)

with R = Rz(ψ) Ry(θ) Rx(φ), a_i the upper joints in the platform frame and b_i the
lower joints (MODEL.md section 1), ė_i the backward difference of e_i over the last
communication step. With K_d = 0 it is the project's PDFC with its friction
compensation off (F_c = F_s = b = 0): the test suite checks that the two give the same
motion. `u` is computed from the inputs of the same communication point (direct
feedthrough: the outputs' dependencies are declared on the inputs, pythonfmu's default).
"""

import math

from xml.etree.ElementTree import Element

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class BoundedReal(Real):
    """A pythonfmu Real with a unit and a declared range (pythonfmu's own Real has only a
    start value): what `--set` checks and what `tune` searches."""

    def __init__(self, name, unit=None, min=None, max=None, **kwargs):
        super().__init__(name, **kwargs)
        self.bounds = {"unit": unit, "min": min, "max": max}

    def to_xml(self):
        node = super().to_xml()
        real = node.find("Real")
        for key, value in self.bounds.items():
            if value is not None:
                real.set(key, value if isinstance(value, str) else f"{value:.16g}")
        return node


POSE_UNITS = ("m", "m", "m", "rad", "rad", "rad")
# The unit of the measured lengths and the factor to metres (the test suite builds an
# "mm" copy to check that the master converts, or refuses, a unit other than the plant's).
LENGTH_UNIT = ("m", 1.0)
# The units used, as FMI's UnitDefinitions: SI base-unit exponents and the factor to them.
UNITS = {
    "m": ({"m": 1}, 1.0), "rad": ({"rad": 1}, 1.0), "m/s": ({"m": 1, "s": -1}, 1.0),
    "rad/s": ({"rad": 1, "s": -1}, 1.0), "m/s2": ({"m": 1, "s": -2}, 1.0), "rad/s2": ({"rad": 1, "s": -2}, 1.0),
    "Pa": ({"kg": 1, "m": -1, "s": -2}, 1.0), "V": ({"kg": 1, "m": 2, "s": -3, "A": -1}, 1.0),
    "1/s": ({"s": -1}, 1.0), "1": ({}, 1.0), "m2": ({"m": 2}, 1.0),
    "m3/(s.V)": ({"m": 1, "kg": -1, "s": 2, "A": 1}, 1.0), "mm": ({"m": 1}, 0.001),
}


class JointPD(Fmi2Slave):
    author = "stewart_cosim worked example"
    description = "Joint-space PD controller of the Stewart platform (pythonfmu)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # Gains: tunable, with the range `tune` searches (log scale: 5..80 spans a decade).
        self.K_p = 20.0
        self.K_d = 0.0
        # The nominal cylinder and valve, and the geometry: the plant's names and defaults.
        self.A1, self.k_q, self.u_max = 0.0031, 0.00022842438719948284, 10.0
        self.R_u, self.R_d = 0.56, 1.2
        self.alpha_u = self.alpha_d = 0.17453292519943295
        self.z_a, self.l0 = 0.0, 1.83
        self.inputs = {s: [0.0] * 6 for s in ("pose_ref", "pose_ref_dot", "pose_ref_ddot", "length", "pA", "pB")}
        self._out = None  # (u, length_ref) of the current inputs
        self._e_last = None
        self._e_rate = [0.0] * 6

        tun, fix, par = Fmi2Variability.tunable, Fmi2Variability.fixed, Fmi2Causality.parameter
        self.register_variable(BoundedReal("K_p", unit="1/s", min=5.0, max=80.0, causality=par, variability=tun,
                                           description="Proportional gain on the leg error"))
        self.register_variable(BoundedReal("K_d", unit="1", min=0.0, max=0.2, causality=par, variability=tun,
                                           description="Derivative gain on the leg error's rate"))
        for name, unit in (("A1", "m2"), ("k_q", "m3/(s.V)"), ("u_max", "V"), ("R_u", "m"), ("R_d", "m"),
                           ("alpha_u", "rad"), ("alpha_d", "rad"), ("z_a", "m"), ("l0", "m")):
            self.register_variable(BoundedReal(name, unit=unit, causality=par, variability=fix))
        for signal, units in (("pose_ref", POSE_UNITS), ("pose_ref_dot", [u + "/s" for u in POSE_UNITS]),
                              ("pose_ref_ddot", [u + "/s2" for u in POSE_UNITS]),
                              ("length", [LENGTH_UNIT[0]] * 6),
                              ("pA", ["Pa"] * 6), ("pB", ["Pa"] * 6)):
            for k in range(6):
                self.register_variable(BoundedReal(
                    f"{signal}[{k + 1}]", unit=units[k], start=0.0, causality=Fmi2Causality.input,
                    variability=Fmi2Variability.continuous,
                    getter=lambda s=signal, k=k: self.inputs[s][k] / (LENGTH_UNIT[1] if s == "length" else 1.0),
                    setter=lambda v, s=signal, k=k: self._set(s, k, v)))
        for signal, unit, index in (("u", "V", 0), ("length_ref", "m", 1)):
            for k in range(6):
                self.register_variable(BoundedReal(
                    f"{signal}[{k + 1}]", unit=unit, causality=Fmi2Causality.output,
                    variability=Fmi2Variability.continuous, initial=None,
                    getter=lambda i=index, k=k: self._outputs()[i][k]))

    def to_xml(self, model_options=dict()):
        """pythonfmu's description, with the UnitDefinitions of the units used (pythonfmu
        writes none, and a unit used without its definition is not valid FMI 2.0)."""
        root = super().to_xml(model_options)
        used = sorted({v.bounds["unit"] for v in self.vars.values() if getattr(v, "bounds", {}).get("unit")})
        units = Element("UnitDefinitions")
        for name in used:
            exps, factor = UNITS[name]
            unit = Element("Unit", name=name)
            base = Element("BaseUnit", {k: str(e) for k, e in exps.items()})
            if factor != 1.0:
                base.set("factor", repr(factor))
            unit.append(base)
            units.append(unit)
        at = [i for i, child in enumerate(root) if child.tag == "CoSimulation"][0] + 1
        root.insert(at, units)
        # pythonfmu lists the outputs but not the InitialUnknowns (the outputs, calculated).
        structure = root.find("ModelStructure")
        initial = Element("InitialUnknowns")
        for unknown in structure.find("Outputs"):
            initial.append(Element("Unknown", index=unknown.get("index")))
        structure.append(initial)
        return root

    def _set(self, signal, k, value):
        self.inputs[signal][k] = value * LENGTH_UNIT[1] if signal == "length" else value
        self._out = None

    def _joints(self):
        upper, lower = [], []
        for k in range(3):
            base = 2.0 * math.pi / 3.0 * k
            for sign in (-1.0, 1.0):
                a = base + sign * (math.pi / 3.0 - self.alpha_u)
                b = base + sign * self.alpha_d
                upper.append((self.R_u * math.cos(a), self.R_u * math.sin(a), self.z_a))
                lower.append((self.R_d * math.cos(b), self.R_d * math.sin(b)))
        # The lower joints' depth below the home COM: every leg l0 long at home.
        dx, dy = upper[0][0] - lower[0][0], upper[0][1] - lower[0][1]
        depth = math.sqrt(self.l0 ** 2 - dx * dx - dy * dy) - self.z_a
        return upper, [(x, y, -depth) for x, y in lower]

    def _outputs(self):
        if self._out is None:
            x, y, z, roll, pitch, yaw = self.inputs["pose_ref"]
            cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                                      math.cos(yaw), math.sin(yaw))
            rot = ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
                   (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
                   (-sp, cp * sr, cp * cr))
            upper, lower = self._joints()
            length_ref, u = [], []
            for i in range(6):
                a, b = upper[i], lower[i]
                leg = [(x, y, z)[r] + sum(rot[r][c] * a[c] for c in range(3)) - b[r] for r in range(3)]
                l_d = math.sqrt(sum(v * v for v in leg))
                e = l_d - self.inputs["length"][i]
                v = (self.A1 / self.k_q) * (self.K_p * e + self.K_d * self._e_rate[i])
                length_ref.append(l_d)
                u.append(min(max(v, -self.u_max), self.u_max))
            self._out = (u, length_ref)
        return self._out

    def do_step(self, current_time, step_size):
        u, length_ref = self._outputs()
        e = [length_ref[i] - self.inputs["length"][i] for i in range(6)]
        if self._e_last is not None and step_size > 0:
            self._e_rate = [(e[i] - self._e_last[i]) / step_size for i in range(6)]
        self._e_last = e
        self._out = None
        return True

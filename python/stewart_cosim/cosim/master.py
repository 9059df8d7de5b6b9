"""A fixed-step FMI 2.0 co-simulation master on ``fmpy.fmi2.FMU2Slave``.

fmpy loads each FMU and instantiates it (``FMU2Slave``); the stepping loop then calls the
FMU's own ``fmi2GetReal`` / ``fmi2SetReal`` / ``fmi2DoStep`` through ctypes prototypes made
once per instance (instance.py), with value-reference arrays made once and the values
read and written in place, in one preallocated numpy matrix (the *bus*, bus.py: row k
holds every recorded or connected output at t_k): fmpy's Python wrappers cost about
twice as much per set+step+get as the bare calls.

Stepping order (``order="gauss-seidel"``, the default). At each communication point t_k:

1. read the outputs of the components without direct feedthrough (Trajectory: the
   reference at t_k; StewartPlatform: lengths and pressures at t_k);
2. for each component with direct feedthrough (the controller), in the order of their
   connections: set its inputs, read its outputs (``u(t_k)`` from the t_k measurements);
3. set the inputs of the components without feedthrough (the plant's ``u``);
4. ``fmi2DoStep(t_k, h)`` on every component.

So the controller's command at t_k uses the measurement at t_k: no delay beyond the
zero-order hold of ``u`` over [t_k, t_k + h] (an ideal sampled controller with no
computation time). The plant's outputs do not depend on its inputs, so reading them
first is exact.

``order="jacobi"`` is what fmpy's ``simulate_ssp`` and libcosim do: every component
steps from values exchanged at the previous communication point; outputs are read
after the step, before the new inputs are set. The controller's output read at t_k
then still reflects its inputs of t_{k-1}, so the command that reaches the plant over
[t_k, t_k+h] comes from the measurement and reference at t_{k-1}: one step (1 ms) of
extra delay on the loop. Component order does not matter in Jacobi. On the same time
grid this is bit for bit the plain loop (read every output at t_k, set every input, step
every FMU; tests/python/interop/test_third_party_masters.py). TFL under Jacobi stepping is
ill-conditioned (the extra delay drives its loop into valve saturation): masters whose
time grids differ by an ulp (k·h in double, t += h) part by tenths of a millimetre on
TFL; PDFC by 1e-16 m; AFLC by a blip of 4e-11 m (0.145 s into the heave test) that decays
to 1e-16 m.

Initialization: parameters (the SSP's ParameterBindings, then the caller's overrides)
are set in the Instantiated state; in Initialization Mode the values are propagated
along the connections (one Gauss–Seidel pass; for Jacobi the three Jacobi
iterations libcosim makes); then every component leaves Initialization Mode at t0.
"""

from __future__ import annotations

import time as _time

import numpy as np

from .bus import Result, Slot, Link
from .errors import SimulationError, SSPError
from .instance import make_instance, release_libraries
from .ssp import System
from .unzip import remove_unzipped

# ---------------------------------------------------------------------------- master


class Master:
    """Instantiates, wires and steps the components of an SSP system.

    `record`: {component: [variable names]} of outputs (or other readable Real
    variables) to record besides the connected outputs; ``"all_outputs"`` records
    every Real output of every component.
    `parameters`: {component: {name: value}} set after the SSP's ParameterBindings."""

    PROGRESS_EVERY = 250  # steps between progress() calls

    def __init__(
        self,
        system: System,
        step: float = 1e-3,
        order: str = "gauss-seidel",
        record: dict | str | None = "all_outputs",
        parameters: dict | None = None,
    ):
        if order not in ("gauss-seidel", "jacobi"):
            raise ValueError(f"order must be 'gauss-seidel' or 'jacobi', not {order!r}")
        self.system = system
        self.step = float(step)
        self.order = order
        self.parameters = parameters or {}
        for comp in self.parameters:
            if comp not in system.components:
                raise SSPError(f"parameters given for {comp!r}: no such component (components: {', '.join(system.components)})")
        comps = system.components
        # Every output to read: connected ones, then the recorded ones.
        outs: dict[str, list[str]] = {n: [] for n in comps}
        for k in system.connections:
            if k.start_connector not in outs[k.start_element]:
                outs[k.start_element].append(k.start_connector)
        if record == "all_outputs":
            record = {
                n: [v.name for v in c.variables.values() if v.causality == "output" and v.type == "Real"]
                for n, c in comps.items()
            }
        for n, names in (record or {}).items():
            if n not in comps:
                raise SSPError(f"record: no component {n!r}")
            for name in names:
                v = comps[n].variables.get(name)
                if v is None:
                    raise SSPError(f"record: component {n!r} ({comps[n].fmu.name}) has no variable {name!r}")
                if v.type != "Real":
                    raise SSPError(f"record: {n}.{name} is not Real")
                if name not in outs[n]:
                    outs[n].append(name)
        self.outputs = outs

    # -- wiring -----------------------------------------------------------------------

    def _feedthrough_order(self, slots: dict) -> list[str]:
        """The components with direct feedthrough, sources before the components they feed."""
        deps = {n: set() for n, s in slots.items() if s.feedthrough}
        for k in self.system.connections:
            if k.start_element == k.end_element and k.start_element in deps:
                raise SimulationError(f"algebraic loop: {k} feeds a direct-feedthrough component back into itself")
            if k.start_element in deps and k.end_element in deps:
                deps[k.end_element].add(k.start_element)
        ordered = []
        while deps:
            ready = [n for n, d in deps.items() if not d]
            if not ready:
                raise SimulationError(f"algebraic loop among the direct-feedthrough components {', '.join(deps)}")
            for n in ready:
                ordered.append(n)
                del deps[n]
            for d in deps.values():
                d.difference_update(ready)
        return ordered

    def _stepping_order(self, slots: dict) -> list[Slot]:
        """Gauss–Seidel: the components without feedthrough, then those with it in the
        order of their connections. Jacobi: file order."""
        if self.order == "gauss-seidel":
            plain = [s for s in slots.values() if not s.feedthrough]
            return plain + [slots[n] for n in self._feedthrough_order(slots)]
        return list(slots.values())

    def _exchange_calls(self, sequence: list[Slot]) -> list[tuple]:
        """The FMI calls of one exchange, as (call, slot, FMI function name).

        Gauss–Seidel: read the outputs of the components without feedthrough; then each
        feedthrough component in its order: set its inputs, read its outputs; then set
        the inputs of the components without feedthrough. Jacobi: read every output,
        then set every input."""
        if self.order == "gauss-seidel":
            plain = [s for s in sequence if not s.feedthrough]
            through = [s for s in sequence if s.feedthrough]
            calls = [(s.read_outputs, s, "fmi2GetReal") for s in plain if s.outputs]
            for s in through:
                if s.links:
                    calls.append((s.set_inputs, s, "fmi2SetReal"))
                if s.outputs:
                    calls.append((s.read_outputs, s, "fmi2GetReal"))
            calls += [(s.set_inputs, s, "fmi2SetReal") for s in plain if s.links]
        else:
            calls = [(s.read_outputs, s, "fmi2GetReal") for s in sequence if s.outputs]
            calls += [(s.set_inputs, s, "fmi2SetReal") for s in sequence if s.links]
        return calls

    def _lay_out_bus(self, slots: dict, sequence: list[Slot]) -> list[str]:
        """Give each slot its block of columns (in stepping order) and its inputs' links;
        returns the bus's column names, ``component.variable``."""
        columns, column_of = [], {}
        for s in sequence:
            s.first_column = len(columns)
            for name in s.outputs:
                column_of[(s.name, name)] = len(columns)
                columns.append(f"{s.name}.{name}")
        for k in self.system.connections:
            end = slots[k.end_element]
            end.links.append(Link(column_of[(k.start_element, k.start_connector)],
                                  end.instance.comp.variables[k.end_connector].valueReference,
                                  getattr(k, "factor", 1.0), getattr(k, "offset", 0.0)))
        return columns

    # -- running ----------------------------------------------------------------------

    def _time_grid(self, t0: float, t_end: float) -> tuple[list[float], list[float]]:
        """The communication points and step sizes from t0 to t_end.

        In integer nanoseconds, as libcosim keeps it: t_k = (t0 + k·h) ns / 1e9, each step
        h_k = t_{k+1} − t_k in double. (k·0.001 in double drifts by an ulp from the
        correctly rounded k/1000, which an error-controlled integrator or the reference's
        sin(2πft) turns into visible differences between masters.)"""
        h = self.step
        n_steps = int(round((t_end - t0) / h))
        if n_steps < 1 or abs(n_steps * h - (t_end - t0)) > 1e-9 * max(1.0, abs(t_end)):
            raise ValueError(f"the run {t0}..{t_end} s is not a whole number of {h} s steps")
        t0_ns, h_ns = int(round(t0 * 1e9)), int(round(h * 1e9))
        grid = [(t0_ns + k * h_ns) / 1e9 for k in range(n_steps + 1)]
        return grid, [grid[k + 1] - grid[k] for k in range(n_steps)]

    def _set_up(self, slots: dict, t0: float, t_end: float):
        """Parameters (the SSP's bindings, then the caller's), fmi2SetupExperiment, then
        every component into Initialization Mode."""
        for n, s in slots.items():
            inst = s.instance
            values = {k: v for k, (typ, v) in inst.comp.parameters.items()}
            values.update(self.parameters.get(n, {}))
            for name, value in values.items():
                inst.set_value(name, value)
            inst.call("fmi2SetupExperiment", inst.setup_experiment(inst.c, 0, 0.0, t0, 1, t_end))
        for s in slots.values():
            s.instance.call("fmi2EnterInitializationMode", s.instance.enter_initialization_mode(s.instance.c))

    @staticmethod
    def _exchange(calls: list[tuple], k: int):
        """The exchange at communication point k: read outputs and set inputs through bus row k."""
        for call, slot, name in calls:
            status = call(k)
            if status > 1:
                slot.instance.fail(name, status)

    @staticmethod
    def _step_all(sequence: list[Slot], t: float, h: float):
        for slot in sequence:
            if slot.do_step(t, h) > 1:
                slot.instance.fail(f"fmi2DoStep at t = {t:.6g} s")

    def run(self, stop_time: float | None = None, progress=None, start_time: float | None = None,
            timing: bool = False, null_calls: bool = False) -> Result:
        """Simulate from start_time to stop_time; `progress(n_steps_done)` is called every 250 steps.

        `timing`: also measure the time spent inside each component's FMI calls
        (``Result.timing``: seconds per component for get/set and for doStep, and the
        loop's total), at the price of a slower loop.
        `null_calls`: run the very same loop with every FMI call replaced by a C function
        that returns 0 at once (libc ``abs(0)``, same ctypes argument types): what is
        left is the master's own cost per step (Python loop, ctypes marshalling);
        the FMUs are instantiated and initialized but never stepped."""
        system = self.system
        t0 = system.start_time if start_time is None else float(start_time)
        t_end = stop_time if stop_time is not None else system.stop_time
        if t_end is None:
            raise ValueError("no stop time: give one (the SSP has no DefaultExperiment stopTime)")
        grid, steps = self._time_grid(t0, t_end)
        n_steps = len(steps)
        wall0 = _time.perf_counter()
        slots: dict[str, Slot] = {}
        try:
            for n, comp in system.components.items():
                slots[n] = Slot(n, make_instance(comp, n), self.outputs[n])
            sequence = self._stepping_order(slots)
            columns = self._lay_out_bus(slots, sequence)
            calls = self._exchange_calls(sequence)
            bus = np.zeros((n_steps + 1, max(len(columns), 1)))
            for s in slots.values():
                s.bind(bus)
            self._set_up(slots, t0, t_end)
            # Initialization Mode: values propagated along the connections, one
            # Gauss–Seidel pass, or the three Jacobi iterations libcosim makes.
            for _ in range(1 if self.order == "gauss-seidel" else 3):
                self._exchange(calls, 0)
            for s in sequence:
                s.instance.call("fmi2ExitInitializationMode", s.instance.exit_initialization_mode(s.instance.c))

            if null_calls:
                for s in slots.values():
                    s.use_null_calls()
            loop0 = _time.perf_counter()
            if timing:
                self._timing = self._timed_loop(grid, steps, sequence, calls)
            else:
                # The loop: the master's whole per-step overhead.
                every = self.PROGRESS_EVERY
                for k in range(n_steps):
                    self._exchange(calls, k)
                    self._step_all(sequence, grid[k], steps[k])
                    if progress is not None and (k + 1) % every == 0:
                        progress(every)
            loop_time = _time.perf_counter() - loop0
            # The last row: the values at t_end (in Jacobi order, the outputs only).
            self._exchange(calls if self.order == "gauss-seidel" else
                           [c for c in calls if c[2] == "fmi2GetReal"], n_steps)
            if progress is not None and n_steps % self.PROGRESS_EVERY:
                progress(n_steps % self.PROGRESS_EVERY)
            for s in slots.values():
                s.instance.terminate()
            self.logs = {n: list(s.instance.log) for n, s in slots.items()}
        finally:
            for s in slots.values():
                s.instance.free()
        res = Result(np.array(grid), bus[:, :len(columns)], columns, _time.perf_counter() - wall0, self.order)
        res.loop_time = loop_time
        res.timing = self._timing if timing else None
        return res

    def _timed_loop(self, grid, steps, sequence, calls) -> dict:
        """The same loop with a clock around every FMI call (perf_counter_ns costs ~50 ns,
        measured and subtracted); returns the seconds per component."""
        clock = _time.perf_counter_ns
        calib0 = clock()
        for _ in range(10000):
            clock()
        tick = (clock() - calib0) / 10001  # one clock() call
        io = {s.name: 0 for s in sequence}
        step = {s.name: 0 for s in sequence}
        for k in range(len(steps)):
            t, h = grid[k], steps[k]
            for call, slot, name in calls:
                a = clock()
                status = call(k)
                io[slot.name] += clock() - a
                if status > 1:
                    slot.instance.fail(name, status)
            for slot in sequence:
                a = clock()
                status = slot.do_step(t, h)
                step[slot.name] += clock() - a
                if status > 1:
                    slot.instance.fail(f"fmi2DoStep at t = {t:.6g} s")
        corr = tick * len(steps)
        return {
            "io_s": {n: max(v - corr * sum(1 for c in calls if c[1].name == n), 0) * 1e-9 for n, v in io.items()},
            "step_s": {n: max(v - corr, 0) * 1e-9 for n, v in step.items()},
            "calls_per_step": len(calls) + len(sequence),
            "steps": len(steps),
        }


def cleanup():
    """Unload the FMU libraries kept loaded and remove the unzipped FMUs."""
    release_libraries()
    remove_unzipped()

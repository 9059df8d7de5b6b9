"""An implicit integration of the Model Exchange plant, its Jacobian (a) exact, from the FMU's
directional derivatives, and (b) by finite differences (scipy's own): right-hand-side
evaluations, Jacobians, directional-derivative calls, time and the error against a tight
reference, side by side in one run. A benchmark: it prints figures and asserts nothing;
(a) runs only where the FMU declares providesDirectionalDerivative="true" (it says so
otherwise).

    python -m stewart_cosim.experiments.bench_implicit [--duration 0.1] [--rtol 1e-6]

The run: from rest, every valve stepped to --command volts (the platform heaves up through
the friction's breakaway, the chambers' fast modes near 1e4 1/s excited), scipy's
solve_ivp(method="BDF") with atol = rtol × each state's nominal.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

from ..cosim import linear
from .linear_plant import PLANT_FMU


def _run(me: linear.ModelExchange, x0, u, duration, rtol, exact: bool | None):
    from scipy.integrate import solve_ivp

    atol = rtol * me.nominals()
    me.set_inputs(u)
    evals0, calls0 = me.evaluations, me.directional_calls
    jac_calls = 0

    def rhs(t, x):
        me.set_time(t)
        me.set_states(x)
        return me.derivatives()

    def jacobian(t, x):
        nonlocal jac_calls
        jac_calls += 1
        me.set_time(t)
        me.set_states(x)
        unknowns, knowns = me._derivative_vrs, me._state_vrs
        out = np.empty((me.nx, me.nx))
        for j in range(me.nx):
            seed = np.zeros(me.nx)
            seed[j] = 1.0
            out[:, j] = me.directional(unknowns, knowns, seed)
        return out

    t0 = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, duration), x0, method="BDF", rtol=rtol, atol=atol,
                    jac=jacobian if exact else None)
    seconds = time.perf_counter() - t0
    if not sol.success:
        raise RuntimeError(sol.message)
    return dict(x=sol.y[:, -1], rhs=me.evaluations - evals0, directional=me.directional_calls - calls0,
                njev=sol.njev if not exact else jac_calls, nlu=sol.nlu, steps=len(sol.t) - 1, seconds=seconds)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m stewart_cosim.experiments.bench_implicit", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--duration", type=float, default=0.1, help="simulated time in s (default 0.1)")
    p.add_argument("--rtol", type=float, default=1e-6, help="relative tolerance (default 1e-6)")
    p.add_argument("--command", type=float, default=1.0, help="valve step in V, all six legs (default 1)")
    p.add_argument("--fmu", default=str(PLANT_FMU))
    args = p.parse_args(argv)
    with linear.ModelExchange(args.fmu, instance_name="bench_implicit") as me:
        x0 = me.states()
        u = me.inputs()
        for k in range(6):
            u[[v.name for v in me.input_vars].index(f"u[{k + 1}]")] = args.command
        reference = _run(me, x0, u, args.duration, min(args.rtol * 1e-3, 1e-9), exact=False)
        scale = me.nominals()
        runs = {"finite differences": _run(me, x0, u, args.duration, args.rtol, exact=False)}
        if me.provides_directional:
            runs["exact (directional derivatives)"] = _run(me, x0, u, args.duration, args.rtol, exact=True)
        declared = me.provides_directional
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"BDF (scipy solve_ivp) on {os.path.basename(args.fmu)}, Model Exchange, {len(x0)} states: valves "
          f"{args.command:g} V from rest for {args.duration:g} s, rtol {args.rtol:g}, atol = rtol x nominal; "
          f"load average {load:.1f}")
    print(f"{'Jacobian':<34} {'RHS evals':>9} {'Jacobians':>9} {'dir. calls':>10} {'LU':>5} {'steps':>6} "
          f"{'time [s]':>9} {'max error/nominal':>18}")
    for name, r in runs.items():
        error = np.max(np.abs(r["x"] - reference["x"]) / scale)
        print(f"{name:<34} {r['rhs']:>9} {r['njev']:>9} {r['directional']:>10} {r['nlu']:>5} {r['steps']:>6} "
              f"{r['seconds']:>9.3f} {error:>18.2e}")
    if not declared:
        print("exact: not run, the FMU declares providesDirectionalDerivative=\"false\"")
    return 0


if __name__ == "__main__":
    sys.exit(main())

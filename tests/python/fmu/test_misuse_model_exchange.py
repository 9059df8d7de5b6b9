"""The plant's FMI 2.0 Model Exchange interface misused through its C functions, as the FMI 2.0
Co-Simulation suite (test_call_sequence.py, test_values.py, test_fmu_state.py,
test_status_messages.py) misuses Co-Simulation; each case in its own forked process.

FMI 2.0's rule, as the FMU documentation states it: a refused call answers fmi2Error with a
message at that status and changes nothing, so the instance goes on from where it was (and
fmi2Reset gives a fresh run). fmi2SetTime accepts a time past the stop time (fmusim's and
fmpy's CVode evaluate there; docs/INTEROP.md).
"""

from __future__ import annotations

import ctypes
import math
from ctypes import byref, c_char_p, c_double, c_int, c_size_t, c_uint8, c_void_p

import pytest

import misuse_harness as m
from misuse_harness import ERROR, OK, WARNING, EventInfo2, Me2, doubles, isolated, vrs

_LIB = {}


@pytest.fixture
def lib(tmp_path_factory):
    path = m.h.FMU_DIR / "StewartPlatform.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {m.h.RUN_SETUP}", pytrace=False)
    if "lib" not in _LIB:
        _LIB["lib"] = m.Library(path, tmp_path_factory.mktemp("fmu2me"), m.PROTOTYPES2_ME)
    return _LIB["lib"]


def run_all(cases: dict):
    failures = []
    for label, case in cases.items():
        try:
            isolated(case)
        except AssertionError as e:
            failures.append(f"--- {label}:\n{e}")
    assert not failures, "\n".join(failures)


def go_to(me: Me2, phase: str):
    if phase == "Instantiated":
        return
    assert me.setup() == OK
    assert me.call("fmi2EnterInitializationMode") == OK, me.log
    if phase == "Initialization":
        return
    assert me.call("fmi2ExitInitializationMode") <= WARNING, me.log
    if phase in ("ContinuousTime", "Terminated"):
        assert me.call("fmi2EnterContinuousTimeMode") == OK, me.log
    if phase == "Terminated":
        assert me.call("fmi2Terminate") == OK, me.log


def states(me: Me2) -> list[float]:
    out = (c_double * me.nx())()
    assert me.call("fmi2GetContinuousStates", out, me.nx()) <= WARNING, me.log[-2:]
    return list(out)


def derivatives(me: Me2) -> list[float]:
    out = (c_double * me.nx())()
    assert me.call("fmi2GetDerivatives", out, me.nx()) <= WARNING, me.log[-2:]
    return list(out)


def survives(me: Me2):
    """fmi2Reset, then a fresh run evaluates."""
    assert me.call("fmi2Reset") == OK, me.log[-2:]
    me.initialize()
    me.advance()
    me.free()


def _calls(me: Me2):
    flags = [c_int(), c_int()]
    nx = me.nx()
    return {
        "fmi2SetTime": (me.time + 1e-3,),
        "fmi2EnterContinuousTimeMode": (),
        "fmi2EnterEventMode": (),
        "fmi2SetContinuousStates": (doubles([0.0] * nx), nx),
        "fmi2CompletedIntegratorStep": (1, byref(flags[0]), byref(flags[1])),
        "fmi2NewDiscreteStates": (byref(EventInfo2()),),
        "fmi2GetDerivatives": ((c_double * nx)(), nx),
        "fmi2Terminate": (),
        "fmi2ExitInitializationMode": (),
        "fmi2EnterInitializationMode": (),
        "fmi2SetupExperiment": (0, 0.0, 0.0, 0, 0.0),
        "fmi2DoStep": (0.0, 1e-3, 1),
        "fmi2GetRealStatus": (2, byref(c_double())),
    }


ILLEGAL = (
    [("fmi2SetTime", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi2EnterContinuousTimeMode", p) for p in ("Instantiated", "Initialization", "ContinuousTime", "Terminated")]
    + [("fmi2SetContinuousStates", p) for p in ("Instantiated", "Initialization", "Event", "Terminated")]
    + [("fmi2CompletedIntegratorStep", p) for p in ("Instantiated", "Initialization", "Event", "Terminated")]
    + [("fmi2NewDiscreteStates", p) for p in ("Instantiated", "Initialization", "ContinuousTime", "Terminated")]
    + [("fmi2EnterEventMode", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi2GetDerivatives", "Instantiated")]
    + [("fmi2Terminate", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi2ExitInitializationMode", p) for p in ("Instantiated", "Event", "ContinuousTime")]
    + [("fmi2EnterInitializationMode", p) for p in ("Initialization", "Event", "Terminated")]
    + [("fmi2SetupExperiment", p) for p in ("Initialization", "Event", "ContinuousTime")]
    + [("fmi2DoStep", p) for p in ("Event", "ContinuousTime")]
    + [("fmi2GetRealStatus", p) for p in ("Event", "ContinuousTime")]
)


def test_illegal_calls_are_refused_and_the_instance_goes_on(lib):
    def case(function, phase):
        me = Me2(lib)
        go_to(me, phase)
        if phase == "ContinuousTime":
            before = (states(me), derivatives(me))
        mark = len(me.log)
        # The status getters share FMI 2.0's family name in messages.
        named = "fmi2GetXXXStatus" if function == "fmi2GetRealStatus" else function
        me.refused(me.call(function, *_calls(me)[function]), mark, named + ":")
        assert not [t for t in me.since(mark) if "fmi3" in t]
        if phase == "ContinuousTime":
            # Nothing changed, and the instance goes on (FMI 2.0: no error state for a refused call).
            assert (states(me), derivatives(me)) == before
            me.advance()
        survives(me)

    run_all({f"{f} in {p}": (lambda f=f, p=p: case(f, p)) for f, p in ILLEGAL})


def test_a_co_simulation_instance_refuses_every_model_exchange_function(lib):
    def case():
        cs = Me2(lib, name=b"cs", fmu_type=1)
        assert cs.setup() == OK and cs.call("fmi2EnterInitializationMode") == OK
        assert cs.call("fmi2ExitInitializationMode") <= WARNING
        nx = lib.md.numberOfContinuousStates
        flags = [c_int(), c_int()]
        for function, args in (("fmi2SetTime", (0.0,)), ("fmi2EnterEventMode", ()), ("fmi2EnterContinuousTimeMode", ()),
                               ("fmi2NewDiscreteStates", (byref(EventInfo2()),)),
                               ("fmi2CompletedIntegratorStep", (1, byref(flags[0]), byref(flags[1]))),
                               ("fmi2SetContinuousStates", (doubles([0.0] * nx), nx)),
                               ("fmi2GetDerivatives", ((c_double * nx)(), nx)),
                               ("fmi2GetContinuousStates", ((c_double * nx)(), nx)),
                               ("fmi2GetNominalsOfContinuousStates", ((c_double * nx)(), nx)),
                               ("fmi2GetEventIndicators", (None, 0))):
            mark = len(cs.log)
            cs.refused(cs.call(function, *args), mark, function + ":", "not a function of Co-Simulation")
        # The refusals changed nothing: the instance steps.
        assert cs.call("fmi2DoStep", 0.0, 1e-3, 1) == OK
        cs.free()

    isolated(case)


def test_null_pointers_are_refused_with_a_message(lib):
    nx = lib.md.numberOfContinuousStates
    u = vrs([lib.vr("u[1]")])

    def case(function, args, phase="ContinuousTime"):
        me = Me2(lib)
        go_to(me, phase)
        mark = len(me.log)
        me.refused(me.call(function, *args), mark, function, "null")
        survives(me)

    flag = c_int()
    cases = {
        "fmi2GetReal vr NULL": ("fmi2GetReal", (None, 1, (c_double * 1)())),
        "fmi2GetReal value NULL": ("fmi2GetReal", (u, 1, None)),
        "fmi2SetReal value NULL": ("fmi2SetReal", (u, 1, None)),
        "fmi2GetContinuousStates NULL": ("fmi2GetContinuousStates", (None, nx)),
        "fmi2GetDerivatives NULL": ("fmi2GetDerivatives", (None, nx)),
        "fmi2GetNominalsOfContinuousStates NULL": ("fmi2GetNominalsOfContinuousStates", (None, nx)),
        "fmi2SetContinuousStates NULL": ("fmi2SetContinuousStates", (None, nx)),
        "fmi2GetEventIndicators NULL, n = 1": ("fmi2GetEventIndicators", (None, 1)),
        "fmi2CompletedIntegratorStep enterEventMode NULL": ("fmi2CompletedIntegratorStep", (1, None, byref(flag))),
        "fmi2CompletedIntegratorStep terminateSimulation NULL": ("fmi2CompletedIntegratorStep", (1, byref(flag), None)),
        "fmi2GetFMUstate NULL": ("fmi2GetFMUstate", (None,)),
        "fmi2SetFMUstate NULL": ("fmi2SetFMUstate", (None,)),
        "fmi2SerializedFMUstateSize NULL": ("fmi2SerializedFMUstateSize", (None, byref(c_size_t()))),
        "fmi2DeSerializeFMUstate NULL": ("fmi2DeSerializeFMUstate", (None, 16, byref(c_void_p()))),
        "fmi2SetDebugLogging NULL": ("fmi2SetDebugLogging", (1, 2, None)),
    }
    run = {label: (lambda f=f, a=a: case(f, a)) for label, (f, a) in cases.items()}
    run["fmi2NewDiscreteStates NULL"] = lambda: case("fmi2NewDiscreteStates", (None,), "Event")

    def null_instance():
        me = Me2.__new__(Me2)
        me.lib, me.time = lib, 0.0
        for name, args in _calls(me).items():
            assert lib.fn[name](None, *args) == ERROR, name
        for name, args in (("fmi2GetContinuousStates", ((c_double * nx)(), nx)),
                           ("fmi2GetNominalsOfContinuousStates", ((c_double * nx)(), nx)),
                           ("fmi2GetEventIndicators", (None, 0)), ("fmi2Reset", ())):
            assert lib.fn[name](None, *args) == ERROR, name
        lib.fn["fmi2FreeInstance"](None)

    run["a NULL instance, every Model Exchange function"] = null_instance
    run_all(run)


def test_bad_values_are_refused_and_store_nothing(lib):
    nx = lib.md.numberOfContinuousStates
    u1 = lib.variables["u[1]"]
    cases = {}

    def set_time(x, words):
        me = Me2(lib)
        me.initialize()
        before = derivatives(me)
        mark = len(me.log)
        me.refused(me.call("fmi2SetTime", x), mark, "fmi2SetTime", *words)
        assert derivatives(me) == before, "the time did not change"
        survives(me)

    cases["SetTime NaN"] = lambda: set_time(math.nan, ("not finite",))
    cases["SetTime inf"] = lambda: set_time(math.inf, ("not finite",))
    cases["SetTime -inf"] = lambda: set_time(-math.inf, ("not finite",))

    def bad_state(k, x):
        me = Me2(lib)
        me.initialize()
        before = states(me)
        bad = list(before)
        bad[k] = x
        mark = len(me.log)
        me.refused(me.call("fmi2SetContinuousStates", doubles(bad), nx), mark, "fmi2SetContinuousStates", "finite",
                   "nothing was set")
        assert states(me) == before
        me.advance()
        survives(me)

    for k, x in ((0, math.nan), (15, math.inf), (36, -math.inf)):
        cases[f"state {k + 1} = {x}"] = lambda k=k, x=x: bad_state(k, x)

    def bad_input(x, words):
        me = Me2(lib)
        me.initialize()
        before = derivatives(me)
        mark = len(me.log)
        me.refused(me.call("fmi2SetReal", vrs([u1.valueReference]), 1, doubles([x])), mark, "fmi2SetReal:", *words)
        assert derivatives(me) == before
        survives(me)

    cases["u[1] NaN in Continuous-Time Mode"] = lambda: bad_input(math.nan, ("finite",))
    cases["u[1] above its maximum"] = lambda: bad_input(float(u1.max) * 2 + 1, ("maximum",))

    def fixed_parameter(phase):
        me = Me2(lib)
        go_to(me, phase)
        p = next(v for v in lib.md.modelVariables if v.causality == "parameter" and v.variability == "fixed"
                 and v.type == "Real")
        mark = len(me.log)
        me.refused(me.call("fmi2SetReal", vrs([p.valueReference]), 1, doubles([float(p.start)])), mark, "cannot be set")
        survives(me)

    cases["a fixed parameter in Event Mode"] = lambda: fixed_parameter("Event")
    cases["a fixed parameter in Continuous-Time Mode"] = lambda: fixed_parameter("ContinuousTime")

    def experiment(start, stop_defined, stop, tolerance_defined, tolerance, words):
        me = Me2(lib)
        mark = len(me.log)
        me.refused(me.call("fmi2SetupExperiment", tolerance_defined, tolerance, start, stop_defined, stop), mark,
                   "fmi2SetupExperiment", *words)
        survives(me)

    cases["start NaN"] = lambda: experiment(math.nan, 0, 0.0, 0, 0.0, ("start time",))
    cases["stop before start"] = lambda: experiment(1.0, 1, 0.5, 0, 0.0, ("stop time",))
    cases["tolerance 0"] = lambda: experiment(0.0, 0, 0.0, 1, 0.0, ("tolerance",))

    def past_the_stop_time():
        me = Me2(lib)
        me.initialize(stop=0.01)
        for t in (0.005, 0.02, 0.5, 0.008):  # CVode's overshoot, then back within the interval
            assert me.call("fmi2SetTime", t) == OK, me.log[-2:]
            assert all(math.isfinite(x) for x in derivatives(me))
        me.free()

    cases["fmi2SetTime past the stop time and back"] = past_the_stop_time
    run_all(cases)


def test_wrong_sizes_are_refused(lib):
    nx = lib.md.numberOfContinuousStates

    def case(function, n, words):
        me = Me2(lib)
        me.initialize()
        buffer = (c_double * (nx + 1))(*([1.0] * (nx + 1)))
        before = states(me)
        mark = len(me.log)
        me.refused(me.call(function, buffer, n), mark, function, *words)
        assert states(me) == before
        survives(me)

    cases = {}
    for function in ("fmi2GetContinuousStates", "fmi2GetDerivatives", "fmi2GetNominalsOfContinuousStates",
                     "fmi2SetContinuousStates"):
        for n in (nx - 1, nx + 1, 0):
            cases[f"{function} n = {n}"] = lambda f=function, n=n: case(f, n, ("the model has",))
    cases["fmi2GetEventIndicators n = 1"] = lambda: case("fmi2GetEventIndicators", 1, ("the model has none",))

    def no_event_indicators():
        me = Me2(lib)
        me.initialize()
        assert me.call("fmi2GetEventIndicators", None, 0) == OK
        me.free()

    cases["fmi2GetEventIndicators n = 0"] = no_event_indicators
    run_all(cases)


def test_instantiation_refusals_and_what_is_accepted(lib):
    cases = {}

    def refused(words, **kwargs):
        me = Me2(lib, **kwargs)
        assert not me.c, "an instance was made"
        assert any(s == ERROR and all(w.lower() in t.lower() for w in words) for s, t in me.log), (words, list(me.log))
        good = Me2(lib)
        good.initialize()
        good.advance()
        good.free()

    cases["wrong GUID"] = lambda: refused(("GUID", "does not match"), guid=b"{00000000-1111-2222-3333-444444444444}")
    cases["the FMI 3.0 token as GUID"] = lambda: refused(("GUID",), guid=_token3())
    cases["empty name"] = lambda: refused(("instanceName",), name=b"")
    cases["NULL name"] = lambda: refused(("instanceName",), name=None)
    cases["white space name"] = lambda: refused(("instanceName", "white space"), name=b"  \t ")
    cases["fmuType 7"] = lambda: refused(("fmuType 7", "neither"), fmu_type=7)

    def null_functions():
        c = lib.fn["fmi2Instantiate"](b"x", 0, lib.md.guid.encode(), None, None, 0, 0)
        assert not c

    def accepted(resource):
        me = Me2(lib, resource=resource)
        assert me.c, list(me.log)
        me.initialize()
        me.advance()
        me.free()

    cases["NULL callbacks"] = null_functions
    cases["a resource location that does not exist"] = lambda: accepted(b"file:///no/such/place/")
    cases["a resource location that is not a URI"] = lambda: accepted(b"\x01 not a URI")
    cases["a NULL resource location"] = lambda: accepted(None)
    run_all(cases)


def _token3() -> bytes:
    from fmpy import read_model_description

    path = m.FMU3_DIR / "StewartPlatform.fmu"
    return read_model_description(str(path)).instantiationToken.encode() if path.is_file() else b"{fmi3-token-missing}"


def test_after_terminate_values_are_read_and_nothing_advances(lib):
    def case():
        me = Me2(lib)
        me.initialize()
        me.advance()
        x, dx = states(me), derivatives(me)
        assert me.call("fmi2Terminate") == OK
        assert states(me) == x and derivatives(me) == dx, "the last values stay readable"
        for function, args in (("fmi2SetTime", (1.0,)), ("fmi2SetContinuousStates", (doubles(x), me.nx())),
                               ("fmi2EnterEventMode", ())):
            mark = len(me.log)
            me.refused(me.call(function, *args), mark, function, "Terminated")
        survives(me)

    isolated(case)


def test_fmu_state_misuse_is_refused_and_a_state_restores_the_continuous_states(lib):
    cases = {}

    def with_state(body):
        def case():
            me = Me2(lib)
            me.initialize()
            assert me.call("fmi2SetReal", vrs([lib.vr("u[1]")]), 1, doubles([2.0])) == OK
            me.advance()
            state = c_void_p()
            assert me.call("fmi2GetFMUstate", byref(state)) == OK and state.value
            body(me, state)
            me.free()

        return case

    def restores(me, state):
        x, dx, t = states(me), derivatives(me), me.time
        bumped = [v * (1 + 1e-3) + 1e-6 for v in x]
        assert me.call("fmi2SetContinuousStates", doubles(bumped), me.nx()) == OK
        assert me.call("fmi2SetTime", t + 0.1) == OK
        assert derivatives(me) != dx
        assert me.call("fmi2SetFMUstate", state) == OK
        assert states(me) == x and derivatives(me) == dx

    def foreign(me, state):
        fake = (ctypes.c_uint64 * 8)()
        for function, args in (("fmi2SetFMUstate", (ctypes.addressof(fake),)),
                               ("fmi2FreeFMUstate", (byref(c_void_p(ctypes.addressof(fake))),)),
                               ("fmi2SerializedFMUstateSize", (ctypes.addressof(fake), byref(c_size_t())))):
            mark = len(me.log)
            me.refused(me.call(function, *args), mark, function, "not made by this instance")
        me.advance()

    def double_free(me, state):
        copy = c_void_p(state.value)
        assert me.call("fmi2FreeFMUstate", byref(state)) == OK and not state.value
        assert me.call("fmi2FreeFMUstate", byref(state)) == OK, "freeing NULL is a no-op"
        for function, args in (("fmi2FreeFMUstate", (byref(copy),)), ("fmi2SetFMUstate", (copy,))):
            mark = len(me.log)
            me.refused(me.call(function, *args), mark, function, "freed")
        me.advance()

    def serialized(me, state):
        size = c_size_t()
        assert me.call("fmi2SerializedFMUstateSize", state, byref(size)) == OK
        data = (c_uint8 * size.value)()
        mark = len(me.log)
        me.refused(me.call("fmi2SerializeFMUstate", state, data, size.value - 1), mark, "smaller")
        assert me.call("fmi2SerializeFMUstate", state, data, size.value) == OK
        raw = bytes(data)
        for label, bad in (("garbage", b"x" * 40), ("truncated", raw[:-1]), ("bit flip", raw[:30] + bytes([raw[30] ^ 4]) + raw[31:])):
            buf = (c_uint8 * len(bad)).from_buffer_copy(bad)
            mark = len(me.log)
            me.refused(me.call("fmi2DeSerializeFMUstate", buf, len(bad), byref(c_void_p())), mark, "fmi2DeSerializeFMUstate")
        # Into a Co-Simulation instance of the same FMU: refused, naming both interface types.
        cs = Me2(lib, name=b"cs", fmu_type=1)
        buf = (c_uint8 * len(raw)).from_buffer_copy(raw)
        mark = len(cs.log)
        cs.refused(cs.call("fmi2DeSerializeFMUstate", buf, len(raw), byref(c_void_p())), mark, "Model Exchange",
                   "Co-Simulation")
        cs.free()
        restored = c_void_p()
        assert me.call("fmi2DeSerializeFMUstate", buf, len(raw), byref(restored)) == OK
        assert me.call("fmi2SetFMUstate", restored) == OK
        me.advance()

    cases["a state restores the continuous states and time"] = with_state(restores)
    cases["a foreign pointer"] = with_state(foreign)
    cases["a freed state, freed again"] = with_state(double_free)
    cases["serialized: short buffer, corrupted bytes, the other interface"] = with_state(serialized)
    run_all(cases)


def test_log_categories(lib):
    def case():
        me = Me2(lib)
        names = [c.name for c in lib.md.logCategories]

        def debug(on, cats):
            arr = (c_char_p * max(len(cats), 1))(*cats)
            return me.call("fmi2SetDebugLogging", on, len(cats), arr)

        for name in names:
            assert debug(1, [name.encode()]) == OK
        mark = len(me.log)
        me.refused(debug(1, [b"noSuchCategory"]), mark, "fmi2SetDebugLogging", "noSuchCategory")
        mark = len(me.log)
        me.refused(debug(1, [None]), mark, "fmi2SetDebugLogging", "unknown log category")
        me.initialize()
        me.advance()
        me.free()

    isolated(case)

"""The FMI 3.0 FMUs misused through their C functions, as test_call_sequence.py,
test_values.py, test_fmu_state.py and test_status_messages.py misuse the FMI 2.0
Co-Simulation ones: every FMU as Co-Simulation, the plant also as Model Exchange, each case
in its own forked process (a crash fails that case, naming the signal).

Each refusal must be fmi3Error with a message at that status naming the function (no FMI 2.0
name in it); a refused value must be stored nowhere; after an fmi3Error only a state restore,
fmi3Reset or fmi3FreeInstance goes on (FMI 3.0, section 2.2.3), and after fmi3Reset the
instance runs again.
"""

from __future__ import annotations

import ctypes
import math
from ctypes import byref, c_bool, c_char_p, c_double, c_size_t, c_uint8, c_void_p

import pytest

import misuse_harness as m
from misuse_harness import ERROR, OK, WARNING, Fmu3, doubles, isolated, vrs, works_again

IDS = [f"{n}-{k}" for n, k in m.TARGETS3]
_LIBS: dict = {}


@pytest.fixture(params=m.TARGETS3, ids=IDS)
def target(request, tmp_path_factory):
    name, kind = request.param
    path = m.FMU3_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {m.h.RUN_SETUP}", pytrace=False)
    if path not in _LIBS:
        _LIBS[path] = m.Library(path, tmp_path_factory.mktemp("fmu3"), m.PROTOTYPES3)
    return _LIBS[path], kind


def run_all(cases: dict, *args):
    """Every case in its own process; all failures reported together."""
    failures = []
    for label, case in cases.items():
        try:
            isolated(case, *args)
        except AssertionError as e:
            failures.append(f"--- {label}:\n{e}")
    assert not failures, "\n".join(failures)


FMI2_WORDS = ("fmi2", "XXX", "state StepComplete", "state StepFailed", "state EventMode", "state ContinuousTimeMode",
              "state InitializationMode", "a Real", "an Integer")


def expect_refused(fmu: Fmu3, status: int, mark: int, function: str, *words: str):
    """Refused with fmi3Error, the message naming `function` and `words`, and no FMI 2.0
    function, state or type name in any message since `mark`."""
    fmu.refused(status, mark, function, *words)
    assert not [t for t in fmu.since(mark) if any(w in t for w in FMI2_WORDS)], fmu.since(mark)


def first(lib, causality, variability=None, scalar=True, type_="Float64"):
    for v in lib.md.modelVariables:
        if v.type == type_ and v.causality == causality and (variability is None or v.variability == variability):
            if not scalar or not v.dimensions:
                return v
    return None


def go_to(fmu: Fmu3, phase: str):
    if phase == "Instantiated":
        return
    assert fmu.enter_init() == OK, fmu.log
    if phase == "Initialization":
        return
    assert fmu.exit_init() <= WARNING, fmu.log
    if phase == "ContinuousTime":
        assert fmu.call("fmi3EnterContinuousTimeMode") == OK, fmu.log
    if phase == "Terminated":
        assert fmu.call("fmi3Terminate") == OK, fmu.log


def nx_args(fmu):
    n = max(fmu.nx(), 1)
    return (c_double * n)(), fmu.nx()


# One call each, by name: (arguments for the instance `f`).
def _calls():
    b = [c_bool() for _ in range(6)]
    t = c_double()
    n = c_size_t()
    return {
        "fmi3DoStep": lambda f: (f.time, 1e-3, True, byref(b[0]), byref(b[1]), byref(b[2]), byref(t)),
        "fmi3EnterInitializationMode": lambda f: (False, 0.0, 0.0, False, 0.0),
        "fmi3ExitInitializationMode": lambda f: (),
        "fmi3Terminate": lambda f: (),
        "fmi3EnterEventMode": lambda f: (),
        "fmi3EnterStepMode": lambda f: (),
        "fmi3EnterContinuousTimeMode": lambda f: (),
        "fmi3SetTime": lambda f: (f.time + 1e-3,),
        "fmi3SetContinuousStates": lambda f: (doubles([0.0] * max(f.nx(), 1)), f.nx()),
        "fmi3GetContinuousStateDerivatives": lambda f: nx_args(f),
        "fmi3GetContinuousStates": lambda f: nx_args(f),
        "fmi3GetNominalsOfContinuousStates": lambda f: nx_args(f),
        "fmi3GetEventIndicators": lambda f: ((c_double * 1)(), 0),
        "fmi3CompletedIntegratorStep": lambda f: (True, byref(b[0]), byref(b[1])),
        "fmi3UpdateDiscreteStates": lambda f: tuple(byref(x) for x in b[:5]) + (byref(t),),
        "fmi3GetNumberOfContinuousStates": lambda f: (byref(n),),
        "fmi3GetNumberOfEventIndicators": lambda f: (byref(n),),
    }


ME_ONLY = ["fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives", "fmi3GetContinuousStates",
           "fmi3GetNominalsOfContinuousStates", "fmi3GetEventIndicators", "fmi3CompletedIntegratorStep",
           "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode", "fmi3GetNumberOfContinuousStates",
           "fmi3GetNumberOfEventIndicators", "fmi3EnterEventMode"]

ILLEGAL = {
    "cs": [("fmi3DoStep", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi3ExitInitializationMode", p) for p in ("Instantiated", "Step", "Terminated")]
    + [("fmi3EnterInitializationMode", p) for p in ("Initialization", "Step", "Terminated")]
    + [("fmi3Terminate", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi3EnterStepMode", "Step")]
    + [(f, "Step") for f in ME_ONLY],
    "me": [("fmi3DoStep", p) for p in ("Event", "ContinuousTime")]
    + [("fmi3EnterStepMode", "Event")]
    + [("fmi3SetTime", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi3EnterContinuousTimeMode", p) for p in ("Instantiated", "Initialization", "ContinuousTime", "Terminated")]
    + [("fmi3SetContinuousStates", p) for p in ("Instantiated", "Initialization", "Event", "Terminated")]
    + [("fmi3CompletedIntegratorStep", p) for p in ("Instantiated", "Initialization", "Event", "Terminated")]
    + [("fmi3UpdateDiscreteStates", p) for p in ("Instantiated", "Initialization", "ContinuousTime", "Terminated")]
    + [("fmi3EnterEventMode", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi3GetContinuousStateDerivatives", "Instantiated")]
    + [("fmi3Terminate", p) for p in ("Instantiated", "Initialization", "Terminated")]
    + [("fmi3ExitInitializationMode", p) for p in ("Instantiated", "Event", "ContinuousTime")]
    + [("fmi3EnterInitializationMode", p) for p in ("Initialization", "Event", "Terminated")],
}


PHASE_NAMES = {"Instantiated": "Instantiated", "Initialization": "Initialization Mode", "Step": "Step Mode",
               "Event": "Event Mode", "ContinuousTime": "Continuous-Time Mode", "Terminated": "Terminated"}


def _why(kind, function, phase):
    """What the refusal must say: the other interface's function, or the state by FMI 3.0's name."""
    if kind == "cs" and function in ME_ONLY:
        return "not a function of Co-Simulation"
    if kind == "me" and function in ("fmi3DoStep", "fmi3EnterStepMode"):
        return "not a function of Model Exchange"
    if function == "fmi3EnterStepMode":
        return "in Step Mode after fmi3ExitInitializationMode"
    return f"illegal call in state {PHASE_NAMES[phase]}"


def _illegal_call(lib, kind, function, phase):
    fmu = Fmu3(lib, kind)
    go_to(fmu, phase)
    mark = len(fmu.log)
    status = fmu.call(function, *_calls()[function](fmu))
    expect_refused(fmu, status, mark, function + ":", _why(kind, function, phase))
    # FMI 3.0, 2.2.3: after the fmi3Error the simulation cannot be continued.
    vr = first(lib, "output", scalar=False).valueReference
    out = (c_double * fmu._count(vr))()
    mark = len(fmu.log)
    status = fmu.call("fmi3GetFloat64", vrs([vr]), 1, out, fmu._count(vr))
    expect_refused(fmu, status, mark, "fmi3GetFloat64", "after an fmi3Error")
    works_again(fmu)
    fmu.free()


def test_illegal_calls_for_the_state_are_refused_and_reset_recovers(target):
    lib, kind = target
    cases = {f"{f} in {p}": (lambda f=f, p=p: _illegal_call(lib, kind, f, p)) for f, p in ILLEGAL[kind]}
    run_all(cases)


def test_a_get_in_instantiated_reads_the_start_values(target):
    lib, kind = target

    def case():
        fmu = Fmu3(lib, kind)
        for v in lib.md.modelVariables:
            if v.type != "Float64" or v.causality == "independent" or v.start is None:
                continue
            status, values = fmu.get64([v.valueReference])
            assert status == OK, (v.name, fmu.log[-2:])
            assert values == [float(x) for x in str(v.start).split()], v.name
        fmu.free()

    isolated(case)


def _null(lib, kind, phase, function, *args):
    fmu = Fmu3(lib, kind)
    go_to(fmu, phase)
    mark = len(fmu.log)
    status = fmu.call(function, *args)
    expect_refused(fmu, status, mark, function, "null")
    works_again(fmu)
    fmu.free()


def test_null_pointers_are_refused_with_a_message(target):
    lib, kind = target
    run = "Step" if kind == "cs" else "ContinuousTime"
    one = vrs([first(lib, "parameter").valueReference])
    out = (c_double * 1)()
    b = c_bool()
    cases = {
        "fmi3GetFloat64 vr NULL": ("fmi3GetFloat64", None, 1, out, 1),
        "fmi3GetFloat64 values NULL": ("fmi3GetFloat64", one, 1, None, 1),
        "fmi3SetFloat64 vr NULL": ("fmi3SetFloat64", None, 1, out, 1),
        "fmi3SetFloat64 values NULL": ("fmi3SetFloat64", one, 1, None, 1),
        "fmi3GetInt32 values NULL": ("fmi3GetInt32", one, 1, None, 1),
        "fmi3SetInt32 vr NULL": ("fmi3SetInt32", None, 1, None, 1),
        "fmi3GetBoolean values NULL": ("fmi3GetBoolean", one, 1, None, 1),
        "fmi3GetString values NULL": ("fmi3GetString", one, 1, None, 1),
        "fmi3SetString values NULL": ("fmi3SetString", one, 1, None, 1),
        "fmi3GetFMUState NULL": ("fmi3GetFMUState", None),
        "fmi3SetFMUState NULL": ("fmi3SetFMUState", None),
        "fmi3SerializedFMUStateSize state NULL": ("fmi3SerializedFMUStateSize", None, byref(c_size_t())),
        "fmi3SerializedFMUStateSize size NULL": ("fmi3SerializedFMUStateSize", None, None),
        "fmi3SerializeFMUState state NULL": ("fmi3SerializeFMUState", None, (c_uint8 * 8)(), 8),
        "fmi3DeserializeFMUState bytes NULL": ("fmi3DeserializeFMUState", None, 16, byref(c_void_p())),
        "fmi3DeserializeFMUState state NULL": ("fmi3DeserializeFMUState", (c_uint8 * 16)(), 16, None),
        "fmi3SetDebugLogging categories NULL": ("fmi3SetDebugLogging", True, 2, None),
    }
    if kind == "cs":
        t = c_double()
        for k in range(4):
            flags = [byref(c_bool()) for _ in range(3)] + [byref(t)]
            flags[k] = None
            cases[f"fmi3DoStep out-argument {k + 1} NULL"] = ("fmi3DoStep", 0.0, 1e-3, True, *flags)
    else:
        nx = lib.md.numberOfContinuousStates
        cases.update({
            "fmi3GetContinuousStates NULL": ("fmi3GetContinuousStates", None, nx),
            "fmi3GetContinuousStateDerivatives NULL": ("fmi3GetContinuousStateDerivatives", None, nx),
            "fmi3GetNominalsOfContinuousStates NULL": ("fmi3GetNominalsOfContinuousStates", None, nx),
            "fmi3SetContinuousStates NULL": ("fmi3SetContinuousStates", None, nx),
            "fmi3GetNumberOfContinuousStates NULL": ("fmi3GetNumberOfContinuousStates", None),
            "fmi3GetNumberOfEventIndicators NULL": ("fmi3GetNumberOfEventIndicators", None),
            "fmi3CompletedIntegratorStep NULL": ("fmi3CompletedIntegratorStep", True, None, byref(b)),
        })
    run_all({label: (lambda a=args: _null(lib, kind, run, *a)) for label, args in cases.items()})

    # Where a NULL array of no elements is fine, and freeing no state is a no-op.
    def empty_arrays():
        fmu = Fmu3(lib, kind)
        fmu.initialize()
        assert fmu.call("fmi3GetFloat64", None, 0, None, 0) == OK
        assert fmu.call("fmi3SetFloat64", None, 0, None, 0) == OK
        assert fmu.call("fmi3FreeFMUState", None) == OK
        assert fmu.call("fmi3FreeFMUState", byref(c_void_p())) == OK
        fmu.advance()
        fmu.free()

    isolated(empty_arrays)


def test_a_null_instance_is_refused_by_every_function(target):
    lib, _ = target

    def case():
        calls = _calls()
        fake = Fmu3.__new__(Fmu3)
        fake.time, fake.kind = 0.0, "cs"
        fake.lib = lib
        for name, args in calls.items():
            assert lib.fn[name](None, *args(fake)) == ERROR, name
        for name, args in {
            "fmi3Reset": (), "fmi3GetFloat64": (None, 0, None, 0), "fmi3SetFloat64": (None, 0, None, 0),
            "fmi3GetFMUState": (byref(c_void_p()),), "fmi3SetDebugLogging": (True, 0, None),
            "fmi3EnterConfigurationMode": (),
        }.items():
            assert lib.fn[name](None, *args) == ERROR, name
        lib.fn["fmi3FreeInstance"](None)

    isolated(case)


def test_wrong_value_references_are_refused_and_store_nothing(target):
    lib, kind = target
    unknown = max(v.valueReference for v in lib.md.modelVariables) + 1000
    real = first(lib, "parameter")
    time = first(lib, "independent")

    def case():
        fmu = Fmu3(lib, kind)
        fmu.initialize()
        for function, array in (("fmi3GetFloat64", c_double), ("fmi3GetInt32", ctypes.c_int32), ("fmi3GetBoolean", c_bool),
                                ("fmi3SetFloat64", c_double), ("fmi3SetInt32", ctypes.c_int32), ("fmi3SetBoolean", c_bool)):
            for vr, words in ((unknown, ("unknown value reference",)), (0xFFFFFFFF, ("unknown value reference",))):
                mark = len(fmu.log)
                expect_refused(fmu, fmu.call(function, vrs([vr]), 1, (array * 1)(), 1), mark, function, *words)
                assert fmu.reset() == OK
                fmu.initialize()
        # A Float64 variable through another type's function names both types.
        for function, array, name in (("fmi3GetInt32", ctypes.c_int32, "Int32"), ("fmi3GetBoolean", c_bool, "Boolean")):
            mark = len(fmu.log)
            status = fmu.call(function, vrs([real.valueReference]), 1, (array * 1)(), 1)
            expect_refused(fmu, status, mark, function, "Float64", name)
            assert fmu.reset() == OK
            fmu.initialize()
        # time is read, never set.
        status, values = fmu.get64([time.valueReference])
        assert status == OK and values == [fmu.time]
        mark = len(fmu.log)
        expect_refused(fmu, fmu.set64([time.valueReference], [5.0]), mark, "fmi3SetFloat64", "independent")
        assert fmu.reset() == OK
        # Types the FMU has no variables of: no value reference is fine, any is refused.
        assert fmu.call("fmi3GetFloat32", None, 0, None, 0) == OK
        mark = len(fmu.log)
        expect_refused(fmu, fmu.call("fmi3GetUInt64", vrs([0]), 1, (ctypes.c_uint64 * 1)(), 1), mark, "fmi3GetUInt64",
                       "no variable of type UInt64")
        works_again(fmu)
        fmu.free()

    isolated(case)


def test_non_finite_and_out_of_range_values_are_refused_and_store_nothing(target):
    lib, kind = target
    bounded = [v for v in lib.md.modelVariables
               if v.type == "Float64" and v.causality in ("parameter", "input") and not v.dimensions
               and (v.min is not None or v.max is not None)]
    scalars = [v for v in lib.md.modelVariables if v.type == "Float64" and v.causality in ("parameter", "input")
               and not v.dimensions]
    inputs = [v for v in scalars if v.causality == "input"]
    cases = {}

    def refused_set(vr, value, phase, words):
        fmu = Fmu3(lib, kind)
        go_to(fmu, phase)
        _, before = fmu.get64([vr])
        mark = len(fmu.log)
        expect_refused(fmu, fmu.set64([vr], [value]), mark, "fmi3SetFloat64", *words)
        assert fmu.reset() == OK
        go_to(fmu, phase)
        _, after = fmu.get64([vr])
        assert after == before or (phase == "Instantiated" and after == before), (before, after)
        fmu.free()

    for x in (math.nan, math.inf, -math.inf):
        v = scalars[0]
        cases[f"{v.name} = {x} in Instantiated"] = (lambda v=v, x=x: refused_set(v.valueReference, x, "Instantiated", ("finite",)))
        if inputs:
            phase = "Step" if kind == "cs" else "ContinuousTime"
            u = inputs[0]
            cases[f"{u.name} = {x} in {phase}"] = (lambda u=u, x=x, p=phase: refused_set(u.valueReference, x, p, ("finite",)))
    for v in bounded[:3]:
        if v.max is not None:
            cases[f"{v.name} above max"] = (lambda v=v: refused_set(v.valueReference, float(v.max) * 2 + 1, "Instantiated", ("max",)))
        if v.min is not None:
            below = float(v.min) - 1 - abs(float(v.min))
            cases[f"{v.name} below min"] = (lambda v=v, b=below: refused_set(v.valueReference, b, "Instantiated", ("min",)))

    def batch_with_one_bad_value():
        fmu = Fmu3(lib, kind)
        good = scalars[:3]
        _, before = fmu.get64([v.valueReference for v in good])
        values = [b * 0.5 + 0.25 for b in before]
        values[-1] = math.nan
        mark = len(fmu.log)
        expect_refused(fmu, fmu.set64([v.valueReference for v in good], values), mark, "fmi3SetFloat64", "nothing was set")
        assert fmu.reset() == OK
        assert fmu.get64([v.valueReference for v in good])[1] == before
        fmu.free()

    cases["a batch with one NaN stores none"] = batch_with_one_bad_value

    def parameters_after_initialization():
        fmu = Fmu3(lib, kind)
        fmu.initialize()
        fixed = first(lib, "parameter", "fixed")
        _, before = fmu.get64([fixed.valueReference])
        mark = len(fmu.log)
        expect_refused(fmu, fmu.set64([fixed.valueReference], [before[0]]), mark, "fmi3SetFloat64", fixed.name, "cannot be set")
        assert fmu.reset() == OK
        tunable = first(lib, "parameter", "tunable")
        if tunable is not None and kind == "cs":
            fmu.initialize()
            _, value = fmu.get64([tunable.valueReference])
            assert fmu.set64([tunable.valueReference], value) == OK, fmu.log[-2:]
            fmu.advance()
        fmu.free()

    cases["a fixed parameter after initialization"] = parameters_after_initialization

    def experiment(start, stop, tolerance, words):
        fmu = Fmu3(lib, kind)
        mark = len(fmu.log)
        expect_refused(fmu, fmu.enter_init(start, stop, tolerance), mark, "fmi3EnterInitializationMode", *words)
        works_again(fmu)
        fmu.free()

    cases["start time NaN"] = lambda: experiment(math.nan, None, None, ("start time",))
    cases["start time inf"] = lambda: experiment(math.inf, None, None, ("start time",))
    cases["stop before start"] = lambda: experiment(1.0, 0.5, None, ("stop time",))
    cases["stop NaN"] = lambda: experiment(0.0, math.nan, None, ("stop time",))
    cases["tolerance negative"] = lambda: experiment(0.0, None, -1e-6, ("tolerance",))
    cases["tolerance NaN"] = lambda: experiment(0.0, None, math.nan, ("tolerance",))

    if kind == "cs":
        def bad_step(t, step, stop, words):
            fmu = Fmu3(lib, kind)
            fmu.initialize(stop=stop)
            mark = len(fmu.log)
            expect_refused(fmu, fmu.do_step(t, step), mark, "fmi3DoStep", *words)
            works_again(fmu)
            fmu.free()

        cases["step NaN"] = lambda: bad_step(0.0, math.nan, None, ("step size",))
        cases["step 0"] = lambda: bad_step(0.0, 0.0, None, ("step size",))
        cases["step negative"] = lambda: bad_step(0.0, -1e-3, None, ("step size",))
        cases["step inf"] = lambda: bad_step(0.0, math.inf, None, ("step size",))
        cases["communication point NaN"] = lambda: bad_step(math.nan, 1e-3, None, ("communication point",))
        cases["communication point ahead"] = lambda: bad_step(1.0, 1e-3, None, ("communication point",))
        cases["step past the stop time"] = lambda: bad_step(0.0, 1.0, 0.5, ("stop time",))
    else:
        def bad_time(x, words):
            fmu = Fmu3(lib, kind)
            fmu.initialize()
            mark = len(fmu.log)
            expect_refused(fmu, fmu.call("fmi3SetTime", x), mark, "fmi3SetTime", *words)
            works_again(fmu)
            fmu.free()

        cases["SetTime NaN"] = lambda: bad_time(math.nan, ("not finite",))
        cases["SetTime inf"] = lambda: bad_time(math.inf, ("not finite",))
        cases["SetTime before the start"] = lambda: bad_time(-1.0, ("before the last event",))

        def time_and_events():
            fmu = Fmu3(lib, kind)
            fmu.initialize(stop=0.5)
            # Past the stop time is accepted (CVode overshoots and interpolates, docs/INTEROP.md).
            for t in (0.3, 0.9, 0.2):
                assert fmu.call("fmi3SetTime", t) == OK, fmu.log[-2:]
            assert fmu.call("fmi3EnterEventMode") == OK
            assert fmu.call("fmi3EnterContinuousTimeMode") == OK
            mark = len(fmu.log)
            expect_refused(fmu, fmu.call("fmi3SetTime", 0.1), mark, "fmi3SetTime", "before the last event at 0.2")
            works_again(fmu)
            fmu.free()

        cases["SetTime past the stop time, then before the last event"] = time_and_events

        def bad_states(k, x):
            fmu = Fmu3(lib, kind)
            fmu.initialize()
            nx = fmu.nx()
            before = (c_double * nx)()
            assert fmu.call("fmi3GetContinuousStates", before, nx) == OK
            states = list(before)
            states[k] = x
            mark = len(fmu.log)
            expect_refused(fmu, fmu.call("fmi3SetContinuousStates", doubles(states), nx), mark, "fmi3SetContinuousStates",
                           "finite", "nothing was set")
            assert fmu.reset() == OK
            fmu.initialize()
            after = (c_double * nx)()
            assert fmu.call("fmi3GetContinuousStates", after, nx) == OK and list(after) == list(before)
            fmu.free()

        for k, x in ((0, math.nan), (15, math.inf), (36, -math.inf)):
            cases[f"state {k + 1} = {x}"] = lambda k=k, x=x: bad_states(k, x)
    run_all(cases)


def test_wrong_sizes_are_refused(target):
    lib, kind = target
    array = next((v for v in lib.md.modelVariables if v.dimensions and v.type == "Float64"), None)
    scalar = first(lib, "parameter")
    cases = {}

    def size_case(function, args_of, words):
        fmu = Fmu3(lib, kind)
        fmu.initialize()
        mark = len(fmu.log)
        expect_refused(fmu, fmu.call(function, *args_of(fmu)), mark, function, *words)
        works_again(fmu)
        fmu.free()

    if array is not None:
        n = int(array.dimensions[0].start)
        for wrong in (n - 1, n + 1, 0):
            buffer = (c_double * (n + 1))()
            cases[f"fmi3GetFloat64 {array.name} nValues {wrong}"] = (
                lambda w=wrong, b=buffer: size_case("fmi3GetFloat64", lambda f: (vrs([array.valueReference]), 1, b, w), ("nValues",)))
            cases[f"fmi3SetFloat64 {array.name} nValues {wrong}"] = (
                lambda w=wrong, b=buffer: size_case("fmi3SetFloat64", lambda f: (vrs([array.valueReference]), 1, b, w), ("nValues",)))
    cases["fmi3GetString nValues != nvr"] = lambda: size_case(
        "fmi3GetString", lambda f: (vrs([scalar.valueReference]), 1, (c_char_p * 2)(), 2), ("nValues",))
    if kind == "me":
        nx = lib.md.numberOfContinuousStates
        for function in ("fmi3GetContinuousStates", "fmi3GetContinuousStateDerivatives", "fmi3GetNominalsOfContinuousStates",
                         "fmi3SetContinuousStates"):
            for wrong in (nx - 1, nx + 1):
                cases[f"{function} n = {wrong}"] = (
                    lambda fn=function, w=wrong: size_case(fn, lambda f: ((c_double * (nx + 1))(), w), ("the model has",)))
        cases["fmi3GetEventIndicators n = 1"] = lambda: size_case(
            "fmi3GetEventIndicators", lambda f: ((c_double * 1)(), 1), ("the model has none",))

    def small_buffer():
        fmu = Fmu3(lib, kind)
        fmu.initialize()
        status, state = fmu.get_state()
        assert status == OK
        size = c_size_t()
        assert fmu.call("fmi3SerializedFMUStateSize", state, byref(size)) == OK and size.value > 0
        buffer = (c_uint8 * (size.value + 16))()
        mark = len(fmu.log)
        expect_refused(fmu, fmu.call("fmi3SerializeFMUState", state, buffer, size.value - 1), mark, "fmi3SerializeFMUState",
                       "smaller")
        assert fmu.reset() == OK
        # A larger buffer is fine: the state fills its first `size` bytes.
        assert fmu.call("fmi3SerializeFMUState", state, buffer, size.value + 16) == OK
        fmu.free()

    cases["serialize into a buffer one byte short"] = small_buffer
    run_all(cases)


def test_instantiation_refusals_and_what_is_accepted(target):
    lib, kind = target
    cases = {}

    def refused(words, **kwargs):
        fmu = Fmu3(lib, kind, **kwargs)
        assert not fmu.c, "an instance was made"
        errors = [t for s, t in fmu.log if s == ERROR]
        assert any(all(w.lower() in t.lower() for w in words) for t in errors), (words, fmu.log)
        # The library still makes a good instance.
        good = Fmu3(lib, kind)
        good.initialize()
        good.advance()
        good.free()

    fmi2_guid = m.h.FMU_DIR / f"{lib.md.modelName}.fmu"
    cases["wrong token"] = lambda: refused(("instantiationToken", "does not match"), token=b"{00000000-0000-0000-0000-000000000000}")
    cases["empty token"] = lambda: refused(("instantiationToken",), token=b"")
    cases["NULL name"] = lambda: refused(("instanceName",), name=None)
    cases["empty name"] = lambda: refused(("instanceName",), name=b"")
    cases["white space name"] = lambda: refused(("instanceName", "white space"), name=b" \t\n ")
    if fmi2_guid.is_file():
        from fmpy import read_model_description

        guid = read_model_description(str(fmi2_guid)).guid.encode()
        cases["the FMI 2.0 GUID as token"] = lambda: refused(("instantiationToken",), token=guid)

    def null_token():
        log = []
        cb = m.LOG3(lambda env, s, c, msg: log.append((s, msg.decode())))
        m._KEEP.append(cb)
        if kind == "cs":
            c = lib.fn["fmi3InstantiateCoSimulation"](b"x", None, None, False, False, False, False, None, 0, None, cb, None)
        else:
            c = lib.fn["fmi3InstantiateModelExchange"](b"x", None, None, False, False, None, cb)
        assert not c and any(s == ERROR and "instantiationToken" in t for s, t in log), log

    cases["NULL token pointer"] = null_token

    def accepted(**kwargs):
        fmu = Fmu3(lib, kind, **kwargs)
        assert fmu.c, fmu.log
        fmu.initialize()
        fmu.advance()
        # Without a logger, refusals still answer fmi3Error and nothing crashes.
        if not kwargs.get("with_logger", True):
            assert fmu.lib.fn["fmi3Terminate"](fmu.c) == OK
            assert fmu.lib.fn["fmi3Terminate"](fmu.c) == ERROR
        fmu.free()

    cases["a resource path that does not exist"] = lambda: accepted(resource=b"file:///no/such/place/")
    cases["a resource path that is not a URI"] = lambda: accepted(resource=b"\x01\x02 not a path")
    cases["a NULL resource path"] = lambda: accepted(resource=None)
    cases["no logger"] = lambda: accepted(with_logger=False)
    cases["logging off"] = lambda: accepted(logging_on=False)
    if kind == "cs":
        def event_mode():
            log = []
            cb = m.LOG3(lambda env, s, c, msg: log.append((s, msg.decode())))
            m._KEEP.append(cb)
            c = lib.fn["fmi3InstantiateCoSimulation"](b"x", lib.md.instantiationToken.encode(), None, False, False, True,
                                                      False, None, 0, None, cb, None)
            assert not c and any(s == ERROR and "event mode" in t for s, t in log), log

        def scheduled():
            log = []
            cb = m.LOG3(lambda env, s, c, msg: log.append((s, msg.decode())))
            m._KEEP.append(cb)
            c = lib.fn["fmi3InstantiateScheduledExecution"](b"x", lib.md.instantiationToken.encode(), None, False, False,
                                                            None, cb, None, None, None)
            assert not c and any(s == ERROR and "Scheduled Execution" in t for s, t in log), log

        cases["event mode used"] = event_mode
        cases["Scheduled Execution"] = scheduled
    run_all(cases)


def test_after_terminate_values_are_read_and_nothing_else_goes_on(target):
    lib, kind = target
    out = first(lib, "output", scalar=False)
    inp = first(lib, "input", scalar=False)

    def case():
        fmu = Fmu3(lib, kind)
        fmu.initialize()
        fmu.advance()
        _, last = fmu.get64([out.valueReference])
        assert fmu.call("fmi3Terminate") == OK
        status, values = fmu.get64([out.valueReference])
        assert status == OK and values == last, "the last values stay readable in Terminated"
        if inp is not None:
            mark = len(fmu.log)
            expect_refused(fmu, fmu.set64([inp.valueReference], [0.0] * fmu._count(inp.valueReference)), mark,
                           "fmi3SetFloat64", "Terminated")
        works_again(fmu)
        fmu.free()

    isolated(case)


def test_after_an_fmi3_error_only_a_restore_reset_or_free_goes_on(target):
    lib, kind = target
    out = first(lib, "output", scalar=False)

    def case():
        fmu = Fmu3(lib, kind)
        fmu.initialize()
        fmu.advance()
        status, saved = fmu.get_state()
        assert status == OK
        t_saved = fmu.time
        _, expected = fmu.get64([out.valueReference])
        # An error: a second fmi3ExitInitializationMode.
        assert fmu.exit_init() == ERROR
        n = fmu._count(out.valueReference)
        refused = {
            "fmi3GetFloat64": lambda: fmu.call("fmi3GetFloat64", vrs([out.valueReference]), 1, (c_double * n)(), n),
            "fmi3GetFMUState": lambda: fmu.call("fmi3GetFMUState", byref(c_void_p())),
            "fmi3SetDebugLogging": lambda: fmu.call("fmi3SetDebugLogging", True, 0, None),
            "fmi3Terminate": lambda: fmu.call("fmi3Terminate"),
        }
        if kind == "cs":
            refused["fmi3DoStep"] = lambda: fmu.do_step(fmu.time, 1e-3)
        else:
            refused["fmi3SetTime"] = lambda: fmu.call("fmi3SetTime", fmu.time + 1e-3)
            refused["fmi3EnterEventMode"] = lambda: fmu.call("fmi3EnterEventMode")
        for function, call in refused.items():
            mark = len(fmu.log)
            expect_refused(fmu, call(), mark, function, "after an fmi3Error", "fmi3Reset")
        # The restore goes on from where the state was taken.
        assert fmu.call("fmi3SetFMUState", saved) == OK
        assert fmu.get64([out.valueReference]) == (OK, expected)
        fmu.time = t_saved
        fmu.advance()
        assert fmu.call("fmi3FreeFMUState", byref(saved)) == OK and not saved.value
        fmu.free()

    isolated(case)


def test_fmu_state_misuse_is_refused(target):
    lib, kind = target
    cases = {}

    def with_state(body):
        def case():
            fmu = Fmu3(lib, kind)
            fmu.initialize()
            fmu.advance()
            status, state = fmu.get_state()
            assert status == OK and state.value
            body(fmu, state)
            fmu.free()

        return case

    def foreign(fmu, state):
        fake = (ctypes.c_uint64 * 8)(*range(8))
        for function, args in (("fmi3SetFMUState", (ctypes.addressof(fake),)),
                               ("fmi3SerializedFMUStateSize", (ctypes.addressof(fake), byref(c_size_t()))),
                               ("fmi3SerializeFMUState", (ctypes.addressof(fake), (c_uint8 * 64)(), 64)),
                               ("fmi3FreeFMUState", (byref(c_void_p(ctypes.addressof(fake))),))):
            mark = len(fmu.log)
            expect_refused(fmu, fmu.call(function, *args), mark, function, "not made by this instance")
            assert fmu.reset() == OK
        works_again(fmu)

    def double_free(fmu, state):
        copy = c_void_p(state.value)
        assert fmu.call("fmi3FreeFMUState", byref(state)) == OK and not state.value
        for function, args in (("fmi3FreeFMUState", (byref(copy),)), ("fmi3SetFMUState", (copy,)),
                               ("fmi3SerializedFMUStateSize", (copy, byref(c_size_t())))):
            mark = len(fmu.log)
            expect_refused(fmu, fmu.call(function, *args), mark, function, "freed")
            assert fmu.reset() == OK
        works_again(fmu)

    def other_instance(fmu, state):
        other = Fmu3(lib, kind, name=b"other")
        other.initialize()
        mark = len(other.log)
        expect_refused(other, other.call("fmi3SetFMUState", state), mark, "fmi3SetFMUState", "not made by this instance")
        other.free()

    def garbage(fmu, state):
        status, data = fmu.serialize(state)
        assert status == OK
        for label, bad in (("garbage", b"not an FMU state at all"), ("empty", b""), ("truncated", data[: len(data) // 2]),
                           ("one bit flipped", data[:20] + bytes([data[20] ^ 1]) + data[21:]),
                           ("one byte more", data + b"\0")):
            mark = len(fmu.log)
            status, _ = fmu.deserialize(bad)
            expect_refused(fmu, status, mark, "fmi3DeserializeFMUState")
            assert fmu.reset() == OK, label
        works_again(fmu)

    def reuse(fmu, state):
        address = state.value
        fmu.advance()
        assert fmu.call("fmi3GetFMUState", byref(state)) == OK
        assert state.value == address, "the state given was reused"
        status, data = fmu.serialize(state)
        status, restored = fmu.deserialize(data)
        assert status == OK and restored.value and restored.value != address
        assert fmu.call("fmi3SetFMUState", restored) == OK
        assert fmu.call("fmi3FreeFMUState", byref(restored)) == OK

    cases["a foreign pointer"] = with_state(foreign)
    cases["a freed state, freed again"] = with_state(double_free)
    cases["another instance's state"] = with_state(other_instance)
    cases["corrupted serialized states"] = with_state(garbage)
    cases["a state given back is reused"] = with_state(reuse)
    if lib.md.modelExchange is not None:
        def other_interface(fmu, state):
            status, data = fmu.serialize(state)
            assert status == OK
            other = Fmu3(lib, "me" if kind == "cs" else "cs", name=b"other")
            mark = len(other.log)
            status, _ = other.deserialize(data)
            expect_refused(other, status, mark, "fmi3DeserializeFMUState", "instance")
            other.free()

        cases["a state of the other interface type"] = with_state(other_interface)
    run_all(cases)


def test_log_categories(target):
    lib, kind = target
    declared = [c.name for c in lib.md.logCategories]

    def case():
        fmu = Fmu3(lib, kind)

        def debug(on, names):
            arr = (c_char_p * max(len(names), 1))(*names)
            return fmu.call("fmi3SetDebugLogging", on, len(names), arr)

        for name in declared:
            assert debug(True, [name.encode()]) == OK and debug(False, [name.encode()]) == OK
        assert debug(True, []) == OK and debug(False, []) == OK
        mark = len(fmu.log)
        expect_refused(fmu, debug(True, [b"noSuchCategory"]), mark, "fmi3SetDebugLogging", "noSuchCategory")
        assert fmu.reset() == OK
        mark = len(fmu.log)
        expect_refused(fmu, debug(True, [declared[0].encode(), None]), mark, "fmi3SetDebugLogging", "unknown log category")
        assert fmu.reset() == OK
        # logCalls traces the calls once switched on, and only then.
        assert debug(False, []) == OK
        fmu.initialize()
        mark = len(fmu.log)
        fmu.advance()
        assert not [t for s, t in fmu.log[mark:] if s == OK and t.startswith("fmi3")], fmu.log[mark:]
        assert debug(True, [b"logCalls"]) == OK
        mark = len(fmu.log)
        if kind == "cs":
            fmu.advance()
            assert any("fmi3DoStep" in t for _, t in fmu.log[mark:]), fmu.log[mark:]
        fmu.free()

    isolated(case)

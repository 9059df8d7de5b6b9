"""Every status worse than fmi2OK comes with a message through the logger.

Every call of the suite goes through `Slave.call`, which fails a test when a non-OK
status arrives without a message at that status. These tests make sure the check
sees each kind of status on every FMU with debug logging OFF (at instantiation and
by fmi2SetDebugLogging), where a message filtered by a category would go missing:
a warning from the model (the plant's end stop), a discard (a status query a
synchronous slave cannot answer), and a refused call of each FMI function that
can refuse.
"""

from __future__ import annotations

import ctypes
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import fmu_harness as h
from fmu_harness import DISCARD, ERROR, OK, WARNING


def _quiet(fmu, slaves, **kwargs) -> h.Slave:
    s = slaves(fmu, logging_on=False, **kwargs)
    assert s.set_debug_logging(False, []) == OK
    assert s.set_debug_logging(False, fmu.log_categories) == OK
    return s


def test_the_plant_end_stop_warning_is_logged_with_logging_off(all_fmus, slaves):
    plant = next(f for f in all_fmus if f.model_identifier == "StewartPlatform")
    s = _quiet(plant, slaves)
    s.initialize()
    assert s.set_real(plant.vrs([f"u[{k}]" for k in range(1, 7)]), [10.0] * 6) == OK
    statuses = []
    for _ in range(300):  # all valves open: the legs reach their extended end stops within 3 s
        mark = s.mark()
        status = s.do_step(s.time, 0.01)
        assert status <= WARNING, s.log[-3:]
        s.time += 0.01
        if status == WARNING:
            warnings = [r for r in s.since(mark) if r.status == WARNING]
            assert any("end stop" in r.message for r in warnings), warnings
            assert all(r.category in plant.log_categories for r in warnings)
            statuses.append(status)
            break
    assert statuses == [WARNING], "no end-stop warning in 3 s with all valves at +10 V"


def _refusals(s: h.Slave):
    """(function, call) pairs that each must return a non-OK status here."""
    info = s.info
    real_vr = info.real_outputs[0].valueReference
    bad_vr = info.max_vr() + 1000
    vr = (c_uint * 1)(bad_vr)
    real_vr_array = (c_uint * 1)(real_vr)
    one_real = (c_double * 1)(0.0)
    one_int = (c_int * 1)(0)
    order = (c_int * 1)(1)
    value_int = c_int()
    value_real = c_double()
    value_str = c_char_p()
    foreign = (c_void_p * 4)()
    foreign_ptr = ctypes.cast(foreign, c_void_p)
    garbage = ctypes.create_string_buffer(b"not an FMU state", 16)
    return [
        ("fmi2SetDebugLogging unknown category", lambda: s.set_debug_logging(True, ["noSuchCategory"])),
        ("fmi2SetupExperiment NaN start", lambda: s.call("fmi2SetupExperiment", 0, 0.0, float("nan"), 0, 0.0)),
        ("fmi2ExitInitializationMode before entering", lambda: s.exit_init()),
        ("fmi2Terminate before initialization", lambda: s.terminate()),
        ("fmi2DoStep before initialization", lambda: s.do_step(0.0, 1e-3)),
        ("fmi2GetReal before initialization", lambda: s.call("fmi2GetReal", real_vr_array, 1, one_real)),
        ("fmi2SetReal unknown value reference", lambda: s.call("fmi2SetReal", vr, 1, one_real)),
        ("fmi2SetInteger unknown value reference", lambda: s.call("fmi2SetInteger", vr, 1, one_int)),
        ("fmi2SetBoolean unknown value reference", lambda: s.call("fmi2SetBoolean", vr, 1, one_int)),
        ("fmi2GetFMUstate null", lambda: s.call("fmi2GetFMUstate", None)),
        ("fmi2SetFMUstate foreign", lambda: s.set_state(foreign_ptr)),
        ("fmi2FreeFMUstate foreign", lambda: s.free_state(foreign_ptr)),
        ("fmi2SerializedFMUstateSize foreign", lambda: s.state_size(foreign_ptr)[0]),
        ("fmi2SerializeFMUstate foreign", lambda: s.call("fmi2SerializeFMUstate", foreign_ptr, garbage, 16)),
        ("fmi2DeSerializeFMUstate garbage", lambda: s.deserialize(b"not an FMU state")[0]),
        ("fmi2GetStatus", lambda: s.call("fmi2GetStatus", h.fmi2DoStepStatus, byref(value_int))),
        ("fmi2GetRealStatus before a step", lambda: s.call("fmi2GetRealStatus", h.fmi2LastSuccessfulTime, byref(value_real))),
        ("fmi2GetIntegerStatus", lambda: s.call("fmi2GetIntegerStatus", h.fmi2DoStepStatus, byref(value_int))),
        ("fmi2GetBooleanStatus before a step", lambda: s.call("fmi2GetBooleanStatus", h.fmi2Terminated, byref(value_int))),
        ("fmi2GetStringStatus", lambda: s.call("fmi2GetStringStatus", h.fmi2PendingStatus, byref(value_str))),
        ("fmi2CancelStep", lambda: s.call("fmi2CancelStep")),
        ("fmi2GetDirectionalDerivative", lambda: s.call("fmi2GetDirectionalDerivative", real_vr_array, 1, real_vr_array, 1, one_real, one_real)),
        ("fmi2SetRealInputDerivatives", lambda: s.call("fmi2SetRealInputDerivatives", real_vr_array, 1, order, one_real)),
        ("fmi2GetRealOutputDerivatives", lambda: s.call("fmi2GetRealOutputDerivatives", real_vr_array, 1, order, one_real)),
    ]


def test_every_refused_call_is_explained_with_logging_off(fmu, slaves):
    s = _quiet(fmu, slaves)
    for what, call in _refusals(s):
        mark = s.mark()
        status = call()  # Slave.call checks the message at the returned status
        assert status in (DISCARD, ERROR), f"{what}: expected a refusal, got {h.STATUS_NAME[status]}"
        assert any(r.status == status and r.message for r in s.since(mark)), what
    # After initialization: the status queries that need a step, and a discarded one.
    s.initialize()
    value = c_double()
    mark = s.mark()
    status = s.call("fmi2GetStatus", h.fmi2DoStepStatus, byref(c_int()))
    assert status == DISCARD and any(r.status == DISCARD for r in s.since(mark))
    assert s.do_step(0.5, 1e-3) == ERROR  # a communication point that is not the FMU's time
    assert s.call("fmi2GetRealStatus", 99, byref(value)) == DISCARD
    h.survives(s)


"""Static validation of every packaged FMU, and fmi2Instantiate's own checks."""

import ctypes
import pathlib
from ctypes import CFUNCTYPE, POINTER, byref, c_char_p, c_int, c_void_p

import fmpy
from fmpy.fmi2 import fmi2CallbackFunctions
from fmpy.validation import validate_fmu

import fmu_harness as h


def test_validate_fmu_finds_no_problem(fmu):
    problems = validate_fmu(str(fmu.path))
    if problems:
        print(f"{fmu.path.name}: {len(problems)} problem(s):")
        for p in problems:
            print("  -", p)
    assert problems == [], f"fmpy.validation.validate_fmu found {len(problems)} problem(s) in {fmu.path.name}: {problems}"


def test_binary_matches_description(fmu, slaves):
    """The shared library is an FMI 2.0 binary with the default platform types, is
    named after modelIdentifier, and declares CS with state handling."""
    cs = fmu.md.coSimulation
    assert fmu.md.fmiVersion == "2.0"
    assert cs is not None, "no <CoSimulation> element"
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    so = pathlib.Path(fmu.unzipdir, "binaries", fmpy.platform, fmu.model_identifier + fmpy.sharedLibraryExtension)
    assert so.is_file(), f"missing {so}"
    s = slaves(fmu)
    assert s.fmu.getVersion() == "2.0"
    assert s.fmu.getTypesPlatform() == "default"
    assert fmu.log_categories, "no <LogCategories>: a master cannot choose what to log"


# --- fmi2Instantiate, called through ctypes on a separately loaded library --------

_LIBS = {}  # kept loaded for the process


def _instantiate_fn(fmu):
    if fmu.path not in _LIBS:
        so = pathlib.Path(fmu.unzipdir, "binaries", fmpy.platform, fmu.model_identifier + fmpy.sharedLibraryExtension)
        lib = ctypes.CDLL(str(so))
        inst = CFUNCTYPE(c_void_p, c_char_p, c_int, c_char_p, c_char_p, POINTER(fmi2CallbackFunctions), c_int, c_int)(
            ctypes.cast(lib.fmi2Instantiate, c_void_p).value
        )
        free = CFUNCTYPE(None, c_void_p)(ctypes.cast(lib.fmi2FreeInstance, c_void_p).value)
        _LIBS[fmu.path] = (lib, inst, free)
    return _LIBS[fmu.path][1:]


def _try_instantiate(fmu, name, kind, guid):
    instantiate, free = _instantiate_fn(fmu)
    callbacks, env, log = h.make_callbacks()
    resources = pathlib.Path(fmu.unzipdir, "resources").as_uri().encode()
    c = instantiate(name, kind, guid, resources, byref(callbacks), 0, 0)
    return c, log, free


def _assert_refused(fmu, c, log, free, *words):
    if c:
        free(c)
    assert not c, "fmi2Instantiate returned an instance"
    errors = [r for r in log if r.status == h.ERROR]
    assert errors, f"fmi2Instantiate returned NULL without logging why: {log}"
    assert any(all(h._matches(r.message, w) for w in words) for r in errors), (
        f"no error message naming {words}: {[str(r) for r in errors]}"
    )
    assert all(r.category in fmu.log_categories for r in errors)
    h.smoke_run(fmu)


def test_instantiate_as_model_exchange_is_refused(fmu):
    c, log, free = _try_instantiate(fmu, b"me", h.fmi2ModelExchange, fmu.guid.encode())
    if fmu.md.modelExchange is not None:  # the plant (tests/python/fmu/test_model_exchange.py)
        assert c, f"fmi2Instantiate as Model Exchange returned NULL: {log}"
        free(c)
        return
    _assert_refused(fmu, c, log, free, "fmi2Instantiate", ("model exchange", "co-simulation"))


def test_instantiate_with_a_wrong_guid_is_refused(fmu):
    wrong = "{00000000-1111-2222-3333-444444444444}"
    c, log, free = _try_instantiate(fmu, b"wrong_guid", h.fmi2CoSimulation, wrong.encode())
    _assert_refused(fmu, c, log, free, "fmi2Instantiate", "guid", wrong)


def test_instantiate_with_an_empty_name_is_refused(fmu):
    c, log, free = _try_instantiate(fmu, b"", h.fmi2CoSimulation, fmu.guid.encode())
    _assert_refused(fmu, c, log, free, "fmi2Instantiate", "instanceName")


def test_instantiate_with_the_right_arguments_works(fmu):
    """The control case of the refusals above, through the same raw path."""
    c, log, free = _try_instantiate(fmu, b"raw_ok", h.fmi2CoSimulation, fmu.guid.encode())
    assert c, f"fmi2Instantiate returned NULL: {log}"
    free(c)
    assert not [r for r in log if r.status >= h.ERROR], log

"""fmi2GetFMUstate / fmi2SetFMUstate / fmi2(De)SerializeFMUstate: a restored state
replays bitwise identically, in the same or a new instance; corrupted or foreign
serialized states are refused with fmi2Error and a message, and leave the instance
(and a state object they were to overwrite) as they were. Run for every FMU."""

import zlib

import numpy as np
import pytest

import fmu_harness as h
from fmu_harness import ERROR, OK, WARNING, expect_rejected, survives

N, M = 7, 9


def _inputs(fmu, k):
    """Deterministic, small input changes per step (empty for FMUs without inputs),
    so that the state carries something that depends on the history."""
    values = []
    for j, v in enumerate(fmu.real_inputs):
        start = fmu.start(v)
        # Small: a declared range is a bound of validity, not an operating range
        # (1 % of the plant's wrench range would be 10^4 times its legs' force).
        amp = 1e-3 * max(1.0, abs(start))
        if v.min is not None and v.max is not None:
            amp = min(amp, 0.01 * (float(v.max) - float(v.min)))
        x = start + amp * np.sin(0.7 * k + j)
        if v.min is not None:
            x = max(x, float(v.min))
        if v.max is not None:
            x = min(x, float(v.max))
        values.append(x)
    return values


def _run(s, k0, steps):
    """Steps k0 .. k0+steps-1 with their inputs, recording every Real variable."""
    fmu = s.info
    names = [v.name for v in fmu.reals]
    in_vrs = [v.valueReference for v in fmu.real_inputs]
    rows = []
    for k in range(k0, k0 + steps):
        if in_vrs:
            assert s.set_real(in_vrs, _inputs(fmu, k)) == OK
        s.step(fmu.step)
        rows.append(s.reals(names))
    return np.array(rows)


def _started(fmu, slaves, steps=N):
    s = slaves(fmu)
    s.initialize(h.excitation(fmu))
    _run(s, 0, steps)
    return s


def test_get_set_fmu_state_replays_bitwise(fmu, slaves):
    s = _started(fmu, slaves)
    status, state = s.get_state()
    assert status == OK and state.value, s.log
    t_saved = s.time
    first = _run(s, N, M)
    h.assert_moves(first, "recorded run")
    assert s.set_state(state) == OK, s.log
    s.time = t_saved
    h.assert_bitwise_equal(_run(s, N, M), first, "replay after fmi2SetFMUstate")
    # The state object is not consumed: it restores again.
    assert s.set_state(state) == OK
    s.time = t_saved
    h.assert_bitwise_equal(_run(s, N, M), first, "second replay")
    assert s.free_state(state) == OK
    assert state.value is None, "fmi2FreeFMUstate did not set the state to NULL"
    assert not s.errors()


def test_get_fmu_state_reuses_the_given_state(fmu, slaves):
    """FMI 2.0: with a non-NULL *FMUstate, fmi2GetFMUstate overwrites that state.
    The serialized bytes (cached by fmi2SerializedFMUstateSize) must follow."""
    s = _started(fmu, slaves)
    status, state = s.get_state()
    assert status == OK
    address = state.value
    status, early = s.serialize(state)
    assert status == OK
    _run(s, N, 3)
    t_late = s.time
    status, same = s.get_state(into=state)
    assert status == OK and state.value == address, "a new state was allocated instead of reusing the given one"
    status, late = s.serialize(state)
    assert status == OK
    assert late != early, "the reused state still serializes to the old contents"
    later = _run(s, N + 3, M)
    assert s.set_state(state) == OK
    s.time = t_late
    h.assert_bitwise_equal(_run(s, N + 3, M), later, "replay from a reused state")
    assert s.free_state(state) == OK


def test_serialized_state_restores_in_a_new_instance(fmu, slaves):
    s = _started(fmu, slaves)
    status, state = s.get_state()
    assert status == OK
    status, size = s.state_size(state)
    assert status == OK and size > 0
    status, data = s.serialize(state)
    assert status == OK and len(data) == size
    # Deterministic: the same state serializes to the same bytes.
    assert s.serialize(state) == (OK, data)
    t_saved = s.time
    first = _run(s, N, M)

    other = slaves(fmu)  # fresh, in Instantiated
    status, restored = other.deserialize(data)
    assert status == OK and restored.value, other.log
    assert other.state_size(restored) == (OK, size), "the deserialized state has another size"
    assert other.serialize(restored) == (OK, data), "re-serializing a deserialized state changed its bytes"
    assert other.set_state(restored) == OK, other.log
    other.time = t_saved
    h.assert_bitwise_equal(_run(other, N, M), first, "new instance after fmi2DeSerializeFMUstate")
    assert other.free_state(restored) == OK
    assert s.free_state(state) == OK
    assert not s.errors() and not other.errors()


def test_serialized_size_is_consistent(fmu, slaves):
    s = _started(fmu, slaves)
    status, state = s.get_state()
    status, size = s.state_size(state)
    assert status == OK
    assert s.state_size(state) == (OK, size), "two size queries disagree"
    # A larger buffer is fine and receives the same bytes; a smaller one is refused.
    status, exact = s.serialize(state)
    status, larger = s.serialize(state, size=size + 16)
    assert status == OK and larger[:size] == exact
    m = s.mark()
    status, _ = s.serialize(state, size=size - 1)
    expect_rejected(s, status, m, "fmi2SerializeFMUstate", ("buffer", "small", "size"))
    # The same model at other times serializes to a size the size query predicts.
    _run(s, N, M)
    status, late = s.get_state()
    status, late_size = s.state_size(late)
    status, late_bytes = s.serialize(late)
    assert status == OK and len(late_bytes) == late_size
    assert s.free_state(late) == OK and s.free_state(state) == OK
    survives(s)


def _valid_serialized(fmu, slaves):
    s = _started(fmu, slaves)
    status, state = s.get_state()
    status, data = s.serialize(state)
    assert status == OK and len(data) > 8
    t_saved = s.time
    expected = _run(s, N, M)
    assert s.free_state(state) == OK
    return data, t_saved, expected


def _corruptions(fmu, data):
    n = len(data)
    guid = fmu.guid.encode()
    cases = {
        "empty": b"",
        "single-byte": data[:1],
        "truncated-by-1": data[:-1],
        "truncated-to-half": data[: n // 2],
        "one-byte-longer": data + b"\0",
        "garbage-same-length": bytes(np.random.default_rng(1).integers(0, 256, n, dtype=np.uint8)),
        "garbage-text": b"this is not an FMU state at all" * 3,
        "zeros": bytes(n),
    }
    for k in (0, n // 3, n // 2, n - 5, n - 1):
        flipped = bytearray(data)
        flipped[k] ^= 0x01
        cases[f"bit-flipped-at-{k}"] = bytes(flipped)
    at = data.find(guid)
    assert at >= 0, "the serialized state does not carry the GUID: a foreign state could not be recognised"
    altered = bytearray(data)
    altered[at + 1] = ord("0") if altered[at + 1] != ord("0") else ord("1")
    cases["guid-altered"] = bytes(altered)
    return cases


# What a message about each corruption must speak of (any one of the words).
_PROBLEM_WORDS = {
    "empty": ("empty", "not a", "truncat"),
    "single-byte": ("not a", "truncat"),
    "truncated": ("truncat", "short", "length"),
    "one-byte-longer": ("after", "trailing", "length", "size", "extra"),
    "garbage": ("not a", "corrupt", "invalid"),
    "zeros": ("not a", "corrupt", "invalid"),
    "bit-flipped": ("corrupt", "checksum", "crc", "not a"),
    "guid-altered": ("corrupt", "checksum", "crc", "guid", "model"),
}


def test_corrupted_serialized_states_are_refused(fmu, slaves):
    data, t_saved, expected = _valid_serialized(fmu, slaves)
    s = slaves(fmu)
    s.initialize(h.excitation(fmu))
    _run(s, 0, 2)
    # A state object fmi2DeSerializeFMUstate is asked to overwrite must survive a refusal.
    status, keep = s.get_state()
    assert status == OK
    keep_before = s.serialize(keep)
    for label, bad in _corruptions(fmu, data).items():
        words = next(w for prefix, w in _PROBLEM_WORDS.items() if label.startswith(prefix))
        for into in (None, keep):
            m = s.mark()
            status, state = s.deserialize(bad, into=into)
            expect_rejected(s, status, m, "fmi2DeSerializeFMUstate", words)
            if into is None:
                assert state.value is None, f"{label}: a state was returned despite the error"
        assert s.serialize(keep) == keep_before, f"{label}: the state to overwrite was changed"
    # The instance goes on normally, and the genuine bytes still restore.
    _run(s, 2, 2)
    status, good = s.deserialize(data)
    assert status == OK, s.log[-2:]
    assert s.set_state(good) == OK
    s.time = t_saved
    h.assert_bitwise_equal(_run(s, N, M), expected, "after refused corrupted states")
    assert s.free_state(good) == OK and s.free_state(keep) == OK
    survives(s)


def test_foreign_serialized_state_is_refused(fmu, all_fmus, slaves):
    """A state of a different FMU type; with one FMU type packaged, this model's state
    with its GUID changed and its checksum (the CRC-32 trailer the layer documents in
    src/fmi/fmu_state.rs) recomputed, so only the GUID tells it apart."""
    others = [o for o in all_fmus if o.guid != fmu.guid]
    foreign = {}
    for o in others:
        data, _, _ = _valid_serialized(o, slaves)
        foreign[f"state of {o.id}"] = data
    if not others:
        data, _, _ = _valid_serialized(fmu, slaves)
        assert zlib.crc32(data[:-4]).to_bytes(4, "little") == data[-4:], "the state has no CRC-32 trailer"
        guid = fmu.guid.encode()
        at = data.find(guid)
        assert at >= 0
        fake = bytearray(data)
        fake[at + 1 : at + 9] = b"deadbeef"
        fake = bytes(fake[:-4]) + zlib.crc32(bytes(fake[:-4])).to_bytes(4, "little")
        foreign["same model, other GUID"] = fake
    s = slaves(fmu)
    s.initialize()
    for label, data in foreign.items():
        m = s.mark()
        status, state = s.deserialize(data)
        expect_rejected(s, status, m, "fmi2DeSerializeFMUstate", ("model", "guid", "another", "foreign"))
        assert state.value is None, label
    _run(s, 0, 2)
    survives(s)


def test_foreign_fmu_state_object_is_refused(fmu, all_fmus, slaves):
    """An fmi2FMUstate made by another FMU type (an in-memory state, not bytes)."""
    others = [o for o in all_fmus if o.guid != fmu.guid]
    if not others:
        pytest.skip("only one FMU type is packaged; test_foreign_serialized_state_is_refused covers foreign states")
    s = slaves(fmu)
    s.initialize()
    before = _run(s, 0, 1)
    for o in others:
        so = slaves(o)
        so.initialize()
        status, state = so.get_state()
        assert status == OK
        for call in ("set", "size"):
            m = s.mark()
            status = s.set_state(state) if call == "set" else s.state_size(state)[0]
            expect_rejected(s, status, m, ("model", "another", "foreign"))
        assert so.free_state(state) == OK
    assert before.shape[0] == 1
    _run(s, 1, 2)
    survives(s)


def test_set_fmu_state_restores_across_phases(fmu, slaves):
    """A state got in Instantiated (with parameters set) and restored after a run
    brings the instance back to Instantiated: a normal initialization follows."""
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    params = h.excitation(fmu)
    assert s.set_real(fmu.vrs(params), list(params.values())) == OK
    status, state = s.get_state()
    assert status == OK
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    reference = _run(s, 0, 4)
    h.assert_moves(reference, "reference run")
    assert s.set_state(state) == OK
    status, _ = s.get_real([fmu.real_outputs[0].valueReference])
    assert status == ERROR, "getReal after restoring an Instantiated state should be illegal"
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    s.time = 0.0
    h.assert_bitwise_equal(_run(s, 0, 4), reference, "run after restoring the Instantiated state")
    assert s.free_state(state) == OK

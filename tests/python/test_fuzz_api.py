"""API fuzzer: hypothesis (pinned in pyproject.toml, extra test) drives the real shared libraries of
BOTH FMUs (extracted from dist/*.fmu) through their C API with random call sequences.

A rule-based state machine keeps up to four live instances of either FMU and calls any of
the 34 fmi2 functions on a live handle or on NULL, with plausible and implausible
arguments: unknown value references, nvr 0 with NULL arrays, NULL arrays with nvr > 0,
NaN/infinities/huge/negative/subnormal values, empty, 100 kB, non-UTF-8 and special-file
strings (vehicle.file = /dev/zero, a directory, a FIFO), negative/zero/NaN/huge step
sizes, a wrong currentCommunicationPoint, unknown status kinds, FMU-state pointers that
are NULL, foreign (another instance's), already freed or made up, and serialized states
that are valid, truncated, bit-flipped, of the other FMU or random. What it never does is
pass a freed *instance* pointer or an array shorter than the count it declares: that is
undefined behaviour for any C API, and no FMU can defend against it.

Invariant after every call: the process is alive (a crash kills pytest), the call returned
within CALL_LIMIT_S (no hang), the status is one of the six fmi2Status values, and every
non-OK status returned for a live instance came with at least one logger call of exactly
that status (the layer cannot log for a NULL instance, nor for fmi2Instantiate when the
master gave no logger). Every logger call uses the format "%s", a non-NULL category and the
master's componentEnvironment.

A second machine (MeFuzz) does the same over the Model Exchange interface: instances of the
layer's test model (crates/fmi-testmodel, built here) and of every dist FMU that declares
<ModelExchange>, made with fmuType 0 or 1, driven through initialization and event
iteration into Continuous-Time Mode, then random calls of the ten ME functions (correct,
zero, short-by-one, long-by-one and huge nx/ni with NULL or adequately sized arrays; NaN,
infinite and huge times and states; NULL event-info and flag pointers) mixed with the
getters, setters, mode changes, resets and FMU states. Its invariant is FmiFuzz's.

Quick run (in ./run-tests): QUICK_EXAMPLES examples of up to 40 calls, about 30 s,
derandomized (the same cases every run). Long run: FUZZ_LONG=1 [FUZZ_MINUTES=20]
.venv/bin/python -m pytest tests/python/test_fuzz_api.py -s  (random seed, runs for the
given time). Both print the figures (examples, calls, time, statuses) and write them to
out/fuzz_stats.json (the README quotes the last long run)."""

import json
import math
import os
import pathlib
import tempfile
import time
from collections import Counter
from ctypes import byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p, create_string_buffer

import pytest
from hypothesis import HealthCheck, Phase, settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, rule, run_state_machine_as_test

from conftest import DISCARD, ENV_SENTINEL, ERROR, FATAL, IDS, OK, PENDING, ROOT, WARNING, CallbackFunctions, Raw
from slave_helpers import ME_FUNCTIONS, EventInfo, bind_model_exchange, build_testmodel_dir, has_model_exchange

FUZZ_LONG = os.environ.get("FUZZ_LONG", "") not in ("", "0")
FUZZ_MINUTES = float(os.environ.get("FUZZ_MINUTES", "20"))
QUICK_EXAMPLES = int(os.environ.get("FUZZ_EXAMPLES", "300"))
CALL_LIMIT_S = 10.0
MAX_LIVE = 4
STATS = Counter()
BY_FUNCTION = Counter()
BY_STATUS = Counter()

U32 = st.integers(0, 2**32 - 1)
I32 = st.integers(-(2**31), 2**31 - 1)
WEIRD_FLOATS = st.sampled_from(
    [
        0.0,
        -0.0,
        1.0,
        -1.0,
        math.nan,
        -math.nan,
        math.inf,
        -math.inf,
        1e300,
        -1e300,
        1.7976931348623157e308,
        5e-324,
        -5e-324,
        1e-300,
        1e9,
        -1e9,
        16.0,
        17.0,
        0.5,
        1e-5,
    ]
)
FLOATS = st.one_of(WEIRD_FLOATS, st.floats(allow_nan=True, allow_infinity=True), st.floats(-1e3, 1e3))
STEP_SIZES = st.one_of(
    st.sampled_from([0.01, 0.05, 0.1, 0.5, 1.0, 2.5, 10.0]), WEIRD_FLOATS, st.floats(-10, 30, allow_nan=False)
)


def _special_files():
    d = pathlib.Path(tempfile.mkdtemp(prefix="fuzz_files_"))
    fifo = d / "fifo"
    try:
        os.mkfifo(fifo)
    except OSError:  # pragma: no cover
        fifo = d
    (d / "junk.json").write_bytes(b'{"name": 1, \xff\xfe garbage')
    (d / "empty.json").write_bytes(b"")
    (d / "array.json").write_bytes(b"[" * 100000)  # deep nesting for the JSON parser
    return d, fifo


SPECIAL_DIR, FIFO = _special_files()
VEHICLE_FILES = [
    b"",
    b"reference_vehicle.json",
    b"/nonexistent/vehicle.json",
    b"x" * 100_000,
    b"/dev/zero",
    b"/dev/urandom",
    b"/tmp",
    str(FIFO).encode(),
    str(SPECIAL_DIR / "junk.json").encode(),
    str(SPECIAL_DIR / "empty.json").encode(),
    str(SPECIAL_DIR / "array.json").encode(),
    b"\xff\xfe not utf-8",
    b"%s%s%n%x",
    b"../../../../etc/passwd",
    "r\u00e9f\u00e9rence.json".encode(),
]
STRINGS = st.one_of(st.sampled_from(VEHICLE_FILES), st.binary(max_size=64).map(lambda b: b.replace(b"\0", b"")))
NAMES = st.sampled_from([b"fuzz", b"", None, b"n" * 100_000, b"\xff\xfe", b"%s%n", "\u00e9t\u00e9".encode()])
CATEGORIES = st.sampled_from(
    [
        b"logAll",
        b"logStatusError",
        b"logStatusDiscard",
        b"logStatusWarning",
        b"logEvents",
        b"logStep",
        b"logPhases",
        b"",
        b"unknownCategory",
        b"\xff",
        None,
    ]
)


class Handle:
    def __init__(self, fmu_id, ptr):
        self.fmu_id, self.ptr = fmu_id, ptr
        self.t = 0.0  # the fuzzer's guess of the instance time (for plausible tc)
        self.states = []  # FMU-state pointers this instance returned and we did not free
        self.freed_states = []


class FmiFuzz(RuleBasedStateMachine):
    raws = None  # set by the test: {fmu_id: conftest.Raw}

    def __init__(self):
        super().__init__()
        self.handles = []
        # Serialized states seen in this example, per FMU (per example: hypothesis replays
        # an example from its draws alone, so nothing may carry over between examples).
        self.blobs = {i: [] for i in IDS}
        self.logger_given = False
        for r in self.raws.values():
            r.messages.clear()
        STATS["examples"] += 1

    # ---- the invariant ------------------------------------------------------------------

    def call(self, fmu_id, fname, handle, *args):
        raw = self.raws[fmu_id]
        mark = len(raw.messages)
        t0 = time.monotonic()
        res = getattr(raw.lib, fname)(*args)
        dt = time.monotonic() - t0
        STATS["calls"] += 1
        BY_FUNCTION[fname] += 1
        assert dt < CALL_LIMIT_S, f"{fname} took {dt:.1f} s (hang?)"
        new = raw.messages[mark:]
        for m in new:
            assert m["fmt"] == b"%s" and m["category"] and m["env"] == ENV_SENTINEL, m
            assert m["status"] in (OK, WARNING, DISCARD, ERROR, FATAL), m
        if isinstance(res, int) and fname not in ("fmi2Instantiate",):
            assert res in (OK, WARNING, DISCARD, ERROR, FATAL, PENDING), (fname, res)
            BY_STATUS[res] += 1
            if res != OK and handle is not None:
                assert any(m["status"] == res for m in new), (fname, res, new[-3:])
            if handle is None:
                assert res == ERROR, (fname, res)
        if fname == "fmi2Instantiate" and not res and self.logger_given:
            assert any(m["status"] == ERROR for m in new), ("fmi2Instantiate refused silently", new)
        del raw.messages[:]  # keep memory flat over a long run
        return res

    def pick(self, data, allow_null=True):
        """A live handle (mostly) or NULL (sometimes)."""
        if not self.handles or (allow_null and data.draw(st.integers(0, 9), label="null?") == 0):
            return None
        return self.handles[data.draw(st.integers(0, len(self.handles) - 1), label="handle")]

    def fmu_of(self, data, h):
        return h.fmu_id if h is not None else data.draw(st.sampled_from(IDS), label="fmu")

    def vrs_of(self, data, fmu_id, kind):
        raw = self.raws[fmu_id]
        own = [v.valueReference for v in raw.md.modelVariables if v.type == kind]
        every = [v.valueReference for v in raw.md.modelVariables]
        own = own or every  # the controller has no String variable
        return data.draw(
            st.lists(st.one_of(st.sampled_from(own), st.sampled_from(every), U32), min_size=1, max_size=6), label="vrs"
        )

    # ---- creation and destruction ---------------------------------------------------------

    @initialize()
    def start_with_one_instance_of_each(self):
        for fmu_id in IDS:
            raw = self.raws[fmu_id]
            ptr = self.call(
                fmu_id,
                "fmi2Instantiate",
                None,
                b"first",
                1,
                raw.guid.encode(),
                raw.resource_uri.encode(),
                byref(raw.callbacks),
                0,
                0,
            )
            assert ptr, raw.messages
            self.handles.append(Handle(fmu_id, ptr))

    @rule(data=st.data())
    def instantiate(self, data):
        fmu_id = data.draw(st.sampled_from(IDS), label="fmu")
        raw = self.raws[fmu_id]
        other = self.raws[[i for i in IDS if i != fmu_id][0]]
        name = data.draw(NAMES, label="name")
        fmu_type = data.draw(st.sampled_from([1, 1, 1, 0, 2, -1, 2**31 - 1]), label="fmuType")
        guid = data.draw(
            st.sampled_from([raw.guid.encode()] * 3 + [other.guid.encode(), b"", None, b"{x}"]), label="guid"
        )
        res = data.draw(
            st.sampled_from(
                [raw.resource_uri.encode()] * 3
                + [
                    None,
                    b"",
                    b"http://x/y",
                    b"file:///nonexistent",
                    b"file:///a%zz",
                    b"file:" + b"/x" * 50_000,
                    b"/tmp",
                ]
            ),
            label="resources",
        )
        cb_kind = data.draw(st.sampled_from(["ok"] * 6 + ["null", "no-logger"]), label="callbacks")
        cb = byref(raw.callbacks) if cb_kind == "ok" else None if cb_kind == "null" else byref(CallbackFunctions())
        visible, logging_on = data.draw(I32, label="visible"), data.draw(I32, label="loggingOn")
        self.logger_given = cb_kind == "ok"
        ptr = self.call(fmu_id, "fmi2Instantiate", None, name, fmu_type, guid, res, cb, visible, logging_on)
        self.logger_given = False
        if ptr:
            me = raw.md.modelExchange is not None
            assert cb_kind == "ok" and name not in (None, b"") and guid == raw.guid.encode()
            assert fmu_type == 1 or (fmu_type == 0 and me), (fmu_type, me)
            self.handles.append(Handle(fmu_id, ptr))
            if len(self.handles) > MAX_LIVE:
                h = self.handles.pop(0)
                self.call(h.fmu_id, "fmi2FreeInstance", h, h.ptr)
        elif cb_kind == "ok":
            # Refused with a logger: the refusal was logged (checked on the recorded messages).
            STATS["instantiate_refused"] += 1

    @rule(data=st.data())
    def free_instance(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        self.call(fmu_id, "fmi2FreeInstance", h, None if h is None else h.ptr)
        if h is not None:
            self.handles.remove(h)

    # ---- lifecycle ----------------------------------------------------------------------

    @rule(data=st.data())
    def lifecycle(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        f = data.draw(
            st.sampled_from(
                [
                    "fmi2SetupExperiment",
                    "fmi2EnterInitializationMode",
                    "fmi2ExitInitializationMode",
                    "fmi2Terminate",
                    "fmi2Reset",
                ]
            ),
            label="function",
        )
        if f == "fmi2SetupExperiment":
            start = data.draw(st.one_of(st.just(0.0), FLOATS), label="start")
            args = (data.draw(I32), data.draw(FLOATS), start, data.draw(st.sampled_from([0, 1, -7])), data.draw(FLOATS))
            r = self.call(fmu_id, f, h, c, *args)
            if h is not None and r == OK:
                h.t = start
        else:
            r = self.call(fmu_id, f, h, c)
            if h is not None and f == "fmi2Reset" and r == OK:
                h.t = 0.0

    @rule(data=st.data())
    def initialize_properly(self, data):
        """The happy path, so that the deep states (stepping, discards) are reached often."""
        h = self.pick(data, allow_null=False)
        if h is None:
            return
        raw = self.raws[h.fmu_id]
        if self.call(h.fmu_id, "fmi2Reset", h, h.ptr) != OK:
            return
        h.t = 0.0
        stop = data.draw(st.sampled_from([0, 0, 1]), label="stopDefined")
        self.call(
            h.fmu_id, "fmi2SetupExperiment", h, h.ptr, 0, 0.0, 0.0, stop, data.draw(st.sampled_from([1.0, 20.0, 520.0]))
        )
        self.call(h.fmu_id, "fmi2EnterInitializationMode", h, h.ptr)
        if data.draw(st.booleans(), label="set params"):
            self.set_values(data, h)
        self.call(h.fmu_id, "fmi2ExitInitializationMode", h, h.ptr)
        del raw

    # ---- getters and setters --------------------------------------------------------------

    @rule(data=st.data())
    def set_values(self, data, h=None):
        h = h or self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        kind = data.draw(st.sampled_from(["Real", "Real", "Integer", "Boolean", "String"]), label="type")
        vrs = self.vrs_of(data, fmu_id, kind)
        n = len(vrs)
        if kind == "Real":
            vals = (c_double * n)(*data.draw(st.lists(FLOATS, min_size=n, max_size=n)))
        elif kind in ("Integer", "Boolean"):
            vals = (c_int * n)(
                *data.draw(
                    st.lists(
                        st.one_of(st.sampled_from([0, 1, -1, 16, 17, 2**31 - 1, -(2**31)]), I32), min_size=n, max_size=n
                    )
                )
            )
        else:
            vals = (c_char_p * n)(*data.draw(st.lists(st.one_of(STRINGS, st.none()), min_size=n, max_size=n)))
        shape = data.draw(
            st.sampled_from(["full", "full", "full", "n0-null", "null-vr", "null-values", "fewer"]), label="shape"
        )
        vr_arr = (c_uint * n)(*vrs)
        if shape == "n0-null":
            vr_arr, vals, n = None, None, 0
        elif shape == "null-vr":
            vr_arr = None
        elif shape == "null-values":
            vals = None
        elif shape == "fewer":
            n = data.draw(st.integers(0, n))
        self.call(fmu_id, f"fmi2Set{kind}", h, c, vr_arr, n, vals)

    @rule(data=st.data())
    def get_values(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        kind = data.draw(st.sampled_from(["Real", "Real", "Integer", "Boolean", "String"]), label="type")
        vrs = self.vrs_of(data, fmu_id, kind)
        n = len(vrs)
        ctype = {"Real": c_double, "Integer": c_int, "Boolean": c_int, "String": c_char_p}[kind]
        out = (ctype * n)()
        vr_arr = (c_uint * n)(*vrs)
        shape = data.draw(st.sampled_from(["full", "full", "n0-null", "null-vr", "null-values"]), label="shape")
        if shape == "n0-null":
            vr_arr, out, n = None, None, 0
        elif shape == "null-vr":
            vr_arr = None
        elif shape == "null-values":
            out = None
        r = self.call(fmu_id, f"fmi2Get{kind}", h, c, vr_arr, n, out)
        if r == OK and kind == "String" and out is not None:
            for p in out:  # the pointers handed out are readable C strings
                assert p is not None
                len(p)

    # ---- stepping -------------------------------------------------------------------------

    @rule(data=st.data())
    def do_step(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        guess = 0.0 if h is None else h.t
        tc = data.draw(st.one_of(st.just(guess), st.just(guess), st.just(guess + 1e-12), FLOATS), label="tc")
        step = data.draw(STEP_SIZES, label="h")
        r = self.call(fmu_id, "fmi2DoStep", h, c, tc, step, data.draw(I32, label="noSetFMUStatePriorToCurrentPoint"))
        if h is not None and r in (OK, WARNING):
            h.t = tc + step

    @rule(data=st.data())
    def step_many(self, data):
        h = self.pick(data, allow_null=False)
        if h is None:
            return
        step = data.draw(st.sampled_from([0.01, 0.1, 0.5, 1.0, 5.0]), label="h")
        for _ in range(data.draw(st.integers(1, 30), label="steps")):
            r = self.call(h.fmu_id, "fmi2DoStep", h, h.ptr, h.t, step, 1)
            if r not in (OK, WARNING):
                break
            h.t += step

    @rule(data=st.data())
    def status_queries(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        kind = data.draw(st.one_of(st.integers(0, 3), I32), label="kind")
        f, ctype = data.draw(
            st.sampled_from(
                [
                    ("fmi2GetStatus", c_int),
                    ("fmi2GetRealStatus", c_double),
                    ("fmi2GetIntegerStatus", c_int),
                    ("fmi2GetBooleanStatus", c_int),
                    ("fmi2GetStringStatus", c_char_p),
                ]
            ),
            label="function",
        )
        out = None if data.draw(st.integers(0, 4), label="null out") == 0 else ctype()
        self.call(fmu_id, f, h, c, kind, None if out is None else byref(out))

    @rule(data=st.data())
    def unsupported_and_platform(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        raw = self.raws[fmu_id]
        f = data.draw(
            st.sampled_from(
                [
                    "fmi2GetDirectionalDerivative",
                    "fmi2SetRealInputDerivatives",
                    "fmi2GetRealOutputDerivatives",
                    "fmi2CancelStep",
                    "fmi2GetTypesPlatform",
                    "fmi2GetVersion",
                ]
            ),
            label="function",
        )
        if f == "fmi2GetDirectionalDerivative":
            self.call(fmu_id, f, h, c, None, 0, None, 0, None, None)
        elif f in ("fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives"):
            vr, order, val = (
                (c_uint * 1)(data.draw(U32)),
                (c_int * 1)(data.draw(I32)),
                (c_double * 1)(data.draw(FLOATS)),
            )
            self.call(fmu_id, f, h, c, vr, 1, order, val)
        elif f == "fmi2CancelStep":
            self.call(fmu_id, f, h, c)
        else:
            s = getattr(raw.lib, f)()
            STATS["calls"] += 1
            BY_FUNCTION[f] += 1
            assert s in (b"default", b"2.0")

    @rule(data=st.data())
    def debug_logging(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        cats = data.draw(st.lists(CATEGORIES, max_size=4), label="categories")
        arr = (c_char_p * len(cats))(*cats) if cats else None
        n = len(cats)
        if data.draw(st.integers(0, 5)) == 0:
            arr, n = None, data.draw(st.integers(0, 3))  # NULL array, maybe with n > 0
        self.call(fmu_id, "fmi2SetDebugLogging", h, c, data.draw(I32), n, arr)

    # ---- FMU states ---------------------------------------------------------------------------

    def state_arg(self, data, h, allow_freed=True):
        """An FMU-state pointer: one of this instance's, another's, a freed one, made up, NULL.
        A freed address may be reused by a later snapshot (the allocator's choice, not the
        draws'): where the outcome changes what the fuzzer tracks, freed ones are not drawn."""
        choices = ["null", "made-up"]
        if h is not None and h.states:
            choices += ["own"] * 4
        if allow_freed and h is not None and h.freed_states:
            choices.append("freed")
        if any(o.states for o in self.handles if o is not h):
            choices.append("foreign")
        k = data.draw(st.sampled_from(choices), label="state")
        if k == "own":
            return data.draw(st.sampled_from(h.states))
        if k == "freed":
            return data.draw(st.sampled_from(h.freed_states))
        if k == "foreign":
            return data.draw(st.sampled_from([s for o in self.handles if o is not h for s in o.states]))
        if k == "made-up":
            return data.draw(st.sampled_from([1, 8, 0xDEADBEEF, 2**47, 2**64 - 8]))
        return None

    @rule(data=st.data())
    def fmu_states(self, data):
        h = self.pick(data)
        fmu_id = self.fmu_of(data, h)
        c = None if h is None else h.ptr
        f = data.draw(
            st.sampled_from(["get", "get", "set", "set", "free", "size", "serialize", "deserialize", "deserialize"]),
            label="function",
        )
        if f in ("get", "free"):
            slot_kind = data.draw(st.sampled_from(["new", "new", "existing", "null-slot", "made-up"]), label="slot")
            slot = c_void_p(None)
            if slot_kind == "existing":
                slot = c_void_p(self.state_arg(data, h, allow_freed=False))
            elif slot_kind == "made-up":
                slot = c_void_p(0xDEADBEEF)
            fname = "fmi2GetFMUstate" if f == "get" else "fmi2FreeFMUstate"
            before = slot.value
            r = self.call(fmu_id, fname, h, c, None if slot_kind == "null-slot" else byref(slot))
            if h is not None and r == OK and slot_kind != "null-slot":
                if f == "get" and slot.value and slot.value not in h.states:
                    h.states.append(slot.value)
                if f == "free" and before in h.states:
                    assert slot.value is None
                    h.states.remove(before)
                    h.freed_states.append(before)
        elif f == "set":
            self.call(fmu_id, "fmi2SetFMUstate", h, c, self.state_arg(data, h))
        elif f == "size":
            size = c_size_t()
            null = data.draw(st.integers(0, 4)) == 0
            self.call(
                fmu_id, "fmi2SerializedFMUstateSize", h, c, self.state_arg(data, h), None if null else byref(size)
            )
        elif f == "serialize":
            s = self.state_arg(data, h, allow_freed=False)
            size = c_size_t()
            declared = data.draw(st.sampled_from(["exact", "exact", "short", "zero"]), label="declared")
            n = 0
            if (
                h is not None
                and s in (h.states or [])
                and self.call(fmu_id, "fmi2SerializedFMUstateSize", h, c, s, byref(size)) == OK
            ):
                n = size.value
            buf = create_string_buffer(max(n, 1))
            want = n if declared == "exact" else max(n - 1, 0) if declared == "short" else 0
            r = self.call(fmu_id, "fmi2SerializeFMUstate", h, c, s, buf, want)
            if r == OK and n:
                blobs = self.blobs[fmu_id]
                blobs.append(buf.raw[:n])
                del blobs[:-8]
        else:
            blob = self.blob(data, fmu_id)
            slot = c_void_p(None) if data.draw(st.booleans()) else c_void_p(self.state_arg(data, h, allow_freed=False))
            declared = len(blob) if data.draw(st.integers(0, 3)) else data.draw(st.integers(0, len(blob)))
            null_bytes = data.draw(st.integers(0, 9)) == 0
            r = self.call(
                fmu_id,
                "fmi2DeSerializeFMUstate",
                h,
                c,
                None if null_bytes else blob,
                declared,
                None if data.draw(st.integers(0, 9)) == 0 else byref(slot),
            )
            if h is not None and r == OK and slot.value and slot.value not in h.states:
                h.states.append(slot.value)

    def blob(self, data, fmu_id):
        """Bytes for fmi2DeSerializeFMUstate: a seen state (maybe mutated, truncated, of the
        other FMU) or random."""
        other = [i for i in IDS if i != fmu_id][0]
        pool = self.blobs[fmu_id] + self.blobs[other]
        kind = data.draw(
            st.sampled_from(["random", "empty"] + (["seen", "flipped", "truncated", "json-edit"] * 2 if pool else [])),
            label="blob",
        )
        if kind == "random":
            return data.draw(st.binary(max_size=200))
        if kind == "empty":
            return b""
        b = bytearray(data.draw(st.sampled_from(pool)))
        if kind == "flipped":
            for _ in range(data.draw(st.integers(1, 4))):
                i = data.draw(st.integers(0, len(b) - 1))
                b[i] ^= 1 << data.draw(st.integers(0, 7))
        elif kind == "truncated":
            b = b[: data.draw(st.integers(0, len(b)))]
        elif kind == "json-edit":
            # Keep the header valid and replace one number of the JSON payload by something wild.
            import re

            text = bytes(b[28 + 36 :])  # header 28 bytes, layer part 36
            nums = list(re.finditer(rb"-?\d+(\.\d+)?(e-?\d+)?", text))
            if nums:
                m = nums[data.draw(st.integers(0, len(nums) - 1))]
                repl = data.draw(
                    st.sampled_from(
                        [
                            b"-1",
                            b"0",
                            b"1e308",
                            b"-1e308",
                            b"99999999999",
                            b"1e999",
                            b"null",
                            b'"x"',
                            b"[]",
                            b"3",
                            b"-0.0",
                            b"18446744073709551615",
                        ]
                    )
                )
                text = text[: m.start()] + repl + text[m.end() :]
                payload = bytes(b[28 : 28 + 36]) + text
                b = bytearray(b[:20]) + len(payload).to_bytes(8, "little") + payload
        return bytes(b)

    def teardown(self):
        for h in self.handles:
            self.call(h.fmu_id, "fmi2FreeInstance", h, h.ptr)
        self.handles.clear()


def run_fuzzer(raws, examples, seconds, derandomize):
    FmiFuzz.raws = raws
    STATS.clear(), BY_FUNCTION.clear(), BY_STATUS.clear()
    t0 = time.monotonic()
    done = 0
    # A long run repeats batches of examples (random seeds) until the time is up.
    while True:
        s = settings(
            max_examples=examples,
            stateful_step_count=40,
            deadline=None,
            database=None,
            derandomize=derandomize,
            suppress_health_check=list(HealthCheck),
            phases=[Phase.explicit, Phase.generate, Phase.shrink],
            print_blob=True,
        )
        run_state_machine_as_test(FmiFuzz, settings=s)
        done += 1
        if seconds is None or time.monotonic() - t0 > seconds:
            break
    elapsed = time.monotonic() - t0
    figures = dict(
        mode="long" if seconds else "quick",
        examples=STATS["examples"],
        calls=STATS["calls"],
        seconds=round(elapsed, 1),
        findings=0,
        batches=done,
        statuses={
            ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"][k]: v for k, v in sorted(BY_STATUS.items())
        },
        functions_called=len(BY_FUNCTION),
        calls_by_function=dict(sorted(BY_FUNCTION.items())),
    )
    out = ROOT / "out"
    out.mkdir(exist_ok=True)
    (out / f"fuzz_stats_{figures['mode']}.json").write_text(json.dumps(figures, indent=1) + "\n")
    print(
        f"\nfuzz ({figures['mode']}): {figures['examples']} examples, {figures['calls']} calls of "
        f"{figures['functions_called']} functions in {elapsed:.1f} s; statuses {figures['statuses']}; no finding"
    )
    return figures


@pytest.mark.skipif(FUZZ_LONG, reason="FUZZ_LONG=1: the long run below replaces the quick one")
def test_fuzz_api_quick(raws):
    f = run_fuzzer(raws, QUICK_EXAMPLES, None, derandomize=True)
    assert f["functions_called"] == 34, sorted(BY_FUNCTION)


@pytest.mark.skipif(not FUZZ_LONG, reason="long fuzzing run: set FUZZ_LONG=1 (FUZZ_MINUTES, default 20)")
def test_fuzz_api_long(raws):
    f = run_fuzzer(raws, 500, FUZZ_MINUTES * 60, derandomize=False)
    assert f["functions_called"] == 34


# ---- Model Exchange ------------------------------------------------------------------------


class MeFuzz(RuleBasedStateMachine):
    """See the module documentation. `raws`: {key: conftest.Raw} with the ME functions bound."""

    raws = None

    def __init__(self):
        super().__init__()
        self.handles = []
        self.blobs = {k: [] for k in self.raws}
        self.logger_given = False
        for r in self.raws.values():
            r.messages.clear()
        STATS["me_examples"] += 1

    call = FmiFuzz.call
    pick = FmiFuzz.pick

    def key_of(self, data, h):
        return h.fmu_id if h is not None else data.draw(st.sampled_from(sorted(self.raws)), label="fmu")

    def nx_ni(self, key):
        md = self.raws[key].md
        return len(md.derivatives), md.numberOfEventIndicators

    def new_instance(self, key, fmu_type):
        raw = self.raws[key]
        ptr = self.call(
            key, "fmi2Instantiate", None, b"me", fmu_type, raw.guid.encode(), raw.resource_uri.encode(),
            byref(raw.callbacks), 0, 0,
        )  # fmt: skip
        assert ptr, raw.messages[-3:]
        self.handles.append(Handle(key, ptr))
        if len(self.handles) > MAX_LIVE:
            old = self.handles.pop(0)
            self.call(old.fmu_id, "fmi2FreeInstance", old, old.ptr)

    @initialize()
    def one_model_exchange_instance_of_each(self):
        for key in sorted(self.raws):
            self.new_instance(key, 0)

    @rule(data=st.data())
    def instantiate(self, data):
        key = data.draw(st.sampled_from(sorted(self.raws)), label="fmu")
        self.new_instance(key, data.draw(st.sampled_from([0, 0, 0, 1]), label="fmuType"))

    @rule(data=st.data())
    def free_instance(self, data):
        h = self.pick(data)
        key = self.key_of(data, h)
        self.call(key, "fmi2FreeInstance", h, None if h is None else h.ptr)
        if h is not None:
            self.handles.remove(h)

    @rule(data=st.data())
    def into_continuous_time(self, data):
        """The happy path: reset, initialization, event iteration, Continuous-Time Mode."""
        h = self.pick(data, allow_null=False)
        if h is None or self.call(h.fmu_id, "fmi2Reset", h, h.ptr) != OK:
            return
        self.call(h.fmu_id, "fmi2SetupExperiment", h, h.ptr, 0, 0.0, 0.0, 0, 0.0)
        self.call(h.fmu_id, "fmi2EnterInitializationMode", h, h.ptr)
        self.call(h.fmu_id, "fmi2ExitInitializationMode", h, h.ptr)
        info = EventInfo()
        for _ in range(data.draw(st.integers(0, 3), label="passes")):
            self.call(h.fmu_id, "fmi2NewDiscreteStates", h, h.ptr, byref(info))
        if data.draw(st.booleans(), label="enter CT"):
            self.call(h.fmu_id, "fmi2EnterContinuousTimeMode", h, h.ptr)

    @rule(data=st.data())
    def lifecycle(self, data):
        h = self.pick(data)
        key = self.key_of(data, h)
        f = data.draw(
            st.sampled_from(["fmi2Terminate", "fmi2Reset", "fmi2EnterEventMode", "fmi2EnterContinuousTimeMode"]),
            label="function",
        )
        self.call(key, f, h, None if h is None else h.ptr)

    @rule(data=st.data())
    def vectors(self, data):
        """fmi2Set/GetContinuousStates, fmi2GetDerivatives, fmi2GetEventIndicators,
        fmi2GetNominalsOfContinuousStates with any length and NULL or adequate arrays."""
        h = self.pick(data)
        key = self.key_of(data, h)
        c = None if h is None else h.ptr
        nx, ni = self.nx_ni(key)
        f = data.draw(
            st.sampled_from(
                [
                    "fmi2SetContinuousStates",
                    "fmi2GetContinuousStates",
                    "fmi2GetDerivatives",
                    "fmi2GetEventIndicators",
                    "fmi2GetNominalsOfContinuousStates",
                ]
            ),
            label="function",
        )
        right = ni if f == "fmi2GetEventIndicators" else nx
        n = data.draw(st.sampled_from([right, right, right, 0, max(right - 1, 0), right + 1, 2**40]), label="n")
        if n > 64 or data.draw(st.integers(0, 9), label="null?") == 0:
            arr = None
        else:
            arr = (c_double * max(n, 1))(*data.draw(st.lists(FLOATS, min_size=max(n, 1), max_size=max(n, 1))))
        self.call(key, f, h, c, arr, n)

    @rule(data=st.data())
    def set_time(self, data):
        h = self.pick(data)
        key = self.key_of(data, h)
        self.call(key, "fmi2SetTime", h, None if h is None else h.ptr, data.draw(FLOATS, label="time"))

    @rule(data=st.data())
    def events(self, data):
        h = self.pick(data)
        key = self.key_of(data, h)
        c = None if h is None else h.ptr
        if data.draw(st.booleans(), label="which"):
            info = EventInfo()
            self.call(key, "fmi2NewDiscreteStates", h, c, None if data.draw(st.integers(0, 5)) == 0 else byref(info))
        else:
            enter, term = c_int(7), c_int(7)
            a = None if data.draw(st.integers(0, 5)) == 0 else byref(enter)
            b = None if data.draw(st.integers(0, 5)) == 0 else byref(term)
            self.call(key, "fmi2CompletedIntegratorStep", h, c, data.draw(I32, label="noSetPrior"), a, b)

    @rule(data=st.data())
    def values(self, data):
        """fmi2SetReal/fmi2SetBoolean/fmi2GetReal on the model's own value references (any
        mode: the settability rules of Event and Continuous-Time Mode)."""
        h = self.pick(data)
        key = self.key_of(data, h)
        c = None if h is None else h.ptr
        md = self.raws[key].md
        kind = data.draw(st.sampled_from(["Real", "Real", "Boolean"]), label="type")
        own = [v.valueReference for v in md.modelVariables if v.type == kind] or [0]
        vrs = data.draw(st.lists(st.one_of(st.sampled_from(own), U32), min_size=1, max_size=4), label="vrs")
        arr = (c_uint * len(vrs))(*vrs)
        if kind == "Boolean":
            vals = (c_int * len(vrs))(*data.draw(st.lists(I32, min_size=len(vrs), max_size=len(vrs))))
            self.call(key, "fmi2SetBoolean", h, c, arr, len(vrs), vals)
        elif data.draw(st.booleans(), label="set?"):
            vals = (c_double * len(vrs))(*data.draw(st.lists(FLOATS, min_size=len(vrs), max_size=len(vrs))))
            self.call(key, "fmi2SetReal", h, c, arr, len(vrs), vals)
        else:
            self.call(key, "fmi2GetReal", h, c, arr, len(vrs), (c_double * len(vrs))())

    @rule(data=st.data())
    def fmu_states(self, data):
        """Get, set, serialize and deserialize (seen, flipped, truncated, of another model)."""
        h = self.pick(data, allow_null=False)
        if h is None:
            return
        key, c = h.fmu_id, h.ptr
        f = data.draw(st.sampled_from(["roundtrip", "blob", "set"]), label="fmu state")
        if f == "roundtrip":
            s = c_void_p()
            if self.call(key, "fmi2GetFMUstate", h, c, byref(s)) != OK:
                return
            size = c_size_t()
            if self.call(key, "fmi2SerializedFMUstateSize", h, c, s, byref(size)) == OK:
                buf = create_string_buffer(size.value)
                if self.call(key, "fmi2SerializeFMUstate", h, c, s, buf, size.value) == OK:
                    self.blobs[key].append(buf.raw)
                    del self.blobs[key][:-4]
            if data.draw(st.booleans(), label="restore"):
                self.call(key, "fmi2SetFMUstate", h, c, s)
            self.call(key, "fmi2FreeFMUstate", h, c, byref(s))
        else:
            pool = [b for blobs in self.blobs.values() for b in blobs]
            if not pool:
                return
            b = bytearray(data.draw(st.sampled_from(pool), label="blob"))
            if data.draw(st.booleans(), label="mutate"):
                i = data.draw(st.integers(0, len(b) - 1))
                b[i] ^= 1 << data.draw(st.integers(0, 7))
            b = bytes(b[: data.draw(st.integers(0, len(b)), label="length")])
            s = c_void_p()
            if self.call(key, "fmi2DeSerializeFMUstate", h, c, b, len(b), byref(s)) == OK:
                if f == "set":
                    self.call(key, "fmi2SetFMUstate", h, c, s)
                self.call(key, "fmi2FreeFMUstate", h, c, byref(s))

    def teardown(self):
        for h in self.handles:
            self.call(h.fmu_id, "fmi2FreeInstance", h, h.ptr)
        self.handles.clear()


@pytest.fixture(scope="module")
def me_raws(raws, xml_roots, tmp_path_factory):
    """The test model and every dist FMU with <ModelExchange>, ME functions bound."""
    from fmpy import read_model_description

    d = build_testmodel_dir(tmp_path_factory.mktemp("fmi_testmodel"))
    tm = Raw("fmi_testmodel", d, read_model_description(str(d)))
    out = {"fmi_testmodel": tm}
    out.update({i: raws[i] for i in IDS if has_model_exchange(xml_roots[i])})
    for r in out.values():
        assert bind_model_exchange(r.lib)
    return out


def test_fuzz_model_exchange_quick(me_raws):
    MeFuzz.raws = me_raws
    STATS.clear(), BY_FUNCTION.clear(), BY_STATUS.clear()
    t0 = time.monotonic()
    s = settings(
        max_examples=int(os.environ.get("FUZZ_ME_EXAMPLES", "150")),
        stateful_step_count=40,
        deadline=None,
        database=None,
        derandomize=not FUZZ_LONG,
        suppress_health_check=list(HealthCheck),
        phases=[Phase.explicit, Phase.generate, Phase.shrink],
        print_blob=True,
    )
    run_state_machine_as_test(MeFuzz, settings=s)
    me_called = sorted(f for f in BY_FUNCTION if f in ME_FUNCTIONS)
    print(
        f"\nME fuzz over {sorted(me_raws)}: {STATS['me_examples']} examples, {STATS['calls']} calls in "
        f"{time.monotonic() - t0:.1f} s; statuses {dict(sorted(BY_STATUS.items()))}; no finding"
    )
    assert me_called == sorted(ME_FUNCTIONS), me_called

"""A call-sequence fuzzer for FMI 2.0 co-simulation FMUs (issue 14).

It loads any list of `.fmu` files (their `binaries/linux64/*.so` through ctypes, their
`modelDescription.xml` for the variables), generates random call sequences from a seed, and
runs each sequence in its own process (`os.fork` after loading, so a sequence costs a fork, not
a load) under a timeout. Two modes:

- ``values``: legal and illegal call orders with legal pointers, bad values (NaN, ±inf, 1e300,
  huge and negative steps, wrong times, unknown value references, wrong types), FMU states
  saved, restored, overwritten, serialized, and serialized states truncated, bit-flipped,
  garbage, and from another FMU;
- ``pointers``: the pointer contract broken as hand-written masters break it: calls after
  `fmi2FreeInstance`, double free, freed, NULL, made-up and stale FMU states, another
  instance's states, another FMU's instances and states, made-up instance handles.

Every output array (values, the serialized-state buffer, every out-parameter) sits between
guard cells whose contents are checked after each call. A sequence fails when its process dies
on a signal, hangs past the timeout, a guard cell changed, an FMU returned a status that is not
an fmi2Status, an fmi2Error/fmi2Fatal of a live instance with a logger came without a log
record, or the witness instance (an instance set up before the sequence and never named by it)
is not exactly as it was afterwards.

A sequence is plain data (a list of JSON-able ops), so a failing one is saved as a regression
file and replayed (`tests/fuzz/regressions/*.json`, see `tests/python/test_fuzz.py`).

Usage: ``python tests/fuzz/fmi2fuzz.py [--mode values|pointers|both] [--sequences N]
[--seed S] [--timeout T] FMU...`` prints the figures (sequences, calls, statuses per FMU and
mode) and exits non-zero on any failure; ``--save DIR`` writes each failing sequence there
(minimized).
"""

import argparse
import ctypes as C
import json
import math
import os
import platform
import random
import select
import signal
import struct
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

# fmi2Status values.
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

GUARD = 4  # guard cells on each side of every output array
REAL_SENTINEL = struct.unpack("<d", struct.pack("<Q", 0x7FF4_DEAD_BEEF_0BAD))[0]
INT_SENTINEL = 0x5A5A_5A5A
BYTE_SENTINEL = 0xA5

# The exit codes of a sequence's process (anything else, or a signal, is a crash).
EXIT_PASSED = 0
EXIT_VIOLATION = 3
EXIT_FUZZER_BUG = 4

# On x86-64 System V a variadic call passes its first arguments as a fixed-argument call
# does, so a logger declared with the "%s" argument reads the message (as the Rust tests do).
LOGGER_READS_ARG = platform.machine() in ("x86_64", "AMD64") and sys.platform.startswith("linux")


class Callbacks(C.Structure):
    _fields_ = [
        ("logger", C.c_void_p),
        ("allocateMemory", C.c_void_p),
        ("freeMemory", C.c_void_p),
        ("stepFinished", C.c_void_p),
        ("componentEnvironment", C.c_void_p),
    ]


if LOGGER_READS_ARG:
    LOGGER_T = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p, C.c_char_p)
else:
    LOGGER_T = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p)

# Log records of the running sequence: (status, category, message).
LOG = []


def _logger(env, name, status, category, fmt, arg=None):
    msg = arg if LOGGER_READS_ARG else fmt
    LOG.append((status, (category or b"").decode(errors="replace"), (msg or b"").decode(errors="replace"), fmt))


LOGGER = LOGGER_T(_logger)

P = C.c_void_p
SZ = C.c_size_t
U32P = C.POINTER(C.c_uint)
I32P = C.POINTER(C.c_int)
F64P = C.POINTER(C.c_double)
SIGNATURES = {
    "fmi2GetTypesPlatform": (C.c_char_p, []),
    "fmi2GetVersion": (C.c_char_p, []),
    "fmi2SetDebugLogging": (C.c_int, [P, C.c_int, SZ, P]),
    "fmi2Instantiate": (P, [C.c_char_p, C.c_int, C.c_char_p, C.c_char_p, P, C.c_int, C.c_int]),
    "fmi2FreeInstance": (None, [P]),
    "fmi2SetupExperiment": (C.c_int, [P, C.c_int, C.c_double, C.c_double, C.c_int, C.c_double]),
    "fmi2EnterInitializationMode": (C.c_int, [P]),
    "fmi2ExitInitializationMode": (C.c_int, [P]),
    "fmi2Terminate": (C.c_int, [P]),
    "fmi2Reset": (C.c_int, [P]),
    "fmi2GetReal": (C.c_int, [P, P, SZ, P]),
    "fmi2GetInteger": (C.c_int, [P, P, SZ, P]),
    "fmi2GetBoolean": (C.c_int, [P, P, SZ, P]),
    "fmi2GetString": (C.c_int, [P, P, SZ, P]),
    "fmi2SetReal": (C.c_int, [P, P, SZ, P]),
    "fmi2SetInteger": (C.c_int, [P, P, SZ, P]),
    "fmi2SetBoolean": (C.c_int, [P, P, SZ, P]),
    "fmi2SetString": (C.c_int, [P, P, SZ, P]),
    "fmi2GetFMUstate": (C.c_int, [P, P]),
    "fmi2SetFMUstate": (C.c_int, [P, P]),
    "fmi2FreeFMUstate": (C.c_int, [P, P]),
    "fmi2SerializedFMUstateSize": (C.c_int, [P, P, P]),
    "fmi2SerializeFMUstate": (C.c_int, [P, P, P, SZ]),
    "fmi2DeSerializeFMUstate": (C.c_int, [P, P, SZ, P]),
    "fmi2GetDirectionalDerivative": (C.c_int, [P, P, SZ, P, SZ, P, P]),
    "fmi2SetRealInputDerivatives": (C.c_int, [P, P, SZ, P, P]),
    "fmi2GetRealOutputDerivatives": (C.c_int, [P, P, SZ, P, P]),
    "fmi2DoStep": (C.c_int, [P, C.c_double, C.c_double, C.c_int]),
    "fmi2CancelStep": (C.c_int, [P]),
    "fmi2GetStatus": (C.c_int, [P, C.c_int, P]),
    "fmi2GetRealStatus": (C.c_int, [P, C.c_int, P]),
    "fmi2GetIntegerStatus": (C.c_int, [P, C.c_int, P]),
    "fmi2GetBooleanStatus": (C.c_int, [P, C.c_int, P]),
    "fmi2GetStringStatus": (C.c_int, [P, C.c_int, P]),
}


class Variable:
    def __init__(self, vr, name, vtype, causality, variability, start, lo, hi):
        self.vr, self.name, self.type = vr, name, vtype
        self.causality, self.variability = causality, variability
        self.start, self.min, self.max = start, lo, hi


class Fmu:
    """One FMU: its library (loaded once, in the parent) and its variables."""

    def __init__(self, path, workdir):
        self.path = str(path)
        root = ET.fromstring(zipfile.ZipFile(path).read("modelDescription.xml"))
        cs = root.find("CoSimulation")
        self.id = cs.get("modelIdentifier")
        self.guid = root.get("guid")
        self.can_state = cs.get("canGetAndSetFMUstate") == "true"
        self.vars = []
        for sv in root.find("ModelVariables"):
            el = sv[0]
            start = el.get("start")
            vtype = el.tag
            conv = {"Real": float, "Integer": int, "Boolean": lambda s: int(s == "true"), "String": str,
                    "Enumeration": int}[vtype]
            num = lambda k: float(el.get(k)) if el.get(k) is not None and vtype in ("Real", "Integer") else None
            self.vars.append(Variable(int(sv.get("valueReference")), sv.get("name"), vtype,
                                      sv.get("causality", "local"), sv.get("variability", "continuous"),
                                      conv(start) if start is not None else None, num("min"), num("max")))
        de = root.find("DefaultExperiment")
        self.step = float(de.get("stepSize", "0.01")) if de is not None else 0.01
        self.stop = float(de.get("stopTime", "1")) if de is not None else 1.0
        dest = Path(workdir) / self.id
        zipfile.ZipFile(path).extractall(dest)
        self.resources = (dest / "resources").as_uri()
        so = dest / "binaries" / "linux64" / f"{self.id}.so"
        self.lib = C.CDLL(str(so), mode=os.RTLD_LOCAL)
        self.f = {}
        for name, (res, args) in SIGNATURES.items():
            fn = getattr(self.lib, name)
            fn.restype, fn.argtypes = res, args
            self.f[name] = fn
        by_type = {}
        for v in self.vars:
            by_type.setdefault(v.type, []).append(v)
        self.by_type = by_type
        self.max_vr = max((v.vr for v in self.vars), default=0)

    def of(self, vtype, causality=None):
        return [v for v in self.by_type.get(vtype, []) if causality is None or v.causality in causality]


# ---------------------------------------------------------------------------------------------
# Generation: a sequence is a list of ops; each op is [name, args...] with plain values.

BAD_REALS = [math.nan, math.inf, -math.inf, 1e300, -1e300, 1e-300, -0.0, 5e-324, 1.7976931348623157e308]
BAD_INTS = [0, 1, 2, 3, -1, 2**31 - 1, -(2**31), 7, 100]


def _real_value(rng, v):
    r = rng.random()
    if r < 0.15:
        return rng.choice(BAD_REALS)
    if v is not None and v.start is not None and r < 0.55:
        return v.start if rng.random() < 0.5 else v.start * (1 + rng.uniform(-0.05, 0.05))
    if v is not None and v.min is not None and v.max is not None and r < 0.8:
        lo, hi = v.min, v.max
        if math.isfinite(lo) and math.isfinite(hi):
            return rng.uniform(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo))
    return rng.choice([0.0, 1.0, -1.0, 0.5, 10.0, 1e3, -1e6, rng.gauss(0, 1)])


def _int_value(rng, v):
    if v is not None and v.start is not None and rng.random() < 0.5:
        return int(v.start)
    if v is not None and v.min is not None and v.max is not None and rng.random() < 0.6:
        return rng.randint(int(v.min) - 1, int(v.max) + 1)
    return rng.choice(BAD_INTS)


def _vrs(rng, fmu, vtype, causality=None, allow_bad=True):
    pool = fmu.of(vtype, causality) or fmu.vars
    r = rng.random()
    if r < 0.05:
        return []
    if allow_bad and r < 0.12:
        return [rng.choice([fmu.max_vr + 1, 2**32 - 1, rng.randrange(2**32)])]
    if allow_bad and r < 0.2:
        return [rng.choice(fmu.vars).vr]  # any variable: often of another type
    if r < 0.3:
        return [v.vr for v in pool]  # all of them (thousands for the hoop)
    return [rng.choice(pool).vr for _ in range(rng.randint(1, 5))]


class Gen:
    """The generator's model of the sequence so far (what is a sensible next call)."""

    def __init__(self, rng, fmus, mode):
        self.rng, self.fmus, self.mode = rng, fmus, mode
        self.ops = []
        self.inst = []  # per instance: [fmu index, phase, time, freed]
        self.states = 0  # state slots created so far (slot k = k-th get/deserialize out var)
        self.blobs = 0  # serialized blobs
        self.pool = {"ready": READY, "fresh": FRESH}  # prepared instances not yet taken

    def pick_inst(self, live_only=True):
        live = [i for i, s in enumerate(self.inst) if not s[3]]
        if live_only and live:
            return self.rng.choice(live)
        if self.inst:
            return self.rng.randrange(len(self.inst))
        return -1

    def add(self, *op):
        self.ops.append(list(op))

    def instantiate(self, legal=True):
        rng = self.rng
        if legal and rng.random() < 0.85:
            kind = "ready" if rng.random() < 0.6 else "fresh"
            if self.pool[kind]:
                self.pool[kind] -= 1
                self.add("take", kind, self.pool[kind])
                self.inst.append([0, "step" if kind == "ready" else "instantiated", 0.0, False])
                return
        fi = 0 if (len(self.fmus) == 1 or rng.random() < 0.8) else rng.randrange(len(self.fmus))
        guid = "ok" if legal or rng.random() < 0.6 else rng.choice(["bad", "null", "other", "ok"])
        kind = 1 if legal or rng.random() < 0.8 else rng.choice([0, 2, -1])
        name = rng.choice(["fuzz", "", None, "n\u00e4me %s%n", "x" * 300]) if not legal else "fuzz"
        logger = legal or rng.random() < 0.8
        resource = "ok" if legal or rng.random() < 0.7 else rng.choice([None, "garbage", "file:///nonexistent/"])
        self.add("inst", fi, guid, kind, name, logger, resource, int(rng.random() < 0.5))
        ok = guid == "ok" and kind == 1
        self.inst.append([fi, "instantiated" if ok else "null", 0.0, not ok])

    def step_op(self, i, legal):
        rng = self.rng
        fmu = self.fmus[self.inst[i][0]]
        h = fmu.step * rng.choice([1, 1, 1, 0.5, 2, 0.1, 10])
        if not legal:
            h = rng.choice([h, 0.0, -h, math.nan, math.inf, 1e300, 1e-300, 1e6, 1e3, 100.0, 5e-324])
        tc = "now"
        if not legal and rng.random() < 0.3:
            tc = rng.choice([math.nan, -1.0, 1e300, 0.0, "now+h"])
        self.add("step", i, tc, h, int(rng.random() < 0.8))

    def legal_next(self, i):
        """A call that is legal for instance i in its phase (mostly)."""
        rng = self.rng
        s = self.inst[i]
        fmu = self.fmus[s[0]]
        phase = s[1]
        if phase == "instantiated":
            r = rng.random()
            if r < 0.3:
                self.add("set", i, "Real", _vrs(rng, fmu, "Real", ("parameter", "input"), False), None)
            elif r < 0.4:
                self.add("set", i, "Integer", _vrs(rng, fmu, "Integer", ("parameter", "input"), False), None)
            elif r < 0.5:
                self.add("debug", i, 1, rng.choice([[], ["logEvents"], ["logStatusError", "logStatusWarning"]]))
            else:
                self.add("setup", i, int(rng.random() < 0.3), rng.choice([1e-6, 1e-10]), 0.0,
                         int(rng.random() < 0.3), fmu.stop)
                self.add("enter", i)
                s[1] = "init"
        elif phase == "init":
            if rng.random() < 0.4:
                self.add("set", i, "Real", _vrs(rng, fmu, "Real", ("parameter", "input"), False), None)
            else:
                self.add("exit", i)
                s[1] = "step"
        elif phase == "step":
            r = rng.random()
            if r < 0.35:
                self.step_op(i, True)
            elif r < 0.55:
                self.add("set", i, "Real", _vrs(rng, fmu, "Real", ("input",), False), None)
            elif r < 0.7:
                self.add("get", i, rng.choice(["Real", "Real", "Integer", "Boolean"]), None)
            elif r < 0.8 and fmu.can_state:
                self.state_op(i)
            elif r < 0.85:
                self.add("status", i, rng.choice(["Real", "Boolean", "Integer", "String", "Status"]),
                         rng.randrange(4))
            elif r < 0.88:
                self.add("terminate", i)
                s[1] = "terminated"
            else:
                self.add("get", i, "Real", None)
        elif phase == "terminated":
            if rng.random() < 0.5:
                self.add("reset", i)
                s[1] = "instantiated"
            else:
                self.add("free", i)
                s[3] = True

    def state_op(self, i):
        rng = self.rng
        r = rng.random()
        if r < 0.35 or self.states == 0:
            # New state (out var NULL) or overwrite an existing one.
            slot = self.states if (self.states == 0 or rng.random() < 0.7) else rng.randrange(self.states)
            if slot == self.states:
                self.states += 1
            self.add("get_state", i, slot)
        elif r < 0.55:
            self.add("set_state", i, rng.randrange(self.states))
        elif r < 0.7:
            self.add("serialize", i, rng.randrange(self.states), rng.choice(["exact", "exact", "short", "long"]))
            self.blobs += 1
        elif r < 0.85 and self.blobs:
            mutation = rng.choice(["none", "none", "truncate", "flip", "garbage", "empty", "extend", "other_fmu"])
            self.add("deserialize", i, rng.randrange(self.blobs), mutation, rng.randrange(1 << 30), self.states)
            self.states += 1
        else:
            self.add("free_state", i, rng.randrange(self.states))

    def illegal(self, i):
        """Any call, in any phase, with bad values."""
        rng = self.rng
        fmu = self.fmus[self.inst[i][0]] if i >= 0 else self.fmus[0]
        r = rng.random()
        if r < 0.12:
            self.step_op(i, False)
        elif r < 0.3:
            vtype = rng.choice(["Real", "Real", "Integer", "Boolean", "String"])
            self.add("set", i, vtype, _vrs(rng, fmu, vtype), rng.randrange(1 << 30))
        elif r < 0.4:
            self.add("get", i, rng.choice(["Real", "Integer", "Boolean", "String"]), rng.randrange(1 << 30))
        elif r < 0.48:
            self.add("setup", i, int(rng.random() < 0.5), rng.choice([1e-6, 0.0, -1.0, math.nan, math.inf]),
                     rng.choice([0.0, -1.0, math.nan, 1e300, 5.0]), int(rng.random() < 0.5),
                     rng.choice([1.0, -1.0, math.nan, math.inf, 0.0]))
        elif r < 0.56:
            self.add(rng.choice(["enter", "exit", "terminate", "reset", "cancel"]), i)
        elif r < 0.62:
            self.add("deriv_out", i, _vrs(rng, fmu, "Real", ("output",)), rng.randrange(1 << 30))
        elif r < 0.66:
            self.add("deriv_in", i, _vrs(rng, fmu, "Real", ("input",)), rng.randrange(1 << 30))
        elif r < 0.69:
            self.add("dir_deriv", i, _vrs(rng, fmu, "Real", ("output",)), _vrs(rng, fmu, "Real", ("input",)))
        elif r < 0.75:
            self.add("status", i, rng.choice(["Real", "Boolean", "Integer", "String", "Status"]),
                     rng.choice([0, 1, 2, 3, -1, 99]))
        elif r < 0.8:
            self.add("debug", i, rng.randrange(2), rng.choice([[], ["logEvents"], ["nope"], ["%s%n"], [None]]))
        elif r < 0.92 and fmu.can_state:
            self.state_op(i)
        else:
            self.add("step", i, "now", fmu.step, 1)

    def pointer_violation(self):
        """A call that breaks the pointer contract (mode pointers)."""
        rng = self.rng
        r = rng.random()
        any_i = self.pick_inst(live_only=False)
        if r < 0.15 and any_i >= 0:
            self.add("free", any_i)  # a double free when it was freed already
            self.inst[any_i][3] = True
        elif r < 0.35 and any_i >= 0:
            # A call on a freed (or live) instance.
            self.add(rng.choice(["step_now", "get_real_all", "enter", "reset", "terminate", "get_state_new"]), any_i)
        elif r < 0.5:
            # A made-up instance handle.
            self.add("raw_call", rng.choice(["null", "random", "small", "pointer", "stale_bits", "state_as_inst",
                                            "flip_bit", "foreign_instance"]), rng.randrange(1 << 62), any_i)
        elif r < 0.85 and self.inst:
            i = self.pick_inst()
            self.add("bad_state", i, rng.choice(["null", "freed", "random", "other_instance", "other_fmu",
                                                "instance_as_state", "pointer", "flip_bit", "small"]),
                     rng.choice(["set", "serialize", "size", "free", "get_overwrite"]), rng.randrange(1 << 62),
                     self.states)
            self.states += 1
        else:
            i = self.pick_inst()
            if i >= 0 and self.fmus[self.inst[i][0]].can_state:
                self.state_op(i)


def generate(fmus, mode, seed, length=None):
    """The ops of one sequence."""
    rng = random.Random(seed)
    g = Gen(rng, fmus, mode)
    n = length or rng.randint(8, 60)
    g.instantiate(legal=True)
    legal_share = rng.choice([0.95, 0.8, 0.6, 0.3])
    while len(g.ops) < n:
        r = rng.random()
        if r < 0.04:
            g.instantiate(legal=rng.random() < 0.7)
            continue
        if mode == "pointers" and r < 0.3:
            g.pointer_violation()
            continue
        i = g.pick_inst()
        if i < 0 or g.inst[i][3]:
            g.instantiate(legal=True)
            continue
        if rng.random() < legal_share:
            g.legal_next(i)
        else:
            g.illegal(i)
    if rng.random() < 0.8:
        for i, s in enumerate(g.inst):
            if not s[3]:
                g.add("free", i)
    return g.ops


# ---------------------------------------------------------------------------------------------
# Execution (in the sequence's own process).


class Violation(Exception):
    pass


def _guarded(ctype, n, sentinel):
    buf = (ctype * (n + 2 * GUARD))()
    for k in range(n + 2 * GUARD):
        buf[k] = sentinel
    return buf


def _check_guards(buf, n, sentinel, what):
    size = C.sizeof(buf) // len(buf)
    raw = bytes(buf)
    pat = bytes((ctype_bytes(buf, sentinel)))
    head = raw[: GUARD * size]
    tail = raw[(GUARD + n) * size:]
    if head != pat * GUARD or tail != pat * GUARD:
        raise Violation(f"{what}: a write outside the output array (guard cells changed)")


def ctype_bytes(buf, sentinel):
    one = (buf._type_ * 1)()
    one[0] = sentinel
    return bytes(one)


def _at(buf, ctype):
    return C.cast(C.byref(buf, GUARD * C.sizeof(ctype)), C.c_void_p)


class Runner:
    def __init__(self, fmus, counts, prepared):
        self.prepared = prepared
        self.witness = prepared["witness"][0]
        self.fmus = fmus
        self.counts = counts
        self.inst = []  # per instance: [fmu index, handle (int or None), time, live, logger]
        self.states = {}  # slot -> (handle int or None, fmu index, owning instance)
        self.blobs = []
        self.keep = []
        self.dead = False

    def call(self, fmu, name, *args, live=None, expect=None):
        """One FMI call with status checks: live = the handle is a live instance with a logger
        (then an error must come with a log record); expect = the status the call must return
        (fmi2Error for a NULL, freed, made-up or foreign handle)."""
        before = len(LOG)
        if self.dead and expect is None:
            expect = ERROR
        s = fmu.f[name](*args)
        self.counts["calls"] += 1
        if name == "fmi2FreeInstance":
            return None
        if name == "fmi2Instantiate":
            return s
        if s not in range(6):
            raise Violation(f"{name} returned {s}, not an fmi2Status")
        if expect is not None and s != expect:
            raise Violation(f"{name} returned {STATUS_NAMES[s]}, not {STATUS_NAMES[expect]}, for a bad handle")
        self.counts[STATUS_NAMES[s]] = self.counts.get(STATUS_NAMES[s], 0) + 1
        if live and s in (ERROR, FATAL):
            if not any(r[0] == s for r in LOG[before:]):
                raise Violation(f"{name} returned {STATUS_NAMES[s]} without a log record of that status")
        for r in LOG[before:]:
            if LOGGER_READS_ARG and r[3] != b"%s":
                raise Violation(f"{name} logged with format {r[3]!r}, not %s")
        return s

    def handle(self, i):
        """(handle, its FMU, whether a live instance with a logger); a handle that is NULL or
        freed makes the next status-returning call expected to be fmi2Error."""
        if i < 0 or i >= len(self.inst):
            self.dead = True
            return None, self.fmus[0], False
        fi, h, t, live, logger = self.inst[i]
        self.dead = h is None or not live
        return h, self.fmus[fi], live and logger

    def run_op(self, op):
        name, args = op[0], op[1:]
        getattr(self, "op_" + name)(*args)

    # -- instance life ---------------------------------------------------------------------
    def op_inst(self, fi, guid, kind, name, logger, resource, logging_on):
        fmu = self.fmus[fi]
        g = {"ok": fmu.guid, "bad": "{00000000-0000-0000-0000-000000000000}", "null": None,
             "other": self.fmus[(fi + 1) % len(self.fmus)].guid if len(self.fmus) > 1 else "{x}"}[guid]
        cb = Callbacks(C.cast(LOGGER, C.c_void_p).value if logger else None, None, None, None, None)
        self.keep.append(cb)
        res = {"ok": fmu.resources, None: None, "garbage": "\x01garbage", "file:///nonexistent/": "file:///nonexistent/"}[resource]
        enc = lambda s: None if s is None else s.encode()
        h = self.call(fmu, "fmi2Instantiate", enc(name), kind, enc(g), enc(res), C.byref(cb), 0, logging_on)
        ok = h is not None
        if guid == "ok" and kind == 1 and resource == "ok" and not ok:
            raise Violation("fmi2Instantiate of the FMU's own GUID and resources returned NULL")
        # Without its resources a binary may serve any model it has built in (FMI allows a
        # NULL resource location): another FMU's GUID is then legal; nothing else is.
        allowed = kind == 1 and (guid == "ok" or (guid == "other" and resource != "ok"))
        if ok and not allowed:
            raise Violation(f"fmi2Instantiate accepted guid={guid} fmuType={kind} resources={resource}")
        self.inst.append([fi, h, 0.0, ok, logger])

    def op_take(self, kind, k):
        self.inst.append([0, self.prepared[kind][k], 0.0, True, True])

    def op_free(self, i):
        h, fmu, _ = self.handle(i)
        if i >= 0 and i < len(self.inst):
            self.inst[i][3] = False
        self.call(fmu, "fmi2FreeInstance", h)

    def simple(self, i, fn):
        h, fmu, live = self.handle(i)
        return self.call(fmu, fn, h, live=live)

    def op_enter(self, i):
        self.simple(i, "fmi2EnterInitializationMode")

    def op_exit(self, i):
        self.simple(i, "fmi2ExitInitializationMode")

    def op_terminate(self, i):
        self.simple(i, "fmi2Terminate")

    def op_reset(self, i):
        if self.simple(i, "fmi2Reset") == OK and 0 <= i < len(self.inst):
            self.inst[i][2] = 0.0

    def op_cancel(self, i):
        self.simple(i, "fmi2CancelStep")

    def op_setup(self, i, tol_def, tol, start, stop_def, stop):
        h, fmu, live = self.handle(i)
        s = self.call(fmu, "fmi2SetupExperiment", h, tol_def, tol, start, stop_def, stop, live=live)
        if s == OK and 0 <= i < len(self.inst):
            self.inst[i][2] = start

    def op_debug(self, i, on, cats):
        h, fmu, live = self.handle(i)
        arr = (C.c_char_p * max(1, len(cats)))(*[None if c is None else c.encode() for c in cats])
        s = self.call(fmu, "fmi2SetDebugLogging", h, on, len(cats), arr if cats else None, live=live)
        if s == OK and not on and 0 <= i < len(self.inst):
            self.inst[i][4] = False  # the host switched categories off: errors may go unlogged

    # -- values ----------------------------------------------------------------------------
    def op_set(self, i, vtype, vrs, seed):
        h, fmu, live = self.handle(i)
        rng = random.Random(seed)
        by_vr = {v.vr: v for v in fmu.vars}
        n = len(vrs)
        vr_arr = (C.c_uint * max(1, n))(*vrs)
        if vtype == "Real":
            vals = [(_real_value(rng, by_vr.get(vr)) if seed is not None else (by_vr[vr].start if vr in by_vr and
                    by_vr[vr].start is not None else 0.0)) for vr in vrs]
            arr = (C.c_double * max(1, n))(*vals)
            fn = "fmi2SetReal"
        elif vtype in ("Integer", "Boolean"):
            vals = [(_int_value(rng, by_vr.get(vr)) if seed is not None else int(by_vr[vr].start or 0)) for vr in vrs]
            arr = (C.c_int * max(1, n))(*vals)
            fn = "fmi2SetInteger" if vtype == "Integer" else "fmi2SetBoolean"
        else:
            arr = (C.c_char_p * max(1, n))(*[rng.choice([b"x", None, b"%s"]) for _ in vrs])
            fn = "fmi2SetString"
        null_arrays = n == 0 and seed is not None and seed % 2 == 0
        self.call(fmu, fn, h, None if null_arrays else vr_arr, n, None if null_arrays else arr, live=live)

    def op_get(self, i, vtype, seed):
        h, fmu, live = self.handle(i)
        if seed is None:
            vrs = [v.vr for v in fmu.of(vtype) if v.causality == "output"][:2000]
        else:
            vrs = _vrs(random.Random(seed), fmu, vtype)
        n = len(vrs)
        vr_arr = (C.c_uint * max(1, n))(*vrs)
        ctype, sentinel, fn = {"Real": (C.c_double, REAL_SENTINEL, "fmi2GetReal"),
                               "Integer": (C.c_int, INT_SENTINEL, "fmi2GetInteger"),
                               "Boolean": (C.c_int, INT_SENTINEL, "fmi2GetBoolean"),
                               "String": (C.c_void_p, 0x5A5A5A5A5A5A5A5A, "fmi2GetString")}[vtype]
        out = _guarded(ctype, n, sentinel)
        self.call(fmu, fn, h, vr_arr, n, _at(out, ctype), live=live)
        _check_guards(out, n, sentinel, fn)

    def op_get_real_all(self, i):
        self.op_get(i, "Real", None)

    def op_deriv_out(self, i, vrs, seed):
        h, fmu, live = self.handle(i)
        rng = random.Random(seed)
        n = len(vrs)
        orders = (C.c_int * max(1, n))(*[rng.choice([1, 2, 0, 3, -1]) for _ in vrs])
        out = _guarded(C.c_double, n, REAL_SENTINEL)
        self.call(fmu, "fmi2GetRealOutputDerivatives", h, (C.c_uint * max(1, n))(*vrs), n, orders,
                  _at(out, C.c_double), live=live)
        _check_guards(out, n, REAL_SENTINEL, "fmi2GetRealOutputDerivatives")

    def op_deriv_in(self, i, vrs, seed):
        h, fmu, live = self.handle(i)
        rng = random.Random(seed)
        n = len(vrs)
        orders = (C.c_int * max(1, n))(*[rng.choice([1, 2, 0, 3]) for _ in vrs])
        vals = (C.c_double * max(1, n))(*[rng.choice([0.0, 1.0, math.nan, 1e300]) for _ in vrs])
        self.call(fmu, "fmi2SetRealInputDerivatives", h, (C.c_uint * max(1, n))(*vrs), n, orders, vals, live=live)

    def op_dir_deriv(self, i, unknown, known):
        h, fmu, live = self.handle(i)
        nu, nk = len(unknown), len(known)
        dv = (C.c_double * max(1, nk))(*([1.0] * nk))
        out = _guarded(C.c_double, nu, REAL_SENTINEL)
        self.call(fmu, "fmi2GetDirectionalDerivative", h, (C.c_uint * max(1, nu))(*unknown), nu,
                  (C.c_uint * max(1, nk))(*known), nk, dv, _at(out, C.c_double), live=live)
        _check_guards(out, nu, REAL_SENTINEL, "fmi2GetDirectionalDerivative")

    def op_status(self, i, which, kind):
        h, fmu, live = self.handle(i)
        ctype, sentinel = {"Real": (C.c_double, REAL_SENTINEL), "Boolean": (C.c_int, INT_SENTINEL),
                           "Integer": (C.c_int, INT_SENTINEL), "Status": (C.c_int, INT_SENTINEL),
                           "String": (C.c_void_p, 0x5A5A5A5A5A5A5A5A)}[which]
        out = _guarded(ctype, 1, sentinel)
        fn = "fmi2Get" + ("" if which == "Status" else which) + "Status"
        self.call(fmu, fn, h, kind, _at(out, ctype), live=live)
        _check_guards(out, 1, sentinel, fn)

    # -- stepping --------------------------------------------------------------------------
    def op_step(self, i, tc, hstep, no_prior):
        h, fmu, live = self.handle(i)
        t = self.inst[i][2] if 0 <= i < len(self.inst) else 0.0
        tcv = t if tc == "now" else (t + hstep if tc == "now+h" else tc)
        s = self.call(fmu, "fmi2DoStep", h, tcv, hstep, no_prior, live=live)
        if s in (OK, WARNING) and 0 <= i < len(self.inst):
            self.inst[i][2] = tcv + hstep

    def op_step_now(self, i):
        h, fmu, live = self.handle(i)
        self.op_step(i, "now", fmu.step, 1)

    # -- FMU states ------------------------------------------------------------------------
    def state_var(self, slot):
        h = self.states.get(slot, (None,))[0]
        var = _guarded(C.c_void_p, 1, 0x5A5A5A5A5A5A5A5A)
        var[GUARD] = h
        return var

    def op_get_state(self, i, slot):
        h, fmu, live = self.handle(i)
        var = self.state_var(slot)
        s = self.call(fmu, "fmi2GetFMUstate", h, _at(var, C.c_void_p), live=live)
        _check_guards(var, 1, 0x5A5A5A5A5A5A5A5A, "fmi2GetFMUstate")
        if s == OK:
            self.states[slot] = (var[GUARD], self.inst[i][0] if i >= 0 else 0, i)

    def op_get_state_new(self, i):
        self.op_get_state(i, 10_000 + len(self.states))

    def op_set_state(self, i, slot):
        h, fmu, live = self.handle(i)
        self.call(fmu, "fmi2SetFMUstate", h, self.states.get(slot, (None,))[0], live=live)

    def op_free_state(self, i, slot):
        h, fmu, live = self.handle(i)
        var = self.state_var(slot)
        s = self.call(fmu, "fmi2FreeFMUstate", h, _at(var, C.c_void_p), live=live)
        _check_guards(var, 1, 0x5A5A5A5A5A5A5A5A, "fmi2FreeFMUstate")
        if s == OK and slot in self.states:
            old = self.states[slot]
            self.states[slot] = (var[GUARD],) + old[1:]

    def op_serialize(self, i, slot, size_mode):
        h, fmu, live = self.handle(i)
        st = self.states.get(slot, (None,))[0]
        size = _guarded(C.c_size_t, 1, 0x5A5A5A5A5A5A5A5A)
        s = self.call(fmu, "fmi2SerializedFMUstateSize", h, st, _at(size, C.c_size_t), live=live)
        _check_guards(size, 1, 0x5A5A5A5A5A5A5A5A, "fmi2SerializedFMUstateSize")
        n = size[GUARD] if s == OK else 64
        if n > 1 << 28:
            raise Violation(f"fmi2SerializedFMUstateSize reported {n} bytes")
        given = {"exact": n, "short": max(0, n - 1 - n // 3), "long": n + 17}[size_mode]
        buf = _guarded(C.c_ubyte, given, BYTE_SENTINEL)
        s = self.call(fmu, "fmi2SerializeFMUstate", h, st, _at(buf, C.c_ubyte), given, live=live)
        _check_guards(buf, given, BYTE_SENTINEL, "fmi2SerializeFMUstate")
        if s == OK:
            self.blobs.append((bytes(buf)[GUARD:GUARD + n], self.inst[i][0] if i >= 0 else 0))
        else:
            self.blobs.append((b"", 0))

    def other_fmu_blob(self, fi):
        """A serialized state of another FMU (of another instance of this one when alone)."""
        return self.prepared["foreign"][2] if self.prepared["foreign"] else self.prepared["other"][2]

    def op_deserialize(self, i, blob, mutation, seed, slot):
        h, fmu, live = self.handle(i)
        rng = random.Random(seed)
        data = self.blobs[blob][0] if blob < len(self.blobs) else b""
        if mutation == "truncate" and data:
            data = data[: rng.randrange(len(data))]
        elif mutation == "flip" and data:
            b = bytearray(data)
            k = rng.randrange(len(b) * 8)
            b[k // 8] ^= 1 << (k % 8)
            data = bytes(b)
        elif mutation == "garbage":
            data = bytes(rng.randrange(256) for _ in range(rng.choice([0, 1, 16, 64, len(data) or 100])))
        elif mutation == "empty":
            data = b""
        elif mutation == "extend":
            data = data + bytes(rng.randrange(256) for _ in range(rng.randint(1, 64)))
        elif mutation == "other_fmu":
            data = self.other_fmu_blob(self.inst[i][0] if 0 <= i < len(self.inst) else 0)
        arr = (C.c_ubyte * max(1, len(data))).from_buffer_copy(data or b"\0")
        var = self.state_var(slot)
        s = self.call(fmu, "fmi2DeSerializeFMUstate", h, arr, len(data), _at(var, C.c_void_p), live=live)
        _check_guards(var, 1, 0x5A5A5A5A5A5A5A5A, "fmi2DeSerializeFMUstate")
        if s == OK:
            self.states[slot] = (var[GUARD], self.inst[i][0] if i >= 0 else 0, i)

    # -- pointer-contract violations -------------------------------------------------------
    def made_up(self, how, seed, i):
        """A value that is no live handle of this sequence (one equal to a live handle is that
        handle: no FMU can tell them apart), nor the witness."""
        v = self._made_up(how, seed, i)
        p = self.prepared
        live = ({self.witness, p["other"][0], p["other"][1]} | set(p["ready"]) | set(p["fresh"])
                | {x[1] for x in self.inst if x[3]})
        while v is not None and v in live:
            v ^= 1 << 44
        return v

    def _made_up(self, how, seed, i):
        rng = random.Random(seed)
        h, _, _ = self.handle(i)
        if how == "null":
            return None
        if how == "random":
            return rng.randrange(1, 1 << 64)
        if how == "small":
            return rng.randrange(1, 4096)
        if how == "pointer":
            b = C.create_string_buffer(256)
            self.keep.append(b)
            return C.addressof(b)
        if how == "flip_bit" and h:
            return h ^ (1 << rng.randrange(64)) or None
        if how == "stale_bits" and h:
            return h + (1 << 24)
        if how == "foreign_instance":
            return self.prepared["foreign"][0] if self.prepared["foreign"] else rng.randrange(1, 1 << 64)
        if how == "state_as_inst":
            live = [v[0] for v in self.states.values() if v[0]]
            return rng.choice(live) if live else rng.randrange(1, 1 << 64)
        return rng.randrange(1, 1 << 64)

    def op_raw_call(self, how, seed, i):
        fmu = self.fmus[0]
        h = self.made_up(how, seed, i)
        self.dead = True  # no made-up value is a live instance
        rng = random.Random(seed)
        which = rng.choice(["fmi2DoStep", "fmi2GetReal", "fmi2Reset", "fmi2FreeInstance", "fmi2SetFMUstate",
                            "fmi2GetFMUstate"])
        if which == "fmi2DoStep":
            self.call(fmu, which, h, 0.0, 0.01, 1)
        elif which == "fmi2GetReal":
            out = _guarded(C.c_double, 2, REAL_SENTINEL)
            self.call(fmu, which, h, (C.c_uint * 2)(0, 1), 2, _at(out, C.c_double))
            _check_guards(out, 2, REAL_SENTINEL, which)
        elif which == "fmi2FreeInstance":
            self.call(fmu, which, h)
        elif which == "fmi2SetFMUstate":
            self.call(fmu, which, h, None)
        elif which == "fmi2GetFMUstate":
            var = _guarded(C.c_void_p, 1, 0x5A5A5A5A5A5A5A5A)
            var[GUARD] = None
            self.call(fmu, which, h, _at(var, C.c_void_p))
            _check_guards(var, 1, 0x5A5A5A5A5A5A5A5A, which)
        else:
            self.call(fmu, which, h)

    def op_bad_state(self, i, how, use, seed, slot):
        h, fmu, live = self.handle(i)
        rng = random.Random(seed)
        st = None
        if how == "freed":
            # Save, free, then use the freed value.
            var = _guarded(C.c_void_p, 1, 0)
            var[GUARD] = None
            if self.call(fmu, "fmi2GetFMUstate", h, _at(var, C.c_void_p), live=live) == OK:
                st = var[GUARD]
                self.call(fmu, "fmi2FreeFMUstate", h, C.byref(C.c_void_p(st)), live=live)
        elif how == "other_instance":
            others = [v for v in self.states.values() if v[0] and v[2] != i]
            st = rng.choice(others)[0] if others else self.prepared["other"][1]
        elif how == "other_fmu":
            st = self.prepared["foreign"][1] if self.prepared["foreign"] else self.prepared["other"][1]
        elif how == "instance_as_state":
            st = h
        else:
            st = self.made_up(how, seed, i) if how != "null" else None
        # A bad FMU state is an error; so is NULL, except where NULL means "none" (free, get).
        dead = self.dead
        self.dead = dead or st is not None or use in ("set", "serialize", "size")
        if use == "set":
            self.call(fmu, "fmi2SetFMUstate", h, st, live=live)
        elif use == "serialize":
            buf = _guarded(C.c_ubyte, 4096, BYTE_SENTINEL)
            self.call(fmu, "fmi2SerializeFMUstate", h, st, _at(buf, C.c_ubyte), 4096, live=live)
            _check_guards(buf, 4096, BYTE_SENTINEL, "fmi2SerializeFMUstate")
        elif use == "size":
            size = _guarded(C.c_size_t, 1, 0x5A5A5A5A5A5A5A5A)
            self.call(fmu, "fmi2SerializedFMUstateSize", h, st, _at(size, C.c_size_t), live=live)
            _check_guards(size, 1, 0x5A5A5A5A5A5A5A5A, "fmi2SerializedFMUstateSize")
        elif use == "free":
            var = _guarded(C.c_void_p, 1, 0x5A5A5A5A5A5A5A5A)
            var[GUARD] = st
            self.call(fmu, "fmi2FreeFMUstate", h, _at(var, C.c_void_p), live=live)
            _check_guards(var, 1, 0x5A5A5A5A5A5A5A5A, "fmi2FreeFMUstate")
        else:
            var = _guarded(C.c_void_p, 1, 0x5A5A5A5A5A5A5A5A)
            var[GUARD] = st
            s = self.call(fmu, "fmi2GetFMUstate", h, _at(var, C.c_void_p), live=live)
            _check_guards(var, 1, 0x5A5A5A5A5A5A5A5A, "fmi2GetFMUstate")
            if s == OK:
                self.states[slot] = (var[GUARD], self.inst[i][0] if i >= 0 else 0, i)
        self.dead = dead


def witness_outputs(fmu, c):
    vrs = [v.vr for v in fmu.of("Real") if v.causality == "output"][:500]
    out = (C.c_double * max(1, len(vrs)))()
    s = fmu.f["fmi2GetReal"](c, (C.c_uint * max(1, len(vrs)))(*vrs), len(vrs), out)
    return s, bytes(out)


READY = 2  # prepared instances in Step Mode at t = 0, per sequence
FRESH = 2  # prepared instances in state Instantiated


def _instance(fmu, name, logger, init):
    cb = Callbacks(C.cast(LOGGER, C.c_void_p).value if logger else None, None, None, None, None)
    c = fmu.f["fmi2Instantiate"](name, 1, fmu.guid.encode(), fmu.resources.encode(), C.byref(cb), 0, 0)
    if not c:
        raise RuntimeError(f"{fmu.id}: fmi2Instantiate of its own GUID failed")
    if init:
        assert fmu.f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert fmu.f["fmi2EnterInitializationMode"](c) == OK
        assert fmu.f["fmi2ExitInitializationMode"](c) in (OK, WARNING)
    return c, cb


def _saved(fmu, c):
    st = C.c_void_p()
    assert fmu.f["fmi2GetFMUstate"](c, C.byref(st)) == OK
    n = C.c_size_t()
    assert fmu.f["fmi2SerializedFMUstateSize"](c, st, C.byref(n)) == OK
    buf = (C.c_ubyte * n.value)()
    assert fmu.f["fmi2SerializeFMUstate"](c, st, buf, n.value) == OK
    return st.value, bytes(buf)


def prepare(fmus):
    """What every sequence of fmus[0] starts from, made once in the parent before forking (an
    instantiation of the hoop costs a quarter of a second): the witness (Step Mode after two
    steps, never named by a sequence), instances to take (READY in Step Mode, FRESH just
    instantiated), another instance with a saved state, and another FMU's instance, state and
    serialized state."""
    fmu = fmus[0]
    w, wcb = _instance(fmu, b"witness", False, True)
    for k in range(2):
        assert fmu.f["fmi2DoStep"](w, k * fmu.step, fmu.step, 1) == OK
    p = {"witness": (w, witness_outputs(fmu, w)), "keep": [wcb]}
    p["ready"] = [_instance(fmu, b"ready", True, True) for _ in range(READY)]
    p["fresh"] = [_instance(fmu, b"fresh", True, False) for _ in range(FRESH)]
    p["keep"] += [cb for _, cb in p["ready"] + p["fresh"]]
    p["ready"] = [c for c, _ in p["ready"]]
    p["fresh"] = [c for c, _ in p["fresh"]]
    o, ocb = _instance(fmu, b"other", False, True)
    p["other"] = (o,) + _saved(fmu, o)
    p["foreign"] = None
    if len(fmus) > 1:
        f, fcb = _instance(fmus[1], b"foreign", False, True)
        p["foreign"] = (f,) + _saved(fmus[1], f)
        p["keep"] += [fcb]
    p["keep"].append(ocb)
    return p


def run_sequence(fmus, ops, counts, prepared):
    """Runs ops in this process; raises Violation on a failed check."""
    LOG.clear()
    w, before = prepared["witness"]
    r = Runner(fmus, counts, prepared)
    for op in ops:
        r.run_op(op)
        if len(LOG) > 10_000:
            del LOG[:-100]
    after = witness_outputs(fmus[0], w)
    if after != before:
        raise Violation("the witness instance changed")
    if fmus[0].f["fmi2DoStep"](w, 2 * fmus[0].step, fmus[0].step, 1) != OK:
        raise Violation("the witness instance cannot step any more")
    fmus[0].f["fmi2FreeInstance"](w)


def run_isolated(fmus, ops, timeout, prepared):
    """Runs one sequence in a forked process. Returns (outcome, detail, counts)."""
    rd, wr = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(rd)
        counts = {"calls": 0}
        code, detail = EXIT_PASSED, ""
        try:
            run_sequence(fmus, ops, counts, prepared)
        except Violation as e:
            code, detail = EXIT_VIOLATION, str(e)
        except BaseException as e:  # noqa: BLE001 - any other exception is the fuzzer's bug
            code, detail = EXIT_FUZZER_BUG, f"{type(e).__name__}: {e}"
        try:
            os.write(wr, json.dumps({"counts": counts, "detail": detail}).encode())
        finally:
            os._exit(code)
    os.close(wr)
    data, deadline, hung = b"", time.monotonic() + timeout, False
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            hung = True
            break
        ready, _, _ = select.select([rd], [], [], left)
        if ready:
            chunk = os.read(rd, 1 << 16)
            if not chunk:
                break
            data += chunk
    os.close(rd)
    if hung:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        return "hang", f"no answer within {timeout} s", {}
    _, status = os.waitpid(pid, 0)
    try:
        res = json.loads(data.decode()) if data else {"counts": {}, "detail": ""}
    except ValueError:
        res = {"counts": {}, "detail": "unreadable result"}
    if os.WIFSIGNALED(status):
        return "crash", f"killed by signal {signal.Signals(os.WTERMSIG(status)).name}", res["counts"]
    code = os.WEXITSTATUS(status)
    if code == EXIT_PASSED:
        return "pass", "", res["counts"]
    if code == EXIT_VIOLATION:
        return "violation", res["detail"], res["counts"]
    if code == EXIT_FUZZER_BUG:
        return "fuzzer-bug", res["detail"], res["counts"]
    return "crash", f"exit code {code}", res["counts"]


def minimize(fmus, ops, outcome, timeout, prepared):
    """Drops ops while the sequence still fails the same way (one pass of delta debugging)."""
    chunk = max(1, len(ops) // 2)
    while chunk >= 1:
        k = 0
        while k < len(ops):
            trial = ops[:k] + ops[k + chunk:]
            if trial and run_isolated(fmus, trial, timeout, prepared)[0] == outcome:
                ops = trial
            else:
                k += chunk
        chunk //= 2
    return ops


def load(paths, workdir):
    return [Fmu(p, workdir) for p in paths]


def campaign(fmus, mode, sequences, seed, timeout, on_failure=None):
    """Fuzzes fmus[0] (the others provide foreign handles and states). Returns the figures."""
    figures = {"fmu": fmus[0].id, "mode": mode, "sequences": 0, "calls": 0, "statuses": {},
               "outcomes": {}, "failures": []}
    prepared = prepare(fmus)
    for k in range(sequences):
        s = seed * 1_000_003 + k
        ops = generate(fmus, mode, s)
        outcome, detail, counts = run_isolated(fmus, ops, timeout, prepared)
        figures["sequences"] += 1
        figures["outcomes"][outcome] = figures["outcomes"].get(outcome, 0) + 1
        figures["calls"] += counts.get("calls", 0)
        for name in STATUS_NAMES:
            if counts.get(name):
                figures["statuses"][name] = figures["statuses"].get(name, 0) + counts[name]
        if outcome != "pass":
            figures["failures"].append({"seed": s, "outcome": outcome, "detail": detail})
            if on_failure:
                on_failure(s, ops, outcome, detail, prepared)
    return figures


def fmu_order(fmus, k):
    """The FMUs with the k-th first (the one fuzzed), the rest as the other FMUs."""
    return [fmus[k]] + fmus[:k] + fmus[k + 1:]


def replay(fmus_by_id, path, timeout):
    """Replays a regression file; returns (outcome, detail) or None when its FMUs are missing."""
    spec = json.loads(Path(path).read_text())
    try:
        fmus = [fmus_by_id[i] for i in spec["fmus"]]
    except KeyError:
        return None
    outcome, detail, _ = run_isolated(fmus, spec["ops"], timeout, prepare(fmus))
    return outcome, detail


def format_table(all_figures):
    lines = ["| FMU | mode | sequences | calls | OK | Warning | Discard | Error | Fatal | crashes | hangs | other failures |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for f in all_figures:
        st, oc = f["statuses"], f["outcomes"]
        other = sum(v for k, v in oc.items() if k not in ("pass", "crash", "hang"))
        lines.append(f"| {f['fmu']} | {f['mode']} | {f['sequences']} | {f['calls']} | {st.get('OK', 0)} | "
                     f"{st.get('Warning', 0)} | {st.get('Discard', 0)} | {st.get('Error', 0)} | {st.get('Fatal', 0)} | "
                     f"{oc.get('crash', 0)} | {oc.get('hang', 0)} | {other} |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fmus", nargs="+")
    ap.add_argument("--mode", choices=["values", "pointers", "both"], default="both")
    ap.add_argument("--sequences", type=int, default=200, help="per FMU and mode")
    ap.add_argument("--seed", type=int, default=14)
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds per sequence")
    ap.add_argument("--save", help="folder for the failing sequences (minimized)")
    ap.add_argument("--json", help="write the figures here")
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="fmi2fuzz-") as work:
        fmus = load(a.fmus, work)
        modes = ["values", "pointers"] if a.mode == "both" else [a.mode]
        all_figures, failed = [], 0
        t0 = time.monotonic()
        for k in range(len(fmus)):
            order = fmu_order(fmus, k)
            for mode in modes:
                def save(s, ops, outcome, detail, prepared, order=order, mode=mode):
                    if not a.save:
                        return
                    small = minimize(order, ops, outcome, a.timeout, prepared)
                    out = Path(a.save) / f"{order[0].id}_{mode}_{s}.json"
                    out.parent.mkdir(parents=True, exist_ok=True)
                    out.write_text(json.dumps({"fmus": [f.id for f in order], "mode": mode, "seed": s,
                                               "found": f"{outcome}: {detail}", "ops": small}, indent=1) + "\n")
                fig = campaign(order, mode, a.sequences, a.seed, a.timeout, save)
                all_figures.append(fig)
                failed += len(fig["failures"])
                for f in fig["failures"][:10]:
                    print(f"FAIL {fig['fmu']} {mode} seed {f['seed']}: {f['outcome']}: {f['detail']}")
        elapsed = time.monotonic() - t0
    print(format_table(all_figures))
    print(f"{sum(f['sequences'] for f in all_figures)} sequences, {sum(f['calls'] for f in all_figures)} calls "
          f"in {elapsed:.1f} s; {failed} failing")
    if a.json:
        Path(a.json).write_text(json.dumps(all_figures, indent=1) + "\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

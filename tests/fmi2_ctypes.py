"""A thin ctypes binding of the FMI 2.0 Co-Simulation C API, for conformance tests.

fmpy's FMU2Slave raises on any status above fmi2Warning; these tests need the exact status of
every call (fmi2Error versus fmi2Discard versus fmi2Fatal), NULL arguments and raw pointers, so
each method here returns the fmi2Status as an int and does nothing else. Messages passed to the
logger are collected in `Slave.log` as (status, category, message) tuples.
"""
from __future__ import annotations

import ctypes as C
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from railfmu.core.fmu import read_interface, unzipped_fmu

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
CO_SIMULATION, MODEL_EXCHANGE = 1, 0
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p)
ALLOCATE = C.CFUNCTYPE(C.c_void_p, C.c_size_t, C.c_size_t)
FREE = C.CFUNCTYPE(None, C.c_void_p)
STEP_FINISHED = C.CFUNCTYPE(None, C.c_void_p, C.c_int)


class CallbackFunctions(C.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ALLOCATE), ("freeMemory", FREE),
                ("stepFinished", STEP_FINISHED), ("componentEnvironment", C.c_void_p)]


class InstancePrefix(C.Structure):
    """The start of fmu_instance (fmu_src/common/fmu_model.h) up to the state-machine field, to
    corrupt it on purpose in the fmi2Fatal test. Its offset is checked against known states
    before the test relies on it."""
    _fields_ = [("magic", C.c_uint), ("name", C.c_char * 128), ("cb", CallbackFunctions),
                ("logging_on", C.c_int), ("log_mask", C.c_uint), ("fsm", C.c_uint)]


#: fmu_state's fields before val[] (fmu_model.h), to locate values in serialized bytes
class StatePrefix(C.Structure):
    _fields_ = [("fsm", C.c_uint), ("time", C.c_double), ("start_time", C.c_double),
                ("stop_time", C.c_double), ("stop_time_defined", C.c_int), ("initialized", C.c_int),
                ("last_successful_time", C.c_double)]


SER_HEADER = 4 + 4 + 8 + 8  # magic, version, layout id, payload size (fmi2_cs.c)
FSM = {"instantiated": 1, "init": 2, "stepComplete": 4, "stepFailed": 8, "terminated": 16,
       "error": 32, "fatal": 64}


def fnv1a(data: bytes, h: int = 14695981039346656037) -> int:
    """64-bit FNV-1a, the checksum of the serialized state format (to forge valid sums)."""
    for b in data:
        h ^= b
        h = (h * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def with_checksum(buf: bytearray) -> bytearray:
    """Recompute the trailing checksum of serialized state bytes after an edit."""
    body = bytes(buf[:-8])
    buf[-8:] = fnv1a(body).to_bytes(8, "little")
    return buf


@dataclass
class Var:
    name: str
    vr: int
    type: str          # Real, Integer, Boolean
    causality: str
    variability: str
    start: float | None
    min: float | None
    max: float | None
    declared_type: str | None


class FMU:
    """One built FMU: its model description and its shared library, loaded once."""

    def __init__(self, path: Path | str):
        self.path = Path(path)
        self.md = read_interface(self.path)
        self.identifier = self.md.coSimulation.modelIdentifier
        self.guid = self.md.guid
        self.dir = Path(unzipped_fmu(self.path))
        self.so = self.dir / "binaries" / "linux64" / f"{self.identifier}.so"
        self.lib = C.CDLL(str(self.so))
        self.vars = []
        for v in self.md.modelVariables:
            dt = v.declaredType
            self.vars.append(Var(v.name, v.valueReference, v.type, v.causality, v.variability,
                                 _num(v.start), _num(v.min if v.min is not None else (dt.min if dt else None)),
                                 _num(v.max if v.max is not None else (dt.max if dt else None)),
                                 dt.name if dt else None))
        self.by_name = {v.name: v for v in self.vars}
        self.n_vars = max(v.vr for v in self.vars) + 1     # the first reference past them all
        self.unused = sorted(set(range(self.n_vars)) - {v.vr for v in self.vars})  # references left free
        de = self.md.defaultExperiment
        self.step = float(de.stepSize) if de is not None and de.stepSize else 1e-3
        self._declare()

    def reals(self) -> list[int]:
        return [v.vr for v in self.vars if v.type == "Real"]

    def settable(self, causality: Sequence[str] = ("parameter", "input"),
                 variability: Sequence[str] | None = None, type_: str | None = None) -> list[Var]:
        return [v for v in self.vars if v.causality in causality
                and (variability is None or v.variability in variability)
                and (type_ is None or v.type == type_)]

    def _declare(self) -> None:
        L, p, u, sz, d, i = self.lib, C.c_void_p, C.c_uint, C.c_size_t, C.c_double, C.c_int
        pvr = C.POINTER(u)
        sig = {
            "fmi2GetTypesPlatform": (C.c_char_p, []), "fmi2GetVersion": (C.c_char_p, []),
            "fmi2SetDebugLogging": (i, [p, i, sz, C.POINTER(C.c_char_p)]),
            "fmi2Instantiate": (p, [C.c_char_p, i, C.c_char_p, C.c_char_p, C.POINTER(CallbackFunctions), i, i]),
            "fmi2FreeInstance": (None, [p]),
            "fmi2SetupExperiment": (i, [p, i, d, d, i, d]),
            "fmi2EnterInitializationMode": (i, [p]), "fmi2ExitInitializationMode": (i, [p]),
            "fmi2Terminate": (i, [p]), "fmi2Reset": (i, [p]),
            "fmi2GetReal": (i, [p, pvr, sz, C.POINTER(d)]), "fmi2GetInteger": (i, [p, pvr, sz, C.POINTER(i)]),
            "fmi2GetBoolean": (i, [p, pvr, sz, C.POINTER(i)]), "fmi2GetString": (i, [p, pvr, sz, C.POINTER(C.c_char_p)]),
            "fmi2SetReal": (i, [p, pvr, sz, C.POINTER(d)]), "fmi2SetInteger": (i, [p, pvr, sz, C.POINTER(i)]),
            "fmi2SetBoolean": (i, [p, pvr, sz, C.POINTER(i)]), "fmi2SetString": (i, [p, pvr, sz, C.POINTER(C.c_char_p)]),
            "fmi2GetFMUstate": (i, [p, C.POINTER(p)]), "fmi2SetFMUstate": (i, [p, p]),
            "fmi2FreeFMUstate": (i, [p, C.POINTER(p)]),
            "fmi2SerializedFMUstateSize": (i, [p, p, C.POINTER(sz)]),
            "fmi2SerializeFMUstate": (i, [p, p, C.c_char_p, sz]),
            "fmi2DeSerializeFMUstate": (i, [p, C.c_char_p, sz, C.POINTER(p)]),
            "fmi2GetDirectionalDerivative": (i, [p, pvr, sz, pvr, sz, C.POINTER(d), C.POINTER(d)]),
            "fmi2SetRealInputDerivatives": (i, [p, pvr, sz, C.POINTER(i), C.POINTER(d)]),
            "fmi2GetRealOutputDerivatives": (i, [p, pvr, sz, C.POINTER(i), C.POINTER(d)]),
            "fmi2DoStep": (i, [p, d, d, i]), "fmi2CancelStep": (i, [p]),
            "fmi2GetStatus": (i, [p, i, C.POINTER(i)]), "fmi2GetRealStatus": (i, [p, i, C.POINTER(d)]),
            "fmi2GetIntegerStatus": (i, [p, i, C.POINTER(i)]), "fmi2GetBooleanStatus": (i, [p, i, C.POINTER(i)]),
            "fmi2GetStringStatus": (i, [p, i, C.POINTER(C.c_char_p)]),
        }
        for name, (res, args) in sig.items():
            f = getattr(L, name)
            f.restype, f.argtypes = res, args

    def instantiate(self, name: str | None = "test", guid: str | None = None, callbacks: str = "logger",
                    logging_on: bool = False, fmu_type: int = CO_SIMULATION,
                    resource_location: str | None = None) -> "Slave | None":
        """callbacks: 'logger' (logger only), 'none' (NULL functions pointer), 'empty' (all NULL)."""
        return Slave.create(self, name, guid if guid is not None else self.guid, callbacks, logging_on,
                            fmu_type, resource_location)


def _num(x) -> float | None:
    if x is None:
        return None
    if isinstance(x, str):
        return 1.0 if x == "true" else 0.0 if x == "false" else float(x)
    return float(x)


class Slave:
    """One instance. Every method returns the raw fmi2Status (int) unless it says otherwise."""

    def __init__(self, fmu: FMU):
        self.fmu, self.lib, self.c = fmu, fmu.lib, None
        self.log: list[tuple[int, str, str]] = []
        self._keep = []

    @classmethod
    def create(cls, fmu, name, guid, callbacks, logging_on, fmu_type, resource_location, sink=None):
        s = cls(fmu)
        sink = s.log if sink is None else sink

        def logger(env, inst, status, category, message):
            text = (message or b"").decode(errors="replace").replace("%%", "%")
            sink.append((status, (category or b"").decode(), text))

        cb = CallbackFunctions()
        if callbacks == "logger":
            cb.logger = LOGGER(logger)
        ptr = None if callbacks == "none" else C.pointer(cb)
        s._keep = [cb, ptr]
        s._logger_sink = sink
        s.c = fmu.lib.fmi2Instantiate(None if name is None else name.encode(), fmu_type,
                                      None if guid is None else guid.encode(),
                                      None if resource_location is None else resource_location.encode(),
                                      ptr, 0, 1 if logging_on else 0)
        if s.c is None:
            s.failed_log = list(sink)
            return None
        return s

    # ---- helpers
    def messages(self, category: str | None = None) -> list[str]:
        return [m for (_, c, m) in self.log if category is None or c == category]

    def fsm(self) -> int:
        """The state-machine field of the instance, read from memory (fmu_model.h layout)."""
        return InstancePrefix.from_address(self.c).fsm

    def free(self) -> None:
        if self.c is not None:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()

    # ---- lifecycle
    def setup(self, start: float = 0.0, stop: float | None = None) -> int:
        return self.lib.fmi2SetupExperiment(self.c, 0, 0.0, start, 0 if stop is None else 1,
                                            0.0 if stop is None else stop)

    def enter(self) -> int:
        return self.lib.fmi2EnterInitializationMode(self.c)

    def exit(self) -> int:
        return self.lib.fmi2ExitInitializationMode(self.c)

    def init(self, values: dict[str, float] | None = None, start: float = 0.0) -> int:
        """SetupExperiment, EnterInitializationMode, set `values` by name, ExitInitializationMode;
        returns the first status that is not fmi2OK (or fmi2OK)."""
        for st in (self.setup(start), self.enter()):
            if st != OK:
                return st
        for name, x in (values or {}).items():
            st = self.set(name, x)
            if st != OK:
                return st
        return self.exit()

    def terminate(self) -> int:
        return self.lib.fmi2Terminate(self.c)

    def reset(self) -> int:
        return self.lib.fmi2Reset(self.c)

    def do_step(self, t: float, H: float) -> int:
        return self.lib.fmi2DoStep(self.c, t, H, 1)

    def debug_logging(self, on: bool, categories: Sequence[str] | None = None) -> int:
        cats = list(categories or [])
        arr = (C.c_char_p * len(cats))(*[c.encode() for c in cats]) if cats else None
        return self.lib.fmi2SetDebugLogging(self.c, 1 if on else 0, len(cats), arr)

    # ---- values
    def get_real(self, vrs: Sequence[int]) -> tuple[int, list[float]]:
        n = len(vrs)
        out = (C.c_double * max(n, 1))()
        st = self.lib.fmi2GetReal(self.c, (C.c_uint * max(n, 1))(*vrs), n, out)
        return st, list(out[:n])

    def get_integer(self, vrs: Sequence[int]) -> tuple[int, list[int]]:
        n = len(vrs)
        out = (C.c_int * max(n, 1))()
        st = self.lib.fmi2GetInteger(self.c, (C.c_uint * max(n, 1))(*vrs), n, out)
        return st, list(out[:n])

    def set_real(self, vrs: Sequence[int], values: Sequence[float]) -> int:
        n = len(vrs)
        return self.lib.fmi2SetReal(self.c, (C.c_uint * max(n, 1))(*vrs), n, (C.c_double * max(n, 1))(*values))

    def set_integer(self, vrs: Sequence[int], values: Sequence[int]) -> int:
        n = len(vrs)
        return self.lib.fmi2SetInteger(self.c, (C.c_uint * max(n, 1))(*vrs), n, (C.c_int * max(n, 1))(*values))

    def set_boolean(self, vrs: Sequence[int], values: Sequence[int]) -> int:
        n = len(vrs)
        return self.lib.fmi2SetBoolean(self.c, (C.c_uint * max(n, 1))(*vrs), n, (C.c_int * max(n, 1))(*values))

    def set(self, name: str, x: float) -> int:
        v = self.fmu.by_name[name]
        if v.type == "Real":
            return self.set_real([v.vr], [x])
        if v.type == "Integer":
            return self.set_integer([v.vr], [int(x)])
        return self.set_boolean([v.vr], [int(bool(x))])

    def get(self, name: str) -> float:
        """The value of one variable by name (raises if the call is refused)."""
        v = self.fmu.by_name[name]
        if v.type == "Real":
            st, x = self.get_real([v.vr])
        else:
            st, x = self.get_integer([v.vr]) if v.type == "Integer" else self._get_bool(v.vr)
        if st != OK:
            raise RuntimeError(f"get {name}: status {st}: {self.messages()[-3:]}")
        return x[0]

    def _get_bool(self, vr):
        out = (C.c_int * 1)()
        st = self.lib.fmi2GetBoolean(self.c, (C.c_uint * 1)(vr), 1, out)
        return st, [out[0]]

    def all_reals(self) -> list[float]:
        st, x = self.get_real(self.fmu.reals())
        if st != OK:
            raise RuntimeError(f"fmi2GetReal: status {st}: {self.messages()[-3:]}")
        return x

    # ---- input and output derivatives
    def set_input_derivatives(self, vrs: Sequence[int], values: Sequence[float],
                              orders: Sequence[int] | None = None) -> int:
        n = len(vrs)
        orders = [1] * n if orders is None else list(orders)
        return self.lib.fmi2SetRealInputDerivatives(self.c, (C.c_uint * max(n, 1))(*vrs), n,
                                                    (C.c_int * max(n, 1))(*orders), (C.c_double * max(n, 1))(*values))

    def get_output_derivatives(self, vrs: Sequence[int], orders: Sequence[int] | None = None) -> tuple[int, list[float]]:
        n = len(vrs)
        orders = [1] * n if orders is None else list(orders)
        out = (C.c_double * max(n, 1))()
        st = self.lib.fmi2GetRealOutputDerivatives(self.c, (C.c_uint * max(n, 1))(*vrs), n,
                                                   (C.c_int * max(n, 1))(*orders), out)
        return st, list(out[:n])

    # ---- status
    def real_status(self, kind: int = LAST_SUCCESSFUL_TIME) -> tuple[int, float]:
        x = C.c_double(-1.0)
        return self.lib.fmi2GetRealStatus(self.c, kind, C.byref(x)), x.value

    def status(self, kind: int = DO_STEP_STATUS) -> tuple[int, int]:
        x = C.c_int(-1)
        return self.lib.fmi2GetStatus(self.c, kind, C.byref(x)), x.value

    # ---- FMU state
    def get_state(self, state: C.c_void_p | None = None) -> tuple[int, C.c_void_p]:
        s = state if state is not None else C.c_void_p()
        return self.lib.fmi2GetFMUstate(self.c, C.byref(s)), s

    def set_state(self, state: C.c_void_p) -> int:
        return self.lib.fmi2SetFMUstate(self.c, state)

    def free_state(self, state: C.c_void_p) -> int:
        return self.lib.fmi2FreeFMUstate(self.c, C.byref(state))

    def serialize(self, state: C.c_void_p) -> tuple[int, bytes]:
        n = C.c_size_t(0)
        st = self.lib.fmi2SerializedFMUstateSize(self.c, state, C.byref(n))
        if st != OK:
            return st, b""
        buf = C.create_string_buffer(n.value)
        st = self.lib.fmi2SerializeFMUstate(self.c, state, buf, n.value)
        return st, buf.raw[: n.value]

    def deserialize(self, data: bytes, state: C.c_void_p | None = None) -> tuple[int, C.c_void_p]:
        s = state if state is not None else C.c_void_p()
        buf = C.create_string_buffer(bytes(data), len(data)) if data else None
        return self.lib.fmi2DeSerializeFMUstate(self.c, buf, len(data), C.byref(s)), s


def makefile_fmus(makefile: Path) -> list[str]:
    """The identifiers in the Makefile's FMUS list (`FMUS := ...` and `FMUS += ...`)."""
    names: list[str] = []
    for line in makefile.read_text().splitlines():
        m = re.match(r"\s*FMUS\s*(:=|\+=|=|\?=)\s*(.*)", line)
        if m:
            if m.group(1) != "+=":
                names = []
            names += [w for w in m.group(2).split("#")[0].split() if not w.startswith("$")]
    return names

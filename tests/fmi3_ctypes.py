"""A thin ctypes binding of the FMI 3.0 Co-Simulation FMUs (build/fmi3/*.fmu) for the tests: raw
statuses, buffers of any size (to pass wrong nValues on purpose), the log as the FMU sent it.
fmpy's FMU3Slave is used where the tests want an independent importer."""
from __future__ import annotations

import ctypes as C
import os
import re
import zipfile
from pathlib import Path

import fmpy
from fmpy import read_model_description

from railfmu.core.fmu import REPO, unzipped_fmu

OK, WARNING, DISCARD, ERROR, FATAL = range(5)
LOG = C.CFUNCTYPE(None, C.c_void_p, C.c_int, C.c_char_p, C.c_char_p)
HEADER = Path(fmpy.__file__).parent / "c-code" / "fmi3Functions.h"


def fmi3_path(name: str) -> Path:
    """build/fmi3/<name>.fmu (RAILFMU_FMU_DIR/fmi3 when set)."""
    d = Path(os.environ.get("RAILFMU_FMU_DIR", REPO / "build")) / "fmi3"
    return d / f"{name}.fmu"


def fmi3_function_names() -> list[str]:
    """Every function the FMI 3.0 header declares (Common, ME, CS and SE)."""
    names = re.findall(r"FMI3_Export\s+fmi3\w+TYPE\s+(fmi3\w+);", HEADER.read_text())
    assert len(names) >= 70, names
    return names


class FMU3:
    """One built FMI 3 FMU: model description, shared library, and the variables by name."""

    def __init__(self, path: Path, so: Path | None = None):
        """so: another build of the FMU's binary to load instead of the shipped one."""
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        self.identifier = self.md.coSimulation.modelIdentifier
        self.token = self.md.guid
        self.dir = Path(unzipped_fmu(self.path))
        self.so = Path(so) if so is not None else self.dir / "binaries" / "x86_64-linux" / f"{self.identifier}.so"
        self.lib = C.CDLL(str(self.so))
        self.by_name = {v.name: v for v in self.md.modelVariables}
        self.zip_names = zipfile.ZipFile(self.path).namelist()
        L, p, sz, d, i, b, u = self.lib, C.c_void_p, C.c_size_t, C.c_double, C.c_int, C.c_bool, C.c_uint
        pu, pd = C.POINTER(u), C.POINTER(d)
        sig = {
            "fmi3InstantiateCoSimulation": (p, [C.c_char_p, C.c_char_p, C.c_char_p, b, b, b, b, pu, sz, p, LOG, p]),
            "fmi3InstantiateModelExchange": (p, [C.c_char_p, C.c_char_p, C.c_char_p, b, b, p, LOG]),
            "fmi3FreeInstance": (None, [p]),
            "fmi3SetDebugLogging": (i, [p, b, sz, C.POINTER(C.c_char_p)]),
            "fmi3EnterInitializationMode": (i, [p, b, d, d, b, d]),
            "fmi3ExitInitializationMode": (i, [p]), "fmi3EnterEventMode": (i, [p]), "fmi3EnterStepMode": (i, [p]),
            "fmi3Terminate": (i, [p]), "fmi3Reset": (i, [p]),
            "fmi3GetFloat64": (i, [p, pu, sz, pd, sz]), "fmi3SetFloat64": (i, [p, pu, sz, pd, sz]),
            "fmi3GetInt32": (i, [p, pu, sz, C.POINTER(C.c_int32), sz]),
            "fmi3SetInt32": (i, [p, pu, sz, C.POINTER(C.c_int32), sz]),
            "fmi3GetFMUState": (i, [p, C.POINTER(p)]), "fmi3SetFMUState": (i, [p, p]),
            "fmi3FreeFMUState": (i, [p, C.POINTER(p)]),
            "fmi3SerializedFMUStateSize": (i, [p, p, C.POINTER(sz)]),
            "fmi3SerializeFMUState": (i, [p, p, C.c_char_p, sz]),
            "fmi3DeserializeFMUState": (i, [p, C.c_char_p, sz, C.POINTER(p)]),
            "fmi3DoStep": (i, [p, d, d, b, C.POINTER(b), C.POINTER(b), C.POINTER(b), pd]),
            "fmi3GetNumberOfVariableDependencies": (i, [p, u, C.POINTER(sz)]),
            "fmi3GetVariableDependencies": (i, [p, u, C.POINTER(sz), pu, C.POINTER(sz), C.POINTER(i), sz]),
            "fmi3GetNumberOfContinuousStates": (i, [p, C.POINTER(sz)]),
            "fmi3GetOutputDerivatives": (i, [p, pu, sz, C.POINTER(C.c_int32), pd, sz]),
        }
        for name, (res, args) in sig.items():
            f = getattr(L, name)
            f.restype, f.argtypes = res, args

    def length(self, name: str) -> int:
        v = self.by_name[name]
        return int(v.dimensions[0].start) if v.dimensions else 1

    def float64s(self) -> list:
        return [v for v in self.md.modelVariables if v.type == "Float64"]

    def instantiate(self, token: str | None = None, event_mode: bool = False) -> "Instance3":
        return Instance3(self, token if token is not None else self.token, event_mode)


class Instance3:
    """One FMI 3 instance; methods return the raw fmi3Status unless they say otherwise."""

    def __init__(self, fmu: FMU3, token: str, event_mode: bool):
        self.fmu, self.lib = fmu, fmu.lib
        self.log: list[tuple[int, str, str]] = []

        def logger(env, status, category, message):
            self.log.append((status, (category or b"").decode(), (message or b"").decode(errors="replace")))
        self._logger = LOG(logger)
        self.c = self.lib.fmi3InstantiateCoSimulation(b"test", token.encode(), b"", False, False, event_mode, False,
                                                      None, 0, None, self._logger, None)

    def messages(self) -> list[str]:
        return [m for (_, _, m) in self.log]

    def start(self, values: dict[str, list[float] | float] | None = None, stop: float | None = None) -> int:
        """Enter initialization with start time 0, set Float64 values by FMI 3 name, exit."""
        st = self.lib.fmi3EnterInitializationMode(self.c, False, 0.0, 0.0, stop is not None, stop or 0.0)
        if st != OK:
            return st
        for name, x in (values or {}).items():
            xs = list(x) if isinstance(x, (list, tuple)) else [x]
            if self.set_float64([self.fmu.by_name[name].valueReference], xs) != OK:
                return ERROR
        return self.lib.fmi3ExitInitializationMode(self.c)

    def get_float64(self, vrs: list[int], n: int | None = None) -> tuple[int, list[float]]:
        n = n if n is not None else sum(self.fmu.length(self._name(v)) for v in vrs)
        buf = (C.c_double * max(n, 1))()
        st = self.lib.fmi3GetFloat64(self.c, (C.c_uint * max(len(vrs), 1))(*vrs), len(vrs), buf, n)
        return st, list(buf)[:n]

    def set_float64(self, vrs: list[int], values: list[float], n: int | None = None) -> int:
        n = len(values) if n is None else n
        buf = (C.c_double * max(len(values), 1))(*values)
        return self.lib.fmi3SetFloat64(self.c, (C.c_uint * max(len(vrs), 1))(*vrs), len(vrs), buf, n)

    def all_float64(self) -> list[float]:
        st, x = self.get_float64([v.valueReference for v in self.fmu.float64s()])
        assert st == OK, self.messages()[-2:]
        return x

    def do_step(self, t: float, H: float) -> tuple[int, float]:
        ev, term, early, last = C.c_bool(), C.c_bool(), C.c_bool(), C.c_double(-1.0)
        st = self.lib.fmi3DoStep(self.c, t, H, True, C.byref(ev), C.byref(term), C.byref(early), C.byref(last))
        return st, last.value

    def get_state(self) -> tuple[int, C.c_void_p]:
        s = C.c_void_p()
        return self.lib.fmi3GetFMUState(self.c, C.byref(s)), s

    def serialize(self, s: C.c_void_p) -> tuple[int, bytes]:
        size = C.c_size_t()
        st = self.lib.fmi3SerializedFMUStateSize(self.c, s, C.byref(size))
        if st != OK:
            return st, b""
        buf = C.create_string_buffer(size.value)
        return self.lib.fmi3SerializeFMUState(self.c, s, buf, size.value), buf.raw

    def deserialize(self, data: bytes, into: C.c_void_p | None = None) -> tuple[int, C.c_void_p]:
        s = into if into is not None else C.c_void_p()
        return self.lib.fmi3DeserializeFMUState(self.c, data, len(data), C.byref(s)), s

    def free(self) -> None:
        if self.c:
            self.lib.fmi3FreeInstance(self.c)
            self.c = None

    def _name(self, vr: int) -> str:
        for v in self.fmu.md.modelVariables:
            if v.valueReference == vr:
                return v.name
        raise KeyError(vr)

"""The master's compiled loop: fmu_src/cosim/cosim_loop.c (built by ``make fmus`` into
``build/cosim/cosim_loop.so``, beside the FMUs) loaded with ctypes, stepping FMI 2.0 instances
that fmpy has loaded and initialised through their own fmi2 function pointers.

It makes the same FMI calls with the same arguments, in the same order, as the master's Python
loop (railfmu.cosim.master, the reference path), so its results are bit-identical to it; a
failing call raises the SimulationError the Python loop would raise (the instance layer's, with
the FMU's status, time and log). Times in s.
"""
from __future__ import annotations

import ctypes
import os
import sys
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import numpy as np
from fmpy.fmi1 import FMICallException

from ..core.errors import ParameterError
from ..core.fmu import REPO
from ..core.instance import FMI2Instance

#: the methods the compiled loop runs (the master's others stay on the Python path)
COMPILED_METHODS = ("gauss-seidel", "jacobi")
#: the failing call, by cosim_loop.h's CL_SET_REAL, CL_DO_STEP, CL_GET_REAL
_CALLS = {1: "fmi2SetReal", 2: "fmi2DoStep", 3: "fmi2GetReal"}
_BAD_ARGUMENTS = -1
_LIBRARY = "cosim_loop.dll" if sys.platform == "win32" else "cosim_loop.so"

_size_p = ctypes.POINTER(ctypes.c_size_t)
_uint_p = ctypes.POINTER(ctypes.c_uint)
_double_p = ctypes.POINTER(ctypes.c_double)


class _Component(ctypes.Structure):
    # cosim_loop.h's cl_component; the function pointers as plain addresses (same ABI)
    _fields_ = [("c", ctypes.c_void_p), ("doStep", ctypes.c_void_p), ("setReal", ctypes.c_void_p),
                ("getReal", ctypes.c_void_p), ("in_vr", _uint_p), ("in_src", _size_p), ("in_buf", _double_p),
                ("n_in", ctypes.c_size_t), ("out_vr", _uint_p), ("n_out", ctypes.c_size_t),
                ("out_at", ctypes.c_size_t), ("time", ctypes.c_double)]


class _System(ctypes.Structure):
    _fields_ = [("comp", ctypes.POINTER(_Component)), ("n_comp", ctypes.c_size_t), ("jacobi", ctypes.c_int),
                ("t0", ctypes.c_double), ("H", ctypes.c_double), ("Y", _double_p), ("ny", ctypes.c_size_t),
                ("rows", _double_p), ("times", _double_p), ("n_rows", ctypes.c_size_t),
                ("record_every", ctypes.c_size_t)]


class _Progress(ctypes.Structure):
    _fields_ = [("k", ctypes.c_longlong), ("r", ctypes.c_size_t), ("status", ctypes.c_int),
                ("failed_comp", ctypes.c_int), ("failed_call", ctypes.c_int)]


def library_path() -> Path:
    """Where the compiled loop is: ``cosim/`` in the FMUs' directory (``RAILFMU_FMU_DIR``,
    default ``build/``), so that a sanitizer build of the FMUs comes with its own loop."""
    return Path(os.environ.get("RAILFMU_FMU_DIR", REPO / "build")) / "cosim" / _LIBRARY


@lru_cache(maxsize=None)
def _load(path: str, mtime: float) -> ctypes.CDLL:
    lib = ctypes.CDLL(path)
    lib.cl_run.argtypes = [ctypes.POINTER(_System), ctypes.POINTER(_Progress), ctypes.c_longlong]
    lib.cl_run.restype = ctypes.c_int
    lib.cl_struct_size.argtypes = [ctypes.c_int]
    lib.cl_struct_size.restype = ctypes.c_size_t
    for which, struct in enumerate((_Component, _System, _Progress)):
        if lib.cl_struct_size(which) != ctypes.sizeof(struct):
            raise RuntimeError(f"{path}: its {struct.__name__} is {lib.cl_struct_size(which)} bytes, railfmu's "
                               f"{ctypes.sizeof(struct)}: the library and railfmu.cosim.compiled do not match "
                               "(rebuild with `make fmus`)")
    return lib


def load_library() -> ctypes.CDLL | None:
    """The compiled loop's library, or None when it has not been built (or does not load).
    RuntimeError when it does not match this module's mirror of its structs."""
    p = library_path()
    try:
        return _load(str(p), p.stat().st_mtime)
    except OSError:
        return None


def unavailable_reason(method: str) -> str | None:
    """Why the compiled loop cannot run `method` here, or None when it can."""
    if method not in COMPILED_METHODS:
        return f"the compiled loop runs {' and '.join(COMPILED_METHODS)} only, not {method}"
    if load_library() is None:
        return f"the compiled loop {library_path()} is not built (`make fmus` in {REPO} builds it)"
    return None


def fmi2_instance(component: object) -> FMI2Instance | None:
    """The instantiated FMI 2.0 instance a component steps (an FMI2Instance, or any object with
    its ``fmi_version``, ``slave``, ``time``, ``value_references`` and ``call_failed``), or None
    (a Python component, an FMU of another FMI version)."""
    inst = getattr(component, "instance", None)
    ok = getattr(inst, "fmi_version", None) == FMI2Instance.fmi_version and getattr(inst, "slave", None) is not None
    return inst if ok else None


def _address(slave, name: str) -> int:
    return ctypes.cast(getattr(slave.dll, name), ctypes.c_void_p).value


class CompiledLoop:
    """The steps of one run over initialised FMI 2.0 instances (in the master's step order).

    inputs[i]/outputs[i]: the names of instance i's connected inputs and of the outputs read;
    sources[i]: the index in Y of each input's source; out_at[i]: where instance i's outputs
    start in Y. Y, rows (n_rows x len(Y)) and times are the master's arrays, written in place;
    row 0 is the caller's (the initial values), so the loop records from row 1."""

    def __init__(self, lib: ctypes.CDLL, instances: Sequence[FMI2Instance], inputs: Sequence[Sequence[str]],
                 sources: Sequence[np.ndarray], outputs: Sequence[Sequence[str]], out_at: Sequence[int], *,
                 jacobi: bool, t0: float, H: float, Y: np.ndarray, rows: np.ndarray, times: np.ndarray,
                 record_every: int):
        for a in (Y, rows, times):
            if a.dtype != np.float64 or not a.flags.c_contiguous:
                raise TypeError("Y, rows and times must be C-contiguous float64 arrays")
        self._run = lib.cl_run
        self.instances = list(instances)
        n = len(self.instances)
        self._comp = (_Component * max(n, 1))()
        self._keep: list = [Y, rows, times]            # what the C side points into
        for i, inst in enumerate(self.instances):
            s = inst.slave
            c = self._comp[i]
            c.c = s.component.value if isinstance(s.component, ctypes.c_void_p) else s.component
            c.doStep, c.setReal, c.getReal = (_address(s, f) for f in ("fmi2DoStep", "fmi2SetReal", "fmi2GetReal"))
            in_vr = (ctypes.c_uint * max(len(inputs[i]), 1))(*inst.value_references(inputs[i]))
            in_src = (ctypes.c_size_t * max(len(inputs[i]), 1))(*[int(j) for j in sources[i]])
            in_buf = (ctypes.c_double * max(len(inputs[i]), 1))()
            out_vr = (ctypes.c_uint * max(len(outputs[i]), 1))(*inst.value_references(outputs[i]))
            self._keep += [in_vr, in_src, in_buf, out_vr]
            c.in_vr, c.in_src, c.in_buf, c.n_in = in_vr, in_src, in_buf, len(inputs[i])
            c.out_vr, c.n_out, c.out_at = out_vr, len(outputs[i]), int(out_at[i])
            c.time = inst.time
        self._sys = _System(self._comp, n, int(bool(jacobi)), float(t0), float(H), Y.ctypes.data_as(_double_p),
                            Y.size, rows.ctypes.data_as(_double_p), times.ctypes.data_as(_double_p),
                            rows.shape[0], int(record_every))
        self._progress = _Progress(0, 1, 0, -1, 0)

    @property
    def rows_filled(self) -> int:
        """The rows recorded so far, row 0 included."""
        return int(self._progress.r)

    def run(self, k_to: int) -> None:
        """Steps up to (not including) k_to. A failing FMI call raises the instance layer's
        SimulationError (status 'discarded' or 'failed', the time, the FMU's log), as the
        Python loop's call would; every instance's time is where its last good step left it."""
        p = self._progress
        st = self._run(ctypes.byref(self._sys), ctypes.byref(p), int(k_to))
        for i, inst in enumerate(self.instances):
            inst.time = self._comp[i].time
        if st == 0:
            return
        if st == _BAD_ARGUMENTS:
            raise RuntimeError("the compiled co-simulation loop refused its arguments (an inconsistent system)")
        inst = self.instances[p.failed_comp]
        exc = FMICallException(_CALLS[p.failed_call], st)
        raise inst.call_failed(exc, inst.time) from exc


def check_loop(loop: str, method: str) -> None:
    """ParameterError naming `loop` when loop = "compiled" cannot run `method` here."""
    if loop == "compiled":
        why = unavailable_reason(method)
        if why is not None:
            raise ParameterError(f"loop = 'compiled': {why}", "loop")

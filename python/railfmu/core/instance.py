"""One FMU instance driven step by step: the layer through which every driver of railfmu runs an
FMU (single runs and their streams, the continuation in speed, the co-simulation master), as
nm_stepper is the one stepper in C.

An instance passes through the FMI states in order: instantiate() (experiment set up, start
values set), enter_initialization() (inputs may be set), exit_initialization() (running at
start_time); each runs those before it that have not run. As a context manager it is
instantiated and initialised on entry and freed on exit. step(t, H) takes one communication step;
advance() takes many on a grid and reads the outputs after each into preallocated rows
(OutputRows) through the raw get calls, without Python lists.

The status follows scipy's OdeSolver: 'running'; 'discarded' when the FMU discarded a step
(fmi2Discard: it keeps its last good state, at last_successful_time; a master restores a state it
saved with set_state and retries, e.g. with a shorter step); 'failed' after an error, which the
FMU does not recover from. A failing FMI call raises SimulationError with that status, the time
and the instance's log.

The FMI version is the caller's choice (open_instance(fmi_version=...)): Instance holds what does
not depend on it, FMI2Instance the FMI 2.0 calls through fmpy's FMU2Slave, FMI3Instance the FMI
3.0 calls through fmpy's FMU3Slave. Each implements the same primitives (the methods starting
with an underscore, and the fast calls _do_step, _get_real, _set_real, _get_integer,
_get_boolean on the handle _c, in the FMI 2 C API's argument order). Variables are named and
referenced as scalars for both (railfmu.core.fmu.scalar_variables: q[1] .. q[23]); the FMI 3
instance turns them into calls on its arrays.
"""
from __future__ import annotations

import abc
import ctypes
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2LastSuccessfulTime)
from fmpy.fmi3 import FMU3Slave

from .errors import ParameterError, SimulationError
from .fmu import fmi_version_for, read_interface, resolve, unzipped_fmu, variable_map
from .validation import check_start_values, finite

RUNNING, DISCARDED, FAILED = "running", "discarded", "failed"
#: the status code of a discarded call (fmi2Discard, fmi3Discard)
_DISCARD = 2

# the FMI states an instance passes through, in order
_NEW, _INSTANTIATED, _INITIALIZING, _INITIALIZED = range(4)

_c_double_p = ctypes.POINTER(ctypes.c_double)


@dataclass(frozen=True)
class FMUState:
    """A saved state of one instance (get_state), with the communication time it was saved at
    (s). Valid until freed with the instance's free_state, or until the instance is closed."""
    handle: object
    time: float


class Instance(abc.ABC):
    """One instance of the FMU at `fmu` (None: the vehicle FMU of the build).

    start_values: parameters and start values by model-description name, SI units, checked
    against the interface before anything is instantiated (ParameterError naming the variable).
    name: the FMI instance name. start_time, stop_time: the experiment, s. messages: a list the
    FMU's log lines are appended to as '[category] text' (default: a new one); it is ``log``."""

    fmi_version = ""
    #: the C types of the FMI version's Integer and Boolean values
    c_integer: type = ctypes.c_int
    c_boolean: type = ctypes.c_int

    def __init__(self, fmu: Path | str | None = None, start_values: Mapping[str, float] | None = None, *,
                 name: str = "railfmu", start_time: float = 0.0, stop_time: float | None = None,
                 messages: list[str] | None = None):
        self.path = resolve(fmu)
        self.interface = read_interface(self.path)
        if self.interface.coSimulation is None:
            raise ParameterError(f"{self.path} does not support co-simulation", "fmu")
        if self.fmi_version and self.interface.fmiVersion.split(".")[0] != self.fmi_version.split(".")[0]:
            raise ParameterError(f"{self.path} is an FMI {self.interface.fmiVersion} FMU, not FMI {self.fmi_version}",
                                 "fmu")
        self.variables = variable_map(self.path)
        self.start_values = check_start_values(dict(start_values or {}), self.path)
        self.name = name
        self.start_time = finite("start_time", start_time, "s")
        self.stop_time = None if stop_time is None else finite("stop_time", stop_time, "s")
        self.log: list[str] = messages if messages is not None else []
        self.status = RUNNING
        self.time = self.start_time
        self._discarded_at = self.start_time
        self._phase = _NEW
        self._stepping = False         # initialised and running: step() checks nothing else

    # ---- the FMI states -------------------------------------------------------------------

    def instantiate(self) -> "Instance":
        """Instantiate, set up the experiment and set the start values (each with its
        variable's own setter): a fresh instance, running at start_time (also after a close).
        On failure the instance is freed and SimulationError raised."""
        if self._phase < _INSTANTIATED:
            self.status, self.time = RUNNING, self.start_time       # a fresh instance
            self._instantiate()
            self._phase = _INSTANTIATED
            try:
                self._setup_experiment()
                self._set_start_values()
            except FMICallException as exc:
                error = self._failure(exc, self.start_time)
                self._free()
                self._phase = _NEW
                raise error from exc
        return self

    def enter_initialization(self) -> "Instance":
        """Initialization mode, in which inputs may be set (instantiates first if needed)."""
        return self.instantiate()._reach(_INITIALIZING, self._enter_initialization)

    def exit_initialization(self) -> "Instance":
        """Leave initialization mode: running at start_time (enters it first if needed)."""
        self.enter_initialization()._reach(_INITIALIZED, self._exit_initialization)
        self._stepping = self.status == RUNNING
        return self

    def _reach(self, phase: int, call: Callable[[], None]) -> "Instance":
        if self._phase < phase:
            self._call(call, self.start_time)
            self._phase = phase
        return self

    def __enter__(self) -> "Instance":
        try:
            return self.exit_initialization()
        except BaseException:
            self.close()
            raise

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Terminate (when running or discarded) and free the instance; idempotent."""
        self._stepping = False
        if self._phase == _NEW:
            return
        try:
            if self._phase == _INITIALIZED and self.status != FAILED:
                self._terminate()
        except FMICallException:
            pass          # an instance that refuses to terminate is freed all the same
        finally:
            self._free()
            self._phase = _NEW

    # ---- stepping --------------------------------------------------------------------------

    def step(self, t: float, H: float) -> None:
        """One communication step from `t` (s; the instance's time) over `H` s."""
        if not self._stepping:
            self._require_running()
        try:
            self._do_step(self._c, t, H, True)
        except FMICallException as exc:
            raise self._failure(exc, t) from exc
        self.time = t + H

    def advance(self, t0: float, H: float, k_from: int, k_to: int, rows: "OutputRows | None" = None,
                first_row: int = 0, *, before_step: Callable[[float], None] | None = None,
                on_grid: bool = True) -> None:
        """Communication steps k = k_from .. k_to - 1 of the grid t_k = t0 + k H (s), each from
        t_k, of size t_{k+1} - t_k with `on_grid` (it ends on the grid point, as fmpy's
        simulate_fmu steps), else of size H. before_step(t_k) is called before each step (e.g.
        to set inputs); after it the outputs are read into `rows`, rows first_row, first_row +
        1, ..., with the time t_{k+1}. rows.filled is the number of the next row to read, also
        when a step fails (SimulationError)."""
        self._require_running()
        do_step, c = self._do_step, self._c
        read = rows.read if rows is not None else None
        r = first_row
        t = t_next = t0 + k_from * H
        try:
            for k in range(k_from, k_to):
                t = t_next
                if before_step is not None:
                    before_step(t)
                t_next = t0 + (k + 1) * H
                do_step(c, t, t_next - t if on_grid else H, True)
                if read is not None:
                    read(r, t_next)
                    r += 1
        except FMICallException as exc:
            self.time = t
            raise self._failure(exc, t) from exc
        finally:
            if rows is not None:
                rows.filled = r
        if k_to > k_from:
            self.time = t_next

    def read(self, rows: "OutputRows", r: int, t: float) -> None:
        """Row r of `rows`: the time t (s) and the outputs' current values."""
        self._call(rows.read, t, r, t)

    # ---- values ----------------------------------------------------------------------------

    def value_references(self, names: Sequence[str]) -> list[int]:
        """The value references of variables, by name (ParameterError for an unknown one)."""
        out = []
        for n in names:
            v = self.variables.get(n)
            if v is None:
                raise ParameterError(f"{self.path.name} has no variable {n!r}", n)
            out.append(v.valueReference)
        return out

    def real_reader(self, names: Sequence[str]) -> Callable[[np.ndarray], None]:
        """A function that reads the Real variables `names` into a contiguous float64 array of
        their length (one raw get call)."""
        n = len(names)
        vr = (ctypes.c_uint * max(n, 1))(*self.value_references(names))
        get, c = self._get_real, self._c

        def read(out: np.ndarray) -> None:
            if n:
                try:
                    get(c, vr, n, out.ctypes.data_as(_c_double_p))
                except FMICallException as exc:
                    raise self._failure(exc, self.time) from exc
        return read

    def real_writer(self, names: Sequence[str]) -> Callable[[Sequence[float]], None]:
        """A function that sets the Real variables `names` from a sequence of their length."""
        n = len(names)
        vr = (ctypes.c_uint * max(n, 1))(*self.value_references(names))
        buf = (ctypes.c_double * max(n, 1))()
        view = np.ctypeslib.as_array(buf)[:n]
        set_, c = self._set_real, self._c

        def write(values: Sequence[float]) -> None:
            if n:
                view[:] = values
                try:
                    set_(c, vr, n, buf)
                except FMICallException as exc:
                    raise self._failure(exc, self.time) from exc
        return write

    def real_derivative_writer(self, names: Sequence[str]) -> Callable[[Sequence[float]], None]:
        """A function that sets the first time derivatives (unit of the input per s) of the
        continuous Real inputs `names` from a sequence of their length (fmi2SetRealInputDerivatives,
        order 1; one raw call): over the next step from t the FMU takes each input as
        u(t) + u'(t)(tau - t). A derivative holds until it is set again."""
        n = len(names)
        vr = (ctypes.c_uint * max(n, 1))(*self.value_references(names))
        order = (self.c_integer * max(n, 1))(*([1] * n))
        buf = (ctypes.c_double * max(n, 1))()
        view = np.ctypeslib.as_array(buf)[:n]
        set_, c = self._set_real_derivatives, self._c

        def write(values: Sequence[float]) -> None:
            if n:
                view[:] = values
                try:
                    set_(c, vr, n, order, buf)
                except FMICallException as exc:
                    raise self._failure(exc, self.time) from exc
        return write

    def get_real(self, names: Sequence[str]) -> np.ndarray:
        """The values of Real variables, by name."""
        out = np.empty(len(names))
        self.real_reader(names)(out)
        return out

    def set_real(self, names: Sequence[str], values: Sequence[float]) -> None:
        """Set Real variables (inputs, tunable parameters), by name (SI units)."""
        self.real_writer(names)(values)

    def output_rows(self, names: Sequence[str], rows: int) -> "OutputRows":
        """A preallocated block of `rows` rows for the outputs `names` (see OutputRows)."""
        return OutputRows(self, names, rows)

    # ---- FMU state -------------------------------------------------------------------------

    def get_state(self) -> FMUState:
        """The instance's whole state, to set again with set_state (and free with free_state)."""
        return FMUState(self._call(self._get_state, self.time), self.time)

    def set_state(self, state: FMUState) -> None:
        """Go back (or on) to a saved state; a discarded instance runs again from it."""
        self._call(self._set_state, state.time, state.handle)
        self.time = state.time
        self.status = RUNNING
        self._stepping = self._phase == _INITIALIZED

    def free_state(self, state: FMUState) -> None:
        """Free a state of get_state or deserialize_state (the instance's own memory)."""
        self._call(self._free_state, self.time, state.handle)

    def serialize_state(self, state: FMUState) -> bytes:
        """A saved state as bytes (for another process, or a fresh instance of the same FMU)."""
        return self._call(self._serialize_state, self.time, state.handle)

    def deserialize_state(self, data: bytes, time: float) -> FMUState:
        """A state from serialize_state's bytes, saved at `time` (s)."""
        return FMUState(self._call(self._deserialize_state, time, data), float(time))

    # ---- errors ----------------------------------------------------------------------------

    def error(self, what: str, status: str = FAILED, time: float | None = None) -> SimulationError:
        """SimulationError for this instance: `what`, where and when, and the tail of its log."""
        t = self.time if time is None else time
        return SimulationError.with_log(f"{what} in {self.name} ({self.interface.modelName}) at t = {t:.9g} s",
                                        status, t, self.log)

    @property
    def last_successful_time(self) -> float:
        """The time (s) of the FMU's last good state: after a discard, fmi2GetRealStatus's
        fmi2LastSuccessfulTime or fmi3DoStep's lastSuccessfulTime (it may lie inside the
        discarded step); else the current time."""
        return self._discarded_at if self.status == DISCARDED else self.time

    def call_failed(self, exc: FMICallException, t: float) -> SimulationError:
        """The SimulationError of an FMI call of this instance that another caller made (the
        compiled co-simulation loop) and that failed at `t` (s), with the status set as if the
        call had been made here."""
        return self._failure(exc, t)

    def _failure(self, exc: FMICallException, t: float) -> SimulationError:
        self._stepping = False
        what = str(exc).rstrip(".")
        if exc.status == _DISCARD:
            self.status = DISCARDED
            self._discarded_at = self._last_successful_time(t)
            return self.error(f"{what} (the step from t = {t:.9g} s)", DISCARDED, self._discarded_at)
        self.status = FAILED
        return self.error(what, FAILED, t)

    def _call(self, fn: Callable, t: float, *args):
        try:
            return fn(*args)
        except FMICallException as exc:
            raise self._failure(exc, t) from exc

    def _require_running(self) -> None:
        if self._phase < _INITIALIZED:
            self.exit_initialization()
        if self.status != RUNNING:
            raise self.error(f"the instance is {self.status}: restore a saved state (set_state) before stepping",
                             self.status)

    # ---- the primitives of an FMI version --------------------------------------------------

    @abc.abstractmethod
    def _instantiate(self) -> None:
        """Load and instantiate the FMU; set the instance handle _c and the fast calls, in the C
        API's argument order: _do_step(c, t, H, no_set_prior), _get_real(c, vr, n, double_ptr),
        _set_real(c, vr, n, double_buffer), _get_integer(c, vr, n, buffer), _get_boolean(c, vr,
        n, buffer), _set_real_derivatives(c, vr, n, order, double_buffer), each raising
        fmpy's FMICallException for a status above warning (bound
        methods: they run once or twice per communication step)."""

    @abc.abstractmethod
    def _setup_experiment(self) -> None: ...

    @abc.abstractmethod
    def _set_start_values(self) -> None: ...

    @abc.abstractmethod
    def _enter_initialization(self) -> None: ...

    @abc.abstractmethod
    def _exit_initialization(self) -> None: ...

    @abc.abstractmethod
    def _last_successful_time(self, t: float) -> float:
        """The FMU's last successful time after a discarded step from `t`."""

    @abc.abstractmethod
    def _get_state(self): ...

    @abc.abstractmethod
    def _set_state(self, handle) -> None: ...

    @abc.abstractmethod
    def _free_state(self, handle) -> None: ...

    @abc.abstractmethod
    def _serialize_state(self, handle) -> bytes: ...

    @abc.abstractmethod
    def _deserialize_state(self, data: bytes): ...

    @abc.abstractmethod
    def _terminate(self) -> None: ...

    @abc.abstractmethod
    def _free(self) -> None: ...


class FMI2Instance(Instance):
    """An FMI 2.0 Co-Simulation instance through fmpy's FMU2Slave (``slave`` once instantiated).

    The logger is this instance's own: fmpy's logger proxy keeps one logger per process, which
    would send every instance's lines to the last one opened. The FMUs pass finished text with
    '%' escaped as '%%' (a printf format without arguments), undone here."""

    fmi_version = "2.0"
    slave: FMU2Slave | None = None

    def _logger(self, env, instance, status, category, message) -> None:
        def text(b) -> str:
            return b.decode(errors="replace") if isinstance(b, bytes) else str(b)
        self.log.append(f"[{text(category)}] {text(message).replace('%%', '%')}")

    def _instantiate(self) -> None:
        md = self.interface
        cb = fmi2CallbackFunctions()
        logger = fmi2CallbackLoggerTYPE(self._logger)
        cb.logger = logger
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped_fmu(self.path),
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=self.name)
        try:
            slave.instantiate(callbacks=cb)
        except Exception as exc:     # fmpy raises a plain Exception when fmi2Instantiate returns NULL
            self.status = FAILED
            slave.freeLibrary()
            raise self.error(f"fmi2Instantiate failed: {exc}", FAILED, self.start_time) from exc
        self._callbacks = (cb, logger)        # the FMU calls them as long as it lives
        self.slave = slave
        c = slave.component
        self._c = c
        self._do_step, self._get_real, self._set_real = slave.fmi2DoStep, slave.fmi2GetReal, slave.fmi2SetReal
        self._get_integer, self._get_boolean = slave.fmi2GetInteger, slave.fmi2GetBoolean
        self._set_real_derivatives = slave.fmi2SetRealInputDerivatives

    def _setup_experiment(self) -> None:
        if self.stop_time is None:
            self.slave.setupExperiment(startTime=self.start_time)
        else:
            self.slave.setupExperiment(startTime=self.start_time, stopTime=self.stop_time)

    def _set_start_values(self) -> None:
        s = self.slave
        for name, value in self.start_values.items():
            v = self.variables[name]
            if v.type == "Real":
                s.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                s.setBoolean([v.valueReference], [bool(value)])
            else:
                s.setInteger([v.valueReference], [int(value)])

    def _enter_initialization(self) -> None:
        self.slave.enterInitializationMode()

    def _exit_initialization(self) -> None:
        self.slave.exitInitializationMode()

    def _last_successful_time(self, t: float) -> float:
        try:
            return float(self.slave.getRealStatus(fmi2LastSuccessfulTime))
        except FMICallException:
            return t

    def _get_state(self):
        return self.slave.getFMUstate()

    def _set_state(self, handle) -> None:
        self.slave.setFMUstate(handle)

    def _free_state(self, handle) -> None:
        self.slave.freeFMUstate(handle)

    def _serialize_state(self, handle) -> bytes:
        return self.slave.serializeFMUstate(handle)

    def _deserialize_state(self, data: bytes):
        return self.slave.deSerializeFMUstate(data)

    def _terminate(self) -> None:
        self.slave.terminate()

    def _free(self) -> None:
        self.slave.freeInstance()
        self.slave = None


class _ArrayCalls:
    """The FMI 2-style calls of the drivers, f(c, vr, n, values) on n scalars, over an FMI 3
    getter or setter f3(c, vr3, n3, values, nValues) on its variables (arrays included).

    A call whose scalars are all FMI 3 scalars passes straight through. Otherwise a plan, made
    once per list of references, names the FMI 3 variables that hold them (each whole array
    once) and where each scalar is among their values: a get reads the variables and picks the
    scalars; a set reads them, puts the scalars in and writes them back whole."""

    def __init__(self, owner: dict[int, tuple[int, int]], length: dict[int, int], ctype: type):
        self._owner, self._length, self._ctype = owner, length, ctype
        self._plans: dict[bytes, tuple | None] = {}

    def plan(self, vr, n: int):
        key = bytes(memoryview(vr).cast("B")[:4 * n])
        p = self._plans.get(key, False)
        if p is False:
            refs = list(vr[:n])
            if all(self._owner.get(r, (None, 0)) == (r, 0) and self._length.get(r) == 1 for r in refs):
                p = None
            else:
                unknown = [r for r in refs if r not in self._owner]
                if unknown:
                    raise ParameterError(f"value reference {unknown[0]} is not a variable of the FMU", "vr")
                vars3 = list(dict.fromkeys(self._owner[r][0] for r in refs))
                start = np.cumsum([0] + [self._length[v] for v in vars3])
                pos = {v: int(start[k]) for k, v in enumerate(vars3)}
                idx = np.array([pos[self._owner[r][0]] + self._owner[r][1] for r in refs], dtype=np.intp)
                n_values = int(start[-1])
                buf = (self._ctype * n_values)()
                p = ((ctypes.c_uint * len(vars3))(*vars3), len(vars3), n_values, buf,
                     np.ctypeslib.as_array(buf), idx)
            self._plans[key] = p
        return p

    def getter(self, get3: Callable) -> Callable:
        ctype = self._ctype

        def get(c, vr, n, out) -> None:
            p = self.plan(vr, n)
            if p is None:
                get3(c, vr, n, out, n)
                return
            vr3, n3, nv, buf, view, idx = p
            get3(c, vr3, n3, buf, nv)
            np.ctypeslib.as_array(ctypes.cast(out, ctypes.POINTER(ctype)), shape=(n,))[:] = view[idx]
        return get

    def setter(self, get3: Callable, set3: Callable) -> Callable:
        ctype = self._ctype

        def set_(c, vr, n, values) -> None:
            p = self.plan(vr, n)
            if p is None:
                set3(c, vr, n, values, n)
                return
            vr3, n3, nv, buf, view, idx = p
            get3(c, vr3, n3, buf, nv)
            view[idx] = np.ctypeslib.as_array(ctypes.cast(values, ctypes.POINTER(ctype)), shape=(n,))
            set3(c, vr3, n3, buf, nv)
        return set_


class FMI3Instance(Instance):
    """An FMI 3.0 Co-Simulation instance through fmpy's FMU3Slave (``slave`` once instantiated),
    for the FMUs of build/fmi3 (railfmu.core.fmu.fmu_path(fmi_version=3)).

    Variables are the scalars of railfmu.core.fmu.scalar_variables (q[k] is element k of the
    array q); start values go in whole arrays, the model description's start values where none
    is given. fmi3DoStep's lastSuccessfulTime is kept for a discarded step (fmpy raises on
    fmi3Discard, as on fmi2Discard, and the instance reports it the same way). The logger gets
    the finished text: FMI 3 has no format to unescape and no memory callbacks."""

    fmi_version = "3.0"
    c_integer = ctypes.c_int32
    c_boolean = ctypes.c_bool
    slave: FMU3Slave | None = None

    def _logger(self, env, status, category, message) -> None:
        def text(b) -> str:
            return b.decode(errors="replace") if isinstance(b, bytes) else str(b)
        self.log.append(f"[{text(category)}] {text(message)}")

    def _instantiate(self) -> None:
        md = self.interface
        slave = FMU3Slave(guid=md.guid, unzipDirectory=unzipped_fmu(self.path),
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=self.name)
        try:
            slave.instantiate(logMessage=self._logger)
        except Exception as exc:     # fmpy raises a plain Exception when instantiation returns NULL
            self.status = FAILED
            slave.freeLibrary()
            raise self.error(f"fmi3InstantiateCoSimulation failed: {exc}", FAILED, self.start_time) from exc
        self.slave = slave
        self._c = slave.component
        owner, length = {}, {}
        for v in md.modelVariables:
            n = int(v.dimensions[0].start) if v.dimensions else 1
            length[v.valueReference] = n
            for k in range(n):
                owner[v.valueReference + k] = (v.valueReference, k)
        self._vars3 = {v.valueReference: v for v in md.modelVariables}
        self._length = length
        reals = _ArrayCalls(owner, length, ctypes.c_double)
        ints = _ArrayCalls(owner, length, ctypes.c_int32)
        bools = _ArrayCalls(owner, length, ctypes.c_bool)
        self._get_real = reals.getter(slave.fmi3GetFloat64)
        self._set_real = reals.setter(slave.fmi3GetFloat64, slave.fmi3SetFloat64)
        self._get_integer = ints.getter(slave.fmi3GetInt32)
        self._get_boolean = bools.getter(slave.fmi3GetBoolean)
        flags = [ctypes.c_bool() for _ in range(3)]
        last = ctypes.c_double()
        refs = [ctypes.byref(f) for f in flags] + [ctypes.byref(last)]
        do_step3 = slave.fmi3DoStep
        self._last_time = self.start_time

        def do_step(c, t: float, H: float, no_set_prior: bool) -> None:
            try:
                do_step3(c, t, H, no_set_prior, *refs)
            except FMICallException as exc:
                if exc.status == _DISCARD:
                    self._last_time = last.value
                raise
        self._do_step = do_step

    def _setup_experiment(self) -> None:
        """FMI 3 sets up the experiment on entering initialization mode (_enter_initialization)."""

    def _set_start_values(self) -> None:
        s, md_vars = self.slave, self._vars3
        whole: dict[int, list] = {}
        for name, value in self.start_values.items():
            v = self.variables[name]
            vr3 = v.valueReference
            while vr3 not in md_vars:            # an element of an array: the array's reference
                vr3 -= 1
            if vr3 not in whole:
                v3 = md_vars[vr3]
                n = self._length[vr3]
                starts = str(v3.start).split() if v3.start is not None else ["0"] * n
                whole[vr3] = [float(x) if v3.type == "Float64" else int(float(x)) if v3.type == "Int32"
                              else x == "true" for x in (starts if len(starts) == n else starts * n)]
            whole[vr3][v.valueReference - vr3] = value
        for vr3, values in whole.items():
            t = md_vars[vr3].type
            if t == "Float64":
                s.setFloat64([vr3], [float(x) for x in values])
            elif t == "Boolean":
                s.setBoolean([vr3], [bool(x) for x in values])
            else:
                s.setInt32([vr3], [int(x) for x in values])

    def _enter_initialization(self) -> None:
        self.slave.enterInitializationMode(startTime=self.start_time, stopTime=self.stop_time)

    def _exit_initialization(self) -> None:
        self.slave.exitInitializationMode()

    def _last_successful_time(self, t: float) -> float:
        return float(self._last_time)

    def _get_state(self):
        return self.slave.getFMUState()

    def _set_state(self, handle) -> None:
        self.slave.setFMUState(handle)

    def _free_state(self, handle) -> None:
        self.slave.freeFMUState(handle)

    def _serialize_state(self, handle) -> bytes:
        return self.slave.serializeFMUState(handle)

    def _deserialize_state(self, data: bytes):
        return self.slave.deserializeFMUState(data)

    def _terminate(self) -> None:
        self.slave.terminate()

    def _free(self) -> None:
        self.slave.freeInstance()
        self.slave = None


#: the instance class of each FMI version
INSTANCE_CLASSES: dict[str, type[Instance]] = {"2.0": FMI2Instance, "3.0": FMI3Instance}


def open_instance(fmu: Path | str | None = None, start_values: Mapping[str, float] | None = None, *,
                  fmi_version: int | str | None = None, **kwargs) -> Instance:
    """An instance of the FMU at `fmu` for the FMI version the caller chooses (2 or 3; None: the
    FMU's own, or 2 for the default FMU; not yet instantiated: use it as a context manager, or call
    its state methods). `fmu` None is the vehicle FMU of that version's build. kwargs as Instance."""
    key = fmi_version_for(fmu, fmi_version)
    return INSTANCE_CLASSES[key](resolve(fmu, key), start_values, **kwargs)


class OutputRows:
    """A preallocated float64 block of `rows` rows for the outputs `names` of an instantiated
    instance: column 0 is the time (s), then the outputs in the order given (Integer and Boolean
    outputs as numbers). read(r, t) fills row r: the Reals straight into it through the raw get
    call (no Python lists), Integers and Booleans through one buffer each. take(n) hands out a
    copy of the first n rows. ``filled`` is set by Instance.advance to the rows it has read."""

    def __init__(self, instance: Instance, names: Sequence[str], rows: int):
        if isinstance(rows, bool) or not isinstance(rows, int) or rows < 1:
            raise ParameterError(f"block_rows = {rows!r} must be an integer >= 1", "block_rows")
        names = list(names)
        var = instance.variables
        for n in names:
            if n not in var:
                raise ParameterError(f"unknown output {n!r}", n)
        # the block holds [time, Reals..., Integers..., Booleans...]: the Reals are read straight
        # into the block row; take() puts the columns back in the caller's order
        by_type = {t: [k for k, n in enumerate(names) if var[n].type in ts]
                   for t, ts in (("r", ("Real",)), ("i", ("Integer", "Enumeration")), ("b", ("Boolean",)))}
        if sum(len(c) for c in by_type.values()) != len(names):
            raise ParameterError("outputs of type String are not supported", "outputs")
        order = by_type["r"] + by_type["i"] + by_type["b"]        # block column j + 1 holds output order[j]
        self.names = names
        self._to_caller = np.concatenate([[0], 1 + np.argsort(order)]).astype(int)
        nr, ni, nb = len(by_type["r"]), len(by_type["i"]), len(by_type["b"])

        def vr_array(cols):
            return (ctypes.c_uint * max(len(cols), 1))(*[var[names[k]].valueReference for k in cols])
        vr_real, vr_int, vr_bool = vr_array(by_type["r"]), vr_array(by_type["i"]), vr_array(by_type["b"])
        int_buf = (instance.c_integer * max(ni, 1))()
        bool_buf = (instance.c_boolean * max(nb, 1))()
        to_int = np.ctypeslib.as_array(int_buf)[:ni]
        to_bool = np.ctypeslib.as_array(bool_buf)[:nb]
        self.block = block = np.empty((rows, 1 + len(names)))
        row_ptr = [ctypes.cast(block.ctypes.data + (r * block.shape[1] + 1) * block.itemsize, _c_double_p)
                   for r in range(rows)]                              # where each row's Reals go
        get_real, get_int, get_bool, c = instance._get_real, instance._get_integer, instance._get_boolean, instance._c
        self._buffers = (vr_real, vr_int, vr_bool, int_buf, bool_buf, row_ptr)    # kept alive with the block
        self.filled = 0

        def read(r: int, t: float) -> None:
            block[r, 0] = t
            if nr:
                get_real(c, vr_real, nr, row_ptr[r])
            if ni:
                get_int(c, vr_int, ni, int_buf)
                block[r, 1 + nr:1 + nr + ni] = to_int
            if nb:
                get_bool(c, vr_bool, nb, bool_buf)
                block[r, 1 + nr + ni:] = to_bool
        #: read(r, t): row r gets the time t (s) and the outputs' current values (a closure: it
        #: runs once per communication step)
        self.read = read

    def __len__(self) -> int:
        return len(self.block)

    def take(self, n: int | None = None) -> np.ndarray:
        """A copy of the first `n` rows (default all), columns in the caller's order."""
        return (self.block if n is None else self.block[:n])[:, self._to_caller]

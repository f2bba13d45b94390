"""The master's compiled loop (fmu_src/cosim/cosim_loop.c, railfmu.cosim.compiled) against its
Python loop, the reference path: bit-identical records for trains on a bridge and/or a track,
Gauss-Seidel and Jacobi, any record_every and start time; the same FMI calls in the same order,
stopping at the same failing call; and the same SimulationError (status, time, log) when an FMU
discards a step."""
from __future__ import annotations

import ctypes
import warnings
from types import SimpleNamespace

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from railfmu.core.errors import ParameterError, SimulationError
from railfmu.cosim import Connection, Master, ProfileComponent, TrackSpec, Variable, build_system, cosimulate
from railfmu.cosim import compiled as cl          # its ctypes structures, to build a system by hand
from railfmu.cosim.compiled import library_path, load_library

pytestmark = pytest.mark.skipif(load_library() is None, reason="the compiled loop is not built (make fmus)")

SPEED = 250.0 / 3.6


def outputs_of(component, n: int | None = None) -> list[str]:
    """The first n Real outputs of a component (all with None)."""
    names = [v.name for v in component.variables.values() if v.causality == "output" and v.type == "Real"]
    return names if n is None else names[:n]


def run_both(build, duration: float, method: str, record_every: int = 1, t0: float = 0.0,
             n_record: int | None = 30):
    """The same system, built twice by `build`, run with each loop; returns (python, compiled)."""
    out = []
    for loop in ("python", "compiled"):
        comps, conns = build()
        m = Master(comps, conns, H=1e-3, method=method, loop=loop,
                   record={c.name: outputs_of(c, n_record) for c in comps})
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out.append(m.run(duration, record_every=record_every, t0=t0))
        assert m.loop_used == loop
    return out


def assert_bit_identical(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    for name in a:
        assert a[name].dtype == b[name].dtype
        assert len(a[name]) == len(b[name]) > 1
        assert a[name].tobytes() == b[name].tobytes(), f"{name} differs"


def system(n_vehicles: int, bridge: bool, track):
    def build():
        comps, conns, _ = build_system(n_vehicles, SPEED, bridge=True if bridge else None, track=track, lead_in=1.0)
        return comps, conns
    return build


@pytest.mark.parametrize("n_vehicles, bridge, track, method, record_every, t0", [
    (1, True, None, "gauss-seidel", 1, 0.0),
    (3, True, "low", "gauss-seidel", 7, 0.5),
    (2, False, TrackSpec("high", seed=3), "jacobi", 2, 0.125),
    (4, True, None, "jacobi", 1, 0.0),
    (2, True, "low", "jacobi", 3, 1.0),
])
def test_compiled_loop_records_bit_identical_results(n_vehicles, bridge, track, method, record_every, t0):
    """Every recorded output of every instance, at every recorded time, has the same bits in
    both loops (the vehicles' flange forces included: at 250 km/h the vehicle hunts, so a
    difference in any last bit would grow)."""
    py, cc = run_both(system(n_vehicles, bridge, track), 0.3, method, record_every, t0)
    assert_bit_identical(py, cc)
    first = py["vehicle01"]
    assert first["time"][0] == t0 and np.all(np.diff(first["time"]) > 0)
    assert len(first) == 300 // record_every + 1
    assert np.max(np.abs(first["q[1]"])) > 0                         # the vehicle did move


def test_sixteen_vehicles_on_the_bridge_bit_identical_with_every_output():
    """The largest system the bridge takes (64 loads), every Real output recorded."""
    py, cc = run_both(system(16, True, None), 0.1, "gauss-seidel", n_record=None)
    assert_bit_identical(py, cc)
    assert np.max(np.abs(py["bridge"]["midspan.z"])) > 0             # loaded


def test_step_finished_sees_the_same_times_and_results():
    """With step_finished the compiled loop takes one step per call and reports each step's end
    time as the Python loop does; the results stay bit-identical."""
    seen = {}
    res = {}
    for loop in ("python", "compiled"):
        comps, conns = system(1, True, None)()
        m = Master(comps, conns, H=1e-3, loop=loop)
        seen[loop] = []
        res[loop] = m.run(0.05, t0=0.2, step_finished=seen[loop].append)
    assert seen["python"] == seen["compiled"] and len(seen["python"]) == 50
    assert seen["python"][-1] == 0.2 + 49 * 1e-3 + 1e-3
    assert_bit_identical(res["python"], res["compiled"])


def test_cosimulate_takes_the_compiled_loop_by_default():
    """loop = 'auto' (the default) runs a system of FMUs in the compiled loop; cosimulate's
    result is then the same as the Python loop's."""
    comps, conns = system(1, True, None)()
    m = Master(comps, conns)
    m.run(0.01)
    assert m.loop == "auto" and m.loop_used == "compiled"
    r = cosimulate(1, 250.0, 0.2, bridge=True, lead_in=1.0)
    comps, conns = system(1, True, None)()
    ref = Master(comps, conns, loop="python",
                 record={"vehicle01": list(r.vehicles[0].dtype.names[1:]),
                         "bridge": list(r.bridge.dtype.names[1:])}).run(0.2)
    assert r.vehicles[0].tobytes() == ref["vehicle01"].tobytes()
    assert r.bridge.tobytes() == ref["bridge"].tobytes()


def profile() -> ProfileComponent:
    s = np.linspace(-50.0, 200.0, 251)
    return ProfileComponent("profile", s, 1e-3 * np.sin(s / 7.0), 5e-4 * np.cos(s / 11.0), speed=SPEED)


def test_a_python_component_runs_on_the_python_path_with_auto_and_is_refused_by_compiled():
    comps, conns, _ = build_system(1, SPEED, track=profile(), lead_in=1.0)
    m = Master(comps, conns)
    r = m.run(0.05)
    assert m.loop_used == "python" and len(r["vehicle01"]) == 51
    comps, conns, _ = build_system(1, SPEED, track=profile(), lead_in=1.0)
    with pytest.raises(ParameterError, match=r"loop = 'compiled': track01 is not an FMI 2\.0 FMU") as e:
        Master(comps, conns, loop="compiled").run(0.05)
    assert e.value.name == "loop"


def test_loop_argument_is_checked(monkeypatch, tmp_path):
    comps, conns = system(1, True, None)()
    with pytest.raises(ParameterError, match="loop = 'fast': use one of auto, compiled, python"):
        Master(comps, conns, loop="fast")
    # without the library: 'compiled' is refused up front, 'auto' falls back to the Python loop
    monkeypatch.setenv("RAILFMU_FMU_DIR", str(tmp_path))
    assert not library_path().exists()
    with pytest.raises(ParameterError, match="is not built") as e:
        Master(comps, conns, loop="compiled")
    assert e.value.name == "loop"


def test_auto_without_the_library_runs_the_python_loop(monkeypatch, tmp_path):
    comps, conns = system(1, True, None)()
    monkeypatch.setattr("railfmu.cosim.compiled.library_path", lambda: tmp_path / "cosim_loop.so")
    m = Master(comps, conns)
    m.run(0.01)
    assert m.loop_used == "python"


@pytest.mark.parametrize("method", ["gauss-seidel", "jacobi"])
def test_a_discarded_step_raises_the_same_error_in_both_loops(method):
    """maxIterations = 2 makes the vehicle's force iteration fail at t = 14.1 ms (a step the
    FMU discards, keeping its last good state): both loops raise SimulationError with status
    'discarded', the FMU's last successful time, the same message and the same log, and the
    instance's time stays where its last good step left it."""
    errors, times = [], []
    for loop in ("python", "compiled"):
        comps, conns, _ = build_system(2, SPEED, bridge=True, lead_in=-3.0,
                                       vehicle_start_values={"maxIterations": 2})
        m = Master(comps, conns, method=method, loop=loop)
        with pytest.raises(SimulationError) as e:
            m.run(0.5)
        assert isinstance(e.value.__cause__, FMICallException)
        errors.append(e.value)
        times.append({c.name: c.instance.time for c in comps})
    py, cc = errors
    assert py.status == cc.status == "discarded"
    assert 0.0 < py.time == cc.time < 0.5
    assert str(py) == str(cc) and py.log == cc.log
    assert "fmi2DoStep failed with status 2 (discard)" in str(cc) and "maxIterations" in str(cc)
    assert times[0] == times[1]


# ---- the FMI calls themselves, through components that log them -------------------------------

_STATUS = ctypes.c_int
_DO_STEP = ctypes.CFUNCTYPE(_STATUS, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int)
_REAL = ctypes.CFUNCTYPE(_STATUS, ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t,
                         ctypes.POINTER(ctypes.c_double))


class LoggingFMU:
    """An FMI 2.0 component written in Python: its fmi2SetReal, fmi2DoStep and fmi2GetReal are
    C-callable functions (as an FMU's are) that append each call to a shared log and return the
    status `statuses` gives for (call, n-th call of that kind). Its outputs depend on its inputs
    and time, so the order of the calls shows in the values. The Python loop calls the same
    functions through the component methods, as FMUComponent does."""

    fmi_version = "2.0"

    def __init__(self, name: str, log: list, n_in: int, n_out: int, statuses: dict | None = None):
        self.name, self.log, self.statuses = name, log, dict(statuses or {})
        self.variables = {f"u{j}": Variable(f"u{j}", "input", "Real", None) for j in range(n_in)}
        self.variables.update({f"y{j}": Variable(f"y{j}", "output", "Real", None) for j in range(n_out)})
        self.state = 0.0
        self.calls = {"set": 0, "step": 0, "get": 0}
        self._c_set, self._c_step, self._c_get = _REAL(self._set), _DO_STEP(self._step), _REAL(self._get)
        self.slave = SimpleNamespace(dll=SimpleNamespace(fmi2SetReal=self._c_set, fmi2DoStep=self._c_step,
                                                         fmi2GetReal=self._c_get),
                                     component=ctypes.c_void_p(1))
        self.instance = self
        self.messages: list[str] = []

    def _status(self, call: str) -> int:
        n = self.calls[call]
        self.calls[call] += 1
        return self.statuses.get((call, n), 0)

    def _set(self, c, vr, n, values) -> int:
        vals = tuple(values[j] for j in range(n))
        self.log.append((self.name, "set", tuple(vr[j] for j in range(n)), vals))
        self.inputs = vals
        return self._status("set")

    def _step(self, c, t, H, no_prior) -> int:
        self.log.append((self.name, "step", t, H, no_prior))
        st = self._status("step")
        if st <= 1:
            self.state = 0.5 * self.state + sum(getattr(self, "inputs", ())) + t
            self.time = t + H
        return st

    def _get(self, c, vr, n, out) -> int:
        self.log.append((self.name, "get", tuple(vr[j] for j in range(n))))
        for j in range(n):
            out[j] = self.state * (j + 1) + vr[j]
        return self._status("get")

    # the instance layer's part
    def value_references(self, names):
        return [list(self.variables).index(n) for n in names]

    def call_failed(self, exc: FMICallException, t: float) -> SimulationError:
        return SimulationError(f"{exc} in {self.name} at t = {t:.9g} s",
                               "discarded" if exc.status == 2 else "failed", t, self.log)

    # the component's part (FMUComponent's calls, through the same functions)
    def instantiate(self, t0, inputs, outputs):
        self.time = t0
        vr_in = self.value_references(inputs)
        vr_out = self.value_references(outputs)
        self._vin = (ctypes.c_uint * max(len(vr_in), 1))(*vr_in)
        self._vout = (ctypes.c_uint * max(len(vr_out), 1))(*vr_out)
        self._nin, self._nout = len(vr_in), len(vr_out)
        self._buf = (ctypes.c_double * max(self._nin, 1))()

    def _check(self, st: int, fn: str) -> None:
        if st > 1:
            exc = FMICallException(fn, st)
            raise self.call_failed(exc, self.time) from exc

    def set_inputs(self, values) -> None:
        if self._nin:
            for j, v in enumerate(values):
                self._buf[j] = v
            self._check(self._set(None, self._vin, self._nin, self._buf), "fmi2SetReal")

    def do_step(self, t, H) -> None:
        self._check(self._step(None, t, H, True), "fmi2DoStep")

    def get_outputs(self, out) -> None:
        if self._nout:
            buf = (ctypes.c_double * self._nout)()
            st = self._get(None, self._vout, self._nout, buf)
            out[:] = list(buf)
            self._check(st, "fmi2GetReal")

    def exit_init(self) -> None:
        pass

    def close(self) -> None:
        pass


def logging_system(log: list, statuses: dict | None = None):
    """a -> b -> c and c -> a (a loop, so that Gauss-Seidel and Jacobi differ); b has no
    outputs connected beyond one, c feeds a; d has neither inputs nor connected outputs."""
    a = LoggingFMU("a", log, 1, 2, (statuses or {}).get("a"))
    b = LoggingFMU("b", log, 2, 1, (statuses or {}).get("b"))
    c = LoggingFMU("c", log, 1, 1, (statuses or {}).get("c"))
    d = LoggingFMU("d", log, 0, 1)
    conns = [Connection("a.y0", "b.u0"), Connection("a.y1", "b.u1"), Connection("b.y0", "c.u0"),
             Connection("c.y0", "a.u0")]
    return [a, b, c, d], conns


@pytest.mark.parametrize("method", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("statuses", [
    None,
    {"b": {("step", 3): 1, ("get", 2): 1}},          # warnings: the loop goes on
    {"b": {("step", 3): 2}},                          # a discard in the fourth step
    {"c": {("set", 5): 3}},                           # an error setting an input
    {"a": {("get", 4): 4}},                           # a fatal reading an output
])
def test_the_same_calls_in_the_same_order_and_the_same_stop(method, statuses):
    """Both loops make the same FMI calls with the same arguments in the same order, go on
    after a warning, and stop right after the first call above it, raising the same error."""
    logs, results, errors = {}, {}, {}
    for loop in ("python", "compiled"):
        logs[loop] = log = []
        comps, conns = logging_system(log, statuses)
        with pytest.warns(UserWarning, match="d is coupled to nothing"):
            # H and t0 not binary fractions: a step start carried over (t + H each step) would
            # differ from t0 + k H in the last bits, which the calls' log shows
            m = Master(comps, conns, H=0.1, method=method, loop=loop,
                       record={"a": ["y0", "y1"], "b": ["y0"], "c": ["y0"]})
        assert m.loop == loop
        try:
            results[loop] = m.run(2.0, record_every=2, t0=0.3)
            errors[loop] = None
        except SimulationError as e:
            errors[loop] = (str(e), e.status, e.time)
        assert m.loop_used == loop
    assert logs["python"] == logs["compiled"]
    assert len(logs["python"]) > 9                    # the initialisation's calls and more
    assert errors["python"] == errors["compiled"]
    fails = statuses is not None and any(s > 1 for v in statuses.values() for s in v.values())
    assert (errors["python"] is not None) == fails
    if not fails:
        assert_bit_identical(results["python"], results["compiled"])


@pytest.mark.parametrize("fault", ["source outside Y", "H = 0", "too few rows", "no doStep", "k_to before k"])
def test_an_inconsistent_system_is_refused_before_any_call(fault):
    """cl_run checks the whole system first: an inconsistent one returns CL_BAD_ARGUMENTS with
    no FMI call made and nothing written."""
    log: list = []
    fmu = LoggingFMU("a", log, 1, 1)
    lib = load_library()
    Y = np.zeros(2)
    rows, times = np.full((3, 2), 7.0), np.full(3, 7.0)
    vr, src, buf = (ctypes.c_uint * 1)(0), (ctypes.c_size_t * 1)(5 if fault == "source outside Y" else 1), \
        (ctypes.c_double * 1)()
    comp = (cl._Component * 1)()
    c = comp[0]
    c.c = 1
    c.doStep = None if fault == "no doStep" else ctypes.cast(fmu._c_step, ctypes.c_void_p).value
    c.setReal = ctypes.cast(fmu._c_set, ctypes.c_void_p).value
    c.getReal = ctypes.cast(fmu._c_get, ctypes.c_void_p).value
    c.in_vr, c.in_src, c.in_buf, c.n_in = vr, src, buf, 1
    c.out_vr, c.n_out, c.out_at = vr, 1, 0
    dp = ctypes.POINTER(ctypes.c_double)
    system = cl._System(comp, 1, 0, 0.0, 0.0 if fault == "H = 0" else 0.1, Y.ctypes.data_as(dp), 2,
                        rows.ctypes.data_as(dp), times.ctypes.data_as(dp), 3, 1)
    progress = cl._Progress(4 if fault == "k_to before k" else 0, 1, 0, 0, 0)
    k_to = 10 if fault == "too few rows" else 2
    assert lib.cl_run(ctypes.byref(system), ctypes.byref(progress), k_to) == -1
    assert log == [] and np.all(rows == 7.0) and np.all(times == 7.0) and np.all(Y == 0.0)
    assert progress.status == -1 and progress.failed_comp == -1
    # the same system without the fault runs
    if fault in ("H = 0", "too few rows", "k_to before k"):
        system.H, progress.k = 0.1, 0
        assert lib.cl_run(ctypes.byref(system), ctypes.byref(progress), 2) == 0
        assert [e[1] for e in log] == ["set", "step", "get"] * 2 and progress.r == 3

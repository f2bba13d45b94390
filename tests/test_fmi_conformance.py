"""FMI 2.0 conformance and robustness of every FMU (RailVehicle, Bridge, Track, and
whatever the Makefile's FMUS lists), through the raw C API (ctypes, exact statuses), the C test
driver (tests/c/fmi_driver.c: NULL callbacks, threads, allocation counting) and the checkers
`fmpy validate` and `fmutool -check`.

Most behaviour is the shared wrapper's (fmu_src/common/fmi2_cs.c), so most tests are FMU-agnostic:
they find settable parameters and inputs in each model description. The expected calling-sequence
table below is transcribed from the FMI 2.0 standard (Co-Simulation state table), not from the C code.
"""
from __future__ import annotations

import ctypes as C
import math
import os
import random
import re
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import fmi2_ctypes as F
from railfmu.core.errors import FMUNotBuiltError
from railfmu.core.fmu import fmu_path

ROOT = Path(__file__).resolve().parents[1]
EXPECTED_FMUS = ["RailVehicle", "Bridge", "Track"]
MAKEFILE_FMUS = F.makefile_fmus(ROOT / "Makefile")
ALL_FMUS = list(dict.fromkeys(EXPECTED_FMUS + MAKEFILE_FMUS))
STATES = ["instantiated", "init", "stepComplete", "terminated", "error"]


def load(name: str) -> F.FMU:
    try:
        return F.FMU(fmu_path(name))
    except FMUNotBuiltError:
        if name in MAKEFILE_FMUS:
            pytest.fail(f"{name} is in the Makefile's FMUS but {name}.fmu is not built")
        pytest.skip(f"{name}.fmu is not built yet")


@pytest.fixture(scope="module", params=ALL_FMUS)
def fmu(request) -> F.FMU:
    return load(request.param)


@pytest.fixture(scope="module")
def vehicle() -> F.FMU:
    return load("RailVehicle")


def started(fmu: F.FMU, values: dict | None = None, **kw) -> F.Slave:
    s = fmu.instantiate(**kw)
    assert s is not None, "fmi2Instantiate returned NULL"
    st = s.init(values)
    assert st == F.OK, s.messages()
    return s


def run(s: F.Slave, t: float, n: int, H: float) -> tuple[float, np.ndarray]:
    """n steps of H from t; all Real values after each step (rows)."""
    rows = []
    for _ in range(n):
        st = s.do_step(t, H)
        assert st == F.OK, s.messages()[-3:]
        t += H
        rows.append(s.all_reals())
    return t, np.array(rows)


def bits(a) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def probe_var(fmu: F.FMU) -> F.Var | None:
    """A variable that may be set in every state that allows setting: an input or a tunable."""
    for v in fmu.settable(("input",), type_="Real") + fmu.settable(("parameter",), ("tunable",), "Real"):
        return v
    return None


# ======================================================================= calling sequence ====

# States in which the FMI 2.0 standard allows each function (Co-Simulation; stepFailed is
# exercised in the vehicle's discard test). stepInProgress never occurs (synchronous slave).
ALL = set(STATES)
ALLOWED = {
    "SetDebugLogging": ALL, "SetupExperiment": {"instantiated"},
    "EnterInitializationMode": {"instantiated"}, "ExitInitializationMode": {"init"},
    "Terminate": {"stepComplete"}, "Reset": ALL,
    "GetReal": ALL - {"instantiated"}, "GetInteger": ALL - {"instantiated"},
    "GetBoolean": ALL - {"instantiated"}, "GetString": ALL - {"instantiated"},
    "SetReal": {"instantiated", "init", "stepComplete"}, "SetInteger": {"instantiated", "init", "stepComplete"},
    "SetBoolean": {"instantiated", "init", "stepComplete"}, "SetString": {"instantiated", "init", "stepComplete"},
    "GetFMUstate": ALL, "SetFMUstate": ALL, "FreeFMUstate": ALL, "SerializedFMUstateSize": ALL,
    "SerializeFMUstate": ALL, "DeSerializeFMUstate": ALL,
    "GetDirectionalDerivative": ALL - {"instantiated"},
    "SetRealInputDerivatives": {"instantiated", "init", "stepComplete"},
    "GetRealOutputDerivatives": {"stepComplete", "terminated", "error"},
    "DoStep": {"stepComplete"}, "CancelStep": set(),
    "GetStatus": {"stepComplete", "terminated"}, "GetRealStatus": {"stepComplete", "terminated"},
    "GetIntegerStatus": {"stepComplete", "terminated"}, "GetBooleanStatus": {"stepComplete", "terminated"},
    "GetStringStatus": {"stepComplete", "terminated"},
}
# functions this FMU does not provide: fmi2Error even where the state allows the call
NOT_PROVIDED = {"GetDirectionalDerivative", "GetIntegerStatus"}


def reach(fmu: F.FMU, state: str) -> F.Slave:
    s = fmu.instantiate()
    assert s is not None
    if state in ("init", "stepComplete", "terminated"):
        assert s.setup() == F.OK and s.enter() == F.OK
    if state in ("stepComplete", "terminated"):
        assert s.exit() == F.OK, s.messages()
    if state == "terminated":
        assert s.terminate() == F.OK
    if state == "error":
        assert s.set_real([fmu.n_vars + 7], [0.0]) == F.ERROR
    assert s.fsm() == F.FSM[state], (state, s.fsm())
    return s


def call(fmu: F.FMU, s: F.Slave, fn: str, helper: F.Slave) -> int:
    """One call of fmi2<fn> with valid arguments (nvr = 0 for the value functions, so that only
    the calling sequence decides)."""
    L, c = fmu.lib, s.c
    if fn == "SetDebugLogging":
        return s.debug_logging(False)
    if fn == "SetupExperiment":
        return s.setup(0.0)
    if fn == "EnterInitializationMode":
        return s.enter()
    if fn == "ExitInitializationMode":
        return s.exit()
    if fn in ("Terminate", "Reset", "CancelStep"):
        return getattr(L, "fmi2" + fn)(c)
    if fn.startswith(("GetReal", "GetInteger", "GetBoolean", "GetString", "SetReal", "SetInteger",
                      "SetBoolean", "SetString")) and not fn.endswith("Status") and "Derivative" not in fn:
        return getattr(L, "fmi2" + fn)(c, None, 0, None)
    if fn == "GetDirectionalDerivative":
        return L.fmi2GetDirectionalDerivative(c, None, 0, None, 0, None, None)
    if fn in ("SetRealInputDerivatives", "GetRealOutputDerivatives"):
        return getattr(L, "fmi2" + fn)(c, None, 0, None, None)
    if fn == "DoStep":
        return s.do_step(0.0, fmu.step)
    if fn == "GetStatus":
        return s.status()[0]
    if fn == "GetRealStatus":
        return s.real_status()[0]
    if fn == "GetIntegerStatus":
        x = C.c_int()
        return L.fmi2GetIntegerStatus(c, F.DO_STEP_STATUS, C.byref(x))
    if fn == "GetBooleanStatus":
        x = C.c_int()
        return L.fmi2GetBooleanStatus(c, F.TERMINATED, C.byref(x))
    if fn == "GetStringStatus":
        x = C.c_char_p()
        return L.fmi2GetStringStatus(c, F.PENDING_STATUS, C.byref(x))
    if fn == "GetFMUstate":
        st, state = s.get_state()
        if state:
            assert helper.free_state(state) == F.OK
        return st
    # the remaining functions take a state made by a second, healthy instance
    st, state = helper.get_state()
    assert st == F.OK
    try:
        if fn == "SetFMUstate":
            return s.set_state(state)
        if fn == "FreeFMUstate":
            st = s.free_state(state)
            return st
        if fn == "SerializedFMUstateSize":
            n = C.c_size_t()
            return L.fmi2SerializedFMUstateSize(c, state, C.byref(n))
        if fn == "SerializeFMUstate":
            _, data = helper.serialize(state)
            buf = C.create_string_buffer(len(data))
            return L.fmi2SerializeFMUstate(c, state, buf, len(data))
        if fn == "DeSerializeFMUstate":
            _, data = helper.serialize(state)
            st, new = s.deserialize(data)
            if new:
                helper.free_state(new)
            return st
    finally:
        if state:
            helper.free_state(state)
    raise AssertionError(fn)


@pytest.mark.parametrize("state", STATES)
def test_every_function_checks_the_calling_sequence(fmu, state):
    """Each fmi2 function in each reachable state: allowed -> not refused for the sequence;
    not allowed -> fmi2Error, a message, and the instance in the error state."""
    helper = fmu.instantiate(name="helper")
    problems = []
    for fn in ALLOWED:
        s = reach(fmu, state)
        n_log = len(s.log)
        st = call(fmu, s, fn, helper)
        new = " | ".join(m for (_, _, m) in s.log[n_log:])
        refused_for_sequence = "not allowed in state" in new or "error state" in new
        if state in ALLOWED[fn]:
            ok = (st == F.ERROR and not refused_for_sequence) if fn in NOT_PROVIDED else st == F.OK
        else:
            ok = st == F.ERROR and refused_for_sequence and s.fsm() == F.FSM["error"] and f"fmi2{fn}" in new
        if not ok:
            problems.append(f"fmi2{fn} in {state}: status {st}, log {new!r}")
        s.free()
    helper.free()
    assert not problems, "\n".join(problems)


def test_a_value_reference_left_free_is_refused_by_get_and_set_naming_it(fmu):
    """Blocks of value references are reserved per feature, so a model description may leave some
    free: every get and set of one is an error naming the reference, and changes nothing."""
    used = {v.vr for v in fmu.vars}
    free = [vr for vr in range(fmu.n_vars) if vr not in used]
    if not free:
        pytest.skip(f"{fmu.identifier} uses every value reference below {fmu.n_vars}")
    s = started(fmu)
    before = s.all_reals()
    assert s.get_real([free[0]])[0] == F.ERROR
    assert f"value reference {free[0]}" in s.messages()[-1] and "unknown" in s.messages()[-1]
    s2 = started(fmu)
    assert s2.set_real([free[-1]], [1.0]) == F.ERROR
    assert f"value reference {free[-1]}" in s2.messages()[-1] and "unknown" in s2.messages()[-1]
    assert np.array_equal(np.asarray(s2.all_reals()).view(np.uint64), np.asarray(before).view(np.uint64))


def test_error_state_refuses_work_until_reset(fmu):
    s = started(fmu)
    assert s.set_real([fmu.n_vars], [1.0]) == F.ERROR
    assert any(f"value reference {fmu.n_vars}" in m and "unknown" in m for m in s.messages())
    assert s.do_step(0.0, fmu.step) == F.ERROR
    assert "error state" in s.messages()[-1]
    assert s.get_real(fmu.reals()[:3])[0] == F.OK          # inspection stays possible
    assert s.terminate() == F.ERROR
    assert s.reset() == F.OK and s.fsm() == F.FSM["instantiated"]
    assert s.init() == F.OK
    run(s, 0.0, 3, fmu.step)
    s.free()


def test_null_instance_and_foreign_pointer_are_errors(fmu):
    L = fmu.lib
    zeros = C.create_string_buffer(4096)   # not an instance: the magic number does not match
    for c in (None, C.cast(zeros, C.c_void_p)):
        assert L.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == F.ERROR
        assert L.fmi2EnterInitializationMode(c) == F.ERROR
        assert L.fmi2DoStep(c, 0.0, 0.1, 0) == F.ERROR
        assert L.fmi2GetReal(c, None, 0, None) == F.ERROR
        assert L.fmi2SetReal(c, None, 0, None) == F.ERROR
        assert L.fmi2SetDebugLogging(c, 1, 0, None) == F.ERROR
        assert L.fmi2Reset(c) == F.ERROR
        assert L.fmi2GetFMUstate(c, None) == F.ERROR
        L.fmi2FreeInstance(c)                    # must not crash
    assert bytes(zeros.raw) == bytes(4096)       # and nothing was written


def test_null_arrays_unknown_references_and_types(fmu):
    s = started(fmu)
    L = s.lib
    assert L.fmi2GetReal(s.c, None, 0, None) == F.OK             # nvr = 0: NULL arrays are fine
    assert L.fmi2SetReal(s.c, None, 0, None) == F.OK
    assert L.fmi2GetReal(s.c, (C.c_uint * 1)(0), 1, None) == F.ERROR
    assert "NULL array" in s.messages()[-1]
    for bad_vr in (fmu.n_vars, 2**32 - 1, *fmu.unused[:1], *fmu.unused[-1:]):   # past the end, or left free
        for op in ("get Real", "set Real", "get Integer", "set Boolean"):
            s.reset(); s.init()
            st = {"get Real": lambda: s.get_real([bad_vr])[0], "set Real": lambda: s.set_real([bad_vr], [0.0]),
                  "get Integer": lambda: s.get_integer([bad_vr])[0],
                  "set Boolean": lambda: s.set_boolean([bad_vr], [0])}[op]()
            msg = s.messages()[-1]
            assert st == F.ERROR and "unknown value reference" in msg and str(bad_vr) in msg, (op, msg)
    real = next(v for v in fmu.vars if v.type == "Real")
    s.reset(); s.init()
    assert s.get_integer([real.vr])[0] == F.ERROR
    assert real.name in s.messages()[-1] and "Real" in s.messages()[-1]
    # outputs and the independent variable are not settable
    for v in [v for v in fmu.vars if v.causality in ("output", "independent", "calculatedParameter")][:3]:
        s.reset(); s.init()
        assert s.set_real([v.vr], [0.0]) == F.ERROR and v.name in s.messages()[-1]
    s.free()


def test_fixed_parameter_after_initialization_is_refused_and_unchanged(fmu):
    fixed = fmu.settable(("parameter",), ("fixed",), "Real")
    if not fixed:
        pytest.skip("no fixed Real parameter")
    v = fixed[0]
    s = fmu.instantiate()
    s.setup(); s.enter()
    assert s.set_real([v.vr], [v.start]) == F.OK                 # allowed in initialization mode
    assert s.exit() == F.OK
    assert s.set_real([v.vr], [v.start * 1.01 + 1e-3]) == F.ERROR
    assert v.name in s.messages()[-1] and "fixed" in s.messages()[-1]
    assert s.get_real([v.vr])[1][0] == v.start                    # the refused call changed nothing
    s.free()


def test_do_step_time_mismatch_and_bad_step_sizes(fmu):
    s = started(fmu)
    H = fmu.step
    t, _ = run(s, 0.0, 2, H)
    for bad_t in (t + H, t - H, 0.0, float("nan")):
        s.reset(); s.init(); run(s, 0.0, 2, H)
        assert s.do_step(bad_t, H) == F.ERROR
        assert "currentCommunicationPoint" in s.messages()[-1] and "instance's time" in s.messages()[-1]
    for bad_H in (0.0, -H, float("nan"), float("inf"), -0.0):
        s.reset(); s.init()
        assert s.do_step(0.0, bad_H) == F.ERROR
        assert "communicationStepSize" in s.messages()[-1]
    s.free()


def test_do_step_past_the_stop_time_is_refused(fmu):
    s = fmu.instantiate()
    assert s.setup(0.0, stop=2.5 * fmu.step) == F.OK and s.enter() == F.OK and s.exit() == F.OK
    assert s.do_step(0.0, fmu.step) == F.OK and s.do_step(fmu.step, fmu.step) == F.OK
    assert s.do_step(2 * fmu.step, fmu.step) == F.ERROR and "stop time" in s.messages()[-1]
    s.free()
    s = fmu.instantiate()
    assert s.setup(1.0, stop=0.5) == F.ERROR and "stopTime" in s.messages()[-1]
    s.free()


def test_instantiate_refusals_and_missing_environment(fmu):
    log: list = []
    bad = F.Slave.create(fmu, "x", "{00000000-0000-0000-0000-000000000000}", "logger", False,
                         F.CO_SIMULATION, None, sink=log)
    assert bad is None and "GUID" in log[-1][2]
    assert F.Slave.create(fmu, "x", fmu.guid, "logger", False, F.MODEL_EXCHANGE, None, sink=log) is None
    assert "Co-Simulation" in log[-1][2]
    assert F.Slave.create(fmu, None, fmu.guid, "logger", False, F.CO_SIMULATION, None, sink=log) is None
    assert "instance name" in log[-1][2]
    assert F.Slave.create(fmu, "x", None, "none", False, F.CO_SIMULATION, None) is None
    # no callbacks at all, or all NULL, and no resource location: a complete run still works
    results = []
    for cb in ("none", "empty", "logger"):
        s = fmu.instantiate(callbacks=cb, resource_location=None)
        assert s is not None and s.init() == F.OK
        results.append(run(s, 0.0, 5, fmu.step)[1])
        assert s.set_real([fmu.n_vars], [0.0]) == F.ERROR      # errors with no logger: no crash
        s.free()
    assert (bits(results[0]) == bits(results[1])).all() and (bits(results[0]) == bits(results[2])).all()


def test_corrupted_instance_is_fatal(fmu):
    s = fmu.instantiate()
    # check the layout assumption first: the field follows the state machine
    seen = [s.fsm()]
    s.setup(); s.enter(); seen.append(s.fsm()); s.exit(); seen.append(s.fsm())
    assert seen == [F.FSM["instantiated"], F.FSM["init"], F.FSM["stepComplete"]]
    F.InstancePrefix.from_address(s.c).fsm = 0x1234
    assert s.do_step(0.0, fmu.step) == F.FATAL
    assert any(st == F.FATAL and "corrupted" in m for (st, _, m) in s.log)
    assert s.get_real([0])[0] == F.FATAL and s.reset() == F.FATAL
    s.free()                                       # freeing stays possible (no leak)


# =================================================================== parameter validation ====

PHYSICAL_QUANTITIES = {"Mass", "MomentOfInertia", "TranslationalSpringConstant", "TranslationalDampingConstant",
                       "RotationalSpringConstant", "RotationalDampingConstant", "ShearModulus", "Stiffness",
                       "Damping", "Density", "YoungsModulus", "Time", "Length"}


def test_model_description_states_ranges(fmu):
    """Masses, inertias, stiffnesses, damping, moduli and step sizes declare min >= 0; the
    iteration controls declare their bounds."""
    missing = []
    for v in fmu.settable(("parameter",), type_="Real"):
        if v.declared_type in PHYSICAL_QUANTITIES - {"Time", "Length"} and not (v.min is not None and v.min >= 0):
            missing.append(v.name)
    for name, lo in (("h", 0.0), ("epsilon", 0.0), ("lambda", 0.0), ("maxIterations", 1.0)):
        v = fmu.by_name.get(name)
        if v is not None and not (v.min is not None and v.min >= lo):
            missing.append(name)
    assert not missing, f"parameters without a declared min: {missing}"
    cats = {c.name for c in fmu.md.logCategories}
    assert {"logStatusError", "logStatusWarning", "logEvents", "logAll"} <= cats


def test_model_description_is_self_consistent(fmu):
    """What the checkers leave out: each value reference once (the wrapper indexes by them; blocks
    of references may be left unused), and every start value inside its [min, max]."""
    vrs = [v.vr for v in fmu.vars]
    assert len(set(vrs)) == len(vrs) and min(vrs) == 0
    outside = [(v.name, v.start, v.min, v.max) for v in fmu.vars if v.start is not None
               and ((v.min is not None and v.start < v.min) or (v.max is not None and v.start > v.max))]
    assert not outside


def test_indexed_value_reference_macros_expand_to_the_model_description(fmu, tmp_path):
    """C loops over indexed families (q[i], qdd[i], wheelset[j].P_h2, load[k].x ...) through the
    macros VR_<family>(i) and N_<family> of the header generated from the model description.
    Compiled from the FMU's own sources/model_vars.h and expanded for every index, each macro must
    give every member's value reference in the XML, and N the family's size; every family the
    C sources use must have one (a non-arithmetic family gets none, and then cannot be used)."""
    from test_stepper_regression import build_flags
    fam: dict[str, dict[int, int]] = {}
    for v in fmu.vars:
        m = re.fullmatch(r"([^\[]+)\[(\d+)\](.*)", v.name)
        if m:
            cname = re.sub(r"[^0-9A-Za-z_]", "_", m.group(1) + m.group(3)).rstrip("_")
            fam.setdefault(cname, {})[int(m.group(2))] = v.vr
    with zipfile.ZipFile(fmu.path) as z:
        z.extractall(tmp_path / "fmu")
    src = tmp_path / "fmu" / "sources"
    used = set()
    for f in src.glob("*.c"):
        used |= set(re.findall(r"\bVR_(\w+)\(", f.read_text()))
    assert used <= set(fam), f"macros the sources use without a family in the XML: {used - set(fam)}"
    lines = ["#include <stdio.h>", '#include "model_vars.h"', "int main(void)", "{"]
    for name, members in fam.items():
        lines += [f"#ifdef VR_{name}", f'    printf("N {name} %d\\n", (int)N_{name});',
                  f"    for (int i = 1; i <= {max(members)}; i++) printf(\"{name} %d %d\\n\", i, (int)VR_{name}(i));",
                  "#endif"]
    lines += ["    (void)FMU_VARS;", "    return 0;", "}"]
    (tmp_path / "expand.c").write_text("\n".join(lines) + "\n")
    cc, _ = build_flags(fmu.path)
    exe = tmp_path / "expand"
    subprocess.run([*cc, "-std=c99", f"-I{src}", "-o", str(exe), str(tmp_path / "expand.c")], check=True,
                   capture_output=True)
    got: dict[str, dict[int, int]] = {}
    sizes: dict[str, int] = {}
    for line in subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.splitlines():
        parts = line.split()
        if parts[0] == "N":
            sizes[parts[1]] = int(parts[2])
        else:
            got.setdefault(parts[0], {})[int(parts[1])] = int(parts[2])
    assert used <= set(got), f"families used by the sources without a macro: {used - set(got)}"
    for name in got:
        assert got[name] == fam[name], name
        assert sizes[name] == len(fam[name]), name


def _bad_values(v: F.Var) -> list[float]:
    """Values outside the declared range (and non-finite ones for Reals)."""
    out: list[float] = []
    if v.type == "Integer":
        if v.min is not None and v.min > -2**31:
            out += [int(v.min) - 1, -2**31]
        if v.max is not None and v.max < 2**31 - 1:
            out += [int(v.max) + 1, 2**31 - 1]
        return out
    if v.min is not None:
        out.append(v.min - max(1.0, abs(v.min)) * 0.5)
    if v.max is not None:
        out.append(v.max + max(1.0, abs(v.max)) * 0.5)
    return out + [float("nan"), float("inf"), float("-inf")]


def test_out_of_range_values_are_refused_naming_variable_and_value(fmu):
    s = fmu.instantiate()
    problems = []
    for v in fmu.settable():
        for x in _bad_values(v):
            for phase in ("instantiated", "init"):
                s.reset()
                if phase == "init":
                    s.setup(); s.enter()
                st = s.set(v.name, x)
                msg = s.messages()[-1] if s.log else ""
                shown = "nan" if math.isnan(x) else ("inf" if math.isinf(x) else f"{x:g}")
                if st != F.ERROR or v.name not in msg or shown not in msg:
                    problems.append(f"{v.name} = {x} in {phase}: status {st}, {msg!r}")
                if phase == "init":                       # values readable in the error state
                    got = s.get_real([v.vr])[1][0] if v.type == "Real" else s.get_integer([v.vr])[1][0]
                    if got != v.start:
                        problems.append(f"{v.name}: refused value changed it to {got}")
    s.free()
    assert not problems, "\n".join(problems[:20])


def _extreme_values(v: F.Var) -> list[float]:
    """Values inside the declared range that a model may still refuse: the range's ends, and for
    Reals 1e-300 and 1e300 where the range holds them."""
    lo = v.min if v.min is not None else -math.inf
    hi = v.max if v.max is not None else math.inf
    out = [x for x in (v.min, v.max) if x is not None]
    if v.type == "Real":
        out += [x for x in (1e-300, 1e300, -1e300) if lo <= x <= hi]
    return list(dict.fromkeys(out))


def test_every_refusal_logs_why(fmu):
    """Every in-range parameter value that a model refuses, at fmi2ExitInitializationMode or in
    the first steps after it (a span L = 0, a zero mass, a non-finite spectrum amplitude, ...),
    comes with a line at the refusal's status in that call's log that names a model variable and
    its value: a user never sees a refusal without a reason. Where the parameter itself is out of
    the model's physical range the line names it (L = 0); where a combination fails later (a
    1e300 mass makes the effective stiffness indefinite, the force iteration does not converge)
    it names the numerics that failed (h, epsilon). The values tried: each parameter's range
    ends, and 1e-300 and 1e300 where allowed, one parameter at a time."""
    problems, refused = [], 0
    s = fmu.instantiate()
    for v in fmu.settable(("parameter",)):
        if v.type not in ("Real", "Integer"):
            continue
        for x in _extreme_values(v):
            s.reset()
            n0 = len(s.log)
            st = s.init({v.name: x})
            if st == F.OK:
                t = 0.0
                for _ in range(3):
                    n0 = len(s.log)
                    st = s.do_step(t, fmu.step)
                    t += fmu.step
                    if st != F.OK:
                        break
            if st == F.OK:
                continue
            refused += 1
            new = [(status, m) for status, _, m in s.log[n0:]]
            named = [m for status, m in new if status == st
                     and any(n in fmu.by_name for n in re.findall(r"([A-Za-z_][\w\[\].]*) = [-+\d.einaf]", m))]
            if not named:
                problems.append(f"{v.name} = {x}: status {st}, logged {[m for _, m in new]!r}")
    s.free()
    assert refused > 0                   # the check ran on refusals (each FMU refuses some of these)
    assert not problems, "\n".join(problems[:20])


def zero_refused_at_init(fmu: F.FMU) -> dict[str, str]:
    """Every Real parameter whose declared min is 0, set to exactly 0: name -> error message
    for those refused at fmi2ExitInitializationMode."""
    refused = {}
    s = fmu.instantiate()
    for v in fmu.settable(("parameter",), type_="Real"):
        if v.min != 0.0:
            continue
        s.reset()
        st = s.init({v.name: 0.0})
        if st != F.OK:
            assert st == F.ERROR, (v.name, st)
            refused[v.name] = " | ".join(s.messages()[-2:])
    s.free()
    return refused


def test_physical_ranges_checked_at_exit_initialization(fmu):
    refused = zero_refused_at_init(fmu)
    for name, msg in refused.items():
        assert f"{name} = 0" in msg, (name, msg)          # names the variable and the value
    must = [v.name for v in fmu.settable(("parameter",), type_="Real")
            if v.declared_type in ("Mass", "MomentOfInertia") and v.min == 0.0]
    must += [n for n in ("h", "epsilon", "lambda") if n in fmu.by_name and fmu.by_name[n].min == 0.0]
    assert set(must) <= set(refused), f"accepted although they must be > 0: {set(must) - set(refused)}"
    # stiffness and damping may be zero (>= 0): a run starts
    may = [v.name for v in fmu.settable(("parameter",), type_="Real")
           if v.declared_type and ("Spring" in v.declared_type or "Damping" in v.declared_type)]
    assert not set(may) & set(refused), set(may) & set(refused)
    s = fmu.instantiate()
    for name in may:
        s.reset()
        assert s.init({name: 0.0}) == F.OK, (name, s.messages()[-2:])
        run(s, 0.0, 2, fmu.step)
    s.free()


def test_tunable_change_is_validated_and_undone_when_refused(fmu):
    tun = fmu.settable(("parameter",), ("tunable",))
    if not tun:
        pytest.skip("no tunable parameter")
    refused_zero = zero_refused_at_init(fmu)
    s = started(fmu)
    t, _ = run(s, 0.0, 2, fmu.step)
    checked = 0
    for v in tun:
        bad = _bad_values(v) + ([0.0] if v.name in refused_zero else [])
        for x in bad:
            s.reset(); s.init(); run(s, 0.0, 2, fmu.step)
            before = s.all_reals()
            assert s.set(v.name, x) == F.ERROR, (v.name, x)
            assert v.name in s.messages()[-1] or v.name in " ".join(s.messages()[-2:]), s.messages()[-2:]
            assert bits(s.all_reals()).tolist() == bits(before).tolist()   # nothing changed
            checked += 1
    assert checked > 0
    # a valid change is taken and the run goes on
    v = next(v for v in tun if v.type == "Real")
    s.reset(); s.init(); run(s, 0.0, 2, fmu.step)
    new = v.start * 1.1 if v.start else 0.5 * (v.max or 1.0)
    if v.max is not None:
        new = min(new, v.max)
    assert s.set(v.name, new) == F.OK and s.get(v.name) == new
    run(s, 2 * fmu.step, 2, fmu.step)
    s.free()


# ====================================================================== numerical failure ====

def test_discard_on_non_convergence_at_flange_impact_keeps_last_good_state(vehicle):
    """260 km/h with maxIterations = 4: the force iteration first fails to converge when a
    flange strikes (around t = 10.8 s). fmi2DoStep returns fmi2Discard, logs time and cause,
    and keeps the last good state, which a fresh step from the saved state reproduces bit for bit."""
    H, d = 0.01, vehicle.by_name["d"].start
    s = started(vehicle, {"v": 260 / 3.6, "maxIterations": 4})
    ys = [vehicle.by_name[f"wheelset[{j}].y"].vr for j in (1, 2, 3, 4)]
    saved = C.c_void_p()
    t, st = 0.0, F.OK
    while t < 20.0:
        assert s.get_state(saved)[0] == F.OK              # reuses the same state object
        st = s.do_step(t, H)
        if st != F.OK:
            break
        t += H
    assert st == F.DISCARD, "no discard within 20 s"
    stt, last = s.real_status(F.LAST_SUCCESSFUL_TIME)
    assert stt == F.OK and t <= last < t + H and 5.0 < t < 20.0
    assert s.status(F.DO_STEP_STATUS) == (F.OK, F.DISCARD)
    msg = [m for (st_, _, m) in s.log if st_ == F.DISCARD][-1]
    assert "did not converge" in msg and "maxIterations = 4" in msg and "t = " in msg
    assert msg.startswith("fmi2DoStep: ")                 # the model's message names the FMI 2.0 call
    assert abs(s.get("time") - last) < 1e-12
    y = s.get_real(ys)[1]
    assert max(abs(x) for x in y) > 0.9 * d, y            # at the flange
    failed = s.all_reals()
    # what the stepFailed state allows, and what it does not
    assert s.do_step(last, H) == F.ERROR and "not allowed in state 'step failed'" in s.messages()[-1]
    s.free()
    # the master's retries from the saved state, in a fresh instance: the same step fails the
    # same way (deterministic); a step to the last good time lands on the kept state bit for
    # bit; with more iterations allowed the step goes through
    r = vehicle.instantiate()
    assert r.set_state(saved) == F.OK and r.fsm() == F.FSM["stepComplete"]
    assert r.do_step(t, H) == F.DISCARD and r.real_status() == (F.OK, last)
    assert bits(r.all_reals()).tolist() == bits(failed).tolist()
    assert r.set_state(saved) == F.OK
    if last > t:
        assert r.do_step(t, last - t) == F.OK
        assert bits(r.all_reals()).tolist() == bits(failed).tolist()
    assert r.set_state(saved) == F.OK and r.set("maxIterations", 100) == F.OK
    assert r.do_step(t, H) == F.OK
    assert r.free_state(saved) == F.OK and not saved
    r.free()


def test_discard_with_a_huge_internal_step_and_retry_with_a_smaller_one(vehicle):
    """h = 0.01 s at 260 km/h: the first step does not converge; the state stays at t = 0 and a
    retry from the saved state with a smaller communication step (hence smaller internal steps)
    succeeds."""
    s = started(vehicle, {"v": 260 / 3.6, "h": 0.01})
    before = s.all_reals()
    st, saved = s.get_state()
    assert s.do_step(0.0, 0.01) == F.DISCARD
    assert s.real_status() == (F.OK, 0.0)
    assert bits(s.all_reals()).tolist() == bits(before).tolist()
    assert any("did not converge" in m and "t = 0.01" in m for m in s.messages())
    assert s.set_state(saved) == F.OK
    t, _ = run(s, 0.0, 10, 0.001)
    assert s.real_status() == (F.OK, pytest.approx(0.01))
    s.free_state(saved)
    s.free()


def test_discard_when_the_state_becomes_non_finite(vehicle):
    """A flange stiffness at the limit of double precision: the contact forces overflow, the
    step returns fmi2Discard with the cause 'non-finite', and the outputs stay finite."""
    s = started(vehicle, {"G": 1e306, "q_start[1]": 0.0149, "qd_start[1]": 0.5, "maxIterations": 1000000})
    t, st = 0.0, F.OK
    while t < 0.5 and st == F.OK:
        st = s.do_step(t, 0.001)
        t += 0.001
    assert st == F.DISCARD, s.messages()[-2:]
    msg = [m for (st_, _, m) in s.log if st_ == F.DISCARD][-1]
    assert "non-finite" in msg, msg
    stt, last = s.real_status()
    assert stt == F.OK and t - 0.001 <= last < t and f"last successful time {last:.9g}" in msg
    assert all(math.isfinite(x) for x in s.all_reals())
    s.free()


# A way to make each FMU's next step non-finite: (start values, inputs before the step, H). The
# vehicle: a flange stiffness at the limit of double precision (the contact force overflows);
# the bridge: a deck so light that a load's modal force overflows; the track: a wheelset so far
# along that its position at t + H overflows.
NON_FINITE_STEP = {
    "RailVehicle": ({"G": 1e306, "q_start[1]": 0.0149, "qd_start[1]": 0.5, "maxIterations": 1000000}, {}, 1e-4),
    "Bridge": ({"m": 1e-290}, {"load[1].x": 12.5, "load[1].Fz": 1e30}, 1e-3),
    "Track": ({}, {"wheelset[1].x": 1e308}, 1e307),
}


def test_non_finite_step_is_a_discard_that_keeps_the_state(fmu):
    """Every model follows fmu_model.h: a step whose state or outputs would not be finite returns
    fmi2Discard, logs why, and leaves the state (every byte but the mode) at the last good point,
    whose time fmi2GetRealStatus(fmi2LastSuccessfulTime) gives."""
    if fmu.identifier not in NON_FINITE_STEP:
        pytest.skip(f"no recipe for a non-finite step of {fmu.identifier}")
    values, inputs, H = NON_FINITE_STEP[fmu.identifier]
    s = started(fmu, values)
    t, st = 0.0, F.OK
    while st == F.OK and t < 100 * H:
        for name, x in inputs.items():
            assert s.set(name, x) == F.OK
        outputs = s.all_reals()                           # refreshed: the state the step starts from
        _, before = s.serialize(s.get_state()[1])
        st = s.do_step(t, H)
        t += H if st == F.OK else 0.0
    assert st == F.DISCARD, s.messages()[-2:]
    msg = [m for (st_, _, m) in s.log if st_ == F.DISCARD][-1]
    assert "non-finite" in msg or "not finite" in msg, msg
    assert s.real_status() == (F.OK, t) and s.status() == (F.OK, F.DISCARD)
    assert s.fsm() == F.FSM["stepFailed"]
    _, after = s.serialize(s.get_state()[1])
    skip = F.SER_HEADER + 8                              # the mode (and its padding) differ
    assert after[skip:-8] == before[skip:-8]
    assert bits(s.all_reals()).tolist() == bits(outputs).tolist()
    assert all(math.isfinite(x) for x in outputs)
    s.free()


# ================================================================================= state ====

def test_state_restore_gives_bit_identical_continuation(fmu):
    H = fmu.step
    s = started(fmu)
    t1, _ = run(s, 0.0, 20, H)
    st, state = s.get_state()
    assert st == F.OK
    _, first = run(s, t1, 30, H)
    assert s.set_state(state) == F.OK
    assert s.real_status()[1] == pytest.approx(t1)
    _, second = run(s, t1, 30, H)
    assert (bits(first) == bits(second)).all()
    # through bytes and a fresh instance
    st, data = s.serialize(state)
    assert st == F.OK and len(data) > F.SER_HEADER + 8
    assert s.serialize(state)[1] == data                       # deterministic
    fresh = fmu.instantiate(name="fresh")
    st, restored = fresh.deserialize(data)
    assert st == F.OK, fresh.messages()
    assert fresh.serialize(restored)[1] == data                # bytes -> state -> the same bytes
    assert fresh.set_state(restored) == F.OK and fresh.fsm() == F.FSM["stepComplete"]
    _, third = run(fresh, t1, 30, H)
    assert (bits(first) == bits(third)).all()
    for obj, owner in ((state, s), (restored, fresh)):
        assert owner.free_state(obj) == F.OK and not obj
    null = C.c_void_p()
    assert s.free_state(null) == F.OK                         # freeing NULL is a no-op
    s.free(); fresh.free()


def test_state_brings_back_the_mode(fmu):
    s = started(fmu)
    run(s, 0.0, 2, fmu.step)
    _, state = s.get_state()
    assert s.terminate() == F.OK and s.do_step(2 * fmu.step, fmu.step) == F.ERROR
    assert s.set_state(state) == F.OK                          # also from the error state
    assert s.do_step(2 * fmu.step, fmu.step) == F.OK
    s.free_state(state)
    s.reset()
    _, early = s.get_state()                                   # saved in 'instantiated'
    s.init(); run(s, 0.0, 1, fmu.step)
    assert s.set_state(early) == F.OK and s.fsm() == F.FSM["instantiated"]
    assert s.init() == F.OK
    s.free_state(early)
    s.free()


def _serialized(fmu: F.FMU) -> tuple[bytes, F.Slave]:
    s = started(fmu)
    run(s, 0.0, 3, fmu.step)
    _, state = s.get_state()
    st, data = s.serialize(state)
    assert st == F.OK
    s.free_state(state)
    return data, s


def test_truncated_or_altered_state_bytes_are_refused(fmu):
    data, s = _serialized(fmu)
    victim = fmu.instantiate(name="victim")
    rng = random.Random(5)
    n = len(data)
    cases = {f"truncated to {k}": data[:k] for k in (0, 1, F.SER_HEADER, n // 2, n - 1)}
    cases["one byte longer"] = data + b"\0"
    positions = sorted({0, 4, 8, 16, F.SER_HEADER, F.SER_HEADER + 8, n // 2, n - 9, n - 1}
                       | {rng.randrange(n) for _ in range(60)})
    for p in positions:
        b = bytearray(data)
        b[p] ^= 1 << rng.randrange(8)
        cases[f"bit flipped at {p}"] = bytes(b)
    problems = []
    for what, blob in cases.items():
        victim.reset()
        st, state = victim.deserialize(blob)
        if st != F.ERROR or state:
            problems.append(f"{what}: status {st}")
        elif victim.fsm() != F.FSM["error"] or "fmi2DeSerializeFMUstate" not in victim.messages()[-1]:
            problems.append(f"{what}: {victim.messages()[-1:]}")
    victim.reset()
    st, state = victim.deserialize(data)                        # the intact bytes still work
    assert st == F.OK
    victim.free_state(state)
    victim.free(); s.free()
    assert not problems, "\n".join(problems)


def test_forged_checksum_does_not_get_inconsistent_contents_in(fmu):
    """Edits with a recomputed checksum: the contents are still validated."""
    data, s = _serialized(fmu)
    val0 = F.SER_HEADER + C.sizeof(F.StatePrefix)              # val[0] in the payload
    param = next(v for v in fmu.settable(("parameter",), type_="Real") if v.min is not None)
    out = next(v for v in fmu.vars if v.causality == "output" and v.type == "Real")
    edits = {
        "state machine = fatal": (F.SER_HEADER, struct.pack("<I", F.FSM["fatal"])),
        "state machine = two bits": (F.SER_HEADER, struct.pack("<I", 6)),
        "time = NaN": (F.SER_HEADER + 8, struct.pack("<d", float("nan"))),
        f"{param.name} below its min": (val0 + 8 * param.vr, struct.pack("<d", param.min - 1.0)),
        f"{out.name} = NaN": (val0 + 8 * out.vr, struct.pack("<d", float("nan"))),
        "layout id": (8, struct.pack("<Q", 12345)),
        "format version": (4, struct.pack("<I", 99)),
    }
    victim = fmu.instantiate(name="victim")
    for what, (off, raw) in edits.items():
        b = bytearray(data)
        b[off:off + len(raw)] = raw
        victim.reset()
        st, state = victim.deserialize(bytes(F.with_checksum(b)))
        assert st == F.ERROR and not state, what
        assert "checksum" not in victim.messages()[-1], (what, victim.messages()[-1])
    victim.free(); s.free()


def test_states_of_other_fmus_are_refused():
    built = []
    for name in ALL_FMUS:
        try:
            built.append(F.FMU(fmu_path(name)))
        except FMUNotBuiltError:
            pass
    if len(built) < 2:
        pytest.skip("needs two built FMUs")
    a, b = built[:2]
    data, s = _serialized(a)
    other = b.instantiate()
    st, state = other.deserialize(data)
    assert st == F.ERROR and not state
    other.free(); s.free()


# =============================================================================== logging ====

def test_logging_on_at_instantiation_logs_nothing_in_an_ordinary_run(fmu):
    """loggingOn = fmi2True at fmi2Instantiate (libcosim always passes it) enables errors,
    warnings and events, not the per-call trace: a run without events logs nothing at all."""
    s = fmu.instantiate(logging_on=True)
    assert s.init() == F.OK
    run(s, 0.0, 200, fmu.step)
    s.get_state()
    assert s.log == [], s.log[:5]
    n = len(s.log)
    assert s.set_real([fmu.n_vars], [0.0]) == F.ERROR         # errors still reach the logger
    assert [c for (_, c, _) in s.log[n:]] == ["logStatusError"]
    s.free()


def test_debug_logging_categories_are_honoured(fmu):
    s = fmu.instantiate(logging_on=True)
    s.setup(); s.enter(); s.exit()
    assert not s.messages("logAll")                            # no call trace until asked for
    assert s.debug_logging(True, ["logAll"]) == F.OK
    s.do_step(0.0, fmu.step)
    assert any("fmi2DoStep" in m for m in s.messages("logAll"))
    assert s.debug_logging(True, ["logEvents"]) == F.OK        # exactly these categories
    n = len(s.log)
    s.do_step(fmu.step, fmu.step)
    assert not [m for (_, c, m) in s.log[n:] if c == "logAll"]
    assert s.debug_logging(True) == F.OK                       # no categories: all on
    n = len(s.log)
    s.do_step(2 * fmu.step, fmu.step)
    assert [m for (_, c, m) in s.log[n:] if c == "logAll"]
    assert s.debug_logging(False, ["logAll"]) == F.OK          # switch one off, the others stay
    n = len(s.log)
    s.do_step(3 * fmu.step, fmu.step)
    assert not [m for (_, c, m) in s.log[n:] if c == "logAll"]
    assert s.debug_logging(False) == F.OK
    n = len(s.log)
    assert s.set_real([fmu.n_vars], [0.0]) == F.ERROR          # errors are always reported
    assert [c for (_, c, _) in s.log[n:]] == ["logStatusError"]
    s.reset()
    assert s.debug_logging(True, ["noSuchCategory"]) == F.ERROR and "noSuchCategory" in s.messages()[-1]
    s.free()


def test_flange_contact_onset_is_a_log_event(vehicle):
    """Events are logged when logEvents is switched on, or by loggingOn at instantiation alone
    (then without the call trace), and not when it is switched off."""
    d = vehicle.by_name["d"].start
    H = 0.01
    ys = [vehicle.by_name[f"wheelset[{j}].y"].vr for j in (1, 2, 3, 4)]
    logs = {}
    for on in (True, False, "instantiate"):
        s = vehicle.instantiate(logging_on=on == "instantiate")
        if on != "instantiate":
            s.debug_logging(on, ["logEvents"])
        assert s.init({"v": 260 / 3.6}) == F.OK
        t, first = 0.0, None
        while t < 14.0:
            assert s.do_step(t, H) == F.OK
            t += H
            if first is None and max(abs(x) for x in s.get_real(ys)[1]) > d:
                first = t
        logs[on] = [m for (_, c, m) in s.log if c == "logEvents"]
        assert not s.messages("logAll")
        s.free()
    begins = [m for m in logs[True] if "flange contact" in m and "begins" in m]
    assert begins and not logs[False] and logs["instantiate"] == logs[True]
    t_event = float(begins[0].split("t = ")[1].split(" s")[0])
    # the first event lies in the first communication step that ends in contact, or before it
    # (contact may begin and end between two samples)
    assert first is not None and 1.0 < t_event <= first + 1e-9


# ========================================================================= C test driver ====

def driver_path() -> Path:
    d = Path(os.environ.get("RAILFMU_FMU_DIR", ROOT / "build"))
    return d / "tests" / "fmi_driver"


def plan_file(fmu: F.FMU, tmp_path: Path) -> Path:
    sys.path.insert(0, str(ROOT / "tests" / "c"))
    import fmu_plan
    p = tmp_path / f"{fmu.identifier}.plan"
    p.write_text(fmu_plan.plan_text(fmu.path))
    return p


def drive(fmu: F.FMU, tmp_path: Path, *args: str, timeout: float = 120) -> str:
    exe = driver_path()
    if not exe.exists():
        pytest.fail(f"{exe} is not built: run `make driver` (make test builds it)")
    env = dict(os.environ)
    if env.get("RAILFMU_SANITIZE"):            # the driver is C: leaks are its business
        env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "").replace("detect_leaks=0", "detect_leaks=1")
    out = subprocess.run([str(exe), args[0], str(fmu.so), str(plan_file(fmu, tmp_path)), *args[1:]],
                         capture_output=True, text=True, timeout=timeout, env=env)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return out.stdout


def test_driver_callbacks_memory_functions_and_null_arguments(fmu, tmp_path):
    out = drive(fmu, tmp_path, "callbacks")
    assert "callbacks: ok" in out


def test_driver_threads_bit_identical_to_sequential(fmu, tmp_path):
    out = drive(fmu, tmp_path, "threads", "4", "200")
    assert "threads: 4 instances bit-identical" in out


def test_driver_state_round_trips(fmu, tmp_path):
    out = drive(fmu, tmp_path, "state")
    assert "state: ok" in out


def test_driver_no_allocation_in_do_step(fmu, tmp_path):
    if os.environ.get("RAILFMU_SANITIZE"):
        pytest.skip("allocation counting interposes malloc, which the sanitizer build owns")
    out = drive(fmu, tmp_path, "noalloc", "200")
    assert "noalloc: 0 allocations in 200 steps" in out


# ============================================================================== checkers ====

def _checkers(path: Path) -> tuple[bool, str, bool, str]:
    v = subprocess.run([sys.executable, "-m", "fmpy", "validate", str(path)], capture_output=True, text=True)
    c = subprocess.run(["fmutool", "-input", str(path), "-check"], capture_output=True, text=True)
    vt, ct = v.stdout + v.stderr, c.stdout + c.stderr
    v_ok = v.returncode == 0 and "No problems found" in vt
    c_ok = c.returncode == 0 and "compliant with FMI-2.0" in ct and "No semantic error" in ct
    return v_ok, vt, c_ok, ct


def test_fmpy_validate_and_fmutool_check(fmu, tmp_path):
    v_ok, vt, c_ok, ct = _checkers(fmu.path)
    assert v_ok, vt
    assert c_ok, ct
    # the checkers can fail: a copy whose model description gives a parameter an illegal
    # variability is refused by both (neither notices a duplicated value reference or a start
    # value outside [min, max]: test_model_description_is_self_consistent covers those)
    xml = zipfile.ZipFile(fmu.path).read("modelDescription.xml").decode()
    broken, n = re.subn(r'causality="parameter" variability="(fixed|tunable)"',
                        'causality="parameter" variability="continuous"', xml, count=1)
    assert n == 1
    bad = tmp_path / f"{fmu.identifier}.fmu"
    with zipfile.ZipFile(fmu.path) as zin, zipfile.ZipFile(bad, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            zout.writestr(item, broken.encode() if item.filename == "modelDescription.xml" else data)
    v_ok, vt, c_ok, ct = _checkers(bad)
    assert not v_ok, vt
    assert not c_ok, ct

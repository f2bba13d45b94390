"""The adaptive Newmark step (parameter `tolerance` > 0, docs/model.md "Adaptive step").

Verified against the fixed-step method on a fine step (h = 5 us, whose own error is far below
what is asserted): the controlled result converges to it as the tolerance falls, at about the
rate the estimate predicts (local error ~ h^3, global ~ h^2, so the error falls as tolerance^(2/3)).
Runs use the 200 km/h motion, which decays without flange contact, so no assertion depends on the
details of a chaotic trajectory. The controller's state is part of the FMU state (restore and
serialization reproduce a run bit for bit), the result does not depend on the communication step
as long as it is a multiple of h, hMin bounds the step, and bad values are refused by name.
"""
from __future__ import annotations

import math
import struct

import numpy as np
import pytest

import fmi2_ctypes as F
from railfmu.core.fmu import fmu_path

V200 = 200.0 / 3.6
Q = [f"q[{i}]" for i in range(1, 24)]


@pytest.fixture(scope="module")
def vehicle():
    return F.FMU(fmu_path("RailVehicle"))


def start(fmu: F.FMU, **params) -> F.Slave:
    s = fmu.instantiate()
    assert s.init({"v": V200} | params) == F.OK, s.messages()[-3:]
    return s


def run(fmu: F.FMU, duration: float, H: float, outputs=Q, **params) -> np.ndarray:
    """q (or `outputs`) at every communication point after t = 0, one row per point."""
    s = start(fmu, **params)
    vrs = [fmu.by_name[o].vr for o in outputs]
    rows = []
    n = int(round(duration / H))
    for k in range(n):
        assert s.do_step(k * H, H) == F.OK, s.messages()[-3:]
        rows.append(s.get_real(vrs)[1])
    s.free()
    return np.array(rows)


@pytest.fixture(scope="module")
def fine(vehicle):
    """The fixed step on h = 5 us over 2 s at 200 km/h, sampled every 10 ms."""
    return run(vehicle, 2.0, 0.01, h=5e-6)


def test_default_is_the_papers_fixed_step(vehicle):
    s = start(vehicle)
    assert s.get("tolerance") == 0.0
    assert s.do_step(0.0, 0.01) == F.OK
    assert s.get("steps") == 100.0 and s.get("stepSize") == pytest.approx(1e-4, rel=1e-12)
    assert s.get("rejectedSteps") == 0.0


def test_converges_to_the_fine_fixed_step_as_the_tolerance_falls(vehicle, fine):
    tols = [1e-9, 1e-10, 1e-11, 1e-12]
    errs, steps = [], []
    for tol in tols:
        r = run(vehicle, 2.0, 0.01, outputs=Q + ["steps"], h=2e-3, hMin=1e-6, tolerance=tol)
        errs.append(float(np.abs(r[:, :23] - fine).max()))
        steps.append(r[-1, 23])
    assert all(b < a for a, b in zip(errs, errs[1:])), errs
    assert all(b > a for a, b in zip(steps, steps[1:])), steps    # finer tolerance, more steps
    slope = np.polyfit(np.log10(tols), np.log10(errs), 1)[0]
    assert 0.45 < slope < 0.9, (slope, errs)                        # tolerance^(2/3) in theory
    assert errs[-1] < 2e-8, errs                                   # the fine step's own error is ~1e-10


def test_error_estimate_sets_the_step(vehicle):
    """In the smooth 200 km/h motion the largest step 2 ms meets a loose tolerance everywhere (no
    rejection), and a tight one needs smaller steps."""
    loose = run(vehicle, 1.0, 0.01, outputs=["steps", "rejectedSteps", "stepSize"], h=2e-3, tolerance=1e-6)
    assert loose[-1, 0] == 500.0 and loose[-1, 1] == 0.0 and loose[-1, 2] == 2e-3
    tight = run(vehicle, 1.0, 0.01, outputs=["steps", "stepSize"], h=2e-3, tolerance=1e-12)
    assert tight[-1, 0] > 5000.0
    assert tight[:, 1].max() < 2e-3


def test_hmin_bounds_the_step(vehicle):
    """A tolerance no step can meet: every step is the finest level, h / 2^k >= hMin."""
    r = run(vehicle, 0.5, 0.01, outputs=["steps", "stepSize"], h=1e-3, hMin=3e-4, tolerance=1e-20)
    assert np.all(r[:, 1] == 5e-4)            # 1e-3 / 2: 1e-3 / 4 would be below hMin
    assert r[-1, 0] == 1000.0


@pytest.mark.parametrize("H", [0.004, 0.002, 0.05])
def test_result_independent_of_communication_step_multiple_of_h(vehicle, H):
    """Bit for bit at the communication points the runs share (multiples of 20 ms or 50 ms)."""
    ref = run(vehicle, 0.4, 0.01, h=2e-3, tolerance=1e-11)
    r = run(vehicle, 0.4, H, h=2e-3, tolerance=1e-11)
    at_ref = {round((k + 1) * 10): row for k, row in enumerate(ref)}          # keys: ms
    at_r = {round((k + 1) * H * 1e3): row for k, row in enumerate(r)}
    common = sorted(set(at_ref) & set(at_r))
    assert len(common) >= 4
    for t in common:
        assert np.array_equal(at_ref[t], at_r[t]), t


def test_communication_step_not_on_the_grid_stays_accurate(vehicle, fine):
    """H = 1.37 ms is no multiple of any step: each communication step ends with a step of its own
    (documented dependence on H), the result stays as close to the fine step as the 10 ms run."""
    r10 = run(vehicle, 1.0, 0.01, h=2e-3, tolerance=1e-11)
    s = start(vehicle, h=2e-3, tolerance=1e-11)
    vrs = [vehicle.by_name[o].vr for o in Q]
    t, got = 0.0, []
    for k in range(1, 101):
        while t < 0.01 * k - 1e-12:
            H = min(1.37e-3, 0.01 * k - t)
            assert s.do_step(t, H) == F.OK, s.messages()[-3:]
            t += H
        got.append(s.get_real(vrs)[1])
    e10 = np.abs(r10 - fine[:100]).max()
    e = np.abs(np.array(got) - fine[:100]).max()
    assert e < 3 * e10 + 1e-9, (e, e10)


def test_bit_identical_after_state_restore_and_serialization(vehicle):
    s = start(vehicle, h=2e-3, tolerance=1e-11, hMin=1e-5)
    names = Q + ["steps", "rejectedSteps", "stepSize"]
    vrs = [vehicle.by_name[o].vr for o in names]
    for k in range(30):
        assert s.do_step(k * 0.01, 0.01) == F.OK
    st, saved = s.get_state()
    assert st == F.OK
    _, data = s.serialize(saved)

    def go(slave, t0):
        rows = []
        for k in range(20):
            assert slave.do_step(t0 + k * 0.0037, 0.0037) == F.OK   # off the grid: moves its origin
            rows.append(slave.get_real(vrs)[1])
        return np.array(rows)
    first = go(s, 0.3)
    assert s.set_state(saved) == F.OK
    again = go(s, 0.3)
    assert np.array_equal(first, again)
    other = start(vehicle)
    st, new = other.deserialize(data)
    assert st == F.OK and other.set_state(new) == F.OK
    assert np.array_equal(go(other, 0.3), first)


@pytest.mark.parametrize("name, value", [("tolerance", -1e-9), ("tolerance", math.nan), ("hMin", -1.0)])
def test_bad_value_refused_by_name(vehicle, name, value):
    s = vehicle.instantiate()
    assert s.setup() == F.OK and s.enter() == F.OK
    before = s.get(name)
    assert s.set(name, value) == F.ERROR
    assert any(name in m for m in s.messages()), s.messages()
    assert s.get(name) == before                                   # a refused call changes nothing


def test_hmin_above_h_refused(vehicle):
    s = vehicle.instantiate()
    assert s.init({"h": 1e-3, "hMin": 2e-3, "tolerance": 1e-9}) == F.ERROR
    assert any("hMin = 0.002" in m and "h = 0.001" in m for m in s.messages()), s.messages()


def test_tolerance_is_fixed_after_initialization(vehicle):
    s = start(vehicle, h=1e-3, tolerance=1e-9)
    assert s.set("tolerance", 1e-6) == F.ERROR
    assert s.get("tolerance") == 1e-9


@pytest.mark.parametrize("field, offset, fmt, value", [
    ("level", 20, "<i", 99), ("loaded", 24, "<i", 10), ("tick", 32, "<q", -1),
    ("pool[0].h", 64, "<d", 3e-3), ("pool[0].L.row[n]", 64 + 40 + 23 * 4, "<i", 10**6)])
def test_forged_controller_state_refused(vehicle, field, offset, fmt, value):
    """A deserialized state whose controller or factor pool is out of range (with a valid checksum)
    is refused, so that no index the step follows can leave its array (nm_adapt layout: tol, hmax,
    kmax, level, loaded, tick, h_last, accepted, rejected, pool[])."""
    s = start(vehicle, h=2e-3, tolerance=1e-11)
    assert s.do_step(0.0, 0.01) == F.OK
    _, state = s.get_state()
    st, data = s.serialize(state)
    s.free_state(state)
    at = data.find(struct.pack("<dd", 1e-11, 2e-3))
    assert at > 0 and data.find(struct.pack("<dd", 1e-11, 2e-3), at + 1) < 0   # the controller's, once
    forged = bytearray(data)
    n = struct.calcsize(fmt)
    forged[at + offset:at + offset + n] = struct.pack(fmt, value)
    v = vehicle.instantiate(name="victim")
    st, new = v.deserialize(bytes(F.with_checksum(forged)))
    assert st == F.ERROR and not new, field
    st, new = v.deserialize(data)                                            # the genuine one still loads
    assert st == F.OK
    v.free_state(new)

"""The Bridge FMU alone, against independent references: the closed-form series for a
moving constant force on a simply supported beam, the beam's natural frequencies, exact modal
damping, superposition; and its interface and handling of bad input."""
from __future__ import annotations

import math
import subprocess
import sys
import warnings

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from scipy.optimize import curve_fit

from railfmu.analyses.bridge import (STEPS_PER_AXLE_PASSAGE, STEPS_PER_MODE_PERIOD, CoarseStepWarning, acceleration_cutoff,
                                     bridge_summary, coarse_step_reasons, deck_frequencies)
from railfmu.analyses.metrics import dominant_frequency
from railfmu.cosim import cosimulate
from fmu_stepper import SteppedFMU
from railfmu.core.fmu import REPO, fmu_path
import fmi2_ctypes as F

L, EI, M = 25.0, 3.1e10, 15000.0     # the defaults of the FMU (checked below)


@pytest.fixture(scope="module")
def bridge_fmu():
    return fmu_path("Bridge")


def Beam(path, **params) -> SteppedFMU:
    """The Bridge FMU driven step by step (no master in between)."""
    return SteppedFMU(path, "beam", **params)


def closed_form_midspan(t, P, v, L, EI, m, n_terms=400):
    """Undamped simply supported beam under a constant force P moving at v from x = 0:
    w(L/2, t) = w0 sum_n [sin(n w t) - (alpha/n) sin(w_n t)] sin(n pi/2) / (n^2 (n^2 - alpha^2))."""
    w0 = 2 * P * L ** 3 / (math.pi ** 4 * EI)
    om = math.pi * v / L
    f1 = math.pi / (2 * L ** 2) * math.sqrt(EI / m)
    alpha = v / (2 * f1 * L)
    w = np.zeros_like(t)
    for n in range(1, n_terms + 1):
        omn = n ** 2 * math.pi ** 2 * math.sqrt(EI / m) / L ** 2
        w += (np.sin(n * om * t) - alpha / n * np.sin(omn * t)) * math.sin(n * math.pi / 2) / (n ** 2 * (n ** 2 - alpha ** 2))
    return w0 * w



def test_interface_names_units_and_defaults(bridge_fmu):
    md = read_model_description(str(bridge_fmu))
    assert md.coSimulation.modelIdentifier == "Bridge"
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert [c.name for c in md.logCategories] == ["logStatusError", "logStatusWarning", "logEvents", "logAll"]
    byname = {v.name: v for v in md.modelVariables}
    for k in (1, 64):
        for s in ("x", "Fz", "Fy"):
            assert byname[f"load[{k}].{s}"].causality == "input"
        for s in ("z", "vz", "y", "vy"):
            assert byname[f"load[{k}].{s}"].causality == "output"
    assert "load[65].x" not in byname
    for s in ("z", "az", "y", "ay"):
        assert byname[f"midspan.{s}"].causality == "output"
    for v in md.modelVariables:
        assert v.description, v.name
        if v.type == "Real" and v.causality != "independent":
            assert v.declaredType is not None and v.declaredType.unit, v.name
    sv = {n: float(byname[n].start) for n in ("L", "EI_z", "m", "zeta")}
    assert (sv["L"], sv["EI_z"], sv["m"]) == (L, EI, M)
    f1 = math.pi / (2 * L ** 2) * math.sqrt(EI / M)
    assert 3.5 < f1 < 3.7       # near the lower EN 1991-2 band at 25 m, as documented
    import zipfile
    names = zipfile.ZipFile(bridge_fmu).namelist()
    assert "binaries/linux64/Bridge.so" in names
    for f in ("fmi2_cs.c", "model.c", "bridge_beam.c"):
        assert f"sources/{f}" in names


def test_committed_model_descriptions_are_the_generators_output(tmp_path):
    for model in ("bridge", "track"):
        subprocess.run([sys.executable, str(REPO / "fmu_src/tools/gen_partner_md.py"), model, str(tmp_path)], check=True)
        assert (tmp_path / "modelDescription.xml").read_text() == \
            (REPO / f"fmu_src/{model}/modelDescription.xml").read_text(), f"regenerate fmu_src/{model}/modelDescription.xml"


@pytest.mark.parametrize("alpha", [0.05, 0.1, 0.2, 0.3, 0.5])
def test_moving_force_matches_closed_form(bridge_fmu, alpha):
    """One constant force crossing the undamped beam: the midspan deflection equals the
    closed-form series within 1 % of the static midspan deflection P L^3 / (48 EI)."""
    P, H = 1.0e5, 1e-3
    f1 = math.pi / (2 * L ** 2) * math.sqrt(EI / M)
    v = alpha * 2 * f1 * L
    beam = Beam(bridge_fmu, zeta=0.0, nModes=20, v=v)
    n = int(round(L / v / H))
    z = np.array([beam.step(H, {"load[1].x": v * k * H, "load[1].Fz": P}, ["midspan.z"])[0] for k in range(n)])
    beam.close()
    t = H * np.arange(1, n + 1)
    ref = closed_form_midspan(t, P, v, L, EI, M)
    err = np.max(np.abs(z - ref)) / (P * L ** 3 / (48 * EI))
    assert err < 0.01, f"alpha = {alpha}: error {err:.2e} of the static deflection"
    assert np.max(ref) > 1.0 * P * L ** 3 / (48 * EI)   # the reference itself shows dynamic amplification


def test_crawling_load_follows_the_static_deflection_under_it(bridge_fmu):
    """A force crawling over the beam (0.5 m/s, alpha = 0.003) deflects it quasi-statically: under
    the load, at a from x = 0, the rail lies at the static deflection of a point load,
    P a^2 (L - a)^2 / (3 EI L), and moves, following the load, at d/dt w(a(t), t) =
    v d/da [P a^2 (L - a)^2 / (3 EI L)]. That total rate is w_t + v w_x, the two terms equal by
    Maxwell's reciprocity (so a sign error in either leaves about nothing). Checked over
    5 m <= a <= 20 m in both planes (vertical Fz with EI_z, lateral Fy with EI_y), every 10 ms
    (the modal integration is exact, so the step does not matter), with every one of the 50
    modes, whose shapes sin(n pi x / L) are counted from x = 0 (odd and even modes both matter
    off midspan). Tolerance: zeta = 0.05 lets the transient of the load's entry die out
    (e^(-zeta w1 t) < 4e-3 by a = 5 m) and lags the response by 2 zeta / w1, a relative error
    ~4 zeta v / (w1 L) ~ 2e-4; inertia adds ~alpha^2; the rate's modal series, whose terms fall
    as 1/n^3, is truncated at ~1/(2 n^2) = 2e-4 (measured 1.4e-4 and 3.0e-4 of the largest value
    in the vertical plane): 2e-3 of the largest deflection and rate allowed."""
    v, H, P, Py, EIy = 0.5, 0.01, 1.0e5, 3.0e4, 1.2e11
    beam = Beam(bridge_fmu, v=v, zeta=0.05, nModes=50, EI_y=EIy)
    n = int(round(L / v / H))
    out = np.array([beam.step(H, {"load[1].x": v * k * H, "load[1].Fz": P, "load[1].Fy": Py},
                              ["load[1].z", "load[1].vz", "load[1].y", "load[1].vy"]) for k in range(n)])
    beam.close()
    a = v * H * np.arange(1, n + 1)                  # the load's position at the end of each step
    m = (a >= 5.0) & (a <= 20.0)
    for col, force, EIc in ((0, P, EI), (2, Py, EIy)):
        static = force * a ** 2 * (L - a) ** 2 / (3 * EIc * L)
        rate = v * force * 2 * a * (L - a) * (L - 2 * a) / (3 * EIc * L)
        assert np.max(np.abs(out[m, col] - static[m])) < 2e-3 * np.max(static)
        assert np.max(np.abs(out[m, col + 1] - rate[m])) < 2e-3 * np.max(np.abs(rate[m]))


def test_lateral_bending_uses_EI_y(bridge_fmu):
    """The lateral direction is the same beam with EI_y and the lateral forces."""
    P, H, EIy, alpha = 5.0e4, 1e-3, 3.0e11, 0.2
    v = alpha * 2 * (math.pi / (2 * L ** 2) * math.sqrt(EIy / M)) * L
    beam = Beam(bridge_fmu, zeta=0.0, nModes=20, v=v, EI_y=EIy)
    n = int(round(L / v / H))
    out = np.array([beam.step(H, {"load[1].x": v * k * H, "load[1].Fy": P}, ["midspan.y", "midspan.z"])
                    for k in range(n)])
    beam.close()
    ref = closed_form_midspan(H * np.arange(1, n + 1), P, v, L, EIy, M)
    assert np.max(np.abs(out[:, 0] - ref)) < 0.01 * P * L ** 3 / (48 * EIy)
    assert np.all(out[:, 1] == 0.0)     # no vertical response to a lateral force


def _free_vibration(path, zeta, T=20.0, H=2e-3):
    """Modal coordinates q1..q3 after a 50 ms push at x = 0.3 L, from the rail deflection under
    three force-free 'probe' loads at L/4, L/2, 3L/4 (3 modes, 3 probes: an exact inversion)."""
    xs = np.array([0.25, 0.5, 0.75]) * L
    beam = Beam(path, zeta=zeta, nModes=3, v=0.0)
    inputs = {f"load[{k + 2}].x": x for k, x in enumerate(xs)}
    n_push, n = int(0.05 / H), int(T / H)
    w = []
    for k in range(n):
        inputs.update({"load[1].x": 0.3 * L, "load[1].Fz": 1e5 if k < n_push else 0.0})
        w.append(beam.step(H, inputs, [f"load[{j}].z" for j in (2, 3, 4)]))
    beam.close()
    S = np.sin(np.outer(xs, np.arange(1, 4)) * np.pi / L)      # w(x_k) = sum_n q_n sin(n pi x_k / L)
    q = np.linalg.solve(S, np.array(w).T).T
    t = H * np.arange(1, n + 1)
    m = t > 0.05 + H / 2
    return t[m], q[m]


def test_free_vibration_frequencies_and_no_numerical_damping(bridge_fmu):
    """Undamped free vibration: mode n oscillates at (n^2 pi / (2 L^2)) sqrt(EI/m) Hz with constant
    amplitude (the modal integration is exact: no period error, no numerical damping)."""
    t, q = _free_vibration(bridge_fmu, zeta=0.0)
    for n in (1, 2, 3):
        f_ref = n ** 2 * math.pi / (2 * L ** 2) * math.sqrt(EI / M)
        y = q[:, n - 1]
        f0 = dominant_frequency(t, y)                      # independent first estimate (FFT peak)
        assert abs(f0 / f_ref - 1) < 5e-3
        p, _ = curve_fit(lambda tt, a, b, f: a * np.sin(2 * np.pi * f * tt) + b * np.cos(2 * np.pi * f * tt),
                         t, y, p0=[np.std(y), np.std(y), f0])
        assert abs(p[2] / f_ref - 1) < 1e-7, f"mode {n}: {p[2]} Hz vs {f_ref} Hz"
        resid = y - (p[0] * np.sin(2 * np.pi * p[2] * t) + p[1] * np.cos(2 * np.pi * p[2] * t))
        assert np.max(np.abs(resid)) < 1e-7 * math.hypot(p[0], p[1])   # constant amplitude over 20 s


def test_modal_damping_is_exact(bridge_fmu):
    """With damping ratio zeta, mode 1 decays as exp(-zeta w1 t) at the damped frequency."""
    zeta = 0.02
    t, q = _free_vibration(bridge_fmu, zeta=zeta, T=6.0)
    w1 = math.pi ** 2 / L ** 2 * math.sqrt(EI / M)
    y = q[:, 0]
    p, _ = curve_fit(lambda tt, a, b, s, w: np.exp(-s * tt) * (a * np.sin(w * tt) + b * np.cos(w * tt)),
                     t, y, p0=[np.std(y), np.std(y), 0.9 * zeta * w1, 2 * np.pi * dominant_frequency(t, y)])
    assert abs(p[2] / (zeta * w1) - 1) < 1e-6
    assert abs(p[3] / (w1 * math.sqrt(1 - zeta ** 2)) - 1) < 1e-7


def test_superposition_and_loads_off_the_span(bridge_fmu):
    """The beam is linear: two loads give the sum of their separate responses; a load outside
    [0, L] does nothing at all."""
    H, v, n = 1e-3, 40.0, 700
    outs = ["midspan.z", "midspan.az", "load[1].z", "load[2].vz", "midspan.y"]

    def run(loads):
        beam = Beam(bridge_fmu, v=v)
        rows = []
        for k in range(n):
            inp = {}
            for i, (x0, Fz, Fy) in loads.items():
                inp.update({f"load[{i}].x": x0 + v * k * H, f"load[{i}].Fz": Fz, f"load[{i}].Fy": Fy})
            rows.append(beam.step(H, inp, outs))
        beam.close()
        return np.array(rows)

    a = run({1: (0.0, 1.3e5, 2e4), 2: (-0.0, 0.0, 0.0)})
    b = run({1: (-1e9, 0.0, 0.0), 2: (-5.0, 1.1e5, -1e4)})
    both = run({1: (0.0, 1.3e5, 2e4), 2: (-5.0, 1.1e5, -1e4)})
    # outputs under each load depend on where that load is: compare the midspan and deflection sums
    for c in (0, 1, 4):
        assert np.allclose(both[:, c], a[:, c] + b[:, c], rtol=0, atol=1e-12 * np.max(np.abs(both[:, c])))
    off = run({1: (0.0, 1.3e5, 2e4), 2: (-0.0, 0.0, 0.0), 3: (-30.0, 5e5, 5e5), 4: (L + 0.5, 5e5, 5e5)})
    assert np.array_equal(off, a)


def test_fmu_state_restore_repeats_the_run(bridge_fmu):
    beam = Beam(bridge_fmu, v=60.0)
    H = 1e-3
    step = lambda k: beam.step(H, {"load[1].x": 60.0 * k * H, "load[1].Fz": 1e5}, ["midspan.z", "midspan.az"])
    for k in range(200):
        step(k)
    state = beam.s.getFMUstate()
    ser = beam.s.serializeFMUstate(state)
    t_saved = beam.t
    first = [step(200 + k) for k in range(100)]
    beam.s.setFMUstate(beam.s.deSerializeFMUstate(ser))
    beam.t = t_saved
    again = [step(200 + k) for k in range(100)]
    beam.close()
    assert np.array_equal(first, again)


@pytest.mark.parametrize("n_before", [0, 5])
def test_a_discarded_step_leaves_every_byte_of_the_state(bridge_fmu, n_before):
    """The beams step in place and a step whose modal state is not finite is undone: as the first
    step (new transition coefficients: the whole beams restored) and after steps of the same H
    (only the modal state restored), the discarded step leaves the serialized state as it was."""
    s = F.FMU(bridge_fmu).instantiate()
    assert s.init({"m": 1e-290}) == F.OK                  # a huge forcing per newton
    t, H = 0.0, 1e-3
    for _ in range(n_before):
        assert s.set("load[1].x", 12.5) == F.OK and s.set("load[1].Fz", 1.0) == F.OK
        assert s.do_step(t, H) == F.OK
        t += H
    assert s.set("load[1].x", 12.5) == F.OK and s.set("load[1].Fz", 1e30) == F.OK
    outputs = s.all_reals()
    _, before = s.serialize(s.get_state()[1])
    assert s.do_step(t, H) == F.DISCARD
    _, after = s.serialize(s.get_state()[1])
    skip = F.SER_HEADER + 8                               # the mode (and its padding) differ
    assert after[skip:-8] == before[skip:-8]
    assert np.array_equal(s.all_reals(), outputs)
    s.free()


@pytest.mark.parametrize("name, value, message", [
    ("L", 0.0, "L = 0 must be > 0"),
    ("EI_z", 0.0, "EI_z = 0 must be > 0"),
    ("m", 0.0, "m = 0 must be > 0"),
    ("nModes", 51, "nModes = 51"),
    ("zeta", 1.5, "zeta = 1.5"),
])
def test_bad_parameters_are_refused_with_a_message(bridge_fmu, name, value, message):
    log = []

    def logger(env, inst, status, cat, msg):
        log.append(msg.decode() if isinstance(msg, bytes) else msg)
    with pytest.raises(Exception):
        simulate_fmu(str(bridge_fmu), stop_time=0.01, output_interval=1e-3, start_values={name: value},
                     logger=logger, validate=False)
    assert any(message in m for m in log), log


@pytest.mark.parametrize("factor", [0.95, 1.05])
def test_coarse_step_thresholds(factor):
    """The communication step against the highest deck frequency counted (STEPS_PER_MODE_PERIOD
    steps per period) and the shortest axle spacing (STEPS_PER_AXLE_PASSAGE steps to pass a point),
    each just inside and just outside its bound."""
    f, v, offsets = 32.5, 250 / 3.6, [10.0, 7.5, -7.5, -10.0]
    H_mode = factor / (STEPS_PER_MODE_PERIOD * f)
    assert bool(coarse_step_reasons(H_mode, [3.6, 14.5, f], None, 0.0, offsets)) == (factor > 1)
    assert bool(coarse_step_reasons(H_mode, [3.6, 14.5, 100.0], f, 0.0, offsets)) == (factor > 1)   # f_cut counts
    H_axle = factor * 2.5 / v / STEPS_PER_AXLE_PASSAGE
    assert bool(coarse_step_reasons(H_axle, [1.0], None, v, offsets)) == (factor > 1)


def test_a_crossing_at_a_coarse_step_warns_and_reports_no_y_over_q():
    """At H = 5 ms (6 steps per period of the 32.5 Hz third mode, 7 per axle passage at 250 km/h)
    the crossing's summary warns, and Y/Q, which that record cannot resolve, is nan rather than a
    number; at 1 ms it does neither."""
    for H, coarse in ((5e-3, True), (1e-3, False)):
        r = cosimulate(1, 250.0, bridge=True, H=H)
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter("always")
            sm = bridge_summary(r, acceleration_cutoff(deck_frequencies(r.info["bridge"])), 70.0, 0.36)
        got = [x for x in w if issubclass(x.category, CoarseStepWarning)]
        assert bool(got) == coarse, [str(x.message) for x in got]
        assert np.isnan(sm["max_YQ"]) == coarse and np.isnan(sm["max_YQ_2m_mean"]) == coarse
        assert sm["max_deflection_m"] > 0

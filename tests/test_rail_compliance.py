"""The lateral rail compliance in series with the flange contact (docs/model.md, "Lateral rail
compliance") against closed forms, the dissipation and energy of the element, and the direction
of its effect on a hunting run; and the safety warnings the vehicle FMU logs.

A massless rail carries a spring k_r and a damper c_r in parallel, in series with the flange
spring k0 of eq. (7). Held penetrations are made by a wheelset so heavy (1e15 kg, friction off)
that the flange force does not move it within the test: the element then sees a constant
penetration, for which the closed forms are elementary.
"""
from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

import fmi2_ctypes as F
from railfmu import simulate
from railfmu.analyses.assessment import (curve_safety, flange_force_bound, nadal_limit, static_wheel_load,
                                         wheel_safety, y_over_q, yq_maxima)
from railfmu.cli import main
from railfmu.core.errors import FMUNotBuiltError
from railfmu.core.fmu import fmu_path, start_values

WHEELS = [(j, i) for j in range(1, 5) for i in (1, 2)]


@pytest.fixture(scope="module")
def fmu() -> F.FMU:
    try:
        return F.FMU(fmu_path("RailVehicle"))
    except FMUNotBuiltError:
        pytest.skip("RailVehicle.fmu is not built")


def k0_of(fmu: F.FMU) -> float:
    """Eqs. (7)-(8) from the model description's start values (independent of the C code)."""
    s = {n: float(fmu.by_name[n].start) for n in ("r", "a_0", "h_0", "eta", "G")}
    c0 = math.sqrt((2 * s["r"] + s["a_0"]) * s["a_0"])
    return s["eta"] * s["G"] * c0 * s["h_0"] / s["a_0"]


def held(fmu: F.FMU, delta: float, side: int, params: dict[str, float]) -> F.Slave:
    """Wheelset 1 started `delta` m into flange contact on side 1 (+y) or 2 (-y), too heavy to
    move, without friction."""
    d = float(fmu.by_name["d"].start)
    s = fmu.instantiate()
    values = {"M_w": 1e15, "J_wz": 1e15, "mu": 0.0, "q_start[1]": (d + delta) * (1 if side == 1 else -1)} | params
    assert s.init(values) == F.OK, s.messages()
    return s


@pytest.mark.parametrize("k_r", [1e7, 5e7, 1e8])
@pytest.mark.parametrize("side", [1, 2])
def test_without_damping_the_flange_force_is_the_series_spring(fmu, k_r, side):
    """c_r = 0: P_h = k0 k_r / (k0 + k_r) delta for a held penetration delta, the rail deflection
    P_h / k_r, at the start and after steps."""
    k0, d, delta = k0_of(fmu), float(fmu.by_name["d"].start), 1e-3
    s = held(fmu, delta, side, {"k_r": k_r})
    for step in range(3):
        u = s.get("q[1]")
        pen = (u - d) if side == 1 else (-u - d)
        P = s.get(f"wheelset[1].P_h{side}")
        assert P == pytest.approx(k0 * k_r / (k0 + k_r) * pen, rel=1e-12)
        assert s.get(f"wheelset[1].rail.uy_{side}") == pytest.approx(P / k_r, rel=1e-12)
        assert s.get(f"wheelset[1].P_h{3 - side}") == 0.0 and s.get(f"wheelset[1].rail.uy_{3 - side}") == 0.0
        assert s.do_step(step * 1e-3, 1e-3) == F.OK
    s.free()


def test_a_stiff_rail_tends_to_the_paper_and_zero_means_rigid(fmu):
    """k_r -> infinity gives k0 delta (eq. 9); k_r = 0 is the rigid rail itself, bit for bit."""
    k0, delta = k0_of(fmu), 1e-3
    rigid = held(fmu, delta, 1, {})
    stiff = held(fmu, delta, 1, {"k_r": 1e16})
    zero = held(fmu, delta, 1, {"k_r": 0.0, "c_r": 1e5})
    P = rigid.get("wheelset[1].P_h1")
    assert P == pytest.approx(k0 * delta, rel=1e-12)
    assert stiff.get("wheelset[1].P_h1") == pytest.approx(P, rel=1e-5)
    assert stiff.get("wheelset[1].P_h1") < P
    assert zero.get("wheelset[1].P_h1") == P and zero.get("wheelset[1].rail.uy_1") == 0.0


def test_with_damping_a_held_penetration_relaxes_as_the_kelvin_element(fmu):
    """c_r > 0, penetration delta held from t = 0 with the rail at rest: the damper takes the
    first load, then P_h(t) = k_s delta + (k0 - k_s) delta exp(-t / tau) and
    w(t) = k0 delta / (k0 + k_r) (1 - exp(-t / tau)), k_s = k0 k_r / (k0 + k_r),
    tau = c_r / (k0 + k_r). tau = 10 ms is 100 internal steps: the trapezoidal rule's error is
    of order (h / tau)^2 / 12, below 1e-5 of the load."""
    k0, d, delta, k_r = k0_of(fmu), float(fmu.by_name["d"].start), 1e-3, 5e7
    tau = 1e-2
    c_r = tau * (k0 + k_r)
    s = held(fmu, delta, 1, {"k_r": k_r, "c_r": c_r})
    ks = k0 * k_r / (k0 + k_r)
    t, worst_P, worst_w = 0.0, 0.0, 0.0
    for _ in range(60):
        pen = s.get("q[1]") - d
        P_exact = ks * pen + (k0 - ks) * pen * math.exp(-t / tau)
        w_exact = k0 * pen / (k0 + k_r) * (1 - math.exp(-t / tau))
        worst_P = max(worst_P, abs(s.get("wheelset[1].P_h1") - P_exact) / (k0 * delta))
        worst_w = max(worst_w, abs(s.get("wheelset[1].rail.uy_1") - w_exact) / delta)
        assert s.do_step(t, 1e-3) == F.OK
        t += 1e-3
    assert s.get("wheelset[1].P_h1") < 0.01 * k0 * delta      # relaxed most of the way to k_s delta
    assert worst_P < 1e-4 and worst_w < 1e-4
    s.free()


def test_the_rail_damper_dissipates_and_the_element_keeps_its_energy():
    """Hunting with flange impacts at 250 km/h on a compliant, damped rail, sampled at every
    internal step. Per step the damper's work (f_n + f_{n+1})/2 (w_{n+1} - w_n), f = P_h - k_r w,
    is >= 0 (the trapezoidal rule makes it c_r/h (w_{n+1} - w_n)^2), and the work of the wheel
    on the element, the integral of P_h d(delta), equals the dissipation plus the energy
    ½ k0 (delta - w)^2 + ½ k_r w^2 it holds at the end."""
    k_r, c_r, h = 5e7, 2e5, 1e-4
    r = simulate(speed_kmh=250, duration=3.0, output_interval=h, progress=False,
                 start_values={"k_r": k_r, "c_r": c_r, "qd_start[1]": 0.3})
    d = 0.015
    total_D = total_W = total_E = 0.0
    scale = 0.0
    for j, i in WHEELS:
        P = r[f"wheelset[{j}].P_h{i}"]
        w = r[f"wheelset[{j}].rail.uy_{i}"]
        u = r[f"q[{2 * j - 1}]"]
        delta = (u - d) if i == 1 else (-u - d)
        f = P - k_r * w
        D = 0.5 * (f[1:] + f[:-1]) * np.diff(w)
        scale = max(scale, float(np.max(P)) * 1e-3)
        assert D.min() >= -1e-9 * max(1.0, float(np.max(np.abs(D))))
        total_D += float(D.sum())
        total_W += float(np.sum(0.5 * (P[1:] + P[:-1]) * np.diff(delta)))
        k0 = P[P > 0] / (delta[P > 0] - w[P > 0])
        k0 = float(np.median(k0)) if k0.size else 2e10
        e = np.where(P > 0, delta - w, 0.0)
        total_E += 0.5 * k0 * e[-1] ** 2 + 0.5 * k_r * w[-1] ** 2 - (0.5 * k0 * e[0] ** 2 + 0.5 * k_r * w[0] ** 2)
    assert scale > 1.0, "no flange impact in the run"
    assert total_D > 0.0
    assert total_W == pytest.approx(total_D + total_E, rel=0.05)


def peaks(k_r: float, c_r: float = 0.0) -> tuple[float, float]:
    """Largest flange force (N) and Y/Q over 2-5 s of hunting at 250 km/h (the first impacts
    come at about 2 s)."""
    r = simulate(speed_kmh=250, duration=5.0, output_interval=1e-3, progress=False,
                 start_values={"k_r": k_r, "c_r": c_r, "qd_start[1]": 0.3})
    m = r["time"] >= 1.0
    Ph = max(float(np.max(r[f"wheelset[{j}].P_h{i}"][m])) for j, i in WHEELS)
    yq = max(float(np.max(x[m])) for j in range(1, 5) for x in y_over_q(r, j))
    return Ph, yq


def test_a_compliant_rail_lowers_the_peak_flange_force_and_y_over_q():
    """k_r from 1e7 to 1e8 N/m against the rigid rail at 250 km/h: the peak flange force and
    Y/Q fall severalfold (measured: 1.33 MN and Y/Q 20.6 rigid, 36-97 kN and 0.47-1.44), and a
    softer rail gives the lower ones (an impact on a spring k: force ~ sqrt(k))."""
    P_rigid, yq_rigid = peaks(0.0)
    assert P_rigid > 5e5 and yq_rigid > 5.0
    last = None
    for k_r in (1e7, 1e8):
        P, yq = peaks(k_r)
        assert 0.0 < P < P_rigid / 4 and yq < yq_rigid / 4
        if last is not None:
            assert P > 1.3 * last[0] and yq > 1.3 * last[1]
        last = (P, yq)
    P, yq = peaks(5e7, 2e5)
    assert 0.0 < P < P_rigid / 4 and yq < yq_rigid / 4


def test_state_save_restore_and_serialize_keep_the_rail_deflection(fmu):
    """The rail deflection and damper force are part of the FMU state: a run restored from a
    saved (or serialized and read back) state continues bit for bit."""
    s = fmu.instantiate()
    assert s.init({"k_r": 5e7, "c_r": 2e5, "v": 250 / 3.6, "qd_start[1]": 0.3}) == F.OK
    t = 0.0
    for _ in range(2050):
        assert s.do_step(t, 1e-3) == F.OK
        t += 1e-3
    names = [f"wheelset[{j}].rail.uy_{i}" for j, i in WHEELS] + [f"wheelset[{j}].P_h{i}" for j, i in WHEELS]
    assert any(s.get(n) != 0.0 for n in names[:8]), "the rail is not deflected at the save point"
    st, saved = s.get_state()
    assert st == F.OK
    st, blob = s.serialize(saved)
    assert st == F.OK

    def run(k: int) -> list[float]:
        tt = t
        for _ in range(k):
            assert s.do_step(tt, 1e-3) == F.OK
            tt += 1e-3
        return [s.get(n) for n in names]

    first = run(200)
    assert s.set_state(saved) == F.OK
    assert run(200) == first
    other = fmu.instantiate()
    assert other.init({"k_r": 5e7, "c_r": 2e5, "v": 250 / 3.6, "qd_start[1]": 0.3}) == F.OK
    st, back = other.deserialize(blob)
    assert st == F.OK and other.set_state(back) == F.OK
    s.free()
    s = other
    assert run(200) == first
    s.free()


def test_a_lifting_wheel_and_an_overstressed_flange_are_logged_as_warnings(fmu):
    """Rigid rail, hard impacts at 250 km/h: the flange shear stress passes tau_max (logged in
    logStatusWarning, and maxFlangeForce records the peak); a low tau_max warns sooner, 0 never.
    A wheel that lifts (Q < 0) is logged too and minWheelLoad goes below 0."""
    def run(params: dict[str, float], steps: int = 3000) -> F.Slave:
        s = fmu.instantiate(logging_on=True)
        assert s.init({"v": 250 / 3.6, "qd_start[1]": 0.3} | params) == F.OK, s.messages()
        t = 0.0
        for _ in range(steps):
            assert s.do_step(t, 1e-3) == F.OK
            t += 1e-3
        return s

    s = run({})
    warn = s.messages("logStatusWarning")
    assert any("shear stress" in m and "tau_max" in m for m in warn), warn[:3]
    # each overstress warns once and logs its end as the impact ends (an impact lasts
    # milliseconds), and the next impact warns again: the flags follow every sub-step
    over = [(float(m.split()[2]), re.search(r"P_h(\d) = .* of wheelset (\d)", m).groups())
            for m in warn if "shear stress" in m]
    ends = [(float(m.split()[2]), re.search(r"of wheel (\d) of wheelset (\d)", m).groups())
            for m in s.messages("logEvents") if "below tau_max again" in m]
    assert len(over) >= 2, over
    for t, wheel in over:
        after = [te for te, w in ends if w == wheel and te > t]
        assert after and min(after) - t < 0.01, (t, wheel, ends)
    r, a0, h0 = (float(fmu.by_name[n].start) for n in ("r", "a_0", "h_0"))
    assert s.get("maxFlangeForce") > float(fmu.by_name["tau_max"].start) * math.sqrt((2 * r + a0) * a0) * h0
    off = run({"tau_max": 0.0})
    assert not any("shear stress" in m for m in off.messages("logStatusWarning"))
    soft = run({"k_r": 5e7})
    assert not any("shear stress" in m for m in soft.messages("logStatusWarning"))
    assert soft.get("maxFlangeForce") < 2e5 and soft.get("minWheelLoad") > 0.0
    # a wheel lifts: the rail under wheelset 1 dropping away at 100 m/s2 (z down) unloads both
    # its wheels by M_w az / 2 = 120 kN, more than the static 68 kN
    lift = fmu.instantiate(logging_on=True)
    assert lift.init({"wheelset[1].rail.az": 100.0}) == F.OK
    assert lift.do_step(0.0, 1e-3) == F.OK
    assert lift.get("minWheelLoad") < 0.0
    assert any("lifts" in m and "wheelset 1" in m for m in lift.messages("logStatusWarning"))
    for x in (s, off, soft, lift):
        x.free()


# ---- the warnings and the safety numbers on the Python side ----------------------------------

def record(n: int = 200, **columns: np.ndarray) -> np.ndarray:
    """A vehicle record of n samples every 1 ms: static wheel loads of 68 kN, no lateral force,
    with the given columns replaced."""
    names = ["time"] + [f"wheelset[{j}].{s}" for j in range(1, 5) for s in ("P_1", "P_2", "P_h1", "P_h2", "F_y1", "F_y2")]
    rec = np.zeros(n, dtype=[(c, "f8") for c in names])
    rec["time"] = np.arange(n) * 1e-3
    for j in range(1, 5):
        rec[f"wheelset[{j}].P_1"] = rec[f"wheelset[{j}].P_2"] = 68e3
    for k, x in columns.items():
        rec[k] = x
    return rec


def test_wheel_safety_states_y_over_q_nadal_and_unloading_and_warns_beyond_the_model():
    """Constructed records: a quiet one gives no warning; a wheel load below 0 warns that a
    wheel lifts (dQ/Q0 > 1); a flange force beyond tau_max c_0 h_0 warns about the flange and,
    on a rigid rail, names k_r; Y/Q above Nadal's limit warns too. Q0 is eq. (15) from the
    model description's start values."""
    p = start_values(fmu_path("RailVehicle"))
    Q0 = 0.5 * (0.25 * p["M_b"] + 0.5 * p["M_f"] + p["M_w"]) * p["g"]
    assert static_wheel_load(p) == pytest.approx(Q0) and Q0 == pytest.approx(68057, abs=1)
    bound = flange_force_bound(p)
    assert bound == pytest.approx(300e6 * math.sqrt((2 * p["r"] + p["a_0"]) * p["a_0"]) * p["h_0"])

    quiet = wheel_safety([record()])
    assert quiet["warnings"] == [] and quiet["max_YQ"] == 0.0
    assert quiet["nadal_limit"] == pytest.approx(nadal_limit(70.0, 0.36))
    assert quiet["max_unloading_ratio"] == pytest.approx((Q0 - 68e3) / Q0)

    Q = np.full(200, 68e3)
    Q[120:125] = -40e3
    lifted = wheel_safety([record(**{"wheelset[3].P_2": Q})])
    assert lifted["min_wheel_load_N"] == -40e3 and lifted["max_unloading_ratio"] > 1.0
    assert any("lifts" in w and "wheel 2 of wheelset 3" in w for w in lifted["warnings"])

    Ph = np.zeros(200)
    Ph[50:60] = 1.5 * bound
    hard = wheel_safety([record(**{"wheelset[1].P_h1": Ph})])
    assert hard["max_flange_force_N"] == pytest.approx(1.5 * bound)
    assert any("tau_max" in w and "k_r" in w for w in hard["warnings"])
    assert any("Nadal" in w for w in hard["warnings"])            # Y/Q = 1.5 bound / 68 kN
    softer = wheel_safety([record(**{"wheelset[1].P_h1": Ph * 0.5})], {"tau_max": 0.0})
    assert not any("tau_max" in w for w in softer["warnings"])

    # the FMU's own extreme between samples counts (minWheelLoad, every internal step)
    rec = record()
    rec2 = np.zeros(len(rec), dtype=rec.dtype.descr + [("minWheelLoad", "f8")])
    for c in rec.dtype.names:
        rec2[c] = rec[c]
    rec2["minWheelLoad"] = -1e3
    assert any("between two recorded samples" in w for w in wheel_safety([rec2])["warnings"])


def test_run_prints_the_safety_line_and_warns_on_a_rigid_rail_not_on_a_compliant_one(tmp_path, capsys):
    """`run` with flange impacts: one line holds Y/Q, Nadal's limit and dQ/Q0; on the rigid rail
    the flange and Nadal warnings reach stderr as `warning:` lines and summary.json; with
    k_r = 5e7 N/m neither does."""
    for name, extra, warned in (("rigid", [], True), ("soft", ["--set", "k_r=5e7"], False)):
        out = tmp_path / name
        rc = main(["run", "--duration", "3", "--out", str(out), "--set", "qd_start[1]=0.3"] + extra)
        assert rc == 0
        cap = capsys.readouterr()
        line = [x for x in cap.out.splitlines() if x.startswith("safety")]
        assert len(line) == 1 and "Nadal limit 1.20" in line[0] and "dQ/Q0" in line[0]
        s = json.loads((out / "summary.json").read_text())["safety"]
        assert ("warning: flange force" in cap.err) == warned and bool(s["warnings"]) == warned
        assert (s["max_flange_force_N"] > 1e6) == warned


def test_flange_force_derivative_on_a_compliant_rail(fmu):
    """fmi2GetRealOutputDerivatives of P_h1 through the series element. c_r = 0: k_s times the
    penetration rate (wheelset moving, rail input moving with its derivative set). c_r > 0, the
    held penetration of the relaxation test: the closed form's derivative
    -(k0 - k_s) delta / tau exp(-t / tau)."""
    k0, d, k_r = k0_of(fmu), float(fmu.by_name["d"].start), 5e7
    ks = k0 * k_r / (k0 + k_r)
    vr = lambda names: [fmu.by_name[n].vr for n in names]
    s = fmu.instantiate()
    assert s.init({"v": 250 / 3.6, "q_start[1]": 0.018, "k_r": k_r}) == F.OK
    der_y = 0.07
    assert s.set_input_derivatives(vr(["wheelset[1].rail.y"]), [der_y]) == F.OK
    seen = 0
    for k in range(40):
        st, (dP,) = s.get_output_derivatives(vr(["wheelset[1].P_h1"]))
        assert st == F.OK
        want = ks * (s.get("qd[1]") - der_y) if s.get("wheelset[1].P_h1") > 0 else 0.0
        assert dP == pytest.approx(want, rel=1e-12, abs=1e-6)
        seen += s.get("wheelset[1].P_h1") > 0
        assert s.do_step(1e-4 * k, 1e-4) == F.OK
    assert seen > 5
    s.free()

    tau, delta = 1e-2, 1e-3
    s = held(fmu, delta, 1, {"k_r": k_r, "c_r": tau * (k0 + k_r)})
    t = 0.0
    for _ in range(30):
        pen = s.get("q[1]") - d
        st, (dP,) = s.get_output_derivatives(vr(["wheelset[1].P_h1"]))
        assert st == F.OK
        assert dP == pytest.approx(-(k0 - ks) * pen / tau * math.exp(-t / tau), rel=1e-3, abs=1e-4 * k0 * delta / tau)
        assert s.do_step(t, 1e-3) == F.OK
        t += 1e-3
    s.free()


def test_curve_safety_names_the_speeds_of_each_warning():
    """A constructed resonance curve: a lifting wheel at one speed, a flange beyond the bound and
    Y/Q beyond Nadal at another; each warning names exactly its speeds, the worst values are
    the curve's."""
    p = start_values(fmu_path("RailVehicle"))
    bound = flange_force_bound(p)
    curve = np.array([(200.0, 0.5, 1e-3, 0.10, 0.05, 64e3, 0.0), (250.0, 0.6, 1e-3, 20.0, 0.07, 63e3, 1.5 * bound),
                      (300.0, 0.7, 1e-3, 0.30, 1.60, -40e3, 5e4)],
                     dtype=[(n, float) for n in ("speed_kmh", "peak_acceleration", "peak_deflection", "max_YQ",
                                                 "max_unloading_ratio", "min_wheel_load", "max_flange_force")])
    s = curve_safety(curve)
    assert s["max_YQ"] == 20.0 and s["max_YQ_speed_kmh"] == 250.0
    assert s["min_wheel_load_N"] == -40e3 and s["min_wheel_load_speed_kmh"] == 300.0
    lifts = [w for w in s["warnings"] if "lifts" in w]
    flange = [w for w in s["warnings"] if "tau_max" in w]
    nadal = [w for w in s["warnings"] if "Nadal" in w]
    assert len(lifts) == len(flange) == len(nadal) == 1 and len(s["warnings"]) == 3
    assert "300 km/h" in lifts[0] and "250" not in lifts[0]
    assert "at 250 km/h:" in flange[0] and "300 km/h" not in flange[0] and "at 250 km/h" in nadal[0]


def test_curve_safety_of_crossings_whose_step_cannot_resolve_y_q():
    """A resonance curve at a coarse H has nan Y/Q at some or all speeds: the maximum is over the
    resolved ones (a warning names the others), or nan when none is; the other figures stand."""
    dtype = [(n, float) for n in ("speed_kmh", "peak_acceleration", "peak_deflection", "max_YQ",
                                  "max_unloading_ratio", "min_wheel_load", "max_flange_force")]
    some = np.array([(200.0, 0.5, 1e-3, math.nan, 0.05, 64e3, 0.0), (250.0, 0.6, 1e-3, 0.2, 0.07, 63e3, 0.0)], dtype)
    s = curve_safety(some)
    assert s["max_YQ"] == 0.2 and s["max_YQ_speed_kmh"] == 250.0
    assert [w for w in s["warnings"] if "not resolved" in w] == ["Y/Q not resolved at 200 km/h: its maximum is over "
                                                                  "the other speeds"]
    none = some.copy()
    none["max_YQ"] = math.nan
    s = curve_safety(none)
    assert math.isnan(s["max_YQ"]) and math.isnan(s["max_YQ_speed_kmh"]) and s["min_wheel_load_N"] == 63e3


def test_bad_rail_parameters_are_refused_naming_them(fmu):
    """A negative or non-finite k_r, c_r or tau_max is refused with fmi2Error naming it; k_r and
    c_r are fixed (refused after initialization), tau_max tunable."""
    for name, x in (("k_r", -1.0), ("c_r", -5.0), ("k_r", math.inf), ("tau_max", -1.0)):
        s = fmu.instantiate()
        assert s.setup() == F.OK and s.enter() == F.OK
        assert s.set(name, x) == F.ERROR
        assert name in s.messages()[-1], s.messages()[-1]
        s.free()
    s = fmu.instantiate()
    assert s.init({"k_r": 5e7}) == F.OK
    assert s.set("k_r", 1e8) == F.ERROR and "fixed" in s.messages()[-1]
    s.free()
    s = fmu.instantiate()
    assert s.init({"k_r": 5e7}) == F.OK
    assert s.set("tau_max", 1e8) == F.OK                          # tunable: only the warning's bound
    s.free()


def test_track_warns_of_a_rail_damper_with_held_inputs(tmp_path, capsys):
    """`track` with c_r > 0 and a communication step longer than h warns (held rail inputs jump at
    each communication point, and the massless damper meets the jumps with spikes); with H = h,
    or c_r = 0, it does not."""
    for extra, warned in ((["--set", "c_r=2e5"], True), (["--set", "c_r=2e5", "--H", "1e-4"], False), ([], False)):
        assert main(["track", "--duration", "0.3", "--settle", "0.1", "--set", "k_r=5e7", "--out",
                     str(tmp_path / str(len(extra))), *extra]) == 0
        assert ("rail damper" in capsys.readouterr().err) == warned


def test_the_adaptive_step_carries_the_rail_element_through_the_first_impacts():
    """The rail's Kelvin element is advanced with every accepted adaptive step (its trial length
    inside the force iteration, its state after acceptance): over the first flange impacts at
    250 km/h on a compliant rail the adaptive step converges to a fine fixed step as the
    tolerance falls (measured: q1 within 2.6e-6 m at 1e-9 and 1.0e-7 m at 1e-11, peak flange
    force within 0.01 %), with the rail deflecting (0.9 mm) as in the reference. Before the
    hunting settles, so that the comparison is of integrators, not of a chaotic trajectory."""
    sv = {"k_r": 5e7, "c_r": 2e5, "qd_start[1]": 0.3}

    def go(**kw) -> np.ndarray:
        return simulate(speed_kmh=250, duration=2.6, output_interval=1e-3, progress=False, start_values={**sv, **kw})

    def peak(r: np.ndarray, name: str) -> float:
        m = r["time"] >= 1.5
        return max(float(np.max(np.abs(r[f"wheelset[{j}].{name}{i}"][m]))) for j, i in WHEELS)
    ref = go(h=1e-5)
    assert peak(ref, "rail.uy_") > 1e-4 and peak(ref, "P_h") > 1e4       # the flanges do strike
    err = {}
    for tol in (1e-9, 1e-11):
        r = go(h=1e-3, tolerance=tol)
        err[tol] = float(np.max(np.abs(r["q[1]"] - ref["q[1]"])))
        assert peak(r, "P_h") == pytest.approx(peak(ref, "P_h"), rel=1e-3)
        assert peak(r, "rail.uy_") == pytest.approx(peak(ref, "rail.uy_"), rel=1e-3)
    assert err[1e-11] < 1e-6 and err[1e-9] > 3 * err[1e-11]


def test_the_crossing_and_the_safety_line_take_y_over_q_by_the_same_rule():
    """Y/Q of a lifted wheel (Q < 0) is no ratio of forces on a rail: the crossings' yq_maxima
    leaves those samples out as wheel_safety does, so a summary's max_YQ and its safety line agree.
    Constructed record: Y/Q 0.5 on a loaded wheel, and a lifted wheel with Y / Q = 30 / -0.1."""
    Ph = np.zeros(200)
    Ph[50:60] = 34e3                          # Y/Q 0.5 on wheel 1 of wheelset 1
    Q = np.full(200, 68e3)
    Q[120:125] = -100.0                        # wheel 2 of wheelset 2 lifts, with a flange force
    Ph2 = np.zeros(200)
    Ph2[120:125] = -3e3                       # Y = -3 kN on Q = -0.1 kN: a 'ratio' of 30
    rec = record(**{"wheelset[1].P_h1": Ph, "wheelset[2].P_2": Q, "wheelset[2].P_h2": Ph2})
    yq, _ = yq_maxima(rec, 1.0, 0.0)
    assert yq == pytest.approx(0.5) and wheel_safety([rec])["max_YQ"] == pytest.approx(yq)

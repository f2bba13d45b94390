"""Stability analysis (railfmu.analyses.linear, .continuation, .metrics, railfmu.report): the linearised system from the C code
against the independent transcription, the linear critical speed against time-domain FMU runs,
the continuation's state handling, the EN 14363-style indicator against closed forms, and the
paper's conclusions 1, 2, 4 and 5 on short but sufficient runs."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import reference_model as rm
from railfmu.analyses.classify import classify_vehicle
from railfmu import simulate
from railfmu.analyses.continuation import Kick, continuation, nonlinear_critical
from railfmu.analyses.linear import least_damped, linear_critical_speed, linear_system, mode_growth
from railfmu.analyses.metrics import (bandpass_filter, butter_bandpass, en14363_indicator, sigmaY_limit, sliding_rms,
                                      static_axle_load)
from railfmu.core.validation import speed_grid

KMH = 3.6


def _reference_params(overrides: dict) -> dict:
    p = dict(rm.PAPER)
    for k, v in overrides.items():
        p["lam" if k == "lambda" else k] = v
    return p


@pytest.mark.parametrize("speed, overrides", [(250.0, {}), (120.0, {"mu": 0.1, "k_1h": 2.0e6, "h_f": 0.3,
                                                                      "gamma": 0.04, "lambda": 0.02})])
def test_c_matrices_equal_the_independent_transcription(vehicle_fmu, speed, overrides):
    """B, K, C, Kw, Cw from railfmu_linear_system (with overridden parameters passed through the
    value vector) equal reference_model.py's to round-off."""
    ls = linear_system(speed, overrides, vehicle_fmu)
    p = _reference_params(overrides)
    K, C = rm.stiffness_damping(p)
    Kw, Cw = rm.wheel_rail_linear(p, speed / KMH)
    assert np.array_equal(ls.Bdiag, np.diag(rm.mass_matrix(p)))
    for got, want in ((ls.K, K), (ls.C, C), (ls.Kw, Kw), (ls.Cw, Cw)):
        assert np.max(np.abs(got - want)) <= 1e-13 * np.max(np.abs(want))
    A = rm.state_matrix(p, speed / KMH)
    assert np.max(np.abs(ls.state_matrix() - A)) <= 1e-12 * np.max(np.abs(A))


def test_linear_critical_speed_is_the_reference_models_root(vehicle_fmu):
    lc = linear_critical_speed(fmu=vehicle_fmu)
    ref = brentq(lambda s: rm.least_damped(rm.PAPER, s / KMH).real, 200.0, 260.0, xtol=1e-6)
    assert lc.speed_kmh == pytest.approx(ref, abs=1e-3)
    assert abs(lc.eigenvalue.real) < 1e-6
    lam = rm.least_damped(rm.PAPER, ref / KMH)
    assert lc.frequency_hz == pytest.approx(abs(lam.imag) / (2 * math.pi), rel=1e-6)
    # conicity drives hunting: a steeper cone lowers the critical speed
    assert linear_critical_speed({"gamma": 0.04}, vehicle_fmu).speed_kmh < lc.speed_kmh


def test_linear_critical_speed_brackets_the_change_from_decay_to_growth(vehicle_fmu):
    """Two short FMU runs 2 km/h either side of the linear critical speed, started with a small
    disturbance along the least-damped mode (in the smoothed friction zone): below it the motion
    decays, above it grows, at the eigenvalues' rates and frequencies.

    A generic disturbance (the paper's q'23, scaled down) is not used here: it also excites the
    second bogie mode, 0.011 1/s apart and beating with a period of ~230 s, whose transient
    growth hides the sign of the slowest rate within a minute this close to the limit.

    Tolerances: started on the mode, in the smoothed zone, with the vertical coordinates at rest
    (wheel loads G), the FMU integrates an exactly linear system whose q1 is one damped sinusoid;
    Newmark has no amplitude error and a period error (omega h)^2 / 12 ~ 1e-8. What limits the
    fitted rate is the sampling of the crests at 100 Hz, (omega dt)^2 / 8 ~ 1e-4 of each
    amplitude, which over ~40 cycles moves the fitted slope by ~1e-4 of the rate (measured 6e-5
    and 7e-6): 1e-3 allowed. The crossing frequency is limited by linear interpolation of the
    zero crossings over 40 s (measured 3e-7): 1e-5 allowed."""
    vc = linear_critical_speed(fmu=vehicle_fmu).speed_kmh
    below = mode_growth(vc - 2.0, duration=40.0, amplitude=2e-5, fmu=vehicle_fmu)
    above = mode_growth(vc + 2.0, duration=40.0, amplitude=2e-5, fmu=vehicle_fmu)
    assert below.rate_fmu < 0 < above.rate_fmu
    for g in (below, above):
        assert g.rate_fmu == pytest.approx(g.rate_eig, rel=1e-3)
        assert g.frequency_fmu == pytest.approx(g.frequency_eig, rel=1e-5)


def test_bad_parameters_are_refused(vehicle_fmu):
    with pytest.raises(ValueError, match="unknown variable"):
        linear_system(250.0, {"k1v": 1.0}, vehicle_fmu)
    with pytest.raises(ValueError, match="refused"):
        linear_system(250.0, {"M_w": -1.0}, vehicle_fmu)
    with pytest.raises(ValueError, match="speed_kmh"):
        linear_system(float("nan"), None, vehicle_fmu)
    with pytest.raises(ValueError, match="stable up to"):
        linear_critical_speed(fmu=vehicle_fmu, hi_kmh=200.0)
    with pytest.raises(ValueError):
        continuation([250.0, -10.0], fmu=vehicle_fmu)


def test_static_axle_load_is_the_fmus_vertical_force_at_rest(vehicle_fmu):
    res = simulate(250.0, 0.01, 0.01, start_values={"qd_start[23]": 0.0},
                   outputs=[f"wheelset[{j}].railFz" for j in range(1, 5)], progress=False)
    for j in range(1, 5):
        assert res[f"wheelset[{j}].railFz"][0] == pytest.approx(static_axle_load(fmu=vehicle_fmu), rel=1e-12)
    # and the limit (10 + 2Q0/3)/2 kN for 2Q0 = 136.1 kN
    assert sigmaY_limit(136.1e3) == pytest.approx(1e3 * (10 + 136.1 / 3) / 2)


@pytest.mark.parametrize("lo, hi, fs", [(0.2, 4.2, 100.0), (0.1, 4.0, 100.0), (3.0, 7.0, 100.0), (1.0, 5.0, 1000.0)])
def test_bandpass_filter_is_scipys_butterworth(lo, hi, fs):
    """The EN filter is written with numpy and LAPACK (so that a sweep worker need not import
    scipy.signal); scipy.signal's butter(4, band, fs) with sosfilt from the steady state of the
    first sample is the independent reference: the same frequency response (to 1e-10 of its peak
    on a grid across the band) and the same output on a noisy record with an offset (to 1e-10 of
    its peak: round-off of a different summation order). A constant record stays at exactly 0."""
    from scipy.signal import butter, sosfilt, sosfilt_zi, sosfreqz
    sos = butter(4, [lo, hi], btype="band", fs=fs, output="sos")
    num, den, k = butter_bandpass(lo, hi, fs)
    f = np.linspace(0.01, 0.45 * fs, 400)
    z = np.exp(-2j * np.pi * f / fs)
    ours = k * np.prod([(num[0] + num[1] * z + num[2] * z ** 2) / (1 + a1 * z + a2 * z ** 2) for _, a1, a2 in den], axis=0)
    _, ref = sosfreqz(sos, worN=f, fs=fs)
    assert np.max(np.abs(ours - ref)) < 1e-10 * np.max(np.abs(ref))
    x = 3e3 + 1e4 * np.random.default_rng(3).standard_normal(6000)
    expect, _ = sosfilt(sos, x, zi=sosfilt_zi(sos) * x[0])
    assert np.max(np.abs(bandpass_filter(x, lo, hi, fs) - expect)) < 1e-10 * np.max(np.abs(expect))
    assert np.all(bandpass_filter(np.full(500, 7.5e3), lo, hi, fs) == 0.0)


def test_sliding_rms_of_a_sine_in_and_out_of_band():
    """rms of A sin(2 pi f0 t) is A / sqrt 2 (closed form): over a window of T s, not a whole
    number of periods, within 1 / (2 w T) of it; an offset is removed, and a component at 7.2 Hz,
    outside f0 +- 2 Hz, is attenuated as a 4th-order Butterworth band-pass does:
    |H| = (1 + W^8)^-1/2 with W = |f^2 - f_lo f_hi| / (f (f_hi - f_lo))."""
    t = np.arange(0.0, 30.0, 0.01)
    A, f0, v = 20e3, 2.2, 250 / KMH
    _, r = sliding_rms(t, A * np.sin(2 * np.pi * f0 * t) + 3e3, v, f0, t_from=5.0)
    assert len(r) > 50
    ripple = 1 / (2 * 2 * np.pi * f0 * (100.0 / v))
    assert np.all(np.abs(r / (A / math.sqrt(2)) - 1) < ripple + 0.005)
    f, lo, hi = 7.2, f0 - 2, f0 + 2
    gain = 1 / math.sqrt(1 + (abs(f ** 2 - lo * hi) / (f * (hi - lo))) ** 8)
    _, r = sliding_rms(t, 5e3 * np.sin(2 * np.pi * f * t) + 3e3, v, f0, t_from=5.0)
    assert np.all(np.abs(r / (5e3 / math.sqrt(2) * gain) - 1) < 0.1)
    res = np.zeros(len(t), dtype=[("time", float)] + [(f"wheelset[{j}].railFy", float) for j in range(1, 5)])
    res["time"] = t
    res["wheelset[3].railFy"] = A * np.sin(2 * np.pi * f0 * t)
    ind = en14363_indicator(res, 250.0, f0, 136.1e3, t_from=5.0)
    assert ind["sigmaY_rms"] == pytest.approx(A / math.sqrt(2), rel=0.03)
    assert ind["en14363_exceeded"] == (A / math.sqrt(2) > ind["sigmaY_limit"])


def test_continuation_keeps_the_state(vehicle_fmu):
    """Continued from developed hunting at 250 km/h, the vehicle still hunts at 210 km/h, where a
    fresh start from the paper's disturbance dies out (so the state was carried over); restarting
    from the serialized FMU state reproduces the continuous branch exactly."""
    br = continuation([250.0, 210.0], dwell=30.0, window=10.0, fmu=vehicle_fmu, states=True)
    assert br.rows["hunting"].tolist() == [True, True]
    fresh = simulate(210.0, 30.0, 0.01, outputs=["q[1]", "q[3]", "q[5]", "q[7]", "q[19]"], progress=False)
    tail = fresh["time"] >= 20.0
    assert max(float(np.abs(fresh[f"q[{i}]"][tail]).max()) for i in (1, 3, 5, 7)) < 0.01 * rm.PAPER["d"]
    assert classify_vehicle(fresh).label == "stable"
    again = continuation([210.0], dwell=30.0, window=10.0, fmu=vehicle_fmu, start_state=br.states[0])
    for name in ("max_abs_q1_mm", "max_abs_u_mm", "rms_q1_mm", "sigmaY_rms_kN"):
        assert again.rows[name][0] == br.rows[name][1], name
    assert again.rows["t_end_s"][0] == br.rows["t_end_s"][1]


def _linear_kick_response(kick: Kick, speed_kmh: float, dwells: int, dwell: float, H: float = 0.01) -> np.ndarray:
    """q1 of the reference model linearised about straight running (tests/reference_model.py,
    with its lateral rail input matrix) under the kick as continuation applies it: at the start
    of each dwell the bump lies kick.lead_m ahead of wheelset 1, and each communication step H
    holds the rail at the wheelsets' mid-step positions. Exact for inputs held over H: the
    augmented matrix exponential. Returns q1 at the communication points after t = 0."""
    from scipy.linalg import expm
    p, v = rm.PAPER, speed_kmh / KMH
    M = np.zeros((54, 54))
    M[:46, :46] = rm.state_matrix(p, v) * H
    M[:46, 46:] = rm.lateral_rail_input_matrix(p, v) * H
    E = expm(M)
    Phi, Gam = E[:46, :46], E[:46, 46:]
    offset = np.array([p["a"] + p["c"], p["a"] - p["c"], -p["a"] + p["c"], -p["a"] - p["c"]])
    x, q1 = np.zeros(46), []
    n = int(round(dwell / H))
    for seg in range(dwells):
        bump = seg * n * H * v + offset[0] + kick.lead_m
        active = True
        for i in range(n):
            u = np.zeros(8)
            xs = (seg * n + i) * H * v + offset + 0.5 * v * H - bump
            if active and np.all(xs > kick.length_m):
                active = False
            if active:
                u = np.concatenate(kick.rail(xs, v))
            x = Phi @ x + Gam @ u
            q1.append(x[0])
    return np.array(q1)


def test_kick_disturbs_straight_running_and_dies_out_below_the_limit(vehicle_fmu):
    """Without a disturbance the vehicle runs exactly straight; a 0.2 mm kick at each of two speed
    steps at 200 km/h gives the response of the linearised system to that rail input. The rail
    rate under the bump (at most 3e-3 m/s) keeps the slip in eq. (6)'s smoothed zone and the
    lateral kick leaves the vertical coordinates (so the wheel loads) at rest, so the FMU's
    motion is linear and must follow the exact solution of the linear reference with the same
    held inputs, to Newmark's period error on the wheelset modes that the 10 ms input steps
    excite (measured 7e-4 of the peak over the trajectory, 1.2e-4 on the peak itself; 3e-3 and
    1e-3 allowed). The second kick meets what is left of the first (2.5 % after 20 s at 0.185 1/s),
    which the linear solution carries too."""
    quiet = continuation([200.0], dwell=20.0, start_values={"qd_start[23]": 0.0}, fmu=vehicle_fmu)
    assert quiet.rows["max_abs_q1_run_mm"][0] == 0.0              # exact equilibrium without a disturbance
    kick = Kick(2e-4)
    kicked = continuation([200.0, 200.0], dwell=20.0, start_values={"qd_start[23]": 0.0}, kick=kick,
                          fmu=vehicle_fmu, series=True)
    ref = _linear_kick_response(kick, 200.0, 2, 20.0)
    q1 = kicked.series["q[1]"]
    assert np.max(np.abs(q1 - ref)) < 3e-3 * np.max(np.abs(ref))
    for k, row in enumerate(kicked.rows):
        peak = np.max(np.abs(ref[2000 * k:2000 * (k + 1)])) * 1e3
        assert row["max_abs_q1_run_mm"] == pytest.approx(peak, rel=1e-3)
        assert row["motion"] == "stable" and not row["hunting"]


def test_nonlinear_critical_reads_the_branches():
    dt = [("speed_kmh", float), ("hunting", bool)]
    down = np.array([(300, True), (250, True), (200, True), (150, False), (100, True)], dtype=dt)
    up = np.array([(150, False), (200, False), (250, True), (300, True)], dtype=dt)
    c = nonlinear_critical(down, up)
    assert (c.down_last_hunting, c.down_first_quiet, c.up_onset, c.up_last_quiet) == (200, 150, 250, 200)
    assert c.speed_kmh == 200 and c.hysteresis_kmh == 50
    none = nonlinear_critical(np.array([(300, False)], dtype=dt), None)
    assert none.speed_kmh is None and none.hysteresis_kmh is None
    assert speed_grid(300, 285, 10) == [300, 290, 285]


# ------------------------------------------------------------------------------------------------
# the paper's conclusions 1, 2, 4, 5 (Klasztorny 2004) on short but sufficient runs


@pytest.fixture(scope="module")
def paper_rows(tmp_path_factory, vehicle_fmu):
    """Sweep rows at 160, 190, 220 (stable side) and 230, 265, 300 km/h (hunting side), 100 s each
    from the paper's disturbance: at 230 km/h, nearest the limit, flange contact begins at ~77 s,
    so 100 s leaves a flange-bounded last 10 s window; at 220 km/h the decay is established."""
    from railfmu.analyses.sweep import sweep
    rows = sweep([160.0, 190.0, 220.0, 230.0, 265.0, 300.0], tmp_path_factory.mktemp("paper"), duration=100.0,
                 workers=2, fmu=vehicle_fmu, progress=False)
    assert not any(rows["error"])
    return rows[np.argsort(rows["speed_kmh"])]


def test_conclusion_1_160_to_220_is_asymptotically_stable(paper_rows):
    from railfmu.report import conclusion_1
    r = paper_rows[paper_rows["speed_kmh"] <= 220]
    assert list(r["motion"]) == ["stable"] * 3
    assert np.all(r["envelope_change"] <= -0.1)                 # still decaying in the last window
    assert not np.any(r["flange_contact"]) and np.all(np.isnan(r["first_flange_s"]))
    assert conclusion_1(paper_rows)[0]


def test_conclusion_2_230_to_300_hunts_bounded_by_the_flanges(paper_rows):
    from railfmu.report import conclusion_2
    d = rm.PAPER["d"] * 1e3
    r = paper_rows[paper_rows["speed_kmh"] >= 230]
    assert np.all(r["hunting"]) and np.all(r["flange_contact"])
    assert np.all(r["max_abs_u_mm"] >= d)                        # the motion reaches the flanges ...
    # ... and the elastic flange (k0 ~ 2e10 N/m) lets the wheel in by a fraction of a millimetre only
    assert np.all(r["max_abs_u_mm"] < d + 0.5)
    assert np.all(r["first_flange_s"] < 90.0)                    # quasi-steady before the last 10 s window
    assert np.all(r["max_abs_q19_mm"] < 2 * d)                   # the body's motion stays small
    assert conclusion_2(paper_rows, rm.PAPER["d"])[0]


def test_conclusion_4_frequency_about_2_2_hz_nearly_independent_of_speed(paper_rows):
    from railfmu.report import conclusion_4
    r = paper_rows[paper_rows["hunting"]]
    f = r["crossing_frequency_hz"]
    assert np.all(np.abs(f / 2.2 - 1) < 0.10)
    assert (f.max() - f.min()) / f.mean() < 0.10
    # while the kinematic (Klingel) frequency of a wheelset, v / (2 pi sqrt(r b / gamma)), would rise
    # by the speed ratio 300 / 230 = 1.30
    assert f.max() / f.min() < 0.5 * (1 + 300 / 230)
    assert conclusion_4(paper_rows)[0]


def test_conclusion_5_stability_limit_between_220_and_230(paper_rows, vehicle_fmu):
    from railfmu.report import conclusion_5
    vc = linear_critical_speed(fmu=vehicle_fmu).speed_kmh
    assert 220 < vc < 230
    by = {float(s): r for s, r in zip(paper_rows["speed_kmh"], paper_rows)}
    assert by[220.0]["motion"] == "stable" and by[230.0]["hunting"]
    assert least_damped(220.0, fmu=vehicle_fmu).real < 0 < least_damped(230.0, fmu=vehicle_fmu).real
    assert conclusion_5(paper_rows, vc)[0]

"""Ride and safety figures (railfmu.assessment) against closed forms: Sperling's Wz of a pure sine,
Nadal's limit, Y/Q, the car body's accelerations from its coordinates."""
from __future__ import annotations

import math

import numpy as np
import pytest

from railfmu.analyses.assessment import (YQ_MIN_SAMPLES, body_accelerations, nadal_limit, sperling_weight, sperling_wz,
                                         y_over_q, yq_maxima)
from railfmu.core.errors import ParameterError
from railfmu.core.fmu import WHEELSETS


def weight_lateral(f: float) -> float:
    """Sperling's lateral weighting B_h(f) as docs/references.md states it, written out here again."""
    return 0.737 * math.sqrt((1.911 * f ** 2 + (0.25 * f ** 2) ** 2)
                             / ((1 - 0.277 * f ** 2) ** 2 + (1.563 * f - 0.0368 * f ** 3) ** 2))


@pytest.mark.parametrize("f0", [1.0, 2.0, 5.5])
def test_sperling_wz_of_a_pure_sine(f0):
    """a = A sin(2 pi f0 t) (m/s^2), 40 s at 100 Hz, f0 on a frequency bin of the 4 s Welch
    segments (0.25 Hz apart). Its one-sided PSD in (cm/s^2)^2/Hz is then known exactly: the Hann
    window spreads the variance (100 A)^2 / 2 over the bins f0 - df, f0, f0 + df in the ratios
    1/6, 2/3, 1/6 (its DFT has the coefficients -1/4, 1/2, -1/4; Parseval). So
    Wz = ((100 A)^2 / 2 * (B(f0 - df)^2 / 6 + 2 B(f0)^2 / 3 + B(f0 + df)^2 / 6))^(1 / 6.67), with
    the lateral weighting B_h and the vertical B_v = B_h / 1.25 (docs/references.md). Round-off only
    (1e-9 allowed); the vertical index is below the lateral by exactly 1.25^(-2 / 6.67)."""
    t = np.arange(4000) * 0.01
    A, df = 0.3, 0.25
    a = A * np.sin(2 * np.pi * f0 * t)
    for direction, scale in (("lateral", 1.0), ("vertical", 1 / 1.25)):
        b2 = [(scale * weight_lateral(f)) ** 2 for f in (f0 - df, f0, f0 + df)]
        expected = ((100 * A) ** 2 / 2 * (b2[0] / 6 + 2 * b2[1] / 3 + b2[2] / 6)) ** (1 / 6.67)
        assert sperling_wz(t, a, direction) == pytest.approx(expected, rel=1e-9), direction
    assert sperling_wz(t, a, "vertical") / sperling_wz(t, a, "lateral") == pytest.approx(1.25 ** (-2 / 6.67), rel=1e-12)
    assert sperling_weight(np.array([f0]), "lateral")[0] == pytest.approx(weight_lateral(f0), rel=1e-14)


def test_nadal_limit_and_y_over_q():
    """Nadal's (tan b - mu) / (1 + mu tan b) is 1.20 for 70 degrees and mu = 0.36 and equals 1
    where tan b = (1 + mu) / (1 - mu); Y/Q of each wheel is its lateral force on its rail,
    positive outward (flange force plus, for wheel 1, its friction force F_y1, for wheel 2 minus
    F_y2), over its vertical load."""
    assert nadal_limit() == pytest.approx(1.20, abs=0.005)
    mu = 0.3
    assert nadal_limit(math.degrees(math.atan((1 + mu) / (1 - mu))), mu) == pytest.approx(1.0, rel=1e-12)
    names = [f"wheelset[2].{s}" for s in ("P_h1", "P_h2", "F_y1", "F_y2", "P_1", "P_2")]
    res = np.zeros(1, dtype=[(n, float) for n in names])
    res[0] = (3e4, 0.0, 2e3, 1.5e3, 7e4, 6e4)
    y1, y2 = y_over_q(res, 2)
    assert y1[0] == pytest.approx((3e4 + 2e3) / 7e4) and y2[0] == pytest.approx(-1.5e3 / 6e4)


def test_body_accelerations_over_the_trucks():
    """A point of the car body at x (m) along it accelerates laterally by q''19 + x q''23 (yaw
    about +z carries +x toward +y) and vertically (down) by q''20 - x q''22 (pitch about +y lifts
    +x), the same lever arms as the secondary springs' rows of A_s."""
    res = np.zeros(1, dtype=[(f"qdd[{i}]", float) for i in (19, 20, 22, 23)])
    res[0] = (0.1, 0.2, 0.01, 0.02)
    acc = body_accelerations(res, a=8.0)
    assert acc["lateral_truck1"][0] == pytest.approx(0.1 + 8.0 * 0.02)
    assert acc["lateral_truck2"][0] == pytest.approx(0.1 - 8.0 * 0.02)
    assert acc["vertical_truck1"][0] == pytest.approx(0.2 - 8.0 * 0.01)
    assert acc["vertical_centre"][0] == pytest.approx(0.2)


def _wheel_record(t: np.ndarray, y1: np.ndarray) -> np.ndarray:
    """A vehicle record with the fields y_over_q reads: wheel 1 of wheelset 1 pushes with the
    lateral force y1 (N) under Q = 1 N; every other wheel carries Q = 1 N and no lateral force."""
    names = [f"wheelset[{j}].{n}" for j in WHEELSETS for n in ("P_h1", "P_h2", "F_y1", "F_y2", "P_1", "P_2")]
    rec = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in names])
    rec["time"] = t
    for j in WHEELSETS:
        rec[f"wheelset[{j}].P_1"] = rec[f"wheelset[{j}].P_2"] = 1.0
    rec["wheelset[1].P_h1"] = y1
    return rec


def test_yq_2m_mean_counts_whole_windows_and_refuses_a_coarse_record():
    """One flange impact of Y/Q = 10 lasting a single 1 ms sample at 72 km/h (20 m/s: 2 m is 100
    samples). Its largest 2 m mean is 10/100 exactly, also when the impact lies at the first sample
    after `start` (a window cut short there would count it whole); before `start` it counts only
    in the windows that end after `start` and still hold it. A record sampled so coarsely that 2 m
    holds fewer than YQ_MIN_SAMPLES samples is refused, naming H."""
    v, dt = 20.0, 1e-3
    t = np.arange(3000) * dt
    for k, start in ((1500, 1.0), (1000, 1.0), (950, 1.0), (901, 1.0), (900, 1.0), (899, 1.0)):
        y1 = np.zeros_like(t)
        y1[k] = 10.0
        yq, yq2 = yq_maxima(_wheel_record(t, y1), v, start)
        assert yq == (10.0 if k >= 1000 else 0.0)
        # the windows ending at samples 1000.. hold samples 901.. (100 each)
        assert yq2 == pytest.approx(0.1 if k >= 901 else 0.0, abs=1e-15), (k, yq2)
    coarse = np.arange(0, 3.0, 2.0 / v / (YQ_MIN_SAMPLES - 1))
    with pytest.raises(ParameterError, match="record every step at a smaller H") as e:
        yq_maxima(_wheel_record(coarse, np.zeros_like(coarse)), v, 1.0)
    assert e.value.name == "H"
    fine = np.arange(0, 3.0, 2.0 / v / (YQ_MIN_SAMPLES + 1))
    assert yq_maxima(_wheel_record(fine, np.zeros_like(fine)), v, 1.0) == (0.0, 0.0)

"""The motion classifier (railfmu.classify) on synthetic signals whose nature is known in closed
form or from the theory of the system that produced them: a decaying sine (stable), a pure limit
cycle (van der Pol, and a sine pair), period-2 and period-3 orbits, the Lorenz attractor
(chaotic: irregular), a quasi-periodic signal, and edge cases; and every decision threshold with a
signal built to lie just inside it and one just outside."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from railfmu.analyses.classify import (MAX_PERIOD, classify_motion, classify_vehicle, cycle_amplitudes,
                              envelope_fit, poincare_section, upward_crossings)

# The thresholds as railfmu.classify's docstring and README.md ("Stability analysis") document and
# justify them, written out here rather than imported, so that changing a constant in the module
# fails these tests until its documentation (and this table) follow.
SECTION_SPREAD = 0.02      # between the sampled periodic orbits' 0.0005-0.0014 and chaos' 0.05-0.17
DECAY_FRACTION = 0.10      # a 10 % envelope change across the window counts as decay
DECAY_R2 = 0.9             # ... if the exponential fit explains 90 % of the amplitudes' variance
MIN_CYCLES = 4             # complete cycles needed to judge an oscillation
TRANSIENT_FRACTION = 0.25  # the last third's amplitude differs from the first third's by 25 %: not settled
VEHICLE_FLOOR = 1e-6       # m: the paper's stated accuracy, 0.001 mm

F = 2.2                      # Hz, the paper's snaking frequency
W = 2 * np.pi * F
T = np.arange(0.0, 10.0, 0.01)   # the sweep's window: 10 s sampled at 100 Hz


def test_upward_crossings_of_a_sine_are_exact_to_interpolation():
    _, _, tc = upward_crossings(T, np.sin(W * T + 0.3))
    expected = (np.arange(1, 30) - 0.3 / (2 * np.pi)) / F
    expected = expected[(expected > T[0]) & (expected < T[-1])]
    assert len(tc) == len(expected)
    assert np.max(np.abs(tc - expected)) < 1e-4       # s; linear interpolation of a sine at 100 Hz


def test_envelope_fit_recovers_the_decay_rate():
    tm, amp = cycle_amplitudes(T, np.exp(-0.07 * T) * np.sin(W * T))
    sigma, r2 = envelope_fit(tm, amp)
    assert sigma == pytest.approx(-0.07, abs=2e-3)
    assert r2 > 0.99


@pytest.mark.parametrize("sigma", [-0.5, -0.05, -0.02])
def test_decaying_sine_is_stable(sigma):
    m = classify_motion(T, np.exp(sigma * T) * np.sin(W * T), np.exp(sigma * T) * np.cos(W * T))
    assert m.label == "stable", m.reason
    assert m.envelope_change == pytest.approx(np.expm1(sigma * (T[-1] - T[0])), rel=0.05)


def test_too_slow_a_decay_is_not_called_stable():
    # 0.5 % per window: below DECAY_FRACTION, so not resolved as dying out; a single mode keeps its
    # section, so it is periodic (documented behaviour)
    m = classify_motion(T, np.exp(-0.0005 * T) * np.sin(W * T), np.exp(-0.0005 * T) * np.cos(W * T))
    assert abs(m.envelope_change) < DECAY_FRACTION
    assert m.label == "periodic"


def test_growing_sine_is_transient_and_not_steady():
    m = classify_motion(T, np.exp(0.05 * T) * np.sin(W * T), np.exp(0.05 * T) * np.cos(W * T))
    assert m.label == "transient", m.reason
    assert not m.steady and m.envelope_change > DECAY_FRACTION


def test_pure_sine_pair_is_periodic_with_period_one():
    m = classify_motion(T, np.sin(W * T), np.cos(W * T))
    assert m.label == "periodic" and m.section_period == 1
    assert m.section_spread < 1e-3
    assert m.mean_frequency == pytest.approx(F, rel=1e-4)


def test_van_der_pol_limit_cycle_is_periodic():
    """The van der Pol oscillator (mu = 1) has a unique attracting limit cycle (Lienard)."""
    t = np.arange(0.0, 300.0, 0.01)
    sol = solve_ivp(lambda _, z: [z[1], (1 - z[0] ** 2) * z[1] - z[0]], (t[0], t[-1]), [0.1, 0.0],
                    t_eval=t, rtol=1e-10, atol=1e-12)
    m = sol.t >= 200.0          # the transient has died: ~15 periods of 6.66 s in the window
    res = classify_motion(sol.t[m], sol.y[0][m], sol.y[1][m])
    assert res.label == "periodic", res.reason
    assert res.section_period == 1 and res.steady
    assert res.amplitude == pytest.approx(2.0, abs=0.02)    # the known amplitude of the mu = 1 cycle


@pytest.mark.parametrize("n", [2, 3])
def test_period_n_orbit_is_periodic_with_period_n(n):
    # y carries a subharmonic 1/n of the trigger's frequency: the section repeats every n crossings
    t = np.arange(0.0, 20.0, 0.01)
    m = classify_motion(t, np.sin(W * t), np.cos(W * t) + 0.4 * np.cos(W * t / n + 0.5))
    assert m.label == "periodic" and m.section_period == n, m.reason


def _lorenz(t_end: float = 250.0, dt: float = 0.005, transient: float = 50.0):
    """The Lorenz system (10, 28, 8/3) from (1, 1, 1) by classical RK4 with a fixed step, in plain
    Python floats: only +, - and * of IEEE doubles, each correctly rounded, so the trajectory is the
    same bit for bit on every x86-64 machine (an adaptive solver through numpy is not: its SIMD
    kernels and libm differ between CPUs, and chaos amplifies the last bit within the run).
    Returns (t, (x, y, z)) after the transient."""
    x, y, z = 1.0, 1.0, 1.0
    n = int(round(t_end / dt))
    h2, h6, beta = 0.5 * dt, dt / 6.0, 8.0 / 3.0
    out = [(0.0, 0.0, 0.0)] * n

    def f(x, y, z):
        return 10.0 * (y - x), x * (28.0 - z) - y, x * y - beta * z

    for k in range(n):
        out[k] = (x, y, z)
        k1 = f(x, y, z)
        k2 = f(x + h2 * k1[0], y + h2 * k1[1], z + h2 * k1[2])
        k3 = f(x + h2 * k2[0], y + h2 * k2[1], z + h2 * k2[2])
        k4 = f(x + dt * k3[0], y + dt * k3[1], z + dt * k3[2])
        x += h6 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        y += h6 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        z += h6 * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
    t = np.arange(n) * dt
    m = t >= transient
    return t[m], np.array(out).T[:, m]


def test_lorenz_trajectory_is_bit_reproducible():
    """The data of the chaos test must not depend on the machine: two integrations agree to the bit,
    and the attractor is the known one (x and y change sign, z stays within (0, 50))."""
    t, a = _lorenz(60.0)
    _, b = _lorenz(60.0)
    assert np.array_equal(a, b)
    x, y, z = a
    assert x.min() < -10 < 10 < x.max() and y.min() < -10 < 10 < y.max()
    assert 0 < z.min() and z.max() < 50


def test_lorenz_attractor_is_irregular():
    """The Lorenz system (10, 28, 8/3) is chaotic: no section of its attractor repeats. Sections
    that cut the attractor transversally (z through its mean, y through 0) spread over a large part
    of the observed coordinate's range, 0.17-0.52 for this trajectory, far from the 0.02 of a
    sampled periodic orbit: the assertion's 0.1 is a property of chaos, not of the threshold."""
    t, (x, y, z) = _lorenz()
    for trigger, observed, level in ((z, x, None), (z, y, None), (y, x, 0.0)):
        m = classify_motion(t, trigger, observed, level=level)
        assert m.label == "irregular", m.reason
        assert m.section_spread > 0.1, m.reason


def test_quasi_periodic_signal_counts_as_irregular():
    # two incommensurate frequencies: not periodic; the section cannot tell it from chaos (documented)
    t = np.arange(0.0, 40.0, 0.01)
    m = classify_motion(t, np.sin(W * t), np.cos(W * t) + 0.3 * np.cos(np.sqrt(2) * W * t))
    assert m.label == "irregular"


def test_small_noise_keeps_a_limit_cycle_periodic():
    rng = np.random.default_rng(1)
    m = classify_motion(T, np.sin(W * T), np.cos(W * T) + 0.002 * rng.standard_normal(len(T)))
    assert m.label == "periodic"


def test_floor_counts_tiny_non_growing_motion_as_died_out_but_not_growing_motion():
    x, y = 1e-9 * np.sin(W * T), 1e-9 * np.cos(W * T)
    assert classify_motion(T, x, y, floor=1e-6).label == "stable"
    g = np.exp(0.05 * T)
    assert classify_motion(T, g * x, g * y, floor=1e-6).label == "transient"


def test_no_oscillation_is_stable():
    assert classify_motion(T, np.zeros_like(T)).label == "stable"
    assert classify_motion(T, 1e-3 * np.exp(-T)).label == "stable"


def test_poincare_section_values():
    P = poincare_section(T, np.sin(W * T), 2.0 + np.cos(W * T))
    # y at the upward crossings of sin is 2 + cos(0); linear interpolation of the cosine near its
    # crest errs by at most (w dt)^2 / 8 of the amplitude
    assert np.allclose(P, 3.0, atol=(W * 0.01) ** 2 / 8)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="equal length"):
        classify_motion(T, T[:-1])
    with pytest.raises(ValueError, match="increasing"):
        classify_motion(T[::-1], T)
    with pytest.raises(ValueError, match="non-finite"):
        classify_motion(T, np.full_like(T, np.nan))
    with pytest.raises(ValueError, match="needs y"):
        classify_motion(T, np.sin(W * T))


# ---- each threshold with a case just inside and one just outside it ----
# Signals at F2 = 2 Hz sampled at 100 Hz, built so that what the classifier measures is known in
# closed form: the upward crossings of x fall midway between two samples (so each is interpolated
# at the same fraction 0.5) and the crests fall on samples (so each cycle's sampled amplitude is
# exact).

F2 = 2.0
DT = 0.01


def _t(duration: float) -> np.ndarray:
    return np.arange(int(round(duration / DT))) * DT


def _crossings(t: np.ndarray) -> np.ndarray:
    """Upward crossing times of sin(2 pi F2 (t - DT/2)) inside the window."""
    tc = DT / 2 + np.arange(0, int(t[-1] * F2) + 1) / F2
    return tc[tc < t[-1]]


def _section_case(eps: float):
    """x = sin(2 pi F2 (t - DT/2)) over 10 s; y = x plus, at the k-th upward crossing of x, a
    narrow bump eps g_k cos^2(pi s / 0.2) (|s| < 0.1 s, clear of the crests at +-0.125 s), g_k a
    fixed sequence in [-1, 1]. The section is then P_k = eps g_k beta (beta = the bump at the
    half-sample +-DT/2, where the section interpolates y), the range of y is 2 (the crests of x),
    and the lag-n spread is eps beta rms(g_k+n - g_k) / 2 for every n."""
    t = _t(10.0)
    x = np.sin(2 * np.pi * F2 * (t - DT / 2))
    tc = _crossings(t)
    g = np.array([(k * k * 7 % 19) / 9.0 - 1.0 for k in range(len(tc))])
    h = np.zeros_like(t)
    for gk, c in zip(g, tc):
        s = t - c
        h += np.where(np.abs(s) < 0.1, gk * np.cos(np.pi * s / 0.2) ** 2, 0.0)
    beta = np.cos(np.pi * (DT / 2) / 0.2) ** 2
    spreads = np.array([np.sqrt(np.mean((g[n:] - g[:-n]) ** 2)) for n in range(1, MAX_PERIOD + 1)]) * eps * beta / 2
    return t, x, x + eps * h, spreads


@pytest.mark.parametrize("factor", [0.8, 1.25])
def test_section_spread_threshold(factor):
    """The section's spread, built in closed form, at 0.8 and 1.25 times SECTION_SPREAD: periodic
    inside (with the period and spread of the construction), irregular outside."""
    _, _, _, unit = _section_case(1.0)
    eps = factor * SECTION_SPREAD / unit.min()
    t, x, y, spreads = _section_case(eps)
    m = classify_motion(t, x, y)
    if factor < 1:
        n = int(np.nonzero(spreads <= SECTION_SPREAD)[0][0])
        assert m.label == "periodic" and m.section_period == n + 1, m.reason
        assert m.section_spread == pytest.approx(spreads[n], rel=1e-9)
    else:
        assert m.label == "irregular", m.reason
        assert m.section_spread == pytest.approx(spreads.min(), rel=1e-9)


def _decaying(change: float, duration: float = 10.0, amplitudes=None):
    """x = A(t) sin(2 pi F2 (t - DT/2)) and y = A(t) cos(...): the envelope exp(sigma t) with
    exp(sigma T_w) - 1 = change over the window T_w, times per-cycle factors `amplitudes` (changed
    at the upward crossings, where x = 0, so x stays continuous)."""
    t = _t(duration)
    sigma = np.log1p(change) / (t[-1] - t[0])
    A = np.exp(sigma * t)
    if amplitudes is not None:
        k = np.searchsorted(_crossings(t), t, side="right")       # cycle index of every sample
        A = A * np.asarray(amplitudes)[np.clip(k - 1, 0, len(amplitudes) - 1)]
    ph = 2 * np.pi * F2 * (t - DT / 2)
    return t, A * np.sin(ph), A * np.cos(ph)


@pytest.mark.parametrize("change", [-0.08, -0.12])
def test_decay_fraction_threshold(change):
    """An exponential envelope falling by 8 % across the window is not yet resolved as dying out
    (a steady, periodic single mode); one falling by 12 % is stable. The sampled crests are
    exact, so the fitted change is the constructed one."""
    t, x, y = _decaying(change)
    m = classify_motion(t, x, y)
    assert m.envelope_change == pytest.approx(change, rel=1e-6)
    assert m.label == ("stable" if change <= -DECAY_FRACTION else "periodic"), m.reason
    assert m.steady == (abs(change) < DECAY_FRACTION)


@pytest.mark.parametrize("r2", [0.88, 0.92])
def test_decay_r2_threshold(r2):
    """A decay of 30 % across the window whose cycle amplitudes scatter about the exponential so
    that the fit explains 88 % or 92 % of their variance (R^2 of ln amplitude against the cycle
    mid times, computed here as the squared correlation): stable only at 92 %."""
    from scipy.optimize import brentq
    t0 = _t(10.0)
    tc = _crossings(t0)
    tm = 0.5 * (tc[:-1] + tc[1:])
    sigma = np.log1p(-0.3) / (t0[-1] - t0[0])
    crest = tc[:-1] + 0.125                                          # where each cycle's amplitude is sampled
    d = np.array([(k * 5 % 7) / 3.0 - 1.0 for k in range(len(tm))])  # a fixed scatter pattern

    def r2_of(eta):
        return np.corrcoef(tm, sigma * crest + eta * d)[0, 1] ** 2 - r2
    eta = brentq(r2_of, 0.0, 1.0)
    t, x, y = _decaying(-0.3, amplitudes=np.exp(eta * d))
    m = classify_motion(t, x, y)
    assert m.envelope_r2 == pytest.approx(r2, rel=1e-9)
    assert (m.label == "stable") == (r2 >= DECAY_R2), m.reason


@pytest.mark.parametrize("duration, cycles", [(1.6, 3), (2.1, 4)])
def test_min_cycles_threshold(duration, cycles):
    """A steady sine with 3 complete cycles in the window is no sustained oscillation; with 4 it
    is one (periodic)."""
    t, x, y = _decaying(0.0, duration)
    m = classify_motion(t, x, y)
    assert m.n_cycles == cycles
    assert m.label == ("stable" if cycles < MIN_CYCLES else "periodic"), m.reason


@pytest.mark.parametrize("factor", [0.9, 1.1])
def test_vehicle_floor_threshold(factor):
    """classify_vehicle counts a steady snaking of 0.9 times VEHICLE_FLOOR (the paper's 0.001 mm)
    as died out, and one of 1.1 times as a motion (periodic)."""
    t, x, y = _decaying(0.0, 12.0)
    res = np.zeros(len(t), dtype=[("time", float), ("q[1]", float), ("q[19]", float)])
    res["time"], res["q[1]"], res["q[19]"] = t, factor * VEHICLE_FLOOR * x, factor * VEHICLE_FLOOR * y
    m = classify_vehicle(res)
    assert m.amplitude == pytest.approx(factor * VEHICLE_FLOOR, rel=1e-12)
    assert m.label == ("stable" if factor < 1 else "periodic"), m.reason


@pytest.mark.parametrize("change", [0.08, 0.12])
def test_growth_threshold(change):
    """An exponential envelope growing by 8 % across the window counts as settled (periodic, its
    end ratio 1.08^(2/3) far from the 25 % threshold); one growing by 12 % is transient."""
    t, x, y = _decaying(change)
    m = classify_motion(t, x, y)
    assert m.envelope_change == pytest.approx(change, rel=1e-6) and m.envelope_r2 > 0.999
    assert abs(m.end_ratio - 1) < TRANSIENT_FRACTION
    assert m.label == ("transient" if change >= DECAY_FRACTION else "periodic"), m.reason


@pytest.mark.parametrize("drop", [0.22, 0.28])
def test_end_ratio_threshold(drop):
    """Two modes dying out do not follow one exponential: here the amplitude holds for the first
    two thirds of the window and then steps down by `drop` (at an upward crossing, so x stays
    continuous). The fit does not explain the step (R^2 < DECAY_R2, so no 'stable'); the end ratio
    is exactly 1 - drop (the crests are sampled): 0.78 is settled enough (periodic or irregular,
    not transient), 0.72 is transient."""
    t = _t(10.0)
    tc = _crossings(t)
    k_step = int(np.searchsorted(tc, t[len(t) - len(t) // 3])) - 1     # the crossing before the last third
    amps = np.where(np.arange(len(tc) + 1) >= k_step, 1.0 - drop, 1.0)
    t, x, y = _decaying(0.0, amplitudes=amps)
    m = classify_motion(t, x, y)
    assert m.end_ratio == pytest.approx(1.0 - drop, rel=1e-12)
    assert m.envelope_r2 < DECAY_R2
    if drop < TRANSIENT_FRACTION:
        assert m.label in ("periodic", "irregular"), m.reason
    else:
        assert m.label == "transient", m.reason


def test_a_chaotic_motion_is_not_transient():
    """The Lorenz attractor's amplitude fluctuates from cycle to cycle but is bounded: over the
    window its thirds reach nearly the same extremes, well inside the end-ratio threshold (on the
    machine-independent trajectory of _lorenz; its label is test_lorenz_attractor_is_irregular's)."""
    t, (x, y, z) = _lorenz()
    for trigger, observed, level in ((z, x, None), (z, y, None), (y, x, 0.0)):
        m = classify_motion(t, trigger, observed, level=level)
        assert abs(m.end_ratio - 1) < 0.5 * TRANSIENT_FRACTION, m.end_ratio

"""Classify a motion as ``stable``, ``transient``, ``periodic`` or ``irregular``.

The classifier looks at one window of a run (by default the sweep's last 10 s) and uses two
quantitative measures, both computed from the *trigger* signal x(t) (for the vehicle: the lateral
displacement q1 of wheelset 1, m) and an *observed* signal y(t) (the body's lateral
displacement q19, m):

1. **Envelope decay.**  The window is cut into cycles at the upward crossings of x through
   ``level`` (0 for the vehicle: the track centre line). Each cycle's amplitude A_k is
   max |x - level| between two crossings; ln A_k is fitted by least squares against the cycle's
   mid time, giving a rate sigma (1/s) and the fit's R^2. The envelope changes across the window
   by the factor exp(sigma T_w).
2. **Poincare section.**  P_k = y(t_k) at the upward crossings t_k of x (linear interpolation
   between samples). A motion of period n (n crossings per period) repeats its section every n
   points, so its lag-n spread s_n = rms(P_{k+n} - P_k) / (max y - min y) vanishes. The period
   is the smallest n = 1..MAX_PERIOD with s_n <= SECTION_SPREAD and the section spread is that
   s_n; when there is none, the smallest s_n and its n are reported.
3. **End ratio.**  R = max |x - level| over the last third of the window divided by the same over
   the first third: a model-free measure of whether the amplitude has settled, which also holds
   when the cycle amplitudes follow no exponential (two beating modes dying out).

The decision, in this order:

- fewer than MIN_CYCLES cycles in the window: no sustained oscillation -> ``stable``;
- the envelope fit explains the amplitudes (R^2 >= DECAY_R2) and falls across the window by at
  least DECAY_FRACTION (exp(sigma T_w) <= 1 - DECAY_FRACTION) -> ``stable`` (the snaking dies out);
- the amplitude is below ``floor`` and not growing by DECAY_FRACTION -> ``stable`` (died out below
  the model's accuracy; the vehicle uses 1e-6 m, the paper's stated accuracy of 0.001 mm);
- the envelope fit explains the amplitudes (R^2 >= DECAY_R2) and grows across the window by at
  least DECAY_FRACTION, or the end ratio R differs from 1 by at least TRANSIENT_FRACTION ->
  ``transient`` (not settled: a longer run is needed to say what the motion becomes);
- section spread <= SECTION_SPREAD -> ``periodic`` (period ``section_period`` crossings);
- otherwise ``irregular`` (chaotic, or quasi-periodic: the section does not tell them apart).

The thresholds, and the measurements on the vehicle FMU that place them: README.md, "Stability
analysis".
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

#: at least this many complete cycles of x in the window to judge an oscillation
MIN_CYCLES = 4
#: "stable" needs the fitted envelope to fall by at least this fraction across the window
DECAY_FRACTION = 0.10
#: ... and the exponential fit of the cycle amplitudes to explain this much of their variance
DECAY_R2 = 0.9
#: "periodic" when the lag-n section spread (relative to the range of y) is at most this
SECTION_SPREAD = 0.02
#: longest period looked for, in crossings
MAX_PERIOD = 8
#: "transient" when the amplitude of the window's last third differs from its first third's by at
#: least this fraction (either way)
TRANSIENT_FRACTION = 0.25
#: amplitude below which the vehicle's snaking counts as died out: 0.001 mm, the accuracy the
#: paper states for its numerical settings (m)
VEHICLE_FLOOR = 1e-6

LABELS = ("stable", "transient", "periodic", "irregular")


@dataclass(frozen=True)
class Motion:
    """Result of :func:`classify_motion`. Units follow the inputs (t in s, x and y in m)."""
    label: str               #: 'stable', 'transient', 'periodic' or 'irregular'
    reason: str              #: which rule decided, with its numbers
    n_cycles: int            #: complete cycles of x in the window
    amplitude: float         #: max |x - level| in the window
    envelope_rate: float     #: sigma, 1/s (nan with fewer than 3 cycles)
    envelope_r2: float       #: R^2 of the exponential envelope fit (nan if undefined)
    envelope_change: float   #: exp(sigma T_w) - 1, the relative envelope change across the window
    steady: bool             #: |envelope change| < DECAY_FRACTION (quasi-steady amplitude)
    section_spread: float    #: s_n at the section period (nan with too few crossings)
    section_period: int      #: smallest n with s_n <= SECTION_SPREAD, else argmin (0 if undefined)
    mean_frequency: float    #: crossings per unit time over the window, Hz (nan if < 2)
    end_ratio: float = float("nan")  #: R, amplitude of the last third over the first third (nan if undefined)

    def as_dict(self) -> dict:
        return asdict(self)


def upward_crossings(t: np.ndarray, x: np.ndarray, level: float = 0.0):
    """Upward crossings of x through `level`: (index i, fraction f, time) with the crossing
    between samples i and i+1 at t_i + f (t_{i+1} - t_i), found by linear interpolation."""
    t = np.asarray(t, float)
    d = np.asarray(x, float) - level
    i = np.nonzero((d[:-1] < 0.0) & (d[1:] >= 0.0))[0]
    f = -d[i] / (d[i + 1] - d[i])
    return i, f, t[i] + f * (t[i + 1] - t[i])


def poincare_section(t: np.ndarray, x: np.ndarray, y: np.ndarray, level: float = 0.0) -> np.ndarray:
    """Values of y at the upward crossings of x through `level` (linear interpolation)."""
    y = np.asarray(y, float)
    i, f, _ = upward_crossings(t, x, level)
    return y[i] + f * (y[i + 1] - y[i])


def cycle_amplitudes(t: np.ndarray, x: np.ndarray, level: float = 0.0):
    """(mid times, amplitudes) of the complete cycles of x between successive upward crossings;
    the amplitude is max |x - level| within the cycle."""
    t = np.asarray(t, float)
    d = np.abs(np.asarray(x, float) - level)
    i, _, tc = upward_crossings(t, x, level)
    amp = np.array([d[a + 1:b + 1].max() for a, b in zip(i[:-1], i[1:])])
    return 0.5 * (tc[:-1] + tc[1:]), amp


def envelope_fit(tm: np.ndarray, amp: np.ndarray):
    """Least-squares fit ln amp = a + sigma t: returns (sigma, R^2); nan with < 3 points or
    non-positive amplitudes. R^2 is 1 for an exact exponential, nan for a constant one."""
    tm, amp = np.asarray(tm, float), np.asarray(amp, float)
    if len(amp) < 3 or np.any(amp <= 0):
        return float("nan"), float("nan")
    la = np.log(amp)
    A = np.column_stack([np.ones_like(tm), tm - tm.mean()])
    coef, *_ = np.linalg.lstsq(A, la, rcond=None)
    ss_tot = float(np.sum((la - la.mean()) ** 2))
    ss_res = float(np.sum((la - A @ coef) ** 2))
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else float("nan")
    return float(coef[1]), r2


def section_spreads(P: np.ndarray, scale: float, max_period: int = MAX_PERIOD) -> np.ndarray:
    """s_n = rms(P[k+n] - P[k]) / scale for n = 1..max_period (entry n-1); nan where fewer than
    n + 3 points are available. A zero scale (constant y) gives 0."""
    P = np.asarray(P, float)
    s = np.full(max_period, np.nan)
    for n in range(1, max_period + 1):
        if len(P) >= n + 3:
            r = float(np.sqrt(np.mean((P[n:] - P[:-n]) ** 2)))
            s[n - 1] = r / scale if scale > 0 else 0.0
    return s


def section_period(spreads: np.ndarray, threshold: float = SECTION_SPREAD):
    """(spread, period) of a section: the smallest lag n whose spread is within `threshold`
    (a period-3 orbit is also period 6: it reports 3), else the lag of the smallest spread;
    (nan, 0) when no lag could be evaluated."""
    s = np.asarray(spreads, float)
    if not np.any(np.isfinite(s)):
        return float("nan"), 0
    ok = np.nonzero(s <= threshold)[0]
    n = int(ok[0]) if len(ok) else int(np.nanargmin(s))
    return float(s[n]), n + 1


def classify_motion(t: np.ndarray, x: np.ndarray, y: np.ndarray | None = None, level: float | None = 0.0,
                    floor: float = 0.0) -> Motion:
    """Classify the motion in the window given by the samples (t, x, y): see the module docstring.

    t: times (s), strictly increasing. x: trigger signal (for the vehicle q1, m). y: observed
    signal of the Poincare section (for the vehicle q19, m); it may be omitted only for a motion
    that turns out stable (ValueError otherwise). level: crossing level of x (None: the window
    mean of x).
    floor: amplitude of x below which a non-growing oscillation counts as died out (units of x).
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if t.ndim != 1 or x.shape != t.shape:
        raise ValueError(f"t and x must be 1-D of equal length (got {t.shape} and {x.shape})")
    if len(t) < 3 or not np.all(np.diff(t) > 0):
        raise ValueError("t must hold at least 3 strictly increasing times")
    if not (np.all(np.isfinite(x))):
        raise ValueError("x contains non-finite values")
    if y is not None:
        y = np.asarray(y, float)
        if y.shape != t.shape:
            raise ValueError(f"y must have the shape of t (got {y.shape} and {t.shape})")
    lev = float(np.mean(x)) if level is None else float(level)
    amplitude = float(np.max(np.abs(x - lev)))
    tm, amp = cycle_amplitudes(t, x, lev)
    n_cycles = len(amp)
    _, _, tc = upward_crossings(t, x, lev)
    mean_f = (len(tc) - 1) / (tc[-1] - tc[0]) if len(tc) >= 2 else float("nan")
    sigma, r2 = envelope_fit(tm, amp)
    T_w = float(t[-1] - t[0])
    change = float(np.expm1(sigma * T_w)) if np.isfinite(sigma) else float("nan")
    steady = bool(np.isfinite(change) and abs(change) < DECAY_FRACTION)
    if y is not None and len(tc) >= 4:
        spread, period = section_period(section_spreads(poincare_section(t, x, y, lev), float(np.ptp(y))))
    else:
        spread, period = float("nan"), 0

    third = len(x) // 3
    a_first = float(np.max(np.abs(x[:third] - lev))) if third else 0.0
    a_last = float(np.max(np.abs(x[-third:] - lev))) if third else 0.0
    end_ratio = a_last / a_first if a_first > 0 else float("nan")

    def result(label: str, reason: str) -> Motion:
        return Motion(label, reason, n_cycles, amplitude, sigma, r2, change, steady, spread, period, mean_f,
                      end_ratio)

    if n_cycles < MIN_CYCLES:
        return result("stable", f"{n_cycles} complete cycles (< {MIN_CYCLES}): no sustained oscillation")
    if np.isfinite(r2) and r2 >= DECAY_R2 and change <= -DECAY_FRACTION:
        return result("stable", f"envelope decays {-change:.1%} across the window (R^2 {r2:.3f})")
    if amplitude < floor and not (change >= DECAY_FRACTION):
        return result("stable", f"amplitude {amplitude:.3g} below the floor {floor:.3g} and not growing")
    if np.isfinite(r2) and r2 >= DECAY_R2 and change >= DECAY_FRACTION:
        return result("transient", f"envelope grows {change:.1%} across the window (R^2 {r2:.3f})")
    if np.isfinite(end_ratio) and abs(end_ratio - 1.0) >= TRANSIENT_FRACTION:
        return result("transient", f"amplitude of the last third {end_ratio:.3f} times the first third's")
    if y is None:
        raise ValueError("an oscillation that does not die out needs y for the Poincare section")
    if np.isfinite(spread) and spread <= SECTION_SPREAD:
        return result("periodic", f"section spread {spread:.4f} <= {SECTION_SPREAD} at period {period}")
    return result("irregular", f"section spread {spread:.4f} > {SECTION_SPREAD} for periods 1..{MAX_PERIOD}")


def classify_vehicle(res: np.ndarray, window: float = 10.0) -> Motion:
    """Classify the last `window` s of a vehicle run (structured array with 'time', 'q[1]',
    'q[19]'): trigger q1 at level 0, section on q19, floor VEHICLE_FLOOR."""
    t = res["time"]
    m = t >= t[-1] - window
    return classify_motion(t[m], res["q[1]"][m], res["q[19]"][m], level=0.0, floor=VEHICLE_FLOOR)

"""What is measured on a vehicle run: the dominant frequency and the summary of a single run, the
metrics of a window (one row of a sweep or a continuation), the hunting criterion and the EN
14363-style instability indicator. Times in s, lengths in m, forces in N; the row columns carry
their units in their names (mm, Hz, kN, s), speeds in km/h.

EN 14363-style instability indicator
    Per wheelset, the sum of guiding forces sum Y (the FMU output ``wheelset[j].railFy``),
    band-passed to f0 +- 2 Hz around the hunting frequency f0, as an rms over a window sliding
    along the track; its limit is (10 + 2 Q0 / 3) / 2 kN with 2 Q0 the static axle load in kN.
    See README.md, "Stability analysis" for the window (100 m, step 10 m) and what of it is verified.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Mapping

import numpy as np

from ..core.fmu import WHEELSETS, start_values
from ..core.units import KMH
from ..core.validation import check_start_values, positive
from .classify import classify_vehicle, upward_crossings

#: hunting: a wheelset's lateral amplitude over the last HUNTING_TAIL s of the window reaches this
#: fraction of the flange clearance d (the motion "exhausts the clearance", as the TSI defines
#: instability; README.md, "Stability analysis", gives the amplitudes that place it)
HUNTING_FRACTION = 0.9
#: ... so that a hunting motion collapsing early in the window does not count (s; at least two
#: cycles of the slowest hunting the model shows)
HUNTING_TAIL = 2.0

#: band half-width around the hunting frequency (Hz), and the sliding window and its step along
#: the track (m); see README.md, "Stability analysis"
EN_BAND_HZ = 2.0
EN_WINDOW_M = 100.0
EN_STEP_M = 10.0

#: the outputs window_metrics reads (what a sweep case and a continuation record)
RECORD = (["q[1]", "q[2]", "q[3]", "q[5]", "q[7]", "q[19]", "q[23]"]
          + [f"wheelset[{j}].P_h{s}" for j in WHEELSETS for s in (1, 2)]
          + [f"wheelset[{j}].railFy" for j in WHEELSETS])

#: columns every sweep and continuation row has, after the case identity columns
METRICS = [
    ("speed_kmh", float),           # service speed, km/h
    ("max_abs_q1_mm", float),       # max |q1| over the window, mm
    ("rms_q1_mm", float),           # rms of q1 over the window, mm
    ("flange_contact", bool),       # any flange force non-zero in the window
    ("frequency_hz", float),        # dominant frequency of q1 over the window (spectral peak), Hz
    ("motion", "U9"),               # stable / transient / periodic / irregular (railfmu.analyses.classify)
    ("crossing_frequency_hz", float),  # mean snaking frequency: upward zero crossings of q1 per s
    ("envelope_change", float),     # relative change of the q1 envelope across the window
    ("steady", bool),               # |envelope_change| < 10 %
    ("section_spread", float),      # Poincare section spread of q19 at the section period
    ("section_period", int),        # period of the section, in crossings
    ("max_abs_q1_run_mm", float),   # max |q1| over the whole run, mm
    ("max_abs_q19_mm", float),      # max |q19| (body lateral) over the window, mm
    ("max_abs_u_mm", float),        # max |u_j| over the four wheelsets over the window, mm
    ("frequency_u_hz", float),      # crossing frequency of the wheelset with the largest |u_j|, Hz
    ("flange_wheelsets", "U4"),     # the wheelsets with flange contact in the window, e.g. '34'
    ("first_flange_s", float),      # time of the first flange contact in the run, s (nan: none)
    ("hunting", bool),              # some |u_j| reaches HUNTING_FRACTION d in the last HUNTING_TAIL s
    ("sigmaY_rms_kN", float),       # EN 14363-style indicator: max sliding rms of sum Y, kN
    ("sigmaY_limit_kN", float),     # its limit (10 + 2Q0/3)/2, kN
    ("en14363_exceeded", bool),     # indicator above its limit
]

#: extra columns of a run on irregular track, over the window (railfmu.analyses.assessment.track_summary)
TRACK_METRICS = [
    ("Wz_lateral", float),          # Sperling ride index, body lateral: worst of centre and over the trucks
    ("Wz_vertical", float),         # the same, vertical
    ("max_YQ", float),              # largest Y/Q of any wheel
    ("max_YQ_2m_mean", float),      # largest Y/Q as a sliding mean over 2 m of track
    ("max_abs_body_lateral_acc_ms2", float),   # body centre, m/s^2
    ("max_abs_body_vertical_acc_ms2", float),  # body centre, m/s^2
]


def metrics_dtype(track: bool = False) -> list:
    """numpy dtype (list of (name, type)) of the per-run metrics (with `track`: of a run on
    irregular track)."""
    return list(METRICS) + (list(TRACK_METRICS) if track else [])


# ------------------------------------------------------------------------------------------------
# single runs


def dominant_frequency(t: np.ndarray, x: np.ndarray) -> float:
    """Frequency (Hz) of the largest peak of the Hann-windowed spectrum of x(t), refined by
    parabolic interpolation of the log magnitude; 0.0 for a signal without oscillation.
    t must be uniformly spaced."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if len(t) < 8:
        return 0.0
    dt = (t[-1] - t[0]) / (len(t) - 1)
    y = (x - x.mean()) * np.hanning(len(x))
    if not np.any(y):
        return 0.0
    nfft = 1 << int(np.ceil(np.log2(len(y) * 4)))   # zero padding for a finer grid
    S = np.abs(np.fft.rfft(y, nfft))
    f = np.fft.rfftfreq(nfft, dt)
    k = int(np.argmax(S[1:]) + 1)
    if 1 <= k < len(S) - 1 and S[k - 1] > 0 and S[k + 1] > 0:
        a, b, c = np.log(S[k - 1]), np.log(S[k]), np.log(S[k + 1])
        den = a - 2 * b + c
        delta = 0.5 * (a - c) / den if den != 0 else 0.0
        return float((k + delta) * (f[1] - f[0]))
    return float(f[k])


def flange_contact(res: np.ndarray, t_from: float = -np.inf) -> bool:
    """True if any recorded flange force is non-zero at or after t_from (s)."""
    m = res["time"] >= t_from
    for j in WHEELSETS:
        for side in (1, 2):
            name = f"wheelset[{j}].P_h{side}"
            if name in res.dtype.names and np.any(res[name][m] > 0):
                return True
    return False


def summarize(res: np.ndarray, window: float = 10.0) -> dict:
    """Summary of a run: max |q1| over the whole run (m), and over the last `window` s the
    max and rms of q1 (m), flange contact, and the dominant snaking frequency of q1 (Hz)."""
    t, q1 = res["time"], res["q[1]"]
    m = t >= t[-1] - window
    return dict(
        max_abs_q1=float(np.max(np.abs(q1))),
        max_abs_q1_window=float(np.max(np.abs(q1[m]))),
        rms_q1_window=float(np.sqrt(np.mean(q1[m] ** 2))),
        flange_contact=flange_contact(res),
        flange_contact_window=flange_contact(res, t[-1] - window),
        frequency_hz=dominant_frequency(t[m], q1[m]),
        window_s=float(min(window, t[-1] - t[0])),
    )


# ------------------------------------------------------------------------------------------------
# EN 14363-style instability indicator


def static_axle_load(overrides: Mapping[str, float] | None = None, fmu: Path | str | None = None) -> float:
    """2 Q0, the static axle load (N): twice the static wheel load of eq. (15),
    (0.25 M_b + 0.5 M_f + M_w) g, with the model description's parameters and overrides."""
    p = start_values(fmu)
    p.update(check_start_values(dict(overrides or {}), fmu))
    return (0.25 * p["M_b"] + 0.5 * p["M_f"] + p["M_w"]) * p["g"]


def sigmaY_limit(axle_load: float) -> float:
    """(sum Y)rms limit (N) for a static axle load 2 Q0 (N): (10 + 2Q0/3) / 2 kN, 2Q0 in kN."""
    positive("axle_load", axle_load, "N")
    return 1e3 * (10.0 + axle_load / 1e3 / 3.0) / 2.0


def butter_bandpass(lo: float, hi: float, fs: float, order: int = 4) -> tuple[np.ndarray, np.ndarray, float]:
    """Digital Butterworth band-pass of `order` (the analogue prototype's order; the filter has
    2 order poles) between lo and hi Hz at the sampling rate fs (Hz), designed as textbooks and
    scipy.signal.butter do: prototype poles -exp(i pi m / (2 order)), m = -order+1, -order+3, ...,
    order-1, band-pass transformation about the pre-warped edges 2 fs tan(pi f / fs), bilinear
    transformation. Returns the second-order sections' numerator (each 1 - z^-2: one zero at z = 1
    and one at z = -1), denominators [1, a1, a2] (one per conjugate pole pair) and the gain k."""
    fs2 = 2.0 * fs
    w_lo, w_hi = fs2 * math.tan(math.pi * lo / fs), fs2 * math.tan(math.pi * hi / fs)
    bw, w0 = w_hi - w_lo, math.sqrt(w_lo * w_hi)
    proto = -np.exp(1j * np.pi * np.arange(-order + 1, order, 2) / (2 * order))
    half = proto * bw / 2
    root = np.sqrt(half ** 2 - w0 ** 2)
    p_analog = np.concatenate([half + root, half - root])
    p_digital = (fs2 + p_analog) / (fs2 - p_analog)
    k = float(np.real(bw ** order * fs2 ** order / np.prod(fs2 - p_analog)))
    upper = p_digital[p_digital.imag > 0]
    den = np.column_stack([np.ones(len(upper)), -2.0 * upper.real, np.abs(upper) ** 2])
    return np.array([1.0, 0.0, -1.0]), den, k


def bandpass_filter(x: np.ndarray, lo: float, hi: float, fs: float, order: int = 4) -> np.ndarray:
    """x filtered causally by butter_bandpass(lo, hi, fs, order), started in the steady state of
    its first sample (as if x had been x[0] for ever: the band-pass then rests at 0). Each section
    y[n] + a1 y[n-1] + a2 y[n-2] = g (x[n] - x[n-2]) is solved as a unit lower-triangular banded
    system (LAPACK dtbtrs: forward substitution, the recursion itself), so that no per-sample
    Python loop runs and scipy.signal, most of a sweep worker's start-up, is not needed."""
    # scipy.linalg (a third of scipy.signal's import time) only when a run is assessed
    from scipy.linalg.lapack import dtbtrs
    num, den, k = butter_bandpass(lo, hi, fs, order)
    y = np.asarray(x, float)
    n = len(y)
    prev = np.full(2, y[0])        # the first section's input before t0: the first sample for ever
    for j, (_, a1, a2) in enumerate(den):
        g = k if j == 0 else 1.0
        xp = np.concatenate([prev, y])
        r = g * (num[0] * xp[2:] + num[1] * xp[1:-1] + num[2] * xp[:-2])
        ab = np.zeros((3, n))
        ab[1, :-1], ab[2, :-2] = a1, a2
        sol, info = dtbtrs(ab, r[:, None], uplo="L", diag="U")
        if info != 0:     # pragma: no cover - a unit-diagonal system is never singular
            raise ArithmeticError(f"dtbtrs info {info}")
        y = sol[:, 0]
        prev = np.zeros(2)         # later sections: input 0 before t0 (the first one's rest)
    return y


def sliding_rms(t: np.ndarray, sumY: np.ndarray, speed: float, f0: float, t_from: float | None = None, *,
                window_m: float = EN_WINDOW_M, step_m: float = EN_STEP_M, band_hz: float = EN_BAND_HZ):
    """Sliding rms of sum Y (N) band-passed to [max(f0 - band, 0.1), f0 + band] Hz (4th-order
    Butterworth, causal, over the whole record: t_from should leave it ~3 / (f0 - band) s to
    settle), in windows of `window_m` travelled at
    `speed` (m/s), stepped by `step_m`, lying within [t_from, t_end]. Returns (window mid
    times (s), rms (N)); empty when no window fits."""
    t = np.asarray(t, float)
    y = np.asarray(sumY, float)
    positive("speed", speed, "m/s")
    dt = (t[-1] - t[0]) / (len(t) - 1)
    fs = 1.0 / dt
    f0 = f0 if (f0 is not None and math.isfinite(f0) and f0 > 0) else 0.0
    lo, hi = max(f0 - band_hz, 0.1), min(f0 + band_hz, 0.45 * fs)
    if len(t) > 30 and hi > lo:
        # causal filtering (the phase does not change an rms): no end effects in the last window,
        # which is the one assessed; started in the steady state of the first sample
        yf = bandpass_filter(y, lo, hi, fs)
    else:
        yf = y - y.mean()
    n_win = max(int(round(window_m / speed / dt)), 1)
    n_step = max(int(round(step_m / speed / dt)), 1)
    start = 0 if t_from is None else int(np.searchsorted(t, t_from))
    c = np.concatenate([[0.0], np.cumsum(yf ** 2)])
    i0 = np.arange(start, len(t) - n_win + 1, n_step)
    rms = np.sqrt((c[i0 + n_win] - c[i0]) / n_win)
    return t[i0] + 0.5 * n_win * dt, rms


def en14363_indicator(res: np.ndarray, speed_kmh: float, f0: float, axle_load: float,
                      t_from: float | None = None) -> dict:
    """EN 14363-style indicator of a vehicle run (structured array with 'time' and
    'wheelset[j].railFy'): the largest sliding rms of sum Y over the four wheelsets (N) from
    t_from on, its limit (N), their ratio and whether it is exceeded."""
    limit = sigmaY_limit(axle_load)
    worst = 0.0
    for j in WHEELSETS:
        name = f"wheelset[{j}].railFy"
        if name not in res.dtype.names:
            raise ValueError(f"the run did not record {name}")
        _, r = sliding_rms(res["time"], res[name], speed_kmh / KMH, f0, t_from)
        if len(r):
            worst = max(worst, float(r.max()))
    return dict(sigmaY_rms=worst, sigmaY_limit=limit, sigmaY_ratio=worst / limit, en14363_exceeded=worst > limit)


# ------------------------------------------------------------------------------------------------
# the metrics of a window


def window_metrics(res: np.ndarray, speed_kmh: float, window: float, axle_load: float, clearance: float) -> dict:
    """The metrics of one run (structured array with 'time' and the RECORD outputs) over its
    last `window` s; axle_load 2Q0 in N, clearance d in m."""
    t = res["time"]
    t_from = t[-1] - window
    m = t >= t_from
    tail = t >= t[-1] - min(HUNTING_TAIL, window)
    q1 = res["q[1]"]
    motion = classify_vehicle(res, window)
    f = dominant_frequency(t[m], q1[m])
    en = en14363_indicator(res, speed_kmh, f, axle_load, t_from)
    u = np.array([np.max(np.abs(res[f"q[{2 * j - 1}]"][m])) for j in WHEELSETS])
    u_tail = np.array([np.max(np.abs(res[f"q[{2 * j - 1}]"][tail])) for j in WHEELSETS])
    jmax = int(np.argmax(u)) + 1
    _, _, tc = upward_crossings(t[m], res[f"q[{2 * jmax - 1}]"][m])
    fu = (len(tc) - 1) / (tc[-1] - tc[0]) if len(tc) >= 2 else float("nan")
    contact = np.zeros(len(t), bool)
    wheelsets = ""
    for j in WHEELSETS:
        cj = (res[f"wheelset[{j}].P_h1"] > 0) | (res[f"wheelset[{j}].P_h2"] > 0)
        contact |= cj
        if np.any(cj[m]):
            wheelsets += str(j)
    first = float(t[np.argmax(contact)]) if np.any(contact) else float("nan")
    return dict(
        speed_kmh=float(speed_kmh),
        max_abs_q1_mm=float(np.max(np.abs(q1[m]))) * 1e3,
        rms_q1_mm=float(np.sqrt(np.mean(q1[m] ** 2))) * 1e3,
        flange_contact=bool(wheelsets),
        frequency_hz=float(f),
        motion=motion.label,
        crossing_frequency_hz=float(motion.mean_frequency),
        envelope_change=float(motion.envelope_change),
        steady=bool(motion.steady),
        section_spread=float(motion.section_spread),
        section_period=int(motion.section_period),
        max_abs_q1_run_mm=float(np.max(np.abs(q1))) * 1e3,
        max_abs_q19_mm=float(np.max(np.abs(res["q[19]"][m]))) * 1e3,
        max_abs_u_mm=float(u.max()) * 1e3,
        frequency_u_hz=float(fu),
        flange_wheelsets=wheelsets,
        first_flange_s=first,
        hunting=bool(u_tail.max() >= HUNTING_FRACTION * clearance),
        sigmaY_rms_kN=en["sigmaY_rms"] / 1e3,
        sigmaY_limit_kN=en["sigmaY_limit"] / 1e3,
        en14363_exceeded=bool(en["en14363_exceeded"]),
    )

"""Bridge crossings as a bridge engineer assesses them: the deck's natural frequencies and the
frequency up to which EN 1991-2 counts deck accelerations, one crossing's summary (deflection,
deck acceleration, wheel loads, Y/Q) and the resonance curve over speeds. SI units; speeds in
km/h where the names say so. Limits and formulas: railfmu.analyses.assessment, docs/references.md."""
from __future__ import annotations

import math
import warnings
from typing import Mapping, Sequence

import numpy as np

from ..core.errors import ParameterError
from ..core.fmu import WHEELSETS
from ..core.units import KMH
from ..cosim.trains import BRIDGE_RECORD, CosimResult, cosimulate, start_values_of
from .assessment import (DECK_LIMIT_BALLASTED, YQ_ACCEPTANCE, bridge_frequencies, deck_acceleration, nadal_limit,
                         yq_maxima)

#: the vehicle outputs a bridge summary reads (wheel loads and forces)
WHEEL_RECORD = [f"wheelset[{j}].{s}" for j in WHEELSETS for s in ("P_1", "P_2", "P_h1", "P_h2", "F_y1", "F_y2")]

#: EN 1991-2 counts deck accelerations up to max(30 Hz, 1.5 n0, n3) (docs/references.md: verify)
EN_MIN_CUTOFF_HZ = 30.0
#: communication steps H per period of the highest deck frequency counted, and per passage of the
#: shortest axle spacing, below which a crossing's peaks are not resolved (README, "Bridges":
#: the measured effect of H)
STEPS_PER_MODE_PERIOD = 10
STEPS_PER_AXLE_PASSAGE = 10


class CoarseStepWarning(UserWarning):
    """The communication step is too coarse for what a crossing's summary reports."""


def coarse_step_reasons(H: float, frequencies: Sequence[float], f_cut: float | None, v: float,
                        wheelset_offsets: Sequence[float]) -> list[str]:
    """Why the communication step H (s) is too coarse for a crossing at v (m/s): the highest deck
    frequency counted (f_cut, or the highest mode when every mode is counted) needs
    STEPS_PER_MODE_PERIOD steps per period; the shortest axle spacing (m) needs
    STEPS_PER_AXLE_PASSAGE steps to pass a point. Empty when H resolves both."""
    out = []
    f = float(f_cut) if f_cut is not None else float(np.max(frequencies))
    if H > 1.0 / (STEPS_PER_MODE_PERIOD * f):
        out.append(f"H = {H:g} s gives {1.0 / (H * f):.3g} steps per period of the {f:.3g} Hz deck frequency counted "
                   f"(at least {STEPS_PER_MODE_PERIOD}: H <= {1.0 / (STEPS_PER_MODE_PERIOD * f):.3g} s)")
    gaps = np.abs(np.diff(np.sort(np.asarray(wheelset_offsets, float))))
    gaps = gaps[gaps > 0]
    if v > 0 and len(gaps):
        g = float(gaps.min())
        if H > g / v / STEPS_PER_AXLE_PASSAGE:
            out.append(f"H = {H:g} s gives {g / v / H:.3g} steps while the axles {g:g} m apart pass a point at "
                       f"{v * KMH:g} km/h (at least {STEPS_PER_AXLE_PASSAGE}: H <= {g / v / STEPS_PER_AXLE_PASSAGE:.3g} s)")
    return out


def deck_frequencies(bridge: Mapping[str, float] | None = None) -> np.ndarray:
    """Natural frequencies (Hz) of the Bridge FMU's vertical modes, with its start values
    overridden by `bridge` (SI)."""
    p = {**start_values_of("Bridge"), **(bridge or {})}
    return bridge_frequencies(float(p["L"]), float(p["EI_z"]), float(p["m"]), int(p["nModes"]))


def acceleration_cutoff(frequencies: Sequence[float]) -> float | None:
    """The frequency (Hz) up to which EN 1991-2 counts deck accelerations, max(30 Hz, 1.5 n0,
    n3), for the modal frequencies `frequencies` (ascending); None when the bridge's modes all
    lie below it (nothing to filter out)."""
    f = np.asarray(frequencies, float)
    cut = max(EN_MIN_CUTOFF_HZ, 1.5 * f[0], f[2] if len(f) > 2 else 0.0)
    return cut if f[-1] > cut else None


def bridge_summary(res: CosimResult, f_cut: float | None, flange_angle: float, flange_mu: float) -> dict:
    """Peak deflection and deck acceleration (low-passed at f_cut Hz, if given), wheel loads and
    Y/Q of one coupled run (flange angle in degrees and friction coefficient for Nadal's limit)."""
    b = res.bridge
    az = deck_acceleration(b["time"], b["midspan.az"], f_cut)
    yq_max, yq_mean_max, q_min, q_max = 0.0, 0.0, math.inf, 0.0
    v = res.info["speed"]
    for reason in coarse_step_reasons(res.info["H"], deck_frequencies(res.info["bridge"]), f_cut, v,
                                      res.info["wheelset_offsets"]):
        warnings.warn(f"the deck's peaks are not resolved: {reason}", CoarseStepWarning, stacklevel=2)
    for veh in res.vehicles:
        try:
            yq, yq_mean = yq_maxima(veh, v, float(veh["time"][0]))
        except ParameterError as exc:      # the deck figures stand; Y/Q is not reported
            warnings.warn(f"Y/Q not reported: {exc}", CoarseStepWarning, stacklevel=2)
            yq, yq_mean = math.inf, math.inf           # nan below (max() would drop a nan)
        yq_max, yq_mean_max = max(yq_max, yq), max(yq_mean_max, yq_mean)
        for j in WHEELSETS:
            for side in (1, 2):
                P = veh[f"wheelset[{j}].P_{side}"]
                q_min, q_max = min(q_min, float(P.min())), max(q_max, float(P.max()))
    return dict(speed_kmh=v * KMH, max_deflection_m=float(np.max(b["midspan.z"])),
                max_deck_acceleration_ms2=float(np.max(np.abs(az))), deck_limit_ms2=DECK_LIMIT_BALLASTED,
                max_lateral_deflection_m=float(np.max(np.abs(b["midspan.y"]))),
                max_YQ=yq_max if math.isfinite(yq_max) else float("nan"),
                max_YQ_2m_mean=yq_mean_max if math.isfinite(yq_mean_max) else float("nan"), nadal_limit=nadal_limit(flange_angle, flange_mu),
                YQ_acceptance_2m=YQ_ACCEPTANCE, min_wheel_load_N=q_min, max_wheel_load_N=q_max)


def resonance_curve(n_vehicles: int, speeds_kmh: Sequence[float], duration: float | None = None, *,
                    bridge: Mapping[str, float] | None = None, track_at=None, flange_angle: float = 70.0,
                    flange_mu: float = 0.36, on_speed=None, **cosim_kwargs) -> np.ndarray:
    """Peak deck acceleration (m/s^2, low-passed as EN 1991-2 counts it), peak deflection (m)
    and largest Y/Q of a crossing at each speed (km/h) of a train of `n_vehicles`: a structured
    array speed_kmh, peak_acceleration, peak_deflection, max_YQ. track_at(speed m/s) gives each
    crossing's track (None: rigid); on_speed(row) is called after each speed; cosim_kwargs go to
    cosimulate (H, method, lead_in, vehicle_start_values)."""
    f_cut = acceleration_cutoff(deck_frequencies(bridge))
    rows = []
    for s in speeds_kmh:
        track = track_at(s / KMH) if track_at is not None else None
        r = cosimulate(n_vehicles, float(s), duration, bridge=dict(bridge or {}), track=track,
                       vehicle_record=WHEEL_RECORD, bridge_record=BRIDGE_RECORD, **cosim_kwargs)
        sm = bridge_summary(r, f_cut, flange_angle, flange_mu)
        rows.append((s, sm["max_deck_acceleration_ms2"], sm["max_deflection_m"], sm["max_YQ"]))
        if on_speed is not None:
            on_speed(rows[-1])
    return np.array(rows, dtype=[("speed_kmh", float), ("peak_acceleration", float), ("peak_deflection", float),
                                 ("max_YQ", float)])

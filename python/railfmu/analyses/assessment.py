"""What a bridge or track engineer reads off a coupled run: deck accelerations against the
ballasted-deck limit, resonance speeds, wheel Y/Q against Nadal, ride (Sperling Wz).

Times in s, lengths in m, accelerations in m/s^2, forces in N (SI); the Sperling spectrum is in
(cm/s^2)^2/Hz as its definition requires. Limits and formulas from docs/references.md; those
marked "verify" there are used for reporting only, never as the oracle of a test. A coupled
run's bridge figures: railfmu.analyses.bridge.
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

from ..core.errors import ParameterError
from ..core.fmu import WHEELSETS, fmu_path, start_values

#: EN 1991-2 peak deck acceleration limit for ballasted decks, m/s^2 (EN 1990 A2.4.4.2.1 as
#: quoted by secondary sources; docs/references.md: unconfirmed against the standard's text)
DECK_LIMIT_BALLASTED = 3.5
#: the same for decks with directly fastened track, m/s^2 (likewise unconfirmed)
DECK_LIMIT_DIRECT = 5.0
#: the limits by deck type, with what a figure or a report says of their source
DECK_LIMITS = {"ballasted": DECK_LIMIT_BALLASTED, "direct": DECK_LIMIT_DIRECT}
DECK_LIMIT_SOURCE = "EN 1990 A2.4.4.2.1 (via EN 1991-2), as quoted by secondary sources: unconfirmed"
#: EN 14363 / UIC 518 acceptance value of Y/Q as a 2 m sliding mean (docs/references.md: checked)
YQ_ACCEPTANCE = 0.8
#: track length of that sliding mean, m
YQ_MEAN_LENGTH = 2.0
#: samples the 2 m mean needs at least: a coarser record misses the short flange impacts that
#: make up Y/Q, or weighs one of them over the whole 2 m (README, "Ride and safety")
YQ_MIN_SAMPLES = 10


def nadal_limit(flange_angle_deg: float = 70.0, mu: float = 0.36) -> float:
    """Nadal's flange-climbing limit (tan b - mu) / (1 + mu tan b); 1.20 for 70 deg and 0.36."""
    t = math.tan(math.radians(flange_angle_deg))
    return (t - mu) / (1.0 + mu * t)


def bridge_frequencies(L: float, EI: float, m: float, n: int) -> np.ndarray:
    """Natural frequencies (Hz) of the first n modes of a simply supported Euler-Bernoulli beam:
    (k^2 pi / (2 L^2)) sqrt(EI / m), k = 1..n."""
    k = np.arange(1, n + 1)
    return k ** 2 * math.pi / (2 * L ** 2) * math.sqrt(EI / m)


def resonance_speeds(n0: float, spacing: float, v_min: float, v_max: float) -> list[tuple[int, float]]:
    """(i, v_i) with v_i = n0 * spacing / i (m/s) inside [v_min, v_max]: the speeds at which loads
    repeating every `spacing` m excite the first mode of frequency n0 Hz (docs/references.md: verify)."""
    out = []
    i = 1
    while n0 * spacing / i >= v_min:
        v = n0 * spacing / i
        if v <= v_max:
            out.append((i, v))
        i += 1
        if i > 1000:
            break
    return out


def deck_acceleration(t: np.ndarray, a: np.ndarray, f_cut: float | None = None) -> np.ndarray:
    """The deck acceleration as EN 1991-2 counts it: low-passed (zero-phase, 4th-order
    Butterworth) at f_cut Hz when given, e.g. max(30 Hz, 1.5 n0, n3); unchanged otherwise."""
    if f_cut is None:
        return np.asarray(a, float)
    # heavy (most of a second to import): loaded on first use, so that `import railfmu` stays light
    from scipy.signal import butter, sosfiltfilt
    fs = 1.0 / float(np.median(np.diff(t)))
    if f_cut >= 0.45 * fs:
        return np.asarray(a, float)
    sos = butter(4, f_cut, fs=fs, output="sos")
    return sosfiltfilt(sos, a)


def y_over_q(res: np.ndarray, wheelset: int) -> tuple[np.ndarray, np.ndarray]:
    """Y/Q of wheels 1 (+y side) and 2 of a wheelset from a vehicle's recorded outputs.
    Y is the wheel's lateral force on its rail, counted positive toward the outside of the track
    (the direction that pushes the flange against the rail): +(P_h1 + F_y1) for wheel 1,
    +(P_h2 - F_y2) for wheel 2, the reactions to the wheelset loads of eq. (18); Q = P_1, P_2."""
    w = f"wheelset[{wheelset}]"
    y1 = res[f"{w}.P_h1"] + res[f"{w}.F_y1"]
    y2 = res[f"{w}.P_h2"] - res[f"{w}.F_y2"]
    return y1 / res[f"{w}.P_1"], y2 / res[f"{w}.P_2"]


def check_yq_sampling(dt: float, v: float) -> None:
    """Refuse a record whose sampling interval dt (s) cannot resolve Y/Q and its 2 m sliding
    mean at speed v (m/s): fewer than YQ_MIN_SAMPLES samples per YQ_MEAN_LENGTH of track.
    ParameterError naming H (the co-simulation step, which sets the record's sampling)."""
    if v > 0 and v * dt > YQ_MEAN_LENGTH / YQ_MIN_SAMPLES:
        raise ParameterError(
            f"Y/Q needs a record sampled at least every {YQ_MEAN_LENGTH / YQ_MIN_SAMPLES / v:.3g} s at "
            f"{v * 3.6:g} km/h ({YQ_MIN_SAMPLES} samples per {YQ_MEAN_LENGTH:g} m); this one is sampled every "
            f"{dt:.3g} s ({v * dt:.3g} m): record every step at a smaller H", "H")


def yq_maxima(veh: np.ndarray, v: float, start: float) -> tuple[float, float]:
    """The largest Y/Q of any wheel of a vehicle record `veh` (every communication step) from time
    `start` (s) on, over the samples where that wheel is loaded (Q > 0, as wheel_safety), and the
    largest of its 2 m sliding means (YQ_MEAN_LENGTH of track at v m/s) among the windows that end after `start` and lie wholly inside the record (nan if none does).
    The record must resolve them (check_yq_sampling)."""
    t = veh["time"]
    dt = float(np.median(np.diff(t)))
    check_yq_sampling(dt, v)
    m = t >= start
    n = max(1, int(round(YQ_MEAN_LENGTH / v / dt))) if v > 0 else 0
    yq, yq_mean = -math.inf, -math.inf
    for j in WHEELSETS:
        for i, r in enumerate(y_over_q(veh, j), start=1):
            loaded = m & (veh[f"wheelset[{j}].P_{i}"] > 0)     # as wheel_safety: Y/Q of a lifted wheel means nothing
            if np.any(loaded):
                yq = max(yq, float(np.max(r[loaded])))
            if n and len(r) >= n:
                c = np.cumsum(np.concatenate([[0.0], r]))
                means = (c[n:] - c[:-n]) / n          # window ending at sample k = n-1 .. N-1
                sel = m[n - 1:]
                if np.any(sel):
                    yq_mean = max(yq_mean, float(np.max(means[sel])))
    return yq, (yq_mean if math.isfinite(yq_mean) else float("nan"))


def sperling_weight(f: np.ndarray, direction: str) -> np.ndarray:
    """Sperling frequency weighting B(f) of docs/references.md: lateral B_h = 0.737 sqrt[(1.911 f^2 +
    (0.25 f^2)^2) / ((1 - 0.277 f^2)^2 + (1.563 f - 0.0368 f^3)^2)], vertical B_v = B_h / 1.25
    (docs/references.md: verify against a primary source)."""
    f = np.asarray(f, float)
    bh = 0.737 * np.sqrt((1.911 * f ** 2 + (0.25 * f ** 2) ** 2) /
                         ((1 - 0.277 * f ** 2) ** 2 + (1.563 * f - 0.0368 * f ** 3) ** 2))
    if direction == "lateral":
        return bh
    if direction == "vertical":
        return bh / 1.25
    raise ValueError(f"direction = {direction!r}: 'lateral' or 'vertical'")


def sperling_wz(t: np.ndarray, a: np.ndarray, direction: str, band: tuple[float, float] = (0.5, 30.0)) -> float:
    """Sperling ride index Wz = (integral of B(f)^2 G_a(f) df)^(1/6.67) of an acceleration record
    a (m/s^2, uniform t in s), G_a its one-sided Welch PSD in (cm/s^2)^2/Hz over `band` Hz."""
    # heavy (most of a second to import): loaded on first use, so that `import railfmu` stays light
    from scipy.integrate import trapezoid
    from scipy.signal import welch
    t, a = np.asarray(t, float), np.asarray(a, float)
    if len(t) < 64:
        raise ValueError(f"sperling_wz: {len(t)} samples are too few")
    fs = 1.0 / float(np.median(np.diff(t)))
    nper = min(len(a), int(round(4.0 * fs)))     # 4 s segments: 0.25 Hz resolution
    f, G = welch((a - a.mean()) * 100.0, fs=fs, nperseg=nper)
    m = (f >= band[0]) & (f <= min(band[1], fs / 2))
    integral = float(trapezoid(sperling_weight(f[m], direction) ** 2 * G[m], f[m]))
    return integral ** (1.0 / 6.67) if integral > 0 else 0.0


def body_accelerations(res: np.ndarray, a: float = 8.75) -> dict[str, np.ndarray]:
    """Car-body accelerations (m/s^2) at its centre and above the truck centres x = +-a (m):
    lateral qdd19 + x qdd23, vertical (down) qdd20 - x qdd22 (the sign of the pitch term as in A_s)."""
    out = {}
    for label, x in (("centre", 0.0), ("truck1", a), ("truck2", -a)):
        out[f"lateral_{label}"] = res["qdd[19]"] + x * res["qdd[23]"]
        out[f"vertical_{label}"] = res["qdd[20]"] - x * res["qdd[22]"]
    return out


def track_summary(res, settle: float, a: float) -> dict:
    """Ride and safety of each car body of a co-simulation result (railfmu.cosim.CosimResult)
    after `settle` s: Sperling Wz lateral and vertical (centre and over the trucks at x = +-a, m),
    the largest Y/Q and its 2 m sliding mean (yq_maxima: the record must hold every communication
    step, fine enough for 2 m at the speed), the largest body accelerations (m/s^2)."""
    out = []
    v = res.info["speed"]
    for k, veh in enumerate(res.vehicles):
        m = veh["time"] >= veh["time"][0] + settle
        if m.sum() < 64:
            raise ParameterError(f"settle = {settle} s leaves {m.sum()} samples of {len(m)}: lengthen the run "
                                 "(duration) or shorten settle", "settle")
        acc = body_accelerations(veh[m], a)
        wz = {key: sperling_wz(veh["time"][m], x, key.split("_")[0]) for key, x in acc.items()}
        yq, yq2 = yq_maxima(veh, v, veh["time"][0] + settle)
        out.append(dict(vehicle=k + 1, Wz_lateral=max(wz[f"lateral_{p}"] for p in ("centre", "truck1", "truck2")),
                        Wz_vertical=max(wz[f"vertical_{p}"] for p in ("centre", "truck1", "truck2")), Wz=wz,
                        max_YQ=yq, max_YQ_2m_mean=yq2,
                        max_abs_body_lateral_acc_ms2=float(np.max(np.abs(acc["lateral_centre"]))),
                        max_abs_body_vertical_acc_ms2=float(np.max(np.abs(acc["vertical_centre"])))))
    return dict(vehicles=out, settle_s=settle)


# ---- wheel safety and the limits of the paper's wheel-rail model ---------------------------------

#: wheel-unloading ratio dQ/Q0 limit (docs/references.md: verify)
UNLOADING_LIMIT = 0.6


def static_wheel_load(params: Mapping[str, float]) -> float:
    """Q0 = G_s of eq. (15), N: 0.5 (0.25 M_b + 0.5 M_f + M_w) g from the vehicle's parameters."""
    return 0.5 * (0.25 * params["M_b"] + 0.5 * params["M_f"] + params["M_w"]) * params["g"]


def flange_force_bound(params: Mapping[str, float]) -> float:
    """The flange force (N) at which the flange's shear stress P_h / (c_0 h_0) reaches tau_max
    (eqs. 7-8: c_0 = sqrt((2 r + a_0) a_0)); inf when tau_max = 0 (no check)."""
    if params["tau_max"] <= 0:
        return math.inf
    c0 = math.sqrt((2 * params["r"] + params["a_0"]) * params["a_0"])
    return params["tau_max"] * c0 * params["h_0"]


def wheel_safety(records: Sequence[np.ndarray], overrides: Mapping[str, float] | None = None,
                 flange_angle: float = 70.0, flange_mu: float = 0.36, start: float = 0.0) -> dict:
    """Y/Q, Nadal's limit and the wheel-unloading ratio together, and the warnings that tell
    where the paper's wheel-rail model stops holding, for vehicle records (the recorded
    outputs of railfmu.simulate or of each co-simulated vehicle) from time `start` (s) on.
    `overrides` are the vehicles' parameter values that differ from the FMU's start values (SI).

    Returns a dict: max_YQ (over the samples with Q > 0), nadal_limit (flange angle in degrees,
    friction coefficient flange_mu), min_wheel_load_N, static_wheel_load_N (Q0, eq. 15),
    max_unloading_ratio (dQ/Q0 = (Q0 - Q_min)/Q0: 1 when a wheel is unloaded, > 1 when it
    lifts), unloading_limit, max_flange_force_N, flange_force_bound_N (flange_force_bound),
    rail (k_r, c_r) and warnings (one sentence each). The extremes include the FMU's
    minWheelLoad and maxFlangeForce (every internal step since the start) where recorded and
    start = 0, so that an event between two samples is not missed."""
    p = start_values(fmu_path("RailVehicle"))
    p.update(overrides or {})
    Q0 = static_wheel_load(p)
    bound = flange_force_bound(p)
    yq, q_min, ph_max = -math.inf, math.inf, 0.0
    where_q, where_ph = "", ""
    for k, veh in enumerate(records):
        m = veh["time"] >= start
        if not np.any(m):
            continue
        label = f"vehicle {k + 1}, " if len(records) > 1 else ""
        for j in WHEELSETS:
            for i, r in enumerate(y_over_q(veh, j), start=1):
                Q = veh[f"wheelset[{j}].P_{i}"][m]
                loaded = Q > 0
                if np.any(loaded):
                    yq = max(yq, float(np.max(r[m][loaded])))
                n = int(np.argmin(Q))
                if Q[n] < q_min:
                    q_min = float(Q[n])
                    where_q = f"{label}wheel {i} of wheelset {j}, t = {float(veh['time'][m][n]):.3f} s"
                Ph = veh[f"wheelset[{j}].P_h{i}"][m]
                n = int(np.argmax(Ph))
                if Ph[n] > ph_max:
                    ph_max = float(Ph[n])
                    where_ph = f"{label}wheel {i} of wheelset {j}, t = {float(veh['time'][m][n]):.3f} s"
        names = veh.dtype.names or ()
        if start <= veh["time"][0] and "minWheelLoad" in names and float(veh["minWheelLoad"][-1]) < q_min:
            q_min = float(veh["minWheelLoad"][-1])
            where_q = f"{label}at an internal step between two recorded samples"
        if start <= veh["time"][0] and "maxFlangeForce" in names and float(veh["maxFlangeForce"][-1]) > ph_max:
            ph_max = float(veh["maxFlangeForce"][-1])
            where_ph = f"{label}at an internal step between two recorded samples"
    nadal = nadal_limit(flange_angle, flange_mu)
    unloading = (Q0 - q_min) / Q0 if Q0 > 0 and math.isfinite(q_min) else float("nan")
    warn = []
    if q_min < 0:
        warn.append(f"a wheel lifts: vertical wheel load Q down to {q_min / 1e3:.1f} kN ({where_q}); the paper's "
                    "model assumes a wheel never leaves the rail, so the results are outside it from there on")
    if ph_max > bound:
        warn.append(f"flange force up to {ph_max / 1e3:.0f} kN ({where_ph}), {ph_max / Q0:.1f} times the static "
                    f"wheel load: the flange's shear stress passes tau_max = {p['tau_max'] / 1e6:.0f} MPa, beyond "
                    "the linear elastic flange of eq. 7"
                    + ("; on a rigid rail (k_r = 0) the contact is ~2e10 N/m stiff: a lateral rail stiffness "
                       "k_r of 1e7-1e8 N/m in series is closer to a real track" if p["k_r"] == 0 else ""))
    if math.isfinite(yq) and yq > nadal:
        warn.append(f"max Y/Q {yq:.2f} is above Nadal's flange-climbing limit {nadal:.2f}")
    if math.isfinite(unloading) and q_min >= 0 and unloading > UNLOADING_LIMIT:
        warn.append(f"wheel-unloading ratio dQ/Q0 = {unloading:.2f} is above {UNLOADING_LIMIT}")
    return dict(max_YQ=yq if math.isfinite(yq) else float("nan"), nadal_limit=nadal, min_wheel_load_N=q_min,
                static_wheel_load_N=Q0, max_unloading_ratio=unloading, unloading_limit=UNLOADING_LIMIT,
                max_flange_force_N=ph_max, flange_force_bound_N=bound, rail=dict(k_r=p["k_r"], c_r=p["c_r"]),
                warnings=warn)


#: what a Y/Q that the record cannot resolve (nan: check_yq_sampling refused it) prints as
YQ_NOT_RESOLVED = "not resolved at this H"


def yq_text(x: float, fmt: str = ".3f") -> str:
    """A Y/Q figure as the commands print it; YQ_NOT_RESOLVED for nan (a record too coarse for it)."""
    return format(x, fmt) if math.isfinite(x) else YQ_NOT_RESOLVED


def safety_line(s: Mapping) -> str:
    """One line with Y/Q, Nadal's limit and the wheel-unloading ratio together (a wheel_safety
    result), as every command prints it."""
    rail = "rigid rail" if s["rail"]["k_r"] == 0 else f"rail k_r = {s['rail']['k_r']:.3g} N/m, c_r = {s['rail']['c_r']:.3g} N s/m"
    return (f"max Y/Q {yq_text(s['max_YQ'])} (Nadal limit {s['nadal_limit']:.2f}), wheel unloading dQ/Q0 "
            f"{s['max_unloading_ratio']:.2f} (limit {s['unloading_limit']:g}; Q min {s['min_wheel_load_N'] / 1e3:.1f} kN, "
            f"Q0 {s['static_wheel_load_N'] / 1e3:.1f} kN), max flange force {s['max_flange_force_N'] / 1e3:.1f} kN "
            f"({rail})")


def curve_safety(curve: np.ndarray, overrides: Mapping[str, float] | None = None, flange_angle: float = 70.0,
                 flange_mu: float = 0.36) -> dict:
    """wheel_safety over a speed curve (railfmu.analyses.bridge.resonance_curve: columns
    speed_kmh, max_YQ, max_unloading_ratio, min_wheel_load N, max_flange_force N): the worst of
    each and the speeds (km/h) they occur at, with the same warnings, each naming its speeds."""
    p = start_values(fmu_path("RailVehicle"))
    p.update(overrides or {})
    Q0, bound, nadal = static_wheel_load(p), flange_force_bound(p), nadal_limit(flange_angle, flange_mu)
    v = curve["speed_kmh"]
    at = lambda mask: ", ".join(f"{x:g}" for x in v[mask]) + " km/h"
    resolved = np.isfinite(curve["max_YQ"])      # nan: a crossing whose step cannot resolve Y/Q
    k_yq = int(np.nanargmax(curve["max_YQ"])) if resolved.any() else None
    k_q, k_ph = int(np.argmin(curve["min_wheel_load"])), int(np.argmax(curve["max_flange_force"]))
    warn = []
    if np.any(curve["min_wheel_load"] < 0):
        warn.append(f"a wheel lifts (Q < 0) at {at(curve['min_wheel_load'] < 0)}, down to "
                    f"{curve['min_wheel_load'][k_q] / 1e3:.1f} kN: outside the paper's model, which assumes a wheel "
                    "never leaves the rail")
    if np.any(curve["max_flange_force"] > bound):
        warn.append(f"flange shear stress beyond tau_max = {p['tau_max'] / 1e6:.0f} MPa (flange force above "
                    f"{bound / 1e3:.0f} kN) at {at(curve['max_flange_force'] > bound)}: beyond the linear elastic "
                    "flange of eq. 7")
    if np.any(curve["max_YQ"] > nadal):
        warn.append(f"Y/Q above Nadal's limit {nadal:.2f} at {at(curve['max_YQ'] > nadal)}")
    ok = curve["min_wheel_load"] >= 0
    if np.any(ok & (curve["max_unloading_ratio"] > UNLOADING_LIMIT)):
        warn.append(f"wheel-unloading ratio dQ/Q0 above {UNLOADING_LIMIT} at "
                    f"{at(ok & (curve['max_unloading_ratio'] > UNLOADING_LIMIT))}")
    if k_yq is not None and not resolved.all():
        warn.append(f"Y/Q not resolved at {at(~resolved)}: its maximum is over the other speeds")
    return dict(max_YQ=math.nan if k_yq is None else float(curve["max_YQ"][k_yq]),
                max_YQ_speed_kmh=math.nan if k_yq is None else float(v[k_yq]), nadal_limit=nadal,
                min_wheel_load_N=float(curve["min_wheel_load"][k_q]), static_wheel_load_N=Q0,
                max_unloading_ratio=float(curve["max_unloading_ratio"][k_q]), unloading_limit=UNLOADING_LIMIT,
                min_wheel_load_speed_kmh=float(v[k_q]), max_flange_force_N=float(curve["max_flange_force"][k_ph]),
                flange_force_bound_N=bound, rail=dict(k_r=p["k_r"], c_r=p["c_r"]), warnings=warn)

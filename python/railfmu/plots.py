"""Figures of runs: the paper's time histories, and the bridge and track figures of the coupled
commands. Lengths are plotted in mm and angles in mrad, accelerations in m/s^2 (labelled).

matplotlib is imported when the first figure is drawn (its Agg backend: files, no display), so
that the rest of railfmu runs without it being loaded."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .analyses.assessment import DECK_LIMIT_BALLASTED, YQ_ACCEPTANCE, body_accelerations, deck_acceleration, y_over_q
from .core.fmu import WHEELSETS
from .core.units import KMH

#: the coordinates of the paper's Figs. 10-21, with their labels
PAPER_COORDINATES = [("q[1]", "q1: wheelset 1 lateral", "mm"), ("q[2]", "q2: wheelset 1 yaw", "mrad"),
                     ("q[19]", "q19: body lateral", "mm"), ("q[23]", "q23: body yaw", "mrad")]


def pyplot():
    """matplotlib.pyplot on the Agg backend (optional and heavy: imported on first use)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_figure(fig, path: Path | str, dpi: int = 110) -> Path:
    """Lay out, write (PNG by the suffix) and close a matplotlib figure; returns the path."""
    plt = pyplot()
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def time_histories(res: np.ndarray, path: Path | str, title: str = "", t_from: float | None = None,
                   clearance: float | None = None) -> Path:
    """Time histories of q1, q2, q19, q23 (the paper's Figs. 10-21) to a PNG file; with
    `clearance` (the flange clearance d, m) the lines q1 = +-d on q1's panel (on the paper's rigid
    straight track q1 is the wheelset's displacement relative to the rails, u_1)."""
    return save_figure(time_histories_figure(res, title, t_from, clearance), path, dpi=110)


def time_histories_figure(res: np.ndarray, title: str = "", t_from: float | None = None,
                          clearance: float | None = None):
    """The figure of time_histories, not yet written (returned for inspection)."""
    plt = pyplot()
    t = res["time"]
    m = t >= (t_from if t_from is not None else t[0])
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for ax, (name, label, unit) in zip(axes, PAPER_COORDINATES):
        ax.plot(t[m], res[name][m] * 1e3, lw=0.8)
        ax.set_ylabel(f"{label}\n[{unit}]")
        ax.grid(alpha=0.3)
    if clearance is not None:
        for s in (1, -1):
            axes[0].axhline(s * clearance * 1e3, color="r", ls="--", lw=0.8,
                            label=f"flange clearance ±d = ±{clearance * 1e3:g} mm" if s > 0 else None)
        axes[0].legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("time [s]")
    if title:
        axes[0].set_title(title)
    return fig


def plot_bridge(res, path: Path, f_cut: float | None, title: str) -> Path:
    """Midspan deflection and deck acceleration (low-passed at f_cut Hz) of a coupled run, with the
    ballasted-deck limit, to a PNG file."""
    plt = pyplot()
    b = res.bridge
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(b["time"], b["midspan.z"] * 1e3, lw=0.8)
    ax[0].set_ylabel("midspan deflection [mm]\n(down positive)")
    az = deck_acceleration(b["time"], b["midspan.az"], f_cut)
    ax[1].plot(b["time"], az, lw=0.6)
    for s in (1, -1):
        ax[1].axhline(s * DECK_LIMIT_BALLASTED, color="r", ls="--", lw=1,
                      label="ballasted-deck limit 3.5 m/s² (EN 1991-2)" if s > 0 else None)
    ax[1].set_ylabel("midspan acceleration [m/s²]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend(loc="upper right", fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].set_title(title)
    return save_figure(fig, path, dpi=110)


def wheel_load_series(res) -> dict:
    """What wheel_loads.png shows, over every wheel of every vehicle of a co-simulation result
    (vehicles sampled at the same times): time (s); Q_min, Q_max (N), the smallest and largest
    wheel load of the train at each sample; YQ_max, the largest Y/Q of the train at each sample;
    and, for the two vehicles drawn as lines (0-based), lowest_q (the vehicle whose wheel load
    falls lowest) with its Q_min_vehicle, and largest_yq (the vehicle whose Y/Q rises highest)
    with its YQ_max_vehicle."""
    vehicles = list(res.vehicles)
    t = vehicles[0]["time"]
    q_lo, q_hi, yq = [], [], []
    for veh in vehicles:
        if len(veh["time"]) != len(t) or not np.allclose(veh["time"], t):
            raise ValueError("wheel_load_series: the vehicles are sampled at different times")
        loads = [veh[f"wheelset[{j}].P_{w}"] for j in WHEELSETS for w in (1, 2)]
        q_lo.append(np.min(loads, axis=0))
        q_hi.append(np.max(loads, axis=0))
        yq.append(np.max([r for j in WHEELSETS for r in y_over_q(veh, j)], axis=0))
    k_q = int(np.argmin([np.min(x) for x in q_lo]))
    k_y = int(np.argmax([np.max(x) for x in yq]))
    return dict(time=t, Q_min=np.min(q_lo, axis=0), Q_max=np.max(q_hi, axis=0), YQ_max=np.max(yq, axis=0),
                lowest_q=k_q, Q_min_vehicle=q_lo[k_q], largest_yq=k_y, YQ_max_vehicle=yq[k_y])


def plot_wheels(res, path: Path, nadal: float, title: str) -> Path:
    """Wheel loads Q and Y/Q of every wheel of every vehicle (wheel_load_series: the train's
    envelope, and the two vehicles where Q falls lowest and Y/Q rises highest as lines), with
    the Nadal limit and the 2 m acceptance value, to a PNG file."""
    return save_figure(wheels_figure(res, nadal, title), path, dpi=110)


def wheels_figure(res, nadal: float, title: str):
    """The figure of plot_wheels, not yet written (returned for inspection)."""
    plt = pyplot()
    w = wheel_load_series(res)
    n = len(res.vehicles)
    t = w["time"]
    every = f"all {n} vehicle{'s' if n > 1 else ''}, {2 * len(WHEELSETS)} wheels each"
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].fill_between(t, w["Q_min"] / 1e3, w["Q_max"] / 1e3, color="0.8", lw=0, label=f"{every}: smallest to largest")
    ax[0].plot(t, w["Q_min_vehicle"] / 1e3, lw=0.7, color="C0",
               label=f"vehicle {w['lowest_q'] + 1} (lowest Q): its smallest wheel load")
    if np.min(w["Q_min"]) < 0.5 * np.max(w["Q_max"]):     # only then is wheel lift near enough to draw
        ax[0].axhline(0.0, color="r", ls="--", lw=0.8, label="Q = 0 (wheel lift)")
    ax[1].plot(t, w["YQ_max"], lw=0.6, color="0.5", label=f"{every}: largest")
    ax[1].plot(t, w["YQ_max_vehicle"], lw=0.7, color="C1", label=f"vehicle {w['largest_yq'] + 1} (largest Y/Q)")
    ax[1].axhline(nadal, color="r", ls="--", lw=1, label=f"Nadal limit {nadal:.2f}")
    ax[1].axhline(YQ_ACCEPTANCE, color="orange", ls=":", lw=1, label="0.8 (2 m mean, EN 14363)")
    ax[0].set_ylabel("wheel load Q [kN]")
    ax[1].set_ylabel("Y/Q")
    ax[1].set_xlabel("time [s]")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper right")
    ax[0].set_title(f"{title}\nwheel loads and Y/Q of {every}" if title else f"wheel loads and Y/Q of {every}", fontsize=10)
    return fig


def plot_resonance(speeds_kmh, peaks, res_speeds, path: Path, title: str, *, refined=None,
                   deck_limit: tuple[float, str] | None = (DECK_LIMIT_BALLASTED, "ballasted-deck limit 3.5 m/s²")) -> Path:
    """Peak deck acceleration (m/s^2) against speed (km/h), the resonance speeds n0 s / i (i,
    m/s; s the regular load spacing, not the flange clearance d) marked, to a PNG file.
    refined: the refined local maxima (ResonancePeak), marked and labelled; deck_limit: (value
    m/s^2, label) of the deck-acceleration limit to draw, or None (no limit applies)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(speeds_kmh, peaks, "o-", ms=3)
    for i, v in res_speeds:
        ax.axvline(v * KMH, color="g", ls=":", lw=1)
        # at the foot of the line (axes coordinates), away from the starred largest peak
        ax.text(v * KMH, 0.02, f" n0·s/{i}", color="g", fontsize=8, va="bottom", rotation=90,
                transform=ax.get_xaxis_transform())
    if refined:
        for k, p in enumerate(refined):
            ax.plot([p.speed_kmh], [p.peak_acceleration], "r*" if k == 0 else "rx", ms=12 if k == 0 else 7,
                    label=f"{'largest' if k == 0 else 'local'} peak: {p.peak_acceleration:.2f} m/s² at "
                          f"{p.speed_kmh:.1f} km/h (±{(p.bracket_kmh[1] - p.bracket_kmh[0]) / 2:.1f})")
    else:
        k = int(np.argmax(peaks))
        ax.plot([speeds_kmh[k]], [peaks[k]], "r*", ms=12, label=f"largest: {peaks[k]:.2f} m/s² at {speeds_kmh[k]:g} km/h")
    if deck_limit is not None:
        ax.axhline(deck_limit[0], color="r", ls="--", lw=1, label=deck_limit[1])
    ax.set_xlabel("speed [km/h]   (n0·s/i: resonance speeds, s the vehicle spacing)")
    ax.set_ylabel("peak midspan acceleration [m/s²]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save_figure(fig, path, dpi=110)


def plot_track(res, path: Path, a: float, title: str, settle: float | None = None, vehicle: int = 0) -> Path:
    """The rail under wheelset 1 and the car body's lateral and vertical accelerations at its
    centre (trucks at +-a, m) of vehicle `vehicle` (0-based; named on the figure) of a run on
    irregular track, with the settle time (s) after which the ride indices are taken marked, to a
    PNG file."""
    return save_figure(track_figure(res, a, title, settle, vehicle), path, dpi=110)


def track_figure(res, a: float, title: str, settle: float | None = None, vehicle: int = 0):
    """The figure of plot_track, not yet written (returned for inspection)."""
    plt = pyplot()
    n = len(res.vehicles)
    if not 0 <= vehicle < n:
        raise ValueError(f"vehicle = {vehicle}: the run has vehicles 0-{n - 1}")
    veh = res.vehicles[vehicle]
    acc = body_accelerations(veh, a)
    fig, ax = plt.subplots(3, 1, figsize=(8, 7.5), sharex=True)
    if res.tracks:
        tr = res.tracks[0]
        ax[0].plot(tr["time"], tr["wheelset[1].rail.y"] * 1e3, lw=0.7, label="lateral (alignment)")
        ax[0].plot(tr["time"], tr["wheelset[1].rail.z"] * 1e3, lw=0.7, label="vertical, down (level)")
        ax[0].legend(fontsize=8)
    ax[0].set_ylabel("rail under wheelset 1\nof vehicle 1 [mm]")
    ax[1].plot(veh["time"], acc["lateral_centre"], lw=0.6)
    ax[1].set_ylabel(f"vehicle {vehicle + 1}: body lateral\nacceleration [m/s²]")
    ax[2].plot(veh["time"], acc["vertical_centre"], lw=0.6)
    ax[2].set_ylabel(f"vehicle {vehicle + 1}: body vertical\nacceleration [m/s²]")
    ax[2].set_xlabel("time [s]")
    for x in ax:
        x.grid(alpha=0.3)
    if settle is not None:
        t0 = float(veh["time"][0])
        for x in ax:
            x.axvspan(t0, t0 + settle, color="0.9", lw=0)
            x.axvline(t0 + settle, color="k", ls="--", lw=0.8)
        ax[1].text(t0 + settle, 0.97, f" settle {settle:g} s: ride indices after it", transform=ax[1].get_xaxis_transform(),
                   fontsize=8, va="top")
    head = f"car body of vehicle {vehicle + 1} of {n}" + (" (the leading one)" if vehicle == 0 and n > 1 else "")
    ax[0].set_title(f"{title}\n{head}" if title else head, fontsize=10)
    return fig

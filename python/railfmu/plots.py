"""Figures of runs: the paper's time histories, and the bridge and track figures of the coupled
commands. Lengths are plotted in mm and angles in mrad, accelerations in m/s^2 (labelled).

matplotlib is imported when the first figure is drawn (its Agg backend: files, no display), so
that the rest of railfmu runs without it being loaded."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .analyses.assessment import DECK_LIMIT_BALLASTED, YQ_ACCEPTANCE, body_accelerations, deck_acceleration, y_over_q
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


def time_histories(res: np.ndarray, path: Path | str, title: str = "", t_from: float | None = None) -> Path:
    """Time histories of q1, q2, q19, q23 (the paper's Figs. 10-21) to a PNG file."""
    plt = pyplot()
    t = res["time"]
    m = t >= (t_from if t_from is not None else t[0])
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for ax, (name, label, unit) in zip(axes, PAPER_COORDINATES):
        ax.plot(t[m], res[name][m] * 1e3, lw=0.8)
        ax.set_ylabel(f"{label}\n[{unit}]")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    if title:
        axes[0].set_title(title)
    return save_figure(fig, path, dpi=110)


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


def plot_wheels(res, path: Path, nadal: float, title: str) -> Path:
    """Wheel loads Q and Y/Q of the first two vehicles' wheelsets 1 and 4, with the Nadal limit
    and the 2 m acceptance value, to a PNG file."""
    plt = pyplot()
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for k, veh in enumerate(res.vehicles[:2]):   # the first two vehicles keep the figure readable
        for j in (1, 4):
            lab = f"vehicle {k + 1}, wheelset {j}"
            ax[0].plot(veh["time"], veh[f"wheelset[{j}].P_1"] / 1e3, lw=0.7, label=lab + ", wheel 1")
            y1, y2 = y_over_q(veh, j)
            ax[1].plot(veh["time"], np.maximum(y1, y2), lw=0.7, label=lab)
    ax[1].axhline(nadal, color="r", ls="--", lw=1, label=f"Nadal limit {nadal:.2f}")
    ax[1].axhline(YQ_ACCEPTANCE, color="orange", ls=":", lw=1, label="0.8 (2 m mean, EN 14363)")
    ax[0].set_ylabel("wheel load Q [kN]")
    ax[1].set_ylabel("Y/Q (larger of the two wheels)")
    ax[1].set_xlabel("time [s]")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper right")
    ax[0].set_title(title)
    return save_figure(fig, path, dpi=110)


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
        ax.text(v * KMH, ax.get_ylim()[1] * 0.95, f" n0·s/{i}", color="g", fontsize=8, va="top")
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
    ax.set_xlabel("speed [km/h]")
    ax.set_ylabel("peak midspan acceleration [m/s²]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save_figure(fig, path, dpi=110)


def plot_track(res, path: Path, a: float, title: str) -> Path:
    """The rail under wheelset 1 and the body's lateral and vertical accelerations at its centre
    (trucks at +-a, m) of a run on irregular track, to a PNG file."""
    plt = pyplot()
    veh = res.vehicles[0]
    acc = body_accelerations(veh, a)
    fig, ax = plt.subplots(3, 1, figsize=(8, 7.5), sharex=True)
    if res.tracks:
        tr = res.tracks[0]
        ax[0].plot(tr["time"], tr["wheelset[1].rail.y"] * 1e3, lw=0.7, label="lateral (alignment)")
        ax[0].plot(tr["time"], tr["wheelset[1].rail.z"] * 1e3, lw=0.7, label="vertical, down (level)")
        ax[0].legend(fontsize=8)
    ax[0].set_ylabel("rail under wheelset 1 [mm]")
    ax[1].plot(veh["time"], acc["lateral_centre"], lw=0.6)
    ax[1].set_ylabel("body lateral\nacceleration [m/s²]")
    ax[2].plot(veh["time"], acc["vertical_centre"], lw=0.6)
    ax[2].set_ylabel("body vertical\nacceleration [m/s²]")
    ax[2].set_xlabel("time [s]")
    for x in ax:
        x.grid(alpha=0.3)
    ax[0].set_title(title)
    return save_figure(fig, path, dpi=110)

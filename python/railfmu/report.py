"""The stability report: ``python -m railfmu report --out DIR`` -> DIR/report.md and its figures.

It runs, with the paper's settings (160-300 km/h every 10 km/h, 180 s per speed, h = 1e-4 s,
lambda = 0.01 m/s, epsilon = 0.01 N): the linear analysis, the speed sweep (resumable, in
DIR/sweep/), the downward and upward continuations in speed (and a downward one with twice the
dwell, to show how much the boundary depends on it), the time histories at 230, 250 and
270 km/h, and compares the paper's five conclusions with what was measured. Every number in the
report is computed in the run that writes it, except the sweep speeds a resumed report takes over
from an earlier run in DIR/sweep/ (same FMU, run length and parameters) and the continuation
speeds it kept in DIR/continuation_kept*/ (same settings), from whose end states the continuations
go on: the report says which.
"""
from __future__ import annotations

import datetime
import json
import math
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .analyses.classify import (DECAY_FRACTION, DECAY_R2, MAX_PERIOD, SECTION_SPREAD, TRANSIENT_FRACTION, VEHICLE_FLOOR,
                                poincare_section)
from .analyses.continuation import (KEPT_DIR, Kick, NonlinearCritical, branch_job, branch_pool, branch_settings,
                                   in_worker, kept_speeds, nonlinear_critical, open_keep_dir, worker_result)
from .analyses.resume import SettingsMismatch
from .analyses.linear import LinearCritical, ModeGrowth, damping_curve, linear_critical_speed, mode_growth, track_mode
from .analyses.metrics import EN_BAND_HZ, EN_STEP_M, EN_WINDOW_M, HUNTING_FRACTION, HUNTING_TAIL
from .analyses.sweep import make_cases, sweep
from .analyses.sweep_table import CSV_NAME, META_NAME, fmu_digest, read_rows, write_table
from .core import __version__
from .core.fmu import fmi_version_for, model_parameter, read_interface, resolve
from .core.fmu import start_values as model_start_values
from .core.simulate import simulate
from .core.validation import check_start_values, speed_grid
from .plots import PAPER_COORDINATES, pyplot, save_figure

#: the paper's speeds (km/h), and those of its Figs. 10-21
PAPER_SPEEDS = tuple(range(160, 301, 10))
HISTORY_SPEEDS = (230.0, 250.0, 270.0)
#: the paper's five conclusions (Klasztorny 2004), in this project's words
CONCLUSIONS = {
    1: "160-220 km/h: snaking is asymptotically stable (it dies out).",
    2: "230-300 km/h: snaking is unstable, bounded by flange impacts (|u| reaches d); trucks and body "
       "stay small.",
    3: "The quasi-steady state is periodic at 250 km/h, irregular at 230 and 270 km/h.",
    4: "The mean snaking frequency in the unstable range is about 2.2 Hz, nearly independent of speed.",
    5: "The stability limit lies between 220 and 230 km/h.",
}
#: tolerances of the comparison (documented in the table): frequency within 10 % of 2.2 Hz and a
#: spread (max - min) below 10 % of the mean over the unstable speeds; "small" body motion below 2 d
FREQ_PAPER_HZ = 2.2
#: below this amplitude (m, max |q1| or max |u_j| of the window) a frequency is printed as "-": a
#: motion of under a nanometre is far below any rail irregularity, and its zero crossings and
#: spectral peak come from round-off and the smoothed Coulomb zone, not from snaking
FREQUENCY_FLOOR = 1e-9
#: the paper's run lengths per speed (s): "a time interval lasting 1-3 minutes" (section 5)
PAPER_RUN_S = (60.0, 180.0)
FREQ_TOL = 0.10
BODY_LIMIT_D = 2.0


# ------------------------------------------------------------------------------------------------
# the paper's conclusions against measured rows


def _n(k: int, word: str) -> str:
    return f"{k} {word}" + ("" if k == 1 else "s")


def _in(rows: np.ndarray, lo: float, hi: float) -> np.ndarray:
    s = rows["speed_kmh"]
    return rows[(s >= lo - 1e-9) & (s <= hi + 1e-9)]


def conclusion_1(rows: np.ndarray) -> tuple[bool, str]:
    """Every sweep speed in 160-220 km/h is classified stable."""
    r = _in(rows, 160, 220)
    if len(r) == 0:
        return False, "no sweep speed in 160-220 km/h"
    ok = bool(np.all(r["motion"] == "stable")) and not bool(np.any(r["hunting"]))
    worst = float(np.max(r["max_abs_q1_mm"]))
    bad = [f"{s:g}" for s, m in zip(r["speed_kmh"], r["motion"]) if m != "stable"]
    return ok, (f"{_n(len(r), 'speed')} {r['speed_kmh'].min():g}-{r['speed_kmh'].max():g} km/h: "
                + ("all stable" if ok else f"not stable at {', '.join(bad)} km/h")
                + f"; max |q1| in the last window {worst:.3g} mm")


def conclusion_2(rows: np.ndarray, clearance: float) -> tuple[bool, str]:
    """Every sweep speed in 230-300 km/h hunts with flange contact, |u| stays within d + 0.5 mm
    (the flanges bound it) and the body's lateral motion below BODY_LIMIT_D d."""
    r = _in(rows, 230, 300)
    if len(r) == 0:
        return False, "no sweep speed in 230-300 km/h"
    d_mm = clearance * 1e3
    umax = float(np.max(r["max_abs_u_mm"]))
    body = float(np.max(r["max_abs_q19_mm"]))
    hunt = bool(np.all(r["hunting"])) and bool(np.all(r["flange_contact"]))
    ok = hunt and umax <= d_mm + 0.5 and body < BODY_LIMIT_D * d_mm
    bad = [f"{s:g}" for s, h in zip(r["speed_kmh"], r["hunting"] & r["flange_contact"]) if not h]
    return ok, (f"{_n(len(r), 'speed')} {r['speed_kmh'].min():g}-{r['speed_kmh'].max():g} km/h: "
                + ("all hunt with flange contact" if hunt else f"no flange hunting at {', '.join(bad)} km/h")
                + f"; max |u| {umax:.3f} mm (d = {d_mm:g} mm); max |q19| {body:.2f} mm (< {BODY_LIMIT_D:g} d "
                  f"counted as small)")


def conclusion_3(rows: np.ndarray) -> tuple[bool, str]:
    """motion(250) periodic, motion(230) and motion(270) irregular."""
    want = {230.0: "irregular", 250.0: "periodic", 270.0: "irregular"}
    got = {}
    for s in want:
        r = rows[np.isclose(rows["speed_kmh"], s)]
        got[s] = (str(r["motion"][0]), float(r["section_spread"][0]), int(r["section_period"][0])) if len(r) else None
    ok = all(got[s] is not None and got[s][0] == want[s] for s in want)
    parts = []
    for s in want:
        if got[s] is None:
            parts.append(f"{s:g} km/h not run")
        else:
            m, sp, n = got[s]
            parts.append(f"{s:g} km/h {m} (section spread {sp:.4f}{', period ' + str(n) if m == 'periodic' else ''})")
    return ok, "; ".join(parts)


def conclusion_4(rows: np.ndarray) -> tuple[bool, str]:
    """Mean crossing frequency over the hunting speeds in 230-300 km/h within FREQ_TOL of 2.2 Hz,
    and its spread (max - min) below FREQ_TOL of the mean."""
    r = _in(rows, 230, 300)
    r = r[r["hunting"]]
    if len(r) == 0:
        return False, "no hunting speed in 230-300 km/h"
    f = r["crossing_frequency_hz"]
    mean, spread = float(np.mean(f)), float(np.max(f) - np.min(f))
    ok = abs(mean - FREQ_PAPER_HZ) <= FREQ_TOL * FREQ_PAPER_HZ and spread <= FREQ_TOL * mean
    v = r["speed_kmh"]
    return ok, (f"mean {mean:.3f} Hz over {_n(len(r), 'speed')}, {f.min():.3f}-{f.max():.3f} Hz (spread "
                f"{spread / mean:.1%} of the mean) while the speed rises {v.max() / v.min() - 1:.0%}")


def conclusion_5(rows: np.ndarray, v_linear_kmh: float | None) -> tuple[bool, str]:
    """The linear critical speed lies in (220, 230) km/h, and the sweep changes from stable to
    hunting between 220 and 230 km/h."""
    s = rows["speed_kmh"]
    stable = s[rows["motion"] == "stable"]
    hunting = s[rows["hunting"]]
    last_stable = float(stable.max()) if len(stable) else None
    first_hunting = float(hunting.min()) if len(hunting) else None
    ok_lin = v_linear_kmh is not None and 220 < v_linear_kmh < 230
    ok_sweep = (last_stable is not None and first_hunting is not None and last_stable <= 220
                and first_hunting >= 230 and last_stable < first_hunting)
    return ok_lin and ok_sweep, (
        f"linear critical speed {v_linear_kmh:.2f} km/h; sweep: stable up to {last_stable:g} km/h, "
        f"hunting from {first_hunting:g} km/h" if v_linear_kmh is not None and last_stable is not None
        and first_hunting is not None else "the sweep or the linear analysis has no transition")


def conclusions(rows: np.ndarray, v_linear_kmh: float | None, clearance: float) -> list[tuple[int, bool, str]]:
    """(number, agrees, measured) for the paper's five conclusions."""
    return [(1, *conclusion_1(rows)), (2, *conclusion_2(rows, clearance)), (3, *conclusion_3(rows)),
            (4, *conclusion_4(rows)), (5, *conclusion_5(rows, v_linear_kmh))]


# ------------------------------------------------------------------------------------------------
# figures


def split_refinement(branch: np.ndarray, coarse_speeds: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """A continuation branch's rows split into those on its coarse speed grid and those of the
    boundary refinement (continued from a saved state, not from the coarse row before them), each
    sorted by speed, so that a figure draws them as two series and never joins one to the other."""
    on = np.array([np.any(np.isclose(v, np.asarray(coarse_speeds, float), rtol=0.0, atol=1e-6))
                   for v in branch["speed_kmh"]], bool)
    coarse, fine = branch[on], branch[~on]
    return (coarse[np.argsort(coarse["speed_kmh"], kind="stable")], fine[np.argsort(fine["speed_kmh"], kind="stable")])


def figure_bifurcation(path: Path, sweep_rows: np.ndarray, down: np.ndarray, up: np.ndarray, *,
                       down_check: np.ndarray | None, v_linear: float, clearance: float,
                       down_speeds: Sequence[float] | None = None, up_speeds: Sequence[float] | None = None) -> Path:
    """max |q1| (and max over the wheelsets of |u_j|) against speed: sweep and both branches, the
    coarse speeds of each branch (down_speeds, up_speeds, km/h; None: every row is coarse) as
    lines and its refinement as separate markers."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(12, 5.5))
    floor = 1e-7                                  # mm: the log axis' bottom, where smaller values are drawn

    def y(x):
        return np.maximum(x, floor)

    dc, df = split_refinement(down, down["speed_kmh"] if down_speeds is None else down_speeds)
    uc, uf = split_refinement(up, up["speed_kmh"] if up_speeds is None else up_speeds)
    ax.plot(dc["speed_kmh"], y(dc["max_abs_q1_mm"]), "-v", color="C3", ms=4, label="continuation down: max |q1|")
    ax.plot(dc["speed_kmh"], y(dc["max_abs_u_mm"]), "--", color="C3", lw=1, label="continuation down: max |u_j|, any wheelset")
    if len(df):
        ax.plot(df["speed_kmh"], y(df["max_abs_q1_mm"]), "v", mfc="none", color="C3", ms=6,
                label="continuation down, boundary refined: max |q1|")
    if down_check is not None:
        cc, cf = split_refinement(down_check, down_check["speed_kmh"] if down_speeds is None else down_speeds)
        ax.plot(cc["speed_kmh"], y(cc["max_abs_u_mm"]), ":", color="C1", lw=1.2,
                label="continuation down, twice the dwell: max |u_j|")
        if len(cf):
            ax.plot(cf["speed_kmh"], y(cf["max_abs_u_mm"]), "x", color="C1", ms=5,
                    label="continuation down, twice the dwell, refined: max |u_j|")
    ax.plot(uc["speed_kmh"], y(uc["max_abs_q1_mm"]), "-^", color="C0", ms=4, label="continuation up: max |q1|")
    if len(uf):
        ax.plot(uf["speed_kmh"], y(uf["max_abs_q1_mm"]), "^", mfc="none", color="C0", ms=6,
                label="continuation up, boundary refined: max |q1|")
    colors = {"stable": "C2", "transient": "C1", "periodic": "C4", "irregular": "k"}
    for m, c in colors.items():
        sel = sweep_rows["motion"] == m
        if np.any(sel):
            ax.plot(sweep_rows["speed_kmh"][sel], y(sweep_rows["max_abs_q1_mm"][sel]), "o", mfc="none",
                    mec=c, ms=9, mew=1.5, label=f"sweep (paper's start): {m}")
    ax.axhline(clearance * 1e3, color="0.5", lw=0.8)
    ax.text(ax.get_xlim()[0], clearance * 1e3 * 1.15, " flange clearance d", color="0.4", fontsize=8)
    ax.axvline(v_linear, color="0.5", lw=0.8, ls="--")
    ax.text(v_linear, 1e-6, f" linear critical\n {v_linear:.1f} km/h", color="0.4", fontsize=8)
    ax.set_yscale("log")
    ax.set_ylim(floor / 2, 60)
    ax.set_xlabel("service speed [km/h]")
    ax.set_ylabel("max |q1| over the last 10 s [mm]\n(values below 1e-7 mm drawn at 1e-7)")
    ax.set_title("Bifurcation diagram: hunting amplitude against speed")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7.5, loc="center left", bbox_to_anchor=(1.01, 0.5))   # outside: never over data
    return save_figure(fig, path, dpi=110)


def figure_frequency(path: Path, sweep_rows: np.ndarray, down: np.ndarray, up: np.ndarray, curve: np.ndarray,
                     v_linear: float) -> Path:
    """Snaking frequency against speed (sweep, branches, linear), and the largest real part."""
    plt = pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
    a1.plot(curve["speed_kmh"], curve["frequency_hz"], "-", color="0.3", label="linear: least-damped mode, |Im| / 2 pi")
    a1.plot(curve["speed_kmh"], curve["hunting_mode_frequency_hz"], "--", color="0.3", lw=1,
            label="linear: the hunting mode, followed from the critical speed")
    h = sweep_rows["hunting"]
    a1.plot(sweep_rows["speed_kmh"][h], sweep_rows["crossing_frequency_hz"][h], "ko", ms=6,
            label="sweep, hunting: q1 zero crossings")
    big = sweep_rows["max_abs_q1_mm"] >= FREQUENCY_FLOOR * 1e3      # below it there is no frequency to draw
    a1.plot(sweep_rows["speed_kmh"][~h & big], sweep_rows["crossing_frequency_hz"][~h & big], "o", mfc="none", mec="C2",
            ms=6, label="sweep, decaying: q1 zero crossings")
    a1.plot(sweep_rows["speed_kmh"][big], sweep_rows["frequency_hz"][big], "x", color="C4", ms=6,
            label="sweep: spectral peak of q1")
    dh = down["hunting"]
    a1.plot(down["speed_kmh"][dh], down["frequency_u_hz"][dh], "v", color="C3", ms=4,
            label="continuation down: largest wheelset")
    uh = up["hunting"]
    a1.plot(up["speed_kmh"][uh], up["frequency_u_hz"][uh], "^", color="C0", ms=4, label="continuation up: largest wheelset")
    a1.axhline(FREQ_PAPER_HZ, color="C1", lw=0.8, ls=":", label="paper: about 2.2 Hz")
    a1.set_ylabel("snaking frequency [Hz]")
    a1.set_ylim(0, 3.5)
    a1.grid(alpha=0.3)
    a1.legend(fontsize=7.5, loc="upper left")
    a2.plot(curve["speed_kmh"], curve["max_real_per_s"], "-", color="0.3", label="least-damped mode")
    a2.plot(curve["speed_kmh"], curve["hunting_mode_real_per_s"], "--", color="0.3", lw=1, label="the hunting mode")
    a2.legend(fontsize=8)
    a2.axhline(0, color="0.5", lw=0.8)
    a2.axvline(v_linear, color="0.5", lw=0.8, ls="--")
    a2.set_ylabel("largest real part of the\neigenvalues [1/s]")
    a2.set_xlabel("service speed [km/h]")
    a2.grid(alpha=0.3)
    return save_figure(fig, path, dpi=110)


def figure_time_histories(path: Path, runs: Mapping[float, np.ndarray], span: float = 10.0,
                          clearance: float | None = None) -> Path:
    """q1, q2, q19, q23 over the last `span` s at each speed: rows q1, q2, q19, q23 and one
    column per speed, numbered like the paper's Figs. 10-21; with `clearance` (d, m) the lines
    q1 = +-d."""
    plt = pyplot()
    speeds = list(runs)
    fig, axes = plt.subplots(4, len(speeds), figsize=(4.2 * len(speeds), 9), sharex="col", squeeze=False)
    for c, s in enumerate(speeds):
        res = runs[s]
        t = res["time"]
        m = t >= t[-1] - span
        for r, (name, label, unit) in enumerate(PAPER_COORDINATES):
            ax = axes[r][c]
            ax.plot(t[m], res[name][m] * 1e3, lw=0.8)
            if name == "q[1]" and clearance is not None:
                for sign in (1, -1):
                    ax.axhline(sign * clearance * 1e3, color="r", ls="--", lw=0.8,
                               label=f"±d = ±{clearance * 1e3:g} mm" if sign > 0 else None)
                ax.legend(fontsize=7, loc="upper right")
            ax.set_title(f"Fig. {10 + 4 * c + r}: {name.replace('[', '').replace(']', '')}, {s:g} km/h", fontsize=9)
            if c == 0:
                ax.set_ylabel(f"{label}\n[{unit}]", fontsize=8)
            ax.grid(alpha=0.3)
        axes[-1][c].set_xlabel("time [s]")
    return save_figure(fig, path, dpi=100)


def figure_poincare(path: Path, runs: Mapping[float, np.ndarray], span: float = 60.0) -> Path:
    """Return maps of the Poincare section (q19 at the upward zero crossings of q1, P_k against
    P_{k+1}) over the last `span` s."""
    plt = pyplot()
    speeds = list(runs)
    fig, axes = plt.subplots(1, len(speeds), figsize=(4.2 * len(speeds), 4), squeeze=False)
    for c, s in enumerate(speeds):
        res = runs[s]
        t = res["time"]
        m = t >= t[-1] - span
        P = poincare_section(t[m], res["q[1]"][m], res["q[19]"][m]) * 1e3
        ax = axes[0][c]
        ax.plot(P[:-1], P[1:], ".", ms=4)
        ax.set_title(f"{s:g} km/h: {len(P)} crossings in {span:g} s", fontsize=9)
        ax.set_xlabel("q19 at crossing k [mm]")
        ax.set_ylabel("q19 at crossing k+1 [mm]")
        ax.grid(alpha=0.3)
    return save_figure(fig, path, dpi=100)


def figure_en14363(path: Path, sweep_rows: np.ndarray, down: np.ndarray, up: np.ndarray) -> Path:
    """The EN 14363-style indicator against speed, with its limit."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot(sweep_rows["speed_kmh"], sweep_rows["sigmaY_rms_kN"], "ko", mfc="none", ms=8, label="sweep")
    ax.plot(down["speed_kmh"], down["sigmaY_rms_kN"], "-v", color="C3", ms=4, lw=0.8, label="continuation down")
    ax.plot(up["speed_kmh"], up["sigmaY_rms_kN"], "-^", color="C0", ms=4, lw=0.8, label="continuation up")
    lim = float(sweep_rows["sigmaY_limit_kN"][np.isfinite(sweep_rows["sigmaY_limit_kN"])][0])
    ax.axhline(lim, color="C1", lw=1, label=f"limit (10 + 2Q0/3)/2 = {lim:.1f} kN")
    ax.set_ylim(bottom=0)
    ax.set_xlabel("service speed [km/h]")
    ax.set_ylabel("max sliding rms of sum Y [kN]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return save_figure(fig, path, dpi=110)


# ------------------------------------------------------------------------------------------------
# the report


def _md_table(header: Sequence[str], rows: Sequence[Sequence]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |" for r in rows]
    return "\n".join(lines)


def _f(x: float, fmt: str = ".3f") -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, fmt)


def wheelsets_text(digits: str) -> str:
    """The flange column: the wheelsets with flange contact, '34' -> '3, 4', '' -> '-' (the table
    stores them as one digit each)."""
    return ", ".join(digits) if digits else "-"


def frequency_text(f: float, amplitude_mm: float, fmt: str = ".3f") -> str:
    """A frequency (Hz) for the tables, "-" when the amplitude it was read from (mm) is below
    FREQUENCY_FLOOR or not finite."""
    if not (isinstance(amplitude_mm, (float, np.floating)) and math.isfinite(amplitude_mm)) \
            or amplitude_mm < FREQUENCY_FLOOR * 1e3:
        return "-"
    return _f(float(f), fmt)


def run_length_text(duration: float) -> str:
    """How a sweep's run length (s) compares with the paper's 1-3 minutes per speed."""
    lo, hi = PAPER_RUN_S
    if duration < lo:
        return (f"The paper ran 1-3 minutes ({lo:g}-{hi:g} s) per speed; {duration:g} s is shorter than the paper's "
                "shortest run, so the speeds near the stability limit may not have settled.")
    if duration > hi:
        return f"The paper ran 1-3 minutes ({lo:g}-{hi:g} s) per speed; {duration:g} s is longer than its longest run."
    where = "its upper end" if duration == hi else "its lower end" if duration == lo else "within that range"
    return f"The paper ran 1-3 minutes ({lo:g}-{hi:g} s) per speed; {duration:g} s is {where}."


def resumed_cases(sweep_dir: Path) -> dict[str, float]:
    """The cases (case key -> recorded run time elapsed_s, s) already finished without error in a
    sweep directory, before this run resumes it: their rows are taken over, not run again."""
    path = sweep_dir / CSV_NAME
    if not path.exists() or path.stat().st_size == 0:
        return {}
    _, rows = read_rows(path)
    out = {}
    for r in rows:
        if not r.get("error"):
            try:
                out[r["case"]] = float(r.get("elapsed_s") or "nan")
            except ValueError:
                out[r["case"]] = float("nan")
    return out


#: the file in a report's folder that records what the report was made with (FMU, settings)
REPORT_SETTINGS = "report_settings.json"


class EarlierResults(ValueError):
    """The output folder holds results of an earlier report made with other settings; they are
    kept unless the caller asks to replace them (``force``)."""


def _retire_stale_sweep(d: Path, fmu: Path, duration: float, set_names: Sequence[str], force: bool) -> None:
    """Keep DIR/sweep when it was made with this FMU build, duration and parameters (an
    interrupted report resumes from it). When it was made otherwise, refuse (EarlierResults),
    or with `force` move it aside to sweep.previous (replacing an older sweep.previous), so that
    the report never mixes its rows with this run's."""
    meta = d / META_NAME
    if not meta.exists():
        return
    old = json.loads(meta.read_text())
    if (old.get("fmu_sha256") == fmu_digest(fmu) and old.get("duration_s") == float(duration)
            and old.get("set_names") == list(set_names)):
        return
    if not force:
        raise EarlierResults(f"out: {d} holds the sweep of an earlier report made with another FMU build, duration "
                             f"or parameters ({old.get('duration_s')} s, {old.get('set_names')}); it is kept "
                             "unless forced (then moved to sweep.previous), or use another output folder")
    prev = d.with_name(d.name + ".previous")
    if prev.exists():
        shutil.rmtree(prev)
    d.rename(prev)


def _kept_continuations(d: Path, settings: Mapping, down_speeds: Sequence[float], up_speeds: Sequence[float],
                        force: bool) -> str:
    """The folder where the report's continuations keep each speed as it finishes (BranchStore),
    so that an interrupted report resumes them from their last kept state (open_keep_dir). Kept
    speeds of other settings are refused (EarlierResults), or with `force` removed, so that a
    branch never continues from another run's state."""
    try:
        return open_keep_dir(d, settings, down_speeds, up_speeds)
    except SettingsMismatch as exc:
        if not force:
            raise EarlierResults(f"out: {d} holds the continuation speeds of an earlier report made with other "
                                 f"settings ({', '.join(exc.differences) or 'unreadable'}); they are kept unless "
                                 "forced (then removed), or use another output folder") from None
    shutil.rmtree(d)
    return open_keep_dir(d, settings, down_speeds, up_speeds)


def make_report(out: Path | str, *, duration: float = 180.0, speeds_kmh: Sequence[float] = PAPER_SPEEDS,
                dwell: float = 60.0, up_dwell: float = 120.0, bottom_kmh: float = 60.0, step_kmh: float = 10.0,
                fine_step_kmh: float = 2.0, workers: int | None = None, scheduler: str | None = None,
                start_values: Mapping[str, float] | None = None, fmu: Path | str | None = None,
                progress: bool = True, force: bool = False, fmi_version: int | str | None = None) -> Path:
    """Run every analysis and write DIR/report.md with its figures; returns the report's path.

    duration: simulated time per sweep speed (s; the paper: 1-3 minutes). speeds_kmh: the sweep.
    dwell / up_dwell: time per speed of the downward / upward continuation (s); the downward one
    is repeated with 2 * dwell. bottom_kmh: where the downward continuation ends; step_kmh its
    speed step, fine_step_kmh the step of the boundary refinement. workers / scheduler: as for
    the sweep. start_values: parameter overrides (SI) for everything. force: replace a finished
    report in DIR made with other settings (DIR/report_settings.json) and move aside a sweep made
    there with other settings; without it both are kept and EarlierResults is raised before
    anything runs. The same settings again regenerate the report, resuming its sweep.
    fmi_version: 2 or 3, the FMI version of the vehicle FMU every analysis runs (None: that of
    `fmu`, or 2 for the default FMU); the report states it."""
    t_start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = resolve(fmu, fmi_version_for(fmu, fmi_version))
    sv = check_start_values(dict(start_values or {}), path)
    speeds = [float(s) for s in speeds_kmh]
    if not speeds:
        raise ValueError("no sweep speeds")
    made_with = dict(fmu_sha256=fmu_digest(path), duration_s=float(duration), speeds_kmh=speeds, dwell_s=float(dwell),
                     up_dwell_s=float(up_dwell), bottom_kmh=float(bottom_kmh), step_kmh=float(step_kmh),
                     fine_step_kmh=None if fine_step_kmh is None else float(fine_step_kmh), start_values=sv)
    settings_file = out / REPORT_SETTINGS
    earlier = json.loads(settings_file.read_text()) if settings_file.exists() else None
    if (out / "report.md").exists() and earlier != made_with and not force:
        raise EarlierResults(f"out: {out} holds a finished report (report.md) made with other settings or another "
                             f"FMU build ({REPORT_SETTINGS}); it is kept unless forced, or use another output folder")
    _retire_stale_sweep(out / "sweep", path, duration, list(sv), force)
    settings_file.write_text(json.dumps(made_with, indent=2))
    timing = {}

    def log(msg: str) -> None:
        if progress:
            print(msg, flush=True)

    # 1. linear
    t0 = time.perf_counter()
    lc = linear_critical_speed(sv, path)
    grid = np.arange(60.0, 300.0 + 1e-9, 1.0)
    curve = damping_curve(grid, sv, path)
    mode = track_mode(grid, lc.speed_kmh, lc.eigenvalue, sv, path)
    both = np.zeros(len(grid), dtype=curve.dtype.descr + [("hunting_mode_real_per_s", float),
                                                          ("hunting_mode_frequency_hz", float)])
    for name in curve.dtype.names:
        both[name] = curve[name]
    both["hunting_mode_real_per_s"], both["hunting_mode_frequency_hz"] = mode["real_per_s"], mode["frequency_hz"]
    curve = both
    write_table(out / "linear.csv", curve)
    checks = [mode_growth(lc.speed_kmh + dv, 40.0, 2e-5, sv, path) for dv in (-2.0, 2.0)]
    timing["linear analysis"] = time.perf_counter() - t0
    log(f"linear critical speed {lc.speed_kmh:.2f} km/h, {lc.frequency_hz:.3f} Hz")

    # 2. the nonlinear continuations run in the background while the sweep runs
    kick = Kick()
    settings = branch_settings(dwell=dwell, up_dwell=up_dwell, window=10.0, output_interval=0.01, start_values=sv, fmu=path,
                               fine_step_kmh=fine_step_kmh, kick=kick)
    top = max(speeds)
    down_speeds = speed_grid(top, bottom_kmh, step_kmh)
    up_speeds = speed_grid(top, min(speeds), step_kmh)[::-1]
    check = dict(settings, dwell=2 * float(dwell), first_dwell=2 * float(dwell))
    # each branch keeps its speeds as they finish: an interrupted report resumes them
    keep = _kept_continuations(out / KEPT_DIR, settings, down_speeds, up_speeds, force)
    keep_check = _kept_continuations(out / f"{KEPT_DIR}_2x_dwell", check, down_speeds, [], force)
    taken_over = sum(kept_speeds(keep).values()) + sum(kept_speeds(keep_check).values())
    t0 = time.perf_counter()
    with branch_pool(2) as pool:          # its workers are ended at once on an interruption or an error
        # in_worker: the branches' warnings come back to be shown here, as the command line shows them
        jobs = {"down": pool.apply_async(in_worker, (branch_job, "down", down_speeds, settings, keep)),
                "up": pool.apply_async(in_worker, (branch_job, "up", up_speeds, settings, keep)),
                "down_check": pool.apply_async(in_worker, (branch_job, "down", down_speeds, check, keep_check))}
        # 3. the sweep
        t1 = time.perf_counter()
        before = resumed_cases(out / "sweep")
        log(f"sweep: {len(speeds)} speeds x {duration:g} s -> {out / 'sweep'}")
        rows = sweep(speeds, out / "sweep", duration=duration, sets=dict(sv), workers=workers, scheduler=scheduler,
                     fmu=path, progress=progress)
        wanted = {c["case"] for c in make_cases(speeds, dict(sv))}
        rows = rows[np.array([c in wanted for c in rows["case"]], bool)]     # this report's cases only
        rows = rows[np.argsort(rows["speed_kmh"], kind="stable")]
        failed = [(float(r["speed_kmh"]), r["error"]) for r in rows if r["error"]]
        rows = rows[np.array([not r["error"] for r in rows], bool)] if failed else rows
        timing["sweep"] = time.perf_counter() - t1
        resumed = [c for c in rows["case"] if c in before]
        resumed_info = dict(cases=len(resumed), total=len(rows),
                            elapsed_s=float(np.nansum([before[c] for c in resumed])) if resumed else 0.0,
                            recorded=bool(resumed) and all(math.isfinite(before[c]) for c in resumed),
                            continuation_speeds=taken_over)
        # 4. time histories at the paper's speeds (the sweep keeps no time series: run again)
        t1 = time.perf_counter()
        runs = {s: simulate(s, duration, 0.01, start_values=sv, outputs=["q[1]", "q[2]", "q[19]", "q[23]"],
                            fmu=path, progress=False) for s in HISTORY_SPEEDS}
        timing["time histories"] = time.perf_counter() - t1
        log("continuations ...")
        down, up, down_check = (worker_result(f"continuation {name}", jobs[name].get())
                                for name in ("down", "up", "down_check"))
        timing["continuations (in parallel with the above)"] = time.perf_counter() - t0
    for name, br in (("continuation_down.csv", down), ("continuation_up.csv", up),
                     ("continuation_down_2x_dwell.csv", down_check)):
        write_table(out / name, br)
    crit = nonlinear_critical(down, up)
    crit_check = nonlinear_critical(down_check, None)
    d = model_parameter("d", sv, path)

    # 5. figures
    figs = dict(
        bifurcation=figure_bifurcation(out / "bifurcation.png", rows, down, up, down_check=down_check, v_linear=lc.speed_kmh,
                                        clearance=d, down_speeds=down_speeds, up_speeds=up_speeds),
        frequency=figure_frequency(out / "frequency.png", rows, down, up, curve, lc.speed_kmh),
        histories=figure_time_histories(out / "time_histories.png", runs, clearance=d),
        poincare=figure_poincare(out / "poincare.png", runs),
        en14363=figure_en14363(out / "en14363.png", rows, down, up),
    )
    concl = conclusions(rows, lc.speed_kmh, d)
    timing["total"] = time.perf_counter() - t_start

    # 6. the text
    p = model_start_values(path)
    p.update(sv)
    text = _render(ReportData(
        sweep=rows, failed=failed, down=down, up=up, critical=crit, critical_check=crit_check,
        linear=lc, mode_checks=checks, curve=curve, conclusions=concl, figures=figs, timing=timing,
        settings=dict(duration=duration, dwell=dwell, up_dwell=up_dwell, step=step_kmh, fine=fine_step_kmh,
                      bottom=bottom_kmh, top=top, kick=kick, d=d, params=p, overrides=sv, resumed=resumed_info,
                      guid=read_interface(path).guid, fmi_version=read_interface(path).fmiVersion)))
    report = out / "report.md"
    report.write_text(text)
    return report


@dataclass
class ReportData:
    """What the report's text is written from, all measured in the run that writes it (but the
    resumed sweep rows, which settings['resumed'] counts): the sweep rows (by speed, failed cases
    left out) and the failed ones (speed, error), the continuation branches and what they show
    (critical_check: the downward branch with twice the dwell), the linear analysis and its
    time-domain checks, the damping curve, the paper's conclusions against the rows, the
    figures' paths, the wall times (s) and the settings (durations s, speeds km/h, the kick, d m,
    the parameters and overrides SI, the FMU's GUID, and resumed: cases taken over from an
    earlier run, total cases, their recorded elapsed_s summed, whether every one was recorded)."""
    sweep: np.ndarray
    failed: list
    down: np.ndarray
    up: np.ndarray
    critical: NonlinearCritical
    critical_check: NonlinearCritical
    linear: LinearCritical
    mode_checks: list[ModeGrowth]
    curve: np.ndarray
    conclusions: list
    figures: dict
    timing: dict
    settings: dict


def hunting_onset_text(latest_s: float, speed_kmh: float, duration: float, window: float = 10.0) -> str:
    """How long the latest-starting hunting speed had between its first flange contact
    (latest_s, s) and the last `window` s of its `duration` s run."""
    lead = duration - window - latest_s
    head = (f"Sweep, unstable speeds: flange contact starts by t = {latest_s:.1f} s at the latest ({speed_kmh:g} km/h, "
            "nearest the stability limit), ")
    if lead >= 0:
        return head + f"leaving {lead:.0f} s of flange-bounded motion before the last {window:g} s window."
    return head + (f"inside the last {window:g} s window: there the window holds the onset of hunting, not "
                   "flange-bounded motion, and the run is too short for its amplitude.")


def steadiness_text(hunt: np.ndarray) -> str:
    """Whether the hunting rows' q1 envelope is quasi-steady (changes by less than
    DECAY_FRACTION across the window), with the speeds where it is not."""
    change = np.abs(hunt["envelope_change"])
    if bool(np.all(hunt["steady"])):
        return (f"Across the window the envelope of q1 changes by at most {np.nanmax(change):.1%} at every hunting "
                "speed: a quasi-steady amplitude.")
    bad = hunt[~hunt["steady"]]
    return (f"The envelope of q1 is quasi-steady (changes by less than {DECAY_FRACTION:.0%} across the window) at "
            f"{int(np.sum(hunt['steady']))} of {len(hunt)} hunting speeds; not at "
            + ", ".join(f"{v:g}" for v in bad["speed_kmh"])
            + f" km/h, where it changes by up to {np.nanmax(np.abs(bad['envelope_change'])):.1%}.")


def resumed_sentence(resumed: Mapping | None) -> str:
    """The report's opening claim about where its numbers come from: all from this run, or all
    but the sweep speeds resumed from an earlier run in the same folder."""
    n = resumed.get("cases", 0) if resumed else 0
    m = resumed.get("continuation_speeds", 0) if resumed else 0
    if not n and not m:
        return "Every number below was measured in this run."
    parts = []
    if n:
        parts.append(f"{n} of the {resumed['total']} sweep speeds: those were resumed from an earlier run in the "
                     "same folder (the same FMU, run length and parameters) and taken over, not run again (see the "
                     "timing table)")
    if m:
        parts.append(f"{_n(m, 'continuation speed')} kept by an earlier run in the same folder (the same settings), "
                     "from whose end state the continuations went on (a continuation is deterministic: the rows are "
                     "those of a run without the break)")
    return "Every number below was measured in this run, except " + "; and ".join(parts) + "."


def timing_table(timing: Mapping[str, float], resumed: Mapping | None) -> str:
    """The wall-time table (s). After a resume the sweep's row says how many of its speeds ran in
    this run, and the resumed ones get their own row, with the per-case run times recorded by the
    earlier run (summed: those cases ran in parallel, so this is not a wall time)."""
    lines = ["| part | wall time [s] |", "|---|---|"]
    n = resumed.get("cases", 0) if resumed else 0
    for name, t in timing.items():
        if name == "sweep" and n:
            ran = resumed["total"] - n
            lines.append(f"| sweep, {_n(ran, 'speed')} computed in this run | {t:.1f} |")
            old = (f"{resumed['elapsed_s']:.1f} summed over the cases, recorded by that run" if resumed.get("recorded")
                   else "not recorded")
            lines.append(f"| sweep, {_n(n, 'speed')} resumed from an earlier run (not run again) | - ({old}) |")
        else:
            lines.append(f"| {name} | {t:.1f} |")
    return "\n".join(lines)


def _render(r: ReportData) -> str:
    rows, failed, down, up = r.sweep, r.failed, r.down, r.up
    crit, crit_check, lc, checks, curve = r.critical, r.critical_check, r.linear, r.mode_checks, r.curve
    concl, figs, timing, s = r.conclusions, r.figures, r.timing, r.settings
    p = s["params"]
    L = []
    add = L.append
    add("# Hunting stability of the Klasztorny (2004) Shinkansen vehicle model\n")
    add(f"Written by `python -m railfmu report` (railfmu {__version__}, FMU {s['guid']}, FMI {s['fmi_version']}) on "
        f"{datetime.datetime.now().isoformat(timespec='seconds')}; {timing['total']:.0f} s wall time. "
        + resumed_sentence(s.get("resumed")) + "\n")
    if s["overrides"]:
        add("Parameter overrides: " + ", ".join(f"`{k} = {v:g}`" for k, v in s["overrides"].items()) + "\n")

    # settings
    add("## Settings and run lengths\n")
    add(f"- Model: docs/model.md with the paper's Table 1; numerics h = {p['h']:g} s, lambda = {p['lambda']:g} m/s, "
        f"epsilon = {p['epsilon']:g} N (the paper's); flange clearance d = {s['d'] * 1e3:g} mm.")
    add(f"- **Sweep** (the paper's protocol): {len(rows)} speeds {rows['speed_kmh'].min():g}-{rows['speed_kmh'].max():g} km/h, "
        f"each run **{s['duration']:g} s** from the paper's initial disturbance q'23(0) = {p['qd_start[23]']:g} rad/s; "
        "amplitudes, frequencies and the motion class from the **last 10 s**. Data: `sweep/sweep.csv`.")
    add(f"- **Continuation down**: one FMU instance from {s['top']:g} to {s['bottom']:g} km/h in {s['step']:g} km/h steps, "
        f"**{s['dwell']:g} s per speed**, the state kept from speed to speed (tunable `v`), started with the paper's "
        f"disturbance at {s['top']:g} km/h; "
        + (f"the speeds below the last hunting one refined in {s['fine']:g} km/h steps from its saved FMU state. "
           if s["fine"] else "no refinement below the last hunting speed. ")
        + f"Repeated with **{2 * s['dwell']:g} s per speed**. Data: `continuation_down*.csv`.")
    k = s["kick"]
    add(f"- **Continuation up**: from straight running at {rows['speed_kmh'].min():g} km/h to {s['top']:g} km/h, "
        f"**{s['up_dwell']:g} s per speed**; every speed step begins with the same small disturbance, a lateral "
        f"misalignment of the rails of {k.amplitude_m * 1e3:g} mm (1 - cos over {k.length_m:g} m) that each wheelset meets "
        f"through the FMU's rail inputs. Data: `continuation_up.csv`.\n")
    add("### Why the runs are long enough\n")
    hunt = rows[rows["hunting"]]
    stab = rows[rows["motion"] == "stable"]
    if len(hunt):
        i = int(np.nanargmax(hunt["first_flange_s"]))
        latest, at = float(hunt["first_flange_s"][i]), float(hunt["speed_kmh"][i])
        add("- " + hunting_onset_text(latest, at, s["duration"]) + " " + steadiness_text(hunt))
    if len(stab):
        add(f"- Sweep, stable speeds: by the last window max |q1| is at most {np.max(stab['max_abs_q1_mm']):.3g} mm "
            f"(from {np.min(stab['max_abs_q1_run_mm']):.2f}-{np.max(stab['max_abs_q1_run_mm']):.2f} mm after the initial "
            + (f"disturbance) and still falling by at least {-np.max(stab['envelope_change']):.0%} across the window: "
               "snaking dies out." if np.all(stab["envelope_change"] <= -DECAY_FRACTION) else
               f"disturbance); each either decays by >= {DECAY_FRACTION:.0%} across the window or lies below "
               f"{VEHICLE_FLOOR * 1e3:g} mm."))
    slow = rows[(~rows["hunting"]) & (rows["motion"] != "stable")]
    if len(slow):
        add(f"- **Not settled** at {', '.join(f'{v:g}' for v in slow['speed_kmh'])} km/h: neither decayed nor hunting "
            "by the end of the run; a longer run is needed there.")
    add("- " + run_length_text(s["duration"]))
    add(f"- Continuations: the downward boundary (lowest hunting speed) is {_f(crit.down_last_hunting, 'g')} km/h with "
        f"{s['dwell']:g} s per speed and {_f(crit_check.down_last_hunting, 'g')} km/h with {2 * s['dwell']:g} s per speed.")
    above = curve[curve["max_real_per_s"] > 0]
    if len(above) and crit.up_onset is not None:
        v1 = float(np.ceil(lc.speed_kmh / s["step"]) * s["step"])
        sig = float(np.interp(v1, curve["speed_kmh"], curve["max_real_per_s"]))
        if sig > 0:
            t_grow = math.log(0.9 * s["d"] / k.amplitude_m) / sig
            add(f"- The upward onset depends on the dwell: a disturbance grows at the least-damped eigenvalue's real part, "
                f"{sig:.4f} 1/s at {v1:g} km/h (the first grid speed above the linear limit), so the {k.amplitude_m * 1e3:g} mm "
                f"kick needs about {t_grow:.0f} s to reach 0.9 d there (against {s['up_dwell']:g} s per speed); the upward "
                "onset is an upper bound of the speed where straight running loses stability, the linear critical speed "
                "its lower bound.")
    add("")
    if failed:
        add("**Failed sweep cases** (left out of everything below): "
            + "; ".join(f"{v:g} km/h: {e}" for v, e in failed) + "\n")
    add(timing_table(timing, s.get("resumed")))
    add("")

    # linear
    add("## Linear stability\n")
    add("Eigenvalues of the model linearised about straight running (Coulomb friction in its smoothed zone, creep "
        "slope mu P / lambda per wheel; matrices from the FMU's C code through `railfmu_linear_system`):\n")
    add(f"- **Linear critical speed {lc.speed_kmh:.2f} km/h**, hunting frequency there **{lc.frequency_hz:.3f} Hz** "
        f"(eigenvalue {lc.eigenvalue.real:+.2e} {lc.eigenvalue.imag:+.3f}i 1/s).")
    add("- Check in the time domain: the FMU started on the least-damped mode (2e-5 m) "
        + "; ".join(f"at {c.speed_kmh:.2f} km/h changes its envelope at {c.rate_fmu:+.4f} 1/s and runs at "
                    f"{c.frequency_fmu:.3f} Hz (eigenvalue: {c.rate_eig:+.4f} 1/s, {c.frequency_eig:.3f} Hz)" for c in checks)
        + ".")
    add(f"- From 60 to 300 km/h (`linear.csv`) the least-damped real part goes from {curve['max_real_per_s'][0]:+.3f} to "
        f"{curve['max_real_per_s'][-1]:+.3f} 1/s.\n")
    add(f"![frequency and damping against speed]({figs['frequency'].name})\n")

    # sweep
    add("## Speed sweep (the paper's protocol)\n")
    add(f"Motion classes (`railfmu.classify`): **stable** when the q1 envelope falls by >= {DECAY_FRACTION:.0%} across "
        f"the window with R^2 >= {DECAY_R2} (or stays below {VEHICLE_FLOOR * 1e3:g} mm), else **transient** when it "
        f"grows by >= {DECAY_FRACTION:.0%} or its last third's amplitude differs from the first third's by >= "
        f"{TRANSIENT_FRACTION:.0%} (not settled), else **periodic** when the "
        f"Poincare section (q19 at the upward zero crossings of q1) repeats within {SECTION_SPREAD} of q19's range for "
        f"some period of 1-{MAX_PERIOD} crossings, else **irregular**. **Hunting**: some wheelset reaches "
        f"{HUNTING_FRACTION:.0%} of d in the last {HUNTING_TAIL:g} s. Frequencies are printed as - where max |q1| "
        f"of the window is below {FREQUENCY_FLOOR * 1e3:g} mm (no snaking left to measure); the flange column "
        "lists the wheelsets with flange contact in the window.\n")
    tab = []
    for r in rows:
        tab.append([f"{r['speed_kmh']:g}", r["motion"], _f(r["max_abs_q1_mm"], ".3g"), _f(r["rms_q1_mm"], ".3g"),
                    wheelsets_text(r["flange_wheelsets"]), frequency_text(r["crossing_frequency_hz"], r["max_abs_q1_mm"]),
                    frequency_text(r["frequency_hz"], r["max_abs_q1_mm"]),
                    f"{_f(r['section_spread'], '.4f')} / {int(r['section_period']) if np.isfinite(r['section_period']) else '-'}",
                    _f(r["envelope_change"], "+.1%"), _f(r["first_flange_s"], ".1f"), _f(r["sigmaY_rms_kN"], ".1f")])
    add(_md_table(["v [km/h]", "motion", "max abs q1 [mm]", "rms q1 [mm]", "flange (wheelsets)", "f crossings [Hz]",
                   "f spectral [Hz]", "section spread / period", "envelope change", "first flange [s]",
                   "sum Y rms [kN]"], tab))
    add("")
    add(f"![bifurcation diagram]({figs['bifurcation'].name})\n")

    # nonlinear
    add("## Nonlinear critical speed and hysteresis\n")
    add(f"- **Downward**: hunting (flange-bounded) persists down to **{_f(crit.down_last_hunting, 'g')} km/h** and is gone at "
        f"{_f(crit.down_first_quiet, 'g')} km/h ({s['dwell']:g} s per speed); with {2 * s['dwell']:g} s per speed down to "
        f"{_f(crit_check.down_last_hunting, 'g')} km/h. **Nonlinear critical speed: {_f(crit.speed_kmh, 'g')} km/h**, against "
        f"the linear {lc.speed_kmh:.1f} km/h.")
    add(f"- **Upward**: straight running holds up to {_f(crit.up_last_quiet, 'g')} km/h; hunting starts at "
        f"**{_f(crit.up_onset, 'g')} km/h**.")
    if crit.hysteresis_kmh is not None:
        add(f"- **Hysteresis**: between {_f(crit.down_last_hunting, 'g')} and {_f(crit.up_onset, 'g')} km/h "
            f"(**{crit.hysteresis_kmh:g} km/h** wide) both straight running and hunting were found.")
    # which truck hunts at the bottom of the downward branch
    d_mm = s["d"] * 1e3
    h = down[down["hunting"]]
    rear_only = (h["max_abs_q1_mm"] < 0.5 * d_mm) & np.array([not set(w) & {"1", "2"} for w in h["flange_wheelsets"]], bool)
    if len(h) and rear_only[np.argmin(h["speed_kmh"])]:
        order = np.argsort(h["speed_kmh"])
        n = 0
        while n < len(order) and rear_only[order[n]]:
            n += 1
        sel = h[order[:n]]
        add(f"- At the bottom of the downward branch, {sel['speed_kmh'].min():g}-{sel['speed_kmh'].max():g} km/h, only "
            f"the rear truck hunts (flange contact of wheelsets {', '.join(sorted(set(''.join(sel['flange_wheelsets']))))} "
            f"only); the front truck follows with max |q1| {sel['max_abs_q1_mm'].min():.2f}-{sel['max_abs_q1_mm'].max():.2f} mm, "
            f"at {np.nanmin(sel['frequency_u_hz']):.2f}-{np.nanmax(sel['frequency_u_hz']):.2f} Hz.")
    add("")
    tab = []
    for name, br in (("down", down), ("up", up)):
        for r in br:
            tab.append([name, f"{r['speed_kmh']:g}", "yes" if r["hunting"] else "no", r["motion"], _f(r["max_abs_q1_mm"], ".3g"),
                        _f(r["max_abs_u_mm"], ".3g"), wheelsets_text(r["flange_wheelsets"]),
                        frequency_text(r["frequency_u_hz"], r["max_abs_u_mm"]),
                        _f(r["sigmaY_rms_kN"], ".1f")])
    add("<details><summary>Continuation rows</summary>\n")
    add(_md_table(["branch", "v [km/h]", "hunting", "motion (q1)", "max abs q1 [mm]", "max abs u_j [mm]",
                   "flange (wheelsets)", "f largest wheelset [Hz]", "sum Y rms [kN]"], tab))
    add("\n</details>\n")

    # time histories
    add("## Time histories at 230, 250 and 270 km/h (the paper's Figs. 10-21)\n")
    add(f"The last 10 s of the {s['duration']:g} s runs of the sweep (rerun; the sweep keeps no time series). Below, the "
        "Poincare return maps over the last 60 s: a periodic motion is a few points, an irregular one a cloud.\n")
    add(f"![time histories]({figs['histories'].name})\n")
    add(f"![Poincare return maps]({figs['poincare'].name})\n")

    # EN 14363
    lim = float(rows["sigmaY_limit_kN"][0])
    add("## EN 14363-style instability indicator\n")
    add(f"Per wheelset the sum of guiding forces (`wheelset[j].railFy`), band-passed to f0 +- {EN_BAND_HZ:g} Hz around the "
        f"run's snaking frequency, rms over {EN_WINDOW_M:g} m windows stepped by {EN_STEP_M:g} m, the largest over the "
        f"wheelsets and the last 10 s; limit (10 + 2Q0/3)/2 = **{lim:.2f} kN** (2Q0 = "
        f"{(2 * lim - 10) * 3:.1f} kN). The window length and step are as docs/references.md quotes them, marked "
        "'verify' there and not confirmed from the standard itself (README.md, 'Stability analysis').\n")
    hs = rows[rows["hunting"]]
    if len(hs):
        exc = hs[hs["en14363_exceeded"]]
        add(f"- Hunting sweep speeds: {np.min(hs['sigmaY_rms_kN']):.1f}-{np.max(hs['sigmaY_rms_kN']):.1f} kN; above the "
            f"limit at {len(exc)} of {len(hs)} ({', '.join(f'{v:g}' for v in exc['speed_kmh']) or 'none'} km/h).")
    ns = rows[~rows["hunting"]]
    if len(ns):
        add(f"- Non-hunting sweep speeds: at most {np.max(ns['sigmaY_rms_kN']):.3g} kN.")
    add("")
    add(f"![EN 14363 indicator]({figs['en14363'].name})\n")

    # conclusions
    add("## The paper's conclusions against this model\n")
    add(_md_table(["#", "the paper (Klasztorny 2004)", "measured here", "verdict"],
                  [[n, CONCLUSIONS[n], text, "**agrees**" if ok else "**differs**"] for n, ok, text in concl]))
    add("")
    add("Criteria: (1) every sweep speed 160-220 km/h classified stable; (2) every sweep speed 230-300 km/h hunting with "
        f"flange contact, max |u| <= d + 0.5 mm, max |q19| < {BODY_LIMIT_D:g} d; (3) the motion classes at 230/250/270 km/h; "
        f"(4) mean zero-crossing frequency of q1 over the hunting speeds 230-300 km/h within {FREQ_TOL:.0%} of "
        f"{FREQ_PAPER_HZ} Hz and its spread below {FREQ_TOL:.0%} of the mean; (5) the linear critical speed and the "
        "sweep's change from stable to hunting both between 220 and 230 km/h.\n")
    if crit.down_last_hunting is not None and crit.down_last_hunting < 160:
        add(f"Conclusion 1 holds for the paper's protocol (each speed started from the same small disturbance) but not "
            f"globally: continued from hunting at a higher speed, the vehicle keeps hunting down to "
            f"{crit.down_last_hunting:g} km/h. Straight running is asymptotically stable below the linear critical "
            "speed, but it is not the only attractor.\n")
    return "\n".join(L) + "\n"

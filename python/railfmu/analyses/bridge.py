"""Bridge crossings as a bridge engineer assesses them: the deck's natural frequencies and the
frequency up to which EN 1991-2 counts deck accelerations, one crossing's summary (deflection,
deck acceleration, wheel loads, Y/Q) and the resonance curve over speeds. SI units; speeds in
km/h where the names say so. Limits and formulas: railfmu.analyses.assessment, docs/references.md."""
from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from ..core.errors import ParameterError, SimulationError
from ..core.fmu import WHEELSETS, fmu_path
from ..core.results import CSV_FORMAT
from ..core.validation import positive
from ..core.units import KMH
from ..cosim.trains import BRIDGE_RECORD, VEHICLE_SPACING, CosimResult, cosimulate, start_values_of
from .assessment import (DECK_LIMIT_BALLASTED, YQ_ACCEPTANCE, bridge_frequencies, deck_acceleration, nadal_limit,
                         resonance_speeds, wheel_safety, yq_maxima)
from .resume import SettingsMismatch, atomic_write, check_settings, file_digest, remove_tmp_files

#: the vehicle outputs a bridge summary reads (wheel loads and forces)
WHEEL_RECORD = ([f"wheelset[{j}].{s}" for j in WHEELSETS for s in ("P_1", "P_2", "P_h1", "P_h2", "F_y1", "F_y2")]
                + ["minWheelLoad", "maxFlangeForce"])

#: EN 1991-2 counts deck accelerations up to max(30 Hz, 1.5 n0, n3) (docs/references.md: verify)
EN_MIN_CUTOFF_HZ = 30.0
#: communication steps H per period of the highest deck frequency counted, and per passage of the
#: shortest axle spacing, below which a crossing's peaks are not resolved (README, "Bridges":
#: the measured effect of H)
STEPS_PER_MODE_PERIOD = 10
STEPS_PER_AXLE_PASSAGE = 10


class CrossingFailed(SimulationError):
    """A crossing of a resonance curve failed (an FMU refused a step): ``speed_kmh`` is its speed;
    status, time, log and partial are the failure's (SimulationError)."""

    def __init__(self, message: str, speed_kmh: float = math.nan, cause: SimulationError | None = None):
        super().__init__(message, cause.status if cause else "failed", cause.time if cause else None,
                         cause.log if cause else ())
        self.speed_kmh = float(speed_kmh)
        self.partial = cause.partial if cause else None


def _run_crossing(crossing: Callable[[float], tuple], speed_kmh: float) -> tuple:
    """crossing(speed_kmh), a failure raised as CrossingFailed naming the speed."""
    try:
        return crossing(speed_kmh)
    except SimulationError as exc:
        raise CrossingFailed(f"the crossing at {speed_kmh:g} km/h failed: {exc}", speed_kmh, exc) from exc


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
    for name, unit in (("L", "m"), ("EI_z", "N.m2"), ("m", "kg/m")):
        positive(name, p[name], unit)        # as the Bridge FMU refuses them, before the formula does
    n = p["nModes"]
    if not (isinstance(n, (int, float)) and math.isfinite(n) and n == int(n) and n >= 1):
        raise ParameterError(f"nModes = {n!r} must be an integer >= 1 (sine modes per bending direction)", "nModes")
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


#: the fields of a resonance curve's rows
CURVE_DTYPE = [("speed_kmh", float), ("peak_acceleration", float), ("peak_deflection", float), ("max_YQ", float),
               ("max_unloading_ratio", float), ("min_wheel_load", float), ("max_flange_force", float)]


def resonance_curve(n_vehicles: int, speeds_kmh: Sequence[float], duration: float | None = None, *,
                    bridge: Mapping[str, float] | None = None, track_at=None, flange_angle: float = 70.0,
                    flange_mu: float = 0.36, on_speed=None, csv: Path | str | None = None,
                    done: Mapping[float, Sequence[float]] | None = None, **cosim_kwargs) -> np.ndarray:
    """Peak deck acceleration (m/s^2, low-passed as EN 1991-2 counts it), peak deflection (m)
    and largest Y/Q of a crossing at each speed (km/h) of a train of `n_vehicles`, with the
    wheel-unloading ratio, lowest wheel load (N) and largest flange force (N) of
    assessment.wheel_safety: a structured array speed_kmh, peak_acceleration, peak_deflection,
    max_YQ, max_unloading_ratio, min_wheel_load, max_flange_force (CURVE_DTYPE). track_at(speed
    m/s) gives each crossing's track (None: rigid); on_speed(row) is called after each speed; with
    `csv`, each row is also appended to that file as soon as its speed is done (header: the field
    names, SI), so that a failure or an interruption keeps the speeds finished; `done` maps speeds
    (km/h) to rows already computed with the same settings (CrossingLog.done), which are taken as
    they are instead of being run again (on_speed and `csv` see only the crossings run now);
    cosim_kwargs go to cosimulate (H, method, lead_in, vehicle_start_values)."""
    crossing = crossing_peaks(n_vehicles, duration, bridge=bridge, track_at=track_at, flange_angle=flange_angle,
                              flange_mu=flange_mu, **cosim_kwargs)
    if csv is not None:
        Path(csv).write_text(",".join(n for n, _ in CURVE_DTYPE) + "\n")
    rows = []
    for s in speeds_kmh:
        if done is not None and float(s) in done:
            rows.append(tuple(float(x) for x in done[float(s)]))
            continue
        rows.append(_run_crossing(crossing, float(s)))
        if csv is not None:     # each speed as it finishes: an interruption keeps what was computed
            with open(csv, "a") as f:
                f.write(",".join([CSV_FORMAT] * len(CURVE_DTYPE)) % tuple(float(x) for x in rows[-1]) + "\n")
        if on_speed is not None:
            on_speed(rows[-1])
    return np.array(rows, dtype=CURVE_DTYPE)


def crossing_peaks(n_vehicles: int, duration: float | None = None, *, bridge: Mapping[str, float] | None = None,
                   track_at=None, flange_angle: float = 70.0, flange_mu: float = 0.36,
                   **cosim_kwargs) -> Callable[[float], tuple]:
    """A function of the speed (km/h) that runs one crossing and returns its row of a resonance
    curve (speed_kmh, peak_acceleration m/s^2, peak_deflection m, max_YQ, max_unloading_ratio,
    min_wheel_load N, max_flange_force N); arguments as resonance_curve."""
    f_cut = acceleration_cutoff(deck_frequencies(bridge))

    def crossing(speed_kmh: float) -> tuple:
        track = track_at(speed_kmh / KMH) if track_at is not None else None
        r = cosimulate(n_vehicles, speed_kmh, duration, bridge=dict(bridge or {}), track=track,
                       vehicle_record=WHEEL_RECORD, bridge_record=BRIDGE_RECORD, **cosim_kwargs)
        sm = bridge_summary(r, f_cut, flange_angle, flange_mu)
        sf = wheel_safety(r.vehicles, cosim_kwargs.get("vehicle_start_values"), flange_angle, flange_mu)
        return (speed_kmh, sm["max_deck_acceleration_ms2"], sm["max_deflection_m"], sm["max_YQ"],
                sf["max_unloading_ratio"], sf["min_wheel_load_N"], sf["max_flange_force_N"])
    return crossing


def golden_section_max(f: Callable[[float], float], lo: float, hi: float, tol: float) -> list[tuple[float, float]]:
    """Golden-section search for the maximum of f on [lo, hi] until the bracket is at most
    `tol` wide; returns every (x, f(x)) evaluated (the maximum among them lies in the last
    bracket, within `tol` of the maximum of a unimodal f)."""
    g = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = float(lo), float(hi)
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    seen = [(c, fc), (d, fd)]
    while b - a > tol:
        if fc >= fd:               # the maximum lies in [a, d]
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
            seen.append((c, fc))
        else:                      # in [c, b]
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
            seen.append((d, fd))
    return seen


@dataclass(frozen=True)
class ResonancePeak:
    """A local maximum of the peak deck acceleration against speed, refined: the speed (km/h)
    and value (m/s^2) of the best crossing found, the bracket (km/h) the maximum lies in, and
    whether the maximum was at an end of the speeds asked for (it may lie beyond)."""
    speed_kmh: float
    peak_acceleration: float
    bracket_kmh: tuple[float, float]
    at_edge: bool


@dataclass
class ResonanceCurve:
    """A resonance curve with its local maxima refined: ``points`` the crossings run (grid and
    refinement, sorted by speed; fields as resonance_curve, and ``refined``), ``peaks`` the
    refined local maxima (largest first), ``spacing_m`` the train's regular load spacing s (m)
    and ``resonance_speeds_kmh`` the speeds n0 s / i (i, km/h) inside the speeds asked for;
    ``reused`` of the points came from crossings done before (refined_resonance_curve's `done`)."""
    points: np.ndarray
    peaks: list[ResonancePeak]
    n0_hz: float
    spacing_m: float
    resonance_speeds_kmh: list[tuple[int, float]] = field(default_factory=list)
    #: how many of the points were taken from the crossings already done (`done`), not run
    reused: int = 0

    @property
    def largest(self) -> ResonancePeak:
        return self.peaks[0]


def local_maxima(values: np.ndarray) -> list[int]:
    """Indices of the local maxima of a sequence (an end counts when it is above its neighbour;
    of a plateau, its first point)."""
    v = np.asarray(values, float)
    n = len(v)
    if n == 1:
        return [0]
    out = []
    for k in range(n):
        left = v[k] > v[k - 1] if k > 0 else True
        right = v[k] >= v[k + 1] if k < n - 1 else True
        if left and right:
            out.append(k)
    return out


def refined_resonance_curve(n_vehicles: int, speeds_kmh: Sequence[float], duration: float | None = None, *,
                            refine_kmh: float = 1.0, spacing: float = VEHICLE_SPACING,
                            bridge: Mapping[str, float] | None = None, on_speed=None,
                            done: Mapping[float, Sequence[float]] | None = None, **kwargs) -> ResonanceCurve:
    """The resonance curve over `speeds_kmh` (km/h, increasing), each local maximum of the peak
    deck acceleration then refined by golden-section search between its two neighbours until
    the speed is known to `refine_kmh` km/h or better. spacing: the train's regular vehicle
    spacing s (m, cosimulate's), whose speeds n0 s / i are listed. done: rows of crossings
    already run with the same settings, by speed (km/h; CrossingLog.done): each crossing is
    deterministic and independent of the others, so these are taken instead of being run again,
    on the grid and in the refinement alike, which then takes the same path as a run without
    them; on_speed(row) is called for each crossing run now. Other arguments as resonance_curve
    (duration, track_at, flange_angle, flange_mu, H, method, lead_in, ...)."""
    positive("refine_kmh", refine_kmh, "km/h")
    speeds = [float(s) for s in speeds_kmh]
    if any(b <= a for a, b in zip(speeds[:-1], speeds[1:])):
        raise ValueError("speeds_kmh: give increasing speeds")
    crossing = crossing_peaks(n_vehicles, duration, bridge=bridge, spacing=spacing, **kwargs)
    rows: list[tuple] = []
    refined: list[bool] = []
    known = {float(k): tuple(float(x) for x in v) for k, v in (done or {}).items()}
    reused = 0

    def run(s: float, is_refinement: bool) -> tuple:
        nonlocal reused
        if s in known:
            row = known[s]
            reused += 1
        else:
            row = _run_crossing(crossing, s)
            known[s] = row
            if on_speed is not None:
                on_speed(row)
        rows.append(row)
        refined.append(is_refinement)
        return row
    grid = [run(s, False) for s in speeds]
    acc = np.array([r[1] for r in grid])
    peaks = []
    for k in local_maxima(acc):
        lo, hi = speeds[max(k - 1, 0)], speeds[min(k + 1, len(speeds) - 1)]
        found = [(speeds[k], acc[k])]
        if hi - lo > refine_kmh:
            found += golden_section_max(lambda s: run(s, True)[1], lo, hi, refine_kmh)
        best = max(found, key=lambda p: p[1])
        # the bracket: the neighbours of the best point among those evaluated in [lo, hi]
        xs = sorted({x for x, _ in found} | {lo, hi})
        i = xs.index(best[0])
        bracket = (xs[max(i - 1, 0)], xs[min(i + 1, len(xs) - 1)])
        peaks.append(ResonancePeak(best[0], float(best[1]), bracket, k in (0, len(speeds) - 1) and len(speeds) > 1))
    peaks.sort(key=lambda p: -p.peak_acceleration)
    order = np.argsort([r[0] for r in rows], kind="stable")
    pts = np.array([rows[i] + (refined[i],) for i in order], dtype=CURVE_DTYPE + [("refined", bool)])
    n0 = float(deck_frequencies(bridge)[0])
    rs = [(i, v * KMH) for i, v in resonance_speeds(n0, spacing, speeds[0] / KMH, speeds[-1] / KMH)]
    return ResonanceCurve(points=pts, peaks=peaks, n0_hz=n0, spacing_m=float(spacing), resonance_speeds_kmh=rs,
                          reused=reused)


# ------------------------------------------------------------------------------------------------
# the crossings on disk, for a rerun to resume


#: the crossings of a resonance curve in its output folder, and the record of their settings
RESONANCE_CSV = "resonance.csv"
RESONANCE_SETTINGS = "resonance_settings.json"


def crossing_settings(n_vehicles: int, duration: float | None, *, bridge: Mapping[str, float] | None,
                      track: str, flange_angle: float = 70.0, flange_mu: float = 0.36,
                      fmu_dir: Path | str | None = None, **cosim_kwargs) -> dict:
    """What changes a crossing's row, as CrossingLog records it: the train, the duration (s; None:
    until the train has left the bridge), the Bridge parameters (SI), `track` (a text that names
    the track wholly: 'none', a spectrum and seed, or a profile file and its sha256), the
    flange angle (deg) and friction coefficient, cosimulate's settings (H s, method, lead_in m,
    spacing m, vehicle_start_values SI, loop) and the sha256 of each FMU the crossings run."""
    model_dir = Path(fmu_dir) if fmu_dir is not None else None

    def digest(model: str) -> str:
        return file_digest(model_dir / f"{model}.fmu" if model_dir is not None else fmu_path(model))
    cosim = dict(H=1e-3, method="gauss-seidel", lead_in=10.0, spacing=VEHICLE_SPACING, loop="auto")
    cosim.update(cosim_kwargs)
    out = dict(n_vehicles=int(n_vehicles), duration_s=None if duration is None else float(duration),
               bridge={k: float(v) for k, v in sorted((bridge or {}).items())}, track=str(track),
               flange_angle_deg=float(flange_angle), flange_mu=float(flange_mu), H_s=float(cosim.pop("H")),
               method=str(cosim.pop("method")), lead_in_m=float(cosim.pop("lead_in")),
               spacing_m=float(cosim.pop("spacing")), loop=str(cosim.pop("loop")),
               vehicle_start_values={k: float(v) for k, v in sorted((cosim.pop("vehicle_start_values", None)
                                                                      or {}).items())},
               fmu_sha256={m: digest(m) for m in ("RailVehicle", "Bridge") + (("Track",) if track != "none" else ())})
    if cosim:
        raise ParameterError(f"crossing_settings: {sorted(cosim)} are not settings of a crossing", sorted(cosim)[0])
    return out


def _crossing_cells(row: Sequence[float]) -> str:
    # repr: the shortest text that reads back as the same double, so that a kept crossing is
    # taken bit for bit; a figure not resolved (Y/Q at a coarse H) stays 'nan', which numpy's
    # and pandas' readers read as NaN
    return ",".join(repr(float(x)) for x in row) + "\n"


class CrossingLog:
    """The crossings of a resonance curve kept in `folder`: RESONANCE_CSV holds one line per
    crossing (the CURVE_DTYPE fields, SI, exact decimal floats), appended and synced as each is
    done, and RESONANCE_SETTINGS the settings they were run with (crossing_settings). Opened on a
    folder that holds crossings of the same settings, ``done`` holds them (by speed, km/h) for
    refined_resonance_curve to take instead of running them again; of other settings, it raises
    SettingsMismatch naming what differs, and nothing in the folder changes."""

    def __init__(self, folder: Path | str, settings: Mapping):
        self.folder = Path(folder)
        self.csv = self.folder / RESONANCE_CSV
        record = self.folder / RESONANCE_SETTINGS
        if not record.exists() and self.csv.exists():
            raise SettingsMismatch(f"{self.csv} was written without a record of its settings ({RESONANCE_SETTINGS}): "
                                   "its crossings cannot be reused; use another output folder, or remove that file")
        self.folder.mkdir(parents=True, exist_ok=True)
        done = self._read() if record.exists() and self.csv.exists() else {}
        check_settings(record, settings, "resonance-curve crossings")
        remove_tmp_files(self.folder)
        self.done: dict[float, tuple] = done
        # the kept crossings in the log's form (a finished curve's file also has `refined`), so
        # that the new ones can be appended to it
        atomic_write(self.csv, (self._header() + "".join(_crossing_cells(r) for r in done.values())).encode())

    @staticmethod
    def _header(refined: bool = False) -> str:
        return ",".join([n for n, _ in CURVE_DTYPE] + (["refined"] if refined else [])) + "\n"

    def _read(self) -> dict[float, tuple]:
        text = self.csv.read_text()
        if text and not text.endswith("\n"):
            text = text[:text.rfind("\n") + 1]      # a line cut by a kill during its write
        lines = text.splitlines()
        names = [n for n, _ in CURVE_DTYPE]
        if not lines or lines[0].split(",")[:len(names)] != names:
            raise SettingsMismatch(f"{self.csv}: not the crossings of a resonance curve (header "
                                   f"{lines[0] if lines else '(empty)'!r}); use another output folder")
        width = len(lines[0].split(","))
        out: dict[float, tuple] = {}
        for k, line in enumerate(lines[1:], start=2):
            try:
                cells = [float(c) for c in line.split(",")]
            except ValueError:
                cells = []
            if len(cells) != width:
                raise SettingsMismatch(f"{self.csv}, line {k}: {line!r} is not a crossing's row; use another output "
                                       "folder")
            out[cells[0]] = tuple(cells[:len(names)])
        return out

    def append(self, row: Sequence[float]) -> None:
        """Keep one crossing's row (a resonance curve's on_speed): one line, flushed and synced."""
        with open(self.csv, "a") as f:
            f.write(_crossing_cells(row))
            f.flush()
            os.fsync(f.fileno())
        self.done[float(row[0])] = tuple(float(x) for x in row)

    def count(self) -> int:
        """How many crossings the file holds whole (what a rerun takes up), read from the file
        itself: after an interruption, the truth whatever moment it came at."""
        text = self.csv.read_text() if self.csv.exists() else ""
        return max(text.count("\n") - 1, 0)

    def write_curve(self, points: np.ndarray) -> Path:
        """Replace the log by the finished curve's points (sorted by speed, with the `refined`
        flag as 1 or 0), atomically; a rerun reads either form."""
        names = [n for n, _ in CURVE_DTYPE] + ["refined"]
        body = "".join(_crossing_cells([float(p[n]) for n in names]) for p in points)
        return atomic_write(self.csv, (self._header(refined=True) + body).encode())

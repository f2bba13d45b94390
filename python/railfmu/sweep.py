"""Speed sweeps: run the vehicle FMU at every speed x parameter combination and write one row per
case, incrementally, to ``DIR/sweep.csv``.

- Cases run in parallel on a local process pool (default), or on a Dask cluster when a
  scheduler address is given (the FMU file is shipped to the workers with the tasks; the
  workers need ``railfmu`` installed).
- Each finished case is appended to the CSV as one line, flushed and synced at once, so an
  interrupted sweep keeps every finished row; run again with the same DIR, it skips the cases it
  finds there and runs only the rest. A partly written last line (a kill during the write) is
  dropped. ``DIR/sweep.json`` records the settings that change results (duration, sampling,
  window, the ``--set`` names, the FMU file's sha256); a rerun with different ones is refused
  rather than mixed.
- A case that raises is recorded with its error (column ``error``) and does not stop the others;
  ``retry_failed`` runs such cases again.

- On irregular track (``track="low"`` or ``"high"``: the German high-speed spectra of the Track
  FMU) every case is also run for every seed of ``seeds``: the vehicle is co-simulated with a
  Track FMU (railfmu.cosim, communication step ``H``), and the rows gain the seed and the ride and
  safety figures of the window (Sperling Wz, Y/Q, body accelerations). Such sweeps run on the local
  pool and find Track.fmu next to the vehicle FMU.

Amplitudes, rms and frequencies are taken over the last ``window`` seconds (default 10 s, the
quasi-steady state). Column units are in their names (mm, Hz, kN, s); speeds in km/h.
"""
from __future__ import annotations

import csv
import hashlib
import io
import itertools
import json
import math
import os
import re
import sys
import tempfile
import time
import types
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .analysis import dominant_frequency
from .classify import classify_vehicle
from .fmu import fmu_path

CSV_NAME = "sweep.csv"
META_NAME = "sweep.json"

#: columns every sweep and continuation row has, after the case identity columns
_METRICS = [
    ("speed_kmh", float),           # service speed, km/h
    ("max_abs_q1_mm", float),       # max |q1| over the window, mm
    ("rms_q1_mm", float),           # rms of q1 over the window, mm
    ("flange_contact", bool),       # any flange force non-zero in the window
    ("frequency_hz", float),        # dominant frequency of q1 over the window (spectral peak), Hz
    ("motion", "U9"),               # stable / periodic / irregular (railfmu.classify)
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


#: extra columns of a sweep on irregular track, over the window (railfmu.assessment.track_summary)
_TRACK_METRICS = [
    ("Wz_lateral", float),          # Sperling ride index, body lateral: worst of centre and over the trucks
    ("Wz_vertical", float),         # the same, vertical
    ("max_YQ", float),              # largest Y/Q of any wheel
    ("max_YQ_2m_mean", float),      # largest Y/Q as a sliding mean over 2 m of track
    ("max_abs_body_lateral_acc_ms2", float),   # body centre, m/s^2
    ("max_abs_body_vertical_acc_ms2", float),  # body centre, m/s^2
]

#: track spectra a sweep can run on (TrackSpec names, without "none")
TRACK_SPECTRA = ("low", "high")

#: hunting: a wheelset's lateral amplitude over the last HUNTING_TAIL s of the window reaches this
#: fraction of the flange clearance d (the motion "exhausts the clearance", as the TSI defines
#: instability; the sampled maximum of a flange-bounded cycle lies within ~3 % of d, while the
#: largest motions without hunting seen in this model stay below 0.5 d)
HUNTING_FRACTION = 0.9
#: ... so that a hunting motion collapsing early in the window does not count (s; >= 2 cycles of
#: the slowest, ~1 Hz, hunting seen)
HUNTING_TAIL = 2.0


def metrics_dtype(track: bool = False) -> list:
    """numpy dtype (list of (name, type)) of the per-run metrics (with `track`: of a sweep on
    irregular track)."""
    return list(_METRICS) + (list(_TRACK_METRICS) if track else [])


def window_metrics(res: np.ndarray, speed_kmh: float, window: float, axle_load: float, clearance: float) -> dict:
    """The metrics of one run (structured array with 'time', the wheelsets' q1, q3, q5, q7,
    q19, flange forces and railFy) over its last `window` s; axle_load 2Q0 in N, clearance d
    in m."""
    from .classify import upward_crossings
    from .stability import en14363_indicator
    t = res["time"]
    t_from = t[-1] - window
    m = t >= t_from
    tail = t >= t[-1] - min(HUNTING_TAIL, window)
    q1 = res["q[1]"]
    motion = classify_vehicle(res, window)
    f = dominant_frequency(t[m], q1[m])
    en = en14363_indicator(res, speed_kmh, f, axle_load, t_from)
    u = np.array([np.max(np.abs(res[f"q[{2 * j - 1}]"][m])) for j in range(1, 5)])
    u_tail = np.array([np.max(np.abs(res[f"q[{2 * j - 1}]"][tail])) for j in range(1, 5)])
    jmax = int(np.argmax(u)) + 1
    _, _, tc = upward_crossings(t[m], res[f"q[{2 * jmax - 1}]"][m])
    fu = (len(tc) - 1) / (tc[-1] - tc[0]) if len(tc) >= 2 else float("nan")
    contact = np.zeros(len(t), bool)
    wheelsets = ""
    for j in range(1, 5):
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


# ------------------------------------------------------------------------------------------------
# cases


def speed_range(from_kmh: float, to_kmh: float, step_kmh: float) -> list[float]:
    """Speeds from `from_kmh` to `to_kmh` inclusive in steps of `step_kmh` (km/h), ascending."""
    for name, x in (("from", from_kmh), ("to", to_kmh), ("step", step_kmh)):
        if not (isinstance(x, (int, float)) and math.isfinite(x)):
            raise ValueError(f"--{name} {x!r} is not a finite number")
    if not (0 < from_kmh <= to_kmh):
        raise ValueError(f"need 0 < from <= to (got from {from_kmh:g}, to {to_kmh:g} km/h)")
    if not step_kmh > 0:
        raise ValueError(f"step {step_kmh:g} km/h must be > 0")
    n = int(math.floor((to_kmh - from_kmh) / step_kmh + 1e-9))
    if n > 100000:
        raise ValueError(f"{n + 1} speeds is too many")
    return [round(from_kmh + k * step_kmh, 9) for k in range(n + 1)]


def parse_grid(items: Sequence[str] | None) -> dict[str, list[float]]:
    """``--set NAME=VALUE[,VALUE...]`` items to {name: [values]} (SI units). Every combination of
    the values is a separate case (times every speed)."""
    out: dict[str, list[float]] = {}
    for item in items or []:
        if "=" not in item:
            raise ValueError(f"--set {item!r}: expected NAME=VALUE[,VALUE...]")
        k, v = item.split("=", 1)
        k = k.strip()
        if not k:
            raise ValueError(f"--set {item!r}: empty name")
        if k in ("v", "speed_kmh"):
            raise ValueError(f"--set {item!r}: the speed is swept with --from/--to/--step")
        vals = []
        for part in v.split(","):
            try:
                x = float(part)
            except ValueError:
                raise ValueError(f"--set {item!r}: {part!r} is not a number") from None
            if not math.isfinite(x):
                raise ValueError(f"--set {item!r}: {part!r} is not finite")
            vals.append(x)
        out.setdefault(k, []).extend(vals)
    return out


def case_key(speed_kmh: float, params: Mapping[str, float], seed: int | None = None) -> str:
    """Identity of a case, as written to the ``case`` column: 'speed_kmh=250;mu=0.06' (on
    irregular track 'speed_kmh=250;seed=3;mu=0.06')."""
    return ";".join([f"speed_kmh={speed_kmh!r}"] + ([f"seed={int(seed)}"] if seed is not None else [])
                    + [f"{k}={float(v)!r}" for k, v in params.items()])


def make_cases(speeds_kmh: Sequence[float], sets: Mapping[str, float | Sequence[float]] | None = None,
               seeds: Sequence[int] | None = None) -> list[dict]:
    """Every speed x every combination of the `sets` values (x every track seed, if `seeds`):
    dicts with 'case', 'speed_kmh', 'params' (and 'seed'). Duplicate cases are dropped."""
    grid = {k: ([float(v)] if np.isscalar(v) else [float(x) for x in v]) for k, v in (sets or {}).items()}
    for k, vals in grid.items():
        if not vals:
            raise ValueError(f"--set {k}: no values")
    names = list(grid)
    cases, seen = [], set()
    for combo in itertools.product(*[grid[n] for n in names]):
        params = dict(zip(names, combo))
        for seed in (seeds if seeds is not None else [None]):
            for s in speeds_kmh:
                key = case_key(float(s), params, seed)
                if key not in seen:
                    seen.add(key)
                    case = dict(case=key, speed_kmh=float(s), params=params)
                    if seed is not None:
                        case["seed"] = int(seed)
                    cases.append(case)
    return cases


def parse_seeds(text: str) -> list[int]:
    """``--seeds`` text to seeds: '1-20', '1,4,9' or a mix ('1-3,10'); each an integer >= 0."""
    out: list[int] = []
    for part in (text or "").split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m or (m.group(2) is not None and int(m.group(2)) < int(m.group(1))):
            raise ValueError(f"--seeds {text!r}: {part.strip()!r} is not a seed or a range of seeds (e.g. 1-20)")
        lo = int(m.group(1))
        hi = int(m.group(2)) if m.group(2) is not None else lo
        if hi - lo > 100000:
            raise ValueError(f"--seeds {text!r}: {hi - lo + 1} seeds is too many")
        out.extend(range(lo, hi + 1))
    for s in out:
        if not 0 <= s <= 2147483647:
            raise ValueError(f"--seeds {text!r}: seed {s} is outside [0, 2147483647]")
    if len(out) > 100000:
        raise ValueError(f"--seeds {text!r}: {len(out)} seeds is too many")
    return list(dict.fromkeys(out))


# ------------------------------------------------------------------------------------------------
# one case (runs in a worker)


def _local_fmu(fmu: str | bytes) -> str:
    """A path to the FMU: `fmu` itself, or (bytes shipped to a remote worker) a cached copy in
    the temporary directory, named by its hash."""
    if isinstance(fmu, (bytes, bytearray)):
        h = hashlib.sha256(fmu).hexdigest()[:16]
        p = Path(tempfile.gettempdir()) / f"railfmu-{h}.fmu"
        if not p.exists():
            fd, tmp = tempfile.mkstemp(dir=p.parent, suffix=".fmu")
            with os.fdopen(fd, "wb") as f:
                f.write(fmu)
            os.replace(tmp, p)
        return str(p)
    return str(fmu)


def run_case(case: Mapping, settings: Mapping, fmu: str | bytes) -> dict:
    """Run one case and return its row (never raises for a failing simulation: the row then
    carries the error). settings: duration, output_interval, window (s)."""
    from .simulate import simulate
    from .stability import RECORD, model_parameter, static_axle_load
    t0 = time.perf_counter()
    row = dict(case=case["case"], speed_kmh=case["speed_kmh"], **case["params"], duration_s=settings["duration"])
    if "seed" in case:
        row["seed"] = case["seed"]
    try:
        path = _local_fmu(fmu)
        if settings.get("track"):
            res, ride = _track_run(case, settings, Path(path))
        else:
            res = simulate(speed_kmh=case["speed_kmh"], duration=settings["duration"],
                           output_interval=settings["output_interval"], start_values=case["params"],
                           outputs=RECORD, fmu=path, progress=False)
            ride = {}
        axle = static_axle_load(case["params"], path)
        d = model_parameter("d", case["params"], path)
        row.update(window_metrics(res, case["speed_kmh"], settings["window"], axle, d))
        row.update(ride)
        row["error"] = ""
    except Exception as exc:  # recorded, not raised: the other cases go on
        row["error"] = f"{type(exc).__name__}: {exc}".replace("\r", " ").replace("\n", " | ")
    row["elapsed_s"] = round(time.perf_counter() - t0, 3)
    return row


def _track_run(case: Mapping, settings: Mapping, path: Path) -> tuple[np.ndarray, dict]:
    """One case on irregular track: the vehicle FMU `path` co-simulated with Track.fmu from the
    same directory. Returns the vehicle's outputs (sampled every output_interval) and the ride
    and safety figures of the window."""
    from .cosim import TrackSpec, cosimulate, wheelset_offsets
    from .assessment import track_summary
    H, dt = settings["H"], settings["output_interval"]
    r = cosimulate(1, case["speed_kmh"], settings["duration"], track=TrackSpec(spectrum=settings["track"], seed=case["seed"]),
                   H=H, vehicle_start_values=case["params"], record_every=int(round(dt / H)), fmu_dir=path.parent)
    off = wheelset_offsets(case["params"])
    v = track_summary(r, settings["duration"] - settings["window"], float(off[0] + off[1]) / 2)["vehicles"][0]
    ride = dict(Wz_lateral=v["Wz_lateral"], Wz_vertical=v["Wz_vertical"], max_YQ=v["max_YQ"],
                max_YQ_2m_mean=v["max_YQ_2m_mean"], max_abs_body_lateral_acc_ms2=v["max_abs_body_lateral_acc"],
                max_abs_body_vertical_acc_ms2=v["max_abs_body_vertical_acc"])
    return r.vehicles[0], ride


# ------------------------------------------------------------------------------------------------
# the CSV


def columns(set_names: Sequence[str], track: bool = False) -> list[str]:
    """CSV header: case, speed_kmh, (seed,) the --set names, duration_s, the metrics (and the
    track metrics), elapsed_s, error."""
    return (["case", "speed_kmh"] + (["seed"] if track else []) + list(set_names) + ["duration_s"]
            + [n for n, _ in metrics_dtype(track) if n != "speed_kmh"] + ["elapsed_s", "error"])


def _format(x) -> str:
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, float):
        return "" if math.isnan(x) else repr(x)
    return str(x)


def _repair_tail(path: Path) -> None:
    """Drop a partly written last line (no newline), left by a kill during a write."""
    with open(path, "rb+") as f:
        data = f.read()
        if data and not data.endswith(b"\n"):
            f.truncate(data.rfind(b"\n") + 1)


def read_rows(path: Path | str) -> tuple[list[str], list[dict]]:
    """Header and rows (dicts of strings) of a sweep CSV, ignoring a partly written last line."""
    path = Path(path)
    text = path.read_text()
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    reader = csv.DictReader(io.StringIO(text))
    return list(reader.fieldnames or []), list(reader)


def read_sweep(path: Path | str) -> np.ndarray:
    """A sweep CSV (or its directory) as a numpy structured array, rows in file order; empty
    numeric cells (failed cases) are nan, booleans 'true'/'false'."""
    path = Path(path)
    if path.is_dir():
        path = path / CSV_NAME
    header, rows = read_rows(path)
    types = dict(_METRICS + _TRACK_METRICS)
    dt = []
    for name in header:
        if name in ("case", "error"):
            dt.append((name, object))
        elif name in ("motion", "flange_wheelsets"):
            dt.append((name, "U9"))
        elif types.get(name) is bool:
            dt.append((name, bool))
        elif types.get(name) is int:
            dt.append((name, float))   # nan for failed cases
        else:
            dt.append((name, float))
    out = np.zeros(len(rows), dtype=dt)
    for k, r in enumerate(rows):
        for name, typ in dt:
            s = r.get(name, "") or ""
            if typ is object or typ == "U9":
                out[k][name] = s
            elif typ is bool:
                out[k][name] = s == "true"
            else:
                out[k][name] = float(s) if s != "" else math.nan
    return out


def fmu_digest(path: Path | str) -> str:
    """sha256 of an FMU file: which build a sweep's rows come from."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _settings_meta(duration: float, output_interval: float, window: float, set_names: Sequence[str],
                   fmu: Path, track: str | None = None, H: float | None = None) -> dict:
    meta = dict(duration_s=float(duration), output_interval_s=float(output_interval), window_s=float(window),
                set_names=list(set_names), fmu_sha256=fmu_digest(fmu))
    if track:
        meta.update(track=track, H_s=float(H), track_fmu_sha256=fmu_digest(fmu.parent / "Track.fmu"))
    return meta


def _prepare_dir(out: Path, meta: dict, header: list[str], retry_failed: bool) -> set[str]:
    """Create or check DIR; return the cases already finished there."""
    out.mkdir(parents=True, exist_ok=True)
    csv_path, meta_path = out / CSV_NAME, out / META_NAME
    if meta_path.exists():
        old = json.loads(meta_path.read_text())
        diff = [k for k in meta if old.get(k) != meta[k]]
        if diff:
            raise ValueError(f"{out} holds a sweep with other settings ("
                             + ", ".join(f"{k}: {old.get(k)!r} there, {meta[k]!r} now" for k in diff)
                             + "); use another --out")
    if not csv_path.exists() or csv_path.stat().st_size == 0:
        with open(csv_path, "w", newline="") as f:
            f.write(",".join(header) + "\n")
            f.flush()
            os.fsync(f.fileno())
        meta_path.write_text(json.dumps(meta, indent=2) + "\n")
        return set()
    _repair_tail(csv_path)
    old_header, rows = read_rows(csv_path)
    if old_header != header:
        raise ValueError(f"{csv_path} has the columns {old_header}, this sweep writes {header}; use another --out")
    if not meta_path.exists():
        meta_path.write_text(json.dumps(meta, indent=2) + "\n")
    if retry_failed and any(r["error"] for r in rows):
        keep = [r for r in rows if not r["error"]]
        tmp = csv_path.with_suffix(".tmp")
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
            w.writeheader()
            w.writerows(keep)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, csv_path)
        rows = keep
    return {r["case"] for r in rows}


def _append(f, header: list[str], row: Mapping) -> None:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_format(row.get(c, "")) for c in header])
    f.write(buf.getvalue())      # one write per line
    f.flush()
    os.fsync(f.fileno())


# ------------------------------------------------------------------------------------------------
# the sweep


class SweepIncomplete(RuntimeError):
    """Some cases did not finish because a worker was lost; rerunning the sweep resumes them."""


def sweep(speeds_kmh: Sequence[float], out: Path | str, duration: float = 60.0,
          sets: Mapping[str, float | Sequence[float]] | None = None, workers: int | None = None,
          scheduler: str | None = None, window: float = 10.0, output_interval: float = 0.01,
          fmu: Path | str | None = None, progress: bool = True, retry_failed: bool = False,
          track: str | None = None, seeds: Sequence[int] | None = None, H: float = 1e-3) -> np.ndarray:
    """Run every speed (km/h) x `sets` combination for `duration` s and write DIR/sweep.csv.

    sets: {parameter name: value or list of values} (SI units), e.g. {'mu': [0.05, 0.06]}.
    workers: local processes (default: the CPU count, at most the number of cases).
    scheduler: a dask.distributed scheduler address ('tcp://host:8786'); then the cases run on
    that cluster instead. window: the summarised last part of each run (s).
    track: 'low' or 'high' to run on irregular track (default: the paper's rigid track), each
    case once per seed of `seeds` (default [1]), co-simulated with Track.fmu (found next to the
    vehicle FMU) at communication step H (s; output_interval must be a multiple of it).
    Returns all rows of DIR/sweep.csv (read_sweep). Raises ValueError for bad arguments and
    SweepIncomplete if a worker was lost (the finished rows are kept)."""
    from .simulate import check_start_values
    for name, x in (("duration", duration), ("window", window), ("output_interval", output_interval), ("H", H)):
        if not (isinstance(x, (int, float)) and math.isfinite(x) and x > 0):
            raise ValueError(f"{name} = {x!r} s must be a finite number > 0")
    if track is None and seeds is not None:
        raise ValueError("seeds are the irregular track's: give track='low' or 'high' as well")
    if track is not None:
        if track not in TRACK_SPECTRA:
            raise ValueError(f"track = {track!r}: use one of {', '.join(TRACK_SPECTRA)}")
        seeds = [1] if seeds is None else list(seeds)
        if not seeds:
            raise ValueError("seeds: no seeds given")
        for s in seeds:
            if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or not 0 <= s <= 2147483647:
                raise ValueError(f"seed {s!r} must be an integer in [0, 2147483647]")
        if scheduler:
            raise ValueError("a sweep on irregular track runs on the local pool (--workers), not on --scheduler")
        k = output_interval / H
        if abs(k - round(k)) > 1e-9 * k or round(k) < 1:
            raise ValueError(f"output_interval = {output_interval} s must be a multiple of H = {H} s")
    if window > duration:
        raise ValueError(f"window = {window} s is longer than the run ({duration} s)")
    if window < 40 * output_interval:
        raise ValueError(f"window = {window} s holds fewer than 40 samples at output_interval = {output_interval} s")
    if workers is not None and (int(workers) != workers or workers < 1):
        raise ValueError(f"workers = {workers!r} must be an integer >= 1")
    speeds = [float(s) for s in speeds_kmh]
    for s in speeds:
        if not (math.isfinite(s) and 0 < s <= 720):
            raise ValueError(f"speed {s!r} km/h must lie in (0, 720]")
    path = Path(fmu) if fmu is not None else fmu_path()
    if track is not None and not (path.parent / "Track.fmu").exists():
        raise ValueError(f"a sweep on irregular track needs Track.fmu next to {path} (make fmus builds it)")
    cases = make_cases(speeds, sets, seeds if track is not None else None)
    set_names = list(cases[0]["params"]) if cases else []
    for params in {tuple(c["params"].items()) for c in cases}:
        check_start_values(dict(params), path)   # unknown names and bad values fail here, before any run
    out = Path(out)
    header = columns(set_names, track is not None)
    meta = _settings_meta(duration, output_interval, window, set_names, path, track, H)
    done = _prepare_dir(out, meta, header, retry_failed)
    todo = [c for c in cases if c["case"] not in done]
    settings = dict(duration=float(duration), output_interval=float(output_interval), window=float(window))
    if track is not None:
        settings.update(track=track, H=float(H))
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(cases), initial=len(cases) - len(todo), unit="case", desc="sweep")
    lost = 0
    try:
        with open(out / CSV_NAME, "a", newline="") as f:
            if todo:
                runner = _run_dask if scheduler else _run_pool
                for row in runner(todo, settings, path, workers if not scheduler else scheduler):
                    if row is None:
                        lost += 1
                    else:
                        _append(f, header, row)
                    if bar is not None:
                        bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    if lost:
        raise SweepIncomplete(f"{lost} case(s) did not finish because a worker was lost; run the sweep "
                              f"again with the same DIR to resume")
    return read_sweep(out / CSV_NAME)


def _run_pool(todo: list[dict], settings: dict, path: Path, workers: int | None):
    """Yield the rows of `todo` as a local process pool finishes them (None for a case lost with
    a crashed worker)."""
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool
    import multiprocessing
    n = min(workers or os.cpu_count() or 1, len(todo))
    ex = ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("spawn"))
    try:
        futs = [ex.submit(run_case, c, settings, str(path)) for c in todo]
        for fut in as_completed(futs):
            try:
                yield fut.result()
            except BrokenProcessPool:
                yield None
    finally:
        ex.shutdown(wait=True, cancel_futures=True)


def _run_dask(todo: list[dict], settings: dict, path: Path, address: str):
    """Yield the rows of `todo` as the Dask cluster at `address` finishes them (None for a case
    whose worker was lost)."""
    try:
        from distributed import Client, as_completed
    except ImportError:  # pragma: no cover - dask[distributed] is a dependency
        raise RuntimeError("--scheduler needs dask.distributed: pip install 'dask[distributed]'") from None
    client = Client(address, set_as_default=False)
    try:
        blob = client.scatter(Path(path).read_bytes(), broadcast=True)
        futs = [client.submit(run_case, c, settings, blob, pure=False) for c in todo]
        for fut in as_completed(futs, loop=client.loop):
            try:
                yield fut.result()
            except Exception:    # the task itself never raises (run_case records errors): a lost worker
                yield None
    finally:
        client.close()


def write_table(path: Path | str, rows: np.ndarray) -> Path:
    """Write a structured array (e.g. continuation rows) as CSV in the sweep's formatting."""
    path = Path(path)
    names = list(rows.dtype.names)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(names)
        for r in rows:
            w.writerow([_format(r[n].item() if hasattr(r[n], "item") else r[n]) for n in names])
    return path


class _CallableModule(types.ModuleType):
    """Lets ``railfmu.sweep(...)`` run :func:`sweep` while ``railfmu.sweep.read_sweep`` and
    friends stay reachable as module attributes."""

    def __call__(self, *args, **kwargs):
        return sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule

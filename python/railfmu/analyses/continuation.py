"""Nonlinear continuation in speed: one FMU instance runs on and on while its tunable ``v`` is
stepped from one speed to the next, so each speed starts from the state the previous one ended in.
SI units inside; speeds are km/h only in arguments named ``*_kmh``.

Downward: from a developed hunting motion at the top speed (the paper's initial disturbance) to
the bottom speed; the nonlinear critical speed is where flange-bounded hunting disappears. Upward:
from straight running at the bottom speed, every speed step beginning with the same small
disturbance, a single lateral track misalignment (a 1 - cos bump of the rails, amplitude
``kick_m`` over ``kick_length_m``) met by each wheelset in turn through the FMU's rail inputs;
hunting starts where straight running can no longer absorb it.
"""
from __future__ import annotations

import io
import math
import multiprocessing
import multiprocessing.pool
import signal
import warnings
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Mapping, Sequence

import numpy as np

from ..core.errors import SimulationError
from ..core.fmu import WHEELSETS, fmi_version_for, model_parameter, resolve
from ..core.instance import open_instance
from ..core.units import KMH
from ..core.validation import check_start_values, positive, speed_grid
from ..core.validation import speeds_kmh as check_speeds
from .metrics import RECORD, metrics_dtype, static_axle_load, window_metrics
from .resume import atomic_write, check_settings, file_digest, remove_tmp_files


@dataclass(frozen=True)
class Kick:
    """A single lateral misalignment of both rails, y_r(s) = A (1 - cos(2 pi s / L)) / 2 over
    0 <= s <= L, placed `lead_m` ahead of the leading wheelset when a speed step begins; each
    wheelset meets it in turn. amplitude_m A and length_m L in m."""
    amplitude_m: float = 2e-4
    length_m: float = 12.0
    lead_m: float = 1.0

    def rail(self, s: np.ndarray, v: float):
        """(y, vy) of the rail under wheelsets at distances s (m) past the bump's start, speed v."""
        s = np.asarray(s, float)
        inside = (s >= 0) & (s <= self.length_m)
        ph = 2 * math.pi * s / self.length_m
        y = np.where(inside, 0.5 * self.amplitude_m * (1 - np.cos(ph)), 0.0)
        vy = np.where(inside, 0.5 * self.amplitude_m * (2 * math.pi * v / self.length_m) * np.sin(ph), 0.0)
        return y, vy



@dataclass
class Branch:
    """A continuation: `rows` (one per speed, the sweep's metric columns plus t_end_s), the
    whole record `series` (if asked for: 'time', 'speed_kmh' and the RECORD outputs) and
    `states` (if asked for: (time s, serialized FMU state) at the end of every speed, to
    continue from with :func:`continuation`'s `start_state`)."""
    rows: np.ndarray
    series: np.ndarray | None = None
    states: list | None = None



def continuation(speeds_kmh: Sequence[float], *, dwell: float = 60.0, first_dwell: float | None = None,
                 window: float = 10.0, output_interval: float = 0.01,
                 start_values: Mapping[str, float] | None = None, kick: Kick | None = None,
                 start_state: tuple[float, bytes] | None = None, fmu: Path | str | None = None,
                 progress: bool = False, series: bool = False, states: bool = False,
                 on_speed: Callable[[dict], None] | None = None, fmi_version: int | str | None = None,
                 on_state: Callable[[np.ndarray, tuple[float, bytes]], None] | None = None) -> Branch:
    """Run one FMU instance through `speeds_kmh` in the given order, keeping its state from one
    speed to the next (the tunable ``v`` is changed between communication steps).

    dwell: simulated time per speed (s); first_dwell: at the first speed (default `dwell`).
    window: the last part of each dwell that is summarised (s). start_values: parameters and the
    initial state (SI; the default is the paper's q'23(0) = 0.01 rad/s). kick: a disturbance
    met at the start of every speed step (see :class:`Kick`), or None. start_state: (time,
    serialized FMU state) from an earlier branch's `states` to start from instead of t = 0
    (start_values must then hold the same parameters). fmi_version: 2 or 3, the FMI version of
    the FMU to run (None: that of `fmu`, or 2 for the default FMU; the model and its bits are
    the same in both).
    on_speed(row) is called after each speed (e.g. to report progress); before it, on_state(row,
    (time s, serialized FMU state)) with the row as a one-row array of the branch's dtype (e.g. to
    keep both on disk: BranchStore)."""
    speeds = check_speeds(speeds_kmh)
    first_dwell = dwell if first_dwell is None else first_dwell
    dt = positive("output_interval", output_interval, "s")
    for name, x in (("dwell", dwell), ("first_dwell", first_dwell), ("window", window)):
        positive(name, x, "s")
    if window > min(dwell, first_dwell):
        raise ValueError(f"window = {window} s is longer than the dwell ({min(dwell, first_dwell)} s)")
    version = fmi_version_for(fmu, fmi_version)
    path = resolve(fmu, version)
    sv = check_start_values(dict(start_values or {}), path)
    axle = static_axle_load(sv, path)
    d = model_parameter("d", sv, path)
    steps = [int(round((first_dwell if k == 0 else dwell) / dt)) for k in range(len(speeds))]
    rows, chunks, saved = [], [], []
    bar = None
    if progress:
        from tqdm import tqdm        # optional display, imported only when a bar is shown
        bar = tqdm(total=len(speeds), unit="speed", leave=False)
    inst = open_instance(path, {**sv, "v": speeds[0] / KMH}, fmi_version=version, name="continuation")
    try:
        with inst:
            set_v = inst.real_writer(["v"])
            read_x = inst.real_reader([f"wheelset[{j}].x" for j in WHEELSETS])
            set_rail = inst.real_writer([f"wheelset[{j}].rail.y" for j in WHEELSETS]
                                        + [f"wheelset[{j}].rail.vy" for j in WHEELSETS])
            block = inst.output_rows(RECORD, max(steps) + 1)
            if start_state is not None:
                st = inst.deserialize_state(start_state[1], float(start_state[0]))
                inst.set_state(st)
                inst.free_state(st)
            for k, kmh in enumerate(speeds):
                v = kmh / KMH
                set_v([v])
                n, t = steps[k], inst.time
                inst.read(block, 0, t)
                before = None
                if kick is not None:
                    x = np.empty(len(WHEELSETS))
                    read_x(x)
                    before = _kick_inputs(kick, x[0] + kick.lead_m, v, dt, read_x, set_rail)
                inst.advance(t, dt, 0, n, block, 1, before_step=before, on_grid=False)
                t = inst.time
                res = np.zeros(n + 1, dtype=[("time", float)] + [(name, float) for name in RECORD])
                data = block.take(n + 1)
                res["time"] = data[:, 0]
                for c, name in enumerate(RECORD):
                    res[name] = data[:, c + 1]
                row = window_metrics(res, kmh, window, axle, d)
                row["t_end_s"] = t
                rows.append(row)
                if series:
                    chunk = np.zeros(n, dtype=[("time", float), ("speed_kmh", float)] + [(name, float) for name in RECORD])
                    chunk["time"], chunk["speed_kmh"] = res["time"][1:], kmh
                    for name in RECORD:
                        chunk[name] = res[name][1:]
                    chunks.append(chunk)
                if states or on_state is not None:
                    st = inst.get_state()
                    kept = (t, inst.serialize_state(st))
                    inst.free_state(st)
                    if states:
                        saved.append(kept)
                    if on_state is not None:
                        on_state(_row_array([row]), kept)
                if bar is not None:
                    bar.update(1)
                if on_speed is not None:
                    on_speed(row)
    finally:
        if bar is not None:
            bar.close()
    return Branch(_row_array(rows), np.concatenate(chunks) if series else None, saved if states else None)


def row_dtype() -> list:
    """The dtype of a continuation's rows: the sweep's metric columns and t_end_s (s)."""
    return metrics_dtype() + [("t_end_s", float)]


def _row_array(rows: Sequence[Mapping]) -> np.ndarray:
    dtype = row_dtype()
    return np.array([tuple(r[name] for name, _ in dtype) for r in rows], dtype=dtype)


def _kick_inputs(kick: Kick, bump: float, v: float, dt: float, read_x: Callable, set_rail: Callable):
    """The function that sets the rails under the wheelsets before each step of a speed: the
    bump starting at `bump` (m along the track) at the wheelsets' mid-step positions, until all
    have passed it (then the rails are set straight once and left)."""
    x = np.empty(len(WHEELSETS))
    passed = False

    def before_step(t: float) -> None:
        nonlocal passed
        if passed:
            return
        read_x(x)
        xs = x + 0.5 * v * dt - bump
        if np.all(xs > kick.length_m):
            set_rail([0.0] * (2 * len(WHEELSETS)))
            passed = True
        else:
            y, vy = kick.rail(xs, v)
            set_rail(np.concatenate([y, vy]))
    return before_step


def hunting(row) -> bool:
    """Hunting in the sense of the paper and of the TSI's instability definition: a wheelset's
    lateral motion exhausts the flange clearance (the row's ``hunting`` column, see
    railfmu.analyses.metrics.HUNTING_FRACTION)."""
    return bool(row["hunting"])


@dataclass(frozen=True)
class NonlinearCritical:
    """Outcome of a downward and an upward continuation (speeds in km/h).

    down_last_hunting: lowest speed of the downward branch still hunting, reached by an
    unbroken run of hunting speeds from the top (None if the top speed does not hunt);
    down_first_quiet: the next speed below it (None if hunting reaches the bottom).
    up_onset: lowest speed of the upward branch that hunts (None if none does);
    up_last_quiet: the speed before it.
    """
    down_last_hunting: float | None
    down_first_quiet: float | None
    up_onset: float | None
    up_last_quiet: float | None

    @property
    def speed_kmh(self) -> float | None:
        """Nonlinear critical speed: the lowest speed at which the downward branch still hunts."""
        return self.down_last_hunting

    @property
    def hysteresis_kmh(self) -> float | None:
        """Width of the speed range where both straight running (upward branch) and hunting
        (downward branch) were found: up_onset - down_last_hunting."""
        if self.up_onset is None or self.down_last_hunting is None:
            return None
        return self.up_onset - self.down_last_hunting


def nonlinear_critical(down: np.ndarray, up: np.ndarray | None = None) -> NonlinearCritical:
    """Read the critical speeds off continuation branches (rows in the order they were run)."""
    last = first_quiet = None
    for row in down:
        if hunting(row):
            last = float(row["speed_kmh"])
        else:
            first_quiet = float(row["speed_kmh"]) if last is not None else None
            break
    onset = quiet = None
    if up is not None:
        for row in up:
            if hunting(row):
                onset = float(row["speed_kmh"])
                break
            quiet = float(row["speed_kmh"])
    return NonlinearCritical(last, first_quiet, onset, quiet)


def _merge(rows: np.ndarray, k: int, extra: np.ndarray) -> np.ndarray:
    """rows[:k+1], extra, rows[k+1:] (the branch order kept)."""
    return np.concatenate([rows[:k + 1], extra.astype(rows.dtype), rows[k + 1:]])


def refine_down(branch: Branch, fine_step_kmh: float, store: "BranchStore | None" = None, **kw) -> np.ndarray:
    """Rows of a downward branch with the speeds between its last hunting speed (reached by
    unbroken hunting from the top) and the next one filled in at `fine_step_kmh`, continued
    from the saved FMU state of the last hunting speed (and kept in `store`, if given, resuming
    after the speeds kept there: kept_continuation). kw: continuation's settings (dwell, window,
    output_interval, start_values, fmu). Needs a branch run with states=True."""
    rows = branch.rows
    k = None
    for i, r in enumerate(rows):
        if not hunting(r):
            break
        k = i
    if k is None or k + 1 >= len(rows):
        return rows
    hi, lo = float(rows[k]["speed_kmh"]), float(rows[k + 1]["speed_kmh"])
    speeds = [s for s in np.arange(hi - fine_step_kmh, lo + 1e-9, -fine_step_kmh) if s > lo + 1e-9]
    if not speeds or branch.states is None:
        return rows
    fine = kept_continuation(speeds, store, start_state=branch.states[k], **kw).rows
    return _merge(rows, k, fine)


def refine_up(branch: Branch, fine_step_kmh: float, kick: Kick | None, store: "BranchStore | None" = None,
              **kw) -> np.ndarray:
    """Rows of an upward branch with the speeds between its last quiet speed and its first
    hunting one filled in at `fine_step_kmh`, continued from the saved state of the last quiet
    speed with the same `kick` (kept in `store`, if given, as refine_down). Needs a branch run
    with states=True."""
    rows = branch.rows
    onset = next((i for i, r in enumerate(rows) if hunting(r)), None)
    if onset is None or onset == 0 or branch.states is None:
        return rows
    k = onset - 1
    lo, hi = float(rows[k]["speed_kmh"]), float(rows[onset]["speed_kmh"])
    speeds = [s for s in np.arange(lo + fine_step_kmh, hi - 1e-9, fine_step_kmh) if s < hi - 1e-9]
    if not speeds:
        return rows
    fine = kept_continuation(speeds, store, start_state=branch.states[k], kick=kick, **kw).rows
    return _merge(rows, k, fine)


@dataclass
class NonlinearAnalysis:
    """Both continuation branches (coarse, with the boundary refined) and what they show;
    ``runs``, when the speeds were kept on disk (nonlinear_analysis's keep_dir): for each
    sequence ('down', 'down_fine', 'up', 'up_fine'), (speeds taken from an earlier run, speeds
    run now)."""
    down: np.ndarray
    up: np.ndarray
    critical: NonlinearCritical
    settings: dict
    runs: dict = field(default_factory=dict)



def branch_settings(*, dwell: float, up_dwell: float, window: float, output_interval: float,
                    start_values: Mapping[str, float] | None, fmu: Path | str, fine_step_kmh: float | None,
                    kick: Kick, first_dwell: float | None = None, fmi_version: int | str | None = None) -> dict:
    """The settings of branch_job (plain types, for another process): dwell and up_dwell (s per
    speed, downward and upward), first_dwell (s, at the top speed; default dwell), window,
    output_interval (s), parameter overrides (SI), the FMU, the refinement step (km/h, None or 0:
    none), the upward kick and the FMI version (None: that of the FMU)."""
    return dict(dwell=float(dwell), first_dwell=float(first_dwell or dwell), up_dwell=float(up_dwell),
                window=float(window), output_interval=float(output_interval),
                start_values=dict(start_values or {}), fmu=str(fmu), fine_step=fine_step_kmh,
                kick=dict(amplitude_m=kick.amplitude_m, length_m=kick.length_m, lead_m=kick.lead_m),
                fmi_version=fmi_version_for(fmu, fmi_version))


# ------------------------------------------------------------------------------------------------
# the speeds of a continuation kept on disk, for a rerun to resume


#: the folder of a nonlinear analysis's output folder that keeps each continuation speed, and the
#: record of the settings in it
KEPT_DIR = "continuation_kept"
KEPT_SETTINGS = "settings.json"
#: the sequences of speeds a nonlinear analysis keeps: each branch and its refinement
SEQUENCES = ("down", "down_fine", "up", "up_fine")


class ContinuationFailed(SimulationError):
    """A continuation failed partway (its FMU refused a step): ``sequence`` ('down', 'up', ...
    or 'continuation'), ``speed_kmh`` the speed it failed at and ``finished`` the speeds finished
    before it (kept on disk, when the continuation kept its speeds)."""

    def __init__(self, message: str, sequence: str = "continuation", speed_kmh: float = math.nan,
                 finished: int = 0, cause: SimulationError | None = None):
        super().__init__(message, cause.status if cause else "failed", cause.time if cause else None,
                         cause.log if cause else ())
        self.sequence, self.speed_kmh, self.finished = sequence, float(speed_kmh), int(finished)


class BranchStore:
    """The speeds of one sequence `name` of a continuation kept in `folder`: speed i of it as the
    file ``name.iii.npz``, which holds its row (one row of row_dtype), the time at its end (s) and
    the serialized FMU state there, written atomically once the speed is finished. ``reused``
    counts the speeds load gave back, ``ran`` those kept since."""

    def __init__(self, folder: Path | str, name: str):
        self.folder, self.name = Path(folder), str(name)
        self.reused = 0
        self.ran = 0

    def _path(self, i: int) -> Path:
        return self.folder / f"{self.name}.{i:03d}.npz"

    def _index(self, path: Path) -> int | None:
        tail = path.name[len(self.name) + 1:-len(".npz")]
        return int(tail) if tail.isdigit() else None

    def _read(self, i: int) -> tuple[np.ndarray, tuple[float, bytes]] | None:
        """Speed i as kept: its one-row array and (time s, serialized state); None when it is not
        kept or its file is unreadable or not a row of row_dtype."""
        try:
            with np.load(self._path(i), allow_pickle=False) as z:
                row, t, state = z["row"], float(z["time"][0]), z["state"].tobytes()
        except (OSError, ValueError, KeyError):
            return None
        if row.dtype != np.dtype(row_dtype()) or len(row) != 1:
            return None
        return row, (t, state)

    def load(self, speeds_kmh: Sequence[float]) -> tuple[np.ndarray, list[tuple[float, bytes]]]:
        """The rows and end states of the longest run of kept speeds that begins `speeds_kmh`
        (km/h, in order); files beyond it (kept on another path of speeds) are removed, so that
        the speeds after it run again."""
        rows, states = [], []
        for i, s in enumerate(speeds_kmh):
            kept = self._read(i)
            if kept is None or float(kept[0]["speed_kmh"][0]) != float(s):      # runs again
                break
            rows.append(kept[0])
            states.append(kept[1])
        for path in self.folder.glob(f"{self.name}.*.npz"):
            i = self._index(path)
            if i is not None and i >= len(rows):
                path.unlink()
        self.reused += len(rows)
        return (np.concatenate(rows) if rows else np.zeros(0, dtype=row_dtype())), states

    def keep(self, i: int, row: np.ndarray, state: tuple[float, bytes]) -> None:
        """Keep speed i of the sequence: its one-row array and (time s, serialized state)."""
        buf = io.BytesIO()
        np.savez(buf, row=row, time=np.array([float(state[0])]), state=np.frombuffer(state[1], dtype=np.uint8))
        atomic_write(self._path(i), buf.getvalue())
        self.ran += 1

    def rows(self) -> np.ndarray:
        """The rows of the speeds kept, from the first on without a gap, in the order they ran
        (read only: nothing is removed, unlike load)."""
        rows = []
        for i in range(self.count()):
            kept = self._read(i)
            if kept is None:
                break
            rows.append(kept[0])
        return np.concatenate(rows) if rows else np.zeros(0, dtype=row_dtype())

    def count(self) -> int:
        """How many speeds are kept, from the first on without a gap (what a rerun takes up)."""
        n = 0
        while self._path(n).exists():
            n += 1
        return n


def kept_rows(folder: Path | str, direction: str) -> np.ndarray:
    """The rows a branch ('down' or 'up') kept in a nonlinear analysis's keep_dir, its coarse
    speeds and then its refinement, in the order they ran (for what an interrupted or failed
    analysis leaves readable)."""
    return np.concatenate([BranchStore(folder, direction).rows(), BranchStore(folder, f"{direction}_fine").rows()])


def kept_speeds(folder: Path | str) -> dict[str, int]:
    """The speeds kept in a nonlinear analysis's keep_dir, per sequence (SEQUENCES), none left out."""
    return {name: BranchStore(folder, name).count() for name in SEQUENCES}


def kept_continuation(speeds_kmh: Sequence[float], store: BranchStore | None, *,
                      start_state: tuple[float, bytes] | None = None, first_dwell: float | None = None,
                      on_speed: Callable[[dict], None] | None = None, **kw) -> Branch:
    """continuation(speeds_kmh, states=True, ...) whose speeds are kept in `store` as each
    finishes, resuming after those already kept there: the first speed not kept starts from the
    FMU state at the end of the last kept one (a continuation is deterministic, so the rows are
    those of a run without a break, bit for bit). on_speed sees the speeds run now. kw:
    continuation's settings. Raises ContinuationFailed (the speeds finished before stay kept)
    when the FMU fails partway."""
    speeds = [float(s) for s in speeds_kmh]
    label = store.name if store is not None else "continuation"
    rows, states = store.load(speeds) if store is not None else (np.zeros(0, dtype=row_dtype()), [])
    m = len(rows)
    if m == len(speeds):
        return Branch(rows, None, states)
    finished = m

    def keep(row: np.ndarray, state: tuple[float, bytes]) -> None:
        nonlocal finished
        if store is not None:
            store.keep(finished, row, state)
        finished += 1
    try:
        br = continuation(speeds[m:], start_state=states[-1] if m else start_state,
                          first_dwell=None if m else first_dwell, states=True, on_speed=on_speed, on_state=keep, **kw)
    except SimulationError as exc:
        kept = f" (kept in {store.folder})" if store is not None and finished else ""
        raise ContinuationFailed(f"the {label} continuation failed at {speeds[finished]:g} km/h, after {finished} of "
                                 f"{len(speeds)} speeds{kept}: {exc}", label, speeds[finished], finished, exc) from exc
    return Branch(np.concatenate([rows, br.rows]), None, states + br.states)


def _branch(direction: str, speeds: list, settings: dict, keep_dir: str | None = None,
            on_speed: Callable[[dict], None] | None = None) -> tuple[np.ndarray, dict]:
    """branch_job's rows and, with keep_dir, the speeds reused and run per sequence."""
    stores = {n: BranchStore(keep_dir, n) for n in (direction, f"{direction}_fine")} if keep_dir else {}
    kw = dict(window=settings["window"], output_interval=settings["output_interval"],
              start_values=settings["start_values"], fmu=settings["fmu"], fmi_version=settings.get("fmi_version"),
              on_speed=on_speed)
    fine_store = stores.get(f"{direction}_fine")
    if direction == "down":
        br = kept_continuation(speeds, stores.get("down"), dwell=settings["dwell"], first_dwell=settings["first_dwell"],
                               **kw)
        rows = (refine_down(br, settings["fine_step"], fine_store, dwell=settings["dwell"], **kw)
                if settings["fine_step"] else br.rows)
    else:
        kick = Kick(**settings["kick"])
        sv = dict(settings["start_values"] or {})
        sv.setdefault("qd_start[23]", 0.0)          # straight running; the kicks disturb it
        kw["start_values"] = sv
        br = kept_continuation(speeds, stores.get("up"), dwell=settings["up_dwell"], kick=kick, **kw)
        rows = (refine_up(br, settings["fine_step"], kick, fine_store, dwell=settings["up_dwell"], **kw)
                if settings["fine_step"] else br.rows)
    return rows, {n: (st.reused, st.ran) for n, st in stores.items()}


def branch_job(direction: str, speeds: list, settings: dict, keep_dir: str | None = None,
               on_speed: Callable[[dict], None] | None = None) -> np.ndarray:
    """One branch ('down' or 'up'), coarse then refined, with branch_settings' `settings` (a
    top-level function, for process pools). keep_dir: a folder where each speed is kept as it
    finishes (BranchStore, sequences `direction` and `direction`_fine) and from which a rerun
    with the same settings resumes (nonlinear_analysis checks the settings); on_speed(row) is
    called after each speed run now."""
    return _branch(direction, speeds, settings, keep_dir, on_speed)[0]


def kept_settings(settings: Mapping[str, Any], down_speeds: Sequence[float], up_speeds: Sequence[float]) -> dict:
    """What KEPT_SETTINGS records of a nonlinear analysis: its branch settings with the FMU as
    its sha256 (not its path), and both branches' speeds (km/h)."""
    out = {k: v for k, v in settings.items() if k != "fmu"}
    out.update(fmu_sha256=file_digest(settings["fmu"]), down_speeds_kmh=[float(x) for x in down_speeds],
               up_speeds_kmh=[float(x) for x in up_speeds])
    return out


def open_keep_dir(keep_dir: Path | str, settings: Mapping[str, Any], down_speeds: Sequence[float],
                  up_speeds: Sequence[float]) -> str:
    """Make `keep_dir` ready for branch_job: created if need be, its KEPT_SETTINGS checked against
    these settings and speeds (written when there is none; SettingsMismatch naming what differs
    otherwise) and the temporary files of a write cut short removed. Returns it as a string (for
    another process)."""
    Path(keep_dir).mkdir(parents=True, exist_ok=True)
    check_settings(Path(keep_dir) / KEPT_SETTINGS, kept_settings(settings, down_speeds, up_speeds),
                   "continuation speeds")
    remove_tmp_files(keep_dir)
    return str(keep_dir)


def in_worker(fn: Callable, *args) -> tuple[Any, list, BaseException | None]:
    """fn(*args) as a pool worker runs it: (its result or None, the warnings it raised as
    (category, message) pairs, the exception it raised or None). The warnings are not shown in
    the worker, whose display the caller does not control, but returned for the caller to raise
    again (rewarn); the exception is returned rather than raised so that the warnings before it
    are not lost."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")     # each distinct warning once
        try:
            result, error = fn(*args), None
        except Exception as exc:    # returned: the caller raises it after showing the warnings
            result, error = None, exc
    return result, [(w.category, str(w.message)) for w in caught], error


def worker_result(prefix: str, outcome: tuple[Any, list, BaseException | None]):
    """The result of an in_worker outcome, its warnings raised again first (rewarn, after
    `prefix`); the exception it returned is raised."""
    result, caught, error = outcome
    rewarn(prefix, caught)
    if error is not None:
        raise error
    return result


def rewarn(prefix: str, caught: Sequence[tuple]) -> None:
    """Raise again, in the calling process, the warnings in_worker returned, each message after
    `prefix`, so that they show as this process shows warnings (the CLI: one line)."""
    for category, message in caught:
        cat = category if isinstance(category, type) and issubclass(category, Warning) else UserWarning
        warnings.warn(f"{prefix}: {message}", cat, stacklevel=2)


def _leave_interrupts_to_the_parent() -> None:
    """A branch worker ignores SIGINT (Ctrl-C reaches the whole process group): the parent ends
    the workers itself (branch_pool), without a traceback from each."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextmanager
def branch_pool(processes: int = 2) -> Iterator[multiprocessing.pool.Pool]:
    """A pool of spawned processes for continuation branches (``pool.apply_async(branch_job,
    ...)``). A multiprocessing pool rather than an executor: when the body raises, also on
    Ctrl-C or SIGTERM in the parent, its workers are terminated at once instead of being waited
    for until their branches end."""
    pool = multiprocessing.get_context("spawn").Pool(processes, initializer=_leave_interrupts_to_the_parent)
    try:
        yield pool
    except BaseException:
        pool.terminate()
        pool.join()
        raise
    pool.close()
    pool.join()


def nonlinear_analysis(*, top_kmh: float = 300.0, bottom_kmh: float = 60.0, up_from_kmh: float = 160.0,
                       step_kmh: float = 10.0, fine_step_kmh: float | None = 2.0, dwell: float = 60.0,
                       first_dwell: float | None = None, up_dwell: float = 120.0, window: float = 10.0,
                       output_interval: float = 0.01, start_values: Mapping[str, float] | None = None,
                       kick: Kick | None = None, fmu: Path | str | None = None, parallel: bool = True,
                       progress: bool = False, fmi_version: int | str | None = None,
                       keep_dir: Path | str | None = None) -> NonlinearAnalysis:
    """Downward continuation top_kmh -> bottom_kmh and upward continuation up_from_kmh -> top_kmh
    in steps of step_kmh (km/h), dwell / up_dwell s per speed, the boundaries refined at
    fine_step_kmh (None: not refined). The down branch starts from the paper's disturbance (or
    `start_values`), the up branch from straight running, kicked at every speed (`kick`, default
    Kick()). With `parallel`, the two branches run in two processes. fmi_version: 2 or 3 (None:
    that of `fmu`, or 2 for the default FMU).

    keep_dir: a folder where every speed's row and end state are kept as it finishes
    (BranchStore; KEPT_SETTINGS records the settings): a rerun with the same settings takes the
    kept speeds and runs only the rest, each branch and refinement from its last kept state;
    with other settings it raises SettingsMismatch naming them. When a branch fails
    (ContinuationFailed), the other still runs to its end, and the first failure is raised. The
    warnings the branches raise are raised again here, after 'continuation down: ' or '... up: '."""
    version = fmi_version_for(fmu, fmi_version)
    path = resolve(fmu, version)
    check_start_values(dict(start_values or {}), path)
    down_speeds = speed_grid(top_kmh, bottom_kmh, step_kmh)
    up_speeds = speed_grid(top_kmh, up_from_kmh, step_kmh)[::-1]
    kick = kick or Kick()
    settings = branch_settings(dwell=dwell, up_dwell=up_dwell, window=window, output_interval=output_interval,
                               start_values=start_values, fmu=path, fine_step_kmh=fine_step_kmh, kick=kick,
                               first_dwell=first_dwell, fmi_version=version)
    settings.update(top_kmh=float(top_kmh), bottom_kmh=float(bottom_kmh), up_from_kmh=float(up_from_kmh),
                    step_kmh=float(step_kmh))
    keep = open_keep_dir(keep_dir, settings, down_speeds, up_speeds) if keep_dir is not None else None
    jobs = (("down", down_speeds), ("up", up_speeds))
    if parallel:
        with branch_pool(2) as pool:
            pending = [(d, pool.apply_async(in_worker, (_branch, d, sp, settings, keep))) for d, sp in jobs]
            # both awaited, also when one fails: the other's speeds are then all finished and kept
            outcomes = [(d, job.get()) for d, job in pending]
    else:
        outcomes = [(d, in_worker(_branch, d, sp, settings, keep)) for d, sp in jobs]
    rows, runs, errors = {}, {}, []
    for d, (result, caught, error) in outcomes:
        rewarn(f"continuation {d}", caught)
        if error is not None:
            errors.append(error)
        else:
            rows[d], counts = result
            runs.update(counts)
    if len(errors) > 1 and all(isinstance(e, ContinuationFailed) for e in errors):
        first, second = errors
        head, _, log = str(first).partition("\n")
        raise ContinuationFailed(f"{head}; the {second.sequence} continuation failed too, at {second.speed_kmh:g} "
                                 f"km/h after {second.finished} speed(s)" + (f"\n{log}" if log else ""),
                                 first.sequence, first.speed_kmh, first.finished, first)
    if errors:
        raise errors[0]
    return NonlinearAnalysis(rows["down"], rows["up"], nonlinear_critical(rows["down"], rows["up"]), settings, runs)

"""Speed sweeps: run the vehicle FMU at every speed x parameter combination and write one row per
case, incrementally, to ``DIR/sweep.csv``.

- Cases run in parallel on a local process pool (default), or on a Dask cluster when a
  scheduler address is given (the FMU file is shipped to the workers with the tasks; the
  workers need ``railfmu`` installed).
- Each finished case is appended to the CSV as one line, flushed and synced at once, so an
  interrupted sweep keeps every finished row; run again with the same DIR, it skips the cases it
  finds there and runs only the rest. A partly written last line (a kill during the write) is
  dropped. ``DIR/sweep.json`` records the settings that change results (duration, sampling,
  window, the swept parameters' names, the FMU file's sha256); a rerun with different ones is
  refused rather than mixed (railfmu.analyses.sweep_table).
- A case that raises is recorded with its error (column ``error``) and does not stop the others;
  ``retry_failed`` runs such cases again.
- SIGINT or SIGTERM to the sweeping process (Ctrl-C, a batch system's stop) ends the sweep at
  once: the workers are terminated (their unfinished cases run again on resume), the finished
  rows stay, and :class:`SweepInterrupted` carries the signal number (the CLI exits 128 + it).
  Further signals during that clean-up are ignored, so that no worker is left behind. The workers
  ignore SIGINT themselves (a terminal's Ctrl-C reaches the whole process group; the main process
  decides) and, on Linux, die with the main process if it is killed outright.
- The local pool runs on the "spawn" start method, which imports the calling script again in every
  worker: a script must call :func:`sweep` under ``if __name__ == "__main__":``. An unguarded call
  is detected before any worker starts (:class:`UnguardedMainError`, saying what to do).

- On irregular track (``track="low"`` or ``"high"``: the German high-speed spectra of the Track
  FMU) every case is also run for every seed of ``seeds``: the vehicle is co-simulated with a
  Track FMU (railfmu.cosim, communication step ``H``), and the rows gain the seed and the ride and
  safety figures of the window (Sperling Wz, Y/Q, body accelerations). Such sweeps run on the local
  pool and find Track.fmu next to the vehicle FMU.

Amplitudes, rms and frequencies are taken over the last ``window`` seconds (default 10 s, the
quasi-steady state). Column units are in their names (mm, Hz, kN, s); speeds in km/h.
"""
from __future__ import annotations

import ast
import ctypes
import hashlib
import importlib
import itertools
import multiprocessing
import os
import signal
import sys
import tempfile
import threading
import time
import warnings
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator, Mapping, Sequence

import numpy as np

from ..core.errors import ParameterError
from ..core.fmu import model_parameter, resolve
from ..core.simulate import simulate
from ..core.validation import check_start_values, one_of, positive, positive_int
from ..core.validation import speeds_kmh as speeds_kmh_checked
from ..cosim.trains import TrackSpec, cosimulate, truck_centre_offset
from .assessment import track_summary
from .metrics import RECORD, static_axle_load, window_metrics
from .sweep_table import (CSV_NAME, append_row, columns, prepare_dir, read_sweep, settings_meta)

#: track spectra a sweep can run on (TrackSpec names, without "none")
TRACK_SPECTRA = ("low", "high")
#: how long a sweep waits for a dask scheduler to answer before it refuses the address, s
SCHEDULER_CONNECT_TIMEOUT = 5.0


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
            raise ParameterError(f"sets[{k!r}]: no values", "sets")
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


#: the key of a row under which run_case returns the warnings its case raised (not a CSV column)
WARNINGS_KEY = "warnings"


def run_case(case: Mapping, settings: Mapping, fmu: str | bytes) -> dict:
    """Run one case and return its row (never raises for a failing simulation: the row then
    carries the error). settings: duration, output_interval, window (s). The warnings the case
    raised are not shown in the worker (whose display the caller does not control) but returned
    under WARNINGS_KEY as (category, message) pairs, for the sweeping process to raise again."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")     # each distinct warning once per case
        row = _run_case(case, settings, fmu)
    row[WARNINGS_KEY] = [(w.category, str(w.message)) for w in caught]
    return row


def _rewarn(row: dict) -> None:
    """Raise again, in the sweeping process, the warnings a worker's case returned, each prefixed
    with its case, so that they show as that process shows warnings (the CLI: one line)."""
    for category, message in row.pop(WARNINGS_KEY, ()):
        warnings.warn(f"case {row['case']}: {message}", category if isinstance(category, type) and
                      issubclass(category, Warning) else UserWarning, stacklevel=2)


def _run_case(case: Mapping, settings: Mapping, fmu: str | bytes) -> dict:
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
    and safety figures of the window. These come from every communication step H, as the track
    command computes them, whatever the output interval: Y/Q is made of flange impacts a few ms
    long, and its 2 m mean needs the samples (assessment.yq_maxima)."""
    H, dt = settings["H"], settings["output_interval"]
    r = cosimulate(1, case["speed_kmh"], settings["duration"], track=TrackSpec(spectrum=settings["track"], seed=case["seed"]),
                   H=H, vehicle_start_values=case["params"], record_every=1, fmu_dir=path.parent)
    v = track_summary(r, settings["duration"] - settings["window"], truck_centre_offset(case["params"]))["vehicles"][0]
    ride = dict(Wz_lateral=v["Wz_lateral"], Wz_vertical=v["Wz_vertical"], max_YQ=v["max_YQ"],
                max_YQ_2m_mean=v["max_YQ_2m_mean"], max_abs_body_lateral_acc_ms2=v["max_abs_body_lateral_acc_ms2"],
                max_abs_body_vertical_acc_ms2=v["max_abs_body_vertical_acc_ms2"])
    return r.vehicles[0][::int(round(dt / H))], ride


# ------------------------------------------------------------------------------------------------
# the sweep


class SweepIncomplete(RuntimeError):
    """Some cases did not finish because a worker was lost; rerunning the sweep resumes them."""


class SweepInterrupted(KeyboardInterrupt):
    """The sweep was stopped by a signal (SIGINT or SIGTERM, number `signum`) after its workers
    were ended; the finished rows are in `csv_path` and rerunning the sweep resumes the rest.
    A KeyboardInterrupt, so that code which catches Exception does not swallow it."""

    def __init__(self, signum: int, csv_path: Path):
        self.signum = int(signum)
        self.csv_path = Path(csv_path)
        super().__init__(f"interrupted by {signal.Signals(self.signum).name}; the finished rows are in "
                         f"{self.csv_path}: run the same sweep again to resume")


class UnguardedMainError(RuntimeError):
    """sweep() was called at the top level of a script without an ``if __name__ == "__main__":``
    guard; the worker processes (start method "spawn") would import the script and run it again."""


def _unguarded_script_call() -> str | None:
    """The file and line of the calling script's top-level statement when it calls sweep() outside
    an ``if __name__ == "__main__":`` block, else None (also when the script cannot be read).
    Only a script run as __main__ from a file matters: the spawn workers re-import exactly that."""
    frame = sys._getframe(1)
    while frame is not None:
        g = frame.f_globals
        if frame.f_code.co_name == "<module>" and g.get("__name__") == "__main__" and g.get("__file__"):
            break
        frame = frame.f_back
    if frame is None:
        return None
    path, line = frame.f_globals["__file__"], frame.f_lineno
    if os.path.basename(path) == "__main__.py":
        return None                  # multiprocessing does not re-run a package's __main__.py
    try:
        tree = ast.parse(Path(path).read_text(), filename=path)
    except (OSError, SyntaxError, ValueError):
        return None

    def is_main_guard(node: ast.stmt) -> bool:
        t = node.test if isinstance(node, ast.If) else None
        if not (isinstance(t, ast.Compare) and len(t.ops) == 1 and isinstance(t.ops[0], ast.Eq)):
            return False
        sides = [t.left, t.comparators[0]]
        return (any(isinstance(x, ast.Name) and x.id == "__name__" for x in sides)
                and any(isinstance(x, ast.Constant) and x.value == "__main__" for x in sides))

    for node in tree.body:
        if node.lineno <= line <= (node.end_lineno or node.lineno):
            if is_main_guard(node) and any(b.lineno <= line <= (b.end_lineno or b.lineno) for b in node.body):
                return None
            return f"{path}:{line}"
    return None


class _SignalStop:
    """SIGINT and SIGTERM handlers for the duration of a sweep (main thread only): the first
    signal raises KeyboardInterrupt where the main thread is, later ones are ignored, so
    that the clean-up after the first (ending the workers) cannot itself be interrupted."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        self.signum: int | None = None
        self._previous: dict[int, object] = {}

    def _handler(self, signum: int, frame) -> None:
        if self.signum is None:
            self.signum = signum
            raise KeyboardInterrupt
        # a second Ctrl-C while the workers are being ended: ignored, the clean-up finishes

    @contextmanager
    def installed(self) -> Iterator["_SignalStop"]:
        if threading.current_thread() is not threading.main_thread():
            yield self               # signals are delivered to the main thread only
            return
        for s in self.SIGNALS:
            self._previous[s] = signal.signal(s, self._handler)
        try:
            yield self
        finally:
            for s, h in self._previous.items():
                signal.signal(s, h)


def sweep(speeds_kmh: Sequence[float], out: Path | str, *, duration: float = 60.0,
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
    for name, x in (("duration", duration), ("window", window), ("output_interval", output_interval), ("H", H)):
        positive(name, x, "s")
    if track is None and seeds is not None:
        raise ParameterError("seeds are the irregular track's: give track='low' or 'high' as well", "seeds")
    if track is not None:
        one_of("track", track, TRACK_SPECTRA)
        seeds = [1] if seeds is None else list(seeds)
        if not seeds:
            raise ParameterError("seeds: no seeds given", "seeds")
        for s in seeds:
            if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or not 0 <= s <= 2147483647:
                raise ParameterError(f"seed {s!r} must be an integer in [0, 2147483647]", "seeds")
        if scheduler:
            raise ParameterError("a sweep on irregular track runs on the local pool (workers), not on a scheduler",
                                 "scheduler")
        k = output_interval / H
        if abs(k - round(k)) > 1e-9 * k or round(k) < 1:
            raise ParameterError(f"output_interval = {output_interval} s must be a multiple of H = {H} s",
                                 "output_interval")
    if window > duration:
        raise ParameterError(f"window = {window} s is longer than the run ({duration} s)", "window")
    if window < 40 * output_interval:
        raise ParameterError(f"window = {window} s holds fewer than 40 samples at output_interval = "
                             f"{output_interval} s", "window")
    if workers is not None:
        positive_int("workers", workers)
    where = None if scheduler else _unguarded_script_call()
    if where:
        raise UnguardedMainError(
            f"sweep() is called at the top level of the script ({where}): its worker processes import the script "
            "again and would run the sweep once more each. Put the call under 'if __name__ == \"__main__\":' "
            "(README, 'Stability analysis').")
    speeds = speeds_kmh_checked(speeds_kmh)
    path = resolve(fmu)
    if track is not None and not (path.parent / "Track.fmu").exists():
        raise ParameterError(f"a sweep on irregular track needs Track.fmu next to {path} (make fmus builds it)", "fmu")
    cases = make_cases(speeds, sets, seeds if track is not None else None)
    set_names = list(cases[0]["params"]) if cases else []
    for params in {tuple(c["params"].items()) for c in cases}:
        check_start_values(dict(params), path)   # unknown names and bad values fail here, before any run
    out = Path(out)
    header = columns(set_names, track is not None)
    meta = settings_meta(duration, output_interval, window, set_names, path, track=track, H=H)
    client = _connect(scheduler) if scheduler else None      # refused before any file is written
    try:
        done = prepare_dir(out, meta, header, retry_failed)
    except BaseException:
        if client is not None:
            client.close()
        raise
    # longest first (LPT): hunting at the higher speeds costs more per simulated second (flange
    # impacts, force iterations), so the cheap cases fill the pool's tail
    todo = sorted((c for c in cases if c["case"] not in done), key=lambda c: -c["speed_kmh"])
    settings = dict(duration=float(duration), output_interval=float(output_interval), window=float(window))
    if track is not None:
        settings.update(track=track, H=float(H))
    bar = None
    if progress:
        from tqdm import tqdm        # optional display, imported only when a bar is shown
        bar = tqdm(total=len(cases), initial=len(cases) - len(todo), unit="case", desc="sweep")
    lost = 0
    stop = _SignalStop()
    try:
        with stop.installed(), open(out / CSV_NAME, "a", newline="") as f:
            if todo:
                runner = _run_dask if scheduler else _run_pool
                rows = runner(todo, settings, path, workers if client is None else client)
                try:
                    for row in rows:
                        if row is None:
                            lost += 1
                        else:
                            _rewarn(row)
                            append_row(f, header, row)
                        if bar is not None:
                            bar.update(1)
                finally:
                    rows.close()      # ends the workers now, whatever stopped the loop
    except KeyboardInterrupt:
        raise SweepInterrupted(stop.signum or signal.SIGINT, out / CSV_NAME) from None
    finally:
        if bar is not None:
            bar.close()
        if client is not None:
            client.close()
    if lost:
        raise SweepIncomplete(f"{lost} case(s) did not finish because a worker was lost; run the sweep "
                              f"again with the same DIR to resume")
    return read_sweep(out / CSV_NAME)


#: modules every case needs that railfmu does not import up front (scipy.linalg's LAPACK, for the
#: EN 14363 filter): imported when a worker starts, so that a case's elapsed_s is its own time and
#: the first case of each worker is not the slowest
WORKER_IMPORTS = ("scipy.linalg.lapack",)


def _worker_init() -> None:
    """Set up a pool worker: SIGINT ignored (the main process ends the pool), and on Linux a
    SIGKILL when the main process dies, so that a killed sweep leaves no worker running; then the
    WORKER_IMPORTS."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        try:
            PR_SET_PDEATHSIG = 1
            ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        except (OSError, AttributeError):   # no prctl: the main process's clean-up still ends the pool
            pass
        if os.getppid() == 1:               # the parent died before prctl took effect
            os._exit(1)
    for name in WORKER_IMPORTS:
        importlib.import_module(name)


def _end_workers(procs: Sequence[multiprocessing.process.BaseProcess], grace: float = 2.0) -> None:
    """Terminate the pool's worker processes (SIGTERM, then SIGKILL after `grace` s) and reap them."""
    for p in procs:
        if p.is_alive():
            p.terminate()
    deadline = time.monotonic() + grace
    for p in procs:
        p.join(max(0.0, deadline - time.monotonic()))
    for p in procs:
        if p.is_alive():
            p.kill()
            p.join(5.0)


def _run_pool(todo: list[dict], settings: dict, path: Path, workers: int | None):
    """Yield the rows of `todo` as a local process pool finishes them (None for a case lost with
    a crashed worker). Closed early (an interruption), it ends the workers at once: the cases they
    were running are not waited for."""
    n = min(workers or os.cpu_count() or 1, len(todo))
    before = set(multiprocessing.active_children())
    ex = ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("spawn"),
                             initializer=_worker_init)
    finished = False
    try:
        futs = [ex.submit(run_case, c, settings, str(path)) for c in todo]
        for fut in as_completed(futs):
            try:
                yield fut.result()
            except BrokenProcessPool:
                yield None
        finished = True
    finally:
        if not finished:
            # the pool's workers are the children started since it was made (public API, unlike
            # the executor's own table of processes)
            _end_workers([p for p in multiprocessing.active_children() if p not in before])
        ex.shutdown(wait=True, cancel_futures=True)


def _connect(address: str, timeout: float = SCHEDULER_CONNECT_TIMEOUT):
    """A dask.distributed Client of the scheduler at `address`; ParameterError naming it when no
    scheduler answers within `timeout` s."""
    try:
        # heavy, and needed only with a scheduler: imported when one is given
        from distributed import Client
    except ImportError:  # pragma: no cover - dask[distributed] is a dependency
        raise RuntimeError("a scheduler needs dask.distributed: pip install 'dask[distributed]'") from None
    try:
        return Client(address, set_as_default=False, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as exc:
        raise ParameterError(f"scheduler = {address!r}: no dask scheduler answered within {timeout:g} s "
                             f"({type(exc).__name__}: {exc})", "scheduler") from None


def _run_dask(todo: list[dict], settings: dict, path: Path, client):
    """Yield the rows of `todo` as the Dask cluster of `client` (a distributed.Client, which the
    caller closes) finishes them (None for a case whose worker was lost); closed early (an
    interruption), it cancels the unfinished cases on the cluster."""
    from distributed import as_completed as dask_completed   # loaded with the Client (_connect)
    finished, futs = False, []
    try:
        blob = client.scatter(Path(path).read_bytes(), broadcast=True)
        futs = [client.submit(run_case, c, settings, blob, pure=False) for c in todo]
        for fut in dask_completed(futs, loop=client.loop):
            try:
                yield fut.result()
            except Exception:    # the task itself never raises (run_case records errors): a lost worker
                yield None
        finished = True
    finally:
        if not finished and futs:
            client.cancel(futs)  # an interruption: the cluster drops the unfinished cases

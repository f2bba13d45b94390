"""Speed sweeps (railfmu.sweep): the CSV and its columns, resuming after a real interruption (a
sweep subprocess killed halfway), partly written lines, failing cases, bad input, and the Dask
path on a LocalCluster giving the same rows as the local process pool."""
from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from railfmu.analyses.assessment import track_summary, yq_maxima
from railfmu.analyses.classify import LABELS
import railfmu.analyses.sweep as sweep_module
from railfmu.analyses.sweep import sweep
from railfmu.analyses.sweep_table import CSV_NAME, read_rows, read_sweep
from railfmu.core.errors import ParameterError
from railfmu.cosim.trains import TrackSpec, cosimulate, truck_centre_offset

ROOT = Path(__file__).resolve().parents[1]
FIRST_COLUMNS = ["speed_kmh", "max_abs_q1_mm", "rms_q1_mm", "flange_contact", "frequency_hz", "motion"]


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "python")] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    return env


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "railfmu", *args]


def _data_lines(path: Path) -> list[str]:
    return path.read_text().splitlines()[1:] if path.exists() else []


def _sweep_with_rows(args: list[str], rows: int, timeout: float) -> subprocess.Popen:
    """The sweep command started in a session of its own, returned once its CSV holds `rows`
    data rows (failing if it ends first or takes longer than `timeout` s)."""
    proc = subprocess.Popen(args, env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    csv_path = Path(args[args.index("--out") + 1]) / CSV_NAME
    deadline = time.monotonic() + timeout
    try:
        while len(_data_lines(csv_path)) < rows:
            assert proc.poll() is None, f"the sweep ended before it could be interrupted: {proc.stderr.read()!r}"
            assert time.monotonic() < deadline, f"the sweep wrote no {rows} row(s) within {timeout:g} s"
            time.sleep(0.01)
    except BaseException:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
        raise
    return proc


def test_sweep_resumes_after_kill_without_losing_or_duplicating_rows(tmp_path, vehicle_fmu):
    out = tmp_path / "sweep"
    args = _cli("sweep", "--from", "200", "--to", "300", "--step", "10", "--duration", "20", "--out", str(out),
                "--workers", "1", "--no-progress")
    proc = _sweep_with_rows(args, 3, 60)
    csv_path = out / CSV_NAME
    try:
        os.killpg(proc.pid, signal.SIGKILL)           # the sweep and its worker: a hard interruption
    finally:
        proc.wait(timeout=30)
    before = _data_lines(csv_path)
    assert 3 <= len(before) < 11, f"not interrupted halfway: {len(before)} of 11 rows"

    done = subprocess.run(args, env=_env(), capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    after = _data_lines(csv_path)
    assert after[:len(before)] == before             # finished rows kept as they were
    header, rows = read_rows(csv_path)
    for c in FIRST_COLUMNS + ["case", "error"]:
        assert c in header
    speeds = sorted(float(r["speed_kmh"]) for r in rows)
    assert speeds == [200.0 + 10 * k for k in range(11)]         # none lost, none twice
    assert len({r["case"] for r in rows}) == 11
    res = read_sweep(out)
    assert not any(res["error"])
    assert set(res["motion"]) <= set(LABELS)
    assert np.all(res["max_abs_q1_mm"] >= res["rms_q1_mm"])
    assert np.all(res["duration_s"] == 20.0)
    # a third run has nothing left to do and changes nothing
    again = subprocess.run(args, env=_env(), capture_output=True, text=True, timeout=60)
    assert again.returncode == 0 and _data_lines(csv_path) == after


def _children(pid: int) -> list[int]:
    """Live (not zombie) processes whose parent is `pid` (Linux /proc)."""
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            state, ppid = stat[stat.rindex(")") + 2:].split()[:2]
            if int(ppid) == pid and state != "Z":
                out.append(int(d.name))
    return out


def _alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat[stat.rindex(")") + 2] != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("signals, code", [((signal.SIGINT, signal.SIGINT), 130), ((signal.SIGTERM,), 143)],
                         ids=["sigint-twice", "sigterm"])
def test_signal_to_the_main_process_ends_the_sweep_and_its_workers(tmp_path, vehicle_fmu, signals, code):
    """As a batch system does: the signal goes to the sweeping process alone, once the first row is
    written (a second SIGINT right after the first, as an impatient user sends). The sweep exits
    within seconds with 128 + the signal, keeps its rows, leaves no worker running and no leaked
    semaphore, and the same command then finishes the rest."""
    out = tmp_path / "sweep"
    args = _cli("sweep", "--from", "160", "--to", "300", "--step", "20", "--duration", "20", "--out", str(out),
                "--workers", "2", "--no-progress")
    proc = _sweep_with_rows(args, 1, 90)
    csv_path = out / CSV_NAME
    try:
        workers = _children(proc.pid)
        t0 = time.monotonic()
        for k, sig in enumerate(signals):
            if k:
                time.sleep(0.02)
            os.kill(proc.pid, sig)
        _, err = proc.communicate(timeout=15)
        took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == code, err
    assert took < 10, f"took {took:.1f} s to stop"
    assert "resume" in err and "Traceback" not in err and "leaked" not in err, err
    assert len(workers) >= 2                          # the pool was running (plus the resource tracker)
    deadline = time.monotonic() + 5
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not [w for w in workers if _alive(w)], "worker processes left running"
    before = _data_lines(csv_path)
    assert 1 <= len(before) < 8

    done = subprocess.run(args, env=_env(), capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    after = _data_lines(csv_path)
    assert after[:len(before)] == before
    assert sorted(float(r["speed_kmh"]) for r in read_rows(csv_path)[1]) == [160.0 + 20 * k for k in range(8)]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_sigterm_ends_a_sweep_on_a_dask_cluster(tmp_path, vehicle_fmu):
    """The same on the Dask path: a script runs a sweep on a LocalCluster it started; SIGTERM to
    the script once a row is written cancels the cluster's unfinished tasks, the sweep raises
    SweepInterrupted (exit 143 here), the row stays, the cluster's processes end, and the local
    pool then finishes the sweep."""
    pytest.importorskip("distributed")
    out = tmp_path / "sweep"
    script = tmp_path / "dask_sweep.py"
    script.write_text(
        "import sys\nfrom distributed import LocalCluster\n"
        "from railfmu.analyses.sweep import SweepInterrupted, sweep\n\n"
        "if __name__ == '__main__':\n"
        "    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as c:\n"
        "        try:\n"
        f"            sweep([160.0 + 20 * k for k in range(8)], {str(out)!r}, duration=20.0, fmu={str(vehicle_fmu)!r},\n"
        "                  scheduler=c.scheduler_address, progress=False)\n"
        "        except SweepInterrupted as exc:\n"
        "            print(exc, file=sys.stderr)\n"
        "            sys.exit(128 + exc.signum)\n")
    proc = subprocess.Popen([sys.executable, str(script)], env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    deadline = time.monotonic() + 120
    try:
        while len(_data_lines(out / CSV_NAME)) < 1:
            assert proc.poll() is None, f"the sweep ended before it could be interrupted: {proc.stderr.read()!r}"
            assert time.monotonic() < deadline, "the sweep wrote no row within 120 s"
            time.sleep(0.02)
        family = _children(proc.pid)
        family += [g for c in family for g in _children(c)]
        t0 = time.monotonic()
        os.kill(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=30)
        took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == 143 and "resume" in err and "Traceback" not in err, err
    assert took < 15, f"took {took:.1f} s to stop"
    deadline = time.monotonic() + 10
    while any(_alive(w) for w in family) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert family and not [w for w in family if _alive(w)], "cluster processes left running"
    before = _data_lines(out / CSV_NAME)
    assert 1 <= len(before) < 8
    rows = sweep([160.0 + 20 * k for k in range(8)], out, duration=20.0, workers=2, fmu=vehicle_fmu, progress=False)
    assert len(rows) == 8 and _data_lines(out / CSV_NAME)[:len(before)] == before


def test_unguarded_script_is_refused_with_what_to_do(tmp_path, vehicle_fmu):
    """A script that calls sweep() at its top level, without the __main__ guard, would be run again
    by each spawned worker: refused before any worker starts, naming the guard; the same script
    with the guard runs."""
    body = (f"from railfmu.analyses.sweep import sweep\n"
            f"rows = sweep([250.0], {str(tmp_path / 'out')!r}, duration=1.0, window=0.5, workers=1, "
            f"fmu={str(vehicle_fmu)!r}, progress=False)\nprint(len(rows))\n")
    bad = tmp_path / "unguarded.py"
    bad.write_text(body)
    r = subprocess.run([sys.executable, str(bad)], env=_env(), capture_output=True, text=True, timeout=120)
    assert r.returncode != 0 and 'if __name__ == "__main__":' in r.stderr and "unguarded.py:2" in r.stderr
    assert not (tmp_path / "out").exists()
    good = tmp_path / "guarded.py"
    good.write_text('if __name__ == "__main__":\n' + "".join("    " + line + "\n" for line in body.splitlines()))
    r = subprocess.run([sys.executable, str(good)], env=_env(), capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "1", r.stderr


def test_partly_written_line_is_dropped_and_its_case_rerun(tmp_path, vehicle_fmu):
    out = tmp_path / "s"
    full = sweep([220.0, 250.0], out, duration=2.0, window=1.0, workers=1, fmu=vehicle_fmu, progress=False)
    path = out / CSV_NAME
    text = path.read_text()
    path.write_text(text[:-20])                        # a kill in the middle of the last write
    again = sweep([220.0, 250.0], out, duration=2.0, window=1.0, workers=1, fmu=vehicle_fmu, progress=False)
    assert len(again) == 2 and sorted(again["speed_kmh"]) == [220.0, 250.0]
    key = lambda r: r["speed_kmh"]                      # noqa: E731
    for a, b in zip(sorted(full, key=key), sorted(again, key=key)):
        assert a["max_abs_q1_mm"] == b["max_abs_q1_mm"] and a["motion"] == b["motion"]


def test_failing_case_is_recorded_and_the_others_finish(tmp_path, vehicle_fmu):
    out = tmp_path / "f"
    # lambda = 0 is refused by the model (the smoothing speed must be > 0)
    res = sweep([250.0], out, duration=2.0, window=1.0, sets={"lambda": [0.01, 0.0]}, workers=2, fmu=vehicle_fmu, progress=False)
    assert len(res) == 2
    bad = res[res["lambda"] == 0.0][0]
    good = res[res["lambda"] == 0.01][0]
    assert "lambda" in bad["error"] and np.isnan(bad["max_abs_q1_mm"])
    assert good["error"] == "" and good["motion"] in LABELS
    # a rerun does not repeat the failure, --retry-failed does (and it fails again, once)
    assert len(sweep([250.0], out, duration=2.0, window=1.0, sets={"lambda": [0.01, 0.0]}, workers=1, fmu=vehicle_fmu,
                     progress=False)) == 2
    res = sweep([250.0], out, duration=2.0, window=1.0, sets={"lambda": [0.01, 0.0]}, workers=1, fmu=vehicle_fmu, progress=False,
                retry_failed=True)
    assert len(res) == 2 and sum(bool(e) for e in res["error"]) == 1


def test_set_grid_makes_one_row_per_combination(tmp_path, vehicle_fmu):
    res = sweep([200.0, 250.0], tmp_path / "g", duration=2.0, window=1.0, sets={"mu": [0.05, 0.06]}, workers=2, fmu=vehicle_fmu,
                progress=False)
    assert sorted(zip(res["speed_kmh"], res["mu"])) == [(200.0, 0.05), (200.0, 0.06), (250.0, 0.05), (250.0, 0.06)]
    with open(tmp_path / "g" / CSV_NAME) as f:
        assert next(csv.reader(f))[:4] == ["case", "speed_kmh", "mu", "duration_s"]


def test_bad_input_gives_clear_errors(tmp_path, vehicle_fmu):
    with pytest.raises(ValueError, match="unknown variable 'muu'"):
        sweep([250.0], tmp_path / "a", duration=2.0, window=1.0, sets={"muu": [0.1]}, fmu=vehicle_fmu, progress=False)
    with pytest.raises(ValueError, match="window"):
        sweep([250.0], tmp_path / "b", duration=2.0, window=10.0, fmu=vehicle_fmu, progress=False)
    sweep([250.0], tmp_path / "c", duration=2.0, window=1.0, workers=1, fmu=vehicle_fmu, progress=False)
    with pytest.raises(ValueError, match="other settings"):
        sweep([250.0], tmp_path / "c", duration=3.0, window=1.0, workers=1, fmu=vehicle_fmu, progress=False)
    r = subprocess.run(_cli("sweep", "--from", "300", "--to", "200", "--out", str(tmp_path / "d")), env=_env(),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "from <= to" in r.stderr
    r = subprocess.run(_cli("sweep", "--out", str(tmp_path / "e"), "--set", "mu=abc"), env=_env(),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "not a number" in r.stderr


def test_dask_local_cluster_gives_the_rows_of_the_process_pool(tmp_path, vehicle_fmu):
    distributed = pytest.importorskip("distributed")
    speeds = [220.0, 250.0, 280.0]
    pool = sweep(speeds, tmp_path / "pool", duration=10.0, workers=2, fmu=vehicle_fmu, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        dask = sweep(speeds, tmp_path / "dask", duration=10.0, scheduler=cluster.scheduler_address, fmu=vehicle_fmu,
                     progress=False)
    pool = pool[np.argsort(pool["speed_kmh"])]
    dask = dask[np.argsort(dask["speed_kmh"])]
    assert list(pool["speed_kmh"]) == speeds and not any(pool["error"])
    for name in pool.dtype.names:
        if name == "elapsed_s":
            continue
        a, b = pool[name], dask[name]
        if a.dtype.kind == "f":
            assert np.array_equal(a, b, equal_nan=True), name       # the same runs, bit for bit
        else:
            assert list(a) == list(b), name


# ---- sweeps on irregular track (speeds x parameters x track seeds) ----

def test_track_sweep_rows_and_the_linear_vertical_response(tmp_path, vehicle_fmu):
    """One row per speed x seed on irregular track, with the ride and safety columns. Physics check:
    K* does not couple the vertical coordinates to the lateral ones and F acts on the lateral rows
    only, so the car body's vertical response is linear in the vertical rail input; with the same
    seed (the same phases) the 'high' level is the 'low' one scaled by sqrt(A_v,high / A_v,low)
    (the coefficients of docs/model.md, "Spectra", written out in tests/test_track.py), so the body's largest vertical
    acceleration scales by exactly that factor, and Sperling's Wz (the 1/6.67 power of an integral
    of the squared acceleration) by its 2/6.67 power, although the lateral motion hunts with flange
    impacts."""
    from test_track import COEF
    runs = {lvl: sweep([250.0], tmp_path / lvl, duration=4.0, window=2.0, track=lvl, seeds=[1, 2], workers=2,
                       fmu=vehicle_fmu, progress=False) for lvl in ("low", "high")}
    for lvl, rows in runs.items():
        assert len(rows) == 2 and not any(rows["error"]), rows["error"]
        assert sorted(rows["seed"]) == [1.0, 2.0]
        assert np.all(np.isfinite(rows["Wz_vertical"])) and np.all(rows["Wz_vertical"] > 0)
        assert rows["Wz_vertical"][0] != rows["Wz_vertical"][1]       # another seed, another track
    k = np.sqrt(COEF["high"][0] / COEF["low"][0])
    lo, hi = (np.sort(runs[lvl], order="seed") for lvl in ("low", "high"))
    acc = hi["max_abs_body_vertical_acc_ms2"] / lo["max_abs_body_vertical_acc_ms2"]
    assert np.allclose(acc, k, rtol=1e-6), (acc, k)
    assert np.allclose(hi["Wz_vertical"] / lo["Wz_vertical"], k ** (2 / 6.67), rtol=1e-6)
    assert np.any(hi["flange_contact"])                               # the lateral side is nonlinear


def test_track_sweep_resumes_with_new_seeds_and_refuses_mixing(tmp_path, vehicle_fmu):
    kw = dict(duration=2.0, window=1.0, workers=1, fmu=vehicle_fmu, progress=False)
    first = sweep([250.0], tmp_path / "s", track="low", seeds=[1], **kw)
    more = sweep([250.0], tmp_path / "s", track="low", seeds=[1, 3], **kw)    # only seed 3 is new
    assert sorted(more["seed"]) == [1.0, 3.0] and len(_data_lines(tmp_path / "s" / CSV_NAME)) == 2
    old = more[more["seed"] == 1.0][0]
    assert old["elapsed_s"] == first[0]["elapsed_s"]                          # the row kept, not rerun
    with pytest.raises(ValueError, match="other settings"):
        sweep([250.0], tmp_path / "s", track="high", seeds=[1], **kw)
    with pytest.raises(ValueError, match="columns"):
        sweep([250.0], tmp_path / "s", **kw)                                   # rigid rows into a track sweep


def test_track_sweep_bad_input_gives_clear_errors(tmp_path, vehicle_fmu):
    kw = dict(duration=2.0, window=1.0, fmu=vehicle_fmu, progress=False)
    with pytest.raises(ValueError, match="track = 'medium'"):
        sweep([250.0], tmp_path / "a", track="medium", **kw)
    with pytest.raises(ValueError, match="give track"):
        sweep([250.0], tmp_path / "b", seeds=[1], **kw)
    with pytest.raises(ValueError, match="seed -1"):
        sweep([250.0], tmp_path / "c", track="low", seeds=[-1], **kw)
    with pytest.raises(ValueError, match="multiple of H"):
        sweep([250.0], tmp_path / "d", track="low", output_interval=0.0125, H=0.01, **kw)
    with pytest.raises(ValueError, match="local pool"):
        sweep([250.0], tmp_path / "e", track="low", scheduler="tcp://127.0.0.1:1", **kw)
    r = subprocess.run(_cli("sweep", "--out", str(tmp_path / "f"), "--track", "low", "--seeds", "5-2"), env=_env(),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "range of seeds" in r.stderr


# ---- the row of one run (window_metrics) on a record built in closed form ----

def _constructed_run(hunting_in_tail: bool) -> np.ndarray:
    """30 s at 100 Hz, window the last 10 s. q1: 5 mm at 2 Hz before the window, 2 mm at 2.5 Hz
    in it; q19 3 mm at 2.5 Hz; q3 1 mm; q5 1 mm at 1.5 Hz, raised to 0.95 d between 21 and 23 s
    (inside the window, before its last 2 s); q7 1 mm at 1.5 Hz, raised to 0.92 d in the last
    2 s only if `hunting_in_tail`. Every sine crosses zero midway between two samples (so its
    sampled maximum is A max_k |sin(2 pi f (k + 1/2) dt)|). Flange contact: wheelset 1
    (P_h1) for 3-3.5 s, wheelset 3 (P_h2) for 25-25.2 s. railFy of wheelset 2: 10 kN at 2.5 Hz."""
    from railfmu.analyses.metrics import RECORD
    dt, d = 0.01, 0.015
    t = np.arange(3001) * dt
    res = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in RECORD])
    res["time"] = t

    def sine(A, f, t0=0.0):
        return A * np.sin(2 * np.pi * f * (t - t0 - dt / 2))
    win = t >= 20.0
    res["q[1]"] = np.where(win, sine(2e-3, 2.5, 20.0), sine(5e-3, 2.0))
    res["q[19]"] = sine(3e-3, 2.5)
    res["q[3]"] = sine(1e-3, 2.5)
    res["q[5]"] = np.where((t >= 21.0) & (t < 23.0), 0.95 * d / 1e-3, 1.0) * sine(1e-3, 1.5)
    res["q[7]"] = np.where((t >= 28.0) & hunting_in_tail, 0.92 * d / 1e-3, 1.0) * sine(1e-3, 1.5)
    res["wheelset[1].P_h1"] = np.where((t >= 3.0) & (t <= 3.5), 1e4, 0.0)
    res["wheelset[3].P_h2"] = np.where((t >= 25.0) & (t <= 25.2), 1e4, 0.0)
    res["wheelset[2].railFy"] = sine(1e4, 2.5)
    return res


def test_window_metrics_of_a_constructed_run():
    """Amplitudes and rms over the window only (the larger motion before it does not count; the
    rms of a sine over whole periods is A / sqrt 2, to the one extra sample of the window), the
    whole run's maximum separately, frequencies (the spectral peak to its resolution, crossing
    rates to their linear interpolation), which wheelsets touched a flange in the window and when the first
    contact of the run was, and hunting: a wheelset at 0.95 d earlier in the window is not
    hunting, one at 0.92 d in its last 2 s (>= 0.9 d) is."""
    from railfmu.analyses.metrics import sigmaY_limit
    from railfmu.analyses.metrics import window_metrics
    axle, d, dt = 136.1e3, 0.015, 0.01
    row = window_metrics(_constructed_run(False), 250.0, 10.0, axle, d)

    def peak(A, f):                  # sampled maximum of a sine crossing zero midway between samples, mm
        return A * np.max(np.abs(np.sin(2 * np.pi * f * (np.arange(int(1 / (f * dt)) + 1) + 0.5) * dt))) * 1e3
    assert row["max_abs_q1_mm"] == pytest.approx(peak(2e-3, 2.5), rel=1e-9)
    assert row["max_abs_q1_run_mm"] == pytest.approx(peak(5e-3, 2.0), rel=1e-9)
    assert row["rms_q1_mm"] == pytest.approx(2.0 / np.sqrt(2), rel=1e-3)
    assert row["max_abs_q19_mm"] == pytest.approx(peak(3e-3, 2.5), rel=1e-9)
    assert row["frequency_hz"] == pytest.approx(2.5, abs=0.02)
    assert row["crossing_frequency_hz"] == pytest.approx(2.5, rel=1e-9)
    assert row["max_abs_u_mm"] == pytest.approx(peak(0.95 * d, 1.5), rel=1e-9)
    assert row["frequency_u_hz"] == pytest.approx(1.5, rel=1e-5)       # crossings off the half-sample grid
    assert row["flange_contact"] and row["flange_wheelsets"] == "3"
    assert row["first_flange_s"] == 3.0
    assert row["motion"] == "periodic" and row["section_period"] == 1
    assert not row["hunting"]
    assert row["sigmaY_limit_kN"] == pytest.approx(sigmaY_limit(axle) / 1e3)
    assert row["sigmaY_rms_kN"] == pytest.approx(10.0 / np.sqrt(2), rel=0.03)
    assert window_metrics(_constructed_run(True), 250.0, 10.0, axle, d)["hunting"]


def test_track_sweep_safety_figures_do_not_depend_on_the_output_interval(tmp_path, vehicle_fmu):
    """Y/Q is made of flange impacts a few ms long and its 2 m mean spans 29 ms at 250 km/h, so a
    10 ms record cannot resolve either (from one, the 2 m mean comes out about 10 times too large
    in this case). The sweep takes them from every communication step, as the track command does:
    at 10 ms and at 1 ms output the rows carry the figures of track_summary over the same
    co-simulation, to the bit; a record too coarse for 2 m is refused."""
    dur, win = 6.0, 3.0
    r = cosimulate(1, 250.0, dur, track=TrackSpec(spectrum="low", seed=1), H=1e-3, fmu_dir=Path(vehicle_fmu).parent)
    ref = track_summary(r, dur - win, truck_centre_offset({}))["vehicles"][0]
    assert ref["max_YQ"] > 1.0                      # flange impacts in the window: the case tests something
    for dt in (0.01, 0.001):
        rows = sweep([250.0], tmp_path / f"s{dt}", duration=dur, window=win, output_interval=dt, track="low",
                     seeds=[1], workers=1, fmu=vehicle_fmu, progress=False)
        assert rows["max_YQ"][0] == ref["max_YQ"] and rows["max_YQ_2m_mean"][0] == ref["max_YQ_2m_mean"], dt
    with pytest.raises(ParameterError, match="smaller H"):
        yq_maxima(r.vehicles[0][::10], r.info["speed"], dur - win)


def test_the_flange_column_is_text_in_the_csv_and_spelled_out_on_screen(tmp_path, vehicle_fmu):
    """Hunting at 300 km/h reaches the flanges of all four wheelsets: the CSV holds '1 2 3 4' (a
    spreadsheet reads text, not the number 1234), the table prints '1, 2, 3, 4', and a sweep
    directory written with the old '1234' form still resumes and reads the same."""
    out = tmp_path / "fl"
    args = ("sweep", "--speeds", "300:300:10", "--duration", "30", "--window", "5", "--workers", "1",
            "--no-progress", "--out", str(out))
    r = subprocess.run(_cli(*args), env=_env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "1, 2, 3, 4" in r.stdout and "1234" not in r.stdout
    header, rows = read_rows(out / CSV_NAME)
    assert rows[0]["flange_wheelsets"] == "1 2 3 4"
    assert read_sweep(out)["flange_wheelsets"][0] == "1234"
    # the same directory as an earlier version wrote it, then resumed with one more speed
    path = out / CSV_NAME
    path.write_text(path.read_text().replace(",1 2 3 4,", ",1234,"))
    res = sweep([290.0, 300.0], out, duration=30.0, window=5.0, workers=1, fmu=vehicle_fmu, progress=False)
    by_speed = {r["speed_kmh"]: str(r["flange_wheelsets"]) for r in res}
    assert by_speed[300.0] == "1234" and by_speed[290.0].isdigit()       # the old row, the new one
    assert read_rows(path)[1][1]["flange_wheelsets"] == " ".join(by_speed[290.0])


def test_a_warning_in_a_sweep_case_reaches_the_sweeping_process_with_its_case(monkeypatch):
    """A case's warnings are not printed by the worker (with a source line, in a display the
    caller does not control) but returned with its row and raised again by the sweep."""
    def warns(case, settings, fmu):
        warnings.warn("the window holds a transient", RuntimeWarning)
        return dict(case=case["case"], error="")
    monkeypatch.setattr(sweep_module, "_run_case", warns)
    row = sweep_module.run_case(dict(case="speed_kmh=250.0"), {}, "")
    assert row["warnings"] == [(RuntimeWarning, "the window holds a transient")]
    with pytest.warns(RuntimeWarning, match=r"^case speed_kmh=250.0: the window holds a transient$"):
        sweep_module._rewarn(row)
    assert "warnings" not in row

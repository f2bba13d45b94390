"""Long runs that are interrupted keep what they finished and resume: the resonance curve's
crossings and the nonlinear continuations' speeds. A resumed run runs only what is missing (counted)
and gives the same rows, bit for bit, as a run without a break (same machine, same FMU: each
crossing and each continuation is deterministic); a rerun with other settings is refused, naming
them, and changes nothing. Kept short: one vehicle, a few speeds, dwells of 2 s."""
from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from railfmu.analyses.bridge import (CURVE_DTYPE, RESONANCE_CSV, RESONANCE_SETTINGS, CrossingLog, crossing_settings,
                                     refined_resonance_curve)
from railfmu.analyses.continuation import (KEPT_SETTINGS, BranchStore, ContinuationFailed, Kick, branch_job,
                                           branch_pool, branch_settings, continuation, in_worker, kept_speeds,
                                           nonlinear_analysis, rewarn)
from railfmu.analyses.resume import SettingsMismatch, remove_tmp_files
from railfmu.cli import main
from railfmu.core.fmu import resolve
from railfmu.core.results import read_csv
from railfmu.report import EarlierResults, make_report

ROOT = Path(__file__).resolve().parents[1]

# ------------------------------------------------------------------------ resonance curve ----

#: one vehicle over the default 25 m span: 3 grid speeds, the top one's maximum refined to 20
#: km/h (3 golden-section crossings), 6 crossings of about 2 s simulated each
CURVE = dict(n_vehicles=1, speeds_kmh=[200.0, 230.0, 260.0], refine_kmh=20.0, bridge={"L": 25.0})


def _settings() -> dict:
    return crossing_settings(1, None, bridge=CURVE["bridge"], track="none")


def _curve(log: CrossingLog | None = None, on_speed=None):
    return refined_resonance_curve(CURVE["n_vehicles"], CURVE["speeds_kmh"], refine_kmh=CURVE["refine_kmh"],
                                   bridge=CURVE["bridge"], on_speed=on_speed, done=log.done if log else None)


@pytest.fixture(scope="module")
def whole_curve():
    """The curve run without a break."""
    return _curve()


def test_a_resonance_curve_interrupted_after_two_crossings_resumes_with_only_the_missing_ones(tmp_path, whole_curve):
    log = CrossingLog(tmp_path, _settings())
    seen = []

    def keep_then_stop(row) -> None:
        log.append(row)
        seen.append(row)
        if len(seen) == 2:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        _curve(log, keep_then_stop)
    again = CrossingLog(tmp_path, _settings())
    assert sorted(again.done) == [200.0, 230.0]
    ran = []
    curve = _curve(again, lambda row: (again.append(row), ran.append(row[0])))
    n = len(whole_curve.points)
    assert n == 6 and len(ran) == n - 2 and curve.reused == 2 and 200.0 not in ran and 230.0 not in ran
    assert curve.points.tobytes() == whole_curve.points.tobytes()
    assert curve.peaks == whole_curve.peaks
    # and a third run runs nothing
    third = _curve(CrossingLog(tmp_path, _settings()), lambda row: pytest.fail(f"ran {row[0]} km/h again"))
    assert third.reused == n and third.points.tobytes() == whole_curve.points.tobytes()


def _bridge_cli(out: Path, *extra: str) -> list[str]:
    return ["bridge", "--vehicles", "1", "--speeds", "200:260:30", "--refine", "20", "--no-progress", *extra,
            "--out", str(out)]


def test_the_bridge_command_resumes_a_curve_cut_short_and_writes_the_same_files(tmp_path, capsys):
    """What an interruption leaves (the settings record, the first crossings' lines, a line cut
    by the kill): the rerun runs the other crossings only, and its resonance.csv and
    resonance.json are those of the run without a break, byte for byte."""
    whole, cut = tmp_path / "whole", tmp_path / "cut"
    assert main(_bridge_cli(whole)) == 0
    assert "6 run now, 0 reused" in capsys.readouterr().out
    lines = (whole / RESONANCE_CSV).read_text().splitlines()
    cut.mkdir()
    (cut / RESONANCE_SETTINGS).write_bytes((whole / RESONANCE_SETTINGS).read_bytes())
    kept = [ln.rsplit(",", 1)[0] for ln in lines[1:] if ln.split(",")[0] in ("200.0", "260.0")]   # without `refined`
    (cut / RESONANCE_CSV).write_text(lines[0].rsplit(",", 1)[0] + "\n" + "\n".join(kept) + "\n230.0,0.92")
    assert main(_bridge_cli(cut)) == 0
    out = capsys.readouterr().out
    assert "reusing the 2 crossing(s)" in out and "4 run now, 2 reused" in out
    for name in (RESONANCE_CSV, "resonance.json"):
        assert (cut / name).read_bytes() == (whole / name).read_bytes(), name


def test_a_bridge_rerun_with_other_settings_is_refused_naming_the_options_and_changes_nothing(tmp_path, capsys):
    out = tmp_path / "curve"
    assert main(_bridge_cli(out)) == 0
    capsys.readouterr()
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    for extra, flag in ((("--H", "5e-4"), "--H"), (("--set", "mu=0.1"), "--set"), (("--span", "30"), "--span"),
                        (("--lead-in", "12"), "--lead-in")):
        assert main(_bridge_cli(out, *extra)) == 2
        err = capsys.readouterr().err
        lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
        assert len(lines) == 1 and "Traceback" not in err and flag in lines[0] and "other settings" in lines[0], err
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before


def test_a_resonance_csv_without_its_settings_record_is_not_reused(tmp_path):
    (tmp_path / RESONANCE_CSV).write_text(",".join(n for n, _ in CURVE_DTYPE) + "\n200.0,1,1,1,1,1,1\n")
    with pytest.raises(SettingsMismatch, match=RESONANCE_SETTINGS):
        CrossingLog(tmp_path, {"H_s": 1e-3})
    assert not (tmp_path / RESONANCE_SETTINGS).exists()


def test_a_crossing_whose_yq_is_not_resolved_is_kept_as_nan_and_read_back_exactly(tmp_path):
    """Y/Q that the communication step cannot resolve is 'nan' in resonance.csv (README,
    "Resonance curves that resume"): read back as NaN by the project's and numpy's readers, and a
    crossing's other figures exactly (the shortest repr of each double)."""
    row = (250.0, 0.1 + 0.2, 1 / 3, math.nan, 0.04, 65032.692269508305, 0.0)
    log = CrossingLog(tmp_path, {"H_s": 0.02})
    log.append(row)
    again = CrossingLog(tmp_path, {"H_s": 0.02})
    kept = again.done[250.0]
    assert math.isnan(kept[3]) and [x for k, x in enumerate(kept) if k != 3] == [x for k, x in enumerate(row) if k != 3]
    assert "nan" in (tmp_path / RESONANCE_CSV).read_text().splitlines()[1].split(",")
    assert math.isnan(read_csv(tmp_path / RESONANCE_CSV)["max_YQ"][0])


# -------------------------------------------------------------------- continuations ----

#: the downward branch from developed hunting (15 s at 300 km/h) in coarse steps, 2 s per speed:
#: hunting holds down to 200 km/h and is gone at 120, so the refinement fills in 195 ... 125
#: km/h at 5 km/h from the state kept at 200: 4 coarse and 15 fine speeds
DOWN = [300.0, 200.0, 120.0, 60.0]


@pytest.fixture(scope="module")
def down_settings() -> dict:
    return branch_settings(dwell=2.0, up_dwell=2.0, window=1.0, output_interval=0.01, start_values={}, fmu=resolve(None),
                           fine_step_kmh=5.0, kick=Kick(), first_dwell=15.0)


@pytest.fixture(scope="module")
def whole_down(down_settings) -> np.ndarray:
    return branch_job("down", DOWN, down_settings)


@pytest.mark.parametrize("stop_after", [2, 6])
def test_a_continuation_interrupted_partway_resumes_from_its_kept_state_bit_for_bit(tmp_path, down_settings,
                                                                                  whole_down, stop_after):
    """Stopped after its second speed (coarse) or its sixth (inside the refinement), the branch
    keeps those speeds; rerun, it runs only the others and its rows are the unbroken branch's."""
    assert len(whole_down) == 19 and whole_down["hunting"][1] and not whole_down["hunting"][-2]
    ran: list[float] = []

    def stop(row) -> None:
        ran.append(row["speed_kmh"])
        if len(ran) == stop_after:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        branch_job("down", DOWN, down_settings, str(tmp_path), stop)
    assert sum(kept_speeds(tmp_path).values()) == stop_after
    first = list(ran)
    ran.clear()
    rows = branch_job("down", DOWN, down_settings, str(tmp_path), lambda row: ran.append(row["speed_kmh"]))
    assert len(ran) == len(whole_down) - stop_after and not set(ran) & set(first)
    assert rows.tobytes() == whole_down.tobytes()


def test_a_stray_temporary_file_and_a_state_of_another_path_are_not_taken(tmp_path, down_settings, whole_down):
    """A kill during a write leaves a temporary file, never a half-written state; a kept speed
    that is not the one the branch has at that place (another path of speeds) runs again."""
    branch_job("down", DOWN[:2], down_settings, str(tmp_path))
    (tmp_path / ".down.002.npz.123.railfmu.tmp").write_bytes(b"cut short")
    store = BranchStore(tmp_path, "down")
    rows, states = store.load([300.0, 210.0, 120.0])
    assert len(rows) == 1 and store.reused == 1 and not (tmp_path / "down.001.npz").exists()
    assert rows.tobytes() == whole_down[:1].tobytes() and len(states) == 1
    (tmp_path / ".notes.tmp").write_text("a user's file")
    remove_tmp_files(tmp_path)          # as a rerun does before it runs: its own temporary files only
    assert sorted(p.name for p in tmp_path.glob(".*")) == [".notes.tmp"]


def test_nonlinear_analysis_rerun_takes_every_kept_speed_and_refuses_other_settings(tmp_path):
    kw = dict(top_kmh=300, bottom_kmh=280, up_from_kmh=290, step_kmh=10, fine_step_kmh=5.0, dwell=2.0, up_dwell=2.0,
              window=1.0, first_dwell=4.0)
    keep = tmp_path / "kept"
    na = nonlinear_analysis(**kw, keep_dir=keep)
    assert na.runs["down"] == (0, 3) and na.runs["up"] == (0, 2)
    again = nonlinear_analysis(**kw, keep_dir=keep)
    assert again.runs["down"] == (3, 0) and again.runs["up"] == (2, 0)
    assert again.down.tobytes() == na.down.tobytes() and again.up.tobytes() == na.up.tobytes()
    before = {p.name: p.read_bytes() for p in keep.iterdir()}
    with pytest.raises(SettingsMismatch) as err:
        nonlinear_analysis(**{**kw, "up_dwell": 3.0}, keep_dir=keep)
    assert set(err.value.differences) == {"up_dwell"} and "up_dwell: 2.0 there, 3.0 now" in str(err.value)
    assert {p.name: p.read_bytes() for p in keep.iterdir()} == before
    assert json.loads((keep / KEPT_SETTINGS).read_text())["down_speeds_kmh"] == [300.0, 290.0, 280.0]


def test_a_branch_that_fails_partway_keeps_its_finished_speeds_and_the_other_branch_finishes(tmp_path):
    """A force iteration cut to 5 iterations fails at the first flange impact, some 6 s into the
    downward branch (its fourth speed, 2 s each): the three speeds before stay kept, the same rows
    as a continuation through them alone, and the upward branch still runs to its end."""
    sv = {"maxIterations": 5.0}
    keep = tmp_path / "kept"
    with pytest.raises(ContinuationFailed) as err:
        nonlinear_analysis(top_kmh=300, bottom_kmh=250, up_from_kmh=290, step_kmh=10, fine_step_kmh=None, dwell=2.0, up_dwell=2.0, window=1.0, start_values=sv,
                           keep_dir=keep)
    e = err.value
    assert e.sequence == "down" and e.finished == 3 and e.speed_kmh == 270.0 and "maxIterations" in str(e)
    assert kept_speeds(keep) == {"down": 3, "down_fine": 0, "up": 2, "up_fine": 0}
    rows, _ = BranchStore(keep, "down").load([300.0, 290.0, 280.0])
    alone = continuation([300.0, 290.0, 280.0], dwell=2.0, window=1.0, start_values=sv).rows
    assert rows.tobytes() == alone.tobytes()


def _warns_in_a_worker(message: str) -> str:
    warnings.warn(message, RuntimeWarning)
    return "done"


def test_a_warning_in_a_branch_worker_reaches_the_parent_as_one_line(capfd):
    """A branch worker does not print its warnings (with a source line, in a display the caller
    does not control): they come back with the result and are raised again in the parent, after
    the branch's name, where the command line shows them as one 'warning:' line."""
    with branch_pool(1) as pool:
        result, caught, error = pool.apply_async(in_worker, (_warns_in_a_worker, "the window holds a transient")).get()
    assert (result, error) == ("done", None) and caught == [(RuntimeWarning, "the window holds a transient")]
    assert "warn" not in capfd.readouterr().err        # nothing printed by the worker
    with pytest.warns(RuntimeWarning, match=r"^continuation down: the window holds a transient$"):
        rewarn("continuation down", caught)


def _sigint_as_a_terminal_gives_it() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _interrupted(argv: list, env: dict, ready) -> str:
    """Run the command, interrupt it with SIGINT (as Ctrl-C at a terminal) once ready() holds
    (or after 120 s), and return its one error line: exit 130, no traceback, and how to resume."""
    p = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         stdin=subprocess.DEVNULL, preexec_fn=_sigint_as_a_terminal_gives_it)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and p.poll() is None and not ready():
        time.sleep(0.01)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "Traceback" not in err and "run the same command to resume" in lines[0], err
    return lines[0]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="signals a child process")
def test_stability_interrupted_by_sigint_keeps_its_finished_speeds_and_the_rerun_runs_only_the_rest(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "python")] + ([os.environ["PYTHONPATH"]]
                                                                             if os.environ.get("PYTHONPATH") else [])))
    out = tmp_path / "st"
    argv = [sys.executable, "-m", "railfmu", "stability", "--nonlinear", "--top", "300", "--bottom", "240",
            "--up-from", "300", "--step", "10", "--fine-step", "0", "--dwell", "10", "--up-dwell", "10",
            "--out", str(out)]
    line = _interrupted(argv, env, lambda: (out / "continuation_kept" / "down.001.npz").exists())
    kept = kept_speeds(out / "continuation_kept")["down"]
    assert 2 <= kept < 7 and f"down {kept}" in line
    partial = out / "continuation_down.partial.csv"           # the finished speeds, readable now
    assert str(partial) in line and len(read_csv_rows(partial)) == kept
    early = read_csv_rows(partial)
    r = subprocess.run(argv, env=env, capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"down {kept} speed(s) kept, {7 - kept} run now" in r.stdout
    whole = read_csv_rows(out / "continuation_down.csv")
    assert len(whole) == 7 and whole[:kept] == early and not partial.exists()


def read_csv_rows(path: Path) -> list[str]:
    return path.read_text().splitlines()[1:]


STABILITY = ["stability", "--nonlinear", "--top", "250", "--bottom", "240", "--up-from", "250", "--step", "10",
             "--fine-step", "0", "--dwell", "10", "--up-dwell", "10"]


def test_a_stability_rerun_with_other_settings_is_refused_naming_the_option_and_changes_nothing(tmp_path, capsys):
    out = tmp_path / "st"
    assert main([*STABILITY, "--out", str(out)]) == 0
    capsys.readouterr()
    keep = out / "continuation_kept"
    before = {p.name: p.read_bytes() for p in keep.iterdir()}
    assert main([*STABILITY, "--dwell", "11", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].count("--dwell: 10.0 there, 11.0 now") == 1 and "--up-dwell" not in lines[0]
    assert {p.name: p.read_bytes() for p in keep.iterdir()} == before


def test_a_continuation_that_fails_partway_says_in_one_error_line_what_it_kept(tmp_path, capsys):
    """From a start 3e-5 rad/s in yaw, hunting reaches the flanges some 13 s in, in the second
    speed (10 s each), where a force iteration cut to 5 iterations does not converge: the first
    speed is kept, and the error line says so."""
    out = tmp_path / "st"
    argv = ["stability", "--nonlinear", "--top", "300", "--bottom", "280", "--up-from", "300", "--step", "10",
            "--fine-step", "0", "--dwell", "10", "--up-dwell", "10", "--set", "maxIterations=5",
            "--set", "qd_start[23]=3e-5", "--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert "the down continuation failed at 290 km/h, after 1 of 3 speeds" in lines[0] and "down 1" in lines[0]
    assert kept_speeds(out / "continuation_kept")["down"] == 1
    rows = read_csv_rows(out / "continuation_down.partial.csv")
    assert len(rows) == 1 and rows[0].startswith("300") and "continuation_down.partial.csv" in lines[0]
    assert "maxIterations" in err           # the FMU's log, indented below the error line


def test_a_resonance_curve_whose_crossing_fails_names_its_speed_and_keeps_the_others(tmp_path, capsys):
    """A force iteration cut to 5 iterations fails at the first flange impact on the high
    disturbance track at 300 km/h (some 0.8 s in), not at 100 or 200 km/h: those two stay kept."""
    out = tmp_path / "curve"
    argv = ["bridge", "--vehicles", "1", "--speeds", "100:300:100", "--track", "high", "--set", "maxIterations=5",
            "--no-progress", "--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert "the crossing at 300 km/h failed" in lines[0] and "the 2 crossing(s) finished are kept" in lines[0]
    assert sorted(CrossingLog(out, json.loads((out / RESONANCE_SETTINGS).read_text())).done) == [100.0, 200.0]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="signals a child process")
def test_a_resonance_curve_interrupted_by_sigint_keeps_its_crossings_and_the_rerun_runs_only_the_rest(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "python")] + ([os.environ["PYTHONPATH"]]
                                                                             if os.environ.get("PYTHONPATH") else [])))
    out = tmp_path / "curve"
    argv = [sys.executable, "-m", "railfmu", "bridge", "--vehicles", "1", "--speeds", "200:260:5", "--refine", "10",
            "--no-progress", "--out", str(out)]
    csv = out / RESONANCE_CSV
    line = _interrupted(argv, env, lambda: csv.exists() and len(csv.read_text().splitlines()) >= 3)
    kept = len(csv.read_text().splitlines()) - 1
    assert kept >= 2 and f"the {kept} crossing(s) finished are kept" in line
    r = subprocess.run(argv, env=env, capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=300)
    assert r.returncode == 0, r.stderr
    total = len(csv.read_text().splitlines()) - 1
    assert kept < total and f"crossings: {total - kept} run now, {kept} reused" in r.stdout, r.stdout


# ------------------------------------------------------------------------------ the report ----

def test_a_report_resumes_its_continuations_from_the_speeds_it_kept_and_says_so(tmp_path):
    """The report's three continuations (down, up, down at twice the dwell) keep their speeds as
    they finish. With some of them lost, as after an interruption, a rerun goes on from the last
    kept state: its continuation tables are byte-identical to the first run's, and the report
    says how many speeds it took over. Kept speeds of other settings are refused, unchanged."""
    out = tmp_path / "rep"
    kw = dict(duration=12.0, speeds_kmh=[290.0, 300.0], dwell=12.0, up_dwell=12.0, bottom_kmh=280.0,
              fine_step_kmh=None, workers=1, progress=False)
    make_report(out, **kw)
    tables = ("continuation_down.csv", "continuation_up.csv", "continuation_down_2x_dwell.csv")
    first = {name: (out / name).read_bytes() for name in tables}
    kept, kept_check = out / "continuation_kept", out / "continuation_kept_2x_dwell"
    assert kept_speeds(kept) == {"down": 3, "down_fine": 0, "up": 2, "up_fine": 0}
    assert kept_speeds(kept_check)["down"] == 3
    # lost: the last two speeds down, the second up, the last of the check
    for p in (kept / "down.001.npz", kept / "down.002.npz", kept / "up.001.npz", kept_check / "down.002.npz"):
        p.unlink()
    (out / "report.md").unlink()
    make_report(out, **kw)
    assert {name: (out / name).read_bytes() for name in tables} == first
    text = (out / "report.md").read_text()
    assert "except 2 of the 2 sweep speeds" in text and "4 continuation speeds kept by an earlier run" in text
    assert kept_speeds(kept) == {"down": 3, "down_fine": 0, "up": 2, "up_fine": 0}
    # what is kept is taken over, not run again: a kept row altered on disk shows in the table
    with np.load(kept / "down.000.npz") as z:
        parts = {k: z[k].copy() for k in z.files}
    parts["row"]["max_abs_q1_mm"] = 123.25
    np.savez(kept / "down.000.npz", **parts)
    (out / "report.md").unlink()
    make_report(out, **kw)
    down = (out / "continuation_down.csv").read_text().splitlines()
    assert down[1:] != first["continuation_down.csv"].decode().splitlines()[1:] and "123.25" in down[1]
    assert down[2:] == first["continuation_down.csv"].decode().splitlines()[2:]
    # another dwell: the kept speeds are not continued from (the report is gone, so the
    # continuations' record is what refuses it)
    (out / "report.md").unlink()
    record = (kept / KEPT_SETTINGS).read_bytes()
    with pytest.raises(EarlierResults, match="continuation_kept holds the continuation speeds .*dwell"):
        make_report(out, **{**kw, "dwell": 14.0})
    assert (kept / KEPT_SETTINGS).read_bytes() == record and kept_speeds(kept)["down"] == 3

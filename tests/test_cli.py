"""The command line as a user meets it: a mistake gives one ``error:`` line and exit status 2, never
a traceback, and leaves no empty folder behind; the output is checked before anything is
computed; an interrupted run keeps what it wrote; `report` keeps earlier results without
--force; one convention (speed ranges, seeds, progress, --version, the script's name, defaults
and exit codes in --help, warnings on one line); `run` streams every output with its units.

Real processes (`python -m railfmu ...`, tiny durations) where the interpreter's own behaviour
matters (tracebacks, signals, warnings); railfmu.cli.main in the test's process for the many
refusals, which fail before anything runs."""
from __future__ import annotations

import csv
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from railfmu.analyses.bridge import resonance_curve
from railfmu.analyses.metrics import summarize
from railfmu.analyses.assessment import wheel_safety
from railfmu.analyses.single_run import HISTORY, run_to_csv
from railfmu.analyses.sweep import sweep
from railfmu.cli import build_parser, main, prog_name
from railfmu.cli.common import speed_range
from railfmu.core.fmu import all_outputs
from railfmu.core.results import read_csv
from railfmu.core.errors import SimulationError
from railfmu.core.simulate import simulate
from railfmu.cosim.trains import TrackSpec, cosimulate

ROOT = Path(__file__).resolve().parents[1]


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "python")] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    return env


def _cli(*args: str, timeout: float = 300.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "railfmu", *args], env=_env(), capture_output=True, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL)


def _sigint_as_a_terminal_gives_it() -> None:
    """For a child that the test interrupts with SIGINT: its default disposition, as a command
    typed at a terminal has it. A test run started in the background of a script (make test &)
    inherits SIGINT ignored, and Python then keeps it ignored in every child it starts."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _one_error_line(stderr: str) -> str:
    """The one ``error:`` line of a refusal's stderr (asserting there is exactly one, and no traceback)."""
    assert "Traceback" not in stderr, stderr
    lines = [ln for ln in stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1, stderr
    return lines[0]


def _refused(capsys, argv: list[str]) -> str:
    """Run main(argv) in this process; assert exit status 2 and one error line; return it."""
    try:
        rc = main(argv)
    except SystemExit as exc:      # argparse's own refusals end the process as a script would
        rc = exc.code
    err = capsys.readouterr().err
    assert rc == 2, err
    return _one_error_line(err)


# ------------------------------------------------------------------- refusals, in process ----

@pytest.fixture
def profiles(tmp_path) -> dict[str, Path]:
    s = np.arange(0.0, 100.0)
    paths = {}
    for name, text in (("empty", ""), ("header_only", "s,alignment,level\n"), ("one_row", "s,alignment,level\n0,0,0\n")):
        paths[name] = tmp_path / f"{name}.csv"
        paths[name].write_text(text)
    paths["in_mm"] = tmp_path / "in_mm.csv"       # alignment in mm where metres are meant
    np.savetxt(paths["in_mm"], np.c_[s, 2.0 * np.sin(s), np.zeros_like(s)], delimiter=",",
               header="s,alignment,level", comments="")
    paths["good"] = tmp_path / "good.csv"
    np.savetxt(paths["good"], np.c_[s * 10, 2e-3 * np.sin(s), 1e-3 * np.cos(s)], delimiter=",",
               header="s,alignment,level", comments="")
    return paths


REFUSALS = [
    # (arguments, a word the error line names)
    (["run", "--duration", "0.1", "--speed", "0"], "km/h"),
    (["run", "--duration", "0.1", "--speed", "1000000"], "km/h"),
    (["run", "--duration", "0.1", "--set", "mu=abc"], "mu=abc"),
    (["run", "--duration", "0.1", "--set", "v=50"], "--speed"),
    (["run", "--duration", "-1"], "--duration"),
    (["bridge", "--vehicles", "1", "--set-bridge", "nModes=0"], "nModes"),
    (["bridge", "--vehicles", "1", "--set-bridge", "m=-1"], "m = -1.0 kg/m"),
    (["bridge", "--vehicles", "1", "--speed", "200", "--speeds", "200:300:50"], "--speed"),
    (["bridge", "--vehicles", "1", "--speeds", "300:200:10"], "from <= to"),
    (["bridge", "--vehicles", "1", "--from", "200"], "--to"),
    (["bridge", "--vehicles", "1", "--track", "low", "--seeds", "1-3"], "one seed"),
    (["bridge", "--vehicles", "1", "--seed", "4"], "--seed"),
    (["track", "--duration", "1", "--settle", "-1"], "--settle"),
    (["track", "--duration", "1", "--settle", "1"], "--settle"),
    (["sweep", "--duration", "20", "--H", "0.001"], "--H"),
    (["sweep", "--duration", "20", "--seed", "3"], "--seeds"),
    (["sweep", "--duration", "20", "--workers", "2", "--scheduler", "tcp://127.0.0.1:9"], "--workers"),
    (["sweep", "--duration", "20", "--speeds", "160:200:10", "--from", "160"], "--speeds"),
    (["sweep", "--duration", "20", "--from", "300", "--to", "200"], "from <= to"),
    (["sweep", "--duration", "20", "--set", "v=50"], "--speeds"),
    (["report", "--duration", "20", "--workers", "1", "--scheduler", "tcp://127.0.0.1:9"], "--workers"),
    (["stability", "--out", "{out}"], "--nonlinear"),
    (["ssp", "--progress"], "--progress"),
    (["ssp", "--method", "jacobi"], "--method"),
]


@pytest.mark.parametrize("argv,word", REFUSALS, ids=[" ".join(a[:1] + a[-2:]) for a, _ in REFUSALS])
def test_a_mistake_is_one_error_line_exit_2_and_leaves_no_folder(tmp_path, capsys, argv, word):
    out = tmp_path / "new" / "deeper"
    argv = [a.replace("{out}", str(out)) for a in argv]
    if "--out" not in argv:
        argv += ["--out", str(out / "x.ssp") if argv[0] == "ssp" else str(out)]
    line = _refused(capsys, argv)
    assert word in line, line
    assert not (tmp_path / "new").exists()


@pytest.mark.parametrize("kind,word", [("empty", "empty"), ("header_only", "4 points"), ("one_row", "4 points"),
                                       ("in_mm", "mm")])
def test_a_bad_profile_is_refused_with_its_reason(tmp_path, capsys, profiles, kind, word):
    line = _refused(capsys, ["track", "--duration", "1", "--settle", "0.5", "--profile", str(profiles[kind]),
                             "--out", str(tmp_path / "t")])
    assert word in line and str(profiles[kind].name) in line
    assert not (tmp_path / "t").exists()


def test_a_spectrum_and_a_profile_together_are_refused(tmp_path, capsys, profiles):
    for cmd in (["track", "--duration", "1", "--settle", "0.5"], ["bridge", "--vehicles", "1"]):
        line = _refused(capsys, cmd + ["--track", "high", "--profile", str(profiles["good"]),
                                       "--out", str(tmp_path / "t")])
        assert "--profile" in line and "--track high" in line
        assert not (tmp_path / "t").exists()


def test_an_output_that_is_a_file_or_lies_under_one_is_refused_before_computing(tmp_path, capsys):
    f = tmp_path / "a_file"
    f.write_text("kept")
    for cmd in (["run", "--duration", "0.1"], ["bridge", "--vehicles", "1"], ["track", "--duration", "1", "--settle", "0.5"],
                ["sweep", "--duration", "20"], ["report", "--duration", "20"],
                ["stability", "--nonlinear"]):
        for out in (f, f / "below"):
            line = _refused(capsys, cmd + ["--out", str(out)])
            assert str(f) in line and "file" in line
    line = _refused(capsys, ["ssp", "--out", str(f / "x.ssp")])
    assert "a_file is a file" in line
    assert f.read_text() == "kept"


def test_a_read_only_output_is_refused_before_computing(tmp_path, capsys):
    """stability --nonlinear computes for many seconds: a folder it cannot write is refused
    first. Root may write anywhere in a chmod-ed folder, so then /sys stands in for one."""
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        target = Path("/sys/railfmu-test")
        if not Path("/sys").is_dir():
            pytest.skip("no read-only folder for root here")
    else:
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o555)
        target = ro / "out"
    t0 = time.perf_counter()
    line = _refused(capsys, ["stability", "--nonlinear", "--out", str(target)])
    assert "cannot write" in line and time.perf_counter() - t0 < 30.0     # refused, not computed first


def test_report_keeps_earlier_results_without_force(tmp_path, capsys):
    out = tmp_path / "rep"
    out.mkdir()
    (out / "report.md").write_text("earlier report")
    line = _refused(capsys, ["report", "--duration", "20", "--out", str(out)])
    assert "--force" in line and "report.md" in line
    assert (out / "report.md").read_text() == "earlier report"
    (out / "report_settings.json").write_text(json.dumps({"duration_s": 999.0}))    # made with other settings
    line = _refused(capsys, ["report", "--duration", "20", "--out", str(out)])
    assert "--force" in line and "other settings" in line
    assert (out / "report.md").read_text() == "earlier report"
    assert json.loads((out / "report_settings.json").read_text()) == {"duration_s": 999.0}
    (out / "report_settings.json").unlink()
    # an earlier sweep made with other settings is kept as well (not moved aside)
    (out / "report.md").unlink()
    (out / "sweep").mkdir()
    meta = {"fmu_sha256": "another build", "duration_s": 999.0, "set_names": []}
    (out / "sweep" / "sweep.json").write_text(json.dumps(meta))
    line = _refused(capsys, ["report", "--duration", "20", "--out", str(out)])
    assert "--force" in line and "sweep" in line
    assert json.loads((out / "sweep" / "sweep.json").read_text()) == meta
    assert not (out / "sweep.previous").exists()


# ----------------------------------------------------------------- one convention ----

def test_one_speed_range_convention_everywhere():
    p = build_parser("railfmu")
    for cmd in (["sweep", "--out", "x"], ["report", "--out", "x"], ["bridge"]):
        a = speed_range(p.parse_args(cmd + ["--speeds", "160:200:20"]))
        b = speed_range(p.parse_args(cmd + ["--from", "160", "--to", "200", "--step", "20"]))
        assert a == b == [160.0, 180.0, 200.0]
    assert speed_range(p.parse_args(["sweep", "--out", "x"])) == speed_range(
        p.parse_args(["sweep", "--out", "x", "--speeds", "160:300:10"]))
    assert speed_range(p.parse_args(["sweep", "--out", "x", "--to", "180"])) == [160.0, 170.0, 180.0]
    assert speed_range(p.parse_args(["bridge"])) is None      # one speed, --speed
    # --seed and --seeds are the same option wherever there is a seed
    for cmd in (["sweep", "--out", "x"], ["bridge"], ["track"], ["ssp", "--out", "x.ssp"]):
        assert p.parse_args(cmd + ["--seed", "3"]).seeds == p.parse_args(cmd + ["--seeds", "3"]).seeds == "3"
    # --progress / --no-progress in every command that runs something
    for cmd in (["run"], ["sweep", "--out", "x"], ["report", "--out", "x"], ["bridge"], ["track"]):
        assert p.parse_args(cmd + ["--no-progress"]).progress is False
        assert p.parse_args(cmd + ["--progress"]).progress is True
        assert p.parse_args(cmd).progress is None                  # decided by whether stderr is a terminal


def test_help_shows_defaults_and_exit_codes_and_the_scripts_own_name(capsys):
    assert prog_name("/usr/local/bin/railfmu") == "railfmu"
    assert prog_name("/x/railfmu/__main__.py") == "python -m railfmu"
    p = build_parser("railfmu")
    for cmd, default in (("run", "(default: 60.0)"), ("sweep", "(default 160:300:10)"), ("bridge", "(default: 8)"),
                         ("track", "(default: 2.0)"), ("report", "(default 180)"), ("stability", "(default: 2.0)")):
        with pytest.raises(SystemExit):
            p.parse_args([cmd, "--help"])
        text = capsys.readouterr().out
        assert text.startswith(f"usage: railfmu {cmd}")
        assert default in text and "exit status:" in text and "2 a usage error" in text


def test_speed_errors_of_the_library_speak_km_h():
    with pytest.raises(ValueError, match=r"speed_kmh = 1000000.0 km/h must lie in \[0, 720\] km/h"):
        simulate(1e6, 0.1)


def test_version_and_usage_line_of_the_installed_name():
    code = "import sys; sys.argv[0] = '/usr/bin/railfmu'; from railfmu.cli import main; sys.exit(main())"
    r = subprocess.run([sys.executable, "-c", code, "--version"], env=_env(), capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.startswith("railfmu 0.")
    r = subprocess.run([sys.executable, "-c", code, "run", "--speed", "x"], env=_env(), capture_output=True, text=True)
    assert r.returncode == 2 and "railfmu run" in _one_error_line(r.stderr) and "python" not in r.stderr


# --------------------------------------------------------------- real processes ----

def test_run_streams_every_output_with_units_and_a_summary_naming_units_and_set_values(tmp_path, vehicle_fmu):
    out = tmp_path / "run"
    r = _cli("run", "--duration", "6", "--output-interval", "0.01", "--set", "mu=0.2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""                     # no progress bar into a pipe (the run is longer than 5 s)
    with open(out / "outputs.csv") as f:
        header = next(csv.reader(f))
    assert header == ["time"] + all_outputs(vehicle_fmu) and "qdd[1]" in header
    units = dict(csv.reader(open(out / "outputs_units.csv")))
    assert units["time"] == "s" and units["q[1]"] == "m" and units["qdd[1]"] == "m/s2" and set(units) >= set(header)
    data = read_csv(out / "outputs.csv")
    assert len(data) == 601 and data["time"][-1] == pytest.approx(6.0)
    s = json.loads((out / "summary.json").read_text())
    assert s["set"] == {"mu": 0.2} and s["speed_kmh"] == 250.0
    assert s["max_abs_q1_m"] == pytest.approx(float(np.max(np.abs(data["q[1]"]))), rel=1e-9)
    assert "max_abs_q1" not in s and s["window_s"] == 6.0
    r = _cli("run", "--duration", "0.5", "--progress", "--out", str(tmp_path / "p"))
    assert r.returncode == 0 and "0.5/0.5 s" in r.stderr       # --progress draws one even into a pipe


def test_streamed_summary_equals_the_in_memory_one_and_its_history_is_bounded(tmp_path, vehicle_fmu):
    """run keeps one block, the last window and a thinned history in memory, whatever the
    duration: its summary equals summarize() of the whole run held in memory."""
    res = simulate(250.0, 12.0, 0.01, start_values={"mu": 0.2}, fmu=vehicle_fmu, progress=False)
    r = run_to_csv(tmp_path / "o.csv", 250.0, 12.0, 0.01, {"mu": 0.2}, window=5.0, fmu=vehicle_fmu,
                   keep_points=100, block_rows=64)
    s = summarize(res, 5.0)
    assert r.summary == dict(max_abs_q1_m=s["max_abs_q1"], max_abs_q1_window_m=s["max_abs_q1_window"],
                             rms_q1_window_m=s["rms_q1_window"], flange_contact=s["flange_contact"],
                             flange_contact_window=s["flange_contact_window"], frequency_hz=s["frequency_hz"],
                             window_s=s["window_s"])
    assert r.samples == len(res) == 1201 and len(read_csv(r.csv)) == 1201
    assert 90 <= len(r.history) <= 100 and r.history["time"][0] == 0.0
    k = np.searchsorted(res["time"], r.history["time"])
    for name in HISTORY:
        assert np.array_equal(r.history[name], res[name][k])


def test_streamed_safety_figures_equal_those_of_the_whole_run(tmp_path, vehicle_fmu):
    """run's Y/Q, wheel unloading and flange force come from the rows where they are extreme in
    each block: the same figures, and the same warnings, as wheel_safety of the whole run in
    memory (250 km/h hunts with flange impacts, so every quantity has a real extreme)."""
    res = simulate(250.0, 40.0, 0.01, fmu=vehicle_fmu, progress=False)
    r = run_to_csv(tmp_path / "o.csv", 250.0, 40.0, 0.01, {}, fmu=vehicle_fmu, block_rows=64)
    assert len(r.safety_record) < len(res) / 4
    whole, streamed = wheel_safety([res]), wheel_safety([r.safety_record])
    assert whole["max_flange_force_N"] > 0 and whole["warnings"]
    assert streamed == whole


@pytest.mark.parametrize("sig,status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)], ids=["SIGINT", "SIGTERM"])
def test_an_interrupted_run_keeps_its_rows_and_says_so(tmp_path, vehicle_fmu, sig, status):
    out = tmp_path / "run"
    p = subprocess.Popen([sys.executable, "-m", "railfmu", "run", "--duration", "3000", "--out", str(out)],
                         env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=_sigint_as_a_terminal_gives_it)
    csv_path = out / "outputs.csv"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not csv_path.exists() or csv_path.stat().st_size < 100000):
        time.sleep(0.2)
    p.send_signal(sig)
    t0 = time.monotonic()
    _, err = p.communicate(timeout=60)
    assert p.returncode == status and time.monotonic() - t0 < 30
    assert "kept" in _one_error_line(err)
    data = read_csv(csv_path)                  # every written line complete
    assert len(data) > 100 and np.all(np.diff(data["time"]) > 0)


def test_an_unreachable_scheduler_fails_fast_with_an_error_line(tmp_path):
    out = tmp_path / "sw"
    t0 = time.monotonic()
    r = _cli("sweep", "--speeds", "200:200:10", "--duration", "20", "--scheduler", "tcp://127.0.0.1:9",
             "--out", str(out))
    assert r.returncode == 2 and time.monotonic() - t0 < 60
    assert "127.0.0.1:9" in _one_error_line(r.stderr)
    assert not out.exists()                    # refused before any file was written


def test_a_warning_is_one_line_without_a_source_line(tmp_path, profiles):
    """The profile ends before the train's start: the warning says so, on one line."""
    r = _cli("track", "--duration", "1", "--settle", "0.5", "--profile", str(profiles["good"]),
             "--out", str(tmp_path / "t"))
    assert r.returncode == 0, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert lines and all(ln.startswith("warning: ") for ln in lines), r.stderr
    assert ".py:" not in r.stderr and "warnings.warn" not in r.stderr
    s = json.loads((tmp_path / "t" / "summary.json").read_text())
    assert s["set"] == {} and s["track"] == str(profiles["good"])


def _children(pid: int) -> set[int]:
    out: set[int] = set()
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            out |= {int(x) for x in (task / "children").read_text().split()}
        except OSError:
            pass
    return out


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_text()
    except OSError:
        return ""


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="reads the process tree from /proc")
def test_sigint_to_the_main_process_ends_the_continuations_and_their_workers(tmp_path):
    """A batch system signals the main process only: the continuation workers (two spawned
    processes, each running a branch of many seconds) are ended with it, at once."""
    p = subprocess.Popen([sys.executable, "-m", "railfmu", "stability", "--nonlinear", "--dwell", "120",
                          "--up-dwell", "120", "--out", str(tmp_path / "st")],
                         env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=_sigint_as_a_terminal_gives_it)
    deadline = time.monotonic() + 120
    workers: set[int] = set()
    while time.monotonic() < deadline and len(workers) < 2 and p.poll() is None:
        time.sleep(0.2)
        workers = {c for c in _children(p.pid) if "spawn_main" in _cmdline(c)}
    assert len(workers) >= 2, "the continuation workers did not start"
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    t0 = time.monotonic()
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130 and time.monotonic() - t0 < 20
    assert "interrupted" in _one_error_line(err)
    time.sleep(0.5)
    assert not [w for w in workers if Path(f"/proc/{w}").exists()]
    lin = json.loads((tmp_path / "st" / "linear.json").read_text())    # what was computed is kept
    assert 150 < lin["critical_speed_kmh"] < 300 and lin["set"] == {}


def test_a_resonance_curve_keeps_the_speeds_done_when_interrupted(tmp_path):
    """bridge --speeds writes each speed's line as it is done: an interruption after the first
    speed keeps it (the same line as the finished curve's)."""
    def stop(row) -> None:
        raise KeyboardInterrupt
    csv_path = tmp_path / "resonance.csv"
    with pytest.raises(KeyboardInterrupt):
        resonance_curve(1, [200.0, 250.0], bridge={"L": 25.0}, on_speed=stop, csv=csv_path)
    kept = read_csv(csv_path)
    assert len(kept) == 1 and kept["speed_kmh"][0] == 200.0
    full = resonance_curve(1, [200.0], bridge={"L": 25.0})
    assert kept.dtype.names == full.dtype.names
    for name in full.dtype.names:
        assert kept[name][0] == pytest.approx(full[name][0], rel=1e-9)


# ------------------------------------------------------- a run that fails partway keeps its steps ----

#: a force iteration cut to 5 iterations converges in free running but not at the first flange
#: impact on the high-disturbance track at 300 km/h, some 0.8 s into the run
FAILS_AT_THE_FIRST_IMPACT = ("--speed", "300", "--track", "high", "--set", "maxIterations=5", "--no-progress")


@pytest.mark.parametrize("command,files", [("track", ("vehicle01.csv", "rail_vehicle01.csv")),
                                           ("bridge", ("bridge.csv", "vehicle01.csv", "rail_vehicle01.csv"))])
def test_a_coupled_run_that_fails_partway_keeps_the_steps_computed_before(tmp_path, command, files):
    out = tmp_path / command
    extra = ("--duration", "2", "--settle", "0.5") if command == "track" else ("--vehicles", "1")
    r = _cli(command, *FAILS_AT_THE_FIRST_IMPACT, *extra, "--out", str(out))
    assert r.returncode == 2 and "force iteration did not converge" in r.stderr and _one_error_line(r.stderr)
    assert "kept the" in r.stderr and "computed before the failure" in r.stderr
    kept = {name: read_csv(out / name) for name in files}
    t = kept["vehicle01.csv"]["time"]
    assert 0.1 < t[-1] < 1.5 and np.all(np.diff(t) > 0)          # failed partway, not at the start or end
    assert all(len(a) == len(t) and a["time"][-1] == t[-1] for a in kept.values())
    assert not (out / "summary.json").exists()                     # no summary of an unfinished run


def test_the_kept_steps_of_a_failed_run_are_those_of_the_same_run_stopped_before_it():
    """The partial result a SimulationError carries is the run itself, not an approximation: the
    same system run to just before the failure gives the same records, bit for bit."""
    kw = dict(track=TrackSpec(spectrum="high", seed=1), vehicle_start_values={"maxIterations": 5})
    with pytest.raises(SimulationError) as info:
        cosimulate(1, 300.0, 2.0, **kw)
    part = info.value.partial
    t_end = float(part.time[-1])
    assert 0.1 < t_end < 1.5
    whole = cosimulate(1, 300.0, t_end - 0.1, **kw)
    n = len(whole.time)
    for a, b in ((part.vehicles[0], whole.vehicles[0]), (part.tracks[0], whole.tracks[0])):
        assert a.dtype == b.dtype
        for name in a.dtype.names:
            np.testing.assert_array_equal(a[name][:n], b[name])


def test_a_y_q_the_step_cannot_resolve_is_said_so_not_printed_as_nan(tmp_path):
    """At H = 0.1 s, 2 m of track at 250 km/h hold 0.3 samples: Y/Q and its 2 m mean are not
    reported (a warning says why); the lines say 'not resolved at this H', summary.json holds null
    (strict JSON) for both, in the crossing's figures and in its safety block alike."""
    out = tmp_path / "b"
    r = _cli("bridge", "--vehicles", "1", "--H", "0.1", "--no-progress", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "nan" not in r.stdout.lower()
    assert r.stdout.count("not resolved at this H") == 2, r.stdout
    assert "Y/Q not reported" in r.stderr

    def refuse(name):
        raise ValueError(f"{name} in summary.json")
    sm = json.loads((out / "summary.json").read_text(), parse_constant=refuse)
    assert sm["max_YQ"] is None and sm["max_YQ_2m_mean"] is None and sm["safety"]["max_YQ"] is None
    assert sm["max_deflection_m"] > 0                  # what the step does resolve is still there


# -------------------------------------------------------------------------- the master's loop ----

def test_the_loop_is_chosen_on_bridge_and_track_and_gives_the_same_files(tmp_path, profiles):
    """--loop python and --loop compiled run the same FMI calls: the same bridge.csv, bit for bit,
    and summary.json says which loop ran; a loop that cannot run the system is one error line."""
    files = {}
    for loop in ("python", "compiled"):
        out = tmp_path / loop
        r = _cli("bridge", "--vehicles", "1", "--duration", "0.5", "--loop", loop, "--no-progress", "--out", str(out))
        assert r.returncode == 0, r.stderr
        assert f"{loop} loop" in r.stdout
        assert json.loads((out / "summary.json").read_text())["loop"] == loop
        files[loop] = (out / "bridge.csv").read_bytes()
    assert files["python"] == files["compiled"]
    r = _cli("track", "--duration", "1", "--settle", "0.5", "--loop", "python", "--no-progress",
             "--out", str(tmp_path / "t"))
    assert r.returncode == 0 and json.loads((tmp_path / "t" / "summary.json").read_text())["loop"] == "python"
    # a measured profile is a Python component: the compiled loop cannot step it
    r = _cli("track", "--duration", "1", "--settle", "0.5", "--profile", str(profiles["good"]), "--loop", "compiled",
             "--no-progress", "--out", str(tmp_path / "p"))
    assert r.returncode == 2 and "loop" in _one_error_line(r.stderr)
    assert not (tmp_path / "p").exists()


def test_cosimulate_takes_the_loop_and_says_which_ran():
    r = {loop: cosimulate(1, 250.0, 0.2, bridge=True, loop=loop) for loop in ("python", "compiled", "auto")}
    assert [r[k].info["loop"] for k in ("python", "compiled", "auto")] == ["python", "compiled", "compiled"]
    np.testing.assert_array_equal(r["python"].bridge["midspan.az"], r["compiled"].bridge["midspan.az"])
    with pytest.raises(ValueError, match="loop"):
        cosimulate(1, 250.0, 0.2, bridge=True, loop="fast")


# ------------------------------------------- the adaptive step (--set tolerance, h) in every command ----

#: the adaptive step at 2 ms (README, "The adaptive step on a work-precision diagram")
ADAPTIVE = ("--set", "tolerance=1e-9", "--set", "h=2e-3")


def _rows(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_sweep_passes_the_adaptive_step_to_the_fmu(tmp_path):
    """The two values are swept parameters (columns of their own) and reach the FMU: the row
    differs from the paper's fixed step, where it would be bit-identical were they dropped."""
    rows = {}
    for name, extra in (("adaptive", ADAPTIVE), ("fixed", ())):
        r = _cli("sweep", "--speeds", "250:250:10", "--duration", "20", "--workers", "1", "--no-progress", *extra,
                 "--out", str(tmp_path / name))
        assert r.returncode == 0, r.stderr
        rows[name] = _rows(tmp_path / name / "sweep.csv")[0]
    assert float(rows["adaptive"]["tolerance"]) == 1e-9 and float(rows["adaptive"]["h"]) == 2e-3
    assert rows["adaptive"]["max_abs_q1_mm"] != rows["fixed"]["max_abs_q1_mm"]
    assert rows["adaptive"]["motion"] == rows["fixed"]["motion"]


def test_stability_continuations_pass_the_adaptive_step_to_the_fmu(tmp_path):
    """stability --nonlinear with the adaptive step: the continuations run with it (their rows
    differ from the fixed step's), the flange column prints spelled out, and linear.json records
    the values; the linear analysis, which has no time step, is the same."""
    out = {}
    for name, extra in (("adaptive", ADAPTIVE), ("fixed", ())):
        out[name] = tmp_path / name
        r = _cli("stability", "--nonlinear", "--top", "250", "--bottom", "240", "--up-from", "240", "--step", "10",
                 "--fine-step", "0", "--dwell", "10", "--up-dwell", "10", *extra, "--out", str(out[name]))
        assert r.returncode == 0, r.stderr
        table = [ln.split(None, 4) for ln in r.stdout.splitlines() if re.match(r"\s+\d+(\.\d+)?\s+(yes|no)\s", ln)]
        assert table and all(re.fullmatch(r"-|[1-4](, [1-4])*", t[4].strip()) for t in table), r.stdout
    lin = {k: json.loads((p / "linear.json").read_text()) for k, p in out.items()}
    assert lin["adaptive"]["set"] == {"tolerance": 1e-9, "h": 2e-3}
    assert lin["adaptive"]["critical_speed_kmh"] == lin["fixed"]["critical_speed_kmh"]
    down = {k: _rows(p / "continuation_down.csv") for k, p in out.items()}
    assert [r["speed_kmh"] for r in down["adaptive"]] == [r["speed_kmh"] for r in down["fixed"]]
    assert [r["max_abs_q1_mm"] for r in down["adaptive"]] != [r["max_abs_q1_mm"] for r in down["fixed"]]


def test_report_passes_the_adaptive_step_to_its_sweep_and_names_it(tmp_path):
    out = tmp_path / "rep"
    r = _cli("report", "--duration", "20", "--speeds", "250:250:10", "--dwell", "10", "--up-dwell", "10",
             "--bottom", "240", "--workers", "1", "--no-progress", *ADAPTIVE, "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "`tolerance = 1e-09`, `h = 0.002`" in (out / "report.md").read_text()
    row = _rows(out / "sweep" / "sweep.csv")[0]
    assert float(row["tolerance"]) == 1e-9 and float(row["h"]) == 2e-3
    # the same case through the library, with and without the adaptive step
    kw = dict(duration=20.0, workers=1, progress=False)
    adaptive = sweep([250.0], tmp_path / "a", sets={"tolerance": 1e-9, "h": 2e-3}, **kw)[0]
    fixed = sweep([250.0], tmp_path / "f", **kw)[0]
    assert float(row["max_abs_q1_mm"]) == adaptive["max_abs_q1_mm"] != fixed["max_abs_q1_mm"]


def test_a_dwell_shorter_than_the_continuation_window_names_the_option(tmp_path, capsys):
    for argv in (["stability", "--nonlinear", "--dwell", "5"], ["report", "--up-dwell", "5", "--out", str(tmp_path / "r")]):
        line = _refused(capsys, argv)
        assert ("--dwell" in line or "--up-dwell" in line) and "window" not in line
    assert not (tmp_path / "r").exists()


def test_refine_without_a_speed_range_is_refused_before_anything_runs(capsys, tmp_path):
    """--refine acts on a resonance curve only; with a single --speed it would do nothing."""
    out = tmp_path / "b"
    line = _refused(capsys, ["bridge", "--speed", "250", "--refine", "0.5", "--out", str(out)])
    assert "--refine" in line and not out.exists()

"""railfmu drives the FMI 3.0 vehicle as it drives the FMI 2.0 one: simulate(fmi_version=3), the
instance layer (FMI3Instance: arrays behind scalar names, discards, states) and `run --fmi 3`
give the same numbers to the bit, and the same errors."""
from __future__ import annotations

import csv
import json
import subprocess
import sys

import numpy as np
import pytest

import railfmu
from railfmu.core.errors import ParameterError, SimulationError
from railfmu.core.fmu import REPO, fmi_version_key, fmu_path, scalar_variables, variable_map
from railfmu.core.instance import DISCARDED, FMI2Instance, FMI3Instance, INSTANCE_CLASSES, open_instance
from railfmu.analyses.continuation import Kick, branch_job, branch_settings, continuation
from railfmu.analyses.linear import linear_critical_speed, linear_system, parameter_vector


@pytest.fixture(scope="module")
def vehicle3():
    p = fmu_path("RailVehicle", fmi_version=3) if (REPO / "build" / "fmi3" / "RailVehicle.fmu").exists() else None
    if p is None:
        pytest.skip("build/fmi3/RailVehicle.fmu is not built (make fmus)")
    return p


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.dtype.names == b.dtype.names and all(a[n].tobytes() == b[n].tobytes() for n in a.dtype.names)


def test_simulate_with_fmi_version_3_equals_fmi_version_2_bit_for_bit(vehicle3):
    """Flange impacts within the run (the wheelset starts 18 mm off centre), rail motion as an
    input signal, every default output and qdd: the same samples from both FMUs."""
    t = np.linspace(0.0, 2.0, 201)
    sig = np.zeros(len(t), dtype=[("time", float), ("wheelset[1].rail.y", float), ("wheelset[3].rail.vy", float)])
    sig["time"], sig["wheelset[1].rail.y"], sig["wheelset[3].rail.vy"] = t, 1e-3 * np.sin(10 * t), 1e-2 * np.cos(7 * t)
    outs = [n for n in variable_map(fmu_path()) if variable_map(fmu_path())[n].causality == "output"]
    kw = dict(speed_kmh=260.0, duration=2.0, output_interval=1e-3, start_values={"q_start[1]": 0.018},
              outputs=outs, input=sig, progress=False)
    a = railfmu.simulate(**kw, fmi_version=2)
    b = railfmu.simulate(**kw, fmi_version=3)
    assert len(a) == 2001 and same_bits(a, b)
    assert np.abs(a["wheelset[1].P_h1"]).max() > 0         # the flange was struck: a nonlinear run
    # the default outputs are the same names for both versions
    c = railfmu.simulate(speed_kmh=250.0, duration=0.5, output_interval=1e-2, fmi_version="3.0")
    assert c.dtype.names == railfmu.simulate(speed_kmh=250.0, duration=0.5, output_interval=1e-2).dtype.names


def test_the_scalar_view_of_the_fmi3_fmu_is_the_fmi2_interface(vehicle3):
    two = {v.name: v for v in scalar_variables(fmu_path())}
    three = {v.name: v for v in scalar_variables(vehicle3)}
    assert set(two) == set(three)
    for n, v in two.items():
        w = three[n]
        assert (w.valueReference, w.type, w.causality, w.variability) == (v.valueReference, v.type, v.causality,
                                                                           v.variability), n
        assert (w.start is None) == (v.start is None) and (v.start is None or float(w.start) == float(v.start)), n


def test_fmi3_instance_discards_as_the_fmi2_one_and_a_restored_state_runs_on(vehicle3):
    """h = 0.01 s at 260 km/h does not converge: SimulationError with status 'discarded' and the
    last successful time (0: the state is kept at the start); after set_state shorter steps run,
    to the same bits as FMI 2."""
    results = {}
    for version in (2, 3):
        inst = open_instance(None, {"v": 260 / 3.6, "h": 0.01}, fmi_version=version)
        assert isinstance(inst, INSTANCE_CLASSES[fmi_version_key(version)])
        with inst:
            saved = inst.get_state()
            with pytest.raises(SimulationError) as e:
                inst.step(0.0, 0.01)
            assert e.value.status == DISCARDED and inst.status == DISCARDED
            assert inst.last_successful_time == 0.0
            assert "did not converge" in str(e.value)
            inst.set_state(saved)
            for k in range(10):                             # shorter communication steps, shorter internal ones
                inst.step(k * 1e-3, 1e-3)
            data = inst.serialize_state(inst.get_state())
            results[version] = (inst.get_real(["q[1]", "q[23]", "qdd[5]", "wheelset[2].y"]), data)
    a, b = results[2][0], results[3][0]
    assert a.tobytes() == b.tobytes() and np.any(a != 0)
    assert results[2][1] != b"" and len(results[2][1]) == len(results[3][1])


def test_fmi3_instance_sets_array_elements_and_refuses_what_fmi2_refuses(vehicle3):
    with FMI3Instance(vehicle3, {"q_start[3]": 0.004, "qd_start[23]": 0.01}) as inst:
        assert inst.get_real(["q[3]", "qd[23]", "q[1]"]).tolist() == [0.004, 0.01, 0.0]
        inst.step(0.0, 1e-3)
        with pytest.raises(SimulationError) as e:          # fixed after initialization, in both versions
            inst.set_real(["q_start[1]"], [0.01])
        assert "fixed parameter" in str(e.value)
    with pytest.raises(ParameterError) as e:
        FMI3Instance(vehicle3, {"q_start[24]": 0.0})
    assert "q_start[24]" in str(e.value)
    with pytest.raises(ParameterError):
        open_instance(None, fmi_version=4)
    with pytest.raises(ParameterError, match="FMI 2.0 FMU, not FMI 3.0"):    # the wrong class for the FMU
        FMI3Instance(fmu_path())
    with pytest.raises(ParameterError, match="FMI 3.0 FMU, not FMI 2.0"):
        FMI2Instance(vehicle3)
    assert FMI2Instance.fmi_version == "2.0" and FMI3Instance.fmi_version == "3.0"


def test_cli_run_with_fmi_3_writes_the_same_csv_and_states_the_version(vehicle3, tmp_path):
    outs = {}
    for v in ("2", "3"):
        r = subprocess.run([sys.executable, "-m", "railfmu", "run", "--speed", "240", "--duration", "1",
                            "--out", str(tmp_path / v), "--fmi", v], capture_output=True, text=True, cwd=REPO)
        assert r.returncode == 0, r.stderr
        assert f"(FMI {v}.0 FMU)" in r.stdout
        assert json.loads((tmp_path / v / "summary.json").read_text())["fmi_version"] == f"{v}.0"
        outs[v] = (tmp_path / v / "outputs.csv").read_bytes()
    assert outs["2"] == outs["3"] and len(outs["2"]) > 1000
    r = subprocess.run([sys.executable, "-m", "railfmu", "run", "--fmi", "4", "--out", str(tmp_path / "x")],
                       capture_output=True, text=True, cwd=REPO)
    assert r.returncode == 2 and "error:" in r.stderr and "Traceback" not in r.stderr


def test_the_fmi_version_defaults_to_that_of_the_fmu_given(vehicle3):
    a = railfmu.simulate(speed_kmh=250.0, duration=0.2, output_interval=1e-3, fmu=vehicle3, progress=False)
    b = railfmu.simulate(speed_kmh=250.0, duration=0.2, output_interval=1e-3, fmi_version=3, progress=False)
    assert same_bits(a, b)
    assert isinstance(open_instance(vehicle3), FMI3Instance) and isinstance(open_instance(), FMI2Instance)
    with pytest.raises(ParameterError, match="FMI 3.0 FMU, not FMI 2.0"):     # a version that contradicts the FMU
        open_instance(vehicle3, fmi_version=2)


def test_continuation_with_fmi_version_3_equals_fmi_version_2_bit_for_bit(vehicle3):
    """A short continuation in speed (started 18 mm off centre: flange impacts; a kick at every
    speed) and one continued from a saved state: the same rows and records."""
    kw = dict(dwell=1.0, window=0.5, kick=Kick(amplitude_m=2e-3), series=True, states=True,
              start_values={"q_start[1]": 0.018})
    a = continuation([300.0, 280.0], **kw, fmi_version=2)
    b = continuation([300.0, 280.0], **kw, fmi_version=3)
    assert same_bits(a.rows, b.rows) and same_bits(a.series, b.series) and len(a.series) == 200
    assert np.abs(a.series["wheelset[1].P_h1"]).max() > 0      # the flange was struck: a nonlinear run
    assert [t for t, _ in a.states] == [t for t, _ in b.states]
    # each version continues from its own saved state to the same bits
    kw = dict(dwell=0.5, window=0.5, start_values={"q_start[1]": 0.018})
    c = continuation([270.0], **kw, start_state=a.states[-1], fmi_version=2)
    d = continuation([270.0], **kw, start_state=b.states[-1], fmu=vehicle3)
    assert same_bits(c.rows, d.rows) and c.rows["t_end_s"][0] == pytest.approx(2.5)
    # a branch as the report and `stability --nonlinear` run it (in a worker: plain settings)
    s2 = branch_settings(dwell=0.5, up_dwell=0.5, window=0.5, output_interval=0.01, start_values={}, fmu=fmu_path(),
                         fine_step_kmh=None, kick=Kick())
    s3 = branch_settings(dwell=0.5, up_dwell=0.5, window=0.5, output_interval=0.01, start_values={}, fmu=vehicle3,
                         fine_step_kmh=None, kick=Kick())
    assert (s2["fmi_version"], s3["fmi_version"]) == ("2.0", "3.0")
    assert same_bits(branch_job("up", [250.0, 260.0], s2), branch_job("up", [250.0, 260.0], s3))


def test_linear_analysis_with_fmi_version_3_calls_the_fmi3_binary_and_gets_the_same_bits(vehicle3):
    assert np.array_equal(parameter_vector(fmi_version=3), parameter_vector())
    a, b = linear_system(240.0, {"k_1h": 2.5e6}), linear_system(240.0, {"k_1h": 2.5e6}, fmi_version=3)
    for n in ("Bdiag", "K", "C", "Kw", "Cw"):
        assert getattr(a, n).tobytes() == getattr(b, n).tobytes(), n
    assert a.v == b.v and np.abs(a.Kw).max() > 0
    la, lb = linear_critical_speed(step_kmh=20.0), linear_critical_speed(fmu=vehicle3, step_kmh=20.0)
    assert la == lb and 200 < la.speed_kmh < 250
    with pytest.raises(ParameterError, match="FMI 3.0 FMU, not FMI 2.0"):
        linear_system(240.0, fmu=vehicle3, fmi_version=2)
    with pytest.raises(ParameterError, match="M_w"):
        linear_system(240.0, {"M_w": 0.0}, fmi_version=3)


def test_cli_stability_with_fmi_3_prints_what_fmi_2_prints(vehicle3, tmp_path):
    out = {}
    for v in ("2", "3"):
        r = subprocess.run([sys.executable, "-m", "railfmu", "stability", "--fmi", v], capture_output=True,
                           text=True, cwd=REPO)
        assert r.returncode == 0, r.stderr
        out[v] = r.stdout
    assert out["2"] == out["3"] and "linear critical speed" in out["2"]


def test_cli_report_with_fmi_3_gives_the_fmi_2_numbers_and_states_its_version(vehicle3, tmp_path):
    """A short report (two sweep speeds, 12 s per speed, one speed step down) with each version,
    run side by side: the linear curve, the three continuations and the sweep's rows are the same
    (the sweep's elapsed time aside), and each report names the FMI version it ran."""
    args = ["report", "--speeds", "290:300:10", "--duration", "12", "--dwell", "12", "--up-dwell", "12",
            "--bottom", "290", "--workers", "1"]
    runs = {v: subprocess.Popen([sys.executable, "-m", "railfmu", *args, "--fmi", v, "--out", str(tmp_path / v)],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=REPO)
            for v in ("2", "3")}
    for v, p in runs.items():
        out, err = p.communicate(timeout=900)
        assert p.returncode == 0, err[-2000:]
        text = (tmp_path / v / "report.md").read_text()
        assert f", FMI {v}.0) on " in text
    for name in ("linear.csv", "continuation_down.csv", "continuation_up.csv", "continuation_down_2x_dwell.csv"):
        a = (tmp_path / "2" / name).read_bytes()
        assert a == (tmp_path / "3" / name).read_bytes() and a.count(b"\n") > 2, name
    rows = {v: list(csv.DictReader(open(tmp_path / v / "sweep" / "sweep.csv"))) for v in ("2", "3")}
    assert len(rows["2"]) == 2
    for a, b in zip(rows["2"], rows["3"]):
        assert {k: x for k, x in a.items() if k != "elapsed_s"} == {k: x for k, x in b.items() if k != "elapsed_s"}

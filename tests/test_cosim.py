"""The co-simulation of vehicles with the Bridge and Track FMUs (railfmu.cosim), its
CLI, against independent references: the rigid-track vehicle, the static influence line of a
simply supported beam, the convergence order in H, and the refusal of systems that cannot give a
right result. The SSP export and the importers that run it: tests/test_ssp.py."""
from __future__ import annotations

import json
import warnings

import numpy as np
import pytest

from railfmu import cosim
from railfmu.cosim import (Connection, CouplingError, CouplingWarning, Master, ProfileComponent, TrackSpec,
                           build_system, cosimulate)
from railfmu import simulate

Q = [f"q[{i}]" for i in range(1, 24)]
L, EI = 25.0, 3.1e10


def influence_midspan(a):
    """Static midspan deflection of a simply supported beam per unit force at a (m), zero off the span:
    a (3 L^2 - 4 a^2) / (48 EI) for a <= L/2, symmetric."""
    a = np.asarray(a, float)
    b = np.where(a > L / 2, L - a, a)
    return np.where((a >= 0) & (a <= L), b * (3 * L ** 2 - 4 * b ** 2) / (48 * EI), 0.0)


def test_vehicle_on_a_very_stiff_bridge_runs_as_on_rigid_track():
    """EI x 1e10: the rail hardly moves (0.3 pm), so the coupled vehicle must follow the rigid-track
    vehicle's trajectory (here hunting at 250 km/h, where differences would grow). The difference
    is proportional to the deflection (1e-8 of the amplitude at EI x 1e8, 1e-10 at EI x 1e10)."""
    r = cosimulate(1, 250.0, 3.0, bridge={"EI_z": 3.1e20, "EI_y": 3.0e21}, lead_in=-5.0)
    ref = simulate(speed_kmh=250.0, duration=3.0, output_interval=1e-3, start_values={"x_0": r.info["x_0"][0]},
                   outputs=Q)
    a = np.column_stack([r.vehicles[0][q] for q in Q])
    b = np.column_stack([ref[q] for q in Q])
    assert a.shape == b.shape and np.array_equal(r.time, ref["time"])
    assert np.max(np.abs(r.bridge["midspan.z"])) < 1e-9              # the bridge did carry the train
    assert np.max(np.abs(a - b)) < 1e-8 * np.max(np.abs(b))


@pytest.mark.parametrize("method", ["gauss-seidel", "jacobi"])
def test_coupling_error_falls_with_H_at_first_order(method):
    """Against a run with H = 0.1 ms (the vehicle's own internal step, so only the coupling
    differs), the errors of the midspan deflection and of the leading wheelset's lateral
    displacement fall by about 2 for each halving of H: first order, as the vehicle's zero-order
    hold of its rail inputs predicts."""
    def run(H):
        return cosimulate(1, 200.0, 1.2, bridge=True, H=H, method=method, lead_in=0.0)
    ref = run(1e-4)
    errors = []
    for H in (8e-3, 4e-3, 2e-3, 1e-3):
        r = run(H)
        m = ref.time <= r.time[-1] + 1e-12
        e = []
        for arr, ref_arr, name in ((r.bridge, ref.bridge, "midspan.z"), (r.vehicles[0], ref.vehicles[0], "q[1]")):
            x = np.interp(ref.time[m], r.time, arr[name])
            e.append(np.max(np.abs(x - ref_arr[name][m])) / np.max(np.abs(ref_arr[name])))
        errors.append(e)
    errors = np.array(errors)
    order = np.log2(errors[:-1] / errors[1:])
    assert np.all(errors[1:] < errors[:-1]), errors
    # the order is asymptotic: judged on the two finest pairs (8 -> 4 ms is still pre-asymptotic)
    assert np.all((order[1:] > 0.75) & (order[1:] < 1.5)), order
    assert errors[-1, 0] < 0.01          # 1 ms: within 1 % of the peak deflection


def test_bridge_runs_carry_the_wheelsets_mass_on_the_rail_acceleration():
    """Every wheelset's rail.az is fed by the rail acceleration under it: the Bridge's load[k].az
    directly, or through its Track's base.az -> rail.az; a partly connected rail is refused."""
    for track in (None, TrackSpec("none")):
        _, conns, _ = build_system(2, 70.0, bridge=True, track=track)
        src = {c.dst: c.src for c in conns}
        for k, vn in enumerate(("vehicle01", "vehicle02")):
            for j in range(1, 5):
                load = f"bridge.load[{4 * k + j}].az"
                if track is None:
                    assert src[f"{vn}.wheelset[{j}].rail.az"] == load
                else:
                    tn = f"track{k + 1:02d}"
                    assert src[f"{vn}.wheelset[{j}].rail.az"] == f"{tn}.wheelset[{j}].rail.az"
                    assert src[f"{tn}.wheelset[{j}].base.az"] == load
    comps, conns, _ = build_system(1, 70.0, bridge=True)
    conns = [c for c in conns if c.dst != "vehicle01.wheelset[2].rail.az"]
    with pytest.raises(CouplingError, match=r"vehicle01.wheelset\[2\].rail.az is not connected"):
        Master(comps, conns)


def _crawl():
    return cosimulate(1, 2.0 * 3.6, None, bridge={"nModes": 10}, lead_in=1.0,
                      vehicle_start_values={"qd_start[23]": 0.0}, record_every=10)


def test_quasi_static_crossing_follows_the_influence_line():
    """At 2 m/s (alpha = 0.011) the midspan deflection equals the static influence line of the
    wheel forces the vehicles actually put on the bridge, within 2 % of its peak: checks the load
    positions (x_0 + a + c ...), the force sign (down positive) and magnitude, and the units."""
    r = _crawl()
    v, z = r.vehicles[0], r.bridge["midspan.z"]
    pred = sum(v[f"wheelset[{j}].railFz"] * influence_midspan(v[f"wheelset[{j}].x"]) for j in range(1, 5))
    assert 2e-3 < np.max(z) < 4e-3
    assert np.max(np.abs(z - pred)) < 0.02 * np.max(z)


def test_quasi_static_crossing_carries_the_static_axle_loads():
    """In (quasi-)static equilibrium every axle carries its static load 2 G_s, whatever the rail's
    deflection: the midspan deflection follows the influence line of the static loads."""
    r = _crawl()
    v, z = r.vehicles[0], r.bridge["midspan.z"]
    static = v["wheelset[1].railFz"][0]
    pred = sum(static * influence_midspan(v[f"wheelset[{j}].x"]) for j in range(1, 5))
    assert np.max(np.abs(z - pred)) < 0.02 * np.max(z)


def test_track_without_irregularity_is_the_rigid_track():
    r = cosimulate(1, 250.0, 2.0, track=TrackSpec("none"))
    ref = simulate(speed_kmh=250.0, duration=2.0, output_interval=1e-3, start_values={"x_0": r.info["x_0"][0]},
                   outputs=Q)
    assert np.array_equal(np.column_stack([r.vehicles[0][q] for q in Q]), np.column_stack([ref[q] for q in Q]))


def test_csv_profile_gives_the_track_fmus_run(tmp_path):
    """The Track FMU's realisation written to CSV (0.1 m spacing) and run through
    ProfileComponent gives the same vehicle run, to the spline's interpolation error."""
    from test_track import sample
    xs = np.arange(-60.0, 300.0, 0.1)
    prof = sample(cosim.fmu_path("Track"), xs)
    csv = tmp_path / "profile.csv"
    np.savetxt(csv, np.column_stack([xs, prof]), delimiter=",", header="s,alignment,level,crossLevel", comments="")
    a = cosimulate(1, 250.0, 2.0, track=TrackSpec("low"))
    b = cosimulate(1, 250.0, 2.0, track=ProfileComponent.from_csv(csv))
    for q in ("q[1]", "q[19]", "q[23]"):
        x, y = a.vehicles[0][q], b.vehicles[0][q]
        assert np.max(np.abs(x - y)) < 1e-4 * np.max(np.abs(x)), q
    assert np.max(np.abs(a.vehicles[0]["q[1]"])) > 1e-3       # the irregular track did move the vehicle


def test_csv_profile_errors_name_the_problem(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("s,level\n0,0\n1,0\n2,0\n3,0\n")
    with pytest.raises(ValueError, match="missing column.*alignment"):
        ProfileComponent.from_csv(bad)
    with pytest.raises(FileNotFoundError):
        ProfileComponent.from_csv(tmp_path / "none.csv")
    dec = tmp_path / "dec.csv"
    dec.write_text("s,alignment,level\n0,0,0\n2,0,0\n1,0,0\n3,0,0\n")
    with pytest.raises(ValueError, match="strictly increasing"):
        ProfileComponent.from_csv(dec)


# ------------------------------------------------------------------------- validation ----

def _system(n=2):
    return build_system(n, 250.0 / 3.6, bridge=True)


def _replace(connections, old_dst, new):
    out = [c for c in connections if c.dst != old_dst]
    return out + ([new] if new is not None else [])


@pytest.mark.parametrize("mutate, message", [
    (lambda c: _replace(c, "bridge.load[1].Fy", Connection("vehicle01.wheelset[1].railFy", "bridge.load[1].Fx")),
     r"bridge \(Bridge\) has no variable 'load\[1\].Fx' \(did you mean"),
    (lambda c: _replace(c, "bridge.load[1].Fy", Connection("vehicle01.wheelset[1].railFy", "bridge.load[65].Fy")),
     r"has no variable 'load\[65\].Fy'"),
    (lambda c: _replace(c, "bridge.load[1].x", Connection("vehicle01.wheelset[1].railFz", "bridge.load[1].x")),
     r"unit mismatch, N -> m"),
    (lambda c: c + [Connection("vehicle02.wheelset[1].x", "bridge.load[1].x")], r"bridge.load\[1\].x is connected twice"),
    (lambda c: _replace(c, "bridge.load[5].Fy", None), r"bridge.load\[5\].Fy is not connected while"),
    (lambda c: _replace(c, "vehicle02.wheelset[3].rail.vz", None), r"vehicle02.wheelset\[3\].rail.vz is not connected"),
    (lambda c: c + [Connection("bridge.load[9].x", "bridge.midspan.z")], r"bridge.load\[9\].x is input, not an output"),
    (lambda c: c + [Connection("vehicle03.wheelset[1].x", "bridge.load[9].x")], r"no instance 'vehicle03'"),
])
def test_bad_connections_are_refused_with_a_clear_error(mutate, message):
    comps, conns, _ = _system()
    with pytest.raises(CouplingError, match=message):
        Master(comps, mutate(conns))


def test_more_than_64_loads_are_refused():
    with pytest.raises(CouplingError, match="17 vehicles have 68 wheelsets, but the Bridge FMU takes at most 64"):
        cosimulate(17, 250.0, 1.0, bridge=True)
    cosim.build_system(17, 70.0, track="low")        # without a bridge there is no such limit


def test_vehicles_that_never_reach_the_bridge_are_reported():
    # the first wheelset of vehicle k (0-based) starts lead_in + 25 k m before the bridge
    with pytest.warns(CouplingWarning) as record:
        r = cosimulate(3, 250.0, 0.5, bridge=True, lead_in=10.0)
    texts = [str(w.message) for w in record]
    assert len(texts) == 2
    assert f"vehicle02 never reaches the bridge within the 0.5 s simulated: its first wheelset arrives at t = {35 / (250 / 3.6):.3f} s" in texts
    assert f"vehicle03 never reaches the bridge within the 0.5 s simulated: its first wheelset arrives at t = {60 / (250 / 3.6):.3f} s" in texts
    assert np.max(r.bridge["midspan.z"]) > 0
    with pytest.raises(CouplingError, match="no vehicle reaches the bridge"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", CouplingWarning)
            cosimulate(2, 250.0, 0.5, bridge=True, lead_in=100.0)
    with pytest.raises(CouplingError, match="no vehicle reaches the bridge"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", CouplingWarning)
            cosimulate(1, 0.0, 1.0, bridge=True)
    # a negative lead_in beyond the span and the train: it starts past the bridge, which carries nothing
    with pytest.warns(CouplingWarning, match="past the span from the start"):
        with pytest.raises(CouplingError, match="no vehicle reaches the bridge"):
            cosimulate(1, 250.0, 1.0, bridge=True, lead_in=-100.0)


def test_bad_arguments_name_the_value():
    with pytest.raises(ValueError, match="method = 'newton'"):
        cosimulate(1, 250.0, 1.0, bridge=True, method="newton")
    with pytest.raises(ValueError, match="H = -0.001"):
        cosimulate(1, 250.0, 1.0, bridge=True, H=-1e-3)
    with pytest.raises(ValueError, match="unknown variable 'EIz'"):
        cosimulate(1, 250.0, 1.0, bridge={"EIz": 1e10})
    with pytest.raises(ValueError, match="track spectrum = 'medium'"):
        cosimulate(1, 250.0, 1.0, track="medium")
    with pytest.raises(CouplingError, match="nothing to couple"):
        cosimulate(1, 250.0, 1.0)



def test_an_fmu_refusal_reaches_the_error_with_its_reason():
    """A parameter the Bridge FMU refuses at initialisation: the error names it and its value,
    from that FMU's own log (each instance has its own logger, also among several)."""
    from railfmu.core.errors import SimulationError
    with pytest.raises(SimulationError, match=r"in bridge(.|\n)*L = 0 must be > 0"):
        cosimulate(2, 250.0, 1.0, bridge={"L": 0.0})
# --------------------------------------------------------------------------------- CLI ----

def test_cli_bridge_and_track(tmp_path):
    from railfmu.cli import main
    assert main(["bridge", "--speed", "250", "--vehicles", "2", "--span", "25", "--out", str(tmp_path / "b")]) == 0
    s = json.loads((tmp_path / "b" / "summary.json").read_text())
    assert s["max_deflection_m"] > 0 and s["deck_limit_ms2"] == 3.5 and abs(s["nadal_limit"] - 1.20) < 0.005
    for f in ("bridge_response.png", "wheel_loads.png", "bridge.csv", "vehicle02.csv"):
        assert (tmp_path / "b" / f).stat().st_size > 0
    assert main(["bridge", "--vehicles", "2", "--speeds", "200:300:50", "--refine", "20", "--deck", "direct",
                 "--out", str(tmp_path / "r")]) == 0
    res = json.loads((tmp_path / "r" / "resonance.json").read_text())
    grid = [s for s, refined in zip(res["speeds_kmh"], res["refined"]) if not refined]
    assert grid == [200.0, 250.0, 300.0] and len(res["peak_acceleration_ms2"]) == len(res["speeds_kmh"]) > 3
    assert res["deck_limit_ms2"] == 5.0 and "unconfirmed" in res["deck_limit_source"]
    best = max(zip(res["peak_acceleration_ms2"], res["speeds_kmh"]))
    assert (res["largest"]["acceleration_ms2"], res["largest"]["speed_kmh"]) == best
    assert (tmp_path / "r" / "resonance.png").stat().st_size > 0
    assert main(["track", "--speed", "200", "--duration", "3", "--settle", "1", "--out", str(tmp_path / "t")]) == 0
    t = json.loads((tmp_path / "t" / "summary.json").read_text())
    assert t["vehicles"][0]["Wz_lateral"] > 0
    assert main(["bridge", "--vehicles", "17", "--out", str(tmp_path / "x")]) == 2     # clear error, no traceback
    assert main(["bridge", "--speeds", "300:200:10", "--out", str(tmp_path / "x")]) == 2
    assert main(["bridge", "--speeds", "200:300:50", "--refine", "0", "--out", str(tmp_path / "x")]) == 2

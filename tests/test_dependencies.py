"""The declared dependencies of every output (ModelStructure/Outputs in each model description)
are what the FMU does: an input set at a communication point moves, before the next fmi2DoStep,
exactly the outputs that declare it, and no other.

Each FMU is driven to a few operating points (chosen so that every branch of its physics is
active at one of them: flange contact on either side, Coulomb friction saturated), then each
input alone is perturbed and the outputs of the same instant are compared bit for bit. The
union over the operating points must equal the declaration. Outputs that follow their inputs are
refreshed lazily, so reading them must never change a run: that is checked too, as are the
refreshed values themselves against an independent transcription of the wheel-rail forces.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable, Iterator

import numpy as np
import pytest
from fmpy import read_model_description

import fmi2_ctypes as F
import reference_model as ref
from railfmu.core.errors import FMUNotBuiltError
from railfmu.core.fmu import fmu_path

FMUS = ["RailVehicle", "Bridge", "Track"]
H = 1e-3


def load(name: str) -> F.FMU:
    try:
        return F.FMU(fmu_path(name))
    except FMUNotBuiltError:
        pytest.skip(f"{name}.fmu is not built")


def declared(fmu: F.FMU) -> dict[str, set[str]]:
    """Output name -> the names of the inputs it declares (every output must declare a list)."""
    md = read_model_description(str(fmu.path))
    out = {}
    for u in md.outputs:
        assert u.dependencies is not None, f"{u.variable.name} declares no dependencies (= on every input)"
        out[u.variable.name] = {v.name for v in u.dependencies}
    return out


def bits(x) -> np.ndarray:
    return np.asarray(x, dtype=np.float64).view(np.uint64)


class Probe:
    """One started instance; inputs and Real outputs by name, values read raw."""

    def __init__(self, fmu: F.FMU, params: dict[str, float]):
        self.fmu = fmu
        self.s = fmu.instantiate()
        assert self.s.init(params) == F.OK, self.s.messages()
        self.inputs = [v for v in fmu.vars if v.causality == "input"]
        self.outputs = [v for v in fmu.vars if v.causality == "output" and v.type == "Real"]
        self.t = 0.0

    def set(self, values: dict[str, float]) -> None:
        assert self.s.set_real([self.fmu.by_name[n].vr for n in values], list(values.values())) == F.OK

    def read(self) -> np.ndarray:
        st, x = self.s.get_real([v.vr for v in self.outputs])
        assert st == F.OK, self.s.messages()[-3:]
        return np.array(x)

    def get(self, name: str) -> float:
        return self.s.get(name)

    def step(self, inputs: dict[str, float]) -> None:
        self.set(inputs)
        assert self.s.do_step(self.t, H) == F.OK, self.s.messages()[-3:]
        self.t += H


# ---- operating points: (probe, the input values at the instant) -----------------------------

def vehicle_points() -> Iterator[tuple[Probe, dict[str, float]]]:
    """Hunting at 260 km/h after 1.5 s; then rail positions that put every wheelset 1.5 d into
    flange contact on side 1, then on side 2 (the slip is then saturated: |v| > lambda), on rails
    that move and accelerate vertically. Rigid rail, then a compliant one without damping (its
    deflection follows the flange penetration at once) and with (the damper holds it)."""
    fmu = load("RailVehicle")
    d = fmu.by_name["d"].start
    rails = ({}, {"k_r": 5e7}, {"k_r": 5e7, "c_r": 2e5})
    for side, rail_params in ((s, r) for r in rails for s in (+1.0, -1.0)):
        p = Probe(fmu, {"v": 260 / 3.6} | rail_params)
        for _ in range(1500):
            p.step({})
        rail = {}
        for j in range(1, 5):
            rail |= {f"wheelset[{j}].rail.y": p.get(f"q[{2 * j - 1}]") - side * 1.5 * d,
                     f"wheelset[{j}].rail.z": 1e-3 * j, f"wheelset[{j}].rail.vy": 0.01 * j,
                     f"wheelset[{j}].rail.vz": -0.02 * j, f"wheelset[{j}].rail.az": 0.7 * j}
        yield p, rail


def bridge_points() -> Iterator[tuple[Probe, dict[str, float]]]:
    """Eight loads on the span after 0.2 s, the other 56 off it."""
    fmu = load("Bridge")
    p = Probe(fmu, {})
    v = fmu.by_name["v"].start
    loads = lambda t: {f"load[{k}].x": 2.0 + 2.5 * k + v * t for k in range(1, 9)} | \
        {f"load[{k}].Fz": 7e4 for k in range(1, 9)} | {f"load[{k}].Fy": 2e3 * (-1) ** k for k in range(1, 9)}
    for _ in range(200):
        p.step(loads(p.t))
    yield p, loads(p.t)


def track_points() -> Iterator[tuple[Probe, dict[str, float]]]:
    """A low-disturbance track after 0.1 s, with a moving base under every wheelset."""
    fmu = load("Track")
    p = Probe(fmu, {"spectrum": 1})
    v = fmu.by_name["v"].start
    inputs = lambda t: {f"wheelset[{j}].x": 100.0 - 2.5 * j + v * t for j in range(1, 5)} | \
        {f"wheelset[{j}].base.{c}": 1e-3 * j * math.cos(50 * t + k) for j in range(1, 5)
         for k, c in enumerate(("y", "z", "vy", "vz", "az"))}
    for _ in range(100):
        p.step(inputs(p.t))
    yield p, inputs(p.t)


POINTS: dict[str, Callable[[], Iterator[tuple[Probe, dict[str, float]]]]] = {
    "RailVehicle": vehicle_points, "Bridge": bridge_points, "Track": track_points}


def perturbation(value: float, unit: str | None) -> float:
    """A change that keeps every operating point on its branch (contact stays contact)."""
    return {"m": 1e-4, "m/s": 1e-3, "N": 1e2}.get(unit or "", 1e-3) * max(1.0, abs(value))


def units(fmu: F.FMU) -> dict[str, str | None]:
    md = read_model_description(str(fmu.path))
    return {v.name: v.unit or (v.declaredType.unit if v.declaredType is not None else None) for v in md.modelVariables}


def observed(p: Probe, point: dict[str, float]) -> dict[str, set[str]]:
    """Set the point's inputs, then each input alone off its value: which outputs move."""
    full = {v.name: point.get(v.name, v.start or 0.0) for v in p.inputs}
    p.set(full)
    base = bits(p.read())
    moved: dict[str, set[str]] = {v.name: set() for v in p.outputs}
    unit = units(p.fmu)
    for v in p.inputs:
        p.set({v.name: full[v.name] + perturbation(full[v.name], unit[v.name])})
        for k in np.nonzero(bits(p.read()) != base)[0]:
            moved[p.outputs[k].name].add(v.name)
        p.set({v.name: full[v.name]})
    assert np.array_equal(bits(p.read()), base), "restoring the inputs did not restore the outputs"
    return moved


@pytest.mark.parametrize("name", FMUS)
def test_declared_dependencies_are_what_an_input_moves_at_the_same_instant(name):
    fmu = load(name)
    want = declared(fmu)
    seen: dict[str, set[str]] = {o: set() for o in want}
    for p, point in POINTS[name]():
        for out, ins in observed(p, point).items():
            seen[out] |= ins
    wrong = {o: (sorted(want[o]), sorted(seen[o])) for o in want if want[o] != seen[o]}
    assert not wrong, f"declared vs observed: {wrong}"


def test_vehicle_dependencies_follow_the_physics():
    """A hand-written reading of the model (not of the XML): the loads follow the rail's vertical
    motion and acceleration (the wheelset's inertia), the flange forces its lateral position, the
    friction forces all five inputs (the loads and the slip)."""
    want = declared(load("RailVehicle"))
    for j in range(1, 5):
        r = lambda *cs: {f"wheelset[{j}].rail.{c}" for c in cs}
        for q in ("P_1", "P_2", "railFz"):
            assert want[f"wheelset[{j}].{q}"] == r("z", "vz", "az")
        for q in ("P_h1", "P_h2"):
            assert want[f"wheelset[{j}].{q}"] == r("y")
        for q in ("F_x1", "F_x2", "F_y1", "F_y2", "railFy"):
            assert want[f"wheelset[{j}].{q}"] == r("y", "z", "vy", "vz", "az")
    assert all(not want[f"{x}[{i}]"] for x in ("q", "qd", "qdd") for i in range(1, 24))


def test_bridge_has_no_direct_feedthrough_so_no_loop_with_a_vehicle():
    assert not any(declared(load("Bridge")).values())


@pytest.mark.parametrize("name", FMUS)
def test_reading_outputs_between_set_and_step_changes_no_run(name):
    """Two instances get the same inputs; one reads every output after each set (which refreshes
    those that follow the inputs), the other does not: the runs agree bit for bit."""
    (a, point), = list(POINTS[name]())[:1]
    (b, _), = list(POINTS[name]())[:1]
    rng = np.random.default_rng(7)
    for _ in range(50):
        inputs = {n: x + perturbation(x, None) * rng.standard_normal() for n, x in point.items()}
        a.step(inputs)
        b.set(inputs)
        b.read()
        b.step(inputs)
        assert np.array_equal(bits(a.s.all_reals()), bits(b.s.all_reals()))


@pytest.mark.parametrize("name", FMUS)
def test_setting_the_inputs_a_step_held_again_changes_no_output(name):
    p, point = next(POINTS[name]())
    p.step(point)
    before = bits(p.read())
    p.set(point)
    assert np.array_equal(bits(p.read()), before)


def test_refreshed_wheel_rail_outputs_equal_the_transcription_with_the_new_rail():
    """After the inputs change at a communication point, the vehicle's loads and forces are those
    of eqs. (6)-(9), (15)-(18) with the rail motion of docs/model.md ("Rail inputs"), the
    wheelset's inertia M_w az included, at the state the step ended in and the rail just set (not
    the rail the step held)."""
    p, rail = next(vehicle_points())
    q = np.array([p.get(f"q[{i}]") for i in range(1, 24)])
    qd = np.array([p.get(f"qd[{i}]") for i in range(1, 24)])
    p.set(rail)
    prm = dict(ref.PAPER)
    v = p.get("v")
    Ap = ref.A_p(prm)
    kp, cp, _, _ = ref.element_diagonals(prm)
    Gs, k0, b, e = ref.static_wheel_load(prm), ref.flange_stiffness(prm), prm["b"], prm["e"]
    for j in range(1, 5):
        y, z, vy, vz, az = (rail[f"wheelset[{j}].rail.{c}"] for c in ("y", "z", "vy", "vz", "az"))
        R = [kp[r] * (Ap[r] @ q - z) + cp[r] * (Ap[r] @ qd - vz) for r in (2 * j - 2, 2 * j - 1)]
        P1 = Gs + (b + e) / (2 * b) * R[0] + (b - e) / (2 * b) * R[1] - prm["M_w"] * az / 2
        P2 = Gs + (b - e) / (2 * b) * R[0] + (b + e) / (2 * b) * R[1] - prm["M_w"] * az / 2
        u, phi = q[2 * j - 2] - y, q[2 * j - 1]
        sx = v * prm["gamma"] * u / prm["r"] + b * qd[2 * j - 1]
        sy = qd[2 * j - 2] - vy - v * phi
        mv = prm["mu"] / max(math.hypot(sx, sy), prm["lam"])
        Ph1 = k0 * (u - prm["d"]) if u > prm["d"] else 0.0
        Ph2 = -k0 * (u + prm["d"]) if u < -prm["d"] else 0.0
        want = {"P_1": P1, "P_2": P2, "P_h1": Ph1, "P_h2": Ph2, "F_x1": mv * P1 * sx, "F_x2": mv * P2 * sx,
                "F_y1": mv * P1 * sy, "F_y2": mv * P2 * sy, "railFz": P1 + P2,
                "railFy": -(Ph2 - Ph1 - mv * (P1 + P2) * sy)}
        for q_name, x in want.items():
            got = p.get(f"wheelset[{j}].{q_name}")
            assert got == pytest.approx(x, rel=1e-10, abs=1e-6), (j, q_name)
    assert p.get("wheelset[1].P_h1") > 0.0 or p.get("wheelset[1].P_h2") > 0.0   # in contact, as meant


def test_track_refresh_adds_the_new_base_to_the_same_irregularity():
    p, point = next(track_points())
    p.step(point)
    old = {j: (p.get(f"wheelset[{j}].rail.y"), point[f"wheelset[{j}].base.y"]) for j in range(1, 5)}
    new_base = {f"wheelset[{j}].base.y": 0.01 * j for j in range(1, 5)}
    p.set(new_base)
    for j in range(1, 5):
        rail, base = old[j]
        assert p.get(f"wheelset[{j}].rail.y") == pytest.approx(rail - base + 0.01 * j, abs=1e-15)


@pytest.mark.parametrize("name", FMUS)
def test_a_state_saved_between_set_and_get_restores_current_outputs(name):
    """fmi2GetFMUstate after a set (outputs not yet refreshed), restored into a fresh instance:
    its outputs follow the restored inputs."""
    p, point = next(POINTS[name]())
    p.set({n: x + perturbation(x, None) for n, x in point.items()})
    st, state = p.s.get_state()
    assert st == F.OK
    want = bits(p.read())
    other = Probe(p.fmu, {})
    assert other.s.set_state(state) == F.OK
    assert np.array_equal(bits(other.read()), want)
    p.s.free_state(state)


# ---- after initialisation: ModelStructure/InitialUnknowns ------------------------------------

#: the knowns each partner FMU is initialised with (all 64 loads on the span, wheelsets on an
#: irregular track with a base below), so that every declared initial dependency is active
INITIAL_POINTS = {
    "Bridge": {f"load[{k}].x": 0.3 + 0.37 * k for k in range(1, 65)} | {f"load[{k}].Fz": 7e4 for k in range(1, 65)}
    | {f"load[{k}].Fy": 2e3 * (-1) ** k for k in range(1, 65)},
    "Track": {"spectrum": 1} | {f"wheelset[{j}].x": 100.3 - 2.5 * j for j in range(1, 5)}
    | {f"wheelset[{j}].base.{c}": 1e-3 * (j + k) for j in range(1, 5)
       for k, c in enumerate(("y", "z", "vy", "vz", "az"))},
}


def declared_initial(fmu: F.FMU) -> dict[str, set[str] | None]:
    md = read_model_description(str(fmu.path))
    return {u.variable.name: None if u.dependencies is None else {v.name for v in u.dependencies}
            for u in md.initialUnknowns}


def initialised(fmu: F.FMU, values: dict[str, float]) -> np.ndarray:
    s = fmu.instantiate()
    assert s.init(values) == F.OK, s.messages()
    st, x = s.get_real([v.vr for v in fmu.vars if v.causality == "output" and v.type == "Real"])
    s.free()
    assert st == F.OK
    return bits(x)


def changed(v: F.Var, x: float) -> float:
    """Another admissible value: integers by 2 (one more sine mode could sit on a node), or back
    by 1 at their maximum; reals relatively by 1e-3."""
    if v.type == "Integer":
        return x + 2 if v.max is None or x + 2 <= v.max else x - 1
    return x + 1e-3 * max(1.0, abs(x))


@pytest.mark.parametrize("name", ["Bridge", "Track"])
def test_declared_initial_dependencies_are_what_a_known_moves_after_initialisation(name):
    """Each parameter or input alone set to another value before fmi2ExitInitializationMode: the
    outputs right after it that change are exactly the declared InitialUnknowns dependencies."""
    fmu = load(name)
    want = declared_initial(fmu)
    assert all(d is not None for d in want.values())
    outs = [v.name for v in fmu.vars if v.causality == "output" and v.type == "Real"]
    point = INITIAL_POINTS[name]
    base = initialised(fmu, point)
    seen: dict[str, set[str]] = {o: set() for o in outs}
    knowns = [v for v in fmu.vars if v.causality in ("parameter", "input")]
    for v in knowns:
        x = point.get(v.name, v.start)
        moved = initialised(fmu, point | {v.name: changed(v, x)}) != base
        for k in np.nonzero(moved)[0]:
            seen[outs[k]].add(v.name)
    wrong = {o: (sorted(want[o]), sorted(seen[o])) for o in outs if want[o] != seen[o]}
    assert not wrong, f"declared vs observed: {wrong}"


def test_bridge_outputs_start_at_rest_so_nothing_loops_at_initialisation_either():
    initial = declared_initial(load("Bridge"))
    assert all(not initial[f"load[{k}].{c}"] for k in range(1, 65) for c in ("z", "vz", "y", "vy"))


# ---- the coupled system: the graph an importer builds from the declarations -------------------

def loops(n_vehicles: int, *, bridge: bool, track: str | None, honour: bool) -> list[int]:
    """Sizes of the algebraic loops (connections per strongly connected set of variables) of a system
    from railfmu.cosim.build_system, as an importer that reads the declared dependencies sees it
    (honour=False: as one that assumes every output depends on every input, the FMI default when
    none is declared). Edges: output -> connected input, and input -> output within an FMU."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    from railfmu.cosim import build_system
    components, connections, _ = build_system(n_vehicles, 250 / 3.6, bridge=bridge or None, track=track)
    deps = {c.name: declared(load(Path(c.path).stem)) for c in components}
    nodes: dict[str, int] = {}
    edges = []
    idx = lambda n: nodes.setdefault(n, len(nodes))
    for conn in connections:
        (si, sv), (di, dv) = conn.split()
        edges.append((idx(f"{si}.{sv}"), idx(f"{di}.{dv}")))
    wires = list(edges)
    connected = list(nodes)
    for name in connected:
        inst, var = name.split(".", 1)
        if var not in deps[inst]:
            continue            # an input: its edges to outputs come from the outputs
        for other in connected:
            oi, ov = other.split(".", 1)
            if oi == inst and ov not in deps[inst] and (not honour or ov in deps[inst][var]):
                edges.append((idx(other), idx(name)))
    n = len(nodes)
    g = csr_matrix((np.ones(len(edges)), ([a for a, _ in edges], [b for _, b in edges])), shape=(n, n))
    _, label = connected_components(g, directed=True, connection="strong")
    per_loop = np.bincount([label[a] for a, b in wires if label[a] == label[b]], minlength=label.max() + 1)
    return sorted(int(k) for k in per_loop if k > 0)


def test_vehicle_and_bridge_form_no_algebraic_loop_for_an_importer_that_reads_the_declarations():
    # without declarations every output of each FMU depends on every input: the 12 connected
    # bridge inputs and 20 connected vehicle inputs (y, z, vy, vz, az of four rails) form one loop
    # of 32 (28 before rail.az was connected, as OMSimulator reported)
    assert loops(1, bridge=True, track=None, honour=False) == [32]
    assert loops(1, bridge=True, track=None, honour=True) == []
    assert loops(2, bridge=True, track="low", honour=True) == []
    assert loops(2, bridge=False, track="low", honour=True) == []

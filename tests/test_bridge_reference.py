"""The coupled vehicle-bridge co-simulation against an independent monolithic reference
(tests/monolithic_bridge.py: the vertical vehicle equations, the wheelsets' mass on the deck and
the same modal beam as one linear time-varying system, integrated by solve_ivp to 1e-10): its
error falls at first order in the communication step H, and meets the bounds a bridge engineer
needs (0.2 % of the peak deck acceleration at H = 0.25 ms; 1.5 % of it and 0.5 % of the peak
deflection at 0.5 ms). Errors are the largest difference over the whole history, sampled at the
communication points, relative to the reference's peak."""
from __future__ import annotations

import numpy as np
import pytest

from monolithic_bridge import Crossing, MonolithicBridge
from railfmu.core.errors import SimulationError
from railfmu.cosim import CouplingError, CouplingWarning, Master, StrongCoupling, TrackSpec, build_system, cosimulate

LEAD_IN = 10.0
T = 0.8          # s: one vehicle has left the 25 m span at 200 km/h and more
H_FINE = 2.5e-4


def x0_of(lead_in: float) -> float:
    """The body centre of the single vehicle (trains.build_system's placement), m."""
    return build_system(1, 200.0 / 3.6, bridge=True, lead_in=lead_in)[2]["x_0"][0]


@pytest.fixture(scope="module")
def references():
    """The monolithic reference on the finest grid, per speed (km/h); coarser grids are subsets."""
    x0 = x0_of(LEAD_IN)
    times = np.arange(int(round(T / H_FINE)) + 1) * H_FINE
    out = {}
    for kmh in (200.0, 300.0):
        out[kmh] = (times, MonolithicBridge(Crossing(x0=(x0,), v=kmh / 3.6)).solve(times), x0)
    return out


def errors(r, ref_times, ref) -> tuple[float, float]:
    """Largest history errors of the midspan deflection and acceleration, relative to the peaks."""
    idx = np.searchsorted(ref_times, r.time - 1e-12)
    assert np.allclose(ref_times[idx], r.time, atol=1e-12)
    e = []
    for name in ("midspan.z", "midspan.az"):
        want = ref[name][idx]
        e.append(float(np.max(np.abs(r.bridge[name] - want)) / np.max(np.abs(ref[name]))))
    return e[0], e[1]


@pytest.mark.parametrize("kmh", [200.0, 300.0])
def test_gauss_seidel_converges_at_first_order_to_the_monolithic_reference(references, kmh):
    ref_times, ref, _ = references[kmh]
    errs = {H: errors(cosimulate(1, kmh, T, bridge=True, H=H, lead_in=LEAD_IN), ref_times, ref)
            for H in (1e-3, 5e-4, 2.5e-4)}
    ez, ea = zip(*(errs[H] for H in (1e-3, 5e-4, 2.5e-4)))
    order_a = np.log2(np.array(ea[:-1]) / np.array(ea[1:]))
    order_z = np.log2(np.array(ez[:-1]) / np.array(ez[1:]))
    assert np.all((order_a > 0.7) & (order_a < 1.4)), (errs, order_a)
    assert np.all((order_z > 0.7) & (order_z < 1.6)), (errs, order_z)
    assert errs[5e-4][1] < 0.015 and errs[5e-4][0] < 0.005, errs
    assert errs[2.5e-4][1] < 0.002, errs


def test_the_reference_sees_the_wheelsets_mass_on_the_deck(references):
    """Without the wheelsets' mass on the deck the reference moves away from the co-simulation by
    far more than the bounds above: the comparison is sensitive to the term."""
    ref_times, ref, x0 = references[300.0]
    without = MonolithicBridge(Crossing(x0=(x0,), v=300.0 / 3.6, wheelset_inertia=False)).solve(ref_times[::4])
    r = cosimulate(1, 300.0, T, bridge=True, H=1e-3, lead_in=LEAD_IN)
    _, ea_with = errors(r, ref_times, ref)
    ea_without = float(np.max(np.abs(r.bridge["midspan.az"] - without["midspan.az"])) / np.max(np.abs(ref["midspan.az"])))
    assert ea_without > 0.03 > 5 * ea_with, (ea_without, ea_with)


@pytest.mark.parametrize("kmh", [200.0, 300.0])
def test_strong_coupling_converges_at_second_order_and_meets_the_bound_at_four_times_the_step(references, kmh):
    """Iterated with rollback, interpolated inputs and the steps split where a wheelset enters or
    leaves the span, the coupling's acceleration error falls by about 4 per halving of H, and it
    meets 0.2 % of the peak acceleration at H = 2 ms; Gauss-Seidel misses the bound at 1 ms, so
    it needs 0.5 ms or less: a step at least 4 times shorter."""
    ref_times, ref, _ = references[kmh]
    errs = {}
    for H in (2e-3, 1e-3, 5e-4):
        r = cosimulate(1, kmh, T, bridge=True, H=H, lead_in=LEAD_IN, method="strong")
        errs[H] = errors(r, ref_times, ref)
        assert r.info["strong"]["max_iterations"] > 1            # the steps were repeated
    ea = np.array([errs[H][1] for H in (2e-3, 1e-3, 5e-4)])
    order = np.log2(ea[:-1] / ea[1:])
    assert np.all(order > 1.6), (errs, order)
    assert errs[2e-3][1] < 0.002 and errs[2e-3][0] < 0.001, errs
    gs = errors(cosimulate(1, kmh, T, bridge=True, H=1e-3, lead_in=LEAD_IN), ref_times, ref)
    assert gs[1] > 0.002, gs


def test_strong_coupling_with_held_inputs_stays_first_order(references):
    """Iteration alone, each input held over the step at its converged end value, converges to the
    same reference at first order only."""
    ref_times, ref, _ = references[300.0]
    ea = [errors(cosimulate(1, 300.0, T, bridge=True, H=H, lead_in=LEAD_IN, method="strong",
                            strong=StrongCoupling(interpolate=False)), ref_times, ref)[1] for H in (1e-3, 5e-4)]
    assert 0.8 < np.log2(ea[0] / ea[1]) < 1.25, ea


def test_strong_coupling_that_does_not_converge_says_so():
    with pytest.raises(SimulationError, match=r"did not converge in 1 iterations .* raise max_iterations"):
        cosimulate(1, 300.0, 0.05, bridge=True, H=1e-3, lead_in=-1.0, method="strong",
                   strong=StrongCoupling(max_iterations=1))
    for bad, match in (({"tolerance": 0.0}, "tolerance"), ({"max_iterations": 0}, "max_iterations")):
        with pytest.raises(ValueError, match=match):
            StrongCoupling(**bad)


def force_error(r, ref_times: np.ndarray, ref: dict, events: np.ndarray) -> float:
    """Largest error (N) of the wheelsets' rail forces against the reference, leaving out the
    instants of entry and exit themselves (where the force has two values)."""
    idx = np.searchsorted(ref_times, r.time - 1e-12)
    keep = np.min(np.abs(r.time[:, None] - events[None, :]), axis=1) > 1e-9
    return max(float(np.max(np.abs(r.vehicles[0][f"wheelset[{j}].railFz"] - ref["railFz"][j - 1][idx])[keep]))
               for j in range(1, 5))


def test_jacobi_passes_the_span_entry_force_step_on_late_and_says_so(references):
    """The wheel-rail force steps where a wheelset enters or leaves the span (the rail's slope
    jumps): the reference's largest step is over 1 kN at 300 km/h. Jacobi shows it one step late,
    so its largest force error stays near that step as H falls, and the run warns; Gauss-Seidel's
    falls with H."""
    ref_times, ref, x0 = references[300.0]
    model = MonolithicBridge(Crossing(x0=(x0,), v=300.0 / 3.6))
    ev = np.array(model.breaks(T))
    both = model.solve(np.concatenate([[0.0], np.column_stack([ev - 1e-7, ev + 1e-7]).ravel()]))["railFz"][:, 1:]
    step = float(np.max(np.abs(both[:, 1::2] - both[:, 0::2])))
    assert step > 1e3
    jac, gs = [], []
    for H in (1e-3, 2.5e-4):
        with pytest.warns(CouplingWarning, match="jacobi on a bridge: .* one communication step late"):
            jac.append(force_error(cosimulate(1, 300.0, T, bridge=True, H=H, lead_in=LEAD_IN, method="jacobi"),
                                   ref_times, ref, ev))
        gs.append(force_error(cosimulate(1, 300.0, T, bridge=True, H=H, lead_in=LEAD_IN), ref_times, ref, ev))
    assert jac[1] > 0.5 * step and jac[1] > 0.8 * jac[0], (jac, step)
    assert gs[1] < gs[0] / 3 and gs[1] < 0.05 * step, gs


def test_strong_coupling_options_and_components_are_checked():
    comps, conns, _ = build_system(1, 70.0, bridge=True)
    with pytest.raises(ValueError, match="strong: coupling options given for method 'jacobi'"):
        Master(comps, conns, method="jacobi", strong=StrongCoupling())

    class NoState:
        name = "profile"
    comps, conns, _ = build_system(1, 70.0, bridge=True)
    bare = NoState()
    bare.variables = {}
    with pytest.raises(CouplingError, match="method 'strong': profile has no get_state, set_state, free_state"):
        Master(comps + [bare], conns, method="strong")


def test_strong_coupling_runs_a_bridge_with_an_irregular_track():
    """With a Track between bridge and vehicle (base inputs interpolated too) strong coupling at
    2 ms follows Gauss-Seidel at 0.25 ms: the deck to 0.5 % of its peak acceleration."""
    kw = dict(bridge=True, track=TrackSpec("low", seed=2), lead_in=LEAD_IN)
    s = cosimulate(1, 250.0, 0.6, H=2e-3, method="strong", **kw)
    g = cosimulate(1, 250.0, 0.6, H=2.5e-4, record_every=8, **kw)
    assert np.allclose(s.time, g.time)
    pk = np.max(np.abs(g.bridge["midspan.az"]))
    assert np.max(np.abs(s.bridge["midspan.az"] - g.bridge["midspan.az"])) < 0.005 * pk


def test_strong_coupling_with_a_csv_profile_gives_the_track_fmus_run(tmp_path):
    """The profile component repeats a step too (its state saved and restored, its base inputs
    interpolated): a Track realisation written to CSV gives, under strong coupling on the bridge,
    the Track FMU's run to the spline's interpolation error."""
    from test_track import sample
    from railfmu.cosim import ProfileComponent, fmu_path
    xs = np.arange(-60.0, 100.0, 0.1)
    csv = tmp_path / "profile.csv"
    np.savetxt(csv, np.column_stack([xs, sample(fmu_path("Track"), xs)]), delimiter=",",
               header="s,alignment,level,crossLevel", comments="")
    kw = dict(bridge=True, H=2e-3, method="strong", lead_in=LEAD_IN)
    a = cosimulate(1, 250.0, 0.6, track=TrackSpec("low"), **kw)
    b = cosimulate(1, 250.0, 0.6, track=ProfileComponent.from_csv(csv), **kw)
    for arr_a, arr_b, name in ((a.bridge, b.bridge, "midspan.az"), (a.vehicles[0], b.vehicles[0], "q[20]"),
                               (a.vehicles[0], b.vehicles[0], "wheelset[1].railFz")):
        x, y = arr_a[name], arr_b[name]
        assert np.max(np.abs(x - y)) < 2e-3 * np.max(np.abs(x)), (name, np.max(np.abs(x - y)) / np.max(np.abs(x)))
    assert b.info["strong"]["max_iterations"] > 1

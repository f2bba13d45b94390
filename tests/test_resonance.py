"""The resonance curve a bridge engineer reads: each local maximum refined by golden-section
search to 1 km/h or better, found where the theory of a regular train puts it, n0 s / i (s the
regular load spacing, here the vehicle spacing, 25 m)."""
from __future__ import annotations

import math
import warnings

import numpy as np

from railfmu.analyses.bridge import golden_section_max, local_maxima, refined_resonance_curve
from railfmu.cosim import VEHICLE_SPACING, start_values_of


def test_golden_section_brackets_the_maximum_to_the_tolerance():
    calls = []

    def f(x):
        calls.append(x)
        return -(x - 3.3) ** 2
    seen = golden_section_max(f, 0.0, 10.0, 0.01)
    best = max(seen, key=lambda p: p[1])[0]
    assert abs(best - 3.3) < 0.01
    # each evaluation after the first two shrinks the bracket by the golden ratio
    assert len(calls) == len(seen) <= 2 + math.ceil(math.log(10 / 0.01) / math.log((1 + 5 ** 0.5) / 2))


def test_local_maxima_include_the_ends_and_a_plateau_once():
    assert local_maxima(np.array([1.0, 3.0, 2.0, 2.0, 4.0])) == [1, 4]
    assert local_maxima(np.array([5.0, 3.0, 3.0, 3.0])) == [0]
    assert local_maxima(np.array([1.0, 3.0, 3.0])) == [1]
    assert local_maxima(np.array([2.0])) == [0]


def n0_s_kmh(bridge: dict) -> float:
    """n0 s in km/h for the Bridge FMU's first vertical mode with `bridge` overriding it."""
    p = {**start_values_of("Bridge"), **bridge}
    n0 = math.pi / (2 * p["L"] ** 2) * math.sqrt(p["EI_z"] / p["m"])
    return n0 * VEHICLE_SPACING * 3.6


def resonance(bridge: dict):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return refined_resonance_curve(3, [310.0, 320.0, 330.0, 340.0], 1.3, bridge=bridge, H=1e-3)


def test_the_refined_peak_of_a_regular_train_lies_at_n0_s():
    """Three vehicles 25 m apart over a deck four times heavier (and stiffer, n0 unchanged), so
    that the wheelsets riding on it hardly add to its modal mass: the refined peak lies within
    1 % of n0 s, known to 1 km/h."""
    bridge = {"m": 60000.0, "EI_z": 4 * 3.1e10}
    c = resonance(bridge)
    want = n0_s_kmh(bridge)
    p = c.largest
    assert abs(p.speed_kmh - want) < 0.01 * want, (p, want)
    assert p.bracket_kmh[1] - p.bracket_kmh[0] <= 1.0 and p.bracket_kmh[0] <= p.speed_kmh <= p.bracket_kmh[1]
    assert not p.at_edge
    assert c.points["refined"].sum() >= 4 and np.all(np.diff(c.points["speed_kmh"]) > 0)
    assert [i for i, _ in c.resonance_speeds_kmh] == [1] and abs(c.resonance_speeds_kmh[0][1] - want) < 1e-6 * want


def test_the_wheelsets_on_the_default_deck_lower_the_resonance_by_their_added_mass():
    """On the default deck (modal mass m L / 2 = 188 t) the wheelsets, M_w = 2.4 t each and on
    average two wheelsets' worth of modal mass on the span (4 per 25 m, mean sin^2 = 1/2), lower
    the first frequency by the factor 1 / sqrt(1 + 2 M_w / (m L / 2)): the peak lies within 1 %
    of n0 s times that factor, and below n0 s by more than on the heavy deck."""
    c = resonance({})
    p = start_values_of("Bridge")
    Mw = start_values_of("RailVehicle")["M_w"]
    factor = 1 / math.sqrt(1 + 2 * Mw / (p["m"] * p["L"] / 2))
    want = n0_s_kmh({}) * factor
    assert abs(c.largest.speed_kmh - want) < 0.01 * want, (c.largest, want)
    assert c.largest.speed_kmh < n0_s_kmh({}) * (1 - 0.005)

"""The Track FMU against the target spectra (Welch PSD), and its reproducibility,
rates, timing, base pass-through and handling of bad input."""
from __future__ import annotations


import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from scipy.integrate import quad
from scipy.signal import welch

from fmu_stepper import SteppedFMU
from railfmu.core.fmu import fmu_path, start_values

# the German high-speed track spectra (docs/references.md), written out here independently of the C code
# (rad/m, m^2/(rad/m))
OM_C, OM_R, OM_S, B = 0.8246, 0.0206, 0.4380, 0.75
COEF = {"low": (4.032e-7, 2.119e-7), "high": (1.080e-6, 6.125e-7)}
SPECTRUM = {"low": 1, "high": 2}


def target(level: str, profile: str, om: np.ndarray) -> np.ndarray:
    av, aa = COEF[level]
    base = OM_C ** 2 / ((om ** 2 + OM_R ** 2) * (om ** 2 + OM_C ** 2))
    if profile == "alignment":
        return aa * base
    if profile == "level":
        return av * base
    return av / B ** 2 * base * om ** 2 / (om ** 2 + OM_S ** 2)


def repeat_length(lambda_min: float, lambda_max: float, n: int) -> float:
    """2 pi / dOmega (m): after it every harmonic has advanced by the same phase, so the profile
    holds no new track (it is a fixed combination of the first stretch and its Hilbert transform)."""
    return 2 * np.pi / (2 * np.pi * (1 / lambda_min - 1 / lambda_max) / n)


def band_rms(level: str, profile: str, lambda_min: float = 3.0, lambda_max: float = 150.0) -> float:
    """The rms of a profile (m, cross-level rad): the square root of the one-sided spectrum
    integrated over the generated band of wavenumbers."""
    var, _ = quad(lambda om: float(target(level, profile, np.array(om))), 2 * np.pi / lambda_max,
                  2 * np.pi / lambda_min, limit=200, epsrel=1e-10)
    return float(np.sqrt(var))


def hermite_bound(level: str, profile: str, per_lambda: int = 32, n: int = 2048, lambda_min: float = 3.0,
                  lambda_max: float = 150.0) -> float:
    """An upper bound on the error of the cubic Hermite interpolant of the profile (m, rad):
    |r - H r| <= ds^4 / 384 max |r^(4)| (the remainder of two-point Hermite interpolation), and
    |r^(4)| <= sum_k a_k Omega_k^4 for r = sum_k a_k cos(Omega_k s + phi_k)."""
    dom = 2 * np.pi * (1 / lambda_min - 1 / lambda_max) / n
    om = 2 * np.pi / lambda_max + (np.arange(n) + 0.5) * dom
    a = np.sqrt(2 * target(level, profile, om) * dom)
    return (lambda_min / per_lambda) ** 4 / 384 * float(np.sum(a * om ** 4))


@pytest.fixture(scope="module")
def track_fmu():
    return fmu_path("Track")


def Track(path, **params) -> SteppedFMU:
    """The track FMU driven step by step (no master in between)."""
    return SteppedFMU(path, "track", **params)


def sample(path, xs, **params):
    """(alignment, level, crossLevel) at positions xs (m): v = 0, so each step's outputs are the
    profile at the input positions; the four wheelsets take four positions per step."""
    tr = Track(path, v=0.0, **params)
    xs = np.asarray(xs, float)
    n = -(-len(xs) // 4)
    pad = np.concatenate([xs, np.full(4 * n - len(xs), xs[-1])]).reshape(4, n)
    outs = [f"wheelset[{j}].{q}" for j in range(1, 5) for q in ("rail.y", "rail.z", "crossLevel")]
    res = np.empty((n, 12))
    for k in range(n):
        res[k] = tr.step(1e-3, {f"wheelset[{j}].x": pad[j - 1, k] for j in range(1, 5)}, outs)
    tr.close()
    return res.reshape(n, 4, 3).transpose(1, 0, 2).reshape(4 * n, 3)[:len(xs)]



@pytest.mark.parametrize("level", ["low", "high"])
def test_welch_psd_matches_the_target_spectrum(track_fmu, level):
    """The Welch PSD (512 m Hann segments, half overlap) of 6144 m of a realisation, all of it new
    track (the default 2048 harmonics repeat after 2 pi / dOmega = 6269 m), averaged over
    1/3-octave bands inside the generated band 3-150 m, is within 25 % of the target spectrum
    for alignment, level and cross-level. Welch's one-sided PSD per cycle/m is converted to
    per rad/m: S(Omega) = P(f) / (2 pi) at Omega = 2 pi f."""
    dx = 0.25
    xs = np.arange(0.0, 6144.0, dx)
    assert xs[-1] < repeat_length(3.0, 150.0, 2048)
    r = sample(track_fmu, xs, spectrum=SPECTRUM[level], seed=7)
    f, P = welch(r.T, fs=1 / dx, nperseg=int(512 / dx), axis=-1)
    om, S = 2 * np.pi * f, P / (2 * np.pi)
    lo, hi = 2 * np.pi / 150 * 1.3, 2 * np.pi / 3 / 1.05        # away from the band edges' leakage
    edges = lo * 2.0 ** (np.arange(0, 30) / 3)
    edges = edges[edges <= hi]
    worst = 0.0
    for p, name in enumerate(("alignment", "level", "crossLevel")):
        for a, b in zip(edges[:-1], edges[1:]):
            m = (om >= a) & (om < b)
            ratio = np.mean(S[p][m]) / np.mean(target(level, name, om[m]))
            worst = max(worst, abs(ratio - 1))
            assert abs(ratio - 1) < 0.25, f"{level} {name}: {a:.3f}-{b:.3f} rad/m, ratio {ratio:.3f}"
    # and a factor 2 (one- vs two-sided) or 2 pi (cycle vs rad) error could not have passed
    assert worst < 0.25


@pytest.mark.parametrize("level", ["low", "high"])
def test_harmonic_amplitudes_are_sqrt_2_S_dOmega(track_fmu, level):
    """Deterministically, harmonic by harmonic: the profile is sum_k A_k cos(Omega_k s + phi_k) on
    the grid Omega_k = 2 pi / lambdaMax + (k + 1/2) dOmega, dOmega = 2 pi (1/lambdaMin -
    1/lambdaMax) / n (docs/references.md: A_k = sqrt(2 S(Omega_k) dOmega) for a one-sided S). With
    n = 48 harmonics, the exact sums (samplesPerLambda = 0) at 600 positions over two repeat
    lengths determine every cos and sin coefficient by least squares (a well-conditioned
    600 x 96 system, condition number ~4), so each profile's A_k must equal the target spectra
    written out in this file to round-off (measured 1e-13; 1e-9 allowed), and the fit must leave
    no residual: no harmonic off the grid."""
    n, lmin, lmax = 48, 3.0, 150.0
    xs = np.sort(np.random.default_rng(5).uniform(0.0, 300.0, 600))
    r = sample(track_fmu, xs, spectrum=SPECTRUM[level], seed=11, nHarmonics=n, samplesPerLambda=0)
    dom = 2 * np.pi * (1 / lmin - 1 / lmax) / n
    om = 2 * np.pi / lmax + (np.arange(n) + 0.5) * dom
    A = np.column_stack([np.cos(np.outer(xs, om)), np.sin(np.outer(xs, om))])
    assert np.linalg.cond(A) < 10
    for p, name in enumerate(("alignment", "level", "crossLevel")):
        coef, *_ = np.linalg.lstsq(A, r[:, p], rcond=None)
        assert np.max(np.abs(A @ coef - r[:, p])) < 1e-12 * np.max(np.abs(r[:, p])), name
        amplitude = np.hypot(coef[:n], coef[n:])
        assert np.allclose(amplitude, np.sqrt(2 * target(level, name, om) * dom), rtol=1e-9, atol=0), name


def test_same_seed_same_track_other_seed_other_track(track_fmu):
    xs = np.linspace(0.0, 2000.0, 4001)
    a = sample(track_fmu, xs, seed=3)
    b = sample(track_fmu, xs, seed=3)
    c = sample(track_fmu, xs, seed=4)
    assert np.array_equal(a, b)
    for p in range(3):
        assert abs(np.corrcoef(a[:, p], c[:, p])[0, 1]) < 0.2
        assert 0.5 < np.std(c[:, p]) / np.std(a[:, p]) < 2.0
    # the profiles of one seed are independent of each other too
    assert abs(np.corrcoef(a[:, 0], a[:, 1])[0, 1]) < 0.2


def test_rates_are_speed_times_slope_and_outputs_lead_by_v_H(track_fmu):
    """After doStep(t, H) the outputs are the rail at x + v H (the positions at t + H), and the
    rates are v dr/ds: checked against a central difference of the sampled profile."""
    v, H = 50.0, 1e-3
    xs = np.array([100.0, 351.3, 1200.7, 4000.2])
    tr = Track(track_fmu, v=v)
    names = [f"wheelset[{j}].rail.{q}" for j in range(1, 5) for q in ("y", "z", "vy", "vz")]
    out = tr.step(H, {f"wheelset[{j}].x": x for j, x in enumerate(xs, 1)}, names).reshape(4, 4)
    tr.close()
    dx = 1e-3
    at = sample(track_fmu, xs + v * H)
    plus, minus = sample(track_fmu, xs + v * H + dx), sample(track_fmu, xs + v * H - dx)
    slope = (plus - minus) / (2 * dx)
    assert np.allclose(out[:, 0], at[:, 0], rtol=0, atol=1e-15) and np.allclose(out[:, 1], at[:, 1], rtol=0, atol=1e-15)
    scale = np.max(np.abs(v * slope[:, :2]))
    assert np.allclose(out[:, 2], v * slope[:, 0], rtol=0, atol=1e-5 * scale)
    assert np.allclose(out[:, 3], v * slope[:, 1], rtol=0, atol=1e-5 * scale)


def test_base_inputs_are_added_and_spectrum_none_is_no_irregularity(track_fmu):
    base = {"wheelset[2].base.y": 1e-3, "wheelset[2].base.z": -2e-3, "wheelset[2].base.vy": 0.01,
            "wheelset[2].base.vz": -0.02}
    names = ["wheelset[2].rail.y", "wheelset[2].rail.z", "wheelset[2].rail.vy", "wheelset[2].rail.vz"]
    inp = {"wheelset[2].x": 123.4, **base}
    none = Track(track_fmu, spectrum=0)
    assert np.array_equal(none.step(1e-3, inp, names), np.array(list(base.values())))
    none.close()
    with_base, without = Track(track_fmu), Track(track_fmu)
    a = with_base.step(1e-3, inp, names)
    b = without.step(1e-3, {"wheelset[2].x": 123.4}, names)
    with_base.close()
    without.close()
    assert np.allclose(a - b, list(base.values()), rtol=0, atol=1e-15)
    assert np.all(b != 0.0)


@pytest.mark.parametrize("values, message", [
    ({"lambdaMin": 10.0, "lambdaMax": 5.0}, "lambdaMax = 5 must be greater than lambdaMin = 10"),
    ({"lambdaMin": 0.0}, "lambdaMin = 0 must be > 0"),
    ({"b": 0.0}, "b = 0 must be > 0"),
    ({"samplesPerLambda": 2000}, "samplesPerLambda"),
    ({"b": 1e-300}, "no finite realisation for spectrum = 1, lambdaMin = 3, lambdaMax = 150, nHarmonics = 2048, b = 1e-300"),
])
def test_bad_parameters_are_refused_with_a_message(track_fmu, values, message):
    log = []

    def logger(env, inst, status, cat, msg):
        log.append(msg.decode() if isinstance(msg, bytes) else msg)
    with pytest.raises(Exception):
        simulate_fmu(str(track_fmu), stop_time=0.01, output_interval=1e-3, start_values=values, logger=logger,
                     validate=False)
    assert any(message in m for m in log), log


def test_interpolated_profile_matches_the_exact_sum_at_fourth_order(track_fmu):
    """The outputs interpolate the profile on samplesPerLambda points per lambdaMin (cubic Hermite
    on exact values and slopes); samplesPerLambda = 0 sums every harmonic at every position. The
    default 32 stays within the Hermite remainder's bound ds^4/384 sum_k a_k Omega_k^4 (at the
    defaults 4.3e-6 of the rms for alignment and level, 1.3e-5 for the cross-level), both at
    1,200 random positions over 5 km and densely, at 8 points per grid interval over 300 m, and
    halving the spacing shrinks the error about 16 times, as a cubic interpolant's h^4 error
    should (a factor 12-20 per halving measured). The rail rates, v times the interpolant's
    slope, within 2e-4 of their rms (measured 5.4e-5)."""
    rng = np.random.default_rng(1)
    xs = np.sort(rng.uniform(-50.0, 5000.0, 1200))
    exact = sample(track_fmu, xs, spectrum=2, samplesPerLambda=0)
    rms = np.sqrt((exact ** 2).mean(axis=0))
    err = {n: np.abs(sample(track_fmu, xs, spectrum=2, samplesPerLambda=n) - exact).max(axis=0) / rms for n in (8, 16, 32)}
    bound = np.array([hermite_bound("high", p) for p in ("alignment", "level", "crossLevel")])
    assert np.all(err[32] * rms < bound), (err[32] * rms, bound)
    dense = np.arange(1234.5, 1534.5, 3.0 / 32 / 8)
    exact_d = sample(track_fmu, dense, spectrum=2, samplesPerLambda=0)
    err_d = np.abs(sample(track_fmu, dense, spectrum=2) - exact_d).max(axis=0)
    assert np.all(err_d < bound), (err_d, bound)
    assert np.all(err_d > 1e-3 * bound)          # the comparison sees the interpolation error at all
    for coarse, fine in ((8, 16), (16, 32)):
        assert np.all((err[coarse] / err[fine] > 8) & (err[coarse] / err[fine] < 32)), (coarse, err[coarse] / err[fine])

    def rates(n):
        tr = Track(track_fmu, v=50.0, spectrum=2, samplesPerLambda=n)
        names = [f"wheelset[{j}].rail.{q}" for j in range(1, 5) for q in ("vy", "vz")]
        out = [tr.step(1e-3, {f"wheelset[{j}].x": 10.0 + 0.731 * k + 5.0 * j for j in range(1, 5)}, names)
               for k in range(300)]
        tr.close()
        return np.array(out)
    exact_rates = rates(0)
    assert np.abs(rates(32) - exact_rates).max() < 2e-4 * np.sqrt((exact_rates ** 2).mean())


@pytest.mark.parametrize("level, mm", [("low", (2.08, 2.86)), ("high", (3.53, 4.69))])
def test_rms_over_one_repeat_length_is_the_spectrum_integrated_over_the_band(track_fmu, level, mm):
    """Over exactly one repeat length 2 pi / dOmega the harmonics are orthogonal, so the mean
    square of the realisation is sum_k a_k^2 / 2 = sum_k S(Omega_k) dOmega, the midpoint rule of
    the spectrum's integral over the band: the sampled rms (every 0.25 m over 6269 m, seed 3)
    equals the integral's square root within 0.5 % for alignment, level and cross-level, and the
    integrals give the rms values the README states (mm, alignment and level)."""
    L = repeat_length(3.0, 150.0, 2048)
    xs = np.arange(0.0, L, L / round(L / 0.25))
    r = sample(track_fmu, xs, spectrum=SPECTRUM[level], seed=3)
    for p, name in enumerate(("alignment", "level", "crossLevel")):
        assert np.sqrt(np.mean(r[:, p] ** 2)) == pytest.approx(band_rms(level, name), rel=5e-3), name
    assert (round(band_rms(level, "alignment") * 1e3, 2), round(band_rms(level, "level") * 1e3, 2)) == mm


def test_cross_level_is_an_angle_over_the_vehicles_contact_base():
    """crossLevel is an angle (rad): the rails' height difference is 2 b crossLevel, with b half
    the contact-point spacing. The Track's b (in its spectrum) is the vehicle's b, so the height
    difference the spectrum describes is over the vehicle's own contact base."""
    assert start_values(fmu_path("Track"))["b"] == start_values(fmu_path("RailVehicle"))["b"] == B
    md = read_model_description(str(fmu_path("Track")))
    for v in md.modelVariables:
        if v.name.endswith(".crossLevel"):
            assert v.declaredType.unit == "rad" and "height difference is 2 b times it" in v.description, v.name

"""Linear stability of the vehicle: the model linearised about straight running, its eigenvalues
and the linear critical speed. SI units inside; speeds are km/h only in arguments named ``*_kmh``.

The matrices come from the C physics the FMU steps with: the FMU's shared library exports
``railfmu_linear_system`` (B, K, C of eq. 24 and the wheel-rail terms linearised about straight
running, F ~ -Kw q - Cw dq/dt, with Coulomb friction in its smoothed zone, slope mu P / lambda),
called here through ctypes. The first-order matrix A = [[0, I], [-B^-1 (K + Kw), -B^-1 (C + Cw)]]
gives the eigenvalues; the linear critical speed is where their largest real part crosses zero
(bracketed on a speed grid, then found by Brent's method), and the hunting frequency there is
|Im| / 2 pi of that eigenvalue.
"""
from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np
from fmpy import platform, platform_tuple, sharedLibraryExtension

from ..core.errors import ParameterError
from ..core.fmu import fmi_version_for, read_interface, resolve, scalar_variables, unzipped_fmu, variable_map
from ..core.simulate import simulate
from ..core.units import KMH
from ..core.validation import check_start_values, non_negative
from .classify import cycle_amplitudes, envelope_fit, upward_crossings

NDOF = 23


def vehicle_fmu(fmu: Path | str | None, fmi_version: int | str | None = None) -> Path:
    """The vehicle FMU the analysis reads: `fmu`, or the build's vehicle FMU of `fmi_version` (2
    or 3; None: 2). Both versions carry the same C code, so the matrices are the same bits.
    ParameterError naming fmi_version when it contradicts the FMU given."""
    version = fmi_version_for(fmu, fmi_version)
    path = resolve(fmu, version)
    if fmi_version is not None and fmu is not None and fmi_version_for(path, None) != version:
        raise ParameterError(f"{path} is an FMI {read_interface(path).fmiVersion} FMU, not FMI {version}",
                             "fmi_version")
    return path


def _shared_library(path: Path) -> ctypes.CDLL:
    """The FMU's own binary (the one fmpy runs), with the two analysis entry points typed."""
    p = Path(path).resolve()
    return _load_library(str(p), p.stat().st_mtime)


@lru_cache(maxsize=None)
def _load_library(path: str, mtime: float) -> ctypes.CDLL:
    md = read_interface(path)
    # FMI 3.0 names the binaries' folder by the platform tuple (x86_64-linux), FMI 2.0 by linux64
    folder = platform_tuple if md.fmiVersion.startswith("3") else platform
    so = Path(unzipped_fmu(path)) / "binaries" / folder / (md.coSimulation.modelIdentifier + sharedLibraryExtension)
    if not so.exists():
        raise FileNotFoundError(f"{so} is missing from {path}")
    lib = ctypes.CDLL(str(so))
    try:
        fn = lib.railfmu_linear_system
        nv = lib.railfmu_n_vars
    except AttributeError:
        raise RuntimeError(f"{so} does not export railfmu_linear_system; rebuild it with `make fmus`") from None
    dp = ctypes.POINTER(ctypes.c_double)
    fn.argtypes = [dp] * 6
    fn.restype = ctypes.c_int
    nv.argtypes = []
    nv.restype = ctypes.c_int
    return lib


def parameter_vector(start_values: Mapping[str, float] | None = None, speed_kmh: float | None = None,
                     fmu: Path | str | None = None, *, fmi_version: int | str | None = None) -> np.ndarray:
    """One double per value reference: the model description's start values, overridden by
    `start_values` (names, SI) and by `speed_kmh` (km/h, sets ``v``). An FMI 3.0 array holds
    one value reference per element, as its FMI 2.0 scalars do."""
    path = vehicle_fmu(fmu, fmi_version)
    variables = scalar_variables(path)
    sv = check_start_values(dict(start_values or {}), path)
    if speed_kmh is not None:
        sv["v"] = non_negative("speed_kmh", speed_kmh, "km/h") / KMH
    n = max(v.valueReference for v in variables) + 1
    val = np.zeros(n)
    for v in variables:
        if v.name in sv:
            val[v.valueReference] = float(sv[v.name])
        elif v.start is not None and v.type in ("Real", "Integer"):
            val[v.valueReference] = float(v.start)
    return val


@dataclass(frozen=True)
class LinearSystem:
    """B q'' + (C + Cw) q' + (K + Kw) q = 0: the model linearised about straight running.
    Bdiag (23,) in kg and kg m^2; K, C, Kw, Cw (23, 23) in SI; v the service speed, m/s."""
    Bdiag: np.ndarray
    K: np.ndarray
    C: np.ndarray
    Kw: np.ndarray
    Cw: np.ndarray
    v: float

    def state_matrix(self) -> np.ndarray:
        """First-order system matrix (46 x 46) for the state (q, q')."""
        n = len(self.Bdiag)
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -(self.K + self.Kw) / self.Bdiag[:, None]
        A[n:, n:] = -(self.C + self.Cw) / self.Bdiag[:, None]
        return A

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of the state matrix (1/s), sorted by decreasing real part."""
        lam = np.linalg.eigvals(self.state_matrix())
        return lam[np.argsort(-lam.real, kind="stable")]


def linear_system(speed_kmh: float, start_values: Mapping[str, float] | None = None,
                  fmu: Path | str | None = None, *, fmi_version: int | str | None = None) -> LinearSystem:
    """The linearised system at `speed_kmh` (km/h) from the FMU's C code, with parameters from
    the model description overridden by `start_values` (SI). fmi_version: the FMI version of the
    FMU whose binary is called (2 or 3; None: that of `fmu`, or 2). ValueError for a bad parameter."""
    path = vehicle_fmu(fmu, fmi_version)
    val = parameter_vector(start_values, speed_kmh, path)
    lib = _shared_library(path)
    if lib.railfmu_n_vars() != len(val):
        raise RuntimeError(f"the FMU binary has {lib.railfmu_n_vars()} variables, its model description {len(val)}")
    B = np.zeros(NDOF)
    mats = [np.zeros((NDOF, NDOF)) for _ in range(4)]
    dp = ctypes.POINTER(ctypes.c_double)
    args = [np.ascontiguousarray(val)] + [B] + mats
    rc = lib.railfmu_linear_system(*[a.ctypes.data_as(dp) for a in args])
    if rc != 0:
        names = {v.valueReference: v.name for v in scalar_variables(path)}
        if rc - 1 not in names:
            raise ParameterError(f"the model refused the parameters (code {rc})")
        raise ParameterError(f"the model refused the parameters: {names[rc - 1]} = {val[rc - 1]:g} must be > 0",
                             names[rc - 1])
    K, C, Kw, Cw = mats
    return LinearSystem(B, K, C, Kw, Cw, _speed_in(val, path))


def _speed_in(val: np.ndarray, path: Path) -> float:
    """The service speed (m/s) held in a parameter vector."""
    return float(val[variable_map(path)["v"].valueReference])


def least_damped(speed_kmh: float, start_values: Mapping[str, float] | None = None,
                 fmu: Path | str | None = None, *, fmi_version: int | str | None = None) -> complex:
    """The eigenvalue with the largest real part (1/s) at `speed_kmh`."""
    return complex(linear_system(speed_kmh, start_values, fmu, fmi_version=fmi_version).eigenvalues()[0])


def damping_curve(speeds_kmh: Iterable[float], start_values: Mapping[str, float] | None = None,
                  fmu: Path | str | None = None, *, fmi_version: int | str | None = None) -> np.ndarray:
    """Structured array over speeds: speed_kmh, max_real_per_s (largest real part, 1/s) and
    frequency_hz (|Im| / 2 pi of that eigenvalue)."""
    fmu = vehicle_fmu(fmu, fmi_version)
    speeds = [float(s) for s in speeds_kmh]
    out = np.zeros(len(speeds), dtype=[("speed_kmh", float), ("max_real_per_s", float), ("frequency_hz", float)])
    for k, s in enumerate(speeds):
        lam = least_damped(s, start_values, fmu)
        out[k] = (s, lam.real, abs(lam.imag) / (2 * math.pi))
    return out


@dataclass(frozen=True)
class LinearCritical:
    """Linear critical speed (km/h), the hunting frequency there (Hz) and the critical
    eigenvalue (1/s)."""
    speed_kmh: float
    frequency_hz: float
    eigenvalue: complex


def linear_critical_speed(start_values: Mapping[str, float] | None = None, fmu: Path | str | None = None,
                          lo_kmh: float = 20.0, hi_kmh: float = 600.0, step_kmh: float = 5.0,
                          xtol_kmh: float = 1e-4, *, fmi_version: int | str | None = None) -> LinearCritical:
    """Lowest speed in [lo_kmh, hi_kmh] where the largest real part of the eigenvalues crosses
    zero from below: bracketed on a `step_kmh` grid, refined by Brent's method to `xtol_kmh`.
    fmi_version: the FMI version of the FMU (2 or 3; None: that of `fmu`, or 2).
    Raises ValueError when the system is unstable already at lo_kmh or stable up to hi_kmh."""
    # scipy's submodules load on first use (scipy.signal alone takes most of a second to import)
    from scipy.optimize import brentq
    if not (0 < lo_kmh < hi_kmh) or not (step_kmh > 0):
        raise ParameterError(f"need 0 < lo_kmh < hi_kmh and step_kmh > 0 (got {lo_kmh}, {hi_kmh}, {step_kmh})",
                             "lo_kmh")
    path = vehicle_fmu(fmu, fmi_version)

    def g(s: float) -> float:
        return least_damped(s, start_values, path).real

    prev_s, prev_g = lo_kmh, g(lo_kmh)
    if prev_g >= 0:
        raise ValueError(f"straight running is already unstable at {lo_kmh:g} km/h (max Re = {prev_g:.3g} 1/s)")
    s = lo_kmh
    while s < hi_kmh:
        s = min(s + step_kmh, hi_kmh)
        gs = g(s)
        if gs >= 0:
            vc = brentq(g, prev_s, s, xtol=xtol_kmh)
            lam = least_damped(vc, start_values, path)
            return LinearCritical(float(vc), abs(lam.imag) / (2 * math.pi), lam)
        prev_s, prev_g = s, gs
    raise ValueError(f"straight running is stable up to {hi_kmh:g} km/h (max Re = {prev_g:.3g} 1/s there)")


@dataclass(frozen=True)
class ModeGrowth:
    """A run of the FMU started on the least-damped linear mode: its measured envelope rate
    (1/s) and crossing frequency (Hz) beside the eigenvalue's real part and |Im| / 2 pi."""
    speed_kmh: float
    rate_fmu: float
    rate_eig: float
    frequency_fmu: float
    frequency_eig: float


def mode_growth(speed_kmh: float, duration: float = 40.0, amplitude: float = 2e-5,
                start_values: Mapping[str, float] | None = None, fmu: Path | str | None = None, *,
                fmi_version: int | str | None = None) -> ModeGrowth:
    """Start the FMU on the real part of the least-damped eigenvector (scaled so that its largest
    displacement is `amplitude`, m: small enough to stay in the smoothed friction zone), run it
    `duration` s at `speed_kmh` and fit the envelope of q1. In the linear range the FMU's rate
    must equal the eigenvalue's real part: a check of the time integration and the nonlinear
    forces against the linearisation. fmi_version: as linear_system."""
    path = vehicle_fmu(fmu, fmi_version)
    lam, V = np.linalg.eig(linear_system(speed_kmh, start_values, path).state_matrix())
    k = int(np.argmax(lam.real))
    phi = V[:, k] / V[np.argmax(np.abs(V[:NDOF, k])), k]
    x = np.real(phi) * amplitude
    sv = dict(start_values or {})
    sv.update({f"q_start[{i + 1}]": float(x[i]) for i in range(NDOF)})
    sv.update({f"qd_start[{i + 1}]": float(x[NDOF + i]) for i in range(NDOF)})
    res = simulate(speed_kmh, duration, 0.01, start_values=sv, outputs=["q[1]"], fmu=path, progress=False)
    t, q1 = np.asarray(res["time"]), np.asarray(res["q[1]"])
    tm, amp = cycle_amplitudes(t, q1)
    rate, _ = envelope_fit(tm, amp)
    _, _, tc = upward_crossings(t, q1)
    f = (len(tc) - 1) / (tc[-1] - tc[0]) if len(tc) >= 2 else float("nan")
    return ModeGrowth(float(speed_kmh), rate, float(lam[k].real), float(f), abs(float(lam[k].imag)) / (2 * math.pi))


def track_mode(speeds_kmh: Sequence[float], speed0_kmh: float, eigenvalue0: complex,
               start_values: Mapping[str, float] | None = None, fmu: Path | str | None = None, *,
               fmi_version: int | str | None = None) -> np.ndarray:
    """Follow one eigenvalue through speed: starting from `eigenvalue0` at `speed0_kmh`, at each
    next speed (walking outwards from speed0 in both directions) take the eigenvalue with
    Im > 0 nearest the previous one. Returns a structured array speed_kmh, real_per_s,
    frequency_hz, in the order of `speeds_kmh`."""
    fmu = vehicle_fmu(fmu, fmi_version)
    speeds = np.array(sorted(float(s) for s in speeds_kmh))
    out = {}
    for direction in (1, -1):
        side = speeds[speeds > speed0_kmh] if direction == 1 else speeds[speeds <= speed0_kmh][::-1]
        prev = complex(eigenvalue0.real, abs(eigenvalue0.imag))
        for s in side:
            lam = linear_system(float(s), start_values, fmu).eigenvalues()
            lam = lam[lam.imag > 0]
            prev = complex(lam[np.argmin(np.abs(lam - prev))])
            out[float(s)] = prev
    arr = np.zeros(len(speeds_kmh), dtype=[("speed_kmh", float), ("real_per_s", float), ("frequency_hz", float)])
    for k, s in enumerate(float(x) for x in speeds_kmh):
        arr[k] = (s, out[s].real, out[s].imag / (2 * math.pi))
    return arr

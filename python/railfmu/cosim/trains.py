"""Trains of RailVehicle FMUs on the Bridge and Track FMUs: the systems :func:`build_system` builds
and :func:`cosimulate` runs with the master (railfmu.cosim.master): N vehicles (vehicle k, 0-based,
k x 25 m behind the first, placed through its ``x_0``) on a bridge, on an irregular track, or on a
bridge with an irregular track, returned as a :class:`CosimResult` of numpy structured arrays.

Coordinates: one track coordinate x (m) for everything; the bridge spans 0 <= x <= L, and the
front wheelset starts ``lead_in`` metres before it. SI units throughout; km/h only in the
arguments named ``*_kmh``. Gauss-Seidel steps the bridge, then the tracks, then the vehicles; the
vehicle holds its rail inputs over a step, so either scheme is first-order accurate in H. Strong
coupling (method "strong", railfmu.cosim.schemes) iterates each step with interpolated inputs,
split where a wheelset enters or leaves the span (span_events): second order.
"""
from __future__ import annotations

import dataclasses
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..core.errors import SimulationError
from ..core.fmu import N_WHEELSETS, WHEELSETS, fmu_path, start_values
from ..core.units import KMH
from ..core.validation import finite, non_negative, positive, positive_int, speed_kmh_value
from .components import RAIL, FMUComponent, ProfileComponent
from .master import Connection, CouplingError, CouplingWarning, Master
from .schemes import StrongCoupling

#: loads the Bridge FMU takes (16 vehicles of 4 wheelsets)
MAX_LOADS = 64
#: default distance between the body centres of consecutive vehicles, m (the paper's l_o)
VEHICLE_SPACING = 25.0


@dataclass
class TrackSpec:
    """A generated track for the Track FMU: spectrum "low" or "high" disturbance (German
    high-speed spectra) or "none"; seed of the phases; wavelength band (m) and harmonics; the
    Track FMU's interpolation grid (points per lambda_min; 0: exact sums at every position)."""
    spectrum: str = "low"
    seed: int = 1
    lambda_min: float = 3.0
    lambda_max: float = 150.0
    n_harmonics: int = 2048
    samples_per_lambda: int = 32      # interpolation grid per lambda_min (0: exact sums, slower)

    SPECTRA = {"none": 0, "low": 1, "high": 2}

    def start_values(self, speed: float) -> dict[str, float]:
        if self.spectrum not in self.SPECTRA:
            raise ValueError(f"track spectrum = {self.spectrum!r}: use one of {', '.join(self.SPECTRA)}")
        return {"spectrum": self.SPECTRA[self.spectrum], "seed": self.seed, "lambdaMin": self.lambda_min,
                "lambdaMax": self.lambda_max, "nHarmonics": self.n_harmonics,
                "samplesPerLambda": self.samples_per_lambda, "v": speed}

    def repeat_length(self) -> float:
        """Distance (m) after which every harmonic has advanced by the same phase: 2 pi / dOmega."""
        dom = (2 * math.pi / self.lambda_min - 2 * math.pi / self.lambda_max) / self.n_harmonics
        return 2 * math.pi / dom


@dataclass
class CosimResult:
    """Results of :func:`cosimulate`: one structured array per instance ('time' in s, then the
    recorded outputs, SI units), plus what the system was."""
    vehicles: list[np.ndarray]
    bridge: np.ndarray | None
    tracks: list[np.ndarray]
    info: dict = field(default_factory=dict)

    @property
    def time(self) -> np.ndarray:
        return self.vehicles[0]["time"]


def vehicle_name(k: int) -> str:
    """Instance name of vehicle k (0-based): vehicle01..vehicle16 (never a prefix of another name)."""
    return f"vehicle{k + 1:02d}"


def track_name(k: int) -> str:
    return f"track{k + 1:02d}"


#: outputs recorded by default
VEHICLE_RECORD = ([f"q[{i}]" for i in range(1, 24)] + [f"qdd[{i}]" for i in (19, 20, 21, 22, 23)]
                  + [f"wheelset[{j}].{s}" for j in WHEELSETS
                     for s in ("x", "P_1", "P_2", "P_h1", "P_h2", "F_y1", "F_y2", "railFy", "railFz")]
                  + ["minWheelLoad", "maxFlangeForce"])
#: the bridge's midspan outputs (deflections and accelerations, both directions)
BRIDGE_RECORD = ["midspan.z", "midspan.az", "midspan.y", "midspan.ay"]
TRACK_RECORD = [f"wheelset[{j}].rail.{c}" for j in WHEELSETS for c in RAIL]


def wheelset_offsets(vehicle_start_values: Mapping[str, float] | None = None) -> np.ndarray:
    """Positions of wheelsets 1..4 relative to the body centre, m: +a+c, +a-c, -a+c, -a-c."""
    sv = start_values_of("RailVehicle")
    sv.update(vehicle_start_values or {})
    a, c = float(sv["a"]), float(sv["c"])
    return np.array([a + c, a - c, -a + c, -a - c])


def truck_centre_offset(vehicle_start_values: Mapping[str, float] | None = None) -> float:
    """Distance of the truck centres from the body centre, m (a, from the wheelset offsets)."""
    off = wheelset_offsets(vehicle_start_values)
    return float(off[0] + off[1]) / 2


def start_values_of(model: str) -> dict[str, float]:
    """Start values of the parameters and inputs of the built FMU `model` (SI)."""
    return start_values(fmu_path(model))


def build_system(n_vehicles: int = 1, speed: float = 250.0 / KMH, *, bridge: Mapping[str, float] | bool | None = None,
                 track: TrackSpec | ProfileComponent | str | None = None, lead_in: float = 10.0,
                 spacing: float = VEHICLE_SPACING, vehicle_start_values: Mapping[str, float] | None = None,
                 fmu_dir: Path | str | None = None) -> tuple[list, list[Connection], dict]:
    """Components and connections of a train of `n_vehicles` at `speed` (m/s) on a bridge (a dict
    of Bridge FMU parameters, or True for its defaults), on a track (TrackSpec, "low"/"high", or
    a ProfileComponent), or both (the bridge then drives the track's base inputs). The first
    wheelset starts `lead_in` m before the bridge's left support (x = 0); vehicle k's body
    centre at x_0 = -lead_in - (a + c) - k * spacing. Returns (components, connections, info)."""
    positive_int("n_vehicles", n_vehicles)
    non_negative("speed", speed, "m/s")
    finite("lead_in", lead_in, "m")
    positive("spacing", spacing, "m")
    if bridge is None and track is None:
        raise CouplingError("nothing to couple the vehicles to: give a bridge, a track, or both")
    n_loads = n_vehicles * N_WHEELSETS
    if bridge is not None and bridge is not False and n_loads > MAX_LOADS:
        raise CouplingError(f"{n_vehicles} vehicles have {n_loads} wheelsets, but the Bridge FMU takes at most "
                            f"{MAX_LOADS} loads ({MAX_LOADS // N_WHEELSETS} vehicles)")
    if isinstance(track, str):
        track = TrackSpec(spectrum=track)

    def path(model: str) -> Path:
        return Path(fmu_dir) / f"{model}.fmu" if fmu_dir is not None else fmu_path(model)

    vsv = dict(vehicle_start_values or {})
    for key in ("v", "x_0"):
        if key in vsv:
            raise ValueError(f"vehicle_start_values: {key} is set by the co-simulation (speed, lead_in, spacing)")
    offsets = wheelset_offsets(vsv)
    components: list = []
    connections: list[Connection] = []
    info: dict = dict(n_vehicles=n_vehicles, speed=speed, lead_in=lead_in, spacing=spacing,
                      wheelset_offsets=offsets.tolist())
    x0 = [-lead_in - offsets[0] - k * spacing for k in range(n_vehicles)]
    info["x_0"] = x0
    has_bridge = bridge is not None and bridge is not False
    if has_bridge:
        bsv = {} if bridge is True else dict(bridge)
        if "v" in bsv:
            raise ValueError("bridge: v is set by the co-simulation (the train's speed)")
        bsv["v"] = speed
        components.append(FMUComponent("bridge", path("Bridge"), bsv))
        info["bridge"] = {**start_values_of("Bridge"), **bsv}
        info["bridge"].pop("time", None)
    tracks = []
    if track is not None:
        for k in range(n_vehicles):
            if isinstance(track, ProfileComponent):
                t = track.clone(track_name(k), speed)
            elif isinstance(track, TrackSpec):
                t = FMUComponent(track_name(k), path("Track"), track.start_values(speed))
            else:
                raise ValueError(f"track = {track!r}: give a TrackSpec, 'low', 'high', 'none' or a ProfileComponent")
            tracks.append(t)
        components += tracks
        info["track"] = track.__dict__.copy() if isinstance(track, TrackSpec) else {"profile": track.source}
    for k in range(n_vehicles):
        vn = vehicle_name(k)
        components.append(FMUComponent(vn, path("RailVehicle"), {**vsv, "v": speed, "x_0": x0[k]}))
        for j in WHEELSETS:
            w = f"wheelset[{j}]"
            load = f"load[{N_WHEELSETS * k + j}]"
            if has_bridge:
                connections += [Connection(f"{vn}.{w}.x", f"bridge.{load}.x"),
                                Connection(f"{vn}.{w}.railFz", f"bridge.{load}.Fz"),
                                Connection(f"{vn}.{w}.railFy", f"bridge.{load}.Fy")]
            if tracks:
                tn = track_name(k)
                connections.append(Connection(f"{vn}.{w}.x", f"{tn}.{w}.x"))
                connections += [Connection(f"{tn}.{w}.rail.{c}", f"{vn}.{w}.rail.{c}") for c in RAIL]
                if has_bridge:
                    connections += [Connection(f"bridge.{load}.{c}", f"{tn}.{w}.base.{c}") for c in RAIL]
            else:
                connections += [Connection(f"bridge.{load}.{c}", f"{vn}.{w}.rail.{c}") for c in RAIL]
    return components, connections, info


def bridge_passage(info: Mapping, duration: float) -> list[tuple[float, float]]:
    """(entry, exit) times (s) of each vehicle on the bridge, from its first wheelset reaching
    x = 0 to its last leaving x = L; inf when it never does."""
    v, L = info["speed"], float(info["bridge"]["L"])
    out = []
    for x0 in info["x_0"]:
        front, rear = x0 + info["wheelset_offsets"][0], x0 + info["wheelset_offsets"][-1]
        if v <= 0:
            on = front >= 0 and rear <= L
            out.append((0.0, math.inf) if on else (math.inf, math.inf))
            continue
        out.append((max(0.0, -front / v), max(0.0, (L - rear) / v)))
    return out


#: what a Jacobi run on a bridge misleads about (measured in the README, "Coupling schemes")
JACOBI_SPAN_WARNING = ("jacobi on a bridge: where a wheelset enters or leaves the span the rail's slope jumps, and "
                       "the wheel-rail forces (railFz, P_1, P_2) step with it (by up to a few kN); Jacobi passes "
                       "that step on one communication step late, so the forces' largest error there does not fall "
                       "with H. The deck's response converges; for the wheel-rail forces use method 'gauss-seidel' "
                       "or 'strong'")


def span_events(info: Mapping) -> list[float]:
    """The instants (s, from 0) at which a wheelset enters (x = 0) or leaves (x = L) the span:
    the rail's slope under it jumps there, and the wheel-rail forces step."""
    v, L = info["speed"], float(info["bridge"]["L"])
    if v == 0:
        return []
    xs = [x0 + o for x0 in info["x_0"] for o in info["wheelset_offsets"]]
    return sorted({t for x in xs for t in ((0.0 - x) / v, (L - x) / v) if t > 0})


def default_duration(info: Mapping, tail: float = 1.0) -> float:
    """Time (s) until the last wheelset has left the bridge, plus `tail` s of free vibration."""
    passage = bridge_passage(info, math.inf)
    end = max(e for _, e in passage)
    if not math.isfinite(end):
        raise CouplingError("the train never leaves the bridge (speed 0?): give the duration")
    return end + tail


def check_bridge_reached(info: Mapping, duration: float) -> None:
    """Warn for each vehicle that never reaches the bridge within `duration` s; raise
    CouplingError when none does (the bridge's results would be silently zero)."""
    passage = bridge_passage(info, duration)
    # on the span at some time in (0, duration): arrives before its end, leaves after its start
    never = [k for k, (entry, exit_) in enumerate(passage) if not (entry < duration and exit_ > 0.0)]
    for k in never:
        entry = passage[k][0]
        if math.isfinite(entry) and entry < duration:
            warnings.warn(f"{vehicle_name(k)} never reaches the bridge within the {duration:g} s simulated: it is past "
                          "the span from the start (a negative lead_in)", CouplingWarning, stacklevel=3)
            continue
        when = f"at t = {entry:.3f} s" if math.isfinite(entry) else "never (speed 0)"
        warnings.warn(f"{vehicle_name(k)} never reaches the bridge within the {duration:g} s simulated: its first "
                      f"wheelset arrives {when}", CouplingWarning, stacklevel=3)
    if len(never) == len(passage):
        raise CouplingError(f"no vehicle reaches the bridge within the {duration:g} s simulated "
                            f"(lead_in = {info['lead_in']:g} m at {info['speed'] * KMH:g} km/h): the bridge "
                            "would carry no load; lengthen the duration or change lead_in")


def cosimulate(n_vehicles: int = 1, speed_kmh: float = 250.0, duration: float | None = None, *,
               bridge: Mapping[str, float] | bool | None = None, track: TrackSpec | ProfileComponent | str | None = None,
               H: float = 1e-3, method: str = "gauss-seidel", lead_in: float = 10.0, spacing: float = VEHICLE_SPACING,
               vehicle_start_values: Mapping[str, float] | None = None, record_every: int = 1,
               vehicle_record: Sequence[str] | None = None, bridge_record: Sequence[str] | None = None,
               track_record: Sequence[str] | None = None, fmu_dir: Path | str | None = None,
               progress: bool = False, strong: StrongCoupling | None = None, loop: str = "auto") -> CosimResult:
    """Run a train of `n_vehicles` RailVehicle FMUs at `speed_kmh` (km/h) on a bridge and/or an
    irregular track (see build_system) with communication step H (s), Gauss-Seidel, Jacobi or
    strong coupling (method "strong", options `strong`; its cost in info["strong"]).

    duration: simulated time, s (default with a bridge: until the last wheelset has left it, plus
    1 s; required otherwise). record_every: keep every n-th step. *_record: outputs to keep
    (defaults VEHICLE_RECORD, BRIDGE_RECORD plus each used load's z, TRACK_RECORD). loop: the
    master's loop, "auto" (the compiled one where it can run the system), "compiled" or
    "python" (Master; the results are bit-identical); the one used is info["loop"].

    Example (the bench's scaling figure): ``cosimulate(8, 250.0, 2.0, bridge=True)``.
    Raises CouplingError/ValueError for a system that cannot be right, warns (CouplingWarning)
    for one that is probably not meant, SimulationError when an FMU fails (its ``partial``: the
    CosimResult of the steps finished before, for the caller to keep)."""
    speed = speed_kmh_value("speed_kmh", speed_kmh) / KMH
    components, connections, info = build_system(n_vehicles, speed, bridge=bridge, track=track, lead_in=lead_in,
                                                 spacing=spacing, vehicle_start_values=vehicle_start_values,
                                                 fmu_dir=fmu_dir)
    has_bridge = "bridge" in info
    if duration is None:
        if not has_bridge:
            raise ValueError("duration: give the simulated time (s) for a run without a bridge")
        duration = default_duration(info)
    positive("duration", duration, "s")
    if has_bridge:
        check_bridge_reached(info, duration)
        if method == "jacobi":
            warnings.warn(JACOBI_SPAN_WARNING, CouplingWarning, stacklevel=2)
    record: dict[str, list[str]] = {}
    n_tracks = 0
    for c in components:
        if c.name.startswith("vehicle"):
            record[c.name] = list(vehicle_record or VEHICLE_RECORD)
        elif c.name == "bridge":
            loads = [f"load[{i}].z" for i in range(1, N_WHEELSETS * n_vehicles + 1)]
            record[c.name] = list(bridge_record or (BRIDGE_RECORD + loads))
        else:
            record[c.name] = list(track_record or TRACK_RECORD)
            n_tracks += 1
    if method == "strong" and has_bridge:
        # split the steps at the span's entries and exits (unless the caller gave breaks)
        strong = strong or StrongCoupling()
        if not len(strong.breaks):
            strong = dataclasses.replace(strong, breaks=tuple(span_events(info)))
    master = Master(components, connections, H=H, method=method, record=record, strong=strong, loop=loop)
    bar = None
    if progress:
        from tqdm import tqdm        # optional display, imported only when a bar is shown
        bar = tqdm(total=duration, unit="s sim", leave=False, bar_format="{l_bar}{bar}| {n:.2f}/{total:.2f} s")

    def show(t: float) -> None:
        if int(round(t / H)) % 100 == 0:
            bar.n = min(t, duration)
            bar.refresh()
    info.update(H=H, method=method, duration=duration, record_every=record_every)

    def result(res: Mapping[str, np.ndarray]) -> CosimResult:
        info["loop"] = master.loop_used
        if master.strong is not None:
            info["strong"] = master.strong.stats.__dict__.copy()
        if has_bridge:
            info["passage"] = bridge_passage(info, duration)
        return CosimResult(vehicles=[res[vehicle_name(k)] for k in range(n_vehicles)],
                           bridge=res.get("bridge"), tracks=[res[track_name(k)] for k in range(n_tracks)], info=info)
    try:
        res = master.run(duration, record_every=record_every, step_finished=show if bar is not None else None)
    except SimulationError as exc:
        # the steps finished before the failure, as a result of their own (info["duration"]
        # still the one asked for; their last time says how far the run got)
        if isinstance(exc.partial, Mapping):
            exc.partial = result(exc.partial)
        raise
    finally:
        if bar is not None:
            bar.close()
    return result(res)

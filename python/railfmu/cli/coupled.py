"""``python -m railfmu bridge | track | ssp``: the coupled runs from the command line, each a thin
layer of argument parsing over railfmu.cosim and railfmu.analyses.bridge / assessment.

Speeds are km/h on the command line (labelled); everything written to files is SI, except the
figures, whose axes say their units."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from ..analyses.assessment import DECK_LIMIT_BALLASTED, curve_safety, resonance_speeds, track_summary, wheel_safety
from ..analyses.bridge import acceleration_cutoff, bridge_summary, deck_frequencies, resonance_curve
from ..core.fmu import model_parameter
from ..core.results import write_csv
from ..core.units import KMH
from ..core.validation import speed_grid
from ..cosim.components import ProfileComponent
from ..cosim.ssp import write_ssp
from ..cosim.trains import VEHICLE_SPACING, TrackSpec, cosimulate, truck_centre_offset, vehicle_name
from ..plots import plot_bridge, plot_resonance, plot_track, plot_wheels
from .common import UsageError, parse_set, print_safety

#: bridge span of the coupled commands, m
DEFAULT_SPAN = 25.0


def parse_speeds(text: str) -> list[float]:
    """'150:350:10' -> 150, 160, ..., 350 (km/h, both ends included)."""
    parts = text.split(":")
    try:
        lo, hi, step = (float(p) for p in parts)
    except ValueError:
        raise UsageError(f"--speeds {text!r}: expected FROM:TO:STEP in km/h, e.g. 150:350:10") from None
    if not (0 < lo <= hi and step > 0):
        raise UsageError(f"--speeds {text!r}: need 0 < FROM <= TO and STEP > 0")
    return speed_grid(lo, hi, step, include_end=False)


def _track_arg(args: argparse.Namespace, speed: float):
    if getattr(args, "profile", None):
        return ProfileComponent.from_csv(args.profile, speed=speed)
    if args.track in (None, "none"):
        return None
    return TrackSpec(spectrum=args.track, seed=args.seed)


def _bridge_params(args) -> dict:
    p = parse_set(args.set_bridge, "--set-bridge")
    if "L" in p:
        raise UsageError("--set-bridge L=...: give the span with --span")
    p["L"] = args.span
    return p


def _warn_rail_damper_with_held_inputs(vsv: dict, H: float) -> None:
    """A rail damper (c_r > 0) meets rail inputs held over H > h with a spurious force spike at
    each communication point (docs/model.md, "Lateral rail compliance")."""
    h = model_parameter("h", vsv)
    if model_parameter("c_r", vsv) > 0 and model_parameter("k_r", vsv) > 0 and H > h * (1 + 1e-9):
        print(f"warning: c_r > 0 with --H {H:g} s > h = {h:g} s: the rail inputs are held over each communication "
              "step, and the rail damper meets their jumps with spurious flange-force spikes; use --H equal to h",
              file=sys.stderr)


def cmd_bridge(args: argparse.Namespace) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    bp = _bridge_params(args)
    freqs = deck_frequencies(bp)
    f_cut = acceleration_cutoff(freqs)
    vsv = parse_set(args.set)
    _warn_rail_damper_with_held_inputs(vsv, args.H)
    common = dict(H=args.H, method=args.method, lead_in=args.lead_in, vehicle_start_values=vsv)
    if args.speeds:
        speeds = parse_speeds(args.speeds)

        def show(row) -> None:
            print(f"{row[0]:6.0f} km/h  peak acceleration {row[1]:6.3f} m/s²  peak deflection {row[2] * 1e3:6.3f} mm")
        arr = resonance_curve(args.vehicles, speeds, args.duration, bridge=bp, track_at=lambda v: _track_arg(args, v),
                              flange_angle=args.flange_angle, flange_mu=args.flange_mu, on_speed=show, **common)
        csv = write_csv(arr, out / "resonance.csv")
        rs = resonance_speeds(freqs[0], VEHICLE_SPACING, speeds[0] / KMH, speeds[-1] / KMH)
        fig = plot_resonance(arr["speed_kmh"], arr["peak_acceleration"], rs, out / "resonance.png",
                             f"{args.vehicles} vehicles on a {args.span:g} m span, n0 = {freqs[0]:.2f} Hz")
        k = int(np.argmax(arr["peak_acceleration"]))
        summary = dict(n0_hz=float(freqs[0]), speeds_kmh=arr["speed_kmh"].tolist(),
                       peak_acceleration_ms2=arr["peak_acceleration"].tolist(),
                       largest=dict(speed_kmh=float(arr["speed_kmh"][k]), acceleration_ms2=float(arr["peak_acceleration"][k])),
                       resonance_speeds_kmh={str(i): v * KMH for i, v in rs}, deck_limit_ms2=DECK_LIMIT_BALLASTED,
                       safety=curve_safety(arr, vsv, args.flange_angle, args.flange_mu))
        (out / "resonance.json").write_text(json.dumps(summary, indent=2))
        print(f"n0 = {freqs[0]:.3f} Hz; resonance speeds n0*{VEHICLE_SPACING:g} m/i: "
              + ", ".join(f"{v * KMH:.0f} km/h (i={i})" for i, v in rs))
        print(f"largest peak acceleration {summary['largest']['acceleration_ms2']:.3f} m/s² at "
              f"{summary['largest']['speed_kmh']:g} km/h (limit {DECK_LIMIT_BALLASTED} m/s²)")
        print_safety(summary["safety"])
        print(f"wrote {csv}, {fig}, {out / 'resonance.json'}")
        return 0
    track = _track_arg(args, args.speed / KMH)
    r = cosimulate(args.vehicles, args.speed, args.duration, bridge=bp, track=track, **common, progress=args.progress)
    sm = bridge_summary(r, f_cut, args.flange_angle, args.flange_mu)
    sm["safety"] = wheel_safety(r.vehicles, vsv, args.flange_angle, args.flange_mu)
    sm.update(n0_hz=float(freqs[0]), vehicles=args.vehicles, span_m=args.span,
              acceleration_low_pass_hz=f_cut, duration_s=r.info["duration"], H_s=args.H, method=args.method)
    write_csv(r.bridge, out / "bridge.csv")
    for k, veh in enumerate(r.vehicles):
        write_csv(veh, out / f"{vehicle_name(k)}.csv")
    title = f"{args.vehicles} vehicles at {args.speed:g} km/h on a {args.span:g} m span (n0 = {freqs[0]:.2f} Hz)"
    f1 = plot_bridge(r, out / "bridge_response.png", f_cut, title)
    f2 = plot_wheels(r, out / "wheel_loads.png", sm["nadal_limit"], title)
    (out / "summary.json").write_text(json.dumps(sm, indent=2))
    print(f"bridge   L = {args.span:g} m, n0 = {freqs[0]:.3f} Hz; {args.vehicles} vehicles at {args.speed:g} km/h, "
          f"{r.info['duration']:.2f} s simulated, H = {args.H * 1e3:g} ms ({args.method})")
    print(f"midspan  max deflection {sm['max_deflection_m'] * 1e3:.3f} mm, max |acceleration| "
          f"{sm['max_deck_acceleration_ms2']:.3f} m/s² (ballasted-deck limit {DECK_LIMIT_BALLASTED} m/s²: "
          f"{'exceeded' if sm['max_deck_acceleration_ms2'] > DECK_LIMIT_BALLASTED else 'met'})")
    print(f"wheels   Q from {sm['min_wheel_load_N'] / 1e3:.1f} to {sm['max_wheel_load_N'] / 1e3:.1f} kN; max 2 m mean "
          f"of Y/Q {sm['max_YQ_2m_mean']:.3f} (0.8)")
    print_safety(sm["safety"])
    print(f"wrote {out / 'bridge.csv'}, vehicle*.csv, {f1}, {f2}, {out / 'summary.json'}")
    return 0


# ---------------------------------------------------------------------------------- track ----

def cmd_track(args: argparse.Namespace) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    speed = args.speed / KMH
    track = _track_arg(args, speed)
    if track is None:
        raise UsageError("--track none without --profile: nothing to run on")
    vsv = parse_set(args.set)
    _warn_rail_damper_with_held_inputs(vsv, args.H)
    bridge = _bridge_params(args) if args.bridge else None
    r = cosimulate(args.vehicles, args.speed, args.duration, track=track, bridge=bridge, H=args.H,
                   method=args.method, lead_in=args.lead_in, vehicle_start_values=vsv, progress=args.progress)
    a = truck_centre_offset(vsv)
    sm = track_summary(r, args.settle, a)
    sm["safety"] = wheel_safety(r.vehicles, vsv)
    sm.update(speed_kmh=args.speed, duration_s=args.duration, H_s=args.H, method=args.method,
              track=(args.profile or f"{args.track} disturbance, seed {args.seed}"),
              sperling_note="weighting B(f) of docs/references.md, marked 'verify' there")
    for k, veh in enumerate(r.vehicles):
        write_csv(veh, out / f"{vehicle_name(k)}.csv")
    if r.tracks:
        write_csv(r.tracks[0], out / "rail_vehicle01.csv")
    fig = plot_track(r, out / "body_accelerations.png", a, f"{args.speed:g} km/h, {sm['track']}")
    (out / "summary.json").write_text(json.dumps(sm, indent=2))
    print(f"track    {sm['track']}; {args.vehicles} vehicle(s) at {args.speed:g} km/h, {args.duration:g} s "
          f"(ride indices after {args.settle:g} s)")
    for v in sm["vehicles"]:
        print(f"vehicle {v['vehicle']:2d}  Sperling Wz lateral {v['Wz_lateral']:.2f}, vertical {v['Wz_vertical']:.2f}"
              f"  (max body acceleration lateral {v['max_abs_body_lateral_acc']:.3f}, vertical "
              f"{v['max_abs_body_vertical_acc']:.3f} m/s²)  max Y/Q {v['max_YQ']:.3f}")
    print_safety(sm["safety"])
    print(f"wrote vehicle*.csv, {fig}, {out / 'summary.json'}")
    return 0


# ------------------------------------------------------------------------------------ ssp ----

def _refuse_idle_ssp_options(args: argparse.Namespace) -> None:
    """The ssp command writes a file for a fixed-step Jacobi master: refuse the options that would
    change nothing in it, rather than ignore them."""
    if args.method is not None:
        raise UsageError("ssp --method: the SSP is written for a fixed-step Jacobi master, the scheme of fmpy's "
                         "and libcosim's masters; --method chooses the master of bridge and track")
    if args.progress:
        raise UsageError("ssp --progress: writing the SSP runs nothing to show the progress of")
    if args.no_bridge:
        for flag, given in (("--span", args.span is not None), ("--set-bridge", bool(args.set_bridge))):
            if given:
                raise UsageError(f"ssp {flag}: there is no bridge (--no-bridge)")
    if args.track in (None, "none") and args.seed is not None:
        raise UsageError("ssp --seed: there is no irregular track (give --track low or high)")


def cmd_ssp(args: argparse.Namespace) -> int:
    _refuse_idle_ssp_options(args)
    if args.span is None:
        args.span = DEFAULT_SPAN
    seed = 1 if args.seed is None else args.seed
    track = None if args.track in (None, "none") else TrackSpec(spectrum=args.track, seed=seed)
    bridge = _bridge_params(args) if not args.no_bridge else None
    p = write_ssp(args.out, args.vehicles, args.speed, args.duration, bridge=bridge, track=track,
                  lead_in=args.lead_in, vehicle_start_values=parse_set(args.set), H=args.H)
    print(f"wrote {p}: {args.vehicles} vehicle(s) at {args.speed:g} km/h"
          f"{'' if bridge is None else f' on a {args.span:g} m bridge'}{'' if track is None else f', {args.track} track'}"
          f", for a fixed-step Jacobi master with H = {args.H:g} s")
    print("run it with fmpy (railfmu.ssp.parameter_set for its bindings), libcosim or OMSimulator: see README.md, SSP")
    return 0


# ------------------------------------------------------------------------------- parsers ----

def _common(p: argparse.ArgumentParser, vehicles: int, runs: bool = True) -> None:
    """Options of the coupled commands; runs=False for ssp, which writes a file and runs nothing:
    its --method and --progress are parsed only to be refused with a reason (cmd_ssp), and
    --span/--seed default to None so that cmd_ssp can tell whether they were given."""
    p.add_argument("--vehicles", type=int, default=vehicles, help=f"vehicles in the train (default {vehicles}; 16 at most on a bridge)")
    p.add_argument("--lead-in", type=float, default=10.0, help="distance of the first wheelset before the bridge / track origin at t = 0 [m]")
    p.add_argument("--H", type=float, default=1e-3, help="communication step [s] (default 0.001)")
    if runs:
        p.add_argument("--method", choices=("gauss-seidel", "jacobi"), default="gauss-seidel")
    else:
        p.add_argument("--method", default=None, help=argparse.SUPPRESS)
    p.add_argument("--set", action="append", metavar="NAME=VALUE", help="vehicle parameter or start value, SI units")
    p.add_argument("--set-bridge", action="append", metavar="NAME=VALUE", help="Bridge parameter (EI_z, EI_y, m, zeta, nModes), SI units")
    p.add_argument("--span", type=float, default=DEFAULT_SPAN if runs else None,
                   help=f"bridge span [m] (default {DEFAULT_SPAN:g})")
    p.add_argument("--seed", type=int, default=1 if runs else None, help="seed of the track irregularities (default 1)")
    p.add_argument("--progress", action="store_true", help="show a progress bar" if runs else argparse.SUPPRESS)


def add_cosim_commands(sub) -> None:
    """Register the bridge, track and ssp subcommands on build_parser's subparsers."""
    b = sub.add_parser("bridge", help="a train crossing a simply supported bridge")
    b.add_argument("--speed", type=float, default=250.0, help="train speed [km/h] (default 250)")
    b.add_argument("--speeds", metavar="FROM:TO:STEP", help="resonance curve over these speeds [km/h], e.g. 150:350:10")
    b.add_argument("--duration", type=float, default=None, help="simulated time [s] (default: until the train has left the bridge, + 1 s)")
    b.add_argument("--track", choices=("none", "low", "high"), default="none", help="irregular track on the bridge")
    b.add_argument("--profile", help="measured track profile CSV (columns s, alignment, level[, crossLevel])")
    b.add_argument("--flange-angle", type=float, default=70.0, help="flange angle for the Nadal limit [deg]")
    b.add_argument("--flange-mu", type=float, default=0.36, help="flange friction coefficient for the Nadal limit")
    b.add_argument("--out", default="bridge_run", help="output directory")
    _common(b, 8)
    b.set_defaults(func=cmd_bridge)

    t = sub.add_parser("track", help="a train on an irregular track (German high-speed spectra or a CSV profile)")
    t.add_argument("--speed", type=float, default=250.0, help="train speed [km/h] (default 250)")
    t.add_argument("--duration", type=float, default=10.0, help="simulated time [s] (default 10)")
    t.add_argument("--track", choices=("none", "low", "high"), default="low", help="disturbance level (default low)")
    t.add_argument("--profile", help="measured track profile CSV (columns s, alignment, level[, crossLevel]) instead of a spectrum")
    t.add_argument("--settle", type=float, default=2.0, help="start-up time left out of the ride indices [s]")
    t.add_argument("--bridge", action="store_true", help="put a bridge under the track (see --span, --set-bridge)")
    t.add_argument("--out", default="track_run", help="output directory")
    _common(t, 1)
    t.set_defaults(func=cmd_track)

    s = sub.add_parser("ssp", help="write the coupled system as an SSP 1.0 file for a fixed-step Jacobi master "
                                   "(fmpy and libcosim run it; it carries OMSimulator's annotation too)")
    s.add_argument("--out", required=True, help="the .ssp file to write")
    s.add_argument("--speed", type=float, default=250.0, help="train speed [km/h] (default 250)")
    s.add_argument("--duration", type=float, default=None,
                   help="stop time of the default experiment [s], rounded to whole steps H (default: until the "
                        "train has left the bridge, + 1 s; 10 s without a bridge)")
    s.add_argument("--track", choices=("none", "low", "high"), default="none", help="irregular track")
    s.add_argument("--no-bridge", action="store_true", help="leave the bridge out (then give --track)")
    _common(s, 1, runs=False)
    s.set_defaults(func=cmd_ssp)

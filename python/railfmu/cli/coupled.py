"""``python -m railfmu bridge | track | ssp``: the coupled runs from the command line, each a thin
layer of argument parsing over railfmu.cosim and railfmu.analyses.bridge / assessment.

Speeds are km/h on the command line (labelled); everything written to files is SI, except the
figures, whose axes say their units."""
from __future__ import annotations

import argparse
import math
import signal
import sys
from pathlib import Path

from ..analyses.assessment import (DECK_LIMIT_SOURCE, DECK_LIMITS, curve_safety, track_summary, wheel_safety,
                                   yq_text)
from ..analyses.bridge import (CrossingLog, acceleration_cutoff, bridge_summary, crossing_settings, deck_frequencies,
                               refined_resonance_curve)
from ..analyses.resume import SettingsMismatch, file_digest
from ..core.errors import SimulationError
from ..core.fmu import model_parameter
from ..core.results import write_csv
from ..core.units import KMH
from ..cosim.components import ProfileComponent
from ..cosim.compiled import check_loop
from ..cosim.master import Master
from ..cosim.ssp import write_ssp
from ..cosim.trains import VEHICLE_SPACING, CosimResult, TrackSpec, cosimulate, truck_centre_offset, vehicle_name
from ..plots import plot_bridge, plot_resonance, plot_track, plot_wheels
from .common import (SPEED_IS_AN_OPTION, Terminated, UsageError, add_progress, add_seeds, add_speed_range, json_text, non_negative,
                     one_seed, output_dir, output_file, parse_set, print_safety, progress_on, set_text, speed_kmh,
                     speed_range)

#: bridge span of the coupled commands, m
DEFAULT_SPAN = 25.0


def _track_arg(args: argparse.Namespace, speed: float):
    """The track of bridge and track: a profile (--profile), a spectrum (--track, --seed) or none;
    --track low/high and --profile together are refused (the profile would replace the spectrum)."""
    if getattr(args, "profile", None):
        if args.track in ("low", "high"):
            raise UsageError(f"--track {args.track} and --profile: the profile replaces the spectrum, give one")
        if args.seeds is not None:
            raise UsageError("--seed with --profile: a measured profile has no seed")
        return ProfileComponent.from_csv(args.profile, speed=speed)
    if args.track in (None, "none"):
        if args.seeds is not None:
            raise UsageError("--seed: there is no irregular track (give --track low or high)")
        return None
    seed = one_seed(args)
    return TrackSpec(spectrum=args.track, seed=1 if seed is None else seed)


def _vehicle_params(args: argparse.Namespace) -> dict:
    return parse_set(args.set, reserved=SPEED_IS_AN_OPTION)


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


def _write_records(r: CosimResult, out: Path) -> list[Path]:
    """The records of a co-simulation as CSV files in `out`: bridge.csv (with a bridge),
    vehicleNN.csv per vehicle, rail_vehicle01.csv (the first vehicle's track, with one)."""
    files = []
    if r.bridge is not None:
        files.append(write_csv(r.bridge, out / "bridge.csv"))
    for k, veh in enumerate(r.vehicles):
        files.append(write_csv(veh, out / f"{vehicle_name(k)}.csv"))
    if r.tracks:
        files.append(write_csv(r.tracks[0], out / "rail_vehicle01.csv"))
    return files


def _cosimulate_keeping(out: Path, *args, **kwargs) -> CosimResult:
    """cosimulate(*args, **kwargs); when it fails partway, the steps finished before are written
    to `out` (as _write_records) and said so on stderr, then the failure goes on to the caller."""
    try:
        return cosimulate(*args, **kwargs)
    except SimulationError as exc:
        part = exc.partial
        if isinstance(part, CosimResult) and len(part.time) > 1:
            files = _write_records(part, out)
            print(f"kept the {part.time[-1]:g} s computed before the failure (of {part.info['duration']:g} s) in "
                  + ", ".join(str(f) for f in files), file=sys.stderr)
        raise


#: the options behind each setting a resonance curve's crossings are kept with (crossing_settings)
CROSSING_SETTING_FLAGS = {"n_vehicles": "--vehicles", "duration_s": "--duration", "bridge": "--span/--set-bridge",
                          "track": "--track/--seed/--profile", "flange_angle_deg": "--flange-angle",
                          "flange_mu": "--flange-mu", "H_s": "--H", "method": "--method", "lead_in_m": "--lead-in",
                          "loop": "--loop", "vehicle_start_values": "--set",
                          "fmu_sha256": "the FMUs (rebuilt since)", "spacing_m": "the vehicle spacing"}


def _track_text(args: argparse.Namespace) -> str:
    """The track of a resonance curve's crossings, named wholly: a profile by its file and sha256."""
    if getattr(args, "profile", None):
        return f"profile {Path(args.profile).resolve()} sha256 {file_digest(args.profile)}"
    if args.track in ("low", "high"):
        seed = one_seed(args)
        return f"{args.track} disturbance, seed {1 if seed is None else seed}"     # as _track_arg runs it
    return "none"


def _crossing_log(args: argparse.Namespace, out: Path, bp: dict, vsv: dict, common: dict) -> CrossingLog:
    """The crossings kept in --out (CrossingLog); UsageError naming the options whose values differ
    from those the kept crossings were run with."""
    settings = crossing_settings(args.vehicles, args.duration, bridge=bp, track=_track_text(args),
                                 flange_angle=args.flange_angle, flange_mu=args.flange_mu, **common)
    try:
        return CrossingLog(out, settings)
    except SettingsMismatch as exc:
        if not exc.differences:
            raise UsageError(f"--out {out}: {exc}") from None
        raise UsageError(f"--out {out} holds the crossings of a resonance curve run with other settings ("
                         + "; ".join(f"{CROSSING_SETTING_FLAGS.get(k, k)}: {a!r} there, {b!r} now"
                                     for k, (a, b) in exc.differences.items())
                         + "): give another --out, or remove that folder to start again") from None


def cmd_bridge(args: argparse.Namespace) -> int:
    speeds = speed_range(args)
    if speeds is not None and args.speed is not None:
        raise UsageError("--speed and a speed range (--speeds or --from/--to): give one")
    if speeds is None and args.refine != 1.0:
        raise UsageError("--refine without a speed range: there is no resonance curve to refine")
    speed = 250.0 if args.speed is None else args.speed
    check_loop(args.loop, args.method)        # refused before any crossing runs
    bp = _bridge_params(args)
    freqs = deck_frequencies(bp)
    f_cut = acceleration_cutoff(freqs)
    vsv = _vehicle_params(args)
    track_at = (lambda v: _track_arg(args, v))
    track_at(speed / KMH)                    # refuse a bad --track / --profile / --seed before computing
    _warn_rail_damper_with_held_inputs(vsv, args.H)
    common = dict(H=args.H, method=args.method, lead_in=args.lead_in, vehicle_start_values=vsv, loop=args.loop)
    settings = dict(set=vsv, set_bridge=bp, H_s=args.H, method=args.method, lead_in_m=args.lead_in,
                    track=args.profile or (f"{args.track} disturbance, seed {one_seed(args) or 1}"
                                           if args.track in ("low", "high") else "none"))
    shown = "; ".join(x for x in (set_text(vsv), set_text({k: v for k, v in bp.items() if k != "L"})) if x)
    limit = DECK_LIMITS[args.deck]
    with output_dir(args.out) as out:
        if speeds is not None:
            log = _crossing_log(args, out, bp, vsv, common)     # the crossings a rerun reuses, or refused

            def show(row) -> None:
                log.append(row)                      # kept at once: an interruption keeps it
                print(f"{row[0]:6.1f} km/h  peak acceleration {row[1]:6.3f} m/s²  peak deflection "
                      f"{row[2] * 1e3:6.3f} mm", flush=True)
            if log.done:
                print(f"reusing the {len(log.done)} crossing(s) kept in {log.csv}", flush=True)
            try:
                curve = refined_resonance_curve(args.vehicles, speeds, args.duration, refine_kmh=args.refine,
                                                bridge=bp, track_at=track_at, flange_angle=args.flange_angle,
                                                flange_mu=args.flange_mu, on_speed=show, done=log.done, **common)
            except SimulationError as exc:
                head, _, tail = str(exc).partition("\n")
                print(f"error: {head}; the {log.count()} crossing(s) finished are kept in "
                      f"{log.csv}" + (f"\n{tail}" if tail else ""), file=sys.stderr)
                return 2
            except KeyboardInterrupt as exc:
                for sig in (signal.SIGINT, signal.SIGTERM):  # the command is ending: no further signal cuts it short
                    signal.signal(sig, signal.SIG_IGN)
                print(f"\nerror: interrupted; the {log.count()} crossing(s) finished are kept in {log.csv}: run the "
                      "same command to resume", file=sys.stderr)
                return 128 + (signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT)
            arr = curve.points
            csv = log.write_curve(arr)             # then the whole curve, sorted by speed, with its refined flag
            fig = plot_resonance(arr["speed_kmh"], arr["peak_acceleration"],
                                 [(i, v / KMH) for i, v in curve.resonance_speeds_kmh], out / "resonance.png",
                                 f"{args.vehicles} vehicles on a {args.span:g} m span, n0 = {freqs[0]:.2f} Hz, "
                                 f"s = {VEHICLE_SPACING:g} m" + (f"\n{shown}" if shown else ""),
                                 refined=curve.peaks,
                                 deck_limit=(limit, f"{args.deck} deck limit {limit:g} m/s² (EN 1990 A2.4.4.2.1, unconfirmed)"))
            big = curve.largest
            summary = dict(n0_hz=float(freqs[0]), spacing_m=curve.spacing_m, speeds_kmh=arr["speed_kmh"].tolist(),
                           peak_acceleration_ms2=arr["peak_acceleration"].tolist(), refined=arr["refined"].tolist(),
                           refine_kmh=args.refine,
                           peaks=[dict(speed_kmh=p.speed_kmh, acceleration_ms2=p.peak_acceleration,
                                       bracket_kmh=list(p.bracket_kmh), at_edge=p.at_edge) for p in curve.peaks],
                           largest=dict(speed_kmh=big.speed_kmh, acceleration_ms2=big.peak_acceleration),
                           resonance_speeds_kmh={str(i): v for i, v in curve.resonance_speeds_kmh},
                           deck=args.deck, deck_limit_ms2=limit, deck_limit_source=DECK_LIMIT_SOURCE,
                           safety=curve_safety(arr, vsv, args.flange_angle, args.flange_mu),
                           # the crossings whose Y/Q this H cannot resolve: 'nan' in resonance.csv
                           max_YQ_not_resolved_kmh=[float(v) for v, y in zip(arr["speed_kmh"], arr["max_YQ"])
                                                    if not math.isfinite(y)], **settings)
            (out / "resonance.json").write_text(json_text(summary))
            print(f"n0 = {freqs[0]:.3f} Hz; resonance speeds n0*s/i (s = {VEHICLE_SPACING:g} m): "
                  + ", ".join(f"{v:.0f} km/h (i={i})" for i, v in curve.resonance_speeds_kmh))
            for p in curve.peaks:
                edge = " (at the end of the speeds: the maximum may lie beyond)" if p.at_edge else ""
                print(f"peak {p.peak_acceleration:.3f} m/s² at {p.speed_kmh:.1f} km/h "
                      f"(within {p.bracket_kmh[0]:.1f}-{p.bracket_kmh[1]:.1f}){edge}")
            print(f"largest peak acceleration {big.peak_acceleration:.3f} m/s² at {big.speed_kmh:.1f} km/h "
                  f"({args.deck} deck limit {limit:g} m/s², unconfirmed)")
            print_safety(summary["safety"])
            print(f"crossings: {len(arr) - curve.reused} run now, {curve.reused} reused from an earlier run")
            print(f"wrote {csv}, {fig}, {out / 'resonance.json'}")
            return 0
        r = _cosimulate_keeping(out, args.vehicles, speed, args.duration, bridge=bp, track=track_at(speed / KMH),
                                **common, progress=progress_on(args))
        _write_records(r, out)                 # first: a summary that fails keeps them
        sm = bridge_summary(r, f_cut, args.flange_angle, args.flange_mu)
        sm["safety"] = wheel_safety(r.vehicles, vsv, args.flange_angle, args.flange_mu)
        if not math.isfinite(sm["max_YQ"]):        # the record cannot resolve Y/Q: none reported anywhere
            sm["safety"]["max_YQ"] = math.nan
        sm.update(deck=args.deck, deck_limit_ms2=limit, deck_limit_source=DECK_LIMIT_SOURCE)
        sm.update(n0_hz=float(freqs[0]), vehicles=args.vehicles, span_m=args.span,
                  acceleration_low_pass_hz=f_cut, duration_s=r.info["duration"], loop=r.info["loop"], **settings)
        (out / "summary.json").write_text(json_text(sm))
        title = (f"{args.vehicles} vehicles at {speed:g} km/h on a {args.span:g} m span (n0 = {freqs[0]:.2f} Hz)"
                 + (f"\n{shown}" if shown else ""))
        f1 = plot_bridge(r, out / "bridge_response.png", f_cut, title)
        f2 = plot_wheels(r, out / "wheel_loads.png", sm["nadal_limit"], title)
    print(f"bridge   L = {args.span:g} m, n0 = {freqs[0]:.3f} Hz; {args.vehicles} vehicles at {speed:g} km/h, "
          f"{r.info['duration']:.2f} s simulated, H = {args.H * 1e3:g} ms ({args.method}, {r.info['loop']} loop)"
          + (f"; {shown}" if shown else ""))
    print(f"midspan  max deflection {sm['max_deflection_m'] * 1e3:.3f} mm, max |acceleration| "
          f"{sm['max_deck_acceleration_ms2']:.3f} m/s² ({args.deck} deck limit {limit:g} m/s², unconfirmed: "
          f"{'exceeded' if sm['max_deck_acceleration_ms2'] > limit else 'met'})")
    print(f"wheels   Q from {sm['min_wheel_load_N'] / 1e3:.1f} to {sm['max_wheel_load_N'] / 1e3:.1f} kN; max 2 m mean "
          f"of Y/Q {yq_text(sm['max_YQ_2m_mean'])} (0.8)")
    print_safety(sm["safety"])
    print(f"wrote {out / 'bridge.csv'}, vehicle*.csv, {f1}, {f2}, {out / 'summary.json'}")
    return 0


# ---------------------------------------------------------------------------------- track ----

def cmd_track(args: argparse.Namespace) -> int:
    speed = args.speed / KMH
    if args.profile is None and args.track is None:
        args.track = "low"
    if args.settle >= args.duration:
        raise UsageError(f"--settle {args.settle:g} s leaves nothing of the {args.duration:g} s run (--duration) "
                         "for the ride indices")
    track = _track_arg(args, speed)
    if track is None:
        raise UsageError("--track none without --profile: nothing to run on")
    vsv = _vehicle_params(args)
    check_loop(args.loop, args.method)
    _warn_rail_damper_with_held_inputs(vsv, args.H)
    bridge = _bridge_params(args) if args.bridge else None
    with output_dir(args.out) as out:
        r = _cosimulate_keeping(out, args.vehicles, args.speed, args.duration, track=track, bridge=bridge, H=args.H,
                                method=args.method, lead_in=args.lead_in, vehicle_start_values=vsv,
                                progress=progress_on(args), loop=args.loop)
        _write_records(r, out)                 # first: a summary that fails keeps them
        a = truck_centre_offset(vsv)
        sm = track_summary(r, args.settle, a)
        sm["safety"] = wheel_safety(r.vehicles, vsv)
        sm.update(speed_kmh=args.speed, duration_s=args.duration, H_s=args.H, method=args.method, loop=r.info["loop"],
                  track=(args.profile or f"{args.track} disturbance, seed {one_seed(args) or 1}"),
                  set=vsv, set_bridge=bridge or {},
                  sperling_note="weighting B(f) of docs/references.md, marked 'verify' there")
        (out / "summary.json").write_text(json_text(sm))
        fig = plot_track(r, out / "body_accelerations.png", a,
                         f"{args.speed:g} km/h, {sm['track']}" + (f"; {set_text(vsv)}" if vsv else ""),
                         settle=args.settle)
    print(f"track    {sm['track']}; {args.vehicles} vehicle(s) at {args.speed:g} km/h, {args.duration:g} s "
          f"(ride indices after {args.settle:g} s)" + (f"; {set_text(vsv)}" if vsv else ""))
    for v in sm["vehicles"]:
        print(f"vehicle {v['vehicle']:2d}  Sperling Wz lateral {v['Wz_lateral']:.2f}, vertical {v['Wz_vertical']:.2f}"
              f"  (max body acceleration lateral {v['max_abs_body_lateral_acc_ms2']:.3f}, vertical "
              f"{v['max_abs_body_vertical_acc_ms2']:.3f} m/s²)  max Y/Q {yq_text(v['max_YQ'])}")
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
    if args.progress is not None:
        flag = "--progress" if args.progress else "--no-progress"
        raise UsageError(f"ssp {flag}: writing the SSP runs nothing to show the progress of")
    if args.no_bridge:
        for flag, given in (("--span", args.span is not None), ("--set-bridge", bool(args.set_bridge))):
            if given:
                raise UsageError(f"ssp {flag}: there is no bridge (--no-bridge)")
    if args.track in (None, "none") and args.seeds is not None:
        raise UsageError("ssp --seed: there is no irregular track (give --track low or high)")


def cmd_ssp(args: argparse.Namespace) -> int:
    _refuse_idle_ssp_options(args)
    if args.span is None:
        args.span = DEFAULT_SPAN
    seed = one_seed(args)
    track = None if args.track in (None, "none") else TrackSpec(spectrum=args.track, seed=1 if seed is None else seed)
    bridge = _bridge_params(args) if not args.no_bridge else None
    vsv = _vehicle_params(args)
    with output_file(args.out) as path:
        p = write_ssp(path, args.vehicles, args.speed, args.duration, bridge=bridge, track=track,
                      lead_in=args.lead_in, vehicle_start_values=vsv, H=args.H)
    print(f"wrote {p}: {args.vehicles} vehicle(s) at {args.speed:g} km/h"
          f"{'' if bridge is None else f' on a {args.span:g} m bridge'}{'' if track is None else f', {args.track} track'}"
          f", for a fixed-step Jacobi master with H = {args.H:g} s")
    print("run it with fmpy (railfmu.ssp.parameter_set for its bindings), libcosim or OMSimulator: see README.md, SSP")
    return 0


# ------------------------------------------------------------------------------- parsers ----

def _common(p: argparse.ArgumentParser, vehicles: int, runs: bool = True) -> None:
    """Options of the coupled commands; runs=False for ssp, which writes a file and runs nothing:
    its --method and --progress are parsed only to be refused with a reason (cmd_ssp), and
    --span defaults to None so that cmd_ssp can tell whether it was given."""
    p.add_argument("--vehicles", type=int, default=vehicles, help="vehicles in the train (16 at most on a bridge)")
    p.add_argument("--lead-in", type=float, default=10.0,
                   help="distance of the first wheelset before the bridge / track origin at t = 0 [m]")
    p.add_argument("--H", type=float, default=1e-3, help="communication step [s]")
    if runs:
        p.add_argument("--method", choices=("gauss-seidel", "jacobi", "strong"), default="gauss-seidel",
                       help="coupling scheme: strong iterates each step (second order; README, Coupling schemes)")
        p.add_argument("--loop", choices=Master.LOOPS, default="auto",
                       help="the master's loop: compiled (FMI 2.0 FMUs, gauss-seidel or jacobi), python (the "
                            "reference path), or auto (compiled where it can run the system); results are the same")
    else:
        p.add_argument("--method", default=None, help=argparse.SUPPRESS)
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="vehicle parameter or start value, SI units (the speed: --speed)")
    p.add_argument("--set-bridge", action="append", metavar="NAME=VALUE",
                   help="Bridge parameter (EI_z, EI_y, m, zeta, nModes), SI units")
    p.add_argument("--span", type=float, default=DEFAULT_SPAN if runs else None,
                   help="bridge span [m]" + ("" if runs else f" (default {DEFAULT_SPAN:g})"))
    add_seeds(p, many=False, default_help="default 1; needs --track low or high")
    if runs:
        add_progress(p)
    else:
        p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None, help=argparse.SUPPRESS)


def add_cosim_commands(sub) -> None:
    """Register the bridge, track and ssp subcommands on build_parser's subparsers."""
    b = sub.add_parser("bridge", help="a train crossing a simply supported bridge",
                       description="A train crossing a simply supported bridge: deflection, deck acceleration, wheel "
                                   "loads and Y/Q; with a speed range, the resonance curve.")
    b.add_argument("--speed", type=speed_kmh, default=None, help="train speed [km/h] (default 250)")
    add_speed_range(b, "resonance curve over these speeds", None)
    b.add_argument("--duration", type=float, default=None,
                   help="simulated time [s] (default: until the train has left the bridge, + 1 s)")
    b.add_argument("--track", choices=("none", "low", "high"), default="none", help="irregular track on the bridge")
    b.add_argument("--profile", help="measured track profile CSV (columns s, alignment, level[, crossLevel]; m, rad)")
    b.add_argument("--flange-angle", type=float, default=70.0, help="flange angle for the Nadal limit [deg]")
    b.add_argument("--flange-mu", type=float, default=0.36, help="flange friction coefficient for the Nadal limit")
    b.add_argument("--refine", type=float, default=1.0,
                   help="with a speed range: refine each local maximum to this speed step [km/h]")
    b.add_argument("--deck", choices=tuple(DECK_LIMITS), default="ballasted",
                   help="track on the deck, for the deck-acceleration limit")
    b.add_argument("--out", default="bridge_run",
                   help="output folder (with a speed range, a rerun with the same settings resumes its crossings)")
    _common(b, 8)
    b.set_defaults(func=cmd_bridge)

    t = sub.add_parser("track", help="a train on an irregular track (German high-speed spectra or a CSV profile)",
                       description="A train on an irregular track: Sperling ride indices, body accelerations and Y/Q.")
    t.add_argument("--speed", type=speed_kmh, default=250.0, help="train speed [km/h]")
    t.add_argument("--duration", type=float, default=10.0, help="simulated time [s]")
    t.add_argument("--track", choices=("none", "low", "high"), default=None,
                   help="disturbance level (default low, unless --profile is given)")
    t.add_argument("--profile",
                   help="measured track profile CSV (columns s, alignment, level[, crossLevel]; m, rad) instead of a "
                        "spectrum")
    t.add_argument("--settle", type=non_negative, default=2.0, help="start-up time left out of the ride indices [s]")
    t.add_argument("--bridge", action="store_true", help="put a bridge under the track (see --span, --set-bridge)")
    t.add_argument("--out", default="track_run", help="output folder")
    _common(t, 1)
    t.set_defaults(func=cmd_track)

    s = sub.add_parser("ssp", help="write the coupled system as an SSP 1.0 file for a fixed-step Jacobi master "
                                   "(fmpy and libcosim run it; it carries OMSimulator's annotation too)")
    s.add_argument("--out", required=True, help="the .ssp file to write")
    s.add_argument("--speed", type=speed_kmh, default=250.0, help="train speed [km/h]")
    s.add_argument("--duration", type=float, default=None,
                   help="stop time of the default experiment [s], rounded to whole steps H (default: until the "
                        "train has left the bridge, + 1 s; 10 s without a bridge)")
    s.add_argument("--track", choices=("none", "low", "high"), default="none", help="irregular track")
    s.add_argument("--no-bridge", action="store_true", help="leave the bridge out (then give --track)")
    _common(s, 1, runs=False)
    s.set_defaults(func=cmd_ssp)

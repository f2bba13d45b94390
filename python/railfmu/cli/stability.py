"""``python -m railfmu sweep | stability | report``: the stability analysis from the command line.
Each mirrors one API function: railfmu.sweep.sweep, railfmu.stability.linear_critical_speed /
nonlinear_analysis, railfmu.report.make_report. Speeds in km/h, everything else SI."""
from __future__ import annotations

import argparse
import json
import math
import signal
import sys
from pathlib import Path
from typing import Sequence

from ..analyses.continuation import KEPT_DIR, ContinuationFailed, Kick, kept_rows, kept_speeds, nonlinear_analysis
from ..analyses.linear import linear_critical_speed
from ..analyses.resume import SettingsMismatch
from ..analyses.sweep import sweep
from ..analyses.sweep_table import CSV_NAME, write_table
from ..report import EarlierResults, make_report, wheelsets_text
from .common import (Terminated, UsageError, add_progress, add_seeds, add_speed_range, output_dir, parse_seeds, parse_set,
                     positive, progress_on, speed_range)


def parse_grid(items: Sequence[str] | None) -> dict[str, list[float]]:
    """``--set NAME=VALUE[,VALUE...]`` items to {name: [values]} (SI units). Every combination of
    the values is a separate case (times every speed)."""
    out: dict[str, list[float]] = {}
    for item in items or []:
        if "=" not in item:
            raise UsageError(f"--set {item!r}: expected NAME=VALUE[,VALUE...]")
        k, v = item.split("=", 1)
        k = k.strip()
        if not k:
            raise UsageError(f"--set {item!r}: empty name")
        if k in ("v", "speed_kmh"):
            raise UsageError(f"--set {item!r}: the speeds are given with --speeds (or --from/--to/--step), in km/h")
        vals = []
        for part in v.split(","):
            try:
                x = float(part)
            except ValueError:
                raise UsageError(f"--set {item!r}: {part!r} is not a number") from None
            if not math.isfinite(x):
                raise UsageError(f"--set {item!r}: {part!r} is not finite")
            vals.append(x)
        out.setdefault(k, []).extend(vals)
    return out


#: the last part of each continuation speed that is summarised, s (nonlinear_analysis's window)
CONTINUATION_WINDOW_S = 10.0


def _refuse_short_dwell(args: argparse.Namespace) -> None:
    """A dwell shorter than the window each continuation speed is summarised over is a usage
    error naming the option (the library's refusal would name its own argument, window)."""
    for flag, x in (("--dwell", args.dwell), ("--up-dwell", args.up_dwell)):
        if x < CONTINUATION_WINDOW_S:
            raise UsageError(f"{flag} {x:g} s: shorter than the last {CONTINUATION_WINDOW_S:g} s of each speed that "
                             "the continuation summarises")


def _refuse_workers_with_scheduler(args: argparse.Namespace) -> None:
    if args.workers is not None and args.scheduler:
        raise UsageError("--workers with --scheduler: the cluster's workers run the cases, give one of them")


def cmd_sweep(args: argparse.Namespace) -> int:
    speeds = speed_range(args)
    seeds = parse_seeds(args.seeds) if args.seeds is not None else None
    _refuse_workers_with_scheduler(args)
    if args.track is None:
        for flag, given in (("--H", args.H is not None), ("--seeds", seeds is not None)):
            if given:
                raise UsageError(f"sweep {flag} without --track: it belongs to the irregular track's co-simulation")
    extra = {} if args.H is None else dict(H=args.H)
    with output_dir(args.out) as out:
        try:
            rows = sweep(speeds, out, duration=args.duration, sets=parse_grid(args.set), workers=args.workers,
                         scheduler=args.scheduler, window=args.window, output_interval=args.output_interval,
                         progress=progress_on(args), retry_failed=args.retry_failed, track=args.track,
                         seeds=seeds, **extra)
        except KeyboardInterrupt as exc:
            for sig in (signal.SIGINT, signal.SIGTERM):  # the command is ending: a further signal must not cut it short
                signal.signal(sig, signal.SIG_IGN)
            print(f"\nerror: interrupted; the finished rows are in {out / CSV_NAME}: run the same command to resume",
                  file=sys.stderr)
            # a sweep's SweepInterrupted names its signal; SIGTERM outside it arrives as Terminated
            return 128 + getattr(exc, "signum", signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT)
    order = sorted(range(len(rows)), key=lambda k: (rows["case"][k].split(";")[1:], rows["speed_kmh"][k]))
    track = "Wz_lateral" in (rows.dtype.names or ())
    print(f"{'case':<40} {'motion':<9} {'max|q1| mm':>10} {'f Hz':>6} {'flange':>10}"
          + (f" {'Wz lat':>6} {'Wz vert':>7} {'max Y/Q':>7}" if track else ""))
    for k in order:
        r = rows[k]
        if r["error"]:
            print(f"{r['case']:<40} failed: {r['error']}")
        else:
            print(f"{r['case']:<40} {r['motion']:<9} {r['max_abs_q1_mm']:10.4g} {r['crossing_frequency_hz']:6.3f} "
                  f"{wheelsets_text(r['flange_wheelsets']):>10}"
                  + (f" {r['Wz_lateral']:6.2f} {r['Wz_vertical']:7.2f} {r['max_YQ']:7.3f}" if track else ""))
    print(f"wrote {Path(args.out) / CSV_NAME} ({len(rows)} rows)")
    return 1 if any(rows["error"]) else 0


def cmd_stability(args: argparse.Namespace) -> int:
    sv = parse_set(args.set)
    if args.out is not None and not args.nonlinear:
        raise UsageError("stability --out without --nonlinear: only the continuations write files")
    if args.nonlinear:
        _refuse_short_dwell(args)
    if args.out is None:
        return _stability(args, sv, None)
    with output_dir(args.out) as out:       # checked writable before the continuations compute
        return _stability(args, sv, out)


def _stability(args: argparse.Namespace, sv: dict, out: Path | None) -> int:
    lc = linear_critical_speed(sv, fmi_version=args.fmi)
    print(f"linear critical speed  {lc.speed_kmh:.2f} km/h")
    print(f"hunting frequency      {lc.frequency_hz:.3f} Hz (eigenvalue {lc.eigenvalue.real:+.2e} "
          f"{lc.eigenvalue.imag:+.4f}i 1/s)")
    if not args.nonlinear:
        return 0
    if out is not None:                     # kept should the continuations fail or be interrupted
        (out / "linear.json").write_text(json.dumps(dict(
            critical_speed_kmh=float(lc.speed_kmh), hunting_frequency_hz=float(lc.frequency_hz),
            eigenvalue_real_per_s=float(lc.eigenvalue.real), eigenvalue_imag_per_s=float(lc.eigenvalue.imag),
            set=sv, fmi_version=f"{args.fmi}.0"), indent=2))
    keep = out / KEPT_DIR if out is not None else None
    try:
        na = nonlinear_analysis(top_kmh=args.top, bottom_kmh=args.bottom, up_from_kmh=args.up_from,
                                step_kmh=args.step, fine_step_kmh=args.fine_step or None, dwell=args.dwell,
                                up_dwell=args.up_dwell, window=CONTINUATION_WINDOW_S, start_values=sv,
                                kick=Kick(amplitude_m=args.kick), parallel=True, fmi_version=args.fmi, keep_dir=keep)
    except SettingsMismatch as exc:
        raise UsageError(_other_settings(out, exc)) from None
    except ContinuationFailed as exc:
        head, _, log = str(exc).partition("\n")
        print(f"error: {head}; {_write_kept(keep) if keep is not None else 'nothing kept (no --out)'}"
              + (f"\n{log}" if log else ""), file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        for sig in (signal.SIGINT, signal.SIGTERM):  # the command is ending: a further signal must not cut it short
            signal.signal(sig, signal.SIG_IGN)
        print(f"\nerror: interrupted; {_write_kept(keep) if keep is not None else 'nothing kept (no --out)'}"
              + ("; run the same command to resume" if keep is not None else ""), file=sys.stderr)
        return 128 + (signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT)
    if keep is not None:
        reused = {n: r for n, (r, _) in na.runs.items() if r}
        if reused:
            print("resumed: " + ", ".join(f"{n} {na.runs[n][0]} speed(s) kept, {na.runs[n][1]} run now"
                                          for n in na.runs if na.runs[n] != (0, 0)))
    if out is not None:                     # written first: what follows only prints
        write_table(out / "continuation_down.csv", na.down)
        write_table(out / "continuation_up.csv", na.up)
        for d in ("down", "up"):            # the whole tables replace an earlier run's partial ones
            (out / PARTIAL_CSV.format(d)).unlink(missing_ok=True)
    for name, rows in (("down", na.down), ("up", na.up)):
        print(f"\ncontinuation {name}: {'speed km/h':>10} {'hunting':>8} {'max|q1| mm':>10} {'max|u| mm':>10} {'flange':>10}")
        for r in rows:
            print(f"{'':>18}{r['speed_kmh']:10g} {'yes' if r['hunting'] else 'no':>8} {r['max_abs_q1_mm']:10.4g} "
                  f"{r['max_abs_u_mm']:10.4g} {wheelsets_text(r['flange_wheelsets']):>10}")
    c = na.critical
    fmt = lambda x: "-" if x is None else f"{x:g}"  # noqa: E731
    print(f"\nnonlinear critical speed {fmt(c.speed_kmh)} km/h (hunting gone at {fmt(c.down_first_quiet)} km/h)")
    print(f"upward onset             {fmt(c.up_onset)} km/h (straight running at {fmt(c.up_last_quiet)} km/h)")
    print(f"hysteresis               {fmt(c.hysteresis_kmh)} km/h")
    if out is not None:
        print(f"wrote {out / 'linear.json'}, {out / 'continuation_down.csv'}, {out / 'continuation_up.csv'}")
    return 0


#: the options behind each setting the continuation speeds are kept with (continuation.kept_settings)
KEPT_SETTING_FLAGS = {"dwell": "--dwell", "first_dwell": "--dwell", "up_dwell": "--up-dwell", "fine_step": "--fine-step",
                      "kick": "--kick", "start_values": "--set", "fmi_version": "--fmi", "top_kmh": "--top",
                      "bottom_kmh": "--bottom", "up_from_kmh": "--up-from", "step_kmh": "--step",
                      "down_speeds_kmh": "the downward speeds (--top, --bottom, --step)",
                      "up_speeds_kmh": "the upward speeds (--up-from, --top, --step)",
                      "fmu_sha256": "the FMU (rebuilt since)"}


def _other_settings(out: Path | None, exc: SettingsMismatch) -> str:
    """The usage error of a rerun into a folder whose kept speeds have other settings."""
    if not exc.differences:
        return f"--out {out}: {exc}"
    diff = dict(exc.differences)
    if "dwell" in diff:
        diff.pop("first_dwell", None)        # the same option: named once
    return (f"--out {out} holds continuation speeds run with other settings ("
            + "; ".join(f"{KEPT_SETTING_FLAGS.get(k, k)}: {a!r} there, {b!r} now" for k, (a, b) in diff.items())
            + "): give another --out, or remove that folder to start again")


#: the tables of the speeds an interrupted or failed continuation finished (the whole tables replace them)
PARTIAL_CSV = "continuation_{}.partial.csv"


def _write_kept(keep: Path) -> str:
    """Write the tables of the speeds the continuations kept in `keep` next to it (PARTIAL_CSV),
    readable before a rerun, and say what was kept, for an error line: 'kept the finished speeds
    (down 3, up 2) in DIR, their rows in ...'."""
    n = kept_speeds(keep)
    parts = [f"{name} {k}" for name, k in n.items() if k]
    if not parts:
        return f"no speed was finished (nothing kept in {keep})"
    tables = []
    for d in ("down", "up"):
        rows = kept_rows(keep, d)
        if len(rows):
            tables.append(str(write_table(keep.parent / PARTIAL_CSV.format(d), rows)))
    return f"kept the finished speeds ({', '.join(parts)}) in {keep}, their rows in {', '.join(tables)}"


def cmd_report(args: argparse.Namespace) -> int:
    speeds = speed_range(args)
    _refuse_workers_with_scheduler(args)
    _refuse_short_dwell(args)
    with output_dir(args.out) as out:
        try:
            path = make_report(out, duration=args.duration, speeds_kmh=speeds, dwell=args.dwell,
                               up_dwell=args.up_dwell, bottom_kmh=args.bottom, workers=args.workers,
                               scheduler=args.scheduler, start_values=parse_set(args.set),
                               progress=progress_on(args), force=args.force, fmi_version=args.fmi)
        except EarlierResults as exc:
            raise UsageError(f"{exc} (--force to replace)") from None
    print(f"report: {path.resolve()}")
    return 0


def add_fmi_version(p: argparse.ArgumentParser) -> None:
    """The --fmi option: the FMI version of the vehicle FMU the analyses run (args.fmi, 2 or 3)."""
    p.add_argument("--fmi", type=int, choices=(2, 3), default=2,
                   help="FMI version of the vehicle FMU: 2 (build/RailVehicle.fmu) or 3 (build/fmi3/)")


def add_stability_commands(sub) -> None:
    """Register the sweep, stability and report subcommands on an argparse subparsers object."""
    s = sub.add_parser("sweep", help="run the vehicle at many speeds (x parameters), one CSV row per case",
                       description="Speed sweep: one row per speed x --set combination in OUT/sweep.csv, written as "
                                   "each case finishes; rerun with the same --out to resume.")
    add_speed_range(s, "speeds", "160:300:10")
    s.add_argument("--duration", type=positive(float), default=60.0, help="simulated time per case [s] (default 60)")
    s.add_argument("--out", required=True, help="output directory (holds sweep.csv and sweep.json)")
    s.add_argument("--workers", type=positive(int), default=None, help="local worker processes (default: CPU count)")
    s.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="dask.distributed scheduler address (e.g. tcp://host:8786): run the cases there")
    s.add_argument("--set", action="append", metavar="NAME=VALUE[,VALUE...]",
                   help="parameter or start value (SI); several values make several cases")
    s.add_argument("--window", type=positive(float), default=10.0, help="summarised last part of each run [s] (default 10)")
    s.add_argument("--output-interval", type=positive(float), default=0.01, help="sampling interval [s] (default 0.01)")
    s.add_argument("--track", choices=["low", "high"], default=None,
                   help="run on irregular track (German high-speed spectrum, low or high disturbance) instead of "
                        "the paper's rigid track; adds the ride and safety columns")
    add_seeds(s, many=True, default_help="default 1; needs --track")
    s.add_argument("--H", type=positive(float), default=None,
                   help="communication step with the Track FMU [s] (default 0.001; needs --track)")
    s.add_argument("--retry-failed", action="store_true", help="run the cases that failed before again")
    add_progress(s)
    s.set_defaults(func=cmd_sweep)

    t = sub.add_parser("stability", help="linear critical speed (and the nonlinear continuation)",
                       description="Linear critical speed and hunting frequency from the eigenvalues of the model "
                                   "linearised about straight running; with --nonlinear also the continuations in "
                                   "speed, the nonlinear critical speed and the hysteresis.")
    t.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter override, SI units")
    t.add_argument("--nonlinear", action="store_true", help="also run the downward and upward continuations")
    t.add_argument("--top", type=positive(float), default=300.0, help="highest continuation speed [km/h] (default 300)")
    t.add_argument("--bottom", type=positive(float), default=60.0, help="lowest downward speed [km/h] (default 60)")
    t.add_argument("--up-from", type=positive(float), default=160.0, help="first upward speed [km/h] (default 160)")
    t.add_argument("--step", type=positive(float), default=10.0, help="continuation speed step [km/h] (default 10)")
    t.add_argument("--fine-step", type=float, default=2.0, help="refinement step at the boundaries [km/h] (0: none)")
    t.add_argument("--dwell", type=positive(float), default=60.0, help="time per speed, downward [s] (default 60)")
    t.add_argument("--up-dwell", type=positive(float), default=120.0, help="time per speed, upward [s] (default 120)")
    t.add_argument("--kick", type=positive(float), default=2e-4, help="upward disturbance: rail misalignment [m] (default 2e-4)")
    t.add_argument("--out", default=None,
                   help="folder for the continuation CSVs and each finished speed's state (with --nonlinear; a "
                        "rerun with the same settings resumes from them)")
    add_fmi_version(t)
    t.set_defaults(func=cmd_stability)

    r = sub.add_parser("report", help="the stability report with the paper's settings (OUT/report.md)",
                       description="Runs the sweep, the linear analysis and the continuations and writes "
                                   "OUT/report.md with its figures.")
    r.add_argument("--out", required=True, help="output directory")
    r.add_argument("--duration", type=positive(float), default=180.0, help="simulated time per sweep speed [s] (default 180)")
    add_speed_range(r, "sweep speeds", "160:300:10")
    r.add_argument("--dwell", type=positive(float), default=60.0, help="downward continuation time per speed [s] (default 60)")
    r.add_argument("--up-dwell", type=positive(float), default=120.0, help="upward continuation time per speed [s] (default 120)")
    r.add_argument("--bottom", type=positive(float), default=60.0, help="lowest downward speed [km/h] (default 60)")
    r.add_argument("--workers", type=positive(int), default=None, help="local worker processes for the sweep")
    r.add_argument("--scheduler", default=None, metavar="ADDRESS", help="dask.distributed scheduler for the sweep")
    r.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter override, SI units")
    add_progress(r)
    r.add_argument("--force", action="store_true",
                   help="replace the results of an earlier report in OUT made with other settings (else refused)")
    add_fmi_version(r)
    r.set_defaults(func=cmd_report)

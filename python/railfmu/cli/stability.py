"""``python -m railfmu sweep | stability | report``: the stability analysis from the command line.
Each mirrors one API function: railfmu.sweep.sweep, railfmu.stability.linear_critical_speed /
nonlinear_analysis, railfmu.report.make_report. Speeds in km/h, everything else SI."""
from __future__ import annotations

import argparse
import math
import re
import signal
import sys
from pathlib import Path
from typing import Sequence

from ..analyses.continuation import Kick, nonlinear_analysis
from ..analyses.linear import linear_critical_speed
from ..analyses.sweep import sweep
from ..analyses.sweep_table import CSV_NAME, write_table
from ..core.validation import speed_grid
from ..report import make_report
from .common import UsageError, parse_set, positive


def sweep_speeds(from_kmh: float, to_kmh: float, step_kmh: float) -> list[float]:
    """--from, --to, --step to the sweep's speeds (km/h, ascending, --to included when the steps
    land on it)."""
    for flag, x in (("--from", from_kmh), ("--to", to_kmh)):
        if not math.isfinite(x):
            raise UsageError(f"{flag} {x!r} is not a finite number")
    if not (0 < from_kmh <= to_kmh):
        raise UsageError(f"need 0 < from <= to (got --from {from_kmh:g}, --to {to_kmh:g} km/h)")
    return speed_grid(from_kmh, to_kmh, step_kmh, include_end=False)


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
            raise UsageError(f"--set {item!r}: the speed is swept with --from/--to/--step")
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


def parse_seeds(text: str) -> list[int]:
    """``--seeds`` text to seeds: '1-20', '1,4,9' or a mix ('1-3,10'); each an integer >= 0."""
    out: list[int] = []
    for part in (text or "").split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m or (m.group(2) is not None and int(m.group(2)) < int(m.group(1))):
            raise UsageError(f"--seeds {text!r}: {part.strip()!r} is not a seed or a range of seeds (e.g. 1-20)")
        lo = int(m.group(1))
        hi = int(m.group(2)) if m.group(2) is not None else lo
        if hi - lo > 100000:
            raise UsageError(f"--seeds {text!r}: {hi - lo + 1} seeds is too many")
        out.extend(range(lo, hi + 1))
    for s in out:
        if not 0 <= s <= 2147483647:
            raise UsageError(f"--seeds {text!r}: seed {s} is outside [0, 2147483647]")
    if len(out) > 100000:
        raise UsageError(f"--seeds {text!r}: {len(out)} seeds is too many")
    return list(dict.fromkeys(out))


def cmd_sweep(args: argparse.Namespace) -> int:
    speeds = sweep_speeds(args.from_kmh, args.to_kmh, args.step)
    seeds = parse_seeds(args.seeds) if args.seeds is not None else None
    try:
        rows = sweep(speeds, args.out, duration=args.duration, sets=parse_grid(args.set), workers=args.workers,
                     scheduler=args.scheduler, window=args.window, output_interval=args.output_interval,
                     progress=not args.no_progress, retry_failed=args.retry_failed, track=args.track,
                     seeds=seeds, H=args.H)
    except KeyboardInterrupt as exc:
        for sig in (signal.SIGINT, signal.SIGTERM):    # the command is ending: a further signal must not cut it short
            signal.signal(sig, signal.SIG_IGN)
        print(f"\ninterrupted; the finished rows are in {Path(args.out) / CSV_NAME}: run the same command to resume",
              file=sys.stderr)
        return 128 + getattr(exc, "signum", signal.SIGINT)      # 130 for SIGINT, 143 for SIGTERM
    order = sorted(range(len(rows)), key=lambda k: (rows["case"][k].split(";")[1:], rows["speed_kmh"][k]))
    track = "Wz_lateral" in (rows.dtype.names or ())
    print(f"{'case':<40} {'motion':<9} {'max|q1| mm':>10} {'f Hz':>6} {'flange':>6}"
          + (f" {'Wz lat':>6} {'Wz vert':>7} {'max Y/Q':>7}" if track else ""))
    for k in order:
        r = rows[k]
        if r["error"]:
            print(f"{r['case']:<40} failed: {r['error']}")
        else:
            print(f"{r['case']:<40} {r['motion']:<9} {r['max_abs_q1_mm']:10.4g} {r['crossing_frequency_hz']:6.3f} "
                  f"{r['flange_wheelsets'] or '-':>6}"
                  + (f" {r['Wz_lateral']:6.2f} {r['Wz_vertical']:7.2f} {r['max_YQ']:7.3f}" if track else ""))
    print(f"wrote {Path(args.out) / CSV_NAME} ({len(rows)} rows)")
    return 1 if any(rows["error"]) else 0


def cmd_stability(args: argparse.Namespace) -> int:
    sv = parse_set(args.set)
    lc = linear_critical_speed(sv)
    print(f"linear critical speed  {lc.speed_kmh:.2f} km/h")
    print(f"hunting frequency      {lc.frequency_hz:.3f} Hz (eigenvalue {lc.eigenvalue.real:+.2e} "
          f"{lc.eigenvalue.imag:+.4f}i 1/s)")
    if not args.nonlinear:
        return 0
    na = nonlinear_analysis(top_kmh=args.top, bottom_kmh=args.bottom, up_from_kmh=args.up_from, step_kmh=args.step,
                            fine_step_kmh=args.fine_step or None, dwell=args.dwell, up_dwell=args.up_dwell,
                            start_values=sv, kick=Kick(amplitude_m=args.kick), parallel=True)
    for name, rows in (("down", na.down), ("up", na.up)):
        print(f"\ncontinuation {name}: {'speed km/h':>10} {'hunting':>8} {'max|q1| mm':>10} {'max|u| mm':>10} {'flange':>6}")
        for r in rows:
            print(f"{'':>18}{r['speed_kmh']:10g} {'yes' if r['hunting'] else 'no':>8} {r['max_abs_q1_mm']:10.4g} "
                  f"{r['max_abs_u_mm']:10.4g} {r['flange_wheelsets'] or '-':>6}")
    c = na.critical
    fmt = lambda x: "-" if x is None else f"{x:g}"  # noqa: E731
    print(f"\nnonlinear critical speed {fmt(c.speed_kmh)} km/h (hunting gone at {fmt(c.down_first_quiet)} km/h)")
    print(f"upward onset             {fmt(c.up_onset)} km/h (straight running at {fmt(c.up_last_quiet)} km/h)")
    print(f"hysteresis               {fmt(c.hysteresis_kmh)} km/h")
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        write_table(out / "continuation_down.csv", na.down)
        write_table(out / "continuation_up.csv", na.up)
        print(f"wrote {out / 'continuation_down.csv'}, {out / 'continuation_up.csv'}")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    speeds = sweep_speeds(args.from_kmh, args.to_kmh, args.step)
    path = make_report(args.out, duration=args.duration, speeds_kmh=speeds, dwell=args.dwell, up_dwell=args.up_dwell,
                       bottom_kmh=args.bottom, workers=args.workers, scheduler=args.scheduler,
                       start_values=parse_set(args.set), progress=not args.no_progress)
    print(f"report: {path.resolve()}")
    return 0


def add_stability_commands(sub) -> None:
    """Register the sweep, stability and report subcommands on an argparse subparsers object."""
    s = sub.add_parser("sweep", help="run the vehicle at many speeds (x parameters), one CSV row per case",
                       description="Speed sweep: one row per speed x --set combination in OUT/sweep.csv, written as "
                                   "each case finishes; rerun with the same --out to resume.")
    s.add_argument("--from", dest="from_kmh", type=float, default=160.0, help="lowest speed [km/h] (default 160)")
    s.add_argument("--to", dest="to_kmh", type=float, default=300.0, help="highest speed [km/h] (default 300)")
    s.add_argument("--step", type=positive(float), default=10.0, help="speed step [km/h] (default 10)")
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
    s.add_argument("--seeds", default=None, metavar="SEEDS",
                   help="track seeds, each a separate case: '1-20', '1,4,9' (default 1; needs --track)")
    s.add_argument("--H", type=positive(float), default=1e-3,
                   help="communication step with the Track FMU [s] (default 0.001; --track only)")
    s.add_argument("--retry-failed", action="store_true", help="run the cases that failed before again")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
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
    t.add_argument("--out", default=None, help="directory for the continuation CSVs")
    t.set_defaults(func=cmd_stability)

    r = sub.add_parser("report", help="the stability report with the paper's settings (OUT/report.md)",
                       description="Runs the sweep, the linear analysis and the continuations and writes "
                                   "OUT/report.md with its figures.")
    r.add_argument("--out", required=True, help="output directory")
    r.add_argument("--duration", type=positive(float), default=180.0, help="simulated time per sweep speed [s] (default 180)")
    r.add_argument("--from", dest="from_kmh", type=float, default=160.0, help="lowest sweep speed [km/h] (default 160)")
    r.add_argument("--to", dest="to_kmh", type=float, default=300.0, help="highest sweep speed [km/h] (default 300)")
    r.add_argument("--step", type=positive(float), default=10.0, help="sweep speed step [km/h] (default 10)")
    r.add_argument("--dwell", type=positive(float), default=60.0, help="downward continuation time per speed [s] (default 60)")
    r.add_argument("--up-dwell", type=positive(float), default=120.0, help="upward continuation time per speed [s] (default 120)")
    r.add_argument("--bottom", type=positive(float), default=60.0, help="lowest downward speed [km/h] (default 60)")
    r.add_argument("--workers", type=positive(int), default=None, help="local worker processes for the sweep")
    r.add_argument("--scheduler", default=None, metavar="ADDRESS", help="dask.distributed scheduler for the sweep")
    r.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter override, SI units")
    r.add_argument("--no-progress", action="store_true", help="no progress output")
    r.set_defaults(func=cmd_report)

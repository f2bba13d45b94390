"""``python -m railfmu run``: one run of the vehicle on the paper's straight rigid track
(railfmu.simulate), its CSV, figure and summary."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..analyses.metrics import summarize
from ..core.results import write_csv
from ..core.simulate import simulate
from ..plots import time_histories
from .common import parse_set


def cmd_run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    res = simulate(speed_kmh=args.speed, duration=args.duration, output_interval=args.output_interval,
                   start_values=parse_set(args.set), fmi_version=args.fmi)
    csv = write_csv(res, out / "outputs.csv")
    fig = time_histories(res, out / "time_histories.png", title=f"{args.speed:g} km/h")
    s = summarize(res)
    (out / "summary.json").write_text(json.dumps(dict(speed_kmh=args.speed, duration_s=args.duration,
                                                      fmi_version=f"{args.fmi}.0", **s), indent=2))
    print(f"speed                      {args.speed:g} km/h, {args.duration:g} s simulated (FMI {args.fmi}.0 FMU)")
    print(f"max |q1|                   {s['max_abs_q1'] * 1e3:.3f} mm (whole run)")
    print(f"max |q1|, rms q1           {s['max_abs_q1_window'] * 1e3:.3f} mm, {s['rms_q1_window'] * 1e3:.3f} mm (last {s['window_s']:g} s)")
    print(f"flange contact             {'yes' if s['flange_contact'] else 'no'}")
    print(f"dominant snaking frequency {s['frequency_hz']:.3f} Hz (q1, last {s['window_s']:g} s)")
    print(f"wrote {csv}, {fig}, {out / 'summary.json'}")
    return 0


def add_run_command(sub) -> None:
    """Register the run subcommand on an argparse subparsers object."""
    r = sub.add_parser("run", help="one run of the vehicle on straight rigid track")
    r.add_argument("--speed", type=float, default=250.0, help="service speed [km/h] (default 250)")
    r.add_argument("--duration", type=float, default=60.0, help="simulated time [s] (default 60)")
    r.add_argument("--output-interval", type=float, default=0.01, help="output and communication interval [s]")
    r.add_argument("--out", default="run", help="output directory")
    r.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter or start value, SI units")
    r.add_argument("--fmi", type=int, choices=(2, 3), default=2,
                   help="FMI version of the vehicle FMU: 2 (build/RailVehicle.fmu, default) or 3 (build/fmi3/)")
    r.set_defaults(func=cmd_run)

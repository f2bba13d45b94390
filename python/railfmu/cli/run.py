"""``railfmu run``: one run of the vehicle on the paper's straight rigid track
(railfmu.analyses.single_run.run_to_csv), streamed to its CSV, with a figure and a summary."""
from __future__ import annotations

import argparse

from ..analyses.assessment import wheel_safety
from ..analyses.single_run import run_to_csv
from ..core.fmu import model_parameter
from ..plots import time_histories
from .common import (SPEED_IS_AN_OPTION, add_progress, json_text, output_dir, parse_set, positive, print_safety, progress_on,
                     set_text, speed_kmh)


def cmd_run(args: argparse.Namespace) -> int:
    sv = parse_set(args.set, reserved=SPEED_IS_AN_OPTION)
    with output_dir(args.out) as out:
        r = run_to_csv(out / "outputs.csv", args.speed, args.duration, args.output_interval, sv,
                       progress=progress_on(args), fmi_version=args.fmi)
        s = r.summary
        safety = wheel_safety([r.safety_record], sv)
        summary = dict(speed_kmh=args.speed, duration_s=args.duration, output_interval_s=args.output_interval,
                       set=sv, fmi_version=f"{args.fmi}.0", **s, safety=safety)
        (out / "summary.json").write_text(json_text(summary))
        title = f"{args.speed:g} km/h" + (f"; {set_text(sv)}" if sv else "")
        fig = time_histories(r.history, out / "time_histories.png", title=title,
                             clearance=model_parameter("d", sv))
    print(f"speed                      {args.speed:g} km/h, {args.duration:g} s simulated (FMI {args.fmi}.0 FMU)"
          + (f" ({set_text(sv)})" if sv else ""))
    print(f"max |q1|                   {s['max_abs_q1_m'] * 1e3:.3f} mm (whole run)")
    print(f"max |q1|, rms q1           {s['max_abs_q1_window_m'] * 1e3:.3f} mm, {s['rms_q1_window_m'] * 1e3:.3f} mm "
          f"(last {s['window_s']:g} s)")
    print(f"flange contact             {'yes' if s['flange_contact'] else 'no'}")
    print(f"dominant snaking frequency {s['frequency_hz']:.3f} Hz (q1, last {s['window_s']:g} s)")
    print_safety(safety)
    print(f"wrote {r.csv} (units in {r.units.name}), {fig}, {out / 'summary.json'}")
    return 0


def add_run_command(sub) -> None:
    """Register the run subcommand on an argparse subparsers object."""
    r = sub.add_parser("run", help="one run of the vehicle on straight rigid track",
                       description="One run of the vehicle on the paper's straight rigid track: every output "
                                   "streamed to OUT/outputs.csv as it is computed (units in outputs_units.csv), "
                                   "the time histories in OUT/time_histories.png and the summary in "
                                   "OUT/summary.json.")
    r.add_argument("--speed", type=speed_kmh, default=250.0, help="service speed [km/h]")
    r.add_argument("--duration", type=positive(float), default=60.0, help="simulated time [s]")
    r.add_argument("--output-interval", type=positive(float), default=0.01,
                   help="output and communication interval [s]")
    r.add_argument("--out", default="run", help="output folder")
    r.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="parameter or start value, SI units (the speed: --speed)")
    add_progress(r)
    r.add_argument("--fmi", type=int, choices=(2, 3), default=2,
                   help="FMI version of the vehicle FMU: 2 (build/RailVehicle.fmu) or 3 (build/fmi3/)")
    r.set_defaults(func=cmd_run)

#!/usr/bin/env python3
"""The effect of the lateral rail compliance on the paper's speed range: for each speed, the
largest flange force, Y/Q (over samples with Q > 0) and the wheel-unloading ratio of a run from
the paper's initial state, on the rigid rail and on compliant ones. Prints a Markdown table (the
README's, "Lateral rail compliance").

Usage: PYTHONPATH=python python3 tools/rail_compliance_sweep.py [--duration 30] [--speeds 230,250,270,300]
"""
from __future__ import annotations

import argparse

from railfmu import simulate
from railfmu.analyses.assessment import wheel_safety

RAILS = (("rigid (paper)", {}), ("k_r = 5e7 N/m", {"k_r": 5e7}), ("k_r = 5e7 N/m, c_r = 2e5 N s/m", {"k_r": 5e7, "c_r": 2e5}))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--duration", type=float, default=30.0, help="simulated time per run [s]")
    ap.add_argument("--speeds", default="230,250,270,300", help="speeds [km/h], comma-separated")
    a = ap.parse_args()
    print(f"| speed | rail | max flange force | max Y/Q | max dQ/Q0 |  ({a.duration:g} s per run, output every 1 ms)")
    print("|---|---|---|---|---|")
    for v in (float(x) for x in a.speeds.split(",")):
        for label, sv in RAILS:
            r = simulate(speed_kmh=v, duration=a.duration, output_interval=1e-3, start_values=sv, progress=False)
            s = wheel_safety([r], sv)
            print(f"| {v:g} km/h | {label} | {s['max_flange_force_N'] / 1e3:.1f} kN | {s['max_YQ']:.2f} | "
                  f"{s['max_unloading_ratio']:.2f} |", flush=True)


if __name__ == "__main__":
    main()

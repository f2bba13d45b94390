"""Two builds of the FMUs against each other: the compiled co-simulation loop's stepping cost with
the FMUs of build directory A and of build directory B, loaded into one process and run
alternately, so that the machine's load falls on both alike (README, "The FMUs' own cost per
communication step").

    PYTHONPATH=python python3 tools/ab_fmus.py /tmp/base/build build --vehicles 1,16 --repeat 9

The stepping cost is that of `tools/bench.py` section 8: CPU time of a run until the last
wheelset has left the bridge less that of a run of its first quarter, per simulated second, at
H = 1 ms and 250 km/h, Gauss-Seidel; each figure the best of `--repeat`. Also says whether the
two builds recorded the same bits.
"""
from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from railfmu.cosim import Master, build_system
from railfmu.core.units import KMH

H = 1e-3             #: communication step, s
SPEED_KMH = 250.0    #: km/h, as the bench
STOP = {1: 1.792, 4: 2.872, 16: 7.192}  #: s until the last wheelset has left the default bridge


def run(n: int, fmu_dir: Path, duration: float) -> tuple[float, np.ndarray]:
    """CPU seconds of one compiled-loop run of `duration` s with n vehicles and the FMUs of
    fmu_dir, and the bridge's recorded midspan deflection (m)."""
    os.environ["RAILFMU_FMU_DIR"] = str(fmu_dir)
    comps, conns, _ = build_system(n, SPEED_KMH / KMH, bridge=True)
    m = Master(comps, conns, H=H, method="gauss-seidel", loop="compiled", record={"bridge": ["midspan.z"]})
    t0 = time.process_time()
    rec = m.run(duration)
    return time.process_time() - t0, rec["bridge"]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", type=Path, help="build directory A (holds Bridge.fmu, RailVehicle.fmu)")
    ap.add_argument("b", type=Path, help="build directory B")
    ap.add_argument("--vehicles", default="1,16", help="comma-separated vehicle counts, of 1, 4, 16")
    ap.add_argument("--repeat", type=int, default=9)
    a = ap.parse_args(argv)
    for n in (int(x) for x in a.vehicles.split(",")):
        stop = STOP[n]
        short = round(stop / 4 / H) * H
        best = {d: [np.inf, np.inf] for d in (a.a, a.b)}
        rec = {}
        for _ in range(a.repeat):
            for d in (a.a, a.b):
                head, _ = run(n, d, short)
                full, rec[d] = run(n, d, stop)
                best[d] = [min(best[d][0], head), min(best[d][1], full)]
        ms = {d: 1e3 * (full - head) / (stop - short) for d, (head, full) in best.items()}
        print(f"{n:2d} vehicles: ms CPU per simulated s (stepping), A {ms[a.a]:.2f}, B {ms[a.b]:.2f}, "
              f"B/A {ms[a.b] / ms[a.a]:.3f}; records bit-identical: {rec[a.a].tobytes() == rec[a.b].tobytes()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

#!/usr/bin/env python3
"""`make bench`: the performance figures of README.md ("Performance"), measured in one run and
printed as ratios (real-time factors, speed-ups against baselines measured in this same process),
so that the machine's speed and load cancel as far as they can. Benchmarks, not tests: nothing
is asserted.

1. The stepper alone (C driver build/bench/bench_stepper: physics + Newmark, no FMI, no Python)
   at 200 km/h (no contact) and 250 km/h (flange impacts), 60 s from the paper's initial state:
   ns per internal step, real-time factor, mean force iterations; in the same process, two
   baselines: newmark.c without its generated kernel (the generic index loops) and the dense
   stepper both replaced.
2. End to end from Python at 10 ms and 1 ms output intervals, 60 s at 250 km/h, every default
   output: fmpy's simulate_fmu (its recorder: what a user of fmpy alone gets), railfmu.simulate
   (fmpy's FMU2Slave, outputs read into blocks) and railfmu.stream.simulate_to_csv (to disk),
   with the share of the time the stepper itself accounts for.
3. Baselines on a short span of the same 250 km/h run (0.5 s from its hunting state at 40 s):
   the tests' numpy Newmark (what a Python user would write) and scipy's solve_ivp (LSODA and
   Radau, at the loosest tolerance whose error is no larger than ours against a fine reference),
   as speed-up factors of the stepper alone and of the FMU end to end.
4. The paper's sweep (15 speeds, 160-300 km/h, 60 s each) on all cores with railfmu.sweep, and a
   sweep on irregular track (3 speeds x 4 track seeds, 10 s each, co-simulated with Track.fmu).
5. Coupled runs: 1, 2, 4, 8, 16 vehicles on a bridge (railfmu.cosim), cost per vehicle.
6. The same crossing written as an SSP (railfmu.ssp) and run in libcosim, the Open Simulation
   Platform's engine, for 1 and 4 vehicles: its wall time (FMUs stepped in the calling thread, as
   the SSD asks, and in libcosim's default thread pool) against railfmu.cosim's Jacobi run, and
   how far the two agree.
7. A work-precision diagram of the integrators (build/bench/work_precision.png): the error of q
   (max over the 23 coordinates and the 10 ms samples, m or rad) against a fine fixed step
   (h = 2.5 us, epsilon = 1e-5 N) versus CPU time per simulated second, at 200 and 250 km/h, over
   the first 10 s and over 0.5 s from the state at 40 s (the hunting at 250 km/h): the fixed step
   at several h and the adaptive step (`tolerance`, h = 2 ms the largest step) at several
   tolerances, both timed as the stepper alone (bench_stepper; their errors from the FMU, the same
   arithmetic), and scipy's LSODA, Radau and DOP853 at several rtol (their own wall time).
8. The co-simulation master's loops, CPU time (ms) per simulated second at H = 1 ms for 1, 4
   and 16 vehicles crossing the bridge: its Python loop and its compiled loop
   (railfmu.cosim.compiled), Gauss-Seidel and Jacobi, and libcosim on the same SSP (Jacobi, FMUs
   stepped in the calling thread); whether the two loops' records are bit-identical.
9. The coupling schemes at the step where each meets 0.2 % of the monolithic reference's peak
   deck acceleration (one vehicle at 300 km/h): Gauss-Seidel at H = 0.25 ms against strong
   coupling at H = 2 ms, and strong against Gauss-Seidel at the same step.
Writes everything to --json (build/bench.json).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
import warnings
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path
from typing import Callable

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))
sys.path.insert(0, str(REPO / "tests"))      # reference_model, reference_newmark (the baselines)

SPEED = 250.0            # km/h: flange impacts
Q = [f"q[{i}]" for i in range(1, 24)]
QD = [f"qd[{i}]" for i in range(1, 24)]


def best_of(fn: Callable[[], object], repeat: int, clock: Callable[[], float] = time.perf_counter) -> float:
    """Smallest time (s, wall by default, or of `clock`) of `repeat` calls: the figure least
    disturbed by other load."""
    best = float("inf")
    for _ in range(repeat):
        t0 = clock()
        fn()
        best = min(best, clock() - t0)
    return best


def machine() -> dict:
    """What the figures were measured on."""
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        cc = subprocess.run([os.environ.get("CC", "cc"), "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        cc = "?"
    import fmpy
    import scipy
    return dict(cpu=cpu, cores=os.cpu_count(), system=f"{platform.system()} {platform.release()}", compiler=cc,
                python=platform.python_version(), numpy=np.__version__, scipy=scipy.__version__,
                fmpy=fmpy.__version__, load_average=list(os.getloadavg()))


def section(title: str) -> None:
    print(f"\n== {title}")


# ------------------------------------------------------------------------------------ 1. C ----
def run_stepper(exe: Path, *args: str) -> dict:
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        out = subprocess.run([str(exe), *args, "--json", f.name], check=True, capture_output=True, text=True).stdout
        print("  " + out.rstrip().replace("\n", "\n  "))
        return json.loads(Path(f.name).read_text())


def stepper_alone(exe: Path, duration: float, repeat: int) -> dict:
    section(f"1. the stepper alone ({exe.name}: physics + Newmark, no FMI, no Python)")
    return run_stepper(exe, "--duration", str(duration), "--repeat", str(repeat), "--speeds", "200,250")


# ---------------------------------------------------------------------------- 2. end to end ----
def end_to_end(duration: float, stepper_ns: float, repeat: int) -> dict:
    from fmpy import simulate_fmu
    from railfmu import simulate
    from railfmu.core.fmu import default_outputs, fmu_path, read_interface, unzipped_fmu
    from railfmu.core.stream import simulate_to_csv
    section(f"2. end to end from Python, {duration:g} s at {SPEED:g} km/h, every default output")
    simulate(speed_kmh=SPEED, duration=0.1, output_interval=0.01, progress=False)   # extract, load once
    out = {}
    stepper_s = stepper_ns * 1e-9 * duration / 1e-4                                    # the C figure, same run
    with tempfile.TemporaryDirectory() as tmp:
        for H in (0.01, 0.001):
            rows = {}
            drivers = {
                "fmpy.simulate_fmu (fmpy's recorder)":
                    lambda: simulate_fmu(unzipped_fmu(fmu_path()), model_description=read_interface(),
                                         stop_time=duration, output_interval=H, validate=False,
                                         start_values={"v": SPEED / 3.6}, output=default_outputs()),
                "railfmu.simulate (FMU2Slave, blocks in memory)":
                    lambda: simulate(speed_kmh=SPEED, duration=duration, output_interval=H, progress=False),
                "railfmu.stream.simulate_to_csv (FMU2Slave, CSV on disk)":
                    lambda: simulate_to_csv(Path(tmp) / "run.csv", SPEED, duration, H),
            }
            for name, fn in drivers.items():
                wall = best_of(fn, repeat if H >= 0.01 else 1)
                n = int(round(duration / H))
                rows[name] = dict(wall_s=wall, realtime_factor=duration / wall,
                                  stepper_share=stepper_s / wall,
                                  overhead_us_per_communication_step=(wall - stepper_s) / n * 1e6)
                print(f"  {H * 1e3:4g} ms  {name:58s} {wall:7.3f} s  {duration / wall:6.0f} x real time  "
                      f"(stepper {100 * stepper_s / wall:3.0f} %, the rest {(wall - stepper_s) / n * 1e6:5.1f} us "
                      f"per communication step)")
            out[f"{H * 1e3:g}ms"] = rows
    return out


# ---------------------------------------------------------------------------- 3. baselines ----
def hunting_state(at: float) -> np.ndarray:
    """q, q' (46 values) of the 250 km/h run from the paper's initial state at time `at` (s)."""
    from railfmu import simulate
    r = simulate(speed_kmh=SPEED, duration=at, output_interval=0.01, outputs=Q + QD, progress=False)
    return np.array([r[n][-1] for n in Q + QD])


def baselines(exe: Path, at: float, span: float, repeat: int) -> dict:
    import reference_model as rm
    import reference_newmark as rn
    from scipy.integrate import solve_ivp
    from railfmu import simulate
    section(f"3. baselines on {span:g} s of the same {SPEED:g} km/h run, from its state at {at:g} s (hunting)")
    y0 = hunting_state(at)
    q0, qd0 = y0[:23], y0[23:]
    sv = {f"q_start[{i + 1}]": q0[i] for i in range(23)}
    sv.update({f"qd_start[{i + 1}]": qd0[i] for i in range(23)})

    def fmu_q(**extra):
        r = simulate(speed_kmh=SPEED, duration=span, output_interval=0.01, outputs=Q, progress=False,
                     start_values={**sv, **extra})
        return np.column_stack([r[n] for n in Q])

    # accuracy: ours and the candidates against a fine Newmark (h = 2.5 us, epsilon = 1e-5 N)
    fine = fmu_q(h=2.5e-6, epsilon=1e-5, maxIterations=1000)
    check = fmu_q(h=5e-6, epsilon=1e-5, maxIterations=1000)
    ours = fmu_q()
    err_ours = float(np.abs(ours - fine).max())
    print(f"  accuracy against a fine Newmark (h = 2.5 us; its own change from 5 us: "
          f"{np.abs(check - fine).max():.2g} m): ours (h = 0.1 ms, epsilon = 0.01 N) {err_ours:.2g} m")

    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
        np.savetxt(f, y0)
        state_file = f.name
    try:
        c = run_stepper(exe, "--state", state_file, "--duration", str(span), "--speeds", str(SPEED),
                        "--repeat", str(20 * repeat), "--only-optimised")
    finally:
        os.unlink(state_file)
    ours_c = c["speeds"][0]["ns_per_step"] * 1e-9 * span / 1e-4
    ours_fmu = best_of(lambda: fmu_q(), 5 * repeat)

    p, v = rm.PAPER, SPEED / 3.6
    numpy_wall = best_of(lambda: rn.simulate_reference(p, v, span, q0=q0, qd0=qd0, record_every=100), repeat)

    Bd = np.diag(rm.mass_matrix(p))
    K, C = rm.stiffness_damping(p)

    def rhs(t, y):
        q, qd = y[:23], y[23:]
        return np.concatenate([qd, (rm.wheel_rail_forces(p, v, q, qd) - C @ qd - K @ q) / Bd])
    tt = np.arange(0.0, span + 1e-9, 0.01)
    ivp = {}
    for method in ("LSODA", "Radau"):
        ladder = []
        for rtol in (1e-3, 1e-4, 1e-5, 1e-6):
            t0 = time.perf_counter()
            sol = solve_ivp(rhs, (0.0, span), y0, method=method, rtol=rtol, atol=1e-3 * rtol, t_eval=tt)
            wall = time.perf_counter() - t0
            err = float(np.abs(sol.y[:23].T - fine).max()) if sol.status == 0 else float("inf")
            ladder.append(dict(rtol=rtol, wall_s=wall, error_m=err, nfev=int(sol.nfev)))
        ok = [r for r in ladder if r["error_m"] <= err_ours]
        pick = min(ok, key=lambda r: r["wall_s"]) if ok else min(ladder, key=lambda r: r["error_m"])
        ivp[method] = dict(ladder=ladder, chosen=pick, matches_accuracy=bool(ok))
        print(f"  solve_ivp {method:5s}: " + ", ".join(f"rtol {r['rtol']:.0e} {r['error_m']:.1g} m {r['wall_s']:.2f} s"
                                                       for r in ladder)
              + f"  -> rtol {pick['rtol']:.0e}" + ("" if ok else " (none as accurate as ours: the most accurate)"))

    res = dict(at_s=at, span_s=span, error_ours_m=err_ours, stepper_alone_s=ours_c, fmu_end_to_end_s=ours_fmu,
               numpy_newmark_s=numpy_wall, solve_ivp=ivp, stepper_mean_iterations=c["speeds"][0]["mean_iterations"])
    print(f"  per {span:g} s simulated: stepper alone {ours_c * 1e3:.2f} ms, FMU via fmpy (10 ms) {ours_fmu * 1e3:.1f} ms, "
          f"numpy Newmark {numpy_wall:.2f} s, LSODA {ivp['LSODA']['chosen']['wall_s']:.2f} s, "
          f"Radau {ivp['Radau']['chosen']['wall_s']:.2f} s")
    for name, wall in (("numpy Newmark", numpy_wall), ("solve_ivp LSODA", ivp["LSODA"]["chosen"]["wall_s"]),
                       ("solve_ivp Radau", ivp["Radau"]["chosen"]["wall_s"])):
        res[f"speedup_stepper_vs_{name.split()[-1]}"] = wall / ours_c
        res[f"speedup_fmu_vs_{name.split()[-1]}"] = wall / ours_fmu
        print(f"  speed-up over {name:16s}: stepper alone {wall / ours_c:7.0f} x, FMU end to end {wall / ours_fmu:6.0f} x")
    return res


# ---------------------------------------------------------------------- 7. work precision ----
WP_FIXED_H = (1e-4, 2e-4, 5e-4, 1e-3)                 # s; 1e-4 is the paper's
WP_TOLERANCES = (1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13)   # m or rad (the adaptive step's estimate)
WP_HMAX = 2e-3                                        # s, the adaptive step's largest
WP_RTOL = {"LSODA": (1e-5, 1e-7, 1e-9), "Radau": (1e-5, 1e-7), "DOP853": (1e-5, 1e-7, 1e-9)}


def state_at(speed_kmh: float, at: float) -> np.ndarray:
    """q, q' (46 values) at time `at` (s) of the run from the paper's initial state at `speed_kmh`;
    at 0 the initial state itself (q_start, qd_start of the model description)."""
    from railfmu import simulate
    from railfmu.core.fmu import start_values
    if at == 0.0:
        sv = start_values()
        return np.array([sv[n.replace("[", "_start[")] for n in Q + QD])
    r = simulate(speed_kmh=speed_kmh, duration=at, output_interval=0.01, outputs=Q + QD, progress=False)
    return np.array([r[n][-1] for n in Q + QD])


def work_precision(exe: Path, repeat: int, quick: bool) -> dict:
    import reference_model as rm
    from scipy.integrate import solve_ivp
    from railfmu import simulate
    from railfmu.core.errors import SimulationError
    section("7. work precision: error against h = 2.5 us versus CPU time per simulated second")
    cases = [(200.0, 0.0, 2.0 if quick else 10.0), (250.0, 0.0, 2.0 if quick else 10.0),
             (200.0, 4.0 if quick else 40.0, 0.2 if quick else 0.5), (250.0, 4.0 if quick else 40.0, 0.2 if quick else 0.5)]
    out = []
    for speed, at, span in cases:
        label = f"{speed:g} km/h, " + (f"first {span:g} s" if at == 0.0 else f"{span:g} s from {at:g} s")
        y_start = state_at(speed, at)
        y0 = y_start if at > 0.0 else None
        sv = {} if y0 is None else {**{f"q_start[{i + 1}]": y0[i] for i in range(23)},
                                    **{f"qd_start[{i + 1}]": y0[23 + i] for i in range(23)}}

        def fmu_q(**extra) -> np.ndarray:
            r = simulate(speed_kmh=speed, duration=span, output_interval=0.01, outputs=Q, progress=False,
                         start_values={**sv, **extra})
            return np.column_stack([r[n] for n in Q])
        fine = fmu_q(h=2.5e-6, epsilon=1e-5, maxIterations=1000)
        # the reference's own error, as far as halving its step shows it: no point can be judged below
        floor = float(np.abs(fmu_q(h=5e-6, epsilon=1e-5, maxIterations=1000) - fine).max())
        print(f"  {label:28s} reference h = 2.5 us against 5 us: {floor:.2g} m (the diagram's floor)")
        state_args: list[str] = []
        tmp = None
        if y0 is not None:
            tmp = tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False)
            np.savetxt(tmp, y0)
            tmp.close()
            state_args = ["--state", tmp.name]
        points = []
        try:
            def stepper_cost(*args: str) -> dict:
                with tempfile.NamedTemporaryFile(suffix=".json") as f:
                    subprocess.run([str(exe), *state_args, "--duration", str(span), "--speeds", str(speed),
                                    "--repeat", str(repeat if at == 0.0 else 10 * repeat), "--only-optimised", *args,
                                    "--json", f.name], check=True, capture_output=True, text=True)
                    return json.loads(Path(f.name).read_text())["speeds"][0]
            for h in WP_FIXED_H:
                try:
                    err = float(np.abs(fmu_q(h=h) - fine).max())
                except SimulationError:
                    points.append(dict(method="fixed", h_s=h, error_m=None, note="the force iteration did not converge"))
                    continue
                c = stepper_cost("--h", str(h))
                points.append(dict(method="fixed", h_s=h, error_m=err, cpu_ms_per_s=1e3 / c["realtime_factor"],
                                   steps=c["steps"]))
            for tol in WP_TOLERANCES:
                err = float(np.abs(fmu_q(h=WP_HMAX, tolerance=tol, hMin=1e-6) - fine).max())
                c = stepper_cost("--h", str(WP_HMAX), "--tolerance", str(tol), "--hmin", "1e-6")
                points.append(dict(method="adaptive", tolerance=tol, h_s=WP_HMAX, error_m=err,
                                   cpu_ms_per_s=1e3 / c["realtime_factor"], steps=c["steps"],
                                   rejected=c["rejected_steps"]))
        finally:
            if tmp:
                os.unlink(tmp.name)
        p, v = rm.PAPER, speed / 3.6
        Bd = np.diag(rm.mass_matrix(p))
        K, C = rm.stiffness_damping(p)

        def rhs(t, y):
            q, qd = y[:23], y[23:]
            return np.concatenate([qd, (rm.wheel_rail_forces(p, v, q, qd) - C @ qd - K @ q) / Bd])
        tt = np.arange(0, int(round(span / 0.01)) + 1) * 0.01       # the samples simulate returns, t = 0 included
        for method, rtols in WP_RTOL.items():
            for rtol in rtols if not quick else rtols[:1]:
                t0 = time.process_time()
                sol = solve_ivp(rhs, (0.0, span), y_start, method=method, rtol=rtol, atol=1e-3 * rtol, t_eval=tt)
                cpu = time.process_time() - t0
                err = float(np.abs(sol.y[:23].T - fine).max()) if sol.status == 0 else None
                points.append(dict(method=method, rtol=rtol, error_m=err, cpu_ms_per_s=1e3 * cpu / span,
                                   nfev=int(sol.nfev)))
        paper = next(q for q in points if q["method"] == "fixed" and q["h_s"] == 1e-4)
        ok = [q for q in points if q["method"] == "adaptive" and q["error_m"] <= paper["error_m"]]
        best = min(ok, key=lambda q: q["cpu_ms_per_s"]) if ok else None
        gain = paper["cpu_ms_per_s"] / best["cpu_ms_per_s"] if best else None
        for q in points:
            what = (f"h = {q['h_s']:g} s" if q["method"] == "fixed" else f"tolerance {q['tolerance']:g}"
                    if q["method"] == "adaptive" else f"rtol {q['rtol']:g}")
            e = "failed" if q.get("error_m") is None else f"{q['error_m']:.2g} m"
            cost = f"{q['cpu_ms_per_s']:.3g} ms/s" if "cpu_ms_per_s" in q else ""
            print(f"  {label:28s} {q['method']:8s} {what:18s} error {e:10s} {cost}")
        print(f"  {label:28s} -> at the paper's error ({paper['error_m']:.2g} m) the adaptive step costs "
              + (f"{gain:.2f} x less (tolerance {best['tolerance']:g})" if best else "more at every tolerance tried"))
        out.append(dict(speed_kmh=speed, start_s=at, span_s=span, label=label, points=points, reference_floor_m=floor,
                        paper_error_m=paper["error_m"], paper_cpu_ms_per_s=paper["cpu_ms_per_s"],
                        adaptive_gain_at_paper_error=gain,
                        adaptive_best_tolerance=best["tolerance"] if best else None))
    plot_work_precision(out, REPO / "build" / "bench" / "work_precision.png")
    return dict(cases=out)


def plot_work_precision(cases: list[dict], png: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    style = {"fixed": "o-", "adaptive": "s-", "LSODA": "^--", "Radau": "v--", "DOP853": "d--"}
    for ax, case in zip(axes.flat, cases):
        for method, mk in style.items():
            pts = [q for q in case["points"] if q["method"] == method and q.get("error_m") and "cpu_ms_per_s" in q]
            if pts:
                ax.loglog([q["cpu_ms_per_s"] for q in pts], [q["error_m"] for q in pts], mk,
                          label=method + (" (stepper alone)" if method in ("fixed", "adaptive") else " (scipy)"))
        ax.axhline(case["paper_error_m"], color="grey", lw=0.8, ls=":", label="the paper's h = 0.1 ms")
        ax.axhline(case["reference_floor_m"], color="red", lw=0.8, ls="-.", label="reference: 2.5 us vs 5 us")
        ax.set_title(case["label"])
        ax.set_xlabel("CPU time per simulated second, ms")
        ax.set_ylabel("max error of q against h = 2.5 us, m")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    plt.close(fig)
    print(f"  wrote {png}")


# -------------------------------------------------------------------------------- 4. sweep ----
def paper_sweep(duration: float) -> dict:
    section(f"4. the paper's sweep: 15 speeds 160-300 km/h, {duration:g} s each, all {os.cpu_count()} cores")
    try:
        from railfmu.analyses.sweep import sweep
        from railfmu.core.validation import speed_grid
    except ImportError:
        print("  railfmu.sweep is not available")
        return dict(available=False)
    speeds = speed_grid(160, 300, 10, include_end=False)
    n = os.cpu_count() or 1
    # where the pool's time goes besides the cases: a fresh interpreter's imports, and the time
    # until a pool of n spawned workers (with the sweep's worker set-up) answers a no-op
    imports = {}
    # railfmu's sweep module, the worker's extra import (scipy.linalg's LAPACK) and, for comparison,
    # scipy.signal, which the EN filter took before it was written with LAPACK
    for mod in ("railfmu.analyses.sweep", "scipy.linalg.lapack", "scipy.signal"):
        code = (f"import time, numpy, {mod.split('.')[0]}; t = time.perf_counter(); import {mod}; "
                "print(time.perf_counter() - t)") if mod.startswith("scipy") else \
               f"import time; t = time.perf_counter(); import {mod}; print(time.perf_counter() - t)"
        imports[mod] = float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                                            env=dict(os.environ, PYTHONPATH=str(REPO / "python"))).stdout)
    try:
        from railfmu.analyses.sweep import _worker_init
        from concurrent.futures import ProcessPoolExecutor
        import multiprocessing
        t0 = time.perf_counter()
        with ProcessPoolExecutor(n, mp_context=multiprocessing.get_context("spawn"), initializer=_worker_init) as ex:
            list(ex.map(abs, range(n)))
        startup = time.perf_counter() - t0
    except ImportError:
        startup = float("nan")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        rows = sweep(speeds, tmp, duration=duration, window=min(10.0, duration / 2), workers=n, progress=False)
        wall = time.perf_counter() - t0
    per_case = [float(x) for x in rows["elapsed_s"]] if "elapsed_s" in rows.dtype.names else []
    errors = [e for e in rows["error"] if e] if "error" in rows.dtype.names else []
    serial = sum(per_case)
    ideal = max(serial / n, max(per_case) if per_case else 0.0)
    print(f"  {len(speeds)} cases in {wall:.2f} s wall ({len(speeds) * duration / wall:.0f} x real time overall); "
          f"the cases' own times add up to {serial:.2f} s (longest {max(per_case):.2f} s), so the pool gives "
          f"{serial / wall:.2f} x on {n} cores" + (f"; {len(errors)} cases FAILED" if errors else ""))
    print(f"  where the rest goes: a pool of {n} workers answers after {startup:.2f} s (imports in a fresh "
          f"interpreter: railfmu's sweep {imports['railfmu.analyses.sweep']:.2f} s, then scipy.linalg.lapack "
          f"{imports['scipy.linalg.lapack']:.2f} s, where scipy.signal would take {imports['scipy.signal']:.2f} s); "
          f"the cases alone would need {ideal:.2f} s on {n} cores, leaving "
          f"{wall - ideal - startup:.2f} s of imbalance and the main process's own work")
    out = dict(available=True, cases=len(speeds), wall_s=wall, sum_case_s=serial, parallel_speedup=serial / wall,
               failed=len(errors), pool_startup_s=startup, import_s=imports, ideal_wall_s=ideal,
               rest_s=wall - ideal - startup)
    # the same tool on irregular track: speeds x track seeds, each case co-simulated with Track.fmu
    t_speeds, seeds, t_dur = [200.0, 250.0, 300.0], list(range(1, 5)), min(duration, 10.0)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        rows = sweep(t_speeds, tmp, duration=t_dur, window=t_dur / 2, workers=os.cpu_count(), progress=False,
                     track="high", seeds=seeds)
        wall = time.perf_counter() - t0
    n = len(rows)
    bad = sum(1 for e in rows["error"] if e)
    print(f"  on irregular track ('high', H = 1 ms): {len(t_speeds)} speeds x {len(seeds)} seeds, {t_dur:g} s each: "
          f"{n} cases in {wall:.2f} s wall ({n * t_dur / wall:.0f} x real time overall, "
          f"{float(np.sum(rows['elapsed_s'])) / n * 1e3 / t_dur:.0f} ms per simulated s per case)"
          + (f"; {bad} cases FAILED" if bad else ""))
    out["track"] = dict(cases=n, duration_s=t_dur, wall_s=wall, sum_case_s=float(np.sum(rows["elapsed_s"])), failed=bad)
    return out


# ---------------------------------------------------------------------------- 5. coupling ----
def coupling(repeat: int, sizes=(1, 2, 4, 8, 16)) -> dict:
    section("5. trains of 1-16 vehicles passing a bridge (railfmu.cosim, H = 1 ms, Gauss-Seidel), "
            f"{SPEED:g} km/h, until the last wheelset has left it")
    try:
        from railfmu.cosim import cosimulate
    except ImportError:
        print("  railfmu.cosim is not available")
        return dict(available=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cosimulate(1, SPEED, 0.2, bridge=True)                         # extract and load the FMUs once
        runs = {}
        for n in sizes:
            dur = cosimulate(n, SPEED, None, bridge=True).info["duration"]
            wall = best_of(lambda: cosimulate(n, SPEED, None, bridge=True), repeat)
            runs[n] = dict(duration_s=dur, wall_s=wall, wall_per_simulated_s=wall / dur)
    n = np.array(sizes, float)
    cost = np.array([runs[k]["wall_per_simulated_s"] for k in sizes])
    b, a = np.polyfit(n, cost, 1)                                          # cost = a + b n
    for k in sizes:
        r = runs[k]
        r["cost_vs_one"] = r["wall_per_simulated_s"] / runs[sizes[0]]["wall_per_simulated_s"]
        r["linear_fit_residual"] = r["wall_per_simulated_s"] / (a + b * k) - 1
        print(f"  {k:2d} vehicles: {r['duration_s']:5.2f} s simulated in {r['wall_s']:6.3f} s, "
              f"{1e3 * r['wall_per_simulated_s']:7.1f} ms per simulated s = {r['cost_vs_one']:5.2f} x one vehicle's "
              f"(linear fit {100 * r['linear_fit_residual']:+5.1f} %)")
    print(f"  linear fit: {1e3 * a:.1f} ms + {1e3 * b:.1f} ms per vehicle, per simulated second")
    return dict(available=True, runs=runs, fit_fixed_ms=1e3 * a, fit_per_vehicle_ms=1e3 * b)


# ------------------------------------------------------------------- 7. coupling schemes ----
def coupling_schemes(repeat: int) -> dict:
    """Strong coupling against Gauss-Seidel at the steps where each meets 0.2 % of the monolithic
    reference's peak deck acceleration (README, Coupling schemes): one vehicle at 300 km/h over
    the default bridge, 0.8 s; the ratio of their times in this process."""
    section("9. coupling schemes: one vehicle at 300 km/h, 0.8 s; Gauss-Seidel at H = 0.25 ms against strong "
            "coupling at H = 2 ms (each the step at which it meets 0.2 % of the peak deck acceleration)")
    try:
        from railfmu.cosim import cosimulate
    except ImportError:
        print("  railfmu.cosim is not available")
        return dict(available=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cosimulate(1, 300.0, 0.2, bridge=True)                        # extract and load the FMUs once
        gs = best_of(lambda: cosimulate(1, 300.0, 0.8, bridge=True, H=2.5e-4), repeat)
        strong_run = cosimulate(1, 300.0, 0.8, bridge=True, H=2e-3, method="strong")
        strong = best_of(lambda: cosimulate(1, 300.0, 0.8, bridge=True, H=2e-3, method="strong"), repeat)
        gs_same = best_of(lambda: cosimulate(1, 300.0, 0.8, bridge=True, H=2e-3), repeat)
    st = strong_run.info["strong"]
    out = dict(available=True, gauss_seidel_025ms_s=gs, strong_2ms_s=strong, gauss_seidel_2ms_s=gs_same,
               strong_vs_gauss_seidel_at_the_bound=strong / gs, strong_vs_gauss_seidel_same_step=strong / gs_same,
               strong_mean_iterations=st["iterations"] / st["steps"])
    print(f"  Gauss-Seidel 0.25 ms {gs:.3f} s, strong 2 ms {strong:.3f} s ({out['strong_mean_iterations']:.2f} "
          f"iterations per step): {out['strong_vs_gauss_seidel_at_the_bound']:.2f} x; at the same 2 ms step strong "
          f"costs {out['strong_vs_gauss_seidel_same_step']:.1f} x Gauss-Seidel")
    return out


# ------------------------------------------------------------------------ 6. SSP in libcosim ----
def ssp_stop_time(ssp: Path) -> float:
    """The stop time (s) of an SSP file's default experiment."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    return float(root.find("{http://ssp-standard.org/SSP1/SystemStructureDescription}DefaultExperiment")
                 .get("stopTime"))


def libcosim_ssp(repeat: int, sizes=(1, 4)) -> dict:
    section(f"6. the bridge crossing as an SSP in libcosim (fixed-step Jacobi, H = 1 ms), {SPEED:g} km/h, "
            "against railfmu.cosim's Jacobi run")
    try:
        from libcosimpy.CosimEnums import CosimVariableType
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimObserver import CosimObserver
        from railfmu.cosim import cosimulate
        from railfmu.cosim.ssp import write_ssp
    except ImportError as exc:
        print(f"  not available: {exc}")
        return dict(available=False)
    H = 1e-3
    # FATAL: its FMI Library reports each FMU's `time` (independent, no start, as FMI 2.0 requires)
    # as an error at every load, which would flood the bench's output
    log_output_level(CosimLogLevel.FATAL)
    out = {}
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for n in sizes:
            ssp = write_ssp(Path(tmp) / f"train{n}.ssp", n, SPEED, bridge=True, H=H)
            stop = ssp_stop_time(ssp)
            steps = int(round(stop / H))
            watch = [("bridge", "midspan.z")] + [(f"vehicle{k + 1:02d}", "wheelset[1].railFz") for k in range(n)]
            stepping = []

            def run(pool: bool) -> dict:
                # a step size given to libcosimpy replaces the SSD's algorithm by one with the default pool
                ex = (CosimExecution.from_ssp_file(str(ssp), step_size=int(round(H * 1e9))) if pool
                      else CosimExecution.from_ssp_file(str(ssp)))
                obs = CosimObserver.create_time_series(buffer_size=steps + 1)
                ex.add_observer(obs)
                refs = {}
                for inst, name in watch:
                    idx = ex.slave_index_from_instance_name(inst)
                    vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}[name]
                    obs.start_time_series(idx, vr, CosimVariableType.REAL)
                    refs[inst, name] = (idx, vr)
                t1 = time.perf_counter()
                ex.simulate_until(int(round(stop * 1e9)))
                t2 = time.perf_counter()
                stepping.append(t2 - t1)
                return {k: np.array(obs.time_series_real_samples(i, v, from_step=1, sample_count=steps)[2])
                        for k, (i, v) in refs.items()}

            samples = run(False)
            calling = best_of(lambda: run(False), repeat)
            run_only = min(stepping)
            pool = best_of(lambda: run(True), repeat)
            ours = cosimulate(n, SPEED, stop, bridge=True, H=H, method="jacobi")
            jacobi = best_of(lambda: cosimulate(n, SPEED, stop, bridge=True, H=H, method="jacobi"), repeat)
            # the same with only the outputs libcosim observes recorded (the default records 60 per vehicle)
            same = dict(vehicle_record=["wheelset[1].railFz"], bridge_record=["midspan.z"])
            jacobi_same = best_of(lambda: cosimulate(n, SPEED, stop, bridge=True, H=H, method="jacobi", **same),
                                  repeat)
            worst = 0.0
            for (inst, name), values in samples.items():
                ref = (ours.bridge if inst == "bridge" else ours.vehicles[int(inst[-2:]) - 1])[name]
                worst = max(worst, float(np.max(np.abs(values - ref[1:])) / np.max(np.abs(ref))))
            out[n] = dict(duration_s=stop, libcosim_wall_s=calling, libcosim_run_s=run_only,
                          libcosim_pool_wall_s=pool, cosim_jacobi_wall_s=jacobi,
                          cosim_jacobi_same_outputs_wall_s=jacobi_same, max_rel_diff=worst)
            print(f"  {n:2d} vehicles, {stop:.3f} s simulated: libcosim {calling:.3f} s ({run_only:.3f} s stepping), "
                  f"with its thread pool {pool:.3f} s; railfmu.cosim Jacobi {jacobi:.3f} s ({jacobi_same:.3f} s "
                  f"recording the same outputs); agreement {worst:.1e} of peak (midspan deflection, wheel loads)")
    return dict(available=True, runs=out)


# ----------------------------------------------------------------------- 7. the master's loops ----
def cpu_of(fn: Callable[[], object], repeat: int) -> float:
    """Smallest CPU time (s, every thread of the process) of `repeat` calls."""
    return best_of(fn, repeat, time.process_time)


#: the compiled loop's targets at H = 1 ms: CPU ms per simulated second for 1 and 16 vehicles
LOOP_TARGETS_MS = {1: 5.0, 16: 70.0}


def master_loops(repeat: int, sizes=(1, 4, 16)) -> dict:
    section(f"8. the co-simulation master's loops, {SPEED:g} km/h, H = 1 ms, until the last wheelset has left the "
            "bridge: CPU ms per simulated second (the stepping only: a full run less one of its first quarter)")
    from railfmu.cosim import Master, build_system
    from railfmu.cosim.compiled import load_library
    from railfmu.cosim.ssp import write_ssp
    from railfmu.core.units import KMH
    if load_library() is None:
        print("  the compiled loop is not built (make fmus)")
        return dict(available=False)
    try:
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        log_output_level(CosimLogLevel.FATAL)
    except ImportError as exc:
        print(f"  libcosim not available: {exc}")
        CosimExecution = None
    H = 1e-3
    out = {}
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for n in sizes:
            ssp = write_ssp(Path(tmp) / f"train{n}.ssp", n, SPEED, bridge=True, H=H)
            stop = ssp_stop_time(ssp)
            record = {"bridge": ["midspan.z"], **{f"vehicle{k + 1:02d}": ["wheelset[1].railFz"] for k in range(n)}}
            row: dict = dict(duration_s=stop)
            results = {}

            # the stepping alone: a full run less a run of the first quarter, so that the setup
            # (instantiation, loading, freeing; its cost scatters by milliseconds) cancels
            short = round(stop / 4 / H) * H
            # a small train's run is a few ms of CPU, which a page fault or a collection moves by
            # a tenth: more repeats for it, so that the best of them is the run's own cost
            reps = repeat * max(1, 8 // n)
            for method in ("gauss-seidel", "jacobi"):
                for loop in ("python", "compiled"):
                    def run(duration: float, loop=loop, method=method):
                        comps, conns, _ = build_system(n, SPEED / KMH, bridge=True)
                        m = Master(comps, conns, H=H, method=method, loop=loop, record=record)
                        results[loop, method] = m.run(duration)
                    head = cpu_of(lambda: run(short), reps)
                    total = cpu_of(lambda: run(stop), reps)
                    row[f"{loop}_{method}_ms_per_s"] = 1e3 * total / stop
                    row[f"{loop}_{method}_stepping_ms_per_s"] = 1e3 * (total - head) / (stop - short)
                    if loop == "compiled" and method == "gauss-seidel":   # what is left of the full run
                        row["setup_ms"] = 1e3 * (total - (total - head) / (stop - short) * stop)
                same = all(results["python", method][k].tobytes() == results["compiled", method][k].tobytes()
                           for k in record)
                row[f"bit_identical_{method}"] = same
            if CosimExecution is not None:
                def libcosim():
                    # the same span as ours: the first quarter untimed (its initialisation in it)
                    ex = CosimExecution.from_ssp_file(str(ssp))
                    ex.simulate_until(int(round(short * 1e9)))
                    t0 = time.process_time()
                    ex.simulate_until(int(round(stop * 1e9)))
                    return time.process_time() - t0
                libcosim()
                row["libcosim_jacobi_ms_per_s"] = 1e3 * min(libcosim() for _ in range(reps)) / (stop - short)
            out[n] = row
            lc = row.get("libcosim_jacobi_ms_per_s", float("nan"))
            st = {k: row[f"{k}_stepping_ms_per_s"] for k in ("python_gauss-seidel", "python_jacobi",
                                                               "compiled_gauss-seidel", "compiled_jacobi")}
            print(f"  {n:2d} vehicles, {stop:.3f} s (setup {row['setup_ms']:.1f} ms), stepping only: Python loop GS "
                  f"{st['python_gauss-seidel']:6.1f}, Jacobi {st['python_jacobi']:6.1f}; compiled GS "
                  f"{st['compiled_gauss-seidel']:6.1f}, Jacobi {st['compiled_jacobi']:6.1f}; libcosim Jacobi {lc:6.1f}; "
                  f"with setup: compiled GS {row['compiled_gauss-seidel_ms_per_s']:6.1f}; bit-identical "
                  f"{'yes' if row['bit_identical_gauss-seidel'] and row['bit_identical_jacobi'] else 'NO'}")
    # the targets for the compiled loop (ms CPU per simulated second, stepping, Gauss-Seidel)
    targets = {n: ms for n, ms in LOOP_TARGETS_MS.items() if n in out}
    for n, ms in targets.items():
        got = out[n]["compiled_gauss-seidel_stepping_ms_per_s"]
        print(f"  target, {n:2d} vehicle{'s' if n > 1 else ' '}: {ms:g} ms or less; compiled GS {got:.2f} ms "
              f"({got / ms:.2f} of it: {'met' if got <= ms else 'missed'})")
    return dict(available=True, H_s=H, runs=out, targets_ms_per_s=targets)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stepper", type=Path, default=REPO / "build" / "bench" / "bench_stepper")
    ap.add_argument("--json", type=Path, default=REPO / "build" / "bench.json")
    ap.add_argument("--quick", action="store_true", help="short runs (checks that the bench works; figures are rough)")
    ap.add_argument("--only", choices=["work_precision", "master_loops"],
                    help="run this section alone (merged into --json)")
    a = ap.parse_args(argv)
    if a.only is None and not a.stepper.exists():
        raise SystemExit(f"{a.stepper} does not exist: `make bench` builds it")
    duration = 6.0 if a.quick else 60.0
    repeat = 1 if a.quick else 3
    info = machine()
    if a.only == "master_loops":
        res = json.loads(a.json.read_text()) if a.json.exists() else dict(machine=info)
        res["master_loops"] = master_loops(1 if a.quick else 5, (1, 4) if a.quick else (1, 4, 16))
        res["master_loops"]["machine"] = info
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(res, indent=2))
        print(f"\nwrote {a.json}")
        return 0
    print(f"machine: {info['cpu']}, {info['cores']} cores, {info['system']}; {info['compiler']}; "
          f"python {info['python']}, numpy {info['numpy']}, scipy {info['scipy']}, fmpy {info['fmpy']}; "
          f"load average {info['load_average'][0]:.2f}")
    t0 = time.perf_counter()
    res = dict(machine=info)
    if a.only == "work_precision":
        res["work_precision"] = work_precision(a.stepper, repeat, a.quick)
        res["bench_wall_s"] = time.perf_counter() - t0
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(res, indent=2))
        print(f"\nwrote {a.json} ({res['bench_wall_s']:.0f} s)")
        return 0
    res["stepper_alone"] = stepper_alone(a.stepper, duration, repeat)
    ns250 = next(s["ns_per_step"] for s in res["stepper_alone"]["speeds"] if s["speed_kmh"] == SPEED)
    res["end_to_end"] = end_to_end(duration, ns250, repeat)
    res["baselines"] = baselines(a.stepper, 4.0 if a.quick else 40.0, 0.2 if a.quick else 0.5, repeat)
    res["sweep"] = paper_sweep(duration)
    res["coupling"] = coupling(1 if a.quick else 2, (1, 2, 4) if a.quick else (1, 2, 4, 8, 16))
    res["libcosim_ssp"] = libcosim_ssp(1 if a.quick else 5)
    res["coupling_schemes"] = coupling_schemes(1 if a.quick else 5)
    res["work_precision"] = work_precision(a.stepper, repeat, a.quick)
    res["master_loops"] = master_loops(1 if a.quick else 5, (1, 4) if a.quick else (1, 4, 16))
    res["machine"]["load_average_end"] = list(os.getloadavg())
    res["bench_wall_s"] = time.perf_counter() - t0
    a.json.parent.mkdir(parents=True, exist_ok=True)
    a.json.write_text(json.dumps(res, indent=2))
    print(f"\nwrote {a.json} ({res['bench_wall_s']:.0f} s; load average at the end "
          f"{res['machine']['load_average_end'][0]:.2f}: figures from a loaded machine are pessimistic)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""One run of the vehicle streamed to disk, summarised as it goes (`run_to_csv`).

The CSV grows with the run; the memory does not: the samples pass through in blocks
(railfmu.core.stream.iter_blocks), the summary keeps running maxima and the last `window` s only,
and the history kept for a figure is thinned to at most `keep_points` rows. The summary equals
railfmu.analyses.metrics.summarize of the whole run held in memory."""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..core.fmu import WHEELSETS, all_outputs, resolve, unit_of, variable_map
from ..core.stream import iter_blocks, written_blocks
from ..core.validation import positive_int, whole_steps
from .assessment import y_over_q
from .metrics import summarize

#: the outputs a run's figure needs (the paper's Figs. 10-21: q1, q2, q19, q23)
HISTORY = ("q[1]", "q[2]", "q[19]", "q[23]")


@dataclass
class StreamedRun:
    """What run_to_csv hands back: the CSV and its units file, the summary (units in the key
    names: m, Hz, s), the thinned history (structured array, 'time' in s and the HISTORY outputs
    in SI units), the number of samples written, and the safety record: the rows of the run where
    a wheel's Q, Y/Q or flange force is extreme, plus its first and last rows, from which
    assessment.wheel_safety gives what it gives for the whole run (None when the outputs
    written leave out a wheel's P_, P_h or F_y)."""
    csv: Path
    units: Path
    summary: dict
    history: np.ndarray
    samples: int
    safety_record: np.ndarray | None = None


def _extreme_rows(block: np.ndarray, names: Sequence[str]) -> list[int]:
    """The rows of a block (time in column 0, then the outputs `names`) where some wheel's Q is lowest,
    its Y/Q (with Q > 0) or flange force P_h highest, and the last row: assessment.wheel_safety of
    these rows of every block gives what it gives for the whole run, without keeping the run."""
    rows = {len(block) - 1}
    rec = _structured(block, names)
    for j in WHEELSETS:
        with np.errstate(divide="ignore", invalid="ignore"):
            yq = y_over_q(rec, j)
        for i, r in enumerate(yq, start=1):
            Q = rec[f"wheelset[{j}].P_{i}"]
            rows.add(int(np.argmin(Q)))
            rows.add(int(np.argmax(rec[f"wheelset[{j}].P_h{i}"])))
            loaded = Q > 0
            if np.any(loaded):
                rows.add(int(np.argmax(np.where(loaded, r, -np.inf))))
    return sorted(rows)


def units_path(csv: Path | str) -> Path:
    """The companion file of a result CSV that names each column's unit: NAME.csv -> NAME_units.csv."""
    csv = Path(csv)
    return csv.with_name(csv.stem + "_units.csv")


def write_units(csv: Path | str, names: Sequence[str], fmu: Path | str | None = None) -> Path:
    """Write the units file of `csv` (columns 'column,unit'; time in s, each output's unit from
    the model description, '1' for a dimensionless one)."""
    byname = variable_map(fmu)
    path = units_path(csv)
    lines = ["column,unit", "time,s"] + [f"{n},{unit_of(byname[n])}" for n in names]
    path.write_text("\n".join(lines) + "\n")
    return path


def run_to_csv(path: Path | str, speed_kmh: float = 250.0, duration: float = 60.0, output_interval: float = 0.01,
               start_values: Mapping[str, float] | None = None, *, window: float = 10.0,
               outputs: Sequence[str] | None = None, fmu: Path | str | None = None,
               keep_points: int = 20000, block_rows: int = 1024, progress: bool = False,
               fmi_version: int | None = None) -> StreamedRun:
    """Run the vehicle FMU on the paper's straight rigid track, writing every sample to the CSV
    file `path` as it comes (header ``time,<outputs>``, SI units; the units in NAME_units.csv),
    and summarise the run as metrics.summarize does (window: the summarised last part, s).

    speed_kmh: service speed, km/h. duration, output_interval: s. start_values: SI, by name.
    outputs: default every output of the FMU (qdd included). keep_points: most rows of the
    history kept for a figure. fmi_version: 2 or 3, the FMI version of the FMU to run (None: that
    of `fmu`, or the FMI 2.0 build). On failure (SimulationError) or interruption the rows finished so
    far stay in the file and the exception propagates."""
    path = Path(path)
    fmu_path = resolve(fmu, 2 if fmi_version is None else fmi_version)
    # the scalar names and units: the FMI 2.0 description's (the FMI 3.0 FMU's arrays are read by them)
    described = resolve(fmu)
    names = list(outputs) if outputs is not None else all_outputs(described)
    missing = [n for n in HISTORY + ("q[1]",) if n not in names]
    if missing:
        raise ValueError(f"outputs: a run's summary and figure need {', '.join(dict.fromkeys(missing))}")
    steps = whole_steps(duration, output_interval)
    positive_int("keep_points", keep_points)
    stride = max(1, math.ceil((steps + 1) / keep_points))
    col = {n: k + 1 for k, n in enumerate(names)}
    flange_cols = [col[f"wheelset[{j}].P_h{s}"] for j in WHEELSETS for s in (1, 2)
                   if f"wheelset[{j}].P_h{s}" in col]
    hist_cols = [0] + [col[n] for n in HISTORY]
    # the wheel-rail safety figures need every wheel's P_, P_h and F_y (the default: every output)
    safety_names = [f"wheelset[{j}].{n}{i}" for j in WHEELSETS for i in (1, 2) for n in ("P_", "P_h", "F_y")]
    keeps_safety = all(n in col for n in safety_names)
    extremes: list[np.ndarray] = []
    tail: list[np.ndarray] = []
    hist: list[np.ndarray] = []
    max_q1, flange, written = 0.0, False, 0
    units = write_units(path, names, described)
    bar = None
    if progress:
        from tqdm import tqdm        # optional display, imported only when a bar is shown
        bar = tqdm(total=float(duration), unit="s sim", leave=False,
                   bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} s [{elapsed}<{remaining}]")
    try:
        blocks = iter_blocks(speed_kmh, duration, output_interval, start_values=start_values, outputs=names, fmu=fmu_path,
                             block_rows=block_rows, fmi_version=fmi_version)
        for block in written_blocks(path, names, blocks):
            first = (-written) % stride
            hist.append(block[first::stride, hist_cols])
            written += len(block)
            max_q1 = max(max_q1, float(np.max(np.abs(block[:, col["q[1]"]]))))
            flange = flange or bool(flange_cols and np.any(block[:, flange_cols] > 0))
            if keeps_safety:
                extremes.append(block[[0] if not extremes else []])   # the run's first row
                extremes.append(block[_extreme_rows(block, names)])
            tail.append(block)
            t_end = block[-1, 0]
            while len(tail) > 1 and tail[1][0, 0] <= t_end - window:
                tail.pop(0)         # the blocks wholly before the last `window` s
            if bar is not None:
                bar.n = float(t_end)
                bar.refresh()
    finally:
        if bar is not None:
            bar.close()
    s = summarize(_structured(np.vstack(tail), names), window)
    summary = dict(max_abs_q1_m=max_q1, max_abs_q1_window_m=s["max_abs_q1_window"],
                   rms_q1_window_m=s["rms_q1_window"], flange_contact=flange,
                   flange_contact_window=s["flange_contact_window"], frequency_hz=s["frequency_hz"],
                   window_s=s["window_s"])
    history = _structured(np.vstack(hist), list(HISTORY))
    safety = _structured(np.vstack(extremes), names) if keeps_safety else None
    return StreamedRun(csv=path, units=units, summary=summary, history=history, samples=written,
                       safety_record=safety)


def _structured(data: np.ndarray, names: Sequence[str]) -> np.ndarray:
    out = np.empty(len(data), dtype=[("time", float)] + [(n, float) for n in names])
    for k, n in enumerate(["time"] + list(names)):
        out[n] = data[:, k]
    return out

"""Single runs of the vehicle FMU, held in memory (`simulate`)."""
from __future__ import annotations

from pathlib import Path
from typing import Iterable, Mapping

import numpy as np

from .fmu import default_outputs, fmi_version_for, resolve, variable_map
from .stream import iter_blocks


def simulate(speed_kmh: float = 250.0, duration: float = 60.0, output_interval: float = 0.01, *,
             start_values: Mapping[str, float] | None = None, outputs: Iterable[str] | None = None,
             fmu: Path | str | None = None, progress: bool | None = None,
             input=None, fmi_version: int | str | None = None) -> np.ndarray:
    """Run the vehicle FMU on the paper's straight rigid track (or with `input` rail motion).

    speed_kmh: service speed v-bar in km/h (overrides any ``v`` in start_values, which is m/s).
    duration: simulated time, s, a whole number of output intervals.
    output_interval: communication step and sampling interval, s.
    start_values: parameters and initial state by model-description name, SI units.
    outputs: names to record (default: q, qd and every wheelset output).
    input: rail motion signals as fmpy takes them (a structured array with 'time' and input names).
    progress: show a progress bar (default: when the run is longer than 5 s simulated).
    fmi_version: 2 (build/RailVehicle.fmu) or 3 (build/fmi3/RailVehicle.fmu, the same model as an
    FMI 3.0 FMU; the same names, q[k] being element k of its array q, and the same numbers);
    None (default): the version of `fmu`, or 2 without one.
    Returns a numpy structured array with a 'time' field (s) and one field per output (float64,
    int32 for Integer outputs). Raises ValueError for bad arguments and SimulationError when the
    FMU fails (its message carries the FMU's last log lines).

    The FMU is stepped by railfmu.core.stream.iter_blocks, which reads the outputs straight into
    preallocated blocks (several times cheaper per sample than fmpy's simulate_fmu recorder; the
    same samples)."""
    version = fmi_version_for(fmu, fmi_version)
    path = resolve(fmu, version)
    names = list(outputs) if outputs is not None else default_outputs(path)
    byname = variable_map(path)
    if progress is None:
        progress = isinstance(duration, (int, float)) and duration > 5.0
    bar = None
    if progress:
        from tqdm import tqdm        # optional display, imported only when a bar is shown
        bar = tqdm(total=float(duration), unit="s sim", leave=False,
                   bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} s [{elapsed}<{remaining}]")
    blocks = []
    try:
        for block in iter_blocks(speed_kmh, duration, output_interval, start_values=start_values, outputs=names, fmu=path, input=input,
                                 block_rows=max(1, min(4096, int(round(1.0 / output_interval))))
                                 if isinstance(output_interval, (int, float)) and output_interval > 0 else 1024,
                                 fmi_version=version):
            blocks.append(block)
            if bar is not None:
                bar.n = float(block[-1, 0])
                bar.refresh()
    finally:
        if bar is not None:
            bar.close()
    data = np.vstack(blocks)
    dtype = [("time", np.float64)] + [(n, np.int32 if byname[n].type in ("Integer", "Enumeration") else np.float64)
                                      for n in names]
    res = np.empty(len(data), dtype=dtype)
    for k, (n, _) in enumerate(dtype):
        res[n] = data[:, k]
    return res

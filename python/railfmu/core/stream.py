"""Streaming runs: the vehicle FMU stepped through the instance layer (railfmu.core.instance) and
its results handed out, or written to disk, as they are produced, so that memory does not grow
with the simulated duration.

fmpy's ``simulate_fmu`` keeps every sample in Python lists and then copies them into one numpy
array (a long run is held twice), and its recorder costs tens of microseconds per sample. Here a
fixed block of ``block_rows`` samples is filled through the raw ``fmi2GetReal`` call (no
per-sample Python lists; the FMI 3.0 FMU through its arrays): ``iter_blocks`` yields the blocks (``railfmu.simulate`` stacks them into
its result), ``simulate_to_csv`` appends each to a CSV file as soon as it is full, so that its
memory is one block, whatever the duration.

Communication points are ``k * output_interval`` (fmpy's grid); with ``input``, the rail signals
are applied at the start of each communication step, as fmpy does, but communication steps are
not split at input events.
"""
from __future__ import annotations

from pathlib import Path
from typing import Iterable, Iterator, Mapping, Sequence

import numpy as np
from fmpy.simulation import Input

from .errors import SimulationError
from .fmu import default_outputs, fmi_version_for, resolve
from .instance import open_instance
from .results import CSV_FORMAT
from .units import KMH
from .validation import positive_int, speed_kmh_value, whole_steps


def iter_blocks(speed_kmh: float = 250.0, duration: float = 60.0, output_interval: float = 0.01, *,
                start_values: Mapping[str, float] | None = None, outputs: Iterable[str] | None = None,
                fmu: Path | str | None = None, input: np.ndarray | None = None,
                block_rows: int = 1024, fmi_version: int | str | None = None) -> Iterator[np.ndarray]:
    """Run the vehicle FMU and yield its samples in blocks of at most `block_rows` rows.

    Arguments as railfmu.simulate (speed in km/h, times in s, SI start values, the FMI version
    of the FMU, 2 or 3, None for that of `fmu`). Each block is a
    float64 array of shape (rows, 1 + len(outputs)): column 0 is time (s), then the outputs in
    the given order (Integer and Boolean outputs as numbers). The first block starts at t = 0.
    The block is a fresh array each time (the caller may keep it). Raises ValueError
    (ParameterError) for bad arguments and SimulationError when the FMU fails (with its last log
    lines); the samples finished before a failure are yielded first."""
    speed = speed_kmh_value("speed_kmh", speed_kmh)
    steps = whole_steps(duration, output_interval)
    positive_int("block_rows", block_rows)
    version = fmi_version_for(fmu, fmi_version)
    path = resolve(fmu, version)
    names = list(outputs) if outputs is not None else default_outputs(path)
    inst = open_instance(path, {**dict(start_values or {}), "v": speed / KMH}, fmi_version=version,
                         name="railfmu-stream", stop_time=duration)
    rows, error = None, None
    try:
        inst.enter_initialization()
        rows = inst.output_rows(names, block_rows)
        inp = Input(fmu=inst.slave, modelDescription=inst.interface, signals=input)
        inp.apply(0.0)
        inst.exit_initialization()

        def apply_input(t: float) -> None:
            inp.apply(t, continuous=True, discrete=True, after_event=True)
        before = apply_input if input is not None else None
        inst.read(rows, 0, 0.0)
        k, first = 0, 1
        try:
            while k < steps:
                n = min(steps - k, block_rows - first)
                inst.advance(0.0, output_interval, k, k + n, rows, first, before_step=before)
                k += n
                if k < steps:
                    yield rows.take()                    # a copy, in the caller's column order
                    first = 0
        except SimulationError as exc:
            error = exc
        if rows.filled:               # the samples finished so far, also before an error
            yield rows.take(rows.filled)
        if error is not None:
            raise error
    finally:
        inst.close()


def simulate_to_csv(path: Path | str, speed_kmh: float = 250.0, duration: float = 60.0,
                    output_interval: float = 0.01, *, start_values: Mapping[str, float] | None = None,
                    outputs: Iterable[str] | None = None, fmu: Path | str | None = None,
                    input: np.ndarray | None = None, block_rows: int = 1024,
                    fmi_version: int | str | None = None) -> Path:
    """Run the vehicle FMU and write its samples to the CSV file `path` as the run goes.

    Arguments as railfmu.simulate (km/h, s, SI). The file has a header line ``time,<outputs>``
    and one line per communication point (t = 0 included), numbers as railfmu.core.results.write_csv
    writes them; memory stays at one block of `block_rows` samples whatever the duration.
    On failure the rows finished so far stay in the file and SimulationError is raised.
    Returns the path."""
    path = Path(path)
    names = list(outputs) if outputs is not None else default_outputs(resolve(fmu, fmi_version_for(fmu, fmi_version)))
    blocks = iter_blocks(speed_kmh, duration, output_interval, start_values=start_values, outputs=names, fmu=fmu,
                         input=input, block_rows=block_rows, fmi_version=fmi_version)
    for _ in written_blocks(path, names, blocks):
        pass
    return path


def written_blocks(path: Path | str, names: Sequence[str], blocks: Iterable[np.ndarray]) -> Iterator[np.ndarray]:
    """Write the CSV file `path`: the header ``time,<names>``, then each block of `blocks` (rows of
    time and the outputs `names`, SI) as it comes, flushed; yield each block once it is on disk,
    so that a caller can summarise the run as it goes. On failure the rows written stay."""
    row = ",".join([CSV_FORMAT] * (1 + len(names))) + "\n"
    with open(path, "w") as f:
        f.write(",".join(["time"] + list(names)) + "\n")
        for block in blocks:
            # float formatting dominates writing: one format per row, twice as fast as np.savetxt
            f.write("".join(row % tuple(r) for r in block.tolist()))
            f.flush()
            yield block

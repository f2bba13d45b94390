"""Speed sweeps (a facade: the code is in railfmu.analyses.sweep and railfmu.analyses.sweep_table).

``from railfmu.sweep import sweep, read_sweep``; ``railfmu.sweep.sweep(speeds_kmh, out, ...)`` runs
one. See railfmu.analyses.sweep for what a sweep does."""
from .analyses.metrics import HUNTING_FRACTION, HUNTING_TAIL, RECORD, metrics_dtype, window_metrics
from .analyses.sweep import (TRACK_SPECTRA, SweepIncomplete, SweepInterrupted, UnguardedMainError, case_key, make_cases,
                             run_case, sweep)
from .analyses.sweep_table import CSV_NAME, META_NAME, columns, fmu_digest, read_rows, read_sweep, write_table
from .core.validation import speed_grid

__all__ = ["HUNTING_FRACTION", "HUNTING_TAIL", "RECORD", "metrics_dtype", "window_metrics", "TRACK_SPECTRA",
           "SweepIncomplete", "SweepInterrupted", "UnguardedMainError", "case_key", "make_cases", "run_case", "sweep", "CSV_NAME", "META_NAME", "columns",
           "fmu_digest", "read_rows", "read_sweep", "write_table", "speed_grid"]

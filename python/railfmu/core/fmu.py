"""Where the built FMUs are, and what their model descriptions say (names, types, start values)."""
from __future__ import annotations

import atexit
import os
import shutil
import tempfile
import threading
from functools import lru_cache
from pathlib import Path
from typing import Mapping

from fmpy import extract, read_model_description

from .errors import FMUNotBuiltError, ParameterError

#: repository root (python/railfmu/core/fmu.py -> ../../../)
REPO = Path(__file__).resolve().parents[3]

#: wheelsets of a vehicle, as the interface numbers them: wheelset[1] .. wheelset[N_WHEELSETS]
N_WHEELSETS = 4
WHEELSETS = range(1, N_WHEELSETS + 1)

_extract_lock = threading.Lock()


def fmu_path(name: str = "RailVehicle") -> Path:
    """Path of a built FMU. ``RAILFMU_FMU_DIR`` overrides the directory (default ``build/``)."""
    d = Path(os.environ.get("RAILFMU_FMU_DIR", REPO / "build"))
    p = d / f"{name}.fmu"
    if not p.exists():
        raise FMUNotBuiltError(f"{p} does not exist; build it with `make fmus` in {REPO}")
    return p


def resolve(fmu: Path | str | None) -> Path:
    """`fmu` as a path; None is the vehicle FMU of the build (fmu_path())."""
    return Path(fmu) if fmu is not None else fmu_path()


@lru_cache(maxsize=None)
def _unzipped(path: str, mtime: float) -> str:
    # one extraction per FMU file and process; removed at interpreter exit
    d = tempfile.mkdtemp(prefix="railfmu-")
    extract(path, d)
    atexit.register(shutil.rmtree, d, True)
    return d


def unzipped_fmu(path: Path | str | None = None) -> str:
    """Directory with the extracted FMU (cached per process, re-extracted if the file changes)."""
    p = resolve(path)
    if p.is_dir():
        return str(p)
    with _extract_lock:
        return _unzipped(str(p.resolve()), p.stat().st_mtime)


@lru_cache(maxsize=None)
def _interface(path: str, mtime: float):
    return read_model_description(path)


def read_interface(path: Path | str | None = None):
    """The fmpy ModelDescription of an FMU (cached)."""
    p = resolve(path)
    return _interface(str(p.resolve()), p.stat().st_mtime)


def variable_map(path: Path | str | None = None) -> dict:
    """The FMU's variables (fmpy ScalarVariable) by name."""
    return {v.name: v for v in read_interface(path).modelVariables}


def start_values(path: Path | str | None = None) -> dict[str, float]:
    """Start values of all parameters and inputs, by name (SI units)."""
    out = {}
    for v in read_interface(path).modelVariables:
        if v.causality in ("parameter", "input") and v.start is not None:
            out[v.name] = float(v.start) if v.type == "Real" else int(v.start)
    return out


def default_outputs(path: Path | str | None = None) -> list[str]:
    """The outputs a run records by default: q, qd and every wheelset output (not qdd)."""
    return [v.name for v in read_interface(path).modelVariables
            if v.causality == "output" and not v.name.startswith("qdd[")]


def all_outputs(path: Path | str | None = None) -> list[str]:
    """Every output of the FMU (q, qd, qdd, the wheelset outputs, ...), in model-description order."""
    return [v.name for v in read_interface(path).modelVariables if v.causality == "output"]


def unit_of(variable) -> str:
    """The unit of an fmpy ScalarVariable: its own, else its declared type's; '1' for none (a
    count or a ratio)."""
    unit = getattr(variable, "unit", None)
    dt = getattr(variable, "declaredType", None)
    if not unit and dt is not None:
        unit = getattr(dt, "unit", None)
    return unit or "1"


def model_parameter(name: str, overrides: Mapping[str, float] | None = None, fmu: Path | str | None = None) -> float:
    """A parameter's value (SI): its override in `overrides`, else its start value."""
    if overrides and name in overrides:
        return float(overrides[name])
    p = start_values(fmu)
    if name not in p:
        raise ParameterError(f"the model has no parameter {name!r}", name)
    return float(p[name])

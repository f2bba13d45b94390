"""Where the built FMUs are, and what their model descriptions say (names, types, start values)."""
from __future__ import annotations

import atexit
import copy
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


#: the FMI versions the build has FMUs of, and where under the build directory they are
FMI_VERSIONS = {"2.0": "", "3.0": "fmi3"}


def fmi_version_key(version: int | float | str) -> str:
    """'2.0' or '3.0' for an FMI version given as 2, 3, '2', '3.0', ... (ParameterError naming
    fmi_version for any other)."""
    key = {"2": "2.0", "3": "3.0"}.get(str(version).strip(), str(version).strip())
    if isinstance(version, bool) or key not in FMI_VERSIONS:
        raise ParameterError(f"fmi_version = {version!r}: use 2 or 3", "fmi_version")
    return key


def fmi_version_for(fmu: Path | str | None, fmi_version: int | str | None) -> str:
    """The FMI version to run `fmu` with: `fmi_version` when given (checked), else that of the FMU
    at `fmu` (its model description), else 2.0 (the build's default FMUs)."""
    if fmi_version is not None:
        return fmi_version_key(fmi_version)
    if fmu is None:
        return "2.0"
    return fmi_version_key(read_interface(fmu).fmiVersion.split(".")[0])


def fmu_path(name: str = "RailVehicle", fmi_version: int | str = "2.0") -> Path:
    """Path of a built FMU of the FMI version (2.0: build/<name>.fmu, 3.0: build/fmi3/<name>.fmu).
    ``RAILFMU_FMU_DIR`` overrides the build directory (default ``build/``)."""
    d = Path(os.environ.get("RAILFMU_FMU_DIR", REPO / "build")) / FMI_VERSIONS[fmi_version_key(fmi_version)]
    p = d / f"{name}.fmu"
    if not p.exists():
        raise FMUNotBuiltError(f"{p} does not exist; build it with `make fmus` in {REPO}")
    return p


def resolve(fmu: Path | str | None, fmi_version: int | str = "2.0") -> Path:
    """`fmu` as a path; None is the vehicle FMU of the build of that FMI version (fmu_path())."""
    return Path(fmu) if fmu is not None else fmu_path(fmi_version=fmi_version)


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


#: FMI 3 type names as the drivers know them (those of FMI 2)
_TYPE2 = {"Float64": "Real", "Int32": "Integer"}


@lru_cache(maxsize=None)
def _scalars(path: str, mtime: float) -> tuple:
    md = _interface(path, mtime)
    if not md.fmiVersion.startswith("3"):
        return tuple(md.modelVariables)
    out = []
    for v in md.modelVariables:
        n = int(v.dimensions[0].start) if v.dimensions else 1
        starts = str(v.start).split() if v.start is not None else None
        for k in range(n):
            e = copy.copy(v)
            e.type = _TYPE2.get(v.type, v.type)
            if v.dimensions:
                e.name, e.valueReference, e.dimensions = f"{v.name}[{k + 1}]", v.valueReference + k, []
            if starts is not None:
                e.start = starts[k] if len(starts) == n else starts[0]
            out.append(e)
    return tuple(out)


def scalar_variables(path: Path | str | None = None) -> tuple:
    """The FMU's variables as scalars with FMI 2 names and types, whatever its FMI version: an
    FMI 3 array ``q`` of n elements is q[1] .. q[n], with the value references from that of q on
    (the FMI 3 FMUs are generated so that these are the FMI 2 names and references), Float64 is
    Real and Int32 Integer. Copies of fmpy's ModelVariable (cached)."""
    p = resolve(path)
    return _scalars(str(p.resolve()), p.stat().st_mtime)


def variable_map(path: Path | str | None = None) -> dict:
    """The FMU's variables by FMI 2 name, as scalars (scalar_variables)."""
    return {v.name: v for v in scalar_variables(path)}


def start_values(path: Path | str | None = None) -> dict[str, float]:
    """Start values of all parameters and inputs, by name (SI units)."""
    out = {}
    for v in scalar_variables(path):
        if v.causality in ("parameter", "input") and v.start is not None:
            out[v.name] = float(v.start) if v.type == "Real" else int(v.start)
    return out


def default_outputs(path: Path | str | None = None) -> list[str]:
    """The outputs a run records by default: q, qd and every wheelset output (not qdd)."""
    return [v.name for v in scalar_variables(path)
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

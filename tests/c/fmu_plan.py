#!/usr/bin/env python3
"""Write the plan the C test driver (fmi_driver.c) reads for one FMU, so that the driver needs
no XML parser: fmu_plan.py FMU_OR_MODEL_DESCRIPTION [OUT]

Format, one record per line:
    guid <GUID>
    identifier <modelIdentifier>
    memory_functions <0|1>        1 if the FMU may use the importer's allocateMemory/freeMemory
    step <s>                      DefaultExperiment stepSize (s), 1e-3 if absent
    stop <s>                      DefaultExperiment stopTime (s), 1 if absent
    var <vr> <R|I|B> <causality> <variability> <start>   one per variable (start 0 if none)
and, for a scenario (optional):
    start <vr> <value>            a Real start value, set in initialization mode
    input <vr> <a> <b>            a Real input set to a + b t before every step (t in s)
"""
from __future__ import annotations

import sys
import zipfile
from pathlib import Path
from typing import Mapping

from lxml import etree


def _model_description(path: Path | str):
    """The root element of the model description of the FMU (or the file itself) at `path`."""
    path = Path(path)
    if path.suffix == ".fmu":
        return etree.fromstring(zipfile.ZipFile(path).read("modelDescription.xml"))
    return etree.parse(str(path)).getroot()


def _experiment(root) -> tuple[float, float]:
    """The default experiment's step size and stop time (s), 1e-3 and 1.0 where it gives none."""
    de = root.find("DefaultExperiment")
    step = float(de.get("stepSize")) if de is not None and de.get("stepSize") else 1e-3
    stop = float(de.get("stopTime")) if de is not None and de.get("stopTime") else 1.0
    return step, stop


def plan_text(path: Path | str, start: Mapping[str, float] | None = None,
              inputs: Mapping[str, tuple[float, float]] | None = None) -> str:
    """The plan of the FMU (or model description) at `path`; `start` gives Real start values by
    name, `inputs` Real inputs by name as (a, b): a + b t."""
    root = _model_description(path)
    cs = root.find("CoSimulation")
    step, stop = _experiment(root)
    lines = [f"guid {root.get('guid')}", f"identifier {cs.get('modelIdentifier')}",
             f"memory_functions {0 if cs.get('canNotUseMemoryManagementFunctions') == 'true' else 1}",
             f"step {step!r}", f"stop {stop!r}"]
    vr = {}
    for sv in root.find("ModelVariables").findall("ScalarVariable"):
        t = next(c for c in sv if isinstance(c.tag, str))
        s0 = t.get("start")
        x = 0.0 if s0 is None else (1.0 if s0 == "true" else 0.0 if s0 == "false" else float(s0))
        vr[sv.get("name")] = sv.get("valueReference")
        lines.append(f"var {sv.get('valueReference')} {t.tag[0]} {sv.get('causality', 'local')} "
                     f"{sv.get('variability', 'continuous')} {x!r}")
    lines += [f"start {vr[name]} {float(x)!r}" for name, x in (start or {}).items()]
    lines += [f"input {vr[name]} {float(a)!r} {float(b)!r}" for name, (a, b) in (inputs or {}).items()]
    return "\n".join(lines) + "\n"


def plan3_text(path: Path | str, start: Mapping[str, float] | None = None,
               inputs: Mapping[str, tuple[float, float]] | None = None) -> str:
    """The plan of tests/c/fmi3_driver.c for the FMI 3.0 FMU (or model description) at `path`:
    ``token``, ``step``, a ``float64 <vr> <n>`` line per Float64 variable (n elements), a
    ``start <vr> <n> <x1> .. <xn>`` line per variable given in `start` (FMI 2.0 scalar names:
    ``q_start[3]`` is element 3 of the array q_start, the other elements keep their start
    values) and an ``input <vr> <a> <b>`` line per Real input in `inputs` (a + b t)."""
    root = _model_description(path)
    step, _ = _experiment(root)
    lines = [f"token {root.get('instantiationToken')}", f"step {step!r}"]
    arrays = {}
    for v in root.find("ModelVariables"):
        if not isinstance(v.tag, str) or v.tag != "Float64":
            continue
        dim = v.find("Dimension")
        n = int(dim.get("start")) if dim is not None else 1
        x0 = [float(x) for x in (v.get("start") or "").split()] or [0.0]
        arrays[v.get("name")] = (v.get("valueReference"), n, x0 * n if len(x0) == 1 else x0)
        lines.append(f"float64 {v.get('valueReference')} {n}")
    values: dict[str, list[float]] = {}
    for name, x in (start or {}).items():
        base, k = (name, 0) if name in arrays else (name[:name.rindex("[")], int(name[name.rindex("[") + 1:-1]) - 1)
        values.setdefault(base, list(arrays[base][2]))[k] = float(x)
    for base, xs in values.items():
        vr, n, _ = arrays[base]
        lines.append(f"start {vr} {n} " + " ".join(repr(x) for x in xs))
    lines += [f"input {arrays[name][0]} {float(a)!r} {float(b)!r}" for name, (a, b) in (inputs or {}).items()]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    text = plan_text(sys.argv[1])
    if len(sys.argv) == 3:
        Path(sys.argv[2]).write_text(text)
    else:
        sys.stdout.write(text)

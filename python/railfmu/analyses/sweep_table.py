"""The sweep's table on disk: ``DIR/sweep.csv`` (one line per finished case, written and synced
at once, so that an interrupted sweep keeps every finished row) and ``DIR/sweep.json`` (the
settings that change results, so that a rerun with other ones is refused rather than mixed).
Also the CSV formatting of continuation rows (write_table). Column units are in their names (mm,
Hz, kN, s); speeds in km/h.
"""
from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..core.errors import ParameterError
from .metrics import METRICS, TRACK_METRICS, metrics_dtype

CSV_NAME = "sweep.csv"
META_NAME = "sweep.json"


def columns(set_names: Sequence[str], track: bool = False) -> list[str]:
    """CSV header: case, speed_kmh, (seed,) the swept parameters' names, duration_s, the metrics
    (and the track metrics), elapsed_s, error."""
    return (["case", "speed_kmh"] + (["seed"] if track else []) + list(set_names) + ["duration_s"]
            + [n for n, _ in metrics_dtype(track) if n != "speed_kmh"] + ["elapsed_s", "error"])


#: the text column of the wheelsets with flange contact
FLANGE_COLUMN = "flange_wheelsets"


def flange_cell(digits: str) -> str:
    """The flange column as the CSV writes it: '1234' -> '1 2 3 4' (spaced, so that a spreadsheet
    reads text, not the number 1234); '' stays ''."""
    return " ".join(digits)


def flange_digits(cell: str) -> str:
    """The flange column as read from a CSV, either form: '1 2 3 4' (written now) or '1234'
    (sweep directories written before the spaced form) -> '1234'."""
    return "".join(ch for ch in cell if ch.isdigit())


def _cell(name: str, x) -> str:
    return flange_cell(str(x)) if name == FLANGE_COLUMN else format_cell(x)


def format_cell(x) -> str:
    """A value as the sweep's CSV writes it: true/false, '' for nan, repr of a float."""
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, float):
        return "" if math.isnan(x) else repr(x)
    return str(x)


def _repair_tail(path: Path) -> None:
    """Drop a partly written last line (no newline), left by a kill during a write."""
    with open(path, "rb+") as f:
        data = f.read()
        if data and not data.endswith(b"\n"):
            f.truncate(data.rfind(b"\n") + 1)


def read_rows(path: Path | str) -> tuple[list[str], list[dict]]:
    """Header and rows (dicts of strings) of a sweep CSV, ignoring a partly written last line."""
    path = Path(path)
    text = path.read_text()
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    reader = csv.DictReader(io.StringIO(text))
    return list(reader.fieldnames or []), list(reader)


def read_sweep(path: Path | str) -> np.ndarray:
    """A sweep CSV (or its directory) as a numpy structured array, rows in file order; empty
    numeric cells (failed cases) are nan, booleans 'true'/'false'."""
    path = Path(path)
    if path.is_dir():
        path = path / CSV_NAME
    header, rows = read_rows(path)
    types = dict(METRICS + TRACK_METRICS)
    dt = []
    for name in header:
        if name in ("case", "error"):
            dt.append((name, object))
        elif name in ("motion", FLANGE_COLUMN):
            dt.append((name, "U9"))
        elif types.get(name) is bool:
            dt.append((name, bool))
        elif types.get(name) is int:
            dt.append((name, float))   # nan for failed cases
        else:
            dt.append((name, float))
    out = np.zeros(len(rows), dtype=dt)
    for k, r in enumerate(rows):
        for name, typ in dt:
            s = r.get(name, "") or ""
            if name == FLANGE_COLUMN:
                out[k][name] = flange_digits(s)
            elif typ is object or typ == "U9":
                out[k][name] = s
            elif typ is bool:
                out[k][name] = s == "true"
            else:
                out[k][name] = float(s) if s != "" else math.nan
    return out


def fmu_digest(path: Path | str) -> str:
    """sha256 of an FMU file: which build a sweep's rows come from."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def settings_meta(duration: float, output_interval: float, window: float, set_names: Sequence[str],
                  fmu: Path, *, track: str | None = None, H: float | None = None) -> dict:
    """What sweep.json keeps: the settings that change results, and the FMUs' sha256."""
    meta = dict(duration_s=float(duration), output_interval_s=float(output_interval), window_s=float(window),
                set_names=list(set_names), fmu_sha256=fmu_digest(fmu))
    if track:
        meta.update(track=track, H_s=float(H), track_fmu_sha256=fmu_digest(fmu.parent / "Track.fmu"))
    return meta


def prepare_dir(out: Path, meta: dict, header: list[str], retry_failed: bool) -> set[str]:
    """Create or check DIR; return the cases already finished there."""
    out.mkdir(parents=True, exist_ok=True)
    csv_path, meta_path = out / CSV_NAME, out / META_NAME
    if meta_path.exists():
        old = json.loads(meta_path.read_text())
        diff = [k for k in meta if old.get(k) != meta[k]]
        if diff:
            raise ParameterError(f"{out} holds a sweep with other settings ("
                                 + ", ".join(f"{k}: {old.get(k)!r} there, {meta[k]!r} now" for k in diff)
                                 + "); use another output directory", "out")
    if not csv_path.exists() or csv_path.stat().st_size == 0:
        with open(csv_path, "w", newline="") as f:
            f.write(",".join(header) + "\n")
            f.flush()
            os.fsync(f.fileno())
        meta_path.write_text(json.dumps(meta, indent=2) + "\n")
        return set()
    _repair_tail(csv_path)
    old_header, rows = read_rows(csv_path)
    if old_header != header:
        raise ParameterError(f"{csv_path} has the columns {old_header}, this sweep writes {header}; use another "
                             "output directory", "out")
    if not meta_path.exists():
        meta_path.write_text(json.dumps(meta, indent=2) + "\n")
    if retry_failed and any(r["error"] for r in rows):
        keep = [r for r in rows if not r["error"]]
        tmp = csv_path.with_suffix(".tmp")
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
            w.writeheader()
            w.writerows(keep)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, csv_path)
        rows = keep
    return {r["case"] for r in rows}


def append_row(f, header: list[str], row: Mapping) -> None:
    """One row as one write to the open CSV file `f`, flushed and synced at once."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_cell(c, row.get(c, "")) for c in header])
    f.write(buf.getvalue())      # one write per line
    f.flush()
    os.fsync(f.fileno())


def write_table(path: Path | str, rows: np.ndarray) -> Path:
    """Write a structured array (e.g. continuation rows) as CSV in the sweep's formatting."""
    path = Path(path)
    names = list(rows.dtype.names)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(names)
        for r in rows:
            w.writerow([_cell(n, r[n].item() if hasattr(r[n], "item") else r[n]) for n in names])
    return path

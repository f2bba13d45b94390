"""Every file the commands write parses as what it claims to be, and every number in it is a plain
number: CSV cells, JSON values (no NaN or Infinity, which strict JSON readers refuse, no numpy
reprs such as "np.float64(2.152)" in a string) and the SSD's numeric attributes (xs:double). Each
command runs once, briefly, as a user would run it; the files are then read back with the
standard library's strict parsers."""
from __future__ import annotations

import csv
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: a plain decimal number as a CSV cell or an XML attribute may hold it (Python's float repr, an int)
NUMBER = re.compile(r"-?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?")
#: CSV columns that hold words, not numbers
TEXT_COLUMNS = {"case", "motion", "error", "flange_wheelsets", "column", "unit"}  # column, unit: the units files
#: SSD attributes whose value is an xs:double or xs:int
SSD_NUMERIC = {"startTime", "stopTime", "stepSize", "relativeTolerance", "baseStepSize", "numWorkerThreads", "value"}


def _run(*args: str, cwd: Path, code: int = 0) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "python")] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    r = subprocess.run([sys.executable, "-m", "railfmu", *args], cwd=cwd, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == code, r.stderr
    return r


def _check_csv(path: Path) -> int:
    """Every cell of a numeric column is a plain number, empty (nan), or true/false; returns the rows."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert body, f"{path}: no rows"
    for k, row in enumerate(body, 2):
        assert len(row) == len(header), f"{path}:{k}: {len(row)} cells under {len(header)} columns"
        for name, cell in zip(header, row):
            if name in TEXT_COLUMNS:
                continue
            assert cell in ("", "true", "false") or NUMBER.fullmatch(cell), f"{path}:{k}: {name} = {cell!r}"
    return len(body)


def _reject_constant(name: str):
    raise ValueError(f"{name} is not JSON")


def _check_json(path: Path) -> None:
    """Strict JSON (no NaN/Infinity); no string in it is a numpy repr of a number."""
    data = json.loads(path.read_text(), parse_constant=_reject_constant)

    def walk(x, where):
        if isinstance(x, dict):
            for k, v in x.items():
                walk(v, f"{where}.{k}")
        elif isinstance(x, list):
            for k, v in enumerate(x):
                walk(v, f"{where}[{k}]")
        elif isinstance(x, str):
            assert not re.search(r"np\.|numpy|float64|int64", x), f"{path}: {where} = {x!r}"
        elif isinstance(x, float):
            assert math.isfinite(x), f"{path}: {where}"
    walk(data, path.name)


def _check_ssp(path: Path) -> None:
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    seen = 0
    for el in root.iter():
        for k, v in el.attrib.items():
            assert "np." not in v and "float64" not in v, f"{el.tag} {k} = {v!r}"
            if k in SSD_NUMERIC:
                assert NUMBER.fullmatch(v), f"{el.tag} {k} = {v!r}"
                seen += 1
    assert seen >= 4


@pytest.fixture(scope="module")
def written(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("outputs")
    _run("run", "--speed", "250", "--duration", "1", "--out", "run", cwd=d)
    _run("sweep", "--from", "220", "--to", "250", "--step", "30", "--duration", "2", "--window", "1", "--workers", "1",
         "--no-progress", "--set", "lambda=0.01,0", "--out", "sweep", cwd=d, code=1)   # 1: some cases failed
    _run("bridge", "--vehicles", "1", "--out", "bridge", cwd=d)
    _run("bridge", "--vehicles", "1", "--speeds", "200:250:50", "--out", "resonance", cwd=d)
    _run("track", "--duration", "2", "--settle", "0.5", "--out", "track", cwd=d)
    _run("ssp", "--out", "train.ssp", "--vehicles", "2", cwd=d)          # no --duration: the default stop time
    _run("ssp", "--out", "track.ssp", "--no-bridge", "--track", "low", "--duration", "0.3", cwd=d)
    return d


def test_every_csv_holds_plain_numbers(written):
    files = sorted(written.rglob("*.csv"))
    assert {p.parent.name for p in files} >= {"run", "sweep", "bridge", "resonance", "track"}
    for p in files:
        _check_csv(p)


def test_every_json_is_strict_json_with_plain_numbers(written):
    files = sorted(written.rglob("*.json"))
    assert {p.parent.name for p in files} >= {"run", "sweep", "bridge", "resonance", "track"}
    for p in files:
        _check_json(p)


def test_every_ssp_has_plain_numbers_and_the_default_stop_time(written):
    for name in ("train.ssp", "track.ssp"):
        _check_ssp(written / name)
    with zipfile.ZipFile(written / "train.ssp") as z:
        stop = ET.fromstring(z.read("SystemStructure.ssd")).find(
            "{http://ssp-standard.org/SSP1/SystemStructureDescription}DefaultExperiment").get("stopTime")
    assert float(stop) > 1.0          # the train's passage plus 1 s


def test_a_failed_sweep_case_keeps_its_numeric_cells_empty(written):
    with open(written / "sweep" / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    bad = [r for r in rows if r["error"]]
    assert len(bad) == 2 and all(r["max_abs_q1_mm"] == "" for r in bad)    # lambda = 0 is refused by the model


#: unit suffixes of the key names (SI, as README "Command line" lists them; mm and km/h at the user's edge)
UNIT_SUFFIXES = ("_m", "_mm", "_ms2", "_N", "_kN", "_s", "_hz", "_Hz", "_kmh", "_rad", "_m_s")


def _keys(x, out: set[str]) -> set[str]:
    if isinstance(x, dict):
        for k, v in x.items():
            out.add(k)
            _keys(v, out)
    elif isinstance(x, list):
        for v in x:
            _keys(v, out)
    return out


def test_amplitude_keys_name_their_units_in_summaries_and_sweep_columns(written):
    """A largest absolute value (max_abs_*) is a dimensional figure: its name says its unit, in
    summary.json of every command and in the sweep's columns alike (the track's body accelerations
    in m/s² under the same names in both)."""
    keys: set[str] = set()
    for p in sorted(written.rglob("*.json")):
        _keys(json.loads(p.read_text()), keys)
    with open(written / "sweep" / "sweep.csv", newline="") as f:
        keys |= set(next(csv.reader(f)))
    amplitudes = sorted(k for k in keys if k.startswith("max_abs_"))
    assert amplitudes and all(k.endswith(UNIT_SUFFIXES) for k in amplitudes), amplitudes
    track = json.loads((written / "track" / "summary.json").read_text())["vehicles"][0]
    assert {"max_abs_body_lateral_acc_ms2", "max_abs_body_vertical_acc_ms2"} <= set(track)

"""Every FMU carries documentation/index.html, generated at build time from its model description
and docs/model.md: every variable with its unit, the model's own section of the model document,
the capabilities and the coupling. The FMI 3.0 FMUs (build/fmi3/) carry the page of their FMI 3.0
model description: its names, an array as one row with its dimension, its dependencies, and the
model document's "FMI 3.0" part. Also the model descriptions' fixed generation date and the km/h
display unit of every speed parameter."""
from __future__ import annotations

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description
from lxml import etree

from railfmu.core.errors import FMUNotBuiltError
from railfmu.core.fmu import fmu_path

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "fmu_src" / "tools" / "gen_fmu_doc.py"
MODEL_DOC = ROOT / "docs" / "model.md"
FMUS = ["RailVehicle", "Bridge", "Track"]
#: every FMU of both FMI versions, as (model identifier, FMI major version)
BOTH = [(name, version) for version in (2, 3) for name in FMUS]
XHTML = "{http://www.w3.org/1999/xhtml}"


def committed_md(name: str) -> Path:
    """The model description the Makefile packs into FMU `name` (its `<name>_MD` variable)."""
    m = re.search(rf"^{name}_MD\s*:=\s*(\S+)", (ROOT / "Makefile").read_text(), re.M)
    assert m, f"no {name}_MD in the Makefile"
    return ROOT / m.group(1)


def built(name: str, version: int = 2) -> Path:
    try:
        return fmu_path(name, fmi_version=version)
    except FMUNotBuiltError:
        pytest.skip(f"the FMI {version}.0 {name}.fmu is not built")


def page(name: str, version: int = 2) -> etree._Element:
    with zipfile.ZipFile(built(name, version)) as z:
        return etree.fromstring(z.read("documentation/index.html"))     # well-formed XHTML


def text(el: etree._Element) -> str:
    return " ".join("".join(el.itertext()).split())


def unit(v) -> str | None:
    return v.unit or (v.declaredType.unit if v.declaredType is not None else None)


def display_unit(v) -> str | None:
    return v.displayUnit or (v.declaredType.displayUnit if v.declaredType is not None else None)


@pytest.mark.parametrize("name, version", BOTH)
def test_every_variable_is_documented_with_its_unit_and_meaning(name, version):
    """By the names of the FMU's own model description: in FMI 3.0 an array (q, 23 elements) is
    one row whose type shows its dimension, and its elements' FMI 2.0 names are not rows."""
    md = read_model_description(str(built(name, version)))
    rows = {}
    for tr in page(name, version).iter(f"{XHTML}tr"):
        if "variable" in (tr.get("class") or "").split():
            cells = [text(td) for td in tr.iter(f"{XHTML}td")]
            assert cells[0] not in rows, f"{cells[0]} is listed twice"
            rows[cells[0]] = cells
    assert len(rows) == len(md.modelVariables)
    for v in md.modelVariables:
        cells = rows.get(v.name)
        assert cells is not None, f"{v.name} is not in the documentation"
        want = unit(v) or ""
        if display_unit(v):
            want += f" (display {display_unit(v)})"
        assert cells[1] == want, (v.name, cells[1], want)
        assert v.description and v.description in cells, v.name
        dims = "".join(f"[{d.start}]" for d in getattr(v, "dimensions", None) or [])
        assert f"{v.type}{dims}" in cells, (v.name, cells)
    if version == 3 and name == "RailVehicle":
        assert "Float64[23]" in rows["q"] and "q[1]" not in rows and "q_start[23]" not in rows


@pytest.mark.parametrize("name, version", BOTH)
def test_outputs_show_their_declared_dependencies(name, version):
    md = read_model_description(str(built(name, version)))
    shown = {}
    for tr in page(name, version).iter(f"{XHTML}tr"):
        if "output" in (tr.get("class") or "").split():
            cells = [text(td) for td in tr.iter(f"{XHTML}td")]
            shown[cells[0]] = text(next(td for td in tr.iter(f"{XHTML}td") if td.get("class") == "depends"))
    assert len(shown) == len(md.outputs)
    for u in md.outputs:
        want = ", ".join(d.name for d in u.dependencies) if u.dependencies else "no input"
        assert shown[u.variable.name] == want, u.variable.name


@pytest.mark.parametrize("name, version", BOTH)
def test_documentation_holds_the_models_section_of_the_model_document(name, version):
    """The FMU's own section (every heading of it), the capabilities and the coupling; for FMI
    3.0 also the model document's "FMI 3.0" part and the FMI 3.0 attributes."""
    doc = MODEL_DOC.read_text()
    section = re.search(rf"^## ([^\n]*\({name}\))$(.*?)(?=^## |\Z)", doc, re.M | re.S)
    assert section, f"docs/model.md has no section for {name}"
    headings = [section.group(1)] + re.findall(r"^### (.+)$", section.group(2), re.M)
    root = page(name, version)
    shown = [text(h) for lv in ("h2", "h3") for h in root.iter(f"{XHTML}{lv}")]
    for h in headings + ["Variables", "Capabilities", "Coupling"] + (["FMI 3.0"] if version == 3 else []):
        assert h in shown, f"{name}: '{h}' is missing"
    body = text(root)
    assert "direct feedthrough" in body
    md = read_model_description(str(built(name, version)))
    if version == 2:
        assert "canGetAndSetFMUstate" in body and "FMI 3.0" not in shown and md.guid in body
    else:
        pairs = {}
        for tr in root.iter(f"{XHTML}tr"):
            cells = [text(td) for td in tr if td.tag in (f"{XHTML}th", f"{XHTML}td")]
            if len(cells) == 2:
                pairs[cells[0]] = cells[1]
        assert pairs["canGetAndSetFMUState"] == "true" and pairs["providesPerElementDependencies"] == "true"
        assert pairs["hasEventMode"] == "false" and "canGetAndSetFMUstate" not in pairs
        assert "instantiation token" in body and md.guid in body and "fmi3_cs.c" in body and "fmi2_cs.c" not in body
        assert "lastSuccessfulTime" in body          # from the FMI 3.0 part of the model document


@pytest.mark.parametrize("name", FMUS)
def test_packed_documentation_is_what_the_committed_sources_give(name, tmp_path):
    out = tmp_path / "index.html"
    subprocess.run([sys.executable, str(GEN), str(committed_md(name)), str(MODEL_DOC), str(out), name], check=True)
    with zipfile.ZipFile(built(name)) as z:
        assert z.read("documentation/index.html") == out.read_bytes(), "rebuild the FMUs (make fmus)"


@pytest.mark.parametrize("name", FMUS)
def test_packed_fmi3_documentation_is_what_its_fmi3_model_description_gives(name, tmp_path):
    with zipfile.ZipFile(built(name, 3)) as z:
        (tmp_path / "md.xml").write_bytes(z.read("modelDescription.xml"))
        (tmp_path / "bd.xml").write_bytes(z.read("sources/buildDescription.xml"))
        packed = z.read("documentation/index.html")
    out = tmp_path / "index.html"
    subprocess.run([sys.executable, str(GEN), str(tmp_path / "md.xml"), str(MODEL_DOC), str(out), name,
                    str(tmp_path / "bd.xml")], check=True)
    assert packed == out.read_bytes(), "rebuild the FMUs (make fmus)"


def test_generator_refuses_an_fmi3_page_without_the_fmi3_part(tmp_path):
    doc = MODEL_DOC.read_text()
    cut = re.sub(r"^### FMI 3\.0$.*?(?=^### )", "", doc, flags=re.M | re.S)
    assert cut != doc
    (tmp_path / "model.md").write_text(cut)
    with zipfile.ZipFile(built("Track", 3)) as z:
        (tmp_path / "md.xml").write_bytes(z.read("modelDescription.xml"))
    r = subprocess.run([sys.executable, str(GEN), str(tmp_path / "md.xml"), str(tmp_path / "model.md"),
                        str(tmp_path / "index.html"), "Track"], capture_output=True, text=True)
    assert r.returncode != 0 and "FMI 3.0" in r.stderr and not (tmp_path / "index.html").exists()
    # the FMI 2.0 page does not need it
    r = subprocess.run([sys.executable, str(GEN), str(committed_md("Track")), str(tmp_path / "model.md"),
                        str(tmp_path / "index.html"), "Track"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_generator_refuses_a_model_document_that_lacks_the_section(tmp_path):
    doc = MODEL_DOC.read_text()
    cut = re.sub(r"^## The bridge \(Bridge\)$.*?(?=^## )", "", doc, flags=re.M | re.S)
    assert cut != doc
    (tmp_path / "model.md").write_text(cut)
    r = subprocess.run([sys.executable, str(GEN), str(committed_md("Bridge")), str(tmp_path / "model.md"),
                        str(tmp_path / "index.html"), "Bridge"], capture_output=True, text=True)
    assert r.returncode != 0 and "(Bridge)" in r.stderr and not (tmp_path / "index.html").exists()


def test_generator_refuses_a_broken_table(tmp_path):
    doc = MODEL_DOC.read_text().replace("| q1, q3, q5, q7 |", "| q1 | q3, q5, q7 |", 1)
    (tmp_path / "model.md").write_text(doc)
    r = subprocess.run([sys.executable, str(GEN), str(committed_md("RailVehicle")), str(tmp_path / "model.md"),
                        str(tmp_path / "index.html"), "RailVehicle"], capture_output=True, text=True)
    assert r.returncode != 0 and "table" in r.stderr


@pytest.mark.parametrize("name", FMUS)
def test_model_description_has_a_fixed_generation_date(name):
    """generationDateAndTime is written in the committed file (not stamped at build time, which
    would change the FMU's bytes at every build): the FMU carries the committed bytes."""
    committed = committed_md(name).read_bytes()
    stamp = etree.fromstring(committed).get("generationDateAndTime")
    assert stamp and re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", stamp)
    with zipfile.ZipFile(built(name)) as z:
        assert z.read("modelDescription.xml") == committed


@pytest.mark.parametrize("name", FMUS)
def test_speed_parameters_show_km_per_h(name):
    md = read_model_description(str(built(name)))
    v = next(v for v in md.modelVariables if v.name == "v")
    assert unit(v) == "m/s" and display_unit(v) == "km/h"
    du = next(d for u in md.unitDefinitions if u.name == "m/s" for d in u.displayUnits if d.name == "km/h")
    assert du.factor == pytest.approx(3.6)

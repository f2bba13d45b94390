"""The FMI 3.0 Co-Simulation FMUs (build/fmi3/*.fmu): the same model code and wrapper core as the
FMI 2.0 ones behind a thin FMI 3.0 layer (fmu_src/common/fmi3_cs.c), the interface generated from
the FMI 2.0 model description (fmu_src/tools/gen_fmi3.py).

Checked here: the FMUs are valid for fmpy and carry what an importer needs; the FMI 3 interface is
the FMI 2 one (names, value references, units, starts, dependencies), also for variables added
later; outputs equal the FMI 2 FMUs' bit for bit, through fmpy's FMU3Slave and simulate_fmu;
refused calls change nothing; states round-trip and damaged ones are refused; a discarded step
reports fmi3Discard with its last successful time and leaves the instance in Step Discarded."""
from __future__ import annotations

import ctypes as C
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.build import build_platform_binary
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu
from lxml import etree

import fmi3_ctypes as F3
from fmi3_ctypes import DISCARD, ERROR, OK
from railfmu.core.fmu import REPO, fmu_path, unzipped_fmu

NAMES = ["RailVehicle", "Bridge", "Track"]
GEN = REPO / "fmu_src" / "tools" / "gen_fmi3.py"
FMI2_MD = {"RailVehicle": REPO / "modelDescription.xml", "Bridge": REPO / "fmu_src/bridge/modelDescription.xml",
           "Track": REPO / "fmu_src/track/modelDescription.xml"}


def fmu3(name: str) -> F3.FMU3:
    p = F3.fmi3_path(name)
    if not p.exists():
        pytest.skip(f"{p} is not built (make fmus)")
    return F3.FMU3(p)


@pytest.fixture(scope="module")
def vehicle3() -> F3.FMU3:
    return fmu3("RailVehicle")


def bits(x) -> np.ndarray:
    return np.asarray(x, dtype="<f8").view("<u8")


# ------------------------------------------------------------------ the FMUs as files ----

@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validate_finds_no_problem_and_the_fmu_carries_binaries_sources_and_docs(name):
    f = fmu3(name)
    assert validate_fmu(str(f.path)) == []
    out = subprocess.run([sys.executable, "-m", "fmpy", "validate", str(f.path)], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr
    names = set(f.zip_names)
    assert {f"binaries/x86_64-linux/{name}.so", "sources/buildDescription.xml", "documentation/index.html",
            "sources/fmi3_cs.c", "sources/fmu_core.c", "sources/model.c"} <= names
    assert "sources/fmi2_cs.c" not in names
    # the Windows binary whenever the FMI 2 FMU of the same build has one
    if any(n.startswith("binaries/win64/") for n in F3.zipfile.ZipFile(fmu_path(name)).namelist()):
        assert f"binaries/x86_64-windows/{name}.dll" in names
    # every source the build description lists is shipped
    bd = etree.fromstring(F3.zipfile.ZipFile(f.path).read("sources/buildDescription.xml"))
    listed = {s.get("name") for s in bd.iter("SourceFile")}
    assert "fmi3_cs.c" in listed and {f"sources/{s}" for s in listed} <= names


@pytest.mark.parametrize("name", NAMES)
def test_every_function_of_the_fmi3_header_is_exported(name):
    """fmpy loads an FMI 3 FMU only if every fmi3 function resolves, ME and SE included."""
    f = fmu3(name)
    missing = [n for n in F3.fmi3_function_names() if not hasattr(f.lib, n)]
    assert missing == []
    s = FMU3Slave(guid=f.token, unzipDirectory=str(f.dir), modelIdentifier=name, instanceName="x")
    s.instantiate()
    s.freeInstance()


# ------------------------------------------------------------ the interface, generated ----

def fmi2_scalars(name: str) -> dict:
    return {v.name: v for v in read_model_description(str(FMI2_MD[name])).modelVariables}


def unit(v) -> str | None:
    return getattr(v, "unit", None) or (v.declaredType.unit if v.declaredType is not None else None)


TYPE3 = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


@pytest.mark.parametrize("name", NAMES)
def test_the_fmi3_interface_is_the_fmi2_one(name):
    """Each FMI 2 scalar is exactly once in the FMI 3 description: as the same scalar (name,
    value reference, type, causality, variability, unit, start, range), or as element k of an
    array whose value reference is that of element 1 and whose elements are consecutive."""
    f3 = fmu3(name)
    two = fmi2_scalars(name)
    seen = set()
    for v in f3.md.modelVariables:
        if v.dimensions:
            n = int(v.dimensions[0].start)
            elems = [two[f"{v.name}[{k}]"] for k in range(1, n + 1)]
            starts = v.start.split() if isinstance(v.start, str) else None
            for k, e in enumerate(elems):
                assert e.valueReference == v.valueReference + k
                assert TYPE3[e.type] == v.type and e.causality == v.causality and e.variability == v.variability
                if starts is not None:
                    assert float(starts[k]) == float(e.start)
                # mixed units: none on the array, every element's unit in its description
                if unit(v) is None:
                    assert f"[{k + 1}] {e.description} ({unit(e) or '1'})" in v.description
                else:
                    assert unit(v) == unit(e)
            seen.update(e.name for e in elems)
        else:
            e = two[v.name]
            assert (e.valueReference, TYPE3[e.type], e.causality, e.variability) == \
                (v.valueReference, v.type, v.causality, v.variability)
            assert unit(e) == unit(v) and str(e.start) == str(v.start) and e.description == v.description
            assert (e.min, e.max) == (v.min, v.max)
            seen.add(v.name)
    assert seen == set(two)
    assert f3.token == read_model_description(str(FMI2_MD[name])).guid


def test_q_and_its_kin_are_float64_arrays_of_23_without_a_unit(vehicle3):
    for n, (lin, ang) in {"q": ("m", "rad"), "qd": ("m/s", "rad/s"), "qdd": ("m/s2", "rad/s2"),
                          "q_start": ("m", "rad"), "qd_start": ("m/s", "rad/s")}.items():
        v = vehicle3.by_name[n]
        assert v.type == "Float64" and [int(d.start) for d in v.dimensions] == [23] and unit(v) is None
        assert "[1] " in v.description and f"({lin});" in v.description and f"({ang})" in v.description
    # the per-wheelset scalars keep their SI units
    assert unit(vehicle3.by_name["wheelset[1].y"]) == "m"


@pytest.mark.parametrize("name", NAMES)
def test_dependencies_are_the_fmi2_ones_per_element_and_in_the_description(name):
    """ModelStructure/Output of each FMI 3 variable lists the FMI 3 variables holding the FMI 2
    dependencies of its elements; fmi3GetVariableDependencies gives them element by element."""
    f3 = fmu3(name)
    md2 = read_model_description(str(FMI2_MD[name]))
    deps2 = {o.variable.name: [d.name for d in o.dependencies] for o in md2.outputs}
    owner = {}
    for v in f3.md.modelVariables:
        for k in range(1, f3.length(v.name) + 1):
            owner[f"{v.name}[{k}]" if v.dimensions else v.name] = (v, k if v.dimensions else 0)
    s = f3.instantiate()
    try:
        for o in f3.md.outputs:
            v = o.variable
            elems = [f"{v.name}[{k}]" for k in range(1, f3.length(v.name) + 1)] if v.dimensions else [v.name]
            want = [(k if v.dimensions else 0, owner[d][0].valueReference, owner[d][1])
                    for k, e in enumerate(elems, 1) for d in deps2[e]]
            assert sorted({d.name for d in o.dependencies}) == sorted({owner[d][0].name for e in elems for d in deps2[e]})
            n = C.c_size_t()
            assert s.lib.fmi3GetNumberOfVariableDependencies(s.c, v.valueReference, C.byref(n)) == OK
            assert n.value == len(want)
            N = max(n.value, 1)
            ed, ind, ei, kind = (C.c_size_t * N)(), (C.c_uint * N)(), (C.c_size_t * N)(), (C.c_int * N)()
            assert s.lib.fmi3GetVariableDependencies(s.c, v.valueReference, ed, ind, ei, kind, n.value) == OK
            got = [(ed[j], ind[j], ei[j]) for j in range(n.value)]
            assert sorted(got) == sorted(want)
            assert all(kind[j] == 5 for j in range(n.value))           # fmi3Dependent
        # an input has no declared dependencies: refused, with its name
        inp = next(v for v in f3.md.modelVariables if v.causality in ("input", "parameter"))
        n = C.c_size_t()
        assert s.lib.fmi3GetNumberOfVariableDependencies(s.c, inp.valueReference, C.byref(n)) == ERROR
        assert inp.name.split("[")[0] in s.messages()[-1]
    finally:
        s.free()


def test_variables_added_to_the_fmi2_description_flow_through_the_generator(tmp_path):
    """New scalars and a new indexed family (value references after the last) come out in the
    FMI 3 description and tables without any change to the generator."""
    root = etree.parse(str(FMI2_MD["RailVehicle"])).getroot()
    mv = root.find("ModelVariables")
    pos = len(mv.findall("ScalarVariable"))      # ModelStructure indices count positions
    n = max(int(v.get("valueReference")) for v in mv.findall("ScalarVariable")) + 1   # the next free reference
    added = [("extra.force", "output", "continuous", "Force", None)] + \
            [(f"extraGain[{k}]", "parameter", "tunable", "Factor", str(0.5 * k)) for k in range(1, 5)]
    for k, (nm, caus, var, dt, start) in enumerate(added):
        sv = etree.SubElement(mv, "ScalarVariable", name=nm, valueReference=str(n + k), causality=caus,
                              variability=var, description=f"added {nm}")
        r = etree.SubElement(sv, "Real", declaredType=dt)
        if start is not None:
            r.set("start", start)
    outs = root.find("ModelStructure").find("Outputs")
    etree.SubElement(outs, "Unknown", index=str(pos + 1), dependencies="")
    src = tmp_path / "modelDescription.xml"
    src.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    for mode, out in (("md", "md3.xml"), ("header", "vars3.h"), ("build", "bd.xml")):
        subprocess.run([sys.executable, str(GEN), mode, str(src), str(tmp_path / out), "RailVehicle"], check=True)
    md3 = read_model_description(str(tmp_path / "md3.xml"), validate=True)
    by = {v.name: v for v in md3.modelVariables}
    assert by["extra.force"].valueReference == n and by["extra.force"].declaredType.unit == "N"
    gain = by["extraGain"]
    assert gain.valueReference == n + 1 and [int(d.start) for d in gain.dimensions] == [4]
    assert gain.start.split() == ["0.5", "1.0", "1.5", "2.0"] and gain.declaredType.name == "Factor"
    assert "extra.force" in [o.variable.name for o in md3.outputs]
    h = (tmp_path / "vars3.h").read_text()
    lens = [int(x) for x in re.search(r"FMU3_LEN\[\d+\] = \{([^}]*)\}", h).group(1).replace(",", " ").split()]
    assert len(lens) == n + 5 and lens[n:] == [1, 4, 0, 0, 0]


# ------------------------------------------------------------ the same numbers as FMI 2 ----

def rails(t: float) -> dict[str, float]:
    out = {}
    for j in range(1, 5):
        w = 9.0 + j
        out |= {f"wheelset[{j}].rail.y": 2e-3 * np.sin(w * t), f"wheelset[{j}].rail.vy": 2e-3 * w * np.cos(w * t),
                f"wheelset[{j}].rail.z": 3e-3 * np.sin(2 * w * t + j)}
    return out


def loads(t: float) -> dict[str, float]:
    out = {}
    for k in range(1, 9):
        out |= {f"load[{k}].x": -2.5 * k + 69.4 * t, f"load[{k}].Fz": 7e4 + 5e3 * np.sin(30 * t + k),
                f"load[{k}].Fy": 2e3 * np.cos(20 * t + k)}
    return out


def track(t: float) -> dict[str, float]:
    return {f"wheelset[{j}].x": 100.0 - 2.5 * j + 69.4 * t for j in range(1, 5)}


#: FMU -> (parameters by FMI 2 name, inputs(t), seconds); the vehicle starts displaced, so that the
#: flanges strike within the run
RUNS = {"RailVehicle": ({"v": 250 / 3.6, "q_start[1]": 0.018, "q_start[5]": -0.017}, rails, 3.0),
        "Bridge": ({}, loads, 2.0), "Track": ({"v": 70.0}, track, 2.0)}


def scalar_view(md3) -> dict[str, tuple[int, int]]:
    """FMI 2 scalar name -> (FMI 3 value reference, element index from 0)."""
    out = {}
    for v in md3.modelVariables:
        if v.dimensions:
            for k in range(int(v.dimensions[0].start)):
                out[f"{v.name}[{k + 1}]"] = (v.valueReference, k)
        else:
            out[v.name] = (v.valueReference, 0)
    return out


@pytest.mark.parametrize("name", NAMES)
def test_outputs_are_bit_identical_to_fmi2_through_fmpy_fmu3slave(name):
    f3 = fmu3(name)
    p2 = fmu_path(name)
    md2 = read_model_description(str(p2))
    params, inputs, T = RUNS[name]
    two = {v.name: v for v in md2.modelVariables}
    view = scalar_view(f3.md)
    outs2 = [v for v in md2.modelVariables if v.causality == "output" and v.type == "Real"]
    outs3 = [v for v in f3.md.modelVariables if v.causality == "output" and v.type == "Float64"]
    s2 = FMU2Slave(guid=md2.guid, unzipDirectory=unzipped_fmu(p2), modelIdentifier=name, instanceName="two")
    s3 = FMU3Slave(guid=f3.token, unzipDirectory=str(f3.dir), modelIdentifier=name, instanceName="three")
    s2.instantiate()
    s3.instantiate()
    s2.setupExperiment(startTime=0.0)
    s2.enterInitializationMode()
    s3.enterInitializationMode(startTime=0.0)
    # array parameters are set whole in FMI 3: start values, overridden element by element
    arrays: dict[int, list[float]] = {}
    for k, x in params.items():
        vr3, e = view[k]
        s2.setReal([two[k].valueReference], [x])
        if vr3 not in arrays:
            n = f3.length(next(v.name for v in f3.md.modelVariables if v.valueReference == vr3))
            arrays[vr3] = [float(y) for y in str(next(v.start for v in f3.md.modelVariables
                                                      if v.valueReference == vr3)).split()] if n > 1 else [x]
        arrays[vr3][e] = x
    for vr3, xs in arrays.items():
        s3.setFloat64([vr3], xs)
    s2.exitInitializationMode()
    s3.exitInitializationMode()
    H, t = 1e-3, 0.0
    n3 = sum(f3.length(v.name) for v in outs3)
    for _ in range(int(round(T / H))):
        u = inputs(t)
        s2.setReal([two[k].valueReference for k in u], list(u.values()))
        s3.setFloat64([view[k][0] for k in u], list(u.values()))
        s2.doStep(t, H)
        s3.doStep(t, H)
        t += H
        a = s2.getReal([v.valueReference for v in outs2])
        b = s3.getFloat64([v.valueReference for v in outs3], n3)
        assert bits(a).tobytes() == bits(b).tobytes(), f"t = {t}"      # FMI 3 lists elements in FMI 2 order
    assert sum(x != 0.0 for x in b) >= 4                   # a run that moves, not one of zeros
    for s in (s2, s3):
        s.terminate()
        s.freeInstance()


@pytest.mark.parametrize("name", NAMES)
def test_outputs_are_bit_identical_to_fmi2_through_simulate_fmu(name):
    f3 = fmu3(name)
    stop = 2.0
    start2 = {"v": 240 / 3.6, "q_start[1]": 0.012} if name == "RailVehicle" else {}
    start3 = {"v": 240 / 3.6, "q_start": [0.012] + [0.0] * 22} if name == "RailVehicle" else {}
    r2 = simulate_fmu(str(fmu_path(name)), stop_time=stop, output_interval=1e-3, start_values=start2)
    r3 = simulate_fmu(str(f3.path), stop_time=stop, output_interval=1e-3, start_values=start3)
    assert len(r2) == len(r3) > 1000
    assert bits(r2["time"]).tolist() == bits(r3["time"]).tolist()
    view = scalar_view(f3.md)
    compared = 0
    for n in r2.dtype.names[1:]:
        vr3, k = view[n]
        col = next(v.name for v in f3.md.modelVariables if v.valueReference == vr3)
        b = r3[col] if r3[col].ndim == 1 else r3[col][:, k]
        assert bits(r2[n]).tobytes() == bits(b).tobytes(), n
        compared += 1
    assert compared == len(r2.dtype.names) - 1 > 10


# ----------------------------------------------------------------------- refusals ----

def started(f: F3.FMU3, values: dict | None = None) -> F3.Instance3:
    s = f.instantiate()
    assert s.c, s.messages()
    assert s.start(values) == OK, s.messages()
    return s


REFUSALS = {
    # name: (call on a started vehicle instance, text the log line must contain)
    "nValues one short of the array": (lambda f, s: s.set_float64([f.by_name["q_start"].valueReference], [0.0] * 22),
                                       "nValues = 22"),
    "nValues one too many for a get": (lambda f, s: s.get_float64([f.by_name["q"].valueReference], 24)[0],
                                       "nValues = 24"),
    "a reference inside an array": (lambda f, s: s.get_float64([f.by_name["q"].valueReference + 1], 1)[0],
                                    "unknown value reference"),
    "a reference beyond the last": (lambda f, s: s.set_float64([100000], [1.0]), "unknown value reference 100000"),
    "a Float64 read as Int32": (lambda f, s: s.lib.fmi3GetInt32(s.c, (C.c_uint * 1)(f.by_name["v"].valueReference), 1,
                                                                (C.c_int32 * 1)(), 1), "is of type Float64"),
    "an output set": (lambda f, s: s.set_float64([f.by_name["wheelset[1].y"].valueReference], [0.1]), "not settable"),
    "a fixed parameter set in Step Mode": (lambda f, s: s.set_float64([f.by_name["q_start"].valueReference], [0.0] * 23),
                                           "fixed parameter"),
    "a value below its minimum": (lambda f, s: s.set_float64([f.by_name["v"].valueReference], [-1.0]), "v = -1"),
    "fmi3ExitInitializationMode in Step Mode": (lambda f, s: s.lib.fmi3ExitInitializationMode(s.c), "Step Mode"),
    "fmi3EnterEventMode without event mode": (lambda f, s: s.lib.fmi3EnterEventMode(s.c), "fmi3EnterEventMode"),
    "fmi3EnterStepMode": (lambda f, s: s.lib.fmi3EnterStepMode(s.c), "fmi3EnterStepMode"),
    "a step from another time": (lambda f, s: s.do_step(1.0, 1e-3)[0], "currentCommunicationPoint"),
    "a Model Exchange call": (lambda f, s: s.lib.fmi3GetNumberOfContinuousStates(s.c, C.byref(C.c_size_t())),
                              "Model Exchange only"),
}


@pytest.mark.parametrize("case", list(REFUSALS))
def test_a_refused_call_changes_nothing_and_says_why(vehicle3, case):
    call, text = REFUSALS[case]
    s = started(vehicle3, {"v": 250 / 3.6})
    for t in range(20):
        assert s.do_step(t * 1e-3, 1e-3)[0] == OK
    before = s.all_float64()
    st, state = s.get_state()
    _, before_bytes = s.serialize(state)
    assert call(vehicle3, s) == ERROR
    assert any(text in m for m in s.messages()), s.messages()[-2:]
    assert bits(s.all_float64()).tolist() == bits(before).tolist()     # gets stay allowed in the error state
    st, after = s.get_state()
    after_bytes = s.serialize(after)[1]
    # the whole state but the mode (now the error state: payload bytes 0-3) is as it was
    assert len(after_bytes) == len(before_bytes)
    assert after_bytes[:24] == before_bytes[:24] and after_bytes[28:-8] == before_bytes[28:-8]
    assert after_bytes[24:28] != before_bytes[24:28]
    assert s.lib.fmi3Reset(s.c) == OK
    s.free()


def test_calls_out_of_sequence_before_initialization_are_refused():
    f = fmu3("RailVehicle")
    s = f.instantiate()
    assert s.do_step(0.0, 1e-3)[0] == ERROR and "not allowed in state 'Instantiated'" in s.messages()[-1]
    assert s.lib.fmi3Reset(s.c) == OK
    assert s.lib.fmi3ExitInitializationMode(s.c) == ERROR
    s.free()
    # event mode and Model Exchange are not offered: instantiation refused with a log line
    s = f.instantiate(event_mode=True)
    assert not s.c and "eventModeUsed" in s.messages()[-1]
    s = f.instantiate(token="{not-the-token}")
    assert not s.c and "instantiation token" in s.messages()[-1]


def test_the_fmi3_logger_gets_the_text_as_it_is(vehicle3):
    """No printf format on the FMI 3 path: a '%' arrives once (FMI 2 escapes it as '%%')."""
    s = vehicle3.instantiate()
    cats = (C.c_char_p * 1)(b"50%")
    assert s.lib.fmi3SetDebugLogging(s.c, True, 1, cats) == ERROR
    assert s.messages()[-1].endswith("unknown log category '50%'")
    s.free()


# ------------------------------------------------------------------------ FMU state ----

def test_a_serialized_state_round_trips_bit_exactly_and_damaged_ones_are_refused(vehicle3):
    s = started(vehicle3, {"v": 250 / 3.6, "q_start": [0.018] + [0.0] * 22})
    t = 0.0
    for _ in range(200):
        assert s.do_step(t, 1e-3)[0] == OK
        t += 1e-3
    st, saved = s.get_state()
    st, data = s.serialize(saved)
    assert st == OK
    t0 = t
    for _ in range(100):
        s.do_step(t, 1e-3)
        t += 1e-3
    later = s.all_float64()
    # a second instance takes the bytes and continues to the same bits
    s2 = started(vehicle3, {"v": 250 / 3.6})
    st, restored = s2.deserialize(data)
    assert st == OK and s2.lib.fmi3SetFMUState(s2.c, restored) == OK
    assert s2.serialize(restored)[1] == data
    t = t0
    for _ in range(100):
        assert s2.do_step(t, 1e-3)[0] == OK
        t += 1e-3
    assert bits(s2.all_float64()).tolist() == bits(later).tolist()
    # truncated, and one byte altered: refused, and the state given to reuse is left as it was
    for bad in (data[:-1], data[:100] + bytes([data[100] ^ 1]) + data[101:]):
        st, _ = s2.deserialize(bad, into=restored)
        assert st == ERROR
        assert any(w in s2.messages()[-1] for w in ("bytes, expected", "checksum")), s2.messages()[-1]
        assert s2.serialize(restored)[1] == data
        assert s2.lib.fmi3Reset(s2.c) == OK
    s.free()
    s2.free()


# -------------------------------------------------------------------------- discard ----

def test_a_discarded_step_returns_fmi3discard_with_its_last_successful_time(vehicle3):
    """A flange stiffness at the limit of double precision: the contact force overflows inside
    a 20 ms communication step of 1 ms internal steps. fmi3DoStep returns fmi3Discard with the
    time of the last good internal step, and the instance is in Step Discarded: values, states and
    termination are allowed, another step is not; a restored state runs again."""
    start = {"G": 1e306, "q_start": [0.0149] + [0.0] * 22, "qd_start": [0.5] + [0.0] * 22}
    s = started(vehicle3, start)
    vr_it = (C.c_uint * 1)(vehicle3.by_name["maxIterations"].valueReference)
    assert s.lib.fmi3SetInt32(s.c, vr_it, 1, (C.c_int32 * 1)(1000000), 1) == OK
    st0, at_start = s.get_state()

    def run_to_discard() -> tuple[int, float, float]:
        t, st, last = 0.0, OK, None
        while t < 0.5:
            st, last = s.do_step(t, H)
            if st != OK:
                break
            t += H
        return st, t, last
    H = 0.02
    st, t, last = run_to_discard()
    assert st == DISCARD, s.messages()[-2:]
    assert t <= last < t + H
    assert any(f"last successful time {last:.9g}" in m for m in s.messages())
    # the model's own message names the FMI 3.0 call it answers, as the layer's messages do
    assert any(m.startswith("fmi3DoStep: ") and "last successful time" in m for m in s.messages()), s.messages()[-2:]
    assert not any("fmi2" in m for m in s.messages())
    assert all(np.isfinite(s.all_float64()))
    st, discarded = s.get_state()
    assert st == OK
    assert s.do_step(last, H)[0] == ERROR and "not allowed in state 'Step Discarded'" in s.messages()[-1]
    assert s.lib.fmi3SetFMUState(s.c, discarded) == OK and s.lib.fmi3Terminate(s.c) == OK
    assert s.lib.fmi3SetFMUState(s.c, at_start) == OK
    assert run_to_discard() == (DISCARD, t, last)        # the restored state runs the same way again
    s.free()


@pytest.mark.parametrize("name", ["RailVehicle", "Bridge", "Track"])
def test_the_fmi3_binaries_name_no_fmi2_function(name):
    """Every message text in an FMI 3.0 binary, the models' own discard messages included, names
    FMI 3.0 calls: the models take the function names' prefix from the layer (fmu_api)."""
    so = Path(unzipped_fmu(F3.fmi3_path(name))) / "binaries" / "x86_64-linux" / f"{name}.so"
    data = so.read_bytes()
    assert b"fmi3DoStep" in data and b"%sDoStep: " in data
    assert re.search(rb"fmi2[A-Z]", data) is None, re.search(rb"fmi2[A-Z]\w*", data).group()   # no FMI 2.0 name


def test_the_fmu_builds_from_its_sources_with_fmpy_and_runs_to_the_same_bits(tmp_path):
    """fmpy's builder (CMake, reading sources/buildDescription.xml) rebuilds the Track from the
    sources it ships; the rebuilt binary steps to the bits of the shipped one."""
    f = fmu3("Track")
    tree = tmp_path / "tree"
    F3.zipfile.ZipFile(f.path).extractall(tree)
    shipped = tree / "binaries" / "x86_64-linux" / "Track.so"
    keep = tmp_path / "shipped.so"
    keep.write_bytes(shipped.read_bytes())
    shutil.rmtree(tree / "binaries")
    (tmp_path / "cmake").mkdir()
    build_platform_binary(str(tree), build_dir=str(tmp_path / "cmake"))
    rebuilt = tree / "binaries" / "x86_64-linux" / "Track.so"
    assert rebuilt.exists()
    rows = {}
    for which, so in (("shipped", keep), ("rebuilt", rebuilt)):
        s = F3.FMU3(f.path, so=so).instantiate()
        assert s.start({"v": 70.0}) == OK
        t, out = 0.0, []
        for _ in range(200):
            u = track(t)
            s.set_float64([f.by_name[k].valueReference for k in u], list(u.values()))
            assert s.do_step(t, 1e-3)[0] == OK
            t += 1e-3
            out += s.all_float64()
        s.free()
        rows[which] = bits(out).tobytes()
    assert rows["rebuilt"] == rows["shipped"]


@pytest.mark.parametrize("name", NAMES)
def test_the_win64_dll_needs_system_dlls_only_and_exports_every_fmi3_function(name):
    f = fmu3(name)
    if f"binaries/x86_64-windows/{name}.dll" not in f.zip_names:
        pytest.skip("built without mingw-w64 (WIN64=0)")
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    if objdump is None:
        pytest.skip("x86_64-w64-mingw32-objdump not found")
    text = subprocess.run([objdump, "-p", str(f.dir / "binaries" / "x86_64-windows" / f"{name}.dll")],
                          capture_output=True, text=True, check=True).stdout
    imports = set(re.findall(r"DLL Name: (\S+)", text))
    assert imports and all(re.fullmatch(r"(kernel32|msvcrt|ucrtbase|api-ms-win-crt-[a-z0-9-]+)\.dll", i, re.I)
                           for i in imports), imports
    table = text.split("[Ordinal/Name Pointer] Table")[1].split("\n\n")[0]
    exports = set(re.findall(r"\]\s+(\w+)\s*$", table, re.M))
    assert set(F3.fmi3_function_names()) <= exports
    assert not any(e.startswith("fmi2") for e in exports)


def test_output_derivatives_of_an_array_are_those_of_its_elements(vehicle3):
    """fmi3GetOutputDerivatives on q gives q' = qd, element by element, as the FMI 2 FMU does for
    each q[k]; on qdd (no third derivative in Newmark's scheme) zeros and fmi3Warning naming the
    first element; a wrong nValues is refused."""
    s = started(vehicle3, {"v": 250 / 3.6, "q_start": [0.01] + [0.0] * 22})
    for k in range(50):
        assert s.do_step(k * 1e-3, 1e-3)[0] == OK
    q, qd, qdd = (vehicle3.by_name[n].valueReference for n in ("q", "qd", "qdd"))
    assert s.lib.fmi3SetDebugLogging(s.c, True, 1, (C.c_char_p * 1)(b"logStatusWarning")) == OK
    order, out = (C.c_int32 * 1)(1), (C.c_double * 23)()
    assert s.lib.fmi3GetOutputDerivatives(s.c, (C.c_uint * 1)(q), 1, order, out, 23) == OK
    assert bits(list(out)).tolist() == bits(s.get_float64([qd])[1]).tolist() and any(x != 0 for x in out)
    assert s.lib.fmi3GetOutputDerivatives(s.c, (C.c_uint * 1)(qdd), 1, order, out, 23) == 1     # fmi3Warning
    assert list(out) == [0.0] * 23 and "qdd[1]: no derivative" in s.messages()[-1]
    assert s.lib.fmi3GetOutputDerivatives(s.c, (C.c_uint * 1)(q), 1, order, out, 22) == ERROR
    assert "nValues = 22, but q holds 23 values" in s.messages()[-1]
    s.free()


# The FMI 3.0 Co-Simulation state machine for an FMU without event mode, clocks or structural
# parameters, transcribed from the standard independently of fmi3_cs.c: the states in which each
# function may be called (Step Discarded: after fmi3Discard; the importer may read values, save
# or set states, terminate or reset, but not step).
STATES = ("Instantiated", "Initialization Mode", "Step Mode", "Step Discarded", "Terminated")
ALLOWED = {
    "fmi3EnterInitializationMode": {"Instantiated"},
    "fmi3ExitInitializationMode": {"Initialization Mode"},
    "fmi3DoStep": {"Step Mode"},
    "fmi3Terminate": {"Step Mode", "Step Discarded"},
    "fmi3GetFloat64": {"Initialization Mode", "Step Mode", "Step Discarded", "Terminated"},
    "fmi3SetFloat64": {"Instantiated", "Initialization Mode", "Step Mode"},
    "fmi3GetOutputDerivatives": {"Step Mode", "Step Discarded", "Terminated"},
    "fmi3GetFMUState": set(STATES),
    "fmi3Reset": set(STATES),
    "fmi3EnterEventMode": set(),
    "fmi3EnterStepMode": set(),
}


def in_state(f: F3.FMU3, state: str) -> F3.Instance3:
    s = f.instantiate()
    if state == "Instantiated":
        return s
    if state == "Step Discarded":          # the flange force overflows within the first steps
        assert s.start({"G": 1e306, "q_start": [0.0149] + [0.0] * 22, "qd_start": [0.5] + [0.0] * 22}) == OK
        t = 0.0
        while s.do_step(t, 1e-3)[0] == OK:
            t += 1e-3
            assert t < 0.5
        return s
    assert s.lib.fmi3EnterInitializationMode(s.c, False, 0.0, 0.0, False, 0.0) == OK
    if state == "Initialization Mode":
        return s
    assert s.lib.fmi3ExitInitializationMode(s.c) == OK
    if state == "Terminated":
        assert s.lib.fmi3Terminate(s.c) == OK
    return s


def call(f: F3.FMU3, s: F3.Instance3, fn: str) -> int:
    q, rail = f.by_name["q"].valueReference, f.by_name["wheelset[1].rail.y"].valueReference
    if fn == "fmi3EnterInitializationMode":
        return s.lib.fmi3EnterInitializationMode(s.c, False, 0.0, 0.0, False, 0.0)
    if fn == "fmi3DoStep":          # from t = 0, the time of every instance in Step Mode here
        return s.do_step(0.0, 1e-3)[0]
    if fn == "fmi3GetFloat64":
        return s.get_float64([q])[0]
    if fn == "fmi3SetFloat64":
        return s.set_float64([rail], [1e-4])
    if fn == "fmi3GetOutputDerivatives":
        return s.lib.fmi3GetOutputDerivatives(s.c, (C.c_uint * 1)(q), 1, (C.c_int32 * 1)(1), (C.c_double * 23)(), 23)
    if fn == "fmi3GetFMUState":
        st, state = s.get_state()
        if st == OK:
            s.lib.fmi3FreeFMUState(s.c, C.byref(state))
        return st
    return getattr(s.lib, fn)(s.c)


@pytest.mark.parametrize("fn", list(ALLOWED))
def test_every_function_follows_the_fmi3_state_machine(vehicle3, fn):
    for state in STATES:
        s = in_state(vehicle3, state)
        n = len(s.log)
        st = call(vehicle3, s, fn)
        refused = [m for m in s.messages()[n:] if "not allowed in state" in m]
        if state in ALLOWED[fn]:
            assert st in (OK, 1) and not refused, (fn, state, st, s.messages()[n:])
        else:
            assert st == ERROR and refused and f"'{state}'" in refused[0], (fn, state, st, s.messages()[n:])
        s.free()

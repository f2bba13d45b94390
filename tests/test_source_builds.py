"""Every FMU builds from the sources it ships, the way importers build them:

- fmpy's own builder (fmpy.build.build_platform_binary, CMake; for FMI 2.0 it compiles the
  <SourceFiles> of the model description with sources/ and fmpy's FMI headers on the include
  path, no buildDescription.xml needed) rebuilds each FMU with its binaries removed, and the
  rebuilt library gives the shipped one's results and serialized states bit for bit;
- with FMI2_FUNCTION_PREFIX, the vehicle and the bridge compile into one C program (the project's
  C driver, linked with both) without clashing symbols, and that program, running the two coupled,
  gives what the shipped shared libraries give, bit for bit. Without the prefix the link fails.
- likewise with FMI3_FUNCTION_PREFIX for the FMI 3.0 vehicle and bridge, linked with the FMI 3.0
  driver (tests/c/fmi3_driver.c): each runs its scenario from the one program as its shipped
  shared library does, bit for bit, outputs and serialized state.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import fmi2_ctypes as F
from railfmu.core.fmu import fmu_path, unzipped_fmu
from scenarios import SCENARIOS, T1, T2, scenario_plan
from test_stepper_regression import build_flags

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "c"))
import fmu_plan  # noqa: E402



def linux_driver() -> Path:
    exe = Path(os.environ.get("RAILFMU_FMU_DIR", ROOT / "build")) / "tests" / "fmi_driver"
    if not exe.exists():
        pytest.fail(f"{exe} is not built: run `make driver` (make test builds it)")
    return exe


def run(cmd: list, **kw) -> str:
    out = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600, **kw)
    assert out.returncode == 0, (cmd, out.stdout[-3000:], out.stderr[-3000:])
    return out.stdout


def fmi_headers() -> str:
    import fmpy
    return os.path.join(os.path.dirname(fmpy.__file__), "c-code")


@pytest.mark.parametrize("name", ["RailVehicle", "Bridge", "Track"])
def test_fmpy_builder_rebuilds_the_fmu_from_its_sources_bit_identically(name, tmp_path):
    if shutil.which("cmake") is None:
        pytest.fail("cmake not found (the test extra of python/pyproject.toml installs it)")
    from fmpy.build import build_platform_binary
    fmu = F.FMU(fmu_path(name))
    tree = tmp_path / "fmu"
    with zipfile.ZipFile(fmu.path) as z:
        z.extractall(tree)
    shutil.rmtree(tree / "binaries")
    (tmp_path / "cmake").mkdir()
    build_platform_binary(tree, build_dir=tmp_path / "cmake")
    rebuilt = tree / "binaries" / "linux64" / f"{name}.so"
    assert rebuilt.exists()
    plan = scenario_plan(fmu, tmp_path)
    outs = {}
    for which, so in (("shipped", fmu.so), ("rebuilt", rebuilt)):
        run([linux_driver(), "trace", so, plan, T1, T2, tmp_path / f"{which}.state", tmp_path / f"{which}.out"])
        outs[which] = ((tmp_path / f"{which}.out").read_bytes(), (tmp_path / f"{which}.state").read_bytes())
    assert len(outs["shipped"][0]) > 0
    assert outs["rebuilt"] == outs["shipped"]


def compile_objects(fmu: F.FMU | Path, out: Path, prefix: str | None, only: tuple[str, ...] = (),
                    macro: str = "FMI2_FUNCTION_PREFIX") -> list[Path]:
    """The sources/ of the FMU (an FMU object or an FMU file; or those named in `only`) compiled
    to object files, with `macro`=prefix (FMI2_FUNCTION_PREFIX or FMI3_FUNCTION_PREFIX) if given."""
    path = Path(fmu) if isinstance(fmu, (str, Path)) else fmu.path
    src = out / "sources"
    with zipfile.ZipFile(path) as z:
        for n in z.namelist():
            if n.startswith("sources/") and n.endswith((".c", ".h")):
                (src / Path(n).name).parent.mkdir(parents=True, exist_ok=True)
                (src / Path(n).name).write_bytes(z.read(n))
    # the compiler and flags of this build (CC, OPT, FP contract), recorded beside the FMI 2.0 FMUs
    cc, flags = build_flags(fmu_path(Path(path).stem))
    objs = []
    for c in sorted(src.glob("*.c")):
        if only and c.name not in only:
            continue
        o = out / (c.stem + ".o")
        run([*cc, *flags, *([f"-D{macro}={prefix}"] if prefix else []), f"-I{src}",
             f"-I{fmi_headers()}", "-c", "-o", o, c])
        objs.append(o)
    return objs


def coupling_links(vehicle: F.FMU, bridge: F.FMU) -> str:
    """The vehicle's four wheelsets on loads 1-4 of the bridge, and the rail under them back."""
    v, b = vehicle.by_name, bridge.by_name
    lines = []
    for j in range(1, 5):
        for out, inp in (("x", "x"), ("railFz", "Fz"), ("railFy", "Fy")):
            lines.append(f"link 1 {v[f'wheelset[{j}].{out}'].vr} 2 {b[f'load[{j}].{inp}'].vr}")
        for out, inp in (("z", "z"), ("vz", "vz"), ("y", "y"), ("vy", "vy")):
            lines.append(f"link 2 {b[f'load[{j}].{out}'].vr} 1 {v[f'wheelset[{j}].rail.{inp}'].vr}")
    return "\n".join(lines) + "\n"


def test_vehicle_and_bridge_compiled_with_prefixes_link_into_one_program(tmp_path):
    vehicle, bridge = F.FMU(fmu_path("RailVehicle")), F.FMU(fmu_path("Bridge"))
    cc, flags = build_flags(vehicle.path)
    objs = {f.identifier: compile_objects(f, tmp_path / f.identifier, f"{f.identifier}_") for f in (vehicle, bridge)}
    linked = tmp_path / "linked_driver"
    run([*cc, *flags, "-DDRIVER_LINKED=X(RailVehicle) X(Bridge)", f"-I{fmi_headers()}", "-o", linked,
         ROOT / "tests" / "c" / "fmi_driver.c", *objs["RailVehicle"], *objs["Bridge"], "-lpthread", "-lm"])
    # the vehicle (250 km/h, the paper's start) drives onto the bridge; loads and rail motion coupled
    speed = vehicle.by_name["v"].start
    vplan, bplan, links = tmp_path / "vehicle.plan", tmp_path / "bridge.plan", tmp_path / "links"
    vplan.write_text(fmu_plan.plan_text(vehicle.path, start={"x_0": -12.0}))
    bplan.write_text(fmu_plan.plan_text(bridge.path, start={"v": speed}))
    links.write_text(coupling_links(vehicle, bridge))
    T = 1.0
    run([linked, "couple", "RailVehicle", vplan, "Bridge", bplan, links, T, tmp_path / "linked.out"])
    run([linux_driver(), "couple", vehicle.so, vplan, bridge.so, bplan, links, T, tmp_path / "shared.out"])
    a = (tmp_path / "linked.out").read_bytes()
    assert a == (tmp_path / "shared.out").read_bytes()
    rows = np.frombuffer(a).reshape(int(round(T / vehicle.step)), -1)
    nv = len(vehicle.reals())
    bridge_z = rows[:, nv + bridge.reals().index(bridge.by_name["midspan.z"].vr)]
    rail_z = rows[:, vehicle.reals().index(vehicle.by_name["wheelset[1].rail.z"].vr)]
    assert bridge_z.max() > 1e-3 and rail_z.max() > 1e-4          # the coupling works both ways
    # the control: without the prefix the two FMUs' wrappers and models clash at link time
    plain = [p for f in (vehicle, bridge)
             for p in compile_objects(f, tmp_path / f"{f.identifier}-plain", None, ("fmi2_cs.c", "model.c"))]
    clash = subprocess.run([*cc, "-o", str(tmp_path / "clash"), *map(str, plain), "-lm", "-shared"],
                           capture_output=True, text=True)
    assert clash.returncode != 0 and "multiple definition" in clash.stderr and "fmi2DoStep" in clash.stderr


def test_fmi3_vehicle_and_bridge_compiled_with_prefixes_link_into_one_program(tmp_path):
    """The FMI 3.0 sources with FMI3_FUNCTION_PREFIX: both FMUs in one program with the FMI 3.0
    driver, each giving its shipped library's outputs and serialized state on its scenario."""
    names = ("RailVehicle", "Bridge")
    fmus = {n: fmu_path(n, fmi_version=3) for n in names}
    cc, flags = build_flags(fmu_path("RailVehicle"))
    objs = [o for n in names for o in compile_objects(fmus[n], tmp_path / n, f"{n}_", macro="FMI3_FUNCTION_PREFIX")]
    linked = tmp_path / "linked_driver3"
    run([*cc, *flags, "-DDRIVER_LINKED=X(RailVehicle) X(Bridge)", f"-I{fmi_headers()}", "-o", linked,
         ROOT / "tests" / "c" / "fmi3_driver.c", *objs, "-lm"])
    shared_driver = Path(os.environ.get("RAILFMU_FMU_DIR", ROOT / "build")) / "tests" / "fmi3_driver"
    if not shared_driver.exists():
        pytest.fail(f"{shared_driver} is not built: run `make driver` (make test builds it)")
    for n in names:
        d = Path(unzipped_fmu(fmus[n]))
        start, inputs = SCENARIOS[n]
        plan = tmp_path / f"{n}.plan3"
        plan.write_text(fmu_plan.plan3_text(d / "modelDescription.xml", start=start, inputs=inputs))
        out = {}
        for which, exe, so in (("linked", linked, n), ("shared", shared_driver,
                                                         d / "binaries" / "x86_64-linux" / f"{n}.so")):
            run([exe, "trace", so, plan, T1, T2, tmp_path / f"{n}-{which}.state", tmp_path / f"{n}-{which}.out"])
            out[which] = ((tmp_path / f"{n}-{which}.out").read_bytes(), (tmp_path / f"{n}-{which}.state").read_bytes())
        assert len(out["shared"][0]) > 1000 and out["linked"] == out["shared"], n
    # the control: without the prefix the two FMUs' FMI 3.0 layers clash at link time
    plain = [p for n in names for p in compile_objects(fmus[n], tmp_path / f"{n}-plain", None, ("fmi3_cs.c", "model.c"))]
    clash = subprocess.run([*cc, "-o", str(tmp_path / "clash"), *map(str, plain), "-lm", "-shared"],
                           capture_output=True, text=True)
    assert clash.returncode != 0 and "multiple definition" in clash.stderr and "fmi3DoStep" in clash.stderr

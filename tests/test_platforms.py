"""The win64 binaries (binaries/win64/<id>.dll, cross-built with mingw-w64) against the linux64
ones, for every FMU: system DLLs only, the same exported functions, and under wine the same
results to the bit, for a run of a few seconds and for a state serialized on one platform and
restored on the other, in both directions. The Windows build of the project's C driver
(tests/c/fmi_driver.c) drives the DLLs; its Linux build the .so. The FMI 3.0 FMUs'
binaries/x86_64-windows DLLs get the same run and state check through the FMI 3.0 driver
(tests/c/fmi3_driver.c), against their binaries/x86_64-linux .so.

Bit-identity across platforms holds because every operation the models use is correctly rounded
in IEEE-754 arithmetic: the Bridge and the Track take sin, cos and exp from
fmu_src/common/portable_math.h, not from the C library (MinGW's x87-based sin and cos differ from
glibc's in the last bits for a fraction of the arguments); the vehicle needs only sqrt.

Skipped where the cross compiler or wine is missing (`make deps-win64` installs them), unless
RAILFMU_REQUIRE_WIN64 is set, as CI does: then that is a failure."""
from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import pytest

import fmi2_ctypes as F
from railfmu.core.fmu import fmu_path, unzipped_fmu
from scenarios import SCENARIOS, T1, T2, scenario_plan

ROOT = Path(__file__).resolve().parents[1]
BUILD = ROOT / "build"
sys.path.insert(0, str(ROOT / "tests" / "c"))
import fmu_plan  # noqa: E402

OBJDUMP = "x86_64-w64-mingw32-objdump"
# what a DLL may import: the system's (FMI tools on Windows need nothing else installed)
SYSTEM_DLL = re.compile(r"(kernel32|msvcrt|ucrtbase|api-ms-win-crt-[a-z0-9-]+)\.dll", re.I)


def require(what: str, ok: bool) -> None:
    if not ok:
        if os.environ.get("RAILFMU_REQUIRE_WIN64"):
            pytest.fail(f"{what} (RAILFMU_REQUIRE_WIN64 is set)")
        pytest.skip(f"{what}: `make deps-win64` installs the cross compiler and wine")


@pytest.fixture(scope="module", params=["RailVehicle", "Bridge", "Track"])
def fmu(request) -> F.FMU:
    f = F.FMU(fmu_path(request.param))
    require(f"{f.path.name} has no binaries/win64", f"binaries/win64/{f.identifier}.dll"
            in zipfile.ZipFile(f.path).namelist())
    return f


def dll(fmu: F.FMU) -> Path:
    return fmu.dir / "binaries" / "win64" / f"{fmu.identifier}.dll"


# ----------------------------------------------------------------------- the binaries ----

def fmi2_cosimulation_functions() -> set[str]:
    """The fmi2 functions of the Common and the Co-Simulation sections of the standard header
    (fmpy's copy), which a Co-Simulation FMU must export."""
    import fmpy
    text = (Path(fmpy.__file__).parent / "c-code" / "fmi2Functions.h").read_text()
    names, section = set(), None
    for line in text.splitlines():
        if "Functions for FMI2 for Model Exchange" in line:
            section = "me"
        elif "Functions for FMI2 for Co-Simulation" in line or "Common Functions" in line:
            section = "cs"
        m = re.match(r"#define (fmi2\w+)\s+fmi2FullName", line)
        if m and section == "cs":
            names.add(m.group(1))
    assert len(names) >= 30, names
    return names


def dll_exports_and_imports(path: Path) -> tuple[set[str], set[str]]:
    require(f"{OBJDUMP} not found", shutil.which(OBJDUMP) is not None)
    text = subprocess.run([OBJDUMP, "-p", str(path)], capture_output=True, text=True, check=True).stdout
    imports = set(re.findall(r"DLL Name: (\S+)", text))
    table = text.split("[Ordinal/Name Pointer] Table")[1].split("\n\n")[0]
    exports = set(re.findall(r"\]\s+(\w+)\s*$", table, re.M))
    return exports, imports


def so_exports(path: Path) -> set[str]:
    out = subprocess.run(["nm", "-D", "--defined-only", str(path)], capture_output=True, text=True, check=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.split()[1:2] == ["T"]}


def test_win64_dll_needs_system_dlls_only_and_exports_what_the_so_does(fmu):
    exports, imports = dll_exports_and_imports(dll(fmu))
    assert imports and all(SYSTEM_DLL.fullmatch(i) for i in imports), imports   # no libgcc_s, no winpthread
    linux = so_exports(fmu.so)
    assert fmi2_cosimulation_functions() <= linux
    assert exports == linux, (exports ^ linux)


# ------------------------------------------------------------------------ under wine ----

def wine_env() -> dict:
    env = dict(os.environ)
    env.setdefault("WINEPREFIX", str(BUILD / "wine"))     # created once by the Makefile
    env["WINEDEBUG"] = "-all"
    return env


def win_path(p: Path) -> str:
    return "Z:" + str(Path(p).resolve())                 # wine maps the Unix root to Z:


@pytest.fixture(scope="module", autouse=True)
def wine_server():
    """One wineserver for the module (each wine run would otherwise start and stop its own,
    which costs seconds); stopped at the end."""
    if shutil.which("wineserver"):
        subprocess.run(["wineserver", "-p", "60"], env=wine_env(), stdin=subprocess.DEVNULL,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)
    yield
    if shutil.which("wineserver"):
        subprocess.run(["wineserver", "-k"], env=wine_env(), stdin=subprocess.DEVNULL,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)


def drive(exe: str, *args, timeout: float = 300, driver: str = "fmi_driver") -> str:
    """Run the C driver `driver` (fmi_driver, or fmi3_driver for FMI 3.0) built for linux or,
    `exe` "wine", for Windows; its standard output."""
    if exe == "wine":
        require("wine not found", shutil.which("wine") is not None)
        win = BUILD / "tests" / f"{driver}.exe"
        require(f"{win} is not built (make driver-win64)", win.exists())
        cmd = ["wine", str(win), *[win_path(a) if isinstance(a, Path) else a for a in args]]
    else:
        linux = BUILD / "tests" / driver
        require(f"{linux} is not built (make driver)", linux.exists())
        cmd = [str(linux), *[str(a) for a in args]]
    # output through files, not pipes: wine's helper processes inherit the descriptors and would
    # keep a pipe open until the wineserver stops
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        rc = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=out, stderr=err, timeout=timeout,
                            env=wine_env()).returncode
        out.seek(0)
        err.seek(0)
        text, errors = out.read(), err.read()
    assert rc == 0, (cmd, text[-2000:], errors[-2000:])
    return text


def test_win64_under_wine_gives_the_linux64_results_bit_for_bit(fmu, tmp_path):
    """The same scenario on both: the outputs after every step from 1 s to 3 s and the state
    serialized at 1 s are the same bytes; and each platform's state, restored on the other,
    continues to the same outputs, bit for bit."""
    plan = scenario_plan(fmu, tmp_path)
    lin_state, lin_out = tmp_path / "linux.state", tmp_path / "linux.out"
    win_state, win_out = tmp_path / "win.state", tmp_path / "win.out"
    drive("linux", "trace", fmu.so, plan, T1, T2, lin_state, lin_out)
    drive("wine", "trace", dll(fmu), plan, str(T1), str(T2), win_state, win_out)
    a, b = np.fromfile(lin_out), np.fromfile(win_out)
    n_steps = int(round((T2 - T1) / fmu.step))
    assert a.size == n_steps * len(fmu.reals()) and np.all(np.isfinite(a))
    assert np.count_nonzero(np.ptp(a.reshape(n_steps, -1), axis=0)) > 10   # the outputs do move
    differ = np.flatnonzero(a.view(np.uint64) != b.view(np.uint64))
    assert differ.size == 0, f"{differ.size} of {a.size} values differ, by up to {np.max(np.abs(a - b)):.3g}"
    assert lin_state.read_bytes() == win_state.read_bytes()
    # across: the Linux state resumed on Windows, the Windows state on Linux
    drive("wine", "resume", dll(fmu), plan, lin_state, str(T1), str(T2), tmp_path / "lin_on_win.out")
    drive("linux", "resume", fmu.so, plan, win_state, T1, T2, tmp_path / "win_on_lin.out")
    for f in ("lin_on_win.out", "win_on_lin.out"):
        assert (tmp_path / f).read_bytes() == lin_out.read_bytes(), f


def test_win64_under_wine_passes_the_c_drivers_checks(fmu, tmp_path):
    """The Linux driver's checks, run by its Windows build on the DLL: NULL and partial callback
    structs, 4 instances in 4 Windows threads with 512 KiB stacks bit-identical to sequential
    runs, state round trips and refused bytes."""
    plan = tmp_path / f"{fmu.identifier}.plan"
    plan.write_text(fmu_plan.plan_text(fmu.path))
    assert "callbacks: ok" in drive("wine", "callbacks", dll(fmu), plan)
    assert "threads: 4 instances bit-identical" in drive("wine", "threads", dll(fmu), plan, "4", "200")
    assert "state: ok" in drive("wine", "state", dll(fmu), plan)


# ------------------------------------------------------------ FMI 3.0 under wine ----

@pytest.fixture(scope="module", params=["RailVehicle", "Bridge", "Track"])
def fmu3(request) -> tuple[Path, str]:
    """(the FMI 3.0 FMU's extracted folder, its model identifier), with its x86_64-windows DLL."""
    path = fmu_path(request.param, fmi_version=3)
    names = zipfile.ZipFile(path).namelist()
    require(f"{path} has no binaries/x86_64-windows",
            f"binaries/x86_64-windows/{request.param}.dll" in names)
    d = Path(unzipped_fmu(path))
    return d, request.param


def test_fmi3_win64_exports_what_the_so_does_and_needs_system_dlls_only(fmu3):
    d, ident = fmu3
    exports, imports = dll_exports_and_imports(d / "binaries" / "x86_64-windows" / f"{ident}.dll")
    assert imports and all(SYSTEM_DLL.fullmatch(i) for i in imports), imports
    linux = so_exports(d / "binaries" / "x86_64-linux" / f"{ident}.so")
    assert {"fmi3InstantiateCoSimulation", "fmi3DoStep", "fmi3SerializeFMUState"} <= linux
    assert exports == linux, (exports ^ linux)


def test_fmi3_win64_under_wine_gives_the_linux_results_bit_for_bit(fmu3, tmp_path):
    """The FMI 3.0 DLL and .so on the scenario the FMI 2.0 check runs: every Float64 value
    (arrays whole) after every step from 1 s to 3 s and the state serialized at 1 s are the same
    bytes on both platforms; each platform's state continues on the other to the same values;
    and the values are those the FMI 2.0 FMU gives, variable by variable (value reference)."""
    d, ident = fmu3
    so, win = d / "binaries" / "x86_64-linux" / f"{ident}.so", d / "binaries" / "x86_64-windows" / f"{ident}.dll"
    start, inputs = SCENARIOS[ident]
    plan = tmp_path / f"{ident}.plan3"
    plan.write_text(fmu_plan.plan3_text(d / "modelDescription.xml", start=start, inputs=inputs))
    lin_state, lin_out = tmp_path / "linux.state", tmp_path / "linux.out"
    win_state, win_out = tmp_path / "win.state", tmp_path / "win.out"
    drive("linux", "trace", so, plan, T1, T2, lin_state, lin_out, driver="fmi3_driver")
    drive("wine", "trace", win, plan, str(T1), str(T2), win_state, win_out, driver="fmi3_driver")
    fmu2 = F.FMU(fmu_path(ident))
    n_steps = int(round((T2 - T1) / fmu2.step))
    a, b = np.fromfile(lin_out), np.fromfile(win_out)
    assert a.size == n_steps * len(fmu2.reals()) and np.all(np.isfinite(a))
    assert np.count_nonzero(np.ptp(a.reshape(n_steps, -1), axis=0)) > 10   # the outputs do move
    differ = np.flatnonzero(a.view(np.uint64) != b.view(np.uint64))
    assert differ.size == 0, f"{differ.size} of {a.size} values differ, by up to {np.max(np.abs(a - b)):.3g}"
    assert lin_state.read_bytes() == win_state.read_bytes() and lin_state.stat().st_size > 0
    drive("wine", "resume", win, plan, lin_state, str(T1), str(T2), tmp_path / "lin_on_win.out", driver="fmi3_driver")
    drive("linux", "resume", so, plan, win_state, T1, T2, tmp_path / "win_on_lin.out", driver="fmi3_driver")
    for f in ("lin_on_win.out", "win_on_lin.out"):
        assert (tmp_path / f).read_bytes() == lin_out.read_bytes(), f
    # the same numbers as the FMI 2.0 FMU's (its driver writes every Real in value-reference order)
    drive("linux", "trace", fmu2.so, scenario_plan(fmu2, tmp_path), T1, T2, tmp_path / "fmi2.state",
          tmp_path / "fmi2.out")
    vrs = [int(x) + k for line in plan.read_text().splitlines() if line.startswith("float64 ")
           for x, n in [line.split()[1:3]] for k in range(int(n))]
    by_vr = a.reshape(n_steps, -1)[:, np.argsort(vrs, kind="stable")]
    assert by_vr.tobytes() == np.fromfile(tmp_path / "fmi2.out").tobytes()


# ------------------------------------------------------------------- portable math ----

def test_portable_sin_cos_exp_are_within_a_few_ulp_of_the_c_library(tmp_path):
    """fmu_src/common/portable_math.h against the C library (math.sin etc., within 1 ulp of
    the exact values on the usual libms): sin and cos within 3 ulp of the larger of |f| and
    2^-60 for |x| up to 1e6, exp within 2 ulp over its range; and the IEEE special values."""
    src = tmp_path / "probe.c"
    src.write_text('#include "portable_math.h"\n'
                   "void probe(const double *x, double *out, int n);\n"
                   "void probe(const double *x, double *out, int n)\n"
                   "{\n    for (int i = 0; i < n; i++) {\n"
                   "        pm_sincos(x[i], &out[3 * i], &out[3 * i + 1]);\n"
                   "        out[3 * i + 2] = pm_exp(x[i]);\n    }\n}\n")
    lib = tmp_path / "probe.so"
    cc = shutil.which("cc") or shutil.which("gcc")
    subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O3", "-fPIC", "-shared",
                    f"-I{ROOT / 'fmu_src' / 'common'}", "-o", str(lib), str(src)], check=True, capture_output=True)
    import ctypes
    probe = ctypes.CDLL(str(lib)).probe
    dp = ctypes.POINTER(ctypes.c_double)

    def run(x: np.ndarray) -> np.ndarray:
        x = np.ascontiguousarray(x, dtype=float)
        out = np.empty(3 * len(x))
        probe(x.ctypes.data_as(dp), out.ctypes.data_as(dp), len(x))
        return out.reshape(-1, 3)

    rng = np.random.default_rng(7)
    x = np.concatenate([rng.uniform(-math.pi, math.pi, 20000), rng.uniform(0, 1e3, 20000),
                        rng.uniform(-1e6, 1e6, 5000), 10.0 ** rng.uniform(-300, 0, 2000)])
    got = run(x)
    for j, f in enumerate((math.sin, math.cos)):
        ref = np.array([f(v) for v in x])
        err = np.abs(got[:, j] - ref) / np.spacing(np.maximum(np.abs(ref), 2.0 ** -60))
        assert err.max() <= 3.0, (f.__name__, x[np.argmax(err)], err.max())
    xe = np.concatenate([rng.uniform(-745, 709.7, 20000), rng.uniform(-1, 1, 5000)])
    ref = np.array([math.exp(v) for v in xe])
    err = np.abs(run(xe)[:, 2] - ref) / np.spacing(ref)
    assert err.max() <= 2.0, (xe[np.argmax(err)], err.max())
    special = run(np.array([0.0, math.inf, -math.inf, math.nan, 709.79, -745.2]))
    assert special[0].tolist() == [0.0, 1.0, 1.0]
    assert np.isnan(special[1:4, :2]).all() and special[1, 2] == math.inf and special[2, 2] == 0.0
    assert np.isnan(special[3, 2]) and special[4, 2] == math.inf and special[5, 2] == 0.0

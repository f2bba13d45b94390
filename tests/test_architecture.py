"""The Python package's layers stay as README.md ("Architecture") draws them: each module imports
only the layers below its own, nothing imports a module inside a function to dodge a cycle, the
names the README shows import, and the project cites its own documents."""
from __future__ import annotations

import ast
import importlib
import re
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "python" / "railfmu"

#: the layers, lowest first, and what each may import of railfmu (README.md, "Architecture")
MAY_IMPORT = {
    "core": {"core"},
    "cosim": {"core", "cosim"},
    "analyses": {"core", "cosim", "analyses"},
    "plots": {"core", "analyses"},
    "report": {"core", "analyses", "plots"},
    "cli": {"core", "cosim", "analyses", "plots", "report", "cli"},
}
#: modules that only re-export (for the names the README shows) and may import any layer; no
#: layer imports them
FACADES = {"railfmu", "railfmu.__main__", "railfmu.sweep", "railfmu.stability", "railfmu.classify",
           "railfmu.ssp", "railfmu.stream"}
#: what may be imported inside a function: heavy or optional dependencies, loaded on first use
LAZY_ROOTS = {"matplotlib", "tqdm", "distributed", "scipy"}


@lru_cache(maxsize=None)
def modules() -> dict[str, Path]:
    out = {}
    for p in sorted(PACKAGE.rglob("*.py")):
        parts = list(p.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


def layer(module: str) -> str | None:
    """'railfmu.core.fmu' -> 'core', 'railfmu.report' -> 'report'; None for a facade."""
    if module in FACADES:
        return None
    return module.split(".")[1]


def imports(module: str, path: Path):
    """(absolute name of every railfmu module imported, line, at module level?) and the
    function-level imports of other packages (root, line)."""
    tree = ast.parse(path.read_text())
    is_package = path.name == "__init__.py"
    base = module.split(".") if is_package else module.split(".")[:-1]
    in_function = {id(n) for f in ast.walk(tree) if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
                   for n in ast.walk(f) if n is not f}
    own, other = [], []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                pkg = base[:len(base) - node.level + 1]
                target = ".".join(pkg + ([node.module] if node.module else []))
            else:
                target = node.module
            names = [target]
            if node.module is None or target in modules():
                # `from . import x` or `from .pkg import submodule`: the submodule itself, if it is one
                names += [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in modules()]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        at_module_level = id(node) not in in_function        # class bodies and if-blocks count as module level
        for name in names:
            if name == "railfmu" or name.startswith("railfmu."):
                own.append((name, node.lineno, at_module_level))
            elif not at_module_level:
                other.append((name.split(".")[0], node.lineno))
    return own, other


def test_each_layer_imports_only_the_layers_below_it():
    mods = modules()
    bad = []
    for m, path in mods.items():
        own, _ = imports(m, path)
        for target, line, _ in own:
            target_mod = max((k for k in mods if target == k or target.startswith(k + ".")), key=len, default=target)
            if target_mod in FACADES and layer(m) is not None:
                bad.append(f"{m}:{line} imports the facade {target_mod}")
            elif layer(m) is not None and layer(target_mod) not in MAY_IMPORT[layer(m)]:
                bad.append(f"{m}:{line} ({layer(m)}) imports {target_mod} ({layer(target_mod)})")
    assert not bad, "\n".join(bad)


def test_no_module_is_imported_inside_a_function_to_dodge_a_cycle():
    """No railfmu module is imported inside a function; what is imported there is a heavy or
    optional dependency (LAZY_ROOTS) with a comment saying so on its line or just above."""
    bad = []
    for m, path in modules().items():
        own, other = imports(m, path)
        lines = path.read_text().splitlines()
        bad += [f"{m}:{line} imports {t} inside a function" for t, line, top in own if not top]
        for root, line in other:
            if root not in LAZY_ROOTS:
                bad.append(f"{m}:{line} imports {root} inside a function")
                continue
            k = line - 1
            while k > 0 and re.match(r"\s*(from|import)\s", lines[k - 1]) and "#" not in lines[k]:
                k -= 1
            if "#" not in lines[k] and "#" not in lines[k - 1] and "imported on first use" not in "".join(lines[k - 4:k]):
                bad.append(f"{m}:{line} imports {root} inside a function without saying why")
    assert not bad, "\n".join(bad)


def test_the_package_has_no_import_cycle():
    mods = modules()
    graph = {m: set() for m in mods}
    for m, path in mods.items():
        for target, _, top in imports(m, path)[0]:
            target_mod = max((k for k in mods if target == k or target.startswith(k + ".")), key=len)
            if top and target_mod != m:
                graph[m].add(target_mod)
    state: dict[str, int] = {}

    def visit(m: str, trail: list[str]) -> None:
        state[m] = 1
        for n in graph[m]:
            if state.get(n) == 1:
                pytest.fail("import cycle: " + " -> ".join(trail + [m, n]))
            elif n not in state:
                visit(n, trail + [m])
        state[m] = 2
    for m in mods:
        if m not in state:
            visit(m, [])


def test_import_railfmu_stays_light_and_imports_nothing_inside_a_function():
    """`import railfmu` loads the core and the metrics only; matplotlib, scipy.signal and the
    co-simulation are loaded when first used."""
    code = ("import sys, railfmu; print(' '.join(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('railfmu', 'matplotlib', 'scipy', 'tqdm', 'distributed'))))")
    env = {"PYTHONPATH": str(ROOT / "python")}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True).stdout.split()
    assert "railfmu.core.instance" in out and "railfmu.analyses.metrics" in out
    for heavy in ("matplotlib", "scipy.signal", "railfmu.cosim", "railfmu.report", "railfmu.cli", "distributed"):
        assert heavy not in out, heavy


def _readme_names() -> set[str]:
    text = (ROOT / "README.md").read_text()
    names = set()
    for mod, what in re.findall(r"from (railfmu[\w.]*) import ([\w, ]+)", text):
        names |= {f"{mod}.{w.strip()}" for w in what.split(",") if w.strip()}
    names |= set(re.findall(r"\brailfmu(?:\.[A-Za-z_]\w*)+", text))
    return {n.rstrip(".") for n in names}


def test_every_name_the_readme_shows_imports():
    names = _readme_names()
    assert {"railfmu.simulate", "railfmu.summarize", "railfmu.sweep.sweep", "railfmu.sweep.read_sweep",
            "railfmu.cosim.cosimulate", "railfmu.cosim.Master", "railfmu.cosim.build_system",
            "railfmu.stability.linear_critical_speed"} <= names
    missing = []
    for name in sorted(names):
        # attributes first, submodules only where there is no attribute: a module that does not
        # exist here is never looked up (an installed copy elsewhere could answer for it)
        obj = importlib.import_module("railfmu")
        parts = name.split(".")
        for k, part in enumerate(parts[1:], 2):
            if hasattr(obj, part):
                obj = getattr(obj, part)
            elif (PACKAGE.parent / Path(*parts[:k])).with_suffix(".py").exists() or \
                    (PACKAGE.parent / Path(*parts[:k]) / "__init__.py").exists():
                obj = importlib.import_module(".".join(parts[:k]))
            else:
                missing.append(name)
                break
    assert not missing, missing


def test_railfmu_sweep_is_a_module_and_sweep_its_function():
    import railfmu
    import railfmu.sweep
    assert not callable(railfmu.sweep) and callable(railfmu.sweep.sweep)
    assert railfmu.stream.simulate_to_csv is railfmu.simulate_to_csv


def test_the_fmus_empty_log_is_worded_once():
    hits = [p for p in modules().values() if "(the FMU logged nothing)" in p.read_text()]
    assert [p.name for p in hits] == ["errors.py"]


def _tracked(*paths: str) -> list[Path]:
    out = subprocess.run(["git", "ls-files", "-z", "--", *paths], cwd=ROOT, capture_output=True, check=True).stdout
    return [ROOT / f for f in out.decode().split("\0") if f]


def test_the_project_cites_its_own_documents():
    """The model document and the reference formulas are docs/model.md and docs/references.md:
    nothing a user gets cites the development notes outside the repository, and code and tests
    name behaviours, not tracker numbers."""
    files = [p for p in _tracked("python", "tests", "tools", "fmu_src", "README.md", "modelDescription.xml", "Makefile")
             if p.suffix in (".py", ".c", ".h", ".md", ".xml", "") and p.resolve() != Path(__file__).resolve()]
    dev_notes = re.compile("shared" + "/|" + "MODEL" + r"\.md|" + "REFERENCES" + r"\.md")
    tracker = re.compile(r"\bissues? #?\d+", re.IGNORECASE)
    bad = []
    for p in files:
        text = p.read_text(errors="replace")
        for k, line in enumerate(text.splitlines(), 1):
            if dev_notes.search(line) or (p.suffix != ".md" and tracker.search(line)):
                bad.append(f"{p.relative_to(ROOT)}:{k}: {line.strip()[:100]}")
    assert not bad, "\n".join(bad)
    for doc in ("docs/model.md", "docs/references.md"):
        assert (ROOT / doc).stat().st_size > 1000


def test_library_code_names_no_command_line_option_and_never_exits():
    """Below the command line, messages name arguments and variables: no string of the core,
    co-simulation, analyses, plots or report layers holds an option such as --out (the report's
    docstring saying how it is run excepted), and nothing raises SystemExit; the command line's
    NAME=VALUE parser raises a ValueError naming its option."""
    from railfmu.cli import parse_set
    bad = []
    for m, path in modules().items():
        if layer(m) in (None, "cli"):
            continue
        tree = ast.parse(path.read_text())
        docstrings = {id(n.body[0].value) for n in ast.walk(tree)
                      if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef)) and n.body
                      and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings:
                if re.search(r"(^|[\s'\"(])--[a-z]", node.value):
                    bad.append(f"{m}:{node.lineno}: {node.value[:60]!r}")
            if isinstance(node, ast.Name) and node.id == "SystemExit":
                bad.append(f"{m}:{node.lineno}: SystemExit")
    assert not bad, "\n".join(bad)
    with pytest.raises(ValueError, match="--set-bridge 'L': expected NAME=VALUE"):
        parse_set(["L"], "--set-bridge")
    with pytest.raises(ValueError, match="--set 'mu=x': 'x' is not a number"):
        parse_set(["mu=x"])


#: the most parameters a library function takes by position (self aside); the rest are keyword-only,
#: so that a call says what each value is
MAX_POSITIONAL = 6


def test_no_library_function_takes_a_long_list_of_positional_arguments():
    """Beyond a few leading arguments (the speed, the duration, the output folder ...) every
    parameter of a function or method is keyword-only: a call such as
    ``sweep(speeds, out, duration=60.0, workers=2)`` cannot mix up two numbers by their order."""
    bad = []
    for m, path in modules().items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                args = node.args.posonlyargs + node.args.args
                n = len(args) - (1 if args and args[0].arg in ("self", "cls") else 0)
                if n > MAX_POSITIONAL:
                    bad.append(f"{m}:{node.lineno} {node.name}: {n} positional parameters")
    assert not bad, "\n".join(bad)

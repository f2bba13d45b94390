"""The README's examples run as written: every code block marked with the HTML comment
``<!-- runnable -->`` on the line before it is run, in the order of the README, in one fresh
working directory (so a block may use the files of an earlier one). A Python block runs as a
script file (as a user would paste it into one: a sweep without the __main__ guard fails there), a
sh block line by line under bash -e, with ``python`` the interpreter running the tests."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MARK = "<!-- runnable -->"
#: the blocks marked today; fewer means a mark was lost (or a block was dropped on purpose: lower it)
MIN_BLOCKS = 4


def runnable_blocks(text: str) -> list[tuple[int, str, str]]:
    """(line number, language, code) of every fenced block that follows a MARK line (blank lines
    between them allowed)."""
    lines = text.splitlines()
    out = []
    for k, line in enumerate(lines):
        if line.strip() != MARK:
            continue
        j = k + 1
        while j < len(lines) and not lines[j].strip():
            j += 1
        m = re.fullmatch(r"```(\w+)\s*", lines[j]) if j < len(lines) else None
        assert m, f"README.md:{k + 1}: {MARK} is not followed by a fenced code block"
        end = next(i for i in range(j + 1, len(lines)) if lines[i].startswith("```"))
        out.append((j + 1, m.group(1), "\n".join(lines[j + 1:end]) + "\n"))
    return out


def test_the_marker_finds_blocks_and_refuses_a_dangling_mark():
    blocks = runnable_blocks("text\n<!-- runnable -->\n\n```python\nprint(1)\n```\n```sh\nls\n```\n")
    assert blocks == [(4, "python", "print(1)\n")]
    with pytest.raises(AssertionError, match="not followed"):
        runnable_blocks("<!-- runnable -->\nprose\n")


def test_every_runnable_readme_block_runs(tmp_path):
    blocks = runnable_blocks((ROOT / "README.md").read_text())
    assert len(blocks) >= MIN_BLOCKS
    bindir = tmp_path / "bin"
    bindir.mkdir()
    (bindir / "python").symlink_to(sys.executable)       # `python` as the README writes it
    env = dict(os.environ)
    env["PATH"] = f"{bindir}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "python")] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    env["MPLBACKEND"] = "Agg"
    work = tmp_path / "work"
    work.mkdir()
    for line, lang, code in blocks:
        if lang == "python":
            script = work / f"readme_{line}.py"
            script.write_text(code)
            cmd = [sys.executable, str(script)]
        elif lang == "sh":
            cmd = ["bash", "-euo", "pipefail", "-c", code]
        else:
            pytest.fail(f"README.md:{line}: a runnable block in {lang!r}, which this test cannot run")
        r = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, f"README.md:{line} ({lang}) failed:\n{r.stdout[-2000:]}\n{r.stderr[-4000:]}"

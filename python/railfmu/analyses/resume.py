"""What a long run keeps in its output folder so that a rerun with the same settings resumes it:
files written whole or not at all (a temporary file, then a rename), and the record of the
settings that change its results, against which a rerun is checked (refused, naming what differs,
rather than mixing results of two settings). Used by the resonance curve (railfmu.analyses.bridge)
and the nonlinear continuations (railfmu.analyses.continuation); the sweep keeps its own table
(railfmu.analyses.sweep_table)."""
from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any, Mapping

from ..core.errors import ParameterError

#: the end of the names of atomic_write's temporary files (a kill mid-write leaves one behind)
TMP_SUFFIX = ".railfmu.tmp"


def atomic_write(path: Path | str, data: bytes) -> Path:
    """Write `data` to `path` whole or not at all: into a temporary file in the same folder,
    synced, then renamed over `path` (a kill at any moment leaves the old file or the new one,
    and at worst a stray temporary file, which remove_tmp_files removes)."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}{TMP_SUFFIX}")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    return path


def remove_tmp_files(folder: Path | str) -> None:
    """Remove the temporary files that atomic_write calls killed mid-write left in `folder` (only
    those: their names end in TMP_SUFFIX)."""
    for p in Path(folder).glob(f".*{TMP_SUFFIX}"):
        try:
            p.unlink()
        except OSError:
            pass


def file_digest(path: Path | str) -> str:
    """sha256 of a file (an FMU, a track profile): which build or data a kept result comes from."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def plain_settings(settings: Mapping[str, Any]) -> dict:
    """`settings` as JSON gives them back (tuples as lists, keys as strings), so that a recorded
    and a new set compare equal exactly when their JSON texts do."""
    return json.loads(json.dumps(dict(settings), sort_keys=True))


class SettingsMismatch(ParameterError):
    """An output folder holds results of a run with other settings; ``differences`` maps each
    setting that differs to (the value recorded there, the value now)."""

    def __init__(self, message: str, differences: Mapping[str, tuple] | None = None, name: str | None = "out"):
        super().__init__(message, name)
        self.differences = dict(differences or {})


def check_settings(record: Path | str, settings: Mapping[str, Any], what: str) -> bool:
    """Compare `settings` with the record file `record` (JSON) of an earlier run in the same
    folder; write the record when there is none. Returns True when a record was there and matches
    (a rerun, to resume); raises SettingsMismatch naming every setting that differs (`what`: the
    kind of results, for the message). The record is written atomically."""
    record = Path(record)
    new = plain_settings(settings)
    if record.exists():
        try:
            old = json.loads(record.read_text())
        except (OSError, ValueError) as exc:
            raise SettingsMismatch(f"{record}: cannot read the settings of the {what} kept there ({exc}); use "
                                   "another output folder") from None
        keys = sorted(set(old) | set(new))
        diff = {k: (old.get(k), new.get(k)) for k in keys if old.get(k) != new.get(k)}
        if diff:
            raise SettingsMismatch(f"{record.parent} holds {what} run with other settings ("
                                   + "; ".join(f"{k}: {a!r} there, {b!r} now" for k, (a, b) in diff.items())
                                   + "): use another output folder, or remove that one", diff)
        return True
    atomic_write(record, (json.dumps(new, indent=2, sort_keys=True) + "\n").encode())
    return False

"""The exceptions railfmu raises, and the one formatter of an FMU's log.

Library code raises these (or ValueError, TypeError) with messages that name the argument or the
variable and its value; the command line maps them to one ``error:`` line and an exit code."""
from __future__ import annotations

from typing import Sequence

#: log lines a SimulationError's message carries (the tail of the FMU's log)
LOG_TAIL = 10


def log_tail(log: Sequence[str], n: int = LOG_TAIL) -> str:
    """The last `n` lines of an FMU's log, one per line and indented, for an error message."""
    return "\n  ".join(log[-n:]) or "(the FMU logged nothing)"


class SimulationError(RuntimeError):
    """An FMU refused or failed a call. Like fmpy's FMICallException it says what failed, and
    beyond it: ``status`` ('discarded': the FMU kept its last good state, from which a master
    may retry, e.g. with a shorter step; 'failed': it cannot go on), ``time`` (s: for a discard
    the FMU's last successful time, else the communication point of the failing call) and
    ``log`` (the instance's log lines, the last of which end the message). ``partial``: what a
    run had computed before the failure, in the form the raising run returns (the master's
    per-instance arrays, cosimulate's CosimResult), so that a caller can keep it; None when
    nothing was."""

    def __init__(self, message: str, status: str = "failed", time: float | None = None,
                 log: Sequence[str] = ()):
        super().__init__(message)
        self.status = status
        self.time = time
        self.log = list(log)
        self.partial: object | None = None

    @classmethod
    def with_log(cls, what: str, status: str, time: float | None, log: Sequence[str]) -> "SimulationError":
        """`what` followed by the tail of the FMU's log."""
        return cls(f"{what}\n  {log_tail(log)}", status, time, log)


class ParameterError(ValueError):
    """An argument that cannot give a right result; ``name`` is the argument (or the model
    variable) it is about, as the message names it."""

    def __init__(self, message: str, name: str | None = None):
        super().__init__(message)
        self.name = name


class FMUNotBuiltError(FileNotFoundError):
    """The FMU has not been built: run `make fmus` in the repository."""

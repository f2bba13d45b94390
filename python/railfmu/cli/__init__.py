"""Command line: `railfmu <command> ...` (or `python -m railfmu`) mirrors the Python API. One module
per command group, each a thin layer of argument parsing over one API call: run (railfmu.cli.run);
sweep, stability, report (railfmu.cli.stability); bridge, track, ssp (railfmu.cli.coupled).

Library errors become one ``error:`` line on stderr and exit status 2 (3: a sweep lost a worker;
130 or 143: interrupted by SIGINT or SIGTERM); warnings print as one ``warning:`` line, without a
source line."""
from __future__ import annotations

import signal
import sys
import threading
import warnings
from pathlib import Path

from ..analyses.sweep import SweepIncomplete
from ..core import __version__
from ..core.errors import SimulationError
from .common import Parser, Terminated, UsageError, parse_set, raise_terminated
from .coupled import add_cosim_commands
from .run import add_run_command
from .stability import add_stability_commands

__all__ = ["main", "build_parser", "parse_set", "UsageError", "prog_name"]


def prog_name(argv0: str | None = None) -> str:
    """The name the user typed: the installed script's own name, or 'python -m railfmu'."""
    name = Path(argv0 if argv0 is not None else (sys.argv[0] if sys.argv else "")).name
    if not name or name.endswith(".py") or name in ("-c", "-m", "python", "python3"):
        return "python -m railfmu"
    return name


def build_parser(prog: str | None = None) -> Parser:
    """The parser of every command, with `prog` (default prog_name()) in its usage lines."""
    p = Parser(prog=prog or prog_name(), description=__doc__.split("\n\n")[0])
    p.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)
    add_run_command(sub)
    add_cosim_commands(sub)
    add_stability_commands(sub)
    return p


def _warning_line(message, category, filename, lineno, line=None) -> str:
    """A warning as the command line shows it: one line, no Python source location."""
    return f"warning: {message}\n"


def main(argv: list[str] | None = None) -> int:
    """Run one command; returns its exit status (EXIT_CODES)."""
    warnings.formatwarning = _warning_line
    args = build_parser().parse_args(argv)
    in_main = threading.current_thread() is threading.main_thread()     # signal handlers live there only
    previous = signal.signal(signal.SIGTERM, raise_terminated) if in_main else None
    try:
        return args.func(args)
    except KeyboardInterrupt as exc:      # Ctrl-C, SIGTERM (Terminated), or a sweep's SweepInterrupted
        signum = getattr(exc, "signum", signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT)
        what = str(exc) or ("terminated (SIGTERM)" if signum == signal.SIGTERM else "interrupted")
        print(f"\nerror: {what}; what was finished is kept", file=sys.stderr)
        return 128 + signum
    except SweepIncomplete as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 3
    except (ValueError, SimulationError, OSError) as exc:
        print(f"error: {_one_line(exc)}", file=sys.stderr)
        return 2
    finally:
        if in_main:
            signal.signal(signal.SIGTERM, previous)


def _one_line(exc: BaseException) -> str:
    """The message of `exc` for an ``error:`` line; an OSError with its file name."""
    if isinstance(exc, OSError) and exc.filename and exc.strerror:
        return f"{exc.filename}: {exc.strerror}"
    return str(exc)

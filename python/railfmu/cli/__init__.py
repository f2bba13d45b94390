"""Command line: `python -m railfmu <command> ...` mirrors the Python API. One module per command
group, each a thin layer of argument parsing over one API call: run (railfmu.cli.run); sweep,
stability, report (railfmu.cli.stability); bridge, track, ssp (railfmu.cli.coupled).

Library errors become one ``error:`` line on stderr and exit status 2 (3: a sweep lost a worker;
130 or 143: interrupted by SIGINT or SIGTERM)."""
from __future__ import annotations

import argparse
import signal
import sys

from ..analyses.sweep import SweepIncomplete
from ..core.errors import SimulationError
from .common import UsageError, parse_set
from .coupled import add_cosim_commands
from .run import add_run_command
from .stability import add_stability_commands

__all__ = ["main", "build_parser", "parse_set", "UsageError"]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m railfmu", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    add_run_command(sub)
    add_cosim_commands(sub)
    add_stability_commands(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except KeyboardInterrupt as exc:      # a sweep's SweepInterrupted names its signal and its rows
        print(f"\n{exc}" if str(exc) else "\ninterrupted", file=sys.stderr)
        return 128 + getattr(exc, "signum", signal.SIGINT)
    except SweepIncomplete as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 3
    except (ValueError, SimulationError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2

"""What every command shares: NAME=VALUE pairs, argument types, the one speed-range, seed and
progress convention, the output folder checked before computing, the help layout and the usage
error."""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator, Mapping, Sequence

from ..analyses.assessment import safety_line
from ..core.validation import MAX_SPEED_KMH, speed_grid

#: the exit codes of every command, as --help states them
EXIT_CODES = ("exit status: 0 done; 1 done, but some cases failed (sweep); 2 a usage error or refused input "
              "(one 'error:' line on stderr); 3 a sweep lost a worker (rerun to resume); 130 interrupted "
              "(Ctrl-C; what was finished is kept), 143 terminated (SIGTERM; the same)")


class Terminated(KeyboardInterrupt):
    """SIGTERM (a batch system ending the job), raised in the main thread as Ctrl-C's
    KeyboardInterrupt is, so that the same clean-up runs; exit status 143."""


def raise_terminated(signum, frame) -> None:
    """The SIGTERM handler of the command line."""
    raise Terminated()


class UsageError(ValueError):
    """A command-line argument that cannot be used; the message names the option."""


class Parser(argparse.ArgumentParser):
    """An argparse parser whose usage errors are one ``error:`` line (exit 2), as every other
    refusal of the command line; defaults are shown in --help and the exit codes are its epilog."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", HelpFormatter)
        kwargs.setdefault("epilog", EXIT_CODES)
        super().__init__(*args, **kwargs)

    def error(self, message: str):
        self.exit(2, f"error: {self.prog}: {message} (see {self.prog} --help)\n")


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """--help with every option's default, except where there is none to show (None, a flag
    that is off, or a help text that already explains it)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if action.default is None or action.default is False or "default" in text:
            return text
        return super()._get_help_string(action)


def parse_set(items: list[str] | None, flag: str = "--set", reserved: dict[str, str] | None = None) -> dict[str, float]:
    """NAME=VALUE pairs of the option `flag` to a dict (values in SI units); UsageError naming
    the option and the item for one that is not NAME=VALUE with a number, or whose NAME is one
    of `reserved` (name -> the option that sets it instead)."""
    out = {}
    for item in items or []:
        if "=" not in item:
            raise UsageError(f"{flag} {item!r}: expected NAME=VALUE")
        k, v = item.split("=", 1)
        k = k.strip()
        if not k:
            raise UsageError(f"{flag} {item!r}: empty name")
        if reserved and k in reserved:
            raise UsageError(f"{flag} {item!r}: {reserved[k]}")
        try:
            x = float(v)
        except ValueError:
            raise UsageError(f"{flag} {item!r}: {v!r} is not a number") from None
        if not math.isfinite(x):
            raise UsageError(f"{flag} {item!r}: {v!r} is not a finite number")
        out[k] = x
    return out


def _plain(x):
    """`x` with every non-finite float as None and numpy scalars as Python numbers (for JSON)."""
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if hasattr(x, "item") and not isinstance(x, (str, bytes)):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def json_text(data) -> str:
    """Strict JSON of `data` (a summary): a figure that could not be computed (nan, inf) is null,
    never NaN or Infinity, which strict JSON readers refuse."""
    return json.dumps(_plain(data), indent=2, allow_nan=False)


def set_text(values: dict) -> str:
    """The --set values as titles and summaries show them: 'mu=0.05, k0=2e+07' (SI), '' for none."""
    return ", ".join(f"{k}={v:g}" for k, v in values.items())


#: the --set names that a command sets with its own option
SPEED_IS_AN_OPTION = {"v": "the speed is given with --speed, in km/h",
                      "speed_kmh": "the speed is given with --speed, in km/h"}
def print_safety(s: Mapping) -> None:
    """Y/Q, Nadal's limit and the wheel unloading on one line (a wheel_safety result), then each
    of its warnings as a `warning:` line on stderr."""
    print(f"safety   {safety_line(s)}")
    for w in s["warnings"]:
        print(f"warning: {w}", file=sys.stderr)


def _number(s: str, kind, ok, refusal: str, unit: str = ""):
    """`s` as `kind` if ok(x) holds, else argparse's error: '<s> is not a number' or `refusal`."""
    try:
        x = kind(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{s!r} is not a number{f' ({unit})' if unit else ''}") from None
    if not (math.isfinite(x) and ok(x)):
        raise argparse.ArgumentTypeError(refusal)
    return x


def positive(kind):
    """An argparse type: `kind` (int or float) > 0."""
    def conv(s: str):
        return _number(s, kind, lambda x: x > 0, f"{s!r} must be a finite number > 0")
    return conv


def non_negative(s: str) -> float:
    """An argparse type: a finite float >= 0."""
    return _number(s, float, lambda x: x >= 0, f"{s!r} must be a finite number >= 0")


def speed_kmh(s: str) -> float:
    """An argparse type: a service speed in km/h, in (0, MAX_SPEED_KMH]; the message says km/h."""
    return _number(s, float, lambda x: 0 < x <= MAX_SPEED_KMH, f"{s} km/h must lie in (0, {MAX_SPEED_KMH:g}] km/h",
                   "km/h")


# ------------------------------------------------------------------------- speed ranges ----

def add_speed_range(p: argparse.ArgumentParser, what: str, default: str | None) -> None:
    """The one way to give a range of speeds: --speeds FROM:TO:STEP (km/h), with --from, --to and
    --step as its long form. `default` is the range used when none is given (None: no range)."""
    p.add_argument("--speeds", metavar="FROM:TO:STEP", default=None,
                   help=f"{what} [km/h], both ends included when the steps land on TO"
                        + (f" (default {default})" if default else "; e.g. 150:350:10"))
    p.add_argument("--from", dest="from_kmh", type=float, default=None, metavar="FROM",
                   help="lowest speed [km/h]: the same as --speeds FROM:..." )
    p.add_argument("--to", dest="to_kmh", type=float, default=None, metavar="TO",
                   help="highest speed [km/h]: the same as --speeds ...:TO:...")
    p.add_argument("--step", dest="step_kmh", type=positive(float), default=None, metavar="STEP",
                   help="speed step [km/h]: the same as --speeds ...:STEP")
    p.set_defaults(speeds_default=default)


def speed_range(args: argparse.Namespace) -> list[float] | None:
    """The speeds (km/h, ascending) of --speeds or --from/--to/--step (what was not given taken
    from the command's default range); None when the command has no default and none was given."""
    long_form = {"--from": args.from_kmh, "--to": args.to_kmh, "--step": args.step_kmh}
    given = [flag for flag, x in long_form.items() if x is not None]
    if args.speeds is not None and given:
        raise UsageError(f"--speeds and {', '.join(given)} give the same range: use one form")
    text = args.speeds
    if text is None:
        if not given and args.speeds_default is None:
            return None
        if args.speeds_default is not None:
            lo, hi, step = _range_parts(args.speeds_default, "--speeds")
        else:
            missing = [f for f in ("--from", "--to") if long_form[f] is None]
            if missing:
                raise UsageError(f"{', '.join(given)} without {', '.join(missing)}: give FROM and TO "
                                 "(or --speeds FROM:TO:STEP)")
            lo, hi, step = 0.0, 0.0, 10.0
        lo = args.from_kmh if args.from_kmh is not None else lo
        hi = args.to_kmh if args.to_kmh is not None else hi
        step = args.step_kmh if args.step_kmh is not None else step
        shown = f"--from {lo:g} --to {hi:g} --step {step:g}"
    else:
        lo, hi, step = _range_parts(text, "--speeds")
        shown = f"--speeds {text}"
    for x in (lo, hi):
        if not (math.isfinite(x) and 0 < x <= MAX_SPEED_KMH):
            raise UsageError(f"{shown}: speed {x:g} km/h must lie in (0, {MAX_SPEED_KMH:g}] km/h")
    if not lo <= hi:
        raise UsageError(f"{shown}: need from <= to (got {lo:g} > {hi:g} km/h)")
    if not (math.isfinite(step) and step > 0):
        raise UsageError(f"{shown}: the step {step:g} km/h must be > 0")
    return speed_grid(lo, hi, step, include_end=False)


def _range_parts(text: str, flag: str) -> tuple[float, float, float]:
    try:
        lo, hi, step = (float(p) for p in text.split(":"))
    except ValueError:
        raise UsageError(f"{flag} {text!r}: expected FROM:TO:STEP in km/h, e.g. 150:350:10") from None
    return lo, hi, step


# -------------------------------------------------------------------------------- seeds ----

def parse_seeds(text: str, flag: str = "--seeds") -> list[int]:
    """Seeds text to seeds: '1-20', '1,4,9' or a mix ('1-3,10'); each an integer >= 0."""
    out: list[int] = []
    for part in (text or "").split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m or (m.group(2) is not None and int(m.group(2)) < int(m.group(1))):
            raise UsageError(f"{flag} {text!r}: {part.strip()!r} is not a seed or a range of seeds (e.g. 1-20)")
        lo = int(m.group(1))
        hi = int(m.group(2)) if m.group(2) is not None else lo
        if hi - lo > 100000:
            raise UsageError(f"{flag} {text!r}: {hi - lo + 1} seeds is too many")
        out.extend(range(lo, hi + 1))
    for s in out:
        if not 0 <= s <= 2147483647:
            raise UsageError(f"{flag} {text!r}: seed {s} is outside [0, 2147483647]")
    if len(out) > 100000:
        raise UsageError(f"{flag} {text!r}: {len(out)} seeds is too many")
    return list(dict.fromkeys(out))


def add_seeds(p: argparse.ArgumentParser, many: bool, default_help: str) -> None:
    """--seed and --seeds, the same option in every command (SEEDS: '3', '1-20', '1,4,9'); a
    command that runs one track takes one seed."""
    flags = ("--seeds", "--seed") if many else ("--seed", "--seeds")
    p.add_argument(*flags, dest="seeds", default=None, metavar="SEEDS" if many else "SEED",
                   help=("seeds of the track irregularities, each a separate case: '1-20', '1,4,9'"
                         if many else "seed of the track irregularities (--seed and --seeds are the same)")
                        + f" ({default_help})")


def one_seed(args: argparse.Namespace) -> int | None:
    """The one seed of --seed/--seeds (None when not given); UsageError for several."""
    if args.seeds is None:
        return None
    seeds = parse_seeds(args.seeds, "--seed")
    if len(seeds) != 1:
        raise UsageError(f"--seed {args.seeds!r}: this command runs one track, give one seed (sweep runs several)")
    return seeds[0]


# ----------------------------------------------------------------------------- progress ----

def add_progress(p: argparse.ArgumentParser) -> None:
    """--progress / --no-progress, the same in every command; default: on when stderr is a
    terminal, off in a pipe or a file."""
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                   help="show progress (default: on when stderr is a terminal, off in a pipe)")


def progress_on(args: argparse.Namespace) -> bool:
    """Whether to show progress: --progress / --no-progress, else whether stderr is a terminal."""
    if args.progress is not None:
        return bool(args.progress)
    return bool(getattr(sys.stderr, "isatty", lambda: False)())


# ------------------------------------------------------------------------ output folder ----

def _first_existing(p: Path) -> Path:
    q = p
    while not q.exists() and q != q.parent:
        q = q.parent
    return q


def _check_writable(d: Path, flag: str, shown: Path) -> None:
    try:
        fd, probe = tempfile.mkstemp(prefix=".railfmu-write-test-", dir=d)
    except OSError as exc:
        raise UsageError(f"{flag} {shown}: cannot write in {d} ({exc.strerror or exc})") from None
    os.close(fd)
    os.unlink(probe)


def _refuse_file_in_the_way(p: Path, flag: str, shown: Path) -> Path:
    """The nearest existing folder of `p` (itself or a parent); UsageError when a file is in the way."""
    if p.exists() and not p.is_dir():
        raise UsageError(f"{flag} {shown}: {'is a file' if p == shown else f'{p} is a file'}, not a folder")
    base = _first_existing(p)
    if not base.is_dir():
        raise UsageError(f"{flag} {shown}: {base} is a file, not a folder")
    return base


@contextmanager
def output_dir(path: str | Path, flag: str = "--out", shown: Path | None = None) -> Iterator[Path]:
    """The output folder `path`, created if need be and checked writable before anything is
    computed (UsageError naming `flag` when it is a file, lies under a file or cannot be written).
    When the body raises, the folders this call created are removed again if they are still empty,
    so that a refused run leaves nothing behind; what was written is kept."""
    p = Path(path)
    shown = p if shown is None else shown
    base = _refuse_file_in_the_way(p, flag, shown)
    created: list[Path] = []
    q = p
    while q != base:
        created.append(q)
        q = q.parent
    try:
        if created:
            _check_writable(base, flag, shown)
            p.mkdir(parents=True)
        else:
            _check_writable(p, flag, shown)
        yield p
    except BaseException:
        remove_if_empty(created)
        raise


@contextmanager
def output_file(path: str | Path, flag: str = "--out") -> Iterator[Path]:
    """An output file `path`, its folder created if need be and checked writable first (as
    output_dir); on a failure the file, if written, is kept and folders left empty are removed."""
    p = Path(path)
    if p.is_dir():
        raise UsageError(f"{flag} {p}: is a folder, give a file name")
    with output_dir(p.parent, flag, shown=p):
        yield p


def remove_if_empty(folders: Sequence[Path]) -> None:
    """Remove each folder of `folders` (deepest first) that exists and holds nothing."""
    for d in folders:
        try:
            if d.is_dir() and not any(d.iterdir()):
                d.rmdir()
        except OSError:
            pass


__all__ = ["EXIT_CODES", "Terminated", "raise_terminated", "UsageError", "Parser", "HelpFormatter", "parse_set",
           "json_text", "set_text", "SPEED_IS_AN_OPTION", "positive", "non_negative", "speed_kmh", "add_speed_range",
           "speed_range", "parse_seeds", "add_seeds", "one_seed", "add_progress", "progress_on", "output_dir",
           "output_file", "remove_if_empty"]

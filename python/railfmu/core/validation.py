"""Argument checks shared by every driver (as scipy's integrate/_ivp/common.py is for its solvers).

Each check returns the value it accepted (as a float or int) or raises ParameterError whose message
names the argument, its value, its unit and the rule, e.g. ``H = -0.001 s must be a finite number
> 0``. Speeds are km/h here (the arguments named ``*_kmh``), everything else SI."""
from __future__ import annotations

import difflib
import math
import numbers
from pathlib import Path
from typing import Iterable, Mapping, Sequence

from .errors import ParameterError
from .fmu import variable_map

#: highest speed any driver accepts, km/h
MAX_SPEED_KMH = 720.0
#: most entries a speed grid or a list of seeds may have
MAX_GRID = 100000


def _number(x) -> bool:
    return isinstance(x, numbers.Real)


def _with_unit(name: str, x, unit: str) -> str:
    return f"{name} = {x!r}" + (f" {unit}" if unit else "")


def finite(name: str, x, unit: str = "") -> float:
    """`x` as a float; ParameterError unless it is a finite number."""
    if not (_number(x) and math.isfinite(x)):
        raise ParameterError(f"{_with_unit(name, x, unit)} must be a finite number", name)
    return float(x)


def positive(name: str, x, unit: str = "") -> float:
    """`x` as a float; ParameterError unless it is a finite number > 0."""
    if not (_number(x) and math.isfinite(x) and x > 0):
        raise ParameterError(f"{_with_unit(name, x, unit)} must be a finite number > 0", name)
    return float(x)


def non_negative(name: str, x, unit: str = "") -> float:
    """`x` as a float; ParameterError unless it is a finite number >= 0."""
    if not (_number(x) and math.isfinite(x) and x >= 0):
        raise ParameterError(f"{_with_unit(name, x, unit)} must be a finite number >= 0", name)
    return float(x)


def speed_kmh_value(name: str, x, allow_zero: bool = True) -> float:
    """A service speed in km/h as a float; ParameterError in km/h (the unit it was given in, not
    the FMU's m/s) unless it is finite and in [0, MAX_SPEED_KMH] (0 excluded without allow_zero)."""
    lo_ok = (lambda v: v >= 0) if allow_zero else (lambda v: v > 0)
    if not (_number(x) and math.isfinite(x) and lo_ok(x) and x <= MAX_SPEED_KMH):
        raise ParameterError(f"{_with_unit(name, x, 'km/h')} must lie in {'[' if allow_zero else '('}0, "
                             f"{MAX_SPEED_KMH:g}] km/h", name)
    return float(x)


def positive_int(name: str, x) -> int:
    """`x` as an int; ParameterError unless it is an integer >= 1 (not a bool)."""
    if isinstance(x, bool) or not isinstance(x, numbers.Integral) or x < 1:
        raise ParameterError(f"{name} = {x!r} must be an integer >= 1", name)
    return int(x)


def whole_steps(duration: float, interval: float, duration_name: str = "duration",
                interval_name: str = "output_interval") -> int:
    """The number of intervals in `duration` (both s, both checked > 0); ParameterError when
    the duration is not a whole number of them (to 1e-9)."""
    duration = positive(duration_name, duration, "s")
    interval = positive(interval_name, interval, "s")
    n = duration / interval
    steps = int(round(n))
    if not math.isclose(n, steps, rel_tol=1e-9, abs_tol=1e-9):
        raise ParameterError(f"{duration_name} = {duration} s is not a whole number of {interval_name}s "
                             f"({interval} s)", duration_name)
    return steps


def speeds_kmh(speeds: Iterable[float], name: str = "speeds_kmh") -> list[float]:
    """A non-empty list of service speeds, each in (0, MAX_SPEED_KMH] km/h, as floats."""
    out = [float(s) for s in speeds]
    if not out:
        raise ParameterError(f"{name}: no speeds given", name)
    for s in out:
        if not (math.isfinite(s) and 0 < s <= MAX_SPEED_KMH):
            raise ParameterError(f"{name}: speed {s!r} km/h must lie in (0, {MAX_SPEED_KMH:g}]", name)
    return out


def speed_grid(from_kmh: float, to_kmh: float, step_kmh: float, include_end: bool = True) -> list[float]:
    """Speeds (km/h) from `from_kmh` towards `to_kmh`, up or down, in steps of `step_kmh`:
    from_kmh +- k step_kmh (rounded to 1e-9 km/h) as far as to_kmh; with `include_end`, to_kmh
    itself is appended when the steps do not land on it. The one way every speed grid is built."""
    a, b = finite("from_kmh", from_kmh, "km/h"), finite("to_kmh", to_kmh, "km/h")
    step = positive("step_kmh", step_kmh, "km/h")
    if not (a > 0 and b > 0):
        raise ParameterError(f"from_kmh = {a:g} and to_kmh = {b:g} km/h must be > 0", "from_kmh" if a <= 0 else "to_kmh")
    n = int(math.floor(abs(b - a) / step + 1e-9))
    if n + 1 > MAX_GRID:
        raise ParameterError(f"{n + 1} speeds from {a:g} to {b:g} km/h in steps of {step:g} km/h is too many", "step_kmh")
    sign = 1.0 if b >= a else -1.0
    out = [round(a + sign * k * step, 9) for k in range(n + 1)]
    if include_end and abs(out[-1] - b) > 1e-9:
        out.append(b)
    return out


def close_matches(name: str, candidates: Iterable[str]) -> str:
    """' (did you mean a, b?)' for the names in `candidates` close to `name`, else ''."""
    close = difflib.get_close_matches(name, list(candidates), n=3)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def check_start_values(start_values: Mapping[str, float], fmu: Path | str | None = None) -> dict:
    """Names and values checked against the FMU's model description before the FMU sees them:
    every name a parameter or input, every value a finite number (an integer for Integer
    variables). Returns them as floats and ints (SI units)."""
    byname = variable_map(fmu)
    out = {}
    for name, value in start_values.items():
        v = byname.get(name)
        if v is None:
            raise ParameterError(f"unknown variable {name!r}{close_matches(name, byname)}", name)
        if v.causality not in ("parameter", "input"):
            raise ParameterError(f"{name} is an {v.causality}, not a parameter or input", name)
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise ParameterError(f"{name} = {value!r} is not a number", name) from None
        if not math.isfinite(x):
            raise ParameterError(f"{name} = {value!r} is not a finite number", name)
        if v.type == "Integer":
            if x != int(x):
                raise ParameterError(f"{name} = {value!r} must be an integer", name)
            out[name] = int(x)
        else:
            out[name] = x
    return out


def one_of(name: str, x, choices: Sequence[str]) -> str:
    """`x` if it is one of `choices`; ParameterError naming them otherwise."""
    if x not in choices:
        raise ParameterError(f"{name} = {x!r}: use one of {', '.join(choices)}", name)
    return x

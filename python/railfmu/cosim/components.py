"""Components of a co-simulation (railfmu.cosim.master): an FMU instance (FMUComponent, a thin
adapter over the instance layer, railfmu.core.instance) and a measured track profile evaluated in
Python with the Track FMU's interface (ProfileComponent). SI units."""
from __future__ import annotations

import re
import warnings
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..core.errors import ParameterError
from ..core.fmu import N_WHEELSETS, WHEELSETS, read_interface
from ..core.instance import FMI2Instance, Instance, open_instance
from ..core.units import KMH
from ..core.validation import check_start_values
from .master import CouplingError, CouplingWarning, Variable

#: rail motion components, as the vehicle names its inputs (az: the vertical acceleration along the
#: moving wheelset, which accelerates the wheelset's mass with the rail)
RAIL = ("y", "z", "vy", "vz", "az")
#: their units
RAIL_UNITS = {"y": "m", "z": "m", "vy": "m/s", "vz": "m/s", "az": "m/s2"}
#: inputs that take no derivative: the positions of the Bridge's loads and the Track's wheelsets,
#: which the FMUs move at their speed v over a step, exactly
FIXED_RATE_INPUTS = ("x",)
#: a profile's alignment or level (m) at which it is refused: 1 m is no track irregularity, but
#: the likely sign of millimetres given where metres are meant
MAX_IRREGULARITY = 1.0


class FMUComponent:
    """An FMU as a component of the master: a thin adapter over one instance of the instance
    layer (FMI 2.0 by default; `fmi_version` chooses), created at each instantiate.

    start_values: parameters and start values by model-description name, SI units (checked
    against the FMU's interface here: unknown names and non-finite values raise ValueError).
    After instantiate, set_inputs(values) and get_outputs(out) set the connected inputs and read
    the outputs (contiguous float64 arrays in the order instantiate was given), one raw call each,
    and do_step(t, H) is the instance's step."""

    def __init__(self, name: str, fmu: Path | str, start_values: Mapping[str, float] | None = None,
                 fmi_version: str = FMI2Instance.fmi_version):
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name):
            raise CouplingError(f"instance name {name!r}: use letters, digits and '_' only")
        self.name = name
        self.path = Path(fmu)
        md = read_interface(self.path)
        if md.coSimulation is None:
            raise CouplingError(f"{self.path} does not support co-simulation")
        self.model_name = md.modelName
        self.fmi_version = fmi_version
        self.variables: dict[str, Variable] = {}
        for v in md.modelVariables:
            unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
            self.variables[v.name] = Variable(v.name, v.causality, v.type, unit, v.valueReference)
        self.start_values = check_start_values(dict(start_values or {}), self.path)
        self.messages: list[str] = []
        self.instance: Instance | None = None

    # the master calls these in order: instantiate, exit_init, (set_inputs, do_step, get_outputs)*, close
    def instantiate(self, t0: float, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        """A new instance at start time t0 (s), in initialization mode."""
        self.instance = inst = open_instance(self.path, self.start_values, fmi_version=self.fmi_version,
                                             name=self.name, start_time=t0, messages=self.messages)
        inst.enter_initialization()
        self.set_inputs = inst.real_writer(inputs)
        self.get_outputs = inst.real_reader(outputs)
        self.do_step = inst.step                  # do_step(t, H): the instance's own, no layer between
        interp = [n for n in inputs if n.rsplit(".", 1)[-1] not in FIXED_RATE_INPUTS]
        #: the inputs that take a derivative (set_input_derivatives' order), see FIXED_RATE_INPUTS
        self.interpolated = interp
        self.set_input_derivatives = inst.real_derivative_writer(interp)

    def get_state(self):
        """The instance's whole state (for a master that repeats a step), see Instance.get_state."""
        return self.instance.get_state()

    def set_state(self, state) -> None:
        self.instance.set_state(state)

    def free_state(self, state) -> None:
        self.instance.free_state(state)

    def exit_init(self) -> None:
        self.instance.exit_initialization()

    def close(self) -> None:
        if self.instance is not None:
            self.instance.close()


class ProfileComponent:
    """A measured track profile from a CSV file, with the Track FMU's interface (so it can take
    the Track FMU's place in a system): inputs ``wheelset[j].x`` and ``wheelset[j].base.*``,
    outputs ``wheelset[j].rail.*`` = base + profile at x + v H, rates v dr/ds, the vertical
    acceleration v^2 d2r/ds2 of the level, and ``wheelset[j].crossLevel``.

    The CSV has a header row naming the columns ``s`` (m, position along the track),
    ``alignment`` (m, lateral, +y), ``level`` (m, vertical, down positive) and optionally
    ``crossLevel`` (rad); rows with increasing s. The profile is a cubic spline through the
    points (so rates are continuous); outside [s_first, s_last] it is zero (a warning is issued
    once when a wheelset leaves the profile).

    speed: speed of the wheelsets along the track, m/s (the Track FMU's ``v``)."""

    def __init__(self, name: str, s: np.ndarray, alignment: np.ndarray, level: np.ndarray,
                 cross_level: np.ndarray | None = None, *, speed: float = 250.0 / KMH, source: str = "profile"):
        # scipy's submodules load on first use (scipy.signal alone takes most of a second to import)
        from scipy.interpolate import CubicSpline
        s = np.asarray(s, float)
        cols = {"alignment": alignment, "level": level,
                "crossLevel": np.zeros_like(s) if cross_level is None else cross_level}
        if s.ndim != 1 or len(s) < 4:
            raise ValueError(f"{source}: a profile needs at least 4 points, got {len(s)}")
        if not np.all(np.isfinite(s)) or np.any(np.diff(s) <= 0):
            raise ValueError(f"{source}: column s must be finite and strictly increasing")
        self.splines = {}
        for key, col in cols.items():
            col = np.asarray(col, float)
            if col.shape != s.shape or not np.all(np.isfinite(col)):
                raise ValueError(f"{source}: column {key} must have {len(s)} finite values")
            if key != "crossLevel" and np.max(np.abs(col)) >= MAX_IRREGULARITY:
                raise ParameterError(f"{source}: column {key} reaches {np.max(np.abs(col)):g} m; an irregularity "
                                     f"of {MAX_IRREGULARITY:g} m or more is likely given in mm: the profile is in m",
                                     key)
            self.splines[key] = CubicSpline(s, col)
        self.name, self.source, self.speed = name, source, float(speed)
        self._data = (s, cols["alignment"], cols["level"], cols["crossLevel"])
        self.s_range = (float(s[0]), float(s[-1]))
        self.variables: dict[str, Variable] = {}
        for j in WHEELSETS:
            self.variables[f"wheelset[{j}].x"] = Variable(f"wheelset[{j}].x", "input", "Real", "m")
            for c in RAIL:
                unit = RAIL_UNITS[c]
                self.variables[f"wheelset[{j}].base.{c}"] = Variable(f"wheelset[{j}].base.{c}", "input", "Real", unit)
                self.variables[f"wheelset[{j}].rail.{c}"] = Variable(f"wheelset[{j}].rail.{c}", "output", "Real", unit)
            self.variables[f"wheelset[{j}].crossLevel"] = Variable(f"wheelset[{j}].crossLevel", "output", "Real", "rad")
        self.messages: list[str] = []
        self._warned = False

    @classmethod
    def from_csv(cls, path: Path | str, name: str = "profile", speed: float = 250.0 / KMH) -> "ProfileComponent":
        """Read a profile CSV (see the class docstring); errors name the file and the column."""
        path = Path(path)
        if not path.exists():
            raise FileNotFoundError(f"track profile {path} does not exist")
        if path.is_dir():
            raise ValueError(f"track profile {path} is a folder, not a CSV file")
        if not path.read_text(encoding="utf-8", errors="replace").strip():
            raise ValueError(f"track profile {path} is empty: it needs a header row (s, alignment, level) and "
                             "at least 4 rows")
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")          # numpy's "Empty input file": refused below
                data = np.genfromtxt(path, delimiter=",", names=True, dtype=float, encoding="utf-8")
        except ValueError as exc:
            raise ValueError(f"{path}: cannot read as CSV with a header row: {exc}") from None
        names = data.dtype.names or ()
        missing = [c for c in ("s", "alignment", "level") if c not in names]
        if missing:
            raise ValueError(f"{path}: missing column(s) {', '.join(missing)} (has: {', '.join(names) or 'none'})")
        data = np.atleast_1d(data)          # a one-row file reads as a 0-d array
        return cls(name, data["s"], data["alignment"], data["level"],
                   data["crossLevel"] if "crossLevel" in names else None, speed=speed, source=str(path))

    def clone(self, name: str, speed: float) -> "ProfileComponent":
        """The same profile as another instance (e.g. one per vehicle), at `speed` m/s."""
        return ProfileComponent(name, *self._data, speed=speed, source=self.source)

    def instantiate(self, t0: float, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        self._inputs = list(inputs)
        self._outputs = list(outputs)
        self._x = np.zeros(N_WHEELSETS)
        self._base = np.zeros((N_WHEELSETS, len(RAIL)))
        self._values: dict[str, float] = {}
        self._H = 0.0
        self.interpolated = [n for n in inputs if n.rsplit(".", 1)[-1] not in FIXED_RATE_INPUTS]
        self._base_rate = np.zeros((N_WHEELSETS, len(RAIL)))

    def set_inputs(self, values: np.ndarray) -> None:
        for name, x in zip(self._inputs, values):
            j = int(name[9]) - 1  # "wheelset[j]...."
            if name.endswith(".x"):
                self._x[j] = x
            else:
                self._base[j, RAIL.index(name.rsplit(".", 1)[1])] = x

    def set_input_derivatives(self, values: np.ndarray) -> None:
        """The rates of the base inputs (``interpolated``' order): over the next step the base
        goes linearly to base + rate H."""
        for name, r in zip(self.interpolated, values):
            self._base_rate[int(name[9]) - 1, RAIL.index(name.rsplit(".", 1)[1])] = r

    def get_state(self) -> tuple:
        """The component's state (its inputs, rates and outputs), for a master that repeats a step."""
        return (self._x.copy(), self._base.copy(), self._base_rate.copy(), dict(self._values))

    def set_state(self, state: tuple) -> None:
        x, base, rate, values = state
        self._x, self._base, self._base_rate, self._values = x.copy(), base.copy(), rate.copy(), dict(values)

    def free_state(self, state: tuple) -> None:
        pass

    def exit_init(self) -> None:
        self._evaluate(0.0)

    def do_step(self, t: float, H: float) -> None:
        self._evaluate(H)

    def _evaluate(self, H: float) -> None:
        x = self._x + self.speed * H            # positions at the end of the step
        inside = (x >= self.s_range[0]) & (x <= self.s_range[1])
        if not np.all(inside) and not self._warned:
            self._warned = True
            msg = (f"{self.name}: a wheelset at x = {x[~inside][0]:.2f} m is outside the profile "
                   f"[{self.s_range[0]:g}, {self.s_range[1]:g}] m of {self.source}; the irregularity is 0 there")
            self.messages.append("[logStatusWarning] " + msg)
            warnings.warn(msg, CouplingWarning, stacklevel=2)
        r = {k: np.where(inside, sp(x), 0.0) for k, sp in self.splines.items()}
        d = {k: np.where(inside, sp(x, 1), 0.0) for k, sp in self.splines.items()}
        dd = np.where(inside, self.splines["level"](x, 2), 0.0)
        vals = self._values
        base = self._base + self._base_rate * H
        for j in range(N_WHEELSETS):
            w = f"wheelset[{j + 1}]"
            vals[f"{w}.rail.y"] = base[j, 0] + r["alignment"][j]
            vals[f"{w}.rail.z"] = base[j, 1] + r["level"][j]
            vals[f"{w}.rail.vy"] = base[j, 2] + self.speed * d["alignment"][j]
            vals[f"{w}.rail.vz"] = base[j, 3] + self.speed * d["level"][j]
            vals[f"{w}.rail.az"] = base[j, 4] + self.speed ** 2 * dd[j]
            vals[f"{w}.crossLevel"] = r["crossLevel"][j]

    def get_outputs(self, out: np.ndarray) -> None:
        for k, name in enumerate(self._outputs):
            out[k] = self._values[name]

    def close(self) -> None:
        pass

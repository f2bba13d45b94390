"""The fixed-step co-simulation master: components (FMUs, or Python components with the same
interface) coupled through validated connections, with a fixed communication step ``H`` (s),
Gauss-Seidel (default) or Jacobi.

A component has ``name``, ``variables`` (name -> Variable), ``messages`` (its log) and, called by
the master in this order: ``instantiate(t0, inputs, outputs)`` (into initialization mode),
``set_inputs(values)``, ``exit_init()``, then per step ``set_inputs``, ``do_step(t, H)``,
``get_outputs(out)``, and ``close()``. railfmu.cosim.components has the FMU one (over the instance
layer) and a measured track profile.

The steps run in one of two loops (Master's ``loop``): the Python loop here, the reference path
for any component, or the compiled loop (railfmu.cosim.compiled) for FMI 2.0 FMUs, which makes
the same FMI calls in the same order and so gives bit-identical results.

Timing (the FMUs' convention): inputs set before ``doStep(t, H)`` are values at t; outputs after
it are values at t + H. Gauss-Seidel steps the components in their order, each with the newest
outputs of those before it; Jacobi steps all with the outputs of time t.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np

from ..core.errors import ParameterError, SimulationError
from ..core.validation import close_matches, one_of, positive, positive_int
from .compiled import CompiledLoop, check_loop, fmi2_instance, load_library, unavailable_reason
from .schemes import STRONG_INTERFACE, StrongCoupling


class CouplingError(ValueError):
    """A connection or system that cannot give a right result (names, causality, units, counts)."""


class CouplingWarning(UserWarning):
    """A system that runs but is probably not what was meant (e.g. a vehicle that never reaches the bridge)."""


@dataclass(frozen=True)
class Variable:
    """What the master needs to know about one variable of a component."""
    name: str
    causality: str
    type: str
    unit: str | None
    vr: int | None = None


@dataclass(frozen=True)
class Connection:
    """Output ``src`` drives input ``dst``; both written ``"instance.variable"``."""
    src: str
    dst: str

    def split(self) -> tuple[tuple[str, str], tuple[str, str]]:
        return _split(self.src, self), _split(self.dst, self)


def _split(ref: str, conn: Connection) -> tuple[str, str]:
    inst, sep, var = ref.partition(".")
    if not sep or not inst or not var:
        raise CouplingError(f"connection {conn.src} -> {conn.dst}: {ref!r} is not 'instance.variable'")
    return inst, var


def _group(name: str) -> str:
    """The structure an input belongs to: 'load[3].Fz' -> 'load[3]', 'wheelset[1].rail.z' -> 'wheelset[1].rail'."""
    return name.rsplit(".", 1)[0] if "." in name else name


def validate_connections(components: Mapping[str, object], connections: Sequence[Connection]) -> list[str]:
    """Check a system: every name exists, each connection runs from an output to an input of the
    same type and unit, no input has two sources, and no structure (a load, a wheelset's rail) is
    connected only in part. Raises CouplingError naming the first problem; returns warnings
    (components coupled to nothing)."""
    sources: dict[tuple[str, str], Connection] = {}
    used: set[str] = set()
    for conn in connections:
        (si, sv), (di, dv) = conn.split()
        for inst in (si, di):
            if inst not in components:
                raise CouplingError(f"connection {conn.src} -> {conn.dst}: no instance {inst!r}"
                                    f"{close_matches(inst, components)}")
        sc, dc = components[si], components[di]
        for inst, var, comp in ((si, sv, sc), (di, dv, dc)):
            if var not in comp.variables:
                hint = close_matches(var, comp.variables)
                raise CouplingError(f"connection {conn.src} -> {conn.dst}: {inst} ({getattr(comp, 'model_name', type(comp).__name__)})"
                                    f" has no variable {var!r}{hint}")
        s, d = sc.variables[sv], dc.variables[dv]
        if s.causality != "output":
            raise CouplingError(f"connection {conn.src} -> {conn.dst}: {conn.src} is {s.causality}, not an output")
        if d.causality != "input":
            raise CouplingError(f"connection {conn.src} -> {conn.dst}: {conn.dst} is {d.causality}, not an input")
        if s.type != "Real" or d.type != "Real":
            raise CouplingError(f"connection {conn.src} -> {conn.dst}: only Real variables can be coupled "
                                f"({s.type} -> {d.type})")
        if s.unit and d.unit and s.unit != d.unit:
            raise CouplingError(f"connection {conn.src} -> {conn.dst}: unit mismatch, {s.unit} -> {d.unit}")
        if si == di:
            raise CouplingError(f"connection {conn.src} -> {conn.dst}: a component cannot feed itself")
        if (di, dv) in sources:
            raise CouplingError(f"{conn.dst} is connected twice: from {sources[(di, dv)].src} and from {conn.src}")
        sources[(di, dv)] = conn
        used.update((si, di))
    # a structure connected in part (a load without its lateral force, a wheelset without vz)
    for name, comp in components.items():
        groups: dict[str, list[str]] = {}
        for v in comp.variables.values():
            if v.causality == "input" and v.type == "Real":
                groups.setdefault(_group(v.name), []).append(v.name)
        for g, members in groups.items():
            if len(members) < 2:
                continue
            on = [m for m in members if (name, m) in sources]
            if on and len(on) < len(members):
                off = [m for m in members if (name, m) not in sources]
                raise CouplingError(f"{name}.{off[0]} is not connected while {', '.join(name + '.' + m for m in on)} "
                                    f"{'is' if len(on) == 1 else 'are'}: a partly coupled {g} gives a silently wrong result")
    return [f"{name} is coupled to nothing" for name in components if name not in used and len(components) > 1]


class Master:
    """Fixed-step co-simulation master.

    components: the instances (FMUComponent, ProfileComponent), stepped in this order by
    Gauss-Seidel. connections: output -> input couplings (validated, see validate_connections).
    H: communication step, s. method: "gauss-seidel", "jacobi" or "strong" (each step iterated
    with rollback and interpolated inputs, railfmu.cosim.schemes; its options `strong`, its cost
    afterwards in ``strong.stats``). record: per instance, the outputs to record (default: every
    output that is connected, plus none else). loop: which loop takes the steps: "python" (the
    reference path, any component, every method), "compiled" (railfmu.cosim.compiled: FMI 2.0
    FMUs only, Gauss-Seidel and Jacobi, bit-identical results) or "auto" (the compiled one
    whenever it can run the system)."""

    METHODS = ("gauss-seidel", "jacobi", "strong")
    #: "auto": the compiled loop when it can run the system (every component an FMI 2.0 FMU, a
    #: method it runs, the library built), else the Python loop, the reference path
    LOOPS = ("auto", "compiled", "python")
    #: steps per call of the compiled loop (between them Python sees signals such as Ctrl-C)
    COMPILED_CHUNK = 1000

    def __init__(self, components: Sequence, connections: Sequence[Connection], H: float = 1e-3, *,
                 method: str = "gauss-seidel", record: Mapping[str, Sequence[str]] | None = None,
                 strong: StrongCoupling | None = None, loop: str = "auto"):
        positive("H", H, "s")
        one_of("method", method, self.METHODS)
        one_of("loop", loop, self.LOOPS)
        check_loop(loop, method)
        self.loop = loop
        self.loop_used: str | None = None
        names = [c.name for c in components]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise CouplingError(f"instance name(s) used twice: {', '.join(sorted(dup))}")
        self.components = {c.name: c for c in components}
        self.connections = list(connections)
        self.H, self.method = float(H), method
        if strong is not None and method != "strong":
            raise ValueError(f"strong: coupling options given for method {method!r}; use method='strong'")
        self.strong = (strong or StrongCoupling()) if method == "strong" else None
        for c in components if self.strong is not None else ():
            missing = [w for w in STRONG_INTERFACE if not hasattr(c, w)]
            if missing:
                raise CouplingError(f"method 'strong': {c.name} has no {', '.join(missing)} (it cannot repeat a step)")
        for w in validate_connections(self.components, self.connections):
            warnings.warn(w, CouplingWarning, stacklevel=2)
        record = dict(record or {})
        for inst, names_ in record.items():
            if inst not in self.components:
                raise CouplingError(f"record: no instance {inst!r}{close_matches(inst, self.components)}")
            for n in names_:
                v = self.components[inst].variables.get(n)
                if v is None:
                    raise CouplingError(f"record: {inst} has no variable {n!r}"
                                        f"{close_matches(n, self.components[inst].variables)}")
                if v.causality != "output" or v.type != "Real":
                    raise CouplingError(f"record: {inst}.{n} is not a Real output")
        # outputs read from each instance: those connected, then those recorded
        self._outputs: dict[str, list[str]] = {n: [] for n in self.components}
        for conn in self.connections:
            (si, sv), _ = conn.split()
            if sv not in self._outputs[si]:
                self._outputs[si].append(sv)
        for inst, names_ in record.items():
            for n in names_:
                if n not in self._outputs[inst]:
                    self._outputs[inst].append(n)
        self._recorded = {n: list(record.get(n, [])) for n in self.components}
        # one vector Y of every output read; each instance owns a slice
        self._slices, k = {}, 0
        for n in self.components:
            self._slices[n] = slice(k, k + len(self._outputs[n]))
            k += len(self._outputs[n])
        self._ny = k
        self._inputs: dict[str, list[str]] = {n: [] for n in self.components}
        self._in_idx: dict[str, np.ndarray] = {}
        for n in self.components:
            idx = []
            for conn in self.connections:
                (si, sv), (di, dv) = conn.split()
                if di == n:
                    self._inputs[n].append(dv)
                    idx.append(self._slices[si].start + self._outputs[si].index(sv))
            self._in_idx[n] = np.array(idx, dtype=np.intp)

    def run(self, duration: float, record_every: int = 1, t0: float = 0.0,
            step_finished: Callable[[float], None] | None = None) -> dict[str, np.ndarray]:
        """Run from t0 for `duration` s (a whole number of steps H, rounded to the nearest).
        Returns, per instance, a structured array with 'time' (s) and its recorded outputs,
        sampled every `record_every` steps (t0 included). step_finished(t), if given, is called
        after each step with its end time t (s). Raises SimulationError, naming the instance and
        with its own log lines, when a component fails; its ``partial`` then holds the arrays of
        the steps finished before (as returned here), so that a caller can keep them.
        ``loop_used`` says afterwards which loop ran the steps ("compiled" or "python")."""
        positive("duration", duration, "s")
        positive_int("record_every", record_every)
        n_steps = max(1, int(round(duration / self.H)))
        comps = self.components
        Y = np.zeros(self._ny)
        rows = np.empty((n_steps // record_every + 1, self._ny))
        times = np.full(rows.shape[0], np.nan)      # filled in order: the first nan ends the rows recorded
        inputs = [(c, self._in_idx[name], self._slices[name]) for name, c in comps.items()]
        try:
            for name, c in comps.items():
                c.instantiate(t0, self._inputs[name], self._outputs[name])
            # initialisation in reverse step order, so each instance starts from the t0 outputs
            # of those it depends on (the vehicles first, then the track, then the bridge)
            for c, idx, sl in reversed(inputs):
                c.set_inputs(Y[idx])
                c.exit_init()
                c.get_outputs(Y[sl])
            times[0], rows[0] = t0, Y
            strong = self.strong
            if strong is not None:
                strong.start([(c, idx, sl, np.array([self._inputs[name].index(n) for n in c.interpolated], dtype=np.intp))
                              for (c, idx, sl), name in zip(inputs, comps)], Y)
            compiled = None if strong is not None else self._compiled_loop(t0, Y, rows, times, record_every)
            self.loop_used = "python" if compiled is None else "compiled"
            if compiled is None:
                r = self._run_python(inputs, t0=t0, n_steps=n_steps, record_every=record_every, Y=Y, rows=rows,
                                     times=times, step_finished=step_finished)
            else:
                r = self._run_compiled(compiled, t0, n_steps, step_finished)
        except SimulationError as exc:
            done = np.isnan(times)
            r = int(np.argmax(done)) if done.any() else len(times)
            exc.partial = self._arrays(times[:r], rows[:r]) if r > 0 else None
            raise
        finally:
            for c in comps.values():
                c.close()
        return self._arrays(times[:r], rows[:r])

    def _arrays(self, times: np.ndarray, rows: np.ndarray) -> dict[str, np.ndarray]:
        """Per instance, a structured array of 'time' and its recorded outputs from the rows."""
        comps = self.components
        out = {}
        for name in comps:
            names = self._recorded[name]
            dt = np.dtype([("time", float)] + [(n, float) for n in names])
            a = np.empty(len(times), dtype=dt)
            a["time"] = times
            sl = self._slices[name]
            for n in names:
                a[n] = rows[:, sl.start + self._outputs[name].index(n)]
            out[name] = a
        return out

    def _run_python(self, inputs: list, *, t0: float, n_steps: int, record_every: int, Y: np.ndarray,
                    rows: np.ndarray, times: np.ndarray, step_finished: Callable[[float], None] | None) -> int:
        """The steps in Python, the reference path (any component, every method; strong coupling
        started by the caller); returns the rows filled."""
        H = self.H
        r = 1
        gauss_seidel, strong = self.method == "gauss-seidel", self.strong
        for k in range(n_steps):
            t = t0 + k * H
            if strong is not None:
                strong.step(Y, t, H)
            elif gauss_seidel:
                for c, idx, sl in inputs:
                    c.set_inputs(Y[idx])
                    c.do_step(t, H)
                    c.get_outputs(Y[sl])
            else:
                for c, idx, _ in inputs:
                    c.set_inputs(Y[idx])
                for c, _, _ in inputs:
                    c.do_step(t, H)
                for c, _, sl in inputs:
                    c.get_outputs(Y[sl])
            if (k + 1) % record_every == 0:
                times[r], rows[r] = t0 + (k + 1) * H, Y
                r += 1
            if step_finished is not None:
                step_finished(t + H)
        return r

    def _compiled_loop(self, t0: float, Y: np.ndarray, rows: np.ndarray, times: np.ndarray,
                       record_every: int) -> CompiledLoop | None:
        """The compiled loop over the instantiated components, when `loop` allows it and every
        component is an FMI 2.0 FMU; None for the Python path (loop "compiled" raises instead)."""
        if self.loop == "python":
            return None
        if unavailable_reason(self.method) is not None:
            check_loop(self.loop, self.method)          # "compiled" raises (the library went away)
            return None
        instances = [fmi2_instance(c) for c in self.components.values()]
        if any(inst is None for inst in instances):
            if self.loop == "compiled":
                names = [n for n, inst in zip(self.components, instances) if inst is None]
                raise ParameterError(f"loop = 'compiled': {', '.join(names)} {'is' if len(names) == 1 else 'are'} "
                                     "not an FMI 2.0 FMU (use loop = 'auto' or 'python')", "loop")
            return None
        names = list(self.components)
        return CompiledLoop(load_library(), instances, [self._inputs[n] for n in names],
                            [self._in_idx[n] for n in names], [self._outputs[n] for n in names],
                            [self._slices[n].start for n in names], jacobi=self.method == "jacobi",
                            t0=t0, H=self.H, Y=Y, rows=rows, times=times, record_every=record_every)

    def _run_compiled(self, loop: CompiledLoop, t0: float, n_steps: int,
                      step_finished: Callable[[float], None] | None) -> int:
        """The steps in the compiled loop, in chunks (so that Ctrl-C is seen between them), or
        one at a time when step_finished is to be called after each; returns the rows filled."""
        chunk = 1 if step_finished is not None else self.COMPILED_CHUNK
        for k in range(0, n_steps, chunk):
            loop.run(min(k + chunk, n_steps))
            if step_finished is not None:
                step_finished(t0 + k * self.H + self.H)
        return loop.rows_filled

"""Coupling schemes beyond the master's single pass (railfmu.cosim.master): strong coupling, which
repeats each communication step until the exchanged values agree.

Strong coupling (``Master(..., method="strong")``). Each step from t to t + H:

1. every component's state at t is saved (fmi2GetFMUstate);
2. the outputs at t + H are predicted by linear extrapolation from t - H and t;
3. the components are stepped in their order (Gauss-Seidel within the iteration), each with its
   inputs at t (the outputs at t it is connected to) and, as input derivatives, the slope to the
   newest estimate of those outputs at t + H (fmi2SetRealInputDerivatives): the inputs are
   interpolated linearly across the step instead of held;
4. when every exchanged value changed by no more than ``tolerance`` times its largest magnitude
   so far (per variable) the step is accepted; else every component is rolled back to its state
   at t (fmi2SetFMUstate) and the step repeated from 3 with the new estimates.

Held inputs leave any coupling first order in H, iterated or not (``interpolate=False`` holds each
at its converged value at t + H); interpolated between converged end values, the exchange is the
trapezoidal rule's, second order, except over the one step where a wheelset enters or leaves the
span: the rail's slope, and so its velocity under the wheelset, jumps there, which no
interpolation within a step follows (an error of one step's length, first order in H, small). The positions of the loads and
wheelsets take no derivative (the FMUs move them at their speed, exactly; see
components.FIXED_RATE_INPUTS). Cost: one step of every component per iteration, plus a state
saved per step and restored per repeated iteration; ``stats`` counts them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from ..core.errors import SimulationError
from ..core.validation import positive, positive_int

#: what a component needs for strong coupling, beyond the master's interface (and, once
#: instantiated, ``interpolated``: the inputs that take a derivative, and
#: ``set_input_derivatives(values)`` for them)
STRONG_INTERFACE = ("get_state", "set_state", "free_state")


@dataclass
class StrongStats:
    """What strong coupling cost: steps taken (a communication step split at a break counts as
    two), component passes (iterations summed over the steps), and the largest number of
    iterations one step took."""
    steps: int = 0
    iterations: int = 0
    max_iterations: int = 0

    @property
    def mean_iterations(self) -> float:
        return self.iterations / self.steps if self.steps else 0.0


@dataclass
class StrongCoupling:
    """Options of strong coupling: ``tolerance`` on the change of the exchanged values between
    iterations, relative to each value's largest magnitude so far (dimensionless);
    ``max_iterations`` per step (a step that has not converged by then raises SimulationError);
    ``interpolate``: set input derivatives (second order), or hold each input over the step at
    the estimate of its value at t + H (implicit, iteration alone: first order). ``breaks``:
    instants (s) where an exchanged value has a kink or a jump (a wheelset entering or leaving
    the span): a step that contains one is taken as two, split there, so that no interpolation
    spans it."""
    tolerance: float = 1e-6
    max_iterations: int = 20
    interpolate: bool = True
    breaks: Sequence[float] = ()
    stats: StrongStats = field(default_factory=StrongStats)

    def __post_init__(self) -> None:
        positive("tolerance", self.tolerance, "")
        positive_int("max_iterations", self.max_iterations)

    def start(self, parts: Sequence[tuple], Y: np.ndarray) -> None:
        """Before the first step: `parts` are (component, input indices into Y, output slice of
        Y, indices of its interpolated inputs among its inputs) per component, in step order; Y
        the outputs at the start time."""
        self._parts = list(parts)
        self._prev: np.ndarray | None = None
        self._prev_h = 0.0
        self._breaks = np.sort(np.asarray(self.breaks, float))
        self._peak = np.abs(Y).copy()
        self.stats = StrongStats()

    def step(self, Y: np.ndarray, t: float, H: float) -> None:
        """One communication step from t (s) over H (s): Y holds the outputs at t on entry and
        those at t + H on return (split at the breaks inside it)."""
        b = self._breaks
        eps = 1e-9 * H
        inside = b[(b > t + eps) & (b < t + H - eps)]
        points = [t, *inside.tolist(), t + H]
        for ta, tb in zip(points[:-1], points[1:]):
            self._step(Y, ta, tb - ta)

    def _step(self, Y: np.ndarray, t: float, H: float) -> None:
        Y0 = Y.copy()
        if self._prev is not None:
            end = Y0 + (Y0 - self._prev) * (H / self._prev_h)     # linear extrapolation from t - h_prev, t
        else:
            end = Y0.copy()
        states = [c.get_state() for c, *_ in self._parts]
        tol, peak = self.tolerance, self._peak
        try:
            for it in range(1, self.max_iterations + 1):
                new = end.copy()
                for (c, idx, sl, didx), state in zip(self._parts, states):
                    if it > 1:
                        c.set_state(state)
                    if self.interpolate:
                        u0 = Y0[idx]
                        c.set_inputs(u0)
                        c.set_input_derivatives((new[idx][didx] - u0[didx]) / H)
                    else:
                        c.set_inputs(new[idx])        # held at the estimate of t + H (implicit)
                    c.do_step(t, H)
                    c.get_outputs(new[sl])
                np.maximum(peak, np.abs(new), out=peak)
                converged = bool(np.all(np.abs(new - end) <= tol * peak))
                end = new
                if converged:
                    break
            else:
                raise SimulationError(f"strong coupling did not converge in {self.max_iterations} iterations "
                                      f"of the step from t = {t:.9g} s (tolerance = {tol:g}): shorten H or "
                                      "raise max_iterations", "failed", t)
        finally:
            for (c, *_), state in zip(self._parts, states):
                c.free_state(state)
        s = self.stats
        s.steps += 1
        s.iterations += it
        s.max_iterations = max(s.max_iterations, it)
        self._prev, self._prev_h = Y0, H
        Y[:] = end

"""A straightforward numpy Newmark integrator of docs/model.md, for the tests (and the benchmark's
baseline): the algorithm of docs/model.md's "Numerics" section written the way a Python user
would, on the matrices and forces of reference_model.py. Not derived from the C sources."""
from __future__ import annotations

import numpy as np

import reference_model as rm


def simulate_reference(p: dict, v: float, duration: float, h: float = 1e-4, eps: float = 0.01,
                       q0=None, qd0=None, record_every: int = 1, max_iter: int = 100):
    """Newmark average acceleration (beta 1/4, gamma 1/2) on B q'' + C q' + K q = F(q, q').

    F_{n+1} is predicted linearly from F_n, F_{n-1}; the linear system is solved and F
    re-evaluated until its max-norm change is below eps (N). Returns (t, Q, Qd) sampled every
    `record_every` steps (including t = 0)."""
    n = 23
    B = rm.mass_matrix(p)
    K, C = rm.stiffness_damping(p)
    q = np.zeros(n) if q0 is None else np.array(q0, float)
    qd = np.zeros(n) if qd0 is None else np.array(qd0, float)
    F = rm.wheel_rail_forces(p, v, q, qd)
    qdd = np.linalg.solve(B, F - C @ qd - K @ q)          # eq. (26)
    F_prev = F.copy()
    four_over_h2, two_over_h, four_over_h = 4 / h ** 2, 2 / h, 4 / h
    Keff_inv = np.linalg.inv(K + two_over_h * C + four_over_h2 * B)
    steps = int(round(duration / h))
    ts, Qs, Qds = [0.0], [q.copy()], [qd.copy()]
    for k in range(1, steps + 1):
        rhs0 = B @ (four_over_h2 * q + four_over_h * qd + qdd) + C @ (two_over_h * q + qd)
        Fk = 2 * F - F_prev
        for _ in range(max_iter):
            qn = Keff_inv @ (rhs0 + Fk)
            qdn = two_over_h * (qn - q) - qd
            Fnew = rm.wheel_rail_forces(p, v, qn, qdn)
            diff = np.max(np.abs(Fnew - Fk))
            Fk = Fnew
            if diff < eps:
                break
        else:
            raise RuntimeError(f"force iteration did not converge at step {k}")
        qn = Keff_inv @ (rhs0 + Fk)
        qddn = four_over_h2 * (qn - q) - four_over_h * qd - qdd
        qd = two_over_h * (qn - q) - qd
        q, qdd = qn, qddn
        F_prev, F = F, Fk
        if k % record_every == 0:
            ts.append(k * h)
            Qs.append(q.copy())
            Qds.append(qd.copy())
    return np.array(ts), np.array(Qs), np.array(Qds)

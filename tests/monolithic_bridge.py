"""An independent monolithic reference for vehicles crossing the modal beam: the vertical vehicle
equations (the trucks' bounce and pitch, the body's bounce and pitch), the wheelsets riding on
the deck with their mass M_w, and the beam's sine modes, as one linear time-varying system
M(t) Y'' + C(t) Y' + K(t) Y = f(t), integrated with scipy's solve_ivp at tight tolerance.

Written from docs/model.md ("Rail inputs", "The bridge"), not from the C sources, and sharing no
code with the FMUs or the co-simulation: only the parameter values are read from the model
descriptions. The vertical part does not depend on the lateral motion: each pair of primary (and
secondary) vertical springs enters the wheel-load sum and the equations of bounce and pitch as
2 k (z - x theta), the roll terms of the two sides cancelling.

Coordinates (z down, pitch as the paper's): Y = [z_T1, theta_T1, z_T2, theta_T2, z_b, theta_b,
q_1 .. q_N]. For wheelset j on truck T at x_j = +c (leading) or -c (trailing) from its centre,
the primary deformation is u_j = z_T - x_j theta_T - z_r,j; the secondary of truck T at +a / -a
is s_T = z_b -/+ a theta_b - z_T. The rail under wheelset j at X_j(t) = X_j0 + v t:
z_r = sum_n phi_n(X) q_n, z_r' = sum (phi_n q_n' + v phi_n' q_n), z_r'' = sum (phi_n q_n'' +
2 v phi_n' q_n' + v^2 phi_n'' q_n), phi_n = sin(n pi X / L) on the span, 0 off it. The force on
the deck is F_j = 2 G_s + 2 (k_1v u_j + c_1v u_j') - M_w z_r,j'' (docs/model.md, railFz), and each
mode obeys (m L / 2)(q_n'' + 2 zeta omega_n q_n' + omega_n^2 q_n) = sum_j F_j phi_n(X_j).

The rail's slope jumps where a wheelset enters or leaves the span, so z_r' jumps and z_r'' holds
an impulse there; that impulse acts on the support (phi_n = 0), moving no mode. The integration
is split at those instants, each piece started from the state at its start.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from railfmu.core.fmu import fmu_path, start_values


@dataclass(frozen=True)
class Crossing:
    """Vehicles (body centres x_0 (m), all at speed v (m/s)) on the Bridge's beam, with the
    parameters of the two model descriptions (overridden by `bridge`)."""
    x0: tuple[float, ...]
    v: float
    bridge: tuple[tuple[str, float], ...] = ()
    wheelset_inertia: bool = True     # False: the wheelsets' mass left off the deck (the model before rail.az)


class MonolithicBridge:
    """The coupled system of a Crossing; solve(times) gives its response at those times (s)."""

    def __init__(self, crossing: Crossing):
        p = start_values(fmu_path("RailVehicle"))
        b = start_values(fmu_path("Bridge"))
        b.update(dict(crossing.bridge))
        self.v = float(crossing.v)
        self.L, m, EI, zeta = float(b["L"]), float(b["m"]), float(b["EI_z"]), float(b["zeta"])
        self.N = N = int(b["nModes"])
        a, c = float(p["a"]), float(p["c"])
        self.Mw = float(p["M_w"]) if crossing.wheelset_inertia else 0.0
        self.k1, self.c1 = 2 * float(p["k_1v"]), 2 * float(p["c_1v"])     # the two springs of a wheelset
        k2, c2 = 2 * float(p["k_2v"]), 2 * float(p["c_2v"])                # the two of a truck
        self.Gs = 0.5 * (0.25 * float(p["M_b"]) + 0.5 * float(p["M_f"]) + float(p["M_w"])) * float(p["g"])   # eq. (15)
        nv = len(crossing.x0)
        self.nv = nv
        kn = np.arange(1, N + 1) * np.pi / self.L
        self.kn = kn
        omega = kn ** 2 * np.sqrt(EI / m)
        self.mL2 = m * self.L / 2
        # per vehicle: wheelsets' positions relative to the body centre, and the maps G, S
        offs = np.array([a + c, a - c, -a + c, -a - c])
        G = np.array([[1, -c, 0, 0, 0, 0], [1, c, 0, 0, 0, 0], [0, 0, 1, -c, 0, 0], [0, 0, 1, c, 0, 0]], float)
        S = np.array([[-1, 0, 0, 0, 1, -a], [0, 0, -1, 0, 1, a]], float)
        Mv = np.diag([p["M_f"], p["J_fy"], p["M_f"], p["J_fy"], p["M_b"], p["J_by"]]).astype(float)
        nd = 6 * nv
        self.nd, self.n = nd, nd + N
        self.G = np.zeros((4 * nv, nd))
        M0, C0, K0 = np.zeros((self.n, self.n)), np.zeros((self.n, self.n)), np.zeros((self.n, self.n))
        for k in range(nv):
            sl = slice(6 * k, 6 * k + 6)
            self.G[4 * k:4 * k + 4, sl] = G
            M0[sl, sl] = Mv
            C0[sl, sl] = c2 * S.T @ S + self.c1 * G.T @ G
            K0[sl, sl] = k2 * S.T @ S + self.k1 * G.T @ G
        b_ = slice(nd, nd + N)
        M0[b_, b_] = self.mL2 * np.eye(N)
        C0[b_, b_] = self.mL2 * np.diag(2 * zeta * omega)
        K0[b_, b_] = self.mL2 * np.diag(omega ** 2)
        self.M0, self.C0, self.K0 = M0, C0, K0
        self.X0 = np.concatenate([x + offs for x in crossing.x0])       # wheelsets' positions at t = 0

    def shapes(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Phi, Phi', Phi'' (wheelsets x modes) at time t: the mode shapes and their slopes and
        curvatures (1/m, 1/m^2) under each wheelset, zero off the span."""
        X = self.X0 + self.v * t
        on = ((X >= 0) & (X <= self.L))[:, None]
        arg = X[:, None] * self.kn[None, :]
        phi = np.where(on, np.sin(arg), 0.0)
        dphi = np.where(on, self.kn * np.cos(arg), 0.0)
        return phi, dphi, -self.kn ** 2 * phi

    def matrices(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """M, C, K and f of the coupled system at time t (SI)."""
        phi, dphi, ddphi = self.shapes(t)
        v, Mw, k1, c1 = self.v, self.Mw, self.k1, self.c1
        G, nd = self.G, self.nd
        M, C, K = self.M0.copy(), self.C0.copy(), self.K0.copy()
        d, b = slice(0, nd), slice(nd, self.n)
        # vehicle rows: G^T (k1 u + c1 u'), u = G y - Phi q, u' = G y' - Phi q' - v Phi' q
        C[d, b] -= c1 * G.T @ phi
        K[d, b] -= k1 * G.T @ phi + c1 * v * G.T @ dphi
        # beam rows: -Phi^T (k1 u + c1 u' - M_w z_r'') moved to the left
        M[b, b] += Mw * phi.T @ phi
        C[b, b] += c1 * phi.T @ phi + 2 * v * Mw * phi.T @ dphi
        K[b, b] += k1 * phi.T @ phi + c1 * v * phi.T @ dphi + Mw * v ** 2 * phi.T @ ddphi
        C[b, d] -= c1 * phi.T @ G
        K[b, d] -= k1 * phi.T @ G
        f = np.zeros(self.n)
        f[b] = phi.T @ np.full(len(self.X0), 2 * self.Gs)
        return M, C, K, f

    def accelerations(self, t: float, y: np.ndarray, yd: np.ndarray) -> np.ndarray:
        M, C, K, f = self.matrices(t)
        return np.linalg.solve(M, f - C @ yd - K @ y)

    def breaks(self, t_end: float) -> list[float]:
        """The instants in (0, t_end) where a wheelset enters or leaves the span."""
        if self.v == 0:
            return []
        ts = np.concatenate([-self.X0 / self.v, (self.L - self.X0) / self.v])
        return sorted(t for t in set(ts.tolist()) if 0 < t < t_end)

    def solve(self, times: np.ndarray, rtol: float = 1e-10) -> dict[str, np.ndarray]:
        """The response at `times` (s, increasing, from 0): 'midspan.z' (m), 'midspan.az'
        (m/s^2), 'railFz' (wheelsets x times, N) and the state 'Y' (coordinates x times)."""
        times = np.asarray(times, float)
        n = self.n
        y0 = np.zeros(2 * n)

        def rhs(t, s):
            return np.concatenate([s[n:], self.accelerations(t, s[:n], s[n:])])

        edges = [0.0] + self.breaks(times[-1]) + [times[-1]]
        Y = np.empty((2 * n, len(times)))
        s = y0
        for t_a, t_b in zip(edges[:-1], edges[1:]):
            if t_b <= t_a:
                continue
            # the samples of this piece: t_a < t <= t_b (t = 0 belongs to the first)
            sel = (times > t_a) & (times <= t_b) | ((times == 0) & (t_a == 0))
            sol = solve_ivp(rhs, (t_a, t_b), s, method="DOP853", rtol=rtol, atol=1e-14, dense_output=True)
            if not sol.success:
                raise RuntimeError(f"monolithic reference: {sol.message}")
            if sel.any():
                Y[:, sel] = sol.sol(times[sel])
            s = sol.y[:, -1]            # the next piece starts from the end of this one
        q, qd = Y[self.nd:n], Y[n + self.nd:]
        mid = np.sin(self.kn * self.L / 2)
        acc = np.column_stack([self.accelerations(t, Y[:n, i], Y[n:, i]) for i, t in enumerate(times)])
        z_mid = mid @ q
        az_mid = mid @ acc[self.nd:]
        force = np.empty((len(self.X0), len(times)))
        for i, t in enumerate(times):
            phi, dphi, ddphi = self.shapes(t)
            yv, yvd = Y[:self.nd, i], Y[n:n + self.nd, i]
            u = self.G @ yv - phi @ q[:, i]
            ud = self.G @ yvd - phi @ qd[:, i] - self.v * dphi @ q[:, i]
            zr_dd = phi @ acc[self.nd:, i] + 2 * self.v * dphi @ qd[:, i] + self.v ** 2 * ddphi @ q[:, i]
            force[:, i] = 2 * self.Gs + self.k1 * u + self.c1 * ud - self.Mw * zr_dd
        return {"midspan.z": z_mid, "midspan.az": az_mid, "railFz": force, "Y": Y}

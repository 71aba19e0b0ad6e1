"""State matrices written out in the tests from the equations of motion (independently of stabcli.core.linear),
for the naming tests of core.modes and core.batch and the command line."""

from __future__ import annotations

import numpy as np

AVL_STATES = ("u", "w", "q", "theta", "v", "p", "r", "phi", "x", "y", "z", "psi")  # AVL MODE `S` order


def avl12(b747, **changes):
    """A 12-state system matrix in the form AVL's MODE `S` prints (states u w q the v p r phi x y z psi, body axes
    x forward, z down), built here from the 747's stability-axis derivatives (alpha0 = theta0 = 0) with Etkin &
    Reid's (1996) eqs. (4.9,18)-(4.9,19) written out, and the flat-earth kinematics of the position and heading:
    x' = u, y' = v + U0 psi, z' = w - U0 theta, psi' = r. Rounded to 4 significant figures, as AVL prints it
    (FORMAT G12.4 in its SYSSHO)."""
    d, Ixx, Iyy, Izz, Ixz, m, V, g = b747
    d = {**d, **changes}
    D = lambda k: d.get(k, 0.0)  # noqa: E731
    u, w, q, th, v, p, r, ph, x, y, z, ps = range(12)
    E, F = np.eye(12), np.zeros((12, 12))
    E[u, u] = m
    F[u, [u, w, q, th]] = D("X_u"), D("X_w"), D("X_q"), -m * g
    E[w, w] = m - D("Z_wdot")
    F[w, [u, w, q]] = D("Z_u"), D("Z_w"), D("Z_q") + m * V
    E[q, q], E[q, w] = Iyy, -D("M_wdot")
    F[q, [u, w, q]] = D("M_u"), D("M_w"), D("M_q")
    F[th, q] = 1.0
    E[v, v] = m
    F[v, [v, p, r, ph]] = D("Y_v"), D("Y_p"), D("Y_r") - m * V, m * g
    E[p, p], E[p, r] = Ixx, -Ixz
    F[p, [v, p, r]] = D("L_v"), D("L_p"), D("L_r")
    E[r, r], E[r, p] = Izz, -Ixz
    F[r, [v, p, r]] = D("N_v"), D("N_p"), D("N_r")
    F[ph, p] = 1.0
    F[x, u], F[y, v], F[y, ps], F[z, w], F[z, th], F[ps, r] = 1.0, 1.0, V, 1.0, -V, 1.0
    A = np.linalg.solve(E, F)
    return np.vectorize(lambda a: float(f"{a:.4g}"))(A)


def lon_cg(b747, dx, trimmed=False):
    """The 747's longitudinal matrix with the c.g. dx [m] aft of the reference point of its derivatives, written
    here from rigid-body kinematics: at the reference point w_ref = w - dx q (and w-dot likewise), so
    Z' = Z(u, w - dx q, q, w-dot - dx q-dot) and M' = M(...) - dx Z; E&R (4.9,18) otherwise, inertia held.
    ``trimmed``: re-trimmed at the new c.g., where the lift W, now dx ahead of it, pitches the airplane up by
    dx W and the elevator holds that; the elevator's moment grows as V^2, so M_u gains -2 dx W / V."""
    d, _, Iyy, _, _, m, V, g = b747
    if trimmed:
        d = {**d, "M_u": d.get("M_u", 0.0) - 2 * dx * m * g / V}
    D = lambda k: d.get(k, 0.0)  # noqa: E731
    Zwd, Mwd = D("Z_wdot"), D("M_wdot")
    E = np.array([[m, 0, 0, 0], [0, m - Zwd, dx * Zwd, 0], [0, -(Mwd - dx * Zwd), Iyy + dx * Mwd - dx**2 * Zwd, 0],
                  [0, 0, 0, 1.0]])  # fmt: skip
    F = np.array([[D("X_u"), D("X_w"), D("X_q") - dx * D("X_w"), -m * g],
                  [D("Z_u"), D("Z_w"), D("Z_q") - dx * D("Z_w") + m * V, 0],
                  [D("M_u") - dx * D("Z_u"), D("M_w") - dx * D("Z_w"),
                   D("M_q") - dx * D("M_w") - dx * D("Z_q") + dx**2 * D("Z_w"), 0],
                  [0, 0, 1.0, 0]])  # fmt: skip
    return np.linalg.solve(E, F)

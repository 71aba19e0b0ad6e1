"""Modes of many linear systems at once (parameter sweeps): batched eigen-analysis and batched naming.

For the textbook four-state motions the naming of ``core.modes`` is done here with array operations on all
points together: participation factors (``core.modes.eig``, which takes a batch), the two-and-two split by
score, numbering of real roots. A system with other states falls back to ``core.modes.name_modes`` point by
point. The two give the same names (tested).
"""

from __future__ import annotations

import numpy as np

from . import modes as single
from .linear import LATERAL_STATES as LATERAL
from .linear import LONGITUDINAL_STATES as LONGITUDINAL


def _scores(P, motion):
    """Per root: the split score (> 0 fast family) and, for the lateral slow family, the roll-mode score."""
    if motion == "longitudinal":  # alpha - speed
        return P[:, 1, :] - P[:, 0, :], None
    side, roll_rate, yaw, bank = P[:, 0, :], P[:, 1, :], P[:, 2, :], P[:, 3, :]
    return side + yaw - roll_rate - bank, roll_rate - bank - yaw


FAMILIES = {"longitudinal": ("short_period", "phugoid", "phugoid"), "lateral": ("dutch_roll", "roll_spiral", None)}


def name_batch(w, P, motion) -> np.ndarray:
    """Names (N, 4) of the roots of N four-state systems of one motion, as ``core.modes.name_modes`` gives them
    (both members of a conjugate pair get the pair's name)."""
    N = w.shape[0]
    real = np.abs(w.imag) <= 1e-10 * np.abs(w)
    score, roll_score = _scores(P, motion)
    order = np.argsort(-score, axis=1, kind="stable")
    ranked_real = np.take_along_axis(real, order, axis=1)
    # conjugates have equal scores, so a pair sits at ranks (0,1), (1,2) or (2,3); the [real, pair, real] ranking
    # puts the pair in the fast family when its own score is positive
    middle_pair = ranked_real[:, 0] & ~ranked_real[:, 1] & ~ranked_real[:, 2] & ranked_real[:, 3]
    rank = np.empty_like(order)
    np.put_along_axis(rank, order, np.arange(4)[None, :].repeat(N, 0), axis=1)
    fast = rank < 2
    pair_score = np.take_along_axis(score, order[:, 1:2], axis=1)[:, 0]
    in_middle = (rank == 1) | (rank == 2)
    fast = np.where(middle_pair[:, None], np.where(in_middle, pair_score[:, None] > 0, pair_score[:, None] <= 0),
                    fast)  # fmt: skip
    fast_name, slow_pair_name, _ = FAMILIES[motion]
    names = np.empty((N, 4), dtype=object)
    mag = np.abs(w)
    for family, is_member in (("fast", fast), ("slow", ~fast)):
        reals = is_member & real
        n_real = reals.sum(axis=1)
        if family == "fast":
            base = fast_name
        elif motion == "longitudinal":
            base = "phugoid"
        else:
            base = slow_pair_name
        # a pair keeps the plain name; real roots of an oscillatory family are numbered, fastest first
        names[is_member & ~real] = base
        order_mag = np.argsort(np.where(reals, -mag, np.inf), axis=1, kind="stable")
        k = np.empty_like(order_mag)
        np.put_along_axis(k, order_mag, np.arange(4)[None, :].repeat(N, 0), axis=1)
        if family == "slow" and motion == "lateral":
            # two real roots: the one roll rate dominates is the roll mode, the other the spiral
            rs = np.where(reals, roll_score, -np.inf)
            is_roll = rs == rs.max(axis=1, keepdims=True)
            two = n_real == 2
            names[reals & two[:, None] & is_roll] = "roll"
            names[reals & two[:, None] & ~is_roll] = "spiral"
            one = reals & (n_real == 1)[:, None]
            roll_alone = P[:, 1, :] >= P[:, 3, :] + P[:, 2, :]
            names[one & roll_alone] = "roll"
            names[one & ~roll_alone] = "spiral"
            continue
        for j in range(4):
            sel = reals[:, j]
            if sel.any():
                names[sel, j] = [f"{base}_{x + 1}" for x in k[sel, j]]
    return names


def modes_batch(A, states):
    """(eigenvalues (N, n), names (N, n)) for N systems dx/dt = A[i] x with the given canonical states.
    Numerically zero roots (core.modes.ZERO) are returned as exact zeros, as core.modes reports them."""
    w, _, P = single.eig(A)
    w = np.where(np.abs(w) <= single.ZERO * np.abs(w).max(axis=1, keepdims=True), 0.0, w)
    key = tuple(states)
    if key in (LONGITUDINAL, LATERAL):
        return w, name_batch(w, P, "longitudinal" if key == LONGITUDINAL else "lateral")
    names = np.empty(w.shape, dtype=object)
    for i in range(w.shape[0]):  # other state sets: the general naming, point by point
        for k, name, _, lam in single.name_modes(w[i], P[i], states):
            names[i, k] = name
            if lam.imag > 0:  # the conjugate member gets the same name
                names[i, int(np.argmin(np.abs(w[i] - np.conj(w[i, k]))))] = name
    return w, names

"""Eigen-analysis of a linear model and naming of its modes from what takes part in each.

A mode is a real eigenvalue or a conjugate pair (represented by the member with imag > 0). Its name comes from
its *participation factors* p_k = |l_k r_k| (Perez-Arriaga, Verghese & Schweppe, IEEE Trans. PAS-101, 1982),
with r the right and l the left eigenvector (l r = 1). They are dimensionless and do not change when a state is
rescaled, so the units of the states (ft or m, deg or rad) cannot decide a name, and an integrator state that
feeds nothing back (psi, x, y) takes part only in its own zero root.

Each motion is named as a whole. The states beyond the textbook four of each motion (h, psi, x, y, lat, lon,
engine rpm) each claim the real root they take part in most: ``height``, ``heading``, ``position``, ``engine``.
The other roots go to the longitudinal or lateral motion by where their participation lies, and a four-root
motion splits two and two: the two roots most dominated by angle of attack (rather than speed) are the short
period, the other two the phugoid; the two most dominated by sideslip and yaw rate (rather than roll rate and
bank) are the Dutch roll, the other two the roll mode (the one roll rate dominates) and the spiral. Where the
textbook pattern breaks the name says so: a real root in an oscillatory family is numbered (``short_period_1``,
``short_period_2``, ``phugoid_1``, ``dutch_roll_1``, ...), and a roll-family oscillation is ``roll_spiral``.
"""

from __future__ import annotations

import math

import numpy as np

# state -> participation group
GROUP = {
    "u": "speed", "V": "speed", "w": "alpha", "alpha": "alpha", "q": "pitch", "theta": "pitch",
    "h": "height", "v": "sideslip", "beta": "sideslip", "p": "roll_rate", "phi": "bank",
    "r": "yaw_rate", "psi": "heading", "x": "position", "y": "position", "lat": "position",
    "lon": "position",
}  # fmt: skip
LONGITUDINAL_GROUPS = ("speed", "alpha", "pitch")
LATERAL_GROUPS = ("sideslip", "roll_rate", "bank", "yaw_rate")
EXTRA_GROUPS = ("position", "heading", "height", "engine")  # states beyond the textbook four of each motion
EXTRA_MOTION = {"heading": "lateral", "height": "longitudinal", "engine": "longitudinal"}
OSCILLATORY = ("short_period", "phugoid", "dutch_roll")  # textbook modes that oscillate
ZERO = 1e-7  # a root with |s| below this fraction of the largest |s| is a numerical zero (an integrator)


def group_of(state: str) -> str:
    return "engine" if state.startswith("rpm") else GROUP[state]


def eig(A):
    """Eigenvalues [1/s], right eigenvectors (columns) and participation factors P[k, i] (columns sum to 1) of
    A (n, n), or of each of a batch (N, n, n) at once (``core.batch``'s sweeps use the same function)."""
    w, R = np.linalg.eig(A)
    # Rows of R^-1 are the left eigenvectors with l_i r_i = 1. A defective matrix (a repeated root with one
    # eigenvector) has a singular R; the pseudo-inverse then still gives finite, usable participations. The
    # columns of R have unit length, so an entry of R^-1 above 1e12 means cond(R) above about 1e12.
    try:
        Lt = np.linalg.inv(R)
        bad = ~(np.abs(Lt).max(axis=(-2, -1)) <= 1e12)  # also catches inf and nan
    except np.linalg.LinAlgError:  # exactly singular somewhere
        Lt, bad = np.empty_like(R), np.ones(R.shape[:-2], dtype=bool)
    if np.any(bad):
        Lt[bad] = np.linalg.pinv(R[bad])
    P = np.abs(R * np.swapaxes(Lt, -1, -2))
    P /= np.maximum(P.sum(axis=-2, keepdims=True), 1e-300)
    return w, R, P


def select_modes(w) -> list[tuple[int, complex]]:
    """One (index, eigenvalue with imag >= 0) per mode: each real root and the imag > 0 member of each pair.

    Roots that are numerically zero (|s| < ZERO x the largest |s|) are integrators such as heading or position;
    each is its own mode with s = 0, even when rounding has split a double zero into a tiny complex pair."""
    zero = ZERO * max(float(np.abs(w).max(initial=0.0)), 1e-300)
    out = []
    for i, lam in enumerate(complex(x) for x in w):
        if abs(lam) <= zero:
            out.append((i, 0j))
        elif abs(lam.imag) <= 1e-10 * abs(lam):
            out.append((i, complex(lam.real, 0.0)))
        elif lam.imag > 0:
            out.append((i, lam))
    return out


def characteristics(lam: complex) -> dict:
    """Kroo 3.6.1: omega_n = |s| [rad/s], zeta = -n/omega_n, period 2 pi/omega [s], time to half or double
    ln 2/|n| [s], time constant 1/|n| [s] for a real root. ``None`` where a figure does not apply."""
    n, omega = float(lam.real), float(abs(lam.imag))
    omega_n = math.hypot(n, omega)
    oscillatory = omega > 0.0
    t = math.log(2.0) / abs(n) if n != 0.0 else None
    return {
        "omega_n": omega_n,
        "zeta": -n / omega_n if omega_n > 0 else None,
        "period": 2.0 * math.pi / omega if oscillatory else None,
        "time_to_half": t if n < 0 else None,
        "time_to_double": t if n > 0 else None,
        "time_constant": 1.0 / abs(n) if not oscillatory and n != 0.0 else None,
        "stable": n < 0,
    }


def group_shares(P_col, states) -> dict:
    shares = dict.fromkeys((*LONGITUDINAL_GROUPS, *LATERAL_GROUPS, *EXTRA_GROUPS), 0.0)
    for k, s in enumerate(states):
        shares[group_of(s)] += float(P_col[k])
    return shares


def _motion(shares: dict) -> str:
    longitudinal = sum(shares[g] for g in LONGITUDINAL_GROUPS)
    lateral = sum(shares[g] for g in LATERAL_GROUPS)
    return "longitudinal" if longitudinal >= lateral else "lateral"


def _extra_modes(modes: list, states) -> dict:
    """{index: (name, motion)} for the modes of the states beyond the textbook ones.

    Each such state (h, psi, x, y, lat, lon, engine rpm) adds one root to the model; that root is the real root
    in which the state's group takes part most (at least a quarter), one root per state."""
    out = {}
    for g in EXTRA_GROUPS:
        for _ in range(sum(group_of(s) == g for s in states)):
            free = [m for m in modes if m[0] not in out and m[1].imag == 0]
            best = max(free, key=lambda m: m[2][g], default=None)
            if best is None or best[2][g] < 0.25:
                break
            out[best[0]] = (g, EXTRA_MOTION.get(g) or _motion(best[2]))
    return out


def _score(motion: str, s: dict) -> float:
    """> 0 for short-period-like (angle of attack over speed) or Dutch-roll-like (sideslip and yaw over roll)."""
    if motion == "longitudinal":
        return s["alpha"] - s["speed"]
    return s["sideslip"] + s["yaw_rate"] - s["roll_rate"] - s["bank"]


def _split(modes: list, motion: str) -> list[tuple[object, bool]]:
    """(mode, fast-family?) for the modes of one motion.

    A motion with four roots, as in the textbook models, splits two and two: the two roots most dominated by
    angle of attack (longitudinal) or by sideslip and yaw (lateral) are the short-period (Dutch-roll) family,
    the other two the phugoid (roll and spiral) family. A conjugate pair ranked between two real roots joins
    the fast family if its own score is positive, and the real roots form the other family. Any other number
    of roots: each mode goes by the sign of its own score."""
    ranked = sorted(modes, key=lambda m: -_score(motion, m[2]))
    roots = [1 if m[1].imag == 0 else 2 for m in ranked]
    if sum(roots) != 4:
        return [(m, _score(motion, m[2]) > 0) for m in ranked]
    if roots == [1, 2, 1]:
        pair_fast = _score(motion, ranked[1][2]) > 0
        return [(m, pair_fast == (k == 1)) for k, m in enumerate(ranked)]
    cut = list(np.cumsum(roots)).index(2) + 1
    return [(m, k < cut) for k, m in enumerate(ranked)]


def _base_names(modes: list, motion: str) -> dict:
    out = {}
    split = _split(modes, motion)
    slow_reals = [m for m, fast in split if not fast and m[1].imag == 0]
    roll = max(slow_reals, key=lambda m: m[2]["roll_rate"] - m[2]["bank"] - m[2]["yaw_rate"], default=None)
    for m, fast in split:
        if motion == "longitudinal":
            out[m[0]] = "short_period" if fast else "phugoid"
        elif fast:
            out[m[0]] = "dutch_roll"
        elif m[1].imag != 0:
            out[m[0]] = "roll_spiral"  # a coupled roll-spiral oscillation
        elif len(slow_reals) == 2:
            out[m[0]] = "roll" if m is roll else "spiral"
        else:
            s = m[2]
            out[m[0]] = "roll" if s["roll_rate"] >= s["bank"] + s["yaw_rate"] else "spiral"
    return out


def name_modes(w, P, states) -> list[tuple[int, str, str, complex]]:
    """(eigenvalue index, name, motion, eigenvalue with imag >= 0) for each mode; see the module docstring.

    A name that occurs more than once, or an oscillatory textbook name on a real root, is numbered, fastest
    (largest |eigenvalue|) first."""
    modes = [(i, lam, group_shares(P[:, i], states)) for i, lam in select_modes(w)]
    extra = _extra_modes(modes, states)
    base = {i: name for i, (name, _) in extra.items()}
    motion_of = {i: motion for i, (_, motion) in extra.items()}
    rest = [m for m in modes if m[0] not in extra]
    motion_of.update({m[0]: _motion(m[2]) for m in rest})
    for motion in ("longitudinal", "lateral"):
        base.update(_base_names([m for m in rest if motion_of[m[0]] == motion], motion))
    out = []
    for i, lam, _ in modes:
        same = sorted((m for m in modes if base[m[0]] == base[i]), key=lambda m: -abs(m[1]))
        numbered = len(same) > 1 or (base[i] in OSCILLATORY and lam.imag == 0.0)
        name = f"{base[i]}_{[m[0] for m in same].index(i) + 1}" if numbered else base[i]
        out.append((i, name, motion_of[i], lam))
    return out

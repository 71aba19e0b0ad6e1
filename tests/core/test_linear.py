"""The linear equations of motion and the conventions that trip people up, each checked on its own."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stabcli import load_aircraft
from stabcli.analysis import dimensional_derivatives, linear_systems
from stabcli.core import derivatives, linear
from stabcli.model.spec_units import FT, LBF

SLUG_FT2 = LBF * FT  # kg m^2 per slug ft^2 (NIST SP 811: 1.355818)


def test_slug_ft2_factor():
    """NIST SP 811 (2008), Appendix B.8: 1 slug ft^2 = 1.355 818 kg m^2 (7 figures printed)."""
    assert pytest.approx(1.355818, rel=1e-6) == SLUG_FT2


# --- inertia: the sign of Ixz flips between body and stability axes ------------------------------------------
def test_747_ixz_changes_sign_body_to_stability():
    """Heffley & Jewell, NASA CR-2144 (1972), sec. IX: body-axis Ixz = +970,056 slug ft^2 is -1.56e6 slug ft^2 in
    stability axes at alpha0 = 4.6 deg, and Etkin & Reid's stability-axis Ix, Iz are 0.247e8, 0.673e8 kg m^2.
    Tolerances: the stability values are printed to 3 figures (0.5 % at worst), so 1 %."""
    Ixx, Izz, Ixz = linear.rotate_inertia(1.82e7, 4.97e7, 970056.0, math.radians(4.6))
    assert Ixz == pytest.approx(-1.56e6, rel=0.01)
    assert Ixx * SLUG_FT2 == pytest.approx(0.247e8, rel=0.01)
    assert Izz * SLUG_FT2 == pytest.approx(0.673e8, rel=0.01)


@settings(max_examples=200, deadline=None)
@given(
    st.floats(1e3, 1e8),
    st.floats(1e3, 1e8),
    st.floats(-0.9, 0.9),
    st.floats(-1.2, 1.2),
)
def test_inertia_rotation_round_trip_and_invariants(Ixx, Izz, frac, eps):
    """Turning the axes by eps and back returns the inertias; the trace and the determinant do not change. All
    three are exact, so the tolerances are round-off: that of C I C^T (a few products and sums per entry, each
    rounded relative to the largest entry, about Ixx + Izz), not of each entry, since a small Ixx beside a large
    Izz carries Izz's round-off. Measured at worst over 2e5 random draws of this domain (its corners included):
    round trip 8.8e-16 (Ixx + Izz), trace 6.6e-16 relative, determinant 1.9e-16 (Ixx + Izz)^2 (3e-11 of a small
    determinant itself). Asserted: 1e-14 of those scales, 10 to 50 times the measured."""
    Ixz = frac * math.sqrt(Ixx * Izz)
    a = linear.rotate_inertia(Ixx, Izz, Ixz, eps)
    back = linear.rotate_inertia(*a, -eps)
    assert back == pytest.approx((Ixx, Izz, Ixz), rel=1e-14, abs=1e-14 * (Ixx + Izz))
    assert a[0] + a[1] == pytest.approx(Ixx + Izz, rel=1e-14)  # trace is invariant
    assert a[0] * a[1] - a[2] ** 2 == pytest.approx(Ixx * Izz - Ixz**2, rel=1e-14, abs=1e-14 * (Ixx + Izz) ** 2)


# --- Etkin & Reid eq. (4.9,18) in closed form ---------------------------------------------------------------
def test_longitudinal_matrix_matches_etkin_reid_closed_form():
    """Etkin & Reid (1996) eq. (4.9,18) written out entry by entry (stability axes, theta0 = 0), against the
    matrix built by solving E x' = F x. Same numbers both ways: only algebra is being checked (rel 1e-12)."""
    ac = load_aircraft("aircraft/747.yaml")
    d, (_, Iy, _, _, m) = dimensional_derivatives(ac)
    u0, g = 235.9, 9.81
    A = linear_systems(ac)[0].A
    mz = m - d["Z_wdot"]
    zq = d["Z_q"] + m * u0
    expected = np.array(
        [
            [d["X_u"] / m, d["X_w"] / m, 0.0, -g],
            [d["Z_u"] / mz, d["Z_w"] / mz, zq / mz, 0.0],
            [
                (d["M_u"] + d["M_wdot"] * d["Z_u"] / mz) / Iy,
                (d["M_w"] + d["M_wdot"] * d["Z_w"] / mz) / Iy,
                (d["M_q"] + d["M_wdot"] * zq / mz) / Iy,
                0.0,
            ],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    np.testing.assert_allclose(A, expected, rtol=1e-12, atol=1e-15)


def test_climbing_flight_gravity_terms():
    """theta0 != 0: the theta column is -g cos(theta0) in the u row and -m g sin(theta0)/(m - Z_wdot) in the
    w row (Etkin & Reid eq. 4.9,18); the phi column of the lateral v row is g cos(theta0) (eq. 4.9,19)."""
    theta0, m, g, Zwd = math.radians(10.0), 1000.0, 9.80665, 50.0
    A = linear.longitudinal_matrix({"Z_wdot": Zwd}, m, 1e4, 50.0, 0.0, theta0, g)
    assert A[0, 3] == pytest.approx(-g * math.cos(theta0))
    assert A[1, 3] == pytest.approx(-m * g * math.sin(theta0) / (m - Zwd))
    B = linear.lateral_matrix({}, m, 1e3, 2e3, 0.0, 50.0, 0.0, theta0, g)
    assert B[0, 3] == pytest.approx(g * math.cos(theta0))


# --- body axes: W0 terms and phi' = p + r tan(theta0) ---------------------------------------------------------
def test_body_axis_747_has_w0_terms_and_tan_theta0():
    """CR-2144 747 in body axes, alpha0 = theta0 = 4.6 deg, V = 774 ft/s: u' has -W0 q (Kroo 3.4.2), v' has
    +W0 p and -U0 r, and phi' = p + r tan(theta0) (Kroo 3.1.2 linearised). With X_q = Y_p = Y_r = 0 each entry is
    that product alone, exactly: measured equal to the bit; rel 1e-14 (about 45 ulp) allows a few roundings in
    another order (e.g. (m W0)/m), which is all a correct matrix can differ by."""
    ac = load_aircraft("aircraft/747-cr2144.yaml")
    lon, lat = (s.A for s in linear_systems(ac))
    a = math.radians(4.6)
    V = 774 * FT
    assert lon[0, 2] == pytest.approx(-V * math.sin(a), rel=1e-14)  # X_q = 0
    assert lat[0, 1] == pytest.approx(V * math.sin(a), rel=1e-14)  # Y_p = 0
    assert lat[0, 2] == pytest.approx(-V * math.cos(a), rel=1e-14)  # Y_r = 0
    assert lat[3, 2] == pytest.approx(math.tan(a), rel=1e-14)


def test_dropping_r_tan_theta0_moves_the_747_spiral_by_a_third():
    """CR-2144's 747 (theta0 = 4.6 deg): dropping r tan(theta0) from phi' moves the 747 spiral root by
    about a third. We check the kinematic term matters that much (between 25 % and 45 %)."""
    ac = load_aircraft("aircraft/747-cr2144.yaml")
    lat = linear_systems(ac)[1].A
    wrong = lat.copy()
    wrong[3, 2] = 0.0
    spiral = lambda A: min(np.linalg.eigvals(A), key=abs).real  # noqa: E731
    assert 0.25 < abs(spiral(wrong) / spiral(lat) - 1) < 0.45


# --- primed derivatives already contain Ixz ----------------------------------------------------------------
def test_primed_derivatives_are_not_coupled_again():
    """CR-2144 primed L', N' are the right-hand sides of p' and r' as they stand: the state matrix rows for p and r
    must equal them exactly whatever Ixz is (Heffley & Jewell 1972, Sec. II)."""
    primed = {"L_beta": -3.05, "L_p": -0.465, "L_r": 0.388, "N_beta": 0.598, "N_p": -0.0316, "N_r": -0.115}
    V, m, Ixx, Izz, Ixz = 235.9, 2.9e5, 2.5e7, 6.7e7, 1.3e6
    d = derivatives.from_concise(primed, m=m, Iyy=1.0, Ixx=Ixx, Izz=Izz, Ixz=Ixz, V=V, primed=True)
    A = linear.lateral_matrix(d, m, Ixx, Izz, Ixz, V, 0.0, 0.0, 9.81)
    np.testing.assert_allclose(A[1, :3], [-3.05 / V, -0.465, 0.388], rtol=1e-12)
    np.testing.assert_allclose(A[2, :3], [0.598 / V, -0.0316, -0.115], rtol=1e-12)


def test_unprimed_derivatives_get_the_ixz_coupling():
    """Unprimed L, N (per inertia): p' = (L + (Ixz/Ixx) N)/(1 - Ixz^2/(Ixx Izz)) with L, N per unit inertia
    multiplied out: p' = (Izz L + Ixz N)/(Ixx Izz - Ixz^2) (Stengel, MAE 331 lecture 12 "Linearized
    Lateral-Directional Equations of Motion", 2012, the p-dot equation). Checked against that closed form. The
    two forms are equal exactly (multiply out the 1/Ixx, 1/Izz); the matrix computes it another way, so what is
    left is round-off of about ten operations: measured 0 and 1.7e-16 relative; rel 1e-14 is ~60 times that."""
    L_p, N_p, Ixx, Izz, Ixz, m, V = -0.465, -0.0316, 2.5e7, 6.7e7, 1.3e6, 2.9e5, 235.9
    d = derivatives.from_concise(
        {"L_p": L_p, "N_p": N_p}, m=m, Iyy=1.0, Ixx=Ixx, Izz=Izz, Ixz=Ixz, V=V, primed=False
    )
    A = linear.lateral_matrix(d, m, Ixx, Izz, Ixz, V, 0.0, 0.0, 9.81)
    det = 1 - Ixz**2 / (Ixx * Izz)
    assert A[1, 1] == pytest.approx((L_p + Ixz / Ixx * N_p) / det, rel=1e-14)
    assert A[2, 1] == pytest.approx((N_p + Ixz / Izz * L_p) / det, rel=1e-14)


# --- derivative forms --------------------------------------------------------------------------------------
# Teper, NASA CR-96008 (1969), Navion, Table X-D (longitudinal) and Table X-E (lateral, primed, Ixz = 0):
# per unit mass or inertia, stability axes, sea level, 176 ft/s; as transcribed in aircraft/navion.yaml.
NAVION_TABLE_XD_XE = {
    "X_u": -0.0451, "X_w": 0.03607, "Z_u": -0.3697, "Z_w": -2.0244, "M_w": -0.04997, "M_wdot": -0.005165,
    "M_q": -2.0767, "Y_v": -0.2543, "L_beta": -15.982, "L_p": -8.402, "L_r": 2.193, "N_beta": 4.495,
    "N_p": -0.3498, "N_r": -0.7605,
}  # fmt: skip


@pytest.mark.parametrize(("key", "published"), NAVION_TABLE_XD_XE.items())
def test_coefficients_reproduce_navion_dimensional_table(key, published):
    """The same report's Tables X-B/X-C (dimensionless coefficients, aircraft/navion-coefficients.yaml) turned
    into dimensional derivatives by Etkin & Reid Tables 4.4/4.5 give Tables X-D/X-E. The coarsest entry (X_u,
    3 figures) carries 0.11 % rounding, so rel 2e-3."""
    ac = load_aircraft("aircraft/navion-coefficients.yaml")
    d, (Ixx, Iyy, Izz, _, m) = dimensional_derivatives(ac)
    V = ac.flight.speed
    per = {"X": m, "Z": m, "Y": m, "M": Iyy, "L": Ixx, "N": Izz}[key[0]]
    name = key.replace("_beta", "_v")
    value = d[name] / per * (V if key.endswith("_beta") else 1.0)  # per beta = V per v
    if key in ("M_w", "M_wdot"):
        value *= FT  # 1/(m s), 1/m -> 1/(ft s), 1/ft
    assert value == pytest.approx(published, rel=2e-3)


def test_constant_thrust_default_matches_nelson_xu():
    """Omitting CT_u means constant thrust: X_u = -(2 CD + CD_u) q S / V (Nelson 1998, Table 3.3, jet with
    constant thrust). Exact algebra, rel 1e-12."""
    rho, V, S, m, g = 1.225, 60.0, 16.0, 1000.0, 9.80665
    c = {"CD": 0.03, "CD_u": 0.01}
    d = derivatives.from_coefficients(c, rho=rho, V=V, S=S, b=10.0, cbar=1.6, m=m, g=g, gamma0=0.0)
    q = 0.5 * rho * V**2
    assert d["X_u"] == pytest.approx(-(2 * 0.03 + 0.01) * q * S / V, rel=1e-12)


# --- body <-> stability axes ---------------------------------------------------------------------------------
_derivative = st.floats(-2.0, 2.0)


@settings(max_examples=150, deadline=None)
@given(
    st.lists(_derivative, min_size=21, max_size=21),
    st.floats(-0.35, 0.35),
    st.floats(-0.2, 0.2),
)
def test_eigenvalues_do_not_depend_on_the_axes(values, alpha0, gamma0):
    """The same airframe written in stability axes or in body axes (derivatives and inertia rotated by alpha0,
    U0/W0/theta0 from alpha0) has the same eigenvalues: the two are one physical system (Etkin & Reid Sec. 4.9).
    Random derivatives, so this checks the rotation rules and the W0, theta0 and Ixz terms all at once."""
    keys = ["X_u", "X_w", "X_q", "X_wdot", "Z_u", "Z_w", "Z_q", "Z_wdot", "M_u", "M_w", "M_q", "M_wdot",
            "Y_v", "Y_p", "Y_r", "L_v", "L_p", "L_r", "N_v", "N_p", "N_r"]  # fmt: skip
    scale = {"X": 1e2, "Z": 1e3, "Y": 1e2, "M": 1e4, "L": 1e4, "N": 1e4}
    d = {k: v * scale[k[0]] for k, v in zip(keys, values, strict=True)}
    m, Iyy, V, g = 5e3, 4e4, 80.0, 9.80665
    Ixx, Izz, Ixz = 2e4, 5e4, 2e3
    stab_long = linear.longitudinal_matrix(d, m, Iyy, V, 0.0, gamma0, g)
    stab_lat = linear.lateral_matrix(d, m, Ixx, Izz, Ixz, V, 0.0, gamma0, g)
    db = linear.rotate_derivatives(d, -alpha0)  # stability -> body turns nose-up by alpha0
    Ib = linear.rotate_inertia(Ixx, Izz, Ixz, -alpha0)
    U0, W0 = V * math.cos(alpha0), V * math.sin(alpha0)
    body_long = linear.longitudinal_matrix(db, m, Iyy, U0, W0, alpha0 + gamma0, g)
    body_lat = linear.lateral_matrix(db, m, *Ib, U0, W0, alpha0 + gamma0, g)
    for a, b in ((stab_long, body_long), (stab_lat, body_lat)):
        ea, eb = list(np.linalg.eigvals(a)), list(np.linalg.eigvals(b))
        tol = 1e-6 * (1 + max(np.abs(ea)))  # a repeated root may split by ~sqrt(eps) either way
        for lam in ea:  # pair each root with its nearest counterpart (sorting breaks on repeated roots)
            nearest = min(eb, key=lambda x: abs(x - lam))
            assert abs(nearest - lam) <= tol + 1e-6 * abs(lam), (ea, eb)
            eb.remove(nearest)


def test_derivative_rotation_round_trip():
    """Rotating the derivatives by 0.3 rad and back returns them: exact but for round-off, which in C J C^T is
    relative to the largest entry of each 2x2 group (X_u = -1.9e3 is rotated with Z_w = -9.0e4: 47 times larger,
    so a few eps x 47, ~2e-14 of X_u at worst). Measured: 4.2e-16 relative at worst (Z_u); rel 1e-12 covers the
    worst group. No entry is zero, so no abs term is needed (the abs 1e-6 it had was looser than rel 1e-12 for
    every entry below 1e6)."""
    d = {"X_u": -1.9e3, "X_w": 4.0e3, "Z_u": -2.6e4, "Z_w": -9.0e4, "Z_q": -4.5e5, "Z_wdot": 1.9e3,
         "M_u": 1.6e4, "M_w": -1.6e5, "M_q": -1.5e7, "M_wdot": -1.7e4, "Y_v": -1.6e4, "L_v": -3.1e5,
         "L_p": -1.1e7, "L_r": 9.9e6, "N_v": 2.1e5, "N_p": -1.3e6, "N_r": -8.9e6}  # fmt: skip
    back = linear.rotate_derivatives(linear.rotate_derivatives(d, 0.3), -0.3)
    for k, v in d.items():
        assert back[k] == pytest.approx(v, rel=1e-12)

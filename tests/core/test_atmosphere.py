"""Tests of the standard-atmosphere kernel against published table values.

Every expected number below is copied from a published table (source named beside each block), not
produced by running the kernel. Values are kept as the printed strings so that the tolerance
follows from the digits the table prints (see `_tolerance`).
"""

from decimal import Decimal

import numpy as np
import pytest

from stabcli.core.atmosphere import geopotential_altitude, isa

EARTH_RADIUS = 6356766.0  # r0 of the 1976 standard [m]

# Unit conversions for the English-unit tables (exact by definition of the foot, pound, slug).
FT = 0.3048  # [m]
LBF_PER_FT2 = 4.4482216152605 / FT**2  # [Pa]
SLUG_PER_FT3 = 515.378818  # [kg/m^3]
RANKINE_PER_KELVIN = 1.8


def _geometric(h_geopotential: float) -> float:
    """Geometric altitude [m] of a geopotential altitude [m'] (eq. 19 of the 1976 standard solved
    for Z), for table rows keyed on H."""
    return EARTH_RADIUS * h_geopotential / (EARTH_RADIUS - h_geopotential)


def _tolerance(printed: str) -> float:
    """Tolerance for a value printed with n significant figures.

    Half a unit in the last printed place (a rounded entry is within that of the exact value) plus
    10**-(n-1) relative, i.e. about one more unit in the last place, because the tables differ from
    the exact values in the last digit: some 1976 entries are truncated rather than rounded (the
    layer-base pressure at H = 20 km is printed 5474.8 Pa for 5474.89 Pa), and ICAO/ISO carry each
    layer-base pressure rounded to 6 figures into the next layer (22632.0 Pa at 11 km gives their
    5474.87 Pa at 20 km). For 5 figures this is 1e-4 relative plus half a unit in the last place.
    """
    digits = Decimal(printed).as_tuple()
    return 0.5 * 10.0**digits.exponent + 10.0 ** (1 - len(digits.digits)) * abs(float(printed))


def _check(label: str, computed: float, printed: str | None) -> None:
    if printed is None:
        return
    expected = float(printed)
    assert abs(computed - expected) <= _tolerance(printed), (
        f"{label}: computed {computed!r}, table {printed} (tolerance {_tolerance(printed):.3g})"
    )


def _check_row(z: float, t: str | None, p: str | None, rho: str | None, a: str | None) -> None:
    """Compare isa(z) with one SI table row (T [K], p [Pa], rho [kg/m^3], a [m/s])."""
    atm = isa(z)
    _check(f"T at {z:.1f} m", atm.temperature, t)
    _check(f"p at {z:.1f} m", atm.pressure, p)
    _check(f"rho at {z:.1f} m", atm.density, rho)
    _check(f"a at {z:.1f} m", atm.speed_of_sound, a)


# ---------------------------------------------------------------------------------------------
# Block 1. ICAO, Manual of the ICAO Standard Atmosphere, Doc 7488/3 (3rd ed., 1993, extended to
# 80 km), geometric-altitude tables, 6 significant figures. The 1976 standard is "identical with
# the ICAO Standard (1964) up to 32 km and the ISO Standard (1973) to 50 km" (its abstract, DTIC
# AD-A035728). Transcribed in airinnova/ambiance, tests/table_data.py. Rows keyed there on
# geopotential altitude H are converted to geometric altitude with `_geometric`.
# Cross-checks: Kutz, Mechanical Engineers' Handbook vol. 4 (Wiley), ch. 1 Table 6 "Thermophysical
# properties of the U.S. Standard Atmosphere" (0, 1, 2, 11 km, 4-5 figures); Engineering Toolbox
# "International Standard Atmosphere" table (0-20 km, 4 figures); block 2 below (H = 11, 20, 32,
# 47, 51 km); the pressure ratio 1.75364 at H = -5 km (ICAO Doc 7488 Table 2, quoted in
# inner-marker/aero_atmos tests/isa_tests.rs).
# Z [m], T [K], p [Pa], rho [kg/m^3], a [m/s]
ICAO_DOC_7488 = [
    (-5000.0, "320.676", "1.77762e5", "1.93113", "358.986"),
    (_geometric(-5000.0), "320.650", "1.77687e5", "1.93047", "358.972"),
    (-2500.0, "304.406", "1.35205e5", "1.54731", "349.761"),
    (1000.0, "281.651", "8.98763e4", "1.11166", "336.435"),
    (2000.0, "275.154", "7.95014e4", "1.00655", "332.532"),
    (11000.0, "216.774", "2.26999e4", "3.64801e-1", "295.154"),
    (_geometric(11000.0), "216.650", "2.26320e4", "3.63918e-1", "295.069"),
    (15000.0, "216.650", "1.21118e4", "1.94755e-1", "295.069"),
    (20000.0, "216.650", "5.52929e3", "8.89097e-2", "295.069"),
    (_geometric(20000.0), "216.650", "5.47487e3", "8.80345e-2", "295.069"),
    (25000.0, "221.552", "2.54921e3", "4.00837e-2", "298.389"),
    (_geometric(32000.0), "228.650", "8.68014e2", "1.32249e-2", "303.131"),
    (_geometric(47000.0), "270.650", "1.10906e2", "1.42752e-3", "329.799"),
    (_geometric(51000.0), "270.650", "6.69384e1", "8.61600e-4", "329.799"),
]


@pytest.mark.parametrize(("z", "t", "p", "rho", "a"), ICAO_DOC_7488)
def test_icao_doc_7488_table(z, t, p, rho, a):
    _check_row(z, t, p, rho, a)


def test_sea_level():
    # T0 = 288.15 K and p0 = 101325 Pa are defining values of the 1976 standard; rho0 = 1.2250
    # kg/m^3 (Kutz Table 6; poliastro's COESA76 documentation table of the 1976 paper values);
    # a0 = 340.294 m/s (ICAO Doc 7488 Table 4 as quoted in inner-marker/aero_atmos tests; the
    # ambiance transcription; Stengel's FLIGHT table, block 4).
    _check_row(0.0, "288.15", "101325", "1.2250", "340.294")
    assert isa(0.0).temperature == 288.15
    assert isa(0.0).pressure == 101325.0


# ---------------------------------------------------------------------------------------------
# Block 2. U.S. Standard Atmosphere 1976, values at the layer bases (H = 11 ... 71 km) and at the
# 86 km top, 5 significant figures (the density at 86 km 4), as reprinted in the poliastro COESA76
# documentation ("the official paper values were used") and in rayference/ussa1976
# tests/test_core.py (comparison with "table 1 of the U.S. Standard Atmosphere 1976 document").
# The two agree except the 71 km density, where rayference prints 0.000064261 and poliastro
# 6.4211e-5; the latter is used. The 86 km temperature (186.87 K, kinetic) is left out: the kernel
# returns the molecular-scale temperature, which differs from the kinetic one above 80 km.
# Z [m], T [K], p [Pa], rho [kg/m^3]
US76_LAYER_BASES = [
    (_geometric(11000.0), "216.650", "2.2632e4", "0.36392"),
    (_geometric(20000.0), "216.650", "5474.8", "0.088035"),
    (_geometric(32000.0), "228.650", "868.01", "0.013225"),
    (_geometric(47000.0), "270.650", "110.90", "0.0014275"),
    (_geometric(51000.0), "270.650", "66.938", "8.6160e-4"),
    (_geometric(71000.0), "214.650", "3.9564", "6.4211e-5"),
    (86000.0, None, "0.37338", "6.958e-6"),
]


@pytest.mark.parametrize(("z", "t", "p", "rho"), US76_LAYER_BASES)
def test_us76_layer_base_values(z, t, p, rho):
    _check_row(z, t, p, rho, None)


# ---------------------------------------------------------------------------------------------
# Block 3. Public Domain Aeronautical Software (R. Carmichael), "Atmosphere to 86 km by 2 km (SI
# units)", 5 significant figures, a table computed by PDAS from the 1976 definitions (not the NOAA
# print); quoted in CalebBell/fluids tests/test_atmosphere.py. Cross-checks: PDAS "A Table of the
# Standard Atmosphere to 86 km in SI units" (4 figures, kurtsansom/pdas docs/source/
# atmosTable1SI.rst): -2 km 301.2 K, 1.278e5 Pa, 1.478 kg/m^3, 347.9 m/s; 10 km 223.3 K, 2.650e4,
# 4.135e-1, 299.5; 32 km 228.5 K, 8.890e2, 1.355e-2, 303.0. Engineering Toolbox ISA table at -2 km:
# 301.2 K, 1.2778 bar, 347.9 m/s.
# Z [m], T [K], p [Pa], rho [kg/m^3], a [m/s]
PDAS_2KM_TABLE = [
    (-2000.0, "301.15", "1.2778e5", "1.4782", "347.89"),
    (10000.0, "223.25", "2.6500e4", "0.41351", "299.53"),
    (20000.0, "216.65", "5529.3", "0.08891", "295.07"),
    (32000.0, "228.49", "889.06", "0.013555", "303.02"),
]


@pytest.mark.parametrize(("z", "t", "p", "rho", "a"), PDAS_2KM_TABLE)
def test_pdas_table(z, t, p, rho, a):
    _check_row(z, t, p, rho, a)


# ---------------------------------------------------------------------------------------------
# Block 4. R. F. Stengel, FLIGHT (companion program of "Flight Dynamics", Princeton University
# Press), function Atmos, "1976 U.S. Standard Atmosphere ... Values Tabulated by Geometric
# Altitude": temperature and speed of sound to 3 decimals (6 figures); seen in public ports of
# FLIGHT. Cross-checks: Kutz Table 6 (5 km: 255.68 K; 10 km: 223.25 K, 299.5 m/s), Engineering
# Toolbox ISA table (5 km: 255.7 K, 320.5 m/s).
# Z [m], T [K], a [m/s]
STENGEL_FLIGHT = [
    (2500.0, "271.906", "330.563"),
    (5000.0, "255.676", "320.545"),
    (10000.0, "223.252", "299.532"),
]


@pytest.mark.parametrize(("z", "t", "a"), STENGEL_FLIGHT)
def test_stengel_flight_table(z, t, a):
    _check_row(z, t, None, None, a)


# ---------------------------------------------------------------------------------------------
# Block 5. M. Kutz (ed.), Mechanical Engineers' Handbook, vol. 4, ch. 1 "Thermophysical Properties
# of Fluids", Table 6 "Thermophysical Properties of the U.S. Standard Atmosphere", p. 12: T to
# 2 decimals, p in bar and rho to 4 decimals, a to 1 decimal. Cross-check at 5 km: Engineering
# Toolbox ISA table 0.5405 bar, rho/rho0 = 0.6012 (0.7365 kg/m^3). Its 320.6 m/s at 5 km is one
# unit above the 320.5 that Stengel's 320.545 rounds to; it is within the 4-figure tolerance.
# Z [m], T [K], p [bar], rho [kg/m^3], a [m/s]
KUTZ_TABLE_6 = [
    (1000.0, "281.65", "0.8988", "1.1117", "336.4"),
    (5000.0, "255.68", "0.5405", "0.7364", "320.6"),
    (10000.0, "223.25", "0.2650", "0.4135", "299.5"),
    (11000.0, "216.77", "0.2270", "0.3648", "295.2"),
    (12000.0, "216.65", "0.1940", "0.3119", "295.1"),
]


@pytest.mark.parametrize(("z", "t", "p_bar", "rho", "a"), KUTZ_TABLE_6)
def test_kutz_table(z, t, p_bar, rho, a):
    atm = isa(z)
    _check(f"T at {z} m", atm.temperature, t)
    _check(f"p at {z} m", atm.pressure / 1e5, p_bar)
    _check(f"rho at {z} m", atm.density, rho)
    _check(f"a at {z} m", atm.speed_of_sound, a)


# ---------------------------------------------------------------------------------------------
# Block 6. 40,000 ft = 12192 m geometric, compared in the English units of the source tables.
# PDAS "A Table of the Standard Atmosphere to 65,000 Feet in US units" (kurtsansom/pdas
# docs/source/atmosTable2US.rst, computed by PDAS, 4 figures): 390.0 R, 393.1 lbf/ft^2,
# 0.0005873 slug/ft^3, 968.1 ft/s. Engineering Toolbox "U.S. Standard Atmosphere vs. Altitude"
# (imperial): -69.70 F = 389.97 R, 2.730 lbf/in^2 (= 393.1 lbf/ft^2), 5.87e-4 slug/ft^3.
# The often-quoted 5.8727e-4 slug/ft^3 (with 968.08 ft/s, e.g. in Boeing 747 flight-condition
# data) is consistent with these, but I found no published table printing that fifth figure, so it
# is not asserted here.
def test_40000_ft_english_units():
    atm = isa(40000.0 * FT)
    _check("T at 40000 ft [R]", atm.temperature * RANKINE_PER_KELVIN, "389.97")
    _check("T at 40000 ft [R] (PDAS)", atm.temperature * RANKINE_PER_KELVIN, "390.0")
    _check("p at 40000 ft [lbf/ft^2]", atm.pressure / LBF_PER_FT2, "393.1")
    _check("p at 40000 ft [lbf/in^2]", atm.pressure / LBF_PER_FT2 / 144.0, "2.730")
    _check("rho at 40000 ft [slug/ft^3]", atm.density / SLUG_PER_FT3, "5.873e-4")
    _check("a at 40000 ft [ft/s]", atm.speed_of_sound / FT, "968.1")


# ---------------------------------------------------------------------------------------------
# Block 7. Geopotential altitude H [m'] printed beside geometric altitude Z [m], rounded to 1 m, in
# Kutz Table 6 (1, 2, 5, 10, 11, 12 km), Stengel's FLIGHT table (2.5, 11.1, 15, 20, 47.4, 51 km)
# and the ICAO transcription (-5, -2.5, 25 km).
# Z [m], H [m']
GEOPOTENTIAL_COLUMN = [
    (-5000.0, -5004.0),
    (-2500.0, -2501.0),
    (1000.0, 1000.0),
    (2000.0, 1999.0),
    (2500.0, 2499.0),
    (5000.0, 4996.0),
    (10000.0, 9984.0),
    (11000.0, 10981.0),
    (11100.0, 11081.0),
    (12000.0, 11977.0),
    (15000.0, 14965.0),
    (20000.0, 19937.0),
    (25000.0, 24902.0),
    (47400.0, 47049.0),
    (51000.0, 50594.0),
]


@pytest.mark.parametrize(("z", "h"), GEOPOTENTIAL_COLUMN)
def test_geopotential_altitude_table(z, h):
    assert abs(geopotential_altitude(z) - h) <= 0.5


def test_geopotential_altitude_types():
    assert geopotential_altitude(0.0) == 0.0
    assert isinstance(geopotential_altitude(1000.0), float)
    z = np.array([[0.0, 1000.0], [5000.0, 20000.0]])
    h = geopotential_altitude(z)
    assert isinstance(h, np.ndarray)
    assert h.shape == z.shape
    assert np.all(h <= z)


# ---------------------------------------------------------------------------------------------
# Properties.
LAYER_BOUNDARIES = [11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0]  # H [m'], 1976 Table 4


def test_scalar_in_floats_out():
    atm = isa(1000.0)
    assert all(type(value) is float for value in atm)
    assert all(type(value) is float for value in isa(0))


def test_vectorised_equals_scalar():
    """An array of altitudes gives, element by element, what each altitude gives alone. Both paths run the same
    numpy expressions (the scalar one on 0-d arrays); measured: equal to the bit here. rtol 1e-14 (about 45 ulp)
    leaves room for numpy's SIMD loops for exp and power, which on some CPUs may take another path for an array
    than for a single value and differ by a few ulp; every other operation is a correctly rounded +, -, *, / or
    sqrt."""
    z = np.array([-5000.0, -1234.5, 0.0, 1000.0, 10999.0, 12192.0, 25000.0, 47350.0, 86000.0])
    z = np.concatenate([z, [_geometric(h) for h in LAYER_BOUNDARIES]]).reshape(3, 5)
    vector = isa(z)
    for field, values in zip(vector._fields, vector, strict=True):
        assert isinstance(values, np.ndarray), field
        assert values.shape == z.shape, field
        scalar = np.array([getattr(isa(float(zi)), field) for zi in z.ravel()]).reshape(z.shape)
        np.testing.assert_allclose(values, scalar, rtol=1e-14, atol=0.0, err_msg=field)


@pytest.mark.parametrize("h_boundary", LAYER_BOUNDARIES)
def test_continuous_at_layer_boundaries(h_boundary):
    """1 mm' either side of a layer boundary. T and p are continuous, so across those 2 mm' they change only as
    the atmosphere does: T by at most the steepest lapse rate, 6.5 K/km x 2 mm = 1.3e-5 K (measured 6.5e-6 K at
    11 km, where only the layer below has a lapse, 1.0e-6 to 4.8e-6 K at the others), and p by the hydrostatic
    g0 dH/(R T) = 2.5e-7 to 3.2e-7 (each measured change equals it to 5e-14; the largest, 3.18e-7, at 71 km
    where T = 214.65 K is lowest). A step in a layer's base values above ~1e-5 K or 3e-8 of p would fail."""
    below = isa(_geometric(h_boundary - 1e-3))
    above = isa(_geometric(h_boundary + 1e-3))
    assert abs(above.temperature - below.temperature) < 1.5e-5
    assert abs(above.pressure / below.pressure - 1.0) < 3.5e-7


def test_pressure_and_density_strictly_decreasing():
    atm = isa(np.linspace(-5000.0, 86000.0, 18201))
    assert np.all(np.diff(atm.pressure) < 0.0)
    assert np.all(np.diff(atm.density) < 0.0)


def test_range_endpoints_accepted():
    isa(-5000.0)
    isa(86000.0)
    isa(np.array([-5000.0, 86000.0]))


@pytest.mark.parametrize(
    "altitude",
    [
        -5000.001,
        86000.001,
        -1.0e5,
        1.0e6,
        np.array([0.0, 1000.0, 90000.0]),
        np.array([[0.0], [-6000.0]]),
        float("nan"),
        float("inf"),
        -float("inf"),
        np.array([0.0, np.nan]),
    ],
)
def test_out_of_range_raises(altitude):
    with pytest.raises(ValueError, match=r"-5000 m to 86000 m"):
        isa(altitude)

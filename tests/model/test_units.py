"""The units boundary: imperial files are converted once, with the NIST factors, and nothing else changes."""

from __future__ import annotations

import math

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stabcli import load_aircraft, modes
from stabcli.model import spec
from stabcli.model.yamlload import load_yaml

# NIST Special Publication 811 (2008), Appendix B.8/B.9, exact or to the printed 7 figures.
NIST = {
    "ft": 0.3048,  # exact
    "lbf": 4.4482216152605,  # exact
    "slug": 14.59390,  # kg
    "slug/ft^3": 515.3788,  # kg/m^3
    "slug ft^2": 1.355818,  # kg m^2
}


@pytest.mark.parametrize(
    ("unit", "expected"),
    [
        (spec.LENGTH, NIST["ft"]),
        (spec.FORCE, NIST["lbf"]),
        (spec.MASS, NIST["slug"]),
        (spec.DENSITY, NIST["slug/ft^3"]),
        (spec.INERTIA, NIST["slug ft^2"]),
        (spec.AREA, NIST["ft"] ** 2),
        (spec.F_PER_V, NIST["lbf"] / NIST["ft"]),  # lbf s/ft = slug/s
        (spec.M_PER_RATE, NIST["lbf"] * NIST["ft"]),  # lbf ft s
        (spec.PER_MS, 1 / NIST["ft"]),
    ],
)
def test_imperial_factors_are_nist(unit, expected):
    """7 printed figures in SP 811, so rel 1e-6."""
    assert unit.factor("imperial") == pytest.approx(expected, rel=1e-6)
    assert unit.factor("si") == 1.0


def test_cr2144_file_in_si():
    """The CR-2144 747 (imperial) read in SI: W = 636,636 lbf with g = 32.174 ft/s^2 gives m = 19,787 slug
    = 288,770 kg; Ixx 1.82e7 slug ft^2 = 2.4676e7 kg m^2; 774 ft/s = 235.92 m/s (NIST factors)."""
    ac = load_aircraft("aircraft/747-cr2144.yaml")
    assert ac.mass == pytest.approx(636636 / 32.174 * NIST["slug"], rel=1e-6)
    assert ac.gravity == pytest.approx(32.174 * 0.3048, rel=1e-12)
    assert ac.inertia.Ixx == pytest.approx(1.82e7 * NIST["slug ft^2"], rel=1e-6)
    assert ac.flight.speed == pytest.approx(774 * 0.3048, rel=1e-12)
    assert ac.flight.alpha0 == pytest.approx(math.radians(4.6))


def _to_imperial(doc: dict) -> dict:
    """The 747 SI file rewritten in imperial units with the NIST factors (independent of spec's table)."""
    ft, lbf = NIST["ft"], NIST["lbf"]
    out = {**doc, "units": "imperial"}
    out["reference"] = {"area": doc["reference"]["area"] / ft**2, "span": doc["reference"]["span"] / ft,
                        "chord": doc["reference"]["chord"] / ft}  # fmt: skip
    inertia = {k: (v / (lbf * ft) if k.startswith("I") else v) for k, v in doc["mass"]["inertia"].items()}
    out["mass"] = {"weight": doc["mass"]["weight"] / lbf, "gravity": doc["mass"]["gravity"] / ft,
                   "inertia": inertia}  # fmt: skip
    f = doc["flight"]
    out["flight"] = {"altitude": f["altitude"] / ft, "speed": f["speed"] / ft,
                     "density": f["density"] / (lbf / ft**4)}  # fmt: skip
    per = {"u": 1 / ft, "w": 1 / ft, "v": 1 / ft, "q": 1.0, "p": 1.0, "r": 1.0, "wdot": 1 / ft}
    dims = {}
    for k, v in doc["aero"]["dimensional"].items():
        force, wrt = k.split("_")
        num = lbf * (ft if force in "LMN" else 1.0)  # force [lbf] or moment [lbf ft]
        dims[k] = v / (num * per[wrt])
    out["aero"] = {"axes": "stability", "dimensional": dims}
    return out


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.floats(0.5, 2.0), st.floats(0.5, 2.0), st.floats(0.7, 1.4), st.floats(0.5, 2.0))
def test_si_and_imperial_files_give_the_same_modes(tmp_path, k_mass, k_inertia, k_speed, k_deriv):
    """Unit round trip at the file level: an aircraft (the 747 with its mass, inertias, speed and derivatives
    scaled at random) written in SI and in imperial units gives the same roots. Both directions use the same exact
    ft and lbf, so only round-off differs (each input converted by a few roundings, then the eigen-solution):
    measured 3.4e-14 relative at worst over 200 draws (the corners included), on the small spiral root; rel 1e-12
    is about 30 times that."""
    doc = load_yaml("aircraft/747.yaml").data  # our reader: 0.247e8 is a number (plain YAML 1.1: text)
    doc.pop("geometry")  # static-stability data: not what this checks
    doc["mass"]["weight"] *= k_mass
    doc["mass"]["inertia"] = {
        k: v * k_inertia if k.startswith("I") else v for k, v in doc["mass"]["inertia"].items()
    }
    doc["flight"]["speed"] *= k_speed
    doc["aero"]["dimensional"] = {k: v * k_deriv for k, v in doc["aero"]["dimensional"].items()}
    si, imperial = tmp_path / "si.yaml", tmp_path / "imperial.yaml"
    si.write_text(yaml.safe_dump(doc), encoding="utf-8")
    imperial.write_text(yaml.safe_dump(_to_imperial(doc)), encoding="utf-8")
    a = {m.name: m.eigenvalue for m in modes(load_aircraft(str(si))).modes}
    b = {m.name: m.eigenvalue for m in modes(load_aircraft(str(imperial))).modes}
    assert set(a) == set(b)
    for n in a:
        assert b[n] == pytest.approx(a[n], rel=1e-12)

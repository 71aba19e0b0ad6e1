"""Static stability and trim against worked examples and published data (tests/reference/static_published.md)."""

from __future__ import annotations

import json
import math

import pytest
from conftest import run

from stabcli import load_aircraft
from stabcli.analysis import static_stability
from stabcli.trimming import trim

ANDERSON = "tests/data/anderson-ex7.yaml"


def test_anderson_neutral_point_and_static_margin():
    """Anderson, Introduction to Flight, ch. 7 (FOSSEE transcription; static_published.md Sec. 1): V_H = 0.34,
    dCm/d(alpha) = -0.0133 /deg (Ex. 7.5), neutral point h_n = 0.516 (Ex. 7.6), static margin 0.166 (Ex. 7.7).
    Anderson's h_n holds V_H at the c.g. (Kroo's wing-CL form). Printed to 3 figures: half a unit in the last."""
    s = static_stability(load_aircraft(ANDERSON)).static
    c = 0.1 * math.sqrt(190)
    assert s.tail_volume == pytest.approx(0.34, abs=0.005)
    assert math.radians(s.cm_alpha) == pytest.approx(-0.0133, abs=0.00005)  # per degree
    assert s.kroo_neutral_point / c == pytest.approx(0.516, abs=0.0005)
    assert s.kroo_static_margin == pytest.approx(0.166, abs=0.0005)
    # the exact whole-airplane form moves the neutral point forward by the tail's share of the lift slope
    assert s.static_margin == pytest.approx(s.kroo_static_margin * s.cla_w / s.cla, rel=1e-12)


def test_anderson_trim_example():
    """Anderson Ex. 7.8 (S = 19 m^2, W = 2.27e4 N, V = 61 m/s, sea level) trims 'at an angle of attack of 6.5
    degree' with the elevator 'deflected upward'. Anderson takes alpha = CL/a with no tail lift; counting the
    tail's lift (here 2.7 % of the total) gives a smaller angle, so 0.2 deg of tolerance."""
    r = trim(load_aircraft(ANDERSON))
    assert r.control == "elevator"
    assert r.trim.CL == pytest.approx(2 * 2.27e4 / (1.225 * 61**2 * 19), rel=1e-12)
    assert math.degrees(r.trim.alpha) == pytest.approx(6.5, abs=0.2)
    assert r.trim.elevator < 0


def test_web_worked_problem_neutral_point(tmp_path):
    """aerospaceanswers.com, 'Find the neutral point and static margin of an airplane': h_ac 0.3,
    h 0.38, V_H 0.352, a_t 0.12 /deg, a 0.085 /deg, d(eps)/d(alpha) 0.36 give h_n = 0.618 and SM 0.238
    (3 figures). The tail area is not given (it does not enter Kroo's form); 0.2 S is used."""
    f = tmp_path / "web.yaml"
    f.write_text(
        "name: web problem\nreference: {area: 10, span: 10, chord: 1}\ngeometry:\n  cg: 0.38\n"
        "  wing: {ac: 0.3, mac_le: 0, cl_alpha_per_deg: 0.085}\n"
        "  horizontal_tail: {area: 2, volume: 0.352, efficiency: 1.0, cl_alpha_per_deg: 0.12}\n"
        "  downwash_gradient: 0.36\n",
        encoding="utf-8",
    )
    doc = json.loads(run("static", str(f), "-f", "json").stdout)
    assert doc["kroo"]["neutral_point_mac"] == pytest.approx(0.618, abs=0.0005)
    assert doc["kroo"]["static_margin"] == pytest.approx(0.238, abs=0.0005)


def test_747_geometry_against_published_margins():
    """A geometry-only estimate (DATCOM, elliptic downwash, Gilruth) for the 747 at 40,000 ft, Mach 0.8, c.g.
    0.25 c. Published static margins -Cm_alpha/CL_alpha at 0.25 c for the clean 747 range from 0.15 (CR-2144
    condition 7) to 0.29 (condition 10; Roskam Airplane J at Mach 0.9), 0.21 at this very condition (CR-2144
    condition 9; Caughey's Table 5.3, read from plots): static_published.md Sec. 3. The estimate must fall in the
    published range; the inputs (tail arm 94-109 ft across sources) do not allow a closer check."""
    s = static_stability(load_aircraft("aircraft/747.yaml")).static
    assert 0.15 <= s.static_margin <= 0.30
    # CR-2144 condition 9's CL_alpha 4.92 /rad; rel 0.15 is the spread of the clean-cruise conditions 7-10,
    # 4.24 to 5.57 /rad (static_published.md Sec. 3 table), which the geometry cannot narrow down
    assert s.cla == pytest.approx(4.92, rel=0.15)
    # SUAVE's 747-200 fuselage inputs give +0.26 to +0.27 /rad (static_published.md Sec. 4.2, p = 0.335-0.34),
    # two figures; abs 0.02 allows the last figure and the 747-100 vs -200 fuselage difference
    assert s.cm_alpha_parts["fuselage"] == pytest.approx(0.26, abs=0.02)
